//! The speed-vs-accuracy table (a part of [`super`]): every applicable estimator × point
//! set at one N, each row measured along [`compare_levels`] by [`figures_of`], the
//! function the estimator race uses.

use super::{GRID, POINT_SETS, check_points, levels_by, levels_for, reference, work};
use crate::error::{Error, Result};
use crate::estimate::estimators::{EstimatorKind, build_sample_estimator};
use crate::estimate::figures::{ErrorBasis, figures_of};
use crate::estimate::runs::{CompareRow, check_counts};
use crate::progressive::ConvergeJob;
use crate::sampling::points::PointSet;
use crate::scene::Scene;
use std::sync::atomic::{AtomicBool, Ordering};

/// One row of the comparison table.
#[derive(Debug, Clone, PartialEq)]
pub struct ComparisonRow {
    /// The estimator's name.
    pub estimator: &'static str,
    /// The point set's name (`grid` for quadrature).
    pub points: &'static str,
    /// The measured figures.
    pub figures: CompareRow,
    /// How the variance and the time to 1e-3 were measured.
    pub basis: ErrorBasis,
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
/// [`applicable`] or [`select`](super::select)), in their order; [`compare`] runs every
/// applicable pair. Each row is [`compare_study`]'s, against one reference.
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
        let (figures, basis) = compare_row(scene, reference, (kind, points), samples, runs, seed)?;
        let row = ComparisonRow {
            estimator: kind.name(),
            points: points.map_or(GRID, PointSet::name),
            figures,
            basis,
        };
        progress(i + 1, total, &row);
        rows.push(row);
    }
    Ok(rows)
}

/// The sample counts `compare` runs for one row of N = `samples`, the same ladder as the
/// estimator race's studies (factor 4), so that both measure "time to 1e-3" alike:
/// * a quadrature rule: 2, 8, 32, … = 2·4ᵏ nodes, then N (the rule is evaluated once
///   per level; the time to 1e-3 is the time of the first level within 1e-3);
/// * jittered or Sobol' points: the levels of [`levels_for`] (powers of 4 and 2 that
///   are complete point sets), then N itself when it is not the last of them (the time
///   to 1e-3 comes from the RMSE over the runs along these levels, [`figures_of`]);
/// * random points: N only (independent samples: the variance of one level is enough).
///
/// Every level is at most N, so a row costs at most about 4/3·N nodes (quadrature) or
/// 4/3·N + N samples per run (jittered and Sobol': the powers of 4 below N, then N).
///
/// ```
/// use steradian::estimate::{estimators::EstimatorKind, study::compare_levels};
/// use steradian::sampling::points::PointSet;
/// let q = EstimatorKind::QuadratureMidpoint;
/// assert_eq!(compare_levels(q, None, 100), [2, 8, 32, 100]);
/// let a = EstimatorKind::Area;
/// assert_eq!(compare_levels(a, Some(PointSet::Random), 100), [100]);
/// assert_eq!(compare_levels(a, Some(PointSet::Jittered), 100), [1, 4, 16, 64, 100]);
/// assert_eq!(compare_levels(a, Some(PointSet::Sobol), 64), [1, 4, 16, 64]);
/// ```
#[must_use]
pub fn compare_levels(kind: EstimatorKind, points: Option<PointSet>, samples: u64) -> Vec<u64> {
    if kind.is_quadrature() {
        return levels_by(kind.min_samples(), samples, 4);
    }
    match points {
        Some(ps @ (PointSet::Jittered | PointSet::Sobol)) => {
            let mut v = levels_for(ps, kind.min_samples(), samples, 4);
            if v.last().is_some_and(|&l| l < samples) {
                v.push(samples);
            }
            v
        }
        _ => vec![samples.max(1)],
    }
}

/// One row of the comparison table: the study of `kind` with `points` (`None`: a
/// quadrature rule's grid, or random points) over [`compare_levels`]`(samples)`, `runs`
/// runs per level, and its figures at N = `samples` by [`figures_of`] — the function the
/// estimator race uses on its own studies.
///
/// # Errors
/// Not applicable estimators, `samples: must be in 1..=2^32`, `runs: must be in
/// 1..=4096`, a point set that cannot hold N.
pub fn compare_study(
    scene: &Scene,
    kind: EstimatorKind,
    points: Option<PointSet>,
    samples: u64,
    runs: u32,
    seed: u64,
) -> Result<(CompareRow, ErrorBasis)> {
    check_counts(samples, runs)?;
    let reference = reference(scene)?;
    compare_row(scene, reference, (kind, points), samples, runs, seed)
}

/// [`compare_study`] against a reference computed once for the whole table.
fn compare_row(
    scene: &Scene,
    reference: f64,
    (kind, points): (EstimatorKind, Option<PointSet>),
    samples: u64,
    runs: u32,
    seed: u64,
) -> Result<(CompareRow, ErrorBasis)> {
    check_counts(samples, runs)?;
    let ps = points.unwrap_or(PointSet::Random);
    check_points(kind, ps, samples)?;
    let levels = compare_levels(kind, points, samples);
    let mut job = ConvergeJob::new(work(scene, kind, ps, seed)?, reference, levels, runs)?;
    job.step(u64::MAX)?;
    figures_of(kind, Some(ps), job.rows(), reference, runs)
        .ok_or_else(|| Error::invalid("samples", "no samples were run"))
}
