//! Product quadrature of E = ∫₀^{2π} ∫₀^{π/2} L(θ, φ) cosθ sinθ dθ dφ over the receiver's
//! hemisphere: the lecture's (θ, φ) grid, deterministic, with N = n_θ · n_φ nodes; and the
//! uniform sky's midpoint sums cell by cell ([`theta_phi_cells`]) with their closed forms.
use crate::math::Portable as _;

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use crate::error::{Error, Result};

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

// ---------------------------------------------------------------------------------------
// The uniform sky on the (θ, φ) grid, cell by cell: the midpoint rule of [`midpoint`] with
// and without the sinθ Jacobian, with the closed forms of both sums.
// ---------------------------------------------------------------------------------------

/// The uniform sky's irradiance cut into an n_θ × n_φ grid of cells over
/// θ ∈ [0, π/2], φ ∈ [0, 2π]: the midpoint rule.
#[derive(Debug, Clone, PartialEq)]
pub struct ThetaPhiGrid {
    /// Cells in θ.
    pub n_theta: usize,
    /// Cells in φ.
    pub n_phi: usize,
    /// Per-cell contributions (W m⁻²), row-major: cell (i, j) at `i * n_phi + j`, i the
    /// θ index from the pole, j the φ index. With the Jacobian: L₀ cosθᵢ sinθᵢ Δθ Δφ;
    /// without it: L₀ cosθᵢ Δθ Δφ.
    pub cells: Vec<f64>,
    /// The sum of the cells (W m⁻²).
    pub sum: f64,
    /// The exact irradiance π L₀ (W m⁻²).
    pub exact: f64,
    /// sum − exact (W m⁻²).
    pub error: f64,
}

fn check_grid(n_theta: usize, n_phi: usize, l0: f64) -> Result<()> {
    if n_theta == 0 || n_theta > 4096 {
        return Err(Error::invalid("n_theta", "must be in 1..=4096"));
    }
    if n_phi == 0 || n_phi > 8192 {
        return Err(Error::invalid("n_phi", "must be in 1..=8192"));
    }
    if !l0.is_finite() || l0 < 0.0 {
        return Err(Error::invalid("L0", "must be finite and >= 0"));
    }
    Ok(())
}

/// The midpoint rule for E = ∫₀^{2π} ∫₀^{π/2} L₀ cosθ sinθ dθ dφ on an n_θ × n_φ grid
/// (cell centres θᵢ = (i + ½)Δθ, Δθ = π/(2n_θ), Δφ = 2π/n_φ), each cell given
/// separately. `jacobian = true` weights each cell by dω = sinθ dθ dφ (the patch with
/// sides h = dθ and w = sinθ dφ); `false` forgets sinθ (the `theta-phi-naive` mistake).
/// With the Jacobian the cells are the terms of [`midpoint`] for the constant radiance
/// L₀, kept one by one so that each cell can be drawn. L₀ in W m⁻² sr⁻¹, the result in W m⁻².
///
/// ```
/// use steradian::estimate::quadrature::theta_phi_cells;
/// // 8 × 16 cells: the sum is above π by ≈ πΔθ²/6 = 0.0202 (Δθ = π/16).
/// let g = theta_phi_cells(8, 16, 1.0, true).unwrap();
/// assert!((g.error - 0.0202).abs() < 1e-3);
/// ```
///
/// # Errors
/// `n_theta: must be in 1..=4096`, `n_phi: must be in 1..=8192`,
/// `L0: must be finite and >= 0`.
pub fn theta_phi_cells(
    n_theta: usize,
    n_phi: usize,
    l0: f64,
    jacobian: bool,
) -> Result<ThetaPhiGrid> {
    check_grid(n_theta, n_phi, l0)?;
    let dt = FRAC_PI_2 / n_theta as f64;
    let dp = TAU / n_phi as f64;
    let mut cells = Vec::with_capacity(n_theta * n_phi);
    let mut sum = 0.0;
    for i in 0..n_theta {
        let (s, c) = ((i as f64 + 0.5) * dt).sin_cos_p();
        let v = l0 * c * if jacobian { s } else { 1.0 } * dt * dp;
        for _ in 0..n_phi {
            cells.push(v);
            sum += v;
        }
    }
    let exact = PI * l0;
    Ok(ThetaPhiGrid {
        n_theta,
        n_phi,
        cells,
        sum,
        exact,
        error: sum - exact,
    })
}

/// The closed form of [`theta_phi_cells`]`(n_θ, ·, L₀, true).sum`: with Δθ = π/(2n_θ),
/// Σᵢ sin((2i+1)Δθ) = sin²(n_θΔθ)/sinΔθ = 1/sinΔθ, so the midpoint sum is
/// π L₀ · Δθ / sinΔθ (independent of n_φ), above π L₀ by ≈ π L₀ Δθ²/6. W m⁻².
///
/// # Errors
/// As [`theta_phi_cells`].
pub fn theta_phi_midpoint_closed_form(n_theta: usize, l0: f64) -> Result<f64> {
    check_grid(n_theta, 1, l0)?;
    let dt = FRAC_PI_2 / n_theta as f64;
    Ok(PI * l0 * dt / dt.sin_p())
}

/// The closed form of [`theta_phi_cells`]`(n_θ, ·, L₀, false).sum`: Σᵢ cos((i+½)Δθ)
/// = sin(n_θΔθ)/(2 sin(Δθ/2)) = 1/(2 sin(Δθ/2)), so the sum without sinθ is
/// π L₀ · Δθ / sin(Δθ/2). W m⁻².
///
/// # Errors
/// As [`theta_phi_cells`].
pub fn theta_phi_naive_closed_form(n_theta: usize, l0: f64) -> Result<f64> {
    check_grid(n_theta, 1, l0)?;
    let dt = FRAC_PI_2 / n_theta as f64;
    Ok(PI * l0 * dt / (0.5 * dt).sin_p())
}

/// What the sum without sinθ converges to as the grid refines:
/// 2π L₀ ∫₀^{π/2} cosθ dθ = 2π L₀ (W m⁻²), twice the true E = π L₀.
#[must_use]
pub fn theta_phi_naive_limit(l0: f64) -> f64 {
    TAU * l0
}

/// One refinement level of the (θ, φ) grid: the |error| of three rules against π L₀.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThetaPhiLevel {
    /// Cells in θ (n_φ = 2 n_θ).
    pub n_theta: usize,
    /// Cells in all, n_θ · n_φ.
    pub cells: usize,
    /// The midpoint sum with sinθ (W m⁻²); tends to π L₀.
    pub midpoint_sum: f64,
    /// The sum without sinθ (W m⁻²); tends to 2π L₀.
    pub naive_sum: f64,
    /// |midpoint sum with sinθ − π L₀| (W m⁻²).
    pub midpoint: f64,
    /// |sum without sinθ − π L₀| (W m⁻²); tends to π L₀.
    pub naive: f64,
    /// |Gauss–Legendre in θ × trapezoid in φ − π L₀| (W m⁻²); falls to rounding.
    pub gauss: f64,
}

/// The |error| of the midpoint rule with sinθ, without it, and of Gauss–Legendre, for
/// n_θ = 1, 2, 4, … up to `max_n_theta` (n_φ = 2 n_θ), uniform sky L₀.
///
/// # Errors
/// As [`theta_phi_cells`] for `max_n_theta` and `l0`.
pub fn theta_phi_convergence(l0: f64, max_n_theta: usize) -> Result<Vec<ThetaPhiLevel>> {
    check_grid(max_n_theta, 2 * max_n_theta, l0)?;
    let exact = PI * l0;
    let mut out = Vec::new();
    let mut n = 1;
    while n <= max_n_theta {
        let mid = theta_phi_cells(n, 2 * n, l0, true)?.sum;
        let naive = theta_phi_cells(n, 2 * n, l0, false)?.sum;
        let gauss = gauss(n, 2 * n, |_, _, _| l0);
        out.push(ThetaPhiLevel {
            n_theta: n,
            cells: 2 * n * n,
            midpoint_sum: mid,
            naive_sum: naive,
            midpoint: (mid - exact).abs(),
            naive: (naive - exact).abs(),
            gauss: (gauss - exact).abs(),
        });
        n *= 2;
    }
    Ok(out)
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
