//! Homework 2: a cosine-weighted hemisphere sampler (Malley's method: a uniform point
//! on the unit disk lifted to the hemisphere), checked against its own pdf cosθ/π and
//! against the library's sampler.
use std::f64::consts::{PI, TAU};
use steradian::check::{Directions, check_direction_sampler, compare_directions};
use steradian::prelude::*;
use steradian::sampling::warps::{cosine_hemisphere_pdf, sample_cosine_hemisphere};

fn my_sample(u: [f64; 2]) -> DirectionSample {
    let r = u[0].sqrt();
    let phi = TAU * u[1];
    let z = (1.0 - u[0]).max(0.0).sqrt();
    let dir = DVec3::new(r * phi.cos(), r * phi.sin(), z);
    DirectionSample { dir, pdf: z / PI }
}

fn my_pdf(dir: DVec3) -> f64 {
    dir.z.max(0.0) / PI
}

/// Runs the homework; an assertion fails if a number is wrong.
pub fn main() {
    let mine = (my_sample, my_pdf);
    let report =
        check_direction_sampler(&mine, Directions::Hemisphere, 100_000, 7).expect("own pdf");
    println!(
        "∫pdf = {:.6}, χ² p = {:.3}",
        report.pdf_integral, report.p_value
    );
    let library = (sample_cosine_hemisphere, cosine_hemisphere_pdf);
    let p = compare_directions(&mine, &library, Directions::Hemisphere, 100_000, 8)
        .expect("vs library");
    println!("two-sample p = {p:.3}");
}
