//! Tests of the (θ, φ) grid and of the failure gallery's curves against independent
//! values: closed forms derived by hand, high-order quadrature, symmetry, and the
//! documented biases.

use std::f64::consts::{FRAC_PI_2, PI};

use glam::DVec3;
use steradian::estimate::gallery::{
    Case, CaseJob, f32_disk_errors, fallback_rel_rmse, grazing_irradiance, pole_points,
    theta_phi_cells, theta_phi_convergence, theta_phi_midpoint_closed_form,
    theta_phi_naive_closed_form, theta_phi_naive_limit,
};
use steradian::estimate::quadrature;
use steradian::geometry::Receiver;
use steradian::radiometry::polygon_irradiance;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1e-300)
}

#[test]
fn one_cell_by_hand() {
    // n_θ = n_φ = 1: the centre θ = π/4, cosθ sinθ = 1/2, Δθ = π/2, Δφ = 2π.
    let g = theta_phi_cells(1, 1, 1.0, true).expect("valid grid");
    assert!(close(g.sum, PI * PI / 2.0, 1e-15), "with sinθ: {}", g.sum);
    let n = theta_phi_cells(1, 1, 1.0, false).expect("valid grid");
    let by_hand = (PI / 4.0).cos() * FRAC_PI_2 * 2.0 * PI;
    assert!(close(n.sum, by_hand, 1e-15), "without sinθ: {}", n.sum);
}

#[test]
fn cell_sums_match_their_closed_forms() {
    for l0 in [1.0, 2.5] {
        for nt in [1, 2, 3, 7, 16, 100] {
            for np in [1, 5, 32] {
                let g = theta_phi_cells(nt, np, l0, true).expect("valid grid");
                assert_eq!(g.cells.len(), nt * np, "one value per cell");
                let cf = theta_phi_midpoint_closed_form(nt, l0).expect("valid");
                assert!(
                    close(g.sum, cf, 1e-12),
                    "midpoint {nt}x{np}: {} vs {cf}",
                    g.sum
                );
                assert!(close(g.exact, PI * l0, 1e-15), "exact π L0");
                let n = theta_phi_cells(nt, np, l0, false).expect("valid grid");
                let cfn = theta_phi_naive_closed_form(nt, l0).expect("valid");
                assert!(
                    close(n.sum, cfn, 1e-12),
                    "naive {nt}x{np}: {} vs {cfn}",
                    n.sum
                );
            }
        }
    }
}

#[test]
fn midpoint_error_is_pi_dtheta_squared_over_six_and_naive_tends_to_two_pi() {
    // Δθ/sinΔθ − 1 = Δθ²/6 + 7Δθ⁴/360 + …
    let nt = 200;
    let dt = FRAC_PI_2 / nt as f64;
    let g = theta_phi_cells(nt, 8, 1.0, true).expect("valid grid");
    let series = PI * (dt * dt / 6.0 + 7.0 * dt.powi(4) / 360.0);
    assert!(close(g.error, series, 1e-6), "{} vs {series}", g.error);
    // An independent high-order rule agrees with π to rounding.
    let gauss = quadrature::gauss(40, 2, |_, _, _| 1.0);
    assert!((gauss - PI).abs() < 1e-13, "Gauss–Legendre: {gauss}");
    let n = theta_phi_cells(2000, 4, 1.0, false).expect("valid grid");
    let limit = theta_phi_naive_limit(1.0);
    assert!(close(limit, 2.0 * PI, 1e-15), "limit 2π L0");
    assert!(close(n.sum, limit, 1e-6), "naive sum {} → 2π", n.sum);
}

#[test]
fn convergence_rows_fall_like_one_over_n_and_the_naive_error_stays() {
    let rows = theta_phi_convergence(1.0, 256).expect("valid");
    assert_eq!(rows.len(), 9, "1, 2, …, 256");
    for w in rows.windows(2).skip(2) {
        let ratio = w[0].midpoint / w[1].midpoint;
        assert!((3.9..4.1).contains(&ratio), "error ratio per level {ratio}");
        assert_eq!(
            w[1].cells,
            2 * w[1].n_theta * w[1].n_theta,
            "cells = 2 n_θ²"
        );
    }
    for r in &rows {
        let mid = theta_phi_midpoint_closed_form(r.n_theta, 1.0).expect("valid");
        let naive = theta_phi_naive_closed_form(r.n_theta, 1.0).expect("valid");
        assert!(
            close(r.midpoint_sum, mid, 1e-12),
            "midpoint sum {}",
            r.n_theta
        );
        assert!(close(r.naive_sum, naive, 1e-12), "naive sum {}", r.n_theta);
    }
    let last = rows.last().expect("rows");
    assert!(
        close(last.naive, PI, 1e-4),
        "naive error → π L0: {}",
        last.naive
    );
    assert!(last.gauss < 1e-12, "Gauss error {}", last.gauss);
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
    let r = fallback_rel_rmse(1 << 12).expect("valid");
    assert!((0.58..0.70).contains(&r), "relative RMSE {r}");
}

fn run(case: Case, budget: u64) -> CaseJob {
    let mut job = CaseJob::new(case).expect("case builds");
    let mut guard = 0;
    while !job.is_done() {
        job.step(budget).expect("step");
        guard += 1;
        assert!(guard < 1_000_000, "job ends");
    }
    assert!((job.progress() - 1.0).abs() < 1e-15, "progress 1 when done");
    job
}

fn last_y(job: &CaseJob, k: usize) -> f64 {
    job.series()[k].points.last().expect("a point")[1]
}

#[test]
fn every_case_gives_finite_curves_and_the_failure_shows() {
    for case in Case::ALL {
        let job = run(case, u64::MAX);
        assert!(
            job.series().len() >= 2,
            "{}: two curves at least",
            case.name()
        );
        for s in job.series() {
            assert!(
                s.points.len() >= 5,
                "{}: {} has points",
                case.name(),
                s.label
            );
            assert!(
                s.points.iter().flatten().all(|v| v.is_finite()),
                "{}: {} finite",
                case.name(),
                s.label
            );
        }
        let (bad, good) = (last_y(&job, 0), last_y(&job, 1));
        match case {
            Case::CloseLight => assert!(bad > 5.0 * good, "area {bad} vs solid angle {good}"),
            Case::TinyFarLight => {
                assert!(bad > 0.3, "uniform hemisphere {bad}");
                assert!(good < 1e-2, "solid angle {good}");
            }
            Case::Pole => {
                // Naive limit 2π L0 against π L0: relative error 1.
                assert!((bad - 1.0).abs() < 0.1, "theta-phi-naive {bad}");
                assert!(good < 0.05, "theta-phi {good}");
            }
            Case::SmallRectangleFallback => {
                assert!((0.58..0.70).contains(&bad), "fallback {bad}");
                for p in &job.series()[0].points {
                    let direct = fallback_rel_rmse(p[0] as u64).expect("valid");
                    assert_eq!(
                        p[1].to_bits(),
                        direct.to_bits(),
                        "run by run = all runs at once"
                    );
                }
                assert!(good < 0.05, "solid angle {good}");
            }
            Case::MidpointEdge => {
                let ys: Vec<f64> = job.series()[0].points.iter().map(|p| p[1]).collect();
                assert!(
                    ys.windows(2).any(|w| w[1] > w[0]),
                    "midpoint error is not monotone: {ys:?}"
                );
                assert!(good < 0.01, "jittered solid angle {good}");
            }
            Case::SmallPatch => {
                // Face-on square of side 1 at r: Ω = 4 asin(1/(1 + 4r²)).
                for p in &job.series()[1].points {
                    let exact = 4.0 * (1.0 / (1.0 + 4.0 * p[0] * p[0])).asin();
                    assert!(close(p[1], exact, 1e-12), "ω at r = {}: {}", p[0], p[1]);
                }
                for p in &job.series()[0].points {
                    assert!(close(p[1], 1.0 / (p[0] * p[0]), 1e-12), "dA/r² at {}", p[0]);
                }
                for p in &job.series()[2].points {
                    let exact = 4.0 * (1.0 / (1.0 + 4.0 * p[0] * p[0])).asin();
                    let rel = (1.0 / (p[0] * p[0]) / exact - 1.0).abs();
                    assert!(close(p[1], rel, 1e-9), "relative error at r = {}", p[0]);
                }
                // Far away the error follows (s/r)²/4 (the guide's 1 % at s/r = 0.2).
                let far = job.series()[2].points.last().expect("a point");
                let law = 0.25 / (far[0] * far[0]);
                assert!(close(far[1], law, 0.01), "{} vs (s/r)²/4 = {law}", far[1]);
            }
            Case::Grazing | Case::F32Distance => {}
        }
    }
}

#[test]
fn slicing_does_not_change_the_curves() {
    for case in [
        Case::TinyFarLight,
        Case::SmallRectangleFallback,
        Case::Grazing,
    ] {
        let a = run(case, u64::MAX);
        let b = run(case, 3000);
        assert_eq!(a.series(), b.series(), "{}: same points", case.name());
    }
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

#[test]
fn the_tiny_far_light_is_hit_once_in_millions() {
    let job = CaseJob::new(Case::TinyFarLight).expect("case builds");
    // On-axis square of side s at distance d: Ω = 4 asin((s/2)² / ((s/2)² + d²)).
    let q = 0.005f64 * 0.005;
    let exact = 4.0 * (q / (q + 100.0)).asin();
    let omega = job.solid_angle().expect("a light");
    assert!(close(omega, exact, 1e-12), "Ω {omega} vs {exact}");
    let p = job.hemisphere_hit_probability().expect("a light");
    assert!(close(p, exact / (2.0 * PI), 1e-12), "hit probability {p}");
    assert!(p < 1e-6, "one in millions: {p}");
    let fallback = CaseJob::new(Case::SmallRectangleFallback).expect("case builds");
    let o = fallback.solid_angle().expect("a light");
    assert!(
        (5.8e-4..6.0e-4).contains(&o),
        "the strip is below pbrt's 1e-3 sr: {o}"
    );
    assert!(
        CaseJob::new(Case::Grazing)
            .expect("case builds")
            .solid_angle()
            .is_none(),
        "an analytic case has no light"
    );
}
