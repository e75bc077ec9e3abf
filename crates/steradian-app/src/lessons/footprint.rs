//! Lesson 4 — the area dA cut by a cone dω (lecture Fig. 4): a small cone of directions
//! from P meets a plane at distance r whose normal makes the angle θ with the cone's axis;
//! its footprint has the area dA = r² dω / cosθ.

use eframe::egui::{self, Color32};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use steradian::geometry::Disk;
use steradian::solid_angle;

use super::{Cx, Lesson, LessonInfo, Saved};
use crate::emitter::{EmitterParams, Kind};
use crate::format::readout;
use crate::i18n::Tr;
use crate::sphere::{self, Camera, Fill, Handle, SphereScene};

/// The footprint lesson's state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Footprint {
    /// Half-angle α of the cone, degrees.
    pub half_angle_deg: f64,
    /// Distance r along the axis to the plane.
    pub distance: f64,
    /// Tilt θ of the plane's normal from the axis, degrees.
    pub tilt_deg: f64,
    /// The camera.
    pub camera: Camera,
    /// Where the view drew its drag handles last frame, screen points: the plane's
    /// centre on the axis (it sets r), then from step 2 the tip of the plane's normal (it
    /// sets θ). Not saved; for tests and tools that drive the view.
    #[serde(skip)]
    pub handles_on_screen: Vec<egui::Pos2>,
}

/// The sliders' ranges: r, and θ in degrees.
const DISTANCE: (f64, f64) = (0.5, 4.0);
const TILT_DEG: (f64, f64) = (0.0, 80.0);
/// Length of the drawn normal (and of its handle's arm).
const NORMAL_LENGTH: f64 = 0.6;

impl Default for Footprint {
    fn default() -> Self {
        Self {
            half_angle_deg: 6.0,
            distance: 2.0,
            tilt_deg: 40.0,
            camera: Camera::default(),
            handles_on_screen: Vec::new(),
        }
    }
}

impl Footprint {
    /// The cone's aperture: the disk at unit distance on the axis whose rim lies on the cone.
    fn aperture(&self) -> steradian::Result<Disk> {
        Disk::new(DVec3::Z, DVec3::Z, self.half_angle_deg.to_radians().tan())
    }

    /// dω of the cone, from the core (the disk solid angle of its aperture).
    ///
    /// # Errors
    /// The core's error.
    pub fn domega(&self) -> steradian::Result<f64> {
        solid_angle::disk(DVec3::ZERO, &self.aperture()?)
    }

    /// dA = r² dω / cosθ, from the core.
    ///
    /// # Errors
    /// The core's error.
    pub fn area(&self) -> steradian::Result<f64> {
        steradian::patch::footprint_area(
            self.domega()?,
            self.distance,
            self.tilt_deg.to_radians().cos(),
        )
    }

    /// Handle `index` dragged to `to` (world): the centre sets r = its height on the
    /// axis; the normal's tip sets θ = the angle of (tip − centre) from the axis (either
    /// way along it), both within the sliders' ranges.
    fn dragged(&mut self, index: usize, to: DVec3) {
        if index == 0 {
            self.distance = to.z.clamp(DISTANCE.0, DISTANCE.1);
            return;
        }
        let d = to - DVec3::new(0.0, 0.0, self.distance);
        let across = d.x.hypot(d.y);
        if across > 0.0 || d.z != 0.0 {
            let theta = across.atan2(d.z.abs()).to_degrees();
            self.tilt_deg = theta.clamp(TILT_DEG.0, TILT_DEG.1);
        }
    }

    fn plane(&self) -> EmitterParams {
        EmitterParams {
            kind: Kind::Rectangle,
            center: [0.0, 0.0, self.distance],
            tilt_deg: self.tilt_deg,
            turn_deg: 0.0,
            size: 2.4,
            size2: 2.4,
        }
    }
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "footprint",
    title: Tr::new("Площадка, вырезаемая dω", "Area cut by dω"),
    figure: Tr::new(
        "Рис. 4. Площадка dA, вырезаемая телесным углом dω",
        "Fig. 4. Area dA cut by a solid angle dω",
    ),
    formula: "dA = r² dω / cosθ",
    text: Tr::new(
        "Узкий конус направлений dω из точки P пересекает плоскость на расстоянии r, \
             нормаль которой повёрнута на угол θ от оси конуса. Площадь следа dA = r² dω / cosθ: \
             растёт с r² и с наклоном.",
        "A narrow cone of directions dω from P meets a plane at distance r whose normal is \
             tilted by θ from the cone's axis. The footprint's area dA = r² dω / cosθ grows \
             with r² and with the tilt.",
    ),
    steps: &[
        Tr::new("Конус dω из P", "Cone dω from P"),
        Tr::new(
            "Наклонная плоскость на расстоянии r",
            "Tilted plane at distance r",
        ),
        Tr::new("След dA на плоскости", "Footprint dA on the plane"),
    ],
};

impl Lesson for Footprint {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let alpha = self.half_angle_deg.to_radians();
        let scene = SphereScene {
            shape: if cx.step >= 1 {
                self.plane().shape().ok()
            } else {
                None
            },
            fill: if cx.step >= 2 || cx.step == 0 {
                Fill::Cone {
                    axis: DVec3::Z,
                    cos_half: alpha.cos(),
                }
            } else {
                Fill::None
            },
            focus: Some(DVec3::new(0.0, 0.0, 0.5 * self.distance)),
            ..SphereScene::default()
        };
        let c = DVec3::new(0.0, 0.0, self.distance);
        let n = self.plane().shape().ok().and_then(|s| s.normal());
        // The plane's centre slides along the axis (r); the tip of its normal turns it (θ).
        let mut handles = vec![Handle {
            at: c,
            color: Color32::from_rgb(250, 230, 120),
        }];
        if let Some(n) = n.filter(|_| cx.step >= 1) {
            handles.push(Handle {
                at: c + NORMAL_LENGTH * n,
                color: Color32::LIGHT_GREEN,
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
        // Rays along the cone, up to the plane (or to length r before it is shown).
        if let Ok(aperture) = self.aperture() {
            let rim = sphere::outline(&steradian::geometry::Shape::Disk(aperture), DVec3::ZERO, 24);
            for q in rim.iter().step_by(3) {
                let end = match n {
                    Some(n) if cx.step >= 1 && q.dot(n).abs() > 1e-9 => *q * (c.dot(n) / q.dot(n)),
                    _ => *q * self.distance,
                };
                proj.line(
                    &painter,
                    DVec3::ZERO,
                    end,
                    egui::Stroke::new(1.0 * cx.line, Color32::from_rgb(255, 140, 30)),
                );
            }
            if let Some(n) = n.filter(|_| cx.step >= 1) {
                let tip = c + NORMAL_LENGTH * n;
                proj.line(
                    &painter,
                    c,
                    tip,
                    egui::Stroke::new(2.0 * cx.line, Color32::LIGHT_GREEN),
                );
                proj.text(&painter, tip, "n", Color32::LIGHT_GREEN);
            }
        }
        proj.text(&painter, DVec3::ZERO, "P", ui.visuals().text_color());
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        readout(ui, "dω", &self.domega(), "sr");
        // The footprint's area appears with its step (3: the footprint on the plane).
        if cx.step >= 2 {
            readout(ui, "dA", &self.area(), "");
        }
        ui.separator();
        ui.add(
            egui::Slider::new(&mut self.half_angle_deg, 0.5..=20.0)
                .text(lang.tr("полуугол конуса, °", "cone half-angle, °")),
        );
        ui.add(egui::Slider::new(&mut self.distance, DISTANCE.0..=DISTANCE.1).text("r"));
        ui.add(egui::Slider::new(&mut self.tilt_deg, TILT_DEG.0..=TILT_DEG.1).text("θ, °"));
    }

    fn saved(&mut self) -> Option<&mut dyn Saved> {
        Some(self)
    }
    fn saved_ref(&self) -> Option<&dyn Saved> {
        Some(self)
    }
}
