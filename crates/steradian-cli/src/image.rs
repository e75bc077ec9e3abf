//! `steradian image`: the irradiance over a floor of receivers as an OpenEXR float image,
//! exactly or by a Monte Carlo estimator with `--spp` samples per pixel.

use crate::output::{self, Table, json, num};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;
use steradian::DVec3;
use steradian::estimate::estimators::EstimatorKind;
use steradian::picture::{self, Floor, Image};
use steradian::scene::Scene;

/// Arguments of `steradian image`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scene file (its receiver is ignored: every pixel is a receiver).
    scene: PathBuf,
    /// The floor: its corner and two edges, each written x,y,z (`--floor -2,-2,0 4,0,0
    /// 0,4,0`); pixel (i, j) faces edge1 × edge2.
    #[arg(
        long,
        num_args = 3,
        value_names = ["CORNER", "EDGE1", "EDGE2"],
        allow_hyphen_values = true,
        required = true
    )]
    floor: Vec<String>,
    /// Image size WxH in pixels, each in 1..=4096 (columns along edge1, rows along edge2).
    #[arg(long, allow_hyphen_values = true)]
    size: String,
    /// A Monte Carlo estimator (the names of `steradian estimators`); exact image without.
    #[arg(long)]
    estimator: Option<String>,
    /// Samples per pixel with --estimator (default 16), in 1..=65536.
    #[arg(long, allow_negative_numbers = true)]
    spp: Option<i64>,
    /// Seed of the random points with --estimator (default 1); pixel k uses run k.
    #[arg(long, allow_negative_numbers = true)]
    seed: Option<u64>,
    /// The output file: an OpenEXR image (`.exr`) with one f32 channel "Y", W/m^2.
    #[arg(long)]
    out: PathBuf,
    /// One JSON object (keys `width`, `height`, `min`, `mean`, `max`, `out`,
    /// `estimator`, `spp`, `seconds`) instead of a table.
    #[arg(long)]
    json: bool,
}

/// Default samples per pixel.
const DEFAULT_SPP: i64 = 16;

/// Default seed (as `converge` and `compare`).
const DEFAULT_SEED: u64 = 1;

#[derive(Serialize)]
struct ImageJson<'a> {
    width: usize,
    height: usize,
    min: f64,
    mean: f64,
    max: f64,
    out: &'a str,
    estimator: Option<&'a str>,
    spp: Option<u32>,
    seconds: f64,
}

/// A vector written `x,y,z`.
fn vector(text: &str) -> Result<DVec3, String> {
    let parts: Vec<&str> = text.split(',').collect();
    let bad = || format!("--floor: expected three vectors x,y,z (got \"{text}\")");
    if parts.len() != 3 {
        return Err(bad());
    }
    let mut v = [0.0; 3];
    for (x, p) in v.iter_mut().zip(&parts) {
        *x = p.trim().parse::<f64>().map_err(|_| bad())?;
    }
    Ok(DVec3::from_array(v))
}

/// `WxH` as two whole numbers; the range is checked by the core.
fn size(text: &str) -> Result<(usize, usize), String> {
    let bad = || {
        format!(
            "--size: expected WxH in whole pixels, e.g. 512x512, each in 1..={} (got \"{text}\")",
            picture::MAX_SIDE
        )
    };
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let side = |s: &str| -> Result<usize, String> {
        if s.is_empty() || !s.bytes().all(|b| b.is_ascii_digit()) {
            return Err(bad());
        }
        // Digits only: a parse failure is an overflow, far beyond the limit.
        s.parse::<usize>().map_err(|_| {
            format!(
                "--size: {s} pixels is more than {} (got \"{text}\")",
                picture::MAX_SIDE
            )
        })
    };
    Ok((side(w)?, side(h)?))
}

/// The one-line message of a core error, with the core's field names written as this
/// command's flags.
fn core_error(e: &steradian::Error) -> String {
    let field = e.field();
    if field.starts_with("floor") {
        format!("--floor: {e}")
    } else if field == "width" || field == "height" {
        format!("--size: {e}")
    } else if field == "spp" {
        format!("--{e}")
    } else {
        output::study_error(e)
    }
}

/// Refuses an output path that cannot be written as asked: not `.exr`, or in a folder
/// that does not exist.
fn check_out(out: &Path) -> Result<(), String> {
    let exr = out
        .extension()
        .is_some_and(|x| x.eq_ignore_ascii_case("exr"));
    if !exr {
        return Err(format!(
            "--out: only OpenEXR images are written: the file name must end in .exr (got \"{}\")",
            out.display()
        ));
    }
    let folder = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !folder.is_dir() {
        return Err(format!(
            "--out: folder \"{}\" does not exist",
            folder.display()
        ));
    }
    Ok(())
}

/// Writes `image` to `out` as one f32 channel "Y": file row y is image row j = y.
fn write_exr(image: &Image, out: &Path) -> Result<(), String> {
    use exr::prelude::{Image as ExrImage, SpecificChannels, WritableImage as _};
    if let Some(x) = image
        .values
        .iter()
        .find(|x| !(x.abs() <= f64::from(f32::MAX)))
    {
        return Err(format!(
            "--out: irradiance {x} W/m^2 does not fit an f32 image"
        ));
    }
    let w = image.width;
    let channels = SpecificChannels::build()
        .with_channel("Y")
        .with_pixel_fn(|p: exr::math::Vec2<usize>| (image.values[p.y() * w + p.x()] as f32,));
    ExrImage::from_channels((image.width, image.height), channels)
        .write()
        .to_file(out)
        .map_err(|e| format!("--out: {}: {e}", out.display()))
}

/// Runs `steradian image`.
pub fn run(args: &Args) -> Result<String, String> {
    let [corner, edge1, edge2] = args.floor.as_slice() else {
        return Err("--floor: expected three vectors x,y,z: CORNER EDGE1 EDGE2".into());
    };
    let (c, e1, e2) = (vector(corner)?, vector(edge1)?, vector(edge2)?);
    let (width, height) = size(&args.size)?;
    let sampling = match &args.estimator {
        Some(name) => {
            let kind = EstimatorKind::from_name(name).map_err(|e| output::study_error(&e))?;
            let spp = args.spp.unwrap_or(DEFAULT_SPP);
            let spp = u32::try_from(spp)
                .ok()
                .filter(|s| (1..=picture::MAX_SPP).contains(s))
                .ok_or_else(|| {
                    format!(
                        "--spp: must be in 1..={} samples per pixel (got {spp})",
                        picture::MAX_SPP
                    )
                })?;
            Some((kind, spp, args.seed.unwrap_or(DEFAULT_SEED)))
        }
        None if args.spp.is_some() => {
            return Err(
                "--spp: samples per pixel need --estimator NAME (the exact image takes none)"
                    .into(),
            );
        }
        None if args.seed.is_some() => {
            return Err(
                "--seed: a seed needs --estimator NAME (the exact image takes none)".into(),
            );
        }
        None => None,
    };
    let floor = Floor::new(c, e1, e2).map_err(|e| core_error(&e))?;
    check_out(&args.out)?;
    let scene = Scene::from_path(&args.scene).map_err(|e| e.to_string())?;
    let start = Instant::now();
    let image = match sampling {
        None => picture::exact_image(&scene, &floor, width, height),
        Some((kind, spp, seed)) => {
            picture::estimate_image(&scene, &floor, width, height, kind, spp, seed)
        }
    }
    .map_err(|e| core_error(&e))?;
    let seconds = start.elapsed().as_secs_f64();
    write_exr(&image, &args.out)?;
    let out = args.out.to_string_lossy();
    if args.json {
        return json(&ImageJson {
            width,
            height,
            min: image.min(),
            mean: image.mean(),
            max: image.max(),
            out: &out,
            estimator: sampling.map(|(k, _, _)| k.name()),
            spp: sampling.map(|(_, s, _)| s),
            seconds,
        });
    }
    let mut t = Table::new();
    t.row(["size".to_string(), format!("{width}x{height}")]);
    t.row(["pixels".to_string(), (width * height).to_string()]);
    let method = sampling.map_or_else(
        || "exact".to_string(),
        |(k, spp, seed)| format!("{} ({spp} spp, seed {seed})", k.name()),
    );
    t.row(["method".to_string(), method]);
    t.row(["min E".to_string(), format!("{} W/m^2", num(image.min()))]);
    t.row(["mean E".to_string(), format!("{} W/m^2", num(image.mean()))]);
    t.row(["max E".to_string(), format!("{} W/m^2", num(image.max()))]);
    t.row(["seconds".to_string(), format!("{seconds:.3}")]);
    t.row(["out".to_string(), out.into_owned()]);
    Ok(t.render())
}
