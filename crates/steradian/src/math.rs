//! Robust scalar and vector helpers (after pbrt-v4's `util/math.h`).
//!
//! The geometric formulas of this crate are only as good as these building blocks:
//! square roots and inverse trigonometric functions that never see an argument pushed
//! out of their domain by rounding, angles from `atan2` instead of `acos`, and
//! error-free transformations where a sum must not lose its low bits.

use glam::DVec3;

/// √x with x clamped at 0, for arguments that are mathematically ≥ 0 but may be
/// a few ulps negative after rounding.
///
/// ```
/// assert_eq!(steradian::math::safe_sqrt(-1e-17), 0.0);
/// assert_eq!(steradian::math::safe_sqrt(4.0), 2.0);
/// ```
#[must_use]
pub fn safe_sqrt(x: f64) -> f64 {
    x.max(0.0).sqrt()
}

/// asin(x) with x clamped to [−1, 1]. Result in radians, in [−π/2, π/2].
///
/// ```
/// assert_eq!(steradian::math::safe_asin(1.0 + 1e-15), std::f64::consts::FRAC_PI_2);
/// ```
#[must_use]
pub fn safe_asin(x: f64) -> f64 {
    x.clamp(-1.0, 1.0).asin_p()
}

/// acos(x) with x clamped to [−1, 1]. Result in radians, in [0, π].
///
/// ```
/// assert_eq!(steradian::math::safe_acos(-1.0 - 1e-15), std::f64::consts::PI);
/// ```
#[must_use]
pub fn safe_acos(x: f64) -> f64 {
    x.clamp(-1.0, 1.0).acos_p()
}

/// The angle between two non-zero vectors, atan2(|a×b|, a·b), in radians in [0, π].
///
/// Accurate for nearly parallel and nearly opposite vectors, where acos(â·b̂) loses
/// half of the digits. Returns 0 when either vector is zero.
///
/// ```
/// use steradian::{math::angle_between, DVec3};
/// let a = DVec3::X;
/// let b = DVec3::new(1.0, 1e-9, 0.0);
/// assert!((angle_between(a, b) - 1e-9).abs() < 1e-24);
/// ```
#[must_use]
pub fn angle_between(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2_p(a.dot(b))
}

/// a·b − c·d with one rounding error (Kahan's algorithm with a fused multiply–add).
///
/// ```
/// let x = steradian::math::difference_of_products(1e8 + 1.0, 1e8 - 1.0, 1e8, 1e8);
/// assert_eq!(x, -1.0);
/// ```
#[must_use]
pub fn difference_of_products(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let cd = c * d;
    let err = (-c).mul_add(d, cd);
    let dop = a.mul_add(b, -cd);
    dop + err
}

/// Error-free sum: returns (s, e) with s = fl(a + b) and s + e = a + b exactly
/// (Knuth's TwoSum).
///
/// ```
/// let (s, e) = steradian::math::two_sum(1.0, 1e-17);
/// assert_eq!(s, 1.0);
/// assert_eq!(e, 1e-17);
/// ```
#[must_use]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// An orthonormal basis (t, b) completing the unit vector `n` to a right-handed frame
/// (t, b, n) (Duff et al. 2017, "Building an orthonormal basis, revisited").
///
/// `n` must be unit length; the result is then orthonormal to rounding.
///
/// ```
/// use steradian::{math::orthonormal_basis, DVec3};
/// let n = DVec3::new(0.0, 0.6, 0.8);
/// let (t, b) = orthonormal_basis(n);
/// assert!(t.dot(n).abs() < 1e-15 && b.dot(n).abs() < 1e-15 && t.dot(b).abs() < 1e-15);
/// assert!((t.cross(b) - n).length() < 1e-15);
/// ```
#[must_use]
pub fn orthonormal_basis(n: DVec3) -> (DVec3, DVec3) {
    let sign = 1.0_f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        DVec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
        DVec3::new(b, sign + n.y * n.y * a, -n.y),
    )
}

/// The largest absolute coordinate of a set of points, a length scale for relative
/// tolerances (0 for an empty set).
#[must_use]
pub fn scale_of(points: &[DVec3]) -> f64 {
    points
        .iter()
        .map(|p| p.abs().max_element())
        .fold(0.0, f64::max)
}

/// The transcendental functions of this crate, computed by the `libm` crate (a Rust port
/// of musl's libm) on every target, so that a result has the same bits natively and in
/// the browser (wasm32, whose `f64::sin` is that same libm): the platform's C library
/// (glibc) rounds some of them differently in the last bit. Each method is the `std`
/// function of the same name without the `_p`: same domain, same units (radians), within
/// 1 ulp of the exact value.
///
/// ```
/// use steradian::math::Portable as _;
/// assert!((1.0_f64.atan2_p(1.0) - std::f64::consts::FRAC_PI_4).abs() < 1e-16);
/// assert_eq!(0.0_f64.sin_cos_p(), (0.0, 1.0));
/// ```
pub trait Portable: Sized + Copy {
    /// sin x.
    #[must_use]
    fn sin_p(self) -> Self;
    /// cos x.
    #[must_use]
    fn cos_p(self) -> Self;
    /// (sin x, cos x).
    #[must_use]
    fn sin_cos_p(self) -> (Self, Self);
    /// tan x.
    #[must_use]
    fn tan_p(self) -> Self;
    /// asin x, x ∈ [−1, 1].
    #[must_use]
    fn asin_p(self) -> Self;
    /// acos x, x ∈ [−1, 1].
    #[must_use]
    fn acos_p(self) -> Self;
    /// atan x.
    #[must_use]
    fn atan_p(self) -> Self;
    /// atan2(self, x): the angle of (x, self), in [−π, π].
    #[must_use]
    fn atan2_p(self, x: Self) -> Self;
    /// eˣ.
    #[must_use]
    fn exp_p(self) -> Self;
    /// eˣ − 1, accurate near 0.
    #[must_use]
    fn exp_m1_p(self) -> Self;
    /// ln x.
    #[must_use]
    fn ln_p(self) -> Self;
    /// ln(1 + x), accurate near 0.
    #[must_use]
    fn ln_1p_p(self) -> Self;
    /// log₁₀ x.
    #[must_use]
    fn log10_p(self) -> Self;
    /// log₂ x.
    #[must_use]
    fn log2_p(self) -> Self;
    /// √(x² + y²) without overflow.
    #[must_use]
    fn hypot_p(self, y: Self) -> Self;
    /// xʸ.
    #[must_use]
    fn powf_p(self, y: Self) -> Self;
    /// ∛x.
    #[must_use]
    fn cbrt_p(self) -> Self;
}

macro_rules! portable_impl {
    ($t:ty, $sin:ident, $cos:ident, $sincos:ident, $tan:ident, $asin:ident, $acos:ident,
     $atan:ident, $atan2:ident, $exp:ident, $expm1:ident, $ln:ident, $ln1p:ident,
     $log10:ident, $log2:ident, $hypot:ident, $pow:ident, $cbrt:ident) => {
        impl Portable for $t {
            fn sin_p(self) -> Self {
                libm::$sin(self)
            }
            fn cos_p(self) -> Self {
                libm::$cos(self)
            }
            fn sin_cos_p(self) -> (Self, Self) {
                libm::$sincos(self)
            }
            fn tan_p(self) -> Self {
                libm::$tan(self)
            }
            fn asin_p(self) -> Self {
                libm::$asin(self)
            }
            fn acos_p(self) -> Self {
                libm::$acos(self)
            }
            fn atan_p(self) -> Self {
                libm::$atan(self)
            }
            fn atan2_p(self, x: Self) -> Self {
                libm::$atan2(self, x)
            }
            fn exp_p(self) -> Self {
                libm::$exp(self)
            }
            fn exp_m1_p(self) -> Self {
                libm::$expm1(self)
            }
            fn ln_p(self) -> Self {
                libm::$ln(self)
            }
            fn ln_1p_p(self) -> Self {
                libm::$ln1p(self)
            }
            fn log10_p(self) -> Self {
                libm::$log10(self)
            }
            fn log2_p(self) -> Self {
                libm::$log2(self)
            }
            fn hypot_p(self, y: Self) -> Self {
                libm::$hypot(self, y)
            }
            fn powf_p(self, y: Self) -> Self {
                libm::$pow(self, y)
            }
            fn cbrt_p(self) -> Self {
                libm::$cbrt(self)
            }
        }
    };
}

portable_impl!(
    f64, sin, cos, sincos, tan, asin, acos, atan, atan2, exp, expm1, log, log1p, log10, log2,
    hypot, pow, cbrt
);
portable_impl!(
    f32, sinf, cosf, sincosf, tanf, asinf, acosf, atanf, atan2f, expf, expm1f, logf, log1pf,
    log10f, log2f, hypotf, powf, cbrtf
);
