//! Every command of the Khronos registry that luz does not implement (OpenGL 2.0 and later, GL ES,
//! and the extensions luz does not advertise), so that a program linked against any libGL.so.1
//! loads on luz: distributions link with BIND_NOW, and a binary that merely references
//! glCreateShader fails at load time without it, though at run time it reads GL_VERSION and takes
//! its GL 1.x path.
//!
//! In: a call to one of those names, with whatever arguments. Out: GL_INVALID_OPERATION recorded on
//! the current context (nothing else happens; no context, nothing at all), and 0 for a command that
//! returns a value. A GLX command records nothing (GLX has no GL error) and returns 0: False, None
//! or NULL.
//!
//! The entry points are made by build.rs from abi/commands.tsv (tools/gen-abi.py writes it from
//! the registry XML) less the names this crate implements. Each is declared without parameters:
//! in the x86-64 and AArch64 C calling conventions the caller owns its arguments, so only the
//! return register matters, and abi/commands.tsv says which one.
//! GL_VERSION and GL_EXTENSIONS never name these commands, so a program that checks never calls
//! them; glXGetProcAddress and OSMesaGetProcAddress return them like any other entry point, as
//! Mesa returns a no-op entry for every name its dispatch table knows.

use luz_core::GlError;

/// What an unimplemented GL command does: GL_INVALID_OPERATION, the error for a command the
/// current state (here: the context's version) does not allow.
#[inline(never)]
pub fn absent_gl(_name: &'static str) {
    crate::error(GlError::InvalidOperation);
}

include!(concat!(env!("OUT_DIR"), "/unimplemented.rs"));

#[cfg(test)]
mod tests {
    use crate::gl::misc::glGetError;
    use crate::osmesa::{OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaMakeCurrent};
    use luz_core::gl;
    use std::ptr::null_mut;

    fn address(name: &str) -> usize {
        crate::proc_address(name.as_bytes())
    }

    #[test]
    fn every_registry_name_has_an_entry_point() {
        let table = include_str!("../../abi/commands.tsv");
        let names: Vec<&str> =
            table.lines().filter(|l| !l.starts_with('#')).filter_map(|l| l.split('\t').nth(1)).collect();
        assert!(names.len() > 3000, "the registry table has {} names", names.len());
        for n in &names {
            assert_ne!(address(n), 0, "{n} has no entry point");
        }
        // Implemented commands are not stubs.
        assert_eq!(address("glBegin"), crate::gl::immediate::glBegin as *const () as usize);
        assert_eq!(address("glFooBar"), 0);
        assert!(crate::implemented("glBegin") && !crate::implemented("glCreateShader"));
    }

    #[test]
    fn an_unimplemented_command_records_invalid_operation_and_returns_zero() {
        let c = OSMesaCreateContextExt(gl::OSMESA_RGBA, 0, 0, 0, null_mut());
        let mut buf = [0u8; 4];
        assert_eq!(OSMesaMakeCurrent(c, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1), 1);
        assert_eq!(glGetError(), gl::NO_ERROR);
        // SAFETY: the stubs take any arguments and return in the register of their class.
        unsafe {
            let create_shader: extern "C" fn(u32) -> u32 = std::mem::transmute(address("glCreateShader"));
            assert_eq!(create_shader(0x8B31), 0);
            assert_eq!(glGetError(), gl::INVALID_OPERATION);
            assert_eq!(glGetError(), gl::NO_ERROR);
            let path_length: extern "C" fn(u32, i32, i32) -> f32 = std::mem::transmute(address("glGetPathLengthNV"));
            assert_eq!(path_length(1, 0, 4), 0.0);
            assert_eq!(glGetError(), gl::INVALID_OPERATION);
            let query_renderer: extern "C" fn(*mut u8, i32, i32, i32, *mut u32) -> i32 =
                std::mem::transmute(address("glXQueryRendererIntegerMESA"));
            assert_eq!(query_renderer(null_mut(), 0, 0, 0, null_mut()), 0);
            assert_eq!(glGetError(), gl::NO_ERROR, "GLX stubs record no GL error");
        }
        assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), 1);
        OSMesaDestroyContext(c);
    }
}
