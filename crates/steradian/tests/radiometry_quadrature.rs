//! Hard irradiance cases against an independent adaptive 2-D quadrature of the defining
//! integral E = ∫_A L max(0, cosθᵢ) |cosθₒ| / r² dA (nested adaptive Gauss–Kronrod 7–15,
//! the horizon split exactly along every inner line), written here from scratch.

mod quadrature_common;
use quadrature_common::gk15;

use std::f64::consts::PI;
use steradian::DVec3;
use steradian::geometry::{Disk, Receiver, Sphere};
use steradian::radiometry::{
    clip_to_horizon, disk_irradiance, polygon_irradiance, sphere_irradiance,
};

// ------------------------------------------------------------- the quadrature

/// ∫ f over [a, b] split at the interior `breaks`, to a relative tolerance `rel`:
/// globally adaptive (the subinterval with the largest error estimate is bisected until
/// the estimates add up to the tolerance, at most 2000 subintervals).
fn integrate(f: &mut dyn FnMut(f64) -> f64, a: f64, b: f64, breaks: &[f64], rel: f64) -> f64 {
    let mut pts = vec![a];
    let mut inner: Vec<f64> = breaks.iter().copied().filter(|&x| x > a && x < b).collect();
    inner.sort_by(f64::total_cmp);
    pts.extend(inner);
    pts.push(b);
    // (lo, hi, value, error)
    let mut parts: Vec<(f64, f64, f64, f64)> = pts
        .windows(2)
        .map(|w| {
            let (k, e) = gk15(&mut *f, w[0], w[1]);
            (w[0], w[1], k, e)
        })
        .collect();
    loop {
        let total: f64 = parts.iter().map(|x| x.2).sum();
        let err: f64 = parts.iter().map(|x| x.3).sum();
        if err <= rel * total.abs() || err == 0.0 || parts.len() >= 2000 {
            return total;
        }
        let (i, _) = parts
            .iter()
            .enumerate()
            .max_by(|x, y| x.1.3.total_cmp(&y.1.3))
            .expect("non-empty");
        let (lo, hi, _, _) = parts.swap_remove(i);
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return total;
        }
        let (k1, e1) = gk15(&mut *f, lo, mid);
        let (k2, e2) = gk15(&mut *f, mid, hi);
        parts.push((lo, mid, k1, e1));
        parts.push((mid, hi, k2, e2));
    }
}

const REL_INNER: f64 = 1e-13;
const REL_OUTER: f64 = 1e-12;

/// E/L of a planar convex polygon by quadrature: a signed fan of triangles (F, a, b) about
/// the foot F of the perpendicular from P, each in Duffy coordinates x = F + τ(e(s) − F),
/// e(s) = a + s(b − a), dA = τ |(a−F)×(b−F)| dτ ds.
fn quad_polygon(p: DVec3, n: DVec3, verts: &[DVec3]) -> f64 {
    let k = verts.len();
    let mut area = DVec3::ZERO;
    for i in 0..k {
        area += (verts[i] - verts[0]).cross(verts[(i + 1) % k] - verts[0]);
    }
    let m = area.normalize();
    let hs = m.dot(verts[0] - p);
    let hgt = hs.abs();
    if hgt == 0.0 {
        return 0.0;
    }
    let foot = p + hs * m;
    let c0 = n.dot(foot - p);
    let mut total = 0.0;
    for i in 0..k {
        let (a, b) = (verts[i], verts[(i + 1) % k]);
        let jac = (a - foot).cross(b - foot);
        let sign = jac.dot(m).signum();
        let jac = jac.length();
        if jac == 0.0 {
            continue;
        }
        // Where the horizon crosses the edge: n·(a + s(b−a) − P) = 0.
        let (ha, hb) = (n.dot(a - p), n.dot(b - p));
        let mut breaks = vec![];
        if (ha < 0.0) != (hb < 0.0) {
            breaks.push(ha / (ha - hb));
        }
        // Nearest point of the edge line to the foot (where the integrand peaks).
        let t = (foot - a).dot(b - a) / (b - a).length_squared();
        breaks.push(t);
        let mut outer = |s: f64| {
            let e = a + s * (b - a);
            let w = (e - foot).length();
            let c1 = n.dot(e - foot);
            // c0 + c1 τ ≥ 0 on part of [0, 1].
            let (lo, hi) = if c1 == 0.0 {
                if c0 >= 0.0 { (0.0, 1.0) } else { (0.0, 0.0) }
            } else {
                let root = -c0 / c1;
                if c1 > 0.0 {
                    (root.clamp(0.0, 1.0), 1.0)
                } else {
                    (0.0, root.clamp(0.0, 1.0))
                }
            };
            if hi <= lo {
                return 0.0;
            }
            let mut inner = |tau: f64| {
                let r2 = hgt * hgt + tau * tau * w * w;
                tau * (c0 + c1 * tau).max(0.0) * hgt / (r2 * r2)
            };
            let peak = hgt / w;
            integrate(
                &mut inner,
                lo,
                hi,
                &[peak, 4.0 * peak, 0.25 * peak],
                REL_INNER,
            ) * jac
        };
        total += sign * integrate(&mut outer, 0.0, 1.0, &breaks, REL_OUTER);
    }
    total.abs()
}

/// E/L of a disk by quadrature in polar coordinates (ρ, φ) about its centre.
fn quad_disk(p: DVec3, n: DVec3, c: DVec3, m: DVec3, rr: f64) -> f64 {
    let (u, w) = {
        let t = if m.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
        let u = (t - t.dot(m) * m).normalize();
        (u, m.cross(u))
    };
    let ell = m.dot(c - p).abs();
    if ell == 0.0 {
        return 0.0;
    }
    let hc = n.dot(c - p);
    let (nu, nw) = (n.dot(u), n.dot(w));
    // Rim crossings of the horizon: hc + R(nu cos φ + nw sin φ) = 0.
    let mut breaks = vec![];
    let amp = rr * nu.hypot(nw);
    if amp > hc.abs() {
        let phi0 = nw.atan2(nu);
        let delta = (-hc / amp).acos();
        for x in [phi0 - delta, phi0 + delta] {
            breaks.push(x.rem_euclid(2.0 * PI));
        }
    }
    // Direction and radius of the foot of the perpendicular.
    let q = (p - c) - m.dot(p - c) * m;
    let r0 = q.length();
    let phif = q.dot(w).atan2(q.dot(u)).rem_euclid(2.0 * PI);
    breaks.push(phif);
    let mut outer = |phi: f64| {
        let dir = u * phi.cos() + w * phi.sin();
        let c1 = n.dot(dir);
        let (lo, hi) = if c1 == 0.0 {
            if hc >= 0.0 { (0.0, rr) } else { (0.0, 0.0) }
        } else {
            let root = -hc / c1;
            if c1 > 0.0 {
                (root.clamp(0.0, rr), rr)
            } else {
                (0.0, root.clamp(0.0, rr))
            }
        };
        if hi <= lo {
            return 0.0;
        }
        let mut inner = |rho: f64| {
            let x = c + rho * dir - p;
            let r2 = x.length_squared();
            rho * (hc + rho * c1).max(0.0) * ell / (r2 * r2)
        };
        integrate(&mut inner, lo, hi, &[r0], REL_INNER)
    };
    integrate(&mut outer, 0.0, 2.0 * PI, &breaks, REL_OUTER)
}

/// E/L of a sphere by quadrature over its cone of directions (every visible point of the
/// surface emits L): ∫ max(0, n·ω) dω over the cone of half-angle asin(R/d).
fn quad_sphere(p: DVec3, n: DVec3, c: DVec3, rr: f64) -> f64 {
    let d = (c - p).length();
    let axis = (c - p) / d;
    let t = if axis.x.abs() < 0.9 {
        DVec3::X
    } else {
        DVec3::Y
    };
    let e1 = (t - t.dot(axis) * axis).normalize();
    let e2 = axis.cross(e1);
    let (a, b1, b2) = (n.dot(axis), n.dot(e1), n.dot(e2));
    let b = b1.hypot(b2);
    let half = (rr / d).asin();
    // n·ω = a cosβ + b sinβ cos(ψ − ψ0): the ψ range changes where |a| cosβ = b sinβ.
    let kink = a.abs().atan2(b);
    let mut outer = |beta: f64| {
        let (sb, cb) = beta.sin_cos();
        let (lo, hi) = if b * sb <= (a * cb).abs() {
            if a * cb >= 0.0 { (-PI, PI) } else { (0.0, 0.0) }
        } else {
            let dl = (-a * cb / (b * sb)).acos();
            (-dl, dl)
        };
        if hi <= lo {
            return 0.0;
        }
        let mut inner = |psi: f64| (a * cb + b * sb * psi.cos()).max(0.0);
        sb * integrate(&mut inner, lo, hi, &[], REL_INNER)
    };
    integrate(&mut outer, 0.0, half, &[kink], REL_OUTER)
}

// --------------------------------------------------------------- helpers

fn rec(p: DVec3, n: DVec3) -> Receiver {
    Receiver::new(p, n).expect("valid receiver")
}

fn v(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

/// A rotation (unit quaternion from a fixed axis-angle) and offset, to put a scene in a
/// generic frame.
fn moved(x: DVec3) -> DVec3 {
    let q = glam::DQuat::from_axis_angle(v(0.3, -0.7, 0.5).normalize(), 1.234);
    q * x + v(0.37, -1.9, 2.6)
}

fn check_poly(p: DVec3, n: DVec3, verts: &[DVec3], tol: f64, what: &str) {
    let r = rec(p, n);
    let got = polygon_irradiance(&r, verts, 1.0, true).expect("E");
    let want = quad_polygon(p, r.normal(), verts);
    let err = if want == 0.0 {
        got.abs()
    } else {
        ((got - want) / want).abs()
    };
    assert!(
        err <= tol,
        "{what}: got {got:e}, quadrature {want:e}, error {err:e}"
    );
}

fn check_disk(p: DVec3, n: DVec3, c: DVec3, m: DVec3, rr: f64, tol: f64, what: &str) {
    let r = rec(p, n);
    let d = Disk::new(c, m, rr).expect("disk");
    let got = disk_irradiance(&r, &d, 1.0, true).expect("E");
    let want = quad_disk(p, r.normal(), c, d.normal(), rr);
    let err = if want == 0.0 {
        got.abs()
    } else {
        ((got - want) / want).abs()
    };
    assert!(
        err <= tol,
        "{what}: got {got:e}, quadrature {want:e}, error {err:e}"
    );
}

// ------------------------------------------------------------- polygons

#[test]
fn quadrature_reproduces_a_closed_form() {
    // The quadrature itself against Howell's corner rectangle (a = 1, b = 2, c = 1).
    let want = 0.525_824_101_541_546_9; // oracle F01
    let got =
        PI * quad_polygon(
            DVec3::ZERO,
            DVec3::Z,
            &[
                v(0.0, 0.0, 1.0),
                v(1.0, 0.0, 1.0),
                v(1.0, 2.0, 1.0),
                v(0.0, 2.0, 1.0),
            ],
        ) / PI;
    assert!(((got - want) / want).abs() < 1e-13, "quadrature F01: {got}");
}

#[test]
fn straddling_quad_needs_clipping() {
    // A vertical square straddling the horizon symmetrically: the unclipped Lambert sum
    // is 0 by symmetry, the clipped one is the upper half.
    let p = DVec3::ZERO;
    let n = DVec3::Z;
    let q = [
        v(1.0, -1.0, -1.0),
        v(1.0, 1.0, -1.0),
        v(1.0, 1.0, 1.0),
        v(1.0, -1.0, 1.0),
    ];
    let mut unclipped = 0.0;
    for i in 0..4 {
        let (a, b) = (q[i] - p, q[(i + 1) % 4] - p);
        let c = a.cross(b);
        unclipped += c.length().atan2(a.dot(b)) * n.dot(c) / c.length();
    }
    assert!(
        unclipped.abs() < 1e-15,
        "unclipped Lambert sum is {unclipped}"
    );
    check_poly(p, n, &q, 1e-12, "symmetric straddle");
    let r = rec(p, n);
    let e = polygon_irradiance(&r, &q, 1.0, true).expect("E");
    assert!(e > 0.3, "clipped value is not small: {e}");
    let c = clip_to_horizon(&r, &q);
    assert_eq!(c.len(), 4, "clipped to a rectangle");
    // Tilted straddling quads and a pentagon in a generic frame.
    let n2 = v(0.3, -0.2, 1.0);
    check_poly(
        moved(p),
        moved(n2) - moved(DVec3::ZERO),
        &q.map(moved),
        1e-12,
        "moved",
    );
    let pent: Vec<DVec3> = (0..5)
        .map(|i| {
            let a = f64::from(i) * 2.0 * PI / 5.0 + 0.2;
            v(
                0.4 + 1.3 * a.cos(),
                1.1 * a.sin(),
                0.3 + 0.8 * a.sin() + 0.2 * a.cos(),
            )
        })
        .collect();
    check_poly(
        v(0.1, 0.2, 0.35),
        v(0.2, 0.5, 1.0),
        &pent,
        1e-12,
        "pentagon",
    );
    check_poly(
        v(-0.5, 0.2, 0.35),
        v(-1.0, 0.1, 0.2),
        &pent,
        1e-12,
        "pentagon, steep",
    );
}

#[test]
fn many_sided_polygon_straddling() {
    // A 40-gon (more vertices than any fixed buffer would hold) in a tilted plane, cut by
    // the horizon.
    let poly: Vec<DVec3> = (0..40)
        .map(|i| {
            let a = f64::from(i) * 2.0 * PI / 40.0;
            moved(v(1.5 * a.cos(), 1.5 * a.sin(), 1.0))
        })
        .collect();
    let p = moved(v(0.3, 0.2, 0.0));
    let n = moved(v(0.9, 0.0, 0.3)) - moved(DVec3::ZERO);
    check_poly(p, n, &poly, 1e-12, "40-gon");
    let r = rec(p, n);
    assert!(
        clip_to_horizon(&r, &poly).len() <= 41,
        "at most n + 1 vertices"
    );
}

#[test]
fn edge_exactly_on_the_horizon() {
    let q = [
        v(0.5, -1.0, 0.0),
        v(0.5, 2.0, 0.0),
        v(0.5, 2.0, 1.5),
        v(0.5, -1.0, 1.5),
    ];
    check_poly(DVec3::ZERO, DVec3::Z, &q, 1e-12, "edge on horizon");
    // A triangle with one vertex on the horizon and one below.
    let t = [v(1.0, 0.0, 0.0), v(1.0, 1.0, -1.0), v(0.5, 0.5, 1.0)];
    check_poly(DVec3::ZERO, DVec3::Z, &t, 1e-12, "vertex on horizon");
    // A polygon wholly on the horizon plane: nothing above it.
    let r = rec(DVec3::ZERO, DVec3::Z);
    let flat = [v(1.0, 0.0, 0.0), v(2.0, 0.0, 0.0), v(2.0, 1.0, 0.0)];
    assert!(
        polygon_irradiance(&r, &flat, 1.0, true).expect("E") == 0.0,
        "flat"
    );
    // Wholly below.
    let below = [v(1.0, 0.0, -0.1), v(2.0, 0.0, -0.1), v(2.0, 1.0, -3.0)];
    assert!(
        polygon_irradiance(&r, &below, 1.0, true).expect("E") == 0.0,
        "below"
    );
}

#[test]
fn receiver_in_the_light_plane() {
    // P in the plane of the light, outside it: grazing, E = 0 for any receiver normal.
    let q = [
        v(1.0, 0.0, 0.0),
        v(2.0, 0.0, 0.0),
        v(2.0, 1.0, 0.0),
        v(1.0, 1.0, 0.0),
    ];
    for n in [v(0.0, 0.0, 1.0), v(-1.0, 0.0, 0.0), v(-1.0, -0.3, 0.5)] {
        let r = rec(DVec3::ZERO, n);
        let e = polygon_irradiance(&r, &q, 1.0, true).expect("E");
        assert!(e.abs() < 1e-15, "in plane, normal {n}: {e}");
    }
    // P on the light itself: the integrand's |cosθo| vanishes, E = 0.
    let r = rec(v(1.5, 0.5, 0.0), v(0.3, 0.0, 1.0));
    assert!(
        polygon_irradiance(&r, &q, 1.0, true).expect("E") == 0.0,
        "on the light"
    );
    // Moved to a generic frame the plane holds P only to rounding: still E ≈ 0 outside.
    let r = rec(
        moved(DVec3::ZERO),
        moved(v(-1.0, -0.3, 0.5)) - moved(DVec3::ZERO),
    );
    let e = polygon_irradiance(&r, &q.map(moved), 1.0, true).expect("E");
    assert!(e.abs() < 1e-14, "in plane, moved: {e}");
}

#[test]
fn huge_light_close_by() {
    // Receiver 1e-3 above (and facing) a 1000 x 1000 light: E → πL. Four Howell corner
    // rectangles give the exact value.
    let corner = |a: f64, b: f64, c: f64| {
        let (x, y) = (a / c, b / c);
        let (sx, sy) = ((1.0 + x * x).sqrt(), (1.0 + y * y).sqrt());
        (x / sx * (y / sx).atan() + y / sy * (x / sy).atan()) / (2.0 * PI)
    };
    let h = 1e-3;
    let q = [
        v(-500.0, -500.0, h),
        v(500.0, -500.0, h),
        v(500.0, 500.0, h),
        v(-500.0, 500.0, h),
    ];
    let r = rec(DVec3::ZERO, DVec3::Z);
    let e = polygon_irradiance(&r, &q, 1.0, true).expect("E");
    let want = 4.0 * PI * corner(500.0, 500.0, h);
    assert!(
        ((e - want) / want).abs() < 1e-13,
        "huge light: {e} vs {want}"
    );
    assert!(e <= PI && PI - e < 1e-5, "close to pi: {e}");
    // Tilted receiver 1e-3 above a 10 x 10 light, half of the light behind it.
    let q = [
        v(-5.0, -5.0, h),
        v(5.0, -5.0, h),
        v(5.0, 5.0, h),
        v(-5.0, 5.0, h),
    ];
    check_poly(DVec3::ZERO, v(1.0, 0.0, -0.5), &q, 1e-11, "tilted, close");
    check_poly(DVec3::ZERO, v(1.0, 0.2, 0.5), &q, 1e-11, "tilted up, close");
}

#[test]
fn small_far_polygon_keeps_its_digits() {
    // Edge ~1.2e-4 at distance ~1e3 (the solid-angle trap), vertices exactly representable:
    // compare with the small-patch limit, E ≈ A cosθi cosθo / d² + O((s/d)²).
    // Lambert's sum cancels by s/d here (each edge term is O(s/d), the sum O((s/d)²)), so
    // its floor is about ε·d/s ≈ 1e-9: the same as the effect of one ulp of a coordinate
    // near 1e3 on an edge of 1e-4, the input sensitivity of such a case.
    let c = v(600.0, 500.0, 640.0);
    let s = 2.0_f64.powi(-13);
    let (e1, e2) = (v(s, 0.0, 0.0), v(0.0, 0.75 * s, s));
    let q = [c, c + e1, c + e1 + e2, c + e2];
    let n = v(0.2, 0.3, 1.0).normalize();
    let r = rec(DVec3::ZERO, n);
    let got = polygon_irradiance(&r, &q, 1.0, true).expect("E");
    let mid = c + 0.5 * (e1 + e2);
    let d = mid.length();
    let area = e1.cross(e2);
    let want = n.dot(mid / d) * area.dot(mid / d).abs() / (d * d);
    assert!(
        ((got - want) / want).abs() < 1e-8,
        "small far quad: {got} vs {want}"
    );
    // The fan quadrature cancels by d/s as well when the foot is far from a small
    // polygon; it is used at a moderate ratio s/d = 1e-3 instead.
    let s = 1.0;
    let c = v(600.0, 500.0, 640.0);
    let (e1, e2) = (v(s, 0.0, 0.0), v(0.0, 0.75 * s, s));
    let q = [c, c + e1, c + e1 + e2, c + e2];
    check_poly(DVec3::ZERO, n, &q, 1e-10, "moderately far quad, quadrature");
}

// ---------------------------------------------------------------- disks

#[test]
fn tilted_disks_partly_below_the_horizon() {
    let cases = [
        (
            v(0.0, 0.0, 0.0),
            v(0.5, 0.0, 1.0),
            v(0.0, 0.0, 1.0),
            v(0.3, 0.2, 1.0),
            1.0,
        ),
        (
            v(0.2, -0.1, 0.0),
            v(1.0, 0.3, 0.2),
            v(1.0, 0.5, 0.8),
            v(-0.4, 0.1, 1.0),
            1.2,
        ),
        (
            v(0.0, 0.0, 0.0),
            v(0.0, 1.0, 0.1),
            v(0.0, 0.3, 1.0),
            v(0.0, 0.0, 1.0),
            2.0,
        ),
        (
            v(0.0, 0.0, 0.0),
            v(1.0, 0.0, 0.0),
            v(0.5, 0.0, 1.0),
            v(1.0, 1.0, 1.0),
            0.8,
        ),
        (
            v(0.1, 0.1, 0.1),
            v(-0.2, 1.0, -0.4),
            v(0.0, 0.4, 0.2),
            v(0.2, -1.0, 0.3),
            0.5,
        ),
    ];
    for (i, (p, n, c, m, rr)) in cases.into_iter().enumerate() {
        check_disk(p, n, c, m, rr, 1e-12, &format!("tilted disk {i}"));
        check_disk(
            moved(p),
            moved(n) - moved(DVec3::ZERO),
            moved(c),
            moved(m) - moved(DVec3::ZERO),
            rr,
            1e-12,
            &format!("tilted disk {i}, moved"),
        );
    }
}

#[test]
fn near_axis_clipped_disks() {
    // Foot of the perpendicular 0, 1e-12, 1e-6, 1e-3 from the centre, receiver tilted so
    // that the horizon cuts the disk (ρ/A from 0 to 1e-3).
    for r0 in [0.0, 1e-12, 1e-6, 1e-3, 0.05] {
        for n in [v(1.0, 0.0, 0.8), v(0.3, 1.0, 0.5), v(1.0, 1.0, -0.2)] {
            check_disk(
                v(r0, 0.0, 0.0),
                n,
                v(0.0, 0.0, 1.0),
                DVec3::Z,
                1.0,
                1e-12,
                &format!("near axis r0={r0}, n={n}"),
            );
        }
    }
}

#[test]
fn disks_nearly_edge_on_and_near_the_rim() {
    // Seen from almost in the disk plane, far off and near the rim.
    for (p, n) in [
        (v(3.0, 0.0, 1e-4), v(-1.0, 0.0, 0.3)),
        (v(3.0, 0.5, -1e-3), v(-1.0, 0.2, -0.1)),
        (v(1.2, 0.0, 0.05), v(-1.0, 0.0, 0.5)),
        (v(1.05, 0.1, 0.08), v(-0.5, 0.5, 1.0)),
        (v(0.9, 0.0, 0.1), v(1.0, 0.0, 0.3)),
    ] {
        check_disk(
            p,
            n,
            DVec3::ZERO,
            DVec3::Z,
            1.0,
            1e-11,
            &format!("edge-on p={p} n={n}"),
        );
    }
    // P in the disk plane: E = 0.
    let r = rec(v(3.0, 0.0, 0.0), v(-1.0, 0.0, 0.3));
    let d = Disk::new(DVec3::ZERO, DVec3::Z, 1.0).expect("disk");
    assert!(
        disk_irradiance(&r, &d, 1.0, true).expect("E") == 0.0,
        "in plane"
    );
    // Receiver 1e-3 above a huge disk: E → πL.
    let r = rec(v(0.0, 0.0, 1e-3), -DVec3::Z);
    let big = Disk::new(DVec3::ZERO, DVec3::Z, 1e3).expect("disk");
    let e = disk_irradiance(&r, &big, 1.0, true).expect("E");
    let want = PI * 1e6 / (1e-6 + 1e6);
    assert!(((e - want) / want).abs() < 1e-15, "huge disk: {e}");
}

// -------------------------------------------------------------- spheres

#[test]
fn spheres_against_direction_quadrature() {
    let c = v(0.0, 0.0, 2.0);
    for deg in [
        0.0_f64, 45.0, 59.9, 60.0, 60.1, 80.0, 95.0, 110.0, 119.0, 119.99,
    ] {
        let th = deg.to_radians();
        let n = v(th.sin(), 0.0, th.cos());
        let r = rec(DVec3::ZERO, n);
        let s = Sphere::new(c, 1.0).expect("sphere");
        let got = sphere_irradiance(&r, &s, 1.0).expect("E");
        let want = quad_sphere(DVec3::ZERO, r.normal(), c, 1.0);
        // Near the fully-below side the value is small and the formula cancels: an
        // absolute floor of 1e-15.
        let err = (got - want).abs() / want.abs().max(1e-3);
        assert!(
            err < 1e-12,
            "sphere {deg} deg: got {got:e}, quadrature {want:e}"
        );
    }
    // Tiny sphere far away, tilted receiver partly cutting it.
    let c = moved(v(1e3, 0.0, 0.0));
    let p = moved(DVec3::ZERO);
    let n = moved(v(1e-4, 0.0, 1.0)) - moved(DVec3::ZERO);
    let r = rec(p, n);
    let s = Sphere::new(c, 0.5).expect("sphere");
    let got = sphere_irradiance(&r, &s, 1.0).expect("E");
    let want = quad_sphere(p, r.normal(), c, 0.5);
    assert!(
        ((got - want) / want).abs() < 1e-12,
        "tiny far sphere: {got:e} vs {want:e}"
    );
}
