//! Mesa's OSMesa API (GL/osmesa.h): off-screen contexts that render into a buffer the program
//! owns.
//!
//! In: formats, buffer pointers and sizes from the program. Out: opaque context handles, and the
//! image copied into the program's buffer at glFlush/glFinish (luz renders into its own
//! framebuffer, so the buffer is written only there, as with Mesa's gallium OSMesa).
//! Invariants: a handle names a context in [`current`]'s table until OSMesaDestroyContext; an
//! unknown handle is refused. A context is current in one thread at most: OSMesaMakeCurrent
//! takes it by compare-exchange and fails for a context current in another thread. The buffer
//! pointer is used only between OSMesaMakeCurrent and the next OSMesaMakeCurrent or
//! OSMesaDestroyContext of that context, as the API contract says.
//!
//! Where osmesa.h leaves the behaviour open, luz does what Mesa 22's gallium OSMesa
//! (src/gallium/frontends/osmesa) does and a program can see (tests/c/osmesa_*.c compare them):
//! - OSMesaCreateContextAttribs defaults to no depth, stencil or accumulation buffer; a bad
//!   attribute or value is NULL. OSMESA_COLOR_INDEX makes a context that no buffer can be bound to.
//! - OSMesaMakeCurrent(NULL, NULL, ..) unbinds; a NULL context with a buffer fails and changes
//!   nothing. Making another context (or none) current first writes the old one's image to its
//!   buffer, as glFlush would. BGRA and ARGB with GL_UNSIGNED_SHORT or GL_FLOAT render in 16-bit or float colour
//!   and are stored in RGBA order. The row length and Y direction belong to the context and stay
//!   across OSMesaMakeCurrent; the viewport is set from the first buffer only (section 2.11.1).
//! - OSMesaPixelStore and OSMesaGetIntegerv ignore an unknown name without a GL error; with no
//!   current context OSMesaGetIntegerv reports a width and height of 0 and the maximum size.
//! - OSMesaGetDepthBuffer gives a copy of the depth buffer that the first call makes and every
//!   glFlush/glFinish refreshes: bottom row first, 2 bytes a value for 16 bits, 4 for 24 (z in the
//!   low 24 bits, the stencil index or 0 above). Without a depth buffer it is GL_FALSE.
//! - OSMesaDestroyContext of the calling thread's current context unbinds it, as in Mesa. Mesa
//!   frees a context current in another thread under that thread; luz lets that thread go on
//!   with it and frees it when it is released (the handle is dead to every other call at once).
//!   OSMesaGetColorBuffer and OSMesaGetDepthBuffer of a context current in another thread fail.
//!
//! Beyond Mesa, as osmesa.h says: sizes above OSMESA_MAX_WIDTH/HEIGHT fail in OSMesaMakeCurrent;
//! OSMESA_BGR works; a core profile or a version above 1.5 is NULL (luz implements OpenGL 1.5).

use crate::current;
use crate::{guard, ContextInfo, GlContext, Surface};
use luz::{ColorFormat, Context, ContextConfig};
use luz_core::gl;
use luz_fragment::framebuffer::MAX_DIMENSION;
use luz_fragment::{Framebuffer, UserFormat};
use std::ffi::{c_char, c_void, CStr};

/// The program's buffer, as OSMesaMakeCurrent gave it.
pub struct UserBuffer {
    pub ptr: *mut u8,
    pub ty: u32,
    pub width: u32,
    pub height: u32,
    /// OSMESA_ROW_LENGTH in pixels as the program set it (0: the width). A row length below the
    /// width, or negative, leaves the buffer unwritten (Mesa would overlap rows or write before
    /// the buffer).
    pub row_length: i32,
    pub y_up: bool,
    /// The copy of the depth buffer OSMesaGetDepthBuffer handed out, if it was asked for.
    pub depth_copy: Option<DepthCopy>,
}

/// The program's copy of the depth buffer: `width * height` values of `bytes_per_value` bytes,
/// bottom row first, in u32 words so that the program may read them as GLuint or GLushort.
pub struct DepthCopy {
    words: Vec<u32>,
    width: u32,
    height: u32,
    bytes_per_value: u32,
}

impl DepthCopy {
    /// A zeroed copy for `fb`'s depth buffer, or None without one (or without memory for it).
    fn new(fb: &Framebuffer) -> Option<DepthCopy> {
        let bytes_per_value = if fb.depth.as_ref()?.bits <= 16 { 2 } else { 4 };
        let mut copy = DepthCopy { words: Vec::new(), width: 0, height: 0, bytes_per_value };
        copy.resize(fb.width, fb.height).then_some(copy)
    }

    /// Makes room for `width * height` values (zero); false when memory runs out.
    fn resize(&mut self, width: u32, height: u32) -> bool {
        let values = width as usize * height as usize;
        let words = if self.bytes_per_value == 2 { values.div_ceil(2) } else { values };
        self.words.clear();
        if self.words.try_reserve_exact(words).is_err() {
            self.width = 0;
            self.height = 0;
            return false;
        }
        self.words.resize(words, 0);
        self.width = width;
        self.height = height;
        true
    }

    /// Copies `fb`'s depth (and stencil) values in: Z16 as one u16 a value, Z24 as z | s << 24.
    fn refresh(&mut self, fb: &Framebuffer) {
        let Some(depth) = fb.depth.as_ref() else { return };
        let n = self.width as usize * self.height as usize;
        if fb.width != self.width || fb.height != self.height || depth.data.len() < n {
            return;
        }
        if self.bytes_per_value == 2 {
            for (i, w) in self.words.iter_mut().enumerate() {
                let lo = depth.data[2 * i] as u16;
                let hi = depth.data.get(2 * i + 1).map(|&z| z as u16).unwrap_or(0);
                let (a, b) = (lo.to_ne_bytes(), hi.to_ne_bytes());
                *w = u32::from_ne_bytes([a[0], a[1], b[0], b[1]]);
            }
        } else if depth.bits == 24 {
            let stencil = fb.stencil.as_ref().map(|s| &s.data[..]).filter(|s| s.len() >= n);
            for (i, w) in self.words.iter_mut().enumerate() {
                let s = stencil.map(|s| s[i] as u32).unwrap_or(0);
                *w = (depth.data[i] & 0xff_ffff) | s << 24;
            }
        } else {
            self.words.copy_from_slice(&depth.data[..n]);
        }
    }
}

/// Copies the rendered image into the program's buffer (glFlush, glFinish), and refreshes the
/// depth copy if the program asked for one.
pub fn present(c: &mut GlContext) {
    let fmt = c.osmesa_format;
    let Surface::OsMesa(buf) = &mut c.surface else { return };
    let Some(guard) = c.engine.framebuffer() else { return };
    let fb: &luz_fragment::Framebuffer = &guard;
    if let Some(copy) = buf.depth_copy.as_mut() {
        copy.refresh(fb);
    }
    let Some(user) = UserFormat::from_osmesa(fmt, buf.ty) else { return };
    if buf.ptr.is_null() || buf.row_length < 0 || fb.width != buf.width || fb.height != buf.height {
        return;
    }
    let (w, h) = (buf.width as usize, buf.height as usize);
    let row = if buf.row_length > 0 { buf.row_length as usize } else { w };
    if row < w {
        return;
    }
    // The bytes the image covers: every row but the last in full, then the last row's pixels.
    let bpp = user.bytes_per_pixel();
    let Some(len) = (h - 1).checked_mul(row).and_then(|p| p.checked_add(w)).and_then(|p| p.checked_mul(bpp)) else { return };
    if len == 0 || len > isize::MAX as usize {
        return;
    }
    // SAFETY: OSMesaMakeCurrent's contract: the buffer holds height rows of row-length pixels
    // of the format's size (the last row at least the width) and stays valid while bound.
    let out = unsafe { std::slice::from_raw_parts_mut(buf.ptr, len) };
    let _ = luz_fragment::export(fb, user, row, buf.y_up, out);
}

fn color_format(format: u32) -> Option<ColorFormat> {
    Some(match format {
        gl::OSMESA_RGBA | gl::OSMESA_BGRA | gl::OSMESA_ARGB => ColorFormat::Rgba8,
        gl::OSMESA_RGB | gl::OSMESA_BGR => ColorFormat::Rgb8,
        gl::OSMESA_RGB_565 => ColorFormat::Rgb565,
        // Mesa creates the context; OSMesaMakeCurrent then refuses every type.
        gl::OSMESA_COLOR_INDEX => ColorFormat::Rgba8,
        _ => return None,
    })
}

fn create(format: u32, depth: i32, stencil: i32, accum: i32, share: *mut c_void) -> *mut c_void {
    let Some(color) = color_format(format) else { return std::ptr::null_mut() };
    if depth < 0 || stencil < 0 || accum < 0 {
        return std::ptr::null_mut();
    }
    let (depth_bits, stencil_bits) = luz_fragment::osmesa_depth_stencil_bits(depth, stencil);
    let config = ContextConfig {
        color,
        depth_bits,
        stencil_bits,
        accum_bits: if accum > 0 { 16 } else { 0 },
        double_buffered: false,
    };
    // A share list must be a live context (Mesa would read through any pointer).
    let share_group = match share.is_null() {
        true => Default::default(),
        false => match current::lookup(share as usize) {
            Some(cell) => cell.info.share_group.clone(),
            None => return std::ptr::null_mut(),
        },
    };
    let mut engine = Context::new(config, Some(&share_group));
    // Mesa's OSMesa clamps fragment colours only on fixed-point buffers until OSMesaColorClamp
    // asks for more (GL_CLAMP_FRAGMENT_COLOR = GL_FIXED_ONLY); fixed-point buffers clamp anyway.
    engine.set_color_clamp(false);
    let share_group = engine.share_group();
    let ctx = GlContext { engine, surface: Surface::None, osmesa_format: format, select: Default::default() };
    current::register(ctx, ContextInfo { share_group, glx: None }) as *mut c_void
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContext(format: u32, sharelist: *mut c_void) -> *mut c_void {
    guard(std::ptr::null_mut(), || create(format, 24, 8, 0, sharelist))
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(format: u32, depth: i32, stencil: i32, accum: i32, sharelist: *mut c_void) -> *mut c_void {
    guard(std::ptr::null_mut(), || create(format, depth, stencil, accum, sharelist))
}

/// OSMesaCreateContextAttribs: pairs of (attribute, value) ended by 0. As in Mesa, the buffers
/// default to none, and an unknown attribute, a bad format, a negative size, an unknown profile,
/// a major version below 1 or a negative minor version is NULL. A core profile or a version
/// above 1.5 is NULL too: luz implements the OpenGL 1.5 compatibility API only (where Mesa
/// would give a newer context).
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(attribs: *const i32, sharelist: *mut c_void) -> *mut c_void {
    /// Pairs read at most: a list longer than this is taken as unterminated.
    const MAX_PAIRS: usize = 4096;
    guard(std::ptr::null_mut(), || {
        let (mut format, mut depth, mut stencil, mut accum) = (gl::OSMESA_RGBA, 0, 0, 0);
        let (mut core, mut major, mut minor) = (false, 1, 0);
        if !attribs.is_null() {
            for pair in 0..MAX_PAIRS {
                // SAFETY: the list is pairs of ints ended by 0, as osmesa.h says.
                let key = unsafe { attribs.add(2 * pair).read() };
                if key == 0 {
                    break;
                }
                // SAFETY: as above: a non-zero attribute is followed by its value.
                let value = unsafe { attribs.add(2 * pair + 1).read() };
                match key as u32 {
                    gl::OSMESA_FORMAT if color_format(value as u32).is_some() => format = value as u32,
                    gl::OSMESA_DEPTH_BITS if value >= 0 => depth = value,
                    gl::OSMESA_STENCIL_BITS if value >= 0 => stencil = value,
                    gl::OSMESA_ACCUM_BITS if value >= 0 => accum = value,
                    gl::OSMESA_PROFILE if value as u32 == gl::OSMESA_CORE_PROFILE => core = true,
                    gl::OSMESA_PROFILE if value as u32 == gl::OSMESA_COMPAT_PROFILE => core = false,
                    gl::OSMESA_CONTEXT_MAJOR_VERSION if value >= 1 => major = value,
                    gl::OSMESA_CONTEXT_MINOR_VERSION if value >= 0 => minor = value,
                    _ => return std::ptr::null_mut(),
                }
            }
        }
        if core || (major, minor) > (1, 5) {
            return std::ptr::null_mut();
        }
        create(format, depth, stencil, accum, sharelist)
    })
}

/// OSMesaDestroyContext: see the module header for a context current in another thread.
#[no_mangle]
pub extern "C" fn OSMesaDestroyContext(ctx: *mut c_void) {
    guard((), || {
        let handle = ctx as usize;
        if handle == 0 {
            return;
        }
        // This thread's current context is unbound (without a flush, as in Mesa) and freed
        // with its owner; one current in another thread is freed when that thread releases it.
        let unbound = match handle == current::current_handle() {
            true => current::swap_current(None).ok().flatten(),
            false => None,
        };
        current::destroy(handle);
        drop(unbound);
    })
}

/// OSMesaMakeCurrent: binds `buffer` (width x height pixels of the context's format and `ty`)
/// and makes the context current on this thread. A NULL context with a NULL buffer unbinds and
/// succeeds; any other failure (NULL or unknown context, NULL buffer, a size below 1 or above
/// the maximum, a type the format does not take, a context current in another thread) changes
/// nothing.
#[no_mangle]
pub extern "C" fn OSMesaMakeCurrent(ctx: *mut c_void, buffer: *mut c_void, ty: u32, width: i32, height: i32) -> u8 {
    guard(0, || {
        let handle = ctx as usize;
        if handle == 0 {
            if !buffer.is_null() {
                return 0;
            }
            return match current::swap_current(None) {
                Ok(old) => {
                    crate::let_go(old);
                    1
                }
                Err(_) => 0,
            };
        }
        let max = MAX_DIMENSION as i32;
        if buffer.is_null() || width < 1 || height < 1 || width > max || height > max {
            return 0;
        }
        if handle == current::current_handle() {
            // Already this thread's: bind the new buffer in place.
            return current::with_current(|o| bind_buffer(o.context(), buffer, ty, width as u32, height as u32))
                .unwrap_or(false) as u8;
        }
        // A context is current in one thread at most: taking it fails if another has it.
        let Some(mut owner) = current::lookup(handle).and_then(|cell| cell.take()) else { return 0 };
        if !bind_buffer(owner.context(), buffer, ty, width as u32, height as u32) {
            return 0;
        }
        match current::swap_current(Some(owner)) {
            Ok(old) => {
                crate::let_go(old);
                1
            }
            Err(_) => 0,
        }
    })
}

/// Binds the program's buffer to `c`; false (nothing changed) for a type the format does not
/// take or no memory for the buffers.
fn bind_buffer(c: &mut GlContext, buffer: *mut c_void, ty: u32, w: u32, h: u32) -> bool {
    let Some(user) = UserFormat::from_osmesa(c.osmesa_format, ty) else { return false };
    if c.engine.bind_drawable_as(w, h, user.color_format()).is_err() {
        return false;
    }
    // The row length, the Y direction and the depth copy belong to the context.
    let (row_length, y_up, mut depth_copy) = match std::mem::replace(&mut c.surface, Surface::None) {
        Surface::OsMesa(b) => (b.row_length, b.y_up, b.depth_copy),
        _ => (0, true, None),
    };
    if let Some(copy) = depth_copy.as_mut() {
        if (copy.width, copy.height) != (w, h) && !copy.resize(w, h) {
            depth_copy = None;
        }
    }
    c.surface = Surface::OsMesa(UserBuffer { ptr: buffer.cast(), ty, width: w, height: h, row_length, y_up, depth_copy });
    true
}

#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> *mut c_void {
    current::current_handle() as *mut c_void
}

/// OSMesaPixelStore: OSMESA_ROW_LENGTH (kept as given) and OSMESA_Y_UP (non-zero: bottom row
/// first) of the current context; another name is ignored, as Mesa does (no GL error).
#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: i32, value: i32) {
    crate::with_ctx(|c| {
        let Surface::OsMesa(b) = &mut c.surface else { return };
        match pname as u32 {
            gl::OSMESA_ROW_LENGTH => b.row_length = value,
            gl::OSMESA_Y_UP => b.y_up = value != 0,
            _ => {}
        }
    })
}

/// OSMesaGetIntegerv: one value of the current context's buffer; an unknown name writes nothing.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: i32, value: *mut i32) {
    if value.is_null() {
        return;
    }
    let pname = pname as u32;
    let max = || matches!(pname, gl::OSMESA_MAX_WIDTH | gl::OSMESA_MAX_HEIGHT).then_some(MAX_DIMENSION as i32);
    let v = if current::current_handle() == 0 {
        // No context: Mesa reports no buffer, and its limits.
        if matches!(pname, gl::OSMESA_WIDTH | gl::OSMESA_HEIGHT) { Some(0) } else { max() }
    } else {
        crate::with_ctx(|c| -> Option<i32> {
            let fmt = c.osmesa_format as i32;
            let Surface::OsMesa(b) = &c.surface else { return max() };
            Some(match pname {
                gl::OSMESA_WIDTH => b.width as i32,
                gl::OSMESA_HEIGHT => b.height as i32,
                gl::OSMESA_FORMAT => fmt,
                gl::OSMESA_TYPE => b.ty as i32,
                gl::OSMESA_ROW_LENGTH => b.row_length,
                gl::OSMESA_Y_UP => b.y_up as i32,
                _ => return max(),
            })
        })
    };
    if let Some(v) = v {
        // SAFETY: the program passes a pointer to one int.
        unsafe { value.write_unaligned(v) };
    }
}

/// OSMesaGetDepthBuffer: the size, the bytes per value (2 or 4) and the program's copy of the
/// depth buffer (see [`DepthCopy`]); GL_FALSE and zeros without a depth buffer (or for a
/// context current in another thread).
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(ctx: *mut c_void, width: *mut i32, height: *mut i32, bytes_per_value: *mut i32, buffer: *mut *mut c_void) -> u8 {
    guard(0, || {
        let found = current::with_handle(ctx as usize, depth_copy).flatten();
        let (size, copy) = found.unwrap_or(((0, 0, 0), None));
        let p = copy.unwrap_or(std::ptr::null_mut());
        // SAFETY: the out-pointers, where not NULL, point to one value each.
        unsafe {
            crate::convert::write_array(width, &[size.0]);
            crate::convert::write_array(height, &[size.1]);
            crate::convert::write_array(bytes_per_value, &[size.2]);
            if copy.is_some() || found.is_none() {
                crate::convert::write_array(buffer, &[p]);
            }
        }
        copy.is_some() as u8
    })
}

/// What OSMesaGetDepthBuffer reports: (width, height, bytes per value), and the copy's address.
type DepthReport = ((i32, i32, i32), Option<*mut c_void>);

/// The width, height and bytes per value of `c`'s depth buffer, and the address of its copy
/// (made by the first call); None without a depth buffer, no copy when memory runs out (Mesa
/// then reports the size and fails). The copy stays where it is until the context is bound to
/// a buffer of another size or destroyed.
fn depth_copy(c: &mut GlContext) -> Option<DepthReport> {
    let Surface::OsMesa(buf) = &mut c.surface else { return None };
    let guard = c.engine.framebuffer()?;
    let fb: &luz_fragment::Framebuffer = &guard;
    let bytes_per_value = if fb.depth.as_ref()?.bits <= 16 { 2 } else { 4 };
    if buf.depth_copy.is_none() {
        buf.depth_copy = DepthCopy::new(fb).map(|mut copy| {
            copy.refresh(fb);
            copy
        });
    }
    let size = (fb.width as i32, fb.height as i32, bytes_per_value);
    Some((size, buf.depth_copy.as_mut().map(|copy| copy.words.as_mut_ptr().cast::<c_void>())))
}

/// OSMesaGetColorBuffer: the buffer last bound to the context (also once it is no longer
/// current); GL_FALSE and zeros if it never had one (or is current in another thread).
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(ctx: *mut c_void, width: *mut i32, height: *mut i32, format: *mut i32, buffer: *mut *mut c_void) -> u8 {
    guard(0, || {
        let bound = current::with_handle(ctx as usize, |c| match &c.surface {
            Surface::OsMesa(b) => Some((b.width as i32, b.height as i32, c.osmesa_format as i32, b.ptr.cast::<c_void>())),
            _ => None,
        })
        .flatten();
        let (w, h, f, p) = bound.unwrap_or((0, 0, 0, std::ptr::null_mut()));
        // SAFETY: the out-pointers, where not NULL, point to one value each.
        unsafe {
            crate::convert::write_array(width, &[w]);
            crate::convert::write_array(height, &[h]);
            crate::convert::write_array(format, &[f]);
            crate::convert::write_array(buffer, &[p]);
        }
        bound.is_some() as u8
    })
}

/// OSMesaGetProcAddress: every entry point luz exports, under each name it advertises.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const c_char) -> *const c_void {
    if name.is_null() {
        return std::ptr::null();
    }
    // SAFETY: the program passes a NUL-terminated string.
    let n = unsafe { CStr::from_ptr(name) };
    crate::proc_address(n.to_bytes()) as *const c_void
}

#[no_mangle]
pub extern "C" fn OSMesaColorClamp(enable: u8) {
    crate::with_ctx(|c| c.engine.set_color_clamp(enable != 0));
}

/// OSMesaPostprocess: Mesa's post-processing filters are not part of luz; the call does nothing.
#[no_mangle]
pub extern "C" fn OSMesaPostprocess(_ctx: *mut c_void, _filter: *const c_char, _enable_value: u32) {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::misc::glFinish;
    use crate::gl::state::{glClear, glClearColor, glClearDepth, glClearStencil};
    use std::ptr::{null, null_mut};

    const ALL: u32 = gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT;

    fn attribs(list: &[i32]) -> *mut c_void {
        // SAFETY: `list` ends with 0.
        unsafe { OSMesaCreateContextAttribs(list.as_ptr(), null_mut()) }
    }

    fn int(pname: u32) -> i32 {
        let mut v = -99;
        // SAFETY: room for one value.
        unsafe { OSMesaGetIntegerv(pname as i32, &mut v) };
        v
    }

    fn gl_int(pname: u32) -> i32 {
        let mut v = [-99i32; 4];
        // SAFETY: room for 4 values.
        unsafe { crate::gl::get::glGetIntegerv(pname, v.as_mut_ptr()) };
        v[0]
    }

    #[test]
    fn attribs_give_null_above_1_5_or_for_a_core_profile() {
        let (major, minor) = (gl::OSMESA_CONTEXT_MAJOR_VERSION as i32, gl::OSMESA_CONTEXT_MINOR_VERSION as i32);
        let profile = gl::OSMESA_PROFILE as i32;
        assert!(attribs(&[profile, gl::OSMESA_CORE_PROFILE as i32, 0]).is_null());
        assert!(attribs(&[major, 2, minor, 1, 0]).is_null());
        assert!(attribs(&[major, 3, 0]).is_null());
        assert!(attribs(&[major, 1, minor, 6, 0]).is_null());
        assert!(attribs(&[major, 0, 0]).is_null());
        assert!(attribs(&[gl::OSMESA_FORMAT as i32, 0x1234, 0]).is_null());
        let c = attribs(&[profile, gl::OSMESA_COMPAT_PROFILE as i32, major, 1, minor, 5, 0]);
        assert!(!c.is_null());
        // The buffers default to none.
        let mut buf = [0u8; 4 * 4 * 4];
        assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 4, 4), 1);
        assert_eq!((gl_int(gl::DEPTH_BITS), gl_int(gl::STENCIL_BITS), gl_int(gl::ACCUM_RED_BITS)), (0, 0, 0));
        OSMesaDestroyContext(c);
        assert!(OSMesaGetCurrentContext().is_null());
    }

    #[test]
    fn failed_make_current_changes_nothing() {
        let c = OSMesaCreateContext(gl::OSMESA_RGBA, null_mut());
        let mut buf = vec![0u8; 8 * 8 * 4];
        let b = buf.as_mut_ptr().cast::<c_void>();
        assert_eq!(OSMesaMakeCurrent(c, b, gl::UNSIGNED_BYTE, 8, 8), 1);
        let max = MAX_DIMENSION as i32;
        for (w, h) in [(max + 1, 8), (8, max + 1), (i32::MAX, i32::MAX), (0, 8), (8, -5)] {
            assert_eq!(OSMesaMakeCurrent(c, b, gl::UNSIGNED_BYTE, w, h), 0, "{w} x {h}");
        }
        assert_eq!(OSMesaMakeCurrent(c, null_mut(), gl::UNSIGNED_BYTE, 8, 8), 0);
        assert_eq!(OSMesaMakeCurrent(c, b, gl::UNSIGNED_SHORT_5_6_5, 8, 8), 0);
        assert_eq!(OSMesaMakeCurrent(null_mut(), b, gl::UNSIGNED_BYTE, 8, 8), 0);
        assert_eq!(OSMesaGetCurrentContext(), c);
        assert_eq!((int(gl::OSMESA_WIDTH), int(gl::OSMESA_TYPE)), (8, gl::UNSIGNED_BYTE as i32));
        assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), 1);
        assert!(OSMesaGetCurrentContext().is_null());
        assert_eq!((int(gl::OSMESA_WIDTH), int(gl::OSMESA_MAX_HEIGHT), int(gl::OSMESA_FORMAT)), (0, max, -99));
        OSMesaDestroyContext(c);
    }

    #[test]
    fn color_index_contexts_take_no_buffer() {
        let c = OSMesaCreateContext(gl::OSMESA_COLOR_INDEX, null_mut());
        assert!(!c.is_null());
        let mut buf = [0u8; 16];
        assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 2, 2), 0);
        OSMesaDestroyContext(c);
    }

    #[test]
    fn bgr_buffers_hold_blue_green_red() {
        let c = OSMesaCreateContextExt(gl::OSMESA_BGR, 0, 0, 0, null_mut());
        let mut buf = [0u8; 2 * 3 + 1];
        assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 2, 1), 1);
        glClearColor(0.25, 0.5, 0.75, 1.0);
        glClear(gl::COLOR_BUFFER_BIT);
        glFinish();
        // round(0.25 * 255) = 64, round(0.5 * 255) = 128, round(0.75 * 255) = 191.
        assert_eq!(buf, [191, 128, 64, 191, 128, 64, 0]);
        OSMesaDestroyContext(c);
    }

    #[test]
    fn a_row_length_below_the_width_or_negative_writes_nothing() {
        let c = OSMesaCreateContextExt(gl::OSMESA_RGBA, 0, 0, 0, null_mut());
        let mut buf = vec![0x55u8; 4 * 2 * 4];
        assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 4, 2), 1);
        glClearColor(1.0, 1.0, 1.0, 1.0);
        glClear(gl::COLOR_BUFFER_BIT);
        for row in [-3, 1] {
            OSMesaPixelStore(gl::OSMESA_ROW_LENGTH as i32, row);
            assert_eq!(int(gl::OSMESA_ROW_LENGTH), row);
            glFinish();
            assert!(buf.iter().all(|&b| b == 0x55));
        }
        OSMesaPixelStore(gl::OSMESA_ROW_LENGTH as i32, 0);
        glFinish();
        assert!(buf.iter().all(|&b| b == 0xff));
        OSMesaDestroyContext(c);
    }

    #[test]
    fn the_depth_copy_packs_values_and_follows_glfinish() {
        // 24-bit depth with stencil: z in the low 24 bits, the stencil index above.
        let c = OSMesaCreateContextExt(gl::OSMESA_RGBA, 24, 8, 0, null_mut());
        let mut buf = [0u8; 3 * 4];
        assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 3, 1), 1);
        glClearDepth(0.25);
        glClearStencil(0x3c);
        glClear(ALL);
        let (mut w, mut h, mut bpv, mut p) = (0, 0, 0, null_mut::<c_void>());
        // SAFETY: one value behind each pointer.
        assert_eq!(unsafe { OSMesaGetDepthBuffer(c, &mut w, &mut h, &mut bpv, &mut p) }, 1);
        assert_eq!((w, h, bpv), (3, 1, 4));
        let read = |p: *mut c_void, n: usize| -> Vec<u32> {
            // SAFETY: the copy holds n words.
            unsafe { std::slice::from_raw_parts(p.cast::<u32>(), n) }.to_vec()
        };
        // round(0.25 * (2^24 - 1)) = 0x400000.
        assert_eq!(read(p, 3), [0x3c40_0000; 3]);
        glClearDepth(1.0);
        glClear(gl::DEPTH_BUFFER_BIT);
        assert_eq!(read(p, 3), [0x3c40_0000; 3], "refreshed by glFinish only");
        glFinish();
        assert_eq!(read(p, 3), [0x3cff_ffff; 3]);
        OSMesaDestroyContext(c);

        // 16 bits: two bytes a value, three values in two words.
        let c = OSMesaCreateContextExt(gl::OSMESA_RGBA, 16, 0, 0, null_mut());
        assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 3, 1), 1);
        glClearDepth(0.25);
        glClear(ALL);
        // SAFETY: one value behind each pointer.
        assert_eq!(unsafe { OSMesaGetDepthBuffer(c, &mut w, &mut h, &mut bpv, &mut p) }, 1);
        assert_eq!((w, h, bpv), (3, 1, 2));
        // SAFETY: the copy holds 3 u16 values.
        let v = unsafe { std::slice::from_raw_parts(p.cast::<u16>(), 3) };
        // round(0.25 * 65535) = 16384.
        assert_eq!(v, [0x4000; 3]);
        OSMesaDestroyContext(c);

        // No depth buffer (stencil alone): GL_FALSE and zeros.
        let c = OSMesaCreateContextExt(gl::OSMESA_RGBA, 0, 8, 0, null_mut());
        assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 3, 1), 1);
        // SAFETY: one value behind each pointer.
        assert_eq!(unsafe { OSMesaGetDepthBuffer(c, &mut w, &mut h, &mut bpv, &mut p) }, 0);
        assert_eq!((w, h, bpv, p), (0, 0, 0, null_mut()));
        OSMesaDestroyContext(c);
    }

    #[test]
    fn making_another_context_current_writes_the_old_buffer() {
        let a = OSMesaCreateContextExt(gl::OSMESA_RGBA, 0, 0, 0, null_mut());
        let b = OSMesaCreateContextExt(gl::OSMESA_RGBA, 0, 0, 0, null_mut());
        let (mut abuf, mut bbuf) = ([0u8; 4], [0u8; 4]);
        assert_eq!(OSMesaMakeCurrent(a, abuf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1), 1);
        glClearColor(1.0, 0.0, 1.0, 1.0);
        glClear(gl::COLOR_BUFFER_BIT);
        assert_eq!(abuf, [0; 4]);
        assert_eq!(OSMesaMakeCurrent(b, bbuf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1), 1);
        assert_eq!(abuf, [255, 0, 255, 255]);
        glClearColor(0.0, 1.0, 0.0, 1.0);
        glClear(gl::COLOR_BUFFER_BIT);
        assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), 1);
        assert_eq!(bbuf, [0, 255, 0, 255]);
        OSMesaDestroyContext(a);
        OSMesaDestroyContext(b);
    }

    #[test]
    fn a_context_current_in_another_thread_is_refused_and_outlives_its_destroy() {
        let ctx = OSMesaCreateContextExt(gl::OSMESA_RGBA, 0, 0, 0, null_mut()) as usize;
        let barrier = std::sync::Arc::new(std::sync::Barrier::new(2));
        let b = barrier.clone();
        let other = std::thread::spawn(move || {
            let c = ctx as *mut c_void;
            let mut buf = [0u8; 4];
            assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1), 1);
            b.wait();
            // The main thread tries to take it, then destroys it.
            b.wait();
            assert_eq!(OSMesaGetCurrentContext(), c, "still this thread's");
            glClearColor(0.0, 1.0, 0.0, 1.0);
            glClear(gl::COLOR_BUFFER_BIT);
            glFinish();
            assert_eq!(buf, [0, 255, 0, 255]);
            assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), 1);
            // Released, it is gone.
            assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1), 0);
        });
        barrier.wait();
        let c = ctx as *mut c_void;
        let mut mine = [0u8; 4];
        assert_eq!(OSMesaMakeCurrent(c, mine.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1), 0);
        assert!(OSMesaGetCurrentContext().is_null());
        let (mut w, mut p) = (-1, null_mut::<c_void>());
        // SAFETY: one value behind each pointer (or NULL).
        assert_eq!(unsafe { OSMesaGetColorBuffer(c, &mut w, null_mut(), null_mut(), &mut p) }, 0);
        assert_eq!((w, p), (0, null_mut()));
        OSMesaDestroyContext(c);
        assert_eq!(OSMesaMakeCurrent(c, mine.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1), 0);
        barrier.wait();
        other.join().unwrap();
    }

    #[test]
    fn null_out_pointers_and_names_are_harmless() {
        let c = OSMesaCreateContext(gl::OSMESA_RGBA, null_mut());
        let n = null_mut();
        // SAFETY: NULL out-pointers are allowed and written nothing.
        unsafe {
            assert_eq!(OSMesaGetColorBuffer(c, n, n, n, null_mut()), 0);
            assert_eq!(OSMesaGetDepthBuffer(c, n, n, n, null_mut()), 0);
            assert_eq!(OSMesaGetDepthBuffer(null_mut(), n, n, n, null_mut()), 0);
            OSMesaGetIntegerv(gl::OSMESA_WIDTH as i32, n);
            assert!(OSMesaGetProcAddress(null()).is_null());
        }
        OSMesaPixelStore(gl::OSMESA_ROW_LENGTH as i32, 4);
        OSMesaDestroyContext(c);
    }

    #[test]
    fn proc_addresses_name_functions_only() {
        let find = |name: &CStr| {
            // SAFETY: a NUL-terminated name.
            unsafe { OSMesaGetProcAddress(name.as_ptr()) }
        };
        assert_eq!(find(c"OSMesaMakeCurrent"), OSMesaMakeCurrent as *const c_void);
        assert_eq!(find(c"glClear"), glClear as *const c_void);
        assert!(!find(c"glActiveTextureARB").is_null());
        assert!(find(c"glFooBar").is_null());
        assert!(find(c"OSMesaNothing").is_null());
        assert!(find(c"").is_null());
    }
}
