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
        let (emitter, blockers) = LocalPolygon::world_tests(e)?;
        Some(Self {
            n_local: DVec3::new(n.dot(frame[0]), n.dot(frame[1]), n.dot(frame[2])),
            frame,
            c,
            weight: e.emitter.radiance() * c[8],
            emitter,
            blockers,
        })
    }

    /// Ω of the rectangle seen from P, sr (the map's pdf is 1/Ω).
    #[must_use]
    pub fn solid_angle(&self) -> f64 {
        self.c[8]
    }

    /// The contributions of four samples with points `u`: Lₑ Ω max(0, cosθ) V.
    #[inline]
    #[must_use]
    pub fn lanes(&self, u: &[[f64; 2]; 4]) -> [f64; 4] {
        self.cosines(u).map(|c| self.weight * c)
    }

    /// max(0, cosθ) · V of four samples' directions with points `u` (0 where a blocker
    /// hides the rectangle along the direction).
    #[inline]
    #[must_use]
    pub fn cosines(&self, u: &[[f64; 2]; 4]) -> [f64; 4] {
        let [x0, x1, y0, y1, z0, b0, b1, k, omega] = self.c;
        let z0sq = z0 * z0;
        // One step for all four lanes at a time (component arrays and selects, no
        // branch per lane), so that the steps vectorise.
        let (mut sa, mut ca) = ([0.0; 4], [0.0; 4]);
        for j in 0..4 {
            let turns = super::trig::fraction((u[j][0] * omega - k) * (1.0 / TAU));
            (sa[j], ca[j]) = super::trig::sin_cos_turns(turns);
        }
        let (mut cu, mut xl, mut dd2, mut yl) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4]);
        for j in 0..4 {
            let fu = (ca[j] * b0 - b1) / sa[j];
            // √(f_u² + b₀²) without hypot, as the scalar sampler (f_u finite or caught).
            #[allow(clippy::imprecise_flops)]
            let c = (1.0 / (fu * fu + b0 * b0).sqrt()).copysign(fu);
            cu[j] = if c.is_finite() {
                c.clamp(-1.0 + 1e-16, 1.0 - 1e-16)
            } else {
                0.0
            };
        }
        for j in 0..4 {
            // (max/min for the bounds read at run time: `clamp`'s check of them keeps
            // the lanes apart.)
            xl[j] = (-(cu[j] * z0) / (1.0 - cu[j] * cu[j]).max(0.0).sqrt())
                .max(x0)
                .min(x1);
            dd2[j] = xl[j] * xl[j] + z0sq;
        }
        for j in 0..4 {
            // h = y/√(d² + y²): 0 at y = 0 (d² ≥ z₀² > 0, so never 0/0).
            let h0 = y0 / (dd2[j] + y0 * y0).sqrt();
            let h1 = y1 / (dd2[j] + y1 * y1).sqrt();
            let hv = h0 + u[j][1] * (h1 - h0);
            // h_v √d² / √(1 − h_v²) as one square root of the quotient.
            let y = hv * (dd2[j] / ((1.0 - hv) * (1.0 + hv))).sqrt();
            yl[j] = if hv * hv < 1.0 { y.max(y0).min(y1) } else { y1 };
        }
        let n = self.n_local;
        let mut v = [0.0; 4];
        for j in 0..4 {
            let (x, y) = (xl[j], yl[j]);
            let ci = n.x * x + n.y * y + n.z * z0;
            let r = (x * x + y * y + z0sq).sqrt();
            v[j] = if ci > 0.0 { ci / r } else { 0.0 };
        }
        if !self.blockers.is_empty() {
            let [fx, fy, fz] = self.frame;
            let mut d: Lanes3 = [[0.0; 4]; 3];
            for j in 0..4 {
                d[0][j] = xl[j] * fx.x + yl[j] * fy.x + z0 * fz.x;
                d[1][j] = xl[j] * fx.y + yl[j] * fy.y + z0 * fz.y;
                d[2][j] = xl[j] * fx.z + yl[j] * fy.z + z0 * fz.z;
            }
            super::hide_blocked(&mut v, &d, &self.emitter, &self.blockers);
        }
        v
    }
}

impl super::EmitterLanes for RectangleLanes {
    fn lanes(&self, u: &[[f64; 2]; 4]) -> [f64; 4] {
        Self::lanes(self, u)
    }
}

/// The solid-angle estimator of a scene of rectangles, batched: one [`RectangleLanes`]
/// per emitter that can send light to P, each reading its own dimension of points.
pub type RectangleBlock = super::EmitterBlock<RectangleLanes>;
