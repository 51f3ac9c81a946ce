//! Pixel entry points: glPixelStore (OpenGL 1.5 section 3.6.1), glReadPixels (4.3.2),
//! glReadBuffer, glDrawBuffer (4.3.2, 4.2.1) and glRenderMode (5.2).
//!
//! In: raw GL values and the client's pixel pointer. Out: engine calls and recorded errors.
//! glPixelStore, glReadPixels and glRenderMode execute at once, also while a display list is
//! being compiled (section 5.4); glDrawBuffer and glReadBuffer are compiled.
//!
//! Error order of the immediate commands follows Mesa: between glBegin and glEnd every call is
//! GL_INVALID_OPERATION first; glReadPixels then checks the size (GL_INVALID_VALUE) before its
//! enums (GL_INVALID_ENUM).

use luz::pixels::{ColorBufferName, RenderMode};
use luz_core::GlError;
use luz_pixel::{PixelFormat, PixelStoreParam, PixelType};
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

/// glRenderMode: 0 for RENDER; SELECT and FEEDBACK are not implemented yet and record
/// GL_INVALID_OPERATION (the context stays in RENDER mode).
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
            Ok(v) => v,
            Err(e) => {
                c.engine.record_error(e);
                0
            }
        }
    })
}

/// Pixel rectangle entry points not wired to the engine yet: each records
/// GL_INVALID_OPERATION and changes nothing.
macro_rules! pending {
    ($name:ident ( $($a:ident : $t:ty),* )) => {
        #[no_mangle]
        #[allow(unused_variables)]
        pub extern "C" fn $name($($a: $t),*) {
            crate::error(GlError::InvalidOperation);
        }
    };
}

pending!(glDrawPixels(width: i32, height: i32, format: u32, ty: u32, pixels: *const c_void));
pending!(glCopyPixels(x: i32, y: i32, width: i32, height: i32, ty: u32));
pending!(glBitmap(width: i32, height: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, bitmap: *const u8));
pending!(glPixelZoom(xfactor: f32, yfactor: f32));
pending!(glPixelTransferf(pname: u32, param: f32));
pending!(glPixelTransferi(pname: u32, param: i32));
pending!(glPixelMapfv(map: u32, mapsize: i32, values: *const f32));
pending!(glPixelMapuiv(map: u32, mapsize: i32, values: *const u32));
pending!(glPixelMapusv(map: u32, mapsize: i32, values: *const u16));
pending!(glGetPixelMapfv(map: u32, values: *mut f32));
pending!(glGetPixelMapuiv(map: u32, values: *mut u32));
pending!(glGetPixelMapusv(map: u32, values: *mut u16));
