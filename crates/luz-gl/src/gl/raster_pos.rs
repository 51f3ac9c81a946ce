//! The raster position entry points (OpenGL 1.5 section 2.13): glRasterPos{2,3,4}{s,i,f,d}[v],
//! glWindowPos{2,3}{s,i,f,d}[v] (GL 1.4), their GL_ARB_window_pos `…ARB` and GL_MESA_window_pos
//! `…MESA` names, and GL_MESA_window_pos's glWindowPos4{s,i,f,d}[v]MESA.
//!
//! In: C values. Integer and double arguments become floats as plain numbers (a cast, as
//! Mesa). Out: `Context::raster_pos` / `Context::window_pos`, compiled into display lists.
//! A NULL vector is GL_INVALID_VALUE (GL_INVALID_OPERATION between glBegin and glEnd, where the
//! command itself is not allowed); the engine refuses the commands between glBegin and glEnd.

use crate::convert::Component;
use luz::Context;
use luz_core::{GlError, Vec4};

/// `pos_v!(glFoo3fv, f32, 3 => |v: [f32; 3]| move |c| …)`: a vector form that reads N values (a
/// NULL pointer records GL_INVALID_VALUE) and compiles the scalar body.
macro_rules! pos_v {
    ($name:ident, $t:ty, $n:literal => $body:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(v: *const $t) {
            // SAFETY: a non-null `v` points to the N values the command reads (its C contract).
            let Some(vals) = (unsafe { crate::convert::read_array::<$t, $n>(v) }) else {
                crate::error(GlError::InvalidValue);
                return;
            };
            let f = $body(vals);
            crate::cmd(move |c| f(c));
        }
    };
}

macro_rules! raster_pos_forms {
    ($t:ty: $n2:ident $n3:ident $n4:ident $v2:ident $v3:ident $v4:ident) => {
        attr!($n2, (x: $t, y: $t) => move |c: &mut Context| c.raster_pos(Vec4::new(x.num(), y.num(), 0.0, 1.0)));
        attr!($n3, (x: $t, y: $t, z: $t) => move |c: &mut Context| c.raster_pos(Vec4::new(x.num(), y.num(), z.num(), 1.0)));
        attr!($n4, (x: $t, y: $t, z: $t, w: $t) => move |c: &mut Context| c.raster_pos(Vec4::new(x.num(), y.num(), z.num(), w.num())));
        pos_v!($v2, $t, 2 => |v: [$t; 2]| move |c: &mut Context| c.raster_pos(Vec4::new(v[0].num(), v[1].num(), 0.0, 1.0)));
        pos_v!($v3, $t, 3 => |v: [$t; 3]| move |c: &mut Context| c.raster_pos(Vec4::new(v[0].num(), v[1].num(), v[2].num(), 1.0)));
        pos_v!($v4, $t, 4 => |v: [$t; 4]| move |c: &mut Context| c.raster_pos(Vec4::new(v[0].num(), v[1].num(), v[2].num(), v[3].num())));
    };
}
raster_pos_forms!(i16: glRasterPos2s glRasterPos3s glRasterPos4s glRasterPos2sv glRasterPos3sv glRasterPos4sv);
raster_pos_forms!(i32: glRasterPos2i glRasterPos3i glRasterPos4i glRasterPos2iv glRasterPos3iv glRasterPos4iv);
raster_pos_forms!(f32: glRasterPos2f glRasterPos3f glRasterPos4f glRasterPos2fv glRasterPos3fv glRasterPos4fv);
raster_pos_forms!(f64: glRasterPos2d glRasterPos3d glRasterPos4d glRasterPos2dv glRasterPos3dv glRasterPos4dv);

macro_rules! window_pos_forms {
    ($t:ty: $n2:ident $n3:ident $v2:ident $v3:ident) => {
        attr!($n2, (x: $t, y: $t) => move |c: &mut Context| c.window_pos(x.num(), y.num(), 0.0));
        attr!($n3, (x: $t, y: $t, z: $t) => move |c: &mut Context| c.window_pos(x.num(), y.num(), z.num()));
        pos_v!($v2, $t, 2 => |v: [$t; 2]| move |c: &mut Context| c.window_pos(v[0].num(), v[1].num(), 0.0));
        pos_v!($v3, $t, 3 => |v: [$t; 3]| move |c: &mut Context| c.window_pos(v[0].num(), v[1].num(), v[2].num()));
    };
}
window_pos_forms!(i16: glWindowPos2s glWindowPos3s glWindowPos2sv glWindowPos3sv);
window_pos_forms!(i32: glWindowPos2i glWindowPos3i glWindowPos2iv glWindowPos3iv);
window_pos_forms!(f32: glWindowPos2f glWindowPos3f glWindowPos2fv glWindowPos3fv);
window_pos_forms!(f64: glWindowPos2d glWindowPos3d glWindowPos2dv glWindowPos3dv);

macro_rules! window_pos4_forms {
    ($t:ty: $n4:ident $v4:ident) => {
        attr!($n4, (x: $t, y: $t, z: $t, w: $t) => move |c: &mut Context| c.window_pos4(x.num(), y.num(), z.num(), w.num()));
        pos_v!($v4, $t, 4 => |v: [$t; 4]| move |c: &mut Context| c.window_pos4(v[0].num(), v[1].num(), v[2].num(), v[3].num()));
    };
}
window_pos4_forms!(i16: glWindowPos4sMESA glWindowPos4svMESA);
window_pos4_forms!(i32: glWindowPos4iMESA glWindowPos4ivMESA);
window_pos4_forms!(f32: glWindowPos4fMESA glWindowPos4fvMESA);
window_pos4_forms!(f64: glWindowPos4dMESA glWindowPos4dvMESA);

// GL_ARB_window_pos.
alias!(glWindowPos2sARB = glWindowPos2s(x: i16, y: i16));
alias!(glWindowPos2iARB = glWindowPos2i(x: i32, y: i32));
alias!(glWindowPos2fARB = glWindowPos2f(x: f32, y: f32));
alias!(glWindowPos2dARB = glWindowPos2d(x: f64, y: f64));
alias!(glWindowPos3sARB = glWindowPos3s(x: i16, y: i16, z: i16));
alias!(glWindowPos3iARB = glWindowPos3i(x: i32, y: i32, z: i32));
alias!(glWindowPos3fARB = glWindowPos3f(x: f32, y: f32, z: f32));
alias!(glWindowPos3dARB = glWindowPos3d(x: f64, y: f64, z: f64));
alias!(glWindowPos2svARB = glWindowPos2sv(v: *const i16));
alias!(glWindowPos2ivARB = glWindowPos2iv(v: *const i32));
alias!(glWindowPos2fvARB = glWindowPos2fv(v: *const f32));
alias!(glWindowPos2dvARB = glWindowPos2dv(v: *const f64));
alias!(glWindowPos3svARB = glWindowPos3sv(v: *const i16));
alias!(glWindowPos3ivARB = glWindowPos3iv(v: *const i32));
alias!(glWindowPos3fvARB = glWindowPos3fv(v: *const f32));
alias!(glWindowPos3dvARB = glWindowPos3dv(v: *const f64));

// GL_MESA_window_pos.
alias!(glWindowPos2sMESA = glWindowPos2s(x: i16, y: i16));
alias!(glWindowPos2iMESA = glWindowPos2i(x: i32, y: i32));
alias!(glWindowPos2fMESA = glWindowPos2f(x: f32, y: f32));
alias!(glWindowPos2dMESA = glWindowPos2d(x: f64, y: f64));
alias!(glWindowPos3sMESA = glWindowPos3s(x: i16, y: i16, z: i16));
alias!(glWindowPos3iMESA = glWindowPos3i(x: i32, y: i32, z: i32));
alias!(glWindowPos3fMESA = glWindowPos3f(x: f32, y: f32, z: f32));
alias!(glWindowPos3dMESA = glWindowPos3d(x: f64, y: f64, z: f64));
alias!(glWindowPos2svMESA = glWindowPos2sv(v: *const i16));
alias!(glWindowPos2ivMESA = glWindowPos2iv(v: *const i32));
alias!(glWindowPos2fvMESA = glWindowPos2fv(v: *const f32));
alias!(glWindowPos2dvMESA = glWindowPos2dv(v: *const f64));
alias!(glWindowPos3svMESA = glWindowPos3sv(v: *const i16));
alias!(glWindowPos3ivMESA = glWindowPos3iv(v: *const i32));
alias!(glWindowPos3fvMESA = glWindowPos3fv(v: *const f32));
alias!(glWindowPos3dvMESA = glWindowPos3dv(v: *const f64));
