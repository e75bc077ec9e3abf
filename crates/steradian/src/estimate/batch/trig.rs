//! Fixed polynomial sine and cosine for the batched kernels: branch-free, no fused
//! multiply-add, one fixed order of operations, so that native and wasm32 builds give
//! the same bits (the crate's rule: the same bits natively and in wasm) and four lanes vectorise.

use std::f64::consts::TAU;

// Taylor coefficients (−1)ᵏ/(2k+1)! and (−1)ᵏ/(2k)!, correctly rounded.
const S3: f64 = -1.0 / 6.0;
const S5: f64 = 1.0 / 120.0;
const S7: f64 = -1.0 / 5040.0;
const S9: f64 = 1.0 / 362_880.0;
const S11: f64 = -1.0 / 39_916_800.0;
const S13: f64 = 1.0 / 6_227_020_800.0;
const S15: f64 = -1.0 / 1_307_674_368_000.0;
const C2: f64 = -0.5;
const C4: f64 = 1.0 / 24.0;
const C6: f64 = -1.0 / 720.0;
const C8: f64 = 1.0 / 40_320.0;
const C10: f64 = -1.0 / 3_628_800.0;
const C12: f64 = 1.0 / 479_001_600.0;
const C14: f64 = -1.0 / 87_178_291_200.0;
const C16: f64 = 1.0 / 20_922_789_888_000.0;

/// (sin x, cos x) for |x| ≤ π/4 (radians): the Taylor polynomials through x¹⁵ and x¹⁶
/// in Horner form in x². The first omitted terms, x¹⁷/17! and x¹⁸/18!, are below
/// 5e-17 at π/4, so the error is a few ulps (tested against `math::Portable`).
#[must_use]
#[inline]
pub fn sin_cos_quarter(x: f64) -> (f64, f64) {
    let x2 = x * x;
    let ps = S3 + x2 * (S5 + x2 * (S7 + x2 * (S9 + x2 * (S11 + x2 * (S13 + x2 * S15)))));
    let pc = C4 + x2 * (C6 + x2 * (C8 + x2 * (C10 + x2 * (C12 + x2 * (C14 + x2 * C16)))));
    let s = x + (x * x2) * ps;
    let c = 1.0 + x2 * (C2 + x2 * pc);
    (s, c)
}

/// (sin 2πu, cos 2πu) for u in [0, 1] (turns): u is reduced exactly to
/// f = u − q/4 ∈ [−1/8, 1/8] with q = ⌊4u + ½⌋ (the subtraction is exact by Sterbenz's
/// lemma), the quarter polynomials are taken at 2πf, and the quadrant q mod 4 rotates
/// them by selects, not branches. q is found by truncating 4u + ½ ≥ 0 to an integer
/// (⌊·⌋ for non-negative values; a conversion the four lanes do together, where `floor`
/// is a library call per lane on baseline x86-64) and q mod 4 as its two low bits.
#[must_use]
#[inline]
pub fn sin_cos_turns(u: f64) -> (f64, f64) {
    // u ∈ [0, 1], so 4u + ½ ∈ [½, 4½]: the truncation is the floor, and fits an i32.
    #[allow(clippy::cast_possible_truncation)]
    let qi = (4.0 * u + 0.5) as i32;
    let q = f64::from(qi);
    let f = u - 0.25 * q;
    let (s, c) = sin_cos_quarter(TAU * f);
    // q mod 4: 0 → (s, c), 1 → (c, −s), 2 → (−s, −c), 3 → (−c, s).
    let m = qi & 3;
    let (a, b) = if m & 1 == 1 { (c, s) } else { (s, c) };
    let sin_sign = if m >= 2 { -1.0 } else { 1.0 };
    let cos_sign = if m == 1 || m == 2 { -1.0 } else { 1.0 };
    (sin_sign * a, cos_sign * b)
}

/// The fractional part t − ⌊t⌋ ∈ [0, 1] of a turn count |t| < 2³¹ (1 only where t lies
/// within rounding below an integer, as for t − ⌊t⌋ itself), by an integer truncation
/// and one select (four lanes convert together, where `floor` is a library
/// call per lane on baseline x86-64).
#[must_use]
#[inline]
pub fn fraction(t: f64) -> f64 {
    #[allow(clippy::cast_possible_truncation)]
    let f = t - f64::from(t as i32);
    if f < 0.0 { f + 1.0 } else { f }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Portable as _;

    /// Distance in units of 2⁻⁵³ (half an ulp of 1) between two values of size ≤ 1.
    fn err(a: f64, b: f64) -> f64 {
        (a - b).abs() * (1u64 << 53) as f64
    }

    #[test]
    fn the_fraction_of_a_turn_is_t_minus_its_floor() {
        for t in [
            0.0, 0.25, 0.999_999, 1.0, 1.5, 3.75, -0.25, -1.0, -1.5, -7.125, 1e-300, -1e-300,
        ] {
            let f = fraction(t);
            assert!((0.0..=1.0).contains(&f), "{t}: {f} in [0, 1]");
            assert_eq!(f.to_bits(), (t - t.floor()).to_bits(), "{t}");
        }
    }

    #[test]
    fn quarter_and_turn_polynomials_match_libm_within_a_few_ulps() {
        let mut worst: f64 = 0.0;
        for i in 0..=200_000u32 {
            let u = f64::from(i) / 200_000.0;
            let (s, c) = sin_cos_turns(u);
            let (s0, c0) = (TAU * u).sin_cos_p();
            // 2πu itself is rounded: allow its rounding (≤ 2π·2⁻⁵³ ≈ 7 units) on top.
            worst = worst.max(err(s, s0)).max(err(c, c0));
            let x = (u - 0.5) * std::f64::consts::FRAC_PI_2;
            let (sq, cq) = sin_cos_quarter(x);
            let (s1, c1) = x.sin_cos_p();
            assert!(err(sq, s1) <= 4.0 && err(cq, c1) <= 4.0, "quarter at {x}");
        }
        assert!(worst <= 12.0, "turns: worst {worst} units of 2^-53");
        // The quadrant selects: exact values at the quarter turns.
        assert_eq!(sin_cos_turns(0.0), (0.0, 1.0), "0");
        assert_eq!(sin_cos_turns(0.25), (1.0, 0.0), "1/4");
        assert_eq!(sin_cos_turns(0.5), (0.0, -1.0), "1/2");
        assert_eq!(sin_cos_turns(0.75), (-1.0, 0.0), "3/4");
        assert_eq!(sin_cos_turns(1.0), (0.0, 1.0), "1");
    }
}
