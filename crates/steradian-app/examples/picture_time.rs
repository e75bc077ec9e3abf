//! The picture lesson's work without a window: starts the lesson's own job (its default
//! settings: the blocker preset, 256², its four estimators, the shown one first) on its
//! worker thread, takes the finished pieces as a frame would, and prints when the exact
//! image was complete, when the shown estimator reached 16 samples per pixel and when
//! every estimator did. Beside the app's own line under `--run` (which includes the
//! window's drawing) this separates the work from the drawing.
//!
//! ```text
//! cargo run --release -p steradian-app --example picture_time
//! ```
#![forbid(unsafe_code)]

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    use std::time::{Duration, Instant};
    use steradian_app::lessons::picture::{Images, Settings, job::Job};
    let settings = Settings::default();
    let spec = match settings.spec() {
        Ok(s) => s,
        Err(e) => {
            eprintln!("picture_time: {e}");
            std::process::exit(1);
        }
    };
    let (w, h, first) = (spec.width, spec.height, spec.first);
    let name = spec.kinds[first].name();
    let t0 = Instant::now();
    let mut job = Job::start(spec, true, Duration::from_millis(8), || {});
    let mut images = Images::new(w, h, &job.spec().kinds);
    let (mut exact, mut shown) = (None, None);
    loop {
        for d in job.poll() {
            images.push(d);
        }
        let now = t0.elapsed().as_secs_f64();
        if exact.is_none() && images.exact_done() {
            exact = Some(now);
        }
        if shown.is_none() && images.estimated[first].spp >= 16 {
            shown = Some(now);
        }
        if images
            .estimated
            .iter()
            .all(|e| e.error.is_some() || e.spp >= 16)
        {
            break;
        }
        if job.is_done() {
            eprintln!("picture_time: the work ended before 16 samples per pixel");
            std::process::exit(1);
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    let all = t0.elapsed().as_secs_f64();
    println!(
        "picture (no window): {w}x{h}: exact image {:.3} s, 16 samples per pixel for \
         {name} {:.3} s, for every estimator {all:.3} s",
        exact.unwrap_or(all),
        shown.unwrap_or(all)
    );
}

#[cfg(target_arch = "wasm32")]
fn main() {}
