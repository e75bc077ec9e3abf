//! Lesson 11 — what the area form forgets: visibility. The lecture turns
//! E = ∫Ω L cosθ dω into ∫S L cosθ_i cosθ_o / R² dA because testing every direction
//! against the light is awkward; with a blocker between P and the lamp the area form
//! needs V(p, x), a shadow ray per sample, while direction sampling gets visibility from
//! the nearest hit. The lamp's visible part is drawn on the projected hemisphere from the
//! core's exact visible pieces; four estimators run side by side (hemisphere directions,
//! area with and without the shadow ray, solid angle) against the core's exact E with
//! visibility and its sum of the parts.

use eframe::egui::{self, Stroke};
use egui_plot::{HLine, Line, Plot, PlotPoints};
use glam::DVec3;
use steradian::geometry::{Rectangle, Shape};
use steradian::progressive::RunningEstimate;

mod run;
mod settings;

pub use run::{BLOCKED, Run};
pub use settings::{KINDS, Settings};

use run::{BLOCKER, COLORS, HATCH, LAMP, Mark, Method, SKY};

use super::common::{self, Key, with_legend};
use super::sampling::{self, SamplingRun};
use super::{Cx, Lesson, LessonInfo};
use crate::format::readout;
use crate::hemisphere::{Disc, in_spherical_polygon};
use crate::i18n::{Lang, Tr, method_name};

/// The visibility lesson.
pub struct Visibility {
    /// The inputs.
    pub settings: Settings,
    run: SamplingRun<Settings, Run>,
}

impl Default for Visibility {
    fn default() -> Self {
        Self {
            settings: Settings::default(),
            run: SamplingRun::new(Run::new),
        }
    }
}

super::sampling::impl_sampled!(Visibility, Run);

impl Visibility {
    /// The running estimate of panel `i` (0..4), if its estimator applies.
    #[must_use]
    pub fn estimate(&self, i: usize) -> Option<RunningEstimate> {
        let m = self.run.run()?.methods.get(i)?;
        m.tracer.is_ok().then_some(m.estimate)
    }

    /// The projected hemisphere: the visible part of the lamp (bright, the core's exact
    /// pieces), its hidden part (dim and hatched), the blocker, the sky; the outlines of lamp and
    /// blocker.
    fn scene_panel(
        ui: &mut egui::Ui,
        run: &Run,
        (side, line): (f32, f32),
        (blocker, sky): (bool, bool),
    ) {
        let (rect, _) = ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::hover());
        let painter = ui.painter_at(rect);
        let disc = Disc::new(rect, DVec3::Z);
        disc.background(&painter, ui.visuals().text_color());
        if blocker {
            if sky {
                painter.circle_filled(disc.center, disc.radius, SKY.gamma_multiply(0.35));
            }
            for (piece, color) in &run.regions {
                disc.fill_spherical(&painter, piece, *color);
            }
            // The hidden part hatched: in the lamp, in none of its visible pieces.
            if let Some((lamp, pieces)) = run::hidden_part(&run.regions) {
                let inside = |d: DVec3| {
                    in_spherical_polygon(lamp, d)
                        && !pieces.iter().any(|q| in_spherical_polygon(q, d))
                };
                let spacing = (disc.radius / 14.0).max(3.0 * line);
                disc.hatch(&painter, inside, spacing, Stroke::new(line, HATCH));
            }
        }
        if let Some(r) = &run.lamp {
            outline(&disc, &painter, r, Stroke::new(1.5 * line, LAMP));
        }
        if blocker && let Some(Shape::Rectangle(b)) = &run.blocker {
            outline(&disc, &painter, b, Stroke::new(1.5 * line, BLOCKER));
        }
    }

    fn panel(ui: &mut egui::Ui, i: usize, m: &Method, run: &Run, (side, line): (f32, f32)) {
        let (rect, _) = ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::hover());
        let painter = ui.painter_at(rect);
        if i == 1 || i == 2 {
            let area = rect.shrink(0.05 * side);
            painter.rect_filled(area, 2.0, LAMP.gamma_multiply(0.15));
            painter.rect_stroke(
                area,
                2.0,
                Stroke::new(1.5 * line, LAMP),
                egui::StrokeKind::Middle,
            );
            for mark in &m.marks {
                if let Mark::Uv([u, v], c) = mark {
                    let q = egui::pos2(
                        area.left() + area.width() * *u as f32,
                        area.top() + area.height() * *v as f32,
                    );
                    painter.circle_filled(q, 2.0 * line, *c);
                }
            }
            return;
        }
        let disc = Disc::new(rect, DVec3::Z);
        disc.background(&painter, ui.visuals().text_color());
        if let Some(r) = &run.lamp {
            outline(&disc, &painter, r, Stroke::new(1.5 * line, LAMP));
        }
        if let Some(Shape::Rectangle(b)) = &run.blocker {
            outline(&disc, &painter, b, Stroke::new(1.5 * line, BLOCKER));
        }
        for mark in &m.marks {
            if let Mark::Dir(d, c) = mark
                && let Some(q) = disc.to_screen(*d)
            {
                painter.circle_filled(q, 1.8 * line, *c);
            }
        }
    }

    fn convergence(ui: &mut egui::Ui, settings: &Settings, run: &Run, lang: Lang) {
        let lw = crate::lessons::common::plot_width(ui);
        let keys: Vec<Key> = KINDS
            .iter()
            .zip(COLORS)
            .map(|(k, c)| Key::new(method_name(*k, lang), c, common::Mark::Line))
            .collect();
        let bias = run
            .exact
            .as_ref()
            .ok()
            .filter(|x| x.e > 0.0 && (x.sum_of_parts - x.e).abs() > 1e-12 * x.e)
            .map(|x| ((x.sum_of_parts - x.e) / x.e).abs().log10());
        with_legend(ui, &keys, |ui| {
            Plot::new("visibility_convergence")
                .x_axis_label("N")
                .y_axis_label(lang.tr("|отн. ошибка|", "|relative error|"))
                .x_axis_formatter(common::pow10_label)
                .y_axis_formatter(common::pow10_label)
                .allow_scroll(false)
                .include_x(0.0)
                .include_x((settings.samples as f64).log10())
                .include_y(0.5)
                .include_y(-4.0)
                .show(ui, |plot| {
                    if let Some(b) = bias {
                        plot.hline(
                            HLine::new(lang.tr("сумма частей", "sum of the parts"), b)
                                .color(COLORS[2].gamma_multiply(0.6)),
                        );
                    }
                    for (i, m) in run.methods.iter().enumerate() {
                        plot.line(
                            Line::new(
                                method_name(KINDS[i], lang),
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

/// The blocker's sliders, the sky and the run controls.
fn settings_controls(ui: &mut egui::Ui, s: &mut Settings, lang: Lang) {
    ui.label(lang.tr("Преграда", "Blocker"));
    ui.add(egui::Slider::new(&mut s.blocker_x, -1.5..=1.5).text("x"));
    ui.add(egui::Slider::new(&mut s.blocker_z, 0.05..=0.95).text(lang.tr("высота", "height")));
    ui.add(egui::Slider::new(&mut s.blocker_width, 0.05..=3.0).text(lang.tr("ширина", "width")));
    ui.add(egui::Slider::new(&mut s.blocker_depth, 0.05..=3.0).text(lang.tr("глубина", "depth")));
    ui.add(
        egui::Slider::new(&mut s.blocker_tilt_deg, -80.0..=80.0)
            .text(lang.tr("наклон, °", "tilt, °")),
    );
    ui.checkbox(&mut s.sky, lang.tr("равномерное небо", "uniform sky"));
    if s.sky {
        ui.add(egui::Slider::new(&mut s.sky_radiance, 0.0..=2.0).text("L₀"));
    }
    sampling::run_controls(
        ui,
        lang,
        (&mut s.points, &mut s.samples, &mut s.seed, &mut s.per_frame),
        256,
    );
}

/// The outline of rectangle `r` on the projected hemisphere.
fn outline(disc: &Disc, painter: &egui::Painter, r: &Rectangle, stroke: Stroke) {
    let c = r.corner();
    let [e1, e2] = r.edges();
    disc.outline(
        painter,
        DVec3::ZERO,
        &[c, c + e1, c + e1 + e2, c + e2],
        stroke,
    );
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "visibility",
    title: Tr::new(
        "Видимость: что забывает интеграл по площади",
        "Visibility: what the area form forgets",
    ),
    figure: Tr::new(
        "Раздел 3. Источник за преградой",
        "Section 3. A lamp behind a blocker",
    ),
    formula: "E = ∫_S L V(p, x) cosθ_i cosθ_o / R² dA = ∫_Ω L(nearest hit) cosθ dω",
    text: Tr::new(
        "Переход к интегралу по площади источника верен, только если источник виден \
             целиком. С преградой нужен множитель видимости V(p, x): луч тени на каждую \
             точку. Выборка направлений получает видимость даром: считается ближайшая \
             поверхность. Без луча тени оценка сходится к сумме частей — неверному числу.",
        "The area form holds only when the whole lamp is seen. With a blocker it needs \
             the visibility V(p, x): a shadow ray per point. Direction sampling gets \
             visibility for free: the nearest surface counts. Without the shadow ray the \
             area estimate converges to the sum of the parts, a wrong number.",
    ),
    steps: &[
        Tr::new("Источник и точное E", "The lamp and its exact E"),
        Tr::new(
            "Преграда: видимая часть источника",
            "The blocker: the lamp's visible part",
        ),
        Tr::new(
            "Направления: ближайшее попадание",
            "Directions: the nearest hit",
        ),
        Tr::new("Площадь с лучом тени", "Area sampling with the shadow ray"),
        Tr::new(
            "Площадь без луча тени",
            "Area sampling without the shadow ray",
        ),
        Tr::new(
            "Все оценки против точного E",
            "All estimators against the exact E",
        ),
    ],
};

impl Lesson for Visibility {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let Some((settings, run)) = self.run.get() else {
            return;
        };
        let lang = cx.lang;
        let shown = cx.step.saturating_sub(1).min(KINDS.len());
        let count = (shown + 1) as f32;
        let side = ((ui.available_width() - 8.0 * count) / count.max(2.0)).clamp(80.0, 420.0);
        ui.horizontal_top(|ui| {
            ui.vertical(|ui| {
                ui.set_width(side);
                ui.label(lang.tr("что видит P", "what P sees"));
                Self::scene_panel(ui, run, (side, cx.line), (cx.step >= 1, settings.sky));
            });
            for (i, m) in run.methods.iter().enumerate().take(shown) {
                ui.vertical(|ui| {
                    ui.set_width(side);
                    ui.label(
                        egui::RichText::new(format!("{}. {}", i + 1, method_name(KINDS[i], lang)))
                            .color(COLORS[i]),
                    );
                    match &m.tracer {
                        Ok(_) => Self::panel(ui, i, m, run, (side, cx.line)),
                        Err(e) => {
                            ui.colored_label(ui.visuals().error_fg_color, e.to_string());
                        }
                    }
                });
            }
        });
        if cx.step >= 5 {
            Self::convergence(ui, settings, run, lang);
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        if cx.step >= 2 {
            self.run.row(ui, lang, &self.settings);
        }
        if let Some((_, run)) = self.run.get() {
            let exact = run.exact.as_ref().map_err(Clone::clone);
            if cx.step == 0 {
                // Step 1 shows the lamp alone: its E with nothing in the way.
                readout(
                    ui,
                    lang.tr("точное E источника", "exact E of the lamp"),
                    &exact.clone().map(|x| x.lamp_alone),
                    "W/m²",
                );
            } else {
                readout(
                    ui,
                    lang.tr("точное E с видимостью", "exact E with visibility"),
                    &exact.clone().map(|x| x.e),
                    "W/m²",
                );
                readout(
                    ui,
                    lang.tr(
                        "сумма частей (без видимости)",
                        "sum of the parts (no visibility)",
                    ),
                    &exact.clone().map(|x| x.sum_of_parts),
                    "W/m²",
                );
                readout(
                    ui,
                    lang.tr("видимый телесный угол", "visible solid angle"),
                    &exact.clone().map(|x| x.visible_omega),
                    "sr",
                );
                readout(
                    ui,
                    lang.tr("видимая доля источника", "fraction of the lamp seen"),
                    &exact.clone().map(|x| x.fraction_seen()),
                    "",
                );
            }
            for (i, m) in run
                .methods
                .iter()
                .enumerate()
                .take(cx.step.saturating_sub(1))
            {
                ui.separator();
                let name = method_name(KINDS[i], lang);
                ui.label(egui::RichText::new(format!("{}. {name}", i + 1)).color(COLORS[i]));
                if let Err(e) = &m.tracer {
                    ui.colored_label(ui.visuals().error_fg_color, e.to_string());
                    continue;
                }
                sampling::estimate_readouts(ui, name, &m.estimate, lang);
            }
            if cx.step >= 2 {
                ui.separator();
                ui.label(
                    egui::RichText::new(lang.tr(
                        "красный: направление в преграду или точка, которую она скрывает",
                        "red: a direction into the blocker, or a point it hides",
                    ))
                    .color(BLOCKED),
                );
            }
        }
        ui.separator();
        settings_controls(ui, &mut self.settings, lang);
    }

    /// Sampling starts with step 3 (directions).
    /// The convergence chart once step 6 shows it: |relative error| against N per
    /// estimator, and the sum-of-the-parts bias as a flat line.
    fn charts(&self, lang: Lang, step: usize) -> Vec<crate::svg::Chart> {
        use crate::svg::{Chart, Dash, Series};
        let Some(run) = self.run.run().filter(|_| step >= 5) else {
            return Vec::new();
        };
        let mut series: Vec<Series> = run
            .methods
            .iter()
            .enumerate()
            .map(|(i, m)| Series {
                name: method_name(KINDS[i], lang).to_owned(),
                color: COLORS[i],
                dash: Dash::Solid,
                points: m.history.clone(),
            })
            .collect();
        if series.iter().all(|s| s.points.is_empty()) {
            return Vec::new();
        }
        if let Ok(x) = &run.exact
            && x.e > 0.0
            && (x.sum_of_parts - x.e).abs() > 1e-12 * x.e
        {
            let b = ((x.sum_of_parts - x.e) / x.e).abs().log10();
            let end = (self.settings.samples.max(2) as f64).log10();
            series.push(Series {
                name: lang.tr("сумма частей", "sum of the parts").to_owned(),
                color: COLORS[2].gamma_multiply(0.6),
                dash: Dash::Dashed,
                points: vec![[0.0, b], [end, b]],
            });
        }
        vec![Chart {
            title: lang.tr("Ошибка против N", "Error against N").to_owned(),
            x_label: "N".into(),
            y_label: lang.tr("|отн. ошибка|", "|relative error|").into(),
            series,
            linear_x: false,
            linear_y: false,
        }]
    }
    fn run_from_step(&self) -> Option<usize> {
        Some(2)
    }
    super::sampling::sampling_lesson_methods!();
}
