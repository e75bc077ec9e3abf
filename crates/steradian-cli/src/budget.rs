//! How much work a study asks for: the estimate checked before it starts (a request that
//! would not finish in minutes is refused with the estimate), and the progress bar with
//! ETA drawn on stderr while it runs, when stderr is a terminal.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal as _;
use steradian::estimate::runs::{MAX_RUNS, MAX_SAMPLES};
use steradian::scene::Scene;

/// The most sample evaluations a study may ask for, counted per emitter (a sample of a
/// scene with k emitters costs about k evaluations): 10¹¹, about half an hour of one core
/// at 20 ns per evaluation, a few minutes on a workstation's cores.
pub const MAX_WORK: f64 = 1e11;

/// `--samples` and `--runs` in the ranges every estimator accepts (the core's own
/// messages, written as this command's options).
pub fn check_counts(samples: u64, runs: u32) -> Result<(), String> {
    if runs == 0 || runs > MAX_RUNS {
        return Err(format!("--runs: must be in 1..={MAX_RUNS} (got {runs})"));
    }
    if samples == 0 || samples > MAX_SAMPLES {
        return Err(format!(
            "--samples: must be in 1..={MAX_SAMPLES} (got {samples})"
        ));
    }
    Ok(())
}

/// The sample evaluations of `work` samples on `scene` (each costs one per emitter, at
/// least one), as a float so that no product overflows.
pub fn evaluations(scene: &Scene, work: f64) -> f64 {
    work * scene.emitters().len().max(1) as f64
}

/// Refuses a study of `work` samples on `scene` when its evaluations exceed
/// [`MAX_WORK`]: `--samples: <what> = 3.2e13 sample evaluations (samples x emitters),
/// beyond the 1e11 that finish in minutes; lower --samples or --runs …`.
pub fn check(scene: &Scene, work: f64, what: &str, narrow: &str) -> Result<(), String> {
    let evals = evaluations(scene, work);
    if evals > MAX_WORK {
        return Err(format!(
            "--samples: {what} x {} emitters = {evals:.1e} sample evaluations, beyond the \
             {MAX_WORK:.0e} that finish in minutes (about {}); lower --samples or --runs{narrow}",
            scene.emitters().len().max(1),
            duration(evals * 20e-9 / threads() as f64),
        ));
    }
    Ok(())
}

/// The worker threads a study runs on.
fn threads() -> usize {
    rayon::current_num_threads().max(1)
}

/// `seconds` in words: `40 s`, `12 min`, `3.5 h`, `9 days`.
fn duration(seconds: f64) -> String {
    if seconds < 120.0 {
        format!("{seconds:.0} s at 20 ns per evaluation")
    } else if seconds < 2.0 * 3600.0 {
        format!("{:.0} min at 20 ns per evaluation", seconds / 60.0)
    } else if seconds < 2.0 * 86_400.0 {
        format!("{:.1} h at 20 ns per evaluation", seconds / 3600.0)
    } else {
        format!("{:.0} days at 20 ns per evaluation", seconds / 86_400.0)
    }
}

/// A progress bar of `total` samples on stderr with the elapsed time and ETA; hidden
/// when stderr is not a terminal (pipes, files, tests) so that it never mixes into
/// captured output. Ctrl-C still ends the process at once.
pub fn bar(total: u64) -> ProgressBar {
    let target = if std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let bar = ProgressBar::with_draw_target(Some(total), target);
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {percent:>3}%  {elapsed} elapsed, ETA {eta}")
    {
        bar.set_style(style);
    }
    bar
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_read_in_words() {
        assert_eq!(duration(40.0), "40 s at 20 ns per evaluation", "seconds");
        assert_eq!(duration(720.0), "12 min at 20 ns per evaluation", "minutes");
        assert_eq!(duration(12_600.0), "3.5 h at 20 ns per evaluation", "hours");
        assert_eq!(
            duration(864_000.0),
            "10 days at 20 ns per evaluation",
            "days"
        );
    }
}
