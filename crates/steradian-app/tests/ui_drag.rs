//! UI tests of dragging in the 3-D sphere view: a drag that starts on a handle moves what
//! the handle stands for (the body, P, the lamp) and keeps it under the pointer, leaves the
//! camera where it was, and the readouts follow with the core's values at the new place;
//! a drag that starts off the handles turns the camera and moves nothing.

#![allow(clippy::float_cmp)] // "did not move" is bit-for-bit: a value left alone is unchanged

mod common;
use common as gpu;

use eframe::egui;
use egui_kittest::Harness;
use glam::DVec3;
use steradian_app::format::readout_text;
use steradian_app::lessons;
use steradian_app::{Options, SteradianApp};

use gpu::assert_label;

fn harness(test: &str, lesson: &str) -> Option<Harness<'static, SteradianApp>> {
    gpu::app_with(
        test,
        Options {
            lesson: Some(lesson.to_owned()),
            fresh: true,
            step: Some(3),
            ..Options::default()
        },
    )
}

/// Presses at `from`, moves to `to` in `steps` moves (a frame each) and, before letting
/// go, returns after the last move (the handle still held).
fn drag_and_hold(h: &mut Harness<'_, SteradianApp>, from: egui::Pos2, to: egui::Pos2) {
    h.hover_at(from);
    h.step();
    h.drag_at(from);
    h.step();
    let steps = 8;
    for k in 1..=steps {
        let t = k as f32 / steps as f32;
        h.hover_at(from + t * (to - from));
        h.step();
    }
    h.step();
}

/// A whole drag: [`drag_and_hold`], then let go at `to` and let the frame settle.
fn drag(h: &mut Harness<'_, SteradianApp>, from: egui::Pos2, to: egui::Pos2) {
    drag_and_hold(h, from, to);
    h.drop_at(to);
    h.run();
}

fn solid_angle<'a>(h: &'a mut Harness<'_, SteradianApp>) -> &'a mut lessons::SolidAngle {
    h.state_mut()
        .lesson_as::<lessons::SolidAngle>()
        .expect("lesson 2 is SolidAngle")
}

#[test]
fn dragging_the_body_moves_it_under_the_pointer_and_omega_follows() {
    let Some(mut h) = harness("drag_body", "solid_angle") else {
        return;
    };
    let before = solid_angle(&mut h).clone();
    let from = before.handles_on_screen[0];
    let to = from + egui::vec2(-90.0, 40.0);
    drag_and_hold(&mut h, from, to);
    let held = solid_angle(&mut h).clone();
    assert_eq!(
        held.camera.yaw, before.camera.yaw,
        "the camera did not turn"
    );
    assert_eq!(
        held.camera.pitch, before.camera.pitch,
        "the camera did not tilt"
    );
    assert_eq!(held.p, before.p, "P stayed");
    let moved = DVec3::from_array(held.emitter.center) - DVec3::from_array(before.emitter.center);
    assert!(moved.length() > 0.1, "the body moved ({moved:?})");
    assert!(
        held.handles_on_screen[0].distance(to) < 1.5,
        "the body's handle is under the pointer: {:?} vs {to:?}",
        held.handles_on_screen[0]
    );
    h.drop_at(to);
    h.run();
    let after = solid_angle(&mut h).clone();
    assert_eq!(
        after.emitter.center, held.emitter.center,
        "letting go keeps it"
    );
    let omega = steradian::solid_angle::of_shape(
        DVec3::from_array(after.p),
        &after.shape().expect("a valid shape"),
    );
    let old = before.omega().expect("valid");
    assert!(
        (omega.clone().expect("valid") - old).abs() > 1e-3,
        "ω changed with the move"
    );
    assert_label(&h, &readout_text("ω", &omega, "ср"));
}

#[test]
fn dragging_p_moves_p_and_a_drag_elsewhere_turns_the_camera() {
    let Some(mut h) = harness("drag_p", "solid_angle") else {
        return;
    };
    let before = solid_angle(&mut h).clone();
    let from = before.handles_on_screen[1];
    let to = from + egui::vec2(60.0, 30.0);
    drag(&mut h, from, to);
    let after = solid_angle(&mut h).clone();
    assert_ne!(after.p, before.p, "P moved");
    assert_eq!(
        after.emitter.center, before.emitter.center,
        "the body stayed"
    );
    let omega = steradian::solid_angle::of_shape(
        DVec3::from_array(after.p),
        &after.shape().expect("a valid shape"),
    );
    assert_label(&h, &readout_text("ω", &omega, "ср"));

    // Far from both handles a drag turns the camera and moves nothing.
    let handles = after.handles_on_screen.clone();
    let off = handles[1] + egui::vec2(0.0, 120.0);
    assert!(
        handles.iter().all(|s| s.distance(off) > 40.0),
        "the press is off the handles"
    );
    drag(&mut h, off, off + egui::vec2(80.0, 0.0));
    let turned = solid_angle(&mut h).clone();
    assert_ne!(turned.camera.yaw, after.camera.yaw, "the camera turned");
    assert_eq!(turned.p, after.p, "P stayed");
    assert_eq!(
        turned.emitter.center, after.emitter.center,
        "the body stayed"
    );
}

#[test]
fn dragging_the_lamp_of_the_irradiance_lesson_moves_it_and_the_exact_e_follows() {
    let Some(mut h) = harness("drag_lamp", "irradiance") else {
        return;
    };
    let lesson = |h: &mut Harness<'_, SteradianApp>| {
        h.state_mut()
            .lesson_as::<lessons::Irradiance>()
            .expect("the irradiance lesson is open")
            .settings
            .clone()
    };
    let before = lesson(&mut h);
    let from = h
        .state_mut()
        .lesson_as::<lessons::Irradiance>()
        .expect("open")
        .handles_on_screen[0];
    let to = from + egui::vec2(120.0, 10.0);
    drag(&mut h, from, to);
    let after = lesson(&mut h);
    let offset = DVec3::from_array(after.light_offset);
    assert!(offset.length() > 0.1, "the lamp moved ({offset:?})");
    assert_eq!(after.tilt_deg, before.tilt_deg, "nothing else changed");
    // The lamp by hand: the lesson's 1.5 × 1 rectangle centred 2 above p, moved by the
    // offset; the core's E of it under the lesson's uniform sky (L0 = 0.2).
    let c = DVec3::new(0.0, 0.0, 2.0) + offset;
    let lamp = steradian::geometry::Rectangle::new(
        c - DVec3::new(0.75, -0.5, 0.0),
        [1.5 * DVec3::X, DVec3::NEG_Y],
    )
    .expect("a valid rectangle");
    let scene = steradian::scene::Scene::new(
        steradian::geometry::Receiver::new(DVec3::ZERO, DVec3::Z).expect("receiver"),
        Some(
            steradian::radiometry::Sky::new(steradian::radiometry::SkyModel::Uniform, 0.2)
                .expect("sky"),
        ),
        vec![
            steradian::radiometry::Emitter::new(
                steradian::geometry::Shape::Rectangle(lamp),
                1.0,
                true,
            )
            .expect("lamp"),
        ],
    )
    .expect("scene");
    let exact = scene.evaluate().map(|e| e.irradiance);
    let old = before
        .scene()
        .and_then(|s| s.evaluate())
        .map(|e| e.irradiance)
        .expect("valid");
    assert!(
        (exact.clone().expect("valid") - old).abs() > 1e-3,
        "E changed with the move"
    );
    assert_label(&h, &readout_text("точное E", &exact, "Вт/м²"));
}

#[test]
fn dragging_the_small_patch_up_sets_its_distance_and_the_readouts_follow() {
    let Some(mut h) = harness("drag_patch", "small_patch") else {
        return;
    };
    let get = |h: &mut Harness<'_, SteradianApp>| {
        h.state_mut()
            .lesson_as::<lessons::SmallPatch>()
            .expect("lesson 3 is SmallPatch")
            .clone()
    };
    let before = get(&mut h);
    let from = before.handles_on_screen[0];
    // Up the screen is farther along +Z (the camera looks down on the square).
    let to = from + egui::vec2(0.0, -60.0);
    drag(&mut h, from, to);
    let after = get(&mut h);
    assert!(
        after.distance > before.distance + 0.1,
        "r grew: {} -> {}",
        before.distance,
        after.distance
    );
    assert_eq!(after.side, before.side, "the side stayed");
    let exact =
        steradian::patch::square_patch(after.side, after.distance, after.tilt_deg.to_radians())
            .map(|p| p.exact);
    assert_label(&h, &readout_text("ω точно", &exact, "ср"));
}

#[test]
fn dragging_the_footprints_plane_sets_r_and_its_normal_sets_theta() {
    let Some(mut h) = harness("drag_footprint", "footprint") else {
        return;
    };
    let get = |h: &mut Harness<'_, SteradianApp>| {
        h.state_mut()
            .lesson_as::<lessons::Footprint>()
            .expect("lesson 4 is Footprint")
            .clone()
    };
    // The core's dA = r² dω / cosθ for the lesson's state, as the readout must show it.
    let area = |f: &lessons::Footprint| {
        let aperture =
            steradian::geometry::Disk::new(DVec3::Z, DVec3::Z, f.half_angle_deg.to_radians().tan())
                .expect("aperture");
        let domega = steradian::solid_angle::disk(DVec3::ZERO, &aperture).expect("dω");
        steradian::patch::footprint_area(domega, f.distance, f.tilt_deg.to_radians().cos())
    };
    let before = get(&mut h);
    assert_eq!(before.handles_on_screen.len(), 2, "centre and normal");
    // Up the screen is farther along the axis.
    let from = before.handles_on_screen[0];
    drag(&mut h, from, from + egui::vec2(0.0, -50.0));
    let moved = get(&mut h);
    assert!(moved.distance > before.distance + 0.1, "r grew");
    assert_eq!(moved.tilt_deg, before.tilt_deg, "θ stayed");
    assert_eq!(moved.camera.yaw, before.camera.yaw, "the camera stayed");
    assert_label(&h, &readout_text("dA", &area(&moved), ""));
    // The normal's tip, dragged across, turns the plane.
    let tip = moved.handles_on_screen[1];
    let to = tip + egui::vec2(70.0, 0.0);
    drag(&mut h, tip, to);
    let turned = get(&mut h);
    assert!(
        (turned.tilt_deg - moved.tilt_deg).abs() > 2.0,
        "θ changed: {} -> {}",
        moved.tilt_deg,
        turned.tilt_deg
    );
    assert_eq!(turned.distance, moved.distance, "r stayed");
    assert_label(&h, &readout_text("dA", &area(&turned), ""));
}

#[test]
fn dragging_the_spherical_patchs_corners_moves_it_and_sizes_it() {
    let Some(mut h) = harness("drag_spherical_patch", "spherical_patch") else {
        return;
    };
    let get = |h: &mut Harness<'_, SteradianApp>| {
        h.state_mut()
            .lesson_as::<lessons::SphericalPatch>()
            .expect("lesson 5 is SphericalPatch")
            .clone()
    };
    // The exact area by hand: (cos θ − cos(θ + dθ))·dφ.
    let exact = |p: &lessons::SphericalPatch| {
        let (t0, t1) = (
            p.theta_deg.to_radians(),
            (p.theta_deg + p.dtheta_deg).to_radians(),
        );
        (t0.cos() - t1.cos()) * p.dphi_deg.to_radians()
    };
    let shown = |p: &lessons::SphericalPatch| p.patch().map(|q| q.exact);
    let before = get(&mut h);
    assert_eq!(before.handles_on_screen.len(), 2, "two corners");
    let from = before.handles_on_screen[0];
    let to = from + egui::vec2(-40.0, 30.0);
    drag(&mut h, from, to);
    let moved = get(&mut h);
    assert!(
        (moved.theta_deg - before.theta_deg).abs() + (moved.phi_deg - before.phi_deg).abs() > 2.0,
        "the corner moved: ({}, {}) -> ({}, {})",
        before.theta_deg,
        before.phi_deg,
        moved.theta_deg,
        moved.phi_deg
    );
    assert_eq!(
        (moved.dtheta_deg, moved.dphi_deg),
        (before.dtheta_deg, before.dphi_deg),
        "the size stayed"
    );
    let area = shown(&moved).expect("valid");
    assert!((area - exact(&moved)).abs() < 1e-12, "{area} vs by hand");
    assert_label(&h, &readout_text("площадь точно", &Ok(area), "ср"));
    // The opposite corner sizes the patch and leaves (θ, φ).
    let far = moved.handles_on_screen[1];
    let to = far + egui::vec2(35.0, 25.0);
    drag(&mut h, far, to);
    let sized = get(&mut h);
    assert_eq!(
        (sized.theta_deg, sized.phi_deg),
        (moved.theta_deg, moved.phi_deg),
        "the corner (θ, φ) stayed"
    );
    assert!(
        (sized.dtheta_deg - moved.dtheta_deg).abs() + (sized.dphi_deg - moved.dphi_deg).abs() > 1.0,
        "the size changed"
    );
    let area = shown(&sized).expect("valid");
    assert!((area - exact(&sized)).abs() < 1e-12, "{area} vs by hand");
    assert_label(&h, &readout_text("площадь точно", &Ok(area), "ср"));
}
