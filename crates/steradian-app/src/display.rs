//! The desktop binary's event loop: eframe on a winit loop of our own, so that the
//! window size asked for with `--size` is checked against the monitors before any window
//! is created, and eframe's start-up errors (reported through `log`) reach stderr.

use eframe::UserEvent;
use std::sync::atomic::{AtomicBool, Ordering};
use winit::application::ApplicationHandler;
use winit::event_loop::{ActiveEventLoop, EventLoop};

/// Set when eframe logged an error (a failed start: no GPU adapter, no surface).
static FAILED: AtomicBool = AtomicBool::new(false);

/// Prints error records to stderr as `steradian-app: …` and remembers eframe's.
struct ErrorLog;

impl log::Log for ErrorLog {
    fn enabled(&self, metadata: &log::Metadata<'_>) -> bool {
        metadata.level() <= log::Level::Error
    }

    fn log(&self, record: &log::Record<'_>) {
        if self.enabled(record.metadata()) {
            eprintln!("steradian-app: {}", record.args());
            if record.target().starts_with("eframe") {
                FAILED.store(true, Ordering::Relaxed);
            }
        }
    }

    fn flush(&self) {}
}

/// Whether a window of `size` logical points fits one of the monitors `monitors`
/// ((width, height) in physical pixels, scale factor): `Err` with the `--size` line
/// naming the largest monitor when none is big enough; `Ok` when no monitor is known
/// (nothing to check against).
///
/// # Errors
/// `--size: WxH is larger than any display (the largest is MxN pixels)`.
pub fn check_size(size: [f32; 2], monitors: &[((u32, u32), f64)]) -> Result<(), String> {
    if monitors.is_empty() {
        return Ok(());
    }
    let fits = monitors.iter().any(|&((w, h), scale)| {
        f64::from(size[0]) * scale <= f64::from(w) && f64::from(size[1]) * scale <= f64::from(h)
    });
    if fits {
        return Ok(());
    }
    let ((w, h), _) = monitors
        .iter()
        .copied()
        .max_by_key(|((w, h), _)| u64::from(*w) * u64::from(*h))
        .unwrap_or(((0, 0), 1.0));
    Err(format!(
        "--size: {}x{} is larger than any display (the largest is {w}x{h} pixels)",
        size[0], size[1]
    ))
}

/// eframe's application with the size check in front of its first `resumed`, which is
/// where eframe creates its window.
struct Guarded<'a> {
    app: eframe::EframeWinitApplication<'a>,
    size: [f32; 2],
    checked: bool,
    refused: Option<String>,
}

impl ApplicationHandler<UserEvent> for Guarded<'_> {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if !self.checked {
            self.checked = true;
            let monitors: Vec<((u32, u32), f64)> = event_loop
                .available_monitors()
                .map(|m| ((m.size().width, m.size().height), m.scale_factor()))
                .collect();
            if let Err(e) = check_size(self.size, &monitors) {
                self.refused = Some(e);
                event_loop.exit();
                return;
            }
        }
        if self.refused.is_none() {
            self.app.resumed(event_loop);
        }
    }

    fn window_event(
        &mut self,
        event_loop: &ActiveEventLoop,
        window_id: winit::window::WindowId,
        event: winit::event::WindowEvent,
    ) {
        self.app.window_event(event_loop, window_id, event);
    }

    fn new_events(&mut self, event_loop: &ActiveEventLoop, cause: winit::event::StartCause) {
        if self.refused.is_none() {
            self.app.new_events(event_loop, cause);
        }
    }

    fn user_event(&mut self, event_loop: &ActiveEventLoop, event: UserEvent) {
        self.app.user_event(event_loop, event);
    }

    fn device_event(
        &mut self,
        event_loop: &ActiveEventLoop,
        device_id: winit::event::DeviceId,
        event: winit::event::DeviceEvent,
    ) {
        self.app.device_event(event_loop, device_id, event);
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        if self.refused.is_none() {
            self.app.about_to_wait(event_loop);
        }
    }

    fn suspended(&mut self, event_loop: &ActiveEventLoop) {
        self.app.suspended(event_loop);
    }

    fn exiting(&mut self, event_loop: &ActiveEventLoop) {
        if self.refused.is_none() {
            self.app.exiting(event_loop);
        }
    }

    fn memory_warning(&mut self, event_loop: &ActiveEventLoop) {
        self.app.memory_warning(event_loop);
    }
}

/// Runs the app in a window of `size` logical points: exit status 2 with one `--size`
/// line when no monitor can show it (before any window exists), 1 when the event loop
/// or eframe cannot start (with the reason on stderr), else 0.
pub fn run(
    native: eframe::NativeOptions,
    size: [f32; 2],
    creator: eframe::AppCreator<'_>,
) -> std::process::ExitCode {
    // Only the first logger counts; a second `run` in one process keeps it.
    if log::set_logger(&ErrorLog).is_ok() {
        log::set_max_level(log::LevelFilter::Error);
    }
    let event_loop = match EventLoop::<UserEvent>::with_user_event().build() {
        Ok(l) => l,
        Err(e) => {
            eprintln!("steradian-app: {e}");
            return std::process::ExitCode::FAILURE;
        }
    };
    let app = eframe::create_native(steradian_app::APP_NAME, native, creator, &event_loop);
    let mut guarded = Guarded {
        app,
        size,
        checked: false,
        refused: None,
    };
    if let Err(e) = event_loop.run_app(&mut guarded) {
        eprintln!("steradian-app: {e}");
        return std::process::ExitCode::FAILURE;
    }
    if let Some(e) = guarded.refused {
        eprintln!("{e}");
        return std::process::ExitCode::from(2);
    }
    if FAILED.load(Ordering::Relaxed) {
        return std::process::ExitCode::FAILURE;
    }
    std::process::ExitCode::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::check_size;

    #[test]
    fn a_window_must_fit_some_monitor_in_physical_pixels() {
        let hd = ((1920, 1080), 1.0);
        let hidpi = ((2560, 1600), 2.0); // 1280 × 800 points
        assert_eq!(check_size([1920.0, 1080.0], &[hd]), Ok(()));
        assert_eq!(check_size([1280.0, 800.0], &[hidpi]), Ok(()));
        // 1300 points at scale 2 are 2600 pixels: wider than the 2560 of the HiDPI panel,
        // but the 1920-pixel monitor at scale 1 takes it.
        assert!(check_size([1300.0, 800.0], &[hidpi]).is_err());
        assert_eq!(check_size([1300.0, 800.0], &[hidpi, hd]), Ok(()));
        let e = check_size([4000.0, 3000.0], &[hd, hidpi]).expect_err("too big");
        assert_eq!(
            e,
            "--size: 4000x3000 is larger than any display (the largest is 2560x1600 pixels)"
        );
        // No monitor reported (some Wayland set-ups): nothing to check against.
        assert_eq!(check_size([16384.0, 16384.0], &[]), Ok(()));
    }
}
