//! Text of the readouts. Every number comes from the core; this only formats it, and
//! shows the core's error message where a call fails (never a panic).

use eframe::egui;

/// Formats a value with 6 significant digits (scientific notation outside [1e-3, 1e5)).
#[must_use]
pub fn number(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || (1e-3..1e5).contains(&a) {
        format!("{v:.6}")
    } else {
        format!("{v:.5e}")
    }
}

/// The text of a readout line: `name = value unit`, or `name: error` when the core
/// returned an error.
#[must_use]
pub fn readout_text(name: &str, value: &steradian::Result<f64>, unit: &str) -> String {
    match value {
        Ok(v) if unit.is_empty() => format!("{name} = {}", number(*v)),
        Ok(v) => format!("{name} = {} {unit}", number(*v)),
        Err(e) => format!("{name}: {e}"),
    }
}

/// Shows one readout line (monospace, red when the core returned an error).
pub fn readout(ui: &mut egui::Ui, name: &str, value: &steradian::Result<f64>, unit: &str) {
    let text = egui::RichText::new(readout_text(name, value, unit)).monospace();
    let text = if value.is_err() {
        text.color(ui.visuals().error_fg_color)
    } else {
        text
    };
    ui.label(text);
}

/// Shows a formula as text, in a frame.
pub fn formula(ui: &mut egui::Ui, text: &str) {
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.label(egui::RichText::new(text).monospace().strong());
    });
}

/// One field of a core result, keeping the core's error.
///
/// # Errors
/// The core's error, cloned.
pub fn field<T>(r: &steradian::Result<T>, f: impl Fn(&T) -> f64) -> steradian::Result<f64> {
    r.as_ref().map(f).map_err(Clone::clone)
}
