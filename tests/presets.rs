//! The preset scenes of `assets/scenes`: every file parses, has a title and a
//! description, evaluates through the binary, and the failure-case presets have the
//! solid angles their descriptions promise (checked against closed forms written here).
#![allow(clippy::unwrap_used)] // tests: a broken preset should fail loudly

mod common;

use common::{rel_err, scenes_dir, steradian};
use serde_json::Value;
use std::f64::consts::PI;
use std::path::PathBuf;
use steradian::scene::Scene;

const REQUIRED: [&str; 18] = [
    "fig2_solid_angle",
    "fig3_small_patch",
    "fig4_footprint",
    "fig5_spherical_patch",
    "uniform_sky",
    "rectangle_light",
    "disk_light",
    "sphere_light",
    "mixed",
    "close_light",
    "tiny_far_light",
    "grazing_light",
    "thin_edge_on_rectangle",
    "small_triangle",
    "lamp_under_sky",
    "two_lamps",
    "window",
    "sun_and_lamp",
];

fn presets() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(scenes_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    v.sort();
    v
}

fn preset(name: &str) -> PathBuf {
    scenes_dir().join(format!("{name}.toml"))
}

fn eval(name: &str) -> Value {
    let path = preset(name);
    let run = steradian(["eval".as_ref(), path.as_os_str(), "--json".as_ref()]);
    assert_eq!(run.code, Some(0), "{name}: {}", run.stderr);
    serde_json::from_str(&run.stdout).unwrap()
}

fn omega(name: &str) -> f64 {
    eval(name)["emitters"][0]["solid_angle"].as_f64().unwrap()
}

/// Unsigned solid angle of a planar convex polygon seen from the origin by the
/// Van Oosterom–Strackee formula on a fan, with the triple product from edge
/// differences (written here independently of the core).
fn polygon_omega(v: &[[f64; 3]]) -> f64 {
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let len = |a: [f64; 3]| dot(a, a).sqrt();
    let mut total = 0.0;
    for k in 1..v.len() - 1 {
        let (a, b, c) = (v[0], v[k], v[k + 1]);
        let num = dot(a, cross(sub(b, a), sub(c, a)));
        let den =
            len(a) * len(b) * len(c) + dot(a, b) * len(c) + dot(a, c) * len(b) + dot(b, c) * len(a);
        total += 2.0 * num.atan2(den);
    }
    total.abs()
}

#[test]
fn every_preset_parses_with_title_and_description() {
    let files = presets();
    for name in REQUIRED {
        assert!(files.contains(&preset(name)), "{name}.toml exists");
    }
    for path in &files {
        let s = Scene::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            s.title.as_deref().is_some_and(|t| !t.trim().is_empty()),
            "{} has a title",
            path.display()
        );
        assert!(
            s.description
                .as_deref()
                .is_some_and(|t| !t.trim().is_empty()),
            "{} has a description",
            path.display()
        );
        // The writer reproduces every preset exactly.
        let again = Scene::from_toml_str(&s.to_toml_string()).unwrap();
        assert_eq!(again, s, "{} round-trips", path.display());
    }
}

#[test]
fn rectangle_light_is_the_reference_scene() {
    let s = Scene::from_path(preset("rectangle_light")).unwrap();
    let u = Scene::unit_square();
    assert_eq!(s.receiver(), u.receiver(), "receiver");
    assert_eq!(s.emitters(), u.emitters(), "emitter");
    assert!(s.sky().is_none(), "no sky");
}

#[test]
fn every_preset_evaluates_to_finite_values() {
    for path in presets() {
        let run = steradian(["eval".as_ref(), path.as_os_str(), "--json".as_ref()]);
        assert_eq!(run.code, Some(0), "{}: {}", path.display(), run.stderr);
        let v: Value = serde_json::from_str(&run.stdout).unwrap();
        let e = v["irradiance"].as_f64().unwrap();
        assert!(e.is_finite() && e >= 0.0, "{}: E = {e}", path.display());
    }
}

#[test]
fn closed_form_presets() {
    // Disk of radius 1 at height 2 on axis: E = π r²/(h² + r²) = π/5.
    let e = eval("disk_light")["irradiance"].as_f64().unwrap();
    assert!(rel_err(e, PI / 5.0) < 1e-14, "disk E = {e}");
    // Sphere R = 1 at d = 3 overhead: E = π (R/d)², Ω = 2π (R/d)² / (1 + √(1 − (R/d)²)).
    let v = eval("sphere_light");
    let e = v["irradiance"].as_f64().unwrap();
    assert!(rel_err(e, PI / 9.0) < 1e-14, "sphere E = {e}");
    let s: f64 = 1.0 / 9.0;
    let om = 2.0 * PI * s / (1.0 + (1.0 - s).sqrt());
    let got = v["emitters"][0]["solid_angle"].as_f64().unwrap();
    assert!(rel_err(got, om) < 1e-14, "sphere Ω = {got}");
    // Uniform skies: E = π L0.
    for name in ["uniform_sky", "fig5_spherical_patch"] {
        let e = eval(name)["sky"]["irradiance"].as_f64().unwrap();
        assert!(rel_err(e, PI) < 1e-15, "{name}: E = {e}");
    }
    // Small far square: on-axis Ω = 4 asin(s²/(s² + 4d²)).
    let (side, d): (f64, f64) = (0.1, 2.0);
    let want = 4.0 * (side * side / (side * side + 4.0 * d * d)).asin();
    let got = omega("fig3_small_patch");
    assert!(rel_err(got, want) < 1e-13, "fig3 Ω = {got}");
}

#[test]
fn failure_case_presets_have_their_promised_solid_angles() {
    // tiny_far_light: 0.01 square at distance 10, Ω ≈ 1e-6.
    let (side, d): (f64, f64) = (0.01, 10.0);
    let want = 4.0 * (side * side / (side * side + 4.0 * d * d)).asin();
    assert!((want - 1e-6).abs() < 1e-11, "about 1e-6 sr");
    let got = omega("tiny_far_light");
    assert!(rel_err(got, want) < 1e-12, "tiny far Ω = {got}");

    // thin_edge_on_rectangle: Ω < 1e-3, seen nearly edge-on.
    let s = Scene::from_path(preset("thin_edge_on_rectangle")).unwrap();
    let shape = s.emitters()[0].shape();
    let v: Vec<[f64; 3]> = shape
        .polygon_vertices()
        .unwrap()
        .iter()
        .map(steradian::DVec3::to_array)
        .collect();
    let want = polygon_omega(&v);
    assert!(want < 1e-3 && want > 1e-4, "edge-on strip Ω = {want}");
    let n = shape.normal().unwrap();
    let to_center = v
        .iter()
        .fold([0.0; 3], |a, p| [a[0] + p[0], a[1] + p[1], a[2] + p[2]]);
    let cos = (n.x * to_center[0] + n.y * to_center[1] + n.z * to_center[2]).abs()
        / (to_center[0].powi(2) + to_center[1].powi(2) + to_center[2].powi(2)).sqrt();
    assert!(cos < 0.05, "nearly edge-on: cos = {cos}");
    let got = omega("thin_edge_on_rectangle");
    assert!(rel_err(got, want) < 1e-10, "edge-on Ω = {got} vs {want}");

    // small_triangle: Ω < 3e-4.
    let s = Scene::from_path(preset("small_triangle")).unwrap();
    let v: Vec<[f64; 3]> = s.emitters()[0]
        .shape()
        .polygon_vertices()
        .unwrap()
        .iter()
        .map(steradian::DVec3::to_array)
        .collect();
    let want = polygon_omega(&v);
    assert!(want < 3e-4, "small triangle Ω = {want}");
    let got = omega("small_triangle");
    assert!(rel_err(got, want) < 1e-12, "small triangle Ω = {got}");

    // close_light: 1e-3 below the centre of a 10 x 10 square; on-axis rectangle
    // Ω = 4 asin(ab / √((a² + 4d²)(b² + 4d²))), close to 2π.
    let (a, d): (f64, f64) = (10.0, 1e-3);
    let want = 4.0 * (a * a / (a * a + 4.0 * d * d)).asin();
    assert!(want > 0.999 * 2.0 * PI, "nearly the hemisphere");
    let got = omega("close_light");
    assert!(rel_err(got, want) < 1e-12, "close Ω = {got}");

    // grazing_light: half of the light is below the horizon; the clipped irradiance is
    // Howell's perpendicular-rectangle factor for the upper half (a = 0.5 high, b = 1
    // wide, element opposite the middle of the edge at c = 1): two halves of width 0.5,
    // each F = [atan(1/Y) − Y/√(X²+Y²) atan(1/√(X²+Y²))]/(2π), X = a/b, Y = c/b.
    let f = |a: f64, b: f64, c: f64| {
        let (x, y) = (a / b, c / b);
        let r = x.hypot(y);
        ((1.0 / y).atan() - y / r * (1.0 / r).atan()) / (2.0 * PI)
    };
    let want = PI * 2.0 * f(0.5, 0.5, 1.0);
    let got = eval("grazing_light")["irradiance"].as_f64().unwrap();
    assert!(rel_err(got, want) < 1e-12, "grazing E = {got} vs {want}");
}

/// E⊥ of the rectangle [x0, x1] × [y0, y1] at height h above a receiver at the origin
/// facing +Z, by Howell's corner factor F(A, B) (normal through a corner) and signed
/// superposition: E⊥ = π Σ ± F(x/h, y/h), written here independently of the core.
fn rect_projected(x0: f64, x1: f64, y0: f64, y1: f64, h: f64) -> f64 {
    let corner = |x: f64, y: f64| {
        let (a, b) = (x.abs() / h, y.abs() / h);
        let (qa, qb) = ((1.0 + a * a).sqrt(), (1.0 + b * b).sqrt());
        let f = (a / qa * (b / qa).atan() + b / qb * (a / qb).atan()) / (2.0 * PI);
        PI * f * x.signum() * y.signum()
    };
    corner(x1, y1) - corner(x0, y1) - corner(x1, y0) + corner(x0, y0)
}

#[test]
fn visibility_presets_give_the_physical_values() {
    // A lamp of the sky's radiance replaces the sky it hides: E = π L0 exactly.
    let v = eval("lamp_under_sky");
    let e = v["irradiance"].as_f64().unwrap();
    assert!(rel_err(e, PI) < 1e-15, "lamp under sky E = {e}");
    assert_eq!(v["occlusion"], Value::Bool(true), "the lamp hides sky");
    let lamp = rect_projected(-0.5, 0.5, -0.5, 0.5, 1.0);
    let sky = v["sky"]["irradiance"].as_f64().unwrap();
    assert!(rel_err(sky, PI - lamp) < 1e-14, "sky = π − E⊥(lamp): {sky}");

    // The near lamp's projection lies inside the far one's: E = 2 E⊥(near) +
    // 1·(E⊥(far) − E⊥(near)); the reference is 2.4931.
    let v = eval("two_lamps");
    let near = rect_projected(-0.5, 0.5, -0.5, 0.5, 1.0);
    let far = rect_projected(-2.0, 2.0, -2.0, 2.0, 2.0);
    let e = v["irradiance"].as_f64().unwrap();
    assert!(rel_err(e, near + far) < 1e-14, "two lamps E = {e}");
    assert!((e - 2.4931).abs() < 1e-4, "the issue's value");
    let part = v["emitters"][1]["irradiance"].as_f64().unwrap();
    assert!(
        rel_err(part, far - near) < 1e-14,
        "far lamp seen around the near one"
    );
    let alone = v["emitters"][1]["unoccluded_irradiance"].as_f64().unwrap();
    assert!(rel_err(alone, far) < 1e-14, "far lamp alone");

    // The window: the sky is seen through the 1 x 1 opening straight ahead (a square
    // at distance 1 centred on the normal) and beyond the 20 x 20 wall.
    let v = eval("window");
    let e = v["irradiance"].as_f64().unwrap();
    let opening = rect_projected(-0.5, 0.5, -0.5, 0.5, 1.0);
    let wall = rect_projected(-10.0, 10.0, -10.0, 10.0, 1.0);
    assert!(rel_err(e, PI - wall + opening) < 1e-13, "window E = {e}");

    // mixed: a cos θ sky behind four lamps that do not overlap each other; the issue's
    // reference (50 digits, quoted to 5) is 0.94802.
    let e = eval("mixed")["irradiance"].as_f64().unwrap();
    assert!((e - 0.94802).abs() < 1e-5, "mixed E = {e}");
}

#[test]
fn a_lamp_listed_twice_counts_once() {
    // Two identical copies of the unit-square lamp: the first listed is in front, the
    // second wholly hidden (the "2 × E" row).
    let one = "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n\n[[emitter]]\n\
               shape = \"rectangle\"\ncorner = [-0.5, -0.5, 1.0]\nedges = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]\n";
    let v = common::eval_json(&format!(
        "{one}\n{}",
        &one[one.find("[[emitter]]").unwrap()..]
    ));
    let e = v["irradiance"].as_f64().unwrap();
    let want = rect_projected(-0.5, 0.5, -0.5, 0.5, 1.0);
    assert!(rel_err(e, want) < 1e-15, "E = {e} vs {want}");
    assert_eq!(
        v["emitters"][1]["irradiance"].as_f64(),
        Some(0.0),
        "copy hidden"
    );
}
