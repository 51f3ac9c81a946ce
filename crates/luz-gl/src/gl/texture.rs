//! Texture entry points (OpenGL 1.5 sections 2.7, 2.11.4, 3.8, 6.1.4): texture units, texture
//! objects, images, parameters, environments and coordinate generation, with their ARB and EXT
//! names.
//!
//! In: C calls. Out: engine calls with decoded targets, formats and parameter names (an unknown
//! enum is GL_INVALID_ENUM here; an unknown internal format travels as `None`, since its error
//! depends on the command and comes after others). Pixel pointers become slices of exactly the
//! length the engine's extent functions give, and only when the engine says it will read or write
//! them. Compiled into display lists: glActiveTexture, glBindTexture, glPrioritizeTextures,
//! glTexParameter, glTexEnv, glTexGen, and the image commands (which the engine compiles itself,
//! proxies excepted); executed at once: glClientActiveTexture, glGenTextures, glDeleteTextures,
//! glAreTexturesResident, glGetTexImage (section 5.4).

use crate::convert::{read_vec, Component};
use luz::textures::{ImageTarget, TexImageArgs, TexSubImageArgs};
use luz_core::{gl, GlError};
use luz_pixel::{PixelFormat, PixelType};
use luz_texture::{InternalFormat, TexEnvParam, TexParam, TextureTarget};
use luz_vertex::{TexCoordName, TexGenParam};
use std::ffi::c_void;

// ---- texture units ----

#[no_mangle]
pub extern "C" fn glActiveTexture(texture: u32) {
    let unit = texture.wrapping_sub(gl::TEXTURE0);
    crate::cmd(move |c| c.active_texture(unit));
}
alias!(glActiveTextureARB = glActiveTexture(texture: u32));

#[no_mangle]
pub extern "C" fn glClientActiveTexture(texture: u32) {
    let unit = texture.wrapping_sub(gl::TEXTURE0);
    crate::run(|c| c.client_active_texture(unit));
}
alias!(glClientActiveTextureARB = glClientActiveTexture(texture: u32));

// ---- texture objects ----

/// A count and its array for the object commands: a negative count is InvalidValue, a NULL
/// array with a positive count too.
///
/// # Safety
/// A non-null `p` points to `n` values.
unsafe fn read_names<T: Copy>(n: i32, p: *const T) -> Option<Vec<T>> {
    let n = usize::try_from(n).ok()?;
    if n == 0 {
        return Some(Vec::new());
    }
    // SAFETY: the caller's array holds n values, as the command's contract says.
    unsafe { read_vec(p, n) }
}

#[no_mangle]
pub unsafe extern "C" fn glGenTextures(n: i32, textures: *mut u32) {
    crate::with_ctx(|c| {
        if n > 0 && textures.is_null() {
            return c.engine.record_error(GlError::InvalidValue);
        }
        match c.engine.gen_textures(n) {
            Ok(names) => {
                // SAFETY: the caller's array holds n names; `names` has exactly n.
                unsafe { crate::convert::write_array(textures, &names) }
            }
            Err(e) => c.engine.record_error(e),
        }
    })
}
alias!(glGenTexturesEXT = glGenTextures(n: i32, textures: *mut u32));

#[no_mangle]
pub unsafe extern "C" fn glDeleteTextures(n: i32, textures: *const u32) {
    // SAFETY: glDeleteTextures reads n names.
    match unsafe { read_names(n, textures) } {
        Some(names) => crate::run(|c| c.delete_textures(&names)),
        None => crate::error(GlError::InvalidValue),
    }
}
alias!(glDeleteTexturesEXT = glDeleteTextures(n: i32, textures: *const u32));

#[no_mangle]
pub extern "C" fn glBindTexture(target: u32, texture: u32) {
    let Some(t) = TextureTarget::from_gl(target) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.bind_texture(t, texture));
}
alias!(glBindTextureEXT = glBindTexture(target: u32, texture: u32));

#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTextures(
    n: i32,
    textures: *const u32,
    priorities: *const f32,
) {
    // SAFETY: both arrays hold n values.
    let (names, prios) = unsafe { (read_names(n, textures), read_names(n, priorities)) };
    let (Some(names), Some(prios)) = (names, prios) else {
        return crate::error(GlError::InvalidValue);
    };
    crate::cmd(move |c| c.prioritize_textures(&names, &prios));
}
alias!(glPrioritizeTexturesEXT = glPrioritizeTextures(n: i32, textures: *const u32, priorities: *const f32));

#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResident(
    n: i32,
    textures: *const u32,
    residences: *mut u8,
) -> u8 {
    // SAFETY: glAreTexturesResident reads n names.
    let Some(names) = (unsafe { read_names(n, textures) }) else {
        crate::error(GlError::InvalidValue);
        return 0;
    };
    let _ = residences;
    crate::with_ctx(|c| match c.engine.are_textures_resident(&names) {
        Ok(all) => all as u8,
        Err(e) => {
            c.engine.record_error(e);
            0
        }
    })
}
alias!(glAreTexturesResidentEXT = glAreTexturesResident(n: i32, textures: *const u32, residences: *mut u8) -> u8);

// ---- images ----

/// The client bytes of an image command: `None` for NULL; an empty slice when the engine will read
/// nothing (the call fails before it would).
///
/// # Safety
/// A non-null `p` points to an image of the size the command's arguments describe, which is
/// `extent` bytes whenever `extent` is `Some`.
unsafe fn client_bytes<'a>(p: *const c_void, extent: Option<usize>) -> Option<&'a [u8]> {
    if p.is_null() {
        return None;
    }
    Some(match extent {
        // SAFETY: the engine computed `n` from the arguments and the unpack store, which is the
        // span of memory the GL command reads.
        Some(n) if n > 0 => unsafe { std::slice::from_raw_parts(p as *const u8, n) },
        _ => &[],
    })
}

#[allow(clippy::too_many_arguments)]
fn tex_image(
    dims: u8,
    target: u32,
    level: i32,
    ifmt: i32,
    size: [i32; 3],
    border: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    let Some(t) = ImageTarget::from_gl(target, dims) else {
        return crate::error(GlError::InvalidEnum);
    };
    let a = TexImageArgs {
        target: t,
        level,
        internal_format: u32::try_from(ifmt).ok().and_then(InternalFormat::from_gl),
        width: size[0],
        height: size[1],
        depth: size[2],
        border,
        format: PixelFormat::from_gl(format),
        ty: PixelType::from_gl(ty),
    };
    crate::with_ctx(|c| {
        let extent = c.engine.tex_image_extent(&a);
        // SAFETY: the pointer is the client's image for these arguments.
        let data = unsafe { client_bytes(pixels, extent) };
        let r = c.engine.tex_image(a, data);
        c.engine.record(r);
    })
}

#[no_mangle]
pub extern "C" fn glTexImage1D(
    target: u32,
    level: i32,
    internalformat: i32,
    width: i32,
    border: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    tex_image(
        1,
        target,
        level,
        internalformat,
        [width, 1, 1],
        border,
        format,
        ty,
        pixels,
    );
}

#[no_mangle]
pub extern "C" fn glTexImage2D(
    target: u32,
    level: i32,
    internalformat: i32,
    width: i32,
    height: i32,
    border: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    tex_image(
        2,
        target,
        level,
        internalformat,
        [width, height, 1],
        border,
        format,
        ty,
        pixels,
    );
}

#[no_mangle]
pub extern "C" fn glTexImage3D(
    target: u32,
    level: i32,
    internalformat: i32,
    width: i32,
    height: i32,
    depth: i32,
    border: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    tex_image(
        3,
        target,
        level,
        internalformat,
        [width, height, depth],
        border,
        format,
        ty,
        pixels,
    );
}
alias!(glTexImage3DEXT = glTexImage3D(target: u32, level: i32, internalformat: i32, width: i32, height: i32, depth: i32, border: i32, format: u32, ty: u32, pixels: *const c_void));

/// A target of a command that takes no proxies.
fn real_target(target: u32, dims: u8) -> Option<ImageTarget> {
    ImageTarget::from_gl(target, dims).filter(|t| !t.is_proxy())
}

fn tex_sub_image(
    dims: u8,
    target: u32,
    level: i32,
    offset: [i32; 3],
    size: [i32; 3],
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    let Some(t) = real_target(target, dims) else {
        return crate::error(GlError::InvalidEnum);
    };
    let a = TexSubImageArgs {
        target: t,
        level,
        offset,
        size,
        format: PixelFormat::from_gl(format),
        ty: PixelType::from_gl(ty),
    };
    crate::with_ctx(|c| {
        let extent = c.engine.tex_sub_image_extent(&a);
        // SAFETY: the pointer is the client's image for these arguments.
        let data = unsafe { client_bytes(pixels, extent) };
        let r = c.engine.tex_sub_image(a, data);
        c.engine.record(r);
    })
}

#[no_mangle]
pub extern "C" fn glTexSubImage1D(
    target: u32,
    level: i32,
    xoffset: i32,
    width: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    tex_sub_image(
        1,
        target,
        level,
        [xoffset, 0, 0],
        [width, 1, 1],
        format,
        ty,
        pixels,
    );
}
alias!(glTexSubImage1DEXT = glTexSubImage1D(target: u32, level: i32, xoffset: i32, width: i32, format: u32, ty: u32, pixels: *const c_void));

#[no_mangle]
pub extern "C" fn glTexSubImage2D(
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    width: i32,
    height: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    tex_sub_image(
        2,
        target,
        level,
        [xoffset, yoffset, 0],
        [width, height, 1],
        format,
        ty,
        pixels,
    );
}
alias!(glTexSubImage2DEXT = glTexSubImage2D(target: u32, level: i32, xoffset: i32, yoffset: i32, width: i32, height: i32, format: u32, ty: u32, pixels: *const c_void));

#[no_mangle]
pub extern "C" fn glTexSubImage3D(
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    zoffset: i32,
    width: i32,
    height: i32,
    depth: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    tex_sub_image(
        3,
        target,
        level,
        [xoffset, yoffset, zoffset],
        [width, height, depth],
        format,
        ty,
        pixels,
    );
}
alias!(glTexSubImage3DEXT = glTexSubImage3D(target: u32, level: i32, xoffset: i32, yoffset: i32, zoffset: i32, width: i32, height: i32, depth: i32, format: u32, ty: u32, pixels: *const c_void));

fn copy_tex_image(dims: u8, target: u32, level: i32, ifmt: u32, rect: [i32; 4], border: i32) {
    let Some(t) = real_target(target, dims) else {
        return crate::error(GlError::InvalidEnum);
    };
    let f = InternalFormat::from_gl(ifmt);
    crate::run(|c| c.copy_tex_image(t, level, f, rect, border));
}

#[no_mangle]
pub extern "C" fn glCopyTexImage1D(
    target: u32,
    level: i32,
    internalformat: u32,
    x: i32,
    y: i32,
    width: i32,
    border: i32,
) {
    copy_tex_image(1, target, level, internalformat, [x, y, width, 1], border);
}
alias!(glCopyTexImage1DEXT = glCopyTexImage1D(target: u32, level: i32, internalformat: u32, x: i32, y: i32, width: i32, border: i32));

#[no_mangle]
pub extern "C" fn glCopyTexImage2D(
    target: u32,
    level: i32,
    internalformat: u32,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
    border: i32,
) {
    copy_tex_image(
        2,
        target,
        level,
        internalformat,
        [x, y, width, height],
        border,
    );
}
alias!(glCopyTexImage2DEXT = glCopyTexImage2D(target: u32, level: i32, internalformat: u32, x: i32, y: i32, width: i32, height: i32, border: i32));

fn copy_tex_sub_image(dims: u8, target: u32, level: i32, offset: [i32; 3], rect: [i32; 4]) {
    let Some(t) = real_target(target, dims) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::run(|c| c.copy_tex_sub_image(t, level, offset, rect));
}

#[no_mangle]
pub extern "C" fn glCopyTexSubImage1D(
    target: u32,
    level: i32,
    xoffset: i32,
    x: i32,
    y: i32,
    width: i32,
) {
    copy_tex_sub_image(1, target, level, [xoffset, 0, 0], [x, y, width, 1]);
}
alias!(glCopyTexSubImage1DEXT = glCopyTexSubImage1D(target: u32, level: i32, xoffset: i32, x: i32, y: i32, width: i32));

#[no_mangle]
pub extern "C" fn glCopyTexSubImage2D(
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
) {
    copy_tex_sub_image(
        2,
        target,
        level,
        [xoffset, yoffset, 0],
        [x, y, width, height],
    );
}
alias!(glCopyTexSubImage2DEXT = glCopyTexSubImage2D(target: u32, level: i32, xoffset: i32, yoffset: i32, x: i32, y: i32, width: i32, height: i32));

#[no_mangle]
pub extern "C" fn glCopyTexSubImage3D(
    target: u32,
    level: i32,
    xoffset: i32,
    yoffset: i32,
    zoffset: i32,
    x: i32,
    y: i32,
    width: i32,
    height: i32,
) {
    copy_tex_sub_image(
        3,
        target,
        level,
        [xoffset, yoffset, zoffset],
        [x, y, width, height],
    );
}
alias!(glCopyTexSubImage3DEXT = glCopyTexSubImage3D(target: u32, level: i32, xoffset: i32, yoffset: i32, zoffset: i32, x: i32, y: i32, width: i32, height: i32));

#[no_mangle]
pub extern "C" fn glGetTexImage(
    target: u32,
    level: i32,
    format: u32,
    ty: u32,
    pixels: *mut c_void,
) {
    let Some(t) = ImageTarget::from_gl_any(target).filter(|t| !t.is_proxy()) else {
        return crate::error(GlError::InvalidEnum);
    };
    let (f, ty) = (PixelFormat::from_gl(format), PixelType::from_gl(ty));
    crate::with_ctx(|c| {
        let extent = c.engine.get_tex_image_extent(t, level, f, ty);
        let out: Option<&mut [u8]> = if pixels.is_null() {
            None
        } else {
            Some(match extent {
                // SAFETY: the client's buffer holds the packed image, whose span under the pack
                // store the engine computed as `n` bytes.
                Some(n) if n > 0 => unsafe { std::slice::from_raw_parts_mut(pixels as *mut u8, n) },
                _ => &mut [],
            })
        };
        let r = c.engine.get_tex_image(t, level, f, ty, out);
        c.engine.record(r);
    })
}

// ---- parameters ----

/// Runs glTexParameter with `vals` (at least the parameter's count of values); a scalar call of a
/// vector parameter is InvalidEnum.
fn tex_parameter(target: u32, pname: u32, vals: [f32; 4], vector: bool) {
    let Some(t) = TextureTarget::from_gl(target) else {
        return crate::compiled_error(GlError::InvalidEnum);
    };
    let Some(p) = TexParam::from_gl(pname) else {
        return crate::compiled_error(GlError::InvalidEnum);
    };
    // A scalar call of a vector parameter is InvalidEnum (section 3.8.4). While a list is
    // compiled, Mesa stores every glTexParameter as its vector form, so a scalar call of
    // TEXTURE_BORDER_COLOR compiles as (param, 0, 0, 0) with no error, then or when the list
    // runs; piglit gl-1.0-beginend-coverage relies on it, and luz does the same.
    let compiling = crate::with_ctx(|c| c.engine.is_compiling());
    if !vector && p.count() != 1 && !compiling {
        return crate::error(GlError::InvalidEnum);
    }
    crate::cmd(move |c| c.tex_parameter(t, p, &vals[..p.count()]));
}

/// Reads the values of a vector glTexParameter / glTexEnv / glTexGen call into four floats, with
/// integer colours mapped to [-1, 1] (table 2.9) and other integers taken as numbers.
///
/// # Safety
/// A non-null `p` points to `n` values.
unsafe fn read4<T: Component>(p: *const T, n: usize, is_color: bool) -> Option<[f32; 4]> {
    // SAFETY: the pname's count of values, as the command's contract says.
    let v = unsafe { read_vec(p, n) }?;
    let mut out = [0.0f32; 4];
    for (o, x) in out.iter_mut().zip(v) {
        *o = if is_color { x.norm() } else { x.num() };
    }
    Some(out)
}

#[no_mangle]
pub extern "C" fn glTexParameterf(target: u32, pname: u32, param: f32) {
    tex_parameter(target, pname, [param, 0.0, 0.0, 0.0], false);
}

#[no_mangle]
pub extern "C" fn glTexParameteri(target: u32, pname: u32, param: i32) {
    tex_parameter(target, pname, [param as f32, 0.0, 0.0, 0.0], false);
}

#[no_mangle]
pub unsafe extern "C" fn glTexParameterfv(target: u32, pname: u32, params: *const f32) {
    let Some(p) = TexParam::from_gl(pname) else {
        return crate::compiled_error(GlError::InvalidEnum);
    };
    // SAFETY: glTexParameterfv reads as many values as pname takes.
    match unsafe { read4(params, p.count(), false) } {
        Some(v) => tex_parameter(target, pname, v, true),
        None => crate::compiled_error(GlError::InvalidValue),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glTexParameteriv(target: u32, pname: u32, params: *const i32) {
    let Some(p) = TexParam::from_gl(pname) else {
        return crate::compiled_error(GlError::InvalidEnum);
    };
    // SAFETY: as glTexParameterfv.
    match unsafe { read4(params, p.count(), p == TexParam::BorderColor) } {
        Some(v) => tex_parameter(target, pname, v, true),
        None => crate::compiled_error(GlError::InvalidValue),
    }
}

// ---- texture environment ----

/// Runs glTexEnv. A scalar call of TEXTURE_ENV_COLOR sets (param, 0, 0, 0), as in Mesa.
fn tex_env(target: u32, pname: u32, vals: [f32; 4]) {
    let Some(p) = TexEnvParam::from_gl(target, pname) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.tex_env(p, &vals[..p.count()]));
}

#[no_mangle]
pub extern "C" fn glTexEnvf(target: u32, pname: u32, param: f32) {
    tex_env(target, pname, [param, 0.0, 0.0, 0.0]);
}

#[no_mangle]
pub extern "C" fn glTexEnvi(target: u32, pname: u32, param: i32) {
    tex_env(target, pname, [param as f32, 0.0, 0.0, 0.0]);
}

#[no_mangle]
pub unsafe extern "C" fn glTexEnvfv(target: u32, pname: u32, params: *const f32) {
    let Some(p) = TexEnvParam::from_gl(target, pname) else {
        return crate::error(GlError::InvalidEnum);
    };
    // SAFETY: glTexEnvfv reads as many values as pname takes.
    match unsafe { read4(params, p.count(), false) } {
        Some(v) => tex_env(target, pname, v),
        None => crate::error(GlError::InvalidValue),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glTexEnviv(target: u32, pname: u32, params: *const i32) {
    let Some(p) = TexEnvParam::from_gl(target, pname) else {
        return crate::error(GlError::InvalidEnum);
    };
    // SAFETY: as glTexEnvfv.
    match unsafe { read4(params, p.count(), p == TexEnvParam::Color) } {
        Some(v) => tex_env(target, pname, v),
        None => crate::error(GlError::InvalidValue),
    }
}

// ---- texture coordinate generation ----

/// Runs glTexGen. A scalar call of a plane sets (param, 0, 0, 0), as in Mesa.
fn tex_gen(coord: u32, pname: u32, vals: [f32; 4]) {
    let Some(k) = TexCoordName::from_gl(coord) else {
        return crate::error(GlError::InvalidEnum);
    };
    let Some(p) = TexGenParam::from_gl(pname) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.tex_gen(k, p, &vals[..p.count()]));
}

#[no_mangle]
pub extern "C" fn glTexGenf(coord: u32, pname: u32, param: f32) {
    tex_gen(coord, pname, [param, 0.0, 0.0, 0.0]);
}

#[no_mangle]
pub extern "C" fn glTexGeni(coord: u32, pname: u32, param: i32) {
    tex_gen(coord, pname, [param as f32, 0.0, 0.0, 0.0]);
}

#[no_mangle]
pub extern "C" fn glTexGend(coord: u32, pname: u32, param: f64) {
    tex_gen(coord, pname, [param as f32, 0.0, 0.0, 0.0]);
}

macro_rules! tex_gen_v {
    ($name:ident, $t:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(coord: u32, pname: u32, params: *const $t) {
            let Some(p) = TexGenParam::from_gl(pname) else {
                return crate::error(GlError::InvalidEnum);
            };
            // SAFETY: the vector glTexGen reads as many values as pname takes.
            match unsafe { read4(params, p.count(), false) } {
                Some(v) => tex_gen(coord, pname, v),
                None => crate::error(GlError::InvalidValue),
            }
        }
    };
}
tex_gen_v!(glTexGenfv, f32);
tex_gen_v!(glTexGeniv, i32);
tex_gen_v!(glTexGendv, f64);
