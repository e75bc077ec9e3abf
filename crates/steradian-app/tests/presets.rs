//! The embedded preset list matches `assets/scenes/*.toml`, and loading any preset never
//! panics: it loads, or leaves a message naming the preset.

use std::path::Path;

use egui_kittest::Harness;
use steradian_app::presets::PRESETS;
use steradian_app::{Options, SteradianApp};

#[test]
fn embedded_presets_match_the_scenes_folder() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/scenes");
    let mut on_disk: Vec<(String, String)> = std::fs::read_dir(&dir)
        .map(|rd| {
            rd.filter_map(Result::ok)
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|x| x == "toml"))
                .map(|p| {
                    let stem = p
                        .file_stem()
                        .and_then(|s| s.to_str())
                        .unwrap_or_default()
                        .to_owned();
                    let text = std::fs::read_to_string(&p).unwrap_or_default();
                    (stem, text)
                })
                .collect()
        })
        .unwrap_or_default();
    on_disk.sort();
    let embedded: Vec<(String, String)> = PRESETS
        .iter()
        .map(|(n, t)| ((*n).to_owned(), (*t).to_owned()))
        .collect();
    assert_eq!(
        embedded, on_disk,
        "PRESETS must embed exactly assets/scenes/*.toml"
    );
}

#[test]
fn loading_a_preset_never_panics_and_reports() {
    let mut h = Harness::builder().build_eframe(|cc| SteradianApp::new(cc, Options::default()));
    let cases: Vec<(&str, &str)> = PRESETS
        .iter()
        .copied()
        .chain([("broken", "this is [not toml"), ("empty", "")])
        .collect();
    for (name, text) in cases {
        h.state_mut().messages.clear();
        h.state_mut().load_preset(name, text);
        let msg = h.state().messages.join("\n");
        assert!(
            msg.starts_with(name),
            "loading {name} leaves a message naming it: {msg:?}"
        );
        h.run();
    }
}
