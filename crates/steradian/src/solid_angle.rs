//! Solid angles Ω seen from a point P, in steradians.
//!
//! Sign convention for planar shapes (Van Oosterom–Strackee): the signed solid angle
//! is **positive when P lies on the back side** of the shape's normal (the right-hand
//! normal of the vertex order, or a disk's `normal`), i.e. when (v₀ − P)·n > 0, and
//! negative on the front side. The unsigned value is its absolute value.

use crate::error::{Error, Result};
use crate::geometry::{Disk, Polygon, Rectangle, Shape, Sphere, Triangle};
use glam::DVec3;

fn todo(what: &str) -> Error {
    Error::not_applicable(what, "not implemented yet")
}

/// Signed solid angle of a triangle (Van Oosterom–Strackee with atan2).
///
/// # Errors
/// `point: must be finite`.
pub fn triangle_signed(p: DVec3, t: &Triangle) -> Result<f64> {
    let _ = (p, t);
    Err(todo("triangle"))
}

/// Unsigned solid angle of a triangle, in [0, 2π].
///
/// # Errors
/// `point: must be finite`.
pub fn triangle(p: DVec3, t: &Triangle) -> Result<f64> {
    triangle_signed(p, t).map(f64::abs)
}

/// Signed solid angle of a planar convex polygon.
///
/// # Errors
/// `point: must be finite`.
pub fn polygon_signed(p: DVec3, poly: &Polygon) -> Result<f64> {
    let _ = (p, poly);
    Err(todo("polygon"))
}

/// Unsigned solid angle of a planar convex polygon, in [0, 2π].
///
/// # Errors
/// `point: must be finite`.
pub fn polygon(p: DVec3, poly: &Polygon) -> Result<f64> {
    polygon_signed(p, poly).map(f64::abs)
}

/// Signed solid angle of a rectangle.
///
/// # Errors
/// `point: must be finite`.
pub fn rectangle_signed(p: DVec3, r: &Rectangle) -> Result<f64> {
    let _ = (p, r);
    Err(todo("rectangle"))
}

/// Unsigned solid angle of a rectangle, in [0, 2π].
///
/// # Errors
/// `point: must be finite`.
pub fn rectangle(p: DVec3, r: &Rectangle) -> Result<f64> {
    rectangle_signed(p, r).map(f64::abs)
}

/// Signed solid angle of a disk (positive when P is on the back side of its normal).
///
/// # Errors
/// `point: must be finite`.
pub fn disk_signed(p: DVec3, d: &Disk) -> Result<f64> {
    let _ = (p, d);
    Err(todo("disk"))
}

/// Unsigned solid angle of a disk, in [0, 2π].
///
/// # Errors
/// `point: must be finite`.
pub fn disk(p: DVec3, d: &Disk) -> Result<f64> {
    disk_signed(p, d).map(f64::abs)
}

/// Solid angle of a sphere seen from an outside point, Ω = 2π(1 − √(1 − (R/d)²)).
///
/// # Errors
/// `point: must be finite`, `point: inside the sphere`.
pub fn sphere(p: DVec3, s: &Sphere) -> Result<f64> {
    let _ = (p, s);
    Err(todo("sphere"))
}

/// Unsigned solid angle of any shape.
///
/// # Errors
/// As the function for the shape.
pub fn of_shape(p: DVec3, shape: &Shape) -> Result<f64> {
    match shape {
        Shape::Triangle(t) => triangle(p, t),
        Shape::Polygon(q) => polygon(p, q),
        Shape::Rectangle(r) => rectangle(p, r),
        Shape::Disk(d) => disk(p, d),
        Shape::Sphere(s) => sphere(p, s),
    }
}

/// The name of the method [`of_shape`] uses for a shape.
#[must_use]
pub fn method(shape: &Shape) -> &'static str {
    match shape {
        Shape::Triangle(_) | Shape::Polygon(_) | Shape::Rectangle(_) => "van-oosterom-strackee",
        Shape::Disk(_) => "disk-elliptic",
        Shape::Sphere(_) => "sphere-cap",
    }
}

/// The fraction of the whole sphere of directions, Ω / (4π).
///
/// ```
/// assert_eq!(steradian::solid_angle::fraction_of_sphere(std::f64::consts::PI), 0.25);
/// ```
#[must_use]
pub fn fraction_of_sphere(omega: f64) -> f64 {
    omega / (4.0 * std::f64::consts::PI)
}
