//! The per-fragment state of one draw, as plain data (OpenGL 1.5 sections 4.1.4 to 4.1.10, 4.2.2).
//!
//! In: the engine decodes GL state (glAlphaFunc, glStencilFunc/Op/Mask, glDepthFunc/Mask,
//! glBlendFuncSeparate, glBlendEquationSeparate, glBlendColor, glLogicOp, glColorMask) into these
//! types. Out: a [`FragmentOpsState`] that [`crate::FragmentPipeline::new`] compiles and
//! [`crate::process_reference`] interprets. Invariants: an `Option` that is `None` is a disabled
//! test or stage; values are trusted (the C boundary has already mapped enums, `from_gl` helps it).
//! Defaults are the specification's initial values (state tables 6.17 to 6.21).

use luz_core::{gl, CompareFunc, Vec4};

/// glStencilOp actions (section 4.1.5). Incr/Decr saturate at 0 and 2^8 - 1; the Wrap forms wrap.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StencilOp {
    Keep,
    Zero,
    Replace,
    Incr,
    Decr,
    Invert,
    IncrWrap,
    DecrWrap,
}

impl StencilOp {
    pub fn from_gl(e: u32) -> Option<StencilOp> {
        Some(match e {
            gl::KEEP => StencilOp::Keep,
            gl::ZERO => StencilOp::Zero,
            gl::REPLACE => StencilOp::Replace,
            gl::INCR => StencilOp::Incr,
            gl::DECR => StencilOp::Decr,
            gl::INVERT => StencilOp::Invert,
            gl::INCR_WRAP => StencilOp::IncrWrap,
            gl::DECR_WRAP => StencilOp::DecrWrap,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            StencilOp::Keep => gl::KEEP,
            StencilOp::Zero => gl::ZERO,
            StencilOp::Replace => gl::REPLACE,
            StencilOp::Incr => gl::INCR,
            StencilOp::Decr => gl::DECR,
            StencilOp::Invert => gl::INVERT,
            StencilOp::IncrWrap => gl::INCR_WRAP,
            StencilOp::DecrWrap => gl::DECR_WRAP,
        }
    }
}

/// The stencil test and its actions (section 4.1.5) for the faces this draw rasterizes.
/// For two-sided stencil the engine builds one pipeline per face.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct StencilState {
    pub func: CompareFunc,
    /// glStencilFunc `ref`; clamped to [0, 2^8 - 1] when used, as the spec says.
    pub reference: i32,
    /// glStencilFunc `mask`: ANDed with both the reference and the stored value before comparing.
    pub value_mask: u32,
    /// glStencilMask: which bits of the stored value the actions may change.
    pub write_mask: u32,
    /// Action when the stencil test fails.
    pub sfail: StencilOp,
    /// Action when the stencil test passes and the depth test fails.
    pub dpfail: StencilOp,
    /// Action when both pass (or the stencil test passes and there is no depth test).
    pub dppass: StencilOp,
}

impl Default for StencilState {
    fn default() -> Self {
        StencilState {
            func: CompareFunc::Always,
            reference: 0,
            value_mask: !0,
            write_mask: !0,
            sfail: StencilOp::Keep,
            dpfail: StencilOp::Keep,
            dppass: StencilOp::Keep,
        }
    }
}

/// Blend factors (section 4.1.8, table 4.2), including GL 1.4's constant colour factors.
/// The discriminants index the pipeline's tables of specialised stages.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum BlendFactor {
    Zero = 0,
    One,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    ConstantColor,
    OneMinusConstantColor,
    ConstantAlpha,
    OneMinusConstantAlpha,
    SrcAlphaSaturate,
}

impl BlendFactor {
    /// Every factor, in discriminant order.
    pub const ALL: [BlendFactor; 15] = [
        BlendFactor::Zero,
        BlendFactor::One,
        BlendFactor::SrcColor,
        BlendFactor::OneMinusSrcColor,
        BlendFactor::DstColor,
        BlendFactor::OneMinusDstColor,
        BlendFactor::SrcAlpha,
        BlendFactor::OneMinusSrcAlpha,
        BlendFactor::DstAlpha,
        BlendFactor::OneMinusDstAlpha,
        BlendFactor::ConstantColor,
        BlendFactor::OneMinusConstantColor,
        BlendFactor::ConstantAlpha,
        BlendFactor::OneMinusConstantAlpha,
        BlendFactor::SrcAlphaSaturate,
    ];

    pub fn from_gl(e: u32) -> Option<BlendFactor> {
        BlendFactor::ALL.iter().copied().find(|f| f.to_gl() == e)
    }
    pub fn to_gl(self) -> u32 {
        match self {
            BlendFactor::Zero => gl::ZERO,
            BlendFactor::One => gl::ONE,
            BlendFactor::SrcColor => gl::SRC_COLOR,
            BlendFactor::OneMinusSrcColor => gl::ONE_MINUS_SRC_COLOR,
            BlendFactor::DstColor => gl::DST_COLOR,
            BlendFactor::OneMinusDstColor => gl::ONE_MINUS_DST_COLOR,
            BlendFactor::SrcAlpha => gl::SRC_ALPHA,
            BlendFactor::OneMinusSrcAlpha => gl::ONE_MINUS_SRC_ALPHA,
            BlendFactor::DstAlpha => gl::DST_ALPHA,
            BlendFactor::OneMinusDstAlpha => gl::ONE_MINUS_DST_ALPHA,
            BlendFactor::ConstantColor => gl::CONSTANT_COLOR,
            BlendFactor::OneMinusConstantColor => gl::ONE_MINUS_CONSTANT_COLOR,
            BlendFactor::ConstantAlpha => gl::CONSTANT_ALPHA,
            BlendFactor::OneMinusConstantAlpha => gl::ONE_MINUS_CONSTANT_ALPHA,
            BlendFactor::SrcAlphaSaturate => gl::SRC_ALPHA_SATURATE,
        }
    }
}

/// Blend equations (section 4.1.8, table 4.1). Min and Max ignore the factors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum BlendEquation {
    Add = 0,
    Subtract,
    ReverseSubtract,
    Min,
    Max,
}

impl BlendEquation {
    pub const ALL: [BlendEquation; 5] = [
        BlendEquation::Add,
        BlendEquation::Subtract,
        BlendEquation::ReverseSubtract,
        BlendEquation::Min,
        BlendEquation::Max,
    ];

    pub fn from_gl(e: u32) -> Option<BlendEquation> {
        BlendEquation::ALL.iter().copied().find(|q| q.to_gl() == e)
    }
    pub fn to_gl(self) -> u32 {
        match self {
            BlendEquation::Add => gl::FUNC_ADD,
            BlendEquation::Subtract => gl::FUNC_SUBTRACT,
            BlendEquation::ReverseSubtract => gl::FUNC_REVERSE_SUBTRACT,
            BlendEquation::Min => gl::MIN,
            BlendEquation::Max => gl::MAX,
        }
    }
}

/// Blending (section 4.1.8) with separate RGB and alpha functions (GL 1.4's glBlendFuncSeparate,
/// GL 2.0's glBlendEquationSeparate; GL 1.5 programs set both halves the same).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlendState {
    pub src_rgb: BlendFactor,
    pub dst_rgb: BlendFactor,
    pub src_alpha: BlendFactor,
    pub dst_alpha: BlendFactor,
    pub equation_rgb: BlendEquation,
    pub equation_alpha: BlendEquation,
    /// glBlendColor; clamped to [0, 1] for fixed-point colour buffers.
    pub color: Vec4,
}

impl Default for BlendState {
    fn default() -> Self {
        BlendState {
            src_rgb: BlendFactor::One,
            dst_rgb: BlendFactor::Zero,
            src_alpha: BlendFactor::One,
            dst_alpha: BlendFactor::Zero,
            equation_rgb: BlendEquation::Add,
            equation_alpha: BlendEquation::Add,
            color: Vec4::ZERO,
        }
    }
}

/// The sixteen logical operations (section 4.1.10, table 4.3); `s` is the fragment, `d` the
/// stored value. The discriminants are the low four bits of the GL tokens.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum LogicOp {
    Clear = 0,
    And,
    AndReverse,
    Copy,
    AndInverted,
    Noop,
    Xor,
    Or,
    Nor,
    Equiv,
    Invert,
    OrReverse,
    CopyInverted,
    OrInverted,
    Nand,
    Set,
}

impl LogicOp {
    pub const ALL: [LogicOp; 16] = [
        LogicOp::Clear,
        LogicOp::And,
        LogicOp::AndReverse,
        LogicOp::Copy,
        LogicOp::AndInverted,
        LogicOp::Noop,
        LogicOp::Xor,
        LogicOp::Or,
        LogicOp::Nor,
        LogicOp::Equiv,
        LogicOp::Invert,
        LogicOp::OrReverse,
        LogicOp::CopyInverted,
        LogicOp::OrInverted,
        LogicOp::Nand,
        LogicOp::Set,
    ];

    pub fn from_gl(e: u32) -> Option<LogicOp> {
        if (gl::CLEAR..=gl::SET).contains(&e) {
            Some(LogicOp::ALL[(e - gl::CLEAR) as usize])
        } else {
            None
        }
    }
    pub fn to_gl(self) -> u32 {
        gl::CLEAR + self as u32
    }
}

/// Everything the per-fragment stage needs for one draw (sections 4.1 and 4.2.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentOpsState {
    /// glAlphaFunc when GL_ALPHA_TEST is enabled: the function and the reference value
    /// (clamped to [0, 1] when used).
    pub alpha_test: Option<(CompareFunc, f32)>,
    /// The stencil test when GL_STENCIL_TEST is enabled. `None`: the stencil buffer is untouched.
    pub stencil: Option<StencilState>,
    /// glDepthFunc when GL_DEPTH_TEST is enabled. `None`: the test passes and depth is not written.
    pub depth_test: Option<CompareFunc>,
    /// glDepthMask.
    pub depth_write: bool,
    /// Blending when GL_BLEND is enabled (bypassed while a logic op is enabled, section 4.1.10).
    pub blend: Option<BlendState>,
    /// glLogicOp when GL_COLOR_LOGIC_OP is enabled (no effect on floating-point colour buffers).
    pub logic_op: Option<LogicOp>,
    /// glColorMask: red, green, blue, alpha.
    pub color_mask: [bool; 4],
    /// Whether fragment colours are clamped to [0, 1] on a floating-point colour buffer
    /// (GL_CLAMP_FRAGMENT_COLOR; OSMesaColorClamp). Fixed-point buffers always clamp.
    /// GL 1.5 always clamps, so the default is true; Mesa's OSMesa default (FIXED_ONLY) is false.
    pub clamp_color: bool,
    /// Whether the pipeline counts the fragments that pass every test (a SAMPLES_PASSED query
    /// is active, section 4.1.6A): [`crate::FragmentPipeline::take_samples_passed`] reads them.
    pub count_samples: bool,
}

impl Default for FragmentOpsState {
    fn default() -> Self {
        FragmentOpsState {
            alpha_test: None,
            stencil: None,
            depth_test: None,
            depth_write: true,
            blend: None,
            logic_op: None,
            color_mask: [true; 4],
            clamp_color: true,
            count_samples: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn enums_round_trip_through_gl_tokens() {
        for f in BlendFactor::ALL {
            assert_eq!(BlendFactor::from_gl(f.to_gl()), Some(f));
        }
        for q in BlendEquation::ALL {
            assert_eq!(BlendEquation::from_gl(q.to_gl()), Some(q));
        }
        for op in LogicOp::ALL {
            assert_eq!(LogicOp::from_gl(op.to_gl()), Some(op));
        }
        assert_eq!(LogicOp::from_gl(gl::XOR), Some(LogicOp::Xor));
        assert_eq!(LogicOp::from_gl(gl::SET + 1), None);
        assert_eq!(StencilOp::from_gl(gl::INCR_WRAP), Some(StencilOp::IncrWrap));
        assert_eq!(StencilOp::from_gl(gl::NEVER), None);
        assert_eq!(BlendFactor::from_gl(gl::ONE_MINUS_CONSTANT_ALPHA), Some(BlendFactor::OneMinusConstantAlpha));
    }
}
