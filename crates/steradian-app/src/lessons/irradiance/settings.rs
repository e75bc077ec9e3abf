//! The irradiance lesson's inputs: receiver tilt, sky, the emitter over the receiver (or a
//! scene from the Scene menu), the estimator and the run, and the core scene and tracer
//! they make.

use glam::DVec3;
use serde::{Deserialize, Serialize};
use steradian::estimate::estimators::EstimatorKind;
use steradian::geometry::{Receiver, Shape};
use steradian::progressive::Tracer;
use steradian::radiometry::{Emitter, Sky, SkyModel};
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

use crate::emitter::{EmitterParams, Kind};
use crate::i18n::Lang;
use crate::lessons::sampling;

/// The hemisphere estimators the lesson offers.
pub const ESTIMATORS: [EstimatorKind; 3] = [
    EstimatorKind::UniformHemisphere,
    EstimatorKind::CosineHemisphere,
    EstimatorKind::ThetaPhi,
];

/// The emitter over the receiver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Light {
    /// No emitter (sky only).
    None,
    /// A 1.5 × 1 rectangle at height 2.
    Rectangle,
    /// A disk of radius 0.8 at height 1.5.
    Disk,
    /// A sphere of radius 0.6 centred 2 above, off axis.
    Sphere,
}

impl Light {
    /// All choices, in menu order.
    pub const ALL: [Self; 4] = [Self::None, Self::Rectangle, Self::Disk, Self::Sphere];

    /// Name in the interface language.
    #[must_use]
    pub fn name(self, lang: Lang) -> &'static str {
        match self {
            Self::None => lang.tr("нет", "none"),
            Self::Rectangle => Kind::Rectangle.name(lang),
            Self::Disk => Kind::Disk.name(lang),
            Self::Sphere => Kind::Sphere.name(lang),
        }
    }

    /// The emitter's placement.
    #[must_use]
    pub fn params(self) -> Option<EmitterParams> {
        let base = EmitterParams::default();
        match self {
            Self::None => None,
            Self::Rectangle => Some(base),
            Self::Disk => Some(EmitterParams {
                kind: Kind::Disk,
                center: [0.6, 0.0, 1.5],
                size: 0.8,
                ..base
            }),
            Self::Sphere => Some(EmitterParams {
                kind: Kind::Sphere,
                center: [-0.7, 0.4, 2.0],
                size: 0.6,
                ..base
            }),
        }
    }
}

/// The lesson's inputs (saved).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Tilt of the receiver normal from +Z toward +X, degrees.
    pub tilt_deg: f64,
    /// Whether there is a sky.
    pub sky: bool,
    /// The sky's L0 (W m⁻² sr⁻¹).
    pub sky_radiance: f64,
    /// L(θ) = L0 cosθ instead of a uniform sky.
    pub sky_cos: bool,
    /// The emitter.
    pub light: Light,
    /// The emitter's radiance (W m⁻² sr⁻¹).
    pub light_radiance: f64,
    /// How far the emitter is moved from its place (dragged in the view or typed), world
    /// units.
    pub light_offset: [f64; 3],
    /// Index into [`ESTIMATORS`].
    pub estimator: usize,
    /// Index into [`sampling::POINTS`].
    pub points: usize,
    /// The seed.
    pub seed: u64,
    /// N, samples of the run.
    pub samples: u64,
    /// Samples taken per frame while running.
    pub per_frame: u32,
    /// A scene from the Scene menu as TOML (its receiver, sky, lamps and blockers),
    /// sampled instead of the controls' scene; `None`: the controls' scene.
    pub scene_toml: Option<String>,
    /// The name of the preset in `scene_toml` ("" for a loaded file).
    pub scene_name: String,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            tilt_deg: 0.0,
            sky: true,
            sky_radiance: 0.2,
            sky_cos: false,
            light: Light::Rectangle,
            light_radiance: 1.0,
            light_offset: [0.0; 3],
            estimator: 1,
            points: 0,
            seed: 1,
            samples: 1024,
            per_frame: 4,
            scene_toml: None,
            scene_name: String::new(),
        }
    }
}

impl Settings {
    /// The receiver normal (unit).
    #[must_use]
    pub fn normal(&self) -> DVec3 {
        let t = self.tilt_deg.to_radians();
        DVec3::new(t.sin(), 0.0, t.cos())
    }

    /// What the sphere view draws: the receiver point, its normal and the first lamp's
    /// shape (the controls' emitter, or the menu scene's first emitter).
    #[must_use]
    pub fn view_parts(&self) -> (DVec3, DVec3, Option<Shape>) {
        if self.scene_toml.is_some() {
            return match self.scene() {
                Ok(sc) => (
                    sc.receiver().point(),
                    sc.receiver().normal(),
                    sc.emitters().first().map(|e| e.shape().clone()),
                ),
                Err(_) => (DVec3::ZERO, DVec3::Z, None),
            };
        }
        let shape = self.light_params().and_then(|p| p.shape().ok());
        (DVec3::ZERO, self.normal(), shape)
    }

    /// The controls' emitter where it is: its placement moved by [`Settings::light_offset`]
    /// (`None`: no emitter).
    #[must_use]
    pub fn light_params(&self) -> Option<EmitterParams> {
        self.light.params().map(|p| EmitterParams {
            center: (DVec3::from_array(p.center) + DVec3::from_array(self.light_offset)).to_array(),
            ..p
        })
    }

    /// Whether the emitter can be dragged: the controls' scene (not a menu scene) with an
    /// emitter.
    #[must_use]
    pub fn light_draggable(&self) -> bool {
        self.scene_toml.is_none() && self.light != Light::None
    }

    /// The estimator chosen.
    #[must_use]
    pub fn kind(&self) -> EstimatorKind {
        ESTIMATORS[self.estimator.min(ESTIMATORS.len() - 1)]
    }

    /// The point set chosen.
    #[must_use]
    pub fn point_set(&self) -> PointSet {
        sampling::point_set(self.points)
    }

    /// The core scene: receiver at the origin, the sky, the emitter.
    ///
    /// # Errors
    /// The core's error for invalid values.
    pub fn scene(&self) -> steradian::Result<Scene> {
        if let Some(text) = &self.scene_toml {
            return Scene::from_toml_str(text);
        }
        let receiver = Receiver::new(DVec3::ZERO, self.normal())?;
        let sky = if self.sky {
            let model = if self.sky_cos {
                SkyModel::CosTheta
            } else {
                SkyModel::Uniform
            };
            Some(Sky::new(model, self.sky_radiance)?)
        } else {
            None
        };
        let emitters = match self.light_params() {
            Some(p) => vec![Emitter::new(p.shape()?, self.light_radiance, true)?],
            None => Vec::new(),
        };
        Scene::new(receiver, sky, emitters)
    }

    /// The run of these settings: the core's tracer (seed, run 0, N samples).
    ///
    /// # Errors
    /// The core's error.
    pub fn tracer(&self) -> steradian::Result<Tracer> {
        Tracer::new(
            &self.scene()?,
            self.kind(),
            self.point_set(),
            self.seed,
            0,
            self.samples,
        )
    }
}
