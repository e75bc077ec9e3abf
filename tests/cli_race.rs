//! End-to-end tests of `steradian compare --estimators … --points …`: the filters keep
//! exactly the named pairs with the same numbers as the unfiltered table, and unknown
//! names fail with exit code 2 and one line naming the option.
#![allow(clippy::unwrap_used)]

mod common;

use common::{scenes_dir, steradian};
use serde_json::Value;

fn square() -> String {
    scenes_dir()
        .join("rectangle_light.toml")
        .to_string_lossy()
        .into_owned()
}

fn compare(extra: &[&str]) -> Value {
    let s = square();
    let mut args = vec![
        "compare",
        s.as_str(),
        "--samples",
        "1024",
        "--runs",
        "2",
        "--seed",
        "5",
        "--no-timing",
        "--json",
    ];
    args.extend_from_slice(extra);
    let r = steradian(&args);
    assert_eq!(r.code, Some(0), "{args:?}: {}", r.stderr);
    serde_json::from_str(&r.stdout).unwrap()
}

fn pairs(v: &Value) -> Vec<(String, String)> {
    v["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            (
                r["estimator"].as_str().unwrap().to_string(),
                r["points"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn filters_select_exactly_the_named_pairs_with_unchanged_numbers() {
    let all = compare(&[]);
    let some = compare(&[
        "--estimators",
        "solid-angle,area,quadrature-gauss",
        "--points",
        "sobol,random,grid",
    ]);
    let want: Vec<(String, String)> = [
        ("area", "random"),
        ("area", "sobol"),
        ("solid-angle", "random"),
        ("solid-angle", "sobol"),
        ("quadrature-gauss", "grid"),
    ]
    .iter()
    .map(|(a, b)| ((*a).to_string(), (*b).to_string()))
    .collect();
    assert_eq!(pairs(&some), want, "the named pairs, in the table's order");
    for row in some["rows"].as_array().unwrap() {
        let same = all["rows"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["estimator"] == row["estimator"] && r["points"] == row["points"])
            .unwrap();
        assert_eq!(row, same, "filtering does not change a row");
    }
    assert_eq!(some["reference"], all["reference"], "same reference");
    let only_points = compare(&["--points", "jittered"]);
    assert!(
        pairs(&only_points).iter().all(|(_, p)| p == "jittered"),
        "{only_points}"
    );
    assert_eq!(
        pairs(&only_points).len(),
        pairs(&all).iter().filter(|(_, p)| p == "jittered").count(),
        "every estimator with jittered points"
    );
}

#[test]
fn default_output_is_unchanged_by_the_new_options() {
    let all = compare(&[]);
    let everything = compare(&[
        "--points",
        "random,jittered,sobol,grid",
        "--estimators",
        "uniform-hemisphere,cosine-hemisphere,theta-phi,theta-phi-naive,area,area-no-visibility,\
         solid-angle,spherical-triangle-arvo,projected-solid-angle,mis,quadrature-midpoint,\
         quadrature-gauss",
    ]);
    assert_eq!(all, everything, "naming everything is the default");
}

#[test]
fn unknown_names_fail_with_one_line_naming_the_option() {
    let s = square();
    for (args, option, name) in [
        (
            vec!["--estimators", "area,fastest"],
            "--estimators",
            "fastest",
        ),
        (vec!["--points", "sobol,halton"], "--points", "halton"),
        (vec!["--estimators", ","], "--estimators", "empty"),
        (
            vec!["--estimators", "area", "--points", "grid"],
            "--points",
            "no applicable",
        ),
    ] {
        let mut all = vec!["compare", s.as_str(), "--samples", "64"];
        all.extend_from_slice(&args);
        let r = steradian(&all);
        assert_eq!(r.code, Some(2), "{all:?}");
        assert!(r.stdout.is_empty(), "nothing on stdout: {}", r.stdout);
        assert_eq!(r.stderr.lines().count(), 1, "one line: {}", r.stderr);
        assert!(
            r.stderr.starts_with(&format!("steradian: {option}: ")),
            "{all:?}: {}",
            r.stderr
        );
        assert!(r.stderr.contains(name), "{all:?}: {}", r.stderr);
    }
}
