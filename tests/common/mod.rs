//! Helpers shared by the workspace-level tests: run the `steradian` binary, write
//! temporary scene files, find the repository's folders.
// Each test crate uses a different subset of these helpers.
#![allow(dead_code)]

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// What a run of the binary produced.
#[derive(Debug)]
pub struct Run {
    /// The exit code (`None` if killed by a signal).
    pub code: Option<i32>,
    /// Standard output.
    pub stdout: String,
    /// Standard error.
    pub stderr: String,
}

/// Runs `steradian ARGS…`.
pub fn steradian<I, S>(args: I) -> Run
where
    I: IntoIterator<Item = S>,
    S: AsRef<std::ffi::OsStr>,
{
    let out = Command::new(env!("CARGO_BIN_EXE_steradian"))
        .args(args)
        .output()
        .expect("the steradian binary runs");
    Run {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// A temporary `.toml` file holding `text` (deleted when dropped).
pub fn scene_file(text: &str) -> tempfile::NamedTempFile {
    let mut f = tempfile::Builder::new()
        .prefix("scene-")
        .suffix(".toml")
        .tempfile()
        .expect("a temporary file");
    f.write_all(text.as_bytes()).expect("write the scene");
    f.flush().expect("flush the scene");
    f
}

/// `steradian eval FILE --json` on a temporary file with `text`, parsed.
///
/// # Panics
/// When the binary fails or prints something that is not JSON.
pub fn eval_json(text: &str) -> serde_json::Value {
    let f = scene_file(text);
    let run = steradian(["eval".as_ref(), f.path().as_os_str(), "--json".as_ref()]);
    assert_eq!(run.code, Some(0), "eval failed: {}\n{text}", run.stderr);
    serde_json::from_str(&run.stdout).expect("eval --json prints JSON")
}

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The preset scene folder, `assets/scenes`.
pub fn scenes_dir() -> PathBuf {
    repo_root().join("assets/scenes")
}

/// Relative error |got − want| / |want|, or the absolute error when want = 0.
pub fn rel_err(got: f64, want: f64) -> f64 {
    if want == 0.0 {
        (got - want).abs()
    } else {
        (got - want).abs() / want.abs()
    }
}
