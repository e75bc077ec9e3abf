//! Unit tests of the shape constructors (a part of [`crate::geometry`]).
use super::*;

#[test]
fn polygon_rejects_pentagram_and_concave() {
    let star: Vec<DVec3> = (0..5)
        .map(|k| {
            let a = f64::from(k) * 4.0 * std::f64::consts::PI / 5.0;
            DVec3::new(a.cos_p(), a.sin_p(), 0.0)
        })
        .collect();
    let e = Polygon::new(star).unwrap_err();
    assert_eq!(e.to_string(), "vertices: self-intersecting", "pentagram");
    let concave = vec![
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(2.0, 0.0, 0.0),
        DVec3::new(1.0, 0.5, 0.0),
        DVec3::new(2.0, 2.0, 0.0),
        DVec3::new(0.0, 2.0, 0.0),
    ];
    let e = Polygon::new(concave).unwrap_err();
    assert!(e.to_string().starts_with("vertices: not convex"), "{e}");
}

#[test]
fn polygon_normal_follows_order_and_area_is_right() {
    let sq = vec![
        DVec3::new(0.0, 0.0, 1.0),
        DVec3::new(2.0, 0.0, 1.0),
        DVec3::new(2.0, 3.0, 1.0),
        DVec3::new(0.0, 3.0, 1.0),
    ];
    let p = Polygon::new(sq.clone()).unwrap();
    assert!((p.normal() - DVec3::Z).length() < 1e-15, "ccw normal is +z");
    assert!((p.area() - 6.0).abs() < 1e-14, "area 2x3");
    let rev: Vec<DVec3> = sq.into_iter().rev().collect();
    let q = Polygon::new(rev).unwrap();
    assert!((q.normal() + DVec3::Z).length() < 1e-15, "cw normal is -z");
}

#[test]
fn rejects_bad_inputs_with_field_names() {
    assert_eq!(
        Disk::new(DVec3::ZERO, DVec3::Z, 0.0)
            .unwrap_err()
            .to_string(),
        "radius: must be > 0 (got 0)"
    );
    assert_eq!(
        Sphere::new(DVec3::new(f64::NAN, 0.0, 0.0), 1.0)
            .unwrap_err()
            .field(),
        "center"
    );
    assert_eq!(
        Receiver::new(DVec3::ZERO, DVec3::ZERO)
            .unwrap_err()
            .to_string(),
        "normal: must be non-zero"
    );
    assert!(
        Triangle::new([DVec3::ZERO, DVec3::X, 2.0 * DVec3::X]).is_err(),
        "collinear"
    );
    assert!(
        Rectangle::new(DVec3::ZERO, [DVec3::X, DVec3::new(1.0, 1.0, 0.0)]).is_err(),
        "not perpendicular"
    );
    let nonplanar = vec![
        DVec3::new(0.0, 0.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(1.0, 1.0, 0.1),
        DVec3::new(0.0, 1.0, 0.0),
    ];
    assert!(
        Polygon::new(nonplanar)
            .unwrap_err()
            .to_string()
            .contains("not planar"),
        "non-planar quad"
    );
}

#[test]
fn try_unit_is_unit_and_parallel_on_both_of_its_paths() {
    // Order-1 vectors take the one-division fast path, 1e±120 the rescaled one; both
    // give a unit vector along v (independent check: the rescaled form written here).
    let dirs = [
        DVec3::new(0.3, -0.7, 0.2),
        DVec3::new(1.0, 1e-9, -2.0),
        DVec3::new(-5.0, 4.0, 3.0),
    ];
    for d in dirs {
        for scale in [1e-300, 1e-120, 1e-90, 1e-3, 1.0, 7.0, 1e90, 1e120, 1e300] {
            let v = d * scale;
            let u = try_unit(v).expect("non-zero");
            assert!(
                (u.length() - 1.0).abs() < 4e-16,
                "{v}: |u| = {}",
                u.length()
            );
            let m = v.abs().max_element();
            let w = (v / m) / (v / m).length();
            assert!((u - w).length() < 4e-16, "{v}: {u} vs {w}");
        }
    }
    assert_eq!(try_unit(DVec3::ZERO), None);
    assert_eq!(try_unit(DVec3::new(f64::NAN, 0.0, 1.0)), None);
    assert_eq!(try_unit(DVec3::new(f64::INFINITY, 0.0, 1.0)), None);
}
