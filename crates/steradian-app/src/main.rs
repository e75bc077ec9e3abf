//! The desktop binary `steradian-app`.
//!
//! ```text
//! steradian-app [--lesson ID] [--step N] [--lang ru|en] [--scale X] [--screenshot PATH]
//!               [--exit-after-frames N] [--fresh] [--frame-stats] [--size WxH] [--run]
//!               [--presentation] [--preset NAME] [--export-dir DIR]
//! ```
//! `--export-dir DIR` makes DIR the default export folder for this run (instead of the
//! pictures folder or the data folder, `steradian_app::exports`).
//! `--preset NAME` loads a preset scene (`assets/scenes/NAME.toml`, as the Scene menu
//! does) into the open lesson, or the first lesson that takes it.
//! `--presentation` opens in the presentation view (key `P`).
//! `--screenshot PATH --exit-after-frames N` runs N frames, saves a PNG of the window and
//! exits: status 0 once the PNG is written, 1 with a one-line reason on stderr when it
//! cannot be (used by `scripts/screenshots.sh`). `--fresh` neither reads nor writes the
//! saved state. `--lang` and `--scale` set the language and the UI scale for this run
//! without changing the saved ones (unless changed in the UI). `--run` starts the open
//! lesson's run at launch: sampling in the irradiance and rectangle-light lessons, the
//! selected failure case, or the estimator race (which prints a summary line when done:
//! `scripts/race_chart.sh` waits for it). Bad arguments exit with status 2 and one line
//! on stderr naming the option, before any window opens; so does a `--size` larger than
//! every monitor (checked on the event loop before eframe creates its window).
#![forbid(unsafe_code)]

#[cfg(not(target_arch = "wasm32"))]
mod display;

/// The window sizes `--size` accepts, per side, in pixels.
#[cfg(not(target_arch = "wasm32"))]
const SIZE_RANGE: std::ops::RangeInclusive<u32> = 64..=16384;

#[cfg(not(target_arch = "wasm32"))]
const USAGE: &str = "usage: steradian-app [--lesson ID] [--step N] [--lang ru|en] [--scale X] \
                     [--screenshot PATH] [--exit-after-frames N] [--fresh] [--frame-stats] \
                     [--size WxH] [--run] [--presentation] [--preset NAME] [--export-dir DIR]";

/// `--size WxH`: whole pixels, each side within [`SIZE_RANGE`].
#[cfg(not(target_arch = "wasm32"))]
fn parse_size(v: &str) -> Result<[f32; 2], String> {
    let bad = || {
        format!(
            "--size: expected WIDTHxHEIGHT in whole pixels, each from {} to {} (got {v:?})",
            SIZE_RANGE.start(),
            SIZE_RANGE.end()
        )
    };
    let (w, h) = v.split_once('x').ok_or_else(bad)?;
    let side = |s: &str| {
        s.parse::<u32>()
            .ok()
            .filter(|n| SIZE_RANGE.contains(n))
            .ok_or_else(bad)
    };
    Ok([side(w)? as f32, side(h)? as f32])
}

/// `--scale X`: a UI scale within [`steradian_app::app::SCALE_RANGE`].
#[cfg(not(target_arch = "wasm32"))]
fn parse_scale(v: &str) -> Result<f32, String> {
    let range = steradian_app::app::SCALE_RANGE;
    v.parse::<f32>()
        .ok()
        .filter(|x| range.contains(x))
        .ok_or_else(|| {
            format!(
                "--scale: expected a number from {} to {} (got {v:?})",
                range.start(),
                range.end()
            )
        })
}

/// `--lang ru|en`.
#[cfg(not(target_arch = "wasm32"))]
fn parse_preset(v: &str) -> Result<String, String> {
    let names: Vec<&str> = steradian_app::presets::PRESETS
        .iter()
        .map(|(n, _)| *n)
        .collect();
    if names.contains(&v) {
        Ok(v.to_owned())
    } else {
        Err(format!(
            "--preset: unknown preset {v:?} (expected one of {})",
            names.join(", ")
        ))
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn parse_lang(v: &str) -> Result<steradian_app::i18n::Lang, String> {
    use steradian_app::i18n::Lang;
    match v.to_ascii_lowercase().as_str() {
        "ru" => Ok(Lang::Ru),
        "en" => Ok(Lang::En),
        _ => Err(format!("--lang: expected ru or en (got {v:?})")),
    }
}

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
            "--lang" => o.lang = Some(parse_lang(&value("--lang")?)?),
            "--scale" => o.scale = Some(parse_scale(&value("--scale")?)?),
            "--screenshot" => o.screenshot = Some(value("--screenshot")?.into()),
            "--exit-after-frames" => {
                o.exit_after_frames = Some(
                    value("--exit-after-frames")?
                        .parse()
                        .map_err(|e| format!("--exit-after-frames: {e}"))?,
                );
            }
            "--size" => size = parse_size(&value("--size")?)?,
            "--fresh" => o.fresh = true,
            "--frame-stats" => o.frame_stats = true,
            "--run" => o.run = true,
            "--presentation" => o.presentation = true,
            "--preset" => o.preset = Some(parse_preset(&value("--preset")?)?),
            "--export-dir" => o.export_dir = Some(value("--export-dir")?),
            "--help" | "-h" => return Err(USAGE.into()),
            other => return Err(format!("{other}: unknown argument (try --help)")),
        }
    }
    if o.screenshot.is_some() && o.exit_after_frames.is_none() {
        o.exit_after_frames = Some(10);
    }
    if !o.fresh {
        o.state_path = steradian_app::state::default_path();
        if o.state_path.is_none() {
            eprintln!("steradian-app: no data folder (HOME is not set): settings are not saved");
        }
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
    // The app keeps its own state file (`steradian_app::state`); eframe's storage (window
    // geometry, egui memory) is pointed at the null device so that nothing else reads or
    // writes the user's `app.ron`.
    let null_device = if cfg!(windows) { "NUL" } else { "/dev/null" };
    let native = eframe::NativeOptions {
        renderer: eframe::Renderer::Wgpu,
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("steradian")
            .with_inner_size(size),
        persistence_path: Some(null_device.into()),
        ..Default::default()
    };
    display::run(
        native,
        size,
        Box::new(|cc| Ok(Box::new(steradian_app::SteradianApp::new(cc, options)))),
    )
}

#[cfg(target_arch = "wasm32")]
fn main() {}
