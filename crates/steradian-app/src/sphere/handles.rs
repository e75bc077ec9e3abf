//! Drag handles in the sphere view: points of the scene (a body's centre, the point P)
//! drawn as discs that the pointer picks up and moves in the plane through the point
//! parallel to the screen, so that the point stays under the pointer. While a handle is
//! held the camera neither turns nor reframes (the view would move under the pointer);
//! it reframes what changed when the handle is let go.

use eframe::egui;
use glam::DVec3;

use super::Projector;

/// A point of the scene the user can drag in the sphere view.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Handle {
    /// Where it is, world coordinates.
    pub at: DVec3,
    /// Its colour.
    pub color: egui::Color32,
}

/// A handle moved this frame: its index in the list given and its new place.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moved {
    /// Index of the handle in the list passed to the view.
    pub index: usize,
    /// The new world position.
    pub to: DVec3,
}

/// The pick radius of a handle, points (the drawn disc is smaller).
pub const PICK_RADIUS: f32 = 16.0;

/// What the view remembers while a handle is held: which one, and the view's target
/// and fit distance when it was picked up (kept for the drag), and where on the disc it
/// was taken (the handle's screen point minus the press), so that it does not jump.
#[derive(Debug, Clone, Copy)]
pub(super) struct Held {
    pub index: usize,
    pub target: DVec3,
    pub fit: f64,
    pub grab: egui::Vec2,
}

/// The handle nearest to `pos` within [`PICK_RADIUS`] on screen, if any.
#[must_use]
pub fn pick(proj: &Projector, handles: &[Handle], pos: egui::Pos2) -> Option<usize> {
    handles
        .iter()
        .enumerate()
        .filter_map(|(i, h)| proj.project(h.at).map(|s| (i, s.distance(pos))))
        .filter(|&(_, d)| d <= PICK_RADIUS)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}

/// Where the pointer at `pos` puts a handle that was at `at`: the point of the pointer's
/// ray in the plane through `at` parallel to the screen (`None` when the ray misses the
/// plane, behind the eye).
#[must_use]
pub fn drag_to(proj: &Projector, at: DVec3, pos: egui::Pos2) -> Option<DVec3> {
    let (origin, dir) = proj.ray(pos);
    let denom = dir.dot(proj.fwd);
    if denom.abs() < 1e-12 {
        return None;
    }
    let t = (at - origin).dot(proj.fwd) / denom;
    (t > 0.0).then(|| origin + t * dir)
}

/// Draws the handles: a disc with a light rim, larger when hovered or held.
pub(super) fn draw(
    painter: &egui::Painter,
    proj: &Projector,
    handles: &[Handle],
    hot: Option<usize>,
    line: f32,
) {
    for (i, h) in handles.iter().enumerate() {
        let Some(s) = proj.project(h.at) else {
            continue;
        };
        let r = if hot == Some(i) { 8.0 } else { 6.0 } * line;
        painter.circle(
            s,
            r,
            h.color,
            egui::Stroke::new(1.5 * line, egui::Color32::WHITE),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sphere::Camera;

    fn projector(orthographic: bool) -> Projector {
        let cam = Camera {
            orthographic,
            ..Camera::default()
        };
        let rect = egui::Rect::from_min_size(egui::pos2(10.0, 20.0), egui::vec2(800.0, 500.0));
        Projector::new(&cam, DVec3::new(0.2, -0.1, 0.5), rect)
    }

    #[test]
    fn a_dragged_point_lands_under_the_pointer_at_its_depth() {
        for ortho in [false, true] {
            let proj = projector(ortho);
            let at = DVec3::new(0.3, 0.4, 2.0);
            for pos in [egui::pos2(300.0, 200.0), egui::pos2(640.0, 410.0)] {
                let to = drag_to(&proj, at, pos).expect("the ray meets the plane");
                let back = proj.project(to).expect("in front of the eye");
                assert!(
                    back.distance(pos) < 1e-3,
                    "{back:?} vs {pos:?} (ortho {ortho})"
                );
                let depth = |p: DVec3| (p - proj.eye).dot(proj.fwd);
                assert!(
                    (depth(to) - depth(at)).abs() < 1e-9,
                    "moved parallel to the screen"
                );
            }
        }
    }

    #[test]
    fn the_nearest_handle_within_the_radius_is_picked() {
        let proj = projector(false);
        let red = egui::Color32::RED;
        let hs = [
            Handle {
                at: DVec3::ZERO,
                color: red,
            },
            Handle {
                at: DVec3::new(0.0, 0.0, 2.0),
                color: red,
            },
        ];
        let s1 = proj.project(hs[1].at).expect("on screen");
        assert_eq!(pick(&proj, &hs, s1 + egui::vec2(3.0, -2.0)), Some(1));
        let s0 = proj.project(hs[0].at).expect("on screen");
        assert_eq!(pick(&proj, &hs, s0), Some(0));
        assert_eq!(
            pick(&proj, &hs, s1 + egui::vec2(PICK_RADIUS + 1.0, 0.0)),
            None,
            "outside the radius nothing is picked"
        );
    }
}
