//! Projected-solid-angle sampling of a convex polygon, pdf = cosθ / E⊥ (a part of
//! [`crate::sampling::polygon`]).
use crate::math::Portable as _;

use crate::error::{Error, Result, finite_vec};
use crate::geometry::{Polygon, Receiver, unit};
use crate::math::{angle_between, safe_sqrt};
use crate::sampling::area::pick;
use crate::sampling::{DirectionSample, Frame};
use glam::{DVec2, DVec3};
use std::f64::consts::{PI, TAU};

#[path = "polygon_wedges.rs"]
mod wedges;
use wedges::Wedges;

/// Sutherland–Hodgman clip of a convex polygon to the half-space n·x ≥ 0.
fn clip(v: &[DVec3], n: DVec3) -> Vec<DVec3> {
    let mut out = Vec::with_capacity(v.len() + 2);
    for i in 0..v.len() {
        let a = v[i];
        let b = v[(i + 1) % v.len()];
        let (da, db) = (n.dot(a), n.dot(b));
        if da >= 0.0 {
            out.push(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            let t = da / (da - db);
            let mut x = a + t * (b - a);
            // Put the new vertex exactly on the plane's side.
            x -= n * n.dot(x).min(0.0) / n.length_squared();
            out.push(x);
        }
    }
    out
}

/// ½ Σ angle(ωₖ, ωₖ₊₁) · ẑ·unit(ωₖ × ωₖ₊₁): the signed projected solid angle of a
/// polygon of directions (Lambert), positive when counter-clockwise seen from +Z.
///
/// The edge terms of a small or grazing polygon are far larger than their sum (a 1e-8
/// square 4 away: terms ~1e-9, sum ~1e-17): when Σ|termₖ| exceeds 256 |sum| the value
/// is the sum over the fan triangles (ω₀, ωₖ, ωₖ₊₁) — each spans the same cone as its
/// spherical triangle — of their area integrals ∫ max(0, z)|cosθₒ|/r² dA by Gauss
/// quadrature, with edges taken as ωₖ − ω₀ (see [`crate::radiometry::polygon_irradiance`]).
fn lambert(v: &[DVec3]) -> f64 {
    let n = v.len();
    let (mut sum, mut magnitude) = (0.0, 0.0);
    for i in 0..n {
        let (a, b) = (v[i], v[(i + 1) % n]);
        let c = a.cross(b);
        let l = c.length();
        if l > 0.0 {
            let term = 0.5 * angle_between(a, b) * c.z / l;
            sum += term;
            magnitude += f64::abs(term);
        }
    }
    if magnitude <= 256.0 * sum.abs() {
        return sum;
    }
    let mut total = 0.0;
    for k in 1..n.saturating_sub(1) {
        let (e1, e2) = (v[k] - v[0], v[k + 1] - v[0]);
        let normal = e1.cross(e2);
        let Some(m) = crate::geometry::try_unit(normal) else {
            continue;
        };
        let Some(q) = crate::area_quadrature::projected_solid_angle(
            v[0],
            &[DVec3::ZERO, e1, e2],
            DVec3::Z,
            m,
        ) else {
            return sum;
        };
        total += f64::signum(v[0].dot(normal)) * q;
    }
    total
}

#[derive(Debug, Clone, PartialEq)]
enum Mode {
    /// The zenith is inside: flat sectors (O, ωₖ, ωₖ₊₁), one per edge.
    Sectors {
        cdf: Vec<f64>,
        /// Arc angle θₖ, in-plane unit vector wₖ ⊥ ωₖ towards ωₖ₊₁, plane normal mₖ.
        arcs: Vec<(f64, DVec3, DVec3)>,
    },
    /// The zenith is outside: azimuth φ ∈ [φ₀, φ₁] (relative to `reference`) by the
    /// inverse of the marginal CDF, then r² uniform between the inner and outer radii.
    /// The CDF in closed form per wedge (`wedges`), or (where the wedges could not be
    /// formed or disagree with E⊥) by clipping the polygon at the meridian.
    Azimuth {
        reference: f64,
        phi0: f64,
        phi1: f64,
        wedges: Option<Wedges>,
    },
}

/// The azimuth mode of a polygon whose clipped directions `dirs` (counter-clockwise)
/// leave the zenith outside: the azimuth range relative to the directions' mean azimuth,
/// and the closed-form wedges where their total reproduces `e_proj` to 1e-6.
fn azimuth_mode(dirs: &[DVec3], e_proj: f64) -> Mode {
    let c = dirs.iter().sum::<DVec3>();
    let reference = c.y.atan2_p(c.x);
    let rel = |d: &DVec3| {
        let mut a = d.y.atan2_p(d.x) - reference;
        if a > PI {
            a -= TAU;
        } else if a < -PI {
            a += TAU;
        }
        a
    };
    let phi0 = dirs.iter().map(rel).fold(f64::INFINITY, f64::min);
    let phi1 = dirs.iter().map(rel).fold(f64::NEG_INFINITY, f64::max);
    let wedges =
        Wedges::new(dirs, reference, &rel).filter(|w| (w.total() - e_proj).abs() <= 1e-6 * e_proj);
    Mode::Azimuth {
        reference,
        phi0,
        phi1,
        wedges,
    }
}

/// Projected-solid-angle sampling of a convex polygon at a one-sided receiver.
///
/// **Method.** Orthographic projection of the hemisphere onto the tangent plane's unit
/// disk (Nusselt's analogue) maps projected solid angle to area (dω cosθ = dx dy), so a
/// direction with pdf cosθ/E⊥ is a uniform point in the projected region D of the
/// horizon-clipped polygon, lifted to z = √(1 − x² − y²). Every edge is a great-circle
/// arc; the flat circular sector (centre O, arc ωₖ → ωₖ₊₁) in its plane projects to an
/// elliptic sector of area ½ θₖ (mₖ·ẑ) — the terms of Lambert's formula — and a uniform
/// point of the flat sector projects to a uniform point of the elliptic one (the map is
/// linear).
/// * If the zenith lies in the clipped polygon, the sectors all have mₖ·ẑ ≥ 0 and tile
///   D: pick one by a CDF over their areas, then t = u·θₖ, s = √v in the flat sector.
///   Exact, closed form, and inverted in closed form.
/// * Otherwise the polygon spans an azimuth range of at most π and D is
///   {(r, φ): φ₀ ≤ φ ≤ φ₁, r_in(φ) ≤ r ≤ r_out(φ)}. u₀ fixes φ through the marginal
///   CDF F(φ) = E⊥(polygon ∩ {azimuth ≤ φ}) / E⊥. Between consecutive vertex azimuths
///   the region is a wedge bounded by one near and one far edge, and each edge's share
///   is closed form (an edge with plane normal m projects to the ellipse part
///   r² = m_z²/(m_z² sin²χ + cos²χ), χ the azimuth from the edge's line of nodes, whose
///   area from χa to χb is ½|m_z|·atan2(|m_z| sin(χb − χa), cos χa cos χb + m_z² sin χa
///   sin χb)); F is inverted within its wedge by Newton's method with bisection
///   safeguard (F′ = ½(r_out² − r_in²)/E⊥) to a few ulps; u₁ gives
///   r² = r_in² + u₁(r_out² − r_in²). Where the wedges' total misses E⊥ by more than
///   1e-6 (degenerate edges), F falls back to Lambert's formula on the polygon clipped
///   by the meridian plane at φ.
///
/// In both cases the pdf is exactly cosθ/E⊥ and [`ProjectedPolygon::invert`] exists.
#[derive(Debug, Clone, PartialEq)]
pub struct ProjectedPolygon {
    frame: Frame,
    /// The clipped polygon as unit directions in the local frame, counter-clockwise
    /// seen from +Z.
    dirs: Vec<DVec3>,
    /// E⊥ of the polygon ([`crate::radiometry::polygon_irradiance`] at L = 1): the pdf's
    /// normalisation.
    e_proj: f64,
    /// E⊥ by Lambert's sum over `dirs` (within 1e-6 of `e_proj`): the total of the
    /// azimuth marginal, which is built from the same directions.
    e_dirs: f64,
    mode: Mode,
}

impl ProjectedPolygon {
    /// The sampler of `poly` seen from the receiver at `p` with normal `n`.
    ///
    /// Domain: every polygon whose projected solid angle E⊥ (from
    /// [`crate::radiometry::polygon_irradiance`], accurate for small, far and grazing
    /// shapes) is reproduced to 1e-6 by Lambert's sum over its unit directions, which
    /// the sampling map is built from; outside it (E⊥ below about 1e-10 of the
    /// polygon's solid angle bound, a sliver seen edge-on or just above the horizon)
    /// the constructor refuses rather than sample a distribution that is not cosθ/E⊥.
    ///
    /// # Errors
    /// `point: must be finite`, `normal: must be non-zero`;
    /// `polygon: below the receiver's horizon (zero projected solid angle)`;
    /// `point: sees the polygon too thin or too close to grazing to sample its projected
    /// solid angle`.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::polygon::ProjectedPolygon};
    /// // The unit square 1 above the receiver: E⊥ = 4·s·atan(s), s = X/√(1 + X²),
    /// // X = 0.5 (four corner rectangles).
    /// let square = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)];
    /// let poly = Polygon::new(square.iter().map(|&(x, y)| DVec3::new(x, y, 1.0)).collect())?;
    /// let s = ProjectedPolygon::new(DVec3::ZERO, DVec3::Z, &poly)?;
    /// let k = 0.5 / 1.25f64.sqrt();
    /// assert!((s.projected_solid_angle() - 4.0 * k * k.atan()).abs() < 1e-14);
    /// // Seen by a receiver facing down it is below the horizon.
    /// assert!(ProjectedPolygon::new(DVec3::ZERO, -DVec3::Z, &poly).is_err());
    /// # Ok::<(), steradian::Error>(())
    /// ```
    pub fn new(p: DVec3, n: DVec3, poly: &Polygon) -> Result<Self> {
        finite_vec("point", p)?;
        let frame = Frame::from_unit_normal(unit("normal", n)?);
        let local: Vec<DVec3> = poly
            .vertices()
            .iter()
            .map(|v| frame.to_local(*v - p))
            .collect();
        let clipped = clip(&local, DVec3::Z);
        let mut dirs: Vec<DVec3> = clipped
            .iter()
            .filter_map(|v| crate::geometry::try_unit(*v))
            .collect();
        dirs.dedup_by(|a, b| (*a - *b).length() < 1e-15);
        let below = || {
            Error::invalid(
                "polygon",
                "below the receiver's horizon (zero projected solid angle)",
            )
        };
        // E⊥ from the vertices themselves (edges exact, area quadrature where Lambert's
        // edge sum cancels): the sum over the unit directions below loses every digit
        // for a small, far or grazing polygon (a 1e-8 square 4 away: 5e-26 for 4.6e-18).
        let e_proj = crate::radiometry::polygon_irradiance(
            &Receiver::new(p, n)?,
            poly.vertices(),
            1.0,
            true,
        )?;
        if !(e_proj > 0.0 && e_proj.is_finite()) {
            return Err(below());
        }
        let thin = || {
            Error::invalid(
                "point",
                "sees the polygon too thin or too close to grazing to sample its projected solid angle",
            )
        };
        if dirs.len() < 3 {
            return Err(thin());
        }
        // The same E⊥ from the unit directions: it sets the marginal CDF of the azimuth
        // (which is built from the same directions), and must agree with `e_proj` for
        // the samples to follow cosθ/E⊥.
        let mut e = lambert(&dirs);
        if e < 0.0 {
            dirs.reverse();
            e = -e;
        }
        if !(e > 0.0 && e.is_finite() && (e - e_proj).abs() <= 1e-6 * e_proj) {
            return Err(thin());
        }
        let k = dirs.len();
        let zenith_inside = (0..k).all(|i| dirs[i].cross(dirs[(i + 1) % k]).z >= 0.0);
        let mode = if zenith_inside {
            let mut arcs = Vec::with_capacity(k);
            let mut acc = 0.0;
            let mut cdf = Vec::with_capacity(k);
            for i in 0..k {
                let (a, b) = (dirs[i], dirs[(i + 1) % k]);
                let m = a.cross(b).normalize_or_zero();
                let theta = angle_between(a, b);
                let w = (b - b.dot(a) * a).normalize_or_zero();
                acc += 0.5 * theta * m.z;
                cdf.push(acc);
                arcs.push((theta, w, m));
            }
            // Normalised by the running sum itself (not by E⊥ from `lambert`): a sum of
            // non-negative terms is monotone in floating point, so every entry stays in
            // [0, 1] even for a sliver whose E⊥ is subnormal and the two sums differ in
            // the 7th digit (fuzz finding 31). A sum that underflowed to 0 falls back to
            // equal sectors.
            if acc > 0.0 && acc.is_finite() {
                for c in &mut cdf {
                    *c /= acc;
                }
            } else {
                for (i, c) in cdf.iter_mut().enumerate() {
                    *c = (i + 1) as f64 / k as f64;
                }
            }
            if let Some(last) = cdf.last_mut() {
                *last = 1.0;
            }
            Mode::Sectors { cdf, arcs }
        } else {
            azimuth_mode(&dirs, e_proj)
        };
        Ok(Self {
            frame,
            dirs,
            e_proj,
            e_dirs: e,
            mode,
        })
    }

    /// The sampler's domain, as one sentence (for the estimators' descriptions).
    #[must_use]
    pub fn domain() -> &'static str {
        "pdf cos(theta)/E over any convex polygon above the horizon whose E the unit-direction map reproduces to 1e-6 (small and far ones included); refuses slivers seen edge-on or within ~1e-10 of grazing"
    }

    /// The projected solid angle E⊥ = ∫ max(0, cosθ) dω of the polygon above the
    /// horizon, in sr (the irradiance of an L = 1 emitter).
    #[must_use]
    pub fn projected_solid_angle(&self) -> f64 {
        self.e_proj
    }

    /// The frame (normal = receiver normal) in which the sampler works.
    #[must_use]
    pub fn frame(&self) -> &Frame {
        &self.frame
    }

    /// The local unit vector of azimuth φ (relative to `reference`) in the meridian plane.
    fn meridian(reference: f64, phi: f64) -> (DVec2, DVec3) {
        let (s, c) = (reference + phi).sin_cos_p();
        (DVec2::new(c, s), DVec3::new(s, -c, 0.0))
    }

    /// (F(φ)·E⊥, r_in², r_out²) for the azimuth φ: the projected solid angle of the part
    /// with azimuth ≤ φ and the radii where the meridian at φ crosses the polygon.
    fn marginal(&self, reference: f64, phi: f64) -> (f64, f64, f64) {
        let (dir, n) = Self::meridian(reference, phi);
        let part = clip(&self.dirs, n);
        let mut lo = f64::INFINITY;
        let mut hi = 0.0_f64;
        for v in &part {
            if n.dot(*v).abs() <= 1e-12 * v.length() && v.truncate().dot(dir) >= -1e-12 {
                let r2 = v.truncate().length_squared() / v.length_squared();
                lo = lo.min(r2);
                hi = hi.max(r2);
            }
        }
        if lo > hi {
            lo = hi;
        }
        let e = if part.len() >= 3 {
            lambert(&part).abs()
        } else {
            0.0
        };
        (e, lo, hi)
    }

    /// A direction (world space) with pdf cosθ/E⊥ over the clipped polygon.
    /// The pdf is 0 for a sample exactly on the horizon (valid, zero contribution).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::polygon::ProjectedPolygon};
    /// // pdf ∝ cosθ: the estimate cosθ/pdf of E⊥ (L = 1) is exact for every sample,
    /// // E⊥ = 4·s·atan(s), s = X/√(1 + X²), X = 0.5.
    /// let square = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)];
    /// let poly = Polygon::new(square.iter().map(|&(x, y)| DVec3::new(x, y, 1.0)).collect())?;
    /// let s = ProjectedPolygon::new(DVec3::ZERO, DVec3::Z, &poly)?;
    /// let k = 0.5 / 1.25f64.sqrt();
    /// for u in [[0.3, 0.7], [0.9, 0.1], [0.5, 0.5]] {
    ///     let d = s.sample(u);
    ///     assert!((d.dir.z / d.pdf - 4.0 * k * k.atan()).abs() < 1e-12);
    /// }
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn sample(&self, u: [f64; 2]) -> DirectionSample {
        let local = match &self.mode {
            Mode::Sectors { cdf, arcs } => {
                let (k, t) = pick(cdf, u[0]);
                let (theta, w, _) = arcs[k];
                let (st, ct) = (t * theta).sin_cos_p();
                let q = u[1].max(0.0).sqrt() * (ct * self.dirs[k] + st * w);
                let r2 = (q.x * q.x + q.y * q.y).min(1.0);
                DVec3::new(q.x, q.y, safe_sqrt(1.0 - r2))
            }
            Mode::Azimuth {
                reference,
                wedges: Some(w),
                ..
            } => {
                let (phi, lo, hi) = w.sample(u[0]);
                let r2 = (lo + u[1] * (hi - lo)).clamp(0.0, 1.0);
                let (dir, _) = Self::meridian(*reference, phi);
                let r = r2.sqrt();
                DVec3::new(r * dir.x, r * dir.y, safe_sqrt(1.0 - r2))
            }
            Mode::Azimuth {
                reference,
                phi0,
                phi1,
                wedges: None,
            } => {
                let (phi, lo, hi) = wedges::solve_azimuth(
                    |phi| self.marginal(*reference, phi),
                    u[0] * self.e_dirs,
                    (*phi0, *phi1),
                    0.5 * (*phi0 + *phi1),
                    (100, 0.0),
                );
                let r2 = (lo + u[1] * (hi - lo)).clamp(0.0, 1.0);
                let (dir, _) = Self::meridian(*reference, phi);
                let r = r2.sqrt();
                DVec3::new(r * dir.x, r * dir.y, safe_sqrt(1.0 - r2))
            }
        };
        DirectionSample {
            dir: self.frame.to_world(local),
            pdf: local.z / self.e_proj,
        }
    }

    /// Whether the local direction lies in the clipped polygon.
    fn contains_local(&self, d: DVec3) -> bool {
        let k = self.dirs.len();
        d.z >= 0.0 && (0..k).all(|i| self.dirs[i].cross(self.dirs[(i + 1) % k]).dot(d) >= -1e-12)
    }

    /// The pdf max(0, cosθ)/E⊥ inside the clipped polygon, 0 outside.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::polygon::ProjectedPolygon};
    /// // ∫ pdf dω = 1, as an area integral (dω = cosθₒ dA / r²) by midpoints.
    /// let square = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)];
    /// let poly = Polygon::new(square.iter().map(|&(x, y)| DVec3::new(x, y, 1.0)).collect())?;
    /// let s = ProjectedPolygon::new(DVec3::ZERO, DVec3::Z, &poly)?;
    /// let n = 200;
    /// let mid = |k: usize| (k as f64 + 0.5) / n as f64 - 0.5;
    /// let integral = (0..n * n)
    ///     .map(|i| DVec3::new(mid(i / n), mid(i % n), 1.0))
    ///     .map(|x| s.pdf(x.normalize()) * x.z / x.length().powi(3))
    ///     .sum::<f64>() / (n * n) as f64;
    /// assert!((integral - 1.0).abs() < 1e-4);
    /// let d = s.sample([0.3, 0.7]);
    /// assert!((s.pdf(d.dir) - d.pdf).abs() < 1e-12);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn pdf(&self, dir: DVec3) -> f64 {
        let d = self.frame.to_local(dir);
        if self.contains_local(d) {
            d.z.max(0.0) / self.e_proj
        } else {
            0.0
        }
    }

    /// Inverse of [`ProjectedPolygon::sample`] for a world direction; `None` outside.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::polygon::ProjectedPolygon};
    /// // A receiver tilted so that its normal misses the square (the azimuth map).
    /// let square = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)];
    /// let poly = Polygon::new(square.iter().map(|&(x, y)| DVec3::new(x, y, 1.0)).collect())?;
    /// let s = ProjectedPolygon::new(DVec3::ZERO, DVec3::new(1.0, 0.0, 1.0), &poly)?;
    /// for u in [[0.3, 0.7], [0.9, 0.1], [0.5, 0.5]] {
    ///     let back = s.invert(s.sample(u).dir).unwrap();
    ///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
    /// }
    /// assert_eq!(s.invert(-DVec3::Z), None);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn invert(&self, dir: DVec3) -> Option<[f64; 2]> {
        let d = self.frame.to_local(crate::geometry::try_unit(dir)?);
        if !self.contains_local(d) {
            return None;
        }
        match &self.mode {
            Mode::Sectors { cdf, arcs } => {
                // The sector whose azimuth range holds d.
                let k = (0..arcs.len()).find(|&i| {
                    if arcs[i].2.z <= 0.0 {
                        return false;
                    }
                    let (a, b) = (self.dirs[i], self.dirs[(i + 1) % arcs.len()]);
                    a.cross(d).z >= -1e-15 && d.cross(b).z >= -1e-15
                })?;
                let (theta, _, m) = arcs[k];
                // The flat point q in edge k's plane that projects to (d.x, d.y).
                let q = DVec3::new(d.x, d.y, -(m.x * d.x + m.y * d.y) / m.z);
                let t = if theta > 0.0 {
                    (angle_between(self.dirs[k], q) / theta).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let lo = if k == 0 { 0.0 } else { cdf[k - 1] };
                Some([lo + (cdf[k] - lo) * t, q.length_squared().min(1.0)])
            }
            Mode::Azimuth {
                reference, wedges, ..
            } => {
                let mut phi = d.y.atan2_p(d.x) - reference;
                if phi > PI {
                    phi -= TAU;
                } else if phi < -PI {
                    phi += TAU;
                }
                let (u0, lo, hi) = if let Some(w) = wedges {
                    w.invert(phi)
                } else {
                    let (f, lo, hi) = self.marginal(*reference, phi);
                    ((f / self.e_dirs).clamp(0.0, 1.0), lo, hi)
                };
                let r2 = d.x * d.x + d.y * d.y;
                let u1 = if hi > lo {
                    ((r2 - lo) / (hi - lo)).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                Some([u0, u1])
            }
        }
    }
}
