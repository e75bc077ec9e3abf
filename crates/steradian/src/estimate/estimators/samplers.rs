//! The per-emitter samplers of the light estimators: points on the area, directions in
//! the solid angle (exact spherical samplers or a bounding cone), projected solid angle.
use crate::error::{Error, Result};
use crate::estimate::prepared::PreparedEmitter;
use crate::geometry::Polygon;
use crate::geometry::{Receiver, Shape};
use crate::sampling::area::{AreaSample, PlanarAreaSampler, PolygonAreaSampler, SphereCapSampler};
use crate::sampling::polygon::{ProjectedPolygon, SolidAnglePolygon};
use crate::sampling::spherical_rectangle::SphericalRectangle;
use crate::sampling::spherical_triangle::SphericalTriangle;
use crate::sampling::warps::Cone;
use crate::sampling::{DirectionSample, Frame};
use glam::DVec3;

/// How one emitter is sampled by a light estimator (one per emitter, read on every
/// sample: kept inline rather than boxed).
#[allow(clippy::large_enum_variant)]
pub(super) enum LightSampler {
    /// A point on the area, with its area pdf.
    Area(AreaSampler),
    /// A direction with a solid-angle pdf; `hit` tells whether the direction reaches the
    /// emitter (a bounding cone needs the test, exact samplers always hit).
    Direction {
        /// The sampler.
        sampler: DirectionSampler,
        /// True when a sampled direction may miss the emitter (a bounding cone).
        test_hit: bool,
    },
    /// Nothing of the emitter is above the receiver's horizon.
    Nothing,
}

pub(super) enum AreaSampler {
    Planar(PlanarAreaSampler),
    Polygon(PolygonAreaSampler),
    SphereCap(SphereCapSampler),
}

impl AreaSampler {
    pub(super) fn sample(&self, u: [f64; 2]) -> AreaSample {
        match self {
            Self::Planar(s) => s.sample(u),
            Self::Polygon(p) => p.sample(u),
            Self::SphereCap(s) => s.sample(u),
        }
    }
}

/// A cone of directions about a world axis, sampled uniformly.
pub(super) struct ConeSampler {
    pub(super) cone: Cone,
    pub(super) frame: Frame,
}

pub(super) enum DirectionSampler {
    Cone(ConeSampler),
    Rectangle(SphericalRectangle),
    Triangle(SphericalTriangle),
    Polygon {
        sampler: SolidAnglePolygon,
        arvo: bool,
    },
    Projected(ProjectedPolygon),
}

impl DirectionSampler {
    pub(super) fn sample(&self, u: [f64; 2]) -> DirectionSample {
        match self {
            Self::Cone(c) => {
                let s = c.cone.sample(u);
                DirectionSample {
                    dir: c.frame.to_world(s.dir),
                    pdf: s.pdf,
                }
            }
            Self::Rectangle(r) => r.sample(u),
            Self::Triangle(t) => t.sample(u),
            Self::Polygon { sampler, arvo } => {
                if *arvo {
                    sampler.sample_arvo(u)
                } else {
                    sampler.sample(u)
                }
            }
            Self::Projected(p) => p.sample(u),
        }
    }

    /// The solid-angle pdf of world direction `w`.
    pub(super) fn pdf(&self, w: DVec3) -> f64 {
        match self {
            Self::Cone(c) => c.cone.pdf(c.frame.to_local(w)),
            Self::Rectangle(r) => r.pdf(w),
            Self::Triangle(t) => t.pdf(w),
            Self::Polygon { sampler, .. } => sampler.pdf(w),
            Self::Projected(p) => p.pdf(w),
        }
    }
}

/// One emitter with its sampler, prepared for the receiver.
pub(super) struct SampledEmitter {
    pub(super) emitter: PreparedEmitter,
    pub(super) sampler: LightSampler,
}

/// The bounding cone of a disk or sphere seen from `p`: centre c, radius R; when P is
/// inside the bounding sphere of a disk, the half space on the disk's side.
fn bounding_cone(
    p: DVec3,
    center: DVec3,
    radius: f64,
    plane_normal: Option<DVec3>,
) -> Result<ConeSampler> {
    let c = center - p;
    let d = c.length();
    // A sphere's own cone whenever P is outside it (however close); a disk's bounding
    // sphere only with a margin, else the half space on its side.
    let outside = if plane_normal.is_some() {
        d > radius * (1.0 + 1e-9)
    } else {
        d > radius
    };
    if outside {
        let cone = Cone::from_sphere(d, radius)?;
        return Ok(ConeSampler {
            cone,
            frame: Frame::from_unit_normal(c / d),
        });
    }
    match plane_normal {
        Some(n) => {
            let h = c.dot(n);
            let axis = if h >= 0.0 { n } else { -n };
            Ok(ConeSampler {
                cone: Cone::new(std::f64::consts::FRAC_PI_2)?,
                frame: Frame::from_unit_normal(axis),
            })
        }
        // Touching: the sphere fills the half space on its side.
        None if d >= radius => Ok(ConeSampler {
            cone: Cone::new(std::f64::consts::FRAC_PI_2)?,
            frame: Frame::from_unit_normal(c / d),
        }),
        None => Err(Error::invalid("point", "inside the sphere")),
    }
}

/// The polygon of a polygonal shape (triangle, rectangle, polygon).
fn as_polygon(shape: &Shape) -> Result<Polygon> {
    match shape {
        Shape::Polygon(q) => Ok(q.clone()),
        other => Polygon::new(other.polygon_vertices().unwrap_or_default()),
    }
}

/// Whether a sampler's error only says that the shape covers no solid angle from P: P in
/// its plane, or within rounding of it where the shape's Ω is itself negligible (≤ 1e-250
/// sr; P near the plane but over the shape keeps the error).
fn negligible(e: &Error, p: DVec3, shape: &Shape) -> bool {
    let text = e.to_string();
    text.contains("zero solid angle")
        || (text.contains("too close to the plane")
            && crate::solid_angle::of_shape(p, shape).is_ok_and(|w| w <= 1e-250))
}

/// A rectangle too thin to be a polygon (an edge below 1e-14 of the other, as seen
/// grazing): its spherical-rectangle map, built from the exact edges, samples it; `None`
/// when it covers no solid angle from P.
fn thin_rectangle(p: DVec3, r: &crate::geometry::Rectangle) -> Result<Option<LightSampler>> {
    match SphericalRectangle::new(p, r) {
        Ok(s) => Ok(Some(LightSampler::Direction {
            sampler: DirectionSampler::Rectangle(s),
            test_hit: false,
        })),
        Err(e) if negligible(&e, p, &Shape::Rectangle(*r)) => Ok(None),
        Err(e) => Err(e),
    }
}

/// Projected-solid-angle sampling of a polygonal emitter; `None` when it lies wholly
/// below the receiver's horizon or covers no solid angle (it then contributes nothing).
/// A rectangle too thin to be a polygon is sampled by its spherical-rectangle map.
pub(super) fn projected_sampler(r: &Receiver, shape: &Shape) -> Result<Option<LightSampler>> {
    if matches!(shape, Shape::Disk(_) | Shape::Sphere(_)) {
        return Err(Error::not_applicable(
            "projected-solid-angle",
            format!("a {} is not a polygon", shape.name()),
        ));
    }
    let poly = match (as_polygon(shape), shape) {
        (Ok(poly), _) => poly,
        (Err(_), Shape::Rectangle(rect)) => return thin_rectangle(r.point(), rect),
        (Err(e), _) => return Err(e),
    };
    match ProjectedPolygon::new(r.point(), r.normal(), &poly) {
        Ok(s) => Ok(Some(LightSampler::Direction {
            sampler: DirectionSampler::Projected(s),
            test_hit: false,
        })),
        Err(Error::Invalid { field, .. }) if field == "polygon" => Ok(None),
        Err(e) if negligible(&e, r.point(), shape) => Ok(None),
        Err(e) => Err(e),
    }
}

pub(super) fn area_sampler(p: DVec3, shape: &Shape) -> Result<AreaSampler> {
    Ok(match shape {
        Shape::Triangle(t) => AreaSampler::Planar(PlanarAreaSampler::triangle(t)),
        Shape::Rectangle(r) => AreaSampler::Planar(PlanarAreaSampler::rectangle(r)),
        Shape::Polygon(q) => AreaSampler::Polygon(PolygonAreaSampler::new(q)),
        Shape::Disk(d) => AreaSampler::Planar(PlanarAreaSampler::disk(d)),
        Shape::Sphere(s) => AreaSampler::SphereCap(SphereCapSampler::new(p, s)?),
    })
}

pub(super) fn solid_angle_sampler(p: DVec3, shape: &Shape, arvo: bool) -> Result<LightSampler> {
    let exact = |sampler| {
        Ok(LightSampler::Direction {
            sampler,
            test_hit: false,
        })
    };
    // A planar shape whose plane holds P (to rounding) covers no solid angle: nothing.
    let or_nothing = |r: Result<LightSampler>| match r {
        Err(e) if negligible(&e, p, shape) => Ok(LightSampler::Nothing),
        other => other,
    };
    match shape {
        Shape::Rectangle(r) if !arvo => {
            return or_nothing(
                SphericalRectangle::new(p, r).and_then(|s| exact(DirectionSampler::Rectangle(s))),
            );
        }
        Shape::Triangle(t) if !arvo => {
            return or_nothing(
                SphericalTriangle::new(p, t).and_then(|s| exact(DirectionSampler::Triangle(s))),
            );
        }
        Shape::Triangle(_) | Shape::Polygon(_) | Shape::Rectangle(_) => {
            let poly = match (as_polygon(shape), shape) {
                (Ok(poly), _) => poly,
                (Err(_), Shape::Rectangle(r)) => {
                    return Ok(thin_rectangle(p, r)?.unwrap_or(LightSampler::Nothing));
                }
                (Err(e), _) => return Err(e),
            };
            return or_nothing(
                SolidAnglePolygon::new(p, &poly)
                    .and_then(|sampler| exact(DirectionSampler::Polygon { sampler, arvo })),
            );
        }
        _ if arvo => {
            return Err(Error::not_applicable(
                "spherical-triangle-arvo",
                format!("a {} is not made of triangles", shape.name()),
            ));
        }
        _ => {}
    }
    let cone = match shape {
        Shape::Sphere(s) => {
            return Ok(LightSampler::Direction {
                sampler: DirectionSampler::Cone(bounding_cone(p, s.center(), s.radius(), None)?),
                test_hit: false,
            });
        }
        Shape::Disk(d) => bounding_cone(p, d.center(), d.radius(), Some(d.normal()))?,
        other => {
            let v = other.polygon_vertices().unwrap_or_default();
            let c = v.iter().copied().sum::<DVec3>() / v.len().max(1) as f64;
            let r = v.iter().map(|x| (*x - c).length()).fold(0.0, f64::max);
            bounding_cone(p, c, r, other.normal())?
        }
    };
    Ok(LightSampler::Direction {
        sampler: DirectionSampler::Cone(cone),
        test_hit: true,
    })
}

impl SampledEmitter {
    /// The solid-angle pdf of world direction `w` under this emitter's sampler (0 for
    /// area samplers, which MIS does not use).
    pub(super) fn light_pdf(&self, w: DVec3) -> f64 {
        match &self.sampler {
            LightSampler::Direction { sampler, .. } => sampler.pdf(w),
            LightSampler::Area(_) | LightSampler::Nothing => 0.0,
        }
    }
}
