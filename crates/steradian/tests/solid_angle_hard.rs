//! Hard cases of the solid angles against values computed here independently: other
//! closed forms (L'Huilier, the pyramid and corner formulas, the rim formula with an
//! AGM), exact formulas for the small complement near a plane, and an adaptive
//! Gauss–Kronrod quadrature of a cancellation-free 1-D form of the disk integral.

#![allow(clippy::unwrap_used)] // test inputs are constants known to be valid

mod quadrature_common;
use quadrature_common::gk15;

use std::f64::consts::{FRAC_PI_2, PI, TAU};
use steradian::DVec3;
use steradian::geometry::{Disk, Polygon, Rectangle, Sphere, Triangle};
use steradian::solid_angle;

fn rel(got: f64, want: f64) -> f64 {
    ((got - want) / want).abs()
}

// ---------------------------------------------------------------- quadrature

/// Adaptive Gauss–Kronrod on the pieces `pts[i]..pts[i+1]`: a piece is split until its
/// Kronrod–Gauss difference is below its share (by length) of `rel`·|I| (the Kronrod
/// value's own error is far smaller still) or at the rounding level of the piece.
fn integrate(f: &dyn Fn(f64) -> f64, pts: &[f64], rel: f64) -> f64 {
    fn rec(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol_per_len: f64, depth: u32) -> f64 {
        let (k, e) = gk15(f, a, b);
        if e <= tol_per_len * (b - a) || e <= 1e-14 * k.abs() {
            return k;
        }
        if depth >= 40 {
            let xs = [a, 0.5 * (a + b), b];
            panic!(
                "quadrature did not converge on [{a}, {b}]: k={k:e} e={e:e} f={:?}",
                xs.map(f)
            );
        }
        let m = 0.5 * (a + b);
        rec(f, a, m, tol_per_len, depth + 1) + rec(f, m, b, tol_per_len, depth + 1)
    }
    let rough: f64 = pts.windows(2).map(|w| gk15(f, w[0], w[1]).0).sum();
    let tol_per_len = rel * rough.abs() / (pts[pts.len() - 1] - pts[0]);
    pts.windows(2)
        .map(|w| rec(f, w[0], w[1], tol_per_len, 0))
        .sum()
}

/// Break points on [0, `top`] graded geometrically (×4, down to 1e−12) toward 0 and
/// toward π/2 from both sides: near the rim the integrands below have layers of width
/// √|1 − r₀| and L there.
fn graded(top: f64) -> Vec<f64> {
    let mut pts = vec![0.0, top];
    let mut x = 0.25;
    while x > 1e-12 {
        pts.push(x);
        if FRAC_PI_2 - x > 0.0 {
            pts.push(FRAC_PI_2 - x);
        }
        if FRAC_PI_2 + x < top {
            pts.push(FRAC_PI_2 + x);
        }
        x *= 0.25;
    }
    if FRAC_PI_2 < top {
        pts.push(FRAC_PI_2);
    }
    pts.sort_by(f64::total_cmp);
    pts.dedup();
    pts
}

/// Ω of a unit disk seen from height `l` > 0 over a point at distance `r0` from its
/// centre, by 1-D quadrature in polar coordinates about the foot of the perpendicular.
/// Foot inside: Ω = 2∫₀^π t²/(s(s+L)) dφ, t(φ) the distance to the rim, s = √(L²+t²)
/// (that is ∫(1 − L/s) without the cancellation). Foot outside: with sin φ = sin τ/r₀,
/// Ω = 2∫₀^{π/2} 4L cos²τ / (s₁s₂(s₁+s₂)) dτ, s₁,₂ = √(L² + t₁,₂²), t₁ = (r₀²−1)/(r₀cos φ +
/// cos τ), t₂ = r₀ cos φ + cos τ (the difference L/s₁ − L/s₂ written without cancellation).
fn disk_quadrature(l: f64, r0: f64) -> f64 {
    if r0 < 1.0 {
        let one_minus_r0_sq = (1.0 - r0) * (1.0 + r0);
        let f = |phi: f64| {
            let c = phi.cos();
            let root = (one_minus_r0_sq + r0 * r0 * c * c).sqrt(); // √(1 − r0² sin²φ)
            let t = if c >= 0.0 {
                one_minus_r0_sq / (r0 * c + root)
            } else {
                -r0 * c + root
            };
            let sq = l.hypot(t);
            t * t / (sq * (sq + l))
        };
        // Graded break points toward φ = 0, where the rim is nearest.
        2.0 * integrate(&f, &graded(PI), 1e-16)
    } else {
        let r0_sq_minus_1 = (r0 - 1.0) * (r0 + 1.0);
        let f = |tau: f64| {
            let ct = tau.cos();
            // cos φ = √(r₀² − sin²τ)/r₀ = √((r₀² − 1) + cos²τ)/r₀, without cancellation.
            let cphi = (r0_sq_minus_1 + ct * ct).sqrt() / r0;
            let t1 = r0_sq_minus_1 / (r0 * cphi + ct);
            let t2 = r0 * cphi + ct;
            let (s1, s2) = (l.hypot(t1), l.hypot(t2));
            4.0 * l * ct * ct / (s1 * s2 * (s1 + s2))
        };
        2.0 * integrate(&f, &graded(FRAC_PI_2), 1e-16)
    }
}

fn unit_disk() -> Disk {
    Disk::new(DVec3::ZERO, DVec3::Z, 1.0).unwrap()
}

// ---------------------------------------------------------------- triangles

/// L'Huilier's theorem, tan(E/4) = √(tan(s/2) tan((s−a)/2) tan((s−b)/2) tan((s−c)/2)),
/// with the arcs a, b, c between the vertex directions from atan2(|u×w|, u·w), the
/// cross products taken as u×(w−u) with w − u the exact vertex difference.
fn lhuilier(p: DVec3, v: [DVec3; 3]) -> f64 {
    let arc = |i: usize, j: usize| {
        let u = v[i] - p;
        let w = v[j] - p;
        u.cross(v[j] - v[i]).length().atan2(u.dot(w))
    };
    let (a, b, c) = (arc(1, 2), arc(2, 0), arc(0, 1));
    let s = 0.5 * (a + b + c);
    let t = (0.5 * s).tan()
        * (0.25 * (b + c - a)).tan()
        * (0.25 * (c + a - b)).tan()
        * (0.25 * (a + b - c)).tan();
    4.0 * t.sqrt().atan()
}

#[test]
fn tiny_far_triangles_match_lhuilier() {
    // Oracle case A04 and an equilateral triangle of edge 1e−4 about 1e3 away, tilted.
    let a04 = [
        DVec3::new(
            481.500_057_734_329_8,
            597.749_999_845_201_6,
            640.749_999_762_238_1,
        ),
        DVec3::new(
            481.499_971_132_835_07,
            597.749_958_175_613,
            640.750_027_399_649_1,
        ),
        DVec3::new(
            481.499_971_132_835_07,
            597.750_041_979_185_4,
            640.749_972_838_112_7,
        ),
    ];
    let p04 = DVec3::new(1.5, -2.25, 0.75);
    let c = DVec3::new(600.0, -300.0, 741.619_848_709_566_3);
    let (e1, e2) = (DVec3::new(0.8, 0.6, 0.0), DVec3::new(-0.36, 0.48, 0.8));
    let tri: [DVec3; 3] = [0.0_f64, 1.0, 2.0].map(|k| {
        let a = k * TAU / 3.0 + 0.3;
        c + 1e-4 / 3f64.sqrt() * (a.cos() * e1 + a.sin() * e2)
    });
    for (p, v) in [(p04, a04), (DVec3::ZERO, tri)] {
        let t = Triangle::new(v).unwrap();
        let w = solid_angle::triangle(p, &t).unwrap();
        let want = lhuilier(p, v);
        assert!(rel(w, want) < 1e-13, "VOS {w:e} vs L'Huilier {want:e}");
    }
    assert!(
        rel(lhuilier(p04, a04), 3.750_151_544_767_609_6e-15) < 1e-13,
        "L'Huilier reproduces the oracle's A04"
    );
}

#[test]
fn triangles_at_extreme_scales_are_scale_invariant() {
    let v = [DVec3::X, DVec3::Y, DVec3::Z];
    let p = DVec3::new(0.1, -0.2, 0.3);
    let base = solid_angle::triangle(p, &Triangle::new(v).unwrap()).unwrap();
    assert!(rel(base, 1.600_435_230_584_562_4) < 1e-15, "oracle A01");
    for k in [-240, -200, -100, 100, 200, 240] {
        let s = 2f64.powi(k);
        let t = Triangle::new(v.map(|x| x * s)).unwrap();
        let w = solid_angle::triangle(p * s, &t).unwrap();
        assert!(rel(w, base) < 1e-15, "scale 2^{k}: {w:e}");
    }
}

/// 2π − Ω for P at height h over the foot F inside a convex polygon in z = 0, exactly:
/// 2π − Ω = ∫ h/√(ρb(φ)² + h²) dφ (the part of the plane outside the polygon), which for
/// an edge A→B at distance p from F, with tangential coordinates tA < tB, is
/// asin(h·tB/(√(p²+tB²)√(p²+h²))) − asin(h·tA/(√(p²+tA²)√(p²+h²))).
fn complement_near_plane(foot: [f64; 2], h: f64, v: &[[f64; 2]]) -> f64 {
    let n = v.len();
    let mut sum = 0.0;
    for i in 0..n {
        let (a, b) = (v[i], v[(i + 1) % n]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = dx.hypot(dy);
        let (ux, uy) = (dx / len, dy / len);
        let (ax, ay) = (a[0] - foot[0], a[1] - foot[1]);
        let (bx, by) = (b[0] - foot[0], b[1] - foot[1]);
        let p = (ax * uy - ay * ux).abs();
        let (ta, tb) = (ax * ux + ay * uy, bx * ux + by * uy);
        let q = p.hypot(h);
        let term = |t: f64| (h * t / (p.hypot(t) * q)).asin();
        sum += term(tb) - term(ta);
    }
    sum
}

#[test]
fn near_plane_inside_gives_two_pi_minus_the_exact_complement() {
    let right = vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]];
    let rect = vec![[-0.5, -1.0], [2.5, -1.0], [2.5, 0.25], [-0.5, 0.25]];
    let hexagon: Vec<[f64; 2]> = (0..6)
        .map(|k| {
            let a = f64::from(k) * PI / 3.0 + 0.1;
            [1.3 * a.cos(), 0.7 + 1.3 * a.sin()]
        })
        .collect();
    let cases: [(&[[f64; 2]], [f64; 2]); 4] = [
        (&right, [0.25, 0.25]),
        (&right, [0.01, 0.7]),
        (&rect, [0.0, 0.0]),
        (&hexagon, [0.2, 0.9]),
    ];
    for (shape, foot) in cases {
        let vs: Vec<DVec3> = shape.iter().map(|q| DVec3::new(q[0], q[1], 0.0)).collect();
        let poly = Polygon::new(vs.clone()).unwrap();
        for h in [1e-2, 1e-7, 1e-12] {
            let p = DVec3::new(foot[0], foot[1], h);
            let w = if vs.len() == 3 {
                solid_angle::triangle_signed(p, &Triangle::new([vs[0], vs[1], vs[2]]).unwrap())
                    .unwrap()
            } else {
                solid_angle::polygon_signed(p, &poly).unwrap()
            };
            let comp = complement_near_plane(foot, h, shape);
            assert!(
                w < 0.0,
                "P on the front side of a counter-clockwise polygon: {w}"
            );
            assert!(
                rel(-w, TAU - comp) < 1e-15,
                "{shape:?} h={h}: {w} vs {comp:e}"
            );
            let got = TAU - w.abs();
            assert!(
                (got - comp).abs() < 3e-15,
                "{shape:?} h={h}: complement {got:e} vs {comp:e}"
            );
            // Below the plane the sign flips.
            let below =
                solid_angle::polygon_signed(DVec3::new(foot[0], foot[1], -h), &poly).unwrap();
            assert!(rel(below, TAU - comp) < 1e-15, "below: {below}");
        }
    }
}

// ---------------------------------------------------------------- rectangles

#[test]
fn on_axis_rectangles_match_the_pyramid_formula() {
    for (a, b, d) in [
        (2.0, 1.0, 1.0),
        (1.0, 3.0, 0.25),
        (1.0, 1.0, 1e4),
        (0.3, 0.7, 1e-8),
    ] {
        let r = Rectangle::new(
            DVec3::new(-a / 2.0, -b / 2.0, d),
            [a * DVec3::X, b * DVec3::Y],
        )
        .unwrap();
        let w = solid_angle::rectangle(DVec3::ZERO, &r).unwrap();
        // 4·asin(ab/√((a²+4d²)(b²+4d²))), and near the plane (asin argument → 1) the
        // equivalent 4·atan(ab/(2d√(4d²+a²+b²))).
        let want = if d > 0.1 {
            4.0 * (a * b / ((a * a + 4.0 * d * d) * (b * b + 4.0 * d * d)).sqrt()).asin()
        } else {
            4.0 * (a * b / (2.0 * d * (4.0 * d * d + a * a + b * b).sqrt())).atan()
        };
        assert!(rel(w, want) < 1e-14, "a={a} b={b} d={d}: {w:e} vs {want:e}");
    }
}

#[test]
fn off_axis_parallel_rectangles_match_corner_superposition() {
    let corner = |x: f64, y: f64, d: f64| (x * y / (d * (x * x + y * y + d * d).sqrt())).atan();
    for [x1, x2, y1, y2, d] in [
        [-0.5, 2.5, -1.0, 0.25, 1.5],
        [1.0, 3.0, 0.5, 2.0, 0.7],
        [-4.0, -0.1, 0.2, 5.0, 0.01],
        [0.5, 0.75, -0.25, 0.125, 3.0],
    ] {
        let r = Rectangle::new(
            DVec3::new(x1, y1, d),
            [(x2 - x1) * DVec3::X, (y2 - y1) * DVec3::Y],
        )
        .unwrap();
        let w = solid_angle::rectangle(DVec3::ZERO, &r).unwrap();
        let want = corner(x2, y2, d) - corner(x1, y2, d) - corner(x2, y1, d) + corner(x1, y1, d);
        assert!(
            rel(w, want) < 1e-13,
            "{x1} {x2} {y1} {y2} {d}: {w:e} vs {want:e}"
        );
        // Seen from below the plane, the sign flips and the value stays.
        let s = solid_angle::rectangle_signed(DVec3::new(0.0, 0.0, 2.0 * d), &r).unwrap();
        assert!(rel(-s, want) < 1e-13, "mirror image: {s:e}");
    }
}

// ---------------------------------------------------------------- disks

#[test]
fn the_quadrature_reference_reproduces_the_oracle_disks() {
    assert!(
        rel(disk_quadrature(1.0, 0.0), 1.840_302_369_021_220_1) < 1e-15,
        "C01"
    );
    assert!(
        rel(disk_quadrature(0.5, 0.5), 3.102_221_066_958_667_6) < 1e-15,
        "C04"
    );
}

#[test]
fn on_axis_disks_match_the_stable_closed_form() {
    let d = unit_disk();
    for l in [1e-9, 1e-3, 0.5, 1.0, 2.999, 3.0, 3.001, 10.0, 1e3, 1e6, 1e9] {
        let w = solid_angle::disk(DVec3::new(0.0, 0.0, l), &d).unwrap();
        let s = l.hypot(1.0);
        let want = TAU / (s * (s + l));
        assert!(rel(w, want) < 2e-15, "L={l}: {w:e} vs {want:e}");
    }
}

/// K(m) = π / (2·AGM(1, √(1−m))), given k′ = √(1−m).
fn ellip_k_agm(kc: f64) -> f64 {
    let (mut a, mut b) = (1.0_f64, kc);
    for _ in 0..40 {
        let (an, bn) = (0.5 * (a + b), (a * b).sqrt());
        a = an;
        b = bn;
    }
    PI / (a + b)
}

#[test]
fn rim_disks_match_the_rim_formula() {
    let d = unit_disk();
    // r₀ = R: Ω = π − (2L/Rmax)K(m), Rmax = √(L² + 4), 1 − m = L²/Rmax².
    for l in [1e-12_f64, 1e-6, 1e-3, 0.1, 1.0, 2.0, 2.8, 3.0, 5.0] {
        let rmax = l.hypot(2.0);
        let want = PI - 2.0 * l / rmax * ellip_k_agm(l / rmax);
        let w = solid_angle::disk(DVec3::new(1.0, 0.0, l), &d).unwrap();
        // Both sides carry a few ulps (Carlson's integrals and the AGM are good to ~2 ulp
        // each), and the reference subtracts from π: scale by π/Ω where Ω < π.
        let tol = 1.5e-15 * (PI / want).max(1.0);
        assert!(rel(w, want) < tol, "L={l}: {w:e} vs {want:e}");
        assert!(
            rel(w, disk_quadrature(l, 1.0 + 1e-300)) < 1e-13,
            "quadrature at L={l}"
        );
    }
}

#[test]
fn near_rim_and_general_disks_match_the_quadrature() {
    let d = unit_disk();
    let mut cases = vec![];
    for r0 in [
        0.0,
        0.3,
        0.9,
        1.0 - 1e-6,
        1.0 - 1e-12,
        1.0 - f64::EPSILON,
        1.0 + 2.0 * f64::EPSILON,
        1.0 + 1e-12,
        1.0 + 1e-6,
        1.1,
        2.0,
        2.99,
        3.5,
        10.0,
        1e3,
    ] {
        for l in [1e-12, 1e-6, 1e-3, 0.1, 1.0, 2.0, 3.0, 30.0, 1e3] {
            cases.push((r0, l));
        }
    }
    // Points straddling the switch between the elliptic form and the series (d = 3).
    for k in [-2.0, -1.0, 1.0, 2.0] {
        let dist = 3.0 + k * 4.0 * f64::EPSILON;
        for ang in [0.1, 0.7, 1.2, 1.5] {
            cases.push((dist * f64::sin(ang), dist * f64::cos(ang)));
        }
    }
    for (r0, l) in cases {
        let w = solid_angle::disk(DVec3::new(r0, 0.0, l), &d).unwrap();
        let want = disk_quadrature(l, r0);
        assert!(rel(w, want) < 1e-13, "r0={r0} L={l}: {w:e} vs {want:e}");
    }
}

/// A rotation matrix about `axis` by `angle` (Rodrigues), as three columns.
fn rotation(axis: DVec3, angle: f64) -> [DVec3; 3] {
    let k = axis.normalize();
    let (s, c) = angle.sin_cos();
    let rot = |v: DVec3| v * c + k.cross(v) * s + k * k.dot(v) * (1.0 - c);
    [rot(DVec3::X), rot(DVec3::Y), rot(DVec3::Z)]
}

#[test]
fn tilted_and_moved_disks_match_the_axis_aligned_ones() {
    let motions = [
        (DVec3::new(1.0, 2.0, 3.0), 0.7, DVec3::new(5.0, -1.0, 2.0)),
        (
            DVec3::new(-0.3, 0.1, 0.9),
            2.9,
            DVec3::new(-1.5, 0.25, 0.75),
        ),
        (DVec3::new(0.0, 1.0, 0.0), FRAC_PI_2, DVec3::ZERO),
    ];
    for (r0, l, radius) in [
        (0.5, 0.5, 1.0),
        (2.0, 0.3, 2.5),
        (0.9, 0.05, 0.1),
        (10.0, 3.0, 1.0),
        (1.0, 0.2, 3.0),
        // Far and well off the plane (near the plane, far away, Ω ∝ height is as
        // sensitive as the height to the rounding of the moved inputs).
        (1e3, 700.0, 1.0),
    ] {
        let flat = Disk::new(DVec3::ZERO, DVec3::Z, radius).unwrap();
        let p = DVec3::new(r0 * radius, 0.0, l * radius);
        let base = solid_angle::disk_signed(p, &flat).unwrap();
        let want = disk_quadrature(l, r0);
        assert!(rel(-base, want) < 1e-13, "front side is negative: {base:e}");
        for (axis, angle, shift) in motions {
            let m = rotation(axis, angle);
            let apply = |v: DVec3| m[0] * v.x + m[1] * v.y + m[2] * v.z;
            // Shifts in units of the radius, so that the rounding of the moved inputs
            // stays ~1e−16 of R.
            let shift = shift * radius;
            let tilted = Disk::new(shift, apply(DVec3::Z), radius).unwrap();
            let w = solid_angle::disk_signed(apply(p) + shift, &tilted).unwrap();
            assert!(rel(w, base) < 1e-13, "r0={r0} L={l}: {w:e} vs {base:e}");
            // The other side of the disk: the sign flips.
            let other = Disk::new(shift, -apply(DVec3::Z), radius).unwrap();
            let w2 = solid_angle::disk_signed(apply(p) + shift, &other).unwrap();
            assert!(rel(-w2, base) < 1e-13, "flipped normal: {w2:e}");
        }
    }
}

// ---------------------------------------------------------------- spheres

#[test]
fn far_spheres_match_the_cap_from_the_half_angle() {
    // Ω = 2π(1 − cos α) = 4π sin²(α/2), α = asin(R/d): no cancellation.
    let cap = |r: f64, d: f64| {
        let half = 0.5 * (r / d).asin();
        4.0 * PI * half.sin() * half.sin()
    };
    // The Sun from 1 au, and spheres 1e6 and 1e100 radii away.
    for (r, d) in [
        (6.957e8, 1.495_978_707e11),
        (1.0, 1e6),
        (1.0, 2.0),
        (3.0, 3e100),
    ] {
        let s = Sphere::new(DVec3::new(1.0, -2.0, 0.5), r).unwrap();
        let p = DVec3::new(1.0, -2.0, 0.5) + d * DVec3::new(0.6, 0.0, -0.8);
        let w = solid_angle::sphere(p, &s).unwrap();
        assert!(
            rel(w, cap(r, d)) < 1e-14,
            "R={r} d={d}: {w:e} vs {:e}",
            cap(r, d)
        );
    }
    // Series check for d = 1e6 R: 2π(x/2 + x²/8 + x³/16), x = 1e−12.
    let s = Sphere::new(DVec3::ZERO, 1.0).unwrap();
    let x = 1e-12;
    let series = TAU * (0.5 * x + 0.125 * x * x + x * x * x / 16.0);
    let w = solid_angle::sphere(DVec3::new(0.0, 1e6, 0.0), &s).unwrap();
    assert!(rel(w, series) < 1e-15, "series {w:e} vs {series:e}");
}

// ---------------------------------------------------------------- domain

#[test]
fn points_on_shapes_and_bad_points_are_errors() {
    let t = Triangle::new([DVec3::ZERO, DVec3::X, DVec3::Y]).unwrap();
    for p in [
        DVec3::new(0.2, 0.2, 0.0),
        DVec3::new(0.5, 0.0, 0.0),
        DVec3::ZERO,
    ] {
        let e = solid_angle::triangle(p, &t).unwrap_err();
        assert_eq!(e.field(), "point", "{e}");
        assert!(e.to_string().contains("on the shape"), "{e}");
    }
    // In the plane, outside: 0.
    let w = solid_angle::triangle(DVec3::new(2.0, 2.0, 0.0), &t).unwrap();
    assert!(w.abs() < 1e-300, "outside in the plane: {w}");
    let w = solid_angle::triangle(DVec3::new(2.0, 0.0, 0.0), &t).unwrap();
    assert!(w.abs() < 1e-300, "on an edge's extension: {w}");
    let d = unit_disk();
    assert!(
        solid_angle::disk(DVec3::new(0.3, 0.4, 0.0), &d).is_err(),
        "on the disk"
    );
    assert!(
        solid_angle::disk(DVec3::new(1.0, 0.0, 0.0), &d).is_err(),
        "on the rim"
    );
    let w = solid_angle::disk(DVec3::new(1.5, 0.0, 0.0), &d).unwrap();
    assert!(w.abs() < 1e-300, "disk plane outside: {w}");
    let s = Sphere::new(DVec3::ZERO, 1.0).unwrap();
    let e = solid_angle::sphere(DVec3::new(0.5, 0.0, 0.0), &s).unwrap_err();
    assert_eq!(e.to_string(), "point: inside the sphere", "{e}");
    // On the surface the sphere fills the half space on its side: 2π (touching is legal).
    let w = solid_angle::sphere(DVec3::new(0.0, 1.0, 0.0), &s).unwrap();
    assert!(
        (w - 2.0 * std::f64::consts::PI).abs() < 1e-15,
        "touching: {w}"
    );
    let nan = DVec3::new(f64::NAN, 0.0, 1.0);
    assert_eq!(
        solid_angle::triangle(nan, &t).unwrap_err().field(),
        "point",
        "NaN"
    );
    assert_eq!(
        solid_angle::disk(nan, &d).unwrap_err().field(),
        "point",
        "NaN"
    );
    assert_eq!(
        solid_angle::sphere(nan, &s).unwrap_err().field(),
        "point",
        "NaN"
    );
    let inf = DVec3::new(0.0, f64::INFINITY, 1.0);
    let r = Rectangle::new(DVec3::ZERO, [DVec3::X, DVec3::Y]).unwrap();
    assert_eq!(
        solid_angle::rectangle(inf, &r).unwrap_err().field(),
        "point",
        "inf"
    );
}

#[test]
fn of_shape_method_and_fraction() {
    use steradian::geometry::Shape;
    let s = Shape::Sphere(Sphere::new(DVec3::ZERO, 1.0).unwrap());
    let w = solid_angle::of_shape(DVec3::new(0.0, 0.0, 2.0), &s).unwrap();
    assert!(
        rel(w, TAU * (1.0 - 3f64.sqrt() / 2.0)) < 1e-15,
        "sphere via of_shape"
    );
    assert_eq!(solid_angle::method(&s), "sphere-cap", "method name");
    let d = Shape::Disk(unit_disk());
    let w = solid_angle::of_shape(DVec3::new(0.0, 0.0, -1.0), &d).unwrap();
    assert!(
        rel(w, TAU * (1.0 - 1.0 / 2f64.sqrt())) < 1e-15,
        "disk via of_shape, unsigned"
    );
    assert!(
        (solid_angle::fraction_of_sphere(4.0 * PI) - 1.0).abs() < 1e-16,
        "whole sphere"
    );
}
