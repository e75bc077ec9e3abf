//! Unit tests of the run and work plumbing (a part of `estimate::runs`).
use super::*;
use crate::progressive::{ConvergeJob, Work};

/// A hash-based point source for tests (SplitMix64 of (seed, index, dim)).
struct Hashed(u64);
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}
impl PointSource for Hashed {
    fn fill(&self, dim: usize, start: u64, out: &mut [[f64; 2]]) {
        for (k, o) in out.iter_mut().enumerate() {
            let h = mix(self.0 ^ mix((start + k as u64) ^ mix(dim as u64)));
            let a = (h >> 11) as f64 / (1u64 << 53) as f64;
            let b = (mix(h) >> 11) as f64 / (1u64 << 53) as f64;
            *o = [a, b];
        }
    }
}
/// Estimates ∫∫ (u + v) du dv = 1.
struct Linear;
impl SampleEstimator for Linear {
    fn dims(&self) -> usize {
        1
    }
    fn sample(&self, u: &[[f64; 2]]) -> Option<f64> {
        Some(u[0][0] + u[0][1])
    }
}
fn job() -> ConvergeJob {
    ConvergeJob::new(
        Work::MonteCarlo {
            estimator: Box::new(Linear),
            points: Box::new(|run, _n| {
                Ok(Box::new(Hashed(u64::from(run) * 7 + 1)) as Box<dyn PointSource>)
            }),
        },
        1.0,
        levels(1, 1 << 14),
        16,
    )
    .unwrap()
}

#[test]
fn slicing_does_not_change_the_bits_and_rmse_falls_like_root_n() {
    let mut whole = job();
    whole.step(u64::MAX).unwrap();
    assert!(whole.is_done(), "done in one step");
    let mut sliced = job();
    let mut calls = 0;
    while !sliced.is_done() {
        sliced.step(3000).unwrap();
        calls += 1;
    }
    assert!(calls > 10, "work was sliced ({calls} calls)");
    assert_eq!(whole.rows().len(), 15, "levels 1..2^14");
    for (a, b) in whole.rows().iter().zip(sliced.rows()) {
        assert_eq!(
            a.mean.to_bits(),
            b.mean.to_bits(),
            "mean at N = {}",
            a.samples
        );
        assert_eq!(
            a.rmse.to_bits(),
            b.rmse.to_bits(),
            "rmse at N = {}",
            a.samples
        );
    }
    // Var(u + v) = 1/6, so the RMSE at N is √(1/(6N)); the fitted slope is about −½.
    let slope = whole.slope().unwrap();
    assert!((-0.6..-0.4).contains(&slope), "slope {slope}");
    let last = whole.rows()[14];
    let expected = (1.0 / (6.0 * last.samples as f64)).sqrt();
    assert!(
        (last.std_error / expected - 1.0).abs() < 0.05,
        "std error {} vs {expected}",
        last.std_error
    );
    assert!(
        (whole.progress() - 1.0).abs() < 1e-12,
        "progress 1 at the end"
    );
}

#[test]
fn a_rule_is_timed_along_the_compare_ladder_within_the_requested_nodes() {
    use crate::estimate::estimators::EstimatorKind;
    use crate::estimate::figures::{ErrorBasis, figures_of};
    use crate::estimate::study::compare_levels;
    use std::sync::Arc;
    use std::sync::atomic::{AtomicU64, Ordering};
    let nodes = Arc::new(AtomicU64::new(0));
    // A rule with error 1/n against E = 1: within 1e-3 from n = 1000 nodes on.
    let rule = |count: &Arc<AtomicU64>| {
        let count = Arc::clone(count);
        Work::Deterministic(Box::new(move |n| {
            count.fetch_add(n, Ordering::Relaxed);
            (1.0 + 1.0 / n as f64, n)
        }))
    };
    let kind = EstimatorKind::QuadratureMidpoint;
    let figures = |samples: u64, runs: u32| {
        let levels = compare_levels(kind, None, samples);
        let mut job = ConvergeJob::new(rule(&nodes), 1.0, levels, runs).expect("job");
        job.step(u64::MAX).expect("runs");
        figures_of(kind, None, job.rows(), 1.0, runs).expect("rows")
    };
    let (f, basis) = figures(64, 2);
    assert_eq!(basis, ErrorBasis::Rule);
    assert_eq!(
        f.ms_to_rel_1e3, None,
        "1e-3 needs 1000 nodes; at most 64 run"
    );
    // Levels 2, 8, 32 and the row's 64, each once whatever the runs.
    assert_eq!(nodes.swap(0, Ordering::Relaxed), 2 + 8 + 32 + 64, "nodes");
    // The row's error is the rule's at N = 64: s² = N·(1/64)².
    assert!((f.variance_per_sample - 64.0 / 4096.0).abs() < 1e-15);
    let (f, _) = figures(4096, 1);
    assert!(
        f.ms_to_rel_1e3.is_some(),
        "2048 nodes reach 1e-3 within 4096"
    );
    assert_eq!(
        nodes.swap(0, Ordering::Relaxed),
        2 + 8 + 32 + 128 + 512 + 2048 + 4096,
        "every level of the ladder once"
    );
}

#[test]
fn bad_runs_and_samples_are_errors() {
    let bad = ConvergeJob::new(
        Work::Deterministic(Box::new(|n| (0.0, n))),
        1.0,
        levels(1, 8),
        0,
    );
    assert_eq!(
        bad.err().map(|e| e.field().to_string()).as_deref(),
        Some("runs"),
        "runs"
    );
    assert_eq!(levels(1, 5), vec![1, 2, 4, 5], "levels end at max");
    assert_eq!(levels(4, 4), vec![4], "single level");
}
