//! The batched hemisphere estimators: uniform and cosine directions, four lanes at a
//! time, against the emitters' edge planes in the receiver's local frame.
//!
//! E ≈ Σₑ Lₑ Vₑ(ω) cosθ / pdf(ω): for uniform directions (z = u₀, φ = 2πu₁)
//! cosθ / pdf = 2π z; for cosine directions (the concentric map lifted, Malley)
//! cosθ / pdf = π, and a direction on the horizon (z = 0, pdf 0) is a zero-pdf sample.
//! Vₑ(ω) is 1 where ω is inside every edge plane of emitter e (one sign test per edge,
//! combined with `&`, no early exit) and no blocker (a shape whose cone overlaps e's) is
//! nearer along ω there: the blocker's plane distance hᵦ/(ω·nᵦ) below e's.
use super::{LocalPolygon, group_points};
use crate::estimate::prepared::{HitTest, PreparedScene};
use crate::sampling::Frame;
use std::f64::consts::{FRAC_PI_4, PI, TAU};

/// The direction warp of a batched hemisphere estimator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HemisphereWarp {
    /// z = u₀, φ = 2πu₁ (pdf 1/(2π)).
    Uniform,
    /// The concentric disk map lifted to the hemisphere (pdf cosθ/π).
    Cosine,
}

/// One emitter seen from P, in the receiver's frame.
#[derive(Debug, Clone)]
struct Seen {
    polygon: LocalPolygon,
    radiance: f64,
    blockers: Vec<LocalPolygon>,
}

/// A hemisphere estimator prepared for one (scene, receiver), batched.
#[derive(Debug, Clone)]
pub struct HemisphereBlock {
    warp: HemisphereWarp,
    emitters: Vec<Seen>,
}

impl HemisphereBlock {
    /// The batched form of the hemisphere estimator of `scene` with `warp`, or `None`
    /// where it has none (a sky, an emitter or blocker that is not a polygon): the
    /// scalar estimator then runs.
    #[must_use]
    pub fn new(scene: &PreparedScene, frame: &Frame, warp: HemisphereWarp) -> Option<Self> {
        if scene.sky.is_some() {
            return None;
        }
        let mut emitters = Vec::new();
        for e in &scene.emitters {
            if !e.faces_p || matches!(e.hit, HitTest::Never) {
                continue;
            }
            let polygon = LocalPolygon::new(&e.hit, frame)?;
            let blockers = e
                .blockers
                .iter()
                .map(|b| LocalPolygon::new(b, frame))
                .collect::<Option<Vec<_>>>()?;
            emitters.push(Seen {
                polygon,
                radiance: e.emitter.radiance(),
                blockers,
            });
        }
        Some(Self { warp, emitters })
    }

    /// Writes the contributions of the samples of points `u` (one 2-D point each) into
    /// `out` and returns the number of zero-pdf samples.
    pub fn sample_block(&self, u: &[[f64; 2]], out: &mut [f64]) -> u64 {
        group_points(u, out, |p, o| {
            let (d, weight) = match self.warp {
                HemisphereWarp::Uniform => uniform(p),
                HemisphereWarp::Cosine => cosine(p),
            };
            let mut l = [0.0; 4];
            for e in &self.emitters {
                let hit = e.polygon.seen(e.polygon.inside(&d), &d, &e.blockers);
                for j in 0..4 {
                    l[j] += if hit[j] { e.radiance } else { 0.0 };
                }
            }
            let cosine = self.warp == HemisphereWarp::Cosine;
            let mut zero = [false; 4];
            for j in 0..4 {
                o[j] = l[j] * weight[j];
                zero[j] = cosine && weight[j] == 0.0;
            }
            zero
        })
    }
}

/// Four uniform directions and their cosθ / pdf = 2π z.
#[inline]
fn uniform(u: &[[f64; 2]; 4]) -> ([[f64; 4]; 3], [f64; 4]) {
    let mut d = [[0.0; 4]; 3];
    let mut w = [0.0; 4];
    for j in 0..4 {
        let z = u[j][0];
        let r = ((1.0 - z) * (1.0 + z)).max(0.0).sqrt();
        let (s, c) = super::trig::sin_cos_turns(u[j][1]);
        d[0][j] = r * c;
        d[1][j] = r * s;
        d[2][j] = z;
        w[j] = TAU * z;
    }
    (d, w)
}

/// Four cosine directions (Shirley–Chiu concentric map, lifted) and cosθ / pdf = π
/// (0 on the horizon, where the pdf is 0).
#[inline]
pub(super) fn cosine(u: &[[f64; 2]; 4]) -> ([[f64; 4]; 3], [f64; 4]) {
    let mut d = [[0.0; 4]; 3];
    let mut w = [0.0; 4];
    for j in 0..4 {
        let a = 2.0 * u[j][0] - 1.0;
        let b = 2.0 * u[j][1] - 1.0;
        // |a| > |b|: r = a, θ = π/4·(b/a); else r = b, θ = π/2 − π/4·(a/b);
        // cos(π/2 − φ) = sin φ, so one quarter polynomial serves both.
        let wide = a.abs() > b.abs();
        let (r, num) = if wide { (a, b) } else { (b, a) };
        let den = if r == 0.0 { 1.0 } else { r };
        let (s, c) = super::trig::sin_cos_quarter(FRAC_PI_4 * (num / den));
        let (x, y) = if wide { (c, s) } else { (s, c) };
        d[0][j] = r * x;
        d[1][j] = r * y;
        let ra = r.abs();
        let z = ((1.0 - ra) * (1.0 + ra)).max(0.0).sqrt();
        d[2][j] = z;
        w[j] = if z > 0.0 { PI } else { 0.0 };
    }
    (d, w)
}
