//! Lesson 2 — solid angle (lecture Fig. 2): ω = S / r², the area the radial projection
//! of a shape cuts from a sphere of radius r centred at P over r²; ω/4π of all directions.

use eframe::egui::{self, Color32};
use glam::DVec3;
use serde::{Deserialize, Serialize};
use steradian::geometry::{Receiver, Shape};
use steradian::radiometry::Emitter;
use steradian::scene::Scene;
use steradian::solid_angle;

use super::{Cx, Lesson, LessonInfo, Saved};
use crate::emitter::EmitterParams;
use crate::format::readout;
use crate::i18n::Tr;
use crate::sphere::{self, Camera, Fill, Handle, SphereScene};

/// The solid-angle lesson's state.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(default)]
pub struct SolidAngle {
    /// The emitter.
    pub emitter: EmitterParams,
    /// The point P (centre of the sphere).
    pub p: [f64; 3],
    /// Radius r of the sphere the projection is drawn on from step 4 (steps 1–3 use the
    /// unit sphere). 1.6 by default, so that entering step 4 visibly grows the sphere while
    /// ω = S/r² stays the same.
    pub r: f64,
    /// The camera.
    pub camera: Camera,
    /// Show a fixed demonstration set of sample points on the sphere.
    pub show_points: bool,
    /// Show the receiver's normal (+Z) and tangent plane (horizon) at P.
    pub show_horizon: bool,
    /// The demo points, kept while P and r stay the same (no per-frame rebuild).
    #[serde(skip)]
    pub points_cache: Option<sphere::PointSet>,
    /// A shape taken from a preset (used until the controls are touched).
    #[serde(skip)]
    pub preset: Option<Shape>,
    /// Where the view drew its drag handles last frame (the body's centre, then P), in
    /// screen points (not saved; for tests and tools that drive the view).
    #[serde(skip)]
    pub handles_on_screen: Vec<egui::Pos2>,
}

impl Default for SolidAngle {
    fn default() -> Self {
        Self {
            emitter: EmitterParams::default(),
            p: [0.0; 3],
            r: 1.6,
            camera: Camera::default(),
            show_points: false,
            show_horizon: false,
            points_cache: None,
            preset: None,
            handles_on_screen: Vec::new(),
        }
    }
}

impl SolidAngle {
    /// The shape shown (a preset's, or the one the controls build).
    ///
    /// # Errors
    /// The core's error for an invalid shape.
    pub fn shape(&self) -> steradian::Result<Shape> {
        match &self.preset {
            Some(s) => Ok(s.clone()),
            None => self.emitter.shape(),
        }
    }

    /// Moves the body by `d` (the preset's shape, or the controls' centre).
    pub fn move_body(&mut self, d: DVec3) {
        if let Some(s) = &self.preset {
            if let Ok(moved) = crate::emitter::translated(s, d) {
                self.preset = Some(moved);
            }
        } else {
            let c = DVec3::from_array(self.emitter.center) + d;
            self.emitter.center = c.to_array();
        }
    }

    /// ω of the shape seen from P, from the core.
    ///
    /// # Errors
    /// The core's error.
    pub fn omega(&self) -> steradian::Result<f64> {
        solid_angle::of_shape(DVec3::from_array(self.p), &self.shape()?)
    }
}

/// What the lesson is: id, title, figure, formula, text and steps in both languages.
pub const INFO: LessonInfo = LessonInfo {
    id: "solid_angle",
    title: Tr::new("Телесный угол", "Solid angle"),
    figure: Tr::new("Рис. 2. Телесный угол", "Fig. 2. Solid angle"),
    formula: "ω = S / r²  [sr];   0 ≤ ω ≤ 4π",
    text: Tr::new(
        "Телесный угол, под которым тело видно из точки P, — площадь его радиальной \
             проекции на единичную сферу с центром в P. На сфере радиуса r площадь проекции \
             S растёт как r², а ω = S/r² не меняется. Тело и точку P можно перетаскивать \
             за их маркеры.",
        "The solid angle a body subtends at P is the area of its radial projection onto \
             the unit sphere centred at P. On a sphere of radius r the projected area S grows \
             as r², while ω = S/r² stays the same. Drag the body or P by its handle.",
    ),
    steps: &[
        Tr::new("Тело и точка P", "The body and point P"),
        Tr::new("Лучи из P к контуру", "Rays from P to the outline"),
        Tr::new("Проекция на сферу", "Projection onto the sphere"),
        Tr::new("Сфера радиуса r: S/r²", "Sphere of radius r: S/r²"),
    ],
};

/// Points of the "points on the sphere" demonstration: enough to show the sphere's
/// surface, few enough (and small) that the projection stays visible through them.
const DEMO_POINTS: usize = 1500;

/// The exact method the core uses for `shape` (as [`solid_angle::method`] names it), in
/// words.
fn method_name(shape: &steradian::geometry::Shape, lang: crate::i18n::Lang) -> &'static str {
    use steradian::geometry::Shape;
    match shape {
        Shape::Triangle(_) | Shape::Polygon(_) | Shape::Rectangle(_) => lang.tr(
            "формула ван Остерома — Страки (веер треугольников)",
            "Van Oosterom–Strackee formula (a fan of triangles)",
        ),
        Shape::Disk(_) => lang.tr(
            "эллиптическая форма Пакстона (Карлсон), вдали ряд Лежандра",
            "Paxton's elliptic form (Carlson), far away a Legendre series",
        ),
        Shape::Sphere(_) => lang.tr(
            "сферический сегмент 2π(1 − cos α)",
            "spherical cap 2π(1 − cos α)",
        ),
    }
}

impl Lesson for SolidAngle {
    fn info(&self) -> &'static LessonInfo {
        &INFO
    }

    fn view(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let p = DVec3::from_array(self.p);
        let shape = self.shape().ok();
        let radius = if cx.step >= 3 { self.r } else { 1.0 };
        let focus = shape.as_ref().map(|s| 0.5 * (p + sphere::anchor(s)));
        let points = if self.show_points {
            let fresh = sphere::demo_points_id(DEMO_POINTS, p, radius);
            if self.points_cache.as_ref().is_none_or(|c| c.id != fresh) {
                self.points_cache = Some(sphere::demo_points(
                    DEMO_POINTS,
                    p,
                    radius,
                    Color32::from_rgb(120, 255, 200),
                ));
            }
            self.points_cache.clone()
        } else {
            None
        };
        let scene = SphereScene {
            center: p,
            radius,
            shape: shape.clone(),
            fill: if cx.step >= 2 {
                Fill::Projection
            } else {
                Fill::None
            },
            focus,
            horizon: self.show_horizon.then_some(DVec3::Z),
            points: points.clone(),
            ..SphereScene::default()
        };
        // Drag handles: the body's centre and P.
        let mut handles = Vec::with_capacity(2);
        if let Some(s) = &shape {
            handles.push(Handle {
                at: sphere::anchor(s),
                color: Color32::from_rgb(250, 230, 120),
            });
        }
        handles.push(Handle {
            at: p,
            color: ui.visuals().text_color(),
        });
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
            if m.index + 1 == handles.len() {
                self.p = m.to.to_array();
            } else {
                self.move_body(m.to - handles[m.index].at);
            }
        }
        let painter = ui.painter_at(resp.rect);
        if let Some(shape) = &shape {
            let out = sphere::outline(shape, p, 48);
            let every = if out.len() > 12 { 6 } else { 1 };
            if cx.step >= 1 {
                sphere::draw_rays(
                    &proj,
                    &painter,
                    p,
                    (&out, every),
                    Color32::from_rgb(250, 230, 120),
                    cx.line,
                );
            } else {
                proj.polyline(
                    &painter,
                    &out,
                    egui::Stroke::new(2.0 * cx.line, Color32::from_rgb(250, 230, 120)),
                );
            }
        }
        proj.text(&painter, p, "P", ui.visuals().text_color());
        if self.show_horizon {
            let n = p + 1.4 * radius * DVec3::Z;
            proj.line(
                &painter,
                p,
                n,
                egui::Stroke::new(2.5 * cx.line, Color32::LIGHT_GREEN),
            );
            proj.text(&painter, n, "n", Color32::LIGHT_GREEN);
        }
    }

    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        let omega = self.omega();
        // Each readout appears with the step that explains it: ω with the projection onto
        // the unit sphere (step 3), S and S/r² with the sphere of radius r (step 4).
        if cx.step >= 2 {
            readout(ui, "ω", &omega, "sr");
            readout(
                ui,
                "ω/4π",
                &omega.clone().map(solid_angle::fraction_of_sphere),
                "",
            );
            if let Ok(shape) = self.shape() {
                ui.label(format!(
                    "{}: {}",
                    lang.tr("метод", "method"),
                    method_name(&shape, lang)
                ));
            }
            ui.separator();
        }
        ui.add(
            egui::Slider::new(&mut self.r, 0.2..=3.0)
                .text(lang.tr("радиус сферы r", "sphere radius r")),
        );
        let s = omega
            .clone()
            .and_then(|w| steradian::solid_angle::area_on_sphere(w, self.r));
        if cx.step >= 3 {
            readout(ui, "S", &s, "");
            readout(
                ui,
                "S/r²",
                &s.and_then(|s| steradian::solid_angle::from_area_on_sphere(s, self.r)),
                "sr",
            );
        }
        ui.separator();
        if self.emitter.ui(ui, lang) {
            self.preset = None;
        }
        if self.preset.is_some() {
            ui.label(lang.tr("(форма из пресета)", "(shape from a preset)"));
        }
        ui.checkbox(
            &mut self.show_points,
            lang.tr("точки на сфере (демо)", "points on the sphere (demo)"),
        );
        ui.checkbox(
            &mut self.show_horizon,
            lang.tr(
                "нормаль и горизонт приёмника",
                "receiver normal and horizon",
            ),
        );
        ui.label(lang.tr("Точка P", "Point P"));
        ui.horizontal(|ui| {
            for (c, name) in self.p.iter_mut().zip(["x", "y", "z"]) {
                ui.add(
                    egui::DragValue::new(c)
                        .speed(0.02)
                        .prefix(format!("{name} ")),
                );
            }
        });
    }

    fn saved(&mut self) -> Option<&mut dyn Saved> {
        Some(self)
    }
    fn saved_ref(&self) -> Option<&dyn Saved> {
        Some(self)
    }
    fn apply_scene(&mut self, _name: &str, scene: &Scene) -> bool {
        let Some(e) = scene.emitters().first() else {
            return false;
        };
        self.p = scene.receiver().point().to_array();
        self.preset = Some(e.shape().clone());
        true
    }
    fn scene(&self) -> Option<steradian::Result<Scene>> {
        Some((|| {
            let p = DVec3::from_array(self.p);
            Scene::new(
                Receiver::new(p, DVec3::Z)?,
                None,
                vec![Emitter::new(self.shape()?, 1.0, true)?],
            )
        })())
    }
}
