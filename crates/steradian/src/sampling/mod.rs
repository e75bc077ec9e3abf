//! Sampling of directions and points for Monte Carlo estimators.
//!
//! Every sampler is a trio kept side by side (after pbrt-v4's `util/sampling.h`):
//! `sample_x(u, …)` maps a point u ∈ [0, 1)² to a direction or a point and its pdf,
//! `x_pdf(…)` evaluates that pdf, and `invert_x(…)` maps a direction or point back
//! to the u that produces it.
//!
//! ## Conventions
//! * Directions are unit [`DVec3`]s. The hemisphere, cosine, cone and (θ, φ) warps
//!   work in a local frame whose +Z is the receiver normal (or the cone axis); use
//!   [`Frame`] to go to and from world space. The shape samplers work in world space.
//! * Direction pdfs are with respect to solid angle, in sr⁻¹; point pdfs are with
//!   respect to area, in (length unit)⁻², and say so.
//! * **A zero pdf is a valid sample with zero contribution.** A sample whose pdf is 0
//!   (e.g. a cosine sample exactly on the horizon) must be counted in the estimator
//!   with contribution 0; never divide by it. Likewise an infinite pdf (a point seen
//!   exactly edge-on, or θ = 0 in the (θ, φ) map) has weight 1/pdf = 0.
//! * The inverses return `None` for a direction or point outside the sampler's domain.
//!
//! ## Modules
//! * [`warps`]: sphere, hemisphere, cosine (concentric and direct), cone, (θ, φ).
//! * [`area`]: uniform points on triangles, polygons, rectangles, disks, spheres.
//! * [`spherical_triangle`]: uniform solid-angle sampling of a triangle (Arvo 1995
//!   and a cancellation-free variant).
//! * [`spherical_rectangle`]: uniform solid-angle sampling of a rectangle (Ureña,
//!   Fajardo and King 2013).
//! * [`polygon`]: solid-angle and projected-solid-angle sampling of a convex polygon.
//! * [`points`]: random, jittered and Owen-scrambled Sobol' point sets.

// `!(x > 0.0)` is deliberate throughout: unlike `x <= 0.0` it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// The docs use the papers' math notation (pdf_A, r_in, E⊥), not code identifiers.
#![allow(clippy::doc_markdown)]
use crate::math::Portable as _;

pub mod area;
mod area_sphere;
pub mod points;
pub mod polygon;
pub mod small;
pub mod spherical_rectangle;
pub mod spherical_triangle;
pub mod warps;
mod warps_theta_phi;

use crate::error::Result;
use crate::geometry::unit;
use crate::math::orthonormal_basis;
use glam::DVec3;

/// A sampled direction and its pdf with respect to solid angle (sr⁻¹).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DirectionSample {
    /// The unit direction.
    pub dir: DVec3,
    /// The pdf at `dir`, in sr⁻¹; 0 is a valid value (zero contribution).
    pub pdf: f64,
}

/// An orthonormal right-handed frame (t, b, n): local coordinates (x, y, z) mean
/// x·t + y·b + z·n, so the local +Z axis is n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// First tangent.
    pub t: DVec3,
    /// Second tangent, n × t.
    pub b: DVec3,
    /// The normal, local +Z.
    pub n: DVec3,
}

impl Frame {
    /// The frame with normal along `n` (any non-zero length), completed by
    /// [`orthonormal_basis`].
    ///
    /// # Errors
    /// `normal: must be finite`, `normal: must be non-zero`.
    ///
    /// ```
    /// use steradian::{sampling::Frame, DVec3};
    /// let f = Frame::from_normal(DVec3::new(0.0, 0.0, 2.0)).unwrap();
    /// assert_eq!(f.n, DVec3::Z);
    /// let v = DVec3::new(0.3, -0.4, 0.5);
    /// assert!((f.to_world(f.to_local(v)) - v).length() < 1e-15);
    /// ```
    pub fn from_normal(n: DVec3) -> Result<Self> {
        Ok(Self::from_unit_normal(unit("normal", n)?))
    }

    /// The frame with normal `n`, which must already be unit length (not checked).
    #[must_use]
    pub fn from_unit_normal(n: DVec3) -> Self {
        let (t, b) = orthonormal_basis(n);
        Self { t, b, n }
    }

    /// Local coordinates (v·t, v·b, v·n) of a world vector.
    #[must_use]
    pub fn to_local(&self, v: DVec3) -> DVec3 {
        DVec3::new(v.dot(self.t), v.dot(self.b), v.dot(self.n))
    }

    /// The world vector x·t + y·b + z·n of local coordinates (x, y, z).
    #[must_use]
    pub fn to_world(&self, v: DVec3) -> DVec3 {
        v.x * self.t + v.y * self.b + v.z * self.n
    }
}

/// Converts an area pdf at a surface point to a solid-angle pdf seen from `p`:
/// pdf_ω = pdf_A · R² / |cosθₒ|, with R = |x − p| and cosθₒ = n·(p − x)/R.
///
/// Zero-safe: returns 0 when `pdf_area` is 0, and +∞ when the point is seen exactly
/// edge-on (cosθₒ = 0) or coincides with `p` (R = 0) — a sample of weight
/// 1/pdf = 0, not a NaN.
///
/// ```
/// use steradian::{sampling::area_to_solid_angle_pdf, DVec3};
/// // A point 2 units straight above, facing p: pdf_ω = pdf_A · 4.
/// let pdf = area_to_solid_angle_pdf(0.5, DVec3::ZERO, DVec3::new(0.0, 0.0, 2.0), -DVec3::Z);
/// assert_eq!(pdf, 2.0);
/// ```
#[must_use]
pub fn area_to_solid_angle_pdf(pdf_area: f64, p: DVec3, x: DVec3, normal: DVec3) -> f64 {
    if pdf_area == 0.0 {
        return 0.0;
    }
    let d = x - p;
    let r2 = d.length_squared();
    if !(r2.is_finite() && r2 >= f64::MIN_POSITIVE) {
        // R² overflows or underflows (p ~1e300 away or ~1e-160 close): the same
        // formula on d/m, m = max |dᵢ|, times m² (+∞ when that overflows).
        let m = d.abs().max_element();
        if m == 0.0 || !m.is_finite() {
            return f64::INFINITY;
        }
        let dn = d / m;
        let (r2, cos_r) = (dn.length_squared(), normal.dot(dn).abs());
        if cos_r == 0.0 {
            return f64::INFINITY;
        }
        // Numerator first: it may underflow to 0 or overflow to ∞, but a finite
        // non-zero cos_r keeps the quotient a number (never ∞ · 0).
        return (pdf_area * m * m * (r2 * r2.sqrt())) / cos_r;
    }
    let cos_r = normal.dot(d).abs(); // |cosθₒ| · R
    if cos_r == 0.0 {
        return f64::INFINITY;
    }
    // pdf_A R² / |cosθₒ| = pdf_A R³ / |n·d|.
    pdf_area * r2 * r2.sqrt() / cos_r
}

/// Unit vectors â = a/|a|, b̂ = b/|b| and their difference b̂ − â computed without
/// cancellation from the exact edge e = b − a:
/// b̂ − â = e/|b| − a·(e·(a + b)) / ((|a| + |b|)|a||b|).
pub(crate) fn unit_difference(a: DVec3, b: DVec3, e: DVec3) -> DVec3 {
    let la = a.length();
    let lb = b.length();
    e / lb - a * (e.dot(a + b) / ((la + lb) * la * lb))
}

/// Unsigned solid angle of the triangle (a, b, c) seen from the origin
/// (Van Oosterom–Strackee with atan2, triple product from edge differences).
pub(crate) fn triangle_solid_angle(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let triple = (b - a).cross(c - a).dot(a);
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let denom = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    (2.0 * triple.atan2_p(denom)).abs()
}
