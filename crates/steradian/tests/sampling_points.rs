//! Tests of the point sets: determinism, independence, stratification, convergence.
#![allow(clippy::unwrap_used, clippy::type_complexity, clippy::float_cmp)] // tests unwrap known-good shapes

mod sampling_common;

use sampling_common::rmse_slope;
use steradian::sampling::points::PointSet;

fn estimate(set: PointSet, n: u64, run: u64, f: &dyn Fn([f64; 2]) -> f64) -> f64 {
    let g = set.generator(42, run, 0, n).unwrap();
    g.iter_from(0).map(f).sum::<f64>() / n as f64
}

#[test]
fn deterministic_and_splittable() {
    for set in [PointSet::Random, PointSet::Jittered, PointSet::Sobol] {
        let g = set.generator(7, 3, 1, 1000).unwrap();
        let all: Vec<[f64; 2]> = g.iter_from(0).collect();
        assert_eq!(all.len(), 1000, "{}", set.name());
        for i in [0u64, 1, 17, 999] {
            assert_eq!(g.point(i), all[i as usize], "{} point {i}", set.name());
        }
        let tail: Vec<[f64; 2]> = g.iter_from(500).collect();
        assert_eq!(tail, all[500..].to_vec(), "{} split", set.name());
        assert!(
            all.iter()
                .all(|p| (0.0..1.0).contains(&p[0]) && (0.0..1.0).contains(&p[1])),
            "range"
        );
        let h = set.generator(7, 3, 1, 1000).unwrap();
        assert_eq!(h.point(123), g.point(123), "same args, same point");
        let other = set.generator(7, 4, 1, 1000).unwrap();
        assert_ne!(
            other.point(5),
            g.point(5),
            "{}: another run differs",
            set.name()
        );
    }
    assert!(
        PointSet::Sobol.generator(0, 0, 0, 1 << 20).is_ok(),
        "sobol takes a million points"
    );
    assert!(
        PointSet::Sobol.generator(0, 0, 0, (1 << 32) + 1).is_err(),
        "sobol limit 2^32"
    );
    assert!(PointSet::Random.generator(0, 0, 0, 0).is_err(), "n = 0");
}

#[test]
fn streams_are_uncorrelated() {
    // Correlation of u₀ between two runs and between two dims: |ρ| < 4.5/√n.
    let n = 20_000u64;
    for (a, b) in [((1, 0), (2, 0)), ((1, 0), (1, 1))] {
        let ga = PointSet::Random.generator(9, a.0, a.1, n).unwrap();
        let gb = PointSet::Random.generator(9, b.0, b.1, n).unwrap();
        let xs: Vec<f64> = ga.iter_from(0).map(|p| p[0] - 0.5).collect();
        let ys: Vec<f64> = gb.iter_from(0).map(|p| p[0] - 0.5).collect();
        let rho = xs.iter().zip(&ys).map(|(x, y)| x * y).sum::<f64>() / (n as f64 / 12.0);
        assert!(rho.abs() < 4.5 / (n as f64).sqrt(), "ρ = {rho}");
    }
}

#[test]
fn jittered_strata() {
    // n a square: one point per cell. n not a square: distinct cells of the ⌈√n⌉² grid.
    for n in [64u64, 50, 7] {
        let g = PointSet::Jittered.generator(3, 1, 0, n).unwrap();
        let m = (n as f64).sqrt().ceil() as u64;
        let mut cells: Vec<u64> = g
            .iter_from(0)
            .map(|p| (p[0] * m as f64) as u64 + m * (p[1] * m as f64) as u64)
            .collect();
        cells.sort_unstable();
        cells.dedup();
        assert_eq!(cells.len() as u64, n, "n = {n}: distinct cells");
    }
}

#[test]
fn sobol_is_a_net() {
    // For n = 2^k every elementary box of area 2^-k holds exactly one point.
    let k = 8;
    let n = 1u64 << k;
    let g = PointSet::Sobol.generator(5, 2, 0, n).unwrap();
    let pts: Vec<[f64; 2]> = g.iter_from(0).collect();
    for a in 0..=k {
        let (nx, ny) = (1u64 << a, 1u64 << (k - a));
        let mut seen = vec![false; n as usize];
        for p in &pts {
            let c = (p[0] * nx as f64) as u64 + nx * (p[1] * ny as f64) as u64;
            assert!(!seen[c as usize], "box {a}: two points in one box");
            seen[c as usize] = true;
        }
    }
}

#[test]
fn unbiased_and_convergent() {
    // Smooth integrand ∫∫ u₀² u₁ = 1/6; an edge integrand 1[u₀ + u₁ < 1] = 1/2.
    let smooth = |p: [f64; 2]| p[0] * p[0] * p[1];
    for set in [PointSet::Random, PointSet::Jittered, PointSet::Sobol] {
        let runs = 40;
        let ests: Vec<f64> = (0..runs).map(|r| estimate(set, 256, r, &smooth)).collect();
        let m = ests.iter().sum::<f64>() / runs as f64;
        let sd = (ests.iter().map(|e| (e - m) * (e - m)).sum::<f64>() / (runs as f64 - 1.0)).sqrt();
        assert!(
            (m - 1.0 / 6.0).abs() < 4.5 * sd / (runs as f64).sqrt() + 1e-7,
            "{}: {m}",
            set.name()
        );
    }
    let ns = [256usize, 1024, 4096, 16384];
    let slope = |set: PointSet, f: &dyn Fn([f64; 2]) -> f64, exact: f64| {
        rmse_slope(&ns, 40, exact, &|n, seed| estimate(set, n as u64, seed, f))
    };
    let s = slope(PointSet::Random, &smooth, 1.0 / 6.0);
    assert!((-0.6..=-0.4).contains(&s), "random slope {s}");
    let s = slope(PointSet::Jittered, &smooth, 1.0 / 6.0);
    assert!(s < -0.85, "jittered smooth slope {s}");
    let s = slope(PointSet::Sobol, &smooth, 1.0 / 6.0);
    assert!(s < -0.9, "sobol smooth slope {s}");
    let edge = |p: [f64; 2]| if p[0] + p[1] < 1.0 { 1.0 } else { 0.0 };
    let s = slope(PointSet::Jittered, &edge, 0.5);
    assert!((-0.9..=-0.6).contains(&s), "jittered edge slope {s}");
}
