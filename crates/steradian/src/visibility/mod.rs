//! Exact visibility from the receiver point: the part of each shape that is the nearest
//! surface along the directions from P, on the unit sphere of directions.
//!
//! Model: every shape is opaque from both sides; along a direction only the
//! nearest surface counts; parts below the receiver's horizon count for nothing.
//!
//! Method, per (scene, receiver):
//! 1. A [`BoundingCone`] (axis, half-angle) of every shape from P. Shapes whose cones do
//!    not overlap are never compared; a shape whose cone overlaps no other is left to the
//!    single-shape closed forms of [`crate::radiometry`] and [`crate::solid_angle`]
//!    (bit-identical to a scene without the others).
//! 2. Polygonal shapes (triangles, polygons, rectangles; rectangle vertices formed from
//!    corner and edges with compensated sums, rounded once) are projected from P as
//!    convex spherical polygons. For a pair (A, B), B is nearer than A exactly on the
//!    directions d with m·d > 0, m = c_A n_B − c_B n_A (nᵢ the plane normal pointing away
//!    from P, cᵢ = nᵢ·(xᵢ − P) > 0 its distance), i.e. on one side of the great circle through
//!    P and the line where the two planes meet; when B lies wholly on P's side of A's plane
//!    (or A wholly beyond B's) B is simply in front and no cut is needed.
//! 3. The visible part of A is its projection minus, for every overlapping B, the region
//!    proj(B) ∩ {B nearer}: a convex minus a convex is at most as many convex pieces as the
//!    subtrahend has sides (Sutherland–Hodgman against each of its planes in turn).
//! 4. Each piece is clipped to the horizon and integrated in closed form
//!    (`spherical`): Lambert's formula for E⊥ = ∫ cosθ dω, Van Oosterom–Strackee for Ω,
//!    Arvo's edge formula for ∫ cos²θ dω and a Stokes contour for the part inside a cap.
//!
//! 5. Disks and spheres (`circle`): the cone over a circle (a disk's rim, a sphere's
//!    silhouette). A polygon piece minus a disk or sphere in front of it, and a disk or
//!    sphere minus the polygons in front of it, are integrated by Stokes along the
//!    boundary: great-circle sub-arcs in closed form (their crossings with the rim solve
//!    A + B cos t + D sin t = 0 in closed form), and rim arcs in closed form for E⊥ (a
//!    rational function of cos t and sin t) and by adaptive Gauss–Kronrod for Ω (an
//!    elliptic integral, whose error estimate is [`VisiblePart::solid_angle_error`]).
//!    [`VisiblePart::projected_error`] is 0 unless the closed form was not available on
//!    an arc (P on its cone) and quadrature stood in.
//!
//! 6. Where these pairwise closed forms do not apply (a sphere cutting a polygon's plane,
//!    a disk crossing a polygon's plane with the polygon beyond the cut, two disks or
//!    spheres overlapping, or two of them in front of the same shape overlapping each
//!    other), the general integrator (`arrangement`) takes over for that shape: every
//!    candidate boundary curve (outlines, the curves where two shapes are at the same
//!    depth, the horizon) is cut at its crossings with the others, each sub-arc is
//!    classified by nearest-hit rays cast just beside it, and the integrals are Stokes
//!    line integrals along the sub-arcs that bound the visible part; E⊥ along circle arcs
//!    in closed form as in 5, Ω and the second moment along them by adaptive
//!    Gauss–Kronrod, whose error estimate is reported. The sky behind shapes is
//!    done the same way where its moment of a rim-bounded part has no closed form here
//!    (a cos θ or cap sky behind a disk or sphere, a sphere straddling the horizon).
mod arrangement;
mod bodies;
pub(crate) mod circle;
mod cone;
mod depth;
mod general;
mod sky;
pub(crate) mod spherical;

pub use cone::BoundingCone;

use crate::error::{Error, Result};
use crate::geometry::{Receiver, Shape};
use circle::Circle;
use depth::{Body, Hider};
use glam::DVec3;
use spherical::{Piece, Side};

/// How a shape appears from P after the others have been taken into account.
#[derive(Debug, Clone, PartialEq)]
pub struct VisiblePart {
    /// Whether any other shape hides part of this one (as seen from P, above or below
    /// the horizon). When false the other fields are `None`: the single-shape closed
    /// forms give its values.
    pub hidden: bool,
    /// Solid angle of the directions in which this shape is the nearest surface, sr
    /// (the whole sphere; `None` when not hidden).
    pub solid_angle: Option<f64>,
    /// Projected solid angle E⊥ = ∫ cosθ dω of that visible part above the horizon, sr
    /// (irradiance per unit radiance; `None` when not hidden).
    pub projected: Option<f64>,
    /// Which other shapes (indices into the list given to [`analyse`]) hide some of it.
    pub hidden_by: Vec<usize>,
    /// Estimated absolute error of `projected` from quadrature, sr: 0 when every boundary
    /// arc had its closed form (great circles always; rim arcs unless P lies on the rim's
    /// cone, where quadrature stands in).
    pub projected_error: f64,
    /// Estimated absolute error of `solid_angle` from quadrature, sr: 0 when the visible
    /// part is bounded by great circles alone; where a disk's rim or a sphere's silhouette
    /// bounds it, Ω along the rim is done by adaptive Gauss–Kronrod (to about 1e-15 sr;
    /// for a disk an elliptic integral) and this is the sum of its error estimates.
    pub solid_angle_error: f64,
}

/// The visibility of a list of shapes from one receiver: which overlap, and the visible
/// part of every shape that is hidden in part.
#[derive(Debug, Clone)]
pub struct Analysis {
    receiver: Receiver,
    shapes: Vec<Shape>,
    cones: Vec<BoundingCone>,
    bodies: Vec<Body>,
    /// For each shape hidden only by polygons, its visible pieces (None: nothing hides
    /// it, or a disk or a sphere is involved).
    pieces: Vec<Option<Vec<Piece>>>,
    parts: Vec<VisiblePart>,
}

/// The pieces minus the region ∩ {planes}: each piece Q becomes the pieces
/// Q ∩ {h₁ ≥ 0} ∩ … ∩ {h_{j−1} ≥ 0} ∩ {h_j ≤ 0}. Returns whether anything was removed.
fn subtract(pieces: &mut Vec<Piece>, planes: &[DVec3]) -> bool {
    let mut out = Vec::with_capacity(pieces.len());
    let mut changed = false;
    for q in pieces.drain(..) {
        let mut rest = q;
        let mut removed = true;
        for &m in planes {
            match spherical::side(&rest, m) {
                Side::Inside => {}
                Side::Outside => {
                    out.push(std::mem::take(&mut rest));
                    removed = false;
                    break;
                }
                Side::Straddles => {
                    if let Some(o) = spherical::clip(&rest, -m) {
                        out.push(o);
                    }
                    changed = true;
                    if let Some(i) = spherical::clip(&rest, m) {
                        rest = i;
                    } else {
                        removed = false;
                        break;
                    }
                }
            }
        }
        changed |= removed;
    }
    *pieces = out;
    changed
}

/// The inward edge planes of a piece, and its optional cut.
fn planes_of(verts: &[DVec3], cut: Option<DVec3>) -> Vec<DVec3> {
    let k = verts.len();
    let mut planes: Vec<DVec3> = (0..k)
        .map(|i| verts[i].cross(verts[(i + 1) % k] - verts[i]))
        .collect();
    planes.extend(cut);
    planes
}

fn name(i: usize, names: &[String]) -> &str {
    names.get(i).map_or("shape", String::as_str)
}

fn refuse(i: usize, j: usize, names: &[String], why: &str) -> Error {
    Error::not_applicable(
        name(i, names),
        format!(
            "{why} {} as seen from the receiver; no exact method applies",
            name(j, names)
        ),
    )
}

/// The hiders of shape `i` among `others`: polygonal regions and cones in front of it.
type Hiders = (Vec<(usize, Piece, Option<DVec3>)>, Vec<(usize, Circle)>);

fn hiders_of(i: usize, others: &[usize], bodies: &[Body], names: &[String]) -> Result<Hiders> {
    let (mut polys, mut cones) = (Vec::new(), Vec::new());
    for &j in others {
        match depth::hider(&bodies[i], &bodies[j], j < i) {
            Ok(Hider::Never) => {}
            Ok(Hider::Polygon { verts, cut }) => polys.push((j, verts, cut)),
            Ok(Hider::Cone(c)) => cones.push((j, c)),
            Err(()) => return Err(refuse(i, j, names, "cuts through or is cut by")),
        }
    }
    Ok((polys, cones))
}

/// Visibility of `shapes` (emitters and occluders, in any order) from the receiver.
/// `names` are the labels used in errors (`emitter[0]`, `occluder[2]`).
///
/// # Errors
/// Errors of the single-shape closed forms used for the disks and spheres (a receiver
/// inside a sphere).
pub fn analyse(receiver: &Receiver, shapes: &[Shape], names: &[String]) -> Result<Analysis> {
    let p = receiver.point();
    let cones: Vec<BoundingCone> = shapes
        .iter()
        .map(|s| BoundingCone::of_shape(p, s))
        .collect();
    let k = bodies::rescale(bodies::scale(shapes, p));
    let bodies: Vec<Body> = shapes.iter().map(|s| bodies::body_of(s, p, k)).collect();
    let count = shapes.len();
    let mut a = Analysis {
        receiver: *receiver,
        shapes: shapes.to_vec(),
        cones,
        bodies,
        pieces: vec![None; count],
        parts: Vec::with_capacity(count),
    };
    for i in 0..count {
        let others: Vec<usize> = (0..count)
            .filter(|&j| j != i && a.cones[i].overlaps(&a.cones[j]))
            .filter(|&j| !matches!(a.bodies[j], Body::Flat))
            .collect();
        let mut part = VisiblePart {
            hidden: false,
            solid_angle: None,
            projected: None,
            hidden_by: Vec::new(),
            projected_error: 0.0,
            solid_angle_error: 0.0,
        };
        if !others.is_empty() {
            match a.pairwise_part(i, &others, names, &mut part) {
                Ok(()) => {}
                Err(Error::NotApplicable { .. }) => {
                    a.pieces[i] = None;
                    part = a.general_part(i, &others);
                }
                Err(e) => return Err(e),
            }
        }
        a.parts.push(part);
    }
    Ok(a)
}

impl Analysis {
    /// The visible part of shape `i` by the pairwise closed forms (polygons cut by
    /// polygons, disjoint rims in front of or behind polygons).
    ///
    /// # Errors
    /// [`Error::NotApplicable`] where these do not apply (the caller then uses the
    /// general integrator).
    fn pairwise_part(
        &mut self,
        i: usize,
        others: &[usize],
        names: &[String],
        part: &mut VisiblePart,
    ) -> Result<()> {
        let (polys, cones_in_front) = hiders_of(i, others, &self.bodies, names)?;
        for (x, &(c1, _)) in cones_in_front.iter().enumerate() {
            if let Some(&(c2, _)) = cones_in_front[x + 1..]
                .iter()
                .find(|(c2, _)| self.cones[c1].overlaps(&self.cones[*c2]))
            {
                return Err(refuse(c1, c2, names, "overlaps"));
            }
        }
        match self.bodies[i].clone() {
            Body::Poly { verts, .. } => self.polygon_part(i, verts, &polys, &cones_in_front, part),
            Body::Disk { circle, .. } | Body::Sphere { circle, .. } => {
                if !(circle.radius() > 0.0) {
                    // A sphere touching P: its silhouette is a great circle.
                    return Err(refuse(i, others[0], names, "touches the receiver next to"));
                }
                if let Some(&(j, _)) = cones_in_front.first() {
                    return Err(refuse(i, j, names, "overlaps"));
                }
                self.curved_part(i, &circle, &polys, part)
            }
            Body::Flat => Ok(()),
        }
    }

    /// The visible part of shape `i`.
    ///
    /// # Panics
    /// When `i` is out of range.
    #[must_use]
    pub fn part(&self, i: usize) -> &VisiblePart {
        &self.parts[i]
    }

    /// The visible part of shape `i` as exact convex spherical polygons, for drawing it:
    /// each piece a list of unit directions from P (at least three), counter-clockwise
    /// seen from P looking out, its edges the great-circle arcs between consecutive
    /// directions; the pieces are disjoint and cover the directions in which shape `i`
    /// is the nearest surface (the whole sphere of directions, not clipped to the
    /// horizon). `None` where nothing hides the shape (its own outline is its visible
    /// part) or where a disk or a sphere bounds the visible part (rim arcs, not great
    /// circles).
    ///
    /// # Panics
    /// When `i` is out of range.
    ///
    /// ```
    /// use steradian::geometry::{Receiver, Rectangle, Shape};
    /// use steradian::{visibility, DVec3};
    /// // A 2 × 2 lamp at height 2 with a unit square blocker at height 1 over its
    /// // quarter x, y > 0: what is seen of the lamp is the rest, an L of solid angle
    /// // Ω(lamp) − Ω(blocker's shadow) (the shadow is the lamp's quarter x, y ∈ [0, 1]·2).
    /// let p = Receiver::new(DVec3::ZERO, DVec3::Z).unwrap();
    /// let lamp = Rectangle::new(DVec3::new(-1.0, -1.0, 2.0), [DVec3::X * 2.0, DVec3::Y * 2.0]).unwrap();
    /// let block = Rectangle::new(DVec3::new(0.0, 0.0, 1.0), [DVec3::X * 0.5, DVec3::Y * 0.5]).unwrap();
    /// let shapes = [Shape::Rectangle(lamp), Shape::Rectangle(block)];
    /// let names = ["emitter[0]".to_string(), "occluder[0]".to_string()];
    /// let a = visibility::analyse(&p, &shapes, &names).unwrap();
    /// let pieces = a.visible_pieces(0).unwrap();
    /// // Each piece's solid angle by Van Oosterom–Strackee over a vertex fan.
    /// let tri = |a: DVec3, b: DVec3, c: DVec3| {
    ///     2.0 * a.dot(b.cross(c)).atan2(1.0 + a.dot(b) + b.dot(c) + c.dot(a))
    /// };
    /// let seen: f64 = pieces
    ///     .iter()
    ///     .map(|q| (1..q.len() - 1).map(|k| tri(q[0], q[k], q[k + 1])).sum::<f64>())
    ///     .sum();
    /// // Ω of an axis-aligned rectangle [0, a] × [0, b] at height h from its corner:
    /// // atan(ab / (h √(a² + b² + h²))); the lamp is four such 1 × 1 quarters at h = 2.
    /// let quarter = (1.0_f64 / (2.0 * 6.0_f64.sqrt())).atan();
    /// assert!((seen - 3.0 * quarter).abs() < 1e-14, "{seen}");
    /// assert!(pieces.iter().flatten().all(|d| (d.length() - 1.0).abs() < 1e-15));
    /// ```
    #[must_use]
    pub fn visible_pieces(&self, i: usize) -> Option<Vec<Vec<DVec3>>> {
        let pieces = self.pieces[i].as_ref()?;
        Some(
            pieces
                .iter()
                .map(|q| q.iter().map(|v| v.normalize()).collect())
                .collect(),
        )
    }

    /// The bounding cones of the shapes from P, in the order given to [`analyse`].
    #[must_use]
    pub fn cones(&self) -> &[BoundingCone] {
        &self.cones
    }

    /// A polygon minus the polygonal regions in front of it (pieces), then minus the
    /// disjoint cones in front of it (Stokes on each piece ∩ cone).
    fn polygon_part(
        &mut self,
        i: usize,
        verts: Piece,
        polys: &[(usize, Piece, Option<DVec3>)],
        cones_in_front: &[(usize, Circle)],
        part: &mut VisiblePart,
    ) -> Result<()> {
        let n = self.receiver.normal();
        let mut vis = vec![verts];
        for (j, v, cut) in polys {
            if subtract(&mut vis, &planes_of(v, *cut)) {
                part.hidden_by.push(*j);
            }
            if vis.is_empty() {
                break;
            }
        }
        let mut sa: f64 = vis.iter().map(|q| spherical::solid_angle(q)).sum();
        let mut ep = 0.0;
        let (mut err, mut sa_err) = (0.0, 0.0);
        let mut curved_cut = false;
        for q in &vis {
            let above = spherical::clip(q, n);
            if let Some(qa) = &above {
                ep += spherical::projected(qa, n);
            }
            for &(j, c) in cones_in_front {
                let (scale, _) = bodies::curved_closed(&self.receiver, &self.shapes[j])?;
                let tol = 1e-14 * scale.max(f64::MIN_POSITIVE);
                let whole = circle::piece_in_cone(q, &c, n, tol);
                let hid = match &above {
                    Some(qa) => circle::piece_in_cone(qa, &c, n, tol),
                    None => circle::Integrals::default(),
                };
                if whole.solid_angle > 0.0 || hid.projected > 0.0 {
                    if !part.hidden_by.contains(&j) {
                        part.hidden_by.push(j);
                    }
                    curved_cut = true;
                }
                sa -= whole.solid_angle;
                sa_err += whole.solid_angle_err;
                ep -= hid.projected;
                err += hid.projected_err;
            }
        }
        if !part.hidden_by.is_empty() {
            part.hidden = true;
            part.solid_angle = Some(sa.max(0.0));
            part.projected = Some(ep.max(0.0));
            part.projected_error = err;
            part.solid_angle_error = sa_err;
            if !curved_cut {
                self.pieces[i] = Some(vis);
            }
        }
        Ok(())
    }

    /// A disk or a sphere minus the union of the polygonal regions in front of it.
    fn curved_part(
        &self,
        i: usize,
        circle: &Circle,
        polys: &[(usize, Piece, Option<DVec3>)],
        part: &mut VisiblePart,
    ) -> Result<()> {
        let n = self.receiver.normal();
        // The union of the polygonal regions in front, as disjoint pieces.
        let mut union: Vec<Piece> = Vec::new();
        let mut regions: Vec<Vec<DVec3>> = Vec::new();
        for (j, v, cut) in polys {
            let mut mine: Vec<Piece> = match cut {
                Some(m) => spherical::clip(v, *m).into_iter().collect(),
                None => vec![v.clone()],
            };
            for planes in &regions {
                subtract(&mut mine, planes);
            }
            regions.push(planes_of(v, *cut));
            if !mine.is_empty() {
                part.hidden_by.push(*j);
            }
            union.extend(mine);
        }
        if part.hidden_by.is_empty() {
            return Ok(());
        }
        let (e_whole, sa_whole) = bodies::curved_closed(&self.receiver, &self.shapes[i])?;
        let tol = 1e-14 * e_whole.max(f64::MIN_POSITIVE);
        let (mut ep, mut sa, mut err, mut sa_err) = (e_whole, sa_whole, 0.0, 0.0);
        for q in &union {
            let whole = circle::piece_in_cone(q, circle, n, tol);
            sa -= whole.solid_angle;
            sa_err += whole.solid_angle_err;
            if let Some(qa) = spherical::clip(q, n) {
                let hid = circle::piece_in_cone(&qa, circle, n, tol);
                ep -= hid.projected;
                err += hid.projected_err;
            }
        }
        part.hidden = true;
        part.solid_angle = Some(sa.max(0.0));
        part.projected = Some(ep.max(0.0));
        part.projected_error = err;
        part.solid_angle_error = sa_err;
        Ok(())
    }
}
