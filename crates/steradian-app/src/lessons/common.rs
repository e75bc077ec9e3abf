//! What lessons share besides the sampling run: plot axes (log-axis ticks written 10⁻³,
//! linear ticks, log₁₀ points), legends drawn outside their plots, percentiles of frame
//! times, and saving a PNG.

use eframe::egui::{self, Color32, Stroke};
use egui_plot::GridMark;

/// How a legend key draws its sample of the series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    /// A solid line.
    Line,
    /// A dashed line.
    Dashed,
    /// A dotted line.
    Dotted,
    /// A filled point.
    Point,
}

/// One entry of a legend drawn outside its plot ([`with_legend`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Key {
    /// The series' name.
    pub name: String,
    /// Its colour in the plot.
    pub color: Color32,
    /// How it is drawn.
    pub mark: Mark,
}

impl Key {
    /// A key for a series named `name` drawn in `color` as `mark`.
    #[must_use]
    pub fn new(name: impl Into<String>, color: Color32, mark: Mark) -> Self {
        Self {
            name: name.into(),
            color,
            mark,
        }
    }
}

/// Where a legend and its plot were drawn this frame (for the layout tests).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegendPlacement {
    /// The legend's rectangle.
    pub legend: egui::Rect,
    /// The plot's rectangle (axes included).
    pub plot: egui::Rect,
}

#[derive(Debug, Clone, Default)]
struct LegendLog(Vec<LegendPlacement>);

fn legend_log_id() -> egui::Id {
    egui::Id::unique("steradian_legend_log")
}

/// The legends drawn since the app's frame started (the app clears the log each frame).
#[must_use]
pub fn legend_log(ctx: &egui::Context) -> Vec<LegendPlacement> {
    ctx.data(|d| d.get_temp::<LegendLog>(legend_log_id()))
        .map(|l| l.0)
        .unwrap_or_default()
}

/// Clears the legend log (start of a frame).
pub fn clear_legend_log(ctx: &egui::Context) {
    ctx.data_mut(|d| d.insert_temp(legend_log_id(), LegendLog::default()));
}

/// Draws `keys` as a wrapping row above the plot that `plot` draws in the space left,
/// so that no legend covers a curve; the keys' text follows the UI scale. `plot` returns
/// the plot's rectangle.
pub fn with_legend(
    ui: &mut egui::Ui,
    keys: &[Key],
    plot: impl FnOnce(&mut egui::Ui) -> egui::Rect,
) -> egui::Rect {
    let legend = legend(ui, keys);
    let plot = plot(ui);
    note_legend(ui.ctx(), legend, plot);
    plot
}

/// Logs where a legend and a plot it belongs to were drawn ([`legend_log`]).
pub fn note_legend(ctx: &egui::Context, legend: egui::Rect, plot: egui::Rect) {
    ctx.data_mut(|d| {
        d.get_temp_mut_or_default::<LegendLog>(legend_log_id())
            .0
            .push(LegendPlacement { legend, plot });
    });
}

/// Draws a legend row: for each key a 22-point sample of its line (or a point) and its
/// name. Returns the row's rectangle.
pub fn legend(ui: &mut egui::Ui, keys: &[Key]) -> egui::Rect {
    ui.horizontal_wrapped(|ui| {
        for k in keys {
            let h = ui.text_style_height(&egui::TextStyle::Body);
            let (rect, _) = ui.allocate_exact_size(egui::vec2(22.0, h), egui::Sense::hover());
            let y = rect.center().y;
            let p = ui.painter();
            let stroke = Stroke::new(2.5, k.color);
            match k.mark {
                Mark::Line => {
                    p.line_segment(
                        [egui::pos2(rect.left(), y), egui::pos2(rect.right(), y)],
                        stroke,
                    );
                }
                Mark::Dashed | Mark::Dotted => {
                    let (on, off) = if k.mark == Mark::Dashed {
                        (5.0, 3.0)
                    } else {
                        (1.5, 3.0)
                    };
                    let mut x = rect.left();
                    while x < rect.right() {
                        let end = (x + on).min(rect.right());
                        p.line_segment([egui::pos2(x, y), egui::pos2(end, y)], stroke);
                        x = end + off;
                    }
                }
                Mark::Point => {
                    p.circle_filled(rect.center(), 3.5, k.color);
                }
            }
            ui.label(&k.name);
            ui.add_space(6.0);
        }
    })
    .response
    .rect
}

/// `n` written with Unicode superscript digits and sign: −3 → `⁻³`, 12 → `¹²`.
#[must_use]
pub fn superscript(n: i64) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::new();
    if n < 0 {
        s.push('⁻');
    }
    for c in n.unsigned_abs().to_string().bytes() {
        s.push(DIGITS[usize::from(c - b'0')]);
    }
    s
}

/// The label of a tick on a log₁₀ axis: `10⁻³` at an integer exponent, nothing between.
#[must_use]
pub fn pow10_label(mark: GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    let e = mark.value.round();
    if (mark.value - e).abs() < 1e-9 {
        #[allow(clippy::cast_possible_truncation)] // |e| is a plot exponent, far below 2⁶³
        let e = e as i64;
        format!("10{}", superscript(e))
    } else {
        String::new()
    }
}

/// The label of a tick on a linear axis: one decimal at steps of 0.1 and more, nothing
/// on the finer marks.
#[must_use]
pub fn linear_label(mark: GridMark, _range: &std::ops::RangeInclusive<f64>) -> String {
    if mark.step_size >= 0.099 {
        format!("{:.1}", mark.value)
    } else {
        String::new()
    }
}

/// (log₁₀ x, log₁₀ y) of the points with both coordinates positive (a log axis shows no
/// zeros).
pub fn log_points(xy: impl Iterator<Item = (f64, f64)>) -> Vec<[f64; 2]> {
    xy.filter(|(x, y)| *x > 0.0 && *y > 0.0)
        .map(|(x, y)| [x.log10(), y.log10()])
        .collect()
}

/// The `q`-quantile (0 ≤ q ≤ 1) of ascending `sorted` values by the lower nearest rank,
/// index ⌊(n − 1) q⌋; `None` when empty.
#[must_use]
pub fn percentile(sorted: &[f64], q: f64) -> Option<f64> {
    if sorted.is_empty() {
        return None;
    }
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // in 0..n
    let i = ((sorted.len() - 1) as f64 * q.clamp(0.0, 1.0)) as usize;
    sorted.get(i).copied()
}

/// The values sorted ascending (total order, NaN last), for [`percentile`].
#[must_use]
pub fn sorted(values: &[f64]) -> Vec<f64> {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    v
}

/// The side panel's row of a lesson that sampled a scene from the Scene menu: which
/// scene (`name`, "" for a loaded file) and a button (`back`) that returns to the
/// lesson's own scene by clearing `scene_toml`.
pub fn menu_scene_row(
    ui: &mut egui::Ui,
    lang: crate::i18n::Lang,
    (scene_toml, name): (&mut Option<String>, &str),
    back: &str,
) {
    let name = if name.is_empty() {
        lang.tr("из файла", "from a file")
    } else {
        name
    };
    ui.label(format!(
        "{}: {name}",
        lang.tr("сцена из меню", "scene from the menu")
    ));
    if ui.button(back).clicked() {
        *scene_toml = None;
    }
}

/// The width of a plot's curves: 1.5 points × the View menu's line width
/// ([`crate::format::line_width`]).
#[must_use]
pub fn plot_width(ui: &egui::Ui) -> f32 {
    1.5 * crate::format::line_width(ui.ctx())
}

/// Saves an image as PNG; `Ok("saved PATH")` for the status line.
///
/// # Errors
/// `Err("PATH: reason")` when the image size does not fit or the file cannot be written
/// (shown in the status line; the scripted screenshot exits with status 1).
#[cfg(not(target_arch = "wasm32"))]
pub fn save_png(image: &egui::ColorImage, path: &std::path::Path) -> Result<String, String> {
    let [w, h] = image.size;
    let bytes: Vec<u8> = image
        .pixels
        .iter()
        .flat_map(egui::Color32::to_array)
        .collect();
    let bad_size = || format!("{}: bad image size", path.display());
    let (Ok(w), Ok(h)) = (u32::try_from(w), u32::try_from(h)) else {
        return Err(bad_size());
    };
    let img = image::RgbaImage::from_raw(w, h, bytes).ok_or_else(bad_size)?;
    img.save(path)
        .map(|()| format!("saved {}", path.display()))
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// The browser cannot write files.
///
/// # Errors
/// Always: `Err("PATH: saving files is not available in the browser")`.
#[cfg(target_arch = "wasm32")]
pub fn save_png(_image: &egui::ColorImage, path: &std::path::Path) -> Result<String, String> {
    Err(format!(
        "{}: saving files is not available in the browser",
        path.display()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponents_are_written_as_superscripts() {
        assert_eq!(superscript(-3), "⁻³");
        assert_eq!(superscript(0), "⁰");
        assert_eq!(superscript(1_234_567_890), "¹²³⁴⁵⁶⁷⁸⁹⁰");
    }

    #[test]
    fn percentiles_by_the_lower_nearest_rank() {
        let v = sorted(&[5.0, 1.0, 4.0, 2.0, 3.0]);
        assert_eq!(v, [1.0, 2.0, 3.0, 4.0, 5.0], "ascending");
        assert_eq!(percentile(&v, 0.5), Some(3.0), "median");
        assert_eq!(percentile(&v, 0.95), Some(4.0), "⌊4 · 0.95⌋ = 3");
        assert_eq!(percentile(&v, 1.0), Some(5.0), "max");
        assert_eq!(percentile(&[], 0.5), None, "none of nothing");
    }

    #[test]
    fn log_points_drop_zeros_and_take_log10() {
        let p = log_points([(10.0, 0.001), (0.0, 1.0), (100.0, 0.0)].into_iter());
        assert_eq!(p.len(), 1, "zeros left out");
        assert!(
            (p[0][0] - 1.0).abs() < 1e-15 && (p[0][1] + 3.0).abs() < 1e-15,
            "{p:?}"
        );
    }
}
