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

/// A huge disk near the receiver is not "on" it: a disk of radius R = 1e12 one unit
/// above P (facing it) is accepted, and its irradiance is the on-axis closed form
/// E = πL R² / (R² + h²) (a plane-filling lamp: π L to 1e-24), its solid angle
/// 2π (1 − h / √(h² + R²)). Only a disk through P itself (h = 0) is refused.
#[test]
fn a_disk_of_radius_1e12_one_unit_above_the_receiver_is_accepted() {
    use steradian::scene::Scene;
    let text = |h: f64| {
        format!(
            "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n\n[[emitter]]\n\
             shape = \"disk\"\ncenter = [0.0, 0.0, {h:?}]\nnormal = [0.0, 0.0, -1.0]\n\
             radius = 1e12\nradiance = 1.0\n"
        )
    };
    let scene = Scene::from_toml_str(&text(1.0)).expect("accepted: the receiver is 1 below it");
    let ev = scene.evaluate().expect("evaluated");
    let (r, h) = (1e12f64, 1.0f64);
    let want_e = std::f64::consts::PI * r * r / (r * r + h * h);
    assert!(
        (ev.irradiance / want_e - 1.0).abs() < 1e-12,
        "E {} vs {want_e}",
        ev.irradiance
    );
    let omega = ev.emitters[0].solid_angle;
    // 1 − h/√(h² + R²) = 1 − 1e-12 (to 1e-36): the cancellation-free form.
    let want_omega = 2.0 * std::f64::consts::PI * (1.0 - h / h.hypot(r));
    assert!(
        (omega / want_omega - 1.0).abs() < 1e-12,
        "Ω {omega} vs {want_omega}"
    );
    let refused = Scene::from_toml_str(&text(0.0)).expect_err("a disk through P is refused");
    assert!(refused.to_string().contains("emitter[0]"), "{refused}");
}
