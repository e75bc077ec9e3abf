//! Hostile f64 inputs (NaN, ±inf, subnormals, 1e±300, degenerate shapes) through every
//! shape constructor, solid-angle, radiometry, patch and plane-angle function.
#![no_main]

#[path = "../../crates/steradian/tests/fuzz_common/mod.rs"]
mod fuzz_common;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    fuzz_common::geometry(&mut fuzz_common::Tape::from_bytes(data));
});
