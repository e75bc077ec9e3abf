//! Exact visibility in `Scene::evaluate` against independent values: an area quadrature
//! with shadow rays written here (ray casting against every shape, nearest hit), and
//! identities that must hold exactly (a lamp split into halves, a copy hidden behind its
//! twin, a scene without overlaps left bit-identical).
#![allow(clippy::unwrap_used, clippy::float_cmp)] // tests: loud failures; bit-identity is compared exactly

use steradian::DVec3;
use steradian::scene::Scene;

fn eval(text: &str) -> steradian::scene::Evaluation {
    Scene::from_toml_str(text).unwrap().evaluate().unwrap()
}

const RECEIVER: &str = "[receiver]\npoint = [0.05, 0.1, 0.0]\nnormal = [0.0, 0.0, 1.0]\n\n";

fn rect(table: &str, corner: [f64; 3], e0: [f64; 3], e1: [f64; 3], extra: &str) -> String {
    format!(
        "[[{table}]]\nshape = \"rectangle\"\ncorner = {corner:?}\nedges = [{e0:?}, {e1:?}]\n{extra}\n"
    )
}

/// Nearest hit distance along the ray P + t d of a rectangle (corner, e0, e1).
fn hit_rect(p: DVec3, d: DVec3, c: DVec3, e0: DVec3, e1: DVec3) -> Option<f64> {
    let n = e0.cross(e1);
    let den = n.dot(d);
    if den == 0.0 {
        return None;
    }
    let t = n.dot(c - p) / den;
    let x = p + t * d - c;
    let (u, v) = (
        x.dot(e0) / e0.length_squared(),
        x.dot(e1) / e1.length_squared(),
    );
    (t > 0.0 && (0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v)).then_some(t)
}

fn hit_sphere(p: DVec3, d: DVec3, c: DVec3, r: f64) -> Option<f64> {
    let oc = p - c;
    let b = oc.dot(d);
    let q = oc.length_squared() - r * r;
    let disc = b * b - q;
    (disc >= 0.0).then(|| -b - disc.sqrt()).filter(|t| *t > 0.0)
}

/// ∫ over the lamp (corner c, edges e0, e1, radiance 1) of cosθᵢ|cosθₒ|/r² V dA by a
/// midpoint grid of m × m, V from shadow rays against `blockers` (hit functions).
fn area_quadrature(
    p: DVec3,
    lamp: (DVec3, DVec3, DVec3),
    blockers: &[&dyn Fn(DVec3, DVec3) -> Option<f64>],
    m: u32,
) -> f64 {
    let (c, e0, e1) = lamp;
    let n = e0.cross(e1).normalize();
    let da = e0.cross(e1).length() / f64::from(m * m);
    let mut sum = 0.0;
    for i in 0..m {
        for j in 0..m {
            let x = c
                + e0 * ((f64::from(i) + 0.5) / f64::from(m))
                + e1 * ((f64::from(j) + 0.5) / f64::from(m));
            let v = x - p;
            let r = v.length();
            let d = v / r;
            if d.z <= 0.0 || blockers.iter().any(|h| h(p, d).is_some_and(|t| t < r)) {
                continue;
            }
            sum += d.z * n.dot(d).abs() / (r * r) * da;
        }
    }
    sum
}

#[test]
fn penumbra_matches_an_area_quadrature_with_shadow_rays() {
    // The unit-square lamp at z = 2 behind a tilted rectangle and a sphere.
    let (c, e0, e1) = (DVec3::new(-0.5, -0.5, 2.0), DVec3::X, DVec3::Y);
    let (oc, o0, o1) = (
        DVec3::new(0.0, -1.0, 1.0),
        DVec3::new(1.0, 0.0, 0.2),
        DVec3::new(0.0, 2.0, 0.0),
    );
    let (sc, sr) = (DVec3::new(-0.3, 0.2, 1.2), 0.15);
    let text = format!(
        "{RECEIVER}{}{}[[occluder]]\nshape = \"sphere\"\ncenter = [-0.3, 0.2, 1.2]\nradius = 0.15\n",
        rect("emitter", c.to_array(), e0.to_array(), e1.to_array(), ""),
        rect("occluder", oc.to_array(), o0.to_array(), o1.to_array(), ""),
    );
    let ev = eval(&text);
    assert!(ev.occlusion, "the lamp is hidden in part");
    let p = DVec3::new(0.05, 0.1, 0.0);
    let hr = |p: DVec3, d: DVec3| hit_rect(p, d, oc, o0, o1);
    let hs = |p: DVec3, d: DVec3| hit_sphere(p, d, sc, sr);
    let want = area_quadrature(p, (c, e0, e1), &[&hr, &hs], 1500);
    let got = ev.emitters[0].irradiance;
    assert!(
        (got - want).abs() < 2e-4 * want,
        "exact {got} vs quadrature {want}"
    );
    // The sphere's rim bounds the visible part: E⊥ along it is a closed form too.
    assert_eq!(ev.error_bound, 0.0, "closed forms");
    assert!(
        ev.emitters[0]
            .method
            .ends_with("visible-part-stokes-closed-form"),
        "{}",
        ev.emitters[0].method
    );
}

#[test]
fn interpenetrating_lamps_match_the_quadrature() {
    // Two 2 x 2 lamps crossing each other (planes z = 1 + x/4 and z = 1.1 − y/5).
    let (a, a0, a1) = (
        DVec3::new(-1.0, -1.0, 0.75),
        DVec3::new(2.0, 0.0, 0.5),
        DVec3::new(0.0, 2.0, 0.0),
    );
    let (b, b0, b1) = (
        DVec3::new(-1.0, -1.0, 1.3),
        DVec3::new(2.0, 0.0, 0.0),
        DVec3::new(0.0, 2.0, -0.4),
    );
    let text = format!(
        "{RECEIVER}{}{}",
        rect("emitter", a.to_array(), a0.to_array(), a1.to_array(), ""),
        rect("emitter", b.to_array(), b0.to_array(), b1.to_array(), ""),
    );
    let ev = eval(&text);
    let p = DVec3::new(0.05, 0.1, 0.0);
    let ha = |p: DVec3, d: DVec3| hit_rect(p, d, a, a0, a1);
    let hb = |p: DVec3, d: DVec3| hit_rect(p, d, b, b0, b1);
    let wa = area_quadrature(p, (a, a0, a1), &[&hb], 1500);
    let wb = area_quadrature(p, (b, b0, b1), &[&ha], 1500);
    for (got, want) in [
        (ev.emitters[0].irradiance, wa),
        (ev.emitters[1].irradiance, wb),
    ] {
        assert!(
            (got - want).abs() < 2e-4 * want,
            "exact {got} vs quadrature {want}"
        );
    }
}

#[test]
fn a_lamp_in_two_halves_behind_a_blocker_adds_up_to_the_whole() {
    // The halves share the edge x = 0.1 exactly; a blocker crosses both.
    let blocker = rect(
        "occluder",
        [-0.2, -0.6, 1.0],
        [0.5, 0.0, 0.1],
        [0.0, 0.9, 0.0],
        "",
    );
    let whole = format!(
        "{RECEIVER}{}{blocker}",
        rect(
            "emitter",
            [-0.5, -0.5, 2.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            ""
        )
    );
    let halves = format!(
        "{RECEIVER}{}{}{blocker}",
        rect(
            "emitter",
            [-0.5, -0.5, 2.0],
            [0.6, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            ""
        ),
        rect(
            "emitter",
            [0.1, -0.5, 2.0],
            [0.4, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            ""
        ),
    );
    let (w, h) = (eval(&whole), eval(&halves));
    let sum = h.emitters[0].irradiance + h.emitters[1].irradiance;
    let e = w.emitters[0].irradiance;
    assert!((sum - e).abs() < 1e-14 * e, "{sum} vs {e}");
    let sa = h.emitters[0].visible_solid_angle + h.emitters[1].visible_solid_angle;
    let want = w.emitters[0].visible_solid_angle;
    assert!((sa - want).abs() < 1e-13 * want, "{sa} vs {want}");
    assert!(
        e < w.emitters[0].unoccluded_irradiance,
        "the blocker hides some"
    );
    // Great-circle pieces only: Ω is a closed form, with no quadrature error to report.
    assert_eq!(w.emitters[0].visible_solid_angle_error, 0.0);
    assert_eq!(w.error_bound, 0.0);
}

#[test]
fn a_copy_just_behind_is_hidden_and_one_just_in_front_hides() {
    let lamp = |z: f64, l: f64| {
        rect(
            "emitter",
            [-0.5, -0.5, z],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            &format!("radiance = {l:?}"),
        )
    };
    let alone = eval(&format!("{RECEIVER}{}", lamp(1.0, 1.0))).irradiance;
    // The copy of radiance 2 a little farther is wholly hidden, whichever comes first.
    for text in [
        format!("{RECEIVER}{}{}", lamp(1.0, 1.0), lamp(1.0 + 1e-9, 2.0)),
        format!("{RECEIVER}{}{}", lamp(1.0 + 1e-9, 2.0), lamp(1.0, 1.0)),
    ] {
        let e = eval(&text).irradiance;
        assert!((e - alone).abs() < 1e-15 * alone, "{e} vs {alone}");
    }
    // A copy a little nearer hides the first wholly: E is its own (radiance 2).
    let e = eval(&format!(
        "{RECEIVER}{}{}",
        lamp(1.0, 1.0),
        lamp(1.0 - 1e-9, 2.0)
    ));
    assert_eq!(e.emitters[0].irradiance, 0.0, "far copy hidden");
    assert!(
        (e.irradiance - 2.0 * alone).abs() < 1e-8 * alone,
        "near copy"
    );
}

#[test]
fn scenes_without_overlap_keep_the_single_shape_values_bit_for_bit() {
    let a = rect(
        "emitter",
        [-0.5, -0.5, 1.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        "",
    );
    let b = "[[emitter]]\nshape = \"disk\"\ncenter = [3.0, 0.0, 1.0]\nnormal = [0.0, 0.0, 1.0]\nradius = 0.5\n";
    let c = "[[occluder]]\nshape = \"sphere\"\ncenter = [-3.0, 0.0, 1.0]\nradius = 0.5\n";
    let together = eval(&format!("{RECEIVER}{a}{b}{c}"));
    assert!(!together.occlusion, "nothing overlaps");
    let one = eval(&format!("{RECEIVER}{a}"));
    let two = eval(&format!("{RECEIVER}{b}"));
    assert_eq!(together.emitters[0], one.emitters[0], "rectangle unchanged");
    assert_eq!(
        together.emitters[1].irradiance, two.emitters[0].irradiance,
        "disk unchanged"
    );
    assert_eq!(together.error_bound, 0.0, "closed forms");
}
