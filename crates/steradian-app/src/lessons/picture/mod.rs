//! Lesson 12 — from one point to a picture: a renderer computes the irradiance integral at
//! every pixel. The floor (a square of receivers, normal up) under the lamp and blocker of
//! the visibility lesson (or any preset): the exact image (penumbra included, from the
//! core's closed forms with visibility, pixel by pixel), the Monte Carlo image of the
//! chosen estimator as its samples per pixel grow, the signed error, and the RMSE over the
//! image against samples per pixel for every estimator. The work runs off the frame
//! ([`job`]); every number is the core's ([`steradian::picture`]).

use eframe::egui;
use egui_plot::{Line, Plot, PlotPoints};

mod export;
mod images;
pub mod job;
mod paint;
mod panel;
mod settings;

pub use images::Images;
pub use settings::{KINDS, SIZES, SPPS, Settings, Tone};

use job::{Job, Spec};
use paint::{Cached, Exposure};

use super::common::{self, Key, with_legend};
use super::{Cx, Lesson, LessonInfo, Saved};
use crate::i18n::{Lang, Tr, method_name};

/// Curve colours of the estimators (in [`KINDS`] order).
const COLORS: [egui::Color32; 4] = [
    egui::Color32::from_rgb(90, 160, 255),
    egui::Color32::from_rgb(255, 170, 40),
    egui::Color32::from_rgb(80, 200, 120),
    egui::Color32::from_rgb(230, 80, 200),
];

/// The images being computed for one work key.
struct Work {
    key: (String, u64, usize, u32, u64),
    job: Result<Job, String>,
    images: Option<Images>,
    /// Seconds from the start to the exact image, and to 16 samples per pixel for every
    /// estimator that applies ([`Picture::milestones`]).
    exact_at: Option<f64>,
    spp16_at: Option<f64>,
    /// Seconds to 16 samples per pixel of the estimator computed first (the shown one
    /// when the work started: [`Spec::first`]).
    first16_at: Option<f64>,
}

/// The picture lesson.
pub struct Picture {
    /// The inputs.
    pub settings: Settings,
    /// Whether the run's time is shown beside its progress (on by default; snapshot
    /// tests turn it off, as the time differs from run to run).
    pub clock: bool,
    work: Option<Work>,
    textures: [Cached; 7],
    hover: Option<(usize, usize)>,
    message: Option<String>,
    /// Print one line with the milestones when both are reached (a `--run` launch, as
    /// the race prints its summary).
    announce: bool,
}

impl Default for Picture {
    fn default() -> Self {
        Self {
            settings: Settings::default(),
            clock: true,
            work: None,
            textures: Default::default(),
            hover: None,
            message: None,
            announce: false,
        }
    }
}

impl Picture {
    /// The images so far (once the work of the current settings has started).
    #[must_use]
    pub fn images(&self) -> Option<&Images> {
        self.work.as_ref()?.images.as_ref()
    }

    /// The spec being computed, or the core's message why there is none.
    ///
    /// # Errors
    /// The core's message for the scene or the floor.
    pub fn spec(&self) -> Result<Option<&Spec>, String> {
        match self.work.as_ref().map(|w| &w.job) {
            None => Ok(None),
            Some(Ok(j)) => Ok(Some(j.spec())),
            Some(Err(e)) => Err(e.clone()),
        }
    }

    /// Starts the work of the current settings over when a run exists for other
    /// settings (a changed scene, floor, size, samples or seed); nothing before the
    /// first run.
    fn follow(&mut self, ctx: &egui::Context) {
        let key = self.settings.work_key();
        if self.work.as_ref().is_some_and(|w| w.key != key) {
            self.restart(ctx);
        }
    }

    /// Starts the work of the current settings over.
    fn restart(&mut self, ctx: &egui::Context) {
        let key = self.settings.work_key();
        let ctx2 = ctx.clone();
        let job = self.settings.spec().map_err(|e| e.to_string()).map(|spec| {
            Job::start(
                spec,
                !cfg!(target_arch = "wasm32"),
                web_time::Duration::from_millis(8),
                move || ctx2.request_repaint(),
            )
        });
        let images = job
            .as_ref()
            .ok()
            .map(|j| Images::new(j.spec().width, j.spec().height, &j.spec().kinds));
        self.work = Some(Work {
            key,
            job,
            images,
            exact_at: None,
            spp16_at: None,
            first16_at: None,
        });
        ctx.request_repaint();
    }

    /// Takes what the work has finished (one slice of work on the web).
    fn poll(&mut self) -> bool {
        let Some(Work {
            job: Ok(job),
            images: Some(images),
            exact_at,
            spp16_at,
            first16_at,
            ..
        }) = &mut self.work
        else {
            return false;
        };
        for d in job.poll() {
            images.push(d);
        }
        let now = job.elapsed().as_secs_f64();
        if exact_at.is_none() && images.exact_done() {
            *exact_at = Some(now);
        }
        let first = job.spec().first;
        if first16_at.is_none() && images.estimated.get(first).is_some_and(|e| e.spp >= 16) {
            *first16_at = Some(now);
        }
        let applies = images.estimated.iter().filter(|e| e.error.is_none());
        if spp16_at.is_none()
            && images.estimated.iter().any(|e| e.error.is_none())
            && applies.clone().all(|e| e.spp >= 16)
        {
            *spp16_at = Some(now);
        }
        if self.announce
            && let (Some(e), Some(m)) = (*exact_at, *spp16_at)
        {
            self.announce = false;
            let line = format!(
                "picture: {}x{}: exact image {e:.3} s, 16 samples per pixel for {} \
                 estimators {m:.3} s (the shown one, {}, first: {:.3} s)",
                images.width,
                images.height,
                applies.count(),
                job.spec().kinds[first].name(),
                first16_at.unwrap_or(m),
            );
            // On the desktop's stderr (the web page has no such line).
            #[cfg(not(target_arch = "wasm32"))]
            eprintln!("{line}");
            #[cfg(target_arch = "wasm32")]
            drop(line);
        }
        !job.is_done()
    }

    /// Whether the work advances only in frames (the browser's slices).
    fn needs_frames(&self) -> bool {
        self.work
            .as_ref()
            .and_then(|w| w.job.as_ref().ok())
            .is_some_and(Job::needs_frames)
    }

    /// Seconds from the start of the current work to its exact image and to 16 samples per
    /// pixel for every estimator that applies (`None` until reached).
    #[must_use]
    pub fn milestones(&self) -> (Option<f64>, Option<f64>) {
        self.work
            .as_ref()
            .map_or((None, None), |w| (w.exact_at, w.spp16_at))
    }

    /// Runs the work of the current settings to its end (tests, scripted runs).
    pub fn finish(&mut self, ctx: &egui::Context) {
        if self.work.is_none() {
            self.restart(ctx);
        }
        self.follow(ctx);
        while self.poll() {
            #[cfg(not(target_arch = "wasm32"))]
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
    }

    /// Fraction of the work done and its time so far, seconds.
    #[must_use]
    pub fn progress(&self) -> Option<(f64, f64)> {
        match &self.work.as_ref()?.job {
            Ok(j) => Some((j.progress(), j.elapsed().as_secs_f64())),
            Err(_) => None,
        }
    }

    fn exposure(&self, images: &Images) -> Exposure {
        Exposure {
            reference: images.exact_max(),
            stops: self.settings.exposure,
            tone: self.settings.tone,
        }
    }
}

/// The symmetric scale of the error images of `which`: the largest 99th percentile of
/// |estimate − exact| among them (W/m², kept by [`Images`] per merged pass), so that a few
/// outliers do not wash it out.
fn error_scale(images: &Images, which: &[usize]) -> f64 {
    which
        .iter()
        .filter_map(|&i| images.estimated.get(i).and_then(|e| e.error_p99))
        .fold(0.0, f64::max)
}

impl Picture {
    /// One image pane: title, image and colour bar; notes the hovered pixel.
    fn image_pane(&mut self, ui: &mut egui::Ui, slot: usize, title: &str, side: f32, what: Pane) {
        let Some(images) = self.work.as_ref().and_then(|w| w.images.as_ref()) else {
            return;
        };
        let exposure = self.exposure(images);
        let (w, h) = (images.width, images.height);
        let unit = crate::format::language(ui.ctx()).unit("W/m²");
        let scale = match what {
            Pane::Error(_, s) => s,
            _ => 0.0,
        };
        let key = {
            let tone = self.settings.tone as u64;
            images
                .generation
                .wrapping_mul(31)
                .wrapping_add(self.settings.exposure.to_bits().rotate_left(7))
                .wrapping_add(tone << 3)
                .wrapping_add(scale.to_bits().rotate_left(13))
        };
        let texture = self.textures[slot]
            .get(ui.ctx(), &format!("picture_{slot}"), key, || match what {
                Pane::Exact => paint::color_image(w, h, |k| exposure.color(images.exact[k])),
                Pane::Estimate(i) => {
                    paint::color_image(w, h, |k| exposure.color(images.estimated[i].mean(k)))
                }
                Pane::Error(i, s) => {
                    paint::color_image(w, h, |k| paint::error_color(images.error(i, k), s))
                }
            })
            .clone();
        ui.vertical(|ui| {
            ui.set_width(side);
            ui.label(title);
            let hovered = match what {
                Pane::Error(_, s) => paint::pane(
                    ui,
                    &texture,
                    side,
                    (w, h),
                    &|t| paint::error_color(2.0 * t - 1.0, 1.0),
                    &|t| format!("{} {unit}", paint::short((2.0 * t - 1.0) * s)),
                ),
                _ => paint::pane(
                    ui,
                    &texture,
                    side,
                    (w, h),
                    &|t| exposure.color(exposure.value_at(t)),
                    &|t| format!("{} {unit}", paint::short(exposure.value_at(t))),
                ),
            };
            if hovered.is_some() {
                self.hover = hovered;
            }
        });
    }

    fn rmse_plot(ui: &mut egui::Ui, images: &Images, lang: Lang, side: f32) {
        let lw = crate::lessons::common::plot_width(ui);
        let keys: Vec<Key> = images
            .estimated
            .iter()
            .zip(COLORS)
            .map(|(e, c)| Key::new(method_name(e.kind, lang), c, common::Mark::Line))
            .collect();
        ui.vertical(|ui| {
            ui.set_width(side);
            ui.label(lang.tr("RMSE по изображению", "RMSE over the image"));
            with_legend(ui, &keys, |ui| {
                Plot::new("picture_rmse")
                    .width(side)
                    .height(side * 0.8)
                    .x_axis_label(lang.tr("выборок на пиксель", "samples per pixel"))
                    .y_axis_label(format!("RMSE, {}", lang.unit("W/m²")))
                    .x_axis_formatter(common::pow10_label)
                    .y_axis_formatter(common::pow10_label)
                    .allow_scroll(false)
                    .include_x(0.0)
                    .include_x(2.0)
                    .show(ui, |plot| {
                        for (e, c) in images.estimated.iter().zip(COLORS) {
                            let pts = common::log_points(e.rmse.iter().map(|p| (p[0], p[1])));
                            plot.line(
                                Line::new(method_name(e.kind, lang), PlotPoints::from(pts))
                                    .width(lw)
                                    .color(c),
                            );
                        }
                    })
                    .response
                    .rect
            });
        });
    }
}

/// What an image pane shows.
#[derive(Debug, Clone, Copy)]
enum Pane {
    Exact,
    Estimate(usize),
    /// Estimator, and the symmetric scale in W/m².
    Error(usize, f64),
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "picture",
    title: Tr::new(
        "От одной точки к изображению: E на полу",
        "From one point to a picture: E over a floor",
    ),
    figure: Tr::new(
        "Раздел 3. Тот же интеграл в каждом пикселе",
        "Section 3. The same integral at every pixel",
    ),
    formula: "E(p, n) = ∫_Ω L V cosθ dω,   p = c + s e₁ + t e₂ (s, t ∈ [0, 1])",
    text: Tr::new(
        "Рендерер считает тот же интеграл облучённости в каждом пикселе. Точное \
             изображение (с полутенью) сравнивается с оценками Монте-Карло: выборка по \
             полусфере шумит везде; по площади и по телесному углу — у пятна света и в \
             полутени; по проецированному телесному углу оценка точна там, где источник \
             виден целиком, и шумит только там, где меняется видимость: дисперсия живёт \
             там, где меняется V(p, x).",
        "A renderer computes the same irradiance integral at every pixel. The exact \
             image (penumbra included) is compared with Monte Carlo estimates: hemisphere \
             sampling is noisy everywhere; area and solid-angle sampling near the lamp's \
             footprint and in the penumbra; projected-solid-angle sampling is exact where \
             the lamp is fully visible and noisy only where visibility changes: variance \
             lives where V(p, x) varies.",
    ),
    steps: &[
        Tr::new("Пол и точное E", "The floor and its exact E"),
        Tr::new(
            "Монте-Карло: N выборок на пиксель",
            "Monte Carlo: N samples per pixel",
        ),
        Tr::new("Ошибка со знаком", "The signed error"),
        Tr::new(
            "RMSE против числа выборок",
            "RMSE against samples per pixel",
        ),
        Tr::new("Где живёт дисперсия", "Where the variance lives"),
    ],
};

impl Lesson for Picture {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    fn tick(&mut self, ctx: &egui::Context, _cx: Cx) {
        self.follow(ctx);
        if self.poll() {
            if self.needs_frames() {
                ctx.request_repaint();
            } else {
                // The worker asks for a frame when rows are in; this only keeps the
                // elapsed time and progress moving between them.
                ctx.request_repaint_after(web_time::Duration::from_millis(250));
            }
        }
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        match self.spec() {
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, e);
                return;
            }
            Ok(None) => {
                ui.label(lang.tr(
                    "Нажмите «пуск»: точное изображение, затем оценки Монте-Карло.",
                    "Press run: the exact image, then the Monte Carlo estimates.",
                ));
                return;
            }
            Ok(Some(_)) => {}
        }
        let Some(images) = self.images() else { return };
        let shown = self.settings.shown.min(KINDS.len() - 1);
        let name = method_name(KINDS[shown], lang);
        let spp = images.estimated[shown].spp;
        // (texture slot, title, what) of each pane; `None` what: the RMSE plot.
        let mut panes: Vec<(usize, String, Option<Pane>)> = Vec::new();
        if cx.step >= 4 {
            let all = [0, 1, 2, 3];
            let s = error_scale(images, &all);
            for i in all {
                let title = format!(
                    "{}: {}",
                    lang.tr("ошибка", "error"),
                    method_name(KINDS[i], lang)
                );
                panes.push((3 + i, title, Some(Pane::Error(i, s))));
            }
        } else {
            panes.push((
                0,
                lang.tr("точное E", "exact E").to_owned(),
                Some(Pane::Exact),
            ));
            if cx.step >= 1 {
                let title = format!("{name}, {spp} {}", lang.tr("выб./пикс.", "spp"));
                panes.push((1, title, Some(Pane::Estimate(shown))));
            }
            if cx.step >= 2 {
                let title = format!("{}: {name}", lang.tr("ошибка", "error"));
                let scale = error_scale(images, &[shown]);
                panes.push((2, title, Some(Pane::Error(shown, scale))));
            }
            if cx.step >= 3 {
                panes.push((0, String::new(), None));
            }
        }
        // One row for one or two panes, two rows of two for more; squares as large as fit.
        let cols = panes.len().min(2);
        let rows = panes.len().div_ceil(cols);
        let title = 2.5 * ui.text_style_height(&egui::TextStyle::Body);
        let avail = ui.available_size();
        let side = ((avail.x - 16.0 * cols as f32) / cols as f32)
            .min((avail.y - 40.0) / rows as f32 - title)
            .clamp(120.0, 640.0);
        for row in panes.chunks(cols) {
            ui.horizontal_top(|ui| {
                for (slot, title, what) in row {
                    match what {
                        Some(what) => self.image_pane(ui, *slot, title, side, *what),
                        None => {
                            if let Some(images) = self.images() {
                                Self::rmse_plot(ui, images, lang, side);
                            }
                        }
                    }
                    ui.add_space(12.0);
                }
            });
        }
        if cx.step >= 4 {
            ui.label(lang.tr(
                "Один и тот же масштаб ошибки у всех четырёх. Проецированный телесный угол \
                 точен там, где источник виден целиком: его ошибка — только в полутени.",
                "One error scale for all four. Projected solid angle is exact where the lamp \
                 is fully seen: its error lives in the penumbra only.",
            ));
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        if let Some((fraction, seconds)) = self.progress() {
            ui.add(egui::ProgressBar::new(fraction as f32).text(if self.clock {
                format!("{:.0} %, {seconds:.1} s", 100.0 * fraction)
            } else {
                format!("{:.0} %", 100.0 * fraction)
            }));
        }
        ui.horizontal(|ui| {
            let label = if self.work.is_some() {
                lang.tr("заново", "restart")
            } else {
                lang.tr("пуск", "run")
            };
            if ui.button(label).clicked() {
                self.restart(ui.ctx());
            }
            panel::export_buttons(self, ui, lang);
        });
        if let Some(m) = &self.message {
            ui.label(egui::RichText::new(m).small());
        }
        panel::readouts(self, ui, cx);
        ui.separator();
        panel::settings_controls(&mut self.settings, ui, lang);
    }

    fn saved(&mut self) -> Option<&mut dyn Saved> {
        Some(&mut self.settings)
    }
    fn saved_ref(&self) -> Option<&dyn Saved> {
        Some(&self.settings)
    }
    fn loaded(&mut self) -> Result<(), String> {
        if let Err(e) = self.settings.scene() {
            let d = Settings::default();
            self.settings.scene_toml = d.scene_toml;
            self.settings.preset = d.preset;
            return Err(format!(
                "lesson/picture: saved scene unreadable, blocker used: {e}"
            ));
        }
        Ok(())
    }
    fn apply_scene(&mut self, name: &str, scene: &steradian::scene::Scene) -> bool {
        self.settings.scene_toml = scene.to_toml_string();
        name.clone_into(&mut self.settings.preset);
        true
    }
    fn scene(&self) -> Option<steradian::Result<steradian::scene::Scene>> {
        Some(self.settings.scene())
    }
    fn start_run(&mut self, ctx: &egui::Context) -> bool {
        self.restart(ctx);
        self.announce = true;
        true
    }
    fn has_run(&self) -> bool {
        self.work.is_some()
    }
    fn run_progress(&self) -> Option<f64> {
        self.progress().map(|(fraction, _)| fraction)
    }
    /// Opening the lesson by navigation starts the images.
    fn run_from_step(&self) -> Option<usize> {
        Some(0)
    }
}
