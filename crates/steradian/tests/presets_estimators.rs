//! Every Monte Carlo estimator on every preset scene: either it refuses with
//! "not applicable" (a disk for projected-solid-angle, say), or 400 000 random samples
//! land within 4.5 standard errors of the scene's exact E with visibility
//! (`Scene::evaluate`, closed forms); area sampling without the shadow ray lands on the
//! sum of the unoccluded parts instead. Nothing returns a non-finite sample. Where every
//! sample is equal (no variance seen), the gap to the exact value is bounded by what N
//! samples without one event allow.

use steradian::Error;
use steradian::estimate::estimators::{EstimatorKind, build_sample_estimator};
use steradian::estimate::runs::Row;
use steradian::estimate::study;
use steradian::progressive::ConvergeJob;
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

/// Samples per (estimator, preset).
const N: u64 = 400_000;

/// One run of `n` random samples of `kind`.
fn estimate(scene: &Scene, kind: EstimatorKind, n: u64, seed: u64) -> Row {
    let work = study::work(scene, kind, PointSet::Random, seed).expect("work");
    let mut job = ConvergeJob::new(work, 0.0, vec![n], 1).expect("job");
    job.step(u64::MAX).expect("step")[0]
}

#[test]
fn every_estimator_on_every_preset_is_unbiased_or_refuses() {
    let (mut checked, mut refused) = (0, 0);
    for name in Scene::preset_names() {
        let scene = Scene::preset(name).expect("the preset parses");
        let ev = scene.evaluate().expect("exact");
        let exact = ev.irradiance;
        let parts = ev
            .emitters
            .iter()
            .map(|e| e.unoccluded_irradiance)
            .sum::<f64>()
            + ev.sky.as_ref().map_or(0.0, |s| s.unoccluded_irradiance);
        let omega: f64 = ev.emitters.iter().map(|e| e.solid_angle).sum();
        for kind in EstimatorKind::ALL {
            // Quadrature rules are deterministic (their own tests); the naive (θ, φ)
            // estimator is biased on purpose (the gallery's case (d)).
            if kind.is_quadrature() || kind == EstimatorKind::ThetaPhiNaive {
                continue;
            }
            if let Err(e) = build_sample_estimator(kind, &scene) {
                assert!(
                    matches!(e, Error::NotApplicable { .. }),
                    "{name} {}: only 'not applicable' may refuse: {e}",
                    kind.name()
                );
                refused += 1;
                continue;
            }
            // Directions over the whole hemisphere almost never meet a light of 1e-6 sr
            // without a sky (the gallery's case (b) shows it): no variance is measured in
            // 4e5 samples, so the 4.5σ test has nothing to test.
            let blind = matches!(
                kind,
                EstimatorKind::UniformHemisphere
                    | EstimatorKind::CosineHemisphere
                    | EstimatorKind::ThetaPhi
            ) && scene.sky().is_none()
                && omega < 1e-4;
            if blind {
                continue;
            }
            let r = estimate(&scene, kind, N, 17);
            assert_eq!(r.nonfinite, 0, "{name} {}: non-finite samples", kind.name());
            let target = if kind == EstimatorKind::AreaNoVisibility {
                parts
            } else {
                exact
            };
            // Every sample equal (σ = 0) while the exact value differs: the estimator saw
            // no sample of the rare part (a light covering all but 3e-8 of the
            // hemisphere, say). N samples without one event bound its probability, and
            // with it the relative gap, by 14/N (e^(−14) ≈ 1e-6).
            let unseen = if r.std_error == 0.0 {
                14.0 / N as f64 * r.mean.abs()
            } else {
                0.0
            };
            let tol = 4.5 * r.std_error + 1e-12 * target.abs() + unseen;
            assert!(
                (r.mean - target).abs() <= tol,
                "{name} {}: {} vs {target} ({:.1} standard errors)",
                kind.name(),
                r.mean,
                (r.mean - target) / r.std_error
            );
            checked += 1;
        }
    }
    assert!(
        Scene::preset_names().len() >= 19,
        "the presets of assets/scenes"
    );
    assert!(
        checked >= 120,
        "estimator × preset pairs checked: {checked}"
    );
    assert!(refused >= 5, "pairs refused as not applicable: {refused}");
}
