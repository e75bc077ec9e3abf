//! Lesson 10 — where methods fail: a gallery of nine cases, each one click, each showing
//! the method that fails next to the one that does not, with one sentence why. The
//! cases, their words and their jobs are in this folder (`cases`, `series`, `job`);
//! every curve point is the core's, computed a bounded number of samples per frame with
//! the progress shown.

use eframe::egui::{self, Color32};
use egui_plot::{Line, Plot, PlotPoints};
use serde::{Deserialize, Serialize};

mod cases;
mod export;
mod job;
mod series;
mod tests;

pub use cases::{
    Case, RUNS, SEED, case_axes, case_reference_name, case_title, case_why, case_x_symbol,
};
pub use job::CaseJob;
pub use series::{Series, SeriesId};

use super::common::{Key, Mark, linear_label, pow10_label, with_legend};
use super::{Cx, Lesson, LessonInfo, Saved};
use crate::format::{self, readout};
use crate::i18n::{Lang, Tr};

/// Work per frame: samples (or quadrature nodes, or curve points) of the selected case.
/// In samples, not time, so that every run draws the same frames. About 1.5 ms in a
/// release build; a debug build, whose core is unoptimised, takes a quarter of it.
pub const BUDGET_PER_FRAME: u64 = if cfg!(debug_assertions) { 2048 } else { 8192 };

/// The gallery's state: the selected case (saved) and its running job (not saved).
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct Failures {
    /// The selected case, by its name ([`Case::name`]).
    pub selected: String,
    #[serde(skip)]
    job: Option<steradian::Result<CaseJob>>,
    #[serde(skip)]
    pole: Option<steradian::Result<[Vec<[f64; 2]>; 2]>>,
    /// Folder of the SVG export.
    pub export_dir: String,
    /// The SVG on a light background instead of a dark one.
    pub export_light: bool,
    /// The last export's message.
    #[serde(skip)]
    message: Option<String>,
}

impl Default for Failures {
    fn default() -> Self {
        Self {
            selected: Case::CloseLight.name().to_owned(),
            job: None,
            pole: None,
            export_dir: crate::exports::default_dir(),
            export_light: false,
            message: None,
        }
    }
}

impl std::fmt::Debug for Failures {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Failures")
            .field("selected", &self.selected)
            .finish_non_exhaustive()
    }
}

/// The readout name of a series' last point, saying what the number is: "relative RMSE
/// of area at N = 4096" ("отн. RMSE: по площади при N = 4096"); where the series' label
/// names its quantity itself (case (e): the exact ω, the small-patch form's error) the
/// label alone. N as an integer.
#[must_use]
pub fn series_readout_name(case: Case, s: &Series, x: f64, lang: Lang) -> String {
    let xs = if x.fract() == 0.0 && x.abs() < 1e7 {
        format!("{x:.0}")
    } else {
        format::number(x)
    };
    let label = s.id.label(lang);
    let at = format!("{} = {xs}", case_x_symbol(case));
    let quantity = match case {
        Case::SmallPatch => None,
        Case::Grazing => Some("E"),
        Case::F32Distance => Some(lang.tr("|отн. ошибка|", "|relative error|")),
        _ => Some(lang.tr("отн. RMSE", "relative RMSE")),
    };
    match (quantity, lang) {
        (None, Lang::Ru) => format!("{label} при {at}"),
        (None, Lang::En) => format!("{label} at {at}"),
        (Some(q), Lang::Ru) => format!("{q}: {label} при {at}"),
        (Some(q), Lang::En) => format!("{q} of {label} at {at}"),
    }
}

/// The number of points in each panel of the pole picture of case (d).
pub const POLE_POINTS: u64 = 1500;

impl Failures {
    /// The selected case.
    #[must_use]
    pub fn case(&self) -> Case {
        Case::ALL
            .into_iter()
            .find(|c| c.name() == self.selected)
            .unwrap_or(Case::CloseLight)
    }

    /// Selects `case` and starts its computation (from the beginning).
    pub fn select(&mut self, case: Case) {
        case.name().clone_into(&mut self.selected);
        self.job = Some(CaseJob::new(case));
    }

    /// The running or finished job, if a case was started.
    #[must_use]
    pub fn job(&self) -> Option<&steradian::Result<CaseJob>> {
        self.job.as_ref()
    }

    /// True when the selected case was started and all its curves are complete.
    #[must_use]
    pub fn is_done(&self) -> bool {
        matches!(&self.job, Some(Ok(j)) if j.is_done())
    }

    /// Advances the job by one frame's budget; true while work remains.
    fn advance(&mut self) -> bool {
        if let Some(Ok(job)) = &mut self.job
            && !job.is_done()
        {
            if let Err(e) = job.step(BUDGET_PER_FRAME) {
                self.job = Some(Err(e));
                return false;
            }
            return !job.is_done();
        }
        false
    }

    /// The pole picture of case (d): the top views of uniform (θ, φ) and of uniform
    /// hemisphere directions, from the core.
    fn pole_picture(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lw = crate::lessons::common::plot_width(ui);
        let pts = self
            .pole
            .get_or_insert_with(|| steradian::estimate::gallery::pole_points(POLE_POINTS, SEED))
            .as_ref();
        let Ok([tp, uh]) = pts else {
            return;
        };
        let circle: Vec<[f64; 2]> = (0..=128)
            .map(|k| {
                let a = std::f64::consts::TAU * f64::from(k) / 128.0;
                [a.cos(), a.sin()]
            })
            .collect();
        let panel = |ui: &mut egui::Ui, id: &str, name: &str, v: &[[f64; 2]], c: Color32| {
            with_legend(ui, &[Key::new(name, c, Mark::Point)], |ui| {
                Plot::new(id)
                    .data_aspect(1.0)
                    .show_axes(false)
                    .show_grid(false)
                    .allow_drag(false)
                    .allow_zoom(false)
                    .allow_scroll(false)
                    .show(ui, |p| {
                        p.line(
                            Line::new("", PlotPoints::from(circle.clone()))
                                .width(lw)
                                .color(Color32::GRAY),
                        );
                        p.points(
                            egui_plot::Points::new(name, v.to_vec())
                                .radius(1.2)
                                .color(c),
                        );
                    })
                    .response
                    .rect
            });
        };
        let w = ui.available_width();
        let h = ui.available_height();
        // Side by side, each panel's title above its plot.
        let top_down = egui::Layout::top_down(egui::Align::Min);
        ui.horizontal(|ui| {
            ui.allocate_ui_with_layout(egui::vec2((0.5 * w - 4.0).max(0.0), h), top_down, |ui| {
                panel(
                    ui,
                    "pole_theta_phi",
                    cx.lang.tr("равномерные θ, φ", "uniform θ, φ"),
                    tp,
                    Color32::from_rgb(255, 110, 60),
                );
            });
            if cx.step >= 1 {
                ui.allocate_ui_with_layout(
                    egui::vec2((0.5 * w - 4.0).max(0.0), h),
                    top_down,
                    |ui| {
                        panel(
                            ui,
                            "pole_hemisphere",
                            cx.lang
                                .tr("равномерно по полусфере", "uniform on the hemisphere"),
                            uh,
                            Color32::from_rgb(90, 200, 120),
                        );
                    },
                );
            }
        });
    }

    fn plot(&self, ui: &mut egui::Ui, cx: Cx) {
        let lw = crate::lessons::common::plot_width(ui);
        let case = self.case();
        let (log_x, log_y) = case.log_axes();
        let (xl, yl) = case_axes(case, cx.lang);
        let mut plot = Plot::new(("failures_plot", case.name()));
        if !log_x {
            // Linear x from −0.7 to 0.7: let the 0.1 marks carry labels.
            plot = plot.custom_x_axes(vec![
                egui_plot::AxisHints::new_x().label_spacing(30.0..=40.0),
            ]);
        }
        let mut plot = plot.x_axis_label(xl).y_axis_label(yl).allow_scroll(false);
        plot = if log_x {
            plot.x_axis_formatter(pow10_label)
        } else {
            plot.x_axis_formatter(linear_label)
        };
        if log_y {
            plot = plot.y_axis_formatter(pow10_label);
        }
        let shown = self.shown(cx.step);
        if log_y {
            // Whole decades around the curves, so that a flat curve (case (g)'s constant
            // bias) reads as flat against labelled 10ⁿ ticks instead of being zoomed into
            // a zig-zag between two unlabelled values.
            let ys = shown.iter().flat_map(|(s, _)| {
                s.points
                    .iter()
                    .filter(|q| (!log_x || q[0] > 0.0) && q[1] > 0.0)
                    .map(|q| q[1].log10())
            });
            if let Some((lo, hi)) = crate::svg::decades(ys) {
                plot = plot.include_y(lo).include_y(hi);
            }
        }
        let keys: Vec<Key> = shown
            .iter()
            .map(|(s, c)| Key::new(s.id.label(cx.lang), *c, Mark::Line))
            .collect();
        with_legend(ui, &keys, |ui| {
            plot.show(ui, |p| {
                for (s, colour) in &shown {
                    let pts = export::plotted(&s.points, (log_x, log_y));
                    p.line(
                        Line::new(s.id.label(cx.lang), PlotPoints::from(pts))
                            .color(*colour)
                            .width(lw * 4.0 / 3.0),
                    );
                }
            })
            .response
            .rect
        });
    }
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "failures",
    title: Tr::new("Где методы ломаются", "Where methods fail"),
    figure: Tr::new(
        "Галерея: девять случаев, у каждого — метод, который ломается, и метод, который нет",
        "Gallery: nine cases, each with a method that fails and one that does not",
    ),
    formula: "E = ∫_Ω L cosθ dω",
    text: Tr::new(
        "Выберите случай: кривая ломающегося метода — оранжевая, надёжного — зелёная. \
             Все кривые считает ядро; долгий расчёт не останавливает окно, и его \
             ход показан.",
        "Pick a case: the failing method's curve is orange, the robust one's green. \
             The core computes every curve; a long computation never stops the picture, \
             and its progress is shown.",
    ),
    steps: &[
        Tr::new("Метод, который ломается", "The method that fails"),
        Tr::new(
            "Метод, который не ломается",
            "The method that does not fail",
        ),
        Tr::new("Почему", "Why"),
    ],
};

impl Lesson for Failures {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    fn tick(&mut self, ctx: &egui::Context, _cx: Cx) {
        if self.advance() {
            ctx.request_repaint();
        }
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let case = self.case();
        ui.heading(case_title(case, cx.lang));
        match &self.job {
            None => {
                ui.label(cx.lang.tr(
                    "Нажмите на случай в списке справа, чтобы рассчитать его кривые.",
                    "Click a case in the list on the right to compute its curves.",
                ));
            }
            Some(Err(e)) => {
                ui.colored_label(ui.visuals().error_fg_color, e.to_string());
            }
            Some(Ok(j)) if !j.is_done() => {
                ui.add(egui::ProgressBar::new(j.progress() as f32).show_percentage());
            }
            Some(Ok(_)) => {}
        }
        if cx.step >= 2 {
            ui.label(egui::RichText::new(case_why(case, cx.lang)).strong());
        }
        if case == Case::Pole && self.job.is_some() {
            let h = ui.available_height();
            let w = ui.available_width();
            ui.allocate_ui(egui::vec2(w, 0.6 * h), |ui| self.plot(ui, cx));
            ui.label(cx.lang.tr(
                "Вид сверху (точка на радиусе sinθ): равномерные θ, φ сгущаются у полюса.",
                "Top view (a point at radius sinθ): uniform θ, φ crowd the pole.",
            ));
            self.pole_picture(ui, cx);
        } else {
            self.plot(ui, cx);
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        let current = self.case();
        for case in Case::ALL {
            if ui
                .selectable_label(
                    case == current && self.job.is_some(),
                    case_title(case, lang),
                )
                .clicked()
            {
                self.select(case);
            }
        }
        if ui
            .button(lang.tr("Рассчитать заново", "Compute again"))
            .clicked()
        {
            self.select(current);
        }
        ui.separator();
        match &self.job {
            Some(Ok(job)) => {
                // How far the computation is, in words (the view shows the bar).
                ui.label(if job.is_done() {
                    lang.tr("кривые рассчитаны", "curves computed").to_owned()
                } else {
                    format!(
                        "{}: {:.0} %",
                        lang.tr("расчёт кривых", "computing the curves"),
                        100.0 * job.progress()
                    )
                });
                if job.reference() != 0.0 {
                    readout(
                        ui,
                        case_reference_name(current, lang),
                        &Ok(job.reference()),
                        "",
                    );
                }
                if let Some(omega) = job.solid_angle() {
                    readout(
                        ui,
                        lang.tr("Ω источника", "Ω of the light"),
                        &Ok(omega),
                        "sr",
                    );
                }
                if current == Case::TinyFarLight
                    && let Some(p) = job.hemisphere_hit_probability()
                {
                    readout(
                        ui,
                        lang.tr("вероятность попадания Ω/2π", "hit probability Ω/2π"),
                        &Ok(p),
                        "",
                    );
                }
                for s in job.series() {
                    if let Some(&[x, y]) = s.points.last() {
                        readout(ui, &series_readout_name(current, s, x, lang), &Ok(y), "");
                    }
                }
            }
            Some(Err(e)) => {
                ui.colored_label(ui.visuals().error_fg_color, e.to_string());
            }
            None => {}
        }
        ui.separator();
        self.export_controls(ui, lang, cx.step);
    }

    fn saved(&mut self) -> Option<&mut dyn Saved> {
        Some(self)
    }
    fn saved_ref(&self) -> Option<&dyn Saved> {
        Some(self)
    }
    /// Computes the selected case from the beginning, as clicking it does.
    fn start_run(&mut self, ctx: &egui::Context) -> bool {
        self.select(self.case());
        ctx.request_repaint();
        true
    }
    /// Step 1 shows the selected case (a at first).
    fn run_from_step(&self) -> Option<usize> {
        Some(0)
    }
    fn has_run(&self) -> bool {
        self.job.is_some()
    }
    fn charts(&self, lang: Lang, step: usize) -> Vec<crate::svg::Chart> {
        let c = self.svg_chart(lang, step);
        if c.series.iter().all(|s| s.points.is_empty()) {
            Vec::new()
        } else {
            vec![c]
        }
    }
}
