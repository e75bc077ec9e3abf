//! Lessons: one file (or folder) each, one registry ([`registry`]), and the kit they are
//! built on. A lesson is a [`LessonInfo`] value (id, title, figure, formula, text, steps in
//! both languages) and a [`Lesson`]: `tick` advances its work once per frame, `controls`
//! and `view` draw the side panel and the figure, its state is saved by serde. What
//! lessons share is in [`common`] (axes, percentiles, PNG) and [`sampling`] (a sampling
//! run with its step / run / reset row). Lessons call the core by its own names for
//! every number.

use std::any::Any;

use eframe::egui;
use steradian::scene::Scene;

use crate::i18n::{Lang, Tr};

pub mod common;
#[cfg(test)]
mod doubling_example;
pub mod failures;
mod footprint;
mod irradiance;
#[cfg(test)]
mod kit_example_tests;
pub mod picture;
mod plane_angle;
mod race;
mod rectangle_light;
pub mod sampling;
mod small_patch;
mod solid_angle;
mod spherical_patch;
mod theta_phi;
mod visibility;

pub use failures::Failures;
pub use footprint::Footprint;
pub use irradiance::Irradiance;
pub use picture::Picture;
pub use plane_angle::PlaneAngle;
pub use race::{EstimatorRace, RaceConfig, Study as RaceStudy};
pub use rectangle_light::RectangleLight;
pub use small_patch::SmallPatch;
pub use solid_angle::SolidAngle;
pub use spherical_patch::SphericalPatch;
pub use theta_phi::{PLOT_MAX_N_THETA, ThetaPhi};
pub use visibility::Visibility;

/// What a lesson gets from the app each frame.
#[derive(Debug, Clone, Copy)]
pub struct Cx {
    /// Interface language.
    pub lang: Lang,
    /// The current step (0-based, < `info().steps.len()`): show the pieces up to it.
    pub step: usize,
    /// Whether the wgpu renderer (and the sphere view's resources) is available.
    pub gpu: bool,
    /// Width multiplier of figure lines and points (the Lines setting × the theme's
    /// factor, ≥ 1): figures multiply their stroke widths and point sizes by it.
    pub line: f32,
}

/// What a lesson is, written once: its id, the words of its side panel and its steps,
/// in both languages.
#[derive(Debug, Clone, Copy)]
pub struct LessonInfo {
    /// Stable identifier (used by `--lesson`, the web page's `#id`, persistence, tests).
    pub id: &'static str,
    /// Title (the lesson list, the side panel's heading).
    pub title: Tr,
    /// The lecture figure it shows, e.g. "Рис. 2".
    pub figure: Tr,
    /// The formula it shows, as text (the same in both languages).
    pub formula: &'static str,
    /// A short explanation.
    pub text: Tr,
    /// The steps a lecturer reveals one by one (at least one).
    pub steps: &'static [Tr],
}

/// A lesson's saved state: anything serde reads and writes, stored under `lesson/<id>`.
pub trait Saved {
    /// Writes the state under `key`.
    fn write(&self, storage: &mut dyn eframe::Storage, key: &str);
    /// Reads the state saved under `key` into `self`: `Ok(false)` when nothing is saved
    /// (`self` unchanged).
    ///
    /// # Errors
    /// `key: saved state unreadable, defaults used` when a saved value cannot be read
    /// (corrupt or from an older version); `self` is unchanged.
    fn read(&mut self, storage: &dyn eframe::Storage, key: &str) -> Result<bool, String>;
}

impl<T: serde::Serialize + serde::de::DeserializeOwned> Saved for T {
    fn write(&self, storage: &mut dyn eframe::Storage, key: &str) {
        eframe::set_value(storage, key, self);
    }
    fn read(&mut self, storage: &dyn eframe::Storage, key: &str) -> Result<bool, String> {
        if storage.get_string(key).is_none() {
            return Ok(false);
        }
        *self = eframe::get_value::<T>(storage, key)
            .ok_or_else(|| format!("{key}: saved state unreadable, defaults used"))?;
        Ok(true)
    }
}

/// One lesson of the lecture. The app calls, each frame, [`Lesson::tick`] (where the lesson
/// advances its work), then [`Lesson::controls`] (side panel) and [`Lesson::view`] (the
/// figure), which only draw and take input. Downcast with `as &mut dyn Any`.
pub trait Lesson: Any {
    /// What the lesson is (id, words, steps).
    fn info(&self) -> &'static LessonInfo;
    /// Advances the lesson's work by one frame's share (samples, a race's events, a
    /// case's slice), asking for the next frame while work remains. Called once per
    /// frame, before drawing, for the open lesson only.
    fn tick(&mut self, ctx: &egui::Context, cx: Cx) {
        let _ = (ctx, cx);
    }
    /// The central view.
    fn view(&mut self, ui: &mut egui::Ui, cx: Cx);
    /// Readouts and controls (side panel).
    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx);
    /// The state [`Lesson::load`] reads by serde; `None`: nothing saved.
    fn saved(&mut self) -> Option<&mut dyn Saved> {
        None
    }
    /// The same state, for [`Lesson::save`] to write.
    fn saved_ref(&self) -> Option<&dyn Saved> {
        None
    }
    /// Called after [`Lesson::load`] read a saved state (to rebuild what depends on it).
    ///
    /// # Errors
    /// A message naming what of the saved state could not be used.
    fn loaded(&mut self) -> Result<(), String> {
        Ok(())
    }
    /// Restores the state saved by [`Lesson::save`] (the lesson keeps its defaults when
    /// nothing is saved or the saved text is unreadable).
    ///
    /// # Errors
    /// A message naming what could not be read.
    fn load(&mut self, storage: &dyn eframe::Storage) -> Result<(), String> {
        let key = state_key(self.info().id);
        let read = match self.saved() {
            Some(s) => s.read(storage, &key)?,
            None => false,
        };
        if read { self.loaded() } else { Ok(()) }
    }
    /// Saves the lesson's state under `lesson/<id>`.
    fn save(&self, storage: &mut dyn eframe::Storage) {
        let key = state_key(self.info().id);
        if let Some(s) = self.saved_ref() {
            s.write(storage, &key);
        }
    }
    /// Takes a scene (a preset named `name`, or "" for a loaded file or text); false when
    /// the lesson has no use for it.
    fn apply_scene(&mut self, name: &str, scene: &Scene) -> bool {
        let _ = (name, scene);
        false
    }
    /// The lesson's current scene, for saving to TOML.
    fn scene(&self) -> Option<steradian::Result<Scene>> {
        None
    }
    /// Starts the lesson's run as its run button does (sampling, the race, the selected
    /// gallery case): the app calls it for the open lesson on the first frame when asked
    /// to (`--run`, web `?run`). False when the lesson has nothing to run.
    fn start_run(&mut self, ctx: &egui::Context) -> bool {
        let _ = ctx;
        false
    }
    /// The first step whose figure shows the lesson's run: entering it (or a later step)
    /// by navigation starts the run ([`Lesson::start_run`]) unless one has results, so no
    /// step shows an empty chart waiting for a button. `None`: nothing to run.
    fn run_from_step(&self) -> Option<usize> {
        None
    }
    /// Starts the run when its step is entered ([`Lesson::run_from_step`]); by default as
    /// [`Lesson::start_run`].
    fn auto_run(&mut self, ctx: &egui::Context) {
        self.start_run(ctx);
    }
    /// Whether the lesson has a run (running or finished) to show.
    fn has_run(&self) -> bool {
        false
    }
    /// The fraction of the lesson's long run done, in [0, 1], while it has one (the race,
    /// the picture); `None` otherwise. The web page reports it to the browser measurements.
    fn run_progress(&self) -> Option<f64> {
        None
    }
    /// The lesson's 2-D charts at `step` as data for the SVG export (`crate::svg`, the
    /// File menu's "Charts (SVG)"): empty when the lesson has none or none drawn yet.
    fn charts(&self, _lang: Lang, _step: usize) -> Vec<crate::svg::Chart> {
        Vec::new()
    }
}

impl dyn Lesson {
    /// The lesson's id ([`LessonInfo::id`]).
    #[must_use]
    pub fn id(&self) -> &'static str {
        self.info().id
    }
    /// The title in `lang`.
    #[must_use]
    pub fn title(&self, lang: Lang) -> &'static str {
        self.info().title.get(lang)
    }
    /// The steps in `lang`.
    #[must_use]
    pub fn steps(&self, lang: Lang) -> Vec<&'static str> {
        self.info().steps.iter().map(|s| s.get(lang)).collect()
    }
}

/// The storage key of a lesson's state, `lesson/<id>`.
#[must_use]
pub fn state_key(id: &str) -> String {
    format!("lesson/{id}")
}

/// All lessons, in lecture order.
#[must_use]
pub fn registry() -> Vec<Box<dyn Lesson>> {
    vec![
        Box::<PlaneAngle>::default(),
        Box::<SolidAngle>::default(),
        Box::<SmallPatch>::default(),
        Box::<Footprint>::default(),
        Box::<SphericalPatch>::default(),
        Box::<Irradiance>::default(),
        Box::<ThetaPhi>::default(),
        Box::<RectangleLight>::default(),
        Box::<EstimatorRace>::default(),
        Box::<Failures>::default(),
        Box::<Visibility>::default(),
        Box::<Picture>::default(),
    ]
}

/// Common header of a lesson's side panel: figure, formula and text.
pub fn header(ui: &mut egui::Ui, info: &LessonInfo, lang: Lang) {
    ui.heading(info.title.get(lang));
    ui.label(egui::RichText::new(info.figure.get(lang)).italics());
    crate::format::formula(ui, info.formula);
    ui.label(info.text.get(lang));
    ui.separator();
}
