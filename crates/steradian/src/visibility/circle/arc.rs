//! The Stokes integral of E⊥ along an arc of a rim, in closed form.
//!
//! In the frame (u, w = m × u, m) of the circle, with u the unit vector from the circle's
//! axis towards P's foot (any unit vector of the plane when P is on the axis), the centre
//! relative to P is c = h m + ℓ u and the rim is v(τ) = c + r(u cos τ + w sin τ),
//! τ = t − φ (φ the angle of u from e₁). Then
//! * n·(v × v′) = A + B cos τ + C sin τ with A = r² n·m, B = r(ℓ n·m − h n·u),
//!   C = −r h n·w;
//! * |v|² = D + ρ cos τ with D = h² + ℓ² + r², ρ = 2rℓ, D − ρ = h² + (ℓ − r)² > 0 unless
//!   P is on the rim;
//!
//! and ½ ∫ n·(v × v′)/|v|² dτ = ½ (A J + B K + C S) with
//! * J = ∫ dτ/(D + ρ cos τ) = 2/√(D² − ρ²) · Δθ, θ(τ) the polar angle of
//!   (√(D + ρ) cos(τ/2), √(D − ρ) sin(τ/2)), which turns monotonically;
//! * S = ∫ sin τ dτ/(D + ρ cos τ) = −ln(|v(τ₁)|²/|v(τ₀)|²)/ρ, formed with ln(1 + x)/x so
//!   that it stays accurate as ρ → 0;
//! * K = ∫ cos τ dτ/(D + ρ cos τ) = (Δτ − D J)/ρ for k = ρ/D ≥ ½ (then A J + B K is
//!   formed as (B/ρ) Δτ + (A − B D/ρ) J, the coefficient of J written so that it keeps
//!   its relative accuracy near the rim, where it is O(D − ρ) and J grows like
//!   1/√(D − ρ)), and for smaller k the series (1/D) Σⱼ (−k)ʲ ∫ cos^{j+1} τ dτ (no
//!   cancellation as k → 0, the case of a small or far rim).
use super::Circle;
use crate::math::Portable as _;
use glam::DVec3;
use std::f64::consts::{PI, TAU};

/// ∫ cos τ dτ/(1 + k cos τ) over [τ₀, τ₁] for 0 ≤ k < ½, by the series
/// Σⱼ (−k)ʲ Iⱼ₊₁ with Iₙ = ∫ cosⁿ τ dτ = [cosⁿ⁻¹τ sin τ]/n + (n − 1)/n Iₙ₋₂.
fn cos_series(k: f64, tau0: f64, tau1: f64) -> f64 {
    let (s0, c0) = tau0.sin_cos_p();
    let (s1, c1) = tau1.sin_cos_p();
    // I₀, I₁ and the powers cosⁿ⁻¹ at both ends for n = 1.
    let (mut i_prev, mut i_cur) = (tau1 - tau0, s1 - s0);
    let (mut p0, mut p1) = (1.0, 1.0);
    let mut sum = i_cur;
    let mut factor = 1.0;
    for n in 2..200_u32 {
        p0 *= c0;
        p1 *= c1;
        let nf = f64::from(n);
        let i_next = (p1 * s1 - p0 * s0) / nf + (nf - 1.0) / nf * i_prev;
        i_prev = i_cur;
        i_cur = i_next;
        factor *= -k;
        let term = factor * i_cur;
        sum += term;
        if factor.abs() < 1e-18 {
            break;
        }
    }
    sum
}

impl Circle {
    /// ½ ∫ n·(v × v′)/|v|² dt over the rim arc t ∈ [t₀, t₁] (t₁ − t₀ ∈ [0, 2π]): the arc's
    /// share of E⊥ = ½ ∮ n·(ω × dω), in closed form. `None` where P lies on the rim (the
    /// integrand is singular) or the value is not finite.
    pub(crate) fn projected_arc(&self, n: DVec3, t0: f64, t1: f64) -> Option<f64> {
        let h = self.m.dot(self.c);
        // c's components in the rim's plane, from the basis (not c − h m, whose rounding
        // leaves a part along m when P is near the axis).
        let (l1, l2) = (self.c.dot(self.e1), self.c.dot(self.e2));
        let l = l1.hypot_p(l2);
        let phi = if l > 0.0 { l2.atan2_p(l1) } else { 0.0 };
        let (sp, cp) = phi.sin_cos_p();
        let u = cp * self.e1 + sp * self.e2;
        let w = cp * self.e2 - sp * self.e1;
        let r = self.r;
        let (tau0, tau1) = (t0 - phi, t1 - phi);
        let dtau = t1 - t0;
        let a = r * r * n.dot(self.m);
        let b = r * (l * n.dot(self.m) - h * n.dot(u));
        let c = -r * h * n.dot(w);
        let d = h * h + l * l + r * r;
        let rho = 2.0 * r * l;
        let d_minus = h * h + (l - r) * (l - r);
        let d_plus = d + rho;
        if d_minus <= 0.0 || !(d_plus.is_finite()) {
            return None;
        }
        let root = d_minus.sqrt() * d_plus.sqrt();
        // J by the turning angle of the half-angle vector.
        let j = if dtau >= TAU {
            TAU / root
        } else {
            let (sh0, ch0) = (0.5 * tau0).sin_cos_p();
            let (sh1, ch1) = (0.5 * tau1).sin_cos_p();
            let (x0, y0) = (d_plus.sqrt() * ch0, d_minus.sqrt() * sh0);
            let (x1, y1) = (d_plus.sqrt() * ch1, d_minus.sqrt() * sh1);
            let mut turn = (x0 * y1 - y0 * x1).atan2_p(x0 * x1 + y0 * y1);
            if turn < 0.0 {
                turn += 2.0 * PI;
            }
            2.0 * turn / root
        };
        // S = −ln(1 + x)/ρ, x = ρ (cos τ₁ − cos τ₀)/|v(τ₀)|².
        let den0 = d + rho * tau0.cos_p();
        let dcos = -2.0 * (0.5 * (tau0 + tau1)).sin_p() * (0.5 * dtau).sin_p();
        let x = rho * dcos / den0;
        let log_ratio = if x == 0.0 { 1.0 } else { x.ln_1p_p() / x };
        let s = -(dcos / den0) * log_ratio;
        let k = rho / d;
        let value = if k >= 0.5 {
            // A J + B (Δτ − D J)/ρ = (B/ρ) Δτ + (A − B D/ρ) J, the second coefficient
            // formed without cancellation (it is O(D − ρ) near the rim, where J grows).
            let nm = n.dot(self.m);
            let coef = 0.5 * (nm * ((r - l) * (r + l) - h * h) + h * n.dot(u) * d / l);
            let b_rho = (l * nm - h * n.dot(u)) / (2.0 * l);
            0.5 * (b_rho * dtau + coef * j + c * s)
        } else {
            0.5 * (a * j + b * cos_series(k, tau0, tau1) / d + c * s)
        };
        value.is_finite().then_some(value)
    }
}

#[cfg(test)]
mod tests {
    use super::super::integrate;
    use super::*;
    use rand_core::{Rng, SeedableRng};
    use rand_pcg::Pcg64;

    /// A uniform number in [lo, hi).
    fn uniform(rng: &mut Pcg64, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }

    /// The same integral by adaptive Gauss–Kronrod (an independent method).
    fn by_quadrature(circle: &Circle, n: DVec3, t0: f64, t1: f64, tol: f64) -> f64 {
        let f = |t: f64| {
            let (v, dv) = circle.at(t);
            0.5 * n.dot(v.cross(dv)) / v.length_squared()
        };
        integrate(&f, t0, t1, tol).0
    }

    fn unit(rng: &mut Pcg64) -> DVec3 {
        loop {
            let v = DVec3::new(
                uniform(rng, -1.0, 1.0),
                uniform(rng, -1.0, 1.0),
                uniform(rng, -1.0, 1.0),
            );
            let l = v.length();
            if l > 0.1 && l < 1.0 {
                return v / l;
            }
        }
    }

    #[test]
    fn arcs_match_quadrature_over_scales() {
        let mut rng = Pcg64::seed_from_u64(7);
        let (mut worst, mut checked) = (0.0_f64, 0);
        for case in 0..3000 {
            // Rims from 10⁻⁶ to 10³ of their distance, some seen along their axis.
            let dist = 10f64.powf_p(uniform(&mut rng, -2.0, 3.0));
            let ratio = 10f64.powf_p(uniform(&mut rng, -6.0, 3.0));
            let m = unit(&mut rng);
            let c = if case % 7 == 0 {
                m * dist
            } else {
                unit(&mut rng) * dist
            };
            let circle = Circle::new(c, m, ratio * dist);
            let n = unit(&mut rng);
            let t0 = uniform(&mut rng, 0.0, TAU);
            let len = if case % 5 == 0 {
                TAU
            } else {
                uniform(&mut rng, 0.0, TAU)
            };
            // The arc's scale: the angular radius of the rim, at most 1 (its integrand
            // is at most |v′|/|v| ≤ that ratio).
            let (v, dv) = circle.at(t0);
            let scale = (dv.length() / v.length()).clamp(ratio.min(1.0), 1.0) * len.max(1e-3);
            let Some(got) = circle.projected_arc(n, t0, t0 + len) else {
                continue;
            };
            let want = by_quadrature(&circle, n, t0, t0 + len, 1e-17 * scale);
            let err = (got - want).abs() / scale;
            worst = worst.max(err);
            checked += 1;
            assert!(
                err < 1e-12,
                "case {case}: {got} vs {want} (scale {scale}, ratio {ratio}) {c} {m} {n} {t0} {len}"
            );
        }
        println!("worst {worst:e} over {checked}");
        assert!(checked > 2900, "only {checked} arcs compared");
        assert!(worst > 0.0, "the two methods never differed at all");
    }

    #[test]
    fn a_whole_coaxial_disk_is_its_closed_form() {
        // Disk of radius ρ at height z on the normal: E⊥ = π ρ²/(ρ² + z²).
        for &(rr, z) in &[(1.0, 2.0), (1e-5, 3.0), (1e4, 1.0), (0.3, 1e6)] {
            let circle = Circle::new(DVec3::new(0.0, 0.0, z), DVec3::Z, rr);
            let got = circle.projected_arc(DVec3::Z, 0.0, TAU).unwrap();
            let want = PI * rr * rr / (rr * rr + z * z);
            assert!(
                (got - want).abs() <= 1e-14 * want,
                "{rr} {z}: {got} vs {want}"
            );
        }
    }

    #[test]
    fn a_tilted_off_axis_disk_is_the_disk_formula() {
        // The whole rim of a disk wholly above the horizon gives its E⊥, against the
        // disk's own closed form (a different formula: the rim's contour in the plane).
        use crate::geometry::{Disk, Receiver};
        let mut rng = Pcg64::seed_from_u64(11);
        for _ in 0..200 {
            let centre = DVec3::new(
                uniform(&mut rng, -3.0, 3.0),
                uniform(&mut rng, -3.0, 3.0),
                uniform(&mut rng, 2.0, 6.0),
            );
            let normal = unit(&mut rng);
            let radius = uniform(&mut rng, 0.01, 1.5);
            let circle = Circle::new(centre, normal, radius);
            if !super::super::above_horizon(&circle, DVec3::Z) {
                continue;
            }
            let disk = Disk::new(centre, normal, radius).unwrap();
            let receiver = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
            let want = crate::radiometry::disk_irradiance(&receiver, &disk, 1.0, true).unwrap();
            let got = circle.projected_arc(DVec3::Z, 0.0, TAU).unwrap();
            assert!((got - want).abs() <= 1e-12 * want, "{got} vs {want}");
        }
    }

    #[test]
    fn arcs_seen_from_close_to_the_rim_match_quadrature() {
        // P a distance δ below the rim's plane, under the rim point t = π (D − ρ = δ²): the
        // integrand peaks like 1/δ there, so the quadrature is split at the peak.
        for &delta in &[1e-2, 1e-4, 1e-6] {
            let circle = Circle::new(DVec3::new(1.0, 0.0, delta), DVec3::Z, 1.0);
            let n = DVec3::new(0.0, 0.6, 0.8);
            for &(t0, t1) in &[(2.5, 3.7), (3.0, 3.2), (0.1, 6.0), (3.1, 3.1 + TAU)] {
                let got = circle.projected_arc(n, t0, t1).unwrap();
                let want = [(t0, PI), (PI, t1)]
                    .iter()
                    .map(|&(a, b)| by_quadrature(&circle, n, a, b, 1e-16))
                    .sum::<f64>();
                assert!(
                    (got - want).abs() < 1e-12,
                    "{delta} [{t0}, {t1}]: {got} vs {want}"
                );
            }
            // The whole rim against the parallel disk's closed form: E⊥ = n_z Φ_z,
            // Φ_z = π/2 (1 − (δ² + d² − R²)/√((δ² + d² + R²)² − 4d²R²)) with d = R = 1
            // (Φ_y = 0 by symmetry, Φ_x is multiplied by n_x = 0).
            let phi_z =
                PI / 2.0 * (1.0 - delta * delta / (4.0 * delta * delta + delta.powi(4)).sqrt());
            let got = circle.projected_arc(n, 0.0, TAU).unwrap();
            assert!(
                (got - 0.8 * phi_z).abs() < 1e-14,
                "{delta}: {got} vs {}",
                0.8 * phi_z
            );
        }
    }

    #[test]
    fn a_point_on_the_rim_is_refused() {
        let circle = Circle::new(DVec3::new(1.0, 0.0, 0.0), DVec3::Z, 1.0);
        assert_eq!(circle.projected_arc(DVec3::Z, 0.0, 1.0), None);
    }
}
