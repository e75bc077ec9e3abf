//! Arguments and helpers shared by `converge` and `compare`.

use std::path::PathBuf;
use steradian::scene::Scene;

/// Options common to the estimator studies.
#[derive(Debug, clap::Args)]
pub struct Common {
    /// The scene file.
    pub scene: PathBuf,
    /// Independent runs (RMSE is taken over them).
    #[arg(long, default_value_t = 8, allow_negative_numbers = true)]
    pub runs: u32,
    /// Seed of the point sets; run r uses hash(seed, r). Same seed, same output bits.
    #[arg(long, default_value_t = 1, allow_negative_numbers = true)]
    pub seed: u64,
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long, allow_negative_numbers = true)]
    pub threads: Option<usize>,
    /// Print timing columns as 0, so that two runs can be compared byte for byte.
    #[arg(long)]
    pub no_timing: bool,
    /// One JSON object on stdout.
    #[arg(long, conflicts_with = "csv")]
    pub json: bool,
    /// CSV with a header line on stdout.
    #[arg(long)]
    pub csv: bool,
}

impl Common {
    /// Loads the scene and sets up the thread pool.
    pub fn prepare(&self) -> Result<Scene, String> {
        if let Some(t) = self.threads {
            if t == 0 {
                return Err("--threads: must be >= 1".into());
            }
            // The global pool can be built once per process; the CLI runs one study.
            rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build_global()
                .map_err(|e| format!("--threads: {e}"))?;
        }
        Scene::from_path(&self.scene).map_err(|e| e.to_string())
    }

    /// `x`, or 0 when `--no-timing` is given.
    pub fn time(&self, x: f64) -> f64 {
        if self.no_timing { 0.0 } else { x }
    }
}

/// A CSV field for a float: the shortest decimal that reads back; empty for `None`.
pub fn csv_num(x: Option<f64>) -> String {
    x.map_or_else(String::new, |v| format!("{v:?}"))
}
