//! Shared checks for the sampling tests: Gauss–Legendre quadrature, a χ² goodness-of-fit
//! test on a (θ, φ) histogram (after Mitsuba 3's `chi2.py`), Monte Carlo statistics and
//! the log-log slope of the RMSE.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used)]

use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use steradian::DVec3;
use steradian::sampling::Frame;

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on the Legendre recurrence).
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let k = k as f64;
                let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    out
}

/// ∫_a^b ∫_c^d f(x, y) dy dx by a tensor Gauss–Legendre rule on `panels`² panels.
pub fn integrate_2d(
    f: &dyn Fn(f64, f64) -> f64,
    (a, b): (f64, f64),
    (c, d): (f64, f64),
    order: usize,
    panels: usize,
) -> f64 {
    let gl = gauss_legendre(order);
    let hx = (b - a) / panels as f64;
    let hy = (d - c) / panels as f64;
    let mut sum = 0.0;
    for i in 0..panels {
        for j in 0..panels {
            let x0 = a + hx * i as f64;
            let y0 = c + hy * j as f64;
            for &(xi, wi) in &gl {
                for &(yj, wj) in &gl {
                    let x = x0 + 0.5 * hx * (xi + 1.0);
                    let y = y0 + 0.5 * hy * (yj + 1.0);
                    sum += wi * wj * f(x, y);
                }
            }
        }
    }
    sum * 0.25 * hx * hy
}

/// The direction of (θ, φ) in `frame`.
pub fn dir_of(frame: &Frame, theta: f64, phi: f64) -> DVec3 {
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    frame.to_world(DVec3::new(st * cp, st * sp, ct))
}

/// χ² goodness of fit of direction samples against `pdf` (sr⁻¹) on a histogram of
/// (θ, φ) in `frame`, θ ∈ [0, θmax] with `nt` bins, φ ∈ [0, 2π) with `np` bins; samples
/// beyond θmax form one more bin. Returns the p-value (0 when samples fall where the pdf
/// has no mass). The same test a crate user runs: `steradian::check::direction_chi2`.
pub fn chi2_pvalue(
    samples: &[DVec3],
    pdf: &dyn Fn(DVec3) -> f64,
    frame: &Frame,
    theta_max: f64,
    nt: usize,
    np: usize,
) -> f64 {
    steradian::check::direction_chi2(samples, pdf, frame, theta_max, nt, np).map_or(0.0, |r| r.2)
}

/// A seeded stream of uniform u ∈ [0, 1)² for the tests.
pub struct Uniform(Pcg64);

impl Uniform {
    pub fn new(seed: u64) -> Self {
        Self(Pcg64::seed_from_u64(seed))
    }
    pub fn next(&mut self) -> [f64; 2] {
        let a = (self.0.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        let b = (self.0.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        [a, b]
    }
}

/// Mean and standard error of the mean of n values of `f(u)`.
pub fn mean_and_se(n: usize, seed: u64, f: &dyn Fn([f64; 2]) -> f64) -> (f64, f64) {
    let mut rng = Uniform::new(seed);
    let (mut s, mut s2) = (0.0, 0.0);
    for _ in 0..n {
        let x = f(rng.next());
        s += x;
        s2 += x * x;
    }
    let m = s / n as f64;
    let var = (s2 / n as f64 - m * m).max(0.0) * n as f64 / (n as f64 - 1.0);
    (m, (var / n as f64).sqrt())
}

/// Asserts |mean − exact| ≤ 4.5 SE (and a relative floor for zero-variance cases).
pub fn assert_estimate(name: &str, n: usize, seed: u64, exact: f64, f: &dyn Fn([f64; 2]) -> f64) {
    let (m, se) = mean_and_se(n, seed, f);
    assert!(
        (m - exact).abs() <= 4.5 * se + 1e-12 * exact.abs(),
        "{name}: estimate {m} ± {se} vs exact {exact} ({:.2} SE)",
        (m - exact) / se
    );
}

/// Log-log slope of the RMSE of the n-sample estimator over `seeds` runs, for
/// n in `ns`; the estimator gets (n, seed).
pub fn rmse_slope(ns: &[usize], seeds: u64, exact: f64, est: &dyn Fn(usize, u64) -> f64) -> f64 {
    let pts: Vec<(f64, f64)> = ns
        .iter()
        .map(|&n| {
            let mse = (0..seeds)
                .map(|s| {
                    let e = est(n, 1000 + s * 7919 + n as u64) - exact;
                    e * e
                })
                .sum::<f64>()
                / seeds as f64;
            ((n as f64).ln(), mse.sqrt().ln())
        })
        .collect();
    let k = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / k;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / k;
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    sxy / sxx
}

/// The plain Monte Carlo mean of n values of f(u) with a seeded stream.
pub fn mc_mean(n: usize, seed: u64, f: &dyn Fn([f64; 2]) -> f64) -> f64 {
    let mut rng = Uniform::new(seed);
    (0..n).map(|_| f(rng.next())).sum::<f64>() / n as f64
}

/// A grid of u away from the seams (u ∈ [0.01, 0.99]², k × k points).
pub fn u_grid(k: usize) -> Vec<[f64; 2]> {
    let mut v = Vec::new();
    for i in 0..k {
        for j in 0..k {
            v.push([
                0.01 + 0.98 * (i as f64 + 0.43) / k as f64,
                0.01 + 0.98 * (j as f64 + 0.37) / k as f64,
            ]);
        }
    }
    v
}

/// Asserts that `invert(sample(u))` returns u within 1e-9 on the grid.
pub fn assert_round_trip(
    name: &str,
    sample: &dyn Fn([f64; 2]) -> DVec3,
    invert: &dyn Fn(DVec3) -> Option<[f64; 2]>,
) {
    for u in u_grid(23) {
        let x = sample(u);
        let v = invert(x).unwrap_or_else(|| panic!("{name}: inverse failed at {u:?} -> {x:?}"));
        assert!(
            (v[0] - u[0]).abs() < 1e-9 && (v[1] - u[1]).abs() < 1e-9,
            "{name}: round trip {u:?} -> {v:?}"
        );
    }
}
