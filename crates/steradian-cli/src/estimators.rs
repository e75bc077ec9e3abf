//! `steradian estimators`: the estimator names with one line each on what they do and
//! their domain (the shapes and skies they accept, what they refuse).

use crate::output::Table;
use steradian::estimate::estimators::EstimatorKind;

/// Arguments of `steradian estimators` (none).
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `steradian estimators`.
#[allow(clippy::unnecessary_wraps)] // same signature as every subcommand
pub fn run(_args: &Args) -> Result<String, String> {
    let mut t = Table::new();
    for k in EstimatorKind::ALL {
        t.row([
            k.name().to_string(),
            format!("{}; domain: {}", k.description(), k.domain()),
        ]);
    }
    Ok(t.render())
}
