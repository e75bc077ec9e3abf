//! `Debug` for the public types that hold closures or trait objects (a job's work and
//! the job), printing what they are and how far they got.

use crate::progressive::{ConvergeJob, Work};
use std::fmt;

impl fmt::Debug for Work {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::MonteCarlo { estimator, .. } => f
                .debug_struct("Work::MonteCarlo")
                .field("dims", &estimator.dims())
                .finish_non_exhaustive(),
            Self::Deterministic(_) => f.write_str("Work::Deterministic(..)"),
        }
    }
}

impl fmt::Debug for ConvergeJob {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("ConvergeJob")
            .field("reference", &self.reference())
            .field("progress", &self.progress())
            .field("rows", &self.rows().len())
            .field("done", &self.is_done())
            .finish_non_exhaustive()
    }
}

#[cfg(test)]
mod tests {
    use crate::estimate::estimators::EstimatorKind;
    use crate::estimate::study::{Spec, converge_job};
    use crate::sampling::points::PointSet;
    use crate::scene::Scene;

    #[test]
    fn jobs_print_what_they_are() {
        let spec = Spec {
            estimator: EstimatorKind::Area,
            points: PointSet::Random,
            samples: 16,
            runs: 1,
            seed: 1,
        };
        let job = converge_job(&Scene::unit_square(), &spec).expect("job");
        let s = format!("{job:?}");
        assert!(s.starts_with("ConvergeJob { reference: 0.75227"), "{s}");
        assert!(s.contains("done: false"), "{s}");
    }
}
