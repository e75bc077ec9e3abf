//! Lesson 8 — the rectangle light: directions vs area. The same integral
//! E = ∫Ω L cosθ dω = ∫S L cosθ_i cosθ_o / R² dA estimated four ways side by side with the
//! same N: hemisphere directions tested against the light (hits and misses), points on
//! the rectangle's area, directions in its solid angle (Ureña's spherical rectangle) and
//! directions with pdf ~ cosθ over it (projected solid angle). All four converge to the
//! core's analytic E; the hit rate explains why the first converges slowest.

use std::any::Any;

use eframe::egui::{self, Color32, Stroke};
use egui_plot::{Line, Plot, PlotPoints};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::trace::{RunningEstimate, Tracer};
use steradian::geometry::{Receiver, Rectangle, Shape};
use steradian::radiometry::Emitter;
use steradian::sampling::area::invert_rectangle;
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

use super::irradiance::POINTS;
use super::{Cx, Lesson};
use crate::emitter::{EmitterParams, Kind};
use crate::format::readout;
use crate::hemisphere::{self, Disc};
use crate::i18n::Lang;

/// The lesson's inputs (saved).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Width of the rectangle (along X before tilting).
    pub width: f64,
    /// Depth of the rectangle (along Y).
    pub depth: f64,
    /// Height of its centre above the receiver.
    pub height: f64,
    /// Tilt of its normal from −Z, degrees.
    pub tilt_deg: f64,
    /// Offset of its centre along X.
    pub offset: f64,
    /// Cosine (true) or uniform hemisphere sampling in panel 1.
    pub cosine: bool,
    /// Index into the point sets.
    pub points: usize,
    /// The seed.
    pub seed: u64,
    /// N, samples of each run.
    pub samples: u64,
    /// Samples of each estimator per frame while running.
    pub per_frame: u32,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            width: 1.0,
            depth: 1.0,
            height: 1.0,
            tilt_deg: 0.0,
            offset: 0.0,
            cosine: true,
            points: 0,
            seed: 1,
            samples: 1024,
            per_frame: 16,
        }
    }
}

impl Settings {
    /// The light's placement.
    #[must_use]
    pub fn params(&self) -> EmitterParams {
        EmitterParams {
            kind: Kind::Rectangle,
            center: [self.offset, 0.0, self.height],
            tilt_deg: self.tilt_deg,
            turn_deg: 0.0,
            size: self.width,
            size2: self.depth,
        }
    }

    /// The core scene: receiver at the origin facing +Z, the rectangle light, L = 1.
    ///
    /// # Errors
    /// The core's error.
    pub fn scene(&self) -> steradian::Result<Scene> {
        let light = Emitter::new(self.params().shape()?, 1.0, true)?;
        Scene::new(Receiver::new(DVec3::ZERO, DVec3::Z)?, None, vec![light])
    }

    /// The four estimators, in panel order.
    #[must_use]
    pub fn kinds(&self) -> [EstimatorKind; 4] {
        [
            if self.cosine {
                EstimatorKind::CosineHemisphere
            } else {
                EstimatorKind::UniformHemisphere
            },
            EstimatorKind::Area,
            EstimatorKind::SolidAngle,
            EstimatorKind::ProjectedSolidAngle,
        ]
    }

    /// The point set chosen.
    #[must_use]
    pub fn point_set(&self) -> PointSet {
        POINTS[self.points.min(POINTS.len() - 1)]
    }

    /// The run of panel `i` (seed, run 0, N samples), from the core.
    ///
    /// # Errors
    /// The core's error.
    pub fn tracer(&self, i: usize) -> steradian::Result<Tracer> {
        Tracer::new(
            &self.scene()?,
            self.kinds()[i],
            self.point_set(),
            self.seed,
            0,
            self.samples,
        )
    }
}

/// What a panel draws of one sample.
#[derive(Debug, Clone, Copy)]
enum Mark {
    /// A direction.
    Dir(DVec3, Color32),
    /// A point on the rectangle in its (u, v) coordinates.
    Uv([f64; 2], Color32),
}

/// One estimator's run.
struct Method {
    tracer: steradian::Result<Tracer>,
    estimate: RunningEstimate,
    marks: Vec<Mark>,
    /// (log10 N, log10 |relative error|).
    history: Vec<[f64; 2]>,
}

struct Run {
    exact: steradian::Result<f64>,
    rect: Option<Rectangle>,
    methods: Vec<Method>,
}

/// The rectangle-light lesson.
#[derive(Default)]
pub struct RectangleLight {
    /// The inputs.
    pub settings: Settings,
    /// Whether samples are being taken each frame.
    pub running: bool,
    run: Option<(Settings, Run)>,
}

const COLORS: [Color32; 4] = [
    Color32::from_rgb(120, 160, 255),
    Color32::from_rgb(255, 140, 30),
    Color32::from_rgb(120, 220, 120),
    Color32::from_rgb(230, 90, 200),
];

fn panel_name(i: usize, kind: EstimatorKind, lang: Lang) -> String {
    let what = match i {
        0 => lang.tr("1. полусфера", "1. hemisphere"),
        1 => lang.tr("2. площадь", "2. area"),
        2 => lang.tr("3. телесный угол", "3. solid angle"),
        _ => lang.tr("4. проекц. телесный угол", "4. projected solid angle"),
    };
    format!("{what} ({})", kind.name())
}

impl RectangleLight {
    fn ensure(&mut self) {
        if self.run.as_ref().is_some_and(|(s, _)| *s == self.settings) {
            return;
        }
        let s = &self.settings;
        let scene = s.scene();
        let run = Run {
            exact: scene
                .as_ref()
                .map_err(Clone::clone)
                .and_then(|sc| sc.evaluate().map(|e| e.irradiance)),
            rect: match s.params().shape() {
                Ok(Shape::Rectangle(r)) => Some(r),
                _ => None,
            },
            methods: (0..4)
                .map(|i| Method {
                    tracer: s.tracer(i),
                    estimate: RunningEstimate::new(),
                    marks: Vec::new(),
                    history: Vec::new(),
                })
                .collect(),
        };
        self.run = Some((s.clone(), run));
        self.running = false;
    }

    /// Takes the next `count` samples of every estimator (fewer at the runs' end).
    pub fn take(&mut self, count: u64) {
        self.ensure();
        let Some((_, run)) = &mut self.run else {
            return;
        };
        let exact = run.exact.as_ref().ok().copied();
        let scale = exact.unwrap_or(1.0);
        let mut done = true;
        for (i, m) in run.methods.iter_mut().enumerate() {
            let Ok(t) = &m.tracer else { continue };
            let k = m.estimate.count();
            for s in t.samples(k, k + count) {
                m.estimate.push(&s);
                if let Some(p) = s.parts.first() {
                    let mark = match (i, p.point, &run.rect) {
                        (0, _, _) => Mark::Dir(
                            p.dir,
                            if p.hit.is_some() {
                                hemisphere::HIT
                            } else {
                                hemisphere::MISS
                            },
                        ),
                        (_, Some(x), Some(r)) => Mark::Uv(
                            invert_rectangle(x, r).unwrap_or([0.5, 0.5]),
                            hemisphere::contribution_color(s.contribution, scale),
                        ),
                        _ => {
                            Mark::Dir(p.dir, hemisphere::contribution_color(s.contribution, scale))
                        }
                    };
                    m.marks.push(mark);
                }
                if let Some(e) = exact {
                    let rel = m.estimate.relative_error(e).abs();
                    if rel > 0.0 {
                        m.history
                            .push([(m.estimate.count() as f64).log10(), rel.log10()]);
                    }
                }
            }
            done &= m.estimate.count() >= t.len();
        }
        if done {
            self.running = false;
        }
    }

    /// Starts the runs over.
    pub fn reset(&mut self) {
        self.run = None;
        self.ensure();
    }

    /// The running estimate of panel `i` (0..4), if its estimator applies.
    #[must_use]
    pub fn estimate(&self, i: usize) -> Option<RunningEstimate> {
        let (_, run) = self.run.as_ref()?;
        let m = run.methods.get(i)?;
        m.tracer.is_ok().then_some(m.estimate)
    }

    fn panel(ui: &mut egui::Ui, i: usize, m: &Method, run: &Run, lang: Lang, side: f32) {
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
            painter.rect_filled(
                area,
                2.0,
                Color32::from_rgb(250, 230, 120).gamma_multiply(0.15),
            );
            painter.rect_stroke(
                area,
                2.0,
                Stroke::new(1.5, Color32::from_rgb(250, 230, 120)),
                egui::StrokeKind::Middle,
            );
            for mark in &m.marks {
                if let Mark::Uv([u, v], c) = mark {
                    let q = egui::pos2(area.left() + w * *u as f32, area.top() + h * *v as f32);
                    painter.circle_filled(q, 2.0, *c);
                }
            }
            let _ = lang;
            return;
        }
        let disc = Disc::new(rect, DVec3::Z);
        disc.background(&painter, fg);
        if let Some(r) = &run.rect {
            let c = r.corner();
            let [e1, e2] = r.edges();
            disc.outline(
                &painter,
                DVec3::ZERO,
                &[c, c + e1, c + e1 + e2, c + e2],
                Stroke::new(1.5, Color32::from_rgb(250, 230, 120)),
            );
        }
        for mark in &m.marks {
            if let Mark::Dir(d, c) = mark
                && let Some(q) = disc.to_screen(*d)
            {
                painter.circle_filled(q, 1.8, *c);
            }
        }
    }
}

/// The caveat shown with jittered points: the strata are laid out for the whole run.
pub(super) fn jittered_note(ui: &mut egui::Ui, lang: Lang) {
    ui.label(
        egui::RichText::new(lang.tr(
            "jittered: страты рассчитаны на всё N, поэтому первые k < N точек покрывают \
             лишь часть квадрата; промежуточная оценка — не оценка по k точкам, честна \
             только итоговая при N.",
            "jittered: the strata are laid out for the whole N, so the first k < N points \
             cover part of the square only; the running estimate is not a k-point estimate, \
             only the final one at N is.",
        ))
        .small()
        .color(ui.visuals().warn_fg_color),
    );
}

impl Lesson for RectangleLight {
    fn id(&self) -> &'static str {
        "rectangle_light"
    }
    fn title(&self, lang: Lang) -> &'static str {
        lang.tr(
            "Прямоугольный источник: направления и площадь",
            "The rectangle light: directions vs area",
        )
    }
    fn figure(&self, lang: Lang) -> &'static str {
        lang.tr(
            "Раздел 3. Интеграл по направлениям и по площади",
            "Section 3. The integral over directions and over area",
        )
    }
    fn formula(&self) -> &'static str {
        "∫Ω F dω = ∫S F cosθ_o / R² dA;   E = ∫S L cosθ_i cosθ_o / R² dA"
    }
    fn text(&self, lang: Lang) -> &'static str {
        lang.tr(
            "Один и тот же E при одном N четырьмя способами: направления по полусфере \
             (попадания и промахи), точки на площади прямоугольника с весом \
             cosθ_i cosθ_o / R², направления в его телесном угле (сферический прямоугольник \
             Уренья) и в проекции телесного угла (pdf ~ cosθ). Все сходятся к точному E.",
            "The same E with the same N four ways: hemisphere directions (hits and misses), \
             points on the rectangle's area weighted by cosθ_i cosθ_o / R², directions in its \
             solid angle (Ureña's spherical rectangle) and in its projected solid angle \
             (pdf ~ cosθ). All converge to the exact E.",
        )
    }
    fn steps(&self, lang: Lang) -> Vec<&'static str> {
        vec![
            lang.tr(
                "Выборка полусферы: попадания и промахи",
                "Hemisphere sampling: hits and misses",
            ),
            lang.tr("Выборка по площади", "Area sampling"),
            lang.tr("Выборка телесного угла", "Solid-angle sampling"),
            lang.tr(
                "Выборка проекции телесного угла",
                "Projected-solid-angle sampling",
            ),
            lang.tr(
                "Сходимость: |ошибка| против N",
                "Convergence: |error| against N",
            ),
        ]
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        self.ensure();
        let Some((settings, run)) = &self.run else {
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
                        Ok(_) => Self::panel(ui, i, m, run, cx.lang, side),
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
                            kinds[i].name(),
                            cx.lang.tr(
                                "ошибка равна 0 в пределах округления — на логарифмической оси не видна",
                                "error 0 to rounding: not drawn on the log axis",
                            )
                        ))
                        .color(COLORS[i]),
                    );
                }
            }
            Plot::new("rectangle_light_convergence")
                .x_axis_label("log10 N")
                .y_axis_label(cx.lang.tr("log10 |отн. ошибка|", "log10 |relative error|"))
                .allow_scroll(false)
                .include_x(0.0)
                .include_x((settings.samples as f64).log10())
                .include_y(0.5)
                .include_y(-4.0)
                .legend(egui_plot::Legend::default())
                .show(ui, |plot| {
                    for (i, m) in run.methods.iter().enumerate() {
                        plot.line(
                            Line::new(kinds[i].name(), PlotPoints::from(m.history.clone()))
                                .color(COLORS[i]),
                        );
                    }
                });
        }
    }

    #[allow(clippy::too_many_lines)] // readouts of four estimators, then the controls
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
        if let Some((settings, run)) = &self.run {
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
                let name = kinds[i].name();
                ui.label(egui::RichText::new(format!("{name}: N = {}", est.count())).monospace());
                if est.count() == 0 {
                    continue;
                }
                let ok = |v: f64| -> steradian::Result<f64> { Ok(v) };
                readout(ui, &format!("{name}: E ≈"), &ok(est.mean()), "W/m²");
                readout(
                    ui,
                    &format!("{name}: {}", lang.tr("ст. ошибка", "std. error")),
                    &ok(est.std_error()),
                    "W/m²",
                );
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
                        &ok(h),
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
        ui.add(
            egui::Slider::new(&mut s.tilt_deg, -80.0..=80.0).text(lang.tr("наклон, °", "tilt, °")),
        );
        ui.add(egui::Slider::new(&mut s.offset, -3.0..=3.0).text(lang.tr("смещение", "offset")));
        ui.checkbox(
            &mut s.cosine,
            lang.tr(
                "полусфера: косинусная выборка",
                "hemisphere: cosine sampling",
            ),
        );
        super::irradiance::run_controls(
            ui,
            lang,
            (&mut s.points, &mut s.samples, &mut s.seed, &mut s.per_frame),
            256,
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
