//! The machinery of interactive front ends, apart from the formulas: computations that
//! do a bounded amount of work per call and can be resumed, so that a window never
//! waits on them (the app calls them from a worker thread on the desktop and in time
//! slices in the browser; the CLI runs them to the end in one call).
//!
//! - [`ConvergeJob`] — a convergence study of an estimator ([`Work`]: Monte Carlo or a
//!   deterministic rule) over a list of sample counts, R runs each, step by step.
//!   Build one for a scene with [`crate::estimate::study::converge_job`].
//! - [`Tracer`] and [`RunningEstimate`] — one run's samples one at a time with what each
//!   sample did (direction, hit, pdf, contribution), for drawing samples as they are
//!   taken; the running mean equals the engine's estimate bit for bit.
//!
//! The picture's rows ([`crate::picture::exact_rows`], [`crate::picture::estimate_rows`])
//! are resumable in the same way. A course's tests rarely need any of this:
//! [`crate::check::converge_mine`] runs a whole study in one call.

mod converge;
pub mod trace;

pub use converge::{ConvergeJob, PointFactory, Work};
pub use trace::{RunningEstimate, Tracer};
