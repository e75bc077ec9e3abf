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
    /// The radius of what the view last framed (not saved): when what is drawn grows or
    /// shrinks (a distance slider), the camera reframes it ([`Camera::frame`]).
    #[serde(skip)]
    pub framed: Option<f64>,
    /// The distance at which the last framed content fills the view (not saved).
    #[serde(skip)]
    pub fit: f64,
    /// Whether the user zoomed since the content last changed size (not saved): then
    /// [`Camera::distance`] alone is used.
    #[serde(skip)]
    pub manual: bool,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            yaw: -0.9,
            pitch: 0.45,
            distance: 6.0,
            fov: 0.6,
            orthographic: false,
            framed: None,
            fit: 0.0,
            manual: false,
        }
    }
}

impl Camera {
    /// Applies the drag (rotate, unless `rotate` is false: a drag handle is held), scroll /
    /// pinch (zoom) and double-click (reset) of a response.
    pub fn handle(&mut self, ui: &egui::Ui, response: &egui::Response, rotate: bool) {
        if response.double_clicked() {
            let ortho = self.orthographic;
            *self = Self::default();
            self.orthographic = ortho;
            return;
        }
        if rotate && response.dragged() {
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
            if (factor - 1.0).abs() > 1e-12 {
                // Zoom from what is shown; the saved distance follows the user's zoom.
                self.distance = (self.view_distance() * factor).clamp(1.2, 600.0);
                self.manual = true;
            }
        }
    }

    /// The eye's distance from the target this frame: the saved [`Camera::distance`], or
    /// farther when what the view draws would not fit at it (until the user zooms).
    #[must_use]
    pub fn view_distance(&self) -> f64 {
        if self.manual {
            self.distance
        } else {
            self.distance.max(self.fit)
        }
    }

    /// The distance at which a ball of radius `bound` around the target just fills the
    /// view of aspect ratio `aspect` (width / height): `bound / sin(α)` with α the smaller
    /// half field of view (perspective), `bound / tan(α)` (orthographic).
    #[must_use]
    pub fn fit_distance(&self, bound: f64, aspect: f64) -> f64 {
        let t = (self.fov * 0.5).tan();
        let alpha = t.min(t * aspect.max(1e-3)).atan();
        if self.orthographic {
            bound / alpha.tan()
        } else {
            bound / alpha.sin()
        }
    }

    /// Frames what the view draws, a ball of radius `bound` around the target: the view
    /// moves out to [`Camera::fit_distance`] when the saved distance does not show it all,
    /// and comes back when it shrinks; a change of size by more than 1 % (a distance
    /// slider) ends a zoom of the user's ([`Camera::manual`]). Nothing saved changes.
    pub fn frame(&mut self, bound: f64, aspect: f64) {
        if !(bound.is_finite() && bound > 0.0) {
            return;
        }
        if self.framed.is_none_or(|b| (b - bound).abs() > 0.01 * b) {
            if self.framed.is_some() {
                self.manual = false;
            }
            self.framed = Some(bound);
        }
        self.fit = self.fit_distance(bound, aspect).min(600.0);
    }

    /// The eye's orthonormal basis (eye, right, up, forward) around `target`.
    #[must_use]
    pub fn basis(&self, target: DVec3) -> (DVec3, DVec3, DVec3, DVec3) {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let eye = target + self.view_distance() * DVec3::new(cp * cy, cp * sy, sp);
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
            let h = camera.view_distance() * (camera.fov * 0.5).tan();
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

    /// The ray through the screen point `pos`: its origin (the eye, or the point on the
    /// image plane for an orthographic view) and its direction (not normalised; its
    /// component along the view direction is 1). The inverse of [`Projector::project`].
    #[must_use]
    pub fn ray(&self, pos: egui::Pos2) -> (DVec3, DVec3) {
        let c = self.rect.center();
        let x = f64::from(2.0 * (pos.x - c.x) / self.rect.width().max(1.0));
        let y = f64::from(-2.0 * (pos.y - c.y) / self.rect.height().max(1.0));
        let side = x * self.half_w * self.right + y * self.half_h * self.up;
        if self.perspective {
            (self.eye, self.fwd + side)
        } else {
            (self.eye + side, self.fwd)
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn inside(cam: &Camera, bound: f64, rect: egui::Rect) -> bool {
        let proj = Projector::new(cam, DVec3::ZERO, rect);
        let (_, right, up, _) = cam.basis(DVec3::ZERO);
        [up, -up, right, -right].iter().all(|d| {
            proj.project(bound * *d)
                .is_some_and(|p| rect.expand(0.5).contains(p))
        })
    }

    #[test]
    fn a_growing_scene_is_reframed_and_the_saved_distance_is_left_alone() {
        let rect = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(800.0, 500.0));
        let aspect = 1.6;
        let mut cam = Camera::default();
        let saved = ron::to_string(&cam).expect("serialises");
        cam.frame(1.15, aspect);
        assert!(
            (cam.view_distance() - 6.0).abs() < 1e-12,
            "the unit sphere fits at 6"
        );
        for bound in [2.0, 3.5, 8.0] {
            cam.frame(bound, aspect);
            assert!(cam.view_distance() > 6.0, "moved out for {bound}");
            assert!(inside(&cam, bound, rect), "a ball of {bound} is on screen");
        }
        assert_eq!(
            ron::to_string(&cam).expect("serialises"),
            saved,
            "nothing saved changed"
        );
        cam.frame(1.15, aspect);
        assert!(
            (cam.view_distance() - 6.0).abs() < 1e-12,
            "back when it shrinks"
        );
    }

    #[test]
    fn orthographic_views_fit_too() {
        let rect = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(400.0, 600.0));
        let mut cam = Camera {
            orthographic: true,
            ..Camera::default()
        };
        cam.frame(4.0, 400.0 / 600.0);
        assert!(inside(&cam, 4.0, rect), "a tall view fits the width");
    }
}
