//! Runs of an estimator over a range of sample indices, and the rows and figures of a
//! study: [`run_range`] (the engine's loop, thread-count independent), [`Row`] (R runs at
//! one N), [`CompareRow`] (the speed-vs-accuracy figures) and their limits. The
//! resumable job that strings runs into a study is
//! [`progressive::ConvergeJob`](crate::progressive::ConvergeJob).

use super::engine::accumulate_chunks;
use super::stats::{BlockSums, Welford};
use crate::error::{Error, Result};

/// Largest sample count a run accepts (per run and level).
pub const MAX_SAMPLES: u64 = 1 << 32;

/// Largest number of independent runs.
pub const MAX_RUNS: u32 = 4096;

/// The 2-D points one Monte Carlo sample uses, for one run.
pub trait PointSource: Sync {
    /// Fills `out` with points `start..start + out.len()` of the run in dimension `dim`
    /// (each dimension a sequence of 2-D points in [0, 1)²).
    fn fill(&self, dim: usize, start: u64, out: &mut [[f64; 2]]);
}

/// A Monte Carlo estimator of E prepared for a scene: one sample's contribution from
/// its points.
pub trait SampleEstimator: Send + Sync {
    /// How many 2-D points one sample consumes.
    fn dims(&self) -> usize;
    /// One sample's contribution f(x)/p(x) from points `u` (length [`Self::dims`]);
    /// `None` when the sample's pdf is zero (a counted zero contribution).
    fn sample(&self, u: &[[f64; 2]]) -> Option<f64>;

    /// The contributions of a block of `out.len()` consecutive samples: `pts` holds their
    /// points dimension-major (`pts[d * out.len() + k]` is point k of dimension d, for
    /// d < [`Self::dims`]); `out[k]` receives sample k's contribution, 0.0 for a zero pdf.
    /// Returns the number of zero-pdf samples. The default calls [`Self::sample`] per
    /// sample (the scalar reference); estimators with a batched kernel override it with
    /// the same estimator evaluated a block at a time (equal to [`Self::sample`] up to
    /// rounding, see `estimate::batch`).
    fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64 {
        scalar_block(self, pts, out)
    }

    /// True when [`Self::sample_block`] runs a batched kernel (`estimate::batch`) rather
    /// than the scalar path for this scene.
    fn batched(&self) -> bool {
        false
    }
}

/// A batched kernel of an estimator (`estimate::batch`): a block of samples' contributions
/// from their dimension-major points, as [`SampleEstimator::sample_block`].
pub trait BlockKernel {
    /// Writes `out.len()` contributions; returns the number of zero-pdf samples.
    fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64;
}

/// [`SampleEstimator::sample_block`] of `est` by its batched `kernel` where it has one,
/// else by the scalar path ([`scalar_block`]).
pub fn block_or_scalar<E: SampleEstimator + ?Sized, K: BlockKernel>(
    est: &E,
    kernel: Option<&K>,
    pts: &[[f64; 2]],
    out: &mut [f64],
) -> u64 {
    match kernel {
        Some(k) => k.sample_block(pts, out),
        None => scalar_block(est, pts, out),
    }
}

/// [`SampleEstimator::sample_block`] by the scalar path: [`SampleEstimator::sample`]
/// per sample (the reference every batched kernel is tested against).
pub fn scalar_block<E: SampleEstimator + ?Sized>(
    est: &E,
    pts: &[[f64; 2]],
    out: &mut [f64],
) -> u64 {
    let len = out.len();
    let dims = est.dims();
    let mut u = vec![[0.0; 2]; dims];
    let mut zero = 0;
    for (k, o) in out.iter_mut().enumerate() {
        for (d, ud) in u.iter_mut().enumerate() {
            *ud = pts[d * len + k];
        }
        *o = if let Some(x) = est.sample(&u) {
            x
        } else {
            zero += 1;
            0.0
        };
    }
    zero
}

/// Accumulates samples `start..end` of one run of `est` with points `pts`.
pub fn run_range(
    acc: &mut Welford,
    est: &dyn SampleEstimator,
    pts: &dyn PointSource,
    start: u64,
    end: u64,
) {
    // Any number of dimensions (one per emitter, plus the sky's): the block's points
    // are laid out dimension-major, buf[d * len + k] is point lo + k of dim d; the
    // block's contributions are summed as shifted sums (no division per sample).
    let dims = est.dims();
    let chunk = |lo: u64, hi: u64| {
        let len = (hi - lo) as usize;
        let mut buf = vec![[0.0; 2]; dims * len];
        for d in 0..dims {
            pts.fill(d, lo, &mut buf[d * len..(d + 1) * len]);
        }
        let mut values = vec![0.0; len];
        let zero = est.sample_block(&buf, &mut values);
        let mut sums = BlockSums::new();
        sums.add_values(&values, zero);
        sums.finish()
    };
    accumulate_chunks(acc, start, end, &chunk);
}

/// One row of a convergence study: R independent runs of N samples each.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    /// N, samples per run (quadrature: nodes).
    pub samples: u64,
    /// Mean over the runs of each run's estimate (W m⁻²).
    pub mean: f64,
    /// Root mean square over the runs of each run's standard error √(s²/N) (0 for quadrature).
    pub std_error: f64,
    /// √(mean over runs of (estimate − reference)²) (W m⁻²).
    pub rmse: f64,
    /// rmse / |reference| (rmse itself when the reference is 0).
    pub rel_rmse: f64,
    /// Non-finite sample values over all runs (must be 0).
    pub nonfinite: u64,
    /// Samples with zero pdf over all runs.
    pub zero_pdf: u64,
    /// Compute time of the row (all runs), seconds.
    pub seconds: f64,
}

/// The sample counts of a study: N doubles from `min` up to `max` (and `max` itself
/// ends the list when it is not on the doubling sequence).
#[must_use]
pub fn levels(min: u64, max: u64) -> Vec<u64> {
    let mut v = Vec::new();
    let mut n = min.max(1);
    while n < max {
        v.push(n);
        n = n.saturating_mul(2);
    }
    v.push(max.max(min.max(1)));
    v
}

/// `runs` in 1..=[`MAX_RUNS`] and `samples` in 1..=[`MAX_SAMPLES`].
pub(crate) fn check_counts(samples: u64, runs: u32) -> Result<()> {
    if runs == 0 || runs > MAX_RUNS {
        return Err(Error::invalid(
            "runs",
            format!("must be in 1..={MAX_RUNS} (got {runs})"),
        ));
    }
    if samples == 0 || samples > MAX_SAMPLES {
        return Err(Error::invalid(
            "samples",
            format!("must be in 1..={MAX_SAMPLES}"),
        ));
    }
    Ok(())
}

/// One row of the speed-vs-accuracy table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompareRow {
    /// Mean of the runs' estimates (W m⁻²).
    pub mean: f64,
    /// RMSE of the runs' estimates against the reference (W m⁻²).
    pub rmse: f64,
    /// Variance of one sample's contribution (mean over runs of s²); for a deterministic
    /// rule the equivalent N·error², so that it compares with Monte Carlo at the same N.
    pub variance_per_sample: f64,
    /// Compute time per sample (wall clock over the pool), nanoseconds.
    pub ns_per_sample: f64,
    /// 1 / (variance per sample × seconds per sample): higher is better.
    pub efficiency: f64,
    /// Estimated milliseconds to reach a relative error of 1e-3, measured as the study's
    /// point set allows ([`figures_of`](super::figures::figures_of)): for independent
    /// points (s² / (1e-3·E)²) samples × time per sample; for a deterministic rule the
    /// measured time of the first level (N = 2·4ᵏ) with relative error ≤ 1e-3. `None`
    /// when it cannot get there: a biased estimator whose measured bias exceeds 1e-3·E, a
    /// rule that does not reach it within the levels run, or an exact estimator.
    pub ms_to_rel_1e3: Option<f64>,
    /// Non-finite samples seen (must be 0).
    pub nonfinite: u64,
}

/// The comparison figures of a Monte Carlo row of `runs` runs of N = `row.samples`:
/// variance per sample s² = N·se² (from the row's standard error of one run), ns per
/// sample = seconds·1e9/(N·runs), efficiency 1/(s²·t), and the time to a standard error
/// of `target` = s²/target²·t (ms), `None` when the mean's bias exceeds
/// target + 4·se/√runs (a biased estimator never gets there).
pub(super) fn sampled_figures(row: &Row, runs: u32, reference: f64, target: f64) -> CompareRow {
    let runs = runs.max(1);
    let n = row.samples as f64;
    let var = row.std_error * row.std_error * n;
    let ns = row.seconds * 1e9 / (n * f64::from(runs));
    let se_of_mean = row.std_error / f64::from(runs).sqrt();
    let bias = (row.mean - reference).abs();
    let ms = if bias > target + 4.0 * se_of_mean {
        None
    } else {
        Some(var / (target * target) * ns * 1e-6)
    };
    CompareRow {
        mean: row.mean,
        rmse: row.rmse,
        variance_per_sample: var,
        ns_per_sample: ns,
        efficiency: efficiency(var, ns),
        ms_to_rel_1e3: ms,
        nonfinite: row.nonfinite,
    }
}

/// 1 / (variance × seconds per sample); +∞ is reported as `f64::MAX` so it stays printable.
pub(super) fn efficiency(var: f64, ns: f64) -> f64 {
    let e = 1.0 / (var * ns * 1e-9);
    if e.is_finite() { e } else { f64::MAX }
}

#[cfg(test)]
#[path = "runs_tests.rs"]
mod tests;
