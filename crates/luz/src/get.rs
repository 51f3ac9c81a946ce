//! State queries (OpenGL 1.5 section 6.1 and the state tables 6.5-6.31): glGetBooleanv,
//! glGetIntegerv, glGetFloatv, glGetDoublev and the enumerated queries (glGetLight,
//! glGetMaterial, glGetClipPlane, glGetPolygonStipple, glGetPointerv, glGetTexGen, glGetTexEnv,
//! glGetTexParameter, glIsBuffer, glGetBufferParameteriv, glGetBufferPointerv).
//! glGetTexLevelParameter and glIsTexture are answered by the
//! texture commands (textures.rs), which own the proxy state.
//!
//! In: a GL parameter name (the simple queries are keyed by the raw name, which is what the
//! state tables list) or typed, decoded arguments. Out: a [`GetValue`], the stored value with
//! the type the state tables give it, which the four `to_*` methods convert as section 6.1.2
//! says. The C boundary writes those converted values and nothing else.
//!
//! Conversions (section 6.1.2), as [`GetValue`] applies them:
//! - to boolean: zero is FALSE, anything else TRUE;
//! - to integer: booleans are 0/1; floats round to the nearest integer (halves away from zero,
//!   as Mesa's IROUND), saturating; colour components, normals, the depth range and the depth
//!   clear value ([`GetValue::Normalized`]) map 1.0 to the largest integer. Mesa's mapping,
//!   trunc(2147483647 x), is used: it agrees with the spec's at 1.0 and 0 and is what programs
//!   see on Mesa; -1.0 becomes -2147483647 where the spec's letter asks for -2147483648;
//! - to float/double: integers and enums as their values, booleans 0/1.
//!
//! Invariants: no query changes state; every query is GL_INVALID_OPERATION between glBegin and
//! glEnd; a name luz has no state for is GL_INVALID_ENUM, so luz never answers with a value it
//! does not hold. The imaging subset (the colour matrix) is not exposed (no GL_ARB_imaging), so
//! its names are GL_INVALID_ENUM, as on Mesa. Selection and feedback have no
//! commands in luz yet (absent.rs): their queries report the state tables' initial values,
//! which is the state those commands would leave untouched.

use crate::buffer::{Buffer, BufferTarget};
use crate::context::Context;
use crate::enable::Cap;
use crate::limits;
use crate::shared::lock;
use crate::state::arrays::{ArrayKind, ClientArray};
use crate::state::raster::{FrontFace, ShadeModel};
use crate::state::textures::target_index;
use crate::state::transform::MatrixMode;
use crate::state::FogCoordSource;
use luz_core::{gl, Face, GlError, GlResult, Mat4, Vec4};
use luz_fragment::FogMode;
use luz_pixel::{Direction, PixelFormat, PixelStoreParam, PixelType};
use luz_texture::{TexEnvParam, TexParam, Texture, TextureTarget};
use luz_vertex::{LightParam, MaterialParam, TexCoordName, TexGenParam};
use std::sync::{PoisonError, RwLock};

/// A queried value with the type the state tables give it.
#[derive(Clone, Debug, PartialEq)]
pub enum GetValue {
    Bools(Vec<bool>),
    /// Counts, sizes, names and masks. Unsigned masks keep their value: glGetIntegerv
    /// saturates them at 2^31 - 1, glGetFloatv gives the unsigned value (as Mesa).
    Ints(Vec<i64>),
    /// Enumerated values, returned as their token values.
    Enums(Vec<u32>),
    Floats(Vec<f32>),
    Doubles(Vec<f64>),
    /// Colour components, normals, the depth range, the depth clear value: linearly mapped for
    /// glGetIntegerv.
    Normalized(Vec<f64>),
}

/// trunc(2147483647 x), saturating; NaN is 0 (the `as` conversion does both).
fn normalized_to_int(x: f64) -> i32 {
    (x * 2147483647.0) as i32
}

/// The nearest integer, halves away from zero, saturating; NaN is 0.
fn round_to_int(x: f64) -> i32 {
    x.round() as i32
}

fn saturate(v: i64) -> i32 {
    v.clamp(i32::MIN as i64, i32::MAX as i64) as i32
}

impl GetValue {
    fn floats(v: &[f32]) -> GetValue {
        GetValue::Floats(v.to_vec())
    }
    fn normalized(v: &[f32]) -> GetValue {
        GetValue::Normalized(v.iter().map(|&x| x as f64).collect())
    }
    pub(crate) fn int(v: i64) -> GetValue {
        GetValue::Ints(vec![v])
    }
    fn enum1(v: u32) -> GetValue {
        GetValue::Enums(vec![v])
    }
    fn bool1(v: bool) -> GetValue {
        GetValue::Bools(vec![v])
    }
    fn float1(v: f32) -> GetValue {
        GetValue::Floats(vec![v])
    }

    /// How many values the query returns.
    pub fn len(&self) -> usize {
        match self {
            GetValue::Bools(v) => v.len(),
            GetValue::Ints(v) => v.len(),
            GetValue::Enums(v) => v.len(),
            GetValue::Floats(v) => v.len(),
            GetValue::Doubles(v) | GetValue::Normalized(v) => v.len(),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// As glGetBooleanv returns it.
    pub fn to_bools(&self) -> Vec<bool> {
        match self {
            GetValue::Bools(v) => v.clone(),
            GetValue::Ints(v) => v.iter().map(|&x| x != 0).collect(),
            GetValue::Enums(v) => v.iter().map(|&x| x != 0).collect(),
            GetValue::Floats(v) => v.iter().map(|&x| x != 0.0).collect(),
            GetValue::Doubles(v) | GetValue::Normalized(v) => v.iter().map(|&x| x != 0.0).collect(),
        }
    }

    /// As glGetIntegerv returns it.
    pub fn to_ints(&self) -> Vec<i32> {
        match self {
            GetValue::Bools(v) => v.iter().map(|&x| x as i32).collect(),
            GetValue::Ints(v) => v.iter().map(|&x| saturate(x)).collect(),
            GetValue::Enums(v) => v.iter().map(|&x| x as i32).collect(),
            GetValue::Floats(v) => v.iter().map(|&x| round_to_int(x as f64)).collect(),
            GetValue::Doubles(v) => v.iter().map(|&x| round_to_int(x)).collect(),
            GetValue::Normalized(v) => v.iter().map(|&x| normalized_to_int(x)).collect(),
        }
    }

    /// As glGetDoublev returns it.
    pub fn to_doubles(&self) -> Vec<f64> {
        match self {
            GetValue::Bools(v) => v.iter().map(|&x| x as i32 as f64).collect(),
            GetValue::Ints(v) => v.iter().map(|&x| x as f64).collect(),
            GetValue::Enums(v) => v.iter().map(|&x| x as f64).collect(),
            GetValue::Floats(v) => v.iter().map(|&x| x as f64).collect(),
            GetValue::Doubles(v) | GetValue::Normalized(v) => v.clone(),
        }
    }

    /// As glGetFloatv returns it.
    pub fn to_floats(&self) -> Vec<f32> {
        match self {
            GetValue::Floats(v) => v.clone(),
            _ => self.to_doubles().into_iter().map(|x| x as f32).collect(),
        }
    }
}

/// The 16 values of `m` in column-major order, or its transpose (GL_TRANSPOSE_*).
fn matrix(m: &Mat4, transpose: bool) -> GetValue {
    let m = if transpose { m.transpose() } else { *m };
    GetValue::floats(&m.m)
}

fn vec4(v: Vec4) -> [f32; 4] {
    v.to_array()
}

fn read<T>(l: &RwLock<T>) -> std::sync::RwLockReadGuard<'_, T> {
    l.read().unwrap_or_else(PoisonError::into_inner)
}

/// The array a GL_*_ARRAY* name is about, and which of its properties.
#[derive(Clone, Copy)]
enum ArrayQuery {
    Size,
    Type,
    Stride,
    Buffer,
}

fn array_query(pname: u32, client_unit: usize) -> Option<(ArrayKind, ArrayQuery)> {
    use ArrayKind::*;
    use ArrayQuery::*;
    Some(match pname {
        gl::VERTEX_ARRAY_SIZE => (Vertex, Size),
        gl::VERTEX_ARRAY_TYPE => (Vertex, Type),
        gl::VERTEX_ARRAY_STRIDE => (Vertex, Stride),
        gl::VERTEX_ARRAY_BUFFER_BINDING => (Vertex, Buffer),
        gl::NORMAL_ARRAY_TYPE => (Normal, Type),
        gl::NORMAL_ARRAY_STRIDE => (Normal, Stride),
        gl::NORMAL_ARRAY_BUFFER_BINDING => (Normal, Buffer),
        gl::COLOR_ARRAY_SIZE => (Color, Size),
        gl::COLOR_ARRAY_TYPE => (Color, Type),
        gl::COLOR_ARRAY_STRIDE => (Color, Stride),
        gl::COLOR_ARRAY_BUFFER_BINDING => (Color, Buffer),
        gl::SECONDARY_COLOR_ARRAY_SIZE => (SecondaryColor, Size),
        gl::SECONDARY_COLOR_ARRAY_TYPE => (SecondaryColor, Type),
        gl::SECONDARY_COLOR_ARRAY_STRIDE => (SecondaryColor, Stride),
        gl::SECONDARY_COLOR_ARRAY_BUFFER_BINDING => (SecondaryColor, Buffer),
        gl::FOG_COORD_ARRAY_TYPE => (FogCoord, Type),
        gl::FOG_COORD_ARRAY_STRIDE => (FogCoord, Stride),
        gl::FOG_COORD_ARRAY_BUFFER_BINDING => (FogCoord, Buffer),
        gl::INDEX_ARRAY_TYPE => (Index, Type),
        gl::INDEX_ARRAY_STRIDE => (Index, Stride),
        gl::INDEX_ARRAY_BUFFER_BINDING => (Index, Buffer),
        gl::EDGE_FLAG_ARRAY_STRIDE => (EdgeFlag, Stride),
        gl::EDGE_FLAG_ARRAY_BUFFER_BINDING => (EdgeFlag, Buffer),
        gl::TEXTURE_COORD_ARRAY_SIZE => (TexCoord(client_unit), Size),
        gl::TEXTURE_COORD_ARRAY_TYPE => (TexCoord(client_unit), Type),
        gl::TEXTURE_COORD_ARRAY_STRIDE => (TexCoord(client_unit), Stride),
        gl::TEXTURE_COORD_ARRAY_BUFFER_BINDING => (TexCoord(client_unit), Buffer),
        _ => return None,
    })
}

fn array_value(a: &ClientArray, q: ArrayQuery) -> GetValue {
    match q {
        ArrayQuery::Size => GetValue::int(a.size as i64),
        ArrayQuery::Type => GetValue::enum1(a.ty.to_gl()),
        ArrayQuery::Stride => GetValue::int(a.stride as i64),
        ArrayQuery::Buffer => GetValue::int(a.buffer_name as i64),
    }
}

/// The texture target a GL_TEXTURE_BINDING_* name asks about.
fn binding_target(pname: u32) -> Option<TextureTarget> {
    Some(match pname {
        gl::TEXTURE_BINDING_1D => TextureTarget::Texture1D,
        gl::TEXTURE_BINDING_2D => TextureTarget::Texture2D,
        gl::TEXTURE_BINDING_3D => TextureTarget::Texture3D,
        gl::TEXTURE_BINDING_CUBE_MAP => TextureTarget::CubeMap,
        _ => return None,
    })
}

/// The implementation-dependent values (tables 6.28-6.30) and the constant state of the
/// features luz has no commands for yet; `None` for any other name.
fn constant(pname: u32) -> Option<GetValue> {
    use luz_texture::{MAX_3D_TEXTURE_SIZE, MAX_CUBE_MAP_TEXTURE_SIZE, MAX_TEXTURE_LOD_BIAS, MAX_TEXTURE_SIZE};
    let int = |v: i64| Some(GetValue::int(v));
    let range = |lo: f32, hi: f32| Some(GetValue::Floats(vec![lo, hi]));
    match pname {
        gl::MAX_LIGHTS => int(limits::MAX_LIGHTS as i64),
        gl::MAX_CLIP_PLANES => int(limits::MAX_CLIP_PLANES as i64),
        gl::MAX_MODELVIEW_STACK_DEPTH => int(limits::MAX_MODELVIEW_STACK_DEPTH as i64),
        gl::MAX_PROJECTION_STACK_DEPTH => int(limits::MAX_PROJECTION_STACK_DEPTH as i64),
        gl::MAX_TEXTURE_STACK_DEPTH => int(limits::MAX_TEXTURE_STACK_DEPTH as i64),
        gl::SUBPIXEL_BITS => int(limits::SUBPIXEL_BITS as i64),
        gl::MAX_3D_TEXTURE_SIZE => int(MAX_3D_TEXTURE_SIZE as i64),
        gl::MAX_TEXTURE_SIZE => int(MAX_TEXTURE_SIZE as i64),
        gl::MAX_CUBE_MAP_TEXTURE_SIZE => int(MAX_CUBE_MAP_TEXTURE_SIZE as i64),
        gl::MAX_TEXTURE_LOD_BIAS => Some(GetValue::float1(MAX_TEXTURE_LOD_BIAS)),
        gl::MAX_TEXTURE_UNITS => int(limits::MAX_TEXTURE_UNITS as i64),
        // Mesa's values for the features whose commands are still absent.
        gl::MAX_PIXEL_MAP_TABLE => int(256),
        gl::MAX_NAME_STACK_DEPTH => int(crate::select::MAX_NAME_STACK_DEPTH as i64),
        gl::MAX_EVAL_ORDER => int(30),
        gl::MAX_LIST_NESTING => int(limits::MAX_LIST_NESTING as i64),
        gl::MAX_VIEWPORT_DIMS => Some(GetValue::Ints(vec![limits::MAX_VIEWPORT_DIM as i64; 2])),
        gl::MAX_ATTRIB_STACK_DEPTH | gl::MAX_CLIENT_ATTRIB_STACK_DEPTH => int(limits::MAX_ATTRIB_STACK_DEPTH as i64),
        gl::MAX_ELEMENTS_INDICES | gl::MAX_ELEMENTS_VERTICES => int(limits::MAX_ELEMENTS as i64),
        gl::AUX_BUFFERS | gl::SAMPLE_BUFFERS | gl::SAMPLES | gl::INDEX_BITS => int(0),
        gl::NUM_COMPRESSED_TEXTURE_FORMATS => int(0),
        gl::COMPRESSED_TEXTURE_FORMATS => Some(GetValue::Enums(Vec::new())),
        gl::RGBA_MODE => Some(GetValue::bool1(true)),
        gl::INDEX_MODE | gl::STEREO => Some(GetValue::bool1(false)),
        // Points and lines are 1..255 pixels wide, aliased or smooth (Mesa's ranges).
        gl::ALIASED_POINT_SIZE_RANGE | gl::SMOOTH_POINT_SIZE_RANGE => range(1.0, limits::MAX_POINT_SIZE),
        gl::ALIASED_LINE_WIDTH_RANGE | gl::SMOOTH_LINE_WIDTH_RANGE => range(1.0, limits::MAX_LINE_WIDTH),
        gl::SMOOTH_POINT_SIZE_GRANULARITY | gl::SMOOTH_LINE_WIDTH_GRANULARITY => Some(GetValue::float1(0.1)),
        // GL_EXT_vertex_array's counts: luz ignores the count argument, like Mesa.
        gl::VERTEX_ARRAY_COUNT_EXT
        | gl::NORMAL_ARRAY_COUNT_EXT
        | gl::COLOR_ARRAY_COUNT_EXT
        | gl::INDEX_ARRAY_COUNT_EXT
        | gl::TEXTURE_COORD_ARRAY_COUNT_EXT
        | gl::EDGE_FLAG_ARRAY_COUNT_EXT => int(0),
        _ => None,
    }
}

fn fog_mode_to_gl(m: FogMode) -> u32 {
    match m {
        FogMode::Linear => gl::LINEAR,
        FogMode::Exp => gl::EXP,
        FogMode::Exp2 => gl::EXP2,
    }
}

fn matrix_mode_to_gl(m: MatrixMode) -> u32 {
    match m {
        MatrixMode::Modelview => gl::MODELVIEW,
        MatrixMode::Projection => gl::PROJECTION,
        MatrixMode::Texture => gl::TEXTURE,
        MatrixMode::Color => gl::COLOR,
    }
}

/// glGetBufferParameteriv's names (table 6.9).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferParam {
    Size,
    Usage,
    Access,
    Mapped,
}

impl BufferParam {
    pub fn from_gl(e: u32) -> Option<BufferParam> {
        Some(match e {
            gl::BUFFER_SIZE => BufferParam::Size,
            gl::BUFFER_USAGE => BufferParam::Usage,
            gl::BUFFER_ACCESS => BufferParam::Access,
            gl::BUFFER_MAPPED => BufferParam::Mapped,
            _ => return None,
        })
    }
}

/// Which pointer glGetPointerv asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointerQuery {
    Array(ArrayKind),
    /// GL_FEEDBACK_BUFFER_POINTER, GL_SELECTION_BUFFER_POINTER (crate::select).
    FeedbackBuffer,
    SelectionBuffer,
    /// GL_DEBUG_CALLBACK_FUNCTION, GL_DEBUG_CALLBACK_USER_PARAM (crate::debug).
    DebugCallbackFunction,
    DebugCallbackUserParam,
}

impl PointerQuery {
    /// Decodes a glGetPointerv name; GL_TEXTURE_COORD_ARRAY_POINTER is the array of
    /// `client_unit`.
    pub fn from_gl(e: u32, client_unit: usize) -> Option<PointerQuery> {
        use ArrayKind::*;
        Some(PointerQuery::Array(match e {
            gl::VERTEX_ARRAY_POINTER => Vertex,
            gl::NORMAL_ARRAY_POINTER => Normal,
            gl::COLOR_ARRAY_POINTER => Color,
            gl::SECONDARY_COLOR_ARRAY_POINTER => SecondaryColor,
            gl::FOG_COORD_ARRAY_POINTER => FogCoord,
            gl::INDEX_ARRAY_POINTER => Index,
            gl::EDGE_FLAG_ARRAY_POINTER => EdgeFlag,
            gl::TEXTURE_COORD_ARRAY_POINTER => TexCoord(client_unit),
            gl::FEEDBACK_BUFFER_POINTER => return Some(PointerQuery::FeedbackBuffer),
            gl::SELECTION_BUFFER_POINTER => return Some(PointerQuery::SelectionBuffer),
            gl::DEBUG_CALLBACK_FUNCTION => return Some(PointerQuery::DebugCallbackFunction),
            gl::DEBUG_CALLBACK_USER_PARAM => return Some(PointerQuery::DebugCallbackUserParam),
            _ => return None,
        }))
    }
}

impl Context {
    /// glGetBooleanv / glGetIntegerv / glGetFloatv / glGetDoublev of `pname` (section 6.1.2).
    pub fn get(&self, pname: u32) -> GlResult<GetValue> {
        self.outside_begin_end()?;
        self.get_value(pname).ok_or(GlError::InvalidEnum)
    }

    fn get_value(&self, pname: u32) -> Option<GetValue> {
        let s = &self.state;
        let unit = s.textures.active;
        let client_unit = s.textures.client_active;
        if let Some(cap) = Cap::from_gl(pname, client_unit) {
            return Some(GetValue::bool1(self.is_enabled(cap)));
        }
        if let Some((kind, q)) = array_query(pname, client_unit) {
            return Some(array_value(s.arrays.get(kind), q));
        }
        if let Some(t) = binding_target(pname) {
            return Some(GetValue::int(s.textures.units[unit].bound_name[target_index(t)] as i64));
        }
        if let Some(v) = self.framebuffer_value(pname) {
            return Some(v);
        }
        if let Some((dir, p)) = PixelStoreParam::from_gl(pname) {
            let store = s.pixel_store.get(dir);
            let v = store.get(p) as i64;
            return Some(match p {
                PixelStoreParam::SwapBytes | PixelStoreParam::LsbFirst => GetValue::bool1(v != 0),
                _ => GetValue::int(v),
            });
        }
        if let Some(v) = crate::pixel_transfer::pixel_state_value(s, pname) {
            return Some(v);
        }
        if let Some(v) = crate::eval::eval_state_value(s, pname) {
            return Some(v);
        }
        if let Some(v) = constant(pname) {
            return Some(v);
        }
        if let Some(v) = crate::debug::debug_value(&self.debug, pname) {
            return Some(v);
        }
        let t = &s.transform;
        let r = &s.raster;
        let l = &s.lighting;
        let o = &s.ops;
        let b = &o.blend;
        let st = &o.stencil;
        let v = match pname {
            // ---- current values (table 6.5) ----
            gl::CURRENT_COLOR => GetValue::normalized(&vec4(s.current.color)),
            gl::CURRENT_SECONDARY_COLOR => GetValue::normalized(&vec4(s.current.secondary_color)),
            gl::CURRENT_INDEX => GetValue::float1(s.current.index),
            gl::CURRENT_TEXTURE_COORDS => GetValue::floats(&vec4(s.current.tex_coords[unit])),
            gl::CURRENT_NORMAL => GetValue::normalized(&s.current.normal.to_array()),
            gl::CURRENT_FOG_COORD => GetValue::float1(s.current.fog_coord),
            gl::EDGE_FLAG => GetValue::bool1(s.current.edge_flag),
            gl::CURRENT_RASTER_POSITION => {
                let rp = &s.raster_pos;
                GetValue::floats(&[rp.window[0], rp.window[1], rp.window[2], rp.clip_w])
            }
            gl::CURRENT_RASTER_DISTANCE => GetValue::float1(s.raster_pos.distance),
            gl::CURRENT_RASTER_COLOR => GetValue::normalized(&s.raster_pos.color),
            gl::CURRENT_RASTER_SECONDARY_COLOR => GetValue::normalized(&s.raster_pos.secondary_color),
            gl::CURRENT_RASTER_INDEX => GetValue::float1(s.raster_pos.index),
            gl::CURRENT_RASTER_TEXTURE_COORDS => GetValue::floats(&s.raster_pos.tex_coords[unit]),
            gl::CURRENT_RASTER_POSITION_VALID => GetValue::bool1(s.raster_pos.valid),
            // ---- vertex arrays (tables 6.6, 6.8) ----
            gl::CLIENT_ACTIVE_TEXTURE => GetValue::enum1(gl::TEXTURE0 + client_unit as u32),
            gl::ARRAY_BUFFER_BINDING => GetValue::int(s.arrays.array_buffer_name as i64),
            gl::ELEMENT_ARRAY_BUFFER_BINDING => GetValue::int(s.arrays.element_buffer_name as i64),
            // ---- transformation (table 6.7) ----
            gl::MODELVIEW_MATRIX => matrix(t.modelview.top(), false),
            gl::TRANSPOSE_MODELVIEW_MATRIX => matrix(t.modelview.top(), true),
            gl::PROJECTION_MATRIX => matrix(t.projection.top(), false),
            gl::TRANSPOSE_PROJECTION_MATRIX => matrix(t.projection.top(), true),
            gl::TEXTURE_MATRIX => matrix(t.texture[unit].top(), false),
            gl::TRANSPOSE_TEXTURE_MATRIX => matrix(t.texture[unit].top(), true),
            gl::VIEWPORT => {
                let vp = t.viewport;
                GetValue::Ints(vec![vp.x as i64, vp.y as i64, vp.width as i64, vp.height as i64])
            }
            // Mesa keeps the depth range in single precision; so does this answer.
            gl::DEPTH_RANGE => GetValue::Normalized(vec![t.depth_near as f32 as f64, t.depth_far as f32 as f64]),
            gl::MODELVIEW_STACK_DEPTH => GetValue::int(t.modelview.depth() as i64),
            gl::PROJECTION_STACK_DEPTH => GetValue::int(t.projection.depth() as i64),
            gl::TEXTURE_STACK_DEPTH => GetValue::int(t.texture[unit].depth() as i64),
            gl::MATRIX_MODE => GetValue::enum1(matrix_mode_to_gl(t.mode)),
            // ---- colouring (tables 6.9, 6.10) ----
            gl::FOG_COLOR => GetValue::normalized(&vec4(s.fog.color)),
            gl::FOG_INDEX => GetValue::float1(s.fog.index),
            gl::FOG_DENSITY => GetValue::float1(s.fog.density),
            gl::FOG_START => GetValue::float1(s.fog.start),
            gl::FOG_END => GetValue::float1(s.fog.end),
            gl::FOG_MODE => GetValue::enum1(fog_mode_to_gl(s.fog.mode)),
            gl::FOG_COORD_SRC => GetValue::enum1(match s.fog.source {
                FogCoordSource::FogCoordinate => gl::FOG_COORD,
                FogCoordSource::FragmentDepth => gl::FRAGMENT_DEPTH,
            }),
            gl::SHADE_MODEL => GetValue::enum1(match r.shade_model {
                ShadeModel::Flat => gl::FLAT,
                ShadeModel::Smooth => gl::SMOOTH,
            }),
            // ---- lighting (tables 6.11, 6.12) ----
            gl::COLOR_MATERIAL_PARAMETER => GetValue::enum1(l.color_material_mode.to_gl()),
            gl::COLOR_MATERIAL_FACE => GetValue::enum1(l.color_material_face.to_gl()),
            gl::LIGHT_MODEL_AMBIENT => GetValue::normalized(&vec4(l.model.ambient)),
            gl::LIGHT_MODEL_LOCAL_VIEWER => GetValue::bool1(l.model.local_viewer),
            gl::LIGHT_MODEL_TWO_SIDE => GetValue::bool1(l.model.two_side),
            gl::LIGHT_MODEL_COLOR_CONTROL => GetValue::enum1(l.model.color_control.to_gl()),
            // ---- rasterization (tables 6.13-6.14) ----
            gl::POINT_SIZE => GetValue::float1(r.point_size),
            gl::POINT_SIZE_MIN => GetValue::float1(r.point_size_min),
            gl::POINT_SIZE_MAX => GetValue::float1(r.point_size_max),
            gl::POINT_FADE_THRESHOLD_SIZE => GetValue::float1(r.point_fade_threshold),
            gl::POINT_DISTANCE_ATTENUATION => GetValue::floats(&r.point_distance_attenuation),
            gl::LINE_WIDTH => GetValue::float1(r.line_width),
            gl::LINE_STIPPLE_PATTERN => GetValue::int(r.line_stipple_pattern as i64),
            gl::LINE_STIPPLE_REPEAT => GetValue::int(r.line_stipple_factor as i64),
            gl::CULL_FACE_MODE => GetValue::enum1(r.cull_face.to_gl()),
            gl::FRONT_FACE => GetValue::enum1(match r.front_face {
                FrontFace::Cw => gl::CW,
                FrontFace::Ccw => gl::CCW,
            }),
            gl::POLYGON_MODE => GetValue::Enums(vec![r.polygon_mode_front.to_gl(), r.polygon_mode_back.to_gl()]),
            gl::POLYGON_OFFSET_FACTOR => GetValue::float1(r.offset_factor),
            gl::POLYGON_OFFSET_UNITS => GetValue::float1(r.offset_units),
            // ---- multisample (table 6.15) ----
            gl::SAMPLE_COVERAGE_VALUE => GetValue::float1(s.sample_coverage_value),
            gl::SAMPLE_COVERAGE_INVERT => GetValue::bool1(s.sample_coverage_invert),
            // ---- texturing (tables 6.16-6.19) ----
            gl::ACTIVE_TEXTURE => GetValue::enum1(gl::TEXTURE0 + unit as u32),
            // ---- pixel operations (tables 6.20-6.21) ----
            gl::SCISSOR_BOX => GetValue::Ints(o.scissor.iter().map(|&x| x as i64).collect()),
            gl::ALPHA_TEST_FUNC => GetValue::enum1(o.alpha_func.to_gl()),
            gl::ALPHA_TEST_REF => GetValue::Normalized(vec![o.alpha_ref as f64]),
            gl::STENCIL_FUNC => GetValue::enum1(st.func.to_gl()),
            gl::STENCIL_VALUE_MASK => GetValue::int(st.value_mask as i64),
            // The reference clamps to [0, 2^s - 1] (section 4.1.5), as Mesa reports it.
            gl::STENCIL_REF => {
                let max = (1i64 << self.stencil_bits()) - 1;
                GetValue::int((st.reference as i64).clamp(0, max))
            }
            gl::STENCIL_FAIL => GetValue::enum1(st.sfail.to_gl()),
            gl::STENCIL_PASS_DEPTH_FAIL => GetValue::enum1(st.dpfail.to_gl()),
            gl::STENCIL_PASS_DEPTH_PASS => GetValue::enum1(st.dppass.to_gl()),
            gl::DEPTH_FUNC => GetValue::enum1(o.depth_func.to_gl()),
            gl::BLEND_SRC | gl::BLEND_SRC_RGB => GetValue::enum1(b.src_rgb.to_gl()),
            gl::BLEND_SRC_ALPHA => GetValue::enum1(b.src_alpha.to_gl()),
            gl::BLEND_DST | gl::BLEND_DST_RGB => GetValue::enum1(b.dst_rgb.to_gl()),
            gl::BLEND_DST_ALPHA => GetValue::enum1(b.dst_alpha.to_gl()),
            gl::BLEND_EQUATION => GetValue::enum1(b.equation_rgb.to_gl()),
            gl::BLEND_COLOR => GetValue::normalized(&vec4(b.color)),
            gl::LOGIC_OP_MODE => GetValue::enum1(o.logic_op.to_gl()),
            // ---- framebuffer control (table 6.22) ----
            gl::DRAW_BUFFER => GetValue::enum1(s.draw_buffer),
            gl::READ_BUFFER => GetValue::enum1(s.read_buffer),
            gl::INDEX_WRITEMASK => GetValue::int(o.index_mask as i32 as i64),
            gl::COLOR_WRITEMASK => GetValue::Bools(o.color_mask.to_vec()),
            gl::DEPTH_WRITEMASK => GetValue::bool1(o.depth_mask),
            gl::STENCIL_WRITEMASK => GetValue::int(st.write_mask as i64),
            gl::COLOR_CLEAR_VALUE => GetValue::normalized(&vec4(o.clear_color)),
            // A colour index is kept as an integer (Mesa truncates glClearIndex's value).
            gl::INDEX_CLEAR_VALUE => GetValue::int(o.clear_index.trunc() as i64),
            gl::DEPTH_CLEAR_VALUE => GetValue::Normalized(vec![o.clear_depth]),
            gl::STENCIL_CLEAR_VALUE => GetValue::int(o.clear_stencil as i64),
            gl::ACCUM_CLEAR_VALUE => GetValue::normalized(&vec4(o.clear_accum)),
            // ---- hints (table 6.27) ----
            gl::PERSPECTIVE_CORRECTION_HINT => GetValue::enum1(s.hints.perspective_correction),
            gl::POINT_SMOOTH_HINT => GetValue::enum1(s.hints.point_smooth),
            gl::LINE_SMOOTH_HINT => GetValue::enum1(s.hints.line_smooth),
            gl::POLYGON_SMOOTH_HINT => GetValue::enum1(s.hints.polygon_smooth),
            gl::FOG_HINT => GetValue::enum1(s.hints.fog),
            gl::GENERATE_MIPMAP_HINT => GetValue::enum1(s.hints.generate_mipmap),
            gl::TEXTURE_COMPRESSION_HINT => GetValue::enum1(s.hints.texture_compression),
            // ---- miscellaneous (table 6.31) ----
            gl::LIST_BASE => GetValue::int(s.list_base as i64),
            gl::LIST_INDEX => GetValue::int(self.list_in_progress().map_or(0, |(n, _)| n) as i64),
            gl::LIST_MODE => GetValue::enum1(match self.list_in_progress() {
                None => 0,
                Some((_, crate::list::ListMode::Compile)) => gl::COMPILE,
                Some((_, crate::list::ListMode::CompileAndExecute)) => gl::COMPILE_AND_EXECUTE,
            }),
            gl::ATTRIB_STACK_DEPTH => GetValue::int(self.attrib_stack_depth() as i64),
            gl::CLIENT_ATTRIB_STACK_DEPTH => GetValue::int(self.client_attrib_stack_depth() as i64),
            gl::RENDER_MODE => GetValue::enum1(self.render_mode),
            // ---- selection and feedback (table 6.31) ----
            gl::NAME_STACK_DEPTH => GetValue::int(self.name_stack_depth() as i64),
            gl::SELECTION_BUFFER_SIZE => GetValue::int(self.select.select_size as i64),
            gl::FEEDBACK_BUFFER_SIZE => GetValue::int(self.select.feedback_size as i64),
            gl::FEEDBACK_BUFFER_TYPE => GetValue::enum1(self.select.feedback_type.to_gl()),
            _ => return None,
        };
        Some(v)
    }

    /// The stencil buffer's bits (0 without one).
    fn stencil_bits(&self) -> u32 {
        match &self.fb {
            Some(fb) => fb.lock().bits().stencil,
            None => self.config.stencil_bits,
        }
    }

    /// The bit counts of the default framebuffer (table 6.30) and GL_DOUBLEBUFFER.
    fn framebuffer_value(&self, pname: u32) -> Option<GetValue> {
        let bits = match &self.fb {
            Some(fb) => fb.lock().bits(),
            None => {
                let c = self.config;
                let [red, green, blue, alpha] = c.color.channel_bits();
                luz_fragment::Bits {
                    red,
                    green,
                    blue,
                    alpha,
                    depth: c.depth_bits,
                    stencil: c.stencil_bits,
                    accum_red: c.accum_bits,
                    accum_green: c.accum_bits,
                    accum_blue: c.accum_bits,
                    accum_alpha: c.accum_bits,
                }
            }
        };
        let n = match pname {
            gl::RED_BITS => bits.red,
            gl::GREEN_BITS => bits.green,
            gl::BLUE_BITS => bits.blue,
            gl::ALPHA_BITS => bits.alpha,
            gl::DEPTH_BITS => bits.depth,
            gl::STENCIL_BITS => bits.stencil,
            gl::ACCUM_RED_BITS => bits.accum_red,
            gl::ACCUM_GREEN_BITS => bits.accum_green,
            gl::ACCUM_BLUE_BITS => bits.accum_blue,
            gl::ACCUM_ALPHA_BITS => bits.accum_alpha,
            gl::DOUBLEBUFFER => return Some(GetValue::bool1(self.config.double_buffered)),
            _ => return None,
        };
        Some(GetValue::int(n as i64))
    }

    /// glGetLight: colours are [`GetValue::Normalized`], positions and the rest plain floats.
    /// A light past GL_MAX_LIGHTS is GL_INVALID_ENUM.
    pub fn get_light(&self, light: usize, pname: LightParam) -> GlResult<GetValue> {
        self.outside_begin_end()?;
        let (v, n) = self.state.lighting.get_light(light, pname);
        if n == 0 {
            return Err(GlError::InvalidEnum);
        }
        Ok(if pname.is_color() { GetValue::normalized(&v[..n]) } else { GetValue::floats(&v[..n]) })
    }

    /// glGetMaterial: `face` must be GL_FRONT or GL_BACK and `pname` not
    /// GL_AMBIENT_AND_DIFFUSE, else GL_INVALID_ENUM.
    pub fn get_material(&self, face: Face, pname: MaterialParam) -> GlResult<GetValue> {
        self.outside_begin_end()?;
        let (v, n) = self.state.lighting.get_material(face, pname);
        if n == 0 {
            return Err(GlError::InvalidEnum);
        }
        Ok(if pname.is_color() { GetValue::normalized(&v[..n]) } else { GetValue::floats(&v[..n]) })
    }

    /// glGetClipPlane: the plane as stored, in eye coordinates (section 2.12).
    pub fn get_clip_plane(&self, plane: usize) -> GlResult<[f64; 4]> {
        self.outside_begin_end()?;
        let p = self.state.transform.clip_planes.get(plane).ok_or(GlError::InvalidEnum)?;
        Ok(p.to_array().map(|x| x as f64))
    }

    /// glGetPolygonStipple: the pattern packed as a 32 x 32 bitmap under the pack state
    /// (section 6.1.6), into `out`, which holds at least `luz_pixel::image_extent` bytes of
    /// (COLOR_INDEX, BITMAP, 32, 32) (section 4.3.2's packing; luz has no pixel transfer
    /// that would apply to it). Every byte a row touches is written whole: the bits of a row's
    /// partial first and last bytes outside the image are 0, as Mesa writes them (the spec says
    /// nothing of them); bytes between rows are left untouched.
    pub fn get_polygon_stipple(&self, out: &mut [u8]) -> GlResult {
        self.outside_begin_end()?;
        let store = self.state.pixel_store.get(Direction::Pack).for_2d();
        let (format, ty) = (PixelFormat::ColorIndex, PixelType::Bitmap);
        let layout = luz_pixel::ImageLayout::new(&store, format, ty, 32, 32, 1)?;
        if out.len() < layout.end {
            return Err(GlError::InvalidOperation);
        }
        // Row by row, each row's bytes cleared and then its bits set, so that when rows share
        // a byte (a stride shorter than a shifted row) the later row's clearing wins, as in Mesa.
        let row_bytes = (layout.bit_skip + 32).div_ceil(8);
        for (y, &pattern) in self.state.raster.polygon_stipple.iter().enumerate() {
            let start = layout.row_start(y, 0);
            out[start..start + row_bytes].fill(0);
            for x in (0..32).filter(|x| pattern & (1 << (31 - x)) != 0) {
                let bit = layout.bit_skip + x;
                let shift = if store.lsb_first { bit % 8 } else { 7 - bit % 8 };
                out[start + bit / 8] |= 1 << shift;
            }
        }
        Ok(())
    }

    /// glGetPointerv: the address (or buffer offset) an array pointer call, glFeedbackBuffer or
    /// glSelectBuffer gave.
    pub fn get_pointer(&self, q: PointerQuery) -> GlResult<usize> {
        self.outside_begin_end()?;
        Ok(match q {
            PointerQuery::Array(k) => self.state.arrays.get(k).pointer,
            PointerQuery::FeedbackBuffer => self.select.feedback_address,
            PointerQuery::SelectionBuffer => self.select.select_address,
            PointerQuery::DebugCallbackFunction => self.debug.callback.map_or(0, |c| c.function),
            PointerQuery::DebugCallbackUserParam => self.debug.callback.map_or(0, |c| c.user_param),
        })
    }

    /// glGetTexGen of the active texture unit: the mode as its enum, the planes as stored
    /// (the eye plane in eye coordinates).
    pub fn get_tex_gen(&self, coord: TexCoordName, pname: TexGenParam) -> GlResult<GetValue> {
        self.outside_begin_end()?;
        let (v, n) = self.state.texgen[self.state.textures.active].get_tex_gen(coord, pname);
        Ok(match pname {
            TexGenParam::Mode => GetValue::enum1(v[0] as u32),
            _ => GetValue::floats(&v[..n]),
        })
    }

    /// glGetTexEnv of the active texture unit.
    pub fn get_tex_env(&self, pname: TexEnvParam) -> GlResult<GetValue> {
        self.outside_begin_end()?;
        let (v, n) = self.state.textures.units[self.state.textures.active].env.get(pname);
        if n == 0 {
            return Err(GlError::InvalidEnum);
        }
        Ok(match pname {
            TexEnvParam::Color => GetValue::normalized(&v[..n]),
            TexEnvParam::RgbScale | TexEnvParam::AlphaScale | TexEnvParam::LodBias => GetValue::floats(&v[..n]),
            _ => GetValue::enum1(v[0] as u32),
        })
    }

    /// The texture object bound to `target` on the active unit.
    fn queried_texture(&self, target: TextureTarget) -> &RwLock<Texture> {
        let u = &self.state.textures.units[self.state.textures.active];
        &u.bound[target_index(target)]
    }

    /// glGetTexParameter on the object bound to `target` of the active unit.
    pub fn get_tex_parameter(&self, target: TextureTarget, pname: TexParam) -> GlResult<GetValue> {
        self.outside_begin_end()?;
        let (v, n) = read(self.queried_texture(target)).get_parameter(pname);
        Ok(match pname {
            TexParam::BorderColor => GetValue::normalized(&v[..n]),
            TexParam::MinLod | TexParam::MaxLod | TexParam::LodBias | TexParam::Priority => GetValue::floats(&v[..n]),
            TexParam::BaseLevel | TexParam::MaxLevel => GetValue::int(v[0] as i64),
            TexParam::GenerateMipmap | TexParam::Resident => GetValue::bool1(v[0] != 0.0),
            _ => GetValue::enum1(v[0] as u32),
        })
    }

    /// The buffer object bound to `target`, GL_INVALID_OPERATION when none is.
    fn queried_buffer(&self, target: BufferTarget) -> GlResult<&RwLock<Buffer>> {
        let a = &self.state.arrays;
        let b = match target {
            BufferTarget::Array => &a.array_buffer,
            BufferTarget::ElementArray => &a.element_buffer,
        };
        b.as_deref().ok_or(GlError::InvalidOperation)
    }

    /// glGetBufferParameteriv on the buffer bound to `target` (table 6.9).
    pub fn get_buffer_parameter(&self, target: BufferTarget, pname: BufferParam) -> GlResult<GetValue> {
        self.outside_begin_end()?;
        let b = read(self.queried_buffer(target)?);
        Ok(match pname {
            BufferParam::Size => GetValue::int(b.data.len() as i64),
            BufferParam::Usage => GetValue::enum1(b.usage.to_gl()),
            BufferParam::Access => GetValue::enum1(b.access.to_gl()),
            BufferParam::Mapped => GetValue::bool1(b.mapped),
        })
    }

    /// glGetBufferPointerv(GL_BUFFER_MAP_POINTER): the address glMapBuffer returned, 0 when the
    /// buffer is not mapped.
    pub fn get_buffer_map_pointer(&self, target: BufferTarget) -> GlResult<usize> {
        self.outside_begin_end()?;
        let b = read(self.queried_buffer(target)?);
        Ok(if b.mapped { b.data.as_ptr() as usize } else { 0 })
    }

    /// glIsBuffer: whether `name` names a buffer object (one glBindBuffer created).
    pub fn is_buffer(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(lock(&self.shared().buffers).is_object(name))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::ContextConfig;
    use luz_fragment::ColorFormat;

    fn ctx() -> Context {
        let cfg = ContextConfig { color: ColorFormat::Rgba8, depth_bits: 24, stencil_bits: 8, accum_bits: 16, double_buffered: false };
        let mut c = Context::new(cfg, None);
        c.bind_drawable(64, 48).unwrap();
        c
    }

    fn ints(c: &Context, pname: u32) -> Vec<i32> {
        c.get(pname).unwrap().to_ints()
    }
    fn floats(c: &Context, pname: u32) -> Vec<f32> {
        c.get(pname).unwrap().to_floats()
    }

    #[test]
    fn defaults_of_a_new_context_follow_the_state_tables() {
        let c = ctx();
        let max = i32::MAX;
        let identity: Vec<f32> = Mat4::IDENTITY.m.to_vec();
        let table: &[(u32, &[f64])] = &[
            (gl::CURRENT_COLOR, &[1.0, 1.0, 1.0, 1.0]),
            (gl::CURRENT_SECONDARY_COLOR, &[0.0, 0.0, 0.0, 1.0]),
            (gl::CURRENT_INDEX, &[1.0]),
            (gl::CURRENT_TEXTURE_COORDS, &[0.0, 0.0, 0.0, 1.0]),
            (gl::CURRENT_NORMAL, &[0.0, 0.0, 1.0]),
            (gl::CURRENT_FOG_COORD, &[0.0]),
            (gl::EDGE_FLAG, &[1.0]),
            (gl::CLIENT_ACTIVE_TEXTURE, &[gl::TEXTURE0 as f64]),
            (gl::VERTEX_ARRAY, &[0.0]),
            (gl::VERTEX_ARRAY_SIZE, &[4.0]),
            (gl::VERTEX_ARRAY_TYPE, &[gl::FLOAT as f64]),
            (gl::NORMAL_ARRAY_STRIDE, &[0.0]),
            (gl::SECONDARY_COLOR_ARRAY_SIZE, &[3.0]),
            (gl::ARRAY_BUFFER_BINDING, &[0.0]),
            (gl::VIEWPORT, &[0.0, 0.0, 64.0, 48.0]),
            (gl::DEPTH_RANGE, &[0.0, 1.0]),
            (gl::MODELVIEW_STACK_DEPTH, &[1.0]),
            (gl::MATRIX_MODE, &[gl::MODELVIEW as f64]),
            (gl::NORMALIZE, &[0.0]),
            (gl::FOG_COLOR, &[0.0, 0.0, 0.0, 0.0]),
            (gl::FOG_DENSITY, &[1.0]),
            (gl::FOG_END, &[1.0]),
            (gl::FOG_MODE, &[gl::EXP as f64]),
            (gl::FOG_COORD_SRC, &[gl::FRAGMENT_DEPTH as f64]),
            (gl::SHADE_MODEL, &[gl::SMOOTH as f64]),
            (gl::COLOR_MATERIAL_PARAMETER, &[gl::AMBIENT_AND_DIFFUSE as f64]),
            (gl::COLOR_MATERIAL_FACE, &[gl::FRONT_AND_BACK as f64]),
            (gl::LIGHT_MODEL_AMBIENT, &[0.2f32 as f64, 0.2f32 as f64, 0.2f32 as f64, 1.0]),
            (gl::LIGHT_MODEL_COLOR_CONTROL, &[gl::SINGLE_COLOR as f64]),
            (gl::LIGHT0, &[0.0]),
            (gl::POINT_SIZE, &[1.0]),
            (gl::POINT_SIZE_MAX, &[255.0]),
            (gl::POINT_FADE_THRESHOLD_SIZE, &[1.0]),
            (gl::POINT_DISTANCE_ATTENUATION, &[1.0, 0.0, 0.0]),
            (gl::LINE_STIPPLE_PATTERN, &[65535.0]),
            (gl::LINE_STIPPLE_REPEAT, &[1.0]),
            (gl::CULL_FACE_MODE, &[gl::BACK as f64]),
            (gl::FRONT_FACE, &[gl::CCW as f64]),
            (gl::POLYGON_MODE, &[gl::FILL as f64, gl::FILL as f64]),
            (gl::MULTISAMPLE, &[1.0]),
            (gl::SAMPLE_COVERAGE_VALUE, &[1.0]),
            (gl::TEXTURE_BINDING_2D, &[0.0]),
            (gl::ACTIVE_TEXTURE, &[gl::TEXTURE0 as f64]),
            (gl::SCISSOR_BOX, &[0.0, 0.0, 64.0, 48.0]),
            (gl::ALPHA_TEST_FUNC, &[gl::ALWAYS as f64]),
            (gl::STENCIL_FUNC, &[gl::ALWAYS as f64]),
            (gl::STENCIL_VALUE_MASK, &[255.0]),
            (gl::STENCIL_WRITEMASK, &[255.0]),
            (gl::STENCIL_FAIL, &[gl::KEEP as f64]),
            (gl::DEPTH_FUNC, &[gl::LESS as f64]),
            (gl::BLEND_SRC_RGB, &[gl::ONE as f64]),
            (gl::BLEND_DST_ALPHA, &[gl::ZERO as f64]),
            (gl::BLEND_EQUATION, &[gl::FUNC_ADD as f64]),
            (gl::DITHER, &[1.0]),
            (gl::LOGIC_OP_MODE, &[gl::COPY as f64]),
            (gl::DRAW_BUFFER, &[gl::FRONT as f64]),
            (gl::READ_BUFFER, &[gl::FRONT as f64]),
            (gl::INDEX_WRITEMASK, &[-1.0]),
            (gl::COLOR_WRITEMASK, &[1.0, 1.0, 1.0, 1.0]),
            (gl::DEPTH_WRITEMASK, &[1.0]),
            (gl::DEPTH_CLEAR_VALUE, &[1.0]),
            (gl::UNPACK_ALIGNMENT, &[4.0]),
            (gl::PACK_SWAP_BYTES, &[0.0]),
            (gl::PERSPECTIVE_CORRECTION_HINT, &[gl::DONT_CARE as f64]),
            (gl::MAX_LIGHTS, &[8.0]),
            (gl::MAX_CLIP_PLANES, &[8.0]),
            (gl::MAX_TEXTURE_UNITS, &[4.0]),
            (gl::MAX_VIEWPORT_DIMS, &[16384.0, 16384.0]),
            (gl::ALIASED_POINT_SIZE_RANGE, &[1.0, 255.0]),
            (gl::RGBA_MODE, &[1.0]),
            (gl::DOUBLEBUFFER, &[0.0]),
            (gl::RED_BITS, &[8.0]),
            (gl::DEPTH_BITS, &[24.0]),
            (gl::STENCIL_BITS, &[8.0]),
            (gl::ACCUM_ALPHA_BITS, &[16.0]),
            (gl::NUM_COMPRESSED_TEXTURE_FORMATS, &[0.0]),
            (gl::LIST_MODE, &[0.0]),
            (gl::RENDER_MODE, &[gl::RENDER as f64]),
            (gl::FEEDBACK_BUFFER_TYPE, &[gl::GL_2D as f64]),
            (gl::CURRENT_RASTER_POSITION, &[0.0, 0.0, 0.0, 1.0]),
            (gl::PIXEL_MAP_A_TO_A_SIZE, &[1.0]),
        ];
        for &(pname, want) in table {
            let got = c.get(pname).unwrap_or_else(|e| panic!("0x{pname:04x}: {e:?}")).to_doubles();
            assert_eq!(got, want, "pname 0x{pname:04x}");
        }
        assert_eq!(floats(&c, gl::MODELVIEW_MATRIX), identity);
        assert_eq!(ints(&c, gl::CURRENT_COLOR), vec![max; 4]);
        assert_eq!(ints(&c, gl::DEPTH_RANGE), vec![0, max]);
        assert!(c.get(gl::COMPRESSED_TEXTURE_FORMATS).unwrap().is_empty());
    }

    #[test]
    fn colours_map_linearly_to_integers_and_floats_round() {
        let n = GetValue::Normalized(vec![0.0, 1.0, -1.0, 0.5, -0.5, 0.2f32 as f64, 2.0, -3.0, f64::NAN]);
        assert_eq!(
            n.to_ints(),
            vec![0, i32::MAX, -i32::MAX, 1073741823, -1073741823, 429496735, i32::MAX, i32::MIN, 0]
        );
        let f = GetValue::Floats(vec![2.5, 3.5, -2.5, 1.49, 0.5, -0.5, 1e20, f32::NAN]);
        assert_eq!(f.to_ints(), vec![3, 4, -3, 1, 1, -1, i32::MAX, 0]);
        assert_eq!(f.to_bools()[..6], [true; 6]);
        assert_eq!(GetValue::Floats(vec![0.0, -0.0, 1e-30]).to_bools(), vec![false, false, true]);
        // An unsigned all-ones mask saturates as an integer and keeps its value as a float.
        let m = GetValue::Ints(vec![u32::MAX as i64]);
        assert_eq!(m.to_ints(), vec![i32::MAX]);
        assert_eq!(m.to_floats(), vec![4294967295.0]);
        assert_eq!(GetValue::Bools(vec![true, false]).to_floats(), vec![1.0, 0.0]);
        assert_eq!(GetValue::Enums(vec![gl::LINEAR]).to_doubles(), vec![gl::LINEAR as f64]);
    }

    #[test]
    fn set_state_reads_back() {
        let mut c = ctx();
        c.state.current.color = Vec4::new(0.25, -0.5, 1.5, 0.3);
        assert_eq!(ints(&c, gl::CURRENT_COLOR), vec![536870911, -1073741823, i32::MAX, 644245119]);
        c.matrix_mode(MatrixMode::Projection).unwrap();
        c.load_matrix(Mat4::from_cols([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.5])).unwrap();
        c.push_matrix().unwrap();
        assert_eq!(floats(&c, gl::TRANSPOSE_PROJECTION_MATRIX)[..4], [1.0, 5.0, 9.0, 13.0]);
        assert_eq!(ints(&c, gl::PROJECTION_MATRIX)[15], 17);
        assert_eq!(ints(&c, gl::PROJECTION_STACK_DEPTH), vec![2]);
        assert_eq!(ints(&c, gl::MATRIX_MODE), vec![gl::PROJECTION as i32]);
        c.depth_range(0.3, 0.75).unwrap();
        assert_eq!(ints(&c, gl::DEPTH_RANGE), vec![644245119, 1610612735]);
        c.clear_depth(0.3).unwrap();
        assert_eq!(ints(&c, gl::DEPTH_CLEAR_VALUE), vec![644245094]);
        c.line_width(3.5).unwrap();
        assert_eq!(ints(&c, gl::LINE_WIDTH), vec![4]);
        c.stencil_func(luz_core::CompareFunc::Less, 300, 0xF3).unwrap();
        assert_eq!(ints(&c, gl::STENCIL_REF), vec![255]);
        assert_eq!(ints(&c, gl::STENCIL_VALUE_MASK), vec![0xF3]);
        c.clear_index(4.75).unwrap();
        assert_eq!(floats(&c, gl::INDEX_CLEAR_VALUE), vec![4.0]);
        c.set_enabled(Cap::Texture(TextureTarget::Texture2D), true).unwrap();
        assert_eq!(c.get(gl::TEXTURE_2D).unwrap(), GetValue::bool1(true));
        c.state.textures.active = 1;
        assert_eq!(c.get(gl::TEXTURE_2D).unwrap(), GetValue::bool1(false));
        assert_eq!(ints(&c, gl::ACTIVE_TEXTURE), vec![gl::TEXTURE1 as i32]);
    }

    #[test]
    fn errors_unknown_names_and_begin_end() {
        let mut c = ctx();
        assert_eq!(c.get(0x1234), Err(GlError::InvalidEnum));
        // The colour matrix is imaging-subset state, which luz does not expose.
        assert_eq!(c.get(gl::COLOR_MATRIX), Err(GlError::InvalidEnum));
        assert_eq!(c.get(gl::TEXTURE_ENV_MODE), Err(GlError::InvalidEnum));
        assert_eq!(c.get_light(8, LightParam::Ambient), Err(GlError::InvalidEnum));
        assert_eq!(c.get_material(Face::FrontAndBack, MaterialParam::Ambient), Err(GlError::InvalidEnum));
        assert_eq!(c.get_material(Face::Front, MaterialParam::AmbientAndDiffuse), Err(GlError::InvalidEnum));
        assert_eq!(c.get_clip_plane(8), Err(GlError::InvalidEnum));
        c.begin(crate::state::raster::PrimitiveMode::Points).unwrap();
        assert_eq!(c.get(gl::LIST_BASE), Err(GlError::InvalidOperation));
        assert_eq!(c.get_light(0, LightParam::Ambient), Err(GlError::InvalidOperation));
        assert_eq!(c.is_buffer(0), Err(GlError::InvalidOperation));
        c.end().unwrap();
        assert!(c.get(gl::LIST_BASE).is_ok());
    }

    #[test]
    fn lights_materials_and_planes() {
        let mut c = ctx();
        c.light(2, LightParam::Diffuse, &[0.3, -0.7, 1.9, 0.5], ).unwrap();
        let d = c.get_light(2, LightParam::Diffuse).unwrap();
        assert_eq!(d.to_ints(), vec![644245119, -1503238527, i32::MAX, 1073741823]);
        c.light(2, LightParam::SpotCutoff, &[45.5]).unwrap();
        assert_eq!(c.get_light(2, LightParam::SpotCutoff).unwrap().to_ints(), vec![46]);
        c.material(Face::Back, MaterialParam::Shininess, &[17.6]).unwrap();
        assert_eq!(c.get_material(Face::Back, MaterialParam::Shininess).unwrap().to_ints(), vec![18]);
        assert_eq!(c.get_material(Face::Front, MaterialParam::ColorIndexes).unwrap().to_floats(), vec![0.0, 1.0, 1.0]);
        c.clip_plane(2, [1.0, 2.0, 3.0, 4.0]).unwrap();
        assert_eq!(c.get_clip_plane(2).unwrap(), [1.0, 2.0, 3.0, 4.0]);
    }

    #[test]
    fn polygon_stipple_packs_as_a_bitmap() {
        let mut c = ctx();
        let mut rows = [0u32; 32];
        rows[0] = 0x8000_0001;
        rows[31] = 0x1234_5678;
        c.polygon_stipple(rows).unwrap();
        let mut out = [0u8; 128];
        c.get_polygon_stipple(&mut out).unwrap();
        assert_eq!(out[..4], [0x80, 0, 0, 1]);
        assert_eq!(out[124..], [0x12, 0x34, 0x56, 0x78]);
        c.state.pixel_store.pack.lsb_first = true;
        c.get_polygon_stipple(&mut out).unwrap();
        assert_eq!(out[..4], [0x01, 0, 0, 0x80]);
        assert_eq!(out[124..], [0x48, 0x2c, 0x6a, 0x1e]);
        // Skipping 3 pixels shifts each row by 3 bits over 5 bytes; the bits around it are 0.
        c.state.pixel_store.pack = luz_pixel::PixelStore { skip_pixels: 3, alignment: 8, ..Default::default() };
        let mut shifted = [0xAAu8; 32 * 8];
        c.get_polygon_stipple(&mut shifted).unwrap();
        assert_eq!(shifted[..8], [0x10, 0, 0, 0, 0x20, 0xAA, 0xAA, 0xAA]);
        // With alignment 1 the 5-byte rows overlap by one byte: the later row clears it.
        c.state.pixel_store.pack.alignment = 1;
        c.get_polygon_stipple(&mut shifted).unwrap();
        assert_eq!(shifted[..5], [0x10, 0, 0, 0, 0]);
        // A 64-pixel row length spaces the rows 8 bytes apart; the other 4 bytes are untouched.
        c.state.pixel_store.pack = luz_pixel::PixelStore { row_length: 64, skip_rows: 1, ..Default::default() };
        let mut wide = [0xAAu8; 8 * 33];
        c.get_polygon_stipple(&mut wide).unwrap();
        assert_eq!(wide[..12], [0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0x80, 0, 0, 1]);
        assert_eq!(wide[12..16], [0xAA; 4]);
        assert_eq!(wide[8 * 32..8 * 32 + 8], [0x12, 0x34, 0x56, 0x78, 0xAA, 0xAA, 0xAA, 0xAA]);
        let store = c.state.pixel_store.pack;
        assert_eq!(luz_pixel::image_extent(&store, PixelFormat::ColorIndex, PixelType::Bitmap, 32, 32, 1), Ok(8 * 32 + 4));
    }

    #[test]
    fn texture_queries_answer_from_the_bound_object() {
        let c = ctx();
        let v = c.get_tex_parameter(TextureTarget::Texture2D, TexParam::MinFilter).unwrap();
        assert_eq!(v, GetValue::enum1(gl::NEAREST_MIPMAP_LINEAR));
        let b = c.get_tex_parameter(TextureTarget::Texture2D, TexParam::BorderColor).unwrap();
        assert_eq!(b.to_ints(), vec![0; 4]);
        let env = c.get_tex_env(TexEnvParam::Mode).unwrap();
        assert_eq!(env, GetValue::enum1(gl::MODULATE));
        let gen = c.get_tex_gen(TexCoordName::S, TexGenParam::Mode).unwrap();
        assert_eq!(gen, GetValue::enum1(gl::EYE_LINEAR));
        assert_eq!(c.is_buffer(1), Ok(false));
        assert_eq!(c.get_buffer_parameter(BufferTarget::Array, BufferParam::Size), Err(GlError::InvalidOperation));
    }

    #[test]
    fn buffer_parameters_of_the_bound_buffer() {
        let mut c = ctx();
        c.bind_buffer(BufferTarget::Array, 3).unwrap();
        assert_eq!(c.is_buffer(3), Ok(true));
        let p = |c: &Context, q| c.get_buffer_parameter(BufferTarget::Array, q).unwrap().to_ints()[0];
        assert_eq!(p(&c, BufferParam::Size), 0);
        assert_eq!(p(&c, BufferParam::Usage), gl::STATIC_DRAW as i32);
        assert_eq!(p(&c, BufferParam::Access), gl::READ_WRITE as i32);
        assert_eq!(p(&c, BufferParam::Mapped), 0);
        assert_eq!(c.get_buffer_map_pointer(BufferTarget::Array), Ok(0));
        assert_eq!(ints(&c, gl::ARRAY_BUFFER_BINDING), vec![3]);
    }
}
