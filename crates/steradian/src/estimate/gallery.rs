//! The numbers of two lessons: the (θ, φ) grid of E = π L₀ (the midpoint rule with and
//! without the sinθ Jacobian, per cell and in total, with their closed forms) and the
//! "where methods fail" gallery, each case a set of curves computed by a resumable job.
//!
//! Every curve point is computed here from the core's own functions (solid angles,
//! irradiance formulas, estimators, convergence studies); the app only draws them.
use crate::math::Portable as _;

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use glam::DVec3;

use super::estimators::EstimatorKind;
use super::failure::area_points_with_solid_angle_pdf;
use super::quadrature;
use super::runs::ConvergeJob;
use super::study::{Spec, converge_job};
use crate::error::{Error, Result};
use crate::geometry::{Receiver, Rectangle, Shape};
use crate::naive;
use crate::patch;
use crate::radiometry::{self, Emitter, Sky, SkyModel};
use crate::sampling::points::PointSet;
use crate::sampling::warps;
use crate::scene::Scene;
use crate::solid_angle;

// ---------------------------------------------------------------------------------------
// Lesson 7: the (θ, φ) grid.
// ---------------------------------------------------------------------------------------

/// The uniform sky's irradiance cut into an n_θ × n_φ grid of cells over
/// θ ∈ [0, π/2], φ ∈ [0, 2π]: the midpoint rule.
#[derive(Debug, Clone, PartialEq)]
pub struct ThetaPhiGrid {
    /// Cells in θ.
    pub n_theta: usize,
    /// Cells in φ.
    pub n_phi: usize,
    /// Per-cell contributions (W m⁻²), row-major: cell (i, j) at `i * n_phi + j`, i the
    /// θ index from the pole, j the φ index. With the Jacobian: L₀ cosθᵢ sinθᵢ Δθ Δφ;
    /// without it: L₀ cosθᵢ Δθ Δφ.
    pub cells: Vec<f64>,
    /// The sum of the cells (W m⁻²).
    pub sum: f64,
    /// The exact irradiance π L₀ (W m⁻²).
    pub exact: f64,
    /// sum − exact (W m⁻²).
    pub error: f64,
}

fn check_grid(n_theta: usize, n_phi: usize, l0: f64) -> Result<()> {
    if n_theta == 0 || n_theta > 4096 {
        return Err(Error::invalid("n_theta", "must be in 1..=4096"));
    }
    if n_phi == 0 || n_phi > 8192 {
        return Err(Error::invalid("n_phi", "must be in 1..=8192"));
    }
    if !l0.is_finite() || l0 < 0.0 {
        return Err(Error::invalid("L0", "must be finite and >= 0"));
    }
    Ok(())
}

/// The midpoint rule for E = ∫₀^{2π} ∫₀^{π/2} L₀ cosθ sinθ dθ dφ on an n_θ × n_φ grid
/// (cell centres θᵢ = (i + ½)Δθ, Δθ = π/(2n_θ), Δφ = 2π/n_φ), each cell given
/// separately. `jacobian = true` weights each cell by dω = sinθ dθ dφ (the patch with
/// sides h = dθ and w = sinθ dφ); `false` forgets sinθ (the `theta-phi-naive` mistake).
/// L₀ in W m⁻² sr⁻¹, the result in W m⁻².
///
/// ```
/// use steradian::estimate::gallery::theta_phi_cells;
/// // 8 × 16 cells: the sum is above π by ≈ πΔθ²/6 = 0.0202 (Δθ = π/16).
/// let g = theta_phi_cells(8, 16, 1.0, true).unwrap();
/// assert!((g.error - 0.0202).abs() < 1e-3);
/// ```
///
/// # Errors
/// `n_theta: must be in 1..=4096`, `n_phi: must be in 1..=8192`,
/// `L0: must be finite and >= 0`.
pub fn theta_phi_cells(
    n_theta: usize,
    n_phi: usize,
    l0: f64,
    jacobian: bool,
) -> Result<ThetaPhiGrid> {
    check_grid(n_theta, n_phi, l0)?;
    let dt = FRAC_PI_2 / n_theta as f64;
    let dp = TAU / n_phi as f64;
    let mut cells = Vec::with_capacity(n_theta * n_phi);
    let mut sum = 0.0;
    for i in 0..n_theta {
        let (s, c) = ((i as f64 + 0.5) * dt).sin_cos_p();
        let v = l0 * c * if jacobian { s } else { 1.0 } * dt * dp;
        for _ in 0..n_phi {
            cells.push(v);
            sum += v;
        }
    }
    let exact = PI * l0;
    Ok(ThetaPhiGrid {
        n_theta,
        n_phi,
        cells,
        sum,
        exact,
        error: sum - exact,
    })
}

/// The closed form of [`theta_phi_cells`]`(n_θ, ·, L₀, true).sum`: with Δθ = π/(2n_θ),
/// Σᵢ sin((2i+1)Δθ) = sin²(n_θΔθ)/sinΔθ = 1/sinΔθ, so the midpoint sum is
/// π L₀ · Δθ / sinΔθ (independent of n_φ), above π L₀ by ≈ π L₀ Δθ²/6. W m⁻².
///
/// # Errors
/// As [`theta_phi_cells`].
pub fn theta_phi_midpoint_closed_form(n_theta: usize, l0: f64) -> Result<f64> {
    check_grid(n_theta, 1, l0)?;
    let dt = FRAC_PI_2 / n_theta as f64;
    Ok(PI * l0 * dt / dt.sin_p())
}

/// The closed form of [`theta_phi_cells`]`(n_θ, ·, L₀, false).sum`: Σᵢ cos((i+½)Δθ)
/// = sin(n_θΔθ)/(2 sin(Δθ/2)) = 1/(2 sin(Δθ/2)), so the sum without sinθ is
/// π L₀ · Δθ / sin(Δθ/2). W m⁻².
///
/// # Errors
/// As [`theta_phi_cells`].
pub fn theta_phi_naive_closed_form(n_theta: usize, l0: f64) -> Result<f64> {
    check_grid(n_theta, 1, l0)?;
    let dt = FRAC_PI_2 / n_theta as f64;
    Ok(PI * l0 * dt / (0.5 * dt).sin_p())
}

/// What the sum without sinθ converges to as the grid refines:
/// 2π L₀ ∫₀^{π/2} cosθ dθ = 2π L₀ (W m⁻²), twice the true E = π L₀.
#[must_use]
pub fn theta_phi_naive_limit(l0: f64) -> f64 {
    TAU * l0
}

/// One refinement level of the (θ, φ) grid: the |error| of three rules against π L₀.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThetaPhiLevel {
    /// Cells in θ (n_φ = 2 n_θ).
    pub n_theta: usize,
    /// Cells in all, n_θ · n_φ.
    pub cells: usize,
    /// The midpoint sum with sinθ (W m⁻²); tends to π L₀.
    pub midpoint_sum: f64,
    /// The sum without sinθ (W m⁻²); tends to 2π L₀.
    pub naive_sum: f64,
    /// |midpoint sum with sinθ − π L₀| (W m⁻²).
    pub midpoint: f64,
    /// |sum without sinθ − π L₀| (W m⁻²); tends to π L₀.
    pub naive: f64,
    /// |Gauss–Legendre in θ × trapezoid in φ − π L₀| (W m⁻²); falls to rounding.
    pub gauss: f64,
}

/// The |error| of the midpoint rule with sinθ, without it, and of Gauss–Legendre, for
/// n_θ = 1, 2, 4, … up to `max_n_theta` (n_φ = 2 n_θ), uniform sky L₀.
///
/// # Errors
/// As [`theta_phi_cells`] for `max_n_theta` and `l0`.
pub fn theta_phi_convergence(l0: f64, max_n_theta: usize) -> Result<Vec<ThetaPhiLevel>> {
    check_grid(max_n_theta, 2 * max_n_theta, l0)?;
    let exact = PI * l0;
    let mut out = Vec::new();
    let mut n = 1;
    while n <= max_n_theta {
        let mid = theta_phi_cells(n, 2 * n, l0, true)?.sum;
        let naive = theta_phi_cells(n, 2 * n, l0, false)?.sum;
        let gauss = quadrature::gauss(n, 2 * n, |_, _, _| l0);
        out.push(ThetaPhiLevel {
            n_theta: n,
            cells: 2 * n * n,
            midpoint_sum: mid,
            naive_sum: naive,
            midpoint: (mid - exact).abs(),
            naive: (naive - exact).abs(),
            gauss: (gauss - exact).abs(),
        });
        n *= 2;
    }
    Ok(out)
}

// ---------------------------------------------------------------------------------------
// Lesson 10: where methods fail.
// ---------------------------------------------------------------------------------------

/// The cases of the gallery, in lecture order (a)–(h).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Case {
    /// (a) A 10 × 10 light 1e−3 above the receiver: area sampling against solid-angle
    /// sampling, relative RMSE against N.
    CloseLight,
    /// (b) A 0.01 × 0.01 light 10 away (Ω ≈ 1e−6 sr): uniform hemisphere sampling against
    /// solid-angle sampling, relative RMSE against N.
    TinyFarLight,
    /// (c) A vertical 1 × 1 light at x = 1 moved down through the horizon: Lambert's
    /// formula unclipped against the core's clipped value, E against the centre height.
    Grazing,
    /// (d) Uniform sky: uniform (θ, φ) with sinθ forgotten against the same with it,
    /// relative RMSE against N.
    Pole,
    /// (e) A unit square face-on: dA cosθ/r² against the exact solid angle, ω (sr) and
    /// the approximation's |relative error| against r.
    SmallPatch,
    /// (f) The on-axis disk far away: the textbook 2π(1 − d/√(d²+R²)) in f32 and f64
    /// against the stable form in f32, relative error against d/R.
    F32Distance,
    /// (g) The thin edge-on strip (Ω = 5.9e−4 sr): pbrt-v4's small-rectangle fallback
    /// against solid-angle sampling, relative RMSE against N.
    SmallRectangleFallback,
    /// (h) The unit square light: midpoint quadrature in (θ, φ) across the light's edge
    /// against jittered solid-angle sampling, relative error against N.
    MidpointEdge,
}

impl Case {
    /// Every case, (a)–(h).
    pub const ALL: [Self; 8] = [
        Self::CloseLight,
        Self::TinyFarLight,
        Self::Grazing,
        Self::Pole,
        Self::SmallPatch,
        Self::F32Distance,
        Self::SmallRectangleFallback,
        Self::MidpointEdge,
    ];

    /// A stable name (`close-light`, …).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::CloseLight => "close-light",
            Self::TinyFarLight => "tiny-far-light",
            Self::Grazing => "grazing",
            Self::Pole => "pole",
            Self::SmallPatch => "small-patch",
            Self::F32Distance => "f32-distance",
            Self::SmallRectangleFallback => "small-rectangle-fallback",
            Self::MidpointEdge => "midpoint-edge",
        }
    }

    /// Whether the case's axes are logarithmic (x, y).
    #[must_use]
    pub fn log_axes(self) -> (bool, bool) {
        match self {
            Self::Grazing => (false, false),
            _ => (true, true),
        }
    }
}

/// One curve of a case.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The method's name (estimator name or formula).
    pub label: &'static str,
    /// True for the method that fails, false for the one that does not.
    pub fails: bool,
    /// (x, y) points, in the order computed; values ≤ 0 are kept as they are (the app
    /// leaves them out of a logarithmic plot).
    pub points: Vec<[f64; 2]>,
}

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

/// Runs per N of the Monte Carlo convergence studies of the gallery.
pub const GALLERY_RUNS: u32 = 8;

/// The seed of the gallery's studies.
pub const GALLERY_SEED: u64 = 2026;

fn rect_scene(corner: DVec3, edges: [DVec3; 2]) -> Result<Scene> {
    let receiver = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    let rect = Rectangle::new(corner, edges)?;
    Scene::new(
        receiver,
        None,
        vec![Emitter::new(Shape::Rectangle(rect), 1.0, true)?],
    )
}

/// The scene of a case with a scene: receiver at the origin, normal +Z, L = 1.
///
/// # Errors
/// [`Error::NotApplicable`] for the analytic cases (grazing, small patch, f32).
pub fn case_scene(case: Case) -> Result<Scene> {
    match case {
        Case::CloseLight => rect_scene(
            DVec3::new(-5.0, -5.0, 1e-3),
            [DVec3::new(10.0, 0.0, 0.0), DVec3::new(0.0, 10.0, 0.0)],
        ),
        Case::TinyFarLight => rect_scene(
            DVec3::new(-0.005, -0.005, 10.0),
            [DVec3::new(0.01, 0.0, 0.0), DVec3::new(0.0, 0.01, 0.0)],
        ),
        Case::SmallRectangleFallback => rect_scene(
            DVec3::new(0.2, -0.0005, 0.05),
            [DVec3::new(2.0, 0.0, 0.0), DVec3::new(0.0, 0.001, 0.0)],
        ),
        Case::MidpointEdge => Ok(Scene::unit_square()),
        Case::Pole => Scene::new(
            Receiver::new(DVec3::ZERO, DVec3::Z)?,
            Some(Sky::new(SkyModel::Uniform, 1.0)?),
            Vec::new(),
        ),
        Case::Grazing | Case::SmallPatch | Case::F32Distance => Err(Error::not_applicable(
            case.name(),
            "an analytic case has no scene",
        )),
    }
}

/// The vertical 1 × 1 square at x = 1, y ∈ [−½, ½], z ∈ [c − ½, c + ½].
fn grazing_vertices(c: f64) -> [DVec3; 4] {
    [
        DVec3::new(1.0, -0.5, c - 0.5),
        DVec3::new(1.0, 0.5, c - 0.5),
        DVec3::new(1.0, 0.5, c + 0.5),
        DVec3::new(1.0, -0.5, c + 0.5),
    ]
}

/// Case (c): the irradiance at the origin (normal +Z) from the vertical L = 1 square at
/// x = 1 centred at height `c`, by Lambert's formula **without** clipping at the horizon
/// ([`naive::polygon_irradiance_lambert`], f64) and by the core's clipped
/// [`radiometry::polygon_irradiance`]: (unclipped, clipped), W m⁻².
///
/// # Errors
/// The errors of [`radiometry::polygon_irradiance`].
pub fn grazing_irradiance(c: f64) -> Result<(f64, f64)> {
    let v = grazing_vertices(c);
    let r = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    let clipped = radiometry::polygon_irradiance(&r, &v, 1.0, true)?;
    let arr: Vec<[f64; 3]> = v.iter().map(DVec3::to_array).collect();
    let unclipped = naive::polygon_irradiance_lambert([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], &arr, 1.0);
    Ok((unclipped, clipped))
}

/// Case (f): the on-axis disk of radius 1 seen from distance `d`: relative errors of
/// the textbook form in f32 and in f64 and of the stable form in f32
/// ([`naive::disk_on_axis`], [`naive::disk_on_axis_stable`]) against the core's f64
/// [`solid_angle::disk`]. A relative error that is exactly 0 is reported as 1e−17 so
/// that a logarithmic plot can show it.
///
/// # Errors
/// The errors of [`solid_angle::disk`] (d must be > 0).
pub fn f32_disk_errors(d: f64) -> Result<[f64; 3]> {
    let disk = crate::geometry::Disk::new(DVec3::new(0.0, 0.0, d), DVec3::Z, 1.0)?;
    let exact = solid_angle::disk(DVec3::ZERO, &disk)?;
    let rel = |v: f64| ((v - exact) / exact).abs().max(1e-17);
    #[allow(clippy::cast_possible_truncation)]
    let d32 = d as f32;
    Ok([
        rel(f64::from(naive::disk_on_axis::<f32>(d32, 1.0))),
        rel(naive::disk_on_axis::<f64>(d, 1.0)),
        rel(f64::from(naive::disk_on_axis_stable::<f32>(d32, 1.0))),
    ])
}

/// Case (g): one run of pbrt-v4's small-rectangle fallback
/// ([`area_points_with_solid_angle_pdf`]) with `n` samples of seed
/// [`GALLERY_SEED`] + `run` on the thin strip of [`case_scene`]`(SmallRectangleFallback)`:
/// (estimate − exact, exact), W m⁻².
///
/// # Errors
/// The errors of [`area_points_with_solid_angle_pdf`].
pub fn fallback_run_error(n: u64, run: u32) -> Result<(f64, f64)> {
    let scene = case_scene(Case::SmallRectangleFallback)?;
    let Some(Shape::Rectangle(rect)) = scene.emitters().first().map(Emitter::shape) else {
        return Err(Error::not_applicable("case", "no rectangle"));
    };
    let exact = scene.evaluate()?.irradiance;
    let w = area_points_with_solid_angle_pdf(
        scene.receiver(),
        rect,
        1.0,
        n,
        GALLERY_SEED.wrapping_add(u64::from(run)),
    )?;
    Ok((w.mean() - exact, exact))
}

/// Case (g): the relative RMSE over [`GALLERY_RUNS`] runs ([`fallback_run_error`]) of
/// pbrt-v4's small-rectangle fallback with `n` samples; it tends to the bias, ≈ 0.64.
///
/// # Errors
/// The errors of [`area_points_with_solid_angle_pdf`].
pub fn fallback_rel_rmse(n: u64) -> Result<f64> {
    let mut sq = 0.0;
    let mut exact = 0.0;
    for run in 0..GALLERY_RUNS {
        let (e, x) = fallback_run_error(n, run)?;
        sq += e * e;
        exact = x;
    }
    Ok((sq / f64::from(GALLERY_RUNS)).sqrt() / exact)
}

/// Case (d), the picture: `n` directions of uniform (θ, φ) sampling
/// ([`warps::sample_theta_phi`]) and `n` of uniform hemisphere sampling
/// ([`warps::sample_uniform_hemisphere`]) from the same random points of `seed`, each as
/// its top view (x, y) = (sinθ cosφ, sinθ sinφ) on the unit disk. Uniform θ puts a third
/// of the points within 30° of the pole, whose cap is only 1 − cos 30° = 13.4 % of the
/// hemisphere's solid angle.
///
/// # Errors
/// `n: must be > 0` (and the point set's own limits).
pub fn pole_points(n: u64, seed: u64) -> Result<[Vec<[f64; 2]>; 2]> {
    let points = PointSet::Random.generator(seed, 0, 0, n)?;
    let mut tp = Vec::with_capacity(usize::try_from(n).unwrap_or(0));
    let mut uh = Vec::with_capacity(tp.capacity());
    for u in points.iter_from(0) {
        let a = warps::sample_theta_phi(u).dir;
        let b = warps::sample_uniform_hemisphere(u).dir;
        tp.push([a.x, a.y]);
        uh.push([b.x, b.y]);
    }
    Ok([tp, uh])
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
        let study = |kind: EstimatorKind, points: PointSet, samples: u64| -> Result<ConvergeJob> {
            converge_job(
                &case_scene(case)?,
                &Spec {
                    estimator: kind,
                    points,
                    samples,
                    runs: GALLERY_RUNS,
                    seed: GALLERY_SEED,
                },
            )
        };
        let s = |label, fails| Series {
            label,
            fails,
            points: Vec::new(),
        };
        let unit = || Box::new(|_: f64| 1u64) as Box<dyn Fn(f64) -> u64 + Send + Sync>;
        let (series, parts, reference) = match case {
            Case::CloseLight | Case::TinyFarLight | Case::Pole | Case::MidpointEdge => {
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
                    "solid-angle, jittered"
                } else {
                    good.name()
                };
                (
                    vec![s(bad.name(), true), s(good_label, false)],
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
                        s("Lambert, unclipped", true),
                        s("clipped at the horizon", false),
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
                        s("dA cosθ / r²", true),
                        s("exact ω", false),
                        s("|relative error| of dA cosθ / r²", true),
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
                        s("2π(1 − d/√(d²+R²)), f32", true),
                        s("2π(1 − d/√(d²+R²)), f64", true),
                        s("2πR²/(s(s+d)), f32", false),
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
                        s("pbrt-v4 fallback: area points, pdf 1/Ω", true),
                        s(EstimatorKind::SolidAngle.name(), false),
                    ],
                    vec![
                        Part::Fallback {
                            series: 0,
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
        let omega = match case_scene(case) {
            Ok(scene) => match scene.emitters().first() {
                Some(e) => Some(solid_angle::of_shape(scene.receiver().point(), e.shape())?),
                None => None,
            },
            Err(_) => None,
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
                    let r = f64::from(GALLERY_RUNS);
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
                    levels,
                    level,
                    run,
                    sq,
                } => {
                    let n = levels[*level];
                    let (e, exact) = fallback_run_error(n, *run)?;
                    *sq += e * e;
                    *run += 1;
                    left = left.saturating_sub(n);
                    if *run == GALLERY_RUNS {
                        let y = (*sq / f64::from(GALLERY_RUNS)).sqrt() / exact;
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
