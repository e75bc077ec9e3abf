//! The four homeworks of `examples/` run as tests, so that `cargo test` both builds and
//! runs them (each asserts its own numbers against an independent formula).
#![allow(clippy::unwrap_used)]

#[path = "../examples/hw1_area_estimator.rs"]
mod hw1;
#[path = "../examples/hw2_cosine_sampler.rs"]
mod hw2;
#[path = "../examples/hw3_solid_angles.rs"]
mod hw3;
#[path = "../examples/hw4_scene_file.rs"]
mod hw4;

#[test]
fn own_area_sampling_estimator() {
    hw1::main().unwrap();
}

#[test]
fn own_cosine_sampler() {
    hw2::main();
}

#[test]
fn solid_angles_of_a_triangle_and_an_off_axis_disk() {
    hw3::main().unwrap();
}

#[test]
fn scene_file() {
    hw4::main().unwrap();
}
