//! UI tests of the File menu's "Charts of the lesson (SVG)": the small-patch lesson's and
//! the (θ, φ) lesson's error charts written from the core's values (a point per s/r where
//! the small-patch form errs, with the (s/r)² guide; a point per level of the core's grid
//! study), and a lesson with no chart writes nothing and says so.

mod common;
use common as gpu;

use egui_kittest::kittest::Queryable as _;
use steradian_app::Options;

type Harness = egui_kittest::Harness<'static, steradian_app::SteradianApp>;

/// Opens `lesson` at `step`, exports its charts from the File menu into a fresh folder
/// and returns the harness and the SVG written (`None`: no GPU outside CI).
fn export_charts(test: &str, lesson: &str, step: usize) -> Option<(Harness, String)> {
    export_charts_after(test, lesson, step, |_| {})
}

/// As [`export_charts`], after `prepare` has acted on the open lesson.
fn export_charts_after(
    test: &str,
    lesson: &str,
    step: usize,
    prepare: impl FnOnce(&mut Harness),
) -> Option<(Harness, String)> {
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
    prepare(&mut h);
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

/// Lesson 7's charts: the error chart's three curves (midpoint with and without sinθ,
/// Gauss–Legendre), each with a point per level of the core's convergence study where
/// its error is not 0; then the sums chart: π L₀ (two points) and the sum with sinθ at
/// every level, and from step 4 also 2π L₀ and the sum without sinθ.
#[test]
fn the_theta_phi_lesson_exports_its_error_and_sums_charts() {
    let levels = steradian::estimate::quadrature::theta_phi_convergence(
        1.0,
        steradian_app::lessons::PLOT_MAX_N_THETA,
    )
    .expect("the core's levels");
    let count = |f: fn(&steradian::estimate::quadrature::ThetaPhiLevel) -> f64| {
        levels.iter().filter(|l| f(l) > 0.0).count()
    };
    let errors = [
        count(|l| l.midpoint),
        count(|l| l.naive),
        count(|l| l.gauss),
    ];
    let n = levels.len();
    for (step, sums) in [(2, vec![2, n]), (3, vec![2, n, 2, n])] {
        let Some((_, svg)) = export_charts(&format!("theta_phi_svg_{step}"), "theta_phi", step)
        else {
            return;
        };
        let mut want = errors.to_vec();
        want.extend(sums);
        assert_eq!(gpu::svg_polyline_lengths(&svg), want, "step {step}");
        // On the sums chart's linear axis the sum with sinθ ends on π L₀ and (step 4) the
        // sum without it on its limit 2π L₀, far above: at the finest grid (n_θ = 64)
        // they differ from their limits by ~1e-4 and ~2e-4 relative, under a unit here.
        let lines = gpu::svg_polylines(&svg);
        let flat = |l: &[[f64; 2]]| {
            assert!((l[0][1] - l[1][1]).abs() < 1e-9, "a level line is flat");
            l[0][1]
        };
        let last_y = |l: &[[f64; 2]]| l[l.len() - 1][1];
        let pi_l0 = flat(&lines[3]);
        assert!(
            (last_y(&lines[4]) - pi_l0).abs() < 1.0,
            "step {step}: Σ with sinθ → π L₀"
        );
        if step == 3 {
            let two_pi = flat(&lines[5]);
            assert!(pi_l0 - two_pi > 100.0, "2π L₀ is well above π L₀");
            assert!(
                (last_y(&lines[6]) - two_pi).abs() < 1.0,
                "Σ without sinθ → 2π L₀"
            );
        }
    }
}

/// Lesson 6's running estimate: the exact E (two points, flat) and a point per sample
/// taken, the last one where the lesson's running mean is on the same linear axis as E.
#[test]
fn the_irradiance_lesson_exports_its_running_estimate() {
    use steradian_app::lessons::sampling::Sampled as _;
    let take = 300;
    let Some((mut h, svg)) = export_charts_after("irradiance_svg", "irradiance", 3, |h| {
        let lesson = h
            .state_mut()
            .lesson_as::<steradian_app::lessons::Irradiance>();
        lesson.expect("the irradiance lesson").take(take);
    }) else {
        return;
    };
    let lines = gpu::svg_polylines(&svg);
    assert_eq!(
        lines.iter().map(Vec::len).collect::<Vec<_>>(),
        [2, take as usize],
        "the exact E and one point per sample"
    );
    let (exact, estimate) = (&lines[0], &lines[1]);
    assert!(
        (exact[0][1] - exact[1][1]).abs() < 1e-9,
        "E is a level line"
    );
    // Where the exact and the last estimate lie follows the values on one linear axis:
    // the gap in user units is (mean − E) times the axis scale, whose sign is that of
    // mean − E (SVG y grows downwards).
    let lesson = h
        .state_mut()
        .lesson_as::<steradian_app::lessons::Irradiance>()
        .expect("open");
    let mean = lesson.estimate().expect("run").mean();
    let settings = lesson.settings.clone();
    let e = settings
        .scene()
        .and_then(|s| s.evaluate())
        .expect("E")
        .irradiance;
    let gap = exact[0][1] - estimate[take as usize - 1][1];
    assert_eq!(gap > 0.0, mean > e, "gap {gap}, mean {mean}, E {e}");
}
