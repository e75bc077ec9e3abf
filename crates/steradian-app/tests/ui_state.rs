//! The app keeps what the user saved: a damaged, oversized or blocking state file is
//! reported and read as far as it can be, never rewritten until something changes, kept
//! as `app.ron.bak` before the first overwrite; `--fresh` writes nothing; `--lang` /
//! `--scale` override one run only; saves are atomic under SIGKILL.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Duration;

use egui_kittest::Harness;
use steradian_app::app::Settings;
use steradian_app::i18n::Lang;
use steradian_app::state::file::{MAX_STATE_BYTES, StateFile, read_limited, write_atomic};
use steradian_app::{Options, SteradianApp};

/// A temporary folder removed on drop.
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("steradian-ui-state-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temporary folder");
        Self(dir)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A state file's text as eframe and the app write it: a RON map of RON texts.
fn state_text(entries: &[(&str, &str)]) -> String {
    let kv: BTreeMap<String, String> = entries
        .iter()
        .map(|(k, v)| ((*k).to_owned(), (*v).to_owned()))
        .collect();
    ron::ser::to_string_pretty(&kv, ron::ser::PrettyConfig::default()).expect("encodes")
}

/// The saved settings a lecturer has: English, scale 1.5, the footprint lesson.
const SAVED: &str =
    r#"(lang:En,zoom:1.5,lesson:"footprint",steps:{"footprint":2},export_dir:"/tmp")"#;

/// The app opened on the state file at `path` (no renderer: no GPU needed).
fn app_on(path: &Path, options: Options) -> Harness<'static, SteradianApp> {
    let options = Options {
        state_path: Some(path.to_path_buf()),
        ..options
    };
    Harness::builder().build_eframe(move |cc| SteradianApp::new(cc, options))
}

/// Saves as eframe does (autosave or exit) and waits for the disk.
fn save_and_exit(h: &mut Harness<'static, SteradianApp>) {
    let mut unused = NoStorage;
    eframe::App::save(h.state_mut(), &mut unused);
    eframe::App::on_exit(h.state_mut());
}

/// eframe's own storage, which the desktop app must not use for its state.
struct NoStorage;

impl eframe::Storage for NoStorage {
    fn get_string(&self, _key: &str) -> Option<String> {
        None
    }
    fn set_string(&mut self, key: &str, _value: String) {
        panic!("the app wrote {key} into eframe's storage instead of its state file");
    }
    fn remove_string(&mut self, _key: &str) {}
    fn flush(&mut self) {}
}

fn settings_in(path: &Path) -> Settings {
    let bytes = std::fs::read(path).expect("state file");
    let kv: BTreeMap<String, String> =
        ron::from_str(std::str::from_utf8(&bytes).expect("UTF-8")).expect("a clean state file");
    ron::from_str(&kv["settings"]).expect("readable settings")
}

#[test]
#[allow(clippy::too_many_lines)] // one table of damaged files, each case a few lines
fn damaged_state_keeps_every_readable_field_and_the_file_until_a_change() {
    let clean = state_text(&[("settings", SAVED), ("lesson/solid_angle", "(radius:0.25)")]);
    let klingon = state_text(&[(
        "settings",
        r#"(lang:Klingon,zoom:1.5,lesson:"footprint",export_dir:"/tmp")"#,
    )]);
    // Cut inside the settings' steps: language, scale and lesson come before the cut.
    let truncated = {
        let at = clean.find("steps:").expect("steps") + 8;
        clean[..at].to_owned()
    };
    let mut non_utf8 =
        state_text(&[("settings", SAVED), ("lesson/solid_angle", "(radius:X)")]).into_bytes();
    let x = non_utf8.iter().rposition(|&b| b == b'X').expect("marker");
    non_utf8[x] = 0xFF;
    // (name, file bytes, the language and scale that must survive, a word of the message)
    let cases: Vec<(&str, Vec<u8>, Lang, f32, &str)> = vec![
        (
            "garbage",
            b"\x00\x13garbage {{{ ((".to_vec(),
            Lang::Ru,
            1.0,
            "unreadable line",
        ),
        ("empty", Vec::new(), Lang::Ru, 1.0, "empty"),
        (
            "truncated",
            truncated.into_bytes(),
            Lang::En,
            1.5,
            "ends inside settings",
        ),
        ("non-UTF-8", non_utf8, Lang::En, 1.5, "lesson/solid_angle"),
        (
            "lang: Klingon",
            klingon.into_bytes(),
            Lang::Ru,
            1.5,
            "unreadable in lang",
        ),
    ];
    for (what, bytes, lang, zoom, word) in cases {
        let dir = TempDir::new(&what.replace([' ', ':'], "_"));
        let path = dir.0.join("app.ron");
        std::fs::write(&path, &bytes).expect("write");
        let mut h = app_on(&path, Options::default());
        let msgs = h.state().messages.join("\n");
        assert!(
            msgs.contains(word),
            "{what}: the message says {word:?}: {msgs}"
        );
        assert_eq!(h.state().settings.lang, lang, "{what}: language");
        assert!(
            (h.state().settings.zoom - zoom).abs() < 1e-6,
            "{what}: scale {} kept as {zoom}",
            h.state().settings.zoom
        );
        if lang == Lang::En {
            assert_eq!(
                h.state().settings.lesson,
                "footprint",
                "{what}: lesson kept"
            );
        }
        h.run();
        let shown = h.state().messages.last().cloned().unwrap_or_default();
        assert!(!shown.is_empty(), "{what}: the status line shows a message");
        // Nothing changed: the file stays byte for byte, and no copy is made.
        save_and_exit(&mut h);
        assert_eq!(
            std::fs::read(&path).expect("still there"),
            bytes,
            "{what}: an unchanged state leaves the file as it was"
        );
        let bak = dir.0.join("app.ron.bak");
        assert!(!bak.exists(), "{what}: no copy before an overwrite");
        // A change: the old file is kept as app.ron.bak first, and the message says so.
        h.state_mut().settings.export_dir = "/elsewhere".into();
        h.state_mut().messages.clear();
        // An autosave: written in the background, its message shown in a later frame.
        eframe::App::save(h.state_mut(), &mut NoStorage);
        let mut shown = String::new();
        for _ in 0..500 {
            h.step();
            shown = h.state().messages.join("\n");
            if shown.contains("app.ron.bak") {
                break;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        assert!(
            shown.contains("app.ron.bak"),
            "{what}: the copy is named: {shown}"
        );
        eframe::App::on_exit(h.state_mut());
        assert_eq!(
            std::fs::read(&bak).expect("a copy"),
            bytes,
            "{what}: the copy holds the old bytes"
        );
        let saved = settings_in(&path);
        assert_eq!(
            saved.export_dir, "/elsewhere",
            "{what}: the change is saved"
        );
        assert_eq!(saved.lang, lang, "{what}: the kept language is saved");
    }
}

#[test]
fn state_files_that_block_or_are_huge_give_the_unreadable_path_at_once() {
    let dir = TempDir::new("kinds");
    let fifo = dir.0.join("fifo.ron");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    let link_fifo = dir.0.join("link-fifo.ron");
    let link_zero = dir.0.join("link-zero.ron");
    let huge = dir.0.join("huge.ron");
    std::os::unix::fs::symlink(&fifo, &link_fifo).expect("symlink");
    std::os::unix::fs::symlink("/dev/zero", &link_zero).expect("symlink");
    std::fs::write(&huge, vec![b' '; MAX_STATE_BYTES as usize + 1]).expect("write");
    let folder = dir.0.join("folder.ron");
    std::fs::create_dir(&folder).expect("folder");
    for (path, word) in [
        (PathBuf::from("/dev/zero"), "device"),
        (fifo.clone(), "FIFO"),
        (link_fifo.clone(), "FIFO"),
        (link_zero.clone(), "device"),
        (huge.clone(), "larger than 4 MiB"),
        (folder.clone(), "folder"),
    ] {
        let (tx, rx) = std::sync::mpsc::channel();
        let p = path.clone();
        std::thread::spawn(move || {
            let _ = tx.send(read_limited(&p));
        });
        let got = rx
            .recv_timeout(Duration::from_secs(20))
            .unwrap_or_else(|_| panic!("{}: reading hangs", path.display()));
        let err = got.expect_err("unreadable");
        assert!(
            err.contains(word),
            "{}: {err:?} says {word:?}",
            path.display()
        );
    }
    // Through the app: starts with defaults and a message, writes nothing.
    for path in [&link_fifo, &link_zero, &huge] {
        let before = std::fs::symlink_metadata(path).expect("there");
        let p = path.clone();
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut h = app_on(&p, Options::default());
            let msgs = h.state().messages.join("\n");
            save_and_exit(&mut h);
            let _ = tx.send((h.state().settings.clone(), msgs));
        });
        let (settings, msgs) = rx
            .recv_timeout(Duration::from_mins(1))
            .unwrap_or_else(|_| panic!("{}: the app hangs", path.display()));
        assert_eq!(
            settings,
            Settings::default(),
            "{}: defaults",
            path.display()
        );
        assert!(msgs.contains("unreadable"), "{}: {msgs}", path.display());
        let after = std::fs::symlink_metadata(path).expect("still there");
        assert_eq!(
            (before.file_type(), before.len()),
            (after.file_type(), after.len()),
            "{}: left as it was",
            path.display()
        );
    }
}

#[test]
fn fresh_writes_nothing_and_overrides_last_one_run() {
    let dir = TempDir::new("fresh");
    let path = dir.0.join("app.ron");
    let bytes = state_text(&[("settings", SAVED)]).into_bytes();
    std::fs::write(&path, &bytes).expect("write");

    // --fresh: neither read nor written, even after a change and a save.
    let mut h = app_on(
        &path,
        Options {
            fresh: true,
            ..Options::default()
        },
    );
    assert_eq!(
        h.state().settings,
        Settings::default(),
        "--fresh reads nothing"
    );
    h.state_mut().settings.export_dir = "/changed".into();
    save_and_exit(&mut h);
    assert_eq!(
        std::fs::read(&path).expect("there"),
        bytes,
        "--fresh writes nothing"
    );

    // --lang ru --scale 1.6 over a saved English at 1.5.
    let mut h = app_on(
        &path,
        Options {
            lang: Some(Lang::Ru),
            scale: Some(1.6),
            ..Options::default()
        },
    );
    h.run();
    assert_eq!(h.state().settings.lang, Lang::Ru, "--lang shown");
    assert!(
        (h.ctx.zoom_factor() - 1.6).abs() < 1e-6,
        "--scale shown: {}",
        h.ctx.zoom_factor()
    );
    assert_eq!(h.state().settings.lesson, "footprint", "the rest is read");
    save_and_exit(&mut h);
    assert_eq!(
        std::fs::read(&path).expect("there"),
        bytes,
        "overrides alone do not rewrite the saved state"
    );
    // Changing the scale in the UI saves the new scale; the language stays as saved.
    h.ctx.set_zoom_factor(2.0);
    h.run();
    save_and_exit(&mut h);
    let saved = settings_in(&path);
    assert!(
        (saved.zoom - 2.0).abs() < 1e-6,
        "the UI's scale is saved: {}",
        saved.zoom
    );
    assert_eq!(
        saved.lang,
        Lang::En,
        "the overridden language stays as saved"
    );
    assert!(
        !dir.0.join("app.ron.bak").exists(),
        "a clean file needs no copy"
    );
}

#[test]
fn a_saved_file_survives_sigkill_during_saves() {
    const SIZE: usize = 3 << 20;
    let version = |k: u64| {
        let mut v = format!("{k}\n").into_bytes();
        v.resize(SIZE - 16, b'a' + (k % 26) as u8);
        v.extend_from_slice(format!("end{k:>12}\n").as_bytes());
        v
    };
    // The child: writes new versions in a loop until killed.
    if let Some(path) = std::env::var_os("STERADIAN_TEST_ATOMIC_WRITER") {
        let path = PathBuf::from(path);
        for k in 1.. {
            write_atomic(&path, &version(k)).expect("write");
        }
        return;
    }
    let dir = TempDir::new("atomic");
    let path = dir.0.join("app.ron");
    write_atomic(&path, &version(0)).expect("first version");
    let exe = std::env::current_exe().expect("test binary");
    for round in 0..8u64 {
        let mut child = std::process::Command::new(&exe)
            .args([
                "--exact",
                "a_saved_file_survives_sigkill_during_saves",
                "--test-threads",
                "1",
            ])
            .env("STERADIAN_TEST_ATOMIC_WRITER", &path)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .expect("child");
        std::thread::sleep(Duration::from_millis(150 + 37 * round));
        child.kill().expect("SIGKILL");
        let _ = child.wait();
        let got = std::fs::read(&path).expect("the file is always there");
        let k: u64 = std::str::from_utf8(&got[..got.iter().position(|&b| b == b'\n').unwrap_or(0)])
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("round {round}: the file starts with a version"));
        assert!(
            got == version(k),
            "round {round}: version {k} is whole ({} bytes of {SIZE})",
            got.len()
        );
    }
}

#[test]
fn a_state_file_round_trips_through_the_app() {
    let dir = TempDir::new("roundtrip");
    let path = dir.0.join("app.ron");
    let mut h = app_on(&path, Options::default());
    let msgs = h.state().messages.join("\n");
    assert!(
        !msgs.contains("saved state"),
        "a missing file is a fresh start: {msgs}"
    );
    save_and_exit(&mut h);
    assert!(!path.exists(), "nothing changed: nothing written");
    h.state_mut().settings.lang = Lang::En;
    h.state_mut().set_step(1);
    save_and_exit(&mut h);
    let h2 = app_on(&path, Options::default());
    assert_eq!(
        h2.state().settings.lang,
        Lang::En,
        "the language comes back"
    );
    assert_eq!(h2.state().step(), 1, "the step comes back");
    let file = StateFile::open(path.clone());
    assert_eq!(file.path(), path.as_path(), "the path");
}

#[test]
fn a_save_removes_temporaries_a_killed_save_left_behind() {
    let dir = TempDir::new("stale");
    let path = dir.0.join("app.ron");
    let old = dir.0.join(".app.ron.tmp-4242");
    let recent = dir.0.join(".app.ron.tmp-4343");
    let other = dir.0.join(".other.ron.tmp-4242");
    for p in [&old, &recent, &other] {
        std::fs::write(p, b"half a save").expect("temporary");
    }
    let hour_ago = std::time::SystemTime::now() - Duration::from_hours(1);
    for p in [&old, &other] {
        std::fs::File::options()
            .write(true)
            .open(p)
            .and_then(|f| f.set_modified(hour_ago))
            .expect("set the time");
    }
    write_atomic(&path, b"new").expect("save");
    assert_eq!(
        std::fs::read(&path).expect("saved"),
        b"new",
        "the new state"
    );
    assert!(
        !old.exists(),
        "an hour-old temporary of this file is removed"
    );
    assert!(
        recent.exists(),
        "a fresh one may be another app's save in progress"
    );
    assert!(other.exists(), "another file's temporaries are not touched");
}

/// eframe's storage as the browser has it (`localStorage`: one text per key).
#[derive(Default)]
struct MemStorage(BTreeMap<String, String>);

impl eframe::Storage for MemStorage {
    fn get_string(&self, key: &str) -> Option<String> {
        self.0.get(key).cloned()
    }
    fn set_string(&mut self, key: &str, value: String) {
        self.0.insert(key.to_owned(), value);
    }
    fn remove_string(&mut self, key: &str) {
        self.0.remove(key);
    }
    fn flush(&mut self) {}
}

#[test]
fn the_browser_storage_keeps_a_copy_of_a_damaged_value_before_saving_over_it() {
    let damaged = r#"(lang:Klingon,zoom:1.5,lesson:"footprint",export_dir:"/tmp")"#;
    let mut storage = MemStorage::default();
    eframe::Storage::set_string(&mut storage, "settings", damaged.to_owned());
    let mut h = Harness::builder().build_eframe(|cc| SteradianApp::new(cc, Options::default()));
    assert!(
        !h.state_mut().load_from(&storage),
        "the settings are not whole"
    );
    assert!(
        (h.state().settings.zoom - 1.5).abs() < 1e-6,
        "the readable scale is kept"
    );
    eframe::App::save(h.state_mut(), &mut storage);
    assert_eq!(
        storage.0.get("settings.bak").map(String::as_str),
        Some(damaged),
        "the damaged text is copied before the save writes over it"
    );
    let saved: Settings = ron::from_str(&storage.0["settings"]).expect("a clean save");
    assert!(
        (saved.zoom - 1.5).abs() < 1e-6,
        "the save keeps the scale read"
    );
    assert!(
        h.state()
            .messages
            .iter()
            .any(|m| m.contains("settings.bak")),
        "the status line says where the copy is: {:?}",
        h.state().messages
    );
    // A second save does not replace the copy with the app's own (clean) text.
    eframe::App::save(h.state_mut(), &mut storage);
    assert_eq!(
        storage.0.get("settings.bak").map(String::as_str),
        Some(damaged),
        "the copy is kept"
    );
}
