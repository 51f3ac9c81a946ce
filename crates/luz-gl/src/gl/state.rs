//! State-setting entry points: enables, lighting, rasterization, fog and the per-fragment
//! state (OpenGL 1.5 sections 2.14, 3.3-3.5, 3.10, 4.1-4.2, 5.6). All are compiled into
//! display lists, except glEnableClientState and friends, which are client state.

use crate::convert::{read_vec, Component};
use luz::enable::{client_array_from_gl, Cap};
use luz::state::raster::{FrontFace, PolygonMode, ShadeModel};
use luz_core::{gl, CompareFunc, Face, GlError, Vec4};
use luz_fragment::{BlendEquation, BlendFactor, ClearMask, LogicOp, StencilOp};
use luz_vertex::{light_index_from_gl, ColorMaterialMode, LightModelParam, LightParam, MaterialParam};

fn client_unit() -> usize {
    crate::with_ctx(|c| c.engine.state.textures.client_active)
}

#[no_mangle]
pub extern "C" fn glEnable(cap: u32) {
    match Cap::from_gl(cap, client_unit()) {
        Some(Cap::ClientArray(k)) => crate::run(|c| c.set_client_state(k, true)),
        Some(k) => crate::cmd(move |c| c.set_enabled(k, true)),
        None => crate::error(GlError::InvalidEnum),
    }
}

#[no_mangle]
pub extern "C" fn glDisable(cap: u32) {
    match Cap::from_gl(cap, client_unit()) {
        Some(Cap::ClientArray(k)) => crate::run(|c| c.set_client_state(k, false)),
        Some(k) => crate::cmd(move |c| c.set_enabled(k, false)),
        None => crate::error(GlError::InvalidEnum),
    }
}

#[no_mangle]
pub extern "C" fn glIsEnabled(cap: u32) -> u8 {
    crate::with_ctx(|c| {
        if c.engine.in_begin_end() {
            c.engine.record_error(GlError::InvalidOperation);
            return 0;
        }
        match Cap::from_gl(cap, c.engine.state.textures.client_active) {
            Some(k) => c.engine.is_enabled(k) as u8,
            None => {
                c.engine.record_error(GlError::InvalidEnum);
                0
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glEnableClientState(array: u32) {
    match client_array_from_gl(array, client_unit()) {
        Some(k) => crate::run(|c| c.set_client_state(k, true)),
        None => crate::error(GlError::InvalidEnum),
    }
}

#[no_mangle]
pub extern "C" fn glDisableClientState(array: u32) {
    match client_array_from_gl(array, client_unit()) {
        Some(k) => crate::run(|c| c.set_client_state(k, false)),
        None => crate::error(GlError::InvalidEnum),
    }
}

// ---- lighting ----

fn light_call(light: u32, pname: u32, vals: &[f32], vector: bool) {
    let Some(i) = light_index_from_gl(light) else { return crate::error(GlError::InvalidEnum) };
    let Some(p) = LightParam::from_gl(pname) else { return crate::error(GlError::InvalidEnum) };
    if !vector && p.count() != 1 {
        return crate::error(GlError::InvalidEnum);
    }
    let v: Vec<f32> = vals[..p.count().min(vals.len())].to_vec();
    crate::cmd(move |c| c.light(i, p, &v));
}

#[no_mangle]
pub extern "C" fn glLightf(light: u32, pname: u32, param: f32) {
    light_call(light, pname, &[param], false);
}

#[no_mangle]
pub extern "C" fn glLighti(light: u32, pname: u32, param: i32) {
    light_call(light, pname, &[param as f32], false);
}

/// Reads the values of a vector glLight/glMaterial/glLightModel call; integer colours are
/// mapped from [-2^31, 2^31 - 1] to [-1, 1] (section 2.14.2), other integers are numbers.
unsafe fn read_params<T: Component>(p: *const T, n: usize, is_color: bool) -> Option<Vec<f32>> {
    // SAFETY: the caller passes a pointer to n values, the count its pname takes.
    let v = unsafe { read_vec(p, n) }?;
    Some(v.into_iter().map(|x| if is_color { x.norm() } else { x.num() }).collect())
}

#[no_mangle]
pub unsafe extern "C" fn glLightfv(light: u32, pname: u32, params: *const f32) {
    let Some(p) = LightParam::from_gl(pname) else { return crate::error(GlError::InvalidEnum) };
    // SAFETY: glLightfv reads as many floats as pname takes.
    match unsafe { read_params(params, p.count(), false) } {
        Some(v) => light_call(light, pname, &v, true),
        None => crate::error(GlError::InvalidValue),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLightiv(light: u32, pname: u32, params: *const i32) {
    let Some(p) = LightParam::from_gl(pname) else { return crate::error(GlError::InvalidEnum) };
    // SAFETY: as glLightfv.
    match unsafe { read_params(params, p.count(), p.is_color()) } {
        Some(v) => light_call(light, pname, &v, true),
        None => crate::error(GlError::InvalidValue),
    }
}

fn material_call(face: u32, pname: u32, vals: Vec<f32>, vector: bool) {
    let Some(f) = Face::from_gl(face) else { return crate::error_in_primitive(GlError::InvalidEnum) };
    let Some(p) = MaterialParam::from_gl(pname) else { return crate::error_in_primitive(GlError::InvalidEnum) };
    // The scalar forms take every pname, as in Mesa (piglit's gl-1.0-beginend-coverage calls
    // glMaterialf(GL_FRONT, GL_AMBIENT, 0) and expects no error): Mesa passes the one value
    // with the rest of its 4-float array unset; luz sets the rest to 0.
    let mut vals = vals;
    if !vector {
        vals.resize(p.count().max(1), 0.0);
    }
    crate::cmd(move |c| c.material(f, p, &vals));
}

#[no_mangle]
pub extern "C" fn glMaterialf(face: u32, pname: u32, param: f32) {
    material_call(face, pname, vec![param], false);
}

#[no_mangle]
pub extern "C" fn glMateriali(face: u32, pname: u32, param: i32) {
    material_call(face, pname, vec![param as f32], false);
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: u32, pname: u32, params: *const f32) {
    let Some(p) = MaterialParam::from_gl(pname) else { return crate::error_in_primitive(GlError::InvalidEnum) };
    // SAFETY: glMaterialfv reads as many floats as pname takes.
    match unsafe { read_params(params, p.count(), false) } {
        Some(v) => material_call(face, pname, v, true),
        None => crate::error_in_primitive(GlError::InvalidValue),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: u32, pname: u32, params: *const i32) {
    let Some(p) = MaterialParam::from_gl(pname) else { return crate::error_in_primitive(GlError::InvalidEnum) };
    // SAFETY: as glMaterialfv.
    match unsafe { read_params(params, p.count(), p.is_color()) } {
        Some(v) => material_call(face, pname, v, true),
        None => crate::error_in_primitive(GlError::InvalidValue),
    }
}

fn light_model_call(pname: u32, vals: Vec<f32>, vector: bool) {
    let Some(p) = LightModelParam::from_gl(pname) else { return crate::error(GlError::InvalidEnum) };
    // As glMaterialf: the scalar forms take GL_LIGHT_MODEL_AMBIENT too, without an error (as
    // Mesa, which leaves the other three components unset); luz sets them to 0.
    let mut vals = vals;
    if !vector {
        vals.resize(p.count().max(1), 0.0);
    }
    crate::cmd(move |c| c.light_model(p, &vals));
}

#[no_mangle]
pub extern "C" fn glLightModelf(pname: u32, param: f32) {
    light_model_call(pname, vec![param], false);
}

#[no_mangle]
pub extern "C" fn glLightModeli(pname: u32, param: i32) {
    light_model_call(pname, vec![param as f32], false);
}

#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: u32, params: *const f32) {
    let Some(p) = LightModelParam::from_gl(pname) else { return crate::error(GlError::InvalidEnum) };
    // SAFETY: as glLightfv.
    match unsafe { read_params(params, p.count(), false) } {
        Some(v) => light_model_call(pname, v, true),
        None => crate::error(GlError::InvalidValue),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: u32, params: *const i32) {
    let Some(p) = LightModelParam::from_gl(pname) else { return crate::error(GlError::InvalidEnum) };
    // SAFETY: as glLightfv.
    match unsafe { read_params(params, p.count(), p == LightModelParam::Ambient) } {
        Some(v) => light_model_call(pname, v, true),
        None => crate::error(GlError::InvalidValue),
    }
}

#[no_mangle]
pub extern "C" fn glColorMaterial(face: u32, mode: u32) {
    let (Some(f), Some(m)) = (Face::from_gl(face), ColorMaterialMode::from_gl(mode)) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.color_material(f, m));
}

#[no_mangle]
pub extern "C" fn glShadeModel(mode: u32) {
    let m = match mode {
        gl::FLAT => ShadeModel::Flat,
        gl::SMOOTH => ShadeModel::Smooth,
        _ => return crate::error(GlError::InvalidEnum),
    };
    crate::cmd(move |c| c.shade_model(m));
}

// ---- rasterization ----

#[no_mangle]
pub extern "C" fn glPointSize(size: f32) {
    crate::cmd(move |c| c.point_size(size));
}

#[no_mangle]
pub extern "C" fn glLineWidth(width: f32) {
    crate::cmd(move |c| c.line_width(width));
}

#[no_mangle]
pub extern "C" fn glLineStipple(factor: i32, pattern: u16) {
    crate::cmd(move |c| c.line_stipple(factor, pattern));
}

#[no_mangle]
pub extern "C" fn glCullFace(mode: u32) {
    let Some(f) = Face::from_gl(mode) else { return crate::error(GlError::InvalidEnum) };
    crate::cmd(move |c| c.cull_face(f));
}

#[no_mangle]
pub extern "C" fn glFrontFace(mode: u32) {
    let f = match mode {
        gl::CW => FrontFace::Cw,
        gl::CCW => FrontFace::Ccw,
        _ => return crate::error(GlError::InvalidEnum),
    };
    crate::cmd(move |c| c.front_face(f));
}

#[no_mangle]
pub extern "C" fn glPolygonMode(face: u32, mode: u32) {
    let (Some(f), Some(m)) = (Face::from_gl(face), PolygonMode::from_gl(mode)) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.polygon_mode(f, m));
}

#[no_mangle]
pub extern "C" fn glPolygonOffset(factor: f32, units: f32) {
    crate::cmd(move |c| c.polygon_offset(factor, units));
}

fn point_parameter(pname: u32, v: Vec<f32>) {
    crate::cmd(move |c| c.point_parameter(pname, &v));
}

fn point_parameter_count(pname: u32) -> Option<usize> {
    match pname {
        gl::POINT_SIZE_MIN | gl::POINT_SIZE_MAX | gl::POINT_FADE_THRESHOLD_SIZE => Some(1),
        gl::POINT_DISTANCE_ATTENUATION => Some(3),
        _ => None,
    }
}

#[no_mangle]
pub extern "C" fn glPointParameterf(pname: u32, param: f32) {
    match point_parameter_count(pname) {
        Some(1) => point_parameter(pname, vec![param]),
        _ => crate::error(GlError::InvalidEnum),
    }
}

#[no_mangle]
pub extern "C" fn glPointParameteri(pname: u32, param: i32) {
    glPointParameterf(pname, param as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameterfv(pname: u32, params: *const f32) {
    let Some(n) = point_parameter_count(pname) else { return crate::error(GlError::InvalidEnum) };
    // SAFETY: the pname says how many floats are read.
    match unsafe { read_vec(params, n) } {
        Some(v) => point_parameter(pname, v),
        None => crate::error(GlError::InvalidValue),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glPointParameteriv(pname: u32, params: *const i32) {
    let Some(n) = point_parameter_count(pname) else { return crate::error(GlError::InvalidEnum) };
    // SAFETY: as glPointParameterfv.
    match unsafe { read_vec(params, n) } {
        Some(v) => point_parameter(pname, v.into_iter().map(|x| x as f32).collect()),
        None => crate::error(GlError::InvalidValue),
    }
}
alias!(glPointParameterfARB = glPointParameterf(pname: u32, param: f32));
alias!(glPointParameterfvARB = glPointParameterfv(pname: u32, params: *const f32));
alias!(glPointParameterfEXT = glPointParameterf(pname: u32, param: f32));
alias!(glPointParameterfvEXT = glPointParameterfv(pname: u32, params: *const f32));

// ---- fog ----

fn fog_count(pname: u32) -> Option<usize> {
    match pname {
        gl::FOG_MODE | gl::FOG_DENSITY | gl::FOG_START | gl::FOG_END | gl::FOG_INDEX | gl::FOG_COORDINATE_SOURCE => Some(1),
        gl::FOG_COLOR => Some(4),
        _ => None,
    }
}

#[no_mangle]
pub extern "C" fn glFogf(pname: u32, param: f32) {
    match fog_count(pname) {
        Some(1) => crate::cmd(move |c| c.fog(pname, &[param])),
        _ => crate::error(GlError::InvalidEnum),
    }
}

#[no_mangle]
pub extern "C" fn glFogi(pname: u32, param: i32) {
    glFogf(pname, param as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glFogfv(pname: u32, params: *const f32) {
    let Some(n) = fog_count(pname) else { return crate::error(GlError::InvalidEnum) };
    // SAFETY: the pname says how many floats are read.
    let Some(v) = (unsafe { read_vec(params, n) }) else { return crate::error(GlError::InvalidValue) };
    crate::cmd(move |c| c.fog(pname, &v));
}

#[no_mangle]
pub unsafe extern "C" fn glFogiv(pname: u32, params: *const i32) {
    let Some(n) = fog_count(pname) else { return crate::error(GlError::InvalidEnum) };
    // SAFETY: as glFogfv.
    let Some(v) = (unsafe { read_vec(params, n) }) else { return crate::error(GlError::InvalidValue) };
    let v: Vec<f32> = v.into_iter().map(|x| if pname == gl::FOG_COLOR { x.norm() } else { x as f32 }).collect();
    crate::cmd(move |c| c.fog(pname, &v));
}

// ---- per-fragment operations ----

#[no_mangle]
pub extern "C" fn glScissor(x: i32, y: i32, w: i32, h: i32) {
    crate::cmd(move |c| c.scissor(x, y, w, h));
}

#[no_mangle]
pub extern "C" fn glAlphaFunc(func: u32, reference: f32) {
    let Some(f) = CompareFunc::from_gl(func) else { return crate::error(GlError::InvalidEnum) };
    crate::cmd(move |c| c.alpha_func(f, reference));
}

#[no_mangle]
pub extern "C" fn glStencilFunc(func: u32, reference: i32, mask: u32) {
    let Some(f) = CompareFunc::from_gl(func) else { return crate::error(GlError::InvalidEnum) };
    crate::cmd(move |c| c.stencil_func(f, reference, mask));
}

#[no_mangle]
pub extern "C" fn glStencilOp(sfail: u32, dpfail: u32, dppass: u32) {
    let (Some(a), Some(b), Some(d)) = (StencilOp::from_gl(sfail), StencilOp::from_gl(dpfail), StencilOp::from_gl(dppass)) else {
        return crate::error(GlError::InvalidEnum);
    };
    crate::cmd(move |c| c.stencil_op(a, b, d));
}

#[no_mangle]
pub extern "C" fn glStencilMask(mask: u32) {
    crate::cmd(move |c| c.stencil_mask(mask));
}

#[no_mangle]
pub extern "C" fn glDepthFunc(func: u32) {
    let Some(f) = CompareFunc::from_gl(func) else { return crate::error(GlError::InvalidEnum) };
    crate::cmd(move |c| c.depth_func(f));
}

#[no_mangle]
pub extern "C" fn glDepthMask(flag: u8) {
    crate::cmd(move |c| c.depth_mask(flag != 0));
}

#[no_mangle]
pub extern "C" fn glBlendFunc(src: u32, dst: u32) {
    glBlendFuncSeparate(src, dst, src, dst)
}

#[no_mangle]
pub extern "C" fn glBlendFuncSeparate(src_rgb: u32, dst_rgb: u32, src_a: u32, dst_a: u32) {
    let f = [src_rgb, dst_rgb, src_a, dst_a].map(BlendFactor::from_gl);
    let [Some(a), Some(b), Some(c2), Some(d)] = f else { return crate::error(GlError::InvalidEnum) };
    crate::cmd(move |c| c.blend_func(a, b, c2, d));
}
alias!(glBlendFuncSeparateEXT = glBlendFuncSeparate(src_rgb: u32, dst_rgb: u32, src_a: u32, dst_a: u32));

#[no_mangle]
pub extern "C" fn glBlendEquation(mode: u32) {
    let Some(e) = BlendEquation::from_gl(mode) else { return crate::error(GlError::InvalidEnum) };
    crate::cmd(move |c| c.blend_equation(e, e));
}
alias!(glBlendEquationEXT = glBlendEquation(mode: u32));

#[no_mangle]
pub extern "C" fn glBlendColor(r: f32, g: f32, b: f32, a: f32) {
    crate::cmd(move |c| c.blend_color(Vec4::new(r, g, b, a)));
}
alias!(glBlendColorEXT = glBlendColor(r: f32, g: f32, b: f32, a: f32));

#[no_mangle]
pub extern "C" fn glLogicOp(op: u32) {
    let Some(o) = LogicOp::from_gl(op) else { return crate::error(GlError::InvalidEnum) };
    crate::cmd(move |c| c.logic_op(o));
}

#[no_mangle]
pub extern "C" fn glColorMask(r: u8, g: u8, b: u8, a: u8) {
    crate::cmd(move |c| c.color_mask([r != 0, g != 0, b != 0, a != 0]));
}

#[no_mangle]
pub extern "C" fn glIndexMask(mask: u32) {
    crate::cmd(move |c| c.index_mask(mask));
}

#[no_mangle]
pub extern "C" fn glClearColor(r: f32, g: f32, b: f32, a: f32) {
    crate::cmd(move |c| c.clear_color(Vec4::new(r, g, b, a)));
}

#[no_mangle]
pub extern "C" fn glClearIndex(i: f32) {
    crate::cmd(move |c| c.clear_index(i));
}

#[no_mangle]
pub extern "C" fn glClearDepth(d: f64) {
    crate::cmd(move |c| c.clear_depth(d));
}

#[no_mangle]
pub extern "C" fn glClearStencil(s: i32) {
    crate::cmd(move |c| c.clear_stencil(s));
}

#[no_mangle]
pub extern "C" fn glClearAccum(r: f32, g: f32, b: f32, a: f32) {
    crate::cmd(move |c| c.clear_accum(Vec4::new(r, g, b, a)));
}

#[no_mangle]
pub extern "C" fn glClear(mask: u32) {
    let all = gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::ACCUM_BUFFER_BIT;
    if mask & !all != 0 {
        return crate::error(GlError::InvalidValue);
    }
    let m = ClearMask {
        color: mask & gl::COLOR_BUFFER_BIT != 0,
        depth: mask & gl::DEPTH_BUFFER_BIT != 0,
        stencil: mask & gl::STENCIL_BUFFER_BIT != 0,
        accum: mask & gl::ACCUM_BUFFER_BIT != 0,
    };
    crate::cmd(move |c| c.clear(m));
}

#[no_mangle]
pub extern "C" fn glAccum(op: u32, value: f32) {
    let Some(o) = luz_fragment::AccumOp::from_gl(op) else { return crate::error(GlError::InvalidEnum) };
    crate::cmd(move |c| c.accum(o, value));
}

#[no_mangle]
pub extern "C" fn glHint(target: u32, mode: u32) {
    if !matches!(mode, gl::FASTEST | gl::NICEST | gl::DONT_CARE) {
        return crate::error(GlError::InvalidEnum);
    }
    crate::cmd(move |c| c.hint(target, mode));
}

/// glPolygonStipple: the pattern is unpacked now, as a 32 x 32 COLOR_INDEX / BITMAP image under
/// the unpack state (section 3.5.2 via 3.6.4: row length, skips, alignment and LSB_FIRST all
/// apply), and a display list keeps the unpacked pattern. Exactly the bytes that image spans are
/// read, which may be fewer than 128 (a row length below 32). NULL is GL_INVALID_VALUE.
#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const u8) {
    crate::with_ctx(|c| {
        let n = match c.engine.bitmap_extent(32, 32) {
            Ok(n) => n,
            Err(e) => return c.engine.record_error(e),
        };
        if mask.is_null() {
            return c.engine.record_error(GlError::InvalidValue);
        }
        // SAFETY: `mask` is not null, and the program passes the whole pattern, which under the
        // unpack state spans exactly `n` bytes (a 32 x 32 bitmap, n > 0). Only read.
        let data = unsafe { std::slice::from_raw_parts(mask, n) };
        let bits = match c.engine.unpack_bitmap(32, 32, data) {
            Ok(b) => b,
            Err(e) => return c.engine.record_error(e),
        };
        // Row r in memory order; pixel x of a row is bit 31 - x, as glGetPolygonStipple reads.
        let mut rows = [0u32; 32];
        for (row, px) in rows.iter_mut().zip(bits.chunks_exact(32)) {
            *row = px.iter().enumerate().fold(0, |acc, (x, &on)| acc | (on as u32) << (31 - x));
        }
        c.engine.submit(move |c| c.polygon_stipple(rows));
    })
}
