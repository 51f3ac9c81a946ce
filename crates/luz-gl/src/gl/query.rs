//! Occlusion query entry points (OpenGL 1.5 sections 4.1.6A and 6.1.12) and their
//! GL_ARB_occlusion_query `…ARB` names.
//!
//! In: C arguments. Out: calls into `luz::query`. Decoding: a target other than SAMPLES_PASSED
//! or an unknown parameter is GL_INVALID_ENUM; a NULL array with names to write or read, or a
//! NULL result pointer, is GL_INVALID_VALUE (Mesa would crash). glGetQueryObject checks the
//! object before the parameter, as Mesa does. glBeginQuery and glEndQuery are compiled into
//! display lists (as in Mesa); glGenQueries, glDeleteQueries, glIsQuery and the queries run at
//! once (section 5.4).

use crate::convert::{read_vec, write_array};
use luz::query::{QueryParam, QueryTarget};
use luz_core::{gl, GlError};

#[no_mangle]
pub unsafe extern "C" fn glGenQueries(n: i32, ids: *mut u32) {
    crate::with_ctx(|c| {
        if n > 0 && ids.is_null() {
            return c.engine.record_error(GlError::InvalidValue);
        }
        match c.engine.gen_queries(n) {
            // SAFETY: the caller's array holds n names; `names` has exactly n.
            Ok(names) => unsafe { write_array(ids, &names) },
            Err(e) => c.engine.record_error(e),
        }
    })
}
alias!(glGenQueriesARB = glGenQueries(n: i32, ids: *mut u32));

#[no_mangle]
pub unsafe extern "C" fn glDeleteQueries(n: i32, ids: *const u32) {
    let names = match usize::try_from(n) {
        Err(_) => return crate::error(GlError::InvalidValue),
        Ok(0) => Vec::new(),
        // SAFETY: the caller's array holds n names, as the command's contract says.
        Ok(count) => match unsafe { read_vec(ids, count) } {
            Some(v) => v,
            None => return crate::error(GlError::InvalidValue),
        },
    };
    crate::run(|c| c.delete_queries(&names));
}
alias!(glDeleteQueriesARB = glDeleteQueries(n: i32, ids: *const u32));

#[no_mangle]
pub extern "C" fn glIsQuery(id: u32) -> u8 {
    crate::with_ctx(|c| match c.engine.is_query(id) {
        Ok(b) => b as u8,
        Err(e) => {
            c.engine.record_error(e);
            0
        }
    })
}
alias!(glIsQueryARB = glIsQuery(id: u32) -> u8);

#[no_mangle]
pub extern "C" fn glBeginQuery(target: u32, id: u32) {
    let Some(t) = QueryTarget::from_gl(target) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.begin_query(t, id));
}
alias!(glBeginQueryARB = glBeginQuery(target: u32, id: u32));

#[no_mangle]
pub extern "C" fn glEndQuery(target: u32) {
    let Some(t) = QueryTarget::from_gl(target) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.end_query(t));
}
alias!(glEndQueryARB = glEndQuery(target: u32));

#[no_mangle]
pub unsafe extern "C" fn glGetQueryiv(target: u32, pname: u32, params: *mut i32) {
    crate::with_ctx(|c| {
        let e = &c.engine;
        let r = e.outside_begin_end().and_then(|_| match (QueryTarget::from_gl(target), QueryParam::from_gl(pname)) {
            (Some(t), Some(p)) => e.get_query(t, p),
            _ => Err(GlError::InvalidEnum),
        });
        match r {
            Ok(_) if params.is_null() => c.engine.record_error(GlError::InvalidValue),
            // SAFETY: the program passes room for one value.
            Ok(v) => unsafe { write_array(params, &[v]) },
            Err(err) => c.engine.record_error(err),
        }
    })
}
alias!(glGetQueryivARB = glGetQueryiv(target: u32, pname: u32, params: *mut i32));

/// The value of `pname` for query object `id`, clamped to `max` (Mesa clamps a count too large
/// for the caller's type to its largest value).
fn query_object_value(id: u32, pname: u32, max: u64) -> Option<u64> {
    crate::with_ctx(|c| {
        let r = c.engine.query_object(id).and_then(|q| match pname {
            gl::QUERY_RESULT => Ok(q.result.min(max)),
            gl::QUERY_RESULT_AVAILABLE => Ok(q.available as u64),
            _ => Err(GlError::InvalidEnum),
        });
        match r {
            Ok(v) => Some(v),
            Err(e) => {
                c.engine.record_error(e);
                None
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectiv(id: u32, pname: u32, params: *mut i32) {
    let Some(v) = query_object_value(id, pname, i32::MAX as u64) else { return };
    if params.is_null() {
        return crate::error(GlError::InvalidValue);
    }
    // SAFETY: the program passes room for one value; `v` fits in an i32.
    unsafe { write_array(params, &[v as i32]) }
}
alias!(glGetQueryObjectivARB = glGetQueryObjectiv(id: u32, pname: u32, params: *mut i32));

#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: u32, pname: u32, params: *mut u32) {
    let Some(v) = query_object_value(id, pname, u32::MAX as u64) else { return };
    if params.is_null() {
        return crate::error(GlError::InvalidValue);
    }
    // SAFETY: the program passes room for one value; `v` fits in a u32.
    unsafe { write_array(params, &[v as u32]) }
}
alias!(glGetQueryObjectuivARB = glGetQueryObjectuiv(id: u32, pname: u32, params: *mut u32));
