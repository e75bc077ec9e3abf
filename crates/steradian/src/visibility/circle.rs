//! Cones over circles seen from P (disks, and spheres through their silhouette circle):
//! the part of a convex spherical polygon inside such a cone, integrated by Stokes
//! along its boundary: great-circle sub-arcs in closed form; rim arcs in closed form for
//! E⊥ ([`Circle::projected_arc`]) and by adaptive Gauss–Kronrod for Ω and the second
//! moment (elliptic integrals), with an error estimate.
//!
//! The rim is v(t) = c + r(e₁ cos t + e₂ sin t) relative to P, with (e₁ × e₂)·c > 0 so
//! that increasing t runs counter-clockwise seen from P (interior on the left). Along any
//! boundary, with ω = v/|v|: ω × dω = (v × v′)/|v|² dt, and
//! * E⊥ = ½ ∮ n·(ω × dω);
//! * Ω = ∮ w·(ω × dω)/(1 + w·ω) for a unit w whose antipode is not in the region (on a
//!   great-circle arc from x to y this is the signed Van Oosterom–Strackee triangle
//!   (w, x, y)).
mod arc;

use super::spherical::Piece;
use crate::math::{Portable as _, orthonormal_basis, safe_sqrt};
use glam::DVec3;
use std::f64::consts::{PI, TAU};

/// A circle in space seen from P: the cone over the disk it bounds.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Circle {
    c: DVec3,
    m: DVec3,
    e1: DVec3,
    e2: DVec3,
    r: f64,
}

impl Circle {
    /// The circle of centre `c` (relative to P), unit normal `m` and radius `r`.
    pub(crate) fn new(c: DVec3, m: DVec3, r: f64) -> Self {
        let m = if m.dot(c) < 0.0 { -m } else { m };
        let (e1, e2) = orthonormal_basis(m);
        Self { c, m, e1, e2, r }
    }

    /// The silhouette circle of a sphere of centre `c` (relative to P) and radius `rr`:
    /// centre c·cos²β, radius |c| cosβ sinβ, sinβ = rr/|c|.
    pub(crate) fn silhouette(c: DVec3, rr: f64) -> Self {
        let d = c.length();
        let sin_b = rr / d;
        let cos2 = (1.0 - sin_b) * (1.0 + sin_b);
        Self::new(c * cos2, c / d, d * safe_sqrt(cos2) * sin_b)
    }

    /// The rim point v(t) relative to P and its derivative v′(t).
    pub(crate) fn at(&self, t: f64) -> (DVec3, DVec3) {
        let (s, co) = t.sin_cos_p();
        (
            self.c + self.r * (self.e1 * co + self.e2 * s),
            self.r * (self.e2 * co - self.e1 * s),
        )
    }

    /// The rim's radius (0 for a degenerate circle).
    pub(crate) fn radius(&self) -> f64 {
        self.r
    }

    /// The cone's quadric r²(m·d)² − |(m·c) d − (m·d) c|²: positive inside either nappe of
    /// the cone, negative outside, zero on it (homogeneous of degree 2 in d).
    pub(crate) fn quadric(&self, d: DVec3) -> f64 {
        let (md, mc) = (self.m.dot(d), self.m.dot(self.c));
        let x = d * mc - self.c * md;
        (self.r * md) * (self.r * md) - x.length_squared()
    }

    /// Whether the direction d points to the side of the circle's plane that holds it
    /// (the cone's nappe, not its reflection through P).
    pub(crate) fn in_front(&self, d: DVec3) -> bool {
        self.m.dot(d) * self.m.dot(self.c) > 0.0
    }

    /// Whether the direction d lies in the cone (the ray from P along d hits the disk).
    pub(crate) fn contains(&self, d: DVec3) -> bool {
        let md = self.m.dot(d);
        let mc = self.m.dot(self.c);
        if md <= 0.0 {
            return false;
        }
        let x = d * (mc / md) - self.c;
        x.length_squared() <= self.r * self.r
    }

    /// The t-interval (centre, half-width) where A + B cos t + D sin t ≥ 0 for the plane
    /// through P with normal ν: `None` when never, half-width π when always.
    fn half_space(&self, nu: DVec3) -> Option<(f64, f64)> {
        let a = nu.dot(self.c);
        let (b, d) = (self.r * nu.dot(self.e1), self.r * nu.dot(self.e2));
        let rho = b.hypot_p(d);
        if rho <= a.abs() {
            return (a >= 0.0).then_some((0.0, PI));
        }
        let t0 = d.atan2_p(b);
        // cos(t − t0) ≥ −a/ρ.
        let delta = safe_sqrt((rho - a) * (rho + a)).atan2_p(-a);
        Some((t0, delta))
    }

    /// The rim parameters where it crosses the plane through P with normal ν.
    fn crossings(&self, nu: DVec3) -> Vec<f64> {
        match self.half_space(nu) {
            Some((t0, delta)) if delta < PI && delta > 0.0 => vec![t0 - delta, t0 + delta],
            _ => Vec::new(),
        }
    }
}

/// Intervals of [0, 2π) as sorted disjoint (lo, hi) pairs.
fn intersect(a: &[(f64, f64)], centre: f64, half: f64) -> Vec<(f64, f64)> {
    if half >= PI {
        return a.to_vec();
    }
    let lo = (centre - half).rem_euclid(TAU);
    let hi = lo + 2.0 * half;
    let b: Vec<(f64, f64)> = if hi <= TAU {
        vec![(lo, hi)]
    } else {
        vec![(0.0, hi - TAU), (lo, TAU)]
    };
    let mut out = Vec::new();
    for &(x0, x1) in a {
        for &(y0, y1) in &b {
            let (l, h) = (x0.max(y0), x1.min(y1));
            if h > l {
                out.push((l, h));
            }
        }
    }
    out.sort_by(|p, q| p.0.total_cmp(&q.0));
    out
}

/// Gauss–Kronrod 7–15 nodes and weights on [−1, 1] (Kronrod nodes; the Gauss weights
/// belong to the odd-indexed nodes).
const XK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const WK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

fn gk15(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let (h, mid) = (0.5 * (b - a), 0.5 * (a + b));
    let fc = f(mid);
    let (mut k, mut g) = (WK[7] * fc, WG[3] * fc);
    for i in 0..7 {
        let s = f(mid - h * XK[i]) + f(mid + h * XK[i]);
        k += WK[i] * s;
        if i % 2 == 1 {
            g += WG[i / 2] * s;
        }
    }
    (k * h, ((k - g) * h).abs())
}

/// ∫ f over [a, b] by adaptive Gauss–Kronrod (7–15), bisecting until the sum of the
/// |K15 − G7| estimates is below `tol` (absolute) or 2000 panels are used. Returns the
/// value and the error estimate.
pub(crate) fn integrate(f: &impl Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> (f64, f64) {
    let mut panels = vec![(a, b, gk15(f, a, b))];
    for _ in 0..2000 {
        let err: f64 = panels.iter().map(|p| p.2.1).sum();
        if err <= tol {
            break;
        }
        let (i, _) =
            panels.iter().enumerate().fold(
                (0, -1.0),
                |acc, (i, p)| if p.2.1 > acc.1 { (i, p.2.1) } else { acc },
            );
        let (x0, x1, _) = panels.swap_remove(i);
        let xm = 0.5 * (x0 + x1);
        panels.push((x0, xm, gk15(f, x0, xm)));
        panels.push((xm, x1, gk15(f, xm, x1)));
    }
    // Sum small panels first.
    panels.sort_by(|p, q| p.2.0.abs().total_cmp(&q.2.0.abs()));
    (
        panels.iter().map(|p| p.2.0).sum(),
        panels.iter().map(|p| p.2.1).sum(),
    )
}

/// Integrals over a region R on the sphere: E⊥ = ∫_R n·ω dω and Ω, with error estimates.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Integrals {
    /// ∫ n·ω dω.
    pub projected: f64,
    /// Ω.
    pub solid_angle: f64,
    /// Error estimate of `projected` (absolute; 0 unless a rim arc fell back on quadrature).
    pub projected_err: f64,
    /// Error estimate of `solid_angle` (absolute; the rim arcs' Gauss–Kronrod estimates).
    pub solid_angle_err: f64,
}

/// Signed Van Oosterom–Strackee solid angle of the triangle (w, x, y), unit vectors.
pub(crate) fn vos(w: DVec3, x: DVec3, y: DVec3) -> f64 {
    let num = w.dot(x.cross(y));
    let den = 1.0 + w.dot(x) + w.dot(y) + x.dot(y);
    2.0 * num.atan2_p(den)
}

/// E⊥ and Ω of the part of the convex piece `q` inside the cone of `circle`. `n` is the
/// receiver normal; `q` should already be clipped to the horizon for E⊥ to count only
/// what is above it. `tol` is the absolute error wanted for E⊥.
pub(crate) fn piece_in_cone(q: &Piece, circle: &Circle, n: DVec3, tol: f64) -> Integrals {
    let w = circle.c.normalize();
    let mut out = Integrals::default();
    let k = q.len();
    // Great-circle sub-arcs of the piece's edges inside the cone.
    let mut planes = Vec::with_capacity(k);
    for i in 0..k {
        let (a, b) = (q[i], q[(i + 1) % k]);
        let c = a.cross(b - a);
        let len = c.length();
        if len == 0.0 {
            continue;
        }
        let nu = c / len;
        planes.push(nu);
        let ah = a.normalize();
        let bb = nu.cross(ah);
        let gamma = len.atan2_p(a.dot(b));
        let mut cuts: Vec<f64> = circle
            .crossings(nu)
            .into_iter()
            .map(|t| {
                let d = circle.at(t).0;
                bb.dot(d).atan2_p(ah.dot(d))
            })
            .filter(|s| *s > 0.0 && *s < gamma)
            .collect();
        cuts.push(0.0);
        cuts.push(gamma);
        cuts.sort_by(f64::total_cmp);
        let at = |s: f64| {
            let (sn, cs) = s.sin_cos_p();
            cs * ah + sn * bb
        };
        for pair in cuts.windows(2) {
            let (s0, s1) = (pair[0], pair[1]);
            if s1 <= s0 || !circle.contains(at(0.5 * (s0 + s1))) {
                continue;
            }
            out.projected += 0.5 * (s1 - s0) * n.dot(nu);
            out.solid_angle += vos(w, at(s0), at(s1));
        }
    }
    // Rim arcs inside every edge half-space of the piece.
    let mut set = vec![(0.0, TAU)];
    for nu in &planes {
        match circle.half_space(*nu) {
            Some((t0, half)) => set = intersect(&set, t0, half),
            None => set.clear(),
        }
        if set.is_empty() {
            break;
        }
    }
    let fe = |t: f64| {
        let (v, dv) = circle.at(t);
        0.5 * n.dot(v.cross(dv)) / v.length_squared()
    };
    let fo = |t: f64| {
        let (v, dv) = circle.at(t);
        let l = v.length();
        w.dot(v.cross(dv)) / (l * (l + w.dot(v)))
    };
    let share = tol / set.len().max(1) as f64;
    for &(t0, t1) in &set {
        let (e, err) = circle
            .projected_arc(n, t0, t1)
            .map_or_else(|| integrate(&fe, t0, t1, share), |e| (e, 0.0));
        out.projected += e;
        out.projected_err += err;
        let (o, o_err) = integrate(&fo, t0, t1, 1e-15);
        out.solid_angle += o;
        out.solid_angle_err += o_err;
    }
    out
}

/// ∫ (n·ω)² dω over the whole cone of the circle (which must lie above the horizon),
/// by the divergence theorem on the sphere (as for polygons in
/// [`super::spherical::second_moment`]): Ω/3 + (1/3) ∮ (n·ω) n·(ω × dω), the rim integral
/// by adaptive Gauss–Kronrod to `tol` (absolute). Returns the value and the error
/// estimate; `omega` is the cone's solid angle.
pub(crate) fn rim_second_moment(circle: &Circle, n: DVec3, omega: f64, tol: f64) -> (f64, f64) {
    let f = |t: f64| {
        let (v, dv) = circle.at(t);
        let l2 = v.length_squared();
        n.dot(v) * n.dot(v.cross(dv)) / (l2 * l2.sqrt())
    };
    let (i, err) = integrate(&f, 0.0, TAU, 3.0 * tol);
    ((omega + i) / 3.0, err / 3.0)
}

/// Whether the whole rim lies on or above the horizon n·x ≥ 0.
pub(crate) fn above_horizon(circle: &Circle, n: DVec3) -> bool {
    n.dot(circle.c) - circle.r * (n - n.dot(circle.m) * circle.m).length() >= 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_kronrod_integrates_a_peaked_function() {
        // ∫₀^π dt/(1.01 − cos t) = π/√(1.01² − 1).
        let f = |t: f64| 1.0 / (1.01 - t.cos_p());
        let (v, err) = integrate(&f, 0.0, PI, 1e-13);
        let want = PI / (1.01_f64 * 1.01 - 1.0).sqrt();
        assert!((v - want).abs() < 1e-12 * want, "{v} vs {want}");
        assert!(err < 1e-12, "estimate {err}");
    }

    #[test]
    fn a_big_square_around_a_disk_holds_the_whole_disk() {
        // Coaxial disk radius 1 at height 2: E⊥ = π/5, Ω = 2π(1 − 2/√5).
        let circle = Circle::new(DVec3::new(0.0, 0.0, 2.0), DVec3::Z, 1.0);
        let sq: Piece = vec![
            DVec3::new(-5.0, -5.0, 1.0),
            DVec3::new(5.0, -5.0, 1.0),
            DVec3::new(5.0, 5.0, 1.0),
            DVec3::new(-5.0, 5.0, 1.0),
        ];
        let got = piece_in_cone(&sq, &circle, DVec3::Z, 1e-15);
        assert!((got.projected - PI / 5.0).abs() < 1e-14, "{got:?}");
        let omega = 2.0 * PI * (1.0 - 2.0 / 5.0_f64.sqrt());
        assert!((got.solid_angle - omega).abs() < 1e-13, "{got:?}");
        // The half x > 0 of the square holds half of the disk.
        let half: Piece = vec![
            DVec3::new(0.0, -5.0, 1.0),
            DVec3::new(5.0, -5.0, 1.0),
            DVec3::new(5.0, 5.0, 1.0),
            DVec3::new(0.0, 5.0, 1.0),
        ];
        let got = piece_in_cone(&half, &circle, DVec3::Z, 1e-15);
        assert!((got.projected - PI / 10.0).abs() < 1e-14, "{got:?}");
        assert!((got.solid_angle - omega / 2.0).abs() < 1e-13, "{got:?}");
    }
}
