//! The estimators of E = ∫ L cosθ dω against independent values: the public oracle
//! irradiance cases (closed forms evaluated at 50 digits, copied here with their ids),
//! the convergence rates they must show, and the failure modes they must expose.
#![allow(clippy::unwrap_used)]

use std::f64::consts::PI;
use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::failure::area_points_with_solid_angle_pdf;
use steradian::estimate::runs::Row;
use steradian::estimate::study::{self, Spec, converge};
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;
use steradian::{DVec3, Error};

fn receiver(point: [f64; 3], normal: [f64; 3]) -> String {
    format!("[receiver]\npoint = {point:?}\nnormal = {normal:?}\n")
}

fn polygon(vertices: &[[f64; 3]]) -> String {
    let v: Vec<String> = vertices.iter().map(|p| format!("{p:?}")).collect();
    format!(
        "[[emitter]]\nshape = \"polygon\"\nvertices = [{}]\n",
        v.join(", ")
    )
}

/// The public oracle irradiance cases: (id, scene, exact E).
fn oracle_scenes() -> Vec<(&'static str, String, f64)> {
    let z = [0.0, 0.0, 0.0];
    let up = [0.0, 0.0, 1.0];
    vec![
        (
            "F01_parallel_corner",
            receiver(z, up)
                + &polygon(&[
                    [0.0, 0.0, 1.0],
                    [1.0, 0.0, 1.0],
                    [1.0, 2.0, 1.0],
                    [0.0, 2.0, 1.0],
                ]),
            0.525_824_101_541_546_9,
        ),
        (
            "F03_perpendicular",
            receiver(z, up)
                + &polygon(&[
                    [0.5, 0.0, 0.0],
                    [0.5, 2.0, 0.0],
                    [0.5, 2.0, 1.0],
                    [0.5, 0.0, 1.0],
                ]),
            0.425_649_352_551_595_9,
        ),
        (
            "F05_coaxial_disk",
            receiver(z, up)
                + "[[emitter]]\nshape = \"disk\"\ncenter = [0.0, 0.0, 2.0]\nnormal = [0.0, 0.0, -1.0]\nradius = 1.0\n",
            0.628_318_530_717_958_6,
        ),
        (
            "F07_sphere_facing",
            receiver(z, up)
                + "[[emitter]]\nshape = \"sphere\"\ncenter = [0.0, 0.0, 3.0]\nradius = 1.0\n",
            0.349_065_850_398_865_9,
        ),
        (
            "F09_sphere_tilt80_partial",
            receiver(z, [0.984_807_753_012_208, 0.0, 0.173_648_177_666_930_41])
                + "[[emitter]]\nshape = \"sphere\"\ncenter = [0.0, 0.0, 2.0]\nradius = 1.0\n",
            0.171_831_975_127_395_68,
        ),
        (
            "F13_quad_straddling",
            receiver(
                [
                    0.188_893_611_710_611_86,
                    0.057_901_484_087_419_325,
                    0.116_045_773_707_597_5,
                ],
                [
                    0.554_361_571_644_442_3,
                    -0.021_834_056_413_734_725,
                    0.831_989_496_246_452_5,
                ],
            ) + &polygon(&[
                [
                    -1.029_322_092_783_472_5,
                    -0.909_270_719_993_505_1,
                    0.061_014_646_359_260_85,
                ],
                [
                    1.155_954_532_038_377_5,
                    -0.644_629_612_244_847_7,
                    -0.594_829_204_794_950_4,
                ],
                [
                    1.468_089_089_085_585,
                    1.022_671_941_962_832_7,
                    0.262_595_745_643_044_1,
                ],
                [
                    -0.717_187_535_736_265_1,
                    0.758_030_834_214_175_6,
                    0.918_439_596_797_255_2,
                ],
            ]),
            2.883_934_913_087_017,
        ),
        (
            "G01_uniform",
            receiver(z, up) + "[sky]\nmodel = \"uniform\"\nradiance = 1.0\n",
            PI,
        ),
        (
            "G03_cos",
            receiver(z, up) + "[sky]\nmodel = \"cos_theta\"\n",
            2.094_395_102_393_195_7,
        ),
        (
            "G04_cap_0p3",
            receiver(z, up) + "[sky]\nmodel = \"cap\"\nhalf_angle = 0.3\n",
            0.274_362_174_521_766_64,
        ),
    ]
}

fn run(scene: &Scene, kind: EstimatorKind, points: PointSet, n: u64, runs: u32) -> Vec<Row> {
    let spec = Spec {
        estimator: kind,
        points,
        samples: n,
        runs,
        seed: 2024,
    };
    let job = study::converge_job(scene, &spec);
    let mut job = job.unwrap();
    // Only the last level matters here: skip straight to it.
    let mut rows = Vec::new();
    while !job.is_done() {
        rows.extend(job.step(u64::MAX).unwrap());
    }
    rows
}

fn one(scene: &Scene, kind: EstimatorKind, n: u64) -> Row {
    // A single level of n samples and one run.
    let work = study::work(scene, kind, PointSet::Random, 99).unwrap();
    let reference = study::reference(scene).unwrap();
    let mut job = steradian::progressive::ConvergeJob::new(work, reference, vec![n], 1).unwrap();
    job.step(u64::MAX).unwrap()[0]
}

const UNBIASED: [EstimatorKind; 8] = [
    EstimatorKind::UniformHemisphere,
    EstimatorKind::CosineHemisphere,
    EstimatorKind::ThetaPhi,
    EstimatorKind::Area,
    EstimatorKind::SolidAngle,
    EstimatorKind::SphericalTriangleArvo,
    EstimatorKind::ProjectedSolidAngle,
    EstimatorKind::Mis,
];

#[test]
fn every_unbiased_estimator_lands_within_4_5_standard_errors_on_every_oracle_scene() {
    let mut checked = 0;
    for (id, text, exact) in oracle_scenes() {
        let scene = Scene::from_toml_str(&text).unwrap();
        for kind in UNBIASED {
            if let Err(e) = steradian::estimate::estimators::build_sample_estimator(kind, &scene) {
                assert!(
                    matches!(e, Error::NotApplicable { .. }),
                    "{id} {}: only 'not applicable' may refuse: {e}",
                    kind.name()
                );
                continue;
            }
            let r = one(&scene, kind, 1_000_000);
            assert_eq!(r.nonfinite, 0, "{id} {}: non-finite samples", kind.name());
            let tol = 4.5 * r.std_error + 1e-12 * exact;
            assert!(
                (r.mean - exact).abs() <= tol,
                "{id} {}: {} vs exact {exact} (4.5 se = {})",
                kind.name(),
                r.mean,
                4.5 * r.std_error
            );
            checked += 1;
        }
    }
    assert!(checked >= 50, "estimator x scene pairs checked: {checked}");
}

#[test]
fn theta_phi_naive_is_biased_by_its_analytic_bias() {
    // Forgetting sinθ turns ∫ L cosθ sinθ dθ dφ into ∫ L cosθ dθ dφ:
    // uniform sky 2π L0 instead of π L0; cap sky 2π L0 sin α instead of π L0 sin²α.
    for (text, limit) in [
        (
            receiver([0.0; 3], [0.0, 0.0, 1.0]) + "[sky]\nmodel = \"uniform\"\nradiance = 1.0\n",
            2.0 * PI,
        ),
        (
            receiver([0.0; 3], [0.0, 0.0, 1.0]) + "[sky]\nmodel = \"cap\"\nhalf_angle = 0.3\n",
            2.0 * PI * 0.3_f64.sin(),
        ),
    ] {
        let scene = Scene::from_toml_str(&text).unwrap();
        let r = one(&scene, EstimatorKind::ThetaPhiNaive, 1_000_000);
        assert!(
            (r.mean - limit).abs() <= 4.5 * r.std_error,
            "naive mean {} vs analytic limit {limit} (se {})",
            r.mean,
            r.std_error
        );
        let exact = study::reference(&scene).unwrap();
        assert!(
            (r.mean - exact).abs() > 100.0 * r.std_error,
            "visibly biased"
        );
    }
}

fn slope(rows: &[Row]) -> f64 {
    let pts: Vec<(f64, f64)> = rows.iter().map(|r| (r.samples as f64, r.rmse)).collect();
    steradian::estimate::stats::log_log_slope(&pts).unwrap()
}

#[test]
fn random_points_converge_at_minus_one_half() {
    let scene = Scene::unit_square();
    for kind in [
        EstimatorKind::CosineHemisphere,
        EstimatorKind::Area,
        EstimatorKind::SolidAngle,
    ] {
        let rows = run(&scene, kind, PointSet::Random, 1 << 14, 32);
        let s = slope(&rows[4..]);
        assert!(
            (-0.6..=-0.4).contains(&s),
            "{} random slope {s}",
            kind.name()
        );
    }
}

#[test]
fn sobol_on_area_and_solid_angle_sampling_is_steeper_than_minus_0_9() {
    let scene = Scene::unit_square();
    for kind in [EstimatorKind::Area, EstimatorKind::SolidAngle] {
        let rows = run(&scene, kind, PointSet::Sobol, 1 << 14, 16);
        let s = slope(&rows[2..]);
        assert!(s < -0.9, "{} sobol slope {s}", kind.name());
    }
}

#[test]
fn midpoint_quadrature_on_the_uniform_sky_falls_like_one_over_n() {
    let scene = Scene::from_toml_str(
        &(receiver([0.0; 3], [0.0, 0.0, 1.0]) + "[sky]\nmodel = \"uniform\"\n"),
    )
    .unwrap();
    let rows = run(
        &scene,
        EstimatorKind::QuadratureMidpoint,
        PointSet::Random,
        1 << 16,
        1,
    );
    let s = slope(&rows);
    assert!((-1.1..=-0.9).contains(&s), "midpoint slope {s}");
}

fn preset(name: &str) -> Scene {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../assets/scenes")
        .join(format!("{name}.toml"));
    Scene::from_path(&path).unwrap()
}

#[test]
fn area_sampling_blows_up_with_the_receiver_1e_3_below_a_large_light() {
    let scene = preset("close_light");
    let exact = study::reference(&scene).unwrap();
    let area = one(&scene, EstimatorKind::Area, 1 << 16);
    let cosine = one(&scene, EstimatorKind::CosineHemisphere, 1 << 16);
    let var = |r: &Row| r.std_error * r.std_error * r.samples as f64;
    assert!(
        var(&area) > 1e3 * var(&cosine).max(1e-12 * exact * exact),
        "area variance {} vs cosine {}",
        var(&area),
        var(&cosine)
    );
    assert!(area.mean.is_finite() && area.nonfinite == 0, "finite");
    assert!((cosine.mean - exact).abs() < 1e-3 * exact, "cosine is fine");
}

#[test]
fn hemisphere_sampling_misses_a_light_of_one_microsteradian() {
    let scene = preset("tiny_far_light");
    let omega = scene.evaluate().unwrap().emitters[0].solid_angle;
    assert!((5e-7..2e-6).contains(&omega), "Ω ≈ 1e-6: {omega}");
    // Uniform hemisphere: hit rate Ω/2π ≈ 1.6e-7, so 1e5 samples almost never hit.
    let rows = run(
        &scene,
        EstimatorKind::UniformHemisphere,
        PointSet::Random,
        100_000,
        8,
    );
    let last = rows.last().unwrap();
    assert!(last.rel_rmse > 0.5, "hemisphere rel RMSE {}", last.rel_rmse);
    let good = run(
        &scene,
        EstimatorKind::SolidAngle,
        PointSet::Random,
        100_000,
        8,
    );
    let last = good.last().unwrap();
    assert!(
        last.rel_rmse < 1e-3,
        "solid-angle rel RMSE {}",
        last.rel_rmse
    );
    assert_eq!(last.nonfinite, 0, "finite");
}

#[test]
fn a_light_grazing_the_horizon_wastes_solid_angle_samples_but_not_projected_ones() {
    let scene = preset("grazing_light");
    let exact = study::reference(&scene).unwrap();
    let sa = one(&scene, EstimatorKind::SolidAngle, 1 << 16);
    let proj = one(&scene, EstimatorKind::ProjectedSolidAngle, 1 << 16);
    assert!(
        (sa.mean - exact).abs() < 4.5 * sa.std_error,
        "solid-angle unbiased"
    );
    // Half the light is below the horizon: its solid-angle samples count zero, so the
    // variance per sample is far from zero, while projected sampling is exact.
    let var = |r: &Row| r.std_error * r.std_error * r.samples as f64;
    assert!(
        var(&sa) > 1e-3 * exact * exact,
        "solid-angle variance {}",
        var(&sa)
    );
    assert!(
        var(&proj) < 1e-20 * exact * exact,
        "projected variance {}",
        var(&proj)
    );
    assert!((proj.mean - exact).abs() < 1e-12 * exact, "projected exact");
}

#[test]
fn the_pole_in_theta_phi_zenith_light_is_weighted_2_over_alpha_when_sin_is_forgotten() {
    // A small disk of angular radius α at the zenith. The (θ, φ) map piles samples
    // at the pole, where sinθ → 0: with the Jacobian they are weighted down and the
    // estimate is right; without it the light counts 2/α times too much
    // (∫₀^α cosθ dθ · 2π = 2π sin α against π sin²α).
    let alpha: f64 = 0.01;
    let text = receiver([0.0; 3], [0.0, 0.0, 1.0])
        + &format!(
            "[[emitter]]\nshape = \"disk\"\ncenter = [0.0, 0.0, 1.0]\nnormal = [0.0, 0.0, -1.0]\nradius = {}\n",
            alpha.tan()
        );
    let scene = Scene::from_toml_str(&text).unwrap();
    let exact = study::reference(&scene).unwrap();
    assert!(
        (exact - PI * alpha.sin().powi(2)).abs() < 1e-12 * exact,
        "disk E"
    );
    let good = one(&scene, EstimatorKind::ThetaPhi, 1 << 18);
    assert!(
        (good.mean - exact).abs() < 4.5 * good.std_error,
        "theta-phi unbiased"
    );
    assert_eq!(good.nonfinite, 0, "no NaN at the pole");
    let naive = one(&scene, EstimatorKind::ThetaPhiNaive, 1 << 18);
    let limit = 2.0 * PI * alpha.sin();
    assert!(
        (naive.mean - limit).abs() < 4.5 * naive.std_error,
        "naive {} vs {limit}",
        naive.mean
    );
}

#[test]
fn a_triangle_below_pbrt_threshold_is_sampled_without_nan() {
    let scene = preset("small_triangle");
    let omega = scene.evaluate().unwrap().emitters[0].solid_angle;
    assert!(omega < 3e-4, "Ω < 3e-4: {omega}");
    let exact = study::reference(&scene).unwrap();
    for kind in [
        EstimatorKind::SolidAngle,
        EstimatorKind::SphericalTriangleArvo,
        EstimatorKind::ProjectedSolidAngle,
    ] {
        let r = one(&scene, kind, 1 << 16);
        assert_eq!(r.nonfinite, 0, "{}: no NaN", kind.name());
        assert!(
            (r.mean - exact).abs() <= 4.5 * r.std_error + 1e-12 * exact,
            "{}: {} vs {exact}",
            kind.name(),
            r.mean
        );
    }
}

#[test]
fn pbrt_fallback_area_points_with_pdf_one_over_omega_are_biased_by_64_percent_and_ours_are_not() {
    let scene = preset("thin_edge_on_rectangle");
    let exact = study::reference(&scene).unwrap();
    let omega = scene.evaluate().unwrap().emitters[0].solid_angle;
    assert!(omega < 1e-3, "Ω < 1e-3: {omega}");
    let steradian::geometry::Shape::Rectangle(rect) = scene.emitters()[0].shape() else {
        panic!("the preset is a rectangle")
    };
    let w = area_points_with_solid_angle_pdf(scene.receiver(), rect, 1.0, 1 << 18, 5).unwrap();
    let bias = w.mean() / exact - 1.0;
    // Independent value of the bias: a 1-D midpoint integral over the strip's length
    // (the strip is 0.001 wide, so cosθᵢ and R hardly vary across it).
    let (h, a, b) = (0.05_f64, 0.2_f64, 2.2_f64);
    let n = 200_000;
    let dx = (b - a) / f64::from(n);
    let (mut om, mut e, mut m) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let x = a + (f64::from(i) + 0.5) * dx;
        let r = x.hypot(h);
        om += h / r.powi(3) * dx;
        e += (h / r) * (h / r.powi(3)) * dx;
        m += h / r * dx;
    }
    let predicted = om * (m / (b - a)) / e - 1.0;
    assert!(
        (-0.66..=-0.62).contains(&predicted),
        "predicted bias {predicted}"
    );
    assert!(
        (bias - predicted).abs() < 0.01,
        "fallback bias {bias} vs predicted {predicted}"
    );
    for kind in [EstimatorKind::SolidAngle, EstimatorKind::Area] {
        let r = one(&scene, kind, 1 << 18);
        assert!(
            (r.mean - exact).abs() < 4.5 * r.std_error,
            "{} unbiased: {} vs {exact}",
            kind.name(),
            r.mean
        );
    }
    let _ = DVec3::ZERO;
}

#[test]
fn estimators_that_do_not_apply_say_so() {
    let scene = preset("disk_light");
    let e = steradian::estimate::estimators::build_sample_estimator(
        EstimatorKind::ProjectedSolidAngle,
        &scene,
    )
    .err()
    .unwrap();
    assert!(e.to_string().contains("emitter[0]"), "{e}");
    let e = EstimatorKind::from_name("nope").unwrap_err();
    assert_eq!(
        e.field(),
        "estimator",
        "unknown estimator names the core's field"
    );
}

#[test]
fn results_are_bit_identical_whatever_the_thread_count() {
    let scene = preset("mixed");
    let spec = Spec {
        estimator: EstimatorKind::SolidAngle,
        points: PointSet::Sobol,
        samples: 5000,
        runs: 3,
        seed: 7,
    };
    let go = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| converge(&scene, &spec, &mut |_| {}, None).unwrap())
    };
    let a = go(1);
    let b = go(2);
    for (x, y) in a.rows.iter().zip(&b.rows) {
        assert_eq!(
            x.mean.to_bits(),
            y.mean.to_bits(),
            "mean at N = {}",
            x.samples
        );
        assert_eq!(
            x.rmse.to_bits(),
            y.rmse.to_bits(),
            "rmse at N = {}",
            x.samples
        );
    }
}
