//! Checks of an area sampler (points on a triangle, polygon, rectangle, disk or sphere)
//! against its own pdf per unit area: the pdf integrates to 1 over the shape, points lie
//! on the shape with its unit normal, the returned pdf is the pdf function's, and a χ²
//! goodness of fit on a histogram over the shape; and a two-sample test of one area
//! sampler against another (the library's) on the same histogram.

use super::chi2::{pearson, two_sample};
use super::direction::SamplerReport;
use super::{ALPHA, CheckFailure, at_least_1000, ratio_hint};
use crate::estimate::quadrature::gauss_legendre;
use crate::geometry::Shape;
use crate::math::{Portable as _, orthonormal_basis};
use crate::sampling::area::AreaSample;
use crate::sampling::points::PointSet;
use glam::DVec3;
use std::f64::consts::{PI, TAU};

/// An area sampler: `sample(u)` maps u ∈ [0, 1)² to a point on the shape, its unit
/// normal and its pdf per unit area; `pdf(x)` evaluates that pdf. A pair of closures is
/// one: `(|u| AreaSample { point, normal, pdf }, |x| pdf)`.
pub trait AreaSampler {
    /// The point for `u`, with the shape's unit normal there and the area pdf.
    fn sample(&self, u: [f64; 2]) -> AreaSample;
    /// The pdf per unit area at the point `x` of the shape.
    fn pdf(&self, x: DVec3) -> f64;
}

impl<S, P> AreaSampler for (S, P)
where
    S: Fn([f64; 2]) -> AreaSample,
    P: Fn(DVec3) -> f64,
{
    fn sample(&self, u: [f64; 2]) -> AreaSample {
        (self.0)(u)
    }
    fn pdf(&self, x: DVec3) -> f64 {
        (self.1)(x)
    }
}

/// One patch of a shape's parametrisation (s, t) ∈ [0, 1]² → point, with |∂x/∂s × ∂x/∂t|.
#[derive(Clone, Copy)]
enum Patch {
    /// x = o + s a + t b.
    Parallelogram { o: DVec3, a: DVec3, b: DVec3 },
    /// x = v0 + s (v1 − v0) + s t (v2 − v1) (Duffy).
    Triangle { v: [DVec3; 3] },
    /// x = c + R s (cos 2πt e1 + sin 2πt e2).
    Disk { c: DVec3, e: [DVec3; 2], r: f64 },
    /// x = c + R (√(1 − z²) cos 2πt, √(1 − z²) sin 2πt, z) in (e1, e2, n), z = 1 − 2s.
    Sphere { c: DVec3, e: [DVec3; 3], r: f64 },
}

impl Patch {
    fn at(&self, s: f64, t: f64) -> (DVec3, f64) {
        match *self {
            Self::Parallelogram { o, a, b } => (o + s * a + t * b, a.cross(b).length()),
            Self::Triangle { v } => {
                let (a, b) = (v[1] - v[0], v[2] - v[1]);
                (v[0] + s * a + s * t * b, s * a.cross(b).length())
            }
            Self::Disk { c, e, r } => {
                let (sp, cp) = (TAU * t).sin_cos_p();
                (c + r * s * (cp * e[0] + sp * e[1]), TAU * r * r * s)
            }
            Self::Sphere { c, e, r } => {
                let z = 1.0 - 2.0 * s;
                let q = (1.0 - z * z).max(0.0).sqrt();
                let (sp, cp) = (TAU * t).sin_cos_p();
                (
                    c + r * (q * cp * e[0] + q * sp * e[1] + z * e[2]),
                    4.0 * PI * r * r,
                )
            }
        }
    }

    /// (s, t) of a point of the patch, or `None` when it is not on it (within `tol`
    /// of the size).
    fn invert(&self, x: DVec3) -> Option<(f64, f64)> {
        let tol = 1e-9;
        let inside = |v: f64| (-tol..=1.0 + tol).contains(&v);
        match *self {
            Self::Parallelogram { o, a, b } => {
                let d = x - o;
                let n = a.cross(b);
                let (s, t) = (d.dot(a) / a.length_squared(), d.dot(b) / b.length_squared());
                (inside(s) && inside(t) && d.dot(n).abs() <= tol * n.length().sqrt() * n.length())
                    .then_some((s.clamp(0.0, 1.0), t.clamp(0.0, 1.0)))
            }
            Self::Triangle { v } => {
                let (e1, e2, d) = (v[1] - v[0], v[2] - v[0], x - v[0]);
                let n = e1.cross(e2);
                let b1 = d.cross(e2).dot(n) / n.length_squared();
                let b2 = e1.cross(d).dot(n) / n.length_squared();
                let scale = e1.length().max(e2.length());
                let planar = d.dot(n).abs() <= tol * scale * n.length();
                let s = b1 + b2;
                (planar && b1 >= -tol && b2 >= -tol && s <= 1.0 + tol).then(|| {
                    let s = s.clamp(0.0, 1.0);
                    (
                        s,
                        if s > 0.0 {
                            (b2 / s).clamp(0.0, 1.0)
                        } else {
                            0.0
                        },
                    )
                })
            }
            Self::Disk { c, e, r } => {
                let d = x - c;
                let n = e[0].cross(e[1]);
                let (px, py) = (d.dot(e[0]), d.dot(e[1]));
                let s = px.hypot_p(py) / r;
                let mut t = py.atan2_p(px) / TAU;
                if t < 0.0 {
                    t += 1.0;
                }
                (d.dot(n).abs() <= tol * r && s <= 1.0 + tol).then_some((s.min(1.0), t.min(1.0)))
            }
            Self::Sphere { c, e, r } => {
                let d = x - c;
                let z = (d.dot(e[2]) / r).clamp(-1.0, 1.0);
                let mut t = d.dot(e[1]).atan2_p(d.dot(e[0])) / TAU;
                if t < 0.0 {
                    t += 1.0;
                }
                ((d.length() / r - 1.0).abs() <= tol).then_some((0.5 * (1.0 - z), t.min(1.0)))
            }
        }
    }
}

/// The patches of a shape (polygons as a fan from vertex 0).
fn patches(shape: &Shape) -> Vec<Patch> {
    match shape {
        Shape::Rectangle(r) => vec![Patch::Parallelogram {
            o: r.corner(),
            a: r.edges()[0],
            b: r.edges()[1],
        }],
        Shape::Triangle(t) => vec![Patch::Triangle { v: t.vertices() }],
        Shape::Polygon(p) => {
            let v = p.vertices();
            (1..v.len() - 1)
                .map(|i| Patch::Triangle {
                    v: [v[0], v[i], v[i + 1]],
                })
                .collect()
        }
        Shape::Disk(d) => {
            let (a, b) = orthonormal_basis(d.normal());
            vec![Patch::Disk {
                c: d.center(),
                e: [a, b],
                r: d.radius(),
            }]
        }
        Shape::Sphere(s) => {
            let (a, b) = orthonormal_basis(DVec3::Z);
            vec![Patch::Sphere {
                c: s.center(),
                e: [a, b, DVec3::Z],
                r: s.radius(),
            }]
        }
    }
}

/// ∫∫ pdf J ds dt over a cell of a patch (6-point Gauss–Legendre product rule).
fn cell_mass(pdf: &dyn Fn(DVec3) -> f64, patch: &Patch, s: (f64, f64), t: (f64, f64)) -> f64 {
    let (x, w) = gauss_legendre(6);
    let (hs, ht) = (s.1 - s.0, t.1 - t.0);
    let mut sum = 0.0;
    for (xi, wi) in x.iter().zip(&w) {
        for (xj, wj) in x.iter().zip(&w) {
            let (p, j) = patch.at(s.0 + 0.5 * hs * (xi + 1.0), t.0 + 0.5 * ht * (xj + 1.0));
            sum += wi * wj * pdf(p) * j;
        }
    }
    0.25 * hs * ht * sum
}

/// [k/m, (k + 1)/m].
fn grid(k: usize, m: usize) -> (f64, f64) {
    (k as f64 / m as f64, (k + 1) as f64 / m as f64)
}

/// ∫∫ pdf J ds dt over a whole patch, on q × q cells.
fn patch_mass(pdf: &dyn Fn(DVec3) -> f64, patch: &Patch, q: usize) -> f64 {
    let mut sum = 0.0;
    for i in 0..q {
        for j in 0..q {
            sum += cell_mass(pdf, patch, grid(i, q), grid(j, q));
        }
    }
    sum
}

/// The expected unit normal of `shape` at `x` (outward for a sphere).
fn normal_at(shape: &Shape, x: DVec3) -> DVec3 {
    match shape {
        Shape::Sphere(s) => (x - s.center()).normalize_or_zero(),
        other => other.normal().unwrap_or(DVec3::Z),
    }
}

/// Checks an area sampler of `shape` against its own pdf with `n` samples from random
/// points of `seed`:
///
/// 1. `pdf integral`: ∫ pdf dA over the shape is 1 within 1e-3;
/// 2. `samples`: every point is finite and on the shape (within 1e-9 of its size), its
///    normal the shape's unit normal (outward for spheres), its pdf finite and ≥ 0;
/// 3. `pdf agreement`: the returned pdf equals `pdf(point)` within 1e-9 (relative);
/// 4. `chi2`: a histogram over the shape's (s, t) parametrisation fits the pdf.
///
/// ```
/// use steradian::check::check_area_sampler;
/// use steradian::prelude::*;
/// use steradian::sampling::area::{sample_triangle, triangle_pdf};
/// let tri = Triangle::new([DVec3::ZERO, DVec3::X, DVec3::Y])?;
/// let sampler = (|u| sample_triangle(u, &tri), |_x| triangle_pdf(&tri));
/// assert!(check_area_sampler(&sampler, &tri.into(), 20_000, 1).is_ok());
/// # Ok::<(), steradian::Error>(())
/// ```
///
/// # Errors
/// The first check that fails, with what is wrong; n < 1000 is refused.
pub fn check_area_sampler(
    sampler: &dyn AreaSampler,
    shape: &Shape,
    n: u64,
    seed: u64,
) -> Result<SamplerReport, CheckFailure> {
    at_least_1000("samples", n)?;
    let parts = patches(shape);
    let pdf = |x: DVec3| sampler.pdf(x);
    // 1. The pdf integrates to 1.
    let integral: f64 = parts.iter().map(|p| patch_mass(&pdf, p, 24)).sum();
    if !((integral - 1.0).abs() <= 1e-3) {
        return Err(CheckFailure::new(
            "pdf integral",
            format!(
                "the pdf integrates to {integral:.6} over the {} (area {}), not 1{}; a uniform \
                 pdf is 1/area",
                shape.name(),
                shape.area(),
                ratio_hint(integral)
            ),
        ));
    }
    // 2, 3. Points on the shape with its normal and the pdf of `pdf`; 4. histogram.
    let m = ((n as f64 / 50.0 / parts.len() as f64).sqrt() as usize).clamp(3, 40);
    let mut observed = vec![0.0; parts.len() * m * m];
    for (k, u) in PointSet::Random.points(seed).take(n as usize).enumerate() {
        let s = sampler.sample(u);
        let bad = |msg: String| {
            Err(CheckFailure::new(
                "samples",
                format!("sample {k} at u = {u:?}: {msg}"),
            ))
        };
        if !s.point.is_finite() || !s.pdf.is_finite() || s.pdf < 0.0 {
            return bad(format!(
                "point {} with pdf {} is not finite and ≥ 0",
                s.point, s.pdf
            ));
        }
        let Some((idx, (a, b))) = parts
            .iter()
            .enumerate()
            .find_map(|(i, p)| p.invert(s.point).map(|st| (i, st)))
        else {
            return bad(format!("point {} is not on the {}", s.point, shape.name()));
        };
        let want_n = normal_at(shape, s.point);
        if (s.normal - want_n).length() > 1e-9 {
            return bad(format!(
                "normal {} is not the {}'s unit normal {want_n}",
                s.normal,
                shape.name()
            ));
        }
        let want = sampler.pdf(s.point);
        if (s.pdf - want).abs() > 1e-9 * want.abs().max(s.pdf.abs()) {
            return Err(CheckFailure::new(
                "pdf agreement",
                format!(
                    "sample {k} at u = {u:?} returns pdf {} but pdf(point) = {want}{}",
                    s.pdf,
                    ratio_hint(s.pdf / want)
                ),
            ));
        }
        let i = ((a * m as f64) as usize).min(m - 1);
        let j = ((b * m as f64) as usize).min(m - 1);
        observed[(idx * m + i) * m + j] += 1.0;
    }
    let mut expected = Vec::with_capacity(observed.len());
    for p in &parts {
        for i in 0..m {
            for j in 0..m {
                expected.push(n as f64 * cell_mass(&pdf, p, grid(i, m), grid(j, m)));
            }
        }
    }
    let Some((chi2, dof, p_value)) = pearson(&observed, &expected) else {
        return Err(CheckFailure::new(
            "chi2",
            "points fall where the pdf has no mass",
        ));
    };
    if p_value < ALPHA {
        return Err(chi2_failure(
            shape,
            &observed,
            &expected,
            parts.len(),
            m,
            (chi2, dof, p_value),
        ));
    }
    Ok(SamplerReport {
        n,
        pdf_integral: integral,
        chi2,
        dof,
        p_value,
    })
}

/// The histogram of `n` points of `sampler` (random points of `seed`) over the (s, t)
/// cells of `parts`, m × m per patch; points on no patch go to one extra bin.
fn area_histogram(
    sampler: &dyn AreaSampler,
    parts: &[Patch],
    m: usize,
    n: u64,
    seed: u64,
) -> Vec<f64> {
    let mut h = vec![0.0; parts.len() * m * m + 1];
    for u in PointSet::Random.points(seed).take(n as usize) {
        let x = sampler.sample(u).point;
        let cell = parts.iter().enumerate().find_map(|(idx, p)| {
            p.invert(x).map(|(a, b)| {
                let i = ((a * m as f64) as usize).min(m - 1);
                let j = ((b * m as f64) as usize).min(m - 1);
                (idx * m + i) * m + j
            })
        });
        h[cell.unwrap_or(parts.len() * m * m)] += 1.0;
    }
    h
}

/// The two-sample χ² test of two area samplers of `shape`: `mine` and `reference` (e.g.
/// the library's sampler of the same distribution) draw `n` points each (independent
/// seeds from `seed`), binned on the same histogram over the shape's (s, t)
/// parametrisation (points off the shape in a bin of their own). Fails when p <
/// [`ALPHA`]; returns the p-value. Unlike [`check_area_sampler`] it needs no pdf: it
/// tests where the points fall.
///
/// ```
/// use steradian::check::compare_area_samplers;
/// use steradian::prelude::*;
/// use steradian::sampling::area::{rectangle_pdf, sample_rectangle};
/// let r = Rectangle::new(DVec3::ZERO, [DVec3::X, 2.0 * DVec3::Y])?;
/// let lib = (|u| sample_rectangle(u, &r), |_x| rectangle_pdf(&r));
/// // The same uniform points with the coordinates swapped: the same distribution.
/// let mine = (|u: [f64; 2]| sample_rectangle([u[1], u[0]], &r), |_x| rectangle_pdf(&r));
/// assert!(compare_area_samplers(&mine, &lib, &r.into(), 20_000, 1).is_ok());
/// # Ok::<(), steradian::Error>(())
/// ```
///
/// # Errors
/// `two-sample` with the statistic, and how many of your points are off the shape;
/// n < 1000.
pub fn compare_area_samplers(
    mine: &dyn AreaSampler,
    reference: &dyn AreaSampler,
    shape: &Shape,
    n: u64,
    seed: u64,
) -> Result<f64, CheckFailure> {
    at_least_1000("two-sample", n)?;
    let parts = patches(shape);
    let m = ((n as f64 / 50.0 / parts.len() as f64).sqrt() as usize).clamp(3, 40);
    let a = area_histogram(mine, &parts, m, n, seed);
    let b = area_histogram(reference, &parts, m, n, seed ^ 0x9e37_79b9_7f4a_7c15);
    let (stat, dof, p) = two_sample(&a, &b);
    if p < ALPHA {
        let off = a[a.len() - 1];
        let off = if off > 0.0 {
            format!("; {off} of your points are not on the {}", shape.name())
        } else {
            String::new()
        };
        return Err(CheckFailure::new(
            "two-sample",
            format!(
                "your points and the reference's differ: χ² = {stat:.1} with {dof} dof, p = {p:.2e} < {ALPHA}{off}"
            ),
        ));
    }
    Ok(p)
}

/// The χ² failure of an area sampler, with a hint where the points are off.
fn chi2_failure(
    shape: &Shape,
    observed: &[f64],
    expected: &[f64],
    patch_count: usize,
    m: usize,
    (chi2, dof, p_value): (f64, usize, f64),
) -> CheckFailure {
    // Where: the cells nearest the parametrisation's s = 0 (a triangle's vertex 0,
    // a disk's centre) against the rest.
    let inner: (f64, f64) = (0..patch_count)
        .flat_map(|p| (0..m).map(move |j| (p * m) * m + j))
        .fold((0.0, 0.0), |acc, c| {
            (acc.0 + observed[c], acc.1 + expected[c])
        });
    let ratio = inner.0 / inner.1.max(1e-300);
    let hint = if matches!(shape, Shape::Disk(_)) && ratio > 1.3 {
        format!("; {ratio:.2}× the expected points near the centre: r = R·u instead of R·√u?")
    } else {
        String::new()
    };
    CheckFailure::new(
        "chi2",
        format!(
            "the points do not follow the pdf: χ² = {chi2:.1} with {dof} dof, p = {p_value:.2e} < {ALPHA}{hint}"
        ),
    )
}
