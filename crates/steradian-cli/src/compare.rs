//! `steradian compare`: every applicable estimator × point set, speed against accuracy.

use crate::output::{Table, json, num};
use crate::study_args::{Common, csv_num};
use serde::Serialize;
use std::fmt::Write as _;
use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::study;
use steradian::sampling::points::PointSet;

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

#[derive(Serialize)]
struct RowJson<'a> {
    estimator: &'a str,
    points: &'a str,
    mean: f64,
    rmse: f64,
    variance_per_sample: f64,
    ns_per_sample: f64,
    efficiency: f64,
    #[serde(rename = "ms_to_rel_1e-3")]
    ms_to_rel_1e3: Option<f64>,
}

#[derive(Serialize)]
struct CompareJson<'a> {
    reference: f64,
    rows: Vec<RowJson<'a>>,
}

/// The (estimator, point set) pairs `--estimators` and `--points` keep (all by default).
fn pairs(
    args: &Args,
    scene: &steradian::scene::Scene,
) -> Result<Vec<(EstimatorKind, Option<PointSet>)>, String> {
    let estimators = args
        .estimators
        .as_deref()
        .map(study::parse_estimators)
        .transpose()
        .map_err(|e| e.to_string())?;
    let points = args
        .points
        .as_deref()
        .map(study::parse_point_sets)
        .transpose()
        .map_err(|e| e.to_string())?;
    let pairs = study::select(scene, estimators.as_deref(), points.as_deref());
    if pairs.is_empty() {
        let option = if args.points.is_some() {
            "--points"
        } else {
            "--estimators"
        };
        return Err(format!(
            "{option}: no applicable estimator and point set left by the filters"
        ));
    }
    Ok(pairs)
}

/// Runs `steradian compare`.
pub fn run(args: &Args) -> Result<String, String> {
    let scene = args.common.prepare()?;
    let reference = study::reference(&scene).map_err(|e| e.to_string())?;
    let pairs = pairs(args, &scene)?;
    let rows = study::compare_pairs(
        &scene,
        pairs,
        args.samples,
        args.common.runs,
        args.common.seed,
        &mut |_, _, _| {},
        None,
    )
    .map_err(|e| e.to_string())?;
    let t = |x: f64| args.common.time(x);
    let out: Vec<RowJson> = rows
        .iter()
        .map(|r| {
            let f = &r.figures;
            RowJson {
                estimator: r.estimator,
                points: r.points,
                mean: f.mean,
                rmse: f.rmse,
                variance_per_sample: f.variance_per_sample,
                ns_per_sample: t(f.ns_per_sample),
                efficiency: t(f.efficiency),
                ms_to_rel_1e3: f.ms_to_rel_1e3.map(t),
            }
        })
        .collect();
    if args.common.json {
        return json(&CompareJson {
            reference,
            rows: out,
        });
    }
    if args.common.csv {
        let mut s = String::from(
            "estimator,points,mean,rmse,variance_per_sample,ns_per_sample,efficiency,ms_to_rel_1e-3\n",
        );
        for r in &out {
            let _ = writeln!(
                s,
                "{},{},{},{},{},{},{},{}",
                r.estimator,
                r.points,
                csv_num(Some(r.mean)),
                csv_num(Some(r.rmse)),
                csv_num(Some(r.variance_per_sample)),
                csv_num(Some(r.ns_per_sample)),
                csv_num(Some(r.efficiency)),
                csv_num(r.ms_to_rel_1e3),
            );
        }
        return Ok(s);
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
    ]);
    for r in &out {
        table.row([
            r.estimator.to_string(),
            r.points.to_string(),
            num(r.mean),
            format!("{:.3e}", r.rmse),
            format!("{:.3e}", r.variance_per_sample),
            format!("{:.1}", r.ns_per_sample),
            format!("{:.3e}", r.efficiency),
            r.ms_to_rel_1e3
                .map_or_else(|| "never".to_string(), |m| format!("{m:.4}")),
        ]);
    }
    Ok(format!(
        "reference E = {} W/m^2\n{}",
        num(reference),
        table.render()
    ))
}
