//! UI snapshots of the 3-D view of a menu scene: in the irradiance lesson every lamp and
//! blocker after the first lamp is projected onto the unit sphere about the receiver and
//! filled there (translucent lamp or blocker colour) as well as outlined.

mod common;
use common as gpu;

use eframe::egui;
use steradian_app::Options;

#[test]
fn the_irradiance_view_fills_every_shape_of_a_menu_scene_on_the_sphere() {
    let mut failures = Vec::new();
    for preset in ["blocker", "two_lamps"] {
        let options = Options {
            lesson: Some("irradiance".to_owned()),
            fresh: true,
            step: Some(0),
            ..Options::default()
        };
        let Some(mut h) = gpu::app_sized("sphere_fills", options, egui::vec2(1280.0, 800.0)) else {
            return;
        };
        h.run();
        gpu::load_preset(&mut h, preset);
        if let Err(e) = h.try_snapshot(format!("sphere_fills_{preset}")) {
            failures.push(format!("{preset}: {e}"));
        }
    }
    assert!(failures.is_empty(), "snapshot differences: {failures:#?}");
}
