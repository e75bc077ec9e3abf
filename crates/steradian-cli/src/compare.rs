//! `steradian compare`: every applicable estimator × point set, speed against accuracy.

use crate::output::{Table, json, num};
use crate::study_args::{Common, csv_num};
use serde::Serialize;
use std::fmt::Write as _;
use steradian::estimate::study;

/// Arguments of `steradian compare`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    common: Common,
    /// Samples per run (quadrature: nodes).
    #[arg(long, default_value_t = 16_384, allow_negative_numbers = true)]
    samples: u64,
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

/// Runs `steradian compare`.
pub fn run(args: &Args) -> Result<String, String> {
    let scene = args.common.prepare()?;
    let reference = study::reference(&scene).map_err(|e| e.to_string())?;
    let rows = study::compare(
        &scene,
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
