//! Properties of polygon irradiance: invariance under rigid motions of the whole scene
//! and under reversal of the vertex order (two-sided), and E ≤ πL.

use proptest::prelude::*;
use std::f64::consts::PI;
use steradian::DVec3;
use steradian::geometry::Receiver;
use steradian::radiometry::polygon_irradiance;

/// A convex polygon: k points on an ellipse in a random plane.
fn polygon(
    k: usize,
    centre: [f64; 3],
    axes: ([f64; 3], [f64; 3]),
    phase: f64,
) -> Option<Vec<DVec3>> {
    let a = DVec3::from_array(axes.0);
    let b0 = DVec3::from_array(axes.1);
    let b = b0 - b0.dot(a) / a.length_squared() * a;
    if a.length() < 0.1 || b.length() < 0.1 {
        return None;
    }
    let c = DVec3::from_array(centre);
    Some(
        (0..k)
            .map(|i| {
                let t = phase + i as f64 * 2.0 * PI / k as f64;
                c + a * t.cos() + b * t.sin()
            })
            .collect(),
    )
}

fn vec3() -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-2.0..2.0f64)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn rigid_motion_and_reversal_invariance(
        k in 3usize..9,
        centre in vec3(),
        a in vec3(),
        b in vec3(),
        phase in 0.0..6.3f64,
        p in vec3(),
        n in vec3(),
        axis in vec3(),
        angle in -3.2..3.2f64,
        shift in vec3(),
        radiance in 0.0..5.0f64,
    ) {
        let Some(verts) = polygon(k, centre, (a, b), phase) else { return Ok(()) };
        let nv = DVec3::from_array(n);
        prop_assume!(nv.length() > 0.1);
        let axis = DVec3::from_array(axis);
        prop_assume!(axis.length() > 0.1);
        let p = DVec3::from_array(p);
        let r = Receiver::new(p, nv).expect("receiver");
        let e = polygon_irradiance(&r, &verts, radiance, true).expect("E");
        prop_assert!(e >= 0.0 && e <= PI * radiance * (1.0 + 1e-15), "E = {e} out of [0, pi L]");

        let rev: Vec<DVec3> = verts.iter().rev().copied().collect();
        let e_rev = polygon_irradiance(&r, &rev, radiance, true).expect("E");
        prop_assert!((e - e_rev).abs() <= 1e-12 * (1.0 + e), "reversal: {e} vs {e_rev}");

        let q = glam::DQuat::from_axis_angle(axis.normalize(), angle);
        let t = DVec3::from_array(shift);
        let moved: Vec<DVec3> = verts.iter().map(|x| q * *x + t).collect();
        let r2 = Receiver::new(q * p + t, q * nv).expect("receiver");
        let e2 = polygon_irradiance(&r2, &moved, radiance, true).expect("E");
        prop_assert!((e - e2).abs() <= 1e-10 * (1.0 + e), "rigid motion: {e} vs {e2}");

        // One-sided: the value on exactly one side, 0 on the other.
        let e_front = polygon_irradiance(&r, &verts, radiance, false).expect("E");
        let e_back = polygon_irradiance(&r, &rev, radiance, false).expect("E");
        prop_assert!(e_front == 0.0 || e_back == 0.0, "one side only: {e_front}, {e_back}");
        prop_assert!((e_front + e_back - e).abs() <= 1e-12 * (1.0 + e), "sides add up");
    }
}
