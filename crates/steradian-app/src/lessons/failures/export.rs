//! The gallery's export: the selected case's chart as SVG (`crate::svg`), the curves
//! shown at the current step in their colours, on the case's log or linear axes.

use eframe::egui::{self, Color32};

use super::{Failures, Series, case_axes, case_title};
use crate::i18n::Lang;
use crate::svg::{Chart, Dash, Series as SvgSeries};

/// `points` as a chart plots them: log₁₀ of a coordinate on a log axis, where only
/// positive values are kept; a linear axis's coordinate as it is.
pub(super) fn plotted(points: &[[f64; 2]], (log_x, log_y): (bool, bool)) -> Vec<[f64; 2]> {
    let on = |v: f64, log: bool| if log { v.log10() } else { v };
    points
        .iter()
        .filter(|q| (!log_x || q[0] > 0.0) && (!log_y || q[1] > 0.0))
        .map(|q| [on(q[0], log_x), on(q[1], log_y)])
        .collect()
}

impl Failures {
    /// The curves the chart shows at `step` (a case's robust curves from step 2 on), with
    /// their colours: the first failing method orange, a second one amber, the robust
    /// ones green.
    pub(super) fn shown(&self, step: usize) -> Vec<(&Series, Color32)> {
        let series: &[Series] = match &self.job {
            Some(Ok(j)) => j.series(),
            _ => &[],
        };
        let mut bad = 0;
        series
            .iter()
            .filter(|s| s.fails || step > 0)
            .map(|s| {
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
                (s, colour)
            })
            .collect()
    }

    /// The selected case's chart at `step` as data for the SVG writer: the points as the
    /// view plots them (log₁₀ on a log axis, where only positive values are kept).
    #[must_use]
    pub fn svg_chart(&self, lang: Lang, step: usize) -> Chart {
        let case = self.case();
        let (log_x, log_y) = case.log_axes();
        let (x_label, y_label) = case_axes(case, lang);
        let series = self
            .shown(step)
            .into_iter()
            .map(|(s, color)| SvgSeries {
                name: s.id.label(lang).to_owned(),
                color,
                dash: if s.fails { Dash::Solid } else { Dash::Dashed },
                points: plotted(&s.points, (log_x, log_y)),
            })
            .collect();
        Chart {
            title: case_title(case, lang).to_owned(),
            x_label: x_label.to_owned(),
            y_label: y_label.to_owned(),
            series,
            linear_x: !log_x,
            linear_y: !log_y,
        }
    }

    /// The folder field, "Chart SVG" (`failures_<case>.svg`) and its light-background
    /// switch (desktop).
    pub(super) fn export_controls(&mut self, ui: &mut egui::Ui, lang: Lang, step: usize) {
        if cfg!(target_arch = "wasm32") {
            return;
        }
        ui.horizontal(|ui| {
            let l = ui.label(lang.tr("Папка:", "Folder:"));
            ui.text_edit_singleline(&mut self.export_dir)
                .labelled_by(l.id);
        });
        ui.horizontal_wrapped(|ui| {
            let any = self.shown(step).iter().any(|(s, _)| !s.points.is_empty());
            if ui
                .add_enabled(any, egui::Button::new(lang.tr("График SVG", "Chart SVG")))
                .clicked()
            {
                let svg = crate::svg::charts_svg(&[self.svg_chart(lang, step)], self.export_light);
                let name = format!("failures_{}.svg", self.case().name());
                self.message = Some(match crate::exports::file_in(&self.export_dir, &name) {
                    Ok(path) => match std::fs::write(&path, svg) {
                        Ok(()) => format!("saved {}", path.display()),
                        Err(e) => format!("{}: {e}", path.display()),
                    },
                    Err(e) => e,
                });
            }
            ui.checkbox(
                &mut self.export_light,
                lang.tr("светлый фон", "light background"),
            );
        });
        if let Some(m) = &self.message {
            ui.label(m);
        }
    }
}
