//! Depth order of two shapes seen from P: where one is nearer than the other.
use super::circle::Circle;
use super::spherical::Piece;
use glam::DVec3;

/// A shape as the visibility computation sees it (vectors relative to P, scaled).
#[derive(Debug, Clone)]
pub(crate) enum Body {
    /// A polygon: its projection (an oriented piece), the unit normal of its plane
    /// pointing away from P and the plane's distance c > 0 from P.
    Poly {
        verts: Piece,
        normal: DVec3,
        offset: f64,
    },
    /// A disk: its rim, plane normal away from P and distance c > 0.
    Disk {
        circle: Circle,
        center: DVec3,
        radius: f64,
        normal: DVec3,
        offset: f64,
    },
    /// A sphere: its silhouette circle, centre and radius.
    Sphere {
        circle: Circle,
        center: DVec3,
        radius: f64,
    },
    /// A planar shape whose plane contains P: it covers no solid angle.
    Flat,
}

/// Where `b` is nearer than `a`, as seen from P.
pub(crate) enum Hider {
    /// Nowhere.
    Never,
    /// On proj(b) ∩ {cut·d ≥ 0} (no cut: all of proj(b)); b polygonal.
    Polygon { verts: Piece, cut: Option<DVec3> },
    /// On all of the cone of b (a disk or a sphere).
    Cone(Circle),
}

/// Which sides of the plane {x : normal·x = offset} a body reaches: (beyond, before),
/// beyond meaning farther from P than the plane. Values within rounding of the plane
/// count as on it.
fn span(body: &Body, normal: DVec3, offset: f64) -> (bool, bool) {
    let classify = |lo: f64, hi: f64, size: f64| {
        let tol = 16.0 * f64::EPSILON * (size + offset);
        (hi - offset > tol, lo - offset < -tol)
    };
    match body {
        Body::Poly { verts, .. } => {
            let (mut beyond, mut before) = (false, false);
            for x in verts {
                let h = normal.dot(*x);
                let (a, b) = classify(h, h, x.length());
                beyond |= a;
                before |= b;
            }
            (beyond, before)
        }
        Body::Disk {
            center,
            radius,
            normal: m,
            ..
        } => {
            let h = normal.dot(*center);
            let reach = radius * (normal - normal.dot(*m) * *m).length();
            classify(h - reach, h + reach, center.length() + radius)
        }
        Body::Sphere { center, radius, .. } => {
            let h = normal.dot(*center);
            classify(h - radius, h + radius, center.length() + radius)
        }
        Body::Flat => (false, false),
    }
}

fn plane(body: &Body) -> Option<(DVec3, f64)> {
    match body {
        Body::Poly { normal, offset, .. } | Body::Disk { normal, offset, .. } => {
            Some((*normal, *offset))
        }
        _ => None,
    }
}

/// The region where `b` is nearer than `a`; `Err(())` where the order cannot be
/// certified (a sphere cutting the other's plane, two curved shapes). `b_first` breaks
/// the tie for coplanar shapes (the earlier one is in front).
///
/// For two planar shapes with normals nᵢ (away from P) and distances cᵢ, b is nearer along
/// d exactly where m·d > 0, m = c_a n_b − c_b n_a: the great circle through P and the line
/// where the planes meet. When b lies wholly on P's side of a's plane, or a wholly
/// beyond b's plane, b is nearer wherever both are seen, and no cut is needed; when
/// the reverse holds, b is never nearer.
pub(crate) fn hider(a: &Body, b: &Body, b_first: bool) -> Result<Hider, ()> {
    let b_region = |cut: Option<DVec3>| match b {
        Body::Poly { verts, .. } => Ok(Hider::Polygon {
            verts: verts.clone(),
            cut,
        }),
        Body::Disk { circle, .. } | Body::Sphere { circle, .. }
            if cut.is_none() && circle.radius() > 0.0 =>
        {
            Ok(Hider::Cone(*circle))
        }
        _ => Err(()),
    };
    if matches!(a, Body::Flat) || matches!(b, Body::Flat) {
        return Ok(Hider::Never);
    }
    if let Some((na, ca)) = plane(a) {
        let (beyond, before) = span(b, na, ca);
        if !beyond && !before {
            return if b_first {
                b_region(None)
            } else {
                Ok(Hider::Never)
            };
        }
        if !beyond {
            return b_region(None);
        }
        if !before {
            return Ok(Hider::Never);
        }
    }
    if let Some((nb, cb)) = plane(b) {
        let (beyond, before) = span(a, nb, cb);
        if !before {
            return b_region(None);
        }
        if !beyond {
            return Ok(Hider::Never);
        }
        if let Some((na, ca)) = plane(a) {
            return b_region(Some(ca * nb - cb * na));
        }
    }
    Err(())
}
