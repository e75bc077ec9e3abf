//! Studies of a scene: one estimator's convergence, and every estimator side by side.
//! The CLI's `converge` / `compare` and the app's charts call exactly these.

use super::estimators::{EstimatorKind, build_quadrature, build_sample_estimator};
use super::runs::{
    CompareRow, ConvergeJob, PointSource, Row, Work, compare_one, efficiency, levels,
    sampled_figures,
};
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
    converge_job_every(scene, spec, 2)
}

/// [`converge_job`] with N multiplied by `factor` from one level to the next (2: the
/// doubling of `converge`; 4: half as many levels, and the levels' total work drops from
/// about 2·N to about 4/3·N samples per run, N = `spec.samples`). The last level is
/// `spec.samples` itself.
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
        levels_by(kind.min_samples(), samples, factor),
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
    compare_pairs(
        scene,
        applicable(scene),
        samples,
        runs,
        seed,
        progress,
        cancel,
    )
}

/// The speed-vs-accuracy table of the given (estimator, point set) pairs (as listed by
/// [`applicable`] or [`select`]), in their order; [`compare`] runs every applicable pair.
///
/// # Errors
/// As [`compare`].
pub fn compare_pairs(
    scene: &Scene,
    pairs: Vec<(EstimatorKind, Option<PointSet>)>,
    samples: u64,
    runs: u32,
    seed: u64,
    progress: &mut dyn FnMut(usize, usize, &ComparisonRow),
    cancel: Option<&AtomicBool>,
) -> Result<Vec<ComparisonRow>> {
    let reference = reference(scene)?;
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

/// The estimators named in a comma-separated `list` (e.g. `area,solid-angle`), in the
/// order given, duplicates dropped.
///
/// # Errors
/// `--estimators: unknown estimator "x" (expected one of …)`, or
/// `--estimators: empty list` when no name is given.
pub fn parse_estimators(list: &str) -> Result<Vec<EstimatorKind>> {
    let mut v = Vec::new();
    for name in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let kind = EstimatorKind::from_name(name).map_err(|e| match e {
            Error::Invalid { reason, .. } => Error::invalid("--estimators", reason),
            other => other,
        })?;
        if !v.contains(&kind) {
            v.push(kind);
        }
    }
    if v.is_empty() {
        return Err(Error::invalid("--estimators", "empty list"));
    }
    Ok(v)
}

/// The point sets named in a comma-separated `list` (`random`, `jittered`, `sobol`, and
/// [`GRID`] for the quadrature rules, written `None`), duplicates dropped.
///
/// # Errors
/// `--points: unknown point set "x" (expected random, jittered, sobol or grid)`, or
/// `--points: empty list`.
pub fn parse_point_sets(list: &str) -> Result<Vec<Option<PointSet>>> {
    let mut v = Vec::new();
    for name in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let p = if name == GRID {
            None
        } else {
            Some(point_set(name).map_err(|_| {
                Error::invalid(
                    "--points",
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
        return Err(Error::invalid("--points", "empty list"));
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
mod tests {
    use super::*;

    fn square() -> Scene {
        Scene::from_toml_str(include_str!(
            "../../../../assets/scenes/rectangle_light.toml"
        ))
        .expect("the preset parses")
    }

    #[test]
    fn figures_of_a_convergence_study_equal_compare_at_the_same_n_runs_and_seed() {
        let scene = square();
        let reference = reference(&scene).expect("exact E");
        // Exact E of the unit square at height 1 (Lambert's polygon formula, independent of the estimators).
        assert!(
            (reference - 0.752_274_688_454_107).abs() < 1e-12,
            "reference {reference}"
        );
        for (kind, points) in [
            (EstimatorKind::Area, PointSet::Sobol),
            (EstimatorKind::CosineHemisphere, PointSet::Random),
            (EstimatorKind::SolidAngle, PointSet::Jittered),
        ] {
            let spec = Spec {
                estimator: kind,
                points,
                samples: 4096,
                runs: 4,
                seed: 7,
            };
            let mut job = converge_job(&scene, &spec).expect("a job");
            job.step(u64::MAX).expect("runs");
            let f = figures(kind, job.rows(), reference, 4).expect("rows");
            let c = compare_one(
                work(&scene, kind, points, 7).expect("work"),
                reference,
                4096,
                4,
            )
            .expect("compare");
            assert_eq!(f.mean.to_bits(), c.mean.to_bits(), "{kind:?} mean");
            assert_eq!(f.rmse.to_bits(), c.rmse.to_bits(), "{kind:?} rmse");
            assert_eq!(
                f.variance_per_sample.to_bits(),
                c.variance_per_sample.to_bits(),
                "{kind:?} variance"
            );
            assert_eq!(
                f.ms_to_rel_1e3.is_some(),
                c.ms_to_rel_1e3.is_some(),
                "{kind:?} reaches 1e-3"
            );
        }
    }

    #[test]
    fn figures_follow_the_documented_formulas() {
        let row = Row {
            samples: 100,
            mean: 1.0,
            std_error: 0.1,
            rmse: 0.05,
            rel_rmse: 0.05,
            nonfinite: 0,
            zero_pdf: 0,
            seconds: 4e-6,
        };
        let f = figures(EstimatorKind::Area, &[row], 1.0, 4).expect("a row");
        // s² = N se² = 100 × 0.01 = 1; 4 µs over 400 samples = 10 ns; 1 / (1 × 1e-8) = 1e8;
        // (1 / 1e-6) samples × 10 ns = 10 ms.
        assert!((f.variance_per_sample - 1.0).abs() < 1e-12, "{f:?}");
        assert!((f.ns_per_sample - 10.0).abs() < 1e-9, "{f:?}");
        assert!((f.efficiency / 1e8 - 1.0).abs() < 1e-9, "{f:?}");
        assert!(
            f.ms_to_rel_1e3.is_some_and(|m| (m - 10.0).abs() < 1e-9),
            "{f:?}"
        );
        let biased = Row { mean: 1.5, ..row };
        let f = figures(EstimatorKind::Area, &[biased], 1.0, 4).expect("a row");
        assert_eq!(f.ms_to_rel_1e3, None, "bias 0.5 > 1e-3 + 4·0.1/√4");
        assert_eq!(figures(EstimatorKind::Area, &[], 1.0, 4), None, "no rows");
        let q = Row {
            mean: 1.0005,
            seconds: 0.002,
            ..row
        };
        let f = figures(EstimatorKind::QuadratureGauss, &[row, q], 1.0, 4).expect("rows");
        assert!((f.rmse - 5e-4).abs() < 1e-12, "quadrature error {f:?}");
        assert!(
            f.ms_to_rel_1e3.is_some_and(|m| (m - 0.004).abs() < 1e-12),
            "the first row within 1e-3: {f:?}"
        );
        assert_eq!(
            cumulative_seconds(&[row, q]),
            vec![4e-6, 4e-6 + 0.002],
            "running sum"
        );
    }

    #[test]
    fn filters_parse_and_select_exactly_the_named_pairs() {
        let scene = square();
        let e = parse_estimators("area, solid-angle,area").expect("names");
        assert_eq!(
            e,
            vec![EstimatorKind::Area, EstimatorKind::SolidAngle],
            "order kept, duplicates dropped"
        );
        let p = parse_point_sets("sobol,grid").expect("names");
        assert_eq!(p, vec![Some(PointSet::Sobol), None], "grid is None");
        let pairs = select(&scene, Some(&e), Some(&p));
        assert_eq!(
            pairs,
            vec![
                (EstimatorKind::Area, Some(PointSet::Sobol)),
                (EstimatorKind::SolidAngle, Some(PointSet::Sobol)),
            ],
            "exactly the named pairs"
        );
        assert_eq!(select(&scene, None, None), applicable(&scene), "no filter");
        let err = parse_estimators("area,nope").expect_err("unknown");
        assert_eq!(err.field(), "--estimators", "names the option: {err}");
        let err = parse_point_sets("halton").expect_err("unknown");
        assert_eq!(err.field(), "--points", "names the option: {err}");
        assert!(parse_estimators(" , ").is_err(), "empty list");
    }
}
