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
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_triangle::SphericalTriangle};
    /// // A face of a regular tetrahedron seen from its centre: 4π/4 = π.
    /// let v = [(1.0, 1.0, 1.0), (1.0, -1.0, -1.0), (-1.0, 1.0, -1.0)].map(DVec3::from);
    /// let s = SphericalTriangle::new(DVec3::ZERO, &Triangle::new(v)?)?;
    /// assert!((s.solid_angle() - std::f64::consts::PI).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn solid_angle(&self) -> f64 {
        self.solid_angle
    }

    /// The solid angle by Girard's angle sum α + β + γ − π, as Arvo's map uses it
    /// (loses its relative precision for small triangles; kept for comparison).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_triangle::SphericalTriangle};
    /// // The octant X, Y, Z: three right angles, 3π/2 − π = π/2.
    /// let t = Triangle::new([DVec3::X, DVec3::Y, DVec3::Z])?;
    /// let s = SphericalTriangle::new(DVec3::ZERO, &t)?;
    /// assert!((s.girard_solid_angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn girard_solid_angle(&self) -> f64 {
        self.arvo_area
    }

    /// Whether the triangle subtends less than [`SMALL_SOLID_ANGLE`] and is sampled by
    /// area with the exact pdf r²/(A |cosθₒ|) instead of uniformly in solid angle.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_triangle::SphericalTriangle};
    /// // Legs 0.01 seen head-on from 10 away: Ω ≈ A/r² = 5e-5/100 = 5e-7 sr < 1e-3 sr.
    /// let (x, y) = (DVec3::new(0.01, 0.0, 10.0), DVec3::new(0.0, 0.01, 10.0));
    /// let tiny = Triangle::new([10.0 * DVec3::Z, x, y])?;
    /// let s = SphericalTriangle::new(DVec3::ZERO, &tiny)?;
    /// assert!(s.is_small() && (s.solid_angle() - 5e-7).abs() < 1e-9);
    /// let octant = Triangle::new([DVec3::X, DVec3::Y, DVec3::Z])?;
    /// assert!(!SphericalTriangle::new(DVec3::ZERO, &octant)?.is_small());
    /// # Ok::<(), steradian::Error>(())
    /// ```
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
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_triangle::SphericalTriangle};
    /// // The octant X, Y, Z: pdf 1/(π/2); by symmetry a third of the directions have z
    /// // as their largest coordinate (a 100 × 100 grid of u).
    /// let s = SphericalTriangle::new(DVec3::ZERO, &Triangle::new([DVec3::X, DVec3::Y, DVec3::Z])?)?;
    /// let mid = |k: usize| (k as f64 + 0.5) / 100.0;
    /// let grid = (0..10_000).map(|i| [mid(i / 100), mid(i % 100)]);
    /// let dirs: Vec<DirectionSample> = grid.map(|u| s.sample(u)).collect();
    /// assert!(dirs.iter().all(|d| (d.pdf - 2.0 / std::f64::consts::PI).abs() < 1e-15));
    /// let top = dirs.iter().filter(|d| d.dir.z > d.dir.x.max(d.dir.y)).count();
    /// assert!((top as f64 / 10_000.0 - 1.0 / 3.0).abs() < 5e-3);
    /// # Ok::<(), steradian::Error>(())
    /// ```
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
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_triangle::SphericalTriangle};
    /// // On a large triangle Arvo's map gives the stable map's directions.
    /// let s = SphericalTriangle::new(DVec3::ZERO, &Triangle::new([DVec3::X, DVec3::Y, DVec3::Z])?)?;
    /// for u in [[0.3, 0.7], [0.9, 0.1], [0.5, 0.5]] {
    ///     assert!((s.sample_arvo(u).dir - s.sample(u).dir).length() < 1e-12);
    ///     assert!((s.sample_arvo(u).pdf - 2.0 / std::f64::consts::PI).abs() < 1e-15);
    /// }
    /// # Ok::<(), steradian::Error>(())
    /// ```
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

    /// The constants of Arvo's map for the batched kernel (`estimate::batch::arvo`):
    /// the unit vertices A, B (in the map's order), C⊥, and α, cos α, sin α, cos c = A·B
    /// and Girard's area; `None` below [`SMALL_SOLID_ANGLE`], where the sampler draws
    /// area points instead.
    #[must_use]
    pub(crate) fn arvo_constants(&self) -> Option<([DVec3; 3], [f64; 5])> {
        if self.small.is_some() {
            return None;
        }
        Some((
            [self.a, self.b, self.c_perp],
            [
                self.alpha,
                self.cos_alpha,
                self.sin_alpha,
                self.cos_c,
                self.arvo_area,
            ],
        ))
    }

    /// Whether the unit direction lies in the spherical triangle (within 1e-12).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_triangle::SphericalTriangle};
    /// let s = SphericalTriangle::new(DVec3::ZERO, &Triangle::new([DVec3::X, DVec3::Y, DVec3::Z])?)?;
    /// assert!(s.contains(DVec3::ONE.normalize())); // the octant's centre
    /// assert!(!s.contains(DVec3::new(-1.0, 1.0, 1.0).normalize())); // another octant
    /// # Ok::<(), steradian::Error>(())
    /// ```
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
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_triangle::SphericalTriangle};
    /// use std::f64::consts::FRAC_PI_2;
    /// // ∫ pdf sinθ dθ dφ over the octant θ, φ ∈ [0, π/2] is 1 (midpoints).
    /// let s = SphericalTriangle::new(DVec3::ZERO, &Triangle::new([DVec3::X, DVec3::Y, DVec3::Z])?)?;
    /// let (n, h) = (200, FRAC_PI_2 / 200.0);
    /// let integral: f64 = (0..n * n)
    ///     .map(|i| (((i / n) as f64 + 0.5) * h, ((i % n) as f64 + 0.5) * h))
    ///     .map(|(t, p)| s.pdf(DVec3::new(t.sin() * p.cos(), t.sin() * p.sin(), t.cos())) * t.sin())
    ///     .sum::<f64>() * h * h;
    /// assert!((integral - 1.0).abs() < 1e-4);
    /// assert_eq!(s.pdf(-DVec3::X), 0.0);
    /// # Ok::<(), steradian::Error>(())
    /// ```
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
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_triangle::SphericalTriangle};
    /// let t = Triangle::new([DVec3::new(1.0, 0.0, 1.0), DVec3::new(0.0, 2.0, 1.5), DVec3::Z])?;
    /// let s = SphericalTriangle::new(DVec3::ZERO, &t)?;
    /// for u in [[0.3, 0.7], [0.9, 0.1], [0.05, 0.5]] {
    ///     let back = s.invert(s.sample(u).dir).unwrap();
    ///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
    /// }
    /// assert_eq!(s.invert(-DVec3::Z), None);
    /// # Ok::<(), steradian::Error>(())
    /// ```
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
