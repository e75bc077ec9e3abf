//! The named estimators of E = ∫Ω L V cosθ dω, each built for a scene.
//!
//! Along a direction only the nearest surface counts ([`super::prepared`]). Direction
//! estimators (`direction`) sample directions over the receiver's hemisphere and see the
//! nearest surface or the sky in each; light estimators (`light`) sample each emitter
//! once per sample with a shadow test of the segment to the sampled point (against the
//! shapes whose cones overlap the emitter's only) and the sky by cosine sampling (a cap sky
//! by cone and cosine sampling, combined by the power heuristic); `mis` combines cosine and
//! light samples; quadrature rules (`quadrature`) are deterministic product rules in
//! (θ, φ). Every estimator here except `theta-phi-naive` and `area-no-visibility` (both
//! biased on purpose, lessons' mistakes) is unbiased (or, for quadrature, consistent) on
//! the domain of its samplers.
//!
//! The sample estimators and the trace estimators are the same objects, built by one
//! function: a trace's contribution is the scalar sample bit for bit. Where an
//! estimator has a batched kernel (`estimate::batch`: uniform and cosine hemisphere,
//! area, spherical rectangle, on scenes without a sky), the engine runs that kernel
//! instead, the same estimator up to rounding (not bit for bit the scalar samples).

mod direction;
mod kind;
mod light;
mod mis;
mod quadrature;
mod samplers;

pub use kind::EstimatorKind;
pub use quadrature::build_quadrature;

use super::batch::EmitterBlock;
use super::batch::LightBlock;
use super::batch::area::AreaBlock;
use super::batch::arvo::ArvoLanes;
use super::batch::hemisphere::{HemisphereBlock, HemisphereWarp};
use super::batch::mis::{MisBlock, MisEmitter};
use super::batch::rectangle::{RectangleBlock, RectangleLanes};
use super::prepared::PreparedScene;
use super::runs::SampleEstimator;
use crate::error::{Error, Result};
use crate::radiometry::Emitter;
use crate::sampling::Frame;
use crate::scene::Scene;
use direction::{Hemisphere, Warp};
use glam::DVec3;
use light::{LightEstimator, SkySampler};
use mis::MisEstimator;
use samplers::{
    DirectionSampler, LightSampler, SampledEmitter, area_sampler, projected_sampler,
    solid_angle_sampler,
};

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
    /// miss, from an emitter's back, below the horizon, or where a nearer shape hides it).
    pub radiance: f64,
    /// The emitter whose surface is the nearest along the direction (ignoring which side
    /// emits); `None` when nothing is hit or an occluder is nearest. For a light sample:
    /// the sampled emitter, `None` when it is hidden (`occluded`) or missed.
    pub hit: Option<usize>,
    /// True when a nearer shape hides what this part sampled: the shadow ray to a light
    /// sample is blocked, or a sky direction with sky radiance hits a shape. Always false
    /// for a hemisphere estimator's direction (it sees the nearest surface whatever it is).
    pub occluded: bool,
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
    /// per emitter (those wholly below the horizon left out) and one for the sky (two for
    /// a cap sky: the cosine and the cone direction) for a light estimator.
    pub parts: Vec<TracePart>,
}

/// An estimator that can also show what each of its samples drew.
pub trait TraceEstimator: SampleEstimator {
    /// The sample of points `u` (length [`SampleEstimator::dims`]) taken apart; its
    /// `contribution` equals [`SampleEstimator::sample`] of the same `u` bit for bit.
    fn trace(&self, u: &[[f64; 2]]) -> SampleTrace;
}

/// An estimator built for a scene: the one object behind both build functions.
enum Built {
    Direction(Hemisphere),
    Light(LightEstimator),
    Mis(MisEstimator),
}

/// Builds estimator `kind` for `scene` (Monte Carlo estimators only).
fn build(kind: EstimatorKind, scene: &Scene) -> Result<Built> {
    let prepared = if kind == EstimatorKind::AreaNoVisibility {
        PreparedScene::unoccluded(scene)
    } else {
        PreparedScene::new(scene)
    };
    let receiver = *scene.receiver();
    let frame = Frame::from_unit_normal(receiver.normal());
    let p = receiver.point();
    let hemi = |warp| {
        let batch = match warp {
            Warp::Uniform => HemisphereBlock::new(&prepared, &frame, HemisphereWarp::Uniform),
            Warp::Cosine => HemisphereBlock::new(&prepared, &frame, HemisphereWarp::Cosine),
            Warp::ThetaPhi | Warp::ThetaPhiNaive => None,
        };
        Ok(Built::Direction(Hemisphere {
            scene: prepared.clone(),
            frame,
            warp,
            batch,
        }))
    };
    let light = |make: &dyn Fn(&Emitter) -> Result<LightSampler>| -> Result<LightEstimator> {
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
        Ok(LightEstimator {
            receiver,
            frame,
            emitters,
            sky: SkySampler::for_scene(&prepared),
            scene: prepared.clone(),
            batch: None,
        })
    };
    let solid_angle = |e: &Emitter| solid_angle_sampler(p, e.shape(), false);
    match kind {
        EstimatorKind::UniformHemisphere => hemi(Warp::Uniform),
        EstimatorKind::CosineHemisphere => hemi(Warp::Cosine),
        EstimatorKind::ThetaPhi => hemi(Warp::ThetaPhi),
        EstimatorKind::ThetaPhiNaive => hemi(Warp::ThetaPhiNaive),
        EstimatorKind::Area | EstimatorKind::AreaNoVisibility => {
            light(&|e| area_sampler(p, e.shape()).map(LightSampler::Area)).map(|mut l| {
                l.batch = AreaBlock::new(&prepared).map(LightBlock::Area);
                Built::Light(l)
            })
        }
        EstimatorKind::SolidAngle => light(&solid_angle).map(|mut l| {
            l.batch = rectangle_block(&l).map(LightBlock::Rectangles);
            Built::Light(l)
        }),
        EstimatorKind::SphericalTriangleArvo => light(&|e| solid_angle_sampler(p, e.shape(), true))
            .map(|mut l| {
                l.batch = arvo_block(&l).map(LightBlock::Arvo);
                Built::Light(l)
            }),
        EstimatorKind::ProjectedSolidAngle => light(&|e| {
            projected_sampler(&receiver, e.shape()).map(|s| s.unwrap_or(LightSampler::Nothing))
        })
        .map(Built::Light),
        EstimatorKind::Mis => light(&solid_angle).map(|light| {
            let batch = mis_block(&light);
            Built::Mis(MisEstimator { light, batch })
        }),
        EstimatorKind::QuadratureMidpoint | EstimatorKind::QuadratureGauss => Err(
            Error::not_applicable(kind.name(), "a deterministic rule: use build_quadrature"),
        ),
    }
}

/// The per-emitter parts of a batched direction kernel of `l`: `part(dimension, sampler,
/// emitter)` for every emitter that sends light to P, when each has a sampler `part`
/// makes a kernel of and there is no sky (`None` otherwise: the scalar path).
fn emitter_parts<L>(
    l: &LightEstimator,
    part: impl Fn(usize, &DirectionSampler, &SampledEmitter) -> Option<L>,
) -> Option<Vec<(usize, L)>> {
    if !matches!(l.sky, SkySampler::None) {
        return None;
    }
    let mut parts = Vec::new();
    for (d, e) in l.emitters.iter().enumerate() {
        if !e.emitter.faces_p {
            continue;
        }
        match &e.sampler {
            LightSampler::Direction {
                sampler,
                test_hit: false,
            } => parts.push((d, part(d, sampler, e)?)),
            LightSampler::Nothing => {}
            LightSampler::Direction { .. } | LightSampler::Area(_) => return None,
        }
    }
    Some(parts)
}

/// The batched solid-angle kernel of `l`: every lit emitter a rectangle sampled by
/// Ureña's map.
fn rectangle_block(l: &LightEstimator) -> Option<RectangleBlock> {
    let n = l.receiver.normal();
    let parts = emitter_parts(l, |_, s, e| match s {
        DirectionSampler::Rectangle(r) => RectangleLanes::new(r, &e.emitter, n),
        _ => None,
    })?;
    Some(EmitterBlock::new(l.emitters.len(), parts))
}

/// The batched Arvo kernel of `l`: every lit emitter a polygon fan the kernel can take
/// (`batch::arvo`).
fn arvo_block(l: &LightEstimator) -> Option<EmitterBlock<ArvoLanes>> {
    let (p, n) = (l.receiver.point(), l.receiver.normal());
    let parts = emitter_parts(l, |_, s, e| match s {
        DirectionSampler::Polygon {
            sampler,
            arvo: true,
        } => ArvoLanes::new(sampler, &e.emitter, p, n),
        _ => None,
    })?;
    Some(EmitterBlock::new(l.emitters.len(), parts))
}

/// The batched MIS kernel of `l` (`batch::mis`): every lit emitter a rectangle sampled by
/// Ureña's map; its own sample reads dimension 1 + its index (0: the cosine sample).
fn mis_block(l: &LightEstimator) -> Option<MisBlock> {
    let n = l.receiver.normal();
    let parts = emitter_parts(l, |d, s, e| match s {
        DirectionSampler::Rectangle(r) => MisEmitter::new(
            1 + d,
            (&e.emitter.hit, &e.emitter.blockers),
            &l.frame,
            e.emitter.emitter.radiance(),
            RectangleLanes::new(r, &e.emitter, n)?,
        ),
        _ => None,
    })?;
    Some(MisBlock::new(
        1 + l.emitters.len(),
        parts.into_iter().map(|(_, m)| m).collect(),
    ))
}

/// Builds estimator `kind` for `scene` as a sample estimator (the engine attaches its
/// point sets); the quadrature rules are built by [`build_quadrature`].
///
/// # Errors
/// [`Error::NotApplicable`] naming the estimator and the emitter when the estimator
/// cannot handle the scene (e.g. `projected-solid-angle` with a disk).
pub fn build_sample_estimator(
    kind: EstimatorKind,
    scene: &Scene,
) -> Result<Box<dyn SampleEstimator>> {
    Ok(match build(kind, scene)? {
        Built::Direction(h) => Box::new(h),
        Built::Light(l) => Box::new(l),
        Built::Mis(m) => Box::new(m),
    })
}

/// Builds estimator `kind` for `scene` with per-sample traces: the very estimator of
/// [`build_sample_estimator`] (one build function), so the contributions are the same.
///
/// # Errors
/// As [`build_sample_estimator`]; [`Error::NotApplicable`] for `mis` and the
/// quadrature rules, which have no single sampled direction per sample to show.
pub fn build_trace_estimator(
    kind: EstimatorKind,
    scene: &Scene,
) -> Result<Box<dyn TraceEstimator>> {
    let untraceable = || {
        Error::not_applicable(
            kind.name(),
            "no single sampled direction per sample to trace",
        )
    };
    if kind == EstimatorKind::Mis || kind.is_quadrature() {
        return Err(untraceable());
    }
    match build(kind, scene)? {
        Built::Direction(h) => Ok(Box::new(h)),
        Built::Light(l) => Ok(Box::new(l)),
        Built::Mis(_) => Err(untraceable()),
    }
}
