//! Pixel entry points: glPixelStore (OpenGL 1.5 section 3.6.1), glPixelTransfer, glPixelMap,
//! glGetPixelMap (3.6.3), glPixelZoom, glDrawPixels (3.6.4), glBitmap (3.7), glReadPixels (4.3.2),
//! glCopyPixels (4.3.3), glReadBuffer, glDrawBuffer (4.3.2, 4.2.1) and glRenderMode (5.2).
//!
//! In: raw GL values and the client's pixel pointer. Out: engine calls and recorded errors.
//! glPixelStore, glReadPixels and glRenderMode execute at once, also while a display list is
//! being compiled (section 5.4), and so does glGetPixelMap; glDrawBuffer, glReadBuffer,
//! glPixelTransfer, glPixelMap, glPixelZoom, glDrawPixels, glCopyPixels and glBitmap are
//! compiled (glDrawPixels and glBitmap with their image unpacked at compile time).
//!
//! Error order of the immediate commands follows Mesa: between glBegin and glEnd every call is
//! GL_INVALID_OPERATION first; glReadPixels then checks the size (GL_INVALID_VALUE) before its
//! enums (GL_INVALID_ENUM).

use luz::pixel_rect::CopyPixelsType;
use luz::pixels::{ColorBufferName, RenderMode};
use luz_core::{GlError, GlResult};
use luz_pixel::{PixelFormat, PixelMap, PixelStoreParam, PixelTransferParam, PixelType, MAX_PIXEL_MAP_TABLE};
use std::ffi::c_void;

/// Records GL_INVALID_OPERATION and returns false between glBegin and glEnd.
fn outside_begin_end(c: &mut crate::GlContext) -> bool {
    if c.engine.in_begin_end() {
        c.engine.record_error(GlError::InvalidOperation);
        return false;
    }
    true
}

#[no_mangle]
pub extern "C" fn glPixelStorei(pname: u32, param: i32) {
    crate::with_ctx(|c| {
        if !outside_begin_end(c) {
            return;
        }
        let Some((dir, p)) = PixelStoreParam::from_gl(pname) else {
            return c.engine.record_error(GlError::InvalidEnum);
        };
        let r = c.engine.pixel_store(dir, p, param);
        c.engine.record(r);
    })
}

#[no_mangle]
pub extern "C" fn glPixelStoref(pname: u32, param: f32) {
    crate::with_ctx(|c| {
        if !outside_begin_end(c) {
            return;
        }
        let Some((dir, p)) = PixelStoreParam::from_gl(pname) else {
            return c.engine.record_error(GlError::InvalidEnum);
        };
        let r = c.engine.pixel_store_f(dir, p, param);
        c.engine.record(r);
    })
}

/// glReadPixels: the engine validates and says how many bytes from `pixels` the image spans
/// under the pack state; only then is a slice of exactly that many bytes made. A NULL pointer
/// for a non-empty image is GL_INVALID_VALUE.
#[no_mangle]
pub unsafe extern "C" fn glReadPixels(
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    pixels: *mut c_void,
) {
    crate::with_ctx(|c| {
        if !outside_begin_end(c) {
            return;
        }
        if width < 0 || height < 0 {
            return c.engine.record_error(GlError::InvalidValue);
        }
        let (Some(f), Some(t)) = (PixelFormat::from_gl(format), PixelType::from_gl(ty)) else {
            return c.engine.record_error(GlError::InvalidEnum);
        };
        let n = match c.engine.read_pixels_extent(width, height, f, t) {
            Ok(n) => n,
            Err(e) => return c.engine.record_error(e),
        };
        if n == 0 {
            return;
        }
        if pixels.is_null() {
            return c.engine.record_error(GlError::InvalidValue);
        }
        // SAFETY: `pixels` is not null, and the program passes memory for the whole packed
        // image, which under the pack state spans exactly `n` bytes from `pixels` (ImageLayout
        // keeps `n` at most isize::MAX). Nothing else refers to that memory during the call.
        let data = unsafe { std::slice::from_raw_parts_mut(pixels.cast::<u8>(), n) };
        let r = c.engine.read_pixels(x, y, width, height, f, t, data);
        c.engine.record(r);
    })
}

#[no_mangle]
pub extern "C" fn glDrawBuffer(mode: u32) {
    let Some(b) = ColorBufferName::from_gl(mode) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.draw_buffer(b));
}

#[no_mangle]
pub extern "C" fn glReadBuffer(mode: u32) {
    let Some(b) = ColorBufferName::from_gl(mode) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.read_buffer(b));
}

/// glRenderMode: the count of the mode left (luz::select); the hit records or feedback values
/// go into the program's buffer as it returns (gl::select).
#[no_mangle]
pub extern "C" fn glRenderMode(mode: u32) -> i32 {
    crate::with_ctx(|c| {
        if !outside_begin_end(c) {
            return 0;
        }
        let Some(m) = RenderMode::from_gl(mode) else {
            c.engine.record_error(GlError::InvalidEnum);
            return 0;
        };
        match c.engine.render_mode(m) {
            Ok(v) => {
                crate::gl::select::deliver(c);
                v
            }
            Err(e) => {
                c.engine.record_error(e);
                0
            }
        }
    })
}

// ---- pixel transfer, maps and zoom (sections 3.6.3, 3.6.4) ----

#[no_mangle]
pub extern "C" fn glPixelTransferf(pname: u32, param: f32) {
    let Some(p) = PixelTransferParam::from_gl(pname) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.pixel_transfer_f(p, param));
}

#[no_mangle]
pub extern "C" fn glPixelTransferi(pname: u32, param: i32) {
    let Some(p) = PixelTransferParam::from_gl(pname) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.pixel_transfer_i(p, param));
}

#[no_mangle]
pub extern "C" fn glPixelZoom(xfactor: f32, yfactor: f32) {
    crate::cmd(move |c| c.pixel_zoom(xfactor, yfactor));
}

/// The checks of glPixelMap before its values are read, in Mesa's order: the size
/// (GL_INVALID_VALUE, the power-of-two rule included), then the map (GL_INVALID_ENUM), then a
/// NULL pointer (GL_INVALID_VALUE).
fn pixel_map_args<T>(map: u32, mapsize: i32, values: *const T) -> Option<(PixelMap, usize)> {
    if !(1..=MAX_PIXEL_MAP_TABLE as i32).contains(&mapsize) {
        crate::error(GlError::InvalidValue);
        return None;
    }
    let Some(m) = PixelMap::from_gl(map) else {
        crate::error(GlError::InvalidEnum);
        return None;
    };
    if m.indexed_by_index() && !(mapsize as u32).is_power_of_two() {
        crate::error(GlError::InvalidValue);
        return None;
    }
    if values.is_null() {
        crate::error(GlError::InvalidValue);
        return None;
    }
    Some((m, mapsize as usize))
}

/// Copies `n` values from a client array.
///
/// # Safety
/// `values` is not null and points to at least `n` readable values of `T`.
unsafe fn client_values<T: Copy>(values: *const T, n: usize) -> Vec<T> {
    // SAFETY: the caller's contract (glPixelMap's mapsize values at `values`).
    unsafe { std::slice::from_raw_parts(values, n) }.to_vec()
}

#[no_mangle]
pub extern "C" fn glPixelMapfv(map: u32, mapsize: i32, values: *const f32) {
    let Some((m, n)) = pixel_map_args(map, mapsize, values) else { return };
    // SAFETY: `values` is not null and the program passes `mapsize` (1..=256) floats there.
    let v = unsafe { client_values(values, n) };
    crate::cmd(move |c| c.pixel_map_f(m, &v));
}

#[no_mangle]
pub extern "C" fn glPixelMapuiv(map: u32, mapsize: i32, values: *const u32) {
    let Some((m, n)) = pixel_map_args(map, mapsize, values) else { return };
    // SAFETY: `values` is not null and the program passes `mapsize` (1..=256) values there.
    let v = unsafe { client_values(values, n) };
    crate::cmd(move |c| c.pixel_map_u32(m, &v));
}

#[no_mangle]
pub extern "C" fn glPixelMapusv(map: u32, mapsize: i32, values: *const u16) {
    let Some((m, n)) = pixel_map_args(map, mapsize, values) else { return };
    // SAFETY: `values` is not null and the program passes `mapsize` (1..=256) values there.
    let v = unsafe { client_values(values, n) };
    crate::cmd(move |c| c.pixel_map_u16(m, &v));
}

/// glGetPixelMap*: the map's GL_PIXEL_MAP_*_SIZE values are written to `values`.
fn get_pixel_map<T: Copy>(map: u32, values: *mut T, get: impl FnOnce(&luz::Context, PixelMap) -> GlResult<Vec<T>>) {
    crate::with_ctx(|c| {
        if !outside_begin_end(c) {
            return;
        }
        let Some(m) = PixelMap::from_gl(map) else {
            return c.engine.record_error(GlError::InvalidEnum);
        };
        if values.is_null() {
            return c.engine.record_error(GlError::InvalidValue);
        }
        match get(&c.engine, m) {
            Ok(v) => {
                // SAFETY: `values` is not null and the program passes room for the map's size
                // (GL_PIXEL_MAP_*_SIZE) values, which is `v.len()`.
                let out = unsafe { std::slice::from_raw_parts_mut(values, v.len()) };
                out.copy_from_slice(&v);
            }
            Err(e) => c.engine.record_error(e),
        }
    })
}

#[no_mangle]
pub extern "C" fn glGetPixelMapfv(map: u32, values: *mut f32) {
    get_pixel_map(map, values, |c, m| c.get_pixel_map_f(m));
}

#[no_mangle]
pub extern "C" fn glGetPixelMapuiv(map: u32, values: *mut u32) {
    get_pixel_map(map, values, |c, m| c.get_pixel_map_u32(m));
}

#[no_mangle]
pub extern "C" fn glGetPixelMapusv(map: u32, values: *mut u16) {
    get_pixel_map(map, values, |c, m| c.get_pixel_map_u16(m));
}

// ---- glDrawPixels, glCopyPixels, glBitmap (sections 3.6.4, 4.3.3, 3.7) ----

/// A compiled command between glBegin and glEnd: GL_INVALID_OPERATION now, and, in a list being
/// compiled, a command that records it when the list runs (Mesa compiles such an error too).
fn refuse_in_begin_end(c: &mut crate::GlContext) {
    c.engine.submit(|c| c.outside_begin_end());
}

/// glDrawPixels: the image is unpacked now, with the unpack state now in force, and the
/// unpacked image is what a display list keeps (section 5.4). Errors before the engine sees the
/// image: between glBegin/glEnd GL_INVALID_OPERATION (compiled as such); a negative size GL_INVALID_VALUE; bad
/// enums GL_INVALID_ENUM; the pair's error; a NULL pointer for a non-empty image
/// GL_INVALID_VALUE. The buffer checks (no depth or stencil buffer) come at execution.
#[no_mangle]
pub extern "C" fn glDrawPixels(width: i32, height: i32, format: u32, ty: u32, pixels: *const c_void) {
    crate::with_ctx(|c| {
        if c.engine.in_begin_end() {
            return refuse_in_begin_end(c);
        }
        if width < 0 || height < 0 {
            return c.engine.record_error(GlError::InvalidValue);
        }
        let (Some(f), Some(t)) = (PixelFormat::from_gl(format), PixelType::from_gl(ty)) else {
            // Mesa checks a packed type's format before the format itself: an unknown format
            // (GL_RG, say) with a packed type is GL_INVALID_OPERATION (piglit draw-pixels).
            let packed = PixelType::from_gl(ty).is_some_and(|t| t.is_packed());
            let e = if packed { GlError::InvalidOperation } else { GlError::InvalidEnum };
            return c.engine.record_error(e);
        };
        let n = match c.engine.pixel_image_extent(width, height, f, t) {
            Ok(n) => n,
            Err(e) => return c.engine.record_error(e),
        };
        if n > 0 && pixels.is_null() {
            return c.engine.record_error(GlError::InvalidValue);
        }
        let data: &[u8] = if n == 0 {
            &[]
        } else {
            // SAFETY: `pixels` is not null, and the program passes memory for the whole image,
            // which under the unpack state spans exactly `n` bytes from `pixels` (ImageLayout
            // keeps `n` at most isize::MAX). It is only read during the call.
            unsafe { std::slice::from_raw_parts(pixels.cast::<u8>(), n) }
        };
        let img = match c.engine.unpack_pixel_image(width, height, f, t, data) {
            Ok(img) => img,
            Err(e) => return c.engine.record_error(e),
        };
        c.engine.submit(move |c| c.draw_pixels(&img));
    })
}

#[no_mangle]
pub extern "C" fn glCopyPixels(x: i32, y: i32, width: i32, height: i32, ty: u32) {
    if width < 0 || height < 0 {
        return crate::error(GlError::InvalidValue);
    }
    let Some(t) = CopyPixelsType::from_gl(ty) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.copy_pixels(x, y, width, height, t));
}

/// glBitmap: the bitmap is unpacked now (and kept so by display lists). A NULL bitmap is legal
/// and draws nothing; the raster position still moves (as in Mesa).
#[no_mangle]
pub extern "C" fn glBitmap(
    width: i32,
    height: i32,
    xorig: f32,
    yorig: f32,
    xmove: f32,
    ymove: f32,
    bitmap: *const u8,
) {
    crate::with_ctx(|c| {
        if c.engine.in_begin_end() {
            return refuse_in_begin_end(c);
        }
        if width < 0 || height < 0 {
            return c.engine.record_error(GlError::InvalidValue);
        }
        let n = match c.engine.bitmap_extent(width, height) {
            Ok(n) => n,
            Err(e) => return c.engine.record_error(e),
        };
        let bits = if n == 0 || bitmap.is_null() {
            None
        } else {
            // SAFETY: `bitmap` is not null, and the program passes the whole bitmap, which
            // under the unpack state spans exactly `n` bytes (at most isize::MAX). Only read.
            let data = unsafe { std::slice::from_raw_parts(bitmap, n) };
            match c.engine.unpack_bitmap(width, height, data) {
                Ok(b) => Some(b),
                Err(e) => return c.engine.record_error(e),
            }
        };
        c.engine.submit(move |c| c.bitmap(width, height, xorig, yorig, xmove, ymove, bits.as_deref()));
    })
}
