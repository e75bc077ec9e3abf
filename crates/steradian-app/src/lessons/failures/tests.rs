//! Tests of the gallery's curves against independent values: closed forms written here,
//! the documented biases, and the same curves computed in one go and slice by slice.

#[cfg(test)]
mod cases {
    use std::f64::consts::PI;

    use steradian::estimate::gallery::fallback_rel_rmse;

    use super::super::cases::{Case, RUNS, SEED};
    use super::super::job::CaseJob;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * b.abs().max(1e-300)
    }

    fn run(case: Case, budget: u64) -> CaseJob {
        let mut job = CaseJob::new(case).expect("case builds");
        let mut guard = 0;
        while !job.is_done() {
            job.step(budget).expect("step");
            guard += 1;
            assert!(guard < 1_000_000, "job ends");
        }
        assert!((job.progress() - 1.0).abs() < 1e-15, "progress 1 when done");
        job
    }

    fn last_y(job: &CaseJob, k: usize) -> f64 {
        job.series()[k].points.last().expect("a point")[1]
    }

    #[test]
    fn every_case_gives_finite_curves_and_the_failure_shows() {
        for case in Case::ALL {
            let job = run(case, u64::MAX);
            assert!(
                job.series().len() >= 2,
                "{}: two curves at least",
                case.name()
            );
            for s in job.series() {
                assert!(
                    s.points.len() >= 5,
                    "{}: {:?} has points",
                    case.name(),
                    s.id
                );
                assert!(
                    s.points.iter().flatten().all(|v| v.is_finite()),
                    "{}: {:?} finite",
                    case.name(),
                    s.id
                );
            }
            let (bad, good) = (last_y(&job, 0), last_y(&job, 1));
            match case {
                Case::CloseLight => assert!(bad > 5.0 * good, "area {bad} vs solid angle {good}"),
                Case::TinyFarLight => {
                    assert!(bad > 0.3, "uniform hemisphere {bad}");
                    assert!(good < 1e-2, "solid angle {good}");
                }
                Case::Pole => {
                    // Naive limit 2π L0 against π L0: relative error 1.
                    assert!((bad - 1.0).abs() < 0.1, "theta-phi-naive {bad}");
                    assert!(good < 0.05, "theta-phi {good}");
                }
                Case::SmallRectangleFallback => {
                    assert!((0.58..0.70).contains(&bad), "fallback {bad}");
                    for p in &job.series()[0].points {
                        let strip = Case::SmallRectangleFallback
                            .scene()
                            .expect("scene")
                            .expect("a strip");
                        let direct =
                            fallback_rel_rmse(&strip, p[0] as u64, RUNS, SEED).expect("valid");
                        assert_eq!(
                            p[1].to_bits(),
                            direct.to_bits(),
                            "run by run = all runs at once"
                        );
                    }
                    assert!(good < 0.05, "solid angle {good}");
                }
                Case::VisibilityForgotten => {
                    // Without V the area estimate converges to the sum of the parts, twice
                    // E here (the blocker hides half the lamp): relative error 1.
                    assert!((bad - 1.0).abs() < 0.1, "area without visibility {bad}");
                    assert!(good < 0.05, "area with the shadow ray {good}");
                }
                Case::MidpointEdge => {
                    let ys: Vec<f64> = job.series()[0].points.iter().map(|p| p[1]).collect();
                    assert!(
                        ys.windows(2).any(|w| w[1] > w[0]),
                        "midpoint error is not monotone: {ys:?}"
                    );
                    assert!(good < 0.01, "jittered solid angle {good}");
                }
                Case::SmallPatch => {
                    // Face-on square of side 1 at r: Ω = 4 asin(1/(1 + 4r²)).
                    for p in &job.series()[1].points {
                        let exact = 4.0 * (1.0 / (1.0 + 4.0 * p[0] * p[0])).asin();
                        assert!(close(p[1], exact, 1e-12), "ω at r = {}: {}", p[0], p[1]);
                    }
                    for p in &job.series()[0].points {
                        assert!(close(p[1], 1.0 / (p[0] * p[0]), 1e-12), "dA/r² at {}", p[0]);
                    }
                    for p in &job.series()[2].points {
                        let exact = 4.0 * (1.0 / (1.0 + 4.0 * p[0] * p[0])).asin();
                        let rel = (1.0 / (p[0] * p[0]) / exact - 1.0).abs();
                        assert!(close(p[1], rel, 1e-9), "relative error at r = {}", p[0]);
                    }
                    // Far away the error follows (s/r)²/4 (the guide's 1 % at s/r = 0.2).
                    let far = job.series()[2].points.last().expect("a point");
                    let law = 0.25 / (far[0] * far[0]);
                    assert!(close(far[1], law, 0.01), "{} vs (s/r)²/4 = {law}", far[1]);
                }
                Case::Grazing | Case::F32Distance => {}
            }
        }
    }

    #[test]
    fn slicing_does_not_change_the_curves() {
        for case in [
            Case::TinyFarLight,
            Case::SmallRectangleFallback,
            Case::Grazing,
        ] {
            let a = run(case, u64::MAX);
            let b = run(case, 3000);
            assert_eq!(a.series(), b.series(), "{}: same points", case.name());
        }
    }

    #[test]
    fn the_tiny_far_light_is_hit_once_in_millions() {
        let job = CaseJob::new(Case::TinyFarLight).expect("case builds");
        // On-axis square of side s at distance d: Ω = 4 asin((s/2)² / ((s/2)² + d²)).
        let q = 0.005f64 * 0.005;
        let exact = 4.0 * (q / (q + 100.0)).asin();
        let omega = job.solid_angle().expect("a light");
        assert!(close(omega, exact, 1e-12), "Ω {omega} vs {exact}");
        let p = job.hemisphere_hit_probability().expect("a light");
        assert!(close(p, exact / (2.0 * PI), 1e-12), "hit probability {p}");
        assert!(p < 1e-6, "one in millions: {p}");
        let fallback = CaseJob::new(Case::SmallRectangleFallback).expect("case builds");
        let o = fallback.solid_angle().expect("a light");
        assert!(
            (5.8e-4..6.0e-4).contains(&o),
            "the strip is below pbrt's 1e-3 sr: {o}"
        );
        assert!(
            CaseJob::new(Case::Grazing)
                .expect("case builds")
                .solid_angle()
                .is_none(),
            "an analytic case has no light"
        );
    }
}

#[cfg(test)]
mod readouts {
    use steradian::estimate::estimators::EstimatorKind;

    use super::super::cases::Case;
    use super::super::series::{Series, SeriesId};
    use super::super::series_readout_name;
    use crate::i18n::Lang;

    fn series(id: SeriesId) -> Series {
        Series {
            id,
            fails: true,
            points: Vec::new(),
        }
    }

    #[test]
    fn a_readout_says_what_its_number_is_and_where() {
        let area = series(SeriesId::Estimator(EstimatorKind::Area));
        assert_eq!(
            series_readout_name(Case::CloseLight, &area, 4096.0, Lang::En),
            "relative RMSE of area at N = 4096"
        );
        assert_eq!(
            series_readout_name(Case::CloseLight, &area, 4096.0, Lang::Ru),
            "отн. RMSE: по площади при N = 4096"
        );
        // Case (e)'s labels name their quantity: no prefix.
        let omega = series(SeriesId::ExactOmega);
        assert_eq!(
            series_readout_name(Case::SmallPatch, &omega, 8.0, Lang::En),
            "exact ω at r = 8"
        );
        let clipped = series(SeriesId::Clipped);
        assert_eq!(
            series_readout_name(Case::F32Distance, &clipped, 1000.0, Lang::En),
            "|relative error| of clipped at the horizon at d/R = 1000"
        );
    }
}
