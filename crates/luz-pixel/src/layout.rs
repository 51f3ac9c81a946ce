//! Where each pixel of an image lies in client memory (OpenGL 1.5 section 3.6.4, "Unpacking",
//! equation 3.13 and the bitmap rule after it; section 3.8.1 for the images of a 3-D texture;
//! section 4.3.2, "Placement in Client Memory", for packing, which uses the same layout).
//!
//! In: the pixel store of one direction, a legal format/type pair and the width, height and depth.
//! Out: an [`ImageLayout`] of byte offsets, and [`image_extent`], the number of bytes from the
//! client pointer that the image touches.
//! Invariants: every offset the layout yields for a pixel inside the image is below `end`; all
//! arithmetic is overflow-checked, an image too large for the address space is `OutOfMemory`.

use crate::format::{bytes_per_group, check_format_type, PixelFormat, PixelType};
use crate::store::PixelStore;
use luz_core::{GlError, GlResult};

/// The byte geometry of one image in client memory.
///
/// For pixel (x, y, z) of a non-BITMAP image the group begins at byte
/// `start + z * image_stride + y * row_stride + x * group_bytes`. For BITMAP, the pixel is bit
/// number `bit_skip + x` of the row that begins at `start + z * image_stride + y * row_stride`,
/// counting bits from the most (or, with LSB_FIRST, the least) significant bit of each byte.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageLayout {
    /// Byte offset of the first pixel (SKIP_IMAGES, SKIP_ROWS and SKIP_PIXELS applied; for
    /// BITMAP, the whole bytes of SKIP_PIXELS).
    pub start: usize,
    /// For BITMAP, SKIP_PIXELS modulo 8; otherwise 0.
    pub bit_skip: usize,
    /// Bytes per pixel group; 0 for BITMAP.
    pub group_bytes: usize,
    /// Bytes from one row to the next (equation 3.13).
    pub row_stride: usize,
    /// Bytes from one image to the next (IMAGE_HEIGHT rows, or `height` rows when it is 0).
    pub image_stride: usize,
    /// One past the last byte the image touches; 0 for an empty image.
    pub end: usize,
    pub width: usize,
    pub height: usize,
    pub depth: usize,
}

/// The most pixels one unpacked image may have: 2^28, as many as the largest framebuffer
/// (16384 x 16384) holds. The unpack functions refuse a larger image with `OutOfMemory` before
/// they allocate: a 1-bit BITMAP image expands 32-fold into indices and a byte image 16-fold into
/// RGBA floats, so the client's bytes alone do not bound the allocation.
pub const MAX_UNPACK_PIXELS: usize = 1 << 28;

fn to_usize(v: i32) -> GlResult<usize> {
    usize::try_from(v).map_err(|_| GlError::InvalidValue)
}

fn mul(a: usize, b: usize) -> GlResult<usize> {
    a.checked_mul(b).ok_or(GlError::OutOfMemory)
}

fn add(a: usize, b: usize) -> GlResult<usize> {
    a.checked_add(b).ok_or(GlError::OutOfMemory)
}

impl ImageLayout {
    /// The layout of a `w` x `h` x `d` image. A negative size is `InvalidValue` (the commands'
    /// own rule for width, height and depth); a negative store field (which `PixelStore::set`
    /// never stores) is `InvalidValue` too; an image whose last byte lies beyond `isize::MAX` is
    /// `OutOfMemory`. A pair [`check_format_type`] refuses gets its error.
    pub fn new(
        store: &PixelStore,
        format: PixelFormat,
        ty: PixelType,
        w: i32,
        h: i32,
        d: i32,
    ) -> GlResult<ImageLayout> {
        check_format_type(format, ty)?;
        let (width, height, depth) = (to_usize(w)?, to_usize(h)?, to_usize(d)?);
        let row_length = to_usize(store.row_length)?;
        let image_height = to_usize(store.image_height)?;
        let (skip_rows, skip_pixels, skip_images) = (
            to_usize(store.skip_rows)?,
            to_usize(store.skip_pixels)?,
            to_usize(store.skip_images)?,
        );
        let alignment = match store.alignment {
            1 | 2 | 4 | 8 => store.alignment as usize,
            _ => return Err(GlError::InvalidValue),
        };

        // l: groups per row (ROW_LENGTH when positive, else the width).
        let l = if row_length > 0 { row_length } else { width };
        let group_bytes = bytes_per_group(format, ty);
        let bitmap = ty == PixelType::Bitmap;

        // Equation 3.13: k = n l elements when s >= a, else (a / s) ceil(s n l / a). As the
        // element size s is 1, 2 or 4 and a is 1, 2, 4 or 8, s >= a means a divides s, and both
        // cases are s n l bytes rounded up to a multiple of a. For BITMAP a row is
        // a ceil(l / 8a) bytes.
        let row_bits_or_bytes = if bitmap {
            l.div_ceil(8)
        } else {
            mul(l, group_bytes)?
        };
        let row_stride = mul(row_bits_or_bytes.div_ceil(alignment), alignment)?;
        let rows_per_image = if image_height > 0 {
            image_height
        } else {
            height
        };
        let image_stride = mul(rows_per_image, row_stride)?;

        let (start, bit_skip) = {
            let skip_row_bytes = add(mul(skip_images, image_stride)?, mul(skip_rows, row_stride)?)?;
            if bitmap {
                (add(skip_row_bytes, skip_pixels / 8)?, skip_pixels % 8)
            } else {
                (add(skip_row_bytes, mul(skip_pixels, group_bytes)?)?, 0)
            }
        };

        let end = if width == 0 || height == 0 || depth == 0 {
            0
        } else {
            let last_row_bytes = if bitmap {
                (bit_skip + width).div_ceil(8)
            } else {
                mul(width, group_bytes)?
            };
            let last_row = add(mul(depth - 1, image_stride)?, mul(height - 1, row_stride)?)?;
            add(add(start, last_row)?, last_row_bytes)?
        };
        if end > isize::MAX as usize {
            return Err(GlError::OutOfMemory);
        }
        Ok(ImageLayout {
            start,
            bit_skip,
            group_bytes,
            row_stride,
            image_stride,
            end,
            width,
            height,
            depth,
        })
    }

    /// Number of pixels in the image.
    pub fn pixel_count(&self) -> usize {
        // Saturation is only reachable for an empty image (a non-empty one fits in memory at one
        // bit a pixel or more), where a zero factor makes the product 0 anyway.
        self.width
            .saturating_mul(self.height)
            .saturating_mul(self.depth)
    }

    /// Makes room in `out` for one value per pixel without changing its contents: `OutOfMemory`
    /// for more than [`MAX_UNPACK_PIXELS`] pixels or when the memory cannot be had (a failed
    /// fallible reservation, where `Vec::reserve` would abort the process).
    pub(crate) fn reserve_values<T>(&self, out: &mut Vec<T>) -> GlResult {
        let n = self.pixel_count();
        if n > MAX_UNPACK_PIXELS {
            return Err(GlError::OutOfMemory);
        }
        out.try_reserve(n.saturating_sub(out.len()))
            .map_err(|_| GlError::OutOfMemory)
    }

    /// Byte offset of the first byte of row `y` of image `z`.
    #[inline]
    pub fn row_start(&self, y: usize, z: usize) -> usize {
        self.start + z * self.image_stride + y * self.row_stride
    }
}

/// The number of bytes from the client pointer that a `w` x `h` x `d` image occupies under
/// `store`: one past the last byte read or written (0 when any size is 0). The C boundary uses it
/// to check buffer-object bounds and to build the slice it passes to unpack or pack.
/// Errors: the pair's [`check_format_type`] error; a negative size is `InvalidValue`; a size
/// beyond the address space is `OutOfMemory`.
pub fn image_extent(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
) -> GlResult<usize> {
    Ok(ImageLayout::new(store, format, ty, w, h, d)?.end)
}

#[cfg(test)]
mod tests {
    use super::*;
    use PixelFormat::*;
    use PixelType::*;

    fn store(alignment: i32) -> PixelStore {
        PixelStore {
            alignment,
            ..PixelStore::default()
        }
    }

    #[test]
    fn rgb_ubyte_rows_pad_to_alignment() {
        // 3 x 2 RGB ubyte: 9 bytes a row, padded to 12 with alignment 4.
        let l = ImageLayout::new(&store(4), Rgb, UnsignedByte, 3, 2, 1).unwrap();
        assert_eq!((l.row_stride, l.end), (12, 21));
        let l = ImageLayout::new(&store(1), Rgb, UnsignedByte, 3, 2, 1).unwrap();
        assert_eq!((l.row_stride, l.end), (9, 18));
        let l = ImageLayout::new(&store(8), Rgb, UnsignedByte, 3, 2, 1).unwrap();
        assert_eq!((l.row_stride, l.end), (16, 25));
    }

    #[test]
    fn element_size_at_least_alignment_needs_no_padding() {
        // One ushort luminance per pixel, width 3: 6 bytes, alignment 2 → no padding.
        let l = ImageLayout::new(&store(2), Luminance, UnsignedShort, 3, 2, 1).unwrap();
        assert_eq!(l.row_stride, 6);
        // Alignment 8 with 4-byte floats: 3 floats = 12 bytes → 16.
        let l = ImageLayout::new(&store(8), Red, Float, 3, 1, 1).unwrap();
        assert_eq!(l.row_stride, 16);
        assert_eq!(l.end, 12);
    }

    #[test]
    fn row_length_and_skips_give_exact_offsets() {
        let s = PixelStore {
            row_length: 10,
            skip_rows: 2,
            skip_pixels: 3,
            alignment: 1,
            ..PixelStore::default()
        };
        let l = ImageLayout::new(&s, Rgba, UnsignedByte, 4, 3, 1).unwrap();
        assert_eq!(l.row_stride, 40);
        assert_eq!(l.start, 2 * 40 + 3 * 4);
        // Last byte: start + 2 rows + 4 pixels of 4 bytes.
        assert_eq!(l.end, 92 + 80 + 16);
        assert_eq!(l.row_start(1, 0), 132);
    }

    #[test]
    fn three_d_uses_image_height_and_skip_images() {
        let s = PixelStore {
            image_height: 5,
            skip_images: 1,
            alignment: 4,
            ..PixelStore::default()
        };
        let l = ImageLayout::new(&s, Rgb, UnsignedByte, 2, 3, 2).unwrap();
        assert_eq!(l.row_stride, 8);
        assert_eq!(l.image_stride, 40);
        assert_eq!(l.start, 40);
        assert_eq!(l.end, 40 + 40 + 2 * 8 + 6);
        // The 2-D view of the same store ignores both.
        let l = ImageLayout::new(&s.for_2d(), Rgb, UnsignedByte, 2, 3, 1).unwrap();
        assert_eq!((l.start, l.image_stride, l.end), (0, 24, 22));
    }

    #[test]
    fn packed_types_count_one_element_per_group() {
        let l = ImageLayout::new(&store(4), Rgb, UnsignedShort5_6_5, 3, 2, 1).unwrap();
        assert_eq!((l.group_bytes, l.row_stride, l.end), (2, 8, 14));
        let l = ImageLayout::new(&store(1), Bgra, UnsignedInt8_8_8_8Rev, 3, 2, 1).unwrap();
        assert_eq!((l.group_bytes, l.row_stride, l.end), (4, 12, 24));
    }

    #[test]
    fn bitmap_rows_and_bit_skip() {
        // 10 pixels wide: 2 bytes, padded to 4.
        let l = ImageLayout::new(&store(4), ColorIndex, Bitmap, 10, 3, 1).unwrap();
        assert_eq!((l.row_stride, l.end), (4, 10));
        // A 32 x 32 stipple with alignment 4: 4 bytes a row, 128 in all.
        assert_eq!(
            image_extent(&store(4), ColorIndex, Bitmap, 32, 32, 1),
            Ok(128)
        );
        // Skip 11 pixels: 1 whole byte plus 3 bits; the last row needs ceil((3 + 10) / 8) = 2.
        let s = PixelStore {
            skip_pixels: 11,
            row_length: 30,
            alignment: 1,
            ..PixelStore::default()
        };
        let l = ImageLayout::new(&s, StencilIndex, Bitmap, 10, 2, 1).unwrap();
        assert_eq!((l.start, l.bit_skip, l.row_stride), (1, 3, 4));
        assert_eq!(l.end, 1 + 4 + 2);
    }

    #[test]
    fn empty_images_need_no_bytes() {
        let s = PixelStore {
            skip_rows: 100,
            ..PixelStore::default()
        };
        assert_eq!(image_extent(&s, Rgba, UnsignedByte, 0, 5, 1), Ok(0));
        assert_eq!(image_extent(&s, Rgba, UnsignedByte, 5, 0, 1), Ok(0));
        assert_eq!(image_extent(&s, Rgba, UnsignedByte, 5, 5, 0), Ok(0));
    }

    #[test]
    fn bad_and_absurd_sizes() {
        let s = PixelStore::default();
        assert_eq!(
            image_extent(&s, Rgba, UnsignedByte, -1, 1, 1),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            image_extent(&s, Rgba, UnsignedByte, 1, -1, 1),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            image_extent(&s, Rgba, UnsignedByte, 1, 1, -1),
            Err(GlError::InvalidValue)
        );
        let big = i32::MAX;
        assert_eq!(
            image_extent(&s, Rgba, Float, big, big, big),
            Err(GlError::OutOfMemory)
        );
        let s = PixelStore {
            skip_images: big,
            image_height: big,
            row_length: big,
            ..PixelStore::default()
        };
        assert_eq!(
            image_extent(&s, Rgba, Float, 1, 1, 1),
            Err(GlError::OutOfMemory)
        );
        let s = PixelStore {
            alignment: 3,
            ..PixelStore::default()
        };
        assert_eq!(
            image_extent(&s, Rgba, UnsignedByte, 1, 1, 1),
            Err(GlError::InvalidValue)
        );
        // An illegal pair is refused before anything else.
        let s = PixelStore::default();
        assert_eq!(
            image_extent(&s, Rgba, Bitmap, -1, 1, 1),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            image_extent(&s, Bgr, UnsignedShort5_6_5, 1, 1, 1),
            Err(GlError::InvalidOperation)
        );
    }
}
