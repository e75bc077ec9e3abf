//! Estimators that are wrong on purpose, kept to show a failure next to the method
//! that does not fail (the "where methods fail" lesson and its tests).

use super::engine::accumulate_range;
use super::stats::Welford;
use crate::error::{Error, Result};
use crate::geometry::{Receiver, Rectangle};
use crate::sampling::area::sample_rectangle;
use crate::sampling::points::PointSet;
use crate::solid_angle;

/// pbrt-v4's fallback for small rectangles, reproduced: when a rectangle's solid angle
/// is below 1e-3 sr it draws **uniform points on the area** but reports the pdf **1/Ω**
/// of uniform solid-angle sampling. The estimate L·cosθᵢ·Ω then averages cosθᵢ over
/// area instead of over solid angle, and is biased wherever cosθᵢ varies across a light
/// whose parts subtend different solid angles per unit area — about −64 % for the thin
/// strip of `assets/scenes/thin_edge_on_rectangle.toml`. `n` samples with random
/// points of `seed`; returns the accumulator of the per-sample values (W m⁻²).
///
/// # Errors
/// `n: must be > 0`; a receiver in the rectangle's plane (Ω = 0).
pub fn area_points_with_solid_angle_pdf(
    receiver: &Receiver,
    rect: &Rectangle,
    radiance: f64,
    n: u64,
    seed: u64,
) -> Result<Welford> {
    let p = receiver.point();
    let nrm = receiver.normal();
    let omega = solid_angle::rectangle(p, rect)?;
    if !(omega > 0.0) {
        return Err(Error::invalid("point", "in the plane of the rectangle"));
    }
    let points = PointSet::Random.generator(seed, 0, 0, n)?;
    let mut acc = Welford::new();
    accumulate_range(&mut acc, 0, n, &|i| {
        let x = sample_rectangle(points.point(i), rect).point;
        let w = (x - p).normalize_or_zero();
        // The wrong weight: f/pdf with pdf = 1/Ω instead of R²/(A |cosθₒ|).
        Some(radiance * nrm.dot(w).max(0.0) * omega)
    });
    Ok(acc)
}
