//! Depth images against a fixed-point depth buffer, converted exactly (OpenGL 1.5 section 2.14.9
//! / table 2.9 for the buffer's m-bit value z, read as z / (2^m - 1); table 4.7 on pack).
//!
//! In: the store, DEPTH_COMPONENT and a type, the image size, and depth-buffer values of
//! `depth_bits` bits (1 to 32). Out: client bytes ([`pack_depth_fixed`]) or buffer values
//! ([`unpack_depth_fixed`]).
//! Why: a 24- or 32-bit depth value does not survive an f32 (24-bit significand), so
//! glReadPixels(DEPTH_COMPONENT, UNSIGNED_INT) through [`crate::pack_depth`] can be off by up to
//! 128. Here every integer conversion is done in exact integer arithmetic: unsigned results are
//! the nearest integer (never a tie, as 2^m - 1 is odd), signed results follow table 4.7 with
//! halves rounded up, as in [`crate::pack_depth`]. FLOAT goes through f64.
//! Pixel transfer (depth scale and bias) is not applied; a caller with a non-identity scale or
//! bias uses the float functions.

use crate::convert::{read_unit, write_unit};
use crate::format::{PixelFormat, PixelType};
use crate::layout::ImageLayout;
use crate::store::PixelStore;
use luz_core::{GlError, GlResult};

fn max_of(bits: u32) -> u128 {
    (1u128 << bits) - 1
}

/// The integer-type width of a plain type and whether it is signed (None for FLOAT).
fn int_type(ty: PixelType) -> Option<(u32, bool)> {
    match ty {
        PixelType::UnsignedByte => Some((8, false)),
        PixelType::Byte => Some((8, true)),
        PixelType::UnsignedShort => Some((16, false)),
        PixelType::Short => Some((16, true)),
        PixelType::UnsignedInt => Some((32, false)),
        PixelType::Int => Some((32, true)),
        _ => None,
    }
}

/// Depth value `z` of `m` bits as a datum of type `ty` (table 4.7), as raw bits of the element.
fn z_to_raw(z: u32, m: u32, ty: PixelType) -> u32 {
    let zmax = max_of(m);
    let z = (z as u128).min(zmax);
    match int_type(ty) {
        // round(z (2^n - 1) / (2^m - 1)) = floor((2 z N + M) / 2M).
        Some((n, false)) => ((2 * z * max_of(n) + zmax) / (2 * zmax)) as u32,
        // floor(((2^n - 1) f - 1) / 2 + 1/2) with f = z / M is floor(z N / 2M), in [0, 2^(n-1) - 1].
        Some((n, true)) => ((z * max_of(n)) / (2 * zmax)) as u32,
        None => ((z as f64 / zmax as f64) as f32).to_bits(),
    }
}

/// The raw element `raw` of type `ty` as a depth value of `m` bits: table 2.9, clamp to [0, 1],
/// then the nearest m-bit value.
fn raw_to_z(raw: u32, m: u32, ty: PixelType) -> u32 {
    let zmax = max_of(m);
    match int_type(ty) {
        // round(c M / N) = floor((2 c M + N) / 2N).
        Some((n, false)) => {
            let nmax = max_of(n);
            ((2 * raw as u128 * zmax + nmax) / (2 * nmax)) as u32
        }
        // f = (2c + 1) / N; negative f clamps to 0; round(f M) = floor((2 (2c + 1) M + N) / 2N).
        Some((n, true)) => {
            let c = ((raw << (32 - n)) as i32 >> (32 - n)) as i128;
            let nmax = max_of(n) as i128;
            let num = 2 * c + 1;
            if num < 0 {
                0
            } else {
                (((2 * num * zmax as i128 + nmax) / (2 * nmax)) as u128).min(zmax) as u32
            }
        }
        None => {
            let f = f32::from_bits(raw) as f64;
            let f = if f > 0.0 { f.min(1.0) } else { 0.0 };
            (f * zmax as f64).round_ties_even() as u32
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn layout_for(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
    depth_bits: u32,
    bytes: usize,
) -> GlResult<ImageLayout> {
    if !(1..=32).contains(&depth_bits) {
        return Err(GlError::InvalidValue);
    }
    if format != PixelFormat::DepthComponent {
        return Err(GlError::InvalidOperation);
    }
    let layout = ImageLayout::new(store, format, ty, w, h, d)?;
    if bytes < layout.end {
        return Err(GlError::InvalidOperation);
    }
    Ok(layout)
}

/// Packs `depth_bits`-bit depth-buffer values into a DEPTH_COMPONENT image. Values above
/// 2^depth_bits - 1 count as that maximum. A `depth_bits` outside 1..=32 is `InvalidValue`; fewer
/// values than pixels or too small a `data` is `InvalidOperation`. On error nothing is written.
#[allow(clippy::too_many_arguments)]
pub fn pack_depth_fixed(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
    depths: &[u32],
    depth_bits: u32,
    data: &mut [u8],
) -> GlResult {
    let layout = layout_for(store, format, ty, w, h, d, depth_bits, data.len())?;
    if depths.len() < layout.pixel_count() {
        return Err(GlError::InvalidOperation);
    }
    if layout.pixel_count() == 0 {
        return Ok(());
    }
    let size = ty.size();
    let mut src = depths.iter();
    for z in 0..layout.depth {
        for y in 0..layout.height {
            let row = layout.row_start(y, z);
            for x in 0..layout.width {
                let v = src.next().copied().unwrap_or(0);
                write_unit(
                    data,
                    row + x * size,
                    size,
                    store.swap_bytes,
                    z_to_raw(v, depth_bits, ty),
                );
            }
        }
    }
    Ok(())
}

/// Unpacks a DEPTH_COMPONENT image to `depth_bits`-bit depth-buffer values (clamped to [0, 1]
/// first, as the final conversion of section 3.6.5 does), replacing `out`. Errors as for
/// [`pack_depth_fixed`]; on error `out` is unchanged.
#[allow(clippy::too_many_arguments)]
pub fn unpack_depth_fixed(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
    data: &[u8],
    depth_bits: u32,
    out: &mut Vec<u32>,
) -> GlResult {
    let layout = layout_for(store, format, ty, w, h, d, depth_bits, data.len())?;
    layout.reserve_values(out)?;
    out.clear();
    if layout.pixel_count() == 0 {
        return Ok(());
    }
    let size = ty.size();
    for z in 0..layout.depth {
        for y in 0..layout.height {
            let row = layout.row_start(y, z);
            out.extend((0..layout.width).map(|x| {
                raw_to_z(
                    read_unit(data, row + x * size, size, store.swap_bytes),
                    depth_bits,
                    ty,
                )
            }));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use PixelFormat::DepthComponent;
    use PixelType::*;

    fn s1() -> PixelStore {
        PixelStore {
            alignment: 1,
            ..PixelStore::default()
        }
    }

    #[test]
    fn z24_to_uint_is_the_exact_nearest_value() {
        // 0x800000 / (2^24 - 1) * (2^32 - 1) = 2^31 + 127.5000076...: 0x8000_0080.
        assert_eq!(z_to_raw(0x80_0000, 24, UnsignedInt), 0x8000_0080);
        assert_eq!(z_to_raw(0xFF_FFFF, 24, UnsignedInt), u32::MAX);
        assert_eq!(z_to_raw(0, 24, UnsignedInt), 0);
        assert_eq!(z_to_raw(1, 24, UnsignedInt), 256);
        // 32 bits to 32 bits is the identity; 16 to 16 as well.
        for z in [
            0,
            1,
            12345,
            0x7FFF_FFFF,
            0x8000_0000,
            u32::MAX - 1,
            u32::MAX,
        ] {
            assert_eq!(z_to_raw(z, 32, UnsignedInt), z);
        }
        assert_eq!(z_to_raw(0x8000, 16, UnsignedShort), 0x8000);
        // 24 bits to 8: 0x808080 / 65793 = 128.00.., and 0x7F7F7F → 127.
        assert_eq!(z_to_raw(0x80_8080, 24, UnsignedByte), 128);
        assert_eq!(z_to_raw(0x7F_7F7F, 24, UnsignedByte), 127);
        // Out-of-range buffer values saturate.
        assert_eq!(z_to_raw(0x100_0000, 24, UnsignedByte), 255);
    }

    #[test]
    fn signed_and_float_pack() {
        assert_eq!(z_to_raw(0xFF_FFFF, 24, Byte), 127);
        assert_eq!(z_to_raw(0, 24, Byte), 0);
        assert_eq!(z_to_raw(0xFF_FFFF, 24, Int), 0x7FFF_FFFF);
        // f = 0.5 exactly is not a 24-bit value; 2^23 / M slightly above 0.5 → (127.5.. - 1)/2 → 63.
        assert_eq!(z_to_raw(0x80_0000, 24, Byte), 63);
        assert_eq!(f32::from_bits(z_to_raw(0xFF_FFFF, 24, Float)), 1.0);
        assert_eq!(
            f32::from_bits(z_to_raw(0x8000, 16, Float)),
            (32768.0f64 / 65535.0) as f32
        );
    }

    #[test]
    fn unpack_conversions() {
        assert_eq!(raw_to_z(u32::MAX, 24, UnsignedInt), 0xFF_FFFF);
        assert_eq!(raw_to_z(0x8000_0080, 24, UnsignedInt), 0x80_0000);
        assert_eq!(raw_to_z(255, 24, UnsignedByte), 0xFF_FFFF);
        assert_eq!(raw_to_z(128, 24, UnsignedByte), 0x80_8080);
        assert_eq!(raw_to_z(0x80, 24, Byte), 0); // -128 → f = -1 → 0
        assert_eq!(raw_to_z(0xFF, 16, Byte), 0); // -1 → f = -1/255 → 0
        assert_eq!(raw_to_z(0, 8, Byte), 1); // f = 1/255 → 1
        assert_eq!(raw_to_z(127, 32, Byte), u32::MAX);
        assert_eq!(raw_to_z(0x7FFF_FFFF, 32, Int), u32::MAX);
        assert_eq!(raw_to_z(2.0f32.to_bits(), 24, Float), 0xFF_FFFF);
        assert_eq!(raw_to_z((-2.0f32).to_bits(), 24, Float), 0);
        assert_eq!(raw_to_z(0.5f32.to_bits(), 16, Float), 32768); // 32767.5, tie to even
    }

    #[test]
    fn every_24_bit_step_survives_uint_round_trip() {
        for z in (0..=0xFF_FFFFu32)
            .step_by(4093)
            .chain([0xFF_FFFE, 0xFF_FFFF])
        {
            assert_eq!(raw_to_z(z_to_raw(z, 24, UnsignedInt), 24, UnsignedInt), z);
            assert_eq!(raw_to_z(z_to_raw(z, 24, Float), 24, Float), z);
        }
        for z in 0..=0xFFFFu32 {
            assert_eq!(
                raw_to_z(z_to_raw(z, 16, UnsignedShort), 16, UnsignedShort),
                z
            );
        }
    }

    #[test]
    fn images_with_store_and_errors() {
        let s = PixelStore {
            swap_bytes: true,
            skip_pixels: 1,
            ..s1()
        };
        let mut data = [0u8; 12];
        pack_depth_fixed(
            &s,
            DepthComponent,
            UnsignedInt,
            2,
            1,
            1,
            &[0xFF_FFFF, 1],
            24,
            &mut data,
        )
        .unwrap();
        assert_eq!(data[..4], [0; 4]);
        assert_eq!(data[4..8], [0xFF; 4]);
        assert_eq!(data[8..], 256u32.swap_bytes().to_ne_bytes());
        let mut z = vec![];
        unpack_depth_fixed(&s, DepthComponent, UnsignedInt, 2, 1, 1, &data, 24, &mut z).unwrap();
        assert_eq!(z, [0xFF_FFFF, 1]);
        assert_eq!(
            unpack_depth_fixed(&s, DepthComponent, UnsignedInt, 2, 1, 1, &data, 33, &mut z),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            unpack_depth_fixed(&s, DepthComponent, UnsignedInt, 3, 1, 1, &data, 24, &mut z),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            pack_depth_fixed(
                &s,
                PixelFormat::Red,
                UnsignedInt,
                1,
                1,
                1,
                &[0],
                24,
                &mut data
            ),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            pack_depth_fixed(
                &s,
                DepthComponent,
                UnsignedInt,
                2,
                1,
                1,
                &[0],
                24,
                &mut data
            ),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(z, [0xFF_FFFF, 1]);
    }
}
