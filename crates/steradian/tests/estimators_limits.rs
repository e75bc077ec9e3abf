//! Estimators and the exact path at the edges of their domains, against closed forms
//! written here: a sphere touching the receiver or 1e-15 above it (legal: only P strictly
//! inside is an error), and a rectangle too thin to be a polygon lying on the horizon.
#![allow(clippy::unwrap_used)] // tests: loud failures

use std::f64::consts::PI;
use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::runs::Row;
use steradian::estimate::study;
use steradian::progressive::ConvergeJob;
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

fn scene(emitter: &str) -> Scene {
    Scene::from_toml_str(&format!(
        "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n\n[[emitter]]\n{emitter}radiance = 1.0\n"
    ))
    .unwrap()
}

/// One run of `n` random samples of `kind`.
fn estimate(scene: &Scene, kind: EstimatorKind, n: u64) -> Row {
    let work = study::work(scene, kind, PointSet::Random, 7).unwrap();
    let mut job = ConvergeJob::new(work, 0.0, vec![n], 1).unwrap();
    job.step(u64::MAX).unwrap()[0]
}

fn assert_unbiased(id: &str, kind: EstimatorKind, r: &Row, exact: f64) {
    assert_eq!(r.nonfinite, 0, "{id} {}: non-finite samples", kind.name());
    let tol = 4.5 * r.std_error + 1e-12 * exact;
    assert!(
        (r.mean - exact).abs() <= tol,
        "{id} {}: {} vs {exact} ({:.1} standard errors)",
        kind.name(),
        r.mean,
        (r.mean - exact) / r.std_error
    );
}

#[test]
fn a_sphere_touching_or_just_above_the_receiver_is_evaluated() {
    // Touching at P with its centre at angle acos 0.8 from the normal: the sphere fills
    // the half space a·ω > 0, which with the horizon is a lune of E⊥ = π (1 + 0.8)/2.
    let touching = scene("shape = \"sphere\"\ncenter = [0.6, 0.0, 0.8]\nradius = 1.0\n");
    // Its centre on the normal at d = 1 + 4ε: wholly above the horizon, E = π (R/d)².
    let d = 1.0 + 4.0 * f64::EPSILON;
    let above = scene(&format!(
        "shape = \"sphere\"\ncenter = [0.0, 0.0, {d:?}]\nradius = 1.0\n"
    ));
    for (id, s, exact) in [
        ("touching", &touching, 0.9 * PI),
        ("1e-15 above", &above, PI / (d * d)),
    ] {
        let e = s.evaluate().unwrap();
        assert!(
            (e.irradiance - exact).abs() <= 1e-12 * exact,
            "{id}: eval {} vs {exact}",
            e.irradiance
        );
        for kind in [
            EstimatorKind::SolidAngle,
            EstimatorKind::Mis,
            EstimatorKind::CosineHemisphere,
        ] {
            assert_unbiased(id, kind, &estimate(s, kind, 100_000), exact);
        }
    }
}

#[test]
fn a_rectangle_too_thin_to_be_a_polygon_is_sampled_not_refused() {
    // A strip x ∈ [−0.5, 0.5], y = 1, z ∈ [0, h], h = 1e-15, standing on the horizon:
    // E ≈ ∫ dx ∫₀ʰ z / (x² + 1 + z²)² dz = (h²/2)(a/(1 + a²) + atan a), a = 0.5 (the
    // O(h²) relative corrections are far below the tolerances).
    let h = 1e-15;
    let s = scene(&format!(
        "shape = \"rectangle\"\ncorner = [-0.5, 1.0, 0.0]\nedges = [[1.0, 0.0, 0.0], [0.0, 0.0, {h:?}]]\n"
    ));
    let a = 0.5_f64;
    let exact = 0.5 * h * h * (a / (1.0 + a * a) + a.atan());
    let e = s.evaluate().unwrap();
    assert!(
        (e.irradiance - exact).abs() <= 1e-9 * exact,
        "eval {} vs {exact}",
        e.irradiance
    );
    for kind in [
        EstimatorKind::ProjectedSolidAngle,
        EstimatorKind::SphericalTriangleArvo,
        EstimatorKind::SolidAngle,
        EstimatorKind::Mis,
    ] {
        assert_unbiased("thin strip", kind, &estimate(&s, kind, 100_000), exact);
    }
}
