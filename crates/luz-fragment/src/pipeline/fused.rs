//! Whole-fragment kernels for the common draws: one loop that takes each fragment of the batch
//! from its depth test to its colour write before the next one, specialised by pixel format,
//! depth code and colour operation, so nothing in the loop reads GL state or dispatches on the
//! format.
//!
//! In: a batch and a band; the pipeline picks a kernel ([`pick`]) only when the state is one of
//! these shapes: no alpha test (or ALWAYS), no stencil test (or no stencil buffer), a
//! fixed-point colour buffer, every colour channel written, no logic op but COPY, and either no
//! blending, or blending with the same factors for RGB and alpha and FUNC_ADD, for one of the
//! factor pairs of [`Mode`]. Out: the same bits as the staged path and
//! [`crate::process_reference`] (the sweep in the tests reaches every kernel).
//! Invariants: fragments keep their order, so a pixel hit twice in a batch blends against what
//! the earlier fragment wrote without cutting the batch into runs; colours are not clamped
//! first because the conversion to n bits clamps (NaN to 0) exactly as clamping would;
//! fragments outside the band are dropped. Spec: OpenGL 1.5 sections 4.1.6, 4.1.8, 4.2.2.
//!
//! Why (measured by `pipeline_speed`, see the pipeline's header): the staged path copies the
//! batch into its scratch arrays and walks it once per stage; for depth-tested opaque or
//! alpha-blended spans that bookkeeping is most of the cost.

use super::{compare_code, Consts};
use crate::format::{unorm_from_f32, ColorFormat, Pixel, Rgb565, Rgb8, Rgba16, Rgba8};
use crate::framebuffer::depth_to_fixed;
use crate::ops::{blend_channel_unorm, factor_alpha_unorm, factor_rgb_unorm, mul_unorm8};
use crate::state::{BlendEquation, BlendFactor, FragmentOpsState, LogicOp};
use crate::view::FramebufferView;
use crate::{FragmentBatch, BATCH};
use luz_core::CompareFunc;

/// A kernel: the whole per-fragment work for one batch on one band; returns how many fragments
/// passed the depth test (all that reach it pass every other test), for occlusion queries.
pub(super) type Kernel = fn(&Consts, &mut FramebufferView, &FragmentBatch) -> usize;

/// The colour operations with a kernel: a plain write, or FUNC_ADD blending with one
/// (source, destination) factor pair for all four channels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub(super) enum Mode {
    Write = 0,
    /// SRC_ALPHA, ONE_MINUS_SRC_ALPHA: "over".
    Over,
    /// ONE, ONE: additive.
    Add,
    /// ONE, ONE_MINUS_SRC_ALPHA: premultiplied over.
    PremultipliedOver,
}

impl Mode {
    const BLENDS: [(BlendFactor, BlendFactor, Mode); 3] = [
        (BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, Mode::Over),
        (BlendFactor::One, BlendFactor::One, Mode::Add),
        (BlendFactor::One, BlendFactor::OneMinusSrcAlpha, Mode::PremultipliedOver),
    ];

    /// The factors of a blending mode.
    fn factors(self) -> (BlendFactor, BlendFactor) {
        match self {
            Mode::Write => (BlendFactor::One, BlendFactor::Zero),
            Mode::Over => (BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha),
            Mode::Add => (BlendFactor::One, BlendFactor::One),
            Mode::PremultipliedOver => (BlendFactor::One, BlendFactor::OneMinusSrcAlpha),
        }
    }
}

/// The kernels of mode `$m` and depth code `$d` by [`ColorFormat`] discriminant (none for
/// float buffers); only the common depth codes have kernels: LESS, EQUAL, LEQUAL and ALWAYS
/// with and without depth writes, and no depth test.
macro_rules! kernels_for_mode {
    ($m:literal, $d:expr) => {
        match $d {
            1 => kernels_for!($m, 1),
            2 => kernels_for!($m, 2),
            3 => kernels_for!($m, 3),
            7 => kernels_for!($m, 7),
            9 => kernels_for!($m, 9),
            10 => kernels_for!($m, 10),
            11 => kernels_for!($m, 11),
            15 => kernels_for!($m, 15),
            16 => kernels_for!($m, 16),
            _ => [None; 5],
        }
    };
}
macro_rules! kernels_for {
    ($m:literal, $d:literal) => {
        [
            Some(kernel::<Rgba8, $d, $m> as Kernel),
            Some(kernel::<Rgb8, $d, $m> as Kernel),
            Some(kernel::<Rgb565, $d, $m> as Kernel),
            Some(kernel::<Rgba16, $d, $m> as Kernel),
            None,
        ]
    };
}
/// The kernel for `s` on a target of `fmt`, `depth_bits` (0: none) and a stencil buffer or
/// not, if the state has one of the shapes in the module header.
pub(super) fn pick(
    s: &FragmentOpsState,
    fmt: ColorFormat,
    depth_bits: u32,
    has_stencil: bool,
) -> Option<(Mode, Kernel)> {
    if fmt.is_float() {
        return None;
    }
    if matches!(s.alpha_test, Some((f, _)) if f != CompareFunc::Always) || (s.stencil.is_some() && has_stencil) {
        return None;
    }
    let m = s.color_mask;
    if !(m[0] && m[1] && m[2] && (m[3] || !fmt.has_alpha())) {
        return None;
    }
    let mode = match (s.logic_op, s.blend) {
        (Some(LogicOp::Copy), _) | (None, None) => Mode::Write,
        (Some(_), _) => return None,
        (None, Some(b)) => {
            let shared = b.src_rgb == b.src_alpha
                && b.dst_rgb == b.dst_alpha
                && b.equation_rgb == BlendEquation::Add
                && b.equation_alpha == BlendEquation::Add;
            if !shared {
                return None;
            }
            if (b.src_rgb, b.dst_rgb) == Mode::Write.factors() {
                Mode::Write
            } else {
                Mode::BLENDS.iter().find(|(sf, df, _)| (*sf, *df) == (b.src_rgb, b.dst_rgb))?.2
            }
        }
    };
    let depth = match s.depth_test {
        Some(f) if depth_bits > 0 => super::compare_index(f) + if s.depth_write { 0 } else { 8 },
        _ => 16,
    };
    let kernels: [Option<Kernel>; 5] = match (mode, depth) {
        (Mode::Write, d) => kernels_for_mode!(0, d),
        (Mode::Over, d) => kernels_for_mode!(1, d),
        (Mode::Add, d) => kernels_for_mode!(2, d),
        (Mode::PremultipliedOver, d) => kernels_for_mode!(3, d),
    };
    Some((mode, kernels[fmt as usize]?))
}

/// Every fragment of `b` in order: depth code `D` (as the staged depth stage: func, + 8 without
/// depth writes, 16 without a depth test), then colour mode `M` ([`Mode`] discriminant).
fn kernel<P: Pixel, const D: u8, const M: u8>(_: &Consts, v: &mut FramebufferView, b: &FragmentBatch) -> usize {
    let (width, y0, y1) = (v.width, v.y0, v.y1);
    let bits = v.depth_bits;
    let color = &mut *v.color;
    let mut depth = v.depth.as_deref_mut();
    let mode = [Mode::Write, Mode::Over, Mode::Add, Mode::PremultipliedOver][M as usize];
    let (sf, df) = mode.factors();
    let one = (1u32 << P::BLEND_BITS) - 1;
    let mut passed = 0;
    for i in 0..b.len.min(BATCH) {
        let (x, y) = (b.x[i], b.y[i]);
        if x < 0 || y < 0 || x as u32 >= width || (y as u32) < y0 || y as u32 >= y1 {
            continue;
        }
        let idx = (y as u32 - y0) as usize * width as usize + x as usize;
        if D != 16 {
            let Some(db) = depth.as_deref_mut() else { return passed };
            let Some(stored) = db.get_mut(idx) else { return passed };
            let z = depth_to_fixed(b.z[i], bits);
            if !compare_code(D, z, *stored) {
                continue;
            }
            if D < 8 {
                *stored = z;
            }
        }
        passed += 1;
        let Some(px) = color.get_mut(idx * P::BPP..) else { return passed };
        if mode == Mode::Write {
            P::store_raw(px, P::encode(b.color[i]));
        } else {
            let src = b.color[i].map(|c| unorm_from_f32(c, P::BLEND_BITS));
            let dst = P::widen(P::load_raw(px));
            let fs = factor_rgb_unorm(sf, src, dst, [0; 4], one);
            let fd = factor_rgb_unorm(df, src, dst, [0; 4], one);
            let (fsa, fda) =
                (factor_alpha_unorm(sf, src, dst, [0; 4], one), factor_alpha_unorm(df, src, dst, [0; 4], one));
            let fs = [fs[0], fs[1], fs[2], fsa];
            let fd = [fd[0], fd[1], fd[2], fda];
            let out: [u32; 4] = if P::BLEND_BITS == 8 {
                core::array::from_fn(|c| (mul_unorm8(src[c], fs[c]) + mul_unorm8(dst[c], fd[c])).min(255))
            } else {
                core::array::from_fn(|c| {
                    blend_channel_unorm(BlendEquation::Add, src[c], fs[c], dst[c], fd[c], P::BLEND_BITS)
                })
            };
            P::store_raw(px, P::narrow(out));
        }
    }
    passed
}
