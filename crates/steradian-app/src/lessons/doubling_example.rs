//! Lesson N — doubling the distance quarters the solid angle of a small square.
use eframe::egui;
use serde::{Deserialize, Serialize};

use super::{Cx, Lesson, LessonInfo, Saved};
use crate::format::{field, readout};
use crate::i18n::Tr;

pub const INFO: LessonInfo = LessonInfo {
    id: "doubling",
    title: Tr::new("Удвоение расстояния", "Doubling the distance"),
    figure: Tr::new("Рис. 3", "Fig. 3"),
    formula: "ω ≈ s² / d²",
    text: Tr::new(
        "Телесный угол падает как 1/d².",
        "The solid angle falls as 1/d².",
    ),
    steps: &[Tr::new("Квадрат на расстоянии d", "A square at distance d")],
};

#[derive(Default, Serialize, Deserialize)]
#[serde(default)]
pub struct Doubling {
    pub distance: f64,
}

impl Lesson for Doubling {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }
    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        ui.label(
            cx.lang
                .tr("квадрат со стороной 0.1", "a square of side 0.1"),
        );
    }
    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let patch = steradian::patch::square_patch(0.1, self.distance, 0.0);
        readout(ui, "ω", &field(&patch, |p| p.exact), "sr");
        readout(ui, "s²/d²", &field(&patch, |p| p.approx), "sr");
        let d = cx.lang.tr("расстояние d", "distance d");
        ui.add(egui::Slider::new(&mut self.distance, 0.2..=10.0).text(d));
    }
    fn saved(&mut self) -> Option<&mut dyn Saved> {
        Some(self)
    }
    fn saved_ref(&self) -> Option<&dyn Saved> {
        Some(self)
    }
}
