//! Lesson 6 — irradiance as an integral over directions: E(p, n) = ∫Ω L cosθ dω,
//! estimated by sampling directions over the receiver's hemisphere. The directions are
//! drawn on the unit sphere as they are taken (a few per frame, a fixed number of samples
//! per frame), each coloured by its contribution L cosθ / pdf; the running estimate is
//! plotted against N with the exact E of the core's `Scene::evaluate`.

use eframe::egui::{self, Color32};
use egui_plot::{Line, Plot, PlotPoints};
use glam::DVec3;
use steradian::estimate::estimators::SampleTrace;
use steradian::progressive::{RunningEstimate, Tracer};

mod settings;

pub use settings::{ESTIMATORS, Light, Settings};

use super::sampling::{self, Samples, SamplingRun};
use super::{Cx, Lesson, LessonInfo};
use crate::format::{number, readout};
use crate::hemisphere;
use crate::i18n::Tr;
use crate::sphere::{self, Camera, Fill, Handle, SphereScene};

/// A run in progress: the tracer, the estimate so far and what is drawn of it.
pub struct Run {
    tracer: Tracer,
    exact: steradian::Result<f64>,
    estimate: RunningEstimate,
    /// (direction, colour) of every sample taken.
    dirs: Vec<(DVec3, Color32)>,
    /// The last sample taken.
    last: Option<SampleTrace>,
    /// The lamps and blockers the sphere view does not draw itself (a menu scene's
    /// lamps after the first, and its blockers).
    others: Vec<hemisphere::Outline>,
    /// (N, estimate) after each sample.
    history: Vec<[f64; 2]>,
}

/// The irradiance lesson.
pub struct Irradiance {
    /// The inputs.
    pub settings: Settings,
    /// The camera.
    pub camera: Camera,
    /// Where the view drew its drag handle (the lamp's centre) last frame, screen points
    /// (for tests and tools that drive the view).
    pub handles_on_screen: Vec<egui::Pos2>,
    run: SamplingRun<Settings, steradian::Result<Run>>,
}

impl Default for Irradiance {
    fn default() -> Self {
        Self {
            settings: Settings::default(),
            // From higher up than the default, so that a light above is seen face on.
            camera: Camera {
                pitch: 0.75,
                distance: 7.0,
                ..Camera::default()
            },
            handles_on_screen: Vec::new(),
            run: SamplingRun::new(Run::new),
        }
    }
}

impl Run {
    /// The run of `settings` (no samples taken), with the exact E of the core's evaluation.
    fn new(settings: &Settings) -> steradian::Result<Self> {
        settings.tracer().map(|tracer| Self {
            tracer,
            exact: settings
                .scene()
                .and_then(|s| s.evaluate())
                .map(|e| e.irradiance),
            estimate: RunningEstimate::new(),
            dirs: Vec::new(),
            last: None,
            others: match (&settings.scene_toml, settings.scene()) {
                (Some(_), Ok(scene)) => hemisphere::scene_outlines(&scene)
                    .into_iter()
                    .filter(|o| !(o.lamp && o.index == 0))
                    .collect(),
                _ => Vec::new(),
            },
            history: Vec::new(),
        })
    }
}

impl Samples for steradian::Result<Run> {
    fn take(&mut self, count: u64) -> bool {
        let Ok(run) = self else {
            return true;
        };
        let k = run.estimate.count();
        let scale = run.exact.as_ref().copied().unwrap_or(1.0);
        for s in run.tracer.samples(k, k + count) {
            run.estimate.push(&s);
            if let Some(p) = s.parts.first() {
                run.dirs
                    .push((p.dir, hemisphere::contribution_color(s.contribution, scale)));
            }
            run.history
                .push([run.estimate.count() as f64, run.estimate.mean()]);
            run.last = Some(s);
        }
        run.estimate.count() >= run.tracer.len()
    }
}

super::sampling::impl_sampled!(Irradiance, steradian::Result<Run>);

impl Irradiance {
    /// The running estimate (samples taken so far), if the scene is valid.
    #[must_use]
    pub fn estimate(&self) -> Option<RunningEstimate> {
        match self.run.run() {
            Some(Ok(run)) => Some(run.estimate),
            _ => None,
        }
    }
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "irradiance",
    title: Tr::new(
        "Облучённость как интеграл по направлениям",
        "Irradiance as an integral over directions",
    ),
    figure: Tr::new(
        "Облучённость E(p, n): выборка направлений",
        "Irradiance E(p, n): sampling directions",
    ),
    formula: "E(p,n) = ∫_Ω L cosθ dω ≈ (1/N) Σ L(ω_k) cosθ_k / pdf(ω_k)",
    text: Tr::new(
        "Точка p с нормалью n принимает свет со всей полусферы направлений. Метод Монте-Карло \
             берёт направления ω_k с плотностью pdf и усредняет L cosθ / pdf: каждое \
             направление окрашено по своему вкладу. Среднее сходится к точному E. Источник \
             можно перетаскивать за его маркер.",
        "A point p with normal n receives light from the whole hemisphere of directions. \
             Monte Carlo takes directions ω_k with density pdf and averages L cosθ / pdf: each \
             direction is coloured by its contribution. The mean converges to the exact E. Drag \
             the emitter by its handle.",
    ),
    steps: &[
        Tr::new("Приёмник p и нормаль n", "Receiver p and normal n"),
        Tr::new("Одно направление и его cosθ", "One direction and its cosθ"),
        Tr::new(
            "Много направлений, цвет — вклад",
            "Many directions, coloured by contribution",
        ),
        Tr::new("Текущая оценка против N", "The running estimate against N"),
    ],
};

impl Lesson for Irradiance {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    /// The running estimate once step 4 shows it and a sample is taken.
    fn charts(&self, lang: crate::i18n::Lang, step: usize) -> Vec<crate::svg::Chart> {
        match self.run.run() {
            Some(Ok(r)) if step >= 3 && !r.history.is_empty() => vec![running_chart(r, lang)],
            _ => Vec::new(),
        }
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let (center, n, shape) = self.settings.view_parts();
        let run = match self.run.run() {
            Some(Ok(run)) => Some(run),
            _ => None,
        };
        let points = if cx.step >= 2 {
            run.map(|r| {
                hemisphere::direction_points(
                    (self.run.generation() << 32) | r.estimate.count(),
                    center,
                    1.0,
                    &r.dirs,
                )
            })
        } else {
            None
        };
        let focus = shape
            .as_ref()
            .map(|s| center + 0.4 * (sphere::anchor(s) - center));
        let scene = SphereScene {
            center,
            horizon: Some(n),
            shape,
            focus,
            fill: Fill::Projection,
            points,
            ..SphereScene::default()
        };
        let size = if cx.step >= 3 {
            egui::vec2(ui.available_width(), ui.available_height() * 0.6)
        } else {
            ui.available_size()
        };
        let handles: Vec<Handle> = match &scene.shape {
            Some(s) if self.settings.light_draggable() => vec![Handle {
                at: sphere::anchor(s),
                color: Color32::from_rgb(250, 230, 120),
            }],
            _ => Vec::new(),
        };
        let (resp, proj, moved) = sphere::show_tracking_handles(
            ui,
            &mut self.camera,
            &scene,
            (cx.gpu, cx.line),
            Some(size),
            &handles,
            &mut self.handles_on_screen,
        );
        if let Some(m) = moved {
            let o = DVec3::from_array(self.settings.light_offset) + m.to - handles[m.index].at;
            self.settings.light_offset = o.to_array();
        }
        let painter = ui.painter_at(resp.rect);
        let text = ui.visuals().text_color();
        proj.line(
            &painter,
            center,
            center + 1.4 * n,
            egui::Stroke::new(2.5 * cx.line, Color32::LIGHT_GREEN),
        );
        proj.text(&painter, center + 1.4 * n, "n", Color32::LIGHT_GREEN);
        if let Some(r) = run {
            hemisphere::outlines_3d(&proj, &painter, &r.others, 1.5 * cx.line);
            // Their solid angles: the shapes projected onto the unit sphere about p,
            // filled and outlined (the first lamp's is filled by the view itself).
            hemisphere::fills_on_sphere_3d(&proj, &painter, (center, 1.0), &r.others);
            hemisphere::outlines_on_sphere_3d(&proj, &painter, (center, 1.0), &r.others, cx.line);
        }
        proj.text(&painter, center, "p", text);
        if cx.step >= 1
            && let Some(r) = run
        {
            last_direction(&proj, &painter, (center, n), r, cx.line);
        }
        if cx.step >= 1 && run.is_some_and(|r| r.estimate.count() == 0) {
            painter.text(
                resp.rect.left_top() + egui::vec2(12.0, 12.0),
                egui::Align2::LEFT_TOP,
                cx.lang.tr(
                    "«шаг» берёт одно направление, «пуск» — по нескольку за кадр",
                    "\"step\" takes one direction, \"run\" a few per frame",
                ),
                egui::FontId::proportional(15.0),
                ui.visuals().weak_text_color(),
            );
        }
        if cx.step >= 3
            && let Some(r) = run
        {
            running_plot(ui, r, cx.lang);
        }
    }

    #[allow(clippy::too_many_lines)] // one control after another
    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        self.run.row(ui, lang, &self.settings);
        match self.run.run() {
            Some(Ok(run)) => {
                let est = run.estimate;
                ui.label(
                    egui::RichText::new(format!("N = {} / {}", est.count(), run.tracer.len()))
                        .monospace(),
                );
                let taken = est.count() > 0;
                let ok = |v: f64| -> steradian::Result<f64> { Ok(v) };
                if taken {
                    readout(
                        ui,
                        lang.tr("оценка E", "estimate E"),
                        &ok(est.mean()),
                        "W/m²",
                    );
                }
                // One sample has no standard error.
                if est.count() > 1 {
                    readout(
                        ui,
                        lang.tr("ст. ошибка", "std. error"),
                        &ok(est.std_error()),
                        "W/m²",
                    );
                }
                readout(ui, lang.tr("точное E", "exact E"), &run.exact, "W/m²");
                if taken {
                    let rel = run
                        .exact
                        .as_ref()
                        .map(|e| est.relative_error(*e))
                        .map_err(Clone::clone);
                    readout(ui, lang.tr("отн. ошибка", "rel. error"), &rel, "");
                }
                if let Some(last) = &run.last
                    && let Some(p) = last.parts.first()
                {
                    ui.separator();
                    ui.label(lang.tr("последнее направление:", "last direction:"));
                    readout(ui, "cosθ", &ok(p.cos_theta), "");
                    readout(ui, "L", &ok(p.radiance), "W/(m²·sr)");
                    readout(ui, "pdf", &ok(p.pdf), "1/sr");
                    readout(
                        ui,
                        "L cosθ / pdf",
                        &ok(last.contribution.unwrap_or(0.0)),
                        "W/m²",
                    );
                }
                if cx.step >= 2 {
                    hemisphere::legend(
                        ui,
                        lang.tr(
                            "цвет: вклад L cosθ / pdf",
                            "colour: contribution L cosθ / pdf",
                        ),
                        run.exact.as_ref().copied().unwrap_or(1.0),
                        lang,
                    );
                }
            }
            Some(Err(e)) => {
                ui.colored_label(ui.visuals().error_fg_color, e.to_string());
            }
            None => {}
        }
        ui.separator();
        let s = &mut self.settings;
        if s.scene_toml.is_some() {
            let back = lang.tr("вернуть свою сцену", "back to the lesson's scene");
            super::common::menu_scene_row(ui, lang, (&mut s.scene_toml, &s.scene_name), back);
        } else {
            scene_controls(ui, s, lang);
        }
        egui::ComboBox::from_label(lang.tr("оценка", "estimator"))
            .selected_text(crate::i18n::method_name(s.kind(), lang))
            .show_ui(ui, |ui| {
                for (i, k) in ESTIMATORS.iter().enumerate() {
                    ui.selectable_value(&mut s.estimator, i, crate::i18n::method_name(*k, lang));
                }
            });
        sampling::run_controls(
            ui,
            lang,
            (&mut s.points, &mut s.samples, &mut s.seed, &mut s.per_frame),
            64,
        );
    }

    /// Step 3 draws the samples.
    fn run_from_step(&self) -> Option<usize> {
        Some(2)
    }
    // A scene from the Scene menu is sampled instead of the lesson's own.
    super::sampling::menu_scene_methods!();
    super::sampling::sampling_lesson_methods!();
}

/// The receiver tilt, the emitter and the sky.
fn scene_controls(ui: &mut egui::Ui, s: &mut Settings, lang: crate::i18n::Lang) {
    ui.add(
        egui::Slider::new(&mut s.tilt_deg, -80.0..=80.0)
            .text(lang.tr("наклон n, °", "tilt of n, °")),
    );
    egui::ComboBox::from_label(lang.tr("источник", "emitter"))
        .selected_text(s.light.name(lang))
        .show_ui(ui, |ui| {
            for l in Light::ALL {
                ui.selectable_value(&mut s.light, l, l.name(lang));
            }
        });
    if s.light != Light::None {
        ui.add(
            egui::Slider::new(&mut s.light_radiance, 0.0..=5.0)
                .text(lang.tr("L источника", "L of the emitter")),
        );
        // The centre: typed here or dragged by its handle in the view.
        if let Some(p) = s.light_params() {
            let mut c = p.center;
            let typed = crate::emitter::centre_row(ui, lang, &mut c);
            if typed {
                let o = DVec3::from_array(s.light_offset) + DVec3::from_array(c)
                    - DVec3::from_array(p.center);
                s.light_offset = o.to_array();
            }
        }
    }
    ui.checkbox(&mut s.sky, lang.tr("небо", "sky"));
    if s.sky {
        ui.add(egui::Slider::new(&mut s.sky_radiance, 0.0..=2.0).text("L₀"));
        ui.checkbox(&mut s.sky_cos, lang.tr("L = L₀ cosθ", "L = L₀ cosθ"));
    }
}

/// The running chart's colours: the exact E, the estimate.
const RUNNING_COLOURS: (Color32, Color32) = (Color32::LIGHT_GREEN, Color32::from_rgb(255, 140, 30));

/// The running estimate as data for the SVG export, as [`running_plot`] draws it: the
/// estimate after each sample against N, and the core's exact E dashed over the run's
/// planned samples (linear axes).
fn running_chart(r: &Run, lang: crate::i18n::Lang) -> crate::svg::Chart {
    use crate::svg::{Chart, Dash, Series};
    let (exact_colour, estimate_colour) = RUNNING_COLOURS;
    let mut series = Vec::new();
    if let Ok(e) = r.exact {
        series.push(Series {
            name: lang.tr("точное E", "exact E").to_owned(),
            color: exact_colour,
            dash: Dash::Dashed,
            points: vec![[0.0, e], [r.tracer.len() as f64, e]],
        });
    }
    series.push(Series {
        name: lang.tr("оценка", "estimate").to_owned(),
        color: estimate_colour,
        dash: Dash::Solid,
        points: r.history.clone(),
    });
    Chart {
        title: lang
            .tr("Текущая оценка против N", "The running estimate against N")
            .to_owned(),
        x_label: "N".to_owned(),
        y_label: lang.tr("оценка E, Вт/м²", "estimate of E, W/m²").to_owned(),
        series,
        linear_x: true,
        linear_y: true,
    }
}

/// Step 4: the running estimate against N, with the exact E dashed.
fn running_plot(ui: &mut egui::Ui, r: &Run, lang: crate::i18n::Lang) {
    use crate::lessons::common::{Key, Mark, with_legend};
    let lw = crate::lessons::common::plot_width(ui);
    let exact = r.exact.as_ref().ok().copied();
    let samples = r.tracer.len() as f64;
    let (exact_colour, estimate_colour) = RUNNING_COLOURS;
    let mut keys = vec![Key::new(
        lang.tr("оценка", "estimate"),
        estimate_colour,
        Mark::Line,
    )];
    if exact.is_some() {
        keys.insert(
            0,
            Key::new(lang.tr("точное E", "exact E"), exact_colour, Mark::Dashed),
        );
    }
    with_legend(ui, &keys, |ui| {
        Plot::new("irradiance_running")
            .x_axis_label("N")
            .y_axis_label(lang.tr("оценка E, Вт/м²", "estimate of E, W/m²"))
            .allow_scroll(false)
            .include_x(0.0)
            .include_x(samples)
            .include_y(0.0)
            .include_y(2.0 * exact.unwrap_or(1.0))
            .show(ui, |plot| {
                if let Some(e) = exact {
                    plot.line(
                        Line::new(
                            lang.tr("точное E", "exact E"),
                            PlotPoints::from(vec![[0.0, e], [samples, e]]),
                        )
                        .width(lw)
                        .color(exact_colour)
                        .style(egui_plot::LineStyle::dashed_loose()),
                    );
                }
                plot.line(
                    Line::new(
                        lang.tr("оценка", "estimate"),
                        PlotPoints::from(r.history.clone()),
                    )
                    .width(lw)
                    .color(estimate_colour),
                );
            })
            .response
            .rect
    });
}

/// The run's last direction ω from p, its cos θ (the foot on the normal `n`) and its
/// label, in the colour of its contribution; nothing before the first sample.
fn last_direction(
    proj: &sphere::Projector,
    painter: &egui::Painter,
    (center, n): (DVec3, DVec3),
    run: &Run,
    line: f32,
) {
    let Some(last) = run.last.as_ref() else {
        return;
    };
    let Some(part) = last.parts.first() else {
        return;
    };
    let color = hemisphere::contribution_color(
        last.contribution,
        run.exact.as_ref().copied().unwrap_or(1.0),
    );
    proj.line(
        painter,
        center,
        center + part.dir,
        egui::Stroke::new(2.5 * line, color),
    );
    // The foot of ω on the normal: the length cosθ.
    proj.line(
        painter,
        center + part.dir,
        center + part.cos_theta * n,
        egui::Stroke::new(1.0 * line, Color32::GRAY),
    );
    proj.line(
        painter,
        center,
        center + part.cos_theta * n,
        egui::Stroke::new(4.0 * line, Color32::from_rgb(255, 140, 30)),
    );
    proj.text(
        painter,
        center + part.dir,
        &format!("ω, cosθ = {}", number(part.cos_theta)),
        color,
    );
}
