//! The sphere view's orbit camera (drag, scroll, double-click) and the projector that maps
//! world points to the screen the same way the shader does, for the lines drawn over it.

use eframe::egui;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// An orbit camera around the view's target (the point P).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Camera {
    /// Azimuth of the eye around +Z, radians.
    pub yaw: f64,
    /// Elevation of the eye above the XY plane, radians.
    pub pitch: f64,
    /// Distance of the eye from the target.
    pub distance: f64,
    /// Vertical field of view, radians (perspective).
    pub fov: f64,
    /// Orthographic projection (used by tests and for symmetric views).
    pub orthographic: bool,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            yaw: -0.9,
            pitch: 0.45,
            distance: 6.0,
            fov: 0.6,
            orthographic: false,
        }
    }
}

impl Camera {
    /// Applies the drag (rotate), scroll / pinch (zoom) and double-click (reset) of a response.
    pub fn handle(&mut self, ui: &egui::Ui, response: &egui::Response) {
        if response.double_clicked() {
            let ortho = self.orthographic;
            *self = Self::default();
            self.orthographic = ortho;
            return;
        }
        if response.dragged() {
            let d = response.drag_delta();
            self.yaw -= f64::from(d.x) * 0.01;
            self.pitch = (self.pitch + f64::from(d.y) * 0.01).clamp(-1.5, 1.5);
        }
        if response.hovered() {
            let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
            let mut factor = (-f64::from(scroll) * 0.002).exp();
            if (zoom - 1.0).abs() > f32::EPSILON {
                factor /= f64::from(zoom);
            }
            self.distance = (self.distance * factor).clamp(1.2, 60.0);
        }
    }

    /// The eye's orthonormal basis (eye, right, up, forward) around `target`.
    #[must_use]
    pub fn basis(&self, target: DVec3) -> (DVec3, DVec3, DVec3, DVec3) {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let eye = target + self.distance * DVec3::new(cp * cy, cp * sy, sp);
        let fwd = (target - eye).normalize_or(DVec3::NEG_Z);
        let right = fwd.cross(DVec3::Z).normalize_or(DVec3::X);
        let up = right.cross(fwd);
        (eye, right, up, fwd)
    }
}

/// Maps world points to screen points for the current frame of a view (the same
/// projection the shader uses).
#[derive(Debug, Clone, Copy)]
pub struct Projector {
    /// The view's rectangle on screen, points.
    pub rect: egui::Rect,
    pub(super) eye: DVec3,
    pub(super) right: DVec3,
    pub(super) up: DVec3,
    pub(super) fwd: DVec3,
    pub(super) half_w: f64,
    pub(super) half_h: f64,
    perspective: bool,
}

impl Projector {
    pub(super) fn new(camera: &Camera, target: DVec3, rect: egui::Rect) -> Self {
        let (eye, right, up, fwd) = camera.basis(target);
        let aspect = f64::from(rect.width().max(1.0)) / f64::from(rect.height().max(1.0));
        let (half_w, half_h) = if camera.orthographic {
            let h = camera.distance * (camera.fov * 0.5).tan();
            (h * aspect, h)
        } else {
            let h = (camera.fov * 0.5).tan();
            (h * aspect, h)
        };
        Self {
            rect,
            eye,
            right,
            up,
            fwd,
            half_w,
            half_h,
            perspective: !camera.orthographic,
        }
    }

    /// The screen position of a world point, or `None` behind the eye.
    #[must_use]
    pub fn project(&self, p: DVec3) -> Option<egui::Pos2> {
        let v = p - self.eye;
        let z = v.dot(self.fwd);
        let (x, y) = if self.perspective {
            if z <= 1e-6 {
                return None;
            }
            (
                v.dot(self.right) / (z * self.half_w),
                v.dot(self.up) / (z * self.half_h),
            )
        } else {
            (
                v.dot(self.right) / self.half_w,
                v.dot(self.up) / self.half_h,
            )
        };
        let c = self.rect.center();
        Some(egui::pos2(
            c.x + (x as f32) * self.rect.width() * 0.5,
            c.y - (y as f32) * self.rect.height() * 0.5,
        ))
    }

    /// Draws a world-space segment.
    pub fn line(&self, painter: &egui::Painter, a: DVec3, b: DVec3, stroke: egui::Stroke) {
        if let (Some(p), Some(q)) = (self.project(a), self.project(b)) {
            painter.line_segment([p, q], stroke);
        }
    }

    /// Draws a world-space polyline.
    pub fn polyline(&self, painter: &egui::Painter, pts: &[DVec3], stroke: egui::Stroke) {
        let v: Vec<egui::Pos2> = pts.iter().filter_map(|p| self.project(*p)).collect();
        if v.len() >= 2 {
            painter.add(egui::Shape::line(v, stroke));
        }
    }

    /// Writes a label at a world point.
    pub fn text(&self, painter: &egui::Painter, p: DVec3, text: &str, color: egui::Color32) {
        if let Some(s) = self.project(p) {
            painter.text(
                s,
                egui::Align2::LEFT_BOTTOM,
                text,
                egui::FontId::proportional(16.0),
                color,
            );
        }
    }
}
