//! What is drawn over the sphere view or into it besides the GPU picture: a shape's
//! outline and the rays to it, demonstration points and the anchor of a label.

use std::sync::Arc;

use eframe::egui;
use glam::DVec3;
use steradian::geometry::Shape;

use super::{PointInstance, PointSet, Projector};

/// Points on the outline of a shape as seen from `from` (for drawing rays and edges):
/// a polygon's vertices, a disk's rim, a sphere's tangent circle; closed (first repeated).
#[must_use]
pub fn outline(shape: &Shape, from: DVec3, n: usize) -> Vec<DVec3> {
    let ring = |c: DVec3, normal: DVec3, r: f64| -> Vec<DVec3> {
        let (u, v) = normal.any_orthonormal_pair();
        (0..=n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                c + r * (a.cos() * u + a.sin() * v)
            })
            .collect()
    };
    match shape {
        Shape::Disk(d) => ring(d.center(), d.normal(), d.radius()),
        Shape::Sphere(s) => {
            let to = s.center() - from;
            let d = to.length();
            let r = s.radius();
            if d <= r {
                return Vec::new();
            }
            let w = to / d;
            let k = r / d;
            ring(s.center() - r * k * w, w, r * (1.0 - k * k).max(0.0).sqrt())
        }
        other => {
            let mut v = other.polygon_vertices().unwrap_or_default();
            if let Some(f) = v.first().copied() {
                v.push(f);
            }
            v
        }
    }
}

/// Draws rays from `from` to every `every`-th outline point and the outline itself, with
/// widths 1 and 2 points times `line` (the View menu's line width, `Cx::line`).
pub fn draw_rays(
    proj: &Projector,
    painter: &egui::Painter,
    from: DVec3,
    (outline, every): (&[DVec3], usize),
    color: egui::Color32,
    line: f32,
) {
    for q in outline.iter().step_by(every.max(1)) {
        proj.line(painter, from, *q, egui::Stroke::new(line, color));
    }
    proj.polyline(painter, outline, egui::Stroke::new(2.0 * line, color));
}

/// A fixed demonstration set of `n` points spread evenly over the sphere of radius
/// `radius` about `center` (a golden-angle spiral; drawing only, no estimate uses it).
#[must_use]
pub fn demo_points(n: usize, center: DVec3, radius: f64, color: egui::Color32) -> PointSet {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let rgba = egui::Rgba::from(color);
    let pts = (0..n)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).max(0.0).sqrt();
            let a = golden * i as f64;
            PointInstance::new(
                center + radius * DVec3::new(r * a.cos(), r * a.sin(), z),
                1.0,
                rgba,
            )
        })
        .collect();
    PointSet {
        id: demo_points_id(n, center, radius),
        points: Arc::new(pts),
    }
}

/// The identity [`demo_points`] gives its set (to tell whether a cached set is current).
#[must_use]
pub fn demo_points_id(n: usize, center: DVec3, radius: f64) -> u64 {
    n as u64
        ^ center.x.to_bits()
        ^ center.y.to_bits().rotate_left(21)
        ^ center.z.to_bits().rotate_left(42)
        ^ radius.to_bits().rotate_left(7)
}

/// A representative point of a shape (its centre or first vertex), for aiming the camera.
#[must_use]
pub fn anchor(shape: &Shape) -> DVec3 {
    match shape {
        Shape::Disk(d) => d.center(),
        Shape::Sphere(s) => s.center(),
        other => {
            let v = other.polygon_vertices().unwrap_or_default();
            v.iter().copied().sum::<DVec3>() / (v.len().max(1) as f64)
        }
    }
}
