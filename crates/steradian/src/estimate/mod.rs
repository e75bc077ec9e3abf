//! Estimators of the irradiance E = ∫Ω L cosθ dω: over solid angle, in (θ, φ), over the
//! emitters' area, and by product quadrature; their statistics and their runs.

pub mod batch;
pub mod engine;
pub mod estimators;
pub mod failure;
pub mod figures;
pub mod gallery;
pub mod prepared;
pub mod quadrature;
pub mod rows;
pub mod runs;
pub mod stats;
pub mod study;
