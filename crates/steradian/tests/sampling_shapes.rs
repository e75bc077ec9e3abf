//! Tests of the area samplers and of spherical triangle and rectangle sampling on
//! scenes with independent closed forms.
#![allow(clippy::unwrap_used, clippy::type_complexity)] // tests unwrap known-good shapes

mod sampling_common;

use sampling_common::{
    Uniform, assert_estimate, assert_round_trip, chi2_pvalue, integrate_2d, mc_mean, rmse_slope,
};
use std::f64::consts::PI;
use steradian::DVec3;
use steradian::geometry::{Disk, Polygon, Rectangle, Sphere, Triangle};
use steradian::sampling::Frame;
use steradian::sampling::area::{
    PolygonAreaSampler, SphereCapSampler, invert_disk, invert_rectangle, invert_sphere,
    invert_triangle, sample_disk, sample_rectangle, sample_sphere, sample_triangle,
};
use steradian::sampling::spherical_rectangle::SphericalRectangle;
use steradian::sampling::spherical_triangle::SphericalTriangle;
use steradian::sampling::warps::sample_cosine_hemisphere;

/// Irradiance at the origin (normal +Z) of the L = 1 unit square centred at (0, 0, 1)
/// (the GUIDE's anchor scene; also Lambert's formula below).
const E_SQUARE: f64 = 0.752_274_688_454_107;

fn square() -> Rectangle {
    Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::X, DVec3::Y]).unwrap()
}

/// Ω of the centred a × b rectangle at distance d: 4 asin(ab / √((a² + 4d²)(b² + 4d²))).
fn omega_centred(a: f64, b: f64, d: f64) -> f64 {
    4.0 * (a * b / ((a * a + 4.0 * d * d) * (b * b + 4.0 * d * d)).sqrt()).asin()
}

/// Lambert's formula for the projected solid angle ∫ max(0, cosθ) dω of a polygon lying
/// wholly above the receiver's horizon: ½ |Σ Γᵢ n·unit(vᵢ × vᵢ₊₁)|.
fn lambert(p: DVec3, n: DVec3, v: &[DVec3]) -> f64 {
    let k = v.len();
    let s: f64 = (0..k)
        .map(|i| {
            let a = v[i] - p;
            let b = v[(i + 1) % k] - p;
            let c = a.cross(b);
            c.length().atan2(a.dot(b)) * n.dot(c) / c.length()
        })
        .sum();
    0.5 * s.abs()
}

/// Ray–rectangle hit test from the origin.
fn hits(rect: &Rectangle, d: DVec3) -> bool {
    let n = rect.normal();
    let dn = d.dot(n);
    if dn == 0.0 {
        return false;
    }
    let t = rect.corner().dot(n) / dn;
    t > 0.0 && invert_rectangle(t * d, rect).is_some()
}

#[test]
fn lambert_reproduces_the_anchor_value() {
    let e = lambert(DVec3::ZERO, DVec3::Z, &square().vertices());
    assert!((e - E_SQUARE).abs() < 1e-14, "{e}");
}

#[test]
fn area_round_trips() {
    let tri = Triangle::new([
        DVec3::new(0.3, -1.0, 2.0),
        DVec3::new(2.0, 0.5, 1.0),
        DVec3::new(-1.0, 1.5, 0.2),
    ])
    .unwrap();
    assert_round_trip("triangle", &|u| sample_triangle(u, &tri).point, &|x| {
        invert_triangle(x, &tri)
    });
    let r = Rectangle::new(
        DVec3::new(1.0, 2.0, 3.0),
        [DVec3::new(2.0, 1.0, 0.0), DVec3::new(0.0, 0.0, 0.5)],
    )
    .unwrap();
    assert_round_trip("rectangle", &|u| sample_rectangle(u, &r).point, &|x| {
        invert_rectangle(x, &r)
    });
    let d = Disk::new(DVec3::new(1.0, 0.0, 2.0), DVec3::new(1.0, 2.0, 2.0), 0.7).unwrap();
    assert_round_trip("disk", &|u| sample_disk(u, &d).point, &|x| {
        invert_disk(x, &d)
    });
    let s = Sphere::new(DVec3::new(0.0, 1.0, 3.0), 0.5).unwrap();
    assert_round_trip("sphere", &|u| sample_sphere(u, &s).point, &|x| {
        invert_sphere(x, &s)
    });
    let cap = SphereCapSampler::new(DVec3::new(0.2, 0.1, -0.4), &s).unwrap();
    assert_round_trip("sphere cap", &|u| cap.sample(u).point, &|x| cap.invert(x));
    let hex: Vec<DVec3> = (0..6)
        .map(|k| {
            let a = f64::from(k) * PI / 3.0 + 0.1;
            DVec3::new(a.cos(), 0.5 * a.sin(), 1.0 + 0.2 * a.cos())
        })
        .collect();
    let poly = PolygonAreaSampler::new(&Polygon::new(hex).unwrap());
    assert_round_trip("polygon", &|u| poly.sample(u).point, &|x| poly.invert(x));
}

#[test]
fn area_samplers_cover_the_right_solid_angle() {
    // ∫ du / pdf_ω(sample(u)) = Ω, by Gauss–Legendre in u (the integrand is smooth).
    let r = square();
    let q = integrate_2d(
        &|a, b| 1.0 / sample_rectangle([a, b], &r).solid_angle_pdf(DVec3::ZERO),
        (0.0, 1.0),
        (0.0, 1.0),
        20,
        4,
    );
    let exact = omega_centred(1.0, 1.0, 1.0);
    assert!((q - exact).abs() < 1e-13, "rectangle: {q} vs {exact}");
    let poly = PolygonAreaSampler::new(&Polygon::new(r.vertices().to_vec()).unwrap());
    // Each fan triangle's √u₀ map has a square-root kink at its start: integrate in
    // s = √((u₀ − lo)/w), du₀ = 2ws ds, on each half of the CDF.
    let f = |lo: f64, s: f64, b: f64| {
        1.0 / poly
            .sample([lo + 0.5 * s * s, b])
            .solid_angle_pdf(DVec3::ZERO)
            * s
    };
    let q = integrate_2d(&|s, b| f(0.0, s, b), (0.0, 1.0), (0.0, 1.0), 20, 4)
        + integrate_2d(&|s, b| f(0.5, s, b), (0.0, 1.0), (0.0, 1.0), 20, 4);
    assert!((q - exact).abs() < 1e-13, "polygon: {q} vs {exact}");
    // Disk of radius R on axis at height h: Ω = 2π(1 − h/√(h² + R²)).
    let d = Disk::new(DVec3::new(0.0, 0.0, 2.0), DVec3::Z, 1.5).unwrap();
    // The concentric map is smooth within each of the four triangles around the centre
    // of the square: integrate each by the Duffy map (Jacobian 2 · ¼ · s).
    let corners = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]];
    let q: f64 = (0..4)
        .map(|k| {
            let (p1, p2) = (corners[k], corners[k + 1]);
            let g = |s: f64, t: f64| {
                let u = [
                    0.5 + s * (p1[0] - 0.5) + s * t * (p2[0] - p1[0]),
                    0.5 + s * (p1[1] - 0.5) + s * t * (p2[1] - p1[1]),
                ];
                0.5 * s / sample_disk(u, &d).solid_angle_pdf(DVec3::ZERO)
            };
            integrate_2d(&g, (0.0, 1.0), (0.0, 1.0), 20, 2)
        })
        .sum();
    let exact = 2.0 * PI * (1.0 - 2.0 / 6.25f64.sqrt());
    assert!((q - exact).abs() < 1e-13, "disk: {q} vs {exact}");
    // Visible cap: the cone to the sphere, Ω = 2π(1 − √(1 − (R/d)²)).
    let s = Sphere::new(DVec3::new(0.0, 0.0, 3.0), 1.0).unwrap();
    let cap = SphereCapSampler::new(DVec3::ZERO, &s).unwrap();
    let q = integrate_2d(
        &|a, b| 1.0 / cap.sample([a, b]).solid_angle_pdf(DVec3::ZERO),
        (0.0, 1.0),
        (0.0, 1.0),
        20,
        4,
    );
    let exact = 2.0 * PI * (1.0 - (8.0f64 / 9.0).sqrt());
    assert!((q - exact).abs() < 1e-12, "cap: {q} vs {exact}");
}

#[test]
fn spherical_pdfs_integrate_to_one() {
    // ∫_A pdf_ω(ω(x)) |cosθₒ| / R² dA = 1 over the emitter, by Gauss–Legendre on it.
    let r = square();
    let sr = SphericalRectangle::new(DVec3::ZERO, &r).unwrap();
    let f = |a: f64, b: f64| {
        let x = DVec3::new(a - 0.5, b - 0.5, 1.0);
        sr.pdf(x.normalize()) / (x.length_squared() * x.length())
    };
    let q = integrate_2d(&f, (0.0, 1.0), (0.0, 1.0), 20, 4);
    assert!((q - 1.0).abs() < 1e-13, "spherical rectangle ∫pdf = {q}");
    let (a, b, c) = (
        DVec3::new(0.3, -1.0, 2.0),
        DVec3::new(2.0, 0.5, 1.0),
        DVec3::new(-1.0, 1.5, 0.2),
    );
    let tri = Triangle::new([a, b, c]).unwrap();
    let p = DVec3::new(0.1, 0.2, -0.3);
    let st = SphericalTriangle::new(p, &tri).unwrap();
    let n = tri.normal();
    let area2 = 2.0 * tri.area();
    // Duffy map x = a + s(b − a) + st(c − b), dA = 2A s ds dt; points pulled 1e-9 inside.
    let g = |s: f64, t: f64| {
        let x = a + s * (b - a) + s * t * (c - b);
        let x = x + 1e-9 * ((a + b + c) / 3.0 - x);
        let d = x - p;
        st.pdf(d.normalize()) * n.dot(d).abs() / (d.length_squared() * d.length()) * area2 * s
    };
    let q = integrate_2d(&g, (0.0, 1.0), (0.0, 1.0), 20, 4);
    assert!((q - 1.0).abs() < 1e-8, "spherical triangle ∫pdf = {q}");
}

#[test]
fn spherical_round_trips() {
    let r = square();
    let sr = SphericalRectangle::new(DVec3::ZERO, &r).unwrap();
    assert_round_trip("spherical rectangle", &|u| sr.sample(u).dir, &|d| {
        sr.invert(d)
    });
    let oblique = Rectangle::new(
        DVec3::new(0.5, -2.0, 0.3),
        [DVec3::new(0.0, 3.0, 0.0), DVec3::new(1.0, 0.0, 1.0)],
    )
    .unwrap();
    let so = SphericalRectangle::new(DVec3::ZERO, &oblique).unwrap();
    assert_round_trip("oblique spherical rectangle", &|u| so.sample(u).dir, &|d| {
        so.invert(d)
    });
    let tri = Triangle::new([
        DVec3::new(0.3, -1.0, 2.0),
        DVec3::new(2.0, 0.5, 1.0),
        DVec3::new(-1.0, 1.5, 0.2),
    ])
    .unwrap();
    for p in [DVec3::new(0.1, 0.2, -0.3), DVec3::new(0.5, 0.3, 3.0)] {
        let st = SphericalTriangle::new(p, &tri).unwrap();
        assert_round_trip("spherical triangle", &|u| st.sample(u).dir, &|d| {
            st.invert(d)
        });
        // Arvo's map is the same map: its samples invert to the same u.
        assert_round_trip("arvo", &|u| st.sample_arvo(u).dir, &|d| st.invert(d));
    }
}

#[test]
fn estimators_of_the_anchor_irradiance() {
    let n = 100_000;
    let r = square();
    let cos_w = |s: steradian::sampling::DirectionSample| {
        if s.pdf > 0.0 {
            s.dir.z.max(0.0) / s.pdf
        } else {
            0.0
        }
    };
    assert_estimate("cosine + hit", n, 1, E_SQUARE, &|u| {
        let s = sample_cosine_hemisphere(u);
        if hits(&r, s.dir) { cos_w(s) } else { 0.0 }
    });
    assert_estimate("area", n, 2, E_SQUARE, &|u| {
        let s = sample_rectangle(u, &r);
        s.geometry_term(DVec3::ZERO, DVec3::Z) / s.pdf
    });
    let poly = PolygonAreaSampler::new(&Polygon::new(r.vertices().to_vec()).unwrap());
    assert_estimate("polygon area", n, 3, E_SQUARE, &|u| {
        let s = poly.sample(u);
        s.geometry_term(DVec3::ZERO, DVec3::Z) / s.pdf
    });
    let sr = SphericalRectangle::new(DVec3::ZERO, &r).unwrap();
    assert_estimate("spherical rectangle", n, 4, E_SQUARE, &|u| {
        cos_w(sr.sample(u))
    });
    // The two halves of the square cut along a diagonal: E/2 each by symmetry.
    let v = r.vertices();
    let half = Triangle::new([v[0], v[1], v[2]]).unwrap();
    let st = SphericalTriangle::new(DVec3::ZERO, &half).unwrap();
    assert!(
        (st.solid_angle() - 0.5 * omega_centred(1.0, 1.0, 1.0)).abs() < 1e-15,
        "half-square Ω"
    );
    assert_estimate("spherical triangle", n, 5, 0.5 * E_SQUARE, &|u| {
        cos_w(st.sample(u))
    });
    assert_estimate("arvo", n, 6, 0.5 * E_SQUARE, &|u| cos_w(st.sample_arvo(u)));
    assert_estimate("triangle area", n, 7, 0.5 * E_SQUARE, &|u| {
        let s = sample_triangle(u, &half);
        s.geometry_term(DVec3::ZERO, DVec3::Z) / s.pdf
    });
    // Disk of radius R on axis at height h facing the receiver: E = πR²/(R² + h²).
    let d = Disk::new(DVec3::new(0.0, 0.0, 2.0), -DVec3::Z, 1.5).unwrap();
    assert_estimate("disk area", n, 8, PI * 2.25 / 6.25, &|u| {
        let s = sample_disk(u, &d);
        s.geometry_term(DVec3::ZERO, DVec3::Z) / s.pdf
    });
    // Sphere overhead: E = π (R/d)².
    let sph = Sphere::new(DVec3::new(0.0, 0.0, 3.0), 1.0).unwrap();
    let cap = SphereCapSampler::new(DVec3::ZERO, &sph).unwrap();
    assert_estimate("sphere cap", n, 9, PI / 9.0, &|u| {
        let s = cap.sample(u);
        s.geometry_term(DVec3::ZERO, DVec3::Z) / s.pdf
    });
    assert_estimate("whole sphere", n, 10, PI / 9.0, &|u| {
        let s = sample_sphere(u, &sph);
        let visible = (s.point - sph.center()).dot(-sph.center()) > 1.0;
        if visible {
            s.geometry_term(DVec3::ZERO, DVec3::Z) / s.pdf
        } else {
            0.0
        }
    });
}

#[test]
fn rmse_slopes_for_random_points() {
    let r = square();
    let sr = SphericalRectangle::new(DVec3::ZERO, &r).unwrap();
    let v = r.vertices();
    let st =
        SphericalTriangle::new(DVec3::ZERO, &Triangle::new([v[0], v[1], v[2]]).unwrap()).unwrap();
    let ns = [256, 1024, 4096, 16384];
    let cases: [(&str, f64, &dyn Fn([f64; 2]) -> f64); 3] = [
        ("area", E_SQUARE, &|u| {
            let s = sample_rectangle(u, &r);
            s.geometry_term(DVec3::ZERO, DVec3::Z) / s.pdf
        }),
        ("spherical rectangle", E_SQUARE, &|u| {
            let s = sr.sample(u);
            s.dir.z / s.pdf
        }),
        ("spherical triangle", 0.5 * E_SQUARE, &|u| {
            let s = st.sample(u);
            s.dir.z / s.pdf
        }),
    ];
    for (name, exact, f) in cases {
        let slope = rmse_slope(&ns, 40, exact, &|n, seed| mc_mean(n, seed, f));
        assert!((-0.6..=-0.4).contains(&slope), "{name}: slope {slope}");
    }
}

fn samples(n: usize, seed: u64, s: &dyn Fn([f64; 2]) -> DVec3) -> Vec<DVec3> {
    let mut rng = Uniform::new(seed);
    (0..n).map(|_| s(rng.next())).collect()
}

/// The solid-angle pdf of area sampling of `rect` seen from the origin, by ray casting.
fn area_pdf_omega(rect: &Rectangle, d: DVec3) -> f64 {
    let n = rect.normal();
    let t = rect.corner().dot(n) / d.dot(n);
    if t.is_nan() || t <= 0.0 || invert_rectangle(t * d, rect).is_none() {
        return 0.0;
    }
    t * t / (rect.area() * d.dot(n).abs())
}

#[test]
fn chi2_spherical_samplers() {
    let n = 200_000;
    let z = Frame::from_unit_normal(DVec3::Z);
    let r = square();
    let sr = SphericalRectangle::new(DVec3::ZERO, &r).unwrap();
    let tmax = 0.62; // the square's corners are at θ = atan(√½) = 0.6155
    let p = chi2_pvalue(
        &samples(n, 1, &|u| sr.sample(u).dir),
        &|d| sr.pdf(d),
        &z,
        tmax,
        30,
        60,
    );
    assert!(p > 1e-3, "spherical rectangle: p = {p}");
    let p = chi2_pvalue(
        &samples(n, 2, &|u| sample_rectangle(u, &r).point.normalize()),
        &|d| area_pdf_omega(&r, d),
        &z,
        tmax,
        30,
        60,
    );
    assert!(p > 1e-3, "area rectangle: p = {p}");
    // Wrong pdf: area samples judged by the uniform solid-angle pdf.
    let p = chi2_pvalue(
        &samples(n, 3, &|u| sample_rectangle(u, &r).point.normalize()),
        &|d| sr.pdf(d),
        &z,
        tmax,
        30,
        60,
    );
    assert!(p < 1e-3, "area samples vs 1/Ω: p = {p}");
    let tri = Triangle::new([
        DVec3::new(0.3, -1.0, 2.0),
        DVec3::new(2.0, 0.5, 1.0),
        DVec3::new(-1.0, 1.5, 0.2),
    ])
    .unwrap();
    let pt = DVec3::new(0.1, 0.2, -0.3);
    let st = SphericalTriangle::new(pt, &tri).unwrap();
    let axis = st.vertices().iter().sum::<DVec3>().normalize();
    let f = Frame::from_unit_normal(axis);
    let tmax = st
        .vertices()
        .iter()
        .map(|v| v.dot(axis).clamp(-1.0, 1.0).acos())
        .fold(0.0, f64::max)
        + 0.02;
    let p = chi2_pvalue(
        &samples(n, 4, &|u| st.sample(u).dir),
        &|d| st.pdf(d),
        &f,
        tmax,
        30,
        60,
    );
    assert!(p > 1e-3, "spherical triangle: p = {p}");
    let p = chi2_pvalue(
        &samples(n, 5, &|u| st.sample_arvo(u).dir),
        &|d| st.pdf(d),
        &f,
        tmax,
        30,
        60,
    );
    assert!(p > 1e-3, "arvo: p = {p}");
    let cos_tri = |d: DVec3| st.pdf(d) * st.solid_angle() * d.dot(axis).max(0.0);
    let _ = cos_tri;
}

#[test]
fn tiny_and_huge_spherical_triangles() {
    // Edge 1e-4 at distance 1e3, facing P: Ω ≈ A/d² = 5e-15 sr (pbrt-v4 gives up below 3e-4).
    for (size, dist) in [(1e-4, 1e3), (1e-2, 1.0), (1e-3, 1e2)] {
        let c = DVec3::new(0.3, -0.2, dist);
        let tri = Triangle::new([
            c,
            c + DVec3::new(size, 0.0, 0.0),
            c + DVec3::new(0.0, size, 0.0),
        ])
        .unwrap();
        let st = SphericalTriangle::new(DVec3::ZERO, &tri).unwrap();
        // Ω = ∫ cosθₒ / r² dA by Gauss–Legendre on the Duffy map of the triangle.
        let g = c + DVec3::new(size, size, 0.0) / 3.0;
        let [v0, v1, v2] = tri.vertices();
        let omega = integrate_2d(
            &|s, t| {
                let x = v0 + s * (v1 - v0) + s * t * (v2 - v1);
                x.z / x.length().powi(3) * 2.0 * tri.area() * s
            },
            (0.0, 1.0),
            (0.0, 1.0),
            20,
            2,
        );
        assert!(
            (st.solid_angle() / omega - 1.0).abs() < 1e-12,
            "Ω {} vs {omega}",
            st.solid_angle()
        );
        // Every sample is finite and inside; the hit points average to the centroid.
        let mut rng = Uniform::new(77);
        let (mut sum, m) = (DVec3::ZERO, 20_000);
        for _ in 0..m {
            let s = st.sample(rng.next());
            assert!(s.dir.is_finite() && s.pdf.is_finite(), "finite sample");
            assert!(st.contains(s.dir), "inside: {:?}", s.dir);
            let x = s.dir * (dist / s.dir.z);
            sum += x;
        }
        let mean = sum / f64::from(m);
        // Uniform on a right triangle of legs s: SE of each coordinate ≈ s·0.236/√m.
        let se = size * 0.236 / f64::from(m).sqrt();
        assert!(
            (mean.x - g.x).abs() < 4.5 * se && (mean.y - g.y).abs() < 4.5 * se,
            "{size}: mean {mean:?} vs centroid {g:?}"
        );
        // Arvo never returns a NaN either.
        for u in sampling_common::u_grid(10) {
            assert!(st.sample_arvo(u).dir.is_finite(), "arvo finite");
        }
    }
    // Nearly 2π: P 1e-6 above a large triangle.
    let tri = Triangle::new([
        DVec3::new(-1.0, -1.0, 0.0),
        DVec3::new(3.0, -1.0, 0.0),
        DVec3::new(-1.0, 3.0, 0.0),
    ])
    .unwrap();
    let p = DVec3::new(0.0, 0.0, -1e-6);
    let st = SphericalTriangle::new(p, &tri).unwrap();
    assert!(
        st.solid_angle() > 2.0 * PI - 1e-5 && st.solid_angle() < 2.0 * PI,
        "Ω = {}",
        st.solid_angle()
    );
    let v = tri.vertices();
    let exact = lambert(p, DVec3::Z, &v);
    assert_estimate("near 2π", 100_000, 9, exact, &|u| {
        let s = st.sample(u);
        s.dir.z.max(0.0) / s.pdf
    });
    assert_round_trip("near 2π", &|u| st.sample(u).dir, &|d| st.invert(d));
}

#[test]
fn tiny_and_thin_spherical_rectangles() {
    // Tiny rectangle with a corner at the foot of P: Ω = atan(ab / (d √(a² + b² + d²))).
    for (a, b, d) in [(1e-4, 2e-4, 1e2), (1e-3, 1e-3, 1.0), (0.01, 1.0, 3.0)] {
        let r = Rectangle::new(
            DVec3::new(0.0, 0.0, d),
            [DVec3::new(a, 0.0, 0.0), DVec3::new(0.0, b, 0.0)],
        )
        .unwrap();
        let sr = SphericalRectangle::new(DVec3::ZERO, &r).unwrap();
        let exact = (a * b / (d * (a * a + b * b + d * d).sqrt())).atan();
        assert!(
            (sr.solid_angle() / exact - 1.0).abs() < 1e-9,
            "Ω {} vs {exact}",
            sr.solid_angle()
        );
        for u in sampling_common::u_grid(12) {
            let x = sr.sample_point(u);
            assert!(
                x.is_finite() && invert_rectangle(x, &r).is_some(),
                "inside {x:?}"
            );
        }
    }
    // A thin light seen nearly edge-on (pbrt-v4 falls back to area points below 1e-3 sr
    // and is biased by −64% here): E by Lambert's formula.
    let r = Rectangle::new(
        DVec3::new(-1.0, 0.5, 0.01),
        [DVec3::new(2.0, 0.0, 0.0), DVec3::new(0.0, 0.0, 0.02)],
    )
    .unwrap();
    let p = DVec3::ZERO;
    let n = DVec3::new(0.0, 1.0, 1.0).normalize();
    let sr = SphericalRectangle::new(p, &r).unwrap();
    assert!(sr.solid_angle() < 1e-1, "thin: Ω = {}", sr.solid_angle());
    let exact = lambert(p, n, &r.vertices());
    assert_estimate("thin edge-on", 100_000, 11, exact, &|u| {
        let s = sr.sample(u);
        s.dir.dot(n).max(0.0) / s.pdf
    });
    // Its Ω against ∫ |cosθₒ|/r² dA by a Gauss–Legendre product rule over the edges.
    let [e1, e2] = r.edges();
    let m = e1.cross(e2).normalize();
    let quad = integrate_2d(
        &|s, t| {
            let x = r.corner() + s * e1 + t * e2 - p;
            m.dot(x).abs() / x.length().powi(3)
        },
        (0.0, 1.0),
        (0.0, 1.0),
        20,
        8,
    ) * r.area();
    assert!(
        (sr.solid_angle() / quad - 1.0).abs() < 1e-12,
        "thin Ω {} vs {quad}",
        sr.solid_angle()
    );
}
