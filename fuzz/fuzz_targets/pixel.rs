//! libFuzzer entry for the `pixel` target: the checks live in `luz_fuzz::pixel`, shared with the
//! replay test (tests/replay.rs).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| luz_fuzz::pixel::run(data));
