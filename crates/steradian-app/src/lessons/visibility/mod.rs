//! Lesson 11 — what the area form forgets: visibility. The lecture turns
//! E = ∫Ω L cosθ dω into ∫S L cosθ_i cosθ_o / R² dA because testing every direction
//! against the light is awkward; with a blocker between P and the lamp the area form
//! needs V(p, x), a shadow ray per sample, while direction sampling gets visibility from
//! the nearest hit. The lamp's visible part is drawn on the projected hemisphere by the
//! core's nearest-surface test; four estimators run side by side (hemisphere directions,
//! area with and without the shadow ray, solid angle) against the core's exact E with
//! visibility and its sum of the parts.

use eframe::egui::{self, Color32, Stroke};
use egui_plot::{HLine, Line, Plot, PlotPoints};
use glam::DVec3;
use steradian::estimate::prepared::HitTest;
use steradian::estimate::trace::{RunningEstimate, Tracer};
use steradian::geometry::{Rectangle, Shape};
use steradian::sampling::area::invert_rectangle;

mod settings;

pub use settings::{Exact, KINDS, Settings};

use super::common::{self, Key, with_legend};
use super::sampling::{self, Sampled, Samples, SamplingRun};
use super::{Cx, Lesson, LessonInfo, Saved};
use crate::format::readout;
use crate::hemisphere::{self, Disc};
use crate::i18n::{Lang, Tr, method_name};

/// A lamp direction or point the blocker hides, and a hemisphere direction that hits it.
pub const BLOCKED: Color32 = Color32::from_rgb(230, 70, 70);
const LAMP: Color32 = Color32::from_rgb(250, 230, 120);
const BLOCKER: Color32 = Color32::from_rgb(170, 170, 185);
const SKY: Color32 = Color32::from_rgb(90, 140, 220);
const COLORS: [Color32; 4] = [
    Color32::from_rgb(120, 160, 255),
    Color32::from_rgb(255, 140, 30),
    Color32::from_rgb(230, 90, 200),
    Color32::from_rgb(120, 220, 120),
];
/// Cells per side of the visible-part picture.
const CELLS: usize = 64;

/// What a panel draws of one sample.
#[derive(Debug, Clone, Copy)]
enum Mark {
    /// A direction.
    Dir(DVec3, Color32),
    /// A point on the lamp in its (u, v) coordinates.
    Uv([f64; 2], Color32),
}

/// One estimator's run.
struct Method {
    tracer: steradian::Result<Tracer>,
    estimate: RunningEstimate,
    marks: Vec<Mark>,
    /// (log10 N, log10 |relative error|) against the E with visibility.
    history: Vec<[f64; 2]>,
}

/// The runs of one setting with its exact values and the visible-part picture.
pub struct Run {
    exact: steradian::Result<Exact>,
    lamp: Option<Rectangle>,
    blocker: Option<Shape>,
    blocker_test: Option<HitTest>,
    /// Per cell of the projected hemisphere (row-major, `CELLS`²): what P sees there.
    cells: Vec<Option<Color32>>,
    methods: Vec<Method>,
}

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

impl Run {
    fn new(s: &Settings) -> Self {
        let scene = s.scene();
        let lamp = settings::lamp().ok();
        let blocker = s.blocker().ok();
        let lamp_test = lamp.map(|r| HitTest::new(DVec3::ZERO, &Shape::Rectangle(r)));
        let blocker_test = blocker.as_ref().map(|b| HitTest::new(DVec3::ZERO, b));
        let cells = match &scene {
            Ok(sc) => {
                let prepared = steradian::estimate::prepared::PreparedScene::new(sc);
                let sky = s.sky;
                (0..CELLS * CELLS)
                    .map(|k| {
                        let (i, j) = (k % CELLS, k / CELLS);
                        let x = (2.0 * (i as f64 + 0.5) / CELLS as f64) - 1.0;
                        let y = 1.0 - (2.0 * (j as f64 + 0.5) / CELLS as f64);
                        let z2 = 1.0 - x * x - y * y;
                        (z2 > 0.0).then(|| {
                            let w = DVec3::new(x, y, z2.sqrt());
                            let lamp_hit = lamp_test.as_ref().is_some_and(|t| t.hits(w));
                            if prepared.nearest_emitter(w) == Some(0) {
                                Some(LAMP)
                            } else if lamp_hit {
                                Some(LAMP.gamma_multiply(0.3))
                            } else if blocker_test.as_ref().is_some_and(|t| t.hits(w)) {
                                Some(BLOCKER.gamma_multiply(0.6))
                            } else if sky {
                                Some(SKY.gamma_multiply(0.35))
                            } else {
                                None
                            }
                        })?
                    })
                    .collect()
            }
            Err(_) => Vec::new(),
        };
        Self {
            exact: scene.as_ref().map_err(Clone::clone).and_then(Exact::of),
            lamp,
            blocker,
            blocker_test,
            cells,
            methods: (0..KINDS.len())
                .map(|i| Method {
                    tracer: s.tracer(i),
                    estimate: RunningEstimate::new(),
                    marks: Vec::new(),
                    history: Vec::new(),
                })
                .collect(),
        }
    }

    /// The colour of a hemisphere direction: the lamp, the blocker, or neither.
    fn direction_color(&self, w: DVec3, hit_lamp: bool) -> Color32 {
        if hit_lamp {
            hemisphere::HIT
        } else if self.blocker_test.as_ref().is_some_and(|t| t.hits(w)) {
            BLOCKED
        } else {
            hemisphere::MISS
        }
    }
}

impl Samples for Run {
    fn take(&mut self, count: u64) -> bool {
        let exact = self.exact.as_ref().ok().map(|x| x.e);
        let scale = exact.unwrap_or(1.0);
        let mut done = true;
        let mut methods = std::mem::take(&mut self.methods);
        for (i, m) in methods.iter_mut().enumerate() {
            let Ok(t) = &m.tracer else { continue };
            let k = m.estimate.count();
            for s in t.samples(k, k + count) {
                m.estimate.push(&s);
                if let Some(p) = s.parts.first().filter(|p| p.emitter.is_some() || i == 0) {
                    let hidden = p.occluded
                        || p.point.is_some_and(|x| {
                            let d = x.length();
                            self.blocker_test
                                .as_ref()
                                .is_some_and(|b| d > 0.0 && b.blocks(x / d, d))
                        });
                    let colour = if hidden {
                        BLOCKED
                    } else {
                        hemisphere::contribution_color(s.contribution, scale)
                    };
                    let mark = match (i, p.point, &self.lamp) {
                        (0, _, _) => Mark::Dir(p.dir, self.direction_color(p.dir, p.hit.is_some())),
                        (_, Some(x), Some(r)) => {
                            Mark::Uv(invert_rectangle(x, r).unwrap_or([0.5, 0.5]), colour)
                        }
                        _ => Mark::Dir(p.dir, colour),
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
        self.methods = methods;
        done
    }
}

impl Sampled for Visibility {
    type Settings = Settings;
    type Run = Run;
    fn sampling(&mut self) -> (&mut SamplingRun<Settings, Self::Run>, &Settings) {
        (&mut self.run, &self.settings)
    }
    fn sampling_run(&self) -> &SamplingRun<Settings, Self::Run> {
        &self.run
    }
}

impl Visibility {
    /// The running estimate of panel `i` (0..4), if its estimator applies.
    #[must_use]
    pub fn estimate(&self, i: usize) -> Option<RunningEstimate> {
        let m = self.run.run()?.methods.get(i)?;
        m.tracer.is_ok().then_some(m.estimate)
    }

    /// The projected hemisphere: the visible part of the lamp (bright), its hidden part
    /// (dim), the blocker, the sky; the outlines of lamp and blocker.
    fn scene_panel(ui: &mut egui::Ui, run: &Run, side: f32, blocker: bool) {
        let (rect, _) = ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::hover());
        let painter = ui.painter_at(rect);
        let disc = Disc::new(rect, DVec3::Z);
        disc.background(&painter, ui.visuals().text_color());
        if blocker {
            let cell = 2.0 * disc.radius / CELLS as f32;
            for (k, c) in run.cells.iter().enumerate() {
                let Some(c) = c else { continue };
                let (i, j) = ((k % CELLS) as f32, (k / CELLS) as f32);
                let min = egui::pos2(
                    disc.center.x - disc.radius + i * cell,
                    disc.center.y - disc.radius + j * cell,
                );
                painter.rect_filled(
                    egui::Rect::from_min_size(min, egui::vec2(cell, cell)),
                    0.0,
                    *c,
                );
            }
        }
        if let Some(r) = &run.lamp {
            outline(&disc, &painter, r, LAMP);
        }
        if blocker && let Some(Shape::Rectangle(b)) = &run.blocker {
            outline(&disc, &painter, b, BLOCKER);
        }
    }

    fn panel(ui: &mut egui::Ui, i: usize, m: &Method, run: &Run, side: f32) {
        let (rect, _) = ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::hover());
        let painter = ui.painter_at(rect);
        if i == 1 || i == 2 {
            let area = rect.shrink(0.05 * side);
            painter.rect_filled(area, 2.0, LAMP.gamma_multiply(0.15));
            painter.rect_stroke(area, 2.0, Stroke::new(1.5, LAMP), egui::StrokeKind::Middle);
            for mark in &m.marks {
                if let Mark::Uv([u, v], c) = mark {
                    let q = egui::pos2(
                        area.left() + area.width() * *u as f32,
                        area.top() + area.height() * *v as f32,
                    );
                    painter.circle_filled(q, 2.0, *c);
                }
            }
            return;
        }
        let disc = Disc::new(rect, DVec3::Z);
        disc.background(&painter, ui.visuals().text_color());
        if let Some(r) = &run.lamp {
            outline(&disc, &painter, r, LAMP);
        }
        if let Some(Shape::Rectangle(b)) = &run.blocker {
            outline(&disc, &painter, b, BLOCKER);
        }
        for mark in &m.marks {
            if let Mark::Dir(d, c) = mark
                && let Some(q) = disc.to_screen(*d)
            {
                painter.circle_filled(q, 1.8, *c);
            }
        }
    }

    fn convergence(ui: &mut egui::Ui, settings: &Settings, run: &Run, lang: Lang) {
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
                .x_axis_label("log10 N")
                .y_axis_label(lang.tr("log10 |отн. ошибка|", "log10 |relative error|"))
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
        ui.add(egui::Slider::new(&mut s.sky_radiance, 0.0..=2.0).text("L0"));
    }
    sampling::run_controls(
        ui,
        lang,
        (&mut s.points, &mut s.samples, &mut s.seed, &mut s.per_frame),
        256,
    );
}

/// The outline of rectangle `r` on the projected hemisphere.
fn outline(disc: &Disc, painter: &egui::Painter, r: &Rectangle, colour: Color32) {
    let c = r.corner();
    let [e1, e2] = r.edges();
    disc.outline(
        painter,
        DVec3::ZERO,
        &[c, c + e1, c + e1 + e2, c + e2],
        Stroke::new(1.5, colour),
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

    fn tick(&mut self, ctx: &egui::Context, _cx: Cx) {
        self.run.tick(ctx, &self.settings, self.settings.per_frame);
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
                Self::scene_panel(ui, run, side, cx.step >= 1);
            });
            for (i, m) in run.methods.iter().enumerate().take(shown) {
                ui.vertical(|ui| {
                    ui.set_width(side);
                    ui.label(
                        egui::RichText::new(format!("{}. {}", i + 1, method_name(KINDS[i], lang)))
                            .color(COLORS[i]),
                    );
                    match &m.tracer {
                        Ok(_) => Self::panel(ui, i, m, run, side),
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
            readout(
                ui,
                lang.tr("точное E с видимостью", "exact E with visibility"),
                &exact.clone().map(|x| x.e),
                "W/m²",
            );
            if cx.step >= 1 {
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
                let est = m.estimate;
                ui.label(egui::RichText::new(format!("{name}: N = {}", est.count())).monospace());
                if est.count() == 0 {
                    continue;
                }
                readout(
                    ui,
                    &format!("{name}: {}", lang.tr("оценка E", "estimate E")),
                    &Ok(est.mean()),
                    "W/m²",
                );
                if est.count() > 1 {
                    readout(
                        ui,
                        &format!("{name}: {}", lang.tr("ст. ошибка", "std. error")),
                        &Ok(est.std_error()),
                        "W/m²",
                    );
                }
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

    fn saved(&mut self) -> Option<&mut dyn Saved> {
        Some(&mut self.settings)
    }
    fn saved_ref(&self) -> Option<&dyn Saved> {
        Some(&self.settings)
    }
    /// Takes samples every frame, as the run button does.
    fn start_run(&mut self, ctx: &egui::Context) -> bool {
        self.run.start(ctx, &self.settings);
        true
    }
    /// Sampling starts with step 3 (directions).
    fn run_from_step(&self) -> Option<usize> {
        Some(2)
    }
    fn has_run(&self) -> bool {
        self.run.get().is_some()
    }
}
