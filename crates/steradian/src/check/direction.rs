//! Checks of a direction sampler (sphere, hemisphere, cone) against its own pdf: the pdf
//! integrates to 1, samples are unit, finite and inside the domain, the returned pdf is
//! the pdf function's, a χ² goodness of fit on a (θ, φ) histogram, and a two-sample test
//! against another sampler (the library's).

use super::chi2::{pearson, two_sample};
use super::{ALPHA, CheckFailure, at_least_1000, ratio_hint};
use crate::estimate::quadrature::gauss_legendre;
use crate::math::Portable as _;
use crate::sampling::points::PointSet;
use crate::sampling::warps::Cone;
use crate::sampling::{DirectionSample, Frame};
use glam::DVec3;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// A direction sampler: `sample(u)` maps u ∈ [0, 1)² to a unit direction and its pdf
/// (sr⁻¹), `pdf(dir)` evaluates that pdf. A pair of closures is one:
/// `(|u| DirectionSample { dir, pdf }, |dir| pdf)`.
pub trait DirectionSampler {
    /// The direction for `u` and its pdf per steradian.
    fn sample(&self, u: [f64; 2]) -> DirectionSample;
    /// The pdf per steradian at the unit direction `dir`.
    fn pdf(&self, dir: DVec3) -> f64;
}

impl<S, P> DirectionSampler for (S, P)
where
    S: Fn([f64; 2]) -> DirectionSample,
    P: Fn(DVec3) -> f64,
{
    fn sample(&self, u: [f64; 2]) -> DirectionSample {
        (self.0)(u)
    }
    fn pdf(&self, dir: DVec3) -> f64 {
        (self.1)(dir)
    }
}

/// The library's cone sampler as a [`DirectionSampler`] (for [`compare_directions`]).
impl DirectionSampler for Cone {
    fn sample(&self, u: [f64; 2]) -> DirectionSample {
        Cone::sample(self, u)
    }
    fn pdf(&self, dir: DVec3) -> f64 {
        Cone::pdf(self, dir)
    }
}

/// The domain of a direction sampler, about the local +Z axis (the convention of
/// [`crate::sampling::warps`]; use a [`Frame`] for another axis).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Directions {
    /// The whole sphere, 4π sr.
    Sphere,
    /// The upper hemisphere z ≥ 0, 2π sr.
    Hemisphere,
    /// The cone of directions within the cone's half-angle of +Z.
    Cone(Cone),
}

impl Directions {
    /// The largest polar angle θ of the domain.
    fn theta_max(self) -> f64 {
        match self {
            Self::Sphere => PI,
            Self::Hemisphere => FRAC_PI_2,
            // θ = 2 asin √((1 − cosα)/2), accurate for tiny cones.
            Self::Cone(c) => 2.0 * (0.5 * c.one_minus_cos()).sqrt().min(1.0).asin_p(),
        }
    }

    fn name(self) -> &'static str {
        match self {
            Self::Sphere => "sphere",
            Self::Hemisphere => "hemisphere",
            Self::Cone(_) => "cone",
        }
    }

    /// Whether a unit `dir` lies in the domain (with a rounding allowance).
    fn contains(self, dir: DVec3) -> bool {
        match self {
            Self::Sphere => true,
            Self::Hemisphere => dir.z >= -1e-12,
            Self::Cone(c) => 1.0 - dir.z <= c.one_minus_cos() * (1.0 + 1e-9) + 1e-15,
        }
    }
}

/// What a passed [`check_direction_sampler`] measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SamplerReport {
    /// Samples drawn.
    pub n: u64,
    /// ∫ pdf over the domain by quadrature (≈ 1).
    pub pdf_integral: f64,
    /// Pearson's χ² statistic of the histogram.
    pub chi2: f64,
    /// Its degrees of freedom.
    pub dof: usize,
    /// Its p-value (a correct sampler gives p uniform on [0, 1]).
    pub p_value: f64,
}

/// (θ, φ) of a local direction, φ ∈ [0, 2π).
fn theta_phi(l: DVec3) -> (f64, f64) {
    let theta = l.x.hypot_p(l.y).atan2_p(l.z);
    let mut phi = l.y.atan2_p(l.x);
    if phi < 0.0 {
        phi += TAU;
    }
    (theta, phi)
}

fn dir_of(theta: f64, phi: f64) -> DVec3 {
    let (st, ct) = theta.sin_cos_p();
    let (sp, cp) = phi.sin_cos_p();
    DVec3::new(st * cp, st * sp, ct)
}

/// ∫∫ pdf(θ, φ) sinθ dθ dφ over one 6-point Gauss–Legendre product cell [t0, t1] × [p0, p1].
fn cell_mass(pdf: &dyn Fn(DVec3) -> f64, frame: &Frame, t: (f64, f64), p: (f64, f64)) -> f64 {
    let (x, w) = gauss_legendre(6);
    let ht = 0.5 * (t.1 - t.0);
    let hp = 0.5 * (p.1 - p.0);
    let mut sum = 0.0;
    for (xi, wi) in x.iter().zip(&w) {
        let th = t.0 + ht * (xi + 1.0);
        for (xj, wj) in x.iter().zip(&w) {
            let ph = p.0 + hp * (xj + 1.0);
            sum += wi * wj * pdf(frame.to_world(dir_of(th, ph))) * th.sin_p();
        }
    }
    sum * ht * hp
}

/// Deepest halving of a bin in [`bin_mass`]: a cell 2⁻⁷ of the bin's sides.
const MAX_BIN_DEPTH: u32 = 7;

/// ∫∫ pdf(θ, φ) sinθ dθ dφ over the bin [t0, t1] × [p0, p1], adaptively: the 6-point
/// Gauss–Legendre product rule on the cell against the sum over its four quarters; where
/// they differ by more than 1e-6 (relative, or 1e-12 of the bin's mass absolute) the
/// quarters are refined in turn, down to [`MAX_BIN_DEPTH`]. A pdf with a jump inside a bin
/// (the rim of a cone, the edge of a polygon's projection) is integrated to about 2⁻⁷ of
/// the jump's share of the bin instead of the ~10 % a fixed rule leaves, which a χ² test with
/// 10⁵ samples would report as a misfit of a correct sampler.
fn bin_mass(pdf: &dyn Fn(DVec3) -> f64, frame: &Frame, t: (f64, f64), p: (f64, f64)) -> f64 {
    let coarse = cell_mass(pdf, frame, t, p);
    refine(pdf, frame, t, p, coarse, 1e-12 * coarse.abs(), 0)
}

/// The masses of the four quarters of a cell (θ low/high × φ low/high).
fn quarters(pdf: &dyn Fn(DVec3) -> f64, frame: &Frame, t: (f64, f64), p: (f64, f64)) -> [f64; 4] {
    let tm = 0.5 * (t.0 + t.1);
    let pm = 0.5 * (p.0 + p.1);
    [
        cell_mass(pdf, frame, (t.0, tm), (p.0, pm)),
        cell_mass(pdf, frame, (t.0, tm), (pm, p.1)),
        cell_mass(pdf, frame, (tm, t.1), (p.0, pm)),
        cell_mass(pdf, frame, (tm, t.1), (pm, p.1)),
    ]
}

fn refine(
    pdf: &dyn Fn(DVec3) -> f64,
    frame: &Frame,
    t: (f64, f64),
    p: (f64, f64),
    coarse: f64,
    floor: f64,
    depth: u32,
) -> f64 {
    let q = quarters(pdf, frame, t, p);
    let fine: f64 = q.iter().sum();
    if depth >= MAX_BIN_DEPTH || (fine - coarse).abs() <= (1e-6 * fine.abs()).max(floor) {
        return fine;
    }
    let tm = 0.5 * (t.0 + t.1);
    let pm = 0.5 * (p.0 + p.1);
    let cells = [
        ((t.0, tm), (p.0, pm)),
        ((t.0, tm), (pm, p.1)),
        ((tm, t.1), (p.0, pm)),
        ((tm, t.1), (pm, p.1)),
    ];
    cells
        .iter()
        .zip(q)
        .map(|(&(ct, cp), m)| refine(pdf, frame, ct, cp, m, floor, depth + 1))
        .sum()
}

/// The χ² goodness of fit of unit `samples` (world space) against `pdf` (sr⁻¹) on a
/// histogram of (θ, φ) in `frame`: θ ∈ [0, θmax] in `nt` bins, φ ∈ [0, 2π) in `np`;
/// samples beyond θmax, and the pdf's mass there, form one more bin. Expected counts
/// integrate pdf·sinθ over each bin (adaptive Gauss–Legendre, which follows a jump of
/// the pdf inside a bin); bins expecting < 5 are pooled.
/// Returns (statistic, degrees of freedom, p-value), or `None` when samples fell where
/// the pdf has no mass.
///
/// ```
/// use steradian::check::direction_chi2;
/// use steradian::prelude::*;
/// use steradian::sampling::warps::{
///     cosine_hemisphere_pdf, sample_cosine_hemisphere, uniform_hemisphere_pdf,
/// };
/// let dirs: Vec<DVec3> = PointSet::Random.points(7).take(20_000)
///     .map(|u| sample_cosine_hemisphere(u).dir)
///     .collect();
/// let frame = Frame::from_unit_normal(DVec3::Z);
/// let half_pi = std::f64::consts::FRAC_PI_2;
/// // Cosine samples fit the cosine pdf, and not the uniform one.
/// let (_, _, p) = direction_chi2(&dirs, &cosine_hemisphere_pdf, &frame, half_pi, 8, 16).unwrap();
/// assert!(p > 1e-3, "p = {p}");
/// let (_, _, p) = direction_chi2(&dirs, &uniform_hemisphere_pdf, &frame, half_pi, 8, 16).unwrap();
/// assert!(p < 1e-9, "p = {p}");
/// ```
#[must_use]
pub fn direction_chi2(
    samples: &[DVec3],
    pdf: &dyn Fn(DVec3) -> f64,
    frame: &Frame,
    theta_max: f64,
    nt: usize,
    np: usize,
) -> Option<(f64, usize, f64)> {
    let (observed, expected) = histogram(samples, pdf, frame, theta_max, nt, np);
    pearson(&observed, &expected)
}

fn histogram(
    samples: &[DVec3],
    pdf: &dyn Fn(DVec3) -> f64,
    frame: &Frame,
    theta_max: f64,
    nt: usize,
    np: usize,
) -> (Vec<f64>, Vec<f64>) {
    let n = samples.len() as f64;
    let mut observed = vec![0.0; nt * np + 1];
    for s in samples {
        observed[bin(frame.to_local(*s), theta_max, nt, np)] += 1.0;
    }
    let mut expected = vec![0.0; nt * np + 1];
    let dt = theta_max / nt as f64;
    let dp = TAU / np as f64;
    let mut total = 0.0;
    for i in 0..nt {
        for j in 0..np {
            let t = (i as f64 * dt, (i + 1) as f64 * dt);
            let p = (j as f64 * dp, (j + 1) as f64 * dp);
            let m = bin_mass(pdf, frame, t, p);
            expected[i * np + j] = m * n;
            total += m;
        }
    }
    expected[nt * np] = ((1.0 - total) * n).max(0.0);
    (observed, expected)
}

fn bin(l: DVec3, theta_max: f64, nt: usize, np: usize) -> usize {
    let (theta, phi) = theta_phi(l);
    if theta > theta_max {
        return nt * np;
    }
    let i = ((theta / theta_max * nt as f64) as usize).min(nt - 1);
    let j = ((phi / TAU * np as f64) as usize).min(np - 1);
    i * np + j
}

/// Histogram resolution for n samples: about 50 expected per bin, nt × 2nt bins.
fn resolution(n: u64) -> (usize, usize) {
    let nt = ((n as f64 / 100.0).sqrt() as usize).clamp(3, 40);
    (nt, 2 * nt)
}

/// Checks a direction sampler against its own pdf on `domain` with `n` samples from
/// random points of `seed`:
///
/// 1. `pdf integral`: ∫ pdf dω over the domain is 1 within 1e-3 (quadrature in θ, φ);
/// 2. `samples`: every direction is finite, unit within 1e-9 and inside the domain, and
///    every returned pdf finite and ≥ 0;
/// 3. `pdf agreement`: the returned pdf equals `pdf(dir)` within 1e-9 (relative);
/// 4. `chi2`: the (θ, φ) histogram of the samples fits the pdf (p ≥ [`ALPHA`]).
///
/// ```
/// use steradian::check::{Directions, check_direction_sampler};
/// use steradian::sampling::warps::{cosine_hemisphere_pdf, sample_cosine_hemisphere};
/// let report = check_direction_sampler(
///     &(sample_cosine_hemisphere, cosine_hemisphere_pdf), Directions::Hemisphere, 50_000, 1,
/// ).unwrap();
/// assert!((report.pdf_integral - 1.0).abs() < 1e-3);
/// ```
///
/// # Errors
/// The first check that fails, with what is wrong; n < 1000 is refused (too few
/// samples for a histogram).
pub fn check_direction_sampler(
    sampler: &dyn DirectionSampler,
    domain: Directions,
    n: u64,
    seed: u64,
) -> Result<SamplerReport, CheckFailure> {
    at_least_1000("samples", n)?;
    let frame = Frame::from_unit_normal(DVec3::Z);
    let theta_max = domain.theta_max();
    let pdf = |d: DVec3| sampler.pdf(d);
    // 1. The pdf integrates to 1 over the domain.
    let (nt, np) = (48, 48);
    let mut integral = 0.0;
    for i in 0..nt {
        for j in 0..np {
            let t = (
                theta_max * f64::from(i) / f64::from(nt),
                theta_max * f64::from(i + 1) / f64::from(nt),
            );
            let p = (
                TAU * f64::from(j) / f64::from(np),
                TAU * f64::from(j + 1) / f64::from(np),
            );
            integral += bin_mass(&pdf, &frame, t, p);
        }
    }
    if !((integral - 1.0).abs() <= 1e-3) {
        return Err(CheckFailure::new(
            "pdf integral",
            format!(
                "the pdf integrates to {integral:.6} over the {}, not 1{}",
                domain.name(),
                ratio_hint(integral)
            ),
        ));
    }
    // 2, 3. Every sample is a unit direction in the domain with the pdf of `pdf`.
    let mut dirs = Vec::with_capacity(n as usize);
    for (k, u) in PointSet::Random.points(seed).take(n as usize).enumerate() {
        let s = sampler.sample(u);
        let bad = |m: String| {
            Err(CheckFailure::new(
                "samples",
                format!("sample {k} at u = {u:?}: {m}"),
            ))
        };
        if !s.dir.is_finite() || !s.pdf.is_finite() || s.pdf < 0.0 {
            return bad(format!(
                "direction {} with pdf {} is not finite and ≥ 0",
                s.dir, s.pdf
            ));
        }
        if (s.dir.length() - 1.0).abs() > 1e-9 {
            return bad(format!(
                "|direction| = {} is not 1 (normalise it)",
                s.dir.length()
            ));
        }
        if !domain.contains(s.dir) {
            return bad(format!(
                "direction {} is outside the {}",
                s.dir,
                domain.name()
            ));
        }
        let want = sampler.pdf(s.dir);
        if (s.pdf - want).abs() > 1e-9 * want.abs().max(s.pdf.abs()) {
            return Err(CheckFailure::new(
                "pdf agreement",
                format!(
                    "sample {k} at u = {u:?} returns pdf {} but pdf(direction) = {want}{}",
                    s.pdf,
                    ratio_hint(s.pdf / want)
                ),
            ));
        }
        dirs.push(s.dir);
    }
    // 4. The samples follow the pdf.
    let (nt, np) = resolution(n);
    let (observed, expected) = histogram(&dirs, &pdf, &frame, theta_max, nt, np);
    let Some((chi2, dof, p_value)) = pearson(&observed, &expected) else {
        return Err(CheckFailure::new(
            "chi2",
            "samples fall where the pdf has no mass",
        ));
    };
    if p_value < ALPHA {
        return Err(CheckFailure::new(
            "chi2",
            format!(
                "the samples do not follow the pdf: χ² = {chi2:.1} with {dof} dof, p = {p_value:.2e} < {ALPHA}; {}",
                where_off(&observed, &expected, nt, np)
            ),
        ));
    }
    Ok(SamplerReport {
        n,
        pdf_integral: integral,
        chi2,
        dof,
        p_value,
    })
}

/// Where the histogram is off, in words: the θ band with the largest excess or deficit.
fn where_off(observed: &[f64], expected: &[f64], nt: usize, np: usize) -> String {
    let band = |i: usize| -> (f64, f64) {
        let o: f64 = observed[i * np..(i + 1) * np].iter().sum();
        let e: f64 = expected[i * np..(i + 1) * np].iter().sum();
        (o, e)
    };
    let (o0, e0) = band(0);
    let (o1, e1) = band(nt - 1);
    let first = o0 / e0.max(1e-300);
    let last = o1 / e1.max(1e-300);
    if first > 1.3 {
        format!(
            "{first:.2}× the expected samples in the first θ band (near the axis): θ drawn \
             uniformly instead of cosθ, i.e. a forgotten sinθ of dω = sinθ dθ dφ?"
        )
    } else if first < 0.7 {
        format!("only {first:.2}× the expected samples in the first θ band (near the axis)")
    } else if !(0.7..=1.3).contains(&last) {
        format!("{last:.2}× the expected samples in the last θ band (near the rim)")
    } else {
        "the θ bands agree; the φ distribution is off".to_string()
    }
}

/// The two-sample χ² test: `mine` and `reference` (e.g. the library's sampler of the
/// same distribution) draw `n` samples each (independent seeds from `seed`), binned on
/// the same (θ, φ) histogram of `domain`. Fails when p < [`ALPHA`]; returns the p-value.
///
/// ```
/// use steradian::check::{Directions, compare_directions};
/// use steradian::sampling::warps::{cosine_hemisphere_pdf, sample_cosine_hemisphere,
///     sample_cosine_hemisphere_polar};
/// let lib = (sample_cosine_hemisphere, cosine_hemisphere_pdf);
/// let polar = (sample_cosine_hemisphere_polar, cosine_hemisphere_pdf);
/// assert!(compare_directions(&polar, &lib, Directions::Hemisphere, 20_000, 3).is_ok());
/// ```
///
/// # Errors
/// `two-sample` with the statistic and the band that differs; n < 1000.
pub fn compare_directions(
    mine: &dyn DirectionSampler,
    reference: &dyn DirectionSampler,
    domain: Directions,
    n: u64,
    seed: u64,
) -> Result<f64, CheckFailure> {
    at_least_1000("two-sample", n)?;
    let (nt, np) = resolution(n);
    let theta_max = domain.theta_max();
    let hist = |s: &dyn DirectionSampler, seed: u64| {
        let mut h = vec![0.0; nt * np + 1];
        for u in PointSet::Random.points(seed).take(n as usize) {
            h[bin(s.sample(u).dir, theta_max, nt, np)] += 1.0;
        }
        h
    };
    let a = hist(mine, seed);
    let b = hist(reference, seed ^ 0x9e37_79b9_7f4a_7c15);
    let (stat, dof, p) = two_sample(&a, &b);
    if p < ALPHA {
        return Err(CheckFailure::new(
            "two-sample",
            format!(
                "your samples and the reference's differ: χ² = {stat:.1} with {dof} dof, p = {p:.2e} < {ALPHA}; {}",
                where_off(&a, &b, nt, np).replace("expected", "reference's")
            ),
        ));
    }
    Ok(p)
}
