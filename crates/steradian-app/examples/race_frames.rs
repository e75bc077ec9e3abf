//! Frame times of the app while the estimator race runs: opens the real app window on
//! the race lesson (last step: all charts and the table), starts the race at once, and
//! when it ends prints the race's wall time and the per-frame times seen while it ran:
//! the app's whole UI pass (layout of every panel, polling the race, drawing the charts),
//! eframe's CPU time of the frame (layout + tessellation + paint) and the interval
//! between frames. Then it exits.
//!
//! ```text
//! cargo run --release -p steradian-app --example race_frames [-- --samples N --runs R]
//! ```
//! Under Xvfb: `xvfb-run -a -s "-screen 0 1280x800x24" cargo run --release …`.
#![forbid(unsafe_code)]

#[cfg(not(target_arch = "wasm32"))]
struct Measure {
    app: steradian_app::SteradianApp,
    configured: bool,
    samples: Option<u64>,
    runs: Option<u32>,
    ui: Vec<f64>,
    cpu: Vec<f64>,
    interval: Vec<f64>,
    last: Option<std::time::Instant>,
}

#[cfg(not(target_arch = "wasm32"))]
fn stats(name: &str, v: &[f64]) -> String {
    let v = steradian_app::lessons::common::sorted(v);
    if v.is_empty() {
        return format!("{name}: no frames");
    }
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let pick = |q: f64| steradian_app::lessons::common::percentile(&v, q).unwrap_or(0.0) * 1e3;
    format!(
        "{name}: n={} mean={:.2} ms median={:.2} ms p95={:.2} ms p99={:.2} ms max={:.2} ms",
        v.len(),
        mean * 1e3,
        pick(0.5),
        pick(0.95),
        pick(0.99),
        pick(1.0)
    )
}

#[cfg(not(target_arch = "wasm32"))]
impl eframe::App for Measure {
    fn ui(&mut self, ui: &mut eframe::egui::Ui, frame: &mut eframe::Frame) {
        use steradian_app::lessons::EstimatorRace;
        if !self.configured {
            self.configured = true;
            if let Some(r) = self.app.lesson_as::<EstimatorRace>() {
                if let Some(n) = self.samples {
                    r.config.samples = n;
                }
                if let Some(k) = self.runs {
                    r.config.runs = k;
                }
                steradian_app::lessons::Lesson::start_run(r, ui.ctx());
            }
        }
        let t0 = std::time::Instant::now();
        eframe::App::ui(&mut self.app, ui, frame);
        let dt = t0.elapsed().as_secs_f64();
        let Some(race) = self.app.lesson_as::<EstimatorRace>() else {
            eprintln!("race_frames: the race lesson is not open");
            std::process::exit(2);
        };
        if race.is_running() {
            self.ui.push(dt);
            if let Some(c) = frame.info().cpu_usage {
                self.cpu.push(f64::from(c));
            }
            if let Some(t) = self.last {
                self.interval.push(t0.duration_since(t).as_secs_f64());
            }
            self.last = Some(t0);
        } else if race.is_finished() {
            println!("{}", race.summary());
            println!("{}", stats("app ui pass", &self.ui));
            println!("{}", stats("eframe cpu_usage", &self.cpu));
            println!("{}", stats("frame interval", &self.interval));
            std::process::exit(0);
        }
        ui.ctx().request_repaint();
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    let mut samples = None;
    let mut runs = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let v = args.next().and_then(|v| v.parse::<u64>().ok());
        match (a.as_str(), v) {
            ("--samples", Some(n)) => samples = Some(n),
            ("--runs", Some(n)) => runs = u32::try_from(n).ok(),
            _ => {
                eprintln!("usage: race_frames [--samples N] [--runs R]");
                return std::process::ExitCode::from(2);
            }
        }
    }
    let options = steradian_app::Options {
        lesson: Some("estimator_race".into()),
        step: Some(usize::MAX),
        fresh: true,
        ..Default::default()
    };
    let native = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("steradian")
            .with_inner_size([1280.0, 800.0]),
        ..Default::default()
    };
    let result = eframe::run_native(
        steradian_app::APP_NAME,
        native,
        Box::new(move |cc| {
            Ok(Box::new(Measure {
                app: steradian_app::SteradianApp::new(cc, options),
                configured: false,
                samples,
                runs,
                ui: Vec::new(),
                cpu: Vec::new(),
                interval: Vec::new(),
                last: None,
            }))
        }),
    );
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("race_frames: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {}
