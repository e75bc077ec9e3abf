//! `steradian compare`: every applicable estimator × point set, speed against accuracy.

use crate::budget;
use crate::output::{self, Table, num};
use crate::study_args::Common;
use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::figures::ErrorBasis;
use steradian::estimate::rows::{self, CompareRecord, CompareReport};
use steradian::estimate::study;
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

/// The CSV header of `compare --csv` (the fields of [`CompareRecord`]).
const CSV_HEADER: &str = "estimator,points,mean,rmse,variance_per_sample,ns_per_sample,efficiency,ms_to_rel_1e-3,\
     error_basis";

/// Arguments of `steradian compare`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    common: Common,
    /// Samples per run (quadrature: nodes).
    #[arg(long, default_value_t = 16_384, allow_negative_numbers = true)]
    samples: u64,
    /// Only these estimators (comma-separated names, see `steradian estimators`).
    #[arg(long, value_name = "NAME,...")]
    estimators: Option<String>,
    /// Only these point sets (comma-separated: random, jittered, sobol, grid).
    #[arg(long, value_name = "SET,...")]
    points: Option<String>,
}

/// The Monte Carlo estimators of the `--estimators` filter (all by default) that refuse
/// `scene`, with the core's reason: `projected-solid-angle (emitter[0].projected-solid-angle: a disk is not a polygon)`.
fn refusals(scene: &Scene, estimators: Option<&[EstimatorKind]>) -> Vec<String> {
    EstimatorKind::ALL
        .into_iter()
        .filter(|k| !k.is_quadrature() && estimators.is_none_or(|e| e.contains(k)))
        .filter_map(|k| {
            let e = study::work(scene, k, PointSet::Random, 0).err()?;
            Some(format!("{} ({})", k.name(), output::study_error(&e)))
        })
        .collect()
}

/// The (estimator, point set) pairs `--estimators` and `--points` keep (all by default),
/// with one note on stderr for each estimator the scene makes inapplicable.
fn pairs(args: &Args, scene: &Scene) -> Result<Vec<(EstimatorKind, Option<PointSet>)>, String> {
    let estimators = args
        .estimators
        .as_deref()
        .map(study::parse_estimators)
        .transpose()
        .map_err(|e| output::study_error(&e))?;
    let points = args
        .points
        .as_deref()
        .map(study::parse_point_sets)
        .transpose()
        .map_err(|e| output::study_error(&e))?;
    let pairs = study::select(scene, estimators.as_deref(), points.as_deref());
    let refused = refusals(scene, estimators.as_deref());
    if pairs.is_empty() {
        let option = if args.points.is_some() {
            "--points"
        } else {
            "--estimators"
        };
        let why = if refused.is_empty() {
            String::new()
        } else {
            format!(" ({})", refused.join("; "))
        };
        return Err(format!(
            "{option}: no applicable estimator and point set left by the filters{why}"
        ));
    }
    for reason in &refused {
        output::note(&format!("compare leaves out {reason}"));
    }
    Ok(pairs)
}

/// Samples the pair evaluates: R runs of every level of [`study::compare_levels`] for
/// Monte Carlo, each level's nodes once for a quadrature rule.
fn pair_work(kind: EstimatorKind, points: Option<PointSet>, samples: u64, runs: u32) -> u64 {
    let per_run = study::compare_levels(kind, points, samples)
        .iter()
        .fold(0_u64, |a, &n| a.saturating_add(n));
    if kind.is_quadrature() {
        per_run
    } else {
        per_run.saturating_mul(u64::from(runs))
    }
}

/// Runs `steradian compare`.
pub fn run(args: &Args) -> Result<String, String> {
    budget::check_counts(args.samples, args.common.runs)?;
    let scene = args.common.prepare()?;
    let reference = study::reference(&scene).map_err(|e| output::study_error(&e))?;
    let pairs = pairs(args, &scene)?;
    let runs = args.common.runs;
    let work: Vec<u64> = pairs
        .iter()
        .map(|(k, p)| pair_work(*k, *p, args.samples, runs))
        .collect();
    let total = work.iter().fold(0_u64, |a, &w| a.saturating_add(w));
    budget::check(
        &scene,
        work.iter().map(|&w| w as f64).sum(),
        &format!(
            "{} rows of {} samples x {runs} runs",
            pairs.len(),
            args.samples
        ),
        ", or keep fewer rows with --estimators and --points",
    )?;
    let bar = budget::bar(total);
    let rows = study::compare_pairs(
        &scene,
        pairs,
        args.samples,
        runs,
        args.common.seed,
        &mut |done, _, _| bar.inc(work.get(done - 1).copied().unwrap_or(0)),
        None,
    )
    .map_err(|e| output::study_error(&e));
    bar.finish_and_clear();
    let rows = rows?;
    let t = |x: f64| args.common.time(x);
    let out: Vec<CompareRecord> = rows.iter().map(|r| CompareRecord::new(r, t)).collect();
    if args.common.json {
        let report = CompareReport {
            reference,
            rows: out,
        };
        return rows::to_json(&report)
            .map(|s| s + "\n")
            .map_err(|e| e.to_string());
    }
    if args.common.csv {
        return rows::to_csv(&out, CSV_HEADER).map_err(|e| e.to_string());
    }
    let mut table = Table::new();
    table.row([
        "estimator",
        "points",
        "mean",
        "rmse",
        "var/sample",
        "ns/sample",
        "efficiency",
        "ms to 1e-3",
        "measured as",
    ]);
    for r in &out {
        table.row([
            r.estimator.to_string(),
            r.points.to_string(),
            num(r.mean),
            format!("{:.3e}", r.rmse),
            format!("{:.3e}", r.variance_per_sample),
            format!("{:.1}", r.ns_per_sample),
            r.efficiency
                .map_or_else(|| "-".to_string(), |e| format!("{e:.3e}")),
            r.ms_to_rel_1e3.map_or_else(
                || {
                    if r.error_basis == ErrorBasis::Exact.name() {
                        "exact".to_string()
                    } else {
                        "never".to_string()
                    }
                },
                |m| format!("{m:.4}"),
            ),
            r.error_basis.to_string(),
        ]);
    }
    Ok(format!(
        "reference E = {} W/m^2\n{}",
        num(reference),
        table.render()
    ))
}
