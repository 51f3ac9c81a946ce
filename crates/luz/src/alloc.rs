//! Fallible growth of buffers whose size comes from the program (issue 12): Rust aborts the
//! process when an allocation fails, so every buffer that a command's arguments can make large
//! grows through these helpers, and a failure is GL_OUT_OF_MEMORY (section 2.5) instead.
//!
//! In: a vector and the number of elements to add, or the values to copy. Out: `Ok` with room
//! for them (or the copy), or `Err(OutOfMemory)` with the vector unchanged.

use luz_core::{GlError, GlResult};

/// Makes room for `additional` more elements in `v` (amortized, as `Vec::reserve`).
#[inline]
pub fn reserve<T>(v: &mut Vec<T>, additional: usize) -> GlResult {
    v.try_reserve(additional).map_err(|_| GlError::OutOfMemory)
}

/// Appends `value`, or returns GL_OUT_OF_MEMORY with `v` unchanged.
#[inline]
pub fn push<T>(v: &mut Vec<T>, value: T) -> GlResult {
    reserve(v, 1)?;
    v.push(value);
    Ok(())
}

/// `n` copies of `value` in a new vector, or GL_OUT_OF_MEMORY.
pub fn filled<T: Clone>(value: T, n: usize) -> GlResult<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| GlError::OutOfMemory)?;
    v.resize(n, value);
    Ok(v)
}

/// A copy of `src` in a new vector, or GL_OUT_OF_MEMORY.
pub fn copied<T: Clone>(src: &[T]) -> GlResult<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(src.len()).map_err(|_| GlError::OutOfMemory)?;
    v.extend_from_slice(src);
    Ok(v)
}
