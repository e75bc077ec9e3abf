//! Direction estimators: directions over the receiver's hemisphere (uniform, cosine,
//! θφ, θφ without the Jacobian), each seeing the nearest surface along it or the sky.
use super::{Measure, SampleTrace, TraceEstimator, TracePart};
use crate::estimate::batch::hemisphere::HemisphereBlock;
use crate::estimate::prepared::PreparedScene;
use crate::estimate::runs::{SampleEstimator, block_or_scalar};
use crate::sampling::warps;
use crate::sampling::{DirectionSample, Frame};

/// The direction warp of a hemisphere estimator.
#[derive(Clone, Copy)]
pub(super) enum Warp {
    Uniform,
    Cosine,
    ThetaPhi,
    ThetaPhiNaive,
}

/// E ≈ L(ω) cosθ / pdf(ω) with ω drawn by `warp` in the receiver's frame; L(ω) is the
/// nearest surface's radiance or the sky's where ω escapes ([`PreparedScene::radiance`]).
pub(super) struct Hemisphere {
    pub(super) scene: PreparedScene,
    pub(super) frame: Frame,
    pub(super) warp: Warp,
    /// The batched kernel of the same estimator, where one applies (`estimate::batch`).
    pub(super) batch: Option<HemisphereBlock>,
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

impl SampleEstimator for Hemisphere {
    fn dims(&self) -> usize {
        1
    }
    fn sample(&self, u: &[[f64; 2]]) -> Option<f64> {
        let s = self.direction(u[0]);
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
    fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64 {
        block_or_scalar(self, self.batch.as_ref(), pts, out)
    }
    fn batched(&self) -> bool {
        self.batch.is_some()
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
                hit: self.scene.nearest_emitter(w),
                occluded: false,
                value: contribution,
            }],
        }
    }
}
