//! `steradian patch`: the spherical (θ, φ) patch of the lecture's Fig. 5.

use crate::output::{Table, json, num};
use serde::Serialize;
use steradian::Error;
use steradian::patch::spherical_patch;

/// Arguments of `steradian patch` (angles in radians).
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Polar angle θ0 of the patch's upper edge, in [0, π] (radians from +Z).
    #[arg(long, allow_negative_numbers = true)]
    theta0: f64,
    /// Polar extent dθ > 0, with θ0 + dθ ≤ π (radians).
    #[arg(long, allow_negative_numbers = true)]
    dtheta: f64,
    /// Azimuth φ0 of the patch's first edge (radians; the area does not depend on it).
    #[arg(long, allow_negative_numbers = true)]
    phi0: f64,
    /// Azimuthal extent dφ in (0, 2π] (radians).
    #[arg(long, allow_negative_numbers = true)]
    dphi: f64,
    /// Print one JSON object (keys `exact`, `approx`, `rel_error`, `h`, `w`) instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct PatchJson {
    exact: f64,
    approx: f64,
    rel_error: f64,
    h: f64,
    w: f64,
}

/// Names a core error by its command-line argument (`--theta0: must be in [0, pi]`).
fn as_argument(e: &Error) -> String {
    match e {
        Error::Invalid { field, reason } => format!("--{field}: {reason}"),
        other => other.to_string(),
    }
}

/// Runs `steradian patch`: the text for stdout, or the one-line error message.
pub fn run(args: &Args) -> Result<String, String> {
    let p = spherical_patch(args.theta0, args.dtheta, args.phi0, args.dphi)
        .map_err(|e| as_argument(&e))?;
    if args.json {
        return json(&PatchJson {
            exact: p.exact,
            approx: p.approx,
            rel_error: p.rel_error,
            h: p.h,
            w: p.w,
        });
    }
    let mut t = Table::new();
    t.row(["quantity", "value", "unit", "formula"]);
    t.row([
        "exact".into(),
        num(p.exact),
        "sr".into(),
        "dφ (cos θ0 − cos(θ0+dθ)) = 2 dφ sin(θ0+dθ/2) sin(dθ/2)".to_string(),
    ]);
    t.row([
        "approx".into(),
        num(p.approx),
        "sr".into(),
        "sin θ0 · dθ · dφ = h · w".to_string(),
    ]);
    t.row([
        "rel_error".into(),
        num(p.rel_error),
        String::new(),
        "(approx − exact) / exact".to_string(),
    ]);
    t.row(["h".into(), num(p.h), "rad".into(), "dθ".to_string()]);
    t.row([
        "w".into(),
        num(p.w),
        "rad".into(),
        "sin θ0 · dφ".to_string(),
    ]);
    Ok(t.render())
}
