//! The attribute stacks: glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib
//! (OpenGL 1.5 section 6.1.14, the "attribute" column of tables 6.5-6.29).
//!
//! A frame keeps a copy of the whole state and the mask it was pushed with; popping copies back
//! exactly the groups in that mask, so which group a value belongs to is written once, in
//! [`restore`]. Invariants: the stacks are GL_MAX_(CLIENT_)ATTRIB_STACK_DEPTH deep; overflow and
//! underflow are errors that change nothing.

use crate::context::Context;
use crate::enable::Cap;
use crate::limits::{MAX_ATTRIB_STACK_DEPTH, MAX_CLIP_PLANES, MAX_LIGHTS};
use crate::state::State;
use luz_core::{gl, GlError, GlResult};
use luz_texture::{SamplerParams, Texture, TextureTarget};
use std::sync::{Arc, RwLock};
use luz_vertex::TexCoordName;

pub struct AttribFrame {
    mask: u32,
    saved: Box<State>,
    /// With GL_TEXTURE_BIT: the parameters of every bound texture object (table 6.16), which
    /// live in the shared objects rather than in the context's state.
    texture_params: Vec<(Arc<RwLock<Texture>>, SamplerParams)>,
}

pub struct ClientAttribFrame {
    mask: u32,
    saved: Box<State>,
}

/// Every enable that GL_ENABLE_BIT saves.
fn enable_caps(units: usize) -> Vec<(Cap, Option<usize>)> {
    let mut caps = vec![
        Cap::Lighting,
        Cap::ColorMaterial,
        Cap::Normalize,
        Cap::RescaleNormal,
        Cap::CullFace,
        Cap::DepthTest,
        Cap::StencilTest,
        Cap::AlphaTest,
        Cap::Blend,
        Cap::ColorLogicOp,
        Cap::IndexLogicOp,
        Cap::Dither,
        Cap::ScissorTest,
        Cap::Fog,
        Cap::ColorSum,
        Cap::PolygonOffsetFill,
        Cap::PolygonOffsetLine,
        Cap::PolygonOffsetPoint,
        Cap::PolygonStipple,
        Cap::LineStipple,
        Cap::PointSmooth,
        Cap::LineSmooth,
        Cap::PolygonSmooth,
        Cap::AutoNormal,
        Cap::Multisample,
        Cap::SampleAlphaToCoverage,
        Cap::SampleAlphaToOne,
        Cap::SampleCoverage,
    ]
    .into_iter()
    .map(|c| (c, None))
    .collect::<Vec<_>>();
    caps.extend((0..MAX_LIGHTS).map(|i| (Cap::Light(i), None)));
    caps.extend((0..MAX_CLIP_PLANES).map(|i| (Cap::ClipPlane(i), None)));
    for k in crate::state::eval::MapKind::ALL {
        caps.extend([(Cap::Map(k.map1_token()), None), (Cap::Map(k.map2_token()), None)]);
    }
    for u in 0..units {
        for t in [TextureTarget::Texture1D, TextureTarget::Texture2D, TextureTarget::Texture3D, TextureTarget::CubeMap] {
            caps.push((Cap::Texture(t), Some(u)));
        }
        for c in [TexCoordName::S, TexCoordName::T, TexCoordName::R, TexCoordName::Q] {
            caps.push((Cap::TexGen(c), Some(u)));
        }
    }
    caps
}

/// Copies the groups in `mask` from `from` into `to`.
fn restore(to: &mut State, from: &State, mask: u32) {
    if mask & gl::CURRENT_BIT != 0 {
        to.current = from.current;
        to.raster_pos = from.raster_pos;
    }
    if mask & gl::POINT_BIT != 0 {
        let (f, t) = (&from.raster, &mut to.raster);
        t.point_size = f.point_size;
        t.point_smooth = f.point_smooth;
        t.point_size_min = f.point_size_min;
        t.point_size_max = f.point_size_max;
        t.point_fade_threshold = f.point_fade_threshold;
        t.point_distance_attenuation = f.point_distance_attenuation;
    }
    if mask & gl::LINE_BIT != 0 {
        let (f, t) = (&from.raster, &mut to.raster);
        t.line_width = f.line_width;
        t.line_smooth = f.line_smooth;
        t.line_stipple_enabled = f.line_stipple_enabled;
        t.line_stipple_factor = f.line_stipple_factor;
        t.line_stipple_pattern = f.line_stipple_pattern;
    }
    if mask & gl::POLYGON_BIT != 0 {
        let (f, t) = (&from.raster, &mut to.raster);
        t.cull_enabled = f.cull_enabled;
        t.cull_face = f.cull_face;
        t.front_face = f.front_face;
        t.polygon_mode_front = f.polygon_mode_front;
        t.polygon_mode_back = f.polygon_mode_back;
        t.polygon_smooth = f.polygon_smooth;
        t.polygon_stipple_enabled = f.polygon_stipple_enabled;
        t.offset_factor = f.offset_factor;
        t.offset_units = f.offset_units;
        t.offset_point = f.offset_point;
        t.offset_line = f.offset_line;
        t.offset_fill = f.offset_fill;
    }
    if mask & gl::POLYGON_STIPPLE_BIT != 0 {
        to.raster.polygon_stipple = from.raster.polygon_stipple;
    }
    if mask & gl::LIGHTING_BIT != 0 {
        to.lighting = from.lighting.clone();
        to.raster.shade_model = from.raster.shade_model;
    }
    if mask & gl::FOG_BIT != 0 {
        to.fog = from.fog;
    }
    if mask & gl::DEPTH_BUFFER_BIT != 0 {
        to.ops.depth_test_enabled = from.ops.depth_test_enabled;
        to.ops.depth_func = from.ops.depth_func;
        to.ops.depth_mask = from.ops.depth_mask;
        to.ops.clear_depth = from.ops.clear_depth;
    }
    if mask & gl::STENCIL_BUFFER_BIT != 0 {
        to.ops.stencil_enabled = from.ops.stencil_enabled;
        to.ops.stencil = from.ops.stencil;
        to.ops.clear_stencil = from.ops.clear_stencil;
    }
    if mask & gl::COLOR_BUFFER_BIT != 0 {
        let (f, t) = (&from.ops, &mut to.ops);
        t.alpha_test_enabled = f.alpha_test_enabled;
        t.alpha_func = f.alpha_func;
        t.alpha_ref = f.alpha_ref;
        t.blend_enabled = f.blend_enabled;
        t.blend = f.blend;
        t.logic_op_enabled = f.logic_op_enabled;
        t.index_logic_op_enabled = f.index_logic_op_enabled;
        t.logic_op = f.logic_op;
        t.dither = f.dither;
        t.color_mask = f.color_mask;
        t.index_mask = f.index_mask;
        t.clear_color = f.clear_color;
        t.clear_index = f.clear_index;
        to.draw_buffer = from.draw_buffer;
    }
    if mask & gl::SCISSOR_BIT != 0 {
        to.ops.scissor_enabled = from.ops.scissor_enabled;
        to.ops.scissor = from.ops.scissor;
    }
    if mask & gl::VIEWPORT_BIT != 0 {
        to.transform.viewport = from.transform.viewport;
        to.transform.depth_near = from.transform.depth_near;
        to.transform.depth_far = from.transform.depth_far;
    }
    if mask & gl::TRANSFORM_BIT != 0 {
        let (f, t) = (&from.transform, &mut to.transform);
        t.mode = f.mode;
        t.clip_planes = f.clip_planes;
        t.clip_enabled = f.clip_enabled;
        t.normalize = f.normalize;
        t.rescale_normal = f.rescale_normal;
    }
    if mask & gl::TEXTURE_BIT != 0 {
        to.textures.active = from.textures.active;
        for (t, f) in to.textures.units.iter_mut().zip(from.textures.units.iter()) {
            t.enabled = f.enabled;
            t.bound_name = f.bound_name;
            t.bound = f.bound.clone();
            t.env = f.env;
        }
        to.texgen = from.texgen.clone();
    }
    if mask & gl::HINT_BIT != 0 {
        to.hints = from.hints;
    }
    if mask & gl::LIST_BIT != 0 {
        to.list_base = from.list_base;
    }
    if mask & gl::ACCUM_BUFFER_BIT != 0 {
        to.ops.clear_accum = from.ops.clear_accum;
    }
    if mask & gl::PIXEL_MODE_BIT != 0 {
        to.read_buffer = from.read_buffer;
        to.pixel_transfer = from.pixel_transfer;
        to.pixel_zoom = from.pixel_zoom;
    }
    if mask & gl::EVAL_BIT != 0 {
        to.auto_normal = from.auto_normal;
        to.enabled_maps = from.enabled_maps.clone();
        to.eval.grid1 = from.eval.grid1;
        to.eval.grid2 = from.eval.grid2;
    }
    if mask & gl::MULTISAMPLE_BIT != 0 {
        to.multisample = from.multisample;
        to.sample_alpha_to_coverage = from.sample_alpha_to_coverage;
        to.sample_alpha_to_one = from.sample_alpha_to_one;
        to.sample_coverage = from.sample_coverage;
        to.sample_coverage_value = from.sample_coverage_value;
        to.sample_coverage_invert = from.sample_coverage_invert;
    }
    if mask & gl::ENABLE_BIT != 0 {
        // Enables are scattered over the groups: restore each through glEnable's own switch.
        for (cap, unit) in enable_caps(to.textures.units.len()) {
            let unit = unit.unwrap_or(0);
            let was = crate::enable::is_enabled_in(from, cap, unit);
            crate::enable::set_enabled_in(to, cap, unit, was);
        }
    }
}

impl Context {
    /// glPushAttrib.
    pub fn push_attrib(&mut self, mask: u32) -> GlResult {
        self.outside_begin_end()?;
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        let mut texture_params = Vec::new();
        if mask & gl::TEXTURE_BIT != 0 {
            for unit in &self.state.textures.units {
                for t in &unit.bound {
                    let params = t.read().unwrap_or_else(|e| e.into_inner()).params.clone();
                    texture_params.push((t.clone(), params));
                }
            }
        }
        self.attrib_stack.push(AttribFrame { mask, saved: Box::new(self.state.clone()), texture_params });
        Ok(())
    }

    /// glPopAttrib.
    pub fn pop_attrib(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let Some(frame) = self.attrib_stack.pop() else { return Err(GlError::StackUnderflow) };
        restore(&mut self.state, &frame.saved, frame.mask);
        for (t, params) in frame.texture_params {
            t.write().unwrap_or_else(|e| e.into_inner()).params = params;
        }
        Ok(())
    }

    /// Copies the state groups of `mask` (glPushAttrib's bits) from `src` into this context, as
    /// glXCopyContext does (GLX 1.4 section 3.3.7). The share group, framebuffer and client state
    /// stay this context's own.
    pub fn copy_state_from(&mut self, src: &Context, mask: u32) {
        restore(&mut self.state, &src.state, mask);
    }

    /// glPushClientAttrib.
    pub fn push_client_attrib(&mut self, mask: u32) -> GlResult {
        self.outside_begin_end()?;
        if self.client_attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        self.client_attrib_stack.push(ClientAttribFrame { mask, saved: Box::new(self.state.clone()) });
        Ok(())
    }

    /// glPopClientAttrib.
    pub fn pop_client_attrib(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let Some(frame) = self.client_attrib_stack.pop() else { return Err(GlError::StackUnderflow) };
        if frame.mask & gl::CLIENT_PIXEL_STORE_BIT != 0 {
            self.state.pixel_store = frame.saved.pixel_store.clone();
        }
        if frame.mask & gl::CLIENT_VERTEX_ARRAY_BIT != 0 {
            self.state.arrays = frame.saved.arrays.clone();
            self.state.textures.client_active = frame.saved.textures.client_active;
        }
        Ok(())
    }

    pub fn attrib_stack_depth(&self) -> usize {
        self.attrib_stack.len()
    }

    pub fn client_attrib_stack_depth(&self) -> usize {
        self.client_attrib_stack.len()
    }
}
