//! Conversions at the C boundary: integer components to float (OpenGL 1.5 table 2.9), float
//! to integer for glGetIntegerv (section 6.1.2), and checked reads of small C arrays.

/// Reads N values from a C pointer; `None` for NULL.
///
/// # Safety
/// A non-null `p` must point to N readable values of T, as the GL command's contract says.
pub unsafe fn read_array<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the caller passes a pointer to N values, which the GL command requires; unaligned
    // reads are used because C callers may pass packed data.
    Some(core::array::from_fn(|i| unsafe { p.add(i).read_unaligned() }))
}

/// The most values [`read_vec`] copies out of one C array: a larger count is not a size any GL
/// command needs, so it is refused rather than allocated.
pub const MAX_READ_VALUES: usize = 1 << 24;

/// Reads `n` values from a C pointer into a Vec; `None` for NULL, more than
/// [`MAX_READ_VALUES`] values, or memory for them that cannot be had (the reservation is
/// fallible: an infallible one would abort the process).
///
/// # Safety
/// A non-null `p` must point to n readable values of T.
pub unsafe fn read_vec<T: Copy>(p: *const T, n: usize) -> Option<Vec<T>> {
    if p.is_null() || n > MAX_READ_VALUES {
        return None;
    }
    let mut v = Vec::new();
    v.try_reserve_exact(n).ok()?;
    // SAFETY: as for read_array.
    v.extend((0..n).map(|i| unsafe { p.add(i).read_unaligned() }));
    Some(v)
}

/// Writes values to a C pointer; nothing for NULL.
///
/// # Safety
/// A non-null `p` must point to room for `vals.len()` values of T.
pub unsafe fn write_array<T: Copy>(p: *mut T, vals: &[T]) {
    if p.is_null() {
        return;
    }
    for (i, v) in vals.iter().enumerate() {
        // SAFETY: the caller's buffer holds as many values as the query returns.
        unsafe { p.add(i).write_unaligned(*v) };
    }
}

/// A component type and how it becomes a colour component (table 2.9).
pub trait Component: Copy {
    /// As a normalized colour: unsigned c/(2^b − 1), signed (2c + 1)/(2^b − 1).
    fn norm(self) -> f32;
    /// As a plain number (coordinates, normals from float/int commands).
    fn num(self) -> f32;
}

impl Component for u8 {
    fn norm(self) -> f32 {
        self as f32 / 255.0
    }
    fn num(self) -> f32 {
        self as f32
    }
}
impl Component for i8 {
    fn norm(self) -> f32 {
        (2.0 * self as f32 + 1.0) / 255.0
    }
    fn num(self) -> f32 {
        self as f32
    }
}
impl Component for u16 {
    fn norm(self) -> f32 {
        self as f32 / 65535.0
    }
    fn num(self) -> f32 {
        self as f32
    }
}
impl Component for i16 {
    fn norm(self) -> f32 {
        (2.0 * self as f32 + 1.0) / 65535.0
    }
    fn num(self) -> f32 {
        self as f32
    }
}
impl Component for u32 {
    fn norm(self) -> f32 {
        (self as f64 / 4294967295.0) as f32
    }
    fn num(self) -> f32 {
        self as f32
    }
}
impl Component for i32 {
    fn norm(self) -> f32 {
        ((2.0 * self as f64 + 1.0) / 4294967295.0) as f32
    }
    fn num(self) -> f32 {
        self as f32
    }
}
impl Component for f32 {
    fn norm(self) -> f32 {
        self
    }
    fn num(self) -> f32 {
        self
    }
}
impl Component for f64 {
    fn norm(self) -> f32 {
        self as f32
    }
    fn num(self) -> f32 {
        self as f32
    }
}

/// A float state value as glGetIntegerv returns it: rounded to the nearest integer.
pub fn float_to_int(v: f32) -> i32 {
    if v.is_nan() {
        0
    } else {
        v.round().clamp(i32::MIN as f32, i32::MAX as f32) as i32
    }
}

/// A colour component as glGetIntegerv returns it: linearly mapped so 1.0 is the largest
/// integer and -1.0 the smallest (section 6.1.2).
pub fn color_to_int(v: f32) -> i32 {
    let v = v.clamp(-1.0, 1.0) as f64;
    ((v * 4294967295.0 - 1.0) / 2.0).round() as i32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_2_9_conversions() {
        assert_eq!(255u8.norm(), 1.0);
        assert_eq!(0u8.norm(), 0.0);
        assert_eq!(127i8.norm(), 1.0);
        assert_eq!((-128i8).norm(), -1.0);
        assert_eq!(65535u16.norm(), 1.0);
        assert_eq!(i32::MAX.norm(), 1.0);
        assert_eq!(color_to_int(1.0), i32::MAX);
        assert_eq!(color_to_int(-1.0), i32::MIN);
        assert_eq!(float_to_int(2.5), 3);
    }

    #[test]
    fn read_vec_refuses_null_and_absurd_counts_before_reading() {
        let vals = [1u32, 2, 3];
        // SAFETY: `vals` holds 3 values; the other calls read nothing (NULL, or a count over
        // MAX_READ_VALUES that is refused before any read or allocation).
        unsafe {
            assert_eq!(read_vec(vals.as_ptr(), 3), Some(vec![1, 2, 3]));
            assert_eq!(read_vec(vals.as_ptr(), 0), Some(vec![]));
            assert_eq!(read_vec(std::ptr::null::<u32>(), 3), None);
            assert_eq!(read_vec(vals.as_ptr(), MAX_READ_VALUES + 1), None);
            assert_eq!(read_vec(vals.as_ptr(), usize::MAX), None);
        }
    }
}
