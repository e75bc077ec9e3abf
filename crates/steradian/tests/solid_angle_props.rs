//! Geometric identities of the solid angle, on random inputs: closed surfaces give 4π
//! from inside and 0 from outside, rigid motions change nothing, and reversing the
//! vertex order flips only the sign.

#![allow(clippy::unwrap_used)] // the generated shapes are valid by construction

use proptest::prelude::*;
use std::f64::consts::{PI, TAU};
use steradian::DVec3;
use steradian::geometry::{Disk, Polygon, Rectangle, Triangle};
use steradian::solid_angle;

fn vec3(r: std::ops::Range<f64>) -> impl Strategy<Value = DVec3> {
    (r.clone(), r.clone(), r).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// The six faces of the box [lo, lo + size], each with its normal pointing out.
fn box_faces(lo: DVec3, size: DVec3) -> Vec<Rectangle> {
    let (ex, ey, ez) = (size.x * DVec3::X, size.y * DVec3::Y, size.z * DVec3::Z);
    let hi = lo + size;
    [
        (lo, [ey, ex]),   // z = lo.z, normal −z
        (hi, [-ex, -ey]), // z = hi.z, normal +z
        (lo, [ex, ez]),   // y = lo.y, normal −y
        (hi, [-ez, -ex]), // y = hi.y, normal +y
        (lo, [ez, ey]),   // x = lo.x, normal −x
        (hi, [-ey, -ez]), // x = hi.x, normal +x
    ]
    .into_iter()
    .map(|(c, e)| Rectangle::new(c, e).unwrap())
    .collect()
}

/// A rotation by `angle` about `axis` (Rodrigues).
fn rotate(axis: DVec3, angle: f64, v: DVec3) -> DVec3 {
    let k = axis.normalize();
    let (s, c) = angle.sin_cos();
    v * c + k.cross(v) * s + k * k.dot(v) * (1.0 - c)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn a_closed_box_gives_four_pi_from_inside(
        lo in vec3(-5.0..5.0),
        size in vec3(0.1..10.0),
        f in vec3(0.01..0.99),
    ) {
        let faces = box_faces(lo, size);
        // Make sure the outward orientation is right.
        let centre = lo + 0.5 * size;
        for r in &faces {
            prop_assert!(r.normal().dot(r.corner() - centre) > 0.0, "outward normal");
        }
        let p = lo + f * size;
        let unsigned: f64 = faces.iter().map(|r| solid_angle::rectangle(p, r).unwrap()).sum();
        prop_assert!((unsigned - 4.0 * PI).abs() < 1e-12, "unsigned sum {unsigned}");
        // P is on the back side of every outward face: all signed values positive.
        let signed: f64 =
            faces.iter().map(|r| solid_angle::rectangle_signed(p, r).unwrap()).sum();
        prop_assert!((signed - 4.0 * PI).abs() < 1e-12, "signed sum {signed}");
    }

    #[test]
    fn a_closed_box_gives_zero_from_outside(
        lo in vec3(-5.0..5.0),
        size in vec3(0.1..10.0),
        f in vec3(-3.0..4.0),
        axis in 0usize..3,
        out in prop_oneof![-3.0..-0.01, 1.01..4.0],
    ) {
        let faces = box_faces(lo, size);
        let mut g = f;
        g[axis] = out;
        let p = lo + g * size;
        let signed: f64 =
            faces.iter().map(|r| solid_angle::rectangle_signed(p, r).unwrap()).sum();
        prop_assert!(signed.abs() < 1e-12, "signed sum {signed:e} from {p}");
    }

    #[test]
    fn a_closed_tetrahedron_gives_four_pi_inside_and_zero_outside(
        v in [vec3(-3.0..3.0), vec3(-3.0..3.0), vec3(-3.0..3.0), vec3(-3.0..3.0)],
        w in [0.05..1.0_f64, 0.05..1.0, 0.05..1.0, 0.05..1.0],
        far in vec3(-10.0..10.0),
    ) {
        let vol = (v[1] - v[0]).dot((v[2] - v[0]).cross(v[3] - v[0]));
        prop_assume!(vol.abs() > 0.5);
        let centroid = (v[0] + v[1] + v[2] + v[3]) / 4.0;
        let faces: Vec<Triangle> = [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]
            .iter()
            .map(|&[i, j, k]| {
                let t = Triangle::new([v[i], v[j], v[k]]).unwrap();
                if t.normal().dot(v[i] - centroid) > 0.0 {
                    t
                } else {
                    Triangle::new([v[i], v[k], v[j]]).unwrap()
                }
            })
            .collect();
        let wsum: f64 = w.iter().sum();
        let inside = (w[0] * v[0] + w[1] * v[1] + w[2] * v[2] + w[3] * v[3]) / wsum;
        let total = |p: DVec3| -> f64 {
            faces.iter().map(|t| solid_angle::triangle_signed(p, t).unwrap()).sum()
        };
        let s = total(inside);
        prop_assert!((s - 4.0 * PI).abs() < 1e-12, "inside: {s}");
        // A point outside: beyond the plane of a face, away from the tetrahedron.
        let outside_of = |p: DVec3| faces.iter().any(|t| t.normal().dot(p - t.vertices()[0]) > 1e-3);
        prop_assume!(outside_of(far));
        let s = total(far);
        prop_assert!(s.abs() < 1e-12, "outside: {s:e}");
    }

    #[test]
    fn rigid_motions_leave_triangles_and_disks_unchanged(
        v in [vec3(-1.0..1.0), vec3(-1.0..1.0), vec3(-1.0..1.0)],
        p in vec3(-3.0..3.0),
        axis in vec3(-1.0..1.0),
        angle in 0.0..TAU,
        shift in vec3(-10.0..10.0),
        radius in 0.1..3.0_f64,
    ) {
        prop_assume!(axis.length() > 0.1);
        let Ok(t) = Triangle::new(v) else { return Ok(()) };
        let n = t.normal();
        // Stay clear of the plane and of the edges, where Ω is as sensitive as it gets.
        prop_assume!(n.dot(p - v[0]).abs() > 0.1);
        prop_assume!(t.area() > 0.05);
        let m = |x: DVec3| rotate(axis, angle, x) + shift;
        let moved = Triangle::new(v.map(m)).unwrap();
        let a = solid_angle::triangle_signed(p, &t).unwrap();
        let b = solid_angle::triangle_signed(m(p), &moved).unwrap();
        prop_assert!((a - b).abs() < 1e-12 * a.abs() + 1e-13, "triangle {a} vs {b}");

        let disk = Disk::new(v[0], n, radius).unwrap();
        prop_assume!(n.dot(p - v[0]).abs() > 0.1 * radius);
        let moved = Disk::new(m(v[0]), rotate(axis, angle, n), radius).unwrap();
        let a = solid_angle::disk_signed(p, &disk).unwrap();
        let b = solid_angle::disk_signed(m(p), &moved).unwrap();
        prop_assert!((a - b).abs() < 1e-12 * a.abs() + 1e-13, "disk {a} vs {b}");
    }

    #[test]
    fn reversing_the_vertex_order_flips_only_the_sign(
        mut angles in proptest::collection::vec(0.0..TAU, 3..9),
        radius in 0.2..3.0_f64,
        centre in vec3(-2.0..2.0),
        axis in vec3(-1.0..1.0),
        tilt in 0.0..PI,
        p in vec3(-4.0..4.0),
    ) {
        prop_assume!(axis.length() > 0.1);
        angles.sort_by(f64::total_cmp);
        // Distinct angles, no gap of π or more (else the vertices could be collinear).
        let k = angles.len();
        let gaps_ok = (0..k).all(|i| {
            let g = if i + 1 < k { angles[i + 1] - angles[i] } else { angles[0] + TAU - angles[i] };
            g > 0.05 && g < PI - 0.05
        });
        prop_assume!(gaps_ok);
        let vs: Vec<DVec3> = angles
            .iter()
            .map(|a| centre + rotate(axis, tilt, radius * DVec3::new(a.cos(), a.sin(), 0.0)))
            .collect();
        let poly = Polygon::new(vs.clone()).unwrap();
        prop_assume!(poly.normal().dot(p - vs[0]).abs() > 1e-3);
        let rev = Polygon::new(vs.into_iter().rev().collect()).unwrap();
        let a = solid_angle::polygon_signed(p, &poly).unwrap();
        let b = solid_angle::polygon_signed(p, &rev).unwrap();
        prop_assert!((a + b).abs() < 1e-13 * a.abs() + 1e-15, "{a} vs {b}");
        prop_assert!(
            (solid_angle::polygon(p, &poly).unwrap() - solid_angle::polygon(p, &rev).unwrap()).abs()
                < 1e-13 * a.abs() + 1e-15,
            "unsigned values agree"
        );
    }
}
