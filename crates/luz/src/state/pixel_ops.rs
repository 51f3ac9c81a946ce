//! Per-fragment operation state as the user sets it (OpenGL 1.5 sections 4.1-4.2, state
//! tables 6.19-6.21): enables and values kept separately, as GL keeps them, with the defaults.
//! The draw path turns it into the per-draw [`luz_fragment::FragmentOpsState`].

use luz_core::{CompareFunc, Vec4};
use luz_fragment::{BlendState, FragmentOpsState, LogicOp, StencilState};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelOpsState {
    pub scissor_enabled: bool,
    /// x, y, width, height; width and height start as the drawable's size when first bound.
    pub scissor: [i32; 4],
    pub alpha_test_enabled: bool,
    pub alpha_func: CompareFunc,
    pub alpha_ref: f32,
    pub stencil_enabled: bool,
    pub stencil: StencilState,
    pub depth_test_enabled: bool,
    pub depth_func: CompareFunc,
    pub depth_mask: bool,
    pub blend_enabled: bool,
    pub blend: BlendState,
    pub logic_op_enabled: bool,
    pub index_logic_op_enabled: bool,
    pub logic_op: LogicOp,
    pub color_mask: [bool; 4],
    pub index_mask: u32,
    pub dither: bool,
    pub clear_color: Vec4,
    pub clear_index: f32,
    pub clear_depth: f64,
    pub clear_stencil: i32,
    pub clear_accum: Vec4,
    /// GL_CLAMP_FRAGMENT_COLOR as OSMesaColorClamp sets it (fixed-point buffers clamp anyway).
    pub clamp_fragment_color: bool,
}

impl Default for PixelOpsState {
    fn default() -> Self {
        PixelOpsState {
            scissor_enabled: false,
            scissor: [0, 0, 0, 0],
            alpha_test_enabled: false,
            alpha_func: CompareFunc::Always,
            alpha_ref: 0.0,
            stencil_enabled: false,
            // Table 6.20's "1's" for the 8-bit stencil buffer, which is what Mesa reports.
            stencil: StencilState { value_mask: 0xFF, write_mask: 0xFF, ..StencilState::default() },
            depth_test_enabled: false,
            depth_func: CompareFunc::Less,
            depth_mask: true,
            blend_enabled: false,
            blend: BlendState::default(),
            logic_op_enabled: false,
            index_logic_op_enabled: false,
            logic_op: LogicOp::Copy,
            color_mask: [true; 4],
            index_mask: !0,
            dither: true,
            clear_color: Vec4::ZERO,
            clear_index: 0.0,
            clear_depth: 1.0,
            clear_stencil: 0,
            clear_accum: Vec4::ZERO,
            clamp_fragment_color: true,
        }
    }
}

impl PixelOpsState {
    /// What the per-fragment stage does for a draw with this state. `has_depth` / `has_stencil`:
    /// whether the framebuffer has those buffers (without one, its test always passes, 4.1.5-6).
    pub fn fragment_ops(&self, has_depth: bool, has_stencil: bool) -> FragmentOpsState {
        FragmentOpsState {
            alpha_test: self.alpha_test_enabled.then_some((self.alpha_func, self.alpha_ref)),
            stencil: (self.stencil_enabled && has_stencil).then_some(self.stencil),
            depth_test: (self.depth_test_enabled && has_depth).then_some(self.depth_func),
            depth_write: self.depth_mask,
            blend: self.blend_enabled.then_some(self.blend),
            logic_op: self.logic_op_enabled.then_some(self.logic_op),
            color_mask: self.color_mask,
            clamp_color: self.clamp_fragment_color,
            count_samples: false,
        }
    }
}
