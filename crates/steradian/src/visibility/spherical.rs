//! Convex spherical polygons as planar convex polygons seen from P: clipping by planes
//! through P (Sutherland–Hodgman on directions) and their exact integrals (solid angle,
//! Lambert's projected solid angle, Arvo's second moment, the part inside a cap).
//!
//! A piece is a list of vertices v₀ … v_{k−1} *relative to P* (any lengths: only their
//! directions matter), in the order that puts the interior on the positive side of every
//! edge plane vᵢ × vᵢ₊₁ (counter-clockwise seen from P looking out). Cutting a planar
//! convex polygon by a plane through P keeps it planar and convex, so every piece of a
//! shape stays in that shape's own plane; its edges are chords whose directions sweep
//! exactly the great-circle arcs between the vertex directions.
use crate::math::Portable as _;
use glam::DVec3;

/// A convex spherical polygon (see the module docs), at least three vertices.
pub(crate) type Piece = Vec<DVec3>;

/// Heights within this many ulps of the vertex length count as on the plane when
/// deciding whether a piece lies wholly on one side (no sliver pieces from rounding).
const SIDE_TOLERANCE: f64 = 8.0 * f64::EPSILON;

/// The piece oriented as the module requires (reversed if its area vector points back
/// toward P); `None` for fewer than three vertices or a polygon seen edge-on.
pub(crate) fn oriented(mut v: Vec<DVec3>) -> Option<Piece> {
    if v.len() < 3 {
        return None;
    }
    let k = v.len();
    let area2: DVec3 = (0..k).map(|i| v[i].cross(v[(i + 1) % k] - v[i])).sum();
    let s = area2.dot(v[0]);
    if s == 0.0 || !s.is_finite() {
        return None;
    }
    if s < 0.0 {
        v.reverse();
    }
    Some(v)
}

/// Where a piece lies with respect to the half-space m·d ≥ 0.
pub(crate) enum Side {
    /// Wholly in m·d ≥ 0 (to rounding).
    Inside,
    /// Wholly in m·d ≤ 0 (to rounding).
    Outside,
    /// Cut by the plane.
    Straddles,
}

/// Which side of the plane m·d = 0 through P the piece lies on.
pub(crate) fn side(piece: &[DVec3], m: DVec3) -> Side {
    let ml = m.length();
    let (mut above, mut below) = (false, false);
    for v in piece {
        let h = m.dot(*v);
        let tol = SIDE_TOLERANCE * ml * v.length();
        if h > tol {
            above = true;
        } else if h < -tol {
            below = true;
        }
    }
    match (above, below) {
        (true, true) => Side::Straddles,
        (_, false) => Side::Inside,
        (false, true) => Side::Outside,
    }
}

/// The part of a piece in the closed half-space m·d ≥ 0 (Sutherland–Hodgman against one
/// plane through P). The crossing on an edge vᵢ → vⱼ with heights hᵢ > 0 > hⱼ is
/// vᵢ + t(vⱼ − vᵢ), t = hᵢ/(hᵢ − hⱼ) (no cancellation: opposite signs), interpolated from the
/// nearer end. `None` when less than a triangle is left.
pub(crate) fn clip(piece: &[DVec3], m: DVec3) -> Option<Piece> {
    let k = piece.len();
    let mut out = Vec::with_capacity(k + 1);
    let mut vi = piece[k - 1];
    let mut hi = m.dot(vi);
    for &vj in piece {
        let hj = m.dot(vj);
        if (hi >= 0.0) != (hj >= 0.0) {
            let den = hi - hj;
            let t = hi / den;
            let e = vj - vi;
            let x = if t <= 0.5 {
                vi + t * e
            } else {
                vj - (-hj / den) * e
            };
            out.push(x);
        }
        if hj >= 0.0 {
            out.push(vj);
        }
        vi = vj;
        hi = hj;
    }
    // Drop exact repeats (a vertex on the plane and its crossing).
    out.dedup();
    if out.len() > 1 && out[0] == out[out.len() - 1] {
        out.pop();
    }
    (out.len() >= 3).then_some(out)
}

/// One edge of a piece: from `a` along the chord to the next vertex b, with the edge plane's unit
/// normal ν (interior side) and the arc length Γ = atan2(|a×b|, a·b).
struct Edge {
    a: DVec3,
    nu: DVec3,
    gamma: f64,
}

fn edges(piece: &[DVec3]) -> impl Iterator<Item = Edge> + '_ {
    let k = piece.len();
    (0..k).filter_map(move |i| {
        let (a, b) = (piece[i], piece[(i + 1) % k]);
        let c = a.cross(b - a);
        let len = c.length();
        (len > 0.0).then(|| Edge {
            a,
            nu: c / len,
            gamma: len.atan2_p(a.dot(b)),
        })
    })
}

/// Projected solid angle ∫ n·ω dω over the piece (Lambert 1760):
/// ½ Σᵢ Γᵢ n·νᵢ, νᵢ = unit(vᵢ × (vᵢ₊₁ − vᵢ)), Γᵢ = atan2(|vᵢ × vᵢ₊₁|, vᵢ·vᵢ₊₁). The piece
/// must lie above the horizon n·ω ≥ 0 for this to be its irradiance factor.
pub(crate) fn projected(piece: &[DVec3], n: DVec3) -> f64 {
    0.5 * edges(piece).map(|e| e.gamma * n.dot(e.nu)).sum::<f64>()
}

/// Solid angle of the piece: a fan of Van Oosterom–Strackee triangles (v₀, vₖ, vₖ₊₁),
/// tan(Ωₖ/2) = a·((b−a)×(c−a)) / (|a||b||c| + (a·b)|c| + (a·c)|b| + (b·c)|a|), with atan2.
pub(crate) fn solid_angle(piece: &[DVec3]) -> f64 {
    let a = piece[0];
    let la = a.length();
    let mut total = 0.0;
    for k in 1..piece.len() - 1 {
        let (b, c) = (piece[k], piece[k + 1]);
        let num = a.dot((b - a).cross(c - a));
        let (lb, lc) = (b.length(), c.length());
        let den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
        total += 2.0 * num.atan2_p(den);
    }
    total.abs()
}

/// The second moment ∫ (n·ω)² dω over the piece (Arvo 1995): with the divergence theorem
/// on the sphere, ∫_A (n·ω)² dω = Ω/3 + (1/3) Σᵢ (n·νᵢ) ∫_{arc i} n·ω ds, and along the arc
/// ω(s) = cos s âᵢ + sin s bᵢ (bᵢ = νᵢ × âᵢ), ∫₀^Γ n·ω ds = (n·âᵢ) sin Γ + (n·bᵢ)·2 sin²(Γ/2).
pub(crate) fn second_moment(piece: &[DVec3], n: DVec3) -> f64 {
    let omega = solid_angle(piece);
    let sum: f64 = edges(piece)
        .map(|e| {
            let a = e.a.normalize();
            let b = e.nu.cross(a);
            let (s, c) = (0.5 * e.gamma).sin_cos_p();
            let arc = n.dot(a) * (2.0 * s * c) + n.dot(b) * (2.0 * s * s);
            n.dot(e.nu) * arc
        })
        .sum();
    ((omega + sum) / 3.0).max(0.0)
}

/// ∫ n·ω dω over the part of the piece inside the cap {ω : n·ω ≥ cos α} about the unit
/// normal n (0 < α ≤ π/2), by Stokes: E⊥ = ½ ∮ n·(ω × dω) along the boundary of the
/// intersection, which is made of sub-arcs of the piece's edges inside the cap (½ Δs n·ν
/// each) and arcs of the cap's circle between an exit and the next entry (½ sin²α Δφ,
/// φ the azimuth about n). The crossings of an edge ω(s) = cos s â + sin s b with the
/// circle solve n·â cos s + n·b sin s = cos α in closed form.
pub(crate) fn projected_in_cap(piece: &[DVec3], n: DVec3, cos_a: f64, sin_a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let (e1, e2) = crate::math::orthonormal_basis(n);
    let mut sum = 0.0;
    // Crossing events along the boundary, in order: (is_entry, direction).
    let mut events: Vec<(bool, DVec3)> = Vec::new();
    let mut any_inside_vertex = false;
    let mut all_edges = 0;
    for e in edges(piece) {
        all_edges += 1;
        let a = e.a.normalize();
        let b = e.nu.cross(a);
        let (pa, pb) = (n.dot(a), n.dot(b));
        if pa >= cos_a {
            any_inside_vertex = true;
        }
        let r = pa.hypot_p(pb);
        if r <= cos_a {
            continue;
        }
        let s0 = pb.atan2_p(pa);
        let delta = crate::math::safe_sqrt((r - cos_a) * (r + cos_a)).atan2_p(cos_a);
        for k in [-1.0, 0.0, 1.0] {
            let lo = s0 - delta + k * TAU;
            let hi = s0 + delta + k * TAU;
            let (s1, s2) = (lo.max(0.0), hi.min(e.gamma));
            if s2 <= s1 {
                continue;
            }
            sum += 0.5 * (s2 - s1) * n.dot(e.nu);
            let at = |s: f64| {
                let (sn, cs) = s.sin_cos_p();
                cs * a + sn * b
            };
            if s1 > 0.0 {
                events.push((true, at(s1)));
            }
            if s2 < e.gamma {
                events.push((false, at(s2)));
            }
        }
    }
    if all_edges == 0 {
        return 0.0;
    }
    if events.is_empty() {
        if any_inside_vertex {
            return projected(piece, n);
        }
        // The whole cap inside the piece, or disjoint from it.
        let inside = edges(piece).all(|e| e.nu.dot(n) >= 0.0);
        return if inside { PI * sin_a * sin_a } else { 0.0 };
    }
    // Pair each exit with the next entry (cyclically) by a cap arc going round n.
    let k = events.len();
    let start = events.iter().position(|e| !e.0).unwrap_or(0);
    for j in 0..k {
        let (entry, x) = events[(start + j) % k];
        if entry {
            continue;
        }
        // The next entry after this exit.
        if let Some(&(_, y)) = (1..=k)
            .map(|d| &events[(start + j + d) % k])
            .find(|ev| ev.0)
        {
            let phi = |w: DVec3| e2.dot(w).atan2_p(e1.dot(w));
            let mut dphi = phi(y) - phi(x);
            if dphi < 0.0 {
                dphi += TAU;
            }
            sum += 0.5 * sin_a * sin_a * dphi;
        }
    }
    sum.max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn square(h: f64, s: f64) -> Piece {
        oriented(vec![
            DVec3::new(-s, -s, h),
            DVec3::new(s, -s, h),
            DVec3::new(s, s, h),
            DVec3::new(-s, s, h),
        ])
        .unwrap_or_default()
    }

    #[test]
    fn unit_square_matches_the_corner_factor_formula() {
        // Howell's corner factor ×4, written here: A = B = 0.5 at c = 1.
        let a = 0.5_f64;
        let q = (1.0 + a * a).sqrt();
        let f = 2.0 * (a / q * (a / q).atan_p()) / (2.0 * PI);
        let want = 4.0 * PI * f;
        let got = projected(&square(1.0, 0.5), DVec3::Z);
        assert!((got - want).abs() < 1e-15, "{got} vs {want}");
    }

    #[test]
    fn clipping_splits_into_parts_that_add_up() {
        let p = square(1.0, 0.7);
        let m = DVec3::new(1.0, 0.3, -0.2);
        let (a, b) = (clip(&p, m).unwrap(), clip(&p, -m).unwrap());
        for f in [
            |q: &[DVec3]| projected(q, DVec3::Z),
            solid_angle,
            |q: &[DVec3]| second_moment(q, DVec3::Z),
        ] {
            let (whole, parts) = (f(&p), f(&a) + f(&b));
            assert!((whole - parts).abs() < 1e-15, "{whole} vs {parts}");
        }
    }

    #[test]
    fn second_moment_of_a_cap_like_square_against_a_grid() {
        // ∫ cos²θ dω over the square z = 1, |x|,|y| ≤ 0.5: dω = dA/r³, cosθ = 1/r; two
        // midpoint grids and Richardson's extrapolation (the midpoint error is ∝ h²).
        let grid = |m: i32| {
            let mut sum = 0.0;
            for i in 0..m {
                for j in 0..m {
                    let x = -0.5 + (f64::from(i) + 0.5) / f64::from(m);
                    let y = -0.5 + (f64::from(j) + 0.5) / f64::from(m);
                    let r2 = x * x + y * y + 1.0;
                    sum += 1.0 / (r2 * r2 * r2.sqrt()) / f64::from(m * m);
                }
            }
            sum
        };
        let want = (4.0 * grid(400) - grid(200)) / 3.0;
        let got = second_moment(&square(1.0, 0.5), DVec3::Z);
        assert!((got - want).abs() < 1e-9 * want, "{got} vs {want}");
    }

    #[test]
    fn cap_inside_a_big_square_is_the_whole_cap() {
        let a = 0.3_f64;
        let got = projected_in_cap(&square(1.0, 5.0), DVec3::Z, a.cos_p(), a.sin_p());
        let want = PI * a.sin_p() * a.sin_p();
        assert!((got - want).abs() < 1e-15, "{got} vs {want}");
        let small = square(1.0, 0.01);
        let got = projected_in_cap(&small, DVec3::Z, a.cos_p(), a.sin_p());
        assert!(
            (got - projected(&small, DVec3::Z)).abs() < 1e-18,
            "square inside"
        );
    }
}
