//! UI tests of the (θ, φ) lesson and the failure gallery (`egui_kittest` on wgpu): the
//! readouts shown equal the core's values computed directly, the sliders change them, each
//! gallery entry computes its curves over frames to the core's values, and snapshots.

mod common;
use common as gpu;

use eframe::egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use steradian::estimate::quadrature;
use steradian_app::SteradianApp;
use steradian_app::format::readout_text;
use steradian_app::i18n::Lang;
use steradian_app::lessons::failures::{Case, CaseJob};
use steradian_app::lessons::{self, failures};

fn harness(test: &str, lesson: &str) -> Option<Harness<'static, SteradianApp>> {
    gpu::app(test, lesson)
}

use gpu::assert_label;

fn grid_values(n_theta: usize, n_phi: usize, l0: f64) -> quadrature::ThetaPhiGrid {
    quadrature::theta_phi_cells(n_theta, n_phi, l0, true).expect("valid grid")
}

fn assert_theta_phi_readouts(h: &Harness<'_, SteradianApp>, n_theta: usize, n_phi: usize, l0: f64) {
    let g = grid_values(n_theta, n_phi, l0);
    assert_label(h, &readout_text("Σ ячеек", &Ok(g.sum), "Вт/м²"));
    assert_label(h, &readout_text("π L₀", &Ok(g.exact), "Вт/м²"));
    assert_label(h, &readout_text("ошибка", &Ok(g.error), "Вт/м²"));
    assert_label(
        h,
        &readout_text(
            "аналитически πL₀·Δθ/sinΔθ",
            &quadrature::theta_phi_midpoint_closed_form(n_theta, l0),
            "Вт/м²",
        ),
    );
}

#[test]
fn theta_phi_readouts_follow_the_sliders_and_equal_the_core() {
    let Some(mut h) = harness("theta_phi_readouts", "theta_phi") else {
        return;
    };
    assert_eq!(h.state().lesson().id(), "theta_phi", "--lesson opens it");
    let (nt, np, l0) = {
        let l = h
            .state_mut()
            .lesson_as::<lessons::ThetaPhi>()
            .expect("the θφ lesson");
        (l.n_theta, l.n_phi, l.l0)
    };
    assert_theta_phi_readouts(&h, nt, np, l0);
    let before = grid_values(nt, np, l0).sum;

    h.get_by_role_and_label(Role::Slider, "n_θ")
        .set_value_accesskit(10.0);
    h.run();
    let nt2 = h
        .state_mut()
        .lesson_as::<lessons::ThetaPhi>()
        .expect("the θφ lesson")
        .n_theta;
    assert_eq!(nt2, 10, "the slider set n_θ");
    assert_theta_phi_readouts(&h, 10, np, l0);
    let after = grid_values(10, np, l0).sum;
    assert!(
        after < before && after > std::f64::consts::PI,
        "a finer θ grid moves the sum down towards π: {before} → {after}"
    );

    h.get_by_role_and_label(Role::Slider, "L₀")
        .set_value_accesskit(2.5);
    h.run();
    assert_theta_phi_readouts(&h, 10, np, 2.5);

    // The last step shows the sum without sinθ and its limit 2π L0.
    h.state_mut().set_step(3);
    h.run();
    let naive = quadrature::theta_phi_cells(10, np, 2.5, false).expect("valid grid");
    assert_label(&h, &readout_text("Σ без sinθ", &Ok(naive.sum), "Вт/м²"));
    assert_label(
        &h,
        &readout_text(
            "предел без sinθ 2π L₀",
            &Ok(quadrature::theta_phi_naive_limit(2.5)),
            "Вт/м²",
        ),
    );
    let shown = h
        .state_mut()
        .lesson_as::<lessons::ThetaPhi>()
        .expect("the θφ lesson")
        .grid()
        .expect("valid grid");
    assert_eq!(
        shown,
        grid_values(10, np, 2.5),
        "the lesson's cells are the core's"
    );
}

#[test]
fn theta_phi_all_steps_snapshot() {
    let Some(mut h) = harness("theta_phi_all_steps_snapshot", "theta_phi") else {
        return;
    };
    h.state_mut().set_step(3);
    h.run();
    h.snapshot("theta_phi_all_steps");
}

/// Clicks the gallery entry of `case` and steps frames until its curves are complete.
fn run_case(h: &mut Harness<'_, SteradianApp>, case: Case) {
    h.get_by_role_and_label(Role::Button, failures::case_title(case, Lang::Ru))
        .click();
    h.step();
    let mut frames = 0;
    while !h
        .state_mut()
        .lesson_as::<lessons::Failures>()
        .expect("the gallery")
        .is_done()
    {
        h.step();
        frames += 1;
        assert!(frames < 2000, "{}: the job ends", case.name());
    }
    // Settle: the readouts drawn after the last slice.
    h.run();
}

#[test]
fn every_gallery_entry_shows_finite_curves_equal_to_the_core() {
    let Some(mut h) = harness("every_gallery_entry", "failures") else {
        return;
    };
    assert_eq!(h.state().lesson().id(), "failures", "--lesson opens it");
    for case in Case::ALL {
        run_case(&mut h, case);
        let mut direct = CaseJob::new(case).expect("case builds");
        while !direct.is_done() {
            direct.step(u64::MAX).expect("step");
        }
        let l = h
            .state_mut()
            .lesson_as::<lessons::Failures>()
            .expect("the gallery");
        assert_eq!(l.case(), case, "the click selected {}", case.name());
        let job = l.job().expect("started").as_ref().expect("no error");
        let shown = job.series().to_vec();
        assert_eq!(
            shown,
            direct.series(),
            "{}: the curves computed over frames equal the core's in one go",
            case.name()
        );
        if let Some(omega) = direct.solid_angle() {
            assert_label(&h, &readout_text("Ω источника", &Ok(omega), "ср"));
        }
        if case == Case::TinyFarLight {
            let p = direct.hemisphere_hit_probability().expect("a light");
            assert_label(&h, &readout_text("вероятность попадания Ω/2π", &Ok(p), ""));
        }
        for s in &shown {
            assert!(
                s.points.len() >= 5,
                "{}: {:?} has points",
                case.name(),
                s.id
            );
            assert!(
                s.points.iter().flatten().all(|v| v.is_finite()),
                "{}: {:?} is finite",
                case.name(),
                s.id
            );
            let [x, y] = *s.points.last().expect("a point");
            if let Some(r) = (direct.reference() != 0.0).then(|| direct.reference()) {
                assert_label(
                    &h,
                    &readout_text(failures::case_reference_name(case, Lang::Ru), &Ok(r), ""),
                );
            }
            assert_label(
                &h,
                &readout_text(
                    &failures::series_readout_name(case, s, x, Lang::Ru),
                    &Ok(y),
                    "",
                ),
            );
        }
    }
}

#[test]
fn failures_snapshots_before_and_after_a_case() {
    let Some(mut h) = harness("failures_snapshots", "failures") else {
        return;
    };
    h.state_mut().set_step(2);
    h.run();
    run_case(&mut h, Case::Grazing);
    h.snapshot("failures_grazing");
    run_case(&mut h, Case::F32Distance);
    h.snapshot("failures_f32_distance");
    run_case(&mut h, Case::Pole);
    h.snapshot("failures_pole");
}

#[test]
fn both_lessons_render_in_english() {
    let Some(mut h) = harness("both_lessons_in_english", "theta_phi") else {
        return;
    };
    h.get_by_label("English").click();
    h.run();
    assert_eq!(h.state().settings.lang, Lang::En, "the switch sets English");
    h.state_mut().set_step(3);
    h.run();
    let g = grid_values(6, 12, 1.0);
    assert_label(&h, &readout_text("Σ of the cells", &Ok(g.sum), "W/m²"));
    assert_label(&h, "Spherical coordinates and E = πL₀");

    let Some(mut h) = harness("both_lessons_in_english", "failures") else {
        return;
    };
    h.get_by_label("English").click();
    h.run();
    h.state_mut().set_step(2);
    h.run();
    assert_label(&h, "Where methods fail");
    for case in [Case::TinyFarLight, Case::Pole, Case::F32Distance] {
        h.get_by_role_and_label(Role::Button, failures::case_title(case, Lang::En))
            .click();
        h.step();
        while !h
            .state_mut()
            .lesson_as::<lessons::Failures>()
            .expect("the gallery")
            .is_done()
        {
            h.step();
        }
        h.run();
        assert_label(&h, failures::case_why(case, Lang::En));
    }
}

#[test]
fn a_heavy_case_is_spread_over_frames_with_progress() {
    let Some(mut h) = harness("heavy_case_over_frames", "failures") else {
        return;
    };
    h.get_by_role_and_label(
        Role::Button,
        failures::case_title(Case::CloseLight, Lang::Ru),
    )
    .click();
    h.step();
    h.step();
    let l = h
        .state_mut()
        .lesson_as::<lessons::Failures>()
        .expect("the gallery");
    let job = l.job().expect("started").as_ref().expect("no error");
    let p = job.progress();
    assert!(
        p > 0.0 && p < 0.5,
        "two frames do a bounded slice of the work, not all of it: {p}"
    );
    assert!(!l.is_done(), "the close light needs more frames");
    assert!(
        h.query_all_by_role(Role::ProgressIndicator)
            .next()
            .is_some(),
        "a progress bar is shown while the curves are computed"
    );
}

#[test]
fn run_option_computes_the_selected_case_at_launch() {
    for ask in [true, false] {
        let Some(mut h) = gpu::app_launch("failures_run_option", "failures", ask) else {
            return;
        };
        h.step();
        h.step();
        let l = h
            .state_mut()
            .lesson_as::<failures::Failures>()
            .expect("the gallery");
        assert_eq!(l.job().is_some(), ask, "a job only with run = {ask}");
        if ask {
            let job = l.job().expect("started").as_ref().expect("no error");
            assert_eq!(job.case(), l.case(), "the selected case (the default)");
            assert!(job.progress() > 0.0, "work done in the first frames");
        }
    }
}

/// "Chart SVG" writes the selected case's chart from its curves: a polyline per curve
/// shown, and (on case (e)'s linear axes) every point where the axis labels put it — the
/// map from value to position read back from two labelled ticks of each axis.
#[test]
fn the_gallery_exports_its_chart_as_svg() {
    let Some(mut h) = harness("gallery_svg", "failures") else {
        return;
    };
    h.state_mut().set_step(usize::MAX);
    run_case(&mut h, Case::Grazing);
    let dir = std::env::temp_dir().join(format!("steradian_gallery_svg_{}", std::process::id()));
    h.state_mut()
        .lesson_as::<lessons::Failures>()
        .expect("the gallery")
        .export_dir = dir.display().to_string();
    h.run();
    h.get_by_label("График SVG").click_accesskit();
    h.run();
    let svg = std::fs::read_to_string(dir.join("failures_grazing.svg")).expect("written");
    std::fs::remove_dir_all(&dir).ok();
    let mut reader = quick_xml::Reader::from_str(&svg);
    let (mut lines, mut ticks) = (Vec::new(), [Vec::new(), Vec::new()]);
    let mut pending: Option<(usize, f64)> = None;
    loop {
        use quick_xml::events::Event;
        let attr = |e: &quick_xml::events::BytesStart<'_>, k: &str| -> String {
            e.try_get_attribute(k)
                .expect("attribute")
                .map(|a| {
                    a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                        .expect("value")
                        .into_owned()
                })
                .unwrap_or_default()
        };
        match reader.read_event().expect("well-formed SVG") {
            Event::Eof => break,
            Event::Empty(e) if e.name().as_ref() == b"polyline" => {
                let pts: Vec<[f64; 2]> = attr(&e, "points")
                    .split(' ')
                    .map(|p| {
                        let (x, y) = p.split_once(',').expect("x,y");
                        [x.parse().expect("x"), y.parse().expect("y")]
                    })
                    .collect();
                lines.push(pts);
            }
            Event::Start(e) if e.name().as_ref() == b"text" => {
                pending = match attr(&e, "class").as_str() {
                    "xtick" => Some((0, attr(&e, "x").parse().expect("x"))),
                    "ytick" => Some((1, attr(&e, "y").parse::<f64>().expect("y") - 5.0)),
                    _ => None,
                };
            }
            Event::Text(t) => {
                if let Some((axis, pos)) = pending.take() {
                    let label = t.decode().expect("text").replace('−', "-");
                    if let Ok(v) = label.parse::<f64>() {
                        ticks[axis].push((v, pos));
                    }
                }
            }
            _ => {}
        }
    }
    let l = h
        .state_mut()
        .lesson_as::<lessons::Failures>()
        .expect("the gallery");
    let series = l
        .job()
        .expect("run")
        .as_ref()
        .expect("no error")
        .series()
        .to_vec();
    assert_eq!(lines.len(), series.len(), "a polyline per curve");
    // value → position on each axis, from its first and last labelled ticks.
    let map = |t: &[(f64, f64)], v: f64| {
        let ((v0, p0), (v1, p1)) = (t[0], t[t.len() - 1]);
        p0 + (v - v0) * (p1 - p0) / (v1 - v0)
    };
    assert!(
        ticks[0].len() >= 3 && ticks[1].len() >= 3,
        "labelled ticks: {ticks:?}"
    );
    for (line, s) in lines.iter().zip(&series) {
        assert_eq!(line.len(), s.points.len(), "{:?}: every point", s.id);
        for (p, q) in line.iter().zip(&s.points) {
            assert!(
                (p[0] - map(&ticks[0], q[0])).abs() < 0.02
                    && (p[1] - map(&ticks[1], q[1])).abs() < 0.02,
                "{:?}: {q:?} drawn at {p:?}",
                s.id
            );
        }
    }
}
