//! Where exports go: a documented default folder, created when first written to.
//!
//! The default ([`default_dir`]) is `steradian` in the user's pictures folder
//! (`$XDG_PICTURES_DIR`, else `Pictures` in the home folder, `$HOME` or `%USERPROFILE%`,
//! when it exists), else `exports` in the app's data folder (where its state is saved),
//! else the current folder; in the browser, where files are downloaded or shown, ".".
//! Every export joins its file name to the folder of its lesson or of the app's settings
//! with [`file_in`], which creates the folder.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The default folder set for this process ([`set_default_dir`]), if any.
static CHOSEN: OnceLock<String> = OnceLock::new();

/// Makes `dir` the default export folder of this process (the app's `--export-dir`); the
/// first call wins. Lessons created afterwards start with it.
pub fn set_default_dir(dir: &str) {
    let _ = CHOSEN.set(dir.to_owned());
}

/// The default export folder for these places (see the module doc): `pictures` the
/// user's pictures folder if known, `home` the home folder, `data` the app's data folder.
#[must_use]
pub fn default_dir_in(
    pictures: Option<PathBuf>,
    home: Option<PathBuf>,
    data: Option<PathBuf>,
) -> PathBuf {
    let pictures = pictures
        .filter(|p| !p.as_os_str().is_empty())
        .or_else(|| home.map(|h| h.join("Pictures")).filter(|p| p.is_dir()));
    match (pictures, data) {
        (Some(p), _) => p.join("steradian"),
        (None, Some(d)) => d.join("exports"),
        (None, None) => PathBuf::from("."),
    }
}

/// The default export folder, as text for the folder fields: the one set for this
/// process ([`set_default_dir`]), else this machine's (see the module doc).
#[must_use]
pub fn default_dir() -> String {
    if let Some(d) = CHOSEN.get() {
        return d.clone();
    }
    #[cfg(target_arch = "wasm32")]
    {
        ".".to_owned()
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let var = |k: &str| std::env::var_os(k).map(PathBuf::from);
        default_dir_in(
            var("XDG_PICTURES_DIR"),
            var("HOME").or_else(|| var("USERPROFILE")),
            eframe::storage_dir(crate::APP_NAME),
        )
        .display()
        .to_string()
    }
}

/// `dir`/`name`, with `dir` (and its parents) created when missing.
///
/// # Errors
/// The folder's creation error, with its path: `<dir>: <reason>`.
pub fn file_in(dir: &str, name: &str) -> Result<PathBuf, String> {
    let dir = Path::new(if dir.is_empty() { "." } else { dir });
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    Ok(dir.join(name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_is_the_pictures_folder_then_the_data_folder_then_here() {
        let tmp = std::env::temp_dir().join(format!("steradian_exports_{}", std::process::id()));
        let home = tmp.join("home");
        std::fs::create_dir_all(&home).expect("home");
        let data = Some(tmp.join("data"));
        let xdg = Some(tmp.join("Bilder"));
        assert_eq!(
            default_dir_in(xdg.clone(), Some(home.clone()), data.clone()),
            tmp.join("Bilder/steradian"),
            "XDG_PICTURES_DIR first"
        );
        assert_eq!(
            default_dir_in(None, Some(home.clone()), data.clone()),
            tmp.join("data/exports"),
            "no Pictures in the home folder: the data folder"
        );
        std::fs::create_dir_all(home.join("Pictures")).expect("Pictures");
        assert_eq!(
            default_dir_in(Some(PathBuf::new()), Some(home.clone()), data),
            home.join("Pictures/steradian"),
            "an empty XDG_PICTURES_DIR is ignored; ~/Pictures exists"
        );
        assert_eq!(default_dir_in(None, None, None), PathBuf::from("."));
        // file_in creates the folder.
        let dir = tmp.join("new/deeper");
        let path = file_in(&dir.display().to_string(), "x.svg").expect("created");
        assert!(dir.is_dir() && path == dir.join("x.svg"));
        let denied = file_in("/proc/steradian-no", "x.svg");
        assert!(denied.is_err_and(|e| e.starts_with("/proc/steradian-no: ")));
        std::fs::remove_dir_all(&tmp).ok();
    }
}
