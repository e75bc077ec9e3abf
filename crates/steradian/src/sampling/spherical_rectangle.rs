//! Uniform solid-angle sampling of a rectangle seen from a point, by the
//! area-preserving parametrization of Ureña, Fajardo and King 2013 ("An
//! area-preserving parametrization for spherical rectangles", EGSR).
//!
//! In the rectangle's frame (x along e₁, y along e₂, z towards P's side flipped so
//! that the rectangle lies in the plane z = z₀ < 0), the rectangle spans
//! [x₀, x₁] × [y₀, y₁]. u₀ fixes the abscissa x_u such that the sub-rectangle
//! [x₀, x_u] × [y₀, y₁] has solid angle u₀Ω; u₁ is then uniform in
//! h = y/√(x_u² + z₀² + y²) between its values at y₀ and y₁.
//!
//! Robustness beyond the paper (and pbrt-v4, which falls back to area sampling below
//! Ω = 1e-3 sr and so biases thin lights): the corner angles are taken with atan2
//! ([`angle_between`]), never acos, and the solid angle Ω — used both for the pdf and
//! as the span of the sub-rectangle angle — is [`crate::solid_angle::rectangle`]'s
//! (Van Oosterom–Strackee over a fan about the foot of P), accurate for tiny and thin
//! rectangles and in [0, 2π] even for P within rounding of the rectangle's plane; x_u and y_v are clamped to the
//! rectangle so that no sample leaves it and none is a NaN.
//!
//! Domain: the map is used for Ω ≥ [`SMALL_SOLID_ANGLE`] (1e-3 sr), where it is
//! unbiased to ~1e-12; its angle u₀Ω − k (k ≈ π) rounds to ~ε·π/Ω relative, which
//! biases smaller rectangles (−0.19 % at side 2⁻²⁰ seen from 1, −45 % at 2⁻²⁴). Below
//! that solid angle the sampler draws uniform area points with their exact pdf
//! r²/(A |cosθₒ|) (see [`super::small`]): unbiased, but not uniform in solid angle.
use crate::math::Portable as _;

use super::DirectionSample;
use super::small::{SMALL_SOLID_ANGLE, SmallPlanar};
use crate::error::{Error, Result, finite_vec};
use crate::geometry::Rectangle;
use crate::math::{angle_between, safe_sqrt};
use glam::DVec3;
use std::f64::consts::TAU;

/// The constants of one (rectangle, receiver point) pair, computed once by
/// [`SphericalRectangle::new`]; a sample then costs one sin/cos pair and three
/// square roots.
#[derive(Debug, Clone, PartialEq)]
pub struct SphericalRectangle {
    o: DVec3,
    x: DVec3,
    y: DVec3,
    z: DVec3,
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    z0: f64,
    z0sq: f64,
    b0: f64,
    b1: f64,
    /// g₂ + g₃, the fixed corner angles.
    k: f64,
    n0: DVec3,
    solid_angle: f64,
    /// The power of two the local coordinates are measured in.
    len: f64,
    /// Area sampling with the exact pdf below [`super::small::SMALL_SOLID_ANGLE`].
    small: Option<Box<SmallPlanar>>,
}

impl SphericalRectangle {
    /// The spherical rectangle of `rect` seen from `p`.
    ///
    /// # Errors
    /// `point: must be finite`; `point: in the plane of the rectangle (zero solid angle)`;
    /// `point: too close to the plane of the rectangle to sample its solid angle`;
    /// `point: coordinates out of range` when its distance overflows.
    ///
    /// ```
    /// use steradian::{geometry::Rectangle, sampling::spherical_rectangle::SphericalRectangle, DVec3};
    /// // Unit square centred 1 above P: Ω = 4 asin(1/5).
    /// let r = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::X, DVec3::Y]).unwrap();
    /// let s = SphericalRectangle::new(DVec3::ZERO, &r).unwrap();
    /// assert!((s.solid_angle() - 4.0 * 0.2f64.asin()).abs() < 1e-15);
    /// ```
    pub fn new(p: DVec3, rect: &Rectangle) -> Result<Self> {
        finite_vec("point", p)?;
        let [e1, e2] = rect.edges();
        let (exl, eyl) = (e1.length(), e2.length());
        let x = e1 / exl;
        let y = (e2 - e2.dot(x) * x).normalize();
        let mut z = x.cross(y);
        let d = rect.corner() - p;
        let mut z0 = d.dot(z);
        if z0 > 0.0 {
            z = -z;
            z0 = -z0;
        }
        let (x0, y0) = (d.dot(x), d.dot(y));
        let (x1, y1) = (x0 + exl, y0 + eyl);
        // The map squares local lengths (x_u² + z₀² + y²): keep them near 1 by a power of
        // two (P may be 1e160 away, or 1e-160 close); `len` converts back.
        let m = x0
            .abs()
            .max(x1.abs())
            .max(y0.abs())
            .max(y1.abs())
            .max(z0.abs());
        let len = if m > 1e-60 && m < 1e60 {
            1.0
        } else if m.is_finite() && m > 0.0 {
            2f64.powi(m.log2_p().floor() as i32)
        } else {
            return Err(Error::invalid("point", "coordinates out of range"));
        };
        let (x0, x1, y0, y1, z0) = (x0 / len, x1 / len, y0 / len, y1 / len, z0 / len);
        let v00 = DVec3::new(x0, y0, z0);
        let v01 = DVec3::new(x0, y1, z0);
        let v10 = DVec3::new(x1, y0, z0);
        let v11 = DVec3::new(x1, y1, z0);
        // Ω from the polygon fan of `solid_angle` (about the foot of P when it falls
        // inside): the two halves split at a diagonal would each lose all digits for P
        // within rounding of the plane above that diagonal (up to 3π in sum).
        let omega = crate::solid_angle::rectangle(p, rect).unwrap_or(0.0);
        if !(omega > 0.0 && omega.is_finite() && z0 < 0.0) {
            return Err(Error::invalid(
                "point",
                "in the plane of the rectangle (zero solid angle)",
            ));
        }
        let n0 = v00.cross(v10).normalize();
        let n2 = v11.cross(v01).normalize();
        let n3 = v01.cross(v00).normalize();
        let g2 = angle_between(-n2, n3);
        let g3 = angle_between(-n3, n0);
        // Below 1e-3 sr the map's u·Ω − k (k ≈ π) rounds to ~ε·π/Ω relative: area
        // sampling with the exact pdf instead (see `small`).
        // e1, e2: the exact edges from above.
        let small = if omega < SMALL_SOLID_ANGLE {
            SmallPlanar::rectangle(p, rect.corner(), e1, e2).map(Box::new)
        } else {
            None
        };
        // Within rounding of the plane the edge-plane normals are not defined: the map
        // cannot be set up (the solid angle is then negligible, below ~1e-280 sr).
        if small.is_none()
            && !(n0.is_finite() && n2.is_finite() && n3.is_finite() && (g2 + g3).is_finite())
        {
            return Err(Error::invalid(
                "point",
                "too close to the plane of the rectangle to sample its solid angle",
            ));
        }
        Ok(Self {
            o: p,
            x,
            y,
            z,
            x0,
            x1,
            y0,
            y1,
            z0,
            z0sq: z0 * z0,
            b0: n0.z,
            b1: n2.z,
            k: g2 + g3,
            n0,
            solid_angle: omega,
            len,
            small,
        })
    }

    /// The solid angle Ω in sr.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_rectangle::SphericalRectangle};
    /// // A 2 × 2 square centred 1 above P is a cube face: Ω = 4π/6.
    /// let face = Rectangle::new(DVec3::new(-1.0, -1.0, 1.0), [2.0 * DVec3::X, 2.0 * DVec3::Y])?;
    /// let s = SphericalRectangle::new(DVec3::ZERO, &face)?;
    /// assert!((s.solid_angle() - 4.0 * std::f64::consts::PI / 6.0).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn solid_angle(&self) -> f64 {
        self.solid_angle
    }

    /// The sampler's domain, as one sentence (for the estimators' descriptions).
    #[must_use]
    pub fn domain() -> &'static str {
        "uniform in solid angle (Urena et al. 2013) for rectangles of at least 1e-3 sr, unbiased to ~1e-12; smaller ones by area points with the exact pdf r^2/(A cos_o)"
    }

    /// The point on the rectangle for u (Ureña et al. 2013, Algorithm 1); uniform in
    /// solid angle with pdf 1/Ω sr⁻¹.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_rectangle::SphericalRectangle};
    /// // u₀ cuts the sub-rectangle [x₀, x_u] × [y₀, y₁] of solid angle u₀Ω.
    /// let corner = DVec3::new(-0.5, -0.5, 1.0);
    /// let r = Rectangle::new(corner, [DVec3::X, DVec3::Y])?;
    /// let s = SphericalRectangle::new(DVec3::ZERO, &r)?;
    /// let x_u = s.sample_point([0.3, 0.6]).x;
    /// let sub = Rectangle::new(corner, [(x_u + 0.5) * DVec3::X, DVec3::Y])?;
    /// assert!((sub.solid_angle(DVec3::ZERO)? - 0.3 * s.solid_angle()).abs() < 1e-12);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn sample_point(&self, u: [f64; 2]) -> DVec3 {
        if let Some(s) = &self.small {
            return self.o + s.relative_point(u);
        }
        let au = u[0] * self.solid_angle - self.k;
        let (sa, ca) = au.sin_cos_p();
        let fu = (ca * self.b0 - self.b1) / sa;
        // √(fu² + b₀²) without hypot: fu is finite or caught below, and hypot is slow.
        #[allow(clippy::imprecise_flops)]
        let cu = (1.0 / (fu * fu + self.b0 * self.b0).sqrt()).copysign(fu);
        let cu = if cu.is_finite() {
            cu.clamp(-1.0 + 1e-16, 1.0 - 1e-16)
        } else {
            0.0
        };
        let xu = (-(cu * self.z0) / safe_sqrt(1.0 - cu * cu)).clamp(self.x0, self.x1);
        let dd2 = xu * xu + self.z0sq;
        let (h0, h1) = (sine(self.y0, dd2), sine(self.y1, dd2));
        let hv = h0 + u[1] * (h1 - h0);
        let hv2 = hv * hv;
        let yv = if hv2 < 1.0 {
            (hv * dd2.sqrt() / ((1.0 - hv) * (1.0 + hv)).sqrt()).clamp(self.y0, self.y1)
        } else {
            self.y1
        };
        self.o + (xu * self.x + yv * self.y + self.z0 * self.z) * self.len
    }

    /// The sampled direction and its pdf 1/Ω (r²/(A |cosθₒ|) below 1e-3 sr).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_rectangle::SphericalRectangle};
    /// // The unit square 1 above P: pdf 1/Ω with Ω = 4·asin(1/5); every ray hits it.
    /// let r = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::X, DVec3::Y])?;
    /// let s = SphericalRectangle::new(DVec3::ZERO, &r)?;
    /// for u in [[0.3, 0.6], [0.99, 0.01], [0.5, 0.5]] {
    ///     let d = s.sample(u);
    ///     assert!((d.pdf - 1.0 / (4.0 * 0.2f64.asin())).abs() < 1e-14);
    ///     let hit = d.dir / d.dir.z; // where the ray meets z = 1
    ///     assert!(hit.x.abs() <= 0.5 + 1e-12 && hit.y.abs() <= 0.5 + 1e-12);
    /// }
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn sample(&self, u: [f64; 2]) -> DirectionSample {
        if let Some(s) = &self.small {
            return s.sample(u);
        }
        // The clamps keep the point on the rectangle; should rounding still leave a
        // vector that cannot be normalised (P within rounding of a corner), take the
        // direction to the rectangle's centre, which lies inside the spherical rectangle.
        let centre = DVec3::new(
            0.5 * (self.x0 + self.x1),
            0.5 * (self.y0 + self.y1),
            self.z0,
        );
        // `unit` scales by the largest component first: `try_normalize` of a vector of
        // size ~1e-160 squares it into the subnormals and is off by up to 1e-5.
        let dir = crate::geometry::unit("dir", self.sample_point(u) - self.o)
            .or_else(|_| {
                crate::geometry::unit(
                    "dir",
                    centre.x * self.x + centre.y * self.y + centre.z * self.z,
                )
            })
            .unwrap_or(-self.z);
        DirectionSample {
            dir,
            pdf: 1.0 / self.solid_angle,
        }
    }

    /// The prepared constants for the batched kernel (`estimate::batch::rectangle`):
    /// the local frame (x, y, z), the bounds x₀, x₁, y₀, y₁, z₀ (in units of a power of
    /// two, so of order 1), b₀, b₁, k and Ω; `None` below [`SMALL_SOLID_ANGLE`], where
    /// the sampler draws area points instead.
    #[must_use]
    pub(crate) fn batch_constants(&self) -> Option<([DVec3; 3], [f64; 9])> {
        if self.small.is_some() {
            return None;
        }
        Some((
            [self.x, self.y, self.z],
            [
                self.x0,
                self.x1,
                self.y0,
                self.y1,
                self.z0,
                self.b0,
                self.b1,
                self.k,
                self.solid_angle,
            ],
        ))
    }

    /// Local (x, y) where the ray from P along `dir` meets the rectangle's plane, if it
    /// does (in front of P).
    fn hit(&self, dir: DVec3) -> Option<(f64, f64)> {
        let dz = dir.dot(self.z);
        if !(dz < 0.0) {
            return None;
        }
        let t = self.z0 / dz;
        Some((t * dir.dot(self.x), t * dir.dot(self.y)))
    }

    /// Whether the ray from P along `dir` hits the rectangle (bounds within 1e-12 of
    /// the rectangle's size).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_rectangle::SphericalRectangle};
    /// let r = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::X, DVec3::Y])?;
    /// let s = SphericalRectangle::new(DVec3::ZERO, &r)?;
    /// assert!(s.contains(DVec3::new(0.4, -0.4, 1.0).normalize())); // meets z = 1 inside
    /// assert!(!s.contains(DVec3::new(0.6, 0.0, 1.0).normalize())); // beyond the edge x = 0.5
    /// assert!(!s.contains(-DVec3::Z)); // away from the plane
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn contains(&self, dir: DVec3) -> bool {
        if let Some(s) = &self.small {
            return crate::geometry::try_unit(dir).is_some_and(|d| s.contains(d));
        }
        let tol = 1e-12 * (self.x1 - self.x0).max(self.y1 - self.y0);
        self.hit(dir).is_some_and(|(x, y)| {
            x >= self.x0 - tol && x <= self.x1 + tol && y >= self.y0 - tol && y <= self.y1 + tol
        })
    }

    /// The pdf: 1/Ω for directions towards the rectangle (r²/(A |cosθₒ|) below
    /// 1e-3 sr), else 0.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_rectangle::SphericalRectangle};
    /// // ∫ pdf dω = 1, as an area integral (dω = cosθₒ dA / r²) by midpoints.
    /// let r = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::X, DVec3::Y])?;
    /// let s = SphericalRectangle::new(DVec3::ZERO, &r)?;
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
        if let Some(s) = &self.small {
            return s.pdf(dir);
        }
        if self.contains(dir) {
            1.0 / self.solid_angle
        } else {
            0.0
        }
    }

    /// The u that [`SphericalRectangle::sample`] maps to `dir`; `None` when the ray
    /// misses the rectangle. u₀ is the sub-rectangle's angle sum g₀′ + g₁′ + g₂ + g₃ − 2π
    /// over Ω, u₁ = (h − h₀)/(h₁ − h₀).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::spherical_rectangle::SphericalRectangle};
    /// let r = Rectangle::new(DVec3::new(-1.0, 0.0, 2.0), [DVec3::X, DVec3::new(0.0, 2.0, 1.0)])?;
    /// let s = SphericalRectangle::new(DVec3::ZERO, &r)?;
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
        if !self.contains(dir) {
            return None;
        }
        let (xu, yv) = self.hit(dir)?;
        let xu = xu.clamp(self.x0, self.x1);
        let yv = yv.clamp(self.y0, self.y1);
        let v10 = DVec3::new(xu, self.y0, self.z0);
        let v11 = DVec3::new(xu, self.y1, self.z0);
        let v01 = DVec3::new(self.x0, self.y1, self.z0);
        let n1 = v10.cross(v11).normalize_or_zero();
        let n2 = v11.cross(v01).normalize_or_zero();
        let au = angle_between(-self.n0, n1) + angle_between(-n1, n2) - TAU;
        let u0 = ((au + self.k) / self.solid_angle).clamp(0.0, 1.0);
        let dd2 = xu * xu + self.z0sq;
        let (h0, h1) = (sine(self.y0, dd2), sine(self.y1, dd2));
        let hv = sine(yv, dd2);
        let u1 = if h1 > h0 {
            ((hv - h0) / (h1 - h0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        Some([u0, u1])
    }
}

/// y/√(d² + y²), the sine of the elevation of (x_u, y) seen along the plane; 0 for y = 0
/// even when d² underflows to 0 (P within rounding of an edge line), never 0/0.
fn sine(y: f64, dd2: f64) -> f64 {
    if y == 0.0 {
        0.0
    } else {
        y / (dd2 + y * y).sqrt()
    }
}
