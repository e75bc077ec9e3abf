//! Lesson 3 — small patch (lecture Fig. 3): dω ≈ dA cosθ / r² for a square dA at distance
//! r tilted by θ, against the exact solid angle; the relative error follows (s/r)².

use eframe::egui::{self, Color32};
use egui_plot::{Line, Plot, PlotPoints, Points};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use steradian::solid_angle;

use super::common::pow10_label;
use super::{Cx, Lesson, LessonInfo, Saved};
use crate::emitter::{EmitterParams, Kind};
use crate::format::{field, readout};
use crate::i18n::Tr;
use crate::sphere::{self, Camera, Fill, Handle, SphereScene};

/// The range of the distance r (slider and drag).
const DISTANCE: (f64, f64) = (0.2, 10.0);

/// The small-patch lesson's state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SmallPatch {
    /// Side s of the square.
    pub side: f64,
    /// Distance r from P to the square's centre.
    pub distance: f64,
    /// Tilt θ of the square's normal from the line of sight, degrees.
    pub tilt_deg: f64,
    /// The camera.
    pub camera: Camera,
    /// Where the view drew its drag handle (the square's centre) last frame, screen
    /// points (not saved; for tests and tools that drive the view).
    #[serde(skip)]
    pub handles_on_screen: Vec<egui::Pos2>,
}

impl Default for SmallPatch {
    fn default() -> Self {
        Self {
            side: 0.8,
            distance: 2.0,
            tilt_deg: 30.0,
            camera: Camera::default(),
            handles_on_screen: Vec::new(),
        }
    }
}

impl SmallPatch {
    fn params(&self) -> EmitterParams {
        EmitterParams {
            kind: Kind::Rectangle,
            center: [0.0, 0.0, self.distance],
            tilt_deg: self.tilt_deg,
            turn_deg: 0.0,
            size: self.side,
            size2: self.side,
        }
    }

    /// The core's comparison for the current square.
    ///
    /// # Errors
    /// The core's error.
    pub fn patch(&self) -> steradian::Result<steradian::patch::SmallPatch> {
        steradian::patch::square_patch(self.side, self.distance, self.tilt_deg.to_radians())
    }

    /// Exact ω of the square drawn, by the core's rectangle solid angle.
    ///
    /// # Errors
    /// The core's error.
    pub fn omega_rectangle(&self) -> steradian::Result<f64> {
        solid_angle::of_shape(DVec3::ZERO, &self.params().shape()?)
    }

    /// (log₁₀(s/r), log₁₀|relative error|) over s/r from 10⁻² to 10^0.3, from the core.
    fn curve(&self) -> Vec<[f64; 2]> {
        (0..=60)
            .filter_map(|k| {
                let x = -2.0 + 2.3 * f64::from(k) / 60.0;
                let s_over_r = 10f64.powf(x);
                let p = steradian::patch::square_patch(
                    s_over_r * self.distance,
                    self.distance,
                    self.tilt_deg.to_radians(),
                )
                .ok()?;
                (p.rel_error != 0.0).then(|| [x, p.rel_error.abs().log10()])
            })
            .collect()
    }
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "small_patch",
    title: Tr::new("Малая площадка", "Small patch"),
    figure: Tr::new(
        "Рис. 3. Телесный угол малой площадки",
        "Fig. 3. Solid angle of a small patch",
    ),
    formula: "dω ≈ dA cosθ / r²",
    text: Tr::new(
        "Квадрат площади dA = s² на расстоянии r, повёрнутый на угол θ. Приближение \
             dA cosθ/r² тем точнее, чем меньше s/r: относительная ошибка убывает как (s/r)². \
             Маркер в центре квадрата меняет r.",
        "A square of area dA = s² at distance r, tilted by θ. The approximation \
             dA cosθ/r² improves as s/r shrinks: the relative error falls as (s/r)². \
             Drag the square's centre to change r.",
    ),
    steps: &[
        Tr::new("Площадка dA на расстоянии r", "Patch dA at distance r"),
        Tr::new("Проекция и точный ω", "Projection and exact ω"),
        Tr::new(
            "Ошибка приближения против s/r",
            "Approximation error against s/r",
        ),
    ],
};

impl Lesson for SmallPatch {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lw = crate::lessons::common::plot_width(ui);
        let shape = self.params().shape().ok();
        let scene = SphereScene {
            shape: shape.clone(),
            fill: if cx.step >= 1 {
                Fill::Projection
            } else {
                Fill::None
            },
            focus: Some(DVec3::new(0.0, 0.0, 0.5 * self.distance)),
            ..SphereScene::default()
        };
        let size = if cx.step >= 2 {
            egui::vec2(ui.available_width(), ui.available_height() * 0.55)
        } else {
            ui.available_size()
        };
        // The square's centre slides along the line of sight: dragged, it sets r.
        let handles = [Handle {
            at: DVec3::new(0.0, 0.0, self.distance),
            color: Color32::from_rgb(250, 230, 120),
        }];
        let (resp, proj, moved) = sphere::show_tracking_handles(
            ui,
            &mut self.camera,
            &scene,
            (cx.gpu, cx.line),
            Some(size),
            &handles,
            &mut self.handles_on_screen,
        );
        if let Some(m) = moved {
            self.distance = m.to.z.clamp(DISTANCE.0, DISTANCE.1);
        }
        let painter = ui.painter_at(resp.rect);
        if let Some(shape) = &shape {
            let out = sphere::outline(shape, DVec3::ZERO, 4);
            sphere::draw_rays(
                &proj,
                &painter,
                DVec3::ZERO,
                (&out, 1),
                Color32::from_rgb(250, 230, 120),
                cx.line,
            );
            if let Some(n) = shape.normal() {
                let c = DVec3::new(0.0, 0.0, self.distance);
                proj.line(
                    &painter,
                    c,
                    c + 0.6 * n,
                    egui::Stroke::new(2.0 * cx.line, Color32::LIGHT_GREEN),
                );
            }
        }
        proj.text(&painter, DVec3::ZERO, "P", ui.visuals().text_color());
        if cx.step >= 2 {
            let curve = self.curve();
            let here = self.patch().ok().filter(|p| p.rel_error != 0.0).map(|p| {
                [
                    (self.side / self.distance).log10(),
                    p.rel_error.abs().log10(),
                ]
            });
            Plot::new("small_patch_error")
                .x_axis_label("s/r")
                .y_axis_label(cx.lang.tr("|отн. ошибка|", "|relative error|"))
                .x_axis_formatter(pow10_label)
                .y_axis_formatter(pow10_label)
                .allow_scroll(false)
                .show(ui, |plot| {
                    if let Some(first) = curve.first() {
                        // A slope-2 guide through the first point: the (s/r)² law.
                        let guide = vec![*first, [0.3, first[1] + 2.0 * (0.3 - first[0])]];
                        plot.line(
                            Line::new("(s/r)²", PlotPoints::from(guide))
                                .width(lw)
                                .color(Color32::GRAY)
                                .style(egui_plot::LineStyle::dashed_loose()),
                        );
                    }
                    plot.line(
                        Line::new(cx.lang.tr("ошибка", "error"), PlotPoints::from(curve))
                            .width(lw)
                            .color(Color32::from_rgb(255, 140, 30)),
                    );
                    if let Some(h) = here {
                        plot.points(
                            Points::new("s/r", vec![h])
                                .radius(6.0)
                                .color(Color32::LIGHT_BLUE),
                        );
                    }
                });
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        let patch = self.patch();
        // Each readout appears with its step: the small-patch form from step 1, the exact
        // ω with the projection (step 2), the error with its step (3).
        if cx.step >= 1 {
            readout(
                ui,
                lang.tr("ω точно", "ω exact"),
                &field(&patch, |p| p.exact),
                "sr",
            );
        }
        readout(ui, "dA cosθ/r²", &field(&patch, |p| p.approx), "sr");
        if cx.step >= 2 {
            readout(
                ui,
                lang.tr("отн. ошибка", "rel. error"),
                &field(&patch, |p| p.rel_error),
                "",
            );
        }
        if cx.step >= 1 {
            readout(
                ui,
                lang.tr("ω прямоугольника", "ω of the rectangle"),
                &self.omega_rectangle(),
                "sr",
            );
        }
        ui.separator();
        ui.add(
            egui::Slider::new(&mut self.side, 0.001..=4.0)
                .logarithmic(true)
                .text("s"),
        );
        ui.add(
            egui::Slider::new(&mut self.distance, DISTANCE.0..=DISTANCE.1)
                .logarithmic(true)
                .text("r"),
        );
        ui.add(egui::Slider::new(&mut self.tilt_deg, 0.0..=85.0).text("θ, °"));
    }

    /// The error chart once step 3 shows it: |relative error| of dA cosθ/r² against s/r,
    /// with the (s/r)² guide.
    fn charts(&self, lang: crate::i18n::Lang, step: usize) -> Vec<crate::svg::Chart> {
        use crate::svg::{Chart, Dash, Series};
        let curve = self.curve();
        let Some(first) = curve.first().copied().filter(|_| step >= 2) else {
            return Vec::new();
        };
        vec![Chart {
            title: lang
                .tr(
                    "Ошибка dA cosθ / r² против s/r",
                    "Error of dA cosθ / r² against s/r",
                )
                .to_owned(),
            x_label: "s/r".into(),
            y_label: lang.tr("|отн. ошибка|", "|relative error|").into(),
            series: vec![
                Series {
                    name: "|dA cosθ / r² − ω| / ω".into(),
                    color: Color32::from_rgb(255, 140, 30),
                    dash: Dash::Solid,
                    points: curve,
                },
                Series {
                    name: "(s/r)²".into(),
                    color: Color32::GRAY,
                    dash: Dash::Dashed,
                    points: vec![first, [0.3, first[1] + 2.0 * (0.3 - first[0])]],
                },
            ],
            linear_x: false,
            linear_y: false,
        }]
    }

    fn saved(&mut self) -> Option<&mut dyn Saved> {
        Some(self)
    }
    fn saved_ref(&self) -> Option<&dyn Saved> {
        Some(self)
    }
}
