//! GL_KHR_debug's entry points (the extension's section 5.5 and 6.1.15; the engine side is
//! luz::debug and luz::label): debug message control, insertion, the callback, the message log,
//! debug groups and object labels.
//!
//! In: the program's enums, counts, strings and pointers. Out: typed calls into the engine; a
//! callback the engine calls through [`deliver`]. None of these commands is compiled into display
//! lists (as in Mesa): they run at once.
//! Invariants: strings are read with their given length, or up to their NUL when the length is
//! negative, and a text as long as MAX_DEBUG_MESSAGE_LENGTH (MAX_LABEL_LENGTH for labels) or more
//! is GL_INVALID_VALUE; the callback is called on the thread of the command that made the message,
//! before that command returns.

use luz::debug::{DebugCallback, DebugFilter, DebugMessage, DebugSeverity, DebugSource, DebugType};
use luz::debug::{MAX_DEBUG_MESSAGE_LENGTH, MAX_LABEL_LENGTH};
use luz::label::LabelKind;
use luz_core::{gl, GlError};
use std::ffi::{c_char, c_void, CStr};

/// GLDEBUGPROC.
type DebugProc = extern "C" fn(u32, u32, u32, u32, i32, *const c_char, *const c_void);

/// Calls the program's GLDEBUGPROC with `m` (the text with a NUL after it, cut at an inner NUL).
fn deliver(cb: &DebugCallback, m: &DebugMessage) {
    let text = m.text.split('\0').next().unwrap_or("");
    let mut bytes = Vec::with_capacity(text.len() + 1);
    bytes.extend_from_slice(text.as_bytes());
    bytes.push(0);
    // SAFETY: `function` is the non-NULL GLDEBUGPROC the program gave glDebugMessageCallback,
    // whose prototype the extension fixes ("anything else will result in undefined behavior").
    let f: DebugProc = unsafe { std::mem::transmute::<usize, DebugProc>(cb.function) };
    f(m.source.to_gl(), m.ty.to_gl(), m.id, m.severity.to_gl(), text.len() as i32, bytes.as_ptr().cast(), cb.user_param as *const c_void);
}

/// Reads a string argument: `length` bytes, or up to the NUL when `length` is negative; `None`
/// when it has `limit` bytes or more (GL_INVALID_VALUE for the caller) or the pointer is NULL.
unsafe fn read_text(p: *const c_char, length: i32, limit: usize) -> Option<String> {
    if p.is_null() {
        return None;
    }
    let bytes: Vec<u8> = if length < 0 {
        // SAFETY: a negative length means the program passes a NUL-terminated string.
        unsafe { CStr::from_ptr(p) }.to_bytes().to_vec()
    } else {
        if length as usize >= limit {
            return None;
        }
        // SAFETY: the program passes `length` readable bytes.
        unsafe { std::slice::from_raw_parts(p.cast::<u8>(), length as usize) }.to_vec()
    };
    (bytes.len() < limit).then(|| String::from_utf8_lossy(&bytes).into_owned())
}

fn optional<T>(e: u32, decode: impl Fn(u32) -> Option<T>) -> Result<Option<T>, GlError> {
    if e == gl::DONT_CARE {
        Ok(None)
    } else {
        decode(e).map(Some).ok_or(GlError::InvalidEnum)
    }
}

#[no_mangle]
pub unsafe extern "C" fn glDebugMessageControl(source: u32, ty: u32, severity: u32, count: i32, ids: *const u32, enabled: u8) {
    let filter = (|| {
        let source = optional(source, DebugSource::from_gl)?;
        let ty = optional(ty, DebugType::from_gl)?;
        let severity = optional(severity, DebugSeverity::from_gl)?;
        if count < 0 {
            return Err(GlError::InvalidValue);
        }
        let ids = if count == 0 {
            None
        } else {
            // SAFETY: the program passes `count` ids.
            Some(unsafe { crate::convert::read_vec(ids, count as usize) }.ok_or(GlError::InvalidValue)?)
        };
        Ok(DebugFilter { source, ty, severity, ids })
    })();
    match filter {
        Ok(f) => crate::run(move |c| c.debug_message_control(f, enabled != 0)),
        Err(e) => crate::error(e),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glDebugMessageInsert(source: u32, ty: u32, id: u32, severity: u32, length: i32, buf: *const c_char) {
    crate::with_ctx(|c| {
        if !c.engine.debug_state().output {
            return; // discarded, with no error (section 5.5.5)
        }
        let (Some(source), Some(ty), Some(severity)) =
            (DebugSource::from_gl(source), DebugType::from_gl(ty), DebugSeverity::from_gl(severity))
        else {
            return c.engine.record_error(GlError::InvalidEnum);
        };
        // SAFETY: the program passes its message as the extension says.
        let Some(text) = (unsafe { read_text(buf, length, MAX_DEBUG_MESSAGE_LENGTH) }) else {
            return c.engine.record_error(GlError::InvalidValue);
        };
        let r = c.engine.debug_message_insert(DebugMessage { source, ty, id, severity, text });
        c.engine.record(r);
    })
}

#[no_mangle]
pub extern "C" fn glDebugMessageCallback(callback: Option<DebugProc>, user_param: *const c_void) {
    let cb = callback.map(|f| DebugCallback { function: f as usize, user_param: user_param as usize, deliver });
    crate::run(move |c| c.set_debug_callback(cb));
}

/// glGetDebugMessageLog: takes up to `count` logged messages and writes what the program asked
/// for of each; the texts go one after another into `message_log`, each with its NUL.
#[no_mangle]
pub unsafe extern "C" fn glGetDebugMessageLog(
    count: u32,
    buf_size: i32,
    sources: *mut u32,
    types: *mut u32,
    ids: *mut u32,
    severities: *mut u32,
    lengths: *mut i32,
    message_log: *mut c_char,
) -> u32 {
    crate::with_ctx(|c| {
        if buf_size < 0 && !message_log.is_null() {
            c.engine.record_error(GlError::InvalidValue);
            return 0;
        }
        let room = (!message_log.is_null()).then_some(buf_size.max(0) as usize);
        let messages = match c.engine.take_debug_messages(count as usize, room) {
            Ok(m) => m,
            Err(e) => {
                c.engine.record_error(e);
                return 0;
            }
        };
        let mut at = 0usize;
        for (i, m) in messages.iter().enumerate() {
            // SAFETY: the program passes arrays of `count` entries where it passes them, and a
            // log of `buf_size` bytes, of which take_debug_messages used no more.
            unsafe {
                let put = |p: *mut u32, v: u32| {
                    if !p.is_null() {
                        p.add(i).write(v)
                    }
                };
                put(sources, m.source.to_gl());
                put(types, m.ty.to_gl());
                put(ids, m.id);
                put(severities, m.severity.to_gl());
                if !lengths.is_null() {
                    lengths.add(i).write(m.text.len() as i32 + 1);
                }
                if !message_log.is_null() {
                    let dst = message_log.add(at).cast::<u8>();
                    std::ptr::copy_nonoverlapping(m.text.as_ptr(), dst, m.text.len());
                    dst.add(m.text.len()).write(0);
                }
            }
            at += m.text.len() + 1;
        }
        messages.len() as u32
    })
}

#[no_mangle]
pub unsafe extern "C" fn glPushDebugGroup(source: u32, id: u32, length: i32, message: *const c_char) {
    let Some(source) = DebugSource::from_gl(source) else { return crate::error(GlError::InvalidEnum) };
    // SAFETY: the program passes its message as the extension says.
    let Some(text) = (unsafe { read_text(message, length, MAX_DEBUG_MESSAGE_LENGTH) }) else {
        return crate::error(GlError::InvalidValue);
    };
    crate::run(move |c| c.push_debug_group(source, id, text));
}

#[no_mangle]
pub extern "C" fn glPopDebugGroup() {
    crate::run(|c| c.pop_debug_group());
}

#[no_mangle]
pub unsafe extern "C" fn glObjectLabel(identifier: u32, name: u32, length: i32, label: *const c_char) {
    let Some(kind) = LabelKind::from_gl(identifier) else { return crate::error(GlError::InvalidEnum) };
    let text = if label.is_null() {
        None
    } else {
        // SAFETY: the program passes its label as the extension says.
        match unsafe { read_text(label, length, MAX_LABEL_LENGTH) } {
            Some(t) => Some(t),
            None => return crate::error(GlError::InvalidValue),
        }
    };
    crate::run(move |c| c.object_label(kind, name, text));
}

/// Writes `text` for glGetObjectLabel/glGetObjectPtrLabel: at most `buf_size` - 1 bytes and a
/// NUL into `label`, the count written (or the whole length, with no buffer) into `length`.
unsafe fn write_label(text: &str, buf_size: i32, length: *mut i32, label: *mut c_char) {
    let n = if label.is_null() {
        text.len()
    } else {
        let n = text.len().min((buf_size.max(1) - 1) as usize);
        if buf_size > 0 {
            // SAFETY: the program passes `buf_size` bytes at `label`.
            unsafe {
                std::ptr::copy_nonoverlapping(text.as_ptr(), label.cast::<u8>(), n);
                label.add(n).write(0);
            }
        }
        n
    };
    if !length.is_null() {
        // SAFETY: the program passes room for one value.
        unsafe { length.write(n as i32) };
    }
}

#[no_mangle]
pub unsafe extern "C" fn glGetObjectLabel(identifier: u32, name: u32, buf_size: i32, length: *mut i32, label: *mut c_char) {
    let Some(kind) = LabelKind::from_gl(identifier) else { return crate::error(GlError::InvalidEnum) };
    if buf_size < 0 {
        return crate::error(GlError::InvalidValue);
    }
    crate::with_ctx(|c| match c.engine.get_object_label(kind, name) {
        // SAFETY: the program passes the buffers the extension describes.
        Ok(text) => unsafe { write_label(&text, buf_size, length, label) },
        Err(e) => c.engine.record_error(e),
    })
}

/// luz has no sync objects: no pointer names one (GL_INVALID_VALUE).
#[no_mangle]
pub extern "C" fn glObjectPtrLabel(_ptr: *const c_void, _length: i32, _label: *const c_char) {
    crate::run(|c| {
        c.outside_begin_end()?;
        Err(GlError::InvalidValue)
    });
}

#[no_mangle]
pub extern "C" fn glGetObjectPtrLabel(_ptr: *const c_void, _buf_size: i32, _length: *mut i32, _label: *mut c_char) {
    glObjectPtrLabel(std::ptr::null(), 0, std::ptr::null());
}
