//! The browser side of the web build: the page's `#lesson-id`, `?run`, its `#status` line,
//! and the measured work per frame for the browser test.

/// The page's location hash (`#solid-angle`), if there is a window.
#[must_use]
pub fn location_hash() -> Option<String> {
    web_sys::window()?.location().hash().ok()
}

/// Writes the page's location hash (`solid-angle` → `#solid-angle`).
pub fn set_location_hash(hash: &str) {
    if let Some(w) = web_sys::window() {
        let _ = w.location().set_hash(hash);
    }
}

/// Whether the page's query string has the flag `name` (`index.html?run#estimator-race`:
/// `has_flag("run")`), the web build's counterpart of a command-line flag.
#[must_use]
pub fn has_flag(name: &str) -> bool {
    web_sys::window()
        .and_then(|w| w.location().search().ok())
        .is_some_and(|q| q.trim_start_matches('?').split('&').any(|p| p == name))
}

/// The page's `#status` line: hidden once the app runs (`Ok`), or showing the reason it
/// could not start in the page's error style (`Err`), so that a failed start is never a
/// blank page. Does nothing on a page without `#status`.
pub fn show_status(result: Result<(), &str>) {
    let Some(status) = web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("status"))
    else {
        return;
    };
    match result {
        Ok(()) => {
            if status.class_name() != "error" {
                let _ = status.set_attribute("style", "display: none");
            }
        }
        Err(message) => {
            status.set_class_name("error");
            status.set_text_content(Some(message));
            let _ = status.remove_attribute("style");
        }
    }
}

thread_local! {
    /// (frames, longest, last) seconds of the app's own work per frame, since the last reset.
    static FRAME_WORK: std::cell::Cell<(u64, f64, f64)> = const { std::cell::Cell::new((0, 0.0, 0.0)) };
}

/// Records one frame's own work (the app's `ui` pass: input, the open lesson's tick — a
/// time slice of its computation — and layout; not the browser's drawing).
pub fn record_frame_work(secs: f64) {
    FRAME_WORK.with(|w| {
        let (n, max, _) = w.get();
        w.set((n + 1, max.max(secs), secs));
    });
}

/// The frames since the last reset and their longest and last work in ms, as JSON
/// `{"frames", "max_ms", "last_ms"}` (the browser test's view of the time slices).
#[wasm_bindgen::prelude::wasm_bindgen]
#[must_use]
pub fn frame_work_json() -> String {
    let (n, max, last) = FRAME_WORK.with(std::cell::Cell::get);
    format!(
        "{{\"frames\":{n},\"max_ms\":{},\"last_ms\":{}}}",
        max * 1e3,
        last * 1e3
    )
}

/// Starts a new measurement for [`frame_work_json`].
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn frame_work_reset() {
    FRAME_WORK.with(|w| w.set((0, 0.0, 0.0)));
}

thread_local! {
    /// The open lesson's run progress after the last frame ([`record_run_progress`]).
    static RUN_PROGRESS: std::cell::Cell<Option<f64>> = const { std::cell::Cell::new(None) };
}

/// Records the open lesson's run progress after a frame (`Lesson::run_progress`).
pub fn record_run_progress(progress: Option<f64>) {
    RUN_PROGRESS.with(|p| p.set(progress));
}

/// The open lesson's run progress as JSON `{"progress": fraction in [0, 1] or null}` (the
/// browser measurement of how far the race gets in a minute, `scripts/web_progress.sh`).
#[wasm_bindgen::prelude::wasm_bindgen]
#[must_use]
pub fn run_progress_json() -> String {
    match RUN_PROGRESS.with(std::cell::Cell::get) {
        Some(p) => format!("{{\"progress\":{p}}}"),
        None => "{\"progress\":null}".to_owned(),
    }
}
