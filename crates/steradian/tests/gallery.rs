//! Tests of the numbers behind textbook failures against independent values: symmetry,
//! the clipped polygon's upper half, the documented f32 and f64 cut-offs, pbrt-v4's
//! fallback bias and the share of uniform (θ, φ) points near the pole.

use std::f64::consts::PI;

use glam::DVec3;
use steradian::estimate::gallery::{
    f32_disk_errors, fallback_rel_rmse, fallback_run_error, grazing_irradiance, pole_points,
};
use steradian::geometry::{Receiver, Rectangle, Shape};
use steradian::radiometry::{Emitter, Sky, SkyModel, polygon_irradiance};
use steradian::scene::Scene;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1e-300)
}

/// The thin strip seen edge-on (Ω ≈ 5.9e−4 sr, below pbrt-v4's 1e−3 sr threshold).
fn strip() -> Scene {
    let rect = Rectangle::new(
        DVec3::new(0.2, -0.0005, 0.05),
        [DVec3::new(2.0, 0.0, 0.0), DVec3::new(0.0, 0.001, 0.0)],
    )
    .expect("rectangle");
    Scene::new(
        Receiver::new(DVec3::ZERO, DVec3::Z).expect("receiver"),
        None,
        vec![Emitter::new(Shape::Rectangle(rect), 1.0, true).expect("emitter")],
    )
    .expect("scene")
}

#[test]
fn grazing_curve_against_symmetry_and_the_upper_half() {
    // Straddling symmetrically: the unclipped sum cancels to 0 (by symmetry), the clipped
    // value is that of the upper half alone, a polygon wholly above the horizon.
    let (unclipped, clipped) = grazing_irradiance(0.0).expect("valid");
    assert!(unclipped.abs() < 1e-12, "unclipped {unclipped}");
    let upper = [
        DVec3::new(1.0, -0.5, 0.0),
        DVec3::new(1.0, 0.5, 0.0),
        DVec3::new(1.0, 0.5, 0.5),
        DVec3::new(1.0, -0.5, 0.5),
    ];
    let r = Receiver::new(DVec3::ZERO, DVec3::Z).expect("receiver");
    let half = polygon_irradiance(&r, &upper, 1.0, true).expect("upper half");
    assert!(close(clipped, half, 1e-12), "{clipped} vs {half}");
    assert!(clipped > 0.05, "the upper half contributes: {clipped}");
    // Wholly above: both agree; wholly below: the clipped value is 0, unclipped is not.
    let (u, c) = grazing_irradiance(0.6).expect("valid");
    assert!(close(u, c, 1e-12), "above: {u} vs {c}");
    let (u, c) = grazing_irradiance(-0.6).expect("valid");
    assert!(c == 0.0 && u > 0.01, "below: unclipped {u}, clipped {c}");
}

#[test]
fn f32_errors_as_documented() {
    // naive.rs: the f32 textbook form is 100 % off at d = 1e4 R (it gives 0).
    let e = f32_disk_errors(1e4).expect("valid");
    assert!(close(e[0], 1.0, 1e-12), "f32 naive {}", e[0]);
    assert!(e[1] < 1e-6, "f64 naive {}", e[1]);
    assert!(e[2] < 1e-6, "f32 stable {}", e[2]);
    let e = f32_disk_errors(1e8).expect("valid");
    assert!(close(e[1], 1.0, 1e-12), "f64 naive at 1e8 R {}", e[1]);
    assert!(e[2] < 1e-6, "f32 stable at 1e8 R {}", e[2]);
}

#[test]
fn fallback_bias_is_about_minus_64_percent() {
    let r = fallback_rel_rmse(&strip(), 1 << 12, 8, 2026).expect("valid");
    assert!((0.58..0.70).contains(&r), "relative RMSE {r}");
}

#[test]
fn fallback_rmse_is_the_root_mean_square_of_its_runs() {
    let scene = strip();
    let mut sq = 0.0;
    let mut exact = 0.0;
    for run in 0..4 {
        let (e, x) = fallback_run_error(&scene, 256, 9 + run).expect("valid");
        sq += e * e;
        exact = x;
    }
    let by_hand = (sq / 4.0).sqrt() / exact;
    let r = fallback_rel_rmse(&scene, 256, 4, 9).expect("valid");
    assert!(close(r, by_hand, 1e-15), "{r} vs {by_hand}");
    assert!(
        fallback_rel_rmse(&scene, 256, 0, 9).is_err(),
        "no runs: refused"
    );
    let sky_only = Scene::new(
        Receiver::new(DVec3::ZERO, DVec3::Z).expect("receiver"),
        Some(Sky::new(SkyModel::Uniform, 1.0).expect("sky")),
        Vec::new(),
    )
    .expect("scene");
    let e = fallback_run_error(&sky_only, 256, 9).expect_err("no rectangle: refused");
    assert!(
        e.to_string().starts_with("emitter[0]"),
        "names the field: {e}"
    );
}

#[test]
fn uniform_theta_crowds_the_pole() {
    let [tp, uh] = pole_points(20_000, 7).expect("valid");
    assert_eq!(tp.len(), 20_000, "n points");
    // Within 30° of the pole: sinθ < 1/2. Uniform θ: 1/3 of the points; uniform over
    // the hemisphere: the cap's share 1 − cos 30° of the solid angle.
    let share = |v: &[[f64; 2]]| {
        v.iter().filter(|p| p[0].hypot(p[1]) < 0.5).count() as f64 / v.len() as f64
    };
    let (a, b) = (share(&tp), share(&uh));
    assert!((a - 1.0 / 3.0).abs() < 0.015, "uniform θ share {a}");
    let cap = 1.0 - (PI / 6.0).cos();
    assert!(
        (b - cap).abs() < 0.015,
        "uniform hemisphere share {b} vs {cap}"
    );
    assert!(
        tp.iter()
            .chain(&uh)
            .all(|p| p[0].hypot(p[1]) <= 1.0 + 1e-12),
        "top views lie on the unit disk"
    );
}
