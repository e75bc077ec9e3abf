//! Bounding cones from the receiver point: a cheap test of which shapes can overlap as
//! seen from P, computed once per (scene, receiver).
use crate::geometry::Shape;
use crate::math::{Portable as _, angle_between};
use glam::DVec3;

/// A circular cone from a point P that contains every direction from P to a shape:
/// unit `axis` and `half_angle` β in radians (0 ≤ β ≤ π). Two shapes whose cones do not
/// overlap cannot hide each other, whatever their depths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundingCone {
    /// Unit axis.
    pub axis: DVec3,
    /// Half-angle β, radians.
    pub half_angle: f64,
}

/// Extra angle (radians) by which cones are widened in [`BoundingCone::overlaps`], so that
/// rounding in the axes and half-angles can only add pairs, never drop one.
const MARGIN: f64 = 1e-9;

impl BoundingCone {
    /// The cone of a set of directions given by vectors from P (any lengths, none zero):
    /// axis = unit(Σ unit(vᵢ)), β = maxᵢ angle(axis, vᵢ). For the vertices of a convex
    /// polygon seen from outside its plane, the cone holds the whole polygon: its
    /// projection is the spherical convex hull of the vertex directions, and a cap of
    /// half-angle ≤ π/2 is convex. Wider cones are widened to π (overlap everything).
    #[must_use]
    pub fn of_directions(v: &[DVec3]) -> Self {
        let sum: DVec3 = v.iter().map(|x| x.normalize_or_zero()).sum();
        let axis = sum.normalize_or_zero();
        if axis == DVec3::ZERO {
            return Self {
                axis: DVec3::Z,
                half_angle: std::f64::consts::PI,
            };
        }
        let mut half = v
            .iter()
            .map(|x| angle_between(axis, *x))
            .fold(0.0, f64::max);
        if half > std::f64::consts::FRAC_PI_2 {
            half = std::f64::consts::PI;
        }
        Self {
            axis,
            half_angle: half,
        }
    }

    /// The cone of a shape seen from `p`: polygons by their vertices, a disk by the
    /// square circumscribing it in its plane, a sphere exactly (sin β = R/d).
    #[must_use]
    pub fn of_shape(p: DVec3, shape: &Shape) -> Self {
        match shape {
            Shape::Sphere(s) => {
                let d = s.center() - p;
                let dist = d.length();
                let ratio = (s.radius() / dist).min(1.0);
                Self {
                    axis: d / dist,
                    half_angle: ratio.asin_p(),
                }
            }
            Shape::Disk(d) => {
                let (t, b) = crate::math::orthonormal_basis(d.normal());
                let c = d.center() - p;
                let r = d.radius();
                let corners = [
                    c + r * (t + b),
                    c + r * (b - t),
                    c - r * (t + b),
                    c + r * (t - b),
                ];
                Self::of_directions(&corners)
            }
            _ => {
                let v: Vec<DVec3> = shape
                    .polygon_vertices()
                    .unwrap_or_default()
                    .iter()
                    .map(|x| *x - p)
                    .collect();
                Self::of_directions(&v)
            }
        }
    }

    /// Whether the two cones share a direction (with a margin of 1e-9 rad, so that
    /// rounding can only make the test say yes).
    #[must_use]
    pub fn overlaps(&self, other: &Self) -> bool {
        let sum = self.half_angle + other.half_angle + MARGIN;
        sum >= std::f64::consts::PI || angle_between(self.axis, other.axis) <= sum
    }

    /// Whether this cone lies wholly inside the cap of half-angle `alpha` about the unit
    /// `axis` (with the same margin, so that rounding can only make it say no).
    #[must_use]
    pub fn inside_cap(&self, axis: DVec3, alpha: f64) -> bool {
        angle_between(self.axis, axis) + self.half_angle + MARGIN <= alpha
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Sphere;

    #[test]
    fn sphere_cones_overlap_when_the_gap_closes() {
        let p = DVec3::ZERO;
        let a = Shape::Sphere(
            Sphere::new(DVec3::new(0.0, 0.0, 10.0), 1.0).unwrap_or_else(|_| unreachable!()),
        );
        let b = Shape::Sphere(
            Sphere::new(DVec3::new(2.1, 0.0, 10.0), 1.0).unwrap_or_else(|_| unreachable!()),
        );
        let c = Shape::Sphere(
            Sphere::new(DVec3::new(1.9, 0.0, 10.0), 1.0).unwrap_or_else(|_| unreachable!()),
        );
        let (ka, kb, kc) = (
            BoundingCone::of_shape(p, &a),
            BoundingCone::of_shape(p, &b),
            BoundingCone::of_shape(p, &c),
        );
        // The true cones: half-angles asin(1/10) and asin(1/|c|), axis angle atan(x/10).
        let gap = |x: f64| {
            (x / 10.0_f64).atan_p() - (0.1_f64).asin_p() - (1.0 / (100.0 + x * x).sqrt()).asin_p()
        };
        assert!(
            gap(2.1) > 0.0 && gap(1.9) < 0.0,
            "the test geometry is as meant"
        );
        assert!(!ka.overlaps(&kb), "apart");
        assert!(ka.overlaps(&kc), "overlapping");
    }
}
