//! The app's door to the core functions its lessons show: thin forwards, so that every
//! number on screen is the core's and the app does no math of its own.

use steradian::Result;
pub use steradian::patch::{SmallPatch, SphericalPatch};

/// Square patch comparison (side, distance, tilt in radians): exact Ω, dA cosθ / r² and
/// the relative error ([`steradian::patch::square_patch`]).
///
/// # Errors
/// The core's error for bad input.
pub fn square_patch(side: f64, distance: f64, tilt: f64) -> Result<SmallPatch> {
    steradian::patch::square_patch(side, distance, tilt)
}

/// Spherical patch (θ₀, dθ, φ₀, dφ), radians ([`steradian::patch::spherical_patch`]).
///
/// # Errors
/// The core's error for bad input.
pub fn spherical_patch(theta0: f64, dtheta: f64, phi0: f64, dphi: f64) -> Result<SphericalPatch> {
    steradian::patch::spherical_patch(theta0, dtheta, phi0, dphi)
}

/// The small-patch form dA cosθ / r², sr ([`steradian::patch::small_patch_approx`]).
///
/// # Errors
/// The core's error for bad input.
pub fn small_patch_approx(area: f64, cos_theta: f64, distance: f64) -> Result<f64> {
    steradian::patch::small_patch_approx(area, cos_theta, distance)
}

/// The footprint dA = r² dω / cosθ ([`steradian::patch::footprint_area`]).
///
/// # Errors
/// The core's error for bad input.
pub fn footprint_area(domega: f64, distance: f64, cos_theta: f64) -> Result<f64> {
    steradian::patch::footprint_area(domega, distance, cos_theta)
}

/// The area S = ω r² on a sphere of radius r ([`steradian::solid_angle::area_on_sphere`]).
///
/// # Errors
/// The core's error for bad input.
pub fn sphere_area_of(omega: f64, radius: f64) -> Result<f64> {
    steradian::solid_angle::area_on_sphere(omega, radius)
}

/// The scene as TOML text ([`steradian::scene::Scene::to_toml_string`]).
///
/// # Errors
/// None today; kept fallible for the menu's error path.
#[allow(clippy::unnecessary_wraps)]
pub fn scene_to_toml(scene: &steradian::scene::Scene) -> Result<String> {
    Ok(scene.to_toml_string())
}

/// The solid angle ω = S / r² ([`steradian::solid_angle::from_area_on_sphere`]).
///
/// # Errors
/// The core's error for bad input.
pub fn solid_angle_of_area(area: f64, radius: f64) -> Result<f64> {
    steradian::solid_angle::from_area_on_sphere(area, radius)
}
