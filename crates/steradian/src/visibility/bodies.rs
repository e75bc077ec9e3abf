//! Shapes prepared for the visibility computation: vectors relative to P, exactly
//! rescaled, with their planes and rims.
use super::circle::Circle;
use super::depth::Body;
use super::spherical;
use crate::error::Result;
use crate::geometry::{Receiver, Shape};
use crate::math::{Portable as _, two_sum};
use glam::DVec3;

/// Vertex vectors relative to P of a polygonal shape, each coordinate the exact sum
/// rounded once (rectangles: corner − P + edges with compensated sums), scaled by `k`.
pub(crate) fn relative_vertices(shape: &Shape, p: DVec3, k: f64) -> Vec<DVec3> {
    let sum = |terms: &[f64]| {
        let (mut s, mut err) = (0.0, 0.0);
        for &t in terms {
            let (s2, e) = two_sum(s, t);
            s = s2;
            err += e;
        }
        s + err
    };
    let rel = |terms: [&[DVec3]; 1]| -> DVec3 {
        let t = terms[0];
        // At most three terms and −P: summed from a stack array (no allocation per
        // coordinate: this runs for every shape at every pixel of a picture).
        let comp = |f: fn(&DVec3) -> f64| {
            let mut xs = [0.0; 4];
            for (x, v) in xs.iter_mut().zip(t) {
                *x = f(v);
            }
            xs[t.len()] = -f(&p);
            sum(&xs[..=t.len()])
        };
        DVec3::new(comp(|v| v.x), comp(|v| v.y), comp(|v| v.z)) * k
    };
    match shape {
        Shape::Rectangle(r) => {
            let c = r.corner();
            let [a, b] = r.edges();
            vec![
                rel([&[c]]),
                rel([&[c, a]]),
                rel([&[c, a, b]]),
                rel([&[c, b]]),
            ]
        }
        _ => shape
            .polygon_vertices()
            .unwrap_or_default()
            .iter()
            .map(|v| rel([&[*v]]))
            .collect(),
    }
}

/// A power of two k with k·s near 1 (s > 0 finite), so that products of scaled vectors
/// neither overflow nor underflow; 1 for moderate s.
pub(crate) fn rescale(s: f64) -> f64 {
    if !(s > 0.0 && s.is_finite()) || (1e-100..=1e100).contains(&s) {
        return 1.0;
    }
    let e = s.log2_p().round().clamp(-1000.0, 1000.0) as i32;
    let half = -e / 2;
    2.0_f64.powi(half) * 2.0_f64.powi(-e - half)
}

/// The body of a shape seen from `p`, coordinates relative to `p` times `k`.
pub(crate) fn body_of(shape: &Shape, p: DVec3, k: f64) -> Body {
    let planar = |n: DVec3, c: f64, size: f64| -> Option<(DVec3, f64)> {
        if c.abs() <= 1e-14 * size || !c.is_finite() {
            None
        } else if c > 0.0 {
            Some((n, c))
        } else {
            Some((-n, -c))
        }
    };
    match shape {
        Shape::Sphere(s) => {
            let center = (s.center() - p) * k;
            let radius = s.radius() * k;
            Body::Sphere {
                circle: Circle::silhouette(center, radius),
                center,
                radius,
            }
        }
        Shape::Disk(d) => {
            let center = (d.center() - p) * k;
            let radius = d.radius() * k;
            match planar(d.normal(), d.normal().dot(center), center.length() + radius) {
                Some((normal, offset)) => Body::Disk {
                    circle: Circle::new(center, normal, radius),
                    center,
                    radius,
                    normal,
                    offset,
                },
                None => Body::Flat,
            }
        }
        _ => {
            let v = relative_vertices(shape, p, k);
            let n = shape.normal().unwrap_or(DVec3::Z);
            let c = v.iter().map(|x| n.dot(*x)).sum::<f64>() / v.len() as f64;
            let size = v.iter().map(|x| x.length()).fold(0.0, f64::max);
            match (planar(n, c, size), spherical::oriented(v)) {
                (Some((normal, offset)), Some(verts)) => Body::Poly {
                    verts,
                    normal,
                    offset,
                },
                _ => Body::Flat,
            }
        }
    }
}

/// The scale of the scene seen from `p`: the largest coordinate of any shape relative to P.
pub(crate) fn scale(shapes: &[Shape], p: DVec3) -> f64 {
    shapes
        .iter()
        .map(|s| match s {
            Shape::Disk(d) => (d.center() - p).abs().max_element() + d.radius(),
            Shape::Sphere(b) => (b.center() - p).abs().max_element() + b.radius(),
            _ => s
                .polygon_vertices()
                .unwrap_or_default()
                .iter()
                .map(|v| (*v - p).abs().max_element())
                .fold(0.0, f64::max),
        })
        .fold(0.0, f64::max)
}

/// The closed-form E⊥ (above the horizon) and Ω of a disk or a sphere (0 for others).
pub(crate) fn curved_closed(receiver: &Receiver, shape: &Shape) -> Result<(f64, f64)> {
    let p = receiver.point();
    Ok(match shape {
        Shape::Disk(d) => (
            crate::radiometry::disk_irradiance(receiver, d, 1.0, true)?,
            crate::solid_angle::disk(p, d)?,
        ),
        Shape::Sphere(s) => (
            crate::radiometry::sphere_irradiance(receiver, s, 1.0)?,
            crate::solid_angle::sphere(p, s)?,
        ),
        _ => (0.0, 0.0),
    })
}
