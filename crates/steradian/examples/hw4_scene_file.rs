//! Homework 4: a scene file (a disk lamp and a uniform sky), read from text and
//! evaluated, checked against the closed forms E_disk = πL R²/(h² + R²) and
//! E_sky = πL₀ (1 − R²/(h² + R²)) (the sky seen around the lamp).
use std::f64::consts::PI;
use steradian::prelude::*;

const SCENE: &str = r#"
[receiver]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
[sky]
model = "uniform"
radiance = 0.1
[[emitter]]
shape = "disk"
center = [0.0, 0.0, 2.0]
normal = [0.0, 0.0, -1.0]
radius = 1.0
radiance = 5.0
"#;

/// Runs the homework; an assertion fails if a number is wrong.
pub fn main() -> steradian::Result<()> {
    let scene: Scene = SCENE.parse()?;
    let e = scene.evaluate()?;
    let disk = PI * 5.0 * 1.0 / (4.0 + 1.0);
    let sky = PI * 0.1 * (1.0 - 1.0 / 5.0); // the lamp hides its own part of the sky
    assert!((e.emitters[0].irradiance - disk).abs() < 1e-14, "disk");
    let e_sky = e.sky.as_ref().map_or(0.0, |s| s.irradiance);
    assert!((e_sky - sky).abs() < 1e-15, "sky");
    assert!((e.irradiance - (disk + sky)).abs() < 1e-14, "total");
    let preset = Scene::preset("disk_light")?.evaluate()?.irradiance; // compiled in
    println!("E = {} W/m², preset disk_light: E = {preset}", e.irradiance);
    Ok(())
}
