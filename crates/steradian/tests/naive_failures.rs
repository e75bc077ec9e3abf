//! Each naive formula of `steradian::naive` fails where its documentation says, and
//! agrees with the robust code (or an independent closed form) where it is fine.

#![allow(clippy::unwrap_used)] // test inputs are constants known to be valid

use std::f64::consts::{PI, TAU};
use steradian::DVec3;
use steradian::geometry::{Sphere, Triangle};
use steradian::naive;
use steradian::solid_angle;

fn to32(a: [f64; 3]) -> [f32; 3] {
    a.map(|x| x as f32)
}

fn rel(got: f64, want: f64) -> f64 {
    ((got - want) / want).abs()
}

/// Oracle case A04: the tiny far triangle (Ω = −3.75015154476760955e−15 sr signed).
const A04_P: [f64; 3] = [1.5, -2.25, 0.75];
const A04_V: [[f64; 3]; 3] = [
    [
        481.500_057_734_329_8,
        597.749_999_845_201_6,
        640.749_999_762_238_1,
    ],
    [
        481.499_971_132_835_07,
        597.749_958_175_613,
        640.750_027_399_649_1,
    ],
    [
        481.499_971_132_835_07,
        597.750_041_979_185_4,
        640.749_972_838_112_7,
    ],
];
const A04_SIGNED: f64 = -3.750_151_544_767_609_6e-15;

/// Oracle case A01: a generic triangle, Ω = 1.60043523058456236 sr (back side).
const A01_P: [f64; 3] = [0.1, -0.2, 0.3];
const A01_V: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
const A01: f64 = 1.600_435_230_584_562_4;

const RIGHT: [[f64; 3]; 3] = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];

fn robust_triangle(p: [f64; 3], v: [[f64; 3]; 3]) -> f64 {
    let t = Triangle::new(v.map(DVec3::from_array)).unwrap();
    solid_angle::triangle_signed(DVec3::from_array(p), &t).unwrap()
}

#[test]
fn girard_fine_for_a_large_triangle_wrong_for_a_tiny_one() {
    assert!(
        rel(naive::triangle_girard(A01_P, A01_V), A01) < 1e-14,
        "A01 in f64"
    );
    assert!(
        rel(
            f64::from(naive::triangle_girard(to32(A01_P), A01_V.map(to32))),
            A01
        ) < 1e-6,
        "A01 in f32"
    );
    let g64 = naive::triangle_girard(A04_P, A04_V);
    let g32 = f64::from(naive::triangle_girard(to32(A04_P), A04_V.map(to32)));
    let robust = robust_triangle(A04_P, A04_V);
    assert!(
        rel(robust, A04_SIGNED) < 1e-12,
        "robust VOS is right: {robust:e}"
    );
    assert!(
        rel(g64, A04_SIGNED.abs()) > 0.01,
        "f64 Girard loses the excess: {g64:e}"
    );
    assert!(g32 > 1e6 * A04_SIGNED.abs(), "f32 Girard is noise: {g32:e}");
}

#[test]
fn plain_atan_vos_returns_minus_the_complement_above_the_plane() {
    assert!(
        rel(naive::triangle_vos_atan(A01_P, A01_V), A01) < 1e-14,
        "A01 agrees"
    );
    let p = [0.25, 0.25, 1e-7];
    let naive64 = naive::triangle_vos_atan(p, RIGHT);
    let naive32 = f64::from(naive::triangle_vos_atan(to32(p), RIGHT.map(to32)));
    let robust = robust_triangle(p, RIGHT);
    // Oracle case A07: Ω = −6.28318347658309746 (front side), 2π − |Ω| = 1.8306e−6.
    assert!(
        rel(robust, -6.283_183_476_583_098) < 1e-15,
        "robust {robust}"
    );
    assert!(
        rel(naive64, 1.830_596_489_016_494_7e-6) < 1e-9,
        "plain atan gives +complement: {naive64:e}"
    );
    assert!(
        rel(naive32, 1.830_596_489_016_494_7e-6) < 1e-6,
        "f32 too: {naive32:e}"
    );
    assert!(
        (naive64 - robust - TAU).abs() < 1e-12,
        "the naive value is the robust one shifted by 2π"
    );
}

#[test]
fn unit_vector_vos_loses_digits_for_the_tiny_far_triangle() {
    let n64 = naive::triangle_vos_atan(A04_P, A04_V);
    let n32 = f64::from(naive::triangle_vos_atan(to32(A04_P), A04_V.map(to32)));
    let robust = robust_triangle(A04_P, A04_V);
    assert!(rel(robust, A04_SIGNED) < 1e-12, "robust {robust:e}");
    let e64 = rel(n64, A04_SIGNED);
    assert!(
        e64 > 1e-4 && e64 < 1e-2,
        "f64 unit-vector VOS is off by {e64:e}"
    );
    assert!(rel(n32, A04_SIGNED) > 0.1, "f32 unit-vector VOS: {n32:e}");
}

/// Robust on-axis disk, 2πR²/(s(s + d)).
fn disk_exact(d: f64, r: f64) -> f64 {
    let s = d.hypot(r);
    TAU * r * r / (s * (s + d))
}

#[test]
fn on_axis_disk_formula_cancels_far_away() {
    let disk = steradian::geometry::Disk::new(DVec3::ZERO, DVec3::Z, 1.0).unwrap();
    for d in [0.5, 1.0, 2.0] {
        let robust = solid_angle::disk(DVec3::new(0.0, 0.0, d), &disk).unwrap();
        assert!(rel(robust, disk_exact(d, 1.0)) < 1e-15, "robust at {d}");
        assert!(
            rel(naive::disk_on_axis(d, 1.0), robust) < 1e-14,
            "f64 fine at {d}"
        );
        assert!(
            rel(f64::from(naive::disk_on_axis(d as f32, 1.0)), robust) < 1e-6,
            "f32 fine at {d}"
        );
    }
    let far = |d: f64| solid_angle::disk(DVec3::new(0.0, 0.0, d), &disk).unwrap();
    assert!(rel(far(1e4), disk_exact(1e4, 1.0)) < 1e-15, "robust far");
    let z = naive::disk_on_axis(1e4_f32, 1.0);
    assert!(z.abs() < f32::MIN_POSITIVE, "f32 at 1e4 R gives 0: {z:e}");
    let e = rel(f64::from(naive::disk_on_axis(1e3_f32, 1.0)), far(1e3));
    assert!(e > 0.01, "f32 at 1e3 R off by {e:e}");
    let e = rel(naive::disk_on_axis(1e6, 1.0), far(1e6));
    assert!(e > 1e-5, "f64 at 1e6 R off by {e:e}");
}

#[test]
fn sphere_cap_formula_cancels_far_away() {
    let s = Sphere::new(DVec3::ZERO, 1.0).unwrap();
    let robust = |d: f64| solid_angle::sphere(DVec3::new(d, 0.0, 0.0), &s).unwrap();
    // d = 2: 2π(1 − √3/2).
    let exact2 = TAU * (1.0 - 3f64.sqrt() / 2.0);
    assert!(rel(robust(2.0), exact2) < 1e-15, "robust at 2R");
    assert!(
        rel(naive::sphere(2.0, 1.0), exact2) < 1e-14,
        "f64 fine at 2R"
    );
    assert!(
        rel(f64::from(naive::sphere(2.0_f32, 1.0)), exact2) < 1e-6,
        "f32 fine at 2R"
    );
    // d = 1e4 R: Ω = 2π·x/(1 + √(1 − x)), x = 1e−8, ≈ π·1e−8.
    let w = robust(1e4);
    assert!(
        rel(w, PI * 1e-8 * (1.0 + 2.5e-9)) < 1e-15,
        "robust at 1e4 R: {w:e}"
    );
    let n32 = f64::from(naive::sphere(1e4_f32, 1.0));
    assert!(
        rel(n32, w) > 0.1,
        "f32 at 1e4 R is off by more than 10 %: {n32:e}"
    );
    // Oracle case D02 (d = 1e6 R): 3.14159265359057864e−12; naive f64 is 8.9e−5 off.
    let e = rel(naive::sphere(1e6, 1.0), 3.141_592_653_590_578_7e-12);
    assert!(e > 5e-5 && e < 2e-4, "f64 at 1e6 R off by {e:e}");
}

/// Howell's factor from an element to a perpendicular rectangle (the element's plane
/// contains the rectangle's edge b, the element is opposite one end of it at distance c,
/// height a): F = [atan(1/Y) − Y/√(X²+Y²)·atan(1/√(X²+Y²))]/(2π), X = a/b, Y = c/b.
fn howell_perpendicular(a: f64, b: f64, c: f64) -> f64 {
    let (x, y) = (a / b, c / b);
    let r = x.hypot(y);
    ((1.0 / y).atan() - y / r * (1.0 / r).atan()) / TAU
}

#[test]
fn lambert_without_clipping_fails_for_a_straddling_rectangle() {
    let upper = [
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [1.0, 1.0, 1.0],
        [1.0, 0.0, 1.0],
    ];
    let straddling = [
        [1.0, 0.0, -1.0],
        [1.0, 1.0, -1.0],
        [1.0, 1.0, 1.0],
        [1.0, 0.0, 1.0],
    ];
    let n = [0.0, 0.0, 1.0];
    let exact = PI * howell_perpendicular(1.0, 1.0, 1.0);
    assert!(rel(exact, 0.175_094_1) < 1e-6, "Howell value {exact}");
    let e_upper = naive::polygon_irradiance_lambert([0.0; 3], n, &upper, 1.0);
    assert!(
        rel(e_upper, exact) < 1e-14,
        "above the horizon it is exact: {e_upper}"
    );
    let e = naive::polygon_irradiance_lambert([0.0; 3], n, &straddling, 1.0);
    assert!(
        e.abs() < 1e-15,
        "unclipped straddling rectangle gives 0: {e:e}"
    );
}

/// E of a unit square centred on the normal at height h: 4× Howell's corner factor with
/// A = B = 1/(2h), F = [A/√(1+A²)·atan(B/√(1+A²)) + B/√(1+B²)·atan(A/√(1+B²))]/(2π).
fn square_on_axis(h: f64) -> f64 {
    let a = 0.5 / h;
    let s = (1.0 + a * a).sqrt();
    PI * 4.0 * (2.0 * a / s * (a / s).atan()) / TAU
}

#[test]
fn lambert_with_acos_loses_digits_for_a_far_square_in_f32() {
    assert!(
        rel(square_on_axis(1.0), 0.752_274_688_454_107) < 1e-15,
        "reference"
    );
    let n = [0.0, 0.0, 1.0];
    let square = |h: f64| {
        [
            [-0.5, -0.5, h],
            [0.5, -0.5, h],
            [0.5, 0.5, h],
            [-0.5, 0.5, h],
        ]
    };
    let e64 = naive::polygon_irradiance_lambert([0.0; 3], n, &square(1.0), 1.0);
    assert!(rel(e64, square_on_axis(1.0)) < 1e-14, "f64 at h = 1");
    let e32 = naive::polygon_irradiance_lambert([0.0_f32; 3], to32(n), &square(1.0).map(to32), 1.0);
    assert!(
        rel(f64::from(e32), square_on_axis(1.0)) < 1e-6,
        "f32 at h = 1"
    );
    let e32 = naive::polygon_irradiance_lambert([0.0_f32; 3], to32(n), &square(1e3).map(to32), 1.0);
    let err = rel(f64::from(e32), square_on_axis(1e3));
    assert!(err > 0.01, "f32 at h = 1000 off by {err:e}");
    let e64 = naive::polygon_irradiance_lambert([0.0; 3], n, &square(1e3), 1.0);
    let err = rel(e64, square_on_axis(1e3));
    assert!(err > 1e-12 && err < 1e-8, "f64 at h = 1000 off by {err:e}");
}
