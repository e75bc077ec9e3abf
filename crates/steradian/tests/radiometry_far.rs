//! Irradiance of small, far and grazing polygons against independent references: the
//! small-source limit A cosθᵢ cosθₒ / r² (error O((s/d)²)) and a one-dimensional
//! Gauss–Legendre integral in the azimuth written here.
#![allow(clippy::unwrap_used)]

use steradian::DVec3;
use steradian::estimate::quadrature::gauss_legendre;
use steradian::geometry::{Receiver, Rectangle, Triangle};
use steradian::radiometry::{polygon_irradiance, rectangle_irradiance};

fn up() -> Receiver {
    Receiver::new(DVec3::ZERO, DVec3::Z).unwrap()
}

/// ∫ f over [a, b] by 64-point Gauss–Legendre.
fn gl(a: f64, b: f64, f: impl Fn(f64) -> f64) -> f64 {
    let (x, w) = gauss_legendre(64);
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    x.iter().zip(&w).map(|(x, w)| w * h * f(c + h * x)).sum()
}

/// E of the triangle (s,0,h), (0,s,h), (s,s,h) at the origin with normal +Z, in polar
/// coordinates about the foot: E = ½ ∫ h²(ρ₂² − ρ₁²) / ((ρ₁² + h²)(ρ₂² + h²)) dφ, ρ₁ on
/// the hypotenuse x + y = s, ρ₂ on x = s (φ < π/4) or y = s (φ > π/4).
fn corner_triangle(s: f64, h: f64) -> f64 {
    let g = |rho1: f64, rho2: f64| {
        let (a, b) = (rho1 * rho1, rho2 * rho2);
        0.5 * h * h * (b - a) / ((a + h * h) * (b + h * h))
    };
    let q = std::f64::consts::FRAC_PI_4;
    let lo = gl(0.0, q, |p| g(s / (p.cos() + p.sin()), s / p.cos()));
    let hi = gl(q, 2.0 * q, |p| g(s / (p.cos() + p.sin()), s / p.sin()));
    lo + hi
}

fn tri(s: f64, h: f64) -> Triangle {
    Triangle::new([
        DVec3::new(s, 0.0, h),
        DVec3::new(0.0, s, h),
        DVec3::new(s, s, h),
    ])
    .unwrap()
}

#[test]
fn the_azimuth_reference_matches_the_edge_sum_where_that_is_well_conditioned() {
    for (s, h) in [(1.0, 1.0), (2.0, 0.5), (0.3, 2.0)] {
        let want = corner_triangle(s, h);
        let got = polygon_irradiance(&up(), &tri(s, h).vertices(), 1.0, true).unwrap();
        assert!(
            (got / want - 1.0).abs() < 1e-13,
            "s = {s}, h = {h}: {got} vs {want}"
        );
    }
}

#[test]
fn far_grazing_triangles_keep_their_relative_accuracy() {
    for s in [1e7, 1e8, 1e9, 1e12, 1e20] {
        let want = corner_triangle(s, 1.0);
        let got = polygon_irradiance(&up(), &tri(s, 1.0).vertices(), 1.0, true).unwrap();
        assert!(
            (got / want - 1.0).abs() < 1e-12,
            "s = {s}: {got:e} vs {want:e}"
        );
    }
}

#[test]
fn a_triangle_just_above_the_horizon_is_not_zero() {
    for h in [1e-9, 1e-12] {
        let want = corner_triangle(1.0, h);
        let got = polygon_irradiance(&up(), &tri(1.0, h).vertices(), 1.0, true).unwrap();
        assert!(
            (got / want - 1.0).abs() < 1e-12,
            "h = {h}: {got:e} vs {want:e}"
        );
    }
}

#[test]
fn a_tiny_rectangle_matches_the_small_source_limit() {
    // Side 1e-8 at (1, 2, 3): E = A z² / |c − P|⁴ at the centre c, up to (s/d)² ~ 1e-17.
    let s = 1e-8;
    let corner = DVec3::new(1.0, 2.0, 3.0);
    let q = Rectangle::new(corner, [s * DVec3::X, s * DVec3::Y]).unwrap();
    let c = corner + DVec3::new(0.5 * s, 0.5 * s, 0.0);
    let want = s * s * c.z * c.z / c.length_squared().powi(2);
    assert!(
        (want / 4.591_836_715_0e-18 - 1.0).abs() < 1e-10,
        "reference {want:e}"
    );
    let got = rectangle_irradiance(&up(), &q, 1.0, true).unwrap();
    assert!((got / want - 1.0).abs() < 1e-12, "{got:e} vs {want:e}");
    let got = polygon_irradiance(&up(), &q.vertices(), 1.0, true).unwrap();
    assert!(
        (got / want - 1.0).abs() < 1e-7,
        "vertices: {got:e} vs {want:e}"
    );
}

#[test]
fn a_tiny_triangle_matches_the_small_source_limit() {
    let s = 2f64.powi(-24);
    let a = DVec3::new(0.3, -0.2, 1.0);
    let t = Triangle::new([a, a + s * DVec3::X, a + s * DVec3::Y]).unwrap();
    let [v0, v1, v2] = t.vertices();
    let c = (v0 + v1 + v2) / 3.0;
    // Centroid rule: error O((s/d)²) ~ 1e-14 relative.
    let want = t.area() * c.z * c.z / c.length_squared().powi(2);
    let got = polygon_irradiance(&up(), &t.vertices(), 1.0, true).unwrap();
    assert!((got / want - 1.0).abs() < 1e-12, "{got:e} vs {want:e}");
}

#[test]
fn a_far_vertical_square_matches_a_product_rule() {
    // The square x = d, y ∈ [−1, 1], z ∈ [0, 2]: E = ∫∫ z d / (d² + y² + z²)² dy dz.
    let d = 1e5;
    let q = Rectangle::new(DVec3::new(d, -1.0, 0.0), [2.0 * DVec3::Y, 2.0 * DVec3::Z]).unwrap();
    let want = gl(-1.0, 1.0, |y| {
        gl(0.0, 2.0, |z| z * d / (d * d + y * y + z * z).powi(2))
    });
    let got = rectangle_irradiance(&up(), &q, 1.0, true).unwrap();
    assert!((got / want - 1.0).abs() < 1e-12, "{got:e} vs {want:e}");
}

#[test]
fn a_far_disk_near_the_horizon_is_not_zero() {
    // Radius 1 at (D, 0, 1) facing the receiver: E = πR² cosθᵢ cosθₒ / d² up to (R/d)².
    for dist in [1e7, 1e8, 1e12] {
        let c = DVec3::new(dist, 0.0, 1.0);
        let d = steradian::geometry::Disk::new(c, -DVec3::Z, 1.0).unwrap();
        let want = std::f64::consts::PI * (c.z / c.length()).powi(2) / c.length_squared();
        let got = steradian::radiometry::disk_irradiance(&up(), &d, 1.0, true).unwrap();
        assert!(
            (got / want - 1.0).abs() < 1e-12,
            "at {dist:e}: {got:e} vs {want:e}"
        );
    }
}
