//! End-to-end tests of `steradian image`: the EXR it writes reads back with the right
//! size, orientation and values (the core's images in f32, and closed forms written
//! here), the JSON keys, and the error contract (exit 2, one line naming the flag).
#![allow(clippy::unwrap_used)] // tests: unexpected output should fail loudly

mod common;

use common::{scene_file, scenes_dir, steradian};
use serde_json::Value;
use std::ffi::OsString;
use std::path::Path;
use steradian::DVec3;
use steradian::estimate::estimators::EstimatorKind;
use steradian::picture::{Floor, estimate_image, exact_image};
use steradian::scene::Scene;

/// The unit-square lamp (L = 1, centred at (0, 0, 1), facing down) of the README.
const SQUARE: &str = "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n\
    [[emitter]]\nshape = \"rectangle\"\ncorner = [-0.5, -0.5, 1.0]\n\
    edges = [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]\n";

/// Reads channel "Y" of an EXR file: (width, height, rows of values).
fn read_y(path: &Path) -> (usize, usize, Vec<Vec<f32>>) {
    use exr::prelude::*;
    let image = read()
        .no_deep_data()
        .largest_resolution_level()
        .specific_channels()
        .required("Y")
        .collect_pixels(
            |res, _| vec![vec![0.0_f32; res.width()]; res.height()],
            |rows: &mut Vec<Vec<f32>>, p, (y,): (f32,)| rows[p.y()][p.x()] = y,
        )
        .first_valid_layer()
        .all_attributes()
        .from_file(path)
        .unwrap();
    let size = image.layer_data.size;
    (
        size.width(),
        size.height(),
        image.layer_data.channel_data.pixels,
    )
}

/// Lambert's formula for a convex polygon above the horizon of a receiver at p facing n:
/// E = L/2 |Σ γ_k n·unit(r_k × r_{k+1})|, γ_k the angle between the unit vectors r_k.
fn lambert(p: DVec3, n: DVec3, vertices: &[DVec3]) -> f64 {
    let r: Vec<DVec3> = vertices.iter().map(|v| (*v - p).normalize()).collect();
    let mut sum = 0.0;
    for k in 0..r.len() {
        let c = r[k].cross(r[(k + 1) % r.len()]);
        sum += c.length().atan2(r[k].dot(r[(k + 1) % r.len()])) * n.dot(c) / c.length();
    }
    0.5 * sum.abs()
}

fn os(parts: &[&str]) -> Vec<OsString> {
    parts.iter().map(OsString::from).collect()
}

#[test]
fn exact_exr_reads_back_with_the_closed_form_values() {
    let scene = scene_file(SQUARE);
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exact.exr");
    let mut args = os(&["image"]);
    args.push(scene.path().into());
    args.extend(os(&[
        "--floor", "-2,-2,0", "4,0,0", "0,4,0", "--size", "5x5", "--out",
    ]));
    args.push(out.clone().into());
    let run = steradian(&args);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(run.stderr.is_empty(), "quiet stderr: {}", run.stderr);
    for key in ["size", "pixels", "min E", "mean E", "max E", "seconds"] {
        assert!(run.stdout.contains(key), "table has {key}: {}", run.stdout);
    }
    let (w, h, rows) = read_y(&out);
    assert_eq!((w, h), (5, 5), "size");
    // Pixel (2, 2) sits at the origin under the square's centre: E = 0.752274688454107.
    assert_eq!(
        rows[2][2].to_bits(),
        (0.752_274_688_454_107_f64 as f32).to_bits(),
        "centre pixel"
    );
    // Pixel (0, 1) at (−1.6, −0.8, 0): Lambert's formula.
    let lamp = [
        DVec3::new(-0.5, -0.5, 1.0),
        DVec3::new(0.5, -0.5, 1.0),
        DVec3::new(0.5, 0.5, 1.0),
        DVec3::new(-0.5, 0.5, 1.0),
    ];
    let want = lambert(DVec3::new(-1.6, -0.8, 0.0), DVec3::Z, &lamp);
    assert!(
        (f64::from(rows[1][0]) - want).abs() <= 1e-7 * want,
        "{} vs {want}",
        rows[1][0]
    );
}

/// `steradian image blocker.toml` with `extra` arguments; the parsed JSON and the EXR.
fn blocker_run(extra: &[&str], out: &Path) -> (Value, (usize, usize, Vec<Vec<f32>>)) {
    let mut args = os(&["image"]);
    args.push(scenes_dir().join("blocker.toml").into());
    args.extend(os(extra));
    args.extend(os(&["--json", "--out"]));
    args.push(out.into());
    let run = steradian(&args);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert_eq!(run.stdout.lines().count(), 1, "one JSON line");
    (serde_json::from_str(&run.stdout).unwrap(), read_y(out))
}

#[test]
fn exr_rows_are_image_rows_and_equal_the_core_images_in_f32() {
    // Rows along −x (edge2), columns along +y (edge1): normal Y × (−X) = +Z. The blocker
    // breaks the symmetry along x, so a flipped or transposed file would differ.
    let floor_args = ["--floor", "-2,-2,0", "0,4,0", "-4,0,0", "--size", "6x9"];
    let scene = Scene::from_path(scenes_dir().join("blocker.toml")).unwrap();
    let floor = Floor::new(DVec3::new(-2.0, -2.0, 0.0), 4.0 * DVec3::Y, -4.0 * DVec3::X).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.exr");
    let (v, (w, h, rows)) = blocker_run(&floor_args, &out);
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    let mut sorted = keys.clone();
    sorted.sort_unstable();
    let want = [
        "estimator",
        "height",
        "max",
        "mean",
        "min",
        "out",
        "seconds",
        "spp",
        "width",
    ];
    assert_eq!(sorted, want, "{v}");
    assert_eq!(
        (v["width"].as_u64(), v["height"].as_u64()),
        (Some(6), Some(9)),
        "{v}"
    );
    assert_eq!(
        (v["estimator"].clone(), v["spp"].clone()),
        (Value::Null, Value::Null),
        "{v}"
    );
    assert_eq!(v["out"].as_str(), out.to_str(), "out");
    assert_eq!((w, h), (6, 9), "file size");
    let exact = exact_image(&scene, &floor, 6, 9).unwrap();
    for (j, row) in rows.iter().enumerate() {
        for (i, y) in row.iter().enumerate() {
            assert_eq!(
                y.to_bits(),
                (exact.get(i, j).unwrap() as f32).to_bits(),
                "pixel ({i}, {j})"
            );
        }
    }
    assert!(rows[0] != rows[8], "the rows differ: orientation is tested");
    assert_eq!(v["max"].as_f64(), Some(exact.max()), "max");
    assert_eq!(v["min"].as_f64(), Some(exact.min()), "min");

    let (v, (_, _, rows)) = blocker_run(
        &[
            &floor_args[..],
            &["--estimator", "area", "--spp", "4", "--seed", "9"],
        ]
        .concat(),
        &out,
    );
    assert_eq!(v["estimator"].as_str(), Some("area"), "{v}");
    assert_eq!(v["spp"].as_u64(), Some(4), "{v}");
    let mc = estimate_image(&scene, &floor, 6, 9, EstimatorKind::Area, 4, 9).unwrap();
    for (j, row) in rows.iter().enumerate() {
        for (i, y) in row.iter().enumerate() {
            assert_eq!(
                y.to_bits(),
                (mc.get(i, j).unwrap() as f32).to_bits(),
                "MC pixel ({i}, {j})"
            );
        }
    }
    assert!(
        (v["mean"].as_f64().unwrap() - mc.mean()).abs() < 1e-15,
        "{v}"
    );
    let (v, _) = blocker_run(&[&floor_args[..], &["--estimator", "area"]].concat(), &out);
    assert_eq!(v["spp"].as_u64(), Some(16), "default spp: {v}");
}

#[test]
fn bad_arguments_exit_2_with_one_line_naming_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("e.exr");
    let out_s = out.to_str().unwrap().to_string();
    let missing = dir.path().join("no/such/folder/e.exr");
    let missing_s = missing.to_str().unwrap().to_string();
    let fl = ["--floor", "-2,-2,0", "4,0,0", "0,4,0"];
    let cases: Vec<(&str, Vec<&str>)> = vec![
        ("--size", vec!["--size", "0x0"]),
        ("--size", vec!["--size", "-5x-5"]),
        ("--size", vec!["--size", "NaNxNaN"]),
        ("--size", vec!["--size", "5000x5000"]),
        ("--size", vec!["--size", "512"]),
        ("--size", vec!["--size", "99999999999999999999999x4"]),
        ("--spp", vec!["--size", "4x4", "--spp", "4"]),
        ("--seed", vec!["--size", "4x4", "--seed", "4"]),
        ("--estimator", vec!["--size", "4x4", "--estimator", "nope"]),
        (
            "--estimator",
            vec!["--size", "4x4", "--estimator", "quadrature-gauss"],
        ),
        (
            "--spp",
            vec!["--size", "4x4", "--estimator", "area", "--spp", "0"],
        ),
        (
            "--spp",
            vec!["--size", "4x4", "--estimator", "area", "--spp", "-5"],
        ),
        (
            "--spp",
            vec!["--size", "4x4", "--estimator", "area", "--spp", "65537"],
        ),
        (
            "--spp",
            vec!["--size", "4096x4096", "--estimator", "area", "--spp", "512"],
        ),
    ];
    let mut all: Vec<(&str, Vec<&str>)> = cases
        .into_iter()
        .map(|(flag, mut a)| {
            a.splice(0..0, fl);
            a.extend(["--out", out_s.as_str()]);
            (flag, a)
        })
        .collect();
    let sz = ["--size", "4x4", "--out", out_s.as_str()];
    for floor in [
        ["0,0,0", "0,0,0", "0,4,0"],
        ["0,0,0", "1,0,0", "-2,0,0"],
        ["1,2", "1,0,0", "0,1,0"],
        ["NaN,0,0", "1,0,0", "0,1,0"],
        ["0,0,0", "1,0,inf", "0,1,0"],
    ] {
        all.push(("--floor", [&["--floor"][..], &floor, &sz].concat()));
    }
    all.push((
        "--out",
        [&fl[..], &["--size", "4x4", "--out", "x.png"]].concat(),
    ));
    all.push((
        "--out",
        [&fl[..], &["--size", "4x4", "--out", missing_s.as_str()]].concat(),
    ));
    for (flag, a) in &all {
        let mut args = os(&["image"]);
        args.push(scenes_dir().join("blocker.toml").into());
        args.extend(os(a));
        let run = steradian(&args);
        assert_eq!(run.code, Some(2), "{a:?}: {}", run.stderr);
        assert!(run.stdout.is_empty(), "{a:?}: stdout {}", run.stdout);
        assert_eq!(run.stderr.lines().count(), 1, "{a:?}: {}", run.stderr);
        let prefix = format!("steradian: {flag}: ");
        assert!(run.stderr.starts_with(&prefix), "{a:?}: {}", run.stderr);
        if a.contains(&"4096x4096") {
            assert!(run.stderr.contains("more than 2^32"), "{}", run.stderr);
        }
        assert!(!out.exists(), "{a:?}: no file written");
    }
}
