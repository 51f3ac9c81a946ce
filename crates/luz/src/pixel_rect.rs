//! Pixel rectangles and bitmaps drawn at the raster position: glDrawPixels (OpenGL 1.5 sections
//! 3.6.4, 3.6.5), glCopyPixels (4.3.3) and glBitmap (3.7).
//!
//! In: images already unpacked by the unpack store ([`PixelImage`], [`Context::unpack_pixel_image`],
//! [`Context::unpack_bitmap`]: display lists keep these, so the pixel store state of compile time
//! applies, section 5.4), the raster position, pixel zoom, pixel transfer and maps at execution
//! time, and the per-fragment state. Out: fragments through the per-fragment operations, or, for
//! STENCIL_INDEX, stencil values written directly.
//!
//! Rules (spec, and Mesa 22 where the spec leaves room):
//! - Nothing is drawn while the raster position is invalid (no error). glBitmap then does not
//!   move the raster position either (Mesa returns before). Outside RENDER mode nothing is
//!   drawn: feedback gets DRAW_PIXEL_TOKEN, COPY_PIXEL_TOKEN or BITMAP_TOKEN with the raster
//!   position (select.rs), selection nothing; the bitmap still moves the raster position.
//! - glDrawPixels and glCopyPixels place the image at the raster position rounded to the nearest
//!   integer, halves away from zero (Mesa's IROUND / lroundf, "to match SGI"); group (n, m) then
//!   covers the pixels whose centres (x + 1/2, y + 1/2) satisfy
//!   `x0 + zx n <= x + 1/2 < x0 + zx (n + 1)` (the two bounds swap for a negative zoom) and the
//!   same for y (section 3.6.4). A zero zoom draws nothing.
//! - glBitmap's lower-left corner is (floor(xrp - xorig + 1e-4), floor(yrp - yorig + 1e-4))
//!   (section 3.7; Mesa's epsilon); it is not zoomed. A bit of 1 makes a fragment.
//! - Colour groups: pixel transfer (scale, bias, MAP_COLOR), clamp to [0, 1]; COLOR_INDEX groups:
//!   INDEX_SHIFT / INDEX_OFFSET then the I_TO_R..I_TO_A maps. Each colour fragment is then
//!   textured with the raster position's texture coordinates (constant over the rectangle, so a
//!   texel per unit is sampled once, at the magnification level), gets the raster secondary
//!   colour (colour sum) and fog at the raster distance, and has the raster z as depth.
//! - DEPTH_COMPONENT: depth scale and bias, clamp; the fragments carry the raster colour
//!   unshaded (as Mesa's depth DrawPixels shader) and go through every per-fragment operation
//!   (with the depth test off nothing writes depth, section 4.1.6).
//! - STENCIL_INDEX: shift, offset and S_TO_S; values are written directly to the stencil buffer
//!   inside the scissor box through the stencil write mask, skipping the other fragment
//!   operations (section 4.3.1 writes stencil indices "as if" the stencil test passed and the
//!   depth test did not apply; Mesa writes them so).
//! - glCopyPixels reads the whole source first (so overlapping rectangles copy correctly), from
//!   the buffer READ_BUFFER names; source pixels outside the framebuffer are not drawn (Mesa
//!   clips the source rectangle and moves the destination with it).
//! - Fragments are clipped to the framebuffer and the scissor box before the per-fragment
//!   pipeline, as in draw.rs; colour goes to each buffer DRAW_BUFFER names.
//!
//! Framebuffer access is in two functions only: [`Context::with_draw_framebuffer`] and
//! [`Context::read_source`].

use crate::context::Context;
use crate::state::textures::target_index;
use luz_core::{GlError, GlResult, Vec4};
use luz_fragment::{depth_from_fixed, FragmentBatch, FragmentPipeline, Framebuffer};
use luz_pixel::{
    check_format_type, index_to_rgba, transfer_depth, transfer_index, transfer_rgba,
    transfer_stencil, unpack_depth_unclamped, unpack_index, unpack_rgba, unpack_stencil,
    ImageLayout, PixelFormat, PixelType,
};
use luz_raster::Rect;

/// The largest image (in pixels) luz unpacks or copies: beyond, GL_OUT_OF_MEMORY.
const MAX_IMAGE_PIXELS: u64 = 1 << 28;
/// The most pixels of a glDrawPixels image luz unpacks: 4096 x 4096, whose RGBA floats take
/// 256 MiB. The image is unpacked whole before it is drawn, so a larger one is GL_OUT_OF_MEMORY
/// rather than several GiB (Mesa draws such images; README says luz does not).
const MAX_UNPACKED_PIXELS: usize = 1 << 24;

/// The values of an unpacked image, before pixel transfer.
#[derive(Clone, Debug, PartialEq)]
pub enum ImageData {
    /// Colour formats after unpacking (L expanded, missing components filled).
    Rgba(Vec<[f32; 4]>),
    ColorIndex(Vec<u32>),
    /// Unclamped: the clamp follows depth scale and bias.
    Depth(Vec<f32>),
    Stencil(Vec<u32>),
}

/// A `width` x `height` image, row 0 at the bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelImage {
    pub width: usize,
    pub height: usize,
    pub data: ImageData,
}

/// glCopyPixels's `type` (section 4.3.3), and DEPTH_STENCIL (GL_EXT_packed_depth_stencil's,
/// which Mesa accepts in every context): depth and stencil copied together.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CopyPixelsType {
    Color,
    Depth,
    Stencil,
    DepthStencil,
}

impl CopyPixelsType {
    pub fn from_gl(e: u32) -> Option<CopyPixelsType> {
        Some(match e {
            luz_core::gl::COLOR => CopyPixelsType::Color,
            luz_core::gl::DEPTH => CopyPixelsType::Depth,
            luz_core::gl::STENCIL => CopyPixelsType::Stencil,
            luz_core::gl::DEPTH_STENCIL => CopyPixelsType::DepthStencil,
            _ => return None,
        })
    }
}

/// The values after pixel transfer, ready for fragments.
enum Transferred {
    Color(Vec<[f32; 4]>),
    Depth(Vec<f32>),
    Stencil(Vec<u32>),
}

/// `w` x `h` pixels, refused when negative or absurd.
fn checked_size(w: i32, h: i32) -> GlResult<(usize, usize)> {
    if w < 0 || h < 0 {
        return Err(GlError::InvalidValue);
    }
    if w as u64 * h as u64 > MAX_IMAGE_PIXELS {
        return Err(GlError::OutOfMemory);
    }
    Ok((w as usize, h as usize))
}

/// Round half away from zero (Mesa's IROUND), kept in f64: no saturation to the i32 range,
/// which would move a rectangle at +-1e38 by 1e38 onto the screen (with a zoom of -1e30 its
/// groups stay 1e38 away; [`zoom_map`] takes any finite origin).
fn round_away(v: f32) -> f64 {
    (v as f64).round()
}

fn clamp01(v: f32) -> f32 {
    if v > 0.0 {
        v.min(1.0)
    } else {
        0.0
    }
}

/// For each pixel coordinate in `[lo, hi)` (window pixels, clipped), the group of a row (or
/// column) of `n` groups at `origin` with zoom `z` whose span holds the pixel's centre, if any.
/// Returns the first pixel and the group of each pixel from there.
///
/// The work and the returned vector are bounded by the clip range `hi - lo` (the framebuffer
/// and scissor), never by the zoomed size `z * n`: the span's ends are clamped to `[lo, hi]` in
/// f64 before they become integers, so an origin of +-FLT_MAX or 1e15 and any zoom give a
/// range inside the clip (possibly empty), and a NaN origin gives no group.
fn zoom_map(origin: f64, z: f32, n: usize, lo: i32, hi: i32) -> (i32, Vec<Option<usize>>) {
    let z = z as f64;
    if z == 0.0 || n == 0 || lo >= hi || origin.is_nan() {
        return (lo, Vec::new());
    }
    let end = origin + z * n as f64;
    let (a, b) = if z > 0.0 {
        (origin, end)
    } else {
        (end, origin)
    };
    // Centres in [a, b): pixels ceil(a - 1/2) .. ceil(b - 1/2), clamped to [lo, hi] while
    // still in f64 (max and min also take a NaN end to the clip bound).
    let (lo_f, hi_f) = (lo as f64, hi as f64);
    let first_f = (a - 0.5).ceil().max(lo_f).min(hi_f);
    let last_f = (b - 0.5).ceil().min(hi_f).max(lo_f);
    if !(first_f < last_f) {
        return (lo, Vec::new());
    }
    // Both are integers in [lo, hi] now: the casts are exact and the difference fits.
    let (first, last) = (first_f as i32, last_f as i32);
    let mut groups = Vec::with_capacity((last as i64 - first as i64) as usize);
    for p in first..last {
        let t = (p as f64 + 0.5 - origin) / z;
        let g = if z > 0.0 { t.floor() } else { t.ceil() - 1.0 };
        groups.push((g >= 0.0 && g < n as f64).then_some(g as usize));
    }
    (first, groups)
}

/// What shading does to every colour fragment of a pixel rectangle or bitmap: the texels of the
/// enabled units at the raster texture coordinates, the raster secondary colour when colour sum
/// applies, and the fog blend at the raster distance.
struct RectShade {
    units: Vec<(luz_texture::TexEnv, luz_texture::BaseFormat, Vec4)>,
    texels: [Vec4; crate::limits::MAX_TEXTURE_UNITS],
    secondary: Option<[f32; 3]>,
    /// (fog factor, fog colour).
    fog: Option<(f32, Vec4)>,
}

impl RectShade {
    fn new(st: &crate::state::State) -> RectShade {
        let rp = &st.raster_pos;
        let mut units = Vec::new();
        let mut texels = [Vec4::ZERO; crate::limits::MAX_TEXTURE_UNITS];
        for (u, unit) in st.textures.units.iter().enumerate() {
            let Some(target) = unit.active_target() else {
                continue;
            };
            let tex = unit.bound[target_index(target)]
                .read()
                .unwrap_or_else(|e| e.into_inner());
            // An incomplete texture disables texturing on its unit (section 3.8.10).
            if !tex.is_complete() {
                continue;
            }
            let Some(base) = tex.env_base_format() else {
                continue;
            };
            let [s, t, r, q] = rp.tex_coords[u];
            let coord = if target == luz_texture::TextureTarget::CubeMap || q == 0.0 {
                [s, t, r]
            } else {
                [s / q, t / q, r / q]
            };
            let texel =
                luz_texture::Sampler::new(&tex, unit.env.lod_bias).sample(coord, &[[0.0; 3]; 2]);
            texels[u] = texel;
            units.push((unit.env, base, texel));
        }
        let color_sum = if st.lighting.enabled {
            st.lighting.model.color_control == luz_vertex::ColorControl::SeparateSpecularColor
        } else {
            st.color_sum
        };
        let sec = rp.secondary_color;
        let fog = st.fog.enabled.then(|| {
            let f = &st.fog;
            let factor = luz_fragment::fog_factor(f.mode, f.density, f.start, f.end, rp.distance);
            (clamp01(factor), f.color.clamp01())
        });
        RectShade {
            units,
            texels,
            secondary: color_sum.then_some([sec[0], sec[1], sec[2]]),
            fog,
        }
    }

    fn is_identity(&self) -> bool {
        self.units.is_empty() && self.secondary.is_none() && self.fog.is_none()
    }

    fn shade(&self, c: [f32; 4]) -> [f32; 4] {
        let primary = Vec4::new(c[0], c[1], c[2], c[3]);
        let mut v = primary;
        for (env, base, texel) in &self.units {
            v = luz_texture::apply_env(env, *base, v, primary, *texel, &self.texels);
        }
        if let Some(s) = self.secondary {
            v = Vec4::new(
                (v.x + s[0]).min(1.0),
                (v.y + s[1]).min(1.0),
                (v.z + s[2]).min(1.0),
                v.w,
            );
        }
        if let Some((f, fc)) = self.fog {
            v = Vec4::new(
                f * v.x + (1.0 - f) * fc.x,
                f * v.y + (1.0 - f) * fc.y,
                f * v.z + (1.0 - f) * fc.z,
                v.w,
            );
        }
        v.to_array()
    }
}

impl Context {
    // ---- unpacking (at the call, or at compile time for display lists) ----

    /// How many client bytes a glDrawPixels image of this size, format and type spans under the
    /// unpack state (0 for an empty image). Errors: InvalidValue for a negative size, the pair's
    /// error ([`check_format_type`]), OutOfMemory for an absurd size.
    pub fn pixel_image_extent(
        &self,
        w: i32,
        h: i32,
        format: PixelFormat,
        ty: PixelType,
    ) -> GlResult<usize> {
        // Between glBegin and glEnd the command is an error and reads nothing (the program cannot
        // query the unpack state there to size its buffer, so no extent may be trusted), unless a
        // list is compiled (GL_COMPILE_AND_EXECUTE): the list keeps the image, as Mesa's does.
        self.refuse_in_primitive()?;
        checked_size(w, h)?;
        check_format_type(format, ty)?;
        let store = self.state.pixel_store.unpack.for_2d();
        Ok(ImageLayout::new(&store, format, ty, w, h, 1)?.end)
    }

    /// Unpacks a glDrawPixels image from `data` (at least [`Context::pixel_image_extent`] bytes)
    /// with the unpack state now in force.
    pub fn unpack_pixel_image(
        &self,
        w: i32,
        h: i32,
        format: PixelFormat,
        ty: PixelType,
        data: &[u8],
    ) -> GlResult<PixelImage> {
        let (width, height) = checked_size(w, h)?;
        check_format_type(format, ty)?;
        if width * height > MAX_UNPACKED_PIXELS {
            return Err(GlError::OutOfMemory);
        }
        let store = self.state.pixel_store.unpack.for_2d();
        let empty = width == 0 || height == 0;
        let data = match format {
            PixelFormat::ColorIndex => {
                let mut v = Vec::new();
                if !empty {
                    unpack_index(&store, format, ty, w, h, 1, data, &mut v)?;
                }
                ImageData::ColorIndex(v)
            }
            PixelFormat::StencilIndex => {
                let mut v = Vec::new();
                if !empty {
                    unpack_stencil(&store, format, ty, w, h, 1, data, &mut v)?;
                }
                ImageData::Stencil(v)
            }
            PixelFormat::DepthComponent => {
                let mut v = Vec::new();
                if !empty {
                    unpack_depth_unclamped(&store, format, ty, w, h, 1, data, &mut v)?;
                }
                ImageData::Depth(v)
            }
            _ => {
                let mut v = Vec::new();
                if !empty {
                    unpack_rgba(&store, format, ty, w, h, 1, data, &mut v)?;
                }
                ImageData::Rgba(v)
            }
        };
        Ok(PixelImage {
            width,
            height,
            data,
        })
    }

    /// How many client bytes a `w` x `h` bitmap spans under the unpack state.
    pub fn bitmap_extent(&self, w: i32, h: i32) -> GlResult<usize> {
        self.pixel_image_extent(w, h, PixelFormat::ColorIndex, PixelType::Bitmap)
    }

    /// Unpacks a glBitmap image: one bool per pixel, row 0 at the bottom, straight from the
    /// bits (one byte per pixel at most [`MAX_IMAGE_PIXELS`], no wider intermediate image).
    /// Errors as [`Context::unpack_pixel_image`]; InvalidOperation when `data` is shorter than
    /// the layout.
    pub fn unpack_bitmap(&self, w: i32, h: i32, data: &[u8]) -> GlResult<Vec<bool>> {
        let (width, height) = checked_size(w, h)?;
        if width == 0 || height == 0 {
            return Ok(Vec::new());
        }
        let store = self.state.pixel_store.unpack.for_2d();
        let layout = ImageLayout::new(&store, PixelFormat::ColorIndex, PixelType::Bitmap, w, h, 1)?;
        if data.len() < layout.end {
            return Err(GlError::InvalidOperation);
        }
        let mut bits = Vec::new();
        bits.try_reserve_exact(width * height).map_err(|_| GlError::OutOfMemory)?;
        for y in 0..height {
            let row = layout.row_start(y, 0);
            for x in 0..width {
                let bit = layout.bit_skip + x;
                let shift = if store.lsb_first { bit % 8 } else { 7 - bit % 8 };
                let byte = data.get(row + bit / 8).copied().unwrap_or(0);
                bits.push((byte >> shift) & 1 != 0);
            }
        }
        Ok(bits)
    }

    // ---- the commands ----

    /// glDrawPixels of an unpacked image (section 3.6.4).
    pub fn draw_pixels(&mut self, img: &PixelImage) -> GlResult {
        self.outside_begin_end()?;
        let (has_depth, has_stencil) = self.has_depth_stencil();
        match img.data {
            ImageData::Depth(_) if !has_depth => return Err(GlError::InvalidOperation),
            ImageData::Stencil(_) if !has_stencil => return Err(GlError::InvalidOperation),
            _ => {}
        }
        if !self.renders() {
            // Feedback writes a DRAW_PIXEL_TOKEN whatever the size (Mesa 22), selection nothing.
            self.feedback_pixel_rect(luz_core::gl::DRAW_PIXEL_TOKEN);
            return Ok(());
        }
        if !self.state.raster_pos.valid || img.width == 0 || img.height == 0 {
            return Ok(());
        }
        let t = &self.state.pixel_transfer;
        let maps = &self.state.pixel_maps;
        let values = match &img.data {
            ImageData::Rgba(v) => {
                let mut v = v.clone();
                transfer_rgba(t, maps, &mut v);
                Transferred::Color(v)
            }
            ImageData::ColorIndex(v) => {
                let mut idx = v.clone();
                transfer_index(t, &mut idx);
                let mut rgba = Vec::new();
                index_to_rgba(maps, &idx, &mut rgba);
                Transferred::Color(rgba)
            }
            ImageData::Depth(v) => {
                let mut v = v.clone();
                transfer_depth(t, &mut v);
                Transferred::Depth(v)
            }
            ImageData::Stencil(v) => {
                let mut v = v.clone();
                transfer_stencil(t, maps, &mut v);
                Transferred::Stencil(v)
            }
        };
        let rp = self.state.raster_pos.window;
        self.draw_transferred(
            round_away(rp[0]),
            round_away(rp[1]),
            img.width,
            img.height,
            values,
        );
        Ok(())
    }

    /// glCopyPixels (section 4.3.3): the `w` x `h` rectangle at (x, y) of the read buffer (colour)
    /// or of the depth or stencil buffer (or both), drawn as glDrawPixels would draw it.
    pub fn copy_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, ty: CopyPixelsType) -> GlResult {
        self.outside_begin_end()?;
        let (width, height) = checked_size(w, h)?;
        if self.fb.is_none() {
            return Err(GlError::InvalidOperation);
        }
        let (has_depth, has_stencil) = self.has_depth_stencil();
        match ty {
            CopyPixelsType::Depth if !has_depth => return Err(GlError::InvalidOperation),
            CopyPixelsType::Stencil if !has_stencil => return Err(GlError::InvalidOperation),
            CopyPixelsType::DepthStencil if !(has_depth && has_stencil) => {
                return Err(GlError::InvalidOperation)
            }
            _ => {}
        }
        if !self.state.raster_pos.valid || width == 0 || height == 0 {
            return Ok(());
        }
        if !self.renders() {
            self.feedback_pixel_rect(luz_core::gl::COPY_PIXEL_TOKEN);
            return Ok(());
        }
        if ty == CopyPixelsType::DepthStencil {
            // Both sources are read before either is written.
            let depth = self.copy_source(x, y, w, h, CopyPixelsType::Depth);
            let stencil = self.copy_source(x, y, w, h, CopyPixelsType::Stencil);
            for (ox, oy, cw, ch, values) in depth.into_iter().chain(stencil) {
                self.draw_transferred(ox, oy, cw, ch, values);
            }
        } else if let Some((ox, oy, cw, ch, values)) = self.copy_source(x, y, w, h, ty) {
            self.draw_transferred(ox, oy, cw, ch, values);
        }
        Ok(())
    }

    /// The source of a glCopyPixels of `ty` (colour, depth or stencil) clipped to the
    /// framebuffer, after pixel transfer, with the destination origin moved as the clipping moved
    /// the source: (origin x, origin y, width, height, values); `None` when nothing is left.
    fn copy_source(
        &self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        ty: CopyPixelsType,
    ) -> Option<(f64, f64, usize, usize, Transferred)> {
        let (fb_w, fb_h) = self.framebuffer_for_read().map(|fb| (fb.width, fb.height))?;
        let (x0, x1) = ((x as i64).max(0), (x as i64 + w as i64).min(fb_w as i64));
        let (y0, y1) = ((y as i64).max(0), (y as i64 + h as i64).min(fb_h as i64));
        if x1 <= x0 || y1 <= y0 {
            return None;
        }
        let (cw, ch) = ((x1 - x0) as usize, (y1 - y0) as usize);
        let src = Rect::new(x0 as i32, y0 as i32, x1 as i32, y1 as i32);
        let mut values = self.read_source(src, ty);
        let t = &self.state.pixel_transfer;
        let maps = &self.state.pixel_maps;
        match &mut values {
            Transferred::Color(v) => transfer_rgba(t, maps, v),
            Transferred::Depth(v) => transfer_depth(t, v),
            Transferred::Stencil(v) => transfer_stencil(t, maps, v),
        }
        let rp = self.state.raster_pos.window;
        let z = self.state.pixel_zoom;
        let ox = round_away(rp[0]) + (x0 - x as i64) as f64 * z.x as f64;
        let oy = round_away(rp[1]) + (y0 - y as i64) as f64 * z.y as f64;
        Some((ox, oy, cw, ch, values))
    }

    /// glBitmap (section 3.7) of an unpacked bitmap (`None`: a NULL bitmap, which draws
    /// nothing), then the raster position moves by (xmove, ymove).
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(
        &mut self,
        w: i32,
        h: i32,
        xorig: f32,
        yorig: f32,
        xmove: f32,
        ymove: f32,
        bits: Option<&[bool]>,
    ) -> GlResult {
        self.outside_begin_end()?;
        let (width, height) = checked_size(w, h)?;
        if !self.state.raster_pos.valid {
            return Ok(());
        }
        if !self.renders() {
            // The token carries the raster position before the move.
            self.feedback_pixel_rect(luz_core::gl::BITMAP_TOKEN);
        }
        let drawn =
            bits.filter(|b| self.renders() && width > 0 && height > 0 && b.len() >= width * height);
        if let Some(bits) = drawn {
            let rp = self.state.raster_pos;
            const EPSILON: f64 = 0.0001;
            let bx = (rp.window[0] as f64 - xorig as f64 + EPSILON).floor();
            let by = (rp.window[1] as f64 - yorig as f64 + EPSILON).floor();
            let shade = RectShade::new(&self.state);
            let color = shade.shade(rp.color.map(clamp01));
            let z = rp.window[2];
            let clip = self.draw_rect();
            let (fx, cols) = zoom_map(bx, 1.0, width, clip.x0, clip.x1);
            let (fy, rows) = zoom_map(by, 1.0, height, clip.y0, clip.y1);
            self.draw_groups(fx, fy, &rows, &cols, |m, n| {
                bits.get(m * width + n).copied().unwrap_or(false).then_some((z, color))
            });
        }
        let p = &mut self.state.raster_pos.window;
        p[0] += xmove;
        p[1] += ymove;
        Ok(())
    }

    // ---- fragments ----

    /// Draws transferred values as groups of a `w` x `h` image at window origin (ox, oy) with
    /// the pixel zoom. The work is bounded by the framebuffer and scissor box ([`zoom_map`]);
    /// a value missing from `values` (a source buffer the read framebuffer lacks) makes no
    /// fragment.
    fn draw_transferred(&mut self, ox: f64, oy: f64, w: usize, h: usize, values: Transferred) {
        let zoom = self.state.pixel_zoom;
        let clip = self.draw_rect();
        let (fx, cols) = zoom_map(ox, zoom.x, w, clip.x0, clip.x1);
        let (fy, rows) = zoom_map(oy, zoom.y, h, clip.y0, clip.y1);
        if cols.is_empty() || rows.is_empty() {
            return;
        }
        let rp = self.state.raster_pos;
        match values {
            Transferred::Color(mut v) => {
                let shade = RectShade::new(&self.state);
                let identity = shade.is_identity();
                for c in v.iter_mut() {
                    *c = c.map(clamp01);
                    if !identity {
                        *c = shade.shade(*c);
                    }
                }
                let z = rp.window[2];
                self.draw_groups(fx, fy, &rows, &cols, |m, n| v.get(m * w + n).map(|c| (z, *c)));
            }
            Transferred::Depth(v) => {
                let color = rp.color.map(clamp01);
                self.draw_groups(fx, fy, &rows, &cols, |m, n| v.get(m * w + n).map(|d| (clamp01(*d), color)));
            }
            Transferred::Stencil(v) => {
                let write_mask = self.state.ops.stencil.write_mask as u8;
                self.with_stencil_buffer(|fb| {
                    let width = fb.width as usize;
                    let Some(sb) = fb.stencil.as_mut() else {
                        return;
                    };
                    for (j, row) in rows.iter().enumerate() {
                        let Some(m) = row else { continue };
                        let y = (fy + j as i32) as usize;
                        for (i, col) in cols.iter().enumerate() {
                            let Some(n) = col else { continue };
                            let x = (fx + i as i32) as usize;
                            let (Some(p), Some(&value)) = (sb.data.get_mut(y * width + x), v.get(m * w + n)) else {
                                continue;
                            };
                            *p = (*p & !write_mask) | (value as u8 & write_mask);
                        }
                    }
                });
            }
        }
    }

    // ---- framebuffer access ----

    /// Whether the render mode is RENDER: in SELECT and FEEDBACK modes pixel rectangles and
    /// bitmaps write no pixel (section 5.2, 5.3), and a bitmap still moves the raster position.
    fn renders(&self) -> bool {
        self.render_mode == luz_core::gl::RENDER
    }

    /// Whether the bound framebuffer has a depth and a stencil buffer.
    fn has_depth_stencil(&self) -> (bool, bool) {
        self.framebuffer()
            .map(|fb| (fb.depth.is_some(), fb.stencil.is_some()))
            .unwrap_or((false, false))
    }

    /// Sends one fragment per covered window pixel through the per-fragment operations: pixel
    /// (fx + i, fy + j) belongs to image row `rows[j]` and column `cols[i]` (see [`zoom_map`]), and
    /// `fragment(row, column)` gives its depth and colour, or None for no fragment (a 0 bit).
    fn draw_groups(
        &self,
        fx: i32,
        fy: i32,
        rows: &[Option<usize>],
        cols: &[Option<usize>],
        fragment: impl Fn(usize, usize) -> Option<(f32, [f32; 4])>,
    ) {
        self.with_draw_framebuffer(|fb, pipe| {
            let mut batch = FragmentBatch::new();
            for (j, row) in rows.iter().enumerate() {
                let Some(m) = *row else { continue };
                for (i, col) in cols.iter().enumerate() {
                    let Some(n) = *col else { continue };
                    if let Some((z, color)) = fragment(m, n) {
                        push(pipe, fb, &mut batch, fx + i as i32, fy + j as i32, z, color);
                    }
                }
            }
            flush(pipe, fb, &mut batch);
        });
    }

    /// Runs `op` with the framebuffer locked, once per colour buffer DRAW_BUFFER names, with the
    /// per-fragment pipeline of the current state (the colour mask of glDrawBuffer(NONE)).
    fn with_draw_framebuffer(&self, mut op: impl FnMut(&mut Framebuffer, &FragmentPipeline)) {
        let Some(shared) = self.fb.clone() else {
            return;
        };
        let mut guard = shared.lock();
        let fb: &mut Framebuffer = &mut guard;
        let ops = crate::pixels::drawn_fragment_ops(
            &self.state,
            fb.depth.is_some(),
            fb.stencil.is_some(),
        );
        let pipe = FragmentPipeline::new(&self.queries.counted(ops), fb);
        self.queries
            .draw_counted(fb, self.state.draw_buffer, &pipe, |fb| op(fb, &pipe));
    }

    /// Runs `op` once with the framebuffer locked (stencil writes touch no colour buffer).
    fn with_stencil_buffer(&self, op: impl FnOnce(&mut Framebuffer)) {
        let Some(shared) = self.fb.clone() else {
            return;
        };
        let mut guard = shared.lock();
        op(&mut guard);
    }

    /// The values of `src` (inside the framebuffer), row by row from the bottom: colours of the
    /// buffer READ_BUFFER names, depths in [0, 1], or stencil values.
    fn read_source(&self, src: Rect, ty: CopyPixelsType) -> Transferred {
        let Some(shared) = self.read_fb.clone().or_else(|| self.fb.clone()) else {
            return Transferred::Color(Vec::new());
        };
        let mut guard = shared.lock();
        crate::framebuffer::select_read(&mut guard, self.state.read_buffer);
        let fb: &Framebuffer = &guard;
        let pixels = (src.y0..src.y1).flat_map(|y| (src.x0..src.x1).map(move |x| (x, y)));
        match ty {
            CopyPixelsType::Color => {
                Transferred::Color(pixels.map(|(x, y)| fb.color_at(fb.index(x, y))).collect())
            }
            CopyPixelsType::Depth => {
                let Some(db) = fb.depth.as_ref() else {
                    return Transferred::Depth(Vec::new());
                };
                Transferred::Depth(
                    pixels
                        .map(|(x, y)| depth_from_fixed(db.data[fb.index(x, y)], db.bits))
                        .collect(),
                )
            }
            CopyPixelsType::Stencil | CopyPixelsType::DepthStencil => {
                let Some(sb) = fb.stencil.as_ref() else {
                    return Transferred::Stencil(Vec::new());
                };
                Transferred::Stencil(
                    pixels
                        .map(|(x, y)| sb.data[fb.index(x, y)] as u32)
                        .collect(),
                )
            }
        }
    }
}

/// Adds a fragment, running the batch through the pipeline when it is full.
#[inline]
fn push(
    pipe: &FragmentPipeline,
    fb: &mut Framebuffer,
    batch: &mut FragmentBatch,
    x: i32,
    y: i32,
    z: f32,
    c: [f32; 4],
) {
    if batch.is_full() {
        flush(pipe, fb, batch);
    }
    batch.push(x, y, z, c);
}

fn flush(pipe: &FragmentPipeline, fb: &mut Framebuffer, batch: &mut FragmentBatch) {
    if batch.len > 0 {
        luz_fragment::process(pipe, fb, batch);
        batch.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctx(w: u32, h: u32) -> Context {
        crate::context::test_context(w, h)
    }

    fn pixel(c: &Context, x: i32, y: i32) -> [u32; 4] {
        let fb = c.framebuffer().unwrap();
        fb.raw_at(fb.index(x, y))
    }

    #[test]
    fn zoom_covers_pixels_by_their_centres() {
        // Zoom 2 from 10: group 0 covers 10, 11; group 1 covers 12, 13.
        assert_eq!(
            zoom_map(10.0, 2.0, 2, 0, 100),
            (10, vec![Some(0), Some(0), Some(1), Some(1)])
        );
        // Zoom 1.5 from 0: centres 0.5, 1.5 in [0, 1.5) are group 0; 2.5 in [1.5, 3) group 1.
        assert_eq!(
            zoom_map(0.0, 1.5, 2, 0, 100),
            (0, vec![Some(0), Some(1), Some(1)])
        );
        // Zoom -1 from 10: group 0 is pixel 9, group 2 pixel 7.
        assert_eq!(
            zoom_map(10.0, -1.0, 3, 0, 100),
            (7, vec![Some(2), Some(1), Some(0)])
        );
        // Zoom -2 from 4: pixels 2, 3 for group 0, 0, 1 for group 1.
        assert_eq!(
            zoom_map(4.0, -2.0, 2, 0, 100),
            (0, vec![Some(1), Some(1), Some(0), Some(0)])
        );
        // Clipping to [1, 3) keeps the groups of pixels 1 and 2.
        assert_eq!(zoom_map(0.0, 1.0, 5, 1, 3), (1, vec![Some(1), Some(2)]));
        assert!(zoom_map(0.0, 0.0, 5, 0, 10).1.is_empty());
    }

    #[test]
    fn zoom_map_stays_inside_the_clip_for_extreme_origins() {
        // The glBitmap: origins of -FLT_MAX and 1e15, zooms of both signs. Each answer
        // is inside [lo, hi), whatever the zoomed size.
        let cases = [
            (-(f32::MAX as f64), -2.0, 1076),
            (-(f32::MAX as f64), 1.0, 1076),
            (f32::MAX as f64, -20.0, 154),
            (1e15, 1.0, 154),
            (-1e15, -2.0, 154),
            (-1e15, f32::MAX, 154),
            (0.0, -f32::MAX, 154),
            (f64::NAN, 1.0, 10),
            (5.0, f32::INFINITY, 10),
            (f64::INFINITY, -1.0, 10),
        ];
        for (origin, z, n) in cases {
            let (first, groups) = zoom_map(origin, z, n, 13, 310);
            assert!(groups.len() <= 297, "{origin} {z} {n}: {}", groups.len());
            if !groups.is_empty() {
                assert!(first >= 13 && first as usize + groups.len() <= 310);
            }
        }
        // A huge zoom from inside the clip covers the rest of it with group 0.
        let (first, groups) = zoom_map(20.0, 1e30, 1, 13, 310);
        assert_eq!((first, groups.len()), (20, 290));
        assert!(groups.iter().all(|g| *g == Some(0)));
    }

    #[test]
    fn draw_pixels_places_groups_with_transfer() {
        let mut c = ctx(8, 8);
        c.state.raster_pos.window = [2.4, 1.5, 0.0];
        let img = PixelImage {
            width: 2,
            height: 1,
            data: ImageData::Rgba(vec![[1.0, 0.0, 0.0, 1.0], [0.0, 0.5, 1.0, 1.0]]),
        };
        c.state.pixel_transfer.scale[2] = 0.5;
        c.draw_pixels(&img).unwrap();
        // (2.4, 1.5) rounds to (2, 2).
        assert_eq!(pixel(&c, 2, 2), [255, 0, 0, 255]);
        assert_eq!(pixel(&c, 3, 2), [0, 128, 128, 255]);
        assert_eq!(pixel(&c, 2, 1), [0, 0, 0, 0]);
        // An invalid raster position draws nothing.
        c.state.raster_pos.valid = false;
        c.state.raster_pos.window = [0.0, 0.0, 0.0];
        c.draw_pixels(&img).unwrap();
        assert_eq!(pixel(&c, 0, 0), [0, 0, 0, 0]);
    }

    #[test]
    fn color_index_goes_through_the_maps() {
        let mut c = ctx(4, 4);
        c.state
            .pixel_maps
            .set_f32(luz_pixel::PixelMap::IToR, &[0.0, 1.0])
            .unwrap();
        c.state
            .pixel_maps
            .set_f32(luz_pixel::PixelMap::IToA, &[1.0])
            .unwrap();
        c.state.pixel_transfer.index_offset = 1;
        let img = PixelImage {
            width: 2,
            height: 1,
            data: ImageData::ColorIndex(vec![0, 1]),
        };
        c.draw_pixels(&img).unwrap();
        // 0 + 1 = 1 -> R 1; 1 + 1 = 2 -> 2 & 1 = 0 -> R 0.
        assert_eq!(pixel(&c, 0, 0), [255, 0, 0, 255]);
        assert_eq!(pixel(&c, 1, 0), [0, 0, 0, 255]);
    }

    #[test]
    fn bitmap_bits_in_lsb_first_order_and_the_raster_moves() {
        let mut c = ctx(16, 4);
        // One row of 10 bits: 0b1010_0000, 0b0100_0000 MSB first; LSB first the other way.
        let data = [0xA0u8, 0x40];
        let bits = c.unpack_bitmap(10, 1, &data).unwrap();
        assert_eq!(
            bits.iter()
                .enumerate()
                .filter(|b| *b.1)
                .map(|b| b.0)
                .collect::<Vec<_>>(),
            [0, 2, 9]
        );
        c.state.pixel_store.unpack.lsb_first = true;
        let lsb = c.unpack_bitmap(10, 1, &data).unwrap();
        assert_eq!(
            lsb.iter()
                .enumerate()
                .filter(|b| *b.1)
                .map(|b| b.0)
                .collect::<Vec<_>>(),
            [5, 7]
        );
        c.state.raster_pos.window = [3.0, 1.0, 0.0];
        c.state.raster_pos.color = [0.0, 1.0, 0.0, 1.0];
        // xorig 1: the bitmap starts at floor(3 - 1) = 2.
        c.bitmap(10, 1, 1.0, 0.0, 4.5, -1.0, Some(&bits)).unwrap();
        assert_eq!(pixel(&c, 2, 1), [0, 255, 0, 255]);
        assert_eq!(pixel(&c, 3, 1), [0, 0, 0, 0]);
        assert_eq!(pixel(&c, 4, 1), [0, 255, 0, 255]);
        assert_eq!(pixel(&c, 11, 1), [0, 255, 0, 255]);
        assert_eq!(c.state.raster_pos.window, [7.5, 0.0, 0.0]);
        // A NULL bitmap draws nothing but moves the raster position.
        c.bitmap(0, 0, 0.0, 0.0, 1.0, 1.0, None).unwrap();
        assert_eq!(c.state.raster_pos.window, [8.5, 1.0, 0.0]);
        assert_eq!(
            c.bitmap(-1, 0, 0.0, 0.0, 1.0, 1.0, None),
            Err(GlError::InvalidValue)
        );
    }

    #[test]
    fn copy_pixels_overlapping_reads_before_writing() {
        let mut c = ctx(8, 1);
        {
            let mut fb = c.framebuffer().unwrap();
            for x in 0..4 {
                let i = fb.index(x, 0);
                fb.set_raw(i, [x as u32 * 10, 0, 0, 255]);
            }
        }
        // Copy pixels 0..4 to 1..5: a copy that wrote while reading would smear pixel 0.
        c.state.raster_pos.window = [1.0, 0.0, 0.0];
        c.copy_pixels(0, 0, 4, 1, CopyPixelsType::Color).unwrap();
        let reds: Vec<u32> = (0..6).map(|x| pixel(&c, x, 0)[0]).collect();
        assert_eq!(reds, [0, 0, 10, 20, 30, 0]);
        // The source is clipped: the pixel left of the framebuffer is not drawn.
        // Source x -1..3 at 4: x = -1 would land on pixel 4, which keeps its 30.
        c.state.raster_pos.window = [4.0, 0.0, 0.0];
        c.copy_pixels(-1, 0, 4, 1, CopyPixelsType::Color).unwrap();
        assert_eq!(
            (0..8).map(|x| pixel(&c, x, 0)[0]).collect::<Vec<_>>(),
            [0, 0, 10, 20, 30, 0, 0, 10]
        );
    }

    #[test]
    fn stencil_draw_pixels_writes_through_the_write_mask() {
        let mut c = ctx(4, 1);
        c.state.ops.stencil.write_mask = 0x0f;
        let img = PixelImage {
            width: 2,
            height: 1,
            data: ImageData::Stencil(vec![0xff, 0x35]),
        };
        c.draw_pixels(&img).unwrap();
        let fb = c.framebuffer().unwrap();
        assert_eq!(fb.stencil.as_ref().unwrap().data[..3], [0x0f, 0x05, 0]);
    }

    #[test]
    fn read_pixels_applies_the_transfer() {
        let mut c = ctx(2, 1);
        {
            let mut fb = c.framebuffer().unwrap();
            fb.set_raw(0, [100, 200, 0, 255]);
            fb.stencil.as_mut().unwrap().data[0] = 3;
        }
        c.state.pixel_transfer.scale[0] = 0.5;
        c.state.pixel_transfer.bias[1] = 0.5;
        let mut out = [0u8; 4];
        c.read_pixels(
            0,
            0,
            1,
            1,
            PixelFormat::Rgba,
            PixelType::UnsignedByte,
            &mut out,
        )
        .unwrap();
        // 100 / 255 * 0.5 = 50 / 255; 200 / 255 + 0.5 clamps to 1.
        assert_eq!(out, [50, 255, 0, 255]);
        c.state.pixel_transfer.index_offset = 2;
        let mut s = [0u8; 1];
        c.read_pixels(
            0,
            0,
            1,
            1,
            PixelFormat::StencilIndex,
            PixelType::UnsignedByte,
            &mut s,
        )
        .unwrap();
        assert_eq!(s, [5]);
    }

    #[test]
    fn copy_pixels_depth_stencil_copies_both() {
        let mut c = ctx(4, 1);
        {
            let mut fb = c.framebuffer().unwrap();
            fb.depth.as_mut().unwrap().data[0] = 1000;
            fb.stencil.as_mut().unwrap().data[0] = 7;
        }
        // The depth fragments need the depth test (ALWAYS) to be written.
        c.state.ops.depth_test_enabled = true;
        c.state.ops.depth_func = luz_core::CompareFunc::Always;
        c.state.raster_pos.window = [2.0, 0.0, 0.0];
        c.copy_pixels(0, 0, 1, 1, CopyPixelsType::DepthStencil)
            .unwrap();
        let fb = c.framebuffer().unwrap();
        assert_eq!(fb.depth.as_ref().unwrap().data[2], 1000);
        assert_eq!(fb.stencil.as_ref().unwrap().data[2], 7);
    }
}
