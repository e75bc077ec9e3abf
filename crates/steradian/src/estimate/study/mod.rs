//! Studies of a scene: one estimator's convergence, and every estimator side by side.
//! The CLI's `converge` / `compare` and the app's charts call exactly these.

use super::estimators::{EstimatorKind, build_quadrature, build_sample_estimator};
use super::runs::{CompareRow, PointSource, Row, efficiency, levels, sampled_figures};
use crate::error::{Error, Result};
use crate::progressive::{ConvergeJob, Work};
use crate::sampling::points::{PointSet, Points};
use crate::scene::Scene;
use std::sync::atomic::{AtomicBool, Ordering};

mod compare;
pub use compare::{
    ComparisonRow, applicable, compare, compare_levels, compare_pairs, compare_study,
};

/// The point sets, in the order `compare` runs them.
pub const POINT_SETS: [PointSet; 3] = [PointSet::Random, PointSet::Jittered, PointSet::Sobol];

/// The name printed for the nodes of a quadrature rule, which takes no point set.
pub const GRID: &str = "grid";

/// The point set named `name` (`random`, `jittered`, `sobol`).
///
/// # Errors
/// `points: unknown point set "x" (expected random, jittered or sobol)`.
pub fn point_set(name: &str) -> Result<PointSet> {
    POINT_SETS
        .into_iter()
        .find(|p| p.name() == name)
        .ok_or_else(|| {
            Error::invalid(
                "points",
                format!("unknown point set \"{name}\" (expected random, jittered or sobol)"),
            )
        })
}

/// One run's points: an independent 2-D point set per dimension.
struct RunPoints(Vec<Points>);

impl PointSource for RunPoints {
    fn fill(&self, dim: usize, start: u64, out: &mut [[f64; 2]]) {
        self.0[dim].fill(start, out);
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
/// `spec.samples` for random points, and runs over powers of two (Sobol') or of four
/// (jittered) up to `spec.samples` ([`levels_for`]); `spec.runs` runs per N.
///
/// # Errors
/// Not applicable estimators, bad `samples`/`runs`, a point set that cannot hold N.
pub fn converge_job(scene: &Scene, spec: &Spec) -> Result<ConvergeJob> {
    converge_job_every(scene, spec, 2)
}

/// [`converge_job`] with N multiplied by `factor` from one level to the next (2: the
/// doubling of `converge`; 4: half as many levels, and the levels' total work drops from
/// about 2·N to about 4/3·N samples per run, N = `spec.samples`). For random points the
/// last level is `spec.samples` itself; Sobol' and jittered levels are powers of two
/// and of four ([`levels_for`]), the last at most `spec.samples`.
///
/// ```
/// use steradian::estimate::study::{Spec, converge_job_every, point_set};
/// use steradian::estimate::estimators::EstimatorKind;
/// let spec = Spec { estimator: EstimatorKind::Area, points: point_set("random")?,
///                   samples: 1000, runs: 2, seed: 1 };
/// let mut job = converge_job_every(&steradian::scene::Scene::unit_square(), &spec, 4)?;
/// while !job.is_done() { job.step(1 << 20)?; }
/// let n: Vec<u64> = job.rows().iter().map(|r| r.samples).collect();
/// assert_eq!(n, [1, 4, 16, 64, 256, 1000]);
/// # Ok::<(), steradian::Error>(())
/// ```
///
/// # Errors
/// As [`converge_job`]; `factor` below 2 is an error naming `factor`.
pub fn converge_job_every(scene: &Scene, spec: &Spec, factor: u64) -> Result<ConvergeJob> {
    let Spec {
        estimator: kind,
        points,
        samples,
        runs,
        seed,
    } = *spec;
    if factor < 2 {
        return Err(Error::invalid(
            "factor",
            format!("must be >= 2 (got {factor})"),
        ));
    }
    if samples < kind.min_samples() {
        return Err(Error::invalid(
            "samples",
            format!(
                "must be >= {} for {} (got {samples})",
                kind.min_samples(),
                kind.name()
            ),
        ));
    }
    check_points(kind, points, samples)?;
    let levels = if kind.is_quadrature() {
        levels_by(kind.min_samples(), samples, factor)
    } else {
        levels_for(points, kind.min_samples(), samples, factor)
    };
    ConvergeJob::new(
        work(scene, kind, points, seed)?,
        reference(scene)?,
        levels,
        runs,
    )
}

/// N from `min` up to `max`, multiplied by `factor` each time; `max` ends the list.
fn levels_by(min: u64, max: u64, factor: u64) -> Vec<u64> {
    if factor == 2 {
        return levels(min, max);
    }
    let mut v = Vec::new();
    let mut n = min.max(1);
    while n < max {
        v.push(n);
        n = n.saturating_mul(factor);
    }
    v.push(max.max(min.max(1)));
    v
}

/// The levels N of a convergence study of `points` from `min` to at most `max`, with
/// N growing by about `factor` per level, chosen so that every level is a complete
/// point set:
/// * random (and quadrature, whose grids take any N): `factor`ⁱ·min, `max` last;
/// * Sobol': powers of two (a (0, m, 2)-net only then), from the first ≥ `min`, step
///   `factor` rounded up to a power of two, then the largest power of two ≤ `max`;
/// * jittered: powers of four (squares k × k that fill every cell), step `factor`
///   rounded up to a power of four (at least 4), then the largest square ≤ `max`.
///
/// When no such level lies in [`min`, `max`] the list is `[max]`.
///
/// ```
/// use steradian::estimate::study::levels_for;
/// use steradian::sampling::points::PointSet;
/// assert_eq!(levels_for(PointSet::Sobol, 1, 1000, 2).last(), Some(&512));
/// assert_eq!(levels_for(PointSet::Sobol, 1, 1_000_000, 4).last(), Some(&(1 << 19)));
/// assert_eq!(levels_for(PointSet::Jittered, 1, 1_000_000, 4).last(), Some(&1_000_000));
/// assert_eq!(levels_for(PointSet::Jittered, 1, 1000, 2), [1, 4, 16, 64, 256, 961]);
/// assert_eq!(levels_for(PointSet::Random, 1, 1000, 4), [1, 4, 16, 64, 256, 1000]);
/// ```
#[must_use]
pub fn levels_for(points: PointSet, min: u64, max: u64, factor: u64) -> Vec<u64> {
    let geometric = |base: u64| {
        let step = factor.max(base);
        // The step rounded up to a power of `base`.
        let mut s = base;
        while s < step {
            s = s.saturating_mul(base);
        }
        let mut n = 1_u64;
        while n < min.max(1) {
            n = n.saturating_mul(base);
        }
        let mut v = Vec::new();
        while n <= max {
            v.push(n);
            match n.checked_mul(s) {
                Some(next) => n = next,
                None => break,
            }
        }
        if v.is_empty() { vec![max] } else { v }
    };
    match points {
        PointSet::Sobol => {
            let mut v = geometric(2);
            // The largest power of two ≤ max ends the list (2¹⁹ for 10⁶).
            let last_power = 1_u64 << max.max(1).ilog2();
            if v.last()
                .is_some_and(|&l| last_power > l && last_power >= min)
            {
                v.push(last_power);
            }
            v
        }
        PointSet::Jittered => {
            let mut v = geometric(4);
            // The largest square k² ≤ max ends the list (10⁶ = 1000², 2500 = 50²).
            let k = max.isqrt();
            let last_square = k * k;
            if v.last()
                .is_some_and(|&l| last_square > l && last_square >= min)
            {
                v.push(last_square);
            }
            v
        }
        PointSet::Random => levels_by(min, max, factor),
    }
}

/// The rule [`levels_for`] follows for `points`, as the `levels` field of `converge
/// --json` names it: `"doubling"` (random, factor 2), `"times <factor>"` (random,
/// other factors), `"powers of 2"` (Sobol'), `"squares"` (jittered: powers of 4, then
/// the largest square up to N).
#[must_use]
pub fn level_rule(points: PointSet, factor: u64) -> String {
    match points {
        PointSet::Sobol => "powers of 2".to_owned(),
        PointSet::Jittered => "squares".to_owned(),
        PointSet::Random if factor == 2 => "doubling".to_owned(),
        PointSet::Random => format!("times {factor}"),
    }
}

/// Whether a row's `std_error` is the spread over scrambled runs (QMC point sets with
/// at least two runs) rather than the iid standard error (see [`converge`]).
#[must_use]
pub fn spread_over_runs(points: PointSet, runs: u32) -> bool {
    points != PointSet::Random && runs >= 2
}

/// The standard error of a row's mean from the spread of its runs' estimates:
/// √(runs/(runs − 1) · (rmse² − (mean − reference)²)) / √runs, i.e. the sample standard
/// deviation of the run estimates over √runs. For randomised QMC (scrambled Sobol',
/// jittered) this is the honest error bar; the iid formula √(s²/N) ignores the
/// negative correlation of the points and overstates it (10⁶× for Sobol' on a smooth
/// integrand). `runs` must be ≥ 2.
#[must_use]
pub fn run_spread(row: &Row, reference: f64, runs: u32) -> f64 {
    let r = f64::from(runs);
    let bias = row.mean - reference;
    let var = (row.rmse - bias.abs()) * (row.rmse + bias.abs());
    (var.max(0.0) * r / (r - 1.0)).sqrt() / r.sqrt()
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
            Error::Invalid { reason, .. } => Error::invalid("samples", reason),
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
    /// The rule the levels N follow ([`level_rule`]: `"doubling"`, `"powers of 2"`,
    /// `"squares"`).
    pub levels: String,
    /// Fitted log-log slope of RMSE against N (`None` with fewer than two usable rows,
    /// e.g. an exact estimator whose RMSE is 0).
    pub slope: Option<f64>,
    /// One row per N. For random points (and quadrature) `std_error` is the iid
    /// standard error √(s²/N) (root mean square over the runs); for jittered and Sobol'
    /// points with at least two runs it is the spread of the scrambled runs' estimates,
    /// [`run_spread`].
    pub rows: Vec<Row>,
}

/// Runs a convergence study to the end, calling `progress` with each finished row
/// (as the job computes it, with the iid `std_error`); the levels follow
/// [`levels_for`].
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
    let mut rows = job.rows().to_vec();
    let qmc = !kind.is_quadrature() && spread_over_runs(spec.points, spec.runs);
    if qmc {
        for row in &mut rows {
            row.std_error = run_spread(row, job.reference(), spec.runs);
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
        levels: if kind.is_quadrature() {
            level_rule(PointSet::Random, 2)
        } else {
            level_rule(spec.points, 2)
        },
        slope: job.slope(),
        rows,
    })
}

/// The estimators named in a comma-separated `list` (e.g. `area,solid-angle`), in the
/// order given, duplicates dropped.
///
/// # Errors
/// `estimators: unknown estimator "x" (expected one of …)`, or
/// `estimators: empty list` when no name is given.
pub fn parse_estimators(list: &str) -> Result<Vec<EstimatorKind>> {
    let mut v = Vec::new();
    for name in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let kind = EstimatorKind::from_name(name).map_err(|e| match e {
            Error::Invalid { reason, .. } => Error::invalid("estimators", reason),
            other => other,
        })?;
        if !v.contains(&kind) {
            v.push(kind);
        }
    }
    if v.is_empty() {
        return Err(Error::invalid("estimators", "empty list"));
    }
    Ok(v)
}

/// The point sets named in a comma-separated `list` (`random`, `jittered`, `sobol`, and
/// [`GRID`] for the quadrature rules, written `None`), duplicates dropped.
///
/// # Errors
/// `points: unknown point set "x" (expected random, jittered, sobol or grid)`, or
/// `points: empty list`.
pub fn parse_point_sets(list: &str) -> Result<Vec<Option<PointSet>>> {
    let mut v = Vec::new();
    for name in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let p = if name == GRID {
            None
        } else {
            Some(point_set(name).map_err(|_| {
                Error::invalid(
                    "points",
                    format!(
                        "unknown point set \"{name}\" (expected random, jittered, sobol or grid)"
                    ),
                )
            })?)
        };
        if !v.contains(&p) {
            v.push(p);
        }
    }
    if v.is_empty() {
        return Err(Error::invalid("points", "empty list"));
    }
    Ok(v)
}

/// The pairs of [`applicable`] whose estimator is in `estimators` and whose point set is
/// in `points` (`None` for a filter keeps everything; quadrature's point set is `None`,
/// i.e. [`GRID`]), in [`applicable`]'s order.
#[must_use]
pub fn select(
    scene: &Scene,
    estimators: Option<&[EstimatorKind]>,
    points: Option<&[Option<PointSet>]>,
) -> Vec<(EstimatorKind, Option<PointSet>)> {
    applicable(scene)
        .into_iter()
        .filter(|(k, p)| {
            estimators.is_none_or(|e| e.contains(k)) && points.is_none_or(|ps| ps.contains(p))
        })
        .collect()
}

/// The speed-vs-accuracy figures of a convergence study's last row, with the formulas of
/// the comparison table ([`compare`]), so that a progressive study (the app's race) and
/// `compare` at the same N, runs and seed report the same mean, RMSE and variance:
///
/// * Monte Carlo: variance per sample s² = N·se² (se the row's standard error, W m⁻²);
///   ns/sample = row seconds / (N·R); efficiency = 1 / (s² × seconds per sample);
///   time to a relative standard error of 1e-3 = s² / (1e-3·|E|)² × seconds per sample
///   (ms), `None` when the measured bias |mean − E| exceeds 1e-3·|E| + 4·se/√R.
/// * A deterministic rule (`kind.is_quadrature()`): s² = N·error²; ns/sample = row
///   seconds / N; time to 1e-3 = the seconds of the first row whose |error| ≤ 1e-3·|E|
///   (ms), `None` when none does.
///
/// `reference` is E (W m⁻²; scale 1 when 0). Returns `None` when `rows` is empty.
#[must_use]
pub fn figures(kind: EstimatorKind, rows: &[Row], reference: f64, runs: u32) -> Option<CompareRow> {
    let row = *rows.last()?;
    let scale = if reference == 0.0 {
        1.0
    } else {
        reference.abs()
    };
    let target = 1e-3 * scale;
    let n = row.samples as f64;
    if kind.is_quadrature() {
        let err = row.mean - reference;
        let var = n * err * err;
        let ns = row.seconds * 1e9 / n.max(1.0);
        let ms = rows
            .iter()
            .find(|r| (r.mean - reference).abs() <= target)
            .map(|r| r.seconds * 1e3);
        return Some(CompareRow {
            mean: row.mean,
            rmse: err.abs(),
            variance_per_sample: var,
            ns_per_sample: ns,
            efficiency: efficiency(var, ns),
            ms_to_rel_1e3: ms,
            nonfinite: 0,
        });
    }
    Some(sampled_figures(&row, runs, reference, target))
}

/// Cumulative compute time of a study's rows: element i is the sum of the seconds of
/// rows 0..=i (s), the x axis of the speed-vs-accuracy chart.
#[must_use]
pub fn cumulative_seconds(rows: &[Row]) -> Vec<f64> {
    rows.iter()
        .scan(0.0, |t, r| {
            *t += r.seconds;
            Some(*t)
        })
        .collect()
}

#[cfg(test)]
mod tests;
