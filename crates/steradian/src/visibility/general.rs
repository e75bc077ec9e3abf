//! Visible parts and the sky by the general integrator ([`super::arrangement`]), used
//! where the pairwise closed forms do not apply: rims overlapping rims, a sphere cutting a
//! plane, a disk crossing a polygon's plane, a cos θ or cap sky behind a rim.
use super::arrangement::{self, Path};
use super::circle::Circle;
use super::depth::Body;
use super::{Analysis, VisiblePart};
use crate::math::Portable as _;
use crate::radiometry::{Sky, SkyModel};
use glam::DVec3;
use std::f64::consts::{FRAC_PI_2, PI};

/// Relative accuracy asked of each circle sub-arc's quadrature.
const REL_TOL: f64 = 1e-15;

impl Analysis {
    /// The receiver's horizon n·d = 0 as a curve.
    fn horizon(&self) -> Vec<Path> {
        Path::great_circle(self.receiver.normal())
            .into_iter()
            .collect()
    }

    /// The visible part of shape `i` among the shapes `others` whose cones overlap its
    /// own: the directions in which it is the nearest surface (Ω) and the part of them
    /// above the horizon (E⊥), with the quadrature's error estimate.
    pub(super) fn general_part(&self, i: usize, others: &[usize]) -> VisiblePart {
        let n = self.receiver.normal();
        let mut set = vec![i];
        set.extend_from_slice(others);
        let mut curves = self.horizon();
        for &j in &set {
            curves.extend(arrangement::outline(&self.bodies[j]));
        }
        for &j in others {
            curves.extend(arrangement::switch(&self.bodies[i], &self.bodies[j]));
        }
        let bodies = &self.bodies;
        let mut hidden_by: Vec<usize> = Vec::new();
        let probe = |d: DVec3, up_only: bool, hidden_by: &mut Vec<usize>| {
            let near = arrangement::nearest(bodies, &set, d);
            if let Some(j) = near
                && j != i
                && arrangement::hit(&bodies[i], d).is_some()
                && !hidden_by.contains(&j)
            {
                hidden_by.push(j);
            }
            near == Some(i) && (!up_only || n.dot(d) > 0.0)
        };
        let half = self.cones[i].half_angle.min(FRAC_PI_2);
        let scale = PI * half.sin_p() * half.sin_p();
        let tol = REL_TOL * scale.max(f64::MIN_POSITIVE);
        let w = arrangement::away(&self.bodies[i]);
        let all =
            arrangement::integrate(&curves, &mut |d| probe(d, false, &mut hidden_by), n, w, tol);
        let up =
            arrangement::integrate(&curves, &mut |d| probe(d, true, &mut hidden_by), n, n, tol);
        hidden_by.sort_unstable();
        let hidden = !hidden_by.is_empty();
        VisiblePart {
            hidden,
            solid_angle: hidden.then_some(all.solid_angle.max(0.0)),
            projected: hidden.then_some(up.projected.max(0.0)),
            hidden_by: if hidden { hidden_by } else { Vec::new() },
            projected_error: if hidden { up.projected_err } else { 0.0 },
            solid_angle_error: if hidden { all.solid_angle_err } else { 0.0 },
        }
    }

    /// The sky's irradiance over the directions that hit no shape (see
    /// [`Analysis::sky_irradiance`]), whether any shape hides part of it, and the
    /// quadrature's error estimate, all by the general integrator.
    pub(super) fn general_sky(&self, sky: &Sky) -> (f64, bool, f64) {
        let n = self.receiver.normal();
        let cap = match sky.model() {
            SkyModel::Cap { half_angle } if half_angle < FRAC_PI_2 => Some(half_angle.cos_p()),
            _ => None,
        };
        let mut curves = self.horizon();
        if let Some(ca) = cap {
            let sa = crate::math::safe_sqrt((1.0 - ca) * (1.0 + ca));
            curves.push(Path::Rim(Circle::new(n * ca, n, sa)));
        }
        let set: Vec<usize> = (0..self.bodies.len())
            .filter(|&j| !matches!(self.bodies[j], Body::Flat))
            .collect();
        for &j in &set {
            curves.extend(arrangement::outline(&self.bodies[j]));
        }
        let bodies = &self.bodies;
        let mut hidden = false;
        let mut inside = |d: DVec3| {
            let seen = n.dot(d) > 0.0 && cap.is_none_or(|ca| n.dot(d) >= ca * d.length());
            if !seen {
                return false;
            }
            let free = arrangement::nearest(bodies, &set, d).is_none();
            hidden |= !free;
            free
        };
        let t = arrangement::integrate(&curves, &mut inside, n, n, REL_TOL * PI);
        let l0 = sky.radiance();
        let (value, err) = match sky.model() {
            SkyModel::CosTheta => (t.second, t.second_err),
            _ => (t.projected, t.projected_err),
        };
        (l0 * value.max(0.0), hidden, l0 * err)
    }
}
