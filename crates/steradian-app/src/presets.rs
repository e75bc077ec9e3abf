//! Preset scenes from `assets/scenes/*.toml`, embedded at build time (see `build.rs`).

include!(concat!(env!("OUT_DIR"), "/presets.rs"));

/// Parses a preset with the core.
///
/// # Errors
/// The core's parse error, with the field named.
pub fn parse(text: &str) -> steradian::Result<steradian::scene::Scene> {
    steradian::scene::Scene::from_toml_str(text)
}
