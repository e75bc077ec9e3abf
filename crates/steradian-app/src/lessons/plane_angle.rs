//! Lesson 1 — plane angle (lecture Fig. 1): θ = s / r, and the angle a curve C subtends
//! at P as the length of its radial projection onto the unit circle.

use eframe::egui::{self, Color32, Pos2, Stroke};
use glam::DVec2;
use serde::{Deserialize, Serialize};
use steradian::plane_angle;

use super::{Cx, Lesson, LessonInfo, Saved};
use crate::format::readout;
use crate::i18n::Tr;

/// The plane-angle lesson's state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PlaneAngle {
    /// The point P.
    pub p: [f64; 2],
    /// Control points of the curve C (a polyline through them).
    pub curve: Vec<[f64; 2]>,
    /// Radius r of the arc.
    pub r: f64,
    /// Arc length s.
    pub s: f64,
}

impl Default for PlaneAngle {
    fn default() -> Self {
        Self {
            p: [0.0, 0.0],
            curve: vec![[2.2, -1.2], [2.6, -0.2], [2.0, 0.8], [2.4, 1.6]],
            r: 1.5,
            s: 1.2,
        }
    }
}

impl PlaneAngle {
    /// The subtended angle of C at P, from the core.
    ///
    /// # Errors
    /// The core's error (e.g. the curve passes through P).
    pub fn subtended(&self) -> steradian::Result<plane_angle::Subtended> {
        let pts: Vec<DVec2> = self.curve.iter().map(|q| DVec2::from_array(*q)).collect();
        plane_angle::polyline(DVec2::from_array(self.p), &pts)
    }

    /// θ = s / r of the arc, from the core.
    ///
    /// # Errors
    /// The core's error (s < 0 or r ≤ 0).
    pub fn arc_theta(&self) -> steradian::Result<f64> {
        plane_angle::arc(self.s, self.r)
    }
}

/// World (lecture units) ↔ screen mapping of the 2-D view.
struct View2 {
    center: Pos2,
    scale: f32,
}

impl View2 {
    fn to_screen(&self, q: [f64; 2]) -> Pos2 {
        Pos2::new(
            self.center.x + q[0] as f32 * self.scale,
            self.center.y - q[1] as f32 * self.scale,
        )
    }
    fn arc(&self, c: [f64; 2], radius: f64, start: f64, len: f64) -> Vec<Pos2> {
        let n = ((len.abs() * 40.0).ceil() as usize).clamp(2, 400);
        (0..=n)
            .map(|k| {
                let a = start + len * k as f64 / n as f64;
                self.to_screen([c[0] + radius * a.cos(), c[1] + radius * a.sin()])
            })
            .collect()
    }
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "plane_angle",
    title: Tr::new("Плоский угол", "Plane angle"),
    figure: Tr::new("Рис. 1. Плоский угол", "Fig. 1. Plane angle"),
    formula: "θ = s / r;   θ = |C′|,  C′ = { x/|x| : x ∈ C }",
    text: Tr::new(
        "Угол, под которым кривая C видна из точки P, равен длине её радиальной проекции \
             на единичную окружность с центром в P. Для дуги радиуса r длины s: θ = s/r. \
             Перетаскивайте точки кривой и точку P.",
        "The angle a curve C subtends at P is the length of its radial projection onto \
             the unit circle centred at P. For an arc of radius r and length s: θ = s/r. \
             Drag the curve's points and P.",
    ),
    steps: &[
        Tr::new("Точка P и кривая C", "Point P and curve C"),
        Tr::new("Лучи из P к концам C", "Rays from P to the ends of C"),
        Tr::new(
            "Проекция на единичную окружность",
            "Projection onto the unit circle",
        ),
        Tr::new("Дуга радиуса r: θ = s/r", "Arc of radius r: θ = s/r"),
    ],
};

impl Lesson for PlaneAngle {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    #[allow(clippy::too_many_lines)] // one drawing routine, step by step
    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let (rect, _) = ui.allocate_exact_size(ui.available_size(), egui::Sense::hover());
        let view = View2 {
            center: rect.center(),
            scale: (rect.width().min(rect.height()) / 7.0).max(1.0),
        };
        let painter = ui.painter_at(rect);
        let fg = ui.visuals().text_color();
        // The circle and the rays are the figure, not decoration: the text colour at 70 %
        // (about 8:1 on the dark panel, where egui's weak grey gave 2.5:1).
        let weak = fg.gamma_multiply(0.7);
        let w = cx.line;
        let accent = Color32::from_rgb(255, 140, 30);
        let curve_col = Color32::from_rgb(90, 170, 255);

        // Drag handles: P and the control points.
        let mut handles: Vec<[f64; 2]> = vec![self.p];
        handles.extend(self.curve.iter().copied());
        for (i, q) in handles.iter().enumerate() {
            let pos = view.to_screen(*q);
            let r = egui::Rect::from_center_size(pos, egui::vec2(22.0, 22.0));
            let resp = ui.interact(
                r,
                ui.make_persistent_id(("plane_angle_handle", i)),
                egui::Sense::drag(),
            );
            if resp.dragged() {
                let d = resp.drag_delta() / view.scale;
                let moved = [q[0] + f64::from(d.x), q[1] - f64::from(d.y)];
                if i == 0 {
                    self.p = moved;
                } else {
                    self.curve[i - 1] = moved;
                }
            }
        }

        let sub = self.subtended();
        // Unit circle around P.
        painter.add(egui::Shape::line(
            view.arc(self.p, 1.0, 0.0, std::f64::consts::TAU),
            Stroke::new(2.0 * w, weak),
        ));
        if cx.step >= 1 {
            for q in [self.curve.first(), self.curve.last()]
                .into_iter()
                .flatten()
            {
                painter.line_segment(
                    [view.to_screen(self.p), view.to_screen(*q)],
                    Stroke::new(1.5 * w, weak),
                );
            }
        }
        if cx.step >= 2
            && let Ok(s) = &sub
        {
            {
                for (start, len) in &s.arcs {
                    painter.add(egui::Shape::line(
                        view.arc(self.p, 1.0, *start, *len),
                        Stroke::new(5.0 * w, accent),
                    ));
                }
            }
        }
        if cx.step >= 3
            && let Ok(theta) = self.arc_theta()
        {
            {
                let arc_col = Color32::from_rgb(120, 220, 120);
                painter.add(egui::Shape::line(
                    view.arc(self.p, self.r, 0.0, theta),
                    Stroke::new(3.0 * w, arc_col),
                ));
                let end = [
                    self.p[0] + self.r * theta.cos(),
                    self.p[1] + self.r * theta.sin(),
                ];
                painter.line_segment(
                    [
                        view.to_screen(self.p),
                        view.to_screen([self.p[0] + self.r, self.p[1]]),
                    ],
                    Stroke::new(1.5 * w, arc_col),
                );
                painter.line_segment(
                    [view.to_screen(self.p), view.to_screen(end)],
                    Stroke::new(1.5 * w, arc_col),
                );
                painter.text(
                    view.to_screen(end),
                    egui::Align2::LEFT_BOTTOM,
                    "s",
                    egui::FontId::proportional(18.0),
                    arc_col,
                );
            }
        }
        // The curve and the handles.
        let pts: Vec<Pos2> = self.curve.iter().map(|q| view.to_screen(*q)).collect();
        painter.add(egui::Shape::line(
            pts.clone(),
            Stroke::new(3.0 * w, curve_col),
        ));
        for q in &pts {
            painter.circle_filled(*q, 6.0, curve_col);
        }
        painter.text(
            pts.last().copied().unwrap_or(rect.center()),
            egui::Align2::LEFT_TOP,
            "C",
            egui::FontId::proportional(20.0),
            curve_col,
        );
        let pp = view.to_screen(self.p);
        painter.circle_filled(pp, 6.0, fg);
        painter.text(
            pp + egui::vec2(8.0, 4.0),
            egui::Align2::LEFT_TOP,
            "P",
            egui::FontId::proportional(20.0),
            fg,
        );
        if let Err(e) = &sub {
            painter.text(
                rect.left_top() + egui::vec2(8.0, 8.0),
                egui::Align2::LEFT_TOP,
                e.to_string(),
                egui::FontId::proportional(14.0),
                ui.visuals().error_fg_color,
            );
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        let sub = self.subtended();
        let covered = sub.as_ref().map(|s| s.covered).map_err(Clone::clone);
        // Each readout appears with the step that explains it: θ with the projection onto
        // the unit circle (step 3), s/r with the arc of radius r (step 4).
        if cx.step >= 2 {
            readout(ui, "θ", &covered, "rad");
            readout(ui, "θ", &covered.clone().map(f64::to_degrees), "°");
            readout(
                ui,
                lang.tr("сумма со знаком", "signed sum"),
                &sub.as_ref().map(|s| s.winding).map_err(Clone::clone),
                "rad",
            );
            ui.separator();
        }
        ui.label(lang.tr("Дуга радиуса r", "Arc of radius r"));
        ui.add(egui::Slider::new(&mut self.r, 0.1..=3.0).text("r"));
        ui.add(egui::Slider::new(&mut self.s, 0.0..=12.0).text("s"));
        if cx.step >= 3 {
            let theta = self.arc_theta();
            readout(ui, "s/r", &theta, "rad");
            readout(ui, "s/r", &theta.clone().map(f64::to_degrees), "°");
        }
        ui.separator();
        ui.label(lang.tr("Точка P", "Point P"));
        ui.horizontal(|ui| {
            ui.add(
                egui::DragValue::new(&mut self.p[0])
                    .speed(0.02)
                    .prefix("x "),
            );
            ui.add(
                egui::DragValue::new(&mut self.p[1])
                    .speed(0.02)
                    .prefix("y "),
            );
        });
        ui.horizontal(|ui| {
            if ui.button(lang.tr("+ точка", "+ point")).clicked() {
                let last = self.curve.last().copied().unwrap_or([2.0, 0.0]);
                self.curve.push([last[0] - 0.3, last[1] + 0.5]);
            }
            if ui.button(lang.tr("− точка", "− point")).clicked() && self.curve.len() > 2 {
                self.curve.pop();
            }
            if ui.button(lang.tr("сброс", "reset")).clicked() {
                *self = Self::default();
            }
        });
    }

    fn saved(&mut self) -> Option<&mut dyn Saved> {
        Some(self)
    }
    fn saved_ref(&self) -> Option<&dyn Saved> {
        Some(self)
    }
    fn loaded(&mut self) -> Result<(), String> {
        if self.curve.len() < 2 {
            *self = Self::default();
            return Err("lesson/plane_angle: curve needs 2 points, defaults used".into());
        }
        Ok(())
    }
}
