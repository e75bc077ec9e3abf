//! The χ² distribution: ln Γ, the regularized incomplete gamma functions P and Q, the
//! χ² survival function, and Pearson's statistic on a histogram with pooled small bins.

use crate::math::Portable as _;

/// ln Γ(a) for a > 0 (Lanczos approximation, g = 7, nine coefficients; relative error
/// below 1e-14; reflection is not needed for a > 0). NaN for a ≤ 0 or NaN.
///
/// ```
/// use steradian::check::ln_gamma;
/// assert!((ln_gamma(5.0) - 24f64.ln()).abs() < 1e-13);           // Γ(5) = 4!
/// assert!((ln_gamma(0.5) - std::f64::consts::PI.sqrt().ln()).abs() < 1e-13);
/// ```
#[must_use]
pub fn ln_gamma(a: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if !(a > 0.0) {
        return f64::NAN;
    }
    if a < 0.5 {
        // Γ(a) = Γ(a + 1)/a keeps the series in its accurate range.
        return ln_gamma(a + 1.0) - a.ln_p();
    }
    let x = a - 1.0;
    let mut s = C[0];
    for (i, c) in C.iter().enumerate().skip(1) {
        s += c / (x + i as f64);
    }
    let t = x + G + 0.5;
    0.5 * std::f64::consts::TAU.ln_p() + (x + 0.5) * t.ln_p() - t + s.ln_p()
}

/// The regularized lower incomplete gamma function P(a, x) = γ(a, x)/Γ(a), a > 0, x ≥ 0
/// (series for x < a + 1, continued fraction otherwise; Numerical Recipes §6.2). NaN
/// outside the domain.
#[must_use]
pub fn regularized_gamma_p(a: f64, x: f64) -> f64 {
    if !(a > 0.0) || !(x >= 0.0) {
        return f64::NAN;
    }
    if x < a + 1.0 {
        series(a, x)
    } else {
        1.0 - continued_fraction(a, x)
    }
}

/// The regularized upper incomplete gamma function Q(a, x) = 1 − P(a, x), computed
/// directly in the tail so that small p-values keep their digits. NaN outside a > 0, x ≥ 0.
///
/// ```
/// use steradian::check::regularized_gamma_q;
/// // Q(1, x) = e^(−x).
/// assert!((regularized_gamma_q(1.0, 30.0) / (-30f64).exp() - 1.0).abs() < 1e-12);
/// ```
#[must_use]
pub fn regularized_gamma_q(a: f64, x: f64) -> f64 {
    if !(a > 0.0) || !(x >= 0.0) {
        return f64::NAN;
    }
    if x.is_infinite() {
        return 0.0;
    }
    if x < a + 1.0 {
        1.0 - series(a, x)
    } else {
        continued_fraction(a, x)
    }
}

/// The χ² survival function (the p-value of a statistic `x` with `dof` degrees of
/// freedom): Pr[χ²_dof ≥ x] = Q(dof/2, x/2). NaN for dof ≤ 0 or x < 0.
///
/// ```
/// use steradian::check::chi2_survival;
/// // The 95 % points of the χ² tables: 3.841 (1 dof), 18.307 (10 dof).
/// assert!((chi2_survival(3.841_458_820_694_124, 1.0) - 0.05).abs() < 1e-12);
/// assert!((chi2_survival(18.307_038_053_275_146, 10.0) - 0.05).abs() < 1e-12);
/// ```
#[must_use]
pub fn chi2_survival(x: f64, dof: f64) -> f64 {
    regularized_gamma_q(0.5 * dof, 0.5 * x)
}

/// e^(−x) xᵃ / Γ(a), the common factor of both expansions.
fn prefactor(a: f64, x: f64) -> f64 {
    if x == 0.0 {
        return 0.0;
    }
    (a * x.ln_p() - x - ln_gamma(a)).exp_p()
}

/// P(a, x) by its series Σ xⁿ / (a (a+1) … (a+n)).
fn series(a: f64, x: f64) -> f64 {
    let (mut ap, mut sum) = (a, 1.0 / a);
    let mut del = sum;
    for _ in 0..10_000 {
        ap += 1.0;
        del *= x / ap;
        sum += del;
        if del.abs() < sum.abs() * 1e-17 {
            break;
        }
    }
    (sum * prefactor(a, x)).min(1.0)
}

/// Q(a, x) by its continued fraction (modified Lentz).
fn continued_fraction(a: f64, x: f64) -> f64 {
    const TINY: f64 = 1e-300;
    let mut b = x + 1.0 - a;
    let mut c = 1.0 / TINY;
    let mut d = 1.0 / b;
    let mut h = d;
    for i in 1..10_000 {
        let an = -f64::from(i) * (f64::from(i) - a);
        b += 2.0;
        d = an * d + b;
        if d.abs() < TINY {
            d = TINY;
        }
        c = b + an / c;
        if c.abs() < TINY {
            c = TINY;
        }
        d = 1.0 / d;
        let del = d * c;
        h *= del;
        if (del - 1.0).abs() < 1e-16 {
            break;
        }
    }
    (prefactor(a, x) * h).clamp(0.0, 1.0)
}

/// Pearson's χ² on `observed` vs `expected` counts (same length, expected summing to the
/// number of samples). Bins expected below 5 are pooled into one; that pool joins the
/// test when it expects ≥ 5. Returns (statistic, degrees of freedom, p-value), or `None`
/// when samples fell where no mass is expected (observed > 0 with pooled expected below
/// 1e-3), which is a failure whatever the p-value.
pub(crate) fn pearson(observed: &[f64], expected: &[f64]) -> Option<(f64, usize, f64)> {
    let (mut stat, mut bins) = (0.0, 0usize);
    let (mut pool_o, mut pool_e) = (0.0, 0.0);
    for (o, e) in observed.iter().zip(expected) {
        if *e < 5.0 {
            pool_o += o;
            pool_e += e;
        } else {
            stat += (o - e) * (o - e) / e;
            bins += 1;
        }
    }
    if pool_e >= 5.0 {
        stat += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
        bins += 1;
    } else if pool_o > 0.0 && pool_e < 1e-3 {
        return None;
    }
    let dof = bins.saturating_sub(1).max(1);
    Some((stat, dof, chi2_survival(stat, dof as f64)))
}

/// The two-sample χ² test of homogeneity on two histograms over the same bins (counts
/// `a` of n_a samples, `b` of n_b): Σ (√(n_b/n_a) aᵢ − √(n_a/n_b) bᵢ)² / (aᵢ + bᵢ) over
/// bins with aᵢ + bᵢ ≥ 10 (the rest pooled), bins − 1 degrees of freedom. Returns
/// (statistic, degrees of freedom, p-value).
pub(crate) fn two_sample(a: &[f64], b: &[f64]) -> (f64, usize, f64) {
    let na: f64 = a.iter().sum();
    let nb: f64 = b.iter().sum();
    let (ka, kb) = ((nb / na).sqrt(), (na / nb).sqrt());
    let (mut stat, mut bins, mut pa, mut pb) = (0.0, 0usize, 0.0, 0.0);
    let term = |x: f64, y: f64| {
        let d = ka * x - kb * y;
        d * d / (x + y)
    };
    for (x, y) in a.iter().zip(b) {
        if x + y < 10.0 {
            pa += x;
            pb += y;
        } else {
            stat += term(*x, *y);
            bins += 1;
        }
    }
    if pa + pb > 0.0 {
        stat += term(pa, pb);
        bins += 1;
    }
    let dof = bins.saturating_sub(1).max(1);
    (stat, dof, chi2_survival(stat, dof as f64))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ln_gamma_matches_factorials_and_half_integers() {
        let mut fact = 1.0_f64;
        for n in 1..=30 {
            // Γ(n) = (n − 1)!
            let want = fact.ln_p();
            assert!(
                (ln_gamma(f64::from(n)) - want).abs() <= 1e-13 * want.abs().max(1.0),
                "Γ({n})"
            );
            fact *= f64::from(n);
        }
        // Γ(n + ½) = (2n)! √π / (4ⁿ n!): Γ(7/2) = 15√π/8.
        let want = (15.0 * std::f64::consts::PI.sqrt() / 8.0).ln_p();
        assert!((ln_gamma(3.5) - want).abs() < 1e-14, "Γ(7/2)");
        assert!(ln_gamma(0.0).is_nan() && ln_gamma(-1.0).is_nan(), "domain");
    }

    #[test]
    fn survival_matches_closed_forms_and_tables() {
        // 2 dof: Pr[χ² ≥ x] = e^(−x/2); 4 dof: (1 + x/2) e^(−x/2).
        for x in [0.01, 0.5, 1.0, 3.0, 10.0, 40.0, 200.0] {
            let two = (-0.5 * x).exp_p();
            assert!(
                (chi2_survival(x, 2.0) / two - 1.0).abs() < 1e-12,
                "2 dof at {x}"
            );
            let four = (1.0 + 0.5 * x) * two;
            assert!(
                (chi2_survival(x, 4.0) / four - 1.0).abs() < 1e-12,
                "4 dof at {x}"
            );
        }
        // Table values (Abramowitz & Stegun 26.8; NIST): upper 1 % points.
        for (x, dof) in [
            (6.634_896_601_021_214, 1.0),
            (23.209_251_158_954_356, 10.0),
            (135.806_723_171_026_8, 100.0),
        ] {
            assert!(
                (chi2_survival(x, dof) - 0.01).abs() < 1e-11,
                "1 % point, {dof} dof"
            );
        }
        // 1 dof: Pr = erfc(√(x/2)); erfc(2) = 0.004677734981047266.
        assert!(
            (chi2_survival(8.0, 1.0) - 0.004_677_734_981_047_266).abs() < 1e-15,
            "erfc(2)"
        );
        assert!(
            (chi2_survival(0.0, 3.0) - 1.0).abs() < f64::EPSILON,
            "x = 0"
        );
        assert!(chi2_survival(-1.0, 3.0).is_nan(), "x < 0");
        assert!(
            (regularized_gamma_p(2.5, 1.7) + regularized_gamma_q(2.5, 1.7) - 1.0).abs() < 1e-15,
            "P + Q = 1"
        );
    }

    #[test]
    fn pearson_and_two_sample_reject_what_differs() {
        let e = vec![100.0; 10];
        let same = vec![100.0; 10];
        assert!(pearson(&same, &e).expect("mass").2 > 0.99, "exact fit");
        let mut skew = same.clone();
        skew[0] = 160.0;
        skew[1] = 40.0;
        assert!(pearson(&skew, &e).expect("mass").2 < 1e-6, "skewed");
        let mut stray = vec![0.0; 11];
        stray[10] = 3.0;
        let mut e2 = e.clone();
        e2.push(0.0);
        assert!(pearson(&stray, &e2).is_none(), "samples where no mass is");
        assert!(two_sample(&same, &same).2 > 0.99, "same histograms");
        assert!(two_sample(&skew, &same).2 < 1e-4, "different histograms");
    }
}
