//! Visibility in every Monte Carlo estimator, against independent values: the public
//! occlusion oracle cases (two independent 30-digit methods, copied here with their ids
//! and their `unoccluded_sum`), a sun behind and beside a lamp (closed forms written
//! here), and bit-for-bit checks that visibility costs nothing where nothing overlaps.
#![allow(clippy::unwrap_used)]

use std::f64::consts::PI;
use std::fmt::Write as _;
use steradian::Error;
use steradian::estimate::estimators::{EstimatorKind, build_sample_estimator};
use steradian::estimate::runs::Row;
use steradian::estimate::study::{self, Spec};
use steradian::progressive::ConvergeJob;
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

/// One occlusion oracle case: the scene text, the visible E and the sum of the parts.
struct Case {
    id: &'static str,
    scene: &'static str,
    value: &'static str,
    unoccluded_sum: &'static str,
}

const CASES: [Case; 8] = [
    Case {
        id: "O01_lamp_uniform_sky",
        scene: r#"[receiver]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[sky]
model = "uniform"
radiance = 0.5

[[emitter]]
shape = "rectangle"
corner = [-0.3, -0.5, 1.2]
edges = [[1.0, 0.0, 0.0], [0.0, 0.8, 0.0]]
radiance = 2.0
two_sided = true
"#,
        value: "2.23974621068767463168428413730",
        unoccluded_sum: "2.4627295053186007",
    },
    Case {
        id: "O03_cap_sky_partly_behind_lamp",
        scene: r#"[receiver]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[sky]
model = "cap"
radiance = 20.0
half_angle = 0.2

[[emitter]]
shape = "rectangle"
corner = [0.05, -0.5, 1.0]
edges = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
radiance = 1.0
two_sided = true
"#,
        value: "2.16476283119344922639790285012",
        unoccluded_sum: "3.014495212498033",
    },
    Case {
        id: "O04_penumbra_half_hidden",
        scene: r#"[receiver]
point = [0.05, 0.1, 0.0]
normal = [0.0, 0.0, 1.0]

[[emitter]]
shape = "rectangle"
corner = [-0.5, -0.5, 2.0]
edges = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
radiance = 1.0
two_sided = true

[[occluder]]
shape = "rectangle"
corner = [0.0, -1.0, 1.0]
edges = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]]
"#,
        value: "0.101548063179431933432606363024",
        unoccluded_sum: "0.22961022167205786",
    },
    Case {
        id: "O05_two_lamps_one_behind_other",
        scene: r#"[receiver]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[[emitter]]
shape = "rectangle"
corner = [-0.2, -0.3, 1.0]
edges = [[0.5, 0.0, 0.0], [0.0, 0.5, 0.0]]
radiance = 3.0
two_sided = true

[[emitter]]
shape = "rectangle"
corner = [-0.5, -0.5, 2.0]
edges = [[1.5, 0.0, 0.0], [0.0, 1.25, 0.0]]
radiance = 1.0
two_sided = true
"#,
        value: "0.872065075942201985417858375475",
        unoccluded_sum: "1.0802202386203588",
    },
    Case {
        id: "O08_window_uniform_sky",
        scene: r#"[receiver]
point = [0.0, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]

[sky]
model = "uniform"
radiance = 1.0

[[occluder]]
shape = "rectangle"
corner = [1.0, -16.0, -16.0]
edges = [[0.0, 32.0, 0.0], [0.0, 0.0, 15.875]]

[[occluder]]
shape = "rectangle"
corner = [1.0, -16.0, 0.5]
edges = [[0.0, 32.0, 0.0], [0.0, 0.0, 15.5]]

[[occluder]]
shape = "rectangle"
corner = [1.0, -16.0, -0.125]
edges = [[0.0, 15.625, 0.0], [0.0, 0.0, 0.625]]

[[occluder]]
shape = "rectangle"
corner = [1.0, 0.25, -0.125]
edges = [[0.0, 15.75, 0.0], [0.0, 0.0, 0.625]]
"#,
        value: "0.335464526969744397535708837056",
        unoccluded_sum: "3.141592653589793",
    },
    Case {
        id: "O09_one_sided_lamp_from_behind",
        scene: r#"[receiver]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[sky]
model = "uniform"
radiance = 0.6

[[emitter]]
shape = "rectangle"
corner = [-0.5, -0.5, 1.0]
edges = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
radiance = 1.0
two_sided = false

[[emitter]]
shape = "rectangle"
corner = [0.25, -0.5, 1.5]
edges = [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]
radiance = 2.0
two_sided = false
"#,
        value: "1.57693566177170560287602448368",
        unoccluded_sum: "2.425391374256569",
    },
    Case {
        id: "O11_sphere_blocker_rect_lamp",
        scene: r#"[receiver]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[[emitter]]
shape = "rectangle"
corner = [-1.0, -1.0, 3.0]
edges = [[2.0, 0.0, 0.0], [0.0, 2.0, 0.0]]
radiance = 1.0
two_sided = true

[[occluder]]
shape = "sphere"
center = [0.2, 0.1, 1.5]
radius = 0.3
"#,
        value: "0.266660157844754665394917756671",
        unoccluded_sum: "0.3874136329361557",
    },
    Case {
        id: "O12_rect_blocker_disk_lamp",
        scene: r#"[receiver]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[[emitter]]
shape = "disk"
center = [0.2, 0.0, 2.0]
normal = [0.0, 0.3, 1.0]
radius = 1.0
radiance = 1.0
two_sided = true

[[occluder]]
shape = "rectangle"
corner = [0.1, -1.0, 1.0]
edges = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]]
"#,
        value: "0.325853655797551031615269091778",
        unoccluded_sum: "0.6102935673654206",
    },
];

/// The unbiased Monte Carlo estimators.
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

/// The light estimators (those that sample the emitters and the sky directly).
const LIGHT: [EstimatorKind; 5] = [
    EstimatorKind::Area,
    EstimatorKind::SolidAngle,
    EstimatorKind::SphericalTriangleArvo,
    EstimatorKind::ProjectedSolidAngle,
    EstimatorKind::Mis,
];

fn num(s: &str) -> f64 {
    s.parse().unwrap()
}

/// One run of `n` random samples of `kind` (the reference only affects the RMSE).
fn estimate(scene: &Scene, kind: EstimatorKind, n: u64, seed: u64) -> Row {
    let work = study::work(scene, kind, PointSet::Random, seed).unwrap();
    let mut job = ConvergeJob::new(work, 0.0, vec![n], 1).unwrap();
    job.step(u64::MAX).unwrap()[0]
}

/// Builds `kind`, or `None` when it honestly does not apply (a disk for
/// projected-solid-angle or Arvo).
fn applies(scene: &Scene, kind: EstimatorKind, id: &str) -> bool {
    match build_sample_estimator(kind, scene) {
        Ok(_) => true,
        Err(e) => {
            assert!(
                matches!(e, Error::NotApplicable { .. }),
                "{id} {}: only 'not applicable' may refuse: {e}",
                kind.name()
            );
            false
        }
    }
}

fn assert_unbiased(id: &str, kind: EstimatorKind, r: &Row, exact: f64) {
    assert_eq!(r.nonfinite, 0, "{id} {}: non-finite samples", kind.name());
    let tol = 4.5 * r.std_error + 1e-12 * exact.abs();
    assert!(
        (r.mean - exact).abs() <= tol,
        "{id} {}: {} vs exact {exact} ({:.1} standard errors)",
        kind.name(),
        r.mean,
        (r.mean - exact) / r.std_error
    );
}

#[test]
fn every_unbiased_estimator_lands_within_4_5_standard_errors_on_the_occlusion_cases() {
    let mut checked = 0;
    for case in &CASES {
        let scene = Scene::from_toml_str(case.scene).unwrap();
        let exact = num(case.value);
        for kind in UNBIASED {
            if !applies(&scene, kind, case.id) {
                continue;
            }
            let r = estimate(&scene, kind, 1_000_000, 11);
            assert_unbiased(case.id, kind, &r, exact);
            checked += 1;
        }
    }
    assert!(checked >= 55, "estimator x case pairs checked: {checked}");
}

#[test]
fn area_without_the_shadow_ray_converges_to_the_sum_of_the_parts_not_to_what_is_seen() {
    for case in CASES.iter().filter(|c| {
        ["O01", "O04", "O05", "O08", "O11"]
            .iter()
            .any(|p| c.id.starts_with(p))
    }) {
        let scene = Scene::from_toml_str(case.scene).unwrap();
        let r = estimate(&scene, EstimatorKind::AreaNoVisibility, 1_000_000, 5);
        let sum = num(case.unoccluded_sum);
        let seen = num(case.value);
        assert!(
            (r.mean - sum).abs() <= 4.5 * r.std_error + 1e-12 * sum,
            "{}: {} vs the unoccluded sum {sum}",
            case.id,
            r.mean
        );
        assert!(
            (r.mean - seen).abs() > 100.0 * r.std_error,
            "{}: {} must stay far from the visible value {seen}",
            case.id,
            r.mean
        );
    }
}

/// Lambert's formula for a convex polygon wholly above the receiver's horizon
/// (receiver at the origin, normal +Z), written here: E = (L/2) |Σ Γᵢ z·unit(vᵢ × vᵢ₊₁)|
/// with Γᵢ = atan2(|vᵢ × vᵢ₊₁|, vᵢ·vᵢ₊₁).
fn lambert(v: &[[f64; 3]], l: f64) -> f64 {
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut s = 0.0;
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        let c = cross(a, b);
        let len = dot(c, c).sqrt();
        s += len.atan2(dot(a, b)) * c[2] / len;
    }
    0.5 * l * s.abs()
}

/// A sun: a cap sky of half-angle 1e-4 and L0 = 1e6 about the receiver normal, whose E
/// alone is π L0 sin²α.
const SUN: &str = "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n\n[sky]\nmodel = \"cap\"\nradiance = 1e6\nhalf_angle = 1e-4\n";

fn square_at(x0: f64) -> String {
    format!(
        "\n[[emitter]]\nshape = \"rectangle\"\ncorner = [{x0:?}, -0.5, 1.0]\nedges = [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]\nradiance = 1.0\n"
    )
}

fn square_vertices(x0: f64) -> [[f64; 3]; 4] {
    [
        [x0, -0.5, 1.0],
        [x0 + 1.0, -0.5, 1.0],
        [x0 + 1.0, 0.5, 1.0],
        [x0, 0.5, 1.0],
    ]
}

#[test]
fn a_sun_alone_is_importance_sampled_by_every_light_estimator() {
    let scene = Scene::from_toml_str(SUN).unwrap();
    let exact = PI * 1e6 * 1e-4_f64.sin().powi(2);
    for kind in LIGHT {
        let r = estimate(&scene, kind, 1 << 16, 3);
        assert!(r.std_error > 0.0, "{}: not 0 ± 0", kind.name());
        assert!(
            r.std_error < 1e-2 * exact,
            "{}: the cone finds the sun (se {})",
            kind.name(),
            r.std_error
        );
        assert_unbiased("sun", kind, &r, exact);
    }
}

#[test]
fn a_sun_behind_the_unit_square_is_hidden_and_beside_it_is_counted() {
    // Behind: the zenith cap lies within the square's solid angle, so E is the
    // square's alone; beside (square moved to x in [0.5, 1.5]): the sum.
    let behind = Scene::from_toml_str(&(SUN.to_string() + &square_at(-0.5))).unwrap();
    let beside = Scene::from_toml_str(&(SUN.to_string() + &square_at(0.5))).unwrap();
    let sun = PI * 1e6 * 1e-4_f64.sin().powi(2);
    let e_behind = lambert(&square_vertices(-0.5), 1.0);
    assert!(
        (e_behind - 0.752_274_688_454_107).abs() < 1e-14,
        "the unit square's E"
    );
    let e_beside = lambert(&square_vertices(0.5), 1.0) + sun;
    for kind in LIGHT {
        let r = estimate(&behind, kind, 1_000_000, 8);
        assert_unbiased("sun behind the square", kind, &r, e_behind);
        let r = estimate(&beside, kind, 1_000_000, 9);
        assert_unbiased("sun beside the square", kind, &r, e_beside);
    }
    let r = estimate(&behind, EstimatorKind::AreaNoVisibility, 1_000_000, 4);
    assert_unbiased(
        "sum of the parts",
        EstimatorKind::AreaNoVisibility,
        &r,
        e_behind + sun,
    );
}

#[test]
fn an_occluder_that_overlaps_nothing_changes_no_bit() {
    // The occluder sits below the horizon, or off to the side of everything: no cone
    // overlaps, so every estimate is bit for bit that of the scene without it.
    let base = "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n\n[sky]\nmodel = \"cap\"\nhalf_angle = 0.3\n"
        .to_string()
        + &square_at(1.0);
    let below = "\n[[occluder]]\nshape = \"sphere\"\ncenter = [0.0, 0.0, -3.0]\nradius = 1.0\n";
    let aside = "\n[[occluder]]\nshape = \"rectangle\"\ncorner = [-3.0, -0.5, 1.0]\nedges = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\n";
    let plain = Scene::from_toml_str(&base).unwrap();
    for extra in [below, aside] {
        let blocked = Scene::from_toml_str(&(base.clone() + extra)).unwrap();
        for kind in EstimatorKind::ALL
            .into_iter()
            .filter(|k| !k.is_quadrature())
        {
            let a = estimate(&plain, kind, 5000, 17);
            let b = estimate(&blocked, kind, 5000, 17);
            assert_eq!(a.mean.to_bits(), b.mean.to_bits(), "{} mean", kind.name());
            assert_eq!(
                a.std_error.to_bits(),
                b.std_error.to_bits(),
                "{} std error",
                kind.name()
            );
        }
    }
    // Where nothing overlaps, area sampling with and without its shadow ray is one
    // computation.
    let unit = Scene::unit_square();
    let a = estimate(&unit, EstimatorKind::Area, 5000, 1);
    let b = estimate(&unit, EstimatorKind::AreaNoVisibility, 5000, 1);
    assert_eq!(
        a.mean.to_bits(),
        b.mean.to_bits(),
        "area = area-no-visibility"
    );
}

#[test]
fn occlusion_results_are_bit_identical_whatever_the_thread_count() {
    let scene = Scene::from_toml_str(CASES[2].scene).unwrap();
    for kind in [
        EstimatorKind::CosineHemisphere,
        EstimatorKind::Area,
        EstimatorKind::Mis,
    ] {
        let spec = Spec {
            estimator: kind,
            points: PointSet::Sobol,
            samples: 4096,
            runs: 3,
            seed: 7,
        };
        let exact = num(CASES[2].value);
        let go = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| {
                    let work = study::work(&scene, spec.estimator, spec.points, spec.seed).unwrap();
                    let levels = study::levels_for(spec.points, 1, spec.samples, 4);
                    let mut job = ConvergeJob::new(work, exact, levels, spec.runs).unwrap();
                    while !job.is_done() {
                        job.step(u64::MAX).unwrap();
                    }
                    job.rows().to_vec()
                })
        };
        let (a, b) = (go(1), go(2));
        assert_eq!(a.len(), b.len(), "same levels");
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.mean.to_bits(), y.mean.to_bits(), "{} mean", kind.name());
            assert_eq!(x.rmse.to_bits(), y.rmse.to_bits(), "{} rmse", kind.name());
        }
    }
}

#[test]
fn a_hundred_emitters_are_estimated_and_occluders_do_not_count() {
    // A 10 x 10 grid of 0.05 squares at z = 1 (none overlapping as seen from P), plus
    // 30 occluders off to the side; E is the sum of Lambert's formula per square.
    let mut text = "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n".to_string();
    let mut exact = 0.0;
    for i in 0..10 {
        for j in 0..10 {
            let (x, y) = (-0.5 + 0.1 * f64::from(i), -0.5 + 0.1 * f64::from(j));
            write!(
                text,
                "\n[[emitter]]\nshape = \"rectangle\"\ncorner = [{x:?}, {y:?}, 1.0]\nedges = [[0.05, 0.0, 0.0], [0.0, 0.05, 0.0]]\n"
            )
            .unwrap();
            exact += lambert(
                &[
                    [x, y, 1.0],
                    [x + 0.05, y, 1.0],
                    [x + 0.05, y + 0.05, 1.0],
                    [x, y + 0.05, 1.0],
                ],
                1.0,
            );
        }
    }
    for k in 0..30 {
        write!(
            text,
            "\n[[occluder]]\nshape = \"sphere\"\ncenter = [{:?}, 5.0, 0.5]\nradius = 0.1\n",
            f64::from(k) - 15.0
        )
        .unwrap();
    }
    let scene = Scene::from_toml_str(&text).unwrap();
    assert_eq!(scene.emitters().len(), 100, "100 emitters");
    for kind in [
        EstimatorKind::Area,
        EstimatorKind::SolidAngle,
        EstimatorKind::Mis,
    ] {
        let r = estimate(&scene, kind, 1 << 14, 21);
        assert_unbiased("100 emitters", kind, &r, exact);
    }
}

fn blocker_preset() -> Scene {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/scenes/blocker.toml");
    Scene::from_path(&path).unwrap()
}

#[test]
fn traces_show_the_shadow_ray_where_the_blocker_is_written_out_here() {
    use steradian::progressive::Tracer;
    // The blocker preset: lamp at z = 1 over [-0.5, 0.5]², occluder at z = 0.5 over
    // x in [0, 1], y in [-1, 1]. The segment from the origin to (x, y, 1) crosses
    // z = 0.5 at (x/2, y/2): hidden exactly when x ≥ 0.
    let scene = blocker_preset();
    let t = Tracer::new(&scene, EstimatorKind::Area, PointSet::Random, 3, 0, 4096).unwrap();
    let (mut hidden, mut seen) = (0, 0);
    for s in t.samples(0, 4096) {
        let part = &s.parts[0];
        let x = part.point.unwrap();
        assert_eq!(part.occluded, x.x > 0.0, "shadow ray to {x}");
        if part.occluded {
            hidden += 1;
            assert_eq!(s.contribution, Some(0.0), "a hidden point counts 0");
            assert_eq!(part.hit, None, "hidden: no hit");
        } else {
            seen += 1;
            assert!(s.contribution.unwrap() > 0.0, "a seen point counts");
        }
    }
    assert!(
        hidden > 1800 && seen > 1800,
        "about half hidden: {hidden} / {seen}"
    );
    let t = Tracer::new(
        &scene,
        EstimatorKind::CosineHemisphere,
        PointSet::Random,
        3,
        0,
        4096,
    )
    .unwrap();
    for s in t.samples(0, 4096) {
        let w = s.parts[0].dir;
        let (u, v) = (w.x / w.z, w.y / w.z);
        let on_lamp = w.z > 0.0 && u.abs() <= 0.5 && v.abs() <= 0.5;
        assert_eq!(
            s.parts[0].hit.is_some(),
            on_lamp && u < 0.0,
            "direction {w}: the lamp is seen only where the blocker is not in front"
        );
    }
}

#[test]
fn the_blocker_preset_shows_half_the_unit_square_and_area_without_shadows_all_of_it() {
    // By the mirror symmetry x → −x the visible half gives exactly E_square / 2.
    let scene = blocker_preset();
    let square = 0.752_274_688_454_107;
    for kind in [
        EstimatorKind::CosineHemisphere,
        EstimatorKind::Area,
        EstimatorKind::SolidAngle,
        EstimatorKind::ProjectedSolidAngle,
        EstimatorKind::Mis,
    ] {
        let r = estimate(&scene, kind, 1 << 18, 12);
        assert_unbiased("blocker", kind, &r, square / 2.0);
    }
    let r = estimate(&scene, EstimatorKind::AreaNoVisibility, 1 << 18, 12);
    assert_unbiased(
        "blocker, no shadow ray",
        EstimatorKind::AreaNoVisibility,
        &r,
        square,
    );
}
