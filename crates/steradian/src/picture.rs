//! Irradiance over a floor: the picture a renderer computes, one irradiance integral per
//! pixel.
//!
//! A [`Floor`] is a rectangle of receivers with corner c and edges e₁, e₂; every receiver
//! faces n = (e₁ × e₂)/|e₁ × e₂| (edges along +x then +y give n = +z, "normal up").
//! Pixel (i, j) of a `width` × `height` image — column i along e₁, row j along e₂ —
//! is the receiver at
//!
//! p(i, j) = c + (i + ½)/width · e₁ + (j + ½)/height · e₂
//!
//! with normal n, and its value is the irradiance E(p, n) = ∫Ω L V cosθ dω of the
//! scene's emitters and sky with visibility ([`crate::visibility`]), in W m⁻²: exactly
//! ([`exact_image`], [`Scene::evaluate`] per pixel) or as the mean of `spp` samples of
//! a Monte Carlo estimator ([`estimate_image`]). The scene's own receiver is ignored.
//!
//! Both come in a row-range form ([`exact_rows`], [`estimate_rows`]) for progressive
//! use. Every pixel is computed on its own, so the values do not depend on the row
//! ranges asked for nor on the thread count (rows run on the rayon pool with the
//! `parallel` feature, one after the other without it): the same bits either way.
//! The random points of pixel k = j · width + i are [`PointSet::Random`] with the
//! run number k: a pure function of (seed, k).
//!
//! ```
//! use steradian::picture::{Floor, exact_image};
//! use steradian::prelude::*;
//! let floor = Floor::new(DVec3::new(-2.0, -2.0, 0.0), 4.0 * DVec3::X, 4.0 * DVec3::Y)?;
//! assert_eq!(floor.normal(), DVec3::Z);                    // normal up
//! let image = exact_image(&Scene::unit_square(), &floor, 2, 2)?;
//! assert_eq!(image.values.len(), 4);
//! assert!(image.max() < 0.7523);                          // every pixel is off-centre
//! # Ok::<(), steradian::Error>(())
//! ```

use crate::error::{Error, Result, finite_result, finite_vec};
use crate::estimate::estimators::{EstimatorKind, build_sample_estimator};
use crate::estimate::runs::SampleEstimator;
use crate::geometry::Receiver;
use crate::sampling::points::{PointSet, Points};
use crate::scene::Scene;
use glam::DVec3;
use std::ops::Range;

/// The largest image side, pixels (`width`, `height` in 1..=4096).
pub const MAX_SIDE: usize = 4096;

/// The largest number of samples per pixel (`spp` in 1..=65536).
pub const MAX_SPP: u32 = 65_536;

/// The most samples a Monte Carlo image may take in all, width · height · spp ≤ 2³².
pub const MAX_TOTAL_SAMPLES: u64 = 1 << 32;

/// Edges whose cross product is below this fraction of |e₁| |e₂| count as parallel
/// (sin of the angle between them < 1e-12).
const PARALLEL_SIN: f64 = 1e-12;

/// Samples per block handed to an estimator's [`sample_block`](crate::estimate::runs::SampleEstimator::sample_block).
const BLOCK: u32 = 1024;

/// A rectangle of one-sided receivers: corner c, edges e₁ and e₂ (any consistent length
/// unit), normal n = normalize(e₁ × e₂).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Floor {
    corner: DVec3,
    edge1: DVec3,
    edge2: DVec3,
    normal: DVec3,
}

impl Floor {
    /// The floor with corner `corner` and edges `edge1`, `edge2`; the receivers face
    /// e₁ × e₂ (edges along +x then +y: normal up, +z). The edges need not be
    /// perpendicular (the floor is then a parallelogram).
    ///
    /// # Errors
    /// `floor.corner: must be finite`, `floor.edge1: must be finite`,
    /// `floor.edge1: must be non-zero`, `floor.edge2: …` likewise,
    /// `floor.edge2: must not be parallel to floor.edge1`, and
    /// `floor.edge2: the floor's far corner is not finite` when c + e₁ + e₂ overflows.
    pub fn new(corner: DVec3, edge1: DVec3, edge2: DVec3) -> Result<Self> {
        finite_vec("floor.corner", corner)?;
        for (name, e) in [("floor.edge1", edge1), ("floor.edge2", edge2)] {
            finite_vec(name, e)?;
            if e == DVec3::ZERO {
                return Err(Error::invalid(name, "must be non-zero"));
            }
        }
        // Scale both edges to unit length first: the cross product of huge or tiny edges
        // stays representable.
        let unit = |e: DVec3| {
            let m = e / e.abs().max_element();
            m / m.length()
        };
        let (a, b) = (unit(edge1), unit(edge2));
        let cross = a.cross(b);
        let sin = cross.length();
        if !(sin > PARALLEL_SIN) || !a.is_finite() || !b.is_finite() {
            return Err(Error::invalid(
                "floor.edge2",
                "must not be parallel to floor.edge1",
            ));
        }
        if !(corner + edge1 + edge2).is_finite() {
            return Err(Error::invalid(
                "floor.edge2",
                "the floor's far corner is not finite",
            ));
        }
        Ok(Self {
            corner,
            edge1,
            edge2,
            normal: cross / sin,
        })
    }

    /// The corner c.
    #[must_use]
    pub fn corner(&self) -> DVec3 {
        self.corner
    }

    /// The edges [e₁, e₂].
    #[must_use]
    pub fn edges(&self) -> [DVec3; 2] {
        [self.edge1, self.edge2]
    }

    /// The unit receiver normal n = (e₁ × e₂)/|e₁ × e₂|.
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        self.normal
    }

    /// The receiver point of pixel (i, j) of a `width` × `height` image:
    /// c + (i + ½)/width · e₁ + (j + ½)/height · e₂ (i, j may lie outside the image:
    /// the formula extends the grid).
    #[must_use]
    pub fn pixel_point(&self, i: usize, j: usize, width: usize, height: usize) -> DVec3 {
        let u = (i as f64 + 0.5) / width as f64;
        let v = (j as f64 + 0.5) / height as f64;
        self.corner + u * self.edge1 + v * self.edge2
    }
}

/// An image of irradiance values, W m⁻²: `values[j * width + i]` is pixel (i, j),
/// row-major (row j along e₂, column i along e₁).
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    /// Columns (along e₁).
    pub width: usize,
    /// Rows (along e₂).
    pub height: usize,
    /// width · height values, row j then column i, W m⁻².
    pub values: Vec<f64>,
}

impl Image {
    /// Pixel (i, j), W m⁻²; `None` outside the image.
    #[must_use]
    pub fn get(&self, i: usize, j: usize) -> Option<f64> {
        if i < self.width && j < self.height {
            self.values.get(j * self.width + i).copied()
        } else {
            None
        }
    }

    /// The smallest value, W m⁻² (0 for an image without values).
    #[must_use]
    pub fn min(&self) -> f64 {
        self.values.iter().copied().reduce(f64::min).unwrap_or(0.0)
    }

    /// The largest value, W m⁻² (0 for an image without values).
    #[must_use]
    pub fn max(&self) -> f64 {
        self.values.iter().copied().reduce(f64::max).unwrap_or(0.0)
    }

    /// The mean value (Σ values / count, summed in order), W m⁻² (0 for an image
    /// without values).
    #[must_use]
    pub fn mean(&self) -> f64 {
        if self.values.is_empty() {
            0.0
        } else {
            self.values.iter().sum::<f64>() / self.values.len() as f64
        }
    }
}

/// Checks `width` and `height` against 1..=[`MAX_SIDE`] and `rows` against 0..height.
fn check_size(width: usize, height: usize, rows: &Range<usize>) -> Result<()> {
    for (name, n) in [("width", width), ("height", height)] {
        if !(1..=MAX_SIDE).contains(&n) {
            return Err(Error::invalid(
                name,
                format!("must be in 1..={MAX_SIDE} pixels (got {n})"),
            ));
        }
    }
    if rows.start > rows.end || rows.end > height {
        return Err(Error::invalid(
            "rows",
            format!(
                "must lie within 0..{height} (got {}..{})",
                rows.start, rows.end
            ),
        ));
    }
    Ok(())
}

/// The scene with its receiver replaced by pixel (i, j)'s receiver.
fn pixel_scene(
    scene: &Scene,
    floor: &Floor,
    (i, j): (usize, usize),
    (width, height): (usize, usize),
) -> Result<Scene> {
    let p = floor.pixel_point(i, j, width, height);
    Receiver::new(p, floor.normal)
        .and_then(|receiver| scene.with_receiver(receiver))
        .map_err(|e| pixel_error(e, i, j))
}

/// `e` prefixed with `floor.pixel[i,j]` (made only on the error path).
fn pixel_error(e: Error, i: usize, j: usize) -> Error {
    e.prefixed(&format!("floor.pixel[{i},{j}]"))
}

/// Runs `row(j)` for every j in `rows` (in parallel with the `parallel` feature) and
/// concatenates the rows in order; the first error in row order wins.
fn map_rows<F>(rows: Range<usize>, row: F) -> Result<Vec<f64>>
where
    F: Fn(usize) -> Result<Vec<f64>> + Sync + Send,
{
    #[cfg(feature = "parallel")]
    let parts: Vec<Result<Vec<f64>>> = {
        use rayon::prelude::*;
        rows.into_par_iter().map(row).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let parts: Vec<Result<Vec<f64>>> = rows.map(row).collect();
    let mut out = Vec::new();
    for part in parts {
        out.extend(part?);
    }
    Ok(out)
}

/// The exact irradiance of rows `rows` of the `width` × `height` image of `floor`,
/// row-major (`(rows.end − rows.start) · width` values, W m⁻²): per pixel the scene
/// with its receiver replaced by the pixel's, evaluated by [`Scene::evaluate`] (closed
/// forms with visibility; where disks or spheres overlap other shapes, the visible
/// parts' quadrature of [`crate::visibility`]).
///
/// # Errors
/// `width`/`height: must be in 1..=4096 pixels`, `rows: must lie within 0..height`;
/// an evaluation error prefixed with the pixel, e.g.
/// `floor.pixel[3,4].emitter[0]: receiver lies on the emitter`.
pub fn exact_rows(
    scene: &Scene,
    floor: &Floor,
    width: usize,
    height: usize,
    rows: Range<usize>,
) -> Result<Vec<f64>> {
    check_size(width, height, &rows)?;
    map_rows(rows, |j| {
        (0..width)
            .map(|i| {
                let s = pixel_scene(scene, floor, (i, j), (width, height))?;
                s.evaluate()
                    .map(|e| e.irradiance)
                    .map_err(|e| pixel_error(e, i, j))
            })
            .collect()
    })
}

/// The exact image of `floor`: [`exact_rows`] over all rows.
///
/// # Errors
/// As [`exact_rows`].
pub fn exact_image(scene: &Scene, floor: &Floor, width: usize, height: usize) -> Result<Image> {
    let values = exact_rows(scene, floor, width, height, 0..height)?;
    Ok(Image {
        width,
        height,
        values,
    })
}

/// Checks `spp` against 1..=[`MAX_SPP`] and width · height · spp against
/// [`MAX_TOTAL_SAMPLES`], and that `estimator` samples (is not a quadrature rule).
fn check_sampling(width: usize, height: usize, estimator: EstimatorKind, spp: u32) -> Result<()> {
    if !(1..=MAX_SPP).contains(&spp) {
        return Err(Error::invalid(
            "spp",
            format!("must be in 1..={MAX_SPP} samples per pixel (got {spp})"),
        ));
    }
    let total = (width as u64)
        .saturating_mul(height as u64)
        .saturating_mul(u64::from(spp));
    if total > MAX_TOTAL_SAMPLES {
        return Err(Error::invalid(
            "spp",
            format!("{width}x{height} pixels x {spp} spp = {total} samples in all: more than 2^32"),
        ));
    }
    if estimator.is_quadrature() {
        return Err(Error::invalid(
            "estimator",
            format!(
                "{} is a deterministic rule, not a sampler: name a Monte Carlo estimator",
                estimator.name()
            ),
        ));
    }
    Ok(())
}

/// The mean of `spp` samples of `estimator` at one pixel's scene, with the points of
/// run `run` (the pixel index) of seed `seed`.
fn pixel_mean(
    scene: &Scene,
    estimator: EstimatorKind,
    spp: u32,
    seed: u64,
    run: u64,
) -> Result<f64> {
    let est = build_sample_estimator(estimator, scene)?;
    sample_mean(est.as_ref(), spp, seed, run)
}

/// The mean of `spp` samples of the built estimator `est` with the points of run `run`
/// of seed `seed`.
fn sample_mean(est: &dyn SampleEstimator, spp: u32, seed: u64, run: u64) -> Result<f64> {
    let dims = est.dims();
    let n = u64::from(spp);
    let gens = (0..dims)
        .map(|d| PointSet::Random.generator(seed, run, d as u32, n))
        .collect::<Result<Vec<Points>>>()?;
    let block = spp.min(BLOCK) as usize;
    let mut pts = vec![[0.0; 2]; dims * block];
    let mut out = vec![0.0; block];
    let mut sum = 0.0;
    let mut start = 0_u64;
    while start < n {
        let len = (n - start).min(block as u64) as usize;
        for (d, g) in gens.iter().enumerate() {
            g.fill(start, &mut pts[d * len..(d + 1) * len]);
        }
        est.sample_block(&pts[..dims * len], &mut out[..len]);
        sum += out[..len].iter().sum::<f64>();
        start += len as u64;
    }
    finite_result("irradiance", sum / n as f64)
}

/// Monte Carlo irradiance of rows `rows` of the `width` × `height` image of `floor`,
/// row-major, W m⁻²: per pixel k = j · width + i the mean of `spp` samples of
/// `estimator` (as built by [`build_sample_estimator`] for the scene with the pixel's
/// receiver), its points [`PointSet::Random`] with seed `seed` and run k. An unbiased
/// estimator gives pixels whose mean is the exact value, with variance σ²/spp.
///
/// # Errors
/// As [`exact_rows`]; `spp: must be in 1..=65536 samples per pixel`;
/// `spp: … samples in all: more than 2^32` when width · height · spp > 2³²;
/// `estimator: … is a deterministic rule` for the quadrature rules; an estimator that
/// does not apply to the scene ([`Error::NotApplicable`]).
#[allow(clippy::too_many_arguments)] // the image's parameters, then the row range
pub fn estimate_rows(
    scene: &Scene,
    floor: &Floor,
    width: usize,
    height: usize,
    estimator: EstimatorKind,
    spp: u32,
    seed: u64,
    rows: Range<usize>,
) -> Result<Vec<f64>> {
    check_size(width, height, &rows)?;
    check_sampling(width, height, estimator, spp)?;
    map_rows(rows, |j| {
        (0..width)
            .map(|i| {
                let s = pixel_scene(scene, floor, (i, j), (width, height))?;
                let k = (j * width + i) as u64;
                pixel_mean(&s, estimator, spp, seed, k)
            })
            .collect()
    })
}

/// Several passes of [`estimate_rows`] at once: for each `(spp, seed)` of `passes`, the
/// values [`estimate_rows`] gives with that `spp` and `seed`, bit for bit, but with each
/// pixel's estimator built once for all the passes (its setup — the receiver's scene,
/// the shapes' ray tests and the samplers — costs about as much as tens of samples, so
/// a progressive image of passes 1, 1, 2, 4, 8 spp done one call per pass pays it five
/// times). Returns one row-major `rows.len() × width` vector per pass, W m⁻².
///
/// # Errors
/// As [`estimate_rows`] for every pass; `passes: must not be empty`.
///
/// ```
/// use steradian::picture::{estimate_rows, estimate_rows_passes, Floor};
/// use steradian::estimate::estimators::EstimatorKind;
/// use steradian::prelude::*;
/// let scene = Scene::unit_square();
/// let floor = Floor::new(DVec3::new(-1.0, -1.0, 0.0), DVec3::X * 2.0, DVec3::Y * 2.0)?;
/// let kind = EstimatorKind::Area;
/// let both = estimate_rows_passes(&scene, &floor, 4, 4, kind, &[(1, 7), (2, 8)], 0..4)?;
/// assert_eq!(both[0], estimate_rows(&scene, &floor, 4, 4, kind, 1, 7, 0..4)?);
/// assert_eq!(both[1], estimate_rows(&scene, &floor, 4, 4, kind, 2, 8, 0..4)?);
/// # Ok::<(), steradian::Error>(())
/// ```
pub fn estimate_rows_passes(
    scene: &Scene,
    floor: &Floor,
    width: usize,
    height: usize,
    estimator: EstimatorKind,
    passes: &[(u32, u64)],
    rows: Range<usize>,
) -> Result<Vec<Vec<f64>>> {
    check_size(width, height, &rows)?;
    if passes.is_empty() {
        return Err(Error::invalid("passes", "must not be empty"));
    }
    for &(spp, _) in passes {
        check_sampling(width, height, estimator, spp)?;
    }
    let k = passes.len();
    // Row j holds the k passes' values of its pixels, pixel-major.
    let flat = map_rows(rows.clone(), |j| {
        let mut out = Vec::with_capacity(width * k);
        for i in 0..width {
            let s = pixel_scene(scene, floor, (i, j), (width, height))?;
            let est = build_sample_estimator(estimator, &s)?;
            let run = (j * width + i) as u64;
            for &(spp, seed) in passes {
                out.push(sample_mean(est.as_ref(), spp, seed, run)?);
            }
        }
        Ok(out)
    })?;
    let mut out = vec![Vec::with_capacity(rows.len() * width); k];
    for (n, v) in flat.into_iter().enumerate() {
        out[n % k].push(v);
    }
    Ok(out)
}

/// The Monte Carlo image of `floor`: [`estimate_rows`] over all rows.
///
/// # Errors
/// As [`estimate_rows`].
pub fn estimate_image(
    scene: &Scene,
    floor: &Floor,
    width: usize,
    height: usize,
    estimator: EstimatorKind,
    spp: u32,
    seed: u64,
) -> Result<Image> {
    let values = estimate_rows(scene, floor, width, height, estimator, spp, seed, 0..height)?;
    Ok(Image {
        width,
        height,
        values,
    })
}
