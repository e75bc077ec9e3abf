//! A scene prepared for one receiver point: per-shape ray tests and, where shapes overlap
//! as seen from P, the short lists of shapes that can hide them.
//!
//! The integrand of every estimator is the radiance seen from P in direction ω times
//! cosθᵢ = n·ω clipped at 0. Along ω only the nearest surface counts: an emitter whose
//! emitting side faces P gives its Lₑ, an occluder or an emitter's back gives 0, and the
//! sky L_sky(ω) counts only where ω hits nothing ([`crate::visibility`]'s model). Every shape is bounded once by
//! a cone from P (axis, half-angle); a shape can hide another only where their cones
//! overlap, so each emitter keeps the ray tests of the shapes whose cones overlap its own
//! (`blockers`), and the sky those overlapping its cone. Where nothing overlaps the lists
//! are empty and each estimate is bit for bit the sum of the parts.
use crate::math::Portable as _;

use crate::geometry::{Receiver, Shape};
use crate::radiometry::{Emitter, Sky, SkyModel};
use crate::scene::Scene;
use glam::DVec3;
use std::f64::consts::{FRAC_PI_2, PI};

/// How one shape is tested against a ray from P.
#[derive(Debug, Clone, PartialEq)]
pub enum HitTest {
    /// A convex polygon seen from P: ω hits it iff ω·mᵢ ≥ 0 for every edge plane
    /// normal mᵢ = ±vᵢ × vᵢ₊₁ (vertices relative to P, the sign chosen so that the
    /// pyramid over the polygon is the side where all are ≥ 0).
    Polygon {
        /// Edge plane normals (not normalised).
        edge_normals: Vec<DVec3>,
        /// The shape's unit normal.
        normal: DVec3,
        /// h = (v₀ − P)·normal, the signed distance of the plane from P (length unit);
        /// the ray meets the plane at t = h / (ω·normal).
        height: f64,
    },
    /// A disk: plane intersection then distance to the centre.
    Disk {
        /// Centre − P.
        center: DVec3,
        /// Unit normal.
        normal: DVec3,
        /// R².
        radius2: f64,
    },
    /// A sphere seen from outside: ω hits iff ω·c > 0 and |ω × c|² ≤ R², c = centre − P.
    Sphere {
        /// Centre − P.
        center: DVec3,
        /// R².
        radius2: f64,
    },
    /// P lies in the plane of a planar shape: no direction hits it.
    Never,
}

impl HitTest {
    /// The ray test of `shape` from `p`.
    #[must_use]
    pub fn new(p: DVec3, shape: &Shape) -> Self {
        match shape {
            Shape::Sphere(s) => Self::Sphere {
                center: s.center() - p,
                radius2: s.radius() * s.radius(),
            },
            Shape::Disk(d) => {
                let c = d.center() - p;
                if c.dot(d.normal()) == 0.0 {
                    Self::Never
                } else {
                    Self::Disk {
                        center: c,
                        normal: d.normal(),
                        radius2: d.radius() * d.radius(),
                    }
                }
            }
            shape => {
                let normal = shape.normal().unwrap_or(DVec3::Z);
                let verts: Vec<DVec3> = shape
                    .polygon_vertices()
                    .unwrap_or_default()
                    .into_iter()
                    .map(|v| v - p)
                    .collect();
                let h = verts.first().map_or(0.0, |v0| v0.dot(normal));
                if h == 0.0 {
                    return Self::Never;
                }
                // ω·(vᵢ × vᵢ₊₁) has the sign of h = v₀·n for ω inside the pyramid over
                // the polygon (the triple products add up to 2·area·h): flip the edge
                // normals on the front side so that "inside" is always "all ≥ 0".
                let sign = if h > 0.0 { 1.0 } else { -1.0 };
                let n = verts.len();
                let edge_normals = (0..n)
                    .map(|i| sign * verts[i].cross(verts[(i + 1) % n] - verts[i]))
                    .collect();
                Self::Polygon {
                    edge_normals,
                    normal,
                    height: h,
                }
            }
        }
    }

    /// Whether the unit direction ω from P hits the shape.
    #[must_use]
    pub fn hits(&self, w: DVec3) -> bool {
        match self {
            Self::Polygon { edge_normals, .. } => edge_normals.iter().all(|m| w.dot(*m) >= 0.0),
            Self::Disk {
                center,
                normal,
                radius2,
            } => {
                let dn = w.dot(*normal);
                if dn == 0.0 {
                    return false;
                }
                let t = center.dot(*normal) / dn;
                t > 0.0 && (w * t - *center).length_squared() <= *radius2
            }
            Self::Sphere { center, radius2 } => {
                w.dot(*center) > 0.0 && w.cross(*center).length_squared() <= *radius2
            }
            Self::Never => false,
        }
    }

    /// The distance t (length unit) along the unit ray P + tω to the shape's plane (planar
    /// shapes, +∞ when ω is parallel to it) or to the near side of its sphere (the
    /// closest approach when ω misses), whether or not ω hits the shape itself.
    #[must_use]
    pub fn depth(&self, w: DVec3) -> f64 {
        match self {
            Self::Polygon { normal, height, .. } => height / w.dot(*normal),
            Self::Disk { center, normal, .. } => center.dot(*normal) / w.dot(*normal),
            Self::Sphere { center, radius2 } => {
                let along = w.dot(*center);
                along
                    - (radius2 - w.cross(*center).length_squared())
                        .max(0.0)
                        .sqrt()
            }
            Self::Never => f64::INFINITY,
        }
    }

    /// True when the unit ray from P meets the shape strictly nearer than `t`
    /// (a shadow test of the segment from P to the point at distance `t` along ω).
    #[must_use]
    pub fn blocks(&self, w: DVec3, t: f64) -> bool {
        self.hits(w) && self.depth(w) < t
    }

    /// A cone from P that contains every direction hitting the shape, as (unit axis,
    /// half-angle in [0, π]); half-angle π is "every direction".
    fn bounding_cone(&self, p: DVec3, shape: &Shape) -> (DVec3, f64) {
        let all = (DVec3::Z, PI);
        match (self, shape) {
            (Self::Never, _) => (DVec3::Z, 0.0),
            (Self::Sphere { center, radius2 }, _) => sphere_cone(*center, radius2.sqrt(), None),
            (
                Self::Disk {
                    center,
                    normal,
                    radius2,
                },
                _,
            ) => sphere_cone(*center, radius2.sqrt(), Some(*normal)),
            (Self::Polygon { normal, height, .. }, shape) => {
                let side = if *height > 0.0 { *normal } else { -*normal };
                let verts = shape.polygon_vertices().unwrap_or_default();
                let units: Vec<DVec3> = verts
                    .iter()
                    .filter_map(|v| crate::geometry::try_unit(*v - p))
                    .collect();
                let Some(axis) = crate::geometry::try_unit(units.iter().copied().sum()) else {
                    return all;
                };
                let half = units.iter().map(|u| angle(axis, *u)).fold(0.0, f64::max);
                // Spherically convex bound only below π/2; otherwise the open half space
                // of directions on the plane's side.
                if half < FRAC_PI_2 - 1e-6 {
                    (axis, half)
                } else {
                    (side, FRAC_PI_2)
                }
            }
        }
    }
}

/// The angle between two unit vectors, atan2(|a×b|, a·b) ∈ [0, π].
fn angle(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2_p(a.dot(b))
}

/// The cone from P of a ball of radius `r` about `c` (relative to P): half-angle
/// asin(r/|c|) = atan2(r, √(|c|² − r²)); when P is inside the ball, the half space on
/// the side of `plane_normal` (a disk) or every direction.
fn sphere_cone(c: DVec3, r: f64, plane_normal: Option<DVec3>) -> (DVec3, f64) {
    let d = c.length();
    if d > r {
        let axis = c / d;
        return (axis, r.atan2_p(((d - r) * (d + r)).sqrt()));
    }
    match plane_normal {
        Some(n) if c.dot(n) > 0.0 => (n, FRAC_PI_2),
        Some(n) => (-n, FRAC_PI_2),
        None => (DVec3::Z, PI),
    }
}

/// Whether two cones (axis, half-angle) share a direction (with a margin of 1e-9 rad, so
/// that a rounding error can only add a pair, never drop one).
fn cones_overlap(a: (DVec3, f64), b: (DVec3, f64)) -> bool {
    a.1 + b.1 >= PI || angle(a.0, b.0) <= a.1 + b.1 + 1e-9
}

/// One emitter prepared for P.
#[derive(Debug, Clone, PartialEq)]
pub struct PreparedEmitter {
    /// The emitter as given.
    pub emitter: Emitter,
    /// Its ray test from P.
    pub hit: HitTest,
    /// True when this emitter can send light to P at all (a one-sided emitter seen from
    /// its back sends none).
    pub faces_p: bool,
    /// The ray tests of the other shapes (emitters and occluders) whose cones from P
    /// overlap this emitter's: the only shapes that can hide part of it. Empty when
    /// nothing overlaps it (or visibility is off).
    pub blockers: Vec<HitTest>,
}

impl PreparedEmitter {
    /// Prepares `emitter` for rays from `p`, with no blockers.
    #[must_use]
    pub fn new(p: DVec3, emitter: &Emitter) -> Self {
        let hit = HitTest::new(p, emitter.shape());
        let faces_p = match (&hit, emitter.shape()) {
            (HitTest::Never, _) => false,
            (_, Shape::Sphere(_)) => true,
            (HitTest::Disk { center, normal, .. }, _) => {
                emitter.two_sided() || center.dot(*normal) < 0.0
            }
            (HitTest::Polygon { height, .. }, _) => emitter.two_sided() || *height < 0.0,
            _ => false,
        };
        Self {
            emitter: emitter.clone(),
            hit,
            faces_p,
            blockers: Vec::new(),
        }
    }

    /// Whether the unit direction ω from P hits the emitter (ignoring which side emits
    /// and what is in front).
    #[must_use]
    pub fn hits(&self, w: DVec3) -> bool {
        self.hit.hits(w)
    }

    /// True when no blocker meets the unit ray ω strictly nearer than distance `t`
    /// (V(P, P + tω) = 1).
    #[must_use]
    pub fn unblocked(&self, w: DVec3, t: f64) -> bool {
        self.blockers.iter().all(|b| !b.blocks(w, t))
    }

    /// True when ω hits this emitter and nothing nearer hides it there.
    #[must_use]
    pub fn visible(&self, w: DVec3) -> bool {
        self.hits(w) && (self.blockers.is_empty() || self.unblocked(w, self.hit.depth(w)))
    }

    /// The radiance this emitter sends to P along −ω: Lₑ if ω hits it, nothing nearer
    /// hides it there and its emitting side faces P; else 0 (W m⁻² sr⁻¹).
    #[must_use]
    pub fn radiance(&self, w: DVec3) -> f64 {
        if self.faces_p && self.visible(w) {
            self.emitter.radiance()
        } else {
            0.0
        }
    }
}

/// A scene prepared for its receiver.
#[derive(Debug, Clone, PartialEq)]
pub struct PreparedScene {
    /// The receiver.
    pub receiver: Receiver,
    /// The sky, if any.
    pub sky: Option<Sky>,
    /// The emitters, prepared.
    pub emitters: Vec<PreparedEmitter>,
    /// The ray tests of the occluders (opaque shapes that emit nothing).
    pub occluders: Vec<HitTest>,
    /// The ray tests of the shapes whose cones overlap the sky's (above the horizon, or
    /// the cap): the sky counts only in directions none of them hits.
    pub sky_blockers: Vec<HitTest>,
}

impl PreparedScene {
    /// Prepares `scene` for rays from its receiver point, with visibility: along each
    /// direction only the nearest surface counts.
    #[must_use]
    pub fn new(scene: &Scene) -> Self {
        let mut s = Self::unoccluded(scene);
        let p = scene.receiver().point();
        let n = scene.receiver().normal();
        // Every shape with its ray test and cone; shapes wholly below the horizon hide
        // nothing that counts (directions there contribute 0).
        let upper = (n, FRAC_PI_2);
        // The ray tests `unoccluded` made, in the same order (emitters, then occluders).
        let tests = s.emitters.iter().map(|e| &e.hit).chain(&s.occluders);
        let shapes: Vec<(usize, HitTest, (DVec3, f64))> = scene
            .emitters()
            .iter()
            .map(Emitter::shape)
            .chain(scene.occluders())
            .zip(tests)
            .enumerate()
            .filter_map(|(i, (shape, hit))| {
                if matches!(hit, HitTest::Never) {
                    return None;
                }
                let cone = hit.bounding_cone(p, shape);
                cones_overlap(cone, upper).then(|| (i, hit.clone(), cone))
            })
            .collect();
        let cone_of = |i: usize| shapes.iter().find(|(j, ..)| *j == i).map(|(_, _, c)| *c);
        for (i, e) in s.emitters.iter_mut().enumerate() {
            let Some(cone) = cone_of(i).filter(|_| e.faces_p) else {
                continue;
            };
            e.blockers = shapes
                .iter()
                .filter(|(j, _, c)| *j != i && cones_overlap(cone, *c))
                .map(|(_, h, _)| h.clone())
                .collect();
        }
        if let Some(sky) = s.sky {
            let cone = match sky.model() {
                SkyModel::Cap { half_angle } => (n, half_angle),
                SkyModel::Uniform | SkyModel::CosTheta => upper,
            };
            s.sky_blockers = shapes
                .iter()
                .filter(|(_, _, c)| cones_overlap(cone, *c))
                .map(|(_, h, _)| h.clone())
                .collect();
        }
        s
    }

    /// Prepares `scene` as the sum of its parts: every emitter seen whole and the whole
    /// sky, as if nothing hid anything (occluders ignored). This is the lecture's area
    /// form without V(P, x), the `area-no-visibility` estimator's deliberate mistake.
    #[must_use]
    pub fn unoccluded(scene: &Scene) -> Self {
        let p = scene.receiver().point();
        Self {
            receiver: *scene.receiver(),
            sky: scene.sky().copied(),
            emitters: scene
                .emitters()
                .iter()
                .map(|e| PreparedEmitter::new(p, e))
                .collect(),
            occluders: scene
                .occluders()
                .iter()
                .map(|o| HitTest::new(p, o))
                .collect(),
            sky_blockers: Vec::new(),
        }
    }

    /// True when some shape's cone overlaps another's or the sky's (visibility tests
    /// are then made); false when the scene is the sum of its parts as seen from P.
    #[must_use]
    pub fn has_overlaps(&self) -> bool {
        !self.sky_blockers.is_empty() || self.emitters.iter().any(|e| !e.blockers.is_empty())
    }

    /// Sky radiance in a direction with cosθ = `cos_theta` from the receiver normal
    /// (0 below the horizon), ignoring what hides it.
    #[must_use]
    pub fn sky_radiance(&self, cos_theta: f64) -> f64 {
        match self.sky {
            Some(sky) if cos_theta > 0.0 => match sky.model() {
                SkyModel::Uniform => sky.radiance(),
                SkyModel::CosTheta => sky.radiance() * cos_theta,
                SkyModel::Cap { half_angle } => {
                    if cos_theta > half_angle.cos_p() {
                        sky.radiance()
                    } else {
                        0.0
                    }
                }
            },
            _ => 0.0,
        }
    }

    /// True when the unit direction ω escapes every shape that can hide the sky.
    #[must_use]
    pub fn sky_visible(&self, w: DVec3) -> bool {
        self.sky_blockers.iter().all(|b| !b.hits(w))
    }

    /// The visible sky radiance in world direction ω whose cosθ is `cos_theta`:
    /// [`Self::sky_radiance`] where ω escapes every shape, else 0.
    #[must_use]
    pub fn visible_sky_radiance(&self, w: DVec3, cos_theta: f64) -> f64 {
        let l = self.sky_radiance(cos_theta);
        if l > 0.0 && !self.sky_visible(w) {
            0.0
        } else {
            l
        }
    }

    /// The index of the emitter nearest to P along ω, if the nearest surface hit is an
    /// emitter's (an occluder in front, or nothing hit, gives `None`).
    #[must_use]
    pub fn nearest_emitter(&self, w: DVec3) -> Option<usize> {
        let mut best: Option<(f64, Option<usize>)> = None;
        let tests = self
            .emitters
            .iter()
            .enumerate()
            .map(|(i, e)| (Some(i), &e.hit))
            .chain(self.occluders.iter().map(|h| (None, h)));
        for (i, h) in tests {
            if h.hits(w) {
                let t = h.depth(w);
                if best.is_none_or(|(b, _)| t < b) {
                    best = Some((t, i));
                }
            }
        }
        best.and_then(|(_, i)| i)
    }

    /// Total radiance reaching P from world direction ω (unit): the nearest surface's
    /// (an emitter facing P gives its Lₑ, anything else 0) or, where ω hits nothing, the
    /// sky's. Zero below the receiver's horizon is *not* applied here; multiply by
    /// max(0, n·ω).
    #[must_use]
    pub fn radiance(&self, w: DVec3) -> f64 {
        let cos = w.dot(self.receiver.normal());
        self.emitters.iter().map(|e| e.radiance(w)).sum::<f64>() + self.visible_sky_radiance(w, cos)
    }
}
