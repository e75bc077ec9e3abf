//! The browser side of the web build: the page's `#lesson-id` and `?run`.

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
