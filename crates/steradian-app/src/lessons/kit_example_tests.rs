//! The lesson-kit example of ARCHITECTURE.md, compiled: `doubling_example.rs` is the
//! document's code block word for word (checked here), built as a lesson and drawn, and
//! its readouts are the core's small-patch numbers.

use eframe::egui;

use super::doubling_example::Doubling;
use super::{Cx, Lesson};
use crate::format::{readout_log, readout_text, start_readout_log};
use crate::i18n::Lang;

#[test]
fn the_architecture_example_is_this_file() {
    let doc = include_str!("../../../../ARCHITECTURE.md");
    let block = doc
        .split("```rust\n")
        .nth(1)
        .and_then(|b| b.split("```").next())
        .expect("ARCHITECTURE.md has a rust block");
    assert_eq!(
        block,
        include_str!("doubling_example.rs"),
        "ARCHITECTURE.md's lesson example and src/lessons/doubling_example.rs differ"
    );
}

#[test]
fn the_example_lesson_draws_the_cores_readouts() {
    let ctx = egui::Context::default();
    crate::format::set_language(&ctx, Lang::En);
    let mut lesson = Doubling { distance: 2.0 };
    let cx = Cx {
        lang: Lang::En,
        step: 0,
        gpu: false,
        line: 1.0,
    };
    let mut lines = Vec::new();
    let mut out = ctx.run_ui(egui::RawInput::default(), |ui| {
        start_readout_log(ui.ctx());
        lesson.controls(ui, cx);
        lesson.view(ui, cx);
        lines = readout_log(ui.ctx());
    });
    // No renderer here: the font atlas upload is dropped on purpose.
    out.textures_delta.clear();
    assert_eq!(lesson.info().id, "doubling");
    let patch = steradian::patch::square_patch(0.1, 2.0, 0.0).expect("a small square");
    let texts: Vec<String> = lines.iter().map(|l| l.text.clone()).collect();
    for (name, v) in [("ω", patch.exact), ("s²/d²", patch.approx)] {
        let want = readout_text(name, &Ok(v), "sr");
        assert!(texts.contains(&want), "{want:?} in {texts:?}");
    }
}
