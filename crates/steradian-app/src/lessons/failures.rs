//! Lesson 10 — where methods fail: a gallery of eight cases, each one click, each showing
//! the method that fails next to the one that does not, with one sentence why. The
//! curves are the core's (`steradian::estimate::gallery::CaseJob`), computed a bounded
//! number of samples per frame with the progress shown.

use std::any::Any;

use eframe::egui::{self, Color32};
use egui_plot::{GridMark, Legend, Line, Plot, PlotPoints};
use serde::{Deserialize, Serialize};
use steradian::estimate::gallery::{Case, CaseJob, Series};

use super::{Cx, Lesson};
use crate::format::{self, readout};
use crate::i18n::Lang;

/// Work per frame: samples (or quadrature nodes, or curve points) of the selected case.
/// In samples, not time, so that every run draws the same frames. About 1.5 ms in a
/// release build; a debug build, whose core is unoptimised, takes a quarter of it.
pub const BUDGET_PER_FRAME: u64 = if cfg!(debug_assertions) { 2048 } else { 8192 };

/// The gallery's state: the selected case (saved) and its running job (not saved).
#[derive(Serialize, Deserialize)]
#[serde(default)]
pub struct Failures {
    /// The selected case, by its core name.
    pub selected: String,
    #[serde(skip)]
    job: Option<steradian::Result<CaseJob>>,
    #[serde(skip)]
    pole: Option<steradian::Result<[Vec<[f64; 2]>; 2]>>,
}

impl Default for Failures {
    fn default() -> Self {
        Self {
            selected: Case::CloseLight.name().to_owned(),
            job: None,
            pole: None,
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

/// The list entry of a case.
#[must_use]
pub fn case_title(case: Case, lang: Lang) -> &'static str {
    match case {
        Case::CloseLight => lang.tr(
            "(а) Свет вплотную к приёмнику",
            "(a) Light close to the receiver",
        ),
        Case::TinyFarLight => lang.tr("(б) Маленький далёкий источник", "(b) A tiny far light"),
        Case::Grazing => lang.tr("(в) Источник у горизонта", "(c) A light at the horizon"),
        Case::Pole => lang.tr("(г) Полюс сетки (θ, φ)", "(d) The (θ, φ) pole"),
        Case::SmallPatch => lang.tr(
            "(д) Малая площадка вблизи",
            "(e) The small patch at close range",
        ),
        Case::F32Distance => lang.tr(
            "(е) Учебные формулы в f32 вдали",
            "(f) Textbook formulas in f32 far away",
        ),
        Case::SmallRectangleFallback => lang.tr(
            "(ж) Запасной путь pbrt-v4 для малых прямоугольников",
            "(g) pbrt-v4's small-rectangle fallback",
        ),
        Case::MidpointEdge => lang.tr(
            "(з) Средние точки на краю источника",
            "(h) Midpoint quadrature on a light's edge",
        ),
    }
}

/// One sentence on why the method fails and the other does not.
#[must_use]
pub fn case_why(case: Case, lang: Lang) -> &'static str {
    match case {
        Case::CloseLight => lang.tr(
            "Выборка по площади весит точку как cosθi cosθo/R²: у самого приёмника R стремится к 0, \
             и редкие точки прямо над ним дают огромные веса; выборка по телесному углу \
             распределяет направления равномерно и на R² не делит.",
            "Area sampling weighs a point by cosθi cosθo/R²: next to the receiver R tends to 0 and \
             the rare points right above it carry huge weights; solid-angle sampling \
             spreads directions evenly and never divides by R².",
        ),
        Case::TinyFarLight => lang.tr(
            "Случайное направление попадает в источник с вероятностью Ω/2π (здесь одна из \
             миллионов), и оценка долго равна нулю; выборка по телесному углу берёт \
             направления только внутри Ω.",
            "A random direction hits the light with probability Ω/2π (here one in \
             millions), so the estimate stays 0 for long; solid-angle sampling draws \
             directions inside Ω only.",
        ),
        Case::Grazing => lang.tr(
            "Формула Ламберта без отсечения считает часть под горизонтом с отрицательным \
             cosθ и вычитает её (а ниже горизонта берёт модуль); ядро сначала отсекает \
             многоугольник плоскостью приёмника.",
            "Lambert's formula unclipped counts the part below the horizon with a negative \
             cosθ and subtracts it (and below the horizon takes the absolute value); the \
             core clips the polygon at the receiver's plane first.",
        ),
        Case::Pole => lang.tr(
            "Равномерные θ и φ сгущаются у полюса; без якобиана sinθ все точки весят \
             одинаково, и оценка сходится к 2π L0 вместо π L0 (отн. ошибка 1), а с sinθ \
             в плотности — к верному значению.",
            "Uniform θ and φ crowd the pole; without the sinθ Jacobian every point weighs \
             the same and the estimate converges to 2π L0 instead of π L0 (relative error \
             1), with sinθ in the pdf to the right value.",
        ),
        Case::SmallPatch => lang.tr(
            "dA cosθ/r² растёт как 1/r² без предела, а точный телесный угол квадрата не \
             больше 2π: формула годится лишь при s, много меньшем r.",
            "dA cosθ/r² grows like 1/r² without bound while the square's exact solid angle \
             stays below 2π: the formula holds only for s much smaller than r.",
        ),
        Case::F32Distance => lang.tr(
            "1 − d/√(d²+R²) вычитает почти равные числа: в f32 разность обнуляется уже при \
             d ≈ 1e4 R, в f64 — при 1e8 R; форма 2πR²/(s(s+d)) ничего не вычитает и \
             точна при любом d.",
            "1 − d/√(d²+R²) subtracts nearly equal numbers: in f32 the difference is 0 from \
             d ≈ 1e4 R, in f64 from 1e8 R; the form 2πR²/(s(s+d)) subtracts nothing and \
             is accurate at any d.",
        ),
        Case::SmallRectangleFallback => lang.tr(
            "При Ω < 1e-3 ср pbrt-v4 берёт равномерные точки на площади, но плотность 1/Ω \
             по телесному углу: для узкой полоски под скользящим углом это смещение около \
             −64 %, и с ростом N оно не убывает.",
            "Below Ω = 1e-3 sr pbrt-v4 draws uniform points on the area but reports the \
             solid-angle pdf 1/Ω: for a thin strip seen edge-on that is a bias of about \
             −64 %, which does not fall as N grows.",
        ),
        Case::MidpointEdge => lang.tr(
            "Край источника пересекает ячейки сетки то так, то иначе: ошибка правила \
             средних точек скачет и не монотонна по N; стратифицированная выборка по \
             телесному углу сходится гладко.",
            "The light's edge cuts the grid's cells differently at every N: the midpoint \
             rule's error jumps and is not monotone in N; stratified solid-angle sampling \
             converges smoothly.",
        ),
    }
}

/// The axis labels of a case (x, y).
#[must_use]
pub fn case_axes(case: Case, lang: Lang) -> (&'static str, &'static str) {
    match case {
        Case::CloseLight
        | Case::TinyFarLight
        | Case::Pole
        | Case::SmallRectangleFallback
        | Case::MidpointEdge => ("N", lang.tr("отн. RMSE", "relative RMSE")),
        Case::Grazing => (
            lang.tr(
                "высота центра источника z",
                "height of the light's centre z",
            ),
            "E, W/m²",
        ),
        Case::SmallPatch => (
            lang.tr("расстояние r (s = 1)", "distance r (s = 1)"),
            lang.tr("ω, ср;  |отн. ошибка|", "ω, sr;  |relative error|"),
        ),
        Case::F32Distance => ("d/R", lang.tr("|отн. ошибка|", "|relative error|")),
    }
}

/// A series' name in the interface language (the core names it in English; estimator
/// names stay as the CLI spells them).
#[must_use]
pub fn series_label(s: &Series, lang: Lang) -> &'static str {
    match s.label {
        "Lambert, unclipped" => lang.tr("Ламберт без отсечения", "Lambert, unclipped"),
        "clipped at the horizon" => lang.tr("с отсечением по горизонту", "clipped at the horizon"),
        "exact ω" => lang.tr("точный ω", "exact ω"),
        "|relative error| of dA cosθ / r²" => lang.tr(
            "|отн. ошибка| dA cosθ / r²",
            "|relative error| of dA cosθ / r²",
        ),
        "pbrt-v4 fallback: area points, pdf 1/Ω" => lang.tr(
            "pbrt-v4: точки на площади, pdf 1/Ω",
            "pbrt-v4 fallback: area points, pdf 1/Ω",
        ),
        other => other,
    }
}

/// What the reference value of a case is.
#[must_use]
pub fn case_reference_name(case: Case, lang: Lang) -> &'static str {
    match case {
        Case::Grazing => lang.tr("точное E при z = 0", "exact E at z = 0"),
        Case::SmallPatch => lang.tr("точный ω при r = 1", "exact ω at r = 1"),
        Case::F32Distance => "",
        _ => lang.tr("точное E сцены", "the scene's exact E"),
    }
}

/// The symbol of a case's x axis in the readouts.
#[must_use]
pub fn case_x_symbol(case: Case) -> &'static str {
    match case {
        Case::Grazing => "z",
        Case::SmallPatch => "r",
        Case::F32Distance => "d/R",
        _ => "N",
    }
}

/// The readout name of a series' last point: `label (x = …)`, N as an integer.
#[must_use]
pub fn series_readout_name(case: Case, s: &Series, x: f64, lang: Lang) -> String {
    let xs = if x.fract() == 0.0 && x.abs() < 1e7 {
        format!("{x:.0}")
    } else {
        format::number(x)
    };
    format!("{} ({} = {xs})", series_label(s, lang), case_x_symbol(case))
}

/// The number of points in each panel of the pole picture of case (d).
pub const POLE_POINTS: u64 = 1500;

fn linear_label(mark: GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    if mark.step_size >= 0.099 {
        format!("{:.1}", mark.value)
    } else {
        String::new()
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
        let pts = self
            .pole
            .get_or_insert_with(|| {
                steradian::estimate::gallery::pole_points(
                    POLE_POINTS,
                    steradian::estimate::gallery::GALLERY_SEED,
                )
            })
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
            Plot::new(id)
                .data_aspect(1.0)
                .show_axes(false)
                .show_grid(false)
                .allow_drag(false)
                .allow_zoom(false)
                .allow_scroll(false)
                .legend(Legend::default())
                .show(ui, |p| {
                    p.line(Line::new("", PlotPoints::from(circle.clone())).color(Color32::GRAY));
                    p.points(
                        egui_plot::Points::new(name, v.to_vec())
                            .radius(1.2)
                            .color(c),
                    );
                });
        };
        let w = ui.available_width();
        let h = ui.available_height();
        ui.horizontal(|ui| {
            ui.allocate_ui(egui::vec2((0.5 * w - 4.0).max(0.0), h), |ui| {
                panel(
                    ui,
                    "pole_theta_phi",
                    cx.lang.tr("равномерные θ, φ", "uniform θ, φ"),
                    tp,
                    Color32::from_rgb(255, 110, 60),
                );
            });
            if cx.step >= 1 {
                ui.allocate_ui(egui::vec2((0.5 * w - 4.0).max(0.0), h), |ui| {
                    panel(
                        ui,
                        "pole_hemisphere",
                        cx.lang
                            .tr("равномерно по полусфере", "uniform on the hemisphere"),
                        uh,
                        Color32::from_rgb(90, 200, 120),
                    );
                });
            }
        });
    }

    fn plot(&self, ui: &mut egui::Ui, cx: Cx) {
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
        let mut plot = plot
            .legend(Legend::default())
            .x_axis_label(xl)
            .y_axis_label(yl)
            .allow_scroll(false);
        plot = if log_x {
            plot.x_axis_formatter(pow10_label)
        } else {
            plot.x_axis_formatter(linear_label)
        };
        if log_y {
            plot = plot.y_axis_formatter(pow10_label);
        }
        let series: &[Series] = match &self.job {
            Some(Ok(j)) => j.series(),
            _ => &[],
        };
        plot.show(ui, |p| {
            let mut bad = 0;
            for s in series {
                if !s.fails && cx.step == 0 {
                    continue;
                }
                let pts: Vec<[f64; 2]> = s
                    .points
                    .iter()
                    .filter(|q| (!log_x || q[0] > 0.0) && (!log_y || q[1] > 0.0))
                    .map(|q| {
                        [
                            if log_x { q[0].log10() } else { q[0] },
                            if log_y { q[1].log10() } else { q[1] },
                        ]
                    })
                    .collect();
                let colour = if s.fails {
                    bad += 1;
                    if bad == 1 {
                        Color32::from_rgb(255, 110, 60)
                    } else {
                        Color32::from_rgb(240, 190, 60)
                    }
                } else {
                    Color32::from_rgb(90, 200, 120)
                };
                p.line(
                    Line::new(series_label(s, cx.lang), PlotPoints::from(pts))
                        .color(colour)
                        .width(2.0),
                );
            }
        });
    }
}

impl Lesson for Failures {
    fn id(&self) -> &'static str {
        "failures"
    }
    fn title(&self, lang: Lang) -> &'static str {
        lang.tr("Где методы ломаются", "Where methods fail")
    }
    fn figure(&self, lang: Lang) -> &'static str {
        lang.tr(
            "Галерея: восемь случаев, у каждого — метод, который ломается, и метод, который нет",
            "Gallery: eight cases, each with a method that fails and one that does not",
        )
    }
    fn formula(&self) -> &'static str {
        "E = ∫Ω L cosθ dω"
    }
    fn text(&self, lang: Lang) -> &'static str {
        lang.tr(
            "Выберите случай: кривая ломающегося метода — оранжевая, надёжного — зелёная. \
             Все кривые считает ядро; тяжёлые расчёты идут по кадрам, с индикатором.",
            "Pick a case: the failing method's curve is orange, the robust one's green. \
             The core computes every curve; heavy work runs a slice per frame, with \
             progress shown.",
        )
    }
    fn steps(&self, lang: Lang) -> Vec<&'static str> {
        vec![
            lang.tr("Метод, который ломается", "The method that fails"),
            lang.tr(
                "Метод, который не ломается",
                "The method that does not fail",
            ),
            lang.tr("Почему", "Why"),
        ]
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        if self.advance() {
            ui.ctx().request_repaint();
        }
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
                readout(ui, lang.tr("готово", "done"), &Ok(job.progress()), "");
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
    }

    fn load(&mut self, storage: &dyn eframe::Storage) -> Result<(), String> {
        if let Some(s) = super::load_state::<Self>(storage, self.id())? {
            *self = s;
        }
        Ok(())
    }
    fn save(&self, storage: &mut dyn eframe::Storage) {
        super::save_state(storage, self.id(), self);
    }
    /// Computes the selected case from the beginning, as clicking it does.
    fn start_run(&mut self, ctx: &egui::Context) -> bool {
        self.select(self.case());
        ctx.request_repaint();
        true
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}
