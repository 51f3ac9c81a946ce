//! Entry points for whole-context operations: glFlush, glFinish, glGetError, glGetString,
//! display lists (section 5.4) and the attribute stacks (6.1.14).

use crate::convert::read_vec;
use luz::list::ListMode;
use luz_core::{gl, GlError};
use std::ffi::c_void;

#[no_mangle]
pub extern "C" fn glFlush() {
    crate::with_ctx(|c| {
        let r = c.engine.finish();
        c.engine.record(r);
        crate::present(c);
    })
}

#[no_mangle]
pub extern "C" fn glFinish() {
    glFlush()
}

#[no_mangle]
pub extern "C" fn glGetError() -> u32 {
    crate::with_ctx(|c| {
        // Section 2.6.3: GetError is not allowed between Begin and End; the error it records
        // there is reported by the next GetError outside (Mesa returns NO_ERROR meanwhile).
        if c.engine.in_begin_end() {
            c.engine.record_error(GlError::InvalidOperation);
            return gl::NO_ERROR;
        }
        c.engine.take_error().map(|e| e.code()).unwrap_or(gl::NO_ERROR)
    })
}

/// The version of luz, for GL_VERSION and GL_RENDERER.
pub const LUZ_VERSION: &str = env!("CARGO_PKG_VERSION");

static VENDOR: &[u8] = b"luz\0";
static RENDERER: &[u8] = concat!("luz ", env!("CARGO_PKG_VERSION"), " (software, fixed function)\0").as_bytes();
static VERSION: &[u8] = concat!("1.5 luz ", env!("CARGO_PKG_VERSION"), "\0").as_bytes();

/// The extensions whose every feature luz implements. The string ends with a space, as Mesa's
/// does: piglit prints its result line right after the last name it echoes.
pub static EXTENSIONS: &[u8] = b"GL_ARB_multitexture GL_ARB_transpose_matrix GL_ARB_texture_env_add \
GL_ARB_texture_env_combine GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 GL_ARB_texture_border_clamp \
GL_ARB_texture_mirrored_repeat GL_ARB_texture_non_power_of_two GL_ARB_texture_cube_map GL_ARB_vertex_buffer_object \
GL_ARB_point_parameters GL_EXT_bgra GL_EXT_blend_color GL_EXT_blend_minmax GL_EXT_blend_subtract \
GL_EXT_blend_func_separate GL_EXT_fog_coord GL_EXT_secondary_color GL_EXT_separate_specular_color \
GL_EXT_texture_env_add GL_EXT_texture_lod_bias GL_EXT_stencil_wrap GL_EXT_texture3D GL_EXT_rescale_normal \
GL_EXT_draw_range_elements GL_EXT_multi_draw_arrays GL_SGIS_generate_mipmap GL_SGIS_texture_lod \
GL_SGIS_texture_edge_clamp GL_EXT_texture_edge_clamp GL_EXT_vertex_array \
GL_EXT_texture_object GL_EXT_copy_texture GL_EXT_subtexture GL_EXT_packed_pixels \
GL_ARB_window_pos GL_MESA_window_pos GL_ARB_occlusion_query GL_ARB_depth_texture GL_ARB_shadow GL_EXT_shadow_funcs GL_ARB_multisample \
GL_ARB_texture_compression GL_KHR_debug \0";

#[no_mangle]
pub extern "C" fn glGetString(name: u32) -> *const u8 {
    let s: Option<&'static [u8]> = crate::with_ctx(|c| {
        if c.engine.in_begin_end() {
            c.engine.record_error(GlError::InvalidOperation);
            return None;
        }
        match name {
            gl::VENDOR => Some(VENDOR),
            gl::RENDERER => Some(RENDERER),
            gl::VERSION => Some(VERSION),
            gl::EXTENSIONS => Some(EXTENSIONS),
            _ => {
                c.engine.record_error(GlError::InvalidEnum);
                None
            }
        }
    });
    s.map(|s| s.as_ptr()).unwrap_or(std::ptr::null())
}

// ---- display lists ----

#[no_mangle]
pub extern "C" fn glNewList(list: u32, mode: u32) {
    let m = match mode {
        gl::COMPILE => ListMode::Compile,
        gl::COMPILE_AND_EXECUTE => ListMode::CompileAndExecute,
        _ => return crate::error(GlError::InvalidEnum),
    };
    crate::run(|c| c.new_list(list, m));
}

#[no_mangle]
pub extern "C" fn glEndList() {
    crate::run(|c| c.end_list());
}

#[no_mangle]
pub extern "C" fn glCallList(list: u32) {
    crate::cmd(move |c| c.call_list(list));
}

/// glCallLists: the names are offsets from GL_LIST_BASE, read as `ty` says (section 5.4).
#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: i32, ty: u32, lists: *const c_void) {
    if n < 0 {
        return crate::error_in_primitive(GlError::InvalidValue);
    }
    let size = match ty {
        gl::BYTE | gl::UNSIGNED_BYTE => 1,
        gl::SHORT | gl::UNSIGNED_SHORT | gl::GL_2_BYTES => 2,
        gl::GL_3_BYTES => 3,
        gl::INT | gl::UNSIGNED_INT | gl::FLOAT | gl::GL_4_BYTES => 4,
        _ => return crate::error_in_primitive(GlError::InvalidEnum),
    };
    if n == 0 {
        return;
    }
    let n = n as usize;
    if n > (1 << 28) {
        return crate::error_in_primitive(GlError::OutOfMemory);
    }
    // SAFETY: the program passes n names of the given type.
    let Some(bytes) = (unsafe { read_vec(lists.cast::<u8>(), n * size) }) else { return crate::error_in_primitive(GlError::InvalidValue) };
    let names: Vec<u32> = (0..n)
        .map(|i| {
            let b = &bytes[i * size..(i + 1) * size];
            match ty {
                gl::BYTE => b[0] as i8 as i32 as u32,
                gl::UNSIGNED_BYTE => b[0] as u32,
                gl::SHORT => i16::from_ne_bytes([b[0], b[1]]) as i32 as u32,
                gl::UNSIGNED_SHORT => u16::from_ne_bytes([b[0], b[1]]) as u32,
                gl::INT => i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
                gl::UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
                gl::FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i32 as u32,
                gl::GL_2_BYTES => (b[0] as u32) << 8 | b[1] as u32,
                gl::GL_3_BYTES => (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32,
                _ => (b[0] as u32) << 24 | (b[1] as u32) << 16 | (b[2] as u32) << 8 | b[3] as u32,
            }
        })
        .collect();
    crate::cmd(move |c| {
        let base = c.state.list_base;
        for &name in &names {
            c.call_list(base.wrapping_add(name))?;
        }
        Ok(())
    });
}

#[no_mangle]
pub extern "C" fn glGenLists(range: i32) -> u32 {
    crate::with_ctx(|c| match c.engine.gen_lists(range) {
        Ok(n) => n,
        Err(e) => {
            c.engine.record_error(e);
            0
        }
    })
}

#[no_mangle]
pub extern "C" fn glDeleteLists(list: u32, range: i32) {
    crate::run(|c| c.delete_lists(list, range));
}

#[no_mangle]
pub extern "C" fn glIsList(list: u32) -> u8 {
    crate::with_ctx(|c| {
        if c.engine.in_begin_end() {
            c.engine.record_error(GlError::InvalidOperation);
            return 0;
        }
        c.engine.is_list(list) as u8
    })
}

#[no_mangle]
pub extern "C" fn glListBase(base: u32) {
    crate::cmd(move |c| c.list_base(base));
}

// ---- attribute stacks ----

#[no_mangle]
pub extern "C" fn glPushAttrib(mask: u32) {
    crate::cmd(move |c| c.push_attrib(mask));
}

#[no_mangle]
pub extern "C" fn glPopAttrib() {
    crate::cmd(|c| c.pop_attrib());
}

#[no_mangle]
pub extern "C" fn glPushClientAttrib(mask: u32) {
    crate::run(|c| c.push_client_attrib(mask));
}

#[no_mangle]
pub extern "C" fn glPopClientAttrib() {
    crate::run(|c| c.pop_client_attrib());
}
