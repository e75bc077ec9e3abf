//! # steradian-app — the teaching visualiser
//!
//! An eframe app (wgpu renderer) built as a library so the desktop binary
//! `steradian-app` and the web build share it. Lessons live in [`lessons`], one file each,
//! listed in [`lessons::registry`]; the unit-sphere view is [`sphere`]. Every number the
//! app shows comes from the `steradian` core; the app only places inputs, transforms
//! views and picks.
//!
//! Lecture keys: `PageDown` / → next step or lesson, `PageUp` / ← previous, `P` the
//! presentation view (`C` unfolds its side panel), `R` resets the open lesson, F11
//! fullscreen, Esc leaves fullscreen, Ctrl + / Ctrl − / Ctrl 0 UI scale.
#![forbid(unsafe_code)]

pub mod app;
pub mod emitter;
pub mod exports;
pub mod format;
pub mod hemisphere;
pub mod i18n;
pub mod jobs;
pub mod lessons;
pub mod presets;
pub mod probe;
pub mod sphere;
pub mod state;
pub mod svg;
pub mod theme;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use app::{Options, SteradianApp};

/// Application name (window title and storage folder).
pub const APP_NAME: &str = "steradian";

/// The web entry point: starts the app in the canvas with id `steradian_canvas`. The
/// page's `#status` text stays until the app runs; when it cannot start (no canvas, no
/// WebGPU / WebGL2 context, a failed renderer) the status shows why instead of a blank
/// page ([`web::show_status`]).
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen(start)]
pub fn start() {
    use wasm_bindgen::JsCast as _;
    wasm_bindgen_futures::spawn_local(async {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let Some(canvas) = document
            .get_element_by_id("steradian_canvas")
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            web::show_status(Err("steradian could not start: the page has no canvas \
                 with id steradian_canvas"));
            return;
        };
        // `?run`: start the open lesson's run at launch, as the desktop's `--run` does.
        let app_options = Options {
            run: web::has_flag("run"),
            ..Options::default()
        };
        let options = eframe::WebOptions::default();
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                options,
                Box::new(move |cc| Ok(Box::new(SteradianApp::new(cc, app_options)))),
            )
            .await;
        match started {
            Ok(()) => web::show_status(Ok(())),
            Err(e) => {
                let why = e.as_string().unwrap_or_else(|| format!("{e:?}"));
                web::show_status(Err(&format!("steradian could not start: {why}")));
            }
        }
    });
}

/// The web build's door to [`probe::converge_json`] for the browser test: the JSON of a
/// convergence study (no timing), or the core's one-line error message as a JS error.
///
/// # Errors
/// The core's message for bad input.
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn converge_json(
    scene_toml: &str,
    estimator: &str,
    points: &str,
    samples: u32,
    runs: u32,
    seed: u32,
) -> Result<String, String> {
    probe::converge_json(
        scene_toml,
        estimator,
        points,
        u64::from(samples),
        runs,
        u64::from(seed),
    )
    .map_err(|e| e.to_string())
}
