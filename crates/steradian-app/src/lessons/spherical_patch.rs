//! Lesson 5 — the spherical-coordinates patch (lecture Fig. 5): the patch θ..θ+dθ,
//! φ..φ+dφ on the unit sphere has sides h = dθ (along the meridian) and w = sinθ dφ (along
//! the parallel, a circle of radius sinθ); its area is ≈ sinθ dθ dφ.

use eframe::egui::{self, Color32, Stroke};
use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::{Cx, Lesson, LessonInfo, Saved};
use crate::format::{field, readout};
use crate::i18n::Tr;
use crate::sphere::{self, Camera, Fill, Handle, SphereScene};

/// The spherical-patch lesson's state (angles in degrees).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SphericalPatch {
    /// θ, degrees.
    pub theta_deg: f64,
    /// φ, degrees.
    pub phi_deg: f64,
    /// dθ, degrees.
    pub dtheta_deg: f64,
    /// dφ, degrees.
    pub dphi_deg: f64,
    /// The camera.
    pub camera: Camera,
    /// Where the view drew its drag handles last frame, screen points: the patch's corner
    /// (θ, φ), then from step 2 its opposite corner (θ + dθ, φ + dφ). Not saved; for
    /// tests and tools that drive the view.
    #[serde(skip)]
    pub handles_on_screen: Vec<egui::Pos2>,
}

/// The sliders' ranges, degrees: θ, dθ, dφ (φ wraps around 0..360).
const THETA_DEG: (f64, f64) = (0.0, 170.0);
const DTHETA_DEG: (f64, f64) = (0.1, 45.0);
const DPHI_DEG: (f64, f64) = (0.1, 90.0);

impl Default for SphericalPatch {
    fn default() -> Self {
        Self {
            theta_deg: 50.0,
            phi_deg: 20.0,
            dtheta_deg: 12.0,
            dphi_deg: 25.0,
            camera: Camera {
                distance: 4.5,
                yaw: 0.9,
                ..Camera::default()
            },
            handles_on_screen: Vec::new(),
        }
    }
}

impl SphericalPatch {
    /// The core's patch values.
    ///
    /// # Errors
    /// The core's error.
    pub fn patch(&self) -> steradian::Result<steradian::patch::SphericalPatch> {
        steradian::patch::spherical_patch(
            self.theta_deg.to_radians(),
            self.dtheta_deg.to_radians(),
            self.phi_deg.to_radians(),
            self.dphi_deg.to_radians(),
        )
    }
}

impl SphericalPatch {
    /// Handle `index` dragged to `to` (world; the direction from the centre counts): the
    /// corner sets (θ, φ) to that direction's, the opposite corner sets dθ and dφ to its
    /// offsets from (θ, φ), all within the sliders' ranges (φ taken mod 360°, dφ's offset
    /// in (−180°, 180°]).
    fn dragged(&mut self, index: usize, to: DVec3) {
        let Some(d) = to.try_normalize() else {
            return;
        };
        let theta = d.z.clamp(-1.0, 1.0).acos().to_degrees();
        let phi = d.y.atan2(d.x).to_degrees().rem_euclid(360.0);
        if index == 0 {
            self.theta_deg = theta.clamp(THETA_DEG.0, THETA_DEG.1);
            self.phi_deg = phi;
        } else {
            self.dtheta_deg = (theta - self.theta_deg).clamp(DTHETA_DEG.0, DTHETA_DEG.1);
            // The offset in (−180°, 180°]: a corner dragged back past φ gives the least dφ.
            let dphi = (phi - self.phi_deg + 180.0).rem_euclid(360.0) - 180.0;
            self.dphi_deg = dphi.clamp(DPHI_DEG.0, DPHI_DEG.1);
        }
    }
}

/// The point of the unit sphere at (θ, φ) (drawing only).
fn on_sphere(theta: f64, phi: f64) -> DVec3 {
    DVec3::new(
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    )
}

/// Step 3's drawing: the parallel at θ (a circle of radius sinθ about the z axis) with
/// that radius, and the patch's sides h (meridian) and w (parallel); angles
/// [θ, θ + dθ, φ, φ + dφ] in radians.
fn draw_sides(
    proj: &sphere::Projector,
    painter: &egui::Painter,
    [t0, t1, p0, p1]: [f64; 4],
    lw: f32,
) {
    let p = on_sphere(t0, p0);
    // The parallel at θ: a circle of radius sinθ about the z axis, and that radius.
    let circle: Vec<DVec3> = (0..=96)
        .map(|k| on_sphere(t0, std::f64::consts::TAU * f64::from(k) / 96.0))
        .collect();
    let yellow = Color32::from_rgb(250, 230, 120);
    proj.polyline(painter, &circle, Stroke::new(1.5 * lw, yellow));
    let c = DVec3::new(0.0, 0.0, t0.cos());
    proj.line(painter, c, p, Stroke::new(1.5 * lw, yellow));
    proj.text(painter, 0.5 * (c + p), "sinθ", yellow);
    // Sides h (meridian) and w (parallel).
    let h: Vec<DVec3> = (0..=16)
        .map(|k| on_sphere(t0 + (t1 - t0) * f64::from(k) / 16.0, p0))
        .collect();
    let w: Vec<DVec3> = (0..=16)
        .map(|k| on_sphere(t0, p0 + (p1 - p0) * f64::from(k) / 16.0))
        .collect();
    proj.polyline(painter, &h, Stroke::new(3.0 * lw, Color32::LIGHT_RED));
    proj.polyline(painter, &w, Stroke::new(3.0 * lw, Color32::LIGHT_RED));
    proj.text(
        painter,
        on_sphere(0.5 * (t0 + t1), p0) * 1.05,
        "h",
        Color32::LIGHT_RED,
    );
    proj.text(
        painter,
        on_sphere(t0, 0.5 * (p0 + p1)) * 1.05,
        "w",
        Color32::LIGHT_RED,
    );
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "spherical_patch",
    title: Tr::new(
        "Площадка в сферических координатах",
        "Spherical-coordinates patch",
    ),
    figure: Tr::new(
        "Рис. 5. Элемент телесного угла в координатах (θ, φ)",
        "Fig. 5. Solid-angle element in (θ, φ)",
    ),
    formula: "dω = sinθ dθ dφ;   h = dθ,  w = sinθ dφ",
    text: Tr::new(
        "Площадка на единичной сфере между θ и θ+dθ, φ и φ+dφ. Сторона вдоль меридиана \
             h = dθ, вдоль параллели (окружности радиуса sinθ) w = sinθ dφ. У полюса sinθ стремится к нулю \
             и площадка стягивается.",
        "The patch of the unit sphere between θ and θ+dθ, φ and φ+dφ. Its side along the \
             meridian is h = dθ, along the parallel (a circle of radius sinθ) w = sinθ dφ. \
             Toward the pole sinθ goes to 0 and the patch collapses.",
    ),
    steps: &[
        Tr::new("Углы θ и φ", "Angles θ and φ"),
        Tr::new("Площадка dθ × dφ", "Patch dθ × dφ"),
        Tr::new(
            "Стороны h и w, окружность радиуса sinθ",
            "Sides h and w, circle of radius sinθ",
        ),
    ],
};

impl Lesson for SphericalPatch {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lw = cx.line;
        let (t0, p0) = (self.theta_deg.to_radians(), self.phi_deg.to_radians());
        let (t1, p1) = (
            (self.theta_deg + self.dtheta_deg).to_radians(),
            (self.phi_deg + self.dphi_deg).to_radians(),
        );
        let scene = SphereScene {
            fill: if cx.step >= 1 {
                Fill::ThetaPhi {
                    theta0: t0,
                    theta1: t1,
                    phi0: p0,
                    phi1: p1,
                }
            } else {
                Fill::None
            },
            ..SphereScene::default()
        };
        // The corner (θ, φ) moves the patch; the opposite corner, once the patch is shown,
        // sets dθ and dφ.
        let mut handles = vec![Handle {
            at: on_sphere(t0, p0),
            color: Color32::from_rgb(255, 140, 30),
        }];
        if cx.step >= 1 {
            handles.push(Handle {
                at: on_sphere(t1, p1),
                color: Color32::LIGHT_RED,
            });
        }
        let (resp, proj, moved) = sphere::show_tracking_handles(
            ui,
            &mut self.camera,
            &scene,
            (cx.gpu, cx.line),
            None,
            &handles,
            &mut self.handles_on_screen,
        );
        if let Some(m) = moved {
            self.dragged(m.index, m.to);
        }
        let painter = ui.painter_at(resp.rect);
        let fg = ui.visuals().text_color();
        let axis = Stroke::new(1.5 * lw, fg);
        proj.line(&painter, DVec3::ZERO, 1.3 * DVec3::Z, axis);
        proj.text(&painter, 1.3 * DVec3::Z, "z", fg);
        let p = on_sphere(t0, p0);
        proj.line(
            &painter,
            DVec3::ZERO,
            p,
            Stroke::new(1.5 * lw, Color32::from_rgb(255, 140, 30)),
        );
        // θ arc on the meridian and φ arc on the equator.
        let n = 40;
        let arc_t: Vec<DVec3> = (0..=n)
            .map(|k| 0.35 * on_sphere(t0 * f64::from(k) / f64::from(n), p0))
            .collect();
        proj.polyline(
            &painter,
            &arc_t,
            Stroke::new(1.5 * lw, Color32::LIGHT_GREEN),
        );
        proj.text(
            &painter,
            0.4 * on_sphere(t0 * 0.5, p0),
            "θ",
            Color32::LIGHT_GREEN,
        );
        let arc_p: Vec<DVec3> = (0..=n)
            .map(|k| {
                0.5 * on_sphere(
                    std::f64::consts::FRAC_PI_2,
                    p0 * f64::from(k) / f64::from(n),
                )
            })
            .collect();
        proj.polyline(&painter, &arc_p, Stroke::new(1.5 * lw, Color32::LIGHT_BLUE));
        proj.text(
            &painter,
            0.55 * on_sphere(std::f64::consts::FRAC_PI_2, p0 * 0.5),
            "φ",
            Color32::LIGHT_BLUE,
        );
        proj.line(
            &painter,
            DVec3::ZERO,
            DVec3::X * 1.2,
            Stroke::new(1.0 * lw, fg),
        );
        proj.text(&painter, DVec3::X * 1.2, "x", fg);
        if cx.step >= 2 {
            draw_sides(&proj, &painter, [t0, t1, p0, p1], lw);
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        let patch = self.patch();
        // The patch's numbers appear with the patch (step 2), its sides with step 3.
        if cx.step >= 1 {
            readout(
                ui,
                lang.tr("площадь точно", "exact area"),
                &field(&patch, |p| p.exact),
                "sr",
            );
            readout(ui, "sinθ dθ dφ", &field(&patch, |p| p.approx), "sr");
            readout(
                ui,
                lang.tr("отн. ошибка", "rel. error"),
                &field(&patch, |p| p.rel_error),
                "",
            );
        }
        if cx.step >= 2 {
            readout(ui, "h = dθ", &field(&patch, |p| p.h), "");
            readout(ui, "w = sinθ dφ", &field(&patch, |p| p.w), "");
        }
        ui.separator();
        ui.add(egui::Slider::new(&mut self.theta_deg, THETA_DEG.0..=THETA_DEG.1).text("θ, °"));
        ui.add(egui::Slider::new(&mut self.phi_deg, 0.0..=360.0).text("φ, °"));
        ui.add(egui::Slider::new(&mut self.dtheta_deg, DTHETA_DEG.0..=DTHETA_DEG.1).text("dθ, °"));
        ui.add(egui::Slider::new(&mut self.dphi_deg, DPHI_DEG.0..=DPHI_DEG.1).text("dφ, °"));
        if ui.button(lang.tr("θ к полюсу", "θ to the pole")).clicked() {
            self.theta_deg = 0.0;
        }
    }

    fn saved(&mut self) -> Option<&mut dyn Saved> {
        Some(self)
    }
    fn saved_ref(&self) -> Option<&dyn Saved> {
        Some(self)
    }
}
