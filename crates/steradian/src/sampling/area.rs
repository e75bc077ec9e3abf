//! Uniform area sampling of emitter surfaces.
//!
//! Each sampler returns an [`AreaSample`]: a point, the unit normal there and the area
//! pdf 1/A, in (length unit)⁻². [`AreaSample::solid_angle_pdf`] converts it to a pdf per
//! steradian seen from a receiver point; the irradiance estimator of a uniform
//! emitter of radiance L is then L cosθᵢ cosθₒ / (R² pdf_A).
use crate::math::Portable as _;

use super::warps::{invert_concentric_disk, sample_concentric_disk};
use super::{Frame, area_to_solid_angle_pdf};
use crate::geometry::{Disk, Polygon, Rectangle, Triangle};
use glam::{DVec2, DVec3};

/// A point sampled on a surface, with its unit normal and the area pdf.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AreaSample {
    /// The point on the surface.
    pub point: DVec3,
    /// The unit surface normal at `point` (the shape's right-hand / `normal` direction;
    /// outward for spheres).
    pub normal: DVec3,
    /// The pdf with respect to area, (length unit)⁻².
    pub pdf: f64,
}

impl AreaSample {
    /// The pdf per steradian of this sample seen from `p`,
    /// pdf_ω = pdf_A · R² / |cosθₒ| (see [`area_to_solid_angle_pdf`]; +∞ edge-on).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::sample_disk};
    /// // The centre of a disk R = 2 seen head-on from h = 3: pdf_ω = (1/(πR²))·h²/1.
    /// let d = Disk::new(DVec3::new(0.0, 0.0, 3.0), -DVec3::Z, 2.0)?;
    /// let s = sample_disk([0.5, 0.5], &d);
    /// let exact = 9.0 / (4.0 * std::f64::consts::PI);
    /// assert!((s.solid_angle_pdf(DVec3::ZERO) - exact).abs() < 1e-15);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn solid_angle_pdf(&self, p: DVec3) -> f64 {
        area_to_solid_angle_pdf(self.pdf, p, self.point, self.normal)
    }

    /// The geometry term of the area estimator seen from a one-sided receiver at `p`
    /// with unit normal `n`, for a two-sided emitter: G = max(0, cosθᵢ) |cosθₒ| / R²,
    /// where cosθᵢ = n·ω, cosθₒ = normal·ω, ω = (point − p)/R. 0 when R = 0 or R
    /// overflows; rescaled when R⁴ would overflow or underflow. For R below ~1e-154
    /// (a sample point touching the receiver) the true G can exceed `f64::MAX`, and +∞
    /// is then its correctly rounded value; the estimators count such a sample as a
    /// zero-pdf one instead of returning +∞.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // A point at (1, 0, 1) facing down, seen from the origin facing up:
    /// // cosθᵢ = cosθₒ = 1/√2 and R² = 2, so G = (1/2)/2 = 1/4.
    /// let s = AreaSample { point: DVec3::new(1.0, 0.0, 1.0), normal: -DVec3::Z, pdf: 1.0 };
    /// assert!((s.geometry_term(DVec3::ZERO, DVec3::Z) - 0.25).abs() < 1e-15);
    /// // Below the receiver's horizon it is 0.
    /// assert_eq!(s.geometry_term(DVec3::ZERO, -DVec3::Z), 0.0);
    /// ```
    #[must_use]
    pub fn geometry_term(&self, p: DVec3, n: DVec3) -> f64 {
        let d = self.point - p;
        let m = d.abs().max_element();
        if m == 0.0 || !m.is_finite() {
            return 0.0;
        }
        let r2 = d.length_squared();
        if !(r2.is_finite() && r2 * r2 >= f64::MIN_POSITIVE && (r2 * r2).is_finite()) {
            // R⁴ overflows or underflows: G is homogeneous of degree −2 in d.
            let dn = d / m;
            let r2 = dn.length_squared();
            let ci = n.dot(dn).max(0.0);
            let co = self.normal.dot(dn).abs();
            return ci * co / (r2 * r2) / m / m;
        }
        let ci = n.dot(d).max(0.0);
        let co = self.normal.dot(d).abs();
        ci * co / (r2 * r2)
    }
}

/// Uniform point on a triangle by the square-root map: barycentrics
/// b₀ = 1 − √u₀, b₁ = u₁√u₀, b₂ = 1 − b₀ − b₁; pdf = 1/A.
///
/// ```
/// use steradian::{geometry::Triangle, sampling::area::sample_triangle, DVec3};
/// let t = Triangle::new([DVec3::ZERO, DVec3::X, DVec3::Y]).unwrap();
/// let s = sample_triangle([0.0, 0.3], &t);
/// assert_eq!(s.point, DVec3::ZERO);
/// assert_eq!(s.pdf, 2.0);
/// ```
#[must_use]
pub fn sample_triangle(u: [f64; 2], tri: &Triangle) -> AreaSample {
    PlanarAreaSampler::triangle(tri).sample(u)
}

/// The area pdf of [`sample_triangle`]: 1/A on the triangle (not checked: any point).
///
/// ```
/// use steradian::{prelude::*, sampling::area::{sample_triangle, triangle_pdf}};
/// // Legs 3 and 4: A = 6, so the uniform pdf is 1/6, the pdf every sample carries.
/// let t = Triangle::new([DVec3::ZERO, 3.0 * DVec3::X, 4.0 * DVec3::Y])?;
/// assert!((triangle_pdf(&t) - 1.0 / 6.0).abs() < 1e-16);
/// assert_eq!(sample_triangle([0.3, 0.8], &t).pdf, triangle_pdf(&t));
/// # Ok::<(), steradian::Error>(())
/// ```
#[must_use]
pub fn triangle_pdf(tri: &Triangle) -> f64 {
    1.0 / tri.area()
}

/// Barycentrics (b₁, b₂) of the projection of x onto the plane of (a, b, c).
fn barycentric(a: DVec3, b: DVec3, c: DVec3, x: DVec3) -> (f64, f64) {
    let e1 = b - a;
    let e2 = c - a;
    let d = x - a;
    let n = e1.cross(e2);
    let nn = n.length_squared();
    (d.cross(e2).dot(n) / nn, e1.cross(d).dot(n) / nn)
}

/// Inverse of [`sample_triangle`]: √u₀ = b₁ + b₂, u₁ = b₁/(b₁ + b₂), from the
/// barycentrics of the projection of `x` onto the triangle's plane; `None` outside.
///
/// ```
/// use steradian::{prelude::*, sampling::area::{invert_triangle, sample_triangle}};
/// let t = Triangle::new([DVec3::ZERO, 3.0 * DVec3::X, DVec3::new(1.0, 2.0, 1.0)])?;
/// for u in [[0.3, 0.7], [0.9, 0.1], [0.05, 0.5]] {
///     let back = invert_triangle(sample_triangle(u, &t).point, &t).unwrap();
///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
/// }
/// assert_eq!(invert_triangle(DVec3::new(-1.0, 0.0, 0.0), &t), None); // outside
/// # Ok::<(), steradian::Error>(())
/// ```
#[must_use]
pub fn invert_triangle(x: DVec3, tri: &Triangle) -> Option<[f64; 2]> {
    let [a, b, c] = tri.vertices();
    let (b1, b2) = barycentric(a, b, c, x);
    let tol = 1e-12;
    if !(b1 >= -tol && b2 >= -tol && b1 + b2 <= 1.0 + tol) {
        return None;
    }
    let s = (b1 + b2).clamp(0.0, 1.0);
    let u1 = if s > 0.0 {
        (b1.max(0.0) / s).min(1.0)
    } else {
        0.0
    };
    Some([s * s, u1])
}

/// Uniform point on a rectangle: corner + u₀e₁ + u₁e₂; pdf = 1/(|e₁||e₂|).
///
/// ```
/// use steradian::{geometry::Rectangle, sampling::area::sample_rectangle, DVec3};
/// let r = Rectangle::new(DVec3::ZERO, [2.0 * DVec3::X, DVec3::Y]).unwrap();
/// let s = sample_rectangle([0.5, 0.5], &r);
/// assert_eq!(s.point, DVec3::new(1.0, 0.5, 0.0));
/// assert_eq!(s.pdf, 0.5);
/// ```
#[must_use]
pub fn sample_rectangle(u: [f64; 2], rect: &Rectangle) -> AreaSample {
    PlanarAreaSampler::rectangle(rect).sample(u)
}

/// The area pdf of [`sample_rectangle`], 1/A.
///
/// ```
/// use steradian::{prelude::*, sampling::area::{rectangle_pdf, sample_rectangle}};
/// // A 2 × 3 rectangle: the uniform pdf is 1/6, the pdf every sample carries.
/// let r = Rectangle::new(DVec3::ZERO, [2.0 * DVec3::X, 3.0 * DVec3::Z])?;
/// assert!((rectangle_pdf(&r) - 1.0 / 6.0).abs() < 1e-16);
/// assert_eq!(sample_rectangle([0.3, 0.8], &r).pdf, rectangle_pdf(&r));
/// # Ok::<(), steradian::Error>(())
/// ```
#[must_use]
pub fn rectangle_pdf(rect: &Rectangle) -> f64 {
    1.0 / rect.area()
}

/// Inverse of [`sample_rectangle`]: uₖ = (x − corner)·eₖ/|eₖ|²; `None` outside.
///
/// ```
/// use steradian::{prelude::*, sampling::area::{invert_rectangle, sample_rectangle}};
/// let r = Rectangle::new(DVec3::new(1.0, 0.0, 2.0), [DVec3::new(1.0, 1.0, 0.0), 2.0 * DVec3::Z])?;
/// for u in [[0.3, 0.7], [0.9, 0.1], [0.0, 0.5]] {
///     let back = invert_rectangle(sample_rectangle(u, &r).point, &r).unwrap();
///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
/// }
/// assert_eq!(invert_rectangle(DVec3::ZERO, &r), None); // outside
/// # Ok::<(), steradian::Error>(())
/// ```
#[must_use]
pub fn invert_rectangle(x: DVec3, rect: &Rectangle) -> Option<[f64; 2]> {
    let [e1, e2] = rect.edges();
    let d = x - rect.corner();
    let u = [
        d.dot(e1) / e1.length_squared(),
        d.dot(e2) / e2.length_squared(),
    ];
    let tol = 1e-12;
    if u.iter().all(|v| (-tol..=1.0 + tol).contains(v)) {
        Some([u[0].clamp(0.0, 1.0), u[1].clamp(0.0, 1.0)])
    } else {
        None
    }
}

/// Uniform point on a disk by the concentric map, in the frame of the disk's normal;
/// pdf = 1/(πR²).
///
/// ```
/// use steradian::{geometry::Disk, sampling::area::sample_disk, DVec3};
/// let d = Disk::new(DVec3::Z, DVec3::Z, 2.0).unwrap();
/// let s = sample_disk([0.5, 0.5], &d);
/// assert_eq!(s.point, DVec3::Z);
/// assert!((s.pdf - 0.25 / std::f64::consts::PI).abs() < 1e-17);
/// ```
#[must_use]
pub fn sample_disk(u: [f64; 2], disk: &Disk) -> AreaSample {
    PlanarAreaSampler::disk(disk).sample(u)
}

/// Uniform area sampling of a triangle, rectangle or disk with everything that does
/// not depend on u (edges, unit normal, pdf 1/A, the disk's frame) computed once, for
/// estimators that draw many samples from one emitter. Same maps and pdfs as
/// [`sample_triangle`], [`sample_rectangle`] and [`sample_disk`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarAreaSampler {
    origin: DVec3,
    e1: DVec3,
    e2: DVec3,
    normal: DVec3,
    pdf: f64,
    map: PlanarMap,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum PlanarMap {
    /// b₁ = u₁√u₀, b₂ = (1 − u₁)√u₀ on the edges e₁, e₂ from `origin`.
    Triangle,
    /// origin + u₀e₁ + u₁e₂.
    Parallelogram,
    /// Concentric disk map in the frame (e₁, e₂) = R·(t, b).
    Disk,
}

impl PlanarAreaSampler {
    /// The sampler of a triangle: pdf = 1/A.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::{PlanarAreaSampler, sample_triangle}};
    /// // Legs 3 and 4: A = 6, pdf 1/6; the same points as `sample_triangle`.
    /// let t = Triangle::new([DVec3::ZERO, 3.0 * DVec3::X, 4.0 * DVec3::Y])?;
    /// let sampler = PlanarAreaSampler::triangle(&t);
    /// assert!((sampler.sample([0.3, 0.8]).pdf - 1.0 / 6.0).abs() < 1e-16);
    /// assert_eq!(sampler.sample([0.3, 0.8]), sample_triangle([0.3, 0.8], &t));
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn triangle(tri: &Triangle) -> Self {
        let [a, b, c] = tri.vertices();
        Self {
            origin: a,
            e1: b - a,
            e2: c - a,
            normal: tri.normal(),
            pdf: 1.0 / tri.area(),
            map: PlanarMap::Triangle,
        }
    }

    /// The sampler of a rectangle: pdf = 1/(|e₁||e₂|).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::{PlanarAreaSampler, sample_rectangle}};
    /// // A 2 × 3 rectangle: pdf 1/6; the same points as `sample_rectangle`.
    /// let r = Rectangle::new(DVec3::ZERO, [2.0 * DVec3::X, 3.0 * DVec3::Y])?;
    /// let sampler = PlanarAreaSampler::rectangle(&r);
    /// assert!((sampler.sample([0.3, 0.8]).pdf - 1.0 / 6.0).abs() < 1e-16);
    /// assert_eq!(sampler.sample([0.3, 0.8]), sample_rectangle([0.3, 0.8], &r));
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn rectangle(rect: &Rectangle) -> Self {
        let [e1, e2] = rect.edges();
        Self {
            origin: rect.corner(),
            e1,
            e2,
            normal: rect.normal(),
            pdf: 1.0 / rect.area(),
            map: PlanarMap::Parallelogram,
        }
    }

    /// The sampler of a disk: pdf = 1/(πR²).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::PlanarAreaSampler};
    /// let d = Disk::new(DVec3::Z, DVec3::new(1.0, 1.0, 0.0), 2.0)?;
    /// let sampler = PlanarAreaSampler::disk(&d);
    /// for u in [[0.3, 0.8], [0.99, 0.5], [0.1, 0.0]] {
    ///     let s = sampler.sample(u);
    ///     let x = s.point - d.center();
    ///     assert!(x.length() <= 2.0 + 1e-15 && x.dot(d.normal()).abs() < 1e-15); // on it
    ///     assert!((s.pdf - 0.25 / std::f64::consts::PI).abs() < 1e-17); // 1/(πR²)
    /// }
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn disk(disk: &Disk) -> Self {
        let f = Frame::from_unit_normal(disk.normal());
        Self {
            origin: disk.center(),
            e1: f.t * disk.radius(),
            e2: f.b * disk.radius(),
            normal: disk.normal(),
            pdf: 1.0 / disk.area(),
            map: PlanarMap::Disk,
        }
    }

    /// A uniform point, the shape's unit normal, pdf = 1/A.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::PlanarAreaSampler};
    /// // Uniform points average to the centroid (v₀ + v₁ + v₂)/3 (a 100 × 100 grid of u).
    /// let v = [DVec3::ZERO, 3.0 * DVec3::X, DVec3::new(0.0, 3.0, 3.0)];
    /// let sampler = PlanarAreaSampler::triangle(&Triangle::new(v)?);
    /// let grid = (0..10_000).map(|i| [(i / 100) as f64 + 0.5, (i % 100) as f64 + 0.5]);
    /// let mean = grid.map(|u| sampler.sample([u[0] / 100.0, u[1] / 100.0]).point).sum::<DVec3>();
    /// assert!((mean / 10_000.0 - DVec3::new(1.0, 1.0, 1.0)).length() < 1e-3);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn sample(&self, u: [f64; 2]) -> AreaSample {
        let (a, b) = match self.map {
            PlanarMap::Triangle => {
                let su = u[0].max(0.0).sqrt();
                let b1 = u[1] * su;
                (b1, su - b1) // b₂ = (1 − u₁)√u₀
            }
            PlanarMap::Parallelogram => (u[0], u[1]),
            PlanarMap::Disk => {
                let p = sample_concentric_disk(u);
                (p.x, p.y)
            }
        };
        AreaSample {
            point: self.origin + a * self.e1 + b * self.e2,
            normal: self.normal,
            pdf: self.pdf,
        }
    }
}

/// The area pdf of [`sample_disk`], 1/(πR²).
///
/// ```
/// use steradian::{prelude::*, sampling::area::{disk_pdf, sample_disk}};
/// let d = Disk::new(DVec3::ZERO, DVec3::Z, 0.5)?;
/// assert!((disk_pdf(&d) - 4.0 / std::f64::consts::PI).abs() < 1e-15); // 1/(π·0.25)
/// assert_eq!(sample_disk([0.3, 0.8], &d).pdf, disk_pdf(&d));
/// # Ok::<(), steradian::Error>(())
/// ```
#[must_use]
pub fn disk_pdf(disk: &Disk) -> f64 {
    1.0 / disk.area()
}

/// Inverse of [`sample_disk`] for a point on (or projected onto) the disk's plane;
/// `None` outside the disk.
///
/// ```
/// use steradian::{prelude::*, sampling::area::{invert_disk, sample_disk}};
/// let d = Disk::new(DVec3::new(1.0, 2.0, 3.0), DVec3::new(0.0, 1.0, 1.0), 2.0)?;
/// for u in [[0.3, 0.7], [0.9, 0.1], [0.5, 0.95]] {
///     let back = invert_disk(sample_disk(u, &d).point, &d).unwrap();
///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
/// }
/// assert_eq!(invert_disk(d.center() + 3.0 * DVec3::X, &d), None); // beyond the rim
/// # Ok::<(), steradian::Error>(())
/// ```
#[must_use]
pub fn invert_disk(x: DVec3, disk: &Disk) -> Option<[f64; 2]> {
    let f = Frame::from_unit_normal(disk.normal());
    let d = x - disk.center();
    invert_concentric_disk(DVec2::new(d.dot(f.t), d.dot(f.b)) / disk.radius())
}

/// A convex polygon fanned from vertex 0 into triangles (v₀, vₖ, vₖ₊₁), with a CDF
/// over their areas, for uniform area sampling; pdf = 1/A.
#[derive(Debug, Clone, PartialEq)]
pub struct PolygonAreaSampler {
    vertices: Vec<DVec3>,
    normal: DVec3,
    /// Cumulative area fractions, one per fan triangle; the last is 1.
    cdf: Vec<f64>,
    area: f64,
}

impl PolygonAreaSampler {
    /// The sampler of a validated polygon (the fan of a convex polygon covers it
    /// exactly; zero-area fan triangles from collinear vertices get weight 0).
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::PolygonAreaSampler};
    /// // A regular hexagon of circumradius 1: A = 3√3/2, pdf 1/A.
    /// let hex: Vec<DVec3> = (0..6)
    ///     .map(|k| (k as f64 * std::f64::consts::FRAC_PI_3).sin_cos())
    ///     .map(|(s, c)| DVec3::new(c, s, 0.0))
    ///     .collect();
    /// let sampler = PolygonAreaSampler::new(&Polygon::new(hex)?);
    /// assert!((sampler.pdf() - 2.0 / (3.0 * 3f64.sqrt())).abs() < 1e-15);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn new(poly: &Polygon) -> Self {
        let v = poly.vertices().to_vec();
        // Relative areas on edges scaled by an exact power of two (|coordinates| up to
        // 1e150 would overflow the cross products; the CDF is scale-free).
        let s = v
            .iter()
            .map(|x| (*x - v[0]).abs().max_element())
            .fold(0.0, f64::max);
        let f = 2f64.powi(-(s.log2_p().floor() as i32));
        let areas: Vec<f64> = (1..v.len() - 1)
            .map(|k| 0.5 * ((v[k] - v[0]) * f).cross((v[k + 1] - v[0]) * f).length())
            .collect();
        let scaled_total: f64 = areas.iter().sum();
        let total = poly.area();
        let mut acc = 0.0;
        let mut cdf: Vec<f64> = areas
            .iter()
            .map(|a| {
                acc += a;
                acc / scaled_total
            })
            .collect();
        if let Some(last) = cdf.last_mut() {
            *last = 1.0;
        }
        Self {
            vertices: v,
            normal: poly.normal(),
            cdf,
            area: total,
        }
    }

    /// The area A of the polygon.
    #[must_use]
    pub fn area(&self) -> f64 {
        self.area
    }

    /// Uniform point: u₀ picks fan triangle k by the area CDF and is rescaled to
    /// [0, 1) within it; then the square-root map of [`sample_triangle`]. pdf = 1/A.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::PolygonAreaSampler};
    /// // A "house" (the square 0..2 and a roof up to (1, 3)): its centroid is at
    /// // y = (4·1 + 1·(2 + 1/3)) / 5 = 19/15, and uniform points average to it.
    /// let house = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (1.0, 3.0), (0.0, 2.0)];
    /// let poly = Polygon::new(house.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect())?;
    /// let sampler = PolygonAreaSampler::new(&poly);
    /// let n = 200;
    /// let mean = (0..n * n)
    ///     .map(|i| [((i / n) as f64 + 0.5) / n as f64, ((i % n) as f64 + 0.5) / n as f64])
    ///     .map(|u| sampler.sample(u).point)
    ///     .sum::<DVec3>() / (n * n) as f64;
    /// assert!((mean - DVec3::new(1.0, 19.0 / 15.0, 0.0)).length() < 1e-3);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn sample(&self, u: [f64; 2]) -> AreaSample {
        let (k, u0) = pick(&self.cdf, u[0]);
        let v = &self.vertices;
        let (a, b, c) = (v[0], v[k + 1], v[k + 2]);
        let su = u0.max(0.0).sqrt();
        let b1 = u[1] * su;
        let b2 = su - b1;
        AreaSample {
            point: a + b1 * (b - a) + b2 * (c - a),
            normal: self.normal,
            pdf: 1.0 / self.area,
        }
    }

    /// The area pdf, 1/A.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::PolygonAreaSampler};
    /// // The unit square as a polygon: A = 1, pdf 1, the pdf every sample carries.
    /// let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
    /// let poly = Polygon::new(square.iter().map(|&(x, y)| DVec3::new(x, y, 2.0)).collect())?;
    /// let sampler = PolygonAreaSampler::new(&poly);
    /// assert!((sampler.pdf() - 1.0).abs() < 1e-15);
    /// assert_eq!(sampler.sample([0.3, 0.8]).pdf, sampler.pdf());
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn pdf(&self) -> f64 {
        1.0 / self.area
    }

    /// Inverse of [`PolygonAreaSampler::sample`]; `None` outside the polygon.
    ///
    /// ```
    /// use steradian::{prelude::*, sampling::area::PolygonAreaSampler};
    /// let house = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (1.0, 3.0), (0.0, 2.0)];
    /// let poly = Polygon::new(house.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect())?;
    /// let sampler = PolygonAreaSampler::new(&poly);
    /// for u in [[0.3, 0.7], [0.9, 0.1], [0.55, 0.5]] {
    ///     let back = sampler.invert(sampler.sample(u).point).unwrap();
    ///     assert!((back[0] - u[0]).abs() < 1e-12 && (back[1] - u[1]).abs() < 1e-12);
    /// }
    /// assert_eq!(sampler.invert(DVec3::new(0.0, 3.0, 0.0)), None); // beside the roof
    /// # Ok::<(), steradian::Error>(())
    /// ```
    #[must_use]
    pub fn invert(&self, x: DVec3) -> Option<[f64; 2]> {
        let v = &self.vertices;
        let tol = 1e-12;
        for k in 0..self.cdf.len() {
            let lo = if k == 0 { 0.0 } else { self.cdf[k - 1] };
            let w = self.cdf[k] - lo;
            if w <= 0.0 {
                continue;
            }
            let (b1, b2) = barycentric(v[0], v[k + 1], v[k + 2], x);
            if b1 >= -tol && b2 >= -tol && b1 + b2 <= 1.0 + tol {
                let s = (b1 + b2).clamp(0.0, 1.0);
                let u1 = if s > 0.0 {
                    (b1.max(0.0) / s).min(1.0)
                } else {
                    0.0
                };
                return Some([lo + w * s * s, u1]);
            }
        }
        None
    }
}

/// Picks the bin k with cdf[k−1] ≤ u < cdf[k] and returns it with u rescaled to
/// [0, 1) inside the bin (bins of zero width are never picked).
pub(crate) fn pick(cdf: &[f64], u: f64) -> (usize, f64) {
    let k = cdf.partition_point(|&c| c <= u).min(cdf.len() - 1);
    let lo = if k == 0 { 0.0 } else { cdf[k - 1] };
    let w = cdf[k] - lo;
    let t = if w > 0.0 {
        ((u - lo) / w).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (k, t)
}

// The sphere's samplers (whole surface, and the cap seen from P) live in their own file;
// their paths stay `sampling::area::…`.
pub use super::area_sphere::{SphereCapSampler, invert_sphere, sample_sphere, sphere_pdf};
