//! Area sampling with the exact solid-angle pdf r²/(A |cosθₒ|), the fallback of the
//! solid-angle samplers for triangles and rectangles that subtend less than
//! [`SMALL_SOLID_ANGLE`].
//!
//! The spherical-triangle and spherical-rectangle maps place a sample by an angle
//! u·Ω − k with k ≈ π: below Ω ≈ 1e-3 sr the rounding of that difference, ~ε·π/Ω
//! relative, is already above 1e-12 and it grows to a visible bias (−45 % for a
//! rectangle of side 2⁻²⁴ at distance 1). Below that solid angle the samplers draw
//! points uniformly on the shape's area instead and report the exact density of the
//! resulting direction, p(ω) = r²/(A |cosθₒ|): not uniform in solid angle, but unbiased,
//! and nearly uniform for such a small shape (the density varies by O(√Ω) across it).
//! Unlike pbrt-v4's fallback (pdf 1/Ω for area points, −64 % on a thin edge-on light),
//! the pdf is the true one.
use super::DirectionSample;
use glam::DVec3;

/// The solid angle (sr) below which the solid-angle samplers of triangles and
/// rectangles fall back to area sampling with the exact pdf.
pub const SMALL_SOLID_ANGLE: f64 = 1e-3;

/// A triangle (origin, origin + e₁, origin + e₂) or a rectangle (origin + a e₁ + b e₂,
/// a, b ∈ [0, 1]) seen from P, sampled uniformly on its area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SmallPlanar {
    /// origin − P.
    base: DVec3,
    e1: DVec3,
    e2: DVec3,
    /// Unit normal of the plane.
    m: DVec3,
    area: f64,
    triangle: bool,
}

impl SmallPlanar {
    /// The rectangle corner + a e₁ + b e₂ seen from `p`.
    pub(crate) fn rectangle(p: DVec3, corner: DVec3, e1: DVec3, e2: DVec3) -> Option<Self> {
        Self::new(p, corner, e1, e2, false)
    }

    /// The triangle (v₀, v₀ + e₁, v₀ + e₂) seen from `p`.
    pub(crate) fn triangle(p: DVec3, v0: DVec3, e1: DVec3, e2: DVec3) -> Option<Self> {
        Self::new(p, v0, e1, e2, true)
    }

    fn new(p: DVec3, origin: DVec3, e1: DVec3, e2: DVec3, triangle: bool) -> Option<Self> {
        let c = e1.cross(e2);
        let m = crate::geometry::try_unit(c)?;
        let area = if triangle { 0.5 } else { 1.0 } * m.dot(c);
        let base = origin - p;
        (area > 0.0 && area.is_finite() && m.dot(base) != 0.0).then_some(Self {
            base,
            e1,
            e2,
            m,
            area,
            triangle,
        })
    }

    /// The offset from the origin of the area point for u.
    fn offset(&self, u: [f64; 2]) -> DVec3 {
        if self.triangle {
            let s = u[0].max(0.0).sqrt();
            (s * (1.0 - u[1])) * self.e1 + (s * u[1]) * self.e2
        } else {
            u[0] * self.e1 + u[1] * self.e2
        }
    }

    /// The direction to a uniform area point and its solid-angle pdf r²/(A |cosθₒ|).
    pub(crate) fn sample(&self, u: [f64; 2]) -> DirectionSample {
        let v = self.relative_point(u);
        let Ok(dir) = crate::geometry::unit("dir", v) else {
            return DirectionSample {
                dir: -self.m,
                pdf: 0.0,
            };
        };
        DirectionSample {
            dir,
            pdf: self.density(dir),
        }
    }

    /// r²/(A |cosθₒ|) for the ray along the unit `dir`, r its distance to the plane.
    fn density(&self, dir: DVec3) -> f64 {
        let cos_o = self.m.dot(dir).abs();
        let r = self.m.dot(self.base).abs() / cos_o;
        let pdf = r * r / (self.area * cos_o);
        if pdf.is_finite() { pdf } else { 0.0 }
    }

    /// Coordinates (a, b) with hit − origin = a e₁ + b e₂ of the ray along `dir`.
    fn coordinates(&self, dir: DVec3) -> Option<(f64, f64)> {
        let md = self.m.dot(dir);
        let t = self.m.dot(self.base) / md;
        if !(t > 0.0 && t.is_finite()) {
            return None;
        }
        let o = t * dir - self.base;
        let (g11, g12, g22) = (
            self.e1.dot(self.e1),
            self.e1.dot(self.e2),
            self.e2.dot(self.e2),
        );
        let det = g11 * g22 - g12 * g12;
        let (o1, o2) = (o.dot(self.e1), o.dot(self.e2));
        Some(((o1 * g22 - o2 * g12) / det, (o2 * g11 - o1 * g12) / det))
    }

    /// Whether the ray along the unit `dir` hits the shape (within 1e-9 of its size).
    pub(crate) fn contains(&self, dir: DVec3) -> bool {
        let tol = 1e-9;
        self.coordinates(dir).is_some_and(|(a, b)| {
            if self.triangle {
                a >= -tol && b >= -tol && a + b <= 1.0 + tol
            } else {
                a >= -tol && b >= -tol && a <= 1.0 + tol && b <= 1.0 + tol
            }
        })
    }

    /// The pdf of [`SmallPlanar::sample`]: r²/(A |cosθₒ|) towards the shape, else 0.
    pub(crate) fn pdf(&self, dir: DVec3) -> f64 {
        match crate::geometry::try_unit(dir) {
            Some(d) if self.contains(d) => self.density(d),
            _ => 0.0,
        }
    }

    /// The u that [`SmallPlanar::sample`] maps to `dir`; `None` when the ray misses.
    pub(crate) fn invert(&self, dir: DVec3) -> Option<[f64; 2]> {
        let d = crate::geometry::try_unit(dir)?;
        if !self.contains(d) {
            return None;
        }
        let (a, b) = self.coordinates(d)?;
        let (a, b) = (a.max(0.0), b.max(0.0));
        Some(if self.triangle {
            let s = (a + b).min(1.0);
            [s * s, if s > 0.0 { (b / s).min(1.0) } else { 0.0 }]
        } else {
            [a.min(1.0), b.min(1.0)]
        })
    }

    /// The area point for u, relative to P.
    pub(crate) fn relative_point(&self, u: [f64; 2]) -> DVec3 {
        self.base + self.offset(u)
    }
}
