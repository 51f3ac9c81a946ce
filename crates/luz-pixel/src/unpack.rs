//! Unpacking: client memory to GL values (OpenGL 1.5 section 3.6.4, used by glTexImage*,
//! glTexSubImage*, glDrawPixels, glBitmap and glPolygonStipple; section 3.8.1 for 3-D images).
//!
//! In: the unpack store, a format/type pair, the image size and the client bytes (at least
//! [`crate::image_extent`] of them). Out: one value per pixel, row by row from the first row of
//! the first image, left to right:
//! - [`unpack_rgba`]: RGBA floats after "Conversion to Floating-Point" (table 2.9), "Conversion to
//!   RGB" (L goes to R, G and B) and "Final Expansion to RGBA" (missing R, G, B are 0, A is 1).
//!   Values are not clamped: a FLOAT 2.0 stays 2.0.
//! - [`unpack_depth`]: depth floats clamped to [0, 1]; [`unpack_depth_unclamped`] before the clamp.
//! - [`unpack_index`] / [`unpack_stencil`]: integer indices, not converted to float.
//!
//! Pixel transfer (section 3.6.5: scale and bias, index shift and offset, pixel maps) comes next
//! in the spec's order and is not applied here: its input is exactly what these functions
//! return, and the caller runs `crate::transfer_*` over `out`. The depth clamp of section
//! 3.6.5's final conversion is the one step taken early in [`unpack_depth`]; a caller with a
//! depth scale or bias uses [`unpack_depth_unclamped`], then `transfer_depth`, then clamps.
//!
//! Errors: the pair's legality by [`crate::check_format_type`]; a format of the wrong kind for the
//! function (colour, depth, index) or `data` shorter than the image is `InvalidOperation`;
//! sizes as in [`ImageLayout::new`]; more than [`crate::MAX_UNPACK_PIXELS`] pixels, or memory for
//! them that cannot be had, is `OutOfMemory` (the reservation is fallible). On error `out` is
//! left unchanged.

use crate::convert::{read_component, read_index, read_unit, unorm_to_float};
use crate::format::{PixelFormat, PixelType, Slot};
use crate::layout::ImageLayout;
use crate::store::PixelStore;
use luz_core::{GlError, GlResult};

fn layout_for(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
    data: &[u8],
) -> GlResult<ImageLayout> {
    let layout = ImageLayout::new(store, format, ty, w, h, d)?;
    if data.len() < layout.end {
        return Err(GlError::InvalidOperation);
    }
    Ok(layout)
}

#[inline]
fn put(px: &mut [f32; 4], slot: Slot, v: f32) {
    match slot {
        Slot::R => px[0] = v,
        Slot::G => px[1] = v,
        Slot::B => px[2] = v,
        Slot::A => px[3] = v,
        Slot::L => {
            px[0] = v;
            px[1] = v;
            px[2] = v;
        }
        Slot::Index | Slot::Depth => {}
    }
}

/// Unpacks a colour image (any format but COLOR_INDEX, STENCIL_INDEX and DEPTH_COMPONENT) to
/// RGBA floats, replacing the contents of `out` with `w * h * d` pixels.
#[allow(clippy::too_many_arguments)]
pub fn unpack_rgba(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
    data: &[u8],
    out: &mut Vec<[f32; 4]>,
) -> GlResult {
    if !format.is_color() {
        return Err(GlError::InvalidOperation);
    }
    let layout = layout_for(store, format, ty, w, h, d, data)?;
    layout.reserve_values(out)?;
    out.clear();
    if layout.pixel_count() == 0 {
        return Ok(());
    }
    for z in 0..layout.depth {
        for y in 0..layout.height {
            let row = &data[layout.row_start(y, z)..];
            match (format, ty) {
                (PixelFormat::Rgba, PixelType::UnsignedByte) => {
                    unpack_row_rgba8(row, layout.width, out)
                }
                (PixelFormat::Rgb, PixelType::UnsignedByte) => {
                    unpack_row_rgb8(row, layout.width, out)
                }
                _ => unpack_row_color(row, layout.width, format, ty, store.swap_bytes, out),
            }
        }
    }
    Ok(())
}

/// The reference path for one row of colour groups.
fn unpack_row_color(
    row: &[u8],
    width: usize,
    format: PixelFormat,
    ty: PixelType,
    swap: bool,
    out: &mut Vec<[f32; 4]>,
) {
    let slots = format.slots();
    if let Some(fields) = ty.fields() {
        let size = ty.size();
        for x in 0..width {
            let unit = read_unit(row, x * size, size, swap);
            let mut px = [0.0, 0.0, 0.0, 1.0];
            for (&slot, field) in slots.iter().zip(fields) {
                let c = (unit >> field.shift) & ((1u32 << field.bits) - 1);
                put(&mut px, slot, unorm_to_float(c, field.bits));
            }
            out.push(px);
        }
    } else {
        let size = ty.size();
        let group = size * slots.len();
        for x in 0..width {
            let mut px = [0.0, 0.0, 0.0, 1.0];
            for (i, &slot) in slots.iter().enumerate() {
                put(
                    &mut px,
                    slot,
                    read_component(row, x * group + i * size, ty, swap),
                );
            }
            out.push(px);
        }
    }
}

/// Fast path for RGBA / UNSIGNED_BYTE (swapping does not apply to bytes).
fn unpack_row_rgba8(row: &[u8], width: usize, out: &mut Vec<[f32; 4]>) {
    out.extend(row[..width * 4].chunks_exact(4).map(|p| {
        [
            p[0] as f32 / 255.0,
            p[1] as f32 / 255.0,
            p[2] as f32 / 255.0,
            p[3] as f32 / 255.0,
        ]
    }));
}

/// Fast path for RGB / UNSIGNED_BYTE.
fn unpack_row_rgb8(row: &[u8], width: usize, out: &mut Vec<[f32; 4]>) {
    out.extend(row[..width * 3].chunks_exact(3).map(|p| {
        [
            p[0] as f32 / 255.0,
            p[1] as f32 / 255.0,
            p[2] as f32 / 255.0,
            1.0,
        ]
    }));
}

/// Unpacks a DEPTH_COMPONENT image to depth values clamped to [0, 1], replacing `out`.
#[allow(clippy::too_many_arguments)]
pub fn unpack_depth(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
    data: &[u8],
    out: &mut Vec<f32>,
) -> GlResult {
    unpack_depth_unclamped(store, format, ty, w, h, d, data, out)?;
    for z in out.iter_mut() {
        // Written so that NaN becomes 0.
        *z = if *z > 0.0 { z.min(1.0) } else { 0.0 };
    }
    Ok(())
}

/// Unpacks a DEPTH_COMPONENT image to depth values after table 2.9 only (signed types give
/// [-1, 1], FLOAT is unchanged), replacing `out`.
#[allow(clippy::too_many_arguments)]
pub fn unpack_depth_unclamped(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
    data: &[u8],
    out: &mut Vec<f32>,
) -> GlResult {
    if format != PixelFormat::DepthComponent {
        return Err(GlError::InvalidOperation);
    }
    let layout = layout_for(store, format, ty, w, h, d, data)?;
    layout.reserve_values(out)?;
    out.clear();
    if layout.pixel_count() == 0 {
        return Ok(());
    }
    let size = ty.size();
    for z in 0..layout.depth {
        for y in 0..layout.height {
            let row = layout.row_start(y, z);
            out.extend(
                (0..layout.width)
                    .map(|x| read_component(data, row + x * size, ty, store.swap_bytes)),
            );
        }
    }
    Ok(())
}

/// Unpacks a COLOR_INDEX or STENCIL_INDEX image to indices, replacing `out`. Integer types give
/// their value (signed ones as two's-complement bits); FLOAT is truncated toward zero; BITMAP
/// gives 0 or 1, reading each byte from its most significant bit unless LSB_FIRST. glBitmap and
/// glPolygonStipple unpack their bitmaps with COLOR_INDEX / BITMAP here.
#[allow(clippy::too_many_arguments)]
pub fn unpack_index(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
    data: &[u8],
    out: &mut Vec<u32>,
) -> GlResult {
    if !format.is_index() {
        return Err(GlError::InvalidOperation);
    }
    let layout = layout_for(store, format, ty, w, h, d, data)?;
    layout.reserve_values(out)?;
    out.clear();
    if layout.pixel_count() == 0 {
        return Ok(());
    }
    let size = ty.size();
    for z in 0..layout.depth {
        for y in 0..layout.height {
            let row = layout.row_start(y, z);
            if ty == PixelType::Bitmap {
                out.extend((0..layout.width).map(|x| {
                    let bit = layout.bit_skip + x;
                    let byte = data[row + bit / 8];
                    let shift = if store.lsb_first {
                        bit % 8
                    } else {
                        7 - bit % 8
                    };
                    ((byte >> shift) & 1) as u32
                }));
            } else {
                out.extend(
                    (0..layout.width)
                        .map(|x| read_index(data, row + x * size, ty, store.swap_bytes)),
                );
            }
        }
    }
    Ok(())
}

/// [`unpack_index`] for STENCIL_INDEX images only (any other format is `InvalidOperation`).
#[allow(clippy::too_many_arguments)]
pub fn unpack_stencil(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
    data: &[u8],
    out: &mut Vec<u32>,
) -> GlResult {
    if format != PixelFormat::StencilIndex {
        return Err(GlError::InvalidOperation);
    }
    unpack_index(store, format, ty, w, h, d, data, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_paths_agree_with_the_general_path() {
        // Every byte value in every component position.
        let bytes: Vec<u8> = (0..=255u8)
            .flat_map(|v| [v, v.wrapping_mul(7), v ^ 0x5A, 255 - v])
            .collect();
        for (format, n) in [(PixelFormat::Rgba, 4), (PixelFormat::Rgb, 3)] {
            let width = bytes.len() / n;
            let (mut fast, mut general) = (Vec::new(), Vec::new());
            if n == 4 {
                unpack_row_rgba8(&bytes, width, &mut fast);
            } else {
                unpack_row_rgb8(&bytes, width, &mut fast);
            }
            unpack_row_color(
                &bytes,
                width,
                format,
                PixelType::UnsignedByte,
                false,
                &mut general,
            );
            assert_eq!(fast.len(), width);
            for (a, b) in fast.iter().zip(&general) {
                assert_eq!(a.map(f32::to_bits), b.map(f32::to_bits), "{format:?}");
            }
        }
    }
}
