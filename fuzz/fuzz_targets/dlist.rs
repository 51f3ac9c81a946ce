//! libFuzzer entry for the `dlist` target: the checks live in `luz_fuzz::dlist`, shared with the
//! replay test (tests/replay.rs).
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| luz_fuzz::dlist::run(data));
