//! The estimator names: what the CLI lists and the app offers.
use crate::error::{Error, Result};

/// The estimators, by their CLI names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EstimatorKind {
    /// `uniform-hemisphere`: uniform directions, pdf 1/2π, every ray tested against the scene.
    UniformHemisphere,
    /// `cosine-hemisphere`: pdf cosθ/π, every ray tested against the scene.
    CosineHemisphere,
    /// `theta-phi`: θ, φ uniform with the sinθ Jacobian in the pdf.
    ThetaPhi,
    /// `theta-phi-naive`: θ, φ uniform with the Jacobian forgotten — biased on purpose.
    ThetaPhiNaive,
    /// `area`: uniform points on each emitter, weight L cosθᵢ cosθₒ V / (R² pdf_A), V the
    /// shadow test of the segment from P to the point.
    Area,
    /// `area-no-visibility`: area sampling without the shadow ray (V = 1), biased on
    /// purpose where something is in the way: it converges to the sum of the parts.
    AreaNoVisibility,
    /// `solid-angle`: the best solid-angle sampler per emitter shape.
    SolidAngle,
    /// `spherical-triangle-arvo`: Arvo's 1995 spherical-triangle sampling.
    SphericalTriangleArvo,
    /// `projected-solid-angle`: pdf ∝ cosθ over each polygon (Peters 2021).
    ProjectedSolidAngle,
    /// `mis`: cosine + solid-angle sampling, balance heuristic.
    Mis,
    /// `quadrature-midpoint`: midpoint product rule in (θ, φ).
    QuadratureMidpoint,
    /// `quadrature-gauss`: Gauss–Legendre in θ × trapezoid in φ.
    QuadratureGauss,
}

impl EstimatorKind {
    /// Every estimator, in the order the CLI lists them.
    pub const ALL: [Self; 12] = [
        Self::UniformHemisphere,
        Self::CosineHemisphere,
        Self::ThetaPhi,
        Self::ThetaPhiNaive,
        Self::Area,
        Self::AreaNoVisibility,
        Self::SolidAngle,
        Self::SphericalTriangleArvo,
        Self::ProjectedSolidAngle,
        Self::Mis,
        Self::QuadratureMidpoint,
        Self::QuadratureGauss,
    ];

    /// The CLI name.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::UniformHemisphere => "uniform-hemisphere",
            Self::CosineHemisphere => "cosine-hemisphere",
            Self::ThetaPhi => "theta-phi",
            Self::ThetaPhiNaive => "theta-phi-naive",
            Self::Area => "area",
            Self::AreaNoVisibility => "area-no-visibility",
            Self::SolidAngle => "solid-angle",
            Self::SphericalTriangleArvo => "spherical-triangle-arvo",
            Self::ProjectedSolidAngle => "projected-solid-angle",
            Self::Mis => "mis",
            Self::QuadratureMidpoint => "quadrature-midpoint",
            Self::QuadratureGauss => "quadrature-gauss",
        }
    }

    /// One line on what the estimator does.
    #[must_use]
    pub fn description(self) -> &'static str {
        match self {
            Self::UniformHemisphere => {
                "uniform directions on the hemisphere (pdf 1/2pi), each ray seeing the nearest surface or the sky"
            }
            Self::CosineHemisphere => {
                "cosine-weighted directions (pdf cos/pi, concentric map), each ray tested against the scene"
            }
            Self::ThetaPhi => {
                "theta, phi uniform on [0, pi/2] x [0, 2pi] with the sin(theta) Jacobian in the pdf"
            }
            Self::ThetaPhiNaive => {
                "theta, phi uniform with the sin(theta) Jacobian forgotten: biased on purpose (the lesson's mistake)"
            }
            Self::Area => {
                "uniform points on each emitter's area, weight L cos_i cos_o V / (R^2 pdf_A) with a shadow ray V; sky by cosine (cap: cone + cosine, MIS)"
            }
            Self::AreaNoVisibility => {
                "area sampling without the shadow ray: biased on purpose where something is in the way (converges to the sum of the parts)"
            }
            Self::SolidAngle => {
                "uniform directions in each emitter's solid angle (spherical triangle/rectangle/polygon, cone) with a shadow ray; sky by cosine (cap: cone + cosine, MIS)"
            }
            Self::SphericalTriangleArvo => {
                "Arvo 1995 spherical-triangle sampling (polygons fanned into triangles by solid angle) with a shadow ray; sky by cosine (cap: cone + cosine, MIS)"
            }
            Self::ProjectedSolidAngle => {
                "directions with pdf proportional to cos(theta) over each polygon (Peters 2021) with a shadow ray: near zero variance when nothing is in the way; sky by cosine (cap: cone + cosine, MIS)"
            }
            Self::Mis => {
                "one cosine and one solid-angle sample per emitter (and a cone sample of a cap sky), combined by the balance heuristic"
            }
            Self::QuadratureMidpoint => {
                "midpoint product rule in (theta, phi); N = number of nodes"
            }
            Self::QuadratureGauss => {
                "Gauss-Legendre in theta x trapezoid in phi; N = number of nodes"
            }
        }
    }

    /// One line on the estimator's domain: which shapes and skies it accepts and what it
    /// refuses (with an error naming the emitter, never a wrong number).
    #[must_use]
    pub fn domain(self) -> &'static str {
        match self {
            Self::UniformHemisphere
            | Self::CosineHemisphere
            | Self::ThetaPhi
            | Self::QuadratureMidpoint
            | Self::QuadratureGauss => {
                "every shape and occluder, every sky (rays see the nearest surface); refuses nothing"
            }
            Self::ThetaPhiNaive => "every shape and sky, biased on purpose everywhere",
            Self::Area | Self::AreaNoVisibility => {
                "triangles, rectangles, polygons, disks, spheres, every sky; refuses P on a sphere's surface (no area seen)"
            }
            Self::SolidAngle | Self::Mis => {
                "triangles, rectangles, polygons, disks, spheres (touching P included), every sky; a shape in P's plane adds nothing; refuses P within rounding of a polygon's plane over it"
            }
            Self::SphericalTriangleArvo => {
                "triangles, rectangles, polygons, every sky; refuses disks and spheres (not made of triangles)"
            }
            Self::ProjectedSolidAngle => {
                "triangles, rectangles, polygons, every sky; refuses disks and spheres (not polygons)"
            }
        }
    }

    /// The estimator named `name`.
    ///
    /// # Errors
    /// `estimator: unknown estimator "x" (expected one of …)`.
    pub fn from_name(name: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|k| k.name()).collect();
                Error::invalid(
                    "estimator",
                    format!(
                        "unknown estimator \"{name}\" (expected one of {})",
                        names.join(", ")
                    ),
                )
            })
    }

    /// True for the deterministic quadrature rules (no point sets, no runs).
    #[must_use]
    pub fn is_quadrature(self) -> bool {
        matches!(self, Self::QuadratureMidpoint | Self::QuadratureGauss)
    }

    /// The smallest meaningful N (quadrature rules need a 1 × 2 grid).
    #[must_use]
    pub fn min_samples(self) -> u64 {
        if self.is_quadrature() { 2 } else { 1 }
    }
}
