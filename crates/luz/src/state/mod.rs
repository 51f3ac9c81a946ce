//! The GL state vector of one context, grouped as the OpenGL 1.5 state tables (chapter 6)
//! group it, with the specification's defaults in each group's constructor.
//!
//! Invariant: this is plain user-visible state. Values derived from it for drawing (eye-space
//! lights, the normal matrix, pipeline keys) live in the draw path, never here.

pub mod arrays;
pub mod current;
pub mod eval;
pub mod pixel_ops;
pub mod raster;
pub mod raster_pos;
pub mod textures;
pub mod transform;

use crate::limits::MAX_TEXTURE_UNITS;
use luz_core::Vec4;
use luz_pixel::PixelStoreState;
use luz_vertex::{LightingState, TexGenState};

/// GL_FOG_COORDINATE_SOURCE (GL 1.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FogCoordSource {
    FogCoordinate,
    FragmentDepth,
}

/// Fog (section 3.10, table 6.14).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogState {
    pub enabled: bool,
    pub mode: luz_fragment::FogMode,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub color: Vec4,
    pub index: f32,
    pub source: FogCoordSource,
}

impl Default for FogState {
    fn default() -> Self {
        FogState {
            enabled: false,
            mode: luz_fragment::FogMode::Exp,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: Vec4::ZERO,
            index: 0.0,
            source: FogCoordSource::FragmentDepth,
        }
    }
}

/// glHint targets and their modes (section 5.6); luz's results do not depend on them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hints {
    pub perspective_correction: u32,
    pub point_smooth: u32,
    pub line_smooth: u32,
    pub polygon_smooth: u32,
    pub fog: u32,
    pub generate_mipmap: u32,
    pub texture_compression: u32,
}

impl Default for Hints {
    fn default() -> Self {
        let d = luz_core::gl::DONT_CARE;
        Hints {
            perspective_correction: d,
            point_smooth: d,
            line_smooth: d,
            polygon_smooth: d,
            fog: d,
            generate_mipmap: d,
            texture_compression: d,
        }
    }
}

/// The whole state of a context.
#[derive(Clone)]
pub struct State {
    pub transform: transform::TransformState,
    pub current: current::CurrentAttribs,
    pub raster: raster::RasterState,
    pub lighting: LightingState,
    pub texgen: [TexGenState; MAX_TEXTURE_UNITS],
    pub textures: textures::TextureUnits,
    pub ops: pixel_ops::PixelOpsState,
    pub fog: FogState,
    /// GL_COLOR_SUM (GL 1.4): adds the secondary colour when lighting is disabled.
    pub color_sum: bool,
    pub hints: Hints,
    pub pixel_store: PixelStoreState,
    pub arrays: arrays::ArrayState,
    /// glListBase.
    pub list_base: u32,
    /// GL_AUTO_NORMAL and the evaluator maps' enables (their GL_MAP1_* / GL_MAP2_* tokens).
    pub auto_normal: bool,
    pub enabled_maps: std::collections::BTreeSet<u32>,
    /// The evaluator maps and grids (section 5.1).
    pub eval: eval::EvalState,
    /// GL_MULTISAMPLE and friends (state only; luz renders single-sampled).
    pub multisample: bool,
    pub sample_alpha_to_coverage: bool,
    pub sample_alpha_to_one: bool,
    pub sample_coverage: bool,
    pub sample_coverage_value: f32,
    pub sample_coverage_invert: bool,
    /// glDrawBuffer / glReadBuffer.
    pub draw_buffer: u32,
    pub read_buffer: u32,
    pub raster_pos: raster_pos::RasterPos,
    pub pixel_zoom: raster_pos::PixelZoom,
    pub pixel_transfer: luz_pixel::PixelTransfer,
    pub pixel_maps: luz_pixel::PixelMaps,
}

impl State {
    pub fn new(width: i32, height: i32, double_buffered: bool) -> Self {
        let buf = if double_buffered { luz_core::gl::BACK } else { luz_core::gl::FRONT };
        State {
            transform: transform::TransformState::new(width, height),
            current: current::CurrentAttribs::default(),
            raster: raster::RasterState::default(),
            lighting: LightingState::default(),
            texgen: core::array::from_fn(|_| TexGenState::default()),
            textures: textures::TextureUnits::default(),
            ops: pixel_ops::PixelOpsState::default(),
            fog: FogState::default(),
            color_sum: false,
            hints: Hints::default(),
            pixel_store: PixelStoreState::default(),
            arrays: arrays::ArrayState::default(),
            list_base: 0,
            auto_normal: false,
            enabled_maps: Default::default(),
            eval: Default::default(),
            multisample: true,
            sample_alpha_to_coverage: false,
            sample_alpha_to_one: false,
            sample_coverage: false,
            sample_coverage_value: 1.0,
            sample_coverage_invert: false,
            raster_pos: Default::default(),
            pixel_zoom: Default::default(),
            pixel_transfer: Default::default(),
            pixel_maps: Default::default(),
            draw_buffer: buf,
            read_buffer: buf,
        }
    }
}
