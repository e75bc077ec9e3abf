//! Lessons: one file each, one registry ([`registry`]). A lesson names the lecture figure
//! and formula it shows, has a short text in Russian and English, a list of steps a
//! lecturer reveals one by one, and two views: the central picture and the side panel of
//! readouts and controls. Lessons call the core for every number.

use std::any::Any;

use eframe::egui;
use steradian::scene::Scene;

use crate::i18n::Lang;

pub mod failures;
mod footprint;
mod irradiance;
mod plane_angle;
mod race;
mod rectangle_light;
mod small_patch;
mod solid_angle;
mod spherical_patch;
mod theta_phi;

pub use failures::Failures;
pub use footprint::Footprint;
pub use irradiance::Irradiance;
pub use plane_angle::PlaneAngle;
pub use race::{EstimatorRace, RaceConfig, Study as RaceStudy};
pub use rectangle_light::RectangleLight;
pub use small_patch::SmallPatch;
pub use solid_angle::SolidAngle;
pub use spherical_patch::SphericalPatch;
pub use theta_phi::ThetaPhi;

/// What a lesson gets from the app each frame.
#[derive(Debug, Clone, Copy)]
pub struct Cx {
    /// Interface language.
    pub lang: Lang,
    /// The current step (0-based, < `steps().len()`): show the pieces up to it.
    pub step: usize,
    /// Whether the wgpu renderer (and the sphere view's resources) is available.
    pub gpu: bool,
}

/// One lesson of the lecture.
pub trait Lesson {
    /// Stable identifier (used by `--lesson`, persistence and tests).
    fn id(&self) -> &'static str;
    /// Title.
    fn title(&self, lang: Lang) -> &'static str;
    /// The lecture figure it shows, e.g. "Рис. 2".
    fn figure(&self, lang: Lang) -> &'static str;
    /// The formula it shows, as text.
    fn formula(&self) -> &'static str;
    /// A short explanation.
    fn text(&self, lang: Lang) -> &'static str;
    /// The steps a lecturer reveals one by one (at least one).
    fn steps(&self, lang: Lang) -> Vec<&'static str>;
    /// The central view.
    fn view(&mut self, ui: &mut egui::Ui, cx: Cx);
    /// Readouts and controls (side panel).
    fn controls(&mut self, ui: &mut egui::Ui, cx: Cx);
    /// Restores the lesson's state saved by [`Lesson::save`]; `Err` when the saved text
    /// is unreadable (the lesson then keeps its defaults).
    ///
    /// # Errors
    /// A message naming what could not be read.
    fn load(&mut self, storage: &dyn eframe::Storage) -> Result<(), String> {
        let _ = storage;
        Ok(())
    }
    /// Saves the lesson's state.
    fn save(&self, storage: &mut dyn eframe::Storage) {
        let _ = storage;
    }
    /// Takes a preset scene (receiver and first emitter); false when the lesson has no use for it.
    fn apply_scene(&mut self, scene: &Scene) -> bool {
        let _ = scene;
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
    /// For tests and the app: downcasting to the concrete lesson.
    fn as_any_mut(&mut self) -> &mut dyn Any;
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
    ]
}

/// Loads a lesson's serialised state from eframe storage under `lesson/<id>`.
///
/// # Errors
/// When a saved value exists but cannot be read (corrupt or from an older version).
pub fn load_state<T: serde::de::DeserializeOwned>(
    storage: &dyn eframe::Storage,
    id: &str,
) -> Result<Option<T>, String> {
    let key = format!("lesson/{id}");
    if storage.get_string(&key).is_none() {
        return Ok(None);
    }
    eframe::get_value::<T>(storage, &key)
        .map(Some)
        .ok_or_else(|| format!("{key}: saved state unreadable, defaults used"))
}

/// Saves a lesson's state under `lesson/<id>`.
pub fn save_state<T: serde::Serialize>(storage: &mut dyn eframe::Storage, id: &str, value: &T) {
    eframe::set_value(storage, &format!("lesson/{id}"), value);
}

/// Common header of a lesson's side panel: figure, formula and text.
pub fn header(ui: &mut egui::Ui, lesson: &dyn Lesson, lang: Lang) {
    ui.heading(lesson.title(lang));
    ui.label(egui::RichText::new(lesson.figure(lang)).italics());
    crate::format::formula(ui, lesson.formula());
    ui.label(lesson.text(lang));
    ui.separator();
}
