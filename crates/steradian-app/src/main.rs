//! The desktop binary `steradian-app`.
//!
//! ```text
//! steradian-app [--lesson ID] [--step N] [--screenshot PATH] [--exit-after-frames N]
//!               [--fresh] [--frame-stats] [--size WxH] [--run]
//! ```
//! `--screenshot PATH --exit-after-frames N` runs N frames, saves a PNG of the window and
//! exits (used by `scripts/screenshots.sh`). `--fresh` ignores the saved state. `--run`
//! starts the open lesson's run at launch: sampling in the irradiance and rectangle-light
//! lessons, the selected failure case, or the estimator race (which prints a summary
//! line when done: `scripts/race_chart.sh` waits for it).
#![forbid(unsafe_code)]

#[cfg(not(target_arch = "wasm32"))]
fn parse_args() -> Result<(steradian_app::Options, [f32; 2]), String> {
    let mut o = steradian_app::Options::default();
    let mut size = [1280.0, 800.0];
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = |name: &str| args.next().ok_or_else(|| format!("{name}: needs a value"));
        match a.as_str() {
            "--lesson" => o.lesson = Some(value("--lesson")?),
            "--step" => {
                o.step = Some(
                    value("--step")?
                        .parse()
                        .map_err(|e| format!("--step: {e}"))?,
                );
            }
            "--screenshot" => o.screenshot = Some(value("--screenshot")?.into()),
            "--exit-after-frames" => {
                o.exit_after_frames = Some(
                    value("--exit-after-frames")?
                        .parse()
                        .map_err(|e| format!("--exit-after-frames: {e}"))?,
                );
            }
            "--size" => {
                let v = value("--size")?;
                let (w, h) = v.split_once('x').ok_or("--size: expected WxH")?;
                size = [
                    w.parse().map_err(|e| format!("--size: {e}"))?,
                    h.parse().map_err(|e| format!("--size: {e}"))?,
                ];
            }
            "--fresh" => o.fresh = true,
            "--frame-stats" => o.frame_stats = true,
            "--run" => o.run = true,
            "--help" | "-h" => {
                return Err(
                    "usage: steradian-app [--lesson ID] [--step N] [--screenshot PATH] \
                     [--exit-after-frames N] [--fresh] [--frame-stats] [--size WxH] [--run]"
                        .into(),
                );
            }
            other => return Err(format!("{other}: unknown argument (try --help)")),
        }
    }
    if o.screenshot.is_some() && o.exit_after_frames.is_none() {
        o.exit_after_frames = Some(10);
    }
    Ok((o, size))
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    let (options, size) = match parse_args() {
        Ok(v) => v,
        Err(e) => {
            eprintln!("{e}");
            return std::process::ExitCode::from(2);
        }
    };
    let native = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("steradian")
            .with_inner_size(size),
        ..Default::default()
    };
    match eframe::run_native(
        steradian_app::APP_NAME,
        native,
        Box::new(|cc| Ok(Box::new(steradian_app::SteradianApp::new(cc, options)))),
    ) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("steradian-app: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {}
