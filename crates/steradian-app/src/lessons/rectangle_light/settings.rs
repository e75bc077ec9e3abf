//! The rectangle-light lesson's inputs: the light's size, height, tilt and offset (or a
//! scene from the Scene menu), the hemisphere sampling of panel 1 and the run, and the
//! core scene and tracers they make.

use glam::DVec3;
use serde::{Deserialize, Serialize};
use steradian::estimate::estimators::EstimatorKind;
use steradian::geometry::Receiver;
use steradian::progressive::Tracer;
use steradian::radiometry::Emitter;
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

use crate::emitter::{EmitterParams, Kind};
use crate::lessons::sampling;

/// The lesson's inputs (saved).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Width of the rectangle (along X before tilting).
    pub width: f64,
    /// Depth of the rectangle (along Y).
    pub depth: f64,
    /// Height of its centre above the receiver.
    pub height: f64,
    /// Tilt of its normal from −Z, degrees.
    pub tilt_deg: f64,
    /// Offset of its centre along X.
    pub offset: f64,
    /// Cosine (true) or uniform hemisphere sampling in panel 1.
    pub cosine: bool,
    /// Index into the point sets.
    pub points: usize,
    /// The seed.
    pub seed: u64,
    /// N, samples of each run.
    pub samples: u64,
    /// Samples of each estimator per frame while running.
    pub per_frame: u32,
    /// A scene from the Scene menu as TOML (a preset with a blocker, a sky, several
    /// lamps…), sampled instead of the sliders' rectangle; `None`: the sliders' light.
    pub scene_toml: Option<String>,
    /// The name of the preset in `scene_toml` ("" for a loaded file).
    pub scene_name: String,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            width: 1.0,
            depth: 1.0,
            height: 1.0,
            tilt_deg: 0.0,
            offset: 0.0,
            cosine: true,
            points: 0,
            seed: 1,
            samples: 1024,
            per_frame: 16,
            scene_toml: None,
            scene_name: String::new(),
        }
    }
}

impl Settings {
    /// The light's placement.
    #[must_use]
    pub fn params(&self) -> EmitterParams {
        EmitterParams {
            kind: Kind::Rectangle,
            center: [self.offset, 0.0, self.height],
            tilt_deg: self.tilt_deg,
            turn_deg: 0.0,
            size: self.width,
            size2: self.depth,
        }
    }

    /// The core scene: the Scene menu's scene when one was given, else the receiver at
    /// the origin facing +Z under the sliders' rectangle light, L = 1.
    ///
    /// # Errors
    /// The core's error.
    pub fn scene(&self) -> steradian::Result<Scene> {
        if let Some(text) = &self.scene_toml {
            return Scene::from_toml_str(text);
        }
        let light = Emitter::new(self.params().shape()?, 1.0, true)?;
        Scene::new(Receiver::new(DVec3::ZERO, DVec3::Z)?, None, vec![light])
    }

    /// The four estimators, in panel order.
    #[must_use]
    pub fn kinds(&self) -> [EstimatorKind; 4] {
        [
            if self.cosine {
                EstimatorKind::CosineHemisphere
            } else {
                EstimatorKind::UniformHemisphere
            },
            EstimatorKind::Area,
            EstimatorKind::SolidAngle,
            EstimatorKind::ProjectedSolidAngle,
        ]
    }

    /// The point set chosen.
    #[must_use]
    pub fn point_set(&self) -> PointSet {
        sampling::point_set(self.points)
    }

    /// The run of panel `i` (seed, run 0, N samples), from the core.
    ///
    /// # Errors
    /// The core's error.
    pub fn tracer(&self, i: usize) -> steradian::Result<Tracer> {
        Tracer::new(
            &self.scene()?,
            self.kinds()[i],
            self.point_set(),
            self.seed,
            0,
            self.samples,
        )
    }
}
