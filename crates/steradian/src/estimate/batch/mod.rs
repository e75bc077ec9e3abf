//! The batched estimator path: the estimators of the table evaluated a block of
//! samples per call, four lanes at a time, from constants prepared once per (scene,
//! receiver).
//!
//! Each kernel is the scalar estimator's formula (`estimate::estimators`, the reference,
//! and what the teaching traces show) rearranged so that nothing is recomputed per sample:
//! hit tests are sign tests against edge planes prepared in the frame where the samples
//! are drawn, combined with `&` rather than early exits; constants such as Lₑ·A replace
//! a division by the pdf; sine and cosine come from fixed polynomials ([`trig`]). The
//! lanes are plain `[f64; 4]` arrays with selects, which LLVM turns into SIMD (AVX2
//! natively, simd128 in wasm) without any `unsafe` or target-specific code; the `wide`
//! crate was not used so that the core keeps its short dependency list and its
//! `forbid(unsafe_code)` reading of every line it runs.
//!
//! **Same bits everywhere, not the scalar bits.** The kernels use no fused multiply-add
//! and a fixed order of operations, so native and wasm32 give identical results. They
//! are not bit-identical to the scalar path: the polynomial sin/cos differ from `libm`'s
//! by a few ulps, and cosθ/pdf is formed as 2πz or π rather than by a division. Both
//! paths compute the same estimator (the same points map to the same directions up to
//! rounding); tests check each is unbiased against closed forms and that they agree
//! sample by sample to ~1e-14 relative.
//!
//! **Fast where well-conditioned, robust otherwise.** A kernel is built only when the
//! prepared constants show its plain formula is accurate (order-of-magnitude bounds
//! on the coordinates and distances, checked once per (scene, receiver)); otherwise, and
//! for any scene a kernel does not cover (a sky, disks, spheres, polygons with other
//! blockers), the estimator keeps the scalar robust path.

pub mod area;
pub mod arvo;
pub mod hemisphere;
pub mod mis;
pub mod rectangle;
pub mod trig;

/// The batched kernel of a light estimator.
#[derive(Debug, Clone)]
pub enum LightBlock {
    /// Uniform area sampling of rectangles and triangles.
    Area(area::AreaBlock),
    /// Solid-angle sampling of rectangles (Ureña et al. 2013).
    Rectangles(rectangle::RectangleBlock),
    /// Arvo's (1995) map over the fans of triangles of polygon emitters.
    Arvo(EmitterBlock<arvo::ArvoLanes>),
}

impl crate::estimate::runs::BlockKernel for LightBlock {
    fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64 {
        Self::sample_block(self, pts, out)
    }
}

impl crate::estimate::runs::BlockKernel for hemisphere::HemisphereBlock {
    fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64 {
        Self::sample_block(self, pts, out)
    }
}

impl crate::estimate::runs::BlockKernel for mis::MisBlock {
    fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64 {
        Self::sample_block(self, pts, out)
    }
}

impl LightBlock {
    /// Writes the contributions of `out.len()` samples from the dimension-major points
    /// `pts` and returns the number of zero-pdf samples.
    pub fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64 {
        match self {
            Self::Area(a) => a.sample_block(pts, out),
            Self::Rectangles(r) => r.sample_block(pts, out),
            Self::Arvo(a) => a.sample_block(pts, out),
        }
    }
}

/// One emitter's batched kernel: four samples' contributions from their points.
pub trait EmitterLanes {
    /// f/p of four samples with 2-D points `u` (0 where the sample sends no light).
    fn lanes(&self, u: &[[f64; 2]; 4]) -> [f64; 4];
}

/// A direction estimator of a scene batched emitter by emitter: one kernel `L` per
/// emitter that can send light to P, each reading its own dimension of points; the
/// contributions of a sample are summed over the emitters. No sample has a zero pdf.
#[derive(Debug, Clone)]
pub struct EmitterBlock<L> {
    dims: usize,
    emitters: Vec<(usize, L)>,
}

impl<L: EmitterLanes> EmitterBlock<L> {
    /// The block of `emitters` (each with the dimension of points it reads) for a
    /// sample of `dims` dimensions.
    #[must_use]
    pub fn new(dims: usize, emitters: Vec<(usize, L)>) -> Self {
        Self { dims, emitters }
    }

    /// Writes the contributions of `out.len()` samples from points `pts` laid out
    /// dimension-major (`pts[d * out.len() + k]`); returns 0 (no zero-pdf sample).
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

use crate::estimate::prepared::{HitTest, PreparedEmitter};
use crate::sampling::Frame;
use glam::DVec3;

/// Four lanes of 3-D vectors, component-major: `v[c][j]` is component c of lane j.
pub type Lanes3 = [[f64; 4]; 3];

/// A convex polygon's ray test from P in some frame: ω (any positive length) meets the
/// polygon's pyramid iff mᵢ·ω ≥ 0 for every edge-plane normal mᵢ; its plane is at
/// signed distance h along the unit normal n.
#[derive(Debug, Clone)]
pub struct LocalPolygon {
    edges: Vec<DVec3>,
    normal: DVec3,
    height: f64,
}

impl LocalPolygon {
    /// The polygon test of `hit` in `frame`'s local coordinates (the identity frame
    /// keeps world coordinates); `None` for a non-polygon test.
    #[must_use]
    pub fn new(hit: &HitTest, frame: &Frame) -> Option<Self> {
        match hit {
            HitTest::Polygon {
                edge_normals,
                normal,
                height,
            } => Some(Self {
                edges: edge_normals.iter().map(|m| frame.to_local(*m)).collect(),
                normal: frame.to_local(*normal),
                height: *height,
            }),
            _ => None,
        }
    }

    /// The ray tests of emitter `e` and of the shapes that can hide it, in world
    /// coordinates; `None` when one of them is not a polygon.
    #[must_use]
    pub fn world_tests(e: &PreparedEmitter) -> Option<(Self, Vec<Self>)> {
        let identity = Frame {
            t: DVec3::X,
            b: DVec3::Y,
            n: DVec3::Z,
        };
        let blockers = e
            .blockers
            .iter()
            .map(|b| Self::new(b, &identity))
            .collect::<Option<Vec<_>>>()?;
        Some((Self::new(&e.hit, &identity)?, blockers))
    }

    /// Whether each lane's direction meets the polygon (all edge tests ≥ 0).
    #[must_use]
    #[inline]
    pub fn inside(&self, d: &Lanes3) -> [bool; 4] {
        let mut hit = [true; 4];
        for m in &self.edges {
            for j in 0..4 {
                hit[j] &= m.x * d[0][j] + m.y * d[1][j] + m.z * d[2][j] >= 0.0;
            }
        }
        hit
    }

    /// Of the lanes whose direction meets the polygon (`inside`), those where none of
    /// `blockers` is nearer along it: the polygon is seen there.
    #[must_use]
    #[inline]
    pub fn seen(&self, inside: [bool; 4], d: &Lanes3, blockers: &[Self]) -> [bool; 4] {
        let mut seen = inside;
        if !blockers.is_empty() {
            let t = self.depth(d);
            for b in blockers {
                let hb = b.inside(d);
                let tb = b.depth(d);
                for j in 0..4 {
                    seen[j] &= !(hb[j] && tb[j] < t[j]);
                }
            }
        }
        seen
    }

    /// n·d per lane.
    #[must_use]
    #[inline]
    pub fn along_normal(&self, d: &Lanes3) -> [f64; 4] {
        let n = self.normal;
        std::array::from_fn(|j| n.x * d[0][j] + n.y * d[1][j] + n.z * d[2][j])
    }

    /// The distance h / (n·ω) along each lane's unit direction to the polygon's plane.
    #[must_use]
    #[inline]
    pub fn depth(&self, d: &Lanes3) -> [f64; 4] {
        let dn = self.along_normal(d);
        dn.map(|x| self.height / x)
    }

    /// |h| and the normal turned toward the plane's far side from P, sign(h)·n: for ω in
    /// the pyramid the plane is beyond the segment P → P + ω iff |h| ≥ sign(h)·n·ω.
    #[must_use]
    pub fn facing(&self) -> (f64, DVec3) {
        let s = if self.height > 0.0 { 1.0 } else { -1.0 };
        (self.height.abs(), s * self.normal)
    }
}

/// Zeroes the lanes of `v` whose direction `d` meets one of the `blockers` nearer than
/// the `emitter`'s plane (all in the same frame as `d`, any positive length of `d`).
#[inline]
pub fn hide_blocked(
    v: &mut [f64; 4],
    d: &Lanes3,
    emitter: &LocalPolygon,
    blockers: &[LocalPolygon],
) {
    if blockers.is_empty() {
        return;
    }
    let t = emitter.depth(d);
    for b in blockers {
        let inside = b.inside(d);
        let tb = b.depth(d);
        for j in 0..4 {
            if inside[j] && tb[j] < t[j] {
                v[j] = 0.0;
            }
        }
    }
}

/// Runs `f` over the points `u` four at a time (the last group padded with copies of
/// the last point, whose outputs are dropped): `f` writes four contributions and
/// returns which of them had a zero pdf. Returns the number of zero-pdf samples.
pub fn group_points<F>(u: &[[f64; 2]], out: &mut [f64], mut f: F) -> u64
where
    F: FnMut(&[[f64; 2]; 4], &mut [f64; 4]) -> [bool; 4],
{
    let len = out.len().min(u.len());
    let mut zero = 0;
    let mut k = 0;
    while k + 4 <= len {
        let p = [u[k], u[k + 1], u[k + 2], u[k + 3]];
        let mut o = [0.0; 4];
        let z = f(&p, &mut o);
        out[k..k + 4].copy_from_slice(&o);
        zero += z.iter().map(|b| u64::from(*b)).sum::<u64>();
        k += 4;
    }
    if k < len {
        let last = u[len - 1];
        let p: [[f64; 2]; 4] = std::array::from_fn(|j| if k + j < len { u[k + j] } else { last });
        let mut o = [0.0; 4];
        let z = f(&p, &mut o);
        let n = len - k;
        out[k..len].copy_from_slice(&o[..n]);
        zero += z[..n].iter().map(|b| u64::from(*b)).sum::<u64>();
    }
    zero
}
