//! libFuzzer entry for the `teximage` target: the checks live in `luz_fuzz::teximage`, shared with the
//! replay test (tests/replay.rs).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| luz_fuzz::teximage::run(data));
