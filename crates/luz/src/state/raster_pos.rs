//! The current raster position (OpenGL 1.5 section 2.13, state table 6.5) and the pixel state that
//! glDrawPixels, glCopyPixels and glBitmap read (pixel zoom, table 6.17), with the spec's defaults.
//!
//! In: glRasterPos / glWindowPos store here (raster_pos.rs); glPixelZoom stores the zoom. Out: the
//! values pixel rectangles and bitmaps are drawn with, and glGet's CURRENT_RASTER_* values.
//! Invariant: `window` is in window coordinates (x, y in pixels, z in [0, 1]) and `clip_w` is the
//! clip-space w the position had (1 for glWindowPos); when `valid` is false the other values are
//! whatever they were when the position became invalid (the spec leaves them undefined; Mesa
//! keeps them), and pixel commands draw nothing.

use crate::limits::MAX_TEXTURE_UNITS;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPos {
    pub valid: bool,
    /// Window x, y, z (z in [0, 1] after the depth range).
    pub window: [f32; 3],
    /// The clip-space w (CURRENT_RASTER_POSITION's fourth value).
    pub clip_w: f32,
    /// CURRENT_RASTER_DISTANCE: the eye-space distance (or the fog coordinate, when the fog
    /// coordinate source is FOG_COORDINATE).
    pub distance: f32,
    pub color: [f32; 4],
    pub secondary_color: [f32; 4],
    pub index: f32,
    pub tex_coords: [[f32; 4]; MAX_TEXTURE_UNITS],
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos {
            valid: true,
            window: [0.0, 0.0, 0.0],
            clip_w: 1.0,
            distance: 0.0,
            color: [1.0, 1.0, 1.0, 1.0],
            secondary_color: [0.0, 0.0, 0.0, 1.0],
            index: 1.0,
            tex_coords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
        }
    }
}

/// glPixelZoom's factors (section 3.6.4), 1 by default.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelZoom {
    pub x: f32,
    pub y: f32,
}

impl Default for PixelZoom {
    fn default() -> Self {
        PixelZoom { x: 1.0, y: 1.0 }
    }
}
