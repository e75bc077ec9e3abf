//! `steradian eval`: solid angle and irradiance of a scene file at its receiver.

use crate::output::{Table, json, num};
use serde::Serialize;
use std::path::PathBuf;
use steradian::scene::{Evaluation, Scene};
use steradian::solid_angle::fraction_of_sphere;

/// Arguments of `steradian eval`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scene file: TOML with a receiver, an optional sky and any number of emitters.
    scene: PathBuf,
    /// Print one JSON object (keys `emitters`, `occluders`, `sky` or null, `irradiance`,
    /// `error_bound`, `occlusion`) instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct EmitterJson<'a> {
    index: usize,
    shape: &'a str,
    solid_angle: f64,
    irradiance: f64,
    method: &'a str,
    visible_solid_angle: f64,
    visible_solid_angle_error_bound: f64,
    unoccluded_irradiance: f64,
}

#[derive(Serialize)]
struct OccluderJson<'a> {
    index: usize,
    shape: &'a str,
    solid_angle: f64,
}

#[derive(Serialize)]
struct SkyJson<'a> {
    irradiance: f64,
    method: &'a str,
    unoccluded_irradiance: f64,
}

#[derive(Serialize)]
struct EvalJson<'a> {
    emitters: Vec<EmitterJson<'a>>,
    sky: Option<SkyJson<'a>>,
    irradiance: f64,
    occluders: Vec<OccluderJson<'a>>,
    error_bound: f64,
    occlusion: bool,
}

/// Runs `steradian eval`: the text for stdout, or the one-line error message.
pub fn run(args: &Args) -> Result<String, String> {
    let scene = Scene::from_path(&args.scene).map_err(|e| e.to_string())?;
    let ev = scene.evaluate().map_err(|e| e.to_string())?;
    if args.json {
        return to_json(&ev);
    }
    Ok(table(&scene, &ev))
}

/// The JSON contract of `eval --json` (README).
fn to_json(ev: &Evaluation) -> Result<String, String> {
    json(&EvalJson {
        emitters: ev
            .emitters
            .iter()
            .map(|e| EmitterJson {
                index: e.index,
                shape: e.shape.name(),
                solid_angle: e.solid_angle,
                irradiance: e.irradiance,
                method: &e.method,
                visible_solid_angle: e.visible_solid_angle,
                visible_solid_angle_error_bound: e.visible_solid_angle_error,
                unoccluded_irradiance: e.unoccluded_irradiance,
            })
            .collect(),
        sky: ev.sky.as_ref().map(|s| SkyJson {
            irradiance: s.irradiance,
            method: &s.method,
            unoccluded_irradiance: s.unoccluded_irradiance,
        }),
        irradiance: ev.irradiance,
        occluders: ev
            .occluders
            .iter()
            .map(|o| OccluderJson {
                index: o.index,
                shape: o.shape.name(),
                solid_angle: o.solid_angle,
            })
            .collect(),
        error_bound: ev.error_bound,
        occlusion: ev.occlusion,
    })
}

/// The readable table of `eval`.
fn table(scene: &Scene, ev: &Evaluation) -> String {
    let mut t = Table::new();
    t.row([
        "#",
        "shape",
        "Ω (sr)",
        "Ω/4π",
        "visible Ω (sr)",
        "E (W/m²)",
        "unoccluded E",
        "method",
    ]);
    for e in &ev.emitters {
        t.row([
            e.index.to_string(),
            e.shape.to_string(),
            num(e.solid_angle),
            num(fraction_of_sphere(e.solid_angle)),
            num(e.visible_solid_angle),
            num(e.irradiance),
            num(e.unoccluded_irradiance),
            e.method.clone(),
        ]);
    }
    for o in &ev.occluders {
        t.row([
            format!("o{}", o.index),
            format!("{} (occluder)", o.shape),
            num(o.solid_angle),
            num(fraction_of_sphere(o.solid_angle)),
            String::new(),
            String::new(),
            String::new(),
            String::new(),
        ]);
    }
    if let Some(s) = &ev.sky {
        t.row([
            String::new(),
            "sky".into(),
            String::new(),
            String::new(),
            String::new(),
            num(s.irradiance),
            num(s.unoccluded_irradiance),
            s.method.clone(),
        ]);
    }
    t.row([
        String::new(),
        "total".into(),
        String::new(),
        String::new(),
        String::new(),
        num(ev.irradiance),
        String::new(),
        if ev.occlusion {
            "nearest surface counts".to_string()
        } else {
            String::new()
        },
    ]);
    let mut out = String::new();
    if let Some(title) = &scene.title {
        out.push_str(&crate::output::one_line(title));
        out.push('\n');
    }
    out.push_str(&t.render());
    out
}
