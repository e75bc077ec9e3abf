//! The preset scenes compiled into the crate, and `impl FromStr for Scene`.
//!
//! The presets are the TOML files of the repository's `assets/scenes` (the crate's
//! `scenes/` folder links to them), embedded at build time, so a crate user without the
//! repository has them too: `Scene::preset("rectangle_light")`.

use super::Scene;
use crate::error::{Error, Result};

/// (name, TOML text) of every preset, sorted by name (written by `build.rs`).
const PRESETS: &[(&str, &str)] = include!(concat!(env!("OUT_DIR"), "/presets.rs"));

impl Scene {
    /// The names of the compiled-in presets, sorted (the file names of `assets/scenes`
    /// without `.toml`, e.g. `rectangle_light`, `sphere_light`, `uniform_sky`).
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let names: Vec<&str> = Scene::preset_names().collect();
    /// assert!(names.contains(&"rectangle_light"));
    /// assert!(names.is_sorted());
    /// ```
    #[must_use]
    pub fn preset_names() -> impl ExactSizeIterator<Item = &'static str> {
        PRESETS.iter().map(|(name, _)| *name)
    }

    /// The TOML text of the preset `name`, as compiled in (`None` for an unknown name).
    #[must_use]
    pub fn preset_text(name: &str) -> Option<&'static str> {
        PRESETS.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
    }

    /// The preset scene `name` (one of [`Scene::preset_names`]), parsed.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let scene = Scene::preset("rectangle_light")?;
    /// assert!(scene.title.is_some());
    /// assert!(scene.evaluate()?.irradiance > 0.0);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `preset: unknown preset "x" (expected one of …)`; a preset that does not parse
    /// (never for the shipped files: a test parses each).
    pub fn preset(name: &str) -> Result<Self> {
        let text = Self::preset_text(name).ok_or_else(|| {
            let names: Vec<&str> = Self::preset_names().collect();
            Error::invalid(
                "preset",
                format!(
                    "unknown preset \"{name}\" (expected one of {})",
                    names.join(", ")
                ),
            )
        })?;
        Self::from_toml_str(text)
    }
}

impl std::str::FromStr for Scene {
    type Err = Error;

    /// [`Scene::from_toml_str`]: `let scene: Scene = text.parse()?`.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let scene: Scene = "[receiver]\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n".parse()?;
    /// assert_eq!(scene.evaluate()?.irradiance, 0.0);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    fn from_str(text: &str) -> Result<Self> {
        Self::from_toml_str(text)
    }
}

#[cfg(test)]
mod tests {
    use super::Scene;

    /// Every file of `scenes/` is compiled in (the list is read from the folder here,
    /// independently of `build.rs`), parses, and has a title.
    #[test]
    fn every_preset_file_is_compiled_in_and_parses() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
        let mut on_disk: Vec<String> = std::fs::read_dir(&dir)
            .expect("scenes folder")
            .filter_map(|e| {
                let p = e.ok()?.path();
                (p.extension()? == "toml").then(|| p.file_stem()?.to_str().map(str::to_string))?
            })
            .collect();
        on_disk.sort();
        let compiled: Vec<String> = Scene::preset_names().map(str::to_string).collect();
        assert_eq!(compiled, on_disk, "compiled-in presets = scenes/*.toml");
        assert!(compiled.len() >= 10, "the shipped presets are there");
        for name in Scene::preset_names() {
            let text = std::fs::read_to_string(dir.join(format!("{name}.toml"))).expect("read");
            assert_eq!(
                Scene::preset_text(name),
                Some(text.as_str()),
                "{name}: same text"
            );
            let scene = Scene::preset(name).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(scene.title.is_some(), "{name}: has a title");
        }
    }

    #[test]
    fn unknown_preset_names_the_field_and_the_choices() {
        let e = Scene::preset("nope").expect_err("unknown");
        let msg = e.to_string();
        assert!(msg.starts_with("preset: unknown preset \"nope\""), "{msg}");
        assert!(msg.contains("rectangle_light"), "{msg}");
    }

    #[test]
    fn from_str_is_from_toml_str() {
        let text = Scene::preset_text("rectangle_light").expect("preset");
        let a: Scene = text.parse().expect("parses");
        assert_eq!(a, Scene::from_toml_str(text).expect("parses"), "same scene");
        let e = "receiver = 3".parse::<Scene>().expect_err("bad");
        assert_eq!(e.field(), "receiver", "{e}");
    }
}
