//! The speed-vs-accuracy figures of a study from its rows, measured the way its point set
//! allows. [`study::figures`] takes the variance per sample from
//! each run's own standard error, √(s²/N): right for independent points, wrong for the
//! quasi-Monte Carlo sets (jittered, Sobol'), whose error falls faster than N^(−1/2) —
//! their standard error is the same as random points' while their RMSE is far smaller.
//! Here QMC figures come from the spread of the runs about the reference (the RMSE), and
//! an estimator whose every run is exact says so instead of dividing by zero.

use super::estimators::EstimatorKind;
use super::runs::{CompareRow, Row, efficiency};
use super::stats::log_log_slope;
use super::study;
use crate::math::Portable as _;
use crate::sampling::points::PointSet;

/// How a study's "variance per sample" and "ms to 1e-3" were measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorBasis {
    /// Independent points: the runs' standard error √(s²/N), variance per sample s².
    Iid,
    /// Quasi-Monte Carlo points: the RMSE over the runs; variance per sample N·RMSE², and
    /// the time to 1e-3 measured at the first N that reaches it, else extrapolated along
    /// the fitted log-log slope of RMSE against N.
    RunSpread,
    /// A deterministic rule: its error at each node count.
    Rule,
    /// Every run equals the reference to rounding (RMSE and standard error ≤ 1e-12·|E|):
    /// zero variance, nothing to race.
    Exact,
}

impl ErrorBasis {
    /// A short name for tables: `iid`, `RMSE over runs`, `rule`, `exact`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Iid => "iid",
            Self::RunSpread => "RMSE over runs",
            Self::Rule => "rule",
            Self::Exact => "exact",
        }
    }
}

/// Relative error below which a study counts as exact.
pub const EXACT_REL: f64 = 1e-12;

/// The figures of a study of `kind` with `points` (`None` for a quadrature rule) from its
/// `rows` (ascending N, `runs` runs each) against `reference`, and how they were measured.
///
/// - exact when the last row's RMSE and standard error are both ≤ [`EXACT_REL`]·|E|
///   (variance 0, efficiency and ms to 1e-3 not defined: efficiency `f64::MAX`, ms `None`);
/// - a rule, random points, or a single run of any point set (one run has no spread):
///   as [`study::figures`];
/// - jittered or Sobol' points with at least two runs: variance per sample v = N·RMSE² at the last row; ms to a
///   relative error 1e-3: the time of one run, `seconds / runs`, at the first row with
///   RMSE ≤ 1e-3·|E|, else N* = N·(1e-3·|E| / RMSE)^(1/k) samples at the last row's time
///   per sample, k the fitted slope of log RMSE against log N (`None` when k ≥ −0.05: the
///   error does not fall).
///
/// `None` without rows.
///
/// ```
/// use steradian::estimate::estimators::EstimatorKind;
/// use steradian::estimate::figures::{ErrorBasis, figures_of};
/// use steradian::estimate::runs::Row;
/// use steradian::sampling::points::PointSet;
/// // A QMC study whose RMSE falls as 1/N from 0.1 at N = 100: it reaches 1e-3 at N = 10⁴.
/// let rows: Vec<Row> = [100u64, 1_000, 10_000]
///     .iter()
///     .map(|&n| Row {
///         samples: n,
///         mean: 1.0,
///         std_error: 0.5 / (n as f64).sqrt(),
///         rmse: 10.0 / n as f64,
///         rel_rmse: 10.0 / n as f64,
///         nonfinite: 0,
///         zero_pdf: 0,
///         seconds: n as f64 * 1e-8 * 4.0,
///     })
///     .collect();
/// let (f, basis) =
///     figures_of(EstimatorKind::Area, Some(PointSet::Sobol), &rows, 1.0, 4).unwrap();
/// assert_eq!(basis, ErrorBasis::RunSpread);
/// assert!((f.ms_to_rel_1e3.unwrap() - 1e-4 * 1e3).abs() < 1e-12); // one run of 10⁴ at 10 ns
/// ```
#[must_use]
pub fn figures_of(
    kind: EstimatorKind,
    points: Option<PointSet>,
    rows: &[Row],
    reference: f64,
    runs: u32,
) -> Option<(CompareRow, ErrorBasis)> {
    let last = *rows.last()?;
    let scale = if reference == 0.0 {
        1.0
    } else {
        reference.abs()
    };
    let f = study::figures(kind, rows, reference, runs)?;
    if kind.is_quadrature() {
        return Some((f, ErrorBasis::Rule));
    }
    if last.rmse <= EXACT_REL * scale && last.std_error <= EXACT_REL * scale {
        let exact = CompareRow {
            variance_per_sample: 0.0,
            efficiency: f64::MAX,
            ms_to_rel_1e3: None,
            ..f
        };
        return Some((exact, ErrorBasis::Exact));
    }
    if !points.is_some_and(|ps| study::spread_over_runs(ps, runs)) {
        return Some((f, ErrorBasis::Iid));
    }
    let target = 1e-3 * scale;
    let n = last.samples as f64;
    let var = n * last.rmse * last.rmse;
    let runs = f64::from(runs.max(1));
    let ms = rows
        .iter()
        .find(|r| r.rmse <= target)
        .map(|r| r.seconds / runs * 1e3)
        .or_else(|| {
            let pts: Vec<(f64, f64)> = rows.iter().map(|r| (r.samples as f64, r.rmse)).collect();
            let k = log_log_slope(&pts)?;
            (k < -0.05).then(|| {
                let n_star = n * (target / last.rmse).powf_p(1.0 / k);
                n_star * f.ns_per_sample * 1e-6
            })
        });
    let qmc = CompareRow {
        variance_per_sample: var,
        efficiency: efficiency(var, f.ns_per_sample),
        ms_to_rel_1e3: ms,
        ..f
    };
    Some((qmc, ErrorBasis::RunSpread))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(n: u64, rmse: f64, se: f64, seconds: f64) -> Row {
        Row {
            samples: n,
            mean: 2.0 + rmse,
            std_error: se,
            rmse,
            rel_rmse: rmse / 2.0,
            nonfinite: 0,
            zero_pdf: 0,
            seconds,
        }
    }

    #[test]
    fn qmc_time_to_1e3_is_extrapolated_along_the_measured_slope() {
        // RMSE = 0.2·(N/100)^(−3/4) never reaches 2e-3 by N = 6400; 4 runs, 10 ns each.
        let rows: Vec<Row> = [100u64, 400, 1600, 6400]
            .iter()
            .map(|&n| {
                let rmse = 0.2 * (n as f64 / 100.0).powf_p(-0.75);
                row(n, rmse, 1.0 / (n as f64).sqrt(), 4.0 * n as f64 * 1e-8)
            })
            .collect();
        let (f, b) =
            figures_of(EstimatorKind::Area, Some(PointSet::Jittered), &rows, 2.0, 4).expect("rows");
        assert_eq!(b, ErrorBasis::RunSpread);
        // 0.2·(N*/100)^(−3/4) = 2e-3 ⇒ N* = 100·100^(4/3); 10 ns per sample.
        let n_star = 100.0 * 100f64.powf_p(4.0 / 3.0);
        let want = n_star * 10.0 * 1e-6;
        let got = f.ms_to_rel_1e3.expect("falls");
        assert!((got / want - 1.0).abs() < 1e-9, "{got} vs {want}");
        let last = rows[3];
        assert!((f.variance_per_sample - 6400.0 * last.rmse * last.rmse).abs() < 1e-15);
        // The iid figure would claim the random-point time: s² = 1 ⇒ 1/(2e-3)² samples.
        let (iid, b) =
            figures_of(EstimatorKind::Area, Some(PointSet::Random), &rows, 2.0, 4).expect("rows");
        assert_eq!(b, ErrorBasis::Iid);
        let iid_want = 1.0 / (2e-3 * 2e-3) * 10.0 * 1e-6;
        assert!((iid.ms_to_rel_1e3.expect("iid") / iid_want - 1.0).abs() < 1e-9);
    }

    #[test]
    fn qmc_time_to_1e3_is_measured_when_a_level_reaches_it() {
        let rows = [row(100, 1e-2, 0.1, 8e-6), row(400, 1e-3, 0.05, 3.2e-5)];
        let (f, _) =
            figures_of(EstimatorKind::Area, Some(PointSet::Sobol), &rows, 2.0, 4).expect("rows");
        // 1e-3 ≤ 2e-3 at N = 400: one run's time, 3.2e-5 s / 4 runs = 8 µs.
        assert!((f.ms_to_rel_1e3.expect("reached") - 8e-3).abs() < 1e-15);
    }

    #[test]
    fn an_error_that_does_not_fall_never_reaches_1e3() {
        let rows = [row(100, 0.1, 0.1, 1e-6), row(400, 0.1, 0.05, 4e-6)];
        let (f, b) =
            figures_of(EstimatorKind::Area, Some(PointSet::Sobol), &rows, 2.0, 2).expect("rows");
        assert_eq!(b, ErrorBasis::RunSpread);
        assert_eq!(f.ms_to_rel_1e3, None, "a biased QMC study never gets there");
    }

    #[test]
    fn one_run_has_no_spread_and_is_measured_as_iid() {
        let rows = [row(100, 1e-2, 0.1, 8e-6), row(400, 1e-3, 0.05, 3.2e-5)];
        let (f, b) =
            figures_of(EstimatorKind::Area, Some(PointSet::Sobol), &rows, 2.0, 1).expect("rows");
        assert_eq!(b, ErrorBasis::Iid);
        // s² = N·se² = 400·0.05² = 1 at the last row.
        assert!((f.variance_per_sample - 1.0).abs() < 1e-12);
    }

    #[test]
    fn an_exact_estimator_is_reported_as_exact_not_as_a_huge_efficiency() {
        let rows = [row(100, 1e-17, 2e-18, 1e-6)];
        let (f, b) = figures_of(
            EstimatorKind::ProjectedSolidAngle,
            Some(PointSet::Random),
            &rows,
            2.0,
            4,
        )
        .expect("rows");
        assert_eq!(b, ErrorBasis::Exact);
        assert!(
            f.variance_per_sample.to_bits() == 0.0f64.to_bits(),
            "variance {}",
            f.variance_per_sample
        );
        assert_eq!(f.ms_to_rel_1e3, None);
        assert!(figures_of(EstimatorKind::Area, None, &[], 1.0, 1).is_none());
    }
}
