//! Per-sample cost of the named estimators, through the same objects the CLI and the
//! app use, on the anchor scene (the L = 1 unit square at h = 1 over the origin, normal
//! +Z, E = 0.752274688454107), single thread; and one full `compare`-style run.
#![allow(clippy::unwrap_used)]

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use steradian::estimate::estimators::{EstimatorKind, build_sample_estimator};
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

const N: u64 = 4096;

fn bench(c: &mut Criterion) {
    let scene = Scene::unit_square();
    let pts = PointSet::Random.generator(1, 0, 0, N).unwrap();
    let u: Vec<[f64; 2]> = pts.iter_from(0).collect();
    let mut g = c.benchmark_group("estimator sample, unit square, per 4096");
    for kind in [
        EstimatorKind::UniformHemisphere,
        EstimatorKind::CosineHemisphere,
        EstimatorKind::Area,
        EstimatorKind::SolidAngle,
        EstimatorKind::SphericalTriangleArvo,
        EstimatorKind::ProjectedSolidAngle,
        EstimatorKind::Mis,
    ] {
        let est = build_sample_estimator(kind, &scene).unwrap();
        let dims = est.dims();
        g.bench_function(kind.name(), |b| {
            b.iter(|| {
                let mut sum = 0.0;
                let mut buf = [[0.0; 2]; 4];
                for k in 0..u.len() {
                    for (d, slot) in buf.iter_mut().enumerate().take(dims) {
                        // Shifted copies of the same points for extra dimensions.
                        *slot = u[(k + d * 977) % u.len()];
                    }
                    sum += est.sample(&buf[..dims]).unwrap_or(0.0);
                }
                black_box(sum)
            });
        });
    }
    g.finish();
    let mut g = c.benchmark_group("point sets, per 4096 points");
    for set in [PointSet::Random, PointSet::Jittered, PointSet::Sobol] {
        let gen_ = set.generator(1, 0, 0, N).unwrap();
        g.bench_function(set.name(), |b| {
            b.iter(|| {
                let mut s = 0.0;
                for p in black_box(&gen_).iter_from(0) {
                    s += p[0] + p[1];
                }
                black_box(s)
            });
        });
    }
    g.finish();
    let mut g = c.benchmark_group("setup per (emitter, receiver)");
    for kind in [
        EstimatorKind::SolidAngle,
        EstimatorKind::ProjectedSolidAngle,
    ] {
        g.bench_function(kind.name(), |b| {
            b.iter(|| black_box(build_sample_estimator(kind, black_box(&scene)).unwrap()));
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
