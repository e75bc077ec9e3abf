//! Uniform solid-angle sampling of a triangle seen from a point (a spherical triangle).
//!
//! Two maps of u to the same directions: [`SphericalTriangle::sample_arvo`], Arvo's 1995
//! algorithm as published ("Stratified sampling of spherical triangles"), and
//! [`SphericalTriangle::sample`], an algebraically equal form without its cancellations,
//! accurate for solid angles far below pbrt-v4's 3e-4 sr limit and up to 2π.
//!
//! Both choose first the point C′ on the arc AC such that the sub-triangle ABC′ has
//! solid angle u₀Ω, then a point on the arc from B to C′ with 1 − cos(θ_B) = u₁(1 − C′·B).
//!
//! **The stable form.** With unit vertices A, B, C (ordered so det(A, B, C) > 0),
//! C⊥ the unit vector along C − (C·A)A and C′ = cosφ A + sinφ C⊥, the Van Oosterom–
//! Strackee formula for ABC′ reduces to
//! tan(Ω′/2) = g tan(φ/2) / (k + h tan(φ/2)), with k = 1 + A·B, g = det(A, B, C⊥),
//! h = B·C⊥, so that for Ω′ = u₀Ω, ψ = Ω′/2:
//! φ/2 = atan2(k sinψ, g cosψ − h sinψ).
//! No sum of angles minus π appears (the source of Arvo's cancellation for small
//! triangles). The differences B − A and C′ − A, C′ − B are formed from the triangle's
//! edge vectors, so 1 − C′·B = |C′ − B|²/2 keeps its relative precision however small
//! the triangle. This is the same map as Arvo's (and as the stable variant of Peters
//! 2021, "BRDF importance sampling for polygonal lights", which also avoids the angle
//! sum); [`SphericalTriangle::invert`] inverts both.
//!
//! **Domain.** Both maps place C′ by the angle u₀Ω of a sub-triangle whose vertex
//! directions differ by ~√Ω: for Ω below [`SMALL_SOLID_ANGLE`] (1e-3 sr) their
//! rounding biases the samples (the stable map by 3e-10 to 2e-9 on tiny shapes, Arvo's
//! by far more: +111 % on a grazing 1e-9 rectangle). Below that solid angle both draw
//! uniform area points with their exact pdf r²/(A |cosθₒ|) instead (see
//! [`super::small`]): unbiased, not uniform in solid angle; [`SphericalTriangle::is_small`]
//! says which.
use crate::math::Portable as _;

use super::small::{SMALL_SOLID_ANGLE, SmallPlanar};
use super::{DirectionSample, triangle_solid_angle, unit_difference};
use crate::error::{Error, Result, finite_vec};
use crate::geometry::{Triangle, unit};
use crate::math::{angle_between, safe_sqrt};
use glam::DVec3;
use std::f64::consts::PI;

/// The constants of one (triangle, receiver point) pair, computed once by
/// [`SphericalTriangle::new`]; each sample then costs a few products, one sin/cos pair
/// and one atan2 (stable) or two sin/cos pairs (Arvo).
#[derive(Debug, Clone, PartialEq)]
pub struct SphericalTriangle {
    a: DVec3,
    b: DVec3,
    c: DVec3,
    b_minus_a: DVec3,
    c_perp: DVec3,
    k: f64,
    g: f64,
    h: f64,
    solid_angle: f64,
    // Arvo's constants.
    alpha: f64,
    cos_alpha: f64,
    sin_alpha: f64,
    cos_c: f64,
    arvo_area: f64,
    /// Area sampling with the exact pdf below [`super::small::SMALL_SOLID_ANGLE`].
    small: Option<Box<SmallPlanar>>,
}

impl SphericalTriangle {
    /// The spherical triangle of `tri` seen from `p`.
    ///
    /// # Errors
    /// `point: must be finite`; `point: in the plane of the triangle (zero solid angle)`;
    /// `point: at a vertex of the triangle` when P is within 1e-150 of the triangle's
    /// size from a vertex (the unit vectors of the map would underflow).
    ///
    /// ```
    /// use steradian::{geometry::Triangle, sampling::spherical_triangle::SphericalTriangle, DVec3};
    /// // One octant of the sphere: Ω = π/2.
    /// let t = Triangle::new([DVec3::X, DVec3::Y, DVec3::Z]).unwrap();
    /// let s = SphericalTriangle::new(DVec3::ZERO, &t).unwrap();
    /// assert!((s.solid_angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    pub fn new(p: DVec3, tri: &Triangle) -> Result<Self> {
        finite_vec("point", p)?;
        let [v0, v1, v2] = tri.vertices();
        let (mut a, mut b, mut c) = (v0 - p, v1 - p, v2 - p);
        let (mut e1, mut e2) = (v1 - v0, v2 - v0);
        // Scale to unit size so that no product below overflows or underflows.
        let m = a
            .abs()
            .max_element()
            .max(b.abs().max_element())
            .max(c.abs().max_element());
        if !(m.is_finite() && m > 0.0) {
            return Err(Error::invalid("point", "coordinates out of range"));
        }
        let inv = 1.0 / m;
        (a, b, c, e1, e2) = (a * inv, b * inv, c * inv, e1 * inv, e2 * inv);
        let omega = triangle_solid_angle(a, b, c);
        if !(omega > 0.0) {
            return Err(Error::invalid(
                "point",
                "in the plane of the triangle (zero solid angle)",
            ));
        }
        let small = if omega < SMALL_SOLID_ANGLE {
            SmallPlanar::triangle(p, v0, v1 - v0, v2 - v0).map(Box::new)
        } else {
            None
        };
        if e1.cross(e2).dot(a) < 0.0 {
            std::mem::swap(&mut b, &mut c);
            std::mem::swap(&mut e1, &mut e2);
        }
        // Unit vertex directions without underflow: P may sit within rounding of a
        // vertex, where |a|² underflows although a ≠ 0.
        // Within 1e-150 of the triangle's size the products of lengths in
        // `unit_difference` underflow (|a||b|(|a| + |b|) = 0 for |a| ~ 5e-324).
        let near = a.length().min(b.length()).min(c.length()) < 1e-150;
        let (false, Ok(ua), Ok(ub), Ok(uc)) =
            (near, unit("point", a), unit("point", b), unit("point", c))
        else {
            return Err(Error::invalid("point", "at a vertex of the triangle"));
        };
        // The edge form keeps B − A's digits when A and B are close; but it divides the
        // edge by |b|, so with P near a vertex (|b| ≪ |e|) its two terms cancel from
        // ~|e|/|b|. There the unit vectors are far apart (or one is tiny): subtract them.
        let (la, lb) = (a.length(), b.length());
        let direct = ub - ua;
        let b_minus_a = if direct.length() > 0.5 || la.min(lb) < 1e-4 * la.max(lb) {
            direct
        } else {
            unit_difference(a, b, e1)
        };
        let c_perp = (e2 - e2.dot(ua) * ua).normalize_or_zero();
        let k = 2.0 - 0.5 * b_minus_a.length_squared();
        let g = ua.dot(b_minus_a.cross(c_perp));
        let h = b_minus_a.dot(c_perp);
        let alpha = angle_between(ua.cross(ub), ua.cross(uc));
        let beta = angle_between(ub.cross(uc), ub.cross(ua));
        let gamma = angle_between(uc.cross(ua), uc.cross(ub));
        let (sin_alpha, cos_alpha) = alpha.sin_cos_p();
        Ok(Self {
            a: ua,
            b: ub,
            c: uc,
            b_minus_a,
            c_perp,
            k,
            g,
            h,
            solid_angle: omega,
            alpha,
            cos_alpha,
            sin_alpha,
            cos_c: ua.dot(ub),
            arvo_area: alpha + beta + gamma - PI,
            small,
        })
    }

    /// The solid angle Ω in sr (Van Oosterom–Strackee, accurate for any size).
    #[must_use]
    pub fn solid_angle(&self) -> f64 {
        self.solid_angle
    }

    /// The solid angle by Girard's angle sum α + β + γ − π, as Arvo's map uses it
    /// (loses its relative precision for small triangles; kept for comparison).
    #[must_use]
    pub fn girard_solid_angle(&self) -> f64 {
        self.arvo_area
    }

    /// Whether the triangle subtends less than [`SMALL_SOLID_ANGLE`] and is sampled by
    /// area with the exact pdf r²/(A |cosθₒ|) instead of uniformly in solid angle.
    #[must_use]
    pub fn is_small(&self) -> bool {
        self.small.is_some()
    }

    /// The domain of the maps, as one sentence.
    #[must_use]
    pub fn domain() -> &'static str {
        "uniform in solid angle for triangles of at least 1e-3 sr (stable map unbiased to ~1e-12); smaller ones by area points with the exact pdf r^2/(A cos_o)"
    }

    /// The three unit vertex directions, in the (possibly swapped) order used by the
    /// maps: det(A, B, C) > 0.
    #[must_use]
    pub fn vertices(&self) -> [DVec3; 3] {
        [self.a, self.b, self.c]
    }

    /// Uniform direction in the spherical triangle by the stable map (see the module
    /// doc); pdf = 1/Ω sr⁻¹ (below 1e-3 sr an area point, pdf r²/(A |cosθₒ|)). Finite for every u ∈ [0, 1]².
    #[must_use]
    pub fn sample(&self, u: [f64; 2]) -> DirectionSample {
        if let Some(s) = &self.small {
            return s.sample(u);
        }
        let psi = 0.5 * u[0] * self.solid_angle;
        let (sp, cp) = psi.sin_cos_p();
        let half = (self.k * sp)
            .atan2_p(self.g * cp - self.h * sp)
            .clamp(0.0, 0.5 * PI);
        let (sh, ch) = half.sin_cos_p();
        let cp_minus_a = -2.0 * sh * sh * self.a + 2.0 * sh * ch * self.c_perp;
        let cp_minus_b = cp_minus_a - self.b_minus_a;
        DirectionSample {
            dir: self.along_arc(cp_minus_b, u[1]),
            pdf: 1.0 / self.solid_angle,
        }
    }

    /// The point at 1 − cosθ = u₁(1 − C′·B) on the arc from B towards C′ = B + d.
    fn along_arc(&self, d: DVec3, u1: f64) -> DVec3 {
        // 1 − C′·B ∈ [0, 2] for unit C′, B; rounding in d (C′ − B computed without the
        // cancellation) can push |d|² past 4, and q > 2 would give a direction longer than
        // 1 (fuzz finding 27: length 1.09).
        let q = (0.5 * d.length_squared()).min(2.0);
        // Gram–Schmidt twice: when C′ is nearly opposite B (a triangle seen from within
        // rounding of its plane spans nearly a half great circle) d is nearly parallel
        // to B, one pass leaves w tilted towards B by ~ε|d|/|d⊥| and the direction
        // short by as much as 1e-8.
        let w = d - d.dot(self.b) * self.b;
        // C′ exactly opposite B (d = −2B): every great circle through B reaches it; take
        // any one rather than a zero w (a direction of length 1 − omz).
        let w = (w - w.dot(self.b) * self.b)
            .try_normalize()
            .unwrap_or_else(|| self.b.any_orthonormal_vector());
        let omz = u1 * q;
        let sin_t = safe_sqrt(omz * (2.0 - omz));
        // Unit in exact arithmetic; rescaled so that rounding in w (a triangle of
        // coordinates ~1e20 seen from nearby) cannot leave it 1e-8 off (finding 28).
        let dir = (1.0 - omz) * self.b + sin_t * w;
        crate::geometry::unit("direction", dir).unwrap_or(self.b)
    }

    /// Uniform direction by Arvo's published algorithm (with Girard's area and the
    /// quotient q of his paper); pdf = 1/Ω sr⁻¹. Clamped so that it never returns a
    /// NaN, but for small triangles (Ω ≲ 1e-4 sr) the angle-sum cancellation makes its
    /// samples drift from uniform: use [`SphericalTriangle::sample`].
    #[must_use]
    pub fn sample_arvo(&self, u: [f64; 2]) -> DirectionSample {
        if let Some(s) = &self.small {
            return s.sample(u);
        }
        let area = u[0] * self.arvo_area;
        let (s, t) = (area - self.alpha).sin_cos_p();
        let uu = t - self.cos_alpha;
        let v = s + self.sin_alpha * self.cos_c;
        let mut q = ((v * t - uu * s) * self.cos_alpha - v) / ((v * s + uu * t) * self.sin_alpha);
        if !q.is_finite() {
            q = 1.0;
        }
        let q = q.clamp(-1.0, 1.0);
        let c_hat = q * self.a + safe_sqrt(1.0 - q * q) * self.c_perp;
        let z = 1.0 - u[1] * (1.0 - c_hat.dot(self.b));
        // Twice, as in `along_arc`: C′ nearly opposite B leaves one pass tilted.
        let w = c_hat - c_hat.dot(self.b) * self.b;
        let w = (w - w.dot(self.b) * self.b)
            .try_normalize()
            .unwrap_or_else(|| self.b.any_orthonormal_vector());
        let dir = z * self.b + safe_sqrt(1.0 - z * z) * w;
        DirectionSample {
            // Arvo's map is unit only in exact arithmetic; rescaled like `sample`.
            dir: crate::geometry::unit("direction", dir).unwrap_or(self.b),
            pdf: 1.0 / self.solid_angle,
        }
    }

    /// Whether the unit direction lies in the spherical triangle (within 1e-12).
    #[must_use]
    pub fn contains(&self, dir: DVec3) -> bool {
        if let Some(s) = &self.small {
            return s.contains(dir);
        }
        let tol = -1e-12;
        self.a.cross(self.b).dot(dir) >= tol
            && self.b.cross(self.c).dot(dir) >= tol
            && self.c.cross(self.a).dot(dir) >= tol
    }

    /// The pdf of both maps: 1/Ω inside the triangle, 0 outside.
    #[must_use]
    pub fn pdf(&self, dir: DVec3) -> f64 {
        if let Some(s) = &self.small {
            return s.pdf(dir);
        }
        if self.contains(dir) {
            1.0 / self.solid_angle
        } else {
            0.0
        }
    }

    /// The u that maps to `dir` (unit) under [`SphericalTriangle::sample`] (and, in
    /// exact arithmetic, [`SphericalTriangle::sample_arvo`]); `None` outside.
    #[must_use]
    pub fn invert(&self, dir: DVec3) -> Option<[f64; 2]> {
        if let Some(s) = &self.small {
            return s.invert(dir);
        }
        let p = crate::geometry::try_unit(dir)?;
        if !self.contains(p) {
            return None;
        }
        let pb = p - self.b;
        // C′: where the great circle through B and P meets the arc AC.
        let n1 = self.b.cross(pb);
        let n2 = self.a.cross(self.c_perp);
        let Some(mut cp) = n1.cross(n2).try_normalize() else {
            return Some([0.0, 0.0]); // P = B: any u₀, u₁ = 0.
        };
        if cp.dot(self.c_perp) < 0.0 {
            cp = -cp;
        }
        let phi = cp.dot(self.c_perp).atan2_p(cp.dot(self.a));
        let (sphi, cphi) = phi.sin_cos_p();
        let sub = 2.0 * (self.g * sphi).atan2_p(self.k * (1.0 + cphi) + self.h * sphi);
        let u0 = (sub / self.solid_angle).clamp(0.0, 1.0);
        let cp_minus_b = (cp - self.a) - self.b_minus_a;
        let den = cp_minus_b.length_squared();
        let u1 = if den > 0.0 {
            (pb.length_squared() / den).clamp(0.0, 1.0)
        } else {
            0.0
        };
        Some([u0, u1])
    }
}
