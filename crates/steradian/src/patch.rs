//! Patches: the small-patch approximation ω ≈ dA cosθ / r² (the lecture's Fig. 3, preset `fig3_small_patch`) and the
//! spherical (θ, φ) patch of the lecture's Fig. 5 (preset `fig5_spherical_patch`).
//!
//! * A small flat patch of area dA at distance r, whose normal makes the angle θ with
//!   the line of sight, subtends ω ≈ dA cosθ / r² steradians. The approximation
//!   overestimates: for a square of side s seen face-on from distance d the relative
//!   error is ≈ (s/d)²/4 (24 % at s/d = 1, 1 % at s/d = 0.2).
//! * The spherical patch θ ∈ [θ₀, θ₀+dθ], φ ∈ [φ₀, φ₀+dφ] on the unit sphere has the
//!   exact area dφ (cos θ₀ − cos(θ₀+dθ)) and the approximate area sinθ₀ dθ dφ of a
//!   rectangle of height h = dθ and width w = sinθ₀ dφ.
use crate::math::Portable as _;

use crate::error::{Error, Result, finite};
use crate::geometry::{Disk, Rectangle};
use crate::math::two_sum;
use crate::solid_angle;
use glam::DVec3;
use std::f64::consts::{PI, TAU};

/// Rounding allowance on the upper bounds θ₀ + dθ ≤ π and dφ ≤ 2π: a few ulps, so that
/// `theta0 = pi - x, dtheta = x` (rounded to f64) is accepted.
const BOUND_ALLOWANCE: f64 = 8.0 * f64::EPSILON;

/// The exact and approximate areas of a spherical (θ, φ) patch, in steradians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphericalPatch {
    /// Exact area dφ (cos θ₀ − cos(θ₀+dθ)), sr.
    pub exact: f64,
    /// Approximate area sinθ₀ · dθ · dφ = h · w, sr.
    pub approx: f64,
    /// Signed relative error (approx − exact) / exact (−1 at θ₀ = 0).
    pub rel_error: f64,
    /// Height of the approximating rectangle, h = dθ (radians on the unit sphere).
    pub h: f64,
    /// Width of the approximating rectangle, w = sinθ₀ · dφ (radians on the unit sphere).
    pub w: f64,
}

/// The patch θ ∈ [θ₀, θ₀+dθ], φ ∈ [φ₀, φ₀+dφ] on the unit sphere (θ polar from +Z,
/// φ azimuth, radians).
///
/// The exact area dφ (cos θ₀ − cos(θ₀+dθ)) is evaluated in the cancellation-free form
/// 2 dφ sin(θ₀ + dθ/2) sin(dθ/2), with θ₀ + dθ/2 carried as an exact two-term sum
/// (hi + lo, [`two_sum`]) and sin(hi + lo) ≈ sin(hi) + lo cos(hi), so that thin patches
/// and patches at the south pole (where sin is small and the rounding of θ₀ + dθ/2
/// would matter) keep full relative accuracy. The patch area does not depend on φ₀.
///
/// Domain: all finite, 0 ≤ θ₀ ≤ π, dθ > 0, θ₀ + dθ ≤ π (up to a few ulps),
/// 0 < dφ ≤ 2π.
///
/// # Errors
/// `theta0`, `dtheta`, `phi0`, `dphi`: `must be finite`; `theta0: must be in [0, pi]`;
/// `dtheta: must be > 0`; `dtheta: theta0 + dtheta must be <= pi`;
/// `dphi: must be in (0, 2 pi]`.
///
/// ```
/// use steradian::patch::spherical_patch;
/// use std::f64::consts::PI;
/// // The whole sphere: 4π; the upper hemisphere: 2π.
/// let s = spherical_patch(0.0, PI, 0.0, 2.0 * PI).unwrap();
/// assert!((s.exact - 4.0 * PI).abs() < 1e-14);
/// let p = spherical_patch(0.0, 0.1, 0.3, 0.1).unwrap();
/// // cos 0 − cos 0.1 = 2 sin²(0.05); the approximation is 0 at the pole.
/// let want = 0.1 * 2.0 * 0.05f64.sin().powi(2);
/// assert!((p.exact - want).abs() < 1e-18);
/// assert_eq!((p.approx, p.rel_error), (0.0, -1.0));
/// ```
pub fn spherical_patch(theta0: f64, dtheta: f64, phi0: f64, dphi: f64) -> Result<SphericalPatch> {
    finite("theta0", theta0)?;
    finite("dtheta", dtheta)?;
    finite("phi0", phi0)?;
    finite("dphi", dphi)?;
    if !(0.0..=PI).contains(&theta0) {
        return Err(Error::invalid(
            "theta0",
            format!("must be in [0, pi] (got {theta0})"),
        ));
    }
    if dtheta <= 0.0 {
        return Err(Error::invalid(
            "dtheta",
            format!("must be > 0 (got {dtheta})"),
        ));
    }
    let (end_hi, end_lo) = two_sum(theta0, dtheta);
    if (end_hi - PI) + end_lo > BOUND_ALLOWANCE * PI {
        return Err(Error::invalid(
            "dtheta",
            format!("theta0 + dtheta must be <= pi (got {theta0} + {dtheta})"),
        ));
    }
    if !(dphi > 0.0 && dphi <= TAU * (1.0 + BOUND_ALLOWANCE)) {
        return Err(Error::invalid(
            "dphi",
            format!("must be in (0, 2 pi] (got {dphi})"),
        ));
    }
    let half = 0.5 * dtheta; // exact (no underflow for dθ above 2^-1021 · 2)
    let (mid_hi, mid_lo) = two_sum(theta0, half);
    let sin_mid = mid_hi.sin_p() + mid_lo * mid_hi.cos_p();
    let exact = 2.0 * dphi * sin_mid * half.sin_p();
    let w = theta0.sin_p() * dphi;
    let approx = theta0.sin_p() * dtheta * dphi;
    let rel_error = (approx - exact) / exact;
    if !(exact > 0.0 && rel_error.is_finite()) {
        return Err(Error::invalid(
            "dtheta",
            format!("patch area underflows (got {dtheta})"),
        ));
    }
    Ok(SphericalPatch {
        exact,
        approx,
        rel_error,
        h: dtheta,
        w,
    })
}

/// The small-patch approximation of a solid angle, ω ≈ dA cosθ / r², in steradians:
/// a flat patch of area dA (`area`, length²) at distance r (`distance`) whose normal
/// makes the angle θ with the line of sight (`cos_theta` = cosθ).
///
/// Domain: area > 0, 0 ≤ cosθ ≤ 1, r > 0, all finite. It is accurate when the patch is
/// small against r: it overestimates the exact solid angle of a face-on square of side s
/// by ≈ (s/r)²/4.
///
/// # Errors
/// `area: must be > 0`, `cos_theta: must be in [0, 1]`, `distance: must be > 0`,
/// each also for non-finite values; `distance: result is not finite` on overflow.
///
/// ```
/// use steradian::patch::small_patch_approx;
/// // 1 cm² face-on at 1 m: 1e-4 sr; tilted by 60°: half of it.
/// assert_eq!(small_patch_approx(1e-4, 1.0, 1.0).unwrap(), 1e-4);
/// assert_eq!(small_patch_approx(1e-4, 0.5, 1.0).unwrap(), 5e-5);
/// ```
pub fn small_patch_approx(area: f64, cos_theta: f64, distance: f64) -> Result<f64> {
    positive("area", area)?;
    finite("cos_theta", cos_theta)?;
    if !(0.0..=1.0).contains(&cos_theta) {
        return Err(Error::invalid(
            "cos_theta",
            format!("must be in [0, 1] (got {cos_theta})"),
        ));
    }
    positive("distance", distance)?;
    // Divide twice rather than by r², so that r² cannot overflow or underflow alone.
    crate::error::finite_result("distance", area * cos_theta / distance / distance)
}

fn positive(field: &str, x: f64) -> Result<f64> {
    finite(field, x)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(Error::invalid(field, format!("must be > 0 (got {x})")))
    }
}

fn tilt_checked(tilt: f64) -> Result<f64> {
    finite("tilt", tilt)?;
    if tilt.abs() < std::f64::consts::FRAC_PI_2 {
        Ok(tilt)
    } else {
        Err(Error::invalid(
            "tilt",
            format!("must be in (-pi/2, pi/2) (got {tilt})"),
        ))
    }
}

/// A small patch's exact solid angle and its approximation dA cosθ / r², in steradians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SmallPatch {
    /// The exact solid angle of the patch, sr.
    pub exact: f64,
    /// The approximation dA cosθ / r², sr.
    pub approx: f64,
    /// Signed relative error (approx − exact) / exact.
    pub rel_error: f64,
}

fn small_patch(exact: f64, approx: f64) -> Result<SmallPatch> {
    let rel_error = crate::error::finite_result("distance", (approx - exact) / exact)?;
    Ok(SmallPatch {
        exact,
        approx,
        rel_error,
    })
}

/// The unit normal tilted by `tilt` from the line of sight +Z (about the X axis), and the
/// in-plane direction perpendicular to X.
fn tilted_frame(tilt: f64) -> (DVec3, DVec3) {
    let (s, c) = tilt.sin_cos_p();
    (DVec3::new(0.0, -s, c), DVec3::new(0.0, c, s))
}

/// A square of side s centred at (0, 0, r) on the +Z axis, seen from the origin, with
/// its normal tilted by `tilt` (radians, about the X axis) from the line of sight: the
/// exact solid angle ([`solid_angle::rectangle`]) against dA cosθ / r² = s² cos(tilt) / r².
///
/// Domain: s > 0, r > 0, |tilt| < π/2, all finite.
///
/// # Errors
/// `side: must be > 0`, `distance: must be > 0`, `tilt: must be in (-pi/2, pi/2)`, and
/// the errors of [`solid_angle::rectangle`].
///
/// ```
/// // s/d = 1 face-on: the approximation is 24 % high, ≈ (s/d)²/4.
/// let p = steradian::patch::square_patch(1.0, 1.0, 0.0).unwrap();
/// assert!((p.exact - 4.0 * (0.2f64).asin()).abs() < 1e-14);
/// assert!((p.rel_error - 0.2416).abs() < 1e-4);
/// ```
pub fn square_patch(side: f64, distance: f64, tilt: f64) -> Result<SmallPatch> {
    positive("side", side)?;
    positive("distance", distance)?;
    tilt_checked(tilt)?;
    let (_, along) = tilted_frame(tilt);
    let e1 = DVec3::new(side, 0.0, 0.0);
    let e2 = along * side;
    let center = DVec3::new(0.0, 0.0, distance);
    let rect = Rectangle::new(center - 0.5 * e1 - 0.5 * e2, [e1, e2])?;
    let exact = solid_angle::rectangle(DVec3::ZERO, &rect)?;
    let approx = small_patch_approx(side * side, tilt.cos_p(), distance)?;
    small_patch(exact, approx)
}

/// A disk of radius R centred at (0, 0, r) on the +Z axis, seen from the origin, with
/// its normal tilted by `tilt` (radians, about the X axis) from the line of sight: the
/// exact solid angle ([`solid_angle::disk`]) against dA cosθ / r² = πR² cos(tilt) / r².
///
/// Domain: R > 0, r > 0, |tilt| < π/2, all finite.
///
/// # Errors
/// `radius: must be > 0`, `distance: must be > 0`, `tilt: must be in (-pi/2, pi/2)`, and
/// the errors of [`solid_angle::disk`].
///
/// ```
/// // Face-on disk: exact 2π R²/(s(s+d)), s = √(d²+R²).
/// let p = steradian::patch::disk_patch(0.5, 2.0, 0.0).unwrap();
/// let s = (4.0f64 + 0.25).sqrt();
/// let exact = 2.0 * std::f64::consts::PI * 0.25 / (s * (s + 2.0));
/// assert!((p.exact - exact).abs() < 1e-14);
/// ```
pub fn disk_patch(radius: f64, distance: f64, tilt: f64) -> Result<SmallPatch> {
    positive("radius", radius)?;
    positive("distance", distance)?;
    tilt_checked(tilt)?;
    let (normal, _) = tilted_frame(tilt);
    let disk = Disk::new(DVec3::new(0.0, 0.0, distance), normal, radius)?;
    let exact = solid_angle::disk(DVec3::ZERO, &disk)?;
    let approx = small_patch_approx(disk.area(), tilt.cos_p(), distance)?;
    small_patch(exact, approx)
}

/// The footprint dA = r² dω / cosθ that a thin cone of directions dω (sr) from P cuts
/// from a plane at distance r along the cone's axis, tilted so that its normal makes
/// the angle θ with the axis (the lecture's Fig. 4, preset `fig4_footprint`): the inverse of the small-patch form.
/// Units: `distance` in any length unit, the area in that unit squared. Valid for a
/// small dω (the cone's footprint is then a small ellipse of area r² dω / cosθ).
///
/// # Errors
/// `domega: must be >= 0` (finite), `distance: must be > 0`, `cos_theta: must be in (0, 1]`
/// (the plane must face the cone), a non-finite result.
///
/// ```
/// // dω = 1e-4 sr at r = 2 on a plane tilted by 60°: dA = 4e-4 / 0.5 = 8e-4.
/// let a = steradian::patch::footprint_area(1e-4, 2.0, 0.5).unwrap();
/// assert!((a - 8e-4).abs() < 1e-19);
/// ```
pub fn footprint_area(domega: f64, distance: f64, cos_theta: f64) -> Result<f64> {
    crate::error::finite("domega", domega)?;
    crate::error::finite("distance", distance)?;
    crate::error::finite("cos_theta", cos_theta)?;
    if domega < 0.0 {
        return Err(Error::invalid(
            "domega",
            format!("must be >= 0 (got {domega})"),
        ));
    }
    if distance <= 0.0 {
        return Err(Error::invalid(
            "distance",
            format!("must be > 0 (got {distance})"),
        ));
    }
    if !(cos_theta > 0.0 && cos_theta <= 1.0) {
        return Err(Error::invalid(
            "cos_theta",
            format!("must be in (0, 1] (got {cos_theta})"),
        ));
    }
    crate::error::finite_result("area", distance * distance * domega / cos_theta)
}

#[cfg(test)]
// Tests unwrap known-good inputs and compare exactly representable values exactly.
#[allow(clippy::unwrap_used, clippy::float_cmp, clippy::too_many_lines)]
mod tests {
    use super::*;

    /// Reference area of a (θ, φ) patch by composite Gauss–Legendre quadrature of
    /// ∫ sinθ dθ dφ (5-point rule on 64 panels), independent of the closed form.
    fn quadrature_area(theta0: f64, dtheta: f64, dphi: f64) -> f64 {
        let nodes = [
            0.0,
            -0.538_469_310_105_683_1,
            0.538_469_310_105_683_1,
            -0.906_179_845_938_664,
            0.906_179_845_938_664,
        ];
        let weights = [
            0.568_888_888_888_888_9,
            0.478_628_670_499_366_5,
            0.478_628_670_499_366_5,
            0.236_926_885_056_189_1,
            0.236_926_885_056_189_1,
        ];
        let panels = 64;
        let hw = dtheta / f64::from(panels) / 2.0;
        let mut sum = 0.0;
        for k in 0..panels {
            let c = theta0 + (2.0 * f64::from(k) + 1.0) * hw;
            for (x, w) in nodes.iter().zip(weights) {
                sum += w * hw * (c + x * hw).sin_p();
            }
        }
        sum * dphi
    }

    #[test]
    fn spherical_patch_matches_quadrature() {
        for &(t0, dt, dp) in &[
            (0.0, 0.1, 0.1),
            (std::f64::consts::FRAC_PI_4, 0.1, 0.1),
            (1.0, 1.5, 2.0),
            (2.5, 0.6, 6.0),
            (0.3, 0.01, 0.5),
        ] {
            let p = spherical_patch(t0, dt, 0.3, dp).unwrap();
            let q = quadrature_area(t0, dt, dp);
            assert!(
                (p.exact - q).abs() <= 1e-13 * q,
                "({t0}, {dt}, {dp}): {} vs {q}",
                p.exact
            );
            assert_eq!(p.h, dt, "h = dtheta");
            assert!(
                (p.w - t0.sin_p() * dp).abs() <= 1e-16,
                "w = sin(theta0) dphi"
            );
            assert!(
                (p.rel_error - (p.approx - p.exact) / p.exact).abs() < 1e-15,
                "rel_error"
            );
        }
    }

    #[test]
    fn south_pole_patch_keeps_relative_accuracy() {
        // θ ∈ [π − 1e-6, π]: area = dφ (1 − cos 1e-6) = 2 dφ sin²(5e-7).
        // theta0 = fl(π − 1e-6); the exact θ₀ + dθ lands on fl(π) up to rounding.
        let dt = 1e-6;
        let t0 = PI - dt;
        let dt_exact = PI - t0; // exact (Sterbenz)
        let p = spherical_patch(t0, dt_exact, 0.0, 1.0).unwrap();
        // cos θ₀ − cos π with θ₀ = fl(π) − dt_exact exactly: −cos(π − dt_exact') + ...
        // Independent: area = 1 − cos(π − θ₀') over the real π, with π − θ₀ = dt_exact + δ,
        // δ = π − fl(π) = 1.2246467991473532e-16; the patch ends at fl(π), so area =
        // cos(fl(π) − x) − cos(fl(π)) ... use series: (cos a − cos b) with a, b near π:
        // = 2 sin((a+b)/2) sin((b−a)/2), sin((a+b)/2) = sin(π − δ − dt/2) = sin(δ + dt/2).
        let delta = 1.224_646_799_147_353_2e-16;
        let want = 2.0 * (delta + dt_exact / 2.0).sin_p() * (dt_exact / 2.0).sin_p();
        assert!(
            (p.exact - want).abs() <= 1e-14 * want,
            "{} vs {want}",
            p.exact
        );
        // The naive cos difference loses ~4 digits here.
        let naive = t0.cos_p() - (t0 + dt_exact).cos_p();
        assert!((naive - want).abs() > 1e-8 * want, "naive is worse");
    }

    #[test]
    fn spherical_patch_rejects_bad_inputs() {
        let cases = [
            (spherical_patch(f64::NAN, 0.1, 0.0, 0.1), "theta0"),
            (spherical_patch(-0.1, 0.1, 0.0, 0.1), "theta0"),
            (spherical_patch(3.2, 0.1, 0.0, 0.1), "theta0"),
            (spherical_patch(0.1, 0.0, 0.0, 0.1), "dtheta"),
            (spherical_patch(0.1, -1.0, 0.0, 0.1), "dtheta"),
            (spherical_patch(3.0, 0.2, 0.0, 0.1), "dtheta"),
            (spherical_patch(0.1, 0.1, f64::INFINITY, 0.1), "phi0"),
            (spherical_patch(0.1, 0.1, 0.0, 0.0), "dphi"),
            (spherical_patch(0.1, 0.1, 0.0, 7.0), "dphi"),
        ];
        for (r, field) in cases {
            let e = r.unwrap_err();
            assert_eq!(e.field(), field, "{e}");
        }
        // The whole range of θ and φ is accepted at the bounds.
        assert!(
            spherical_patch(PI / 3.0, PI - PI / 3.0, 0.0, TAU).is_ok(),
            "bounds"
        );
    }

    #[test]
    fn small_patch_approx_domain() {
        assert_eq!(small_patch_approx(2.0, 1.0, 2.0).unwrap(), 0.5, "2/4");
        assert_eq!(
            small_patch_approx(0.0, 1.0, 1.0).unwrap_err().field(),
            "area"
        );
        assert_eq!(
            small_patch_approx(1.0, 1.5, 1.0).unwrap_err().field(),
            "cos_theta"
        );
        assert_eq!(
            small_patch_approx(1.0, 1.0, f64::NAN).unwrap_err().field(),
            "distance"
        );
        assert_eq!(square_patch(1.0, 1.0, 1.6).unwrap_err().field(), "tilt");
        assert_eq!(disk_patch(-1.0, 1.0, 0.0).unwrap_err().field(), "radius");
    }

    #[test]
    fn square_patch_error_is_quarter_of_squared_ratio() {
        // On-axis square: exact 4 asin(s² / (s² + 4d²)).
        for &x in &[1.0, 0.5, 0.2, 0.05] {
            let p = square_patch(x, 1.0, 0.0).unwrap();
            let exact = 4.0 * (x * x / (x * x + 4.0)).asin_p();
            assert!(
                (p.exact - exact).abs() <= 1e-14 * exact,
                "exact at s/d = {x}"
            );
            assert!((p.approx - x * x).abs() <= 1e-16, "approx s²/d²");
            let want = x * x / exact - 1.0;
            assert!((p.rel_error - want).abs() < 1e-12, "rel error at {x}");
            // ≈ (s/d)²/4 to leading order.
            assert!(
                (p.rel_error - x * x / 4.0).abs() < 0.05 * x * x,
                "leading order at {x}"
            );
        }
    }

    #[test]
    fn tilted_disk_patch_against_quadrature() {
        // Tilted disk: exact Ω = ∫ (n·(x−P)) / |x−P|³ dA in polar coordinates on the disk,
        // Gauss–Legendre in r and the trapezoid rule (spectral for periodic) in φ.
        let (radius, d, tilt) = (0.3, 1.0, 0.7);
        let (n, along) = tilted_frame(tilt);
        let ex = DVec3::X;
        let c = DVec3::new(0.0, 0.0, d);
        let gl = [
            (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
            (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
            (0.0, 0.568_888_888_888_888_9),
            (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
            (0.906_179_845_938_664, 0.236_926_885_056_189_1),
        ];
        let (panels, nphi) = (40, 256);
        let mut omega = 0.0;
        for k in 0..panels {
            let a = radius * f64::from(k) / f64::from(panels);
            let hw = radius / f64::from(panels) / 2.0;
            for (x, w) in gl {
                let r = a + hw + x * hw;
                for j in 0..nphi {
                    let phi = TAU * f64::from(j) / f64::from(nphi);
                    let q = c + r * (phi.cos_p() * ex + phi.sin_p() * along);
                    omega +=
                        w * hw * r * (TAU / f64::from(nphi)) * q.dot(n).abs() / q.length().powi(3);
                }
            }
        }
        let p = disk_patch(radius, d, tilt).unwrap();
        assert!(
            (p.exact - omega).abs() < 1e-11 * omega,
            "{} vs {omega}",
            p.exact
        );
        let approx = PI * radius * radius * tilt.cos_p() / (d * d);
        assert!((p.approx - approx).abs() < 1e-15, "approx");
    }
}
