//! Validated shapes and the receiver.
//!
//! Every constructor checks its input and returns an [`Error`] naming the field
//! (`vertices`, `normal`, `radius`, …) when it is not a proper shape; the fields are
//! private so that a value of these types is always valid, and the functions of
//! [`crate::solid_angle`] and [`crate::radiometry`] can rely on it.
use crate::math::Portable as _;

use crate::error::{Error, Result, finite, finite_vec};
use crate::math::scale_of;
use glam::DVec3;

pub use crate::shape_methods::ShapeKind;

/// Relative tolerance for planarity of polygons (distance of a vertex from the
/// polygon's plane over the polygon's diameter).
pub const PLANARITY_TOLERANCE: f64 = 1e-9;

/// Relative tolerance for perpendicularity of rectangle edges (|e₁·e₂| / (|e₁||e₂|)).
pub const PERPENDICULAR_TOLERANCE: f64 = 1e-9;

/// Smallest accepted sine of the angle between two edges (or of a polygon's area over
/// its squared diameter) before a shape counts as collinear.
pub const COLLINEAR_TOLERANCE: f64 = 1e-12;

/// Largest accepted magnitude of a shape coordinate (vertex, corner, edge, centre,
/// radius; the receiver point is not limited). Beyond it areas and squared distances would overflow f64.
pub const MAX_COORDINATE: f64 = 1e150;

/// Smallest accepted area of a shape (length²). Below it the area pdf 1/A of the
/// samplers would overflow; sizes down to about 1e-150 are accepted.
pub const MIN_AREA: f64 = 1e-300;

/// `v` if it is finite and every coordinate is at most [`MAX_COORDINATE`] in magnitude.
fn in_range(field: &str, v: DVec3) -> Result<DVec3> {
    finite_vec(field, v)?;
    if v.abs().max_element() > MAX_COORDINATE {
        return Err(Error::invalid(
            field,
            "coordinates beyond 1e150 are not supported",
        ));
    }
    Ok(v)
}

/// `area` if it is at least [`MIN_AREA`].
fn area_in_range(field: &str, area: f64) -> Result<f64> {
    if area < MIN_AREA {
        return Err(Error::invalid(field, "too small (area below 1e-300)"));
    }
    Ok(area)
}

/// 2^−e for the binary exponent e of `s` (s finite, > 0): an exact factor that brings
/// `s` into [1, 2), so that products of the scaled lengths neither overflow nor underflow.
/// `s` below 2⁻¹⁰⁰⁰ counts as 2⁻¹⁰⁰⁰ (2¹⁰⁷⁴ is not a finite f64; such shapes are far
/// below [`MIN_AREA`] and get rejected anyway).
fn pow2_scale(s: f64) -> f64 {
    let x = s.clamp(2f64.powi(-1000), f64::MAX);
    let e = ((x.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    2f64.powi(-e / 2) * 2f64.powi(-(e - e / 2))
}

/// Length of `v` without overflow or underflow (0 for the zero vector).
fn robust_length(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    if m == 0.0 {
        return 0.0;
    }
    m * (v / m).length()
}

/// The edges (b − a, c − a) scaled by one exact power of two so that the largest
/// component is in [1, 2), and that factor (1 when both edges are zero).
fn scaled_edges(a: DVec3, b: DVec3, c: DVec3) -> (DVec3, DVec3, f64) {
    let (e1, e2) = (b - a, c - a);
    let s = e1.abs().max(e2.abs()).max_element();
    let f = if s > 0.0 { pow2_scale(s) } else { 1.0 };
    (e1 * f, e2 * f, f)
}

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
    try_unit(v).ok_or_else(|| Error::invalid(field, "must be non-zero"))
}

/// [`unit`] without the error: `None` for a zero or non-finite `v`. Unlike
/// `DVec3::try_normalize`, whose squared length underflows below ~1e-154 and overflows
/// above ~1e154, it gives a unit vector for every finite non-zero `v`.
///
/// Fast path: where |v|² lies in [1e-200, 1e200] (|v| between 1e-100 and 1e100, so that
/// squaring neither underflows nor overflows), v · (1/√|v|²): one division and a square
/// root instead of six divisions (the rescaled form, kept for the rest of the range).
pub(crate) fn try_unit(v: DVec3) -> Option<DVec3> {
    let l2 = v.length_squared();
    if (1e-200..=1e200).contains(&l2) {
        return Some(v * (1.0 / l2.sqrt()));
    }
    if !v.is_finite() {
        return None;
    }
    let m = v.abs().max_element();
    if m == 0.0 {
        return None;
    }
    let w = v / m;
    Some(w / w.length())
}

fn positive(field: &str, x: f64) -> Result<f64> {
    finite(field, x)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(Error::invalid(field, format!("must be > 0 (got {x})")))
    }
}

/// A radius: > 0, at most [`MAX_COORDINATE`], with area `factor`·R² ≥ [`MIN_AREA`].
fn sized(field: &str, r: f64, factor: f64) -> Result<f64> {
    positive(field, r)?;
    if r > MAX_COORDINATE {
        return Err(Error::invalid(
            field,
            "coordinates beyond 1e150 are not supported",
        ));
    }
    area_in_range(field, factor * r * r).map(|_| r)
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
    /// ```
    /// use steradian::prelude::*;
    /// // The normal may have any length: (3, 0, 4) is stored as (3, 0, 4)/5.
    /// let r = Receiver::new(DVec3::new(1.0, 2.0, 0.0), DVec3::new(3.0, 0.0, 4.0))?;
    /// assert!((r.normal() - DVec3::new(0.6, 0.0, 0.8)).length() < 1e-15);
    /// let e = Receiver::new(DVec3::ZERO, DVec3::ZERO).unwrap_err();
    /// assert_eq!(e.to_string(), "normal: must be non-zero");
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `point: must be finite`, `normal: must be finite`, `normal: must be non-zero`.
    /// The point may be anywhere (the solid-angle functions rescale far points).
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
    /// unit((v₁−v₀)×(v₂−v₀)), computed once in `new`.
    normal: DVec3,
    /// ½|(v₁−v₀)×(v₂−v₀)|, computed once in `new`.
    area: f64,
}

impl Triangle {
    /// A triangle from three vertices.
    ///
    /// The collinearity test is scale-free: the edges are scaled by an exact power of
    /// two first, so a triangle of size 1e-100 or 1e100 is judged like one of size 1.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // Legs 3 and 4 in the xy-plane: area ½·3·4 = 6, right-hand normal X × Y = +Z.
    /// let t = Triangle::new([DVec3::ZERO, 3.0 * DVec3::X, 4.0 * DVec3::Y])?;
    /// assert!((t.area() - 6.0).abs() < 1e-15);
    /// assert!((t.normal() - DVec3::Z).length() < 1e-15);
    /// let e = Triangle::new([DVec3::ZERO, DVec3::X, 2.0 * DVec3::X]).unwrap_err();
    /// assert!(e.to_string().contains("collinear"), "{e}");
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `vertices: must be finite`, `vertices: coordinates beyond 1e150 are not
    /// supported`, `vertices: collinear (zero area)`, `vertices: too small (area below
    /// 1e-300)`.
    pub fn new(vertices: [DVec3; 3]) -> Result<Self> {
        for v in vertices {
            in_range("vertices", v)?;
        }
        let (e1, e2, f) = scaled_edges(vertices[0], vertices[1], vertices[2]);
        let e3 = e2 - e1;
        let c = e1.cross(e2).length();
        let longest = e1.length().max(e2.length()).max(e3.length());
        if c <= COLLINEAR_TOLERANCE * longest * longest {
            return Err(Error::invalid("vertices", "collinear (zero area)"));
        }
        let area = area_in_range("vertices", 0.5 * c / f / f)?;
        Ok(Self {
            vertices,
            normal: e1.cross(e2).normalize(),
            area,
        })
    }

    /// The three vertices.
    #[must_use]
    pub fn vertices(&self) -> [DVec3; 3] {
        self.vertices
    }

    /// The unit right-hand normal, unit((v₁−v₀)×(v₂−v₀)).
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        self.normal
    }

    /// The area ½|(v₁−v₀)×(v₂−v₀)|, computed on exactly rescaled edges (no underflow).
    #[must_use]
    pub fn area(&self) -> f64 {
        self.area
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
    /// ```
    /// use steradian::prelude::*;
    /// // A regular hexagon of circumradius 1 in the xy-plane: area 3√3/2, normal +Z.
    /// let hex: Vec<DVec3> = (0..6)
    ///     .map(|k| (k as f64 * std::f64::consts::FRAC_PI_3).sin_cos())
    ///     .map(|(s, c)| DVec3::new(c, s, 0.0))
    ///     .collect();
    /// let p = Polygon::new(hex)?;
    /// assert!((p.area() - 1.5 * 3f64.sqrt()).abs() < 1e-14);
    /// assert!((p.normal() - DVec3::Z).length() < 1e-15);
    /// // A dart (the fourth vertex pushed inwards) is rejected.
    /// let dart = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (1.0, 0.5), (0.0, 2.0)];
    /// let e = Polygon::new(dart.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect());
    /// assert!(e.unwrap_err().to_string().contains("not convex"));
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `vertices: need at least 3 (got n)`, `vertices: must be finite`,
    /// `vertices: coordinates beyond 1e150 are not supported`,
    /// `vertices: too small (area below 1e-300)`, `vertices: repeated vertex k`, `vertices: collinear (zero area)`,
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
            in_range("vertices", *v)?;
        }
        let centroid = vertices.iter().copied().sum::<DVec3>() / n as f64;
        let rel: Vec<DVec3> = vertices.iter().map(|v| *v - centroid).collect();
        // Every test below is relative: work on coordinates scaled by an exact power of
        // two (largest in [1, 2)), so that tiny and huge polygons are judged alike.
        let s = scale_of(&rel);
        let f = if s > 0.0 { pow2_scale(s) } else { 1.0 };
        let rel: Vec<DVec3> = rel.iter().map(|r| *r * f).collect();
        let diameter = 2.0 * scale_of(&rel);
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
        let area = area_in_range("vertices", area / f / f)?;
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
            turning += s.atan2_p(e0.dot(e1));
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
    /// unit(e₁×e₂), computed once in `new`.
    normal: DVec3,
    /// |e₁||e₂|, computed once in `new`.
    area: f64,
}

impl Rectangle {
    /// A rectangle from a corner and two edge vectors.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // A 2 × 3 rectangle: area 6, normal X × Y = +Z, opposite vertex corner + e₁ + e₂.
    /// let r = Rectangle::new(DVec3::new(1.0, 1.0, 0.0), [2.0 * DVec3::X, 3.0 * DVec3::Y])?;
    /// assert!((r.area() - 6.0).abs() < 1e-15);
    /// assert!((r.normal() - DVec3::Z).length() < 1e-15);
    /// assert_eq!(r.vertices()[2], DVec3::new(3.0, 4.0, 0.0));
    /// let e = Rectangle::new(DVec3::ZERO, [DVec3::X, DVec3::X + DVec3::Y]).unwrap_err();
    /// assert_eq!(e.to_string(), "edges: not perpendicular");
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `corner: must be finite`, `edges: must be finite`, `corner` / `edges:
    /// coordinates beyond 1e150 are not supported`, `edges: must be non-zero`,
    /// `edges: not perpendicular`, `edges: too small (area below 1e-300)`.
    pub fn new(corner: DVec3, edges: [DVec3; 2]) -> Result<Self> {
        in_range("corner", corner)?;
        for e in edges {
            in_range("edges", e)?;
        }
        in_range("corner", corner + edges[0] + edges[1])?;
        let (l1, l2) = (robust_length(edges[0]), robust_length(edges[1]));
        if l1 == 0.0 || l2 == 0.0 {
            return Err(Error::invalid("edges", "must be non-zero"));
        }
        if (edges[0] / l1).dot(edges[1] / l2).abs() > PERPENDICULAR_TOLERANCE {
            return Err(Error::invalid("edges", "not perpendicular"));
        }
        let area = area_in_range("edges", l1 * l2)?;
        Ok(Self {
            corner,
            edges,
            normal: (edges[0] / l1).cross(edges[1] / l2).normalize(),
            area,
        })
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
        self.normal
    }

    /// The area |e₁||e₂|.
    #[must_use]
    pub fn area(&self) -> f64 {
        self.area
    }
}

// Disks and spheres, the round shapes, live in their own file; their paths stay
// `geometry::Disk` and `geometry::Sphere`.
#[path = "geometry_round.rs"]
mod round;
pub use round::{Disk, Sphere};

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
    pub const fn name(&self) -> &'static str {
        self.kind().name()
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
#[path = "geometry_tests.rs"]
mod tests;
