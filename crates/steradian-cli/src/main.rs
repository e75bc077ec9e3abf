//! `steradian`: the command-line face of the steradian core.
//!
//! ```text
//! steradian eval SCENE.toml [--json]
//! steradian patch --theta0 T --dtheta DT --phi0 P --dphi DP [--json]
//! steradian converge SCENE --estimator NAME [--points random|jittered|sobol] [--samples N]
//!                          [--runs R] [--seed S] [--json|--csv]
//! steradian compare SCENE [--samples N] [--runs R] [--seed S] [--json|--csv]
//!                        [--estimators A,B,...] [--points P,Q,...]
//! steradian image SCENE --floor CORNER EDGE1 EDGE2 --size WxH
//!                      [--estimator NAME --spp N --seed S] --out FILE.exr [--json]
//! steradian estimators
//! ```
//!
//! Results go to stdout (an aligned table, or one JSON object with `--json`). Any error
//! prints one line `steradian: <field or argument>: <reason>` on stderr, nothing on
//! stdout, and exits with code 2. `--help` and `--version` print and exit 0.
//!
//! Each subcommand lives in its own module with an `Args` struct (clap derive) and a
//! `run(&Args) -> Result<String, String>` that returns the text for stdout or the
//! one-line error message; adding a subcommand means one module, one `Command` variant
//! and one match arm.
#![forbid(unsafe_code)]

mod budget;
mod compare;
mod converge;
mod estimators;
mod eval;
mod image;
mod output;
mod patch;
mod study_args;

use clap::error::ErrorKind;
use clap::{CommandFactory, Parser, Subcommand};
use std::process::ExitCode;

/// Exact solid angles and irradiance of scene files, and spherical patches.
#[derive(Debug, Parser)]
#[command(name = "steradian", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Solid angle and irradiance of every emitter and of the sky of a scene file.
    Eval(eval::Args),
    /// Exact and approximate area of the spherical patch θ ∈ [θ0, θ0+dθ], φ ∈ [φ0, φ0+dφ].
    Patch(patch::Args),
    /// Convergence of one estimator of the scene's irradiance as N doubles.
    Converge(converge::Args),
    /// Speed against accuracy of every applicable estimator and point set.
    Compare(compare::Args),
    /// The irradiance over a floor of receivers as an OpenEXR image, exact or by an estimator.
    Image(image::Args),
    /// The estimators, one line each.
    Estimators(estimators::Args),
}

impl Command {
    fn run(&self) -> Result<String, String> {
        match self {
            Self::Eval(args) => eval::run(args),
            Self::Patch(args) => patch::run(args),
            Self::Converge(args) => converge::run(args),
            Self::Compare(args) => compare::run(args),
            Self::Image(args) => image::run(args),
            Self::Estimators(args) => estimators::run(args),
        }
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            // Help and version go to stdout with exit code 0.
            return match e.print() {
                Ok(()) => ExitCode::SUCCESS,
                Err(_) => ExitCode::from(output::EXIT_ERROR),
            };
        }
        Err(e) if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let names: Vec<String> = Cli::command()
                .get_subcommands()
                .map(|c| c.get_name().to_string())
                .filter(|n| n != "help")
                .collect();
            return output::fail(&format!(
                "a subcommand is required ({}); try 'steradian --help'",
                names.join(", ")
            ));
        }
        Err(e) => return output::fail(&output::clap_message(&e.render().to_string())),
    };
    match cli.command.run() {
        Ok(text) => output::succeed(&text),
        Err(message) => output::fail(&message),
    }
}
