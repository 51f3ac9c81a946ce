//! Vertex specification entry points (OpenGL 1.5 sections 2.6-2.7, 2.10): glBegin/glEnd and
//! every form of glVertex, glNormal, glColor, glSecondaryColor, glTexCoord, glMultiTexCoord,
//! glFogCoord, glEdgeFlag, glIndex and glRect. All are compiled into display lists.

use crate::convert::Component;
use luz::list::Command;
use luz::state::raster::PrimitiveMode;
use luz::Context;
use luz_core::{gl, GlError, Vec3, Vec4};

#[no_mangle]
pub extern "C" fn glBegin(mode: u32) {
    match PrimitiveMode::from_gl(mode) {
        Some(m) => crate::with_ctx(|c| c.engine.submit_command(Command::Begin(m))),
        // A display list keeps GL_INVALID_ENUM and records it each time it is called, even
        // between glBegin and glEnd, as Mesa's compiled glBegin does (piglit
        // gl-1.0-dlist-beginend). Not compiling, the error is recorded now.
        None if crate::with_ctx(|c| c.engine.is_compiling()) => {
            crate::cmd(|_| Err(GlError::InvalidEnum))
        }
        None => crate::error(GlError::InvalidEnum),
    }
}

#[no_mangle]
pub extern "C" fn glEnd() {
    crate::with_ctx(|c| c.engine.submit_command(Command::End));
}

macro_rules! vertex_forms {
    ($t:ty: $n2:ident $n3:ident $n4:ident $v2:ident $v3:ident $v4:ident) => {
        command!($n2, (x: $t, y: $t) => Command::Vertex(Vec4::new(x.num(), y.num(), 0.0, 1.0)));
        command!($n3, (x: $t, y: $t, z: $t) => Command::Vertex(Vec4::new(x.num(), y.num(), z.num(), 1.0)));
        command!($n4, (x: $t, y: $t, z: $t, w: $t) => Command::Vertex(Vec4::new(x.num(), y.num(), z.num(), w.num())));
        commandv!($v2, $t, 2 => |v: [$t; 2]| Command::Vertex(Vec4::new(v[0].num(), v[1].num(), 0.0, 1.0)));
        commandv!($v3, $t, 3 => |v: [$t; 3]| Command::Vertex(Vec4::new(v[0].num(), v[1].num(), v[2].num(), 1.0)));
        commandv!($v4, $t, 4 => |v: [$t; 4]| Command::Vertex(Vec4::new(v[0].num(), v[1].num(), v[2].num(), v[3].num())));
    };
}
vertex_forms!(i16: glVertex2s glVertex3s glVertex4s glVertex2sv glVertex3sv glVertex4sv);
vertex_forms!(i32: glVertex2i glVertex3i glVertex4i glVertex2iv glVertex3iv glVertex4iv);
vertex_forms!(f32: glVertex2f glVertex3f glVertex4f glVertex2fv glVertex3fv glVertex4fv);
vertex_forms!(f64: glVertex2d glVertex3d glVertex4d glVertex2dv glVertex3dv glVertex4dv);

macro_rules! normal_forms {
    ($t:ty: $n:ident $v:ident) => {
        command!($n, (x: $t, y: $t, z: $t) => Command::Normal(Vec3::new(x.norm(), y.norm(), z.norm())));
        commandv!($v, $t, 3 => |v: [$t; 3]| Command::Normal(Vec3::new(v[0].norm(), v[1].norm(), v[2].norm())));
    };
}
normal_forms!(i8: glNormal3b glNormal3bv);
normal_forms!(i16: glNormal3s glNormal3sv);
normal_forms!(i32: glNormal3i glNormal3iv);
normal_forms!(f32: glNormal3f glNormal3fv);
normal_forms!(f64: glNormal3d glNormal3dv);

macro_rules! color_forms {
    ($t:ty: $n3:ident $n4:ident $v3:ident $v4:ident) => {
        command!($n3, (r: $t, g: $t, b: $t) => Command::Color(Vec4::new(r.norm(), g.norm(), b.norm(), 1.0)));
        command!($n4, (r: $t, g: $t, b: $t, a: $t) => Command::Color(Vec4::new(r.norm(), g.norm(), b.norm(), a.norm())));
        commandv!($v3, $t, 3 => |v: [$t; 3]| Command::Color(Vec4::new(v[0].norm(), v[1].norm(), v[2].norm(), 1.0)));
        commandv!($v4, $t, 4 => |v: [$t; 4]| Command::Color(Vec4::new(v[0].norm(), v[1].norm(), v[2].norm(), v[3].norm())));
    };
}
color_forms!(i8: glColor3b glColor4b glColor3bv glColor4bv);
color_forms!(u8: glColor3ub glColor4ub glColor3ubv glColor4ubv);
color_forms!(i16: glColor3s glColor4s glColor3sv glColor4sv);
color_forms!(u16: glColor3us glColor4us glColor3usv glColor4usv);
color_forms!(i32: glColor3i glColor4i glColor3iv glColor4iv);
color_forms!(u32: glColor3ui glColor4ui glColor3uiv glColor4uiv);
color_forms!(f32: glColor3f glColor4f glColor3fv glColor4fv);
color_forms!(f64: glColor3d glColor4d glColor3dv glColor4dv);

macro_rules! secondary_forms {
    ($t:ty: $n:ident $v:ident) => {
        attr!($n, (r: $t, g: $t, b: $t) => move |c: &mut Context| c.secondary_color(Vec3::new(r.norm(), g.norm(), b.norm())));
        attrv!($v, $t, 3 => |v: [$t; 3]| move |c: &mut Context| c.secondary_color(Vec3::new(v[0].norm(), v[1].norm(), v[2].norm())));
    };
}
secondary_forms!(i8: glSecondaryColor3b glSecondaryColor3bv);
secondary_forms!(u8: glSecondaryColor3ub glSecondaryColor3ubv);
secondary_forms!(i16: glSecondaryColor3s glSecondaryColor3sv);
secondary_forms!(u16: glSecondaryColor3us glSecondaryColor3usv);
secondary_forms!(i32: glSecondaryColor3i glSecondaryColor3iv);
secondary_forms!(u32: glSecondaryColor3ui glSecondaryColor3uiv);
secondary_forms!(f32: glSecondaryColor3f glSecondaryColor3fv);
secondary_forms!(f64: glSecondaryColor3d glSecondaryColor3dv);

macro_rules! texcoord_forms {
    ($t:ty: $n1:ident $n2:ident $n3:ident $n4:ident $v1:ident $v2:ident $v3:ident $v4:ident) => {
        command!($n1, (s: $t) => Command::TexCoord(0, Vec4::new(s.num(), 0.0, 0.0, 1.0)));
        command!($n2, (s: $t, t: $t) => Command::TexCoord(0, Vec4::new(s.num(), t.num(), 0.0, 1.0)));
        command!($n3, (s: $t, t: $t, r: $t) => Command::TexCoord(0, Vec4::new(s.num(), t.num(), r.num(), 1.0)));
        command!($n4, (s: $t, t: $t, r: $t, q: $t) => Command::TexCoord(0, Vec4::new(s.num(), t.num(), r.num(), q.num())));
        commandv!($v1, $t, 1 => |v: [$t; 1]| Command::TexCoord(0, Vec4::new(v[0].num(), 0.0, 0.0, 1.0)));
        commandv!($v2, $t, 2 => |v: [$t; 2]| Command::TexCoord(0, Vec4::new(v[0].num(), v[1].num(), 0.0, 1.0)));
        commandv!($v3, $t, 3 => |v: [$t; 3]| Command::TexCoord(0, Vec4::new(v[0].num(), v[1].num(), v[2].num(), 1.0)));
        commandv!($v4, $t, 4 => |v: [$t; 4]| Command::TexCoord(0, Vec4::new(v[0].num(), v[1].num(), v[2].num(), v[3].num())));
    };
}
texcoord_forms!(i16: glTexCoord1s glTexCoord2s glTexCoord3s glTexCoord4s glTexCoord1sv glTexCoord2sv glTexCoord3sv glTexCoord4sv);
texcoord_forms!(i32: glTexCoord1i glTexCoord2i glTexCoord3i glTexCoord4i glTexCoord1iv glTexCoord2iv glTexCoord3iv glTexCoord4iv);
texcoord_forms!(f32: glTexCoord1f glTexCoord2f glTexCoord3f glTexCoord4f glTexCoord1fv glTexCoord2fv glTexCoord3fv glTexCoord4fv);
texcoord_forms!(f64: glTexCoord1d glTexCoord2d glTexCoord3d glTexCoord4d glTexCoord1dv glTexCoord2dv glTexCoord3dv glTexCoord4dv);

/// The unit a glMultiTexCoord target names; GL_INVALID_ENUM outside GL_TEXTURE0..+units.
fn unit_of(target: u32) -> Option<usize> {
    let u = target.checked_sub(gl::TEXTURE0)? as usize;
    (u < luz::limits::MAX_TEXTURE_UNITS).then_some(u)
}

macro_rules! multitex {
    ($name:ident, ($($a:ident),*), $t:ty, $mk:expr) => {
        #[no_mangle]
        pub extern "C" fn $name(target: u32, $($a: $t),*) {
            let Some(u) = unit_of(target) else { return crate::error_in_primitive(GlError::InvalidEnum) };
            let t: Vec4 = $mk($($a.num()),*);
            crate::with_ctx(|c| c.engine.submit_command(Command::TexCoord(u, t)));
        }
    };
}
macro_rules! multitexv {
    ($name:ident, $t:ty, $n:literal, $mk:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(target: u32, v: *const $t) {
            let Some(u) = unit_of(target) else { return crate::error_in_primitive(GlError::InvalidEnum) };
            let Some(v) = (unsafe { crate::convert::read_array::<$t, $n>(v) }) else { return crate::error_in_primitive(GlError::InvalidValue) };
            let t: Vec4 = $mk(v.map(|x| x.num()));
            crate::with_ctx(|c| c.engine.submit_command(Command::TexCoord(u, t)));
        }
    };
}
macro_rules! multitex_forms {
    ($t:ty: $n1:ident $n2:ident $n3:ident $n4:ident $v1:ident $v2:ident $v3:ident $v4:ident) => {
        multitex!($n1, (s), $t, |s| Vec4::new(s, 0.0, 0.0, 1.0));
        multitex!($n2, (s, t), $t, |s, t| Vec4::new(s, t, 0.0, 1.0));
        multitex!($n3, (s, t, r), $t, |s, t, r| Vec4::new(s, t, r, 1.0));
        multitex!($n4, (s, t, r, q), $t, |s, t, r, q| Vec4::new(s, t, r, q));
        multitexv!($v1, $t, 1, |v: [f32; 1]| Vec4::new(v[0], 0.0, 0.0, 1.0));
        multitexv!($v2, $t, 2, |v: [f32; 2]| Vec4::new(v[0], v[1], 0.0, 1.0));
        multitexv!($v3, $t, 3, |v: [f32; 3]| Vec4::new(v[0], v[1], v[2], 1.0));
        multitexv!($v4, $t, 4, |v: [f32; 4]| Vec4::new(v[0], v[1], v[2], v[3]));
    };
}
multitex_forms!(i16: glMultiTexCoord1s glMultiTexCoord2s glMultiTexCoord3s glMultiTexCoord4s glMultiTexCoord1sv glMultiTexCoord2sv glMultiTexCoord3sv glMultiTexCoord4sv);
multitex_forms!(i32: glMultiTexCoord1i glMultiTexCoord2i glMultiTexCoord3i glMultiTexCoord4i glMultiTexCoord1iv glMultiTexCoord2iv glMultiTexCoord3iv glMultiTexCoord4iv);
multitex_forms!(f32: glMultiTexCoord1f glMultiTexCoord2f glMultiTexCoord3f glMultiTexCoord4f glMultiTexCoord1fv glMultiTexCoord2fv glMultiTexCoord3fv glMultiTexCoord4fv);
multitex_forms!(f64: glMultiTexCoord1d glMultiTexCoord2d glMultiTexCoord3d glMultiTexCoord4d glMultiTexCoord1dv glMultiTexCoord2dv glMultiTexCoord3dv glMultiTexCoord4dv);

attr!(glFogCoordf, (f: f32) => move |c: &mut Context| c.fog_coord(f));
attr!(glFogCoordd, (f: f64) => move |c: &mut Context| c.fog_coord(f as f32));
attrv!(glFogCoordfv, f32, 1 => |v: [f32; 1]| move |c: &mut Context| c.fog_coord(v[0]));
attrv!(glFogCoorddv, f64, 1 => |v: [f64; 1]| move |c: &mut Context| c.fog_coord(v[0] as f32));
attr!(glEdgeFlag, (flag: u8) => move |c: &mut Context| c.edge_flag(flag != 0));
attrv!(glEdgeFlagv, u8, 1 => |v: [u8; 1]| move |c: &mut Context| c.edge_flag(v[0] != 0));

macro_rules! index_forms {
    ($t:ty: $n:ident $v:ident) => {
        attr!($n, (i: $t) => move |c: &mut Context| c.index(i.num()));
        attrv!($v, $t, 1 => |v: [$t; 1]| move |c: &mut Context| c.index(v[0].num()));
    };
}
index_forms!(u8: glIndexub glIndexubv);
index_forms!(i16: glIndexs glIndexsv);
index_forms!(i32: glIndexi glIndexiv);
index_forms!(f32: glIndexf glIndexfv);
index_forms!(f64: glIndexd glIndexdv);

macro_rules! rect_forms {
    ($t:ty: $n:ident $v:ident) => {
        attr!($n, (x1: $t, y1: $t, x2: $t, y2: $t) => move |c: &mut Context| c.rect(x1.num(), y1.num(), x2.num(), y2.num()));
        #[no_mangle]
        pub unsafe extern "C" fn $v(a: *const $t, b: *const $t) {
            let (Some(a), Some(b)) = (unsafe { crate::convert::read_array::<$t, 2>(a) }, unsafe { crate::convert::read_array::<$t, 2>(b) }) else {
                return crate::error(GlError::InvalidValue);
            };
            crate::cmd(move |c| c.rect(a[0].num(), a[1].num(), b[0].num(), b[1].num()));
        }
    };
}
rect_forms!(i16: glRects glRectsv);
rect_forms!(i32: glRecti glRectiv);
rect_forms!(f32: glRectf glRectfv);
rect_forms!(f64: glRectd glRectdv);

alias!(glFogCoordfEXT = glFogCoordf(f: f32));
alias!(glFogCoorddEXT = glFogCoordd(f: f64));
alias!(glMultiTexCoord1sARB = glMultiTexCoord1s(target: u32, s: i16));
alias!(glMultiTexCoord1svARB = glMultiTexCoord1sv(target: u32, v: *const i16));
alias!(glMultiTexCoord1iARB = glMultiTexCoord1i(target: u32, s: i32));
alias!(glMultiTexCoord1ivARB = glMultiTexCoord1iv(target: u32, v: *const i32));
alias!(glMultiTexCoord1fARB = glMultiTexCoord1f(target: u32, s: f32));
alias!(glMultiTexCoord1fvARB = glMultiTexCoord1fv(target: u32, v: *const f32));
alias!(glMultiTexCoord1dARB = glMultiTexCoord1d(target: u32, s: f64));
alias!(glMultiTexCoord1dvARB = glMultiTexCoord1dv(target: u32, v: *const f64));
alias!(glMultiTexCoord2sARB = glMultiTexCoord2s(target: u32, s: i16, t: i16));
alias!(glMultiTexCoord2svARB = glMultiTexCoord2sv(target: u32, v: *const i16));
alias!(glMultiTexCoord2iARB = glMultiTexCoord2i(target: u32, s: i32, t: i32));
alias!(glMultiTexCoord2ivARB = glMultiTexCoord2iv(target: u32, v: *const i32));
alias!(glMultiTexCoord2fARB = glMultiTexCoord2f(target: u32, s: f32, t: f32));
alias!(glMultiTexCoord2fvARB = glMultiTexCoord2fv(target: u32, v: *const f32));
alias!(glMultiTexCoord2dARB = glMultiTexCoord2d(target: u32, s: f64, t: f64));
alias!(glMultiTexCoord2dvARB = glMultiTexCoord2dv(target: u32, v: *const f64));
alias!(glMultiTexCoord3sARB = glMultiTexCoord3s(target: u32, s: i16, t: i16, r: i16));
alias!(glMultiTexCoord3svARB = glMultiTexCoord3sv(target: u32, v: *const i16));
alias!(glMultiTexCoord3iARB = glMultiTexCoord3i(target: u32, s: i32, t: i32, r: i32));
alias!(glMultiTexCoord3ivARB = glMultiTexCoord3iv(target: u32, v: *const i32));
alias!(glMultiTexCoord3fARB = glMultiTexCoord3f(target: u32, s: f32, t: f32, r: f32));
alias!(glMultiTexCoord3fvARB = glMultiTexCoord3fv(target: u32, v: *const f32));
alias!(glMultiTexCoord3dARB = glMultiTexCoord3d(target: u32, s: f64, t: f64, r: f64));
alias!(glMultiTexCoord3dvARB = glMultiTexCoord3dv(target: u32, v: *const f64));
alias!(glMultiTexCoord4sARB = glMultiTexCoord4s(target: u32, s: i16, t: i16, r: i16, q: i16));
alias!(glMultiTexCoord4svARB = glMultiTexCoord4sv(target: u32, v: *const i16));
alias!(glMultiTexCoord4iARB = glMultiTexCoord4i(target: u32, s: i32, t: i32, r: i32, q: i32));
alias!(glMultiTexCoord4ivARB = glMultiTexCoord4iv(target: u32, v: *const i32));
alias!(glMultiTexCoord4fARB = glMultiTexCoord4f(target: u32, s: f32, t: f32, r: f32, q: f32));
alias!(glMultiTexCoord4fvARB = glMultiTexCoord4fv(target: u32, v: *const f32));
alias!(glMultiTexCoord4dARB = glMultiTexCoord4d(target: u32, s: f64, t: f64, r: f64, q: f64));
alias!(glMultiTexCoord4dvARB = glMultiTexCoord4dv(target: u32, v: *const f64));
alias!(glSecondaryColor3bEXT = glSecondaryColor3b(r: i8, g: i8, b: i8));
alias!(glSecondaryColor3bvEXT = glSecondaryColor3bv(v: *const i8));
alias!(glSecondaryColor3sEXT = glSecondaryColor3s(r: i16, g: i16, b: i16));
alias!(glSecondaryColor3svEXT = glSecondaryColor3sv(v: *const i16));
alias!(glSecondaryColor3iEXT = glSecondaryColor3i(r: i32, g: i32, b: i32));
alias!(glSecondaryColor3ivEXT = glSecondaryColor3iv(v: *const i32));
alias!(glSecondaryColor3fEXT = glSecondaryColor3f(r: f32, g: f32, b: f32));
alias!(glSecondaryColor3fvEXT = glSecondaryColor3fv(v: *const f32));
alias!(glSecondaryColor3dEXT = glSecondaryColor3d(r: f64, g: f64, b: f64));
alias!(glSecondaryColor3dvEXT = glSecondaryColor3dv(v: *const f64));
alias!(glSecondaryColor3ubEXT = glSecondaryColor3ub(r: u8, g: u8, b: u8));
alias!(glSecondaryColor3ubvEXT = glSecondaryColor3ubv(v: *const u8));
alias!(glSecondaryColor3usEXT = glSecondaryColor3us(r: u16, g: u16, b: u16));
alias!(glSecondaryColor3usvEXT = glSecondaryColor3usv(v: *const u16));
alias!(glSecondaryColor3uiEXT = glSecondaryColor3ui(r: u32, g: u32, b: u32));
alias!(glSecondaryColor3uivEXT = glSecondaryColor3uiv(v: *const u32));
alias!(glFogCoordfvEXT = glFogCoordfv(v: *const f32));
alias!(glFogCoorddvEXT = glFogCoorddv(v: *const f64));
