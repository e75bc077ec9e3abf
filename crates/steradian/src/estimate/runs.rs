//! Convergence studies and the speed-vs-accuracy comparison, as resumable jobs.
//!
//! A [`ConvergeJob`] does a bounded amount of work per [`ConvergeJob::step`] call, so the
//! same code serves the CLI (one call with an unlimited budget), the desktop app (a
//! background thread) and the web app (a time slice per frame, no threads). Results do
//! not depend on how the work was sliced or on the thread count.

use super::engine::{CHUNK, accumulate_chunks};
use super::stats::{BlockSums, Welford, log_log_slope};
use crate::error::{Error, Result};
use web_time::Instant;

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

/// Builds the point source of run r for N samples.
pub type PointFactory = Box<dyn Fn(u32, u64) -> Result<Box<dyn PointSource>> + Send + Sync>;

/// What a job computes.
pub enum Work {
    /// Monte Carlo: an estimator and a factory of point sources per (run, N).
    MonteCarlo {
        /// The estimator.
        estimator: Box<dyn SampleEstimator>,
        /// Builds the point source of run r for N samples.
        points: PointFactory,
    },
    /// A deterministic rule: the estimate with (about) N nodes, and the node count used.
    Deterministic(Box<dyn Fn(u64) -> (f64, u64) + Send + Sync>),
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
fn check_counts(samples: u64, runs: u32) -> Result<()> {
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

/// A resumable convergence study.
pub struct ConvergeJob {
    work: Work,
    reference: f64,
    runs: u32,
    levels: Vec<u64>,
    level: usize,
    run: u32,
    next: u64,
    acc: Welford,
    points: Option<Box<dyn PointSource>>,
    // per-level sums over runs
    sum_mean: f64,
    sum_sq_err: f64,
    sum_se2: f64,
    nonfinite: u64,
    zero_pdf: u64,
    seconds: f64,
    rows: Vec<Row>,
    done_samples: u64,
    total_samples: u64,
}

impl ConvergeJob {
    /// A study of `work` against `reference` at sample counts `levels`, with `runs`
    /// independent runs per level.
    ///
    /// # Errors
    /// `runs: must be in 1..=4096`, `samples: must be in 1..=2^32`.
    pub fn new(work: Work, reference: f64, levels: Vec<u64>, runs: u32) -> Result<Self> {
        check_counts(levels.iter().copied().max().unwrap_or(0), runs)?;
        if levels.contains(&0) {
            return Err(Error::invalid(
                "samples",
                format!("must be in 1..={MAX_SAMPLES}"),
            ));
        }
        let runs_here = if matches!(work, Work::Deterministic(_)) {
            1
        } else {
            runs
        };
        let total_samples = levels.iter().sum::<u64>() * u64::from(runs_here);
        Ok(Self {
            work,
            reference,
            runs: runs_here,
            levels,
            level: 0,
            run: 0,
            next: 0,
            acc: Welford::new(),
            points: None,
            sum_mean: 0.0,
            sum_sq_err: 0.0,
            sum_se2: 0.0,
            nonfinite: 0,
            zero_pdf: 0,
            seconds: 0.0,
            rows: Vec::new(),
            done_samples: 0,
            total_samples,
        })
    }

    /// The analytic reference value.
    #[must_use]
    pub fn reference(&self) -> f64 {
        self.reference
    }

    /// True when every level is done.
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.level >= self.levels.len()
    }

    /// Fraction of the total work done, in [0, 1].
    #[must_use]
    pub fn progress(&self) -> f64 {
        if self.total_samples == 0 {
            1.0
        } else {
            self.done_samples as f64 / self.total_samples as f64
        }
    }

    /// The rows finished so far.
    #[must_use]
    pub fn rows(&self) -> &[Row] {
        &self.rows
    }

    /// Does up to about `budget` samples of work (at least one chunk) and returns the
    /// rows completed during this call.
    ///
    /// # Errors
    /// When a point set cannot be built for a run (e.g. too many samples for it).
    pub fn step(&mut self, budget: u64) -> Result<Vec<Row>> {
        let mut mark = Instant::now();
        let mut tick = |seconds: &mut f64| {
            *seconds += mark.elapsed().as_secs_f64();
            mark = Instant::now();
        };
        let mut finished = Vec::new();
        let mut left = budget.max(1);
        while !self.is_done() && left > 0 {
            let n = self.levels[self.level];
            match &self.work {
                Work::Deterministic(rule) => {
                    let (value, nodes) = rule(n);
                    let err = value - self.reference;
                    self.sum_mean = value;
                    self.sum_sq_err = err * err;
                    self.done_samples += n;
                    left = left.saturating_sub(n);
                    tick(&mut self.seconds);
                    finished.push(self.finish_level(nodes));
                }
                Work::MonteCarlo { estimator, points } => {
                    if self.points.is_none() {
                        self.points = Some(points(self.run, n)?);
                    }
                    let end = if left >= n - self.next {
                        n
                    } else {
                        // stay chunk-aligned for the next call
                        (self.next + left.div_ceil(CHUNK) * CHUNK).min(n)
                    };
                    if let Some(p) = &self.points {
                        run_range(
                            &mut self.acc,
                            estimator.as_ref(),
                            p.as_ref(),
                            self.next,
                            end,
                        );
                    }
                    left = left.saturating_sub(end - self.next);
                    self.done_samples += end - self.next;
                    self.next = end;
                    if self.next == n {
                        let w = self.acc;
                        let err = w.mean() - self.reference;
                        self.sum_mean += w.mean();
                        self.sum_sq_err += err * err;
                        self.sum_se2 += w.std_error() * w.std_error();
                        self.nonfinite += w.nonfinite();
                        self.zero_pdf += w.zero_pdf();
                        self.acc = Welford::new();
                        self.points = None;
                        self.next = 0;
                        self.run += 1;
                        if self.run == self.runs {
                            tick(&mut self.seconds);
                            finished.push(self.finish_level(n));
                        }
                    }
                }
            }
        }
        tick(&mut self.seconds);
        Ok(finished)
    }

    fn finish_level(&mut self, samples: u64) -> Row {
        let r = f64::from(self.runs);
        let rmse = (self.sum_sq_err / r).sqrt();
        let row = Row {
            samples,
            mean: self.sum_mean / r,
            std_error: (self.sum_se2 / r).sqrt(),
            rmse,
            rel_rmse: if self.reference == 0.0 {
                rmse
            } else {
                rmse / self.reference.abs()
            },
            nonfinite: self.nonfinite,
            zero_pdf: self.zero_pdf,
            seconds: self.seconds,
        };
        self.rows.push(row);
        self.level += 1;
        self.run = 0;
        self.sum_mean = 0.0;
        self.sum_sq_err = 0.0;
        self.sum_se2 = 0.0;
        self.nonfinite = 0;
        self.zero_pdf = 0;
        self.seconds = 0.0;
        row
    }

    /// The fitted log-log slope of RMSE against N over the finished rows.
    #[must_use]
    pub fn slope(&self) -> Option<f64> {
        let pts: Vec<(f64, f64)> = self
            .rows
            .iter()
            .map(|r| (r.samples as f64, r.rmse))
            .collect();
        log_log_slope(&pts)
    }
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
    /// Estimated milliseconds to reach a relative standard error of 1e-3,
    /// (s² / (1e-3·E)²) samples × time per sample; for a deterministic rule the measured
    /// time of the first node count (N = 2·4ᵏ) with relative error ≤ 1e-3. `None` when it
    /// cannot get there: a biased estimator whose measured bias exceeds 1e-3·E, or a rule
    /// that does not reach it within [`search_budget`] nodes (the Monte Carlo rows' work).
    pub ms_to_rel_1e3: Option<f64>,
    /// Non-finite samples seen (must be 0).
    pub nonfinite: u64,
}

/// The most nodes the "time to 1e-3" search of a deterministic rule in [`compare_one`]
/// evaluates in all: the work of the table's Monte Carlo rows, `samples` × `runs`, so that
/// the search costs what the request asked for (at most [`MAX_SAMPLES`]).
#[must_use]
pub fn search_budget(samples: u64, runs: u32) -> u64 {
    samples
        .saturating_mul(u64::from(runs.max(1)))
        .min(MAX_SAMPLES)
}

/// Runs `work` for `runs` runs of `samples` samples and measures the speed-vs-accuracy
/// figures against `reference`. A deterministic rule runs once with `samples` nodes; its
/// time to 1e-3 tries N = 2·4ᵏ nodes while the nodes tried stay within
/// [`search_budget`]`(samples, runs)`.
///
/// # Errors
/// As [`ConvergeJob::new`], for deterministic rules too: `samples: must be in 1..=2^32`,
/// `runs: must be in 1..=4096`.
pub fn compare_one(work: Work, reference: f64, samples: u64, runs: u32) -> Result<CompareRow> {
    let scale = if reference == 0.0 {
        1.0
    } else {
        reference.abs()
    };
    let target = 1e-3 * scale;
    if let Work::Deterministic(rule) = &work {
        check_counts(samples, runs)?;
        let t0 = Instant::now();
        let (value, nodes) = rule(samples);
        let secs = t0.elapsed().as_secs_f64();
        let err = value - reference;
        let ns = secs * 1e9 / nodes.max(1) as f64;
        let var = nodes as f64 * err * err;
        let mut ms = None;
        let budget = search_budget(samples, runs);
        let (mut n, mut spent) = (2_u64, 0_u64);
        while spent + n <= budget {
            let t = Instant::now();
            let (v, _) = rule(n);
            if (v - reference).abs() <= target {
                ms = Some(t.elapsed().as_secs_f64() * 1e3);
                break;
            }
            spent += n;
            n *= 4;
        }
        return Ok(CompareRow {
            mean: value,
            rmse: err.abs(),
            variance_per_sample: var,
            ns_per_sample: ns,
            efficiency: efficiency(var, ns),
            ms_to_rel_1e3: ms,
            nonfinite: 0,
        });
    }
    let mut job = ConvergeJob::new(work, reference, vec![samples], runs)?;
    job.step(u64::MAX)?;
    let row = job
        .rows()
        .first()
        .copied()
        .ok_or_else(|| Error::invalid("samples", "no samples were run"))?;
    Ok(sampled_figures(&row, runs, reference, target))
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
