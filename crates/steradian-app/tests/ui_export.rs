//! UI tests of the File menu's "Charts of the lesson (SVG)": the small-patch lesson's and
//! the (θ, φ) lesson's error charts written from the core's values (a point per s/r where
//! the small-patch form errs, with the (s/r)² guide; a point per level of the core's grid
//! study), and a lesson with no chart writes nothing and says so.

mod common;
use common as gpu;

use egui_kittest::kittest::Queryable as _;
use steradian_app::Options;

/// Opens `lesson` at `step`, exports its charts from the File menu into a fresh folder
/// and returns the harness and the SVG written (`None`: no GPU outside CI).
fn export_charts(
    test: &str,
    lesson: &str,
    step: usize,
) -> Option<(
    egui_kittest::Harness<'static, steradian_app::SteradianApp>,
    String,
)> {
    let options = Options {
        lesson: Some(lesson.to_owned()),
        fresh: true,
        step: Some(step),
        ..Options::default()
    };
    let mut h = gpu::app_with(test, options)?;
    let dir = std::env::temp_dir().join(format!("steradian_{test}_{}", std::process::id()));
    h.state_mut().settings.export_dir = dir.display().to_string();
    h.run();
    h.get_by_label("Файл").click();
    h.run();
    h.get_by_label("Графики урока (SVG)").click_accesskit();
    h.run();
    let svg = std::fs::read_to_string(dir.join(format!("{lesson}.svg"))).expect("written");
    std::fs::remove_dir_all(&dir).ok();
    Some((h, svg))
}

#[test]
fn the_file_menu_writes_the_lessons_charts_as_svg() {
    let Some((mut h, svg)) = export_charts("charts_svg", "small_patch", 2) else {
        return;
    };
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
    assert!(
        h.query_all_by_label_contains("plane_angle.svg")
            .next()
            .is_none(),
        "nothing written"
    );
    assert!(
        h.query_all_by_label_contains("нет графиков")
            .next()
            .is_some(),
        "the status line says why"
    );
}

/// Lesson 7's error chart: three curves (midpoint with and without sinθ, Gauss–Legendre),
/// each with a point per level of the core's convergence study where its error is not 0.
#[test]
fn the_theta_phi_lesson_exports_its_error_chart() {
    let Some((_, svg)) = export_charts("theta_phi_svg", "theta_phi", 2) else {
        return;
    };
    let levels = steradian::estimate::quadrature::theta_phi_convergence(
        1.0,
        steradian_app::lessons::PLOT_MAX_N_THETA,
    )
    .expect("the core's levels");
    let count = |f: fn(&steradian::estimate::quadrature::ThetaPhiLevel) -> f64| {
        levels.iter().filter(|l| f(l) > 0.0).count()
    };
    assert_eq!(
        gpu::svg_polyline_lengths(&svg),
        [
            count(|l| l.midpoint),
            count(|l| l.naive),
            count(|l| l.gauss)
        ]
    );
}
