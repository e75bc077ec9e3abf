//! Irradiance from polygons and rectangles: Lambert's formula summed without
//! cancellation, the horizon clip (a part of [`crate::radiometry`]).
use crate::math::Portable as _;

use super::*;

/// A power of two k with k·s in [2⁻⁵⁰, 2⁵⁰] for a positive finite scale s (1 when s is
/// already moderate), so that products of coordinates neither overflow nor underflow.
/// Multiplying by a power of two is exact.
pub(super) fn exact_rescale(s: f64) -> f64 {
    if (1e-100..=1e100).contains(&s) {
        1.0
    } else {
        let e = s.log2_p().round().clamp(-1000.0, 1000.0) as i32;
        // 2^(-e) in two halves, each a normal number.
        let half = -e / 2;
        2.0_f64.powi(half) * 2.0_f64.powi(-e - half)
    }
}

/// atan2(y, x) for y ≥ 0 (an angle in [0, π]) through one `atan` of a ratio of at most
/// 1 in magnitude: as accurate as atan2 and faster (the octant is chosen by comparison).
#[inline]
pub(super) fn angle_from(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, PI};
    if x >= y {
        (y / x).atan_p()
    } else if x > -y {
        FRAC_PI_2 - (x / y).atan_p()
    } else {
        PI + (y / x).atan_p()
    }
}

/// Running Lambert sum Σ Γᵢ n·unit(vᵢ × vᵢ₊₁) over the edges of a (clipped) polygon,
/// together with the area vector C = Σ vᵢ × vᵢ₊₁ (twice the area vector of the polygon
/// seen from P) and one vertex, for the side test.
struct LambertSum {
    n: DVec3,
    sum: f64,
    /// Σ |termᵢ|: the sum has lost about log₂(magnitude / |sum|) bits to cancellation.
    magnitude: f64,
    area2: DVec3,
    first: Option<DVec3>,
}

impl LambertSum {
    fn new(n: DVec3) -> Self {
        Self {
            n,
            sum: 0.0,
            magnitude: 0.0,
            area2: DVec3::ZERO,
            first: None,
        }
    }

    /// One edge from `v` (relative to P) along `e` to `v_next` = v + e.
    #[inline]
    fn edge(&mut self, v: DVec3, e: DVec3, v_next: DVec3) {
        let c = v.cross(e);
        self.area2 += c;
        if self.first.is_none() {
            self.first = Some(v);
        }
        let len = c.length();
        if len > 0.0 {
            let gamma = angle_from(len, v.dot(v_next));
            let term = gamma * self.n.dot(c) / len;
            self.sum += term;
            self.magnitude += term.abs();
        }
    }

    /// The signed height of P's side: negative when P is on the front (right-hand normal)
    /// side of the polygon, positive on the back, 0 in its plane (or when nothing is
    /// left after clipping).
    fn side(&self) -> f64 {
        self.first.map_or(0.0, |v| v.dot(self.area2))
    }
}

/// Streams the polygon with vertices `origin + offsets[i]` (absolute coordinates, the
/// first offset usually 0) clipped to the half-space n·(x − P) ≥ 0 into `out`, as edges
/// (vertex relative to P scaled by `k`, edge vector, next vertex). Edge vectors are
/// differences of offsets (`offsetⱼ − offsetᵢ`), never of absolute positions, so that a
/// small far polygon keeps its relative accuracy (a rectangle's offsets are its exact
/// edges).
fn clip_edges(
    p: DVec3,
    n: DVec3,
    origin: DVec3,
    offsets: &[DVec3],
    k: f64,
    mut out: impl FnMut(DVec3, DVec3, DVec3),
) {
    let count = offsets.len();
    let base = (origin - p) * k;
    let mut pending: Option<DVec3> = None; // exit point waiting for its chord
    let mut first_entry: Option<DVec3> = None; // entry point seen before any exit
    let mut wi = offsets[count - 1] * k;
    let mut vi = base + wi;
    let mut hi = n.dot(base) + n.dot(wi);
    for &xj in offsets {
        let wj = xj * k;
        let vj = base + wj;
        let hj = n.dot(base) + n.dot(wj);
        let e = wj - wi;
        if hi >= 0.0 && hj >= 0.0 {
            // An edge ending exactly on the horizon is kept whole; if the next edge goes
            // below, it is an exit at t = 0 there.
            out(vi, e, vj);
        } else if hi >= 0.0 {
            // Exit: hi ≥ 0 > hj.
            let den = hi - hj;
            let t = hi / den;
            let s = -hj / den; // 1 − t
            let x = if t <= 0.5 { vi + t * e } else { vj - s * e };
            if hi > 0.0 {
                out(vi, t * e, x);
            }
            pending = Some(x);
        } else if hj >= 0.0 {
            // Entry: hi < 0 ≤ hj.
            let den = hi - hj;
            let t = hi / den;
            let s = -hj / den;
            let x = if t <= 0.5 { vi + t * e } else { vj - s * e };
            if let Some(a) = pending.take() {
                out(a, x - a, x);
            } else if first_entry.is_none() {
                first_entry = Some(x);
            }
            if hj > 0.0 {
                out(x, s * e, vj);
            }
        }
        vi = vj;
        hi = hj;
        wi = wj;
    }
    if let (Some(a), Some(b)) = (pending, first_entry) {
        out(a, b - a, b);
    }
}

/// The polygon `vertices` clipped to the receiver's upper half-space n·(x − P) ≥ 0
/// (Sutherland–Hodgman against one plane), in absolute coordinates and in order.
///
/// Intersection points are x = vᵢ + t(vⱼ − vᵢ) with t = hᵢ/(hᵢ − hⱼ), where hᵢ, hⱼ are the
/// heights above the tangent plane of opposite signs (the denominator never cancels),
/// interpolated from the nearer end. In exact arithmetic a convex n-gon crosses the
/// plane at most twice and gives at most n + 1 vertices; in floating point the heights
/// of vertices within rounding of the horizon may alternate in sign, and the result
/// then has up to 2n vertices (each input vertex kept, plus one crossing per edge; the
/// extra vertices lie on the horizon to rounding and add nothing to the integrals). An
/// empty vector means the polygon lies wholly below the horizon. Vertices exactly on
/// the horizon count as above.
///
/// ```
/// use steradian::{geometry::Receiver, radiometry::clip_to_horizon, DVec3};
/// let r = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
/// let quad = [
///     DVec3::new(1.0, -1.0, -1.0),
///     DVec3::new(1.0, 1.0, -1.0),
///     DVec3::new(1.0, 1.0, 1.0),
///     DVec3::new(1.0, -1.0, 1.0),
/// ];
/// let c = clip_to_horizon(&r, &quad);
/// assert_eq!(c.len(), 4);
/// assert!(c.iter().all(|v| v.z >= 0.0));
/// ```
#[must_use]
pub fn clip_to_horizon(r: &Receiver, vertices: &[DVec3]) -> Vec<DVec3> {
    let mut out = Vec::with_capacity(vertices.len() + 1);
    if vertices.len() < 3 {
        return out;
    }
    let p = r.point();
    let offsets: Vec<DVec3> = vertices.iter().map(|v| *v - vertices[0]).collect();
    clip_edges(p, r.normal(), vertices[0], &offsets, 1.0, |v, _, _| {
        out.push(v + p);
    });
    out
}

/// Irradiance of a uniform Lambertian planar convex polygon (triangles, polygons and
/// rectangles share it), in W m⁻².
///
/// The polygon is clipped to the receiver's half-space n·(x − P) ≥ 0 (see
/// [`clip_to_horizon`]); then Lambert's formula
///
/// E = (L/2) |Σᵢ Γᵢ n·unit(vᵢ × vᵢ₊₁)|,  vᵢ = vertexᵢ − P,  Γᵢ = atan2(|vᵢ × vᵢ₊₁|, vᵢ·vᵢ₊₁)
///
/// is applied to the clipped polygon, with vᵢ × vᵢ₊₁ computed as vᵢ × (vertexᵢ₊₁ − vertexᵢ).
///
/// The edge terms of a small, far or grazing polygon are far larger than their sum
/// (a 1e-8 square at distance 4: terms ~1e-9, sum ~1e-17; a triangle 1e9 away at
/// height 1 over the horizon: terms ~1, sum ~1e-19), and the sum then keeps no digits.
/// When Σ|termᵢ| exceeds 256 |Σ termᵢ| the value is instead the area integral
/// E = L ∫ max(0, cosθᵢ)|cosθₒ|/r² dA by adaptive Gauss quadrature over the clipped
/// polygon (positive terms, truncation below 1e-20 relative), in coordinates relative to
/// vertex 0 so that the edges stay exact.
///
/// * `two_sided = false`: the polygon emits toward its right-hand normal only; E = 0
///   when P is on the back side.
/// * P in the polygon's plane: E = 0 (|cosθₒ| = 0 everywhere).
/// * E ≤ πL always.
///
/// Domain: `vertices` a planar convex polygon in cyclic order (either orientation) and
/// any receiver; coordinates from about 1e-290 to 1e290 are rescaled exactly. Relative
/// accuracy about 1e-13, or the sensitivity of E to the rounding of the input.
///
/// ```
/// use steradian::{geometry::Receiver, radiometry::polygon_irradiance, DVec3};
/// // Unit square centred above the receiver at height 1 (`Scene::unit_square`): E = 0.752274688454107.
/// let r = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
/// let sq = [
///     DVec3::new(-0.5, -0.5, 1.0),
///     DVec3::new(0.5, -0.5, 1.0),
///     DVec3::new(0.5, 0.5, 1.0),
///     DVec3::new(-0.5, 0.5, 1.0),
/// ];
/// let e = polygon_irradiance(&r, &sq, 1.0, true).unwrap();
/// assert!((e - 0.752274688454107).abs() < 1e-14);
/// ```
///
/// # Errors
/// `vertices: need at least 3`, `vertices: must be finite`, `radiance: must be finite`,
/// `radiance: must be >= 0`, and `polygon: result is not finite` for coordinates out of
/// range.
pub fn polygon_irradiance(
    r: &Receiver,
    vertices: &[DVec3],
    radiance: f64,
    two_sided: bool,
) -> Result<f64> {
    if vertices.len() < 3 {
        return Err(Error::invalid(
            "vertices",
            format!("need at least 3 (got {})", vertices.len()),
        ));
    }
    for v in vertices {
        crate::error::finite_vec("vertices", *v)?;
    }
    let offsets: Vec<DVec3> = vertices.iter().map(|v| *v - vertices[0]).collect();
    polygon_irradiance_from(r, vertices[0], &offsets, radiance, two_sided)
}

/// Irradiance of a uniform Lambertian rectangle, in W m⁻²: [`polygon_irradiance`] of its
/// vertices, but with the vertices taken as the corner plus the exact edges e₁, e₁ + e₂,
/// e₂ (never rounded as corner + edge), so that a tiny far rectangle keeps its digits.
///
/// ```
/// use steradian::{geometry::{Receiver, Rectangle}, radiometry::rectangle_irradiance, DVec3};
/// let r = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
/// // A 1e-8 square at (1, 2, 3) facing P: E ≈ A cos²θ / d² = 1e-16 · (9/14) / 14.
/// let q = Rectangle::new(DVec3::new(1.0, 2.0, 3.0), [1e-8 * DVec3::X, 1e-8 * DVec3::Y]).unwrap();
/// let e = rectangle_irradiance(&r, &q, 1.0, true).unwrap();
/// assert!((e / (1e-16 * 9.0 / 196.0) - 1.0).abs() < 1e-7);
/// ```
///
/// # Errors
/// As [`polygon_irradiance`].
pub fn rectangle_irradiance(
    r: &Receiver,
    q: &crate::geometry::Rectangle,
    radiance: f64,
    two_sided: bool,
) -> Result<f64> {
    let [a, b] = q.edges();
    polygon_irradiance_from(
        r,
        q.corner(),
        &[DVec3::ZERO, a, a + b, b],
        radiance,
        two_sided,
    )
}

/// [`polygon_irradiance`] of the polygon with vertices `origin + offsets[i]` (finite).
fn polygon_irradiance_from(
    r: &Receiver,
    origin: DVec3,
    offsets: &[DVec3],
    radiance: f64,
    two_sided: bool,
) -> Result<f64> {
    let radiance = check_radiance(radiance)?;
    let p = r.point();
    let base = origin - p;
    let mut scale = base.abs().max_element();
    for w in offsets {
        scale = scale.max((base + *w).abs().max_element());
    }
    if !scale.is_finite() {
        return Err(Error::invalid("vertices", "coordinates too large"));
    }
    if scale == 0.0 {
        return Ok(0.0);
    }
    let k = exact_rescale(scale);
    let n = r.normal();
    let mut acc = LambertSum::new(n);
    clip_edges(p, n, origin, offsets, k, |v, e, w| acc.edge(v, e, w));
    let side = acc.side();
    let visible = if two_sided { side != 0.0 } else { side < 0.0 };
    if !visible {
        return Ok(0.0);
    }
    let mut e_proj = 0.5 * acc.sum.abs();
    if acc.magnitude > 256.0 * acc.sum.abs() {
        let w: Vec<DVec3> = offsets.iter().map(|w| *w * k).collect();
        // The polygon's normal from its exact edges (Newell's sum about vertex 0).
        let mut area = DVec3::ZERO;
        for i in 1..w.len() - 1 {
            area += (w[i] - w[0]).cross(w[i + 1] - w[0]);
        }
        let m = crate::geometry::try_unit(area);
        if let Some(m) = m
            && let Some(q) = crate::area_quadrature::projected_solid_angle(base * k, &w, n, m)
        {
            e_proj = q;
        }
    }
    let e = (radiance * e_proj).min(std::f64::consts::PI * radiance);
    crate::error::finite_result("polygon", e)
}
