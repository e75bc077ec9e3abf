//! The app: settings, start-up options, the open lesson and its steps, and the frame
//! (the lesson's tick, then its readouts and controls on the right and its view in the
//! centre). The panels around the lesson are in `chrome`, the File menu's scenes and
//! screenshots in `scenes`, the saved state in `persist` (see [`crate::state`]).

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use eframe::egui;
use serde::{Deserialize, Serialize};

use crate::i18n::Lang;
use crate::lessons::{self, Cx, Lesson};
use crate::theme::Theme;

mod chrome;
mod persist;
mod present;
mod scenes;

/// Scroll bars of the side panels: always drawn, so that a lecturer sees there is more
/// below (a panel cut off at the bottom with no bar hides its controls).
pub(super) const VISIBLE_BARS: egui::scroll_area::ScrollBarVisibility =
    egui::scroll_area::ScrollBarVisibility::AlwaysVisible;

/// Storage key of the settings.
const SETTINGS_KEY: &str = "settings";

/// Persisted settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Interface language.
    pub lang: Lang,
    /// UI scale (egui zoom factor).
    pub zoom: f32,
    /// Id of the open lesson.
    pub lesson: String,
    /// Current step of each lesson, by id.
    pub steps: BTreeMap<String, usize>,
    /// Folder for exported screenshots and scenes.
    pub export_dir: String,
    /// Colour theme (dark by default; never the system's).
    pub theme: Theme,
    /// Presentation view (key `P`): the lesson list and the side panel folded away, the
    /// figure, the step, the formula and the readouts large.
    pub presentation: bool,
    /// Width multiplier of figure lines and points, 1 to 4 (the top bar's "Lines").
    pub line_width: f32,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            lang: Lang::Ru,
            zoom: 1.0,
            lesson: "plane_angle".into(),
            steps: BTreeMap::new(),
            export_dir: crate::exports::default_dir(),
            theme: Theme::Dark,
            presentation: false,
            line_width: 1.5,
        }
    }
}

/// The UI scales (egui zoom factors) accepted from saved state and `--scale`.
pub const SCALE_RANGE: std::ops::RangeInclusive<f32> = 0.5..=4.0;

/// Start-up options (the desktop binary's command line).
#[derive(Debug, Clone, Default)]
#[allow(clippy::struct_excessive_bools)] // independent command-line switches
pub struct Options {
    /// Open this lesson (by id).
    pub lesson: Option<String>,
    /// Open at this step (clamped to the lesson's steps); the last step when `None` with a screenshot.
    pub step: Option<usize>,
    /// Save a PNG of the window here once `exit_after_frames` frames have run, then exit.
    pub screenshot: Option<PathBuf>,
    /// Frames to run before the screenshot / exit.
    pub exit_after_frames: Option<u64>,
    /// Ignore the saved state: nothing is read and nothing is written.
    pub fresh: bool,
    /// The desktop's state file ([`crate::state::default_path`] in the binary): read in
    /// [`SteradianApp::new`] and written by [`eframe::App::save`] instead of eframe's
    /// storage. `None`: eframe's storage (the browser's `localStorage`, tests).
    pub state_path: Option<PathBuf>,
    /// Interface language for this run (`--lang`); the saved language stays on disk
    /// unless the language is changed in the UI.
    pub lang: Option<Lang>,
    /// UI scale for this run (`--scale`, within [`SCALE_RANGE`]); the saved scale stays
    /// on disk unless the scale is changed in the UI.
    pub scale: Option<f32>,
    /// Print frame-time statistics at exit.
    pub frame_stats: bool,
    /// Open in the presentation view (`--presentation`) for this run.
    pub presentation: bool,
    /// Start the open lesson's run on the first frame ([`Lesson::start_run`]: sampling,
    /// the race, the selected gallery case); `--run`, web `?run`.
    pub run: bool,
    /// Load this preset (a name of [`crate::presets::PRESETS`]) at launch, as the Scene
    /// menu does: into the open lesson when it takes scenes, else into the first lesson
    /// that does (`--preset`).
    pub preset: Option<String>,
    /// The default export folder for this process (`--export-dir`) instead of
    /// [`crate::exports::default_dir`]'s; a folder saved in the state is kept.
    pub export_dir: Option<String>,
}

/// Frame-time statistics of the UI pass (layout; measured in `ui`).
#[derive(Debug, Clone, Default)]
pub struct FrameStats {
    /// Per-frame seconds of the app's UI code.
    pub ui_secs: Vec<f64>,
    /// Per-frame CPU seconds eframe reports for the previous frame (layout + tessellation + paint).
    pub cpu_secs: Vec<f64>,
}

/// The steradian app.
#[allow(clippy::struct_excessive_bools)] // independent per-window flags, none implies another
pub struct SteradianApp {
    /// Settings (persisted).
    pub settings: Settings,
    /// The lessons, in registry order.
    pub lessons: Vec<Box<dyn Lesson>>,
    /// Index of the open lesson.
    pub current: usize,
    /// Whether the wgpu renderer is available.
    pub gpu: bool,
    /// Messages shown in the status line (latest last).
    pub messages: Vec<String>,
    /// The text of the last saved or shown scene.
    pub scene_text: Option<String>,
    /// "Load scene": the path typed in the File menu (desktop).
    pub load_path: String,
    /// "Load scene": the TOML text pasted in the File menu (desktop and web).
    pub load_text: String,
    /// Frame statistics.
    pub stats: FrameStats,
    options: Options,
    frames: u64,
    shot_done: Arc<Mutex<Option<Result<String, String>>>>,
    shot_requested: bool,
    /// The scripted screenshot's outcome once written (or failed).
    shot_outcome: Option<Result<String, String>>,
    /// The desktop's state file (with [`Options::state_path`], not `--fresh`).
    #[cfg(not(target_arch = "wasm32"))]
    state: Option<crate::state::file::StateFile>,
    /// The saved language while `--lang` overrides it (written back instead of the override).
    saved_lang: Option<Lang>,
    /// The saved scale while `--scale` overrides it.
    saved_zoom: Option<f32>,
    /// Saved values read in part or not at all from eframe's storage (the browser's
    /// `localStorage`), as (key, text): copied to `key.bak` before the first save.
    damaged_saved: Vec<(String, String)>,
    zoom_applied: bool,
    /// The theme last applied to the context (applied again when the setting changes).
    theme_applied: Option<Theme>,
    /// Presentation view: the side panel unfolded (the strip's button, key `C`).
    pub show_controls: bool,
    /// A lesson or step was entered by navigation since the last frame (its run may
    /// start: [`Lesson::run_from_step`]).
    entered: bool,
    /// The page's `#lesson-id` as last seen (web build; unused on the desktop).
    seen_hash: Option<String>,
}

impl SteradianApp {
    /// Creates the app; installs the sphere view's GPU resources when wgpu is available.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, options: Options) -> Self {
        // eframe's web runner leaves Ctrl+= / Ctrl+− / Ctrl+0 to the browser's page zoom;
        // the app takes them, as on the desktop, so that they change its own UI scale (the
        // page keeps the browser from zooming too: `web/index.html`).
        #[cfg(target_arch = "wasm32")]
        cc.egui_ctx.options_mut(|o| o.zoom_with_keyboard = true);
        if let Some(dir) = &options.export_dir {
            crate::exports::set_default_dir(dir);
        }
        let gpu = if let Some(rs) = cc.wgpu_render_state.as_ref() {
            crate::sphere::install(rs);
            true
        } else {
            false
        };
        cc.egui_ctx.set_fonts(fonts());
        let mut app = Self {
            settings: Settings::default(),
            lessons: lessons::registry(),
            current: 0,
            gpu,
            messages: Vec::new(),
            scene_text: None,
            load_path: String::new(),
            load_text: String::new(),
            stats: FrameStats::default(),
            options,
            frames: 0,
            shot_done: Arc::new(Mutex::new(None)),
            shot_requested: false,
            shot_outcome: None,
            #[cfg(not(target_arch = "wasm32"))]
            state: None,
            saved_lang: None,
            saved_zoom: None,
            damaged_saved: Vec::new(),
            zoom_applied: false,
            theme_applied: None,
            show_controls: false,
            entered: false,
            seen_hash: None,
        };
        if !app.options.fresh {
            app.load_saved(cc.storage);
        }
        if let Some(id) = app.options.lesson.clone() {
            if !app.open(&id) {
                app.messages.push(format!("--lesson {id}: no such lesson"));
            }
        } else {
            let id = app.settings.lesson.clone();
            app.open(&id);
        }
        if let Some(step) = app.options.step {
            app.set_step(step);
        } else if app.options.screenshot.is_some() {
            app.set_step(usize::MAX);
        }
        if let Some(lang) = app.options.lang {
            app.saved_lang = Some(app.settings.lang);
            app.settings.lang = lang;
        }
        if app.options.presentation {
            app.settings.presentation = true;
        }
        if let Some(scale) = app.options.scale {
            app.saved_zoom = Some(app.settings.zoom);
            app.settings.zoom = scale;
        }
        // What was read, written back as the app writes it, is the state on disk: only a
        // change from here on rewrites the file.
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(mut file) = app.state.take() {
            app.write_state(&mut file);
            file.mark_baseline();
            app.state = Some(file);
        }
        // A preset asked for at launch is loaded as from the Scene menu: a change like
        // any other (after the baseline, so the state file is written only if it is kept).
        if let Some(name) = app.options.preset.clone() {
            match crate::presets::PRESETS.iter().find(|(n, _)| *n == name) {
                Some((n, text)) => app.load_preset(n, text),
                None => app
                    .messages
                    .push(format!("--preset {name}: no such preset")),
            }
        }
        if !gpu {
            app.messages
                .push("wgpu renderer unavailable: the 3-D view is off".into());
        }
        // Launching is not navigating: a run starts at launch only with `--run`.
        app.entered = false;
        #[cfg(not(target_arch = "wasm32"))]
        for m in &app.messages {
            eprintln!("steradian-app: {m}");
        }
        app
    }

    /// Opens a lesson by id; false when there is none.
    pub fn open(&mut self, id: &str) -> bool {
        match self.lessons.iter().position(|l| l.id() == id) {
            Some(i) => {
                self.current = i;
                id.clone_into(&mut self.settings.lesson);
                self.entered = true;
                true
            }
            None => false,
        }
    }

    /// Keeps the page's `#lesson-id` and the open lesson in step (web build): a hash
    /// the user changed (a link, a bookmark, the back button) opens its lesson, and
    /// navigation inside the app writes the open lesson's id back. Ids are written with
    /// hyphens (`#solid-angle`); underscores are accepted too.
    pub fn sync_hash(&mut self, hash: Option<String>) -> Option<String> {
        let hash = hash.unwrap_or_default();
        let hash = hash.trim_start_matches('#').to_string();
        if self.seen_hash.as_deref() != Some(hash.as_str()) {
            // The page's first hash is where it was launched, not a navigation.
            let launching = self.seen_hash.is_none();
            if !hash.is_empty() && !self.open(&hash.replace('-', "_")) {
                self.messages.push(format!("#{hash}: no such lesson"));
            }
            if launching {
                self.entered = false;
            }
            self.seen_hash = Some(hash);
        }
        let want = self.lesson().id().replace('_', "-");
        if self.seen_hash.as_deref() == Some(want.as_str()) {
            None
        } else {
            self.seen_hash = Some(want.clone());
            Some(want)
        }
    }

    /// The open lesson.
    #[must_use]
    pub fn lesson(&self) -> &dyn Lesson {
        self.lessons[self.current].as_ref()
    }

    /// The open lesson, mutable.
    pub fn lesson_mut(&mut self) -> &mut dyn Lesson {
        self.lessons[self.current].as_mut()
    }

    /// The open lesson as its concrete type.
    pub fn lesson_as<T: 'static>(&mut self) -> Option<&mut T> {
        let any: &mut dyn std::any::Any = self.lessons[self.current].as_mut();
        any.downcast_mut::<T>()
    }

    fn step_count(&self) -> usize {
        self.lesson().steps(self.settings.lang).len().max(1)
    }

    /// The open lesson's current step: where the saved session left it, else step 1
    /// (index 0), so that a lesson opened fresh reveals its pieces one by one.
    #[must_use]
    pub fn step(&self) -> usize {
        let n = self.step_count();
        self.settings
            .steps
            .get(self.lesson().id())
            .copied()
            .unwrap_or(0)
            .min(n - 1)
    }

    /// Sets the open lesson's step (clamped), as a saved session or a test does: the
    /// step's run is not started ([`Self::go_to_step`] is the user's navigation).
    pub fn set_step(&mut self, step: usize) {
        let n = self.step_count();
        let id = self.lesson().id().to_owned();
        self.settings.steps.insert(id, step.min(n - 1));
    }

    /// Goes to a step of the open lesson as the user does (keys, step buttons): as
    /// [`Self::set_step`], and a step that shows the lesson's run starts it
    /// ([`crate::lessons::Lesson::run_from_step`]).
    pub fn go_to_step(&mut self, step: usize) {
        self.set_step(step);
        self.entered = true;
    }

    /// Next step, or the next lesson's first step after the last one (`PageDown`, →).
    pub fn next(&mut self) {
        let s = self.step();
        if s + 1 < self.step_count() {
            self.go_to_step(s + 1);
        } else if self.current + 1 < self.lessons.len() {
            let id = self.lessons[self.current + 1].id();
            self.open(id);
            self.go_to_step(0);
        }
    }

    /// Previous step, or the previous lesson's last step (`PageUp`, ←).
    pub fn prev(&mut self) {
        let s = self.step();
        if s > 0 {
            self.go_to_step(s - 1);
        } else if self.current > 0 {
            let id = self.lessons[self.current - 1].id();
            self.open(id);
            self.go_to_step(usize::MAX);
        }
    }
}

/// egui's bundled fonts, with Hack after Ubuntu-Light in the proportional family: Ubuntu
/// has the superscript digits of the log-axis ticks (10⁻³) but not the superscript minus
/// (U+207B), which would otherwise be drawn as a missing glyph.
fn fonts() -> egui::FontDefinitions {
    let mut fonts = egui::FontDefinitions::default();
    if let Some(family) = fonts.families.get_mut(&egui::FontFamily::Proportional) {
        let at = family
            .iter()
            .position(|f| f == "Ubuntu-Light")
            .map_or(0, |i| i + 1);
        family.insert(at, "Hack".to_owned());
    }
    fonts
}

impl eframe::App for SteradianApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let t0 = web_time::Instant::now();
        let ctx = ui.ctx().clone();
        // The saved (or --scale) zoom takes effect from the next pass on: until then
        // `ctx.zoom_factor()` still reports the old one.
        let applying_zoom = !self.zoom_applied;
        if applying_zoom {
            ctx.set_zoom_factor(self.settings.zoom);
            self.zoom_applied = true;
        }
        self.keys(&ctx);
        self.poll_results();
        #[cfg(target_arch = "wasm32")]
        {
            if let Some(new) = self.sync_hash(crate::web::location_hash()) {
                crate::web::set_location_hash(&new);
            }
            // A link outside the canvas changes the hash without an input event: look
            // again a few times a second.
            ctx.request_repaint_after(std::time::Duration::from_millis(250));
        }
        if self.options.run {
            self.options.run = false;
            self.lessons[self.current].start_run(&ctx);
        }
        let lang = self.settings.lang;
        let cx = Cx {
            lang,
            step: self.step(),
            gpu: self.gpu,
            line: self.settings.line_width.clamp(1.0, 4.0) * self.settings.theme.line_factor(),
        };
        if std::mem::take(&mut self.entered) {
            let lesson = self.lessons[self.current].as_mut();
            if lesson.run_from_step().is_some_and(|s| cx.step >= s) && !lesson.has_run() {
                lesson.auto_run(&ctx);
            }
        }
        // The open lesson advances its work once, before anything is drawn.
        self.lessons[self.current].tick(&ctx, cx);

        if self.theme_applied != Some(self.settings.theme) {
            self.settings.theme.apply(&ctx);
            self.theme_applied = Some(self.settings.theme);
        }
        crate::format::start_readout_log(&ctx);
        crate::format::set_language(&ctx, self.settings.lang);
        crate::format::set_line_width(&ctx, cx.line);
        lessons::common::clear_legend_log(&ctx);
        self.panels(ui, cx);

        if !applying_zoom {
            self.settings.zoom = ctx.zoom_factor();
        }
        self.track_overrides();
        self.frames += 1;
        #[cfg(target_arch = "wasm32")]
        {
            crate::web::record_frame_work(t0.elapsed().as_secs_f64());
            crate::web::record_run_progress(self.lessons[self.current].run_progress());
        }
        if self.options.frame_stats {
            self.stats.ui_secs.push(t0.elapsed().as_secs_f64());
            if let Some(c) = frame.info().cpu_usage {
                self.stats.cpu_secs.push(f64::from(c));
            }
        }
        if let Some(n) = self.options.exit_after_frames {
            // Keep frames coming until the requested count is reached.
            ctx.request_repaint();
            if self.frames >= n {
                if let Some(path) = self.options.screenshot.clone() {
                    if !self.shot_requested {
                        self.shot_requested = true;
                        self.request_screenshot(&ctx, path);
                    } else if let Some(outcome) = self.shot_outcome.take() {
                        self.finish_scripted(&ctx, &outcome);
                    }
                } else {
                    self.finish_scripted(&ctx, &Ok(String::new()));
                }
            }
        }
    }

    /// Saves the state: nothing with `--fresh`; on the desktop into the state file
    /// (written only when it changed, atomically; eframe's own `storage` is not used),
    /// else into eframe's storage.
    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if self.options.fresh {
            return;
        }
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(mut file) = self.state.take() {
            self.write_state(&mut file);
            eframe::Storage::flush(&mut file);
            self.state = Some(file);
            return;
        }
        self.keep_damaged_copies(storage);
        self.write_state(storage);
    }

    fn on_exit(&mut self) {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(file) = &mut self.state {
            file.finish();
            for m in file.take_messages() {
                eprintln!("steradian-app: {m}");
            }
        }
        if self.options.frame_stats {
            print_stats(&self.stats);
        }
    }
}

/// Prints mean / median / 95th percentile / max of the frame statistics.
pub fn print_stats(stats: &FrameStats) {
    for (name, v) in [
        ("ui (layout)", &stats.ui_secs),
        ("eframe cpu_usage", &stats.cpu_secs),
    ] {
        let v = lessons::common::sorted(v.get(10..).unwrap_or_default());
        if v.is_empty() {
            continue;
        }
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let pick = |q: f64| lessons::common::percentile(&v, q).unwrap_or(0.0) * 1e3;
        println!(
            "frame {name}: n={} mean={:.3} ms median={:.3} ms p95={:.3} ms max={:.3} ms",
            v.len(),
            mean * 1e3,
            pick(0.5),
            pick(0.95),
            pick(1.0)
        );
    }
}
