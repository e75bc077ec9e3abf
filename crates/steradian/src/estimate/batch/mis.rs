//! The batched `mis` estimator for scenes of rectangles: one cosine-weighted direction
//! for the whole scene and one spherical-rectangle direction per emitter (Ureña's map,
//! [`RectangleLanes`]), combined by the balance heuristic, four lanes at a time.
//!
//! Per emitter e with pdfs p_c(ω) = cosθ/π and pₑ(ω) = 1/Ωₑ inside its solid angle (0
//! outside, whatever hides it): the cosine sample adds Lₑ Vₑ cosθ / (p_c + pₑ) where ω
//! meets e and nothing nearer hides it; e's own sample adds Lₑ Vₑ cosθ / (cosθ/π + 1/Ωₑ)
//! (0 where it is hidden or below the horizon): the scalar `mis` estimator's terms. The
//! cosine directions come from the hemisphere kernel's map, the hit and shadow tests from
//! edge planes in the receiver's frame.
use super::rectangle::RectangleLanes;
use super::{LocalPolygon, hemisphere};
use crate::sampling::Frame;
use std::f64::consts::PI;

/// One emitter's parts of the batched MIS estimator.
#[derive(Debug, Clone)]
pub struct MisEmitter {
    /// The dimension of points its own sample reads.
    dim: usize,
    /// Its ray test in the receiver's frame (the cosine sample's hit test).
    seen: LocalPolygon,
    /// The shapes that can hide it, in the receiver's frame.
    blockers: Vec<LocalPolygon>,
    radiance: f64,
    inv_omega: f64,
    lanes: RectangleLanes,
}

impl MisEmitter {
    /// The parts of an emitter of radiance `radiance`, its tests `hit` and `blockers`
    /// turned into `frame` (the receiver's), its own sampler's kernel `lanes`, reading
    /// points of dimension `dim`; `None` when a test is not a polygon's.
    #[must_use]
    pub fn new(
        dim: usize,
        (hit, blockers): (
            &crate::estimate::prepared::HitTest,
            &[crate::estimate::prepared::HitTest],
        ),
        frame: &Frame,
        radiance: f64,
        lanes: RectangleLanes,
    ) -> Option<Self> {
        let omega = lanes.solid_angle();
        Some(Self {
            dim,
            seen: LocalPolygon::new(hit, frame)?,
            blockers: blockers
                .iter()
                .map(|b| LocalPolygon::new(b, frame))
                .collect::<Option<Vec<_>>>()?,
            radiance,
            inv_omega: if omega > 0.0 { 1.0 / omega } else { 0.0 },
            lanes,
        })
    }
}

/// The batched MIS estimator of one (scene, receiver).
#[derive(Debug, Clone)]
pub struct MisBlock {
    dims: usize,
    emitters: Vec<MisEmitter>,
}

impl MisBlock {
    /// The block over `emitters` for samples of `dims` dimensions (dimension 0: the
    /// cosine sample).
    #[must_use]
    pub fn new(dims: usize, emitters: Vec<MisEmitter>) -> Self {
        Self { dims, emitters }
    }

    /// Writes the contributions of `out.len()` samples from the dimension-major points
    /// `pts`; returns 0 (every MIS sample counts, a horizon direction adds nothing).
    pub fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64 {
        let len = out.len();
        debug_assert!(pts.len() >= self.dims * len, "points for every dimension");
        let gather = |d: usize, k: usize, n: usize| -> [[f64; 2]; 4] {
            let col = &pts[d * len + k..d * len + k + n];
            std::array::from_fn(|j| col[j.min(n - 1)])
        };
        let mut k = 0;
        while k < len {
            let n = (len - k).min(4);
            let (d, _) = hemisphere::cosine(&gather(0, k, n));
            let mut sum = [0.0; 4];
            for e in &self.emitters {
                // The cosine sample: pₑ where ω is in e's solid angle, fₑ where e is seen.
                let inside = e.seen.inside(&d);
                let seen = e.seen.seen(inside, &d, &e.blockers);
                for j in 0..4 {
                    let z = d[2][j];
                    let pe = if inside[j] { e.inv_omega } else { 0.0 };
                    if seen[j] && z > 0.0 {
                        sum[j] += e.radiance * z / (z / PI + pe);
                    }
                }
                // Its own sample.
                let c = e.lanes.cosines(&gather(e.dim, k, n));
                for j in 0..4 {
                    if c[j] > 0.0 {
                        sum[j] += e.radiance * c[j] / (c[j] / PI + e.inv_omega);
                    }
                }
            }
            out[k..k + n].copy_from_slice(&sum[..n]);
            k += n;
        }
        0
    }
}
