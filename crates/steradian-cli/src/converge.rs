//! `steradian converge`: one estimator's error as N doubles, over independent runs.

use crate::output::{Table, json, num};
use crate::study_args::{Common, csv_num};
use serde::Serialize;
use std::fmt::Write as _;
use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::study::{self, Spec};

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

#[derive(Serialize)]
struct RowJson {
    samples: u64,
    mean: f64,
    std_error: f64,
    rmse: f64,
    rel_rmse: f64,
    nonfinite: u64,
    seconds: f64,
}

#[derive(Serialize)]
struct ConvergeJson<'a> {
    reference: f64,
    estimator: &'a str,
    points: &'a str,
    slope: Option<f64>,
    rows: Vec<RowJson>,
}

/// Runs `steradian converge`.
pub fn run(args: &Args) -> Result<String, String> {
    let kind = EstimatorKind::from_name(&args.estimator).map_err(|e| e.to_string())?;
    let points = match (&args.points, kind.is_quadrature()) {
        (Some(_), true) => {
            return Err(format!(
                "--points: {} uses its own (theta, phi) grid; leave --points out",
                kind.name()
            ));
        }
        (Some(name), false) => study::point_set(name).map_err(|e| e.to_string())?,
        (None, _) => steradian::sampling::points::PointSet::Random,
    };
    let scene = args.common.prepare()?;
    let spec = Spec {
        estimator: kind,
        points,
        samples: args.samples,
        runs: args.common.runs,
        seed: args.common.seed,
    };
    let c = study::converge(&scene, &spec, &mut |_| {}, None).map_err(|e| e.to_string())?;
    let rows: Vec<RowJson> = c
        .rows
        .iter()
        .map(|r| RowJson {
            samples: r.samples,
            mean: r.mean,
            std_error: r.std_error,
            rmse: r.rmse,
            rel_rmse: r.rel_rmse,
            nonfinite: r.nonfinite,
            seconds: args.common.time(r.seconds),
        })
        .collect();
    if args.common.json {
        return json(&ConvergeJson {
            reference: c.reference,
            estimator: c.estimator,
            points: c.points,
            slope: c.slope,
            rows,
        });
    }
    if args.common.csv {
        let mut out = String::from("samples,mean,std_error,rmse,rel_rmse,nonfinite,seconds\n");
        for r in &rows {
            let _ = writeln!(
                out,
                "{},{},{},{},{},{},{}",
                r.samples,
                csv_num(Some(r.mean)),
                csv_num(Some(r.std_error)),
                csv_num(Some(r.rmse)),
                csv_num(Some(r.rel_rmse)),
                r.nonfinite,
                csv_num(Some(r.seconds)),
            );
        }
        return Ok(out);
    }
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
    for r in &rows {
        t.row([
            r.samples.to_string(),
            num(r.mean),
            num(r.std_error),
            num(r.rmse),
            num(r.rel_rmse),
            r.nonfinite.to_string(),
            format!("{:.6}", r.seconds),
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
