//! The named estimators of E = ∫Ω L cosθ dω, each built for a scene.
//!
//! Hemisphere estimators sample directions over the receiver's hemisphere and evaluate
//! the whole scene's radiance in each; light estimators sample each emitter once per
//! sample (and the sky by cosine sampling) and add the contributions; quadrature rules
//! are deterministic product rules in (θ, φ). Every estimator of this module except
//! `theta-phi-naive` is unbiased (or, for quadrature, consistent).
use crate::math::Portable as _;

use super::prepared::PreparedScene;
use super::quadrature;
use super::runs::{SampleEstimator, Work};
use crate::error::{Error, Result};
use crate::geometry::Polygon;
use crate::geometry::{Receiver, Shape};
use crate::radiometry::Emitter;
use crate::sampling::area::{AreaSample, PlanarAreaSampler, PolygonAreaSampler, SphereCapSampler};
use crate::sampling::polygon::{ProjectedPolygon, SolidAnglePolygon};
use crate::sampling::spherical_rectangle::SphericalRectangle;
use crate::sampling::spherical_triangle::SphericalTriangle;
use crate::sampling::warps::{self, Cone};
use crate::sampling::{DirectionSample, Frame};
use crate::scene::Scene;
use glam::DVec3;
use std::f64::consts::PI;

/// The estimators, by their CLI names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EstimatorKind {
    /// `uniform-hemisphere`: uniform directions, pdf 1/2π, every ray tested against the scene.
    UniformHemisphere,
    /// `cosine-hemisphere`: pdf cosθ/π, every ray tested against the scene.
    CosineHemisphere,
    /// `theta-phi`: θ, φ uniform with the sinθ Jacobian in the pdf.
    ThetaPhi,
    /// `theta-phi-naive`: θ, φ uniform with the Jacobian forgotten — biased on purpose.
    ThetaPhiNaive,
    /// `area`: uniform points on each emitter, weight L cosθᵢ cosθₒ / (R² pdf_A).
    Area,
    /// `solid-angle`: the best solid-angle sampler per emitter shape.
    SolidAngle,
    /// `spherical-triangle-arvo`: Arvo's 1995 spherical-triangle sampling.
    SphericalTriangleArvo,
    /// `projected-solid-angle`: pdf ∝ cosθ over each polygon (Peters 2021).
    ProjectedSolidAngle,
    /// `mis`: cosine + solid-angle sampling, balance heuristic.
    Mis,
    /// `quadrature-midpoint`: midpoint product rule in (θ, φ).
    QuadratureMidpoint,
    /// `quadrature-gauss`: Gauss–Legendre in θ × trapezoid in φ.
    QuadratureGauss,
}

impl EstimatorKind {
    /// Every estimator, in the order the CLI lists them.
    pub const ALL: [Self; 11] = [
        Self::UniformHemisphere,
        Self::CosineHemisphere,
        Self::ThetaPhi,
        Self::ThetaPhiNaive,
        Self::Area,
        Self::SolidAngle,
        Self::SphericalTriangleArvo,
        Self::ProjectedSolidAngle,
        Self::Mis,
        Self::QuadratureMidpoint,
        Self::QuadratureGauss,
    ];

    /// The CLI name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::UniformHemisphere => "uniform-hemisphere",
            Self::CosineHemisphere => "cosine-hemisphere",
            Self::ThetaPhi => "theta-phi",
            Self::ThetaPhiNaive => "theta-phi-naive",
            Self::Area => "area",
            Self::SolidAngle => "solid-angle",
            Self::SphericalTriangleArvo => "spherical-triangle-arvo",
            Self::ProjectedSolidAngle => "projected-solid-angle",
            Self::Mis => "mis",
            Self::QuadratureMidpoint => "quadrature-midpoint",
            Self::QuadratureGauss => "quadrature-gauss",
        }
    }

    /// One line on what the estimator does.
    #[must_use]
    pub fn description(self) -> &'static str {
        match self {
            Self::UniformHemisphere => {
                "uniform directions on the hemisphere (pdf 1/2pi), each ray tested against every emitter and the sky"
            }
            Self::CosineHemisphere => {
                "cosine-weighted directions (pdf cos/pi, concentric map), each ray tested against the scene"
            }
            Self::ThetaPhi => {
                "theta, phi uniform on [0, pi/2] x [0, 2pi] with the sin(theta) Jacobian in the pdf"
            }
            Self::ThetaPhiNaive => {
                "theta, phi uniform with the sin(theta) Jacobian forgotten: biased on purpose (the lesson's mistake)"
            }
            Self::Area => {
                "uniform points on each emitter's area, weight L cos_i cos_o / (R^2 pdf_A); sky by cosine sampling"
            }
            Self::SolidAngle => {
                "uniform directions in each emitter's solid angle (spherical triangle/rectangle/polygon, cone); sky by cosine"
            }
            Self::SphericalTriangleArvo => {
                "Arvo 1995 spherical-triangle sampling (polygons fanned into triangles by solid angle); sky by cosine"
            }
            Self::ProjectedSolidAngle => {
                "directions with pdf proportional to cos(theta) over each polygon (Peters 2021): near zero variance"
            }
            Self::Mis => {
                "one cosine and one solid-angle sample per emitter, combined by the balance heuristic"
            }
            Self::QuadratureMidpoint => {
                "midpoint product rule in (theta, phi); N = number of nodes"
            }
            Self::QuadratureGauss => {
                "Gauss-Legendre in theta x trapezoid in phi; N = number of nodes"
            }
        }
    }

    /// The estimator named `name`.
    ///
    /// # Errors
    /// `--estimator: unknown estimator "x" (expected one of …)`.
    pub fn from_name(name: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|k| k.name()).collect();
                Error::invalid(
                    "--estimator",
                    format!(
                        "unknown estimator \"{name}\" (expected one of {})",
                        names.join(", ")
                    ),
                )
            })
    }

    /// True for the deterministic quadrature rules (no point sets, no runs).
    #[must_use]
    pub fn is_quadrature(self) -> bool {
        matches!(self, Self::QuadratureMidpoint | Self::QuadratureGauss)
    }

    /// The smallest meaningful N (quadrature rules need a 1 × 2 grid).
    #[must_use]
    pub fn min_samples(self) -> u64 {
        if self.is_quadrature() { 2 } else { 1 }
    }
}

// ---------------------------------------------------------------- hemisphere ----

#[derive(Clone, Copy)]
enum Warp {
    Uniform,
    Cosine,
    ThetaPhi,
    ThetaPhiNaive,
}

struct Hemisphere {
    scene: PreparedScene,
    frame: Frame,
    warp: Warp,
}

impl SampleEstimator for Hemisphere {
    fn dims(&self) -> usize {
        1
    }
    fn sample(&self, u: &[[f64; 2]]) -> Option<f64> {
        let s: DirectionSample = match self.warp {
            Warp::Uniform => warps::sample_uniform_hemisphere(u[0]),
            Warp::Cosine => warps::sample_cosine_hemisphere(u[0]),
            Warp::ThetaPhi => warps::sample_theta_phi(u[0]),
            Warp::ThetaPhiNaive => warps::sample_theta_phi_naive(u[0]),
        };
        if s.pdf == 0.0 {
            return None;
        }
        let cos = s.dir.z;
        if cos <= 0.0 || s.pdf.is_infinite() {
            return Some(0.0);
        }
        let l = self.scene.radiance(self.frame.to_world(s.dir));
        Some(l * cos / s.pdf)
    }
}

// ---------------------------------------------------------------- light sampling ----

/// How one emitter is sampled by a light estimator.
enum LightSampler {
    /// A point on the area, with its area pdf.
    Area(AreaSampler),
    /// A direction with a solid-angle pdf; `hit` tells whether the direction reaches the
    /// emitter (a bounding cone needs the test, exact samplers always hit).
    Direction {
        sampler: DirectionSampler,
        test_hit: bool,
    },
    /// Nothing of the emitter is above the receiver's horizon.
    Nothing,
}

enum AreaSampler {
    Planar(PlanarAreaSampler),
    Polygon(PolygonAreaSampler),
    SphereCap(SphereCapSampler),
}

impl AreaSampler {
    fn sample(&self, u: [f64; 2]) -> AreaSample {
        match self {
            Self::Planar(s) => s.sample(u),
            Self::Polygon(p) => p.sample(u),
            Self::SphereCap(s) => s.sample(u),
        }
    }
}

/// A cone of directions about a world axis, sampled uniformly.
struct ConeSampler {
    cone: Cone,
    frame: Frame,
}

enum DirectionSampler {
    Cone(ConeSampler),
    Rectangle(SphericalRectangle),
    Triangle(SphericalTriangle),
    Polygon {
        sampler: SolidAnglePolygon,
        arvo: bool,
    },
    Projected(ProjectedPolygon),
}

impl DirectionSampler {
    fn sample(&self, u: [f64; 2]) -> DirectionSample {
        match self {
            Self::Cone(c) => {
                let s = c.cone.sample(u);
                DirectionSample {
                    dir: c.frame.to_world(s.dir),
                    pdf: s.pdf,
                }
            }
            Self::Rectangle(r) => r.sample(u),
            Self::Triangle(t) => t.sample(u),
            Self::Polygon { sampler, arvo } => {
                if *arvo {
                    sampler.sample_arvo(u)
                } else {
                    sampler.sample(u)
                }
            }
            Self::Projected(p) => p.sample(u),
        }
    }

    /// The solid-angle pdf of world direction `w`.
    fn pdf(&self, w: DVec3) -> f64 {
        match self {
            Self::Cone(c) => c.cone.pdf(c.frame.to_local(w)),
            Self::Rectangle(r) => r.pdf(w),
            Self::Triangle(t) => t.pdf(w),
            Self::Polygon { sampler, .. } => sampler.pdf(w),
            Self::Projected(p) => p.pdf(w),
        }
    }
}

/// One emitter with its sampler, prepared for the receiver.
struct SampledEmitter {
    emitter: super::prepared::PreparedEmitter,
    sampler: LightSampler,
}

/// The bounding cone of a disk or sphere seen from `p`: centre c, radius R; when P is
/// inside the bounding sphere of a disk, the half space on the disk's side.
fn bounding_cone(
    p: DVec3,
    center: DVec3,
    radius: f64,
    plane_normal: Option<DVec3>,
) -> Result<ConeSampler> {
    let c = center - p;
    let d = c.length();
    if d > radius * (1.0 + 1e-9) {
        let cone = Cone::from_sphere(d, radius)?;
        return Ok(ConeSampler {
            cone,
            frame: Frame::from_unit_normal(c / d),
        });
    }
    match plane_normal {
        Some(n) => {
            let h = c.dot(n);
            let axis = if h >= 0.0 { n } else { -n };
            Ok(ConeSampler {
                cone: Cone::new(std::f64::consts::FRAC_PI_2)?,
                frame: Frame::from_unit_normal(axis),
            })
        }
        None => Err(Error::invalid("point", "inside the sphere")),
    }
}

/// The polygon of a polygonal shape (triangle, rectangle, polygon).
fn as_polygon(shape: &Shape) -> Result<Polygon> {
    match shape {
        Shape::Polygon(q) => Ok(q.clone()),
        other => Polygon::new(other.polygon_vertices().unwrap_or_default()),
    }
}

/// Projected-solid-angle sampling of a polygonal emitter; `None` when it lies wholly
/// below the receiver's horizon (it then contributes nothing).
fn projected_sampler(r: &Receiver, shape: &Shape) -> Result<Option<LightSampler>> {
    if matches!(shape, Shape::Disk(_) | Shape::Sphere(_)) {
        return Err(Error::not_applicable(
            "projected-solid-angle",
            format!("a {} is not a polygon", shape.name()),
        ));
    }
    let poly = as_polygon(shape)?;
    match ProjectedPolygon::new(r.point(), r.normal(), &poly) {
        Ok(s) => Ok(Some(LightSampler::Direction {
            sampler: DirectionSampler::Projected(s),
            test_hit: false,
        })),
        Err(Error::Invalid { field, .. }) if field == "polygon" => Ok(None),
        Err(e) => Err(e),
    }
}

fn area_sampler(p: DVec3, shape: &Shape) -> Result<AreaSampler> {
    Ok(match shape {
        Shape::Triangle(t) => AreaSampler::Planar(PlanarAreaSampler::triangle(t)),
        Shape::Rectangle(r) => AreaSampler::Planar(PlanarAreaSampler::rectangle(r)),
        Shape::Polygon(q) => AreaSampler::Polygon(PolygonAreaSampler::new(q)),
        Shape::Disk(d) => AreaSampler::Planar(PlanarAreaSampler::disk(d)),
        Shape::Sphere(s) => AreaSampler::SphereCap(SphereCapSampler::new(p, s)?),
    })
}

fn solid_angle_sampler(p: DVec3, shape: &Shape, arvo: bool) -> Result<LightSampler> {
    let exact = |sampler| {
        Ok(LightSampler::Direction {
            sampler,
            test_hit: false,
        })
    };
    match shape {
        Shape::Rectangle(r) if !arvo => {
            return exact(DirectionSampler::Rectangle(SphericalRectangle::new(p, r)?));
        }
        Shape::Triangle(t) if !arvo => {
            return exact(DirectionSampler::Triangle(SphericalTriangle::new(p, t)?));
        }
        Shape::Triangle(_) | Shape::Polygon(_) | Shape::Rectangle(_) => {
            let sampler = SolidAnglePolygon::new(p, &as_polygon(shape)?)?;
            return exact(DirectionSampler::Polygon { sampler, arvo });
        }
        _ if arvo => {
            return Err(Error::not_applicable(
                "spherical-triangle-arvo",
                format!("a {} is not made of triangles", shape.name()),
            ));
        }
        _ => {}
    }
    let cone = match shape {
        Shape::Sphere(s) => {
            return Ok(LightSampler::Direction {
                sampler: DirectionSampler::Cone(bounding_cone(p, s.center(), s.radius(), None)?),
                test_hit: false,
            });
        }
        Shape::Disk(d) => bounding_cone(p, d.center(), d.radius(), Some(d.normal()))?,
        other => {
            let v = other.polygon_vertices().unwrap_or_default();
            let c = v.iter().copied().sum::<DVec3>() / v.len().max(1) as f64;
            let r = v.iter().map(|x| (*x - c).length()).fold(0.0, f64::max);
            bounding_cone(p, c, r, other.normal())?
        }
    };
    Ok(LightSampler::Direction {
        sampler: DirectionSampler::Cone(cone),
        test_hit: true,
    })
}

struct LightEstimator {
    receiver: Receiver,
    frame: Frame,
    emitters: Vec<SampledEmitter>,
    scene: PreparedScene,
}

impl LightEstimator {
    fn emitter_contribution(&self, e: &SampledEmitter, u: [f64; 2]) -> Option<f64> {
        if !e.emitter.faces_p {
            return Some(0.0);
        }
        let p = self.receiver.point();
        let n = self.receiver.normal();
        let l = e.emitter.emitter.radiance();
        match &e.sampler {
            LightSampler::Area(a) => {
                let s = a.sample(u);
                if s.pdf == 0.0 {
                    return None;
                }
                // A one-sided emitter sends light along its normal only (sphere: outward).
                let one_sided = !e.emitter.emitter.two_sided()
                    || matches!(e.emitter.emitter.shape(), Shape::Sphere(_));
                if one_sided && s.normal.dot(s.point - p) >= 0.0 {
                    return Some(0.0);
                }
                // max(0, cosθᵢ) |cosθₒ| / R², rescaled where R² would overflow.
                let w = l * (s.geometry_term(p, n) / s.pdf);
                // A point within ~1e-154 of the receiver has a weight beyond f64::MAX:
                // such a sample (a set of area ~1e-308 on the light) counts as a
                // zero-pdf sample (`zero_pdf` in the statistics) instead of an infinite one.
                w.is_finite().then_some(w)
            }
            LightSampler::Direction { sampler, test_hit } => {
                let s = sampler.sample(u);
                if s.pdf == 0.0 {
                    return None;
                }
                let ci = n.dot(s.dir);
                if ci <= 0.0 || (*test_hit && !e.emitter.hits(s.dir)) {
                    return Some(0.0);
                }
                Some(l * (ci / s.pdf))
            }
            LightSampler::Nothing => Some(0.0),
        }
    }
}

impl SampleEstimator for LightEstimator {
    fn dims(&self) -> usize {
        self.emitters.len() + usize::from(self.scene.sky.is_some())
    }
    fn sample(&self, u: &[[f64; 2]]) -> Option<f64> {
        let mut sum = 0.0;
        let mut any = false;
        for (e, ui) in self.emitters.iter().zip(u) {
            if let Some(x) = self.emitter_contribution(e, *ui) {
                sum += x;
                any = true;
            }
        }
        if self.scene.sky.is_some() {
            let s = warps::sample_cosine_hemisphere(u[self.emitters.len()]);
            if s.pdf > 0.0 {
                sum += self.scene.sky_radiance(s.dir.z) * PI;
                any = true;
            }
        }
        if any || self.dims() == 0 {
            Some(sum)
        } else {
            None
        }
    }
}

// ---------------------------------------------------------------- MIS ----

struct MisEstimator {
    light: LightEstimator,
}

impl SampleEstimator for MisEstimator {
    fn dims(&self) -> usize {
        1 + self.light.emitters.len()
    }
    fn sample(&self, u: &[[f64; 2]]) -> Option<f64> {
        let n = self.light.receiver.normal();
        let mut sum = 0.0;
        // Strategy 1: one cosine sample for everything.
        let c = warps::sample_cosine_hemisphere(u[0]);
        if c.pdf > 0.0 {
            let w = self.light.frame.to_world(c.dir);
            sum += self.light.scene.sky_radiance(c.dir.z) * PI;
            for e in &self.light.emitters {
                let f = e.emitter.radiance(w) * c.dir.z;
                if f > 0.0 {
                    sum += f / (c.pdf + light_pdf(e, w));
                }
            }
        }
        // Strategy 2: one light sample per emitter.
        for (e, ui) in self.light.emitters.iter().zip(&u[1..]) {
            if let LightSampler::Direction { sampler, .. } = &e.sampler {
                let s = sampler.sample(*ui);
                let ci = n.dot(s.dir);
                if s.pdf > 0.0 && ci > 0.0 {
                    let f = e.emitter.radiance(s.dir) * ci;
                    if f > 0.0 {
                        sum += f / (ci / PI + s.pdf);
                    }
                }
            }
        }
        Some(sum)
    }
}

fn light_pdf(e: &SampledEmitter, w: DVec3) -> f64 {
    match &e.sampler {
        LightSampler::Direction { sampler, .. } => sampler.pdf(w),
        LightSampler::Area(_) | LightSampler::Nothing => 0.0,
    }
}

// ---------------------------------------------------------------- build ----

fn check_emitters(kind: EstimatorKind, emitters: &[Emitter]) -> Result<()> {
    if emitters.len() + 2 > super::runs::MAX_DIMS {
        return Err(Error::not_applicable(
            kind.name(),
            format!("at most {} emitters", super::runs::MAX_DIMS - 2),
        ));
    }
    Ok(())
}

/// Builds estimator `kind` for `scene` as a unit of [`Work`] without its point sets
/// (the caller attaches them), or the deterministic rule for quadrature.
///
/// # Errors
/// [`Error::NotApplicable`] naming the estimator and the emitter when the estimator
/// cannot handle the scene (e.g. `projected-solid-angle` with a disk).
pub fn build_sample_estimator(
    kind: EstimatorKind,
    scene: &Scene,
) -> Result<Box<dyn SampleEstimator>> {
    let prepared = PreparedScene::new(scene);
    let receiver = *scene.receiver();
    let frame = Frame::from_unit_normal(receiver.normal());
    check_emitters(kind, scene.emitters())?;
    let hemi = |warp| -> Result<Box<dyn SampleEstimator>> {
        Ok(Box::new(Hemisphere {
            scene: prepared.clone(),
            frame,
            warp,
        }))
    };
    let p = receiver.point();
    let light = |make: &dyn Fn(usize, &Emitter) -> Result<LightSampler>| -> Result<LightEstimator> {
        let emitters = prepared
            .emitters
            .iter()
            .enumerate()
            .map(|(i, pe)| {
                Ok(SampledEmitter {
                    emitter: pe.clone(),
                    sampler: make(i, &pe.emitter)?,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(LightEstimator {
            receiver,
            frame,
            emitters,
            scene: prepared.clone(),
        })
    };
    match kind {
        EstimatorKind::UniformHemisphere => hemi(Warp::Uniform),
        EstimatorKind::CosineHemisphere => hemi(Warp::Cosine),
        EstimatorKind::ThetaPhi => hemi(Warp::ThetaPhi),
        EstimatorKind::ThetaPhiNaive => hemi(Warp::ThetaPhiNaive),
        EstimatorKind::Area => Ok(Box::new(light(&|i, e| {
            area_sampler(p, e.shape())
                .map(LightSampler::Area)
                .map_err(|err| err.prefixed(&format!("emitter[{i}]")))
        })?)),
        EstimatorKind::SolidAngle => Ok(Box::new(light(&|i, e| {
            solid_angle_sampler(p, e.shape(), false)
                .map_err(|err| err.prefixed(&format!("emitter[{i}]")))
        })?)),
        EstimatorKind::SphericalTriangleArvo => Ok(Box::new(light(&|i, e| {
            solid_angle_sampler(p, e.shape(), true)
                .map_err(|err| err.prefixed(&format!("emitter[{i}]")))
        })?)),
        EstimatorKind::Mis => Ok(Box::new(MisEstimator {
            light: light(&|i, e| {
                solid_angle_sampler(p, e.shape(), false)
                    .map_err(|err| err.prefixed(&format!("emitter[{i}]")))
            })?,
        })),
        EstimatorKind::ProjectedSolidAngle => Ok(Box::new(light(&|i, e| {
            projected_sampler(&receiver, e.shape())
                .map(|s| s.unwrap_or(LightSampler::Nothing))
                .map_err(|err| err.prefixed(&format!("emitter[{i}]")))
        })?)),
        EstimatorKind::QuadratureMidpoint | EstimatorKind::QuadratureGauss => Err(
            Error::not_applicable(kind.name(), "a deterministic rule: use build_quadrature"),
        ),
    }
}

/// The deterministic rule of a quadrature estimator: N ↦ (estimate, nodes used).
///
/// # Errors
/// [`Error::NotApplicable`] for a Monte Carlo estimator.
pub fn build_quadrature(kind: EstimatorKind, scene: &Scene) -> Result<Work> {
    let prepared = PreparedScene::new(scene);
    let frame = Frame::from_unit_normal(scene.receiver().normal());
    let gauss = match kind {
        EstimatorKind::QuadratureMidpoint => false,
        EstimatorKind::QuadratureGauss => true,
        other => return Err(Error::not_applicable(other.name(), "not a quadrature rule")),
    };
    Ok(Work::Deterministic(Box::new(move |n| {
        let (nt, np) = quadrature::grid_for(n);
        let f = |c: f64, s: f64, phi: f64| {
            let (sp, cp) = phi.sin_cos_p();
            prepared.radiance(frame.to_world(DVec3::new(s * cp, s * sp, c)))
        };
        let v = if gauss {
            quadrature::gauss(nt, np, f)
        } else {
            quadrature::midpoint(nt, np, f)
        };
        (v, (nt * np) as u64)
    })))
}

// ---------------------------------------------------------------- traces ----

/// The measure a traced sample's pdf is taken with respect to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// Solid angle at the receiver point (pdf in sr⁻¹).
    SolidAngle,
    /// Area on the emitter (pdf in m⁻²).
    Area,
}

/// One sampled direction (or point on an emitter) of a Monte Carlo sample, taken apart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TracePart {
    /// The emitter this part samples (light estimators); `None` for a hemisphere
    /// estimator's direction (which sees the whole scene) or the sky's cosine sample.
    pub emitter: Option<usize>,
    /// The world unit direction from the receiver point P (toward `point` for area
    /// sampling; zero if that point is P itself).
    pub dir: DVec3,
    /// Area sampling: the sampled point on the emitter.
    pub point: Option<DVec3>,
    /// The measure of `pdf`.
    pub measure: Measure,
    /// The sampler's pdf at this sample (sr⁻¹ or m⁻², see `measure`); 0 is a valid value.
    pub pdf: f64,
    /// cosθᵢ = n·ω at the receiver (not clipped).
    pub cos_theta: f64,
    /// The geometric factor of the integrand: max(0, cosθᵢ) for a solid-angle pdf,
    /// G = max(0, cosθᵢ) |cosθₒ| / R² (m⁻²) for an area pdf.
    pub geometry: f64,
    /// The radiance reaching P along −ω from what this part samples (W m⁻² sr⁻¹; 0 on a
    /// miss, from an emitter's back, or below the horizon).
    pub radiance: f64,
    /// The first emitter (scene order) whose shape the direction meets, ignoring which
    /// side emits; for area sampling the sampled emitter itself.
    pub hit: Option<usize>,
    /// This part's contribution radiance × geometry / pdf exactly as the estimator
    /// computes it; `None` for a zero pdf.
    pub value: Option<f64>,
}

/// One Monte Carlo sample taken apart: its parts and the estimator's contribution.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleTrace {
    /// The sample's contribution f/p, the very value the estimator engine averages
    /// (`None` for a zero pdf, a counted zero contribution).
    pub contribution: Option<f64>,
    /// The directions or points the sample drew: one for a hemisphere estimator; one
    /// per emitter (those wholly below the horizon left out) and one for the sky for a
    /// light estimator.
    pub parts: Vec<TracePart>,
}

/// An estimator that can also show what each of its samples drew.
pub trait TraceEstimator: SampleEstimator {
    /// The sample of points `u` (length [`SampleEstimator::dims`]) taken apart; its
    /// `contribution` equals [`SampleEstimator::sample`] of the same `u` bit for bit.
    fn trace(&self, u: &[[f64; 2]]) -> SampleTrace;
}

impl Hemisphere {
    fn direction(&self, u: [f64; 2]) -> DirectionSample {
        match self.warp {
            Warp::Uniform => warps::sample_uniform_hemisphere(u),
            Warp::Cosine => warps::sample_cosine_hemisphere(u),
            Warp::ThetaPhi => warps::sample_theta_phi(u),
            Warp::ThetaPhiNaive => warps::sample_theta_phi_naive(u),
        }
    }
}

impl TraceEstimator for Hemisphere {
    fn trace(&self, u: &[[f64; 2]]) -> SampleTrace {
        let contribution = self.sample(u);
        let s = self.direction(u[0]);
        let w = self.frame.to_world(s.dir);
        let cos = s.dir.z;
        let radiance = if cos > 0.0 {
            self.scene.radiance(w)
        } else {
            0.0
        };
        SampleTrace {
            contribution,
            parts: vec![TracePart {
                emitter: None,
                dir: w,
                point: None,
                measure: Measure::SolidAngle,
                pdf: s.pdf,
                cos_theta: cos,
                geometry: cos.max(0.0),
                radiance,
                hit: self.scene.emitters.iter().position(|e| e.hits(w)),
                value: contribution,
            }],
        }
    }
}

impl LightEstimator {
    fn trace_emitter(&self, i: usize, e: &SampledEmitter, u: [f64; 2]) -> Option<TracePart> {
        let p = self.receiver.point();
        let n = self.receiver.normal();
        let l = e.emitter.emitter.radiance();
        let value = self.emitter_contribution(e, u);
        match &e.sampler {
            LightSampler::Area(a) => {
                let s = a.sample(u);
                let one_sided = !e.emitter.emitter.two_sided()
                    || matches!(e.emitter.emitter.shape(), Shape::Sphere(_));
                let lit = e.emitter.faces_p && !(one_sided && s.normal.dot(s.point - p) >= 0.0);
                let dir = crate::geometry::try_unit(s.point - p).unwrap_or(DVec3::ZERO);
                Some(TracePart {
                    emitter: Some(i),
                    dir,
                    point: Some(s.point),
                    measure: Measure::Area,
                    pdf: s.pdf,
                    cos_theta: n.dot(dir),
                    geometry: s.geometry_term(p, n),
                    radiance: if lit { l } else { 0.0 },
                    hit: Some(i),
                    value,
                })
            }
            LightSampler::Direction { sampler, test_hit } => {
                let s = sampler.sample(u);
                let ci = n.dot(s.dir);
                let hit = !*test_hit || e.emitter.hits(s.dir);
                Some(TracePart {
                    emitter: Some(i),
                    dir: s.dir,
                    point: None,
                    measure: Measure::SolidAngle,
                    pdf: s.pdf,
                    cos_theta: ci,
                    geometry: ci.max(0.0),
                    radiance: if e.emitter.faces_p && hit && ci > 0.0 {
                        l
                    } else {
                        0.0
                    },
                    hit: hit.then_some(i),
                    value,
                })
            }
            LightSampler::Nothing => None,
        }
    }
}

impl TraceEstimator for LightEstimator {
    fn trace(&self, u: &[[f64; 2]]) -> SampleTrace {
        let contribution = self.sample(u);
        let mut parts: Vec<TracePart> = self
            .emitters
            .iter()
            .zip(u)
            .enumerate()
            .filter_map(|(i, (e, ui))| self.trace_emitter(i, e, *ui))
            .collect();
        if self.scene.sky.is_some() {
            let s = warps::sample_cosine_hemisphere(u[self.emitters.len()]);
            let w = self.frame.to_world(s.dir);
            let radiance = self.scene.sky_radiance(s.dir.z);
            parts.push(TracePart {
                emitter: None,
                dir: w,
                point: None,
                measure: Measure::SolidAngle,
                pdf: s.pdf,
                cos_theta: s.dir.z,
                geometry: s.dir.z.max(0.0),
                radiance,
                hit: self.scene.emitters.iter().position(|e| e.hits(w)),
                value: (s.pdf > 0.0).then_some(radiance * PI),
            });
        }
        SampleTrace {
            contribution,
            parts,
        }
    }
}

/// Builds estimator `kind` for `scene` with per-sample traces: the same estimator, with
/// the same samplers and the same contributions, as [`build_sample_estimator`].
///
/// # Errors
/// As [`build_sample_estimator`]; [`Error::NotApplicable`] for `mis` and the
/// quadrature rules, which have no single sampled direction per sample to show.
pub fn build_trace_estimator(
    kind: EstimatorKind,
    scene: &Scene,
) -> Result<Box<dyn TraceEstimator>> {
    let prepared = PreparedScene::new(scene);
    let receiver = *scene.receiver();
    let frame = Frame::from_unit_normal(receiver.normal());
    check_emitters(kind, scene.emitters())?;
    let p = receiver.point();
    let hemi = |warp| -> Result<Box<dyn TraceEstimator>> {
        Ok(Box::new(Hemisphere {
            scene: prepared.clone(),
            frame,
            warp,
        }))
    };
    let light =
        |make: &dyn Fn(&Emitter) -> Result<LightSampler>| -> Result<Box<dyn TraceEstimator>> {
            let emitters = prepared
                .emitters
                .iter()
                .enumerate()
                .map(|(i, pe)| {
                    Ok(SampledEmitter {
                        emitter: pe.clone(),
                        sampler: make(&pe.emitter)
                            .map_err(|err| err.prefixed(&format!("emitter[{i}]")))?,
                    })
                })
                .collect::<Result<Vec<_>>>()?;
            Ok(Box::new(LightEstimator {
                receiver,
                frame,
                emitters,
                scene: prepared.clone(),
            }))
        };
    match kind {
        EstimatorKind::UniformHemisphere => hemi(Warp::Uniform),
        EstimatorKind::CosineHemisphere => hemi(Warp::Cosine),
        EstimatorKind::ThetaPhi => hemi(Warp::ThetaPhi),
        EstimatorKind::ThetaPhiNaive => hemi(Warp::ThetaPhiNaive),
        EstimatorKind::Area => light(&|e| area_sampler(p, e.shape()).map(LightSampler::Area)),
        EstimatorKind::SolidAngle => light(&|e| solid_angle_sampler(p, e.shape(), false)),
        EstimatorKind::SphericalTriangleArvo => light(&|e| solid_angle_sampler(p, e.shape(), true)),
        EstimatorKind::ProjectedSolidAngle => light(&|e| {
            projected_sampler(&receiver, e.shape()).map(|s| s.unwrap_or(LightSampler::Nothing))
        }),
        EstimatorKind::Mis | EstimatorKind::QuadratureMidpoint | EstimatorKind::QuadratureGauss => {
            Err(Error::not_applicable(
                kind.name(),
                "no single sampled direction per sample to trace",
            ))
        }
    }
}
