//! Drawing sampled directions: the colour of a sample's contribution with its legend,
//! the unit-sphere points of traced directions, and a flat projected-hemisphere disc
//! (orthographic view from above the receiver normal) for side-by-side panels, where
//! several 3-D views in one frame would share the sphere view's single uniform buffer.
//!
//! Only colour mapping and view projection happen here; the directions, pdfs and
//! contributions come from the core's traces (`steradian::progressive::trace`).

use std::sync::Arc;

use eframe::egui::{self, Color32, Pos2, Stroke};
use glam::DVec3;
use steradian::sampling::Frame;

use crate::i18n::Lang;
use crate::sphere::{PointInstance, PointSet};

mod outlines;
pub use outlines::{
    BLOCKER, LAMP, Outline, fills_on_sphere_3d, on_sphere, outlines_3d, outlines_on_sphere_3d,
    scene_outlines, sphere_fill_triangles,
};

/// Colour of a sample miss (zero radiance).
pub const MISS: Color32 = Color32::from_rgb(110, 110, 120);

/// Colour of a sample that hit an emitter (hit/miss panels).
pub const HIT: Color32 = Color32::from_rgb(255, 200, 40);

const STOPS: [(f32, [u8; 3]); 4] = [
    (0.0, [40, 60, 200]),
    (0.5, [40, 200, 120]),
    (0.75, [250, 220, 40]),
    (1.0, [230, 40, 30]),
];

fn ramp(t: f32) -> Color32 {
    let t = t.clamp(0.0, 1.0);
    for w in STOPS.windows(2) {
        let (t0, a) = w[0];
        let (t1, b) = w[1];
        if t <= t1 {
            let s = (t - t0) / (t1 - t0);
            let mix =
                |x: u8, y: u8| (f32::from(x) + s * (f32::from(y) - f32::from(x))).round() as u8;
            return Color32::from_rgb(mix(a[0], b[0]), mix(a[1], b[1]), mix(a[2], b[2]));
        }
    }
    Color32::from_rgb(230, 40, 30)
}

/// The colour of a contribution `value` on a scale where `scale` (e.g. the exact E) is
/// the middle of the ramp and 2 × `scale` or more its top; zero and zero-pdf samples
/// (`None`) are grey.
#[must_use]
pub fn contribution_color(value: Option<f64>, scale: f64) -> Color32 {
    match value {
        Some(v) if v > 0.0 && scale > 0.0 => ramp((v / (2.0 * scale)) as f32),
        _ => MISS,
    }
}

/// A colour legend for [`contribution_color`]: 0 (grey), the ramp from 0⁺ to 2 × scale.
pub fn legend(ui: &mut egui::Ui, title: &str, scale: f64, lang: Lang) {
    ui.label(egui::RichText::new(title).small());
    let (rect, _) = ui.allocate_exact_size(egui::vec2(220.0, 14.0), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    let steps = 44;
    let w = rect.width() / steps as f32;
    for k in 0..steps {
        let t = (k as f32 + 0.5) / steps as f32;
        let r = egui::Rect::from_min_size(
            egui::pos2(rect.left() + w * k as f32, rect.top()),
            egui::vec2(w + 0.5, rect.height()),
        );
        painter.rect_filled(r, 0.0, ramp(t));
    }
    ui.horizontal(|ui| {
        ui.label(egui::RichText::new(lang.tr("0 (серый)", "0 (grey)")).small());
        ui.label(
            egui::RichText::new(format!(
                "{} = {}",
                lang.tr("середина", "middle"),
                crate::format::number(scale)
            ))
            .small(),
        );
        ui.label(egui::RichText::new(format!("≥ {}", crate::format::number(2.0 * scale))).small());
    });
}

/// Points on the sphere of radius `radius` about `center` at the unit directions
/// `dirs`, each with its colour; `id` identifies the contents (see [`PointSet`]).
#[must_use]
pub fn direction_points(
    id: u64,
    center: DVec3,
    radius: f64,
    dirs: &[(DVec3, Color32)],
) -> PointSet {
    let pts = dirs
        .iter()
        .map(|(d, c)| PointInstance::new(center + radius * *d, 5.0, egui::Rgba::from(*c)))
        .collect();
    PointSet {
        id,
        points: Arc::new(pts),
    }
}

/// A flat view of the receiver's hemisphere: direction ω drawn at (x, y) of its local
/// coordinates (the orthographic projection along the normal, the "projected solid
/// angle" disc: the area a region covers there is its ∫ cosθ dω).
#[derive(Debug, Clone, Copy)]
pub struct Disc {
    /// Centre on screen.
    pub center: Pos2,
    /// Radius on screen, points.
    pub radius: f32,
    frame: Frame,
}

impl Disc {
    /// A disc filling `rect` for a receiver with unit normal `normal`.
    #[must_use]
    pub fn new(rect: egui::Rect, normal: DVec3) -> Self {
        Self {
            center: rect.center(),
            radius: 0.48 * rect.width().min(rect.height()),
            frame: Frame::from_unit_normal(normal),
        }
    }

    /// The screen position of unit direction `w`, `None` below the horizon.
    #[must_use]
    pub fn to_screen(&self, w: DVec3) -> Option<Pos2> {
        let l = self.frame.to_local(w);
        (l.z >= 0.0).then(|| {
            egui::pos2(
                self.center.x + self.radius * l.x as f32,
                self.center.y - self.radius * l.y as f32,
            )
        })
    }

    /// The horizon circle and the θ = 30°, 60° rings.
    pub fn background(&self, painter: &egui::Painter, color: Color32) {
        painter.circle_filled(self.center, self.radius, color.gamma_multiply(0.12));
        painter.circle_stroke(self.center, self.radius, Stroke::new(1.5, color));
        for s in [0.5_f32, 0.866] {
            painter.circle_stroke(
                self.center,
                self.radius * s,
                Stroke::new(0.5, color.gamma_multiply(0.6)),
            );
        }
    }

    /// The outline of a polygon seen from `p`: each edge subdivided, its points'
    /// directions projected (the parts below the horizon are left out).
    pub fn outline(&self, painter: &egui::Painter, p: DVec3, verts: &[DVec3], stroke: Stroke) {
        let n = verts.len();
        let mut pts = Vec::new();
        for i in 0..n {
            let a = verts[i];
            let b = verts[(i + 1) % n];
            for k in 0..=24 {
                let t = f64::from(k) / 24.0;
                let w = (a + t * (b - a) - p).normalize_or_zero();
                if let Some(q) = self.to_screen(w) {
                    pts.push(q);
                } else {
                    if pts.len() >= 2 {
                        painter.add(egui::Shape::line(std::mem::take(&mut pts), stroke));
                    }
                    pts.clear();
                }
            }
        }
        if pts.len() >= 2 {
            painter.add(egui::Shape::line(pts, stroke));
        }
    }
}

impl Disc {
    /// Fills a convex spherical polygon (unit or any-length directions from P, edges the
    /// great-circle arcs between consecutive ones) where it lies above the horizon: the
    /// polygon is cut by the horizon's great circle (Sutherland–Hodgman on directions),
    /// fanned from its first vertex, and each spherical triangle split into triangles
    /// with sides under 0.05 rad, so the filled area is the exact region to within a
    /// fraction of a pixel.
    pub fn fill_spherical(&self, painter: &egui::Painter, piece: &[DVec3], color: Color32) {
        let local: Vec<DVec3> = piece
            .iter()
            .map(|&d| self.frame.to_local(d.normalize_or_zero()))
            .collect();
        let above = clip_to_horizon(&local);
        if above.len() < 3 {
            return;
        }
        let mut mesh = egui::Mesh::default();
        let mut tri = |a: DVec3, b: DVec3, c: DVec3| {
            let base = mesh.vertices.len() as u32;
            for w in [a, b, c] {
                let q = egui::pos2(
                    self.center.x + self.radius * w.x as f32,
                    self.center.y - self.radius * w.y as f32,
                );
                mesh.colored_vertex(q, color);
            }
            mesh.add_triangle(base, base + 1, base + 2);
        };
        for k in 1..above.len() - 1 {
            split(above[0], above[k], above[k + 1], 7, &mut tri);
        }
        painter.add(egui::Shape::mesh(mesh));
    }
}

impl Disc {
    /// The hatch of the part of the projected hemisphere where `inside(d)` holds, `d` a
    /// unit direction (world frame): lines at 45° every `spacing` points across the disc,
    /// each cut into pieces of about 2 points, kept where the direction under the piece's
    /// midpoint is inside (consecutive kept pieces joined). Screen segments.
    #[must_use]
    pub fn hatch_segments(&self, inside: impl Fn(DVec3) -> bool, spacing: f32) -> Vec<[Pos2; 2]> {
        let r = f64::from(self.radius);
        if !(r > 0.0 && spacing > 0.0) {
            return Vec::new();
        }
        let gap = f64::from(spacing) / r;
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let screen = |x: f64, y: f64| {
            egui::pos2(
                self.center.x + (r * x) as f32,
                self.center.y - (r * y) as f32,
            )
        };
        let dir = |x: f64, y: f64| {
            let z = (1.0 - x * x - y * y).max(0.0).sqrt();
            self.frame.to_world(DVec3::new(x, y, z))
        };
        let mut out = Vec::new();
        let lines = (1.0 / gap).floor() as i32;
        for k in -lines..=lines {
            let o = f64::from(k) * gap;
            let half = (1.0 - o * o).max(0.0).sqrt();
            let pieces = (2.0 * half * r / 2.0).ceil().max(1.0) as i32;
            let len = 2.0 * half / f64::from(pieces);
            // The line o·(1, 1)/√2 + t·(1, −1)/√2, |t| ≤ half.
            let at = |t: f64| ((o + t) * h, (o - t) * h);
            let mut start: Option<f64> = None;
            for j in 0..=pieces {
                let t0 = -half + f64::from(j) * len;
                let keep = j < pieces && {
                    let (x, y) = at(t0 + 0.5 * len);
                    inside(dir(x, y))
                };
                match (keep, start) {
                    (true, None) => start = Some(t0),
                    (false, Some(a)) => {
                        let ((xa, ya), (xb, yb)) = (at(a), at(t0));
                        out.push([screen(xa, ya), screen(xb, yb)]);
                        start = None;
                    }
                    _ => {}
                }
            }
        }
        out
    }

    /// Draws [`Disc::hatch_segments`] with `stroke`.
    pub fn hatch(
        &self,
        painter: &egui::Painter,
        inside: impl Fn(DVec3) -> bool,
        spacing: f32,
        stroke: Stroke,
    ) {
        for seg in self.hatch_segments(inside, spacing) {
            painter.line_segment(seg, stroke);
        }
    }
}

/// Whether the unit direction `d` lies in the convex spherical polygon with vertex
/// directions `q` (either orientation; not normalised): on the polygon's side of every
/// edge's great circle, and in its hemisphere (not in the antipodal polygon).
#[must_use]
pub fn in_spherical_polygon(q: &[DVec3], d: DVec3) -> bool {
    let n = q.len();
    if n < 3
        || q.iter()
            .map(|v| v.normalize_or_zero())
            .sum::<DVec3>()
            .dot(d)
            <= 0.0
    {
        return false;
    }
    let sides = (0..n).map(|i| q[i].cross(q[(i + 1) % n]).dot(d));
    let (mut pos, mut neg) = (false, false);
    for s in sides {
        pos |= s > 0.0;
        neg |= s < 0.0;
    }
    !(pos && neg)
}

/// The part of a convex spherical polygon (local frame) with z ≥ 0: Sutherland–Hodgman
/// against the horizon, crossings where the chord between two vertices meets z = 0.
fn clip_to_horizon(v: &[DVec3]) -> Vec<DVec3> {
    let mut out = Vec::with_capacity(v.len() + 2);
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        if a.z >= 0.0 {
            out.push(a);
        }
        if (a.z >= 0.0) != (b.z >= 0.0) {
            let t = a.z / (a.z - b.z);
            out.push((a + t * (b - a)).normalize_or_zero());
        }
    }
    out
}

/// Calls `emit` on spherical sub-triangles of (a, b, c) whose sides are at most about
/// 0.05 rad (a chord then strays from its arc by under 1/3000 of the disc's radius),
/// splitting four ways at the sides' midpoints pushed back onto the sphere.
fn split(a: DVec3, b: DVec3, c: DVec3, depth: u32, emit: &mut impl FnMut(DVec3, DVec3, DVec3)) {
    const COS_LIMIT: f64 = 0.99875; // cos 0.05
    if depth == 0 || (a.dot(b) >= COS_LIMIT && b.dot(c) >= COS_LIMIT && c.dot(a) >= COS_LIMIT) {
        emit(a, b, c);
        return;
    }
    let (ab, bc, ca) = (
        (a + b).normalize_or_zero(),
        (b + c).normalize_or_zero(),
        (c + a).normalize_or_zero(),
    );
    split(a, ab, ca, depth - 1, emit);
    split(ab, b, bc, depth - 1, emit);
    split(ca, bc, c, depth - 1, emit);
    split(ab, bc, ca, depth - 1, emit);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hatch_covers_exactly_where_inside_holds() {
        let rect = egui::Rect::from_min_size(egui::pos2(10.0, 20.0), egui::vec2(200.0, 200.0));
        let disc = Disc::new(rect, DVec3::Z);
        let c = disc.center;
        // Inside: the directions with x > 0 (world), i.e. the right half of the disc.
        let segs = disc.hatch_segments(|d| d.x > 0.0, 8.0);
        assert!(!segs.is_empty());
        let mut len = 0.0;
        for [a, b] in &segs {
            for q in [a, b] {
                assert!(q.x >= c.x - 2.0, "{q:?} right of the centre {c:?}");
                assert!((*q - c).length() <= disc.radius + 0.5, "{q:?} in the disc");
            }
            len += (*b - *a).length();
        }
        // Half of the 45° lines' total length over the disc: Σ over offsets of the chords.
        let r = f64::from(disc.radius);
        let lines = (r / 8.0).floor() as i32;
        let chords: f64 = (-lines..=lines)
            .map(|k| {
                let o = f64::from(k) * 8.0;
                (r * r - o * o).max(0.0).sqrt()
            })
            .sum();
        assert!(
            (f64::from(len) - chords).abs() < 0.03 * chords,
            "hatch length {len} vs half the chords {chords}"
        );
        assert!(disc.hatch_segments(|_| false, 8.0).is_empty());
    }

    #[test]
    fn a_direction_is_in_a_spherical_polygon_on_its_side_of_every_edge() {
        let square = [
            DVec3::new(-1.0, -1.0, 2.0),
            DVec3::new(1.0, -1.0, 2.0),
            DVec3::new(1.0, 1.0, 2.0),
            DVec3::new(-1.0, 1.0, 2.0),
        ];
        let mut reversed = square;
        reversed.reverse();
        for q in [&square[..], &reversed[..]] {
            assert!(in_spherical_polygon(q, DVec3::Z));
            assert!(in_spherical_polygon(
                q,
                DVec3::new(0.45, 0.0, 1.0).normalize()
            ));
            assert!(!in_spherical_polygon(
                q,
                DVec3::new(0.55, 0.0, 1.0).normalize()
            ));
            assert!(
                !in_spherical_polygon(q, -DVec3::Z),
                "not the antipodal square"
            );
        }
        assert!(
            !in_spherical_polygon(&square[..2], DVec3::Z),
            "two vertices"
        );
    }
}
