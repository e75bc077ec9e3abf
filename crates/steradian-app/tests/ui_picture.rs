//! UI tests of lesson 12 (the picture): its exact image is the core's `picture::exact_rows`
//! pixel for pixel, a pixel that sees the whole lamp has the unoccluded closed form of a
//! scene without the blocker, the readouts are the core's numbers (the floor mean of the
//! exact image; each estimator's RMSE recomputed here from the core's `estimate_rows` of
//! every pass), projected-solid-angle sampling is exact where nothing hides the lamp and
//! wrong only in the penumbra, and the lesson renders after a run.

mod common;
use common as gpu;

use egui_kittest::Harness;
use glam::DVec3;
use steradian::geometry::{Receiver, Shape};
use steradian::picture;
use steradian::scene::Scene;
use steradian_app::format::readout_text;
use steradian_app::i18n::{Lang, method_name};
use steradian_app::lessons::Picture;
use steradian_app::lessons::picture::job::{pass_spp, passes};
use steradian_app::{Options, SteradianApp};

const SIDE: usize = 64;
const MAX_SPP: u32 = 16;

fn picture<'a>(h: &'a mut Harness<'_, SteradianApp>) -> &'a mut Picture {
    h.state_mut()
        .lesson_as::<Picture>()
        .expect("the picture lesson is open")
}

/// The lesson at `step` with a 64² image up to 16 samples per pixel, run to its end.
fn finished(test: &str, step: usize) -> Option<Harness<'static, SteradianApp>> {
    let mut h = gpu::app_with(
        test,
        Options {
            lesson: Some("picture".to_owned()),
            fresh: true,
            step: Some(step),
            lang: Some(Lang::En),
            ..Options::default()
        },
    )?;
    picture(&mut h).settings.size = SIDE;
    picture(&mut h).settings.max_spp = MAX_SPP;
    picture(&mut h).clock = false;
    let ctx = h.ctx.clone();
    picture(&mut h).finish(&ctx);
    h.run();
    Some(h)
}

#[allow(clippy::unnecessary_wraps)] // the readouts take the core's Result
fn ok(v: f64) -> steradian::Result<f64> {
    Ok(v)
}

#[test]
fn the_exact_image_and_the_readouts_are_the_cores() {
    let Some(mut h) = finished("picture_readouts", 3) else {
        return;
    };
    let settings = picture(&mut h).settings.clone();
    let scene = settings.scene().expect("the blocker preset");
    let floor = settings.floor(&scene).expect("floor");
    let images = picture(&mut h).images().expect("images").clone();
    assert_eq!((images.width, images.height), (SIDE, SIDE));
    // A few rows straight from the core: the same bits.
    for j in [0, 17, 31, 32, 63] {
        let row = picture::exact_rows(&scene, &floor, SIDE, SIDE, j..j + 1).expect("row");
        assert_eq!(&images.exact[j * SIDE..(j + 1) * SIDE], &row[..], "row {j}");
    }
    // Pixel (4, 32) is at x ≈ −1.3: every line from it to the lamp (x in [−½, ½], z = 1)
    // crosses z = ½ at x < 0, outside the blocker (x in [0, 1]), so it sees the whole lamp:
    // its value is the lamp's E from a scene without the blocker.
    let p = floor.pixel_point(4, 32, SIDE, SIDE);
    assert!(p.x < -1.2, "{p}");
    let lamp = scene.emitters().to_vec();
    let open = Scene::new(Receiver::new(p, DVec3::Z).expect("receiver"), None, lamp)
        .expect("scene")
        .evaluate()
        .expect("E");
    let k = 32 * SIDE + 4;
    assert!(
        (images.exact[k] - open.irradiance).abs() <= 1e-13 * open.irradiance,
        "{} vs {}",
        images.exact[k],
        open.irradiance
    );
    // The floor mean of the exact image, as the core's exact_image gives it.
    let whole = picture::exact_image(&scene, &floor, SIDE, SIDE).expect("image");
    gpu::assert_label(
        &h,
        &readout_text("exact E, floor mean", &ok(whole.mean()), "W/m²"),
    );
    // Each estimator's RMSE after all passes, recomputed from the core's pass images.
    let kinds = steradian_app::lessons::picture::KINDS;
    for (i, kind) in kinds.iter().enumerate() {
        let mut sum = vec![0.0; SIDE * SIDE];
        let mut spp = 0;
        for pass in 0..passes(MAX_SPP) {
            let n = pass_spp(pass);
            let seed = settings.seed + u64::from(pass);
            let img = picture::estimate_image(&scene, &floor, SIDE, SIDE, *kind, n, seed)
                .expect("estimate");
            for (s, v) in sum.iter_mut().zip(&img.values) {
                *s += f64::from(n) * v;
            }
            spp += n;
        }
        assert_eq!(spp, MAX_SPP, "the passes add up to the samples per pixel");
        assert_eq!(images.estimated[i].spp, MAX_SPP);
        let mse = sum
            .iter()
            .zip(&whole.values)
            .map(|(s, e)| (s / f64::from(spp) - e).powi(2))
            .sum::<f64>()
            / (SIDE * SIDE) as f64;
        let name = method_name(*kind, Lang::En);
        gpu::assert_label(
            &h,
            &readout_text(&format!("{name}: RMSE"), &ok(mse.sqrt()), "W/m²"),
        );
    }
}

#[test]
fn projected_solid_angle_is_exact_where_the_lamp_is_fully_seen() {
    let Some(mut h) = finished("picture_variance", 4) else {
        return;
    };
    let settings = picture(&mut h).settings.clone();
    let scene = settings.scene().expect("scene");
    let floor = settings.floor(&scene).expect("floor");
    let images = picture(&mut h).images().expect("images").clone();
    // The milestones: the exact image first, then 16 samples per pixel of every
    // estimator (all four apply to the blocker scene).
    let (exact_at, spp16_at) = picture(&mut h).milestones();
    let (exact_at, spp16_at) = (exact_at.expect("exact image"), spp16_at.expect("16 spp"));
    assert!(
        exact_at > 0.0 && exact_at <= spp16_at,
        "{exact_at} then {spp16_at}"
    );
    assert!(images.estimated.iter().all(|e| e.spp >= 16));
    let psa = 3;
    let blocker = match scene.occluders() {
        [Shape::Rectangle(r)] => *r,
        other => panic!("one rectangle blocker, not {other:?}"),
    };
    let lamp = match scene.emitters()[0].shape() {
        Shape::Rectangle(r) => *r,
        other => panic!("a rectangle lamp, not {other:?}"),
    };
    let (mut clear, mut penumbra_err) = (0, 0.0_f64);
    for j in 0..SIDE {
        for i in 0..SIDE {
            let p = floor.pixel_point(i, j, SIDE, SIDE);
            // Whether any segment from p to the lamp's corners or centre meets the
            // blocker's plane z = ½ inside the blocker: a conservative "maybe hidden".
            let c = lamp.corner();
            let [e1, e2] = lamp.edges();
            let targets = [c, c + e1, c + e2, c + e1 + e2, c + 0.5 * (e1 + e2)];
            let b0 = blocker.corner();
            let [b1, b2] = blocker.edges();
            let lo = b0.min(b0 + b1 + b2);
            let hi = b0.max(b0 + b1 + b2);
            let hits = |t: DVec3| {
                let s = (0.5 - p.z) / (t.z - p.z);
                let q = p + s * (t - p);
                q.x >= lo.x && q.x <= hi.x && q.y >= lo.y && q.y <= hi.y
            };
            let none = targets.iter().all(|t| !hits(*t));
            // The lamp's projection through the blocker's plane spans x from ½(p.x − ½)
            // to ½(p.x + ½); it is clear of the blocker when that ends below 0.
            let surely_clear = 0.5 * (p.x + 0.5) < -0.01 && none;
            let k = j * SIDE + i;
            let e = images.exact[k];
            let d = images.error(psa, k).abs();
            if surely_clear {
                clear += 1;
                assert!(
                    d <= 1e-9 * e,
                    "pixel ({i}, {j}) at {p}: PSA error {d} of {e}"
                );
            } else if !none {
                penumbra_err = penumbra_err.max(d);
            }
        }
    }
    assert!(clear > 200, "{clear} pixels see the whole lamp");
    assert!(
        penumbra_err > 1e-4,
        "PSA is noisy where visibility changes (largest error {penumbra_err})"
    );
    // Hemisphere sampling is noisy in the clear part too.
    let k = 32 * SIDE + 4;
    assert!(
        images.error(0, k).abs() > 1e-6,
        "cosine hemisphere is not exact"
    );
}

#[test]
fn the_picture_renders_after_a_run() {
    let Some(mut h) = finished("picture_snapshot", 3) else {
        return;
    };
    h.snapshot("picture_after_run");
}
