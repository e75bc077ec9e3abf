//! Solid-angle and projected-solid-angle sampling of a planar convex polygon.
//!
//! * [`SolidAnglePolygon`]: the fan (v₀, vₖ, vₖ₊₁) of spherical triangles, one picked by
//!   a CDF over their solid angles, then sampled by the stable map of
//!   [`SphericalTriangle::sample`] (the scheme of Peters 2021, "BRDF importance sampling
//!   for polygonal lights", TOG 40(4), for solid angle); pdf = 1/Ω.
//! * [`ProjectedPolygon`]: directions with pdf = cosθ / E⊥ over the polygon clipped to the
//!   receiver's horizon, E⊥ = ∫ max(0, cosθ) dω its projected solid angle, so that an
//!   unoccluded uniform Lambertian polygon is estimated with zero variance. This is an
//!   exact alternative to Peters' algorithm with the same pdf, described there.
use super::DirectionSample;
use super::area::pick;
use super::spherical_triangle::SphericalTriangle;
use crate::error::{Error, Result, finite_vec};
use crate::geometry::{Polygon, Triangle};
use glam::DVec3;

#[path = "polygon_projected.rs"]
mod projected;
pub use projected::ProjectedPolygon;

/// Uniform solid-angle sampling of a convex polygon seen from a point.
#[derive(Debug, Clone, PartialEq)]
pub struct SolidAnglePolygon {
    triangles: Vec<SphericalTriangle>,
    cdf: Vec<f64>,
    solid_angle: f64,
}

impl SolidAnglePolygon {
    /// The fan of spherical triangles of `poly` seen from `p` (fan triangles of zero
    /// area, from collinear vertices, are left out): from vertex 0, or about the foot of
    /// the perpendicular from P when P lies over a diagonal of that fan within rounding
    /// of the plane. Ω is [`crate::solid_angle::polygon`]'s, in (0, 2π]; the fan's
    /// triangles must add up to it within 1e-6 relative.
    ///
    /// # Errors
    /// `point: must be finite`; `point: in the plane of the polygon (zero solid angle)`
    /// (on the shape, or in its plane outside it); `point: too close to the plane of the
    /// polygon to sample its solid angle` when neither fan reproduces Ω (P within
    /// rounding of the plane and of an edge or diagonal).
    ///
    /// ```
    /// use steradian::{geometry::Polygon, sampling::polygon::SolidAnglePolygon, DVec3};
    /// let sq = Polygon::new(vec![
    ///     DVec3::new(-0.5, -0.5, 1.0), DVec3::new(0.5, -0.5, 1.0),
    ///     DVec3::new(0.5, 0.5, 1.0), DVec3::new(-0.5, 0.5, 1.0),
    /// ]).unwrap();
    /// let s = SolidAnglePolygon::new(DVec3::ZERO, &sq).unwrap();
    /// assert!((s.solid_angle() - 4.0 * 0.2f64.asin()).abs() < 1e-15);
    /// ```
    pub fn new(p: DVec3, poly: &Polygon) -> Result<Self> {
        finite_vec("point", p)?;
        let in_plane = || Error::invalid("point", "in the plane of the polygon (zero solid angle)");
        // The reference Ω: `solid_angle::polygon`, in [0, 2π] for every P off the shape.
        let total = crate::solid_angle::polygon(p, poly).map_err(|_| in_plane())?;
        if !(total > 0.0 && total.is_finite()) {
            return Err(in_plane());
        }
        let v = poly.vertices();
        let n = poly.normal();
        let h = (p - v[0]).dot(n);
        let foot = p - h * n;
        // P lies |h| above the apex F of every foot-fan triangle: below 1e-150 of the
        // polygon's size the unit vectors of the spherical-triangle map underflow.
        let foot_fan = h.abs() > 1e-150 * crate::math::scale_of(&[v[0] - foot, v[1] - foot]);
        // The fan from vertex 0, else (P over one of its diagonals, within rounding of the
        // plane, where its pieces lose their digits) the fan about the foot of P.
        let fans = [
            (
                v[0],
                (1..v.len() - 1)
                    .map(|k| [v[k], v[k + 1]])
                    .collect::<Vec<_>>(),
            ),
            (
                foot,
                (0..v.len()).map(|k| [v[k], v[(k + 1) % v.len()]]).collect(),
            ),
        ];
        for (i, (apex, edges)) in fans.into_iter().enumerate() {
            if i == 1 && !foot_fan {
                break;
            }
            let mut triangles = Vec::with_capacity(edges.len());
            for [a, b] in edges {
                let Ok(t) = Triangle::new([apex, a, b]) else {
                    continue;
                };
                if let Ok(st) = SphericalTriangle::new(p, &t) {
                    triangles.push(st);
                }
            }
            let sum: f64 = triangles.iter().map(SphericalTriangle::solid_angle).sum();
            // The fan must reproduce the reference Ω (to 1e-6 relative) or it is not used.
            if triangles.is_empty() || !((sum - total).abs() <= 1e-6 * total) {
                continue;
            }
            let mut acc = 0.0;
            let mut cdf: Vec<f64> = triangles
                .iter()
                .map(|t| {
                    acc += t.solid_angle();
                    acc / sum
                })
                .collect();
            if let Some(last) = cdf.last_mut() {
                *last = 1.0;
            }
            return Ok(Self {
                triangles,
                cdf,
                solid_angle: total,
            });
        }
        Err(Error::invalid(
            "point",
            "too close to the plane of the polygon to sample its solid angle",
        ))
    }

    /// The solid angle Ω ([`crate::solid_angle::polygon`]).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::polygon::SolidAnglePolygon};
    /// // A regular hexagon (R = 1, apothem a = √3/2) at h = 1 on its axis:
    /// // Ω = 2π − 2n·asin(sin(π/n)·h/√(h² + a²)), n = 6.
    /// let hex: Vec<DVec3> = (0..6)
    ///     .map(|k| (k as f64 * std::f64::consts::FRAC_PI_3).sin_cos())
    ///     .map(|(s, c)| DVec3::new(c, s, 1.0))
    ///     .collect();
    /// let s = SolidAnglePolygon::new(DVec3::ZERO, &Polygon::new(hex)?)?;
    /// let exact = std::f64::consts::TAU - 12.0 * (0.5 / 1.75f64.sqrt()).asin();
    /// assert!((s.solid_angle() - exact).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn solid_angle(&self) -> f64 {
        self.solid_angle
    }

    /// The sampler's domain, as one sentence (for the estimators' descriptions).
    #[must_use]
    pub fn domain() -> &'static str {
        "uniform in solid angle over a fan of spherical triangles for pieces of at least 1e-3 sr; smaller pieces by area points with the exact pdf; refuses P within rounding of the plane and an edge"
    }

    /// Uniform direction: u₀ picks a fan triangle by the CDF (rescaled within it),
    /// then the stable spherical-triangle map; pdf = 1/Ω.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::polygon::SolidAnglePolygon};
    /// // Uniform in solid angle: the share of rays through the unit square inside the
    /// // hexagon (R = 1) at h = 1 is Ω_square/Ω_hex, Ω_square = 4·asin(1/5).
    /// let hex: Vec<DVec3> = (0..6)
    ///     .map(|k| (k as f64 * std::f64::consts::FRAC_PI_3).sin_cos())
    ///     .map(|(s, c)| DVec3::new(c, s, 1.0))
    ///     .collect();
    /// let s = SolidAnglePolygon::new(DVec3::ZERO, &Polygon::new(hex)?)?;
    /// let n = 200;
    /// let hits = (0..n * n)
    ///     .map(|i| s.sample([((i / n) as f64 + 0.5) / n as f64, ((i % n) as f64 + 0.5) / n as f64]))
    ///     .filter(|d| (d.dir.x / d.dir.z).abs() < 0.5 && (d.dir.y / d.dir.z).abs() < 0.5)
    ///     .count();
    /// let share = 4.0 * 0.2f64.asin() / s.solid_angle();
    /// assert!((hits as f64 / (n * n) as f64 - share).abs() < 5e-3);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn sample(&self, u: [f64; 2]) -> DirectionSample {
        let (k, u0) = pick(&self.cdf, u[0]);
        let s = self.triangles[k].sample([u0, u[1]]);
        DirectionSample {
            dir: unit_or_self(s.dir),
            pdf: self.piece_pdf(k, s.pdf),
        }
    }

    /// The pdf of a direction drawn from fan triangle k with that triangle's own pdf
    /// `own`: 1/Ω, or (Ωₖ/Ω)·own for a triangle sampled by area (below 1e-3 sr).
    fn piece_pdf(&self, k: usize, own: f64) -> f64 {
        if self.triangles[k].is_small() {
            let lo = if k == 0 { 0.0 } else { self.cdf[k - 1] };
            (self.cdf[k] - lo) * own
        } else {
            1.0 / self.solid_angle
        }
    }

    /// The fan's spherical triangles and the CDF over their solid angles that picks one
    /// (for the batched kernels).
    #[must_use]
    pub(crate) fn pieces(&self) -> (&[SphericalTriangle], &[f64]) {
        (&self.triangles, &self.cdf)
    }

    /// Uniform direction as [`SolidAnglePolygon::sample`] but with Arvo's 1995 map in
    /// the chosen triangle (the `spherical-triangle-arvo` estimator); pdf = 1/Ω.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::polygon::SolidAnglePolygon};
    /// // On a large polygon Arvo's map gives the stable map's directions and pdf 1/Ω.
    /// let hex: Vec<DVec3> = (0..6)
    ///     .map(|k| (k as f64 * std::f64::consts::FRAC_PI_3).sin_cos())
    ///     .map(|(s, c)| DVec3::new(c, s, 1.0))
    ///     .collect();
    /// let s = SolidAnglePolygon::new(DVec3::ZERO, &Polygon::new(hex)?)?;
    /// for u in [[0.3, 0.7], [0.9, 0.1], [0.5, 0.5]] {
    ///     assert!((s.sample_arvo(u).dir - s.sample(u).dir).length() < 1e-12);
    ///     assert!((s.sample_arvo(u).pdf - 1.0 / s.solid_angle()).abs() < 1e-15);
    /// }
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn sample_arvo(&self, u: [f64; 2]) -> DirectionSample {
        let (k, u0) = pick(&self.cdf, u[0]);
        let s = self.triangles[k].sample_arvo([u0, u[1]]);
        DirectionSample {
            dir: unit_or_self(s.dir),
            pdf: self.piece_pdf(k, s.pdf),
        }
    }

    /// The pdf: 1/Ω inside the polygon's spherical image (for fan triangles below
    /// 1e-3 sr, sampled by area, (Ωₖ/Ω) r²/(Aₖ |cosθₒ|)), 0 outside.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::polygon::SolidAnglePolygon};
    /// // ∫ pdf dω = 1 over the unit square 1 above P, as an area integral
    /// // (dω = cosθₒ dA / r²) by midpoints.
    /// let square = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)];
    /// let poly = Polygon::new(square.iter().map(|&(x, y)| DVec3::new(x, y, 1.0)).collect())?;
    /// let s = SolidAnglePolygon::new(DVec3::ZERO, &poly)?;
    /// let n = 200;
    /// let mid = |k: usize| (k as f64 + 0.5) / n as f64 - 0.5;
    /// let integral = (0..n * n)
    ///     .map(|i| DVec3::new(mid(i / n), mid(i % n), 1.0))
    ///     .map(|x| s.pdf(x.normalize()) * x.z / x.length().powi(3))
    ///     .sum::<f64>() / (n * n) as f64;
    /// assert!((integral - 1.0).abs() < 1e-4);
    /// assert_eq!(s.pdf(-DVec3::Z), 0.0);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn pdf(&self, dir: DVec3) -> f64 {
        match self.triangles.iter().position(|t| t.contains(dir)) {
            Some(k) => self.piece_pdf(k, self.triangles[k].pdf(dir)),
            None => 0.0,
        }
    }

    /// Inverse of [`SolidAnglePolygon::sample`]; `None` outside.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::polygon::SolidAnglePolygon};
    /// let hex: Vec<DVec3> = (0..6)
    ///     .map(|k| (k as f64 * std::f64::consts::FRAC_PI_3).sin_cos())
    ///     .map(|(s, c)| DVec3::new(c, s, 1.0))
    ///     .collect();
    /// let s = SolidAnglePolygon::new(DVec3::new(0.3, -0.2, 0.0), &Polygon::new(hex)?)?;
    /// for u in [[0.3, 0.7], [0.9, 0.1], [0.55, 0.5]] {
    ///     let back = s.invert(s.sample(u).dir).unwrap();
    ///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
    /// }
    /// assert_eq!(s.invert(-DVec3::Z), None);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn invert(&self, dir: DVec3) -> Option<[f64; 2]> {
        let k = self.triangles.iter().position(|t| t.contains(dir))?;
        let [a, b] = self.triangles[k].invert(dir)?;
        let lo = if k == 0 { 0.0 } else { self.cdf[k - 1] };
        Some([lo + (self.cdf[k] - lo) * a, b])
    }
}

/// The direction rescaled to unit length (a fan triangle of a huge polygon seen nearly
/// edge-on can give a direction off unit length by ~1e-8); unchanged when it is zero or
/// not finite.
fn unit_or_self(d: DVec3) -> DVec3 {
    crate::geometry::unit("direction", d).unwrap_or(d)
}
