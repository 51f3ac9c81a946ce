//! Zeroed byte storage that fails instead of aborting, and costs no memory until it is written.
//!
//! In: a byte count from the program (glBufferData with NULL data). Out: `Some` vector of that
//! many zero bytes, or `None` when the allocator refuses (the caller reports GL_OUT_OF_MEMORY).
//! The bytes come from the allocator's zeroed allocation (calloc), which takes fresh pages from
//! the system already zero, so a large buffer the program never writes is not resident; a
//! `Vec::resize(n, 0)` would write every page. This is the one place the engine's crates need
//! `unsafe` for it, so the engine (`#![forbid(unsafe_code)]`) stays free of it.

use std::alloc::{alloc_zeroed, Layout};

/// `n` zero bytes, or `None` when they cannot be had.
pub fn try_zeroed_bytes(n: usize) -> Option<Vec<u8>> {
    if n == 0 {
        return Some(Vec::new());
    }
    let layout = Layout::array::<u8>(n).ok()?;
    // SAFETY: `layout` has a non-zero size (n > 0), as alloc_zeroed requires.
    let p = unsafe { alloc_zeroed(layout) };
    if p.is_null() {
        return None;
    }
    // SAFETY: `p` was allocated by the global allocator with the layout of n u8s (align 1), which
    // is the layout a Vec<u8> of capacity n deallocates with; all n bytes are initialised (zero).
    Some(unsafe { Vec::from_raw_parts(p, n, n) })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zeroed_bytes_are_zero_and_absurd_sizes_fail() {
        let v = try_zeroed_bytes(1 << 20).unwrap();
        assert_eq!(v.len(), 1 << 20);
        assert!(v.iter().all(|&b| b == 0));
        assert!(try_zeroed_bytes(0).unwrap().is_empty());
        assert!(try_zeroed_bytes(usize::MAX).is_none());
        // black_box: the optimiser may otherwise remove an allocation that is only tested and
        // dropped, and take it as having succeeded.
        let huge = std::hint::black_box(try_zeroed_bytes(std::hint::black_box(isize::MAX as usize)));
        assert!(huge.is_none());
    }
}
