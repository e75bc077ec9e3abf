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
//! Integers are accepted wherever a number is expected. Every error is an [`Error`]
//! whose one-line message starts with the path of the field at fault
//! (`emitter[2].radius: must be > 0 (got -1)`); text that is not TOML at all is an
//! [`Error::Syntax`] with `line L, column C`.

use crate::error::{Error, Result, finite, finite_result, finite_vec};
use crate::geometry::{Disk, Polygon, Receiver, Rectangle, Shape, Sphere, Triangle};
use crate::math::scale_of;
use crate::radiometry::{self, Emitter, Sky, SkyModel};
use crate::solid_angle;
use glam::DVec3;
use std::fmt::Write as _;
use std::path::Path;
use toml::de::{DeTable as Table, DeValue as Value};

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
}

/// The result of one emitter in [`Evaluation`].
#[derive(Debug, Clone, PartialEq)]
pub struct EmitterResult {
    /// Index of the emitter in the file (0-based).
    pub index: usize,
    /// Shape name (`triangle`, `polygon`, `rectangle`, `disk`, `sphere`).
    pub shape: &'static str,
    /// Unsigned solid angle Ω of the emitter seen from the receiver point, sr.
    pub solid_angle: f64,
    /// Irradiance E at the receiver from this emitter, W m⁻².
    pub irradiance: f64,
    /// The methods used, `solid-angle method, irradiance method`.
    pub method: String,
}

/// The result of the sky in [`Evaluation`].
#[derive(Debug, Clone, PartialEq)]
pub struct SkyResult {
    /// Irradiance E at the receiver from the sky, W m⁻².
    pub irradiance: f64,
    /// The closed form used.
    pub method: String,
}

/// The evaluation of a scene at its receiver.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// One entry per emitter, in file order.
    pub emitters: Vec<EmitterResult>,
    /// The sky, if the scene has one.
    pub sky: Option<SkyResult>,
    /// Total irradiance E = Σ emitters + sky, W m⁻².
    pub irradiance: f64,
}

const SHAPES: &str = "triangle, polygon, rectangle, disk or sphere";
const COMMON_EMITTER_FIELDS: [&str; 3] = ["shape", "radiance", "two_sided"];
const ALL_SHAPE_FIELDS: [&str; 5] = ["vertices", "corner", "edges", "center", "normal"];

fn shape_fields(shape: &str) -> Option<&'static [&'static str]> {
    Some(match shape {
        "triangle" | "polygon" => &["vertices"],
        "rectangle" => &["corner", "edges"],
        "disk" => &["center", "normal", "radius"],
        "sphere" => &["center", "radius"],
        _ => return None,
    })
}

fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

fn type_name(v: &Value<'_>) -> &'static str {
    v.type_str()
}

/// The value of `key` in `table`, without its span.
fn get<'a, 'i>(table: &'a Table<'i>, key: &str) -> Option<&'a Value<'i>> {
    table.get(key).map(toml::Spanned::get_ref)
}

/// Errors on the first key of `table` (in file order) that is not in `allowed`.
fn check_keys(table: &Table<'_>, prefix: &str, allowed: &[&str], hint: Option<&str>) -> Result<()> {
    for key in table.keys() {
        let key: &str = key.get_ref();
        if !allowed.contains(&key) {
            let reason = match hint {
                Some(shape) if ALL_SHAPE_FIELDS.contains(&key) || key == "radius" => {
                    format!("unknown field for shape \"{shape}\"")
                }
                _ => "unknown field".to_string(),
            };
            return Err(Error::invalid(join(prefix, key), reason));
        }
    }
    Ok(())
}

fn number(path: &str, v: &Value<'_>) -> Result<f64> {
    let bad = || Error::invalid(path, format!("expected a number (got {})", type_name(v)));
    match v {
        // The parser hands over a `FromStr`-compatible text (underscores removed,
        // `nan` / `inf` spelled as Rust reads them).
        Value::Float(x) => x.as_str().parse::<f64>().map_err(|_| bad()),
        // Decimal integers read straight as f64 (correctly rounded, any size).
        Value::Integer(i) if i.radix() == 10 => i.as_str().parse::<f64>().map_err(|_| bad()),
        Value::Integer(i) => i64::from_str_radix(i.as_str(), i.radix())
            .map(|n| n as f64)
            .map_err(|_| bad()),
        _ => Err(bad()),
    }
}

fn opt_number(table: &Table<'_>, prefix: &str, key: &str) -> Result<Option<f64>> {
    let path = join(prefix, key);
    get(table, key)
        .map(|v| number(&path, v).and_then(|x| finite(&path, x)))
        .transpose()
}

fn req_number(table: &Table<'_>, prefix: &str, key: &str) -> Result<f64> {
    opt_number(table, prefix, key)?.ok_or_else(|| Error::invalid(join(prefix, key), "missing"))
}

fn vec3(path: &str, v: &Value<'_>) -> Result<DVec3> {
    let bad = || Error::invalid(path, "expected an array of 3 numbers");
    let Value::Array(a) = v else {
        return Err(bad());
    };
    if a.len() != 3 {
        return Err(bad());
    }
    let mut c = [0.0; 3];
    for (slot, x) in c.iter_mut().zip(a.iter()) {
        *slot = number(path, x.get_ref()).map_err(|_| bad())?;
    }
    finite_vec(path, DVec3::from_array(c))
}

fn req_vec3(table: &Table<'_>, prefix: &str, key: &str) -> Result<DVec3> {
    let path = join(prefix, key);
    let v = get(table, key).ok_or_else(|| Error::invalid(&path, "missing"))?;
    vec3(&path, v)
}

fn req_points(table: &Table<'_>, prefix: &str, key: &str, what: &str) -> Result<Vec<DVec3>> {
    let path = join(prefix, key);
    let v = get(table, key).ok_or_else(|| Error::invalid(&path, "missing"))?;
    let Value::Array(a) = v else {
        return Err(Error::invalid(
            &path,
            format!(
                "expected an array of {what} [[x, y, z], ...] (got {})",
                type_name(v)
            ),
        ));
    };
    a.iter()
        .enumerate()
        .map(|(i, p)| vec3(&format!("{path}[{i}]"), p.get_ref()))
        .collect()
}

fn opt_str<'a>(table: &'a Table<'_>, prefix: &str, key: &str) -> Result<Option<&'a str>> {
    match get(table, key) {
        None => Ok(None),
        Some(Value::String(s)) => Ok(Some(s)),
        Some(other) => Err(Error::invalid(
            join(prefix, key),
            format!("expected a string (got {})", type_name(other)),
        )),
    }
}

fn opt_bool(table: &Table<'_>, prefix: &str, key: &str) -> Result<Option<bool>> {
    match get(table, key) {
        None => Ok(None),
        Some(Value::Boolean(b)) => Ok(Some(*b)),
        Some(other) => Err(Error::invalid(
            join(prefix, key),
            format!("expected true or false (got {})", type_name(other)),
        )),
    }
}

fn sub_table<'a, 'i>(v: &'a Value<'i>, path: &str) -> Result<&'a Table<'i>> {
    match v {
        Value::Table(t) => Ok(t),
        other => Err(Error::invalid(
            path,
            format!("expected a table (got {})", type_name(other)),
        )),
    }
}

/// `line L, column C` (1-based, columns in characters) of byte offset `at` in `text`.
fn line_column(text: &str, at: usize) -> String {
    let mut at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |s| s.chars().count()) + 1;
    format!("line {line}, column {column}")
}

fn parse_receiver(top: &Table<'_>) -> Result<(Receiver, DVec3)> {
    let v = get(top, "receiver").ok_or_else(|| Error::invalid("receiver", "missing"))?;
    let t = sub_table(v, "receiver")?;
    check_keys(t, "receiver", &["point", "normal"], None)?;
    let point = req_vec3(t, "receiver", "point")?;
    let normal = req_vec3(t, "receiver", "normal")?;
    let r = Receiver::new(point, normal).map_err(|e| e.prefixed("receiver"))?;
    Ok((r, normal))
}

fn parse_sky(v: &Value<'_>) -> Result<Sky> {
    let t = sub_table(v, "sky")?;
    check_keys(t, "sky", &["model", "radiance", "half_angle"], None)?;
    let model =
        opt_str(t, "sky", "model")?.ok_or_else(|| Error::invalid("sky.model", "missing"))?;
    let radiance = opt_number(t, "sky", "radiance")?.unwrap_or(1.0);
    let half_angle = opt_number(t, "sky", "half_angle")?;
    let model = match (model, half_angle) {
        ("uniform" | "cos_theta", Some(_)) => {
            return Err(Error::invalid("sky.half_angle", "only for model = \"cap\""));
        }
        ("uniform", None) => SkyModel::Uniform,
        ("cos_theta", None) => SkyModel::CosTheta,
        ("cap", Some(half_angle)) => SkyModel::Cap { half_angle },
        ("cap", None) => return Err(Error::invalid("sky.half_angle", "missing")),
        (other, _) => {
            return Err(Error::invalid(
                "sky.model",
                format!("unknown model \"{other}\" (expected uniform, cos_theta or cap)"),
            ));
        }
    };
    Sky::new(model, radiance).map_err(|e| e.prefixed("sky"))
}

fn parse_emitter(v: &Value<'_>, prefix: &str) -> Result<(Emitter, Option<DVec3>)> {
    let t = sub_table(v, prefix)?;
    let shape_name = opt_str(t, prefix, "shape")?
        .ok_or_else(|| Error::invalid(join(prefix, "shape"), "missing"))?;
    let Some(fields) = shape_fields(shape_name) else {
        return Err(Error::invalid(
            join(prefix, "shape"),
            format!("unknown shape \"{shape_name}\" (expected {SHAPES})"),
        ));
    };
    let allowed: Vec<&str> = COMMON_EMITTER_FIELDS
        .iter()
        .chain(fields)
        .copied()
        .collect();
    check_keys(t, prefix, &allowed, Some(shape_name))?;
    let radiance = opt_number(t, prefix, "radiance")?.unwrap_or(1.0);
    let two_sided = opt_bool(t, prefix, "two_sided")?.unwrap_or(true);
    let at = |e: Error| e.prefixed(prefix);
    let mut written_normal = None;
    let shape = match shape_name {
        "triangle" => {
            let v = req_points(t, prefix, "vertices", "3 points")?;
            let [a, b, c] = v[..] else {
                return Err(Error::invalid(
                    join(prefix, "vertices"),
                    format!("a triangle needs exactly 3 vertices (got {})", v.len()),
                ));
            };
            Shape::Triangle(Triangle::new([a, b, c]).map_err(at)?)
        }
        "polygon" => {
            let v = req_points(t, prefix, "vertices", "points")?;
            Shape::Polygon(Polygon::new(v).map_err(at)?)
        }
        "rectangle" => {
            let corner = req_vec3(t, prefix, "corner")?;
            let e = req_points(t, prefix, "edges", "2 vectors")?;
            let [e1, e2] = e[..] else {
                return Err(Error::invalid(
                    join(prefix, "edges"),
                    format!("expected 2 edge vectors (got {})", e.len()),
                ));
            };
            Shape::Rectangle(Rectangle::new(corner, [e1, e2]).map_err(at)?)
        }
        "disk" => {
            let center = req_vec3(t, prefix, "center")?;
            let normal = req_vec3(t, prefix, "normal")?;
            let radius = req_number(t, prefix, "radius")?;
            written_normal = Some(normal);
            Shape::Disk(Disk::new(center, normal, radius).map_err(at)?)
        }
        _ => {
            let center = req_vec3(t, prefix, "center")?;
            let radius = req_number(t, prefix, "radius")?;
            Shape::Sphere(Sphere::new(center, radius).map_err(at)?)
        }
    };
    let e = Emitter::new(shape, radiance, two_sided).map_err(at)?;
    Ok((e, written_normal))
}

/// Whether `p` lies in the plane of the convex polygon `vertices` (right-hand normal `n`)
/// and inside it or on its boundary, to a relative tolerance of 1e-12 of the polygon's
/// size plus a few ulps of the coordinates.
fn on_polygon(p: DVec3, vertices: &[DVec3], n: DVec3) -> bool {
    let count = vertices.len();
    let centroid = vertices.iter().copied().sum::<DVec3>() / count as f64;
    let rel: Vec<DVec3> = vertices.iter().map(|v| *v - centroid).collect();
    let diameter = 2.0 * scale_of(&rel);
    let coords = scale_of(vertices).max(p.abs().max_element());
    let tol = 1e-12 * diameter + 8.0 * f64::EPSILON * coords;
    let q = p - centroid;
    let h = q.dot(n);
    if h.abs() > tol {
        return false;
    }
    let q = q - h * n;
    (0..count).all(|i| {
        let a = rel[i];
        let e = rel[(i + 1) % count] - a;
        e.cross(q - a).dot(n) >= -tol * e.length()
    })
}

fn on_disk(p: DVec3, d: &Disk) -> bool {
    let q = p - d.center();
    let coords = d.center().abs().max_element().max(p.abs().max_element());
    let tol = 2e-12 * d.radius() + 8.0 * f64::EPSILON * coords;
    let h = q.dot(d.normal());
    h.abs() <= tol && (q - h * d.normal()).length() <= d.radius() + tol
}

/// Scene-level check of one emitter against the receiver point.
fn check_placement(p: DVec3, e: &Emitter, index: usize) -> Result<()> {
    let prefix = format!("emitter[{index}]");
    let shape = e.shape();
    let on = match shape {
        Shape::Sphere(s) => {
            if (p - s.center()).length() <= s.radius() * (1.0 + 4.0 * f64::EPSILON) {
                return Err(Error::invalid(prefix, "receiver is inside the sphere"));
            }
            false
        }
        Shape::Disk(d) => on_disk(p, d),
        other => match (other.polygon_vertices(), other.normal()) {
            (Some(v), Some(n)) => on_polygon(p, &v, n),
            _ => false,
        },
    };
    if on {
        return Err(Error::invalid(prefix, "receiver lies on the emitter"));
    }
    Ok(())
}

fn sky_method(model: SkyModel) -> &'static str {
    match model {
        SkyModel::Uniform => "uniform: pi L0",
        SkyModel::CosTheta => "cos_theta: 2 pi L0 / 3",
        SkyModel::Cap { .. } => "cap: pi L0 sin^2(half_angle)",
    }
}

/// A TOML basic string: `"…"` with `\\`, `\"` and control characters escaped.
fn toml_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            '\r' => out.push_str("\\r"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A float as TOML: the shortest decimal that reads back to the same f64.
fn num(x: f64) -> String {
    format!("{x:?}")
}

fn vec_str(v: DVec3) -> String {
    format!("[{}, {}, {}]", num(v.x), num(v.y), num(v.z))
}

fn points_str(points: &[DVec3]) -> String {
    let inner: Vec<String> = points.iter().map(|p| vec_str(*p)).collect();
    format!("[{}]", inner.join(", "))
}

impl Scene {
    /// A scene from validated parts, checking that the receiver is neither on a planar
    /// emitter nor inside (or on) a sphere emitter. The unit normals of the receiver and
    /// of disks count as the normals "as written" (see [`Scene::to_toml_string`]).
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
            if let Shape::Disk(d) = e.shape() {
                let n = d.normal();
                let disk = Disk::new(d.center(), n, d.radius()).map_err(|x| x.prefixed(&prefix))?;
                canonical.push(
                    Emitter::new(Shape::Disk(disk), e.radiance(), e.two_sided())
                        .map_err(|x| x.prefixed(&prefix))?,
                );
                normals.push(Some(n));
            } else {
                canonical.push(e);
                normals.push(None);
            }
        }
        for (i, e) in canonical.iter().enumerate() {
            check_placement(receiver.point(), e, i)?;
        }
        Ok(Self {
            title: None,
            description: None,
            receiver,
            receiver_normal,
            sky,
            emitters: canonical,
            emitter_normals: normals,
        })
    }

    /// The reference scene: receiver at the origin with normal +Z, a uniform L = 1
    /// two-sided unit square centred at (0, 0, 1) facing down (−Z). Exact
    /// E = 0.752274688454107 W m⁻² (four times Howell's corner factor, times π).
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

    /// Parses and validates a scene from TOML text (format in the [module docs](self)).
    ///
    /// # Errors
    /// [`Error::Syntax`] (`line L, column C: invalid TOML: …`) for text that is not TOML;
    /// otherwise an [`Error::Invalid`] naming the field path: unknown fields, missing
    /// required fields, wrong types, non-finite numbers, degenerate shapes, a receiver on
    /// an emitter or inside a sphere.
    ///
    /// ```
    /// let s = steradian::scene::Scene::from_toml_str(
    ///     "[receiver]\npoint = [0, 0, 0]\nnormal = [0, 0, 2]\n[sky]\nmodel = \"uniform\"\n",
    /// ).unwrap();
    /// assert_eq!(s.emitters().len(), 0);
    /// let e = steradian::scene::Scene::from_toml_str("[receiver]\npoint = [0, 0]\n").unwrap_err();
    /// assert_eq!(e.to_string(), "receiver.point: expected an array of 3 numbers");
    /// ```
    pub fn from_toml_str(text: &str) -> Result<Self> {
        let top = Table::parse(text).map_err(|e| Error::Syntax {
            location: line_column(text, e.span().map_or(0, |s| s.start)),
            reason: e.message().split_whitespace().collect::<Vec<_>>().join(" "),
        })?;
        let top = top.get_ref();
        check_keys(
            top,
            "",
            &["title", "description", "receiver", "sky", "emitter"],
            None,
        )?;
        let title = opt_str(top, "", "title")?.map(str::to_string);
        let description = opt_str(top, "", "description")?.map(str::to_string);
        let (receiver, receiver_normal) = parse_receiver(top)?;
        let sky = get(top, "sky").map(parse_sky).transpose()?;
        let mut emitters = Vec::new();
        let mut emitter_normals = Vec::new();
        match get(top, "emitter") {
            None => {}
            Some(Value::Array(list)) => {
                for (i, v) in list.iter().enumerate() {
                    let prefix = format!("emitter[{i}]");
                    let (e, n) = parse_emitter(v.get_ref(), &prefix)?;
                    check_placement(receiver.point(), &e, i)?;
                    emitters.push(e);
                    emitter_normals.push(n);
                }
            }
            Some(other) => {
                return Err(Error::invalid(
                    "emitter",
                    format!(
                        "expected an array of tables [[emitter]] (got {})",
                        type_name(other)
                    ),
                ));
            }
        }
        Ok(Self {
            title,
            description,
            receiver,
            receiver_normal,
            sky,
            emitters,
            emitter_normals,
        })
    }

    /// Reads and parses a scene file.
    ///
    /// # Errors
    /// `PATH: cannot read (…)` when the file cannot be read, else as
    /// [`Scene::from_toml_str`].
    pub fn from_path(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::invalid(path.display(), format!("cannot read ({e})")))?;
        Self::from_toml_str(&text)
    }

    /// The scene as TOML text in the format of [`Scene::from_toml_str`]. Every float is
    /// written as the shortest decimal that reads back to the same f64 and normals are
    /// written as they were given, so `from_toml_str(&s.to_toml_string()) == Ok(s)`.
    #[must_use]
    pub fn to_toml_string(&self) -> String {
        let mut out = String::new();
        let string = toml_string;
        if let Some(t) = &self.title {
            let _ = writeln!(out, "title = {}", string(t));
        }
        if let Some(d) = &self.description {
            let _ = writeln!(out, "description = {}", string(d));
        }
        if !out.is_empty() {
            out.push('\n');
        }
        let _ = writeln!(out, "[receiver]");
        let _ = writeln!(out, "point = {}", vec_str(self.receiver.point()));
        let _ = writeln!(out, "normal = {}", vec_str(self.receiver_normal));
        if let Some(sky) = &self.sky {
            let _ = writeln!(out, "\n[sky]");
            let (name, half) = match sky.model() {
                SkyModel::Uniform => ("uniform", None),
                SkyModel::CosTheta => ("cos_theta", None),
                SkyModel::Cap { half_angle } => ("cap", Some(half_angle)),
            };
            let _ = writeln!(out, "model = \"{name}\"");
            let _ = writeln!(out, "radiance = {}", num(sky.radiance()));
            if let Some(h) = half {
                let _ = writeln!(out, "half_angle = {}", num(h));
            }
        }
        for (e, written) in self.emitters.iter().zip(&self.emitter_normals) {
            let _ = writeln!(out, "\n[[emitter]]");
            let _ = writeln!(out, "shape = \"{}\"", e.shape().name());
            match e.shape() {
                Shape::Triangle(t) => {
                    let _ = writeln!(out, "vertices = {}", points_str(&t.vertices()));
                }
                Shape::Polygon(p) => {
                    let _ = writeln!(out, "vertices = {}", points_str(p.vertices()));
                }
                Shape::Rectangle(r) => {
                    let _ = writeln!(out, "corner = {}", vec_str(r.corner()));
                    let _ = writeln!(out, "edges = {}", points_str(&r.edges()));
                }
                Shape::Disk(d) => {
                    let _ = writeln!(out, "center = {}", vec_str(d.center()));
                    let n = written.unwrap_or_else(|| d.normal());
                    let _ = writeln!(out, "normal = {}", vec_str(n));
                    let _ = writeln!(out, "radius = {}", num(d.radius()));
                }
                Shape::Sphere(s) => {
                    let _ = writeln!(out, "center = {}", vec_str(s.center()));
                    let _ = writeln!(out, "radius = {}", num(s.radius()));
                }
            }
            let _ = writeln!(out, "radiance = {}", num(e.radiance()));
            let _ = writeln!(out, "two_sided = {}", e.two_sided());
        }
        out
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

    /// Evaluates the scene at its receiver: per emitter the unsigned solid angle Ω (sr,
    /// [`solid_angle::of_shape`]) and the irradiance E (W m⁻²,
    /// [`radiometry::emitter_irradiance`]), the sky's irradiance
    /// ([`radiometry::sky_irradiance`]) and the total E = Σ emitters + sky. A scene
    /// without emitters and sky has E = 0.
    ///
    /// # Errors
    /// Errors of the solid-angle and irradiance functions, prefixed with `emitter[i]`;
    /// `irradiance: result is not finite` on overflow.
    pub fn evaluate(&self) -> Result<Evaluation> {
        let p = self.receiver.point();
        let mut emitters = Vec::with_capacity(self.emitters.len());
        let mut total = 0.0;
        for (index, e) in self.emitters.iter().enumerate() {
            let prefix = format!("emitter[{index}]");
            let shape = e.shape();
            let solid_angle = solid_angle::of_shape(p, shape)
                .and_then(|x| finite_result("solid_angle", x))
                .map_err(|x| x.prefixed(&prefix))?;
            let irradiance = radiometry::emitter_irradiance(&self.receiver, e)
                .and_then(|x| finite_result("irradiance", x))
                .map_err(|x| x.prefixed(&prefix))?;
            total += irradiance;
            emitters.push(EmitterResult {
                index,
                shape: shape.name(),
                solid_angle,
                irradiance,
                method: format!(
                    "{}, {}",
                    solid_angle::method(shape),
                    radiometry::method(shape)
                ),
            });
        }
        let sky = match &self.sky {
            Some(s) => {
                let irradiance = finite_result("sky.irradiance", radiometry::sky_irradiance(s))?;
                total += irradiance;
                Some(SkyResult {
                    irradiance,
                    method: sky_method(s.model()).to_string(),
                })
            }
            None => None,
        };
        Ok(Evaluation {
            emitters,
            sky,
            irradiance: finite_result("irradiance", total)?,
        })
    }
}

#[cfg(test)]
// Tests unwrap known-good inputs and compare exactly representable values exactly.
#[allow(clippy::unwrap_used, clippy::float_cmp, clippy::too_many_lines)]
mod tests {
    use super::*;

    const HEAD: &str = "[receiver]\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n";

    fn err(text: &str) -> String {
        Scene::from_toml_str(text).unwrap_err().to_string()
    }

    fn with(emitter: &str) -> String {
        format!("{HEAD}[[emitter]]\n{emitter}\n")
    }

    #[test]
    fn parses_every_shape_with_defaults() {
        let text = format!(
            "{HEAD}\
             [[emitter]]\nshape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0, 1], [0, 1, 1]]\n\
             [[emitter]]\nshape = \"polygon\"\nvertices = [[0, 0, 2], [1, 0, 2], [1, 1, 2], [0, 1, 2]]\nradiance = 2\n\
             [[emitter]]\nshape = \"rectangle\"\ncorner = [0, 0, 3]\nedges = [[1, 0, 0], [0, 2, 0]]\ntwo_sided = false\n\
             [[emitter]]\nshape = \"disk\"\ncenter = [0, 0, 4]\nnormal = [0, 0, -3]\nradius = 0.5\n\
             [[emitter]]\nshape = \"sphere\"\ncenter = [0, 0, 5]\nradius = 1\n"
        );
        let s = Scene::from_toml_str(&text).unwrap();
        let names: Vec<&str> = s.emitters().iter().map(|e| e.shape().name()).collect();
        assert_eq!(
            names,
            ["triangle", "polygon", "rectangle", "disk", "sphere"],
            "shapes in file order"
        );
        let r: Vec<f64> = s.emitters().iter().map(Emitter::radiance).collect();
        assert_eq!(r, [1.0, 2.0, 1.0, 1.0, 1.0], "radiance defaults to 1");
        let two: Vec<bool> = s.emitters().iter().map(Emitter::two_sided).collect();
        assert_eq!(
            two,
            [true, true, false, true, true],
            "two_sided defaults to true"
        );
        let Shape::Disk(d) = s.emitters()[3].shape() else {
            panic!("emitter 3 is a disk");
        };
        assert_eq!(d.normal(), -DVec3::Z, "disk normal is normalised");
        assert!(s.sky().is_none(), "no sky");
        assert_eq!(s.title, None, "no title");
    }

    #[test]
    fn sky_models_and_defaults() {
        let s = Scene::from_toml_str(&format!("{HEAD}[sky]\nmodel = \"uniform\"\n")).unwrap();
        assert_eq!(
            s.sky().map(|k| (k.model(), k.radiance())),
            Some((SkyModel::Uniform, 1.0)),
            "L0 defaults to 1"
        );
        let s = Scene::from_toml_str(&format!(
            "{HEAD}[sky]\nmodel = \"cap\"\nhalf_angle = 0.3\nradiance = 2\n"
        ))
        .unwrap();
        assert_eq!(
            s.sky().map(Sky::model),
            Some(SkyModel::Cap { half_angle: 0.3 }),
            "cap"
        );
        let s = Scene::from_toml_str(&format!("{HEAD}[sky]\nmodel = \"cos_theta\"\n")).unwrap();
        assert_eq!(s.sky().map(Sky::model), Some(SkyModel::CosTheta), "cos");
    }

    #[test]
    fn empty_scene_evaluates_to_zero() {
        let s = Scene::from_toml_str(HEAD).unwrap();
        let e = s.evaluate().unwrap();
        assert!(e.emitters.is_empty() && e.sky.is_none(), "nothing");
        assert_eq!(e.irradiance, 0.0, "E = 0");
    }

    #[test]
    fn round_trip_is_exact() {
        let text = concat!(
            "title = \"A \\\"quoted\\\" title\"\ndescription = \"line one\\nline two\\t\\\\\"\n",
            "[receiver]\npoint = [0.1, -2e-300, 1e300]\nnormal = [0.1, 0.2, 0.3]\n",
            "[sky]\nmodel = \"cap\"\nhalf_angle = 0.30000000000000004\nradiance = 3\n",
            "[[emitter]]\nshape = \"triangle\"\nvertices = [[0.1, 0.7, 1], [1.3, 1e-17, 1], [0, 1, 1.0000000000000002]]\n",
            "[[emitter]]\nshape = \"polygon\"\nvertices = [[0, 0, 2], [1, 0, 2], [1, 1, 2], [0, 1, 2], [-0.5, 0.5, 2]]\n",
            "[[emitter]]\nshape = \"rectangle\"\ncorner = [0, 0, 3]\nedges = [[1, 0, 0], [0, 2, 0]]\ntwo_sided = false\n",
            "[[emitter]]\nshape = \"disk\"\ncenter = [0, 0, 4]\nnormal = [0.3, 0.1, -0.7]\nradius = 0.1\n",
            "[[emitter]]\nshape = \"sphere\"\ncenter = [0, 0, 5]\nradius = 1\nradiance = 0.2\n"
        );
        let s = Scene::from_toml_str(text).unwrap();
        let out = s.to_toml_string();
        let t = Scene::from_toml_str(&out).unwrap();
        assert_eq!(t, s, "round trip:\n{out}");
        assert_eq!(t.to_toml_string(), out, "stable text");
        assert_eq!(
            t.receiver_normal_as_written(),
            DVec3::new(0.1, 0.2, 0.3),
            "normal as written"
        );
        assert_eq!(t.title.as_deref(), Some("A \"quoted\" title"), "title");
        assert_eq!(
            t.description.as_deref(),
            Some("line one\nline two\t\\"),
            "description"
        );
        // A scene built in code round-trips too.
        let u = Scene::unit_square();
        assert_eq!(
            Scene::from_toml_str(&u.to_toml_string()).unwrap(),
            u,
            "unit square"
        );
    }

    #[test]
    fn unit_square_is_the_reference_scene() {
        let u = Scene::unit_square();
        assert_eq!(u.receiver().point(), DVec3::ZERO, "origin");
        assert_eq!(u.receiver().normal(), DVec3::Z, "+Z");
        let e = &u.emitters()[0];
        assert_eq!(e.shape().normal(), Some(-DVec3::Z), "facing down");
        assert_eq!(e.shape().area(), 1.0, "unit area");
        let v = e.shape().polygon_vertices().unwrap();
        let c = v.iter().copied().sum::<DVec3>() / 4.0;
        assert_eq!(c, DVec3::Z, "centred at (0, 0, 1)");
    }

    #[test]
    fn field_errors_name_the_path() {
        let cases: Vec<(String, &str)> = vec![
            (String::new(), "receiver: missing"),
            (
                "[receiver]\npoint = [0, 0]\nnormal = [0, 0, 1]\n".to_string(),
                "receiver.point: expected an array of 3 numbers",
            ),
            (
                "[receiver]\npoint = [0, 0, 0]\nnormal = [0, 0, 0]\n".to_string(),
                "receiver.normal: must be non-zero",
            ),
            (
                "[receiver]\npoint = [0, 0, 0]\n".to_string(),
                "receiver.normal: missing",
            ),
            (
                format!("{HEAD}[sky]\nmodel = \"uniform\"\nhalf_angle = 0.3\n"),
                "sky.half_angle: only for model = \"cap\"",
            ),
            (
                with("shape = \"sphere\"\ncenter = [0, 0, 5]\nradius = -1"),
                "emitter[0].radius: must be > 0 (got -1)",
            ),
            (
                with("shape = \"sphere\"\ncenter = [0, 0, 5]\nradus = 1"),
                "emitter[0].radus: unknown field",
            ),
            (
                with("shape = \"sphere\"\ncenter = [0, 0, 5]"),
                "emitter[0].radius: missing",
            ),
            (
                with("shape = \"cube\""),
                "emitter[0].shape: unknown shape \"cube\" (expected triangle, polygon, rectangle, disk or sphere)",
            ),
            (
                with("shape = \"sphere\"\ncenter = [0, 0, 0.5]\nradius = 1"),
                "emitter[0]: receiver is inside the sphere",
            ),
            (
                with("shape = \"sphere\"\ncenter = [0, 0, 1]\nradius = 1"),
                "emitter[0]: receiver is inside the sphere",
            ),
            (
                with("shape = \"rectangle\"\ncorner = [-1, -1, 0]\nedges = [[2, 0, 0], [0, 2, 0]]"),
                "emitter[0]: receiver lies on the emitter",
            ),
            (
                with("shape = \"triangle\"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]"),
                "emitter[0]: receiver lies on the emitter",
            ),
            (
                with("shape = \"disk\"\ncenter = [1, 0, 0]\nnormal = [0, 0, 1]\nradius = 1"),
                "emitter[0]: receiver lies on the emitter",
            ),
            (
                with("shape = \"disk\"\ncenter = [0, 0, 1]\nnormal = [0, 0, 1]\nradius = true"),
                "emitter[0].radius: expected a number (got boolean)",
            ),
            (
                with("shape = \"disk\"\ncenter = [0, 0, 1]\nnormal = [0, 0, 1]\nradius = nan"),
                "emitter[0].radius: must be finite (got NaN)",
            ),
            (
                with("shape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0, 1], [2, 0, 1]]"),
                "emitter[0].vertices: collinear (zero area)",
            ),
            (
                with("shape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0, 1], [0, 1]]"),
                "emitter[0].vertices[2]: expected an array of 3 numbers",
            ),
            (
                with(
                    "shape = \"triangle\"\nvertices = [[0, 0, 1], [1, 0, 1], [2, 0, 1]]\nradius = 1",
                ),
                "emitter[0].radius: unknown field for shape \"triangle\"",
            ),
            (
                with("shape = \"sphere\"\ncenter = [0, 0, 5]\nradius = 1\ntwo_sided = 1"),
                "emitter[0].two_sided: expected true or false (got integer)",
            ),
            (
                format!("{HEAD}colour = 1\n"),
                "receiver.colour: unknown field",
            ),
            (format!("colour = 1\n{HEAD}"), "colour: unknown field"),
            (
                format!("{HEAD}[emitter]\nshape = \"sphere\"\n"),
                "emitter: expected an array of tables [[emitter]] (got table)",
            ),
        ];
        for (text, want) in cases {
            assert_eq!(err(&text), want, "for\n{text}");
        }
        // The receiver just off a planar emitter is fine.
        assert!(
            Scene::from_toml_str(&with(
                "shape = \"rectangle\"\ncorner = [-1, -1, 1e-9]\nedges = [[2, 0, 0], [0, 2, 0]]"
            ))
            .is_ok(),
            "1e-9 above is not on"
        );
        // In the plane but outside is fine.
        assert!(
            Scene::from_toml_str(&with(
                "shape = \"rectangle\"\ncorner = [1, 1, 0]\nedges = [[2, 0, 0], [0, 2, 0]]"
            ))
            .is_ok(),
            "in the plane, outside"
        );
    }

    #[test]
    fn syntax_errors_have_line_and_column_on_one_line() {
        let e = Scene::from_toml_str("[receiver]\npoint = [0, 0, 0\n").unwrap_err();
        let Error::Syntax { location, reason } = &e else {
            panic!("not a syntax error: {e}");
        };
        assert!(location.starts_with("line "), "{location}");
        assert!(location.contains(", column "), "{location}");
        assert!(
            !reason.is_empty() && !e.to_string().contains('\n'),
            "one line: {e}"
        );
        let e = Scene::from_toml_str("[receiver]\n[receiver]\n").unwrap_err();
        assert!(
            e.to_string().starts_with("line 2, column "),
            "duplicate table at line 2: {e}"
        );
        assert_eq!(line_column("ab\ncdé\nf", 7), "line 2, column 4", "chars");
    }

    #[test]
    fn integers_are_accepted_as_numbers() {
        let s =
            Scene::from_toml_str("[receiver]\npoint = [0x10, 0o7, -1_000]\nnormal = [0, 0, 1]\n")
                .unwrap();
        assert_eq!(s.receiver().point(), DVec3::new(16.0, 7.0, -1000.0), "ints");
    }
}
