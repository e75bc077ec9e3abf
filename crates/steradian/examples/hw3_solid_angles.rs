//! Homework 3: solid angles of a triangle and of an off-axis disk, against independent
//! formulas (the octant 4π/8 and a sum over rings of the disk).
use std::f64::consts::{FRAC_PI_2, TAU};
use steradian::prelude::*;

/// Runs the homework; an assertion fails if a number is wrong.
pub fn main() -> steradian::Result<()> {
    // The triangle X, Y, Z seen from the origin covers one octant: 4π/8 = π/2.
    let t = Triangle::new([DVec3::X, DVec3::Y, DVec3::Z])?;
    let omega_t = t.solid_angle(DVec3::ZERO)?;
    assert!((omega_t - FRAC_PI_2).abs() < 1e-14, "{omega_t}");
    // In front of its normal the signed solid angle is negative: (1,1,1) is the normal.
    assert!(
        t.solid_angle_signed(DVec3::splat(1.0))? < 0.0,
        "negative in front"
    );

    // A unit disk in z = 0 seen from (0.7, 0, 0.5): Ω = ∫ h / |x − p|³ dA, by rings.
    let disk = Disk::new(DVec3::ZERO, DVec3::Z, 1.0)?;
    let p = DVec3::new(0.7, 0.0, 0.5);
    let (nr, nphi) = (400, 400);
    let mut sum = 0.0;
    for i in 0..nr {
        let r = (f64::from(i) + 0.5) / f64::from(nr);
        for j in 0..nphi {
            let phi = TAU * (f64::from(j) + 0.5) / f64::from(nphi);
            let d = DVec3::new(r * phi.cos(), r * phi.sin(), 0.0) - p;
            sum += p.z / d.length().powi(3) * r / f64::from(nr) * TAU / f64::from(nphi);
        }
    }
    let omega_d = disk.solid_angle(p)?;
    assert!((omega_d - sum).abs() < 1e-4, "{omega_d} vs {sum}");
    println!("triangle Ω = {omega_t}, off-axis disk Ω = {omega_d} (rings: {sum})");
    Ok(())
}
