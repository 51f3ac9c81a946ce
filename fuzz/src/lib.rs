//! luz-fuzz: coverage-guided fuzz targets for the parts of luz that parse untrusted bytes.
//!
//! In: one byte string per run, from libFuzzer (fuzz_targets/*.rs) or from the committed seed and
//! regression files (tests/replay.rs). Out: nothing; a run panics when a property fails.
//!
//! - [`pixel`]: luz-pixel's unpack, pack and pixel transfer for every format and type under a random
//!   pixel store, against an independent size oracle, with round trips where the format is lossless.
//! - [`dlist`]: display-list compilation and replay through the `luz` engine API, nested lists
//!   interleaved with vertex, colour, matrix, texture, enable and draw commands.
//! - [`teximage`]: glTexImage/glTexSubImage/glCopyTexImage/glGetTexImage and mipmap generation with
//!   random targets, levels, formats, sizes and bytes, then a textured draw.
//!
//! Invariant: every target decodes any byte string (a short input reads zeros), so every input is a
//! run; each run is bounded in work (small sizes, bounded list nesting fan-out).

pub mod dlist;
pub mod input;
pub mod pixel;
pub mod teximage;
