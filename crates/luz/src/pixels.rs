//! Pixel commands of the engine: glPixelStore (OpenGL 1.5 section 3.6.1), glReadPixels (4.3.2),
//! glReadBuffer and glDrawBuffer (4.3.2, 4.2.1), glRenderMode (5.2, 5.3) and glSampleCoverage
//! (4.1.3).
//!
//! In: typed, decoded values from the C boundary; for glReadPixels the client's bytes as a
//! slice of exactly [`Context::read_pixels_extent`] bytes. Out: the pixel store state, the
//! client's bytes, the buffer names kept for queries.
//!
//! Invariants:
//! - A command that returns an error changed nothing (for glReadPixels: wrote no byte).
//! - glReadPixels clips the rectangle to the framebuffer first, as Mesa does
//!   (`_mesa_clip_readpixels`): the bytes of pixels outside it keep what the client had there,
//!   and so do row padding and skipped memory.
//! - Depth is read as the stored fixed-point value; 16- and 24-bit values are converted as Mesa
//!   22 converts them, 32-bit ones exactly (luz-pixel's `pack_depth_fixed`).
//! - Colours of a fixed-point buffer lie in [0, 1] already, so GL 1.5's clamp before the final
//!   conversion changes nothing; a float colour buffer is read unclamped for FLOAT, as Mesa's
//!   default read clamp (GL_FIXED_ONLY) does. LUMINANCE takes L = R + G + B clamped (section
//!   4.3.2 "Conversion to L"), which is what Mesa 22 llvmpipe returns.
//! - Where GL leaves the rounding open, the bytes are Mesa 22 llvmpipe's: stored values become
//!   floats as k * (1 / (2^n - 1)), 32-bit and 10-bit destinations are widened integer to
//!   integer, 24-bit depth to UNSIGNED_INT by bit replication (`read_color`, `read_depth`).
//!   A C program comparing 450 reads (17 format/type pairs, 6 pack states, clipped rectangles)
//!   against llvmpipe gives identical bytes.
//! - Pixel transfer (section 3.6.5) applies when it changes anything: then values are read as
//!   floats, transferred, clamped and packed (`read_transferred`); the identity keeps the exact
//!   paths above.
//!
//! luz has one colour buffer per context. glDrawBuffer and glReadBuffer check their argument
//! against the buffers the context's visual has (front left, and back left when double-buffered;
//! no right buffers, no auxiliary buffers) and store the name for glGet; both name that one
//! buffer.

use crate::context::Context;
use luz_core::{gl, GlError, GlResult};
use luz_fragment::{ColorFormat, Framebuffer};
use luz_pixel::{
    check_format_type, pack_depth_fixed, pack_rgba, pack_stencil, Direction, ImageLayout,
    PixelFormat, PixelStore, PixelStoreParam, PixelType,
};

/// A colour buffer name of glDrawBuffer and glReadBuffer (section 4.2.1, table 4.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColorBufferName {
    None,
    FrontLeft,
    FrontRight,
    BackLeft,
    BackRight,
    Front,
    Back,
    Left,
    Right,
    FrontAndBack,
    /// AUXi; the enum values name AUX0 to AUX3.
    Aux(u32),
}

impl ColorBufferName {
    /// Decodes every buffer name GL 1.5 has (NONE included; glReadBuffer refuses it itself).
    pub fn from_gl(e: u32) -> Option<ColorBufferName> {
        use ColorBufferName::*;
        Some(match e {
            gl::NONE => None,
            gl::FRONT_LEFT => FrontLeft,
            gl::FRONT_RIGHT => FrontRight,
            gl::BACK_LEFT => BackLeft,
            gl::BACK_RIGHT => BackRight,
            gl::FRONT => Front,
            gl::BACK => Back,
            gl::LEFT => Left,
            gl::RIGHT => Right,
            gl::FRONT_AND_BACK => FrontAndBack,
            gl::AUX0..=gl::AUX3 => Aux(e - gl::AUX0),
            _ => return Option::None,
        })
    }

    pub fn to_gl(self) -> u32 {
        use ColorBufferName::*;
        match self {
            None => gl::NONE,
            FrontLeft => gl::FRONT_LEFT,
            FrontRight => gl::FRONT_RIGHT,
            BackLeft => gl::BACK_LEFT,
            BackRight => gl::BACK_RIGHT,
            Front => gl::FRONT,
            Back => gl::BACK,
            Left => gl::LEFT,
            Right => gl::RIGHT,
            FrontAndBack => gl::FRONT_AND_BACK,
            Aux(i) => gl::AUX0 + i,
        }
    }

    /// Whether the name selects at least one buffer that exists in a context with one front
    /// left buffer and, when `double_buffered`, one back left buffer (no stereo, no AUX).
    fn exists(self, double_buffered: bool) -> bool {
        use ColorBufferName::*;
        match self {
            None => true,
            FrontLeft | Front | Left | FrontAndBack => true,
            BackLeft | Back => double_buffered,
            FrontRight | BackRight | Right | Aux(_) => false,
        }
    }
}

/// The argument of glRenderMode (section 5.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RenderMode {
    Render,
    Select,
    Feedback,
}

impl RenderMode {
    pub fn from_gl(e: u32) -> Option<RenderMode> {
        Some(match e {
            gl::RENDER => RenderMode::Render,
            gl::SELECT => RenderMode::Select,
            gl::FEEDBACK => RenderMode::Feedback,
            _ => return None,
        })
    }
}

/// The part of a glReadPixels rectangle inside the framebuffer: window corner (x, y), size, and
/// where it starts inside the caller's rectangle (dx, dy).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Clip {
    x: i32,
    y: i32,
    w: usize,
    h: usize,
    dx: usize,
    dy: usize,
}

/// Clips the window rectangle (x, y, w, h) to a `fb_w` x `fb_h` framebuffer; `None` when nothing
/// is left. Sizes are non-negative here. Arithmetic is in i64, so no corner overflows.
fn clip_rect(fb_w: u32, fb_h: u32, x: i32, y: i32, w: i32, h: i32) -> Option<Clip> {
    let (x0, x1) = ((x as i64).max(0), (x as i64 + w as i64).min(fb_w as i64));
    let (y0, y1) = ((y as i64).max(0), (y as i64 + h as i64).min(fb_h as i64));
    if x1 <= x0 || y1 <= y0 {
        return None;
    }
    Some(Clip {
        x: x0 as i32,
        y: y0 as i32,
        w: (x1 - x0) as usize,
        h: (y1 - y0) as usize,
        dx: (x0 - x as i64) as usize,
        dy: (y0 - y as i64) as usize,
    })
}

/// A pack store that places a one-row image at a given pixel of a row that begins at byte 0:
/// the row's bytes are then handed to luz-pixel's pack functions as a slice that begins at the
/// row. For BITMAP, `bit` is the bit offset of the pixel from the start of that slice (< 8).
fn row_store(store: &PixelStore, bit: usize) -> PixelStore {
    PixelStore {
        swap_bytes: store.swap_bytes,
        lsb_first: store.lsb_first,
        row_length: 0,
        image_height: 0,
        skip_rows: 0,
        skip_pixels: bit as i32,
        skip_images: 0,
        alignment: 1,
    }
}

/// Calls `pack(row_store, row_bytes, j)` for each row j of the clipped rectangle (bottom row
/// first): `row_bytes` begins at the clipped rectangle's first pixel of that row in the client
/// image laid out by `layout` (BITMAP: at the byte holding it, the bit offset in the store).
fn for_each_clipped_row(
    layout: &ImageLayout,
    store: &PixelStore,
    clip: &Clip,
    data: &mut [u8],
    mut pack: impl FnMut(&PixelStore, &mut [u8], usize) -> GlResult,
) -> GlResult {
    for j in 0..clip.h {
        let row = layout.row_start(clip.dy + j, 0);
        let (offset, bit) = if layout.group_bytes == 0 {
            let first = layout.bit_skip + clip.dx;
            (row + first / 8, first % 8)
        } else {
            (row + clip.dx * layout.group_bytes, 0)
        };
        let bytes = data.get_mut(offset..).ok_or(GlError::InvalidOperation)?;
        pack(&row_store(store, bit), bytes, j)?;
    }
    Ok(())
}

impl Context {
    // ---- glPixelStore (section 3.6.1) ----

    /// glPixelStorei: client state, executed at once (section 5.4), not between glBegin/glEnd.
    pub fn pixel_store(&mut self, dir: Direction, p: PixelStoreParam, value: i32) -> GlResult {
        self.outside_begin_end()?;
        self.state.pixel_store.set(dir, p, value)
    }

    /// glPixelStoref: booleans by value != 0, integers rounded to the nearest.
    pub fn pixel_store_f(&mut self, dir: Direction, p: PixelStoreParam, value: f32) -> GlResult {
        self.outside_begin_end()?;
        match dir {
            Direction::Pack => self.state.pixel_store.pack.set_f32(p, value),
            Direction::Unpack => self.state.pixel_store.unpack.set_f32(p, value),
        }
    }

    // ---- glReadPixels (section 4.3.2) ----

    /// Validates a glReadPixels call and returns how many bytes from the client pointer it may
    /// write (the whole `w` x `h` image under the pack state, before clipping; 0 for an empty
    /// one). Errors, in Mesa's order: InvalidOperation between glBegin/glEnd; InvalidValue for a
    /// negative size; the format/type pair's error; InvalidOperation for COLOR_INDEX (luz is
    /// RGBA only), DEPTH_COMPONENT without a depth buffer, STENCIL_INDEX without a stencil
    /// buffer, or no framebuffer at all; the pack state's InvalidValue / OutOfMemory.
    pub fn read_pixels_extent(
        &self,
        w: i32,
        h: i32,
        format: PixelFormat,
        ty: PixelType,
    ) -> GlResult<usize> {
        self.outside_begin_end()?;
        if w < 0 || h < 0 {
            return Err(GlError::InvalidValue);
        }
        check_format_type(format, ty)?;
        let fb = self.framebuffer().ok_or(GlError::InvalidOperation)?;
        match format {
            PixelFormat::ColorIndex => return Err(GlError::InvalidOperation),
            PixelFormat::DepthComponent if fb.depth.is_none() => {
                return Err(GlError::InvalidOperation)
            }
            PixelFormat::StencilIndex if fb.stencil.is_none() => {
                return Err(GlError::InvalidOperation)
            }
            _ => {}
        }
        let store = self.state.pixel_store.pack.for_2d();
        Ok(ImageLayout::new(&store, format, ty, w, h, 1)?.end)
    }

    /// glReadPixels: the `w` x `h` rectangle with lower-left corner (x, y), rows bottom-up,
    /// packed into `data` by the pack state. `data` holds at least
    /// [`Context::read_pixels_extent`] bytes (fewer is InvalidOperation); only the bytes of
    /// pixels inside the framebuffer are written. Not compiled into display lists.
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: PixelFormat,
        ty: PixelType,
        data: &mut [u8],
    ) -> GlResult {
        let extent = self.read_pixels_extent(w, h, format, ty)?;
        if data.len() < extent {
            return Err(GlError::InvalidOperation);
        }
        let Some(guard) = self.framebuffer_for_read() else {
            return Err(GlError::InvalidOperation);
        };
        let fb: &Framebuffer = &guard;
        let Some(clip) = clip_rect(fb.width, fb.height, x, y, w, h) else {
            return Ok(());
        };
        let store = self.state.pixel_store.pack.for_2d();
        let layout = ImageLayout::new(&store, format, ty, w, h, 1)?;
        let t = &self.state.pixel_transfer;
        let identity = match format {
            PixelFormat::DepthComponent => t.is_identity_depth(),
            PixelFormat::StencilIndex => t.is_identity_stencil(),
            _ => t.is_identity_rgba(),
        };
        if !identity {
            return read_transferred(fb, &self.state, &layout, &store, &clip, format, ty, data);
        }
        match format {
            PixelFormat::DepthComponent => read_depth(fb, &layout, &store, &clip, ty, data),
            PixelFormat::StencilIndex => read_stencil(fb, &layout, &store, &clip, ty, data),
            _ => read_color(fb, &layout, &store, &clip, format, ty, data),
        }
    }

    // ---- glDrawBuffer, glReadBuffer (sections 4.2.1, 4.3.2) ----

    /// glDrawBuffer: NONE or any name that selects an existing buffer; a name selecting none
    /// of them (BACK in a single-buffered context, a RIGHT or AUX buffer) is InvalidOperation.
    pub fn draw_buffer(&mut self, b: ColorBufferName) -> GlResult {
        self.outside_begin_end()?;
        if !b.exists(self.config.double_buffered) {
            return Err(GlError::InvalidOperation);
        }
        self.state.draw_buffer = b.to_gl();
        Ok(())
    }

    /// glReadBuffer: GL 1.5 accepts neither NONE nor FRONT_AND_BACK (InvalidEnum); a name of a
    /// buffer that does not exist is InvalidOperation.
    pub fn read_buffer(&mut self, b: ColorBufferName) -> GlResult {
        self.outside_begin_end()?;
        if matches!(b, ColorBufferName::None | ColorBufferName::FrontAndBack) {
            return Err(GlError::InvalidEnum);
        }
        if !b.exists(self.config.double_buffered) {
            return Err(GlError::InvalidOperation);
        }
        self.state.read_buffer = b.to_gl();
        Ok(())
    }

    // ---- glRenderMode (section 5.2) ----

    /// glRenderMode: leaving RENDER returns 0, leaving SELECT the hit count and leaving
    /// FEEDBACK the value count (-1 on overflow); see crate::select. Not compiled into lists.
    pub fn render_mode(&mut self, mode: RenderMode) -> GlResult<i32> {
        self.outside_begin_end()?;
        self.switch_render_mode(mode)
    }

    // ---- glSampleCoverage (section 4.1.3) ----

    /// glSampleCoverage: the value is clamped to [0, 1]. State only: luz has no multisample
    /// buffer, so it affects no fragment (as in any context with SAMPLE_BUFFERS 0).
    pub fn sample_coverage(&mut self, value: f32, invert: bool) -> GlResult {
        self.outside_begin_end()?;
        self.state.sample_coverage_value = if value > 0.0 { value.min(1.0) } else { 0.0 };
        self.state.sample_coverage_invert = invert;
        Ok(())
    }
}

/// The colour write mask drawing uses: glColorMask, or nothing at all after glDrawBuffer(NONE)
/// (section 4.2.1: no colour buffer is written; depth and stencil still are).
pub(crate) fn drawn_color_mask(st: &crate::state::State) -> [bool; 4] {
    if st.draw_buffer == gl::NONE {
        [false; 4]
    } else {
        st.ops.color_mask
    }
}

/// The per-fragment operations of a draw, with [`drawn_color_mask`] as the colour mask.
pub(crate) fn drawn_fragment_ops(
    st: &crate::state::State,
    has_depth: bool,
    has_stencil: bool,
) -> luz_fragment::FragmentOpsState {
    luz_fragment::FragmentOpsState {
        color_mask: drawn_color_mask(st),
        ..st.ops.fragment_ops(has_depth, has_stencil)
    }
}

/// Colour formats: the clipped rectangle's colours packed row by row.
///
/// Where GL 1.5 leaves the rounding to the implementation, this follows Mesa 22, whose
/// glReadPixels converts the stored integers without going through a float when it can:
/// - a stored n-bit value k means `k * (1 / (2^n - 1))` in f32 (`_mesa_unorm_to_float`);
/// - 32-bit integer types (UNSIGNED_INT, INT) and the 10-bit fields of
///   UNSIGNED_INT_10_10_10_2 / _2_10_10_10_REV take k converted integer to integer
///   ([`unorm_to_unorm`]), which an f32 cannot carry for 32 bits;
/// - LUMINANCE with those types: [`read_luminance_int32`];
/// - everything else goes through luz-pixel's float packing, which gives the same integers.
fn read_color(
    fb: &Framebuffer,
    layout: &ImageLayout,
    store: &PixelStore,
    clip: &Clip,
    format: PixelFormat,
    ty: PixelType,
    data: &mut [u8],
) -> GlResult {
    let cf = fb.color.format;
    if cf == ColorFormat::Rgba8 && format == PixelFormat::Rgba && ty == PixelType::UnsignedByte {
        return read_rgba8_direct(fb, layout, clip, data);
    }
    let fixed = !cf.is_float();
    if matches!(ty, PixelType::UnsignedInt | PixelType::Int) {
        if let Some(channels) = element_channels(format) {
            return read_color_int32(fb, layout, clip, channels, ty, store.swap_bytes, data);
        }
    }
    let mut colors = read_colors(fb, clip);
    if fixed
        && matches!(ty, PixelType::UnsignedInt | PixelType::Int)
        && matches!(format, PixelFormat::Luminance | PixelFormat::LuminanceAlpha)
    {
        return read_luminance_int32(layout, clip, &colors, format, ty, store.swap_bytes, data);
    }
    if fixed
        && matches!(
            ty,
            PixelType::UnsignedInt10_10_10_2 | PixelType::UnsignedInt2_10_10_10Rev
        )
    {
        // Quantize each channel as Mesa does (R, G, B to 10 bits, A to 2) and hand the packer
        // m / (2^b - 1), which it rounds back to m exactly.
        let bits = cf.channel_bits();
        let raws = read_raws(fb, clip);
        for (c, raw) in colors.iter_mut().zip(&raws) {
            for ch in 0..4 {
                let b = if ch == 3 { 2 } else { 10 };
                let max = (1u32 << b) - 1;
                let m = if bits[ch] == 0 {
                    max
                } else {
                    unorm_to_unorm(raw[ch], bits[ch], b)
                };
                c[ch] = m as f32 / max as f32;
            }
        }
    }
    for_each_clipped_row(layout, store, clip, data, |s, bytes, j| {
        let row = &colors[j * clip.w..(j + 1) * clip.w];
        pack_rgba(s, format, ty, clip.w as i32, 1, 1, row, bytes)
    })
}

/// glReadPixels with a pixel transfer that changes values (section 4.3.2 applies section
/// 3.6.5's operations): the values as floats (depths as d / (2^n - 1)), the transfer, the clamp
/// of the final conversion, then luz-pixel's packing. Mesa reads through its general path here
/// too.
#[allow(clippy::too_many_arguments)]
fn read_transferred(
    fb: &Framebuffer,
    st: &crate::state::State,
    layout: &ImageLayout,
    store: &PixelStore,
    clip: &Clip,
    format: PixelFormat,
    ty: PixelType,
    data: &mut [u8],
) -> GlResult {
    let (t, maps) = (&st.pixel_transfer, &st.pixel_maps);
    let (x, y, w, h) = (clip.x, clip.y, clip.w as i32, clip.h as i32);
    match format {
        PixelFormat::DepthComponent => {
            let mut v = luz_fragment::read_depth(fb, x, y, w, h)?;
            luz_pixel::transfer_depth(t, &mut v);
            v.iter_mut().for_each(|z| *z = if *z > 0.0 { z.min(1.0) } else { 0.0 });
            for_each_clipped_row(layout, store, clip, data, |s, bytes, j| {
                luz_pixel::pack_depth(s, format, ty, w, 1, 1, &v[j * clip.w..(j + 1) * clip.w], bytes)
            })
        }
        PixelFormat::StencilIndex => {
            let mut v = luz_fragment::read_stencil(fb, x, y, w, h)?;
            luz_pixel::transfer_stencil(t, maps, &mut v);
            for_each_clipped_row(layout, store, clip, data, |s, bytes, j| {
                pack_stencil(s, format, ty, w, 1, 1, &v[j * clip.w..(j + 1) * clip.w], bytes)
            })
        }
        _ => {
            let mut v = read_colors(fb, clip);
            luz_pixel::transfer_rgba(t, maps, &mut v);
            v.iter_mut().for_each(|c| *c = c.map(|x| if x > 0.0 { x.min(1.0) } else { 0.0 }));
            for_each_clipped_row(layout, store, clip, data, |s, bytes, j| {
                pack_rgba(s, format, ty, w, 1, 1, &v[j * clip.w..(j + 1) * clip.w], bytes)
            })
        }
    }
}

/// The stored values of the clipped rectangle, bottom row first.
fn read_raws(fb: &Framebuffer, clip: &Clip) -> Vec<[u32; 4]> {
    let mut out = Vec::with_capacity(clip.w * clip.h);
    for j in 0..clip.h {
        let row = fb.index(clip.x, clip.y + j as i32);
        out.extend((row..row + clip.w).map(|i| fb.raw_at(i)));
    }
    out
}

/// The colours of the clipped rectangle as Mesa reads them: a fixed-point n-bit value k is
/// `k * (1 / (2^n - 1))` in f32, a missing alpha 1; a float buffer's values as stored.
fn read_colors(fb: &Framebuffer, clip: &Clip) -> Vec<[f32; 4]> {
    let cf = fb.color.format;
    let bits = cf.channel_bits();
    let scale = bits.map(|b| {
        if b == 0 || b >= 32 {
            1.0
        } else {
            1.0 / ((1u32 << b) - 1) as f32
        }
    });
    read_raws(fb, clip)
        .into_iter()
        .map(|raw| {
            if cf.is_float() {
                raw.map(f32::from_bits)
            } else {
                core::array::from_fn(|ch| {
                    if bits[ch] == 0 {
                        1.0
                    } else {
                        raw[ch] as f32 * scale[ch]
                    }
                })
            }
        })
        .collect()
}

/// Mesa's `_mesa_unorm_to_unorm`: an n-bit normalized value to m bits. Widening multiplies by
/// (2^m - 1) / (2^n - 1) in integers and fills the rest by bit replication; narrowing rounds to
/// the nearest (2^n - 1 is odd, so there are no ties).
fn unorm_to_unorm(k: u32, n: u32, m: u32) -> u32 {
    let max = |b: u32| (1u64 << b) - 1;
    let k = (k as u64).min(max(n));
    let v = match n.cmp(&m) {
        core::cmp::Ordering::Less => {
            let fill = if !m.is_multiple_of(n) {
                k >> (n - m % n)
            } else {
                0
            };
            k * (max(m) / max(n)) + fill
        }
        core::cmp::Ordering::Greater => (k * max(m) + (1u64 << (n - 1)) - 1) / max(n),
        core::cmp::Ordering::Equal => k,
    };
    v as u32
}

/// For a format whose elements are single channels (not luminance), the channel of each
/// element in memory order (table 3.6).
fn element_channels(format: PixelFormat) -> Option<&'static [usize]> {
    Some(match format {
        PixelFormat::Red => &[0],
        PixelFormat::Green => &[1],
        PixelFormat::Blue => &[2],
        PixelFormat::Alpha => &[3],
        PixelFormat::Rgb => &[0, 1, 2],
        PixelFormat::Rgba => &[0, 1, 2, 3],
        PixelFormat::Bgr => &[2, 1, 0],
        PixelFormat::Bgra => &[2, 1, 0, 3],
        _ => return None,
    })
}

/// LUMINANCE and LUMINANCE_ALPHA as UNSIGNED_INT or INT from a fixed-point buffer, as Mesa's
/// `_mesa_pack_luminance_from_rgba_float` computes them: L = (R + G) + B in f32 clamped to
/// [0, 1], then each of L (and A) times 2^32 - 1 (or 2^31 - 1) in f32, truncated. Where Mesa's
/// product overflows (a value of 1 gives 0 or INT_MIN there), luz saturates to the largest
/// value, as table 4.7 says.
#[allow(clippy::too_many_arguments)]
fn read_luminance_int32(
    layout: &ImageLayout,
    clip: &Clip,
    colors: &[[f32; 4]],
    format: PixelFormat,
    ty: PixelType,
    swap: bool,
    data: &mut [u8],
) -> GlResult {
    let n = if format == PixelFormat::LuminanceAlpha {
        2
    } else {
        1
    };
    let convert = |v: f32| -> u32 {
        if ty == PixelType::Int {
            (v * 2_147_483_647.0f32) as i32 as u32
        } else {
            (v * 4_294_967_295.0f32) as u32
        }
    };
    let group = n * 4;
    for j in 0..clip.h {
        let start = layout.row_start(clip.dy + j, 0) + clip.dx * group;
        let row = data
            .get_mut(start..start + clip.w * group)
            .ok_or(GlError::InvalidOperation)?;
        let src = &colors[j * clip.w..(j + 1) * clip.w];
        for (dst, c) in row.chunks_exact_mut(group).zip(src) {
            let l = (c[0] + c[1]) + c[2];
            let l = if l > 0.0 { l.min(1.0) } else { 0.0 };
            write_element(&mut dst[..4], convert(l), swap);
            if n == 2 {
                write_element(&mut dst[4..], convert(c[3]), swap);
            }
        }
    }
    Ok(())
}

/// UNSIGNED_INT and INT, 4-byte elements swapped if SWAP_BYTES, as Mesa computes them: from a
/// fixed-point buffer k is widened to 32 bits (unsigned) or 31 bits (signed: table 4.7's
/// ((2^32 - 1) f - 1) / 2 for f = k / (2^n - 1), Mesa's `_mesa_unorm_to_snorm`); from a float
/// buffer the clamped value times 2^32 - 1 (or 2^31 - 1) in f32, rounded to nearest even
/// (`_mesa_float_to_unorm` / `_snorm`), saturating where Mesa's product overflows.
#[allow(clippy::too_many_arguments)]
fn read_color_int32(
    fb: &Framebuffer,
    layout: &ImageLayout,
    clip: &Clip,
    channels: &[usize],
    ty: PixelType,
    swap: bool,
    data: &mut [u8],
) -> GlResult {
    let cf = fb.color.format;
    let bits = cf.channel_bits();
    let signed = ty == PixelType::Int;
    let m = if signed { 31 } else { 32 };
    let convert = |raw: u32, ch: usize| -> u32 {
        if cf.is_float() {
            let x = f32::from_bits(raw);
            if signed {
                let x = if x.is_nan() { 0.0 } else { x.clamp(-1.0, 1.0) };
                (x * 2_147_483_647.0f32).round_ties_even() as i32 as u32
            } else {
                let x = if x > 0.0 { x.min(1.0) } else { 0.0 };
                (x * 4_294_967_295.0f32).round_ties_even() as u32
            }
        } else if bits[ch] == 0 {
            ((1u64 << m) - 1) as u32
        } else {
            unorm_to_unorm(raw, bits[ch], m)
        }
    };
    let raws = read_raws(fb, clip);
    let group = channels.len() * 4;
    for j in 0..clip.h {
        let start = layout.row_start(clip.dy + j, 0) + clip.dx * group;
        let row = data
            .get_mut(start..start + clip.w * group)
            .ok_or(GlError::InvalidOperation)?;
        let src = &raws[j * clip.w..(j + 1) * clip.w];
        for (dst, raw) in row.chunks_exact_mut(group).zip(src) {
            for (e, &ch) in dst.chunks_exact_mut(4).zip(channels) {
                write_element(e, convert(raw[ch], ch), swap);
            }
        }
    }
    Ok(())
}

/// RGBA / UNSIGNED_BYTE from an RGBA8 buffer: the stored bytes are the packed bytes (k / 255
/// converts back to k), so rows are copied. Agrees with the general path (tested).
fn read_rgba8_direct(
    fb: &Framebuffer,
    layout: &ImageLayout,
    clip: &Clip,
    data: &mut [u8],
) -> GlResult {
    let fb_row = fb.width as usize * 4;
    let n = clip.w * 4;
    for j in 0..clip.h {
        let src = (clip.y as usize + j) * fb_row + clip.x as usize * 4;
        let dst = layout.row_start(clip.dy + j, 0) + clip.dx * 4;
        let (Some(s), Some(d)) = (fb.color.data.get(src..src + n), data.get_mut(dst..dst + n))
        else {
            return Err(GlError::InvalidOperation);
        };
        d.copy_from_slice(s);
    }
    Ok(())
}

/// DEPTH_COMPONENT. GL 1.5 leaves the precision of the conversion open (the value passes
/// through a float in [0, 1]); for 16- and 24-bit buffers the bytes are Mesa 22's
/// ([`mesa_depth_element`]), for a 32-bit buffer (which Mesa's OSMesa never makes) the exact
/// integer conversion of luz-pixel's `pack_depth_fixed`.
fn read_depth(
    fb: &Framebuffer,
    layout: &ImageLayout,
    store: &PixelStore,
    clip: &Clip,
    ty: PixelType,
    data: &mut [u8],
) -> GlResult {
    let db = fb.depth.as_ref().ok_or(GlError::InvalidOperation)?;
    let width = fb.width as usize;
    let size = ty.size();
    for_each_clipped_row(layout, store, clip, data, |s, bytes, j| {
        let start = (clip.y as usize + j) * width + clip.x as usize;
        let row = db
            .data
            .get(start..start + clip.w)
            .ok_or(GlError::InvalidOperation)?;
        if db.bits > 24 {
            let d = PixelFormat::DepthComponent;
            return pack_depth_fixed(s, d, ty, clip.w as i32, 1, 1, row, db.bits, bytes);
        }
        let out = bytes
            .get_mut(..clip.w * size)
            .ok_or(GlError::InvalidOperation)?;
        for (e, &z) in out.chunks_exact_mut(size).zip(row) {
            let v = mesa_depth_element(z, db.bits, ty, store.swap_bytes);
            write_element(e, v, store.swap_bytes);
        }
        Ok(())
    })
}

/// Writes the low `e.len()` (1, 2 or 4) bytes of `v` as one native-endian element, swapped if
/// `swap`.
fn write_element(e: &mut [u8], v: u32, swap: bool) {
    match e.len() {
        1 => e[0] = v as u8,
        2 => {
            let v = v as u16;
            e.copy_from_slice(&if swap { v.swap_bytes() } else { v }.to_ne_bytes());
        }
        _ => e.copy_from_slice(&if swap { v.swap_bytes() } else { v }.to_ne_bytes()),
    }
}

/// A depth value `z` of a 16- or 24-bit buffer as Mesa 22 packs it into an element of type `ty`
/// (the raw bits, 1, 2 or 4 bytes of them used). Mesa reads UNSIGNED_INT without byte swapping
/// straight from the integer, widened by bit replication (`_mesa_unpack_uint_z_row`); every
/// other case goes through the f32 d = z / (2^n - 1) (`_mesa_unpack_float_z_row`) and its
/// float-to-integer macros (`_mesa_pack_depth_span`), which truncate except for
/// UNSIGNED_SHORT, which rounds to nearest even. Checked against llvmpipe for every type.
fn mesa_depth_element(z: u32, bits: u32, ty: PixelType, swap: bool) -> u32 {
    let max = (1u32 << bits) - 1;
    let z = z.min(max);
    let d = if bits == 16 {
        z as f32 * (1.0 / 65535.0f32)
    } else {
        (z as f64 * (1.0 / max as f64)) as f32
    };
    match ty {
        PixelType::UnsignedInt if !swap => (z << (32 - bits)) | (z >> (2 * bits - 32)),
        PixelType::UnsignedInt => (d as f64 * 4_294_967_295.0) as u32,
        PixelType::UnsignedByte => (d * 255.0) as u32,
        PixelType::Byte => (((d * 255.0) as i32 - 1) / 2) as u32,
        PixelType::UnsignedShort => (d * 65535.0).round_ties_even() as u32,
        PixelType::Short => (((d * 65535.0) as i32 - 1) / 2) as u32,
        PixelType::Int => (2_147_483_647.0 * d as f64) as i32 as u32,
        _ => d.to_bits(),
    }
}

/// STENCIL_INDEX: the 8-bit stencil values as indices (table 4.6 masks them to the type).
fn read_stencil(
    fb: &Framebuffer,
    layout: &ImageLayout,
    store: &PixelStore,
    clip: &Clip,
    ty: PixelType,
    data: &mut [u8],
) -> GlResult {
    let values = luz_fragment::read_stencil(fb, clip.x, clip.y, clip.w as i32, clip.h as i32)?;
    for_each_clipped_row(layout, store, clip, data, |s, bytes, j| {
        let row = &values[j * clip.w..(j + 1) * clip.w];
        pack_stencil(
            s,
            PixelFormat::StencilIndex,
            ty,
            clip.w as i32,
            1,
            1,
            row,
            bytes,
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::ContextConfig;
    use crate::state::raster::PrimitiveMode;
    use luz_pixel::PixelStoreParam as P;
    use PixelFormat as F;
    use PixelType as T;

    /// A 3 x 2 context whose pixel (x, y) has colour bytes (10 x + 100 y + 1, +2, +3, +4),
    /// depth `DEPTHS[3 y + x]` and stencil 16 y + x.
    fn ctx(config: ContextConfig) -> Context {
        let mut c = Context::new(config, None);
        c.bind_drawable(3, 2).unwrap();
        {
            let mut fb = c.framebuffer().unwrap();
            if fb.color.format == ColorFormat::Rgba8 {
                for y in 0..2u8 {
                    for x in 0..3u8 {
                        let i = (y as usize * 3 + x as usize) * 4;
                        let base = 10 * x + 100 * y;
                        fb.color.data[i..i + 4].copy_from_slice(&[
                            base + 1,
                            base + 2,
                            base + 3,
                            base + 4,
                        ]);
                    }
                }
            }
            if let Some(db) = fb.depth.as_mut() {
                for (i, d) in db.data.iter_mut().enumerate() {
                    *d = DEPTHS[i];
                }
            }
            if let Some(sb) = fb.stencil.as_mut() {
                for (i, s) in sb.data.iter_mut().enumerate() {
                    *s = (16 * (i / 3) + i % 3) as u8;
                }
            }
        }
        c
    }

    /// Stored 24-bit depths, by pixel index.
    const DEPTHS: [u32; 6] = [0, 1, 0x80_0000, 0x7F_FFFF, 0xFF_FFFE, 0xFF_FFFF];

    fn full() -> ContextConfig {
        ContextConfig {
            color: ColorFormat::Rgba8,
            depth_bits: 24,
            stencil_bits: 8,
            accum_bits: 0,
            double_buffered: false,
        }
    }

    fn px(x: u8, y: u8) -> [u8; 4] {
        let b = 10 * x + 100 * y;
        [b + 1, b + 2, b + 3, b + 4]
    }

    /// Reads into a buffer of `len` bytes that starts as 0xEE everywhere.
    #[allow(clippy::too_many_arguments)]
    fn read(c: &Context, x: i32, y: i32, w: i32, h: i32, f: F, t: T, len: usize) -> Vec<u8> {
        let extent = c.read_pixels_extent(w, h, f, t).unwrap();
        assert_eq!(extent, len, "extent of {f:?} {t:?} {w}x{h}");
        let mut data = vec![0xEE; len];
        c.read_pixels(x, y, w, h, f, t, &mut data).unwrap();
        data
    }

    #[test]
    fn rgba_ubyte_rows_bottom_up() {
        let c = ctx(full());
        let d = read(&c, 0, 0, 3, 2, F::Rgba, T::UnsignedByte, 24);
        let want: Vec<u8> = [(0, 0), (1, 0), (2, 0), (0, 1), (1, 1), (2, 1)]
            .iter()
            .flat_map(|&(x, y)| px(x, y))
            .collect();
        assert_eq!(d, want);
    }

    #[test]
    fn rgb_rows_padded_to_the_alignment_keep_the_padding() {
        let mut c = ctx(full());
        // 3 pixels of 3 bytes: 9, padded to 12 by the default alignment 4; the last row is 9.
        let d = read(&c, 0, 0, 3, 2, F::Rgb, T::UnsignedByte, 21);
        assert_eq!(d[..9], [1, 2, 3, 11, 12, 13, 21, 22, 23]);
        assert_eq!(d[9..12], [0xEE; 3]);
        assert_eq!(d[12..], [101, 102, 103, 111, 112, 113, 121, 122, 123]);
        // Alignment 2: rows of 10.
        c.pixel_store(Direction::Pack, P::Alignment, 2).unwrap();
        let d = read(&c, 1, 0, 3, 2, F::Rgb, T::UnsignedByte, 19);
        assert_eq!(d[..6], [11, 12, 13, 21, 22, 23]);
        assert_eq!(
            d[6..10],
            [0xEE; 4],
            "pixel 2 of the row is outside, then padding"
        );
        assert_eq!(d[10..16], [111, 112, 113, 121, 122, 123]);
        assert_eq!(d[16..], [0xEE; 3]);
    }

    #[test]
    fn row_length_and_skips_place_the_image() {
        let mut c = ctx(full());
        for (p, v) in [
            (P::RowLength, 5),
            (P::SkipPixels, 1),
            (P::SkipRows, 1),
            (P::Alignment, 8),
        ] {
            c.pixel_store(Direction::Pack, p, v).unwrap();
        }
        // Rows of 5 * 4 = 20 bytes, padded to 24; start 24 + 4; the last row ends 8 bytes in.
        let d = read(&c, 1, 0, 2, 2, F::Rgba, T::UnsignedByte, 60);
        assert_eq!(d[..28], [0xEE; 28]);
        assert_eq!(d[28..36], [px(1, 0), px(2, 0)].concat());
        assert_eq!(d[36..52], [0xEE; 16]);
        assert_eq!(d[52..60], [px(1, 1), px(2, 1)].concat());
        // SKIP_IMAGES and IMAGE_HEIGHT do not apply to glReadPixels.
        c.pixel_store(Direction::Pack, P::SkipImages, 3).unwrap();
        c.pixel_store(Direction::Pack, P::ImageHeight, 7).unwrap();
        assert_eq!(read(&c, 1, 0, 2, 2, F::Rgba, T::UnsignedByte, 60), d);
    }

    #[test]
    fn pixels_outside_the_framebuffer_are_left_alone() {
        let c = ctx(full());
        // A 4 x 3 rectangle at (-1, -1): its pixels (1..3, 1..2) are framebuffer (0..2, 0..1).
        let d = read(&c, -1, -1, 4, 3, F::Rgba, T::UnsignedByte, 48);
        let mut want = vec![0xEE; 48];
        for (j, y) in [(1usize, 0u8), (2, 1)] {
            for (i, x) in [(1usize, 0u8), (2, 1), (3, 2)] {
                want[(j * 4 + i) * 4..][..4].copy_from_slice(&px(x, y));
            }
        }
        assert_eq!(d, want);
        // Entirely outside, or with corners far beyond i32 sums: nothing is written.
        assert_eq!(read(&c, 3, 0, 1, 1, F::Rgba, T::UnsignedByte, 4), [0xEE; 4]);
        assert_eq!(
            read(&c, i32::MAX, i32::MAX, 2, 2, F::Rgba, T::UnsignedByte, 16),
            [0xEE; 16]
        );
        let d = read(&c, i32::MIN, 1, 1, 1, F::Rgba, T::UnsignedByte, 4);
        assert_eq!(d, [0xEE; 4]);
        // The same through the general path (RGBA / UNSIGNED_SHORT).
        let d = read(&c, 2, 1, 2, 1, F::Rgba, T::UnsignedShort, 16);
        let r = |b: u8| (b as u16 * 257).to_ne_bytes();
        let p = px(2, 1);
        assert_eq!(d[..8], [r(p[0]), r(p[1]), r(p[2]), r(p[3])].concat());
        assert_eq!(d[8..], [0xEE; 8]);
    }

    #[test]
    fn packed_float_and_luminance_types() {
        let mut c = ctx(full());
        c.pixel_store(Direction::Pack, P::Alignment, 1).unwrap();
        let d = read(&c, 1, 1, 1, 1, F::Bgra, T::UnsignedInt8_8_8_8Rev, 4);
        // Bits 0..8 hold B, then G, R, A.
        let p = px(1, 1);
        assert_eq!(
            d,
            u32::from_le_bytes([p[2], p[1], p[0], p[3]]).to_ne_bytes()
        );
        let d = read(&c, 0, 0, 1, 1, F::Rgb, T::Float, 12);
        // k * (1 / 255) in f32, as Mesa: 3 * (1 / 255) is one ulp above 3 / 255.
        let third = 3.0 * (1.0f32 / 255.0);
        assert_eq!(third.to_bits(), (3.0f32 / 255.0).to_bits() + 1);
        let want: Vec<u8> = [1.0f32 / 255.0, 2.0 / 255.0, third]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        assert_eq!(d, want);
        // L = R + G + B: 1 + 2 + 3 = 6; 121 + 122 + 123 > 255 clamps to 255.
        let d = read(&c, 0, 0, 3, 2, F::Luminance, T::UnsignedByte, 6);
        assert_eq!(d, [6, 36, 66, 255, 255, 255]);
        let d = read(&c, 0, 0, 1, 1, F::LuminanceAlpha, T::UnsignedByte, 2);
        assert_eq!(d, [6, 4]);
        // Swapped bytes.
        c.pixel_store(Direction::Pack, P::SwapBytes, 1).unwrap();
        let d = read(&c, 0, 0, 1, 1, F::Red, T::UnsignedShort, 2);
        assert_eq!(d, (257u16).swap_bytes().to_ne_bytes());
    }

    #[test]
    fn depth_reads_as_mesa_reads_it() {
        let mut c = ctx(full());
        let d = read(&c, 0, 0, 3, 2, F::DepthComponent, T::UnsignedInt, 24);
        let got: Vec<u32> = d
            .chunks(4)
            .map(|b| u32::from_ne_bytes(b.try_into().unwrap()))
            .collect();
        // z / (2^24 - 1) * (2^32 - 1), nearest: z * 256 + z / 2^16 rounded.
        assert_eq!(
            got,
            [0, 256, 0x8000_0080, 0x7FFF_FF7F, 0xFFFF_FEFF, 0xFFFF_FFFF]
        );
        let d = read(&c, 0, 0, 3, 2, F::DepthComponent, T::Float, 24);
        let got: Vec<f32> = d
            .chunks(4)
            .map(|b| f32::from_ne_bytes(b.try_into().unwrap()))
            .collect();
        let want: Vec<f32> = DEPTHS
            .iter()
            .map(|&z| (z as f64 / 16777215.0) as f32)
            .collect();
        assert_eq!(got, want);
        // Unsigned short, with a skip and clipping at the right edge.
        c.pixel_store(Direction::Pack, P::SkipPixels, 1).unwrap();
        let d = read(&c, 2, 0, 2, 1, F::DepthComponent, T::UnsignedShort, 6);
        assert_eq!(d[..2], [0xEE; 2]);
        assert_eq!(d[2..4], 0x8000u16.to_ne_bytes());
        assert_eq!(d[4..], [0xEE; 2]);
    }

    #[test]
    fn integer_conversions_match_mesa() {
        // Values observed from Mesa 22 llvmpipe's glReadPixels of an RGBA8 buffer.
        assert_eq!(unorm_to_unorm(204, 8, 10), 819); // 818.4 exactly; 4 k + k / 64
        assert_eq!(unorm_to_unorm(51, 8, 10), 204); // 204.6 exactly
        assert_eq!(unorm_to_unorm(128, 8, 32), 0x8080_8080);
        assert_eq!(unorm_to_unorm(255, 8, 32), u32::MAX);
        assert_eq!(unorm_to_unorm(191, 8, 31), 1_608_507_359); // INT
        assert_eq!(unorm_to_unorm(255, 8, 31), i32::MAX as u32);
        assert_eq!(unorm_to_unorm(255, 8, 2), 3);
        assert_eq!(unorm_to_unorm(127, 8, 2), 1); // 1.494
        assert_eq!(unorm_to_unorm(128, 8, 4), 8); // 7.53
        assert_eq!(unorm_to_unorm(31, 5, 16), 65535);
        assert_eq!(unorm_to_unorm(1000, 8, 8), 255, "out of range saturates");
        // Depth 0.7 cleared into 24 bits is 0xB33332: exact nearest 0xB333_32B2, Mesa's
        // replication 0xB333_32B3, its float path (with SWAP_BYTES) 0xB333_32FF.
        let z = |z, ty, swap| mesa_depth_element(z, 24, ty, swap);
        assert_eq!(z(0xB3_3332, T::UnsignedInt, false), 0xB333_32B3);
        assert_eq!(z(0xB3_3332, T::UnsignedInt, true), 0xB333_32FF);
        assert_eq!(z(0x9F_FFFF, T::UnsignedInt, true), 0x9FFF_FFFF);
        assert_eq!(z(0xFF_FFFF, T::UnsignedInt, true), u32::MAX);
        assert_eq!(z(0xFF_FFFF, T::UnsignedInt, false), u32::MAX);
        assert_eq!(z(0, T::UnsignedInt, true), 0);
        assert_eq!(
            mesa_depth_element(0x8001, 16, T::UnsignedInt, false),
            0x8001_8001
        );
        // The truncating types: 0x800000 is 0.50000003, times 255 is 127.5.., kept as 127.
        assert_eq!(z(0x80_0000, T::UnsignedByte, false), 127);
        assert_eq!(z(0xFF_FFFF, T::UnsignedByte, false), 255);
        assert_eq!(z(0x80_0000, T::Byte, false), 63);
        assert_eq!(z(0, T::Byte, false), 0, "(0 - 1) / 2 truncates to 0");
        assert_eq!(z(0xFF_FFFF, T::Short, false), 32767);
        assert_eq!(z(0x80_0000, T::UnsignedShort, false), 32768);
        assert_eq!(z(0xFF_FFFF, T::Int, false), i32::MAX as u32);
        assert_eq!(f32::from_bits(z(0xFF_FFFF, T::Float, false)), 1.0);
    }

    #[test]
    fn int32_and_10_bit_colours_are_converted_in_integers() {
        let mut c = ctx(full());
        c.pixel_store(Direction::Pack, P::Alignment, 1).unwrap();
        // Pixel (1, 1) is (111, 112, 113, 114).
        let d = read(&c, 1, 1, 1, 1, F::Bgr, T::UnsignedInt, 12);
        let want: Vec<u8> = [113u32, 112, 111]
            .iter()
            .flat_map(|&k| (k * 0x0101_0101).to_ne_bytes())
            .collect();
        assert_eq!(d, want);
        let d = read(&c, 1, 1, 1, 1, F::Alpha, T::Int, 4);
        assert_eq!(d, (114 * 8_421_504 + 57i32).to_ne_bytes());
        // 10_10_10_2: R, G, B = 4 k + k / 64 = 445, 449, 453; A = (114 * 3 + 127) / 255 = 1.
        let d = read(&c, 1, 1, 1, 1, F::Rgba, T::UnsignedInt10_10_10_2, 4);
        assert_eq!(d, (445u32 << 22 | 449 << 12 | 453 << 2 | 1).to_ne_bytes());
        let d = read(&c, 1, 1, 1, 1, F::Bgra, T::UnsignedInt2_10_10_10Rev, 4);
        assert_eq!(d, (1u32 << 30 | 445 << 20 | 449 << 10 | 453).to_ne_bytes());
        c.pixel_store(Direction::Pack, P::SwapBytes, 1).unwrap();
        let d = read(&c, 1, 1, 1, 1, F::Red, T::UnsignedInt, 4);
        assert_eq!(d, (111u32 * 0x0101_0101).swap_bytes().to_ne_bytes());
    }

    #[test]
    fn a_buffer_without_alpha_reads_alpha_as_one() {
        let mut c = Context::new(
            ContextConfig {
                color: ColorFormat::Rgb565,
                ..full()
            },
            None,
        );
        c.bind_drawable(1, 1).unwrap();
        // R = 31, G = 0, B = 16.
        c.framebuffer().unwrap().set_raw(0, [31, 0, 16, 0]);
        let d = read(&c, 0, 0, 1, 1, F::Rgba, T::UnsignedByte, 4);
        assert_eq!(d, [255, 0, 132, 255]); // 16 / 31 * 255 = 131.6
        let d = read(&c, 0, 0, 1, 1, F::Rgba, T::UnsignedInt, 16);
        let want: Vec<u8> = [u32::MAX, 0, unorm_to_unorm(16, 5, 32), u32::MAX]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        assert_eq!(d, want);
        assert_eq!(unorm_to_unorm(16, 5, 32), 16 * 138_547_332 + 2);
        let d = read(&c, 0, 0, 1, 1, F::Alpha, T::Int, 4);
        assert_eq!(d, i32::MAX.to_ne_bytes());
        let d = read(&c, 0, 0, 1, 1, F::Rgb, T::UnsignedShort5_6_5, 2);
        assert_eq!(d, (31u16 << 11 | 16).to_ne_bytes());
    }

    #[test]
    fn luminance_as_32_bit_integers() {
        let mut c = ctx(full());
        c.pixel_store(Direction::Pack, P::Alignment, 1).unwrap();
        // Pixel (0, 0): L = 6 / 255 (sum of Mesa's k * (1 / 255)), A = 4 / 255.
        let k = |v: u32| v as f32 * (1.0f32 / 255.0);
        let l = (k(1) + k(2)) + k(3);
        let d = read(&c, 0, 0, 1, 1, F::LuminanceAlpha, T::UnsignedInt, 8);
        let want = [
            (l * 4_294_967_295.0f32) as u32,
            (k(4) * 4_294_967_295.0f32) as u32,
        ];
        assert_eq!(d, [want[0].to_ne_bytes(), want[1].to_ne_bytes()].concat());
        // Pixel (2, 1) saturates: the largest value, not Mesa's overflow to 0 / INT_MIN.
        let d = read(&c, 2, 1, 1, 1, F::Luminance, T::UnsignedInt, 4);
        assert_eq!(d, u32::MAX.to_ne_bytes());
        let d = read(&c, 2, 1, 1, 1, F::Luminance, T::Int, 4);
        assert_eq!(d, i32::MAX.to_ne_bytes());
    }

    #[test]
    fn stencil_as_bytes_and_bitmap() {
        let mut c = ctx(full());
        let d = read(&c, 0, 0, 3, 2, F::StencilIndex, T::UnsignedByte, 7);
        assert_eq!(d, [0, 1, 2, 0xEE, 16, 17, 18]);
        // BITMAP keeps bit 0 of each value: row 0 is 0 1 0, row 1 is 0 1 0. With SKIP_PIXELS 6
        // the pixels are bits 6, 7 and 8 of each row, most significant bit first; ROW_LENGTH 16
        // makes rows 2 bytes long (without it they would be 1 byte and overlap, as the spec says).
        c.pixel_store(Direction::Pack, P::SkipPixels, 6).unwrap();
        c.pixel_store(Direction::Pack, P::RowLength, 16).unwrap();
        c.pixel_store(Direction::Pack, P::Alignment, 1).unwrap();
        let mut data = vec![0xFF, 0xFF, 0x00, 0x00];
        assert_eq!(
            c.read_pixels_extent(3, 2, F::StencilIndex, T::Bitmap),
            Ok(4)
        );
        c.read_pixels(0, 0, 3, 2, F::StencilIndex, T::Bitmap, &mut data)
            .unwrap();
        // Bit 6 (value 0) clears 0x02, bit 7 (value 1) sets 0x01, bit 8 (value 0) clears 0x80.
        assert_eq!(data, [0xFD, 0x7F, 0x01, 0x00]);
    }

    #[test]
    fn the_direct_path_agrees_with_the_general_one() {
        let c = ctx(full());
        {
            let mut fb = c.framebuffer().unwrap();
            fb.resize(16, 16).unwrap();
            for (i, b) in fb.color.data.iter_mut().enumerate() {
                *b = (i % 256) as u8;
            }
        }
        let (colors, stored) = {
            let fb = c.framebuffer().unwrap();
            (luz_fragment::read_rgba(&fb, 0, 0, 16, 16).unwrap(), fb.color.data.clone())
        };
        let mut general = vec![0u8; 1024];
        pack_rgba(
            &PixelStore::default(),
            F::Rgba,
            T::UnsignedByte,
            16,
            16,
            1,
            &colors,
            &mut general,
        )
        .unwrap();
        assert_eq!(
            read(&c, 0, 0, 16, 16, F::Rgba, T::UnsignedByte, 1024),
            general
        );
        assert_eq!(general, stored);
    }

    #[test]
    fn errors_change_nothing() {
        let mut c = ctx(full());
        let mut data = [0xEEu8; 64];
        let e = |c: &Context, w, h, f, t, data: &mut [u8]| c.read_pixels(0, 0, w, h, f, t, data);
        assert_eq!(
            e(&c, -1, 1, F::Rgba, T::UnsignedByte, &mut data),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            e(&c, -1, 1, F::Rgba, T::Bitmap, &mut data),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            e(&c, 1, 1, F::Rgba, T::Bitmap, &mut data),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            e(&c, 1, 1, F::Rgb, T::UnsignedShort4_4_4_4, &mut data),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            e(&c, 1, 1, F::DepthComponent, T::UnsignedByte3_3_2, &mut data),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            e(&c, 1, 1, F::ColorIndex, T::UnsignedByte, &mut data),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            e(&c, 1, 1, F::ColorIndex, T::Bitmap, &mut data),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            e(&c, 4, 4, F::Rgba, T::Float, &mut data),
            Err(GlError::InvalidOperation),
            "short data"
        );
        c.begin(PrimitiveMode::Points).unwrap();
        assert_eq!(
            e(&c, 1, 1, F::Rgba, T::UnsignedByte, &mut data),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            c.pixel_store(Direction::Pack, P::Alignment, 1),
            Err(GlError::InvalidOperation)
        );
        c.end().unwrap();
        assert_eq!(data, [0xEE; 64]);
        assert_eq!(c.state.pixel_store.pack.alignment, 4);
        assert_eq!(
            c.pixel_store(Direction::Pack, P::Alignment, 3),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.pixel_store(Direction::Unpack, P::SkipRows, -1),
            Err(GlError::InvalidValue)
        );
        c.pixel_store_f(Direction::Unpack, P::RowLength, 2.5)
            .unwrap();
        assert_eq!(c.state.pixel_store.unpack.row_length, 3);
        assert_eq!(c.state.pixel_store.pack.row_length, 0);
        assert_eq!(
            c.read_pixels_extent(i32::MAX, i32::MAX, F::Rgba, T::Float),
            Err(GlError::OutOfMemory)
        );

        let bare = ContextConfig {
            depth_bits: 0,
            stencil_bits: 0,
            ..full()
        };
        let c = ctx(bare);
        assert_eq!(
            c.read_pixels_extent(1, 1, F::DepthComponent, T::Float),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            c.read_pixels_extent(1, 1, F::StencilIndex, T::UnsignedByte),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(c.read_pixels_extent(0, 0, F::Rgba, T::UnsignedByte), Ok(0));
        let unbound = Context::new(full(), None);
        assert_eq!(
            unbound.read_pixels_extent(1, 1, F::Rgba, T::UnsignedByte),
            Err(GlError::InvalidOperation)
        );
    }

    #[test]
    fn float_buffer_reads_unclamped_floats_and_clamped_integers() {
        let c = {
            let mut c = Context::new(
                ContextConfig {
                    color: ColorFormat::RgbaF32,
                    ..full()
                },
                None,
            );
            c.bind_drawable(1, 1).unwrap();
            let raw = [2.0f32, -0.5, 0.25, 1.0].map(f32::to_bits);
            c.framebuffer().unwrap().set_raw(0, raw);
            c
        };
        let d = read(&c, 0, 0, 1, 1, F::Rgba, T::Float, 16);
        let want: Vec<u8> = [2.0f32, -0.5, 0.25, 1.0]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        assert_eq!(d, want);
        assert_eq!(
            read(&c, 0, 0, 1, 1, F::Rgba, T::UnsignedByte, 4),
            [255, 0, 64, 255]
        );
        // 32-bit types: clamped, times 2^32 - 1 in f32 (0.25 * 2^32), saturating at 1.
        let d = read(&c, 0, 0, 1, 1, F::Rgba, T::UnsignedInt, 16);
        let want: Vec<u8> = [u32::MAX, 0, 1 << 30, u32::MAX]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        assert_eq!(d, want);
        let d = read(&c, 0, 0, 1, 1, F::Rgba, T::Int, 16);
        let want: Vec<u8> = [i32::MAX, -(1 << 30), 1 << 29, i32::MAX]
            .iter()
            .flat_map(|v| v.to_ne_bytes())
            .collect();
        assert_eq!(d, want);
    }

    #[test]
    fn buffer_names_follow_the_visual() {
        let mut c = ctx(full());
        use ColorBufferName as B;
        for b in [B::Front, B::FrontLeft, B::Left, B::FrontAndBack, B::None] {
            c.draw_buffer(b).unwrap();
            assert_eq!(c.state.draw_buffer, b.to_gl());
        }
        for b in [
            B::Back,
            B::BackLeft,
            B::Right,
            B::FrontRight,
            B::BackRight,
            B::Aux(0),
        ] {
            assert_eq!(c.draw_buffer(b), Err(GlError::InvalidOperation), "{b:?}");
            assert_eq!(c.read_buffer(b), Err(GlError::InvalidOperation), "{b:?}");
        }
        assert_eq!(c.state.draw_buffer, gl::NONE);
        assert_eq!(c.read_buffer(B::None), Err(GlError::InvalidEnum));
        assert_eq!(c.read_buffer(B::FrontAndBack), Err(GlError::InvalidEnum));
        c.read_buffer(B::Left).unwrap();
        assert_eq!(c.state.read_buffer, gl::LEFT);
        let mut d = ctx(ContextConfig {
            double_buffered: true,
            ..full()
        });
        assert_eq!(d.state.draw_buffer, gl::BACK);
        d.draw_buffer(B::BackLeft).unwrap();
        d.read_buffer(B::Back).unwrap();
        assert_eq!(
            (d.state.draw_buffer, d.state.read_buffer),
            (gl::BACK_LEFT, gl::BACK)
        );
        for e in [
            gl::NONE,
            gl::FRONT,
            gl::BACK_RIGHT,
            gl::AUX0,
            gl::AUX3,
            gl::FRONT_AND_BACK,
        ] {
            assert_eq!(ColorBufferName::from_gl(e).map(B::to_gl), Some(e));
        }
        assert_eq!(ColorBufferName::from_gl(gl::AUX3 + 1), None);
    }

    #[test]
    fn draw_buffer_none_writes_no_colour() {
        let mut c = ctx(full());
        c.draw_buffer(ColorBufferName::None).unwrap();
        c.clear_color(luz_core::Vec4::new(1.0, 1.0, 1.0, 1.0))
            .unwrap();
        c.clear_depth(0.0).unwrap();
        let mask = luz_fragment::ClearMask {
            color: true,
            depth: true,
            ..Default::default()
        };
        c.clear(mask).unwrap();
        let d = read(&c, 0, 0, 1, 1, F::Rgba, T::UnsignedByte, 4);
        assert_eq!(d, px(0, 0), "colour kept");
        let d = read(&c, 0, 0, 1, 1, F::DepthComponent, T::UnsignedInt, 4);
        assert_eq!(d, [0; 4], "depth cleared");
        c.draw_buffer(ColorBufferName::Front).unwrap();
        c.clear(mask).unwrap();
        assert_eq!(read(&c, 0, 0, 1, 1, F::Rgba, T::UnsignedByte, 4), [255; 4]);
    }

    #[test]
    fn render_mode_and_sample_coverage() {
        let mut c = ctx(full());
        assert_eq!(c.render_mode(RenderMode::Render), Ok(0));
        // Without a selection or feedback buffer (crate::select).
        assert_eq!(
            c.render_mode(RenderMode::Select),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            c.render_mode(RenderMode::Feedback),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(c.render_mode, gl::RENDER);
        c.sample_coverage(1.5, true).unwrap();
        assert_eq!(
            (
                c.state.sample_coverage_value,
                c.state.sample_coverage_invert
            ),
            (1.0, true)
        );
        c.sample_coverage(-2.0, false).unwrap();
        assert_eq!(c.state.sample_coverage_value, 0.0);
        c.sample_coverage(f32::NAN, false).unwrap();
        assert_eq!(c.state.sample_coverage_value, 0.0);
        c.sample_coverage(0.25, false).unwrap();
        c.begin(PrimitiveMode::Points).unwrap();
        assert_eq!(c.sample_coverage(0.5, true), Err(GlError::InvalidOperation));
        assert_eq!(
            c.render_mode(RenderMode::Render),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            c.draw_buffer(ColorBufferName::Front),
            Err(GlError::InvalidOperation)
        );
        c.end().unwrap();
        assert_eq!(c.state.sample_coverage_value, 0.25);
    }
}
