//! The picture lesson's side panel: its readouts (the exact image's mean and maximum,
//! each estimator's samples per pixel, RMSE and slope, the hovered pixel), the settings
//! and the export buttons.

use eframe::egui;

use super::{COLORS, KINDS, Picture, SIZES, SPPS, Settings, Tone, error_scale, export, paint};
use crate::format::{number, readout};
use crate::i18n::{Lang, method_name};
use crate::lessons::Cx;
use crate::lessons::common;

/// The side panel's numbers: the exact image's mean and maximum, the shown estimator's
/// samples per pixel and RMSE, every estimator's RMSE and slope, the hovered pixel.
pub(super) fn readouts(p: &Picture, ui: &mut egui::Ui, cx: Cx) {
    let lang = cx.lang;
    let Some(images) = p.images() else { return };
    let ok =
        |v: Option<f64>| v.ok_or_else(|| steradian::Error::invalid("image", "not computed yet"));
    if let Some(e) = &images.exact_error {
        ui.colored_label(ui.visuals().error_fg_color, e);
    }
    readout(
        ui,
        lang.tr("точное E, среднее по полу", "exact E, floor mean"),
        &ok(images.exact_done().then(|| images.exact_mean()).flatten()),
        "W/m²",
    );
    readout(
        ui,
        lang.tr("точное E, максимум", "exact E, maximum"),
        &ok(images.exact_done().then(|| images.exact_max())),
        "W/m²",
    );
    let upto = match cx.step {
        0 => 0,
        1 | 2 => 1,
        _ => KINDS.len(),
    };
    let shown = p.settings.shown.min(KINDS.len() - 1);
    let order: Vec<usize> = if upto == 1 {
        vec![shown]
    } else {
        (0..upto).collect()
    };
    for i in order {
        let e = &images.estimated[i];
        let name = method_name(e.kind, lang);
        ui.label(
            egui::RichText::new(format!(
                "{name}: {} {}",
                e.spp,
                lang.tr("выб./пикс.", "spp")
            ))
            .color(COLORS[i]),
        );
        if let Some(err) = &e.error {
            ui.colored_label(ui.visuals().error_fg_color, err);
            continue;
        }
        if let Some(r) = e.rmse.last() {
            readout(ui, &format!("{name}: RMSE"), &Ok(r[1]), "W/m²");
        }
        if cx.step >= 3
            && let Some(s) = e.slope()
        {
            readout(
                ui,
                &format!("{name}: {}", lang.tr("наклон", "slope")),
                &Ok(s),
                "",
            );
        }
    }
    if let (Some((i, j)), Ok(Some(spec))) = (p.hover, p.spec()) {
        ui.separator();
        let q = spec.floor.pixel_point(i, j, images.width, images.height);
        ui.label(format!(
            "{} ({i}, {j}): p = ({}, {}, {})",
            lang.tr("пиксель", "pixel"),
            number(q.x),
            number(q.y),
            number(q.z)
        ));
        let k = j * images.width + i;
        readout(
            ui,
            lang.tr("точное E в пикселе", "exact E at the pixel"),
            &ok(Some(images.exact[k]).filter(|v| v.is_finite())),
            "W/m²",
        );
        let e = &images.estimated[shown];
        readout(
            ui,
            &format!(
                "{}: {}",
                method_name(e.kind, lang),
                lang.tr("оценка в пикселе", "estimate at the pixel")
            ),
            &ok(Some(e.mean(k)).filter(|v| v.is_finite())),
            "W/m²",
        );
    }
}

/// The estimator, size, samples, seed, floor and display controls.
pub(super) fn settings_controls(s: &mut Settings, ui: &mut egui::Ui, lang: Lang) {
    egui::ComboBox::from_label(lang.tr("оценка на изображении", "estimator shown"))
        .selected_text(method_name(KINDS[s.shown.min(KINDS.len() - 1)], lang))
        .show_ui(ui, |ui| {
            for (i, k) in KINDS.iter().enumerate() {
                ui.selectable_value(&mut s.shown, i, method_name(*k, lang));
            }
        });
    let side = s.side();
    egui::ComboBox::from_label(lang.tr("размер, пикс.", "size, px"))
        .selected_text(format!("{side}²"))
        .show_ui(ui, |ui| {
            for n in SIZES {
                ui.selectable_value(&mut s.size, n, format!("{n}²"));
            }
        });
    egui::ComboBox::from_label(lang.tr("выборок на пиксель до", "samples per pixel up to"))
        .selected_text(s.max_spp.to_string())
        .show_ui(ui, |ui| {
            for n in SPPS {
                ui.selectable_value(&mut s.max_spp, n, n.to_string());
            }
        });
    ui.horizontal(|ui| {
        let label = ui.label(lang.tr("начальное значение (seed)", "seed"));
        ui.add(egui::DragValue::new(&mut s.seed).range(0..=1_000_000))
            .labelled_by(label.id);
    });
    ui.add(
        egui::Slider::new(&mut s.half, 0.25..=5.0)
            .text(lang.tr("полуширина пола, м", "floor half-width, m")),
    );
    ui.separator();
    ui.add(
        egui::Slider::new(&mut s.exposure, -4.0..=4.0)
            .text(lang.tr("экспозиция, ступени", "exposure, stops")),
    );
    ui.horizontal(|ui| {
        ui.label(lang.tr("тон", "tone"));
        ui.radio_value(&mut s.tone, Tone::Linear, lang.tr("линейный", "linear"));
        ui.radio_value(&mut s.tone, Tone::Gamma, "γ 2.2");
        ui.radio_value(&mut s.tone, Tone::Log, lang.tr("логарифмический", "log"));
    });
}

/// "Save PNG" (the panes as shown) and "save EXR" (exact and estimated images), desktop.
pub(super) fn export_buttons(p: &mut Picture, ui: &mut egui::Ui, lang: Lang) {
    if cfg!(target_arch = "wasm32") {
        return;
    }
    let Some(images) = p.images() else { return };
    let dir = &p.settings.export_dir;
    let file = |name: &str| crate::exports::file_in(dir, name);
    let shown = p.settings.shown.min(KINDS.len() - 1);
    let mut message = None;
    if ui.button(lang.tr("сохранить PNG", "save PNG")).clicked() {
        let exposure = p.exposure(images);
        let (w, h) = (images.width, images.height);
        let s = error_scale(images, &[shown]);
        let panes = [
            paint::color_image(w, h, |k| exposure.color(images.exact[k])),
            paint::color_image(w, h, |k| exposure.color(images.estimated[shown].mean(k))),
            paint::color_image(w, h, |k| paint::error_color(images.error(shown, k), s)),
        ];
        message = Some(match file("picture.png") {
            Ok(path) => {
                common::save_png(&export::side_by_side(&panes, 8), &path).unwrap_or_else(|e| e)
            }
            Err(e) => e,
        });
    }
    if ui.button(lang.tr("сохранить EXR", "save EXR")).clicked() {
        let (w, h) = (images.width, images.height);
        let est: Vec<f64> = (0..w * h)
            .map(|k| images.estimated[shown].mean(k))
            .collect();
        let a =
            file("picture_exact.exr").and_then(|path| export::save_exr(&images.exact, w, h, &path));
        let b = file("picture_estimate.exr").and_then(|path| export::save_exr(&est, w, h, &path));
        message = Some(match (a, b) {
            (Ok(a), Ok(b)) => format!("{a}, {b}"),
            (Err(e), _) | (_, Err(e)) => e,
        });
    }
    if message.is_some() {
        p.message = message;
    }
}
