//! A convergence study as a resumable job ([`ConvergeJob`]): R runs of an estimator at
//! each of a list of sample counts, computed a bounded amount at a time
//! ([`ConvergeJob::step`]) so that a front end can draw between calls. The CLI's
//! `converge` and `compare` run the same jobs to the end in one call
//! ([`crate::estimate::study::converge`], [`crate::estimate::study::compare_study`]).

use crate::error::{Error, Result};
use crate::estimate::engine::CHUNK;
use crate::estimate::runs::{
    MAX_SAMPLES, PointSource, Row, SampleEstimator, check_counts, run_range,
};
use crate::estimate::stats::{Welford, log_log_slope};
use web_time::Instant;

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
