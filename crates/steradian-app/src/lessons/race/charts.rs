//! The race's charts: the estimate with its ±2σ band, RMSE against N with the N^-1/2 and
//! N^-1 guides, RMSE against compute time, and the comparison table; one colour per
//! estimator and one line style per point set.

use eframe::egui::{self, Color32};
use egui_plot::{FilledArea, HLine, Line, LineStyle, Plot, PlotPoints};
use steradian::estimate::figures::ErrorBasis;
use steradian::estimate::study;

use super::EstimatorRace;
use crate::format::number;
use crate::i18n::Lang;
use crate::lessons::common::{Key, Mark, legend, log_points, pow10_label};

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

fn mark_of(points: &str) -> Mark {
    match points {
        "jittered" => Mark::Dashed,
        "sobol" => Mark::Dotted,
        _ => Mark::Line,
    }
}

/// A chart of the race: `size` points, no scroll zoom; its legend is drawn above the
/// charts ([`EstimatorRace::legend`]).
fn chart(id: &'static str, size: egui::Vec2) -> Plot<'static> {
    Plot::new(id)
        .width(size.x)
        .height(size.y)
        .allow_scroll(false)
}

impl EstimatorRace {
    /// The colour of study `i`: its estimator's place among the scene's applicable ones.
    fn color(&self, i: usize) -> Color32 {
        let k = self.studies[i].spec.estimator;
        let idx = self.applicable.iter().position(|x| *x == k).unwrap_or(i);
        COLORS[idx % COLORS.len()]
    }

    /// The charts' legend: one key per study (its estimator's colour, its point set's
    /// line style), then the guides; drawn above the charts.
    pub(super) fn legend(&self, ui: &mut egui::Ui, lang: Lang) -> egui::Rect {
        let mut keys: Vec<Key> = self
            .studies
            .iter()
            .enumerate()
            .map(|(i, s)| Key::new(s.title(lang), self.color(i), mark_of(s.points)))
            .collect();
        keys.push(Key::new("N⁻⁰·⁵, N⁻¹", Color32::GRAY, Mark::Dashed));
        legend(ui, &keys)
    }

    pub(super) fn estimate_chart(
        &self,
        ui: &mut egui::Ui,
        lang: Lang,
        size: egui::Vec2,
    ) -> egui::Rect {
        let lw = crate::lessons::common::plot_width(ui);
        let reference = self.reference.as_ref().ok().copied();
        ui.scope(|ui| {
            chart("race_estimate", size)
                .x_axis_label("N")
                .y_axis_label(lang.tr("оценка E, Вт/м²", "estimate E, W/m²"))
                .x_axis_formatter(pow10_label)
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
                            s.rows.iter().map(|r| r.mean - 2.0 * s.band(r)).collect();
                        let hi: Vec<f64> =
                            s.rows.iter().map(|r| r.mean + 2.0 * s.band(r)).collect();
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
                            Line::new(s.title(lang), PlotPoints::from(pts))
                                .width(lw)
                                .color(c)
                                .style(style_of(s.points)),
                        );
                    }
                });
        })
        .response
        .rect
    }

    pub(super) fn error_chart(
        &self,
        ui: &mut egui::Ui,
        lang: Lang,
        size: egui::Vec2,
    ) -> egui::Rect {
        let lw = crate::lessons::common::plot_width(ui);
        let guide_from = self
            .studies
            .iter()
            .find_map(|s| s.rows.iter().find(|r| r.rmse > 0.0))
            .map(|r| [(r.samples as f64).log10(), r.rmse.log10()]);
        let x_end = (self.config.samples.max(2) as f64).log10();
        ui.scope(|ui| {
            chart("race_error", size)
                .x_axis_label("N")
                .y_axis_label("RMSE")
                .x_axis_formatter(pow10_label)
                .y_axis_formatter(pow10_label)
                .show(ui, |plot| {
                    if let Some([x0, y0]) = guide_from {
                        for (name, k, style) in [
                            ("N⁻⁰·⁵", 0.5, LineStyle::dashed_loose()),
                            ("N⁻¹", 1.0, LineStyle::dotted_loose()),
                        ] {
                            plot.line(
                                Line::new(
                                    name,
                                    PlotPoints::from(vec![
                                        [x0, y0],
                                        [x_end, y0 - k * (x_end - x0)],
                                    ]),
                                )
                                .width(lw)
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
                            Line::new(format!("{}{slope}", s.title(lang)), PlotPoints::from(pts))
                                .width(lw)
                                .color(self.color(i))
                                .style(style_of(s.points)),
                        );
                    }
                });
        })
        .response
        .rect
    }

    pub(super) fn speed_chart(
        &self,
        ui: &mut egui::Ui,
        lang: Lang,
        size: egui::Vec2,
    ) -> egui::Rect {
        let lw = crate::lessons::common::plot_width(ui);
        ui.scope(|ui| {
            chart("race_speed", size)
                .x_axis_label(lang.tr("время счёта, с", "compute time, s"))
                .y_axis_label("RMSE")
                .x_axis_formatter(pow10_label)
                .y_axis_formatter(pow10_label)
                .show(ui, |plot| {
                    for (i, s) in self.studies.iter().enumerate() {
                        let t = study::cumulative_seconds(&s.rows);
                        let pts = log_points(t.into_iter().zip(s.rows.iter().map(|r| r.rmse)));
                        plot.line(
                            Line::new(s.title(lang), PlotPoints::from(pts))
                                .width(lw)
                                .color(self.color(i))
                                .style(style_of(s.points)),
                        );
                    }
                });
        })
        .response
        .rect
    }

    /// The error charts as data for an SVG export (`crate::svg`): RMSE against N with
    /// the N^-1/2 guide, and RMSE against compute time; one series per study, in its
    /// colour and its point set's dash.
    pub(super) fn svg_charts(&self, lang: Lang) -> Vec<crate::svg::Chart> {
        use crate::svg::{Chart, Dash, Series};
        let dash = |points: &str| match points {
            "jittered" => Dash::Dashed,
            "sobol" => Dash::Dotted,
            _ => Dash::Solid,
        };
        let series = |time: bool| -> Vec<Series> {
            self.studies
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let xs: Vec<f64> = if time {
                        study::cumulative_seconds(&s.rows)
                    } else {
                        s.rows.iter().map(|r| r.samples as f64).collect()
                    };
                    let slope = match (time, s.slope) {
                        (false, Some(k)) => format!(" ({} {k:.2})", lang.tr("наклон", "slope")),
                        _ => String::new(),
                    };
                    Series {
                        name: format!("{}{slope}", s.title(lang)),
                        color: self.color(i),
                        dash: dash(s.points),
                        points: log_points(xs.into_iter().zip(s.rows.iter().map(|r| r.rmse))),
                    }
                })
                .collect()
        };
        let mut by_n = series(false);
        let guide = self
            .studies
            .iter()
            .find_map(|s| s.rows.iter().find(|r| r.rmse > 0.0))
            .map(|r| [(r.samples as f64).log10(), r.rmse.log10()]);
        if let Some([x0, y0]) = guide {
            let x1 = (self.config.samples.max(2) as f64).log10();
            by_n.push(Series {
                name: "N⁻⁰·⁵".into(),
                color: Color32::GRAY,
                dash: Dash::Dashed,
                points: vec![[x0, y0], [x1, y0 - 0.5 * (x1 - x0)]],
            });
        }
        vec![
            Chart {
                title: lang.tr("RMSE против N", "RMSE against N").into(),
                x_label: "N".into(),
                y_label: "RMSE".into(),
                series: by_n,
                linear_x: false,
                linear_y: false,
            },
            Chart {
                title: lang
                    .tr("RMSE против времени счёта", "RMSE against compute time")
                    .into(),
                x_label: lang.tr("время счёта, с", "compute time, s").into(),
                y_label: "RMSE".into(),
                series: series(true),
                linear_x: false,
                linear_y: false,
            },
        ]
    }

    pub(super) fn table(&self, ui: &mut egui::Ui, lang: Lang) {
        let reference = self.reference.as_ref().copied().unwrap_or(f64::NAN);
        egui::ScrollArea::both()
            .id_salt("race_table")
            .scroll_bar_visibility(egui::scroll_area::ScrollBarVisibility::AlwaysVisible)
            .show(ui, |ui| {
                egui::Grid::new("race_table_grid")
                    .striped(true)
                    .num_columns(11)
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
                            lang.tr("ошибка по", "error from"),
                        ] {
                            ui.label(egui::RichText::new(h).strong());
                        }
                        ui.end_row();
                        for s in &self.studies {
                            ui.label(crate::i18n::method_name(s.spec.estimator, lang))
                                .on_hover_text(s.spec.estimator.name());
                            ui.label(s.points_title(lang)).on_hover_text(s.points);
                            match (s.figures(reference), s.rows.last()) {
                                (Some((f, basis)), Some(last)) => {
                                    ui.label(last.samples.to_string());
                                    let mono = |ui: &mut egui::Ui, t: String| {
                                        ui.label(egui::RichText::new(t).monospace());
                                    };
                                    for v in [f.mean, last.std_error, f.rmse] {
                                        mono(ui, number(v));
                                    }
                                    if basis == ErrorBasis::Exact {
                                        let exact = lang.tr("точно", "exact").to_owned();
                                        mono(ui, "0".into());
                                        mono(ui, number(f.ns_per_sample));
                                        mono(ui, exact.clone());
                                        mono(ui, exact);
                                    } else {
                                        for v in
                                            [f.variance_per_sample, f.ns_per_sample, f.efficiency]
                                        {
                                            mono(ui, number(v));
                                        }
                                        mono(
                                            ui,
                                            f.ms_to_rel_1e3.map_or_else(
                                                || lang.tr("никогда", "never").to_owned(),
                                                number,
                                            ),
                                        );
                                    }
                                    ui.label(basis_name(basis, lang));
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
}

/// How a row's error was measured, for the table's last column.
fn basis_name(basis: ErrorBasis, lang: Lang) -> &'static str {
    match basis {
        ErrorBasis::Iid => lang.tr("ст. ошибке (н.о.р.)", "std. error (iid)"),
        ErrorBasis::RunSpread => lang.tr("RMSE по прогонам", "RMSE over runs"),
        ErrorBasis::Rule => lang.tr("ошибке правила", "the rule's error"),
        ErrorBasis::Exact => lang.tr("нулевая дисперсия", "zero variance"),
    }
}
