//! Product quadrature of E = ∫₀^{2π} ∫₀^{π/2} L(θ, φ) cosθ sinθ dθ dφ over the receiver's
//! hemisphere: the lecture's (θ, φ) grid, deterministic, with N = n_θ · n_φ nodes.
use crate::math::Portable as _;

use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Gauss–Legendre nodes and weights on [−1, 1] for n ≥ 1 points, exact for polynomials
/// of degree ≤ 2n − 1. Nodes come from Newton's method on the three-term recurrence of
/// the Legendre polynomials, started at Tricomi's asymptotic guess; ascending order.
///
/// ```
/// use steradian::estimate::quadrature::gauss_legendre;
/// let (x, w) = gauss_legendre(5);
/// // ∫₋₁¹ x⁸ dx = 2/9, exact for 5 points.
/// let s: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(8)).sum();
/// assert!((s - 2.0 / 9.0).abs() < 1e-15);
/// ```
#[must_use]
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    let nf = n as f64;
    for i in 0..n.div_ceil(2) {
        // Tricomi: x_i ≈ (1 − (n−1)/(8n³)) cos(π(4i+3)/(4n+2)), descending from +1.
        let mut z = (1.0 - (nf - 1.0) / (8.0 * nf * nf * nf))
            * (PI * (4.0 * i as f64 + 3.0) / (4.0 * nf + 2.0)).cos_p();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, z);
            if n == 1 {
                p1 = z;
                p0 = 1.0;
            } else {
                for k in 2..=n {
                    let kf = k as f64;
                    let p2 = ((2.0 * kf - 1.0) * z * p1 - (kf - 1.0) * p0) / kf;
                    p0 = p1;
                    p1 = p2;
                }
            }
            // p1 = P_n(z), p0 = P_{n−1}(z); P_n'(z) = n (z P_n − P_{n−1}) / (z² − 1).
            dp = nf * (z * p1 - p0) / (z * z - 1.0);
            let dz = p1 / dp;
            z -= dz;
            if dz.abs() <= 1e-16 * z.abs().max(1e-300) {
                break;
            }
        }
        let wi = 2.0 / ((1.0 - z * z) * dp * dp);
        x[n - 1 - i] = z;
        x[i] = -z;
        w[n - 1 - i] = wi;
        w[i] = wi;
    }
    if n % 2 == 1 {
        x[n / 2] = 0.0;
    }
    (x, w)
}

/// The (n_θ, n_φ) grid for a requested node count N: n_φ = 2 n_θ (cells about square
/// at the equator), n_θ = max(1, ⌊√(N/2)⌋); the actual node count is n_θ · n_φ ≤ N for N ≥ 2.
#[must_use]
pub fn grid_for(nodes: u64) -> (usize, usize) {
    let nt = ((nodes as f64 / 2.0).sqrt().floor() as usize).max(1);
    (nt, 2 * nt)
}

/// Midpoint rule: Σ f(θᵢ, φⱼ) cosθᵢ sinθᵢ Δθ Δφ at cell centres, n_θ × n_φ cells over
/// θ ∈ [0, π/2], φ ∈ [0, 2π]. `f(cosθ, sinθ, φ)` is the radiance. Error ∝ N⁻¹ for a
/// smooth integrand; erratic where f has an edge inside a cell.
///
/// ```
/// // A uniform sky L = 1 gives π; 8 × 16 cells are within 1 % (error ≈ Δθ²/6).
/// let e = steradian::estimate::quadrature::midpoint(8, 16, |_, _, _| 1.0);
/// assert!((e - std::f64::consts::PI).abs() < 0.01 * std::f64::consts::PI);
/// ```
pub fn midpoint<F: FnMut(f64, f64, f64) -> f64>(nt: usize, np: usize, mut f: F) -> f64 {
    let dt = FRAC_PI_2 / nt as f64;
    let dp = TAU / np as f64;
    let mut sum = 0.0;
    for i in 0..nt {
        let (s, c) = ((i as f64 + 0.5) * dt).sin_cos_p();
        let mut row = 0.0;
        for j in 0..np {
            row += f(c, s, (j as f64 + 0.5) * dp);
        }
        sum += row * c * s;
    }
    sum * dt * dp
}

/// Gauss–Legendre in θ (n_θ nodes on [0, π/2]) times the periodic trapezoid rule in φ
/// (n_φ equally spaced nodes, spectrally accurate for smooth periodic integrands).
/// `f(cosθ, sinθ, φ)` is the radiance.
///
/// ```
/// // L = cosθ: E = 2π/3; the θ integrand cos²θ sinθ is analytic, so the error falls
/// // exponentially: 12 nodes reach 1e-12.
/// let e = steradian::estimate::quadrature::gauss(12, 24, |c, _, _| c);
/// assert!((e - 2.0 * std::f64::consts::PI / 3.0).abs() < 1e-12);
/// ```
pub fn gauss<F: FnMut(f64, f64, f64) -> f64>(nt: usize, np: usize, mut f: F) -> f64 {
    let (x, w) = gauss_legendre(nt);
    let dp = TAU / np as f64;
    let mut sum = 0.0;
    for (xi, wi) in x.iter().zip(&w) {
        let theta = FRAC_PI_2 * 0.5 * (xi + 1.0);
        let (s, c) = theta.sin_cos_p();
        let mut row = 0.0;
        for j in 0..np {
            row += f(c, s, (j as f64 + 0.5) * dp);
        }
        sum += wi * row * c * s;
    }
    sum * FRAC_PI_2 * 0.5 * dp
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_and_exponentials() {
        for n in [1, 2, 3, 8, 33, 200] {
            let (x, w) = gauss_legendre(n);
            let total: f64 = w.iter().sum();
            assert!(
                (total - 2.0).abs() < 1e-13,
                "weights sum to 2 for n = {n}: {total}"
            );
            let deg = 2 * n - 1;
            // ∫₋₁¹ x^deg' dx for the largest even degree ≤ 2n−1.
            let even = deg - deg % 2;
            let s: f64 = x
                .iter()
                .zip(&w)
                .map(|(x, w)| w * x.powi(i32::try_from(even).unwrap_or(i32::MAX)))
                .sum();
            let exact = 2.0 / (even as f64 + 1.0);
            assert!(
                (s - exact).abs() < 1e-13,
                "degree {even}, n = {n}: {s} vs {exact}"
            );
        }
        let (x, w) = gauss_legendre(20);
        let s: f64 = x.iter().zip(&w).map(|(x, w)| w * x.exp_p()).sum();
        let exact = 1f64.exp_p() - (-1f64).exp_p();
        assert!((s - exact).abs() < 1e-14, "e^x: {s} vs {exact}");
    }

    #[test]
    fn midpoint_error_falls_like_one_over_n_on_the_uniform_sky() {
        // Independent value: E = π L0. The midpoint rule in θ of cosθ sinθ = sin(2θ)/2 has
        // error ≈ −(Δθ²/24)·∫ f'' = −(Δθ²/24)·(−4)·∫ sin2θ/2 … positive factor; only the
        // rate is asserted: quadrupling N (doubling n_θ) cuts the error by about 4.
        let e1 = (midpoint(8, 16, |_, _, _| 1.0) - PI).abs();
        let e2 = (midpoint(16, 32, |_, _, _| 1.0) - PI).abs();
        let ratio = e1 / e2;
        assert!((3.9..4.1).contains(&ratio), "error ratio {ratio}");
    }
}
