//! The (θ, φ) warps (a part of [`super::warps`], whose paths these keep): uniform θ and
//! φ with the Jacobian sinθ, and the naive form that forgets it (the failure the
//! lecture warns about), with the biased limits it converges to.

use crate::math::Portable as _;

use super::DirectionSample;
use super::warps::azimuth_fraction;
use glam::DVec3;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Uniform (θ, φ) on the upper hemisphere with the correct Jacobian: θ = u₀·π/2,
/// φ = 2πu₁. Since dω = sinθ dθ dφ, the pdf per steradian is
/// pdf_ω = 1/(sinθ · (π/2) · 2π) = 1/(π² sinθ).
///
/// At θ = 0 exactly (u₀ = 0) the pdf is +∞ and the weight 1/pdf is 0 (a measure-zero
/// sample of zero contribution).
///
/// ```
/// use steradian::sampling::warps::sample_theta_phi;
/// let s = sample_theta_phi([1.0, 0.0]);
/// assert!((s.dir.x - 1.0).abs() < 1e-15);
/// let pi = std::f64::consts::PI;
/// assert!((s.pdf - 1.0 / (pi * pi)).abs() < 1e-15);
/// ```
#[must_use]
pub fn sample_theta_phi(u: [f64; 2]) -> DirectionSample {
    let theta = u[0] * FRAC_PI_2;
    let (st, ct) = theta.sin_cos_p();
    let (s, c) = (TAU * u[1]).sin_cos_p();
    DirectionSample {
        dir: DVec3::new(st * c, st * s, ct),
        pdf: if st > 0.0 {
            1.0 / (PI * PI * st)
        } else {
            f64::INFINITY
        },
    }
}

/// The pdf of [`sample_theta_phi`]: 1/(π² sinθ) on the upper hemisphere (+∞ at the
/// pole), 0 below the horizon.
///
/// ```
/// use steradian::{DVec3, sampling::warps::{sample_theta_phi, theta_phi_pdf}};
/// // ∫ pdf dω = ∫∫ pdf sinθ dθ dφ over the hemisphere is 1 (midpoints in θ).
/// let n = 1000;
/// let theta = (0..n).map(|i| (i as f64 + 0.5) / n as f64 * std::f64::consts::FRAC_PI_2);
/// let integrand = theta.map(|t: f64| theta_phi_pdf(DVec3::new(t.sin(), 0.0, t.cos())) * t.sin());
/// let sum: f64 = integrand.sum();
/// let integral = sum * std::f64::consts::FRAC_PI_2 / n as f64 * std::f64::consts::TAU;
/// assert!((integral - 1.0).abs() < 1e-12);
/// let s = sample_theta_phi([0.3, 0.8]);
/// assert!((s.pdf - theta_phi_pdf(s.dir)).abs() < 1e-14);
/// ```
#[must_use]
pub fn theta_phi_pdf(dir: DVec3) -> f64 {
    if !(dir.z >= 0.0) {
        return 0.0;
    }
    let st = dir.x.hypot_p(dir.y);
    if st > 0.0 {
        1.0 / (PI * PI * st)
    } else {
        f64::INFINITY
    }
}

/// Inverse of [`sample_theta_phi`]: u₀ = θ/(π/2) with θ = atan2(√(x² + y²), z);
/// `None` below the horizon.
///
/// ```
/// use steradian::{DVec3, sampling::warps::{invert_theta_phi, sample_theta_phi}};
/// for u in [[0.3, 0.7], [0.9, 0.1], [0.01, 0.5]] {
///     let back = invert_theta_phi(sample_theta_phi(u).dir).unwrap();
///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
/// }
/// assert_eq!(invert_theta_phi(-DVec3::Z), None);
/// ```
#[must_use]
pub fn invert_theta_phi(dir: DVec3) -> Option<[f64; 2]> {
    if !(dir.z >= 0.0) {
        return None;
    }
    let theta = dir.x.hypot_p(dir.y).atan2_p(dir.z);
    Some([(theta / FRAC_PI_2).min(1.0), azimuth_fraction(dir.x, dir.y)])
}

/// **Deliberately wrong**, kept for the lesson: the same (θ, φ) = (u₀π/2, 2πu₁) points
/// as [`sample_theta_phi`], but the returned "pdf" is the density in the (θ, φ)
/// rectangle, 1/((π/2)·2π) = 1/π², used as if it were per steradian — the sinθ
/// Jacobian is forgotten.
///
/// An estimator (1/N) Σ f(ωᵢ)/pdf = (π²/N) Σ f(θᵢ, φᵢ) then converges to
/// π² · (1/π²) ∫₀^{2π} ∫₀^{π/2} f dθ dφ = ∫∫ f dθ dφ instead of ∫ f dω = ∫∫ f sinθ dθ dφ:
/// it over-weights the horizon and under-weights the zenith.
/// See [`naive_theta_phi_limit_uniform_sky`] for what it gives for a uniform sky.
///
/// ```
/// use steradian::sampling::warps::{sample_theta_phi, sample_theta_phi_naive};
/// // The same direction as the correct sampler, but its "pdf" lacks the 1/sinθ:
/// // the true pdf per steradian there is 1/(π² sinθ), θ = u₀·π/2.
/// let (u, pi) = ([0.3, 0.8], std::f64::consts::PI);
/// let (naive, right) = (sample_theta_phi_naive(u), sample_theta_phi(u));
/// assert_eq!(naive.dir, right.dir);
/// assert!((naive.pdf - 1.0 / (pi * pi)).abs() < 1e-16);
/// assert!((right.pdf - 1.0 / (pi * pi * (0.3 * pi / 2.0).sin())).abs() < 1e-15);
/// ```
#[must_use]
pub fn sample_theta_phi_naive(u: [f64; 2]) -> DirectionSample {
    DirectionSample {
        pdf: naive_theta_phi_pdf(),
        ..sample_theta_phi(u)
    }
}

/// The wrong "pdf" of [`sample_theta_phi_naive`]: the constant 1/π² (a density in
/// (θ, φ), not per steradian).
///
/// ```
/// use steradian::sampling::warps::naive_theta_phi_pdf;
/// use std::f64::consts::{FRAC_PI_2, PI, TAU};
/// // Over the (θ, φ) rectangle [0, π/2] × [0, 2π] it integrates to 1 …
/// assert!((naive_theta_phi_pdf() * FRAC_PI_2 * TAU - 1.0).abs() < 1e-15);
/// // … but per steradian (dω = sinθ dθ dφ, ∫ sinθ dθ = 1) only to 2π/π² = 2/π.
/// assert!((naive_theta_phi_pdf() * TAU - 2.0 / PI).abs() < 1e-15);
/// ```
#[must_use]
pub fn naive_theta_phi_pdf() -> f64 {
    1.0 / (PI * PI)
}

/// What the naive (θ, φ) estimator of the irradiance E = ∫ L cosθ dω converges to
/// for a uniform sky of radiance L₀ (W m⁻² sr⁻¹):
/// ∫₀^{2π} ∫₀^{π/2} L₀ cosθ dθ dφ = 2π L₀ \[sinθ\]₀^{π/2} = 2π L₀ (W m⁻²),
/// twice the true E = π L₀.
///
/// ```
/// use steradian::sampling::warps::naive_theta_phi_limit_uniform_sky;
/// let pi = std::f64::consts::PI;
/// assert_eq!(naive_theta_phi_limit_uniform_sky(1.0) / pi, 2.0);
/// ```
#[must_use]
pub fn naive_theta_phi_limit_uniform_sky(l0: f64) -> f64 {
    TAU * l0
}

/// What the naive (θ, φ) estimator of E converges to for a cap sky (L = L₀ for θ < α,
/// 0 beyond, α ∈ [0, π/2]): ∫₀^{2π} ∫₀^{α} L₀ cosθ dθ dφ = 2π L₀ sinα, against the
/// true E = π L₀ sin²α (W m⁻²).
///
/// ```
/// use steradian::sampling::warps::{naive_theta_phi_limit_cap_sky, sample_theta_phi_naive};
/// // Run the naive estimator f/pdf, f = L₀ cosθ inside the cap, on 1e5 stratified u₀.
/// let (l0, alpha, n) = (1.0, 0.5f64, 100_000);
/// let est = (0..n)
///     .map(|i| sample_theta_phi_naive([(i as f64 + 0.5) / n as f64, 0.0]))
///     .map(|s| if s.dir.z > alpha.cos() { l0 * s.dir.z / s.pdf } else { 0.0 })
///     .sum::<f64>() / n as f64;
/// assert!((est - naive_theta_phi_limit_cap_sky(l0, alpha)).abs() < 1e-3);
/// // 2πL₀ sinα, far from the true E = πL₀ sin²α.
/// assert!((est - std::f64::consts::TAU * alpha.sin()).abs() < 1e-3);
/// ```
#[must_use]
pub fn naive_theta_phi_limit_cap_sky(l0: f64, alpha: f64) -> f64 {
    TAU * l0 * alpha.clamp(0.0, FRAC_PI_2).sin_p()
}
