//! End-to-end tests of the `steradian` binary: output shapes of `eval` and `patch`,
//! help, and the error contract (exit code 2, exactly one line on stderr naming the
//! field or argument, nothing on stdout).
#![allow(clippy::unwrap_used)] // tests: unexpected output should fail loudly

mod common;

use common::{eval_json, rel_err, scene_file, scenes_dir, steradian};
use serde_json::Value;
use std::collections::BTreeSet;

const HEAD: &str = "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n";

fn keys(v: &Value) -> BTreeSet<&str> {
    v.as_object().unwrap().keys().map(String::as_str).collect()
}

fn set<'a>(k: &[&'a str]) -> BTreeSet<&'a str> {
    k.iter().copied().collect()
}

#[test]
fn eval_json_of_a_sky_only_scene_has_the_contract_keys() {
    let v = eval_json(&format!("{HEAD}[sky]\nmodel = \"uniform\"\n"));
    let top = [
        "emitters",
        "sky",
        "irradiance",
        "occluders",
        "error_bound",
        "occlusion",
    ];
    assert_eq!(keys(&v), set(&top), "{v}");
    assert_eq!(v["emitters"], serde_json::json!([]), "no emitters");
    let sky = ["irradiance", "method", "unoccluded_irradiance"];
    assert_eq!(keys(&v["sky"]), set(&sky), "{v}");
    assert!(v["sky"]["method"].is_string(), "method is a string");
    assert!(v["irradiance"].is_f64(), "total is a number");
}

#[test]
fn eval_json_of_an_empty_scene_is_zero_with_null_sky() {
    let v = eval_json(HEAD);
    assert_eq!(v["sky"], Value::Null, "no sky is null");
    assert_eq!(v["irradiance"].as_f64(), Some(0.0), "E = 0");
}

#[test]
fn eval_json_of_the_mixed_scene() {
    let path = scenes_dir().join("mixed.toml");
    let run = steradian(["eval".as_ref(), path.as_os_str(), "--json".as_ref()]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(run.stderr.is_empty(), "quiet stderr: {}", run.stderr);
    assert_eq!(run.stdout.lines().count(), 1, "one JSON line");
    let v: Value = serde_json::from_str(&run.stdout).unwrap();
    let top = [
        "emitters",
        "sky",
        "irradiance",
        "occluders",
        "error_bound",
        "occlusion",
    ];
    assert_eq!(keys(&v), set(&top), "{v}");
    let emitters = v["emitters"].as_array().unwrap();
    assert_eq!(emitters.len(), 4, "four emitters");
    let shapes: Vec<&str> = emitters
        .iter()
        .map(|e| e["shape"].as_str().unwrap())
        .collect();
    assert_eq!(
        shapes,
        ["triangle", "rectangle", "disk", "sphere"],
        "file order"
    );
    let mut sum = v["sky"]["irradiance"].as_f64().unwrap();
    for (i, e) in emitters.iter().enumerate() {
        assert_eq!(
            keys(e),
            set(&[
                "index",
                "shape",
                "solid_angle",
                "irradiance",
                "method",
                "visible_solid_angle",
                "visible_solid_angle_error_bound",
                "unoccluded_irradiance"
            ]),
            "{e}"
        );
        assert_eq!(e["index"].as_u64(), Some(i as u64), "index");
        let omega = e["solid_angle"].as_f64().unwrap();
        assert!(
            omega > 0.0 && omega < 2.0 * std::f64::consts::PI,
            "Ω in (0, 2π)"
        );
        sum += e["irradiance"].as_f64().unwrap();
    }
    let total = v["irradiance"].as_f64().unwrap();
    assert!(rel_err(total, sum) < 1e-15, "total {total} = sum {sum}");
    // The cos θ sky of L0 = 0.2 with nothing in the way: E = 2π L0 / 3; the lamps hide
    // some of it.
    let whole = v["sky"]["unoccluded_irradiance"].as_f64().unwrap();
    assert!(
        rel_err(whole, 0.4 * std::f64::consts::PI / 3.0) < 1e-15,
        "sky {whole}"
    );
    let sky = v["sky"]["irradiance"].as_f64().unwrap();
    assert!(sky < whole, "the lamps hide part of the sky: {sky}");
    assert_eq!(v["occlusion"], Value::Bool(true), "occlusion");
}

#[test]
fn eval_json_of_the_reference_square() {
    // E = 4 × Howell's corner factor: with A = B = 1/2 (a = b = 1/2, c = 1),
    // F = [A/√(1+A²) atan(B/√(1+A²)) + B/√(1+B²) atan(A/√(1+B²))] / (2π), E = π · 4F.
    let a: f64 = 0.5;
    let r = (1.0 + a * a).sqrt();
    let want = 4.0 * (2.0 * a / r * (a / r).atan()) / 2.0;
    assert!(
        (want - 0.752_274_688_454_107).abs() < 1e-15,
        "reference value"
    );
    let path = scenes_dir().join("rectangle_light.toml");
    let run = steradian(["eval".as_ref(), path.as_os_str(), "--json".as_ref()]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let v: Value = serde_json::from_str(&run.stdout).unwrap();
    let e = v["irradiance"].as_f64().unwrap();
    assert!(rel_err(e, want) < 1e-14, "E = {e}, want {want}");
    // Ω of the on-axis square: 4 asin(ab / √((a² + 4d²)(b² + 4d²))) = 4 asin(1/5).
    let omega = v["emitters"][0]["solid_angle"].as_f64().unwrap();
    assert!(rel_err(omega, 4.0 * 0.2f64.asin()) < 1e-14, "Ω = {omega}");
}

#[test]
fn eval_table_is_aligned_and_complete() {
    let path = scenes_dir().join("mixed.toml");
    let run = steradian(["eval".as_ref(), path.as_os_str()]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let lines: Vec<&str> = run.stdout.lines().collect();
    // Title, header, four emitters, the sky and the total.
    assert_eq!(lines.len(), 8, "{}", run.stdout);
    let header = lines[1];
    for col in ["#", "shape", "Ω (sr)", "Ω/4π", "E (W/m²)", "method"] {
        assert!(header.contains(col), "header has {col}: {header}");
    }
    // The E column starts at the same character position on every row.
    let col = header.find("E (W/m²)").unwrap();
    let col_chars = header[..col].chars().count();
    for line in &lines[2..] {
        let c: Vec<char> = line.chars().collect();
        assert!(
            c.len() > col_chars && c[col_chars] != ' ' && c[col_chars - 1] == ' ',
            "E column aligned in {line:?}"
        );
    }
    assert!(
        lines[6].contains("sky") && lines[7].contains("total"),
        "sky, total"
    );
}

#[test]
fn eval_table_of_a_sky_only_scene() {
    let f = scene_file(&format!("{HEAD}[sky]\nmodel = \"cos_theta\"\n"));
    let run = steradian(["eval".as_ref(), f.path().as_os_str()]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    assert!(
        run.stdout.contains("sky") && run.stdout.contains("total"),
        "{}",
        run.stdout
    );
    assert!(run.stderr.is_empty(), "quiet stderr");
}

#[test]
fn patch_json_has_the_contract_keys_and_values() {
    let run = steradian([
        "patch", "--theta0", "1", "--dtheta", "0.5", "--phi0", "-0.25", "--dphi", "2", "--json",
    ]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    let v: Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(
        keys(&v),
        set(&["exact", "approx", "rel_error", "h", "w"]),
        "{v}"
    );
    let g = |k: &str| v[k].as_f64().unwrap();
    // No cancellation at these angles: the textbook difference of cosines is exact enough.
    let exact = 2.0 * (1.0f64.cos() - 1.5f64.cos());
    assert!(rel_err(g("exact"), exact) < 1e-14, "exact {}", g("exact"));
    let approx = 1.0f64.sin() * 0.5 * 2.0;
    assert!(rel_err(g("approx"), approx) < 1e-15, "approx");
    assert!(
        rel_err(g("rel_error"), approx / exact - 1.0) < 1e-13,
        "rel_error"
    );
    assert!(g("h").to_bits() == 0.5f64.to_bits(), "h = dθ");
    assert!(rel_err(g("w"), 1.0f64.sin() * 2.0) < 1e-15, "w = sin θ0 dφ");
}

#[test]
fn patch_table_lists_every_quantity() {
    let run = steradian([
        "patch", "--theta0", "0.5", "--dtheta", "0.1", "--phi0", "0", "--dphi", "0.1",
    ]);
    assert_eq!(run.code, Some(0), "{}", run.stderr);
    for q in ["exact", "approx", "rel_error", "h", "w"] {
        assert!(
            run.stdout.lines().any(|l| l.starts_with(q)),
            "row {q}: {}",
            run.stdout
        );
    }
}

#[test]
fn help_and_version_exit_zero_on_stdout() {
    for args in [
        vec!["--help"],
        vec!["-h"],
        vec!["help"],
        vec!["eval", "--help"],
        vec!["patch", "--help"],
        vec!["help", "patch"],
        vec!["--version"],
    ] {
        let run = steradian(&args);
        assert_eq!(run.code, Some(0), "{args:?}: {}", run.stderr);
        assert!(!run.stdout.trim().is_empty(), "{args:?} prints on stdout");
        assert!(run.stderr.is_empty(), "{args:?}: quiet stderr");
    }
    let run = steradian(["--help"]);
    assert!(
        run.stdout.contains("eval") && run.stdout.contains("patch"),
        "help lists the subcommands"
    );
}

/// A malformed input: a scene text (run as `eval FILE`) or a command line.
enum Input {
    Scene(String),
    Args(Vec<String>),
}

fn sc(body: &str) -> Input {
    Input::Scene(body.to_string())
}

fn em(emitter: &str) -> Input {
    Input::Scene(format!("{HEAD}[[emitter]]\n{emitter}\n"))
}

fn args(a: &str) -> Input {
    Input::Args(a.split_whitespace().map(str::to_string).collect())
}

fn patch(a: &str) -> Input {
    args(&format!("patch {a}"))
}

#[allow(clippy::too_many_lines)] // one line per case
fn malformed() -> Vec<(&'static str, Input, &'static str)> {
    let sphere = "shape = \"sphere\"\ncenter = [0, 0, 5]\n";
    let ok_sphere = "[[emitter]]\nshape = \"sphere\"\ncenter = [0, 0, 5]\nradius = 1\n";
    vec![
        (
            "unclosed table header",
            sc("[receiver\npoint = [0, 0, 0]\n"),
            "line 1",
        ),
        (
            "unterminated string",
            sc("title = \"abc\n"),
            "line 1, column",
        ),
        (
            "duplicate key",
            sc(&format!("{HEAD}point = [0, 0, 0]\n")),
            "line 4",
        ),
        ("not TOML at all", sc("{\"receiver\": 1}"), "invalid TOML"),
        ("missing receiver", sc(""), "receiver: missing"),
        ("receiver not a table", sc("receiver = 1\n"), "receiver"),
        (
            "point of 2 numbers",
            sc("[receiver]\npoint = [0, 0]\nnormal = [0, 0, 1]\n"),
            "receiver.point",
        ),
        (
            "point of strings",
            sc("[receiver]\npoint = [\"a\", 0, 0]\nnormal = [0, 0, 1]\n"),
            "receiver.point",
        ),
        (
            "point a number",
            sc("[receiver]\npoint = 0\nnormal = [0, 0, 1]\n"),
            "receiver.point",
        ),
        (
            "zero normal",
            sc("[receiver]\npoint = [0, 0, 0]\nnormal = [0, 0, 0]\n"),
            "receiver.normal",
        ),
        (
            "nan normal",
            sc("[receiver]\npoint = [0, 0, 0]\nnormal = [nan, 0, 1]\n"),
            "receiver.normal",
        ),
        (
            "inf point",
            sc("[receiver]\npoint = [0, inf, 0]\nnormal = [0, 0, 1]\n"),
            "receiver.point",
        ),
        (
            "missing normal",
            sc("[receiver]\npoint = [0, 0, 0]\n"),
            "receiver.normal",
        ),
        (
            "unknown receiver field",
            sc(&format!("{HEAD}colour = \"red\"\n")),
            "receiver.colour",
        ),
        (
            "unknown top-level field",
            sc(&format!("lights = 3\n{HEAD}")),
            "lights",
        ),
        (
            "title not a string",
            sc(&format!("title = 3\n{HEAD}")),
            "title",
        ),
        (
            "sky without model",
            sc(&format!("{HEAD}[sky]\nradiance = 1\n")),
            "sky.model",
        ),
        (
            "unknown sky model",
            sc(&format!("{HEAD}[sky]\nmodel = \"cloudy\"\n")),
            "sky.model",
        ),
        (
            "half_angle on uniform sky",
            sc(&format!(
                "{HEAD}[sky]\nmodel = \"uniform\"\nhalf_angle = 0.3\n"
            )),
            "sky.half_angle",
        ),
        (
            "cap without half_angle",
            sc(&format!("{HEAD}[sky]\nmodel = \"cap\"\n")),
            "sky.half_angle",
        ),
        (
            "negative half_angle",
            sc(&format!(
                "{HEAD}[sky]\nmodel = \"cap\"\nhalf_angle = -0.3\n"
            )),
            "sky.half_angle",
        ),
        (
            "half_angle above pi",
            sc(&format!("{HEAD}[sky]\nmodel = \"cap\"\nhalf_angle = 4\n")),
            "sky.half_angle",
        ),
        (
            "negative sky radiance",
            sc(&format!(
                "{HEAD}[sky]\nmodel = \"uniform\"\nradiance = -1\n"
            )),
            "sky.radiance",
        ),
        (
            "infinite sky radiance",
            sc(&format!(
                "{HEAD}[sky]\nmodel = \"uniform\"\nradiance = inf\n"
            )),
            "sky.radiance",
        ),
        (
            "emitter without shape",
            em("radius = 1"),
            "emitter[0].shape",
        ),
        (
            "unknown shape",
            em("shape = \"cube\""),
            "emitter[0].shape: unknown shape \"cube\"",
        ),
        ("shape not a string", em("shape = 1"), "emitter[0].shape"),
        (
            "misspelt field",
            em(&format!("{sphere}radus = 1")),
            "emitter[0].radus: unknown field",
        ),
        (
            "field of another shape",
            em("shape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0, 1], [0, 1, 1]]\nradius = 1"),
            "emitter[0].radius",
        ),
        (
            "triangle with 4 vertices",
            em("shape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]"),
            "emitter[0].vertices",
        ),
        (
            "collinear triangle",
            em("shape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0, 1], [2, 0, 1]]"),
            "emitter[0].vertices",
        ),
        (
            "nan vertex",
            em("shape = \"triangle\"\nvertices = [[0, 0, 1], [1, nan, 1], [0, 1, 1]]"),
            "emitter[0].vertices[1]",
        ),
        (
            "vertex of 2 numbers",
            em("shape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0], [0, 1, 1]]"),
            "emitter[0].vertices[1]",
        ),
        (
            "polygon of 2 vertices",
            em("shape = \"polygon\"\nvertices = [[0, 0, 1], [1, 0, 1]]"),
            "emitter[0].vertices",
        ),
        (
            "non-planar polygon",
            em("shape = \"polygon\"\nvertices = [[0, 0, 1], [1, 0, 1], [1, 1, 1.5], [0, 1, 1]]"),
            "emitter[0].vertices: not planar",
        ),
        (
            "non-convex polygon",
            em(
                "shape = \"polygon\"\nvertices = [[0, 0, 1], [2, 0, 1], [1, 0.5, 1], [2, 2, 1], [0, 2, 1]]",
            ),
            "emitter[0].vertices: not convex",
        ),
        (
            "self-intersecting polygon",
            em(
                "shape = \"polygon\"\nvertices = [[1, 0, 1], [-0.8090169943749473, 0.5877852522924732, 1], [0.30901699437494745, -0.9510565162951535, 1], [0.30901699437494745, 0.9510565162951535, 1], [-0.8090169943749473, -0.5877852522924732, 1]]",
            ),
            "emitter[0].vertices: self-intersecting",
        ),
        (
            "repeated polygon vertex",
            em("shape = \"polygon\"\nvertices = [[0, 0, 1], [1, 0, 1], [1, 0, 1], [0, 1, 1]]"),
            "emitter[0].vertices",
        ),
        (
            "vertices not an array",
            em("shape = \"polygon\"\nvertices = 3"),
            "emitter[0].vertices",
        ),
        (
            "edges not perpendicular",
            em("shape = \"rectangle\"\ncorner = [0, 0, 1]\nedges = [[1, 0, 0], [1, 1, 0]]"),
            "emitter[0].edges",
        ),
        (
            "zero edge",
            em("shape = \"rectangle\"\ncorner = [0, 0, 1]\nedges = [[1, 0, 0], [0, 0, 0]]"),
            "emitter[0].edges",
        ),
        (
            "one edge only",
            em("shape = \"rectangle\"\ncorner = [0, 0, 1]\nedges = [[1, 0, 0]]"),
            "emitter[0].edges",
        ),
        (
            "rectangle without corner",
            em("shape = \"rectangle\"\nedges = [[1, 0, 0], [0, 1, 0]]"),
            "emitter[0].corner",
        ),
        (
            "zero disk radius",
            em("shape = \"disk\"\ncenter = [0, 0, 1]\nnormal = [0, 0, 1]\nradius = 0"),
            "emitter[0].radius",
        ),
        (
            "negative disk radius",
            em("shape = \"disk\"\ncenter = [0, 0, 1]\nnormal = [0, 0, 1]\nradius = -2"),
            "emitter[0].radius: must be > 0 (got -2)",
        ),
        (
            "zero disk normal",
            em("shape = \"disk\"\ncenter = [0, 0, 1]\nnormal = [0, 0, 0]\nradius = 1"),
            "emitter[0].normal",
        ),
        (
            "disk without radius",
            em("shape = \"disk\"\ncenter = [0, 0, 1]\nnormal = [0, 0, 1]"),
            "emitter[0].radius: missing",
        ),
        (
            "negative sphere radius, third emitter",
            sc(&format!(
                "{HEAD}{ok_sphere}{ok_sphere}[[emitter]]\n{sphere}radius = -1\n"
            )),
            "emitter[2].radius: must be > 0 (got -1)",
        ),
        (
            "nan sphere radius",
            em(&format!("{sphere}radius = nan")),
            "emitter[0].radius",
        ),
        (
            "negative radiance",
            em(&format!("{sphere}radius = 1\nradiance = -1")),
            "emitter[0].radiance",
        ),
        (
            "radiance a string",
            em(&format!("{sphere}radius = 1\nradiance = \"bright\"")),
            "emitter[0].radiance",
        ),
        (
            "two_sided a string",
            em(&format!("{sphere}radius = 1\ntwo_sided = \"yes\"")),
            "emitter[0].two_sided",
        ),
        (
            "receiver on a rectangle",
            em("shape = \"rectangle\"\ncorner = [-1, -1, 0]\nedges = [[2, 0, 0], [0, 2, 0]]"),
            "emitter[0]: receiver lies on the emitter",
        ),
        (
            "receiver on a triangle corner",
            em("shape = \"triangle\"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]"),
            "emitter[0]: receiver lies on the emitter",
        ),
        (
            "receiver on a disk rim",
            em("shape = \"disk\"\ncenter = [0, 1, 0]\nnormal = [0, 0, 5]\nradius = 1"),
            "emitter[0]: receiver lies on the emitter",
        ),
        (
            "receiver inside a sphere",
            em("shape = \"sphere\"\ncenter = [0, 0, 0.5]\nradius = 1"),
            "emitter[0]: receiver is inside the sphere",
        ),
        (
            "receiver just inside a sphere (touching is legal)",
            em("shape = \"sphere\"\ncenter = [0, 0, 2]\nradius = 2.0000001"),
            "emitter[0]: receiver is inside the sphere",
        ),
        (
            "triangle beyond the coordinate range",
            em("shape = \"triangle\"\nvertices = [[0, 0, 1], [1e200, 0, 1], [0, 1, 1]]"),
            "emitter[0].vertices: coordinates beyond 1e150 are not supported",
        ),
        (
            "disk too small to have an area",
            em("shape = \"disk\"\ncenter = [0, 0, 1]\nnormal = [0, 0, 1]\nradius = 1e-200"),
            "emitter[0].radius: too small (area below 1e-300)",
        ),
        (
            "sky radiance whose irradiance overflows",
            sc(&format!(
                "{HEAD}[sky]\nmodel = \"uniform\"\nradiance = 1.7e308\n"
            )),
            "sky.radiance: too large",
        ),
        (
            "emitter not an array of tables",
            sc(&format!("{HEAD}emitter = 5\n")),
            "emitter",
        ),
        (
            "emitter a single table",
            sc(&format!("{HEAD}[emitter]\nshape = \"sphere\"\n")),
            "emitter",
        ),
        ("unknown subcommand", args("frobnicate"), "frobnicate"),
        ("no subcommand", args(""), "subcommand"),
        ("eval without a file", args("eval"), "SCENE"),
        (
            "eval with an unknown flag",
            args("eval x.toml --xml"),
            "--xml",
        ),
        (
            "eval of a directory",
            Input::Args(vec!["eval".into(), scenes_dir().display().to_string()]),
            "scenes",
        ),
        (
            "theta0 not a number",
            patch("--theta0 abc --dtheta 0.1 --phi0 0 --dphi 0.1"),
            "--theta0",
        ),
        (
            "missing --dphi",
            patch("--theta0 0.1 --dtheta 0.1 --phi0 0"),
            "--dphi",
        ),
        (
            "dtheta zero",
            patch("--theta0 0.1 --dtheta 0 --phi0 0 --dphi 0.1"),
            "--dtheta",
        ),
        (
            "dtheta negative",
            patch("--theta0 0.1 --dtheta -0.1 --phi0 0 --dphi 0.1"),
            "--dtheta",
        ),
        (
            "theta0 above pi",
            patch("--theta0 3.2 --dtheta 0.1 --phi0 0 --dphi 0.1"),
            "--theta0",
        ),
        (
            "theta0 negative",
            patch("--theta0 -0.1 --dtheta 0.1 --phi0 0 --dphi 0.1"),
            "--theta0",
        ),
        (
            "theta0 nan",
            patch("--theta0 nan --dtheta 0.1 --phi0 0 --dphi 0.1"),
            "--theta0",
        ),
        (
            "phi0 infinite",
            patch("--theta0 0.1 --dtheta 0.1 --phi0 inf --dphi 0.1"),
            "--phi0",
        ),
        (
            "dphi above 2 pi",
            patch("--theta0 0.1 --dtheta 0.1 --phi0 0 --dphi 7"),
            "--dphi",
        ),
        (
            "dphi zero",
            patch("--theta0 0.1 --dtheta 0.1 --phi0 0 --dphi 0"),
            "--dphi",
        ),
        (
            "patch past the south pole",
            patch("--theta0 3 --dtheta 0.5 --phi0 0 --dphi 0.1"),
            "--dtheta",
        ),
        (
            "unknown patch flag",
            patch("--theta0 0.1 --dtheta 0.1 --phi0 0 --dphi 0.1 --radius 2"),
            "--radius",
        ),
    ]
}

#[test]
fn malformed_inputs_exit_2_with_one_line_naming_the_field() {
    let cases = malformed();
    assert!(
        cases.len() >= 40,
        "at least 40 malformed inputs ({})",
        cases.len()
    );
    let mut failures = Vec::new();
    for (what, input, want) in cases {
        let (run, _file) = match input {
            Input::Scene(text) => {
                let f = scene_file(&text);
                let run = steradian(["eval".as_ref(), f.path().as_os_str()]);
                (run, Some(f))
            }
            Input::Args(a) => (steradian(&a), None),
        };
        let lines: Vec<&str> = run.stderr.lines().collect();
        let ok = run.code == Some(2)
            && run.stdout.is_empty()
            && lines.len() == 1
            && run.stderr.ends_with('\n')
            && lines[0].starts_with("steradian: ")
            && lines[0].len() > "steradian: ".len()
            && lines[0].contains(want);
        if !ok {
            failures.push(format!(
                "{what}: exit {:?}, stdout {:?}, stderr {:?}, want {want:?}",
                run.code, run.stdout, run.stderr
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn missing_file_names_the_path() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("no_such_scene.toml");
    let run = steradian(["eval".as_ref(), path.as_os_str()]);
    assert_eq!(run.code, Some(2), "exit 2");
    assert!(run.stdout.is_empty(), "nothing on stdout");
    assert_eq!(run.stderr.lines().count(), 1, "one line: {}", run.stderr);
    assert!(
        run.stderr.contains(&path.display().to_string()),
        "names the path: {}",
        run.stderr
    );
}

#[test]
fn syntax_error_reports_line_and_column_on_one_line() {
    let f = scene_file(&format!("{HEAD}[sky]\nmodel = \"uniform\nradiance = 1\n"));
    let run = steradian(["eval".as_ref(), f.path().as_os_str()]);
    assert_eq!(run.code, Some(2), "exit 2");
    assert_eq!(run.stderr.lines().count(), 1, "one line: {}", run.stderr);
    assert!(
        run.stderr.starts_with("steradian: line 5, column "),
        "line 5: {}",
        run.stderr
    );
}
