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

/// Solid angle of the rectangle [x₀, x₁] × [y₀, y₁] in the plane z = 0 seen from
/// (0, 0, h), h > 0: the signed sum over its corners of the corner-rectangle form
/// Ω(x, y) = atan(xy / (h √(x² + y² + h²))) (a closed form independent of the fan).
fn rectangle_from_corners(x0: f64, x1: f64, y0: f64, y1: f64, h: f64) -> f64 {
    let g = |x: f64, y: f64| (x * y).atan2(h * (x * x + y * y + h * h).sqrt());
    g(x1, y1) - g(x0, y1) - g(x1, y0) + g(x0, y0)
}

#[test]
fn solid_angle_within_rounding_of_the_plane_is_two_pi_inside_and_zero_outside() {
    use steradian::sampling::polygon::SolidAnglePolygon;
    use steradian::sampling::spherical_rectangle::SphericalRectangle;
    // Finding 15: P within rounding of the plane, over the diagonal of the vertex fan
    // (the centre line of the unit square), gave 3π and 4π. Heights down to the
    // smallest subnormal; lateral positions over the diagonal, inside, and outside.
    let corner = DVec3::ZERO;
    let rect = Rectangle::new(corner, [DVec3::X, DVec3::Y]).unwrap();
    let poly = Polygon::new(rect.vertices().to_vec()).unwrap();
    let mut checked = 0;
    for k in [1, 8, 20, 27, 40, 52, 60, 100, 300, 600, 1000, 1074] {
        // 2^−1074 is the smallest subnormal (powi would underflow on the way).
        let h = if k == 1074 { 5e-324 } else { 2f64.powi(-k) };
        for (x, y) in [
            (0.5, 0.5),
            (0.25, 0.25),
            (0.75, 0.25),
            (0.3, 0.7),
            (1e-3, 1e-3),
            (1.5, 0.5),
            (-0.25, 2.0),
        ] {
            for side in [1.0, -1.0] {
                let p = DVec3::new(x, y, side * h);
                let want = rectangle_from_corners(-x, 1.0 - x, -y, 1.0 - y, h);
                let signed_want = -side * want;
                let w =
                    solid_angle::polygon_signed(p, &poly).unwrap_or_else(|e| panic!("{p:?}: {e}"));
                let r = solid_angle::rectangle_signed(p, &rect).unwrap();
                for (name, got) in [("polygon", w), ("rectangle", r)] {
                    assert!(
                        (got - signed_want).abs() <= 1e-13,
                        "{name} at ({x}, {y}, {}): {got} vs {signed_want}",
                        side * h
                    );
                    assert!(got.abs() <= TAU, "{name}: |Ω| = {got} > 2π");
                }
                if let Ok(s) = SphericalRectangle::new(p, &rect) {
                    let w = s.solid_angle();
                    assert!(
                        (w - want).abs() <= 1e-13,
                        "spherical rectangle at ({x}, {y}, {h}): {w} vs {want}"
                    );
                    for u in [[0.0, 0.0], [0.5, 0.5], [0.999, 0.001], [0.3, 1.0]] {
                        let d = s.sample(u).dir;
                        assert!(
                            (d.length() - 1.0).abs() < 1e-14,
                            "unit spherical-rectangle sample"
                        );
                    }
                }
                let inside = x > 0.0 && x < 1.0 && y > 0.0 && y < 1.0;
                assert!(
                    !inside || k > 300 || SolidAnglePolygon::new(p, &poly).is_ok(),
                    "the polygon sampler accepts ({x}, {y}, {h})"
                );
                if let Ok(s) = SolidAnglePolygon::new(p, &poly) {
                    let w = s.solid_angle();
                    assert!(
                        (w - want).abs() <= 1e-13,
                        "polygon sampler at ({x}, {y}, {h}): {w} vs {want}"
                    );
                    for u in [[0.0, 0.0], [0.5, 0.5], [0.999, 0.001], [0.3, 1.0]] {
                        let d = s.sample(u).dir;
                        assert!(
                            (d.length() - 1.0).abs() < 1e-14,
                            "unit polygon sample at ({x}, {y}, {h}) u {u:?}, length {}",
                            d.length()
                        );
                    }
                }
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 12 * 7 * 2, "every case ran");
    // Exactly in the plane: inside is on the shape (a typed error), outside is 0.
    let e = solid_angle::polygon(DVec3::new(0.5, 0.5, 0.0), &poly).unwrap_err();
    assert_eq!(e.field(), "point", "{e}");
    assert_eq!(
        solid_angle::polygon(DVec3::new(1.5, 0.5, 0.0), &poly).unwrap(),
        0.0,
        "in the plane outside"
    );
}

#[test]
fn polygon_sampler_directions_are_unit_for_a_point_within_rounding_of_the_plane() {
    use steradian::sampling::polygon::SolidAnglePolygon;
    // Finding 14: a regular heptagon seen from its centre, within rounding of its plane;
    // the sample at u → (1, 1) had length 1 − 9e-9 (the spherical-triangle map's arc
    // direction, one Gram–Schmidt pass from a vector nearly parallel to B).
    let v = vec![
        DVec3::new(1.0, 0.5, 0.5),
        DVec3::new(
            0.811_744_900_929_366_8,
            0.843_060_837_675_420_8,
            0.687_414_989_789_978_8,
        ),
        DVec3::new(
            0.388_739_533_021_842_83,
            0.927_789_867_415_478_5,
            0.733_702_669_699_021,
        ),
        DVec3::new(
            0.049_515_566_048_790_48,
            0.690_384_401_668_680_4,
            0.604_007_472_659_020_4,
        ),
        DVec3::new(
            0.049_515_566_048_790_43,
            0.309_615_598_331_319_7,
            0.395_992_527_340_979_6,
        ),
        DVec3::new(
            0.388_739_533_021_842_7,
            0.072_210_132_584_521_41,
            0.266_297_330_300_979,
        ),
        DVec3::new(
            0.811_744_900_929_366_7,
            0.156_939_162_324_579_1,
            0.312_585_010_210_021_16,
        ),
    ];
    let poly = Polygon::new(v).unwrap();
    let p = DVec3::splat(0.5);
    // In the plane up to rounding, over the interior: Ω = 2π − O(h) (the hemisphere).
    let w = solid_angle::polygon(p, &poly).unwrap();
    assert!((w - TAU).abs() < 1e-9, "Ω = {w}");
    let s = SolidAnglePolygon::new(p, &poly).unwrap();
    assert!(
        (s.solid_angle() - w).abs() <= 1e-15,
        "sampler Ω {}",
        s.solid_angle()
    );
    let top = 1.0 - f64::EPSILON / 2.0;
    for u in [
        [top, top],
        [0.0, 0.0],
        [0.5, top],
        [top, 0.5],
        [0.123, 0.987],
    ] {
        for d in [s.sample(u).dir, s.sample_arvo(u).dir] {
            assert!(
                (d.length() - 1.0).abs() < 1e-14,
                "length {} at {u:?}",
                d.length()
            );
        }
    }
}

#[test]
fn spherical_triangle_at_a_subnormal_distance_from_a_vertex_is_refused() {
    use steradian::sampling::spherical_triangle::SphericalTriangle;
    // Finding 17 (10⁶-case run): P within 1e-323 of a vertex; the map's unit
    // difference divided by |a||b|(|a| + |b|) = 0 and sampled NaN directions.
    let tri = Triangle::new([
        DVec3::new(-1e-323, -1.383_475_929_991_032_6, -0.0),
        DVec3::new(-4.791_227_147_536_234e-308, -1e-323, -0.0),
        DVec3::new(-1e-323, -1e-323, -2.153_289_037_672_961),
    ])
    .unwrap();
    let p = DVec3::new(0.0, -1.383_475_929_991_032_6, 0.0);
    let e = SphericalTriangle::new(p, &tri).unwrap_err();
    assert_eq!(e.to_string(), "point: at a vertex of the triangle", "{e}");
    // 1e-100 above the right-angle vertex of a unit right triangle: accepted, and Ω is
    // the plane angle there, π/2, up to O(1e-100).
    let t = Triangle::new([DVec3::ZERO, DVec3::X, DVec3::Y]).unwrap();
    let s = SphericalTriangle::new(DVec3::Z * 1e-100, &t).unwrap();
    assert!(
        (s.solid_angle() - PI / 2.0).abs() < 1e-15,
        "Ω {}",
        s.solid_angle()
    );
    for u in [[0.0, 0.0], [0.5, 0.5], [1.0 - f64::EPSILON / 2.0, 0.999]] {
        for d in [s.sample(u).dir, s.sample_arvo(u).dir] {
            assert!(
                (d.length() - 1.0).abs() < 1e-14,
                "unit sample at {u:?}: {d}"
            );
        }
    }
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on Pₙ; full f64 accuracy).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let k = k as f64;
                    (p0, p1) = (p1, ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k);
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

#[test]
fn receiver_exactly_on_the_light_plane_sees_nothing() {
    use steradian::geometry::Receiver;
    use steradian::radiometry::{disk_irradiance, polygon_irradiance};
    // The light lies in the plane z = 0 beside the receiver: every ray to it is in the
    // plane, so Ω = 0 and E = 0 exactly, whatever the receiver normal.
    let sq = [
        DVec3::new(1.0, -0.5, 0.0),
        DVec3::new(2.0, -0.5, 0.0),
        DVec3::new(2.0, 0.5, 0.0),
        DVec3::new(1.0, 0.5, 0.0),
    ];
    let poly = Polygon::new(sq.to_vec()).unwrap();
    assert_eq!(solid_angle::polygon(DVec3::ZERO, &poly).unwrap(), 0.0, "Ω");
    let disk = Disk::new(DVec3::new(3.0, 0.0, 0.0), DVec3::Z, 1.0).unwrap();
    assert_eq!(
        solid_angle::disk(DVec3::ZERO, &disk).unwrap(),
        0.0,
        "disk Ω"
    );
    for n in [DVec3::Z, DVec3::X, DVec3::new(1.0, 1.0, 1.0)] {
        let r = Receiver::new(DVec3::ZERO, n).unwrap();
        assert_eq!(
            polygon_irradiance(&r, &sq, 1.0, true).unwrap(),
            0.0,
            "E, n = {n}"
        );
        assert_eq!(
            disk_irradiance(&r, &disk, 1.0, true).unwrap(),
            0.0,
            "disk E, n = {n}"
        );
    }
}

#[test]
fn light_edge_exactly_on_the_horizon_matches_the_area_integral() {
    use steradian::geometry::Receiver;
    use steradian::radiometry::polygon_irradiance;
    // A vertical rectangle x = 1, y ∈ [−a, a], z ∈ [0, b] standing on the receiver's
    // tangent plane (its bottom edge on the horizon). E = L ∫∫ cosθᵢ cosθₒ / R² dA with
    // cosθᵢ = z/R, cosθₒ = 1/R: the integrand z/R⁴ is smooth, 48 × 48 Gauss–Legendre.
    let (a, b) = (0.7, 1.3);
    let gl = gauss_legendre(48);
    let mut want = 0.0;
    for &(sy, wy) in &gl {
        for &(sz, wz) in &gl {
            let (y, z) = (a * sy, 0.5 * b * (sz + 1.0));
            let r2 = 1.0 + y * y + z * z;
            want += wy * wz * a * 0.5 * b * z / (r2 * r2);
        }
    }
    want /= PI; // E / (πL) is the configuration factor; L = 1 below, E = π·F.
    let r = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
    let quad = [
        DVec3::new(1.0, -a, 0.0),
        DVec3::new(1.0, a, 0.0),
        DVec3::new(1.0, a, b),
        DVec3::new(1.0, -a, b),
    ];
    let e = polygon_irradiance(&r, &quad, 1.0, true).unwrap();
    assert!((e - PI * want).abs() < 1e-13 * e, "E {e} vs {}", PI * want);
    // The same rectangle pushed 1e-300 below the horizon or lifted 1e-300 above it:
    // the clip must not jump.
    for dz in [-1e-300, 1e-300] {
        let q: Vec<DVec3> = quad.iter().map(|v| *v + DVec3::Z * dz).collect();
        let e2 = polygon_irradiance(&r, &q, 1.0, true).unwrap();
        assert!(
            (e2 - e).abs() < 1e-15,
            "continuous at the horizon: {e2} vs {e}"
        );
    }
}

#[test]
fn tiny_far_shapes_keep_their_relative_accuracy_and_do_not_underflow() {
    use steradian::geometry::Receiver;
    use steradian::radiometry::{disk_irradiance, sphere_irradiance};
    let rel = |got: f64, want: f64| ((got - want) / want).abs();
    // Square of side s on axis at distance d: Ω = 4 asin(s² / (s² + 4d²)) (pyramid
    // formula); disk: Ω = 2π R² / (ρ(ρ + d)), ρ = √(d² + R²), E = πL R² / ρ²;
    // sphere: Ω = 2π (R/d)² / (1 + √(1 − (R/d)²)), E = πL (R/d)² on axis.
    for (s, d) in [
        (1e-6_f64, 1e6_f64),
        (1e-100, 1e50),
        (1e-140, 1e10),
        (1.0, 1e140),
    ] {
        let x = s * s / (s * s + 4.0 * d * d);
        let want = 4.0 * x.asin();
        assert!(want > 0.0, "the reference itself is representable");
        let rect = Rectangle::new(
            DVec3::new(-s / 2.0, -s / 2.0, d),
            [DVec3::X * s, DVec3::Y * s],
        )
        .unwrap();
        let w = solid_angle::rectangle(DVec3::ZERO, &rect).unwrap();
        assert!(rel(w, want) < 1e-12, "square s={s} d={d}: {w} vs {want}");
        let poly = Polygon::new(rect.vertices().to_vec()).unwrap();
        let w = solid_angle::polygon(DVec3::ZERO, &poly).unwrap();
        assert!(rel(w, want) < 1e-12, "polygon s={s} d={d}: {w} vs {want}");
        let r_disk = s;
        let rho = d.hypot(r_disk);
        let disk = Disk::new(DVec3::Z * d, -DVec3::Z, r_disk).unwrap();
        let want_d = TAU * r_disk / rho * (r_disk / (rho + d));
        let w = solid_angle::disk(DVec3::ZERO, &disk).unwrap();
        assert!(rel(w, want_d) < 1e-12, "disk s={s} d={d}: {w} vs {want_d}");
        let rc = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
        let e = disk_irradiance(&rc, &disk, 1.0, true).unwrap();
        let want_e = PI * (r_disk / rho) * (r_disk / rho);
        assert!(
            rel(e, want_e) < 1e-12,
            "disk E s={s} d={d}: {e} vs {want_e}"
        );
        let sph = Sphere::new(DVec3::Z * d, s).unwrap();
        let q = s / d;
        let want_s = TAU * q * q / (1.0 + (1.0 - q * q).sqrt());
        let w = solid_angle::sphere(DVec3::ZERO, &sph).unwrap();
        assert!(
            rel(w, want_s) < 1e-12,
            "sphere s={s} d={d}: {w} vs {want_s}"
        );
        let e = sphere_irradiance(&rc, &sph, 1.0).unwrap();
        assert!(rel(e, PI * q * q) < 1e-12, "sphere E s={s} d={d}: {e}");
    }
}

#[test]
fn huge_near_shapes_approach_two_pi_from_below() {
    use steradian::geometry::Receiver;
    use steradian::radiometry::disk_irradiance;
    // Square of side s at distance d ≪ s on axis: 2π − Ω = 4 acos(x), x = s²/(s² + 4d²),
    // with acos(x) = atan2(√((1 − x)(1 + x)), x) and 1 − x = 4d²/(s² + 4d²) exact.
    for (s, d) in [
        (1e6_f64, 1e-6_f64),
        (1e100, 1.0),
        (1.0, 1e-100),
        (2.0, 1e-300),
    ] {
        let den = s * s + 4.0 * d * d;
        let x = s * s / den;
        let one_minus = 4.0 * d * d / den;
        let deficit = 4.0 * (one_minus * (1.0 + x)).sqrt().atan2(x);
        let rect = Rectangle::new(
            DVec3::new(-s / 2.0, -s / 2.0, d),
            [DVec3::X * s, DVec3::Y * s],
        )
        .unwrap();
        let w = solid_angle::rectangle(DVec3::ZERO, &rect).unwrap();
        assert!(w <= TAU, "Ω ≤ 2π: {w}");
        assert!(
            (TAU - w - deficit).abs() < 1e-15,
            "s={s} d={d}: 2π − Ω = {}",
            TAU - w
        );
        // Disk of radius R ≫ d: E = πL R²/(d² + R²) → πL, Ω = 2π(1 − d/ρ).
        let disk = Disk::new(DVec3::Z * d, -DVec3::Z, s).unwrap();
        let rho = d.hypot(s);
        let w = solid_angle::disk(DVec3::ZERO, &disk).unwrap();
        assert!((w - TAU * (1.0 - d / rho)).abs() < 1e-14, "disk Ω {w}");
        let rc = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
        let e = disk_irradiance(&rc, &disk, 1.0, true).unwrap();
        assert!((e - PI * (s / rho) * (s / rho)).abs() < 1e-14, "disk E {e}");
        assert!(e <= PI, "E ≤ πL");
    }
}

#[test]
fn sphere_tangent_to_the_horizon_has_the_fully_visible_irradiance() {
    use steradian::geometry::Receiver;
    use steradian::radiometry::sphere_irradiance;
    // A sphere of radius R whose centre is at height h = R above the tangent plane, at
    // distance D from the receiver: its cone of directions just touches the horizon,
    // the sphere is wholly visible and E = πL (R/D)² cosθ = πL R³/D³.
    let rc = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
    for (radius, horizontal) in [(1.0, 3.0), (0.5, 1e-3), (1e-3, 100.0), (2.0, 2.0)] {
        let c = DVec3::new(horizontal, 0.0, radius);
        let dist = c.length();
        let want = PI * (radius / dist).powi(3);
        let s = Sphere::new(c, radius).unwrap();
        let e = sphere_irradiance(&rc, &s, 1.0).unwrap();
        assert!(
            ((e - want) / want).abs() < 1e-13,
            "tangent R={radius}: {e} vs {want}"
        );
        // Continuous through the tangent case (the partly-hidden branch starts here).
        for dh in [-1e-12, 1e-12] {
            let s = Sphere::new(c + DVec3::Z * dh * radius, radius).unwrap();
            let e2 = sphere_irradiance(&rc, &s, 1.0).unwrap();
            assert!(
                ((e2 - e) / e).abs() < 1e-9,
                "continuous near tangency: {e2} vs {e}"
            );
        }
    }
}

#[test]
fn sphere_inverse_of_a_point_a_subnormal_distance_from_the_centre_is_exact() {
    // Finding 32: x − c of size 1e-160 was normalised through its squared length
    // (1e-320, subnormal), a direction off unit length by 3e-6, u₀ beyond 1.
    // Independent value: x − c along (0.6, 0, −0.8) has z = −0.8, so u₀ = (1 − z)/2 = 0.9,
    // and azimuth 0, so u₁ = 0, at every scale. Below 1e-308 the coordinates themselves
    // are subnormal (0.6·s keeps only ~s/5e-324 significant steps), hence the wider bound.
    let sphere = Sphere::new(DVec3::ZERO, 3.0).unwrap();
    // Literal scales: `10f64.powi(-320)` is 1/10³²⁰ = 1/∞ = 0 without constant folding.
    for (s, tol) in [
        (1.0, 1e-15),
        (1e-100, 1e-15),
        (1e-155, 1e-15),
        (1e-160, 1e-15),
        (1e-200, 1e-15),
        (1e-300, 1e-15),
        (1e-315, 1e-7),
        (1e-320, 1e-3),
    ] {
        let x = DVec3::new(0.6 * s, 0.0, -0.8 * s);
        let got = steradian::sampling::area::invert_sphere(x, &sphere).unwrap();
        assert!(
            (got[0] - 0.9).abs() < tol && got[0] <= 1.0,
            "{s:e}: {got:?}"
        );
        assert!(got[1].abs() < 1e-15, "{s:e}: {got:?}");
    }
}
