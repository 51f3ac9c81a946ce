//! The OpenGL 1.5 commands luz implements with nothing to act on, and the ones it leaves out.
//!
//! # Left out
//!
//! The imaging subset (glColorTable, glConvolutionFilter, glHistogram, glMinmax and the rest of
//! section 3.6.2) is optional and GL_ARB_imaging is not advertised, so those commands are not
//! exported at all.
//!
//! # Present with nothing to act on
//!
//! - glSampleCoverage (section 4.1.3): stores its state (value clamped to [0, 1]); luz has no
//!   multisample buffer, so no fragment depends on it. Compiled into display lists.
//! - Compressed textures (section 3.8.3): luz supports no compressed internal format
//!   (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0), which GL 1.5 allows. glCompressedTexImage*
//!   records GL_INVALID_ENUM for every internal format (generic compressed formats are not
//!   accepted there either); glCompressedTexSubImage* records GL_INVALID_ENUM for a target that
//!   has no compressed formats in Mesa (1-D ones, and any non-target) and GL_INVALID_OPERATION
//!   otherwise, since no image is compressed; glGetCompressedTexImage records GL_INVALID_ENUM
//!   for a bad target, GL_INVALID_VALUE for a level out of range, else GL_INVALID_OPERATION.
//!   These match Mesa 22 for internal formats Mesa does not compress.

use luz_core::{gl, GlError};
use luz_texture::{MAX_3D_TEXTURE_SIZE, MAX_TEXTURE_SIZE};
use std::ffi::c_void;

// ---- multisample coverage (section 4.1.3) ----

#[no_mangle]
pub extern "C" fn glSampleCoverage(value: f32, invert: u8) {
    crate::cmd(move |c| c.sample_coverage(value, invert != 0));
}

// ---- compressed textures (section 3.8.3): no compressed formats ----

/// Runs on the current context: GL_INVALID_OPERATION between glBegin and glEnd, else `e`.
fn refuse(e: GlError) {
    crate::run(|c| {
        c.outside_begin_end()?;
        Err(e)
    })
}

fn is_cube_face(target: u32) -> bool {
    (gl::TEXTURE_CUBE_MAP_POSITIVE_X..=gl::TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target)
}

#[no_mangle]
#[allow(unused_variables)]
pub extern "C" fn glCompressedTexImage1D(
    target: u32,
    level: i32,
    internalformat: u32,
    width: i32,
    border: i32,
    image_size: i32,
    data: *const c_void,
) {
    refuse(GlError::InvalidEnum)
}

#[no_mangle]
#[allow(unused_variables)]
pub extern "C" fn glCompressedTexImage2D(
    target: u32,
    level: i32,
    internalformat: u32,
    width: i32,
    height: i32,
    border: i32,
    image_size: i32,
    data: *const c_void,
) {
    refuse(GlError::InvalidEnum)
}

#[no_mangle]
#[allow(unused_variables)]
pub extern "C" fn glCompressedTexImage3D(
    target: u32,
    level: i32,
    internalformat: u32,
    width: i32,
    height: i32,
    depth: i32,
    border: i32,
    image_size: i32,
    data: *const c_void,
) {
    refuse(GlError::InvalidEnum)
}

#[no_mangle]
#[allow(unused_variables)]
pub extern "C" fn glCompressedTexSubImage1D(
    target: u32,
    level: i32,
    xoffset: i32,
    width: i32,
    format: u32,
    image_size: i32,
    data: *const c_void,
) {
    refuse(GlError::InvalidEnum)
}

#[no_mangle]
#[allow(unused_variables)]
pub extern "C" fn glCompressedTexSubImage2D(
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    width: i32,
    height: i32,
    format: u32,
    image_size: i32,
    data: *const c_void,
) {
    if target == gl::TEXTURE_2D || is_cube_face(target) {
        refuse(GlError::InvalidOperation)
    } else {
        refuse(GlError::InvalidEnum)
    }
}

#[no_mangle]
#[allow(unused_variables)]
pub extern "C" fn glCompressedTexSubImage3D(
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    zoffset: i32,
    width: i32,
    height: i32,
    depth: i32,
    format: u32,
    image_size: i32,
    data: *const c_void,
) {
    if target == gl::TEXTURE_3D {
        refuse(GlError::InvalidOperation)
    } else {
        refuse(GlError::InvalidEnum)
    }
}

/// Number of mipmap levels of a side of `max` texels (a power of two): log2(max) + 1.
fn levels(max: usize) -> i32 {
    max.trailing_zeros() as i32 + 1
}

#[no_mangle]
#[allow(unused_variables)]
pub extern "C" fn glGetCompressedTexImage(target: u32, level: i32, img: *mut c_void) {
    let max_levels = match target {
        gl::TEXTURE_1D | gl::TEXTURE_2D => levels(MAX_TEXTURE_SIZE),
        gl::TEXTURE_3D => levels(MAX_3D_TEXTURE_SIZE),
        t if is_cube_face(t) => levels(luz_texture::MAX_CUBE_MAP_TEXTURE_SIZE),
        _ => return refuse(GlError::InvalidEnum),
    };
    if !(0..max_levels).contains(&level) {
        return refuse(GlError::InvalidValue);
    }
    refuse(GlError::InvalidOperation)
}
