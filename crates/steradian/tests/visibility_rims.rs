//! Exact visibility where rims meet rims, spheres cut planes and rim-bounded shapes hide a
//! cos θ or cap sky, against independent values written here: closed forms for coaxial
//! configurations, and for caps (spheres, and coaxial disks) a ring quadrature: the
//! directions at angle ρ from an axis form a ring whose arc inside another cap is closed
//! form, and the integral over ρ is done by Gauss–Legendre on pieces between the ring's
//! tangencies, with ρ = m + h sin u so that the square-root ends become smooth.
#![allow(clippy::unwrap_used)] // tests: loud failures

use std::f64::consts::PI;
use steradian::scene::{Evaluation, Scene};

fn eval(text: &str) -> Evaluation {
    Scene::from_toml_str(text).unwrap().evaluate().unwrap()
}

fn receiver(normal: [f64; 3]) -> String {
    format!("[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = {normal:?}\n\n")
}

fn disk(table: &str, c: [f64; 3], r: f64, extra: &str) -> String {
    format!(
        "[[{table}]]\nshape = \"disk\"\ncenter = {c:?}\nnormal = [0.0, 0.0, 1.0]\nradius = {r:?}\n{extra}\n"
    )
}

fn sphere(table: &str, c: [f64; 3], r: f64, extra: &str) -> String {
    format!("[[{table}]]\nshape = \"sphere\"\ncenter = {c:?}\nradius = {r:?}\n{extra}\n")
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on the Legendre recurrence).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let k = k as f64;
                    (p0, p1) = (p1, ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k);
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// ∫ f over [a, b] with ρ = m + h sin u (square-root ends become smooth), in `k` pieces
/// of u, 40 Gauss nodes each.
fn smooth_integral(f: &dyn Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    let gl = gauss_legendre(40);
    let k = 8;
    let mut sum = 0.0;
    for j in 0..k {
        let u0 = -PI / 2.0 + PI * f64::from(j) / f64::from(k);
        let u1 = u0 + PI / f64::from(k);
        let (um, uh) = (0.5 * (u0 + u1), 0.5 * (u1 - u0));
        for &(x, w) in &gl {
            let u = um + uh * x;
            sum += w * uh * h * u.cos() * f(m + h * u.sin());
        }
    }
    sum
}

/// The length of the ring at angle ρ from the z axis that lies in the cap of half-angle
/// α whose axis is at angle γ from z.
fn arc_in_cap(rho: f64, gamma: f64, alpha: f64) -> f64 {
    let den = gamma.sin() * rho.sin();
    if den <= 0.0 {
        return if (rho - gamma).abs() <= alpha {
            2.0 * PI
        } else {
            0.0
        };
    }
    let x = (alpha.cos() - gamma.cos() * rho.cos()) / den;
    2.0 * x.clamp(-1.0, 1.0).acos()
}

/// ∫ g(ρ) (arc of ring ρ in the cap) sin ρ dρ over ρ ∈ [lo, hi], split at the tangencies.
fn ring_integral(g: &dyn Fn(f64) -> f64, lo: f64, hi: f64, gamma: f64, alpha: f64) -> f64 {
    let mut cuts = vec![lo, hi];
    for t in [gamma - alpha, gamma + alpha, alpha - gamma] {
        if t > lo && t < hi {
            cuts.push(t);
        }
    }
    cuts.sort_by(f64::total_cmp);
    cuts.windows(2)
        .map(|w| {
            smooth_integral(
                &|r: f64| g(r) * arc_in_cap(r, gamma, alpha) * r.sin(),
                w[0],
                w[1],
            )
        })
        .sum()
}

fn close(got: f64, want: f64, rel: f64, what: &str) {
    assert!(
        (got - want).abs() <= rel * want.abs(),
        "{what}: {got} vs {want} (rel {:.1e})",
        (got - want).abs() / want.abs()
    );
}

#[test]
fn coaxial_disks_one_in_front_of_the_other() {
    // Front disk r = 1 at z = 1 (cone 45°), back disk r = 3 at z = 2 (cone atan 1.5):
    // the back one is seen on the annulus between the two cones.
    let text = format!(
        "{}{}{}",
        receiver([0.0, 0.0, 1.0]),
        disk("emitter", [0.0, 0.0, 1.0], 1.0, "radiance = 2.0"),
        disk("emitter", [0.0, 0.0, 2.0], 3.0, "radiance = 1.0")
    );
    let e = eval(&text);
    let (sa, sb) = (0.5_f64, 1.5_f64.atan().sin());
    let (ca, cb) = (0.5_f64.sqrt(), 1.5_f64.atan().cos());
    close(e.emitters[0].irradiance, 2.0 * PI * sa, 1e-13, "front");
    close(
        e.emitters[1].irradiance,
        PI * (sb * sb - sa),
        1e-12,
        "back disk",
    );
    close(
        e.emitters[1].visible_solid_angle,
        2.0 * PI * (ca - cb),
        1e-12,
        "back disk Ω",
    );
    assert!(e.occlusion);
    assert!(
        e.error_bound == 0.0,
        "E⊥ along rim arcs is a closed form: {}",
        e.error_bound
    );
}

#[test]
fn an_off_axis_sphere_in_front_of_a_sphere_and_of_a_disk() {
    // The far shape's cone is the cap about the normal (half-angle β); the near sphere's
    // cone is a cap at angle γ with half-angle α, wholly in front: seen is cap β minus
    // cap α. E⊥ = ∫ cos ρ sin ρ (2π − arc in cap α) dρ over [0, β].
    let (cx, cz, r) = (0.5_f64, 2.0_f64, 0.3_f64);
    let d = cx.hypot(cz);
    let (gamma, alpha) = ((cx / cz).atan(), (r / d).asin());
    for (far, beta) in [
        (
            sphere("emitter", [0.0, 0.0, 5.0], 1.5, "radiance = 1.0"),
            (1.5_f64 / 5.0).asin(),
        ),
        (
            disk("emitter", [0.0, 0.0, 4.0], 2.0, "radiance = 1.0"),
            0.5_f64.atan(),
        ),
    ] {
        let text = format!(
            "{}{far}{}",
            receiver([0.0, 0.0, 1.0]),
            sphere("occluder", [cx, 0.0, cz], r, "")
        );
        let e = eval(&text);
        let whole = PI * beta.sin() * beta.sin();
        let hid = ring_integral(&f64::cos, 0.0, beta, gamma, alpha);
        close(
            e.emitters[0].irradiance,
            whole - hid,
            1e-12,
            "E of far shape",
        );
        let omega =
            2.0 * PI * (1.0 - beta.cos()) - ring_integral(&|_| 1.0, 0.0, beta, gamma, alpha);
        close(
            e.emitters[0].visible_solid_angle,
            omega,
            1e-12,
            "Ω of far shape",
        );
        // Ω along a rim is quadrature, and says so: its estimate is reported, small, and
        // covers the distance to the independent value (up to the reference's rounding).
        let err = e.emitters[0].visible_solid_angle_error;
        assert!(err > 0.0 && err < 1e-13, "Ω error estimate {err}");
        assert!(
            (e.emitters[0].visible_solid_angle - omega).abs() <= err + 1e-14 * omega,
            "Ω within its estimate: {} vs {omega} ± {err}",
            e.emitters[0].visible_solid_angle
        );
        assert!(
            e.error_bound == 0.0,
            "E⊥ along rim arcs is a closed form: {}",
            e.error_bound
        );
    }
}

#[test]
fn a_sphere_cutting_a_lamps_plane_hides_its_cone() {
    // A sphere centred on the axis in the plane of a 4 × 4 square lamp (z = 2): every
    // near-side hit is before the plane, so the lamp is seen outside the sphere's cap.
    let text = format!(
        "{}[[emitter]]\nshape = \"rectangle\"\ncorner = [-2.0, -2.0, 2.0]\nedges = [[4.0, 0.0, 0.0], [0.0, 4.0, 0.0]]\n\n{}",
        receiver([0.0, 0.0, 1.0]),
        sphere("occluder", [0.0, 0.0, 2.0], 0.5, "")
    );
    let e = eval(&text);
    // Four corner rectangles 2 × 2 at height 2 (A = B = 1): E⊥ = 4 (A/q) atan(A/q).
    let a = 1.0_f64;
    let q = (1.0 + a * a).sqrt();
    let square = 4.0 * (a / q * (a / q).atan());
    let sin_b = 0.25_f64;
    close(
        e.emitters[0].irradiance,
        square - PI * sin_b * sin_b,
        1e-12,
        "lamp minus cap",
    );
}

#[test]
fn cos_theta_sky_behind_overlapping_spheres() {
    // Sphere B on the normal (half-angle β), sphere A off axis overlapping it: the sky is
    // L0 (2π/3 − ∫ over cap β ∪ cap α of cos²θ dω). Rings about the normal: ring ρ is in
    // the union wholly for ρ < β, else along its arc inside cap α.
    let (beta, gamma) = ((1.0_f64 / 4.0).asin(), 0.35_f64);
    let (ax, az) = (3.0 * gamma.sin(), 3.0 * gamma.cos());
    let alpha = (0.6_f64 / 3.0).asin();
    let text = format!(
        "{}[sky]\nmodel = \"cos_theta\"\nradiance = 0.7\n\n{}{}",
        receiver([0.0, 0.0, 1.0]),
        sphere("emitter", [0.0, 0.0, 4.0], 1.0, "radiance = 1.0"),
        sphere("occluder", [ax, 0.0, az], 0.6, "")
    );
    let e = eval(&text);
    let sq = |r: f64| r.cos() * r.cos();
    let inner = 2.0 * PI * (1.0 - beta.cos().powi(3)) / 3.0;
    let outer = ring_integral(&sq, beta, gamma + alpha, gamma, alpha);
    let want = 0.7 * (2.0 * PI / 3.0 - inner - outer);
    close(e.sky.as_ref().unwrap().irradiance, want, 1e-12, "cos θ sky");
    // The emitter is seen outside cap α (A in front of it: |A| = 3 < 4 − 1).
    let hid = ring_integral(&f64::cos, 0.0, beta, gamma, alpha);
    close(
        e.emitters[0].irradiance,
        PI * beta.sin() * beta.sin() - hid,
        1e-12,
        "lamp",
    );
}

#[test]
fn cap_sky_with_a_sphere_on_its_edge() {
    // Cap sky of half-angle 0.4 about the normal; a sphere whose cone (γ = 0.45,
    // α = 0.15) straddles the cap's edge: the sky is π sin²0.4 minus the cap's part in
    // the sphere's cone, ∫₀^0.4 cos ρ sin ρ (arc in cap α) dρ.
    let (gamma, alpha, big) = (0.45_f64, 0.15_f64, 0.4_f64);
    let d = 3.0;
    let text = format!(
        "{}[sky]\nmodel = \"cap\"\nhalf_angle = {big:?}\nradiance = 5.0\n\n{}",
        receiver([0.0, 0.0, 1.0]),
        sphere(
            "occluder",
            [d * gamma.sin(), 0.0, d * gamma.cos()],
            d * alpha.sin(),
            ""
        )
    );
    let e = eval(&text);
    let hid = ring_integral(&f64::cos, 0.0, big, gamma, alpha);
    let want = 5.0 * (PI * big.sin() * big.sin() - hid);
    close(e.sky.as_ref().unwrap().irradiance, want, 1e-12, "cap sky");
}

#[test]
fn a_sphere_straddling_the_horizon_under_a_cos_theta_sky() {
    // Receiver normal z; sphere axis at γ = 80° from it, half-angle α = 20°. The sky is
    // L0 (2π/3 − ∫ over the sphere's cone above the horizon of cos²θ dω), done here on
    // rings about the sphere's axis: on ring ρ, cos θ = A + B cos φ (A = cos γ cos ρ,
    // B = sin γ sin ρ), positive for |φ| < φ₀, ∫ (A + B cos φ)² dφ in closed form.
    let (gamma, alpha) = (80_f64.to_radians(), 20_f64.to_radians());
    let d = 2.0;
    let text = format!(
        "{}[sky]\nmodel = \"cos_theta\"\nradiance = 1.0\n\n{}",
        receiver([0.0, 0.0, 1.0]),
        sphere(
            "occluder",
            [d * gamma.sin(), 0.0, d * gamma.cos()],
            d * alpha.sin(),
            ""
        )
    );
    let e = eval(&text);
    let ring = |rho: f64| {
        let (a, b) = (gamma.cos() * rho.cos(), gamma.sin() * rho.sin());
        let p0 = if b <= a.abs() {
            if a > 0.0 { PI } else { 0.0 }
        } else {
            (-a / b).acos()
        };
        (2.0 * a * a * p0 + 4.0 * a * b * p0.sin() + b * b * (p0 + p0.sin() * p0.cos())) * rho.sin()
    };
    let kink = 0.5 * PI - gamma;
    let hid = smooth_integral(&ring, 0.0, kink) + smooth_integral(&ring, kink, alpha);
    let want = 2.0 * PI / 3.0 - hid;
    close(e.sky.as_ref().unwrap().irradiance, want, 1e-12, "cos θ sky");
}

#[test]
fn cos_theta_sky_behind_a_half_hidden_disk() {
    // A coaxial disk lamp (cone β) half hidden by a rectangle occluder covering x ≥ 0:
    // the disk adds to what the rectangle hides exactly the half of its cone with x < 0,
    // ∫ cos²θ dω = π (1 − cos³β)/3, and it is seen on that half, E = π sin²β / 2.
    let occ = "[[occluder]]\nshape = \"rectangle\"\ncorner = [0.0, -5.0, 1.0]\nedges = [[5.0, 0.0, 0.0], [0.0, 10.0, 0.0]]\n\n";
    let sky = "[sky]\nmodel = \"cos_theta\"\nradiance = 0.9\n\n";
    let base = receiver([0.0, 0.0, 1.0]);
    let lamp = disk("emitter", [0.0, 0.0, 2.0], 1.0, "radiance = 3.0");
    let with = eval(&format!("{base}{sky}{lamp}{occ}"));
    let without = eval(&format!("{base}{sky}{occ}"));
    let beta = 0.5_f64.atan();
    let drop = 0.9 * PI * (1.0 - beta.cos().powi(3)) / 3.0;
    let (a, b) = (
        with.sky.as_ref().unwrap().irradiance,
        without.sky.as_ref().unwrap().irradiance,
    );
    close(b - a, drop, 1e-11, "sky hidden by the lamp's free half");
    close(
        with.emitters[0].irradiance,
        3.0 * PI * beta.sin() * beta.sin() / 2.0,
        1e-12,
        "lamp",
    );
}

#[test]
fn a_tilted_disk_through_a_square_lamp() {
    // Square lamp [−1, 1]² in z = 2 and a disk lamp tilted 45° about y, centre
    // (0.2, 0, 2), radius 0.5, normal (1, 0, 1)/√2: on the disk z − 2 = −(x − 0.2), so its
    // half x > 0.2 is before the square's plane and its other half beyond. Seen from P
    // both halves project inside the square (|x|, |y| · 2/z < 1), so the near half is
    // seen whole, the far half is hidden whole, and the square is seen outside the near
    // half's projection: E_disk = H, E_square = E⊥(square) − H, H the area integral
    // ∫ cosθᵢ cosθₒ / R² dA over the near half (smooth: Gauss–Legendre in polar
    // coordinates about the disk's centre).
    let s = 0.5_f64.sqrt();
    let text = format!(
        "{}[[emitter]]\nshape = \"rectangle\"\ncorner = [-1.0, -1.0, 2.0]\nedges = [[2.0, 0.0, 0.0], [0.0, 2.0, 0.0]]\n\n[[emitter]]\nshape = \"disk\"\ncenter = [0.2, 0.0, 2.0]\nnormal = [{s:?}, 0.0, {s:?}]\nradius = 0.5\n",
        receiver([0.0, 0.0, 1.0])
    );
    let e = eval(&text);
    let gl = gauss_legendre(40);
    let mut h = 0.0;
    for panel in 0..4 {
        let (p0, p1) = (
            -PI / 2.0 + PI * f64::from(panel) / 4.0,
            -PI / 2.0 + PI * f64::from(panel + 1) / 4.0,
        );
        for &(xp, wp) in &gl {
            let psi = 0.5 * (p0 + p1) + 0.5 * (p1 - p0) * xp;
            for &(xr, wr) in &gl {
                let rho = 0.25 + 0.25 * xr;
                // ex = (s, 0, −s) points to the near half (ψ = 0), ey = y.
                let x = [
                    0.2 + rho * psi.cos() * s,
                    rho * psi.sin(),
                    2.0 - rho * psi.cos() * s,
                ];
                let r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
                let cos_o = (x[0] * s + x[2] * s).abs();
                h += 0.5 * (p1 - p0) * wp * 0.25 * wr * rho * x[2] * cos_o / (r2 * r2);
            }
        }
    }
    let a = 0.5_f64;
    let q = (1.0 + a * a).sqrt();
    let square = 4.0 * (a / q * (a / q).atan());
    close(e.emitters[1].irradiance, h, 1e-12, "disk: its near half");
    close(
        e.emitters[0].irradiance,
        square - h,
        1e-12,
        "square minus the near half",
    );
}

#[test]
fn a_tiny_disk_partly_behind_a_tiny_sphere() {
    // Angular radii 5e-7 (disk r = 1e-6 at z = 2) and 3e-7 (sphere r = 3e-7 at
    // (5e-7, 0, 1)), centres 5e-7 apart: at these angles the cones are plane circles to
    // O(θ²) ~ 1e-13, and the hidden part is their lens,
    // r² acos((d² + r² − R²)/2dr) + R² acos((d² + R² − r²)/2dR) − ½√(…), in units of 1e-14.
    let text = format!(
        "{}{}{}",
        receiver([0.0, 0.0, 1.0]),
        disk("emitter", [0.0, 0.0, 2.0], 1e-6, "radiance = 1.0"),
        sphere("occluder", [5e-7, 0.0, 1.0], 3e-7, "")
    );
    let e = eval(&text);
    let (big, small, d) = (5.0_f64, 3.0_f64, 5.0_f64);
    let lens = small * small * ((d * d + small * small - big * big) / (2.0 * d * small)).acos()
        + big * big * ((d * d + big * big - small * small) / (2.0 * d * big)).acos()
        - 0.5
            * ((-d + small + big) * (d + small - big) * (d - small + big) * (d + small + big))
                .sqrt();
    let em = &e.emitters[0];
    close(
        (em.solid_angle - em.visible_solid_angle) * 1e14,
        lens,
        1e-10,
        "hidden Ω",
    );
    close(
        (em.unoccluded_irradiance - em.irradiance) * 1e14,
        lens,
        1e-10,
        "hidden E",
    );
}
