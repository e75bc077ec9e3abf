//! Solid angles of tiny far rectangles against the small-source limit A cosθ / d²
//! (relative error O((s/d)²)): the edges must not be rounded into corner + edge.
#![allow(clippy::unwrap_used)]

use steradian::DVec3;
use steradian::geometry::Rectangle;
use steradian::solid_angle;

#[test]
fn a_tiny_far_rectangle_keeps_its_digits() {
    let corner = DVec3::new(1000.0, 2000.0, 3000.0);
    for side in [1e-6, 1e-4] {
        let r = Rectangle::new(corner, [side * DVec3::X, side * DVec3::Y]).unwrap();
        let c = corner + DVec3::new(0.5 * side, 0.5 * side, 0.0);
        let want = side * side * c.z / c.length().powi(3);
        let got = solid_angle::rectangle(DVec3::ZERO, &r).unwrap();
        assert!(
            (got / want - 1.0).abs() < 1e-12,
            "side {side:e}: {got:e} vs {want:e}"
        );
    }
}

#[test]
fn a_tiny_far_tilted_rectangle_keeps_its_digits() {
    // Edges along (1, 1, 0)/√2 and (0, 0, 1) scaled, at (−700, 1e3, 50).
    let corner = DVec3::new(-700.0, 1e3, 50.0);
    let s = 3e-7;
    let e1 = s * DVec3::new(1.0, 1.0, 0.0) / 2f64.sqrt();
    let e2 = 2.0 * s * DVec3::Z;
    let r = Rectangle::new(corner, [e1, e2]).unwrap();
    let c = corner + 0.5 * (e1 + e2);
    let normal = e1.cross(e2).normalize();
    let want = (s * 2.0 * s) * normal.dot(c).abs() / c.length().powi(3);
    let got = solid_angle::rectangle(DVec3::ZERO, &r).unwrap();
    assert!((got / want - 1.0).abs() < 1e-12, "{got:e} vs {want:e}");
}
