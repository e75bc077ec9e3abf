//! The sphere view fills the radial projection exactly: rendered with wgpu (kittest,
//! lavapipe in CI) in an orthographic view down the axis, the fraction of sphere pixels
//! covered by the projection of an on-axis shape equals sin²α of the cap it projects to
//! (the orthographic image of a cap of half-angle α is a disk of radius sinα), checked
//! against a closed form and, where the core computes it, the core's exact solid angle
//! (cosα = 1 − ω/2π).

mod common;
use common as gpu;

use std::cell::RefCell;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

use eframe::egui;
use egui_kittest::Harness;
use glam::DVec3;
use steradian::geometry::{Disk, Shape, Sphere};
use steradian_app::sphere::{self, Camera, Fill, SphereScene};

/// Renders the scene seen orthographically from +Z and returns (red, blue) pixel counts.
fn covered_fraction(test: &str, scene: SphereScene) -> Option<f64> {
    let rs = gpu::render_state(test)?;
    sphere::install(&rs);
    let camera = RefCell::new(Camera {
        yaw: 0.0,
        pitch: FRAC_PI_2,
        distance: 5.0,
        fov: 2.0 * (1.2f64 / 5.0).atan(),
        orthographic: true,
        ..Camera::default()
    });
    let mut h = Harness::builder()
        .with_size(egui::vec2(420.0, 420.0))
        .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(rs))
        .build_ui(move |ui| {
            let mut cam = *camera.borrow();
            sphere::show(ui, &mut cam, &scene, true, None);
        });
    h.run();
    let image = h.render().expect("render with wgpu");
    let (mut red, mut blue) = (0u64, 0u64);
    for p in image.pixels() {
        let [r, g, b, _] = p.0;
        if r > 200 && g < 60 && b < 60 {
            red += 1;
        } else if b > 200 && r < 60 && g < 60 {
            blue += 1;
        }
    }
    assert!(
        red + blue > 50_000,
        "{test}: the sphere covers the view ({red} + {blue} pixels)"
    );
    Some(red as f64 / (red + blue) as f64)
}

fn test_scene(shape: Shape) -> SphereScene {
    SphereScene {
        shape: Some(shape),
        draw_shape: false,
        fill: Fill::Projection,
        grid: false,
        test_palette: true,
        ..SphereScene::default()
    }
}

fn check(test: &str, fraction: f64, sin2_alpha: f64, core_omega: steradian::Result<f64>) {
    assert!(
        (fraction - sin2_alpha).abs() < 0.01,
        "{test}: covered fraction {fraction} vs sin²α = {sin2_alpha}"
    );
    match core_omega {
        Ok(omega) => {
            let cos_alpha = 1.0 - omega / TAU;
            let expected = 1.0 - cos_alpha * cos_alpha;
            assert!(
                (fraction - expected).abs() < 0.01,
                "{test}: covered fraction {fraction} vs 1 − (1 − ω/2π)² = {expected} (ω = {omega})"
            );
        }
        Err(e) => eprintln!("{test}: core solid angle unavailable ({e}); closed form checked only"),
    }
}

#[test]
fn disk_projection_covers_the_exact_fraction() {
    // Disk of radius R at height d facing P: tanα = R/d, sin²α = R²/(R² + d²).
    let (radius, height) = (1.5, 2.0);
    let disk = Disk::new(DVec3::new(0.0, 0.0, height), DVec3::NEG_Z, radius).expect("valid disk");
    let Some(f) = covered_fraction("disk_projection", test_scene(Shape::Disk(disk))) else {
        return;
    };
    let sin2 = radius * radius / (radius * radius + height * height);
    check(
        "disk_projection",
        f,
        sin2,
        steradian::solid_angle::disk(DVec3::ZERO, &disk),
    );
}

#[test]
fn sphere_projection_covers_the_exact_fraction() {
    // Sphere of radius R at distance d: sinα = R/d.
    let (radius, dist) = (1.5, 3.0);
    let s = Sphere::new(DVec3::new(0.0, 0.0, dist), radius).expect("valid sphere");
    let Some(f) = covered_fraction("sphere_projection", test_scene(Shape::Sphere(s))) else {
        return;
    };
    check(
        "sphere_projection",
        f,
        (radius / dist).powi(2),
        steradian::solid_angle::sphere(DVec3::ZERO, &s),
    );
}

#[test]
fn theta_phi_cap_covers_the_exact_fraction() {
    // The (θ, φ) fill over θ ≤ 50°, all φ, is a cap of half-angle 50°.
    let theta = 50f64.to_radians();
    let scene = SphereScene {
        fill: Fill::ThetaPhi {
            theta0: 0.0,
            theta1: theta,
            phi0: -PI,
            phi1: PI,
        },
        grid: false,
        test_palette: true,
        ..SphereScene::default()
    };
    let Some(f) = covered_fraction("theta_phi_cap", scene) else {
        return;
    };
    let omega = TAU * (1.0 - theta.cos());
    check("theta_phi_cap", f, theta.sin().powi(2), Ok(omega));
}
