//! The batched solid-angle estimator of rectangles: Ureña, Fajardo and King's (2013)
//! area-preserving map, four lanes at a time, from the constants of
//! `sampling::spherical_rectangle::SphericalRectangle`.
//!
//! Per emitter: a_u = u₀Ω − k, f_u = (cos a_u b₀ − b₁)/sin a_u, c_u = sign(f_u)/√(f_u² + b₀²)
//! (clamped to ±(1 − 1e-16)), x_u = −c_u z₀/√(1 − c_u²) (clamped to [x₀, x₁]),
//! h = y/√(x_u² + z₀² + y²) at y₀ and y₁, h_v = h₀ + u₁(h₁ − h₀),
//! y_v = h_v √(x_u² + z₀²)/√(1 − h_v²) (clamped to [y₀, y₁]): the scalar sampler's steps,
//! with sin/cos from the fixed polynomials. The direction is d = x_u x + y_v y + z₀ z in the
//! local frame's units, and f/p = Lₑ Ω max(0, n·d)/|d| (pdf 1/Ω); a blocker hides the
//! sample where d is in its pyramid and its plane is nearer than the emitter's along d.
use super::{Lanes3, LocalPolygon};
use crate::estimate::prepared::PreparedEmitter;
use crate::sampling::Frame;
use crate::sampling::spherical_rectangle::SphericalRectangle;
use glam::DVec3;
use std::f64::consts::TAU;

/// One rectangle's constants for the batched map.
#[derive(Debug, Clone)]
pub struct RectangleLanes {
    /// n·x, n·y, n·z: the receiver normal in the rectangle's local frame.
    n_local: DVec3,
    frame: [DVec3; 3],
    c: [f64; 9],
    weight: f64,
    emitter: LocalPolygon,
    blockers: Vec<LocalPolygon>,
}

impl RectangleLanes {
    /// The batched form of `sampler` for emitter `e` and receiver normal `n`, or `None`
    /// when the sampler is in its small-solid-angle regime, P lies within 1e-8 of the
    /// rectangle's size from its plane (the normalisation of d would then need the
    /// scalar path's rescaling) or a blocker is not a polygon.
    #[must_use]
    pub fn new(sampler: &SphericalRectangle, e: &PreparedEmitter, n: DVec3) -> Option<Self> {
        let (frame, c) = sampler.batch_constants()?;
        let extent = c[0].abs().max(c[1].abs()).max(c[2].abs()).max(c[3].abs());
        if !(c[4].abs() > 1e-8 * extent) {
            return None;
        }
        let identity = Frame {
            t: DVec3::X,
            b: DVec3::Y,
            n: DVec3::Z,
        };
        let blockers = e
            .blockers
            .iter()
            .map(|b| LocalPolygon::new(b, &identity))
            .collect::<Option<Vec<_>>>()?;
        Some(Self {
            n_local: DVec3::new(n.dot(frame[0]), n.dot(frame[1]), n.dot(frame[2])),
            frame,
            c,
            weight: e.emitter.radiance() * c[8],
            emitter: LocalPolygon::new(&e.hit, &identity)?,
            blockers,
        })
    }

    /// The contributions of four samples with points `u`.
    #[inline]
    #[must_use]
    pub fn lanes(&self, u: &[[f64; 2]; 4]) -> [f64; 4] {
        let [x0, x1, y0, y1, z0, b0, b1, k, omega] = self.c;
        let z0sq = z0 * z0;
        let mut xl = [0.0; 4];
        let mut yl = [0.0; 4];
        for j in 0..4 {
            let au = u[j][0] * omega - k;
            let t = au * (1.0 / TAU);
            let (sa, ca) = super::trig::sin_cos_turns(t - t.floor());
            let fu = (ca * b0 - b1) / sa;
            // √(f_u² + b₀²) without hypot, as the scalar sampler (f_u finite or caught).
            #[allow(clippy::imprecise_flops)]
            let cu = (1.0 / (fu * fu + b0 * b0).sqrt()).copysign(fu);
            let cu = if cu.is_finite() {
                cu.clamp(-1.0 + 1e-16, 1.0 - 1e-16)
            } else {
                0.0
            };
            let xu = (-(cu * z0) / (1.0 - cu * cu).max(0.0).sqrt()).clamp(x0, x1);
            let dd2 = xu * xu + z0sq;
            let h0 = if y0 == 0.0 {
                0.0
            } else {
                y0 / (dd2 + y0 * y0).sqrt()
            };
            let h1 = if y1 == 0.0 {
                0.0
            } else {
                y1 / (dd2 + y1 * y1).sqrt()
            };
            let hv = h0 + u[j][1] * (h1 - h0);
            let yv = if hv * hv < 1.0 {
                (hv * dd2.sqrt() / ((1.0 - hv) * (1.0 + hv)).sqrt()).clamp(y0, y1)
            } else {
                y1
            };
            xl[j] = xu;
            yl[j] = yv;
        }
        let n = self.n_local;
        let mut v = [0.0; 4];
        for j in 0..4 {
            let (x, y) = (xl[j], yl[j]);
            let ci = n.x * x + n.y * y + n.z * z0;
            let r = (x * x + y * y + z0sq).sqrt();
            v[j] = if ci > 0.0 {
                self.weight * (ci / r)
            } else {
                0.0
            };
        }
        if !self.blockers.is_empty() {
            let [fx, fy, fz] = self.frame;
            let mut d: Lanes3 = [[0.0; 4]; 3];
            for j in 0..4 {
                d[0][j] = xl[j] * fx.x + yl[j] * fy.x + z0 * fz.x;
                d[1][j] = xl[j] * fx.y + yl[j] * fy.y + z0 * fz.y;
                d[2][j] = xl[j] * fx.z + yl[j] * fy.z + z0 * fz.z;
            }
            let t = self.emitter.depth(&d);
            for b in &self.blockers {
                let inside = b.inside(&d);
                let tb = b.depth(&d);
                for j in 0..4 {
                    if inside[j] && tb[j] < t[j] {
                        v[j] = 0.0;
                    }
                }
            }
        }
        v
    }
}

/// The solid-angle estimator of a scene of rectangles, batched: one [`RectangleLanes`]
/// per emitter that can send light to P, each reading its own dimension of points.
#[derive(Debug, Clone)]
pub struct RectangleBlock {
    dims: usize,
    emitters: Vec<(usize, RectangleLanes)>,
}

impl RectangleBlock {
    /// The block of `emitters` (each with the dimension of points it reads) for a
    /// sample of `dims` dimensions.
    #[must_use]
    pub fn new(dims: usize, emitters: Vec<(usize, RectangleLanes)>) -> Self {
        Self { dims, emitters }
    }

    /// Writes the contributions of `out.len()` samples from points `pts` laid out
    /// dimension-major (`pts[d * out.len() + k]`); no sample has a zero pdf (1/Ω > 0).
    pub fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64 {
        let len = out.len();
        debug_assert!(pts.len() >= self.dims * len, "points for every dimension");
        let mut k = 0;
        while k < len {
            let n = (len - k).min(4);
            let mut sum = [0.0; 4];
            for (d, e) in &self.emitters {
                let col = &pts[d * len + k..d * len + k + n];
                let u: [[f64; 2]; 4] = std::array::from_fn(|j| col[j.min(n - 1)]);
                let v = e.lanes(&u);
                for j in 0..4 {
                    sum[j] += v[j];
                }
            }
            out[k..k + n].copy_from_slice(&sum[..n]);
            k += n;
        }
        0
    }
}
