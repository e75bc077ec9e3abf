//! Background jobs: a set of the core's convergence studies
//! ([`study::converge_job_every`], N × 4 per level) run to the end without blocking a frame.
//!
//! On the desktop the studies run on worker threads (one per core; each worker takes the
//! next study from a shared counter and runs it to the end, rows sent over a channel;
//! a stop flag is checked between steps). On the web, where there are no threads, the
//! studies are stepped in time slices on the UI thread ([`ConvergeJob::step`] with a
//! small budget, repeated until the slice's time is used). Either way a study's rows are
//! the same bits: the core's jobs do not depend on how their work is sliced.

use steradian::Result;
use steradian::estimate::runs::Row;
use steradian::estimate::study::{self, Spec};
use steradian::progressive::ConvergeJob;
use steradian::scene::Scene;
use web_time::{Duration, Instant};

#[cfg(not(target_arch = "wasm32"))]
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
#[cfg(not(target_arch = "wasm32"))]
use std::sync::{Arc, mpsc};

/// Samples per [`ConvergeJob::step`] call in a time slice (a few hundred µs of work).
pub const SLICE_BUDGET: u64 = 4096;

/// Samples per step on a worker thread (between two looks at the stop flag).
pub const THREAD_BUDGET: u64 = 1 << 16;

/// What a study reported.
#[derive(Debug, Clone, PartialEq)]
pub enum Event {
    /// A finished row (one N level) of study `study`, and the fitted slope so far.
    Row {
        /// Index of the study in the list given to [`Race::start`].
        study: usize,
        /// The row.
        row: Row,
        /// [`ConvergeJob::slope`] over the rows so far.
        slope: Option<f64>,
    },
    /// Fraction of study `study`'s work done.
    Progress {
        /// Index of the study.
        study: usize,
        /// In [0, 1].
        fraction: f64,
    },
    /// Study `study` failed with the core's message.
    Failed {
        /// Index of the study.
        study: usize,
        /// The core's error, as text.
        message: String,
    },
}

/// How the work is run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Worker threads (desktop only).
    Threads,
    /// Time slices on the calling thread: at least `slice` of work per [`Race::poll`], more
    /// when the page draws slowly ([`slice_length`]).
    Slices(Duration),
}

/// The longest slice of work one poll takes, however slowly the page draws.
pub const MAX_SLICE: Duration = Duration::from_millis(100);

/// The work time of the next slice: `base`, or the time spent outside the last slice
/// (`outside`: the frame's layout and drawing, the browser's own work) when that is
/// longer, at most [`MAX_SLICE`]. A page drawn at 60 frames a second keeps 8 ms slices;
/// one that takes 0.5 s to draw a frame (software rendering) gives the run 100 ms of
/// each frame instead of 8 ms, and a frame's own work still stays far below a second.
#[must_use]
pub fn slice_length(base: Duration, outside: Option<Duration>) -> Duration {
    outside.map_or(base, |o| o.clamp(base, MAX_SLICE.max(base)))
}

impl Mode {
    /// Threads on the desktop, 8 ms slices on the web.
    #[must_use]
    pub fn native_default() -> Self {
        if cfg!(target_arch = "wasm32") {
            Self::Slices(Duration::from_millis(8))
        } else {
            Self::Threads
        }
    }
}

struct Sliced {
    jobs: Vec<Option<ConvergeJob>>,
    slice: Duration,
    /// When the last slice ended (the time since is the frame's own).
    last_end: Option<Instant>,
    next: usize,
    /// Events not yet reported (studies that could not be built).
    pending: Vec<Event>,
}

#[cfg(not(target_arch = "wasm32"))]
struct Threaded {
    rx: mpsc::Receiver<Event>,
    cancel: Arc<AtomicBool>,
    workers: Vec<std::thread::JoinHandle<()>>,
}

enum Runner {
    Sliced(Sliced),
    #[cfg(not(target_arch = "wasm32"))]
    Threaded(Threaded),
}

/// Several convergence studies of one scene, running.
pub struct Race {
    runner: Runner,
    progress: Vec<f64>,
    finished: Vec<bool>,
    started: Instant,
    elapsed: Option<Duration>,
    cancelled: bool,
    /// Events received before a stop, not yet returned by [`Race::poll`].
    held: Vec<Event>,
}

impl Race {
    /// Starts `specs` on `scene`. `repaint` is called (from any thread) when new rows
    /// are ready.
    #[must_use]
    pub fn start(
        scene: &Scene,
        specs: &[Spec],
        mode: Mode,
        repaint: impl Fn() + Send + Sync + 'static,
    ) -> Self {
        let n = specs.len();
        let runner = match mode {
            #[cfg(not(target_arch = "wasm32"))]
            Mode::Threads => Runner::Threaded(spawn(scene, specs, repaint)),
            #[cfg(target_arch = "wasm32")]
            Mode::Threads => {
                let _ = repaint;
                Runner::Sliced(sliced(scene, specs, Duration::from_millis(8)))
            }
            Mode::Slices(slice) => {
                let _ = repaint;
                Runner::Sliced(sliced(scene, specs, slice))
            }
        };
        Self {
            runner,
            progress: vec![0.0; n],
            finished: vec![false; n],
            started: Instant::now(),
            elapsed: None,
            cancelled: false,
            held: Vec::new(),
        }
    }

    /// Collects what the studies reported since the last call; in slice mode, first does
    /// one slice of work (about the slice's time, at least one step).
    pub fn poll(&mut self) -> Vec<Event> {
        let mut events = std::mem::take(&mut self.held);
        if !self.cancelled {
            match &mut self.runner {
                Runner::Sliced(s) => events.extend(s.slice()),
                #[cfg(not(target_arch = "wasm32"))]
                Runner::Threaded(t) => events.extend(t.rx.try_iter()),
            }
        }
        for e in &events {
            match e {
                Event::Progress { study, fraction } => self.progress[*study] = *fraction,
                Event::Failed { study, .. } => self.finished[*study] = true,
                Event::Row { .. } => {}
            }
        }
        // A study is finished when its progress reaches 1 (the last event it sends).
        for (f, p) in self.finished.iter_mut().zip(&self.progress) {
            if *p >= 1.0 {
                *f = true;
            }
        }
        if self.elapsed.is_none() && self.is_done() {
            self.elapsed = Some(self.started.elapsed());
            #[cfg(not(target_arch = "wasm32"))]
            if let Runner::Threaded(t) = &mut self.runner {
                for w in t.workers.drain(..) {
                    let _ = w.join();
                }
            }
        }
        events
    }

    /// Stops the studies: worker threads stop at their next step, slices at once. Rows
    /// reported before the stop are still returned by the next [`Race::poll`]; none after.
    pub fn stop(&mut self) {
        if self.cancelled {
            return;
        }
        self.cancelled = true;
        match &mut self.runner {
            Runner::Sliced(s) => {
                self.held.append(&mut s.pending);
                s.jobs.iter_mut().for_each(|j| *j = None);
            }
            #[cfg(not(target_arch = "wasm32"))]
            Runner::Threaded(t) => {
                t.cancel.store(true, Ordering::Relaxed);
                // What was sent before the stop is kept; anything a worker sends while
                // finishing its step is dropped.
                self.held.extend(t.rx.try_iter());
            }
        }
        if self.elapsed.is_none() {
            self.elapsed = Some(self.started.elapsed());
        }
    }

    /// True when stopped.
    #[must_use]
    pub fn is_cancelled(&self) -> bool {
        self.cancelled
    }

    /// True when every study has finished (or failed), or the race was stopped.
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.cancelled || self.finished.iter().all(|&f| f)
    }

    /// Fraction of all studies' work done, in [0, 1] (each study counts equally).
    #[must_use]
    pub fn progress(&self) -> f64 {
        if self.progress.is_empty() {
            1.0
        } else {
            self.progress.iter().sum::<f64>() / self.progress.len() as f64
        }
    }

    /// Wall-clock time from the start to the end (so far while running).
    #[must_use]
    pub fn elapsed(&self) -> Duration {
        self.elapsed.unwrap_or_else(|| self.started.elapsed())
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Drop for Race {
    fn drop(&mut self) {
        // Dropping a running race stops its workers (they are not joined: a step ends soon).
        if let Runner::Threaded(t) = &self.runner {
            t.cancel.store(true, Ordering::Relaxed);
        }
    }
}

/// N grows fourfold from one level to the next in a race: enough points for the log-log
/// charts, and the levels below N = 10⁶ add a third to the work instead of doubling it.
pub const LEVEL_FACTOR: u64 = 4;

/// The study a race runs for `spec` ([`study::converge_job_every`] with [`LEVEL_FACTOR`]).
///
/// # Errors
/// The core's error for a bad spec.
pub fn build(scene: &Scene, spec: &Spec) -> Result<ConvergeJob> {
    study::converge_job_every(scene, spec, LEVEL_FACTOR)
}

fn sliced(scene: &Scene, specs: &[Spec], slice: Duration) -> Sliced {
    let mut pending = Vec::new();
    let jobs = specs
        .iter()
        .enumerate()
        .map(|(i, s)| match build(scene, s) {
            Ok(j) => Some(j),
            Err(e) => {
                pending.push(Event::Failed {
                    study: i,
                    message: e.to_string(),
                });
                None
            }
        })
        .collect();
    Sliced {
        jobs,
        slice,
        last_end: None,
        next: 0,
        pending,
    }
}

impl Sliced {
    fn slice(&mut self) -> Vec<Event> {
        let t0 = Instant::now();
        let budget = slice_length(self.slice, self.last_end.map(|e| t0.duration_since(e)));
        let mut events = std::mem::take(&mut self.pending);
        let n = self.jobs.len();
        // Round robin over the unfinished studies, so that every curve grows together.
        while let Some(i) = (0..n)
            .map(|k| (self.next + k) % n)
            .find(|&i| self.jobs[i].is_some())
        {
            self.next = (i + 1) % n;
            if let Some(job) = &mut self.jobs[i] {
                match job.step(SLICE_BUDGET) {
                    Ok(rows) => {
                        for row in rows {
                            events.push(Event::Row {
                                study: i,
                                row,
                                slope: job.slope(),
                            });
                        }
                        events.push(Event::Progress {
                            study: i,
                            fraction: if job.is_done() { 1.0 } else { job.progress() },
                        });
                        if job.is_done() {
                            self.jobs[i] = None;
                        }
                    }
                    Err(e) => {
                        events.push(Event::Failed {
                            study: i,
                            message: e.to_string(),
                        });
                        self.jobs[i] = None;
                    }
                }
            }
            if t0.elapsed() >= budget {
                break;
            }
        }
        self.last_end = Some(Instant::now());
        events
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn spawn(scene: &Scene, specs: &[Spec], repaint: impl Fn() + Send + Sync + 'static) -> Threaded {
    let (tx, rx) = mpsc::channel();
    let cancel = Arc::new(AtomicBool::new(false));
    let next = Arc::new(AtomicUsize::new(0));
    let specs: Arc<Vec<Spec>> = Arc::new(specs.to_vec());
    let repaint = Arc::new(repaint);
    let threads = std::thread::available_parallelism()
        .map_or(1, std::num::NonZero::get)
        .min(specs.len().max(1));
    let workers = (0..threads)
        .map(|_| {
            let (tx, cancel, next, specs, repaint) = (
                tx.clone(),
                Arc::clone(&cancel),
                Arc::clone(&next),
                Arc::clone(&specs),
                Arc::clone(&repaint),
            );
            let scene = scene.clone();
            std::thread::spawn(move || {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(spec) = specs.get(i) else { break };
                    run_one(&scene, i, spec, &cancel, &tx, repaint.as_ref());
                    if cancel.load(Ordering::Relaxed) {
                        break;
                    }
                }
            })
        })
        .collect();
    Threaded {
        rx,
        cancel,
        workers,
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn run_one(
    scene: &Scene,
    i: usize,
    spec: &Spec,
    cancel: &AtomicBool,
    tx: &mpsc::Sender<Event>,
    repaint: &(dyn Fn() + Send + Sync),
) {
    let mut job = match build(scene, spec) {
        Ok(j) => j,
        Err(e) => {
            let _ = tx.send(Event::Failed {
                study: i,
                message: e.to_string(),
            });
            repaint();
            return;
        }
    };
    while !job.is_done() {
        if cancel.load(Ordering::Relaxed) {
            return;
        }
        match job.step(THREAD_BUDGET) {
            Ok(rows) => {
                let any = !rows.is_empty();
                for row in rows {
                    let _ = tx.send(Event::Row {
                        study: i,
                        row,
                        slope: job.slope(),
                    });
                }
                let _ = tx.send(Event::Progress {
                    study: i,
                    fraction: if job.is_done() { 1.0 } else { job.progress() },
                });
                if any || job.is_done() {
                    repaint();
                }
            }
            Err(e) => {
                let _ = tx.send(Event::Failed {
                    study: i,
                    message: e.to_string(),
                });
                repaint();
                return;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use steradian::estimate::estimators::EstimatorKind;
    use steradian::sampling::points::PointSet;

    fn scene() -> Scene {
        Scene::from_toml_str(include_str!("../../../assets/scenes/rectangle_light.toml"))
            .expect("the preset parses")
    }

    fn specs() -> Vec<Spec> {
        [
            (EstimatorKind::Area, PointSet::Random),
            (EstimatorKind::SolidAngle, PointSet::Sobol),
            (EstimatorKind::CosineHemisphere, PointSet::Jittered),
            (EstimatorKind::QuadratureGauss, PointSet::Random),
        ]
        .into_iter()
        .map(|(estimator, points)| Spec {
            estimator,
            points,
            samples: 1 << 13,
            runs: 3,
            seed: 11,
        })
        .collect()
    }

    /// Rows per study, timing set to 0.
    fn collect(mode: Mode) -> Vec<Vec<Row>> {
        let specs = specs();
        let mut race = Race::start(&scene(), &specs, mode, || {});
        let mut rows = vec![Vec::new(); specs.len()];
        let t0 = std::time::Instant::now();
        while !race.is_done() {
            for e in race.poll() {
                if let Event::Row { study, row, .. } = e {
                    rows[study].push(Row {
                        seconds: 0.0,
                        ..row
                    });
                }
            }
            assert!(t0.elapsed().as_secs() < 120, "the race ends");
            std::thread::yield_now();
        }
        for e in race.poll() {
            if let Event::Row { study, row, .. } = e {
                rows[study].push(Row {
                    seconds: 0.0,
                    ..row
                });
            }
        }
        rows
    }

    #[test]
    fn slices_grow_with_a_slow_frame_up_to_the_cap() {
        let ms = Duration::from_millis;
        assert_eq!(slice_length(ms(8), None), ms(8), "the first slice");
        assert_eq!(
            slice_length(ms(8), Some(ms(5))),
            ms(8),
            "a fast page keeps the base"
        );
        assert_eq!(
            slice_length(ms(8), Some(ms(40))),
            ms(40),
            "as long as the frame's own time"
        );
        assert_eq!(
            slice_length(ms(8), Some(ms(600))),
            MAX_SLICE,
            "at most the cap"
        );
        assert_eq!(
            slice_length(ms(300), Some(ms(600))),
            ms(300),
            "a base above the cap stays"
        );
    }

    #[test]
    fn threads_and_slices_give_the_same_rows_as_the_core_job() {
        let threaded = collect(Mode::Threads);
        let sliced = collect(Mode::Slices(Duration::from_micros(200)));
        assert_eq!(threaded, sliced, "same rows, timing aside");
        for (spec, rows) in specs().iter().zip(&threaded) {
            let mut job = build(&scene(), spec).expect("a job");
            job.step(u64::MAX).expect("runs");
            let direct: Vec<Row> = job
                .rows()
                .iter()
                .map(|r| Row { seconds: 0.0, ..*r })
                .collect();
            assert_eq!(rows, &direct, "{:?}: the core's rows", spec.estimator);
        }
    }

    #[test]
    fn stop_cancels_both_runners() {
        for mode in [Mode::Threads, Mode::Slices(Duration::from_micros(100))] {
            let spec = Spec {
                estimator: EstimatorKind::CosineHemisphere,
                points: PointSet::Random,
                samples: 1 << 24,
                runs: 64,
                seed: 1,
            };
            let mut race = Race::start(&scene(), &[spec], mode, || {});
            let _ = race.poll();
            race.stop();
            assert!(race.is_done() && race.is_cancelled(), "{mode:?}: stopped");
            assert!(race.progress() < 0.5, "{mode:?}: far from the end");
            let _ = race.poll();
        }
    }
}
