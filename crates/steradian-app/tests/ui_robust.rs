//! UI tests of "Load scene (TOML)": a malformed scene shows the core's one-line message
//! in the status line and leaves the lesson's scene as it was; a good one is applied.

mod common;
use common as gpu;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use glam::DVec3;
use steradian::scene::Scene;
use steradian_app::SteradianApp;
use steradian_app::format::readout_text;

fn harness(test: &str, lesson: &str) -> Option<Harness<'static, SteradianApp>> {
    gpu::app(test, lesson)
}

/// The open lesson's scene as TOML (the lesson's whole state that a scene sets).
fn lesson_scene(h: &Harness<'_, SteradianApp>) -> String {
    h.state()
        .lesson()
        .scene()
        .expect("the lesson has a scene")
        .expect("the lesson's scene is valid")
        .to_toml_string()
}

const DISK: &str = "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n\n\
    [[emitter]]\nshape = \"disk\"\ncenter = [0.25, 0.0, 2.0]\nnormal = [0.0, 0.0, -1.0]\n\
    radius = RADIUS\nradiance = 1.0\nEXTRA\n";

#[test]
fn malformed_scene_shows_the_core_message_and_keeps_the_lesson() {
    let Some(mut h) = harness("malformed_scene", "solid_angle") else {
        return;
    };
    let before = lesson_scene(&h);
    let bad = [
        DISK.replace("RADIUS", "nan").replace("EXTRA", ""),
        DISK.replace("RADIUS", "1.0").replace("EXTRA", "colour = 3"),
        DISK.replace("RADIUS", "-2.0").replace("EXTRA", ""),
        "[receiver\npoint = [0, 0".to_owned(),
    ];
    for text in &bad {
        let want = Scene::from_toml_str(text)
            .expect_err("the core refuses this scene")
            .to_string();
        assert!(!want.contains('\n'), "one-line message: {want:?}");
        assert!(
            !h.state_mut().load_scene_text(text),
            "no lesson takes a malformed scene"
        );
        h.run();
        assert!(
            h.query_all_by_label(&want).next().is_some(),
            "the status line shows the core's message {want:?}"
        );
        assert_eq!(lesson_scene(&h), before, "the lesson's scene is unchanged");
    }
    // The NaN radius and the unknown field are named by the core's messages.
    let nan = Scene::from_toml_str(&DISK.replace("RADIUS", "nan").replace("EXTRA", ""))
        .expect_err("NaN radius")
        .to_string();
    assert!(nan.contains("radius"), "names the field: {nan}");
    let unknown =
        Scene::from_toml_str(&DISK.replace("RADIUS", "1.0").replace("EXTRA", "colour = 3"))
            .expect_err("unknown field")
            .to_string();
    assert!(unknown.contains("colour"), "names the field: {unknown}");
}

#[test]
fn good_scene_is_applied_like_a_preset() {
    let Some(mut h) = harness("good_scene", "solid_angle") else {
        return;
    };
    let text = DISK.replace("RADIUS", "0.5").replace("EXTRA", "");
    let scene = Scene::from_toml_str(&text).expect("a valid scene");
    let before = lesson_scene(&h);
    assert!(h.state_mut().load_scene_text(&text), "the lesson takes it");
    h.run();
    h.run();
    assert_eq!(
        h.state().lesson().id(),
        "solid_angle",
        "the lesson stays open"
    );
    let after = h.state().lesson().scene().expect("a scene").expect("valid");
    assert_ne!(after.to_toml_string(), before, "the scene changed");
    assert_eq!(
        after.emitters()[0].shape(),
        scene.emitters()[0].shape(),
        "the lesson shows the loaded shape"
    );
    assert_eq!(
        after.receiver().point(),
        scene.receiver().point(),
        "and the loaded receiver point"
    );
    // The readout is the core's solid angle of the loaded disk.
    let omega = steradian::solid_angle::of_shape(DVec3::ZERO, scene.emitters()[0].shape());
    assert!(
        h.query_all_by_label(&readout_text("ω", &omega, "ср"))
            .next()
            .is_some(),
        "ω readout of the loaded scene"
    );
    assert!(
        h.query_all_by_label("сцена загружена").next().is_some(),
        "the status line says the scene was loaded"
    );
}
