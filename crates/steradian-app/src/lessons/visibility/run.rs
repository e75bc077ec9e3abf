//! The visibility lesson's run: the exact values of a setting, the visible-part picture
//! of the projected hemisphere (from the core's nearest-surface test) and the four
//! estimators' samples with what each panel draws of them.

use eframe::egui::Color32;
use glam::DVec3;
use steradian::estimate::prepared::{HitTest, PreparedScene};
use steradian::geometry::{Rectangle, Shape};
use steradian::progressive::{RunningEstimate, Tracer};
use steradian::sampling::area::invert_rectangle;

use super::settings::{self, Exact, KINDS, Settings};
use crate::hemisphere;
use crate::lessons::sampling::{self, Samples};

/// A lamp direction or point the blocker hides, and a hemisphere direction that hits it.
pub const BLOCKED: Color32 = Color32::from_rgb(230, 70, 70);
pub(super) const LAMP: Color32 = Color32::from_rgb(250, 230, 120);
pub(super) const BLOCKER: Color32 = Color32::from_rgb(170, 170, 185);
const SKY: Color32 = Color32::from_rgb(90, 140, 220);
pub(super) const COLORS: [Color32; 4] = [
    Color32::from_rgb(120, 160, 255),
    Color32::from_rgb(255, 140, 30),
    Color32::from_rgb(230, 90, 200),
    Color32::from_rgb(120, 220, 120),
];
/// Cells per side of the visible-part picture.
pub(super) const CELLS: usize = 64;

/// What a panel draws of one sample.
#[derive(Debug, Clone, Copy)]
pub(super) enum Mark {
    /// A direction.
    Dir(DVec3, Color32),
    /// A point on the lamp in its (u, v) coordinates.
    Uv([f64; 2], Color32),
}

/// One estimator's run.
pub(super) struct Method {
    /// The core's run of this estimator.
    pub(super) tracer: steradian::Result<Tracer>,
    /// Its running estimate.
    pub(super) estimate: RunningEstimate,
    /// What the panel draws of each sample taken.
    pub(super) marks: Vec<Mark>,
    /// (log10 N, log10 |relative error|) against the E with visibility.
    pub(super) history: Vec<[f64; 2]>,
}

/// The runs of one setting with its exact values and the visible-part picture.
pub struct Run {
    /// The core's exact values.
    pub(super) exact: steradian::Result<Exact>,
    /// The lamp.
    pub(super) lamp: Option<Rectangle>,
    /// The blocker.
    pub(super) blocker: Option<Shape>,
    blocker_test: Option<HitTest>,
    /// Per cell of the projected hemisphere (row-major, `CELLS`²): what P sees there.
    pub(super) cells: Vec<Option<Color32>>,
    /// The four estimators' runs, in panel order.
    pub(super) methods: Vec<Method>,
}

impl Run {
    pub(super) fn new(s: &Settings) -> Self {
        let scene = s.scene();
        let lamp = settings::lamp().ok();
        let blocker = s.blocker().ok();
        let lamp_test = lamp.map(|r| HitTest::new(DVec3::ZERO, &Shape::Rectangle(r)));
        let blocker_test = blocker.as_ref().map(|b| HitTest::new(DVec3::ZERO, b));
        let cells = match &scene {
            Ok(sc) => {
                let prepared = PreparedScene::new(sc);
                let sky = s.sky;
                (0..CELLS * CELLS)
                    .map(|k| {
                        let (i, j) = (k % CELLS, k / CELLS);
                        let x = (2.0 * (i as f64 + 0.5) / CELLS as f64) - 1.0;
                        let y = 1.0 - (2.0 * (j as f64 + 0.5) / CELLS as f64);
                        let z2 = 1.0 - x * x - y * y;
                        (z2 > 0.0).then(|| {
                            let w = DVec3::new(x, y, z2.sqrt());
                            let lamp_hit = lamp_test.as_ref().is_some_and(|t| t.hits(w));
                            if prepared.nearest_emitter(w) == Some(0) {
                                Some(LAMP)
                            } else if lamp_hit {
                                Some(LAMP.gamma_multiply(0.3))
                            } else if blocker_test.as_ref().is_some_and(|t| t.hits(w)) {
                                Some(BLOCKER.gamma_multiply(0.6))
                            } else if sky {
                                Some(SKY.gamma_multiply(0.35))
                            } else {
                                None
                            }
                        })?
                    })
                    .collect()
            }
            Err(_) => Vec::new(),
        };
        Self {
            exact: scene.as_ref().map_err(Clone::clone).and_then(Exact::of),
            lamp,
            blocker,
            blocker_test,
            cells,
            methods: (0..KINDS.len())
                .map(|i| Method {
                    tracer: s.tracer(i),
                    estimate: RunningEstimate::new(),
                    marks: Vec::new(),
                    history: Vec::new(),
                })
                .collect(),
        }
    }

    /// The colour of a hemisphere direction: the lamp, the blocker, or neither.
    fn direction_color(&self, w: DVec3, hit_lamp: bool) -> Color32 {
        if hit_lamp {
            hemisphere::HIT
        } else if self.blocker_test.as_ref().is_some_and(|t| t.hits(w)) {
            BLOCKED
        } else {
            hemisphere::MISS
        }
    }
}

impl Samples for Run {
    fn take(&mut self, count: u64) -> bool {
        let exact = self.exact.as_ref().ok().map(|x| x.e);
        let scale = exact.unwrap_or(1.0);
        let mut done = true;
        let mut methods = std::mem::take(&mut self.methods);
        for (i, m) in methods.iter_mut().enumerate() {
            let Ok(t) = &m.tracer else { continue };
            let k = m.estimate.count();
            for s in t.samples(k, k + count) {
                m.estimate.push(&s);
                if let Some(p) = s.parts.first().filter(|p| p.emitter.is_some() || i == 0) {
                    let hidden = p.occluded
                        || p.point.is_some_and(|x| {
                            let d = x.length();
                            self.blocker_test
                                .as_ref()
                                .is_some_and(|b| d > 0.0 && b.blocks(x / d, d))
                        });
                    let colour = if hidden {
                        BLOCKED
                    } else {
                        hemisphere::contribution_color(s.contribution, scale)
                    };
                    let mark = match (i, p.point, &self.lamp) {
                        (0, _, _) => Mark::Dir(p.dir, self.direction_color(p.dir, p.hit.is_some())),
                        (_, Some(x), Some(r)) => {
                            Mark::Uv(invert_rectangle(x, r).unwrap_or([0.5, 0.5]), colour)
                        }
                        _ => Mark::Dir(p.dir, colour),
                    };
                    m.marks.push(mark);
                }
                sampling::push_history(&mut m.history, &m.estimate, exact);
            }
            done &= m.estimate.count() >= t.len();
        }
        self.methods = methods;
        done
    }
}
