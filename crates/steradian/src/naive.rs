//! Textbook formulas kept **on purpose** for the failure lessons, in f32 and f64.
//! Each is documented with where it is wrong; the robust versions live in
//! [`crate::solid_angle`] and [`crate::radiometry`].
//!
//! These functions take plain coordinates (`[T; 3]`), not validated shapes, do no
//! input checks and return raw floats, NaN included: they exist to show how the
//! formulas fail. They are generic over [`Real`], which is implemented for `f32` and
//! `f64`, so a lesson can run the same formula at both precisions.
//!
//! The numbers quoted below were measured with these functions and checked in the
//! tests of this module against the robust code and independent closed forms.

use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// The floating-point types the naive formulas run in: `f32` and `f64`.
pub trait Real:
    crate::math::Portable
    + Copy
    + Debug
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// π, rounded to this type.
    const PI: Self;
    /// The square root (NaN for negative arguments).
    #[must_use]
    fn sqrt(self) -> Self;
    /// The arctangent, in (−π/2, π/2).
    #[must_use]
    fn atan(self) -> Self;
    /// The arccosine, in [0, π] (NaN outside [−1, 1]).
    #[must_use]
    fn acos(self) -> Self;
    /// The absolute value.
    #[must_use]
    fn abs(self) -> Self;
    /// The nearest value of this type to `x`.
    #[must_use]
    fn from_f64(x: f64) -> Self;
    /// The value as f64 (exact).
    #[must_use]
    fn to_f64(self) -> f64;
}

macro_rules! impl_real {
    ($t:ty, $pi:expr) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const PI: Self = $pi;
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            fn atan(self) -> Self {
                crate::math::Portable::atan_p(self)
            }
            fn acos(self) -> Self {
                crate::math::Portable::acos_p(self)
            }
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            #[allow(clippy::cast_possible_truncation, clippy::cast_lossless)]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[allow(clippy::cast_lossless)]
            fn to_f64(self) -> f64 {
                self as f64
            }
        }
    };
}

impl_real!(f32, std::f32::consts::PI);
impl_real!(f64, std::f64::consts::PI);

fn two<T: Real>() -> T {
    T::ONE + T::ONE
}

fn sub<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot<T: Real>(a: [T; 3], b: [T; 3]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross<T: Real>(a: [T; 3], b: [T; 3]) -> [T; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalize<T: Real>(a: [T; 3]) -> [T; 3] {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}

/// Girard's theorem: the unsigned solid angle of the triangle `v` seen from `p` as the
/// spherical excess Ω = α + β + γ − π, each interior angle from
/// cos α = (Â×B̂)·(Â×Ĉ)/(|Â×B̂||Â×Ĉ|) with `acos`, Â = unit(v₀ − p) etc. In steradians,
/// for a non-degenerate triangle with p off its plane.
///
/// **Where it is wrong**: a small triangle has angles that add up to π plus a tiny
/// excess, and the subtraction of π throws the excess away (the absolute error is a
/// few ulps of π, ~1e−15 in f64 and ~1e−7 in f32, whatever Ω is). The tiny far
/// triangle (edge 1e−4 at distance 1e3, Ω = 3.750152e−15 sr, oracle case A04) gives
/// 3.997e−15 in f64 (7 % off) and 1.67e−2 in f32 (noise, 10¹³ times too large). Near
/// Ω = 2π the acos of cosines close to −1 loses half of the digits: 1e−7 above the
/// right triangle (0,0,0), (1,0,0), (0,1,0) at (0.25, 0.25) it is 8e−11 off in f64.
pub fn triangle_girard<T: Real>(p: [T; 3], v: [[T; 3]; 3]) -> T {
    let u = v.map(|x| normalize(sub(x, p)));
    let angle = |a: [T; 3], b: [T; 3], c: [T; 3]| {
        let ab = cross(a, b);
        let ac = cross(a, c);
        (dot(ab, ac) / (dot(ab, ab).sqrt() * dot(ac, ac).sqrt())).acos_p()
    };
    angle(u[0], u[1], u[2]) + angle(u[1], u[2], u[0]) + angle(u[2], u[0], u[1]) - T::PI
}

/// Van Oosterom–Strackee from unit vectors with plain `atan` (the pbrt-v4 form):
/// Ω = 2·atan(Â·(B̂×Ĉ) / (1 + Â·B̂ + Â·Ĉ + B̂·Ĉ)), Â = unit(v₀ − p), etc. Signed as in
/// [`crate::solid_angle`] (positive when p is on the back side of the right-hand
/// normal). In steradians; meant for Ω < π.
///
/// **Where it is wrong**:
/// * plain `atan` instead of `atan2`: when the denominator is negative (|Ω| > π) the
///   result is shifted by 2π, so a point just above a triangle gets the small
///   complement with the wrong sign instead of nearly 2π. 1e−7 above the right
///   triangle (0,0,0), (1,0,0), (0,1,0) at (0.25, 0.25) it gives +1.8306e−6 sr instead
///   of −6.2831835 (−2π + 1.8306e−6); at height 0.01 it gives 0.183 instead of −6.100.
/// * the triple product of three nearly parallel unit vectors cancels: for the tiny far
///   triangle (edge 1e−4 at distance 1e3, Ω = −3.750152e−15 sr, oracle case A04) f64
///   gives −3.7447e−15 (1.5e−3 off) and f32 −1.78e−15 (53 % off); the robust form takes
///   the triple product from edge vectors, a·((v₁−v₀)×(v₂−v₀)).
pub fn triangle_vos_atan<T: Real>(p: [T; 3], v: [[T; 3]; 3]) -> T {
    let [a, b, c] = v.map(|x| normalize(sub(x, p)));
    let num = dot(a, cross(b, c));
    let den = T::ONE + dot(a, b) + dot(a, c) + dot(b, c);
    two::<T>() * (num / den).atan_p()
}

/// The on-axis disk: Ω = 2π(1 − d/√(d² + R²)) for a disk of radius `r` seen from a
/// point at distance `d` on its axis. In steradians; d ≥ 0, R > 0.
///
/// **Where it is wrong**: far away d/√(d² + R²) rounds to 1 and the difference loses
/// its digits; the relative error grows like ε·(d/R)². In f32 it is 9.5e−4 off at
/// d = 100 R, 4.6 % at 1e3 R and 0 (100 % off) at 1e4 R instead of 3.14159e−8 sr; in
/// f64 2.4e−8 off at 1e4 R, 8.9e−5 at 1e6 R and 0 at 1e8 R. The stable form is
/// 2πR²/(s(s + d)), s = √(d² + R²).
pub fn disk_on_axis<T: Real>(d: T, r: T) -> T {
    two::<T>() * T::PI * (T::ONE - d / (d * d + r * r).sqrt())
}

/// The on-axis disk by the stable form Ω = 2πR²/(s(s + d)), s = √(d² + R²), in the
/// same precision as [`disk_on_axis`] so that the two can be compared in f32. In
/// steradians; d ≥ 0, R > 0. No difference of nearly equal numbers: the relative error
/// stays a few ulps of the type at any distance (in f32 ≈ 1e−7 from d = R to 1e8 R, until
/// d² overflows near 1.8e19 R).
pub fn disk_on_axis_stable<T: Real>(d: T, r: T) -> T {
    let s = (d * d + r * r).sqrt();
    two::<T>() * T::PI * r * r / (s * (s + d))
}

/// The sphere cap: Ω = 2π(1 − √(1 − (R/d)²)) for a sphere of radius `r` seen from
/// distance `d` > R from its centre. In steradians.
///
/// **Where it is wrong**: √(1 − (R/d)²) rounds toward 1 far away and the difference
/// loses its digits, relative error ~ε·(d/R)². In f32 it is 1.4e−4 off at d = 100 R,
/// 7.3 % at 1e3 R and 0 (100 % off) at 1e4 R instead of 3.14159e−8 sr; the Sun from
/// 1 au (d = 215 R) is 3.2e−3 off in f32 and 2.5e−12 in f64. In f64 at d = 1e6 R
/// (oracle case D02) it gives 3.14187e−12 instead of 3.14159e−12 (8.9e−5 off) and at
/// 1e8 R 6.98e−16 instead of 3.14e−16 (122 % off). The stable form is
/// 2π·x/(1 + √(1 − x)), x = (R/d)².
pub fn sphere<T: Real>(d: T, r: T) -> T {
    let x = r / d;
    two::<T>() * T::PI * (T::ONE - (T::ONE - x * x).sqrt())
}

/// Lambert's polygon formula for the irradiance at `p` (receiver normal `n`, unit)
/// from a uniform Lambertian polygon of radiance `radiance`:
/// E = (L/2)·|Σᵢ Γᵢ n·unit(vᵢ × vᵢ₊₁)|, vᵢ = vertexᵢ − p, Γᵢ = acos(v̂ᵢ·v̂ᵢ₊₁), with
/// **no clipping** against the receiver's horizon. In W m⁻² for L in W m⁻² sr⁻¹;
/// exact for a planar polygon wholly above the horizon (n·(x − p) ≥ 0 on it).
///
/// **Where it is wrong**:
/// * a polygon that straddles the horizon: the part below it counts with a negative
///   cos θ instead of zero. The rectangle in the plane x = 1 spanning y ∈ [0, 1],
///   z ∈ [−1, 1], seen from the origin with n = +z, gives E = 0 instead of the clipped
///   value 0.1750941 L (Howell's perpendicular-rectangle factor for its upper half).
/// * Γᵢ from `acos` of a cosine close to 1: a small or far polygon has tiny edge
///   angles and acos(1 − δ) keeps only the digits of δ. For a unit square centred on
///   the normal at height h, f32 is 7.6e−6 off at h = 10, 7.0e−4 at h = 100 and 2.3 %
///   at h = 1000; f64 is 2.7e−13 off at h = 100 and 1.6e−10 at h = 1000.
pub fn polygon_irradiance_lambert<T: Real>(
    p: [T; 3],
    n: [T; 3],
    vertices: &[[T; 3]],
    radiance: T,
) -> T {
    let k = vertices.len();
    let mut sum = T::ZERO;
    for i in 0..k {
        let a = sub(vertices[i], p);
        let b = sub(vertices[(i + 1) % k], p);
        let gamma = dot(normalize(a), normalize(b)).acos_p();
        sum = sum + gamma * dot(n, normalize(cross(a, b)));
    }
    radiance / two::<T>() * sum.abs()
}
