//! The visibility lesson's run: the exact values of a setting, the visible-part picture
//! of the projected hemisphere (the core's exact visible pieces) and the four
//! estimators' samples with what each panel draws of them.

use eframe::egui::Color32;
use glam::DVec3;
use steradian::estimate::prepared::HitTest;
use steradian::geometry::{Rectangle, Shape};
use steradian::progressive::{RunningEstimate, Tracer};
use steradian::sampling::area::invert_rectangle;
use steradian::scene::Scene;

use super::settings::{self, Exact, KINDS, Settings};
use crate::hemisphere;
use crate::lessons::sampling::{self, Samples};

/// A lamp direction or point the blocker hides, and a hemisphere direction that hits it.
pub const BLOCKED: Color32 = Color32::from_rgb(230, 70, 70);
pub(super) const LAMP: Color32 = Color32::from_rgb(250, 230, 120);
pub(super) const BLOCKER: Color32 = Color32::from_rgb(170, 170, 185);
/// The lamp's hidden part: the lamp colour dimmed, opaque so that it reads the same over
/// the blocker, the sky and the empty disc.
const HIDDEN: Color32 = Color32::from_rgb(111, 105, 72);
/// The hatch over the lamp's hidden part: the blocker's grey, darker.
pub(super) const HATCH: Color32 = Color32::from_rgb(60, 60, 70);
pub(super) const SKY: Color32 = Color32::from_rgb(90, 140, 220);
pub(super) const COLORS: [Color32; 4] = [
    Color32::from_rgb(120, 160, 255),
    Color32::from_rgb(255, 140, 30),
    Color32::from_rgb(230, 90, 200),
    Color32::from_rgb(120, 220, 120),
];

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
    /// What P sees, as exact spherical polygons to fill in order (see [`regions`]).
    pub(super) regions: Vec<(Vec<DVec3>, Color32)>,
    /// The four estimators' runs, in panel order.
    pub(super) methods: Vec<Method>,
}

impl Run {
    pub(super) fn new(s: &Settings) -> Self {
        let scene = s.scene();
        let lamp = settings::lamp().ok();
        let blocker = s.blocker().ok();
        let blocker_test = blocker.as_ref().map(|b| HitTest::new(DVec3::ZERO, b));
        let regions = match &scene {
            Ok(sc) => regions(sc),
            Err(_) => Vec::new(),
        };
        Self {
            exact: scene.as_ref().map_err(Clone::clone).and_then(Exact::of),
            lamp,
            blocker,
            blocker_test,
            regions,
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

/// The projected hemisphere's picture as spherical polygons filled in this order: the
/// blocker (grey), the whole lamp dimmed (so what stays dim is the lamp's hidden part),
/// and the lamp's visible part bright: the core's exact pieces
/// ([`steradian::visibility::Analysis::visible_pieces`]), or the whole lamp where nothing
/// hides it. The sky, when on, is the disc's fill beneath them ([`SKY`]).
pub(super) fn regions(scene: &Scene) -> Vec<(Vec<DVec3>, Color32)> {
    let p = scene.receiver().point();
    let lamp = scene.emitters()[0].shape();
    let rel = |shape: &Shape| -> Vec<DVec3> {
        shape
            .polygon_vertices()
            .unwrap_or_default()
            .into_iter()
            .map(|v| v - p)
            .collect()
    };
    let mut out = Vec::new();
    for b in scene.occluders() {
        out.push((rel(b), BLOCKER.gamma_multiply(0.6)));
    }
    out.push((rel(lamp), HIDDEN));
    let mut shapes = vec![lamp.clone()];
    shapes.extend(scene.occluders().iter().cloned());
    let names: Vec<String> = (0..shapes.len()).map(|i| format!("shape[{i}]")).collect();
    let pieces = steradian::visibility::analyse(scene.receiver(), &shapes, &names)
        .ok()
        .and_then(|a| a.visible_pieces(0))
        .unwrap_or_else(|| vec![rel(lamp)]);
    out.extend(pieces.into_iter().map(|q| (q, LAMP)));
    out
}

/// The lamp's whole polygon and its visible pieces among [`regions`]' output (the lamp is
/// the region in [`HIDDEN`], the pieces those in [`LAMP`] after it); `None` without one.
pub(super) fn hidden_part(regions: &[(Vec<DVec3>, Color32)]) -> Option<(&[DVec3], Vec<&[DVec3]>)> {
    let at = regions.iter().position(|(_, c)| *c == HIDDEN)?;
    let pieces = regions[at + 1..]
        .iter()
        .filter(|(_, c)| *c == LAMP)
        .map(|(q, _)| q.as_slice())
        .collect();
    Some((regions[at].0.as_slice(), pieces))
}

#[cfg(test)]
mod tests {
    use super::*;
    use steradian::estimate::prepared::PreparedScene;

    /// Ω of a convex spherical polygon by a fan of Van Oosterom–Strackee triangles.
    fn omega(q: &[DVec3]) -> f64 {
        let u: Vec<DVec3> = q.iter().map(|d| d.normalize()).collect();
        (1..u.len() - 1)
            .map(|k| {
                let (a, b, c) = (u[0], u[k], u[k + 1]);
                2.0 * a
                    .dot(b.cross(c))
                    .atan2(1.0 + a.dot(b) + b.dot(c) + c.dot(a))
            })
            .sum()
    }

    #[test]
    fn the_hatched_part_is_where_the_blocker_hides_the_lamp() {
        // On a (cos θ, φ) grid: a direction in the lamp is hatched (in none of the visible
        // pieces) exactly when the core's nearest-surface test says the lamp is not hit.
        for (x, tilt) in [(0.5, 0.0), (0.2, 20.0)] {
            let s = Settings {
                blocker_x: x,
                blocker_tilt_deg: tilt,
                ..Settings::default()
            };
            let scene = s.scene().unwrap();
            let regions = regions(&scene);
            let (lamp, pieces) = hidden_part(&regions).expect("the lamp");
            let prepared = PreparedScene::new(&scene);
            let (mut in_lamp, mut hidden, mut wrong) = (0, 0, 0);
            for i in 0..200 {
                let z = (f64::from(i) + 0.5) / 200.0;
                let r = (1.0 - z * z).sqrt();
                for j in 0..800 {
                    let phi = std::f64::consts::TAU * (f64::from(j) + 0.5) / 800.0;
                    let w = DVec3::new(r * phi.cos(), r * phi.sin(), z);
                    if !hemisphere::in_spherical_polygon(lamp, w) {
                        continue;
                    }
                    in_lamp += 1;
                    let hatched = !pieces
                        .iter()
                        .any(|q| hemisphere::in_spherical_polygon(q, w));
                    let blocked = prepared.nearest_emitter(w) != Some(0);
                    hidden += usize::from(blocked);
                    wrong += usize::from(hatched != blocked);
                }
            }
            assert!(
                hidden > in_lamp / 20,
                "{x} {tilt}: the blocker hides part ({hidden} of {in_lamp})"
            );
            assert!(
                wrong * 100 <= in_lamp,
                "{x} {tilt}: {wrong} of {in_lamp} directions hatched wrongly"
            );
        }
    }

    #[test]
    fn the_bright_pieces_are_where_the_lamp_is_the_nearest_hit() {
        // Against ray casting (the core's nearest-surface test) on a midpoint (cos θ, φ)
        // grid, equal-solid-angle cells, over the upper hemisphere (the lamp is above it).
        for (x, tilt) in [(0.5, 0.0), (0.2, 20.0), (-0.1, -35.0)] {
            let s = Settings {
                blocker_x: x,
                blocker_tilt_deg: tilt,
                ..Settings::default()
            };
            let scene = s.scene().unwrap();
            let bright: f64 = regions(&scene)
                .iter()
                .filter(|(_, c)| *c == LAMP)
                .map(|(q, _)| omega(q))
                .sum();
            let prepared = PreparedScene::new(&scene);
            let (nz, nphi) = (600, 2400);
            let cell = (1.0 / f64::from(nz)) * (std::f64::consts::TAU / f64::from(nphi));
            let mut cast = 0.0;
            for i in 0..nz {
                let z = (f64::from(i) + 0.5) / f64::from(nz);
                let r = (1.0 - z * z).sqrt();
                for j in 0..nphi {
                    let phi = std::f64::consts::TAU * (f64::from(j) + 0.5) / f64::from(nphi);
                    let w = DVec3::new(r * phi.cos(), r * phi.sin(), z);
                    if prepared.nearest_emitter(w) == Some(0) {
                        cast += cell;
                    }
                }
            }
            assert!(
                (bright - cast).abs() < 3e-3 * cast,
                "blocker x {x}, tilt {tilt}: pieces {bright} vs ray casting {cast}"
            );
            let whole = omega(&regions(&scene)[1].0).abs();
            assert!(
                bright < 0.95 * whole,
                "{x} {tilt}: the blocker hides part of the lamp ({bright} of {whole})"
            );
        }
    }
}
