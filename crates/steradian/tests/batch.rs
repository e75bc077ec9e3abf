//! The batched estimator path against the scalar reference and against closed forms:
//! the same estimator sample by sample (up to rounding), unbiased through the engine on
//! several scenes (the unit square, a tilted receiver with a rectangle and a triangle, a
//! lamp seen from its back, the blocker preset), and the block point generator equal to
//! the sequential one bit for bit.
#![allow(clippy::unwrap_used)]

use steradian::estimate::estimators::{EstimatorKind, build_sample_estimator};
use steradian::estimate::study::{Spec, converge_job};
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

const BATCHED: [EstimatorKind; 7] = [
    EstimatorKind::UniformHemisphere,
    EstimatorKind::CosineHemisphere,
    EstimatorKind::Area,
    EstimatorKind::AreaNoVisibility,
    EstimatorKind::SolidAngle,
    EstimatorKind::SphericalTriangleArvo,
    EstimatorKind::Mis,
];

/// Whether `kind` has a batched kernel for scene `name`: solid-angle sampling and MIS
/// (whose light samples are solid-angle ones) are batched for rectangles only (the tilted
/// scene has a triangle: the scalar path runs).
fn expect_batched(kind: EstimatorKind, name: &str) -> bool {
    !(matches!(kind, EstimatorKind::SolidAngle | EstimatorKind::Mis) && name == "tilted")
}

fn blocker() -> Scene {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/scenes/blocker.toml");
    Scene::from_path(&path).unwrap()
}

/// A tilted receiver off the origin under a slanted two-sided rectangle and a triangle.
fn tilted() -> Scene {
    Scene::from_toml_str(
        r#"[receiver]
point = [0.1, -0.2, 0.05]
normal = [0.3, 0.1, 1.0]

[[emitter]]
shape = "rectangle"
corner = [-0.4, -0.6, 1.3]
edges = [[0.9, 0.0, 0.2], [0.0, 1.1, 0.0]]
radiance = 1.5
two_sided = true

[[emitter]]
shape = "triangle"
vertices = [[0.8, 0.2, 0.7], [1.4, 0.3, 0.9], [1.0, 0.9, 0.8]]
radiance = 3.0
two_sided = true
"#,
    )
    .unwrap()
}

/// A one-sided lamp facing up, above P (P sees its back: no light), beside a one-sided
/// lamp facing down.
fn backs() -> Scene {
    Scene::from_toml_str(
        r#"[receiver]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[[emitter]]
shape = "rectangle"
corner = [-0.5, -0.5, 1.0]
edges = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
radiance = 1.0
two_sided = false

[[emitter]]
shape = "rectangle"
corner = [1.0, -0.5, 1.0]
edges = [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]
radiance = 2.0
two_sided = false
"#,
    )
    .unwrap()
}

/// The scenes with their exact E: the unit square's and the blocker's from their closed
/// forms (E = 0.752274688454107 and half of it by symmetry), the others from the exact
/// polygon irradiance (Lambert's formula, clipped at the horizon: `Scene::evaluate`).
fn scenes() -> Vec<(&'static str, Scene, f64)> {
    let t = tilted();
    let et = t.evaluate().unwrap().irradiance;
    let b = backs();
    let eb = b.evaluate().unwrap().irradiance;
    vec![
        ("unit square", Scene::unit_square(), 0.752_274_688_454_107),
        ("tilted", t, et),
        ("backs", b, eb),
        ("blocker", blocker(), 0.376_137_344_227_054),
    ]
}

/// Arvo's map loses digits where u₀ starts a fan triangle (q → 1, √(1 − q²) cancels), so
/// the batched and scalar forms, whose sin/cos differ by an ulp, can differ there by more
/// than 1e-13. Then both are measured against the stable map of the same fan (the same
/// directions in exact arithmetic, without the cancellation: `SolidAnglePolygon::sample`):
/// the batched value must be within 1e-13 of it, or no farther than 4× the scalar's own
/// distance from it. Both must agree on which emitters are hidden (0 or not).
fn arvo_as_accurate(scene: &Scene, u: &[[f64; 2]], batch: f64, scalar: f64) -> bool {
    use steradian::geometry::Polygon;
    use steradian::sampling::polygon::SolidAnglePolygon;
    if (batch == 0.0) != (scalar == 0.0) {
        return false;
    }
    let p = scene.receiver().point();
    let n = scene.receiver().normal();
    let stable: f64 = scene
        .emitters()
        .iter()
        .zip(u)
        .map(|(e, ui)| {
            let poly = Polygon::new(e.shape().polygon_vertices().unwrap()).unwrap();
            SolidAnglePolygon::new(p, &poly).map_or(0.0, |s| {
                e.radiance() * s.solid_angle() * n.dot(s.sample(*ui).dir).max(0.0)
            })
        })
        .sum();
    // Visibility is not in `stable`: it applies where nothing can hide a lamp (no
    // blockers; the tilted scene's two lamps do not overlap seen from P), or to one lamp
    // that both paths found unhidden.
    if !(scene.occluders().is_empty() || scene.emitters().len() == 1) {
        return false;
    }
    let (eb, es) = ((batch - stable).abs(), (scalar - stable).abs());
    eb <= 1e-13 * stable.abs().max(1.0) || eb <= 4.0 * es
}

#[test]
fn batched_kernels_are_the_scalar_estimator_sample_by_sample() {
    let n = 1 << 14;
    for (name, scene, _) in scenes() {
        for kind in BATCHED {
            if name == "blocker" && kind == EstimatorKind::AreaNoVisibility {
                continue; // biased on purpose; compared with itself it still agrees
            }
            let est = build_sample_estimator(kind, &scene).unwrap();
            assert_eq!(
                est.batched(),
                expect_batched(kind, name),
                "{name} / {}: a batched kernel",
                kind.name()
            );
            let dims = est.dims();
            let mut pts = vec![[0.0; 2]; dims * n];
            for d in 0..dims {
                let g = PointSet::Random
                    .generator(3, 0, d as u32, n as u64)
                    .unwrap();
                g.fill(0, &mut pts[d * n..(d + 1) * n]);
            }
            let mut out = vec![f64::NAN; n];
            let zero = est.sample_block(&pts, &mut out);
            let (mut scalar_zero, mut differ) = (0, 0);
            for (k, o) in out.iter().enumerate() {
                let u: Vec<[f64; 2]> = (0..dims).map(|d| pts[d * n + k]).collect();
                let want = est.sample(&u).unwrap_or_else(|| {
                    scalar_zero += 1;
                    0.0
                });
                if (o - want).abs() > 1e-13 * want.abs().max(1.0)
                    && !(kind == EstimatorKind::SphericalTriangleArvo
                        && arvo_as_accurate(&scene, &u, *o, want))
                {
                    differ += 1;
                }
            }
            assert_eq!(zero, scalar_zero, "{name} / {}: zero pdfs", kind.name());
            // A direction within rounding of an edge plane may test differently: allow
            // one such sample in 2^14 (expected: none).
            assert!(differ <= 1, "{name} / {}: {differ} differ", kind.name());
        }
    }
}

#[test]
fn the_batched_path_is_unbiased_through_the_engine() {
    for (name, scene, exact) in scenes() {
        for kind in [
            EstimatorKind::UniformHemisphere,
            EstimatorKind::CosineHemisphere,
            EstimatorKind::Area,
            EstimatorKind::SolidAngle,
            EstimatorKind::SphericalTriangleArvo,
            EstimatorKind::Mis,
        ] {
            for seed in [1, 2] {
                let spec = Spec {
                    estimator: kind,
                    points: PointSet::Random,
                    samples: 1 << 18,
                    runs: 1,
                    seed,
                };
                let mut job = converge_job(&scene, &spec).unwrap();
                job.step(u64::MAX).unwrap();
                let row = *job.rows().last().unwrap();
                let z = (row.mean - exact) / row.std_error.max(1e-300);
                assert!(
                    z.abs() < 5.0,
                    "{name} / {} seed {seed}: {} vs {exact} ({z:.2} std errors)",
                    kind.name(),
                    row.mean
                );
                assert_eq!(row.nonfinite, 0, "{name}: finite");
            }
        }
    }
}

#[test]
fn block_points_are_the_sequential_points_bit_for_bit() {
    let n = 5000;
    for set in [PointSet::Random, PointSet::Jittered, PointSet::Sobol] {
        let g = set.generator(9, 2, 1, n).unwrap();
        for (start, len) in [
            (0, 1024),
            (1024, 1024),
            (4096, 1000),
            (4999, 1),
            (3, 7),
            (0, 13),
        ] {
            let mut out = vec![[f64::NAN; 2]; len];
            g.fill(start, &mut out);
            let want: Vec<[f64; 2]> = g.iter_from(start).take(len).collect();
            for (k, (a, b)) in out.iter().zip(&want).enumerate() {
                assert_eq!(
                    (a[0].to_bits(), a[1].to_bits()),
                    (b[0].to_bits(), b[1].to_bits()),
                    "{} point {}",
                    set.name(),
                    start + k as u64
                );
            }
        }
    }
}
