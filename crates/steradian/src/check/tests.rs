//! Correct samplers and estimators pass every check; deliberately buggy ones (a forgotten
//! sinθ, a pdf off by 2, a wrong cosine, …) fail the check that catches them, with a
//! message that says what is wrong.

use super::*;
use crate::estimate::estimators::EstimatorKind;
use crate::geometry::{Disk, Rectangle, Shape, Sphere, Triangle};
use crate::math::Portable as _;
use crate::sampling::DirectionSample;
use crate::sampling::area::{
    AreaSample, disk_pdf, rectangle_pdf, sample_disk, sample_rectangle, sample_sphere,
    sample_triangle, sphere_pdf, triangle_pdf,
};
use crate::sampling::points::PointSet;
use crate::sampling::warps::{
    Cone, cosine_hemisphere_pdf, sample_cosine_hemisphere, sample_uniform_hemisphere,
    sample_uniform_sphere, uniform_hemisphere_pdf, uniform_sphere_pdf,
};
use crate::scene::Scene;
use glam::DVec3;
use std::f64::consts::{FRAC_1_PI, FRAC_PI_2, PI, TAU};

const N: u64 = 40_000;

fn polar(theta: f64, phi: f64) -> DVec3 {
    let (st, ct) = theta.sin_cos_p();
    let (sp, cp) = phi.sin_cos_p();
    DVec3::new(st * cp, st * sp, ct)
}

fn fails(r: Result<SamplerReport, CheckFailure>, check: &str, words: &str) {
    let e = r.expect_err("the buggy sampler must fail");
    assert_eq!(e.check, check, "{e}");
    assert!(e.message.contains(words), "expected \"{words}\" in: {e}");
}

#[test]
fn library_direction_samplers_pass() {
    let cos = (sample_cosine_hemisphere, cosine_hemisphere_pdf);
    let r = check_direction_sampler(&cos, Directions::Hemisphere, N, 1).expect("cosine");
    assert!((r.pdf_integral - 1.0).abs() < 1e-6, "{r:?}");
    let uni = (sample_uniform_hemisphere, uniform_hemisphere_pdf);
    check_direction_sampler(&uni, Directions::Hemisphere, N, 2).expect("uniform hemisphere");
    let sph = (sample_uniform_sphere, |_d: DVec3| uniform_sphere_pdf());
    check_direction_sampler(&sph, Directions::Sphere, N, 3).expect("sphere");
    let cone = Cone::new(0.3).expect("cone");
    check_direction_sampler(&cone, Directions::Cone(cone), N, 4).expect("cone");
}

#[test]
fn forgotten_sin_theta_in_the_sampler_fails_chi2_near_the_axis() {
    // θ uniform in [0, π/2] while claiming the uniform-hemisphere pdf 1/(2π).
    let bad = (
        |u: [f64; 2]| DirectionSample {
            dir: polar(FRAC_PI_2 * u[0], TAU * u[1]),
            pdf: 1.0 / TAU,
        },
        |_d: DVec3| 1.0 / TAU,
    );
    fails(
        check_direction_sampler(&bad, Directions::Hemisphere, N, 5),
        "chi2",
        "forgotten sinθ",
    );
}

#[test]
fn forgotten_sin_theta_in_the_pdf_fails_the_integral() {
    // The (θ, φ) density 1/(π/2 · 2π) taken as a pdf per steradian.
    let pdf = |_d: DVec3| 1.0 / (FRAC_PI_2 * TAU);
    let bad = (
        move |u: [f64; 2]| DirectionSample {
            dir: polar(FRAC_PI_2 * u[0], TAU * u[1]),
            pdf: pdf(DVec3::Z),
        },
        pdf,
    );
    fails(
        check_direction_sampler(&bad, Directions::Hemisphere, N, 6),
        "pdf integral",
        "forgot the sinθ",
    );
}

#[test]
fn pdf_off_by_two_fails_the_integral() {
    let half = |d: DVec3| 0.5 * cosine_hemisphere_pdf(d);
    let bad = (
        move |u: [f64; 2]| {
            let s = sample_cosine_hemisphere(u);
            DirectionSample {
                dir: s.dir,
                pdf: half(s.dir),
            }
        },
        half,
    );
    fails(
        check_direction_sampler(&bad, Directions::Hemisphere, N, 7),
        "pdf integral",
        "factor of 2",
    );
}

#[test]
fn returned_pdf_that_is_not_the_pdf_function_fails() {
    let bad = (
        |u: [f64; 2]| {
            let s = sample_cosine_hemisphere(u);
            DirectionSample {
                dir: s.dir,
                pdf: 2.0 * s.pdf,
            }
        },
        cosine_hemisphere_pdf,
    );
    fails(
        check_direction_sampler(&bad, Directions::Hemisphere, N, 8),
        "pdf agreement",
        "factor of 2",
    );
}

#[test]
fn wrong_cosine_fails_chi2_and_the_two_sample_test() {
    // cosθ = u instead of √u: uniform directions claimed to be cosine-weighted.
    let bad = (
        |u: [f64; 2]| {
            let z = u[0];
            let r = (1.0 - z * z).max(0.0).sqrt();
            let (s, c) = (TAU * u[1]).sin_cos_p();
            let dir = DVec3::new(r * c, r * s, z);
            DirectionSample {
                dir,
                pdf: z * FRAC_1_PI,
            }
        },
        cosine_hemisphere_pdf,
    );
    fails(
        check_direction_sampler(&bad, Directions::Hemisphere, N, 9),
        "chi2",
        "do not follow the pdf",
    );
    let lib = (sample_cosine_hemisphere, cosine_hemisphere_pdf);
    let e = compare_directions(&bad, &lib, Directions::Hemisphere, N, 10).expect_err("differs");
    assert_eq!(e.check, "two-sample", "{e}");
    compare_directions(&lib, &lib, Directions::Hemisphere, N, 11).expect("same sampler");
}

#[test]
fn non_unit_and_outside_directions_fail_the_sample_check() {
    let long = (
        |u: [f64; 2]| {
            let s = sample_cosine_hemisphere(u);
            DirectionSample {
                dir: 2.0 * s.dir,
                pdf: s.pdf,
            }
        },
        cosine_hemisphere_pdf,
    );
    fails(
        check_direction_sampler(&long, Directions::Hemisphere, N, 12),
        "samples",
        "normalise",
    );
    // A sphere sampler checked as a hemisphere one, its pdf restricted to z ≥ 0.
    let out = (
        |u: [f64; 2]| DirectionSample {
            dir: sample_uniform_sphere(u).dir,
            pdf: 1.0 / TAU,
        },
        |_d: DVec3| 1.0 / TAU,
    );
    fails(
        check_direction_sampler(&out, Directions::Hemisphere, N, 13),
        "samples",
        "outside the hemisphere",
    );
}

#[test]
fn area_samplers_pass_and_buggy_ones_fail() {
    let tri = Triangle::new([DVec3::ZERO, 2.0 * DVec3::X, DVec3::new(0.5, 1.0, 0.3)]).expect("tri");
    let shape: Shape = tri.into();
    let good = (|u| sample_triangle(u, &tri), |_x| triangle_pdf(&tri));
    check_area_sampler(&good, &shape, N, 1).expect("library triangle sampler");
    let doubled = (
        |u| {
            let s = sample_triangle(u, &tri);
            AreaSample {
                pdf: 2.0 * s.pdf,
                ..s
            }
        },
        |_x| 2.0 * triangle_pdf(&tri),
    );
    let e = check_area_sampler(&doubled, &shape, N, 2).expect_err("pdf 2/A");
    assert_eq!(e.check, "pdf integral", "{e}");
    assert!(e.message.contains("1/area"), "{e}");

    let disk = Disk::new(DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 1.0, 1.0), 0.7).expect("disk");
    let dshape: Shape = disk.into();
    let good = (|u| sample_disk(u, &disk), |_x| disk_pdf(&disk));
    check_area_sampler(&good, &dshape, N, 3).expect("library disk sampler");
    // r = R u instead of R √u: too many points near the centre.
    let linear = linear_disk_sampler(disk);
    let e = check_area_sampler(&linear, &dshape, N, 4).expect_err("r = R u");
    assert_eq!(e.check, "chi2", "{e}");
    assert!(e.message.contains("R·√u"), "{e}");

    let rect = Rectangle::new(DVec3::ZERO, [DVec3::X, 2.0 * DVec3::Y]).expect("rect");
    let rshape: Shape = rect.into();
    let flipped = (
        |u: [f64; 2]| AreaSample {
            point: rect.corner() + u[0] * rect.edges()[0] + u[1] * rect.edges()[1],
            normal: -rect.normal(),
            pdf: 0.5,
        },
        |_x| 0.5,
    );
    let e = check_area_sampler(&flipped, &rshape, N, 5).expect_err("normal");
    assert!(e.message.contains("unit normal"), "{e}");
    let off = (
        |u: [f64; 2]| AreaSample {
            point: DVec3::new(u[0], 2.0 * u[1], 0.1),
            normal: rect.normal(),
            pdf: 0.5,
        },
        |_x| 0.5,
    );
    let e = check_area_sampler(&off, &rshape, N, 6).expect_err("off the plane");
    assert!(e.message.contains("not on the rectangle"), "{e}");
}

/// The library's own rectangle and sphere samplers pass the checks a course applies to a
/// A buggy disk sampler: r = R·u instead of R·√u, so points crowd the centre.
fn linear_disk_sampler(disk: Disk) -> impl AreaSampler {
    let (a, b) = crate::math::orthonormal_basis(disk.normal());
    (
        move |u: [f64; 2]| {
            let (s, c) = (TAU * u[1]).sin_cos_p();
            AreaSample {
                point: disk.center() + disk.radius() * u[0] * (c * a + s * b),
                normal: disk.normal(),
                pdf: disk_pdf(&disk),
            }
        },
        move |_x| disk_pdf(&disk),
    )
}

/// The two-sample test of area samplers: the disk's r = R·u (points crowd the centre)
/// fails against the library's r = R·√u, an equivalent sampler (u₀ and u₁ swapped, the
/// same uniform distribution) passes, and so does the library against itself.
#[test]
fn area_samplers_compared_with_the_library_two_sample() {
    let disk = Disk::new(DVec3::new(0.0, 0.0, 1.0), DVec3::new(0.0, 1.0, 1.0), 0.7).expect("disk");
    let shape: Shape = disk.into();
    let lib = (|u| sample_disk(u, &disk), |_x| disk_pdf(&disk));
    let swapped = (
        |u: [f64; 2]| sample_disk([u[1], u[0]], &disk),
        |_x| disk_pdf(&disk),
    );
    let p = compare_area_samplers(&swapped, &lib, &shape, N, 11).expect("same distribution");
    assert!(p > 1e-3, "p = {p}");
    let linear = linear_disk_sampler(disk);
    let e = compare_area_samplers(&linear, &lib, &shape, N, 12).expect_err("r = R u");
    assert_eq!(e.check, "two-sample", "{e}");
    assert!(e.message.contains("differ"), "{e}");
    // Points off the shape are counted and named.
    let rect = Rectangle::new(DVec3::ZERO, [DVec3::X, DVec3::Y]).expect("rectangle");
    let rshape: Shape = rect.into();
    let rlib = (|u| sample_rectangle(u, &rect), |_x| rectangle_pdf(&rect));
    let wide = (
        |u: [f64; 2]| sample_rectangle([1.2 * u[0], u[1]], &rect),
        |_x| rectangle_pdf(&rect),
    );
    let e = compare_area_samplers(&wide, &rlib, &rshape, N, 13).expect_err("off the edge");
    assert!(e.message.contains("are not on the rectangle"), "{e}");
    assert!(
        compare_area_samplers(&rlib, &rlib, &rshape, 500, 1).is_err(),
        "n < 1000"
    );
}

/// student's (with the triangle and disk ones above): on a tilted rectangle and an
/// off-centre sphere.
#[test]
fn the_library_rectangle_and_sphere_samplers_pass_the_area_checks() {
    let e1 = DVec3::new(1.0, 0.5, 0.0);
    let e2 = DVec3::new(-0.25, 0.5, 1.5);
    let e2 = e2 - e1 * (e1.dot(e2) / e1.length_squared());
    let rect = Rectangle::new(DVec3::new(0.3, -0.2, 1.0), [e1, 2.0 * e2]).expect("rect");
    let good = (|u| sample_rectangle(u, &rect), |_x| rectangle_pdf(&rect));
    let report = check_area_sampler(&good, &rect.into(), N, 7).expect("library rectangle sampler");
    assert!(report.p_value > 1e-4, "{report:?}");
    let sphere = Sphere::new(DVec3::new(0.5, -1.0, 2.0), 0.8).expect("sphere");
    let good = (|u| sample_sphere(u, &sphere), |_x| sphere_pdf(&sphere));
    let report = check_area_sampler(&good, &sphere.into(), N, 8).expect("library sphere sampler");
    assert!(report.p_value > 1e-4, "{report:?}");
}

/// The unit-square scene's lamp and receiver, for the estimator tests.
fn unit_square_area_estimator(
    cos_o_of: fn(DVec3, DVec3) -> f64,
) -> impl Fn(&[[f64; 2]]) -> f64 + Send + Sync + 'static {
    let scene = Scene::unit_square();
    let r = *scene.receiver();
    let Shape::Rectangle(lamp) = scene.emitters()[0].shape().clone() else {
        unreachable!("the unit square is a rectangle")
    };
    move |u: &[[f64; 2]]| {
        let [a, b] = lamp.edges();
        let x = lamp.corner() + u[0][0] * a + u[0][1] * b;
        let d = x - r.point();
        let cos_i = r.normal().dot(d).max(0.0) / d.length();
        cos_i * cos_o_of(lamp.normal(), d) * lamp.area() / d.length_squared()
    }
}

#[test]
fn estimators_right_and_wrong() {
    let scene = Scene::unit_square();
    let exact = 0.752_274_688_454_107;
    let right = unit_square_area_estimator(|n, d| n.dot(-d).abs() / d.length());
    let r = compare_per_sample(&scene, EstimatorKind::Area, &right).expect("right estimator");
    assert!(r.max_rel_diff < 1e-12, "{r:?}");
    let est: Estimate = PointSet::Random
        .points(3)
        .take(50_000)
        .map(|u| right(&[u]))
        .collect();
    check_estimate(&est, exact, 4.0, None).expect("unbiased");

    // Wrong cosine: cosθₒ taken as 1 (the lamp's tilt forgotten).
    let wrong = unit_square_area_estimator(|_n, _d| 1.0);
    let e = compare_per_sample(&scene, EstimatorKind::Area, &wrong).expect_err("cos_o = 1");
    assert_eq!(e.check, "per-sample", "{e}");
    assert!(e.message.contains("the library's area estimator"), "{e}");
    let est: Estimate = PointSet::Random
        .points(3)
        .take(50_000)
        .map(|u| wrong(&[u]))
        .collect();
    let e = check_estimate(&est, exact, 4.0, None).expect_err("biased");
    assert!(e.message.contains("σ from the exact"), "{e}");

    // Half the estimate: a two-sided lamp counted as one side of two.
    let half = unit_square_area_estimator(|n, d| 0.5 * n.dot(-d).abs() / d.length());
    let e = compare_per_sample(&scene, EstimatorKind::Area, &half).expect_err("half");
    assert!(e.message.contains("factor of 2"), "{e}");

    // converge_mine: the right estimator converges at N^(-1/2), the wrong one not at all.
    let c = converge_mine(&scene, right, PointSet::Random, 4096, 16).expect("study");
    let slope = c.slope.expect("slope");
    assert!((slope + 0.5).abs() < 0.15, "slope {slope}");
    assert!((c.reference - exact).abs() < 1e-15, "reference");
    let c = converge_mine(&scene, wrong, PointSet::Random, 4096, 16).expect("study");
    assert!(c.slope.expect("slope") > -0.2, "a biased estimator stalls");
    assert!(
        converge_mine(&scene, |_u: &[[f64; 2]]| 0.0, PointSet::Random, 16, 0).is_err(),
        "runs = 0"
    );
    let _ = PI;
}
