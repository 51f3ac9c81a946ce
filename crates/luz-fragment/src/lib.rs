//! luz-fragment: the framebuffer and everything from a fragment's final colour onward.
//!
//! OpenGL 1.5 chapter 4: the per-fragment operations of section 4.1 (scissor is the engine's:
//! it clips fragments to the scissor box before they arrive; alpha test, stencil test, depth
//! test, blending, no dithering (like llvmpipe), logic op), the whole-framebuffer operations of
//! section 4.2 (colour, depth and stencil masks, clear, the accumulation buffer), the source
//! values of section 4.3 (reading pixels), plus fog (section 3.10) as a colour function and the
//! copy into an OSMesa user buffer.
//!
//! In: fragments in primitive order, in batches of [`BATCH`], with window x, y inside the
//! framebuffer, window depth in [0, 1] and an RGBA colour after texturing, colour sum and fog.
//! Out: the framebuffer's buffers. Invariants: [`process`] and [`process_reference`] give the
//! same bits; [`process_view`] on the bands of [`Framebuffer::bands_mut`] (one thread per band if
//! the caller likes) gives the same bits as [`process`] on the whole; nothing here panics on any
//! value a GL caller can give; sizes are checked before anything is allocated.

pub mod accum;
pub mod clear;
pub mod export;
pub mod fog;
pub mod format;
pub mod framebuffer;
pub mod ops;
pub mod pipeline;
pub mod pixels;
pub mod reference;
pub mod state;
pub mod view;

pub use accum::{accum, AccumOp};
pub use clear::{clear, ClearMask, Rect};
pub use export::{export, UserFormat};
pub use fog::{apply_fog, fog_factor, FogMode};
pub use format::ColorFormat;
pub use framebuffer::{
    depth_from_fixed, depth_to_fixed, osmesa_depth_stencil_bits, AccumBuffer, Bits, ColorBuffer, ColorBufferId, DepthBuffer,
    Framebuffer, StencilBuffer,
};
pub use pipeline::{process, process_view, FragmentPipeline};
pub use pixels::{read_depth, read_rgba, read_rgba8, read_stencil, write_depth, write_rgba, write_stencil};
pub use reference::process_reference;
pub use state::{BlendEquation, BlendFactor, BlendState, FragmentOpsState, LogicOp, StencilOp, StencilState};
pub use view::FramebufferView;

/// How many fragments a [`FragmentBatch`] holds.
pub const BATCH: usize = 64;

/// Up to [`BATCH`] fragments in primitive order. Entries at `len` and beyond are ignored.
#[derive(Clone, Debug)]
pub struct FragmentBatch {
    pub len: usize,
    /// Window x, inside the framebuffer (a fragment outside is dropped).
    pub x: [i32; BATCH],
    /// Window y, row 0 at the bottom.
    pub y: [i32; BATCH],
    /// Window depth in [0, 1] (clamped when converted).
    pub z: [f32; BATCH],
    /// RGBA after texturing, colour sum and fog; may be outside [0, 1]: it is clamped here.
    pub color: [[f32; 4]; BATCH],
}

impl Default for FragmentBatch {
    fn default() -> Self {
        FragmentBatch { len: 0, x: [0; BATCH], y: [0; BATCH], z: [0.0; BATCH], color: [[0.0; 4]; BATCH] }
    }
}

impl FragmentBatch {
    pub fn new() -> Self {
        Self::default()
    }
    /// Adds a fragment; false (and nothing added) when the batch is full.
    pub fn push(&mut self, x: i32, y: i32, z: f32, color: [f32; 4]) -> bool {
        if self.len >= BATCH {
            return false;
        }
        let i = self.len;
        self.x[i] = x;
        self.y[i] = y;
        self.z[i] = z;
        self.color[i] = color;
        self.len += 1;
        true
    }
    /// Adds fragments (x, y), (x + 1, y), ... with one depth and colour, as many as fit (at
    /// most `n`); returns how many were added. For spans of constant fragments (points).
    pub fn push_run(&mut self, x: i32, y: i32, n: usize, z: f32, color: [f32; 4]) -> usize {
        let start = self.len;
        let k = n.min(BATCH - start);
        for (i, px) in self.x[start..start + k].iter_mut().enumerate() {
            *px = x.wrapping_add(i as i32);
        }
        self.y[start..start + k].fill(y);
        self.z[start..start + k].fill(z);
        self.color[start..start + k].fill(color);
        self.len += k;
        k
    }
    pub fn is_full(&self) -> bool {
        self.len >= BATCH
    }
    pub fn clear(&mut self) {
        self.len = 0;
    }
}

#[cfg(test)]
mod batch_tests {
    use super::*;

    #[test]
    fn push_run_fills_what_fits_in_order() {
        let mut b = FragmentBatch::new();
        assert!(b.push(7, 7, 0.25, [1.0; 4]));
        // 100 asked, 63 fit after the one fragment already there.
        assert_eq!(b.push_run(10, 3, 100, 0.5, [0.0, 1.0, 0.0, 1.0]), BATCH - 1);
        assert!(b.is_full());
        assert_eq!((b.x[0], b.x[1], b.x[BATCH - 1]), (7, 10, 10 + BATCH as i32 - 2));
        assert!(b.y[1..].iter().all(|&y| y == 3) && b.z[1..].iter().all(|&z| z == 0.5));
        assert_eq!(b.color[BATCH - 1], [0.0, 1.0, 0.0, 1.0]);
        assert_eq!(b.push_run(0, 0, 5, 0.0, [0.0; 4]), 0);
        b.clear();
        assert_eq!(b.push_run(0, 0, 5, 0.0, [0.0; 4]), 5);
        assert_eq!(b.len, 5);
    }
}
