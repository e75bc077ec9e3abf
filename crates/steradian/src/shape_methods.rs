//! Methods on the shapes: solid angle and irradiance as `shape.solid_angle(p)` and
//! `shape.irradiance(&receiver, radiance, two_sided)`, and `From` each shape for [`Shape`].
//!
//! One argument order everywhere: the **point or receiver first, the shape second**,
//! i.e. "seen from here, that". Solid angles take the point P ([`DVec3`]), irradiances a
//! [`&Receiver`](Receiver) (point and normal), then the radiance L (W m⁻² sr⁻¹) and
//! whether the emitter is two-sided. The methods here are the same functions as
//! [`crate::solid_angle`] and [`crate::radiometry`], whose free functions take
//! `(p, &shape)` and `(&receiver, &shape, …)` in the same order.
//!
//! **Traps.**
//! * The signed solid angles are **negative when P is in front of the shape** (on the
//!   side its normal points to): a lamp facing down at a receiver below it has a
//!   negative signed Ω. Use the unsigned [`Triangle::solid_angle`] unless the sign matters.
//! * A one-sided emitter (`two_sided = false`) emits only toward its right-hand normal.
//!   The unit square above the origin needs `edges = [Y, X]` (normal Y × X = −Z, facing
//!   down) to light a receiver below it; with `[X, Y]` it faces up and gives E = 0.

use crate::error::Result;
use crate::geometry::{Disk, Polygon, Receiver, Rectangle, Shape, Sphere, Triangle};
use crate::radiometry::{self, Emitter};
use crate::scene::Scene;
use crate::solid_angle;
use glam::DVec3;

macro_rules! from_shape {
    ($($t:ident),*) => {$(
        impl From<$t> for Shape {
            #[doc = concat!("The [`", stringify!($t), "`] as a [`Shape::", stringify!($t), "`].")]
            fn from(s: $t) -> Self {
                Self::$t(s)
            }
        }
    )*};
}
from_shape!(Triangle, Polygon, Rectangle, Disk, Sphere);

impl Triangle {
    /// Unsigned solid angle Ω (sr, 0 ≤ Ω ≤ 2π) of the triangle seen from `p`
    /// (Van Oosterom–Strackee tan(Ω/2) = |a·(b×c)| / (abc + (a·b)c + (a·c)b + (b·c)a)).
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // One octant: the triangle X, Y, Z seen from the origin is 4π/8.
    /// let t = Triangle::new([DVec3::X, DVec3::Y, DVec3::Z])?;
    /// assert!((t.solid_angle(DVec3::ZERO)? - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `point: must be finite`.
    pub fn solid_angle(&self, p: DVec3) -> Result<f64> {
        solid_angle::triangle(p, self)
    }

    /// Signed solid angle (sr): negative when `p` is on the side the normal points to.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // The octant triangle X, Y, Z from the origin: Ω = 4π/8. Its normal
    /// // (Y − X) × (Z − X) ∥ (1, 1, 1) points away from the origin, so the sign is +.
    /// let t = Triangle::new([DVec3::X, DVec3::Y, DVec3::Z])?;
    /// let octant = std::f64::consts::FRAC_PI_2;
    /// assert!((t.solid_angle_signed(DVec3::ZERO)? - octant).abs() < 1e-15);
    /// // The reverse order turns the normal towards the origin: −Ω.
    /// let back = Triangle::new([DVec3::X, DVec3::Z, DVec3::Y])?;
    /// assert!((back.solid_angle_signed(DVec3::ZERO)? + octant).abs() < 1e-15);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `point: must be finite`.
    pub fn solid_angle_signed(&self, p: DVec3) -> Result<f64> {
        solid_angle::triangle_signed(p, self)
    }

    /// Irradiance E (W m⁻²) of the uniform Lambertian triangle of radiance L at the
    /// one-sided receiver: Lambert's formula on the polygon clipped to the horizon.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let r = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    /// // The centre and two corners of the unit square at h = 1: by symmetry a quarter of
    /// // the square's E = 4L·s·atan(s), s = X/√(1 + X²), X = 0.5 (four corner rectangles).
    /// let t = Triangle::new([DVec3::Z, DVec3::new(0.5, -0.5, 1.0), DVec3::new(0.5, 0.5, 1.0)])?;
    /// let s = 0.5 / 1.25f64.sqrt();
    /// assert!((t.irradiance(&r, 1.0, true)? - s * s.atan()).abs() < 1e-15);
    /// // Its right-hand normal is +Z, away from the receiver: one-sided it gives nothing.
    /// assert_eq!(t.irradiance(&r, 1.0, false)?, 0.0);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `radiance: must be finite`, `radiance: must be >= 0`.
    pub fn irradiance(&self, r: &Receiver, radiance: f64, two_sided: bool) -> Result<f64> {
        radiometry::polygon_irradiance(r, &self.vertices(), radiance, two_sided)
    }
}

impl Polygon {
    /// Unsigned solid angle Ω (sr) of the polygon seen from `p` (a fan of triangles).
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // A regular hexagon (circumradius R = 1, apothem a = √3/2) at height h = 1 on its
    /// // axis: Ω = 2π − 2n·asin(sin(π/n)·h/√(h² + a²)), n = 6.
    /// let hex: Vec<DVec3> = (0..6)
    ///     .map(|k| (k as f64 * std::f64::consts::FRAC_PI_3).sin_cos())
    ///     .map(|(s, c)| DVec3::new(c, s, 1.0))
    ///     .collect();
    /// let exact = std::f64::consts::TAU - 12.0 * (0.5 / 1.75f64.sqrt()).asin();
    /// assert!((Polygon::new(hex)?.solid_angle(DVec3::ZERO)? - exact).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `point: must be finite`.
    pub fn solid_angle(&self, p: DVec3) -> Result<f64> {
        solid_angle::polygon(p, self)
    }

    /// Signed solid angle (sr): negative when `p` is on the side the normal points to.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // The unit square as a polygon at height 1, counter-clockwise seen from above:
    /// // normal +Z, away from the origin below, so +Ω = 4·asin(a²/(a² + 4h²)).
    /// let square = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)];
    /// let poly = Polygon::new(square.iter().map(|&(x, y)| DVec3::new(x, y, 1.0)).collect())?;
    /// let exact = 4.0 * 0.2f64.asin();
    /// assert!((poly.solid_angle_signed(DVec3::ZERO)? - exact).abs() < 1e-14);
    /// // Seen from above (the side the normal points to) it is −Ω.
    /// assert!((poly.solid_angle_signed(DVec3::new(0.0, 0.0, 2.0))? + exact).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `point: must be finite`.
    pub fn solid_angle_signed(&self, p: DVec3) -> Result<f64> {
        solid_angle::polygon_signed(p, self)
    }

    /// Irradiance E (W m⁻²) of the uniform Lambertian polygon at the receiver.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let r = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    /// // The unit square at h = 1 turned by 45° about the axis: the square's own
    /// // E = 4L·s·atan(s), s = X/√(1 + X²), X = 0.5 (four corner rectangles).
    /// let q = 0.5f64.sqrt();
    /// let diamond = [(q, 0.0), (0.0, q), (-q, 0.0), (0.0, -q)];
    /// let lamp = Polygon::new(diamond.iter().map(|&(x, y)| DVec3::new(x, y, 1.0)).collect())?;
    /// let s = 0.5 / 1.25f64.sqrt();
    /// assert!((lamp.irradiance(&r, 1.0, true)? - 4.0 * s * s.atan()).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `radiance: must be finite`, `radiance: must be >= 0`.
    pub fn irradiance(&self, r: &Receiver, radiance: f64, two_sided: bool) -> Result<f64> {
        radiometry::polygon_irradiance(r, self.vertices(), radiance, two_sided)
    }
}

impl Rectangle {
    /// Unsigned solid angle Ω (sr) of the rectangle seen from `p`.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // A cube face seen from the cube's centre: 4π/6.
    /// let face = Rectangle::new(DVec3::new(-1.0, -1.0, 1.0), [2.0 * DVec3::X, 2.0 * DVec3::Y])?;
    /// let omega = face.solid_angle(DVec3::ZERO)?;
    /// assert!((omega - 4.0 * std::f64::consts::PI / 6.0).abs() < 1e-14);
    /// // The normal X × Y = +Z points away from the origin: the signed Ω is positive there.
    /// assert!(face.solid_angle_signed(DVec3::ZERO)? > 0.0);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `point: must be finite`.
    pub fn solid_angle(&self, p: DVec3) -> Result<f64> {
        solid_angle::rectangle(p, self)
    }

    /// Signed solid angle (sr): negative when `p` is on the side the normal points to.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // A lamp facing down at the origin (edges [Y, X], normal −Z): the origin is in
    /// // front of it, so the signed Ω is −4·asin(a²/(a² + 4h²)) = −4·asin(1/5).
    /// let lamp = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::Y, DVec3::X])?;
    /// let signed = lamp.solid_angle_signed(DVec3::ZERO)?;
    /// assert!((signed + 4.0 * 0.2f64.asin()).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `point: must be finite`.
    pub fn solid_angle_signed(&self, p: DVec3) -> Result<f64> {
        solid_angle::rectangle_signed(p, self)
    }

    /// Irradiance E (W m⁻²) of the uniform Lambertian rectangle at the receiver.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let r = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    /// // Edges [Y, X]: normal Y × X = −Z faces the receiver below (needed when one-sided).
    /// let lamp = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::Y, DVec3::X])?;
    /// assert!((lamp.irradiance(&r, 1.0, false)? - 0.752274688454107).abs() < 1e-14);
    /// let wrong_way = Rectangle::new(DVec3::new(-0.5, -0.5, 1.0), [DVec3::X, DVec3::Y])?;
    /// assert_eq!(wrong_way.irradiance(&r, 1.0, false)?, 0.0);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `radiance: must be finite`, `radiance: must be >= 0`.
    pub fn irradiance(&self, r: &Receiver, radiance: f64, two_sided: bool) -> Result<f64> {
        radiometry::polygon_irradiance(r, &self.vertices(), radiance, two_sided)
    }
}

impl Disk {
    /// Unsigned solid angle Ω (sr) of the disk seen from `p`, on or off its axis
    /// (Paxton's elliptic form near, a Legendre series far). Same value as
    /// `solid_angle::disk(p, &disk)`.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // On the axis at height h: Ω = 2π(1 − h/√(h² + R²)).
    /// let d = Disk::new(DVec3::ZERO, DVec3::Z, 1.0)?;
    /// let exact = std::f64::consts::TAU * (1.0 - 2.0 / 5f64.sqrt());
    /// assert!((d.solid_angle(DVec3::new(0.0, 0.0, 2.0))? - exact).abs() < 1e-15);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `point: must be finite`.
    pub fn solid_angle(&self, p: DVec3) -> Result<f64> {
        solid_angle::disk(p, self)
    }

    /// Signed solid angle (sr): negative when `p` is on the side the normal points to.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // R = 2 at h = 1 on the axis: Ω = 2π(1 − h/√(h² + R²)) = 2π(1 − 1/√5).
    /// let exact = std::f64::consts::TAU * (1.0 - 1.0 / 5f64.sqrt());
    /// let down = Disk::new(DVec3::Z, -DVec3::Z, 2.0)?; // faces the origin: −Ω
    /// assert!((down.solid_angle_signed(DVec3::ZERO)? + exact).abs() < 1e-14);
    /// let up = Disk::new(DVec3::Z, DVec3::Z, 2.0)?; // faces away: +Ω
    /// assert!((up.solid_angle_signed(DVec3::ZERO)? - exact).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `point: must be finite`.
    pub fn solid_angle_signed(&self, p: DVec3) -> Result<f64> {
        solid_angle::disk_signed(p, self)
    }

    /// Irradiance E (W m⁻²) of the uniform Lambertian disk at the receiver (closed-form
    /// contour integral over the part above the horizon).
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let r = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    /// // R = 1 at h = 2 on the axis, facing down, L = 2: E = πL·R²/(h² + R²) = 2π/5.
    /// let lamp = Disk::new(DVec3::new(0.0, 0.0, 2.0), -DVec3::Z, 1.0)?;
    /// let exact = 2.0 * std::f64::consts::PI / 5.0;
    /// assert!((lamp.irradiance(&r, 2.0, false)? - exact).abs() < 1e-14);
    /// // Facing up (away from the receiver) a one-sided disk gives nothing.
    /// let away = Disk::new(DVec3::new(0.0, 0.0, 2.0), DVec3::Z, 1.0)?;
    /// assert_eq!(away.irradiance(&r, 2.0, false)?, 0.0);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `radiance: must be finite`, `radiance: must be >= 0`.
    pub fn irradiance(&self, r: &Receiver, radiance: f64, two_sided: bool) -> Result<f64> {
        radiometry::disk_irradiance(r, self, radiance, two_sided)
    }
}

impl Sphere {
    /// Solid angle Ω = 2π(1 − cos α), sin α = R/d (sr) of the sphere seen from `p` outside it.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let s = Sphere::new(DVec3::new(0.0, 0.0, 2.0), 1.0)?;
    /// let exact = std::f64::consts::TAU * (1.0 - 3f64.sqrt() / 2.0);
    /// assert!((s.solid_angle(DVec3::ZERO)? - exact).abs() < 1e-15);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `point: must be finite`, `point: inside the sphere`.
    pub fn solid_angle(&self, p: DVec3) -> Result<f64> {
        solid_angle::sphere(p, self)
    }

    /// Irradiance E (W m⁻²) of the uniform Lambertian sphere at the receiver (the
    /// element-to-sphere view factor, horizon included). A sphere is closed, so
    /// `two_sided` is accepted for a uniform signature and has no effect.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let r = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    /// // R = 1 at d = 4, θ = 60° off the normal (height 2 ≥ R: wholly above the
    /// // horizon): E = πL·cosθ·(R/d)² = π/32.
    /// let (sin, cos) = std::f64::consts::FRAC_PI_3.sin_cos();
    /// let ball = Sphere::new(4.0 * DVec3::new(sin, 0.0, cos), 1.0)?;
    /// let exact = std::f64::consts::PI / 32.0;
    /// assert!((ball.irradiance(&r, 1.0, false)? - exact).abs() < 1e-15);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `point: inside the sphere`, `radiance: must be finite`, `radiance: must be >= 0`.
    pub fn irradiance(&self, r: &Receiver, radiance: f64, two_sided: bool) -> Result<f64> {
        let _ = two_sided;
        radiometry::sphere_irradiance(r, self, radiance)
    }
}

impl Shape {
    /// Unsigned solid angle Ω (sr) of the shape seen from `p` ([`solid_angle::of_shape`]).
    ///
    /// ```
    /// use steradian::prelude::*;
    /// // The four faces of a regular tetrahedron about the origin: π each, by symmetry.
    /// let v = [(1.0, 1.0, 1.0), (1.0, -1.0, -1.0), (-1.0, 1.0, -1.0), (-1.0, -1.0, 1.0)]
    ///     .map(|(x, y, z)| DVec3::new(x, y, z));
    /// for k in 0..4 {
    ///     let face: Shape = Triangle::new([v[k], v[(k + 1) % 4], v[(k + 2) % 4]])?.into();
    ///     assert!((face.solid_angle(DVec3::ZERO)? - std::f64::consts::PI).abs() < 1e-14);
    /// }
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// As the method of the shape's type.
    pub fn solid_angle(&self, p: DVec3) -> Result<f64> {
        solid_angle::of_shape(p, self)
    }

    /// Irradiance E (W m⁻²) of the shape as a uniform Lambertian emitter of radiance L
    /// at the receiver ([`radiometry::emitter_irradiance`]).
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let r = Receiver::new(DVec3::ZERO, DVec3::Z)?;
    /// let lamp: Shape = Disk::new(DVec3::new(0.0, 0.0, 2.0), -DVec3::Z, 1.0)?.into();
    /// // On-axis disk: E = πL R²/(h² + R²) = π/5.
    /// assert!((lamp.irradiance(&r, 1.0, true)? - std::f64::consts::PI / 5.0).abs() < 1e-15);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// As the method of the shape's type.
    pub fn irradiance(&self, r: &Receiver, radiance: f64, two_sided: bool) -> Result<f64> {
        match self {
            Self::Triangle(t) => t.irradiance(r, radiance, two_sided),
            Self::Polygon(p) => p.irradiance(r, radiance, two_sided),
            Self::Rectangle(q) => q.irradiance(r, radiance, two_sided),
            Self::Disk(d) => d.irradiance(r, radiance, two_sided),
            Self::Sphere(s) => s.irradiance(r, radiance, two_sided),
        }
    }
}

impl Scene {
    /// A scene of one receiver and one uniform Lambertian lamp of radiance L
    /// (W m⁻² sr⁻¹), no sky: a one-lamp scene in one expression.
    ///
    /// ```
    /// use steradian::prelude::*;
    /// let scene = Scene::one_lamp(
    ///     Receiver::new(DVec3::ZERO, DVec3::Z)?,
    ///     Sphere::new(DVec3::new(0.0, 0.0, 3.0), 1.0)?,
    ///     1.0,
    ///     true,
    /// )?;
    /// // E = πL (R/d)² for a sphere wholly above the horizon.
    /// assert!((scene.evaluate()?.irradiance - std::f64::consts::PI / 9.0).abs() < 1e-15);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// `radiance: must be finite`, `radiance: must be >= 0`,
    /// `emitter[0]: receiver lies on the emitter`, `emitter[0]: receiver is inside the sphere`.
    pub fn one_lamp(
        receiver: Receiver,
        lamp: impl Into<Shape>,
        radiance: f64,
        two_sided: bool,
    ) -> Result<Self> {
        let emitter = Emitter::new(lamp.into(), radiance, two_sided)?;
        Self::new(receiver, None, vec![emitter])
    }
}

/// Which kind a [`Shape`] is, without its geometry: the typed form of the scene file's
/// shape name, as reported in [`crate::scene::EmitterResult::shape`].
///
/// ```
/// use steradian::geometry::{Disk, Shape, ShapeKind};
/// use steradian::DVec3;
/// let d = Shape::from(Disk::new(DVec3::Z, -DVec3::Z, 0.5)?);
/// assert_eq!(d.kind(), ShapeKind::Disk);
/// assert_eq!(d.kind().to_string(), "disk");
/// # Ok::<(), steradian::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ShapeKind {
    /// A triangle.
    Triangle,
    /// A planar convex polygon.
    Polygon,
    /// A rectangle (corner and two edges).
    Rectangle,
    /// A disk (centre, normal, radius).
    Disk,
    /// A sphere (centre, radius).
    Sphere,
}

impl ShapeKind {
    /// The scene-file name: `triangle`, `polygon`, `rectangle`, `disk`, `sphere`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Triangle => "triangle",
            Self::Polygon => "polygon",
            Self::Rectangle => "rectangle",
            Self::Disk => "disk",
            Self::Sphere => "sphere",
        }
    }
}

impl std::fmt::Display for ShapeKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl Shape {
    /// The kind of this shape ([`ShapeKind`]); `shape.kind().name() == shape.name()`.
    #[must_use]
    pub const fn kind(&self) -> ShapeKind {
        match self {
            Self::Triangle(_) => ShapeKind::Triangle,
            Self::Polygon(_) => ShapeKind::Polygon,
            Self::Rectangle(_) => ShapeKind::Rectangle,
            Self::Disk(_) => ShapeKind::Disk,
            Self::Sphere(_) => ShapeKind::Sphere,
        }
    }
}
