//! `steradian converge`: one estimator's error as N doubles, over independent runs.

use crate::budget;
use crate::output::{self, Table, num};
use crate::study_args::Common;
use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::rows::{self, ConvergeReport};
use steradian::estimate::runs::{MAX_RUNS, MAX_SAMPLES, levels};
use steradian::estimate::study::{self, Spec};
use steradian::sampling::points::PointSet;

/// Arguments of `steradian converge`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    common: Common,
    /// The estimator (see `steradian estimators`).
    #[arg(long)]
    estimator: String,
    /// Point set: random, jittered or sobol (default random; quadrature rules take none).
    #[arg(long)]
    points: Option<String>,
    /// The largest N; N doubles from 1 (or the estimator's minimum) up to it.
    #[arg(long, default_value_t = 65_536, allow_negative_numbers = true)]
    samples: u64,
}

/// The CSV header of `converge --csv` (the fields of [`rows::ConvergeRecord`]).
const CSV_HEADER: &str = "samples,mean,std_error,rmse,rel_rmse,nonfinite,seconds";

/// Samples a convergence study of `kind` with `points` to `samples` evaluates: R runs
/// at every level.
fn study_work(kind: EstimatorKind, points: PointSet, samples: u64, runs: u32) -> u64 {
    let (levels, runs) = if kind.is_quadrature() {
        (levels(kind.min_samples(), samples), 1)
    } else {
        (
            study::levels_for(points, kind.min_samples(), samples, 2),
            u64::from(runs),
        )
    };
    levels
        .iter()
        .fold(0_u64, |a, &n| a.saturating_add(n))
        .saturating_mul(runs)
}

/// Runs `steradian converge`.
pub fn run(args: &Args) -> Result<String, String> {
    let kind = EstimatorKind::from_name(&args.estimator).map_err(|e| output::study_error(&e))?;
    let points = match (&args.points, kind.is_quadrature()) {
        (Some(_), true) => {
            return Err(format!(
                "--points: {} uses its own (theta, phi) grid; leave --points out",
                kind.name()
            ));
        }
        (Some(name), false) => study::point_set(name).map_err(|e| output::study_error(&e))?,
        (None, _) => PointSet::Random,
    };
    let scene = args.common.prepare()?;
    let spec = Spec {
        estimator: kind,
        points,
        samples: args.samples,
        runs: args.common.runs,
        seed: args.common.seed,
    };
    // The estimate is made for counts the core accepts; it refuses the rest itself.
    let accepted = (kind.min_samples()..=MAX_SAMPLES).contains(&args.samples)
        && (1..=MAX_RUNS).contains(&args.common.runs);
    if accepted {
        let work = study_work(kind, points, args.samples, args.common.runs);
        budget::check(
            &scene,
            work as f64,
            &format!(
                "{} samples x {} runs (all levels)",
                args.samples, args.common.runs
            ),
            "",
        )?;
    }
    let bar = budget::bar(if accepted {
        study_work(kind, points, args.samples, args.common.runs)
    } else {
        0
    });
    let per_row = if kind.is_quadrature() {
        1
    } else {
        u64::from(args.common.runs)
    };
    let c = study::converge(
        &scene,
        &spec,
        &mut |r| bar.inc(r.samples.saturating_mul(per_row)),
        None,
    )
    .map_err(|e| output::study_error(&e));
    bar.finish_and_clear();
    let c = c?;
    let report = ConvergeReport::new(&c, |s| Some(args.common.time(s)));
    if args.common.json {
        return rows::to_json(&report)
            .map(|s| s + "\n")
            .map_err(|e| e.to_string());
    }
    if args.common.csv {
        return rows::to_csv(&report.rows, CSV_HEADER).map_err(|e| e.to_string());
    }
    let rows = &report.rows;
    let mut t = Table::new();
    t.row([
        "N",
        "mean",
        "std_error",
        "rmse",
        "rel_rmse",
        "nonfinite",
        "seconds",
    ]);
    for r in rows {
        t.row([
            r.samples.to_string(),
            num(r.mean),
            num(r.std_error),
            num(r.rmse),
            num(r.rel_rmse),
            r.nonfinite.to_string(),
            format!("{:.6}", r.seconds.unwrap_or(0.0)),
        ]);
    }
    Ok(format!(
        "estimator {}  points {}  reference E = {} W/m^2  fitted slope {}\n{}",
        c.estimator,
        c.points,
        num(c.reference),
        c.slope
            .map_or_else(|| "-".to_string(), |s| format!("{s:.3}")),
        t.render()
    ))
}
