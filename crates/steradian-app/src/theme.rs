//! Colours for a hall: the app sets its theme itself (dark by default) instead of
//! following the operating system or the browser, whose light theme washes out the sphere
//! wireframe and the yellow body on a projector. Readouts are near-white on dark, not
//! egui's default grey (#8C8C8C, 3.5:1 on its panel); the high-contrast theme goes to
//! white on black with thicker strokes.

use eframe::egui::{self, Color32, Stroke};
use serde::{Deserialize, Serialize};

use crate::i18n::Lang;

/// The app's colour theme (saved with the settings).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Theme {
    /// Dark panels, light text: the default, made for projectors.
    #[default]
    Dark,
    /// White text and strokes on black, thicker lines: for a washed-out projector.
    HighContrast,
    /// Light panels (a monitor in a lit room, printed slides).
    Light,
}

impl Theme {
    /// Every theme, in menu order.
    pub const ALL: [Self; 3] = [Self::Dark, Self::HighContrast, Self::Light];

    /// The theme's name in the menu.
    #[must_use]
    pub fn name(self, lang: Lang) -> &'static str {
        match self {
            Self::Dark => lang.tr("тёмная", "dark"),
            Self::HighContrast => lang.tr("высокий контраст", "high contrast"),
            Self::Light => lang.tr("светлая", "light"),
        }
    }

    /// egui's visuals for the theme.
    #[must_use]
    pub fn visuals(self) -> egui::Visuals {
        match self {
            Self::Dark => {
                let mut v = egui::Visuals::dark();
                // Text at ≥ 10:1 on the panel colour instead of egui's grey 140.
                v.widgets.noninteractive.fg_stroke.color = Color32::from_gray(225);
                v.widgets.inactive.fg_stroke.color = Color32::from_gray(235);
                v
            }
            Self::HighContrast => {
                let mut v = egui::Visuals::dark();
                v.override_text_color = Some(Color32::WHITE);
                v.panel_fill = Color32::BLACK;
                v.window_fill = Color32::BLACK;
                v.extreme_bg_color = Color32::BLACK;
                v.faint_bg_color = Color32::from_gray(24);
                for w in [
                    &mut v.widgets.noninteractive,
                    &mut v.widgets.inactive,
                    &mut v.widgets.hovered,
                    &mut v.widgets.active,
                ] {
                    w.fg_stroke = Stroke::new(w.fg_stroke.width.max(1.5), Color32::WHITE);
                    w.bg_stroke = Stroke::new(w.bg_stroke.width.max(1.0), Color32::from_gray(200));
                }
                v.widgets.noninteractive.bg_fill = Color32::BLACK;
                v.selection.stroke = Stroke::new(2.0, Color32::WHITE);
                v
            }
            Self::Light => egui::Visuals::light(),
        }
    }

    /// Applies the theme to `ctx`: egui's theme preference is fixed (never the system's)
    /// and its visuals replaced.
    pub fn apply(self, ctx: &egui::Context) {
        let theme = if self == Self::Light {
            egui::Theme::Light
        } else {
            egui::Theme::Dark
        };
        ctx.set_visuals_of(theme, self.visuals());
        ctx.set_theme(theme);
    }

    /// The width multiplier of figure lines and points in this theme (1 for dark and
    /// light, 1.5 for high contrast); lessons multiply their stroke widths by it.
    #[must_use]
    pub fn line_factor(self) -> f32 {
        if self == Self::HighContrast { 1.5 } else { 1.0 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// WCAG relative luminance of an sRGB colour.
    fn luminance(c: Color32) -> f64 {
        let lin = |u: u8| {
            let s = f64::from(u) / 255.0;
            if s <= 0.04045 {
                s / 12.92
            } else {
                ((s + 0.055) / 1.055).powf(2.4)
            }
        };
        0.2126 * lin(c.r()) + 0.7152 * lin(c.g()) + 0.0722 * lin(c.b())
    }

    fn contrast(a: Color32, b: Color32) -> f64 {
        let (la, lb) = (luminance(a), luminance(b));
        (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
    }

    #[test]
    fn readout_text_is_readable_on_the_panel_in_every_theme() {
        for t in Theme::ALL {
            let v = t.visuals();
            let text = v
                .override_text_color
                .unwrap_or(v.widgets.noninteractive.fg_stroke.color);
            let c = contrast(text, v.panel_fill);
            assert!(c >= 7.0, "{t:?}: text contrast {c:.1}:1 below 7:1");
        }
        let d = egui::Visuals::dark();
        let egui_default = contrast(d.widgets.noninteractive.fg_stroke.color, d.panel_fill);
        assert!(
            egui_default < 7.0,
            "egui's own grey is the problem: {egui_default:.1}:1"
        );
    }
}
