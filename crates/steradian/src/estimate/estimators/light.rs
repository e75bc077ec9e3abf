//! Light estimators: one sample per emitter (a point on its area or a direction in its
//! solid angle) with a shadow test of the segment to it, and the sky by cosine sampling
//! (a cap sky by cone sampling too, combined with the cosine sample by the power
//! heuristic).
use super::samplers::{LightSampler, SampledEmitter};
use super::{Measure, SampleTrace, TraceEstimator, TracePart};
use crate::estimate::batch::LightBlock;
use crate::estimate::prepared::PreparedScene;
use crate::estimate::runs::{SampleEstimator, block_or_scalar};
use crate::geometry::{Receiver, Shape};
use crate::radiometry::SkyModel;
use crate::sampling::warps::{self, Cone};
use crate::sampling::{DirectionSample, Frame};
use glam::DVec3;
use std::f64::consts::PI;

/// How a light estimator samples the sky.
#[derive(Debug, Clone, Copy)]
pub(super) enum SkySampler {
    /// No sky: no point.
    None,
    /// One cosine-weighted direction: L_sky(ω) V(ω) π.
    Cosine,
    /// A cap sky about the receiver normal: one cosine direction and one uniform
    /// direction in the cap's cone, combined by the power heuristic (β = 2, one sample
    /// per strategy): a sample of strategy s contributes f·pₛ / (p_cos² + p_cone²).
    /// The power heuristic rather than the balance one because for a sun-sized cap
    /// (Ω ≈ 3e-8 sr) the balance weights leave the cosine strategy a share
    /// p_cos / (p_cos + p_cone) ≈ 1e-8 of the integral, which it finds only once in
    /// 10⁸ samples; the power heuristic's share (p_cos / p_cone)² ≈ 1e-16 is below
    /// rounding.
    Cap(Cone),
}

impl SkySampler {
    /// The sampler for `scene`'s sky.
    pub(super) fn for_scene(scene: &PreparedScene) -> Self {
        match scene.sky.map(|s| s.model()) {
            None => Self::None,
            Some(SkyModel::Cap { half_angle }) => {
                Cone::new(half_angle).map_or(Self::Cosine, Self::Cap)
            }
            Some(_) => Self::Cosine,
        }
    }

    /// The 2-D points it takes per sample.
    pub(super) fn dims(self) -> usize {
        match self {
            Self::None => 0,
            Self::Cosine => 1,
            Self::Cap(_) => 2,
        }
    }
}

/// The light estimator: Σₑ Lₑ G V / pdf over the emitters plus the sky's part.
pub(super) struct LightEstimator {
    pub(super) receiver: Receiver,
    pub(super) frame: Frame,
    pub(super) emitters: Vec<SampledEmitter>,
    pub(super) scene: PreparedScene,
    pub(super) sky: SkySampler,
    /// The batched kernel of the same estimator, where one applies (`estimate::batch`).
    pub(super) batch: Option<LightBlock>,
}

impl LightEstimator {
    /// One MIS part of a cap sky at the local direction `d` (world `w`) drawn by the
    /// cosine strategy (`by_cone` false) or the cone's: f·pₛ / (p_cos² + p_cone²) with
    /// f(ω) = L₀ cosθ V(ω) inside the cap, p_cos = cosθ/π, p_cone = 1/Ω (power
    /// heuristic, β = 2).
    pub(super) fn cap_part(&self, cone: Cone, d: DVec3, w: DVec3, by_cone: bool) -> f64 {
        let z = d.z;
        let Some(sky) = self.scene.sky else {
            return 0.0;
        };
        let pk = cone.pdf(d);
        if z <= 0.0 || pk == 0.0 || !self.scene.sky_visible(w) {
            return 0.0;
        }
        let pc = z / PI;
        // Scaled by p_cone (≥ p_cos here or not) to keep the squares in range.
        let r = pc / pk;
        let own = if by_cone { 1.0 } else { r };
        sky.radiance() * z * own / (pk * (1.0 + r * r))
    }

    /// The sky's part of one sample from its points `u` (one or two), `None` when every
    /// point had pdf 0.
    fn sky_contribution(&self, u: &[[f64; 2]]) -> Option<f64> {
        match self.sky {
            SkySampler::None => None,
            SkySampler::Cosine => {
                let s = warps::sample_cosine_hemisphere(u[0]);
                (s.pdf > 0.0).then(|| {
                    let l = if self.scene.sky_blockers.is_empty() {
                        self.scene.sky_radiance(s.dir.z)
                    } else {
                        self.scene
                            .visible_sky_radiance(self.frame.to_world(s.dir), s.dir.z)
                    };
                    l * PI
                })
            }
            SkySampler::Cap(cone) => {
                let c = warps::sample_cosine_hemisphere(u[0]);
                let k = cone.sample(u[1]);
                let mut sum = self.cap_part(cone, k.dir, self.frame.to_world(k.dir), true);
                if c.pdf > 0.0 {
                    sum += self.cap_part(cone, c.dir, self.frame.to_world(c.dir), false);
                }
                Some(sum)
            }
        }
    }

    pub(super) fn emitter_contribution(&self, e: &SampledEmitter, u: [f64; 2]) -> Option<f64> {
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
                if !w.is_finite() {
                    return None;
                }
                // The shadow ray P → x, only against the shapes that can hide e.
                if w > 0.0 && !e.emitter.blockers.is_empty() && !self.point_unblocked(e, s.point) {
                    return Some(0.0);
                }
                Some(w)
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
                if !e.emitter.blockers.is_empty()
                    && !e.emitter.unblocked(s.dir, e.emitter.hit.depth(s.dir))
                {
                    return Some(0.0);
                }
                Some(l * (ci / s.pdf))
            }
            LightSampler::Nothing => Some(0.0),
        }
    }

    /// V(P, x): no shape that can hide e meets the segment from P to x.
    fn point_unblocked(&self, e: &SampledEmitter, x: DVec3) -> bool {
        let d = x - self.receiver.point();
        let t = d.length();
        match crate::geometry::try_unit(d) {
            Some(w) => e.emitter.unblocked(w, t),
            None => true,
        }
    }
}

impl SampleEstimator for LightEstimator {
    fn dims(&self) -> usize {
        self.emitters.len() + self.sky.dims()
    }
    fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64 {
        block_or_scalar(self, self.batch.as_ref(), pts, out)
    }
    fn batched(&self) -> bool {
        self.batch.is_some()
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
        if let Some(x) = self.sky_contribution(&u[self.emitters.len()..]) {
            sum += x;
            any = true;
        }
        if any || self.dims() == 0 {
            Some(sum)
        } else {
            None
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
                let occluded = !self.point_unblocked(e, s.point);
                let lit = e.emitter.faces_p
                    && !(one_sided && s.normal.dot(s.point - p) >= 0.0)
                    && !occluded;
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
                    hit: (!occluded).then_some(i),
                    occluded,
                    value,
                })
            }
            LightSampler::Direction { sampler, test_hit } => {
                let s = sampler.sample(u);
                let ci = n.dot(s.dir);
                let hit = !*test_hit || e.emitter.hits(s.dir);
                let occluded = hit && !e.emitter.unblocked(s.dir, e.emitter.hit.depth(s.dir));
                Some(TracePart {
                    emitter: Some(i),
                    dir: s.dir,
                    point: None,
                    measure: Measure::SolidAngle,
                    pdf: s.pdf,
                    cos_theta: ci,
                    geometry: ci.max(0.0),
                    radiance: if e.emitter.faces_p && hit && !occluded && ci > 0.0 {
                        l
                    } else {
                        0.0
                    },
                    hit: (hit && !occluded).then_some(i),
                    occluded,
                    value,
                })
            }
            LightSampler::Nothing => None,
        }
    }

    /// The trace part of one sky direction `s` (local) drawn with pdf `s.pdf`, whose
    /// contribution is `value`.
    fn sky_part(&self, s: DirectionSample, value: Option<f64>) -> TracePart {
        let w = self.frame.to_world(s.dir);
        let visible = self.scene.sky_visible(w);
        let radiance = match self.sky {
            SkySampler::Cap(cone) if cone.pdf(s.dir) == 0.0 || s.dir.z <= 0.0 => 0.0,
            SkySampler::Cap(_) => self.scene.sky.map_or(0.0, |k| k.radiance()),
            _ => self.scene.sky_radiance(s.dir.z),
        };
        TracePart {
            emitter: None,
            dir: w,
            point: None,
            measure: Measure::SolidAngle,
            pdf: s.pdf,
            cos_theta: s.dir.z,
            geometry: s.dir.z.max(0.0),
            radiance: if visible { radiance } else { 0.0 },
            hit: self.scene.nearest_emitter(w),
            occluded: !visible && radiance > 0.0,
            value,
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
        let us = &u[self.emitters.len()..];
        match self.sky {
            SkySampler::None => {}
            SkySampler::Cosine => {
                let s = warps::sample_cosine_hemisphere(us[0]);
                let v = self.sky_contribution(us);
                parts.push(self.sky_part(s, v));
            }
            SkySampler::Cap(cone) => {
                let c = warps::sample_cosine_hemisphere(us[0]);
                let cv = (c.pdf > 0.0)
                    .then(|| self.cap_part(cone, c.dir, self.frame.to_world(c.dir), false));
                parts.push(self.sky_part(c, cv));
                let k = cone.sample(us[1]);
                let kv = self.cap_part(cone, k.dir, self.frame.to_world(k.dir), true);
                parts.push(self.sky_part(k, Some(kv)));
            }
        }
        SampleTrace {
            contribution,
            parts,
        }
    }
}
