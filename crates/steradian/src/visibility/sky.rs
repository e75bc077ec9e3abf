//! The sky behind the shapes: its irradiance over the directions that escape every shape.
use super::{Analysis, depth::Body, spherical};
use crate::error::{Error, Result};
use crate::geometry::Shape;
use crate::math::Portable as _;
use crate::radiometry::{self, Sky, SkyModel};
use glam::DVec3;
use std::f64::consts::{FRAC_PI_2, PI};

/// What one shape takes away from the sky: the moment of its visible part that the sky
/// model integrates.
#[derive(Clone, Copy)]
enum Moment {
    /// ∫ cosθ dω (uniform sky).
    First,
    /// ∫ cos²θ dω (cos θ sky).
    Second,
    /// ∫ cosθ dω inside the cap cosθ ≥ cos α.
    Cap { cos_a: f64, sin_a: f64, alpha: f64 },
}

/// ∫ cos²θ dω over the cone of a sphere wholly above the horizon (axis a, half-angle β,
/// c = n·a): 2πc²(1 − cos³β)/3 + πs²(1 − cosβ)²(2 + cosβ)/3, s² = 1 − c², with
/// 1 − cosβ = sin²β/(1 + cosβ) (no cancellation for a small far sphere).
fn sphere_second_moment(c: f64, sin_b: f64) -> f64 {
    let cos_b = crate::math::safe_sqrt((1.0 - sin_b) * (1.0 + sin_b));
    let one_minus = sin_b * sin_b / (1.0 + cos_b);
    let s2 = (1.0 - c) * (1.0 + c);
    2.0 * PI * c * c * one_minus * (1.0 + cos_b + cos_b * cos_b) / 3.0
        + PI * s2 * one_minus * one_minus * (2.0 + cos_b) / 3.0
}

impl Analysis {
    fn not_available(&self, i: usize, names: &[String], what: &str) -> Error {
        Error::not_applicable(
            names.get(i).map_or("shape", String::as_str),
            format!(
                "the {what} behind a {} is not available exactly",
                self.shapes[i].name()
            ),
        )
    }

    /// The moment of the visible part of shape `i` (above the horizon), with its error
    /// estimate.
    fn moment(&self, i: usize, m: Moment, names: &[String]) -> Result<(f64, f64)> {
        if let (Moment::Second, Body::Disk { circle, .. }, false) =
            (m, &self.bodies[i], self.parts[i].hidden)
        {
            let n = self.receiver.normal();
            if !super::circle::above_horizon(circle, n) {
                return Err(self.not_available(i, names, "cos_theta sky at the horizon"));
            }
            let Shape::Disk(d) = &self.shapes[i] else {
                return Ok((0.0, 0.0));
            };
            let omega = crate::solid_angle::disk(self.receiver.point(), d)?;
            let scale = radiometry::disk_irradiance(&self.receiver, d, 1.0, true)?;
            let tol = 1e-14 * scale.max(f64::MIN_POSITIVE);
            return Ok(super::circle::rim_second_moment(circle, n, omega, tol));
        }
        let r = &self.receiver;
        let n = r.normal();
        let part = &self.parts[i];
        let pieces: Vec<spherical::Piece> = match (&self.pieces[i], &self.bodies[i]) {
            (_, Body::Flat) => return Ok((0.0, 0.0)),
            (Some(v), _) => v.clone(),
            (None, _) if part.hidden => {
                return match (m, part.projected) {
                    (Moment::First, Some(e)) => Ok((e, part.projected_error)),
                    _ => Err(self.not_available(i, names, "cos_theta or cap sky partly seen")),
                };
            }
            (None, Body::Poly { verts, .. }) => {
                if let Moment::First = m {
                    let v = self.shapes[i].polygon_vertices().unwrap_or_default();
                    return Ok((radiometry::polygon_irradiance(r, &v, 1.0, true)?, 0.0));
                }
                vec![verts.clone()]
            }
            (None, _) => return Ok((self.curved_moment(i, m, names)?, 0.0)),
        };
        let mut sum = 0.0;
        for q in &pieces {
            let Some(q) = spherical::clip(q, n) else {
                continue;
            };
            sum += match m {
                Moment::First => spherical::projected(&q, n),
                Moment::Second => spherical::second_moment(&q, n),
                Moment::Cap { cos_a, sin_a, .. } => {
                    spherical::projected_in_cap(&q, n, cos_a, sin_a)
                }
            };
        }
        Ok((sum.max(0.0), 0.0))
    }

    /// The moment of a disk or sphere that nothing hides.
    fn curved_moment(&self, i: usize, m: Moment, names: &[String]) -> Result<f64> {
        let r = &self.receiver;
        let n = r.normal();
        let first = || match &self.shapes[i] {
            Shape::Disk(d) => radiometry::disk_irradiance(r, d, 1.0, true),
            Shape::Sphere(s) => radiometry::sphere_irradiance(r, s, 1.0),
            _ => Ok(0.0),
        };
        match m {
            Moment::First => first(),
            Moment::Cap { alpha, .. } => {
                let cone = &self.cones[i];
                let apart =
                    crate::math::angle_between(cone.axis, n) >= alpha + cone.half_angle + 1e-9;
                if apart {
                    Ok(0.0)
                } else if cone.inside_cap(n, alpha) {
                    first()
                } else {
                    Err(self.not_available(i, names, "edge of a cap sky"))
                }
            }
            Moment::Second => match &self.shapes[i] {
                Shape::Sphere(s) => {
                    let d: DVec3 = s.center() - r.point();
                    let dist = d.length();
                    if n.dot(d) >= s.radius() {
                        Ok(sphere_second_moment(n.dot(d) / dist, s.radius() / dist))
                    } else if n.dot(d) <= -s.radius() {
                        Ok(0.0)
                    } else {
                        Err(self.not_available(i, names, "cos_theta sky at the horizon"))
                    }
                }
                _ => Err(self.not_available(i, names, "cos_theta sky")),
            },
        }
    }

    /// Irradiance of `sky` over the directions that hit no shape, W m⁻², whether any
    /// shape hides part of it, and the estimated absolute error of the irradiance from
    /// quadratures (0 for closed forms). With the union U of the visible parts of all shapes above
    /// the horizon (disjoint pieces, so their integrals add):
    /// * uniform: L₀ (π − E⊥(U));
    /// * cos_theta: L₀ (2π/3 − ∫_U cos²θ dω);
    /// * cap of half-angle α < π/2: L₀ (π sin²α − ∫_{U ∩ cap} cosθ dω); α ≥ π/2 is the
    ///   uniform sky (the cap's part below the horizon counts for nothing).
    ///
    /// Where a moment has no closed form here (a disk behind which a cos θ sky is seen,
    /// a sphere straddling the horizon under a cos θ sky, a disk or sphere on the edge of a
    /// cap, a cos θ or cap sky behind a shape whose visible part is bounded by a rim) the
    /// sky's region is integrated directly by the general integrator, with its error
    /// estimate.
    ///
    /// # Errors
    /// Errors of the single-shape closed forms (a receiver inside a sphere).
    pub fn sky_irradiance(&self, sky: &Sky, names: &[String]) -> Result<(f64, bool, f64)> {
        let l0 = sky.radiance();
        let (base, m) = match sky.model() {
            SkyModel::Uniform => (PI, Moment::First),
            SkyModel::CosTheta => (2.0 * PI / 3.0, Moment::Second),
            SkyModel::Cap { half_angle } if half_angle >= FRAC_PI_2 => (PI, Moment::First),
            SkyModel::Cap { half_angle } => {
                let (sin_a, cos_a) = half_angle.sin_cos_p();
                (
                    PI * sin_a * sin_a,
                    Moment::Cap {
                        cos_a,
                        sin_a,
                        alpha: half_angle,
                    },
                )
            }
        };
        let (mut hidden, mut err) = (0.0, 0.0);
        for i in 0..self.shapes.len() {
            match self.moment(i, m, names) {
                Ok((h, e)) => {
                    hidden += h;
                    err += e;
                }
                Err(Error::NotApplicable { .. }) => return Ok(self.general_sky(sky)),
                Err(e) => return Err(e),
            }
        }
        if hidden <= 0.0 {
            return Ok((radiometry::sky_irradiance(sky), false, 0.0));
        }
        Ok((l0 * (base - hidden).max(0.0), true, l0 * err))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_second_moment_against_a_polar_grid() {
        // Cap of half-angle β about an axis at angle t from n, ∫ (n·ω)² dω by a midpoint
        // grid in the cap's own polar coordinates (written here).
        let (t, beta) = (0.4_f64, 0.3_f64);
        let (m, k) = (800, 800);
        let mut want = 0.0;
        for i in 0..m {
            let b = beta * (f64::from(i) + 0.5) / f64::from(m);
            for j in 0..k {
                let f = 2.0 * PI * (f64::from(j) + 0.5) / f64::from(k);
                let c = t.cos_p() * b.cos_p() + t.sin_p() * b.sin_p() * f.cos_p();
                want += c * c * b.sin_p() * (beta / f64::from(m)) * (2.0 * PI / f64::from(k));
            }
        }
        let got = sphere_second_moment(t.cos_p(), beta.sin_p());
        assert!((got - want).abs() < 1e-6 * want, "{got} vs {want}");
    }
}
