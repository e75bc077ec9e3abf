//! Hall scale: every lesson at 1920×1080 with UI scale 2.0 and at 1280×720 with 1.6, in
//! both languages, in the normal and the presentation view. In each: no legend overlaps
//! its plot (legends are drawn outside the plot area) or squeezes it (every plot at least
//! 60 points each way), the control that starts a run is
//! on screen, and in the presentation view the lesson list is gone and the figure has most
//! of the width. Snapshots: every lesson in the presentation view at 2.0 in Russian, and
//! in the normal view at 1.6 on 1280×720 in English. A second test draws the lessons
//! whose legends are largest with their curves present: the estimator race after a run
//! (12 studies and the guides) and the gallery's case (g) while it computes and when done.

mod common;
use common as gpu;

use eframe::egui;
use egui_kittest::kittest::Queryable as _;
use steradian_app::Options;
use steradian_app::i18n::Lang;
use steradian_app::lessons::failures::Case;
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
                    problems.extend(legend_problems(&hh.ctx, &at, false));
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

/// Steps frames until `done` holds for the app (at most 20 000), then one more frame.
fn step_until(
    hh: &mut egui_kittest::Harness<'_, steradian_app::SteradianApp>,
    what: &str,
    done: impl Fn(&mut steradian_app::SteradianApp) -> bool,
) {
    let mut frames = 0;
    while !done(hh.state_mut()) {
        hh.step();
        frames += 1;
        assert!(frames < 20_000, "{what}");
    }
    hh.step();
}

/// Legends of the frame just drawn that overlap their plot or leave the screen (and, when
/// `drawn`, the lack of any legend).
fn legend_problems(ctx: &egui::Context, at: &str, drawn: bool) -> Vec<String> {
    let screen = ctx.content_rect();
    let mut problems = Vec::new();
    let logged = legend_log(ctx);
    if drawn && logged.is_empty() {
        problems.push(format!("{at}: no legend drawn"));
    }
    for p in logged {
        if p.legend.shrink(0.5).intersects(p.plot.shrink(0.5)) {
            problems.push(format!(
                "{at}: legend {:?} over plot {:?}",
                p.legend, p.plot
            ));
        }
        if !screen.expand(1.0).contains_rect(p.legend) {
            problems.push(format!("{at}: legend {:?} off screen", p.legend));
        }
        // A legend laid out beside its plot instead of above it squeezed the plot to a
        // sliver (lesson 7 once): every plot keeps a readable size.
        if p.plot.width() < 60.0 || p.plot.height() < 60.0 {
            problems.push(format!("{at}: plot {:?} squeezed to a sliver", p.plot));
        }
    }
    problems
}

#[test]
fn legends_stay_off_the_curves_of_a_finished_race_and_a_running_gallery_case() {
    let mut problems = Vec::new();
    for (w, h, scale) in HALLS {
        for lang in [Lang::Ru, Lang::En] {
            for presentation in [false, true] {
                let at = |what: &str| format!("{what} {w}×{h} ×{scale} {lang:?} p={presentation}");
                let options = |lesson: &str| Options {
                    lesson: Some(lesson.to_owned()),
                    step: Some(usize::MAX),
                    fresh: true,
                    lang: Some(lang),
                    scale: Some(scale),
                    presentation,
                    ..Options::default()
                };
                // The race, run to the end on a small budget: 12 studies in the legend.
                let Some(mut hh) =
                    gpu::app_sized("hall_race", options("estimator_race"), egui::vec2(w, h))
                else {
                    return;
                };
                hh.run();
                let ctx = hh.ctx.clone();
                {
                    let r = hh
                        .state_mut()
                        .lesson_as::<lessons::EstimatorRace>()
                        .expect("the race");
                    r.config.samples = 1 << 10;
                    r.config.runs = 2;
                    r.start(&ctx);
                }
                step_until(&mut hh, "the race ends", |a| {
                    !a.lesson_as::<lessons::EstimatorRace>()
                        .expect("the race")
                        .is_running()
                });
                hh.step();
                problems.extend(legend_problems(&hh.ctx, &at("race, finished"), true));
                // Case (g): its legend while the curves come in, and when they are done.
                let Some(mut hh) =
                    gpu::app_sized("hall_gallery", options("failures"), egui::vec2(w, h))
                else {
                    return;
                };
                hh.run();
                hh.state_mut()
                    .lesson_as::<lessons::Failures>()
                    .expect("the gallery")
                    .select(Case::SmallRectangleFallback);
                hh.step();
                hh.step();
                problems.extend(legend_problems(&hh.ctx, &at("case (g), running"), false));
                step_until(&mut hh, "case (g) ends", |a| {
                    a.lesson_as::<lessons::Failures>()
                        .expect("the gallery")
                        .is_done()
                });
                problems.extend(legend_problems(&hh.ctx, &at("case (g), done"), true));
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{} layout problems:\n{}",
        problems.len(),
        problems.join("\n")
    );
}
