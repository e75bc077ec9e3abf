//! The numbers of a convergence study as the web build computes them, for comparing a
//! browser run bit for bit with the native CLI (`steradian converge --json --no-timing`).
//! The web build exports [`converge_json`] to JavaScript; the browser test calls it and
//! compares every number with the CLI's output for the same scene, estimator, point set,
//! sample count, runs and seed.

use steradian::estimate::estimators::EstimatorKind;
use steradian::estimate::rows::{self, ConvergeReport};
use steradian::estimate::study::{self, Spec};
use steradian::scene::Scene;

/// The study's reference, levels, slope and rows as JSON, with the CLI's key names
/// (`reference`, `estimator`, `points`, `levels`, `slope`, `rows[]` of `samples`, `mean`,
/// `std_error`, `rmse`, `rel_rmse`, `nonfinite`); timing is left out. The same
/// [`ConvergeReport`] the CLI writes, by serde_json: numbers are the shortest decimal that
/// reads back to the same f64, so a JSON parser recovers the exact bits.
///
/// # Errors
/// The core's one-line message for a bad scene text, estimator, point set, sample count
/// or run count.
pub fn converge_json(
    scene_toml: &str,
    estimator: &str,
    points: &str,
    samples: u64,
    runs: u32,
    seed: u64,
) -> steradian::Result<String> {
    let scene = Scene::from_toml_str(scene_toml)?;
    let kind = EstimatorKind::from_name(estimator)?;
    let spec = Spec {
        estimator: kind,
        points: study::point_set(points)?,
        samples,
        runs,
        seed,
    };
    let c = study::converge(&scene, &spec, &mut |_| {}, None)?;
    rows::to_json(&ConvergeReport::new(&c, |_| None))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_read_back_to_the_cores_bits() {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../assets/scenes/rectangle_light.toml"
        ))
        .expect("preset scene");
        let json = converge_json(&text, "solid-angle", "sobol", 64, 2, 7).expect("runs");
        let scene = Scene::from_toml_str(&text).expect("parses");
        let spec = Spec {
            estimator: EstimatorKind::SolidAngle,
            points: study::point_set("sobol").expect("known"),
            samples: 64,
            runs: 2,
            seed: 7,
        };
        let c = study::converge(&scene, &spec, &mut |_| {}, None).expect("runs");
        assert_eq!(c.rows.len(), 7, "N = 1, 2, …, 64");
        for r in &c.rows {
            let want = format!("\"samples\":{},\"mean\":{:?},", r.samples, r.mean);
            assert!(json.contains(&want), "{want} in {json}");
            let back: f64 = format!("{:?}", r.rmse).parse().expect("reads back");
            assert_eq!(
                back.to_bits(),
                r.rmse.to_bits(),
                "shortest form round-trips"
            );
        }
    }

    #[test]
    fn bad_input_is_the_cores_message() {
        let e = converge_json("x = ", "solid-angle", "sobol", 64, 2, 7).expect_err("bad TOML");
        assert!(!e.to_string().contains('\n'), "one line: {e}");
        let good = Scene::unit_square().to_toml_string();
        let e = converge_json(&good, "nope", "sobol", 64, 2, 7).expect_err("bad estimator");
        assert!(
            e.to_string().starts_with("estimator: ") && !e.to_string().contains("--"),
            "names the core's field, not a command-line option: {e}"
        );
    }
}
