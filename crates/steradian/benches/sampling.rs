//! Per-sample cost of the main estimators on the anchor scene: irradiance at the origin
//! (normal +Z) from the L = 1 unit square centred at (0, 0, 1), facing down.
//!
//! Points: 2¹⁶ distinct pseudo-random points per iteration, so that the branch
//! predictor cannot learn the hits and misses of a small fixed set (with 1024 fixed
//! points it did: the cosine + hit kernel read 15.1 ns, and 27.4 ns with fresh points).
#![allow(clippy::unwrap_used, clippy::type_complexity)] // tests unwrap known-good shapes

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use steradian::DVec3;
use steradian::geometry::{Rectangle, Triangle};
use steradian::sampling::area::sample_rectangle;
use steradian::sampling::polygon::ProjectedPolygon;
use steradian::sampling::spherical_rectangle::SphericalRectangle;
use steradian::sampling::spherical_triangle::SphericalTriangle;
use steradian::sampling::warps::sample_cosine_hemisphere;

const N: usize = 1 << 16;

/// Fixed pseudo-random u in [0, 1)² (a tiny LCG, so the bench measures the sampler).
fn points() -> Vec<[f64; 2]> {
    let mut s: u64 = 0x853c_49e6_748f_ea9b;
    let mut next = || {
        s = s
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (s >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    };
    (0..N).map(|_| [next(), next()]).collect()
}

fn bench(c: &mut Criterion) {
    let u = points();
    let rect = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::X, DVec3::Y]).unwrap();
    let mut g = c.benchmark_group("unit square at h=1, per 2^16 samples");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("cosine + ray/rectangle hit", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &u in &u {
                let s = sample_cosine_hemisphere(u);
                // Plane z = 1: t = 1/z; hit inside |x|, |y| ≤ 1/2.
                if s.dir.z > 0.0 {
                    let t = 1.0 / s.dir.z;
                    if (s.dir.x * t).abs() <= 0.5 && (s.dir.y * t).abs() <= 0.5 {
                        sum += std::f64::consts::PI;
                    }
                }
            }
            black_box(sum)
        });
    });
    g.bench_function("area + cosθi cosθo / R²", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &u in &u {
                let s = sample_rectangle(u, black_box(&rect));
                sum += s.geometry_term(DVec3::ZERO, DVec3::Z) / s.pdf;
            }
            black_box(sum)
        });
    });
    let sr = SphericalRectangle::new(DVec3::ZERO, &rect).unwrap();
    g.bench_function("spherical rectangle (setup amortised)", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &u in &u {
                let s = black_box(&sr).sample(u);
                sum += s.dir.z / s.pdf;
            }
            black_box(sum)
        });
    });
    let v = rect.vertices();
    let st =
        SphericalTriangle::new(DVec3::ZERO, &Triangle::new([v[0], v[1], v[2]]).unwrap()).unwrap();
    g.bench_function("spherical triangle Arvo (setup amortised)", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &u in &u {
                let s = black_box(&st).sample_arvo(u);
                sum += s.dir.z / s.pdf;
            }
            black_box(sum)
        });
    });
    g.bench_function("spherical triangle stable (setup amortised)", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &u in &u {
                let s = black_box(&st).sample(u);
                sum += s.dir.z / s.pdf;
            }
            black_box(sum)
        });
    });
    let poly = steradian::geometry::Polygon::new(v.to_vec()).unwrap();
    let pp = ProjectedPolygon::new(DVec3::ZERO, DVec3::Z, &poly).unwrap();
    g.bench_function("projected solid angle (setup amortised)", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for &u in &u {
                let s = black_box(&pp).sample(u);
                sum += s.dir.z / s.pdf;
            }
            black_box(sum)
        });
    });
    g.finish();
    c.bench_function("spherical rectangle setup", |b| {
        b.iter(|| black_box(SphericalRectangle::new(DVec3::ZERO, black_box(&rect))));
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
