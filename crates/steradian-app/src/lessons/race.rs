//! Lesson 9 — estimator race: several Monte Carlo estimators × point sets estimate the
//! irradiance of one scene as N grows fourfold per level, live: the estimate with its ±2σ band, the
//! log-log error with the N^-1/2 and N^-1 guides and the fitted slope, the error against
//! compute time, and the table of the comparison (mean, std. error, variance per sample,
//! ns per sample, efficiency, time to 1e-3). Every number is the core's
//! ([`study::converge_job`] rows, [`study::figures`]); the runs go on worker threads on
//! the desktop and in time slices on the web ([`crate::jobs`]).

use std::any::Any;
use std::fmt::Write as _;
use std::sync::{Arc, Mutex};

use eframe::egui::{self, Color32};
use egui_plot::{FilledArea, GridMark, HLine, Legend, Line, LineStyle, Plot, PlotPoints};
use serde::{Deserialize, Serialize};
use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::runs::{CompareRow, Row};
use steradian::estimate::study::{self, Spec};
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

use super::{Cx, Lesson};
use crate::format::{number, readout};
use crate::i18n::Lang;
use crate::jobs::{Event, Mode, Race};

/// The default scene, the one the benchmarks and `steradian compare` are run on.
const DEFAULT_SCENE: &str = include_str!("../../../../assets/scenes/rectangle_light.toml");

/// The default estimators of the race.
pub const DEFAULT_ESTIMATORS: [EstimatorKind; 4] = [
    EstimatorKind::CosineHemisphere,
    EstimatorKind::Area,
    EstimatorKind::SolidAngle,
    EstimatorKind::ProjectedSolidAngle,
];

/// What the race runs (persisted).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RaceConfig {
    /// The scene as TOML (a preset's text, or the scene the app's preset menu gave).
    pub scene_toml: String,
    /// Name of the preset the scene came from (empty: from the menu).
    pub preset: String,
    /// Names of the estimators taking part.
    pub estimators: Vec<String>,
    /// Names of the point sets (random, jittered, sobol); quadrature rules use their grid.
    pub points: Vec<String>,
    /// Largest N (samples per run).
    pub samples: u64,
    /// Independent runs per N.
    pub runs: u32,
    /// Seed of the point sets.
    pub seed: u64,
    /// Folder of the CSV and PNG exports.
    pub export_dir: String,
}

impl Default for RaceConfig {
    fn default() -> Self {
        Self {
            scene_toml: DEFAULT_SCENE.to_owned(),
            preset: "rectangle_light".into(),
            estimators: DEFAULT_ESTIMATORS
                .iter()
                .map(|k| k.name().to_owned())
                .collect(),
            points: study::POINT_SETS
                .iter()
                .map(|p| p.name().to_owned())
                .collect(),
            samples: 1_000_000,
            runs: 16,
            seed: 1,
            export_dir: ".".into(),
        }
    }
}

/// One study of the race: an estimator with a point set, and its rows so far.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    /// The core's spec of the study.
    pub spec: Spec,
    /// The point set's name (`grid` for quadrature).
    pub points: &'static str,
    /// Rows finished so far (one per N).
    pub rows: Vec<Row>,
    /// The fitted log-log slope of RMSE against N so far.
    pub slope: Option<f64>,
    /// The core's error, when the study failed.
    pub error: Option<String>,
}

impl Study {
    /// `estimator · points`.
    #[must_use]
    pub fn label(&self) -> String {
        format!("{} · {}", self.spec.estimator.name(), self.points)
    }

    /// The table's figures from the rows so far ([`study::figures`]).
    #[must_use]
    pub fn figures(&self, reference: f64) -> Option<CompareRow> {
        study::figures(self.spec.estimator, &self.rows, reference, self.spec.runs)
    }
}

/// The estimator-race lesson's state.
pub struct EstimatorRace {
    /// What the race runs.
    pub config: RaceConfig,
    /// The scene (parsed from `config.scene_toml`).
    pub scene: steradian::Result<Scene>,
    /// The studies of the current (or last) race.
    pub studies: Vec<Study>,
    /// The exact E of the race's scene.
    pub reference: steradian::Result<f64>,
    /// Threads (desktop) or time slices (web, tests).
    pub mode: Mode,
    race: Option<Race>,
    autostart: bool,
    printed: bool,
    csv: Option<String>,
    chart_rect: Option<egui::Rect>,
    speed_rect: Option<egui::Rect>,
    message: Arc<Mutex<Option<String>>>,
    frame_secs: Vec<f64>,
    last_frame: Option<web_time::Instant>,
    pixels_per_point: f32,
}

impl Default for EstimatorRace {
    fn default() -> Self {
        let config = RaceConfig::default();
        let scene = Scene::from_toml_str(&config.scene_toml);
        let reference = scene
            .as_ref()
            .map_err(Clone::clone)
            .and_then(study::reference);
        Self {
            config,
            scene,
            studies: Vec::new(),
            reference,
            mode: Mode::native_default(),
            race: None,
            autostart: false,
            printed: false,
            csv: None,
            chart_rect: None,
            speed_rect: None,
            message: Arc::new(Mutex::new(None)),
            frame_secs: Vec::new(),
            last_frame: None,
            pixels_per_point: 1.0,
        }
    }
}

const COLORS: [Color32; 8] = [
    Color32::from_rgb(255, 140, 30),
    Color32::from_rgb(90, 170, 255),
    Color32::from_rgb(120, 220, 110),
    Color32::from_rgb(230, 90, 200),
    Color32::from_rgb(250, 220, 80),
    Color32::from_rgb(80, 220, 220),
    Color32::from_rgb(240, 90, 90),
    Color32::from_rgb(180, 160, 255),
];

fn style_of(points: &str) -> LineStyle {
    match points {
        "jittered" => LineStyle::dashed_loose(),
        "sobol" => LineStyle::dotted_dense(),
        _ => LineStyle::Solid,
    }
}

fn pow10_label(mark: GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    let e = mark.value.round();
    if (mark.value - e).abs() < 1e-9 {
        format!("10^{e:.0}")
    } else {
        String::new()
    }
}

/// log₁₀ of the positive values only (a log axis shows no zeros).
fn log_points(xy: impl Iterator<Item = (f64, f64)>) -> Vec<[f64; 2]> {
    xy.filter(|(x, y)| *x > 0.0 && *y > 0.0)
        .map(|(x, y)| [x.log10(), y.log10()])
        .collect()
}

fn opt(x: Option<f64>) -> String {
    x.map_or_else(String::new, |v| format!("{v:?}"))
}

impl EstimatorRace {
    /// Sets the scene from TOML text (a preset), keeping the current one on error.
    ///
    /// # Errors
    /// The core's parse error.
    pub fn set_scene_toml(&mut self, name: &str, text: &str) -> steradian::Result<()> {
        let scene = Scene::from_toml_str(text)?;
        self.reference = study::reference(&scene);
        self.scene = Ok(scene);
        text.clone_into(&mut self.config.scene_toml);
        name.clone_into(&mut self.config.preset);
        Ok(())
    }

    /// The estimators that apply to the scene, in the core's order.
    #[must_use]
    pub fn applicable_estimators(&self) -> Vec<EstimatorKind> {
        let Ok(scene) = &self.scene else {
            return Vec::new();
        };
        let mut v: Vec<EstimatorKind> = Vec::new();
        for (k, _) in study::applicable(scene) {
            if !v.contains(&k) {
                v.push(k);
            }
        }
        v
    }

    /// The studies the configuration selects: [`study::select`] of the checked
    /// estimators and point sets (quadrature rules on their grid).
    #[must_use]
    pub fn selected(&self) -> Vec<Spec> {
        let Ok(scene) = &self.scene else {
            return Vec::new();
        };
        let kinds: Vec<EstimatorKind> = self
            .config
            .estimators
            .iter()
            .filter_map(|n| EstimatorKind::from_name(n).ok())
            .collect();
        let mut points: Vec<Option<PointSet>> = self
            .config
            .points
            .iter()
            .filter_map(|n| study::point_set(n).ok().map(Some))
            .collect();
        points.push(None);
        study::select(scene, Some(&kinds), Some(&points))
            .into_iter()
            .map(|(estimator, p)| Spec {
                estimator,
                points: p.unwrap_or(PointSet::Random),
                samples: self.config.samples,
                runs: self.config.runs,
                seed: self.config.seed,
            })
            .collect()
    }

    /// Starts the race of [`Self::selected`] (stopping one that runs).
    pub fn start(&mut self, ctx: &egui::Context) {
        self.stop();
        let Ok(scene) = &self.scene else {
            return;
        };
        let specs = self.selected();
        self.reference = study::reference(scene);
        self.studies = specs
            .iter()
            .map(|s| Study {
                spec: *s,
                points: if s.estimator.is_quadrature() {
                    study::GRID
                } else {
                    s.points.name()
                },
                rows: Vec::new(),
                slope: None,
                error: None,
            })
            .collect();
        let ctx2 = ctx.clone();
        self.race = Some(Race::start(scene, &specs, self.mode, move || {
            ctx2.request_repaint();
        }));
        self.csv = None;
        self.printed = false;
        self.frame_secs.clear();
        self.last_frame = None;
    }

    /// Stops a running race (its rows so far stay).
    pub fn stop(&mut self) {
        if let Some(r) = &mut self.race
            && !r.is_done()
        {
            r.stop();
        }
    }

    /// True while a race runs.
    #[must_use]
    pub fn is_running(&self) -> bool {
        self.race.as_ref().is_some_and(|r| !r.is_done())
    }

    /// True when a race ran to its end (not stopped).
    #[must_use]
    pub fn is_finished(&self) -> bool {
        self.race
            .as_ref()
            .is_some_and(|r| r.is_done() && !r.is_cancelled())
    }

    /// True when the last race was stopped.
    #[must_use]
    pub fn is_stopped(&self) -> bool {
        self.race.as_ref().is_some_and(Race::is_cancelled)
    }

    /// Wall-clock seconds of the last race (so far while running).
    #[must_use]
    pub fn elapsed_secs(&self) -> Option<f64> {
        self.race.as_ref().map(|r| r.elapsed().as_secs_f64())
    }

    /// Intervals between the frames shown while the race ran (s).
    #[must_use]
    pub fn frame_intervals(&self) -> &[f64] {
        &self.frame_secs
    }

    /// The screen rectangle (points) of the speed-vs-accuracy chart, when shown.
    #[must_use]
    pub fn speed_chart_rect(&self) -> Option<egui::Rect> {
        self.speed_rect
    }

    /// Takes the events of the running race into the studies.
    pub fn poll(&mut self) {
        let Some(race) = &mut self.race else {
            return;
        };
        let was_running = !race.is_done();
        for e in race.poll() {
            match e {
                Event::Row { study, row, slope } => {
                    if let Some(s) = self.studies.get_mut(study) {
                        s.rows.push(row);
                        s.slope = slope;
                    }
                }
                Event::Failed { study, message } => {
                    if let Some(s) = self.studies.get_mut(study) {
                        s.error = Some(message);
                    }
                }
                Event::Progress { .. } => {}
            }
        }
        if was_running && race.is_done() && self.autostart && !self.printed {
            self.printed = true;
            #[cfg(not(target_arch = "wasm32"))]
            println!("{}", self.summary());
        }
    }

    /// One line on the last race: studies, wall time, frames, frame intervals.
    #[must_use]
    pub fn summary(&self) -> String {
        let mut v: Vec<f64> = self.frame_secs.clone();
        v.sort_by(f64::total_cmp);
        let pick = |q: f64| {
            v.get(((v.len().max(1) - 1) as f64 * q) as usize)
                .map_or(0.0, |x| x * 1e3)
        };
        let chart = self.speed_rect.map_or_else(String::new, |r| {
            let r = r * self.pixels_per_point;
            format!(
                "; speed chart {:.0}x{:.0}+{:.0}+{:.0} px",
                r.width(),
                r.height(),
                r.min.x,
                r.min.y
            )
        });
        format!(
            "estimator race: done: {} studies, N up to {}, {} runs, wall {:.3} s; {} frames, \
             frame interval median {:.2} ms p95 {:.2} ms max {:.2} ms{chart}",
            self.studies.len(),
            self.config.samples,
            self.config.runs,
            self.elapsed_secs().unwrap_or(0.0),
            v.len(),
            pick(0.5),
            pick(0.95),
            pick(1.0),
        )
    }

    /// The table and every row as CSV (floats as the shortest decimal that reads back).
    #[must_use]
    pub fn csv(&self) -> String {
        let reference = self.reference.as_ref().copied().unwrap_or(f64::NAN);
        let mut s = format!(
            "# estimator race: reference E = {reference:?} W/m^2, seed {}, runs {}\n",
            self.config.seed, self.config.runs
        );
        s.push_str(
            "estimator,points,samples,mean,std_error,rmse,variance_per_sample,ns_per_sample,\
             efficiency,ms_to_rel_1e-3\n",
        );
        for st in &self.studies {
            if let (Some(f), Some(last)) = (st.figures(reference), st.rows.last()) {
                let _ = writeln!(
                    s,
                    "{},{},{},{:?},{:?},{:?},{:?},{:?},{:?},{}",
                    st.spec.estimator.name(),
                    st.points,
                    last.samples,
                    f.mean,
                    last.std_error,
                    f.rmse,
                    f.variance_per_sample,
                    f.ns_per_sample,
                    f.efficiency,
                    opt(f.ms_to_rel_1e3)
                );
            }
        }
        s.push('\n');
        s.push_str(
            "estimator,points,samples,mean,std_error,rmse,rel_rmse,nonfinite,zero_pdf,seconds,\
             cumulative_seconds\n",
        );
        for st in &self.studies {
            let cum = study::cumulative_seconds(&st.rows);
            for (r, t) in st.rows.iter().zip(cum) {
                let _ = writeln!(
                    s,
                    "{},{},{},{:?},{:?},{:?},{:?},{},{},{:?},{:?}",
                    st.spec.estimator.name(),
                    st.points,
                    r.samples,
                    r.mean,
                    r.std_error,
                    r.rmse,
                    r.rel_rmse,
                    r.nonfinite,
                    r.zero_pdf,
                    r.seconds,
                    t
                );
            }
        }
        s
    }

    fn export_csv(&mut self) {
        let text = self.csv();
        #[cfg(not(target_arch = "wasm32"))]
        {
            let path = std::path::PathBuf::from(&self.config.export_dir).join("estimator_race.csv");
            let msg = match std::fs::write(&path, &text) {
                Ok(()) => format!("saved {}", path.display()),
                Err(e) => format!("{}: {e}", path.display()),
            };
            self.set_message(msg);
        }
        self.csv = Some(text);
    }

    fn set_message(&self, msg: String) {
        if let Ok(mut m) = self.message.lock() {
            *m = Some(msg);
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn export_png(&self, ctx: &egui::Context) {
        let Some(rect) = self.chart_rect else {
            self.set_message("no chart to save".into());
            return;
        };
        let path = std::path::PathBuf::from(&self.config.export_dir).join("estimator_race.png");
        let message = Arc::clone(&self.message);
        let ppp = ctx.pixels_per_point();
        let ctx2 = ctx.clone();
        ctx.request_screenshot(move |image| {
            let part = image.region(&rect, Some(ppp));
            let [w, h] = part.size;
            let bytes: Vec<u8> = part
                .pixels
                .iter()
                .flat_map(egui::Color32::to_array)
                .collect();
            let msg = match image::RgbaImage::from_raw(w as u32, h as u32, bytes) {
                Some(img) => match img.save(&path) {
                    Ok(()) => format!("saved {}", path.display()),
                    Err(e) => format!("{}: {e}", path.display()),
                },
                None => "screenshot: bad image size".into(),
            };
            if let Ok(mut m) = message.lock() {
                *m = Some(msg);
            }
            ctx2.request_repaint();
        });
    }

    fn color(&self, i: usize) -> Color32 {
        let kinds = self.applicable_estimators();
        let k = self.studies[i].spec.estimator;
        let idx = kinds.iter().position(|x| *x == k).unwrap_or(i);
        COLORS[idx % COLORS.len()]
    }

    fn estimate_chart(&self, ui: &mut egui::Ui, lang: Lang, size: egui::Vec2) -> egui::Rect {
        let reference = self.reference.as_ref().ok().copied();
        ui.scope(|ui| {
            Plot::new("race_estimate")
                .width(size.x)
                .height(size.y)
                .legend(
                    Legend::default()
                        .text_style(egui::TextStyle::Small)
                        .background_alpha(0.6),
                )
                .x_axis_label("N")
                .y_axis_label(lang.tr("оценка E, Вт/м²", "estimate E, W/m²"))
                .x_axis_formatter(pow10_label)
                .allow_scroll(false)
                .show(ui, |plot| {
                    if let Some(e) = reference {
                        plot.hline(
                            HLine::new(lang.tr("точное E", "exact E"), e)
                                .color(Color32::GRAY)
                                .width(1.5),
                        );
                    }
                    for (i, s) in self.studies.iter().enumerate() {
                        let c = self.color(i);
                        let xs: Vec<f64> =
                            s.rows.iter().map(|r| (r.samples as f64).log10()).collect();
                        let lo: Vec<f64> =
                            s.rows.iter().map(|r| r.mean - 2.0 * r.std_error).collect();
                        let hi: Vec<f64> =
                            s.rows.iter().map(|r| r.mean + 2.0 * r.std_error).collect();
                        if xs.len() > 1 {
                            plot.add(
                                FilledArea::new("", &xs, &lo, &hi)
                                    .fill_color(c.gamma_multiply(0.12))
                                    .allow_hover(false),
                            );
                        }
                        let pts: Vec<[f64; 2]> =
                            xs.iter().zip(&s.rows).map(|(x, r)| [*x, r.mean]).collect();
                        plot.line(
                            Line::new(s.label(), PlotPoints::from(pts))
                                .color(c)
                                .style(style_of(s.points)),
                        );
                    }
                });
        })
        .response
        .rect
    }

    fn error_chart(&self, ui: &mut egui::Ui, lang: Lang, size: egui::Vec2) -> egui::Rect {
        let guide_from = self
            .studies
            .iter()
            .find_map(|s| s.rows.iter().find(|r| r.rmse > 0.0))
            .map(|r| [(r.samples as f64).log10(), r.rmse.log10()]);
        let x_end = (self.config.samples.max(2) as f64).log10();
        ui.scope(|ui| {
            Plot::new("race_error")
                .width(size.x)
                .height(size.y)
                .legend(
                    Legend::default()
                        .text_style(egui::TextStyle::Small)
                        .background_alpha(0.6),
                )
                .x_axis_label("N")
                .y_axis_label("RMSE")
                .x_axis_formatter(pow10_label)
                .y_axis_formatter(pow10_label)
                .allow_scroll(false)
                .show(ui, |plot| {
                    if let Some([x0, y0]) = guide_from {
                        for (name, k, style) in [
                            ("N^-1/2", 0.5, LineStyle::dashed_loose()),
                            ("N^-1", 1.0, LineStyle::dotted_loose()),
                        ] {
                            plot.line(
                                Line::new(
                                    name,
                                    PlotPoints::from(vec![
                                        [x0, y0],
                                        [x_end, y0 - k * (x_end - x0)],
                                    ]),
                                )
                                .color(Color32::GRAY)
                                .style(style),
                            );
                        }
                    }
                    for (i, s) in self.studies.iter().enumerate() {
                        let slope = s.slope.map_or_else(String::new, |k| {
                            format!(" ({} {k:.2})", lang.tr("наклон", "slope"))
                        });
                        let pts = log_points(s.rows.iter().map(|r| (r.samples as f64, r.rmse)));
                        plot.line(
                            Line::new(format!("{}{slope}", s.label()), PlotPoints::from(pts))
                                .color(self.color(i))
                                .style(style_of(s.points)),
                        );
                    }
                });
        })
        .response
        .rect
    }

    fn speed_chart(&self, ui: &mut egui::Ui, lang: Lang, size: egui::Vec2) -> egui::Rect {
        ui.scope(|ui| {
            Plot::new("race_speed")
                .width(size.x)
                .height(size.y)
                .legend(
                    Legend::default()
                        .text_style(egui::TextStyle::Small)
                        .background_alpha(0.6),
                )
                .x_axis_label(lang.tr("время счёта, с", "compute time, s"))
                .y_axis_label("RMSE")
                .x_axis_formatter(pow10_label)
                .y_axis_formatter(pow10_label)
                .allow_scroll(false)
                .show(ui, |plot| {
                    for (i, s) in self.studies.iter().enumerate() {
                        let t = study::cumulative_seconds(&s.rows);
                        let pts = log_points(t.into_iter().zip(s.rows.iter().map(|r| r.rmse)));
                        plot.line(
                            Line::new(s.label(), PlotPoints::from(pts))
                                .color(self.color(i))
                                .style(style_of(s.points)),
                        );
                    }
                });
        })
        .response
        .rect
    }

    fn table(&self, ui: &mut egui::Ui, lang: Lang) {
        let reference = self.reference.as_ref().copied().unwrap_or(f64::NAN);
        egui::ScrollArea::both()
            .id_salt("race_table")
            .show(ui, |ui| {
                egui::Grid::new("race_table_grid")
                    .striped(true)
                    .num_columns(10)
                    .show(ui, |ui| {
                        for h in [
                            lang.tr("оценщик", "estimator"),
                            lang.tr("точки", "points"),
                            "N",
                            lang.tr("среднее", "mean"),
                            lang.tr("ст. ошибка", "std. error"),
                            "RMSE",
                            lang.tr("дисперсия/отсчёт", "variance/sample"),
                            lang.tr("нс/отсчёт", "ns/sample"),
                            lang.tr("эффективность", "efficiency"),
                            lang.tr("мс до 1e-3", "ms to 1e-3"),
                        ] {
                            ui.label(egui::RichText::new(h).strong());
                        }
                        ui.end_row();
                        for s in &self.studies {
                            ui.label(s.spec.estimator.name());
                            ui.label(s.points);
                            match (s.figures(reference), s.rows.last()) {
                                (Some(f), Some(last)) => {
                                    ui.label(last.samples.to_string());
                                    for v in [
                                        f.mean,
                                        last.std_error,
                                        f.rmse,
                                        f.variance_per_sample,
                                        f.ns_per_sample,
                                        f.efficiency,
                                    ] {
                                        ui.label(egui::RichText::new(number(v)).monospace());
                                    }
                                    ui.label(
                                        egui::RichText::new(f.ms_to_rel_1e3.map_or_else(
                                            || lang.tr("никогда", "never").to_owned(),
                                            number,
                                        ))
                                        .monospace(),
                                    );
                                }
                                _ => {
                                    ui.label(s.error.as_deref().unwrap_or("…"));
                                }
                            }
                            ui.end_row();
                        }
                    });
            });
    }

    fn config_controls(&mut self, ui: &mut egui::Ui, lang: Lang) {
        let mut chosen = None;
        egui::ComboBox::from_label(lang.tr("сцена", "scene"))
            .selected_text(if self.config.preset.is_empty() {
                lang.tr("из меню", "from the menu").to_owned()
            } else {
                self.config.preset.clone()
            })
            .show_ui(ui, |ui| {
                for (name, text) in crate::presets::PRESETS {
                    if ui
                        .selectable_label(self.config.preset == *name, *name)
                        .clicked()
                    {
                        chosen = Some((*name, *text));
                    }
                }
            });
        if let Some((name, text)) = chosen
            && let Err(e) = self.set_scene_toml(name, text)
        {
            self.set_message(format!("{name}: {e}"));
        }
        readout(ui, lang.tr("точное E", "exact E"), &self.reference, "W/m²");
        ui.label(lang.tr("Оценщики:", "Estimators:"));
        for k in self.applicable_estimators() {
            let mut on = self.config.estimators.iter().any(|n| n == k.name());
            if ui
                .checkbox(&mut on, k.name())
                .on_hover_text(k.description())
                .changed()
            {
                self.config.estimators.retain(|n| n != k.name());
                if on {
                    self.config.estimators.push(k.name().to_owned());
                }
            }
        }
        ui.label(lang.tr("Наборы точек:", "Point sets:"));
        ui.horizontal(|ui| {
            for p in study::POINT_SETS {
                let mut on = self.config.points.iter().any(|n| n == p.name());
                if ui.checkbox(&mut on, p.name()).changed() {
                    self.config.points.retain(|n| n != p.name());
                    if on {
                        self.config.points.push(p.name().to_owned());
                    }
                }
            }
        });
        ui.add(
            egui::Slider::new(&mut self.config.samples, 1024..=1 << 24)
                .logarithmic(true)
                .text(lang.tr("N макс.", "max N")),
        );
        ui.add(egui::Slider::new(&mut self.config.runs, 1..=64).text(lang.tr("прогоны", "runs")));
        ui.horizontal(|ui| {
            let l = ui.label(lang.tr("зерно", "seed"));
            ui.add(egui::DragValue::new(&mut self.config.seed))
                .labelled_by(l.id);
        });
    }
}

impl Lesson for EstimatorRace {
    fn id(&self) -> &'static str {
        "estimator_race"
    }
    fn title(&self, lang: Lang) -> &'static str {
        lang.tr("Гонка оценщиков", "Estimator race")
    }
    fn figure(&self, lang: Lang) -> &'static str {
        lang.tr(
            "Сходимость и цена оценщиков освещённости",
            "Convergence and cost of irradiance estimators",
        )
    }
    fn formula(&self) -> &'static str {
        "E ≈ (1/N) Σ L cosθ / p(ω),  RMSE ∝ N^-1/2 … N^-1"
    }
    fn text(&self, lang: Lang) -> &'static str {
        lang.tr(
            "Несколько оценщиков Монте-Карло с разными наборами точек считают одну и ту же \
             освещённость, N растёт вчетверо от уровня к уровню. Слева — оценка с полосой ±2σ одного прогона и точное \
             значение, справа — ошибка в логарифмическом масштабе с наклоном, ниже — ошибка \
             против времени счёта: выигрывает тот, чья кривая ниже и левее.",
            "Several Monte Carlo estimators with different point sets estimate the same \
             irradiance as N grows fourfold per level. Left: the estimate with the ±2σ band of one run and the \
             exact value; right: the error on log-log axes with its slope; below: the error \
             against compute time — the curve lowest and leftmost wins.",
        )
    }
    fn steps(&self, lang: Lang) -> Vec<&'static str> {
        vec![
            lang.tr("Оценка против N", "Estimate against N"),
            lang.tr("Ошибка против N (log-log)", "Error against N (log-log)"),
            lang.tr("Скорость против точности", "Speed against accuracy"),
            lang.tr("Таблица сравнения", "Comparison table"),
        ]
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let t_start = web_time::Instant::now();
        self.pixels_per_point = ui.ctx().pixels_per_point();
        self.poll();
        if self.is_running() {
            if let Some(t) = self.last_frame {
                self.frame_secs
                    .push(t_start.duration_since(t).as_secs_f64());
            }
            self.last_frame = Some(t_start);
            if matches!(self.mode, Mode::Threads) {
                // The workers do the work: 20 redraws a second show the progress and leave
                // the cores to them (a software rasteriser would otherwise take one).
                ui.ctx()
                    .request_repaint_after(web_time::Duration::from_millis(50));
            } else {
                // Time slices: the work is done in the frames, so keep them coming.
                ui.ctx().request_repaint();
            }
        }
        let lang = cx.lang;
        let gap = ui.spacing().item_spacing;
        // At a large UI scale the central panel can be narrower than the gaps.
        let full = ui
            .available_size()
            .max(egui::Vec2::splat(2.0 * gap.x.max(gap.y)));
        let top_left = ui.cursor().min;
        let (top_h, speed_h) = match cx.step {
            0 | 1 => (full.y, 0.0),
            2 => (full.y * 0.45, full.y * 0.55 - gap.y),
            _ => (full.y * 0.32, full.y * 0.36),
        };
        let mut rect = egui::Rect::from_min_size(top_left, egui::Vec2::ZERO);
        ui.horizontal(|ui| {
            let w = if cx.step == 0 {
                full.x
            } else {
                (full.x - gap.x) / 2.0
            };
            rect = rect.union(self.estimate_chart(ui, lang, egui::vec2(w, top_h)));
            if cx.step >= 1 {
                rect = rect.union(self.error_chart(ui, lang, egui::vec2(w, top_h)));
            }
        });
        self.speed_rect = None;
        if cx.step >= 2 {
            let r = self.speed_chart(ui, lang, egui::vec2(full.x, (speed_h - gap.y).max(0.0)));
            rect = rect.union(r);
            self.speed_rect = Some(r);
        }
        self.chart_rect = Some(rect);
        if cx.step >= 3 {
            self.table(ui, lang);
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        let running = self.is_running();
        ui.add_enabled_ui(!running, |ui| self.config_controls(ui, lang));
        let n = self.selected().len();
        ui.label(format!(
            "{}: {n}",
            lang.tr(
                "исследований (оценщик × точки)",
                "studies (estimator × points)"
            )
        ));
        ui.horizontal(|ui| {
            if ui
                .add_enabled(
                    !running && n > 0,
                    egui::Button::new(lang.tr("Старт", "Run")),
                )
                .clicked()
            {
                self.start(ui.ctx());
            }
            if ui
                .add_enabled(running, egui::Button::new(lang.tr("Стоп", "Stop")))
                .clicked()
            {
                self.stop();
            }
        });
        if let Some(race) = &self.race {
            ui.add(egui::ProgressBar::new(race.progress() as f32).show_percentage());
            let state = if race.is_cancelled() {
                lang.tr("остановлено", "stopped")
            } else if race.is_done() {
                lang.tr("готово", "done")
            } else {
                lang.tr("идёт", "running")
            };
            ui.label(format!("{state}: {:.2} s", race.elapsed().as_secs_f64()));
        }
        ui.separator();
        ui.horizontal(|ui| {
            let l = ui.label(lang.tr("Папка:", "Folder:"));
            ui.text_edit_singleline(&mut self.config.export_dir)
                .labelled_by(l.id);
        });
        ui.horizontal(|ui| {
            let any = self.studies.iter().any(|s| !s.rows.is_empty());
            if ui
                .add_enabled(any, egui::Button::new(lang.tr("Таблица CSV", "Table CSV")))
                .clicked()
            {
                self.export_csv();
            }
            #[cfg(not(target_arch = "wasm32"))]
            if ui
                .add_enabled(any, egui::Button::new(lang.tr("График PNG", "Chart PNG")))
                .clicked()
            {
                self.export_png(ui.ctx());
            }
        });
        if let Some(m) = self.message.lock().ok().and_then(|m| m.clone()) {
            ui.label(m);
        }
        if cfg!(target_arch = "wasm32")
            && let Some(csv) = &mut self.csv
        {
            ui.add(
                egui::TextEdit::multiline(csv)
                    .font(egui::TextStyle::Monospace)
                    .desired_rows(8),
            );
        }
    }

    fn load(&mut self, storage: &dyn eframe::Storage) -> Result<(), String> {
        if let Some(c) = super::load_state::<RaceConfig>(storage, self.id())? {
            let text = c.scene_toml.clone();
            let name = c.preset.clone();
            self.config = c;
            if let Err(e) = self.set_scene_toml(&name, &text) {
                return Err(format!(
                    "lesson/estimator_race: saved scene unreadable: {e}"
                ));
            }
        }
        Ok(())
    }
    fn save(&self, storage: &mut dyn eframe::Storage) {
        super::save_state(storage, self.id(), &self.config);
    }
    fn apply_scene(&mut self, scene: &Scene) -> bool {
        if self.is_running() || study::applicable(scene).is_empty() {
            return false;
        }
        let text = crate::core_api::scene_to_toml(scene);
        match text {
            Ok(t) => self.set_scene_toml("", &t).is_ok(),
            Err(_) => false,
        }
    }
    fn scene(&self) -> Option<steradian::Result<Scene>> {
        Some(self.scene.clone())
    }
    /// Starts the race; when a race started this way ends, the desktop build prints one
    /// summary line on stdout (`scripts/race_chart.sh` reads it).
    fn start_run(&mut self, ctx: &egui::Context) -> bool {
        self.autostart = true;
        self.start(ctx);
        true
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}
