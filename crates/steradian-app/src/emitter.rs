//! Editable emitter parameters (kind, position, orientation, size) and the core shape
//! they build. Building the vertices from a centre, two angles and sizes is the only
//! geometry here (placing the input); the core validates the shape and computes with it.

use eframe::egui;
use glam::DVec3;
use serde::{Deserialize, Serialize};
use steradian::geometry::{Disk, Polygon, Rectangle, Shape, Sphere, Triangle};

use crate::i18n::Lang;

/// `shape` moved by `d` (every point plus `d`; orientation and size kept).
///
/// # Errors
/// The core's error when the moved shape is invalid (a non-finite coordinate).
pub fn translated(shape: &Shape, d: DVec3) -> steradian::Result<Shape> {
    Ok(match shape {
        Shape::Triangle(t) => {
            let [a, b, c] = t.vertices();
            Shape::Triangle(Triangle::new([a + d, b + d, c + d])?)
        }
        Shape::Polygon(p) => {
            Shape::Polygon(Polygon::new(p.vertices().iter().map(|v| *v + d).collect())?)
        }
        Shape::Rectangle(r) => Shape::Rectangle(Rectangle::new(r.corner() + d, r.edges())?),
        Shape::Disk(k) => Shape::Disk(Disk::new(k.center() + d, k.normal(), k.radius())?),
        Shape::Sphere(s) => Shape::Sphere(Sphere::new(s.center() + d, s.radius())?),
    })
}

/// A row "centre x … y … z …" of drag values for a shape's centre; returns whether the
/// user changed it.
pub fn centre_row(ui: &mut egui::Ui, lang: Lang, center: &mut [f64; 3]) -> bool {
    ui.horizontal(|ui| {
        ui.label(lang.tr("центр", "centre"));
        let mut changed = false;
        for (c, name) in center.iter_mut().zip(["x", "y", "z"]) {
            changed |= ui
                .add(
                    egui::DragValue::new(c)
                        .speed(0.02)
                        .prefix(format!("{name} ")),
                )
                .changed();
        }
        changed
    })
    .inner
}

/// The five emitter shapes of the core.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Kind {
    /// Equilateral triangle.
    Triangle,
    /// Regular hexagon.
    Polygon,
    /// Rectangle.
    Rectangle,
    /// Disk.
    Disk,
    /// Sphere.
    Sphere,
}

impl Kind {
    /// All kinds, in menu order.
    pub const ALL: [Self; 5] = [
        Self::Triangle,
        Self::Polygon,
        Self::Rectangle,
        Self::Disk,
        Self::Sphere,
    ];

    /// Name in the interface language.
    #[must_use]
    pub fn name(self, lang: Lang) -> &'static str {
        match self {
            Self::Triangle => lang.tr("треугольник", "triangle"),
            Self::Polygon => lang.tr("многоугольник", "polygon"),
            Self::Rectangle => lang.tr("прямоугольник", "rectangle"),
            Self::Disk => lang.tr("диск", "disk"),
            Self::Sphere => lang.tr("шар", "sphere"),
        }
    }
}

/// An emitter placed by centre, orientation and size.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct EmitterParams {
    /// The shape kind.
    pub kind: Kind,
    /// Centre.
    pub center: [f64; 3],
    /// Tilt of the face normal away from −Z (toward the centre's direction), degrees.
    pub tilt_deg: f64,
    /// Rotation of the normal's tilt plane about Z, degrees.
    pub turn_deg: f64,
    /// Size: side (triangle, polygon circumradius, rectangle width) or radius (disk, sphere).
    pub size: f64,
    /// Rectangle height.
    pub size2: f64,
}

impl Default for EmitterParams {
    fn default() -> Self {
        Self {
            kind: Kind::Rectangle,
            center: [0.0, 0.0, 2.0],
            tilt_deg: 0.0,
            turn_deg: 0.0,
            size: 1.5,
            size2: 1.0,
        }
    }
}

impl EmitterParams {
    /// The face's basis: (u, v, n) with n the normal (−Z rotated by tilt about the turned axis).
    fn frame(&self) -> (DVec3, DVec3, DVec3) {
        let q = glam::DQuat::from_rotation_z(self.turn_deg.to_radians())
            * glam::DQuat::from_rotation_y(self.tilt_deg.to_radians());
        (q * DVec3::X, q * DVec3::NEG_Y, q * DVec3::NEG_Z)
    }

    /// The core shape (its constructor validates the values).
    ///
    /// # Errors
    /// The core's error for an invalid shape (e.g. size ≤ 0).
    pub fn shape(&self) -> steradian::Result<Shape> {
        let c = DVec3::from_array(self.center);
        let (u, v, n) = self.frame();
        let s = self.size;
        Ok(match self.kind {
            Kind::Triangle => {
                let ring: Vec<DVec3> = (0..3)
                    .map(|k| {
                        let a = std::f64::consts::TAU * f64::from(k) / 3.0;
                        c + s * (a.cos() * u + a.sin() * v)
                    })
                    .collect();
                Shape::Triangle(Triangle::new([ring[0], ring[1], ring[2]])?)
            }
            Kind::Polygon => {
                let ring: Vec<DVec3> = (0..6)
                    .map(|k| {
                        let a = std::f64::consts::TAU * f64::from(k) / 6.0;
                        c + s * (a.cos() * u + a.sin() * v)
                    })
                    .collect();
                Shape::Polygon(Polygon::new(ring)?)
            }
            Kind::Rectangle => {
                let e1 = s * u;
                let e2 = self.size2 * v;
                Shape::Rectangle(Rectangle::new(c - 0.5 * e1 - 0.5 * e2, [e1, e2])?)
            }
            Kind::Disk => Shape::Disk(Disk::new(c, n, s)?),
            Kind::Sphere => Shape::Sphere(Sphere::new(c, s)?),
        })
    }

    /// Controls for the parameters; returns whether anything changed.
    pub fn ui(&mut self, ui: &mut egui::Ui, lang: Lang) -> bool {
        let mut changed = false;
        egui::ComboBox::from_label(lang.tr("форма", "shape"))
            .selected_text(self.kind.name(lang))
            .show_ui(ui, |ui| {
                for k in Kind::ALL {
                    changed |= ui
                        .selectable_value(&mut self.kind, k, k.name(lang))
                        .changed();
                }
            });
        changed |= centre_row(ui, lang, &mut self.center);
        if self.kind != Kind::Sphere {
            changed |= ui
                .add(
                    egui::Slider::new(&mut self.tilt_deg, -89.0..=89.0)
                        .text(lang.tr("наклон, °", "tilt, °")),
                )
                .changed();
            changed |= ui
                .add(
                    egui::Slider::new(&mut self.turn_deg, -180.0..=180.0)
                        .text(lang.tr("поворот, °", "turn, °")),
                )
                .changed();
        }
        let size_name = match self.kind {
            Kind::Disk | Kind::Sphere => lang.tr("радиус", "radius"),
            Kind::Rectangle => lang.tr("ширина", "width"),
            _ => lang.tr("размер", "size"),
        };
        changed |= ui
            .add(
                egui::Slider::new(&mut self.size, 0.01..=4.0)
                    .logarithmic(true)
                    .text(size_name),
            )
            .changed();
        if self.kind == Kind::Rectangle {
            changed |= ui
                .add(
                    egui::Slider::new(&mut self.size2, 0.01..=4.0)
                        .logarithmic(true)
                        .text(lang.tr("высота", "height")),
                )
                .changed();
        }
        changed
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_translated_shape_has_every_point_moved_and_the_same_size() {
        let d = DVec3::new(0.3, -1.2, 0.7);
        for kind in Kind::ALL {
            let params = EmitterParams {
                kind,
                tilt_deg: 25.0,
                ..EmitterParams::default()
            };
            let shape = params.shape().expect("valid");
            let moved = translated(&shape, d).expect("valid");
            let c = DVec3::from_array(params.center) + d;
            let by_hand = EmitterParams {
                center: c.to_array(),
                ..params
            }
            .shape()
            .expect("valid");
            assert!((moved.area() - shape.area()).abs() < 1e-12, "{kind:?} area");
            match (moved.polygon_vertices(), by_hand.polygon_vertices()) {
                (Some(a), Some(b)) => {
                    for (p, q) in a.iter().zip(&b) {
                        assert!((*p - *q).length() < 1e-12, "{kind:?} vertex");
                    }
                }
                _ => assert!(
                    (crate::sphere::anchor(&moved) - c).length() < 1e-12,
                    "{kind:?} centre"
                ),
            }
        }
    }
}
