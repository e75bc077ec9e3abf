//! UI tests with the wgpu renderer (`egui_kittest`): every lesson renders (snapshot per
//! lesson), controls change the readouts to the core's values, `PageDown` moves on, the
//! language switch changes the texts, and a corrupt saved state falls back to defaults.

mod common;
use common as gpu;

use eframe::egui;
use eframe::egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use glam::{DVec2, DVec3};
use steradian_app::format::readout_text;
use steradian_app::i18n::Lang;
use steradian_app::lessons;
use steradian_app::{Options, SteradianApp};

fn harness(test: &str, lesson: &str) -> Option<Harness<'static, SteradianApp>> {
    gpu::app(test, lesson)
}

use gpu::assert_label;

#[test]
fn every_lesson_renders_a_snapshot() {
    let ids: Vec<&str> = lessons::registry().iter().map(|l| l.id()).collect();
    let mut failures = Vec::new();
    for id in ids {
        let Some(mut h) = harness("every_lesson_renders_a_snapshot", id) else {
            return;
        };
        assert_eq!(h.state().lesson().id(), id, "--lesson {id} opens it");
        if let Err(e) = h.try_snapshot(format!("lesson_{id}")) {
            failures.push(format!("{id}: {e}"));
        }
    }
    assert!(failures.is_empty(), "snapshot differences: {failures:#?}");
}

#[test]
fn plane_angle_slider_changes_readout_to_core_value() {
    let Some(mut h) = harness("plane_angle_slider", "plane_angle") else {
        return;
    };
    h.get_by_role_and_label(Role::Slider, "r")
        .set_value_accesskit(2.5);
    h.run();
    let (s, r, sub) = {
        let l = h
            .state_mut()
            .lesson_as::<lessons::PlaneAngle>()
            .expect("lesson 1 is PlaneAngle");
        let pts: Vec<DVec2> = l.curve.iter().map(|q| DVec2::from_array(*q)).collect();
        (
            l.s,
            l.r,
            steradian::plane_angle::polyline(DVec2::from_array(l.p), &pts),
        )
    };
    assert!((r - 2.5).abs() < 1e-12, "the slider set r (got {r})");
    assert_label(
        &h,
        &readout_text("s/r", &steradian::plane_angle::arc(s, r), "рад"),
    );
    let covered = sub.map(|s| s.covered);
    assert_label(&h, &readout_text("θ", &covered, "рад"));
}

#[test]
fn solid_angle_controls_change_readout_to_core_value() {
    let Some(mut h) = harness("solid_angle_controls", "solid_angle") else {
        return;
    };
    h.get_by_role_and_label(Role::Slider, "ширина")
        .set_value_accesskit(2.0);
    h.run();
    let (omega, width) = {
        let l = h
            .state_mut()
            .lesson_as::<lessons::SolidAngle>()
            .expect("lesson 2 is SolidAngle");
        let shape = l.emitter.shape().expect("a valid rectangle");
        (
            steradian::solid_angle::of_shape(DVec3::from_array(l.p), &shape),
            l.emitter.size,
        )
    };
    assert!(
        (width - 2.0).abs() < 1e-12,
        "the slider set the width (got {width})"
    );
    assert_label(&h, &readout_text("ω", &omega, "ср"));
    let fraction = omega
        .clone()
        .map(steradian::solid_angle::fraction_of_sphere);
    assert_label(&h, &readout_text("ω/4π", &fraction, ""));
    // Step 4's sphere is not the unit sphere: S = ω r² differs from ω, S/r² equals it.
    let l = h
        .state_mut()
        .lesson_as::<lessons::SolidAngle>()
        .expect("lesson 2 is SolidAngle")
        .clone();
    assert!(
        (l.r - 1.0).abs() > 0.1,
        "step 4 shows a sphere of radius r != 1"
    );
    let omega = steradian::solid_angle::of_shape(DVec3::from_array(l.p), &l.shape().unwrap());
    let s = omega
        .clone()
        .and_then(|w| steradian::solid_angle::area_on_sphere(w, l.r));
    assert_label(&h, &readout_text("S", &s, ""));
    assert_label(&h, &readout_text("S/r²", &omega, "ср"));
}

#[test]
fn small_patch_controls_change_readout_to_core_value() {
    let Some(mut h) = harness("small_patch_controls", "small_patch") else {
        return;
    };
    h.get_by_role_and_label(Role::Slider, "θ, °")
        .set_value_accesskit(60.0);
    h.run();
    let l = h
        .state_mut()
        .lesson_as::<lessons::SmallPatch>()
        .expect("lesson 3 is SmallPatch")
        .clone();
    assert!((l.tilt_deg - 60.0).abs() < 1e-12, "the slider set θ");
    let exact = steradian::patch::square_patch(l.side, l.distance, l.tilt_deg.to_radians())
        .map(|p| p.exact);
    assert_label(&h, &readout_text("ω точно", &exact, "ср"));
    let rect = steradian::geometry::Rectangle::new(DVec3::ZERO, [DVec3::X, DVec3::Y]);
    assert!(rect.is_ok(), "the core builds rectangles");
}

#[test]
fn footprint_controls_change_readout_to_core_value() {
    let Some(mut h) = harness("footprint_controls", "footprint") else {
        return;
    };
    h.get_by_role_and_label(Role::Slider, "r")
        .set_value_accesskit(3.0);
    h.run();
    let l = h
        .state_mut()
        .lesson_as::<lessons::Footprint>()
        .expect("lesson 4 is Footprint")
        .clone();
    assert!((l.distance - 3.0).abs() < 1e-12, "the slider set r");
    let aperture =
        steradian::geometry::Disk::new(DVec3::Z, DVec3::Z, l.half_angle_deg.to_radians().tan())
            .expect("a valid aperture");
    let domega = steradian::solid_angle::disk(DVec3::ZERO, &aperture);
    assert_label(&h, &readout_text("dω", &domega, "ср"));
    let area = domega.and_then(|w| {
        steradian::patch::footprint_area(w, l.distance, l.tilt_deg.to_radians().cos())
    });
    assert_label(&h, &readout_text("dA", &area, ""));
}

#[test]
fn spherical_patch_controls_change_readout_to_core_value() {
    let Some(mut h) = harness("spherical_patch_controls", "spherical_patch") else {
        return;
    };
    h.get_by_role_and_label(Role::Slider, "θ, °")
        .set_value_accesskit(80.0);
    h.run();
    let l = h
        .state_mut()
        .lesson_as::<lessons::SphericalPatch>()
        .expect("lesson 5 is SphericalPatch")
        .clone();
    assert!((l.theta_deg - 80.0).abs() < 1e-12, "the slider set θ");
    let p = steradian::patch::spherical_patch(
        l.theta_deg.to_radians(),
        l.dtheta_deg.to_radians(),
        l.phi_deg.to_radians(),
        l.dphi_deg.to_radians(),
    );
    let exact = p.as_ref().map(|p| p.exact).map_err(Clone::clone);
    assert_label(&h, &readout_text("площадь точно", &exact, "ср"));
}

#[test]
fn page_down_moves_to_the_next_lesson_and_page_up_back() {
    let Some(mut h) = harness("page_down", "plane_angle") else {
        return;
    };
    let steps = h.state().lesson().steps(Lang::Ru).len();
    h.state_mut().set_step(steps - 1);
    h.run();
    h.key_press(egui::Key::PageDown);
    h.run();
    assert_eq!(
        h.state().lesson().id(),
        "solid_angle",
        "PageDown after the last step opens lesson 2"
    );
    assert_eq!(h.state().step(), 0, "lesson 2 opens at its first step");
    h.key_press(egui::Key::PageDown);
    h.run();
    assert_eq!(h.state().step(), 1, "PageDown reveals the next step");
    h.key_press(egui::Key::PageUp);
    h.key_press(egui::Key::PageUp);
    h.run();
    assert_eq!(
        h.state().lesson().id(),
        "plane_angle",
        "PageUp from step 0 goes back a lesson"
    );
}

#[test]
fn a_lesson_opened_from_the_list_starts_at_step_1_and_keeps_its_step_after() {
    let Some(mut h) = gpu::app_with(
        "opened_from_the_list",
        Options {
            fresh: true,
            ..Options::default()
        },
    ) else {
        return;
    };
    assert_eq!(h.state().step(), 0, "the first lesson opened fresh: step 1");
    let title = format!("6. {}", h.state().lessons[5].title(Lang::Ru));
    h.get_by_label(&title).click();
    h.run();
    assert_eq!(
        h.state().lesson().id(),
        "irradiance",
        "the list opens lesson 6"
    );
    assert_eq!(
        h.state().step(),
        0,
        "a lesson opened from the list starts at step 1"
    );
    h.key_press(egui::Key::PageDown);
    h.run();
    assert_eq!(h.state().step(), 1, "PageDown reveals step 2");
    let first = format!("1. {}", h.state().lessons[0].title(Lang::Ru));
    h.get_by_label(&first).click();
    h.run();
    h.get_by_label(&title).click();
    h.run();
    assert_eq!(h.state().step(), 1, "back to lesson 6: where it was left");
}

#[test]
fn language_switch_changes_the_texts() {
    let Some(mut h) = harness("language_switch", "solid_angle") else {
        return;
    };
    assert_label(&h, "Телесный угол");
    assert_label(&h, "Уроки");
    h.get_by_label("English").click();
    h.run();
    assert_eq!(h.state().settings.lang, Lang::En, "the switch sets English");
    assert_label(&h, "Solid angle");
    assert_label(&h, "Lessons");
    assert!(
        h.query_all_by_label("Уроки").next().is_none(),
        "the Russian title is gone"
    );
}

use gpu::MemStorage;

#[test]
fn corrupt_saved_state_falls_back_to_defaults_with_a_message() {
    let mut h = Harness::builder().build_eframe(|cc| SteradianApp::new(cc, Options::default()));
    let mut storage = MemStorage::default();
    eframe::App::save(h.state_mut(), &mut storage);
    assert!(storage.0.contains_key("settings"), "settings are saved");
    // A round trip keeps a changed setting.
    h.state_mut().settings.lang = Lang::En;
    eframe::App::save(h.state_mut(), &mut storage);
    h.state_mut().settings.lang = Lang::Ru;
    h.state_mut().load_from(&storage);
    assert_eq!(
        h.state().settings.lang,
        Lang::En,
        "the saved language is restored"
    );

    let mut bad = MemStorage::default();
    bad.set_string_raw("settings", "(lang: Klingon, zoom: \"big\"");
    bad.set_string_raw("lesson/solid_angle", "not ron at all {{{");
    h.state_mut().settings = steradian_app::app::Settings::default();
    h.state_mut().messages.clear();
    h.state_mut().load_from(&bad);
    assert_eq!(
        h.state().settings,
        steradian_app::app::Settings::default(),
        "unreadable settings leave the defaults"
    );
    let msgs = h.state().messages.join("\n");
    assert!(
        msgs.contains("settings: saved state unreadable"),
        "a message names the settings: {msgs}"
    );
    assert!(
        msgs.contains("lesson/solid_angle"),
        "a message names the lesson: {msgs}"
    );
    h.run();
}

/// Whether a readout `prefix` followed by a number is on screen (a formula such as
/// "dA = r² dω / cosθ" is not a readout).
fn readout_shown(h: &Harness<'_, SteradianApp>, prefix: &str) -> bool {
    use egui_kittest::kittest::NodeT as _;
    h.query_all_by_label_contains(prefix).any(|n| {
        let a = n.accesskit_node();
        let text = a.value().or_else(|| a.label()).unwrap_or_default();
        text.strip_prefix(prefix)
            .is_some_and(|r| r.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '−'))
    })
}

/// Lessons 1–5 reveal their readouts with the step that explains them: at step 1 a later
/// step's readout is not on screen, at its own step it is.
#[test]
fn readouts_appear_with_their_step() {
    let cases = [
        ("plane_angle", "s/r = ", 3),
        ("plane_angle", "θ = ", 2),
        ("solid_angle", "S/r² = ", 3),
        ("solid_angle", "ω = ", 2),
        ("small_patch", "отн. ошибка = ", 2),
        ("footprint", "dA = ", 2),
        ("spherical_patch", "h = dθ = ", 2),
        ("spherical_patch", "площадь точно = ", 1),
    ];
    for (lesson, prefix, step) in cases {
        let Some(mut h) = harness(&format!("reveal_{lesson}_{step}"), lesson) else {
            return;
        };
        h.state_mut().set_step(0);
        h.run();
        assert!(
            !readout_shown(&h, prefix),
            "{lesson}: {prefix:?} shown at step 1"
        );
        h.state_mut().set_step(step);
        h.run();
        assert!(
            readout_shown(&h, prefix),
            "{lesson}: {prefix:?} not shown at step {}",
            step + 1
        );
    }
}

/// The View menu's line width reaches every figure: lessons 2, 3, 4, 5 and 7 draw their
/// figures differently at width 3 than at width 1 (hundreds of pixels change).
#[test]
fn the_line_width_setting_widens_every_figure() {
    for lesson in [
        "solid_angle",
        "small_patch",
        "footprint",
        "spherical_patch",
        "irradiance",
        "theta_phi",
        "rectangle_light",
        "visibility",
    ] {
        let Some(mut h) = harness(&format!("line_width_{lesson}"), lesson) else {
            return;
        };
        let mut images = Vec::new();
        for width in [1.0_f32, 3.0] {
            h.state_mut().settings.line_width = width;
            h.run();
            images.push(h.render().expect("render with wgpu"));
        }
        let changed = images[0]
            .pixels()
            .zip(images[1].pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert!(
            changed > 300,
            "{lesson}: only {changed} pixels change from line width 1 to 3"
        );
    }
}
