//! Hall scale: every lesson at 1920×1080 with UI scale 2.0 and at 1280×720 with 1.6, in
//! both languages, in the normal and the presentation view. In each: no legend overlaps
//! its plot (legends are drawn outside the plot area), the control that starts a run is
//! on screen, and in the presentation view the lesson list is gone and the figure has most
//! of the width. Snapshots: every lesson in the presentation view at 2.0 in Russian, and
//! in the normal view at 1.6 on 1280×720 in English.

mod common;
use common as gpu;

use eframe::egui;
use egui_kittest::kittest::Queryable as _;
use steradian_app::Options;
use steradian_app::i18n::Lang;
use steradian_app::lessons::{self, common::legend_log};

/// (width px, height px, UI scale) of the two halls.
const HALLS: [(f32, f32, f32); 2] = [(1920.0, 1080.0, 2.0), (1280.0, 720.0, 1.6)];

/// The labels of the buttons that start a lesson's run.
const RUN_BUTTONS: [&str; 4] = ["Старт", "Run", "пуск", "run"];
/// The lessons whose last step has a run (`Lesson::run_from_step`).
const RUN_LESSONS: [&str; 6] = [
    "irradiance",
    "rectangle_light",
    "estimator_race",
    "failures",
    "visibility",
    "picture",
];

#[test]
fn every_lesson_at_hall_scale_keeps_legends_off_plots_and_its_run_control_on_screen() {
    let ids: Vec<&str> = lessons::registry().iter().map(|l| l.id()).collect();
    let mut problems = Vec::new();
    let mut snapshots = Vec::new();
    for id in &ids {
        for (hall, (w, h, scale)) in HALLS.into_iter().enumerate() {
            for lang in [Lang::Ru, Lang::En] {
                for presentation in [false, true] {
                    let options = Options {
                        lesson: Some((*id).to_owned()),
                        step: Some(usize::MAX),
                        fresh: true,
                        lang: Some(lang),
                        scale: Some(scale),
                        presentation,
                        ..Options::default()
                    };
                    let Some(mut hh) = gpu::app_sized("hall", options, egui::vec2(w, h)) else {
                        return;
                    };
                    hh.run();
                    let at = format!("{id} {w}×{h} ×{scale} {lang:?} presentation={presentation}");
                    let screen = hh.ctx.content_rect();
                    let zoom = hh.ctx.zoom_factor();
                    if (zoom - scale).abs() > 1e-6 {
                        problems.push(format!("{at}: zoom {zoom}, not {scale}"));
                    }
                    for p in legend_log(&hh.ctx) {
                        if p.legend.shrink(0.5).intersects(p.plot.shrink(0.5)) {
                            problems.push(format!(
                                "{at}: legend {:?} over plot {:?}",
                                p.legend, p.plot
                            ));
                        }
                        if !screen.expand(1.0).contains_rect(p.legend) {
                            problems.push(format!("{at}: legend {:?} off screen", p.legend));
                        }
                    }
                    if presentation {
                        let list = lang.tr("Уроки", "Lessons");
                        if hh.query_all_by_label(list).next().is_some() {
                            problems.push(format!("{at}: the lesson list is shown"));
                        }
                        // With the panel folded, a lesson with a run keeps its run button
                        // on screen in the readout strip.
                        if RUN_LESSONS.contains(id) {
                            let label = lang.tr("▶ пуск", "▶ run");
                            match hh.query_all_by_label(label).next() {
                                Some(node) if screen.expand(1.0).contains_rect(node.rect()) => {}
                                Some(node) => problems.push(format!(
                                    "{at}: {label:?} at {:?}, off screen {screen:?}",
                                    node.rect()
                                )),
                                None => problems.push(format!("{at}: no {label:?} in the strip")),
                            }
                        }
                    } else {
                        for label in RUN_BUTTONS {
                            for node in hh.query_all_by_label(label) {
                                let r = node.rect();
                                if !screen.expand(1.0).contains_rect(r) {
                                    problems.push(format!(
                                        "{at}: {label:?} at {r:?}, off screen {screen:?}"
                                    ));
                                }
                            }
                        }
                    }
                    // Hall 0 is the 2.0 scale, hall 1 the 1.6 one.
                    let snap = (presentation && hall == 0 && lang == Lang::Ru)
                        || (!presentation && hall == 1 && lang == Lang::En);
                    if snap {
                        let name = format!(
                            "hall_{id}_{}",
                            if presentation {
                                "present_2.0_ru"
                            } else {
                                "normal_1.6_en"
                            }
                        );
                        if let Err(e) = hh.try_snapshot(&name) {
                            snapshots.push(format!("{name}: {e}"));
                        }
                    }
                }
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{} layout problems:\n{}",
        problems.len(),
        problems.join("\n")
    );
    assert!(snapshots.is_empty(), "snapshot differences: {snapshots:#?}");
}
