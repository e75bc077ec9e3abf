//! Studies of a scene: one estimator's convergence, and every estimator side by side.
//! The CLI's `converge` / `compare` and the app's charts call exactly these.

use super::estimators::{EstimatorKind, build_quadrature, build_sample_estimator};
use super::runs::{CompareRow, ConvergeJob, PointSource, Row, Work, compare_one, levels};
use crate::error::{Error, Result};
use crate::sampling::points::{PointSet, Points};
use crate::scene::Scene;
use std::sync::atomic::{AtomicBool, Ordering};

/// The point sets, in the order `compare` runs them.
pub const POINT_SETS: [PointSet; 3] = [PointSet::Random, PointSet::Jittered, PointSet::Sobol];

/// The name printed for the nodes of a quadrature rule, which takes no point set.
pub const GRID: &str = "grid";

/// The point set named `name` (`random`, `jittered`, `sobol`).
///
/// # Errors
/// `--points: unknown point set "x" (expected random, jittered or sobol)`.
pub fn point_set(name: &str) -> Result<PointSet> {
    POINT_SETS
        .into_iter()
        .find(|p| p.name() == name)
        .ok_or_else(|| {
            Error::invalid(
                "--points",
                format!("unknown point set \"{name}\" (expected random, jittered or sobol)"),
            )
        })
}

/// One run's points: an independent 2-D point set per dimension.
struct RunPoints(Vec<Points>);

impl PointSource for RunPoints {
    fn fill(&self, dim: usize, start: u64, out: &mut [[f64; 2]]) {
        for (o, p) in out.iter_mut().zip(self.0[dim].iter_from(start)) {
            *o = p;
        }
    }
}

/// The unit of work of `kind` with `points` on `scene`; runs are seeded by
/// hash(`seed`, run) inside the point sets.
///
/// # Errors
/// [`Error::NotApplicable`] when the estimator does not apply to the scene.
pub fn work(scene: &Scene, kind: EstimatorKind, points: PointSet, seed: u64) -> Result<Work> {
    if kind.is_quadrature() {
        return build_quadrature(kind, scene);
    }
    let estimator = build_sample_estimator(kind, scene)?;
    let dims = estimator.dims();
    Ok(Work::MonteCarlo {
        estimator,
        points: Box::new(move |run, n| {
            let gens = (0..dims)
                .map(|d| points.generator(seed, u64::from(run), d as u32, n))
                .collect::<Result<Vec<_>>>()?;
            Ok(Box::new(RunPoints(gens)) as Box<dyn PointSource>)
        }),
    })
}

/// The analytic reference E of a scene (W m⁻²).
///
/// # Errors
/// As [`Scene::evaluate`].
pub fn reference(scene: &Scene) -> Result<f64> {
    Ok(scene.evaluate()?.irradiance)
}

/// What a convergence study runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Spec {
    /// The estimator.
    pub estimator: EstimatorKind,
    /// The point set (ignored by quadrature rules).
    pub points: PointSet,
    /// The largest N.
    pub samples: u64,
    /// Independent runs per N.
    pub runs: u32,
    /// The seed; run r uses hash(seed, r).
    pub seed: u64,
}

/// A convergence study as a resumable job: N doubles from the estimator's minimum to
/// `spec.samples`, `spec.runs` runs per N.
///
/// # Errors
/// Not applicable estimators, bad `samples`/`runs`, a point set that cannot hold N.
pub fn converge_job(scene: &Scene, spec: &Spec) -> Result<ConvergeJob> {
    let Spec {
        estimator: kind,
        points,
        samples,
        runs,
        seed,
    } = *spec;
    if samples < kind.min_samples() {
        return Err(Error::invalid(
            "--samples",
            format!(
                "must be >= {} for {} (got {samples})",
                kind.min_samples(),
                kind.name()
            ),
        ));
    }
    check_points(kind, points, samples)?;
    ConvergeJob::new(
        work(scene, kind, points, seed)?,
        reference(scene)?,
        levels(kind.min_samples(), samples),
        runs,
    )
}

fn check_points(kind: EstimatorKind, points: PointSet, samples: u64) -> Result<()> {
    if kind.is_quadrature() {
        return Ok(());
    }
    // Build one generator to surface a point set's own limits as an error up front.
    points
        .generator(0, 0, 0, samples)
        .map(|_| ())
        .map_err(|e| match e {
            Error::Invalid { reason, .. } => Error::invalid("--samples", reason),
            other => other,
        })
}

/// A finished convergence study.
#[derive(Debug, Clone, PartialEq)]
pub struct Convergence {
    /// The analytic reference (W m⁻²).
    pub reference: f64,
    /// The estimator's name.
    pub estimator: &'static str,
    /// The point set's name (`grid` for quadrature).
    pub points: &'static str,
    /// Fitted log-log slope of RMSE against N (`None` with fewer than two usable rows,
    /// e.g. an exact estimator whose RMSE is 0).
    pub slope: Option<f64>,
    /// One row per N.
    pub rows: Vec<Row>,
}

/// Runs a convergence study to the end, calling `progress` with each finished row.
///
/// # Errors
/// As [`converge_job`]; [`Error::Cancelled`] when `cancel` is set.
pub fn converge(
    scene: &Scene,
    spec: &Spec,
    progress: &mut dyn FnMut(&Row),
    cancel: Option<&AtomicBool>,
) -> Result<Convergence> {
    let kind = spec.estimator;
    let mut job = converge_job(scene, spec)?;
    while !job.is_done() {
        if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Err(Error::Cancelled);
        }
        for row in job.step(1 << 18)? {
            progress(&row);
        }
    }
    Ok(Convergence {
        reference: job.reference(),
        estimator: kind.name(),
        points: if kind.is_quadrature() {
            GRID
        } else {
            spec.points.name()
        },
        slope: job.slope(),
        rows: job.rows().to_vec(),
    })
}

/// One row of the comparison table.
#[derive(Debug, Clone, PartialEq)]
pub struct ComparisonRow {
    /// The estimator's name.
    pub estimator: &'static str,
    /// The point set's name (`grid` for quadrature).
    pub points: &'static str,
    /// The measured figures.
    pub figures: CompareRow,
}

/// Every (estimator, point set) pair that applies to `scene`, quadrature once with its
/// grid; estimators that do not apply are left out.
#[must_use]
pub fn applicable(scene: &Scene) -> Vec<(EstimatorKind, Option<PointSet>)> {
    let mut v = Vec::new();
    for kind in EstimatorKind::ALL {
        if kind.is_quadrature() {
            v.push((kind, None));
        } else if build_sample_estimator(kind, scene).is_ok() {
            for p in POINT_SETS {
                v.push((kind, Some(p)));
            }
        }
    }
    v
}

/// The speed-vs-accuracy table: every applicable estimator × point set, `runs` runs of
/// `samples` samples each. `progress(done, total)` is called after each row.
///
/// # Errors
/// Bad `samples`/`runs`; [`Error::Cancelled`] when `cancel` is set.
pub fn compare(
    scene: &Scene,
    samples: u64,
    runs: u32,
    seed: u64,
    progress: &mut dyn FnMut(usize, usize, &ComparisonRow),
    cancel: Option<&AtomicBool>,
) -> Result<Vec<ComparisonRow>> {
    let reference = reference(scene)?;
    let pairs = applicable(scene);
    let total = pairs.len();
    let mut rows = Vec::with_capacity(total);
    for (i, (kind, points)) in pairs.into_iter().enumerate() {
        if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Err(Error::Cancelled);
        }
        let ps = points.unwrap_or(PointSet::Random);
        check_points(kind, ps, samples)?;
        let figures = compare_one(work(scene, kind, ps, seed)?, reference, samples, runs)?;
        let row = ComparisonRow {
            estimator: kind.name(),
            points: points.map_or(GRID, PointSet::name),
            figures,
        };
        progress(i + 1, total, &row);
        rows.push(row);
    }
    Ok(rows)
}
