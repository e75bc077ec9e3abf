//! The general visible-part integrator: exact where rims meet rims, where a plane cuts a
//! sphere, or where a cos θ or cap sky is seen behind a rim-bounded shape.
//!
//! Every curve that can bound the region on the sphere of directions is listed: the
//! outlines of the shapes (polygon edges, disk rims, sphere silhouettes), the curves on
//! which two shapes are at the same depth (the great circle through P and the line where
//! two planes meet; the cone over the circle where a sphere meets a plane or another
//! sphere), the horizon and the cap's circle. Each curve is cut at its crossings with all
//! the others (robust bracketing of the other curve's level function along it, with a
//! search for close pairs of roots), and every sub-arc is classified by casting rays just
//! to its left and right (nearest hit, P's horizon, the cap): a sub-arc with the region on
//! one side only is part of the boundary. The integrals are then Stokes line integrals,
//! with ω × dω = (v × v′)/|v|² dt along any parametrised curve v(t):
//! * E⊥ = ∫ n·ω dω = ½ ∮ n·(ω × dω);
//! * Ω = ∮ w·(ω × dω)/(1 + w·ω), w a unit vector whose antipode is outside the region;
//! * ∫ (n·ω)² dω = Ω/3 + (1/3) ∮ (n·ω) n·(ω × dω) (from Δ(n·ω)² = −6((n·ω)² − 1/3)).
//!
//! Great-circle sub-arcs are integrated in closed form; circle sub-arcs in closed form for
//! E⊥ ([`Circle::projected_arc`]) and by adaptive Gauss–Kronrod for Ω and the second moment
//! (elliptic integrals there), whose error estimates are summed and reported. A curve listed but not on
//! the boundary costs only its classification: it contributes nothing.
use super::circle::{self, Circle};
use super::depth::Body;
use crate::math::{Portable as _, orthonormal_basis, safe_sqrt};
use glam::DVec3;
use std::f64::consts::{FRAC_PI_2, TAU};

/// A candidate boundary curve on the sphere of directions from P.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Path {
    /// The great-circle arc ω(s) = cos s a + sin s b, s ∈ [0, len] (a ⊥ b unit; the
    /// plane's normal is a × b).
    Great { a: DVec3, b: DVec3, len: f64 },
    /// The cone over a circle in space, t ∈ [0, 2π].
    Rim(Circle),
}

impl Path {
    /// The whole great circle ν·d = 0; `None` for a zero or non-finite ν.
    pub(crate) fn great_circle(nu: DVec3) -> Option<Self> {
        let l = nu.length();
        if !(l > 0.0 && l.is_finite()) {
            return None;
        }
        let nu = nu / l;
        let (a, _) = orthonormal_basis(nu);
        Some(Self::Great {
            a,
            b: nu.cross(a),
            len: TAU,
        })
    }

    /// The great-circle arc swept by the chord from x to y (both relative to P).
    fn edge(x: DVec3, y: DVec3) -> Option<Self> {
        let c = x.cross(y - x);
        let l = c.length();
        if !(l > 0.0 && l.is_finite()) {
            return None;
        }
        let a = x.normalize();
        Some(Self::Great {
            a,
            b: (c / l).cross(a),
            len: l.atan2_p(x.dot(y)),
        })
    }

    fn range(&self) -> f64 {
        match self {
            Self::Great { len, .. } => *len,
            Self::Rim(_) => TAU,
        }
    }

    /// The point v(t) (relative to P) and its derivative.
    fn at(&self, t: f64) -> (DVec3, DVec3) {
        match self {
            Self::Great { a, b, .. } => {
                let (s, c) = t.sin_cos_p();
                (c * *a + s * *b, c * *b - s * *a)
            }
            Self::Rim(circle) => circle.at(t),
        }
    }

    /// A function of the direction whose sign changes across the curve (homogeneous in
    /// d, so its sign along any v(t) is that at the unit direction).
    fn level(&self, d: DVec3) -> f64 {
        match self {
            Self::Great { a, b, .. } => a.cross(*b).dot(d),
            Self::Rim(circle) => circle.quadric(d),
        }
    }
}

impl Path {
    /// Whether the curve passes between the probe directions x and y on either side of
    /// `mid` (a curve that coincides there with the one being classified).
    fn passes_between(&self, x: DVec3, y: DVec3, mid: DVec3) -> bool {
        let (lx, ly) = (self.level(x), self.level(y));
        if lx != 0.0 && ly != 0.0 && (lx < 0.0) == (ly < 0.0) {
            return false;
        }
        match self {
            Self::Great { a, b, len } => {
                if *len >= TAU {
                    return true;
                }
                let s = b.dot(mid).atan2_p(a.dot(mid));
                (0.0..=*len).contains(&s)
            }
            Self::Rim(c) => c.in_front(mid),
        }
    }
}

/// A root of f in [lo, hi] where f(lo) has the sign of `f_lo` and f(hi) the other.
fn bisect(f: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, f_lo: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let fm = f(mid);
        if fm == 0.0 {
            return mid;
        }
        if (fm < 0.0) == (f_lo < 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The minimiser of σ f on [lo, hi] by golden-section search (σ = ±1), and σ f there.
fn dip(f: &impl Fn(f64) -> f64, sigma: f64, mut lo: f64, mut hi: f64) -> (f64, f64) {
    let g = 0.5 * (5.0_f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (sigma * f(x1), sigma * f(x2));
    for _ in 0..80 {
        if f1 < 0.0 {
            return (x1, f1);
        }
        if f2 < 0.0 {
            return (x2, f2);
        }
        if f1 < f2 {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - g * (hi - lo);
            f1 = sigma * f(x1);
        } else {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + g * (hi - lo);
            f2 = sigma * f(x2);
        }
    }
    if f1 < f2 { (x1, f1) } else { (x2, f2) }
}

/// Samples along a curve for bracketing the crossings of another.
const SAMPLES: usize = 192;

/// The parameters on `a` where it crosses any of `others` (with 0 and its end).
fn splits(a: &Path, others: &[&Path]) -> Vec<f64> {
    let end = a.range();
    let mut out = vec![0.0, end];
    let ts: Vec<f64> = (0..=SAMPLES)
        .map(|k| end * k as f64 / SAMPLES as f64)
        .collect();
    for b in others {
        let f = |t: f64| b.level(a.at(t).0);
        let fs: Vec<f64> = ts.iter().map(|&t| f(t)).collect();
        for k in 0..SAMPLES {
            let (f0, f1) = (fs[k], fs[k + 1]);
            if f0 == 0.0 {
                out.push(ts[k]);
            } else if f1 != 0.0 && (f0 < 0.0) != (f1 < 0.0) {
                out.push(bisect(&f, ts[k], ts[k + 1], f0));
            } else if k > 0
                && f1 != 0.0
                && (fs[k - 1] < 0.0) == (f0 < 0.0)
                && fs[k - 1] != 0.0
                && f0.abs() <= fs[k - 1].abs()
                && f0.abs() <= f1.abs()
            {
                // A local minimum of |f| without a sign change: look for a close pair.
                let sigma = f0.signum();
                let (x, v) = dip(&f, sigma, ts[k - 1], ts[k + 1]);
                if v < 0.0 {
                    out.push(bisect(&f, ts[k - 1], x, fs[k - 1]));
                    out.push(bisect(&f, x, ts[k + 1], -fs[k - 1]));
                }
            }
        }
        if fs[SAMPLES] == 0.0 {
            out.push(end);
        }
    }
    out.retain(|t| (0.0..=end).contains(t));
    out.sort_by(f64::total_cmp);
    out.dedup();
    out
}

/// Integrals of a region found by [`integrate`], with the error estimates of the parts
/// done by quadrature (absolute).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Totals {
    /// E⊥ = ∫ n·ω dω.
    pub projected: f64,
    /// Error estimate of `projected`.
    pub projected_err: f64,
    /// Ω, with the reference direction w given.
    pub solid_angle: f64,
    /// Error estimate of `solid_angle` (the rim arcs' Gauss–Kronrod estimates).
    pub solid_angle_err: f64,
    /// ∫ (n·ω)² dω (meaningful when w = n).
    pub second: f64,
    /// Error estimate of `second`.
    pub second_err: f64,
}

/// The integrals of the region {d : inside(d)} whose boundary lies on the `curves`; `n` is
/// the receiver normal, `w` the reference direction for Ω, `tol` the absolute accuracy
/// wanted on each circle sub-arc.
pub(crate) fn integrate(
    curves: &[Path],
    inside: &mut dyn FnMut(DVec3) -> bool,
    n: DVec3,
    w: DVec3,
    tol: f64,
) -> Totals {
    let mut out = Totals::default();
    let (mut o_err, mut m_sum) = (0.0, 0.0);
    for (k, a) in curves.iter().enumerate() {
        let others: Vec<&Path> = curves
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != k)
            .map(|(_, p)| p)
            .collect();
        let ts = splits(a, &others);
        for pair in ts.windows(2) {
            let (t0, t1) = (pair[0], pair[1]);
            if t1 <= t0 {
                continue;
            }
            let (v, dv) = a.at(0.5 * (t0 + t1));
            let lv = v.length();
            let cross = v.cross(dv);
            let cl = cross.length();
            if !(lv > 0.0 && cl > 0.0) {
                continue;
            }
            let (omega, left) = (v / lv, cross / cl);
            let span = (t1 - t0) * cl / (lv * lv);
            // Probes well inside the sub-arc's neighbourhood (crossings are at least
            // span/2 away) and far above the rounding of the hit tests.
            let delta = (1e-5 * span).clamp(1e-13, 1e-6);
            let (x, y) = (omega + delta * left, omega - delta * left);
            // Where an earlier curve coincides with this one, that one counts the stretch.
            if curves[..k].iter().any(|c| c.passes_between(x, y, omega)) {
                continue;
            }
            let sigma = f64::from(u8::from(inside(x))) - f64::from(u8::from(inside(y)));
            if sigma == 0.0 {
                continue;
            }
            match a {
                Path::Great { a: ea, b: eb, .. } => {
                    let nu = ea.cross(*eb);
                    let chunks = ((t1 - t0) / FRAC_PI_2).ceil().max(1.0);
                    let h = (t1 - t0) / chunks;
                    let mut s0 = t0;
                    for c in 0..chunks as usize {
                        let s1 = if c + 1 == chunks as usize { t1 } else { s0 + h };
                        let (x, y) = (a.at(s0).0, a.at(s1).0);
                        let d = s1 - s0;
                        let (sh, ch) = (0.5 * d).sin_cos_p();
                        out.projected += sigma * 0.5 * d * n.dot(nu);
                        out.solid_angle += sigma * circle::vos(w, x, y);
                        m_sum += sigma
                            * n.dot(nu)
                            * (n.dot(x) * (2.0 * sh * ch) + n.dot(nu.cross(x)) * (2.0 * sh * sh));
                        s0 = s1;
                    }
                }
                Path::Rim(c) => {
                    let fe = |t: f64| {
                        let (v, dv) = c.at(t);
                        0.5 * n.dot(v.cross(dv)) / v.length_squared()
                    };
                    let fo = |t: f64| {
                        let (v, dv) = c.at(t);
                        let l = v.length();
                        w.dot(v.cross(dv)) / (l * (l + w.dot(v)))
                    };
                    let fm = |t: f64| {
                        let (v, dv) = c.at(t);
                        let l2 = v.length_squared();
                        n.dot(v) * n.dot(v.cross(dv)) / (l2 * l2.sqrt())
                    };
                    let (e, ee) = c
                        .projected_arc(n, t0, t1)
                        .map_or_else(|| circle::integrate(&fe, t0, t1, tol), |e| (e, 0.0));
                    let (o, oe) = circle::integrate(&fo, t0, t1, tol);
                    let (m, me) = circle::integrate(&fm, t0, t1, tol);
                    out.projected += sigma * e;
                    out.projected_err += ee;
                    out.solid_angle += sigma * o;
                    o_err += oe;
                    m_sum += sigma * m;
                    out.second_err += me / 3.0;
                }
            }
        }
    }
    out.second = (out.solid_angle + m_sum) / 3.0;
    out.second_err += o_err / 3.0;
    out.solid_angle_err = o_err;
    out
}

/// The distance from P to the body along the direction d (any length), if the ray hits it.
pub(crate) fn hit(body: &Body, d: DVec3) -> Option<f64> {
    let d = d.normalize();
    match body {
        Body::Poly {
            verts,
            normal,
            offset,
        } => {
            let k = verts.len();
            let inside = (0..k).all(|i| {
                let (a, b) = (verts[i], verts[(i + 1) % k]);
                a.cross(b - a).dot(d) >= 0.0
            });
            let nd = normal.dot(d);
            (inside && nd > 0.0).then(|| offset / nd)
        }
        Body::Disk {
            circle,
            normal,
            offset,
            ..
        } => {
            let nd = normal.dot(d);
            (nd > 0.0 && circle.contains(d)).then(|| offset / nd)
        }
        Body::Sphere { center, radius, .. } => {
            // The ray's distance q from the centre directly (b² − |c|² + R² would lose
            // the digits of a small far sphere), then the near root c₂/(b + √(R² − q²)).
            let b = center.dot(d);
            let q = (*center - b * d).length();
            let l = center.length();
            let c = (l - radius) * (l + radius);
            let disc = (radius - q) * (radius + q);
            (b > 0.0 && disc >= 0.0).then(|| c.max(0.0) / (b + safe_sqrt(disc)))
        }
        Body::Flat => None,
    }
}

/// The nearest of the bodies `set` (indices into `bodies`) along d; of two at the same
/// depth (to 1e-12 relative) the earlier in the list.
pub(crate) fn nearest(bodies: &[Body], set: &[usize], d: DVec3) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    let mut order = set.to_vec();
    order.sort_unstable();
    for &j in &order {
        if let Some(t) = hit(&bodies[j], d) {
            match best {
                Some((_, tb)) if t >= tb * (1.0 - 1e-12) => {}
                _ => best = Some((j, t)),
            }
        }
    }
    best.map(|b| b.0)
}

/// The outline of a body on the sphere of directions.
pub(crate) fn outline(body: &Body) -> Vec<Path> {
    match body {
        Body::Poly { verts, .. } => {
            let k = verts.len();
            (0..k)
                .filter_map(|i| Path::edge(verts[i], verts[(i + 1) % k]))
                .collect()
        }
        Body::Disk { circle, .. } => vec![Path::Rim(*circle)],
        Body::Sphere { circle, center, .. } => {
            if circle.radius() > 0.0 && circle.radius().is_finite() {
                vec![Path::Rim(*circle)]
            } else {
                // Touching P: the outline is the great circle normal to the centre.
                Path::great_circle(*center).into_iter().collect()
            }
        }
        Body::Flat => Vec::new(),
    }
}

/// The circle where a sphere (centre s, radius r) meets the plane n·x = c, if it does.
fn sphere_plane(s: DVec3, r: f64, n: DVec3, c: f64) -> Option<Path> {
    let h = n.dot(s) - c;
    if h.abs() >= r {
        return None;
    }
    let rho = safe_sqrt((r - h) * (r + h));
    (rho > 0.0).then(|| Path::Rim(Circle::new(s - h * n, n, rho)))
}

/// The curve on which two bodies are at the same depth from P (a superset is fine).
pub(crate) fn switch(a: &Body, b: &Body) -> Option<Path> {
    let plane = |x: &Body| match x {
        Body::Poly { normal, offset, .. } | Body::Disk { normal, offset, .. } => {
            Some((*normal, *offset))
        }
        _ => None,
    };
    match (a, b) {
        (
            Body::Sphere {
                center: s1,
                radius: r1,
                ..
            },
            Body::Sphere {
                center: s2,
                radius: r2,
                ..
            },
        ) => {
            let axis = *s2 - *s1;
            let d = axis.length();
            if !(d > 0.0) || d >= r1 + r2 || d <= (r1 - r2).abs() {
                return None;
            }
            let u = axis / d;
            let x = 0.5 * (d + (r1 - r2) * (r1 + r2) / d);
            let rho = safe_sqrt((r1 - x) * (r1 + x));
            (rho > 0.0).then(|| Path::Rim(Circle::new(*s1 + x * u, u, rho)))
        }
        (Body::Sphere { center, radius, .. }, other)
        | (other, Body::Sphere { center, radius, .. }) => {
            let (n, c) = plane(other)?;
            sphere_plane(*center, *radius, n, c)
        }
        _ => {
            let ((na, ca), (nb, cb)) = (plane(a)?, plane(b)?);
            let m = ca * nb - cb * na;
            (m.length() > 1e-14 * (ca + cb)).then_some(())?;
            Path::great_circle(m)
        }
    }
}

/// A unit direction whose antipode no direction to the body takes (for Ω).
pub(crate) fn away(body: &Body) -> DVec3 {
    match body {
        Body::Poly { normal, .. } | Body::Disk { normal, .. } => *normal,
        Body::Sphere { center, .. } => center.normalize(),
        Body::Flat => DVec3::Z,
    }
}
