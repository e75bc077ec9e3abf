//! Plane angles (the lecture's Fig. 1): θ = s / r, and the angle a 2-D curve subtends at a
//! point P — the length of its radial projection onto the unit circle around P.
//!
//! Two measures of a polyline C = (q₀, q₁, …, qₘ) seen from P are provided:
//! * the **covered** angle: the measure of the set of directions from P that meet C,
//!   each direction counted once however often C crosses it, in [0, 2π];
//! * the **winding** sum: Σ Δᵢ with Δᵢ = atan2((qᵢ−P)×(qᵢ₊₁−P), (qᵢ−P)·(qᵢ₊₁−P)) the signed
//!   angle of segment i (counter-clockwise positive); a closed curve around P gives ±2π,
//!   one that does not enclose P gives 0.
use crate::math::Portable as _;

use crate::error::{Error, Result, finite};
use glam::DVec2;
use std::f64::consts::TAU;

/// The angle of an arc, θ = s / r, in radians, for arc length s ≥ 0 and radius r > 0
/// (same length unit).
///
/// # Errors
/// `s: must be finite and >= 0`, `r: must be > 0`.
///
/// ```
/// // An arc as long as its radius is one radian; a half circle is π.
/// assert_eq!(steradian::plane_angle::arc(2.0, 2.0).unwrap(), 1.0);
/// assert_eq!(steradian::plane_angle::arc(std::f64::consts::PI * 3.0, 3.0).unwrap(), std::f64::consts::PI);
/// ```
pub fn arc(s: f64, r: f64) -> Result<f64> {
    finite("s", s)?;
    finite("r", r)?;
    if s < 0.0 {
        return Err(Error::invalid("s", format!("must be >= 0 (got {s})")));
    }
    if r <= 0.0 {
        return Err(Error::invalid("r", format!("must be > 0 (got {r})")));
    }
    crate::error::finite_result("theta", s / r)
}

/// The angle subtended at P by a polyline, both ways (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Subtended {
    /// Measure of the set of directions from P that meet the curve, radians in [0, 2π].
    pub covered: f64,
    /// Signed sum of the segments' angles (counter-clockwise positive), radians.
    pub winding: f64,
    /// The covered set as disjoint arcs of the unit circle: (start angle in [0, 2π),
    /// length > 0), sorted by start, radians. Their lengths add up to `covered`.
    pub arcs: Vec<(f64, f64)>,
}

/// The signed angle of segment (a, b) seen from P, atan2((a−P)×(b−P), (a−P)·(b−P)),
/// in (−π, π], radians.
#[must_use]
pub fn segment_angle(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let u = a - p;
    let v = b - p;
    // (a−P)×(b−P) = (a−P)×(b−a): the edge is taken from the vertices themselves.
    u.perp_dot(b - a).atan2_p(u.dot(v))
}

/// The angle a polyline `points` (at least 2 points; repeat the first point at the end
/// to close it) subtends at `p`.
///
/// # Errors
/// `points: need at least 2`, `points: must be finite`, `p: must be finite`,
/// `points: the curve passes through P` (the angle is undefined there).
///
/// ```
/// use steradian::plane_angle::polyline;
/// use steradian::DVec2;
/// // A segment of length 2 seen from distance 1 on its bisector: 2·atan(1) = π/2.
/// let s = polyline(DVec2::ZERO, &[DVec2::new(-1.0, 1.0), DVec2::new(1.0, 1.0)]).unwrap();
/// assert!((s.covered - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// assert!((s.winding + std::f64::consts::FRAC_PI_2).abs() < 1e-15); // clockwise
/// ```
pub fn polyline(p: DVec2, points: &[DVec2]) -> Result<Subtended> {
    if !p.is_finite() {
        return Err(Error::invalid("p", "must be finite"));
    }
    if points.len() < 2 {
        return Err(Error::invalid(
            "points",
            format!("need at least 2 (got {})", points.len()),
        ));
    }
    if let Some(i) = points.iter().position(|q| !q.is_finite()) {
        return Err(Error::invalid(
            "points",
            format!("point {i} must be finite"),
        ));
    }
    // Directions are measured from a reference r₀ = q₀ − P, as atan2(r₀×x, r₀·x) in
    // (−π, π]: a short curve then has small, exactly representable angles and no seam.
    let r0 = points[0] - p;
    let mut winding = 0.0;
    let mut intervals: Vec<(f64, f64)> = Vec::with_capacity(points.len() + 1);
    for (i, w) in points.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        let u = a - p;
        let v = b - p;
        let e = b - a;
        // P on the segment: zero distance to the segment (relative to its size).
        let len2 = e.length_squared();
        let t = if len2 > 0.0 {
            (-u.dot(e) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let closest = u + e * t;
        let scale = u.length().max(v.length());
        if !scale.is_finite() {
            return Err(Error::invalid("points", "coordinates too large"));
        }
        if scale == 0.0 || closest.length() <= 1e-14 * scale {
            return Err(Error::invalid(
                "points",
                format!("the curve passes through P (segment {i})"),
            ));
        }
        let d = segment_angle(p, a, b);
        winding += d;
        if d != 0.0 {
            let from = if d > 0.0 { u } else { v };
            intervals.push((r0.perp_dot(from).atan2_p(r0.dot(from)), d.abs()));
        }
    }
    let arcs: Vec<(f64, f64)> = merge_arcs(intervals)
        .into_iter()
        .map(|(s, l)| ((s + r0.y.atan2_p(r0.x)).rem_euclid(TAU), l))
        .collect();
    let covered = arcs.iter().map(|a| a.1).sum::<f64>().min(TAU);
    Ok(Subtended {
        covered,
        winding,
        arcs,
    })
}

/// Union of arcs on the circle given as (start in [−π, π], length in (0, π]), as disjoint
/// arcs (start, length) sorted by start. Lengths are carried as lengths (never as
/// differences of end points) so that short arcs keep full relative accuracy.
fn merge_arcs(intervals: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    use std::f64::consts::PI;
    // Split arcs that run past π so that every piece lies in [−π, π].
    let mut flat: Vec<(f64, f64)> = Vec::with_capacity(intervals.len() * 2);
    for (s, l) in intervals {
        let room = PI - s;
        if l > room {
            flat.push((s, room));
            flat.push((-PI, l - room));
        } else {
            flat.push((s, l));
        }
    }
    flat.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut merged: Vec<(f64, f64)> = Vec::new();
    for (s, l) in flat {
        match merged.last_mut() {
            Some(last) if s <= last.0 + last.1 => last.1 = last.1.max((s - last.0) + l),
            _ => merged.push((s, l)),
        }
    }
    // Re-join an arc that runs through the seam at ±π.
    if merged.len() > 1 {
        let first = merged[0];
        let last = merged[merged.len() - 1];
        if first.0 <= -PI && last.0 + last.1 >= PI {
            merged.pop();
            merged[0] = (last.0, last.1 + first.1);
        }
    }
    merged
        .into_iter()
        .map(|(s, l)| (s, l.min(TAU)))
        .filter(|a| a.1 > 0.0)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn closed_square_around_p_covers_everything_once() {
        let sq = [
            DVec2::new(-1.0, -1.0),
            DVec2::new(1.0, -1.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(-1.0, 1.0),
            DVec2::new(-1.0, -1.0),
        ];
        let s = polyline(DVec2::new(0.3, -0.2), &sq).unwrap();
        assert!((s.covered - TAU).abs() < 1e-14, "covered {}", s.covered);
        assert!((s.winding - TAU).abs() < 1e-14, "winding {}", s.winding);
        let outside = polyline(DVec2::new(3.0, 0.5), &sq).unwrap();
        assert!(outside.winding.abs() < 1e-14, "winding {}", outside.winding);
        // Seen from (3, 0.5) the square spans from corner (1,-1) to corner (1,1)... the
        // extreme directions are to (−1,−1) and (−1, 1) and to (1,±1); the covered angle is
        // the angle between the two outermost rays, computed independently here.
        let p = DVec2::new(3.0, 0.5);
        let angles: Vec<f64> = sq
            .iter()
            .map(|q| {
                let d = *q - p;
                (-d.y).atan2_p(-d.x) // angle from the direction −x
            })
            .collect();
        let spread = angles.iter().copied().fold(f64::MIN, f64::max)
            - angles.iter().copied().fold(f64::MAX, f64::min);
        assert!(
            (outside.covered - spread).abs() < 1e-14,
            "covered {}",
            outside.covered
        );
    }

    #[test]
    fn a_curve_that_doubles_back_is_counted_once_in_covered() {
        // Out along y = 1 from x = -1 to x = 1, then back to x = 0: the covered set is the
        // first segment's [π/4, 3π/4]; the winding sum is −π/2 + π/4.
        let pts = [
            DVec2::new(-1.0, 1.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 2.0),
        ];
        let s = polyline(DVec2::ZERO, &pts).unwrap();
        assert!(
            (s.covered - FRAC_PI_2).abs() < 1e-15,
            "covered {}",
            s.covered
        );
        let back = (2.0_f64).atan2_p(0.0) - 1.0_f64.atan2_p(1.0);
        assert!(
            (s.winding - (-FRAC_PI_2 + back)).abs() < 1e-15,
            "winding {}",
            s.winding
        );
        assert_eq!(s.arcs.len(), 1, "one arc");
        assert!((s.arcs[0].0 - PI / 4.0).abs() < 1e-15, "arc start");
    }

    #[test]
    fn arcs_wrapping_through_zero_are_joined() {
        // A segment crossing the +x axis, seen from the origin.
        let s = polyline(DVec2::ZERO, &[DVec2::new(1.0, -1.0), DVec2::new(1.0, 1.0)]).unwrap();
        assert_eq!(s.arcs.len(), 1, "{:?}", s.arcs);
        assert!(
            (s.arcs[0].0 - 7.0 * PI / 4.0).abs() < 1e-15,
            "start {:?}",
            s.arcs
        );
        assert!((s.arcs[0].1 - FRAC_PI_2).abs() < 1e-15, "len {:?}", s.arcs);
    }

    #[test]
    fn arc_length_over_radius_and_errors() {
        assert!((arc(1.5, 0.5).unwrap() - 3.0).abs() < 1e-15, "s/r");
        assert_eq!(arc(1.0, 0.0).unwrap_err().field(), "r");
        assert_eq!(arc(-1.0, 1.0).unwrap_err().field(), "s");
        assert_eq!(arc(f64::NAN, 1.0).unwrap_err().field(), "s");
        let through = polyline(DVec2::ZERO, &[DVec2::new(-1.0, 0.0), DVec2::new(1.0, 0.0)]);
        assert!(
            through
                .unwrap_err()
                .to_string()
                .contains("passes through P"),
            "P on the curve"
        );
        assert_eq!(
            polyline(DVec2::ZERO, &[DVec2::X]).unwrap_err().field(),
            "points"
        );
    }

    #[test]
    fn far_short_segment_matches_two_atan() {
        // Segment of half-length h at distance d on its bisector: 2·atan(h/d).
        let (h, d) = (1e-6, 1e3);
        let s = polyline(DVec2::ZERO, &[DVec2::new(d, -h), DVec2::new(d, h)]).unwrap();
        let exact = 2.0 * (h / d).atan_p();
        assert!(
            (s.covered - exact).abs() <= 1e-15 * exact,
            "covered {}",
            s.covered
        );
    }
}
