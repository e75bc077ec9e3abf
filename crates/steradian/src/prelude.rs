//! The names a course's tests use, in one import: `use steradian::prelude::*;`.
//!
//! Vectors ([`DVec2`], [`DVec3`]), the shapes and the receiver, emitters and skies, the
//! scene and its prepared form (for `PreparedScene::radiance(dir)`), the estimator kinds,
//! the point sets, the sampler results and frames, the checks' [`Estimate`], and the
//! crate's [`Error`] / [`Result`].
//!
//! ```
//! use steradian::prelude::*;
//! let scene = Scene::unit_square();
//! let prepared = PreparedScene::new(&scene);
//! // Straight up from the receiver the lamp is seen with L = 1.
//! assert_eq!(prepared.radiance(DVec3::Z), 1.0);
//! ```

pub use crate::check::Estimate;
pub use crate::error::{Error, Result};
pub use crate::estimate::estimators::EstimatorKind;
pub use crate::estimate::prepared::PreparedScene;
pub use crate::geometry::{Disk, Polygon, Receiver, Rectangle, Shape, Sphere, Triangle};
pub use crate::iterate::PointIter;
pub use crate::radiometry::{Emitter, Sky, SkyModel};
pub use crate::sampling::area::AreaSample;
pub use crate::sampling::points::PointSet;
pub use crate::sampling::{DirectionSample, Frame};
pub use crate::scene::{Evaluation, Scene};
pub use glam::{DVec2, DVec3};
