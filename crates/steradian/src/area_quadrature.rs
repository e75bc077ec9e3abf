//! Gauss quadrature of the projected solid angle E⊥ = ∫ max(0, cosθᵢ) |cosθₒ| / r² dA of a
//! planar convex polygon, for the shapes where Lambert's edge sum cancels (small, far or
//! grazing polygons, whose edge terms are many orders of magnitude larger than their sum).
//!
//! The polygon is given as one vertex relative to P and the other vertices as offsets
//! from it (so that edges stay exact for a tiny far shape), clipped to the receiver's
//! upper half-space, fanned into triangles, and each triangle is subdivided until its
//! diameter is at most 1/5 of its distance from P. On such a triangle the integrand
//! (n·v)|m·v|/|v|⁴ is analytic with its nearest complex singularity (|v|² = 0) at least
//! 4 diameters away, and the collapsed (Duffy) 10 × 10 Gauss–Legendre rule has a
//! truncation error below 1e-20 relative (Bernstein-ellipse bound ρ⁻²⁰, ρ ≥ 8 + √65).
//! Every term is positive, so the sum keeps full relative accuracy: what is left is the
//! rounding of the input itself.
use crate::estimate::quadrature::gauss_legendre;
use glam::DVec3;
use std::sync::OnceLock;

/// Gauss–Legendre points per direction on each triangle.
const ORDER: usize = 10;
/// The most triangles the subdivision may visit before giving up.
const BUDGET: usize = 20_000;

/// Nodes and weights of the Gauss–Legendre rule on [0, 1].
fn rule() -> &'static (Vec<f64>, Vec<f64>) {
    static RULE: OnceLock<(Vec<f64>, Vec<f64>)> = OnceLock::new();
    RULE.get_or_init(|| {
        let (x, w) = gauss_legendre(ORDER);
        (
            x.iter().map(|x| 0.5 * (x + 1.0)).collect(),
            w.iter().map(|w| 0.5 * w).collect(),
        )
    })
}

/// The polygon (offsets `w` from the vertex `v0`, all relative to P) clipped to
/// n·(v0 + w) ≥ 0, as offsets from `v0`.
fn clip(v0: DVec3, w: &[DVec3], n: DVec3) -> Vec<DVec3> {
    let h0 = n.dot(v0);
    let height = |x: DVec3| h0 + n.dot(x);
    let mut out = Vec::with_capacity(w.len() + 2);
    for i in 0..w.len() {
        let (a, b) = (w[i], w[(i + 1) % w.len()]);
        let (ha, hb) = (height(a), height(b));
        if ha >= 0.0 {
            out.push(a);
        }
        if (ha >= 0.0) != (hb >= 0.0) {
            let den = ha - hb;
            let (t, s) = (ha / den, -hb / den);
            out.push(if t <= 0.5 {
                a + t * (b - a)
            } else {
                b - s * (b - a)
            });
        }
    }
    out
}

/// E⊥ = ∫ max(0, n·v) |m·v| / |v|⁴ dA over the convex polygon with vertices v0 + wᵢ
/// relative to the receiver point (w₀ = 0), receiver unit normal `n`, polygon unit
/// normal `m`. Lengths should be of order 1 (the caller rescales). `None` when the
/// subdivision would need more than 20 000 triangles (P within a tiny fraction of the
/// polygon's size from it, where the edge sum is accurate instead).
pub(crate) fn projected_solid_angle(v0: DVec3, w: &[DVec3], n: DVec3, m: DVec3) -> Option<f64> {
    let clipped = clip(v0, w, n);
    if clipped.len() < 3 {
        return Some(0.0);
    }
    let (x, wt) = rule();
    let h0 = n.dot(v0);
    let l0 = m.dot(v0);
    let f = |eta: DVec3| {
        let v = v0 + eta;
        let nv = (h0 + n.dot(eta)).max(0.0);
        let mv = (l0 + m.dot(eta)).abs();
        let r2 = v.length_squared();
        nv * mv / (r2 * r2)
    };
    let mut stack: Vec<[DVec3; 3]> = (1..clipped.len() - 1)
        .map(|k| [clipped[0], clipped[k], clipped[k + 1]])
        .collect();
    let mut visited = 0;
    let mut total = 0.0;
    while let Some([a, b, c]) = stack.pop() {
        visited += 1;
        if visited > BUDGET {
            return None;
        }
        let diam = (b - a).length().max((c - b).length()).max((a - c).length());
        let dist = (v0 + a)
            .length()
            .min((v0 + b).length())
            .min((v0 + c).length());
        if !(diam.is_finite() && dist.is_finite()) {
            return None;
        }
        if 5.0 * diam > dist - diam {
            let (ab, bc, ca) = (0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a));
            stack.extend([[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
            continue;
        }
        // Duffy: x = a + s(b − a) + s t (c − b), dA = s |(b − a)×(c − b)| ds dt.
        let (e1, e2) = (b - a, c - b);
        let jac = e1.cross(e2).length();
        let mut sum = 0.0;
        for (s, ws) in x.iter().zip(wt) {
            let mut inner = 0.0;
            for (t, wt) in x.iter().zip(wt) {
                inner += wt * f(a + *s * e1 + (*s * *t) * e2);
            }
            sum += ws * s * inner;
        }
        total += jac * sum;
    }
    Some(total)
}

/// E⊥ = ∫ (n·v)|m·v| / |v|⁴ dA over a disk of radius `rr` with centre `dv` relative to
/// P and unit normal `m`, wholly above the horizon (n·v ≥ 0 over it), by the polar
/// product rule: Gauss–Legendre in the radius (10 points) × the trapezoid rule in the
/// angle (24 points, exponentially convergent for the periodic analytic integrand).
/// `None` unless the disk's diameter is at most 1/5 of its distance from P, where the
/// truncation error is below 1e-20 relative.
pub(crate) fn disk_projected_solid_angle(dv: DVec3, m: DVec3, rr: f64, n: DVec3) -> Option<f64> {
    let dist = dv.length() - rr;
    if !(10.0 * rr <= dist) {
        return None;
    }
    let (u, w) = crate::math::orthonormal_basis(m);
    let (x, wt) = rule();
    let steps = 24;
    let mut total = 0.0;
    for k in 0..steps {
        let phi = std::f64::consts::TAU * (f64::from(k) + 0.5) / f64::from(steps);
        let (s, c) = crate::math::Portable::sin_cos_p(phi);
        let dir = u * c + w * s;
        for (t, wr) in x.iter().zip(wt) {
            let r = rr * t;
            let eta = r * dir;
            let v = dv + eta;
            let nv = (n.dot(dv) + n.dot(eta)).max(0.0);
            let mv = m.dot(dv).abs();
            let r2 = v.length_squared();
            total += wr * r * nv * mv / (r2 * r2);
        }
    }
    Some(total * rr * std::f64::consts::TAU / f64::from(steps))
}
