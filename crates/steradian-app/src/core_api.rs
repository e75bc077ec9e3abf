//! The app's single door to core functions that the core does not have yet.
//!
//! Every function here forwards to `steradian` once the core provides it; until then it
//! returns the core-style error "not implemented yet", which the readouts show as text.
//! The app does no math of its own: when the core's `patch` module and
//! `Scene::to_toml_string` land, each body below becomes a one-line call (marked `CORE:`).

use steradian::{Error, Result};

/// The small-patch comparison for a square of side `s` at distance `r`, tilted by `tilt`
/// (radians) from facing the point: exact Ω, the approximation dA cosθ / r², and the
/// relative error (approx − exact) / exact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SmallPatch {
    /// Exact solid angle, sr.
    pub exact: f64,
    /// dA cosθ / r², sr.
    pub approx: f64,
    /// (approx − exact) / exact.
    pub rel_error: f64,
}

/// The spherical (θ, φ) patch of the lecture's Fig. 5.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphericalPatch {
    /// Exact area on the unit sphere, sr: (cos θ₀ − cos θ₁) dφ.
    pub exact: f64,
    /// sinθ dθ dφ, sr.
    pub approx: f64,
    /// (approx − exact) / exact.
    pub rel_error: f64,
    /// The side along the meridian, h = dθ.
    pub h: f64,
    /// The side along the parallel, w = sinθ dφ.
    pub w: f64,
}

fn missing(what: &str) -> Error {
    Error::not_applicable(what, "not implemented yet")
}

/// Square patch comparison (side, distance, tilt in radians).
///
/// # Errors
/// The core's error for bad input, or "not implemented yet" before the core has it.
pub fn square_patch(side: f64, distance: f64, tilt: f64) -> Result<SmallPatch> {
    // CORE: steradian::patch::square_patch(side, distance, tilt) and copy the fields.
    let _ = (side, distance, tilt);
    Err(missing("square_patch"))
}

/// Spherical patch (θ₀, dθ, φ₀, dφ), radians.
///
/// # Errors
/// The core's error for bad input, or "not implemented yet" before the core has it.
pub fn spherical_patch(theta0: f64, dtheta: f64, phi0: f64, dphi: f64) -> Result<SphericalPatch> {
    // CORE: steradian::patch::spherical_patch(theta0, dtheta, phi0, dphi) and copy the fields.
    let _ = (theta0, dtheta, phi0, dphi);
    Err(missing("spherical_patch"))
}

/// The small-patch form dA cosθ / r², sr.
///
/// # Errors
/// The core's error for bad input, or "not implemented yet" before the core has it.
pub fn small_patch_approx(area: f64, cos_theta: f64, distance: f64) -> Result<f64> {
    // CORE: steradian::patch::small_patch_approx(area, cos_theta, distance).
    let _ = (area, cos_theta, distance);
    Err(missing("small_patch_approx"))
}

/// The footprint dA = r² dω / cosθ that a cone of directions dω cuts from a plane at
/// distance r whose normal makes the angle θ with the cone's axis.
///
/// # Errors
/// The core's error for bad input, or "not implemented yet" before the core has it.
pub fn footprint_area(domega: f64, distance: f64, cos_theta: f64) -> Result<f64> {
    // CORE (wanted): steradian::patch::footprint_area(domega, distance, cos_theta).
    let _ = (domega, distance, cos_theta);
    Err(missing("footprint_area"))
}

/// The area S = ω r² that a solid angle ω cuts from a sphere of radius r.
///
/// # Errors
/// The core's error for bad input, or "not implemented yet" before the core has it.
pub fn sphere_area_of(omega: f64, radius: f64) -> Result<f64> {
    // CORE (wanted): steradian::solid_angle::area_on_sphere(omega, radius).
    let _ = (omega, radius);
    Err(missing("area_on_sphere"))
}

/// The scene as TOML text.
///
/// # Errors
/// "not implemented yet" before the core has `Scene::to_toml_string`.
pub fn scene_to_toml(scene: &steradian::scene::Scene) -> Result<String> {
    // CORE: scene.to_toml_string()
    let _ = scene;
    Err(missing("Scene::to_toml_string"))
}

/// The solid angle ω = S / r² of an area S cut from a sphere of radius r.
///
/// # Errors
/// The core's error for bad input, or "not implemented yet" before the core has it.
pub fn solid_angle_of_area(area: f64, radius: f64) -> Result<f64> {
    // CORE (wanted): steradian::solid_angle::from_area_on_sphere(area, radius).
    let _ = (area, radius);
    Err(missing("from_area_on_sphere"))
}
