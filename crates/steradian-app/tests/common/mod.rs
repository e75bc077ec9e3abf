//! Shared helper of the UI tests: a wgpu render state on a software or hardware adapter.
//! With `CI=true` a missing adapter fails the test; elsewhere the test is skipped with
//! a printed reason, recorded for `scripts/check.sh`'s summary ([`skip`]).

use eframe::egui_wgpu;

/// A fresh render state, or `None` (after printing why) when no adapter is available
/// outside CI.
///
/// # Panics
/// When `CI=true` and no adapter can be created.
#[must_use]
pub fn render_state(test: &str) -> Option<egui_wgpu::RenderState> {
    let made = std::panic::catch_unwind(|| {
        egui_kittest::wgpu::create_render_state(
            egui_kittest::wgpu::default_wgpu_setup(),
            egui_wgpu::RendererOptions::PREDICTABLE,
        )
    });
    if let Ok(rs) = made {
        return Some(rs);
    }
    skip(
        test,
        "no wgpu adapter (install mesa-vulkan-drivers for lavapipe)",
    );
    None
}

/// Skips the calling test for `reason`: fails it with `CI=true`, else prints the reason
/// and records the skip in the file that `STERADIAN_SKIP_LOG` names (`scripts/check.sh`
/// counts those as skipped, not passed: cargo captures a passing test's output).
///
/// # Panics
/// When `CI=true`.
pub fn skip(test: &str, reason: &str) {
    let ci = std::env::var("CI").is_ok_and(|v| v == "true");
    let log = std::env::var_os("STERADIAN_SKIP_LOG").map(std::path::PathBuf::from);
    record_skip(test, reason, ci, log.as_deref());
}

/// [`skip`] with the environment passed in: panics when `ci`; else prints and appends
/// one line `<test thread>: <reason>` to `log` (the test thread's name is the test's
/// full path, unique per test).
///
/// # Panics
/// When `ci`, or when the log cannot be written.
pub fn record_skip(test: &str, reason: &str, ci: bool, log: Option<&std::path::Path>) {
    assert!(!ci, "{test}: {reason} (CI=true requires it)");
    eprintln!("{test}: SKIPPED, {reason}");
    if let Some(log) = log {
        use std::io::Write as _;
        let name = std::thread::current()
            .name()
            .unwrap_or(test)
            .replace('\n', " ");
        let line = format!("{name}: {}\n", reason.replace('\n', " "));
        let written = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(log)
            .and_then(|mut f| f.write_all(line.as_bytes()));
        assert!(
            written.is_ok(),
            "{test}: cannot record the skip in {}: {written:?}",
            log.display()
        );
    }
}

// Not every UI test file uses every helper below (projection.rs only needs the render
// state), hence the module-wide allowance for the items a file leaves unused.
#[allow(dead_code)]
mod app {
    use std::collections::HashMap;

    use eframe::egui;
    use egui_kittest::Harness;
    use egui_kittest::kittest::Queryable as _;
    use steradian_app::{Options, SteradianApp};

    /// The app at 1280×800 on the wgpu renderer with these options, after its first
    /// frames have run; `None` when no adapter is available outside CI.
    pub fn app_with(test: &str, options: Options) -> Option<Harness<'static, SteradianApp>> {
        let mut h = app_unrun(test, options)?;
        h.run();
        Some(h)
    }

    /// The app as [`app_with`] builds it, before any frame has run (for a lesson that
    /// keeps asking for frames, where `Harness::run` would not settle).
    pub fn app_unrun(test: &str, options: Options) -> Option<Harness<'static, SteradianApp>> {
        app_sized(test, options, egui::vec2(1280.0, 800.0))
    }

    /// [`app_unrun`] in a window of `size` pixels (the UI scale comes from `options`).
    pub fn app_sized(
        test: &str,
        options: Options,
        size: egui::Vec2,
    ) -> Option<Harness<'static, SteradianApp>> {
        let rs = super::render_state(test)?;
        // One export folder for every test, whatever the machine's pictures or data
        // folder (the race's and the picture's folder fields show it in snapshots).
        let options = Options {
            export_dir: options.export_dir.or_else(|| Some("exports".to_owned())),
            ..options
        };
        Some(
            Harness::builder()
                .with_size(size)
                .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(rs))
                .build_eframe(move |cc| SteradianApp::new(cc, options)),
        )
    }

    /// Loads preset `preset` (by name, from the app's embedded presets) as the Scene menu
    /// does, and runs the frames that follow; returns the preset's TOML.
    ///
    /// # Panics
    /// When there is no such preset.
    pub fn load_preset(h: &mut Harness<'static, SteradianApp>, preset: &str) -> &'static str {
        let (name, text) = steradian_app::presets::PRESETS
            .iter()
            .find(|(n, _)| *n == preset)
            .expect("the preset");
        h.state_mut().load_preset(name, text);
        h.run();
        text
    }

    /// The app opened on `lesson` with fresh state and `run` (the `--run` option), at
    /// its last step (everything shown), before any frame has run.
    pub fn app_launch(
        test: &str,
        lesson: &str,
        run: bool,
    ) -> Option<Harness<'static, SteradianApp>> {
        app_unrun(
            test,
            Options {
                lesson: Some(lesson.to_owned()),
                step: Some(usize::MAX),
                fresh: true,
                run,
                ..Options::default()
            },
        )
    }

    /// The app opened on `lesson` (its registry id) with fresh state, at its last step
    /// (everything shown; a lesson opened fresh otherwise starts at step 1).
    pub fn app(test: &str, lesson: &str) -> Option<Harness<'static, SteradianApp>> {
        app_with(
            test,
            Options {
                lesson: Some(lesson.to_owned()),
                step: Some(usize::MAX),
                fresh: true,
                ..Options::default()
            },
        )
    }

    /// The points of every `<polyline>` of an SVG document, in document order, as
    /// (x, y) in user units.
    ///
    /// # Panics
    /// When the document is not well-formed XML or a point is not `x,y` numbers.
    pub fn svg_polylines(svg: &str) -> Vec<Vec<[f64; 2]>> {
        let mut reader = quick_xml::Reader::from_str(svg);
        let mut lines = Vec::new();
        loop {
            match reader.read_event().expect("well-formed SVG") {
                quick_xml::events::Event::Eof => break,
                quick_xml::events::Event::Empty(e) if e.name().as_ref() == b"polyline" => {
                    let points =
                        e.try_get_attribute("points")
                            .expect("attribute")
                            .map_or(Vec::new(), |a| {
                                a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                                    .expect("value")
                                    .split(' ')
                                    .filter(|p| !p.is_empty())
                                    .map(|p| {
                                        let (x, y) = p.split_once(',').expect("x,y");
                                        [x.parse().expect("x"), y.parse().expect("y")]
                                    })
                                    .collect()
                            });
                    lines.push(points);
                }
                _ => {}
            }
        }
        lines
    }

    /// The number of points of every `<polyline>` of an SVG document, in document order.
    pub fn svg_polyline_lengths(svg: &str) -> Vec<usize> {
        svg_polylines(svg).iter().map(Vec::len).collect()
    }

    /// As a readout shows `text`: with the non-breaking spaces of
    /// `format::keep_together` (inside brackets and before a trailing unit).
    pub fn assert_label(h: &Harness<'_, SteradianApp>, text: &str) {
        let unit = text
            .rsplit(' ')
            .next()
            .filter(|u| !u.is_empty() && u.chars().any(char::is_alphabetic) && !u.contains('='));
        let shown = steradian_app::format::keep_together(text, unit.unwrap_or(""));
        assert!(
            h.query_all_by_label(text).next().is_some()
                || h.query_all_by_label(&shown).next().is_some()
                || h.query_all_by_label(&steradian_app::format::keep_together(text, ""))
                    .next()
                    .is_some(),
            "expected a label {text:?} on screen"
        );
    }

    /// An in-memory eframe storage.
    #[derive(Default)]
    pub struct MemStorage(pub HashMap<String, String>);

    impl MemStorage {
        /// Stores `value` under `key` as it is (for corrupt or older saved state).
        pub fn set_string_raw(&mut self, key: &str, value: &str) {
            self.0.insert(key.to_owned(), value.to_owned());
        }
    }

    impl eframe::Storage for MemStorage {
        fn get_string(&self, key: &str) -> Option<String> {
            self.0.get(key).cloned()
        }
        fn set_string(&mut self, key: &str, value: String) {
            self.0.insert(key.to_owned(), value);
        }
        fn remove_string(&mut self, key: &str) {
            self.0.remove(key);
        }
        fn flush(&mut self) {}
    }
}

#[allow(unused_imports)]
pub use app::{
    MemStorage, app, app_launch, app_sized, app_unrun, app_with, assert_label, load_preset,
    svg_polyline_lengths, svg_polylines,
};
