//! The race's exports: the one-line summary printed after a scripted run, the CSV of the
//! table and of every row, and the PNG of the charts.

#[cfg(not(target_arch = "wasm32"))]
use std::sync::Arc;

use eframe::egui;
use steradian::estimate::{rows, study};

use super::EstimatorRace;
#[cfg(not(target_arch = "wasm32"))]
use crate::lessons::common::save_png;
use crate::lessons::common::{percentile, sorted};

impl EstimatorRace {
    /// One line on the last race: studies, wall time, frames, frame intervals.
    #[must_use]
    pub fn summary(&self) -> String {
        let v = sorted(&self.frame_secs);
        let pick = |q: f64| percentile(&v, q).map_or(0.0, |x| x * 1e3);
        let geometry = |name: &str, r: Option<eframe::egui::Rect>| {
            r.map_or_else(String::new, |r| {
                let r = r * self.pixels_per_point;
                format!(
                    "; {name} {:.0}x{:.0}+{:.0}+{:.0} px",
                    r.width(),
                    r.height(),
                    r.min.x,
                    r.min.y
                )
            })
        };
        let chart =
            geometry("speed chart", self.speed_rect) + &geometry("legend", self.legend_rect);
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
        let figures: Vec<rows::FiguresRecord> = self
            .studies
            .iter()
            .filter_map(|st| {
                let ((f, basis), last) = (st.figures(reference)?, st.rows.last()?);
                Some(rows::FiguresRecord::new(
                    st.spec.estimator.name(),
                    st.points,
                    last,
                    (&f, basis),
                ))
            })
            .collect();
        let table: Vec<rows::StudyRowRecord> = self
            .studies
            .iter()
            .flat_map(|st| {
                let cum = study::cumulative_seconds(&st.rows);
                st.rows.iter().zip(cum).map(|(r, t)| {
                    rows::StudyRowRecord::new(st.spec.estimator.name(), st.points, r, t)
                })
            })
            .collect();
        let header = "estimator,points,samples,mean,std_error,rmse,variance_per_sample,\
                      ns_per_sample,efficiency,ms_to_rel_1e-3,error_basis";
        s.push_str(&rows::to_csv(&figures, header).unwrap_or_default());
        s.push('\n');
        let header = "estimator,points,samples,mean,std_error,rmse,rel_rmse,nonfinite,zero_pdf,\
                      seconds,cumulative_seconds";
        s.push_str(&rows::to_csv(&table, header).unwrap_or_default());
        s
    }

    pub(super) fn export_csv(&mut self) {
        let text = self.csv();
        #[cfg(not(target_arch = "wasm32"))]
        {
            let msg = match crate::exports::file_in(&self.config.export_dir, "estimator_race.csv") {
                Ok(path) => match std::fs::write(&path, &text) {
                    Ok(()) => format!("saved {}", path.display()),
                    Err(e) => format!("{}: {e}", path.display()),
                },
                Err(e) => e,
            };
            self.set_message(msg);
        }
        self.csv = Some(text);
    }

    /// The export controls: the folder, the table as CSV, the charts as PNG (the
    /// window's pixels) and as SVG (from the data, light or dark), and the last message.
    pub(super) fn export_controls(&mut self, ui: &mut egui::Ui, lang: crate::i18n::Lang) {
        ui.horizontal(|ui| {
            let l = ui.label(lang.tr("Папка:", "Folder:"));
            ui.text_edit_singleline(&mut self.config.export_dir)
                .labelled_by(l.id);
        });
        ui.horizontal_wrapped(|ui| {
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
            #[cfg(not(target_arch = "wasm32"))]
            if ui
                .add_enabled(any, egui::Button::new(lang.tr("Графики SVG", "Charts SVG")))
                .clicked()
            {
                self.export_svg(lang);
            }
            #[cfg(not(target_arch = "wasm32"))]
            ui.checkbox(
                &mut self.config.export_light,
                lang.tr("светлый фон", "light background"),
            );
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

    /// Writes the error charts as `estimator_race.svg` in the export folder.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn export_svg(&self, lang: crate::i18n::Lang) {
        let svg = crate::svg::charts_svg(&self.svg_charts(lang), self.config.export_light);
        let msg = match crate::exports::file_in(&self.config.export_dir, "estimator_race.svg") {
            Ok(path) => match std::fs::write(&path, svg) {
                Ok(()) => format!("saved {}", path.display()),
                Err(e) => format!("{}: {e}", path.display()),
            },
            Err(e) => e,
        };
        self.set_message(msg);
    }

    pub(super) fn set_message(&self, msg: String) {
        if let Ok(mut m) = self.message.lock() {
            *m = Some(msg);
        }
    }

    #[cfg(not(target_arch = "wasm32"))]
    pub(super) fn export_png(&self, ctx: &egui::Context) {
        let Some(rect) = self.chart_rect else {
            self.set_message("no chart to save".into());
            return;
        };
        let path = match crate::exports::file_in(&self.config.export_dir, "estimator_race.png") {
            Ok(path) => path,
            Err(e) => {
                self.set_message(e);
                return;
            }
        };
        let message = Arc::clone(&self.message);
        let ppp = ctx.pixels_per_point();
        let ctx2 = ctx.clone();
        ctx.request_screenshot(move |image| {
            let msg = save_png(&image.region(&rect, Some(ppp)), &path).unwrap_or_else(|e| e);
            if let Ok(mut m) = message.lock() {
                *m = Some(msg);
            }
            ctx2.request_repaint();
        });
    }
}
