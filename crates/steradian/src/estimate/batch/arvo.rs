//! The batched `spherical-triangle-arvo` estimator: Arvo's (1995) map over a polygon's fan
//! of spherical triangles, four lanes at a time, from the constants of
//! `sampling::spherical_triangle::SphericalTriangle` and the fan's CDF of
//! `sampling::polygon::SolidAnglePolygon`.
//!
//! Per lane: the triangle k with cdfₖ₋₁ ≤ u₀ < cdfₖ (a count of compares, no search),
//! t = (u₀ − cdfₖ₋₁)/(cdfₖ − cdfₖ₋₁) by a prepared reciprocal; then Arvo's steps with
//! Girard's area Ωₖ: (s, c) = sin/cos(tΩₖ − α) by the fixed polynomials,
//! u = c − cos α, v = s + sin α cos c, q = ((v c − u s) cos α − v)/((v s + u c) sin α)
//! (clamped to [−1, 1]; 1 where not finite), C′ = q A + √(1 − q²) C⊥; then
//! 1 − cos θ_B = u₁(1 − C′·B) along the arc from B to C′:
//! ω = (1 − m) B + √(m(2 − m)) ŵ with m = u₁(1 − C′·B) and ŵ the unit part of C′
//! orthogonal to B. f/p = Lₑ Ω max(0, n·ω) (pdf 1/Ω); a blocker hides the sample where ω
//! is in its pyramid and its plane is nearer than the emitter's along ω.
//!
//! **Where it applies.** The scalar map renormalises ω (rescaled), orthogonalises ŵ twice
//! and falls back to area points for triangles below 1e-3 sr. The kernel takes the plain
//! forms only when the prepared constants show they are accurate: every fan triangle at
//! least 1e-3 sr, and every vertex direction at least sin⁻¹ 0.1 (5.7°) above the polygon's
//! plane as seen from P, so that any two directions of the triangle have a dot product
//! ≥ 2·0.1² − 1 = −0.98 and ŵ is formed in one pass from a vector of length ≥ 0.19 (or
//! from one near B, where its weight √(m(2 − m)) is as small).
//! Otherwise (P near the plane, a tiny piece) the scalar path runs.
use super::{Lanes3, LocalPolygon, trig};
use crate::estimate::prepared::PreparedEmitter;
use crate::sampling::polygon::SolidAnglePolygon;
use glam::DVec3;
use std::f64::consts::TAU;

/// The least elevation sin(angle) of a vertex direction above the polygon's plane, seen
/// from P, for the kernel's one-pass forms (see the module doc).
const MIN_ELEVATION: f64 = 0.1;

/// One fan triangle's constants.
#[derive(Debug, Clone, Copy)]
struct Piece {
    a: DVec3,
    b: DVec3,
    c_perp: DVec3,
    alpha: f64,
    cos_alpha: f64,
    sin_alpha: f64,
    /// sin α cos c.
    sin_alpha_cos_c: f64,
    area: f64,
    /// cdfₖ₋₁ and 1/(cdfₖ − cdfₖ₋₁).
    lo: f64,
    inv_width: f64,
}

/// One polygon emitter's constants for the batched Arvo map.
#[derive(Debug, Clone)]
pub struct ArvoLanes {
    pieces: Vec<Piece>,
    /// The CDF's inner bounds cdf₀ … cdf_{n−2} (u₀ at or past one moves to the next).
    bounds: Vec<f64>,
    normal: DVec3,
    weight: f64,
    emitter: LocalPolygon,
    blockers: Vec<LocalPolygon>,
}

impl ArvoLanes {
    /// The batched form of `sampler` (Arvo's map over its fan) for emitter `e` seen
    /// from `p` with receiver normal `n`, or `None` where the plain forms are not known
    /// to be accurate (see the module doc) or a blocker is not a polygon.
    #[must_use]
    pub fn new(
        sampler: &SolidAnglePolygon,
        e: &PreparedEmitter,
        p: DVec3,
        n: DVec3,
    ) -> Option<Self> {
        let plane = e.emitter.shape().normal()?;
        let (triangles, cdf) = sampler.pieces();
        let first = e.emitter.shape().polygon_vertices()?.first().copied()?;
        // The polygon's normal turned toward its plane from P.
        let toward = if plane.dot(first - p) >= 0.0 {
            plane
        } else {
            -plane
        };
        let mut pieces = Vec::with_capacity(triangles.len());
        for (k, t) in triangles.iter().enumerate() {
            let ([a, b, c_perp], [alpha, cos_alpha, sin_alpha, cos_c, area]) =
                t.arvo_constants()?;
            let elevation = t
                .vertices()
                .iter()
                .map(|v| v.dot(toward))
                .fold(f64::INFINITY, f64::min);
            if !(elevation >= MIN_ELEVATION) {
                return None;
            }
            let lo = if k == 0 { 0.0 } else { cdf[k - 1] };
            let width = cdf[k] - lo;
            let inv_width = if width > 0.0 { 1.0 / width } else { 0.0 };
            pieces.push(Piece {
                a,
                b,
                c_perp,
                alpha,
                cos_alpha,
                sin_alpha,
                sin_alpha_cos_c: sin_alpha * cos_c,
                area,
                lo,
                inv_width,
            });
        }
        if pieces.is_empty() {
            return None;
        }
        let (emitter, blockers) = LocalPolygon::world_tests(e)?;
        let weight = e.emitter.radiance() * sampler.solid_angle();
        weight.is_finite().then(|| Self {
            bounds: cdf[..cdf.len() - 1].to_vec(),
            pieces,
            normal: n,
            weight,
            emitter,
            blockers,
        })
    }

    /// The directions of four samples with points `u` (unit to rounding), lane-major
    /// per step so that each step's four lanes are computed together.
    #[inline]
    fn directions(&self, u: &[[f64; 2]; 4]) -> Lanes3 {
        let last = self.pieces.len() - 1;
        // Gather each lane's triangle into lanes (the one data-dependent step).
        let pick: [&Piece; 4] = std::array::from_fn(|j| {
            let k = self
                .bounds
                .iter()
                .map(|&c| usize::from(c <= u[j][0]))
                .sum::<usize>();
            &self.pieces[k.min(last)]
        });
        let field = |f: fn(&Piece) -> f64| -> [f64; 4] { std::array::from_fn(|j| f(pick[j])) };
        let vec3 = |f: fn(&Piece) -> DVec3| -> Lanes3 {
            let v: [DVec3; 4] = std::array::from_fn(|j| f(pick[j]));
            [
                std::array::from_fn(|j| v[j].x),
                std::array::from_fn(|j| v[j].y),
                std::array::from_fn(|j| v[j].z),
            ]
        };
        let (lo, inv_width, area) = (field(|p| p.lo), field(|p| p.inv_width), field(|p| p.area));
        let (alpha, cos_alpha) = (field(|p| p.alpha), field(|p| p.cos_alpha));
        let (sin_alpha, sacc) = (field(|p| p.sin_alpha), field(|p| p.sin_alpha_cos_c));
        let (a, b, cp) = (vec3(|p| p.a), vec3(|p| p.b), vec3(|p| p.c_perp));
        let mut q = [0.0; 4];
        for j in 0..4 {
            let t = ((u[j][0] - lo[j]) * inv_width[j]).clamp(0.0, 1.0);
            // t Ωₖ − α ∈ (−π, 2π): in turns, moved into [0, 1) by one select.
            let turns = (t * area[j] - alpha[j]) * (1.0 / TAU);
            let turns = if turns < 0.0 { turns + 1.0 } else { turns };
            let (s, c) = trig::sin_cos_turns(turns);
            let uu = c - cos_alpha[j];
            let v = s + sacc[j];
            let qj = ((v * c - uu * s) * cos_alpha[j] - v) / ((v * s + uu * c) * sin_alpha[j]);
            q[j] = if qj.is_finite() {
                qj.clamp(-1.0, 1.0)
            } else {
                1.0
            };
        }
        // C′ = qA + √(1 − q²) C⊥, then ω along the arc from B to C′: component arrays,
        // one loop per step, so that each step runs on all four lanes.
        let sq: [f64; 4] = std::array::from_fn(|j| (1.0 - q[j] * q[j]).max(0.0).sqrt());
        let mut ch: Lanes3 = [[0.0; 4]; 3];
        for i in 0..3 {
            for j in 0..4 {
                ch[i][j] = q[j] * a[i][j] + sq[j] * cp[i][j];
            }
        }
        let cb: [f64; 4] =
            std::array::from_fn(|j| ch[0][j] * b[0][j] + ch[1][j] * b[1][j] + ch[2][j] * b[2][j]);
        let mut w: Lanes3 = [[0.0; 4]; 3];
        for i in 0..3 {
            for j in 0..4 {
                w[i][j] = ch[i][j] - cb[j] * b[i][j];
            }
        }
        let ww: [f64; 4] =
            std::array::from_fn(|j| w[0][j] * w[0][j] + w[1][j] * w[1][j] + w[2][j] * w[2][j]);
        let m: [f64; 4] = std::array::from_fn(|j| u[j][1] * (1.0 - cb[j]));
        // √(m(2 − m)) / |w| (0 where w = 0: then m = 0 too and ω = B).
        let scale: [f64; 4] = std::array::from_fn(|j| {
            let r = ((m[j] * (2.0 - m[j])).max(0.0) / ww[j]).sqrt();
            if ww[j] > 0.0 { r } else { 0.0 }
        });
        let mut d: Lanes3 = [[0.0; 4]; 3];
        for i in 0..3 {
            for j in 0..4 {
                d[i][j] = (1.0 - m[j]) * b[i][j] + scale[j] * w[i][j];
            }
        }
        d
    }

    /// The contributions of four samples with points `u`.
    #[inline]
    #[must_use]
    pub fn lanes(&self, u: &[[f64; 2]; 4]) -> [f64; 4] {
        let d = self.directions(u);
        let n = self.normal;
        let mut v = [0.0; 4];
        for j in 0..4 {
            let ci = n.x * d[0][j] + n.y * d[1][j] + n.z * d[2][j];
            v[j] = if ci > 0.0 { self.weight * ci } else { 0.0 };
        }
        super::hide_blocked(&mut v, &d, &self.emitter, &self.blockers);
        v
    }
}

impl super::EmitterLanes for ArvoLanes {
    fn lanes(&self, u: &[[f64; 2]; 4]) -> [f64; 4] {
        Self::lanes(self, u)
    }
}
