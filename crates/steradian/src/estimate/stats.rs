//! Running statistics: Welford's mean and variance, merged in a fixed order so that a
//! parallel run gives the same bits as a serial one.
use crate::math::Portable as _;

/// Welford's online mean and variance of a stream of sample values, with counts of the
/// samples that had zero pdf (a valid zero contribution) and of non-finite values
/// (which are counted and **excluded**: a correct estimator has none).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Welford {
    n: u64,
    mean: f64,
    m2: f64,
    zero_pdf: u64,
    nonfinite: u64,
}

impl Welford {
    /// An empty accumulator.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds one sample value x. A non-finite x is counted in [`Self::nonfinite`] and not
    /// added to the mean.
    pub fn push(&mut self, x: f64) {
        if !x.is_finite() {
            self.nonfinite += 1;
            return;
        }
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
    }

    /// Records a sample whose pdf was 0: a zero contribution (pushed as 0.0) that is also
    /// counted in [`Self::zero_pdf`].
    pub fn push_zero_pdf(&mut self) {
        self.zero_pdf += 1;
        self.push(0.0);
    }

    /// Merges another accumulator into this one (Chan, Golub, LeVeque 1979). The result
    /// depends on the order of merges; callers merge in sample-index order.
    pub fn merge(&mut self, other: &Self) {
        if other.n == 0 {
            self.zero_pdf += other.zero_pdf;
            self.nonfinite += other.nonfinite;
            return;
        }
        if self.n == 0 {
            let (z, nf) = (self.zero_pdf, self.nonfinite);
            *self = *other;
            self.zero_pdf += z;
            self.nonfinite += nf;
            return;
        }
        let n = self.n + other.n;
        let d = other.mean - self.mean;
        let (na, nb) = (self.n as f64, other.n as f64);
        self.mean += d * nb / n as f64;
        self.m2 += other.m2 + d * d * na * nb / n as f64;
        self.n = n;
        self.zero_pdf += other.zero_pdf;
        self.nonfinite += other.nonfinite;
    }

    /// Number of finite samples.
    #[must_use]
    pub fn count(&self) -> u64 {
        self.n
    }

    /// The sample mean (0 when empty).
    #[must_use]
    pub fn mean(&self) -> f64 {
        self.mean
    }

    /// The unbiased sample variance s² = M₂ / (n − 1) (0 for n < 2): the variance per
    /// sample of the estimator.
    #[must_use]
    pub fn variance(&self) -> f64 {
        if self.n < 2 {
            0.0
        } else {
            self.m2 / (self.n - 1) as f64
        }
    }

    /// The standard error of the mean, √(s² / n) (0 when empty).
    #[must_use]
    pub fn std_error(&self) -> f64 {
        if self.n == 0 {
            0.0
        } else {
            (self.variance() / self.n as f64).sqrt()
        }
    }

    /// Samples with zero pdf (counted as zero contributions).
    #[must_use]
    pub fn zero_pdf(&self) -> u64 {
        self.zero_pdf
    }

    /// Non-finite sample values (excluded from the mean; must be 0).
    #[must_use]
    pub fn nonfinite(&self) -> u64 {
        self.nonfinite
    }
}

/// Least-squares slope of log₁₀ y against log₁₀ x over the points with x > 0 and y > 0
/// (the convergence order of an error curve: −½ for plain Monte Carlo). `None` with
/// fewer than two usable points.
///
/// ```
/// use steradian::estimate::stats::log_log_slope;
/// let pts: Vec<(f64, f64)> = (0..10).map(|k| {
///     let n = f64::from(1 << k);
///     (n, 3.0 / n.sqrt())
/// }).collect();
/// assert!((log_log_slope(&pts).unwrap() + 0.5).abs() < 1e-12);
/// ```
#[must_use]
pub fn log_log_slope(points: &[(f64, f64)]) -> Option<f64> {
    let pts: Vec<(f64, f64)> = points
        .iter()
        .filter(|(x, y)| *x > 0.0 && *y > 0.0 && x.is_finite() && y.is_finite())
        .map(|(x, y)| (x.log10_p(), y.log10_p()))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    if sxx > 0.0 { Some(sxy / sxx) } else { None }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn welford_matches_two_pass_and_merge_matches_serial() {
        // Values 1e6 + small: the reference mean and variance are formed from the small
        // parts, which are exact, so the reference is accurate to a few ulps.
        let small: Vec<f64> = (0..1000)
            .map(|i| (f64::from(i) * 0.37).sin_p() * 10.0)
            .collect();
        let xs: Vec<f64> = small.iter().map(|d| d + 1e6).collect();
        let ms = small.iter().sum::<f64>() / 1000.0;
        let mean = 1e6 + ms;
        let var = small.iter().map(|x| (x - ms) * (x - ms)).sum::<f64>() / 999.0;
        let mut w = Welford::new();
        for x in &xs {
            w.push(*x);
        }
        assert!(
            (w.mean() - mean).abs() < 1e-9,
            "mean {} vs {mean}",
            w.mean()
        );
        assert!((w.variance() - var).abs() < 1e-9 * var, "variance");
        let mut a = Welford::new();
        let mut b = Welford::new();
        for x in &xs[..300] {
            a.push(*x);
        }
        for x in &xs[300..] {
            b.push(*x);
        }
        a.merge(&b);
        assert!((a.mean() - mean).abs() < 1e-9, "merged mean");
        assert!((a.variance() - var).abs() < 1e-9 * var, "merged variance");
        assert_eq!(a.count(), 1000, "count");
    }

    #[test]
    fn nonfinite_and_zero_pdf_are_counted() {
        let mut w = Welford::new();
        w.push(1.0);
        w.push(f64::NAN);
        w.push(f64::INFINITY);
        w.push_zero_pdf();
        assert_eq!(w.nonfinite(), 2, "two non-finite");
        assert_eq!(w.zero_pdf(), 1, "one zero pdf");
        assert_eq!(w.count(), 2, "finite samples");
        assert!((w.mean() - 0.5).abs() < 1e-15, "mean of 1 and 0");
    }
}
