//! Outlines of a scene's lamps and blockers for the flat and 3-D views: boundary points
//! seen from the receiver, drawn as they are or projected onto the unit sphere.

use eframe::egui::{self, Color32, Stroke};
use glam::DVec3;

use super::Disc;

/// One shape of a scene as the flat and 3-D views outline it: points of its boundary
/// (polygon vertices; 48 points of a disk's rim or of a sphere's silhouette seen from
/// the receiver) and whether it is a lamp (else a blocker).
#[derive(Debug, Clone, PartialEq)]
pub struct Outline {
    /// Boundary points, in order (a closed loop).
    pub points: Vec<DVec3>,
    /// A lamp (an emitter) rather than a blocker (an occluder).
    pub lamp: bool,
    /// Its index among the scene's emitters (lamps) or occluders (blockers).
    pub index: usize,
}

/// The colour of a lamp's outline.
pub const LAMP: Color32 = Color32::from_rgb(250, 230, 120);
/// The colour of a blocker's outline.
pub const BLOCKER: Color32 = Color32::from_rgb(170, 170, 185);

/// The outlines of every emitter and occluder of `scene`, lamps first, in file order.
/// A sphere that contains the receiver has no silhouette and no outline.
#[must_use]
pub fn scene_outlines(scene: &steradian::scene::Scene) -> Vec<Outline> {
    let p = scene.receiver().point();
    let lamps = scene.emitters().iter().map(|e| (e.shape(), true));
    let blockers = scene.occluders().iter().map(|s| (s, false));
    let lamps: Vec<_> = lamps.enumerate().collect();
    let blockers: Vec<_> = blockers.enumerate().collect();
    lamps
        .into_iter()
        .chain(blockers)
        .filter_map(|(index, (shape, lamp))| {
            shape_outline(shape, p).map(|points| Outline {
                points,
                lamp,
                index,
            })
        })
        .collect()
}

/// Boundary points of `shape` seen from `p` (see [`Outline`]).
fn shape_outline(shape: &steradian::geometry::Shape, p: DVec3) -> Option<Vec<DVec3>> {
    use steradian::geometry::Shape;
    let ring = |c: DVec3, m: DVec3, r: f64| {
        let (e1, e2) = m.any_orthonormal_pair();
        (0..48)
            .map(|k| {
                let t = std::f64::consts::TAU * f64::from(k) / 48.0;
                c + r * (e1 * t.cos() + e2 * t.sin())
            })
            .collect()
    };
    match shape {
        Shape::Disk(d) => Some(ring(d.center(), d.normal(), d.radius())),
        Shape::Sphere(s) => {
            // The silhouette circle: centre p + c cos²β, radius |c| cosβ sinβ, sinβ = R/|c|.
            let c = s.center() - p;
            let d = c.length();
            let sin_b = s.radius() / d;
            (sin_b < 1.0).then(|| {
                let cos2 = 1.0 - sin_b * sin_b;
                ring(p + c * cos2, c / d, d * cos2.sqrt() * sin_b)
            })
        }
        other => other.polygon_vertices(),
    }
}

impl Disc {
    /// Every outline of `outlines` seen from `p`, lamps in [`LAMP`], blockers in
    /// [`BLOCKER`], with lines `width` wide.
    pub fn outlines(&self, painter: &egui::Painter, p: DVec3, outlines: &[Outline], width: f32) {
        for o in outlines {
            let color = if o.lamp { LAMP } else { BLOCKER };
            self.outline(painter, p, &o.points, Stroke::new(width, color));
        }
    }
}

/// Draws `outlines` in the 3-D view as closed polylines, lamps in [`LAMP`], blockers in
/// [`BLOCKER`], `width` wide.
pub fn outlines_3d(
    proj: &crate::sphere::Projector,
    painter: &egui::Painter,
    outlines: &[Outline],
    width: f32,
) {
    for o in outlines {
        let color = if o.lamp { LAMP } else { BLOCKER };
        let n = o.points.len();
        for i in 0..n {
            proj.line(
                painter,
                o.points[i],
                o.points[(i + 1) % n],
                Stroke::new(width, color),
            );
        }
    }
}

/// The radial projection of the closed loop `points` onto the sphere of `radius` about
/// `center`: each edge cut into `per_edge` pieces and every point moved to
/// center + radius·(x − center)/|x − center|, so a straight edge becomes its great-circle
/// arc (the shape's outline as the solid angle sees it). Points at the centre are dropped.
#[must_use]
pub fn on_sphere(center: DVec3, radius: f64, points: &[DVec3], per_edge: u32) -> Vec<DVec3> {
    let n = points.len();
    let k = per_edge.max(1);
    (0..n)
        .flat_map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            (0..k).map(move |j| a.lerp(b, f64::from(j) / f64::from(k)))
        })
        .filter_map(|x| (x - center).try_normalize().map(|d| center + radius * d))
        .collect()
}

/// Draws `outlines` projected onto the sphere of `radius` about `center` ([`on_sphere`])
/// as closed polylines in the 3-D view, lamps in [`LAMP`], blockers in [`BLOCKER`].
pub fn outlines_on_sphere_3d(
    proj: &crate::sphere::Projector,
    painter: &egui::Painter,
    (center, radius): (DVec3, f64),
    outlines: &[Outline],
    width: f32,
) {
    for o in outlines {
        let color = if o.lamp { LAMP } else { BLOCKER };
        let per_edge = if o.points.len() > 8 { 1 } else { 16 };
        let pts = on_sphere(center, radius, &o.points, per_edge);
        let n = pts.len();
        for i in 0..n {
            proj.line(painter, pts[i], pts[(i + 1) % n], Stroke::new(width, color));
        }
    }
}

/// The radial projection of the convex closed loop `points` onto the sphere of `radius`
/// about `center` as triangles: the boundary cut as [`on_sphere`] does, a fan from the
/// direction of the boundary points' mean, each fan triangle cut into `rings` bands along
/// its two sides (points normalised onto the sphere, so every side is a great-circle arc).
/// The pieces tile the spherical polygon exactly: the sum of their solid angles from
/// `center` is the loop's solid angle. Empty when the loop has no mean direction.
#[must_use]
pub fn sphere_fill_triangles(
    (center, radius): (DVec3, f64),
    points: &[DVec3],
    per_edge: u32,
    rings: u32,
) -> Vec<[DVec3; 3]> {
    let rim: Vec<DVec3> = on_sphere(center, 1.0, points, per_edge)
        .into_iter()
        .map(|x| x - center)
        .collect();
    let Some(g) = rim.iter().copied().sum::<DVec3>().try_normalize() else {
        return Vec::new();
    };
    let k = rings.max(1);
    // The point at t ∈ [0, 1] from g to b, on their great circle, on the sphere.
    let at = |b: DVec3, j: u32| -> DVec3 {
        let t = f64::from(j) / f64::from(k);
        center + radius * g.lerp(b, t).try_normalize().unwrap_or(g)
    };
    let n = rim.len();
    let mut out = Vec::with_capacity(n * (2 * k as usize));
    for i in 0..n {
        let (a, b) = (rim[i], rim[(i + 1) % n]);
        out.push([at(a, 0), at(a, 1), at(b, 1)]);
        for j in 1..k {
            let (a0, b0, a1, b1) = (at(a, j), at(b, j), at(a, j + 1), at(b, j + 1));
            out.push([a0, a1, b1]);
            out.push([a0, b1, b0]);
        }
    }
    out
}

/// Fills `outlines` projected onto the sphere of `radius` about `center`
/// ([`sphere_fill_triangles`]) in the 3-D view: lamps in translucent [`LAMP`], blockers
/// in translucent [`BLOCKER`] — the solid angle each subtends at the receiver.
pub fn fills_on_sphere_3d(
    proj: &crate::sphere::Projector,
    painter: &egui::Painter,
    (center, radius): (DVec3, f64),
    outlines: &[Outline],
) {
    for o in outlines {
        let color = if o.lamp { LAMP } else { BLOCKER }.gamma_multiply(0.3);
        let per_edge = if o.points.len() > 8 { 1 } else { 8 };
        let mut mesh = egui::Mesh::default();
        for tri in sphere_fill_triangles((center, radius), &o.points, per_edge, 6) {
            let Some(v) = tri
                .iter()
                .map(|x| proj.project(*x))
                .collect::<Option<Vec<_>>>()
            else {
                continue;
            };
            let base = u32::try_from(mesh.vertices.len()).unwrap_or(u32::MAX);
            for q in v {
                mesh.colored_vertex(q, color);
            }
            mesh.add_triangle(base, base + 1, base + 2);
        }
        painter.add(egui::Shape::mesh(mesh));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fill_tiles_the_projection_exactly() {
        let c = DVec3::new(0.3, -0.2, 0.1);
        let r = 1.3;
        // A quadrilateral in the tilted plane z = 2 + 0.2x + 0.1y, and a triangle off to
        // the side.
        let plane = |x: f64, y: f64| DVec3::new(x, y, 2.0 + 0.2 * x + 0.1 * y);
        let quad = [
            plane(-1.0, -0.5),
            plane(0.8, -0.7),
            plane(1.1, 0.9),
            plane(-0.6, 0.8),
        ];
        let tri = [
            DVec3::new(2.0, 0.0, 1.0),
            DVec3::new(3.0, 0.5, 1.2),
            DVec3::new(2.2, 1.5, 1.4),
        ];
        for loop_ in [&quad[..], &tri[..]] {
            let poly = steradian::geometry::Polygon::new(loop_.to_vec()).expect("polygon");
            let exact = steradian::solid_angle::polygon(c, &poly).expect("Ω");
            for (per_edge, rings) in [(1, 1), (8, 6), (3, 4)] {
                let tris = sphere_fill_triangles((c, r), loop_, per_edge, rings);
                let mut sum = 0.0;
                for t in &tris {
                    for x in t {
                        assert!(((*x - c).length() - r).abs() < 1e-13, "on the sphere");
                    }
                    // A flat triangle with its vertices on the sphere subtends the
                    // spherical triangle of those vertices.
                    sum += steradian::geometry::Triangle::new(*t)
                        .and_then(|t| steradian::solid_angle::triangle(c, &t))
                        .unwrap_or(0.0);
                }
                assert!(
                    (sum - exact).abs() < 1e-12 * exact,
                    "{per_edge}/{rings}: Σ {sum} vs Ω {exact}"
                );
            }
        }
        assert!(sphere_fill_triangles((c, r), &[c, c, c], 4, 2).is_empty());
    }

    #[test]
    fn outlines_on_the_sphere_are_the_edges_great_circle_arcs() {
        let c = DVec3::new(0.5, -0.25, 0.1);
        let square = [
            DVec3::new(-1.0, -1.0, 2.0),
            DVec3::new(1.0, -1.0, 2.0),
            DVec3::new(1.0, 1.0, 2.5),
            DVec3::new(-1.0, 1.0, 2.5),
        ];
        let r = 1.5;
        let pts = on_sphere(c, r, &square, 16);
        assert_eq!(pts.len(), 64);
        for (i, x) in pts.iter().enumerate() {
            assert!(
                ((*x - c).length() - r).abs() < 1e-14,
                "point {i} on the sphere"
            );
            // On the great circle of its edge: in the plane through c and the edge.
            let e = i / 16;
            let (a, b) = (square[e] - c, square[(e + 1) % 4] - c);
            let m = a.cross(b).normalize();
            assert!(
                (*x - c).dot(m).abs() < 1e-14,
                "point {i} on its edge's great circle"
            );
        }
        // Each vertex projects along its own ray from c.
        for (v, x) in square.iter().zip(pts.iter().step_by(16)) {
            let cos = (*v - c).normalize().dot((*x - c).normalize());
            assert!((cos - 1.0).abs() < 1e-15, "{v} → {x}");
        }
        assert!(
            on_sphere(c, r, &[c, c, c], 4).is_empty(),
            "the centre is dropped"
        );
    }

    #[test]
    fn outlines_follow_the_scene_lamps_first_and_a_sphere_by_its_silhouette() {
        let scene = steradian::scene::Scene::from_toml_str(
            r#"
            [receiver]
            point = [0.0, 0.0, 0.0]
            normal = [0.0, 0.0, 1.0]
            [[emitter]]
            shape = "sphere"
            center = [1.0, 0.5, 3.0]
            radius = 0.8
            radiance = 1.0
            [[emitter]]
            shape = "disk"
            center = [0.0, 0.0, 2.0]
            normal = [0.0, 0.0, -1.0]
            radius = 0.5
            radiance = 2.0
            [[occluder]]
            shape = "triangle"
            vertices = [[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [0.0, 1.0, 1.0]]
            "#,
        )
        .expect("scene");
        let o = scene_outlines(&scene);
        let kinds: Vec<(bool, usize, usize)> = o
            .iter()
            .map(|x| (x.lamp, x.index, x.points.len()))
            .collect();
        assert_eq!(kinds, [(true, 0, 48), (true, 1, 48), (false, 0, 3)]);
        // Silhouette points x of the sphere (centre c, radius R) seen from P = 0: on the
        // sphere, |x − c| = R, and tangent to the line of sight, (x − P)·(x − c) = 0.
        let c = DVec3::new(1.0, 0.5, 3.0);
        for x in &o[0].points {
            assert!(((*x - c).length() - 0.8).abs() < 1e-12, "{x}");
            assert!(x.dot(*x - c).abs() < 1e-12, "{x}");
        }
        // The disk's rim: in its plane z = 2, at distance 0.5 from its centre.
        for x in &o[1].points {
            assert!((x.z - 2.0).abs() < 1e-15 && (x.truncate().length() - 0.5).abs() < 1e-12);
        }
    }
}
