//! Checks for a course's unit tests: an estimate against an exact value, a sampler
//! against its own pdf, an estimator against the library's, sample by sample.
//!
//! Every check returns `Result<_, CheckFailure>` whose message says what is wrong and,
//! where a classic mistake fits the numbers, which one ("pdf off by a factor of 2?",
//! "forgot the sinθ of dω = sinθ dθ dφ?"); `CheckFailure`'s `Debug` is that message, so
//! `.unwrap()` in a test prints it as is. No extra dependency is needed: the χ²
//! distribution is implemented here ([`chi2_survival`]).
//!
//! ```
//! use steradian::check::{Estimate, assert_estimate};
//! use steradian::prelude::*;
//! // ∫₀¹ x² dx = 1/3 by plain Monte Carlo.
//! let est: Estimate = PointSet::Random.points(1).take(100_000).map(|u| u[0] * u[0]).collect();
//! assert_estimate(&est, 1.0 / 3.0, 4.0);
//! ```
//!
//! * [`Estimate`], [`check_estimate`], [`assert_estimate`]: mean ± standard error vs exact,
//!   with a rare-event allowance;
//! * [`DirectionSampler`], [`check_direction_sampler`], [`compare_directions`]: sphere,
//!   hemisphere and cone samplers;
//! * [`AreaSampler`], [`check_area_sampler`]: points on a shape;
//! * [`compare_per_sample`], [`converge_mine`]: a student's estimator of E on a scene;
//! * [`chi2_survival`], [`regularized_gamma_q`]: the χ² p-value.

mod area;
mod chi2;
mod direction;
mod estimate;
mod estimator;
#[cfg(test)]
mod tests;

pub use area::{AreaSampler, check_area_sampler, compare_area_samplers};
pub use chi2::{chi2_survival, ln_gamma, regularized_gamma_p, regularized_gamma_q};
pub use direction::{
    DirectionSampler, Directions, SamplerReport, check_direction_sampler, compare_directions,
    direction_chi2,
};
pub use estimate::{Estimate, assert_estimate, assert_estimate_bounded, check_estimate};
pub use estimator::{PER_SAMPLE_N, PerSample, compare_per_sample, converge_mine};

use std::fmt;

/// Significance level of the χ² checks: a correct sampler fails one in 10⁴ runs of a check.
pub const ALPHA: f64 = 1e-4;

/// A failed check: which check, and a one-line message that says what is wrong.
#[derive(Clone, PartialEq, Eq)]
pub struct CheckFailure {
    /// The check that failed (`estimate`, `pdf integral`, `samples`, `pdf agreement`,
    /// `chi2`, `two-sample`, `per-sample`).
    pub check: &'static str,
    /// What is wrong, with the numbers.
    pub message: String,
}

impl CheckFailure {
    pub(crate) fn new(check: &'static str, message: impl Into<String>) -> Self {
        Self {
            check,
            message: message.into(),
        }
    }
}

impl fmt::Display for CheckFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.check, self.message)
    }
}

/// The message itself, so that `.unwrap()` on a failed check prints it readably.
impl fmt::Debug for CheckFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl std::error::Error for CheckFailure {}

/// A hint for a ratio `got / want` that matches a classic mistake, or "".
pub(crate) fn ratio_hint(ratio: f64) -> &'static str {
    use std::f64::consts::{FRAC_2_PI, FRAC_PI_2, PI};
    let near = |x: f64| (ratio / x - 1.0).abs() < 0.03;
    if near(2.0) || near(0.5) {
        " (off by a factor of 2: a pdf over the hemisphere vs the sphere, or a two-sided lamp counted once?)"
    } else if near(PI) || near(1.0 / PI) {
        " (off by a factor of π: the cosine pdf is cosθ/π, and E = π L for a uniform sky)"
    } else if near(FRAC_2_PI) || near(FRAC_PI_2) {
        " (off by 2/π: forgot the sinθ of dω = sinθ dθ dφ?)"
    } else if near(4.0) || near(0.25) {
        " (off by a factor of 4: a squared factor of 2, e.g. radius vs diameter?)"
    } else if ratio < 0.0 {
        " (wrong sign: a cosine taken against the wrong normal?)"
    } else {
        ""
    }
}

/// Refuses fewer than 1000 samples, the least a histogram test can use, as a failure of
/// `check` (`samples`, `two-sample`, …).
pub(crate) fn at_least_1000(check: &'static str, n: u64) -> Result<(), CheckFailure> {
    if n < 1000 {
        return Err(CheckFailure::new(
            check,
            format!("n must be at least 1000 for a histogram (got {n})"),
        ));
    }
    Ok(())
}
