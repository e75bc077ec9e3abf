//! The `steradian-app` binary as a user runs it, with a temporary HOME and data folder:
//! bad `--size` / `--lang` / `--scale` exit 2 with one line before any window; under
//! Xvfb (software Vulkan), a scripted screenshot exits by itself with the right status,
//! and `--fresh`, a damaged state file and `--lang` / `--scale` leave the saved file as
//! it was.

// Only the skip helper is used here.
#[allow(dead_code)]
mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const BIN: &str = env!("CARGO_BIN_EXE_steradian-app");

/// A temporary HOME with its data and runtime folders, removed on drop.
struct Home(PathBuf);

impl Home {
    fn new(name: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("steradian-app-bin-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        for sub in ["data/steradian", "run"] {
            std::fs::create_dir_all(dir.join(sub)).expect("temporary folders");
        }
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt as _;
            let _ =
                std::fs::set_permissions(dir.join("run"), std::fs::Permissions::from_mode(0o700));
        }
        Self(dir)
    }

    fn state(&self) -> PathBuf {
        self.0.join("data/steradian/app.ron")
    }

    fn command(&self, display: Option<&str>, args: &[&str]) -> Command {
        let mut c = Command::new(BIN);
        c.args(args)
            .env("HOME", &self.0)
            .env("XDG_DATA_HOME", self.0.join("data"))
            .env("XDG_RUNTIME_DIR", self.0.join("run"))
            .env_remove("WAYLAND_DISPLAY")
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        match display {
            Some(d) => c.env("DISPLAY", d),
            None => c.env_remove("DISPLAY"),
        };
        c
    }
}

impl Drop for Home {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Runs to the end, or kills the app after `limit` (a safety net: the test then fails).
fn run_with_limit(mut c: Command, limit: Duration) -> Output {
    let mut child = c.spawn().expect("the app starts");
    let start = Instant::now();
    loop {
        if child.try_wait().expect("wait").is_some() {
            return child.wait_with_output().expect("output");
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let out = child.wait_with_output().expect("output");
            panic!(
                "the app did not exit within {limit:?}; stderr:\n{}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn stderr_lines(out: &Output) -> Vec<String> {
    String::from_utf8_lossy(&out.stderr)
        .lines()
        .map(str::to_owned)
        .collect()
}

#[test]
fn bad_sizes_lang_and_scale_exit_2_with_one_line_before_any_window() {
    let home = Home::new("args");
    let cases: &[(&[&str], &str)] = &[
        (&["--size", "0x0"], "--size: expected WIDTHxHEIGHT"),
        (&["--size", "-5x-5"], "--size: expected WIDTHxHEIGHT"),
        (&["--size", "NaNxinf"], "--size: expected WIDTHxHEIGHT"),
        (&["--size", "20000x800"], "--size: expected WIDTHxHEIGHT"),
        (&["--size", "1280"], "--size: expected WIDTHxHEIGHT"),
        (&["--lang", "klingon"], "--lang: expected ru or en"),
        (&["--export-dir"], "--export-dir: needs a value"),
        (
            &["--preset", "nope"],
            "--preset: unknown preset \"nope\" (expected one of blocker",
        ),
        (
            &["--scale", "0"],
            "--scale: expected a number from 0.5 to 4",
        ),
        (
            &["--scale", "NaN"],
            "--scale: expected a number from 0.5 to 4",
        ),
        (
            &["--scale", "1e9"],
            "--scale: expected a number from 0.5 to 4",
        ),
    ];
    for (args, start) in cases {
        // No DISPLAY: were a window attempted, winit would fail with another message.
        let out = run_with_limit(home.command(None, args), Duration::from_secs(30));
        let lines = stderr_lines(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: exit 2 ({lines:?})");
        assert_eq!(lines.len(), 1, "{args:?}: one line: {lines:?}");
        assert!(
            lines[0].starts_with(start),
            "{args:?}: {lines:?} starts with {start:?}"
        );
    }
    assert!(!home.state().exists(), "nothing written");
}

/// An Xvfb server on a free display (`-displayfd`), stopped on drop.
struct Xvfb(std::process::Child, String);

impl Xvfb {
    /// A server, or `None` (a recorded skip outside CI) where Xvfb or software Vulkan is missing.
    fn start(test: &str) -> Option<Self> {
        let has_vulkan = std::fs::read_dir("/usr/share/vulkan/icd.d").is_ok_and(|d| d.count() > 0);
        if !has_vulkan {
            common::skip(test, "no Vulkan driver (install mesa-vulkan-drivers)");
            return None;
        }
        let Ok(mut child) = Command::new("Xvfb")
            .args([
                "-displayfd",
                "1",
                "-screen",
                "0",
                "1280x800x24",
                "-nolisten",
                "tcp",
            ])
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
        else {
            common::skip(test, "no Xvfb (install xvfb)");
            return None;
        };
        let mut line = String::new();
        let stdout = child.stdout.take().expect("piped");
        let read = std::io::BufRead::read_line(&mut std::io::BufReader::new(stdout), &mut line);
        assert!(
            read.is_ok_and(|n| n > 0),
            "{test}: Xvfb printed its display"
        );
        Some(Self(child, format!(":{}", line.trim())))
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

const LIMIT: Duration = Duration::from_mins(4);

#[test]
fn a_size_larger_than_the_display_exits_2_before_any_window() {
    let Some(x) = Xvfb::start("a_size_larger_than_the_display_exits_2_before_any_window") else {
        return;
    };
    let home = Home::new("too-big");
    // The server's one screen is 1280 × 800 pixels at scale 1.
    for (size, want) in [
        (
            "1281x800",
            "--size: 1281x800 is larger than any display (the largest is 1280x800 pixels)",
        ),
        (
            "4000x3000",
            "--size: 4000x3000 is larger than any display (the largest is 1280x800 pixels)",
        ),
    ] {
        let png = home.0.join("never.png");
        let png_arg = png.to_string_lossy().into_owned();
        let args = [
            "--size",
            size,
            "--screenshot",
            &png_arg,
            "--exit-after-frames",
            "5",
        ];
        let out = run_with_limit(home.command(Some(&x.1), &args), Duration::from_mins(1));
        let lines = stderr_lines(&out);
        assert_eq!(out.status.code(), Some(2), "{size}: exit 2 ({lines:?})");
        assert_eq!(lines, [want], "{size}: one line");
        assert!(!png.exists(), "{size}: no frame was drawn");
        assert!(!home.state().exists(), "{size}: nothing saved");
    }
}

#[test]
fn a_scripted_screenshot_exits_by_itself_with_the_status_of_the_write() {
    let Some(x) = Xvfb::start("a_scripted_screenshot_exits_by_itself_with_the_status_of_the_write")
    else {
        return;
    };
    let home = Home::new("shot");
    let png = home.0.join("shot.png");
    let png_arg = png.to_string_lossy().into_owned();
    let args = [
        "--fresh",
        "--lesson",
        "solid_angle",
        "--size",
        "640x400",
        "--screenshot",
        &png_arg,
        "--exit-after-frames",
        "5",
    ];
    let out = run_with_limit(home.command(Some(&x.1), &args), LIMIT);
    assert_eq!(
        out.status.code(),
        Some(0),
        "exit 0: {:?}",
        stderr_lines(&out)
    );
    let bytes = std::fs::read(&png).expect("the PNG is written");
    assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "a PNG file");

    // A missing folder, and no permission: sysfs refuses new files even to root (a
    // read-only folder would not stop root).
    let mut refused = vec![home.0.join("no/such/folder/shot.png")];
    let denied = std::path::PathBuf::from("/sys/steradian-shot.png");
    if std::fs::write(&denied, b"probe").is_err() {
        refused.push(denied);
    } else {
        // Not a sysfs here (a plain folder): no folder refuses root, so no such case.
        let _ = std::fs::remove_file(&denied);
    }
    for missing in refused {
        let missing_arg = missing.to_string_lossy().into_owned();
        let args = [
            "--fresh",
            "--size",
            "640x400",
            "--screenshot",
            &missing_arg,
            "--exit-after-frames",
            "5",
        ];
        let out = run_with_limit(home.command(Some(&x.1), &args), LIMIT);
        let lines = stderr_lines(&out);
        assert_ne!(
            out.status.code(),
            Some(0),
            "a failed write is a failure: {lines:?}"
        );
        let about: Vec<_> = lines
            .iter()
            .filter(|l| l.contains("--screenshot"))
            .collect();
        assert_eq!(about.len(), 1, "one line names the screenshot: {lines:?}");
        assert!(
            about[0].contains(&missing_arg),
            "it names the path: {about:?}"
        );
        assert!(!missing.exists(), "nothing written");
    }
    assert!(!home.state().exists(), "--fresh writes no state");
}

/// A saved state: English, scale 1.3, the footprint lesson.
fn saved_state() -> Vec<u8> {
    let mut kv = std::collections::BTreeMap::new();
    kv.insert(
        "settings".to_owned(),
        r#"(lang:En,zoom:1.3,lesson:"footprint",steps:{},export_dir:".")"#.to_owned(),
    );
    ron::ser::to_string_pretty(&kv, ron::ser::PrettyConfig::default())
        .expect("encodes")
        .into_bytes()
}

fn run_on_state(x: &Xvfb, home: &Home, bytes: &[u8], args: &[&str]) -> Vec<String> {
    std::fs::write(home.state(), bytes).expect("write the state");
    let mut all = vec!["--size", "640x400", "--exit-after-frames", "10"];
    all.extend_from_slice(args);
    let out = run_with_limit(home.command(Some(&x.1), &all), LIMIT);
    let lines = stderr_lines(&out);
    assert_eq!(out.status.code(), Some(0), "{args:?}: exit 0 ({lines:?})");
    assert_eq!(
        std::fs::read(home.state()).expect("the state file is still there"),
        bytes,
        "{args:?}: the saved state is left byte for byte"
    );
    lines
}

#[test]
fn fresh_damaged_and_overridden_runs_leave_the_saved_state_as_it_was() {
    let Some(x) = Xvfb::start("fresh_damaged_and_overridden_runs_leave_the_saved_state_as_it_was")
    else {
        return;
    };
    let home = Home::new("state");
    let saved = saved_state();
    run_on_state(&x, &home, &saved, &["--fresh"]);
    run_on_state(
        &x,
        &home,
        &saved,
        &["--lang", "ru", "--scale", "1.6", "--lesson", "footprint"],
    );
    let damaged = b"{\n    \"settings\": \"(lang:Klingon,zoom:1.3)\",\n    garbage\n";
    let lines = run_on_state(&x, &home, damaged, &[]);
    assert!(
        lines
            .iter()
            .any(|l| l.contains("saved state") && l.contains("app.ron")),
        "stderr says what could not be read: {lines:?}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.contains("settings") && l.contains("lang")),
        "stderr names the unreadable field: {lines:?}"
    );
    assert!(
        !home.0.join("data/steradian/app.ron.bak").exists(),
        "no copy without a change"
    );
    check_no_stray(&home.0.join("data/steradian"));
}

/// No temporary file is left next to the state file.
fn check_no_stray(dir: &Path) {
    let names: Vec<String> = std::fs::read_dir(dir)
        .expect("folder")
        .filter_map(Result::ok)
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(
        names,
        vec!["app.ron".to_owned()],
        "only the state file: {names:?}"
    );
}

#[test]
fn a_skip_is_recorded_for_the_summary_and_fails_in_ci() {
    let home = Home::new("skiplog");
    let log = home.0.join("skips.log");
    common::record_skip("here", "no adapter", false, Some(&log));
    common::record_skip("here", "no adapter", false, Some(&log));
    let text = std::fs::read_to_string(&log).expect("the log is written");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 2, "one line per skip: {text:?}");
    assert!(
        lines[0].ends_with("a_skip_is_recorded_for_the_summary_and_fails_in_ci: no adapter"),
        "the line names the test: {text:?}"
    );
    let in_ci =
        std::panic::catch_unwind(|| common::record_skip("here", "no adapter", true, Some(&log)));
    assert!(in_ci.is_err(), "CI=true fails the test instead");
    assert_eq!(
        std::fs::read_to_string(&log).expect("log").lines().count(),
        2,
        "a failure in CI is not recorded as a skip"
    );
}
