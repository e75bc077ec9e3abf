//! Homework 1: estimate the irradiance of a rectangle lamp by sampling points uniformly
//! on its area, and check the estimator sample by sample and against the exact E.
use steradian::check::{Estimate, assert_estimate, compare_per_sample};
use steradian::prelude::*;

/// Runs the homework; an assertion fails if a number is wrong.
pub fn main() -> steradian::Result<()> {
    let receiver = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    // One-sided lamp facing down: edges [Y, X] give the normal Y × X = −Z.
    let lamp = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::Y, DVec3::X])?;
    let scene = Scene::one_lamp(receiver, lamp, 1.0, false)?;

    // f/p = L cosθᵢ cosθₒ / d² · A for a uniform point x on the lamp (p = 1/A).
    let mine = move |u: &[[f64; 2]]| {
        let [a, b] = lamp.edges();
        let x = lamp.corner() + u[0][0] * a + u[0][1] * b;
        let d = x - receiver.point();
        let cos_i = receiver.normal().dot(d).max(0.0) / d.length();
        let cos_o = lamp.normal().dot(-d).max(0.0) / d.length();
        cos_i * cos_o / d.length_squared() * lamp.area()
    };
    compare_per_sample(&scene, EstimatorKind::Area, mine).expect("per sample");

    let exact = lamp.irradiance(&receiver, 1.0, false)?;
    let est: Estimate = PointSet::Random
        .points(1)
        .take(100_000)
        .map(|u| mine(&[u]))
        .collect();
    assert_estimate(&est, exact, 4.0);
    println!("E = {} ± {} (exact {exact})", est.mean, est.std_error);
    Ok(())
}
