//! The C ABI of luz: every `gl*`, `OSMesa*` (and later `glX*`) entry point.
//!
//! In: C calls with raw GL values and pointers. Out: typed calls into the [`luz`] engine, and GL
//! errors recorded on the current context.
//! Invariants:
//! - Each entry point decodes its enums (an unknown one is `GL_INVALID_ENUM` here), turns pointers
//!   into slices only after checking them, and then calls the engine, which trusts typed values.
//! - No panic crosses the boundary: every entry point runs inside [`with_ctx`] or [`guard`], which
//!   catch a panic and record `GL_OUT_OF_MEMORY` or return a neutral value instead.
//! - One engine and one current context per thread, whichever of libOSMesa.so.8 and libGL.so.1
//!   the program loaded: both are thin libraries that depend on this one. A context is touched
//!   only by its one owner ([`current`]): the thread that has it current, through `with_ctx`.

#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
// The C entry points (and the Xlib helpers behind GLX) take the program's pointers by the API's
// contract; every dereference sits in an `unsafe` block with its SAFETY comment.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use luz::Context;
use luz_core::{GlError, GlResult};
use std::panic::{catch_unwind, AssertUnwindSafe};

#[macro_use]
mod macros;
pub mod convert;
pub mod current;
pub mod gl;
pub mod glx;
pub mod osmesa;

/// A named entry point for the proc-address table.
pub struct Proc(pub &'static str, pub *const ());

// SAFETY: the pointers are addresses of functions, which never change and are never written.
unsafe impl Sync for Proc {}

include!(concat!(env!("OUT_DIR"), "/procs.rs"));

/// Copies a context's image to its surface (glFlush, glFinish).
pub fn present(c: &mut GlContext) {
    match c.surface {
        Surface::None => {}
        Surface::OsMesa(_) => osmesa::present(c),
        Surface::Glx(_) => glx::present(c),
    }
}

/// Where a context draws: the surface behind its default framebuffer.
pub enum Surface {
    None,
    /// An OSMesa user buffer, written at glFlush/glFinish.
    OsMesa(osmesa::UserBuffer),
    /// A GLX drawable, written at glXSwapBuffers (and glFlush/glFinish for the front buffer).
    Glx(glx::GlxSurface),
}

/// A context as the C side holds it: the engine plus what its window system binding needs.
/// It lives in a [`current::ContextCell`] and is reached through the cell's one owner.
pub struct GlContext {
    pub engine: Context,
    pub surface: Surface,
    /// The OSMesa format the context was created with (OSMESA_RGBA …).
    pub osmesa_format: u32,
    /// The program's selection and feedback buffers (gl::select).
    pub select: gl::select::ClientBuffers,
}

/// What is fixed when a context is made, readable by any thread without owning the context.
pub struct ContextInfo {
    /// For contexts made later to share its objects (sharelist, share_list).
    pub share_group: luz::ShareGroup,
    /// A GLX context's config, render type and share context; None for OSMesa.
    pub glx: Option<glx::GlxAttributes>,
}

/// Runs `f` on the current context; with no current context a GL call does nothing (as in
/// Mesa) and returns `R::default()`. A panic inside, on this thread or on a rasterizer worker
/// (rayon hands it on to this thread), is contained and recorded as GL_OUT_OF_MEMORY (the only
/// error a caller can do nothing about).
#[inline]
pub fn with_ctx<R: Default>(f: impl FnOnce(&mut GlContext) -> R) -> R {
    current::with_current(|owner| match catch_unwind(AssertUnwindSafe(|| f(owner.context()))) {
        Ok(r) => r,
        Err(_) => {
            owner.context().engine.record_error(GlError::OutOfMemory);
            R::default()
        }
    })
    .unwrap_or_default()
}

/// Lets go of a context that stops being current: its image goes to its surface first, as
/// glFlush would (GLX 1.4 section 3.3.7: an implicit glFlush; Mesa's OSMesa flushes the context
/// it releases), and then any thread may make it current (or it is freed, if destroyed).
pub(crate) fn let_go(old: Option<current::Owner>) {
    let Some(mut old) = old else { return };
    let c = old.context();
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if matches!(c.surface, Surface::Glx(_)) {
            let r = c.engine.finish();
            c.engine.record(r);
        }
        present(c);
    }));
}

/// Runs an engine command on the current context and records its error.
#[inline]
pub fn run(f: impl FnOnce(&mut Context) -> GlResult) {
    with_ctx(|c| {
        let r = f(&mut c.engine);
        c.engine.record(r);
    })
}

/// Runs a command that display lists compile (section 5.4): in compile mode it is stored, in
/// compile-and-execute mode stored and run, otherwise run.
#[inline]
pub fn cmd(f: impl Fn(&mut Context) -> GlResult + Send + Sync + 'static) {
    with_ctx(|c| c.engine.submit(f))
}

/// Records `e` on the current context, for an argument that an entry point rejects before the
/// engine sees it. Between glBegin and glEnd the command itself is not allowed, and that is the
/// error recorded: a call with several errors may record any of them (section 2.5), and Mesa
/// records GL_INVALID_OPERATION. The commands allowed there use [`error_in_primitive`].
#[inline]
pub fn error(e: GlError) {
    with_ctx(|c| {
        let e = if c.engine.in_begin_end() { GlError::InvalidOperation } else { e };
        c.engine.record_error(e)
    })
}

/// As [`error`], for a command that display lists compile: while a list is compiled the error
/// is compiled too and arises when the list runs (and now, in GL_COMPILE_AND_EXECUTE), as a
/// compiled command's errors do (section 5.4; Mesa's list compiler stores such calls unchecked).
/// Inside glBegin/glEnd it is GL_INVALID_OPERATION, as [`error`] says.
pub fn compiled_error(e: GlError) {
    with_ctx(|c| {
        if c.engine.is_compiling() {
            c.engine.submit(move |c| Err(if c.in_begin_end() { GlError::InvalidOperation } else { e }));
        } else {
            let e = if c.engine.in_begin_end() { GlError::InvalidOperation } else { e };
            c.engine.record_error(e)
        }
    })
}

/// Records `e` as it is, for the commands allowed between glBegin and glEnd (section 2.6.3:
/// vertex attributes, glMaterial, glArrayElement, glCallList(s), glEvalCoord/Point).
#[inline]
pub fn error_in_primitive(e: GlError) {
    with_ctx(|c| c.engine.record_error(e))
}

/// Runs `f` with panics contained, for entry points that do not need a current context.
#[inline]
pub fn guard<R>(fallback: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(fallback)
}

/// Whether luz implements the entry point called `name` (it exists and is not one of the
/// registry's stubs, gl::unimplemented).
pub fn implemented(name: &str) -> bool {
    proc_address(name.as_bytes()) != 0 && gl::unimplemented::ABSENT.binary_search(&name).is_err()
}

/// The address of the exported entry point called `name`, or 0.
pub fn proc_address(name: &[u8]) -> usize {
    let Ok(name) = std::str::from_utf8(name) else { return 0 };
    match PROCS.binary_search_by(|p| p.0.cmp(name)) {
        Ok(i) => PROCS[i].1 as usize,
        Err(_) => 0,
    }
}
