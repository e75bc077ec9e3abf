//! The (θ, φ) lesson's charts: the grid's cells against θ, the sums with and without sinθ
//! against the grid size, and the |error| of three rules against N on log-log axes.

use eframe::egui::{self, Color32};
use egui_plot::{Line, Plot, PlotPoints, Points};
use steradian::estimate::quadrature::{self, ThetaPhiLevel};

use super::{Cache, ThetaPhi};
use crate::lessons::Cx;
use crate::lessons::common::{Key, Mark, pow10_label, with_legend};

impl ThetaPhi {
    pub(super) fn plot(ui: &mut egui::Ui, cache: &Cache, cx: Cx) {
        let Ok(levels) = &cache.levels else {
            return;
        };
        let here = cache
            .grid
            .as_ref()
            .ok()
            .filter(|g| g.error != 0.0)
            .map(|g| {
                [
                    ((g.n_theta * g.n_phi) as f64).log10(),
                    g.error.abs().log10(),
                ]
            });
        let w = ui.available_width();
        let h = ui.available_height();
        // Side by side, each chart with its legend above it (a child of a horizontal row
        // would otherwise lay the legend out beside the plot, squeezing it).
        let top_down = egui::Layout::top_down(egui::Align::Min);
        ui.horizontal(|ui| {
            ui.allocate_ui_with_layout(egui::vec2((0.55 * w - 4.0).max(0.0), h), top_down, |ui| {
                Self::error_plot(ui, levels, here, cx);
            });
            ui.allocate_ui_with_layout(egui::vec2((0.45 * w - 4.0).max(0.0), h), top_down, |ui| {
                Self::sum_plot(ui, cache, levels, cx);
            });
        });
    }

    /// The sums themselves against the number of cells, with π L₀ and the limit 2π L₀ of
    /// the sum without sinθ (both from the core).
    pub(super) fn sum_plot(ui: &mut egui::Ui, cache: &Cache, levels: &[ThetaPhiLevel], cx: Cx) {
        let lw = crate::lessons::common::plot_width(ui);
        let Ok(g) = &cache.grid else {
            return;
        };
        let l0 = cache.l0;
        let limit = quadrature::theta_phi_naive_limit(l0);
        let pts = |f: fn(&ThetaPhiLevel) -> f64| -> Vec<[f64; 2]> {
            levels
                .iter()
                .map(|l| [(l.cells as f64).log10(), f(l)])
                .collect()
        };
        let x_end = levels.last().map_or(1.0, |l| (l.cells as f64).log10());
        let (blue, orange) = (
            Color32::from_rgb(90, 180, 255),
            Color32::from_rgb(255, 110, 60),
        );
        let with_sin = cx.lang.tr("Σ с sinθ", "Σ with sinθ");
        let without = cx.lang.tr("Σ без sinθ", "Σ without sinθ");
        let mut keys = vec![
            Key::new("π L₀", Color32::GRAY, Mark::Dashed),
            Key::new(with_sin, blue, Mark::Line),
        ];
        if cx.step >= 3 {
            keys.insert(1, Key::new("2π L₀", Color32::GRAY, Mark::Dashed));
            keys.push(Key::new(without, orange, Mark::Line));
        }
        with_legend(ui, &keys, |ui| {
            Plot::new("theta_phi_sums")
                .custom_x_axes(vec![
                    egui_plot::AxisHints::new_x().label_spacing(30.0..=40.0),
                ])
                .x_axis_label(cx.lang.tr("число ячеек", "number of cells"))
                .y_axis_label(cx.lang.tr("Σ, Вт/м²", "Σ, W/m²"))
                .x_axis_formatter(pow10_label)
                .allow_scroll(false)
                .show(ui, |plot| {
                    let hline = |name: &str, y: f64| {
                        Line::new(
                            name.to_owned(),
                            PlotPoints::from(vec![[0.0, y], [x_end, y]]),
                        )
                        .width(lw)
                        .color(Color32::GRAY)
                        .style(egui_plot::LineStyle::dashed_loose())
                    };
                    plot.line(hline("π L₀", g.exact));
                    if cx.step >= 3 {
                        plot.line(hline("2π L₀", limit));
                        plot.line(
                            Line::new(without, PlotPoints::from(pts(|l| l.naive_sum)))
                                .width(lw)
                                .color(orange),
                        );
                    }
                    plot.line(
                        Line::new(with_sin, PlotPoints::from(pts(|l| l.midpoint_sum)))
                            .width(lw)
                            .color(blue),
                    );
                })
                .response
                .rect
        });
    }

    pub(super) fn error_plot(
        ui: &mut egui::Ui,
        levels: &[ThetaPhiLevel],
        here: Option<[f64; 2]>,
        cx: Cx,
    ) {
        let lw = crate::lessons::common::plot_width(ui);
        let pts = |f: fn(&ThetaPhiLevel) -> f64| level_points(levels, f);
        let (blue, orange, green) = (
            Color32::from_rgb(90, 180, 255),
            Color32::from_rgb(255, 110, 60),
            Color32::from_rgb(120, 220, 120),
        );
        let midpoint = cx.lang.tr("средние точки с sinθ", "midpoint with sinθ");
        let naive = cx.lang.tr(
            "без sinθ (theta-phi-naive)",
            "sinθ forgotten (theta-phi-naive)",
        );
        let current = cx.lang.tr("текущая сетка", "current grid");
        let marker = ui.visuals().strong_text_color();
        let mut keys = vec![
            Key::new(midpoint, blue, Mark::Line),
            Key::new(naive, orange, Mark::Line),
            Key::new("Gauss–Legendre", green, Mark::Line),
        ];
        if here.is_some() {
            keys.push(Key::new(current, marker, Mark::Point));
        }
        with_legend(ui, &keys, |ui| {
            Plot::new("theta_phi_error")
                .custom_x_axes(vec![
                    egui_plot::AxisHints::new_x().label_spacing(30.0..=40.0),
                ])
                .x_axis_label(cx.lang.tr("число ячеек", "number of cells"))
                .y_axis_label(cx.lang.tr("|ошибка|, Вт/м²", "|error|, W/m²"))
                .x_axis_formatter(pow10_label)
                .y_axis_formatter(pow10_label)
                .allow_scroll(false)
                .show(ui, |plot| {
                    plot.line(
                        Line::new(midpoint, PlotPoints::from(pts(|l| l.midpoint)))
                            .width(lw)
                            .color(blue),
                    );
                    plot.line(
                        Line::new(naive, PlotPoints::from(pts(|l| l.naive)))
                            .width(lw)
                            .color(orange),
                    );
                    plot.line(
                        Line::new("Gauss–Legendre", PlotPoints::from(pts(|l| l.gauss)))
                            .width(lw)
                            .color(green),
                    );
                    if let Some(h) = here {
                        plot.points(Points::new(current, vec![h]).radius(6.0).color(marker));
                    }
                })
                .response
                .rect
        });
    }

    /// The error chart as data for the SVG export: |error| against the number of cells
    /// for the midpoint rule with and without sinθ and Gauss–Legendre (from the cache's
    /// levels, the core's); empty before the levels are computed.
    pub(super) fn error_chart(&self, lang: crate::i18n::Lang) -> Vec<crate::svg::Chart> {
        use crate::svg::{Chart, Dash, Series};
        let Some(Ok(levels)) = self.cache.as_ref().map(|c| &c.levels) else {
            return Vec::new();
        };
        let pts = |f: fn(&ThetaPhiLevel) -> f64| level_points(levels, f);
        let series = |name: &str, color, points| Series {
            name: name.to_owned(),
            color,
            dash: Dash::Solid,
            points,
        };
        vec![Chart {
            title: lang
                .tr(
                    "Ошибка сумм против числа ячеек",
                    "Error of the sums against the cells",
                )
                .to_owned(),
            x_label: lang.tr("число ячеек", "number of cells").to_owned(),
            y_label: lang.tr("|ошибка|, Вт/м²", "|error|, W/m²").to_owned(),
            series: vec![
                series(
                    lang.tr("средние точки с sinθ", "midpoint with sinθ"),
                    Color32::from_rgb(90, 180, 255),
                    pts(|l| l.midpoint),
                ),
                series(
                    lang.tr("без sinθ", "sinθ forgotten"),
                    Color32::from_rgb(255, 110, 60),
                    pts(|l| l.naive),
                ),
                series(
                    "Gauss–Legendre",
                    Color32::from_rgb(120, 220, 120),
                    pts(|l| l.gauss),
                ),
            ],
            linear_x: false,
            linear_y: false,
        }]
    }
}

impl ThetaPhi {
    /// The sums chart as data for the SVG export, as [`ThetaPhi::sum_plot`] draws it: the
    /// midpoint sum with sinθ against the number of cells (log x, linear y) with π L₀,
    /// and from step 4 (`step` ≥ 3) the sum without sinθ with its limit 2π L₀ (all from
    /// the core); empty before the levels and the grid are computed.
    pub(super) fn sums_chart(
        &self,
        lang: crate::i18n::Lang,
        step: usize,
    ) -> Vec<crate::svg::Chart> {
        use crate::svg::{Chart, Dash, Series};
        let Some(cache) = self.cache.as_ref() else {
            return Vec::new();
        };
        let (Ok(levels), Ok(grid)) = (&cache.levels, &cache.grid) else {
            return Vec::new();
        };
        let x = |l: &ThetaPhiLevel| (l.cells as f64).log10();
        let (Some(x0), Some(x1)) = (levels.first().map(x), levels.last().map(x)) else {
            return Vec::new();
        };
        let pts = |f: fn(&ThetaPhiLevel) -> f64| -> Vec<[f64; 2]> {
            levels.iter().map(|l| [x(l), f(l)]).collect()
        };
        let level = |name: &str, y: f64| Series {
            name: name.to_owned(),
            color: Color32::GRAY,
            dash: Dash::Dashed,
            points: vec![[x0, y], [x1, y]],
        };
        let curve = |name: &str, color, points| Series {
            name: name.to_owned(),
            color,
            dash: Dash::Solid,
            points,
        };
        let mut series = vec![
            level("π L₀", grid.exact),
            curve(
                lang.tr("Σ с sinθ", "Σ with sinθ"),
                Color32::from_rgb(90, 180, 255),
                pts(|l| l.midpoint_sum),
            ),
        ];
        if step >= 3 {
            series.push(level("2π L₀", quadrature::theta_phi_naive_limit(cache.l0)));
            series.push(curve(
                lang.tr("Σ без sinθ", "Σ without sinθ"),
                Color32::from_rgb(255, 110, 60),
                pts(|l| l.naive_sum),
            ));
        }
        vec![Chart {
            title: lang
                .tr("Суммы против числа ячеек", "The sums against the cells")
                .to_owned(),
            x_label: lang.tr("число ячеек", "number of cells").to_owned(),
            y_label: lang.tr("Σ, Вт/м²", "Σ, W/m²").to_owned(),
            series,
            linear_x: false,
            linear_y: true,
        }]
    }
}

/// (log₁₀ cells, log₁₀ f) of the levels where f > 0 (a log-log curve of the grid study).
fn level_points(levels: &[ThetaPhiLevel], f: fn(&ThetaPhiLevel) -> f64) -> Vec<[f64; 2]> {
    levels
        .iter()
        .filter(|l| f(l) > 0.0)
        .map(|l| [(l.cells as f64).log10(), f(l).log10()])
        .collect()
}
