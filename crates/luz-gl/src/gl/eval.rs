//! Evaluator entry points (OpenGL 1.5 section 5.1): glMap1{f,d}, glMap2{f,d},
//! glMapGrid1{f,d}, glMapGrid2{f,d}, glEvalCoord{1,2}{f,d}[v], glEvalPoint1/2,
//! glEvalMesh1/2 and glGetMap{iv,fv,dv}.
//!
//! In: C values. Out: engine calls (luz::eval). Every command but glGetMap is compiled into
//! display lists; glMap copies the control points out of the caller's memory when it is called
//! (so a compiled glMap keeps the points it was given), converting doubles to float as Mesa
//! does. A bad target, mode or query is GL_INVALID_ENUM here; the checks of values (domain,
//! order, stride, NULL) are the engine's, so a compiled glMap reports them when it runs, as
//! Mesa's compiled glMap does. The points are copied only when those checks will pass: a
//! NULL pointer, an order outside 1..=GL_MAX_EVAL_ORDER or a stride below k reads nothing.

use crate::convert::write_array;
use luz::eval::{MapQuery, MeshMode};
use luz::get::GetValue;
use luz::state::eval::{MapKind, MapTarget, MAX_EVAL_ORDER};
use luz_core::GlError;

/// A value type of glMap's control points.
trait Coord: Copy {
    fn to_f32(self) -> f32;
}

impl Coord for f32 {
    fn to_f32(self) -> f32 {
        self
    }
}

impl Coord for f64 {
    fn to_f32(self) -> f32 {
        self as f32
    }
}

fn usable_order(order: i32) -> bool {
    (1..=MAX_EVAL_ORDER as i32).contains(&order)
}

/// Copies `uorder * vorder` control points of `k` values, point (i, j) at
/// `points + i * ustride + j * vstride`, packed u outermost; `None` when nothing may be read
/// (NULL, an order out of range, a stride below k).
///
/// # Safety
/// A non-null `points` must hold the points the GL command's arguments describe.
unsafe fn copy_points<T: Coord>(
    points: *const T,
    k: usize,
    (ustride, uorder): (i32, i32),
    (vstride, vorder): (i32, i32),
) -> Option<Vec<f32>> {
    if points.is_null() || !usable_order(uorder) || !usable_order(vorder) || ustride < k as i32 || vstride < k as i32 {
        return None;
    }
    let (us, vs) = (ustride as usize, vstride as usize);
    let mut out = Vec::with_capacity(uorder as usize * vorder as usize * k);
    for i in 0..uorder as usize {
        for j in 0..vorder as usize {
            for c in 0..k {
                // SAFETY: the caller's array holds point (i, j) at i * ustride + j * vstride
                // (the command's contract); at most 29 strides of i32 fit an isize offset.
                out.push(unsafe { points.add(i * us + j * vs + c).read_unaligned() }.to_f32());
            }
        }
    }
    Some(out)
}

/// The kind of a GL_MAP1_* target, or GL_INVALID_ENUM.
fn map1_kind(target: u32) -> Option<MapKind> {
    match MapTarget::from_gl(target) {
        Some(MapTarget::Map1(k)) => Some(k),
        _ => None,
    }
}

fn map2_kind(target: u32) -> Option<MapKind> {
    match MapTarget::from_gl(target) {
        Some(MapTarget::Map2(k)) => Some(k),
        _ => None,
    }
}

/// glMap1 for either point type.
///
/// # Safety
/// As [`copy_points`].
unsafe fn map1<T: Coord>(target: u32, u1: f32, u2: f32, stride: i32, order: i32, points: *const T) {
    let Some(kind) = map1_kind(target) else { return crate::error(GlError::InvalidEnum) };
    // SAFETY: forwarded from the caller.
    let pts = unsafe { copy_points(points, kind.components(), (stride, order), (kind.components() as i32, 1)) };
    crate::cmd(move |c| c.map1(kind, u1, u2, stride, order, pts.as_deref()));
}

/// glMap2 for either point type.
///
/// # Safety
/// As [`copy_points`].
#[allow(clippy::too_many_arguments)]
unsafe fn map2<T: Coord>(target: u32, u: (f32, f32, i32, i32), v: (f32, f32, i32, i32), points: *const T) {
    let Some(kind) = map2_kind(target) else { return crate::error(GlError::InvalidEnum) };
    // SAFETY: forwarded from the caller.
    let pts = unsafe { copy_points(points, kind.components(), (u.2, u.3), (v.2, v.3)) };
    crate::cmd(move |c| c.map2(kind, u, v, pts.as_deref()));
}

#[no_mangle]
pub unsafe extern "C" fn glMap1f(target: u32, u1: f32, u2: f32, stride: i32, order: i32, points: *const f32) {
    // SAFETY: the program passes the control points its arguments describe.
    unsafe { map1(target, u1, u2, stride, order, points) }
}

#[no_mangle]
pub unsafe extern "C" fn glMap1d(target: u32, u1: f64, u2: f64, stride: i32, order: i32, points: *const f64) {
    // SAFETY: as glMap1f.
    unsafe { map1(target, u1 as f32, u2 as f32, stride, order, points) }
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2f(
    target: u32,
    u1: f32,
    u2: f32,
    ustride: i32,
    uorder: i32,
    v1: f32,
    v2: f32,
    vstride: i32,
    vorder: i32,
    points: *const f32,
) {
    // SAFETY: the program passes the control points its arguments describe.
    unsafe { map2(target, (u1, u2, ustride, uorder), (v1, v2, vstride, vorder), points) }
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2d(
    target: u32,
    u1: f64,
    u2: f64,
    ustride: i32,
    uorder: i32,
    v1: f64,
    v2: f64,
    vstride: i32,
    vorder: i32,
    points: *const f64,
) {
    // SAFETY: as glMap2f.
    unsafe { map2(target, (u1 as f32, u2 as f32, ustride, uorder), (v1 as f32, v2 as f32, vstride, vorder), points) }
}

#[no_mangle]
pub extern "C" fn glMapGrid1f(un: i32, u1: f32, u2: f32) {
    crate::cmd(move |c| c.map_grid1(un, u1, u2));
}

#[no_mangle]
pub extern "C" fn glMapGrid1d(un: i32, u1: f64, u2: f64) {
    glMapGrid1f(un, u1 as f32, u2 as f32)
}

#[no_mangle]
pub extern "C" fn glMapGrid2f(un: i32, u1: f32, u2: f32, vn: i32, v1: f32, v2: f32) {
    crate::cmd(move |c| c.map_grid2(un, u1, u2, vn, v1, v2));
}

#[no_mangle]
pub extern "C" fn glMapGrid2d(un: i32, u1: f64, u2: f64, vn: i32, v1: f64, v2: f64) {
    glMapGrid2f(un, u1 as f32, u2 as f32, vn, v1 as f32, v2 as f32)
}

// ---- glEvalCoord, glEvalPoint: allowed between glBegin and glEnd ----

#[no_mangle]
pub extern "C" fn glEvalCoord1f(u: f32) {
    crate::cmd(move |c| c.eval_coord1(u));
}

#[no_mangle]
pub extern "C" fn glEvalCoord1d(u: f64) {
    glEvalCoord1f(u as f32)
}

#[no_mangle]
pub extern "C" fn glEvalCoord2f(u: f32, v: f32) {
    crate::cmd(move |c| c.eval_coord2(u, v));
}

#[no_mangle]
pub extern "C" fn glEvalCoord2d(u: f64, v: f64) {
    glEvalCoord2f(u as f32, v as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1fv(u: *const f32) {
    // SAFETY: the program passes one value.
    match unsafe { crate::convert::read_array::<f32, 1>(u) } {
        Some([u]) => glEvalCoord1f(u),
        None => crate::error_in_primitive(GlError::InvalidValue),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord1dv(u: *const f64) {
    // SAFETY: the program passes one value.
    match unsafe { crate::convert::read_array::<f64, 1>(u) } {
        Some([u]) => glEvalCoord1f(u as f32),
        None => crate::error_in_primitive(GlError::InvalidValue),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2fv(u: *const f32) {
    // SAFETY: the program passes two values.
    match unsafe { crate::convert::read_array::<f32, 2>(u) } {
        Some([u, v]) => glEvalCoord2f(u, v),
        None => crate::error_in_primitive(GlError::InvalidValue),
    }
}

#[no_mangle]
pub unsafe extern "C" fn glEvalCoord2dv(u: *const f64) {
    // SAFETY: the program passes two values.
    match unsafe { crate::convert::read_array::<f64, 2>(u) } {
        Some([u, v]) => glEvalCoord2f(u as f32, v as f32),
        None => crate::error_in_primitive(GlError::InvalidValue),
    }
}

#[no_mangle]
pub extern "C" fn glEvalPoint1(i: i32) {
    crate::cmd(move |c| c.eval_point1(i));
}

#[no_mangle]
pub extern "C" fn glEvalPoint2(i: i32, j: i32) {
    crate::cmd(move |c| c.eval_point2(i, j));
}

// ---- glEvalMesh ----

#[no_mangle]
pub extern "C" fn glEvalMesh1(mode: u32, i1: i32, i2: i32) {
    match MeshMode::from_gl(mode) {
        Some(m @ (MeshMode::Point | MeshMode::Line)) => crate::cmd(move |c| c.eval_mesh1(m, i1, i2)),
        _ => crate::error(GlError::InvalidEnum),
    }
}

#[no_mangle]
pub extern "C" fn glEvalMesh2(mode: u32, i1: i32, i2: i32, j1: i32, j2: i32) {
    match MeshMode::from_gl(mode) {
        Some(m) => crate::cmd(move |c| c.eval_mesh2(m, i1, i2, j1, j2)),
        None => crate::error(GlError::InvalidEnum),
    }
}

// ---- glGetMap (not compiled) ----

/// Runs glGetMap and writes its values converted by `conv`.
///
/// # Safety
/// A non-null `v` must have room for the values the query returns.
unsafe fn get_map<T: Copy>(target: u32, query: u32, v: *mut T, conv: impl FnOnce(&GetValue) -> Vec<T>) {
    crate::with_ctx(|c| {
        let r = c.engine.outside_begin_end().and_then(|_| {
            let t = MapTarget::from_gl(target).ok_or(GlError::InvalidEnum)?;
            let q = MapQuery::from_gl(query).ok_or(GlError::InvalidEnum)?;
            c.engine.get_map(t, q)
        });
        match r {
            Ok(_) if v.is_null() => c.engine.record_error(GlError::InvalidValue),
            // SAFETY: the caller's buffer holds the values of this query (its contract).
            Ok(val) => unsafe { write_array(v, &conv(&val)) },
            Err(e) => c.engine.record_error(e),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapiv(target: u32, query: u32, v: *mut i32) {
    // SAFETY: the program passes room for the values of `query`.
    unsafe { get_map(target, query, v, GetValue::to_ints) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapfv(target: u32, query: u32, v: *mut f32) {
    // SAFETY: as glGetMapiv.
    unsafe { get_map(target, query, v, GetValue::to_floats) }
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapdv(target: u32, query: u32, v: *mut f64) {
    // SAFETY: as glGetMapiv.
    unsafe { get_map(target, query, v, GetValue::to_doubles) }
}
