//! Tests of the per-fragment operations: hand-worked values through both [`process`] and
//! [`process_reference`], and a sweep showing the two agree on random states and batches.
//! A failing sweep case prints its seed; rerun with that seed in `sweep_case` to reproduce.

use super::*;
use crate::format::ColorFormat;
use crate::state::{BlendState, StencilState};
use crate::{process_reference, Framebuffer};
use luz_core::{CompareFunc, Vec4};

const SRC: [f32; 4] = [0.8, 0.6, 0.4, 0.75];
/// The destination as Rgba8 bytes: (0.2, 0.4, 0.6, 0.4).
const DST8: [u8; 4] = [51, 102, 153, 102];
const K: [f32; 4] = [0.1, 0.2, 0.3, 0.25];

fn one_fragment(x: i32, y: i32, z: f32, c: [f32; 4]) -> FragmentBatch {
    let mut b = FragmentBatch::new();
    b.push(x, y, z, c);
    b
}

/// Runs `batch` through both implementations on copies of `fb`, checks they agree, and
/// returns the result.
fn run(s: &FragmentOpsState, fb: &Framebuffer, batch: &FragmentBatch) -> Framebuffer {
    let mut a = fb.clone();
    let mut b = fb.clone();
    let p = FragmentPipeline::new(s, fb);
    process(&p, &mut a, batch);
    let passed = process_reference(s, &mut b, batch);
    assert_eq!(p.take_samples_passed(), if s.count_samples { passed } else { 0 }, "samples passed for {s:?}");
    assert_eq!(a.color.data, b.color.data, "colour: pipeline vs reference for {s:?}");
    assert_eq!(a.depth.as_ref().map(|d| d.data.clone()), b.depth.as_ref().map(|d| d.data.clone()), "depth");
    assert_eq!(a.stencil.as_ref().map(|d| d.data.clone()), b.stencil.as_ref().map(|d| d.data.clone()), "stencil");
    a
}

fn fb8(format: ColorFormat) -> Framebuffer {
    let mut fb = Framebuffer::new(2, 2, format, 24, 8, 0).unwrap();
    let dst = DST8.map(|v| v as f32 / 255.0);
    for i in 0..4 {
        fb.set_raw(i, format.encode(dst));
    }
    fb
}

fn blend_state(sr: BlendFactor, dr: BlendFactor, sa: BlendFactor, da: BlendFactor, er: BlendEquation, ea: BlendEquation) -> FragmentOpsState {
    FragmentOpsState {
        blend: Some(BlendState {
            src_rgb: sr,
            dst_rgb: dr,
            src_alpha: sa,
            dst_alpha: da,
            equation_rgb: er,
            equation_alpha: ea,
            color: Vec4::from_array(K),
        }),
        ..Default::default()
    }
}

fn blend(sf: BlendFactor, df: BlendFactor, eq: BlendEquation) -> FragmentOpsState {
    blend_state(sf, df, sf, df, eq, eq)
}

fn pixel8(fb: &Framebuffer, i: usize) -> [u8; 4] {
    let r = fb.raw_at(i);
    r.map(|v| v as u8)
}

/// Each factor's (R, G, B, A) for SRC, the destination (0.2, 0.4, 0.6, 0.4) and K, by hand.
fn factor_table() -> [(BlendFactor, [f64; 4]); 15] {
    use BlendFactor::*;
    [
        (Zero, [0.0, 0.0, 0.0, 0.0]),
        (One, [1.0, 1.0, 1.0, 1.0]),
        (SrcColor, [0.8, 0.6, 0.4, 0.75]),
        (OneMinusSrcColor, [0.2, 0.4, 0.6, 0.25]),
        (DstColor, [0.2, 0.4, 0.6, 0.4]),
        (OneMinusDstColor, [0.8, 0.6, 0.4, 0.6]),
        (SrcAlpha, [0.75, 0.75, 0.75, 0.75]),
        (OneMinusSrcAlpha, [0.25, 0.25, 0.25, 0.25]),
        (DstAlpha, [0.4, 0.4, 0.4, 0.4]),
        (OneMinusDstAlpha, [0.6, 0.6, 0.6, 0.6]),
        (ConstantColor, [0.1, 0.2, 0.3, 0.25]),
        (OneMinusConstantColor, [0.9, 0.8, 0.7, 0.75]),
        (ConstantAlpha, [0.25, 0.25, 0.25, 0.25]),
        (OneMinusConstantAlpha, [0.75, 0.75, 0.75, 0.75]),
        (SrcAlphaSaturate, [0.6, 0.6, 0.6, 1.0]), // min(0.75, 1 - 0.4)
    ]
}

/// The same factors on 8-bit integers: SRC = (204, 153, 102, 191), the destination
/// (51, 102, 153, 102), K = (26, 51, 76, 64): in f32, 0.1 * 255 lands just above 25.5 and
/// rounds up, 0.3 * 255 lands exactly on 76.5 and rounds to even.
fn factor_table_8() -> [(BlendFactor, [u32; 4]); 15] {
    use BlendFactor::*;
    [
        (Zero, [0, 0, 0, 0]),
        (One, [255, 255, 255, 255]),
        (SrcColor, [204, 153, 102, 191]),
        (OneMinusSrcColor, [51, 102, 153, 64]),
        (DstColor, [51, 102, 153, 102]),
        (OneMinusDstColor, [204, 153, 102, 153]),
        (SrcAlpha, [191, 191, 191, 191]),
        (OneMinusSrcAlpha, [64, 64, 64, 64]),
        (DstAlpha, [102, 102, 102, 102]),
        (OneMinusDstAlpha, [153, 153, 153, 153]),
        (ConstantColor, [26, 51, 76, 64]),
        (OneMinusConstantColor, [229, 204, 179, 191]),
        (ConstantAlpha, [64, 64, 64, 64]),
        (OneMinusConstantAlpha, [191, 191, 191, 191]),
        (SrcAlphaSaturate, [153, 153, 153, 255]), // min(191, 255 - 102)
    ]
}

#[test]
fn every_blend_factor_as_source_and_destination_rgba8() {
    let src8 = [204u32, 153, 102, 191];
    let fb = fb8(ColorFormat::Rgba8);
    let batch = one_fragment(1, 0, 0.5, SRC);
    for (f, want) in factor_table_8() {
        let as_src = run(&blend(f, BlendFactor::Zero, BlendEquation::Add), &fb, &batch);
        let as_dst = run(&blend(BlendFactor::Zero, f, BlendEquation::Add), &fb, &batch);
        // Each term is x * factor / 255 rounded; none of these products is near a tie.
        let term = |x: u32, k: u32| ((x * k) as f64 / 255.0).round() as u8;
        let exp_src: [u8; 4] = core::array::from_fn(|c| term(src8[c], want[c]));
        let exp_dst: [u8; 4] = core::array::from_fn(|c| term(DST8[c] as u32, want[c]));
        assert_eq!(pixel8(&as_src, 1), exp_src, "{f:?} as source");
        assert_eq!(pixel8(&as_dst, 1), exp_dst, "{f:?} as destination");
        assert_eq!(pixel8(&as_src, 0), DST8, "other pixels untouched");
    }
}

#[test]
fn every_blend_factor_as_source_and_destination_float() {
    let dst = [0.2, 0.4, 0.6, 0.4];
    let fb = fb8(ColorFormat::RgbaF32);
    let batch = one_fragment(1, 0, 0.5, SRC);
    for (f, want) in factor_table() {
        let as_src = run(&blend(f, BlendFactor::Zero, BlendEquation::Add), &fb, &batch);
        let as_dst = run(&blend(BlendFactor::Zero, f, BlendEquation::Add), &fb, &batch);
        let got_s = as_src.color_at(1);
        let got_d = as_dst.color_at(1);
        for c in 0..4 {
            let (es, ed) = (SRC[c] as f64 * want[c], dst[c] * want[c]);
            assert!((got_s[c] as f64 - es).abs() < 1e-6, "{f:?} src ch {c}: {got_s:?}");
            assert!((got_d[c] as f64 - ed).abs() < 1e-6, "{f:?} dst ch {c}: {got_d:?}");
        }
    }
}

#[test]
fn rgb565_and_16_bit_blend_in_integers() {
    use BlendFactor::*;
    // 5-6-5: the destination (6, 25, 19) widens to (49, 101, 156); the source to (204, 153,
    // 102, 191). Over: 204*191/255 = 152.8 → 153 plus 49*64/255 = 12.3 → 12: 165 >> 3 = 20;
    // 153*191/255 = 114.6 → 115 plus 101*64/255 = 25.3 → 25: 140 >> 2 = 35;
    // 102*191/255 = 76.4 → 76 plus 156*64/255 = 39.2 → 39: 115 >> 3 = 14.
    let mut fb = Framebuffer::new(1, 1, ColorFormat::Rgb565, 0, 0, 0).unwrap();
    fb.set_raw(0, [6, 25, 19, 0]);
    let out = run(&blend(SrcAlpha, OneMinusSrcAlpha, BlendEquation::Add), &fb, &one_fragment(0, 0, 0.5, SRC));
    assert_eq!(out.raw_at(0), [20, 35, 14, 0]);
    // 16 bits: 0.5 → 32768, 0.25 → 16384; ONE, ONE adds; DST_COLOR, ZERO multiplies:
    // 32768 * 16384 / 65535 = 8192.1 → 8192.
    let mut fb = Framebuffer::new(1, 1, ColorFormat::Rgba16, 0, 0, 0).unwrap();
    fb.set_raw(0, [16384, 65535, 0, 32768]);
    let c = [0.5, 0.5, 0.5, 0.5];
    let out = run(&blend(One, One, BlendEquation::Add), &fb, &one_fragment(0, 0, 0.5, c));
    assert_eq!(out.raw_at(0), [49152, 65535, 32768, 65535]);
    let out = run(&blend(DstColor, Zero, BlendEquation::Add), &fb, &one_fragment(0, 0, 0.5, c));
    assert_eq!(out.raw_at(0), [8192, 32768, 0, 16384]);
}

#[test]
fn every_blend_equation_rgba8() {
    use BlendEquation::*;
    let fb = fb8(ColorFormat::Rgba8);
    let batch = one_fragment(0, 1, 0.5, SRC);
    let cases = [
        (Add, [255, 255, 255, 255]),         // (1.0, 1.0, 1.0, 1.15) clamped
        (Subtract, [153, 51, 0, 89]),        // (0.6, 0.2, -0.2, 0.35)
        (ReverseSubtract, [0, 0, 51, 0]),    // (-0.6, -0.2, 0.2, -0.35)
        (Min, [51, 102, 102, 102]),          // factors ignored
        (Max, [204, 153, 153, 191]),         // 0.75 * 255 = 191.25
    ];
    for (eq, want) in cases {
        let out = run(&blend(BlendFactor::One, BlendFactor::One, eq), &fb, &batch);
        assert_eq!(pixel8(&out, 2), want, "{eq:?}");
        // Min and Max ignore the factors even when they are zero.
        if matches!(eq, Min | Max) {
            let out = run(&blend(BlendFactor::Zero, BlendFactor::Zero, eq), &fb, &batch);
            assert_eq!(pixel8(&out, 2), want, "{eq:?} with zero factors");
        }
    }
}

#[test]
fn every_blend_equation_float_keeps_range() {
    use BlendEquation::*;
    let fb = fb8(ColorFormat::RgbaF32);
    let batch = one_fragment(0, 0, 0.5, SRC);
    let cases = [
        (Add, [1.0, 1.0, 1.0, 1.15]),
        (Subtract, [0.6, 0.2, -0.2, 0.35]),
        (ReverseSubtract, [-0.6, -0.2, 0.2, -0.35]),
        (Min, [0.2, 0.4, 0.4, 0.4]),
        (Max, [0.8, 0.6, 0.6, 0.75]),
    ];
    for (eq, want) in cases {
        let out = run(&blend(BlendFactor::One, BlendFactor::One, eq), &fb, &batch);
        let got = out.color_at(0);
        for c in 0..4 {
            assert!((got[c] - want[c]).abs() < 1e-6, "{eq:?} {got:?}");
        }
    }
}

#[test]
fn classic_blends_by_hand() {
    use BlendFactor::*;
    let fb = fb8(ColorFormat::Rgba8);
    let batch = one_fragment(1, 1, 0.5, SRC);
    // Over on 8-bit integers: source (204, 153, 102, 191), factors 191 and 64:
    // 204*191/255 = 152.8 → 153 + 51*64/255 = 12.8 → 13: 166; 114.6 → 115 + 25.6 → 26: 141;
    // 76.4 → 76 + 38.4 → 38: 114; 143.1 → 143 + 25.6 → 26: 169.
    let out = run(&blend(SrcAlpha, OneMinusSrcAlpha, BlendEquation::Add), &fb, &batch);
    assert_eq!(pixel8(&out, 3), [166, 141, 114, 169]);
    // SRC_ALPHA_SATURATE, ONE: f = min(191, 255 - 102) = 153: 122.4 → 122 + 51 = 173;
    // 91.8 → 92 + 102 = 194; 61.2 → 61 + 153 = 214; alpha 191 + 102 → 255.
    let out = run(&blend(SrcAlphaSaturate, One, BlendEquation::Add), &fb, &batch);
    assert_eq!(pixel8(&out, 3), [173, 194, 214, 255]);
    // Constant colour K = (26, 51, 76, 64): 20.8 → 21 + 51*229/255 = 45.8 → 46: 67;
    // 30.6 → 31 + 81.6 → 82: 113; 30.4 → 30 + 153*179/255 = 107.4 → 107: 137;
    // 47.9 → 48 + 76.4 → 76: 124.
    let out = run(&blend(ConstantColor, OneMinusConstantColor, BlendEquation::Add), &fb, &batch);
    assert_eq!(pixel8(&out, 3), [67, 113, 137, 124]);
    // Separate functions: RGB replaced, alpha kept.
    let s = blend_state(One, Zero, Zero, One, BlendEquation::Add, BlendEquation::Add);
    assert_eq!(pixel8(&run(&s, &fb, &batch), 3), [204, 153, 102, 102]);
    // An out-of-range constant is clamped on a fixed-point buffer: K alpha 2 → 1.
    let mut s = blend(ConstantAlpha, Zero, BlendEquation::Add);
    s.blend.as_mut().unwrap().color = Vec4::new(0.0, 0.0, 0.0, 2.0);
    assert_eq!(pixel8(&run(&s, &fb, &batch), 3), [204, 153, 102, 191]);
    // Unclamped input colours are clamped before blending: (2, -1, 0.4, 0.75) over gives
    // 191 + 13 = 204; 0 + 26; 76 + 38 = 114; 143 + 26 = 169.
    let batch2 = one_fragment(1, 1, 0.5, [2.0, -1.0, 0.4, 0.75]);
    let out = run(&blend(SrcAlpha, OneMinusSrcAlpha, BlendEquation::Add), &fb, &batch2);
    assert_eq!(pixel8(&out, 3), [204, 26, 114, 169]);
}

#[test]
fn rgb8_destination_alpha_is_one() {
    use BlendFactor::*;
    let fb = fb8(ColorFormat::Rgb8);
    let batch = one_fragment(0, 0, 0.5, SRC);
    let out = run(&blend(DstAlpha, OneMinusDstAlpha, BlendEquation::Add), &fb, &batch);
    assert_eq!(&out.color.data[0..3], &[204, 153, 102]);
    // SRC_ALPHA_SATURATE with destination alpha 1: f = 0, so only the destination remains.
    let out = run(&blend(SrcAlphaSaturate, One, BlendEquation::Add), &fb, &batch);
    assert_eq!(&out.color.data[0..3], &[51, 102, 153]);
    assert_eq!(out.color_at(0)[3], 1.0);
}

#[test]
fn logic_ops_on_stored_integers() {
    let fb = fb8(ColorFormat::Rgba8);
    let batch = one_fragment(0, 0, 0.5, SRC); // encodes to (204, 153, 102, 191)
    let s = |op| FragmentOpsState { logic_op: Some(op), ..Default::default() };
    // 204 ^ 51 = 255, 153 ^ 102 = 255, 102 ^ 153 = 255, 191 ^ 102 = 217.
    assert_eq!(pixel8(&run(&s(LogicOp::Xor), &fb, &batch), 0), [255, 255, 255, 217]);
    // 204 & 51 = 0, 153 & 102 = 0, 102 & 153 = 0, 191 & 102 = 38.
    assert_eq!(pixel8(&run(&s(LogicOp::And), &fb, &batch), 0), [0, 0, 0, 38]);
    assert_eq!(pixel8(&run(&s(LogicOp::Invert), &fb, &batch), 0), [204, 153, 102, 153]);
    assert_eq!(pixel8(&run(&s(LogicOp::Noop), &fb, &batch), 0), DST8);
    assert_eq!(pixel8(&run(&s(LogicOp::Set), &fb, &batch), 0), [255; 4]);
    assert_eq!(pixel8(&run(&s(LogicOp::CopyInverted), &fb, &batch), 0), [51, 102, 153, 64]);
    for op in LogicOp::ALL {
        let out = run(&s(op), &fb, &batch);
        let want: [u8; 4] = core::array::from_fn(|c| {
            (crate::ops::logic_op(op, [204, 153, 102, 191][c], DST8[c] as u32) & 0xff) as u8
        });
        assert_eq!(pixel8(&out, 0), want, "{op:?}");
    }
    // A logic op bypasses blending.
    let mut both = blend(BlendFactor::Zero, BlendFactor::Zero, BlendEquation::Add);
    both.logic_op = Some(LogicOp::Copy);
    assert_eq!(pixel8(&run(&both, &fb, &batch), 0), [204, 153, 102, 191]);
    // On 5-6-5 the result is masked to each channel's bits: SET gives 0xffff.
    let fb565 = fb8(ColorFormat::Rgb565);
    let out = run(&s(LogicOp::Set), &fb565, &batch);
    assert_eq!(u16::from_ne_bytes([out.color.data[0], out.color.data[1]]), 0xffff);
    // On a float buffer the logic op does nothing and blending stays bypassed: a plain write.
    let fbf = fb8(ColorFormat::RgbaF32);
    let mut xor_blend = blend(BlendFactor::Zero, BlendFactor::One, BlendEquation::Add);
    xor_blend.logic_op = Some(LogicOp::Xor);
    assert_eq!(run(&xor_blend, &fbf, &batch).color_at(0), SRC);
}

#[test]
fn color_mask_per_channel() {
    let fb = fb8(ColorFormat::Rgba8);
    let batch = one_fragment(0, 0, 0.5, SRC);
    let s = FragmentOpsState { color_mask: [true, false, true, false], ..Default::default() };
    assert_eq!(pixel8(&run(&s, &fb, &batch), 0), [204, 102, 102, 102]);
    let s = FragmentOpsState { color_mask: [false; 4], ..Default::default() };
    assert_eq!(pixel8(&run(&s, &fb, &batch), 0), DST8);
    let mut s = blend(BlendFactor::One, BlendFactor::One, BlendEquation::Add);
    s.color_mask = [false, false, false, true];
    assert_eq!(pixel8(&run(&s, &fb, &batch), 0), [51, 102, 153, 255]);
}

#[test]
fn every_depth_function_and_the_depth_mask() {
    let funcs = [
        (CompareFunc::Never, [false, false, false]),
        (CompareFunc::Less, [true, false, false]),
        (CompareFunc::Equal, [false, true, false]),
        (CompareFunc::Lequal, [true, true, false]),
        (CompareFunc::Greater, [false, false, true]),
        (CompareFunc::Notequal, [true, false, true]),
        (CompareFunc::Gequal, [false, true, true]),
        (CompareFunc::Always, [true, true, true]),
    ];
    for bits in [16, 24, 32] {
        let mut fb = Framebuffer::new(1, 1, ColorFormat::Rgba8, bits, 0, 0).unwrap();
        fb.depth.as_mut().unwrap().data[0] = crate::depth_to_fixed(0.5, fb.bits().depth);
        for (func, want) in funcs {
            for (k, z) in [0.25f32, 0.5, 0.75].into_iter().enumerate() {
                for write in [true, false] {
                    let s = FragmentOpsState { depth_test: Some(func), depth_write: write, ..Default::default() };
                    let out = run(&s, &fb, &one_fragment(0, 0, z, [1.0; 4]));
                    let pass = want[k];
                    assert_eq!(out.color.data[0], if pass { 255 } else { 0 }, "{func:?} z {z} bits {bits}");
                    let stored = out.depth.as_ref().unwrap().data[0];
                    let expect = if pass && write { crate::depth_to_fixed(z, bits) } else { crate::depth_to_fixed(0.5, bits) };
                    assert_eq!(stored, expect, "{func:?} z {z} write {write} bits {bits}");
                }
            }
        }
    }
    // Depth test disabled: nothing written to depth even with the mask on; no depth buffer:
    // the test passes.
    let mut fb = Framebuffer::new(1, 1, ColorFormat::Rgba8, 24, 0, 0).unwrap();
    fb.depth.as_mut().unwrap().data[0] = 7;
    let out = run(&FragmentOpsState::default(), &fb, &one_fragment(0, 0, 0.9, [1.0; 4]));
    assert_eq!(out.depth.as_ref().unwrap().data[0], 7);
    let fb = Framebuffer::new(1, 1, ColorFormat::Rgba8, 0, 0, 0).unwrap();
    let s = FragmentOpsState { depth_test: Some(CompareFunc::Never), ..Default::default() };
    assert_eq!(run(&s, &fb, &one_fragment(0, 0, 0.9, [1.0; 4])).color.data[0], 255);
}

fn stencil_fb(stored: u8, stored_z: f32) -> Framebuffer {
    let mut fb = Framebuffer::new(1, 1, ColorFormat::Rgba8, 24, 8, 0).unwrap();
    fb.stencil.as_mut().unwrap().data[0] = stored;
    fb.depth.as_mut().unwrap().data[0] = crate::depth_to_fixed(stored_z, 24);
    fb
}

#[test]
fn stencil_test_masks_and_actions() {
    use StencilOp::*;
    let st = StencilState {
        func: CompareFunc::Equal,
        reference: 0x35,
        value_mask: 0x0f,
        write_mask: 0xff,
        sfail: Invert,
        dpfail: Incr,
        dppass: Replace,
    };
    let depth = FragmentOpsState { stencil: Some(st), depth_test: Some(CompareFunc::Less), ..Default::default() };
    // Stored 0xa5: (0x35 & 0x0f) == (0xa5 & 0x0f) passes; depth 0.25 < 0.5 passes → Replace.
    let out = run(&depth, &stencil_fb(0xa5, 0.5), &one_fragment(0, 0, 0.25, [1.0; 4]));
    assert_eq!((out.stencil.as_ref().unwrap().data[0], out.color.data[0]), (0x35, 255));
    // Depth fails → Incr, no colour.
    let out = run(&depth, &stencil_fb(0xa5, 0.5), &one_fragment(0, 0, 0.75, [1.0; 4]));
    assert_eq!((out.stencil.as_ref().unwrap().data[0], out.color.data[0]), (0xa6, 0));
    assert_eq!(out.depth.as_ref().unwrap().data[0], crate::depth_to_fixed(0.5, 24));
    // Stencil fails (0x36 & 0x0f != 5) → Invert, depth untouched even though it would pass.
    let out = run(&depth, &stencil_fb(0x36, 0.5), &one_fragment(0, 0, 0.25, [1.0; 4]));
    assert_eq!((out.stencil.as_ref().unwrap().data[0], out.color.data[0]), (0xc9, 0));
    assert_eq!(out.depth.as_ref().unwrap().data[0], crate::depth_to_fixed(0.5, 24));
    // The write mask limits the change: Invert through 0xf0 on 0x36 → 0xc6.
    let mut masked = depth;
    masked.stencil.as_mut().unwrap().write_mask = 0xf0;
    let out = run(&masked, &stencil_fb(0x36, 0.5), &one_fragment(0, 0, 0.25, [1.0; 4]));
    assert_eq!(out.stencil.as_ref().unwrap().data[0], 0xc6);
    // Without a depth test the pass action applies; the reference clamps to 255.
    let mut no_depth = depth;
    no_depth.depth_test = None;
    no_depth.stencil = Some(StencilState { func: CompareFunc::Always, reference: 999, dppass: Replace, ..st });
    let out = run(&no_depth, &stencil_fb(0, 0.5), &one_fragment(0, 0, 0.75, [1.0; 4]));
    assert_eq!(out.stencil.as_ref().unwrap().data[0], 255);
    // Every action through dppass, including the wraps, on stored 0 and 255.
    let cases = [
        (Keep, 0, 255),
        (Zero, 0, 0),
        (Replace, 0x35, 0x35),
        (Incr, 1, 255),
        (Decr, 0, 254),
        (Invert, 255, 0),
        (IncrWrap, 1, 0),
        (DecrWrap, 255, 254),
    ];
    for (op, from0, from255) in cases {
        let s = FragmentOpsState {
            stencil: Some(StencilState { func: CompareFunc::Always, dppass: op, ..st }),
            ..Default::default()
        };
        for (stored, want) in [(0u8, from0), (255, from255)] {
            let out = run(&s, &stencil_fb(stored, 0.5), &one_fragment(0, 0, 0.5, [1.0; 4]));
            assert_eq!(out.stencil.as_ref().unwrap().data[0], want, "{op:?} on {stored}");
        }
    }
    // Stencil test disabled: the buffer is untouched whatever the state says.
    let off = FragmentOpsState { stencil: None, ..Default::default() };
    let out = run(&off, &stencil_fb(9, 0.5), &one_fragment(0, 0, 0.5, [1.0; 4]));
    assert_eq!(out.stencil.as_ref().unwrap().data[0], 9);
}

#[test]
fn alpha_test_comes_before_stencil() {
    let st = StencilState { func: CompareFunc::Always, dppass: StencilOp::Zero, sfail: StencilOp::Zero, ..Default::default() };
    let s = FragmentOpsState {
        alpha_test: Some((CompareFunc::Greater, 0.5)),
        stencil: Some(st),
        ..Default::default()
    };
    let out = run(&s, &stencil_fb(9, 0.5), &one_fragment(0, 0, 0.5, [1.0, 1.0, 1.0, 0.5]));
    assert_eq!((out.stencil.as_ref().unwrap().data[0], out.color.data[0]), (9, 0));
    let out = run(&s, &stencil_fb(9, 0.5), &one_fragment(0, 0, 0.5, [1.0, 1.0, 1.0, 0.51]));
    assert_eq!((out.stencil.as_ref().unwrap().data[0], out.color.data[0]), (0, 255));
    // The reference is clamped: alpha 1 passes LEQUAL 3.
    let s = FragmentOpsState { alpha_test: Some((CompareFunc::Lequal, 3.0)), ..Default::default() };
    assert_eq!(run(&s, &stencil_fb(0, 0.5), &one_fragment(0, 0, 0.5, [1.0; 4])).color.data[0], 255);
    let s = FragmentOpsState { alpha_test: Some((CompareFunc::Never, 0.0)), ..Default::default() };
    assert_eq!(run(&s, &stencil_fb(0, 0.5), &one_fragment(0, 0, 0.5, [1.0; 4])).color.data[0], 0);
    // On Rgba8 the comparison is of 8-bit values, as llvmpipe does: 0.501 and 0.5 both become
    // 128, so GREATER fails and EQUAL passes; on a float buffer GREATER passes.
    let frag = one_fragment(0, 0, 0.5, [1.0, 1.0, 1.0, 0.501]);
    let greater = FragmentOpsState { alpha_test: Some((CompareFunc::Greater, 0.5)), ..Default::default() };
    let equal = FragmentOpsState { alpha_test: Some((CompareFunc::Equal, 0.5)), ..Default::default() };
    assert_eq!(run(&greater, &stencil_fb(0, 0.5), &frag).color.data[0], 0);
    assert_eq!(run(&equal, &stencil_fb(0, 0.5), &frag).color.data[0], 255);
    let fbf = Framebuffer::new(1, 1, ColorFormat::RgbaF32, 0, 0, 0).unwrap();
    assert_eq!(run(&greater, &fbf, &frag).color_at(0)[0], 1.0);
    assert_eq!(run(&equal, &fbf, &frag).color_at(0)[0], 0.0);
}

#[test]
fn repeated_pixels_in_one_batch_blend_in_order() {
    // Four fragments on one pixel, additive: 0.25 each on a cleared buffer.
    let fb = Framebuffer::new(2, 1, ColorFormat::Rgba8, 0, 0, 0).unwrap();
    let mut batch = FragmentBatch::new();
    for i in 0..4 {
        batch.push(1, 0, 0.5, [0.25, 0.125, 0.0, 1.0]);
        batch.push(0, 0, 0.5, [i as f32 / 4.0, 0.0, 0.0, 1.0]);
    }
    let out = run(&blend(BlendFactor::One, BlendFactor::One, BlendEquation::Add), &fb, &batch);
    // 0.25 → 64 each time (63.75): 64, 128, 192, 255 (clamped at 256); 0.125 → 32: 128.
    assert_eq!(pixel8(&out, 1), [255, 128, 0, 255]);
    // Pixel 0: 0 + 64 + 128 + 191 (0.75 → 191.25) = 383 → 255 ... by steps: 0, 64, 192, 255.
    assert_eq!(pixel8(&out, 0), [255, 0, 0, 255]);
    // Out-of-buffer fragments are dropped, not a panic.
    let mut bad = FragmentBatch::new();
    bad.push(2, 0, 0.5, [1.0; 4]);
    bad.push(-1, 0, 0.5, [1.0; 4]);
    bad.push(0, 1, 0.5, [1.0; 4]);
    let out = run(&FragmentOpsState::default(), &fb, &bad);
    assert_eq!(out.color.data, fb.color.data);
}

#[test]
fn a_pipeline_for_another_framebuffer_shape_still_works() {
    let s = FragmentOpsState { depth_test: Some(CompareFunc::Less), ..Default::default() };
    let small = Framebuffer::new(1, 1, ColorFormat::Rgb565, 0, 0, 0).unwrap();
    let p = FragmentPipeline::new(&s, &small);
    let mut fb = Framebuffer::new(2, 2, ColorFormat::RgbaF32, 24, 8, 0).unwrap();
    crate::clear(&mut fb, crate::ClearMask { depth: true, ..Default::default() }, crate::Rect::ALL, Vec4::ZERO, 1.0, 0, [true; 4], true, 0, Vec4::ZERO);
    assert!(p.matches(&s, &small) && !p.matches(&s, &fb));
    assert!(!p.matches(&FragmentOpsState::default(), &small));
    process(&p, &mut fb, &one_fragment(1, 1, 0.5, [0.5, 0.25, 1.0, 1.0]));
    assert_eq!(fb.color_at(3), [0.5, 0.25, 1.0, 1.0]);
    assert_eq!(fb.depth.as_ref().unwrap().data[3], crate::depth_to_fixed(0.5, 24));
}

/// Pixels recorded from Mesa's llvmpipe (libOSMesa, GALLIUM_DRIVER=llvmpipe): a 256x256 buffer,
/// row y cleared to `mesa_dst(y)` / 255, then at (x, y) one point of colour `mesa_src(x, y)`
/// blended with mode m; K = (0.3, 0.55, 0.8, 0.45). Entries: (format: 0 RGBA8, 2 RGB565,
/// 3 RGBA16; mode; x; y; stored values). luz reproduced all 65536 pixels of each mode and
/// format bit for bit; these samples keep it so.
const MESA_SAMPLES: [(usize, usize, u32, u32, [u32; 4]); 81] = [
    (0, 0, 165, 77, [193, 131, 85, 241]),
    (0, 0, 202, 24, [142, 215, 128, 190]),
    (0, 0, 37, 48, [179, 30, 114, 146]),
    (0, 1, 187, 29, [58, 255, 249, 188]),
    (0, 1, 109, 19, [255, 255, 190, 255]),
    (0, 1, 44, 222, [92, 209, 85, 255]),
    (0, 2, 214, 35, [5, 84, 0, 13]),
    (0, 2, 123, 46, [74, 51, 167, 153]),
    (0, 2, 217, 30, [35, 50, 17, 45]),
    (0, 3, 63, 114, [162, 224, 82, 181]),
    (0, 3, 31, 203, [99, 128, 138, 172]),
    (0, 3, 25, 113, [210, 205, 201, 255]),
    (0, 4, 23, 68, [176, 128, 161, 221]),
    (0, 4, 148, 214, [191, 76, 142, 160]),
    (0, 4, 73, 60, [188, 50, 50, 147]),
    (0, 5, 157, 92, [7, 23, 188, 142]),
    (0, 5, 52, 96, [255, 255, 133, 209]),
    (0, 5, 190, 49, [43, 86, 94, 43]),
    (0, 6, 32, 30, [64, 0, 0, 125]),
    (0, 6, 105, 254, [0, 48, 14, 62]),
    (0, 6, 218, 160, [186, 96, 197, 0]),
    (0, 7, 238, 232, [38, 155, 94, 201]),
    (0, 7, 185, 153, [17, 178, 3, 95]),
    (0, 7, 127, 92, [70, 63, 50, 37]),
    (0, 8, 124, 41, [0, 0, 0, 0]),
    (0, 8, 153, 253, [26, 0, 50, 0]),
    (0, 8, 175, 229, [19, 0, 0, 182]),
    (2, 0, 147, 37, [2, 58, 29, 0]),
    (2, 0, 60, 214, [11, 53, 19, 0]),
    (2, 0, 84, 175, [6, 58, 26, 0]),
    (2, 1, 77, 250, [24, 63, 21, 0]),
    (2, 1, 215, 20, [31, 15, 27, 0]),
    (2, 1, 39, 160, [21, 63, 27, 0]),
    (2, 2, 174, 179, [4, 13, 1, 0]),
    (2, 2, 254, 233, [0, 0, 0, 0]),
    (2, 2, 35, 47, [14, 14, 12, 0]),
    (2, 3, 138, 242, [31, 18, 19, 0]),
    (2, 3, 33, 31, [15, 51, 3, 0]),
    (2, 3, 158, 228, [30, 13, 15, 0]),
    (2, 4, 145, 197, [14, 26, 16, 0]),
    (2, 4, 177, 11, [20, 9, 15, 0]),
    (2, 4, 236, 181, [9, 58, 13, 0]),
    (2, 5, 86, 59, [5, 6, 7, 0]),
    (2, 5, 252, 30, [4, 6, 9, 0]),
    (2, 5, 111, 147, [2, 2, 12, 0]),
    (2, 6, 66, 126, [4, 0, 0, 0]),
    (2, 6, 203, 200, [0, 37, 25, 0]),
    (2, 6, 254, 41, [0, 0, 0, 0]),
    (2, 7, 85, 229, [3, 41, 6, 0]),
    (2, 7, 205, 142, [16, 53, 10, 0]),
    (2, 7, 70, 220, [19, 15, 14, 0]),
    (2, 8, 142, 212, [0, 0, 0, 0]),
    (2, 8, 183, 194, [0, 13, 0, 0]),
    (2, 8, 118, 77, [0, 29, 0, 0]),
    (3, 0, 42, 90, [13009, 22623, 38620, 15574]),
    (3, 0, 77, 118, [26112, 43793, 29837, 36721]),
    (3, 0, 119, 6, [54452, 53984, 15931, 32642]),
    (3, 1, 248, 93, [65535, 53452, 65535, 65535]),
    (3, 1, 134, 144, [54739, 65535, 65535, 65535]),
    (3, 1, 2, 74, [65535, 65535, 65535, 65535]),
    (3, 2, 214, 189, [17699, 10491, 12662, 6232]),
    (3, 2, 163, 64, [5499, 24, 41864, 4830]),
    (3, 2, 27, 233, [17620, 24272, 574, 28002]),
    (3, 3, 200, 203, [28721, 49672, 44138, 65535]),
    (3, 3, 204, 201, [33360, 65535, 64397, 65535]),
    (3, 3, 53, 246, [38776, 1419, 33182, 65535]),
    (3, 4, 205, 31, [32632, 36681, 44884, 17245]),
    (3, 4, 97, 34, [55596, 18242, 29643, 42293]),
    (3, 4, 106, 225, [43146, 44802, 16179, 52692]),
    (3, 5, 83, 56, [2310, 56242, 17844, 10465]),
    (3, 5, 174, 26, [25101, 38669, 51336, 16161]),
    (3, 5, 52, 0, [27369, 51848, 43003, 48565]),
    (3, 6, 77, 51, [0, 5480, 0, 0]),
    (3, 6, 186, 13, [0, 0, 31372, 20682]),
    (3, 6, 36, 106, [57929, 5668, 0, 41706]),
    (3, 7, 192, 76, [49621, 20303, 17589, 2723]),
    (3, 7, 129, 177, [38293, 240, 1111, 9252]),
    (3, 7, 186, 242, [48258, 18761, 9423, 31062]),
    (3, 8, 62, 59, [0, 0, 0, 36876]),
    (3, 8, 249, 238, [5229, 0, 0, 14899]),
    (3, 8, 245, 247, [34970, 0, 0, 46878]),
];

fn mesa_src(x: u32, y: u32, c: u32) -> f32 {
    let mut h = x.wrapping_mul(73856093) ^ y.wrapping_mul(19349663) ^ c.wrapping_mul(83492791);
    h ^= h >> 13;
    h = h.wrapping_mul(0x5bd1e995);
    h ^= h >> 15;
    (h & 0xffffff) as f32 / 0xffffff as f32
}

fn mesa_dst(y: u32, c: u32) -> f32 {
    ((y * (c * 2 + 1) * 37 + c * 91) & 255) as f32 / 255.0
}

#[test]
fn matches_values_recorded_from_mesa_llvmpipe() {
    use BlendEquation::*;
    use BlendFactor::*;
    let modes = [
        (SrcAlpha, OneMinusSrcAlpha, Add),
        (One, One, Add),
        (DstColor, Zero, Add),
        (SrcAlphaSaturate, One, Add),
        (ConstantColor, OneMinusConstantColor, Add),
        (OneMinusDstAlpha, SrcColor, Add),
        (SrcColor, DstColor, Subtract),
        (One, One, Min),
        (DstAlpha, OneMinusSrcColor, ReverseSubtract),
    ];
    for (fmt, m, x, y, want) in MESA_SAMPLES {
        let format = [ColorFormat::Rgba8, ColorFormat::Rgb8, ColorFormat::Rgb565, ColorFormat::Rgba16][fmt];
        // Each row was cleared through a scissor: a partial clear, written as fragments are.
        let mut fb = Framebuffer::new(1, 2, format, 0, 0, 0).unwrap();
        let dst = Vec4::new(mesa_dst(y, 0), mesa_dst(y, 1), mesa_dst(y, 2), mesa_dst(y, 3));
        let mask = crate::ClearMask { color: true, ..Default::default() };
        crate::clear(&mut fb, mask, crate::Rect::new(0, 0, 1, 1), dst, 1.0, 0, [true; 4], true, 0, Vec4::ZERO);
        let (sf, df, eq) = modes[m];
        let mut s = blend(sf, df, eq);
        s.blend.as_mut().unwrap().color = Vec4::new(0.3, 0.55, 0.8, 0.45);
        let c = [mesa_src(x, y, 0), mesa_src(x, y, 1), mesa_src(x, y, 2), mesa_src(x, y, 3)];
        let out = run(&s, &fb, &one_fragment(0, 0, 0.5, c));
        assert_eq!(out.raw_at(0), want, "{format:?} mode {m} at {x},{y}");
    }
}

/// xorshift64*: a small deterministic generator for the sweep.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    /// Mostly in [0, 1], sometimes outside, to exercise clamping.
    fn color(&mut self) -> f32 {
        match self.below(10) {
            0 => self.unit() * 3.0 - 1.0,
            1 => [0.0, 1.0, 0.5][self.below(3)],
            _ => self.unit(),
        }
    }
    fn bool(&mut self) -> bool {
        self.next() & 1 == 1
    }
}

fn random_state(r: &mut Rng) -> FragmentOpsState {
    let cmp = |r: &mut Rng| {
        [
            CompareFunc::Never,
            CompareFunc::Less,
            CompareFunc::Equal,
            CompareFunc::Lequal,
            CompareFunc::Greater,
            CompareFunc::Notequal,
            CompareFunc::Gequal,
            CompareFunc::Always,
        ][r.below(8)]
    };
    let sop = |r: &mut Rng| {
        use StencilOp::*;
        [Keep, Zero, Replace, Incr, Decr, Invert, IncrWrap, DecrWrap][r.below(8)]
    };
    let factor = |r: &mut Rng| BlendFactor::ALL[r.below(15)];
    let eq = |r: &mut Rng| BlendEquation::ALL[r.below(5)];
    if r.below(4) == 0 {
        // A common draw: depth-tested opaque or blended with the usual factors.
        use BlendFactor::*;
        let (sf, df) = [(One, Zero), (SrcAlpha, OneMinusSrcAlpha), (One, One), (One, OneMinusSrcAlpha)][r.below(4)];
        let blend = BlendState { src_rgb: sf, dst_rgb: df, src_alpha: sf, dst_alpha: df, ..Default::default() };
        return FragmentOpsState {
            alpha_test: if r.below(4) == 0 { Some((CompareFunc::Always, r.color())) } else { None },
            depth_test: [None, Some(CompareFunc::Less), Some(CompareFunc::Lequal), Some(cmp(r))][r.below(4)],
            depth_write: r.below(3) != 0,
            blend: if r.below(5) == 0 { None } else { Some(blend) },
            logic_op: if r.below(6) == 0 { Some(LogicOp::Copy) } else { None },
            clamp_color: r.bool(),
            count_samples: r.below(4) != 0,
            ..Default::default()
        };
    }
    FragmentOpsState {
        alpha_test: if r.below(3) == 0 { Some((cmp(r), r.color())) } else { None },
        stencil: if r.below(2) == 0 {
            Some(StencilState {
                func: cmp(r),
                reference: r.below(300) as i32 - 20,
                value_mask: r.next() as u32,
                write_mask: if r.bool() { !0 } else { r.next() as u32 },
                sfail: sop(r),
                dpfail: sop(r),
                dppass: sop(r),
            })
        } else {
            None
        },
        depth_test: if r.below(3) != 0 { Some(cmp(r)) } else { None },
        depth_write: r.below(4) != 0,
        blend: if r.below(3) != 0 {
            let plain = r.below(6) == 0;
            Some(BlendState {
                src_rgb: if plain { BlendFactor::One } else { factor(r) },
                dst_rgb: if plain { BlendFactor::Zero } else { factor(r) },
                src_alpha: if plain { BlendFactor::One } else { factor(r) },
                dst_alpha: if plain { BlendFactor::Zero } else { factor(r) },
                equation_rgb: if plain { BlendEquation::Add } else { eq(r) },
                equation_alpha: if plain { BlendEquation::Add } else { eq(r) },
                color: Vec4::new(r.color(), r.color(), r.color(), r.color()),
            })
        } else {
            None
        },
        logic_op: if r.below(5) == 0 { Some(LogicOp::ALL[r.below(16)]) } else { None },
        color_mask: if r.below(3) == 0 { [r.bool(), r.bool(), r.bool(), r.bool()] } else { [true; 4] },
        clamp_color: r.below(3) != 0,
        count_samples: r.below(4) != 0,
    }
}

/// One sweep case: a random state, framebuffer and three batches, pipeline against reference.
/// Returns the format and the whole-fragment kernel's mode if the case used one.
fn sweep_case(seed: u64) -> Option<(ColorFormat, fused::Mode)> {
    let mut r = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let format = ColorFormat::ALL[r.below(5)];
    let depth_bits = [0, 16, 24, 32][r.below(4)];
    let stencil_bits = if r.below(4) == 0 { 0 } else { 8 };
    let (w, h) = (1 + r.below(5) as u32, 1 + r.below(4) as u32);
    let mut fb = Framebuffer::new(w, h, format, depth_bits, stencil_bits, 0).unwrap();
    for b in fb.color.data.iter_mut() {
        *b = r.next() as u8;
    }
    if format == ColorFormat::RgbaF32 {
        for i in 0..(w * h) as usize {
            let c = [r.color(), r.color(), r.color(), r.color()];
            fb.set_raw(i, format.encode(c));
        }
    }
    if let Some(d) = fb.depth.as_mut() {
        let bits = d.bits;
        for v in d.data.iter_mut() {
            *v = crate::depth_to_fixed([0.0, 0.5, 1.0, 0.25][r.below(4)], bits);
        }
    }
    if let Some(s) = fb.stencil.as_mut() {
        for v in s.data.iter_mut() {
            *v = [0u8, 1, 254, 255, 0x35][r.below(5)];
        }
    }
    let state = random_state(&mut r);
    let p = FragmentPipeline::new(&state, &fb);
    let mut a = fb.clone();
    let mut banded = fb.clone();
    let mut split = fb.clone();
    let mut b = fb;
    let rows = 1 + r.below(h as usize) as u32;
    for _ in 0..3 {
        let mut batch = FragmentBatch::new();
        batch.len = r.below(BATCH + 1);
        for i in 0..BATCH {
            batch.x[i] = r.below(w as usize + 1) as i32 - (r.below(20) == 0) as i32;
            batch.y[i] = r.below(h as usize) as i32;
            batch.z[i] = [0.0, 0.5, 1.0, 0.25][r.below(4)] + if r.bool() { r.unit() * 0.01 } else { 0.0 };
            batch.color[i] = [r.color(), r.color(), r.color(), r.color()];
        }
        process(&p, &mut a, &batch);
        let whole = p.take_samples_passed();
        let passed = process_reference(&state, &mut b, &batch);
        let expected = if state.count_samples { passed } else { 0 };
        assert_eq!(whole, expected, "samples passed: seed {seed}, state {state:?}, {format:?}");
        // Every band sees the whole batch and must drop the fragments of other bands.
        for v in banded.bands_mut(rows).iter_mut() {
            process_view(&p, v, &batch);
        }
        assert_eq!(p.take_samples_passed(), expected, "samples passed by bands: seed {seed}");
        // Or each band gets only its own fragments, as the engine's tiles hand them over.
        for v in split.bands_mut(rows).iter_mut() {
            let part = band_part(&batch, v.y0, v.y1);
            process_view(&p, v, &part);
        }
        assert_eq!(p.take_samples_passed(), expected, "samples passed by split bands: seed {seed}");
        assert_eq!(a.color.data, b.color.data, "colour differs: seed {seed}, state {state:?}, {format:?}");
        for (fb, how) in [(&banded, "whole batch"), (&split, "split batch")] {
            let same = fb.color.data == a.color.data
                && fb.depth.as_ref().map(|d| &d.data) == a.depth.as_ref().map(|d| &d.data)
                && fb.stencil.as_ref().map(|d| &d.data) == a.stencil.as_ref().map(|d| &d.data);
            assert!(same, "bands of {rows} rows ({how}) differ from the whole: seed {seed}, state {state:?}, {format:?}");
        }
        assert_eq!(
            a.depth.as_ref().map(|d| &d.data),
            b.depth.as_ref().map(|d| &d.data),
            "depth differs: seed {seed}, state {state:?}"
        );
        assert_eq!(
            a.stencil.as_ref().map(|d| &d.data),
            b.stencil.as_ref().map(|d| &d.data),
            "stencil differs: seed {seed}, state {state:?}"
        );
    }
    p.kernel.map(|(mode, _)| (format, mode))
}

/// The fragments of `batch` whose rows are in [y0, y1), in order.
fn band_part(batch: &FragmentBatch, y0: u32, y1: u32) -> FragmentBatch {
    let mut part = FragmentBatch::new();
    for i in 0..batch.len.min(BATCH) {
        if (y0 as i32..y1 as i32).contains(&batch.y[i]) {
            part.push(batch.x[i], batch.y[i], batch.z[i], batch.color[i]);
        }
    }
    part
}

#[test]
fn pipeline_agrees_with_reference_on_random_states_and_batches() {
    let mut kernels = std::collections::HashMap::new();
    for seed in 0..3000 {
        if let Some(k) = sweep_case(seed) {
            *kernels.entry(k).or_insert(0) += 1;
        }
    }
    // Every kernel (four fixed-point formats, four modes) is checked several times.
    assert_eq!(kernels.len(), 16, "{kernels:?}");
    assert!(kernels.values().all(|&n| n >= 5), "{kernels:?}");
}

/// Timing of the compiled pipeline against the reference on a typical textured-over-depth draw:
/// `cargo test --release -p luz-fragment pipeline_speed -- --ignored --nocapture`.
#[test]
#[ignore]
fn pipeline_speed() {
    let s = FragmentOpsState {
        depth_test: Some(CompareFunc::Lequal),
        blend: Some(BlendState {
            src_rgb: BlendFactor::SrcAlpha,
            dst_rgb: BlendFactor::OneMinusSrcAlpha,
            src_alpha: BlendFactor::SrcAlpha,
            dst_alpha: BlendFactor::OneMinusSrcAlpha,
            ..Default::default()
        }),
        ..Default::default()
    };
    for (name, state) in [("opaque depth", FragmentOpsState { blend: None, ..s }), ("blend over depth", s)] {
        let mut fb = Framebuffer::new(256, 256, ColorFormat::Rgba8, 24, 8, 0).unwrap();
        // Depth cleared to 1, so the fragments pass (the first time and, LEQUAL, every time).
        fb.depth.as_mut().unwrap().data.fill(0xff_ffff);
        let p = FragmentPipeline::new(&state, &fb);
        let mut batches = Vec::new();
        for y in 0..256 {
            for x0 in (0..256).step_by(BATCH) {
                let mut b = FragmentBatch::new();
                for x in x0..x0 + BATCH as i32 {
                    b.push(x, y, 0.5 - x as f32 / 1024.0, [x as f32 / 256.0, 0.5, 0.25, 0.75]);
                }
                batches.push(b);
            }
        }
        let frags = 256.0 * 256.0 * 10.0;
        let (mut compiled, mut reference) = (f64::MAX, f64::MAX);
        for _ in 0..25 {
            let t = std::time::Instant::now();
            for _ in 0..10 {
                for b in &batches {
                    process(&p, &mut fb, b);
                }
            }
            compiled = compiled.min(t.elapsed().as_secs_f64() * 1e9 / frags);
            let t = std::time::Instant::now();
            for _ in 0..10 {
                for b in &batches {
                    process_reference(&state, &mut fb, b);
                }
            }
            reference = reference.min(t.elapsed().as_secs_f64() * 1e9 / frags);
        }
        println!("{name}: compiled {compiled:.2} ns/fragment, reference {reference:.2} ns/fragment");
    }
}

/// Bands processed on several threads at once, each with its own batches (cut from the same
/// spans as the engine's tiles would be), give the bits of one thread over the whole buffer.
#[test]
fn bands_on_threads_equal_the_whole_framebuffer() {
    let mut r = Rng(0x5eed);
    for case in 0..24 {
        let format = ColorFormat::ALL[case % 5];
        let (w, h) = (37u32, 50u32);
        let mut fb = Framebuffer::new(w, h, format, [16, 24, 32][case % 3], 8, 0).unwrap();
        for b in fb.color.data.iter_mut() {
            *b = r.next() as u8;
        }
        let state = random_state(&mut r);
        let p = FragmentPipeline::new(&state, &fb);
        // Spans over the whole buffer, several layers deep so pixels see several fragments.
        let mut batches = Vec::new();
        let mut batch = FragmentBatch::new();
        for layer in 0..3 {
            for y in 0..h as i32 {
                for x in 0..w as i32 {
                    let z = (x + y + layer * 7) as f32 / 200.0 % 1.0;
                    let c = [r.color(), r.color(), r.color(), r.color()];
                    if !batch.push(x, y, z, c) {
                        batches.push(core::mem::take(&mut batch));
                        batch.push(x, y, z, c);
                    }
                }
            }
        }
        batches.push(batch);
        let mut whole = fb.clone();
        for b in &batches {
            process(&p, &mut whole, b);
        }
        let passed = p.take_samples_passed();
        let rows = [1u32, 7, 16, 64][case % 4];
        std::thread::scope(|scope| {
            for mut v in fb.bands_mut(rows) {
                let (p, batches) = (&p, &batches);
                scope.spawn(move || {
                    for b in batches {
                        let part = band_part(b, v.y0, v.y1);
                        process_view(p, &mut v, &part);
                    }
                });
            }
        });
        assert_eq!(fb.color.data, whole.color.data, "colour: case {case}, {rows} rows, {state:?}");
        assert_eq!(fb.depth.as_ref().unwrap().data, whole.depth.as_ref().unwrap().data, "depth: case {case}");
        assert_eq!(fb.stencil.as_ref().unwrap().data, whole.stencil.as_ref().unwrap().data, "stencil: case {case}");
        assert_eq!(p.take_samples_passed(), passed, "samples passed: case {case}, {rows} rows");
    }
}

/// The spans of a `w` x `h` rectangle at depth `z`, as batches.
fn rect_batches(x0: i32, y0: i32, w: i32, h: i32, z: impl Fn(i32, i32) -> f32) -> Vec<FragmentBatch> {
    let mut out = Vec::new();
    let mut batch = FragmentBatch::new();
    for y in y0..y0 + h {
        for x in x0..x0 + w {
            if !batch.push(x, y, z(x, y), SRC) {
                out.push(core::mem::take(&mut batch));
                batch.push(x, y, z(x, y), SRC);
            }
        }
    }
    out.push(batch);
    out
}

/// Runs `batches` through the pipeline of `s` and the reference on copies of `fb`; both counts
/// (section 4.1.6A) must be `expected`.
fn count(s: FragmentOpsState, fb: &Framebuffer, batches: &[FragmentBatch], expected: u64) {
    let s = FragmentOpsState { count_samples: true, ..s };
    let (mut a, mut b) = (fb.clone(), fb.clone());
    let p = FragmentPipeline::new(&s, fb);
    let mut reference = 0;
    for batch in batches {
        process(&p, &mut a, batch);
        reference += process_reference(&s, &mut b, batch);
    }
    assert_eq!(p.take_samples_passed(), expected, "pipeline, {s:?}");
    assert_eq!(p.take_samples_passed(), 0, "taking the count clears it");
    assert_eq!(reference, expected, "reference, {s:?}");
}

#[test]
fn samples_passed_counts_hand_worked_rectangles() {
    let mut fb = Framebuffer::new(16, 16, ColorFormat::Rgba8, 24, 8, 0).unwrap();
    fb.depth.as_mut().unwrap().data.fill(depth_to_fixed(1.0, 24));
    let quad = rect_batches(2, 3, 10, 10, |_, _| 0.5);
    // No test enabled: every fragment of the 10 x 10 quad counts.
    count(FragmentOpsState::default(), &fb, &quad, 100);
    // The same without counting: nothing is added.
    let p = FragmentPipeline::new(&FragmentOpsState::default(), &fb);
    process(&p, &mut fb.clone(), &quad[0]);
    assert_eq!(p.take_samples_passed(), 0);
    // Fragments partly off the framebuffer (pixel ownership) do not count: 4 of 10 columns.
    count(FragmentOpsState::default(), &fb, &rect_batches(12, 0, 10, 10, |_, _| 0.5), 40);
    // Half the quad behind stored depth 0.25 (its left five columns): 50 pass LESS.
    let mut half = fb.clone();
    for y in 3..13 {
        for x in 2..7 {
            let i = half.index(x, y);
            half.depth.as_mut().unwrap().data[i] = depth_to_fixed(0.25, 24);
        }
    }
    let less = FragmentOpsState { depth_test: Some(CompareFunc::Less), ..Default::default() };
    count(less, &half, &quad, 50);
    // Through a kernel (opaque, depth-tested) and through the stages (colour mask off, blending
    // with a float factor, a logic op) the counts agree.
    count(FragmentOpsState { color_mask: [false; 4], ..less }, &half, &quad, 50);
    count(FragmentOpsState { logic_op: Some(LogicOp::Xor), ..less }, &half, &quad, 50);
    count(FragmentOpsState { depth_write: false, ..blend(BlendFactor::ConstantColor, BlendFactor::One, BlendEquation::Add) }, &half, &quad, 100);
    // Depth test disabled: all count, whatever the depth buffer holds.
    count(FragmentOpsState::default(), &half, &quad, 100);
    // Two layers at one depth with LESS: the second layer fails everywhere.
    let twice: Vec<_> = quad.iter().chain(quad.iter()).cloned().collect();
    count(less, &fb, &twice, 100);
    count(FragmentOpsState { depth_test: Some(CompareFunc::Lequal), ..less }, &fb, &twice, 200);
    // A stencil test that fails counts nothing, and one that passes everything counts it all.
    let never = StencilState { func: CompareFunc::Never, ..Default::default() };
    count(FragmentOpsState { stencil: Some(never), ..less }, &fb, &quad, 0);
    let always = StencilState { func: CompareFunc::Always, ..never };
    count(FragmentOpsState { stencil: Some(always), ..less }, &half, &quad, 50);
    // Alpha test: SRC alpha is 0.75, so GREATER 0.5 passes and LESS 0.5 fails; NEVER drops all.
    count(FragmentOpsState { alpha_test: Some((CompareFunc::Greater, 0.5)), ..Default::default() }, &fb, &quad, 100);
    count(FragmentOpsState { alpha_test: Some((CompareFunc::Less, 0.5)), ..Default::default() }, &fb, &quad, 0);
    count(FragmentOpsState { alpha_test: Some((CompareFunc::Never, 0.5)), ..Default::default() }, &fb, &quad, 0);
    count(FragmentOpsState { depth_test: Some(CompareFunc::Never), ..Default::default() }, &fb, &quad, 0);
}

#[test]
fn samples_passed_of_bands_on_threads_add_up() {
    let mut fb = Framebuffer::new(10, 10, ColorFormat::Rgba8, 24, 0, 0).unwrap();
    fb.depth.as_mut().unwrap().data.fill(depth_to_fixed(0.5, 24));
    // Depth rises with y: rows 0 to 4 (z < 0.5) pass LESS, rows 5 to 9 do not.
    let quad = rect_batches(0, 0, 10, 10, |_, y| y as f32 / 10.0 + 0.05);
    let s = FragmentOpsState { depth_test: Some(CompareFunc::Less), count_samples: true, ..Default::default() };
    let p = FragmentPipeline::new(&s, &fb);
    for threads in 1..=3usize {
        let mut copy = fb.clone();
        let rows = 10u32.div_ceil(threads as u32);
        std::thread::scope(|scope| {
            for mut v in copy.bands_mut(rows) {
                let (p, quad) = (&p, &quad);
                scope.spawn(move || {
                    for b in quad {
                        let part = band_part(b, v.y0, v.y1);
                        process_view(p, &mut v, &part);
                    }
                });
            }
        });
        assert_eq!(p.take_samples_passed(), 50, "{threads} threads");
    }
}
