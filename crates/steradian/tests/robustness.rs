//! Regression tests for the findings of the fuzz targets (`fuzz/`, `tests/fuzz_props.rs`)
//! and the numerical edge cases of issue 7, each against an independent value.

#![allow(clippy::unwrap_used, clippy::float_cmp)] // exact powers of two compared exactly

use std::f64::consts::{PI, TAU};
use steradian::DVec3;
use steradian::geometry::{Disk, Polygon, Rectangle, Sphere, Triangle};
use steradian::radiometry::{Sky, SkyModel};
use steradian::sampling::area::sample_disk;
use steradian::sampling::area_to_solid_angle_pdf;
use steradian::solid_angle;

#[test]
fn tiny_and_huge_triangles_are_accepted_with_exact_area_and_normal() {
    // Right triangle with legs s: area s²/2 (exact for s a power of two), normal +Z.
    for k in [-480, -300, -256, -100, 0, 100, 256, 480] {
        let s = 2f64.powi(k);
        let t = Triangle::new([DVec3::ZERO, DVec3::X * s, DVec3::Y * s]).unwrap();
        assert_eq!(t.area(), 0.5 * s * s, "area at s = 2^{k}");
        assert_eq!(t.normal(), DVec3::Z, "normal at s = 2^{k}");
        let r = Rectangle::new(DVec3::ZERO, [DVec3::X * s, DVec3::Y * s]).unwrap();
        assert_eq!(r.area(), s * s, "rectangle area at 2^{k}");
        assert_eq!(r.normal(), DVec3::Z, "rectangle normal at 2^{k}");
        let q = Polygon::new(vec![
            DVec3::ZERO,
            DVec3::X * s,
            DVec3::new(s, s, 0.0),
            DVec3::Y * s,
        ])
        .unwrap();
        assert!(
            (q.area() / (s * s) - 1.0).abs() < 1e-15,
            "polygon area at 2^{k}"
        );
    }
    // Beyond the documented range: typed errors, never a silent zero or infinite area.
    let e = Triangle::new([DVec3::ZERO, DVec3::X * 1e200, DVec3::Y]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "vertices: coordinates beyond 1e150 are not supported",
        "huge"
    );
    let e = Triangle::new([DVec3::ZERO, DVec3::X * 1e-160, DVec3::Y * 1e-160]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "vertices: too small (area below 1e-300)",
        "tiny"
    );
    let e = Disk::new(DVec3::ZERO, DVec3::Z, 1e-300).unwrap_err();
    assert_eq!(
        e.to_string(),
        "radius: too small (area below 1e-300)",
        "tiny disk"
    );
    assert!(Sphere::new(DVec3::ZERO, 1e200).is_err(), "huge sphere");
    // A triangle of size 1e-100 seen from 1e-100 above: the octant, π/2.
    let s = 1e-100;
    let t = Triangle::new([DVec3::X * s, DVec3::Y * s, DVec3::Z * s]).unwrap();
    let w = solid_angle::triangle(DVec3::ZERO, &t).unwrap();
    assert!((w - PI / 2.0).abs() < 1e-15, "octant at 1e-100: {w}");
}

#[test]
fn polygon_solid_angle_near_an_edge_stays_within_two_pi() {
    // Fuzz finding: P within rounding of an edge, just off the plane, gave 3π.
    let v = vec![
        DVec3::new(
            0.249_999_999_999_999_78,
            0.119_995_603_742_354_02,
            0.292_402_652_172_861_65,
        ),
        DVec3::new(
            0.250_000_000_000_000_1,
            0.880_004_396_257_646,
            0.707_597_347_827_138_5,
        ),
        DVec3::new(1.0, 0.5, 0.5),
    ];
    let poly = Polygon::new(v).unwrap();
    let p = DVec3::new(0.249_999_999_999_999_94, 0.5, 0.5);
    // Over an edge the solid angle tends to π (half of the plane) or the point counts as
    // on the shape; anything above 2π is impossible.
    if let Ok(w) = solid_angle::polygon(p, &poly) {
        assert!(w <= TAU, "Ω = {w} > 2π");
        assert!((w - PI).abs() < 1e-6, "over the edge Ω → π, got {w}");
    }
}

#[test]
fn sky_radiance_whose_irradiance_overflows_is_an_error() {
    let e = Sky::new(SkyModel::Uniform, f64::MAX).unwrap_err();
    assert_eq!(e.field(), "radiance", "{e}");
    assert!(
        Sky::new(SkyModel::Uniform, 1e300).is_ok(),
        "πL = 3.1e300 is finite"
    );
}

#[test]
fn area_pdf_conversion_and_geometry_term_survive_far_receivers() {
    // A disk seen face-on from distance d: pdf_ω = pdf_A d², G = 1/d²; at d = 1e200
    // R² overflows but the results are +∞ (weight 0) and 1e-400 → 0, never NaN.
    let disk = Disk::new(DVec3::ZERO, DVec3::Z, 1.0).unwrap();
    let s = sample_disk([0.0, 0.0], &disk);
    for d in [1e100, 1e160, 1e200, 1e300] {
        let p = s.point + DVec3::Z * d;
        let pdf = s.solid_angle_pdf(p);
        assert!(!pdf.is_nan(), "pdf at {d}");
        let want = s.pdf * d * d;
        if want.is_finite() {
            assert!((pdf / want - 1.0).abs() < 1e-14, "pdf {pdf} vs {want}");
        } else {
            assert_eq!(pdf, f64::INFINITY, "pdf overflow at {d}");
        }
        let g = s.geometry_term(p, -DVec3::Z);
        assert!(g.is_finite(), "G at {d}");
        assert!(
            (g - 1.0 / d / d).abs() <= 1e-14 / d / d,
            "G {g} vs {}",
            1.0 / d / d
        );
    }
    let pdf = area_to_solid_angle_pdf(1.0, DVec3::ZERO, DVec3::new(0.0, 0.0, 1e-170), DVec3::Z);
    assert!(
        (pdf / 1e-340 - 1.0).abs() < 1e-10 || pdf == 0.0,
        "pdf {pdf}"
    );
}

#[test]
fn sphere_cap_sampler_refuses_a_point_whose_distance_overflows() {
    use steradian::sampling::area::SphereCapSampler;
    let s = Sphere::new(DVec3::ZERO, 1.0).unwrap();
    let e = SphereCapSampler::new(DVec3::splat(1e308), &s).unwrap_err();
    assert_eq!(e.field(), "point", "{e}");
    // 1e150 away: cap area 2πR²(1 − R/d) = 2π to rounding.
    let c = SphereCapSampler::new(DVec3::X * 1e150, &s).unwrap();
    assert!((c.area() - TAU).abs() < 1e-14, "area {}", c.area());
}

#[test]
fn spherical_rectangle_within_rounding_of_its_plane_is_refused_or_sampled_finite() {
    use steradian::geometry::Rectangle;
    use steradian::sampling::spherical_rectangle::SphericalRectangle;
    // The receiver lies 1e-140 off the plane of the rectangle (found by the fuzzer).
    let p = DVec3::new(
        0.099_284_739_019_211_98,
        -2.840_514_864_806_183,
        -1.486_829_471_992_875_2,
    );
    let rect = Rectangle::new(
        DVec3::new(
            1.513_588_879_735_361_4,
            -2.840_514_864_806_183,
            2.613_171_199_145_263_7e-278,
        ),
        [
            DVec3::new(
                -1.414_304_140_716_149_4,
                -1.626_028_965_316_463_4e-140,
                -1.486_829_471_992_875_2,
            ),
            DVec3::new(0.743_414_735_996_437_6, 0.0, -0.707_152_070_358_074_7),
        ],
    )
    .unwrap();
    if let Ok(s) = SphericalRectangle::new(p, &rect) {
        for u in [[0.0, 0.0], [1.0, 1.0], [0.5, 0.5], [0.0, 1.0]] {
            let d = s.sample(u);
            assert!(d.dir.is_finite(), "finite direction for {u:?}");
            assert!(
                (d.dir.length() - 1.0).abs() < 1e-12,
                "unit direction for {u:?}"
            );
        }
    }
}

#[test]
fn area_estimator_stays_finite_for_a_receiver_1e252_away() {
    use steradian::estimate::estimators::{EstimatorKind, build_sample_estimator};
    use steradian::scene::Scene;
    let text = "[receiver]\npoint = [-1.7, 0.0, 4.1e252]\nnormal = [0.77, -0.57, -0.25]\n\
                [[emitter]]\nshape = \"triangle\"\nvertices = [[0.0, 0.0, -1.4], [3.1, 3.6, 0.0], [1.6, 0.0, 3.6]]\n";
    let scene = Scene::from_toml_str(text).unwrap();
    let exact = scene.evaluate().unwrap().irradiance;
    let est = build_sample_estimator(EstimatorKind::Area, &scene).unwrap();
    for u in [[0.0, 0.0], [0.3, 0.7], [1.0, 1.0]] {
        let x = est.sample(&[u]).unwrap_or(0.0);
        assert!(x.is_finite() && x >= 0.0, "finite sample {x}");
    }
    // Seen from 4e252 the triangle's irradiance is ~1e-505: it underflows to 0 both ways.
    assert!((0.0..1e-300).contains(&exact), "analytic E {exact}");
}

#[test]
fn radiance_beyond_1e300_is_refused_so_estimator_weights_cannot_overflow() {
    use steradian::radiometry::{Emitter, MAX_RADIANCE, Sky, SkyModel};
    let shape = steradian::geometry::Shape::Sphere(
        steradian::geometry::Sphere::new(DVec3::new(0.0, 0.0, 3.0), 1.0).unwrap(),
    );
    assert!(
        Emitter::new(shape.clone(), MAX_RADIANCE, true).is_ok(),
        "1e300 accepted"
    );
    let e = Emitter::new(shape, 1e301, true).unwrap_err();
    assert_eq!(e.field(), "radiance", "{e}");
    let e = Sky::new(SkyModel::Uniform, f64::MAX).unwrap_err();
    assert!(e.to_string().starts_with("radiance: too large"), "{e}");
}
