//! The numbers behind textbook failures: Lambert's polygon formula without clipping at
//! the horizon, the on-axis disk's textbook form in f32, pbrt-v4's small-rectangle
//! fallback and uniform (θ, φ) directions near the pole — each next to the robust value
//! of the core, so that the error of the naive method can be shown.
//!
//! Only numbers live here; which cases a lecture shows, in what order and with which
//! labels is the app's business.
use glam::DVec3;

use super::failure::area_points_with_solid_angle_pdf;
use crate::error::{Error, Result};
use crate::geometry::{Receiver, Shape};
use crate::naive;
use crate::radiometry;
use crate::sampling::points::PointSet;
use crate::sampling::warps;
use crate::scene::Scene;
use crate::solid_angle;

/// The vertical 1 × 1 square at x = 1, y ∈ [−½, ½], z ∈ [c − ½, c + ½].
fn grazing_vertices(c: f64) -> [DVec3; 4] {
    [
        DVec3::new(1.0, -0.5, c - 0.5),
        DVec3::new(1.0, 0.5, c - 0.5),
        DVec3::new(1.0, 0.5, c + 0.5),
        DVec3::new(1.0, -0.5, c + 0.5),
    ]
}

/// The irradiance at the origin (normal +Z) from the vertical L = 1 square at x = 1
/// (y ∈ [−½, ½]) centred at height `c`, by Lambert's formula **without** clipping at the
/// horizon ([`naive::polygon_irradiance_lambert`], f64) and by the core's clipped
/// [`radiometry::polygon_irradiance`]: (unclipped, clipped), W m⁻². Any finite `c`.
///
/// # Errors
/// The errors of [`radiometry::polygon_irradiance`].
pub fn grazing_irradiance(c: f64) -> Result<(f64, f64)> {
    let v = grazing_vertices(c);
    let r = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    let clipped = radiometry::polygon_irradiance(&r, &v, 1.0, true)?;
    let arr: Vec<[f64; 3]> = v.iter().map(DVec3::to_array).collect();
    let unclipped = naive::polygon_irradiance_lambert([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], &arr, 1.0);
    Ok((unclipped, clipped))
}

/// The on-axis disk of radius 1 seen from distance `d` (> 0): the relative errors of
/// the textbook form 2π(1 − d/√(d²+R²)) in f32 and in f64 and of the stable form
/// 2πR²/(s(s+d)) in f32 ([`naive::disk_on_axis`], [`naive::disk_on_axis_stable`])
/// against the core's f64 [`solid_angle::disk`]. A relative error that is exactly 0 is
/// reported as 1e−17 so that a logarithmic plot can show it.
///
/// # Errors
/// The errors of [`solid_angle::disk`] (d must be > 0).
pub fn f32_disk_errors(d: f64) -> Result<[f64; 3]> {
    let disk = crate::geometry::Disk::new(DVec3::new(0.0, 0.0, d), DVec3::Z, 1.0)?;
    let exact = solid_angle::disk(DVec3::ZERO, &disk)?;
    let rel = |v: f64| ((v - exact) / exact).abs().max(1e-17);
    #[allow(clippy::cast_possible_truncation)]
    let d32 = d as f32;
    Ok([
        rel(f64::from(naive::disk_on_axis::<f32>(d32, 1.0))),
        rel(naive::disk_on_axis::<f64>(d, 1.0)),
        rel(f64::from(naive::disk_on_axis_stable::<f32>(d32, 1.0))),
    ])
}

/// One run of pbrt-v4's small-rectangle fallback ([`area_points_with_solid_angle_pdf`])
/// with `n` samples of `seed` on the scene's first emitter, which must be a rectangle:
/// (estimate − exact, exact), W m⁻², the exact value from [`Scene::evaluate`].
///
/// # Errors
/// `emitter[0]: must be a rectangle` when the scene's first emitter is missing or not a
/// rectangle; the errors of [`Scene::evaluate`] and of
/// [`area_points_with_solid_angle_pdf`].
pub fn fallback_run_error(scene: &Scene, n: u64, seed: u64) -> Result<(f64, f64)> {
    let Some(e) = scene.emitters().first() else {
        return Err(Error::not_applicable("emitter[0]", "must be a rectangle"));
    };
    let Shape::Rectangle(rect) = e.shape() else {
        return Err(Error::not_applicable("emitter[0]", "must be a rectangle"));
    };
    let exact = scene.evaluate()?.irradiance;
    let w = area_points_with_solid_angle_pdf(scene.receiver(), rect, e.radiance(), n, seed)?;
    Ok((w.mean() - exact, exact))
}

/// The relative RMSE of pbrt-v4's small-rectangle fallback with `n` samples over `runs`
/// runs of seeds `seed`, `seed + 1`, … ([`fallback_run_error`]):
/// √(mean of (estimate − exact)²) / exact; for a thin strip seen edge-on it tends to the
/// bias, ≈ 0.64, as N grows.
///
/// # Errors
/// `runs: must be > 0`; the errors of [`fallback_run_error`].
pub fn fallback_rel_rmse(scene: &Scene, n: u64, runs: u32, seed: u64) -> Result<f64> {
    if runs == 0 {
        return Err(Error::invalid("runs", "must be > 0"));
    }
    let mut sq = 0.0;
    let mut exact = 0.0;
    for run in 0..runs {
        let (e, x) = fallback_run_error(scene, n, seed.wrapping_add(u64::from(run)))?;
        sq += e * e;
        exact = x;
    }
    Ok((sq / f64::from(runs)).sqrt() / exact)
}

/// `n` directions of uniform (θ, φ) sampling ([`warps::sample_theta_phi`]) and `n` of
/// uniform hemisphere sampling ([`warps::sample_uniform_hemisphere`]) from the same
/// random points of `seed`, each as its top view (x, y) = (sinθ cosφ, sinθ sinφ) on the
/// unit disk. Uniform θ puts a third of the points within 30° of the pole, whose cap is
/// only 1 − cos 30° = 13.4 % of the hemisphere's solid angle.
///
/// # Errors
/// `n: must be > 0` (and the point set's own limits).
pub fn pole_points(n: u64, seed: u64) -> Result<[Vec<[f64; 2]>; 2]> {
    let points = PointSet::Random.generator(seed, 0, 0, n)?;
    let mut tp = Vec::with_capacity(usize::try_from(n).unwrap_or(0));
    let mut uh = Vec::with_capacity(tp.capacity());
    for u in points.iter_from(0) {
        let a = warps::sample_theta_phi(u).dir;
        let b = warps::sample_uniform_hemisphere(u).dir;
        tp.push([a.x, a.y]);
        uh.push([b.x, b.y]);
    }
    Ok([tp, uh])
}
