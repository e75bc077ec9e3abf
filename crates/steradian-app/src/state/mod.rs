//! The app's saved state: where it lives, how a damaged copy is read (entry by entry,
//! field by field, so nothing readable is lost) and how it is written.
//!
//! On the desktop the state is one file, `app.ron` in the app's data folder
//! ([`default_path`]: `$XDG_DATA_HOME/steradian/app.ron`, else
//! `~/.local/share/steradian/app.ron` on Linux; eframe's folder on macOS and Windows),
//! a RON map of entries (`"settings"`, `"lesson/<id>"`) whose values are RON texts, the
//! layout eframe's own storage uses. [`file::StateFile`] reads it with a size limit and
//! without blocking, never rewrites it while nothing changed, keeps a copy of a damaged
//! file before the first overwrite and saves atomically. In the browser the same entries
//! go to the page's `localStorage` through eframe (each entry its own key, written by the
//! browser: no temporary file and no size limit of ours); an entry that was not read whole
//! is copied to `<key>.bak` before the first save writes over it.

pub mod fields;
#[cfg(not(target_arch = "wasm32"))]
pub mod file;

pub use fields::{Loaded, load_fields};

/// The desktop's state file: `app.ron` in eframe's data folder for the app
/// ([`crate::APP_NAME`]); `None` where the OS has no such folder.
#[cfg(not(target_arch = "wasm32"))]
#[must_use]
pub fn default_path() -> Option<std::path::PathBuf> {
    eframe::storage_dir(crate::APP_NAME).map(|d| d.join("app.ron"))
}
