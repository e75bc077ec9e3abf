//! `steradian estimators`: the estimator names with one line each.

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
        t.row([k.name(), k.description()]);
    }
    Ok(t.render())
}
