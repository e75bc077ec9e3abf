//! Per-sample cost of the named estimators, through the same objects the CLI and the
//! app use, single thread, on the anchor scene (the L = 1 unit square at h = 1 over the
//! origin, normal +Z, E = 0.752274688454107) and on the blocker preset (the same square
//! half hidden by a rectangle: every light sample pays a shadow ray); and the setup.
//!
//! Points: 2¹⁶ distinct random points per dimension, so that the branch predictor cannot
//! learn the hits and misses of a small fixed set (which would make the per-sample times too good).
//!
//! Three layers, measured separately in the same run: `estimator sample` is the scalar
//! path one sample per call (the reference); `estimator block` is one
//! `sample_block` call over the 2¹⁶ points (the batched kernel where the estimator has
//! one, the scalar path in blocks otherwise); `compare inner loop` is the whole engine
//! as `steradian compare` runs it on one thread: the point generator, the estimator's
//! blocks and the block statistics, for 2¹⁶ samples of one run.
#![allow(clippy::unwrap_used)]

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use steradian::estimate::estimators::{EstimatorKind, build_sample_estimator};
use steradian::estimate::study::work;
use steradian::progressive::ConvergeJob;
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

const N: u64 = 1 << 16;

const KINDS: [EstimatorKind; 8] = [
    EstimatorKind::UniformHemisphere,
    EstimatorKind::CosineHemisphere,
    EstimatorKind::Area,
    EstimatorKind::AreaNoVisibility,
    EstimatorKind::SolidAngle,
    EstimatorKind::SphericalTriangleArvo,
    EstimatorKind::ProjectedSolidAngle,
    EstimatorKind::Mis,
];

fn blocker() -> Scene {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/scenes/blocker.toml");
    Scene::from_path(&path).unwrap()
}

fn bench(c: &mut Criterion) {
    for (name, scene) in [
        ("unit square", Scene::unit_square()),
        ("blocker", blocker()),
    ] {
        let mut g = c.benchmark_group(format!("estimator sample, {name}, per 2^16"));
        g.throughput(Throughput::Elements(N));
        for kind in KINDS {
            let est = build_sample_estimator(kind, &scene).unwrap();
            let dims = est.dims();
            // One row of `dims` points per sample, fresh for each of the 2¹⁶ samples.
            let cols: Vec<Vec<[f64; 2]>> = (0..dims)
                .map(|d| {
                    let p = PointSet::Random.generator(1, 0, d as u32, N).unwrap();
                    p.iter_from(0).take(N as usize).collect()
                })
                .collect();
            let rows: Vec<Vec<[f64; 2]>> = (0..N as usize)
                .map(|k| cols.iter().map(|c| c[k]).collect())
                .collect();
            g.bench_function(kind.name(), |b| {
                b.iter(|| {
                    let mut sum = 0.0;
                    for u in &rows {
                        sum += est.sample(u).unwrap_or(0.0);
                    }
                    black_box(sum)
                });
            });
        }
        g.finish();
        let mut g = c.benchmark_group(format!("estimator block, {name}, per 2^16"));
        g.throughput(Throughput::Elements(N));
        for kind in KINDS {
            let est = build_sample_estimator(kind, &scene).unwrap();
            let dims = est.dims();
            let mut pts = vec![[0.0; 2]; dims * N as usize];
            for d in 0..dims {
                let p = PointSet::Random.generator(1, 0, d as u32, N).unwrap();
                p.fill(0, &mut pts[d * N as usize..(d + 1) * N as usize]);
            }
            let mut out = vec![0.0; N as usize];
            let label = if est.batched() { "batched" } else { "scalar" };
            g.bench_function(format!("{} ({label})", kind.name()), |b| {
                b.iter(|| {
                    let z = est.sample_block(black_box(&pts), &mut out);
                    black_box((z, out.iter().sum::<f64>()))
                });
            });
        }
        g.finish();
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let mut g = c.benchmark_group(format!("compare inner loop, {name}, per 2^16"));
        g.throughput(Throughput::Elements(N));
        for kind in KINDS {
            g.bench_function(kind.name(), |b| {
                b.iter(|| {
                    one.install(|| {
                        let w = work(&scene, kind, PointSet::Random, 1).unwrap();
                        // compare's row for random points: one level of N, one run.
                        let mut job = ConvergeJob::new(w, 0.75, vec![N], 1).unwrap();
                        black_box(job.step(u64::MAX).unwrap())
                    })
                });
            });
        }
        g.finish();
    }
}

fn bench_points_and_setup(c: &mut Criterion) {
    let mut g = c.benchmark_group("point sets, per 4096 points");
    for set in [PointSet::Random, PointSet::Jittered, PointSet::Sobol] {
        let gen_ = set.generator(1, 0, 0, 4096).unwrap();
        g.bench_function(set.name(), |b| {
            b.iter(|| {
                let mut s = 0.0;
                for p in black_box(&gen_).iter_from(0) {
                    s += p[0] + p[1];
                }
                black_box(s)
            });
        });
        let mut buf = vec![[0.0; 2]; 4096];
        g.bench_function(format!("{} (block fill)", set.name()), |b| {
            b.iter(|| {
                black_box(&gen_).fill(0, &mut buf);
                black_box(buf.iter().map(|p| p[0] + p[1]).sum::<f64>())
            });
        });
    }
    g.finish();
    let mut g = c.benchmark_group("setup per (scene, receiver)");
    for (name, scene) in [
        ("unit square", Scene::unit_square()),
        ("blocker", blocker()),
    ] {
        for kind in [
            EstimatorKind::SolidAngle,
            EstimatorKind::ProjectedSolidAngle,
        ] {
            g.bench_function(format!("{} {name}", kind.name()), |b| {
                b.iter(|| black_box(build_sample_estimator(kind, black_box(&scene)).unwrap()));
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench, bench_points_and_setup);
criterion_main!(benches);
