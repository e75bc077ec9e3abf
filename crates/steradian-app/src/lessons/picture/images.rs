//! The picture lesson's images as the work comes in: the exact image, and per estimator
//! the mean over the passes merged so far with its RMSE against the exact image after
//! each pass. Values not yet computed (or whose row failed) are NaN and left out of every
//! statistic.

use steradian::estimate::estimators::EstimatorKind;

use super::job::{Done, Task, pass_spp};
use crate::lessons::common::{percentile, sorted};

/// One estimator's image.
#[derive(Debug, Clone)]
pub struct Estimated {
    /// The estimator.
    pub kind: EstimatorKind,
    /// Σ over merged passes of (pass spp × pass mean), per pixel.
    sum: Vec<f64>,
    /// Samples per pixel merged.
    pub spp: u32,
    /// The passes being filled (a group of passes comes in row by row, all its passes
    /// at once): pass index, its means, and how many rows are in.
    pending: Vec<(u32, Vec<f64>, usize)>,
    /// (samples per pixel, RMSE against the exact image in W/m²) after each merged pass.
    pub rmse: Vec<[f64; 2]>,
    /// The core's first error for this estimator (e.g. it does not apply to the scene).
    pub error: Option<String>,
    /// The 99th percentile of |estimate − exact| over the pixels (W/m²), computed when a
    /// pass is merged (not every frame); `None` before the first.
    pub error_p99: Option<f64>,
}

impl Estimated {
    /// The pixel's mean over the merged passes (NaN before the first).
    #[must_use]
    pub fn mean(&self, k: usize) -> f64 {
        if self.spp == 0 {
            f64::NAN
        } else {
            self.sum[k] / f64::from(self.spp)
        }
    }

    /// The least-squares slope of log₁₀ RMSE against log₁₀ spp (−½ for Monte Carlo);
    /// `None` with fewer than three points.
    #[must_use]
    pub fn slope(&self) -> Option<f64> {
        let pts: Vec<[f64; 2]> = self
            .rmse
            .iter()
            .filter(|p| p[1] > 0.0)
            .map(|p| [p[0].log10(), p[1].log10()])
            .collect();
        if pts.len() < 3 {
            return None;
        }
        let n = pts.len() as f64;
        let (mx, my) = (
            pts.iter().map(|p| p[0]).sum::<f64>() / n,
            pts.iter().map(|p| p[1]).sum::<f64>() / n,
        );
        let sxx: f64 = pts.iter().map(|p| (p[0] - mx).powi(2)).sum();
        let sxy: f64 = pts.iter().map(|p| (p[0] - mx) * (p[1] - my)).sum();
        (sxx > 0.0).then(|| sxy / sxx)
    }
}

/// The images of one piece of work.
#[derive(Debug, Clone)]
pub struct Images {
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// The exact image, row-major, W/m² (NaN until computed).
    pub exact: Vec<f64>,
    /// Rows of the exact image in.
    pub exact_rows: usize,
    /// The core's first error of the exact image.
    pub exact_error: Option<String>,
    /// Per estimator.
    pub estimated: Vec<Estimated>,
    /// Counts the changes of what is shown (the textures follow it).
    pub generation: u64,
}

impl Images {
    /// Empty images of `width` × `height` for `kinds`.
    #[must_use]
    pub fn new(width: usize, height: usize, kinds: &[EstimatorKind]) -> Self {
        let n = width * height;
        Self {
            width,
            height,
            exact: vec![f64::NAN; n],
            exact_rows: 0,
            exact_error: None,
            estimated: kinds
                .iter()
                .map(|&kind| Estimated {
                    kind,
                    sum: vec![0.0; n],
                    spp: 0,
                    pending: Vec::new(),
                    rmse: Vec::new(),
                    error: None,
                    error_p99: None,
                })
                .collect(),
            generation: 0,
        }
    }

    /// Whether the exact image is complete.
    #[must_use]
    pub fn exact_done(&self) -> bool {
        self.exact_rows >= self.height
    }

    /// Takes a finished piece of work; a pass is merged when its last row is in (the
    /// work comes in order, and the passes of a group row by row in pass order, so
    /// passes complete in order).
    pub fn push(&mut self, done: Done) {
        let w = self.width;
        let range = done.rows.start * w..done.rows.end * w;
        let rows = done.rows.len();
        match done.task {
            Task::Exact => {
                match done.values {
                    Ok(v) => self.exact[range].copy_from_slice(&v),
                    Err(e) => {
                        self.exact_error.get_or_insert(e);
                    }
                }
                self.exact_rows += rows;
                self.generation += 1;
            }
            Task::Pass { kind, pass } => {
                let height = self.height;
                let Some(est) = self.estimated.get_mut(kind) else {
                    return;
                };
                let slot = if let Some(i) = est.pending.iter().position(|p| p.0 == pass) {
                    i
                } else {
                    est.pending.push((pass, vec![f64::NAN; w * height], 0));
                    est.pending.len() - 1
                };
                let entry = &mut est.pending[slot];
                match done.values {
                    Ok(v) => entry.1[range].copy_from_slice(&v),
                    Err(e) => {
                        est.error.get_or_insert(e);
                    }
                }
                entry.2 += rows;
                if entry.2 >= height {
                    let (_, means, _) = est.pending.remove(slot);
                    let spp = pass_spp(pass);
                    for (s, m) in est.sum.iter_mut().zip(&means) {
                        *s += f64::from(spp) * m;
                    }
                    est.spp += spp;
                    let r = rmse(&self.exact, |k| est.mean(k));
                    if let Some(r) = r {
                        est.rmse.push([f64::from(est.spp), r]);
                    }
                    let errors: Vec<f64> = (0..self.exact.len())
                        .map(|k| (est.mean(k) - self.exact[k]).abs())
                        .filter(|d| d.is_finite())
                        .collect();
                    est.error_p99 = percentile(&sorted(&errors), 0.99);
                    self.generation += 1;
                }
            }
        }
    }

    /// The signed error estimate − exact of estimator `i` at pixel k (NaN where either
    /// is missing).
    #[must_use]
    pub fn error(&self, i: usize, k: usize) -> f64 {
        self.estimated
            .get(i)
            .map_or(f64::NAN, |e| e.mean(k) - self.exact[k])
    }

    /// The largest finite exact value (the exposure's reference), 0 when none.
    #[must_use]
    pub fn exact_max(&self) -> f64 {
        self.exact
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max)
    }

    /// The mean of the finite exact values (`None` when none).
    #[must_use]
    pub fn exact_mean(&self) -> Option<f64> {
        mean_of(self.exact.iter().copied())
    }
}

/// The mean of the finite values of `values`.
fn mean_of(values: impl Iterator<Item = f64>) -> Option<f64> {
    let (mut sum, mut n) = (0.0, 0_usize);
    for v in values.filter(|v| v.is_finite()) {
        sum += v;
        n += 1;
    }
    (n > 0).then(|| sum / n as f64)
}

/// √(mean over pixels of (estimate − exact)²), over the pixels where both are finite.
#[must_use]
pub fn rmse(exact: &[f64], estimate: impl Fn(usize) -> f64) -> Option<f64> {
    mean_of((0..exact.len()).map(|k| (estimate(k) - exact[k]).powi(2))).map(f64::sqrt)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn done(task: Task, rows: std::ops::Range<usize>, v: f64, w: usize) -> Done {
        Done {
            values: Ok(vec![v; rows.len() * w]),
            task,
            rows,
        }
    }

    #[test]
    #[allow(clippy::float_cmp)] // exact by construction (dyadic values, clipped ends)
    fn passes_merge_when_complete_into_the_spp_weighted_mean() {
        let mut im = Images::new(2, 2, &[EstimatorKind::Area]);
        im.push(done(Task::Exact, 0..2, 1.0, 2));
        assert!(im.exact_done());
        let p = |pass| Task::Pass { kind: 0, pass };
        im.push(done(p(0), 0..2, 3.0, 2)); // 1 spp at 3
        im.push(done(p(1), 0..1, 0.0, 2)); // half of pass 1: not merged yet
        assert_eq!(im.estimated[0].spp, 1);
        assert_eq!(im.estimated[0].mean(0), 3.0);
        im.push(done(p(1), 1..2, 0.0, 2)); // 1 spp at 0
        im.push(done(p(2), 0..2, 1.5, 2)); // 2 spp at 1.5
        let e = &im.estimated[0];
        assert_eq!(e.spp, 4);
        // (3 + 0 + 2 · 1.5) / 4 = 1.5; the error against 1 is 0.5 at every pixel.
        assert_eq!(e.mean(3), 1.5);
        assert_eq!(e.rmse, vec![[1.0, 2.0], [2.0, 0.5], [4.0, 0.5]]);
    }

    #[test]
    #[allow(clippy::float_cmp)] // exact by construction (dyadic values)
    fn a_group_of_passes_row_by_row_merges_each_pass_by_itself() {
        let mut im = Images::new(1, 2, &[EstimatorKind::Area]);
        im.push(done(Task::Exact, 0..2, 0.0, 1));
        let p = |pass| Task::Pass { kind: 0, pass };
        // Row 0 of passes 0, 1, 2, then row 1 of each: as a group comes in.
        im.push(done(p(0), 0..1, 4.0, 1));
        im.push(done(p(1), 0..1, 8.0, 1));
        im.push(done(p(2), 0..1, 1.0, 1));
        assert_eq!(im.estimated[0].spp, 0, "no pass has all its rows");
        im.push(done(p(0), 1..2, 4.0, 1));
        assert_eq!(im.estimated[0].spp, 1);
        im.push(done(p(1), 1..2, 8.0, 1));
        im.push(done(p(2), 1..2, 1.0, 1));
        let e = &im.estimated[0];
        assert_eq!(e.spp, 4);
        // (1 · 4 + 1 · 8 + 2 · 1) / 4 = 3.5 at both pixels; RMSE against 0 after each.
        assert_eq!((e.mean(0), e.mean(1)), (3.5, 3.5));
        assert_eq!(e.rmse, vec![[1.0, 4.0], [2.0, 6.0], [4.0, 3.5]]);
    }

    #[test]
    fn missing_pixels_are_left_out_and_errors_kept() {
        let mut im = Images::new(2, 1, &[EstimatorKind::Area]);
        im.push(Done {
            task: Task::Exact,
            rows: 0..1,
            values: Err("emitter[0]: receiver lies on the emitter".into()),
        });
        assert!(im.exact_done() && im.exact_error.is_some());
        assert_eq!(im.exact_mean(), None, "no finite value");
        assert_eq!(
            rmse(&[1.0, f64::NAN], |_| 2.0),
            Some(1.0),
            "NaN pixel left out"
        );
    }

    #[test]
    fn the_slope_of_a_power_law_is_its_exponent() {
        let mut e = Images::new(1, 1, &[EstimatorKind::Area])
            .estimated
            .remove(0);
        e.rmse = (0..6)
            .map(|k| {
                let n = f64::from(1 << k);
                [n, 0.3 / n.sqrt()]
            })
            .collect();
        let s = e.slope().expect("six points");
        assert!((s + 0.5).abs() < 1e-12, "slope {s}");
    }
}
