//! UI tests of the estimator race (`egui_kittest` on wgpu): a small race run to the end
//! shows in its table the core's numbers for the same seed (compared with
//! `study::converge_job` run directly), the threaded and the time-sliced runners give the
//! same rows, Stop cancels, a preset from the app's menu feeds the lesson, and the
//! idle lesson has a snapshot.
#![allow(clippy::unwrap_used)]

mod common;
use common as gpu;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use steradian::estimate::figures;
use steradian::estimate::runs::Row;
use steradian::estimate::study::{self, Spec};
use steradian_app::SteradianApp;
use steradian_app::format::number;
use steradian_app::jobs::Mode;
use steradian_app::lessons::EstimatorRace;

fn harness(test: &str) -> Option<Harness<'static, SteradianApp>> {
    gpu::app(test, "estimator_race")
}

fn race<'a>(h: &'a mut Harness<'static, SteradianApp>) -> &'a mut EstimatorRace {
    h.state_mut()
        .lesson_as::<EstimatorRace>()
        .expect("the open lesson is the estimator race")
}

/// Steps frames until the race is no longer running.
fn run_to_end(h: &mut Harness<'static, SteradianApp>) {
    for _ in 0..20_000 {
        h.step();
        if !race(h).is_running() {
            h.step();
            h.step();
            return;
        }
    }
    panic!("the race did not end");
}

fn small(h: &mut Harness<'static, SteradianApp>, mode: Mode) {
    let r = race(h);
    r.mode = mode;
    r.config.samples = 1 << 12;
    r.config.runs = 4;
    r.config.seed = 9;
}

fn timeless(rows: &[Row]) -> Vec<Row> {
    rows.iter().map(|r| Row { seconds: 0.0, ..*r }).collect()
}

#[test]
fn a_small_race_shows_the_cores_numbers_for_the_same_seed() {
    let Some(mut h) = harness("race_core_numbers") else {
        return;
    };
    h.state_mut().set_step(usize::MAX);
    small(&mut h, Mode::Threads);
    h.run();
    h.get_by_label("Старт").click();
    run_to_end(&mut h);
    assert!(race(&mut h).is_finished(), "ran to the end");
    let (studies, scene, reference) = {
        let r = race(&mut h);
        (
            r.studies.clone(),
            r.scene.clone().unwrap(),
            *r.reference.as_ref().unwrap(),
        )
    };
    assert_eq!(studies.len(), 12, "4 estimators × 3 point sets");
    for s in &studies {
        let spec = Spec {
            samples: 1 << 12,
            runs: 4,
            seed: 9,
            ..s.spec
        };
        assert_eq!(s.spec, spec, "the race ran the configured spec");
        let mut job = steradian_app::jobs::build(&scene, &spec).unwrap();
        job.step(u64::MAX).unwrap();
        assert_eq!(
            timeless(&s.rows),
            timeless(job.rows()),
            "{}: the core's rows",
            s.label()
        );
        assert_eq!(s.slope, job.slope(), "{}: the core's slope", s.label());
        let last = job.rows().last().unwrap();
        let points = (!spec.estimator.is_quadrature()).then_some(spec.points);
        let (f, basis) =
            figures::figures_of(spec.estimator, points, job.rows(), reference, spec.runs).unwrap();
        let mut shown = vec![
            ("mean", last.mean),
            ("std. error", last.std_error),
            ("rmse", last.rmse),
        ];
        // A zero-variance study shows "exact" instead of a variance.
        if basis != figures::ErrorBasis::Exact {
            shown.push(("variance", f.variance_per_sample));
        }
        for (what, v) in shown {
            assert!(
                h.query_all_by_label(&number(v)).next().is_some(),
                "{}: {what} {} shown in the table",
                s.label(),
                number(v)
            );
        }
    }
    let csv = race(&mut h).csv();
    assert_eq!(
        csv.lines()
            .filter(|l| l.starts_with("area,sobol,4096,"))
            .count(),
        2,
        "one table line and one row line at N = 4096:\n{csv}"
    );
    assert_svg_export(&mut h, &studies);
}

/// "Charts SVG" writes the two error charts from the race's rows: one polyline per study
/// in each (with as many points as rows of positive RMSE) and the N⁻⁰·⁵ guide, in a
/// well-formed document.
fn assert_svg_export(
    h: &mut Harness<'static, SteradianApp>,
    studies: &[steradian_app::lessons::RaceStudy],
) {
    let dir = std::env::temp_dir().join(format!("steradian_svg_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    race(h).config.export_dir = dir.display().to_string();
    h.run();
    // The button is low in the side panel: a click by accesskit, wherever it is scrolled.
    h.get_by_label("Графики SVG").click_accesskit();
    h.run();
    let svg = std::fs::read_to_string(dir.join("estimator_race.svg")).unwrap();
    let lines = gpu::svg_polyline_lengths(&svg);
    // A study whose every RMSE is 0 (exact) has no point on log axes and no polyline.
    let drawn: Vec<usize> = studies
        .iter()
        .map(|s| s.rows.iter().filter(|r| r.rmse > 0.0).count())
        .filter(|&k| k > 0)
        .collect();
    let n = drawn.len();
    assert!(n >= 9, "most studies drawn ({n})");
    assert_eq!(
        lines.len(),
        2 * n + 1,
        "two charts of {n} studies and one guide"
    );
    assert_eq!(
        &lines[..n],
        &drawn[..],
        "a point per row of positive RMSE (against N)"
    );
    assert_eq!(lines[n], 2, "the guide is a segment");
    assert_eq!(&lines[n + 1..], &drawn[..], "and against compute time");
    assert!(
        svg.contains("RMSE против N") && svg.contains("#161616"),
        "Russian, dark"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn threaded_and_sliced_races_give_the_same_rows() {
    let Some(mut h) = harness("race_threads_vs_slices") else {
        return;
    };
    let mut results = Vec::new();
    for mode in [
        Mode::Threads,
        Mode::Slices(web_time::Duration::from_millis(2)),
    ] {
        small(&mut h, mode);
        h.get_by_label("Старт").click();
        run_to_end(&mut h);
        assert!(race(&mut h).is_finished(), "{mode:?}: ran to the end");
        let rows: Vec<Vec<Row>> = race(&mut h)
            .studies
            .iter()
            .map(|s| timeless(&s.rows))
            .collect();
        assert!(rows.iter().all(|r| r.len() == 7), "N = 1, 4, 16, …, 4096");
        results.push(rows);
    }
    assert_eq!(results[0], results[1], "bit-identical rows, timing aside");
}

#[test]
fn stop_cancels_the_race() {
    let Some(mut h) = harness("race_stop") else {
        return;
    };
    {
        let r = race(&mut h);
        r.config.samples = 1 << 24;
        r.config.runs = 64;
    }
    h.get_by_label("Старт").click();
    h.step();
    h.step();
    assert!(race(&mut h).is_running(), "running");
    h.get_by_label("Стоп").click();
    h.step();
    h.step();
    let r = race(&mut h);
    assert!(!r.is_running() && r.is_stopped(), "stopped");
    assert!(!r.is_finished(), "not finished");
    let rows: usize = r.studies.iter().map(|s| s.rows.len()).sum();
    for _ in 0..5 {
        h.step();
    }
    let after: usize = race(&mut h).studies.iter().map(|s| s.rows.len()).sum();
    assert_eq!(rows, after, "no rows after the stop");
    assert!(
        h.query_all(egui_kittest::kittest::by().label_contains("остановлено"))
            .next()
            .is_some(),
        "the state is shown"
    );
}

#[test]
fn a_preset_from_the_menu_feeds_the_race() {
    let Some(mut h) = harness("race_preset") else {
        return;
    };
    let (name, text) = steradian_app::presets::PRESETS
        .iter()
        .find(|(n, _)| *n == "disk_light")
        .unwrap();
    h.state_mut().load_preset(name, text);
    h.run();
    assert_eq!(
        h.state().lesson().id(),
        "estimator_race",
        "the race keeps the scene"
    );
    let r = race(&mut h);
    let scene = steradian::scene::Scene::from_toml_str(text).unwrap();
    assert_eq!(
        r.reference.clone().unwrap().to_bits(),
        study::reference(&scene).unwrap().to_bits(),
        "the preset's exact E"
    );
    let ids: Vec<_> = r.selected().iter().map(|s| s.estimator).collect();
    assert!(!ids.is_empty(), "studies for the disk");
}

#[test]
fn preset_option_loads_the_scene_at_launch() {
    let Some(mut h) = gpu::app_unrun(
        "race_preset_option",
        steradian_app::app::Options {
            lesson: Some("estimator_race".to_owned()),
            preset: Some("blocker".to_owned()),
            fresh: true,
            ..steradian_app::app::Options::default()
        },
    ) else {
        return;
    };
    h.run();
    let text = steradian_app::presets::PRESETS
        .iter()
        .find(|(n, _)| *n == "blocker")
        .unwrap()
        .1;
    let scene = steradian::scene::Scene::from_toml_str(text).unwrap();
    let r = race(&mut h);
    assert_eq!(r.config.preset, "blocker", "the race names the preset");
    // The exact E of the lamp behind the blocker (the core's evaluation), not the
    // default scene's.
    assert_eq!(
        r.reference.clone().unwrap().to_bits(),
        study::reference(&scene).unwrap().to_bits()
    );
}

#[test]
fn run_option_starts_the_race_at_launch() {
    let Some(mut h) = gpu::app_launch("race_run_option", "estimator_race", true) else {
        return;
    };
    h.step();
    h.step();
    let r = race(&mut h);
    assert!(
        r.is_running() || r.is_finished(),
        "started on the first frame"
    );
    r.stop();
    h.step();
    assert!(
        race(&mut h).is_stopped() || race(&mut h).is_finished(),
        "stopped"
    );
}

/// The estimate chart's band: for random points a run's standard error; for Sobol' and
/// jittered points the spread of the runs about the exact value (the row's RMSE over
/// runs), which for these point sets is far below the iid formula's σ — checked here on
/// the race's default scene with the core's study, and with the runs' estimates spread
/// recomputed from the core's per-run estimates.
#[test]
fn the_band_of_qmc_point_sets_is_the_spread_over_runs() {
    use steradian::estimate::estimators::EstimatorKind;
    use steradian::sampling::points::PointSet;
    use steradian_app::lessons::RaceStudy;
    let scene = steradian::scene::Scene::unit_square();
    let exact = scene.evaluate().unwrap().irradiance;
    for (points, name) in [(PointSet::Sobol, "sobol"), (PointSet::Jittered, "jittered")] {
        let spec = Spec {
            estimator: EstimatorKind::SolidAngle,
            points,
            samples: 1 << 12,
            runs: 16,
            seed: 3,
        };
        let mut job = study::converge_job(&scene, &spec).unwrap();
        job.step(u64::MAX).unwrap();
        let study = RaceStudy {
            spec,
            points: name,
            rows: job.rows().to_vec(),
            slope: job.slope(),
            error: None,
        };
        let last = study.rows.last().unwrap();
        let band = study.band(last);
        assert!(
            band < 0.5 * last.std_error,
            "{name}: the spread over runs {band} is well below the iid σ {}",
            last.std_error
        );
        assert!(
            (last.mean - exact).abs() < 4.0 * band + 1e-12 * exact,
            "{name}: the exact value lies in the band ({} vs {exact} ± {band})",
            last.mean
        );
    }
    let random = RaceStudy {
        spec: Spec {
            estimator: EstimatorKind::SolidAngle,
            points: PointSet::Random,
            samples: 1 << 10,
            runs: 4,
            seed: 3,
        },
        points: "random",
        rows: Vec::new(),
        slope: None,
        error: None,
    };
    let row = Row {
        samples: 1024,
        mean: 1.0,
        std_error: 0.25,
        rmse: 0.5,
        rel_rmse: 0.5,
        nonfinite: 0,
        zero_pdf: 0,
        seconds: 0.0,
    };
    assert!(
        (random.band(&row) - 0.25).abs() < 1e-15,
        "iid points: the standard error"
    );
}
