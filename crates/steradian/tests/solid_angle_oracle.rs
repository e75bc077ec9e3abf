//! The reference cases of kind `solid_angle_*` (closed forms at 50 digits, checked
//! against an adaptive quadrature of the defining integral), copied here as literals
//! with their case ids. Tolerance: max(1e-12, suggested relative tolerance).

#![allow(clippy::unwrap_used)] // test inputs are constants known to be valid

use steradian::DVec3;
use steradian::geometry::{Disk, Polygon, Sphere, Triangle};
use steradian::solid_angle;

fn v(x: [f64; 3]) -> DVec3 {
    DVec3::from_array(x)
}

fn check(id: &str, got: f64, want: f64, suggested_rel_tol: f64) {
    let tol = suggested_rel_tol.max(1e-12);
    let rel = ((got - want) / want).abs();
    assert!(
        rel <= tol,
        "{id}: got {got:e}, want {want:e}, rel {rel:e} > {tol:e}"
    );
}

#[test]
fn a01_generic_triangle() {
    let t = Triangle::new([v([1.0, 0.0, 0.0]), v([0.0, 1.0, 0.0]), v([0.0, 0.0, 1.0])]).unwrap();
    let p = v([0.1, -0.2, 0.3]);
    check(
        "A01",
        solid_angle::triangle(p, &t).unwrap(),
        1.600_435_230_584_562_4,
        1e-12,
    );
    check(
        "A01 signed",
        solid_angle::triangle_signed(p, &t).unwrap(),
        1.600_435_230_584_562_4,
        1e-12,
    );
}

#[test]
fn a04_tiny_far_triangle() {
    let t = Triangle::new([
        v([
            481.500_057_734_329_8,
            597.749_999_845_201_6,
            640.749_999_762_238_1,
        ]),
        v([
            481.499_971_132_835_07,
            597.749_958_175_613,
            640.750_027_399_649_1,
        ]),
        v([
            481.499_971_132_835_07,
            597.750_041_979_185_4,
            640.749_972_838_112_7,
        ]),
    ])
    .unwrap();
    let p = v([1.5, -2.25, 0.75]);
    let tol = 1.931_684_710_593_400_2e-7;
    check(
        "A04",
        solid_angle::triangle(p, &t).unwrap(),
        3.750_151_544_767_609_6e-15,
        tol,
    );
    check(
        "A04 signed",
        solid_angle::triangle_signed(p, &t).unwrap(),
        -3.750_151_544_767_609_6e-15,
        tol,
    );
}

#[test]
fn a07_near_plane_inside() {
    let t = Triangle::new([v([0.0, 0.0, 0.0]), v([1.0, 0.0, 0.0]), v([0.0, 1.0, 0.0])]).unwrap();
    let p = v([0.25, 0.25, 1e-7]);
    let w = solid_angle::triangle_signed(p, &t).unwrap();
    check("A07 signed", w, -6.283_183_476_583_098, 1e-12);
    check(
        "A07",
        solid_angle::triangle(p, &t).unwrap(),
        6.283_183_476_583_098,
        1e-12,
    );
    // The complement 2π − Ω = 1.83059648901649461e-6: 2π − Ω formed in f64 carries the
    // rounding of Ω (half an ulp of 2π, 4.4e-16) and of 2π itself.
    let complement = std::f64::consts::TAU - w.abs();
    assert!(
        (complement - 1.830_596_489_016_494_7e-6).abs() < 2e-15,
        "A07 complement {complement:e}"
    );
}

#[test]
fn b01_onaxis_rectangle() {
    let q = Polygon::new(vec![
        v([-1.0, -0.5, 1.0]),
        v([1.0, -0.5, 1.0]),
        v([1.0, 0.5, 1.0]),
        v([-1.0, 0.5, 1.0]),
    ])
    .unwrap();
    let w = solid_angle::polygon(DVec3::ZERO, &q).unwrap();
    check("B01", w, 1.287_002_217_586_568_7, 1e-12);
    // The same vertices as a Rectangle.
    let r = steradian::geometry::Rectangle::new(
        v([-1.0, -0.5, 1.0]),
        [v([2.0, 0.0, 0.0]), v([0.0, 1.0, 0.0])],
    )
    .unwrap();
    check(
        "B01 rectangle",
        solid_angle::rectangle(DVec3::ZERO, &r).unwrap(),
        1.287_002_217_586_568_7,
        1e-12,
    );
}

#[test]
fn b04_offaxis_foot_inside() {
    let q = Polygon::new(vec![
        v([-0.5, -1.0, 1.5]),
        v([2.5, -1.0, 1.5]),
        v([2.5, 0.25, 1.5]),
        v([-0.5, 0.25, 1.5]),
    ])
    .unwrap();
    check(
        "B04",
        solid_angle::polygon(DVec3::ZERO, &q).unwrap(),
        0.865_481_444_791_999,
        1e-12,
    );
}

#[test]
fn c01_onaxis_disk() {
    let d = Disk::new(DVec3::ZERO, v([0.0, 0.0, 1.0]), 1.0).unwrap();
    check(
        "C01",
        solid_angle::disk(v([0.0, 0.0, 1.0]), &d).unwrap(),
        1.840_302_369_021_220_1,
        1e-12,
    );
}

#[test]
fn c04_offaxis_inside_disk() {
    let d = Disk::new(DVec3::ZERO, v([0.0, 0.0, 1.0]), 1.0).unwrap();
    check(
        "C04",
        solid_angle::disk(v([0.5, 0.0, 0.5]), &d).unwrap(),
        3.102_221_066_958_667_6,
        1e-12,
    );
}

#[test]
fn d01_sphere_basic() {
    let s = Sphere::new(DVec3::ZERO, 1.0).unwrap();
    check(
        "D01",
        solid_angle::sphere(v([0.0, 0.0, 2.0]), &s).unwrap(),
        0.841_787_214_476_932_9,
        1e-12,
    );
}

#[test]
fn d02_sphere_far() {
    let s = Sphere::new(DVec3::ZERO, 1.0).unwrap();
    check(
        "D02",
        solid_angle::sphere(v([1e6, 0.0, 0.0]), &s).unwrap(),
        3.141_592_653_590_578_7e-12,
        1e-12,
    );
}
