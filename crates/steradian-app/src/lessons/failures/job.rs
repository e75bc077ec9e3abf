//! A case's curves, computed a bounded amount per [`CaseJob::step`] (a frame's slice):
//! convergence studies of the core's estimators, curve points of the core's formulas
//! ([`steradian::estimate::gallery`]), and pbrt-v4's fallback run by run.

use std::f64::consts::TAU;

use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::gallery::{f32_disk_errors, fallback_run_error, grazing_irradiance};
use steradian::estimate::study::{Spec, converge_job};
use steradian::math::Portable as _;
use steradian::patch;
use steradian::progressive::ConvergeJob;
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;
use steradian::solid_angle;

use super::cases::{Case, RUNS, SEED};
use super::series::{Series, SeriesId};

use steradian::Result;

type PointFn = Box<dyn Fn(f64) -> Result<f64> + Send + Sync>;

enum Part {
    /// A convergence study whose rows become (N, relative RMSE) points.
    Converge { series: usize, job: ConvergeJob },
    /// y = f(x) at given x, `cost` units of budget per point.
    Points {
        series: usize,
        xs: Vec<f64>,
        next: usize,
        cost: Box<dyn Fn(f64) -> u64 + Send + Sync>,
        f: PointFn,
    },
    /// Case (g)'s fallback curve, one run of one N per piece.
    Fallback {
        series: usize,
        scene: Box<Scene>,
        levels: Vec<u64>,
        level: usize,
        run: u32,
        sq: f64,
    },
}

/// A case's curves, computed a bounded amount per [`CaseJob::step`] (a frame's slice on
/// the web); the result does not depend on how the work is sliced.
pub struct CaseJob {
    case: Case,
    reference: f64,
    omega: Option<f64>,
    series: Vec<Series>,
    parts: Vec<Part>,
    current: usize,
}

fn log_xs(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| {
            let t = k as f64 / (n - 1) as f64;
            10f64.powf_p(lo + (hi - lo) * t)
        })
        .collect()
}

fn lin_xs(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
        .collect()
}

impl CaseJob {
    /// The job of `case`, nothing computed yet.
    ///
    /// # Errors
    /// Errors of the scene or of the convergence studies (none for the built-in cases).
    #[allow(clippy::too_many_lines)] // one arm per case, read side by side
    pub fn new(case: Case) -> Result<Self> {
        let scene = case.scene()?;
        let study = |kind: EstimatorKind, points: PointSet, samples: u64| -> Result<ConvergeJob> {
            let Some(scene) = &scene else {
                return Err(steradian::Error::not_applicable(
                    case.name(),
                    "an analytic case has no scene",
                ));
            };
            converge_job(
                scene,
                &Spec {
                    estimator: kind,
                    points,
                    samples,
                    runs: RUNS,
                    seed: SEED,
                },
            )
        };
        let s = Series::new;
        let unit = || Box::new(|_: f64| 1u64) as Box<dyn Fn(f64) -> u64 + Send + Sync>;
        let (series, parts, reference) = match case {
            Case::CloseLight
            | Case::TinyFarLight
            | Case::Pole
            | Case::MidpointEdge
            | Case::VisibilityForgotten => {
                let (bad, good, n, good_points) = match case {
                    Case::CloseLight => (
                        EstimatorKind::Area,
                        EstimatorKind::SolidAngle,
                        1 << 12,
                        PointSet::Random,
                    ),
                    Case::TinyFarLight => (
                        EstimatorKind::UniformHemisphere,
                        EstimatorKind::SolidAngle,
                        1 << 12,
                        PointSet::Random,
                    ),
                    Case::Pole => (
                        EstimatorKind::ThetaPhiNaive,
                        EstimatorKind::ThetaPhi,
                        1 << 12,
                        PointSet::Random,
                    ),
                    Case::VisibilityForgotten => (
                        EstimatorKind::AreaNoVisibility,
                        EstimatorKind::Area,
                        1 << 12,
                        PointSet::Random,
                    ),
                    _ => (
                        EstimatorKind::QuadratureMidpoint,
                        EstimatorKind::SolidAngle,
                        1 << 14,
                        PointSet::Jittered,
                    ),
                };
                let j0 = study(bad, PointSet::Random, n)?;
                let j1 = study(good, good_points, n)?;
                let reference = j0.reference();
                let good_label = if good_points == PointSet::Jittered {
                    SeriesId::SolidAngleJittered
                } else {
                    SeriesId::Estimator(good)
                };
                (
                    vec![s(SeriesId::Estimator(bad), true), s(good_label, false)],
                    vec![
                        Part::Converge { series: 0, job: j0 },
                        Part::Converge { series: 1, job: j1 },
                    ],
                    reference,
                )
            }
            Case::Grazing => {
                let xs = lin_xs(-0.7, 0.7, 57);
                (
                    vec![
                        s(SeriesId::LambertUnclipped, true),
                        s(SeriesId::Clipped, false),
                    ],
                    vec![
                        Part::Points {
                            series: 0,
                            xs: xs.clone(),
                            next: 0,
                            cost: unit(),
                            f: Box::new(|c| grazing_irradiance(c).map(|v| v.0)),
                        },
                        Part::Points {
                            series: 1,
                            xs,
                            next: 0,
                            cost: unit(),
                            f: Box::new(|c| grazing_irradiance(c).map(|v| v.1)),
                        },
                    ],
                    grazing_irradiance(0.0)?.1,
                )
            }
            Case::SmallPatch => {
                let xs = log_xs(-1.0, 1.5, 51);
                let pf = |pick: fn(&patch::SmallPatch) -> f64| -> PointFn {
                    Box::new(move |r| patch::square_patch(1.0, r, 0.0).map(|p| pick(&p)))
                };
                (
                    vec![
                        s(SeriesId::SmallPatchForm, true),
                        s(SeriesId::ExactOmega, false),
                        s(SeriesId::SmallPatchError, true),
                    ],
                    vec![
                        Part::Points {
                            series: 0,
                            xs: xs.clone(),
                            next: 0,
                            cost: unit(),
                            f: pf(|p| p.approx),
                        },
                        Part::Points {
                            series: 1,
                            xs: xs.clone(),
                            next: 0,
                            cost: unit(),
                            f: pf(|p| p.exact),
                        },
                        Part::Points {
                            series: 2,
                            xs,
                            next: 0,
                            cost: unit(),
                            f: pf(|p| p.rel_error.abs()),
                        },
                    ],
                    patch::square_patch(1.0, 1.0, 0.0)?.exact,
                )
            }
            Case::F32Distance => {
                let xs = log_xs(0.0, 8.0, 81);
                let pf =
                    |k: usize| -> PointFn { Box::new(move |d| f32_disk_errors(d).map(|e| e[k])) };
                let part = |series: usize| Part::Points {
                    series,
                    xs: xs.clone(),
                    next: 0,
                    cost: unit(),
                    f: pf(series),
                };
                (
                    vec![
                        s(SeriesId::TextbookF32, true),
                        s(SeriesId::TextbookF64, true),
                        s(SeriesId::StableF32, false),
                    ],
                    vec![part(0), part(1), part(2)],
                    0.0,
                )
            }
            Case::SmallRectangleFallback => {
                let xs: Vec<u64> = (4..=12).map(|k| 1u64 << k).collect();
                let j1 = study(EstimatorKind::SolidAngle, PointSet::Random, 1 << 12)?;
                let reference = j1.reference();
                (
                    vec![
                        s(SeriesId::PbrtFallback, true),
                        s(SeriesId::Estimator(EstimatorKind::SolidAngle), false),
                    ],
                    vec![
                        Part::Fallback {
                            series: 0,
                            scene: Box::new(scene.clone().ok_or_else(|| {
                                steradian::Error::not_applicable(case.name(), "no scene")
                            })?),
                            levels: xs,
                            level: 0,
                            run: 0,
                            sq: 0.0,
                        },
                        Part::Converge { series: 1, job: j1 },
                    ],
                    reference,
                )
            }
        };
        let omega = match &scene {
            Some(scene) => match scene.emitters().first() {
                Some(e) => Some(solid_angle::of_shape(scene.receiver().point(), e.shape())?),
                None => None,
            },
            None => None,
        };
        Ok(Self {
            case,
            reference,
            omega,
            series,
            parts,
            current: 0,
        })
    }

    /// The case.
    #[must_use]
    pub fn case(&self) -> Case {
        self.case
    }

    /// The reference value of the case (W m⁻² for irradiance cases, sr for the small
    /// patch at r = 1, 0 for the f32 case whose curves are relative errors).
    #[must_use]
    pub fn reference(&self) -> f64 {
        self.reference
    }

    /// The solid angle Ω (sr) of the case's light seen from the receiver
    /// ([`solid_angle::of_shape`]); `None` for cases without a light.
    #[must_use]
    pub fn solid_angle(&self) -> Option<f64> {
        self.omega
    }

    /// The chance Ω/2π that one uniform hemisphere direction hits the light (for a light
    /// wholly above the horizon); `None` for cases without a light.
    #[must_use]
    pub fn hemisphere_hit_probability(&self) -> Option<f64> {
        self.omega.map(|o| o / TAU)
    }

    /// The curves so far.
    #[must_use]
    pub fn series(&self) -> &[Series] {
        &self.series
    }

    /// True when every curve is complete.
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.current >= self.parts.len()
    }

    /// Fraction of the work done, in [0, 1].
    #[must_use]
    pub fn progress(&self) -> f64 {
        if self.is_done() {
            return 1.0;
        }
        let mut done = 0.0;
        let mut total = 0.0;
        for (k, p) in self.parts.iter().enumerate() {
            let f = match p {
                Part::Converge { job, .. } => job.progress(),
                Part::Points { xs, next, .. } => *next as f64 / xs.len().max(1) as f64,
                Part::Fallback {
                    levels, level, run, ..
                } => {
                    let r = f64::from(RUNS);
                    (*level as f64 * r + f64::from(*run)) / (levels.len().max(1) as f64 * r)
                }
            };
            total += 1.0;
            done += if k < self.current { 1.0 } else { f };
        }
        (done / total).clamp(0.0, 1.0)
    }

    /// Does about `budget` units of work (samples, nodes or curve points; at least one
    /// piece) and appends the finished points to the curves.
    ///
    /// # Errors
    /// The first error of a study or of a curve point; the job then stops.
    pub fn step(&mut self, budget: u64) -> Result<()> {
        let mut left = budget.max(1);
        while left > 0 && !self.is_done() {
            match &mut self.parts[self.current] {
                Part::Converge { series, job } => {
                    let rows = job.step(left)?;
                    for r in rows {
                        self.series[*series]
                            .points
                            .push([r.samples as f64, r.rel_rmse]);
                    }
                    left = 0;
                    if job.is_done() {
                        self.current += 1;
                    }
                }
                Part::Points {
                    series,
                    xs,
                    next,
                    cost,
                    f,
                } => {
                    let x = xs[*next];
                    let y = f(x)?;
                    self.series[*series].points.push([x, y]);
                    left = left.saturating_sub(cost(x));
                    *next += 1;
                    if *next == xs.len() {
                        self.current += 1;
                    }
                }
                Part::Fallback {
                    series,
                    scene,
                    levels,
                    level,
                    run,
                    sq,
                } => {
                    let n = levels[*level];
                    let (e, exact) =
                        fallback_run_error(scene, n, SEED.wrapping_add(u64::from(*run)))?;
                    *sq += e * e;
                    *run += 1;
                    left = left.saturating_sub(n);
                    if *run == RUNS {
                        let y = (*sq / f64::from(RUNS)).sqrt() / exact;
                        self.series[*series].points.push([n as f64, y]);
                        *sq = 0.0;
                        *run = 0;
                        *level += 1;
                        if *level == levels.len() {
                            self.current += 1;
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

impl std::fmt::Debug for CaseJob {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CaseJob")
            .field("case", &self.case)
            .field("progress", &self.progress())
            .finish_non_exhaustive()
    }
}
