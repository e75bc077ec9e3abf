//! UI tests of the sampled-directions lessons (irradiance, rectangle light): the
//! readouts shown are the core's values for the same seed and N (the core's tracer and
//! running estimate called directly here, the exact E from `Scene::evaluate`), sliders
//! change them to the core's new values, the hit rate is the fraction of the core's
//! hemisphere directions that meet the rectangle, and both lessons render snapshots
//! with samples taken.

mod common;
use common as gpu;

use eframe::egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use glam::DVec3;
use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::study::{Spec, converge_job};
use steradian::progressive::{RunningEstimate, Tracer};
use steradian::sampling::points::PointSet;
use steradian_app::format::readout_text;
use steradian_app::lessons;
use steradian_app::lessons::sampling::Sampled as _;
use steradian_app::{Options, SteradianApp};

fn harness(
    test: &str,
    lesson: &str,
    step: Option<usize>,
) -> Option<Harness<'static, SteradianApp>> {
    gpu::app_with(
        test,
        Options {
            lesson: Some(lesson.to_owned()),
            fresh: true,
            step,
            ..Options::default()
        },
    )
}

use gpu::assert_label;

/// The number in the label that starts with `prefix` (`prefix = value unit`).
fn shown_value(h: &Harness<'_, SteradianApp>, prefix: &str) -> f64 {
    let node = h
        .query_all_by_label_contains(prefix)
        .next()
        .unwrap_or_else(|| panic!("a label starting {prefix:?}"));
    // A label's text is its accesskit value (see kittest's `by_label`).
    let a = node.accesskit_node();
    let text = a.value().or_else(|| a.label()).unwrap_or_default();
    let rest = text
        .strip_prefix(prefix)
        .unwrap_or_else(|| panic!("{text:?} starts with {prefix:?}"));
    rest.trim_start_matches([' ', '='])
        .split_whitespace()
        .next()
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("a number in {text:?}"))
}

/// The core's running estimate of the first `k` samples of a run.
fn core_estimate(t: &Tracer, k: u64) -> RunningEstimate {
    let mut r = RunningEstimate::new();
    for s in t.samples(0, k) {
        r.push(&s);
    }
    r
}

#[allow(clippy::unnecessary_wraps)] // the readouts take the core's Result
fn ok(v: f64) -> steradian::Result<f64> {
    Ok(v)
}

fn irradiance<'a>(h: &'a mut Harness<'_, SteradianApp>) -> &'a mut lessons::Irradiance {
    h.state_mut()
        .lesson_as::<lessons::Irradiance>()
        .expect("the irradiance lesson is open")
}

/// The standard error readout `name` after `k` samples: the core's value when k > 1;
/// one sample has none, and no such line is shown.
fn assert_std_error(h: &Harness<'_, SteradianApp>, name: &str, k: u64, std_error: f64) {
    if k > 1 {
        assert_label(h, &readout_text(name, &ok(std_error), "Вт/м²"));
    } else {
        assert!(
            h.query_all_by_label_contains(name).next().is_none(),
            "{name} shown after one sample"
        );
    }
}

fn assert_irradiance_readouts(h: &mut Harness<'_, SteradianApp>, k: u64) {
    let settings = irradiance(h).settings.clone();
    let tracer = Tracer::new(
        &settings.scene().expect("valid scene"),
        settings.kind(),
        settings.point_set(),
        settings.seed,
        0,
        settings.samples,
    )
    .expect("tracer");
    let est = core_estimate(&tracer, k);
    let exact = settings
        .scene()
        .and_then(|s| s.evaluate())
        .map(|e| e.irradiance);
    assert_label(h, &format!("N = {k} / {}", settings.samples));
    assert_label(h, &readout_text("оценка E", &ok(est.mean()), "Вт/м²"));
    assert_std_error(h, "ст. ошибка", k, est.std_error());
    assert_label(h, &readout_text("точное E", &exact, "Вт/м²"));
    let e = exact.expect("exact E");
    assert_label(
        h,
        &readout_text("отн. ошибка", &ok(est.relative_error(e)), ""),
    );
    let shown = shown_value(h, "оценка E");
    assert!(
        (shown - est.mean()).abs() <= 1e-6 * est.mean().abs().max(1e-3),
        "parsed estimate {shown} vs core {}",
        est.mean()
    );
}

#[test]
fn irradiance_readouts_are_the_core_values_for_the_same_seed_and_n() {
    let Some(mut h) = harness("irradiance_readouts", "irradiance", Some(3)) else {
        return;
    };
    h.get_by_label("шаг").click();
    h.run();
    assert_eq!(
        irradiance(&mut h).estimate().map(|e| e.count()),
        Some(1),
        "one step, one sample"
    );
    assert_irradiance_readouts(&mut h, 1);
    irradiance(&mut h).take(299);
    h.run();
    assert_irradiance_readouts(&mut h, 300);
    // Run to the end: the estimate is the engine's converge_job estimate at N.
    let n = irradiance(&mut h).settings.samples;
    irradiance(&mut h).take(n);
    h.run();
    let settings = irradiance(&mut h).settings.clone();
    let mut job = converge_job(
        &settings.scene().expect("scene"),
        &Spec {
            estimator: settings.kind(),
            points: settings.point_set(),
            samples: n,
            runs: 1,
            seed: settings.seed,
        },
    )
    .expect("job");
    job.step(u64::MAX).expect("runs");
    let row = job.rows().last().copied().expect("a row");
    assert_label(&h, &readout_text("оценка E", &ok(row.mean), "Вт/м²"));
    assert_label(&h, &readout_text("ст. ошибка", &ok(row.std_error), "Вт/м²"));
    let exact = settings
        .scene()
        .and_then(|s| s.evaluate())
        .map(|e| e.irradiance);
    assert_label(&h, &readout_text("точное E", &exact, "Вт/м²"));
    assert!(
        (row.mean - exact.expect("E")).abs() < 5.0 * row.std_error + 1e-12,
        "the estimate is within 5 std. errors of E"
    );
}

#[test]
fn irradiance_tilt_slider_changes_the_readouts_to_the_core_values() {
    let Some(mut h) = harness("irradiance_tilt", "irradiance", None) else {
        return;
    };
    h.get_by_role_and_label(Role::Slider, "наклон n, °")
        .set_value_accesskit(40.0);
    h.run();
    let tilt = irradiance(&mut h).settings.tilt_deg;
    assert!(
        (tilt - 40.0).abs() < 1e-12,
        "the slider set the tilt (got {tilt})"
    );
    irradiance(&mut h).take(200);
    h.run();
    assert_irradiance_readouts(&mut h, 200);
    // The exact E of the tilted receiver, from a scene built here.
    let s = irradiance(&mut h).settings.clone();
    let t = 40f64.to_radians();
    let receiver =
        steradian::geometry::Receiver::new(DVec3::ZERO, DVec3::new(t.sin(), 0.0, t.cos()))
            .expect("receiver");
    let sky =
        steradian::radiometry::Sky::new(steradian::radiometry::SkyModel::Uniform, s.sky_radiance)
            .expect("sky");
    let light = steradian::radiometry::Emitter::new(
        steradian_app::emitter::EmitterParams::default()
            .shape()
            .expect("shape"),
        s.light_radiance,
        true,
    )
    .expect("emitter");
    let scene = steradian::scene::Scene::new(receiver, Some(sky), vec![light]).expect("scene");
    let exact = scene.evaluate().map(|e| e.irradiance);
    assert_label(&h, &readout_text("точное E", &exact, "Вт/м²"));
}

#[test]
fn running_takes_a_fixed_number_of_samples_per_frame_and_pauses() {
    let Some(mut h) = harness("irradiance_running", "irradiance", Some(3)) else {
        return;
    };
    let per_frame = u64::from(irradiance(&mut h).settings.per_frame);
    h.get_by_label("пуск").click();
    for _ in 0..5 {
        h.step();
    }
    let k = irradiance(&mut h).estimate().map_or(0, |e| e.count());
    assert!(
        k > 0 && k.is_multiple_of(per_frame),
        "{k} samples, {per_frame} a frame"
    );
    h.get_by_label("пауза").click();
    h.step();
    h.step();
    let paused = irradiance(&mut h).estimate().map_or(0, |e| e.count());
    h.step();
    h.step();
    assert_eq!(
        irradiance(&mut h).estimate().map(|e| e.count()),
        Some(paused),
        "no samples while paused"
    );
    assert!(!irradiance(&mut h).is_running(), "paused");
    h.run();
    assert_irradiance_readouts(&mut h, paused);
    h.get_by_label("сброс").click();
    h.run();
    assert_eq!(
        irradiance(&mut h).estimate().map(|e| e.count()),
        Some(0),
        "reset"
    );
}

fn rectangle<'a>(h: &'a mut Harness<'_, SteradianApp>) -> &'a mut lessons::RectangleLight {
    h.state_mut()
        .lesson_as::<lessons::RectangleLight>()
        .expect("the rectangle-light lesson is open")
}

fn assert_rectangle_readouts(h: &mut Harness<'_, SteradianApp>, k: u64) {
    let s = rectangle(h).settings.clone();
    let scene = s.scene().expect("scene");
    let exact = scene.evaluate().map(|e| e.irradiance);
    assert_label(h, &readout_text("точное E", &exact, "Вт/м²"));
    let e = exact.expect("E");
    for kind in s.kinds() {
        let t = Tracer::new(&scene, kind, s.point_set(), s.seed, 0, s.samples).expect("tracer");
        let est = core_estimate(&t, k);
        let name = steradian_app::i18n::method_name(kind, steradian_app::i18n::Lang::Ru);
        assert_label(h, &format!("{name}: N = {k}"));
        assert_label(
            h,
            &readout_text(&format!("{name}: оценка E"), &ok(est.mean()), "Вт/м²"),
        );
        assert_std_error(h, &format!("{name}: ст. ошибка"), k, est.std_error());
        assert_label(
            h,
            &readout_text(
                &format!("{name}: отн. ошибка"),
                &ok(est.relative_error(e)),
                "",
            ),
        );
        if matches!(
            kind,
            EstimatorKind::CosineHemisphere | EstimatorKind::UniformHemisphere
        ) {
            // The fraction of the core's hemisphere directions that meet the rectangle.
            let hits = t
                .samples(0, k)
                .iter()
                .filter(|x| x.parts[0].hit.is_some())
                .count();
            let rate = hits as f64 / k as f64;
            assert_label(
                h,
                &readout_text(&format!("{name}: доля попаданий"), &ok(rate), ""),
            );
            let shown = shown_value(h, &format!("{name}: доля попаданий"));
            assert!(
                (shown - rate).abs() < 1e-6,
                "parsed hit rate {shown} vs {rate}"
            );
        }
    }
}

#[test]
fn rectangle_light_readouts_and_hit_rate_are_the_core_values() {
    let Some(mut h) = harness("rectangle_readouts", "rectangle_light", Some(4)) else {
        return;
    };
    h.get_by_label("шаг").click();
    h.run();
    assert_rectangle_readouts(&mut h, 1);
    rectangle(&mut h).take(499);
    h.run();
    assert_rectangle_readouts(&mut h, 500);
    // Uniform hemisphere sampling and Sobol' points.
    rectangle(&mut h).settings.cosine = false;
    rectangle(&mut h).settings.points = 2;
    rectangle(&mut h).take(700);
    h.run();
    assert_eq!(
        rectangle(&mut h).settings.point_set(),
        PointSet::Sobol,
        "sobol"
    );
    assert_rectangle_readouts(&mut h, 700);
}

#[test]
fn rectangle_light_sliders_change_the_readouts_to_the_core_values() {
    let Some(mut h) = harness("rectangle_sliders", "rectangle_light", Some(4)) else {
        return;
    };
    h.get_by_role_and_label(Role::Slider, "высота")
        .set_value_accesskit(2.0);
    h.run();
    h.get_by_role_and_label(Role::Slider, "смещение")
        .set_value_accesskit(0.7);
    h.run();
    let s = rectangle(&mut h).settings.clone();
    assert!(
        (s.height - 2.0).abs() < 1e-12,
        "height set (got {})",
        s.height
    );
    assert!(
        (s.offset - 0.7).abs() < 1e-12,
        "offset set (got {})",
        s.offset
    );
    rectangle(&mut h).take(300);
    h.run();
    assert_rectangle_readouts(&mut h, 300);
    // The exact E of a unit square 2 above, 0.7 off axis, from a scene built here.
    let rect = steradian::geometry::Rectangle::new(
        DVec3::new(0.2, 0.5, 2.0),
        [DVec3::new(1.0, 0.0, 0.0), DVec3::new(0.0, -1.0, 0.0)],
    )
    .expect("rectangle");
    let light =
        steradian::radiometry::Emitter::new(steradian::geometry::Shape::Rectangle(rect), 1.0, true)
            .expect("emitter");
    let scene = steradian::scene::Scene::new(
        steradian::geometry::Receiver::new(DVec3::ZERO, DVec3::Z).expect("receiver"),
        None,
        vec![light],
    )
    .expect("scene");
    let exact = scene.evaluate().map(|e| e.irradiance);
    assert_label(&h, &readout_text("точное E", &exact, "Вт/м²"));
}

#[test]
fn sampled_directions_render_snapshots() {
    let mut failures = Vec::new();
    for (id, steps) in [("irradiance", 3), ("rectangle_light", 4)] {
        let Some(mut h) = harness("sampled_directions_snapshots", id, Some(steps)) else {
            return;
        };
        match id {
            "irradiance" => irradiance(&mut h).take(400),
            _ => rectangle(&mut h).take(400),
        }
        h.run();
        if let Err(e) = h.try_snapshot(format!("directions_{id}")) {
            failures.push(format!("{id}: {e}"));
        }
    }
    assert!(failures.is_empty(), "snapshot differences: {failures:#?}");
}

#[test]
fn run_option_starts_sampling_in_the_open_lesson_and_only_with_it() {
    for (lesson, ask) in [
        ("irradiance", true),
        ("irradiance", false),
        ("rectangle_light", true),
        ("rectangle_light", false),
    ] {
        let Some(mut h) = gpu::app_launch("run_option", lesson, ask) else {
            return;
        };
        for _ in 0..4 {
            h.step();
        }
        let (running, count, per_frame) = if lesson == "irradiance" {
            let l = irradiance(&mut h);
            (
                l.is_running(),
                l.estimate().map_or(0, |e| e.count()),
                u64::from(l.settings.per_frame),
            )
        } else {
            let l = rectangle(&mut h);
            (
                l.is_running(),
                l.estimate(0).map_or(0, |e| e.count()),
                u64::from(l.settings.per_frame),
            )
        };
        assert_eq!(running, ask, "{lesson}: running with run = {ask}");
        if ask {
            // Whole batches from the first frame on (egui may run more than one pass
            // per harness step, so the number of batches is not the number of steps).
            assert!(
                count >= 4 * per_frame && count.is_multiple_of(per_frame),
                "{lesson}: {count} samples after four frames, {per_frame} a frame"
            );
        } else {
            assert_eq!(count, 0, "{lesson}: no samples without run");
        }
    }
}

fn visibility<'a>(h: &'a mut Harness<'_, SteradianApp>) -> &'a mut lessons::Visibility {
    h.state_mut()
        .lesson_as::<lessons::Visibility>()
        .expect("the visibility lesson is open")
}

/// The visibility lesson's readouts after `k` samples: the exact values straight from
/// the core's evaluation (E with visibility, the sum of the unoccluded parts, the lamp's
/// visible solid angle) and each panel's running estimate from the core's tracer.
fn assert_visibility_readouts(h: &mut Harness<'_, SteradianApp>, k: u64) {
    let s = visibility(h).settings.clone();
    let scene = s.scene().expect("scene");
    let ev = scene.evaluate().expect("evaluated");
    assert_label(
        h,
        &readout_text("точное E с видимостью", &ok(ev.irradiance), "Вт/м²"),
    );
    let parts = ev
        .emitters
        .iter()
        .map(|e| e.unoccluded_irradiance)
        .sum::<f64>()
        + ev.sky.as_ref().map_or(0.0, |s| s.unoccluded_irradiance);
    assert_label(
        h,
        &readout_text("сумма частей (без видимости)", &ok(parts), "Вт/м²"),
    );
    assert_label(
        h,
        &readout_text(
            "видимый телесный угол",
            &ok(ev.emitters[0].visible_solid_angle),
            "ср",
        ),
    );
    let kinds = [
        EstimatorKind::CosineHemisphere,
        EstimatorKind::Area,
        EstimatorKind::AreaNoVisibility,
        EstimatorKind::SolidAngle,
    ];
    for kind in kinds {
        let t = Tracer::new(&scene, kind, s.point_set(), s.seed, 0, s.samples).expect("tracer");
        let est = core_estimate(&t, k);
        let name = steradian_app::i18n::method_name(kind, steradian_app::i18n::Lang::Ru);
        assert_label(h, &format!("{name}: N = {k}"));
        assert_label(
            h,
            &readout_text(&format!("{name}: оценка E"), &ok(est.mean()), "Вт/м²"),
        );
        assert_std_error(h, &format!("{name}: ст. ошибка"), k, est.std_error());
    }
}

#[test]
fn visibility_readouts_are_the_core_values_and_the_area_form_without_v_is_wrong() {
    let Some(mut h) = harness("visibility_readouts", "visibility", Some(5)) else {
        return;
    };
    h.run();
    // The default is the blocker preset: its edge in the plane x = 0 through P hides the
    // half x > 0 of the unit square, so E is half the square's closed form 4 s atan s.
    let s = 0.5 / 1.25f64.sqrt();
    let half = 2.0 * s * s.atan();
    let ev = visibility(&mut h)
        .settings
        .scene()
        .expect("scene")
        .evaluate()
        .expect("E");
    assert!(
        (ev.irradiance - half).abs() < 1e-12,
        "{} vs {half}",
        ev.irradiance
    );
    // Step 1 shows the lamp alone: the whole square's 4 s atan s.
    h.state_mut().set_step(0);
    h.run();
    assert_label(
        &h,
        &readout_text("точное E источника", &ok(2.0 * half), "Вт/м²"),
    );
    h.state_mut().set_step(5);
    h.run();
    h.get_by_label("шаг").click();
    h.run();
    assert_visibility_readouts(&mut h, 1);
    visibility(&mut h).take(1023);
    h.run();
    assert_visibility_readouts(&mut h, 1024);
    // Without the shadow ray the area estimate is far from E (it converges to the sum of
    // the parts, 2 × E here); with it, it is within 4.5 standard errors of E.
    let with = visibility(&mut h).estimate(1).expect("area");
    let without = visibility(&mut h)
        .estimate(2)
        .expect("area without visibility");
    assert!(
        (with.mean() - half).abs() < 4.5 * with.std_error(),
        "with V: {} ± {}",
        with.mean(),
        with.std_error()
    );
    assert!(
        (without.mean() - half).abs() > 10.0 * without.std_error().max(1e-3 * half),
        "without V: {} is not far from {half}",
        without.mean()
    );
    assert!(
        (without.mean() - 2.0 * half).abs() < 4.5 * without.std_error(),
        "without V: {} ± {} vs the sum of parts {}",
        without.mean(),
        without.std_error(),
        2.0 * half
    );
    // A sky and a moved blocker: the readouts follow the core again.
    visibility(&mut h).settings.sky = true;
    visibility(&mut h).settings.blocker_x = 0.2;
    visibility(&mut h).settings.blocker_tilt_deg = 20.0;
    h.run();
    visibility(&mut h).take(300);
    h.run();
    assert_visibility_readouts(&mut h, 300);
}

/// The app on `lesson` at `step` in a tall window (so that the side panel's last button is
/// on screen to be clicked), with the preset `preset` loaded from the Scene menu; and the
/// preset's exact E (the core's evaluation).
fn with_preset(
    test: &str,
    lesson: &str,
    step: usize,
    preset: &str,
) -> Option<(Harness<'static, SteradianApp>, f64)> {
    let options = Options {
        lesson: Some(lesson.to_owned()),
        fresh: true,
        step: Some(step),
        ..Options::default()
    };
    let mut h = gpu::app_sized(test, options, eframe::egui::vec2(1280.0, 1600.0))?;
    h.run();
    let text = gpu::load_preset(&mut h, preset);
    assert_eq!(
        h.state().lesson().id(),
        lesson,
        "the lesson keeps the scene"
    );
    let e = steradian::scene::Scene::from_toml_str(text)
        .expect("preset")
        .evaluate()
        .expect("E")
        .irradiance;
    assert_label(&h, &readout_text("точное E", &ok(e), "Вт/м²"));
    Some((h, e))
}

/// A preset from the Scene menu feeds the rectangle-light lesson: with the blocker preset
/// its exact E is the preset's E with visibility (half the open square's, from the core's
/// closed form), every estimator runs on it, area sampling with the shadow ray lands on
/// that E, and "back to the rectangle" restores the sliders' light.
#[test]
fn a_preset_from_the_menu_feeds_the_rectangle_light_lesson() {
    let Some((mut h, e)) = with_preset("rectangle_light_preset", "rectangle_light", 3, "blocker")
    else {
        return;
    };
    let s = 0.5 / 1.25f64.sqrt();
    assert!(
        (e - 2.0 * s * s.atan()).abs() < 1e-12,
        "half the unit square: {e}"
    );
    assert_label(&h, &readout_text("точное E", &ok(e), "Вт/м²"));
    // The direction panels outline the lamp and the blocker: the preset's shapes' own
    // vertices, lamp first.
    let scene = rectangle(&mut h).settings.scene().expect("scene");
    let lamp = scene.emitters()[0]
        .shape()
        .polygon_vertices()
        .expect("a rectangle");
    let blocker = scene.occluders()[0]
        .polygon_vertices()
        .expect("a rectangle");
    let outlines = rectangle(&mut h).outlines().to_vec();
    assert_eq!(outlines.len(), 2, "one lamp, one blocker");
    assert!(outlines[0].lamp && outlines[0].points == lamp);
    assert!(!outlines[1].lamp && outlines[1].points == blocker);
    rectangle(&mut h).take(4096);
    h.run();
    let area = rectangle(&mut h)
        .estimate(1)
        .expect("area sampling applies");
    assert!(
        (area.mean() - e).abs() < 4.5 * area.std_error(),
        "area with the shadow ray: {} ± {} vs {e}",
        area.mean(),
        area.std_error()
    );
    h.get_by_label("вернуть прямоугольник").click();
    h.run();
    let open = rectangle(&mut h).settings.scene().expect("scene");
    assert!(open.occluders().is_empty(), "the sliders' rectangle alone");
}

/// A preset from the Scene menu feeds the irradiance lesson: with the lamp under a sky
/// its exact E is the preset's (the core's evaluation), cosine-hemisphere sampling of that
/// scene lands on it, and "back to the lesson's scene" restores the lesson's own.
#[test]
fn a_preset_from_the_menu_feeds_the_irradiance_lesson() {
    let Some((mut h, e)) = with_preset("irradiance_preset", "irradiance", 2, "lamp_under_sky")
    else {
        return;
    };
    irradiance(&mut h).take(1024);
    h.run();
    let est = irradiance(&mut h).estimate().expect("sampled");
    assert_eq!(est.count(), 1024);
    assert!(
        (est.mean() - e).abs() < 4.5 * est.std_error(),
        "cosine hemisphere: {} ± {} vs {e}",
        est.mean(),
        est.std_error()
    );
    h.get_by_label("вернуть свою сцену").click();
    h.run();
    assert!(
        irradiance(&mut h).settings.scene_toml.is_none(),
        "the lesson's own scene again"
    );
}
