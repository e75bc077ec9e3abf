//! `steradian`: the command-line face of the steradian core.
//!
//! ```text
//! steradian eval SCENE.toml [--json]
//! steradian patch --theta0 T --dtheta DT --phi0 P --dphi DP [--json]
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

mod eval;
mod output;
mod patch;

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
}

impl Command {
    fn run(&self) -> Result<String, String> {
        match self {
            Self::Eval(args) => eval::run(args),
            Self::Patch(args) => patch::run(args),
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
