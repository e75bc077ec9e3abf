//! Area sampling of spheres (a part of [`super::area`], whose paths these keep): uniform
//! points on the whole surface, and on the cap seen from a point.

use super::Frame;
use super::area::AreaSample;
use super::warps::{invert_uniform_sphere, one_minus_z, sample_uniform_sphere};
use crate::error::{Error, Result, finite_vec};
use crate::geometry::Sphere;
use crate::math::Portable as _;
use glam::DVec3;
use std::f64::consts::TAU;

/// Uniform point on the whole surface of a sphere; outward normal; pdf = 1/(4πR²).
///
/// ```
/// use steradian::{geometry::Sphere, sampling::area::sample_sphere, DVec3};
/// let s = sample_sphere([0.0, 0.0], &Sphere::new(DVec3::ZERO, 2.0).unwrap());
/// assert_eq!(s.point, DVec3::new(0.0, 0.0, 2.0));
/// ```
#[must_use]
pub fn sample_sphere(u: [f64; 2], sphere: &Sphere) -> AreaSample {
    let d = sample_uniform_sphere(u).dir;
    AreaSample {
        point: sphere.center() + sphere.radius() * d,
        normal: d,
        pdf: 1.0 / sphere.area(),
    }
}

/// The area pdf of [`sample_sphere`], 1/(4πR²).
///
/// ```
/// use steradian::{prelude::*, sampling::area::{sample_sphere, sphere_pdf}};
/// let ball = Sphere::new(DVec3::ZERO, 0.5)?;
/// assert!((sphere_pdf(&ball) - 1.0 / std::f64::consts::PI).abs() < 1e-15); // 1/(4π·0.25)
/// assert_eq!(sample_sphere([0.3, 0.8], &ball).pdf, sphere_pdf(&ball));
/// # Ok::<(), steradian::Error>(())
/// ```
#[must_use]
pub fn sphere_pdf(sphere: &Sphere) -> f64 {
    1.0 / sphere.area()
}

/// Inverse of [`sample_sphere`], from the direction of x − centre.
///
/// ```
/// use steradian::{prelude::*, sampling::area::{invert_sphere, sample_sphere}};
/// let ball = Sphere::new(DVec3::new(1.0, -2.0, 0.5), 3.0)?;
/// for u in [[0.3, 0.7], [0.9, 0.1], [0.02, 0.5]] {
///     let back = invert_sphere(sample_sphere(u, &ball).point, &ball).unwrap();
///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
/// }
/// # Ok::<(), steradian::Error>(())
/// ```
#[must_use]
pub fn invert_sphere(x: DVec3, sphere: &Sphere) -> Option<[f64; 2]> {
    let d = crate::geometry::try_unit(x - sphere.center())?;
    invert_uniform_sphere(d)
}

/// Uniform area sampling of the cap of a sphere visible from an outside point P:
/// the points x with (x − c)·(P − c) ≥ R², a cap about w = (P − c)/d of height
/// R(1 − R/d) and area A = 2πR²(1 − R/d). By Archimedes, a uniform height gives a
/// uniform area point: 1 − cosβ = u₀(1 − R/d) with β the angle from w at the centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereCapSampler {
    center: DVec3,
    radius: f64,
    frame: Frame,
    /// 1 − R/d, in (0, 1).
    one_minus_cos: f64,
}

impl SphereCapSampler {
    /// The visible cap of `sphere` seen from `p`.
    ///
    /// # Errors
    /// `point: must be finite`, `point: inside the sphere` (d ≤ R), `point: too far
    /// from the sphere` when d overflows, `point: too close to a sphere this small` when
    /// the cap's area 2πR²(1 − R/d) underflows (1/A not finite).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::SphereCapSampler};
    /// // R = 1 seen from d = 2: the visible cap has area 2πR²(1 − R/d) = π.
    /// let ball = Sphere::new(2.0 * DVec3::Z, 1.0)?;
    /// let cap = SphereCapSampler::new(DVec3::ZERO, &ball)?;
    /// assert!((cap.area() - std::f64::consts::PI).abs() < 1e-15);
    /// let e = SphereCapSampler::new(1.5 * DVec3::Z, &ball).unwrap_err();
    /// assert_eq!(e.to_string(), "point: inside the sphere");
    /// # Ok::<(), steradian::Error>(())
    /// ```
    pub fn new(p: DVec3, sphere: &Sphere) -> Result<Self> {
        finite_vec("point", p)?;
        let w = p - sphere.center();
        let d = w.length();
        if !d.is_finite() {
            return Err(Error::invalid(
                "point",
                "too far from the sphere (distance overflows)",
            ));
        }
        if !(d >= sphere.radius()) {
            return Err(Error::invalid("point", "inside the sphere"));
        }
        if d <= sphere.radius() {
            return Err(Error::invalid(
                "point",
                "on the sphere: its visible cap has no area to sample",
            ));
        }
        let cap = Self {
            center: sphere.center(),
            radius: sphere.radius(),
            frame: Frame::from_unit_normal(w / d),
            one_minus_cos: (d - sphere.radius()) / d,
        };
        // A tiny sphere seen from just above its surface: the cap's area underflows and
        // the pdf 1/A would be +∞ (fuzz finding 30).
        if !(1.0 / cap.area()).is_finite() {
            return Err(Error::invalid(
                "point",
                "too close to a sphere this small: its visible cap's area underflows",
            ));
        }
        Ok(cap)
    }

    /// The cap area 2πR²(1 − R/d).
    #[must_use]
    pub fn area(&self) -> f64 {
        TAU * self.radius * self.radius * self.one_minus_cos
    }

    /// A uniform point on the visible cap, outward normal, pdf = 1/A.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::SphereCapSampler};
    /// // Every point is on the sphere and visible from P: (x − c)·(P − c) ≥ R².
    /// let (p, c) = (DVec3::ZERO, DVec3::new(0.0, 1.0, 2.0));
    /// let cap = SphereCapSampler::new(p, &Sphere::new(c, 1.5)?)?;
    /// for u in [[0.3, 0.7], [1.0, 0.1], [0.0, 0.5]] {
    ///     let x = cap.sample(u).point;
    ///     assert!(((x - c).length() - 1.5).abs() < 1e-14);
    ///     assert!((x - c).dot(p - c) >= 1.5 * 1.5 - 1e-12);
    /// }
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn sample(&self, u: [f64; 2]) -> AreaSample {
        let omc = u[0] * self.one_minus_cos;
        let z = 1.0 - omc;
        let r = (omc * (2.0 - omc)).max(0.0).sqrt();
        let (s, c) = (TAU * u[1]).sin_cos_p();
        let n = self.frame.to_world(DVec3::new(r * c, r * s, z));
        AreaSample {
            point: self.center + self.radius * n,
            normal: n,
            pdf: 1.0 / self.area(),
        }
    }

    /// The area pdf: 1/A on the visible cap, 0 on the hidden part.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::SphereCapSampler};
    /// // ∫ pdf dA over the whole sphere (dA = R² dz dφ, midpoints in z) is 1.
    /// let ball = Sphere::new(2.0 * DVec3::Z, 1.0)?;
    /// let cap = SphereCapSampler::new(DVec3::ZERO, &ball)?;
    /// let n = 1000;
    /// let z = (0..n).map(|i| -1.0 + 2.0 * (i as f64 + 0.5) / n as f64);
    /// let points = z.map(|z: f64| ball.center() + DVec3::new((1.0 - z * z).sqrt(), 0.0, z));
    /// let sum: f64 = points.map(|x| cap.pdf(x)).sum();
    /// let integral = sum * 2.0 / n as f64 * std::f64::consts::TAU;
    /// assert!((integral - 1.0).abs() < 1e-12);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn pdf(&self, x: DVec3) -> f64 {
        match crate::geometry::try_unit(x - self.center) {
            Some(n) if one_minus_z(self.frame.to_local(n)) <= self.one_minus_cos => {
                1.0 / self.area()
            }
            _ => 0.0,
        }
    }

    /// Inverse of [`SphereCapSampler::sample`]; `None` outside the visible cap.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::SphereCapSampler};
    /// let ball = Sphere::new(DVec3::new(0.0, 1.0, 2.0), 1.5)?;
    /// let cap = SphereCapSampler::new(DVec3::ZERO, &ball)?;
    /// for u in [[0.3, 0.7], [0.9, 0.1], [0.05, 0.5]] {
    ///     let back = cap.invert(cap.sample(u).point).unwrap();
    ///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
    /// }
    /// // The far side of the sphere is hidden from P.
    /// assert_eq!(cap.invert(ball.center() + 1.5 * DVec3::new(0.0, 1.0, 2.0).normalize()), None);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn invert(&self, x: DVec3) -> Option<[f64; 2]> {
        let n = self
            .frame
            .to_local(crate::geometry::try_unit(x - self.center)?);
        let u0 = one_minus_z(n) / self.one_minus_cos;
        if !(u0 <= 1.0 + 1e-12) {
            return None;
        }
        Some([u0.min(1.0), super::warps::azimuth_fraction(n.x, n.y)])
    }
}
