//! Arbitrary bytes as a scene file: `Scene::from_toml_str` must answer Ok or a typed
//! error; an accepted scene must evaluate to finite numbers (or a typed error), round
//! trip through `to_toml_string` and give finite estimator samples.
#![no_main]

#[path = "../../crates/steradian/tests/fuzz_common/mod.rs"]
mod fuzz_common;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    // The last bytes (after a NUL, if any) drive the estimator samples.
    let (text, picks) = match data.iter().position(|b| *b == 0) {
        Some(i) => (&data[..i], &data[i + 1..]),
        None => (data, &[][..]),
    };
    if let Ok(text) = std::str::from_utf8(text) {
        fuzz_common::scene_text(text, picks);
    }
});
