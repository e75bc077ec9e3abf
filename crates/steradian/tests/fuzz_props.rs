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
