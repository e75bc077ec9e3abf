//! The azimuth map of [`super::ProjectedPolygon`] in closed form, wedge by wedge.
//!
//! With the zenith outside the (horizon-clipped, convex) polygon, every meridian
//! half-plane of azimuth φ meets it in one arc, entering through an edge nearer the
//! zenith (inner) and leaving through an outer edge (or the horizon). Between two
//! consecutive vertex azimuths these two edges do not change: the azimuth range is cut
//! into wedges, each with its inner and outer edge.
//!
//! A point of azimuth φ on the great circle with unit normal m lies at disk radius
//! r² = m_z² / (m_z² sin²χ + cos²χ), χ = φ − ψ, where ψ is the azimuth of −sign(m_z)·(m_x, m_y)
//! (so that cos χ ≥ 0 along the edge). The flat area under it,
//! ½∫ r² dφ = ½|m_z| atan(|m_z| tan χ), so from φa to φb
//!
//!   A(φa, φb) = ½|m_z| atan2(|m_z| sin(φb − φa), cos χa cos χb + m_z² sin χa sin χb),
//!
//! written with the difference φb − φa itself so that thin wedges keep their digits. The
//! marginal CDF of the azimuth is F(φ) = Σ earlier wedges + A_out(φⱼ, φ) − A_in(φⱼ, φ),
//! with F′(φ) = ½(r_out² − r_in²): Newton's method with a bisection safeguard inverts
//! it in a few steps of two sin-cos and two atan2 each (instead of clipping the polygon
//! at every step).
use crate::math::Portable as _;
use glam::DVec3;

/// A polygon edge's great circle, as the azimuth map sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Edge {
    /// |m_z| of the plane's unit normal.
    mz: f64,
    /// ψ relative to the map's reference azimuth.
    psi: f64,
    /// (cos ψ, sin ψ).
    cs: (f64, f64),
}

impl Edge {
    /// The edge from unit direction `a` to `b` (local frame, z up); `reference` is the
    /// azimuth that relative azimuths are measured from.
    fn new(a: DVec3, b: DVec3, reference: f64) -> Option<Self> {
        let m = crate::geometry::try_unit(a.cross(b))?;
        let s = if m.z >= 0.0 { -1.0 } else { 1.0 };
        let psi = if m.x == 0.0 && m.y == 0.0 {
            0.0
        } else {
            (s * m.y).atan2_p(s * m.x) - reference
        };
        let (sp, cp) = psi.sin_cos_p();
        Some(Self {
            mz: m.z.abs(),
            psi,
            cs: (cp, sp),
        })
    }

    /// (cos χ, sin χ) at relative azimuth φ.
    fn chi(self, phi: f64) -> (f64, f64) {
        self.chi_of(phi.sin_cos_p())
    }

    /// (cos χ, sin χ) from φ's (sin φ, cos φ): χ = φ − ψ by the difference formulas
    /// (absolute error a few ulps), so that one sin-cos serves both edges of a wedge.
    fn chi_of(self, (s, c): (f64, f64)) -> (f64, f64) {
        let (cp, sp) = self.cs;
        (c * cp + s * sp, s * cp - c * sp)
    }

    /// r² of the edge's great circle at the angle with (cos χ, sin χ) = (c, s).
    fn r2(self, (c, s): (f64, f64)) -> f64 {
        let den = self.mz * self.mz * s * s + c * c;
        if den > 0.0 {
            (self.mz * self.mz / den).min(1.0)
        } else {
            1.0
        }
    }

    /// ½∫ r² dφ from the angle `a` (its (cos χ, sin χ)) to `b`, `d` = φb − φa.
    fn area(self, a: (f64, f64), b: (f64, f64), d: f64) -> f64 {
        let m = self.mz;
        0.5 * m * (m * d.sin_p()).atan2_p(a.0 * b.0 + m * m * a.1 * b.1)
    }
}

/// One wedge [φ0, φ1] with its inner and outer edge.
#[derive(Debug, Clone, PartialEq)]
struct Wedge {
    phi0: f64,
    phi1: f64,
    inner: Edge,
    outer: Edge,
    /// (cos χ, sin χ) of each edge at φ0.
    at0: [(f64, f64); 2],
    /// F at φ0 (not normalised).
    before: f64,
    /// F(φ1) − F(φ0).
    mass: f64,
}

impl Wedge {
    /// F(φ) − F(φ0) and (r_in², r_out²) at φ in the wedge.
    fn eval(&self, phi: f64) -> (f64, f64, f64) {
        let sc = phi.sin_cos_p();
        let (ci, co) = (self.inner.chi_of(sc), self.outer.chi_of(sc));
        let d = phi - self.phi0;
        let g = self.outer.area(self.at0[1], co, d) - self.inner.area(self.at0[0], ci, d);
        (g, self.inner.r2(ci), self.outer.r2(co))
    }
}

/// The azimuth map cut into wedges.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Wedges {
    wedges: Vec<Wedge>,
    /// Σ masses: E⊥ of the polygon by the wedges.
    total: f64,
}

impl Wedges {
    /// The wedges of the convex polygon `dirs` (unit directions, local frame, on or above
    /// the horizon, the zenith outside), azimuths relative to `reference` with `rel`.
    /// `None` when a wedge does not have exactly one inner and one outer edge (a
    /// degenerate polygon; the caller falls back on clipping).
    pub(super) fn new(dirs: &[DVec3], reference: f64, rel: &dyn Fn(&DVec3) -> f64) -> Option<Self> {
        let k = dirs.len();
        let az: Vec<f64> = dirs.iter().map(rel).collect();
        let edges: Vec<Option<Edge>> = (0..k)
            .map(|i| Edge::new(dirs[i], dirs[(i + 1) % k], reference))
            .collect();
        let mut cuts = az.clone();
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        let mut wedges = Vec::with_capacity(cuts.len());
        let mut total = 0.0;
        for pair in cuts.windows(2) {
            let (phi0, phi1) = (pair[0], pair[1]);
            let mid = 0.5 * (phi0 + phi1);
            let mut found: Vec<(f64, Edge)> = Vec::with_capacity(2);
            for i in 0..k {
                let (a, b) = (az[i], az[(i + 1) % k]);
                if a.min(b) < mid && mid < a.max(b) {
                    let e = edges[i]?;
                    found.push((e.r2(e.chi(mid)), e));
                }
            }
            let [(ra, ea), (rb, eb)] = found[..] else {
                return None;
            };
            let (inner, outer) = if ra <= rb { (ea, eb) } else { (eb, ea) };
            let mut w = Wedge {
                phi0,
                phi1,
                inner,
                outer,
                at0: [inner.chi(phi0), outer.chi(phi0)],
                before: total,
                mass: 0.0,
            };
            w.mass = w.eval(phi1).0.max(0.0);
            total += w.mass;
            wedges.push(w);
        }
        (total > 0.0 && total.is_finite()).then_some(Self { wedges, total })
    }

    /// E⊥ by the wedges' closed forms.
    pub(super) fn total(&self) -> f64 {
        self.total
    }

    /// The relative azimuth φ with F(φ) = u·total, and (r_in², r_out²) there.
    pub(super) fn sample(&self, u: f64) -> (f64, f64, f64) {
        let target = u.clamp(0.0, 1.0) * self.total;
        let j = self
            .wedges
            .partition_point(|w| w.before + w.mass < target)
            .min(self.wedges.len() - 1);
        let w = &self.wedges[j];
        let t = target - w.before;
        let (a, b) = (w.phi0, w.phi1);
        let start = if w.mass > 0.0 {
            a + (b - a) * (t / w.mass).clamp(0.0, 1.0)
        } else {
            a
        };
        // F's rounding: a few ulps of the wedge's mass and what came before it.
        let ftol = 4.0 * f64::EPSILON * (w.before + w.mass);
        let (phi, ri, ro) = solve_azimuth(|phi| w.eval(phi), t, (a, b), start, (64, ftol));
        (phi, ri, ro.max(ri))
    }

    /// F(φ)/total and (r_in², r_out²) at relative azimuth φ (clamped to the range).
    pub(super) fn invert(&self, phi: f64) -> (f64, f64, f64) {
        let j = self
            .wedges
            .partition_point(|w| w.phi1 < phi)
            .min(self.wedges.len() - 1);
        let w = &self.wedges[j];
        let (g, ri, ro) = w.eval(phi.clamp(w.phi0, w.phi1));
        (
            ((w.before + g) / self.total).clamp(0.0, 1.0),
            ri,
            ro.max(ri),
        )
    }
}

/// The azimuth φ in [a, b] where the increasing marginal F reaches `target`, with
/// `eval(φ) = (F(φ), r_in², r_out²)` and F′ = ½(r_out² − r_in²), returned with the radii
/// there: Newton's method from `start` with a bisection safeguard, at most `steps` steps.
/// It stops at the first φ with |F(φ) − target| ≤ `ftol` (F matched to its own rounding:
/// a finer φ changes no digit of u), or once a step moves φ by under 1e-15 (relative) or
/// the bracket is that narrow (where F's rounding exceeds `ftol`).
pub(super) fn solve_azimuth(
    eval: impl Fn(f64) -> (f64, f64, f64),
    target: f64,
    (mut a, mut b): (f64, f64),
    start: f64,
    (steps, ftol): (u32, f64),
) -> (f64, f64, f64) {
    let mut phi = start;
    for _ in 0..steps {
        let (f, lo, hi) = eval(phi);
        let err = f - target;
        if err.abs() <= ftol {
            return (phi, lo, hi);
        }
        if err > 0.0 {
            b = phi;
        } else {
            a = phi;
        }
        let slope = 0.5 * (hi - lo);
        let mut next = if slope > 0.0 {
            phi - err / slope
        } else {
            f64::NAN
        };
        if !(next > a && next < b) {
            next = 0.5 * (a + b);
        }
        let done = (next - phi).abs() <= 1e-15 * (1.0 + phi.abs()) || b - a <= 1e-15;
        phi = next;
        if done {
            break;
        }
    }
    let (_, lo, hi) = eval(phi);
    (phi, lo, hi)
}

#[cfg(test)]
mod tests {
    use super::super::{Mode, ProjectedPolygon};
    use crate::geometry::Polygon;
    use glam::DVec3;

    /// Polygons whose zenith (receiver normal) lies outside: a tilted receiver under the
    /// unit square, an off-axis triangle, a pentagon cut by the horizon.
    fn cases() -> Vec<(DVec3, Polygon)> {
        let square = Polygon::new(vec![
            DVec3::new(-0.5, -0.5, 1.0),
            DVec3::new(0.5, -0.5, 1.0),
            DVec3::new(0.5, 0.5, 1.0),
            DVec3::new(-0.5, 0.5, 1.0),
        ])
        .unwrap();
        let triangle = Polygon::new(vec![
            DVec3::new(1.0, 0.2, 0.5),
            DVec3::new(2.0, 0.4, 1.5),
            DVec3::new(0.7, 1.3, 0.9),
        ])
        .unwrap();
        // In the plane z = 0.6x + 0.4y − 1, two vertices below the horizon.
        let pentagon = Polygon::new(
            [(1.2, -1.0), (2.2, -0.4), (2.0, 0.9), (1.0, 1.3), (0.6, 0.2)]
                .iter()
                .map(|&(x, y)| DVec3::new(x, y, 0.6 * x + 0.4 * y - 1.0))
                .collect(),
        )
        .unwrap();
        vec![
            (DVec3::new(1.0, 0.0, 1.0).normalize(), square),
            (DVec3::Z, triangle),
            (DVec3::Z, pentagon),
        ]
    }

    #[test]
    fn the_wedge_cdf_equals_the_clipped_polygons_lambert_sum() {
        for (k, (n, poly)) in cases().into_iter().enumerate() {
            let s = ProjectedPolygon::new(DVec3::ZERO, n, &poly).unwrap();
            let Mode::Azimuth {
                reference,
                phi0,
                phi1,
                wedges: Some(w),
            } = &s.mode
            else {
                panic!("case {k}: the azimuth map with wedges");
            };
            assert!(
                (w.total() - s.e_proj).abs() < 1e-13 * s.e_proj,
                "case {k}: {} vs E⊥ {}",
                w.total(),
                s.e_proj
            );
            for i in 0..=20 {
                let phi = phi0 + (phi1 - phi0) * f64::from(i) / 20.0;
                let (f, lo, hi) = s.marginal(*reference, phi);
                let (u, ri, ro) = w.invert(phi);
                assert!(
                    (u * w.total() - f).abs() < 1e-13 * s.e_proj,
                    "case {k} φ {phi}: F {} vs clipped {f}",
                    u * w.total()
                );
                if i > 0 && i < 20 {
                    assert!(
                        (ri - lo).abs() < 1e-12 && (ro - hi).abs() < 1e-12,
                        "case {k} φ {phi}: radii {ri} {ro} vs {lo} {hi}"
                    );
                }
                // u → φ → u (the CDF is flat where a wedge starts at a vertex, so φ
                // itself is ill-conditioned there; u is what must come back).
                let (back, ..) = w.sample(u);
                let (u2, ..) = w.invert(back);
                assert!((u2 - u).abs() < 1e-13, "case {k}: u {u} back {u2}");
                if i > 0 && i < 20 {
                    assert!((back - phi).abs() < 1e-9, "case {k}: φ {phi} back {back}");
                }
            }
        }
    }
}
