//! The reference cases of `tests/oracle/cases.json` (closed forms at 50 digits, checked
//! by adaptive quadrature): every case is built into a scene exactly as the oracle's
//! own checker does, and evaluated both by the core (`Scene::evaluate`,
//! `patch::spherical_patch`) and by the binary (`eval --json`, `patch --json`).
//! Tolerance: max(1e-12, `suggested_rel_tol`), relative (absolute where the value is 0).
//!
//! Emitter irradiance cases are also evaluated with one-sided emitters
//! (`two_sided = false`): the value where the receiver is on the emitter's front side
//! (the side its normal points to), 0 on its back side; a sphere emits either way.
// Tests: a malformed case file should fail loudly; an exactly equal value passes.
#![allow(clippy::unwrap_used, clippy::float_cmp, clippy::too_many_lines)]

mod common;
#[path = "oracle/occlusion.rs"]
mod occlusion;

use common::{rel_err, repo_root, steradian};
use serde_json::Value;
use std::fmt::Write as _;
use steradian::patch::spherical_patch;
use steradian::scene::Scene;

/// A float as the oracle's checker writes it (`repr(float(x))`): the shortest decimal
/// that reads back to the same double.
fn f(x: &Value) -> String {
    format!("{:?}", x.as_f64().unwrap())
}

fn vec3(v: &Value) -> String {
    let parts: Vec<String> = v.as_array().unwrap().iter().map(f).collect();
    format!("[{}]", parts.join(", "))
}

fn points(v: &Value) -> String {
    let parts: Vec<String> = v.as_array().unwrap().iter().map(vec3).collect();
    format!("[{}]", parts.join(", "))
}

/// What to read from the answer.
#[derive(Clone, Copy, PartialEq, Debug)]
enum Quantity {
    SolidAngle,
    Irradiance,
    Sky,
}

/// The scene text for a case (as `check_oracle.py` builds it), with the emitter
/// one-sided when `two_sided` is false.
fn scene_for(case: &Value, two_sided: bool) -> (String, Quantity) {
    let kind = case["kind"].as_str().unwrap();
    let i = &case["inputs"];
    let zero = serde_json::json!([0.0, 0.0, 0.0]);
    let up = serde_json::json!([0.0, 0.0, 1.0]);
    let point = i.get("point").unwrap_or(&zero);
    let normal = i.get("normal").unwrap_or(&up);
    let mut s = format!(
        "[receiver]\npoint = {}\nnormal = {}\n\n",
        vec3(point),
        vec3(normal)
    );
    if kind == "irradiance_sky" {
        let _ = write!(
            s,
            "[sky]\nmodel = \"{}\"\nradiance = {}\n",
            i["radiance_model"].as_str().unwrap(),
            i.get("L0").map_or_else(|| "1.0".to_string(), f)
        );
        if let Some(a) = i.get("alpha") {
            let _ = writeln!(s, "half_angle = {}", f(a));
        }
        return (s, Quantity::Sky);
    }
    s += "[[emitter]]\n";
    match kind {
        "solid_angle_triangle" => {
            let _ = write!(
                s,
                "shape = \"triangle\"\nvertices = {}\n",
                points(&i["vertices"])
            );
        }
        "solid_angle_rectangle" | "irradiance_polygon" => {
            let _ = write!(
                s,
                "shape = \"polygon\"\nvertices = {}\n",
                points(&i["vertices"])
            );
        }
        "solid_angle_disk" | "irradiance_disk" => {
            let n = if kind == "solid_angle_disk" {
                &i["normal"]
            } else {
                i.get("disk_normal").unwrap_or(&i["normal"])
            };
            let _ = write!(
                s,
                "shape = \"disk\"\ncenter = {}\nnormal = {}\nradius = {}\n",
                vec3(&i["center"]),
                vec3(n),
                f(&i["radius"])
            );
        }
        "solid_angle_sphere" | "irradiance_sphere" => {
            let _ = write!(
                s,
                "shape = \"sphere\"\ncenter = {}\nradius = {}\n",
                vec3(&i["center"]),
                f(&i["radius"])
            );
        }
        other => panic!("unknown kind {other}"),
    }
    let _ = write!(
        s,
        "radiance = {}\ntwo_sided = {two_sided}\n",
        i.get("radiance").map_or_else(|| "1.0".to_string(), f)
    );
    let q = if kind.starts_with("solid_angle") {
        Quantity::SolidAngle
    } else {
        Quantity::Irradiance
    };
    (s, q)
}

fn read_core(text: &str, q: Quantity) -> Result<f64, String> {
    let ev = Scene::from_toml_str(text)
        .and_then(|s| s.evaluate())
        .map_err(|e| e.to_string())?;
    Ok(match q {
        Quantity::SolidAngle => ev.emitters[0].solid_angle,
        Quantity::Irradiance => ev.emitters[0].irradiance,
        Quantity::Sky => ev.sky.map_or(f64::NAN, |s| s.irradiance),
    })
}

fn read_cli(text: &str, q: Quantity) -> Result<f64, String> {
    let f = common::scene_file(text);
    let run = steradian(["eval".as_ref(), f.path().as_os_str(), "--json".as_ref()]);
    if run.code != Some(0) {
        return Err(format!("exit {:?}: {}", run.code, run.stderr.trim()));
    }
    let v: Value = serde_json::from_str(&run.stdout).map_err(|e| e.to_string())?;
    let x = match q {
        Quantity::SolidAngle => &v["emitters"][0]["solid_angle"],
        Quantity::Irradiance => &v["emitters"][0]["irradiance"],
        Quantity::Sky => &v["sky"]["irradiance"],
    };
    x.as_f64().ok_or_else(|| format!("no number in {v}"))
}

/// The value a one-sided emitter must give: the two-sided value where the receiver is
/// on the front side, 0 on the back side. Without `point_side` in the case, the side
/// comes from the geometry: (P − C)·n > 0 for a disk; a sphere has no back side.
fn one_sided_value(case: &Value) -> f64 {
    let value = case["value"].as_f64().unwrap();
    let i = &case["inputs"];
    let front = match case.get("point_side").and_then(Value::as_str) {
        Some("back") => false,
        Some(_) => true,
        None => match case["kind"].as_str().unwrap() {
            "irradiance_disk" => {
                let p: Vec<f64> = i["point"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect();
                let c: Vec<f64> = i["center"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect();
                let n: Vec<f64> = i["disk_normal"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect();
                (0..3).map(|k| (p[k] - c[k]) * n[k]).sum::<f64>() > 0.0
            }
            _ => true,
        },
    };
    if front { value } else { 0.0 }
}

fn cases() -> Vec<Value> {
    let path = repo_root().join("tests/oracle/cases.json");
    let text = std::fs::read_to_string(&path).unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    v.as_array().unwrap().clone()
}

fn tolerance(case: &Value) -> f64 {
    case.get("suggested_rel_tol")
        .and_then(Value::as_f64)
        .unwrap_or(1e-12)
        .max(1e-12)
}

fn check(failures: &mut Vec<String>, label: &str, got: Result<f64, String>, want: f64, tol: f64) {
    match got {
        Ok(x) if x.is_finite() && rel_err(x, want) <= tol => {}
        Ok(x) => failures.push(format!(
            "{label}: got {x:?} want {want:?} (err {:.2e}, tol {tol:.1e})",
            rel_err(x, want)
        )),
        Err(e) => failures.push(format!("{label}: error {e}")),
    }
}

#[test]
fn every_case_within_tolerance_core_and_cli() {
    let cases = cases();
    assert!(cases.len() >= 20, "the case file has its 20 cases");
    let mut failures = Vec::new();
    let mut checks = 0;
    for case in &cases {
        let id = case["id"].as_str().unwrap();
        let want = case["value"].as_f64().unwrap();
        let tol = tolerance(case);
        let i = &case["inputs"];
        if case["kind"] == "spherical_patch_area" {
            let g = |k: &str| i[k].as_f64().unwrap();
            let (t0, dt, p0, dp) = (g("theta0"), g("dtheta"), g("phi0"), g("dphi"));
            let approx_want = case["approx_value"].as_f64().unwrap();
            let approx_ok = |a: f64| a == approx_want || rel_err(a, approx_want) <= 1e-12;
            match spherical_patch(t0, dt, p0, dp) {
                Ok(p) => {
                    check(
                        &mut failures,
                        &format!("{id} core exact"),
                        Ok(p.exact),
                        want,
                        tol,
                    );
                    if !approx_ok(p.approx) {
                        failures.push(format!("{id} core approx: {} vs {approx_want}", p.approx));
                    }
                }
                Err(e) => failures.push(format!("{id} core: {e}")),
            }
            let args = [
                "patch".to_string(),
                "--theta0".into(),
                format!("{t0:?}"),
                "--dtheta".into(),
                format!("{dt:?}"),
                "--phi0".into(),
                format!("{p0:?}"),
                "--dphi".into(),
                format!("{dp:?}"),
                "--json".into(),
            ];
            let run = steradian(&args);
            if run.code == Some(0) {
                let v: Value = serde_json::from_str(&run.stdout).unwrap();
                check(
                    &mut failures,
                    &format!("{id} cli exact"),
                    v["exact"].as_f64().ok_or_else(|| "no exact".to_string()),
                    want,
                    tol,
                );
                let a = v["approx"].as_f64().unwrap_or(f64::NAN);
                if !approx_ok(a) {
                    failures.push(format!("{id} cli approx: {a} vs {approx_want}"));
                }
            } else {
                failures.push(format!("{id} cli: {}", run.stderr.trim()));
            }
            checks += 2;
            continue;
        }
        let (text, q) = scene_for(case, true);
        check(
            &mut failures,
            &format!("{id} core"),
            read_core(&text, q),
            want,
            tol,
        );
        check(
            &mut failures,
            &format!("{id} cli"),
            read_cli(&text, q),
            want,
            tol,
        );
        checks += 2;
        if q == Quantity::Irradiance {
            let (text, q) = scene_for(case, false);
            let want = one_sided_value(case);
            check(
                &mut failures,
                &format!("{id} one-sided core"),
                read_core(&text, q),
                want,
                tol,
            );
            check(
                &mut failures,
                &format!("{id} one-sided cli"),
                read_cli(&text, q),
                want,
                tol,
            );
            checks += 2;
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {checks} oracle checks failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn scenes_are_built_like_the_oracle_checker() {
    // A spot check of the scene text against the format: the triangle case A01.
    let cases = cases();
    let a01 = cases.iter().find(|c| c["id"] == "A01_generic").unwrap();
    let (text, q) = scene_for(a01, true);
    assert_eq!(q, Quantity::SolidAngle, "A01 is a solid angle");
    assert!(
        text.contains("vertices = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]"),
        "{text}"
    );
    assert!(text.contains("point = [0.1, -0.2, 0.3]"), "{text}");
    // It is a valid scene (parsing does not need the solid-angle code).
    let s = Scene::from_toml_str(&text).unwrap();
    assert_eq!(s.emitters().len(), 1, "one emitter");
    // And the sky case reads back its model.
    let g04 = cases.iter().find(|c| c["id"] == "G04_cap_0p3").unwrap();
    let (text, q) = scene_for(g04, true);
    assert_eq!(q, Quantity::Sky, "G04 is a sky");
    assert!(text.contains("half_angle = 0.3"), "{text}");
}
