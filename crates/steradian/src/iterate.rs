//! Point sets as plain iterators: `for u in PointSet::Random.points(seed).take(n)`,
//! with no count up front and no `Result` (added beside [`PointSet::generator`]).

use crate::error::Result;
use crate::sampling::points::{PointSet, Points, SOBOL_MAX_POINTS};

/// Points per refill of the iterator's buffer (one PCG jump per block).
const BLOCK: usize = 256;

/// The grid of an open-ended jittered stream: 2¹⁵ × 2¹⁵ cells, one point in each of
/// distinct pseudo-randomly chosen cells (no stratification for a prefix).
const JITTERED_OPEN_ENDED: u64 = (1 << 30) - 1;

/// An iterator over the points u ∈ [0, 1)² of one point set, seed and pair `dim`, made
/// by [`PointSet::points`] or [`PointSet::points_n`]; point i is exactly
/// `set.generator(seed, 0, dim, n).point(i)`.
#[derive(Debug, Clone)]
pub struct PointIter {
    set: PointSet,
    seed: u64,
    points: Points,
    next: u64,
    buf: Vec<[f64; 2]>,
    pos: usize,
}

impl PointIter {
    fn new(set: PointSet, seed: u64, points: Points) -> Self {
        Self {
            set,
            seed,
            points,
            next: 0,
            buf: Vec::with_capacity(BLOCK),
            pos: 0,
        }
    }

    /// The same iterator for the 2-D pair `dim` of a sample (0 for the first pair, 1 for a
    /// second, …): an independent stream with the same seed.
    #[must_use]
    pub fn dim(self, dim: u32) -> Self {
        let (set, seed) = (self.set, self.seed);
        // n was accepted for this set when the iterator was made, so this cannot fail.
        match set.generator(seed, 0, dim, self.points.len()) {
            Ok(g) => Self::new(set, seed, g),
            Err(_) => self,
        }
    }
}

impl Iterator for PointIter {
    type Item = [f64; 2];

    fn next(&mut self) -> Option<[f64; 2]> {
        if self.pos == self.buf.len() {
            if self.next >= self.points.len() {
                return None;
            }
            self.buf.clear();
            self.buf
                .extend(self.points.iter_from(self.next).take(BLOCK));
            self.next += self.buf.len() as u64;
            self.pos = 0;
        }
        let u = self.buf[self.pos];
        self.pos += 1;
        Some(u)
    }
}

impl PointSet {
    /// The points of this set for `seed` (run 0, pair 0) as an iterator, without a count:
    ///
    /// * `Random`: endless (2⁶⁴ points), the same points as [`PointSet::generator`];
    /// * `Sobol`: the scrambled sequence, 2³² points; any power-of-two prefix is a net;
    /// * `Jittered`: stratification needs the count up front ([`PointSet::points_n`]);
    ///   without one, the points lie in distinct pseudo-random cells of a 2¹⁵ × 2¹⁵ grid,
    ///   uniform and unbiased, but a prefix is no better stratified than `Random`.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let mean_x = PointSet::Random.points(7).take(10_000).map(|u| u[0]).sum::<f64>() / 1e4;
    /// assert!((mean_x - 0.5).abs() < 0.02);
    /// let g = PointSet::Random.generator(7, 0, 0, 3)?;
    /// let first: Vec<[f64; 2]> = PointSet::Random.points(7).take(3).collect();
    /// assert_eq!(first, [g.point(0), g.point(1), g.point(2)]);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn points(self, seed: u64) -> PointIter {
        let n = match self {
            Self::Random => u64::MAX,
            Self::Sobol => SOBOL_MAX_POINTS,
            Self::Jittered => JITTERED_OPEN_ENDED,
        };
        match self.generator(seed, 0, 0, n) {
            Ok(g) => PointIter::new(self, seed, g),
            // Unreachable: n is within every set's limit; fall back to random points.
            Err(_) => Self::Random.points(seed),
        }
    }

    /// The first `n` points of this set for `seed` (run 0, pair 0), stratified for `n`
    /// (jittered: an ⌈√n⌉² grid).
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let cells: Vec<(u32, u32)> = PointSet::Jittered.points_n(1, 4)?
    ///     .map(|u| ((u[0] * 2.0) as u32, (u[1] * 2.0) as u32)).collect();
    /// for c in [(0, 0), (0, 1), (1, 0), (1, 1)] { assert!(cells.contains(&c)); }
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`PointSet::generator`]: `n: must be > 0`, `n: at most 2^32 for sobol`,
    /// `n: at most 2^30 for jittered`.
    pub fn points_n(self, seed: u64, n: u64) -> Result<PointIter> {
        Ok(PointIter::new(self, seed, self.generator(seed, 0, 0, n)?))
    }
}
