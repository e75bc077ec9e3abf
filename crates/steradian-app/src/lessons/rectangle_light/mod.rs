//! Lesson 8 — the rectangle light: directions vs area. The same integral
//! E = ∫Ω L cosθ dω = ∫S L cosθ_i cosθ_o / R² dA estimated four ways side by side with the
//! same N: hemisphere directions tested against the light (hits and misses), points on
//! the rectangle's area, directions in its solid angle (Ureña's spherical rectangle) and
//! directions with pdf ~ cosθ over it (projected solid angle). All four converge to the
//! core's analytic E; the hit rate explains why the first converges slowest.

use eframe::egui::{self, Color32, Stroke};
use egui_plot::{Line, Plot, PlotPoints};
use glam::DVec3;
use steradian::estimate::estimators::EstimatorKind;
use steradian::geometry::{Rectangle, Shape};
use steradian::progressive::{RunningEstimate, Tracer};
use steradian::sampling::area::invert_rectangle;

mod settings;

pub use settings::Settings;

use super::common::{self, Key, with_legend};
use super::sampling::{self, Samples, SamplingRun};
use super::{Cx, Lesson, LessonInfo};
use crate::format::readout;
use crate::hemisphere::{self, Disc};
use crate::i18n::{Lang, Tr};

/// What a panel draws of one sample.
#[derive(Debug, Clone, Copy)]
enum SampleMark {
    /// A direction.
    Dir(DVec3, Color32),
    /// A point on the rectangle in its (u, v) coordinates.
    Uv([f64; 2], Color32),
}

/// One estimator's run.
struct Method {
    tracer: steradian::Result<Tracer>,
    estimate: RunningEstimate,
    marks: Vec<SampleMark>,
    /// (log10 N, log10 |relative error|).
    history: Vec<[f64; 2]>,
}

/// The four estimators' runs of one setting, with the exact E.
pub struct Run {
    exact: steradian::Result<f64>,
    rect: Option<Rectangle>,
    /// Every lamp and blocker of the scene, for the direction panels.
    outlines: Vec<hemisphere::Outline>,
    /// The receiver's point and normal.
    receiver: (DVec3, DVec3),
    methods: Vec<Method>,
}

/// The rectangle-light lesson.
pub struct RectangleLight {
    /// The inputs.
    pub settings: Settings,
    run: SamplingRun<Settings, Run>,
}

impl Default for RectangleLight {
    fn default() -> Self {
        Self {
            settings: Settings::default(),
            run: SamplingRun::new(Run::new),
        }
    }
}

const COLORS: [Color32; 4] = [
    Color32::from_rgb(120, 160, 255),
    Color32::from_rgb(255, 140, 30),
    Color32::from_rgb(120, 220, 120),
    Color32::from_rgb(230, 90, 200),
];

fn panel_name(i: usize, kind: EstimatorKind, lang: Lang) -> String {
    format!("{}. {}", i + 1, crate::i18n::method_name(kind, lang))
}

impl Run {
    /// The runs of `s` (no samples taken), with the core's exact E.
    fn new(s: &Settings) -> Self {
        let scene = s.scene().ok();
        Self {
            exact: s.scene().and_then(|sc| sc.evaluate().map(|e| e.irradiance)),
            outlines: scene
                .as_ref()
                .map(hemisphere::scene_outlines)
                .unwrap_or_default(),
            receiver: scene.as_ref().map_or((DVec3::ZERO, DVec3::Z), |sc| {
                (sc.receiver().point(), sc.receiver().normal())
            }),
            rect: if s.scene_toml.is_some() {
                // A menu scene: the area panel shows its first rectangle lamp.
                s.scene().ok().and_then(|sc| {
                    sc.emitters().iter().find_map(|e| match e.shape() {
                        Shape::Rectangle(r) => Some(*r),
                        _ => None,
                    })
                })
            } else {
                match s.params().shape() {
                    Ok(Shape::Rectangle(r)) => Some(r),
                    _ => None,
                }
            },
            methods: (0..4)
                .map(|i| Method {
                    tracer: s.tracer(i),
                    estimate: RunningEstimate::new(),
                    marks: Vec::new(),
                    history: Vec::new(),
                })
                .collect(),
        }
    }
}

impl Samples for Run {
    /// Takes the next `count` samples of every estimator (fewer at the runs' end).
    fn take(&mut self, count: u64) -> bool {
        let exact = self.exact.as_ref().ok().copied();
        let scale = exact.unwrap_or(1.0);
        let mut done = true;
        for (i, m) in self.methods.iter_mut().enumerate() {
            let Ok(t) = &m.tracer else { continue };
            let k = m.estimate.count();
            for s in t.samples(k, k + count) {
                m.estimate.push(&s);
                if let Some(p) = s.parts.first() {
                    let mark = match (i, p.point, &self.rect) {
                        (0, _, _) => SampleMark::Dir(
                            p.dir,
                            if p.hit.is_some() {
                                hemisphere::HIT
                            } else {
                                hemisphere::MISS
                            },
                        ),
                        (_, Some(x), Some(r)) => SampleMark::Uv(
                            invert_rectangle(x, r).unwrap_or([0.5, 0.5]),
                            hemisphere::contribution_color(s.contribution, scale),
                        ),
                        _ => SampleMark::Dir(
                            p.dir,
                            hemisphere::contribution_color(s.contribution, scale),
                        ),
                    };
                    m.marks.push(mark);
                }
                sampling::push_history(&mut m.history, &m.estimate, exact);
            }
            done &= m.estimate.count() >= t.len();
        }
        done
    }
}

super::sampling::impl_sampled!(RectangleLight, Run);

impl RectangleLight {
    /// The lamps and blockers the direction panels outline (none before the run exists).
    #[must_use]
    pub fn outlines(&self) -> &[hemisphere::Outline] {
        self.run.run().map_or(&[], |r| r.outlines.as_slice())
    }

    /// The running estimate of panel `i` (0..4), if its estimator applies.
    #[must_use]
    pub fn estimate(&self, i: usize) -> Option<RunningEstimate> {
        let m = self.run.run()?.methods.get(i)?;
        m.tracer.is_ok().then_some(m.estimate)
    }

    fn panel(
        ui: &mut egui::Ui,
        i: usize,
        m: &Method,
        run: &Run,
        lang: Lang,
        (side, line): (f32, f32),
    ) {
        let (rect, _) = ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::hover());
        let painter = ui.painter_at(rect);
        let fg = ui.visuals().text_color();
        if i == 1 {
            let Some(r) = &run.rect else { return };
            let [e1, e2] = r.edges();
            let (a, b) = (e1.length(), e2.length());
            let s = 0.9 * side / a.max(b) as f32;
            let (w, h) = (s * a as f32, s * b as f32);
            let area = egui::Rect::from_center_size(rect.center(), egui::vec2(w, h));
            painter.rect_filled(area, 2.0, hemisphere::LAMP.gamma_multiply(0.15));
            painter.rect_stroke(
                area,
                2.0,
                Stroke::new(1.5 * line, hemisphere::LAMP),
                egui::StrokeKind::Middle,
            );
            for mark in &m.marks {
                if let SampleMark::Uv([u, v], c) = mark {
                    let q = egui::pos2(area.left() + w * *u as f32, area.top() + h * *v as f32);
                    painter.circle_filled(q, 2.0 * line, *c);
                }
            }
            let _ = lang;
            return;
        }
        let (p, normal) = run.receiver;
        let disc = Disc::new(rect, normal);
        disc.background(&painter, fg);
        // Every lamp and blocker of the scene (the sliders' one rectangle, or a menu
        // scene's lamps and blockers).
        disc.outlines(&painter, p, &run.outlines, 1.5 * line);
        for mark in &m.marks {
            if let SampleMark::Dir(d, c) = mark
                && let Some(q) = disc.to_screen(*d)
            {
                painter.circle_filled(q, 1.8 * line, *c);
            }
        }
    }
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "rectangle_light",
    title: Tr::new(
        "Прямоугольный источник: направления и площадь",
        "The rectangle light: directions vs area",
    ),
    figure: Tr::new(
        "Раздел 3. Интеграл по направлениям и по площади",
        "Section 3. The integral over directions and over area",
    ),
    formula: "∫_Ω F dω = ∫_S F cosθ_o / R² dA;   E = ∫_S L cosθ_i cosθ_o / R² dA",
    text: Tr::new(
        "Один и тот же E при одном N четырьмя способами: направления по полусфере \
             (попадания и промахи), точки на площади прямоугольника с весом \
             cosθ_i cosθ_o / R², направления в его телесном угле (сферический прямоугольник \
             Уренья) и по проецированному телесному углу (pdf ~ cosθ). Все сходятся к точному E.",
        "The same E with the same N four ways: hemisphere directions (hits and misses), \
             points on the rectangle's area weighted by cosθ_i cosθ_o / R², directions in its \
             solid angle (Ureña's spherical rectangle) and in its projected solid angle \
             (pdf ~ cosθ). All converge to the exact E.",
    ),
    steps: &[
        Tr::new(
            "Выборка по полусфере: попадания и промахи",
            "Hemisphere sampling: hits and misses",
        ),
        Tr::new("Выборка по площади", "Area sampling"),
        Tr::new("Выборка по телесному углу", "Solid-angle sampling"),
        Tr::new(
            "Выборка по проецированному телесному углу",
            "Projected-solid-angle sampling",
        ),
        Tr::new(
            "Сходимость: |ошибка| против N",
            "Convergence: |error| against N",
        ),
    ],
};

impl Lesson for RectangleLight {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lw = crate::lessons::common::plot_width(ui);
        let Some((settings, run)) = self.run.get() else {
            return;
        };
        let kinds = settings.kinds();
        let shown = (cx.step + 1).min(4);
        let side = ((ui.available_width() - 24.0) / 4.0).clamp(80.0, 400.0);
        ui.horizontal_top(|ui| {
            for (i, m) in run.methods.iter().enumerate().take(shown) {
                ui.vertical(|ui| {
                    ui.set_width(side);
                    ui.label(
                        egui::RichText::new(panel_name(i, kinds[i], cx.lang)).color(COLORS[i]),
                    );
                    match &m.tracer {
                        Ok(_) => Self::panel(ui, i, m, run, cx.lang, (side, cx.line)),
                        Err(e) => {
                            ui.colored_label(ui.visuals().error_fg_color, e.to_string());
                        }
                    }
                });
            }
        });
        if cx.step >= 4 {
            for (i, m) in run.methods.iter().enumerate() {
                if m.estimate.count() > 0 && m.history.is_empty() {
                    ui.label(
                        egui::RichText::new(format!(
                            "{}: {}",
                            crate::i18n::method_name(kinds[i], cx.lang),
                            cx.lang.tr(
                                "ошибка равна 0 в пределах округления — на логарифмической оси не видна",
                                "error 0 to rounding: not drawn on the log axis",
                            )
                        ))
                        .color(COLORS[i]),
                    );
                }
            }
            let keys: Vec<Key> = (0..run.methods.len())
                .map(|i| {
                    let name = crate::i18n::method_name(kinds[i], cx.lang);
                    Key::new(name, COLORS[i], common::Mark::Line)
                })
                .collect();
            with_legend(ui, &keys, |ui| {
                Plot::new("rectangle_light_convergence")
                    .x_axis_label("N")
                    .y_axis_label(cx.lang.tr("|отн. ошибка|", "|relative error|"))
                    .x_axis_formatter(common::pow10_label)
                    .y_axis_formatter(common::pow10_label)
                    .allow_scroll(false)
                    .include_x(0.0)
                    .include_x((settings.samples as f64).log10())
                    .include_y(0.5)
                    .include_y(-4.0)
                    .show(ui, |plot| {
                        for (i, m) in run.methods.iter().enumerate() {
                            plot.line(
                                Line::new(
                                    crate::i18n::method_name(kinds[i], cx.lang),
                                    PlotPoints::from(m.history.clone()),
                                )
                                .width(lw)
                                .color(COLORS[i]),
                            );
                        }
                    })
                    .response
                    .rect
            });
        }
    }

    #[allow(clippy::too_many_lines)] // readouts of four estimators, then the controls
    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        self.run.row(ui, lang, &self.settings);
        if let Some((settings, run)) = self.run.get() {
            readout(ui, lang.tr("точное E", "exact E"), &run.exact, "W/m²");
            let kinds = settings.kinds();
            for (i, m) in run.methods.iter().enumerate() {
                ui.separator();
                ui.label(egui::RichText::new(panel_name(i, kinds[i], lang)).color(COLORS[i]));
                if let Err(e) = &m.tracer {
                    ui.colored_label(ui.visuals().error_fg_color, e.to_string());
                    continue;
                }
                let est = m.estimate;
                let name = crate::i18n::method_name(kinds[i], lang);
                if !sampling::estimate_readouts(ui, name, &est, lang) {
                    continue;
                }
                let rel = run
                    .exact
                    .as_ref()
                    .map(|e| est.relative_error(*e))
                    .map_err(Clone::clone);
                readout(
                    ui,
                    &format!("{name}: {}", lang.tr("отн. ошибка", "rel. error")),
                    &rel,
                    "",
                );
                if i == 0
                    && let Some(h) = est.hit_rate()
                {
                    readout(
                        ui,
                        &format!("{name}: {}", lang.tr("доля попаданий", "hit rate")),
                        &Ok(h),
                        "",
                    );
                }
            }
            ui.separator();
            ui.label(lang.tr(
                "В источник попадает лишь доля h направлений полусферы: промахи дают ноль, \
                 дисперсия растёт примерно как 1/h, и при том же N ошибка больше, чем у \
                 выборки по источнику, где попадает каждое направление.",
                "Only a fraction h of the hemisphere directions hits the light: misses add \
                 zero, the variance grows roughly like 1/h, and at the same N the error is \
                 larger than with light sampling, where every direction hits.",
            ));
            if cx.step >= 1 {
                hemisphere::legend(
                    ui,
                    lang.tr(
                        "цвет (2–4): вклад f/pdf; на площади он равен L·A·cosθ_i cosθ_o / R²",
                        "colour (2–4): contribution f/pdf; on the area it is L·A·cosθ_i cosθ_o / R²",
                    ),
                    run.exact.as_ref().copied().unwrap_or(1.0),
                    lang,
                );
            }
        }
        ui.separator();
        let s = &mut self.settings;
        if s.scene_toml.is_some() {
            let back = lang.tr("вернуть прямоугольник", "back to the rectangle");
            super::common::menu_scene_row(ui, lang, (&mut s.scene_toml, &s.scene_name), back);
        } else {
            rectangle_controls(ui, s, lang);
        }
        ui.checkbox(
            &mut s.cosine,
            lang.tr(
                "полусфера: косинусная выборка",
                "hemisphere: cosine sampling",
            ),
        );
        sampling::run_controls(
            ui,
            lang,
            (&mut s.points, &mut s.samples, &mut s.seed, &mut s.per_frame),
            256,
        );
    }

    /// Every step shows the methods' panels.
    fn run_from_step(&self) -> Option<usize> {
        Some(0)
    }
    // A scene from the Scene menu is sampled instead of the lesson's own.
    super::sampling::menu_scene_methods!();
    super::sampling::sampling_lesson_methods!();
}

/// The sliders of the rectangle: size, height, tilt and offset.
fn rectangle_controls(ui: &mut egui::Ui, s: &mut Settings, lang: Lang) {
    ui.add(
        egui::Slider::new(&mut s.width, 0.05..=4.0)
            .logarithmic(true)
            .text(lang.tr("ширина", "width")),
    );
    ui.add(
        egui::Slider::new(&mut s.depth, 0.05..=4.0)
            .logarithmic(true)
            .text(lang.tr("глубина", "depth")),
    );
    ui.add(
        egui::Slider::new(&mut s.height, 0.1..=5.0)
            .logarithmic(true)
            .text(lang.tr("высота", "height")),
    );
    ui.add(egui::Slider::new(&mut s.tilt_deg, -80.0..=80.0).text(lang.tr("наклон, °", "tilt, °")));
    ui.add(egui::Slider::new(&mut s.offset, -3.0..=3.0).text(lang.tr("смещение", "offset")));
}
