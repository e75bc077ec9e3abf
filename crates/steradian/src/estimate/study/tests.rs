//! Unit tests of the convergence studies (a part of `estimate::study`).
use super::*;
use crate::estimate::figures::figures_of;

fn square() -> Scene {
    Scene::from_toml_str(include_str!(
        "../../../../../assets/scenes/rectangle_light.toml"
    ))
    .expect("the preset parses")
}

#[test]
fn sobol_rows_carry_the_spread_over_runs_not_the_iid_error() {
    let spec = Spec {
        estimator: EstimatorKind::Area,
        points: PointSet::Sobol,
        samples: 4096,
        runs: 8,
        seed: 5,
    };
    let c = converge(&square(), &spec, &mut |_| {}, None).expect("study");
    assert_eq!(c.levels, "powers of 2", "levels rule");
    let n: Vec<u64> = c.rows.iter().map(|r| r.samples).collect();
    assert!(n.iter().all(|n| n.is_power_of_two()), "levels {n:?}");
    let mut job = converge_job(&square(), &spec).expect("job");
    job.step(u64::MAX).expect("step");
    let (spread, iid) = (
        c.rows.last().unwrap().std_error,
        job.rows().last().unwrap().std_error,
    );
    // Scrambled Sobol' on a smooth integrand: the runs agree far better than iid
    // points would (the iid error of a run mean is iid / √runs).
    assert!(
        spread > 0.0 && spread * 10.0 < iid / 8f64.sqrt(),
        "spread {spread:e}, iid {iid:e}"
    );
    // The spread agrees with the RMSE over the runs (no bias to speak of).
    let rmse = c.rows.last().unwrap().rmse;
    assert!(
        spread < rmse && spread > 0.2 * rmse,
        "spread {spread:e}, rmse {rmse:e}"
    );
}

#[test]
fn compare_refuses_bad_counts_before_any_work() {
    let scene = square();
    for (samples, runs, field) in [
        (0, 1, "samples"),
        (crate::estimate::runs::MAX_SAMPLES + 1, 1, "samples"),
        (8, 0, "runs"),
    ] {
        for kind in [EstimatorKind::QuadratureMidpoint, EstimatorKind::Area] {
            let e = compare_study(&scene, kind, None, samples, runs, 1).expect_err("refused");
            assert_eq!(e.field(), field, "{kind:?} {samples} x {runs}: {e}");
        }
    }
}

#[test]
fn figures_of_a_convergence_study_equal_compare_at_the_same_n_runs_and_seed() {
    let scene = square();
    let reference = reference(&scene).expect("exact E");
    // Exact E of the unit square at height 1 (Lambert's polygon formula, independent of the estimators).
    assert!(
        (reference - 0.752_274_688_454_107).abs() < 1e-12,
        "reference {reference}"
    );
    for (kind, points) in [
        (EstimatorKind::Area, PointSet::Sobol),
        (EstimatorKind::CosineHemisphere, PointSet::Random),
        (EstimatorKind::SolidAngle, PointSet::Jittered),
    ] {
        let spec = Spec {
            estimator: kind,
            points,
            samples: 4096,
            runs: 4,
            seed: 7,
        };
        let mut job = converge_job(&scene, &spec).expect("a job");
        job.step(u64::MAX).expect("runs");
        let (c, basis) = compare_study(&scene, kind, Some(points), 4096, 4, 7).expect("compare");
        let (race, race_basis) =
            figures_of(kind, Some(points), job.rows(), reference, 4).expect("rows");
        assert_eq!(basis, race_basis, "{kind:?} measured alike");
        // The figures are the race's, bit for bit (timings aside).
        let f = race;
        assert_eq!(f.mean.to_bits(), c.mean.to_bits(), "{kind:?} mean");
        assert_eq!(f.rmse.to_bits(), c.rmse.to_bits(), "{kind:?} rmse");
        assert_eq!(
            f.variance_per_sample.to_bits(),
            c.variance_per_sample.to_bits(),
            "{kind:?} variance"
        );
        assert_eq!(
            f.ms_to_rel_1e3.is_some(),
            c.ms_to_rel_1e3.is_some(),
            "{kind:?} reaches 1e-3"
        );
    }
}

#[test]
fn figures_follow_the_documented_formulas() {
    let row = Row {
        samples: 100,
        mean: 1.0,
        std_error: 0.1,
        rmse: 0.05,
        rel_rmse: 0.05,
        nonfinite: 0,
        zero_pdf: 0,
        seconds: 4e-6,
    };
    let f = figures(EstimatorKind::Area, &[row], 1.0, 4).expect("a row");
    // s² = N se² = 100 × 0.01 = 1; 4 µs over 400 samples = 10 ns; 1 / (1 × 1e-8) = 1e8;
    // (1 / 1e-6) samples × 10 ns = 10 ms.
    assert!((f.variance_per_sample - 1.0).abs() < 1e-12, "{f:?}");
    assert!((f.ns_per_sample - 10.0).abs() < 1e-9, "{f:?}");
    assert!((f.efficiency / 1e8 - 1.0).abs() < 1e-9, "{f:?}");
    assert!(
        f.ms_to_rel_1e3.is_some_and(|m| (m - 10.0).abs() < 1e-9),
        "{f:?}"
    );
    let biased = Row { mean: 1.5, ..row };
    let f = figures(EstimatorKind::Area, &[biased], 1.0, 4).expect("a row");
    assert_eq!(f.ms_to_rel_1e3, None, "bias 0.5 > 1e-3 + 4·0.1/√4");
    assert_eq!(figures(EstimatorKind::Area, &[], 1.0, 4), None, "no rows");
    let q = Row {
        mean: 1.0005,
        seconds: 0.002,
        ..row
    };
    let f = figures(EstimatorKind::QuadratureGauss, &[row, q], 1.0, 4).expect("rows");
    assert!((f.rmse - 5e-4).abs() < 1e-12, "quadrature error {f:?}");
    assert!(
        f.ms_to_rel_1e3.is_some_and(|m| (m - 0.004).abs() < 1e-12),
        "the first row within 1e-3: {f:?}"
    );
    assert_eq!(
        cumulative_seconds(&[row, q]),
        vec![4e-6, 4e-6 + 0.002],
        "running sum"
    );
}

#[test]
fn filters_parse_and_select_exactly_the_named_pairs() {
    let scene = square();
    let e = parse_estimators("area, solid-angle,area").expect("names");
    assert_eq!(
        e,
        vec![EstimatorKind::Area, EstimatorKind::SolidAngle],
        "order kept, duplicates dropped"
    );
    let p = parse_point_sets("sobol,grid").expect("names");
    assert_eq!(p, vec![Some(PointSet::Sobol), None], "grid is None");
    let pairs = select(&scene, Some(&e), Some(&p));
    assert_eq!(
        pairs,
        vec![
            (EstimatorKind::Area, Some(PointSet::Sobol)),
            (EstimatorKind::SolidAngle, Some(PointSet::Sobol)),
        ],
        "exactly the named pairs"
    );
    assert_eq!(select(&scene, None, None), applicable(&scene), "no filter");
    let err = parse_estimators("area,nope").expect_err("unknown");
    assert_eq!(err.field(), "estimators", "names the option: {err}");
    let err = parse_point_sets("halton").expect_err("unknown");
    assert_eq!(err.field(), "points", "names the option: {err}");
    assert!(parse_estimators(" , ").is_err(), "empty list");
}
