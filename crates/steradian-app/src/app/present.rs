//! The presentation view (key `P`): the lesson list and the side panel fold away; the
//! figure takes the width, with the lesson's title, the current step and the formula
//! large above it and the lesson's readouts large in a narrow strip on the right. The
//! side panel unfolds on demand (`C`, or the strip's button). Also "reset this lesson".

use eframe::egui;

use super::SteradianApp;
use crate::format::{ReadoutLine, fitted_formula, readout_log};
use crate::lessons::{self, Cx};

/// Width of the readout strip in the presentation view (points, before the UI scale).
const STRIP_WIDTH: f32 = 300.0;

impl SteradianApp {
    /// Toggles the presentation view (key `P`, the top bar's button).
    pub fn toggle_presentation(&mut self) {
        self.settings.presentation = !self.settings.presentation;
        self.show_controls = false;
    }

    /// Restores the open lesson's defaults and step 1 (the Lesson menu, key `R`); its
    /// saved state is replaced at the next save.
    pub fn reset_lesson(&mut self) {
        let id = self.lesson().id();
        if let Some(fresh) = lessons::registry().into_iter().find(|l| l.id() == id) {
            self.lessons[self.current] = fresh;
        }
        self.go_to_step(0);
        let lang = self.settings.lang;
        self.messages.push(format!(
            "{}: {}",
            self.lesson().title(lang),
            lang.tr("урок сброшен к началу", "lesson reset to its start")
        ));
    }

    /// Title, step and formula above the figure, large, in the presentation view.
    pub(super) fn slide_header(&self, ui: &mut egui::Ui, cx: Cx) {
        let info = self.lesson().info();
        let steps = info.steps;
        let step = steps.get(cx.step).map_or("", |s| s.get(cx.lang));
        ui.horizontal_wrapped(|ui| {
            ui.label(
                egui::RichText::new(info.title.get(cx.lang))
                    .heading()
                    .strong(),
            );
            ui.label(
                egui::RichText::new(format!("{}/{} · {step}", cx.step + 1, steps.len().max(1)))
                    .heading(),
            );
        });
        fitted_formula(ui, info.formula, 1.6);
        ui.separator();
    }

    /// The readout strip of the presentation view: the lesson's readouts, large; the
    /// lesson's controls are run off-stage (invisible, not interactive) so that its
    /// numbers stay current while its panel is folded.
    pub(super) fn readout_strip(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let ctx = ui.ctx().clone();
        egui::Area::new(egui::Id::unique("controls_off_stage"))
            .fixed_pos(egui::pos2(-100_000.0, -100_000.0))
            .show(&ctx, |ui| {
                ui.set_invisible();
                ui.set_max_width(STRIP_WIDTH);
                self.lessons[self.current].controls(ui, cx);
            });
        let lines = readout_log(&ctx);
        egui::Panel::right("readout_strip")
            .resizable(true)
            .default_size(STRIP_WIDTH)
            .show(ui, |ui| {
                if ui
                    .button(cx.lang.tr("⟨ панель управления (C)", "⟨ controls (C)"))
                    .clicked()
                {
                    self.show_controls = true;
                }
                // The control that starts the lesson's run stays on screen with the panel
                // folded (the lesson's own row is off stage).
                let lesson = &mut self.lessons[self.current];
                if lesson.run_from_step().is_some_and(|s| cx.step >= s)
                    && ui
                        .button(cx.lang.tr("▶ пуск", "▶ run"))
                        .on_hover_text(
                            cx.lang
                                .tr("запустить расчёт урока", "start the lesson's run"),
                        )
                        .clicked()
                {
                    lesson.start_run(&ctx);
                }
                ui.separator();
                egui::ScrollArea::vertical()
                    .scroll_bar_visibility(super::VISIBLE_BARS)
                    .show(ui, |ui| {
                        for ReadoutLine { text, error } in &lines {
                            let t = egui::RichText::new(text)
                                .monospace()
                                .size(1.35 * egui::TextStyle::Monospace.resolve(ui.style()).size);
                            let t = if *error {
                                t.color(ui.visuals().error_fg_color)
                            } else {
                                t.strong()
                            };
                            ui.add(egui::Label::new(t).wrap());
                        }
                    });
            });
    }

    /// The frame's panels: top bar, status line, the lesson list and the controls (the
    /// normal view), or the figure with a readout strip (the presentation view), and the
    /// lesson's figure in the centre.
    pub(super) fn panels(&mut self, ui: &mut egui::Ui, cx: Cx) {
        let lang = cx.lang;
        egui::Panel::top("top_bar").show(ui, |ui| self.top_bar(ui));
        egui::Panel::bottom("status").show(ui, |ui| self.status(ui));
        let presenting = self.settings.presentation;
        if !presenting {
            egui::Panel::left("lessons")
                .resizable(true)
                .default_size(220.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical()
                        .scroll_bar_visibility(super::VISIBLE_BARS)
                        .show(ui, |ui| self.lesson_list(ui));
                });
        }
        if presenting && !self.show_controls {
            self.readout_strip(ui, cx);
        } else {
            egui::Panel::right("readouts")
                .resizable(true)
                .default_size(330.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical()
                        .scroll_bar_visibility(super::VISIBLE_BARS)
                        .show(ui, |ui| {
                            if presenting
                                && ui
                                    .button(
                                        lang.tr("⟩ свернуть панель (C)", "⟩ fold the panel (C)"),
                                    )
                                    .clicked()
                            {
                                self.show_controls = false;
                            }
                            let lesson = self.lessons[self.current].as_mut();
                            lessons::header(ui, lesson.info(), lang);
                            lesson.controls(ui, cx);
                            if let Some(text) = &self.scene_text {
                                ui.separator();
                                ui.label(egui::RichText::new(text).monospace().small());
                            }
                        });
                });
        }
        egui::CentralPanel::default().show(ui, |ui| {
            if presenting {
                self.slide_header(ui, cx);
            }
            self.lessons[self.current].view(ui, cx);
        });
    }
}
