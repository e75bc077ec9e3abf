//! Point sets on [0, 1)²: independent random points, jittered (stratified) points and
//! Owen-scrambled Sobol' points.
//!
//! Every point is a pure function of (seed, run, dim, index, n): an estimator can split
//! its n samples across threads by index ranges and get bit-identical results, on every
//! platform (wasm32 included: no threads, clocks or platform randomness are used).
//! `dim` numbers the 2-D pairs that one sample draws (dim 0 for the first pair, 1 for a
//! second, …); different (seed, run, dim) give statistically independent streams,
//! derived by hashing, never from thread ids.

use crate::error::{Error, Result};
use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// The kind of point set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PointSet {
    /// Independent uniform points: point i is the outputs 2i and 2i + 1 of one PCG-64
    /// stream (O'Neill 2014; `rand_pcg::Pcg64`) seeded by hash(seed, run, dim),
    /// 53 random bits per coordinate. RMSE ∝ N^(−1/2).
    Random,
    /// Jittered points on an m × m grid, m = ⌈√n⌉: point i lies uniformly in its own
    /// cell. When n is a square every cell holds exactly one point; otherwise the n
    /// points occupy n distinct cells of the m² chosen by a pseudo-random permutation
    /// (Kensler 2013, "Correlated multi-jittered sampling") keyed by (seed, run, dim),
    /// so each point is still uniform on [0, 1)² and the estimator unbiased.
    /// RMSE ∝ N^(−3/4) across an edge, N^(−1) on smooth integrands.
    Jittered,
    /// Sobol' points with Owen scrambling and nested uniform index shuffling (Burley
    /// 2020, "Practical Hash-based Owen Scrambling", JCGT 9(4)): the 2-D (0, 2)-sequence
    /// of Sobol's first two dimensions in 32-bit precision, each coordinate and the index
    /// scrambled with seeds from hash(seed, run, dim), so that the pairs of different
    /// dimensions are independent randomisations (padding). For n a power of two the
    /// first n points are a (0, m, 2)-net. Up to 2³² points, 32 bits per coordinate (the
    /// `sobol_burley` crate stops at 2¹⁶ points and 24 bits, too few for 10⁶-sample runs).
    /// RMSE up to N^(−3/2) on smooth integrands.
    Sobol,
}

/// The largest n for [`PointSet::Sobol`] (32-bit indices).
pub const SOBOL_MAX_POINTS: u64 = 1 << 32;

/// The largest n for [`PointSet::Jittered`] (the grid must fit the 32-bit permutation).
pub const JITTERED_MAX_POINTS: u64 = 1 << 30;

/// SplitMix64's finaliser (Steele, Lea and Flood 2014): a bijective 64-bit mix.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The stream key of (seed, run, dim).
fn key(seed: u64, run: u64, dim: u32) -> u64 {
    mix(seed ^ mix(run ^ mix(u64::from(dim) ^ 0x5eed_5eed_0000_0000)))
}

/// 53 high bits of x as a double in [0, 1).
fn unit_f64(x: u64) -> f64 {
    (x >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Kensler's hashed permutation of [0, l) (cycle walking), keyed by p.
fn permute(mut i: u32, l: u32, p: u32) -> u32 {
    let mut w = l - 1;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    loop {
        i ^= p;
        i = i.wrapping_mul(0xe170_893d);
        i ^= p >> 16;
        i ^= (i & w) >> 4;
        i ^= p >> 8;
        i = i.wrapping_mul(0x0929_eb3f);
        i ^= p >> 23;
        i ^= (i & w) >> 1;
        i = i.wrapping_mul(1 | p >> 27);
        i = i.wrapping_mul(0x6935_fa69);
        i ^= (i & w) >> 11;
        i = i.wrapping_mul(0x74dc_b303);
        i ^= (i & w) >> 2;
        i = i.wrapping_mul(0x9e50_1cc3);
        i ^= (i & w) >> 2;
        i = i.wrapping_mul(0xc860_a3df);
        i &= w;
        i ^= i >> 5;
        if i < l {
            break;
        }
    }
    ((u64::from(i) + u64::from(p)) % u64::from(l)) as u32
}

impl PointSet {
    /// The scheme's name: `random`, `jittered`, `sobol`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Random => "random",
            Self::Jittered => "jittered",
            Self::Sobol => "sobol",
        }
    }

    /// The generator of the n points of run `run` with seed `seed` for pair `dim`.
    ///
    /// # Errors
    /// `n: must be > 0`; `n: at most 2^32 for sobol`; `n: at most 2^30 for jittered`.
    ///
    /// ```
    /// use steradian::sampling::points::PointSet;
    /// let g = PointSet::Jittered.generator(1, 0, 0, 4).unwrap();
    /// let mut cells: Vec<(u32, u32)> = (0..4)
    ///     .map(|i| { let p = g.point(i); ((p[0] * 2.0) as u32, (p[1] * 2.0) as u32) })
    ///     .collect();
    /// cells.sort();
    /// assert_eq!(cells, vec![(0, 0), (0, 1), (1, 0), (1, 1)]);
    /// ```
    pub fn generator(self, seed: u64, run: u64, dim: u32, n: u64) -> Result<Points> {
        if n == 0 {
            return Err(Error::invalid("n", "must be > 0"));
        }
        let mut m = 1;
        match self {
            Self::Random => {}
            Self::Jittered => {
                if n > JITTERED_MAX_POINTS {
                    return Err(Error::invalid("n", "at most 2^30 for jittered"));
                }
                m = (n as f64).sqrt().ceil() as u64;
                while m * m < n {
                    m += 1;
                }
                while m > 1 && (m - 1) * (m - 1) >= n {
                    m -= 1;
                }
            }
            Self::Sobol => {
                if n > SOBOL_MAX_POINTS {
                    return Err(Error::invalid("n", "at most 2^32 for sobol"));
                }
            }
        }
        let k = key(seed, run, dim);
        Ok(Points {
            set: self,
            n,
            m,
            key: k,
            sobol_seed: mix(k ^ 0x005b_0b01),
            sobol_seed_y: mix(mix(k ^ 0x005b_0b01)) as u32,
            dim,
        })
    }
}

/// The points of one (set, seed, run, dim, n), made by [`PointSet::generator`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Points {
    set: PointSet,
    n: u64,
    m: u64,
    key: u64,
    sobol_seed: u64,
    /// The second coordinate's scrambling seed, `mix(sobol_seed)` (low 32 bits).
    sobol_seed_y: u32,
    dim: u32,
}

impl Points {
    /// The number of points n.
    #[must_use]
    pub fn len(&self) -> u64 {
        self.n
    }

    /// Always false (n ≥ 1).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The PCG stream of this generator, positioned at point `index`.
    fn stream_at(&self, index: u64) -> Pcg64 {
        let mut rng = Pcg64::seed_from_u64(self.key);
        rng.advance(2 * u128::from(index));
        rng
    }

    /// Point `index` (taken modulo n), in [0, 1)². Random access: the PCG stream is
    /// advanced in O(log index); use [`Points::iter_from`] for consecutive points.
    #[must_use]
    pub fn point(&self, index: u64) -> [f64; 2] {
        let i = index % self.n;
        if self.set == PointSet::Sobol {
            self.sobol(i)
        } else {
            let mut rng = self.stream_at(i);
            self.point_from_stream(i, &mut rng)
        }
    }

    fn sobol(&self, i: u64) -> [f64; 2] {
        // i < n ≤ 2³² (checked by the generator). With R the bit reversal and S(x, s) =
        // R(LK(R(x), s)) the nested uniform scramble, the point is
        //   index = S(i, s₀),  x = S(R(index), s₁),  y = S(D(index), s_y)
        // (D = sobol_dim1_bits). Since R(R(z)) = z this is, with r = LK(R(i), s₀) = R(index),
        //   x = R(LK(index, s₁)),  y = R(LK(R(D(R(r))), s_y)),
        // four reversals instead of seven; R∘D∘R is linear too and has its own tables.
        let s = self.sobol_seed;
        let r = laine_karras((i as u32).reverse_bits(), s as u32);
        let x = laine_karras(r.reverse_bits(), (s >> 32) as u32).reverse_bits();
        let y = laine_karras(sobol_dim1_reversed(r), self.sobol_seed_y).reverse_bits();
        [to_unit_32(x), to_unit_32(y)]
    }

    fn point_from_stream(&self, i: u64, rng: &mut Pcg64) -> [f64; 2] {
        let a = unit_f64(rng.next_u64());
        let b = unit_f64(rng.next_u64());
        match self.set {
            PointSet::Random | PointSet::Sobol => [a, b],
            PointSet::Jittered => {
                let cells = self.m * self.m;
                let c = if cells == self.n {
                    i
                } else {
                    u64::from(permute(i as u32, cells as u32, self.key as u32))
                };
                let m = self.m as f64;
                let x = ((c % self.m) as f64 + a) / m;
                let y = ((c / self.m) as f64 + b) / m;
                // (k + a)/m may round up to 1 for the last cell.
                [
                    x.min(1.0 - f64::EPSILON / 2.0),
                    y.min(1.0 - f64::EPSILON / 2.0),
                ]
            }
        }
    }

    /// The points `start`, `start + 1`, …, n − 1 in order (the same values as
    /// [`Points::point`], generated sequentially).
    pub fn iter_from(&self, start: u64) -> impl Iterator<Item = [f64; 2]> + '_ {
        let mut rng = self.stream_at(start);
        (start..self.n).map(move |i| match self.set {
            PointSet::Sobol => self.sobol(i),
            _ => self.point_from_stream(i, &mut rng),
        })
    }
}

impl Points {
    /// Writes points `start`, `start + 1`, … into `out` (the values of
    /// [`Points::point`], bit for bit), stopping at n − 1. Random and jittered points
    /// come from four copies of the PCG stream, each advanced to its own quarter of
    /// `out` and stepped in turn: four independent recurrences that the processor
    /// overlaps, for the same outputs as one stream stepped four times as often.
    pub fn fill(&self, start: u64, out: &mut [[f64; 2]]) {
        let len = (out.len() as u64).min(self.n.saturating_sub(start)) as usize;
        let out = &mut out[..len];
        if self.set == PointSet::Sobol {
            for (i, o) in (start..).zip(out.iter_mut()) {
                *o = self.sobol(i);
            }
            return;
        }
        let q = len / 4;
        let first = self.stream_at(start);
        let mut lanes: [Pcg64; 4] = std::array::from_fn(|j| {
            let mut r = first.clone();
            r.advance(2 * (j * q) as u128);
            r
        });
        let base = [0, q, 2 * q, 3 * q].map(|b| start + b as u64);
        for t in 0..q {
            for j in 0..4 {
                out[j * q + t] = self.point_from_stream(base[j] + t as u64, &mut lanes[j]);
            }
        }
        // The last lane goes on past its quarter to the end.
        for (k, o) in out.iter_mut().enumerate().skip(4 * q) {
            *o = self.point_from_stream(start + k as u64, &mut lanes[3]);
        }
    }
}

/// R(D(R(z))) with R the bit reversal and D Sobol's second dimension ([`sobol_dim1_bits`]).
///
/// D and R are linear over GF(2), so R∘D∘R is the XOR of the images of z's four bytes:
/// four lookups in [`SOBOL_DIM1_REVERSED_BYTES`] instead of a loop over 32 bits with a
/// branch each (the same values; the bit loop is the definition and builds the tables).
fn sobol_dim1_reversed(z: u32) -> u32 {
    let t = &SOBOL_DIM1_REVERSED_BYTES;
    t[0][(z & 0xff) as usize]
        ^ t[1][((z >> 8) & 0xff) as usize]
        ^ t[2][((z >> 16) & 0xff) as usize]
        ^ t[3][(z >> 24) as usize]
}

/// `SOBOL_DIM1_REVERSED_BYTES[k][b]` = R(D(R(b << 8k))), computed at compile time.
static SOBOL_DIM1_REVERSED_BYTES: [[u32; 256]; 4] = {
    let mut t = [[0_u32; 256]; 4];
    let mut k = 0;
    while k < 4 {
        let mut b = 0;
        while b < 256 {
            let z = (b as u32) << (8 * k);
            t[k][b] = sobol_dim1_bits(z.reverse_bits()).reverse_bits();
            b += 1;
        }
        k += 1;
    }
    t
};

/// Sobol's second dimension D(i): the XOR of the generator-matrix columns vₖ for the set
/// bits of `i`, with v₀ = 2³¹ and vₖ = vₖ₋₁ ⊕ (vₖ₋₁ ≫ 1) (primitive polynomial x + 1; the
/// first dimension is the bit reversal of i). Together they form a (0, 2)-sequence.
const fn sobol_dim1_bits(mut i: u32) -> u32 {
    let mut v: u32 = 1 << 31;
    let mut x = 0;
    while i != 0 {
        if i & 1 == 1 {
            x ^= v;
        }
        i >>= 1;
        v ^= v >> 1;
    }
    x
}

/// Burley's improved Laine–Karras hash: output bit j depends only on input bits ≤ j, so
/// on bit-reversed values it is a nested uniform (Owen) scramble.
fn laine_karras(mut x: u32, seed: u32) -> u32 {
    x ^= x.wrapping_mul(0x3d20_adea);
    x = x.wrapping_add(seed);
    x = x.wrapping_mul((seed >> 16) | 1);
    x ^= x.wrapping_mul(0x0552_6c56);
    x ^= x.wrapping_mul(0x53a2_2864);
    x
}

/// Owen scramble of a 32-bit fixed-point value (Burley 2020, listing 3); the points
/// apply it in the rearranged form of [`Points::sobol`].
#[cfg(test)]
fn nested_uniform_scramble(x: u32, seed: u32) -> u32 {
    laine_karras(x.reverse_bits(), seed).reverse_bits()
}

/// x / 2³², in [0, 1).
fn to_unit_32(x: u32) -> f64 {
    f64::from(x) * (1.0 / 4_294_967_296.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_byte_tables_give_the_bit_loop_of_the_second_sobol_dimension() {
        let table = |i: u32| sobol_dim1_reversed(i.reverse_bits()).reverse_bits();
        // Every single bit, the ends, and 10⁵ hashed indices.
        let mut cases: Vec<u32> = (0..32).map(|k| 1_u32 << k).collect();
        cases.extend([0, 1, 3, u32::MAX, u32::MAX - 1, 0x8000_0001]);
        cases.extend((0..100_000_u64).map(|k| mix(k) as u32));
        for i in cases {
            assert_eq!(table(i), sobol_dim1_bits(i), "i = {i:#x}");
        }
        // The first points of the (0, 2)-sequence: 0, 1/2, 3/4, 1/4 in 32-bit fixed point.
        let first: Vec<u32> = (0..4).map(sobol_dim1_bits).collect();
        assert_eq!(first, [0, 1 << 31, 3 << 30, 1 << 30]);
    }

    #[test]
    fn sobol_points_are_the_nested_scrambles_of_the_definition() {
        let p = PointSet::Sobol.generator(7, 3, 0, 1 << 20).expect("points");
        let s = p.sobol_seed;
        for i in (0..4096_u64).chain((0..4096).map(|k| mix(k) % (1 << 20))) {
            // Burley 2020: index = S(i), x = S(R(index)), y = S(D(index)).
            let index = nested_uniform_scramble(i as u32, s as u32);
            let x = nested_uniform_scramble(index.reverse_bits(), (s >> 32) as u32);
            let y = nested_uniform_scramble(sobol_dim1_bits(index), mix(s) as u32);
            let [px, py] = p.point(i);
            assert_eq!(
                [px.to_bits(), py.to_bits()],
                [to_unit_32(x).to_bits(), to_unit_32(y).to_bits()],
                "i = {i}"
            );
        }
    }
}
