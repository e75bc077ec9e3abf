//! # steradian — solid angles and radiometric integrals
//!
//! The math core of the steradian teaching visualiser: plane and solid angles, the
//! small-patch approximation, spherical-coordinate patches and the irradiance
//! E(p, n) = ∫Ω L cosθ dω of uniform Lambertian emitters and skies, each computed
//! exactly in f64 with formulas chosen to stay accurate where the textbook forms fail;
//! Monte Carlo estimators of the same integrals; and [`check`], the tools a course's
//! unit tests need to check a student's own samplers and estimators against them.
//!
//! ## Quick start
//!
//! ```toml
//! [dependencies]
//! steradian = "0.1"
//! ```
//!
//! Everything below comes from one import, `use steradian::prelude::*;`.
//!
//! **The exact irradiance of a rectangle lamp.**
//!
//! ```
//! use steradian::prelude::*;
//! let receiver = Receiver::new(DVec3::ZERO, DVec3::Z)?;
//! // A unit square at height 1 facing down: edges [Y, X], normal Y × X = −Z.
//! let lamp = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::Y, DVec3::X])?;
//! let e = lamp.irradiance(&receiver, 1.0, false)?;   // L = 1 W m⁻² sr⁻¹, one-sided
//! assert!((e - 0.752274688454107).abs() < 1e-14);   // W m⁻²
//! let omega = lamp.solid_angle(receiver.point())?;  // sr
//! assert!((omega - 4.0 * 0.2f64.asin()).abs() < 1e-14); // square a at height h: 4 asin(a²/(a² + 4h²))
//! # Ok::<(), steradian::Error>(())
//! ```
//!
//! The shapes, [`Receiver`], [`Scene`] and the vectors are also at the crate root:
//!
//! ```
//! use steradian::{DVec3, Receiver, Rectangle, Scene};
//! let lamp = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::Y, DVec3::X])?;
//! let scene = Scene::one_lamp(Receiver::new(DVec3::ZERO, DVec3::Z)?, lamp, 1.0, false)?;
//! // Four corner rectangles 0.5 × 0.5 at h = 1 (X = Y = 0.5): E = 4 s atan s, s = X/√(1 + X²).
//! let s = 0.5 / 1.25f64.sqrt();
//! assert!((scene.evaluate()?.irradiance - 4.0 * s * s.atan()).abs() < 1e-14);
//! # Ok::<(), steradian::Error>(())
//! ```
//!
//! **Checking your own estimator** (uniform points on the lamp's area): sample by sample
//! against the library's estimator of the same kind, and its mean against the exact E.
//!
//! ```
//! use steradian::check::{Estimate, assert_estimate, compare_per_sample};
//! use steradian::prelude::*;
//! let receiver = Receiver::new(DVec3::ZERO, DVec3::Z)?;
//! let lamp = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::Y, DVec3::X])?;
//! let scene = Scene::one_lamp(receiver, lamp, 1.0, false)?;
//! let mine = |u: &[[f64; 2]]| {
//!     let [a, b] = lamp.edges();
//!     let d = lamp.corner() + u[0][0] * a + u[0][1] * b - receiver.point();
//!     let cos_i = receiver.normal().dot(d).max(0.0) / d.length();
//!     let cos_o = lamp.normal().dot(-d).max(0.0) / d.length();
//!     cos_i * cos_o / d.length_squared() * lamp.area()   // f / p with p = 1 / area
//! };
//! compare_per_sample(&scene, EstimatorKind::Area, mine).unwrap();
//! let est: Estimate = PointSet::Random.points(1).take(20_000).map(|u| mine(&[u])).collect();
//! assert_estimate(&est, scene.evaluate()?.irradiance, 4.0);
//! # Ok::<(), steradian::Error>(())
//! ```
//!
//! **Checking your own sampler** against its own pdf (the pdf integrates to 1, samples are
//! unit directions in the domain with the pdf the pdf function gives, and a χ² test of
//! their histogram); a bug fails with a message that names it.
//!
//! ```
//! use std::f64::consts::{FRAC_1_PI, TAU};
//! use steradian::check::{Directions, check_direction_sampler};
//! use steradian::prelude::*;
//! let pdf = |d: DVec3| d.z.max(0.0) * FRAC_1_PI;              // cosθ / π
//! let sample = |u: [f64; 2]| {
//!     let (r, phi) = (u[0].sqrt(), TAU * u[1]);
//!     let dir = DVec3::new(r * phi.cos(), r * phi.sin(), (1.0 - u[0]).sqrt());
//!     DirectionSample { dir, pdf: pdf(dir) }
//! };
//! check_direction_sampler(&(sample, pdf), Directions::Hemisphere, 50_000, 1).unwrap();
//! // The same sampler with its pdf off by a factor of 2:
//! let half = |d: DVec3| 0.5 * pdf(d);
//! let bad = (|u| DirectionSample { pdf: half(sample(u).dir), ..sample(u) }, half);
//! let e = check_direction_sampler(&bad, Directions::Hemisphere, 50_000, 1).unwrap_err();
//! assert!(e.to_string().contains("integrates to 0.5"), "{e}");
//! ```
//!
//! The crate's `examples/` hold four homeworks (an area-sampling estimator, a cosine
//! sampler, the solid angles of a triangle and an off-axis disk, a scene file); run one
//! with `cargo run -p steradian --example hw2_cosine_sampler`.
//!
//! ## Where to start
//! * Shapes ([`Triangle`], [`Polygon`], [`Rectangle`], [`Disk`], [`Sphere`]) and their
//!   methods `solid_angle(p)`, `solid_angle_signed(p)`, `irradiance(&receiver, radiance,
//!   two_sided)`; any shape `.into()` a [`Shape`].
//! * A scene: [`Scene::one_lamp`](scene::Scene::one_lamp) in code, a TOML file with
//!   `text.parse::<Scene>()` or [`Scene::from_path`](scene::Scene::from_path), or a
//!   compiled-in [`Scene::preset`](scene::Scene::preset); then
//!   [`Scene::evaluate`](scene::Scene::evaluate) for the exact values.
//! * Samplers: [`sampling`] (each with its pdf and inverse beside it); point sets:
//!   [`PointSet::points`](sampling::points::PointSet::points).
//! * Checking your own work: [`check`].
//!
//! ## Conventions
//! * Vectors are [`DVec3`] (f64, the [`glam`] crate re-exported at the version the core
//!   uses), right-handed Cartesian, any consistent length unit.
//! * Angles in radians, solid angles in steradians (sr), 0 ≤ Ω ≤ 4π.
//! * θ is the polar angle from the receiver normal (or +Z), φ the azimuth.
//! * Radiance L in W m⁻² sr⁻¹, irradiance E in W m⁻².
//! * **Arguments: what is seen from where, point first.** Solid angles take the point P
//!   then the shape (`solid_angle::disk(p, &d)`, `d.solid_angle(p)`); irradiances take
//!   the receiver (`&Receiver`: point and normal), then the shape, the radiance and
//!   `two_sided` (`radiometry::disk_irradiance(&r, &d, l, two_sided)`,
//!   `d.irradiance(&r, l, two_sided)`). The shape methods are the uniform form; a sphere's
//!   `irradiance` takes `two_sided` too and ignores it (a sphere is closed), and the free
//!   function `radiometry::sphere_irradiance` has no such argument.
//! * **Formula helpers take the formula's quantities, builders take angles.**
//!   `patch::small_patch_approx(dA, cosθ, r)` is the formula ω ≈ dA cosθ / r² and takes
//!   cosθ; `patch::square_patch(s, r, tilt)` builds a tilted square and takes the angle
//!   (its approximation is `small_patch_approx(s², tilt.cos(), r)`).
//! * Emitters are uniform Lambertian and two-sided unless `two_sided = false`, in which
//!   case they emit only toward their normal (the right-hand normal of the vertex order
//!   for polygons, `normal` for disks).
//! * The receiver is one-sided: cosθᵢ is clipped at 0, so anything below its tangent
//!   plane (the horizon) contributes nothing.
//! * Bad input is an [`Error`] whose one-line message names the field; no function
//!   panics on user data or returns a silent NaN. (The `assert_*` functions of [`check`]
//!   are test assertions: they panic on purpose.)
//!
//! * "The lecture" in these docs is the solid-angle lecture the steradian app is built
//!   from (plane angle, solid angle, the small patch, irradiance, the area form). Its
//!   figures are named where a function computes one — Fig. 1 the plane angle θ = s/r,
//!   Fig. 2 the solid angle ω = S/r², Fig. 3 the small patch dA cosθ/r², Fig. 4 the
//!   footprint a cone cuts from a plane, Fig. 5 the (θ, φ) patch sinθ dθ dφ; Figs. 2–5
//!   have compiled-in presets, `Scene::preset("fig3_small_patch")` and so on.
//!
//! ## Traps
//! * **A one-sided lamp faces along its right-hand normal.** The unit square above a
//!   receiver at the origin needs `edges = [Y, X]` (normal Y × X = −Z, facing down);
//!   with `[X, Y]` it faces up, away from the receiver, and gives E = 0.
//! * **Signed solid angles are negative in front of the normal**: seen from the side the
//!   normal points to, `solid_angle_signed` is −Ω. The downward-facing lamp above has a
//!   negative signed solid angle from the receiver; use `solid_angle` for Ω itself.
//! * A sample whose pdf is 0 is a valid sample with contribution 0: never divide by it.
//!
//! ## Cargo features
//! * `parallel` (default): estimator runs use the rayon thread pool; results are
//!   bit-identical with and without it (chunks merge in order). Turn it off
//!   (`default-features = false`) for wasm32 builds without threads.
//!
//! ## Progressive computation (the app's machinery)
//! Start at [`progressive`]: the resumable jobs that do a bounded amount of work per
//! call, so that the app never blocks a frame — [`progressive::ConvergeJob`] (a
//! convergence study of a [`progressive::Work`]) and [`progressive::Tracer`] (one run's
//! samples one at a time). They are apart from the formulas: [`estimate::study`] builds
//! the jobs for a scene and holds the tables' figures, shared by the CLI and the app
//! ([`estimate::figures::figures_of`] measures "time to 1e-3" for both);
//! [`estimate::gallery`] holds only the numbers behind the textbook failures (the cases,
//! their order and labels are the app's). A course's tests rarely need any of it:
//! [`check::converge_mine`] runs a whole study in one call.
//!
//! ## Same bits natively and in the browser
//! Every transcendental function goes through [`math::Portable`] (the `libm` crate), so a
//! wasm32 run reproduces a native one bit for bit. Two guards keep it so: clippy's
//! `disallowed-methods` (the crate's `clippy.toml`) rejects `f64::sin`, `atan2`, `exp`,
//! `ln`, `powf`, … in the library's sources, and a test scans them for such calls. One
//! path lies outside both guards: the `ellip` crate's Carlson integrals, used by the disk
//! solid angle, call `f64::powf` once, on a constant, to set the stopping threshold of
//! their duplication loop. The threshold decides only when the loop stops, not the value
//! it converges to; a one-ulp difference between platforms would change a result only if
//! an iterate lands within that ulp of the threshold.
//!
//! ## Modules
//! * [`prelude`]: the names above in one import.
//! * [`geometry`]: validated shapes and the receiver.
//! * [`plane_angle`]: θ = s/r and the angle a 2-D polyline subtends.
//! * [`solid_angle`]: Ω of every shape seen from a point, signed where planar.
//! * [`patch`]: the small-patch form dA cosθ / r² and the spherical (θ, φ) patch.
//! * [`radiometry`]: analytic irradiance of emitters and skies at a one-sided receiver.
//! * [`scene`]: the TOML scene format, the presets, and evaluation.
//! * [`sampling`]: direction and area samplers with their pdfs and inverses; point sets.
//! * [`estimate`]: Monte Carlo and quadrature estimators of E, their statistics and
//!   studies.
//! * [`check`]: checks of estimates, samplers and estimators for unit tests.
//! * [`picture`]: the irradiance over a floor of receivers, one value per pixel, exactly
//!   or by Monte Carlo (what a renderer computes).
//! * [`naive`]: the textbook formulas kept on purpose, in f32 and f64, for failure lessons.
//! * [`visibility`]: the visible part of each shape from the receiver (nearest surface).
//! * [`math`]: robust scalar and vector helpers, [`math::Portable`].
//! * [`error`]: the crate's [`Error`] and [`Result`].
#![forbid(unsafe_code)]
// Transcendentals go through `math::Portable`; `clippy.toml` lists the std ones. Unit tests
// may use std as an independent reference (the source scan still covers them).
#![cfg_attr(not(test), warn(clippy::disallowed_methods))]

mod area_quadrature;
pub mod check;
mod debug_impls;
pub mod error;
pub mod estimate;
pub mod geometry;
mod iterate;
pub mod math;
pub mod naive;
pub mod patch;
pub mod picture;
pub mod plane_angle;
pub mod prelude;
pub mod progressive;
pub mod radiometry;
pub mod sampling;
pub mod scene;
mod shape_methods;
pub mod solid_angle;
pub mod visibility;

pub use error::{Error, Result};
/// The vector crate of the core, at exactly the version it uses (`steradian::glam::DVec3`).
pub use glam;
pub use glam::{DVec2, DVec3};
pub use iterate::PointIter;
// The shapes, the receiver and the scene at the crate root too (crate page, Quick start).
pub use geometry::{Disk, Polygon, Receiver, Rectangle, Shape, Sphere, Triangle};
pub use scene::Scene;
