//! Tests of the uniform sky's (θ, φ) grid cell by cell against independent values:
//! closed forms derived by hand, a Gauss–Legendre rule and the series of the error.

use std::f64::consts::{FRAC_PI_2, PI};

use steradian::estimate::quadrature::{
    self, theta_phi_cells, theta_phi_convergence, theta_phi_midpoint_closed_form,
    theta_phi_naive_closed_form, theta_phi_naive_limit,
};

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
