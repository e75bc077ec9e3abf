//! Solid angle of a disk: Paxton's Heuman-Lambda form through Carlson's integrals near
//! the disk, the exterior Legendre series far from it (a part of [`crate::solid_angle`]).
use crate::math::Portable as _;

use super::{on_shape, robust_length};
use crate::error::{Error, Result, finite_result, finite_vec};
use crate::geometry::Disk;
use glam::DVec3;
use std::f64::consts::TAU;

/// Distance from the disk centre, in radii, beyond which [`disk_signed`] sums the
/// exterior Legendre series instead of the elliptic form.
pub const DISK_SERIES_DISTANCE: f64 = 3.0;

/// Ω on the front side of a unit disk (R = 1), P at height `l` > 0 over a point at
/// distance `r0` from the centre: Paxton's (1959) Heuman-Lambda form,
/// Ω = πΛ₀(ξ, k) − (2L/Rmax)K(m) for r₀ ≥ 1 and 2π − πΛ₀(ξ, k) − (2L/Rmax)K(m) for
/// r₀ < 1, with ξ = atan(L/|1 − r₀|), Rmax² = L² + (r₀+1)², m = k² = 4r₀/Rmax² and
/// 1 − m = (L² + (1−r₀)²)/Rmax² formed without cancellation. Heuman's Lambda is
/// Λ₀(ξ, k) = (2/π)[E(m)F(ξ|1−m) − K(m)(F(ξ|1−m) − E(ξ|1−m))], all through Carlson's
/// integrals: K = RF(0, 1−m, 1), E = 2RG(0, 1−m, 1), F(ξ|1−m) = s RF(c², c² + m s², 1)
/// and F − E = ((1−m)/3) s³ RD(c², c² + m s², 1), where s = L/ρ, c = |1 − r₀|/ρ,
/// ρ = √(L² + (1 − r₀)²) come from the geometry without trigonometry. `r0_minus_1`
/// is r₀ − 1 formed without cancellation by the caller.
///
/// This form is smooth across the rim (Λ₀(π/2, k) = 1 gives Ω = π − (2L/Rmax)K at
/// r₀ = 1) and keeps full accuracy near the rim at low height, where the equivalent
/// Π(n|m) form depends on the difference of two nearly equal Carlson arguments.
fn disk_front_elliptic(l: f64, r0: f64, r0_minus_1: f64) -> Result<f64> {
    if r0 == 0.0 {
        // On the axis: Ω = 2π(1 − L/s) = 2π/(s(s + L)), s = √(L² + 1).
        let s = (l * l + 1.0).sqrt();
        return Ok(TAU / (s * (s + l)));
    }
    let elliptic = |e: &str| Error::invalid("disk", format!("elliptic integral failed: {e}"));
    let rmax2 = l * l + (r0 + 1.0) * (r0 + 1.0);
    let rmax = rmax2.sqrt();
    let kc2 = (l * l + r0_minus_1 * r0_minus_1) / rmax2;
    let m = 4.0 * r0 / rmax2;
    // When 1 − m underflows (L and |1 − r₀| below 1e−154) K is infinite but every term
    // it enters, (2L/Rmax)K and K(F − E) ∝ (1 − m)K, is below 1e−150 of Ω: drop them.
    let k = if kc2 < f64::MIN_POSITIVE {
        0.0
    } else {
        ellip::elliprf(0.0, kc2, 1.0).map_err(elliptic)?
    };
    let e = 2.0 * ellip::elliprg(0.0, kc2, 1.0).map_err(elliptic)?;
    let rho = l.hypot_p(r0_minus_1);
    let (s, c) = (l / rho, r0_minus_1.abs() / rho);
    let (c2, s2) = (c * c, s * s);
    let y = c2 + m * s2;
    let f = s * ellip::elliprf(c2, y, 1.0).map_err(elliptic)?;
    let f_minus_e = (kc2 / 3.0) * s2 * s * ellip::elliprd(c2, y, 1.0).map_err(elliptic)?;
    // π Λ₀(ξ, k)
    let pi_lambda = 2.0 * (e * f - k * f_minus_e);
    let pref = 2.0 * l / rmax;
    Ok(if r0 < 1.0 {
        TAU - pi_lambda - pref * k
    } else {
        pi_lambda - pref * k
    })
}

/// Signed Ω/(2π) of a unit disk from a point at distance `dist` ≥ 3 from its centre,
/// with cos θ = `x` (θ from the normal): the exterior expansion
/// Ω/(2π) = Σₙ₌₁^∞ (−1)ⁿ⁺¹ cₙ (1/d)²ⁿ P₂ₙ₋₁(x), cₙ = C(2n, n)/4ⁿ
/// (the on-axis series of 1 − z/√(z² + 1), continued off the axis by Legendre
/// polynomials; this is positive on the front side).
///
/// Convergence: with q = 1/d² ≤ 1/9, |Pₗ(x)| ≤ |x|·l(l+1)/2 gives
/// |term n| ≤ cₙ qⁿ |x| n(2n−1), while |Ω/(2π)| ≥ (q|x|/2)(1 − Σₙ≥₂ 2cₙ qⁿ⁻¹ n(2n−1))
/// ≥ 0.36·q|x|/2. The loop stops when cₙ qⁿ⁻¹ n(2n−1) < 1e−18, after which the tail
/// (ratio ≤ q·(2n+1)(n+1)/((2n−1)n) < 1/2) is below 2e−18·q|x|: a relative truncation
/// error below 1.2e−17 for every x.
fn disk_series(dist: f64, x: f64) -> f64 {
    let q = (1.0 / dist) * (1.0 / dist);
    // P_{l-1}, P_l with l odd; start at l = 1.
    let (mut pm, mut pl) = (1.0, x);
    let mut l = 1.0_f64;
    let mut c = 0.5; // c_1
    let mut qn = q;
    let mut sum = 0.0;
    let mut sign = 1.0;
    for n in 1..200u32 {
        sum += sign * c * qn * pl;
        let nf = f64::from(n);
        if n >= 2 && c * (qn / q) * nf * (2.0 * nf - 1.0) < 1e-18 {
            break;
        }
        // Two Legendre steps: l → l+1 → l+2.
        let p_next = ((2.0 * l + 1.0) * x * pl - l * pm) / (l + 1.0);
        let p_next2 = ((2.0 * l + 3.0) * x * p_next - (l + 1.0) * pl) / (l + 2.0);
        pm = p_next;
        pl = p_next2;
        l += 2.0;
        c *= (2.0 * nf + 1.0) / (2.0 * nf + 2.0);
        qn *= q;
        sign = -sign;
    }
    sum
}

/// Signed solid angle of a disk of radius R, at any position and orientation, in
/// (−2π, 2π) steradians; positive when P is on the back side of `normal`.
///
/// With L = |height of P over the disk plane|, r₀ = distance of the foot of the
/// perpendicular from the centre and d = |P − centre| (all in units of R):
/// * d < 3: Paxton (1959) / Tryka (1999) with complete elliptic integrals,
///   Ω = 2π\[r₀<R\] − (2L/Rmax)[K(m) − ((r₀−R)/(r₀+R))Π(n|m)] (and at the rim r₀ = R
///   Ω = π − (2L/Rmax)K(m)), evaluated in Paxton's equivalent Heuman-Lambda form
///   Ω = 2π\[r₀<R\] ∓ πΛ₀(ξ, k) − (2L/Rmax)K(m), ξ = atan(L/|R − r₀|) (− inside, + outside),
///   which is smooth across the rim, through Carlson's RF, RD, RG (the `ellip`
///   crate); on the axis 2πR²/(s(s+L)), s = √(L² + R²). Here Rmax² = L² + (r₀+R)²,
///   m = 4r₀R/Rmax².
/// * d ≥ 3: the exterior series Ω = 2π Σₙ (−1)ⁿ⁺¹ C(2n,n)/4ⁿ (R/d)²ⁿ P₂ₙ₋₁(cos θ)
///   (θ between the normal and P − centre), whose terms do not cancel: the elliptic
///   form subtracts O(1) numbers to get a small Ω far away, the series keeps full
///   relative accuracy (a proven truncation error below 2e−17 relative).
///
/// ```
/// use steradian::{geometry::Disk, solid_angle, DVec3};
/// // On axis at distance L: 2π(1 − L/√(L² + R²)).
/// let d = Disk::new(DVec3::ZERO, DVec3::Z, 1.0).unwrap();
/// let w = solid_angle::disk_signed(DVec3::new(0.0, 0.0, 1.0), &d).unwrap();
/// let exact = 2.0 * std::f64::consts::PI * (1.0 - 1.0 / 2f64.sqrt());
/// assert!((w + exact).abs() < 1e-15); // P on the front side: negative
/// ```
///
/// # Errors
/// `point: must be finite`; `point: on the shape` when P lies on the disk (in its
/// plane, at most R from the centre).
pub fn disk_signed(p: DVec3, d: &Disk) -> Result<f64> {
    finite_vec("point", p)?;
    let n = d.normal();
    let u = (p - d.center()) / d.radius();
    if !u.is_finite() {
        // P is more than ~1e308 radii away: Ω underflows to 0.
        return Ok(0.0);
    }
    let dist = robust_length(u);
    if !dist.is_finite() {
        return Ok(0.0);
    }
    let h = u.dot(n);
    if h == 0.0 {
        // In the plane of the disk.
        let r0 = robust_length(u);
        return if r0 > 1.0 { Ok(0.0) } else { Err(on_shape()) };
    }
    let front = if dist >= DISK_SERIES_DISTANCE {
        TAU * disk_series(dist, h / dist)
    } else {
        // r₀ − 1 = (|ρ|² − 1)/(r₀ + 1) with |ρ|² − 1 summed by fused multiply–adds, so
        // that the distance to the rim keeps its digits near the rim (exact when the
        // in-plane offset ρ = u×n is exact, e.g. for an axis-aligned disk).
        let rho = u.cross(n);
        let r0 = rho.length();
        let r0_sq_minus_1 = rho
            .x
            .mul_add(rho.x, rho.y.mul_add(rho.y, rho.z.mul_add(rho.z, -1.0)));
        let r0_minus_1 = r0_sq_minus_1 / (r0 + 1.0);
        h.signum() * disk_front_elliptic(h.abs(), r0, r0_minus_1)?
    };
    finite_result("solid angle", -front)
}

/// Unsigned solid angle of a disk, in [0, 2π) (see [`disk_signed`]).
///
/// ```
/// use steradian::{geometry::Disk, solid_angle, DVec3};
/// // R = 1 seen on its axis from h = 4 (the far series) on either side:
/// // Ω = 2π(1 − h/√(h² + R²)).
/// let d = Disk::new(DVec3::ZERO, DVec3::Z, 1.0)?;
/// let exact = std::f64::consts::TAU * (1.0 - 4.0 / 17f64.sqrt());
/// assert!((solid_angle::disk(DVec3::new(0.0, 0.0, 4.0), &d)? - exact).abs() < 1e-15);
/// assert!((solid_angle::disk(DVec3::new(0.0, 0.0, -4.0), &d)? - exact).abs() < 1e-15);
/// // In the disk's plane, outside it, the disk is seen edge-on: Ω = 0.
/// assert_eq!(solid_angle::disk(DVec3::new(2.0, 0.0, 0.0), &d)?, 0.0);
/// # Ok::<(), steradian::Error>(())
/// ```
///
/// # Errors
/// `point: must be finite`; `point: on the shape`.
pub fn disk(p: DVec3, d: &Disk) -> Result<f64> {
    disk_signed(p, d).map(f64::abs)
}
