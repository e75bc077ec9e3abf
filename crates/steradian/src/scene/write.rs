//! Writing scenes back as TOML text that reads back to the same scene, bit for bit.

use super::Scene;
use crate::geometry::Shape;
use crate::radiometry::SkyModel;
use glam::DVec3;
use std::fmt::Write as _;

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

/// The `shape` key and the fields of `shape` (a disk's normal as `written` when known).
fn write_shape(out: &mut String, shape: &Shape, written: Option<DVec3>) {
    let _ = writeln!(out, "shape = \"{}\"", shape.name());
    match shape {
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
}

impl Scene {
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
            write_shape(&mut out, e.shape(), *written);
            let _ = writeln!(out, "radiance = {}", num(e.radiance()));
            let _ = writeln!(out, "two_sided = {}", e.two_sided());
        }
        for (shape, written) in self.occluders.iter().zip(&self.occluder_normals) {
            let _ = writeln!(out, "\n[[occluder]]");
            write_shape(&mut out, shape, *written);
        }
        out
    }
}
