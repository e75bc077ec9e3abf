//! Analytic irradiance E(p, n) = ∫Ω L cosθᵢ dω at a one-sided receiver, in W m⁻², from
//! uniform Lambertian emitters (radiance L in W m⁻² sr⁻¹) and skies.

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
    /// # Errors
    /// `radiance: must be finite`, `radiance: must be >= 0`.
    pub fn new(shape: Shape, radiance: f64, two_sided: bool) -> Result<Self> {
        crate::error::finite("radiance", radiance)?;
        if radiance < 0.0 {
            return Err(Error::invalid(
                "radiance",
                format!("must be >= 0 (got {radiance})"),
            ));
        }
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
    /// # Errors
    /// `radiance: must be >= 0`, `half_angle: must be in (0, pi]`.
    pub fn new(model: SkyModel, radiance: f64) -> Result<Self> {
        crate::error::finite("radiance", radiance)?;
        if radiance < 0.0 {
            return Err(Error::invalid(
                "radiance",
                format!("must be >= 0 (got {radiance})"),
            ));
        }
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

fn todo(what: &str) -> Error {
    Error::not_applicable(what, "not implemented yet")
}

/// Irradiance of a sky over the receiver's hemisphere.
#[must_use]
pub fn sky_irradiance(sky: &Sky) -> f64 {
    let _ = sky;
    0.0
}

/// Irradiance of a uniform Lambertian planar convex polygon (Lambert's formula after
/// clipping to the receiver's tangent plane).
///
/// # Errors
/// Non-finite results.
pub fn polygon_irradiance(
    r: &Receiver,
    vertices: &[DVec3],
    radiance: f64,
    two_sided: bool,
) -> Result<f64> {
    let _ = (r, vertices, radiance, two_sided);
    Err(todo("polygon"))
}

/// Irradiance of a uniform Lambertian disk.
///
/// # Errors
/// Non-finite results.
pub fn disk_irradiance(r: &Receiver, d: &Disk, radiance: f64, two_sided: bool) -> Result<f64> {
    let _ = (r, d, radiance, two_sided);
    Err(todo("disk"))
}

/// Irradiance of a uniform Lambertian sphere.
///
/// # Errors
/// `point: inside the sphere`.
pub fn sphere_irradiance(r: &Receiver, s: &Sphere, radiance: f64) -> Result<f64> {
    let _ = (r, s, radiance);
    Err(todo("sphere"))
}

/// Irradiance of one emitter.
///
/// # Errors
/// As the function for its shape.
pub fn emitter_irradiance(r: &Receiver, e: &Emitter) -> Result<f64> {
    match e.shape() {
        Shape::Disk(d) => disk_irradiance(r, d, e.radiance(), e.two_sided()),
        Shape::Sphere(s) => sphere_irradiance(r, s, e.radiance()),
        other => {
            let v = other.polygon_vertices().unwrap_or_default();
            polygon_irradiance(r, &v, e.radiance(), e.two_sided())
        }
    }
}

/// The name of the method [`emitter_irradiance`] uses for a shape.
#[must_use]
pub fn method(shape: &Shape) -> &'static str {
    match shape {
        Shape::Triangle(_) | Shape::Polygon(_) | Shape::Rectangle(_) => "lambert-clipped",
        Shape::Disk(_) => "disk-contour",
        Shape::Sphere(_) => "sphere-cap-horizon",
    }
}
