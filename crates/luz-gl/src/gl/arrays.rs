//! Vertex array and buffer object entry points (OpenGL 1.5 sections 2.8 and 2.9): the
//! glXxxPointer commands (and GL_EXT_vertex_array's forms with a count, which is ignored as
//! Mesa does), glInterleavedArrays, glArrayElement, glDrawArrays, glDrawElements,
//! glDrawRangeElements, glMultiDrawArrays, glMultiDrawElements, and glGenBuffers …
//! glUnmapBuffer with their ARB names.
//!
//! None of these is compiled as a command: pointer and buffer commands are client state or
//! execute immediately, and the draws compile the data they read, which the engine does
//! (luz/src/arrays.rs). Enums are decoded here in Mesa's error order (count before mode before
//! type); the application's memory reaches the engine only through [`AppMemory`], which makes
//! a slice of exactly the bytes the engine asks for.

use crate::convert::read_vec;
use luz::arrays::{ClientMemory, IndexType, InterleavedFormat};
use luz::buffer::{BufferAccess, BufferTarget, BufferUsage};
use luz::state::arrays::{ArrayKind, ArrayType};
use luz::state::raster::PrimitiveMode;
use luz::Context;
use luz_core::{GlError, GlResult};
use std::ffi::c_void;

/// Addresses below this are never readable (the null page): an offset passed as a pointer
/// with no buffer bound is GL_INVALID_VALUE at draw time instead of a crash.
const NULL_PAGE: usize = 4096;

/// The application's memory, for the engine's reads during one command.
struct AppMemory;

impl ClientMemory for AppMemory {
    fn read(&self, addr: usize, len: usize) -> Option<&[u8]> {
        if len == 0 {
            return Some(&[]);
        }
        if addr < NULL_PAGE || len > isize::MAX as usize || addr.checked_add(len).is_none() {
            return None;
        }
        // SAFETY: the engine asks only for the bytes of array elements (or indices, or buffer
        // data) that the GL command being executed reads; the command's contract is that the
        // application's pointers address that much readable memory, unchanged during the call.
        Some(unsafe { std::slice::from_raw_parts(addr as *const u8, len) })
    }
}

/// Which array a pointer command sets; `None` is the client active texture unit's.
fn set_pointer(kind: Option<ArrayKind>, size: i32, ty: u32, stride: i32, ptr: *const c_void) {
    let addr = ptr as usize;
    crate::run(move |c| {
        c.outside_begin_end()?;
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        let ty = ArrayType::from_gl(ty).ok_or(GlError::InvalidEnum)?;
        let kind = kind.unwrap_or(ArrayKind::TexCoord(c.state.textures.client_active));
        c.array_pointer(kind, size, ty, stride, addr)
    });
}

#[no_mangle]
pub extern "C" fn glVertexPointer(size: i32, ty: u32, stride: i32, ptr: *const c_void) {
    set_pointer(Some(ArrayKind::Vertex), size, ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glNormalPointer(ty: u32, stride: i32, ptr: *const c_void) {
    set_pointer(Some(ArrayKind::Normal), 3, ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glColorPointer(size: i32, ty: u32, stride: i32, ptr: *const c_void) {
    set_pointer(Some(ArrayKind::Color), size, ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glSecondaryColorPointer(size: i32, ty: u32, stride: i32, ptr: *const c_void) {
    set_pointer(Some(ArrayKind::SecondaryColor), size, ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glFogCoordPointer(ty: u32, stride: i32, ptr: *const c_void) {
    set_pointer(Some(ArrayKind::FogCoord), 1, ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glTexCoordPointer(size: i32, ty: u32, stride: i32, ptr: *const c_void) {
    set_pointer(None, size, ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glIndexPointer(ty: u32, stride: i32, ptr: *const c_void) {
    set_pointer(Some(ArrayKind::Index), 1, ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glEdgeFlagPointer(stride: i32, ptr: *const c_void) {
    set_pointer(
        Some(ArrayKind::EdgeFlag),
        1,
        luz_core::gl::UNSIGNED_BYTE,
        stride,
        ptr,
    );
}

// GL_EXT_vertex_array: the element count is ignored (as in Mesa).

#[no_mangle]
pub extern "C" fn glVertexPointerEXT(
    size: i32,
    ty: u32,
    stride: i32,
    _count: i32,
    ptr: *const c_void,
) {
    glVertexPointer(size, ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glNormalPointerEXT(ty: u32, stride: i32, _count: i32, ptr: *const c_void) {
    glNormalPointer(ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glColorPointerEXT(
    size: i32,
    ty: u32,
    stride: i32,
    _count: i32,
    ptr: *const c_void,
) {
    glColorPointer(size, ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glIndexPointerEXT(ty: u32, stride: i32, _count: i32, ptr: *const c_void) {
    glIndexPointer(ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glTexCoordPointerEXT(
    size: i32,
    ty: u32,
    stride: i32,
    _count: i32,
    ptr: *const c_void,
) {
    glTexCoordPointer(size, ty, stride, ptr);
}

#[no_mangle]
pub extern "C" fn glEdgeFlagPointerEXT(stride: i32, _count: i32, ptr: *const u8) {
    glEdgeFlagPointer(stride, ptr.cast());
}

alias!(glSecondaryColorPointerEXT = glSecondaryColorPointer(size: i32, ty: u32, stride: i32, ptr: *const c_void));
alias!(glFogCoordPointerEXT = glFogCoordPointer(ty: u32, stride: i32, ptr: *const c_void));

#[no_mangle]
pub extern "C" fn glInterleavedArrays(format: u32, stride: i32, ptr: *const c_void) {
    let addr = ptr as usize;
    crate::run(move |c| {
        c.outside_begin_end()?;
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        let f = InterleavedFormat::from_gl(format).ok_or(GlError::InvalidEnum)?;
        c.interleaved_arrays(f, stride, addr)
    });
}

#[no_mangle]
pub extern "C" fn glArrayElement(i: i32) {
    crate::run(move |c| c.array_element(i, &AppMemory));
}

alias!(glArrayElementEXT = glArrayElement(i: i32));

fn mode_of(mode: u32) -> GlResult<PrimitiveMode> {
    PrimitiveMode::from_gl(mode).ok_or(GlError::InvalidEnum)
}

fn index_type_of(ty: u32) -> GlResult<IndexType> {
    IndexType::from_gl(ty).ok_or(GlError::InvalidEnum)
}

#[no_mangle]
pub extern "C" fn glDrawArrays(mode: u32, first: i32, count: i32) {
    crate::run(move |c| {
        c.outside_begin_end_or_compile()?;
        if count < 0 {
            return Err(GlError::InvalidValue);
        }
        c.draw_arrays(mode_of(mode)?, first, count, &AppMemory)
    });
}

alias!(glDrawArraysEXT = glDrawArrays(mode: u32, first: i32, count: i32));

#[no_mangle]
pub extern "C" fn glDrawElements(mode: u32, count: i32, ty: u32, indices: *const c_void) {
    let addr = indices as usize;
    crate::run(move |c| {
        c.outside_begin_end_or_compile()?;
        if count < 0 {
            return Err(GlError::InvalidValue);
        }
        let m = mode_of(mode)?;
        c.draw_elements(m, count, index_type_of(ty)?, addr, &AppMemory)
    });
}

#[no_mangle]
pub extern "C" fn glDrawRangeElements(
    mode: u32,
    start: u32,
    end: u32,
    count: i32,
    ty: u32,
    indices: *const c_void,
) {
    let addr = indices as usize;
    crate::run(move |c| {
        c.outside_begin_end_or_compile()?;
        if end < start || count < 0 {
            return Err(GlError::InvalidValue);
        }
        let m = mode_of(mode)?;
        c.draw_range_elements(m, start, end, count, index_type_of(ty)?, addr, &AppMemory)
    });
}

alias!(glDrawRangeElementsEXT = glDrawRangeElements(mode: u32, start: u32, end: u32, count: i32, ty: u32, indices: *const c_void));

/// The C arrays of a glMultiDraw* call, `primcount` entries each; a negative primcount is
/// GL_INVALID_VALUE, an absurd one GL_OUT_OF_MEMORY, a NULL array GL_INVALID_VALUE.
fn multi_len(primcount: i32, ptrs: &[bool]) -> GlResult<usize> {
    if primcount < 0 {
        return Err(GlError::InvalidValue);
    }
    let n = primcount as usize;
    if n > luz::arrays::MAX_DRAW_VERTICES {
        return Err(GlError::OutOfMemory);
    }
    if n > 0 && ptrs.iter().any(|&null| null) {
        return Err(GlError::InvalidValue);
    }
    Ok(n)
}

#[no_mangle]
pub unsafe extern "C" fn glMultiDrawArrays(
    mode: u32,
    first: *const i32,
    count: *const i32,
    primcount: i32,
) {
    crate::run(|c: &mut Context| {
        c.outside_begin_end_or_compile()?;
        let n = multi_len(primcount, &[first.is_null(), count.is_null()])?;
        let m = mode_of(mode)?;
        // SAFETY: both arrays hold `primcount` values (the command's contract); neither is NULL.
        let (firsts, counts) = unsafe {
            (
                read_vec(first, n).unwrap_or_default(),
                read_vec(count, n).unwrap_or_default(),
            )
        };
        let draws: Vec<(i32, i32)> = firsts.into_iter().zip(counts).collect();
        c.multi_draw_arrays(m, &draws, &AppMemory)
    });
}

#[no_mangle]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: u32,
    count: *const i32,
    ty: u32,
    indices: *const *const c_void,
    primcount: i32,
) {
    crate::run(|c: &mut Context| {
        c.outside_begin_end_or_compile()?;
        let n = multi_len(primcount, &[count.is_null(), indices.is_null()])?;
        let m = mode_of(mode)?;
        let t = index_type_of(ty)?;
        // SAFETY: both arrays hold `primcount` values (the command's contract); neither is NULL.
        let (counts, ptrs) = unsafe {
            (
                read_vec(count, n).unwrap_or_default(),
                read_vec(indices, n).unwrap_or_default(),
            )
        };
        let draws: Vec<(i32, usize)> = counts
            .into_iter()
            .zip(ptrs.into_iter().map(|p| p as usize))
            .collect();
        c.multi_draw_elements(m, &draws, t, &AppMemory)
    });
}

alias!(glMultiDrawArraysEXT = glMultiDrawArrays(mode: u32, first: *const i32, count: *const i32, primcount: i32));
alias!(glMultiDrawElementsEXT = glMultiDrawElements(mode: u32, count: *const i32, ty: u32, indices: *const *const c_void, primcount: i32));

// ---- buffer objects ----

fn target_of(target: u32) -> GlResult<BufferTarget> {
    BufferTarget::from_gl(target).ok_or(GlError::InvalidEnum)
}

fn data_addr(p: *const c_void) -> Option<usize> {
    (!p.is_null()).then_some(p as usize)
}

#[no_mangle]
pub unsafe extern "C" fn glGenBuffers(n: i32, buffers: *mut u32) {
    crate::run(|c: &mut Context| {
        c.outside_begin_end()?;
        if n < 0 {
            return Err(GlError::InvalidValue);
        }
        if n > 0 && buffers.is_null() {
            return Err(GlError::InvalidValue);
        }
        let names = c.gen_buffers(n)?;
        // SAFETY: `buffers` has room for n names (the command's contract) and is not NULL.
        unsafe { crate::convert::write_array(buffers, &names) };
        Ok(())
    });
}

#[no_mangle]
pub unsafe extern "C" fn glDeleteBuffers(n: i32, buffers: *const u32) {
    crate::run(|c: &mut Context| {
        c.outside_begin_end()?;
        if n < 0 {
            return Err(GlError::InvalidValue);
        }
        if n as usize > luz::arrays::MAX_DRAW_VERTICES {
            return Err(GlError::OutOfMemory);
        }
        if n == 0 {
            return Ok(());
        }
        // SAFETY: `buffers` holds n names (the command's contract); NULL is refused by read_vec.
        let names = unsafe { read_vec(buffers, n as usize) }.ok_or(GlError::InvalidValue)?;
        c.delete_buffers(&names)
    });
}

#[no_mangle]
pub extern "C" fn glBindBuffer(target: u32, buffer: u32) {
    crate::run(move |c| {
        c.outside_begin_end()?;
        c.bind_buffer(target_of(target)?, buffer)
    });
}

#[no_mangle]
pub extern "C" fn glBufferData(target: u32, size: isize, data: *const c_void, usage: u32) {
    let addr = data_addr(data);
    crate::run(move |c| {
        c.outside_begin_end()?;
        let t = target_of(target)?;
        if size < 0 {
            return Err(GlError::InvalidValue);
        }
        let u = BufferUsage::from_gl(usage).ok_or(GlError::InvalidEnum)?;
        c.buffer_data(t, size, addr, u, &AppMemory)
    });
}

#[no_mangle]
pub extern "C" fn glBufferSubData(target: u32, offset: isize, size: isize, data: *const c_void) {
    let addr = data_addr(data);
    crate::run(move |c| {
        c.outside_begin_end()?;
        let t = target_of(target)?;
        // No data to copy from where size bytes are needed (issue 2: GL_INVALID_VALUE).
        if addr.is_none() && size > 0 {
            return Err(GlError::InvalidValue);
        }
        c.buffer_sub_data(t, offset, size, addr, &AppMemory)
    });
}

#[no_mangle]
pub unsafe extern "C" fn glGetBufferSubData(
    target: u32,
    offset: isize,
    size: isize,
    data: *mut c_void,
) {
    crate::run(|c: &mut Context| {
        c.outside_begin_end()?;
        let bytes = c.get_buffer_sub_data(target_of(target)?, offset, size)?;
        if bytes.is_empty() {
            return Ok(());
        }
        if data.is_null() {
            return Err(GlError::InvalidValue);
        }
        // SAFETY: `data` has room for `size` bytes (the command's contract), and the engine
        // returned exactly `size` bytes after checking the range against the buffer.
        unsafe { std::ptr::copy_nonoverlapping(bytes.as_ptr(), data.cast::<u8>(), bytes.len()) };
        Ok(())
    });
}

#[no_mangle]
pub extern "C" fn glMapBuffer(target: u32, access: u32) -> *mut c_void {
    let p = crate::with_ctx(|c| {
        let r = (|| {
            c.engine.outside_begin_end()?;
            let t = target_of(target)?;
            let a = BufferAccess::from_gl(access).ok_or(GlError::InvalidEnum)?;
            c.engine.map_buffer(t, a)
        })();
        match r {
            Ok(p) => std::ptr::NonNull::new(p),
            Err(e) => {
                c.engine.record_error(e);
                None
            }
        }
    });
    p.map_or(std::ptr::null_mut(), |p| p.as_ptr().cast())
}

#[no_mangle]
pub extern "C" fn glUnmapBuffer(target: u32) -> u8 {
    crate::with_ctx(|c| {
        let r = (|| {
            c.engine.outside_begin_end()?;
            c.engine.unmap_buffer(target_of(target)?)
        })();
        match r {
            Ok(ok) => ok as u8,
            Err(e) => {
                c.engine.record_error(e);
                0
            }
        }
    })
}

alias!(glGenBuffersARB = glGenBuffers(n: i32, buffers: *mut u32));
alias!(glDeleteBuffersARB = glDeleteBuffers(n: i32, buffers: *const u32));
alias!(glBindBufferARB = glBindBuffer(target: u32, buffer: u32));
alias!(glBufferDataARB = glBufferData(target: u32, size: isize, data: *const c_void, usage: u32));
alias!(glBufferSubDataARB = glBufferSubData(target: u32, offset: isize, size: isize, data: *const c_void));
alias!(glGetBufferSubDataARB = glGetBufferSubData(target: u32, offset: isize, size: isize, data: *mut c_void));
alias!(glMapBufferARB = glMapBuffer(target: u32, access: u32) -> *mut c_void);
alias!(glUnmapBufferARB = glUnmapBuffer(target: u32) -> u8);
