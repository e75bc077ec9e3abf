//! Warps of the unit square onto the sphere, the hemisphere and cones.
//!
//! All directions are in the local frame (+Z = receiver normal or cone axis), all pdfs
//! per steradian. u = (u₀, u₁) ∈ [0, 1)².
use crate::math::Portable as _;

use super::DirectionSample;
use crate::error::{Error, Result, finite};
use glam::{DVec2, DVec3};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

/// u₁ of an azimuth: atan2(y, x)/(2π) wrapped into [0, 1).
pub(crate) fn azimuth_fraction(x: f64, y: f64) -> f64 {
    let mut f = y.atan2_p(x) / TAU;
    if f < 0.0 {
        f += 1.0;
    }
    // −tiny + 1 rounds to 1.0: that is the seam u₁ = 0.
    if f >= 1.0 { 0.0 } else { f }
}

/// 1 − z of a unit vector (x, y, z), without cancellation when z ≈ 1:
/// (x² + y²)/(1 + z) for z > 0, else 1 − z.
pub(crate) fn one_minus_z(d: DVec3) -> f64 {
    if d.z > 0.0 {
        (d.x * d.x + d.y * d.y) / (1.0 + d.z)
    } else {
        1.0 - d.z
    }
}

/// Shirley–Chiu concentric map of the unit square onto the unit disk (area-preserving
/// up to the constant π: the Jacobian is π, so a uniform u gives a uniform disk point).
///
/// ```
/// use steradian::sampling::warps::sample_concentric_disk;
/// let p = sample_concentric_disk([1.0, 0.5]);
/// assert!((p.x - 1.0).abs() < 1e-15 && p.y.abs() < 1e-15);
/// ```
#[must_use]
pub fn sample_concentric_disk(u: [f64; 2]) -> DVec2 {
    let a = 2.0 * u[0] - 1.0;
    let b = 2.0 * u[1] - 1.0;
    if a == 0.0 && b == 0.0 {
        return DVec2::ZERO;
    }
    let (r, theta) = if a.abs() > b.abs() {
        (a, FRAC_PI_4 * (b / a))
    } else {
        (b, FRAC_PI_2 - FRAC_PI_4 * (a / b))
    };
    let (s, c) = theta.sin_cos_p();
    DVec2::new(r * c, r * s)
}

/// Inverse of [`sample_concentric_disk`]: the u ∈ [0, 1]² that maps to the disk point
/// `p`; `None` when |p| > 1 (beyond rounding).
///
/// ```
/// use steradian::{DVec2, sampling::warps::{invert_concentric_disk, sample_concentric_disk}};
/// for u in [[0.3, 0.7], [0.9, 0.1], [0.5, 0.95], [0.05, 0.4]] {
///     let back = invert_concentric_disk(sample_concentric_disk(u)).unwrap();
///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
/// }
/// assert_eq!(invert_concentric_disk(DVec2::new(0.8, 0.8)), None); // |p| > 1
/// ```
#[must_use]
pub fn invert_concentric_disk(p: DVec2) -> Option<[f64; 2]> {
    let rad = p.length();
    if !(rad <= 1.0 + 1e-12) {
        return None;
    }
    let rad = rad.min(1.0);
    let (a, b) = if p.x.abs() >= p.y.abs() {
        if p.x == 0.0 {
            return Some([0.5, 0.5]);
        }
        let a = rad.copysign(p.x);
        (a, a * (p.y / p.x).atan_p() / FRAC_PI_4)
    } else {
        let b = rad.copysign(p.y);
        (b * (p.x / p.y).atan_p() / FRAC_PI_4, b)
    };
    Some([(a + 1.0) * 0.5, (b + 1.0) * 0.5])
}

/// Uniform direction on the whole sphere: z = 1 − 2u₀, φ = 2πu₁; pdf = 1/(4π) sr⁻¹.
///
/// ```
/// use steradian::sampling::warps::sample_uniform_sphere;
/// let s = sample_uniform_sphere([0.5, 0.0]);
/// assert!((s.dir - steradian::DVec3::X).length() < 1e-15);
/// assert_eq!(s.pdf, 0.25 / std::f64::consts::PI);
/// ```
#[must_use]
pub fn sample_uniform_sphere(u: [f64; 2]) -> DirectionSample {
    let z = 1.0 - 2.0 * u[0];
    let r = 2.0 * (u[0] * (1.0 - u[0])).max(0.0).sqrt();
    let (s, c) = (TAU * u[1]).sin_cos_p();
    DirectionSample {
        dir: DVec3::new(r * c, r * s, z),
        pdf: uniform_sphere_pdf(),
    }
}

/// The pdf of [`sample_uniform_sphere`], 1/(4π) sr⁻¹ for every direction.
///
/// ```
/// use steradian::sampling::warps::{sample_uniform_sphere, uniform_sphere_pdf};
/// // A constant pdf over the whole sphere of 4π sr integrates to 1.
/// assert!((4.0 * std::f64::consts::PI * uniform_sphere_pdf() - 1.0).abs() < 1e-15);
/// assert_eq!(sample_uniform_sphere([0.3, 0.8]).pdf, uniform_sphere_pdf());
/// ```
#[must_use]
pub fn uniform_sphere_pdf() -> f64 {
    0.25 / PI
}

/// Inverse of [`sample_uniform_sphere`] for a unit direction.
///
/// ```
/// use steradian::sampling::warps::{invert_uniform_sphere, sample_uniform_sphere};
/// for u in [[0.3, 0.7], [0.9, 0.1], [0.001, 0.5], [0.75, 0.99]] {
///     let back = invert_uniform_sphere(sample_uniform_sphere(u).dir).unwrap();
///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
/// }
/// ```
#[must_use]
pub fn invert_uniform_sphere(dir: DVec3) -> Option<[f64; 2]> {
    if !dir.is_finite() {
        return None;
    }
    Some([0.5 * one_minus_z(dir), azimuth_fraction(dir.x, dir.y)])
}

/// Uniform direction on the upper hemisphere z ≥ 0: z = u₀, φ = 2πu₁; pdf = 1/(2π) sr⁻¹.
///
/// ```
/// use steradian::sampling::warps::sample_uniform_hemisphere;
/// let s = sample_uniform_hemisphere([0.25, 0.25]);
/// assert!((s.dir.z - 0.25).abs() < 1e-15 && s.dir.x.abs() < 1e-15);
/// ```
#[must_use]
pub fn sample_uniform_hemisphere(u: [f64; 2]) -> DirectionSample {
    let z = u[0];
    let r = ((1.0 - z) * (1.0 + z)).max(0.0).sqrt();
    let (s, c) = (TAU * u[1]).sin_cos_p();
    DirectionSample {
        dir: DVec3::new(r * c, r * s, z),
        pdf: 0.5 / PI,
    }
}

/// The pdf of [`sample_uniform_hemisphere`]: 1/(2π) for z ≥ 0, else 0.
///
/// ```
/// use steradian::{DVec3, sampling::warps::{sample_uniform_hemisphere, uniform_hemisphere_pdf}};
/// // ∫ pdf dω over the whole sphere (dω = dz dφ, midpoints in z = cosθ) is 1.
/// let n = 1000;
/// let z = (0..n).map(|i| -1.0 + 2.0 * (i as f64 + 0.5) / n as f64);
/// let dirs = z.map(|z: f64| DVec3::new((1.0 - z * z).sqrt(), 0.0, z));
/// let sum: f64 = dirs.map(uniform_hemisphere_pdf).sum();
/// let integral = sum * std::f64::consts::TAU * 2.0 / n as f64;
/// assert!((integral - 1.0).abs() < 1e-12);
/// let s = sample_uniform_hemisphere([0.3, 0.8]);
/// assert_eq!(s.pdf, uniform_hemisphere_pdf(s.dir));
/// ```
#[must_use]
pub fn uniform_hemisphere_pdf(dir: DVec3) -> f64 {
    if dir.z >= 0.0 { 0.5 / PI } else { 0.0 }
}

/// Inverse of [`sample_uniform_hemisphere`]; `None` below the horizon.
///
/// ```
/// use steradian::{DVec3, sampling::warps::{invert_uniform_hemisphere, sample_uniform_hemisphere}};
/// for u in [[0.3, 0.7], [0.9, 0.1], [0.01, 0.5]] {
///     let back = invert_uniform_hemisphere(sample_uniform_hemisphere(u).dir).unwrap();
///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
/// }
/// assert_eq!(invert_uniform_hemisphere(-DVec3::Z), None);
/// ```
#[must_use]
pub fn invert_uniform_hemisphere(dir: DVec3) -> Option<[f64; 2]> {
    if !(dir.z >= 0.0) {
        return None;
    }
    Some([dir.z.min(1.0), azimuth_fraction(dir.x, dir.y)])
}

/// Cosine-weighted direction on the upper hemisphere by Malley's method on the
/// concentric map: a uniform disk point (x, y) lifted to z = √(1 − x² − y²);
/// pdf = cosθ/π = z/π sr⁻¹.
///
/// The pdf is 0 on the horizon (u on the square's boundary): such a sample is valid
/// and contributes 0; do not divide by its pdf.
///
/// ```
/// use steradian::sampling::warps::sample_cosine_hemisphere;
/// let s = sample_cosine_hemisphere([0.5, 0.5]);
/// assert_eq!(s.dir, steradian::DVec3::Z);
/// assert_eq!(s.pdf, 1.0 / std::f64::consts::PI);
/// ```
#[must_use]
pub fn sample_cosine_hemisphere(u: [f64; 2]) -> DirectionSample {
    let d = sample_concentric_disk(u);
    // r = max(|2u₀−1|, |2u₁−1|) exactly: 1 − r² = (1 − r)(1 + r) without cancellation.
    let r = (2.0 * u[0] - 1.0).abs().max((2.0 * u[1] - 1.0).abs());
    let z = ((1.0 - r) * (1.0 + r)).max(0.0).sqrt();
    DirectionSample {
        dir: DVec3::new(d.x, d.y, z),
        pdf: z / PI,
    }
}

/// The pdf of both cosine samplers: max(0, cosθ)/π = max(0, z)/π sr⁻¹.
///
/// ```
/// use steradian::{DVec3, sampling::warps::{cosine_hemisphere_pdf, sample_cosine_hemisphere}};
/// // ∫ max(0, z)/π dω over the sphere (dω = dz dφ, midpoints in z = cosθ) is 1.
/// let n = 1000;
/// let z = (0..n).map(|i| -1.0 + 2.0 * (i as f64 + 0.5) / n as f64);
/// let dirs = z.map(|z: f64| DVec3::new(0.0, (1.0 - z * z).sqrt(), z));
/// let sum: f64 = dirs.map(cosine_hemisphere_pdf).sum();
/// let integral = sum * std::f64::consts::TAU * 2.0 / n as f64;
/// assert!((integral - 1.0).abs() < 1e-12);
/// let s = sample_cosine_hemisphere([0.3, 0.8]);
/// assert!((s.pdf - cosine_hemisphere_pdf(s.dir)).abs() < 1e-15);
/// ```
#[must_use]
pub fn cosine_hemisphere_pdf(dir: DVec3) -> f64 {
    dir.z.max(0.0) / PI
}

/// Inverse of [`sample_cosine_hemisphere`]; `None` below the horizon.
///
/// ```
/// use steradian::{DVec3, sampling::warps::{invert_cosine_hemisphere, sample_cosine_hemisphere}};
/// for u in [[0.3, 0.7], [0.9, 0.1], [0.5, 0.98], [0.45, 0.52]] {
///     let back = invert_cosine_hemisphere(sample_cosine_hemisphere(u).dir).unwrap();
///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
/// }
/// assert_eq!(invert_cosine_hemisphere(DVec3::new(0.6, 0.0, -0.8)), None);
/// ```
#[must_use]
pub fn invert_cosine_hemisphere(dir: DVec3) -> Option<[f64; 2]> {
    if !(dir.z >= 0.0) {
        return None;
    }
    invert_concentric_disk(DVec2::new(dir.x, dir.y))
}

/// Cosine-weighted direction by the direct polar map: r = √u₀, φ = 2πu₁,
/// (x, y, z) = (r cosφ, r sinφ, √(1 − u₀)); pdf = cosθ/π sr⁻¹ (0 on the horizon,
/// u₀ → 1: a valid sample of zero contribution).
///
/// ```
/// use steradian::sampling::warps::sample_cosine_hemisphere_polar;
/// let s = sample_cosine_hemisphere_polar([0.25, 0.0]);
/// assert!((s.dir.x - 0.5).abs() < 1e-15 && (s.dir.z - 0.75f64.sqrt()).abs() < 1e-15);
/// ```
#[must_use]
pub fn sample_cosine_hemisphere_polar(u: [f64; 2]) -> DirectionSample {
    let r = u[0].max(0.0).sqrt();
    let z = (1.0 - u[0]).max(0.0).sqrt();
    let (s, c) = (TAU * u[1]).sin_cos_p();
    DirectionSample {
        dir: DVec3::new(r * c, r * s, z),
        pdf: z / PI,
    }
}

/// Inverse of [`sample_cosine_hemisphere_polar`]: u₀ = x² + y², u₁ = φ/(2π);
/// `None` below the horizon.
///
/// ```
/// use steradian::sampling::warps::{invert_cosine_hemisphere_polar, sample_cosine_hemisphere_polar};
/// for u in [[0.3, 0.7], [0.9, 0.1], [0.01, 0.5]] {
///     let back = invert_cosine_hemisphere_polar(sample_cosine_hemisphere_polar(u).dir).unwrap();
///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
/// }
/// ```
#[must_use]
pub fn invert_cosine_hemisphere_polar(dir: DVec3) -> Option<[f64; 2]> {
    if !(dir.z >= 0.0) {
        return None;
    }
    Some([
        (dir.x * dir.x + dir.y * dir.y).min(1.0),
        azimuth_fraction(dir.x, dir.y),
    ])
}

/// A cone of directions about +Z with half-angle α ∈ (0, π], stored as cosα and the
/// cancellation-free 1 − cosα (so a cone as small as the Sun's, α ≈ 4.65e-3 rad, or
/// far smaller keeps full relative precision). Solid angle Ω = 2π(1 − cosα).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cone {
    one_minus_cos: f64,
}

impl Cone {
    /// The cone of half-angle `alpha` (radians), 1 − cosα = 2 sin²(α/2).
    ///
    /// # Errors
    /// `alpha: must be finite`, `alpha: must be in (0, π]`.
    ///
    /// ```
    /// use steradian::sampling::warps::Cone;
    /// let c = Cone::new(1e-9).unwrap();
    /// assert!((c.one_minus_cos() - 5e-19).abs() < 1e-33);
    /// ```
    pub fn new(alpha: f64) -> Result<Self> {
        finite("alpha", alpha)?;
        if !(alpha > 0.0 && alpha <= PI) {
            return Err(Error::invalid(
                "alpha",
                format!("must be in (0, π] (got {alpha})"),
            ));
        }
        let s = (0.5 * alpha).sin_p();
        Ok(Self {
            one_minus_cos: 2.0 * s * s,
        })
    }

    /// The cone of directions to a sphere of radius R whose centre is at distance d > R:
    /// sinα = R/d, 1 − cosα = (R/d)² / (1 + √(1 − (R/d)²)).
    ///
    /// # Errors
    /// `distance: must be finite`, `radius: must be > 0`, `distance: must exceed the radius`.
    ///
    /// ```
    /// use steradian::sampling::warps::Cone;
    /// // The Sun from 1 au: Ω = 6.794e-5 sr.
    /// let c = Cone::from_sphere(1.495978707e11, 6.957e8).unwrap();
    /// assert!((c.solid_angle() - 6.7942e-5).abs() < 1e-8);
    /// ```
    pub fn from_sphere(distance: f64, radius: f64) -> Result<Self> {
        finite("distance", distance)?;
        finite("radius", radius)?;
        if !(radius > 0.0) {
            return Err(Error::invalid(
                "radius",
                format!("must be > 0 (got {radius})"),
            ));
        }
        if !(distance > radius) {
            return Err(Error::invalid("distance", "must exceed the radius"));
        }
        let s = radius / distance;
        Ok(Self {
            one_minus_cos: s * s / (1.0 + ((1.0 - s) * (1.0 + s)).sqrt()),
        })
    }

    /// 1 − cosα, in (0, 2].
    #[must_use]
    pub fn one_minus_cos(&self) -> f64 {
        self.one_minus_cos
    }

    /// cosα.
    #[must_use]
    pub fn cos_alpha(&self) -> f64 {
        1.0 - self.one_minus_cos
    }

    /// The solid angle Ω = 2π(1 − cosα), in sr.
    ///
    /// ```
    /// use steradian::sampling::warps::Cone;
    /// // α = 60°: Ω = 2π(1 − cos 60°) = π; the hemisphere (α = 90°) is 2π.
    /// let pi = std::f64::consts::PI;
    /// assert!((Cone::new(pi / 3.0).unwrap().solid_angle() - pi).abs() < 1e-15);
    /// assert!((Cone::new(pi / 2.0).unwrap().solid_angle() - 2.0 * pi).abs() < 1e-14);
    /// ```
    #[must_use]
    pub fn solid_angle(&self) -> f64 {
        TAU * self.one_minus_cos
    }

    /// Uniform direction in the cone: 1 − cosθ = u₀(1 − cosα), φ = 2πu₁,
    /// sinθ = √((1 − cosθ)(1 + cosθ)); pdf = 1/Ω sr⁻¹.
    ///
    /// ```
    /// use steradian::sampling::warps::Cone;
    /// let c = Cone::new(std::f64::consts::FRAC_PI_2).unwrap();
    /// let s = c.sample([1.0, 0.0]);
    /// assert!((s.dir - steradian::DVec3::X).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn sample(&self, u: [f64; 2]) -> DirectionSample {
        let omc = u[0] * self.one_minus_cos;
        let z = 1.0 - omc;
        let r = (omc * (2.0 - omc)).max(0.0).sqrt();
        let (s, c) = (TAU * u[1]).sin_cos_p();
        DirectionSample {
            dir: DVec3::new(r * c, r * s, z),
            pdf: 1.0 / self.solid_angle(),
        }
    }

    /// The pdf of [`Cone::sample`]: 1/Ω inside the cone (1 − cosθ ≤ 1 − cosα), else 0.
    ///
    /// ```
    /// use steradian::{DVec3, sampling::warps::Cone};
    /// // α = 60°: ∫ pdf dω over the sphere (dω = dz dφ, midpoints in z = cosθ) is 1.
    /// let cone = Cone::new(std::f64::consts::FRAC_PI_3).unwrap();
    /// let n = 1000;
    /// let z = (0..n).map(|i| -1.0 + 2.0 * (i as f64 + 0.5) / n as f64);
    /// let dirs = z.map(|z: f64| DVec3::new((1.0 - z * z).sqrt(), 0.0, z));
    /// let sum: f64 = dirs.map(|d| cone.pdf(d)).sum();
    /// let integral = sum * std::f64::consts::TAU * 2.0 / n as f64;
    /// assert!((integral - 1.0).abs() < 1e-12);
    /// let s = cone.sample([0.3, 0.8]);
    /// assert_eq!(s.pdf, cone.pdf(s.dir));
    /// ```
    #[must_use]
    pub fn pdf(&self, dir: DVec3) -> f64 {
        if one_minus_z(dir) <= self.one_minus_cos {
            1.0 / self.solid_angle()
        } else {
            0.0
        }
    }

    /// Inverse of [`Cone::sample`]: u₀ = (1 − cosθ)/(1 − cosα) with 1 − cosθ computed
    /// without cancellation; `None` outside the cone.
    ///
    /// ```
    /// use steradian::{DVec3, sampling::warps::Cone};
    /// let cone = Cone::new(0.01).unwrap();
    /// for u in [[0.3, 0.7], [0.9, 0.1], [0.001, 0.5]] {
    ///     let back = cone.invert(cone.sample(u).dir).unwrap();
    ///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
    /// }
    /// assert_eq!(cone.invert(DVec3::X), None); // 90° off the axis
    /// ```
    #[must_use]
    pub fn invert(&self, dir: DVec3) -> Option<[f64; 2]> {
        let u0 = one_minus_z(dir) / self.one_minus_cos;
        if !(u0 <= 1.0 + 1e-12) {
            return None;
        }
        Some([u0.min(1.0), azimuth_fraction(dir.x, dir.y)])
    }
}

// The (θ, φ) warps, correct and naive, live in their own file; their paths stay
// `sampling::warps::…`.
pub use super::warps_theta_phi::{
    invert_theta_phi, naive_theta_phi_limit_cap_sky, naive_theta_phi_limit_uniform_sky,
    naive_theta_phi_pdf, sample_theta_phi, sample_theta_phi_naive, theta_phi_pdf,
};
