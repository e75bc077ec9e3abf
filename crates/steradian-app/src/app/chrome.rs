//! The app's panels around the lesson: the top bar (File menu, language, UI scale,
//! theme, presentation view, fullscreen), the lesson list with the open lesson's steps,
//! the status line, and the lecture-mode keys: PageDown / PageUp (and → / ←) step, `P`
//! the presentation view, `C` its side panel, `R` resets the lesson, F11 fullscreen,
//! Esc leaves it. Letter keys, arrows and Esc act only while no text field has focus.

use eframe::egui;

use super::SteradianApp;
use crate::i18n::Lang;

impl SteradianApp {
    pub(super) fn keys(&mut self, ctx: &egui::Context) {
        let typing = ctx.memory(|m| m.focused().is_some());
        let (next, prev, f11, esc) = ctx.input(|i| {
            (
                i.key_pressed(egui::Key::PageDown)
                    || (!typing && i.key_pressed(egui::Key::ArrowRight)),
                i.key_pressed(egui::Key::PageUp)
                    || (!typing && i.key_pressed(egui::Key::ArrowLeft)),
                i.key_pressed(egui::Key::F11),
                !typing && i.key_pressed(egui::Key::Escape),
            )
        });
        let plain = |key| !typing && ctx.input(|i| i.modifiers.is_none() && i.key_pressed(key));
        if plain(egui::Key::P) {
            self.toggle_presentation();
        }
        if plain(egui::Key::C) && self.settings.presentation {
            self.show_controls = !self.show_controls;
        }
        if plain(egui::Key::R) {
            self.reset_lesson();
        }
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

    pub(super) fn top_bar(&mut self, ui: &mut egui::Ui) {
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
                #[cfg(not(target_arch = "wasm32"))]
                if ui
                    .button(lang.tr("Графики урока (SVG)", "Charts of the lesson (SVG)"))
                    .clicked()
                {
                    let light = !ui.visuals().dark_mode;
                    self.export_svg(light);
                }
                ui.horizontal(|ui| {
                    let l = ui.label(lang.tr("Папка:", "Folder:"));
                    ui.text_edit_singleline(&mut self.settings.export_dir)
                        .labelled_by(l.id);
                });
            });
            ui.menu_button(lang.tr("Урок", "Lesson"), |ui| {
                if ui
                    .button(lang.tr("Сбросить урок (R)", "Reset this lesson (R)"))
                    .clicked()
                {
                    self.reset_lesson();
                }
            });
            // Theme and line width in a menu: at a hall's UI scale the bar has no room.
            ui.menu_button(lang.tr("Вид", "View"), |ui| {
                ui.label(lang.tr("Тема:", "Theme:"));
                for t in crate::theme::Theme::ALL {
                    ui.selectable_value(&mut self.settings.theme, t, t.name(lang));
                }
                ui.separator();
                ui.add(
                    egui::Slider::new(&mut self.settings.line_width, 1.0..=4.0)
                        .step_by(0.25)
                        .fixed_decimals(2)
                        .text(lang.tr("толщина линий", "line width")),
                );
            });
            ui.separator();
            if ui
                .selectable_label(
                    self.settings.presentation,
                    lang.tr("Показ (P)", "Presentation (P)"),
                )
                .clicked()
            {
                self.toggle_presentation();
            }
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

    pub(super) fn lesson_list(&mut self, ui: &mut egui::Ui) {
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
            self.go_to_step(k);
        }
    }

    pub(super) fn status(&mut self, ui: &mut egui::Ui) {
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
