//! `mis`: one cosine-weighted direction for the whole scene and one solid-angle sample
//! per emitter, combined by the balance heuristic (and one cone sample of a cap sky,
//! combined with the cosine sample by the power heuristic, see `SkySampler::Cap`).
//!
//! Each emitter's integrand fₑ(ω) = Lₑ V(ω) cosθ (V: nothing nearer hides e along ω)
//! gets the two strategies cosine (p_c) and its light sampler (pₑ); a sample of either
//! contributes fₑ / (p_c + pₑ). The weights use both pdfs whatever the visibility, so a
//! hidden direction is a zero of fₑ, not a change of weights, and the sum stays unbiased.
use super::light::{LightEstimator, SkySampler};
use super::samplers::LightSampler;
use crate::estimate::batch::mis::MisBlock;
use crate::estimate::runs::{SampleEstimator, block_or_scalar};
use crate::sampling::warps;
use std::f64::consts::PI;

/// The MIS estimator over the light estimator's samplers.
pub(super) struct MisEstimator {
    pub(super) light: LightEstimator,
    /// The batched kernel of the same estimator, where one applies (`batch::mis`).
    pub(super) batch: Option<MisBlock>,
}

impl SampleEstimator for MisEstimator {
    fn dims(&self) -> usize {
        1 + self.light.emitters.len() + usize::from(matches!(self.light.sky, SkySampler::Cap(_)))
    }
    fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64 {
        block_or_scalar(self, self.batch.as_ref(), pts, out)
    }
    fn batched(&self) -> bool {
        self.batch.is_some()
    }
    fn sample(&self, u: &[[f64; 2]]) -> Option<f64> {
        let light = &self.light;
        let n = light.receiver.normal();
        let mut sum = 0.0;
        // Strategy 1: one cosine sample for everything.
        let c = warps::sample_cosine_hemisphere(u[0]);
        if c.pdf > 0.0 {
            let w = light.frame.to_world(c.dir);
            sum += match light.sky {
                SkySampler::Cap(cone) => light.cap_part(cone, c.dir, w, false),
                _ => light.scene.visible_sky_radiance(w, c.dir.z) * PI,
            };
            for e in &light.emitters {
                let f = e.emitter.radiance(w) * c.dir.z;
                if f > 0.0 {
                    sum += f / (c.pdf + e.light_pdf(w));
                }
            }
        }
        // Strategy 2: one light sample per emitter.
        for (e, ui) in light.emitters.iter().zip(&u[1..]) {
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
        // A cap sky's second strategy: one direction in its cone.
        if let SkySampler::Cap(cone) = light.sky {
            let k = cone.sample(u[1 + light.emitters.len()]);
            sum += light.cap_part(cone, k.dir, light.frame.to_world(k.dir), true);
        }
        Some(sum)
    }
}
