//! Lesson 9 — estimator race: several Monte Carlo estimators × point sets estimate the
//! irradiance of one scene as N grows fourfold per level, live: the estimate with its ±2σ band, the
//! log-log error with the N^-1/2 and N^-1 guides and the fitted slope, the error against
//! compute time, and the table of the comparison (mean, std. error, variance per sample,
//! ns per sample, efficiency, time to 1e-3). Every number is the core's
//! ([`study::converge_job`] rows, [`study::figures`]); the runs go on worker threads on
//! the desktop and in time slices on the web ([`crate::jobs`]). The charts are drawn in
//! [`charts`], the summary, CSV and PNG written in [`export`].

use std::sync::{Arc, Mutex};

use eframe::egui;
use serde::{Deserialize, Serialize};
use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::figures::{ErrorBasis, figures_of};
use steradian::estimate::runs::{CompareRow, Row};
use steradian::estimate::study::{self, Spec};
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

mod charts;
mod config;
mod export;

use super::{Cx, Lesson, LessonInfo, Saved};
use crate::i18n::Tr;
use crate::jobs::{Event, Mode, Race};

/// The default scene, the one the benchmarks and `steradian compare` are run on.
const DEFAULT_SCENE: &str = include_str!("../../../../../assets/scenes/rectangle_light.toml");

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
    /// Folder of the CSV, PNG and SVG exports.
    pub export_dir: String,
    /// The SVG charts on a light background (for printed or projected light slides)
    /// instead of a dark one.
    pub export_light: bool,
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
            export_dir: crate::exports::default_dir(),
            export_light: false,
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
    /// The half-width σ of the estimate chart's ±2σ band at `row`: for random points the
    /// standard error of a run (iid samples); for jittered and Sobol' points, whose
    /// samples are not independent so that the iid formula overstates the error, the
    /// spread of the runs about the exact value (the row's RMSE over runs); none for a
    /// quadrature rule's grid.
    #[must_use]
    pub fn band(&self, row: &Row) -> f64 {
        match self.points {
            "random" => row.std_error,
            "grid" => 0.0,
            _ => row.rmse,
        }
    }

    /// `estimator · points` with the CLI's ids (messages, exports).
    #[must_use]
    pub fn label(&self) -> String {
        format!("{} · {}", self.spec.estimator.name(), self.points)
    }

    /// `estimator · points` as the interface writes them ([`crate::i18n::method_name`],
    /// [`crate::i18n::points_name`]; quadrature rules run on their own grid).
    #[must_use]
    pub fn title(&self, lang: crate::i18n::Lang) -> String {
        format!(
            "{} · {}",
            crate::i18n::method_name(self.spec.estimator, lang),
            self.points_title(lang)
        )
    }

    /// The point set as the interface writes it (the grid for a quadrature rule).
    #[must_use]
    pub fn points_title(&self, lang: crate::i18n::Lang) -> &'static str {
        if self.spec.estimator.is_quadrature() {
            lang.tr("сетка", "grid")
        } else {
            crate::i18n::points_name(self.spec.points, lang)
        }
    }

    /// The table's figures from the rows so far and how they were measured
    /// ([`figures_of`]: the RMSE over runs for jittered and Sobol' points, "exact" for a
    /// zero-variance estimator).
    #[must_use]
    pub fn figures(&self, reference: f64) -> Option<(CompareRow, ErrorBasis)> {
        let points = (!self.spec.estimator.is_quadrature()).then_some(self.spec.points);
        figures_of(
            self.spec.estimator,
            points,
            &self.rows,
            reference,
            self.spec.runs,
        )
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
    /// The estimators that apply to the scene, in the core's order.
    applicable: Vec<EstimatorKind>,
    /// Threads (desktop) or time slices (web, tests).
    pub mode: Mode,
    race: Option<Race>,
    autostart: bool,
    printed: bool,
    csv: Option<String>,
    chart_rect: Option<egui::Rect>,
    speed_rect: Option<egui::Rect>,
    legend_rect: Option<egui::Rect>,
    message: Arc<Mutex<Option<String>>>,
    frame_secs: Vec<f64>,
    last_frame: Option<web_time::Instant>,
    pixels_per_point: f32,
}

impl Default for EstimatorRace {
    fn default() -> Self {
        let config = RaceConfig::default();
        let scene = Scene::from_toml_str(&config.scene_toml);
        let applicable = scene.as_ref().map(applicable).unwrap_or_default();
        let reference = scene
            .as_ref()
            .map_err(Clone::clone)
            .and_then(study::reference);
        Self {
            config,
            scene,
            applicable,
            studies: Vec::new(),
            reference,
            mode: Mode::native_default(),
            race: None,
            autostart: false,
            printed: false,
            csv: None,
            chart_rect: None,
            speed_rect: None,
            legend_rect: None,
            message: Arc::new(Mutex::new(None)),
            frame_secs: Vec::new(),
            last_frame: None,
            pixels_per_point: 1.0,
        }
    }
}

/// The estimators that apply to `scene`, in the core's order, each once.
fn applicable(scene: &Scene) -> Vec<EstimatorKind> {
    let mut v: Vec<EstimatorKind> = Vec::new();
    for (k, _) in study::applicable(scene) {
        if !v.contains(&k) {
            v.push(k);
        }
    }
    v
}

impl EstimatorRace {
    /// Sets the scene from TOML text (a preset), keeping the current one on error.
    ///
    /// # Errors
    /// The core's parse error.
    pub fn set_scene_toml(&mut self, name: &str, text: &str) -> steradian::Result<()> {
        let scene = Scene::from_toml_str(text)?;
        // A new scene makes the last race's rows meaningless (their reference is gone).
        self.stop();
        self.race = None;
        self.studies.clear();
        self.reference = study::reference(&scene);
        self.applicable = applicable(&scene);
        self.scene = Ok(scene);
        text.clone_into(&mut self.config.scene_toml);
        name.clone_into(&mut self.config.preset);
        Ok(())
    }

    /// The estimators that apply to the scene, in the core's order (computed once per
    /// scene: building them is not free, and the charts ask for every study's colour).
    #[must_use]
    pub fn applicable_estimators(&self) -> &[EstimatorKind] {
        &self.applicable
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
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "estimator_race",
    title: Tr::new("Гонка оценщиков", "Estimator race"),
    figure: Tr::new(
        "Сходимость и цена оценщиков облучённости",
        "Convergence and cost of irradiance estimators",
    ),
    formula: "E ≈ (1/N) Σ L cosθ / p(ω);   RMSE ∝ N^(−1/2) … N^(−1)",
    text: Tr::new(
        "Несколько оценщиков Монте-Карло с разными наборами точек считают одну и ту же \
             облучённость, N растёт вчетверо от уровня к уровню. Слева — оценка с полосой ±2σ (для случайных точек — ст. ошибка прогона, для \
             стратифицированных и Соболя — разброс прогонов) и точное значение, справа — ошибка в логарифмическом масштабе с наклоном, ниже — ошибка \
             против времени счёта: выигрывает тот, чья кривая ниже и левее.",
        "Several Monte Carlo estimators with different point sets estimate the same \
             irradiance as N grows fourfold per level. Left: the estimate with its ±2σ band (for random points a run's standard \
             error, for jittered and Sobol' points the spread over runs) and the exact value; right: the error on log-log axes with its slope; below: the error \
             against compute time — the curve lowest and leftmost wins.",
    ),
    steps: &[
        Tr::new("Оценка против N", "Estimate against N"),
        Tr::new("Ошибка против N (log-log)", "Error against N (log-log)"),
        Tr::new("Скорость против точности", "Speed against accuracy"),
        Tr::new("Таблица сравнения", "Comparison table"),
    ],
};

impl Lesson for EstimatorRace {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    fn tick(&mut self, ctx: &egui::Context, _cx: Cx) {
        let t_start = web_time::Instant::now();
        self.pixels_per_point = ctx.pixels_per_point();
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
                ctx.request_repaint_after(web_time::Duration::from_millis(50));
            } else {
                // Time slices: the work is done in the frames, so keep them coming.
                ctx.request_repaint();
            }
        }
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        let gap = ui.spacing().item_spacing;
        // One legend for the three charts, above them (never over a curve).
        let legend = self.legend(ui, lang);
        self.legend_rect = Some(legend);
        // At a large UI scale the central panel can be narrower than the gaps.
        let full = ui
            .available_size()
            .max(egui::Vec2::splat(2.0 * gap.x.max(gap.y)));
        let (top_h, speed_h) = match cx.step {
            0 | 1 => (full.y, 0.0),
            2 => (full.y * 0.45, full.y * 0.55 - gap.y),
            _ => (full.y * 0.32, full.y * 0.36),
        };
        let mut rect = legend;
        let mut charts = Vec::new();
        ui.horizontal(|ui| {
            let w = if cx.step == 0 {
                full.x
            } else {
                (full.x - gap.x) / 2.0
            };
            charts.push(self.estimate_chart(ui, lang, egui::vec2(w, top_h)));
            if cx.step >= 1 {
                charts.push(self.error_chart(ui, lang, egui::vec2(w, top_h)));
            }
        });
        self.speed_rect = None;
        if cx.step >= 2 {
            let r = self.speed_chart(ui, lang, egui::vec2(full.x, (speed_h - gap.y).max(0.0)));
            charts.push(r);
            self.speed_rect = Some(r);
        }
        for c in charts {
            rect = rect.union(c);
            super::common::note_legend(ui.ctx(), legend, c);
        }
        self.chart_rect = Some(rect);
        if cx.step >= 3 {
            self.table(ui, lang);
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        let running = self.is_running();
        // The run row first, so that Start is on screen at any scale.
        let n = self.selected().len();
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
            ui.label(format!(
                "{n} {}",
                lang.tr(
                    "исследований (оценщик × точки)",
                    "studies (estimator × points)"
                )
            ));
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
        ui.add_enabled_ui(!running, |ui| self.config_controls(ui, lang));
        ui.separator();
        self.export_controls(ui, lang);
    }

    fn charts(&self, lang: crate::i18n::Lang, _step: usize) -> Vec<crate::svg::Chart> {
        if self.studies.iter().all(|s| s.rows.is_empty()) {
            return Vec::new();
        }
        self.svg_charts(lang)
    }

    fn saved(&mut self) -> Option<&mut dyn Saved> {
        Some(&mut self.config)
    }
    fn saved_ref(&self) -> Option<&dyn Saved> {
        Some(&self.config)
    }
    fn loaded(&mut self) -> Result<(), String> {
        let text = self.config.scene_toml.clone();
        let name = self.config.preset.clone();
        self.set_scene_toml(&name, &text)
            .map_err(|e| format!("lesson/estimator_race: saved scene unreadable: {e}"))
    }
    fn apply_scene(&mut self, name: &str, scene: &Scene) -> bool {
        if self.is_running() || study::applicable(scene).is_empty() {
            return false;
        }
        self.set_scene_toml(name, &scene.to_toml_string()).is_ok()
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
    /// Entering the race starts it (without `--run`'s summary line).
    fn auto_run(&mut self, ctx: &egui::Context) {
        self.start(ctx);
    }
    /// The first step shows the race's estimates.
    fn run_from_step(&self) -> Option<usize> {
        Some(0)
    }
    fn has_run(&self) -> bool {
        self.race.is_some() || !self.studies.is_empty()
    }
    fn run_progress(&self) -> Option<f64> {
        self.race.as_ref().map(Race::progress)
    }
}
