//! The plain per-fragment twin of the compiled pipeline: one fragment at a time, every test in
//! the order OpenGL 1.5 section 4.1 gives (figure 4.1), reading the state directly.
//!
//! In: the draw's [`FragmentOpsState`], a framebuffer and a batch. Out: the framebuffer after
//! each fragment in turn, and how many fragments passed every test (section 4.1.6A). Invariants: the arithmetic is the shared [`crate::ops`], so this and
//! [`crate::process`] must agree bit for bit; fragments outside the framebuffer are dropped.
//! Order: clamp (fixed-point buffers, or float buffers with clamping on), alpha test, stencil
//! test, depth test (with the stencil actions for depth fail / pass), blending or logic op,
//! colour mask, write.

use crate::format::{unorm_from_f32, ColorFormat};
use crate::framebuffer::{depth_to_fixed, Framebuffer};
use crate::ops::{
    blend_channel, blend_channel_unorm, channel_masks, factor_alpha, factor_alpha_unorm, factor_rgb, factor_rgb_unorm,
    logic_op, stencil_masked, stencil_op, stencil_reference,
};
use crate::state::FragmentOpsState;
use crate::FragmentBatch;

/// [0, 1] clamping that sends NaN to 0, as the conversions to fixed point do.
#[inline]
pub(crate) fn clamp01(v: f32) -> f32 {
    if v > 0.0 {
        v.min(1.0)
    } else {
        0.0
    }
}

/// Whether the alpha test compares 8-bit values rather than floats: llvmpipe converts both the
/// fragment alpha and the reference to the colour buffer's precision for 4 x 8-bit buffers
/// ("alpha testing needs to be done in the color buffer precision", lp_bld_alpha.c), and
/// compares floats for every other format. Section 4.1.4 converts the reference to fixed point
/// too; luz follows llvmpipe.
pub(crate) fn alpha_test_in_8_bits(fmt: ColorFormat) -> bool {
    fmt == ColorFormat::Rgba8
}

/// Apply the per-fragment operations to every fragment of `batch`, in order. Returns how many
/// fragments passed every test (reached blending): what a SAMPLES_PASSED query counts
/// (section 4.1.6A: "when the depth test passes or is disabled"), whatever `count_samples` says.
pub fn process_reference(s: &FragmentOpsState, fb: &mut Framebuffer, batch: &FragmentBatch) -> u64 {
    let fmt = fb.color.format;
    let clamp = !fmt.is_float() || s.clamp_color;
    let masks = channel_masks(fmt.channel_bits());
    let mut passed = 0;
    for i in 0..batch.len.min(crate::BATCH) {
        let (x, y) = (batch.x[i], batch.y[i]);
        if !fb.contains(x, y) {
            continue;
        }
        let idx = fb.index(x, y);
        let mut c = batch.color[i];
        if clamp {
            c = c.map(clamp01);
        }
        // Section 4.1.4: the alpha test against the clamped reference.
        if let Some((func, reference)) = s.alpha_test {
            let pass = if alpha_test_in_8_bits(fmt) {
                func.test(unorm_from_f32(c[3], 8), unorm_from_f32(reference, 8))
            } else {
                func.test(c[3], clamp01(reference))
            };
            if !pass {
                continue;
            }
        }
        // Section 4.1.5: the stencil test, only with a stencil buffer.
        let stencil = match (s.stencil, fb.stencil.as_ref()) {
            (Some(st), Some(_)) => Some(st),
            _ => None,
        };
        if let (Some(st), Some(sb)) = (stencil, fb.stencil.as_mut()) {
            let r = stencil_reference(st.reference);
            let vm = st.value_mask as u8;
            let stored = sb.data[idx];
            if !st.func.test(r & vm, stored & vm) {
                sb.data[idx] = stencil_masked(stored, stencil_op(st.sfail, stored, r), st.write_mask as u8);
                continue;
            }
        }
        // Section 4.1.6: the depth test, only with a depth buffer.
        let depth_pass = match (s.depth_test, fb.depth.as_mut()) {
            (Some(func), Some(db)) => {
                let z_fixed = depth_to_fixed(batch.z[i], db.bits);
                let pass = func.test(z_fixed, db.data[idx]);
                if pass && s.depth_write {
                    db.data[idx] = z_fixed;
                }
                pass
            }
            _ => true,
        };
        if let (Some(st), Some(sb)) = (stencil, fb.stencil.as_mut()) {
            let r = stencil_reference(st.reference);
            let stored = sb.data[idx];
            let op = if depth_pass { st.dppass } else { st.dpfail };
            sb.data[idx] = stencil_masked(stored, stencil_op(op, stored, r), st.write_mask as u8);
        }
        if !depth_pass {
            continue;
        }
        passed += 1;
        // Sections 4.1.8 to 4.1.10 and 4.2.2: blend or logic op, colour mask, write.
        let dst_raw = fb.raw_at(idx);
        let mut out = if let Some(op) = s.logic_op {
            if fmt.is_float() {
                fmt.encode(c)
            } else {
                let src_raw = fmt.encode(c);
                core::array::from_fn(|ch| logic_op(op, src_raw[ch], dst_raw[ch]) & masks[ch])
            }
        } else if let Some(b) = s.blend {
            let k = if clamp { b.color.to_array().map(clamp01) } else { b.color.to_array() };
            let bits = fmt.blend_bits();
            if bits > 0 {
                // Integer blending in the buffer's precision, as llvmpipe (see crate::ops).
                let one = (1u32 << bits) - 1;
                let sn = c.map(|v| unorm_from_f32(v, bits));
                let dn = fmt.widen(dst_raw);
                let kn = k.map(|v| unorm_from_f32(v, bits));
                let fs = factor_rgb_unorm(b.src_rgb, sn, dn, kn, one);
                let fd = factor_rgb_unorm(b.dst_rgb, sn, dn, kn, one);
                let fsa = factor_alpha_unorm(b.src_alpha, sn, dn, kn, one);
                let fda = factor_alpha_unorm(b.dst_alpha, sn, dn, kn, one);
                fmt.narrow([
                    blend_channel_unorm(b.equation_rgb, sn[0], fs[0], dn[0], fd[0], bits),
                    blend_channel_unorm(b.equation_rgb, sn[1], fs[1], dn[1], fd[1], bits),
                    blend_channel_unorm(b.equation_rgb, sn[2], fs[2], dn[2], fd[2], bits),
                    blend_channel_unorm(b.equation_alpha, sn[3], fsa, dn[3], fda, bits),
                ])
            } else {
                let dst = fmt.decode(dst_raw);
                let fs = factor_rgb(b.src_rgb, c, dst, k);
                let fd = factor_rgb(b.dst_rgb, c, dst, k);
                let fsa = factor_alpha(b.src_alpha, c, dst, k);
                let fda = factor_alpha(b.dst_alpha, c, dst, k);
                fmt.encode([
                    blend_channel(b.equation_rgb, c[0], fs[0], dst[0], fd[0]),
                    blend_channel(b.equation_rgb, c[1], fs[1], dst[1], fd[1]),
                    blend_channel(b.equation_rgb, c[2], fs[2], dst[2], fd[2]),
                    blend_channel(b.equation_alpha, c[3], fsa, dst[3], fda),
                ])
            }
        } else {
            fmt.encode(c)
        };
        for ch in 0..4 {
            if !s.color_mask[ch] {
                out[ch] = dst_raw[ch];
            }
        }
        fb.set_raw(idx, out);
    }
    passed
}
