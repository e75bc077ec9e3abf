//! `steradian eval`: solid angle and irradiance of a scene file at its receiver.

use crate::output::{Table, json, num};
use serde::Serialize;
use std::path::PathBuf;
use steradian::scene::Scene;
use steradian::solid_angle::fraction_of_sphere;

/// Arguments of `steradian eval`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scene file: TOML with a receiver, an optional sky and any number of emitters.
    scene: PathBuf,
    /// Print one JSON object (keys `emitters`, `sky` or null, `irradiance`) instead of a table.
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
}

#[derive(Serialize)]
struct SkyJson<'a> {
    irradiance: f64,
    method: &'a str,
}

#[derive(Serialize)]
struct EvalJson<'a> {
    emitters: Vec<EmitterJson<'a>>,
    sky: Option<SkyJson<'a>>,
    irradiance: f64,
}

/// Runs `steradian eval`: the text for stdout, or the one-line error message.
pub fn run(args: &Args) -> Result<String, String> {
    let scene = Scene::from_path(&args.scene).map_err(|e| e.to_string())?;
    let ev = scene.evaluate().map_err(|e| e.to_string())?;
    if args.json {
        return json(&EvalJson {
            emitters: ev
                .emitters
                .iter()
                .map(|e| EmitterJson {
                    index: e.index,
                    shape: e.shape,
                    solid_angle: e.solid_angle,
                    irradiance: e.irradiance,
                    method: &e.method,
                })
                .collect(),
            sky: ev.sky.as_ref().map(|s| SkyJson {
                irradiance: s.irradiance,
                method: &s.method,
            }),
            irradiance: ev.irradiance,
        });
    }
    let mut t = Table::new();
    t.row(["#", "shape", "Ω (sr)", "Ω/4π", "E (W/m²)", "method"]);
    for e in &ev.emitters {
        t.row([
            e.index.to_string(),
            e.shape.to_string(),
            num(e.solid_angle),
            num(fraction_of_sphere(e.solid_angle)),
            num(e.irradiance),
            e.method.clone(),
        ]);
    }
    if let Some(s) = &ev.sky {
        t.row([
            String::new(),
            "sky".into(),
            String::new(),
            String::new(),
            num(s.irradiance),
            s.method.clone(),
        ]);
    }
    t.row([
        String::new(),
        "total".into(),
        String::new(),
        String::new(),
        num(ev.irradiance),
        String::new(),
    ]);
    let mut out = String::new();
    if let Some(title) = &scene.title {
        out.push_str(&crate::output::one_line(title));
        out.push('\n');
    }
    out.push_str(&t.render());
    Ok(out)
}
