//! Analytic irradiance E(p, n) = ∫Ω L cosθᵢ dω at a one-sided receiver, in W m⁻², from
//! uniform Lambertian emitters (radiance L in W m⁻² sr⁻¹) and skies.
use crate::math::Portable as _;

use crate::error::{Error, Result};
use crate::geometry::{Disk, Receiver, Shape, Sphere};
use glam::DVec3;

/// A uniform Lambertian emitter: a shape, its radiance L ≥ 0 and whether both faces emit.
#[derive(Debug, Clone, PartialEq)]
pub struct Emitter {
    shape: Shape,
    radiance: f64,
    two_sided: bool,
}

impl Emitter {
    /// An emitter. A one-sided (`two_sided = false`) planar emitter emits toward its
    /// normal only; a sphere emits outward either way.
    ///
    /// # Errors
    /// `radiance: must be finite`, `radiance: must be >= 0`,
    /// `radiance: too large (at most 1e300)` ([`MAX_RADIANCE`]).
    pub fn new(shape: Shape, radiance: f64, two_sided: bool) -> Result<Self> {
        check_radiance(radiance)?;
        Ok(Self {
            shape,
            radiance,
            two_sided,
        })
    }

    /// The shape.
    #[must_use]
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// The radiance L.
    #[must_use]
    pub fn radiance(&self) -> f64 {
        self.radiance
    }

    /// Whether both faces emit.
    #[must_use]
    pub fn two_sided(&self) -> bool {
        self.two_sided
    }
}

/// The angular radiance profile of a sky over the receiver's hemisphere (θ from the
/// receiver normal).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SkyModel {
    /// L(θ) = L₀.
    Uniform,
    /// L(θ) = L₀ cosθ.
    CosTheta,
    /// L(θ) = L₀ for θ < α, else 0 (α = `half_angle`, radians).
    Cap {
        /// The half-angle α in (0, π].
        half_angle: f64,
    },
}

/// A sky: a model and its radiance L₀ ≥ 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sky {
    model: SkyModel,
    radiance: f64,
}

impl Sky {
    /// A sky.
    ///
    /// # Errors
    /// `radiance: must be >= 0`, `radiance: too large (at most 1e300)`
    /// ([`MAX_RADIANCE`]), `half_angle: must be in (0, pi]`.
    pub fn new(model: SkyModel, radiance: f64) -> Result<Self> {
        check_radiance(radiance)?;
        if let SkyModel::Cap { half_angle } = model {
            crate::error::finite("half_angle", half_angle)?;
            if !(half_angle > 0.0 && half_angle <= std::f64::consts::PI) {
                return Err(Error::invalid(
                    "half_angle",
                    format!("must be in (0, pi] (got {half_angle})"),
                ));
            }
        }
        Ok(Self { model, radiance })
    }

    /// The model.
    #[must_use]
    pub fn model(&self) -> SkyModel {
        self.model
    }

    /// L₀.
    #[must_use]
    pub fn radiance(&self) -> f64 {
        self.radiance
    }
}

/// The largest radiance an emitter or a sky accepts (W m⁻² sr⁻¹): far beyond any
/// physical source (the Sun's is ≈ 2e7), and small enough that sums and products with
/// π, 2π and the weights of the estimators never overflow.
pub const MAX_RADIANCE: f64 = 1e300;

fn check_radiance(radiance: f64) -> Result<f64> {
    crate::error::finite("radiance", radiance)?;
    if radiance < 0.0 {
        return Err(Error::invalid(
            "radiance",
            format!("must be >= 0 (got {radiance})"),
        ));
    }
    if radiance > MAX_RADIANCE {
        return Err(Error::invalid(
            "radiance",
            format!("too large (at most 1e300; got {radiance})"),
        ));
    }
    Ok(radiance)
}

/// The radiance L(θ) of a sky in a direction at polar angle θ from the receiver normal,
/// given as `cos_theta` = cosθ, in W m⁻² sr⁻¹.
///
/// * `Uniform`: L₀; `CosTheta`: L₀ cosθ; `Cap { half_angle: α }`: L₀ for θ < α, else 0.
/// * Every model is 0 on and below the horizon (cosθ ≤ 0) and for a non-finite
///   `cos_theta`; `cos_theta` above 1 is read as 1.
///
/// This is the integrand the Monte Carlo and quadrature estimators of
/// [`sky_irradiance`] sample: E = ∫ L(θ) cosθ dω over the upper hemisphere.
///
/// ```
/// use steradian::radiometry::{sky_radiance, Sky, SkyModel};
/// let sky = Sky::new(SkyModel::Cap { half_angle: 0.3 }, 2.0).unwrap();
/// assert_eq!(sky_radiance(&sky, 1.0), 2.0);
/// assert_eq!(sky_radiance(&sky, 0.3_f64.cos() - 1e-9), 0.0);
/// assert_eq!(sky_radiance(&sky, -0.5), 0.0);
/// ```
#[must_use]
pub fn sky_radiance(sky: &Sky, cos_theta: f64) -> f64 {
    if cos_theta.is_nan() || cos_theta <= 0.0 {
        return 0.0;
    }
    let c = cos_theta.min(1.0);
    match sky.model() {
        SkyModel::Uniform => sky.radiance(),
        SkyModel::CosTheta => sky.radiance() * c,
        SkyModel::Cap { half_angle } => {
            // θ < α ⟺ cosθ > cosα for θ, α in [0, π].
            if c > half_angle.cos_p() {
                sky.radiance()
            } else {
                0.0
            }
        }
    }
}

/// Irradiance of a sky over the receiver's hemisphere, E = ∫ L(θ) cosθ dω, in W m⁻².
///
/// * `Uniform`: E = πL₀.
/// * `CosTheta`: E = 2πL₀/3.
/// * `Cap { half_angle: α }`: E = πL₀ sin²α for α ≤ π/2, and πL₀ for α > π/2 (the
///   part of the cap below the horizon contributes nothing).
///
/// ```
/// use steradian::radiometry::{sky_irradiance, Sky, SkyModel};
/// let pi = std::f64::consts::PI;
/// let uniform = Sky::new(SkyModel::Uniform, 1.0).unwrap();
/// assert!((sky_irradiance(&uniform) - pi).abs() < 1e-15);
/// let cap = Sky::new(SkyModel::Cap { half_angle: pi / 6.0 }, 1.0).unwrap();
/// assert!((sky_irradiance(&cap) - pi / 4.0).abs() < 1e-15);
/// ```
#[must_use]
pub fn sky_irradiance(sky: &Sky) -> f64 {
    use std::f64::consts::{FRAC_PI_2, PI};
    let l0 = sky.radiance();
    match sky.model() {
        SkyModel::Uniform => PI * l0,
        SkyModel::CosTheta => 2.0 * PI * l0 / 3.0,
        SkyModel::Cap { half_angle } => {
            if half_angle >= FRAC_PI_2 {
                PI * l0
            } else {
                let s = half_angle.sin_p();
                PI * l0 * s * s
            }
        }
    }
}

/// A power of two k with k·s in [2⁻⁵⁰, 2⁵⁰] for a positive finite scale s (1 when s is
/// already moderate), so that products of coordinates neither overflow nor underflow.
/// Multiplying by a power of two is exact.
fn exact_rescale(s: f64) -> f64 {
    if (1e-100..=1e100).contains(&s) {
        1.0
    } else {
        let e = s.log2_p().round().clamp(-1000.0, 1000.0) as i32;
        // 2^(-e) in two halves, each a normal number.
        let half = -e / 2;
        2.0_f64.powi(half) * 2.0_f64.powi(-e - half)
    }
}

/// atan2(y, x) for y ≥ 0 (an angle in [0, π]) through one `atan` of a ratio of at most
/// 1 in magnitude: as accurate as atan2 and faster (the octant is chosen by comparison).
#[inline]
fn angle_from(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, PI};
    if x >= y {
        (y / x).atan_p()
    } else if x > -y {
        FRAC_PI_2 - (x / y).atan_p()
    } else {
        PI + (y / x).atan_p()
    }
}

/// Running Lambert sum Σ Γᵢ n·unit(vᵢ × vᵢ₊₁) over the edges of a (clipped) polygon,
/// together with the area vector C = Σ vᵢ × vᵢ₊₁ (twice the area vector of the polygon
/// seen from P) and one vertex, for the side test.
struct LambertSum {
    n: DVec3,
    sum: f64,
    area2: DVec3,
    first: Option<DVec3>,
}

impl LambertSum {
    fn new(n: DVec3) -> Self {
        Self {
            n,
            sum: 0.0,
            area2: DVec3::ZERO,
            first: None,
        }
    }

    /// One edge from `v` (relative to P) along `e` to `v_next` = v + e.
    #[inline]
    fn edge(&mut self, v: DVec3, e: DVec3, v_next: DVec3) {
        let c = v.cross(e);
        self.area2 += c;
        if self.first.is_none() {
            self.first = Some(v);
        }
        let len = c.length();
        if len > 0.0 {
            let gamma = angle_from(len, v.dot(v_next));
            self.sum += gamma * self.n.dot(c) / len;
        }
    }

    /// The signed height of P's side: negative when P is on the front (right-hand normal)
    /// side of the polygon, positive on the back, 0 in its plane (or when nothing is
    /// left after clipping).
    fn side(&self) -> f64 {
        self.first.map_or(0.0, |v| v.dot(self.area2))
    }
}

/// Streams the polygon `vertices` (absolute coordinates) clipped to the half-space
/// n·(x − P) ≥ 0 into `out`, as edges (vertex relative to P scaled by `k`, edge vector,
/// next vertex). Edges of the input polygon are taken from the input vertices directly
/// (`vertexⱼ − vertexᵢ`), so that a small far polygon keeps its relative accuracy.
fn clip_edges(
    p: DVec3,
    n: DVec3,
    vertices: &[DVec3],
    k: f64,
    mut out: impl FnMut(DVec3, DVec3, DVec3),
) {
    let count = vertices.len();
    let mut pending: Option<DVec3> = None; // exit point waiting for its chord
    let mut first_entry: Option<DVec3> = None; // entry point seen before any exit
    let mut vi = (vertices[count - 1] - p) * k;
    let mut hi = n.dot(vi);
    let mut xi = vertices[count - 1];
    for &xj in vertices {
        let vj = (xj - p) * k;
        let hj = n.dot(vj);
        let e = (xj - xi) * k;
        if hi >= 0.0 && hj >= 0.0 {
            // An edge ending exactly on the horizon is kept whole; if the next edge goes
            // below, it is an exit at t = 0 there.
            out(vi, e, vj);
        } else if hi >= 0.0 {
            // Exit: hi ≥ 0 > hj.
            let den = hi - hj;
            let t = hi / den;
            let s = -hj / den; // 1 − t
            let x = if t <= 0.5 { vi + t * e } else { vj - s * e };
            if hi > 0.0 {
                out(vi, t * e, x);
            }
            pending = Some(x);
        } else if hj >= 0.0 {
            // Entry: hi < 0 ≤ hj.
            let den = hi - hj;
            let t = hi / den;
            let s = -hj / den;
            let x = if t <= 0.5 { vi + t * e } else { vj - s * e };
            if let Some(a) = pending.take() {
                out(a, x - a, x);
            } else if first_entry.is_none() {
                first_entry = Some(x);
            }
            if hj > 0.0 {
                out(x, s * e, vj);
            }
        }
        vi = vj;
        hi = hj;
        xi = xj;
    }
    if let (Some(a), Some(b)) = (pending, first_entry) {
        out(a, b - a, b);
    }
}

/// The polygon `vertices` clipped to the receiver's upper half-space n·(x − P) ≥ 0
/// (Sutherland–Hodgman against one plane), in absolute coordinates and in order.
///
/// Intersection points are x = vᵢ + t(vⱼ − vᵢ) with t = hᵢ/(hᵢ − hⱼ), where hᵢ, hⱼ are the
/// heights above the tangent plane of opposite signs (the denominator never cancels),
/// interpolated from the nearer end. In exact arithmetic a convex n-gon crosses the
/// plane at most twice and gives at most n + 1 vertices; in floating point the heights
/// of vertices within rounding of the horizon may alternate in sign, and the result
/// then has up to 2n vertices (each input vertex kept, plus one crossing per edge; the
/// extra vertices lie on the horizon to rounding and add nothing to the integrals). An
/// empty vector means the polygon lies wholly below the horizon. Vertices exactly on
/// the horizon count as above.
///
/// ```
/// use steradian::{geometry::Receiver, radiometry::clip_to_horizon, DVec3};
/// let r = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
/// let quad = [
///     DVec3::new(1.0, -1.0, -1.0),
///     DVec3::new(1.0, 1.0, -1.0),
///     DVec3::new(1.0, 1.0, 1.0),
///     DVec3::new(1.0, -1.0, 1.0),
/// ];
/// let c = clip_to_horizon(&r, &quad);
/// assert_eq!(c.len(), 4);
/// assert!(c.iter().all(|v| v.z >= 0.0));
/// ```
#[must_use]
pub fn clip_to_horizon(r: &Receiver, vertices: &[DVec3]) -> Vec<DVec3> {
    let mut out = Vec::with_capacity(vertices.len() + 1);
    if vertices.len() < 3 {
        return out;
    }
    let p = r.point();
    clip_edges(p, r.normal(), vertices, 1.0, |v, _, _| out.push(v + p));
    out
}

/// Irradiance of a uniform Lambertian planar convex polygon (triangles, polygons and
/// rectangles share it), in W m⁻².
///
/// The polygon is clipped to the receiver's half-space n·(x − P) ≥ 0 (see
/// [`clip_to_horizon`]); then Lambert's formula
///
/// E = (L/2) |Σᵢ Γᵢ n·unit(vᵢ × vᵢ₊₁)|,  vᵢ = vertexᵢ − P,  Γᵢ = atan2(|vᵢ × vᵢ₊₁|, vᵢ·vᵢ₊₁)
///
/// is applied to the clipped polygon, with vᵢ × vᵢ₊₁ computed as vᵢ × (vertexᵢ₊₁ − vertexᵢ).
/// No heap allocation: the clipping is streamed into the sum.
///
/// * `two_sided = false`: the polygon emits toward its right-hand normal only; E = 0
///   when P is on the back side.
/// * P in the polygon's plane: E = 0 (|cosθₒ| = 0 everywhere).
/// * E ≤ πL always.
///
/// Domain: `vertices` a planar convex polygon in cyclic order (either orientation) and
/// any receiver; coordinates from about 1e-290 to 1e290 are rescaled exactly.
///
/// ```
/// use steradian::{geometry::Receiver, radiometry::polygon_irradiance, DVec3};
/// // Unit square centred above the receiver at height 1 (GUIDE §5): E = 0.752274688454107.
/// let r = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
/// let sq = [
///     DVec3::new(-0.5, -0.5, 1.0),
///     DVec3::new(0.5, -0.5, 1.0),
///     DVec3::new(0.5, 0.5, 1.0),
///     DVec3::new(-0.5, 0.5, 1.0),
/// ];
/// let e = polygon_irradiance(&r, &sq, 1.0, true).unwrap();
/// assert!((e - 0.752274688454107).abs() < 1e-14);
/// ```
///
/// # Errors
/// `vertices: need at least 3`, `vertices: must be finite`, `radiance: must be finite`,
/// `radiance: must be >= 0`, and `polygon: result is not finite` for coordinates out of
/// range.
pub fn polygon_irradiance(
    r: &Receiver,
    vertices: &[DVec3],
    radiance: f64,
    two_sided: bool,
) -> Result<f64> {
    let radiance = check_radiance(radiance)?;
    if vertices.len() < 3 {
        return Err(Error::invalid(
            "vertices",
            format!("need at least 3 (got {})", vertices.len()),
        ));
    }
    let p = r.point();
    let mut scale = 0.0_f64;
    for v in vertices {
        crate::error::finite_vec("vertices", *v)?;
        scale = scale.max((*v - p).abs().max_element());
    }
    if !scale.is_finite() {
        return Err(Error::invalid("vertices", "coordinates too large"));
    }
    if scale == 0.0 {
        return Ok(0.0);
    }
    let k = exact_rescale(scale);
    let mut acc = LambertSum::new(r.normal());
    clip_edges(p, r.normal(), vertices, k, |v, e, w| acc.edge(v, e, w));
    let side = acc.side();
    let visible = if two_sided { side != 0.0 } else { side < 0.0 };
    if !visible {
        return Ok(0.0);
    }
    let e = (0.5 * radiance * acc.sum.abs()).min(std::f64::consts::PI * radiance);
    crate::error::finite_result("polygon", e)
}

/// atan(y)/y, accurate at and near y = 0.
fn atan_ratio(y: f64) -> f64 {
    if y.abs() < 1e-8 {
        1.0 - y * y / 3.0
    } else {
        y.atan_p() / y
    }
}

/// atan(y) − y without cancellation for small |y| (its Taylor series below 0.3).
fn atan_minus_identity(y: f64) -> f64 {
    if y.abs() < 0.3 {
        let y2 = y * y;
        let mut term = -y * y2; // (−1)^k y^(2k+1), k = 1
        let mut sum = 0.0;
        let mut k = 1.0;
        while term.abs() > 1e-18 * y.abs() * y2 && k < 60.0 {
            sum += term / (2.0 * k + 1.0);
            term *= -y2;
            k += 1.0;
        }
        sum
    } else {
        y.atan_p() - y
    }
}

/// ln(1 + x)/x, accurate at and near x = 0 (x > −1).
fn log1p_ratio(x: f64) -> f64 {
    if x.abs() < 1e-8 {
        1.0 - 0.5 * x
    } else {
        x.ln_1p_p() / x
    }
}

/// ∫ (α + β cos t + γ sin t)/(A − ρ cos t) dt over [t₁, t₂], t₁ = φ₀ − δ, t₂ = φ₀ + δ
/// with the arc given by its mid-angle φ₀ (cosine and sine) and half-width δ, in closed
/// form without any division by ρ (accurate on the axis ρ → 0 and at the rim A − ρ → 0).
///
/// With S = √((A − ρ)(A + ρ)), κ = √((A + ρ)/(A − ρ)), η = κ − 1 and
/// X(t) = sin(t/2)cos(t/2)/(cos²(t/2) + κ sin²(t/2)):
/// * ∫ dt/D = (Δt + 2Δψ)/S, ψ(t) = atan(ηX(t)) (the unwrapped 2/S·atan(κ tan(t/2)) less t/S);
/// * ∫ cos t/D = ρΔt/(S(A + S)) + (2A/S)·(η/ρ)·Δ[X atan(ηX)/(ηX)], η/ρ = 2/((A−ρ)(κ+1));
/// * ∫ sin t/D = (1/ρ) ln(D₂/D₁) = (Δc/D₁)·ln(1 + x)/x, x = ρΔc/D₁, Δc = cos t₁ − cos t₂.
fn arc_integral(
    coef: [f64; 3],
    a: f64,
    rho: f64,
    a_minus: f64,
    a_plus: f64,
    mid: (f64, f64),
    half: (f64, f64),
) -> f64 {
    let [alpha, beta, gamma] = coef;
    let (cos_mid, sin_mid) = mid;
    let (delta, sin_d) = half;
    let s = (a_minus * a_plus).sqrt();
    let dt = 2.0 * delta;
    let kappa = (a_plus / a_minus).sqrt();
    let eta_over_rho = 2.0 / (a_minus * (kappa + 1.0));
    let eta = rho * eta_over_rho;
    // t₁ = φ₀ − δ, t₂ = φ₀ + δ; half angles from the full angle with sin_cos.
    let phi0 = sin_mid.atan2_p(cos_mid);
    let y = |t: f64| {
        let (sh, ch) = (0.5 * t).sin_cos_p();
        let x = sh * ch / (ch * ch + kappa * sh * sh);
        x * atan_ratio(eta * x)
    };
    let (t1, t2) = (phi0 - delta, phi0 + delta);
    let dy = y(t2) - y(t1);
    let i0 = (dt + 2.0 * eta * dy) / s;
    let j = rho * dt / (s * (a + s)) + (2.0 * a / s) * eta_over_rho * dy;
    // cos t₁ = cos φ₀ cos δ + sin φ₀ sin δ; D₁ = (A − ρ) + ρ(1 − cos t₁) = (A−ρ) + 2ρ sin²(t₁/2).
    let sh1 = (0.5 * t1).sin_p();
    let d1 = a_minus + 2.0 * rho * sh1 * sh1;
    let dc = 2.0 * sin_mid * sin_d;
    let kk = (dc / d1) * log1p_ratio(rho * dc / d1);
    alpha * i0 + beta * j + gamma * kk
}

/// Irradiance of a uniform Lambertian disk of any orientation, partly or wholly below
/// the horizon, in W m⁻² (exact; Stokes/Lambert contour form).
///
/// E = (L/2) |∮ n·(v × dv)/|v|²| over the boundary of the part of the disk above the
/// receiver's tangent plane: a circular arc plus, when the horizon cuts the disk, a chord
/// (one Lambert edge term). Along the arc v(t) = c − P + R(u cos t + w sin t), with u the
/// in-plane direction from the centre toward the foot of the perpendicular from P, the
/// integrand is (α + β cos t + γ sin t)/(A − ρ cos t) with A = ℓ² + r₀² + R², ρ = 2Rr₀
/// (ℓ height of P over the disk plane, r₀ offset of its foot from the centre), and
/// A − ρ = ℓ² + (R − r₀)² formed without cancellation. Its antiderivative is evaluated in a
/// form that never divides by ρ, so the near-axis case is as accurate as the rest. For a
/// whole visible disk the contour integral is 2π[α − β·(−ρ)/(A + S)]/S, S = √((A−ρ)(A+ρ)).
///
/// * Coaxial parallel disk at height h: E = πLR²/(h² + R²).
/// * Lengths are rescaled by a power of two first (E is scale-free), so a tiny or far
///   disk keeps its relative accuracy down to E ~ 1e-300 (no false 0), and a huge near
///   one tends to πL from below.
/// * `two_sided = false`: emits toward `normal` only; E = 0 when P is on the back side.
/// * P in the disk's plane: E = 0.
///
/// ```
/// use steradian::{geometry::{Disk, Receiver}, radiometry::disk_irradiance, DVec3};
/// let r = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
/// let d = Disk::new(DVec3::new(0.0, 0.0, 2.0), -DVec3::Z, 1.0).unwrap();
/// let e = disk_irradiance(&r, &d, 1.0, true).unwrap();
/// assert!((e - std::f64::consts::PI / 5.0).abs() < 1e-15);
/// ```
///
/// # Errors
/// `radiance: must be finite`, `radiance: must be >= 0`, `disk: result is not finite`
/// for coordinates out of range.
pub fn disk_irradiance(r: &Receiver, d: &Disk, radiance: f64, two_sided: bool) -> Result<f64> {
    use std::f64::consts::PI;
    let radiance = check_radiance(radiance)?;
    let n = r.normal();
    let m = d.normal();
    // E depends only on ratios of lengths: bring them near 1 by a power of two, so
    // that (A − ρ)(A + ρ) ~ length⁴ neither overflows (a disk 1e140 away, or of radius
    // 1e100) nor underflows (which turned E into a wrong 0).
    let (dv, rr) = {
        let dv = d.center() - r.point();
        let rr = d.radius();
        let scale = dv.abs().max_element().max(rr);
        if scale > 1e-60 && scale < 1e60 {
            (dv, rr)
        } else {
            // scale ∈ [1e-300, 1e308] here, so the exponent is in [−997, 1024).
            #[allow(clippy::cast_possible_truncation)]
            let f = 2f64.powi(-(scale.log2_p().floor() as i32));
            (dv * f, rr * f)
        }
    };
    let ell = m.dot(dv);
    if ell == 0.0 || (!two_sided && ell >= 0.0) {
        return Ok(0.0);
    }
    // In-plane offset of the centre from the foot, re-orthogonalised against m.
    let q0 = dv - ell * m;
    let q = q0 - m.dot(q0) * m;
    let r0 = q.length();
    let (u, w) = if r0 > 0.0 && r0.is_finite() {
        let u = -q / r0;
        (u, m.cross(u))
    } else {
        crate::math::orthonormal_basis(m)
    };
    let (n_m, n_u, n_w) = (n.dot(m), n.dot(u), n.dot(w));
    let h_c = n.dot(dv);
    let tang = n_u.hypot_p(n_w);
    let k = rr * tang;
    if h_c <= -k {
        return Ok(0.0);
    }
    let a = ell * ell + r0 * r0 + rr * rr;
    let rho = 2.0 * rr * r0;
    let a_minus = ell * ell + (rr - r0) * (rr - r0);
    let a_plus = ell * ell + (rr + r0) * (rr + r0);
    let alpha = rr * rr * n_m;
    let beta = -rr * (ell * n_u + r0 * n_m);
    let gamma = -rr * ell * n_w;
    let total = if h_c >= k {
        let s = (a_minus * a_plus).sqrt();
        2.0 * PI * (alpha + beta * rho / (a + s)) / s
    } else {
        // Visible arc: cos(t − φ₀) ≥ −h_c/k, φ₀ = atan2(n_w, n_u), half-width δ.
        let (cos_mid, sin_mid) = (n_u / tang, n_w / tang);
        let sin_d_k = crate::math::safe_sqrt((k - h_c) * (k + h_c));
        let delta = sin_d_k.atan2_p(-h_c);
        let (cos_d, sin_d) = (-h_c / k, sin_d_k / k);
        let arc = arc_integral(
            [alpha, beta, gamma],
            a,
            rho,
            a_minus,
            a_plus,
            (cos_mid, sin_mid),
            (delta, sin_d),
        );
        // Chord from v(t₂) back to v(t₁), both on the horizon.
        let (cos_t2, sin_t2) = (
            cos_mid * cos_d - sin_mid * sin_d,
            sin_mid * cos_d + cos_mid * sin_d,
        );
        let v2 = dv + rr * (u * cos_t2 + w * sin_t2);
        let e = 2.0 * rr * sin_d * (u * sin_mid - w * cos_mid);
        let v1 = v2 + e;
        let c = v2.cross(e);
        let len = c.length();
        let chord = if len > 0.0 {
            len.atan2_p(v2.dot(v1)) * n.dot(c) / len
        } else {
            0.0
        };
        arc + chord
    };
    let e = (0.5 * radiance * total.abs()).min(PI * radiance);
    crate::error::finite_result("disk", e)
}

/// Irradiance of a uniform Lambertian sphere (it emits outward), partly or wholly below
/// the horizon, in W m⁻² (exact: the element-to-sphere configuration factor F of Howell's
/// catalogue, after Snyder 1996), E = πL·F.
///
/// With d the distance from P to the centre, H = d/R, θ the angle between n and the
/// direction to the centre and h = d cosθ the height of the centre over the tangent plane:
/// * h ≥ R (wholly above): F = cosθ/H². At h = R exactly the cone of the sphere just
///   touches the horizon: F = R³/d³, continuous with the partly-hidden branch below.
/// * h ≤ −R (wholly below): F = 0.
/// * otherwise F = ½ − asin(x/(H sinθ))/π + [cosθ·acos(−x cotθ) − x·q]/(πH²) with
///   x = √(H² − 1) = √((d − R)(d + R))/R and q = √(1 − H²cos²θ) = √((R − h)(R + h))/R;
///   evaluated as F = [atan2(q, x) + (cosθ·atan2(q, −x cosθ) − x q)/H²]/π, which is the
///   same value with both inverse functions turned into atan2 of well-conditioned
///   arguments (the textbook asin/acos lose half the digits near the tangent cases), and
///   with atan2(q, x) − xq/H² rewritten as [atan(y) − y] + y/H², y = q/x, since those two
///   terms cancel to O(1/H³) for a small far sphere cut by the horizon.
///
/// ```
/// use steradian::{geometry::{Receiver, Sphere}, radiometry::sphere_irradiance, DVec3};
/// let r = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
/// let s = Sphere::new(DVec3::new(0.0, 0.0, 3.0), 1.0).unwrap();
/// let e = sphere_irradiance(&r, &s, 1.0).unwrap();
/// assert!((e - std::f64::consts::PI / 9.0).abs() < 1e-15);
/// ```
///
/// # Errors
/// `point: inside the sphere` when d ≤ R, `radiance: must be finite`,
/// `radiance: must be >= 0`, `sphere: result is not finite` for coordinates out of range.
pub fn sphere_irradiance(r: &Receiver, s: &Sphere, radiance: f64) -> Result<f64> {
    use std::f64::consts::PI;
    let radiance = check_radiance(radiance)?;
    let rr = s.radius();
    let dv = s.center() - r.point();
    let dist = dv.length();
    if !dist.is_finite() {
        return Err(Error::invalid("sphere", "coordinates too large"));
    }
    if dist <= rr {
        return Err(Error::invalid("point", "inside the sphere"));
    }
    let h = r.normal().dot(dv);
    let f = if h >= rr {
        // cosθ/H² = (h/d)(R/d)².
        let t = rr / dist;
        (h / dist) * t * t
    } else if h <= -rr {
        0.0
    } else {
        let x = crate::math::safe_sqrt((dist - rr) * (dist + rr)) / rr;
        let q = crate::math::safe_sqrt((rr - h) * (rr + h)) / rr;
        let cos_t = h / dist;
        let inv_h2 = (rr / dist) * (rr / dist);
        // atan2(q, x) − xq/H² = [atan(y) − y] + y/H² with y = q/x (x² = H² − 1): the two
        // O(1/H) terms cancel for a small far sphere, so they are combined analytically.
        let y = q / x;
        (atan_minus_identity(y) + y * inv_h2 + cos_t * q.atan2_p(-x * cos_t) * inv_h2) / PI
    };
    let e = PI * radiance * f.clamp(0.0, 1.0);
    crate::error::finite_result("sphere", e)
}

/// Irradiance of one emitter, in W m⁻²: [`polygon_irradiance`] for triangles, polygons
/// and rectangles, [`disk_irradiance`] for disks and [`sphere_irradiance`] for spheres.
///
/// # Errors
/// As the function for its shape.
pub fn emitter_irradiance(r: &Receiver, e: &Emitter) -> Result<f64> {
    match e.shape() {
        Shape::Disk(d) => disk_irradiance(r, d, e.radiance(), e.two_sided()),
        Shape::Sphere(s) => sphere_irradiance(r, s, e.radiance()),
        Shape::Triangle(t) => polygon_irradiance(r, &t.vertices(), e.radiance(), e.two_sided()),
        Shape::Rectangle(q) => polygon_irradiance(r, &q.vertices(), e.radiance(), e.two_sided()),
        Shape::Polygon(p) => polygon_irradiance(r, p.vertices(), e.radiance(), e.two_sided()),
    }
}

/// The name of the method [`emitter_irradiance`] uses for a shape:
/// `lambert-clipped` (Sutherland–Hodgman clipping + Lambert's formula),
/// `disk-contour` (closed-form Stokes contour integral over the visible segment) or
/// `sphere-cap-horizon` (Howell/Snyder element-to-sphere factor).
#[must_use]
pub fn method(shape: &Shape) -> &'static str {
    match shape {
        Shape::Triangle(_) | Shape::Polygon(_) | Shape::Rectangle(_) => "lambert-clipped",
        Shape::Disk(_) => "disk-contour",
        Shape::Sphere(_) => "sphere-cap-horizon",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratios_match_their_series() {
        for &y in &[0.0, 1e-9, 1e-5, 0.3, 3.0] {
            let want = if y == 0.0 { 1.0 } else { f64::atan(y) / y };
            assert!((atan_ratio(y) - want).abs() < 1e-15, "atan_ratio({y})");
            let want = if y == 0.0 { 1.0 } else { f64::ln_1p(y) / y };
            assert!((log1p_ratio(y) - want).abs() < 1e-15, "log1p_ratio({y})");
        }
    }

    #[test]
    fn atan_minus_identity_matches_its_definition() {
        for &y in &[0.299_f64, 0.301, 0.5, -2.0] {
            let want = y.atan_p() - y;
            let got = atan_minus_identity(y);
            assert!((got - want).abs() < 1e-15 * want.abs().max(1e-3), "at {y}");
        }
        // Series against the first terms for tiny y.
        let y = 1e-3_f64;
        let want = -y.powi(3) / 3.0 + y.powi(5) / 5.0 - y.powi(7) / 7.0;
        assert!(
            (atan_minus_identity(y) - want).abs() < 1e-16 * want.abs(),
            "tiny y"
        );
        assert!(atan_minus_identity(0.0) == 0.0, "zero");
    }

    #[test]
    fn angle_from_matches_atan2() {
        let mut worst = 0.0_f64;
        for i in 0..=2000 {
            let t = f64::from(i) * std::f64::consts::PI / 2000.0;
            for r in [1e-300, 1.0, 1e300] {
                let (y, x) = (r * t.sin_p(), r * t.cos_p());
                let (a, b) = (angle_from(y, x), y.atan2_p(x));
                worst = worst.max((a - b).abs() / b.max(f64::MIN_POSITIVE));
            }
        }
        assert!(
            worst < 4.0 * f64::EPSILON,
            "worst relative difference {worst:e}"
        );
        assert!(angle_from(0.0, 1.0) == 0.0, "zero angle");
        assert!(
            (angle_from(0.0, -1.0) - std::f64::consts::PI).abs() < 1e-16,
            "straight angle"
        );
    }

    #[test]
    fn rescale_is_a_power_of_two_that_brings_the_scale_near_one() {
        for &s in &[1e-300, 1e-120, 1.0, 1e120, 1e300] {
            let k = exact_rescale(s);
            assert_eq!(k.to_bits() & ((1_u64 << 52) - 1), 0, "power of two for {s}");
            assert!((1e-100..=1e100).contains(&(k * s)), "scaled {s}");
        }
    }
}
