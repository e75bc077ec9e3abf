//! Reading scene files: TOML text walked by hand so that every error names its field.

use super::Scene;
use crate::error::{Error, Result, finite, finite_vec};
use crate::geometry::{Disk, Polygon, Receiver, Rectangle, Shape, Sphere, Triangle};
use crate::math::scale_of;
use crate::radiometry::{Emitter, Sky, SkyModel};
use glam::DVec3;
use std::path::Path;
use toml::de::{DeTable as Table, DeValue as Value};

const SHAPES: &str = "triangle, polygon, rectangle, disk or sphere";
const EMITTER_FIELDS: [&str; 2] = ["radiance", "two_sided"];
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
pub(super) fn line_column(text: &str, at: usize) -> String {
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

/// The shape of an `[[emitter]]` or `[[occluder]]` table (its `shape` key and the fields of
/// that shape), with the normal as written for a disk.
fn parse_shape(t: &Table<'_>, prefix: &str, extra: &[&str]) -> Result<(Shape, Option<DVec3>)> {
    let shape_name = opt_str(t, prefix, "shape")?
        .ok_or_else(|| Error::invalid(join(prefix, "shape"), "missing"))?;
    let Some(fields) = shape_fields(shape_name) else {
        return Err(Error::invalid(
            join(prefix, "shape"),
            format!("unknown shape \"{shape_name}\" (expected {SHAPES})"),
        ));
    };
    let allowed: Vec<&str> = ["shape"]
        .iter()
        .chain(extra)
        .chain(fields)
        .copied()
        .collect();
    check_keys(t, prefix, &allowed, Some(shape_name))?;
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
    Ok((shape, written_normal))
}

fn parse_emitter(v: &Value<'_>, prefix: &str) -> Result<(Emitter, Option<DVec3>)> {
    let t = sub_table(v, prefix)?;
    let (shape, written_normal) = parse_shape(t, prefix, &EMITTER_FIELDS)?;
    let radiance = opt_number(t, prefix, "radiance")?.unwrap_or(1.0);
    let two_sided = opt_bool(t, prefix, "two_sided")?.unwrap_or(true);
    let e = Emitter::new(shape, radiance, two_sided).map_err(|e| e.prefixed(prefix))?;
    Ok((e, written_normal))
}

fn parse_occluder(v: &Value<'_>, prefix: &str) -> Result<(Shape, Option<DVec3>)> {
    let t = sub_table(v, prefix)?;
    parse_shape(t, prefix, &[])
}

/// The tables of an array of tables `[[key]]`, each parsed by `parse` with its prefix
/// `key[i]`; nothing when the key is absent.
fn tables<T>(
    top: &Table<'_>,
    key: &str,
    mut parse: impl FnMut(&Value<'_>, &str) -> Result<T>,
) -> Result<Vec<T>> {
    match get(top, key) {
        None => Ok(Vec::new()),
        Some(Value::Array(list)) => list
            .iter()
            .enumerate()
            .map(|(i, v)| parse(v.get_ref(), &format!("{key}[{i}]")))
            .collect(),
        Some(other) => Err(Error::invalid(
            key,
            format!(
                "expected an array of tables [[{key}]] (got {})",
                type_name(other)
            ),
        )),
    }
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
    // The height's own rounding (coordinates and the in-plane offset), not the radius:
    // a disk of radius 1e12 one unit above the receiver is not "on" it.
    let h_tol = 16.0 * f64::EPSILON * (coords + q.length());
    h.abs() <= h_tol && (q - h * d.normal()).length() <= d.radius() + tol
}

/// Why the receiver point `p` may not face `shape`, if it may not: `Some("receiver is
/// inside the sphere")` or `Some("receiver lies on the {what}")` (`what` is "emitter" or
/// "occluder"); `None` when it may. Allocates only on the error path.
pub(super) fn placement_fault(p: DVec3, shape: &Shape, what: &str) -> Option<String> {
    let on = match shape {
        Shape::Sphere(s) => {
            // Strictly inside only: a sphere touching P (or just above it) is legal.
            if (p - s.center()).length() < s.radius() {
                return Some("receiver is inside the sphere".to_string());
            }
            false
        }
        Shape::Disk(d) => on_disk(p, d),
        other => match (other.polygon_vertices(), other.normal()) {
            (Some(v), Some(n)) => on_polygon(p, &v, n),
            _ => false,
        },
    };
    on.then(|| format!("receiver lies on the {what}"))
}

/// Scene-level check of one shape (an emitter or an occluder, `what`) against the
/// receiver point; errors are prefixed with `prefix` (`emitter[2]`).
pub(super) fn check_placement(p: DVec3, shape: &Shape, prefix: &str, what: &str) -> Result<()> {
    match placement_fault(p, shape, what) {
        Some(reason) => Err(Error::invalid(prefix, reason)),
        None => Ok(()),
    }
}

impl Scene {
    /// Parses and validates a scene from TOML text (format in the [module docs](crate::scene)).
    ///
    /// ```
    /// use steradian::Scene;
    /// let text = r#"
    /// [receiver]
    /// point = [0, 0, 0]
    /// normal = [0, 0, 1]
    ///
    /// [[emitter]]
    /// shape = "disk"
    /// center = [0, 0, 2]
    /// normal = [0, 0, -1]
    /// radius = 1
    /// "#;
    /// // On the axis: E = πL·R²/(h² + R²) = π/5 (L = 1 by default).
    /// let e = Scene::from_toml_str(text)?.evaluate()?.irradiance;
    /// assert!((e - std::f64::consts::PI / 5.0).abs() < 1e-15);
    /// let bad = Scene::from_toml_str(&text.replace("radius = 1", "radius = -1")).unwrap_err();
    /// assert_eq!(bad.to_string(), "emitter[0].radius: must be > 0 (got -1)");
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// [`Error::Syntax`] (`line L, column C: invalid TOML: …`) for text that is not TOML;
    /// otherwise an [`Error::Invalid`] naming the field path: unknown fields, missing
    /// required fields, wrong types, non-finite numbers, degenerate shapes, a receiver on
    /// an emitter or inside a sphere; `scene: more than 262144 keys and values …` before
    /// parsing when the text has more than [`super::MAX_SCENE_ITEMS`] (which bounds the
    /// parse tree's memory).
    pub fn from_toml_str(text: &str) -> Result<Self> {
        super::budget::check(text)?;
        let top = Table::parse(text).map_err(|e| Error::Syntax {
            location: line_column(text, e.span().map_or(0, |s| s.start)),
            reason: e.message().split_whitespace().collect::<Vec<_>>().join(" "),
        })?;
        let top = top.get_ref();
        check_keys(
            top,
            "",
            &[
                "title",
                "description",
                "receiver",
                "sky",
                "emitter",
                "occluder",
            ],
            None,
        )?;
        let title = opt_str(top, "", "title")?.map(str::to_string);
        let description = opt_str(top, "", "description")?.map(str::to_string);
        let (receiver, receiver_normal) = parse_receiver(top)?;
        let sky = get(top, "sky").map(parse_sky).transpose()?;
        let (emitters, emitter_normals): (Vec<_>, Vec<_>) = tables(top, "emitter", |v, prefix| {
            let (e, n) = parse_emitter(v, prefix)?;
            check_placement(receiver.point(), e.shape(), prefix, "emitter")?;
            Ok((e, n))
        })?
        .into_iter()
        .unzip();
        let (occluders, occluder_normals): (Vec<_>, Vec<_>) =
            tables(top, "occluder", |v, prefix| {
                let (shape, n) = parse_occluder(v, prefix)?;
                check_placement(receiver.point(), &shape, prefix, "occluder")?;
                Ok((shape, n))
            })?
            .into_iter()
            .unzip();
        Ok(Self {
            title,
            description,
            receiver,
            receiver_normal,
            sky,
            emitters,
            emitter_normals,
            occluders,
            occluder_normals,
        })
    }

    /// Reads and parses a scene file of at most [`MAX_SCENE_BYTES`] bytes.
    ///
    /// The path must name a regular file (a symlink to one is followed); a FIFO, a
    /// device such as `/dev/zero`, a folder or a symlink to any of them is refused before
    /// it is opened, so reading never blocks and never reads more than the cap plus one
    /// byte. Memory stays bounded: the text and its parse tree for the largest file
    /// allowed (about 50 MB at most, measured).
    ///
    /// ```
    /// use steradian::Scene;
    /// let path = std::env::temp_dir().join(format!("steradian-doc-{}.toml", std::process::id()));
    /// let text = "[receiver]\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n\n\
    ///             [sky]\nmodel = \"cap\"\nradiance = 2.0\nhalf_angle = 0.5\n";
    /// std::fs::write(&path, text)?;
    /// let scene = Scene::from_path(&path);
    /// std::fs::remove_file(&path)?;
    /// // A cap sky of half-angle α: E = πL₀·sin²α.
    /// let e = scene?.evaluate()?.irradiance;
    /// assert!((e - 2.0 * std::f64::consts::PI * 0.5f64.sin().powi(2)).abs() < 1e-14);
    /// # Ok::<(), steradian::Error>(())
    /// ```
    ///
    /// # Errors
    /// An [`Error::Invalid`] naming the path: `PATH: cannot read (…)` when the file cannot
    /// be opened or read, `PATH: not a regular file (…)`, `PATH: larger than 4 MiB …`,
    /// `PATH: not UTF-8 text …`; else as [`Scene::from_toml_str`].
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self> {
        let text = read_bounded(path.as_ref(), MAX_SCENE_BYTES)?;
        Self::from_toml_str(&text)
    }
}

/// Largest scene file [`Scene::from_path`] reads: 4 MiB. Its memory is bounded by the
/// text and by [`super::MAX_SCENE_ITEMS`] keys and values, checked before parsing (the
/// parse tree took ~95 times the size of a file that is one long array of numbers);
/// a read takes about 50 MB at most (measured).
pub const MAX_SCENE_BYTES: u64 = 4 << 20;

/// The UTF-8 text of the regular file at `path`, at most `cap` bytes.
fn read_bounded(path: &Path, cap: u64) -> Result<String> {
    use std::io::Read as _;
    let shown = path.display().to_string();
    let cannot = |e: std::io::Error| Error::invalid(&shown, format!("cannot read ({e})"));
    let kind = |m: &std::fs::Metadata| {
        let t = m.file_type();
        if t.is_dir() {
            "a folder"
        } else if t.is_symlink() {
            "a symbolic link"
        } else {
            "a device, FIFO or socket"
        }
    };
    let too_large = |n: u64| {
        Error::invalid(
            &shown,
            format!(
                "larger than {} MiB ({n} bytes); scene files are at most {cap} bytes",
                cap >> 20
            ),
        )
    };
    // `metadata` follows symlinks and never opens the file, so a FIFO cannot block here.
    let meta = std::fs::metadata(path).map_err(cannot)?;
    if !meta.is_file() {
        return Err(Error::invalid(
            &shown,
            format!("not a regular file ({})", kind(&meta)),
        ));
    }
    if meta.len() > cap {
        return Err(too_large(meta.len()));
    }
    let file = std::fs::File::open(path).map_err(cannot)?;
    // The file may have changed between the two looks: check the opened one again.
    let opened = file.metadata().map_err(cannot)?;
    if !opened.is_file() {
        return Err(Error::invalid(
            &shown,
            format!("not a regular file ({})", kind(&opened)),
        ));
    }
    let mut bytes = Vec::with_capacity(opened.len().min(cap) as usize + 1);
    file.take(cap + 1).read_to_end(&mut bytes).map_err(cannot)?;
    if bytes.len() as u64 > cap {
        return Err(too_large(bytes.len() as u64));
    }
    String::from_utf8(bytes).map_err(|e| {
        Error::invalid(
            &shown,
            format!(
                "not UTF-8 text (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}
