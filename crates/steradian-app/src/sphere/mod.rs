//! The unit-sphere view: an orbit camera and a wgpu paint callback (egui's
//! `custom3d_wgpu` pattern) that draws the translucent sphere centred at P with its
//! latitude/longitude lines, the emitter shape in space, the exact radial projection of
//! the shape onto the sphere (per pixel, in the fragment shader), the receiver's tangent
//! plane and instanced sample points. Lines (rays, normals, outlines) are drawn over it
//! with egui's painter through [`Projector`].
//!
//! Only view transforms happen here (f32 on the GPU); every number shown comes from the core.

use std::sync::Arc;

use eframe::egui;
use eframe::egui_wgpu;
use glam::DVec3;
use steradian::geometry::Shape;

mod camera;
mod gpu;
mod handles;
mod overlay;

pub use camera::{Camera, Projector};
pub use gpu::install;
pub use handles::{Handle, Moved, PICK_RADIUS, drag_to, pick};
pub use overlay::{anchor, demo_points, demo_points_id, draw_rays, outline};

/// Most vertices of a polygon the shader takes (the length of its uniform array); a
/// polygon with more is not drawn and the view says so ([`too_many_vertices`]).
pub const MAX_VERTICES: usize = 64;

/// Most sample points drawn at once.
pub const MAX_POINTS: usize = 100_000;

/// The region filled on the sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fill {
    /// Nothing filled.
    None,
    /// The radial projection of the shape (directions from P that hit it).
    Projection,
    /// A cone of directions: unit axis and cosine of the half-angle.
    Cone {
        /// Unit axis.
        axis: DVec3,
        /// cos of the half-angle.
        cos_half: f64,
    },
    /// θ in [θ₀, θ₁], φ in [φ₀, φ₁] about +Z at P, radians.
    ThetaPhi {
        /// θ₀.
        theta0: f64,
        /// θ₁.
        theta1: f64,
        /// φ₀.
        phi0: f64,
        /// φ₁.
        phi1: f64,
    },
}

/// One sample point: position and colour (straight alpha), radius in pixels.
#[derive(Debug, Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub struct PointInstance {
    /// xyz world position, w = radius in pixels.
    pub pos: [f32; 4],
    /// RGBA, 0..1.
    pub color: [f32; 4],
}

impl PointInstance {
    /// A point at `p` of `radius_px` pixels in `color`.
    #[must_use]
    pub fn new(p: DVec3, radius_px: f32, color: egui::Rgba) -> Self {
        let v = p.as_vec3();
        Self {
            pos: [v.x, v.y, v.z, radius_px],
            color: color.to_array(),
        }
    }
}

/// A set of sample points with an identity: the GPU buffer is refilled only when `id` changes.
#[derive(Debug, Clone)]
pub struct PointSet {
    /// Identity of the contents (change it when the points change).
    pub id: u64,
    /// The points (at most [`MAX_POINTS`] are drawn).
    pub points: Arc<Vec<PointInstance>>,
}

/// What the sphere view draws.
#[derive(Debug, Clone)]
pub struct SphereScene {
    /// The centre P of the sphere (the receiver point).
    pub center: DVec3,
    /// The sphere's radius (1 for the unit sphere).
    pub radius: f64,
    /// The receiver normal, when the tangent plane (horizon) is drawn.
    pub horizon: Option<DVec3>,
    /// The emitter shape.
    pub shape: Option<Shape>,
    /// Whether the shape itself is drawn in space.
    pub draw_shape: bool,
    /// The filled region on the sphere.
    pub fill: Fill,
    /// Latitude / longitude lines.
    pub grid: bool,
    /// Flat opaque colours (sphere blue, fill red, nothing else) for pixel-counting tests.
    pub test_palette: bool,
    /// Sample points.
    pub points: Option<PointSet>,
    /// The point the camera orbits (the centre P when `None`).
    pub focus: Option<DVec3>,
}

impl Default for SphereScene {
    fn default() -> Self {
        Self {
            center: DVec3::ZERO,
            radius: 1.0,
            horizon: None,
            shape: None,
            draw_shape: true,
            fill: Fill::Projection,
            grid: true,
            test_palette: false,
            points: None,
            focus: None,
        }
    }
}

/// Shows the sphere view in `size` (the whole available space when `None`), applies the
/// camera controls, and returns the response and the projector for overlay lines.
/// With `gpu = false` (no wgpu renderer) only the overlay is drawn, with a note.
pub fn show(
    ui: &mut egui::Ui,
    camera: &mut Camera,
    scene: &SphereScene,
    gpu: bool,
    size: Option<egui::Vec2>,
) -> (egui::Response, Projector) {
    let (response, proj, _) = show_with_handles(ui, camera, scene, (gpu, 1.0), size, &[]);
    (response, proj)
}

/// [`show_with_handles`] that also records where each handle was drawn, screen points,
/// in `on_screen` (a handle behind the camera is left out): what a lesson with handles
/// keeps for the tests and tools that drive its view.
pub fn show_tracking_handles(
    ui: &mut egui::Ui,
    camera: &mut Camera,
    scene: &SphereScene,
    gpu_line: (bool, f32),
    size: Option<egui::Vec2>,
    handles: &[Handle],
    on_screen: &mut Vec<egui::Pos2>,
) -> (egui::Response, Projector, Option<Moved>) {
    let (response, proj, moved) = show_with_handles(ui, camera, scene, gpu_line, size, handles);
    *on_screen = handles.iter().filter_map(|h| proj.project(h.at)).collect();
    (response, proj, moved)
}

/// [`show`] with drag handles: a drag that starts within [`PICK_RADIUS`] of a handle moves
/// that handle (parallel to the screen, under the pointer) instead of turning the camera,
/// and the camera keeps its target and framing until it is let go. Returns the handle
/// moved this frame, if any; the caller moves what the handle stands for. `gpu_line` is
/// whether the GPU renderer is there and the figure's line-width factor.
pub fn show_with_handles(
    ui: &mut egui::Ui,
    camera: &mut Camera,
    scene: &SphereScene,
    (gpu, line): (bool, f32),
    size: Option<egui::Vec2>,
    handles: &[Handle],
) -> (egui::Response, Projector, Option<Moved>) {
    let size = size.unwrap_or_else(|| ui.available_size());
    let (rect, response) = ui.allocate_exact_size(size, egui::Sense::click_and_drag());
    let held_id = response.id.with("held_handle");
    let mut held: Option<handles::Held> = ui.data(|d| d.get_temp(held_id));
    if response.drag_started() {
        let target = scene.focus.unwrap_or(scene.center);
        let before = Projector::new(camera, target, rect);
        let origin = ui.input(|i| i.pointer.press_origin());
        held = origin.and_then(|o| {
            let index = pick(&before, handles, o)?;
            Some(handles::Held {
                index,
                target,
                fit: camera.fit,
                grab: before.project(handles[index].at)? - o,
            })
        });
    } else if !response.dragged() {
        held = None;
    }
    held = held.filter(|h| h.index < handles.len());
    ui.data_mut(|d| match held {
        Some(h) => {
            d.insert_temp(held_id, h);
        }
        None => {
            d.remove::<handles::Held>(held_id);
        }
    });
    camera.handle(ui, &response, held.is_none());
    let target = if let Some(h) = held {
        camera.fit = h.fit;
        h.target
    } else {
        let target = scene.focus.unwrap_or(scene.center);
        camera.frame(bound(scene, target), f64::from(rect.aspect_ratio()));
        target
    };
    let proj = Projector::new(camera, target, rect);
    let moved = held.and_then(|h| {
        let pos = response.interact_pointer_pos()?;
        let to = drag_to(&proj, handles[h.index].at, pos + h.grab)?;
        Some(Moved { index: h.index, to })
    });
    if gpu {
        let ppp = ui.ctx().pixels_per_point();
        let cb = gpu::Callback {
            uniforms: gpu::uniforms(scene, camera, &proj, rect, ppp),
            points: scene.points.clone(),
        };
        ui.painter()
            .add(egui_wgpu::Callback::new_paint_callback(rect, cb));
    } else {
        ui.painter().text(
            rect.center(),
            egui::Align2::CENTER_CENTER,
            "wgpu renderer unavailable: 3-D view off",
            egui::FontId::proportional(14.0),
            ui.visuals().weak_text_color(),
        );
    }
    if let Some(n) = scene.shape.as_ref().and_then(too_many_vertices) {
        ui.painter().text(
            rect.left_bottom() + egui::vec2(8.0, -8.0),
            egui::Align2::LEFT_BOTTOM,
            format!(
                "polygon with {n} vertices: the sphere view draws at most {MAX_VERTICES}, \
                 so neither it nor its projection is shown"
            ),
            egui::FontId::proportional(14.0),
            ui.visuals().warn_fg_color,
        );
    }
    if !handles.is_empty() {
        let hover = response.hover_pos().and_then(|p| pick(&proj, handles, p));
        let hot = held.map(|h| h.index).or(hover);
        if held.is_some() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
        } else if hover.is_some() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
        }
        handles::draw(&ui.painter_at(rect), &proj, handles, hot, line);
    }
    (response, proj, moved)
}

/// The radius of a ball around `target` that holds what the view draws: the sphere
/// with a margin for its labels (1.15 × its radius) and the shape when it is drawn.
fn bound(scene: &SphereScene, target: DVec3) -> f64 {
    let sphere = (scene.center - target).length() + 1.15 * scene.radius;
    let shape = match (&scene.shape, scene.draw_shape) {
        (Some(Shape::Disk(d)), true) => (d.center() - target).length() + d.radius(),
        (Some(Shape::Sphere(s)), true) => (s.center() - target).length() + s.radius(),
        (Some(shape), true) => shape.polygon_vertices().map_or(0.0, |v| {
            v.iter().map(|p| (*p - target).length()).fold(0.0, f64::max)
        }),
        _ => 0.0,
    };
    // A shape far beyond the sphere (a footprint on a grazing plane) is shown in part:
    // the sphere stays readable.
    sphere.max(shape.min(3.0 * sphere))
}

/// The vertex count of a polygon the view cannot draw (more than [`MAX_VERTICES`]);
/// `None` for any other shape.
#[must_use]
pub fn too_many_vertices(shape: &Shape) -> Option<usize> {
    shape
        .polygon_vertices()
        .map(|v| v.len())
        .filter(|&n| n > MAX_VERTICES)
}

#[cfg(test)]
mod tests {
    use super::{MAX_VERTICES, too_many_vertices};
    use glam::DVec3;
    use steradian::geometry::{Disk, Polygon, Shape};

    fn ngon(n: usize) -> Shape {
        let ring = (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                DVec3::new(a.cos(), a.sin(), 1.0)
            })
            .collect();
        Shape::Polygon(Polygon::new(ring).expect("a regular polygon"))
    }

    #[test]
    fn polygons_up_to_the_cap_are_drawn_and_larger_ones_are_named() {
        assert_eq!(MAX_VERTICES, 64, "the shader's vertex array");
        for n in [3, 12, MAX_VERTICES] {
            assert_eq!(too_many_vertices(&ngon(n)), None, "{n}-gon is drawn");
        }
        assert_eq!(
            too_many_vertices(&ngon(65)),
            Some(65),
            "a 65-gon is refused"
        );
        let disk = Disk::new(DVec3::Z, DVec3::NEG_Z, 0.5).expect("disk");
        assert_eq!(too_many_vertices(&Shape::Disk(disk)), None, "not a polygon");
    }
}
