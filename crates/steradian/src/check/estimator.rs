//! A student's estimator of E on a scene: sample by sample against the library's
//! estimator of the same kind, and through the library's convergence study.

use super::{CheckFailure, ratio_hint};
use crate::error::{Error, Result};
use crate::estimate::estimators::{EstimatorKind, build_sample_estimator};
use crate::estimate::runs::{PointSource, SampleEstimator};
use crate::estimate::study::Convergence;
use crate::progressive::{ConvergeJob, Work};
use crate::sampling::points::{PointSet, Points};
use crate::scene::Scene;

/// Samples compared by [`compare_per_sample`].
pub const PER_SAMPLE_N: u64 = 1024;

/// What a passed [`compare_per_sample`] measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PerSample {
    /// Samples compared.
    pub n: u64,
    /// The largest |yours − library's| / max(|library's|, 1e-300 · scale) over the samples.
    pub max_rel_diff: f64,
    /// The mean of your samples.
    pub mean: f64,
}

/// Runs your estimator and the library's estimator of `kind` on the same
/// [`PER_SAMPLE_N`] random points (seed 0) and compares them sample by sample.
///
/// `mine(u)` gets the same 2-D points as the library's estimator, one per dimension it
/// uses (for `Area`: `u[i]` for emitter i, then one for the sky if there is one), and
/// returns f(x)/p(x) for that sample (0 where the pdf is 0). Agreement is within 1e-9
/// relative to the largest library sample.
///
/// ```
/// use steradian::check::compare_per_sample;
/// use steradian::prelude::*;
/// let scene = Scene::unit_square();
/// let r = *scene.receiver();
/// let Shape::Rectangle(lamp) = scene.emitters()[0].shape().clone() else { unreachable!() };
/// // Uniform points on the lamp: weight L cosθᵢ cosθₒ A / d².
/// let mine = move |u: &[[f64; 2]]| {
///     let [a, b] = lamp.edges();
///     let x = lamp.corner() + u[0][0] * a + u[0][1] * b;
///     let d = x - r.point();
///     let cos_i = r.normal().dot(d).max(0.0) / d.length();
///     let cos_o = lamp.normal().dot(-d).abs() / d.length();
///     cos_i * cos_o * lamp.area() / d.length_squared()
/// };
/// compare_per_sample(&scene, EstimatorKind::Area, mine).unwrap();
/// ```
///
/// # Errors
/// `per-sample` when the estimator of `kind` does not apply to the scene, or at the
/// first sample that differs, with u, both values and their ratio.
pub fn compare_per_sample<F>(
    scene: &Scene,
    kind: EstimatorKind,
    mine: F,
) -> std::result::Result<PerSample, CheckFailure>
where
    F: Fn(&[[f64; 2]]) -> f64,
{
    let fail = |m: String| CheckFailure::new("per-sample", m);
    let lib = build_sample_estimator(kind, scene).map_err(|e| fail(e.to_string()))?;
    let dims = lib.dims();
    let gens = (0..dims)
        .map(|d| PointSet::Random.generator(0, 0, d as u32, PER_SAMPLE_N))
        .collect::<Result<Vec<Points>>>()
        .map_err(|e| fail(e.to_string()))?;
    let mut pairs = Vec::with_capacity(PER_SAMPLE_N as usize);
    let mut u = vec![[0.0; 2]; dims];
    for i in 0..PER_SAMPLE_N {
        for (d, g) in gens.iter().enumerate() {
            u[d] = g.point(i);
        }
        pairs.push((u.clone(), mine(&u), lib.sample(&u).unwrap_or(0.0)));
    }
    let scale = pairs.iter().map(|p| p.2.abs()).fold(0.0, f64::max);
    let mut worst = 0.0_f64;
    for (i, (u, a, b)) in pairs.iter().enumerate() {
        let diff = (a - b).abs();
        if !a.is_finite() || diff > 1e-9 * scale.max(b.abs()) {
            return Err(fail(format!(
                "sample {i} at u = {u:?}: yours {a}, the library's {} estimator {b}; ratio {:.6}{}",
                kind.name(),
                a / b,
                if *b == 0.0 { "" } else { ratio_hint(a / b) }
            )));
        }
        worst = worst.max(diff / scale.max(1e-300));
    }
    Ok(PerSample {
        n: PER_SAMPLE_N,
        max_rel_diff: worst,
        mean: pairs.iter().map(|p| p.1).sum::<f64>() / PER_SAMPLE_N as f64,
    })
}

/// Your estimator as the library's [`SampleEstimator`].
struct Mine<F> {
    dims: usize,
    f: F,
}

impl<F: Fn(&[[f64; 2]]) -> f64 + Send + Sync> SampleEstimator for Mine<F> {
    fn dims(&self) -> usize {
        self.dims
    }
    fn sample(&self, u: &[[f64; 2]]) -> Option<f64> {
        Some((self.f)(u))
    }
}

/// One run's points: a generator per dimension.
struct RunPoints(Vec<Points>);

impl PointSource for RunPoints {
    fn fill(&self, dim: usize, start: u64, out: &mut [[f64; 2]]) {
        for (o, p) in out.iter_mut().zip(self.0[dim].iter_from(start)) {
            *o = p;
        }
    }
}

/// The library's convergence study for your estimator: N doubling from 1 to
/// `max_samples`, `runs` independent runs of `points` per N, the RMSE against the
/// scene's exact E and the fitted log-log slope (−½ for an unbiased Monte Carlo
/// estimator with random points). `mine(u)` gets one 2-D point per emitter, then one for
/// the sky if the scene has one (as the library's `Area` estimator).
///
/// ```
/// use steradian::check::converge_mine;
/// use steradian::prelude::*;
/// // A wrong estimator (a constant) does not converge: its RMSE stays flat.
/// let c = converge_mine(&Scene::unit_square(), |_u: &[[f64; 2]]| 0.5, PointSet::Random, 1024, 4)?;
/// assert!((c.rows.last().unwrap().rmse - (0.752274688454107 - 0.5)).abs() < 1e-12);
/// # Ok::<(), steradian::Error>(())
/// ```
///
/// # Errors
/// `runs: must be in 1..=4096`, `samples: must be in 1..=2^32`, a point set that cannot
/// hold `max_samples`, and the errors of [`Scene::evaluate`].
pub fn converge_mine<F>(
    scene: &Scene,
    mine: F,
    points: PointSet,
    max_samples: u64,
    runs: u32,
) -> Result<Convergence>
where
    F: Fn(&[[f64; 2]]) -> f64 + Send + Sync + 'static,
{
    let dims = scene.emitters().len() + usize::from(scene.sky().is_some());
    if dims == 0 {
        return Err(Error::not_applicable("scene", "has no emitter and no sky"));
    }
    points
        .generator(0, 0, 0, max_samples.max(1))
        .map_err(|e| Error::invalid("samples", e.to_string()))?;
    let work = Work::MonteCarlo {
        estimator: Box::new(Mine { dims, f: mine }),
        points: Box::new(move |run, n| {
            let gens = (0..dims)
                .map(|d| points.generator(0x5717_d347, u64::from(run), d as u32, n))
                .collect::<Result<Vec<_>>>()?;
            Ok(Box::new(RunPoints(gens)) as Box<dyn PointSource>)
        }),
    };
    let reference = scene.evaluate()?.irradiance;
    let levels = crate::estimate::study::levels_for(points, 1, max_samples, 2);
    let mut job = ConvergeJob::new(work, reference, levels, runs)?;
    while !job.is_done() {
        job.step(1 << 20)?;
    }
    let mut rows = job.rows().to_vec();
    if crate::estimate::study::spread_over_runs(points, runs) {
        for row in &mut rows {
            row.std_error = crate::estimate::study::run_spread(row, reference, runs);
        }
    }
    Ok(Convergence {
        reference,
        estimator: "mine",
        points: points.name(),
        levels: crate::estimate::study::level_rule(points, 2),
        slope: job.slope(),
        rows,
    })
}
