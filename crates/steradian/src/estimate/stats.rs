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

/// The statistics of one block of samples (a chunk of the engine) as shifted sums,
/// accumulated in [`LANES`] interleaved lanes without a division per sample:
/// with K = the block's first finite value, lane j of sample k (j = k mod 4) holds
/// n, S₁ = Σ(x − K) and S₂ = Σ(x − K)² over its finite x. [`Self::finish`] combines the
/// lanes in a fixed order, (0 + 1) + (2 + 3), and gives the block's [`Welford`]:
/// mean = K + S₁/n, M₂ = S₂ − S₁²/n (clamped at 0). The shift keeps S₂ − S₁²/n free of
/// cancellation for any offset of the values (Chan, Golub, LeVeque 1983, "Algorithms
/// for computing the sample variance"); blocks are merged with [`Welford::merge`]
/// (Chan's pairwise formula). Pushing sample by sample and [`Self::add_values`] give
/// the same bits.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BlockSums {
    shift: Option<f64>,
    k: u64,
    n: [u64; LANES],
    s1: [f64; LANES],
    s2: [f64; LANES],
    zero_pdf: u64,
    nonfinite: u64,
}

/// The number of interleaved lanes of [`BlockSums`].
pub const LANES: usize = 4;

impl BlockSums {
    /// An empty block.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds the next sample value x (non-finite: counted in `nonfinite`, excluded).
    pub fn push(&mut self, x: f64) {
        let lane = (self.k % LANES as u64) as usize;
        self.k += 1;
        if !x.is_finite() {
            self.nonfinite += 1;
            return;
        }
        let k = *self.shift.get_or_insert(x);
        let d = x - k;
        self.n[lane] += 1;
        self.s1[lane] += d;
        self.s2[lane] += d * d;
    }

    /// Records a sample whose pdf was 0: a zero contribution (0.0), also counted.
    pub fn push_zero_pdf(&mut self) {
        self.zero_pdf += 1;
        self.push(0.0);
    }

    /// Adds the values `xs` as [`Self::push`] would one by one (the zero-pdf samples
    /// among them given as 0.0 and counted in `zero_pdf`), branch-free over the values:
    /// the loop keeps four independent sums, which the compiler can vectorise.
    pub fn add_values(&mut self, xs: &[f64], zero_pdf: u64) {
        self.zero_pdf += zero_pdf;
        if self.shift.is_none() {
            self.shift = xs.iter().copied().find(|x| x.is_finite());
        }
        let k = self.shift.unwrap_or(0.0);
        // Align to the lane of the next sample, then whole groups of four.
        let mut rest = xs;
        while !rest.is_empty() && !self.k.is_multiple_of(LANES as u64) {
            self.push_shifted(rest[0], k);
            rest = &rest[1..];
        }
        let mut groups = rest.chunks_exact(LANES);
        let (mut n, mut s1, mut s2) = (self.n, self.s1, self.s2);
        for g in &mut groups {
            for j in 0..LANES {
                let x = g[j];
                let finite = x.is_finite();
                let d = if finite { x - k } else { 0.0 };
                n[j] += u64::from(finite);
                s1[j] += d;
                s2[j] += d * d;
            }
        }
        let tail = groups.remainder();
        let whole = (rest.len() - tail.len()) as u64;
        self.nonfinite += whole - (n.iter().sum::<u64>() - self.n.iter().sum::<u64>());
        (self.n, self.s1, self.s2) = (n, s1, s2);
        self.k += whole;
        for x in tail {
            self.push_shifted(*x, k);
        }
    }

    fn push_shifted(&mut self, x: f64, k: f64) {
        let lane = (self.k % LANES as u64) as usize;
        self.k += 1;
        if x.is_finite() {
            let d = x - k;
            self.n[lane] += 1;
            self.s1[lane] += d;
            self.s2[lane] += d * d;
        } else {
            self.nonfinite += 1;
        }
    }

    /// The block's statistics as a [`Welford`] (one division for the whole block).
    #[must_use]
    pub fn finish(&self) -> Welford {
        let n = (self.n[0] + self.n[1]) + (self.n[2] + self.n[3]);
        let mut w = Welford {
            zero_pdf: self.zero_pdf,
            nonfinite: self.nonfinite,
            ..Welford::default()
        };
        if n == 0 {
            return w;
        }
        let s1 = (self.s1[0] + self.s1[1]) + (self.s1[2] + self.s1[3]);
        let s2 = (self.s2[0] + self.s2[1]) + (self.s2[2] + self.s2[3]);
        let mean_shifted = s1 / n as f64;
        w.n = n;
        w.mean = self.shift.unwrap_or(0.0) + mean_shifted;
        w.m2 = (s2 - s1 * mean_shifted).max(0.0);
        w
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

    #[test]
    fn block_sums_match_two_pass_and_pushing_gives_the_bits_of_adding() {
        // Values 1e6 + small, as above: the reference comes from the small parts.
        let small: Vec<f64> = (0..1023)
            .map(|i| (f64::from(i) * 0.37).sin_p() * 10.0)
            .collect();
        let mut xs: Vec<f64> = small.iter().map(|d| d + 1e6).collect();
        let ms = small.iter().sum::<f64>() / 1023.0;
        let var = small.iter().map(|x| (x - ms) * (x - ms)).sum::<f64>() / 1022.0;
        let mut b = BlockSums::new();
        b.add_values(&xs, 0);
        let w = b.finish();
        assert_eq!(w.count(), 1023, "count");
        assert!((w.mean() - (1e6 + ms)).abs() < 1e-9, "mean {}", w.mean());
        assert!((w.variance() - var).abs() < 1e-9 * var, "variance");
        // Non-finite values are counted and excluded, zero pdfs counted; pushing one by
        // one, adding in one call and adding in uneven pieces give the same bits.
        xs[5] = f64::NAN;
        xs[700] = f64::INFINITY;
        let mut pushed = BlockSums::new();
        for x in &xs {
            pushed.push(*x);
        }
        pushed.push_zero_pdf();
        xs.push(0.0);
        let mut added = BlockSums::new();
        added.add_values(&xs, 1);
        let mut pieces = BlockSums::new();
        pieces.add_values(&xs[..3], 0);
        pieces.add_values(&xs[3..514], 0);
        pieces.add_values(&xs[514..], 1);
        for (name, other) in [("added", added), ("pieces", pieces)] {
            let (a, c) = (pushed.finish(), other.finish());
            assert_eq!(a.mean().to_bits(), c.mean().to_bits(), "{name} mean");
            assert_eq!(a.variance().to_bits(), c.variance().to_bits(), "{name} var");
            assert_eq!(c.nonfinite(), 2, "{name} non-finite");
            assert_eq!(c.zero_pdf(), 1, "{name} zero pdf");
            assert_eq!(c.count(), 1022, "{name} count");
        }
        assert_eq!(BlockSums::new().finish(), Welford::new(), "empty block");
    }
}
