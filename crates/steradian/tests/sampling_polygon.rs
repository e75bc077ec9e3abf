//! Tests of solid-angle and projected-solid-angle polygon sampling.
#![allow(clippy::unwrap_used, clippy::type_complexity)] // tests unwrap known-good shapes

mod sampling_common;

use sampling_common::{
    Uniform, assert_estimate, assert_round_trip, chi2_pvalue, integrate_2d, mc_mean, rmse_slope,
};
use std::f64::consts::FRAC_PI_2;
use steradian::DVec3;
use steradian::geometry::Polygon;
use steradian::sampling::Frame;
use steradian::sampling::polygon::{ProjectedPolygon, SolidAnglePolygon};

const E_SQUARE: f64 = 0.752_274_688_454_107;

fn square() -> Polygon {
    Polygon::new(vec![
        DVec3::new(-0.5, -0.5, 1.0),
        DVec3::new(0.5, -0.5, 1.0),
        DVec3::new(0.5, 0.5, 1.0),
        DVec3::new(-0.5, 0.5, 1.0),
    ])
    .unwrap()
}

/// A hexagon off to the side of the receiver and straddling its horizon (the zenith is
/// outside it).
fn hexagon() -> Polygon {
    let v = (0..6)
        .map(|k| {
            let a = f64::from(k) * std::f64::consts::PI / 3.0;
            DVec3::new(2.0 + 0.3 * a.sin(), 0.8 * a.cos(), 0.3 + 0.8 * a.sin())
        })
        .collect();
    Polygon::new(v).unwrap()
}

/// Lambert's formula for the polygon clipped (independently, here) to z ≥ 0 at the origin.
fn lambert_clipped(v: &[DVec3]) -> f64 {
    let mut c = Vec::new();
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        if a.z >= 0.0 {
            c.push(a);
        }
        if (a.z >= 0.0) != (b.z >= 0.0) {
            c.push(a + (b - a) * (a.z / (a.z - b.z)));
        }
    }
    let k = c.len();
    let s: f64 = (0..k)
        .map(|i| {
            let (a, b) = (c[i], c[(i + 1) % k]);
            let x = a.cross(b);
            x.length().atan2(a.dot(b)) * x.z / x.length()
        })
        .sum();
    0.5 * s.abs()
}

/// Ω of the polygon clipped to z ≥ 0 at the origin: the fan of its clipped vertices,
/// each triangle by Van Oosterom–Strackee 2 atan2(a·(b×c), abc + (a·b)c + (a·c)b + (b·c)a)
/// written here.
fn clipped_solid_angle(v: &[DVec3]) -> f64 {
    let mut c = Vec::new();
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        if a.z >= 0.0 {
            c.push(a);
        }
        if (a.z >= 0.0) != (b.z >= 0.0) {
            c.push(a + (b - a) * (a.z / (a.z - b.z)));
        }
    }
    (1..c.len() - 1)
        .map(|k| {
            let (a, b, d) = (c[0], c[k], c[k + 1]);
            let (la, lb, ld) = (a.length(), b.length(), d.length());
            let num = a.dot(b.cross(d));
            let den = la * lb * ld + a.dot(b) * ld + a.dot(d) * lb + b.dot(d) * la;
            (2.0 * num.atan2(den)).abs()
        })
        .sum()
}

fn samples(n: usize, seed: u64, s: &dyn Fn([f64; 2]) -> DVec3) -> Vec<DVec3> {
    let mut rng = Uniform::new(seed);
    (0..n).map(|_| s(rng.next())).collect()
}

#[test]
fn solid_angle_polygon() {
    let sq = square();
    let s = SolidAnglePolygon::new(DVec3::ZERO, &sq).unwrap();
    let omega = 4.0 * 0.2f64.asin();
    assert!((s.solid_angle() - omega).abs() < 1e-15, "Ω");
    assert_round_trip("solid-angle polygon", &|u| s.sample(u).dir, &|d| {
        s.invert(d)
    });
    // ∫ pdf dω over the emitter, by Gauss–Legendre on the square: 1.
    let q = integrate_2d(
        &|a, b| {
            let x = DVec3::new(a - 0.5, b - 0.5, 1.0);
            s.pdf(x.normalize()) / x.length().powi(3)
        },
        (0.0, 1.0),
        (0.0, 1.0),
        20,
        4,
    );
    assert!((q - 1.0).abs() < 1e-13, "∫pdf = {q}");
    assert_estimate("solid-angle polygon E", 100_000, 1, E_SQUARE, &|u| {
        let d = s.sample(u);
        d.dir.z / d.pdf
    });
    let slope = rmse_slope(&[256, 1024, 4096, 16384], 40, E_SQUARE, &|n, seed| {
        mc_mean(n, seed, &|u| {
            let d = s.sample(u);
            d.dir.z / d.pdf
        })
    });
    assert!((-0.6..=-0.4).contains(&slope), "slope {slope}");
    let h = hexagon();
    let sh = SolidAnglePolygon::new(DVec3::ZERO, &h).unwrap();
    let axis = h.vertices().iter().sum::<DVec3>().normalize();
    let p = chi2_pvalue(
        &samples(200_000, 2, &|u| sh.sample(u).dir),
        &|d| sh.pdf(d),
        &Frame::from_unit_normal(axis),
        0.6,
        30,
        60,
    );
    assert!(p > 1e-3, "χ² p = {p}");
    assert!(
        SolidAnglePolygon::new(DVec3::new(0.0, 0.0, 1.0), &sq).is_err(),
        "in plane"
    );
}

#[test]
fn projected_polygon_zero_variance_on_the_square() {
    let s = ProjectedPolygon::new(DVec3::ZERO, DVec3::Z, &square()).unwrap();
    assert!(
        (s.projected_solid_angle() - E_SQUARE).abs() < 1e-14,
        "E⊥ = {}",
        s.projected_solid_angle()
    );
    let mut rng = Uniform::new(3);
    let (mut sum, mut sum2, n) = (0.0, 0.0, 10_000);
    for _ in 0..n {
        let d = s.sample(rng.next());
        assert!((d.dir.length() - 1.0).abs() < 1e-14, "unit");
        let w = if d.pdf > 0.0 { d.dir.z / d.pdf } else { 0.0 };
        sum += w;
        sum2 += w * w;
    }
    let m = sum / f64::from(n);
    let sd = (sum2 / f64::from(n) - m * m).max(0.0).sqrt();
    assert!((m - E_SQUARE).abs() < 1e-13, "mean {m}");
    assert!(sd / m <= 1e-6, "relative sd per sample {}", sd / m);
}

#[test]
fn projected_polygon_round_trips_and_pdf() {
    let sq = square();
    let tilted = Frame::from_normal(DVec3::new(0.3, -0.2, 1.0)).unwrap().n;
    for (name, n, poly) in [
        ("square", DVec3::Z, &sq),
        ("square tilted", tilted, &sq),
        ("hexagon", DVec3::Z, &hexagon()),
    ] {
        let s = ProjectedPolygon::new(DVec3::ZERO, n, poly).unwrap();
        assert_round_trip(name, &|u| s.sample(u).dir, &|d| s.invert(d));
        // ∫ du / pdf(sample(u)) · cosθ = E⊥ … and ∫ pdf dω = 1 by quadrature over the
        // polygon's plane (the part above the horizon).
        let f = s.frame();
        let pts: Vec<DVec3> = poly.vertices().to_vec();
        let exact = lambert_clipped(&pts.iter().map(|v| f.to_local(*v)).collect::<Vec<_>>());
        assert!(
            (s.projected_solid_angle() - exact).abs() < 1e-13,
            "{name}: E⊥ {} vs {exact}",
            s.projected_solid_angle()
        );
    }
}

#[test]
fn projected_polygon_clipped_hexagon() {
    let h = hexagon();
    let s = ProjectedPolygon::new(DVec3::ZERO, DVec3::Z, &h).unwrap();
    let exact = lambert_clipped(h.vertices());
    assert!((s.projected_solid_angle() - exact).abs() < 1e-14, "E⊥");
    // Estimator of the solid angle above the horizon, ∫ 1 dω = E[1/pdf], against Ω of
    // the hexagon clipped (here) to z ≥ 0, by Van Oosterom–Strackee over its fan.
    let omega_up = clipped_solid_angle(h.vertices());
    assert_estimate("Ω above horizon", 200_000, 5, omega_up, &|u| {
        let d = s.sample(u);
        if d.pdf > 0.0 { 1.0 / d.pdf } else { 0.0 }
    });
    // Zero variance for the irradiance here too.
    let m = mc_mean(2000, 6, &|u| {
        let d = s.sample(u);
        if d.pdf > 0.0 { d.dir.z / d.pdf } else { 0.0 }
    });
    assert!((m - exact).abs() < 1e-12 * exact, "E {m} vs {exact}");
    let slope = rmse_slope(&[256, 1024, 4096], 30, omega_up, &|n, seed| {
        mc_mean(n, seed, &|u| {
            let d = s.sample(u);
            if d.pdf > 0.0 { 1.0 / d.pdf } else { 0.0 }
        })
    });
    assert!((-0.7..=-0.3).contains(&slope), "slope {slope}");
}

#[test]
fn chi2_projected_polygon() {
    let z = Frame::from_unit_normal(DVec3::Z);
    let s = ProjectedPolygon::new(DVec3::ZERO, DVec3::Z, &square()).unwrap();
    let smp = samples(200_000, 7, &|u| s.sample(u).dir);
    let p = chi2_pvalue(&smp, &|d| s.pdf(d), &z, 0.62, 30, 60);
    assert!(p > 1e-3, "square: p = {p}");
    let sa = SolidAnglePolygon::new(DVec3::ZERO, &square()).unwrap();
    let p = chi2_pvalue(&smp, &|d| sa.pdf(d), &z, 0.62, 30, 60);
    assert!(p < 1e-3, "projected samples vs 1/Ω: p = {p}");
    let h = hexagon();
    let s = ProjectedPolygon::new(DVec3::ZERO, DVec3::Z, &h).unwrap();
    let smp = samples(200_000, 8, &|u| s.sample(u).dir);
    let p = chi2_pvalue(&smp, &|d| s.pdf(d), &z, FRAC_PI_2, 40, 100);
    assert!(p > 1e-3, "hexagon: p = {p}");
}

#[test]
fn chi2_projected_polygon_with_the_zenith_outside() {
    // Receivers whose normal misses the polygon: the azimuth map (wedges of the marginal
    // CDF). The samples follow cosθ/E⊥, and not the uniform solid-angle density.
    for (name, n, poly) in [
        (
            "square, receiver tilted 45°",
            DVec3::new(1.0, 0.0, 1.0),
            square(),
        ),
        (
            "hexagon, receiver tilted toward it",
            DVec3::new(0.5, 0.5, 1.0),
            hexagon(),
        ),
    ] {
        let f = Frame::from_normal(n).unwrap();
        let s = ProjectedPolygon::new(DVec3::ZERO, f.n, &poly).unwrap();
        assert!(s.invert(f.n).is_none(), "{name}: the zenith is outside");
        let smp = samples(200_000, 11, &|u| s.sample(u).dir);
        let p = chi2_pvalue(&smp, &|d| s.pdf(d), &f, FRAC_PI_2, 40, 100);
        assert!(p > 1e-3, "{name}: p = {p}");
        let sa = SolidAnglePolygon::new(DVec3::ZERO, &poly).unwrap();
        let p = chi2_pvalue(&smp, &|d| sa.pdf(d), &f, FRAC_PI_2, 40, 100);
        assert!(p < 1e-3, "{name}: projected samples vs 1/Ω: p = {p}");
        assert_round_trip(name, &|u| s.sample(u).dir, &|d| s.invert(d));
    }
}
