//! Analytic irradiance: clipped and unclipped quads, disks with and without the horizon,
//! a sphere cut by the horizon.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use steradian::DVec3;
use steradian::geometry::{Disk, Receiver, Sphere};
use steradian::radiometry::{disk_irradiance, polygon_irradiance, sphere_irradiance};

fn bench(c: &mut Criterion) {
    let up = Receiver::new(DVec3::ZERO, DVec3::Z).expect("receiver");
    // Tilted so that the horizon cuts the disk and the sphere below.
    let tilted = Receiver::new(DVec3::ZERO, DVec3::new(1.0, 0.0, 0.2)).expect("receiver");
    // Unit square centred at (0, 0, 1) facing down (the reference scene).
    let square = [
        DVec3::new(-0.5, -0.5, 1.0),
        DVec3::new(0.5, -0.5, 1.0),
        DVec3::new(0.5, 0.5, 1.0),
        DVec3::new(-0.5, 0.5, 1.0),
    ];
    // A quad straddling the horizon.
    let straddle = [
        DVec3::new(1.0, -1.0, -1.0),
        DVec3::new(1.0, 1.0, -1.0),
        DVec3::new(1.0, 1.0, 1.0),
        DVec3::new(1.0, -1.0, 1.0),
    ];
    let mut g = c.benchmark_group("irradiance");
    g.bench_function("quad_unclipped", |b| {
        b.iter(|| polygon_irradiance(black_box(&up), black_box(&square), 1.0, true));
    });
    g.bench_function("quad_clipped", |b| {
        b.iter(|| polygon_irradiance(black_box(&up), black_box(&straddle), 1.0, true));
    });
    let disk = Disk::new(DVec3::new(0.3, 0.2, 1.0), DVec3::new(0.1, 0.0, -1.0), 0.8).expect("disk");
    g.bench_function("disk_unclipped", |b| {
        b.iter(|| disk_irradiance(black_box(&up), black_box(&disk), 1.0, true));
    });
    g.bench_function("disk_clipped", |b| {
        b.iter(|| disk_irradiance(black_box(&tilted), black_box(&disk), 1.0, true));
    });
    let sphere = Sphere::new(DVec3::new(0.0, 0.0, 2.0), 1.0).expect("sphere");
    g.bench_function("sphere_horizon", |b| {
        b.iter(|| sphere_irradiance(black_box(&tilted), black_box(&sphere), 1.0));
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
