//! The irradiance pictures of `steradian::picture` against Lambert's polygon formula
//! written here, Monte Carlo images against the exact ones, determinism across row
//! splits and thread counts, and the errors' field names.
#![allow(clippy::unwrap_used)] // tests: unexpected errors should fail loudly

use steradian::estimate::estimators::EstimatorKind;
use steradian::picture::{
    Floor, estimate_image, estimate_rows, estimate_rows_passes, exact_image, exact_rows,
};
use steradian::prelude::*;

/// Lambert's formula for a convex polygon wholly above the receiver's horizon:
/// E = L/2 |Σ_k γ_k n·(r_k × r_{k+1})/|r_k × r_{k+1}||, r_k the unit vectors from p to
/// the vertices, γ_k = atan2(|r_k × r_{k+1}|, r_k · r_{k+1}) the angle between them.
fn lambert(p: DVec3, n: DVec3, vertices: &[DVec3], radiance: f64) -> f64 {
    let r: Vec<DVec3> = vertices.iter().map(|v| (*v - p).normalize()).collect();
    let mut sum = 0.0;
    for k in 0..r.len() {
        let (a, b) = (r[k], r[(k + 1) % r.len()]);
        let c = a.cross(b);
        let gamma = c.length().atan2(a.dot(b));
        sum += gamma * n.dot(c) / c.length();
    }
    0.5 * radiance * sum.abs()
}

/// The axis-aligned rectangle [x0, x1] × [y0, y1] at height z (0 when empty).
fn rect_e(p: DVec3, (x0, x1): (f64, f64), (y0, y1): (f64, f64), z: f64) -> f64 {
    if x1 <= x0 || y1 <= y0 {
        return 0.0;
    }
    let v = [
        DVec3::new(x0, y0, z),
        DVec3::new(x1, y0, z),
        DVec3::new(x1, y1, z),
        DVec3::new(x0, y1, z),
    ];
    lambert(p, DVec3::Z, &v, 1.0)
}

/// The floor [−2, 2]² at z = 0, normal up.
fn floor() -> Floor {
    Floor::new(DVec3::new(-2.0, -2.0, 0.0), 4.0 * DVec3::X, 4.0 * DVec3::Y).unwrap()
}

/// Pixel (i, j)'s point, from the documented formula.
fn point(i: usize, j: usize, w: usize, h: usize) -> DVec3 {
    DVec3::new(
        -2.0 + 4.0 * (i as f64 + 0.5) / w as f64,
        -2.0 + 4.0 * (j as f64 + 0.5) / h as f64,
        0.0,
    )
}

fn blocker() -> Scene {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../assets/scenes/blocker.toml"
    );
    Scene::from_path(path).unwrap()
}

/// The blocker preset's irradiance at p on the floor, built here: the lamp [−½, ½]² at
/// z = 1 minus the blocker's shadow on the lamp's plane. A ray from p (z = 0) to the
/// lamp point l crosses z = ½ at (p + l)/2, so l is hidden where (p + l)/2 lies in the
/// blocker [0, 1] × [−1, 1]: l_x ∈ [−p_x, 2 − p_x], l_y ∈ [−2 − p_y, 2 − p_y]. The
/// visible part is at most four rectangles.
fn blocker_e(p: DVec3) -> f64 {
    let (sx0, sx1) = (-p.x, 2.0 - p.x);
    let (sy0, sy1) = (-2.0 - p.y, 2.0 - p.y);
    let (mx0, mx1) = (sx0.max(-0.5), sx1.min(0.5));
    rect_e(p, (-0.5, sx0.min(0.5)), (-0.5, 0.5), 1.0)
        + rect_e(p, (sx1.max(-0.5), 0.5), (-0.5, 0.5), 1.0)
        + rect_e(p, (mx0, mx1), (-0.5, sy0.min(0.5)), 1.0)
        + rect_e(p, (mx0, mx1), (sy1.max(-0.5), 0.5), 1.0)
}

fn close(got: f64, want: f64, rel: f64) -> bool {
    (got - want).abs() <= rel * want.abs().max(1e-300) || (got - want).abs() < 1e-15
}

#[test]
fn exact_image_of_the_unit_square_matches_lambert_at_every_pixel() {
    let (w, h) = (12, 9);
    let image = exact_image(&Scene::unit_square(), &floor(), w, h).unwrap();
    assert_eq!((image.width, image.height), (w, h), "size");
    assert_eq!(image.values.len(), w * h, "row-major values");
    let lamp = [
        DVec3::new(-0.5, -0.5, 1.0),
        DVec3::new(0.5, -0.5, 1.0),
        DVec3::new(0.5, 0.5, 1.0),
        DVec3::new(-0.5, 0.5, 1.0),
    ];
    for j in 0..h {
        for i in 0..w {
            let want = lambert(point(i, j, w, h), DVec3::Z, &lamp, 1.0);
            let got = image.values[j * w + i];
            assert!(close(got, want, 1e-10), "pixel ({i}, {j}): {got} vs {want}");
            assert_eq!(image.get(i, j), Some(got), "get is row-major");
        }
    }
    // A tilted floor: its normal is e1 × e2 and the pixel points follow the formula.
    let tilted = Floor::new(
        DVec3::new(-1.0, -1.0, -0.5),
        DVec3::new(2.0, 0.0, 0.5),
        2.0 * DVec3::Y,
    )
    .unwrap();
    let n = DVec3::new(2.0, 0.0, 0.5).cross(2.0 * DVec3::Y).normalize();
    assert!((tilted.normal() - n).length() < 1e-15, "normal e1 x e2");
    let img = exact_image(&Scene::unit_square(), &tilted, 4, 3).unwrap();
    for j in 0..3 {
        for i in 0..4 {
            let p = DVec3::new(-1.0, -1.0, -0.5)
                + (i as f64 + 0.5) / 4.0 * DVec3::new(2.0, 0.0, 0.5)
                + (j as f64 + 0.5) / 3.0 * 2.0 * DVec3::Y;
            let want = lambert(p, n, &lamp, 1.0);
            let got = img.get(i, j).unwrap();
            assert!(
                close(got, want, 1e-10),
                "tilted ({i}, {j}): {got} vs {want}"
            );
        }
    }
    let (lo, hi, mean) = (image.min(), image.max(), image.mean());
    let sum: f64 = image.values.iter().sum();
    assert!(
        lo <= mean && mean <= hi && lo > 0.0,
        "min {lo} mean {mean} max {hi}"
    );
    assert!((mean - sum / (w * h) as f64).abs() < 1e-15, "mean");
}

#[test]
fn blocker_image_matches_the_visible_lamp_and_is_dark_in_full_shadow() {
    let (w, h) = (16, 16);
    let scene = blocker();
    let image = exact_image(&scene, &floor(), w, h).unwrap();
    let open = exact_image(&Scene::unit_square(), &floor(), w, h).unwrap();
    let mut shadowed = 0;
    for j in 0..h {
        for i in 0..w {
            let p = point(i, j, w, h);
            let want = blocker_e(p);
            let got = image.values[j * w + i];
            assert!(
                close(got, want, 1e-10),
                "pixel ({i}, {j}) at {p}: {got} vs {want}"
            );
            let unblocked = open.values[j * w + i];
            assert!(
                got <= unblocked * (1.0 + 1e-12),
                "never brighter: {got} > {unblocked}"
            );
            // The whole lamp is hidden where p_x ∈ [½, 3/2] and |p_y| ≤ 3/2.
            if (0.5..=1.5).contains(&p.x) && p.y.abs() <= 1.5 {
                assert!(got.abs() < 1e-15, "full shadow at {p}: {got}");
                assert!(unblocked > 0.01, "lit without the blocker at {p}");
                shadowed += 1;
            }
        }
    }
    assert!(
        shadowed >= 20,
        "the floor covers the full shadow ({shadowed} pixels)"
    );
}

/// z = mean(d)/(sd(d)/√n) over the pixels' differences d = MC − exact.
fn z_score(mc: &[f64], exact: &[f64]) -> f64 {
    let d: Vec<f64> = mc.iter().zip(exact).map(|(a, b)| a - b).collect();
    let n = d.len() as f64;
    let mean = d.iter().sum::<f64>() / n;
    let var = d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    mean / (var / n).sqrt()
}

#[test]
fn monte_carlo_images_are_unbiased_and_the_biased_estimator_is_caught() {
    let (w, h) = (16, 16);
    let scene = blocker();
    let exact = exact_image(&scene, &floor(), w, h).unwrap();
    for name in ["area", "cosine-hemisphere", "solid-angle"] {
        let kind = EstimatorKind::from_name(name).unwrap();
        let mc = estimate_image(&scene, &floor(), w, h, kind, 64, 11).unwrap();
        assert_eq!(mc.values.len(), w * h, "{name}: size");
        let z = z_score(&mc.values, &exact.values);
        assert!(z.abs() < 5.0, "{name}: z = {z}");
        let worst = mc
            .values
            .iter()
            .zip(&exact.values)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < 0.5, "{name}: a pixel off by {worst}");
    }
    // Area sampling without the shadow ray converges to the unblocked lamp: biased.
    let kind = EstimatorKind::from_name("area-no-visibility").unwrap();
    let mc = estimate_image(&scene, &floor(), w, h, kind, 64, 11).unwrap();
    let z = z_score(&mc.values, &exact.values);
    assert!(z > 5.0, "the bias shows: z = {z}");
}

#[test]
fn passes_built_once_per_pixel_are_the_single_passes_and_unbiased() {
    let (w, h) = (16, 16);
    let scene = blocker();
    let f = floor();
    let exact = exact_image(&scene, &f, w, h).unwrap();
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for name in ["projected-solid-angle", "solid-angle", "area"] {
        let kind = EstimatorKind::from_name(name).unwrap();
        let passes = [(1, 5), (2, 6), (64, 11)];
        let all = estimate_rows_passes(&scene, &f, w, h, kind, &passes, 3..9).unwrap();
        assert_eq!(all.len(), passes.len(), "{name}: one vector per pass");
        for (got, &(spp, seed)) in all.iter().zip(&passes) {
            let one = estimate_rows(&scene, &f, w, h, kind, spp, seed, 3..9).unwrap();
            assert_eq!(bits(got), bits(&one), "{name}: pass ({spp}, {seed})");
        }
        let whole = estimate_rows_passes(&scene, &f, w, h, kind, &passes[2..], 0..h).unwrap();
        let z = z_score(&whole[0], &exact.values);
        assert!(z.abs() < 5.0, "{name}: z = {z}");
    }
    let kind = EstimatorKind::from_name("area").unwrap();
    let err = estimate_rows_passes(&scene, &f, w, h, kind, &[], 0..h).unwrap_err();
    assert!(err.to_string().starts_with("passes:"), "{err}");
    let err = estimate_rows_passes(&scene, &f, w, h, kind, &[(4, 1), (0, 2)], 0..h).unwrap_err();
    assert!(
        err.to_string().contains("spp") || err.to_string().contains("samples"),
        "{err}"
    );
}

#[test]
fn row_splits_and_thread_counts_give_the_same_bits() {
    let (w, h) = (7, 10);
    let scene = blocker();
    let f = floor();
    let kind = EstimatorKind::from_name("cosine-hemisphere").unwrap();
    let whole = estimate_rows(&scene, &f, w, h, kind, 8, 3, 0..h).unwrap();
    let mut split = estimate_rows(&scene, &f, w, h, kind, 8, 3, 0..4).unwrap();
    split.extend(estimate_rows(&scene, &f, w, h, kind, 8, 3, 4..4).unwrap());
    split.extend(estimate_rows(&scene, &f, w, h, kind, 8, 3, 4..9).unwrap());
    split.extend(estimate_rows(&scene, &f, w, h, kind, 8, 3, 9..10).unwrap());
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&whole), bits(&split), "MC: row split");
    let other_seed = estimate_rows(&scene, &f, w, h, kind, 8, 4, 0..h).unwrap();
    assert_ne!(bits(&whole), bits(&other_seed), "the seed matters");
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let three = rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .unwrap();
    let a = one.install(|| estimate_rows(&scene, &f, w, h, kind, 8, 3, 0..h).unwrap());
    let b = three.install(|| estimate_rows(&scene, &f, w, h, kind, 8, 3, 0..h).unwrap());
    assert_eq!(bits(&a), bits(&whole), "MC: 1 thread");
    assert_eq!(bits(&b), bits(&whole), "MC: 3 threads");
    let ex = exact_rows(&scene, &f, w, h, 0..h).unwrap();
    let mut ex_split = exact_rows(&scene, &f, w, h, 0..6).unwrap();
    ex_split.extend(exact_rows(&scene, &f, w, h, 6..10).unwrap());
    assert_eq!(bits(&ex), bits(&ex_split), "exact: row split");
    let ex1 = one.install(|| exact_rows(&scene, &f, w, h, 0..h).unwrap());
    assert_eq!(bits(&ex1), bits(&ex), "exact: 1 thread");
    assert_eq!(ex_split.len(), w * h, "row lengths");
}

#[test]
fn errors_name_their_fields() {
    let nan = DVec3::new(f64::NAN, 0.0, 0.0);
    let field = |r: Result<Floor>| r.unwrap_err().field().to_string();
    assert_eq!(
        field(Floor::new(nan, DVec3::X, DVec3::Y)),
        "floor.corner",
        "corner"
    );
    assert_eq!(
        field(Floor::new(DVec3::ZERO, nan, DVec3::Y)),
        "floor.edge1",
        "edge1 NaN"
    );
    assert_eq!(
        field(Floor::new(DVec3::ZERO, DVec3::ZERO, DVec3::Y)),
        "floor.edge1",
        "edge1 0"
    );
    assert_eq!(
        field(Floor::new(DVec3::ZERO, DVec3::X, DVec3::ZERO)),
        "floor.edge2",
        "edge2 0"
    );
    let e = Floor::new(DVec3::ZERO, DVec3::X, -3.0 * DVec3::X).unwrap_err();
    assert_eq!(e.field(), "floor.edge2", "parallel: {e}");
    assert!(e.to_string().contains("parallel"), "{e}");
    // Huge edges are not parallel: the cross product is taken of scaled edges.
    let big = Floor::new(DVec3::ZERO, 1e300 * DVec3::X, 1e300 * DVec3::Y).unwrap();
    assert_eq!(big.normal(), DVec3::Z, "huge edges");

    let s = Scene::unit_square();
    let f = floor();
    let kind = EstimatorKind::Area;
    let e = exact_image(&s, &f, 0, 4).unwrap_err();
    assert_eq!(e.field(), "width", "{e}");
    assert_eq!(
        exact_image(&s, &f, 4, 4097).unwrap_err().field(),
        "height",
        "height"
    );
    assert_eq!(
        exact_rows(&s, &f, 4, 4, 2..5).unwrap_err().field(),
        "rows",
        "rows"
    );
    assert_eq!(
        estimate_image(&s, &f, 4, 4, kind, 0, 1)
            .unwrap_err()
            .field(),
        "spp",
        "spp 0"
    );
    let e = estimate_image(&s, &f, 4, 4, kind, 65_537, 1).unwrap_err();
    assert_eq!(e.field(), "spp", "spp too big: {e}");
    let e = estimate_image(&s, &f, 512, 512, kind, 65_536, 1).unwrap_err();
    assert_eq!(e.field(), "spp", "{e}");
    assert!(
        e.to_string().contains("samples in all: more than 2^32"),
        "{e}"
    );
    let quad = EstimatorKind::from_name("quadrature-gauss").unwrap();
    assert_eq!(
        estimate_image(&s, &f, 2, 2, quad, 4, 1)
            .unwrap_err()
            .field(),
        "estimator",
        "quad"
    );
    // A floor through the lamp: the pixel on the lamp is named.
    let through = Floor::new(DVec3::new(-1.0, -1.0, 1.0), 2.0 * DVec3::X, 2.0 * DVec3::Y).unwrap();
    let e = exact_image(&s, &through, 3, 3).unwrap_err();
    assert!(e.field().starts_with("floor.pixel[1,1]"), "{e}");
}
