//! The quadrature estimators as deterministic rules: product rules in (θ, φ) over the
//! radiance the receiver sees (nearest surface or sky) in each node's direction.
use super::EstimatorKind;
use crate::error::{Error, Result};
use crate::estimate::prepared::PreparedScene;
use crate::estimate::quadrature;
use crate::math::Portable as _;
use crate::progressive::Work;
use crate::sampling::Frame;
use crate::scene::Scene;
use glam::DVec3;

/// The deterministic rule of a quadrature estimator: N ↦ (estimate, nodes used).
///
/// # Errors
/// [`Error::NotApplicable`] for a Monte Carlo estimator.
pub fn build_quadrature(kind: EstimatorKind, scene: &Scene) -> Result<Work> {
    let prepared = PreparedScene::new(scene);
    let frame = Frame::from_unit_normal(scene.receiver().normal());
    let gauss = match kind {
        EstimatorKind::QuadratureMidpoint => false,
        EstimatorKind::QuadratureGauss => true,
        other => return Err(Error::not_applicable(other.name(), "not a quadrature rule")),
    };
    Ok(Work::Deterministic(Box::new(move |n| {
        let (nt, np) = quadrature::grid_for(n);
        let f = |c: f64, s: f64, phi: f64| {
            let (sp, cp) = phi.sin_cos_p();
            prepared.radiance(frame.to_world(DVec3::new(s * cp, s * sp, c)))
        };
        let v = if gauss {
            quadrature::gauss(nt, np, f)
        } else {
            quadrature::midpoint(nt, np, f)
        };
        (v, (nt * np) as u64)
    })))
}
