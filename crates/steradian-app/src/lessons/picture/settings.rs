//! The picture lesson's inputs (saved): the scene as TOML (the blocker preset of the
//! visibility lesson by default, or any preset the menu gives), the floor's half-size,
//! the image size, the samples per pixel, the seed, the estimator shown and the display's
//! exposure and tone; and the core's floor and scene they make.

use glam::DVec3;
use serde::{Deserialize, Serialize};
use steradian::estimate::estimators::EstimatorKind;
use steradian::picture::Floor;
use steradian::scene::Scene;

use super::job::Spec;

/// The default scene: the unit-square lamp with the blocker that hides half of it from
/// the origin (the visibility lesson's default).
pub const DEFAULT_SCENE: &str = include_str!("../../../../../assets/scenes/blocker.toml");

/// The estimators with an image each: cosine-weighted hemisphere directions, area
/// sampling and solid-angle sampling (both with a shadow ray), projected-solid-angle
/// sampling.
pub const KINDS: [EstimatorKind; 4] = [
    EstimatorKind::CosineHemisphere,
    EstimatorKind::Area,
    EstimatorKind::SolidAngle,
    EstimatorKind::ProjectedSolidAngle,
];

/// The image sizes offered (square, pixels per side).
pub const SIZES: [usize; 5] = [64, 128, 256, 512, 1024];

/// The largest samples per pixel offered.
pub const SPPS: [u32; 5] = [16, 64, 256, 1024, 4096];

/// How the irradiance maps to grey levels: x = E · 2^exposure / E_max of the exact image,
/// then a tone curve t(x) in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Tone {
    /// t = min(x, 1).
    Linear,
    /// t = min(x, 1)^(1/2.2), the usual display gamma.
    #[default]
    Gamma,
    /// t = min(log₁₀(1 + 9x), 1): the dark shadow shows as much as the bright footprint.
    Log,
}

impl Tone {
    /// The tone t(x) ∈ [0, 1] of x ≥ 0 (NaN stays NaN).
    #[must_use]
    pub fn apply(self, x: f64) -> f64 {
        let x = x.max(0.0);
        match self {
            Self::Linear => x.min(1.0),
            Self::Gamma => x.min(1.0).powf(1.0 / 2.2),
            Self::Log => (1.0 + 9.0 * x).log10().min(1.0),
        }
    }

    /// The x whose tone is t ∈ [0, 1] (the colour bar's labels).
    #[must_use]
    pub fn invert(self, t: f64) -> f64 {
        match self {
            Self::Linear => t,
            Self::Gamma => t.powf(2.2),
            Self::Log => (10f64.powf(t) - 1.0) / 9.0,
        }
    }
}

/// The lesson's inputs (saved).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// The scene as TOML.
    pub scene_toml: String,
    /// The preset it came from ("" for a loaded file).
    pub preset: String,
    /// Half the floor's side, m: the floor is the square of side 2·half around the
    /// scene's receiver point, in the receiver's plane.
    pub half: f64,
    /// Pixels per side (one of [`SIZES`]).
    pub size: usize,
    /// Samples per pixel the passes reach (one of [`SPPS`]).
    pub max_spp: u32,
    /// The seed of the first pass.
    pub seed: u64,
    /// Index into [`KINDS`] of the estimator whose image is shown.
    pub shown: usize,
    /// Exposure, in stops (factor 2^exposure).
    pub exposure: f64,
    /// The tone curve.
    pub tone: Tone,
    /// The folder the images are exported to (desktop).
    pub export_dir: String,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            scene_toml: DEFAULT_SCENE.to_owned(),
            preset: "blocker".to_owned(),
            half: 1.5,
            size: 256,
            max_spp: 64,
            seed: 1,
            shown: 3,
            exposure: 0.0,
            tone: Tone::Gamma,
            export_dir: crate::exports::default_dir(),
        }
    }
}

/// Two unit vectors t, b across the plane with normal n, with t × b = n; t = x and b = y
/// for n = z (so that the image's columns run along x and its rows along y).
#[must_use]
pub fn plane_axes(n: DVec3) -> (DVec3, DVec3) {
    let t = DVec3::X - n * n.dot(DVec3::X);
    let t = if t.length() > 0.1 {
        t.normalize()
    } else {
        (DVec3::Y - n * n.dot(DVec3::Y)).normalize()
    };
    (t, n.cross(t))
}

impl Settings {
    /// The scene, parsed by the core.
    ///
    /// # Errors
    /// The core's parse error.
    pub fn scene(&self) -> steradian::Result<Scene> {
        Scene::from_toml_str(&self.scene_toml)
    }

    /// The floor: the square of side 2·half centred at the scene's receiver point, in
    /// its plane, facing the receiver's normal.
    ///
    /// # Errors
    /// The core's error (a half-size that is not positive and finite).
    pub fn floor(&self, scene: &Scene) -> steradian::Result<Floor> {
        let r = scene.receiver();
        let (t, b) = plane_axes(r.normal());
        let h = self.half;
        Floor::new(r.point() - h * (t + b), 2.0 * h * t, 2.0 * h * b)
    }

    /// Pixels per side, one of [`SIZES`] (the nearest when the saved value is not).
    #[must_use]
    pub fn side(&self) -> usize {
        *SIZES
            .iter()
            .min_by_key(|s| s.abs_diff(self.size))
            .unwrap_or(&256)
    }

    /// What to compute for these settings.
    ///
    /// # Errors
    /// The core's error for the scene or the floor.
    pub fn spec(&self) -> steradian::Result<Spec> {
        let scene = self.scene()?;
        let floor = self.floor(&scene)?;
        let side = self.side();
        Ok(Spec {
            scene,
            floor,
            width: side,
            height: side,
            kinds: KINDS.to_vec(),
            seed: self.seed,
            max_spp: self.max_spp.clamp(1, 1 << 16).next_power_of_two(),
            first: self.shown.min(KINDS.len() - 1),
        })
    }

    /// The part of the settings the images depend on (a change restarts the work).
    #[must_use]
    pub fn work_key(&self) -> (String, u64, usize, u32, u64) {
        (
            self.scene_toml.clone(),
            self.half.to_bits(),
            self.side(),
            self.max_spp,
            self.seed,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plane_axes_are_orthonormal_and_right_handed() {
        for n in [
            DVec3::Z,
            -DVec3::Z,
            DVec3::X,
            DVec3::new(1.0, 2.0, -3.0).normalize(),
        ] {
            let (t, b) = plane_axes(n);
            assert!((t.length() - 1.0).abs() < 1e-15 && (b.length() - 1.0).abs() < 1e-15);
            assert!(t.dot(n).abs() < 1e-15 && b.dot(n).abs() < 1e-15 && t.dot(b).abs() < 1e-15);
            assert!((t.cross(b) - n).length() < 1e-15, "t × b = n for {n}");
        }
        assert_eq!(
            plane_axes(DVec3::Z),
            (DVec3::X, DVec3::Y),
            "columns along x, rows along y"
        );
    }

    #[test]
    #[allow(clippy::float_cmp)] // exact by construction (dyadic values, clipped ends)
    fn tones_invert_and_stay_in_range() {
        for tone in [Tone::Linear, Tone::Gamma, Tone::Log] {
            for k in 0..=10 {
                let t = f64::from(k) / 10.0;
                let back = tone.apply(tone.invert(t));
                assert!((back - t).abs() < 1e-12, "{tone:?}: t = {t} gives {back}");
            }
            assert_eq!(tone.apply(5.0), 1.0, "{tone:?} clips above 1");
            assert_eq!(tone.apply(-1.0), 0.0, "{tone:?} clips below 0");
        }
    }

    #[test]
    fn the_default_floor_is_the_square_around_the_origin() {
        let s = Settings::default();
        let scene = s.scene().expect("the blocker preset parses");
        let f = s.floor(&scene).expect("floor");
        assert_eq!(f.corner(), DVec3::new(-1.5, -1.5, 0.0));
        assert_eq!(
            f.edges(),
            [DVec3::new(3.0, 0.0, 0.0), DVec3::new(0.0, 3.0, 0.0)]
        );
        assert_eq!(f.normal(), DVec3::Z);
    }
}
