//! The occlusion cases of `tests/oracle/cases_occlusion.json` (whole scenes with lamps,
//! occluders and skies hiding each other; two independent 50-digit methods): each scene
//! file is evaluated by the core (`Scene::evaluate`) and by the binary (`eval --json`),
//! and the total, every emitter's part and the sky's part are compared as the oracle's
//! checker does: the total within max(1e-12, `suggested_rel_tol`), each part within its
//! own tolerance relative to itself, or, where the reference part is 0, absolutely
//! relative to the total.
use super::common::{repo_root, scene_file, steradian};
use serde_json::Value;
use steradian::scene::Scene;

fn cases() -> Vec<Value> {
    let path = repo_root().join("tests/oracle/cases_occlusion.json");
    let text = std::fs::read_to_string(&path).unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    v.as_array().unwrap().clone()
}

/// The answer in the shape `eval --json` prints it: total, parts and sky.
struct Answer {
    total: f64,
    parts: Vec<f64>,
    sky: Option<f64>,
}

fn core(text: &str) -> Result<Answer, String> {
    let ev = Scene::from_toml_str(text)
        .and_then(|s| s.evaluate())
        .map_err(|e| e.to_string())?;
    Ok(Answer {
        total: ev.irradiance,
        parts: ev.emitters.iter().map(|e| e.irradiance).collect(),
        sky: ev.sky.map(|s| s.irradiance),
    })
}

fn cli(text: &str) -> Result<Answer, String> {
    let f = scene_file(text);
    let run = steradian(["eval".as_ref(), f.path().as_os_str(), "--json".as_ref()]);
    if run.code != Some(0) {
        return Err(format!("exit {:?}: {}", run.code, run.stderr.trim()));
    }
    let v: Value = serde_json::from_str(&run.stdout).map_err(|e| e.to_string())?;
    for key in ["occluders", "error_bound", "occlusion"] {
        if v.get(key).is_none() {
            return Err(format!("no {key} in {v}"));
        }
    }
    let parts = v["emitters"]
        .as_array()
        .ok_or("no emitters")?
        .iter()
        .map(|e| {
            for key in ["visible_solid_angle", "unoccluded_irradiance"] {
                if !e[key].is_f64() {
                    return f64::NAN;
                }
            }
            e["irradiance"].as_f64().unwrap_or(f64::NAN)
        })
        .collect();
    Ok(Answer {
        total: v["irradiance"].as_f64().ok_or("no irradiance")?,
        parts,
        sky: v["sky"]["irradiance"].as_f64(),
    })
}

/// Relative error, or absolute relative to `total` where the reference is 0.
fn err(got: f64, want: f64, total: f64) -> f64 {
    if !got.is_finite() {
        return f64::INFINITY;
    }
    if want == 0.0 {
        got.abs() / total.abs().max(f64::MIN_POSITIVE)
    } else {
        (got - want).abs() / want.abs()
    }
}

fn tol(x: Option<&Value>) -> f64 {
    x.and_then(Value::as_f64).unwrap_or(1e-12).max(1e-12)
}

fn check_case(case: &Value, label: &str, got: Result<Answer, String>, failures: &mut Vec<String>) {
    let got = match got {
        Ok(a) => a,
        Err(e) => {
            failures.push(format!("{label}: error {e}"));
            return;
        }
    };
    let want = case["value"].as_f64().unwrap();
    let t = tol(case.get("suggested_rel_tol"));
    let e = err(got.total, want, want);
    if e > t {
        failures.push(format!(
            "{label} total: got {:?} want {want:?} (err {e:.2e}, tol {t:.1e})",
            got.total
        ));
    }
    let per = case["per_emitter"].as_array().unwrap();
    if per.len() != got.parts.len() {
        failures.push(format!(
            "{label}: {} parts, {} expected",
            got.parts.len(),
            per.len()
        ));
        return;
    }
    for (pe, g) in per.iter().zip(&got.parts) {
        let w = pe["irradiance"].as_f64().unwrap();
        let t = tol(pe.get("suggested_rel_tol"));
        let e = err(*g, w, want);
        if e > t {
            failures.push(format!(
                "{label} emitter {}: got {g:?} want {w:?} (err {e:.2e}, tol {t:.1e})",
                pe["index"]
            ));
        }
    }
    if let Some(w) = case["sky_irradiance"].as_f64() {
        let t = tol(case.get("sky_suggested_rel_tol"));
        match got.sky {
            Some(g) if err(g, w, want) <= t => {}
            g => failures.push(format!("{label} sky: got {g:?} want {w:?} (tol {t:.1e})")),
        }
    }
}

#[test]
fn every_occlusion_case_within_tolerance_core_and_cli() {
    let cases = cases();
    assert!(cases.len() >= 12, "the occlusion file has its 12 cases");
    let mut failures = Vec::new();
    for case in &cases {
        let id = case["id"].as_str().unwrap();
        let text = case["inputs"]["scene_toml"].as_str().unwrap();
        check_case(case, &format!("{id} core"), core(text), &mut failures);
        check_case(case, &format!("{id} cli"), cli(text), &mut failures);
    }
    assert!(
        failures.is_empty(),
        "{} occlusion checks failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn unoccluded_parts_are_the_old_sum_of_parts() {
    // Every emitter's unoccluded irradiance is the oracle's `unoccluded_irradiance` (the
    // same emitter alone), and the sky's is its closed form.
    let mut failures = Vec::new();
    for case in cases() {
        let id = case["id"].as_str().unwrap().to_string();
        let text = case["inputs"]["scene_toml"].as_str().unwrap();
        let Ok(ev) = Scene::from_toml_str(text).and_then(|s| s.evaluate()) else {
            failures.push(format!("{id}: evaluate failed"));
            continue;
        };
        for (pe, e) in case["per_emitter"]
            .as_array()
            .unwrap()
            .iter()
            .zip(&ev.emitters)
        {
            let w = pe["unoccluded_irradiance"].as_f64().unwrap();
            if err(e.unoccluded_irradiance, w, w) > 1e-12 {
                failures.push(format!(
                    "{id} emitter {}: {} vs {w}",
                    e.index, e.unoccluded_irradiance
                ));
            }
        }
        if let (Some(w), Some(s)) = (case["sky_unoccluded_irradiance"].as_f64(), &ev.sky)
            && err(s.unoccluded_irradiance, w, w) > 1e-12
        {
            failures.push(format!("{id} sky: {} vs {w}", s.unoccluded_irradiance));
        }
        if !ev.occlusion {
            failures.push(format!("{id}: occlusion should be true"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The direction quadrature rules see only the nearest surface too: on every occlusion
/// case, with 2²⁰ nodes over the hemisphere, the midpoint and Gauss rules land within
/// 1 % of the oracle's value with visibility (an integrand with edges converges slowly,
/// so the bound is loose), and where hiding changes the total by more than 3 %, they are
/// nearer the oracle's value than the sum of the parts.
#[test]
fn quadrature_rules_see_the_nearest_surface_on_the_occlusion_cases() {
    use steradian::estimate::estimators::{EstimatorKind, build_quadrature};
    use steradian::progressive::Work;
    let mut failures = Vec::new();
    for case in cases() {
        let id = case["id"].as_str().unwrap();
        let text = case["inputs"]["scene_toml"].as_str().unwrap();
        let scene = Scene::from_toml_str(text).unwrap();
        let want = case["value"].as_f64().unwrap();
        let parts: f64 = case["per_emitter"]
            .as_array()
            .unwrap()
            .iter()
            .map(|pe| pe["unoccluded_irradiance"].as_f64().unwrap())
            .sum::<f64>()
            + case["sky_unoccluded_irradiance"].as_f64().unwrap_or(0.0);
        for kind in [
            EstimatorKind::QuadratureMidpoint,
            EstimatorKind::QuadratureGauss,
        ] {
            let Ok(Work::Deterministic(rule)) = build_quadrature(kind, &scene) else {
                failures.push(format!("{id} {}: no rule", kind.name()));
                continue;
            };
            let (got, nodes) = rule(1 << 20);
            let e = err(got, want, want);
            if e > 1e-2 || nodes < 1 << 19 {
                failures.push(format!(
                    "{id} {}: {got} with {nodes} nodes, oracle {want} (err {e:.2e})",
                    kind.name()
                ));
            }
            if (parts - want).abs() > 0.03 * want.abs()
                && (got - want).abs() >= (parts - want).abs()
            {
                failures.push(format!(
                    "{id} {}: {got} is no nearer {want} than the sum of parts {parts}",
                    kind.name()
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
