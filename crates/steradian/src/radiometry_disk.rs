//! Irradiance from a disk: the closed-form contour integral, clipped at the horizon (a
//! part of [`crate::radiometry`]).
use crate::math::Portable as _;

use super::*;

/// ∫ (α + β cos t + γ sin t)/(A − ρ cos t) dt over [t₁, t₂], t₁ = φ₀ − δ, t₂ = φ₀ + δ
/// with the arc given by its mid-angle φ₀ (cosine and sine) and half-width δ, in closed
/// form without any division by ρ (accurate on the axis ρ → 0 and at the rim A − ρ → 0).
///
/// With S = √((A − ρ)(A + ρ)), κ = √((A + ρ)/(A − ρ)), η = κ − 1 and
/// X(t) = sin(t/2)cos(t/2)/(cos²(t/2) + κ sin²(t/2)):
/// * ∫ dt/D = (Δt + 2Δψ)/S, ψ(t) = atan(ηX(t)) (the unwrapped 2/S·atan(κ tan(t/2)) less t/S);
/// * ∫ cos t/D = ρΔt/(S(A + S)) + (2A/S)·(η/ρ)·Δ[X atan(ηX)/(ηX)], η/ρ = 2/((A−ρ)(κ+1));
/// * ∫ sin t/D = (1/ρ) ln(D₂/D₁) = (Δc/D₁)·ln(1 + x)/x, x = ρΔc/D₁, Δc = cos t₁ − cos t₂.
fn arc_integral(
    coef: [f64; 3],
    a: f64,
    rho: f64,
    a_minus: f64,
    a_plus: f64,
    mid: (f64, f64),
    half: (f64, f64),
) -> f64 {
    let [alpha, beta, gamma] = coef;
    let (cos_mid, sin_mid) = mid;
    let (delta, sin_d) = half;
    let s = (a_minus * a_plus).sqrt();
    let dt = 2.0 * delta;
    let kappa = (a_plus / a_minus).sqrt();
    let eta_over_rho = 2.0 / (a_minus * (kappa + 1.0));
    let eta = rho * eta_over_rho;
    // t₁ = φ₀ − δ, t₂ = φ₀ + δ; half angles from the full angle with sin_cos.
    let phi0 = sin_mid.atan2_p(cos_mid);
    let y = |t: f64| {
        let (sh, ch) = (0.5 * t).sin_cos_p();
        let x = sh * ch / (ch * ch + kappa * sh * sh);
        x * atan_ratio(eta * x)
    };
    let (t1, t2) = (phi0 - delta, phi0 + delta);
    let dy = y(t2) - y(t1);
    let i0 = (dt + 2.0 * eta * dy) / s;
    let j = rho * dt / (s * (a + s)) + (2.0 * a / s) * eta_over_rho * dy;
    // cos t₁ = cos φ₀ cos δ + sin φ₀ sin δ; D₁ = (A − ρ) + ρ(1 − cos t₁) = (A−ρ) + 2ρ sin²(t₁/2).
    let sh1 = (0.5 * t1).sin_p();
    let d1 = a_minus + 2.0 * rho * sh1 * sh1;
    let dc = 2.0 * sin_mid * sin_d;
    let kk = (dc / d1) * log1p_ratio(rho * dc / d1);
    alpha * i0 + beta * j + gamma * kk
}

/// Irradiance of a uniform Lambertian disk of any orientation, partly or wholly below
/// the horizon, in W m⁻² (exact; Stokes/Lambert contour form).
///
/// E = (L/2) |∮ n·(v × dv)/|v|²| over the boundary of the part of the disk above the
/// receiver's tangent plane: a circular arc plus, when the horizon cuts the disk, a chord
/// (one Lambert edge term). Along the arc v(t) = c − P + R(u cos t + w sin t), with u the
/// in-plane direction from the centre toward the foot of the perpendicular from P, the
/// integrand is (α + β cos t + γ sin t)/(A − ρ cos t) with A = ℓ² + r₀² + R², ρ = 2Rr₀
/// (ℓ height of P over the disk plane, r₀ offset of its foot from the centre), and
/// A − ρ = ℓ² + (R − r₀)² formed without cancellation. Its antiderivative is evaluated in a
/// form that never divides by ρ, so the near-axis case is as accurate as the rest. For a
/// whole visible disk the contour integral is 2π[α − β·(−ρ)/(A + S)]/S, S = √((A−ρ)(A+ρ)).
///
/// * Coaxial parallel disk at height h: E = πLR²/(h² + R²).
/// * Lengths are rescaled by a power of two first (E is scale-free), so a tiny or far
///   disk keeps its relative accuracy down to E ~ 1e-300 (no false 0), and a huge near
///   one tends to πL from below.
/// * `two_sided = false`: emits toward `normal` only; E = 0 when P is on the back side.
/// * P in the disk's plane: E = 0.
///
/// ```
/// use steradian::{geometry::{Disk, Receiver}, radiometry::disk_irradiance, DVec3};
/// let r = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
/// let d = Disk::new(DVec3::new(0.0, 0.0, 2.0), -DVec3::Z, 1.0).unwrap();
/// let e = disk_irradiance(&r, &d, 1.0, true).unwrap();
/// assert!((e - std::f64::consts::PI / 5.0).abs() < 1e-15);
/// ```
///
/// # Errors
/// `radiance: must be finite`, `radiance: must be >= 0`, `disk: result is not finite`
/// for coordinates out of range.
pub fn disk_irradiance(r: &Receiver, d: &Disk, radiance: f64, two_sided: bool) -> Result<f64> {
    use std::f64::consts::PI;
    let radiance = check_radiance(radiance)?;
    let n = r.normal();
    let m = d.normal();
    // E depends only on ratios of lengths: bring them near 1 by a power of two, so
    // that (A − ρ)(A + ρ) ~ length⁴ neither overflows (a disk 1e140 away, or of radius
    // 1e100) nor underflows (which turned E into a wrong 0).
    let (dv, rr) = {
        let dv = d.center() - r.point();
        let rr = d.radius();
        let scale = dv.abs().max_element().max(rr);
        if scale > 1e-60 && scale < 1e60 {
            (dv, rr)
        } else {
            // scale ∈ [1e-300, 1e308] here, so the exponent is in [−997, 1024).
            #[allow(clippy::cast_possible_truncation)]
            let f = 2f64.powi(-(scale.log2_p().floor() as i32));
            (dv * f, rr * f)
        }
    };
    let ell = m.dot(dv);
    if ell == 0.0 || (!two_sided && ell >= 0.0) {
        return Ok(0.0);
    }
    // In-plane offset of the centre from the foot, re-orthogonalised against m.
    let q0 = dv - ell * m;
    let q = q0 - m.dot(q0) * m;
    let r0 = q.length();
    let (u, w) = if r0 > 0.0 && r0.is_finite() {
        let u = -q / r0;
        (u, m.cross(u))
    } else {
        crate::math::orthonormal_basis(m)
    };
    let (n_m, n_u, n_w) = (n.dot(m), n.dot(u), n.dot(w));
    let h_c = n.dot(dv);
    let tang = n_u.hypot_p(n_w);
    let k = rr * tang;
    if h_c <= -k {
        return Ok(0.0);
    }
    let a = ell * ell + r0 * r0 + rr * rr;
    let rho = 2.0 * rr * r0;
    let a_minus = ell * ell + (rr - r0) * (rr - r0);
    let a_plus = ell * ell + (rr + r0) * (rr + r0);
    let alpha = rr * rr * n_m;
    let beta = -rr * (ell * n_u + r0 * n_m);
    let gamma = -rr * ell * n_w;
    let total = if h_c >= k {
        let s = (a_minus * a_plus).sqrt();
        let second = beta * rho / (a + s);
        // A far disk seen near grazing (r₀ ≫ ℓ) cancels the two terms to nothing (a disk
        // 1e8 away one unit over the horizon gave 0): integrate its area instead.
        let cancelled = alpha.abs() + second.abs() > 256.0 * (alpha + second).abs();
        match cancelled
            .then(|| crate::area_quadrature::disk_projected_solid_angle(dv, m, rr, n))
            .flatten()
        {
            Some(q) => 2.0 * q,
            None => 2.0 * PI * (alpha + second) / s,
        }
    } else {
        // Visible arc: cos(t − φ₀) ≥ −h_c/k, φ₀ = atan2(n_w, n_u), half-width δ.
        let (cos_mid, sin_mid) = (n_u / tang, n_w / tang);
        let sin_d_k = crate::math::safe_sqrt((k - h_c) * (k + h_c));
        let delta = sin_d_k.atan2_p(-h_c);
        let (cos_d, sin_d) = (-h_c / k, sin_d_k / k);
        let arc = arc_integral(
            [alpha, beta, gamma],
            a,
            rho,
            a_minus,
            a_plus,
            (cos_mid, sin_mid),
            (delta, sin_d),
        );
        // Chord from v(t₂) back to v(t₁), both on the horizon.
        let (cos_t2, sin_t2) = (
            cos_mid * cos_d - sin_mid * sin_d,
            sin_mid * cos_d + cos_mid * sin_d,
        );
        let v2 = dv + rr * (u * cos_t2 + w * sin_t2);
        let e = 2.0 * rr * sin_d * (u * sin_mid - w * cos_mid);
        let v1 = v2 + e;
        let c = v2.cross(e);
        let len = c.length();
        let chord = if len > 0.0 {
            len.atan2_p(v2.dot(v1)) * n.dot(c) / len
        } else {
            0.0
        };
        arc + chord
    };
    let e = (0.5 * radiance * total.abs()).min(PI * radiance);
    crate::error::finite_result("disk", e)
}
