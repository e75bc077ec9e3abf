//! The visibility lesson's inputs: the blocker's placement, size and tilt, the optional
//! uniform sky and the run; and the core scene, its exact values and the tracers they make.

use glam::DVec3;
use serde::{Deserialize, Serialize};
use steradian::estimate::estimators::EstimatorKind;
use steradian::geometry::{Receiver, Rectangle, Shape};
use steradian::progressive::Tracer;
use steradian::radiometry::{Emitter, Sky, SkyModel};
use steradian::sampling::points::PointSet;
use steradian::scene::Scene;

use crate::emitter::{EmitterParams, Kind};
use crate::lessons::sampling;

/// The four estimators of the lesson's panels: hemisphere directions (the nearest hit),
/// area sampling with its shadow ray, area sampling without it, solid-angle sampling
/// with its shadow ray.
pub const KINDS: [EstimatorKind; 4] = [
    EstimatorKind::CosineHemisphere,
    EstimatorKind::Area,
    EstimatorKind::AreaNoVisibility,
    EstimatorKind::SolidAngle,
];

/// The lesson's inputs (saved).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// X of the blocker's centre.
    pub blocker_x: f64,
    /// Height of the blocker's centre above the receiver.
    pub blocker_z: f64,
    /// Width of the blocker (along X before tilting).
    pub blocker_width: f64,
    /// Depth of the blocker (along Y).
    pub blocker_depth: f64,
    /// Tilt of the blocker from horizontal, degrees.
    pub blocker_tilt_deg: f64,
    /// Whether a uniform sky lights the receiver where nothing is in the way.
    pub sky: bool,
    /// The sky's radiance L₀.
    pub sky_radiance: f64,
    /// Index into the point sets.
    pub points: usize,
    /// The seed.
    pub seed: u64,
    /// N, samples of each run.
    pub samples: u64,
    /// Samples of each estimator per frame while running.
    pub per_frame: u32,
}

impl Default for Settings {
    /// The `blocker` preset: the blocker's edge in the plane x = 0 through P hides half
    /// the lamp (E = 0.376137… of the unoccluded 0.752275 W/m²).
    fn default() -> Self {
        Self {
            blocker_x: 0.5,
            blocker_z: 0.5,
            blocker_width: 1.0,
            blocker_depth: 2.0,
            blocker_tilt_deg: 0.0,
            sky: false,
            sky_radiance: 0.5,
            points: 0,
            seed: 1,
            samples: 1024,
            per_frame: 16,
        }
    }
}

/// The lamp: the unit square centred at (0, 0, 1), facing the receiver, L = 1.
///
/// # Errors
/// None in practice (fixed valid values); the core's error otherwise.
pub fn lamp() -> steradian::Result<Rectangle> {
    Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::Y, DVec3::X])
}

impl Settings {
    /// The blocker's shape.
    ///
    /// # Errors
    /// The core's error for an invalid size.
    pub fn blocker(&self) -> steradian::Result<Shape> {
        EmitterParams {
            kind: Kind::Rectangle,
            center: [self.blocker_x, 0.0, self.blocker_z],
            tilt_deg: self.blocker_tilt_deg,
            turn_deg: 0.0,
            size: self.blocker_width,
            size2: self.blocker_depth,
        }
        .shape()
    }

    /// The core scene: receiver at the origin facing +Z, the lamp, the blocker as an
    /// occluder, and the uniform sky when it is on.
    ///
    /// # Errors
    /// The core's error (e.g. a blocker through the receiver point).
    pub fn scene(&self) -> steradian::Result<Scene> {
        let sky = if self.sky {
            Some(Sky::new(SkyModel::Uniform, self.sky_radiance)?)
        } else {
            None
        };
        let lamp = Emitter::new(Shape::Rectangle(lamp()?), 1.0, true)?;
        Scene::new(Receiver::new(DVec3::ZERO, DVec3::Z)?, sky, vec![lamp])?
            .with_occluders(vec![self.blocker()?])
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
            KINDS[i],
            self.point_set(),
            self.seed,
            0,
            self.samples,
        )
    }
}

/// The exact values of a setting, from the core's evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exact {
    /// E with visibility (the lamp's visible part and the sky where nothing is in the way),
    /// W/m².
    pub e: f64,
    /// E as the sum of the parts, each as if nothing hid it, W/m².
    pub sum_of_parts: f64,
    /// The lamp's E as if nothing were in the way (and no sky), W/m².
    pub lamp_alone: f64,
    /// The lamp's whole solid angle, sr.
    pub lamp_omega: f64,
    /// The solid angle of the lamp's visible part, sr.
    pub visible_omega: f64,
}

impl Exact {
    /// The core's values for `scene`.
    ///
    /// # Errors
    /// The core's error.
    pub fn of(scene: &Scene) -> steradian::Result<Self> {
        let ev = scene.evaluate()?;
        let lamp = ev.emitters.first();
        let sky = ev.sky.as_ref().map_or(0.0, |s| s.unoccluded_irradiance);
        Ok(Self {
            e: ev.irradiance,
            sum_of_parts: ev
                .emitters
                .iter()
                .map(|e| e.unoccluded_irradiance)
                .sum::<f64>()
                + sky,
            lamp_alone: lamp.map_or(0.0, |e| e.unoccluded_irradiance),
            lamp_omega: lamp.map_or(0.0, |e| e.solid_angle),
            visible_omega: lamp.map_or(0.0, |e| e.visible_solid_angle),
        })
    }

    /// The fraction of the lamp's solid angle that P sees.
    #[must_use]
    pub fn fraction_seen(self) -> f64 {
        if self.lamp_omega > 0.0 {
            self.visible_omega / self.lamp_omega
        } else {
            0.0
        }
    }
}
