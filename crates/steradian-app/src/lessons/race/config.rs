//! The race's configuration controls: scene preset, estimators, point sets, largest N,
//! runs and seed.

use eframe::egui;
use steradian::estimate::study;

use super::EstimatorRace;
use crate::format::readout;
use crate::i18n::Lang;

impl EstimatorRace {
    pub(super) fn config_controls(&mut self, ui: &mut egui::Ui, lang: Lang) {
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
        for k in self.applicable.clone() {
            let mut on = self.config.estimators.iter().any(|n| n == k.name());
            if ui
                .checkbox(&mut on, crate::i18n::method_name(k, lang))
                .on_hover_text(format!("{}: {}", k.name(), k.description()))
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
                if ui
                    .checkbox(&mut on, crate::i18n::points_name(p, lang))
                    .on_hover_text(p.name())
                    .changed()
                {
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
            let l = ui.label(lang.tr("начальное значение (seed)", "seed"));
            ui.add(egui::DragValue::new(&mut self.config.seed))
                .labelled_by(l.id);
        });
    }
}
