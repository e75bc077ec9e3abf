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
    // (As shown: the unit joined to the value by a non-breaking space.)
    let shown = steradian_app::format::keep_together(&readout_text("ω", &omega, "ср"), "ср");
    assert!(
        h.query_all_by_label(&shown).next().is_some(),
        "ω readout of the loaded scene"
    );
    assert!(
        h.query_all_by_label("сцена загружена").next().is_some(),
        "the status line says the scene was loaded"
    );
}

/// "Load scene" from a file goes through the core's bounded read: a FIFO, `/dev/zero`, a
/// folder and a file over the cap are refused at once with the core's one line (no frame
/// waits on them, nothing past the cap is read), and no lesson changes; a good file loads.
#[cfg(unix)]
#[test]
fn scene_files_that_block_or_are_huge_are_refused_at_once() {
    let Some(mut h) = harness("scene_file_limits", "solid_angle") else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("steradian-scene-file-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary folder");
    let fifo = dir.join("scene.fifo");
    let _ = std::fs::remove_file(&fifo);
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo runs");
    assert!(made.success(), "mkfifo made the FIFO");
    let huge = dir.join("huge.toml");
    let cap = steradian::scene::MAX_SCENE_BYTES;
    // A valid comment line repeated past the cap: only the size can refuse it.
    let line = "# padding\n";
    let copies = usize::try_from(cap).expect("cap fits") / line.len() + 1;
    std::fs::write(&huge, line.repeat(copies)).expect("huge file");
    let before = lesson_scene(&h);
    let refused = [
        fifo.display().to_string(),
        "/dev/zero".to_owned(),
        dir.display().to_string(),
        huge.display().to_string(),
    ];
    for path in &refused {
        let started = std::time::Instant::now();
        assert!(!h.state_mut().load_scene_file(path), "{path} is refused");
        assert!(
            started.elapsed() < std::time::Duration::from_secs(5),
            "{path}: refused at once, not after reading it"
        );
        let want = Scene::from_path(path)
            .expect_err("the core refuses it")
            .to_string();
        assert!(want.starts_with(path.as_str()), "names the path: {want}");
        assert!(!want.contains('\n'), "one line: {want:?}");
        h.run();
        assert!(
            h.query_all_by_label(&want).next().is_some(),
            "the status line shows {want:?}"
        );
        assert_eq!(lesson_scene(&h), before, "the lesson's scene is unchanged");
    }
    let good = dir.join("good.toml");
    std::fs::write(&good, DISK.replace("RADIUS", "0.5").replace("EXTRA", "")).expect("file");
    assert!(
        h.state_mut().load_scene_file(&good.display().to_string()),
        "a good file loads"
    );
    assert_ne!(lesson_scene(&h), before, "and changes the lesson's scene");
    let _ = std::fs::remove_dir_all(&dir);
}
