//! UI test of the File menu's "Charts of the lesson (SVG)": the small-patch lesson's error
//! chart written from the core's values (one point per s/r where the small-patch form
//! errs, the (s/r)² guide), and a lesson with no chart writes nothing and says so.

mod common;
use common as gpu;

use egui_kittest::kittest::Queryable as _;
use steradian_app::Options;

#[test]
fn the_file_menu_writes_the_lessons_charts_as_svg() {
    let options = Options {
        lesson: Some("small_patch".to_owned()),
        fresh: true,
        step: Some(2),
        ..Options::default()
    };
    let Some(mut h) = gpu::app_with("charts_svg", options) else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("steradian_charts_{}", std::process::id()));
    h.state_mut().settings.export_dir = dir.display().to_string();
    h.run();
    h.get_by_label("Файл").click();
    h.run();
    h.get_by_label("Графики урока (SVG)").click_accesskit();
    h.run();
    let svg = std::fs::read_to_string(dir.join("small_patch.svg")).expect("written");
    std::fs::remove_dir_all(&dir).ok();
    let lines = gpu::svg_polyline_lengths(&svg);
    // The lesson's square (side 0.8, r = 2, θ = 30°) at 61 ratios s/r from 10⁻² to 10^0.3,
    // by the core: every ratio where the small-patch form is not exact is a point.
    let points = (0..=60)
        .filter(|k| {
            let s_over_r = 10f64.powf(-2.0 + 2.3 * f64::from(*k) / 60.0);
            steradian::patch::square_patch(s_over_r * 2.0, 2.0, 30f64.to_radians())
                .is_ok_and(|p| p.rel_error != 0.0)
        })
        .count();
    assert!(points > 50, "the core's curve has its points ({points})");
    assert_eq!(lines, [points, 2], "the error curve and the (s/r)² guide");

    // A lesson without a chart: nothing written, a message instead.
    assert!(h.state_mut().open("plane_angle"), "the lesson opens");
    h.run();
    // The menu may still be open from the first export.
    if h.query_by_label("Графики урока (SVG)").is_none() {
        h.get_by_label("Файл").click();
        h.run();
    }
    h.get_by_label("Графики урока (SVG)").click_accesskit();
    h.run();
    assert!(!dir.join("plane_angle.svg").exists(), "nothing written");
    assert!(
        h.query_all_by_label_contains("нет графиков")
            .next()
            .is_some(),
        "the status line says why"
    );
}
