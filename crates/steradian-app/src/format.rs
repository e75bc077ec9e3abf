//! Text of the readouts. Every number comes from the core; this only formats it, and
//! shows the core's error message where a call fails (never a panic).

use eframe::egui;

/// Formats a value with 6 significant digits: fixed in [1e-3, 1e5), else scientific
/// written as mathematics, `6.74000·10⁻⁴`.
#[must_use]
pub fn number(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || (1e-3..1e5).contains(&a) || !v.is_finite() {
        return format!("{v:.6}");
    }
    let s = format!("{v:.5e}");
    match s.split_once('e').map(|(m, e)| (m, e.parse::<i64>())) {
        Some((m, Ok(e))) => format!("{m}·10{}", crate::lessons::common::superscript(e)),
        _ => s,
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

/// `text` with the spaces that must not break a line made non-breaking (U+00A0): those
/// inside parentheses ("(z = 0.7)" stays one piece) and the one before a trailing
/// `unit` ("0.25 W/m²"). The words of a name and the spaces around its "=" still break.
#[must_use]
pub fn keep_together(text: &str, unit: &str) -> String {
    let mut depth = 0usize;
    let mut out: String = text
        .chars()
        .map(|c| match c {
            '(' => {
                depth += 1;
                c
            }
            ')' => {
                depth = depth.saturating_sub(1);
                c
            }
            ' ' if depth > 0 => '\u{a0}',
            _ => c,
        })
        .collect();
    if !unit.is_empty()
        && let Some(head) = out.strip_suffix(&format!(" {unit}"))
    {
        out = format!("{head}\u{a0}{unit}");
    }
    out
}

/// Shows one readout line (monospace, red when the core returned an error), wrapped at
/// the panel's edge (at spaces outside parentheses, [`keep_together`]: the line never
/// runs past it and no bracketed expression is cut), with the unit in the
/// interface language ([`crate::i18n::Lang::unit`]). The line is also logged for the
/// presentation view's readout strip ([`readout_log`]).
pub fn readout(ui: &mut egui::Ui, name: &str, value: &steradian::Result<f64>, unit: &str) {
    let unit = language(ui.ctx()).unit(unit);
    let text = readout_text(name, value, unit);
    let error = value.is_err();
    log_readout(
        ui.ctx(),
        ReadoutLine {
            text: text.clone(),
            error,
        },
    );
    let t = egui::RichText::new(keep_together(&text, unit)).monospace();
    let t = if error {
        t.color(ui.visuals().error_fg_color)
    } else {
        t
    };
    ui.add(egui::Label::new(t).wrap());
}

fn lang_id() -> egui::Id {
    egui::Id::unique("steradian_language")
}

/// Sets the interface language the readouts write their units in (the app, each frame).
pub fn set_language(ctx: &egui::Context, lang: crate::i18n::Lang) {
    ctx.data_mut(|d| d.insert_temp(lang_id(), lang));
}

/// The interface language [`set_language`] set (Russian before it is set).
#[must_use]
pub fn language(ctx: &egui::Context) -> crate::i18n::Lang {
    ctx.data(|d| d.get_temp(lang_id())).unwrap_or_default()
}

fn line_id() -> egui::Id {
    egui::Id::unique("steradian_line_width")
}

/// Sets the width multiplier of figure lines ([`crate::lessons::Cx::line`]) for the plots
/// drawn this frame (the app, each frame).
pub fn set_line_width(ctx: &egui::Context, factor: f32) {
    ctx.data_mut(|d| d.insert_temp(line_id(), factor));
}

/// The width multiplier [`set_line_width`] set (1 before it is set).
#[must_use]
pub fn line_width(ctx: &egui::Context) -> f32 {
    ctx.data(|d| d.get_temp(line_id())).unwrap_or(1.0)
}

/// One readout line as a lesson showed it this frame.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ReadoutLine {
    /// `name = value unit` or `name: error`.
    pub text: String,
    /// Whether the core returned an error.
    pub error: bool,
}

#[derive(Debug, Clone, Default)]
struct ReadoutLog(Vec<ReadoutLine>);

fn log_id() -> egui::Id {
    egui::Id::unique("steradian_readout_log")
}

/// Starts this frame's readout log (the app calls it before the lesson draws).
pub fn start_readout_log(ctx: &egui::Context) {
    ctx.data_mut(|d| d.insert_temp(log_id(), ReadoutLog::default()));
}

fn log_readout(ctx: &egui::Context, line: ReadoutLine) {
    ctx.data_mut(|d| {
        d.get_temp_mut_or_default::<ReadoutLog>(log_id())
            .0
            .push(line);
    });
}

/// The readout lines shown so far this frame, in order.
#[must_use]
pub fn readout_log(ctx: &egui::Context) -> Vec<ReadoutLine> {
    ctx.data(|d| d.get_temp::<ReadoutLog>(log_id()))
        .map(|l| l.0)
        .unwrap_or_default()
}

/// Shows a formula as text, in a frame ([`fitted_formula`] at the normal size).
pub fn formula(ui: &mut egui::Ui, text: &str) {
    fitted_formula(ui, text, 1.0);
}

/// Shows a formula laid out as one unit, `scale` × the monospace size: scaled down to fit
/// the width (to half the size at most), and past that broken only after a `;` or before
/// an `=` at the top level of the text — never inside an expression. Written with the
/// markup of [`formula_job`] (`N^(−1/2)`, `θ_i`).
pub fn fitted_formula(ui: &mut egui::Ui, text: &str, scale: f32) {
    egui::Frame::group(ui.style()).show(ui, |ui| {
        let base = egui::TextStyle::Monospace.resolve(ui.style());
        let colour = ui.visuals().strong_text_color();
        let wanted = base.size * scale;
        let room = ui.available_width().max(1.0);
        let width = |t: &str, size: f32| {
            ui.ctx()
                .fonts_mut(|f| f.layout_job(formula_job(t, size, colour)).size().x)
        };
        let full = width(text, wanted);
        let size = if full <= room {
            wanted
        } else {
            (wanted * room / full).max(0.5 * wanted)
        };
        let lines = if width(text, size) <= room {
            vec![text.to_owned()]
        } else {
            formula_lines(text)
        };
        for line in lines {
            ui.add(egui::Label::new(formula_job(&line, size, colour)).extend());
        }
    });
}

/// A formula as a text layout: `^(…)` or `^x` sets what follows as a superscript, `_(…)` or
/// `_x` as a subscript (a smaller font, raised or lowered); everything else as written,
/// monospace at `size`.
#[must_use]
pub fn formula_job(text: &str, size: f32, colour: egui::Color32) -> egui::text::LayoutJob {
    let mut job = egui::text::LayoutJob::default();
    let plain = egui::TextFormat::simple(egui::FontId::monospace(size), colour);
    let script = |raised: bool| egui::TextFormat {
        font_id: egui::FontId::monospace(0.7 * size),
        color: colour,
        valign: if raised {
            egui::Align::TOP
        } else {
            egui::Align::BOTTOM
        },
        ..Default::default()
    };
    let chars: Vec<char> = text.chars().collect();
    let mut run = String::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if (c == '^' || c == '_') && i + 1 < chars.len() && chars[i + 1] != ' ' {
            if !run.is_empty() {
                job.append(&std::mem::take(&mut run), 0.0, plain.clone());
            }
            let (piece, next) = if chars[i + 1] == '(' {
                let close = chars[i + 2..]
                    .iter()
                    .position(|&x| x == ')')
                    .map_or(chars.len(), |k| i + 2 + k);
                (chars[i + 2..close].iter().collect::<String>(), close + 1)
            } else {
                (chars[i + 1].to_string(), i + 2)
            };
            job.append(&piece, 0.0, script(c == '^'));
            i = next;
            continue;
        }
        run.push(c);
        i += 1;
    }
    if !run.is_empty() {
        job.append(&run, 0.0, plain);
    }
    job
}

/// A formula's text split where a line may break: after each `;` and before each ` = `
/// (keeping the `=` with what follows), outside brackets. Pieces are trimmed.
#[must_use]
pub fn formula_lines(text: &str) -> Vec<String> {
    let mut lines = Vec::new();
    let mut depth = 0i32;
    let mut cur = String::new();
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            _ => {}
        }
        if depth == 0 && c == ' ' && chars.peek() == Some(&'=') && !cur.trim().is_empty() {
            lines.push(cur.trim().to_owned());
            cur = String::new();
            continue;
        }
        cur.push(c);
        if depth == 0 && c == ';' {
            lines.push(cur.trim().to_owned());
            cur = String::new();
        }
    }
    if !cur.trim().is_empty() {
        lines.push(cur.trim().to_owned());
    }
    lines
}

/// One field of a core result, keeping the core's error.
///
/// # Errors
/// The core's error, cloned.
pub fn field<T>(r: &steradian::Result<T>, f: impl Fn(&T) -> f64) -> steradian::Result<f64> {
    r.as_ref().map(f).map_err(Clone::clone)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_fixed_in_the_middle_and_scientific_with_superscripts_outside() {
        assert_eq!(number(0.724_039_1), "0.724039");
        assert_eq!(number(6.74e-4), "6.74000·10⁻⁴");
        assert_eq!(number(-1.5e7), "-1.50000·10⁷");
        assert_eq!(number(0.0), "0.000000");
    }

    #[test]
    fn a_readout_keeps_its_brackets_and_its_unit_in_one_piece() {
        let nb = '\u{a0}';
        let t = keep_together("Lambert, unclipped (z = 0.700000) = 0.248677 W/m²", "W/m²");
        assert_eq!(
            t,
            format!("Lambert, unclipped (z{nb}={nb}0.700000) = 0.248677{nb}W/m²"),
            "only the bracket's spaces and the unit's"
        );
        assert_eq!(
            keep_together("ω = 0.5 sr", ""),
            "ω = 0.5 sr",
            "no unit given"
        );
        assert_eq!(
            keep_together("a (b (c d) e) f", ""),
            format!("a (b{nb}(c{nb}d){nb}e) f")
        );
        assert_eq!(
            keep_together("x) y (z", ""),
            format!("x) y (z"),
            "unbalanced"
        );
    }

    #[test]
    fn a_formula_breaks_only_after_semicolons_and_before_equals_signs() {
        assert_eq!(
            formula_lines("w = sinθ dφ; h = dθ"),
            ["w", "= sinθ dφ;", "h", "= dθ"],
        );
        assert_eq!(
            formula_lines("E = ∫ L (n·ω = c) dω"),
            ["E", "= ∫ L (n·ω = c) dω"],
            "no break inside brackets"
        );
        assert_eq!(formula_lines("θ = s/r"), ["θ", "= s/r"]);
        assert_eq!(formula_lines("RMSE ∝ N^(−1/2)"), ["RMSE ∝ N^(−1/2)"]);
    }

    #[test]
    fn formula_markup_sets_scripts_apart() {
        let job = formula_job("N^(−1/2) + θ_i", 10.0, egui::Color32::WHITE);
        let pieces: Vec<&str> = job
            .sections
            .iter()
            .map(|s| &job.text[s.byte_range.start.0..s.byte_range.end.0])
            .collect();
        assert_eq!(pieces, ["N", "−1/2", " + θ", "i"]);
        assert_eq!(
            job.sections[1].format.valign,
            egui::Align::TOP,
            "superscript raised"
        );
        assert_eq!(
            job.sections[3].format.valign,
            egui::Align::BOTTOM,
            "subscript lowered"
        );
        assert!(job.sections[1].format.font_id.size < 10.0, "smaller");
        let plain = formula_job("E = π L", 10.0, egui::Color32::WHITE);
        assert_eq!(plain.sections.len(), 1, "no markup, one section");
    }
}
