//! Analytic irradiance E(p, n) = ∫Ω L cosθᵢ dω at a one-sided receiver, in W m⁻², from
//! uniform Lambertian emitters (radiance L in W m⁻² sr⁻¹) and skies.
use crate::math::Portable as _;

use crate::error::{Error, Result};
use crate::geometry::{Disk, Receiver, Shape, Sphere};
use glam::DVec3;

/// A uniform Lambertian emitter: a shape, its radiance L ≥ 0 and whether both faces emit.
#[derive(Debug, Clone, PartialEq)]
pub struct Emitter {
    shape: Shape,
    radiance: f64,
    two_sided: bool,
}

impl Emitter {
    /// An emitter. A one-sided (`two_sided = false`) planar emitter emits toward its
    /// normal only; a sphere emits outward either way.
    ///
    /// ```
    /// use steradian::{prelude::*, radiometry::emitter_irradiance};
    /// let r = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    /// // A one-sided disk R = 1 at h = 1 facing down, L = 2: E = πL·R²/(h² + R²) = π.
    /// let disk = Disk::new(DVec3::Z, -DVec3::Z, 1.0)?;
    /// let lamp = Emitter::new(disk.into(), 2.0, false)?;
    /// assert!((emitter_irradiance(&r, &lamp)? - std::f64::consts::PI).abs() < 1e-14);
    /// let e = Emitter::new(disk.into(), -1.0, false).unwrap_err();
    /// assert_eq!(e.to_string(), "radiance: must be >= 0 (got -1)");
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `radiance: must be finite`, `radiance: must be >= 0`,
    /// `radiance: too large (at most 1e300)` ([`MAX_RADIANCE`]).
    pub fn new(shape: Shape, radiance: f64, two_sided: bool) -> Result<Self> {
        check_radiance(radiance)?;
        Ok(Self {
            shape,
            radiance,
            two_sided,
        })
    }

    /// The shape.
    #[must_use]
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// The radiance L.
    #[must_use]
    pub fn radiance(&self) -> f64 {
        self.radiance
    }

    /// Whether both faces emit.
    #[must_use]
    pub fn two_sided(&self) -> bool {
        self.two_sided
    }
}

/// The angular radiance profile of a sky over the receiver's hemisphere (θ from the
/// receiver normal).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SkyModel {
    /// L(θ) = L₀.
    Uniform,
    /// L(θ) = L₀ cosθ.
    CosTheta,
    /// L(θ) = L₀ for θ < α, else 0 (α = `half_angle`, radians).
    Cap {
        /// The half-angle α in (0, π].
        half_angle: f64,
    },
}

/// A sky: a model and its radiance L₀ ≥ 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sky {
    model: SkyModel,
    radiance: f64,
}

impl Sky {
    /// A sky.
    ///
    /// ```
    /// use steradian::{prelude::*, radiometry::sky_irradiance};
    /// // L(θ) = L₀ cosθ: E = ∫ L₀ cos²θ dω = 2πL₀/3 over the hemisphere.
    /// let sky = Sky::new(SkyModel::CosTheta, 3.0)?;
    /// assert!((sky_irradiance(&sky) - 2.0 * std::f64::consts::PI).abs() < 1e-14);
    /// let e = Sky::new(SkyModel::Cap { half_angle: 4.0 }, 1.0).unwrap_err();
    /// assert!(e.to_string().starts_with("half_angle: must be in (0, pi]"), "{e}");
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `radiance: must be >= 0`, `radiance: too large (at most 1e300)`
    /// ([`MAX_RADIANCE`]), `half_angle: must be in (0, pi]`.
    pub fn new(model: SkyModel, radiance: f64) -> Result<Self> {
        check_radiance(radiance)?;
        if let SkyModel::Cap { half_angle } = model {
            crate::error::finite("half_angle", half_angle)?;
            if !(half_angle > 0.0 && half_angle <= std::f64::consts::PI) {
                return Err(Error::invalid(
                    "half_angle",
                    format!("must be in (0, pi] (got {half_angle})"),
                ));
            }
        }
        Ok(Self { model, radiance })
    }

    /// The model.
    #[must_use]
    pub fn model(&self) -> SkyModel {
        self.model
    }

    /// L₀.
    #[must_use]
    pub fn radiance(&self) -> f64 {
        self.radiance
    }
}

#[path = "radiometry_disk.rs"]
mod disk;
pub use disk::disk_irradiance;
#[path = "radiometry_polygon.rs"]
mod polygon;
#[cfg(test)]
use polygon::{angle_from, exact_rescale};
pub use polygon::{clip_to_horizon, polygon_irradiance, rectangle_irradiance};

/// The largest radiance an emitter or a sky accepts (W m⁻² sr⁻¹): far beyond any
/// physical source (the Sun's is ≈ 2e7), and small enough that sums and products with
/// π, 2π and the weights of the estimators never overflow.
pub const MAX_RADIANCE: f64 = 1e300;

fn check_radiance(radiance: f64) -> Result<f64> {
    crate::error::finite("radiance", radiance)?;
    if radiance < 0.0 {
        return Err(Error::invalid(
            "radiance",
            format!("must be >= 0 (got {radiance})"),
        ));
    }
    if radiance > MAX_RADIANCE {
        return Err(Error::invalid(
            "radiance",
            format!("too large (at most 1e300; got {radiance})"),
        ));
    }
    Ok(radiance)
}

/// The radiance L(θ) of a sky in a direction at polar angle θ from the receiver normal,
/// given as `cos_theta` = cosθ, in W m⁻² sr⁻¹.
///
/// * `Uniform`: L₀; `CosTheta`: L₀ cosθ; `Cap { half_angle: α }`: L₀ for θ < α, else 0.
/// * Every model is 0 on and below the horizon (cosθ ≤ 0) and for a non-finite
///   `cos_theta`; `cos_theta` above 1 is read as 1.
///
/// This is the integrand the Monte Carlo and quadrature estimators of
/// [`sky_irradiance`] sample: E = ∫ L(θ) cosθ dω over the upper hemisphere.
///
/// ```
/// use steradian::radiometry::{sky_radiance, Sky, SkyModel};
/// let sky = Sky::new(SkyModel::Cap { half_angle: 0.3 }, 2.0).unwrap();
/// assert_eq!(sky_radiance(&sky, 1.0), 2.0);
/// assert_eq!(sky_radiance(&sky, 0.3_f64.cos() - 1e-9), 0.0);
/// assert_eq!(sky_radiance(&sky, -0.5), 0.0);
/// ```
#[must_use]
pub fn sky_radiance(sky: &Sky, cos_theta: f64) -> f64 {
    if cos_theta.is_nan() || cos_theta <= 0.0 {
        return 0.0;
    }
    let c = cos_theta.min(1.0);
    match sky.model() {
        SkyModel::Uniform => sky.radiance(),
        SkyModel::CosTheta => sky.radiance() * c,
        SkyModel::Cap { half_angle } => {
            // θ < α ⟺ cosθ > cosα for θ, α in [0, π].
            if c > half_angle.cos_p() {
                sky.radiance()
            } else {
                0.0
            }
        }
    }
}

/// Irradiance of a sky over the receiver's hemisphere, E = ∫ L(θ) cosθ dω, in W m⁻².
///
/// * `Uniform`: E = πL₀.
/// * `CosTheta`: E = 2πL₀/3.
/// * `Cap { half_angle: α }`: E = πL₀ sin²α for α ≤ π/2, and πL₀ for α > π/2 (the
///   part of the cap below the horizon contributes nothing).
///
/// ```
/// use steradian::radiometry::{sky_irradiance, Sky, SkyModel};
/// let pi = std::f64::consts::PI;
/// let uniform = Sky::new(SkyModel::Uniform, 1.0).unwrap();
/// assert!((sky_irradiance(&uniform) - pi).abs() < 1e-15);
/// let cap = Sky::new(SkyModel::Cap { half_angle: pi / 6.0 }, 1.0).unwrap();
/// assert!((sky_irradiance(&cap) - pi / 4.0).abs() < 1e-15);
/// ```
#[must_use]
pub fn sky_irradiance(sky: &Sky) -> f64 {
    use std::f64::consts::{FRAC_PI_2, PI};
    let l0 = sky.radiance();
    match sky.model() {
        SkyModel::Uniform => PI * l0,
        SkyModel::CosTheta => 2.0 * PI * l0 / 3.0,
        SkyModel::Cap { half_angle } => {
            if half_angle >= FRAC_PI_2 {
                PI * l0
            } else {
                let s = half_angle.sin_p();
                PI * l0 * s * s
            }
        }
    }
}

/// atan(y)/y, accurate at and near y = 0.
fn atan_ratio(y: f64) -> f64 {
    if y.abs() < 1e-8 {
        1.0 - y * y / 3.0
    } else {
        y.atan_p() / y
    }
}

/// atan(y) − y without cancellation for small |y| (its Taylor series below 0.3).
fn atan_minus_identity(y: f64) -> f64 {
    if y.abs() < 0.3 {
        let y2 = y * y;
        let mut term = -y * y2; // (−1)^k y^(2k+1), k = 1
        let mut sum = 0.0;
        let mut k = 1.0;
        while term.abs() > 1e-18 * y.abs() * y2 && k < 60.0 {
            sum += term / (2.0 * k + 1.0);
            term *= -y2;
            k += 1.0;
        }
        sum
    } else {
        y.atan_p() - y
    }
}

/// ln(1 + x)/x, accurate at and near x = 0 (x > −1).
fn log1p_ratio(x: f64) -> f64 {
    if x.abs() < 1e-8 {
        1.0 - 0.5 * x
    } else {
        x.ln_1p_p() / x
    }
}

/// Irradiance of a uniform Lambertian sphere (it emits outward), partly or wholly below
/// the horizon, in W m⁻² (exact: the element-to-sphere configuration factor F of Howell's
/// catalogue, after Snyder 1996), E = πL·F.
///
/// With d the distance from P to the centre, H = d/R, θ the angle between n and the
/// direction to the centre and h = d cosθ the height of the centre over the tangent plane:
/// * h ≥ R (wholly above): F = cosθ/H². At h = R exactly the cone of the sphere just
///   touches the horizon: F = R³/d³, continuous with the partly-hidden branch below.
/// * h ≤ −R (wholly below): F = 0.
/// * otherwise F = ½ − asin(x/(H sinθ))/π + [cosθ·acos(−x cotθ) − x·q]/(πH²) with
///   x = √(H² − 1) = √((d − R)(d + R))/R and q = √(1 − H²cos²θ) = √((R − h)(R + h))/R;
///   evaluated as F = [atan2(q, x) + (cosθ·atan2(q, −x cosθ) − x q)/H²]/π, which is the
///   same value with both inverse functions turned into atan2 of well-conditioned
///   arguments (the textbook asin/acos lose half the digits near the tangent cases), and
///   with atan2(q, x) − xq/H² rewritten as [atan(y) − y] + y/H², y = q/x, since those two
///   terms cancel to O(1/H³) for a small far sphere cut by the horizon.
///
/// ```
/// use steradian::{geometry::{Receiver, Sphere}, radiometry::sphere_irradiance, DVec3};
/// let r = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
/// let s = Sphere::new(DVec3::new(0.0, 0.0, 3.0), 1.0).unwrap();
/// let e = sphere_irradiance(&r, &s, 1.0).unwrap();
/// assert!((e - std::f64::consts::PI / 9.0).abs() < 1e-15);
/// ```
///
/// A sphere has no back face seen from outside, so there is no `two_sided` argument
/// (the shape method [`Sphere::irradiance`](crate::geometry::Sphere::irradiance) takes one
/// for uniformity and ignores it).
///
/// # Errors
/// `point: inside the sphere` when d < R (touching, d = R, is legal), `radiance: must be finite`,
/// `radiance: must be >= 0`, `sphere: result is not finite` for coordinates out of range.
pub fn sphere_irradiance(r: &Receiver, s: &Sphere, radiance: f64) -> Result<f64> {
    use std::f64::consts::PI;
    let radiance = check_radiance(radiance)?;
    let rr = s.radius();
    let dv = s.center() - r.point();
    let dist = dv.length();
    if !dist.is_finite() {
        return Err(Error::invalid("sphere", "coordinates too large"));
    }
    if dist < rr {
        return Err(Error::invalid("point", "inside the sphere"));
    }
    let h = r.normal().dot(dv);
    let f = if dist <= rr {
        // Touching: the sphere fills the half space a·ω > 0 (a = unit(c − P)); with the
        // horizon it bounds a lune of E⊥ = π (1 + n·a)/2 (Lambert on its two half circles).
        0.5 * (1.0 + h / dist)
    } else if h >= rr {
        // cosθ/H² = (h/d)(R/d)².
        let t = rr / dist;
        (h / dist) * t * t
    } else if h <= -rr {
        0.0
    } else {
        let x = crate::math::safe_sqrt((dist - rr) * (dist + rr)) / rr;
        let q = crate::math::safe_sqrt((rr - h) * (rr + h)) / rr;
        let cos_t = h / dist;
        let inv_h2 = (rr / dist) * (rr / dist);
        // atan2(q, x) − xq/H² = [atan(y) − y] + y/H² with y = q/x (x² = H² − 1): the two
        // O(1/H) terms cancel for a small far sphere, so they are combined analytically.
        let y = q / x;
        (atan_minus_identity(y) + y * inv_h2 + cos_t * q.atan2_p(-x * cos_t) * inv_h2) / PI
    };
    let e = PI * radiance * f.clamp(0.0, 1.0);
    crate::error::finite_result("sphere", e)
}

/// Irradiance of one emitter, in W m⁻²: [`polygon_irradiance`] for triangles, polygons
/// and rectangles, [`disk_irradiance`] for disks and [`sphere_irradiance`] for spheres.
///
/// ```
/// use steradian::{prelude::*, radiometry::emitter_irradiance};
/// // Under a corner of an a × b = 1 × 2 rectangle at h = 1 (X = a/h, Y = b/h):
/// // E = (L/2)[X/√(1+X²)·atan(Y/√(1+X²)) + Y/√(1+Y²)·atan(X/√(1+Y²))].
/// let r = Receiver::new(DVec3::ZERO, DVec3::Z)?;
/// let rect = Rectangle::new(DVec3::Z, [DVec3::X, 2.0 * DVec3::Y])?;
/// let lamp = Emitter::new(rect.into(), 1.0, true)?;
/// let (x, y) = (1.0f64, 2.0f64);
/// let (sx, sy) = ((1.0 + x * x).sqrt(), (1.0 + y * y).sqrt());
/// let exact = 0.5 * (x / sx * (y / sx).atan() + y / sy * (x / sy).atan());
/// assert!((emitter_irradiance(&r, &lamp)? - exact).abs() < 1e-14);
/// # Ok::<(), steradian::Error>(())
/// ```
///
/// # Errors
/// As the function for its shape.
pub fn emitter_irradiance(r: &Receiver, e: &Emitter) -> Result<f64> {
    match e.shape() {
        Shape::Disk(d) => disk_irradiance(r, d, e.radiance(), e.two_sided()),
        Shape::Sphere(s) => sphere_irradiance(r, s, e.radiance()),
        Shape::Triangle(t) => polygon_irradiance(r, &t.vertices(), e.radiance(), e.two_sided()),
        Shape::Rectangle(q) => rectangle_irradiance(r, q, e.radiance(), e.two_sided()),
        Shape::Polygon(p) => polygon_irradiance(r, p.vertices(), e.radiance(), e.two_sided()),
    }
}

/// The name of the method [`emitter_irradiance`] uses for a shape:
/// `lambert-clipped` (Sutherland–Hodgman clipping + Lambert's formula),
/// `disk-contour` (closed-form Stokes contour integral over the visible segment) or
/// `sphere-cap-horizon` (Howell/Snyder element-to-sphere factor).
#[must_use]
pub fn method(shape: &Shape) -> &'static str {
    match shape {
        Shape::Triangle(_) | Shape::Polygon(_) | Shape::Rectangle(_) => "lambert-clipped",
        Shape::Disk(_) => "disk-contour",
        Shape::Sphere(_) => "sphere-cap-horizon",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratios_match_their_series() {
        for &y in &[0.0, 1e-9, 1e-5, 0.3, 3.0] {
            let want = if y == 0.0 { 1.0 } else { f64::atan(y) / y };
            assert!((atan_ratio(y) - want).abs() < 1e-15, "atan_ratio({y})");
            let want = if y == 0.0 { 1.0 } else { f64::ln_1p(y) / y };
            assert!((log1p_ratio(y) - want).abs() < 1e-15, "log1p_ratio({y})");
        }
    }

    #[test]
    fn atan_minus_identity_matches_its_definition() {
        for &y in &[0.299_f64, 0.301, 0.5, -2.0] {
            let want = y.atan_p() - y;
            let got = atan_minus_identity(y);
            assert!((got - want).abs() < 1e-15 * want.abs().max(1e-3), "at {y}");
        }
        // Series against the first terms for tiny y.
        let y = 1e-3_f64;
        let want = -y.powi(3) / 3.0 + y.powi(5) / 5.0 - y.powi(7) / 7.0;
        assert!(
            (atan_minus_identity(y) - want).abs() < 1e-16 * want.abs(),
            "tiny y"
        );
        assert!(atan_minus_identity(0.0) == 0.0, "zero");
    }

    #[test]
    fn angle_from_matches_atan2() {
        let mut worst = 0.0_f64;
        for i in 0..=2000 {
            let t = f64::from(i) * std::f64::consts::PI / 2000.0;
            for r in [1e-300, 1.0, 1e300] {
                let (y, x) = (r * t.sin_p(), r * t.cos_p());
                let (a, b) = (angle_from(y, x), y.atan2_p(x));
                worst = worst.max((a - b).abs() / b.max(f64::MIN_POSITIVE));
            }
        }
        assert!(
            worst < 4.0 * f64::EPSILON,
            "worst relative difference {worst:e}"
        );
        assert!(angle_from(0.0, 1.0) == 0.0, "zero angle");
        assert!(
            (angle_from(0.0, -1.0) - std::f64::consts::PI).abs() < 1e-16,
            "straight angle"
        );
    }

    #[test]
    fn rescale_is_a_power_of_two_that_brings_the_scale_near_one() {
        for &s in &[1e-300, 1e-120, 1.0, 1e120, 1e300] {
            let k = exact_rescale(s);
            assert_eq!(k.to_bits() & ((1_u64 << 52) - 1), 0, "power of two for {s}");
            assert!((1e-100..=1e100).contains(&(k * s)), "scaled {s}");
        }
    }
}
