//! The browser side of the web build: the page's `#lesson-id`.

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
