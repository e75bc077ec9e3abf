//! Per-sample traces: the running estimate of a trace is bit for bit the estimator
//! engine's estimate, each part's pdf is the sampler's analytic pdf, and hit/miss
//! agrees with ray–shape intersection written out independently here.

use glam::DVec3;
use std::f64::consts::PI;
use steradian::estimate::estimators::{EstimatorKind, Measure};
use steradian::estimate::study::{POINT_SETS, Spec, converge_job};
use steradian::geometry::{Disk, Receiver, Rectangle, Shape, Sphere};
use steradian::progressive::{RunningEstimate, Tracer};
use steradian::radiometry::{Emitter, Sky, SkyModel};
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

const HEMISPHERE: [EstimatorKind; 3] = [
    EstimatorKind::UniformHemisphere,
    EstimatorKind::CosineHemisphere,
    EstimatorKind::ThetaPhi,
];

/// A w × h rectangle centred at (cx, 0, z) facing down (−Z), L = 2.
fn rect_light(w: f64, h: f64, cx: f64, z: f64) -> Emitter {
    let corner = DVec3::new(cx - 0.5 * w, -0.5 * h, z);
    let rect = Rectangle::new(corner, [DVec3::new(0.0, h, 0.0), DVec3::new(w, 0.0, 0.0)])
        .expect("valid rectangle");
    Emitter::new(Shape::Rectangle(rect), 2.0, true).expect("valid emitter")
}

fn scene(normal: DVec3, sky: bool, emitters: Vec<Emitter>) -> Scene {
    let sky = sky.then(|| Sky::new(SkyModel::Uniform, 0.5).expect("valid sky"));
    Scene::new(
        Receiver::new(DVec3::ZERO, normal).expect("valid receiver"),
        sky,
        emitters,
    )
    .expect("valid scene")
}

fn running(t: &Tracer, k: u64) -> RunningEstimate {
    let mut r = RunningEstimate::new();
    for s in t.samples(0, k) {
        r.push(&s);
    }
    r
}

fn engine(scene: &Scene, kind: EstimatorKind, points: PointSet, seed: u64, n: u64) -> (f64, f64) {
    let mut job = converge_job(
        scene,
        &Spec {
            estimator: kind,
            points,
            samples: n,
            runs: 1,
            seed,
        },
    )
    .expect("job");
    job.step(u64::MAX).expect("step");
    let row = job.rows().last().copied().expect("a row");
    (row.mean, row.std_error)
}

#[test]
fn running_mean_is_the_engines_estimate_bit_for_bit() {
    let s = scene(
        DVec3::new(0.2, 0.0, 1.0),
        true,
        vec![rect_light(1.5, 1.0, 0.3, 1.2)],
    );
    let kinds = HEMISPHERE.into_iter().chain([
        EstimatorKind::Area,
        EstimatorKind::SolidAngle,
        EstimatorKind::ProjectedSolidAngle,
    ]);
    for kind in kinds {
        for points in POINT_SETS {
            // 4096 spans four chunks of 1024 (the chunk merges must match as well) and is
            // a level of every point set (powers of two for Sobol', of four for jittered).
            let n = 4096;
            let t = Tracer::new(&s, kind, points, 7, 0, n).expect("tracer");
            let r = running(&t, n);
            let (mean, se) = engine(&s, kind, points, 7, n);
            let name = format!("{} / {}", kind.name(), points.name());
            assert_eq!(r.count(), n, "{name}: count");
            assert_eq!(
                r.mean().to_bits(),
                mean.to_bits(),
                "{name}: mean {} vs {mean}",
                r.mean()
            );
            assert_eq!(r.std_error().to_bits(), se.to_bits(), "{name}: std error");
            if points != PointSet::Jittered {
                // A prefix of a random or Sobol' run is the run of that length.
                let k = 2048;
                let (mean_k, _) = engine(&s, kind, points, 7, k);
                assert_eq!(
                    running(&t, k).mean().to_bits(),
                    mean_k.to_bits(),
                    "{name}: prefix of {k}"
                );
            }
            // Random access gives the sequential samples.
            assert_eq!(
                t.sample(1234),
                t.samples(1234, 1235)[0],
                "{name}: random access"
            );
        }
    }
}

#[test]
fn hemisphere_parts_have_the_warps_analytic_pdf_and_their_contribution() {
    let n_recv = DVec3::new(0.0, 0.3, 1.0).normalize();
    let s = scene(n_recv, true, vec![rect_light(1.0, 1.0, 0.0, 1.0)]);
    for kind in HEMISPHERE {
        let t = Tracer::new(&s, kind, PointSet::Random, 3, 0, 512).expect("tracer");
        for (i, smp) in t.samples(0, 512).iter().enumerate() {
            let p = smp.parts[0];
            assert_eq!(smp.parts.len(), 1, "one direction per sample");
            assert!((p.dir.length() - 1.0).abs() < 1e-12, "unit direction");
            let cos = p.dir.dot(n_recv);
            assert!((cos - p.cos_theta).abs() < 1e-12, "cosθ = n·ω ({i})");
            let sin = (1.0 - cos * cos).max(0.0).sqrt();
            let expected = match kind {
                EstimatorKind::UniformHemisphere => 1.0 / (2.0 * PI),
                EstimatorKind::CosineHemisphere => cos / PI,
                _ => 1.0 / (PI * PI * sin),
            };
            assert!(
                (p.pdf / expected - 1.0).abs() < 1e-9,
                "{}: pdf {} vs {expected} ({i})",
                kind.name(),
                p.pdf
            );
            assert_eq!(p.measure, Measure::SolidAngle, "solid-angle pdf");
            if p.pdf > 0.0 && cos > 0.0 {
                assert_eq!(
                    smp.contribution.map(f64::to_bits),
                    Some((p.radiance * p.cos_theta / p.pdf).to_bits()),
                    "{}: contribution L cosθ / pdf ({i})",
                    kind.name()
                );
            }
            assert_eq!(smp.contribution, p.value, "the part is the whole sample");
        }
    }
}

/// Ray from the origin along `w` against the plane z = `z`: the hit point.
fn plane_hit(w: DVec3, z: f64) -> Option<DVec3> {
    (w.z > 0.0).then(|| w * (z / w.z))
}

/// An independent hit test of one direction.
type HitTest = fn(DVec3) -> bool;

#[test]
fn hemisphere_hits_agree_with_ray_shape_intersection() {
    // One emitter per scene, so that `hit` names it alone.
    let rect = rect_light(1.2, 0.8, 0.4, 1.0);
    let disk = Emitter::new(
        Shape::Disk(Disk::new(DVec3::new(-0.3, 0.2, 0.9), DVec3::NEG_Z, 0.6).expect("disk")),
        1.0,
        true,
    )
    .expect("emitter");
    let sphere = Emitter::new(
        Shape::Sphere(Sphere::new(DVec3::new(0.5, -0.5, 1.5), 0.7).expect("sphere")),
        1.0,
        true,
    )
    .expect("emitter");
    let cases: [(Emitter, HitTest); 3] = [
        (rect, |w| {
            plane_hit(w, 1.0).is_some_and(|q| (q.x - 0.4).abs() <= 0.6 && q.y.abs() <= 0.4)
        }),
        (disk, |w| {
            plane_hit(w, 0.9).is_some_and(|q| (q.x + 0.3).hypot(q.y - 0.2) <= 0.6)
        }),
        (sphere, |w| {
            let c = DVec3::new(0.5, -0.5, 1.5);
            let t = w.dot(c);
            t > 0.0 && (c - t * w).length() <= 0.7
        }),
    ];
    for (e, test) in cases {
        let l = e.radiance();
        let s = scene(DVec3::Z, false, vec![e]);
        let t = Tracer::new(
            &s,
            EstimatorKind::UniformHemisphere,
            PointSet::Sobol,
            11,
            0,
            4096,
        )
        .expect("tracer");
        let r = running(&t, 4096);
        let mut hits = 0;
        for smp in t.samples(0, 4096) {
            let p = smp.parts[0];
            let expected = test(p.dir);
            assert_eq!(p.hit.is_some(), expected, "hit of {:?}", p.dir);
            assert_eq!(
                p.radiance.to_bits(),
                if expected { l } else { 0.0 }.to_bits(),
                "radiance L on a hit, 0 on a miss"
            );
            hits += u64::from(expected);
        }
        assert_eq!(r.hits(), hits, "hit count");
        assert!(hits > 100, "the emitter is seen ({hits} hits)");
        // The hit fraction of uniform directions estimates Ω / 2π.
        let omega = steradian::solid_angle::of_shape(DVec3::ZERO, s.emitters()[0].shape())
            .expect("solid angle");
        let rate = r.hit_rate().expect("samples taken");
        assert!(
            (rate - omega / (2.0 * PI)).abs() < 0.01,
            "hit rate {rate} vs Ω/2π {}",
            omega / (2.0 * PI)
        );
    }
}

#[test]
fn light_parts_have_their_samplers_pdf_and_geometry() {
    let light = rect_light(1.5, 1.0, 0.3, 1.2);
    let s = scene(DVec3::Z, false, vec![light]);
    let omega = steradian::solid_angle::of_shape(DVec3::ZERO, s.emitters()[0].shape()).expect("Ω");
    let exact = s.evaluate().expect("evaluate").irradiance;
    // Area: points on the rectangle, pdf 1/A, G = cosθᵢ cosθₒ / R².
    let t = Tracer::new(&s, EstimatorKind::Area, PointSet::Random, 5, 0, 256).expect("area");
    for smp in t.samples(0, 256) {
        let p = smp.parts[0];
        let q = p.point.expect("a point on the emitter");
        assert!((q.z - 1.2).abs() < 1e-12, "on the plane z = 1.2");
        assert!(
            (q.x - 0.3).abs() <= 0.75 && q.y.abs() <= 0.5,
            "inside the rectangle"
        );
        assert_eq!(p.measure, Measure::Area, "area pdf");
        assert!((p.pdf - 1.0 / 1.5).abs() < 1e-12, "pdf 1/A");
        let r2 = q.length_squared();
        let g = (q.z / r2.sqrt()) * (q.z / r2.sqrt()) / r2;
        assert!(
            (p.geometry / g - 1.0).abs() < 1e-12,
            "G {} vs {g}",
            p.geometry
        );
        let c = smp.contribution.expect("nonzero pdf");
        assert!((c / (2.0 * g / p.pdf) - 1.0).abs() < 1e-12, "L G / pdf");
        assert_eq!(p.hit, Some(0), "area points hit their emitter");
    }
    // Solid angle: pdf 1/Ω, every direction hits.
    let t = Tracer::new(&s, EstimatorKind::SolidAngle, PointSet::Random, 5, 0, 256).expect("sa");
    for smp in t.samples(0, 256) {
        let p = smp.parts[0];
        assert!((p.pdf * omega - 1.0).abs() < 1e-9, "pdf 1/Ω");
        let q = plane_hit(p.dir, 1.2).expect("upward");
        assert!(
            (q.x - 0.3).abs() <= 0.75 + 1e-9 && q.y.abs() <= 0.5 + 1e-9,
            "the direction meets the rectangle"
        );
    }
    // Projected solid angle: pdf cosθ / Ω⊥ with Ω⊥ = E / L.
    let t = Tracer::new(
        &s,
        EstimatorKind::ProjectedSolidAngle,
        PointSet::Random,
        5,
        0,
        256,
    )
    .expect("psa");
    for smp in t.samples(0, 256) {
        let p = smp.parts[0];
        let expected = p.cos_theta / (exact / 2.0);
        assert!(
            (p.pdf / expected - 1.0).abs() < 1e-9,
            "pdf {} vs {expected}",
            p.pdf
        );
        let c = smp.contribution.expect("nonzero pdf");
        assert!(
            (c / exact - 1.0).abs() < 1e-9,
            "zero variance: every sample is E"
        );
    }
}

#[test]
fn mis_and_quadrature_are_not_traced() {
    let s = scene(DVec3::Z, true, vec![]);
    for kind in [EstimatorKind::Mis, EstimatorKind::QuadratureGauss] {
        assert!(
            Tracer::new(&s, kind, PointSet::Random, 1, 0, 16).is_err(),
            "{} has no trace",
            kind.name()
        );
    }
    assert!(
        Tracer::new(
            &s,
            EstimatorKind::CosineHemisphere,
            PointSet::Random,
            1,
            0,
            0
        )
        .is_err(),
        "n = 0 is an error"
    );
}

#[test]
fn relative_error_is_against_the_reference() {
    // Two samples of a cosine-sampled uniform sky of L = 0.5 are both π L = E exactly
    // (up to the pdf's rounding), so the relative error is at rounding level; against a
    // reference twice as large it is −½.
    let s = scene(DVec3::Z, true, vec![]);
    let t = Tracer::new(
        &s,
        EstimatorKind::CosineHemisphere,
        PointSet::Random,
        2,
        0,
        2,
    )
    .expect("tracer");
    let r = running(&t, 2);
    let e = 0.5 * PI;
    assert!(
        r.relative_error(e).abs() < 1e-14,
        "rel. error {}",
        r.relative_error(e)
    );
    assert!(
        (r.relative_error(2.0 * e) + 0.5).abs() < 1e-14,
        "half the reference"
    );
    assert!(
        (r.relative_error(0.0) - r.mean()).abs() < 1e-15,
        "absolute error against 0"
    );
    assert_eq!(r.hit_rate(), Some(0.0), "no emitter, no hits");
    assert_eq!(
        RunningEstimate::new().hit_rate(),
        None,
        "no samples, no rate"
    );
}
