//! Time per solid-angle evaluation: triangle, quadrilateral, disk (near: elliptic form;
//! far: series) and sphere, from prebuilt shapes.

#![allow(clippy::unwrap_used, missing_docs)] // constant, valid inputs

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use steradian::DVec3;
use steradian::geometry::{Disk, Polygon, Sphere, Triangle};
use steradian::solid_angle;

fn benches(c: &mut Criterion) {
    // Baseline: one libm atan2, the floor of any VOS evaluation.
    c.bench_function("baseline atan2", |b| {
        b.iter(|| black_box(0.3_f64).atan2(black_box(-0.7)));
    });
    let t = Triangle::new([DVec3::X, DVec3::Y, DVec3::Z]).unwrap();
    let p = DVec3::new(0.1, -0.2, 0.3);
    c.bench_function("triangle", |b| {
        b.iter(|| solid_angle::triangle_signed(black_box(p), black_box(&t)));
    });
    let quad = Polygon::new(vec![
        DVec3::new(-0.5, -1.0, 1.5),
        DVec3::new(2.5, -1.0, 1.5),
        DVec3::new(2.5, 0.25, 1.5),
        DVec3::new(-0.5, 0.25, 1.5),
    ])
    .unwrap();
    c.bench_function("quad, foot inside", |b| {
        b.iter(|| solid_angle::polygon_signed(black_box(DVec3::ZERO), black_box(&quad)));
    });
    c.bench_function("quad, foot outside", |b| {
        b.iter(|| {
            solid_angle::polygon_signed(black_box(DVec3::new(4.0, 1.0, 0.0)), black_box(&quad))
        });
    });
    let disk = Disk::new(DVec3::ZERO, DVec3::new(0.0, 0.6, 0.8), 1.0).unwrap();
    c.bench_function("disk off-axis, near (elliptic)", |b| {
        b.iter(|| solid_angle::disk_signed(black_box(DVec3::new(0.7, 0.2, 0.5)), black_box(&disk)));
    });
    c.bench_function("disk off-axis, far (series, d = 5R)", |b| {
        b.iter(|| solid_angle::disk_signed(black_box(DVec3::new(3.0, 2.0, 3.3)), black_box(&disk)));
    });
    let sphere = Sphere::new(DVec3::ZERO, 1.0).unwrap();
    c.bench_function("sphere", |b| {
        b.iter(|| solid_angle::sphere(black_box(DVec3::new(1.0, 2.0, 3.0)), black_box(&sphere)));
    });
}

criterion_group!(solid, benches);
criterion_main!(solid);
