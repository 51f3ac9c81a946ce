//! Selection and feedback entry points (OpenGL 1.5 sections 5.2, 5.3): glSelectBuffer,
//! glFeedbackBuffer, glPassThrough, glInitNames, glLoadName, glPushName, glPopName, and the
//! copy of the results into the program's buffer when glRenderMode (gl/pixels.rs) leaves
//! SELECT or FEEDBACK mode.
//!
//! In: C values and the program's buffer pointers. Out: engine calls (luz::select); the
//! buffers' addresses, kept per context in [`ClientBuffers`] (a field of `GlContext`).
//! The engine collects the hit records and feedback values in its own vectors, at most the
//! size given; glRenderMode copies them into the buffer when it returns, which is when the
//! spec lets a program read them (Mesa writes while drawing: a program that looks at its buffer
//! before glRenderMode returns sees the old contents in luz).
//! glSelectBuffer and glFeedbackBuffer run at once, also while a list is compiled (section
//! 5.4); glPassThrough and the name commands are compiled. A bad feedback type is
//! GL_INVALID_ENUM, a NULL buffer with a positive size GL_INVALID_VALUE (Mesa: glFeedbackBuffer).

use luz::select::{FeedbackType, RenderOutput};
use luz_core::GlError;

/// The program's selection and feedback buffers, as glSelectBuffer and glFeedbackBuffer gave
/// them (addresses; 0 for none) with their sizes in values.
#[derive(Clone, Copy, Debug, Default)]
pub struct ClientBuffers {
    select: usize,
    select_size: usize,
    feedback: usize,
    feedback_size: usize,
}

#[no_mangle]
pub extern "C" fn glSelectBuffer(size: i32, buffer: *mut u32) {
    crate::with_ctx(|c| {
        if size > 0 && buffer.is_null() && !c.engine.in_begin_end() {
            return c.engine.record_error(GlError::InvalidValue);
        }
        match c.engine.select_buffer(size, buffer as usize) {
            Ok(()) => {
                c.select.select = buffer as usize;
                c.select.select_size = size as usize;
            }
            Err(e) => c.engine.record_error(e),
        }
    })
}

#[no_mangle]
pub extern "C" fn glFeedbackBuffer(size: i32, ty: u32, buffer: *mut f32) {
    crate::with_ctx(|c| {
        let e = &mut c.engine;
        if e.in_begin_end() {
            return e.record_error(GlError::InvalidOperation);
        }
        let Some(t) = FeedbackType::from_gl(ty) else {
            return e.record_error(GlError::InvalidEnum);
        };
        if size > 0 && buffer.is_null() {
            return e.record_error(GlError::InvalidValue);
        }
        match e.feedback_buffer(size, t, buffer as usize) {
            Ok(()) => {
                c.select.feedback = buffer as usize;
                c.select.feedback_size = size as usize;
            }
            Err(err) => e.record_error(err),
        }
    })
}

/// After glRenderMode returned: copies what leaving SELECT or FEEDBACK produced into the
/// program's buffer.
pub(crate) fn deliver(c: &mut crate::GlContext) {
    let Some(out) = c.engine.take_render_output() else {
        return;
    };
    let b = c.select;
    match out {
        RenderOutput::Select(v) if b.select != 0 => {
            let n = v.len().min(b.select_size);
            // SAFETY: glSelectBuffer was given room for `select_size` values at this address,
            // which the program keeps valid while in SELECT mode (section 5.2); n is at most that.
            unsafe { crate::convert::write_array(b.select as *mut u32, &v[..n]) };
        }
        RenderOutput::Feedback(v) if b.feedback != 0 => {
            let n = v.len().min(b.feedback_size);
            // SAFETY: as above, for glFeedbackBuffer's `feedback_size` floats (section 5.3).
            unsafe { crate::convert::write_array(b.feedback as *mut f32, &v[..n]) };
        }
        _ => {}
    }
}

#[no_mangle]
pub extern "C" fn glPassThrough(token: f32) {
    crate::cmd(move |c| c.pass_through(token));
}

#[no_mangle]
pub extern "C" fn glInitNames() {
    crate::cmd(|c| c.init_names());
}

#[no_mangle]
pub extern "C" fn glLoadName(name: u32) {
    crate::cmd(move |c| c.load_name(name));
}

#[no_mangle]
pub extern "C" fn glPushName(name: u32) {
    crate::cmd(move |c| c.push_name(name));
}

#[no_mangle]
pub extern "C" fn glPopName() {
    crate::cmd(|c| c.pop_name());
}
