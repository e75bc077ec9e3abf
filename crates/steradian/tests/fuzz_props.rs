//! The fuzz targets of `fuzz/` as property tests on the stable toolchain: hostile f64
//! strategies (NaN, ±∞, subnormals, ±1e±300, zeros, collinear and degenerate shapes
//! built by the drivers) and TOML-ish text through the same three drivers. A panic in
//! the core or a non-finite value returned without an error fails the test.
//!
//! `cargo test` runs 256 cases per target; set `STERADIAN_FUZZ_CASES=1000000` for a
//! long run.

#![allow(clippy::unwrap_used)]

mod fuzz_common;

use fuzz_common::{SPECIALS, Tape};
use proptest::prelude::*;

fn cases() -> u32 {
    std::env::var("STERADIAN_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(256)
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: cases(),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// One hostile f64: a special value, any bit pattern, a subnormal, a moderate value
/// or a moderate value scaled by 10^k, k in −300..300.
fn hostile_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => prop::sample::select(SPECIALS.to_vec()),
        1 => any::<u64>().prop_map(f64::from_bits),
        1 => (1u64..(1 << 52)).prop_map(f64::from_bits),
        4 => -4.0..4.0f64,
        2 => (-4.0..4.0f64, -30i32..30).prop_map(|(x, k)| x * 10f64.powi(10 * k)),
    ]
}

fn tape() -> impl Strategy<Value = Tape> {
    (
        prop::collection::vec(hostile_f64(), 0..96),
        prop::collection::vec(any::<u8>(), 0..48),
    )
        .prop_map(|(v, p)| Tape::new(v, p))
}

/// A number as TOML source: decimal, exponent, integer, special or garbage.
fn toml_number() -> impl Strategy<Value = String> {
    prop_oneof![
        hostile_f64().prop_map(|x| format!("{x:?}")),
        prop::sample::select(vec![
            "nan", "inf", "-inf", "+inf", "1e400", "-1e-400", "0", "-0", "1", "\"1\"", "true",
            "[]", "1_000", "0x10", "1.", ".5",
        ])
        .prop_map(str::to_string),
        any::<i64>().prop_map(|i| i.to_string()),
    ]
}

fn toml_vec() -> impl Strategy<Value = String> {
    prop::collection::vec(toml_number(), 0..5).prop_map(|v| format!("[{}]", v.join(", ")))
}

/// A scene-like text: valid structure with hostile values, random keys and shapes, and
/// sometimes a byte-level mutation.
fn toml_scene() -> impl Strategy<Value = String> {
    let key = prop::sample::select(vec![
        "point",
        "normal",
        "vertices",
        "corner",
        "edges",
        "center",
        "radius",
        "radiance",
        "two_sided",
        "model",
        "half_angle",
        "shape",
        "title",
        "colour",
    ]);
    let value = prop_oneof![
        toml_number(),
        toml_vec(),
        prop::collection::vec(toml_vec(), 0..7).prop_map(|v| format!("[{}]", v.join(", "))),
        prop::sample::select(vec![
            "\"triangle\"",
            "\"polygon\"",
            "\"rectangle\"",
            "\"disk\"",
            "\"sphere\"",
            "\"uniform\"",
            "\"cos_theta\"",
            "\"cap\"",
            "\"cube\"",
            "true",
            "{}",
        ])
        .prop_map(str::to_string),
    ];
    let table = prop::sample::select(vec!["[receiver]", "[sky]", "[[emitter]]", "[extra]"]);
    let line = prop_oneof![
        1 => table.prop_map(str::to_string),
        4 => (key, value).prop_map(|(k, v)| format!("{k} = {v}")),
    ];
    (
        prop::collection::vec(line, 0..24),
        any::<bool>(),
        prop::collection::vec(any::<u8>(), 0..8),
        any::<u16>(),
    )
        .prop_map(|(lines, head, junk, at)| {
            let mut s = String::new();
            if head {
                s.push_str("[receiver]\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n");
            }
            s.push_str(&lines.join("\n"));
            if !junk.is_empty() && !s.is_empty() {
                let i = usize::from(at) % s.len();
                if s.is_char_boundary(i) {
                    s.insert_str(i, &String::from_utf8_lossy(&junk));
                }
            }
            s
        })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn geometry_never_panics_nor_returns_non_finite(mut t in tape()) {
        fuzz_common::geometry(&mut t);
    }

    #[test]
    fn sampling_never_panics_nor_returns_non_finite(mut t in tape()) {
        fuzz_common::sampling(&mut t);
    }

    #[test]
    fn scene_parser_never_panics_nor_returns_non_finite(
        text in toml_scene(),
        picks in prop::collection::vec(any::<u8>(), 0..16),
    ) {
        fuzz_common::scene_text(&text, &picks);
    }

    #[test]
    fn scene_parser_survives_arbitrary_bytes(bytes in prop::collection::vec(any::<u8>(), 0..256)) {
        fuzz_common::scene_text(&String::from_utf8_lossy(&bytes), &bytes);
    }
}

#[test]
fn every_preset_passes_the_parser_driver() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../assets/scenes");
    let mut n = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let text = std::fs::read_to_string(&path).unwrap();
            assert!(
                steradian::scene::Scene::from_toml_str(&text).is_ok(),
                "{} does not parse",
                path.display()
            );
            fuzz_common::scene_text(&text, &[7, 200, 13, 99]);
            n += 1;
        }
    }
    assert!(n >= 10, "found only {n} presets");
}

/// The minimal tapes proptest shrank the sampling findings to (TESTING.md 14, 16, 17,
/// 18, 19, 21–24), replayed through the driver.
#[test]
#[allow(clippy::too_many_lines)] // one literal tape per finding
fn sampling_findings_stay_fixed() {
    let z = |n: usize| vec![0.0; n];
    let tapes: Vec<(Vec<f64>, Vec<u8>)> = vec![
        // 14: polygon sampler direction of length 1 − 9e-9.
        (
            vec![0.717_651_359_842_169_7, 2.563_672_661_760_400_7],
            vec![6, 5, 5, 0, 191, 100, 4, 123, 18],
        ),
        // 16: a NaN receiver point given to the infallible area-pdf conversion.
        (
            [
                z(13),
                vec![
                    f64::MIN_POSITIVE,
                    f64::MIN_POSITIVE,
                    f64::MIN_POSITIVE,
                    5e-324,
                    5.435_595_662_029_880_4e-151,
                    5e-324,
                    3.384_587_243_471_429,
                    f64::NAN,
                    0.0,
                    0.0,
                ],
            ]
            .concat(),
            vec![12, 0, 0, 133, 132, 122, 42],
        ),
        // 17: P within 1e-323 of a triangle's vertex, NaN samples.
        (
            [
                z(13),
                vec![
                    5e-324,
                    0.642_494_298_622_418_9,
                    0.0,
                    f64::MIN_POSITIVE,
                    5e-324,
                    0.0,
                    -2.153_289_037_672_961,
                    5e-324,
                    5e-324,
                    1.0,
                    -1e-323,
                    0.0,
                    0.0,
                    f64::MIN_POSITIVE,
                    0.0,
                ],
            ]
            .concat(),
            vec![72, 0, 0, 83, 110, 27, 214],
        ),
        // 18: a disk sample 4e-158 from the receiver, G = 1/R² beyond f64::MAX.
        (
            [
                z(13),
                vec![
                    -3.040_799_723_395_669_4,
                    0.565_415_244_874_385_3,
                    0.0,
                    1.925_277_255_904_547_7,
                    0.0,
                    3.629_528_381_046_982e80,
                    1e-77,
                ],
            ]
            .concat(),
            vec![6, 30, 0, 5, 78, 1],
        ),
        // 19: C′ exactly opposite B in the spherical-triangle map, a direction of length 0.5.
        (
            [
                z(22),
                vec![-1.088_499_686_299_881_6e16, 0.0, 1.299_094_244_509_090_7],
            ]
            .concat(),
            vec![14, 58, 249, 11, 110, 40, 129, 92],
        ),
        // 21: a spherical-rectangle direction normalised from a vector of size ~1e-160.
        (
            [
                z(14),
                vec![
                    5e-324,
                    -0.0,
                    0.0,
                    -2.514_984_237_669_030_3,
                    -3.541_366_847_489_792_6,
                    0.0,
                    1e-160,
                ],
            ]
            .concat(),
            vec![162, 2, 70, 104, 152, 22, 183],
        ),
        // 22: the same rectangle seen from 1e160 away: x_u² + z₀² overflowed, NaN points.
        (
            [
                z(14),
                vec![
                    5e-324,
                    -0.0,
                    0.0,
                    -2.514_984_237_669_030_3,
                    -3.541_366_847_489_792_6,
                    0.0,
                    1e160,
                ],
            ]
            .concat(),
            vec![162, 0, 0, 104, 152, 22, 57],
        ),
        // 23: the inverse at a direction along an edge line of the rectangle, 0/0.
        (
            vec![
                0.0,
                0.973_457_955_846_846,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                0.0,
                2.283_333_603_118_804_5,
                0.0,
                5e-324,
                -3.304_988_662_787_590_4,
                2.499_991_743_884_35e-240,
                -3.179_317_131_909_615,
                1.964_986_800_410_561_3,
            ],
            vec![20, 0, 1, 0, 12, 34, 31, 37, 0],
        ),
        // 24: P at distance 1 from a vertex of a triangle of size 6e20: the edge form of
        // B − A cancelled from 1e21, a direction of length 4e9.
        (
            [
                vec![0.0, -2.833_724_158_877_544_6],
                z(11),
                vec![
                    -2.349_496_925_057_124,
                    0.0,
                    f64::MIN_POSITIVE,
                    0.0,
                    5e-324,
                    -2.553_175_133_110_551_5e20,
                    -1.581_573_805_666_019_1,
                    -0.519_667_372_634_061_4,
                    5e-324,
                    0.0,
                    1.0,
                ],
            ]
            .concat(),
            vec![30, 0, 1, 66, 15, 183, 99, 2],
        ),
        // 25: polygon ~8e39 across seen from nearly its plane, a direction of length
        // 1 + 2e-8.
        (
            [
                vec![2.0],
                z(14),
                vec![
                    -7.765_868_045_275_928e39,
                    0.0,
                    -0.0,
                    1.858_005_167_230_922_1,
                    1e-8,
                ],
            ]
            .concat(),
            vec![104, 130, 85, 14, 181, 0, 101, 38, 159, 170, 56],
        ),
    ];
    for (vals, picks) in tapes {
        fuzz_common::sampling(&mut Tape::new(vals, picks));
    }
}

/// The libFuzzer inputs kept in `fuzz/findings/` (TESTING.md 22, 26–29: the
/// spherical-rectangle NaN, an infinite `area` sample for a receiver within 1e-154 of a
/// sampled point, spherical-triangle directions off unit length) replayed through the
/// same driver; `fuzz/findings/open/` holds the inputs of findings not fixed yet.
#[test]
fn libfuzzer_findings_stay_fixed() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/findings");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).expect("fuzz/findings") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            continue; // fuzz/findings/open: inputs of findings not fixed yet
        }
        let name = path
            .file_name()
            .and_then(|s| s.to_str())
            .unwrap_or_default()
            .to_owned();
        let data = std::fs::read(&path).expect("finding");
        if name.starts_with("sampling-") {
            fuzz_common::sampling(&mut Tape::from_bytes(&data));
        } else if name.starts_with("geometry-") {
            fuzz_common::geometry(&mut Tape::from_bytes(&data));
        } else {
            continue;
        }
        n += 1;
    }
    assert!(n >= 5, "the kept findings were replayed ({n})");
}
