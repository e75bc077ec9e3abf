//! Hostile shapes, points and sample coordinates through every sampler's
//! sample / pdf / invert and every estimator's samples on small scenes.
#![no_main]

#[path = "../../crates/steradian/tests/fuzz_common/mod.rs"]
mod fuzz_common;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    fuzz_common::sampling(&mut fuzz_common::Tape::from_bytes(data));
});
