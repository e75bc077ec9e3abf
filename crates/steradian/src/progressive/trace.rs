//! Per-sample traces of a Monte Carlo run, for showing the samples as they are taken.
//!
//! A [`Tracer`] is one run (seed, run 0, N samples) of an estimator: sample i draws
//! point i of the same point sets the estimator engine uses ([`crate::estimate::study::work`]),
//! and its [`SampleTrace::contribution`] is the very value the engine averages. A
//! [`RunningEstimate`] accumulates those contributions in the engine's chunk order, so
//! that after N samples its mean and standard error are bit for bit the engine's
//! estimate at N ([`crate::estimate::study::converge_job`] with one run). For `random` and
//! `sobol` points the first k samples of a run of N are the samples of a run of k; for
//! `jittered` points the strata depend on N, so a prefix is not a run of its own.

use crate::error::{Error, Result};
use crate::estimate::engine::CHUNK;
use crate::estimate::estimators::{
    EstimatorKind, SampleTrace, TraceEstimator, build_trace_estimator,
};
use crate::estimate::stats::{BlockSums, Welford};
use crate::sampling::points::{PointSet, Points};
use crate::scene::Scene;

/// One run of an estimator, sample by sample.
pub struct Tracer {
    estimator: Box<dyn TraceEstimator>,
    points: Vec<Points>,
    n: u64,
}

impl std::fmt::Debug for Tracer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Tracer")
            .field("dims", &self.points.len())
            .field("n", &self.n)
            .finish_non_exhaustive()
    }
}

impl Tracer {
    /// Run `run` of `n` samples of estimator `kind` with point set `points` seeded by
    /// `seed` (the points of [`crate::estimate::study::work`] for the same arguments).
    ///
    /// # Errors
    /// As [`build_trace_estimator`]; a point set that cannot hold `n` points
    /// (`n: must be > 0`, `n: at most 2^30 for jittered`, …).
    pub fn new(
        scene: &Scene,
        kind: EstimatorKind,
        points: PointSet,
        seed: u64,
        run: u32,
        n: u64,
    ) -> Result<Self> {
        if n == 0 {
            return Err(Error::invalid("n", "must be > 0"));
        }
        let estimator = build_trace_estimator(kind, scene)?;
        let dims = estimator.dims();
        let points = (0..dims)
            .map(|d| points.generator(seed, u64::from(run), d as u32, n))
            .collect::<Result<Vec<_>>>()?;
        Ok(Self {
            estimator,
            points,
            n,
        })
    }

    /// The number of samples N of the run.
    #[must_use]
    pub fn len(&self) -> u64 {
        self.n
    }

    /// Always false (N ≥ 1).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Sample `index` (taken modulo N) of the run.
    #[must_use]
    pub fn sample(&self, index: u64) -> SampleTrace {
        let u: Vec<[f64; 2]> = self.points.iter().map(|p| p.point(index)).collect();
        self.estimator.trace(&u)
    }

    /// Samples `start..end` of the run (`end` clipped to N), generated sequentially.
    #[must_use]
    pub fn samples(&self, start: u64, end: u64) -> Vec<SampleTrace> {
        let end = end.min(self.n);
        if start >= end {
            return Vec::new();
        }
        let len = (end - start) as usize;
        let cols: Vec<Vec<[f64; 2]>> = self
            .points
            .iter()
            .map(|p| p.iter_from(start).take(len).collect())
            .collect();
        (0..len)
            .map(|k| {
                let u: Vec<[f64; 2]> = cols.iter().map(|c| c[k]).collect();
                self.estimator.trace(&u)
            })
            .collect()
    }
}

/// The running estimate of a run: the contributions of samples 0, 1, … accumulated in
/// the engine's order (one [`BlockSums`] per chunk of [`CHUNK`] samples, merged in
/// index order), and the number of samples whose first direction met an emitter.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RunningEstimate {
    full: Welford,
    chunk: BlockSums,
    count: u64,
    hits: u64,
}

impl RunningEstimate {
    /// An empty estimate.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds the next sample of the run.
    pub fn push(&mut self, sample: &SampleTrace) {
        match sample.contribution {
            Some(x) => self.chunk.push(x),
            None => self.chunk.push_zero_pdf(),
        }
        if sample.parts.first().is_some_and(|p| p.hit.is_some()) {
            self.hits += 1;
        }
        self.count += 1;
        if self.count.is_multiple_of(CHUNK) {
            self.full.merge(&self.chunk.finish());
            self.chunk = BlockSums::new();
        }
    }

    /// The number of samples taken k.
    #[must_use]
    pub fn count(&self) -> u64 {
        self.count
    }

    /// The statistics of the k samples taken (mean = the estimate of E in W m⁻²,
    /// `std_error` = √(s²/k)), exactly as the engine accumulates them.
    #[must_use]
    pub fn stats(&self) -> Welford {
        let mut w = self.full;
        w.merge(&self.chunk.finish());
        w
    }

    /// The estimate of E after k samples (0 before the first), W m⁻².
    #[must_use]
    pub fn mean(&self) -> f64 {
        self.stats().mean()
    }

    /// The standard error √(s²/k) of the estimate, W m⁻².
    #[must_use]
    pub fn std_error(&self) -> f64 {
        self.stats().std_error()
    }

    /// Samples whose first direction met an emitter's shape.
    #[must_use]
    pub fn hits(&self) -> u64 {
        self.hits
    }

    /// hits / k, in [0, 1]; `None` before the first sample.
    #[must_use]
    pub fn hit_rate(&self) -> Option<f64> {
        (self.count > 0).then(|| self.hits as f64 / self.count as f64)
    }
}

impl RunningEstimate {
    /// The relative error (estimate − E) / |E| of the estimate against a reference E
    /// (the absolute error estimate − E when E = 0); dimensionless.
    #[must_use]
    pub fn relative_error(&self, reference: f64) -> f64 {
        let err = self.mean() - reference;
        if reference == 0.0 {
            err
        } else {
            err / reference.abs()
        }
    }
}
