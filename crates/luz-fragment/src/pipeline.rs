//! The per-fragment operations compiled once per draw into a list of specialised stages.
//!
//! In: a [`FragmentOpsState`] and the framebuffer it will draw into. Out: a [`FragmentPipeline`]
//! that [`process_view`] runs over batches of fragments on one band of the framebuffer (a
//! [`FramebufferView`]; [`process`] is the whole framebuffer as one band); the result equals
//! [`crate::process_reference`] bit for bit, and splitting the framebuffer into bands changes no
//! bit (a test sweeps states, random batches and band heights to show it). The pipeline is
//! `Sync`: threads working on different bands share it, each with its own scratch batch.
//!
//! Design (after tiny-skia's pipelines and Mesa's state keys): each stage is a small function
//! instantiated per comparison function, blend factor, equation, logic op, colour mask and pixel
//! format through const generics, picked from tables when the pipeline is built, so the loop over
//! fragments reads no GL state. Building strength-reduces: a Never alpha test drops everything,
//! an Always alpha test or a missing depth/stencil buffer drops its stage, (ONE, ZERO, ADD)
//! blending on a fixed-point buffer is a plain store, a colour mask of all false writes no colour.
//!
//! Two kinds of stage: "front" stages (clamp, alpha, stencil and depth) run over the whole batch
//! and read and write the depth and stencil buffers one fragment at a time, in order; then the
//! surviving fragments are packed together and the colour stages (read destination, blend
//! factors, equations, encode, logic op, mask, store; blending on fixed-point buffers in
//! integers of the buffer's precision, as llvmpipe, see [`crate::ops`]) run over them in runs holding no pixel
//! twice, so a fragment always blends against the colour the previous one wrote (a batch in
//! increasing pixel order, a span, is one run without looking further). Within a run each stage
//! is a dense loop. Spec: OpenGL 1.5 sections 4.1.4 to 4.1.10 and 4.2.2.
//!
//! Occlusion queries (section 4.1.6A): with [`FragmentOpsState::count_samples`] set, the
//! pipeline adds the fragments that passed every test (alpha, stencil, depth; the survivors the
//! front stages leave, or the kernel's depth passes) to a counter that
//! [`FragmentPipeline::take_samples_passed`] reads and clears. The count is taken once per batch
//! from what the stages compute anyway, so the fragment loops do not test the flag; bands on
//! different threads add into one atomic counter, and integer addition makes the sum the same
//! whatever the thread count.
//!
//! The commonest states skip the stages: a whole-fragment kernel per format, depth code and
//! colour mode (pipeline/fused.rs: depth-tested opaque writes, over, additive and premultiplied-over
//! blending on fixed-point buffers) takes each fragment from depth test to write in one loop.
//!
//! Measured (release, 256x256 Rgba8 with depth cleared to 1, batches cut from 64x64 tiles as the
//! engine makes them, best of 40 runs on a shared 2-core machine), ns per fragment, before the
//! kernels -> now: depth test + write 7.6 -> 2.9; SRC_ALPHA over with depth 16.4 -> 4.9; over
//! without depth 14.5 -> 3.7; depth rejected 3.3 -> 2.2; Rgb565 depth + write 7.1 -> 4.5;
//! staged paths: stencil + depth 3.3 -> 3.6 (slightly slower, not yet understood), over on a float buffer 15.0 -> 11.6
//! (one bounds check per pixel load). `pipeline_speed` (below, `--ignored`) times the first two.

use crate::format::{unorm_from_f32, ColorFormat, Pixel, Rgb565, Rgb8, Rgba16, Rgba8, RgbaF32};
use crate::framebuffer::{depth_to_fixed, Framebuffer};
use crate::view::FramebufferView;
use crate::ops::{
    blend_channel, blend_channel_unorm, channel_masks, compare, compare_index, factor_alpha, factor_alpha_unorm,
    factor_rgb, factor_rgb_unorm, logic_op, stencil_masked, stencil_op, stencil_reference,
};
use crate::reference::{alpha_test_in_8_bits, clamp01};
use crate::state::{BlendEquation, BlendFactor, FragmentOpsState, LogicOp, StencilOp};
use crate::{FragmentBatch, BATCH};
use std::cell::RefCell;
use std::sync::atomic::{AtomicU64, Ordering};

/// The values stages read, fixed for the draw.
#[derive(Clone, Debug)]
struct Consts {
    alpha_ref: f32,
    alpha_ref8: u32,
    stencil_ref: u8,
    stencil_value_mask: u8,
    stencil_write_mask: u8,
    sfail: StencilOp,
    dpfail: StencilOp,
    dppass: StencilOp,
    blend_color: [f32; 4],
    /// Integer blending: the width (0: float blending), the constant colour at that width.
    blend_bits: u32,
    blend_color_n: [u32; 4],
    raw_masks: [u32; 4],
}

/// One batch in flight: positions as pixel indices, colours, and each stage's products.
struct Work {
    n: usize,
    live: [bool; BATCH],
    idx: [usize; BATCH],
    z: [f32; BATCH],
    src: [[f32; 4]; BATCH],
    dst: [[f32; 4]; BATCH],
    dst_raw: [[u32; 4]; BATCH],
    fs: [[f32; 4]; BATCH],
    fd: [[f32; 4]; BATCH],
    out: [[u32; 4]; BATCH],
    src_n: [[u32; 4]; BATCH],
    dst_n: [[u32; 4]; BATCH],
    fs_n: [[u32; 4]; BATCH],
    fd_n: [[u32; 4]; BATCH],
    seen: PixelSet,
}

impl Work {
    fn new() -> Work {
        Work {
            n: 0,
            live: [false; BATCH],
            idx: [0; BATCH],
            z: [0.0; BATCH],
            src: [[0.0; 4]; BATCH],
            dst: [[0.0; 4]; BATCH],
            dst_raw: [[0; 4]; BATCH],
            fs: [[0.0; 4]; BATCH],
            fd: [[0.0; 4]; BATCH],
            out: [[0; 4]; BATCH],
            src_n: [[0; 4]; BATCH],
            dst_n: [[0; 4]; BATCH],
            fs_n: [[0; 4]; BATCH],
            fd_n: [[0; 4]; BATCH],
            seen: PixelSet::new(),
        }
    }
}

type Stage = fn(&Consts, &mut FramebufferView, &mut Work, usize, usize);

/// The compiled per-fragment operations for one draw into one kind of framebuffer.
#[derive(Clone, Debug)]
pub struct FragmentPipeline {
    state: FragmentOpsState,
    /// What the stages were specialised for.
    target: Target,
    consts: Consts,
    discard_all: bool,
    front: Vec<Stage>,
    color: Vec<Stage>,
    reads_dst: bool,
    /// A whole-fragment kernel that replaces the stages for the common states, and its mode.
    kernel: Option<(fused::Mode, fused::Kernel)>,
    /// Fragments that passed every test since the last [`FragmentPipeline::take_samples_passed`],
    /// counted only with [`FragmentOpsState::count_samples`].
    samples: SamplesPassed,
}

/// A counter bands on several threads add to; a clone starts from the same count.
#[derive(Debug, Default)]
struct SamplesPassed(AtomicU64);

impl Clone for SamplesPassed {
    fn clone(&self) -> Self {
        SamplesPassed(AtomicU64::new(self.0.load(Ordering::Relaxed)))
    }
}

macro_rules! table {
    ($f:ident; $($i:literal),*) => { [$($f::<$i>),*] };
    ($f:ident<_, $b:literal>; $($i:literal),*) => { [$($f::<$i, $b>),*] };
    ($f:ident<$a:literal>; $($i:literal),*) => { [$($f::<$a, $i>),*] };
}

macro_rules! depth_codes {
    ($f:ident<$s:literal>) => {
        table!($f<$s>; 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16)
    };
}

/// Stencil-and-depth stages by [stencil func][depth code]; depth code: func + 8 * (no write),
/// 16 for no depth test.
const STENCIL_DEPTH: [[Stage; 17]; 8] = [
    depth_codes!(stage_stencil_depth<0>),
    depth_codes!(stage_stencil_depth<1>),
    depth_codes!(stage_stencil_depth<2>),
    depth_codes!(stage_stencil_depth<3>),
    depth_codes!(stage_stencil_depth<4>),
    depth_codes!(stage_stencil_depth<5>),
    depth_codes!(stage_stencil_depth<6>),
    depth_codes!(stage_stencil_depth<7>),
];
const DEPTH: [Stage; 16] = table!(stage_depth; 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
/// Alpha-test stages by [compare in 8 bits][func].
const ALPHA: [[Stage; 8]; 2] =
    [table!(stage_alpha<_, false>; 0, 1, 2, 3, 4, 5, 6, 7), table!(stage_alpha<_, true>; 0, 1, 2, 3, 4, 5, 6, 7)];
macro_rules! factor_table {
    ($w:literal) => {
        table!(stage_factor<_, $w>; 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14)
    };
}
/// Factor stages by [which: src rgb, src alpha, dst rgb, dst alpha][factor].
const FACTOR: [[Stage; 15]; 4] = [factor_table!(0), factor_table!(1), factor_table!(2), factor_table!(3)];
macro_rules! factor_unorm_table {
    ($w:literal) => {
        table!(stage_factor_unorm<_, $w>; 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14)
    };
}
/// Integer factor stages, indexed as [`FACTOR`].
const FACTOR_UNORM: [[Stage; 15]; 4] =
    [factor_unorm_table!(0), factor_unorm_table!(1), factor_unorm_table!(2), factor_unorm_table!(3)];
macro_rules! factor4_unorm_table {
    ($w:literal) => {
        table!(stage_factor4_unorm<_, $w>; 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14)
    };
}
/// Four-channel integer factor stages by [src, dst][factor].
const FACTOR4_UNORM: [[Stage; 15]; 2] = [factor4_unorm_table!(0), factor4_unorm_table!(1)];
const EQUATION4_UNORM: [Stage; 5] = table!(stage_equation4_unorm; 0, 1, 2, 3, 4);
const EQUATION_UNORM_RGB: [Stage; 5] = table!(stage_equation_unorm<_, false>; 0, 1, 2, 3, 4);
const EQUATION_UNORM_ALPHA: [Stage; 5] = table!(stage_equation_unorm<_, true>; 0, 1, 2, 3, 4);
const EQUATION_RGB: [Stage; 5] = table!(stage_equation<_, false>; 0, 1, 2, 3, 4);
const EQUATION_ALPHA: [Stage; 5] = table!(stage_equation<_, true>; 0, 1, 2, 3, 4);
const LOGIC: [Stage; 16] = table!(stage_logic; 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
const MASK: [Stage; 16] = table!(stage_mask; 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);

/// A format's stages: load destination, encode, store, encode-and-store in one pass, load for
/// integer blending, blend integers to stored values, and that with the store.
fn format_stages(f: ColorFormat) -> [Stage; 7] {
    fn of<P: Pixel>() -> [Stage; 7] {
        [
            stage_load_dst::<P>,
            stage_encode::<P>,
            stage_store::<P>,
            stage_encode_store::<P>,
            stage_load_blend::<P>,
            stage_narrow::<P>,
            stage_narrow_store::<P>,
        ]
    }
    match f {
        ColorFormat::Rgba8 => of::<Rgba8>(),
        ColorFormat::Rgb8 => of::<Rgb8>(),
        ColorFormat::Rgb565 => of::<Rgb565>(),
        ColorFormat::Rgba16 => of::<Rgba16>(),
        ColorFormat::RgbaF32 => of::<RgbaF32>(),
    }
}

impl FragmentPipeline {
    /// Compile `s` for drawing into framebuffers shaped like `fb` (colour format, which depth and
    /// stencil buffers exist). [`process`] recompiles on the fly if handed a different shape.
    pub fn new(s: &FragmentOpsState, fb: &Framebuffer) -> FragmentPipeline {
        Self::compile(s, target_of(fb))
    }

    /// Compile `s` for a framebuffer whose band `v` is.
    pub fn for_view(s: &FragmentOpsState, v: &FramebufferView) -> FragmentPipeline {
        Self::compile(s, view_target(v))
    }

    fn compile(s: &FragmentOpsState, target: Target) -> FragmentPipeline {
        let (fmt, depth_bits, has_stencil) = target;
        let clamp = !fmt.is_float() || s.clamp_color;
        let st = s.stencil.unwrap_or_default();
        let blend_color = s.blend.map_or([0.0; 4], |b| {
            let k = b.color.to_array();
            if clamp {
                k.map(clamp01)
            } else {
                k
            }
        });
        let consts = Consts {
            alpha_ref: s.alpha_test.map_or(0.0, |(_, r)| clamp01(r)),
            alpha_ref8: s.alpha_test.map_or(0, |(_, r)| unorm_from_f32(r, 8)),
            stencil_ref: stencil_reference(st.reference),
            stencil_value_mask: st.value_mask as u8,
            stencil_write_mask: st.write_mask as u8,
            sfail: st.sfail,
            dpfail: st.dpfail,
            dppass: st.dppass,
            blend_color,
            blend_bits: fmt.blend_bits(),
            blend_color_n: blend_color.map(|v| if fmt.blend_bits() > 0 { unorm_from_f32(v, fmt.blend_bits()) } else { 0 }),
            raw_masks: channel_masks(fmt.channel_bits()),
        };
        let mut p = FragmentPipeline {
            state: *s,
            target: (fmt, depth_bits, has_stencil),
            consts,
            discard_all: false,
            front: Vec::new(),
            color: Vec::new(),
            reads_dst: false,
            kernel: fused::pick(s, fmt, depth_bits, has_stencil),
            samples: SamplesPassed::default(),
        };

        // Fixed-point conversion clamps by itself, so an explicit clamp is needed only where the
        // colour is used as a number first: a float alpha test, blending, a float buffer.
        let float_alpha_test = !alpha_test_in_8_bits(fmt)
            && matches!(s.alpha_test, Some((f, _)) if f != luz_core::CompareFunc::Always);
        let blends = s.logic_op.is_none() && s.blend.is_some();
        if clamp && (fmt.is_float() || float_alpha_test || blends) {
            p.front.push(stage_clamp);
        }
        match s.alpha_test {
            Some((luz_core::CompareFunc::Never, _)) => p.discard_all = true,
            Some((luz_core::CompareFunc::Always, _)) | None => {}
            Some((f, _)) => p.front.push(ALPHA[alpha_test_in_8_bits(fmt) as usize][compare_index(f) as usize]),
        }
        let depth_code = match s.depth_test {
            Some(f) if depth_bits > 0 => compare_index(f) + if s.depth_write { 0 } else { 8 },
            _ => 16,
        };
        match s.stencil {
            Some(st) if has_stencil => {
                p.front.push(STENCIL_DEPTH[compare_index(st.func) as usize][depth_code as usize]);
            }
            _ => {
                if depth_code == 8 + compare_index(luz_core::CompareFunc::Always) || depth_code == 16 {
                    // Always passes and writes nothing: no stage.
                } else if depth_code == compare_index(luz_core::CompareFunc::Never) + 8
                    || depth_code == compare_index(luz_core::CompareFunc::Never)
                {
                    p.discard_all = true;
                } else {
                    p.front.push(DEPTH[depth_code as usize]);
                }
            }
        }

        // Colour stages.
        let alpha_matters = fmt.has_alpha();
        let mask = s.color_mask;
        let writes = mask[0] || mask[1] || mask[2] || (alpha_matters && mask[3]);
        if !writes {
            return p;
        }
        let partial = !(mask[0] && mask[1] && mask[2] && (mask[3] || !alpha_matters));
        let [load, encode, store, encode_store, load_blend, narrow, narrow_store] = format_stages(fmt);
        let logic = match s.logic_op {
            Some(LogicOp::Copy) => None,
            other => other,
        };
        // Section 4.1.10: an enabled logic op bypasses blending, and on a float buffer does
        // nothing itself.
        let blend = if s.logic_op.is_some() { None } else { s.blend };
        let blend = blend.filter(|b| {
            let plain = |src: BlendFactor, dst: BlendFactor, eq: BlendEquation| {
                src == BlendFactor::One && dst == BlendFactor::Zero && eq == BlendEquation::Add
            };
            fmt.is_float()
                || !(plain(b.src_rgb, b.dst_rgb, b.equation_rgb) && plain(b.src_alpha, b.dst_alpha, b.equation_alpha))
        });
        let logic = if fmt.is_float() { None } else { logic };
        p.reads_dst = blend.is_some() || logic.is_some() || partial;
        let int_blend = blend.is_some() && fmt.blend_bits() > 0;
        if p.reads_dst && !int_blend {
            p.color.push(load);
        }
        if let (Some(b), true) = (blend, int_blend) {
            // The destination load also widens it and converts the source (one pass); a factor
            // or equation shared by RGB and alpha runs as one four-channel stage.
            p.color.push(load_blend);
            let factors = |eq: BlendEquation| !matches!(eq, BlendEquation::Min | BlendEquation::Max);
            let both = factors(b.equation_rgb) && factors(b.equation_alpha);
            for (which, rgb, alpha) in [(0usize, b.src_rgb, b.src_alpha), (1, b.dst_rgb, b.dst_alpha)] {
                if both && rgb == alpha {
                    p.color.push(FACTOR4_UNORM[which][rgb as usize]);
                } else {
                    if factors(b.equation_rgb) {
                        p.color.push(FACTOR_UNORM[2 * which][rgb as usize]);
                    }
                    if factors(b.equation_alpha) {
                        p.color.push(FACTOR_UNORM[2 * which + 1][alpha as usize]);
                    }
                }
            }
            if b.equation_rgb == b.equation_alpha {
                p.color.push(EQUATION4_UNORM[b.equation_rgb as usize]);
            } else {
                p.color.push(EQUATION_UNORM_RGB[b.equation_rgb as usize]);
                p.color.push(EQUATION_UNORM_ALPHA[b.equation_alpha as usize]);
            }
            if partial {
                p.color.push(narrow);
                p.color.push(MASK[mask_bits(mask)]);
                p.color.push(store);
            } else {
                p.color.push(narrow_store);
            }
            return p;
        }
        if let Some(b) = blend {
            let factors = |eq: BlendEquation| !matches!(eq, BlendEquation::Min | BlendEquation::Max);
            if factors(b.equation_rgb) {
                p.color.push(FACTOR[0][b.src_rgb as usize]);
                p.color.push(FACTOR[2][b.dst_rgb as usize]);
            }
            if factors(b.equation_alpha) {
                p.color.push(FACTOR[1][b.src_alpha as usize]);
                p.color.push(FACTOR[3][b.dst_alpha as usize]);
            }
            p.color.push(EQUATION_RGB[b.equation_rgb as usize]);
            p.color.push(EQUATION_ALPHA[b.equation_alpha as usize]);
        }
        if logic.is_none() && !partial {
            p.color.push(encode_store);
            return p;
        }
        p.color.push(encode);
        if let Some(op) = logic {
            p.color.push(LOGIC[op as usize]);
        }
        if partial {
            p.color.push(MASK[mask_bits(mask)]);
        }
        p.color.push(store);
        p
    }

    /// The fragments that passed every per-fragment test (section 4.1.6A) in the batches run
    /// since the last call, and the counter back to 0. Always 0 unless the state has
    /// [`FragmentOpsState::count_samples`]. The sum does not depend on how the batches were
    /// split into bands or threads.
    pub fn take_samples_passed(&self) -> u64 {
        self.samples.0.swap(0, Ordering::Relaxed)
    }

    /// The state this pipeline was compiled from.
    pub fn state(&self) -> &FragmentOpsState {
        &self.state
    }

    /// Whether this pipeline is the one [`FragmentPipeline::new`] would build for `s` and `fb`,
    /// so a caller can keep it across draws while the state stays the same.
    pub fn matches(&self, s: &FragmentOpsState, fb: &Framebuffer) -> bool {
        self.state == *s && self.target == target_of(fb)
    }
}

/// Threads rasterizing different bands share one pipeline.
const _: fn() = || {
    fn shared<T: Send + Sync>() {}
    shared::<FragmentPipeline>();
};

/// The colour mask as bits, red in bit 0.
fn mask_bits(mask: [bool; 4]) -> usize {
    mask.iter().enumerate().fold(0usize, |m, (i, &on)| m | ((on as usize) << i))
}

/// What a pipeline is specialised for: colour format, depth bits (0: none), stencil buffer.
type Target = (ColorFormat, u32, bool);

fn target_of(fb: &Framebuffer) -> Target {
    (fb.color.format, fb.depth.as_ref().map_or(0, |d| d.bits), fb.stencil.is_some())
}

fn view_target(v: &FramebufferView) -> Target {
    (v.format, if v.depth.is_some() { v.depth_bits } else { 0 }, v.stencil.is_some())
}

/// Apply the compiled per-fragment operations to every fragment of `batch`, in order.
/// Fragments outside the framebuffer are dropped. The whole framebuffer as one band through
/// [`process_view`].
pub fn process(p: &FragmentPipeline, fb: &mut Framebuffer, batch: &FragmentBatch) {
    process_view(p, &mut fb.view_mut(), batch);
}

/// [`process`] on the band `view`: fragments are in absolute window coordinates, and one whose
/// pixel is not in the band (a caller bug) is dropped like one outside the framebuffer.
pub fn process_view(p: &FragmentPipeline, view: &mut FramebufferView, batch: &FragmentBatch) {
    let passed = if view_target(view) != p.target {
        let fresh = FragmentPipeline::compile(&p.state, view_target(view));
        run(&fresh, view, batch)
    } else {
        run(p, view, batch)
    };
    if p.state.count_samples && passed > 0 {
        p.samples.0.fetch_add(passed as u64, Ordering::Relaxed);
    }
}

/// One batch through `p` (compiled for `view`'s target); returns how many fragments passed
/// every test when `p` counts them (otherwise a number to ignore).
fn run(p: &FragmentPipeline, view: &mut FramebufferView, batch: &FragmentBatch) -> usize {
    if p.discard_all {
        return 0;
    }
    if let Some((_, kernel)) = p.kernel {
        return kernel(&p.consts, view, batch);
    }
    SCRATCH.with(|cell| match cell.try_borrow_mut() {
        Ok(mut slot) => {
            let w = slot.get_or_insert_with(|| Box::new(Work::new()));
            run_batch(p, view, batch, w)
        }
        Err(_) => run_batch(p, view, batch, &mut Work::new()),
    })
}

thread_local! {
    /// Each thread's scratch batch, so a batch does not zero 10 KiB of arrays before starting.
    static SCRATCH: RefCell<Option<Box<Work>>> = const { RefCell::new(None) };
}

/// The staged path; returns the survivors of the front stages (counted without colour stages
/// only when the pipeline counts samples).
fn run_batch(p: &FragmentPipeline, v: &mut FramebufferView, batch: &FragmentBatch, w: &mut Work) -> usize {
    let n = batch.len.min(BATCH);
    w.n = n;
    w.z[..n].copy_from_slice(&batch.z[..n]);
    w.src[..n].copy_from_slice(&batch.color[..n]);
    for i in 0..n {
        let (x, y) = (batch.x[i], batch.y[i]);
        w.live[i] = v.contains(x, y);
        w.idx[i] = if w.live[i] { v.index(x, y) } else { 0 };
    }
    for stage in &p.front {
        stage(&p.consts, v, w, 0, n);
    }
    if p.color.is_empty() {
        return if p.state.count_samples { w.live[..n].iter().filter(|&&live| live).count() } else { 0 };
    }
    // Pack the survivors together, in order.
    let mut m = 0;
    for i in 0..n {
        if w.live[i] {
            w.idx[m] = w.idx[i];
            w.src[m] = w.src[i];
            m += 1;
        }
    }
    w.n = m;
    let run = |w: &mut Work, v: &mut FramebufferView, s: usize, e: usize| {
        for stage in &p.color {
            stage(&p.consts, v, w, s, e);
        }
    };
    // Fragments in increasing pixel order (a span, the usual case) cannot repeat a pixel.
    if !p.reads_dst || w.idx[..m].windows(2).all(|pair| pair[0] < pair[1]) {
        run(w, v, 0, m);
        return m;
    }
    w.seen.reset();
    let mut start = 0;
    for i in 0..m {
        if !w.seen.insert(w.idx[i]) {
            run(w, v, start, i);
            w.seen.reset();
            w.seen.insert(w.idx[i]);
            start = i;
        }
    }
    run(w, v, start, m);
    m
}

/// A small open-addressing set of pixel indices, to cut a batch into runs without repeats.
/// Emptied by bumping a generation stamp rather than by clearing.
struct PixelSet {
    stamp: [u32; 2 * BATCH],
    idx: [usize; 2 * BATCH],
    generation: u32,
}

impl PixelSet {
    fn new() -> Self {
        PixelSet { stamp: [0; 2 * BATCH], idx: [0; 2 * BATCH], generation: 1 }
    }
    fn reset(&mut self) {
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.stamp = [0; 2 * BATCH];
            self.generation = 1;
        }
    }
    /// Inserts `idx`; false if it was already there.
    fn insert(&mut self, idx: usize) -> bool {
        let mut h = (idx.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 32) % (2 * BATCH);
        while self.stamp[h] == self.generation {
            if self.idx[h] == idx {
                return false;
            }
            h = (h + 1) % (2 * BATCH);
        }
        self.stamp[h] = self.generation;
        self.idx[h] = idx;
        true
    }
}

fn stage_clamp(_: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    for c in &mut w.src[s..e] {
        *c = c.map(clamp01);
    }
}

/// Section 4.1.4; `Q8`: compare as 8-bit stored values (see [`alpha_test_in_8_bits`]).
fn stage_alpha<const F: u8, const Q8: bool>(k: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    for i in s..e {
        w.live[i] &= if Q8 {
            compare::<F, u32>(unorm_from_f32(w.src[i][3], 8), k.alpha_ref8)
        } else {
            compare::<F, f32>(w.src[i][3], k.alpha_ref)
        };
    }
}

/// The comparison with index `f & 7`, for const depth codes.
#[inline(always)]
fn compare_code<T: PartialOrd>(f: u8, a: T, b: T) -> bool {
    match f & 7 {
        0 => compare::<0, T>(a, b),
        1 => compare::<1, T>(a, b),
        2 => compare::<2, T>(a, b),
        3 => compare::<3, T>(a, b),
        4 => compare::<4, T>(a, b),
        5 => compare::<5, T>(a, b),
        6 => compare::<6, T>(a, b),
        _ => compare::<7, T>(a, b),
    }
}

/// Section 4.1.6 without a stencil test. `D`: depth func + 8 if the depth mask is off.
fn stage_depth<const D: u8>(_: &Consts, v: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let bits = v.depth_bits;
    let Some(db) = v.depth.as_deref_mut() else { return };
    for i in s..e {
        if !w.live[i] {
            continue;
        }
        let z_fixed = depth_to_fixed(w.z[i], bits);
        let stored = &mut db[w.idx[i]];
        let pass = compare_code(D, z_fixed, *stored);
        if pass && D < 8 {
            *stored = z_fixed;
        }
        w.live[i] = pass;
    }
}

/// Sections 4.1.5 and 4.1.6 together. `S`: stencil func; `D`: depth func + 8 if the depth mask
/// is off, 16 without a depth test.
fn stage_stencil_depth<const S: u8, const D: u8>(k: &Consts, v: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let depth_bits = v.depth_bits;
    let (r, vm, wm) = (k.stencil_ref, k.stencil_value_mask, k.stencil_write_mask);
    for i in s..e {
        if !w.live[i] {
            continue;
        }
        let idx = w.idx[i];
        let Some(sb) = v.stencil.as_deref_mut() else { return };
        let stored = sb[idx];
        if !compare::<S, u8>(r & vm, stored & vm) {
            sb[idx] = stencil_masked(stored, stencil_op(k.sfail, stored, r), wm);
            w.live[i] = false;
            continue;
        }
        let pass = if D == 16 {
            true
        } else {
            let Some(db) = v.depth.as_deref_mut() else { return };
            let z_fixed = depth_to_fixed(w.z[i], depth_bits);
            let pass = compare_code(D, z_fixed, db[idx]);
            if pass && D < 8 {
                db[idx] = z_fixed;
            }
            pass
        };
        let op = if pass { k.dppass } else { k.dpfail };
        if let Some(sb) = v.stencil.as_deref_mut() {
            sb[idx] = stencil_masked(stored, stencil_op(op, stored, r), wm);
        }
        w.live[i] = pass;
    }
}

fn stage_load_dst<P: Pixel>(_: &Consts, v: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let data = &*v.color;
    for i in s..e {
        let raw = P::load_raw(&data[w.idx[i] * P::BPP..]);
        w.dst_raw[i] = raw;
        if P::BLEND_BITS == 0 {
            w.dst[i] = P::decode(raw);
        } else {
            w.dst_n[i] = P::widen(raw);
        }
    }
}

/// One blend factor into `fs` (WHICH 0: rgb, 1: alpha) or `fd` (2: rgb, 3: alpha); table 4.2.
fn stage_factor<const F: u8, const WHICH: u8>(k: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let f = BlendFactor::ALL[F as usize];
    for i in s..e {
        let out = if WHICH < 2 { &mut w.fs[i] } else { &mut w.fd[i] };
        if WHICH & 1 == 0 {
            let rgb = factor_rgb(f, w.src[i], w.dst[i], k.blend_color);
            out[..3].copy_from_slice(&rgb);
        } else {
            out[3] = factor_alpha(f, w.src[i], w.dst[i], k.blend_color);
        }
    }
}

/// A blend equation (table 4.1) on the RGB or the alpha channel, result into `src`.
fn stage_equation<const E: u8, const ALPHA: bool>(_: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let eq = BlendEquation::ALL[E as usize];
    let channels = if ALPHA { 3..4 } else { 0..3 };
    for i in s..e {
        for c in channels.clone() {
            w.src[i][c] = blend_channel(eq, w.src[i][c], w.fs[i][c], w.dst[i][c], w.fd[i][c]);
        }
    }
}

/// The destination widened to blend integers and the source converted to them.
fn stage_load_blend<P: Pixel>(_: &Consts, v: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let data = &*v.color;
    for i in s..e {
        let raw = P::load_raw(&data[w.idx[i] * P::BPP..]);
        w.dst_raw[i] = raw;
        w.dst_n[i] = P::widen(raw);
        w.src_n[i] = w.src[i].map(|v| unorm_from_f32(v, P::BLEND_BITS));
    }
}

/// One blend factor for all four channels (RGB and alpha share it) into `fs_n` (WHICH 0) or
/// `fd_n` (1).
fn stage_factor4_unorm<const F: u8, const WHICH: u8>(k: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let f = BlendFactor::ALL[F as usize];
    let one = (1u32 << k.blend_bits) - 1;
    for i in s..e {
        let rgb = factor_rgb_unorm(f, w.src_n[i], w.dst_n[i], k.blend_color_n, one);
        let a = factor_alpha_unorm(f, w.src_n[i], w.dst_n[i], k.blend_color_n, one);
        let out = if WHICH == 0 { &mut w.fs_n[i] } else { &mut w.fd_n[i] };
        *out = [rgb[0], rgb[1], rgb[2], a];
    }
}

/// One blend equation for all four channels, result into `out`.
fn stage_equation4_unorm<const E: u8>(k: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let eq = BlendEquation::ALL[E as usize];
    for i in s..e {
        for c in 0..4 {
            w.out[i][c] = blend_channel_unorm(eq, w.src_n[i][c], w.fs_n[i][c], w.dst_n[i][c], w.fd_n[i][c], k.blend_bits);
        }
    }
}

fn stage_narrow_store<P: Pixel>(_: &Consts, v: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let data = &mut *v.color;
    for i in s..e {
        P::store_raw(&mut data[w.idx[i] * P::BPP..], P::narrow(w.out[i]));
    }
}

/// One blend factor on integers into `fs_n` or `fd_n` (WHICH as in [`stage_factor`]).
fn stage_factor_unorm<const F: u8, const WHICH: u8>(k: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let f = BlendFactor::ALL[F as usize];
    let one = (1u32 << k.blend_bits) - 1;
    for i in s..e {
        let out = if WHICH < 2 { &mut w.fs_n[i] } else { &mut w.fd_n[i] };
        if WHICH & 1 == 0 {
            let rgb = factor_rgb_unorm(f, w.src_n[i], w.dst_n[i], k.blend_color_n, one);
            out[..3].copy_from_slice(&rgb);
        } else {
            out[3] = factor_alpha_unorm(f, w.src_n[i], w.dst_n[i], k.blend_color_n, one);
        }
    }
}

/// A blend equation on integers, result into `out` (still at blend width).
fn stage_equation_unorm<const E: u8, const ALPHA: bool>(k: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let eq = BlendEquation::ALL[E as usize];
    let channels = if ALPHA { 3..4 } else { 0..3 };
    for i in s..e {
        for c in channels.clone() {
            w.out[i][c] = blend_channel_unorm(eq, w.src_n[i][c], w.fs_n[i][c], w.dst_n[i][c], w.fd_n[i][c], k.blend_bits);
        }
    }
}

fn stage_narrow<P: Pixel>(_: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    for i in s..e {
        w.out[i] = P::narrow(w.out[i]);
    }
}

fn stage_encode<P: Pixel>(_: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    for i in s..e {
        w.out[i] = P::encode(w.src[i]);
    }
}

/// Section 4.1.10 on the stored integers.
fn stage_logic<const OP: u8>(k: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let op = LogicOp::ALL[OP as usize];
    for i in s..e {
        for c in 0..4 {
            w.out[i][c] = logic_op(op, w.out[i][c], w.dst_raw[i][c]) & k.raw_masks[c];
        }
    }
}

/// Section 4.2.2: channel c is written when bit c of `M` is set, else keeps the stored value.
fn stage_mask<const M: u8>(_: &Consts, _: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    for i in s..e {
        for c in 0..4 {
            if M & (1 << c) == 0 {
                w.out[i][c] = w.dst_raw[i][c];
            }
        }
    }
}

fn stage_encode_store<P: Pixel>(_: &Consts, v: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let data = &mut *v.color;
    for i in s..e {
        P::store_raw(&mut data[w.idx[i] * P::BPP..], P::encode(w.src[i]));
    }
}

fn stage_store<P: Pixel>(_: &Consts, v: &mut FramebufferView, w: &mut Work, s: usize, e: usize) {
    let data = &mut *v.color;
    for i in s..e {
        P::store_raw(&mut data[w.idx[i] * P::BPP..], w.out[i]);
    }
}

mod fused;
#[cfg(test)]
mod tests;
