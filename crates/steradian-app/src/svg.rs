//! Line charts as SVG, for slides (log or linear axes): the race's and
//! the failure gallery's charts written from their data (not the window's pixels), at
//! any size, on a light or a dark background, with the legend
//! beside the plot (never over a curve, as wide as its longest text) and every decade
//! ticked and labelled 10ⁿ (past ten decades on the y axis, every second or third).
//!
//! Layout of one chart, in SVG user units (pixels at 96 dpi): the plot area is
//! [`PLOT_W`] × [`PLOT_H`] at ([`MARGIN_L`], `top + `[`MARGIN_T`]); the legend starts
//! [`LEGEND_GAP`] right of it; charts are stacked [`CHART_H`] apart. A point (x, y) given
//! as (log₁₀ X, log₁₀ Y) lands at `MARGIN_L + PLOT_W·(x − x₀)/(x₁ − x₀)`,
//! `top + MARGIN_T + PLOT_H·(y₁ − y)/(y₁ − y₀)`, with [x₀, x₁] and [y₀, y₁] the whole
//! decades around the chart's points (on a linear x axis, x as it is, over the range
//! [`linear_ticks`] gives).

use std::fmt::Write as _;

use eframe::egui::Color32;

/// Plot width, user units.
pub const PLOT_W: f64 = 640.0;
/// Plot height, user units.
pub const PLOT_H: f64 = 360.0;
/// Left margin (the y tick labels and axis name).
pub const MARGIN_L: f64 = 90.0;
/// Top margin of a chart (its title).
pub const MARGIN_T: f64 = 40.0;
/// Space between the plot and its legend.
pub const LEGEND_GAP: f64 = 24.0;
/// Height of one chart with its axis labels.
pub const CHART_H: f64 = MARGIN_T + PLOT_H + 70.0;
/// Least width of the legend column (it widens to its longest text).
pub const LEGEND_W: f64 = 330.0;
/// Width allowed per character of legend text (15-unit sans-serif), for its column.
const CHAR_W: f64 = 8.6;
/// Height of one legend line.
pub const LEGEND_LINE: f64 = 22.0;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    /// A solid line.
    Solid,
    /// Dashes.
    Dashed,
    /// Dots.
    Dotted,
}

/// One curve: its legend text, colour, dash and points as (log₁₀ X, log₁₀ Y).
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Stroke colour.
    pub color: Color32,
    /// Dash pattern.
    pub dash: Dash,
    /// Points, (log₁₀ X, log₁₀ Y).
    pub points: Vec<[f64; 2]>,
}

/// One chart: log-log unless an axis is marked linear.
#[derive(Debug, Clone)]
pub struct Chart {
    /// Title above the plot.
    pub title: String,
    /// X axis name.
    pub x_label: String,
    /// Y axis name.
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
    /// A linear x axis (points' x as they are) instead of a log one (x = log₁₀ X).
    pub linear_x: bool,
    /// A linear y axis, likewise.
    pub linear_y: bool,
}

/// The whole decades [⌊min⌋, ⌈max⌉] around the log₁₀ values `values` (at least one decade
/// wide), or `None` when none is finite.
#[must_use]
pub fn decades(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = bounds(values)?;
    let (lo, hi) = (lo.floor(), hi.ceil());
    Some(if hi > lo { (lo, hi) } else { (lo, lo + 1.0) })
}

fn bounds(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    (lo <= hi).then_some((lo, hi))
}

/// A linear axis around `values`: the range widened to multiples of a step of 1, 2 or 5
/// times a power of ten that gives at most eight intervals; [0, 1] by 0.2 without values.
/// Returns (lo, hi, step).
#[must_use]
pub fn linear_ticks(values: impl Iterator<Item = f64>) -> (f64, f64, f64) {
    let Some((lo, hi)) = bounds(values) else {
        return (0.0, 1.0, 0.2);
    };
    let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
    let mag = 10f64.powf((span / 8.0).log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|st| span / st <= 8.0)
        .unwrap_or(10.0 * mag);
    let (a, b) = ((lo / step).floor() * step, (hi / step).ceil() * step);
    (a, if b > a { b } else { a + step }, step)
}

/// One axis as drawn: its range and its ticks (position, label; an empty label for a
/// grid line without one).
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Lower end, axis units.
    pub lo: f64,
    /// Upper end, axis units.
    pub hi: f64,
    /// Ticks.
    pub ticks: Vec<(f64, String)>,
}

impl Axis {
    /// A log axis over the log₁₀ values: a tick per decade, labelled 10ⁿ (past ten
    /// decades every second or third, counting from the top).
    #[must_use]
    pub fn log(values: impl Iterator<Item = f64>) -> Self {
        let (lo, hi) = decades(values).unwrap_or((0.0, 1.0));
        #[allow(clippy::cast_possible_truncation)] // whole decades of plotted values
        let (a, b) = (lo as i64, hi as i64);
        let every = ((b - a + 9) / 10).max(1);
        let ticks = (a..=b)
            .map(|k| {
                let label = if (b - k) % every == 0 {
                    pow10_text(k)
                } else {
                    String::new()
                };
                (k as f64, label)
            })
            .collect();
        Self { lo, hi, ticks }
    }

    /// A linear axis over the values ([`linear_ticks`]), labelled with the step's decimals.
    #[must_use]
    pub fn linear(values: impl Iterator<Item = f64>) -> Self {
        let (lo, hi, step) = linear_ticks(values);
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let decimals = (-step.log10().floor()).max(0.0) as usize;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n = ((hi - lo) / step).round() as usize;
        let ticks = (0..=n)
            .map(|i| {
                let v = lo + step * i as f64;
                // "−0.0" reads as 0.
                let v = if v.abs() < 0.5 * step { 0.0 } else { v };
                (v, format!("{v:.decimals$}").replace('-', "−"))
            })
            .collect();
        Self { lo, hi, ticks }
    }
}

/// The axes of `chart`: whole decades around its points on log axes, [`linear_ticks`] on
/// a linear one.
#[must_use]
pub fn axes(chart: &Chart) -> (Axis, Axis) {
    let pts = || chart.series.iter().flat_map(|s| s.points.iter());
    let axis = |linear: bool, i: usize| {
        if linear {
            Axis::linear(pts().map(|p| p[i]))
        } else {
            Axis::log(pts().map(|p| p[i]))
        }
    };
    (axis(chart.linear_x, 0), axis(chart.linear_y, 1))
}

/// 10ⁿ with a superscript exponent.
#[must_use]
pub fn pow10_text(n: i64) -> String {
    format!("10{}", crate::lessons::common::superscript(n))
}

fn hex(c: Color32) -> String {
    format!("#{:02x}{:02x}{:02x}", c.r(), c.g(), c.b())
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn dash_attr(d: Dash) -> &'static str {
    match d {
        Dash::Solid => "",
        Dash::Dashed => " stroke-dasharray=\"10 6\"",
        Dash::Dotted => " stroke-dasharray=\"2 5\" stroke-linecap=\"round\"",
    }
}

/// The charts stacked in one SVG document, on a light (`light`) or dark background.
#[must_use]
pub fn charts_svg(charts: &[Chart], light: bool) -> String {
    let (bg, fg, grid) = if light {
        ("#ffffff", "#1a1a1a", "#d0d0d0")
    } else {
        ("#161616", "#f0f0f0", "#444444")
    };
    let longest = charts
        .iter()
        .flat_map(|c| c.series.iter().map(|s| s.name.chars().count()))
        .max()
        .unwrap_or(0);
    let width =
        MARGIN_L + PLOT_W + LEGEND_GAP + LEGEND_W.max(44.0 + CHAR_W * longest as f64 + 10.0);
    let rows = charts
        .iter()
        .map(|c| {
            let legend = LEGEND_LINE * (c.series.len() as f64) + MARGIN_T;
            CHART_H.max(legend + 20.0)
        })
        .collect::<Vec<_>>();
    let height: f64 = rows.iter().sum::<f64>().max(1.0);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" \
         viewBox=\"0 0 {width} {height}\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"15\">"
    );
    let _ = writeln!(s, "<rect width=\"100%\" height=\"100%\" fill=\"{bg}\"/>");
    let mut top = 0.0;
    for (c, h) in charts.iter().zip(&rows) {
        chart(&mut s, c, top, (fg, grid));
        top += h;
    }
    s.push_str("</svg>\n");
    s
}

fn chart(s: &mut String, c: &Chart, top: f64, (fg, grid): (&str, &str)) {
    let (xa, ya) = axes(c);
    let (x0, x1, y0, y1) = (xa.lo, xa.hi, ya.lo, ya.hi);
    let (left, ptop) = (MARGIN_L, top + MARGIN_T);
    let px = |x: f64| left + PLOT_W * (x - x0) / (x1 - x0);
    let py = |y: f64| ptop + PLOT_H * (y1 - y) / (y1 - y0);
    let _ = writeln!(
        s,
        "<g class=\"chart\"><text x=\"{left}\" y=\"{}\" fill=\"{fg}\" font-size=\"18\">{}</text>",
        top + 26.0,
        escape(&c.title)
    );
    let _ = writeln!(
        s,
        "<rect class=\"plot\" x=\"{left}\" y=\"{ptop}\" width=\"{PLOT_W}\" height=\"{PLOT_H}\" \
         fill=\"none\" stroke=\"{fg}\"/>"
    );
    for (v, label) in &xa.ticks {
        let x = px(*v);
        let _ = writeln!(
            s,
            "<line x1=\"{x:.2}\" y1=\"{ptop}\" x2=\"{x:.2}\" y2=\"{}\" stroke=\"{grid}\"/>\
             <text class=\"xtick\" x=\"{x:.2}\" y=\"{}\" fill=\"{fg}\" text-anchor=\"middle\">{label}</text>",
            ptop + PLOT_H,
            ptop + PLOT_H + 22.0,
        );
    }
    for (v, label) in &ya.ticks {
        let y = py(*v);
        let _ = writeln!(
            s,
            "<line x1=\"{left}\" y1=\"{y:.2}\" x2=\"{}\" y2=\"{y:.2}\" stroke=\"{grid}\"/>\
             <text class=\"ytick\" x=\"{}\" y=\"{:.2}\" fill=\"{fg}\" text-anchor=\"end\">{label}</text>",
            left + PLOT_W,
            left - 8.0,
            y + 5.0,
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" fill=\"{fg}\" text-anchor=\"middle\">{}</text>\
         <text x=\"{}\" y=\"{}\" fill=\"{fg}\" text-anchor=\"middle\" transform=\"rotate(-90 {} {})\">{}</text>",
        left + 0.5 * PLOT_W,
        ptop + PLOT_H + 48.0,
        escape(&c.x_label),
        left - 62.0,
        ptop + 0.5 * PLOT_H,
        left - 62.0,
        ptop + 0.5 * PLOT_H,
        escape(&c.y_label)
    );
    let lx = left + PLOT_W + LEGEND_GAP;
    for (i, ser) in c.series.iter().enumerate() {
        let pts: Vec<String> = ser
            .points
            .iter()
            .map(|p| format!("{:.2},{:.2}", px(p[0]), py(p[1])))
            .collect();
        let color = hex(ser.color);
        // A series with no point on log axes (an exact estimator's zero RMSE) keeps its
        // legend entry only.
        if !pts.is_empty() {
            let _ = writeln!(
                s,
                "<polyline class=\"series\" points=\"{}\" fill=\"none\" stroke=\"{color}\" \
                 stroke-width=\"2.5\"{}/>",
                pts.join(" "),
                dash_attr(ser.dash)
            );
        }
        let ly = ptop + LEGEND_LINE * (i as f64 + 0.5);
        let _ = writeln!(
            s,
            "<g class=\"legend\"><line x1=\"{lx}\" y1=\"{ly:.2}\" x2=\"{}\" y2=\"{ly:.2}\" \
             stroke=\"{color}\" stroke-width=\"2.5\"{}/><text x=\"{}\" y=\"{:.2}\" fill=\"{fg}\">{}</text></g>",
            lx + 36.0,
            dash_attr(ser.dash),
            lx + 44.0,
            ly + 5.0,
            escape(&ser.name)
        );
    }
    s.push_str("</g>\n");
}

#[cfg(test)]
#[path = "svg_tests.rs"]
mod tests;
