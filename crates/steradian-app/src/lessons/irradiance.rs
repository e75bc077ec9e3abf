//! Lesson 6 — irradiance as an integral over directions: E(p, n) = ∫Ω L cosθ dω,
//! estimated by sampling directions over the receiver's hemisphere. The directions are
//! drawn on the unit sphere as they are taken (a few per frame, a fixed number of samples
//! per frame), each coloured by its contribution L cosθ / pdf; the running estimate is
//! plotted against N with the exact E of the core's `Scene::evaluate`.

use std::any::Any;

use eframe::egui::{self, Color32};
use egui_plot::{Line, Plot, PlotPoints};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use steradian::estimate::estimators::{EstimatorKind, SampleTrace};
use steradian::estimate::trace::{RunningEstimate, Tracer};
use steradian::geometry::Receiver;
use steradian::radiometry::{Emitter, Sky, SkyModel};
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

use super::{Cx, Lesson};
use crate::emitter::{EmitterParams, Kind};
use crate::format::{number, readout};
use crate::hemisphere;
use crate::i18n::Lang;
use crate::sphere::{self, Camera, Fill, SphereScene};

/// The hemisphere estimators the lesson offers.
pub const ESTIMATORS: [EstimatorKind; 3] = [
    EstimatorKind::UniformHemisphere,
    EstimatorKind::CosineHemisphere,
    EstimatorKind::ThetaPhi,
];

/// The point sets, by index into this list.
pub const POINTS: [PointSet; 3] = [PointSet::Random, PointSet::Jittered, PointSet::Sobol];

/// The sample counts N of a run.
pub const SAMPLE_COUNTS: [u64; 4] = [64, 256, 1024, 4096];

/// The emitter over the receiver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Light {
    /// No emitter (sky only).
    None,
    /// A 1.5 × 1 rectangle at height 2.
    Rectangle,
    /// A disk of radius 0.8 at height 1.5.
    Disk,
    /// A sphere of radius 0.6 centred 2 above, off axis.
    Sphere,
}

impl Light {
    /// All choices, in menu order.
    pub const ALL: [Self; 4] = [Self::None, Self::Rectangle, Self::Disk, Self::Sphere];

    /// Name in the interface language.
    #[must_use]
    pub fn name(self, lang: Lang) -> &'static str {
        match self {
            Self::None => lang.tr("нет", "none"),
            Self::Rectangle => Kind::Rectangle.name(lang),
            Self::Disk => Kind::Disk.name(lang),
            Self::Sphere => Kind::Sphere.name(lang),
        }
    }

    /// The emitter's placement.
    #[must_use]
    pub fn params(self) -> Option<EmitterParams> {
        let base = EmitterParams::default();
        match self {
            Self::None => None,
            Self::Rectangle => Some(base),
            Self::Disk => Some(EmitterParams {
                kind: Kind::Disk,
                center: [0.6, 0.0, 1.5],
                size: 0.8,
                ..base
            }),
            Self::Sphere => Some(EmitterParams {
                kind: Kind::Sphere,
                center: [-0.7, 0.4, 2.0],
                size: 0.6,
                ..base
            }),
        }
    }
}

/// The lesson's inputs (saved).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Tilt of the receiver normal from +Z toward +X, degrees.
    pub tilt_deg: f64,
    /// Whether there is a sky.
    pub sky: bool,
    /// The sky's L0 (W m⁻² sr⁻¹).
    pub sky_radiance: f64,
    /// L(θ) = L0 cosθ instead of a uniform sky.
    pub sky_cos: bool,
    /// The emitter.
    pub light: Light,
    /// The emitter's radiance (W m⁻² sr⁻¹).
    pub light_radiance: f64,
    /// Index into [`ESTIMATORS`].
    pub estimator: usize,
    /// Index into [`POINTS`].
    pub points: usize,
    /// The seed.
    pub seed: u64,
    /// N, samples of the run.
    pub samples: u64,
    /// Samples taken per frame while running.
    pub per_frame: u32,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            tilt_deg: 0.0,
            sky: true,
            sky_radiance: 0.2,
            sky_cos: false,
            light: Light::Rectangle,
            light_radiance: 1.0,
            estimator: 1,
            points: 0,
            seed: 1,
            samples: 1024,
            per_frame: 4,
        }
    }
}

impl Settings {
    /// The receiver normal (unit).
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        let t = self.tilt_deg.to_radians();
        DVec3::new(t.sin(), 0.0, t.cos())
    }

    /// The estimator chosen.
    #[must_use]
    pub fn kind(&self) -> EstimatorKind {
        ESTIMATORS[self.estimator.min(ESTIMATORS.len() - 1)]
    }

    /// The point set chosen.
    #[must_use]
    pub fn point_set(&self) -> PointSet {
        POINTS[self.points.min(POINTS.len() - 1)]
    }

    /// The core scene: receiver at the origin, the sky, the emitter.
    ///
    /// # Errors
    /// The core's error for invalid values.
    pub fn scene(&self) -> steradian::Result<Scene> {
        let receiver = Receiver::new(DVec3::ZERO, self.normal())?;
        let sky = if self.sky {
            let model = if self.sky_cos {
                SkyModel::CosTheta
            } else {
                SkyModel::Uniform
            };
            Some(Sky::new(model, self.sky_radiance)?)
        } else {
            None
        };
        let emitters = match self.light.params() {
            Some(p) => vec![Emitter::new(p.shape()?, self.light_radiance, true)?],
            None => Vec::new(),
        };
        Scene::new(receiver, sky, emitters)
    }

    /// The run of these settings: the core's tracer (seed, run 0, N samples).
    ///
    /// # Errors
    /// The core's error.
    pub fn tracer(&self) -> steradian::Result<Tracer> {
        Tracer::new(
            &self.scene()?,
            self.kind(),
            self.point_set(),
            self.seed,
            0,
            self.samples,
        )
    }
}

/// A run in progress.
struct Run {
    tracer: Tracer,
    exact: steradian::Result<f64>,
    estimate: RunningEstimate,
    /// (direction, colour) of every sample taken.
    dirs: Vec<(DVec3, Color32)>,
    /// The last sample taken.
    last: Option<SampleTrace>,
    /// (N, estimate) after each sample.
    history: Vec<[f64; 2]>,
}

/// The irradiance lesson.
pub struct Irradiance {
    /// The inputs.
    pub settings: Settings,
    /// The camera.
    pub camera: Camera,
    /// Whether samples are being taken each frame.
    pub running: bool,
    run: Option<(Settings, steradian::Result<Run>)>,
    /// Counts the runs made, so that the sphere view's point buffer is refilled per run.
    generation: u64,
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
            running: false,
            run: None,
            generation: 0,
        }
    }
}

impl Irradiance {
    fn ensure(&mut self) {
        if self.run.as_ref().is_some_and(|(s, _)| *s == self.settings) {
            return;
        }
        let run = self.settings.tracer().map(|tracer| Run {
            tracer,
            exact: self
                .settings
                .scene()
                .and_then(|s| s.evaluate())
                .map(|e| e.irradiance),
            estimate: RunningEstimate::new(),
            dirs: Vec::new(),
            last: None,
            history: Vec::new(),
        });
        self.run = Some((self.settings.clone(), run));
        self.generation += 1;
        self.running = false;
    }

    /// Takes the next `count` samples of the run (fewer at its end).
    pub fn take(&mut self, count: u64) {
        self.ensure();
        let Some((_, Ok(run))) = &mut self.run else {
            return;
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
        if run.estimate.count() >= run.tracer.len() {
            self.running = false;
        }
    }

    /// Starts the run over (no samples taken).
    pub fn reset(&mut self) {
        self.run = None;
        self.ensure();
    }

    /// The running estimate (samples taken so far), if the scene is valid.
    #[must_use]
    pub fn estimate(&self) -> Option<RunningEstimate> {
        match &self.run {
            Some((_, Ok(run))) => Some(run.estimate),
            _ => None,
        }
    }
}

impl Lesson for Irradiance {
    fn id(&self) -> &'static str {
        "irradiance"
    }
    fn title(&self, lang: Lang) -> &'static str {
        lang.tr(
            "Облучённость как интеграл по направлениям",
            "Irradiance as an integral over directions",
        )
    }
    fn figure(&self, lang: Lang) -> &'static str {
        lang.tr(
            "Облучённость E(p, n): выборка направлений",
            "Irradiance E(p, n): sampling directions",
        )
    }
    fn formula(&self) -> &'static str {
        "E(p,n) = ∫Ω L cosθ dω ≈ (1/N) Σ L(ω_k) cosθ_k / pdf(ω_k)"
    }
    fn text(&self, lang: Lang) -> &'static str {
        lang.tr(
            "Точка p с нормалью n принимает свет со всей полусферы направлений. Монте-Карло \
             берёт направления ω_k с плотностью pdf и усредняет L cosθ / pdf: каждое \
             направление окрашено по своему вкладу. Среднее сходится к точному E.",
            "A point p with normal n receives light from the whole hemisphere of directions. \
             Monte Carlo takes directions ω_k with density pdf and averages L cosθ / pdf: each \
             direction is coloured by its contribution. The mean converges to the exact E.",
        )
    }
    fn steps(&self, lang: Lang) -> Vec<&'static str> {
        vec![
            lang.tr("Приёмник p и нормаль n", "Receiver p and normal n"),
            lang.tr("Одно направление и его cosθ", "One direction and its cosθ"),
            lang.tr(
                "Много направлений, цвет — вклад",
                "Many directions, coloured by contribution",
            ),
            lang.tr("Текущая оценка против N", "The running estimate against N"),
        ]
    }

    #[allow(clippy::too_many_lines)] // the view's pieces, step by step
    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        self.ensure();
        let n = self.settings.normal();
        let shape = self.settings.light.params().and_then(|p| p.shape().ok());
        let run = match &self.run {
            Some((_, Ok(run))) => Some(run),
            _ => None,
        };
        let points = if cx.step >= 2 {
            run.map(|r| {
                hemisphere::direction_points(
                    (self.generation << 32) | r.estimate.count(),
                    DVec3::ZERO,
                    1.0,
                    &r.dirs,
                )
            })
        } else {
            None
        };
        let focus = shape.as_ref().map(|s| 0.4 * sphere::anchor(s));
        let scene = SphereScene {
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
        let (resp, proj) = sphere::show(ui, &mut self.camera, &scene, cx.gpu, Some(size));
        let painter = ui.painter_at(resp.rect);
        let text = ui.visuals().text_color();
        proj.line(
            &painter,
            DVec3::ZERO,
            1.4 * n,
            egui::Stroke::new(2.5, Color32::LIGHT_GREEN),
        );
        proj.text(&painter, 1.4 * n, "n", Color32::LIGHT_GREEN);
        proj.text(&painter, DVec3::ZERO, "p", text);
        if cx.step >= 1
            && let Some(last) = run.and_then(|r| r.last.as_ref())
            && let Some(part) = last.parts.first()
        {
            let color = run.map_or(Color32::WHITE, |r| {
                hemisphere::contribution_color(
                    last.contribution,
                    r.exact.as_ref().copied().unwrap_or(1.0),
                )
            });
            proj.line(
                &painter,
                DVec3::ZERO,
                part.dir,
                egui::Stroke::new(2.5, color),
            );
            // The foot of ω on the normal: the length cosθ.
            proj.line(
                &painter,
                part.dir,
                part.cos_theta * n,
                egui::Stroke::new(1.0, Color32::GRAY),
            );
            proj.line(
                &painter,
                DVec3::ZERO,
                part.cos_theta * n,
                egui::Stroke::new(4.0, Color32::from_rgb(255, 140, 30)),
            );
            proj.text(
                &painter,
                part.dir,
                &format!("ω, cosθ = {}", number(part.cos_theta)),
                color,
            );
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
            let exact = r.exact.as_ref().ok().copied();
            let samples = r.tracer.len() as f64;
            Plot::new("irradiance_running")
                .x_axis_label("N")
                .y_axis_label(cx.lang.tr("оценка E, Вт/м²", "estimate of E, W/m²"))
                .allow_scroll(false)
                .include_x(0.0)
                .include_x(samples)
                .include_y(0.0)
                .include_y(2.0 * exact.unwrap_or(1.0))
                .legend(egui_plot::Legend::default())
                .show(ui, |plot| {
                    if let Some(e) = exact {
                        plot.line(
                            Line::new(
                                cx.lang.tr("точное E", "exact E"),
                                PlotPoints::from(vec![[0.0, e], [samples, e]]),
                            )
                            .color(Color32::LIGHT_GREEN)
                            .style(egui_plot::LineStyle::dashed_loose()),
                        );
                    }
                    plot.line(
                        Line::new(
                            cx.lang.tr("оценка", "estimate"),
                            PlotPoints::from(r.history.clone()),
                        )
                        .color(Color32::from_rgb(255, 140, 30)),
                    );
                });
        }
    }

    #[allow(clippy::too_many_lines)] // one control after another
    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        self.ensure();
        if self.running {
            self.take(u64::from(self.settings.per_frame.max(1)));
            ui.ctx().request_repaint();
        }
        ui.horizontal(|ui| {
            if ui.button(lang.tr("шаг", "step")).clicked() {
                self.running = false;
                self.take(1);
            }
            let run_text = if self.running {
                lang.tr("пауза", "pause")
            } else {
                lang.tr("пуск", "run")
            };
            if ui.button(run_text).clicked() {
                self.running = !self.running;
            }
            if ui.button(lang.tr("сброс", "reset")).clicked() {
                self.reset();
            }
        });
        match &self.run {
            Some((_, Ok(run))) => {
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
            Some((_, Err(e))) => {
                ui.colored_label(ui.visuals().error_fg_color, e.to_string());
            }
            None => {}
        }
        ui.separator();
        let s = &mut self.settings;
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
        }
        ui.checkbox(&mut s.sky, lang.tr("небо", "sky"));
        if s.sky {
            ui.add(egui::Slider::new(&mut s.sky_radiance, 0.0..=2.0).text("L0"));
            ui.checkbox(&mut s.sky_cos, lang.tr("L = L0 cosθ", "L = L0 cosθ"));
        }
        egui::ComboBox::from_label(lang.tr("оценка", "estimator"))
            .selected_text(s.kind().name())
            .show_ui(ui, |ui| {
                for (i, k) in ESTIMATORS.iter().enumerate() {
                    ui.selectable_value(&mut s.estimator, i, k.name());
                }
            });
        super::irradiance::run_controls(
            ui,
            lang,
            (&mut s.points, &mut s.samples, &mut s.seed, &mut s.per_frame),
            64,
        );
    }

    fn load(&mut self, storage: &dyn eframe::Storage) -> Result<(), String> {
        if let Some(s) = super::load_state::<Settings>(storage, self.id())? {
            self.settings = s;
            self.run = None;
        }
        Ok(())
    }
    fn save(&self, storage: &mut dyn eframe::Storage) {
        super::save_state(storage, self.id(), &self.settings);
    }
    /// Takes samples every frame, as the run button does.
    fn start_run(&mut self, ctx: &egui::Context) -> bool {
        // A new run (changed settings) starts paused: build it first.
        self.ensure();
        self.running = true;
        ctx.request_repaint();
        true
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}

/// The run controls lessons 6 and 8 share: point set (index into [`POINTS`]), N (one of
/// [`SAMPLE_COUNTS`]), seed and samples per frame (1..=`max_per_frame`).
pub(super) fn run_controls(
    ui: &mut egui::Ui,
    lang: Lang,
    (points, samples, seed, per_frame): (&mut usize, &mut u64, &mut u64, &mut u32),
    max_per_frame: u32,
) {
    egui::ComboBox::from_label(lang.tr("точки", "points"))
        .selected_text(POINTS[(*points).min(POINTS.len() - 1)].name())
        .show_ui(ui, |ui| {
            for (i, p) in POINTS.iter().enumerate() {
                ui.selectable_value(points, i, p.name());
            }
        });
    if POINTS.get(*points) == Some(&PointSet::Jittered) {
        super::rectangle_light::jittered_note(ui, lang);
    }
    egui::ComboBox::from_label("N")
        .selected_text(samples.to_string())
        .show_ui(ui, |ui| {
            for n in SAMPLE_COUNTS {
                ui.selectable_value(samples, n, n.to_string());
            }
        });
    ui.horizontal(|ui| {
        let label = ui.label(lang.tr("зерно", "seed"));
        ui.add(egui::DragValue::new(seed).range(0..=1_000_000))
            .labelled_by(label.id);
    });
    ui.add(
        egui::Slider::new(per_frame, 1..=max_per_frame)
            .text(lang.tr("выборок за кадр", "samples per frame")),
    );
}
