//! The batched area estimator: a uniform point on each planar emitter (rectangle or
//! triangle), four lanes at a time, with a shadow test of the segment P → x against
//! the polygons whose cones overlap the emitter's.
//!
//! Per emitter, with d = x − P = (o − P) + a e₁ + b e₂ (a, b from the same map as
//! `sampling::area::PlanarAreaSampler`): f/p = Lₑ A · max(0, n·d) |nₑ·d| / (d·d)²,
//! 0 where a one-sided emitter shows P its back (nₑ·d ≥ 0) or a blocker meets the
//! segment: d in the blocker's pyramid and its plane nearer than x, |hᵦ| < sign(hᵦ) nᵦ·d
//! (no normalisation, no square root, no division but the one by (d·d)²).
use super::{Lanes3, LocalPolygon};
use crate::estimate::prepared::PreparedScene;
use crate::geometry::Shape;
use crate::sampling::Frame;
use glam::DVec3;

/// Largest coordinate (relative to P) and smallest plane distance for which the plain
/// formula is used: then (d·d)² stays within [1e-240, 1e244] and Lₑ A G is finite.
const MAX_COORD: f64 = 1e60;
const MIN_HEIGHT: f64 = 1e-60;
const MAX_WEIGHT: f64 = 1e180;

#[derive(Debug, Clone)]
struct Planar {
    origin: DVec3,
    e1: DVec3,
    e2: DVec3,
    normal: DVec3,
    weight: f64,
    one_sided: bool,
    triangle: bool,
    faces_p: bool,
    blockers: Vec<(LocalPolygon, f64, DVec3)>,
}

/// The area estimator prepared for one (scene, receiver), batched.
#[derive(Debug, Clone)]
pub struct AreaBlock {
    normal: DVec3,
    emitters: Vec<Planar>,
}

impl AreaBlock {
    /// The batched area estimator of `scene`, or `None` where the plain formula is not
    /// known to be accurate or the scene has what the kernel does not cover (a sky, a
    /// disk, sphere or polygon emitter, a non-polygon blocker): the scalar robust
    /// estimator then runs.
    #[must_use]
    pub fn new(scene: &PreparedScene) -> Option<Self> {
        if scene.sky.is_some() {
            return None;
        }
        let p = scene.receiver.point();
        let identity = Frame {
            t: DVec3::X,
            b: DVec3::Y,
            n: DVec3::Z,
        };
        let mut emitters = Vec::new();
        for e in &scene.emitters {
            let (origin, e1, e2, normal, area, triangle) = match e.emitter.shape() {
                Shape::Rectangle(r) => {
                    let [e1, e2] = r.edges();
                    (r.corner(), e1, e2, r.normal(), r.area(), false)
                }
                Shape::Triangle(t) => {
                    let [a, b, c] = t.vertices();
                    (a, b - a, c - a, t.normal(), t.area(), true)
                }
                _ => return None,
            };
            let o = origin - p;
            let reach = [o, o + e1, o + e2, o + e1 + e2]
                .iter()
                .map(|v| v.abs().max_element())
                .fold(0.0, f64::max);
            let weight = e.emitter.radiance() * area;
            let conditioned = reach <= MAX_COORD
                && normal.dot(o).abs() >= MIN_HEIGHT
                && weight <= MAX_WEIGHT
                && weight.is_finite();
            if !conditioned {
                return None;
            }
            let blockers = e
                .blockers
                .iter()
                .map(|b| {
                    LocalPolygon::new(b, &identity).map(|l| {
                        let (h, n) = l.facing();
                        (l, h, n)
                    })
                })
                .collect::<Option<Vec<_>>>()?;
            emitters.push(Planar {
                origin: o,
                e1,
                e2,
                normal,
                weight,
                one_sided: !e.emitter.two_sided(),
                triangle,
                faces_p: e.faces_p,
                blockers,
            });
        }
        Some(Self {
            normal: scene.receiver.normal(),
            emitters,
        })
    }

    /// The number of 2-D points one sample takes (one per emitter).
    #[must_use]
    pub fn dims(&self) -> usize {
        self.emitters.len()
    }

    /// Writes the contributions of `out.len()` samples into `out` from points `pts`
    /// laid out dimension-major (`pts[i * out.len() + k]`: emitter i, sample k) and
    /// returns the number of zero-pdf samples (none: every planar point has pdf 1/A).
    pub fn sample_block(&self, pts: &[[f64; 2]], out: &mut [f64]) -> u64 {
        let len = out.len();
        out.fill(0.0);
        let mut k = 0;
        while k < len {
            let n = (len - k).min(4);
            let mut sum = [0.0; 4];
            for (i, e) in self.emitters.iter().enumerate() {
                if !e.faces_p {
                    continue;
                }
                let col = &pts[i * len + k..i * len + k + n];
                let u: [[f64; 2]; 4] = std::array::from_fn(|j| col[j.min(n - 1)]);
                let v = self.emitter_lanes(e, &u);
                for j in 0..4 {
                    sum[j] += v[j];
                }
            }
            out[k..k + n].copy_from_slice(&sum[..n]);
            k += n;
        }
        0
    }

    #[inline]
    fn emitter_lanes(&self, e: &Planar, u: &[[f64; 2]; 4]) -> [f64; 4] {
        let mut d: Lanes3 = [[0.0; 4]; 3];
        for j in 0..4 {
            let (a, b) = if e.triangle {
                let su = u[j][0].max(0.0).sqrt();
                let b1 = u[j][1] * su;
                (b1, su - b1)
            } else {
                (u[j][0], u[j][1])
            };
            d[0][j] = e.origin.x + a * e.e1.x + b * e.e2.x;
            d[1][j] = e.origin.y + a * e.e1.y + b * e.e2.y;
            d[2][j] = e.origin.z + a * e.e1.z + b * e.e2.z;
        }
        let n = self.normal;
        let m = e.normal;
        let mut v = [0.0; 4];
        for j in 0..4 {
            let (x, y, z) = (d[0][j], d[1][j], d[2][j]);
            let ci = (n.x * x + n.y * y + n.z * z).max(0.0);
            let co = m.x * x + m.y * y + m.z * z;
            let r2 = x * x + y * y + z * z;
            let g = ci * co.abs() / (r2 * r2);
            let back = e.one_sided && co >= 0.0;
            v[j] = if back { 0.0 } else { e.weight * g };
        }
        for (poly, h, nf) in &e.blockers {
            let inside = poly.inside(&d);
            for j in 0..4 {
                let nearer = *h < nf.x * d[0][j] + nf.y * d[1][j] + nf.z * d[2][j];
                if inside[j] && nearer {
                    v[j] = 0.0;
                }
            }
        }
        v
    }
}
