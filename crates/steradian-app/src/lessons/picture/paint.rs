//! Drawing the picture lesson's images: colour maps (a sequential one for irradiance
//! through the exposure and tone, a diverging one for signed errors on a symmetric
//! scale), textures made from the images (row 0 at the bottom, as the floor's second
//! edge points up the screen), colour bars with their units, and the hovered pixel.

use eframe::egui::{self, Color32};

use super::settings::Tone;

/// Colour of a pixel without a value (not computed yet, or its row failed).
pub const MISSING: Color32 = Color32::from_rgb(70, 70, 78);

const SEQUENTIAL: [[u8; 3]; 5] = [
    [0, 0, 4],
    [87, 16, 110],
    [188, 55, 84],
    [249, 142, 9],
    [252, 255, 164],
];
const DIVERGING: [[u8; 3]; 3] = [[59, 76, 192], [245, 245, 245], [180, 4, 38]];

/// Linear interpolation through equally spaced `stops` at t ∈ [0, 1].
fn ramp(stops: &[[u8; 3]], t: f64) -> Color32 {
    let t = t.clamp(0.0, 1.0) * (stops.len() - 1) as f64;
    let k = (t.floor() as usize).min(stops.len() - 2);
    let s = t - k as f64;
    let mix = |i: usize| {
        let (a, b) = (f64::from(stops[k][i]), f64::from(stops[k + 1][i]));
        (a + s * (b - a)).round() as u8
    };
    Color32::from_rgb(mix(0), mix(1), mix(2))
}

/// How irradiance values are shown: `reference` (W/m², the exact image's maximum) maps
/// to the top of the scale at exposure 0; each stop of exposure doubles the brightness.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exposure {
    /// The value at the top of the scale at exposure 0, W/m².
    pub reference: f64,
    /// Stops.
    pub stops: f64,
    /// The tone curve.
    pub tone: Tone,
}

impl Exposure {
    /// The value at the top of the shown scale, W/m².
    #[must_use]
    pub fn top(self) -> f64 {
        self.reference / 2f64.powf(self.stops)
    }

    /// The colour of irradiance `e` (W/m²).
    #[must_use]
    pub fn color(self, e: f64) -> Color32 {
        let top = self.top();
        if !e.is_finite() || !(top > 0.0) {
            return MISSING;
        }
        ramp(&SEQUENTIAL, self.tone.apply(e / top))
    }

    /// The value shown at height t ∈ [0, 1] of the colour bar, W/m².
    #[must_use]
    pub fn value_at(self, t: f64) -> f64 {
        self.tone.invert(t) * self.top()
    }
}

/// The colour of a signed error `d` on the symmetric scale ±`scale`.
#[must_use]
pub fn error_color(d: f64, scale: f64) -> Color32 {
    if !d.is_finite() || !(scale > 0.0) {
        return MISSING;
    }
    ramp(&DIVERGING, 0.5 + 0.5 * d / scale)
}

/// A colour bar's label: three decimals from 0.01 to 1000, else three significant digits
/// in scientific form; 0 as "0".
#[must_use]
pub fn short(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".to_owned()
    } else if (0.01..1000.0).contains(&a) {
        format!("{v:.3}")
    } else {
        format!("{v:.2e}")
    }
}

/// An image of `width` × `height` pixels coloured by `color(k)` for pixel k = j·width + i,
/// with row j = 0 at the bottom.
#[must_use]
pub fn color_image(
    width: usize,
    height: usize,
    color: impl Fn(usize) -> Color32,
) -> egui::ColorImage {
    let mut pixels = Vec::with_capacity(width * height);
    for row in (0..height).rev() {
        pixels.extend((0..width).map(|i| color(row * width + i)));
    }
    egui::ColorImage::new([width, height], pixels)
}

/// A texture that is remade only when its key changes.
#[derive(Default)]
pub struct Cached {
    texture: Option<(egui::TextureHandle, u64)>,
}

impl Cached {
    /// The texture for `key`, made by `make` when the key differs from the last one.
    pub fn get(
        &mut self,
        ctx: &egui::Context,
        name: &str,
        key: u64,
        make: impl FnOnce() -> egui::ColorImage,
    ) -> &egui::TextureHandle {
        let stale = self.texture.as_ref().is_none_or(|(_, k)| *k != key);
        if stale {
            let image = make();
            if let Some((t, k)) = &mut self.texture {
                t.set(image, egui::TextureOptions::NEAREST);
                *k = key;
            } else {
                let t = ctx.load_texture(name, image, egui::TextureOptions::NEAREST);
                self.texture = Some((t, key));
            }
        }
        &self.texture.as_ref().expect("made above").0
    }
}

/// Shows `texture` in a square of `side` points with a vertical colour bar on its right
/// (`color_at(t)` for t from 0 at the bottom to 1 at the top, labelled by `label_at(t)`);
/// returns the pixel (i, j) under the pointer, row j = 0 at the bottom.
pub fn pane(
    ui: &mut egui::Ui,
    texture: &egui::TextureHandle,
    side: f32,
    (width, height): (usize, usize),
    color_at: &dyn Fn(f64) -> Color32,
    label_at: &dyn Fn(f64) -> String,
) -> Option<(usize, usize)> {
    let mut hovered = None;
    ui.horizontal_top(|ui| {
        let bar = 12.0;
        let labels = 84.0;
        let image_side = (side - bar - labels - 8.0).max(40.0);
        let response = ui.add(
            egui::Image::new(texture)
                .fit_to_exact_size(egui::vec2(image_side, image_side))
                .sense(egui::Sense::hover()),
        );
        if let Some(p) = response.hover_pos() {
            let r = response.rect;
            let u = f64::from((p.x - r.left()) / r.width());
            let v = f64::from((r.bottom() - p.y) / r.height());
            if (0.0..1.0).contains(&u) && (0.0..1.0).contains(&v) {
                hovered = Some((
                    ((u * width as f64) as usize).min(width - 1),
                    ((v * height as f64) as usize).min(height - 1),
                ));
            }
        }
        let (rect, _) =
            ui.allocate_exact_size(egui::vec2(bar + labels, image_side), egui::Sense::hover());
        let painter = ui.painter_at(rect);
        let strips = 48;
        let h = image_side / strips as f32;
        for s in 0..strips {
            let t = (f64::from(s) + 0.5) / f64::from(strips);
            let y = rect.bottom() - (s + 1) as f32 * h;
            painter.rect_filled(
                egui::Rect::from_min_size(egui::pos2(rect.left(), y), egui::vec2(bar, h + 0.5)),
                0.0,
                color_at(t),
            );
        }
        let font = egui::TextStyle::Small.resolve(ui.style());
        let text = ui.visuals().text_color();
        for t in [0.0, 0.5, 1.0] {
            let y = rect.bottom() - t as f32 * image_side;
            let anchor = match t {
                0.0 => egui::Align2::LEFT_BOTTOM,
                1.0 => egui::Align2::LEFT_TOP,
                _ => egui::Align2::LEFT_CENTER,
            };
            painter.text(
                egui::pos2(rect.left() + bar + 3.0, y),
                anchor,
                label_at(t),
                font.clone(),
                text,
            );
        }
    });
    hovered
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::float_cmp)] // exact by construction (dyadic values, clipped ends)
    fn the_scales_map_their_ends_to_the_ramps_ends() {
        let x = Exposure {
            reference: 2.0,
            stops: 1.0,
            tone: Tone::Linear,
        };
        assert_eq!(x.top(), 1.0, "one stop halves the top");
        assert_eq!(x.color(0.0), Color32::from_rgb(0, 0, 4));
        assert_eq!(x.color(7.0), Color32::from_rgb(252, 255, 164), "clipped");
        assert_eq!(x.color(f64::NAN), MISSING);
        assert_eq!(x.value_at(0.5), 0.5);
        assert_eq!(
            error_color(0.0, 1.0),
            Color32::from_rgb(245, 245, 245),
            "zero is white"
        );
        assert_eq!(error_color(-1.0, 1.0), Color32::from_rgb(59, 76, 192));
        assert_eq!(error_color(3.0, 1.0), Color32::from_rgb(180, 4, 38));
        assert_eq!(error_color(1.0, 0.0), MISSING, "no scale");
    }

    #[test]
    fn labels_are_short() {
        assert_eq!(short(0.600_475), "0.600");
        assert_eq!(short(-0.120_404), "-0.120");
        assert_eq!(short(0.000_123_4), "1.23e-4");
        assert_eq!(short(0.0), "0");
    }

    #[test]
    fn images_put_row_zero_at_the_bottom() {
        let im = color_image(2, 2, |k| if k == 0 { Color32::RED } else { Color32::BLACK });
        // Pixel (0, 0) is the first of the last row of the texture.
        assert_eq!(im.pixels[2], Color32::RED);
        assert_eq!(im.pixels[0], Color32::BLACK);
    }
}
