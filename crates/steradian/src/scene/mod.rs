//! The TOML scene format: a receiver, an optional sky and any number of emitters.
//!
//! ```toml
//! title = "Unit square light"          # optional
//! description = "..."                   # optional
//!
//! [receiver]
//! point = [0.0, 0.0, 0.0]
//! normal = [0.0, 0.0, 1.0]              # any non-zero length
//!
//! [sky]                                 # optional; θ measured from the receiver normal
//! model = "uniform"                     # "uniform" | "cos_theta" | "cap"
//! radiance = 1.0                        # L0 in W m^-2 sr^-1, default 1
//! # half_angle = 0.3                    # radians, "cap" only
//!
//! [[emitter]]                           # any number
//! shape = "rectangle"
//! corner = [-0.5, -0.5, 1.0]
//! edges = [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]
//! radiance = 1.0                        # default 1
//! two_sided = true                      # default true
//! ```
//!
//! Emitter shapes and their fields:
//! * `triangle`: `vertices = [[x,y,z], [x,y,z], [x,y,z]]`;
//! * `polygon`: `vertices = [...]`, planar, convex, at least 3, either order;
//! * `rectangle`: `corner = [..]`, `edges = [[..], [..]]` (perpendicular);
//! * `disk`: `center = [..]`, `normal = [..]`, `radius = r`;
//! * `sphere`: `center = [..]`, `radius = r`.
//!
//! Integers are accepted wherever a number is expected. Every error is an [`Error`](crate::Error)
//! whose one-line message starts with the path of the field at fault
//! (`emitter[2].radius: must be > 0 (got -1)`); text that is not TOML at all is an
//! [`Error::Syntax`](crate::Error::Syntax) with `line L, column C`.

//!
//! Occluders (`[[occluder]]`, any number) are opaque shapes that emit nothing; they take
//! the same `shape` keys as emitters and no `radiance` or `two_sided`:
//!
//! ```toml
//! [[occluder]]
//! shape = "rectangle"
//! corner = [0.0, -1.0, 1.0]
//! edges = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0]]
//! ```

mod budget;
mod presets;
mod read;
pub use budget::MAX_SCENE_ITEMS;
pub use read::MAX_SCENE_BYTES;
#[cfg(test)]
mod tests;
mod write;

use crate::error::{Result, finite_result};
use crate::geometry::{Disk, Receiver, Rectangle, Shape, ShapeKind};
use crate::radiometry::{self, Emitter, Sky, SkyModel};
use crate::solid_angle;
use crate::visibility;
use glam::DVec3;
use read::{check_placement, placement_fault};

/// A validated scene: a one-sided receiver, an optional sky and emitters in file order.
///
/// The receiver does not lie on any planar emitter nor inside or on any sphere emitter.
/// Normals are kept as written (any non-zero length) so that
/// [`Scene::to_toml_string`] reproduces the scene bit for bit.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    /// Optional title (presets have one).
    pub title: Option<String>,
    /// Optional description (presets have one).
    pub description: Option<String>,
    receiver: Receiver,
    receiver_normal: DVec3,
    sky: Option<Sky>,
    emitters: Vec<Emitter>,
    /// The normal of each disk emitter as written (`None` for other shapes).
    emitter_normals: Vec<Option<DVec3>>,
    /// Opaque shapes that emit nothing, in file order.
    occluders: Vec<Shape>,
    /// The normal of each disk occluder as written (`None` for other shapes).
    occluder_normals: Vec<Option<DVec3>>,
}

/// The result of one emitter in [`Evaluation`].
#[derive(Debug, Clone, PartialEq)]
pub struct EmitterResult {
    /// Index of the emitter in the file (0-based).
    pub index: usize,
    /// The emitter's shape kind; its `Display` (and [`ShapeKind::name`]) is the scene-file
    /// name (`triangle`, `polygon`, `rectangle`, `disk`, `sphere`).
    pub shape: ShapeKind,
    /// Unsigned solid angle Ω of the emitter seen from the receiver point, sr (the whole
    /// shape, whatever hides it).
    pub solid_angle: f64,
    /// Solid angle of the directions in which this emitter is the nearest surface, sr
    /// (over the whole sphere, below the horizon too); equals `solid_angle` when nothing
    /// hides any of it.
    pub visible_solid_angle: f64,
    /// Estimated absolute error of `visible_solid_angle`, sr: 0 for closed forms (nothing
    /// hidden, or the visible part bounded by great circles); where a disk's rim or a
    /// sphere's silhouette bounds the visible part, the summed Gauss–Kronrod estimates of
    /// its rim integrals (about 1e-15 sr).
    pub visible_solid_angle_error: f64,
    /// Irradiance E at the receiver from the part of this emitter actually seen (nearest
    /// surface, emitting side toward the receiver, above the horizon), W m⁻².
    pub irradiance: f64,
    /// Irradiance from this emitter with every other shape removed, W m⁻².
    pub unoccluded_irradiance: f64,
    /// The methods used, `solid-angle method, irradiance method`; the irradiance method of
    /// an emitter hidden in part names the visible-part method.
    pub method: String,
}

/// An occluder in [`Evaluation`].
#[derive(Debug, Clone, PartialEq)]
pub struct OccluderResult {
    /// Index of the occluder in the file (0-based, counting occluders only).
    pub index: usize,
    /// The occluder's shape kind (`Display`: the scene-file name).
    pub shape: ShapeKind,
    /// Unsigned solid angle Ω of the occluder seen from the receiver point, sr.
    pub solid_angle: f64,
}

/// The result of the sky in [`Evaluation`].
#[derive(Debug, Clone, PartialEq)]
pub struct SkyResult {
    /// Irradiance E at the receiver from the sky over the directions that hit no shape,
    /// W m⁻².
    pub irradiance: f64,
    /// Irradiance from the sky with nothing in the way (π L₀, 2π L₀/3, π L₀ sin²α), W m⁻².
    pub unoccluded_irradiance: f64,
    /// The closed form used.
    pub method: String,
}

/// The evaluation of a scene at its receiver.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// One entry per emitter, in file order.
    pub emitters: Vec<EmitterResult>,
    /// One entry per occluder, in file order.
    pub occluders: Vec<OccluderResult>,
    /// The sky, if the scene has one.
    pub sky: Option<SkyResult>,
    /// Total irradiance E = Σ emitters + sky, W m⁻².
    pub irradiance: f64,
    /// A bound on the absolute error of `irradiance` beyond rounding, W m⁻²: 0 where every
    /// part is a closed form.
    pub error_bound: f64,
    /// Whether any shape hides part of another shape or of the sky, as seen from the
    /// receiver.
    pub occlusion: bool,
}

/// The method names of the visible-part computation: convex pieces bounded by great
/// circles with Lambert's formula, or (where a disk's or a sphere's rim bounds the
/// visible part) Stokes contours with rim arcs in closed form, or by Gauss–Kronrod where
/// the closed form was not available (P on a rim's cone).
const VISIBLE_METHOD: &str = "visible-pieces-lambert";
const VISIBLE_RIM_METHOD: &str = "visible-part-stokes-closed-form";
const VISIBLE_RIM_QUADRATURE_METHOD: &str = "visible-part-stokes-gauss-kronrod";

fn sky_hidden_method(model: SkyModel) -> &'static str {
    match model {
        SkyModel::Uniform => "uniform: L0 (pi - E_perp of the visible shapes)",
        SkyModel::CosTheta => "cos_theta: L0 (2 pi / 3 - Arvo second moment of the visible shapes)",
        SkyModel::Cap { .. } => {
            "cap: L0 (pi sin^2(half_angle) - E_perp of the visible shapes in the cap)"
        }
    }
}

fn sky_method(model: SkyModel) -> &'static str {
    match model {
        SkyModel::Uniform => "uniform: pi L0",
        SkyModel::CosTheta => "cos_theta: 2 pi L0 / 3",
        SkyModel::Cap { .. } => "cap: pi L0 sin^2(half_angle)",
    }
}

/// A disk rebuilt from its own parts (its normal made unit), other shapes as they are;
/// with the normal as written.
fn canonical_shape(shape: Shape, prefix: &str) -> Result<(Shape, Option<DVec3>)> {
    if let Shape::Disk(d) = &shape {
        let n = d.normal();
        let disk = Disk::new(d.center(), n, d.radius()).map_err(|x| x.prefixed(prefix))?;
        return Ok((Shape::Disk(disk), Some(n)));
    }
    Ok((shape, None))
}

impl Scene {
    /// A scene from validated parts, checking that the receiver is neither on a planar
    /// emitter nor inside (or on) a sphere emitter. The unit normals of the receiver and
    /// of disks count as the normals "as written" (see [`Scene::to_toml_string`]).
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let receiver = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    /// let sky = Sky::new(SkyModel::Uniform, 1.0)?;
    /// // A disk R = 1 at h = 1, L = 3, hides the sky where it is seen: its
    /// // E⊥ = π·R²/(h² + R²) = π/2, so E = π·1 − 1·π/2 + 3·π/2 = 2π.
    /// let disk = Disk::new(DVec3::Z, -DVec3::Z, 1.0)?;
    /// let scene = Scene::new(receiver, Some(sky), vec![Emitter::new(disk.into(), 3.0, true)?])?;
    /// assert!((scene.evaluate()?.irradiance - std::f64::consts::TAU).abs() < 1e-14);
    /// // A lamp through the receiver point is refused.
    /// let floor = Rectangle::new(DVec3::new(-1.0, -1.0, 0.0), [DVec3::X, DVec3::Y])?;
    /// let e = Scene::new(receiver, None, vec![Emitter::new(floor.into(), 1.0, true)?]);
    /// assert_eq!(e.unwrap_err().to_string(), "emitter[0]: receiver lies on the emitter");
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `emitter[i]: receiver lies on the emitter`,
    /// `emitter[i]: receiver is inside the sphere`.
    pub fn new(receiver: Receiver, sky: Option<Sky>, emitters: Vec<Emitter>) -> Result<Self> {
        let receiver_normal = receiver.normal();
        let receiver =
            Receiver::new(receiver.point(), receiver_normal).map_err(|e| e.prefixed("receiver"))?;
        let mut canonical = Vec::with_capacity(emitters.len());
        let mut normals = Vec::with_capacity(emitters.len());
        for (i, e) in emitters.into_iter().enumerate() {
            let prefix = format!("emitter[{i}]");
            let (shape, n) = canonical_shape(e.shape().clone(), &prefix)?;
            canonical.push(
                Emitter::new(shape, e.radiance(), e.two_sided())
                    .map_err(|x| x.prefixed(&prefix))?,
            );
            normals.push(n);
        }
        for (i, e) in canonical.iter().enumerate() {
            check_placement(
                receiver.point(),
                e.shape(),
                &format!("emitter[{i}]"),
                "emitter",
            )?;
        }
        Ok(Self {
            title: None,
            description: None,
            receiver,
            receiver_normal,
            sky,
            emitters: canonical,
            emitter_normals: normals,
            occluders: Vec::new(),
            occluder_normals: Vec::new(),
        })
    }

    /// The scene with `occluders` added after those it has: opaque shapes that emit
    /// nothing and hide what lies behind them (lamps and sky) as seen from the receiver.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // A card at h = 0.5 over x ∈ [0, 0.3] hides the half x > 0 of the unit-square lamp
    /// // at h = 1 (its shadow reaches x = 0.6 > 0.5): by symmetry E is half the lamp's
    /// // E = 4L·s·atan(s), s = X/√(1 + X²), X = 0.5.
    /// let card = Rectangle::new(DVec3::new(0.0, -0.3, 0.5), [DVec3::X * 0.3, DVec3::Y * 0.6])?;
    /// let scene = Scene::unit_square().with_occluders(vec![card.into()])?;
    /// let s = 0.5 / 1.25f64.sqrt();
    /// assert!((scene.evaluate()?.irradiance - 2.0 * s * s.atan()).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `occluder[i]: receiver lies on the occluder`,
    /// `occluder[i]: receiver is inside the sphere` (`i` counts all occluders).
    pub fn with_occluders(mut self, occluders: Vec<Shape>) -> Result<Self> {
        for shape in occluders {
            let prefix = format!("occluder[{}]", self.occluders.len());
            let (shape, n) = canonical_shape(shape, &prefix)?;
            check_placement(self.receiver.point(), &shape, &prefix, "occluder")?;
            self.occluders.push(shape);
            self.occluder_normals.push(n);
        }
        Ok(self)
    }

    /// The same scene seen from another receiver (its title, shapes, radiances and sky
    /// kept): what [`Scene::new`] then [`Scene::with_occluders`] build from this scene's
    /// parts and `receiver`, with the same checks of the receiver against every shape, but
    /// without rebuilding the shapes, as a picture does for each of its pixels.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // The unit square seen from (0.3, 0, 0): as the scene built anew there.
    /// let r = Receiver::new(DVec3::new(0.3, 0.0, 0.0), DVec3::Z)?;
    /// let moved = Scene::unit_square().with_receiver(r)?;
    /// let built = Scene::new(r, None, Scene::unit_square().emitters().to_vec())?;
    /// assert_eq!(moved.evaluate()?.irradiance, built.evaluate()?.irradiance);
    /// // A receiver in the lamp's plane, inside it, is refused as by Scene::new.
    /// let on = Receiver::new(DVec3::new(0.0, 0.0, 1.0), DVec3::Z)?;
    /// let e = Scene::unit_square().with_receiver(on).unwrap_err();
    /// assert_eq!(e.to_string(), "emitter[0]: receiver lies on the emitter");
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// As [`Scene::new`] and [`Scene::with_occluders`]: `emitter[i]: receiver lies on the
    /// emitter`, `emitter[i]: receiver is inside the sphere`, and the same for
    /// `occluder[i]`.
    pub fn with_receiver(&self, receiver: Receiver) -> Result<Self> {
        let receiver_normal = receiver.normal();
        let receiver =
            Receiver::new(receiver.point(), receiver_normal).map_err(|e| e.prefixed("receiver"))?;
        let p = receiver.point();
        for (i, e) in self.emitters.iter().enumerate() {
            if let Some(reason) = placement_fault(p, e.shape(), "emitter") {
                return Err(crate::Error::invalid(format!("emitter[{i}]"), reason));
            }
        }
        for (i, shape) in self.occluders.iter().enumerate() {
            if let Some(reason) = placement_fault(p, shape, "occluder") {
                return Err(crate::Error::invalid(format!("occluder[{i}]"), reason));
            }
        }
        Ok(Self {
            receiver,
            receiver_normal,
            ..self.clone()
        })
    }

    /// The occluders, in file order: opaque shapes that emit nothing.
    #[must_use]
    pub fn occluders(&self) -> &[Shape] {
        &self.occluders
    }

    /// The reference scene: receiver at the origin with normal +Z, a uniform L = 1
    /// two-sided unit square centred at (0, 0, 1) facing down (−Z). Exact
    /// E = 0.752274688454107 W m⁻² (four times Howell's corner factor, times π).
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // Four corner rectangles 0.5 × 0.5 at h = 1 (Howell's corner factor, X = Y = 0.5):
    /// // E = 4L·s·atan(s), s = X/√(1 + X²); the square's Ω = 4·asin(a²/(a² + 4h²)).
    /// let ev = Scene::unit_square().evaluate()?;
    /// let s = 0.5 / 1.25f64.sqrt();
    /// assert!((ev.irradiance - 4.0 * s * s.atan()).abs() < 1e-14);
    /// assert!((ev.emitters[0].solid_angle - 4.0 * 0.2f64.asin()).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Panics
    /// Never: the scene is built from valid constants.
    #[must_use]
    pub fn unit_square() -> Self {
        let build = || -> Result<Self> {
            let receiver = Receiver::new(DVec3::ZERO, DVec3::Z)?;
            // Edges +Y then +X: right-hand normal Y × X = −Z, facing the receiver.
            let rect = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::Y, DVec3::X])?;
            let light = Emitter::new(Shape::Rectangle(rect), 1.0, true)?;
            let mut scene = Self::new(receiver, None, vec![light])?;
            scene.title = Some("Unit square light".to_string());
            scene.description = Some(
                "Receiver at the origin facing +Z; a uniform L = 1 unit square centred at \
                 (0, 0, 1) facing down. Exact E = 0.752274688454107 W/m^2."
                    .to_string(),
            );
            Ok(scene)
        };
        build().expect("the unit-square scene is made of valid constants")
    }

    /// The receiver.
    #[must_use]
    pub fn receiver(&self) -> &Receiver {
        &self.receiver
    }

    /// The receiver normal as written (any non-zero length; [`Receiver::normal`] is its
    /// unit vector).
    #[must_use]
    pub fn receiver_normal_as_written(&self) -> DVec3 {
        self.receiver_normal
    }

    /// The sky, if any.
    #[must_use]
    pub fn sky(&self) -> Option<&Sky> {
        self.sky.as_ref()
    }

    /// The emitters, in file order.
    #[must_use]
    pub fn emitters(&self) -> &[Emitter] {
        &self.emitters
    }

    /// Evaluates the scene at its receiver, with visibility (the model of [`crate::visibility`]): per emitter the
    /// unsigned solid angle Ω (sr, [`solid_angle::of_shape`]), the solid angle of its
    /// visible part, its irradiance with everything else removed
    /// ([`radiometry::emitter_irradiance`]) and the irradiance of the part actually seen
    /// (its radiance times E⊥ of its visible part above the horizon, 0 when the receiver
    /// sees its back; [`crate::visibility`]); the sky over the directions that hit
    /// nothing; and the total E = Σ emitters + sky. An emitter that overlaps no other
    /// shape as seen from the receiver gets exactly the single-shape closed forms. A
    /// scene without emitters and sky has E = 0.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// use std::f64::consts::PI;
    /// // A sphere R = 1 at d = 2 overhead (L = 2) under a uniform sky (L₀ = 1): the sphere's
    /// // E⊥ = π(R/d)² = π/4 replaces that much sky, E = π − π/4 + 2·π/4 = 5π/4.
    /// let receiver = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    /// let ball = Emitter::new(Sphere::new(2.0 * DVec3::Z, 1.0)?.into(), 2.0, true)?;
    /// let sky = Sky::new(SkyModel::Uniform, 1.0)?;
    /// let ev = Scene::new(receiver, Some(sky), vec![ball])?.evaluate()?;
    /// assert!((ev.irradiance - 1.25 * PI).abs() < 1e-14);
    /// assert!((ev.sky.unwrap().irradiance - 0.75 * PI).abs() < 1e-14);
    /// // The sphere's Ω = 2π(1 − √(1 − (R/d)²)).
    /// assert!((ev.emitters[0].solid_angle - 2.0 * PI * (1.0 - 0.75f64.sqrt())).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// Errors of the solid-angle and irradiance functions, prefixed with `emitter[i]`;
    /// `irradiance: result is not finite` on overflow. Where disks or spheres overlap
    /// other shapes the visible parts come from the general integrator of
    /// [`crate::visibility`], its quadrature estimate in `error_bound`.
    pub fn evaluate(&self) -> Result<Evaluation> {
        let p = self.receiver.point();
        let mut shapes: Vec<Shape> = self.emitters.iter().map(|e| e.shape().clone()).collect();
        shapes.extend(self.occluders.iter().cloned());
        let mut names: Vec<String> = (0..self.emitters.len())
            .map(|i| format!("emitter[{i}]"))
            .collect();
        names.extend((0..self.occluders.len()).map(|i| format!("occluder[{i}]")));
        let vis = visibility::analyse(&self.receiver, &shapes, &names)?;
        let mut occlusion = false;
        let mut error_bound = 0.0;
        let mut emitters = Vec::with_capacity(self.emitters.len());
        let mut total = 0.0;
        for (index, e) in self.emitters.iter().enumerate() {
            let prefix = &names[index];
            let shape = e.shape();
            let solid_angle = solid_angle::of_shape(p, shape)
                .and_then(|x| finite_result("solid_angle", x))
                .map_err(|x| x.prefixed(prefix))?;
            let unoccluded = radiometry::emitter_irradiance(&self.receiver, e)
                .and_then(|x| finite_result("irradiance", x))
                .map_err(|x| x.prefixed(prefix))?;
            let part = vis.part(index);
            let (visible_solid_angle, irradiance, irradiance_method) = match part {
                visibility::VisiblePart {
                    hidden: true,
                    solid_angle: Some(sa),
                    projected: Some(ep),
                    ..
                } => {
                    occlusion = true;
                    let lit = e.two_sided() || self.faces_receiver(shape);
                    let value = if lit { e.radiance() * ep } else { 0.0 };
                    if lit {
                        error_bound += e.radiance() * part.projected_error;
                    }
                    let method = if part.projected_error > 0.0 {
                        VISIBLE_RIM_QUADRATURE_METHOD
                    } else if std::iter::once(shape)
                        .chain(part.hidden_by.iter().map(|&j| &shapes[j]))
                        .any(|s| matches!(s, Shape::Disk(_) | Shape::Sphere(_)))
                    {
                        VISIBLE_RIM_METHOD
                    } else {
                        VISIBLE_METHOD
                    };
                    (*sa, finite_result("irradiance", value)?, method)
                }
                _ => (solid_angle, unoccluded, radiometry::method(shape)),
            };
            let visible_solid_angle_error = if part.hidden {
                part.solid_angle_error
            } else {
                0.0
            };
            total += irradiance;
            emitters.push(EmitterResult {
                index,
                shape: shape.kind(),
                solid_angle,
                visible_solid_angle,
                visible_solid_angle_error,
                irradiance,
                unoccluded_irradiance: unoccluded,
                method: format!("{}, {irradiance_method}", solid_angle::method(shape)),
            });
        }
        let mut occluders = Vec::with_capacity(self.occluders.len());
        for (index, shape) in self.occluders.iter().enumerate() {
            let solid_angle = solid_angle::of_shape(p, shape)
                .and_then(|x| finite_result("solid_angle", x))
                .map_err(|x| x.prefixed(&format!("occluder[{index}]")))?;
            occlusion |= vis.part(self.emitters.len() + index).hidden;
            occluders.push(OccluderResult {
                index,
                shape: shape.kind(),
                solid_angle,
            });
        }
        let sky = self.evaluate_sky(&vis, &names)?;
        if let Some((result, hidden, err)) = &sky {
            error_bound += err;
            occlusion |= hidden;
            total += result.irradiance;
        }
        let sky = sky.map(|(result, _, _)| result);
        Ok(Evaluation {
            emitters,
            occluders,
            sky,
            irradiance: finite_result("irradiance", total)?,
            error_bound,
            occlusion,
        })
    }

    /// The sky's part of [`Scene::evaluate`]: its result, whether shapes hide part of it
    /// and the quadrature estimate of its error; `None` without a sky.
    fn evaluate_sky(
        &self,
        vis: &visibility::Analysis,
        names: &[String],
    ) -> Result<Option<(SkyResult, bool, f64)>> {
        let Some(s) = &self.sky else {
            return Ok(None);
        };
        let unoccluded = finite_result("sky.irradiance", radiometry::sky_irradiance(s))?;
        let (irradiance, hidden, err) = vis.sky_irradiance(s, names)?;
        let irradiance = finite_result("sky.irradiance", irradiance)?;
        let method = if hidden {
            sky_hidden_method(s.model())
        } else {
            sky_method(s.model())
        };
        let result = SkyResult {
            irradiance,
            unoccluded_irradiance: unoccluded,
            method: method.to_string(),
        };
        Ok(Some((result, hidden, err)))
    }

    /// Whether a one-sided planar emitter shows the receiver its emitting side (the side
    /// its normal points to); spheres always do.
    fn faces_receiver(&self, shape: &Shape) -> bool {
        let p = self.receiver.point();
        match shape {
            Shape::Sphere(_) => true,
            Shape::Disk(d) => d.normal().dot(p - d.center()) > 0.0,
            _ => {
                let v = shape.polygon_vertices().unwrap_or_default();
                let n = shape.normal().unwrap_or(DVec3::Z);
                let c = v.iter().map(|x| n.dot(p - *x)).sum::<f64>();
                c > 0.0
            }
        }
    }
}
