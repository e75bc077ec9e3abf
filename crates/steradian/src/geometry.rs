//! Validated shapes and the receiver.
//!
//! Every constructor checks its input and returns an [`Error`] naming the field
//! (`vertices`, `normal`, `radius`, …) when it is not a proper shape; the fields are
//! private so that a value of these types is always valid, and the functions of
//! [`crate::solid_angle`] and [`crate::radiometry`] can rely on it.

use crate::error::{Error, Result, finite, finite_vec};
use crate::math::scale_of;
use glam::DVec3;

/// Relative tolerance for planarity of polygons (distance of a vertex from the
/// polygon's plane over the polygon's diameter).
pub const PLANARITY_TOLERANCE: f64 = 1e-9;

/// Relative tolerance for perpendicularity of rectangle edges (|e₁·e₂| / (|e₁||e₂|)).
pub const PERPENDICULAR_TOLERANCE: f64 = 1e-9;

/// Smallest accepted sine of the angle between two edges (or of a polygon's area over
/// its squared diameter) before a shape counts as collinear.
pub const COLLINEAR_TOLERANCE: f64 = 1e-12;

/// The unit vector along `v`, computed without overflow or underflow for any finite
/// non-zero `v` (it is scaled by its largest component first).
///
/// # Errors
/// `field: must be finite` or `field: must be non-zero`.
///
/// ```
/// use steradian::{geometry::unit, DVec3};
/// assert_eq!(unit("n", DVec3::new(0.0, 0.0, 1e-320)).unwrap(), DVec3::Z);
/// assert_eq!(unit("n", DVec3::new(3e300, 4e300, 0.0)).unwrap(), DVec3::new(0.6, 0.8, 0.0));
/// assert!(unit("n", DVec3::ZERO).is_err());
/// ```
pub fn unit(field: &str, v: DVec3) -> Result<DVec3> {
    finite_vec(field, v)?;
    let m = v.abs().max_element();
    if m == 0.0 {
        return Err(Error::invalid(field, "must be non-zero"));
    }
    let w = v / m;
    Ok(w / w.length())
}

fn positive(field: &str, x: f64) -> Result<f64> {
    finite(field, x)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(Error::invalid(field, format!("must be > 0 (got {x})")))
    }
}

/// The receiver: a one-sided differential area at `point` facing `normal` (unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Receiver {
    point: DVec3,
    normal: DVec3,
}

impl Receiver {
    /// A receiver at `point` with normal along `normal` (any non-zero length).
    ///
    /// # Errors
    /// `point: must be finite`, `normal: must be finite`, `normal: must be non-zero`.
    pub fn new(point: DVec3, normal: DVec3) -> Result<Self> {
        Ok(Self {
            point: finite_vec("point", point)?,
            normal: unit("normal", normal)?,
        })
    }

    /// The position P.
    #[must_use]
    pub fn point(&self) -> DVec3 {
        self.point
    }

    /// The unit normal n.
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        self.normal
    }
}

/// A triangle with vertices v₀, v₁, v₂; its right-hand normal is (v₁−v₀)×(v₂−v₀).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triangle {
    vertices: [DVec3; 3],
}

impl Triangle {
    /// A triangle from three vertices.
    ///
    /// # Errors
    /// `vertices: must be finite`, `vertices: collinear (zero area)`.
    pub fn new(vertices: [DVec3; 3]) -> Result<Self> {
        for v in vertices {
            finite_vec("vertices", v)?;
        }
        let e1 = vertices[1] - vertices[0];
        let e2 = vertices[2] - vertices[0];
        let e3 = vertices[2] - vertices[1];
        let c = e1.cross(e2).length();
        let longest = e1.length().max(e2.length()).max(e3.length());
        if !c.is_finite() || !longest.is_finite() {
            return Err(Error::invalid("vertices", "coordinates too large"));
        }
        if c <= COLLINEAR_TOLERANCE * longest * longest {
            return Err(Error::invalid("vertices", "collinear (zero area)"));
        }
        Ok(Self { vertices })
    }

    /// The three vertices.
    #[must_use]
    pub fn vertices(&self) -> [DVec3; 3] {
        self.vertices
    }

    /// The unit right-hand normal, unit((v₁−v₀)×(v₂−v₀)).
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        let [a, b, c] = self.vertices;
        (b - a).cross(c - a).normalize()
    }

    /// The area ½|(v₁−v₀)×(v₂−v₀)|.
    #[must_use]
    pub fn area(&self) -> f64 {
        let [a, b, c] = self.vertices;
        0.5 * (b - a).cross(c - a).length()
    }
}

/// A planar convex polygon with at least three vertices in cyclic order (either
/// orientation). Its right-hand normal follows the vertex order (Newell's method).
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    vertices: Vec<DVec3>,
    normal: DVec3,
    area: f64,
}

impl Polygon {
    /// A polygon from its vertices.
    ///
    /// # Errors
    /// `vertices: need at least 3 (got n)`, `vertices: must be finite`,
    /// `vertices: repeated vertex k`, `vertices: collinear (zero area)`,
    /// `vertices: not planar`, `vertices: not convex`, `vertices: self-intersecting`.
    pub fn new(vertices: Vec<DVec3>) -> Result<Self> {
        let n = vertices.len();
        if n < 3 {
            return Err(Error::invalid(
                "vertices",
                format!("need at least 3 (got {n})"),
            ));
        }
        for v in &vertices {
            finite_vec("vertices", *v)?;
        }
        let centroid = vertices.iter().copied().sum::<DVec3>() / n as f64;
        let rel: Vec<DVec3> = vertices.iter().map(|v| *v - centroid).collect();
        let diameter = 2.0 * scale_of(&rel);
        if !diameter.is_finite() {
            return Err(Error::invalid("vertices", "coordinates too large"));
        }
        for i in 0..n {
            let e = rel[(i + 1) % n] - rel[i];
            if e.length() <= 1e-14 * diameter {
                return Err(Error::invalid(
                    "vertices",
                    format!("repeated vertex {}", (i + 1) % n),
                ));
            }
        }
        // Newell's method: the area vector ½ Σ vᵢ × vᵢ₊₁ about the centroid.
        let area_vec = (0..n)
            .map(|i| rel[i].cross(rel[(i + 1) % n]))
            .sum::<DVec3>()
            * 0.5;
        let area = area_vec.length();
        if area <= COLLINEAR_TOLERANCE * diameter * diameter {
            return Err(Error::invalid("vertices", "collinear (zero area)"));
        }
        let normal = area_vec / area;
        for (i, r) in rel.iter().enumerate() {
            if r.dot(normal).abs() > PLANARITY_TOLERANCE * diameter {
                return Err(Error::invalid(
                    "vertices",
                    format!("not planar (vertex {i} is off the plane)"),
                ));
            }
        }
        // Convex and simple: every turn has the sign of the normal and the turns add up
        // to one full revolution (a pentagram turns the same way at every vertex but twice).
        let mut turning = 0.0;
        for i in 0..n {
            let e0 = rel[(i + 1) % n] - rel[i];
            let e1 = rel[(i + 2) % n] - rel[(i + 1) % n];
            let s = e0.cross(e1).dot(normal);
            if s < -COLLINEAR_TOLERANCE * e0.length() * e1.length() {
                return Err(Error::invalid(
                    "vertices",
                    format!("not convex (turns the other way at vertex {})", (i + 1) % n),
                ));
            }
            turning += s.atan2(e0.dot(e1));
        }
        if (turning - std::f64::consts::TAU).abs() > 1e-6 {
            return Err(Error::invalid("vertices", "self-intersecting"));
        }
        Ok(Self {
            vertices,
            normal,
            area,
        })
    }

    /// The vertices in the order given.
    #[must_use]
    pub fn vertices(&self) -> &[DVec3] {
        &self.vertices
    }

    /// The unit right-hand normal of the vertex order.
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        self.normal
    }

    /// The area.
    #[must_use]
    pub fn area(&self) -> f64 {
        self.area
    }
}

/// A rectangle: `corner` and two perpendicular edges e₁, e₂; vertices corner,
/// corner+e₁, corner+e₁+e₂, corner+e₂; right-hand normal unit(e₁×e₂).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rectangle {
    corner: DVec3,
    edges: [DVec3; 2],
}

impl Rectangle {
    /// A rectangle from a corner and two edge vectors.
    ///
    /// # Errors
    /// `corner: must be finite`, `edges: must be finite`, `edges: must be non-zero`,
    /// `edges: not perpendicular`.
    pub fn new(corner: DVec3, edges: [DVec3; 2]) -> Result<Self> {
        finite_vec("corner", corner)?;
        for e in edges {
            finite_vec("edges", e)?;
        }
        let (l1, l2) = (edges[0].length(), edges[1].length());
        if !(l1.is_finite() && l2.is_finite()) {
            return Err(Error::invalid("edges", "too large"));
        }
        if l1 == 0.0 || l2 == 0.0 {
            return Err(Error::invalid("edges", "must be non-zero"));
        }
        if edges[0].dot(edges[1]).abs() > PERPENDICULAR_TOLERANCE * l1 * l2 {
            return Err(Error::invalid("edges", "not perpendicular"));
        }
        Ok(Self { corner, edges })
    }

    /// The corner.
    #[must_use]
    pub fn corner(&self) -> DVec3 {
        self.corner
    }

    /// The two edge vectors.
    #[must_use]
    pub fn edges(&self) -> [DVec3; 2] {
        self.edges
    }

    /// The four vertices in order.
    #[must_use]
    pub fn vertices(&self) -> [DVec3; 4] {
        let [a, b] = self.edges;
        [
            self.corner,
            self.corner + a,
            self.corner + a + b,
            self.corner + b,
        ]
    }

    /// The unit right-hand normal unit(e₁×e₂).
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        self.edges[0].cross(self.edges[1]).normalize()
    }

    /// The area |e₁||e₂|.
    #[must_use]
    pub fn area(&self) -> f64 {
        self.edges[0].length() * self.edges[1].length()
    }
}

/// A disk of radius R centred at `center`, in the plane through it with unit `normal`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disk {
    center: DVec3,
    normal: DVec3,
    radius: f64,
}

impl Disk {
    /// A disk from centre, normal (any non-zero length) and radius.
    ///
    /// # Errors
    /// `center: must be finite`, `normal: must be non-zero`, `radius: must be > 0`.
    pub fn new(center: DVec3, normal: DVec3, radius: f64) -> Result<Self> {
        Ok(Self {
            center: finite_vec("center", center)?,
            normal: unit("normal", normal)?,
            radius: positive("radius", radius)?,
        })
    }

    /// The centre.
    #[must_use]
    pub fn center(&self) -> DVec3 {
        self.center
    }

    /// The unit normal.
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        self.normal
    }

    /// The radius R.
    #[must_use]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The area πR².
    #[must_use]
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.radius * self.radius
    }
}

/// A sphere of radius R centred at `center`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    center: DVec3,
    radius: f64,
}

impl Sphere {
    /// A sphere from centre and radius.
    ///
    /// # Errors
    /// `center: must be finite`, `radius: must be > 0`.
    pub fn new(center: DVec3, radius: f64) -> Result<Self> {
        Ok(Self {
            center: finite_vec("center", center)?,
            radius: positive("radius", radius)?,
        })
    }

    /// The centre.
    #[must_use]
    pub fn center(&self) -> DVec3 {
        self.center
    }

    /// The radius R.
    #[must_use]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The surface area 4πR².
    #[must_use]
    pub fn area(&self) -> f64 {
        4.0 * std::f64::consts::PI * self.radius * self.radius
    }
}

/// Any emitter shape.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// A triangle.
    Triangle(Triangle),
    /// A planar convex polygon.
    Polygon(Polygon),
    /// A rectangle.
    Rectangle(Rectangle),
    /// A disk.
    Disk(Disk),
    /// A sphere.
    Sphere(Sphere),
}

impl Shape {
    /// The scene-file name of the shape: `triangle`, `polygon`, `rectangle`, `disk`, `sphere`.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Triangle(_) => "triangle",
            Self::Polygon(_) => "polygon",
            Self::Rectangle(_) => "rectangle",
            Self::Disk(_) => "disk",
            Self::Sphere(_) => "sphere",
        }
    }

    /// The vertices of a polygonal shape (triangle, polygon, rectangle) in order;
    /// `None` for disks and spheres.
    #[must_use]
    pub fn polygon_vertices(&self) -> Option<Vec<DVec3>> {
        match self {
            Self::Triangle(t) => Some(t.vertices().to_vec()),
            Self::Polygon(p) => Some(p.vertices().to_vec()),
            Self::Rectangle(r) => Some(r.vertices().to_vec()),
            Self::Disk(_) | Self::Sphere(_) => None,
        }
    }

    /// The unit normal of a planar shape (right-hand for polygons, `normal` for disks);
    /// `None` for spheres.
    #[must_use]
    pub fn normal(&self) -> Option<DVec3> {
        match self {
            Self::Triangle(t) => Some(t.normal()),
            Self::Polygon(p) => Some(p.normal()),
            Self::Rectangle(r) => Some(r.normal()),
            Self::Disk(d) => Some(d.normal()),
            Self::Sphere(_) => None,
        }
    }

    /// The emitting surface area (one face for planar shapes).
    #[must_use]
    pub fn area(&self) -> f64 {
        match self {
            Self::Triangle(t) => t.area(),
            Self::Polygon(p) => p.area(),
            Self::Rectangle(r) => r.area(),
            Self::Disk(d) => d.area(),
            Self::Sphere(s) => s.area(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polygon_rejects_pentagram_and_concave() {
        let star: Vec<DVec3> = (0..5)
            .map(|k| {
                let a = f64::from(k) * 4.0 * std::f64::consts::PI / 5.0;
                DVec3::new(a.cos(), a.sin(), 0.0)
            })
            .collect();
        let e = Polygon::new(star).unwrap_err();
        assert_eq!(e.to_string(), "vertices: self-intersecting", "pentagram");
        let concave = vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(1.0, 0.5, 0.0),
            DVec3::new(2.0, 2.0, 0.0),
            DVec3::new(0.0, 2.0, 0.0),
        ];
        let e = Polygon::new(concave).unwrap_err();
        assert!(e.to_string().starts_with("vertices: not convex"), "{e}");
    }

    #[test]
    fn polygon_normal_follows_order_and_area_is_right() {
        let sq = vec![
            DVec3::new(0.0, 0.0, 1.0),
            DVec3::new(2.0, 0.0, 1.0),
            DVec3::new(2.0, 3.0, 1.0),
            DVec3::new(0.0, 3.0, 1.0),
        ];
        let p = Polygon::new(sq.clone()).unwrap();
        assert!((p.normal() - DVec3::Z).length() < 1e-15, "ccw normal is +z");
        assert!((p.area() - 6.0).abs() < 1e-14, "area 2x3");
        let rev: Vec<DVec3> = sq.into_iter().rev().collect();
        let q = Polygon::new(rev).unwrap();
        assert!((q.normal() + DVec3::Z).length() < 1e-15, "cw normal is -z");
    }

    #[test]
    fn rejects_bad_inputs_with_field_names() {
        assert_eq!(
            Disk::new(DVec3::ZERO, DVec3::Z, 0.0)
                .unwrap_err()
                .to_string(),
            "radius: must be > 0 (got 0)"
        );
        assert_eq!(
            Sphere::new(DVec3::new(f64::NAN, 0.0, 0.0), 1.0)
                .unwrap_err()
                .field(),
            "center"
        );
        assert_eq!(
            Receiver::new(DVec3::ZERO, DVec3::ZERO)
                .unwrap_err()
                .to_string(),
            "normal: must be non-zero"
        );
        assert!(
            Triangle::new([DVec3::ZERO, DVec3::X, 2.0 * DVec3::X]).is_err(),
            "collinear"
        );
        assert!(
            Rectangle::new(DVec3::ZERO, [DVec3::X, DVec3::new(1.0, 1.0, 0.0)]).is_err(),
            "not perpendicular"
        );
        let nonplanar = vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(1.0, 1.0, 0.1),
            DVec3::new(0.0, 1.0, 0.0),
        ];
        assert!(
            Polygon::new(nonplanar)
                .unwrap_err()
                .to_string()
                .contains("not planar"),
            "non-planar quad"
        );
    }
}
