//! Tests of the hemisphere, sphere, cosine, cone and (θ, φ) warps.
#![allow(clippy::unwrap_used, clippy::type_complexity)] // tests unwrap known-good shapes

mod sampling_common;

use sampling_common::{
    Uniform, assert_estimate, assert_round_trip, chi2_pvalue, integrate_2d, mc_mean, rmse_slope,
};
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use steradian::DVec3;
use steradian::sampling::warps::{
    Cone, cosine_hemisphere_pdf, invert_cosine_hemisphere, invert_cosine_hemisphere_polar,
    invert_theta_phi, invert_uniform_hemisphere, invert_uniform_sphere,
    naive_theta_phi_limit_cap_sky, naive_theta_phi_limit_uniform_sky, sample_cosine_hemisphere,
    sample_cosine_hemisphere_polar, sample_theta_phi, sample_theta_phi_naive,
    sample_uniform_hemisphere, sample_uniform_sphere, theta_phi_pdf, uniform_hemisphere_pdf,
    uniform_sphere_pdf,
};
use steradian::sampling::{DirectionSample, Frame};

type Sampler = fn([f64; 2]) -> DirectionSample;

/// ∫ pdf dω over the sphere by Gauss–Legendre in (θ, φ), split at θ = `split`.
fn pdf_mass(pdf: &dyn Fn(DVec3) -> f64, split: f64) -> f64 {
    let f = |t: f64, p: f64| {
        let (st, ct) = t.sin_cos();
        pdf(DVec3::new(st * p.cos(), st * p.sin(), ct)) * st
    };
    integrate_2d(&f, (0.0, split), (0.0, TAU), 20, 8)
        + integrate_2d(&f, (split, PI), (0.0, TAU), 20, 8)
}

fn cos_plus(d: DVec3) -> f64 {
    d.z.max(0.0)
}

/// f/pdf with the zero-pdf rule: a zero-pdf sample contributes 0.
fn weight(s: DirectionSample, f: f64) -> f64 {
    if s.pdf > 0.0 { f / s.pdf } else { 0.0 }
}

#[test]
fn round_trips() {
    let cases: [(&str, Sampler, fn(DVec3) -> Option<[f64; 2]>); 5] = [
        ("sphere", sample_uniform_sphere, invert_uniform_sphere),
        (
            "hemisphere",
            sample_uniform_hemisphere,
            invert_uniform_hemisphere,
        ),
        ("cosine", sample_cosine_hemisphere, invert_cosine_hemisphere),
        (
            "cosine polar",
            sample_cosine_hemisphere_polar,
            invert_cosine_hemisphere_polar,
        ),
        ("theta-phi", sample_theta_phi, invert_theta_phi),
    ];
    for (name, s, inv) in cases {
        assert_round_trip(name, &|u| s(u).dir, &inv);
    }
    for cone in [
        Cone::new(0.5).unwrap(),
        Cone::new(3.0).unwrap(),
        Cone::from_sphere(1.495_978_707e11, 6.957e8).unwrap(),
    ] {
        assert_round_trip("cone", &|u| cone.sample(u).dir, &|d| cone.invert(d));
    }
}

#[test]
fn pdfs_integrate_to_one() {
    let cases: [(&str, &dyn Fn(DVec3) -> f64); 4] = [
        ("sphere", &|_| uniform_sphere_pdf()),
        ("hemisphere", &uniform_hemisphere_pdf),
        ("cosine", &cosine_hemisphere_pdf),
        ("theta-phi", &theta_phi_pdf),
    ];
    for (name, pdf) in cases {
        let m = pdf_mass(pdf, FRAC_PI_2);
        assert!((m - 1.0).abs() < 1e-12, "{name}: ∫pdf = {m}");
    }
    let cone = Cone::new(0.5).unwrap();
    let m = pdf_mass(&|d| cone.pdf(d), 0.5);
    assert!((m - 1.0).abs() < 1e-12, "cone: ∫pdf = {m}");
    // Every sample's pdf agrees with the pdf function.
    let mut rng = Uniform::new(5);
    for _ in 0..1000 {
        let u = rng.next();
        let s = sample_cosine_hemisphere(u);
        assert!(
            (s.pdf - cosine_hemisphere_pdf(s.dir)).abs() < 1e-15,
            "cosine pdf at {u:?}"
        );
        let s = sample_theta_phi(u);
        assert!(
            (s.pdf - theta_phi_pdf(s.dir)).abs() < 1e-12 * s.pdf,
            "theta-phi pdf at {u:?}"
        );
        let s = cone.sample(u);
        assert!((s.pdf - cone.pdf(s.dir)).abs() == 0.0, "cone pdf at {u:?}");
        assert!((s.dir.length() - 1.0).abs() < 1e-15, "unit cone direction");
    }
}

#[test]
fn tiny_cone_keeps_its_solid_angle() {
    // The Sun from 1 au: Ω = 2π(1 − cosα), sinα = R/d; independent form 4π sin²(α/2).
    let (d, r) = (1.495_978_707e11_f64, 6.957e8_f64);
    let cone = Cone::from_sphere(d, r).unwrap();
    let alpha = (r / d).asin();
    let exact = 4.0 * PI * (0.5 * alpha).sin().powi(2);
    assert!(
        (cone.solid_angle() - exact).abs() < 1e-14 * exact,
        "Sun Ω {} vs {exact}",
        cone.solid_angle()
    );
    // ∫ 1/pdf(sample(u)) du = Ω, and every sample lies inside the cone.
    let mut rng = Uniform::new(9);
    for _ in 0..1000 {
        let s = cone.sample(rng.next());
        assert!(cone.pdf(s.dir) > 0.0, "sample inside the Sun's cone");
        assert!((1.0 / s.pdf - exact).abs() < 1e-14 * exact, "1/pdf = Ω");
    }
    // A cone of 1e-9 rad still samples inside itself with finite pdf.
    let c = Cone::new(1e-9).unwrap();
    let s = c.sample([0.999, 0.3]);
    assert!(s.pdf.is_finite() && c.pdf(s.dir) > 0.0, "1e-9 rad cone");
    assert!(
        Cone::new(0.0).is_err() && Cone::from_sphere(1.0, 2.0).is_err(),
        "bad cones rejected"
    );
}

#[test]
fn estimators_match_exact_values() {
    // ∫_H cosθ dω = π by every sampler.
    let n = 200_000;
    assert_estimate("sphere", n, 1, PI, &|u| {
        let s = sample_uniform_sphere(u);
        weight(s, cos_plus(s.dir))
    });
    assert_estimate("hemisphere", n, 2, PI, &|u| {
        let s = sample_uniform_hemisphere(u);
        weight(s, cos_plus(s.dir))
    });
    assert_estimate("theta-phi", n, 3, PI, &|u| {
        let s = sample_theta_phi(u);
        weight(s, cos_plus(s.dir))
    });
    // Cosine sampling of the cosine integral has zero variance: every sample gives π.
    for s in [sample_cosine_hemisphere, sample_cosine_hemisphere_polar] {
        let m = mc_mean(1000, 4, &|u| {
            let d = s(u);
            weight(d, cos_plus(d.dir))
        });
        assert!((m - PI).abs() < 1e-12, "cosine: {m}");
    }
    // ∫_H cos²θ dω = 2π/3 with cosine sampling.
    assert_estimate("cosine cos²", n, 5, TAU / 3.0, &|u| {
        let s = sample_cosine_hemisphere(u);
        weight(s, s.dir.z * s.dir.z)
    });
    assert_estimate("cosine polar cos²", n, 6, TAU / 3.0, &|u| {
        let s = sample_cosine_hemisphere_polar(u);
        weight(s, s.dir.z * s.dir.z)
    });
    // ∫_cone cosθ dω = π sin²α.
    let cone = Cone::new(1.0).unwrap();
    assert_estimate("cone", n, 7, PI * 1f64.sin().powi(2), &|u| {
        let s = cone.sample(u);
        weight(s, s.dir.z)
    });
}

#[test]
fn naive_theta_phi_is_biased_as_documented() {
    let n = 200_000;
    let est = |f: &dyn Fn(DVec3) -> f64, seed| {
        sampling_common::mean_and_se(n, seed, &|u| {
            let s = sample_theta_phi_naive(u);
            f(s.dir) / s.pdf
        })
    };
    // Uniform sky L = 1: converges to 2π, not π.
    let (m, se) = est(&cos_plus, 11);
    let limit = naive_theta_phi_limit_uniform_sky(1.0);
    assert!((limit - TAU).abs() < 1e-15, "limit is 2π");
    assert!((m - limit).abs() < 4.5 * se, "naive {m} ± {se} vs {limit}");
    assert!((m - PI).abs() > 100.0 * se, "naive is far from the true π");
    // Cap sky of half-angle 0.6: 2π sin α against the true π sin²α.
    let a = 0.6_f64;
    let (m, se) = est(&|d: DVec3| if d.z > a.cos() { d.z } else { 0.0 }, 12);
    let limit = naive_theta_phi_limit_cap_sky(1.0, a);
    assert!((limit - TAU * a.sin()).abs() < 1e-15, "cap limit");
    assert!(
        (m - limit).abs() < 4.5 * se,
        "naive cap {m} ± {se} vs {limit}"
    );
}

#[test]
fn rmse_falls_as_one_over_root_n() {
    let ns = [256, 1024, 4096, 16384];
    let cases: [(&str, Sampler); 5] = [
        ("sphere", sample_uniform_sphere),
        ("hemisphere", sample_uniform_hemisphere),
        ("cosine", sample_cosine_hemisphere),
        ("cosine polar", sample_cosine_hemisphere_polar),
        ("theta-phi", sample_theta_phi),
    ];
    for (name, s) in cases {
        let slope = rmse_slope(&ns, 40, TAU / 3.0, &|n, seed| {
            mc_mean(n, seed, &|u| {
                let d = s(u);
                weight(d, d.dir.z.max(0.0).powi(2))
            })
        });
        assert!((-0.6..=-0.4).contains(&slope), "{name}: slope {slope}");
    }
    let cone = Cone::new(1.0).unwrap();
    let slope = rmse_slope(
        &ns,
        40,
        TAU / 3.0 * (1.0 - 1f64.cos().powi(3)),
        &|n, seed| {
            mc_mean(n, seed, &|u| {
                let d = cone.sample(u);
                weight(d, d.dir.z * d.dir.z)
            })
        },
    );
    assert!((-0.6..=-0.4).contains(&slope), "cone: slope {slope}");
}

fn samples(n: usize, seed: u64, s: &dyn Fn([f64; 2]) -> DVec3) -> Vec<DVec3> {
    let mut rng = Uniform::new(seed);
    (0..n).map(|_| s(rng.next())).collect()
}

#[test]
fn chi2_against_own_pdf() {
    let n = 200_000;
    let z = Frame::from_unit_normal(DVec3::Z);
    let cases: [(&str, Sampler, &dyn Fn(DVec3) -> f64, f64); 5] = [
        (
            "sphere",
            sample_uniform_sphere,
            &|_| uniform_sphere_pdf(),
            PI,
        ),
        (
            "hemisphere",
            sample_uniform_hemisphere,
            &uniform_hemisphere_pdf,
            FRAC_PI_2,
        ),
        (
            "cosine",
            sample_cosine_hemisphere,
            &cosine_hemisphere_pdf,
            FRAC_PI_2,
        ),
        (
            "cosine polar",
            sample_cosine_hemisphere_polar,
            &cosine_hemisphere_pdf,
            FRAC_PI_2,
        ),
        ("theta-phi", sample_theta_phi, &theta_phi_pdf, FRAC_PI_2),
    ];
    for (k, (name, s, pdf, tmax)) in cases.into_iter().enumerate() {
        let p = chi2_pvalue(
            &samples(n, 100 + k as u64, &|u| s(u).dir),
            pdf,
            &z,
            tmax,
            50,
            100,
        );
        assert!(p > 1e-3, "{name}: χ² p = {p}");
    }
    let cone = Cone::new(0.5).unwrap();
    let p = chi2_pvalue(
        &samples(n, 120, &|u| cone.sample(u).dir),
        &|d| cone.pdf(d),
        &z,
        0.6,
        50,
        100,
    );
    assert!(p > 1e-3, "cone: χ² p = {p}");
}

#[test]
fn chi2_rejects_a_wrong_pdf() {
    let z = Frame::from_unit_normal(DVec3::Z);
    let s = samples(200_000, 7, &|u| sample_cosine_hemisphere(u).dir);
    let p = chi2_pvalue(&s, &uniform_hemisphere_pdf, &z, FRAC_PI_2, 50, 100);
    assert!(p < 1e-3, "cosine samples vs uniform pdf: p = {p}");
    let s = samples(200_000, 8, &|u| sample_theta_phi(u).dir);
    let p = chi2_pvalue(&s, &uniform_hemisphere_pdf, &z, FRAC_PI_2, 50, 100);
    assert!(p < 1e-3, "theta-phi samples vs uniform pdf: p = {p}");
}
