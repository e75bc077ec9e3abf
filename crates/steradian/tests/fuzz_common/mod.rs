//! Drivers shared by the libFuzzer targets (`fuzz/`) and the proptest fallback
//! (`tests/fuzz_props.rs`): each takes a [`Tape`] of hostile numbers and choices, calls
//! the core's public entry points with them and panics on a finding — a non-finite
//! float returned without an error, or a value outside its documented range. A panic
//! inside the core is a finding too. Every loop is bounded by the tape or a constant.
#![allow(dead_code, clippy::too_many_lines)]

use glam::DVec2;
use std::f64::consts::{PI, TAU};
use steradian::DVec3;
use steradian::estimate::estimators::{EstimatorKind, build_quadrature, build_sample_estimator};
use steradian::geometry::{Disk, Polygon, Receiver, Rectangle, Shape, Sphere, Triangle, unit};
use steradian::progressive::Work;
use steradian::radiometry::{self, Emitter, Sky, SkyModel};
use steradian::sampling::area::{self, PolygonAreaSampler, SphereCapSampler};
use steradian::sampling::points::PointSet;
use steradian::sampling::polygon::{ProjectedPolygon, SolidAnglePolygon};
use steradian::sampling::spherical_rectangle::SphericalRectangle;
use steradian::sampling::spherical_triangle::SphericalTriangle;
use steradian::sampling::warps::{self, Cone};
use steradian::sampling::{DirectionSample, Frame};
use steradian::scene::Scene;
use steradian::{patch, plane_angle, solid_angle};

/// Values that break naive floating-point code.
pub const SPECIALS: [f64; 32] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    2.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1e-310,
    1e-300,
    -1e-300,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN,
    1e-160,
    1e160,
    1e-77,
    1e77,
    1e-8,
    1e8,
    f64::EPSILON,
    1.0 - f64::EPSILON / 2.0,
    1.0 + f64::EPSILON,
    PI,
    std::f64::consts::FRAC_PI_2,
    TAU,
];

/// One hostile f64 from a selector byte and 64 raw bits: a special value, the raw bits
/// themselves, a moderate value in [−4, 4] or one of those scaled by 10^±k.
#[must_use]
pub fn hostile(sel: u8, bits: u64) -> f64 {
    let moderate = (bits >> 11) as f64 / (1u64 << 53) as f64 * 8.0 - 4.0;
    match sel % 8 {
        0 | 1 => SPECIALS[(bits % SPECIALS.len() as u64) as usize],
        2 => f64::from_bits(bits),
        3 => moderate * 10f64.powi(i32::from(sel / 8) * 10 - 160),
        _ => moderate,
    }
}

/// Numbers and small choices read in order; past its end a tape yields 0.5 and 0.
#[derive(Debug, Clone)]
pub struct Tape {
    vals: Vec<f64>,
    picks: Vec<u8>,
    vi: usize,
    pi: usize,
}

impl Tape {
    /// A tape from numbers and choice bytes.
    #[must_use]
    pub fn new(vals: Vec<f64>, picks: Vec<u8>) -> Self {
        Self {
            vals,
            picks,
            vi: 0,
            pi: 0,
        }
    }

    /// A tape decoded from raw fuzzer bytes: the first half holds 9-byte numbers
    /// ([`hostile`]), the rest choice bytes.
    #[must_use]
    pub fn from_bytes(data: &[u8]) -> Self {
        let half = data.len() / 2;
        let vals = data[..half]
            .chunks_exact(9)
            .map(|c| {
                let mut b = [0u8; 8];
                b.copy_from_slice(&c[1..9]);
                hostile(c[0], u64::from_le_bytes(b))
            })
            .collect();
        Self::new(vals, data[half..].to_vec())
    }

    /// True once both parts are used up.
    #[must_use]
    pub fn done(&self) -> bool {
        self.vi >= self.vals.len() && self.pi >= self.picks.len()
    }

    /// The next number.
    pub fn f(&mut self) -> f64 {
        let x = self.vals.get(self.vi).copied().unwrap_or(0.5);
        self.vi += 1;
        x
    }

    /// The next choice in 0..n (n ≥ 1).
    pub fn pick(&mut self, n: usize) -> usize {
        let x = self.picks.get(self.pi).copied().unwrap_or(0);
        self.pi += 1;
        usize::from(x) % n.max(1)
    }

    /// The next vector.
    pub fn v3(&mut self) -> DVec3 {
        DVec3::new(self.f(), self.f(), self.f())
    }

    /// A sample coordinate in [0, 1): the fractional part of the next number, or one of
    /// the ends 0 and 1 − 2⁻⁵³.
    pub fn u01(&mut self) -> f64 {
        let x = self.f();
        match self.pick(4) {
            0 => 0.0,
            1 => 1.0 - f64::EPSILON / 2.0,
            _ if x.is_finite() => x.abs().fract().min(1.0 - f64::EPSILON / 2.0),
            _ => 0.25,
        }
    }

    /// A 2-D sample point in [0, 1)².
    pub fn u2(&mut self) -> [f64; 2] {
        [self.u01(), self.u01()]
    }
}

/// Panics unless `x` is finite.
pub fn fin(what: &str, x: f64) -> f64 {
    assert!(
        x.is_finite(),
        "{what}: non-finite value {x} returned without an error"
    );
    x
}

/// Panics unless every component of `v` is finite.
pub fn fin_v(what: &str, v: DVec3) -> DVec3 {
    assert!(v.is_finite(), "{what}: non-finite vector {v} returned");
    v
}

/// `Some(x)` for `Ok(x)` after checking that it is finite, `None` for an error.
pub fn ok(what: &str, r: steradian::Result<f64>) -> Option<f64> {
    r.ok().map(|x| fin(what, x))
}

/// Panics unless `x` is in [lo, hi] (with a relative slack of 1e-12).
pub fn within(what: &str, x: f64, lo: f64, hi: f64) {
    let slack = 1e-12 * lo.abs().max(hi.abs());
    assert!(
        x >= lo - slack && x <= hi + slack,
        "{what}: {x} outside [{lo}, {hi}]"
    );
}

/// Panics unless `d` is a unit vector.
pub fn unit_dir(what: &str, d: DVec3) {
    fin_v(what, d);
    assert!(
        (d.length() - 1.0).abs() < 1e-9,
        "{what}: direction {d} is not unit (length {})",
        d.length()
    );
}

/// Vertices of a triangle: free, scaled, collinear, nearly collinear or with a repeat.
pub fn triangle_vertices(t: &mut Tape) -> [DVec3; 3] {
    let (a, b) = (t.v3(), t.v3());
    match t.pick(6) {
        0 => [a, b, a + t.f() * (b - a)],
        1 => [a, b, a + t.f() * (b - a) + t.f() * t.v3()],
        2 => [a, a, b],
        3 => {
            let s = t.f();
            [a * s, b * s, t.v3() * s]
        }
        4 => {
            let (o, s) = (t.v3(), t.f());
            [o, o + s * DVec3::X, o + s * DVec3::Y]
        }
        _ => [a, b, t.v3()],
    }
}

/// Vertices of a polygon: a regular n-gon (any scale, offset, tilt, order), perturbed,
/// with repeats, a pentagram, a concave or non-planar quad, or free points.
pub fn polygon_vertices(t: &mut Tape) -> Vec<DVec3> {
    let n = 3 + t.pick(6);
    let (c, s, tilt) = (t.v3(), t.f(), t.f());
    let (st, ct) = tilt.sin_cos();
    let ngon = |step: f64, k: usize| -> DVec3 {
        let a = step * k as f64;
        c + s * DVec3::new(a.cos(), a.sin() * ct, a.sin() * st)
    };
    let mut v: Vec<DVec3> = match t.pick(7) {
        0 => (0..n).map(|k| t.v3() + 0.0 * k as f64).collect(),
        1 => (0..5).map(|k| ngon(4.0 * PI / 5.0, k)).collect(),
        2 => vec![
            c,
            c + s * DVec3::X * 2.0,
            c + s * DVec3::new(1.0, 0.5, 0.0),
            c + s * DVec3::new(2.0, 2.0, 0.0),
            c + s * DVec3::Y * 2.0,
        ],
        3 => vec![
            c,
            c + s * DVec3::X,
            c + s * DVec3::new(1.0, 1.0, t.f()),
            c + s * DVec3::Y,
        ],
        _ => (0..n).map(|k| ngon(TAU / n as f64, k)).collect(),
    };
    match t.pick(4) {
        0 => {
            let i = t.pick(v.len());
            let d = t.v3() * t.f();
            v[i] += d;
        }
        1 => {
            let i = t.pick(v.len());
            let w = v[i];
            v.insert(i, w);
        }
        2 => v.reverse(),
        _ => {}
    }
    v
}

/// A rectangle's corner and edges: perpendicular at any scale, nearly so, or zero.
pub fn rectangle_parts(t: &mut Tape) -> (DVec3, [DVec3; 2]) {
    let corner = t.v3();
    let e1 = t.v3();
    let e2 = match t.pick(4) {
        0 => t.v3(),
        1 => DVec3::ZERO,
        _ => e1.any_orthogonal_vector() * t.f(),
    };
    (corner, [e1, e2])
}

/// A valid shape built from the tape, or `None` when the constructor refused it.
/// Checks the accessors of every accepted shape.
pub fn shape(t: &mut Tape) -> Option<Shape> {
    let s = match t.pick(5) {
        0 => Shape::Triangle(Triangle::new(triangle_vertices(t)).ok()?),
        1 => Shape::Polygon(Polygon::new(polygon_vertices(t)).ok()?),
        2 => {
            let (c, e) = rectangle_parts(t);
            Shape::Rectangle(Rectangle::new(c, e).ok()?)
        }
        3 => Shape::Disk(Disk::new(t.v3(), t.v3(), t.f()).ok()?),
        _ => Shape::Sphere(Sphere::new(t.v3(), t.f()).ok()?),
    };
    let a = s.area();
    assert!(a.is_finite(), "shape area {a} of {s:?}");
    assert!(a > 0.0, "{}: accepted with area {a}", s.name());
    if let Some(n) = s.normal() {
        unit_dir("shape normal", n);
    }
    if let Some(v) = s.polygon_vertices() {
        for x in v {
            fin_v("shape vertex", x);
        }
    }
    Some(s)
}

/// Points of interest near a shape: free, a vertex, a point in its plane (inside or
/// out), just off it, the centre of a disk or sphere, or on a sphere's surface.
pub fn point_near(t: &mut Tape, s: &Shape) -> DVec3 {
    let verts = match s {
        Shape::Disk(d) => vec![
            d.center(),
            d.center() + d.radius() * d.normal().any_orthonormal_vector(),
        ],
        Shape::Sphere(sp) => vec![
            sp.center(),
            sp.center() + sp.radius() * DVec3::Z,
            sp.center() + sp.radius() * DVec3::X,
        ],
        _ => s.polygon_vertices().unwrap_or_default(),
    };
    let normal = s.normal().unwrap_or(DVec3::Z);
    let k = verts.len().max(1);
    let vert = |i: usize| verts.get(i % k).copied().unwrap_or(DVec3::ZERO);
    match t.pick(6) {
        0 => t.v3(),
        1 => vert(t.pick(k)),
        2 => {
            let (i, j) = (t.pick(k), t.pick(k));
            let w = t.f();
            vert(i) + w * (vert(j) - vert(i))
        }
        3 => {
            let (i, j) = (t.pick(k), t.pick(k));
            let w = t.f();
            vert(i) + w * (vert(j) - vert(i)) + t.f() * normal
        }
        4 => vert(0) + t.f() * normal + t.v3() * t.f(),
        _ => vert(0) + t.v3(),
    }
}

/// A receiver near a shape, or `None` when refused.
pub fn receiver_near(t: &mut Tape, s: &Shape) -> Option<Receiver> {
    let p = point_near(t, s);
    let n = match t.pick(3) {
        0 => s.normal().unwrap_or(DVec3::Z),
        1 => s.normal().unwrap_or(DVec3::Z).any_orthonormal_vector(),
        _ => t.v3(),
    };
    Receiver::new(p, n).ok()
}

/// Every solid-angle and radiometry function on one shape and point/receiver.
pub fn check_shape_functions(t: &mut Tape, s: &Shape) {
    let p = point_near(t, s);
    if let Some(w) = ok("solid_angle::of_shape", solid_angle::of_shape(p, s)) {
        within(&format!("solid_angle::of_shape({p:?}, {s:?})"), w, 0.0, TAU);
    }
    let signed = match s {
        Shape::Triangle(x) => Some(solid_angle::triangle_signed(p, x)),
        Shape::Polygon(x) => Some(solid_angle::polygon_signed(p, x)),
        Shape::Rectangle(x) => Some(solid_angle::rectangle_signed(p, x)),
        Shape::Disk(x) => Some(solid_angle::disk_signed(p, x)),
        Shape::Sphere(_) => None,
    };
    if let Some(w) = signed.and_then(|r| ok("signed solid angle", r)) {
        within("signed solid angle", w, -TAU, TAU);
    }
    let Some(r) = receiver_near(t, s) else {
        return;
    };
    let l = t.f();
    let two_sided = t.pick(2) == 0;
    let e = match s {
        Shape::Disk(d) => radiometry::disk_irradiance(&r, d, l, two_sided),
        Shape::Sphere(sp) => radiometry::sphere_irradiance(&r, sp, l),
        _ => radiometry::polygon_irradiance(
            &r,
            &s.polygon_vertices().unwrap_or_default(),
            l,
            two_sided,
        ),
    };
    if let Some(e) = ok("irradiance", e) {
        within("irradiance", e, 0.0, PI * l);
    }
    if let Some(v) = s.polygon_vertices() {
        for x in radiometry::clip_to_horizon(&r, &v) {
            fin_v("clip_to_horizon", x);
        }
        // Sutherland–Hodgman's bound 2n (the documented n + 1 for a convex polygon can
        // be exceeded when rounding makes near-horizon heights alternate in sign).
        assert!(
            radiometry::clip_to_horizon(&r, &v).len() <= 2 * v.len(),
            "clip_to_horizon: too many vertices"
        );
    }
    if let Ok(em) = Emitter::new(s.clone(), l, two_sided)
        && let Some(e) = ok(
            "emitter_irradiance",
            radiometry::emitter_irradiance(&r, &em),
        )
    {
        within("emitter_irradiance", e, 0.0, PI * l);
    }
}

/// The `geometry` target: shapes, solid angles, irradiance, skies, patches, plane angles.
pub fn geometry(t: &mut Tape) {
    for _ in 0..8 {
        if t.done() {
            break;
        }
        match t.pick(6) {
            0 | 1 => {
                let _ = unit("v", t.v3()).map(|u| unit_dir("unit", u));
                if let Some(s) = shape(t) {
                    for _ in 0..3 {
                        check_shape_functions(t, &s);
                    }
                }
            }
            2 => {
                let (a, b, c, d) = (t.f(), t.f(), t.f(), t.f());
                if let Ok(p) = patch::spherical_patch(a, b, c, d) {
                    for x in [p.exact, p.approx, p.rel_error, p.h, p.w] {
                        fin("spherical_patch", x);
                    }
                    within("spherical_patch.exact", p.exact, 0.0, 4.0 * PI);
                }
                let (a, b, c) = (t.f(), t.f(), t.f());
                ok("small_patch_approx", patch::small_patch_approx(a, b, c));
                ok("footprint_area", patch::footprint_area(a, b, c));
                if let Some(s) = ok("area_on_sphere", solid_angle::area_on_sphere(a, b)) {
                    assert!(s >= 0.0, "area_on_sphere {s} < 0");
                }
                if let Some(w) = ok(
                    "from_area_on_sphere",
                    solid_angle::from_area_on_sphere(a, b),
                ) {
                    within("from_area_on_sphere", w, 0.0, 2.0 * TAU);
                }
                if a.is_finite() {
                    fin("fraction_of_sphere", solid_angle::fraction_of_sphere(a));
                }
                for p in [patch::square_patch(a, b, c), patch::disk_patch(a, b, c)]
                    .into_iter()
                    .flatten()
                {
                    fin("patch.exact", p.exact);
                    fin("patch.approx", p.approx);
                    fin("patch.rel_error", p.rel_error);
                    within("patch.exact", p.exact, 0.0, TAU);
                }
            }
            3 => {
                ok("plane_angle::arc", plane_angle::arc(t.f(), t.f()));
                let p = DVec2::new(t.f(), t.f());
                let n = 2 + t.pick(7);
                let mut pts: Vec<DVec2> = (0..n).map(|_| DVec2::new(t.f(), t.f())).collect();
                if t.pick(2) == 0 {
                    pts.push(pts[0]);
                }
                let _ = plane_angle::segment_angle(p, pts[0], pts[1]);
                if let Ok(s) = plane_angle::polyline(p, &pts) {
                    within("polyline.covered", fin("covered", s.covered), 0.0, TAU);
                    fin("winding", s.winding);
                    let total: f64 = s.arcs.iter().map(|a| fin("arc", a.1)).sum();
                    assert!(
                        (total - s.covered).abs() <= 1e-9,
                        "arcs add to {total}, covered {}",
                        s.covered
                    );
                }
            }
            4 => {
                let model = match t.pick(3) {
                    0 => SkyModel::Uniform,
                    1 => SkyModel::CosTheta,
                    _ => SkyModel::Cap { half_angle: t.f() },
                };
                if let Ok(sky) = Sky::new(model, t.f()) {
                    fin("sky_irradiance", radiometry::sky_irradiance(&sky));
                    fin("sky_radiance", radiometry::sky_radiance(&sky, t.f()));
                }
            }
            _ => {
                let _ = Receiver::new(t.v3(), t.v3());
                let _ = Frame::from_normal(t.v3()).map(|f| unit_dir("frame.n", f.n));
            }
        }
    }
}

fn check_dir_sample(what: &str, s: DirectionSample) {
    assert!(
        !s.pdf.is_nan() && s.pdf >= 0.0,
        "{what}: pdf {} is NaN or negative",
        s.pdf
    );
    if s.pdf > 0.0 {
        unit_dir(what, s.dir);
    }
}

fn check_pdf(what: &str, pdf: f64) {
    assert!(
        !pdf.is_nan() && pdf >= 0.0,
        "{what}: pdf {pdf} is NaN or negative"
    );
}

fn check_inverse(what: &str, u: Option<[f64; 2]>) {
    if let Some(u) = u {
        for x in u {
            assert!(
                x.is_finite() && (-1e-9..=1.0 + 1e-9).contains(&x),
                "{what}: inverse {x} outside [0, 1]"
            );
        }
    }
}

fn check_area_sample(what: &str, s: &area::AreaSample, p: DVec3) {
    fin_v(what, s.point);
    unit_dir(what, s.normal);
    fin(what, s.pdf);
    assert!(s.pdf > 0.0, "{what}: area pdf {} not positive", s.pdf);
    // The conversions are infallible and take a finite receiver point (their domain);
    // a NaN point gives a NaN by IEEE propagation, not a finding.
    if p.is_finite() {
        check_pdf(what, s.solid_angle_pdf(p));
        let g = s.geometry_term(p, DVec3::Z);
        // G ≤ 1/R²: for R below ~1e-154 the true value exceeds f64::MAX and +∞ is its
        // correct rounding (the estimator driver checks the weights themselves).
        let touching = (s.point - p).abs().max_element() < 1e-150;
        if !(touching && g == f64::INFINITY) {
            fin(what, g);
        }
    }
}

/// The `sampling` target, part 1: warps and shape samplers.
pub fn samplers(t: &mut Tape) {
    let u = t.u2();
    // Local warps.
    let d = warps::sample_concentric_disk(u);
    assert!(
        d.is_finite() && d.length() <= 1.0 + 1e-12,
        "concentric disk {d}"
    );
    check_inverse("invert_concentric_disk", warps::invert_concentric_disk(d));
    check_inverse(
        "invert_concentric_disk(free)",
        warps::invert_concentric_disk(DVec2::new(t.f(), t.f())),
    );
    // Direction inverses and pdfs take unit directions (their documented domain);
    // area inverses take any point.
    let free = unit("free", t.v3()).unwrap_or(DVec3::Z);
    let free_pt = t.v3();
    for (name, s, pdf, inv) in [
        (
            "uniform_sphere",
            warps::sample_uniform_sphere(u),
            warps::uniform_sphere_pdf(),
            warps::invert_uniform_sphere(free),
        ),
        (
            "uniform_hemisphere",
            warps::sample_uniform_hemisphere(u),
            warps::uniform_hemisphere_pdf(free),
            warps::invert_uniform_hemisphere(free),
        ),
        (
            "cosine_hemisphere",
            warps::sample_cosine_hemisphere(u),
            warps::cosine_hemisphere_pdf(free),
            warps::invert_cosine_hemisphere(free),
        ),
        (
            "cosine_hemisphere_polar",
            warps::sample_cosine_hemisphere_polar(u),
            warps::cosine_hemisphere_pdf(free),
            warps::invert_cosine_hemisphere_polar(free),
        ),
        (
            "theta_phi",
            warps::sample_theta_phi(u),
            warps::theta_phi_pdf(free),
            warps::invert_theta_phi(free),
        ),
        (
            "theta_phi_naive",
            warps::sample_theta_phi_naive(u),
            warps::naive_theta_phi_pdf(),
            None,
        ),
    ] {
        check_dir_sample(name, s);
        check_pdf(name, pdf);
        check_inverse(name, inv);
    }
    check_inverse(
        "invert_uniform_hemisphere",
        warps::invert_uniform_hemisphere(warps::sample_uniform_hemisphere(u).dir),
    );
    fin(
        "naive limit",
        warps::naive_theta_phi_limit_uniform_sky(t.f().abs().min(1e300)),
    );
    let cone = if t.pick(2) == 0 {
        Cone::new(t.f())
    } else {
        Cone::from_sphere(t.f(), t.f())
    };
    if let Ok(c) = cone {
        fin("cone.one_minus_cos", c.one_minus_cos());
        within(
            "cone.solid_angle",
            fin("cone", c.solid_angle()),
            0.0,
            4.0 * PI,
        );
        let s = c.sample(u);
        check_dir_sample("cone.sample", s);
        check_pdf("cone.pdf", c.pdf(s.dir));
        check_pdf("cone.pdf(free)", c.pdf(free));
        check_inverse("cone.invert", c.invert(s.dir));
        check_inverse("cone.invert(free)", c.invert(free));
    }

    // Shape samplers.
    let Some(s) = shape(t) else {
        return;
    };
    let p = point_near(t, &s);
    let n = t.v3();
    match &s {
        Shape::Triangle(tri) => {
            let a = area::sample_triangle(u, tri);
            check_area_sample("sample_triangle", &a, p);
            fin("triangle_pdf", area::triangle_pdf(tri));
            check_inverse("invert_triangle", area::invert_triangle(a.point, tri));
            check_inverse("invert_triangle(free)", area::invert_triangle(free_pt, tri));
            if let Ok(st) = SphericalTriangle::new(p, tri) {
                within("spherical triangle Ω", fin("Ω", st.solid_angle()), 0.0, TAU);
                fin("girard", st.girard_solid_angle());
                for x in st.vertices() {
                    fin_v("spherical triangle vertex", x);
                }
                for smp in [st.sample(u), st.sample_arvo(u)] {
                    check_dir_sample("spherical_triangle.sample", smp);
                    check_pdf("spherical_triangle.pdf", st.pdf(smp.dir));
                    check_inverse("spherical_triangle.invert", st.invert(smp.dir));
                }
                let _ = st.contains(free);
                check_pdf("spherical_triangle.pdf(free)", st.pdf(free));
                check_inverse("spherical_triangle.invert(free)", st.invert(free));
            }
        }
        Shape::Polygon(poly) => {
            let sampler = PolygonAreaSampler::new(poly);
            fin("polygon area", sampler.area());
            let a = sampler.sample(u);
            check_area_sample("polygon_area.sample", &a, p);
            fin("polygon_area.pdf", sampler.pdf());
            check_inverse("polygon_area.invert", sampler.invert(a.point));
            check_inverse("polygon_area.invert(free)", sampler.invert(free_pt));
            if let Ok(sp) = SolidAnglePolygon::new(p, poly) {
                within("polygon Ω", fin("Ω", sp.solid_angle()), 0.0, TAU);
                for smp in [sp.sample(u), sp.sample_arvo(u)] {
                    check_dir_sample("solid_angle_polygon.sample", smp);
                    check_pdf("solid_angle_polygon.pdf", sp.pdf(smp.dir));
                    check_inverse("solid_angle_polygon.invert", sp.invert(smp.dir));
                }
                check_pdf("solid_angle_polygon.pdf(free)", sp.pdf(free));
                check_inverse("solid_angle_polygon.invert(free)", sp.invert(free));
            }
            if let Ok(pp) = ProjectedPolygon::new(p, n, poly) {
                within(
                    "projected Ω",
                    fin("E⊥", pp.projected_solid_angle()),
                    0.0,
                    PI,
                );
                let smp = pp.sample(u);
                check_dir_sample("projected_polygon.sample", smp);
                check_pdf("projected_polygon.pdf", pp.pdf(smp.dir));
                check_inverse("projected_polygon.invert", pp.invert(smp.dir));
                check_pdf("projected_polygon.pdf(free)", pp.pdf(free));
                check_inverse("projected_polygon.invert(free)", pp.invert(free));
            }
        }
        Shape::Rectangle(rect) => {
            let a = area::sample_rectangle(u, rect);
            check_area_sample("sample_rectangle", &a, p);
            fin("rectangle_pdf", area::rectangle_pdf(rect));
            check_inverse("invert_rectangle", area::invert_rectangle(a.point, rect));
            check_inverse(
                "invert_rectangle(free)",
                area::invert_rectangle(free_pt, rect),
            );
            if let Ok(sr) = SphericalRectangle::new(p, rect) {
                within(
                    "spherical rectangle Ω",
                    fin("Ω", sr.solid_angle()),
                    0.0,
                    TAU,
                );
                fin_v("sample_point", sr.sample_point(u));
                let smp = sr.sample(u);
                check_dir_sample("spherical_rectangle.sample", smp);
                check_pdf("spherical_rectangle.pdf", sr.pdf(smp.dir));
                check_inverse("spherical_rectangle.invert", sr.invert(smp.dir));
                let _ = sr.contains(free);
                check_pdf("spherical_rectangle.pdf(free)", sr.pdf(free));
                check_inverse("spherical_rectangle.invert(free)", sr.invert(free));
            }
        }
        Shape::Disk(disk) => {
            let a = area::sample_disk(u, disk);
            check_area_sample("sample_disk", &a, p);
            fin("disk_pdf", area::disk_pdf(disk));
            check_inverse("invert_disk", area::invert_disk(a.point, disk));
            check_inverse("invert_disk(free)", area::invert_disk(free_pt, disk));
        }
        Shape::Sphere(sph) => {
            let a = area::sample_sphere(u, sph);
            check_area_sample("sample_sphere", &a, p);
            fin("sphere_pdf", area::sphere_pdf(sph));
            check_inverse("invert_sphere", area::invert_sphere(a.point, sph));
            check_inverse("invert_sphere(free)", area::invert_sphere(free_pt, sph));
            if let Ok(cap) = SphereCapSampler::new(p, sph) {
                fin("cap area", cap.area());
                let a = cap.sample(u);
                check_area_sample("sphere_cap.sample", &a, p);
                check_pdf("sphere_cap.pdf", cap.pdf(a.point));
                check_inverse("sphere_cap.invert", cap.invert(a.point));
                check_pdf("sphere_cap.pdf(free_pt)", cap.pdf(free_pt));
                check_inverse("sphere_cap.invert(free_pt)", cap.invert(free_pt));
            }
        }
    }
}

/// A small scene from the tape: a receiver near the first emitter, up to three
/// emitters and an optional sky; `None` when refused.
pub fn small_scene(t: &mut Tape) -> Option<Scene> {
    let first = shape(t)?;
    let receiver = receiver_near(t, &first)?;
    let mut emitters = vec![Emitter::new(first, t.f().abs(), t.pick(2) == 0).ok()?];
    for _ in 0..t.pick(3) {
        if let Some(s) = shape(t) {
            emitters.push(Emitter::new(s, t.f().abs(), t.pick(2) == 0).ok()?);
        }
    }
    let sky = match t.pick(4) {
        0 => Sky::new(SkyModel::Uniform, t.f()).ok(),
        1 => Sky::new(SkyModel::Cap { half_angle: t.f() }, t.f()).ok(),
        _ => None,
    };
    Scene::new(receiver, sky, emitters).ok()
}

/// The `sampling` target, part 2: every estimator's samples on a small scene, and a few
/// quadrature rules and point sets.
pub fn estimators(t: &mut Tape) {
    let Some(scene) = small_scene(t) else {
        return;
    };
    let exact = scene.evaluate().ok().map(|e| fin("evaluate", e.irradiance));
    for kind in EstimatorKind::ALL {
        if kind.is_quadrature() {
            if t.pick(4) == 0
                && let Ok(Work::Deterministic(rule)) = build_quadrature(kind, &scene)
            {
                let (v, nodes) = rule(1 + t.pick(64) as u64);
                fin("quadrature", v);
                assert!(nodes > 0, "quadrature with no nodes");
            }
            continue;
        }
        let Ok(est) = build_sample_estimator(kind, &scene) else {
            continue;
        };
        let dims = est.dims();
        assert!(dims <= 64, "{}: {dims} dims", kind.name());
        for _ in 0..4 {
            let u: Vec<[f64; 2]> = (0..dims).map(|_| t.u2()).collect();
            if let Some(x) = est.sample(&u) {
                let x = fin(kind.name(), x);
                assert!(x >= 0.0, "{}: negative sample {x}", kind.name());
            }
        }
    }
    let _ = exact;
    let set = [PointSet::Random, PointSet::Jittered, PointSet::Sobol][t.pick(3)];
    let n = 1 + t.pick(255) as u64;
    if let Ok(g) = set.generator(t.pick(256) as u64, t.pick(8) as u64, t.pick(64) as u32, n) {
        for i in 0..n.min(8) {
            let q = g.point(i);
            for x in q {
                assert!(
                    (0.0..1.0).contains(&x),
                    "{}: point {x} outside [0, 1)",
                    set.name()
                );
            }
        }
    }
}

/// The `sampling` target.
pub fn sampling(t: &mut Tape) {
    if t.pick(2) == 0 {
        samplers(t);
    } else {
        estimators(t);
    }
}

/// The `scene_parser` target: any text through `Scene::from_toml_str`; an accepted scene
/// is evaluated, written back and re-read, and sampled by every estimator a few times.
pub fn scene_text(text: &str, picks: &[u8]) {
    let Ok(scene) = Scene::from_toml_str(text) else {
        return;
    };
    if let Ok(ev) = scene.evaluate() {
        fin("evaluate.irradiance", ev.irradiance);
        for e in &ev.emitters {
            within("evaluate.solid_angle", fin("Ω", e.solid_angle), 0.0, TAU);
            fin("evaluate.emitter.irradiance", e.irradiance);
        }
    }
    let again = Scene::from_toml_str(&scene.to_toml_string());
    assert!(
        again.as_ref() == Ok(&scene),
        "round trip changed the scene: {again:?}"
    );
    if scene.emitters().len() > 8 {
        return;
    }
    let mut t = Tape::new(
        picks.iter().map(|b| f64::from(*b) / 256.0).collect(),
        picks.to_vec(),
    );
    for kind in EstimatorKind::ALL {
        if kind.is_quadrature() {
            continue;
        }
        let Ok(est) = build_sample_estimator(kind, &scene) else {
            continue;
        };
        for _ in 0..2 {
            let u: Vec<[f64; 2]> = (0..est.dims()).map(|_| t.u2()).collect();
            if let Some(x) = est.sample(&u) {
                let x = fin(kind.name(), x);
                assert!(x >= 0.0, "{}: negative sample {x}", kind.name());
            }
        }
    }
}
