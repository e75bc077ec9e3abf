//! Solid angles Ω seen from a point P, in steradians.
//!
//! Sign convention for planar shapes (Van Oosterom–Strackee): the signed solid angle
//! is **positive when P lies on the back side** of the shape's normal (the right-hand
//! normal of the vertex order, or a disk's `normal`), i.e. when (v₀ − P)·n > 0, and
//! negative on the front side. The unsigned value is its absolute value.
//!
//! A point **on** a planar shape (in its plane, inside it or on its boundary) has no
//! solid angle: Ω jumps from −2π to +2π across the surface (and is ±π on an edge), so
//! every function here answers `point: on the shape` there. A point in the plane but
//! outside the shape sees Ω = 0.
//!
//! Methods (all f64, chosen to keep full relative accuracy where the textbook forms
//! cancel):
//! * triangles, polygons and rectangles: Van Oosterom–Strackee with `atan2`, the triple
//!   product taken from edge vectors, polygons as a fan of triangles of one sign (about
//!   the foot of the perpendicular from P when it falls inside, else from vertex 0);
//! * disks: Paxton's complete-elliptic-integral form (Heuman-Lambda variant) through Carlson's integrals
//!   near the disk, and its exterior Legendre series far from it;
//! * spheres: the cap 2π(1 − cos α) written without cancellation.
use crate::math::Portable as _;

use crate::error::{Error, Result, finite_result, finite_vec};
use crate::geometry::{Polygon, Rectangle, Shape, Sphere, Triangle};
use glam::DVec3;
use std::f64::consts::TAU;

#[path = "solid_angle_disk.rs"]
mod disk;
pub use disk::{DISK_SERIES_DISTANCE, disk, disk_signed};

fn on_shape() -> Error {
    Error::invalid(
        "point",
        "on the shape (the solid angle jumps from -2pi to 2pi across it)",
    )
}

/// 2^−e for the binary exponent e of `s` (s finite, > 0): a factor that brings `s` into
/// [1, 2) exactly.
fn pow2_scale(s: f64) -> f64 {
    let mut x = s;
    let mut f = 1.0;
    // Subnormals first get multiplied into the normal range.
    while x < f64::MIN_POSITIVE {
        x *= 2f64.powi(54);
        f *= 2f64.powi(54);
    }
    let e = ((x.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    // 2^−e may not be representable as one factor for e = −1022 … 1023; split it.
    f * 2f64.powi(-e / 2) * 2f64.powi(-(e - e / 2))
}

/// Van Oosterom–Strackee numerator and denominator for the triangle (v₀, v₁, v₂) seen
/// from P: N = a·((v₁−v₀)×(v₂−v₀)), D = |a||b||c| + (a·b)|c| + (a·c)|b| + (b·c)|a| with
/// a, b, c = vᵢ − P. Both are rescaled by a power of two (Ω depends only on their
/// ratio) when the lengths would overflow or underflow.
#[inline]
fn vos_terms(p: DVec3, v0: DVec3, v1: DVec3, v2: DVec3) -> (f64, f64) {
    let (a, b, c) = (v0 - p, v1 - p, v2 - p);
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let m = la.max(lb).max(lc);
    if m > 1e-60 && m < 1e60 {
        let n = a.dot((v1 - v0).cross(v2 - v0));
        let d = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
        (n, d)
    } else {
        vos_terms_scaled(a, b, c, v1 - v0, v2 - v0)
    }
}

#[cold]
fn vos_terms_scaled(a: DVec3, b: DVec3, c: DVec3, e1: DVec3, e2: DVec3) -> (f64, f64) {
    let s = a.abs().max(b.abs()).max(c.abs()).max_element();
    if !(s.is_finite() && s > 0.0) {
        return (f64::NAN, f64::NAN);
    }
    let f = pow2_scale(s);
    let (a, b, c, e1, e2) = (a * f, b * f, c * f, e1 * f, e2 * f);
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let n = a.dot(e1.cross(e2));
    let d = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    (n, d)
}

/// Signed solid angle of one triangle, 2·atan2(N, D) in (−2π, 2π].
#[inline]
fn vos_piece(p: DVec3, v0: DVec3, v1: DVec3, v2: DVec3) -> Result<f64> {
    let (n, d) = vos_terms(p, v0, v1, v2);
    if n == 0.0 && d <= 0.0 {
        // P in the plane, inside the triangle or on its boundary.
        return Err(on_shape());
    }
    Ok(2.0 * n.atan2_p(d))
}

/// Signed solid angle of a triangle, Van Oosterom–Strackee (1983):
/// Ωs = 2·atan2(N, D), with a, b, c = v₀ − P, v₁ − P, v₂ − P,
/// N = a·((v₁ − v₀)×(v₂ − v₀)) (= a·(b×c), but from the edges, so that a tiny far
/// triangle keeps its digits) and D = |a||b||c| + (a·b)|c| + (a·c)|b| + (b·c)|a|.
///
/// In steradians, in (−2π, 2π); positive when P is on the back side of the right-hand
/// normal (v₁−v₀)×(v₂−v₀). `atan2` keeps Ω > π right (a point just above the triangle
/// sees nearly 2π). Any length unit.
///
/// ```
/// use steradian::{geometry::Triangle, solid_angle, DVec3};
/// // One octant: the triangle (X, Y, Z) seen from the origin is 1/8 of the sphere.
/// let t = Triangle::new([DVec3::X, DVec3::Y, DVec3::Z]).unwrap();
/// let w = solid_angle::triangle_signed(DVec3::ZERO, &t).unwrap();
/// assert!((w - std::f64::consts::PI / 2.0).abs() < 1e-15);
/// ```
///
/// # Errors
/// `point: must be finite`; `point: on the shape` when P lies in the triangle's plane,
/// inside it or on its boundary.
#[inline]
pub fn triangle_signed(p: DVec3, t: &Triangle) -> Result<f64> {
    finite_vec("point", p)?;
    let [v0, v1, v2] = t.vertices();
    finite_result("solid angle", vos_piece(p, v0, v1, v2)?)
}

/// Unsigned solid angle of a triangle, |Ωs| in [0, 2π) (see [`triangle_signed`]).
///
/// ```
/// use steradian::{geometry::Triangle, solid_angle, DVec3};
/// // The centre and two corners of the unit square at height 1: by symmetry a quarter of
/// // the square's Ω = 4·asin(a²/(a² + 4h²)), i.e. asin(1/5).
/// let t = Triangle::new([DVec3::Z, DVec3::new(0.5, -0.5, 1.0), DVec3::new(0.5, 0.5, 1.0)])?;
/// assert!((solid_angle::triangle(DVec3::ZERO, &t)? - 0.2f64.asin()).abs() < 1e-15);
/// # Ok::<(), steradian::Error>(())
/// ```
///
/// # Errors
/// `point: must be finite`; `point: on the shape`.
pub fn triangle(p: DVec3, t: &Triangle) -> Result<f64> {
    triangle_signed(p, t).map(f64::abs)
}

/// Unsigned solid angle of the triangle (F, vᵢ, vⱼ) seen from P = F + h n, where F is
/// the foot of the perpendicular from P on the polygon's plane and xᵢ = vᵢ − F,
/// xⱼ = vⱼ − F lie in that plane. Van Oosterom–Strackee with a = F − P = −h n,
/// b = xᵢ − a, c = xⱼ − a, and the common factor |h| taken out of N and D:
///
/// Ω = 2 atan2(|n·(xᵢ × xⱼ)|, |b||c| + xᵢ·xⱼ + h² + |h|(|b| + |c|)).
///
/// When xᵢ·xⱼ < 0 the cancelling pair is rewritten without cancellation,
/// |b||c| + xᵢ·xⱼ = (|xᵢ × xⱼ|² + h²(|xᵢ|² + |xⱼ|² + h²)) / (|b||c| − xᵢ·xⱼ),
/// so that every term of the denominator is ≥ 0: each piece is in [0, π] however
/// small h is (as h → 0 it tends to the plane angle of the piece at F), and pieces
/// that tile the polygon add up to at most 2π up to rounding.
#[inline]
fn foot_piece(xi: DVec3, xj: DVec3, h: f64, n: DVec3) -> f64 {
    // Ω is homogeneous of degree 0: scale the three lengths into [1, 2) when a
    // square or a fourth power could overflow or underflow.
    let m = xi.abs().max(xj.abs()).max_element().max(h.abs());
    let (xi, xj, h) = if m > 1e-60 && m < 1e60 {
        (xi, xj, h)
    } else {
        let f = pow2_scale(m);
        (xi * f, xj * f, h * f)
    };
    let cr = xi.cross(xj);
    let num = n.dot(cr).abs();
    let h2 = h * h;
    let (li2, lj2) = (xi.length_squared(), xj.length_squared());
    let (lb, lc) = ((li2 + h2).sqrt(), (lj2 + h2).sqrt());
    let dot = xi.dot(xj);
    let pair = if dot < 0.0 {
        (cr.length_squared() + h2 * (li2 + lj2 + h2)) / (lb * lc - dot)
    } else {
        lb * lc + dot
    };
    let den = pair + h2 + h.abs() * (lb + lc);
    2.0 * num.atan2_p(den)
}

/// Signed solid angle of a convex planar polygon with unit normal `n` (the right-hand
/// normal of the vertex order), given by its vertices.
///
/// Every fan triangle of a convex polygon has the orientation of `n`, so every piece
/// has the sign of −h exactly, h = (P − v₀)·n; the pieces are summed unsigned and the
/// sign of −h is imposed (near an edge the computed sign of a piece's numerator is
/// rounding noise).
/// * When the foot F = P − h n of the perpendicular lies strictly inside the polygon,
///   the fan (F, vᵢ, vᵢ₊₁) about F ([`foot_piece`], each piece in [0, π], no
///   cancellation however close P is to the plane). The exact value is below 2π; the
///   sum is clamped to 2π against rounding. (A fan from a vertex would put P over a
///   diagonal, e.g. above the centre of a rectangle, where the VOS denominators of
///   both halves are O(h) formed from O(1) terms: within rounding of the plane each
///   half could come out as anything in [0, 2π] and their sum as 3π or 4π.)
/// * Otherwise the fan (v₀, vᵢ, vᵢ₊₁) from vertex 0: its diagonals lie inside the
///   polygon, away from F. With F on or outside the boundary the polygon lies in a
///   half-plane whose edge passes through or beyond F, so the exact Ω is at most π;
///   the sum is clamped to π (rounding can only exceed it when P is within rounding of
///   an edge line and of the plane, where Ω itself is ill-conditioned).
///
/// The polygon is given as `origin` and offsets `w` from it (vertex i = origin + wᵢ, w₀ = 0):
/// every edge is a difference of offsets, so that a rectangle's exact edges are never
/// rounded into corner + edge.
fn fan_signed(p: DVec3, origin: DVec3, w: &[DVec3], n: DVec3) -> Result<f64> {
    let k = w.len();
    let base = origin - p;
    let h = -base.dot(n);
    // The foot F = P − h n relative to the origin.
    let foot = -base - h * n;
    let strictly_inside = (0..k).all(|i| {
        let (a, b) = (w[i], w[(i + 1) % k]);
        (b - a).cross(foot - a).dot(n) > 0.0
    });
    if strictly_inside && h.is_finite() {
        if h == 0.0 {
            return Err(on_shape());
        }
        // In-plane vectors from the foot, with any out-of-plane rounding removed.
        let x: Vec<DVec3> = w
            .iter()
            .map(|&wi| {
                let d = wi - foot;
                d - d.dot(n) * n
            })
            .collect();
        let sum: f64 = (0..k).map(|i| foot_piece(x[i], x[(i + 1) % k], h, n)).sum();
        return finite_result("solid angle", -h.signum() * sum.min(TAU));
    }
    let (mut sum, mut signed) = (0.0, 0.0);
    for i in 1..k - 1 {
        let (a, b, c) = (base + w[0], base + w[i], base + w[i + 1]);
        let (num, den) = vos_terms_rel(a, b, c, w[i] - w[0], w[i + 1] - w[0]);
        if num == 0.0 && den <= 0.0 {
            return Err(on_shape());
        }
        let piece = 2.0 * num.atan2_p(den);
        sum += piece.abs();
        signed += piece;
    }
    // h overflows only for P ~1e308 away, where the pieces' own signs are reliable.
    let sign = if !h.is_finite() {
        f64::signum(signed)
    } else if h == 0.0 {
        0.0
    } else {
        -h.signum()
    };
    finite_result("solid angle", sign * sum.min(std::f64::consts::PI))
}

/// [`vos_terms`] from the vertices relative to P (a, b, c) and the two edges from a.
#[inline]
fn vos_terms_rel(a: DVec3, b: DVec3, c: DVec3, e1: DVec3, e2: DVec3) -> (f64, f64) {
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let m = la.max(lb).max(lc);
    if m > 1e-60 && m < 1e60 {
        let n = a.dot(e1.cross(e2));
        let d = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
        (n, d)
    } else {
        vos_terms_scaled(a, b, c, e1, e2)
    }
}

/// Signed solid angle of a planar convex polygon, in (−2π, 2π) steradians; positive
/// when P is on the back side of the right-hand normal of the vertex order. It is the
/// sum of the Van Oosterom–Strackee angles (see [`triangle_signed`]) of a fan of
/// triangles of one sign: about the foot F of the perpendicular from P when F is
/// inside the polygon, Ωs = Σᵢ Ω(F, vᵢ, vᵢ₊₁), else from vertex 0, Ωs = Σᵢ Ω(v₀, vᵢ, vᵢ₊₁).
///
/// ```
/// use steradian::{geometry::Polygon, solid_angle, DVec3};
/// // A face of the cube [−1, 1]³ seen from its centre: 4π/6.
/// let face = Polygon::new(vec![
///     DVec3::new(-1.0, -1.0, 1.0), DVec3::new(1.0, -1.0, 1.0),
///     DVec3::new(1.0, 1.0, 1.0), DVec3::new(-1.0, 1.0, 1.0),
/// ]).unwrap();
/// let w = solid_angle::polygon(DVec3::ZERO, &face).unwrap();
/// assert!((w - 4.0 * std::f64::consts::PI / 6.0).abs() < 1e-15);
/// ```
///
/// Edge cases (tested against closed forms): P in the plane outside the polygon gives
/// exactly 0; P within rounding of the plane (down to h = 5e-324) gives −sign(h)·(2π − O(h))
/// over the interior and O(h) outside, never beyond 2π; a tiny far polygon keeps its
/// relative accuracy (Ω down to ~1e-300, no false 0) and a huge near one tends to 2π
/// from below.
///
/// # Errors
/// `point: must be finite`; `point: on the shape` when P lies in the polygon's plane,
/// inside it or on its boundary.
pub fn polygon_signed(p: DVec3, poly: &Polygon) -> Result<f64> {
    finite_vec("point", p)?;
    let v = poly.vertices();
    let w: Vec<DVec3> = v.iter().map(|x| *x - v[0]).collect();
    fan_signed(p, v[0], &w, poly.normal())
}

/// Unsigned solid angle of a planar convex polygon, in [0, 2π).
///
/// ```
/// use steradian::{geometry::Polygon, solid_angle, DVec3};
/// // The unit square turned by 45° about the axis (a diamond) at height 1: the same
/// // Ω = 4·asin(a²/(a² + 4h²)) = 4·asin(1/5) as the square itself.
/// let r = 0.5f64.sqrt();
/// let diamond = [(r, 0.0), (0.0, r), (-r, 0.0), (0.0, -r)];
/// let poly = Polygon::new(diamond.iter().map(|&(x, y)| DVec3::new(x, y, 1.0)).collect())?;
/// let omega = solid_angle::polygon(DVec3::ZERO, &poly)?;
/// assert!((omega - 4.0 * 0.2f64.asin()).abs() < 1e-14);
/// # Ok::<(), steradian::Error>(())
/// ```
///
/// # Errors
/// `point: must be finite`; `point: on the shape`.
pub fn polygon(p: DVec3, poly: &Polygon) -> Result<f64> {
    polygon_signed(p, poly).map(f64::abs)
}

/// Signed solid angle of a rectangle (as the polygon of its four vertices, see
/// [`polygon_signed`], with the vertices taken as the corner plus its exact edges, never
/// rounded into corner + edge, so that a tiny far rectangle keeps its digits), in (−2π, 2π) steradians; positive when P is on the back side
/// of unit(e₁×e₂).
///
/// ```
/// use steradian::{geometry::Rectangle, solid_angle, DVec3};
/// // On axis: Ω = 4·asin(ab / √((a² + 4d²)(b² + 4d²))).
/// let r = Rectangle::new(DVec3::new(-1.0, -0.5, 1.0), [2.0 * DVec3::X, DVec3::Y]).unwrap();
/// let w = solid_angle::rectangle(DVec3::ZERO, &r).unwrap();
/// assert!((w - 4.0 * (2.0f64 / (8.0f64 * 5.0).sqrt()).asin()).abs() < 1e-15);
/// ```
///
/// # Errors
/// `point: must be finite`; `point: on the shape`.
pub fn rectangle_signed(p: DVec3, r: &Rectangle) -> Result<f64> {
    finite_vec("point", p)?;
    let [a, b] = r.edges();
    fan_signed(p, r.corner(), &[DVec3::ZERO, a, a + b, b], r.normal())
}

/// Unsigned solid angle of a rectangle, in [0, 2π).
///
/// ```
/// use steradian::{geometry::Rectangle, solid_angle, DVec3};
/// // a × b = 1 × 3 centred on the axis at h = 0.5:
/// // Ω = 4·atan(ab / (2h·√(4h² + a² + b²))) = 4·atan(3/√11).
/// let r = Rectangle::new(DVec3::new(-0.5, -1.5, 0.5), [DVec3::X, 3.0 * DVec3::Y])?;
/// let omega = solid_angle::rectangle(DVec3::ZERO, &r)?;
/// assert!((omega - 4.0 * (3.0 / 11f64.sqrt()).atan()).abs() < 1e-14);
/// # Ok::<(), steradian::Error>(())
/// ```
///
/// # Errors
/// `point: must be finite`; `point: on the shape`.
pub fn rectangle(p: DVec3, r: &Rectangle) -> Result<f64> {
    rectangle_signed(p, r).map(f64::abs)
}

/// Length of `v` without overflow or underflow.
fn robust_length(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * (v / m).length()
}

/// Solid angle of a sphere of radius R seen from a point at distance d > R from its
/// centre: the cap Ω = 2π(1 − √(1 − (R/d)²)), in steradians, in (0, 2π).
///
/// Evaluated without cancellation as Ω = 2π·x/(1 + √(1 − x)), x = (R/d)², with
/// 1 − x = (t − 1)(t + 1)/t², t = d/R; that is Ω = 2π/(t(t + √((t − 1)(t + 1)))).
/// The Sun from 1 au (Ω ≈ 6.8e−5 sr) and a sphere 10⁶ radii away are exact to rounding.
///
/// ```
/// use steradian::{geometry::Sphere, solid_angle, DVec3};
/// let s = Sphere::new(DVec3::ZERO, 1.0).unwrap();
/// let w = solid_angle::sphere(DVec3::new(0.0, 0.0, 2.0), &s).unwrap();
/// assert!((w - 2.0 * std::f64::consts::PI * (1.0 - 3f64.sqrt() / 2.0)).abs() < 1e-15);
/// ```
///
/// # Errors
/// `point: must be finite`; `point: inside the sphere` when d < R (on the surface,
/// d = R, the sphere fills a half space: 2π).
pub fn sphere(p: DVec3, s: &Sphere) -> Result<f64> {
    finite_vec("point", p)?;
    let u = (p - s.center()) / s.radius();
    if !u.is_finite() {
        return Ok(0.0);
    }
    let t = robust_length(u);
    if t < 1.0 {
        return Err(Error::invalid("point", "inside the sphere"));
    }
    let root = ((t - 1.0) * (t + 1.0)).sqrt();
    finite_result("solid angle", TAU / (t * (t + root)))
}

/// Unsigned solid angle of any shape.
///
/// ```
/// use steradian::{geometry::{Disk, Shape, Sphere}, solid_angle, DVec3};
/// use std::f64::consts::TAU;
/// // A disk R = 4 on the axis at h = 3: 2π(1 − h/√(h² + R²)) = 2π(1 − 3/5).
/// let disk: Shape = Disk::new(DVec3::new(0.0, 0.0, 3.0), DVec3::Z, 4.0)?.into();
/// assert!((solid_angle::of_shape(DVec3::ZERO, &disk)? - TAU * 0.4).abs() < 1e-14);
/// // A sphere R = 1 at d = 2: 2π(1 − √(1 − (R/d)²)) = 2π(1 − √3/2).
/// let ball: Shape = Sphere::new(DVec3::new(0.0, 0.0, -2.0), 1.0)?.into();
/// let exact = TAU * (1.0 - 3f64.sqrt() / 2.0);
/// assert!((solid_angle::of_shape(DVec3::ZERO, &ball)? - exact).abs() < 1e-14);
/// # Ok::<(), steradian::Error>(())
/// ```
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

/// The name of the method [`of_shape`] uses for a shape: `van-oosterom-strackee`
/// (polygonal shapes, fan of triangles), `paxton-carlson-legendre` (disks: elliptic
/// form near, exterior Legendre series far), `sphere-cap`.
#[must_use]
pub fn method(shape: &Shape) -> &'static str {
    match shape {
        Shape::Triangle(_) | Shape::Polygon(_) | Shape::Rectangle(_) => "van-oosterom-strackee",
        Shape::Disk(_) => "paxton-carlson-legendre",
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

/// The area S = ω r² that a solid angle ω (sr) cuts from a sphere of radius r centred
/// at its apex (lecture: ω = S / r²). Units: r in any length unit, S in that unit squared.
///
/// # Errors
/// `omega: must be in [0, 4pi]`, `r: must be > 0`, a non-finite result.
///
/// ```
/// // A hemisphere (2π sr) on a sphere of radius 3 is 18π.
/// let s = steradian::solid_angle::area_on_sphere(std::f64::consts::TAU, 3.0).unwrap();
/// assert!((s - 18.0 * std::f64::consts::PI).abs() < 1e-13);
/// ```
pub fn area_on_sphere(omega: f64, r: f64) -> Result<f64> {
    check_omega_radius(omega, r)?;
    crate::error::finite_result("area", omega * r * r)
}

/// The solid angle ω = S / r² (sr) of an area S on a sphere of radius r around the apex;
/// S grows with r², ω does not.
///
/// # Errors
/// `area: must be in [0, 4pi r^2]`, `r: must be > 0`, a non-finite result.
///
/// ```
/// // The whole sphere: 4πr² / r² = 4π whatever r.
/// let r = 7.5;
/// let w = steradian::solid_angle::from_area_on_sphere(4.0 * std::f64::consts::PI * r * r, r).unwrap();
/// assert!((w - 4.0 * std::f64::consts::PI).abs() < 1e-14);
/// ```
pub fn from_area_on_sphere(area: f64, r: f64) -> Result<f64> {
    crate::error::finite("area", area)?;
    crate::error::finite("r", r)?;
    if !(r > 0.0) {
        return Err(Error::invalid("r", format!("must be > 0 (got {r})")));
    }
    let omega = area / (r * r);
    if !(area >= 0.0 && omega <= 4.0 * std::f64::consts::PI * (1.0 + 1e-15)) {
        return Err(Error::invalid(
            "area",
            format!("must be in [0, 4pi r^2] (got {area})"),
        ));
    }
    crate::error::finite_result("omega", omega)
}

fn check_omega_radius(omega: f64, r: f64) -> Result<()> {
    crate::error::finite("omega", omega)?;
    crate::error::finite("r", r)?;
    if !(0.0..=4.0 * std::f64::consts::PI).contains(&omega) {
        return Err(Error::invalid(
            "omega",
            format!("must be in [0, 4pi] (got {omega})"),
        ));
    }
    if !(r > 0.0) {
        return Err(Error::invalid("r", format!("must be > 0 (got {r})")));
    }
    Ok(())
}
