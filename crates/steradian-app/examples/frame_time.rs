//! Instrumented run: the CPU time of one UI frame — layout (the app's `ui`), tessellation
//! and the wgpu buffer update that runs the sphere view's callback `prepare` — for each
//! lesson at 1280×800, on the software (or first) wgpu adapter, with the camera dragged
//! every frame so the view changes. Run in release:
//! `cargo run --release -p steradian-app --example frame_time`.

use eframe::egui;
use eframe::egui_wgpu;
use steradian_app::{Options, SteradianApp};
use web_time::Instant;

const FRAMES: usize = 300;

fn main() {
    let rs = egui_kittest::wgpu::create_render_state(
        egui_kittest::wgpu::default_wgpu_setup(),
        egui_wgpu::RendererOptions::default(),
    );
    println!("adapter: {}", rs.adapter.get_info().name);
    let mut ids: Vec<&str> = steradian_app::lessons::registry()
        .iter()
        .map(|l| l.id())
        .collect();
    ids.push("solid_angle+points");
    for name in ids {
        let (id, with_points) = match name.split_once('+') {
            Some((id, _)) => (id, true),
            None => (name, false),
        };
        let ctx = egui::Context::default();
        let mut cc = eframe::CreationContext::_new_kittest(ctx.clone());
        cc.wgpu_render_state = Some(rs.clone());
        let mut frame = eframe::Frame::_new_kittest();
        let options = Options {
            lesson: Some(id.to_owned()),
            fresh: true,
            ..Options::default()
        };
        let mut app = SteradianApp::new(&cc, options);
        if with_points && let Some(l) = app.lesson_as::<steradian_app::lessons::SolidAngle>() {
            l.show_points = true;
        }
        let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 800.0));
        let mut times = Vec::with_capacity(FRAMES);
        for i in 0..FRAMES {
            // A drag across the central view: press, move, release.
            let x = 500.0 + (i % 100) as f32 * 2.0;
            let pos = egui::pos2(x, 400.0);
            let mut events = vec![egui::Event::PointerMoved(pos)];
            if i % 100 == 1 {
                events.push(egui::Event::PointerButton {
                    pos,
                    button: egui::PointerButton::Primary,
                    pressed: true,
                    modifiers: egui::Modifiers::NONE,
                });
            }
            if i % 100 == 99 {
                events.push(egui::Event::PointerButton {
                    pos,
                    button: egui::PointerButton::Primary,
                    pressed: false,
                    modifiers: egui::Modifiers::NONE,
                });
            }
            let input = egui::RawInput {
                screen_rect: Some(screen),
                time: Some(i as f64 / 60.0),
                events,
                ..Default::default()
            };
            let t0 = Instant::now();
            let out = ctx.run_ui(input, |ui| eframe::App::ui(&mut app, ui, &mut frame));
            let prims = ctx.tessellate(out.shapes, out.pixels_per_point);
            let mut encoder = rs
                .device
                .create_command_encoder(&egui_wgpu::wgpu::CommandEncoderDescriptor::default());
            let desc = egui_wgpu::ScreenDescriptor {
                size_in_pixels: [1280, 800],
                pixels_per_point: out.pixels_per_point,
            };
            let mut cbs = {
                let mut r = rs.renderer.write();
                for (tid, deltas) in &out.textures_delta.set {
                    for delta in deltas {
                        r.update_texture(&rs.device, &rs.queue, *tid, delta);
                    }
                }
                r.update_buffers(&rs.device, &rs.queue, &mut encoder, &prims, &desc)
            };
            let dt = t0.elapsed().as_secs_f64();
            cbs.push(encoder.finish());
            rs.queue.submit(cbs);
            if i > 10 {
                times.push(dt);
            }
        }
        let times = steradian_app::lessons::common::sorted(&times);
        let mean = times.iter().sum::<f64>() / times.len() as f64;
        let q = |p: f64| steradian_app::lessons::common::percentile(&times, p).unwrap_or(0.0) * 1e3;
        println!(
            "{name:20} layout+tessellate+prepare: mean {:.3} ms, median {:.3} ms, p95 {:.3} ms, max {:.3} ms",
            mean * 1e3,
            q(0.5),
            q(0.95),
            q(1.0)
        );
    }
}
