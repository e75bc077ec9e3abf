//! The desktop's state file (`app.ron` in the app's data folder): read with a size limit
//! and without blocking, kept as it is until the state changes, a copy of a damaged file
//! kept beside it before the first overwrite, and every save atomic (a temporary file in
//! the same folder, flushed to disk, renamed over the old one).

use std::collections::BTreeMap;
use std::io::{self, Read as _, Write as _};
use std::path::{Path, PathBuf};
use std::thread::JoinHandle;

use super::fields::{Entries, read_entries};

/// The largest state file read (4 MiB); a larger one is left alone as unreadable, and a
/// state that would be larger is not written.
pub const MAX_STATE_BYTES: u64 = 4 * 1024 * 1024;

/// The state file: its entries (key → RON text, the layout of eframe's storage) as an
/// [`eframe::Storage`]; [`eframe::Storage::flush`] writes them only when they differ from
/// what was read (or last written).
pub struct StateFile {
    path: PathBuf,
    kv: BTreeMap<String, String>,
    /// The entries as read or last written: a flush with the same entries writes nothing.
    baseline: BTreeMap<String, String>,
    /// The file on disk holds something that was not read: keep a copy before overwriting.
    damaged: bool,
    writer: Option<JoinHandle<Written>>,
    messages: Vec<String>,
}

/// What a background save did.
struct Written {
    entries: BTreeMap<String, String>,
    result: Result<Option<PathBuf>, String>,
}

impl StateFile {
    /// Opens the state file at `path`: a missing file is an empty state; a file that
    /// cannot be read whole (not a regular file, over [`MAX_STATE_BYTES`], damaged text)
    /// keeps every entry that could be read and leaves a one-line message
    /// ([`StateFile::take_messages`]). Never blocks on a FIFO or a device.
    #[must_use]
    pub fn open(path: PathBuf) -> Self {
        let mut file = Self {
            path,
            kv: BTreeMap::new(),
            baseline: BTreeMap::new(),
            damaged: false,
            writer: None,
            messages: Vec::new(),
        };
        let shown = file.path.display().to_string();
        match read_limited(&file.path) {
            Ok(None) => {}
            Ok(Some(bytes)) => {
                let Entries { kv, problems } = read_entries(&bytes);
                if !problems.is_empty() {
                    file.damaged = true;
                    file.messages.push(format!(
                        "saved state {shown}: {} ({} entr{} kept); the file stays as it is \
                         until something changes, then a copy is kept as {}",
                        problems.join(", "),
                        kv.len(),
                        if kv.len() == 1 { "y" } else { "ies" },
                        backup_name(&file.path)
                    ));
                }
                file.kv = kv;
            }
            Err(reason) => {
                file.damaged = true;
                file.messages.push(format!(
                    "saved state {shown}: unreadable ({reason}); defaults used, the file \
                     stays as it is until something changes, then a copy is kept as {}",
                    backup_name(&file.path)
                ));
            }
        }
        file.baseline = file.kv.clone();
        file
    }

    /// The file's path.
    #[must_use]
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Takes the entries now stored as the state that is already on disk: a later flush
    /// writes only when the entries differ from these (the app calls it after loading and
    /// writing back what it read, so that re-encoding alone never rewrites the file).
    pub fn mark_baseline(&mut self) {
        self.baseline = self.kv.clone();
    }

    /// Records that the file holds something the app could not read (a field of a wrong
    /// type, say): before the first overwrite a copy of it is kept.
    pub fn mark_damaged(&mut self) {
        self.damaged = true;
    }

    /// Messages for the status line since the last call: what could not be read, a copy
    /// kept, a save that failed. Collects a finished background save without waiting.
    pub fn take_messages(&mut self) -> Vec<String> {
        if self.writer.as_ref().is_some_and(JoinHandle::is_finished) {
            self.collect();
        }
        std::mem::take(&mut self.messages)
    }

    /// Waits for a background save to finish (at exit).
    pub fn finish(&mut self) {
        self.collect();
    }

    fn collect(&mut self) {
        let Some(handle) = self.writer.take() else {
            return;
        };
        match handle.join() {
            Ok(Written {
                entries,
                result: Ok(copy),
            }) => {
                self.baseline = entries;
                self.damaged = false;
                if let Some(copy) = copy {
                    self.messages.push(format!(
                        "saved state: the earlier, unreadable {} is kept as {}",
                        self.path.display(),
                        copy.display()
                    ));
                }
            }
            Ok(Written { result: Err(e), .. }) => self.messages.push(e),
            Err(_) => self
                .messages
                .push(format!("saving {} failed", self.path.display())),
        }
    }
}

impl eframe::Storage for StateFile {
    fn get_string(&self, key: &str) -> Option<String> {
        self.kv.get(key).cloned()
    }

    fn set_string(&mut self, key: &str, value: String) {
        self.kv.insert(key.to_owned(), value);
    }

    fn remove_string(&mut self, key: &str) {
        self.kv.remove(key);
    }

    /// Writes the entries on a background thread when they differ from the baseline
    /// (after waiting for an earlier save): the frame never waits on the disk.
    fn flush(&mut self) {
        self.collect();
        if self.kv == self.baseline {
            return;
        }
        let entries = self.kv.clone();
        let path = self.path.clone();
        let keep_copy = self.damaged;
        let spawned = std::thread::Builder::new()
            .name("steradian-save".into())
            .spawn(move || {
                let result = save(&path, &entries, keep_copy);
                Written { entries, result }
            });
        match spawned {
            Ok(handle) => self.writer = Some(handle),
            Err(e) => self
                .messages
                .push(format!("saving {}: {e}", self.path.display())),
        }
    }
}

impl Drop for StateFile {
    fn drop(&mut self) {
        self.collect();
    }
}

/// Encodes `entries` and writes them atomically to `path`, first keeping a copy of the
/// old file when `keep_copy`; the copy's path when one was made.
fn save(
    path: &Path,
    entries: &BTreeMap<String, String>,
    keep_copy: bool,
) -> Result<Option<PathBuf>, String> {
    let shown = path.display();
    let text = ron::ser::to_string_pretty(entries, ron::ser::PrettyConfig::default())
        .map_err(|e| format!("saving {shown}: {e}"))?;
    if text.len() as u64 > MAX_STATE_BYTES {
        return Err(format!(
            "saving {shown}: the state is larger than {} MiB, not saved",
            MAX_STATE_BYTES >> 20
        ));
    }
    let copy = if keep_copy {
        keep_copy_of(path).map_err(|e| {
            format!("saving {shown}: could not keep a copy of the unreadable file ({e}), not saved")
        })?
    } else {
        None
    };
    write_atomic(path, text.as_bytes()).map_err(|e| format!("saving {shown}: {e}"))?;
    Ok(copy)
}

/// The name a copy of `path` gets: `app.ron.bak`.
fn backup_name(path: &Path) -> String {
    let mut name = path
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    name.push_str(".bak");
    name
}

/// Keeps the file (or whatever is) at `path` under the first free name of `app.ron.bak`,
/// `app.ron.bak.1`, …: a hard link (the old file stays in place until the atomic rename
/// replaces it), or, where links are not possible, a rename. `None` when nothing is there.
///
/// # Errors
/// When neither a link nor a rename works.
pub fn keep_copy_of(path: &Path) -> io::Result<Option<PathBuf>> {
    if std::fs::symlink_metadata(path).is_err() {
        return Ok(None);
    }
    let base = path.with_file_name(backup_name(path));
    let mut copy = base.clone();
    let mut n = 0u32;
    while std::fs::symlink_metadata(&copy).is_ok() {
        n += 1;
        copy = PathBuf::from(format!("{}.{n}", base.display()));
    }
    if std::fs::hard_link(path, &copy).is_err() {
        std::fs::rename(path, &copy)?;
    }
    Ok(Some(copy))
}

/// Writes `bytes` to `path` atomically: into a temporary file in the same folder,
/// flushed to disk, then renamed over `path` (and the folder flushed), so that a crash
/// or a kill at any moment leaves either the old file or the new one, whole.
///
/// # Errors
/// The first failing step's error; the temporary file is removed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&dir)?;
    let name = path
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    let written = write_then_rename(&tmp, path, bytes);
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written?;
    #[cfg(unix)]
    if let Ok(d) = std::fs::File::open(&dir) {
        let _ = d.sync_all();
    }
    remove_stale_temporaries(&dir, &name, &tmp);
    Ok(())
}

/// How old another process's temporary file must be before a save removes it: a save
/// takes milliseconds, so one older than this was left by a process killed mid-save.
const STALE_TEMPORARY: std::time::Duration = std::time::Duration::from_mins(10);

/// Removes `.{name}.tmp-*` files in `dir` that a killed save left behind (not `ours`,
/// and untouched for [`STALE_TEMPORARY`]). Only these temporaries are touched, never
/// the state file or its copies.
fn remove_stale_temporaries(dir: &Path, name: &str, ours: &Path) {
    let prefix = format!(".{name}.tmp-");
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let is_temporary = entry.file_name().to_str().is_some_and(|n| {
            n.starts_with(&prefix) && n[prefix.len()..].bytes().all(|b| b.is_ascii_digit())
        });
        if !is_temporary || path == ours {
            continue;
        }
        let stale = entry
            .metadata()
            .ok()
            .filter(std::fs::Metadata::is_file)
            .and_then(|m| m.modified().ok())
            .and_then(|t| t.elapsed().ok())
            .is_some_and(|age| age >= STALE_TEMPORARY);
        if stale {
            let _ = std::fs::remove_file(&path);
        }
    }
}

/// Writes and flushes `tmp`, then renames it to `path`.
fn write_then_rename(tmp: &Path, path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut f = std::fs::OpenOptions::new()
        .write(true)
        .create(true)
        .truncate(true)
        .open(tmp)?;
    f.write_all(bytes)?;
    f.sync_all()?;
    drop(f);
    std::fs::rename(tmp, path)
}

/// Reads a state file whole if it is a regular file (after links) of at most
/// [`MAX_STATE_BYTES`]; `Ok(None)` when there is none. Opens without blocking (a FIFO
/// put there does not hang the app) and checks the opened file again.
///
/// # Errors
/// A short reason: not a regular file (a FIFO, a device, a folder, a link to nothing),
/// too large, or the OS's error.
pub fn read_limited(path: &Path) -> Result<Option<Vec<u8>>, String> {
    let meta = match std::fs::metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
            return if std::fs::symlink_metadata(path).is_ok() {
                Err("a link to nothing".into())
            } else {
                Ok(None)
            };
        }
        Err(e) => return Err(e.to_string()),
    };
    check_kind(&meta)?;
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt as _;
        options.custom_flags(libc::O_NONBLOCK);
    }
    let file = options.open(path).map_err(|e| e.to_string())?;
    check_kind(&file.metadata().map_err(|e| e.to_string())?)?;
    let mut bytes = Vec::new();
    file.take(MAX_STATE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > MAX_STATE_BYTES {
        return Err(too_large());
    }
    Ok(Some(bytes))
}

fn too_large() -> String {
    format!("larger than {} MiB", MAX_STATE_BYTES >> 20)
}

/// Refuses anything but a regular file of at most [`MAX_STATE_BYTES`].
fn check_kind(meta: &std::fs::Metadata) -> Result<(), String> {
    if meta.is_file() {
        return if meta.len() > MAX_STATE_BYTES {
            Err(too_large())
        } else {
            Ok(())
        };
    }
    if meta.is_dir() {
        return Err("a folder, not a file".into());
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        let t = meta.file_type();
        if t.is_fifo() {
            return Err("a FIFO, not a regular file".into());
        }
        if t.is_char_device() || t.is_block_device() {
            return Err("a device, not a regular file".into());
        }
        if t.is_socket() {
            return Err("a socket, not a regular file".into());
        }
    }
    Err("not a regular file".into())
}
