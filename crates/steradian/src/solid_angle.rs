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
use crate::geometry::{Disk, Polygon, Rectangle, Shape, Sphere, Triangle};
use glam::DVec3;
use std::f64::consts::TAU;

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
fn fan_signed(p: DVec3, v: &[DVec3], n: DVec3) -> Result<f64> {
    let k = v.len();
    let h = (p - v[0]).dot(n);
    let foot = p - h * n;
    let strictly_inside = (0..k).all(|i| {
        let (a, b) = (v[i], v[(i + 1) % k]);
        (b - a).cross(foot - a).dot(n) > 0.0
    });
    if strictly_inside && h.is_finite() {
        if h == 0.0 {
            return Err(on_shape());
        }
        // In-plane vectors from the foot, with any out-of-plane rounding removed.
        let x: Vec<DVec3> = v
            .iter()
            .map(|&vi| {
                let d = vi - foot;
                d - d.dot(n) * n
            })
            .collect();
        let sum: f64 = (0..k).map(|i| foot_piece(x[i], x[(i + 1) % k], h, n)).sum();
        return finite_result("solid angle", -h.signum() * sum.min(TAU));
    }
    let (mut sum, mut signed) = (0.0, 0.0);
    for i in 1..k - 1 {
        let w = vos_piece(p, v[0], v[i], v[i + 1])?;
        sum += w.abs();
        signed += w;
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
    fan_signed(p, poly.vertices(), poly.normal())
}

/// Unsigned solid angle of a planar convex polygon, in [0, 2π).
///
/// # Errors
/// `point: must be finite`; `point: on the shape`.
pub fn polygon(p: DVec3, poly: &Polygon) -> Result<f64> {
    polygon_signed(p, poly).map(f64::abs)
}

/// Signed solid angle of a rectangle (as the polygon of its four vertices, see
/// [`polygon_signed`]), in (−2π, 2π) steradians; positive when P is on the back side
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
    fan_signed(p, &r.vertices(), r.normal())
}

/// Unsigned solid angle of a rectangle, in [0, 2π).
///
/// # Errors
/// `point: must be finite`; `point: on the shape`.
pub fn rectangle(p: DVec3, r: &Rectangle) -> Result<f64> {
    rectangle_signed(p, r).map(f64::abs)
}

/// Distance from the disk centre, in radii, beyond which [`disk_signed`] sums the
/// exterior Legendre series instead of the elliptic form.
pub const DISK_SERIES_DISTANCE: f64 = 3.0;

/// Length of `v` without overflow or underflow.
fn robust_length(v: DVec3) -> f64 {
    let m = v.abs().max_element();
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * (v / m).length()
}

/// Ω on the front side of a unit disk (R = 1), P at height `l` > 0 over a point at
/// distance `r0` from the centre: Paxton's (1959) Heuman-Lambda form,
/// Ω = πΛ₀(ξ, k) − (2L/Rmax)K(m) for r₀ ≥ 1 and 2π − πΛ₀(ξ, k) − (2L/Rmax)K(m) for
/// r₀ < 1, with ξ = atan(L/|1 − r₀|), Rmax² = L² + (r₀+1)², m = k² = 4r₀/Rmax² and
/// 1 − m = (L² + (1−r₀)²)/Rmax² formed without cancellation. Heuman's Lambda is
/// Λ₀(ξ, k) = (2/π)[E(m)F(ξ|1−m) − K(m)(F(ξ|1−m) − E(ξ|1−m))], all through Carlson's
/// integrals: K = RF(0, 1−m, 1), E = 2RG(0, 1−m, 1), F(ξ|1−m) = s RF(c², c² + m s², 1)
/// and F − E = ((1−m)/3) s³ RD(c², c² + m s², 1), where s = L/ρ, c = |1 − r₀|/ρ,
/// ρ = √(L² + (1 − r₀)²) come from the geometry without trigonometry. `r0_minus_1`
/// is r₀ − 1 formed without cancellation by the caller.
///
/// This form is smooth across the rim (Λ₀(π/2, k) = 1 gives Ω = π − (2L/Rmax)K at
/// r₀ = 1) and keeps full accuracy near the rim at low height, where the equivalent
/// Π(n|m) form depends on the difference of two nearly equal Carlson arguments.
fn disk_front_elliptic(l: f64, r0: f64, r0_minus_1: f64) -> Result<f64> {
    if r0 == 0.0 {
        // On the axis: Ω = 2π(1 − L/s) = 2π/(s(s + L)), s = √(L² + 1).
        let s = (l * l + 1.0).sqrt();
        return Ok(TAU / (s * (s + l)));
    }
    let elliptic = |e: &str| Error::invalid("disk", format!("elliptic integral failed: {e}"));
    let rmax2 = l * l + (r0 + 1.0) * (r0 + 1.0);
    let rmax = rmax2.sqrt();
    let kc2 = (l * l + r0_minus_1 * r0_minus_1) / rmax2;
    let m = 4.0 * r0 / rmax2;
    // When 1 − m underflows (L and |1 − r₀| below 1e−154) K is infinite but every term
    // it enters, (2L/Rmax)K and K(F − E) ∝ (1 − m)K, is below 1e−150 of Ω: drop them.
    let k = if kc2 < f64::MIN_POSITIVE {
        0.0
    } else {
        ellip::elliprf(0.0, kc2, 1.0).map_err(elliptic)?
    };
    let e = 2.0 * ellip::elliprg(0.0, kc2, 1.0).map_err(elliptic)?;
    let rho = l.hypot_p(r0_minus_1);
    let (s, c) = (l / rho, r0_minus_1.abs() / rho);
    let (c2, s2) = (c * c, s * s);
    let y = c2 + m * s2;
    let f = s * ellip::elliprf(c2, y, 1.0).map_err(elliptic)?;
    let f_minus_e = (kc2 / 3.0) * s2 * s * ellip::elliprd(c2, y, 1.0).map_err(elliptic)?;
    // π Λ₀(ξ, k)
    let pi_lambda = 2.0 * (e * f - k * f_minus_e);
    let pref = 2.0 * l / rmax;
    Ok(if r0 < 1.0 {
        TAU - pi_lambda - pref * k
    } else {
        pi_lambda - pref * k
    })
}

/// Signed Ω/(2π) of a unit disk from a point at distance `dist` ≥ 3 from its centre,
/// with cos θ = `x` (θ from the normal): the exterior expansion
/// Ω/(2π) = Σₙ₌₁^∞ (−1)ⁿ⁺¹ cₙ (1/d)²ⁿ P₂ₙ₋₁(x), cₙ = C(2n, n)/4ⁿ
/// (the on-axis series of 1 − z/√(z² + 1), continued off the axis by Legendre
/// polynomials; this is positive on the front side).
///
/// Convergence: with q = 1/d² ≤ 1/9, |Pₗ(x)| ≤ |x|·l(l+1)/2 gives
/// |term n| ≤ cₙ qⁿ |x| n(2n−1), while |Ω/(2π)| ≥ (q|x|/2)(1 − Σₙ≥₂ 2cₙ qⁿ⁻¹ n(2n−1))
/// ≥ 0.36·q|x|/2. The loop stops when cₙ qⁿ⁻¹ n(2n−1) < 1e−18, after which the tail
/// (ratio ≤ q·(2n+1)(n+1)/((2n−1)n) < 1/2) is below 2e−18·q|x|: a relative truncation
/// error below 1.2e−17 for every x.
fn disk_series(dist: f64, x: f64) -> f64 {
    let q = (1.0 / dist) * (1.0 / dist);
    // P_{l-1}, P_l with l odd; start at l = 1.
    let (mut pm, mut pl) = (1.0, x);
    let mut l = 1.0_f64;
    let mut c = 0.5; // c_1
    let mut qn = q;
    let mut sum = 0.0;
    let mut sign = 1.0;
    for n in 1..200u32 {
        sum += sign * c * qn * pl;
        let nf = f64::from(n);
        if n >= 2 && c * (qn / q) * nf * (2.0 * nf - 1.0) < 1e-18 {
            break;
        }
        // Two Legendre steps: l → l+1 → l+2.
        let p_next = ((2.0 * l + 1.0) * x * pl - l * pm) / (l + 1.0);
        let p_next2 = ((2.0 * l + 3.0) * x * p_next - (l + 1.0) * pl) / (l + 2.0);
        pm = p_next;
        pl = p_next2;
        l += 2.0;
        c *= (2.0 * nf + 1.0) / (2.0 * nf + 2.0);
        qn *= q;
        sign = -sign;
    }
    sum
}

/// Signed solid angle of a disk of radius R, at any position and orientation, in
/// (−2π, 2π) steradians; positive when P is on the back side of `normal`.
///
/// With L = |height of P over the disk plane|, r₀ = distance of the foot of the
/// perpendicular from the centre and d = |P − centre| (all in units of R):
/// * d < 3: Paxton (1959) / Tryka (1999) with complete elliptic integrals,
///   Ω = 2π[r₀<R] − (2L/Rmax)[K(m) − ((r₀−R)/(r₀+R))Π(n|m)] (and at the rim r₀ = R
///   Ω = π − (2L/Rmax)K(m)), evaluated in Paxton's equivalent Heuman-Lambda form
///   Ω = 2π[r₀<R] ∓ πΛ₀(ξ, k) − (2L/Rmax)K(m), ξ = atan(L/|R − r₀|) (− inside, + outside),
///   which is smooth across the rim, through Carlson's RF, RD, RG (the `ellip`
///   crate); on the axis 2πR²/(s(s+L)), s = √(L² + R²). Here Rmax² = L² + (r₀+R)²,
///   m = 4r₀R/Rmax².
/// * d ≥ 3: the exterior series Ω = 2π Σₙ (−1)ⁿ⁺¹ C(2n,n)/4ⁿ (R/d)²ⁿ P₂ₙ₋₁(cos θ)
///   (θ between the normal and P − centre), whose terms do not cancel: the elliptic
///   form subtracts O(1) numbers to get a small Ω far away, the series keeps full
///   relative accuracy (a proven truncation error below 2e−17 relative).
///
/// ```
/// use steradian::{geometry::Disk, solid_angle, DVec3};
/// // On axis at distance L: 2π(1 − L/√(L² + R²)).
/// let d = Disk::new(DVec3::ZERO, DVec3::Z, 1.0).unwrap();
/// let w = solid_angle::disk_signed(DVec3::new(0.0, 0.0, 1.0), &d).unwrap();
/// let exact = 2.0 * std::f64::consts::PI * (1.0 - 1.0 / 2f64.sqrt());
/// assert!((w + exact).abs() < 1e-15); // P on the front side: negative
/// ```
///
/// # Errors
/// `point: must be finite`; `point: on the shape` when P lies on the disk (in its
/// plane, at most R from the centre).
pub fn disk_signed(p: DVec3, d: &Disk) -> Result<f64> {
    finite_vec("point", p)?;
    let n = d.normal();
    let u = (p - d.center()) / d.radius();
    if !u.is_finite() {
        // P is more than ~1e308 radii away: Ω underflows to 0.
        return Ok(0.0);
    }
    let dist = robust_length(u);
    if !dist.is_finite() {
        return Ok(0.0);
    }
    let h = u.dot(n);
    if h == 0.0 {
        // In the plane of the disk.
        let r0 = robust_length(u);
        return if r0 > 1.0 { Ok(0.0) } else { Err(on_shape()) };
    }
    let front = if dist >= DISK_SERIES_DISTANCE {
        TAU * disk_series(dist, h / dist)
    } else {
        // r₀ − 1 = (|ρ|² − 1)/(r₀ + 1) with |ρ|² − 1 summed by fused multiply–adds, so
        // that the distance to the rim keeps its digits near the rim (exact when the
        // in-plane offset ρ = u×n is exact, e.g. for an axis-aligned disk).
        let rho = u.cross(n);
        let r0 = rho.length();
        let r0_sq_minus_1 = rho
            .x
            .mul_add(rho.x, rho.y.mul_add(rho.y, rho.z.mul_add(rho.z, -1.0)));
        let r0_minus_1 = r0_sq_minus_1 / (r0 + 1.0);
        h.signum() * disk_front_elliptic(h.abs(), r0, r0_minus_1)?
    };
    finite_result("solid angle", -front)
}

/// Unsigned solid angle of a disk, in [0, 2π) (see [`disk_signed`]).
///
/// # Errors
/// `point: must be finite`; `point: on the shape`.
pub fn disk(p: DVec3, d: &Disk) -> Result<f64> {
    disk_signed(p, d).map(f64::abs)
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
/// `point: must be finite`; `point: inside the sphere` when d ≤ R (on the surface
/// included).
pub fn sphere(p: DVec3, s: &Sphere) -> Result<f64> {
    finite_vec("point", p)?;
    let u = (p - s.center()) / s.radius();
    if !u.is_finite() {
        return Ok(0.0);
    }
    let t = robust_length(u);
    if t <= 1.0 {
        return Err(Error::invalid("point", "inside the sphere"));
    }
    let root = ((t - 1.0) * (t + 1.0)).sqrt();
    finite_result("solid angle", TAU / (t * (t + root)))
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
