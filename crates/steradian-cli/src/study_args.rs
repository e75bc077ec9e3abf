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

/// The most worker threads `--threads` accepts: 4 × the available cores, at most 256.
/// More threads than that only add start-up time (10 000 threads took 100 s for a 10 ms
/// study).
pub fn max_threads() -> usize {
    let cores = std::thread::available_parallelism().map_or(1, std::num::NonZero::get);
    cores.saturating_mul(4).min(256)
}

/// `--threads t` checked against 1..=[`max_threads`].
pub fn check_threads(t: usize) -> Result<usize, String> {
    let max = max_threads();
    if t == 0 {
        Err("--threads: must be >= 1".into())
    } else if t > max {
        Err(format!(
            "--threads: at most {max} on this machine (4 x its cores, at most 256; got {t})"
        ))
    } else {
        Ok(t)
    }
}

impl Common {
    /// Loads the scene and sets up the thread pool.
    pub fn prepare(&self) -> Result<Scene, String> {
        if let Some(t) = self.threads {
            let t = check_threads(t)?;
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
