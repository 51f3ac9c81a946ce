//! The framebuffer: colour, depth, stencil and accumulation buffers (OpenGL 1.5 section 4.1, 4.2).
//!
//! In: a size and the bits asked for. Out: zero-filled buffers, pixel (x, y) at index
//! `y * width + x` with row 0 the bottom row (window coordinates). Invariants: every buffer holds
//! exactly `width * height` pixels; allocation is checked and an impossible size is
//! `GlError::OutOfMemory`, never a panic. Depth is stored as n-bit unsigned integers
//! (section 2.11.1: window z in [0, 1] maps to round(z (2^n - 1))) with n = 16, 24 or 32; stencil
//! is 8 bits; the accumulation buffer is 16-bit signed per channel, value v meaning v / 32767,
//! as Mesa keeps it (MESA_FORMAT_RGBA_SNORM16).
//!
//! A double-buffered framebuffer has a front and a back colour buffer of one format (section
//! 4.2.1). `color` is always the *selected* one and every colour access in this crate goes
//! through it; [`Framebuffer::select_color`] swaps the two in O(1), so the engine selects the
//! buffer a command draws into or reads from before it runs, and code that reads or writes
//! colour needs no buffer argument. Invariant: `other` is `Some` exactly when the framebuffer
//! is double-buffered, and has the same format and size as `color`.

use crate::format::ColorFormat;
use luz_core::{GlError, GlResult};

/// The largest width or height luz allocates (Mesa's llvmpipe: OSMESA_MAX_WIDTH = 16384).
pub const MAX_DIMENSION: u32 = 16384;

/// The colour buffer: `width * height` pixels of `format`, tightly packed.
#[derive(Clone, Debug)]
pub struct ColorBuffer {
    pub format: ColorFormat,
    pub data: Vec<u8>,
}

/// The depth buffer: one n-bit unsigned value per pixel, in a `u32`.
#[derive(Clone, Debug)]
pub struct DepthBuffer {
    pub bits: u32,
    pub data: Vec<u32>,
}

/// The stencil buffer: 8 bits per pixel.
#[derive(Clone, Debug)]
pub struct StencilBuffer {
    pub data: Vec<u8>,
}

/// The accumulation buffer: R, G, B, A as 16-bit signed values, v meaning v / 32767.
#[derive(Clone, Debug)]
pub struct AccumBuffer {
    pub data: Vec<[i16; 4]>,
}

/// One of the colour buffers of a framebuffer (luz has no stereo and no auxiliary buffers).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColorBufferId {
    Front,
    Back,
}

/// All buffers of one drawable.
#[derive(Clone, Debug)]
pub struct Framebuffer {
    pub width: u32,
    pub height: u32,
    /// The selected colour buffer (see the module header).
    pub color: ColorBuffer,
    /// The colour buffer not selected, in a double-buffered framebuffer.
    other: Option<ColorBuffer>,
    /// Which buffer `color` is.
    selected: ColorBufferId,
    pub depth: Option<DepthBuffer>,
    pub stencil: Option<StencilBuffer>,
    pub accum: Option<AccumBuffer>,
}

/// The bit counts glGetIntegerv reports (GL_RED_BITS ... GL_ACCUM_ALPHA_BITS).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Bits {
    pub red: u32,
    pub green: u32,
    pub blue: u32,
    pub alpha: u32,
    pub depth: u32,
    pub stencil: u32,
    pub accum_red: u32,
    pub accum_green: u32,
    pub accum_blue: u32,
    pub accum_alpha: u32,
}

/// The buffers Mesa's OSMesa gives for OSMesaCreateContextExt's `depthBits` and `stencilBits`
/// (src/gallium/frontends/osmesa: depth and stencil both asked: Z24_S8; stencil alone: S8;
/// depth >= 24 (32 included): Z24X8; depth >= 16: Z16; less: none). Returns (depth, stencil) bits
/// to pass to [`Framebuffer::new`].
pub fn osmesa_depth_stencil_bits(depth_bits: i32, stencil_bits: i32) -> (u32, u32) {
    if depth_bits > 0 && stencil_bits > 0 {
        (24, 8)
    } else if stencil_bits > 0 {
        (0, 8)
    } else if depth_bits >= 24 {
        (24, 0)
    } else if depth_bits >= 16 {
        (16, 0)
    } else {
        (0, 0)
    }
}

/// A zero-filled vector of `n` elements, or OutOfMemory.
pub(crate) fn checked_vec<T: Clone + Default>(n: usize) -> GlResult<Vec<T>> {
    let bytes = n.checked_mul(core::mem::size_of::<T>()).ok_or(GlError::OutOfMemory)?;
    if bytes > isize::MAX as usize {
        return Err(GlError::OutOfMemory);
    }
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| GlError::OutOfMemory)?;
    v.resize(n, T::default());
    Ok(v)
}

/// Window depth z to the stored n-bit value: round(z (2^n - 1)) after clamping z to [0, 1]
/// (sections 2.11.1 and 2.13.1). NaN becomes 0. 16 bits use the colour conversion's f32 method
/// (ties to even, as llvmpipe converts Z16: it differs from the f64 rounding in about 1 value
/// in 500); 24 and 32 bits are computed in f64 (which matched llvmpipe's Z24 on every value
/// tried).
#[inline]
pub fn depth_to_fixed(z: f32, bits: u32) -> u32 {
    if bits <= 16 {
        return crate::format::unorm_from_f32(z, bits);
    }
    let max = ((1u64 << bits) - 1) as f64;
    let z = if z > 0.0 { (z as f64).min(1.0) } else { 0.0 };
    // z * max is non-negative, so adding one half and truncating rounds half up, like
    // `round()`, without the libm call `round()` becomes on baseline x86-64.
    (z * max + 0.5) as u32
}

/// A stored n-bit depth value back to [0, 1].
#[inline]
pub fn depth_from_fixed(d: u32, bits: u32) -> f32 {
    (d as f64 / ((1u64 << bits) - 1) as f64) as f32
}

impl Framebuffer {
    /// Buffers of `width` x `height` pixels. `depth_bits`: 0 none, 1..=16 gives 16, 17..=24 gives
    /// 24, more gives 32 (for OSMesa pass the bits from [`osmesa_depth_stencil_bits`]);
    /// `stencil_bits` > 0 gives 8; `accum_bits` > 0 gives 16 signed bits per channel.
    /// A size over [`MAX_DIMENSION`] or memory that cannot be had is OutOfMemory.
    pub fn new(
        width: u32,
        height: u32,
        format: ColorFormat,
        depth_bits: u32,
        stencil_bits: u32,
        accum_bits: u32,
    ) -> GlResult<Framebuffer> {
        if width > MAX_DIMENSION || height > MAX_DIMENSION {
            return Err(GlError::OutOfMemory);
        }
        let n = width as usize * height as usize;
        let color_bytes = n.checked_mul(format.bytes_per_pixel()).ok_or(GlError::OutOfMemory)?;
        let color = ColorBuffer { format, data: checked_vec(color_bytes)? };
        let depth = match depth_bits {
            0 => None,
            1..=16 => Some(DepthBuffer { bits: 16, data: checked_vec(n)? }),
            17..=24 => Some(DepthBuffer { bits: 24, data: checked_vec(n)? }),
            _ => Some(DepthBuffer { bits: 32, data: checked_vec(n)? }),
        };
        let stencil = if stencil_bits > 0 { Some(StencilBuffer { data: checked_vec(n)? }) } else { None };
        let accum = if accum_bits > 0 { Some(AccumBuffer { data: checked_vec(n)? }) } else { None };
        Ok(Framebuffer { width, height, color, other: None, selected: ColorBufferId::Front, depth, stencil, accum })
    }

    /// As [`Framebuffer::new`], with a back colour buffer too when `double_buffered`; the back
    /// buffer is selected, as drawing starts there (section 4.2.1's default DRAW_BUFFER).
    pub fn with_buffers(
        width: u32,
        height: u32,
        format: ColorFormat,
        depth_bits: u32,
        stencil_bits: u32,
        accum_bits: u32,
        double_buffered: bool,
    ) -> GlResult<Framebuffer> {
        let mut fb = Framebuffer::new(width, height, format, depth_bits, stencil_bits, accum_bits)?;
        if double_buffered {
            let bytes = fb.color.data.len();
            fb.other = Some(ColorBuffer { format, data: checked_vec(bytes)? });
            fb.selected = ColorBufferId::Back;
        }
        Ok(fb)
    }

    pub fn double_buffered(&self) -> bool {
        self.other.is_some()
    }

    /// Which colour buffer `color` is.
    pub fn selected_color(&self) -> ColorBufferId {
        self.selected
    }

    /// Makes `color` the buffer `id`. Selecting the back buffer of a single-buffered
    /// framebuffer changes nothing (the engine never asks: glDrawBuffer refuses BACK there).
    pub fn select_color(&mut self, id: ColorBufferId) {
        if id != self.selected {
            if let Some(other) = self.other.as_mut() {
                std::mem::swap(&mut self.color, other);
                self.selected = id;
            }
        }
    }

    /// The colour buffer `id` without selecting it (the selected one on a single-buffered
    /// framebuffer).
    pub fn color_buffer(&self, id: ColorBufferId) -> &ColorBuffer {
        match &self.other {
            Some(other) if id != self.selected => other,
            _ => &self.color,
        }
    }

    /// Copies the back buffer into the front one (what glXSwapBuffers leaves: the front shows
    /// the finished image, the back keeps it, as in Mesa's xlib driver). Selection is kept.
    pub fn copy_back_to_front(&mut self) {
        if let Some(other) = self.other.as_mut() {
            match self.selected {
                ColorBufferId::Back => other.data.copy_from_slice(&self.color.data),
                ColorBufferId::Front => self.color.data.copy_from_slice(&other.data),
            }
        }
    }

    /// New zero-filled buffers of the same formats at a new size (OSMesaMakeCurrent with a new
    /// size, a window resize). On error the framebuffer is unchanged.
    pub fn resize(&mut self, width: u32, height: u32) -> GlResult {
        let b = self.bits();
        let mut fresh =
            Framebuffer::with_buffers(width, height, self.color.format, b.depth, b.stencil, b.accum_red, self.double_buffered())?;
        fresh.select_color(self.selected);
        *self = fresh;
        Ok(())
    }

    pub fn bits(&self) -> Bits {
        let [red, green, blue, alpha] = self.color.format.channel_bits();
        let accum = if self.accum.is_some() { 16 } else { 0 };
        Bits {
            red,
            green,
            blue,
            alpha,
            depth: self.depth.as_ref().map_or(0, |d| d.bits),
            stencil: if self.stencil.is_some() { 8 } else { 0 },
            accum_red: accum,
            accum_green: accum,
            accum_blue: accum,
            accum_alpha: accum,
        }
    }

    /// The index of pixel (x, y); the caller keeps (x, y) inside the buffer.
    #[inline]
    pub fn index(&self, x: i32, y: i32) -> usize {
        y as usize * self.width as usize + x as usize
    }

    /// Whether (x, y) is inside the buffer.
    #[inline]
    pub fn contains(&self, x: i32, y: i32) -> bool {
        x >= 0 && y >= 0 && (x as u32) < self.width && (y as u32) < self.height
    }

    /// The colour at pixel index `i`, as the format means it (alpha 1 without alpha bits).
    #[inline]
    pub fn color_at(&self, i: usize) -> [f32; 4] {
        let f = self.color.format;
        let bpp = f.bytes_per_pixel();
        f.decode(f.load_raw(&self.color.data[i * bpp..]))
    }

    /// The stored values at pixel index `i`.
    #[inline]
    pub fn raw_at(&self, i: usize) -> [u32; 4] {
        let f = self.color.format;
        let bpp = f.bytes_per_pixel();
        f.load_raw(&self.color.data[i * bpp..])
    }

    #[inline]
    pub fn set_raw(&mut self, i: usize, raw: [u32; 4]) {
        let f = self.color.format;
        let bpp = f.bytes_per_pixel();
        f.store_raw(&mut self.color.data[i * bpp..], raw);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn front_and_back_are_separate_and_selection_swaps() {
        let mut fb = Framebuffer::with_buffers(2, 1, ColorFormat::Rgba8, 0, 0, 0, true).unwrap();
        assert!(fb.double_buffered());
        assert_eq!(fb.selected_color(), ColorBufferId::Back);
        fb.color.data[0] = 7; // back
        fb.select_color(ColorBufferId::Front);
        assert_eq!(fb.color.data[0], 0);
        fb.color.data[0] = 9; // front
        assert_eq!(fb.color_buffer(ColorBufferId::Back).data[0], 7);
        assert_eq!(fb.color_buffer(ColorBufferId::Front).data[0], 9);
        // The swap copies back into front whichever is selected.
        fb.copy_back_to_front();
        assert_eq!(fb.color_buffer(ColorBufferId::Front).data[0], 7);
        fb.select_color(ColorBufferId::Back);
        fb.color.data[0] = 3;
        fb.copy_back_to_front();
        assert_eq!(fb.color_buffer(ColorBufferId::Front).data[0], 3);
        // A resize keeps both buffers and the selection.
        fb.resize(3, 3).unwrap();
        assert!(fb.double_buffered());
        assert_eq!(fb.selected_color(), ColorBufferId::Back);
        assert_eq!(fb.color_buffer(ColorBufferId::Front).data.len(), 36);
        // Single-buffered: one buffer, selecting Back changes nothing.
        let mut single = Framebuffer::new(1, 1, ColorFormat::Rgba8, 0, 0, 0).unwrap();
        single.color.data[0] = 5;
        single.select_color(ColorBufferId::Back);
        assert_eq!((single.selected_color(), single.color.data[0]), (ColorBufferId::Front, 5));
    }

    #[test]
    fn depth_conversion_at_0_half_1() {
        assert_eq!(depth_to_fixed(0.0, 16), 0);
        assert_eq!(depth_to_fixed(0.5, 16), 32768); // 32767.5 rounds up
        assert_eq!(depth_to_fixed(1.0, 16), 65535);
        assert_eq!(depth_to_fixed(0.0, 24), 0);
        assert_eq!(depth_to_fixed(0.5, 24), 8388608); // 8388607.5
        assert_eq!(depth_to_fixed(1.0, 24), 0xff_ffff);
        assert_eq!(depth_to_fixed(0.0, 32), 0);
        assert_eq!(depth_to_fixed(0.5, 32), 0x8000_0000); // 2147483647.5
        assert_eq!(depth_to_fixed(1.0, 32), 0xffff_ffff);
        assert_eq!(depth_to_fixed(-0.5, 24), 0);
        assert_eq!(depth_to_fixed(2.0, 24), 0xff_ffff);
        assert_eq!(depth_to_fixed(f32::NAN, 24), 0);
        assert_eq!(depth_from_fixed(0xff_ffff, 24), 1.0);
        assert_eq!(depth_from_fixed(0, 32), 0.0);
    }

    #[test]
    fn new_reports_bits_and_checks_size() {
        let fb = Framebuffer::new(4, 3, ColorFormat::Rgb565, 24, 8, 16).unwrap();
        assert_eq!(fb.color.data.len(), 24);
        let b = fb.bits();
        assert_eq!((b.red, b.green, b.blue, b.alpha), (5, 6, 5, 0));
        assert_eq!((b.depth, b.stencil, b.accum_red, b.accum_alpha), (24, 8, 16, 16));
        let fb = Framebuffer::new(2, 2, ColorFormat::Rgba8, 32, 0, 0).unwrap();
        assert_eq!(fb.bits().depth, 32);
        assert!(fb.stencil.is_none() && fb.accum.is_none());
        assert_eq!(Framebuffer::new(2, 2, ColorFormat::Rgba8, 8, 0, 0).unwrap().bits().depth, 16);
        assert_eq!(
            Framebuffer::new(MAX_DIMENSION + 1, 1, ColorFormat::Rgba8, 0, 0, 0).err(),
            Some(GlError::OutOfMemory)
        );
        assert!(checked_vec::<u64>(usize::MAX / 2).is_err());
        let mut fb = Framebuffer::new(0, 0, ColorFormat::RgbaF32, 16, 0, 0).unwrap();
        fb.resize(3, 2).unwrap();
        assert_eq!((fb.width, fb.height, fb.color.data.len()), (3, 2, 96));
        assert_eq!(fb.depth.as_ref().unwrap().data.len(), 6);
        assert_eq!(fb.resize(1, u32::MAX), Err(GlError::OutOfMemory));
        assert_eq!(fb.width, 3);
    }

    #[test]
    fn osmesa_choice_follows_mesa() {
        assert_eq!(osmesa_depth_stencil_bits(24, 8), (24, 8));
        assert_eq!(osmesa_depth_stencil_bits(16, 8), (24, 8));
        assert_eq!(osmesa_depth_stencil_bits(32, 0), (24, 0));
        assert_eq!(osmesa_depth_stencil_bits(16, 0), (16, 0));
        assert_eq!(osmesa_depth_stencil_bits(8, 0), (0, 0));
        assert_eq!(osmesa_depth_stencil_bits(0, 1), (0, 8));
        assert_eq!(osmesa_depth_stencil_bits(0, 0), (0, 0));
    }
}
