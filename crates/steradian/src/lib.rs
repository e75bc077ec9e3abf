//! # steradian — solid angles and radiometric integrals
//!
//! The math core of the steradian teaching visualiser: plane and solid angles, the
//! small-patch approximation, spherical-coordinate patches and the irradiance
//! E(p, n) = ∫Ω L cosθ dω of uniform Lambertian emitters and skies, each computed
//! exactly in f64 with formulas chosen to stay accurate where the textbook forms fail.
//!
//! ## Conventions
//! * Vectors are [`glam::DVec3`] (f64), right-handed Cartesian, any consistent length unit.
//! * Angles in radians, solid angles in steradians (sr), 0 ≤ Ω ≤ 4π.
//! * θ is the polar angle from the receiver normal (or +Z), φ the azimuth.
//! * Radiance L in W m⁻² sr⁻¹, irradiance E in W m⁻².
//! * Emitters are uniform Lambertian and two-sided unless `two_sided = false`, in which
//!   case they emit only toward their normal (the right-hand normal of the vertex order
//!   for polygons, `normal` for disks).
//! * The receiver is one-sided: cosθᵢ is clipped at 0, so anything below its tangent
//!   plane (the horizon) contributes nothing.
//! * Bad input is an [`Error`] whose one-line message names the field; no function
//!   panics on user data or returns a silent NaN.
//!
//! ## Modules
//! * [`geometry`]: validated shapes ([`geometry::Triangle`], [`geometry::Polygon`],
//!   [`geometry::Rectangle`], [`geometry::Disk`], [`geometry::Sphere`]) and the receiver.
//! * [`plane_angle`]: θ = s/r and the angle a 2-D polyline subtends.
//! * [`solid_angle`]: Ω of every shape seen from a point, signed where planar.
//! * [`patch`]: the small-patch form dA cosθ / r² and the spherical (θ, φ) patch.
//! * [`radiometry`]: analytic irradiance of emitters and skies at a one-sided receiver.
//! * [`naive`]: the textbook formulas kept on purpose, in f32 and f64, for failure lessons.
//! * [`scene`]: the TOML scene format and its evaluation.
//! * [`math`]: robust scalar and vector helpers.
#![forbid(unsafe_code)]

pub mod error;
pub mod estimate;
pub mod geometry;
pub mod math;
pub mod naive;
pub mod patch;
pub mod plane_angle;
pub mod radiometry;
pub mod sampling;
pub mod scene;
pub mod solid_angle;

pub use error::{Error, Result};
pub use glam::DVec3;
