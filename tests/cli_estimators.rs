//! End-to-end tests of `steradian converge`, `compare` and `estimators`: the JSON and
//! CSV contracts, determinism across thread counts, and the error contract.
#![allow(clippy::unwrap_used)]

mod common;

use common::{scenes_dir, steradian};
use serde_json::Value;
use std::collections::BTreeSet;

fn keys(v: &Value) -> BTreeSet<String> {
    v.as_object().unwrap().keys().cloned().collect()
}

fn set(k: &[&str]) -> BTreeSet<String> {
    k.iter().map(|s| (*s).to_string()).collect()
}

fn square() -> String {
    scenes_dir()
        .join("rectangle_light.toml")
        .to_string_lossy()
        .into_owned()
}

fn run_ok(args: &[&str]) -> String {
    let r = steradian(args.iter().map(std::ffi::OsStr::new));
    assert_eq!(r.code, Some(0), "{args:?}: {}", r.stderr);
    r.stdout
}

#[test]
fn estimators_lists_every_name_with_one_line() {
    let out = run_ok(&["estimators"]);
    let names: Vec<&str> = out
        .lines()
        .map(|l| l.split_whitespace().next().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "uniform-hemisphere",
            "cosine-hemisphere",
            "theta-phi",
            "theta-phi-naive",
            "area",
            "area-no-visibility",
            "solid-angle",
            "spherical-triangle-arvo",
            "projected-solid-angle",
            "mis",
            "quadrature-midpoint",
            "quadrature-gauss"
        ],
        "exact names in order"
    );
}

#[test]
fn converge_json_has_the_contract_shape_and_power_of_two_sobol_rows() {
    let s = square();
    let out = run_ok(&[
        "converge",
        &s,
        "--estimator",
        "area",
        "--points",
        "sobol",
        "--samples",
        "1000",
        "--runs",
        "4",
        "--seed",
        "3",
        "--json",
    ]);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        keys(&v),
        set(&[
            "reference",
            "estimator",
            "points",
            "levels",
            "slope",
            "rows"
        ]),
        "{v}"
    );
    assert_eq!(v["estimator"], "area", "estimator name");
    assert_eq!(v["points"], "sobol", "points name");
    assert_eq!(v["levels"], "powers of 2", "Sobol' levels are nets");
    let exact = 0.752_274_688_454_107;
    assert!(
        (v["reference"].as_f64().unwrap() - exact).abs() < 1e-14,
        "reference"
    );
    let rows = v["rows"].as_array().unwrap();
    let n: Vec<u64> = rows
        .iter()
        .map(|r| r["samples"].as_u64().unwrap())
        .collect();
    // Sobol' levels are powers of two (complete nets), the last at most --samples.
    assert_eq!(v["levels"], "powers of 2", "level rule");
    assert_eq!(
        n,
        [1, 2, 4, 8, 16, 32, 64, 128, 256, 512],
        "Sobol' N runs over the powers of two up to --samples"
    );
    for r in rows {
        assert_eq!(
            keys(r),
            set(&[
                "samples",
                "mean",
                "std_error",
                "rmse",
                "rel_rmse",
                "nonfinite",
                "seconds"
            ]),
            "{r}"
        );
        assert_eq!(r["nonfinite"], 0, "no non-finite samples");
    }
    let last = rows.last().unwrap();
    assert!(
        (last["mean"].as_f64().unwrap() - exact).abs() < 1e-3,
        "converged"
    );
    assert!(
        v["slope"].as_f64().unwrap() < -0.9,
        "sobol on area sampling is steep"
    );
}

#[test]
fn converge_csv_has_the_same_columns() {
    let s = square();
    let out = run_ok(&[
        "converge",
        &s,
        "--estimator",
        "cosine-hemisphere",
        "--samples",
        "64",
        "--runs",
        "2",
        "--csv",
    ]);
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        "samples,mean,std_error,rmse,rel_rmse,nonfinite,seconds",
        "header"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 7, "N = 1..64");
    assert!(rows.iter().all(|r| r.split(',').count() == 7), "7 columns");
}

#[test]
fn compare_json_lists_every_applicable_pair_with_the_contract_keys() {
    let s = square();
    let out = run_ok(&["compare", &s, "--samples", "512", "--runs", "2", "--json"]);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(keys(&v), set(&["reference", "rows"]), "{v}");
    let rows = v["rows"].as_array().unwrap();
    // 10 Monte Carlo estimators x 3 point sets + 2 quadrature rules on their grid.
    assert_eq!(rows.len(), 32, "every pair applies to the unit square");
    for r in rows {
        assert_eq!(
            keys(r),
            set(&[
                "estimator",
                "points",
                "mean",
                "rmse",
                "variance_per_sample",
                "ns_per_sample",
                "efficiency",
                "ms_to_rel_1e-3",
                "error_basis"
            ]),
            "{r}"
        );
        // How each row was measured follows its point set (README: compare).
        let basis = r["error_basis"].as_str().unwrap();
        let want: &[&str] = match r["points"].as_str().unwrap() {
            "grid" => &["rule"],
            "random" => &["iid", "exact"],
            _ => &["RMSE over runs", "exact"],
        };
        assert!(want.contains(&basis), "{r}");
    }
    let naive = rows
        .iter()
        .find(|r| r["estimator"] == "theta-phi-naive")
        .unwrap();
    assert!(
        naive["ms_to_rel_1e-3"].is_null(),
        "a biased estimator never gets there"
    );
    let proj = rows
        .iter()
        .find(|r| r["estimator"] == "projected-solid-angle")
        .unwrap();
    assert!(
        proj["variance_per_sample"].as_f64().unwrap() < 1e-20,
        "projected sampling has (near) zero variance"
    );
    assert_eq!(proj["error_basis"], "exact", "{proj}");
    assert!(
        proj["ms_to_rel_1e-3"].is_null() && proj["efficiency"].is_null(),
        "an exact estimator has no time to 1e-3 or efficiency to report: {proj}"
    );
    let sobol_area = rows
        .iter()
        .find(|r| r["estimator"] == "area" && r["points"] == "sobol")
        .unwrap();
    assert_eq!(sobol_area["error_basis"], "RMSE over runs", "{sobol_area}");
}

#[test]
fn compare_on_a_disk_leaves_out_the_polygon_only_estimators() {
    let s = scenes_dir().join("disk_light.toml");
    let out = run_ok(&[
        "compare",
        &s.to_string_lossy(),
        "--samples",
        "256",
        "--runs",
        "2",
        "--json",
    ]);
    let v: Value = serde_json::from_str(&out).unwrap();
    let names: BTreeSet<&str> = v["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["estimator"].as_str().unwrap())
        .collect();
    assert!(!names.contains("projected-solid-angle"), "{names:?}");
    assert!(!names.contains("spherical-triangle-arvo"), "{names:?}");
    assert!(names.contains("solid-angle"), "{names:?}");
}

#[test]
fn same_seed_gives_the_same_bytes_with_one_and_two_threads() {
    let s = scenes_dir().join("mixed.toml");
    let s = s.to_string_lossy();
    let go = |threads: &str| {
        run_ok(&[
            "converge",
            &s,
            "--estimator",
            "mis",
            "--points",
            "jittered",
            "--samples",
            "3000",
            "--runs",
            "3",
            "--seed",
            "11",
            "--threads",
            threads,
            "--no-timing",
            "--json",
        ])
    };
    assert_eq!(go("1"), go("2"), "bit-identical output");
}

#[test]
fn estimator_errors_exit_2_with_one_line_naming_the_argument() {
    let s = square();
    let disk = scenes_dir().join("disk_light.toml");
    let disk = disk.to_string_lossy();
    for (args, needle) in [
        (vec!["converge", &s, "--estimator", "nope"], "--estimator"),
        (
            vec!["converge", &s, "--estimator", "area", "--points", "halton"],
            "--points",
        ),
        (
            vec!["converge", &s, "--estimator", "area", "--samples", "0"],
            "--samples",
        ),
        (
            vec![
                "converge",
                &s,
                "--estimator",
                "area",
                "--samples",
                "1000000000000",
            ],
            "--samples",
        ),
        (
            vec!["converge", &s, "--estimator", "area", "--runs", "0"],
            "--runs",
        ),
        (
            vec![
                "converge",
                &s,
                "--estimator",
                "quadrature-gauss",
                "--points",
                "sobol",
            ],
            "--points",
        ),
        (
            vec!["converge", &disk, "--estimator", "projected-solid-angle"],
            "projected-solid-angle",
        ),
        (vec!["converge", &s], "--estimator"),
        (vec!["compare", &s, "--samples", "-5"], "--samples"),
        (vec!["compare", &s, "--threads", "0"], "--threads"),
    ] {
        let r = steradian(args.iter().map(std::ffi::OsStr::new));
        assert_eq!(r.code, Some(2), "{args:?}: exit code");
        assert!(r.stdout.is_empty(), "{args:?}: nothing on stdout");
        assert_eq!(
            r.stderr.lines().count(),
            1,
            "{args:?}: one line: {}",
            r.stderr
        );
        assert!(
            r.stderr.contains(needle),
            "{args:?}: names {needle}: {}",
            r.stderr
        );
    }
}
