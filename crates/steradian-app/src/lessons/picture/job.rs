//! The picture lesson's work, run without blocking a frame: first the exact image of the
//! floor (row by row, the core's [`picture::exact_rows`]), then Monte Carlo passes for
//! every estimator in turn, the shown one first ([`Spec::first`]; the core's
//! [`picture::estimate_rows_passes`]). Pass p has
//! [`pass_spp`]`(p)` samples per pixel (1, 1, 2, 4, …) and its own seed, so that after
//! pass p an estimator's image is the mean of 2ᵖ samples per pixel; a pass is merged into
//! the shown image only when all its rows are in, and the image's RMSE against the exact
//! one is recorded then. The first [`FIRST_GROUP`] passes (to 16 samples per pixel) are
//! computed together, row by row, so that each pixel's estimator is set up once for them
//! (the setup costs about as much as tens of samples); later passes one at a time.
//!
//! On the desktop one worker thread takes the items in order (each item a few rows, which
//! the core spreads over the rayon pool) and sends them over a channel, looking at a stop
//! flag between items. On the web the items are done one row at a time in time slices (as
//! long as the page's own time per frame, 8 to 100 ms: `jobs::slice_length`) on
//! the UI thread. Every pixel of every pass is a pure function of (scene, floor, seed,
//! pass, pixel), so both give the same bits.

use std::ops::Range;

use std::sync::Arc;
use steradian::estimate::estimators::EstimatorKind;
use steradian::picture::{self, Floor};
use steradian::scene::Scene;
use web_time::{Duration, Instant};

#[cfg(not(target_arch = "wasm32"))]
use std::sync::atomic::{AtomicBool, Ordering};
#[cfg(not(target_arch = "wasm32"))]
use std::sync::mpsc;

/// What to compute: the scene's irradiance over `floor` at `width` × `height` pixels,
/// exactly and by each of `kinds` up to `max_spp` samples per pixel.
#[derive(Debug, Clone)]
pub struct Spec {
    /// The scene (its receiver is ignored: each pixel is one).
    pub scene: Scene,
    /// The floor of receivers.
    pub floor: Floor,
    /// Columns (along the floor's first edge).
    pub width: usize,
    /// Rows (along the second edge).
    pub height: usize,
    /// The estimators, each with its own image.
    pub kinds: Vec<EstimatorKind>,
    /// The seed of pass 0; pass p uses `seed + p`.
    pub seed: u64,
    /// Samples per pixel of the last pass's image (a power of two).
    pub max_spp: u32,
    /// The estimator (an index into `kinds`) whose passes come first in every group of
    /// passes: the one whose image is shown, so that it is the first to refine.
    pub first: usize,
}

/// Samples per pixel of pass `p`: 1 for p = 0, else 2ᵖ⁻¹, so that passes 0..=p hold 2ᵖ.
#[must_use]
pub fn pass_spp(p: u32) -> u32 {
    if p == 0 { 1 } else { 1 << (p - 1).min(30) }
}

/// The number of passes that reach `max_spp` samples per pixel (log₂ of it, plus one).
#[must_use]
pub fn passes(max_spp: u32) -> u32 {
    max_spp.max(1).ilog2() + 1
}

/// Passes computed together as the first piece of work of each estimator: passes
/// 0..=4, 1 + 1 + 2 + 4 + 8 = 16 samples per pixel.
pub const FIRST_GROUP: u32 = 5;

/// The groups of passes computed together: `0..FIRST_GROUP` (or fewer), then one pass
/// per group up to the last of [`passes`]`(max_spp)`.
#[must_use]
pub fn groups(max_spp: u32) -> Vec<Range<u32>> {
    let n = passes(max_spp);
    let first = FIRST_GROUP.min(n);
    std::iter::once(0..first)
        .chain((first..n).map(|p| p..p + 1))
        .collect()
}

/// One piece of work: rows of the exact image, or rows of a group of passes of one
/// estimator.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Work {
    /// Exact values.
    Exact,
    /// Passes `passes` of estimator `kind` (an index into [`Spec::kinds`]).
    Passes {
        /// Index into the spec's estimators.
        kind: usize,
        /// The passes.
        passes: Range<u32>,
    },
}

/// What a finished piece of work holds: rows of the exact image, or rows of one pass of
/// one estimator.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Task {
    /// Exact values.
    Exact,
    /// Pass `pass` of estimator `kind` (an index into [`Spec::kinds`]).
    Pass {
        /// Index into the spec's estimators.
        kind: usize,
        /// The pass.
        pass: u32,
    },
}

/// A finished piece of work: its task, rows and values (row-major) or the core's error.
#[derive(Debug, Clone)]
pub struct Done {
    /// What was computed.
    pub task: Task,
    /// The rows it covers.
    pub rows: Range<usize>,
    /// The values, `rows.len() × width`, W/m²; or the core's message.
    pub values: Result<Vec<f64>, String>,
}

impl Spec {
    /// The estimator computed `k`-th within a group of passes: [`Spec::first`], then the
    /// others in their order.
    #[must_use]
    pub fn kind_in_group(&self, k: usize) -> usize {
        let first = self.first.min(self.kinds.len().saturating_sub(1));
        match k {
            0 => first,
            k if k <= first => k - 1,
            k => k,
        }
    }

    /// The `index`-th piece of work when each piece is `chunk` rows: the exact image's
    /// rows first, then the first group of passes of every estimator ([`Spec::first`]'s
    /// first), the second group of every estimator, … ([`groups`]); `None` past the end.
    #[must_use]
    pub fn item(&self, index: usize, chunk: usize) -> Option<(Work, Range<usize>)> {
        let per_image = self.height.div_ceil(chunk);
        let rows = |k: usize| k * chunk..((k + 1) * chunk).min(self.height);
        if index < per_image {
            return Some((Work::Exact, rows(index)));
        }
        let rest = index - per_image;
        let image = rest / per_image;
        let (group, kind) = (
            image / self.kinds.len().max(1),
            image % self.kinds.len().max(1),
        );
        let passes = groups(self.max_spp).into_iter().nth(group)?;
        if self.kinds.is_empty() {
            return None;
        }
        let kind = self.kind_in_group(kind);
        Some((Work::Passes { kind, passes }, rows(rest % per_image)))
    }

    /// The number of pieces of work of `chunk` rows.
    #[must_use]
    pub fn items(&self, chunk: usize) -> usize {
        let per_image = self.height.div_ceil(chunk);
        per_image * (1 + self.kinds.len() * groups(self.max_spp).len())
    }

    /// Computes one piece of work with the core: one [`Done`] per pass (one for the
    /// exact rows).
    #[must_use]
    pub fn compute(&self, work: &Work, rows: Range<usize>) -> Vec<Done> {
        match work {
            Work::Exact => vec![Done {
                task: Task::Exact,
                rows: rows.clone(),
                values: picture::exact_rows(
                    &self.scene,
                    &self.floor,
                    self.width,
                    self.height,
                    rows,
                )
                .map_err(|e| e.to_string()),
            }],
            Work::Passes { kind, passes } => {
                let list: Vec<(u32, u64)> = passes
                    .clone()
                    .map(|p| (pass_spp(p), self.seed.wrapping_add(u64::from(p))))
                    .collect();
                let values = picture::estimate_rows_passes(
                    &self.scene,
                    &self.floor,
                    self.width,
                    self.height,
                    self.kinds[*kind],
                    &list,
                    rows.clone(),
                );
                passes
                    .clone()
                    .enumerate()
                    .map(|(n, pass)| Done {
                        task: Task::Pass { kind: *kind, pass },
                        rows: rows.clone(),
                        values: match &values {
                            Ok(v) => Ok(v[n].clone()),
                            Err(e) => Err(e.to_string()),
                        },
                    })
                    .collect()
            }
        }
    }
}

/// Rows per piece of work on a worker thread (the core splits them over its pool).
#[cfg(not(target_arch = "wasm32"))]
const THREAD_CHUNK: usize = 8;

/// The worker asks for a frame at most every this long while rows come in (and whenever an
/// image's last rows are in).
#[cfg(not(target_arch = "wasm32"))]
const REPAINT_EVERY: Duration = Duration::from_millis(100);

enum Runner {
    /// Web: items of one row, done in slices of at least `slice` per poll, longer when the
    /// page draws slowly (`jobs::slice_length`; `last_end`: when the last slice ended).
    Sliced {
        next: usize,
        slice: Duration,
        last_end: Option<Instant>,
    },
    #[cfg(not(target_arch = "wasm32"))]
    Threaded {
        rx: mpsc::Receiver<Vec<Done>>,
        cancel: Arc<AtomicBool>,
        worker: Option<std::thread::JoinHandle<()>>,
    },
}

/// The work of one [`Spec`], running.
pub struct Job {
    spec: Arc<Spec>,
    runner: Runner,
    done_items: usize,
    total_items: usize,
    started: Instant,
    elapsed: Option<Duration>,
}

impl Job {
    /// Starts `spec`: on a worker thread when `threads` (desktop only), else in slices of
    /// `slice` per [`Job::poll`]. `repaint` is called from the worker when items are ready.
    #[must_use]
    pub fn start(
        spec: Spec,
        threads: bool,
        slice: Duration,
        repaint: impl Fn() + Send + Sync + 'static,
    ) -> Self {
        let spec = Arc::new(spec);
        #[cfg(not(target_arch = "wasm32"))]
        if threads {
            let total_items = spec.items(THREAD_CHUNK);
            let cancel = Arc::new(AtomicBool::new(false));
            let (tx, rx) = mpsc::channel();
            let (s, c) = (Arc::clone(&spec), Arc::clone(&cancel));
            let worker = std::thread::spawn(move || {
                let mut k = 0;
                let mut shown = Instant::now();
                while !c.load(Ordering::Relaxed) {
                    let Some((work, rows)) = s.item(k, THREAD_CHUNK) else {
                        break;
                    };
                    // An image's last rows, or a tenth of a second since the last frame:
                    // a frame per item would cost a core's worth of drawing (software
                    // rendering) beside the work.
                    let ends_image = rows.end >= s.height;
                    if tx.send(s.compute(&work, rows)).is_err() {
                        break;
                    }
                    if ends_image || shown.elapsed() >= REPAINT_EVERY {
                        repaint();
                        shown = Instant::now();
                    }
                    k += 1;
                }
            });
            return Self {
                spec,
                runner: Runner::Threaded {
                    rx,
                    cancel,
                    worker: Some(worker),
                },
                done_items: 0,
                total_items,
                started: Instant::now(),
                elapsed: None,
            };
        }
        let _ = (threads, repaint);
        let total_items = spec.items(1);
        Self {
            spec,
            runner: Runner::Sliced {
                next: 0,
                slice,
                last_end: None,
            },
            done_items: 0,
            total_items,
            started: Instant::now(),
            elapsed: None,
        }
    }

    /// The spec being computed.
    #[must_use]
    pub fn spec(&self) -> &Spec {
        &self.spec
    }

    /// What finished since the last call, in order; in slice mode, first does one slice
    /// of work (at least one row).
    pub fn poll(&mut self) -> Vec<Done> {
        let items: Vec<Vec<Done>> = match &mut self.runner {
            Runner::Sliced {
                next,
                slice,
                last_end,
            } => {
                let t0 = Instant::now();
                let budget =
                    crate::jobs::slice_length(*slice, last_end.map(|e| t0.duration_since(e)));
                let mut out = Vec::new();
                while let Some((work, rows)) = self.spec.item(*next, 1) {
                    out.push(self.spec.compute(&work, rows));
                    *next += 1;
                    if t0.elapsed() >= budget {
                        break;
                    }
                }
                *last_end = Some(Instant::now());
                out
            }
            #[cfg(not(target_arch = "wasm32"))]
            Runner::Threaded { rx, .. } => rx.try_iter().collect(),
        };
        self.done_items += items.len();
        let out: Vec<Done> = items.into_iter().flatten().collect();
        if self.elapsed.is_none() && self.is_done() {
            self.elapsed = Some(self.started.elapsed());
        }
        out
    }

    /// Whether the work advances only in frames (slice mode, not finished): then every
    /// frame should ask for the next. A worker thread asks for a frame itself when it has
    /// items ready, so the UI does not redraw in between (on a machine with few cores the
    /// frames would take the time the work needs).
    #[must_use]
    pub fn needs_frames(&self) -> bool {
        matches!(self.runner, Runner::Sliced { .. }) && !self.is_done()
    }

    /// Whether every item is in.
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.done_items >= self.total_items
    }

    /// Fraction of the items in, in [0, 1].
    #[must_use]
    pub fn progress(&self) -> f64 {
        self.done_items as f64 / self.total_items.max(1) as f64
    }

    /// Time since the start, frozen when the last item came in.
    #[must_use]
    pub fn elapsed(&self) -> Duration {
        self.elapsed.unwrap_or_else(|| self.started.elapsed())
    }
}

impl Drop for Job {
    fn drop(&mut self) {
        #[cfg(not(target_arch = "wasm32"))]
        if let Runner::Threaded { cancel, worker, .. } = &mut self.runner {
            cancel.store(true, Ordering::Relaxed);
            // Not joined: the worker stops after its current item, which sends into a
            // dropped channel; the UI never waits for it.
            drop(worker.take());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_cover_every_pass_once_in_order() {
        for max_spp in [1, 2, 16, 32, 1024] {
            let all: Vec<u32> = groups(max_spp).into_iter().flatten().collect();
            let want: Vec<u32> = (0..passes(max_spp)).collect();
            assert_eq!(all, want, "max_spp {max_spp}");
            let spp: u32 = all.iter().map(|&p| pass_spp(p)).sum();
            assert_eq!(spp, max_spp, "the passes add up to max_spp {max_spp}");
        }
        assert_eq!(groups(64), vec![0..5, 5..6, 6..7]);
    }

    #[test]
    fn items_are_the_exact_rows_then_each_group_of_every_estimator() {
        let scene = Scene::unit_square();
        let floor = Floor::new(
            glam::DVec3::new(-1.0, -1.0, 0.0),
            glam::DVec3::X * 2.0,
            glam::DVec3::Y * 2.0,
        )
        .unwrap();
        let spec = Spec {
            scene,
            floor,
            width: 3,
            height: 5,
            kinds: vec![EstimatorKind::Area, EstimatorKind::SolidAngle],
            seed: 1,
            max_spp: 32,
            first: 0,
        };
        let chunk = 2;
        let n = spec.items(chunk);
        let items: Vec<(Work, Range<usize>)> =
            (0..n).map(|k| spec.item(k, chunk).unwrap()).collect();
        assert!(spec.item(n, chunk).is_none(), "nothing past the end");
        // 3 chunks of rows (2, 2, 1) per image: exact, then 2 groups × 2 estimators.
        assert_eq!(n, 3 * (1 + 2 * 2));
        assert!(items[..3].iter().all(|(w, _)| *w == Work::Exact));
        let rows: Vec<Range<usize>> = items[..3].iter().map(|(_, r)| r.clone()).collect();
        assert_eq!(rows, vec![0..2, 2..4, 4..5]);
        let first = Work::Passes {
            kind: 1,
            passes: 0..FIRST_GROUP,
        };
        assert_eq!(items[6], (first, 0..2));
        let last = Work::Passes {
            kind: 1,
            passes: 5..6,
        };
        assert_eq!(items[n - 1], (last, 4..5));
        // Computing a group gives one finished piece per pass, with that pass's rows.
        let done = spec.compute(&items[3].0, items[3].1.clone());
        let tasks: Vec<Task> = done.iter().map(|d| d.task.clone()).collect();
        let want: Vec<Task> = (0..FIRST_GROUP)
            .map(|pass| Task::Pass { kind: 0, pass })
            .collect();
        assert_eq!(tasks, want);
        assert!(
            done.iter()
                .all(|d| d.values.as_ref().unwrap().len() == 2 * 3)
        );
    }

    #[test]
    fn the_first_estimator_leads_every_group_and_each_comes_once() {
        let floor = Floor::new(
            glam::DVec3::new(-1.0, -1.0, 0.0),
            glam::DVec3::X * 2.0,
            glam::DVec3::Y * 2.0,
        )
        .unwrap();
        let kinds = vec![
            EstimatorKind::CosineHemisphere,
            EstimatorKind::Area,
            EstimatorKind::SolidAngle,
            EstimatorKind::ProjectedSolidAngle,
        ];
        for first in 0..kinds.len() {
            let spec = Spec {
                scene: Scene::unit_square(),
                floor,
                width: 2,
                height: 2,
                kinds: kinds.clone(),
                seed: 1,
                max_spp: 32,
                first,
            };
            // One chunk of rows per image: after the exact rows, group by group.
            let order: Vec<(usize, u32)> = (1..spec.items(2))
                .map(|k| match spec.item(k, 2).unwrap().0 {
                    Work::Passes { kind, passes } => (kind, passes.start),
                    Work::Exact => panic!("exact rows only first"),
                })
                .collect();
            let mut want = vec![first];
            want.extend((0..kinds.len()).filter(|&k| k != first));
            for (g, start) in [0, FIRST_GROUP].into_iter().enumerate() {
                let got: Vec<usize> = order[g * 4..(g + 1) * 4]
                    .iter()
                    .map(|&(kind, s)| {
                        assert_eq!(s, start, "group {g}");
                        kind
                    })
                    .collect();
                assert_eq!(got, want, "first {first}, group {g}");
            }
        }
    }
}
