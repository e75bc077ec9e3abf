//! The File menu's work: presets and scenes loaded into the lessons (from a preset, a
//! file or pasted TOML), the open lesson's scene saved as TOML, and PNG screenshots.

use std::path::PathBuf;
use std::sync::Arc;

use eframe::egui;

use super::SteradianApp;
use crate::lessons::common::save_png;

impl SteradianApp {
    /// Gives a parsed scene (a preset's `name`, or "" for a loaded one) to the open
    /// lesson, else to the first lesson that uses it (which is then opened); whether one did.
    pub(super) fn apply_to_lessons(&mut self, name: &str, scene: &steradian::scene::Scene) -> bool {
        if self.lesson_mut().apply_scene(name, scene) {
            return true;
        }
        if let Some(i) = self
            .lessons
            .iter_mut()
            .position(|l| l.apply_scene(name, scene))
        {
            let id = self.lessons[i].id();
            self.open(id);
            // A loaded scene is shown, not run: the lesson's run button starts it.
            self.entered = false;
            return true;
        }
        false
    }

    /// Loads a preset scene into the lessons that use it.
    pub fn load_preset(&mut self, name: &str, text: &str) {
        match crate::presets::parse(text) {
            Ok(scene) => {
                let used = self.apply_to_lessons(name, &scene);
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
        self.apply_loaded_scene(crate::presets::parse(text))
    }

    /// "Load scene (TOML)" from a file (desktop): reads `path` through the core's
    /// [`steradian::scene::Scene::from_path`], with its checks (a regular file of at most
    /// [`steradian::scene::MAX_SCENE_BYTES`], UTF-8; a FIFO or `/dev/zero` is refused
    /// before it is opened, so the frame never blocks on it); a refused file leaves the
    /// core's one line `PATH: <reason>` in the status line and no lesson changes.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn load_scene_file(&mut self, path: &str) -> bool {
        self.apply_loaded_scene(steradian::scene::Scene::from_path(path))
    }

    fn apply_loaded_scene(&mut self, scene: steradian::Result<steradian::scene::Scene>) -> bool {
        let lang = self.settings.lang;
        match scene {
            Ok(scene) => {
                let used = self.apply_to_lessons("", &scene);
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

    pub(super) fn load_scene_menu(&mut self, ui: &mut egui::Ui) {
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

    pub(super) fn save_scene(&mut self) {
        let Some(scene) = self.lesson().scene() else {
            self.messages
                .push("this lesson has no scene to save".into());
            return;
        };
        match scene.map(|s| s.to_toml_string()) {
            Ok(text) => {
                #[cfg(not(target_arch = "wasm32"))]
                {
                    let name = format!("{}.toml", self.lesson().id());
                    match crate::exports::file_in(&self.settings.export_dir, &name) {
                        Ok(path) => match std::fs::write(&path, &text) {
                            Ok(()) => self.messages.push(format!("saved {}", path.display())),
                            Err(e) => self.messages.push(format!("{}: {e}", path.display())),
                        },
                        Err(e) => self.messages.push(e),
                    }
                }
                self.scene_text = Some(text);
            }
            Err(e) => self.messages.push(format!("save scene: {e}")),
        }
    }

    pub(super) fn request_screenshot(&mut self, ctx: &egui::Context, path: PathBuf) {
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

    /// Writes the open lesson's 2-D charts at its step as `<lesson id>.svg` in the export
    /// folder (desktop), on a light background when the light theme is on.
    #[cfg(not(target_arch = "wasm32"))]
    pub(super) fn export_svg(&mut self, light: bool) {
        let lang = self.settings.lang;
        let charts = self.lesson().charts(lang, self.step());
        if charts.is_empty() {
            self.messages.push(
                lang.tr("у этого шага нет графиков", "this step has no charts")
                    .into(),
            );
            return;
        }
        let svg = crate::svg::charts_svg(&charts, light);
        let name = format!("{}.svg", self.lesson().id());
        match crate::exports::file_in(&self.settings.export_dir, &name) {
            Ok(path) => match std::fs::write(&path, svg) {
                Ok(()) => self.messages.push(format!("saved {}", path.display())),
                Err(e) => self.messages.push(format!("{}: {e}", path.display())),
            },
            Err(e) => self.messages.push(e),
        }
    }

    pub(super) fn export_png(&mut self, ctx: &egui::Context) {
        let name = format!("steradian-{}-{}.png", self.lesson().id(), self.frames);
        match crate::exports::file_in(&self.settings.export_dir, &name) {
            Ok(path) => self.request_screenshot(ctx, path),
            Err(e) => self.messages.push(e),
        }
    }
}
