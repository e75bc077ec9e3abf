//! Unit tests of the scene format.
// Tests unwrap known-good inputs and compare exactly representable values exactly.
#![allow(clippy::unwrap_used, clippy::float_cmp, clippy::too_many_lines)]

use super::read::line_column;
use super::*;
use crate::Error;

const HEAD: &str = "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n";

fn err(text: &str) -> String {
    Scene::from_toml_str(text).unwrap_err().to_string()
}

fn with(emitter: &str) -> String {
    format!("{HEAD}[[emitter]]\n{emitter}\n")
}

#[test]
fn parses_every_shape_with_defaults() {
    let text = format!(
        "{HEAD}\
         [[emitter]]\nshape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0, 1], [0, 1, 1]]\n\
         [[emitter]]\nshape = \"polygon\"\nvertices = [[0, 0, 2], [1, 0, 2], [1, 1, 2], [0, 1, 2]]\nradiance = 2\n\
         [[emitter]]\nshape = \"rectangle\"\ncorner = [0, 0, 3]\nedges = [[1, 0, 0], [0, 2, 0]]\ntwo_sided = false\n\
         [[emitter]]\nshape = \"disk\"\ncenter = [0, 0, 4]\nnormal = [0, 0, -3]\nradius = 0.5\n\
         [[emitter]]\nshape = \"sphere\"\ncenter = [0, 0, 5]\nradius = 1\n"
    );
    let s = Scene::from_toml_str(&text).unwrap();
    let names: Vec<&str> = s.emitters().iter().map(|e| e.shape().name()).collect();
    assert_eq!(
        names,
        ["triangle", "polygon", "rectangle", "disk", "sphere"],
        "shapes in file order"
    );
    let r: Vec<f64> = s.emitters().iter().map(Emitter::radiance).collect();
    assert_eq!(r, [1.0, 2.0, 1.0, 1.0, 1.0], "radiance defaults to 1");
    let two: Vec<bool> = s.emitters().iter().map(Emitter::two_sided).collect();
    assert_eq!(
        two,
        [true, true, false, true, true],
        "two_sided defaults to true"
    );
    let Shape::Disk(d) = s.emitters()[3].shape() else {
        panic!("emitter 3 is a disk");
    };
    assert_eq!(d.normal(), -DVec3::Z, "disk normal is normalised");
    assert!(s.sky().is_none(), "no sky");
    assert_eq!(s.title, None, "no title");
}

#[test]
fn sky_models_and_defaults() {
    let s = Scene::from_toml_str(&format!("{HEAD}[sky]\nmodel = \"uniform\"\n")).unwrap();
    assert_eq!(
        s.sky().map(|k| (k.model(), k.radiance())),
        Some((SkyModel::Uniform, 1.0)),
        "L0 defaults to 1"
    );
    let s = Scene::from_toml_str(&format!(
        "{HEAD}[sky]\nmodel = \"cap\"\nhalf_angle = 0.3\nradiance = 2\n"
    ))
    .unwrap();
    assert_eq!(
        s.sky().map(Sky::model),
        Some(SkyModel::Cap { half_angle: 0.3 }),
        "cap"
    );
    let s = Scene::from_toml_str(&format!("{HEAD}[sky]\nmodel = \"cos_theta\"\n")).unwrap();
    assert_eq!(s.sky().map(Sky::model), Some(SkyModel::CosTheta), "cos");
}

#[test]
fn empty_scene_evaluates_to_zero() {
    let s = Scene::from_toml_str(HEAD).unwrap();
    let e = s.evaluate().unwrap();
    assert!(e.emitters.is_empty() && e.sky.is_none(), "nothing");
    assert_eq!(e.irradiance, 0.0, "E = 0");
}

#[test]
fn round_trip_is_exact() {
    let text = concat!(
        "title = \"A \\\"quoted\\\" title\"\ndescription = \"line one\\nline two\\t\\\\\"\n",
        "[receiver]\npoint = [0.1, -2e-300, 1e300]\nnormal = [0.1, 0.2, 0.3]\n",
        "[sky]\nmodel = \"cap\"\nhalf_angle = 0.30000000000000004\nradiance = 3\n",
        "[[emitter]]\nshape = \"triangle\"\nvertices = [[0.1, 0.7, 1], [1.3, 1e-17, 1], [0, 1, 1.0000000000000002]]\n",
        "[[emitter]]\nshape = \"polygon\"\nvertices = [[0, 0, 2], [1, 0, 2], [1, 1, 2], [0, 1, 2], [-0.5, 0.5, 2]]\n",
        "[[emitter]]\nshape = \"rectangle\"\ncorner = [0, 0, 3]\nedges = [[1, 0, 0], [0, 2, 0]]\ntwo_sided = false\n",
        "[[emitter]]\nshape = \"disk\"\ncenter = [0, 0, 4]\nnormal = [0.3, 0.1, -0.7]\nradius = 0.1\n",
        "[[emitter]]\nshape = \"sphere\"\ncenter = [0, 0, 5]\nradius = 1\nradiance = 0.2\n"
    );
    let s = Scene::from_toml_str(text).unwrap();
    let out = s.to_toml_string();
    let t = Scene::from_toml_str(&out).unwrap();
    assert_eq!(t, s, "round trip:\n{out}");
    assert_eq!(t.to_toml_string(), out, "stable text");
    assert_eq!(
        t.receiver_normal_as_written(),
        DVec3::new(0.1, 0.2, 0.3),
        "normal as written"
    );
    assert_eq!(t.title.as_deref(), Some("A \"quoted\" title"), "title");
    assert_eq!(
        t.description.as_deref(),
        Some("line one\nline two\t\\"),
        "description"
    );
    // A scene built in code round-trips too.
    let u = Scene::unit_square();
    assert_eq!(
        Scene::from_toml_str(&u.to_toml_string()).unwrap(),
        u,
        "unit square"
    );
}

#[test]
fn unit_square_is_the_reference_scene() {
    let u = Scene::unit_square();
    assert_eq!(u.receiver().point(), DVec3::ZERO, "origin");
    assert_eq!(u.receiver().normal(), DVec3::Z, "+Z");
    let e = &u.emitters()[0];
    assert_eq!(e.shape().normal(), Some(-DVec3::Z), "facing down");
    assert_eq!(e.shape().area(), 1.0, "unit area");
    let v = e.shape().polygon_vertices().unwrap();
    let c = v.iter().copied().sum::<DVec3>() / 4.0;
    assert_eq!(c, DVec3::Z, "centred at (0, 0, 1)");
}

#[test]
fn field_errors_name_the_path() {
    let cases: Vec<(String, &str)> = vec![
        (String::new(), "receiver: missing"),
        (
            "[receiver]\npoint = [0, 0]\nnormal = [0, 0, 1]\n".to_string(),
            "receiver.point: expected an array of 3 numbers",
        ),
        (
            "[receiver]\npoint = [0, 0, 0]\nnormal = [0, 0, 0]\n".to_string(),
            "receiver.normal: must be non-zero",
        ),
        (
            "[receiver]\npoint = [0, 0, 0]\n".to_string(),
            "receiver.normal: missing",
        ),
        (
            format!("{HEAD}[sky]\nmodel = \"uniform\"\nhalf_angle = 0.3\n"),
            "sky.half_angle: only for model = \"cap\"",
        ),
        (
            with("shape = \"sphere\"\ncenter = [0, 0, 5]\nradius = -1"),
            "emitter[0].radius: must be > 0 (got -1)",
        ),
        (
            with("shape = \"sphere\"\ncenter = [0, 0, 5]\nradus = 1"),
            "emitter[0].radus: unknown field",
        ),
        (
            with("shape = \"sphere\"\ncenter = [0, 0, 5]"),
            "emitter[0].radius: missing",
        ),
        (
            with("shape = \"cube\""),
            "emitter[0].shape: unknown shape \"cube\" (expected triangle, polygon, rectangle, disk or sphere)",
        ),
        (
            with("shape = \"sphere\"\ncenter = [0, 0, 0.5]\nradius = 1"),
            "emitter[0]: receiver is inside the sphere",
        ),
        (
            with("shape = \"sphere\"\ncenter = [0, 0, 0.999999]\nradius = 1"),
            "emitter[0]: receiver is inside the sphere",
        ),
        (
            with("shape = \"rectangle\"\ncorner = [-1, -1, 0]\nedges = [[2, 0, 0], [0, 2, 0]]"),
            "emitter[0]: receiver lies on the emitter",
        ),
        (
            with("shape = \"triangle\"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]"),
            "emitter[0]: receiver lies on the emitter",
        ),
        (
            with("shape = \"disk\"\ncenter = [1, 0, 0]\nnormal = [0, 0, 1]\nradius = 1"),
            "emitter[0]: receiver lies on the emitter",
        ),
        (
            with("shape = \"disk\"\ncenter = [0, 0, 1]\nnormal = [0, 0, 1]\nradius = true"),
            "emitter[0].radius: expected a number (got boolean)",
        ),
        (
            with("shape = \"disk\"\ncenter = [0, 0, 1]\nnormal = [0, 0, 1]\nradius = nan"),
            "emitter[0].radius: must be finite (got NaN)",
        ),
        (
            with("shape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0, 1], [2, 0, 1]]"),
            "emitter[0].vertices: collinear (zero area)",
        ),
        (
            with("shape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0, 1], [0, 1]]"),
            "emitter[0].vertices[2]: expected an array of 3 numbers",
        ),
        (
            with("shape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0, 1], [2, 0, 1]]\nradius = 1"),
            "emitter[0].radius: unknown field for shape \"triangle\"",
        ),
        (
            with("shape = \"sphere\"\ncenter = [0, 0, 5]\nradius = 1\ntwo_sided = 1"),
            "emitter[0].two_sided: expected true or false (got integer)",
        ),
        (
            format!("{HEAD}colour = 1\n"),
            "receiver.colour: unknown field",
        ),
        (format!("colour = 1\n{HEAD}"), "colour: unknown field"),
        (
            format!("{HEAD}[emitter]\nshape = \"sphere\"\n"),
            "emitter: expected an array of tables [[emitter]] (got table)",
        ),
    ];
    for (text, want) in cases {
        assert_eq!(err(&text), want, "for\n{text}");
    }
    // The receiver just off a planar emitter is fine.
    assert!(
        Scene::from_toml_str(&with(
            "shape = \"rectangle\"\ncorner = [-1, -1, 1e-9]\nedges = [[2, 0, 0], [0, 2, 0]]"
        ))
        .is_ok(),
        "1e-9 above is not on"
    );
    // In the plane but outside is fine.
    assert!(
        Scene::from_toml_str(&with(
            "shape = \"rectangle\"\ncorner = [1, 1, 0]\nedges = [[2, 0, 0], [0, 2, 0]]"
        ))
        .is_ok(),
        "in the plane, outside"
    );
}

#[test]
fn syntax_errors_have_line_and_column_on_one_line() {
    let e = Scene::from_toml_str("[receiver]\npoint = [0, 0, 0\n").unwrap_err();
    let Error::Syntax { location, reason } = &e else {
        panic!("not a syntax error: {e}");
    };
    assert!(location.starts_with("line "), "{location}");
    assert!(location.contains(", column "), "{location}");
    assert!(
        !reason.is_empty() && !e.to_string().contains('\n'),
        "one line: {e}"
    );
    let e = Scene::from_toml_str("[receiver]\n[receiver]\n").unwrap_err();
    assert!(
        e.to_string().starts_with("line 2, column "),
        "duplicate table at line 2: {e}"
    );
    assert_eq!(line_column("ab\ncdé\nf", 7), "line 2, column 4", "chars");
}

#[test]
fn integers_are_accepted_as_numbers() {
    let s = Scene::from_toml_str("[receiver]\npoint = [0x10, 0o7, -1_000]\nnormal = [0, 0, 1]\n")
        .unwrap();
    assert_eq!(s.receiver().point(), DVec3::new(16.0, 7.0, -1000.0), "ints");
}

#[test]
fn occluders_parse_round_trip_and_name_their_fields() {
    let text = format!(
        "{HEAD}[[emitter]]\nshape = \"sphere\"\ncenter = [0, 0, 5]\nradius = 1\n\
         [[occluder]]\nshape = \"rectangle\"\ncorner = [0, -1, 1]\nedges = [[1, 0, 0], [0, 2, 0]]\n\
         [[occluder]]\nshape = \"disk\"\ncenter = [0, 0, 2]\nnormal = [0, 0, 3]\nradius = 0.5\n"
    );
    let s = Scene::from_toml_str(&text).unwrap();
    let names: Vec<&str> = s.occluders().iter().map(Shape::name).collect();
    assert_eq!(names, ["rectangle", "disk"], "occluders in file order");
    assert_eq!(
        Scene::from_toml_str(&s.to_toml_string()).unwrap(),
        s,
        "occluders survive a write and a read, the disk normal as written"
    );
    assert!(
        s.to_toml_string().contains("normal = [0.0, 0.0, 3.0]"),
        "disk occluder normal written as given"
    );
    let bad = format!(
        "{HEAD}[[occluder]]\nshape = \"sphere\"\ncenter = [0, 0, 5]\nradius = 1\nradiance = 2\n"
    );
    assert_eq!(
        err(&bad),
        "occluder[0].radiance: unknown field",
        "occluders emit nothing"
    );
    let on = format!(
        "{HEAD}[[occluder]]\nshape = \"rectangle\"\ncorner = [-1, -1, 0]\nedges = [[2, 0, 0], [0, 2, 0]]\n"
    );
    assert_eq!(
        err(&on),
        "occluder[0]: receiver lies on the occluder",
        "placement is checked for occluders too"
    );
    assert_eq!(
        err(&format!("occluder = 3\n{HEAD}")),
        "occluder: expected an array of tables [[occluder]] (got integer)",
        "occluder must be an array of tables"
    );
    let built = Scene::unit_square()
        .with_occluders(vec![Shape::Sphere(
            crate::geometry::Sphere::new(DVec3::new(0.0, 0.0, 0.5), 0.1).unwrap(),
        )])
        .unwrap();
    assert_eq!(built.occluders().len(), 1, "with_occluders adds one");
    let inside = Scene::unit_square().with_occluders(vec![Shape::Sphere(
        crate::geometry::Sphere::new(DVec3::ZERO, 0.1).unwrap(),
    )]);
    assert_eq!(
        inside.unwrap_err().to_string(),
        "occluder[0]: receiver is inside the sphere",
        "with_occluders checks placement"
    );
}

#[test]
fn with_receiver_equals_the_scene_built_anew_and_refuses_the_same_receivers() {
    for name in Scene::preset_names() {
        let scene = Scene::preset(name).unwrap();
        let n = scene.receiver().normal();
        for offset in [
            DVec3::ZERO,
            DVec3::new(0.3, -0.2, 0.0),
            DVec3::new(-1.1, 0.7, 0.05),
        ] {
            let p = scene.receiver().point() + offset;
            let r = Receiver::new(p, n).unwrap();
            let anew = Scene::new(r, scene.sky().copied(), scene.emitters().to_vec())
                .and_then(|s| s.with_occluders(scene.occluders().to_vec()));
            let moved = scene.with_receiver(r);
            match (anew, moved) {
                (Ok(a), Ok(m)) => {
                    assert_eq!(m.receiver(), a.receiver(), "{name} at {p}");
                    let (ea, em) = (a.evaluate().unwrap(), m.evaluate().unwrap());
                    assert_eq!(ea.irradiance, em.irradiance, "{name} at {p}");
                }
                (Err(a), Err(m)) => assert_eq!(a.to_string(), m.to_string(), "{name} at {p}"),
                (a, m) => panic!("{name} at {p}: built anew {a:?}, moved {m:?}"),
            }
        }
    }
    // A receiver on the occluder (the blocker preset's card) is refused by name.
    let scene = Scene::preset("blocker").unwrap();
    let Shape::Rectangle(card) = &scene.occluders()[0] else {
        panic!("the blocker is a rectangle");
    };
    let [e1, e2] = card.edges();
    let on = Receiver::new(card.corner() + 0.5 * (e1 + e2), DVec3::Z).unwrap();
    assert_eq!(
        scene.with_receiver(on).unwrap_err().to_string(),
        "occluder[0]: receiver lies on the occluder"
    );
}
