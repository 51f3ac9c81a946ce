//! glEnable, glDisable and glIsEnabled (OpenGL 1.5 section 5.6 and the enables of chapter 6),
//! and the client-state enables of glEnableClientState (2.8).
//!
//! In: a [`Cap`] decoded from the GL token by [`Cap::from_gl`] (an unknown token is
//! GL_INVALID_ENUM at the boundary). Out: the flag in the state group that owns it.

use crate::context::Context;
use crate::limits::{MAX_CLIP_PLANES, MAX_LIGHTS};
use crate::state::arrays::ArrayKind;
use crate::state::State;
use luz_core::{gl, GlResult};
use luz_texture::TextureTarget;
use luz_vertex::TexCoordName;

/// A capability glEnable can switch.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Cap {
    Lighting,
    Light(usize),
    ColorMaterial,
    Normalize,
    RescaleNormal,
    ClipPlane(usize),
    CullFace,
    DepthTest,
    StencilTest,
    AlphaTest,
    Blend,
    ColorLogicOp,
    IndexLogicOp,
    Dither,
    ScissorTest,
    Fog,
    ColorSum,
    PolygonOffsetFill,
    PolygonOffsetLine,
    PolygonOffsetPoint,
    PolygonStipple,
    LineStipple,
    PointSmooth,
    LineSmooth,
    PolygonSmooth,
    Texture(TextureTarget),
    TexGen(TexCoordName),
    AutoNormal,
    /// An evaluator map (GL_MAP1_* / GL_MAP2_*), by its token (crate::eval reads it).
    Map(u32),
    Multisample,
    SampleAlphaToCoverage,
    SampleAlphaToOne,
    SampleCoverage,
    /// Mesa accepts the client arrays' names in glEnable too (compatibility contexts).
    ClientArray(ArrayKind),
    /// GL_DEBUG_OUTPUT and GL_DEBUG_OUTPUT_SYNCHRONOUS (GL_KHR_debug): context state outside
    /// [`State`] and every attribute group (crate::debug).
    DebugOutput,
    DebugOutputSynchronous,
}

impl Cap {
    /// Decodes a glEnable token; `client_unit` picks the texture-coordinate array.
    pub fn from_gl(e: u32, client_unit: usize) -> Option<Cap> {
        Some(match e {
            gl::LIGHTING => Cap::Lighting,
            _ if (gl::LIGHT0..gl::LIGHT0 + MAX_LIGHTS as u32).contains(&e) => Cap::Light((e - gl::LIGHT0) as usize),
            gl::COLOR_MATERIAL => Cap::ColorMaterial,
            gl::NORMALIZE => Cap::Normalize,
            gl::RESCALE_NORMAL => Cap::RescaleNormal,
            _ if (gl::CLIP_PLANE0..gl::CLIP_PLANE0 + MAX_CLIP_PLANES as u32).contains(&e) => {
                Cap::ClipPlane((e - gl::CLIP_PLANE0) as usize)
            }
            gl::CULL_FACE => Cap::CullFace,
            gl::DEPTH_TEST => Cap::DepthTest,
            gl::STENCIL_TEST => Cap::StencilTest,
            gl::ALPHA_TEST => Cap::AlphaTest,
            gl::BLEND => Cap::Blend,
            gl::COLOR_LOGIC_OP => Cap::ColorLogicOp,
            gl::INDEX_LOGIC_OP => Cap::IndexLogicOp,
            gl::DITHER => Cap::Dither,
            gl::SCISSOR_TEST => Cap::ScissorTest,
            gl::FOG => Cap::Fog,
            gl::COLOR_SUM => Cap::ColorSum,
            gl::POLYGON_OFFSET_FILL => Cap::PolygonOffsetFill,
            gl::POLYGON_OFFSET_LINE => Cap::PolygonOffsetLine,
            gl::POLYGON_OFFSET_POINT => Cap::PolygonOffsetPoint,
            gl::POLYGON_STIPPLE => Cap::PolygonStipple,
            gl::LINE_STIPPLE => Cap::LineStipple,
            gl::POINT_SMOOTH => Cap::PointSmooth,
            gl::LINE_SMOOTH => Cap::LineSmooth,
            gl::POLYGON_SMOOTH => Cap::PolygonSmooth,
            gl::TEXTURE_1D => Cap::Texture(TextureTarget::Texture1D),
            gl::TEXTURE_2D => Cap::Texture(TextureTarget::Texture2D),
            gl::TEXTURE_3D => Cap::Texture(TextureTarget::Texture3D),
            gl::TEXTURE_CUBE_MAP => Cap::Texture(TextureTarget::CubeMap),
            gl::TEXTURE_GEN_S => Cap::TexGen(TexCoordName::S),
            gl::TEXTURE_GEN_T => Cap::TexGen(TexCoordName::T),
            gl::TEXTURE_GEN_R => Cap::TexGen(TexCoordName::R),
            gl::TEXTURE_GEN_Q => Cap::TexGen(TexCoordName::Q),
            gl::AUTO_NORMAL => Cap::AutoNormal,
            gl::MAP1_COLOR_4
            | gl::MAP1_INDEX
            | gl::MAP1_NORMAL
            | gl::MAP1_TEXTURE_COORD_1
            | gl::MAP1_TEXTURE_COORD_2
            | gl::MAP1_TEXTURE_COORD_3
            | gl::MAP1_TEXTURE_COORD_4
            | gl::MAP1_VERTEX_3
            | gl::MAP1_VERTEX_4
            | gl::MAP2_COLOR_4
            | gl::MAP2_INDEX
            | gl::MAP2_NORMAL
            | gl::MAP2_TEXTURE_COORD_1
            | gl::MAP2_TEXTURE_COORD_2
            | gl::MAP2_TEXTURE_COORD_3
            | gl::MAP2_TEXTURE_COORD_4
            | gl::MAP2_VERTEX_3
            | gl::MAP2_VERTEX_4 => Cap::Map(e),
            gl::MULTISAMPLE => Cap::Multisample,
            gl::SAMPLE_ALPHA_TO_COVERAGE => Cap::SampleAlphaToCoverage,
            gl::SAMPLE_ALPHA_TO_ONE => Cap::SampleAlphaToOne,
            gl::SAMPLE_COVERAGE => Cap::SampleCoverage,
            gl::DEBUG_OUTPUT => Cap::DebugOutput,
            gl::DEBUG_OUTPUT_SYNCHRONOUS => Cap::DebugOutputSynchronous,
            _ => return client_array_from_gl(e, client_unit).map(Cap::ClientArray),
        })
    }
}

/// Decodes a glEnableClientState token.
pub fn client_array_from_gl(e: u32, client_unit: usize) -> Option<ArrayKind> {
    Some(match e {
        gl::VERTEX_ARRAY => ArrayKind::Vertex,
        gl::NORMAL_ARRAY => ArrayKind::Normal,
        gl::COLOR_ARRAY => ArrayKind::Color,
        gl::SECONDARY_COLOR_ARRAY => ArrayKind::SecondaryColor,
        gl::FOG_COORDINATE_ARRAY => ArrayKind::FogCoord,
        gl::INDEX_ARRAY => ArrayKind::Index,
        gl::EDGE_FLAG_ARRAY => ArrayKind::EdgeFlag,
        gl::TEXTURE_COORD_ARRAY => ArrayKind::TexCoord(client_unit),
        _ => return None,
    })
}

impl Context {
    /// glEnable / glDisable.
    pub fn set_enabled(&mut self, cap: Cap, on: bool) -> GlResult {
        self.outside_begin_end()?;
        match cap {
            Cap::DebugOutput => self.debug.output = on,
            Cap::DebugOutputSynchronous => self.debug.synchronous = on,
            _ => {
                let unit = self.state.textures.active;
                set_enabled_in(&mut self.state, cap, unit, on);
            }
        }
        Ok(())
    }

    /// glIsEnabled.
    pub fn is_enabled(&self, cap: Cap) -> bool {
        match cap {
            Cap::DebugOutput => self.debug.output,
            Cap::DebugOutputSynchronous => self.debug.synchronous,
            _ => is_enabled_in(&self.state, cap, self.state.textures.active),
        }
    }

    /// glEnableClientState / glDisableClientState.
    pub fn set_client_state(&mut self, k: ArrayKind, on: bool) -> GlResult {
        // Undefined between Begin and End (section 2.8); Mesa says GL_INVALID_OPERATION.
        self.outside_begin_end()?;
        self.state.arrays.get_mut(k).enabled = on;
        Ok(())
    }
}

/// Sets `cap`; texture enables and texgen apply to texture unit `unit`.
pub fn set_enabled_in(s: &mut State, cap: Cap, unit: usize, on: bool) {
        match cap {
            Cap::Lighting => s.lighting.enabled = on,
            Cap::Light(i) => s.lighting.light_enabled[i] = on,
            Cap::ColorMaterial => {
                let c = s.current.color;
                s.lighting.set_color_material_enabled(on, c);
            }
            Cap::Normalize => s.transform.normalize = on,
            Cap::RescaleNormal => s.transform.rescale_normal = on,
            Cap::ClipPlane(i) => s.transform.clip_enabled[i] = on,
            Cap::CullFace => s.raster.cull_enabled = on,
            Cap::DepthTest => s.ops.depth_test_enabled = on,
            Cap::StencilTest => s.ops.stencil_enabled = on,
            Cap::AlphaTest => s.ops.alpha_test_enabled = on,
            Cap::Blend => s.ops.blend_enabled = on,
            Cap::ColorLogicOp => s.ops.logic_op_enabled = on,
            Cap::IndexLogicOp => s.ops.index_logic_op_enabled = on,
            Cap::Dither => s.ops.dither = on,
            Cap::ScissorTest => s.ops.scissor_enabled = on,
            Cap::Fog => s.fog.enabled = on,
            Cap::ColorSum => s.color_sum = on,
            Cap::PolygonOffsetFill => s.raster.offset_fill = on,
            Cap::PolygonOffsetLine => s.raster.offset_line = on,
            Cap::PolygonOffsetPoint => s.raster.offset_point = on,
            Cap::PolygonStipple => s.raster.polygon_stipple_enabled = on,
            Cap::LineStipple => s.raster.line_stipple_enabled = on,
            Cap::PointSmooth => s.raster.point_smooth = on,
            Cap::LineSmooth => s.raster.line_smooth = on,
            Cap::PolygonSmooth => s.raster.polygon_smooth = on,
            Cap::Texture(t) => s.textures.units[unit].enabled[crate::state::textures::target_index(t)] = on,
            Cap::TexGen(c) => s.texgen[unit].coord_mut(c).enabled = on,
            Cap::AutoNormal => s.auto_normal = on,
            Cap::Map(m) => {
                if on {
                    s.enabled_maps.insert(m);
                } else {
                    s.enabled_maps.remove(&m);
                }
            }
            Cap::Multisample => s.multisample = on,
            Cap::SampleAlphaToCoverage => s.sample_alpha_to_coverage = on,
            Cap::SampleAlphaToOne => s.sample_alpha_to_one = on,
            Cap::SampleCoverage => s.sample_coverage = on,
            Cap::ClientArray(k) => s.arrays.get_mut(k).enabled = on,
            // Not state of State: Context::set_enabled keeps them.
            Cap::DebugOutput | Cap::DebugOutputSynchronous => {}
        }
}

/// Whether `cap` is enabled; texture enables and texgen are those of texture unit `unit`.
pub fn is_enabled_in(s: &State, cap: Cap, unit: usize) -> bool {
        match cap {
            Cap::Lighting => s.lighting.enabled,
            Cap::Light(i) => s.lighting.light_enabled[i],
            Cap::ColorMaterial => s.lighting.color_material_enabled,
            Cap::Normalize => s.transform.normalize,
            Cap::RescaleNormal => s.transform.rescale_normal,
            Cap::ClipPlane(i) => s.transform.clip_enabled[i],
            Cap::CullFace => s.raster.cull_enabled,
            Cap::DepthTest => s.ops.depth_test_enabled,
            Cap::StencilTest => s.ops.stencil_enabled,
            Cap::AlphaTest => s.ops.alpha_test_enabled,
            Cap::Blend => s.ops.blend_enabled,
            Cap::ColorLogicOp => s.ops.logic_op_enabled,
            Cap::IndexLogicOp => s.ops.index_logic_op_enabled,
            Cap::Dither => s.ops.dither,
            Cap::ScissorTest => s.ops.scissor_enabled,
            Cap::Fog => s.fog.enabled,
            Cap::ColorSum => s.color_sum,
            Cap::PolygonOffsetFill => s.raster.offset_fill,
            Cap::PolygonOffsetLine => s.raster.offset_line,
            Cap::PolygonOffsetPoint => s.raster.offset_point,
            Cap::PolygonStipple => s.raster.polygon_stipple_enabled,
            Cap::LineStipple => s.raster.line_stipple_enabled,
            Cap::PointSmooth => s.raster.point_smooth,
            Cap::LineSmooth => s.raster.line_smooth,
            Cap::PolygonSmooth => s.raster.polygon_smooth,
            Cap::Texture(t) => s.textures.units[unit].enabled[crate::state::textures::target_index(t)],
            Cap::TexGen(c) => s.texgen[unit].coord(c).enabled,
            Cap::AutoNormal => s.auto_normal,
            Cap::Map(m) => s.enabled_maps.contains(&m),
            Cap::Multisample => s.multisample,
            Cap::SampleAlphaToCoverage => s.sample_alpha_to_coverage,
            Cap::SampleAlphaToOne => s.sample_alpha_to_one,
            Cap::SampleCoverage => s.sample_coverage,
            Cap::ClientArray(k) => s.arrays.get(k).enabled,
            Cap::DebugOutput | Cap::DebugOutputSynchronous => false,
        }
}
