//! The app's saved state and scripted runs: reading the settings and lessons field by
//! field, writing them back (the state file on the desktop, eframe's storage in the
//! browser), the command line's overrides for one run, and the end of a scripted capture.

use eframe::egui;

use super::{SCALE_RANGE, SETTINGS_KEY, Settings, SteradianApp};
use crate::state::{Loaded, load_fields};

impl SteradianApp {
    /// Reads the saved state: the desktop's state file when [`super::Options::state_path`]
    /// is set, else eframe's storage.
    pub(super) fn load_saved(&mut self, storage: Option<&dyn eframe::Storage>) {
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(path) = self.options.state_path.clone() {
            let mut file = crate::state::file::StateFile::open(path);
            self.messages.extend(file.take_messages());
            if !self.load_from(&file) {
                // A field or entry was not read: the file is kept before it is rewritten.
                file.mark_damaged();
            }
            self.state = Some(file);
            return;
        }
        if let Some(storage) = storage {
            self.load_from(storage);
        }
    }

    /// Restores settings and lesson states, field by field where a saved value is only
    /// partly readable ([`crate::state::load_fields`]): every readable field is kept, the
    /// others keep their defaults, and a message names them. True when every saved value
    /// was read whole.
    pub fn load_from(&mut self, storage: &dyn eframe::Storage) -> bool {
        let mut whole = true;
        if let Some(text) = storage.get_string(SETTINGS_KEY) {
            let mut read = None;
            let loaded = load_fields(&text, |t| match ron::from_str::<Settings>(t) {
                Ok(s) => {
                    read = Some(s);
                    true
                }
                Err(_) => false,
            });
            if let Some(s) = read {
                self.settings = s;
            }
            whole &= loaded == Loaded::Whole;
            self.note_damaged(SETTINGS_KEY, &text, &loaded);
            self.messages.extend(describe_load(SETTINGS_KEY, &loaded));
        }
        if !SCALE_RANGE.contains(&self.settings.zoom) {
            self.settings.zoom = 1.0;
        }
        let mut damaged = Vec::new();
        for lesson in &mut self.lessons {
            let key = format!("lesson/{}", lesson.id());
            let Some(text) = storage.get_string(&key) else {
                continue;
            };
            let loaded = load_fields(&text, |t| {
                lesson
                    .load(&Overlay {
                        base: storage,
                        key: &key,
                        text: t,
                    })
                    .is_ok()
            });
            whole &= loaded == Loaded::Whole;
            self.messages.extend(describe_load(&key, &loaded));
            if loaded != Loaded::Whole {
                damaged.push((key, text));
            }
        }
        self.damaged_saved.extend(damaged);
        whole
    }

    /// Remembers a saved value that was not read whole, to copy it before it is rewritten.
    fn note_damaged(&mut self, key: &str, text: &str, loaded: &Loaded) {
        if *loaded != Loaded::Whole {
            self.damaged_saved.push((key.to_owned(), text.to_owned()));
        }
    }

    /// Before the first save into eframe's storage (the browser's `localStorage`), copies
    /// every saved value that was not read whole to `key.bak` (unless a copy is already
    /// there), so that the user's text is never lost to the defaults written over it; says
    /// so in the status line. The desktop's state file keeps its own copy (`app.ron.bak`).
    pub(super) fn keep_damaged_copies(&mut self, storage: &mut dyn eframe::Storage) {
        for (key, text) in std::mem::take(&mut self.damaged_saved) {
            let copy = format!("{key}.bak");
            if storage.get_string(&copy).is_none() {
                storage.set_string(&copy, text);
                self.messages.push(format!(
                    "{key}: the unreadable saved value is kept as {copy}"
                ));
            }
        }
    }

    /// Writes the settings and every lesson's state into `storage`; a setting that the
    /// command line overrides for this run is written as it was saved.
    pub(super) fn write_state(&self, storage: &mut dyn eframe::Storage) {
        let mut settings = self.settings.clone();
        if let Some(lang) = self.saved_lang {
            settings.lang = lang;
        }
        if let Some(zoom) = self.saved_zoom {
            settings.zoom = zoom;
        }
        eframe::set_value(storage, SETTINGS_KEY, &settings);
        for l in &self.lessons {
            l.save(storage);
        }
    }

    /// Saves now and waits for the disk (desktop state file; before a scripted exit).
    #[cfg(not(target_arch = "wasm32"))]
    fn save_now(&mut self) {
        if self.options.fresh {
            return;
        }
        if let Some(mut file) = self.state.take() {
            self.write_state(&mut file);
            eframe::Storage::flush(&mut file);
            file.finish();
            for m in file.take_messages() {
                eprintln!("steradian-app: {m}");
            }
        }
    }

    /// Ends a scripted run (`--exit-after-frames`, with or without `--screenshot`) after
    /// saving: exit status 0 when the PNG (if any) was written, else the one-line reason
    /// on stderr and status 1.
    pub(super) fn finish_scripted(
        &mut self,
        ctx: &egui::Context,
        outcome: &Result<String, String>,
    ) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = ctx;
            self.save_now();
            if self.options.frame_stats {
                super::print_stats(&self.stats);
            }
            // A window close can stall under Xvfb's software Vulkan: exit at once.
            match outcome {
                Ok(_) => std::process::exit(0),
                Err(e) => {
                    eprintln!("steradian-app: --screenshot {e}");
                    std::process::exit(1);
                }
            }
        }
        #[cfg(target_arch = "wasm32")]
        {
            let _ = (outcome, &self.stats);
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }

    /// Ends a command-line override once the UI changes that setting (from then on the
    /// setting is saved as shown).
    pub(super) fn track_overrides(&mut self) {
        if self.options.lang.is_some_and(|l| l != self.settings.lang) {
            self.options.lang = None;
            self.saved_lang = None;
        }
        if self
            .options
            .scale
            .is_some_and(|z| (z - self.settings.zoom).abs() > 1e-6)
        {
            self.options.scale = None;
            self.saved_zoom = None;
        }
    }

    /// Takes a finished screenshot's outcome into the status line (and, for the scripted
    /// capture, keeps it for the exit), and the state file's messages.
    pub(super) fn poll_results(&mut self) {
        if let Some(result) = self.shot_done.lock().ok().and_then(|mut s| s.take()) {
            self.messages.push(match &result {
                Ok(m) | Err(m) => m.clone(),
            });
            if self.shot_requested {
                self.shot_outcome = Some(result);
            }
        }
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(file) = &mut self.state {
            for m in file.take_messages() {
                eprintln!("steradian-app: {m}");
                self.messages.push(m);
            }
        }
    }
}

/// The status-line message for a saved value read in part or not at all (`None` when it
/// was read whole).
fn describe_load(key: &str, loaded: &Loaded) -> Option<String> {
    match loaded {
        Loaded::Whole => None,
        Loaded::Unreadable => Some(format!("{key}: saved state unreadable, defaults used")),
        Loaded::Partial { unreadable, cut } => {
            let mut what = Vec::new();
            if !unreadable.is_empty() {
                what.push(format!("unreadable in {}", unreadable.join(", ")));
            }
            if *cut {
                what.push("cut short".to_owned());
            }
            if what.is_empty() {
                what.push("read field by field".to_owned());
            }
            Some(format!(
                "{key}: saved state {}; defaults used there, the other fields kept",
                what.join(", ")
            ))
        }
    }
}

/// A storage that answers one key with `text` and every other key from `base` (for
/// loading a lesson's state field by field); writes go nowhere.
struct Overlay<'a> {
    base: &'a dyn eframe::Storage,
    key: &'a str,
    text: &'a str,
}

impl eframe::Storage for Overlay<'_> {
    fn get_string(&self, key: &str) -> Option<String> {
        if key == self.key {
            Some(self.text.to_owned())
        } else {
            self.base.get_string(key)
        }
    }
    fn set_string(&mut self, _key: &str, _value: String) {}
    fn remove_string(&mut self, _key: &str) {}
    fn flush(&mut self) {}
}
