//! A scene prepared for one receiver point: per-emitter constants for fast ray tests,
//! so that a Monte Carlo sample costs a few dot products.
//!
//! The integrand of every estimator is the scene's radiance seen from P in direction ω,
//! L(ω) = Σₑ Lₑ·[ω hits e and e emits toward P] + L_sky(ω), times cosθᵢ = n·ω clipped at
//! 0. Emitters do not occlude each other or the sky: the scene is the sum of its parts,
//! exactly as the analytic reference [`crate::scene::Scene::evaluate`] sums them.
use crate::math::Portable as _;

use crate::geometry::{Receiver, Shape};
use crate::radiometry::{Emitter, Sky, SkyModel};
use crate::scene::Scene;
use glam::DVec3;

/// How one emitter is tested against a ray from P.
#[derive(Debug, Clone, PartialEq)]
pub enum HitTest {
    /// A convex polygon seen from P: ω hits it iff ω·mᵢ ≥ 0 for every edge plane
    /// normal mᵢ = ±vᵢ × vᵢ₊₁ (vertices relative to P, the sign chosen so that the
    /// pyramid over the polygon is the side where all are ≥ 0).
    Polygon {
        /// Edge plane normals (not normalised).
        edge_normals: Vec<DVec3>,
        /// The emitter's unit normal.
        normal: DVec3,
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
    /// P lies in the plane of a planar emitter: no direction hits it.
    Never,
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
}

impl PreparedEmitter {
    /// Prepares `emitter` for rays from `p`.
    #[must_use]
    pub fn new(p: DVec3, emitter: &Emitter) -> Self {
        let (hit, faces_p) = match emitter.shape() {
            Shape::Sphere(s) => (
                HitTest::Sphere {
                    center: s.center() - p,
                    radius2: s.radius() * s.radius(),
                },
                true,
            ),
            Shape::Disk(d) => {
                let c = d.center() - p;
                let h = c.dot(d.normal());
                let faces = emitter.two_sided() || h < 0.0;
                if h == 0.0 {
                    (HitTest::Never, false)
                } else {
                    (
                        HitTest::Disk {
                            center: c,
                            normal: d.normal(),
                            radius2: d.radius() * d.radius(),
                        },
                        faces,
                    )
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
                    (HitTest::Never, false)
                } else {
                    // ω·(vᵢ × vᵢ₊₁) has the sign of h = v₀·n for ω inside the pyramid over
                    // the polygon (the triple products add up to 2·area·h): flip the edge
                    // normals on the front side so that "inside" is always "all ≥ 0".
                    let sign = if h > 0.0 { 1.0 } else { -1.0 };
                    let n = verts.len();
                    let edge_normals = (0..n)
                        .map(|i| sign * verts[i].cross(verts[(i + 1) % n] - verts[i]))
                        .collect();
                    (
                        HitTest::Polygon {
                            edge_normals,
                            normal,
                        },
                        emitter.two_sided() || h < 0.0,
                    )
                }
            }
        };
        Self {
            emitter: emitter.clone(),
            hit,
            faces_p,
        }
    }

    /// Whether the unit direction ω from P hits the emitter (ignoring which side emits).
    #[must_use]
    pub fn hits(&self, w: DVec3) -> bool {
        match &self.hit {
            HitTest::Polygon { edge_normals, .. } => edge_normals.iter().all(|m| w.dot(*m) >= 0.0),
            HitTest::Disk {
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
            HitTest::Sphere { center, radius2 } => {
                w.dot(*center) > 0.0 && w.cross(*center).length_squared() <= *radius2
            }
            HitTest::Never => false,
        }
    }

    /// The radiance this emitter sends to P along −ω (Lₑ if hit and facing P, else 0).
    #[must_use]
    pub fn radiance(&self, w: DVec3) -> f64 {
        if self.faces_p && self.hits(w) {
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
}

impl PreparedScene {
    /// Prepares `scene` for rays from its receiver point.
    #[must_use]
    pub fn new(scene: &Scene) -> Self {
        let p = scene.receiver().point();
        Self {
            receiver: *scene.receiver(),
            sky: scene.sky().copied(),
            emitters: scene
                .emitters()
                .iter()
                .map(|e| PreparedEmitter::new(p, e))
                .collect(),
        }
    }

    /// Sky radiance in a direction with cosθ = `cos_theta` from the receiver normal
    /// (0 below the horizon).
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

    /// Total radiance reaching P from world direction ω (unit): all emitters hit plus the
    /// sky. Zero below the receiver's horizon is *not* applied here; multiply by
    /// max(0, n·ω).
    #[must_use]
    pub fn radiance(&self, w: DVec3) -> f64 {
        let cos = w.dot(self.receiver.normal());
        self.emitters.iter().map(|e| e.radiance(w)).sum::<f64>() + self.sky_radiance(cos)
    }
}
