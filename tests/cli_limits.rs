//! End-to-end tests of what the `steradian` command refuses or bounds: thread counts,
//! sample counts of quadrature rules, total work, scene files that are not small regular
//! files, unmeasured efficiencies, control characters from scene files, a closed stdout,
//! long numbers in messages, estimators a scene rules out, and the scripts' wasm target.
#![allow(clippy::unwrap_used)] // tests: unexpected output should fail loudly

mod common;

use common::{Run, repo_root, scene_file, scenes_dir};
use serde_json::Value;
use std::ffi::OsStr;
use std::io::Read as _;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use steradian::scene::{MAX_SCENE_BYTES, Scene};

const HEAD: &str = "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n";

/// Runs `steradian ARGS…`, killing it and failing the test when it is still running
/// after `secs` seconds (a hang or an hours-long run must not hang the test suite).
fn within<I, S>(secs: u64, args: I) -> Run
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    let args: Vec<_> = args.into_iter().map(|a| a.as_ref().to_owned()).collect();
    let mut child = Command::new(env!("CARGO_BIN_EXE_steradian"))
        .args(&args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let (mut out, mut err) = (child.stdout.take().unwrap(), child.stderr.take().unwrap());
    let reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = out.read_to_end(&mut s);
        s
    });
    let ereader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = err.read_to_end(&mut s);
        s
    });
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > Duration::from_secs(secs) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{args:?} still running after {secs} s");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Run {
        code: status.code(),
        stdout: String::from_utf8_lossy(&reader.join().unwrap()).into_owned(),
        stderr: String::from_utf8_lossy(&ereader.join().unwrap()).into_owned(),
    }
}

/// Asserts the error contract: exit 2, nothing on stdout, one line on stderr that
/// starts with `steradian: {start}` and contains `has`.
fn refused(run: &Run, start: &str, has: &str) {
    assert_eq!(run.code, Some(2), "exit 2: {run:?}");
    assert!(run.stdout.is_empty(), "nothing on stdout: {run:?}");
    assert_eq!(run.stderr.lines().count(), 1, "one line: {run:?}");
    assert!(
        run.stderr.starts_with(&format!("steradian: {start}")) && run.stderr.contains(has),
        "`{start}` … `{has}` in {:?}",
        run.stderr
    );
}

fn square() -> String {
    scenes_dir()
        .join("rectangle_light.toml")
        .to_string_lossy()
        .into_owned()
}

#[test]
fn thread_counts_beyond_four_per_core_are_refused_at_once() {
    let s = square();
    for threads in ["10000", "18446744073709551615", "0"] {
        let run = within(
            20,
            [
                "converge",
                &s,
                "--estimator",
                "area",
                "--samples",
                "8",
                "--threads",
                threads,
            ],
        );
        refused(
            &run,
            "--threads: ",
            if threads == "0" { ">= 1" } else { "at most" },
        );
    }
    let run = within(
        60,
        [
            "converge",
            &s,
            "--estimator",
            "area",
            "--samples",
            "8",
            "--threads",
            "2",
        ],
    );
    assert_eq!(run.code, Some(0), "2 threads are fine: {run:?}");
}

#[test]
fn quadrature_rules_obey_the_sample_limit_of_monte_carlo() {
    let s = square();
    for (rule, samples) in [
        ("quadrature-midpoint", "0"),
        ("quadrature-gauss", "0"),
        ("quadrature-midpoint", "1000000000000"),
        ("quadrature-gauss", "18446744073709551615"),
    ] {
        let run = within(
            20,
            ["compare", &s, "--estimators", rule, "--samples", samples],
        );
        refused(&run, "--samples: ", "must be in 1..=4294967296");
    }
}

#[test]
fn work_beyond_minutes_is_refused_with_the_estimate() {
    let s = square();
    let run = within(
        20,
        ["compare", &s, "--samples", "4294967296", "--runs", "4096"],
    );
    refused(&run, "--samples: ", "sample evaluations");
    assert!(
        run.stderr.contains("days"),
        "the estimate in words: {}",
        run.stderr
    );
    let run = within(
        20,
        [
            "converge",
            &s,
            "--estimator",
            "area",
            "--samples",
            "4294967296",
            "--runs",
            "64",
        ],
    );
    refused(&run, "--samples: ", "sample evaluations");
}

#[test]
fn scene_files_that_are_not_small_regular_files_get_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("fifo.toml");
    let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success(), "mkfifo");
    let to_zero = dir.path().join("zero.toml");
    std::os::unix::fs::symlink("/dev/zero", &to_zero).unwrap();
    let to_fifo = dir.path().join("fifo-link.toml");
    std::os::unix::fs::symlink(&fifo, &to_fifo).unwrap();
    let huge = dir.path().join("huge.toml");
    std::fs::File::create(&huge)
        .unwrap()
        .set_len(MAX_SCENE_BYTES + 1)
        .unwrap();
    let latin1 = dir.path().join("latin1.toml");
    std::fs::write(&latin1, b"title = \"caf\xe9\"\n").unwrap();
    let cases: [(&Path, &str); 7] = [
        (&fifo, "not a regular file"),
        (Path::new("/dev/zero"), "not a regular file"),
        (&to_zero, "not a regular file"),
        (&to_fifo, "not a regular file"),
        (dir.path(), "not a regular file (a folder)"),
        (&huge, "larger than 4 MiB"),
        (&latin1, "not UTF-8 text"),
    ];
    for (path, why) in cases {
        let run = within(20, ["eval".as_ref(), path.as_os_str()]);
        refused(&run, &path.display().to_string(), why);
        // Every caller of the core gets the same bounded read.
        let e = Scene::from_path(path).unwrap_err();
        assert_eq!(e.field(), path.display().to_string(), "names the path: {e}");
    }
    // `from_path` takes anything that is a path.
    let ok = scenes_dir().join("rectangle_light.toml");
    assert!(Scene::from_path(ok.to_str().unwrap()).is_ok(), "&str");
    assert!(Scene::from_path(ok).is_ok(), "PathBuf");
}

/// A file under the size cap that is one long array of numbers (2 million values) is
/// refused before parsing, in one line, instead of building a parse tree ~95 × its size;
/// the same with many emitters.
#[test]
fn scene_files_with_too_many_values_are_refused_before_parsing() {
    let dir = tempfile::tempdir().unwrap();
    let array = dir.path().join("array.toml");
    let numbers = vec!["1"; 2_000_000].join(",");
    std::fs::write(&array, format!("title = [{numbers}]\n")).unwrap();
    assert!(std::fs::metadata(&array).unwrap().len() < MAX_SCENE_BYTES);
    let run = within(20, ["eval".as_ref(), array.as_os_str()]);
    refused(
        &run,
        "scene: more than 262144 keys and values",
        "(2000001 found)",
    );
    let triangle = "[[emitter]]\nshape = \"triangle\"\n\
                    vertices = [[0, 0, 1], [1, 0, 1], [0, 1, 1]]\n";
    let many = dir.path().join("many.toml");
    let text = format!(
        "[receiver]\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n{}",
        triangle.repeat(20_000)
    );
    std::fs::write(&many, text).unwrap();
    let run = within(20, ["eval".as_ref(), many.as_os_str()]);
    refused(
        &run,
        "scene: more than 262144 keys and values",
        "triangle emitters",
    );
}

#[test]
fn efficiency_is_null_when_the_variance_was_not_measured() {
    let s = square();
    let run = within(
        60,
        [
            "compare",
            &s,
            "--estimators",
            "area,solid-angle",
            "--samples",
            "1",
            "--runs",
            "2",
            "--json",
        ],
    );
    assert_eq!(run.code, Some(0), "{run:?}");
    assert!(
        !run.stdout.contains("1.7976931348623157e308"),
        "{}",
        run.stdout
    );
    let v: Value = serde_json::from_str(&run.stdout).unwrap();
    for r in v["rows"].as_array().unwrap() {
        if r["error_basis"] == "iid" {
            // One sample per run: no sample variance, so no efficiency.
            assert_eq!(r["variance_per_sample"].as_f64(), Some(0.0), "{r}");
            assert!(r["efficiency"].is_null(), "{r}");
        } else {
            // Jittered and Sobol' rows measure N·RMSE² over the two runs instead; where
            // the two runs differ that is a measured variance with a finite efficiency.
            assert_eq!(r["error_basis"], "RMSE over runs", "{r}");
            let (var, ns) = (
                r["variance_per_sample"].as_f64().unwrap(),
                r["ns_per_sample"].as_f64().unwrap(),
            );
            match r["efficiency"].as_f64() {
                Some(e) => assert!((e * var * ns * 1e-9 - 1.0).abs() < 1e-9, "{r}"),
                None => assert!(var == 0.0 || ns == 0.0, "{r}"),
            }
        }
    }
    let csv = within(
        60,
        [
            "compare",
            &s,
            "--estimators",
            "area",
            "--samples",
            "1",
            "--csv",
        ],
    );
    let line = csv.stdout.lines().nth(1).unwrap();
    assert_eq!(line.split(',').nth(6), Some(""), "empty CSV field: {line}");
}

#[test]
fn control_characters_from_a_scene_never_reach_the_terminal() {
    let title = format!("title = \"\\u001b[2J\\u001b]0;owned\\u0007red\\u009b\"\n{HEAD}");
    let f = scene_file(&title);
    let run = within(20, ["eval".as_ref(), f.path().as_os_str()]);
    assert_eq!(run.code, Some(0), "{run:?}");
    assert!(
        !run.stdout.contains(['\u{1b}', '\u{7}', '\u{9b}']),
        "escaped: {:?}",
        run.stdout
    );
    assert!(
        run.stdout
            .starts_with("\\u{1b}[2J\\u{1b}]0;owned\\u{7}red\\u{9b}\n"),
        "{:?}",
        run.stdout
    );
    for bad in [
        format!("{HEAD}\"\\u001b[31mkey\" = 1\n"),
        format!("{HEAD}[[emitter]]\nshape = \"\\u001b[31mdisk\"\n"),
        format!("{HEAD}[sky]\nmodel = \"\\u001b[31m\"\n"),
    ] {
        let f = scene_file(&bad);
        let run = within(20, ["eval".as_ref(), f.path().as_os_str()]);
        assert_eq!(run.code, Some(2), "{run:?}");
        assert!(
            !run.stderr.contains('\u{1b}') && run.stderr.contains("\\u{1b}"),
            "escaped: {:?}",
            run.stderr
        );
    }
}

#[test]
fn a_closed_stdout_ends_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_steradian"))
        .args(["compare", &square(), "--samples", "64", "--runs", "1"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The reader goes away before the table is written (`… | head -c 0`).
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.is_empty(), "no message: {stderr:?}");
    assert!(
        matches!(out.status.code(), Some(0 | 141) | None),
        "the usual status of Unix tools: {:?}",
        out.status
    );
}

#[test]
fn huge_and_tiny_numbers_in_messages_are_short() {
    let run = within(
        20,
        [
            "patch", "--theta0", "-1e300", "--dtheta", "0.1", "--phi0", "0", "--dphi", "1e-300",
        ],
    );
    refused(&run, "--theta0: ", "(got -1e300)");
    let f = scene_file(&format!(
        "{HEAD}[[emitter]]\nshape = \"sphere\"\ncenter = [0.0, 0.0, 5.0]\nradius = -1e300\n"
    ));
    let run = within(20, ["eval".as_ref(), f.path().as_os_str()]);
    refused(&run, "emitter[0].radius: ", "(got -1e300)");
    assert!(run.stderr.len() < 80, "short: {}", run.stderr);
}

#[test]
fn compare_says_why_an_estimator_was_left_out() {
    let s = scenes_dir().join("disk_light.toml");
    let run = within(
        60,
        [
            "compare".as_ref(),
            s.as_os_str(),
            "--samples".as_ref(),
            "16".as_ref(),
            "--runs".as_ref(),
            "1".as_ref(),
        ],
    );
    assert_eq!(run.code, Some(0), "{run:?}");
    assert!(
        run.stderr.lines().any(|l| l
            .starts_with("steradian: note: compare leaves out projected-solid-angle (")
            && l.contains("not a polygon")),
        "{}",
        run.stderr
    );
    assert!(
        !run.stdout.contains("projected-solid-angle"),
        "{}",
        run.stdout
    );
}

#[test]
fn the_scripts_install_a_missing_wasm_target() {
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("calls");
    // A rustup that has no target installed and records what it is asked.
    let fake = dir.path().join("rustup");
    std::fs::write(
        &fake,
        format!("#!/bin/sh\necho \"$@\" >> '{}'\n", log.display()),
    )
    .unwrap();
    let mut perm = std::fs::metadata(&fake).unwrap().permissions();
    std::os::unix::fs::PermissionsExt::set_mode(&mut perm, 0o755);
    std::fs::set_permissions(&fake, perm).unwrap();
    let path = format!(
        "{}:{}",
        dir.path().display(),
        std::env::var("PATH").unwrap()
    );
    let status = Command::new("bash")
        .args(["-c", ". scripts/wasm_target.sh && ensure_wasm_target"])
        .current_dir(repo_root())
        .env("PATH", path)
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(status.success(), "the step runs");
    let calls = std::fs::read_to_string(&log).unwrap();
    assert_eq!(
        calls, "target list --installed\ntarget add wasm32-unknown-unknown\n",
        "asks, then installs"
    );
    for script in ["scripts/check.sh", "scripts/build_web.sh"] {
        let text = std::fs::read_to_string(repo_root().join(script)).unwrap();
        let step = text.find("\nensure_wasm_target\n").unwrap_or(usize::MAX);
        let first_cargo = text.find("\ncargo ").unwrap_or(usize::MAX);
        assert!(
            step < first_cargo,
            "{script} installs the target before cargo runs"
        );
    }
}

/// On a terminal (a pseudo-terminal from util-linux `script`) a study draws its progress
/// bar with the ETA on stderr; through a pipe nothing of it appears.
#[cfg(unix)]
#[test]
fn a_study_draws_its_progress_bar_on_a_terminal_only() {
    let s = square();
    let bin = env!("CARGO_BIN_EXE_steradian");
    let args = [
        "converge",
        s.as_str(),
        "--estimator",
        "area",
        "--samples",
        "65536",
        "--runs",
        "4",
    ];
    let piped = within(60, args);
    assert_eq!(piped.code, Some(0), "the study runs: {piped:?}");
    assert!(
        !piped.stderr.contains("ETA"),
        "no bar through a pipe: {:?}",
        piped.stderr
    );
    // `script -qefc CMD /dev/null`: CMD on a new pseudo-terminal, its output on our stdout.
    let quoted: Vec<String> = std::iter::once(bin)
        .chain(args)
        .map(|a| format!("'{a}'"))
        .collect();
    let out = Command::new("script")
        .args(["-qefc", &quoted.join(" "), "/dev/null"])
        .stdin(Stdio::null())
        .output()
        .expect("util-linux script runs");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "the study on a terminal: {text}");
    assert!(
        text.contains("ETA") && text.contains('%'),
        "the bar with its ETA is drawn on the terminal: {text:?}"
    );
}

/// Ctrl-C (SIGINT, at its default disposition: `env --default-signal=INT`, since a
/// background job inherits it ignored) ends a study of minutes at once, as for any Unix
/// tool: no handler keeps it running.
#[cfg(unix)]
#[test]
fn ctrl_c_ends_a_long_study_at_once() {
    use std::os::unix::process::ExitStatusExt as _;
    let s = square();
    let mut child = Command::new("env")
        .args(["--default-signal=INT", env!("CARGO_BIN_EXE_steradian")])
        .args([
            "converge",
            s.as_str(),
            "--estimator",
            "uniform-hemisphere",
            "--samples",
            "4294967296",
            "--runs",
            "1",
            "--threads",
            "1",
        ])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("the binary starts");
    std::thread::sleep(Duration::from_millis(500));
    assert!(
        child.try_wait().unwrap().is_none(),
        "a study of 2^32 samples is still running after 0.5 s"
    );
    let sent = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(sent.success(), "SIGINT sent");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > Duration::from_secs(10) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("still running 10 s after Ctrl-C");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    assert_eq!(status.signal(), Some(2), "ended by SIGINT: {status:?}");
}
