//! Shared helper of the UI tests: a wgpu render state on a software or hardware adapter.
//! With `CI=true` a missing adapter fails the test; elsewhere the test is skipped with
//! a printed reason.

use eframe::egui_wgpu;

/// A fresh render state, or `None` (after printing why) when no adapter is available
/// outside CI.
///
/// # Panics
/// When `CI=true` and no adapter can be created.
#[must_use]
pub fn render_state(test: &str) -> Option<egui_wgpu::RenderState> {
    let made = std::panic::catch_unwind(|| {
        egui_kittest::wgpu::create_render_state(
            egui_kittest::wgpu::default_wgpu_setup(),
            egui_wgpu::RendererOptions::PREDICTABLE,
        )
    });
    if let Ok(rs) = made {
        return Some(rs);
    }
    let ci = std::env::var("CI").is_ok_and(|v| v == "true");
    assert!(
        !ci,
        "{test}: no wgpu adapter (CI=true requires one: install mesa-vulkan-drivers)"
    );
    eprintln!("{test}: SKIPPED, no wgpu adapter (install mesa-vulkan-drivers for lavapipe)");
    None
}
