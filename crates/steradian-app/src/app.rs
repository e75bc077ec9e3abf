//! The app: top bar (menu, language, UI scale, fullscreen), lesson list and steps on the
//! left, the lesson's readouts and controls on the right, its view in the centre;
//! lecture-mode keys; persistence; presets; PNG export.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use eframe::egui;
use serde::{Deserialize, Serialize};

use crate::i18n::Lang;
use crate::lessons::{self, Cx, Lesson};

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
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            lang: Lang::Ru,
            zoom: 1.0,
            lesson: "plane_angle".into(),
            steps: BTreeMap::new(),
            export_dir: ".".into(),
        }
    }
}

/// Start-up options (the desktop binary's command line).
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// Open this lesson (by id).
    pub lesson: Option<String>,
    /// Open at this step (clamped to the lesson's steps); the last step when `None` with a screenshot.
    pub step: Option<usize>,
    /// Save a PNG of the window here once `exit_after_frames` frames have run, then exit.
    pub screenshot: Option<PathBuf>,
    /// Frames to run before the screenshot / exit.
    pub exit_after_frames: Option<u64>,
    /// Ignore the saved state.
    pub fresh: bool,
    /// Print frame-time statistics at exit.
    pub frame_stats: bool,
    /// Start the open lesson's run on the first frame ([`Lesson::start_run`]: sampling,
    /// the race, the selected gallery case); `--run`, web `?run`.
    pub run: bool,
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
    shot_done: Arc<Mutex<Option<String>>>,
    shot_requested: bool,
    zoom_applied: bool,
    /// The page's `#lesson-id` as last seen (web build; unused on the desktop).
    seen_hash: Option<String>,
}

impl SteradianApp {
    /// Creates the app; installs the sphere view's GPU resources when wgpu is available.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, options: Options) -> Self {
        let gpu = if let Some(rs) = cc.wgpu_render_state.as_ref() {
            crate::sphere::install(rs);
            true
        } else {
            false
        };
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
            zoom_applied: false,
            seen_hash: None,
        };
        if !app.options.fresh
            && let Some(storage) = cc.storage
        {
            app.load_from(storage);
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
        if !gpu {
            app.messages
                .push("wgpu renderer unavailable: the 3-D view is off".into());
        }
        app
    }

    /// Restores settings and lesson states; anything unreadable keeps its defaults and
    /// leaves a message.
    pub fn load_from(&mut self, storage: &dyn eframe::Storage) {
        if storage.get_string(SETTINGS_KEY).is_some() {
            match eframe::get_value::<Settings>(storage, SETTINGS_KEY) {
                Some(s) => self.settings = s,
                None => self
                    .messages
                    .push("settings: saved state unreadable, defaults used".into()),
            }
        }
        if !(0.5..=4.0).contains(&self.settings.zoom) {
            self.settings.zoom = 1.0;
        }
        for lesson in &mut self.lessons {
            if let Err(e) = lesson.load(storage) {
                self.messages.push(e);
            }
        }
    }

    /// Opens a lesson by id; false when there is none.
    pub fn open(&mut self, id: &str) -> bool {
        match self.lessons.iter().position(|l| l.id() == id) {
            Some(i) => {
                self.current = i;
                id.clone_into(&mut self.settings.lesson);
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
            if !hash.is_empty() && !self.open(&hash.replace('-', "_")) {
                self.messages.push(format!("#{hash}: no such lesson"));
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
        self.lessons[self.current].as_any_mut().downcast_mut::<T>()
    }

    fn step_count(&self) -> usize {
        self.lesson().steps(self.settings.lang).len().max(1)
    }

    /// The open lesson's current step.
    #[must_use]
    pub fn step(&self) -> usize {
        let n = self.step_count();
        self.settings
            .steps
            .get(self.lesson().id())
            .copied()
            .unwrap_or(n - 1)
            .min(n - 1)
    }

    /// Sets the open lesson's step (clamped).
    pub fn set_step(&mut self, step: usize) {
        let n = self.step_count();
        let id = self.lesson().id().to_owned();
        self.settings.steps.insert(id, step.min(n - 1));
    }

    /// Next step, or the next lesson's first step after the last one (`PageDown`, →).
    pub fn next(&mut self) {
        let s = self.step();
        if s + 1 < self.step_count() {
            self.set_step(s + 1);
        } else if self.current + 1 < self.lessons.len() {
            let id = self.lessons[self.current + 1].id();
            self.open(id);
            self.set_step(0);
        }
    }

    /// Previous step, or the previous lesson's last step (`PageUp`, ←).
    pub fn prev(&mut self) {
        let s = self.step();
        if s > 0 {
            self.set_step(s - 1);
        } else if self.current > 0 {
            let id = self.lessons[self.current - 1].id();
            self.open(id);
            self.set_step(usize::MAX);
        }
    }

    /// Gives a parsed scene to the open lesson, else to the first lesson that uses it
    /// (which is then opened); whether one did.
    fn apply_to_lessons(&mut self, scene: &steradian::scene::Scene) -> bool {
        if self.lesson_mut().apply_scene(scene) {
            return true;
        }
        if let Some(i) = self.lessons.iter_mut().position(|l| l.apply_scene(scene)) {
            let id = self.lessons[i].id();
            self.open(id);
            return true;
        }
        false
    }

    /// Loads a preset scene into the lessons that use it.
    pub fn load_preset(&mut self, name: &str, text: &str) {
        match crate::presets::parse(text) {
            Ok(scene) => {
                let used = self.apply_to_lessons(&scene);
                self.messages.push(if used {
                    format!("{name}: loaded")
                } else {
                    format!("{name}: no lesson uses this scene")
                });
            }
            Err(e) => self.messages.push(format!("{name}: {e}")),
        }
    }

    /// "Load scene (TOML)": parses `text` with the core and applies it like a preset.
    /// On a parse error the status line shows the core's one-line message exactly
    /// (e.g. `emitter[0].radius: must be finite (got NaN)`) and no lesson changes.
    /// Returns whether a lesson took the scene.
    pub fn load_scene_text(&mut self, text: &str) -> bool {
        let lang = self.settings.lang;
        match crate::presets::parse(text) {
            Ok(scene) => {
                let used = self.apply_to_lessons(&scene);
                self.messages.push(if used {
                    lang.tr("сцена загружена", "scene loaded").to_owned()
                } else {
                    lang.tr(
                        "сцена прочитана, но ни один урок её не использует",
                        "scene read, but no lesson uses it",
                    )
                    .to_owned()
                });
                used
            }
            Err(e) => {
                self.messages.push(e.to_string());
                false
            }
        }
    }

    /// "Load scene (TOML)" from a file (desktop): reads `path` and loads its text; an
    /// unreadable file leaves `path: <reason>` in the status line.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn load_scene_file(&mut self, path: &str) -> bool {
        match std::fs::read_to_string(path) {
            Ok(text) => self.load_scene_text(&text),
            Err(e) => {
                self.messages.push(format!("{path}: {e}"));
                false
            }
        }
    }

    fn load_scene_menu(&mut self, ui: &mut egui::Ui) {
        let lang = self.settings.lang;
        #[cfg(not(target_arch = "wasm32"))]
        ui.horizontal(|ui| {
            ui.label(lang.tr("Файл:", "File:"));
            ui.text_edit_singleline(&mut self.load_path);
            if ui.button(lang.tr("Открыть", "Open")).clicked() {
                let path = self.load_path.clone();
                self.load_scene_file(&path);
            }
        });
        ui.label(lang.tr("или вставьте текст TOML:", "or paste TOML text:"));
        ui.add(
            egui::TextEdit::multiline(&mut self.load_text)
                .code_editor()
                .desired_rows(8)
                .desired_width(360.0),
        );
        if ui.button(lang.tr("Применить", "Apply")).clicked() {
            let text = self.load_text.clone();
            self.load_scene_text(&text);
        }
    }

    fn save_scene(&mut self) {
        let Some(scene) = self.lesson().scene() else {
            self.messages
                .push("this lesson has no scene to save".into());
            return;
        };
        match scene.and_then(|s| crate::core_api::scene_to_toml(&s)) {
            Ok(text) => {
                #[cfg(not(target_arch = "wasm32"))]
                {
                    let path = PathBuf::from(&self.settings.export_dir)
                        .join(format!("{}.toml", self.lesson().id()));
                    match std::fs::write(&path, &text) {
                        Ok(()) => self.messages.push(format!("saved {}", path.display())),
                        Err(e) => self.messages.push(format!("{}: {e}", path.display())),
                    }
                }
                self.scene_text = Some(text);
            }
            Err(e) => self.messages.push(format!("save scene: {e}")),
        }
    }

    fn request_screenshot(&mut self, ctx: &egui::Context, path: PathBuf) {
        let done = Arc::clone(&self.shot_done);
        let ctx2 = ctx.clone();
        ctx.request_screenshot(move |image| {
            let msg = save_png(&image, &path);
            if let Ok(mut slot) = done.lock() {
                *slot = Some(msg);
            }
            ctx2.request_repaint();
        });
    }

    fn export_png(&mut self, ctx: &egui::Context) {
        let name = format!("steradian-{}-{}.png", self.lesson().id(), self.frames);
        let path = PathBuf::from(&self.settings.export_dir).join(name);
        self.request_screenshot(ctx, path);
    }

    fn keys(&mut self, ctx: &egui::Context) {
        let typing = ctx.memory(|m| m.focused().is_some());
        let (next, prev, f11, esc) = ctx.input(|i| {
            (
                i.key_pressed(egui::Key::PageDown)
                    || (!typing && i.key_pressed(egui::Key::ArrowRight)),
                i.key_pressed(egui::Key::PageUp)
                    || (!typing && i.key_pressed(egui::Key::ArrowLeft)),
                i.key_pressed(egui::Key::F11),
                i.key_pressed(egui::Key::Escape),
            )
        });
        if next {
            self.next();
        }
        if prev {
            self.prev();
        }
        let fullscreen = ctx.input(|i| i.viewport().fullscreen.unwrap_or(false));
        if f11 {
            ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(!fullscreen));
        }
        if esc && fullscreen {
            ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(false));
        }
    }

    fn top_bar(&mut self, ui: &mut egui::Ui) {
        let lang = self.settings.lang;
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button(lang.tr("Файл", "File"), |ui| {
                ui.menu_button(lang.tr("Пресеты", "Presets"), |ui| {
                    if crate::presets::PRESETS.is_empty() {
                        ui.label(lang.tr(
                            "нет файлов assets/scenes/*.toml",
                            "no assets/scenes/*.toml files",
                        ));
                    }
                    for (name, text) in crate::presets::PRESETS {
                        if ui.button(*name).clicked() {
                            self.load_preset(name, text);
                        }
                    }
                });
                ui.menu_button(
                    lang.tr("Загрузить сцену (TOML)", "Load scene (TOML)"),
                    |ui| {
                        self.load_scene_menu(ui);
                    },
                );
                if ui
                    .button(lang.tr("Сохранить сцену (TOML)", "Save scene (TOML)"))
                    .clicked()
                {
                    self.save_scene();
                }
                if ui
                    .button(lang.tr("Снимок окна (PNG)", "Window screenshot (PNG)"))
                    .clicked()
                {
                    self.export_png(ui.ctx());
                }
                ui.horizontal(|ui| {
                    ui.label(lang.tr("Папка:", "Folder:"));
                    ui.text_edit_singleline(&mut self.settings.export_dir);
                });
            });
            ui.separator();
            for l in [Lang::Ru, Lang::En] {
                ui.selectable_value(&mut self.settings.lang, l, l.name());
            }
            ui.separator();
            let mut zoom = ui.ctx().zoom_factor();
            if ui
                .add(
                    egui::Slider::new(&mut zoom, 0.5..=3.0)
                        .step_by(0.05)
                        .fixed_decimals(2)
                        .text(lang.tr("Масштаб", "Scale")),
                )
                .changed()
            {
                ui.ctx().set_zoom_factor(zoom);
            }
            let fullscreen = ui.input(|i| i.viewport().fullscreen.unwrap_or(false));
            if ui
                .button(if fullscreen {
                    lang.tr("Окно (Esc)", "Window (Esc)")
                } else {
                    lang.tr("Полный экран (F11)", "Fullscreen (F11)")
                })
                .clicked()
            {
                ui.ctx()
                    .send_viewport_cmd(egui::ViewportCommand::Fullscreen(!fullscreen));
            }
        });
    }

    fn lesson_list(&mut self, ui: &mut egui::Ui) {
        let lang = self.settings.lang;
        ui.heading(lang.tr("Уроки", "Lessons"));
        let mut open = None;
        for (i, l) in self.lessons.iter().enumerate() {
            if ui
                .selectable_label(i == self.current, format!("{}. {}", i + 1, l.title(lang)))
                .clicked()
            {
                open = Some(l.id());
            }
        }
        if let Some(id) = open {
            self.open(id);
        }
        ui.separator();
        ui.label(lang.tr("Шаги (PageDown / PageUp)", "Steps (PageDown / PageUp)"));
        let step = self.step();
        let mut set = None;
        for (k, name) in self.lesson().steps(lang).into_iter().enumerate() {
            if ui
                .selectable_label(k == step, format!("{}. {name}", k + 1))
                .clicked()
            {
                set = Some(k);
            }
        }
        if let Some(k) = set {
            self.set_step(k);
        }
    }

    fn status(&mut self, ui: &mut egui::Ui) {
        if let Some(msg) = self.shot_done.lock().ok().and_then(|mut s| s.take()) {
            self.messages.push(msg);
        }
        ui.horizontal(|ui| {
            if let Some(m) = self.messages.last() {
                ui.label(m);
            }
            if self.messages.len() > 1 && ui.small_button("×").clicked() {
                self.messages.clear();
            }
        });
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn save_png(image: &egui::ColorImage, path: &std::path::Path) -> String {
    let [w, h] = image.size;
    let bytes: Vec<u8> = image
        .pixels
        .iter()
        .flat_map(egui::Color32::to_array)
        .collect();
    match image::RgbaImage::from_raw(w as u32, h as u32, bytes) {
        Some(img) => match img.save(path) {
            Ok(()) => format!("saved {}", path.display()),
            Err(e) => format!("{}: {e}", path.display()),
        },
        None => "screenshot: bad image size".into(),
    }
}

#[cfg(target_arch = "wasm32")]
fn save_png(_image: &egui::ColorImage, path: &std::path::Path) -> String {
    format!(
        "{}: saving files is not available in the browser",
        path.display()
    )
}

impl eframe::App for SteradianApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let t0 = web_time::Instant::now();
        let ctx = ui.ctx().clone();
        if !self.zoom_applied {
            ctx.set_zoom_factor(self.settings.zoom);
            self.zoom_applied = true;
        }
        self.keys(&ctx);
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
        };

        egui::Panel::top("top_bar").show(ui, |ui| self.top_bar(ui));
        egui::Panel::bottom("status").show(ui, |ui| self.status(ui));
        egui::Panel::left("lessons")
            .resizable(true)
            .default_size(220.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.lesson_list(ui));
            });
        egui::Panel::right("readouts")
            .resizable(true)
            .default_size(330.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    let lesson = self.lessons[self.current].as_mut();
                    lessons::header(ui, lesson, lang);
                    lesson.controls(ui, cx);
                    if let Some(text) = &self.scene_text {
                        ui.separator();
                        ui.label(egui::RichText::new(text).monospace().small());
                    }
                });
            });
        egui::CentralPanel::default().show(ui, |ui| {
            self.lessons[self.current].view(ui, cx);
        });

        self.settings.zoom = ctx.zoom_factor();
        self.frames += 1;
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
                    } else if self.shot_done.lock().ok().is_some_and(|s| s.is_some()) {
                        // A scripted capture ends here; a window close can stall under
                        // Xvfb, so the desktop build exits at once (nothing to save with --fresh).
                        #[cfg(not(target_arch = "wasm32"))]
                        std::process::exit(0);
                        #[cfg(target_arch = "wasm32")]
                        ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                    }
                } else {
                    ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                }
            }
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        eframe::set_value(storage, SETTINGS_KEY, &self.settings);
        for l in &self.lessons {
            l.save(storage);
        }
    }

    fn on_exit(&mut self) {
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
        let mut v: Vec<f64> = v.iter().skip(10).copied().collect();
        if v.is_empty() {
            continue;
        }
        v.sort_by(f64::total_cmp);
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let pick = |q: f64| v[((v.len() - 1) as f64 * q) as usize] * 1e3;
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
