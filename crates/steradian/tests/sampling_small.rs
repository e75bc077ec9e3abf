//! Solid-angle samplers on small and grazing shapes, where the spherical maps round:
//! the estimates of E and Ω from their samples against independent references (the
//! small-source limit, a Gauss–Legendre product rule written here), and their pdfs and
//! inverses against their samples.
#![allow(clippy::unwrap_used)]

use steradian::DVec3;
use steradian::estimate::quadrature::gauss_legendre;
use steradian::geometry::{Polygon, Rectangle, Triangle};
use steradian::sampling::DirectionSample;
use steradian::sampling::polygon::SolidAnglePolygon;
use steradian::sampling::spherical_rectangle::SphericalRectangle;
use steradian::sampling::spherical_triangle::SphericalTriangle;

/// The mean of g(sample) over a 64 × 64 midpoint grid of u.
fn grid_mean(
    sample: impl Fn([f64; 2]) -> DirectionSample,
    g: impl Fn(&DirectionSample) -> f64,
) -> f64 {
    let k = 64;
    let mut sum = 0.0;
    for i in 0..k {
        for j in 0..k {
            let u = [
                (f64::from(i) + 0.5) / f64::from(k),
                (f64::from(j) + 0.5) / f64::from(k),
            ];
            sum += g(&sample(u));
        }
    }
    sum / f64::from(k * k)
}

/// cosθᵢ/pdf for the receiver normal +Z: its mean is E at L = 1.
fn irradiance_weight(s: &DirectionSample) -> f64 {
    if s.pdf > 0.0 {
        s.dir.z.max(0.0) / s.pdf
    } else {
        0.0
    }
}

/// ∫∫ over [0, a] × [0, b] by a 32 × 32 Gauss–Legendre product rule.
fn gl2(a: f64, b: f64, f: impl Fn(f64, f64) -> f64) -> f64 {
    let (x, w) = gauss_legendre(32);
    let mut s = 0.0;
    for (xi, wi) in x.iter().zip(&w) {
        for (yj, wj) in x.iter().zip(&w) {
            s += wi * wj * f(0.5 * a * (xi + 1.0), 0.5 * b * (yj + 1.0));
        }
    }
    0.25 * a * b * s
}

#[test]
fn tiny_rectangles_are_estimated_without_bias() {
    for side in [2f64.powi(-20), 2f64.powi(-24), 1e-9] {
        let corner = DVec3::new(0.2, -0.1, 1.0);
        let r = Rectangle::new(corner, [side * DVec3::X, side * DVec3::Y]).unwrap();
        let c = corner + DVec3::new(0.5 * side, 0.5 * side, 0.0);
        // Small-source limits, relative error O((side/d)²).
        let e_ref = side * side * c.z * c.z / c.length_squared().powi(2);
        let omega_ref = side * side * c.z / c.length().powi(3);
        let s = SphericalRectangle::new(DVec3::ZERO, &r).unwrap();
        let e = grid_mean(|u| s.sample(u), irradiance_weight);
        assert!(
            (e / e_ref - 1.0).abs() < 1e-9,
            "side {side:e}: E {e:e} vs {e_ref:e}"
        );
        let omega = grid_mean(|u| s.sample(u), |d| 1.0 / d.pdf);
        assert!(
            (omega / omega_ref - 1.0).abs() < 1e-9,
            "side {side:e}: Ω {omega:e} vs {omega_ref:e}"
        );
    }
}

#[test]
fn tiny_triangles_are_estimated_without_bias_by_both_maps() {
    for side in [1e-5, 2f64.powi(-24)] {
        let a = DVec3::new(-0.3, 0.4, 1.0);
        let t = Triangle::new([a, a + side * DVec3::X, a + side * DVec3::Y]).unwrap();
        let c = a + DVec3::new(side / 3.0, side / 3.0, 0.0);
        let e_ref = 0.5 * side * side * c.z * c.z / c.length_squared().powi(2);
        let s = SphericalTriangle::new(DVec3::ZERO, &t).unwrap();
        for (name, e) in [
            ("stable", grid_mean(|u| s.sample(u), irradiance_weight)),
            ("arvo", grid_mean(|u| s.sample_arvo(u), irradiance_weight)),
        ] {
            assert!(
                (e / e_ref - 1.0).abs() < 1e-9,
                "{name}, side {side:e}: {e:e} vs {e_ref:e}"
            );
        }
    }
}

#[test]
fn a_grazing_square_is_estimated_without_bias_by_the_fan_samplers() {
    // The unit square [0, 1]² in the plane z = h seen from (−0.5, 0.5, 0), receiver +Z:
    // E = ∫∫ h² / r⁴ dA and Ω = ∫∫ h / r³ dA, by a product rule in the plane.
    let h = 1e-9;
    let p = DVec3::new(-0.5, 0.5, 0.0);
    let sq = Polygon::new(vec![
        DVec3::new(0.0, 0.0, h),
        DVec3::new(1.0, 0.0, h),
        DVec3::new(1.0, 1.0, h),
        DVec3::new(0.0, 1.0, h),
    ])
    .unwrap();
    let r2 = |x: f64, y: f64| (x + 0.5).powi(2) + (y - 0.5).powi(2) + h * h;
    let e_ref = gl2(1.0, 1.0, |x, y| h * h / r2(x, y).powi(2));
    let s = SolidAnglePolygon::new(p, &sq).unwrap();
    let shifted = |d: &DirectionSample| {
        if d.pdf > 0.0 {
            d.dir.z.max(0.0) / d.pdf
        } else {
            0.0
        }
    };
    for (name, e) in [
        ("stable", grid_mean(|u| s.sample(u), shifted)),
        ("arvo", grid_mean(|u| s.sample_arvo(u), shifted)),
    ] {
        // Area points: the weight varies over the square by O(1), so the 4096-point
        // midpoint grid is only accurate to ~1e-3 (bias was +111 % for Arvo).
        assert!((e / e_ref - 1.0).abs() < 5e-3, "{name}: {e:e} vs {e_ref:e}");
    }
}

#[test]
fn small_shape_pdfs_and_inverses_match_their_samples() {
    let side = 1e-6;
    let corner = DVec3::new(0.2, -0.1, 1.0);
    let r = Rectangle::new(corner, [side * DVec3::X, side * DVec3::Y]).unwrap();
    let s = SphericalRectangle::new(DVec3::ZERO, &r).unwrap();
    let t = Triangle::new([corner, corner + side * DVec3::X, corner + side * DVec3::Y]).unwrap();
    let st = SphericalTriangle::new(DVec3::ZERO, &t).unwrap();
    for i in 1..10 {
        for j in 1..10 {
            let u = [f64::from(i) / 10.0, f64::from(j) / 10.0];
            for (name, d, pdf, inv) in [
                (
                    "rectangle",
                    s.sample(u),
                    s.pdf(s.sample(u).dir),
                    s.invert(s.sample(u).dir),
                ),
                (
                    "triangle",
                    st.sample(u),
                    st.pdf(st.sample(u).dir),
                    st.invert(st.sample(u).dir),
                ),
            ] {
                assert!((pdf / d.pdf - 1.0).abs() < 1e-9, "{name} pdf at {u:?}");
                let back = inv.unwrap();
                assert!(
                    (back[0] - u[0]).abs() < 1e-6 && (back[1] - u[1]).abs() < 1e-6,
                    "{name} inverse at {u:?}: {back:?}"
                );
            }
        }
    }
    // Outside the shape the pdf is 0.
    assert!(s.pdf(DVec3::X) == 0.0, "rectangle pdf outside");
    assert!(st.pdf(DVec3::X) == 0.0, "triangle pdf outside");
}

#[test]
fn projected_sampling_of_tiny_polygons_has_the_right_normalisation() {
    use steradian::sampling::polygon::ProjectedPolygon;
    // A 1e-8 square at (1, 2, 3) and a triangle of side 2⁻²⁴: small-source limits.
    let s = 1e-8;
    let c0 = DVec3::new(1.0, 2.0, 3.0);
    let sq = Polygon::new(vec![
        c0,
        c0 + s * DVec3::X,
        c0 + s * DVec3::new(1.0, 1.0, 0.0),
        c0 + s * DVec3::Y,
    ])
    .unwrap();
    let t = 2f64.powi(-24);
    let a = DVec3::new(0.3, -0.2, 1.0);
    let tri = Polygon::new(vec![a, a + t * DVec3::X, a + t * DVec3::Y]).unwrap();
    // From the f64 vertices themselves (corner + edge rounds at 1e-8 relative here):
    // A z²/|c|⁴ at the centroid c, area from the diagonals / the edges.
    let limit = |v: &[DVec3]| {
        let c = v.iter().sum::<DVec3>() / v.len() as f64;
        let area = if v.len() == 4 {
            0.5 * (v[2] - v[0]).cross(v[3] - v[1]).length()
        } else {
            0.5 * (v[1] - v[0]).cross(v[2] - v[0]).length()
        };
        area * c.z * c.z / c.length_squared().powi(2)
    };
    let (want_sq, want_tri) = (limit(sq.vertices()), limit(tri.vertices()));
    for (name, poly, want) in [("square", sq, want_sq), ("triangle", tri, want_tri)] {
        let p = ProjectedPolygon::new(DVec3::ZERO, DVec3::Z, &poly).unwrap();
        let e = p.projected_solid_angle();
        assert!(
            (e / want - 1.0).abs() < 1e-12,
            "{name}: E⊥ {e:e} vs {want:e}"
        );
        let est = grid_mean(|u| p.sample(u), irradiance_weight);
        assert!(
            (est / want - 1.0).abs() < 1e-9,
            "{name}: estimate {est:e} vs {want:e}"
        );
    }
}

#[test]
fn the_rectangle_map_is_accurate_just_above_its_small_solid_angle_limit() {
    // u₀ must fix the abscissa x_u where the sub-rectangle [0, x_u] × [0, b] has solid
    // angle u₀Ω: checked with Van Oosterom–Strackee on that sub-rectangle.
    use steradian::sampling::small::SMALL_SOLID_ANGLE;
    let corner = DVec3::new(0.1, -0.05, 1.0);
    for side in [0.033, 0.1] {
        let r = Rectangle::new(corner, [side * DVec3::X, side * DVec3::Y]).unwrap();
        let s = SphericalRectangle::new(DVec3::ZERO, &r).unwrap();
        let omega = s.solid_angle();
        assert!(omega >= SMALL_SOLID_ANGLE, "side {side}: Ω = {omega:e}");
        for u0 in [0.1, 0.37, 0.5, 0.9] {
            let x = s.sample_point([u0, 0.5]);
            let xu = x.x - corner.x;
            let sub = Rectangle::new(corner, [xu * DVec3::X, side * DVec3::Y]).unwrap();
            let w = steradian::solid_angle::rectangle(DVec3::ZERO, &sub).unwrap();
            assert!(
                (w - u0 * omega).abs() < 1e-11 * omega,
                "side {side}, u0 {u0}: {:e}",
                (w - u0 * omega) / omega
            );
        }
    }
}
