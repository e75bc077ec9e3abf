//! The sampling run lessons share: a run built from the lesson's settings (rebuilt, paused,
//! when they change), advanced a few samples per frame in [`SamplingRun::tick`], with the
//! step / run / reset row, the point-set, N, seed and per-frame controls, and the caveat
//! shown with jittered points.

use eframe::egui;
use steradian::sampling::points::PointSet;

use crate::i18n::Lang;

/// The point sets a sampling lesson offers, by index into this list.
pub const POINTS: [PointSet; 3] = [PointSet::Random, PointSet::Jittered, PointSet::Sobol];

/// The sample counts N a run can have.
pub const SAMPLE_COUNTS: [u64; 4] = [64, 256, 1024, 4096];

/// The point set at `index` into [`POINTS`] (the last one past the end).
#[must_use]
pub fn point_set(index: usize) -> PointSet {
    POINTS[index.min(POINTS.len() - 1)]
}

/// A run that takes samples.
pub trait Samples {
    /// Takes the next `count` samples (fewer at the run's end); true when the run is complete.
    fn take(&mut self, count: u64) -> bool;
}

/// A lesson's sampling run: the run of the settings `S` it was built from, and whether
/// samples are taken each frame.
pub struct SamplingRun<S, R> {
    built: Option<(S, R)>,
    /// Whether samples are taken each frame.
    pub running: bool,
    generation: u64,
    build: fn(&S) -> R,
}

impl<S: Clone + PartialEq, R: Samples> SamplingRun<S, R> {
    /// No run yet; `build` makes the run of given settings (no samples taken).
    #[must_use]
    pub fn new(build: fn(&S) -> R) -> Self {
        Self {
            built: None,
            running: false,
            generation: 0,
            build,
        }
    }

    /// Builds the run of `settings` unless it is built already; a new run starts paused.
    /// True when it built one.
    pub fn ensure(&mut self, settings: &S) -> bool {
        if self.built.as_ref().is_some_and(|(s, _)| s == settings) {
            return false;
        }
        self.built = Some((settings.clone(), (self.build)(settings)));
        self.generation += 1;
        self.running = false;
        true
    }

    /// The settings of the run and the run, once built.
    #[must_use]
    pub fn get(&self) -> Option<&(S, R)> {
        self.built.as_ref()
    }

    /// The run, once built.
    #[must_use]
    pub fn run(&self) -> Option<&R> {
        self.built.as_ref().map(|(_, r)| r)
    }

    /// Counts the runs built, so that a view can tell a new run from the old one.
    #[must_use]
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Takes the next `count` samples of the run of `settings`; pauses at its end.
    pub fn take(&mut self, settings: &S, count: u64) {
        self.ensure(settings);
        if let Some((_, run)) = &mut self.built
            && run.take(count)
        {
            self.running = false;
        }
    }

    /// Starts the run of `settings` over (no samples taken, paused).
    pub fn reset(&mut self, settings: &S) {
        self.built = None;
        self.ensure(settings);
    }

    /// Starts taking samples every frame, as the run button does.
    pub fn start(&mut self, ctx: &egui::Context, settings: &S) {
        self.ensure(settings);
        self.running = true;
        ctx.request_repaint();
    }

    /// One frame's work: (re)builds the run for `settings`, and while running takes
    /// `per_frame` samples and asks for the next frame.
    pub fn tick(&mut self, ctx: &egui::Context, settings: &S, per_frame: u32) {
        if self.ensure(settings) {
            ctx.request_repaint();
        }
        if self.running {
            self.take(settings, u64::from(per_frame.max(1)));
            ctx.request_repaint();
        }
    }

    /// The row of buttons: "step" takes one sample (and pauses), "run" / "pause" toggles
    /// the samples per frame, "reset" starts over.
    pub fn row(&mut self, ui: &mut egui::Ui, lang: Lang, settings: &S) {
        ui.horizontal(|ui| {
            if ui.button(lang.tr("шаг", "step")).clicked() {
                self.running = false;
                self.take(settings, 1);
            }
            let run_text = if self.running {
                lang.tr("пауза", "pause")
            } else {
                lang.tr("пуск", "run")
            };
            if ui.button(run_text).clicked() {
                self.running = !self.running;
            }
            if ui.button(lang.tr("сброс", "reset")).clicked() {
                self.reset(settings);
            }
        });
    }
}

/// Appends (log₁₀ N, log₁₀ |relative error|) of `est` against `exact` to a convergence
/// plot's `history`; nothing without a reference or while the error is 0.
pub fn push_history(
    history: &mut Vec<[f64; 2]>,
    est: &steradian::progressive::RunningEstimate,
    exact: Option<f64>,
) {
    if let Some(e) = exact {
        let rel = est.relative_error(e).abs();
        if rel > 0.0 {
            history.push([(est.count() as f64).log10(), rel.log10()]);
        }
    }
}

/// The readouts of one method's running estimate under `name`: N, then (once there is a
/// sample) the estimate E and (from two samples on, one sample has no standard error)
/// its standard error. Returns whether any sample was taken.
pub fn estimate_readouts(
    ui: &mut egui::Ui,
    name: &str,
    est: &steradian::progressive::RunningEstimate,
    lang: crate::i18n::Lang,
) -> bool {
    ui.label(egui::RichText::new(format!("{name}: N = {}", est.count())).monospace());
    if est.count() == 0 {
        return false;
    }
    crate::format::readout(
        ui,
        &format!("{name}: {}", lang.tr("оценка E", "estimate E")),
        &Ok(est.mean()),
        "W/m²",
    );
    if est.count() > 1 {
        crate::format::readout(
            ui,
            &format!("{name}: {}", lang.tr("ст. ошибка", "std. error")),
            &Ok(est.std_error()),
            "W/m²",
        );
    }
    true
}

/// A lesson with a [`SamplingRun`]: taking samples, starting over and the running state
/// from the run and the lesson's settings (the lesson gives the two; the rest is here).
pub trait Sampled {
    /// The settings the run is built from.
    type Settings: Clone + PartialEq;
    /// The run.
    type Run: Samples;
    /// The run and the settings it follows.
    fn sampling(&mut self) -> (&mut SamplingRun<Self::Settings, Self::Run>, &Self::Settings);
    /// The run.
    fn sampling_run(&self) -> &SamplingRun<Self::Settings, Self::Run>;

    /// Takes the next `count` samples of the run (fewer at its end).
    fn take(&mut self, count: u64) {
        let (run, settings) = self.sampling();
        run.take(settings, count);
    }
    /// Starts the run over (no samples taken).
    fn reset(&mut self) {
        let (run, settings) = self.sampling();
        run.reset(settings);
    }
    /// Whether samples are being taken each frame.
    fn is_running(&self) -> bool {
        self.sampling_run().running
    }
}

/// The run controls: point set (index into [`POINTS`], with [`jittered_note`]), N (one
/// of [`SAMPLE_COUNTS`]), seed and samples per frame (1..=`max_per_frame`).
pub fn run_controls(
    ui: &mut egui::Ui,
    lang: Lang,
    (points, samples, seed, per_frame): (&mut usize, &mut u64, &mut u64, &mut u32),
    max_per_frame: u32,
) {
    egui::ComboBox::from_label(lang.tr("точки", "points"))
        .selected_text(crate::i18n::points_name(point_set(*points), lang))
        .show_ui(ui, |ui| {
            for (i, p) in POINTS.iter().enumerate() {
                ui.selectable_value(points, i, crate::i18n::points_name(*p, lang));
            }
        });
    if POINTS.get(*points) == Some(&PointSet::Jittered) {
        jittered_note(ui, lang);
    }
    egui::ComboBox::from_label("N")
        .selected_text(samples.to_string())
        .show_ui(ui, |ui| {
            for n in SAMPLE_COUNTS {
                ui.selectable_value(samples, n, n.to_string());
            }
        });
    ui.horizontal(|ui| {
        let label = ui.label(lang.tr("начальное значение (seed)", "seed"));
        ui.add(egui::DragValue::new(seed).range(0..=1_000_000))
            .labelled_by(label.id);
    });
    ui.add(
        egui::Slider::new(per_frame, 1..=max_per_frame)
            .text(lang.tr("выборок за кадр", "samples per frame")),
    );
}

/// The caveat shown with jittered points: the strata are laid out for the whole run.
pub fn jittered_note(ui: &mut egui::Ui, lang: Lang) {
    ui.label(
        egui::RichText::new(lang.tr(
            "точки со сдвигом в ячейке: страты рассчитаны на всё N, поэтому первые k < N \
             точек покрывают лишь часть квадрата; промежуточная оценка — не оценка по k \
             точкам, верна только итоговая, при N.",
            "jittered: the strata are laid out for the whole N, so the first k < N points \
             cover part of the square only; the running estimate is not a k-point estimate, \
             only the final one at N is.",
        ))
        .small()
        .color(ui.visuals().warn_fg_color),
    );
}

/// The [`Lesson`](super::Lesson) methods that every lesson with a `run:
/// SamplingRun<Settings, _>` field and a `settings: Settings` field (with `per_frame`) writes
/// the same way: `tick` takes the frame's samples, the settings are the saved state,
/// `start_run` runs as the run button does, `has_run` once the run is built. Expands inside
/// `impl Lesson for …` (lessons 6, 8 and 11).
macro_rules! sampling_lesson_methods {
    () => {
        fn tick(&mut self, ctx: &eframe::egui::Context, _cx: $crate::lessons::Cx) {
            self.run.tick(ctx, &self.settings, self.settings.per_frame);
        }
        fn saved(&mut self) -> Option<&mut dyn $crate::lessons::Saved> {
            Some(&mut self.settings)
        }
        fn saved_ref(&self) -> Option<&dyn $crate::lessons::Saved> {
            Some(&self.settings)
        }
        /// Takes samples every frame, as the run button does.
        fn start_run(&mut self, ctx: &eframe::egui::Context) -> bool {
            self.run.start(ctx, &self.settings);
            true
        }
        fn has_run(&self) -> bool {
            self.run.get().is_some()
        }
    };
}
pub(crate) use sampling_lesson_methods;

/// `impl Sampled for $lesson` over its `run: SamplingRun<Settings, $run>` and `settings:
/// Settings` fields (lessons 6, 8 and 11 wrote the same six lines each).
macro_rules! impl_sampled {
    ($lesson:ty, $run:ty) => {
        impl $crate::lessons::sampling::Sampled for $lesson {
            type Settings = Settings;
            type Run = $run;
            fn sampling(
                &mut self,
            ) -> (
                &mut $crate::lessons::sampling::SamplingRun<Settings, $run>,
                &Settings,
            ) {
                (&mut self.run, &self.settings)
            }
            fn sampling_run(&self) -> &$crate::lessons::sampling::SamplingRun<Settings, $run> {
                &self.run
            }
        }
    };
}
pub(crate) use impl_sampled;

/// The `Lesson` methods of a sampling lesson whose settings can carry a scene from the
/// Scene menu (`settings.scene_toml`, `settings.scene_name`, and `settings.scene()` that
/// prefers it): `apply_scene` keeps the scene's TOML and name, `scene` is the settings'
/// scene (lessons 6 and 8).
macro_rules! menu_scene_methods {
    () => {
        fn apply_scene(&mut self, name: &str, scene: &steradian::scene::Scene) -> bool {
            self.settings.scene_toml = Some(scene.to_toml_string());
            name.clone_into(&mut self.settings.scene_name);
            true
        }
        fn scene(&self) -> Option<steradian::Result<steradian::scene::Scene>> {
            Some(self.settings.scene())
        }
    };
}
pub(crate) use menu_scene_methods;
