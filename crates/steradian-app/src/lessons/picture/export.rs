//! Exporting the picture lesson's images (desktop): the shown panes as one PNG, and the
//! exact and estimated images as OpenEXR float images with one channel "Y" in W/m²,
//! row j of the image the floor's row j — the layout `steradian image` writes, so that a
//! student's renderer output compares with either.

use std::path::Path;

use eframe::egui;

/// Writes `values` (`width` × `height`, row-major, W/m²) as an OpenEXR image at `path`;
/// pixels without a value are written as NaN.
///
/// # Errors
/// `PATH: reason` when a value does not fit an f32 or the file cannot be written.
#[cfg(not(target_arch = "wasm32"))]
pub fn save_exr(
    values: &[f64],
    width: usize,
    height: usize,
    path: &Path,
) -> Result<String, String> {
    use exr::prelude::{Image as ExrImage, SpecificChannels, WritableImage as _};
    if let Some(x) = values
        .iter()
        .find(|x| x.is_finite() && !(x.abs() <= f64::from(f32::MAX)))
    {
        return Err(format!(
            "{}: irradiance {x} W/m² does not fit an f32 image",
            path.display()
        ));
    }
    let channels = SpecificChannels::build()
        .with_channel("Y")
        .with_pixel_fn(|p: exr::math::Vec2<usize>| (values[p.y() * width + p.x()] as f32,));
    ExrImage::from_channels((width, height), channels)
        .write()
        .to_file(path)
        .map(|()| format!("saved {}", path.display()))
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// The browser cannot write files.
///
/// # Errors
/// Always: `Err("PATH: saving files is not available in the browser")`.
#[cfg(target_arch = "wasm32")]
pub fn save_exr(_: &[f64], _: usize, _: usize, path: &Path) -> Result<String, String> {
    Err(format!(
        "{}: saving files is not available in the browser",
        path.display()
    ))
}

/// The panes side by side in one image (`gap` pixels apart, on black).
#[must_use]
pub fn side_by_side(images: &[egui::ColorImage], gap: usize) -> egui::ColorImage {
    let height = images.iter().map(|i| i.size[1]).max().unwrap_or(0);
    let width =
        images.iter().map(|i| i.size[0]).sum::<usize>() + gap * images.len().saturating_sub(1);
    let mut out = egui::ColorImage::filled([width, height], egui::Color32::BLACK);
    let mut x0 = 0;
    for im in images {
        let [w, h] = im.size;
        for y in 0..h {
            out.pixels[y * width + x0..y * width + x0 + w]
                .copy_from_slice(&im.pixels[y * w..(y + 1) * w]);
        }
        x0 += w + gap;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panes_are_laid_out_left_to_right() {
        let a = egui::ColorImage::filled([2, 1], egui::Color32::RED);
        let b = egui::ColorImage::filled([1, 2], egui::Color32::BLUE);
        let out = side_by_side(&[a, b], 1);
        assert_eq!(out.size, [4, 2]);
        assert_eq!(out.pixels[0], egui::Color32::RED);
        assert_eq!(out.pixels[2], egui::Color32::BLACK, "the gap");
        assert_eq!(out.pixels[3], egui::Color32::BLUE);
        assert_eq!(out.pixels[4 + 3], egui::Color32::BLUE);
        assert_eq!(
            out.pixels[4],
            egui::Color32::BLACK,
            "under the shorter pane"
        );
    }

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn exr_files_hold_the_values() {
        let dir = std::env::temp_dir().join(format!("steradian-exr-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let path = dir.join("e.exr");
        save_exr(&[0.25, 1.5, 3.0, f64::NAN], 2, 2, &path).expect("written");
        let image = exr::prelude::read_first_flat_layer_from_file(&path).expect("read back");
        let samples = &image.layer_data.channel_data.list[0].sample_data;
        let v: Vec<f32> = samples.values_as_f32().collect();
        assert_eq!(&v[..3], &[0.25, 1.5, 3.0]);
        assert!(v[3].is_nan(), "missing pixel");
        assert!(save_exr(&[1e300], 1, 1, &path).is_err(), "does not fit f32");
        let _ = std::fs::remove_dir_all(dir);
    }
}
