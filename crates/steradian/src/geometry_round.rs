//! The round shapes (a part of [`super`], whose paths these keep): the disk and the sphere.

use super::{in_range, sized, unit};
use crate::error::Result;
use glam::DVec3;

/// A disk of radius R centred at `center`, in the plane through it with unit `normal`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disk {
    center: DVec3,
    normal: DVec3,
    radius: f64,
}

impl Disk {
    /// A disk from centre, normal (any non-zero length) and radius.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // R = 1.5 at height h = 2 facing down; the normal is normalised.
    /// let d = Disk::new(DVec3::new(0.0, 0.0, 2.0), DVec3::new(0.0, 0.0, -4.0), 1.5)?;
    /// assert_eq!(d.normal(), -DVec3::Z);
    /// // Seen on its axis: Ω = 2π(1 − h/√(h² + R²)) = 2π(1 − 2/2.5).
    /// let omega = d.solid_angle(DVec3::ZERO)?;
    /// assert!((omega - std::f64::consts::TAU * 0.2).abs() < 1e-14);
    /// assert!(Disk::new(DVec3::ZERO, DVec3::Z, 0.0).is_err()); // radius: must be > 0
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `center: must be finite`, `normal: must be non-zero`, `radius: must be > 0`,
    /// `center` / `radius: coordinates beyond 1e150 are not supported`, `radius: too
    /// small (area below 1e-300)`.
    pub fn new(center: DVec3, normal: DVec3, radius: f64) -> Result<Self> {
        let center = in_range("center", center)?;
        let normal = unit("normal", normal)?;
        let radius = sized("radius", radius, std::f64::consts::PI)?;
        Ok(Self {
            center,
            normal,
            radius,
        })
    }

    /// The centre.
    #[must_use]
    pub fn center(&self) -> DVec3 {
        self.center
    }

    /// The unit normal.
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        self.normal
    }

    /// The radius R.
    #[must_use]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The area πR².
    #[must_use]
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.radius * self.radius
    }
}

/// A sphere of radius R centred at `center`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    center: DVec3,
    radius: f64,
}

impl Sphere {
    /// A sphere from centre and radius.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // R = 3 at distance d = 5: Ω = 2π(1 − √(1 − (R/d)²)) = 2π(1 − 0.8), area 4πR².
    /// let s = Sphere::new(DVec3::new(0.0, 0.0, 5.0), 3.0)?;
    /// assert!((s.solid_angle(DVec3::ZERO)? - std::f64::consts::TAU * 0.2).abs() < 1e-14);
    /// assert!((s.area() - 36.0 * std::f64::consts::PI).abs() < 1e-13);
    /// assert!(Sphere::new(DVec3::ZERO, -1.0).is_err()); // radius: must be > 0
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `center: must be finite`, `radius: must be > 0`, `center` / `radius:
    /// coordinates beyond 1e150 are not supported`, `radius: too small (area below
    /// 1e-300)`.
    pub fn new(center: DVec3, radius: f64) -> Result<Self> {
        Ok(Self {
            center: in_range("center", center)?,
            radius: sized("radius", radius, 4.0 * std::f64::consts::PI)?,
        })
    }

    /// The centre.
    #[must_use]
    pub fn center(&self) -> DVec3 {
        self.center
    }

    /// The radius R.
    #[must_use]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The surface area 4πR².
    #[must_use]
    pub fn area(&self) -> f64 {
        4.0 * std::f64::consts::PI * self.radius * self.radius
    }
}
