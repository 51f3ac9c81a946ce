//! glXUseXFont (GLX 1.4 section 3.3.11, and the glXUseXFont manual page): display lists of
//! glBitmap calls made from an X font's glyphs, on the client side as Mesa's GLX does it for a
//! direct context (src/glx/xfont.c).
//!
//! In: the current GLX context's display and screen, an X font (or GContext) id, the first
//! glyph, the glyph count and the first list name. Out: `count` display lists, list
//! `list_base + i` holding one glBitmap call for glyph `first + i`, compiled through luz-gl's
//! own entry points (glNewList, glBitmap, glEndList) exactly as a program's lists would be.
//!
//! How a glyph becomes a bitmap: XQueryFont gives the metrics; the glyph is drawn with
//! XDrawString16 into a depth-1 pixmap whose width is the glyph's width rounded up to a
//! multiple of 8, at (-lbearing, ascent) so that its ink box fills the pixmap; XGetImage reads
//! it back and [`to_bitmap`] turns the image rows (top-down, in the image's byte and bit order)
//! into glBitmap's rows (bottom-up, most significant bit first, unpadded). glBitmap's arguments
//! are the manual page's: width = rbearing - lbearing, height = ascent + descent,
//! xorig = -lbearing, yorig = descent - 1, xmove = the glyph's width, ymove = 0 (Mesa's GLX
//! uses descent - 1 as the manual page says; its old xlib driver used descent).
//!
//! Invariants (as Mesa):
//! - No current GLX context: nothing happens (section 3.3.11).
//! - A bad font: BadFont goes to the program's X error handler (section 3.3.11), as the X
//!   server's GLX reports it for the GLXUseXFont request (error on the GLX major opcode, minor
//!   12, resource the font); no list is made, no GL error is recorded and the unpack state is
//!   untouched. Mesa's direct GLX differs: Xlib's XQueryFont swallows the BadFont (it is how
//!   XLoadQueryFont fails quietly) and Mesa's GL_INVALID_VALUE goes to the indirect-context
//!   error slot, so a program sees nothing; the spec's error is kept here.
//! - A glyph outside the font's character ranges gets a list that only moves the raster
//!   position by the font's max_bounds width; a glyph in range with an empty ink box (a
//!   character the font does not have) moves by its own width, which is 0 for those.
//! - The client's unpack state (swap bytes, LSB first, row length, skip rows/pixels,
//!   alignment) is read with glGetIntegerv, set to the defaults with alignment 1 while the
//!   lists are made (glPixelStore is not compiled: it takes effect at once, and glBitmap copies
//!   the bitmap when the list is compiled), and put back afterwards.

use super::xlib::{self, Display, XCharStruct, XFontStruct, XImage, Xid, Xlib};
use luz_core::gl;
use std::ffi::c_int;

/// The core X error BadFont, and glXUseXFont's GLX request number (glxproto.h).
const BAD_FONT: u8 = 7;
const X_GLX_USE_X_FONT: u8 = 12;

/// More glyphs than this in one call are refused with GL_OUT_OF_MEMORY (as glGenLists refuses
/// absurd ranges): that many lists could not be held.
const MAX_COUNT: i32 = 1 << 24;

/// The unpack parameters saved and restored around the glBitmap calls, with the values used
/// while the lists are made (section 3.6.1; alignment 1 because the rows are unpadded).
const UNPACK: [(u32, i32); 6] = [
    (gl::UNPACK_SWAP_BYTES, 0),
    (gl::UNPACK_LSB_FIRST, 0),
    (gl::UNPACK_ROW_LENGTH, 0),
    (gl::UNPACK_SKIP_ROWS, 0),
    (gl::UNPACK_SKIP_PIXELS, 0),
    (gl::UNPACK_ALIGNMENT, 1),
];

/// The part of an `XFontStruct` glXUseXFont needs, copied out so that the X structure can be
/// freed at once.
#[derive(Clone, Debug)]
pub(crate) struct FontMetrics {
    pub min_byte1: u32,
    pub max_byte1: u32,
    pub min_char: u32,
    pub max_char: u32,
    pub min_bounds: XCharStruct,
    pub max_bounds: XCharStruct,
    /// One entry per character of the font's ranges (rows of byte1, each of byte2 from
    /// min_char to max_char); `None` when every character has the metrics `min_bounds`.
    pub per_char: Option<Vec<XCharStruct>>,
}

impl FontMetrics {
    /// Copies the metrics of an `XFontStruct` from XQueryFont.
    ///
    /// # Safety
    /// `fs` must be a structure Xlib filled: `per_char`, when not null, holds one entry per
    /// character of the ranges.
    unsafe fn from_x(fs: &XFontStruct) -> FontMetrics {
        let rows = fs.max_byte1.checked_sub(fs.min_byte1).map_or(0, |d| d as usize + 1);
        let cols = fs.max_char_or_byte2.checked_sub(fs.min_char_or_byte2).map_or(0, |d| d as usize + 1);
        let per_char = (!fs.per_char.is_null()).then(|| {
            // SAFETY: the caller's promise: Xlib allocated rows * cols entries.
            unsafe { std::slice::from_raw_parts(fs.per_char, rows * cols) }.to_vec()
        });
        FontMetrics {
            min_byte1: fs.min_byte1,
            max_byte1: fs.max_byte1,
            min_char: fs.min_char_or_byte2,
            max_char: fs.max_char_or_byte2,
            min_bounds: fs.min_bounds,
            max_bounds: fs.max_bounds,
            per_char,
        }
    }

    /// The metrics of glyph `c`, or `None` when `c` is outside the font's ranges. A font with
    /// one row of byte1 is linear (`c` is compared with the byte2 range as a whole); otherwise
    /// `c`'s high byte is byte1 and its low byte byte2 (the X protocol's "matrix" fonts).
    pub fn glyph(&self, c: u32) -> Option<XCharStruct> {
        let cols = self.max_char.checked_sub(self.min_char)? + 1;
        let index = if self.max_byte1 == self.min_byte1 {
            if c < self.min_char || c > self.max_char {
                return None;
            }
            c - self.min_char
        } else {
            let (byte1, byte2) = (c >> 8, c & 0xff);
            if byte1 < self.min_byte1 || byte1 > self.max_byte1 || byte2 < self.min_char || byte2 > self.max_char {
                return None;
            }
            (byte1 - self.min_byte1) * cols + (byte2 - self.min_char)
        };
        match &self.per_char {
            Some(all) => all.get(index as usize).copied(),
            None => Some(self.min_bounds),
        }
    }
}

/// glBitmap's arguments for one glyph, from its metrics (the manual page's formulas).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct BitmapArgs {
    pub width: i32,
    pub height: i32,
    pub xorig: f32,
    pub yorig: f32,
    pub xmove: f32,
}

impl BitmapArgs {
    pub fn of(ch: &XCharStruct) -> BitmapArgs {
        BitmapArgs {
            width: i32::from(ch.rbearing) - i32::from(ch.lbearing),
            height: i32::from(ch.ascent) + i32::from(ch.descent),
            xorig: -i32::from(ch.lbearing) as f32,
            yorig: f32::from(ch.descent) - 1.0,
            xmove: f32::from(ch.width),
        }
    }

    /// Bytes in one glBitmap row at alignment 1.
    pub fn row_bytes(&self) -> usize {
        (self.width.max(0) as usize).div_ceil(8)
    }
}

/// The bits of one plane of an X image (XYPixmap or XYBitmap layout) as XGetImage returns it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ImageBits<'a> {
    pub data: &'a [u8],
    pub bytes_per_line: usize,
    /// Pixels to skip at the start of each line.
    pub xoffset: usize,
    /// Bits in a scanline unit: 8, 16 or 32.
    pub unit: usize,
    /// The byte order of a unit and the bit order of a byte (X's MSBFirst / LSBFirst).
    pub msb_byte_first: bool,
    pub msb_bit_first: bool,
}

impl ImageBits<'_> {
    /// Whether pixel (x, y) is set (y counts down from the top line). X's rule: the pixel's
    /// bit is bit `b = (x + xoffset) mod unit` of its unit; the bytes of a unit are in bit
    /// order when the byte order equals the bit order, reversed otherwise; within a byte, bit
    /// order MSBFirst counts from the most significant bit. Out-of-data pixels are clear.
    pub fn pixel(&self, x: usize, y: usize) -> bool {
        let unit_bytes = self.unit / 8;
        let xo = x + self.xoffset;
        let b = xo % self.unit;
        let in_unit = if self.msb_byte_first == self.msb_bit_first { b / 8 } else { unit_bytes - 1 - b / 8 };
        let at = y * self.bytes_per_line + (xo / self.unit) * unit_bytes + in_unit;
        let bit = if self.msb_bit_first { 7 - b % 8 } else { b % 8 };
        self.data.get(at).is_some_and(|v| v >> bit & 1 != 0)
    }
}

/// glBitmap's data for a glyph image: `height` rows of `row_bytes` bytes, the bottom image line
/// first (GL's rows go up, X's go down), pixel x of a row in bit `7 - x mod 8` of byte `x / 8`
/// (unpack LSB first false, alignment 1). Pixels past `8 * row_bytes` are not read.
pub(crate) fn to_bitmap(img: &ImageBits, row_bytes: usize, height: usize) -> Vec<u8> {
    let mut out = vec![0u8; row_bytes * height];
    for y in 0..height {
        let row = &mut out[(height - 1 - y) * row_bytes..][..row_bytes];
        for x in 0..8 * row_bytes {
            if img.pixel(x, y) {
                row[x / 8] |= 0x80 >> (x % 8);
            }
        }
    }
    out
}

/// Draws glyph `c` into a new depth-1 pixmap of `w` × `h`, at (`x`, `y`), and reads it back as
/// glBitmap rows of `w / 8` bytes (`w` is a multiple of 8). `None` when XGetImage fails or
/// gives an image that is not one plane of 1-bit pixels.
///
/// # Safety
/// `dpy` is the program's open display, `root` a window on it, `gc` a GC of depth 1 there
/// with the font set.
unsafe fn glyph_bits(
    x: &Xlib,
    dpy: *mut Display,
    root: Xid,
    gc: xlib::Gc,
    c: u32,
    at: (i32, i32),
    w: u32,
    h: u32,
) -> Option<Vec<u8>> {
    // SAFETY: the caller's promises; every X call gets a drawable and GC of the display, and the
    // pixmap is freed before returning.
    unsafe {
        let pixmap = (x.create_pixmap)(dpy, root, w, h, 1);
        (x.set_foreground)(dpy, gc, 0);
        (x.fill_rectangle)(dpy, pixmap, gc, 0, 0, w, h);
        (x.set_foreground)(dpy, gc, 1);
        let ch = xlib::XChar2b { byte1: (c >> 8) as u8, byte2: c as u8 };
        (x.draw_string16)(dpy, pixmap, gc, at.0, at.1, &ch, 1);
        let image = (x.get_image)(dpy, pixmap, 0, 0, w, h, 1, xlib::XY_PIXMAP);
        (x.free_pixmap)(dpy, pixmap);
        let img = image.as_ref()?;
        let bits = image_bits(img, h as usize).map(|b| to_bitmap(&b, w as usize / 8, h as usize));
        destroy_image(x, image);
        bits
    }
}

/// The plane of a 1-bit XImage, or `None` when its layout is not one luz reads.
///
/// # Safety
/// `img` is an image Xlib made, its data `bytes_per_line` × `height` bytes.
unsafe fn image_bits(img: &XImage, height: usize) -> Option<ImageBits<'_>> {
    if img.data.is_null() || img.depth != 1 || img.bytes_per_line <= 0 || img.xoffset < 0 {
        return None;
    }
    if !matches!(img.bitmap_unit, 8 | 16 | 32) {
        return None;
    }
    let bpl = img.bytes_per_line as usize;
    // SAFETY: the caller's promise on the data's size.
    let data = unsafe { std::slice::from_raw_parts(img.data as *const u8, bpl * height) };
    Some(ImageBits {
        data,
        bytes_per_line: bpl,
        xoffset: img.xoffset as usize,
        unit: img.bitmap_unit as usize,
        msb_byte_first: img.byte_order != xlib::LSB_FIRST,
        msb_bit_first: img.bitmap_bit_order != xlib::LSB_FIRST,
    })
}

/// XDestroyImage (a macro in Xlib.h: the image's own destroy function).
///
/// # Safety
/// `image` is an image XGetImage returned, not used afterwards.
unsafe fn destroy_image(x: &Xlib, image: *mut XImage) {
    // SAFETY: funcs[1] of an Xlib image is its destroy_image function, `int (*)(XImage *)`;
    // without one the data and the structure are Xlib allocations freed with XFree.
    unsafe {
        let f = (*image).funcs[1];
        if f.is_null() {
            (x.free)((*image).data.cast());
            (x.free)(image.cast());
        } else {
            let destroy: unsafe extern "C" fn(*mut XImage) -> c_int = std::mem::transmute(f);
            destroy(image);
        }
    }
}

/// glXUseXFont's body (see the module header).
pub fn use_x_font(font: Xid, first: c_int, count: c_int, list_base: c_int) {
    let Some((dpy, screen)) = super::current_glx().map(|s| (s.dpy, s.screen)) else { return };
    let Some(x) = xlib::x() else { return };
    // SAFETY: `dpy` is the display of the current context; XQueryFont returns NULL for a bad
    // font (Xlib keeps that BadFont from the program's handler); the structure is freed once
    // copied.
    let metrics = unsafe {
        let fs = (x.query_font)(dpy, font);
        let Some(f) = fs.as_ref() else {
            if let Some(info) = super::display_info(x, dpy) {
                super::x_error(x, dpy, info, BAD_FONT, X_GLX_USE_X_FONT, font);
            }
            return;
        };
        let m = (FontMetrics::from_x(f), f.fid);
        (x.free_font_info)(std::ptr::null_mut(), fs, 1);
        m
    };
    let (metrics, fid) = metrics;
    if count > MAX_COUNT {
        return crate::error(luz_core::GlError::OutOfMemory);
    }
    let mut saved = [0i32; UNPACK.len()];
    for (&(pname, value), old) in UNPACK.iter().zip(saved.iter_mut()) {
        // SAFETY: `old` is one writable GLint, all these queries return one value.
        unsafe { crate::gl::get::glGetIntegerv(pname, old) };
        crate::gl::pixels::glPixelStorei(pname, value);
    }
    // SAFETY: a depth-1 GC for the glyph pixmaps, made on a scratch pixmap of that depth (a GC
    // may be used with any drawable of its root and depth), with the font set; freed below.
    let (root, gc) = unsafe {
        let root = (x.root_window)(dpy, screen);
        let scratch = (x.create_pixmap)(dpy, root, 10, 10, 1);
        let gc = (x.create_gc)(dpy, scratch, 0, std::ptr::null_mut());
        (x.free_pixmap)(dpy, scratch);
        (x.set_font)(dpy, gc, fid);
        (root, gc)
    };
    for i in 0..count.max(0) {
        let c = (first as u32).wrapping_add(i as u32);
        let list = (list_base as u32).wrapping_add(i as u32);
        let ch = metrics.glyph(c);
        let args = BitmapArgs::of(ch.as_ref().unwrap_or(&metrics.max_bounds));
        crate::gl::misc::glNewList(list, gl::COMPILE);
        let row_bytes = args.row_bytes();
        let bits = match ch {
            Some(ch) if row_bytes > 0 && args.height > 0 && 8 * row_bytes <= 32767 && args.height <= 32767 => {
                // X draws text from the baseline origin: (-lbearing, ascent) puts the glyph's
                // ink box at the pixmap's corner.
                let at = (-i32::from(ch.lbearing), i32::from(ch.ascent));
                // SAFETY: `dpy`, `root` and `gc` as made above.
                unsafe { glyph_bits(x, dpy, root, gc, c, at, 8 * row_bytes as u32, args.height as u32) }
            }
            _ => None,
        };
        match bits {
            Some(b) => crate::gl::pixels::glBitmap(
                args.width,
                args.height,
                args.xorig,
                args.yorig,
                args.xmove,
                0.0,
                b.as_ptr(),
            ),
            // Mesa passes NULL here; Mesa 22 then fails to compile the list (GL_OUT_OF_MEMORY,
            // an empty list: spaces do not advance). A 0 × 0 bitmap reads no data (section
            // 3.7), so any pointer is the same call by the spec, and a real one keeps it clear
            // of that quirk.
            None => crate::gl::pixels::glBitmap(0, 0, 0.0, 0.0, args.xmove, 0.0, [0u8].as_ptr()),
        }
        crate::gl::misc::glEndList();
    }
    // SAFETY: the GC made above, not used again.
    unsafe { (x.free_gc)(dpy, gc) };
    for (&(pname, _), &old) in UNPACK.iter().zip(saved.iter()) {
        crate::gl::pixels::glPixelStorei(pname, old);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cs(lbearing: i16, rbearing: i16, width: i16, ascent: i16, descent: i16) -> XCharStruct {
        XCharStruct { lbearing, rbearing, width, ascent, descent, attributes: 0 }
    }

    fn linear() -> FontMetrics {
        FontMetrics {
            min_byte1: 0,
            max_byte1: 0,
            min_char: 32,
            max_char: 34,
            min_bounds: cs(0, 0, 0, 0, 0),
            max_bounds: cs(1, 6, 7, 10, 3),
            per_char: Some(vec![cs(0, 0, 6, 0, 0), cs(2, 4, 6, 10, 0), cs(1, 5, 6, 10, -7)]),
        }
    }

    #[test]
    fn linear_font_glyphs_and_range() {
        let f = linear();
        assert_eq!(f.glyph(31), None);
        assert_eq!(f.glyph(35), None);
        assert_eq!(f.glyph(32), Some(cs(0, 0, 6, 0, 0)));
        assert_eq!(f.glyph(34), Some(cs(1, 5, 6, 10, -7)));
        // a linear font compares the whole code with the byte2 range: 0x120 is outside
        assert_eq!(f.glyph(0x120), None);
    }

    #[test]
    fn matrix_font_indexes_rows_of_byte2() {
        let f = FontMetrics {
            min_byte1: 0x21,
            max_byte1: 0x22,
            min_char: 0x30,
            max_char: 0x31,
            min_bounds: cs(0, 0, 0, 0, 0),
            max_bounds: cs(0, 0, 0, 0, 0),
            per_char: Some((0..4).map(|i| cs(0, i, 0, 0, 0)).collect()),
        };
        assert_eq!(f.glyph(0x2130).map(|c| c.rbearing), Some(0));
        assert_eq!(f.glyph(0x2131).map(|c| c.rbearing), Some(1));
        assert_eq!(f.glyph(0x2230).map(|c| c.rbearing), Some(2));
        assert_eq!(f.glyph(0x2231).map(|c| c.rbearing), Some(3));
        assert_eq!(f.glyph(0x2132), None);
        assert_eq!(f.glyph(0x2330), None);
        assert_eq!(f.glyph(0x31), None);
    }

    #[test]
    fn without_per_char_every_glyph_has_min_bounds() {
        let f = FontMetrics { per_char: None, min_bounds: cs(0, 6, 6, 10, 3), ..linear() };
        assert_eq!(f.glyph(33), Some(cs(0, 6, 6, 10, 3)));
        assert_eq!(f.glyph(40), None);
    }

    #[test]
    fn metrics_copy_rows_times_columns_of_per_char() {
        let mut per: Vec<XCharStruct> = (0..6).map(|i| cs(0, i, 0, 0, 0)).collect();
        let fs = XFontStruct {
            ext_data: std::ptr::null_mut(),
            fid: 9,
            direction: 0,
            min_char_or_byte2: 0x40,
            max_char_or_byte2: 0x42,
            min_byte1: 1,
            max_byte1: 2,
            all_chars_exist: 0,
            default_char: 0,
            n_properties: 0,
            properties: std::ptr::null_mut(),
            min_bounds: cs(0, 0, 0, 0, 0),
            max_bounds: cs(0, 5, 0, 0, 0),
            per_char: per.as_mut_ptr(),
            ascent: 0,
            descent: 0,
        };
        // SAFETY: per_char holds the 2 x 3 entries of the ranges.
        let m = unsafe { FontMetrics::from_x(&fs) };
        assert_eq!(m.per_char.as_ref().map(Vec::len), Some(6));
        assert_eq!(m.glyph(0x0242).map(|c| c.rbearing), Some(5));
        assert_eq!(m.glyph(0x0141).map(|c| c.rbearing), Some(1));
        let none = XFontStruct { per_char: std::ptr::null_mut(), ..fs };
        // SAFETY: no per_char to read.
        assert!(unsafe { FontMetrics::from_x(&none) }.per_char.is_none());
    }

    #[test]
    fn bitmap_args_follow_the_manual_page() {
        // 6x13's 'g': lbearing 1, rbearing 5, width 6, ascent 7, descent 3
        let a = BitmapArgs::of(&cs(1, 5, 6, 7, 3));
        assert_eq!(a, BitmapArgs { width: 4, height: 10, xorig: -1.0, yorig: 2.0, xmove: 6.0 });
        assert_eq!(a.row_bytes(), 1);
        // a negative lbearing puts ink left of the origin; 9 pixels need 2 bytes
        let b = BitmapArgs::of(&cs(-2, 7, 8, 9, 0));
        assert_eq!(b, BitmapArgs { width: 9, height: 9, xorig: 2.0, yorig: -1.0, xmove: 8.0 });
        assert_eq!(b.row_bytes(), 2);
        assert_eq!(BitmapArgs::of(&cs(0, 0, 6, 0, 0)).row_bytes(), 0);
    }

    /// A 10 × 3 image: top line pixels 0 and 9, middle line pixel 1, bottom line pixels 7 and 8.
    const SET: [(usize, usize); 5] = [(0, 0), (9, 0), (1, 1), (7, 2), (8, 2)];
    /// The bitmap of that image, 2 bytes a row, bottom row first.
    const EXPECT: [u8; 6] = [0x01, 0x80, 0x40, 0x00, 0x80, 0x40];

    fn check(img: ImageBits) {
        for y in 0..3 {
            for x in 0..16 {
                assert_eq!(img.pixel(x, y), SET.contains(&(x, y)), "pixel {x},{y} of {img:?}");
            }
        }
        assert_eq!(to_bitmap(&img, 2, 3), EXPECT, "{img:?}");
    }

    #[test]
    fn msb_bytes_msb_bits_unit_8() {
        let data = [0x80, 0x40, 0x00, 0x40, 0x00, 0x00, 0x01, 0x80, 0x00];
        check(ImageBits {
            data: &data,
            bytes_per_line: 3,
            xoffset: 0,
            unit: 8,
            msb_byte_first: true,
            msb_bit_first: true,
        });
    }

    #[test]
    fn lsb_bytes_lsb_bits_unit_32() {
        // unit 32, LSBFirst both: pixel x is bit x of the little-endian word
        let data = [0x01, 0x02, 0, 0, 0x02, 0x00, 0, 0, 0x80, 0x01, 0, 0];
        check(ImageBits {
            data: &data,
            bytes_per_line: 4,
            xoffset: 0,
            unit: 32,
            msb_byte_first: false,
            msb_bit_first: false,
        });
    }

    #[test]
    fn msb_bytes_lsb_bits_unit_16_swaps_the_bytes_of_a_unit() {
        // pixel 0 is bit 0 of the unit's low byte, which comes second in MSBFirst byte order
        let data = [0x02, 0x01, 0x00, 0x02, 0x01, 0x80];
        check(ImageBits {
            data: &data,
            bytes_per_line: 2,
            xoffset: 0,
            unit: 16,
            msb_byte_first: true,
            msb_bit_first: false,
        });
    }

    #[test]
    fn lsb_bytes_msb_bits_unit_32_with_xoffset() {
        // pixel x is unit bit b = x + 3; bytes of the unit reversed: byte 3 - b/8, bit 7 - b%8
        let data = [0, 0, 0x08, 0x10, 0, 0, 0, 0x08, 0, 0, 0x30, 0];
        check(ImageBits {
            data: &data,
            bytes_per_line: 4,
            xoffset: 3,
            unit: 32,
            msb_byte_first: false,
            msb_bit_first: true,
        });
    }

    #[test]
    fn short_data_reads_as_clear() {
        let img = ImageBits {
            data: &[0xff],
            bytes_per_line: 1,
            xoffset: 0,
            unit: 8,
            msb_byte_first: true,
            msb_bit_first: true,
        };
        assert!(img.pixel(7, 0));
        assert!(!img.pixel(0, 1));
        assert_eq!(to_bitmap(&img, 1, 2), [0x00, 0xff]);
    }
}
