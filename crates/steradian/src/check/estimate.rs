//! [`Estimate`]: mean, standard error, count and largest |sample| of Monte Carlo samples,
//! and the test of an estimate against an exact value.

use super::{CheckFailure, ratio_hint};

/// The statistics of n Monte Carlo samples: mean, standard error of the mean
/// √(s²/n) (s² the unbiased sample variance), n, and the largest |sample| seen.
/// Collect one from any iterator of f64: `let est: Estimate = samples.collect();`.
///
/// ```
/// use steradian::check::Estimate;
/// let est = Estimate::from_samples([1.0, 2.0, 3.0, 6.0]);
/// assert_eq!((est.n, est.mean, est.max_abs), (4, 3.0, 6.0));
/// // s² = (4 + 1 + 0 + 9)/3, standard error √(s²/4).
/// assert!((est.std_error - (14.0f64 / 12.0).sqrt()).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The sample mean (over the finite samples).
    pub mean: f64,
    /// The standard error of the mean, √(s²/n) (0 for n < 2).
    pub std_error: f64,
    /// The number of finite samples.
    pub n: u64,
    /// The largest |sample| among the finite samples.
    pub max_abs: f64,
    /// The number of NaN or infinite samples (a correct estimator has none).
    pub nonfinite: u64,
}

impl Estimate {
    /// The statistics of `samples` (Welford's update, so a large mean does not cancel
    /// the variance). Non-finite samples are counted in `nonfinite`, not averaged.
    ///
    /// ```
    /// use steradian::check::Estimate;
    /// // An offset of 1e9 does not change the spread: s² = (4 + 1 + 0 + 9)/3 as for
    /// // 1, 2, 3, 6; the NaN is counted apart.
    /// let est = Estimate::from_samples([1.0, 2.0, 3.0, 6.0, f64::NAN].map(|x| x + 1e9));
    /// assert_eq!((est.n, est.nonfinite, est.mean), (4, 1, 1e9 + 3.0));
    /// assert!((est.std_error - (14.0f64 / 12.0).sqrt()).abs() < 1e-6);
    /// ```
    pub fn from_samples(samples: impl IntoIterator<Item = f64>) -> Self {
        let (mut n, mut mean, mut m2, mut max_abs, mut nonfinite) = (0u64, 0.0, 0.0, 0.0, 0);
        for x in samples {
            if !x.is_finite() {
                nonfinite += 1;
                continue;
            }
            n += 1;
            let d = x - mean;
            mean += d / n as f64;
            m2 += d * (x - mean);
            max_abs = f64::max(max_abs, x.abs());
        }
        let std_error = if n > 1 {
            (m2 / (n - 1) as f64 / n as f64).sqrt()
        } else {
            0.0
        };
        Self {
            mean,
            std_error,
            n,
            max_abs,
            nonfinite,
        }
    }
}

impl FromIterator<f64> for Estimate {
    fn from_iter<I: IntoIterator<Item = f64>>(iter: I) -> Self {
        Self::from_samples(iter)
    }
}

/// Checks |mean − exact| ≤ k·σ + (3/n)·B, σ the standard error and B the larger of the
/// largest |sample| seen and `bound` (the largest value a sample can take, if known).
///
/// The second term is the rare-event allowance: when a region of probability q < 3/n
/// was never sampled (a small, bright lamp close to the receiver), its share of E is
/// missing from every sample and σ says nothing about it. By the rule of three, with no
/// hit in n samples q < 3/n at 95 % confidence, and the missing share is at most q·B.
///
/// # Errors
/// A [`CheckFailure`] naming `estimate` when the estimate is too far, has non-finite
/// samples, has no samples, or `exact`/`k_sigma` is not a finite number (k > 0).
///
/// ```
/// use std::f64::consts::PI;
/// use steradian::check::{Estimate, check_estimate};
/// use steradian::prelude::*;
/// use steradian::sampling::warps::{sample_theta_phi_naive, sample_uniform_hemisphere};
/// // A uniform sky L = 1: E = ∫ cosθ dω = π, by uniform hemisphere directions (f/pdf).
/// let u = || PointSet::Random.points(3).take(20_000);
/// let good: Estimate = u().map(sample_uniform_hemisphere).map(|s| s.dir.z / s.pdf).collect();
/// check_estimate(&good, PI, 4.0, None).unwrap();
/// // The (θ, φ) "pdf" without its sinθ converges to 2π instead: the check says so.
/// let bad: Estimate = u().map(sample_theta_phi_naive).map(|s| s.dir.z / s.pdf).collect();
/// let e = check_estimate(&bad, PI, 4.0, None).unwrap_err();
/// assert!(e.to_string().contains("factor of 2"), "{e}");
/// ```
pub fn check_estimate(
    est: &Estimate,
    exact: f64,
    k_sigma: f64,
    bound: Option<f64>,
) -> Result<(), CheckFailure> {
    let fail = |m: String| Err(CheckFailure::new("estimate", m));
    if !exact.is_finite() || !(k_sigma > 0.0) || !k_sigma.is_finite() {
        return fail(format!(
            "exact ({exact}) must be finite and k_sigma ({k_sigma}) finite and > 0"
        ));
    }
    if est.nonfinite > 0 {
        return fail(format!(
            "{} of {} samples are NaN or infinite (a division by a zero pdf or cosine?)",
            est.nonfinite,
            est.n + est.nonfinite
        ));
    }
    if est.n == 0 {
        return fail("no samples".to_string());
    }
    let b = est.max_abs.max(bound.unwrap_or(0.0).abs());
    let rare = 3.0 / est.n as f64 * b;
    let allowed = k_sigma * est.std_error + rare;
    let off = (est.mean - exact).abs();
    if off <= allowed {
        return Ok(());
    }
    let sigmas = if est.std_error > 0.0 {
        format!("{:.1} σ", off / est.std_error)
    } else {
        "σ = 0".to_string()
    };
    let hint = if exact == 0.0 {
        ""
    } else {
        ratio_hint(est.mean / exact)
    };
    fail(format!(
        "mean {} ± {} (n = {}) is {} from the exact {exact}, more than {k_sigma} σ + rare-event \
         allowance {rare:.3e}; mean / exact = {:.6}{hint}",
        est.mean,
        est.std_error,
        est.n,
        sigmas,
        est.mean / exact
    ))
}

/// Asserts [`check_estimate`] with no bound: panics with its message when it fails.
///
/// ```
/// use steradian::check::{Estimate, assert_estimate};
/// use steradian::prelude::*;
/// use steradian::sampling::warps::sample_uniform_hemisphere;
/// // A cos θ sky L₀ cosθ (L₀ = 1): E = ∫ cos²θ dω = 2π/3.
/// let est: Estimate = PointSet::Random.points(5).take(20_000)
///     .map(sample_uniform_hemisphere)
///     .map(|s| s.dir.z * s.dir.z / s.pdf)
///     .collect();
/// assert_estimate(&est, 2.0 * std::f64::consts::PI / 3.0, 4.0);
/// ```
///
/// # Panics
/// When the check fails (this is a test assertion).
#[track_caller]
pub fn assert_estimate(est: &Estimate, exact: f64, k_sigma: f64) {
    if let Err(e) = check_estimate(est, exact, k_sigma, None) {
        panic!("{e}");
    }
}

/// Asserts [`check_estimate`] with the caller's `bound` on |sample|.
///
/// ```
/// use std::f64::consts::{PI, TAU};
/// use steradian::check::{Estimate, assert_estimate_bounded};
/// use steradian::prelude::*;
/// use steradian::sampling::warps::sample_uniform_hemisphere;
/// // A disk lamp R = 1 at h = 1 (L = 1) by uniform hemisphere directions: a sample is
/// // cosθ·2π inside the cone tanθ ≤ R/h, 0 outside, so at most 2π; E = πR²/(h² + R²).
/// let est: Estimate = PointSet::Random.points(9).take(20_000)
///     .map(sample_uniform_hemisphere)
///     .map(|s| if s.dir.z >= 0.5f64.sqrt() { s.dir.z / s.pdf } else { 0.0 })
///     .collect();
/// assert_estimate_bounded(&est, PI / 2.0, 4.0, TAU);
/// ```
///
/// # Panics
/// When the check fails (this is a test assertion).
#[track_caller]
pub fn assert_estimate_bounded(est: &Estimate, exact: f64, k_sigma: f64, bound: f64) {
    if let Err(e) = check_estimate(est, exact, k_sigma, Some(bound)) {
        panic!("{e}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics_match_a_two_pass_computation() {
        let xs: Vec<f64> = (0..1000).map(|i| f64::from(i % 17) * 0.37 + 1e6).collect();
        let n = xs.len() as f64;
        let mean = xs.iter().sum::<f64>() / n;
        let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0);
        let est: Estimate = xs.iter().copied().collect();
        assert!((est.mean - mean).abs() < 1e-13 * mean, "mean");
        assert!(
            (est.std_error - (var / n).sqrt()).abs() < 1e-9 * (var / n).sqrt(),
            "se"
        );
        assert_eq!(est.n, 1000, "n");
        assert!((est.max_abs - (16.0 * 0.37 + 1e6)).abs() < 1e-9, "max");
    }

    #[test]
    fn rare_event_allowance_passes_an_unlucky_but_unbiased_run() {
        // 1000 samples, none hit a region worth 1e-3 of the integral with value 1.
        let est = Estimate::from_samples(std::iter::repeat_n(0.5, 1000));
        assert!(
            check_estimate(&est, 0.5, 4.0, Some(1.0)).is_ok(),
            "within 3/n·B"
        );
        let e = check_estimate(&est, 0.51, 4.0, Some(1.0)).expect_err("0.01 > 3e-3");
        assert!(e.message.contains("σ = 0"), "{e}");
    }

    #[test]
    fn a_halved_estimate_is_named() {
        let est = Estimate::from_samples((0..10_000).map(|i| 0.5 + 0.01 * f64::from(i % 3)));
        let e = check_estimate(&est, 1.02, 4.0, None).expect_err("off by 2");
        assert!(e.message.contains("factor of 2"), "{e}");
        let e = check_estimate(&est, f64::NAN, 4.0, None).expect_err("NaN");
        assert!(e.message.contains("must be finite"), "{e}");
        let bad = Estimate::from_samples([1.0, f64::INFINITY]);
        let e = check_estimate(&bad, 1.0, 4.0, None).expect_err("inf");
        assert!(e.message.contains("NaN or infinite"), "{e}");
    }
}
