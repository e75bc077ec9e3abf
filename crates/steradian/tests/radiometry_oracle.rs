//! Irradiance against the reference cases (values copied with their case ids) and the
//! closed forms of Howell's catalogue of configuration factors, written out here.

use std::f64::consts::PI;
use steradian::DVec3;
use steradian::geometry::{Disk, Polygon, Receiver, Rectangle, Shape, Sphere, Triangle};
use steradian::radiometry::{
    Emitter, Sky, SkyModel, disk_irradiance, emitter_irradiance, method, polygon_irradiance,
    sky_irradiance, sky_radiance, sphere_irradiance,
};

fn v(x: f64, y: f64, z: f64) -> DVec3 {
    DVec3::new(x, y, z)
}

fn rec(p: DVec3, n: DVec3) -> Receiver {
    Receiver::new(p, n).expect("valid receiver")
}

/// Relative check with tolerance max(1e-12, tol) (absolute where `want` is 0).
fn close(got: f64, want: f64, tol: f64, what: &str) {
    let tol = tol.max(1e-12);
    let err = if want == 0.0 {
        got.abs()
    } else {
        ((got - want) / want).abs()
    };
    assert!(
        err <= tol,
        "{what}: got {got:e}, want {want:e}, error {err:e} > {tol:e}"
    );
}

fn poly_e(r: &Receiver, verts: &[DVec3], two_sided: bool) -> f64 {
    polygon_irradiance(r, verts, 1.0, two_sided).expect("polygon irradiance")
}

fn reversed(verts: &[DVec3]) -> Vec<DVec3> {
    verts.iter().rev().copied().collect()
}

// ---------------------------------------------------------------- oracle cases

#[test]
fn f01_parallel_corner() {
    let r = rec(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0));
    let q = [
        v(0.0, 0.0, 1.0),
        v(1.0, 0.0, 1.0),
        v(1.0, 2.0, 1.0),
        v(0.0, 2.0, 1.0),
    ];
    let want = 0.525_824_101_541_546_9; // F01 value
    close(poly_e(&r, &q, true), want, 1e-12, "F01 two-sided");
    close(poly_e(&r, &reversed(&q), true), want, 1e-12, "F01 reversed");
    // point_side = back: a one-sided emitter with this order sends nothing to P.
    assert!(poly_e(&r, &q, false) == 0.0, "F01 one-sided, back");
    close(
        poly_e(&r, &reversed(&q), false),
        want,
        1e-12,
        "F01 one-sided, front",
    );
    let rect =
        Rectangle::new(v(0.0, 0.0, 1.0), [v(1.0, 0.0, 0.0), v(0.0, 2.0, 0.0)]).expect("rectangle");
    let em = Emitter::new(Shape::Rectangle(rect), 1.0, true).expect("emitter");
    close(
        emitter_irradiance(&r, &em).expect("E"),
        want,
        1e-12,
        "F01 emitter",
    );
    assert_eq!(method(em.shape()), "lambert-clipped", "method name");
}

#[test]
fn f03_perpendicular() {
    let r = rec(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0));
    let q = [
        v(0.5, 0.0, 0.0),
        v(0.5, 2.0, 0.0),
        v(0.5, 2.0, 1.0),
        v(0.5, 0.0, 1.0),
    ];
    let want = 0.425_649_352_551_595_9; // F03 value
    close(poly_e(&r, &q, true), want, 1e-12, "F03 two-sided");
    close(poly_e(&r, &reversed(&q), true), want, 1e-12, "F03 reversed");
    assert!(poly_e(&r, &q, false) == 0.0, "F03 one-sided, back");
    close(
        poly_e(&r, &reversed(&q), false),
        want,
        1e-12,
        "F03 one-sided, front",
    );
}

#[test]
fn f05_coaxial_disk() {
    let r = rec(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0));
    let want = 0.628_318_530_717_958_6; // F05 value, pi/5
    let d = Disk::new(v(0.0, 0.0, 2.0), v(0.0, 0.0, -1.0), 1.0).expect("disk");
    close(
        disk_irradiance(&r, &d, 1.0, true).expect("E"),
        want,
        1e-12,
        "F05",
    );
    // The disk normal -z points toward P: front side.
    close(
        disk_irradiance(&r, &d, 1.0, false).expect("E"),
        want,
        1e-12,
        "F05 one-sided front",
    );
    let back = Disk::new(v(0.0, 0.0, 2.0), v(0.0, 0.0, 1.0), 1.0).expect("disk");
    close(
        disk_irradiance(&r, &back, 1.0, true).expect("E"),
        want,
        1e-12,
        "F05 flipped, two-sided",
    );
    assert!(
        disk_irradiance(&r, &back, 1.0, false).expect("E") == 0.0,
        "F05 one-sided back"
    );
    let em = Emitter::new(Shape::Disk(d), 1.0, true).expect("emitter");
    close(
        emitter_irradiance(&r, &em).expect("E"),
        want,
        1e-12,
        "F05 emitter",
    );
    assert_eq!(method(em.shape()), "disk-contour", "method name");
}

#[test]
fn f07_sphere_facing() {
    let r = rec(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0));
    let s = Sphere::new(v(0.0, 0.0, 3.0), 1.0).expect("sphere");
    let want = 0.349_065_850_398_865_9; // F07 value, pi/9
    close(
        sphere_irradiance(&r, &s, 1.0).expect("E"),
        want,
        1e-12,
        "F07",
    );
    let em = Emitter::new(Shape::Sphere(s), 1.0, false).expect("emitter");
    close(
        emitter_irradiance(&r, &em).expect("E"),
        want,
        1e-12,
        "F07 sphere ignores two_sided",
    );
    assert_eq!(method(em.shape()), "sphere-cap-horizon", "method name");
}

#[test]
fn f09_sphere_tilt80_partial() {
    let r = rec(
        v(0.0, 0.0, 0.0),
        v(0.984_807_753_012_208, 0.0, 0.173_648_177_666_930_41),
    );
    let s = Sphere::new(v(0.0, 0.0, 2.0), 1.0).expect("sphere");
    let want = 0.171_831_975_127_395_68; // F09 value
    close(
        sphere_irradiance(&r, &s, 1.0).expect("E"),
        want,
        1e-12,
        "F09",
    );
}

#[test]
fn f13_quad_straddling() {
    let r = rec(
        v(
            0.188_893_611_710_611_86,
            0.057_901_484_087_419_325,
            0.116_045_773_707_597_5,
        ),
        v(
            0.554_361_571_644_442_3,
            -0.021_834_056_413_734_725,
            0.831_989_496_246_452_5,
        ),
    );
    let q = [
        v(
            -1.029_322_092_783_472_5,
            -0.909_270_719_993_505_1,
            0.061_014_646_359_260_85,
        ),
        v(
            1.155_954_532_038_377_5,
            -0.644_629_612_244_847_7,
            -0.594_829_204_794_950_4,
        ),
        v(
            1.468_089_089_085_585,
            1.022_671_941_962_832_7,
            0.262_595_745_643_044_1,
        ),
        v(
            -0.717_187_535_736_265_1,
            0.758_030_834_214_175_6,
            0.918_439_596_797_255_2,
        ),
    ];
    let want = 2.883_934_913_087_017; // F13 value
    close(poly_e(&r, &q, true), want, 1e-12, "F13");
    close(poly_e(&r, &reversed(&q), true), want, 1e-12, "F13 reversed");
    assert!(poly_e(&r, &q, false) == 0.0, "F13 one-sided, back");
    close(
        poly_e(&r, &reversed(&q), false),
        want,
        1e-12,
        "F13 one-sided, front",
    );
    // The same quad as a validated polygon through the emitter path.
    let p = Polygon::new(q.to_vec()).expect("polygon");
    let em = Emitter::new(Shape::Polygon(p), 1.0, true).expect("emitter");
    close(
        emitter_irradiance(&r, &em).expect("E"),
        want,
        1e-12,
        "F13 emitter",
    );
}

#[test]
fn g01_g03_g04_skies() {
    let uniform = Sky::new(SkyModel::Uniform, 1.0).expect("sky");
    close(
        sky_irradiance(&uniform),
        PI, // G01 value 3.141592653589793 = pi
        1e-12,
        "G01",
    );
    let cos = Sky::new(SkyModel::CosTheta, 1.0).expect("sky");
    close(sky_irradiance(&cos), 2.094_395_102_393_195_7, 1e-12, "G03");
    let cap = Sky::new(SkyModel::Cap { half_angle: 0.3 }, 1.0).expect("sky");
    close(sky_irradiance(&cap), 0.274_362_174_521_766_64, 1e-12, "G04");
    // A cap wider than the hemisphere is cut at the horizon.
    let wide = Sky::new(SkyModel::Cap { half_angle: 2.0 }, 2.5).expect("sky");
    close(
        sky_irradiance(&wide),
        2.5 * PI,
        1e-15,
        "cap beyond the horizon",
    );
    let half = Sky::new(
        SkyModel::Cap {
            half_angle: PI / 2.0,
        },
        1.0,
    )
    .expect("sky");
    close(sky_irradiance(&half), PI, 1e-15, "cap at the horizon");
    // Sky radiance: zero below the horizon, the model above.
    close(sky_radiance(&cos, 0.25), 0.25, 1e-15, "cos model");
    assert!(sky_radiance(&cos, -0.25) == 0.0, "below the horizon");
    close(
        sky_radiance(&wide, 1e-6),
        2.5,
        1e-15,
        "wide cap at the horizon",
    );
    assert!(sky_radiance(&uniform, f64::NAN) == 0.0, "NaN direction");
}

// ------------------------------------------------------- Howell's closed forms

/// Howell B: element to a parallel rectangle a × b at distance c, normal through a corner.
fn howell_parallel_corner(a: f64, b: f64, c: f64) -> f64 {
    let (x, y) = (a / c, b / c);
    let (sx, sy) = ((1.0 + x * x).sqrt(), (1.0 + y * y).sqrt());
    (x / sx * (y / sx).atan() + y / sy * (x / sy).atan()) / (2.0 * PI)
}

/// Howell B: element to a perpendicular rectangle (edge b in the element plane, height a,
/// element opposite one end of b at distance c).
fn howell_perpendicular(a: f64, b: f64, c: f64) -> f64 {
    let (x, y) = (a / b, c / b);
    let s = x.hypot(y);
    ((1.0 / y).atan() - y / s * (1.0 / s).atan()) / (2.0 * PI)
}

/// Howell B: element to a parallel disk of radius r at distance h, axis offset l,
/// F = ½[1 − a/√b] with a = h² + l² − r², b = (h² + l² + r²)² − 4l²r². Where a > 0 the
/// difference cancels; there it is written as 2r²h²/(√b(√b + a)) (b − a² = 4r²h²).
fn howell_parallel_disk(r: f64, h: f64, l: f64) -> f64 {
    let s = h * h + l * l + r * r;
    let a = h * h + l * l - r * r;
    let sb = (s * s - 4.0 * l * l * r * r).sqrt();
    if a > 0.0 {
        2.0 * r * r * h * h / (sb * (sb + a))
    } else {
        0.5 * (1.0 - a / sb)
    }
}

/// The condition number of Lambert's sum for a polygon wholly above the horizon,
/// Σ Γᵢ |n·ûᵢ| / |Σ Γᵢ n·ûᵢ|: the accuracy floor of the formula in binary64 is about
/// this times the unit roundoff (thin polygons near the horizon cancel).
fn lambert_condition(r: &Receiver, verts: &[DVec3]) -> f64 {
    let (mut sum, mut abs) = (0.0, 0.0);
    for i in 0..verts.len() {
        let a = verts[i] - r.point();
        let b = verts[(i + 1) % verts.len()] - r.point();
        let c = a.cross(b);
        let t = c.length().atan2(a.dot(b)) * r.normal().dot(c) / c.length();
        sum += t;
        abs += t.abs();
    }
    abs / sum.abs()
}

/// Howell B: element to a sphere, textbook form (asin / acos).
fn howell_sphere(h_ratio: f64, theta: f64) -> f64 {
    let c = theta.cos();
    if c >= 1.0 / h_ratio {
        return c / (h_ratio * h_ratio);
    }
    if c <= -1.0 / h_ratio {
        return 0.0;
    }
    let x = (h_ratio * h_ratio - 1.0).sqrt();
    let s = theta.sin();
    0.5 - (x / (h_ratio * s)).asin() / PI
        + (c * (-x * c / s).acos() - x * (1.0 - h_ratio * h_ratio * c * c).sqrt())
            / (PI * h_ratio * h_ratio)
}

#[test]
fn howell_parallel_rectangle_through_a_corner() {
    let r = rec(DVec3::ZERO, DVec3::Z);
    for &(a, b, c) in &[
        (1.0, 2.0, 1.0),
        (0.3, 5.0, 2.0),
        (10.0, 10.0, 0.1),
        (1e-3, 2e-3, 1.0),
    ] {
        let q = [v(0.0, 0.0, c), v(a, 0.0, c), v(a, b, c), v(0.0, b, c)];
        close(
            poly_e(&r, &q, true),
            PI * howell_parallel_corner(a, b, c),
            1e-13,
            &format!("parallel corner a={a} b={b} c={c}"),
        );
    }
    // Four corner rectangles make a centred one (superposition, another Howell form).
    let q = [
        v(-1.0, -0.5, 1.5),
        v(1.0, -0.5, 1.5),
        v(1.0, 0.5, 1.5),
        v(-1.0, 0.5, 1.5),
    ];
    close(
        poly_e(&r, &q, true),
        4.0 * PI * howell_parallel_corner(1.0, 0.5, 1.5),
        1e-13,
        "centred rectangle",
    );
}

#[test]
fn howell_perpendicular_rectangle() {
    let r = rec(DVec3::ZERO, DVec3::Z);
    for &(a, b, c) in &[
        (1.0, 2.0, 0.5),
        (3.0, 0.5, 0.1),
        (0.2, 1.0, 2.0),
        (50.0, 1.0, 1.0),
    ] {
        let q = [v(c, 0.0, 0.0), v(c, b, 0.0), v(c, b, a), v(c, 0.0, a)];
        close(
            poly_e(&r, &q, true),
            PI * howell_perpendicular(a, b, c),
            1e-13,
            &format!("perpendicular a={a} b={b} c={c}"),
        );
        // The same rectangle extended below the horizon: clipping gives the same value.
        let q = [v(c, 0.0, -a), v(c, b, -a), v(c, b, a), v(c, 0.0, a)];
        close(
            poly_e(&r, &q, true),
            PI * howell_perpendicular(a, b, c),
            1e-13,
            &format!("perpendicular extended below a={a} b={b} c={c}"),
        );
    }
}

#[test]
fn perpendicular_sliver_near_the_horizon() {
    // a = 0.01, b = 1, c = 2: both Howell's form and Lambert's sum cancel here. Reference:
    // Howell's form evaluated at 50 digits; tolerance from the condition number of the sum.
    let r = rec(DVec3::ZERO, DVec3::Z);
    let q = [
        v(2.0, 0.0, 0.0),
        v(2.0, 1.0, 0.0),
        v(2.0, 1.0, 0.01),
        v(2.0, 0.0, 0.01),
    ];
    let want = 5.397_671_350_513_47e-6;
    let cond = lambert_condition(&r, &q);
    assert!(cond > 1e4, "the case is ill-conditioned ({cond})");
    close(
        poly_e(&r, &q, true),
        want,
        16.0 * f64::EPSILON * cond,
        "sliver",
    );
}

#[test]
fn howell_parallel_offset_disk() {
    let r = rec(DVec3::ZERO, DVec3::Z);
    for &(rad, h, l) in &[
        (1.0, 2.0, 0.0),
        (1.0, 1.0, 0.5),
        (1.0, 0.5, 1.0),
        (0.5, 1.0, 3.0),
        (2.0, 1e-3, 1.0),
        (1.0, 1e-2, 1.5),
        (1e-4, 1.0, 1e-6),
        (1.0, 3.0, 1e-9),
    ] {
        let d = Disk::new(v(l, 0.0, h), DVec3::Z, rad).expect("disk");
        close(
            disk_irradiance(&r, &d, 1.0, true).expect("E"),
            PI * howell_parallel_disk(rad, h, l),
            1e-12,
            &format!("parallel disk r={rad} h={h} l={l}"),
        );
    }
    // Coaxial: E = pi L R^2/(h^2+R^2), L = 2.
    let d = Disk::new(v(0.0, 0.0, 3.0), DVec3::Z, 1.5).expect("disk");
    close(
        disk_irradiance(&r, &d, 2.0, true).expect("E"),
        2.0 * PI * 2.25 / (9.0 + 2.25),
        1e-14,
        "coaxial",
    );
}

#[test]
fn howell_sphere_cases() {
    // Sphere R = 1 at distance 2 along +z; receiver normal tilted by theta in the x-z plane.
    let s = Sphere::new(v(0.0, 0.0, 2.0), 1.0).expect("sphere");
    for deg in [
        0.0_f64, 30.0, 59.0, 61.0, 80.0, 90.0, 100.0, 110.0, 121.0, 130.0, 180.0,
    ] {
        let th = deg.to_radians();
        let r = rec(DVec3::ZERO, v(th.sin(), 0.0, th.cos()));
        close(
            sphere_irradiance(&r, &s, 1.0).expect("E"),
            PI * howell_sphere(2.0, th),
            1e-12,
            &format!("sphere tilt {deg} deg"),
        );
    }
    // 119 deg: nearly set, the textbook form cancels; Howell's form at 50 digits.
    let th = 119.0_f64.to_radians();
    let r = rec(DVec3::ZERO, v(th.sin(), 0.0, th.cos()));
    close(
        sphere_irradiance(&r, &s, 1.0).expect("E"),
        2.288_233_980_546_092_6e-5,
        1e-12,
        "sphere tilt 119 deg",
    );
    // Wholly below the horizon: exactly 0.
    let r = rec(DVec3::ZERO, v(0.0, 0.0, -1.0));
    assert!(sphere_irradiance(&r, &s, 1.0).expect("E") == 0.0, "behind");
    // Tangent to the horizon from above: h = R, F = cos(theta)/H^2 = (1/2)/4.
    let r = rec(DVec3::ZERO, v(3.0_f64.sqrt(), 0.0, 1.0));
    close(
        sphere_irradiance(&r, &s, 1.0).expect("E"),
        PI / 8.0,
        1e-14,
        "tangent above",
    );
    // Tangent from below: h = -R, F = 0.
    let r = rec(DVec3::ZERO, v(3.0_f64.sqrt(), 0.0, -1.0));
    assert!(
        sphere_irradiance(&r, &s, 1.0).expect("E").abs() < 1e-16,
        "tangent below"
    );
    // Inside or on the sphere: an error naming the point.
    let inside = rec(v(0.0, 0.0, 1.5), DVec3::Z);
    let e = sphere_irradiance(&inside, &s, 1.0).expect_err("inside");
    assert_eq!(e.to_string(), "point: inside the sphere", "message");
    // On the surface (touching is legal) the sphere fills the half space on its side:
    // with the horizon a lune of E⊥ = π (1 + n·a)/2, a the unit direction to the centre.
    let on = rec(v(0.0, 0.0, 1.0), -DVec3::Z);
    assert!(
        sphere_irradiance(&on, &s, 1.0).expect("E").abs() < 1e-16,
        "on the surface, facing away"
    );
    let facing = rec(v(0.0, 0.0, 1.0), DVec3::Z);
    let e = sphere_irradiance(&facing, &s, 1.0).expect("E");
    assert!(
        (e - std::f64::consts::PI).abs() < 1e-15,
        "on the surface, facing it: {e}"
    );
}

#[test]
fn sun_from_one_au() {
    // The Sun (R = 6.957e8 m) at 1 au (1.495978707e11 m), facing: E = pi L (R/d)^2 exactly
    // in the facing branch; Lambert for an equal-area far square agrees to its own O((R/d)^2).
    let (rs, au) = (6.957e8, 1.495_978_707e11);
    let s = Sphere::new(v(0.0, 0.0, au), rs).expect("sphere");
    let r = rec(DVec3::ZERO, DVec3::Z);
    close(
        sphere_irradiance(&r, &s, 1.0).expect("E"),
        PI * (rs / au) * (rs / au),
        1e-14,
        "sun",
    );
}

#[test]
fn triangle_emitter_and_errors() {
    let r = rec(DVec3::ZERO, DVec3::Z);
    // A right triangle with its right angle on the axis is half of a corner rectangle
    // only for a = b by symmetry: the corner square splits into two congruent triangles.
    let t = Triangle::new([v(0.0, 0.0, 1.0), v(1.0, 0.0, 1.0), v(1.0, 1.0, 1.0)]).expect("t");
    let em = Emitter::new(Shape::Triangle(t), 1.0, true).expect("emitter");
    close(
        emitter_irradiance(&r, &em).expect("E"),
        0.5 * PI * howell_parallel_corner(1.0, 1.0, 1.0),
        1e-13,
        "half square",
    );
    let e = polygon_irradiance(&r, &[DVec3::Z, DVec3::X], 1.0, true).expect_err("2 vertices");
    assert_eq!(e.field(), "vertices", "field");
    let e = polygon_irradiance(&r, &[DVec3::Z, DVec3::X, v(f64::NAN, 0.0, 0.0)], 1.0, true)
        .expect_err("NaN vertex");
    assert_eq!(e.field(), "vertices", "field");
    let e = polygon_irradiance(&r, &[DVec3::Z, DVec3::X, DVec3::Y], -1.0, true)
        .expect_err("negative radiance");
    assert_eq!(e.field(), "radiance", "field");
    let d = Disk::new(DVec3::Z, DVec3::Z, 1.0).expect("disk");
    assert!(
        disk_irradiance(&r, &d, f64::INFINITY, true).is_err(),
        "infinite radiance"
    );
    // Coordinates near the top of the range: an error or a finite value, never NaN.
    let big = 1e300;
    let q = [
        v(-big, -big, big),
        v(big, -big, big),
        v(big, big, big),
        v(-big, big, big),
    ];
    let e = polygon_irradiance(&r, &q, 1.0, true);
    assert!(e.is_err() || e.is_ok_and(f64::is_finite), "huge square");
}
