//! UI robustness: every slider and number field of every lesson, at every step, is driven
//! to both ends of its range and to random values inside it; the app must not panic and
//! no label or value on screen may read NaN or inf. Saved state that is empty, corrupt or
//! from an older version loads as defaults with a message.

mod common;

use eframe::egui;
use eframe::egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use steradian_app::lessons;
use steradian_app::{Options, SteradianApp};

fn harness(test: &str, lesson: &str) -> Option<Harness<'static, SteradianApp>> {
    let rs = common::render_state(test)?;
    let options = Options {
        lesson: Some(lesson.to_owned()),
        fresh: true,
        ..Options::default()
    };
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 800.0))
        .with_max_steps(64)
        .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(rs))
        .build_eframe(move |cc| SteradianApp::new(cc, options));
    h.run_steps(2);
    Some(h)
}

/// Every label and value text on screen that reads as a non-finite number.
fn non_finite_texts(h: &Harness<'_, SteradianApp>) -> Vec<String> {
    let mut bad = Vec::new();
    for node in h.root().children_recursive() {
        let n = node.accesskit_node();
        for text in [n.label(), n.value()].into_iter().flatten() {
            let words = text.split(|c: char| !c.is_alphanumeric());
            if text.contains("NaN") || words.clone().any(|w| w == "inf" || w == "Inf") {
                bad.push(text.clone());
            }
        }
        if let Some(v) = n.numeric_value()
            && !v.is_finite()
        {
            bad.push(format!("{:?} = {v}", n.label()));
        }
    }
    bad
}

/// The numeric controls on screen: (role, label, min, max).
fn controls(h: &Harness<'_, SteradianApp>) -> Vec<(Role, String, f64, f64)> {
    let mut v = Vec::new();
    for node in h.root().children_recursive() {
        let n = node.accesskit_node();
        let role = n.role();
        if !matches!(role, Role::Slider | Role::SpinButton) {
            continue;
        }
        let min = n.min_numeric_value().unwrap_or(-1e6);
        let max = n.max_numeric_value().unwrap_or(1e6);
        v.push((role, n.label().unwrap_or_default(), min, max));
    }
    v
}

/// A small deterministic generator of values in [0, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn every_control_of_every_lesson_swept_to_its_ends_and_random_values() {
    let ids: Vec<&str> = lessons::registry().iter().map(|l| l.id()).collect();
    let mut rng = Lcg(0x5eed);
    let mut touched = 0usize;
    let mut problems = Vec::new();
    for id in ids {
        let Some(mut h) = harness("every_control_swept", id) else {
            return;
        };
        let steps = h.state().lesson().steps(h.state().settings.lang).len();
        for step in 0..steps {
            h.state_mut().set_step(step);
            h.run_steps(2);
            let list = controls(&h);
            for (i, (role, label, min, max)) in list.iter().enumerate() {
                // Several controls can share a label (x, y of each vertex): take the k-th.
                let k = list[..i]
                    .iter()
                    .filter(|(r, l, _, _)| r == role && l == label)
                    .count();
                let span = max - min;
                let mut values = vec![*min, *max];
                for _ in 0..3 {
                    values.push(min + span * rng.next());
                }
                for value in values {
                    // Found afresh: the tree is rebuilt every frame.
                    let nodes: Vec<_> = h
                        .query_all_by_role(*role)
                        .filter(|n| n.accesskit_node().label().unwrap_or_default() == *label)
                        .collect();
                    let Some(node) = nodes.get(k) else {
                        break; // the control went away (e.g. a mode switch): nothing to set
                    };
                    node.set_value_accesskit(value);
                    h.run_steps(2);
                    touched += 1;
                    for text in non_finite_texts(&h) {
                        problems.push(format!(
                            "{id} step {step} control #{i} {label:?} = {value}: shows {text:?}"
                        ));
                    }
                }
            }
        }
    }
    eprintln!("the sweep set {touched} values");
    assert!(
        touched > 100,
        "the sweep set {touched} values (too few controls found?)"
    );
    assert!(problems.is_empty(), "non-finite readouts: {problems:#?}");
}

use common::MemStorage;

#[test]
fn empty_and_older_saved_state_load_as_defaults_with_a_message() {
    let defaults = steradian_app::app::Settings::default();
    // Readable fields are kept (read field by field), the rest keep their defaults.
    let english_at = |zoom: f32| steradian_app::app::Settings {
        lang: steradian_app::i18n::Lang::En,
        zoom,
        ..defaults.clone()
    };
    let cases = [
        ("empty", String::new(), defaults.clone()),
        ("only spaces", "   \n".to_owned(), defaults.clone()),
        // An older layout: the open lesson as an index, the steps as a list.
        (
            "older version",
            "(lang: En, zoom: 1.5, lesson: 3, steps: [1, 2])".to_owned(),
            english_at(1.5),
        ),
        // Cut inside the scale: the language before it is kept.
        (
            "truncated",
            "(lang: En, zoom: 1.".to_owned(),
            english_at(1.0),
        ),
        ("wrong type", "[1, 2, 3]".to_owned(), defaults.clone()),
    ];
    for (what, text, expected) in cases {
        let mut h = Harness::builder().build_eframe(|cc| SteradianApp::new(cc, Options::default()));
        let mut storage = MemStorage::default();
        storage.0.insert("settings".to_owned(), text.clone());
        for id in lessons::registry().iter().map(|l| l.id()) {
            storage.0.insert(format!("lesson/{id}"), text.clone());
        }
        h.state_mut().messages.clear();
        h.state_mut().load_from(&storage);
        assert_eq!(
            h.state().settings,
            expected,
            "{what}: settings are the readable fields over the defaults"
        );
        let msgs = h.state().messages.join("\n");
        assert!(
            msgs.contains("settings: saved state"),
            "{what}: a message names the settings: {msgs}"
        );
        h.run_steps(2);
        assert!(
            non_finite_texts(&h).is_empty(),
            "{what}: the app shows finite numbers after loading"
        );
    }
}
