//! Pixel transfer operations (OpenGL 1.5 section 3.6.3 for glPixelTransfer and glPixelMap state,
//! table 3.2; section 3.6.5 for the operations), without the imaging subset.
//!
//! In: [`PixelTransfer`] and [`PixelMaps`] state, and the values the unpack functions produce
//! (or, for glReadPixels and glCopyPixels, the values read from the framebuffer). Out: the same
//! values after the operations, in place:
//! - [`transfer_rgba`]: component scale and bias, then, with MAP_COLOR, the R_TO_R .. A_TO_A
//!   lookups ("RGBA to RGBA lookup": clamp to [0, 1], index round(c (size - 1)), as Mesa does).
//! - [`transfer_depth`]: depth scale and bias.
//! - [`transfer_index`]: INDEX_SHIFT and INDEX_OFFSET (colour indices and stencil alike).
//! - [`index_to_rgba`]: "Color index lookup" in RGBA mode, I_TO_R .. I_TO_A, index masked by
//!   size - 1.
//! - [`transfer_stencil`]: shift and offset, then with MAP_STENCIL the S_TO_S lookup.
//!
//! The final clamp to [0, 1] of colours and depths (section 3.6.5 "Final conversion", or the
//! texture's internal-format conversion) is the caller's next step. [`PixelTransfer::is_identity_rgba`]
//! and friends let a caller skip a pass that would change nothing.
//! Indices are the integers unpacking produced (Mesa's choice too: a FLOAT index loses its
//! fraction on unpack); shifts are logical on 32 bits, a shift of 32 or more gives 0.
//! Invariant: every map has 1 to [`MAX_PIXEL_MAP_TABLE`] entries, a power of two for the maps
//! indexed by an index; colour maps hold values in [0, 1].

use luz_core::{gl, GlError, GlResult};

/// GL_MAX_PIXEL_MAP_TABLE, as Mesa has it.
pub const MAX_PIXEL_MAP_TABLE: usize = 256;

/// A glPixelTransfer parameter (table 3.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PixelTransferParam {
    MapColor,
    MapStencil,
    IndexShift,
    IndexOffset,
    RedScale,
    GreenScale,
    BlueScale,
    AlphaScale,
    RedBias,
    GreenBias,
    BlueBias,
    AlphaBias,
    DepthScale,
    DepthBias,
}

impl PixelTransferParam {
    pub fn from_gl(e: u32) -> Option<PixelTransferParam> {
        use PixelTransferParam::*;
        Some(match e {
            gl::MAP_COLOR => MapColor,
            gl::MAP_STENCIL => MapStencil,
            gl::INDEX_SHIFT => IndexShift,
            gl::INDEX_OFFSET => IndexOffset,
            gl::RED_SCALE => RedScale,
            gl::GREEN_SCALE => GreenScale,
            gl::BLUE_SCALE => BlueScale,
            gl::ALPHA_SCALE => AlphaScale,
            gl::RED_BIAS => RedBias,
            gl::GREEN_BIAS => GreenBias,
            gl::BLUE_BIAS => BlueBias,
            gl::ALPHA_BIAS => AlphaBias,
            gl::DEPTH_SCALE => DepthScale,
            gl::DEPTH_BIAS => DepthBias,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> u32 {
        use PixelTransferParam::*;
        match self {
            MapColor => gl::MAP_COLOR,
            MapStencil => gl::MAP_STENCIL,
            IndexShift => gl::INDEX_SHIFT,
            IndexOffset => gl::INDEX_OFFSET,
            RedScale => gl::RED_SCALE,
            GreenScale => gl::GREEN_SCALE,
            BlueScale => gl::BLUE_SCALE,
            AlphaScale => gl::ALPHA_SCALE,
            RedBias => gl::RED_BIAS,
            GreenBias => gl::GREEN_BIAS,
            BlueBias => gl::BLUE_BIAS,
            AlphaBias => gl::ALPHA_BIAS,
            DepthScale => gl::DEPTH_SCALE,
            DepthBias => gl::DEPTH_BIAS,
        }
    }
}

/// glPixelTransfer state. `Default` is table 3.2's: no maps, no shift or offset, scales 1,
/// biases 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelTransfer {
    pub map_color: bool,
    pub map_stencil: bool,
    pub index_shift: i32,
    pub index_offset: i32,
    /// RED_SCALE, GREEN_SCALE, BLUE_SCALE, ALPHA_SCALE.
    pub scale: [f32; 4],
    /// RED_BIAS, GREEN_BIAS, BLUE_BIAS, ALPHA_BIAS.
    pub bias: [f32; 4],
    pub depth_scale: f32,
    pub depth_bias: f32,
}

impl Default for PixelTransfer {
    fn default() -> Self {
        PixelTransfer {
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
        }
    }
}

impl PixelTransfer {
    /// glPixelTransferf. Booleans take `value != 0`; the integer parameters take the value
    /// rounded to nearest (as glPixelTransferf's conversion to integer state does), saturating.
    /// No value is an error.
    pub fn set(&mut self, p: PixelTransferParam, value: f32) {
        use PixelTransferParam::*;
        let int = value.round() as i32;
        match p {
            MapColor => self.map_color = value != 0.0,
            MapStencil => self.map_stencil = value != 0.0,
            IndexShift => self.index_shift = int,
            IndexOffset => self.index_offset = int,
            RedScale => self.scale[0] = value,
            GreenScale => self.scale[1] = value,
            BlueScale => self.scale[2] = value,
            AlphaScale => self.scale[3] = value,
            RedBias => self.bias[0] = value,
            GreenBias => self.bias[1] = value,
            BlueBias => self.bias[2] = value,
            AlphaBias => self.bias[3] = value,
            DepthScale => self.depth_scale = value,
            DepthBias => self.depth_bias = value,
        }
    }

    /// glPixelTransferi: as [`PixelTransfer::set`], with integer parameters taken exactly.
    pub fn set_i(&mut self, p: PixelTransferParam, value: i32) {
        match p {
            PixelTransferParam::IndexShift => self.index_shift = value,
            PixelTransferParam::IndexOffset => self.index_offset = value,
            _ => self.set(p, value as f32),
        }
    }

    /// glGetFloatv of a transfer parameter (booleans as 0 or 1).
    pub fn get(&self, p: PixelTransferParam) -> f32 {
        use PixelTransferParam::*;
        match p {
            MapColor => self.map_color as i32 as f32,
            MapStencil => self.map_stencil as i32 as f32,
            IndexShift => self.index_shift as f32,
            IndexOffset => self.index_offset as f32,
            RedScale => self.scale[0],
            GreenScale => self.scale[1],
            BlueScale => self.scale[2],
            AlphaScale => self.scale[3],
            RedBias => self.bias[0],
            GreenBias => self.bias[1],
            BlueBias => self.bias[2],
            AlphaBias => self.bias[3],
            DepthScale => self.depth_scale,
            DepthBias => self.depth_bias,
        }
    }

    /// Whether [`transfer_rgba`] would change nothing.
    pub fn is_identity_rgba(&self) -> bool {
        !self.map_color && self.scale == [1.0; 4] && self.bias == [0.0; 4]
    }

    /// Whether [`transfer_depth`] would change nothing.
    pub fn is_identity_depth(&self) -> bool {
        self.depth_scale == 1.0 && self.depth_bias == 0.0
    }

    /// Whether [`transfer_stencil`] would change nothing.
    pub fn is_identity_stencil(&self) -> bool {
        !self.map_stencil && self.index_shift == 0 && self.index_offset == 0
    }
}

/// The ten pixel maps of glPixelMap (section 3.6.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PixelMap {
    IToI,
    SToS,
    IToR,
    IToG,
    IToB,
    IToA,
    RToR,
    GToG,
    BToB,
    AToA,
}

impl PixelMap {
    pub fn from_gl(e: u32) -> Option<PixelMap> {
        use PixelMap::*;
        Some(match e {
            gl::PIXEL_MAP_I_TO_I => IToI,
            gl::PIXEL_MAP_S_TO_S => SToS,
            gl::PIXEL_MAP_I_TO_R => IToR,
            gl::PIXEL_MAP_I_TO_G => IToG,
            gl::PIXEL_MAP_I_TO_B => IToB,
            gl::PIXEL_MAP_I_TO_A => IToA,
            gl::PIXEL_MAP_R_TO_R => RToR,
            gl::PIXEL_MAP_G_TO_G => GToG,
            gl::PIXEL_MAP_B_TO_B => BToB,
            gl::PIXEL_MAP_A_TO_A => AToA,
            _ => return None,
        })
    }

    /// Decodes a GL_PIXEL_MAP_*_SIZE query name.
    pub fn from_gl_size(e: u32) -> Option<PixelMap> {
        use PixelMap::*;
        Some(match e {
            gl::PIXEL_MAP_I_TO_I_SIZE => IToI,
            gl::PIXEL_MAP_S_TO_S_SIZE => SToS,
            gl::PIXEL_MAP_I_TO_R_SIZE => IToR,
            gl::PIXEL_MAP_I_TO_G_SIZE => IToG,
            gl::PIXEL_MAP_I_TO_B_SIZE => IToB,
            gl::PIXEL_MAP_I_TO_A_SIZE => IToA,
            gl::PIXEL_MAP_R_TO_R_SIZE => RToR,
            gl::PIXEL_MAP_G_TO_G_SIZE => GToG,
            gl::PIXEL_MAP_B_TO_B_SIZE => BToB,
            gl::PIXEL_MAP_A_TO_A_SIZE => AToA,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> u32 {
        use PixelMap::*;
        match self {
            IToI => gl::PIXEL_MAP_I_TO_I,
            SToS => gl::PIXEL_MAP_S_TO_S,
            IToR => gl::PIXEL_MAP_I_TO_R,
            IToG => gl::PIXEL_MAP_I_TO_G,
            IToB => gl::PIXEL_MAP_I_TO_B,
            IToA => gl::PIXEL_MAP_I_TO_A,
            RToR => gl::PIXEL_MAP_R_TO_R,
            GToG => gl::PIXEL_MAP_G_TO_G,
            BToB => gl::PIXEL_MAP_B_TO_B,
            AToA => gl::PIXEL_MAP_A_TO_A,
        }
    }

    /// Whether the map is looked up by an index (its size must be a power of two).
    pub fn indexed_by_index(self) -> bool {
        matches!(
            self,
            PixelMap::IToI
                | PixelMap::SToS
                | PixelMap::IToR
                | PixelMap::IToG
                | PixelMap::IToB
                | PixelMap::IToA
        )
    }

    /// Whether the map's values are indices (I_TO_I, S_TO_S) rather than colour components.
    pub fn holds_indices(self) -> bool {
        matches!(self, PixelMap::IToI | PixelMap::SToS)
    }

    fn slot(self) -> usize {
        self as usize
    }
}

/// The contents of the ten maps. `Default`: each one entry of 0 (section 3.6.3).
#[derive(Clone, Debug, PartialEq)]
pub struct PixelMaps {
    maps: [Vec<f32>; 10],
}

impl Default for PixelMaps {
    fn default() -> Self {
        PixelMaps {
            maps: std::array::from_fn(|_| vec![0.0]),
        }
    }
}

impl PixelMaps {
    fn check_size(map: PixelMap, size: usize) -> GlResult {
        if size == 0
            || size > MAX_PIXEL_MAP_TABLE
            || (map.indexed_by_index() && !size.is_power_of_two())
        {
            return Err(GlError::InvalidValue);
        }
        Ok(())
    }

    /// glPixelMapfv: colour maps clamp each value to [0, 1]; index maps keep it. A size of 0, one
    /// above [`MAX_PIXEL_MAP_TABLE`], or not a power of two for an index-indexed map is
    /// `InvalidValue`, and the map is unchanged.
    pub fn set_f32(&mut self, map: PixelMap, values: &[f32]) -> GlResult {
        Self::check_size(map, values.len())?;
        let held = map.holds_indices();
        self.maps[map.slot()] = values
            .iter()
            .map(|&v| {
                if held {
                    v
                } else if v > 0.0 {
                    v.min(1.0)
                } else {
                    0.0
                }
            })
            .collect();
        Ok(())
    }

    /// glPixelMapuiv: colour maps take `v / (2^32 - 1)`; index maps take the integer.
    pub fn set_u32(&mut self, map: PixelMap, values: &[u32]) -> GlResult {
        Self::check_size(map, values.len())?;
        let held = map.holds_indices();
        self.maps[map.slot()] = values
            .iter()
            .map(|&v| {
                if held {
                    v as f32
                } else {
                    (v as f64 / u32::MAX as f64) as f32
                }
            })
            .collect();
        Ok(())
    }

    /// glPixelMapusv: colour maps take `v / 65535`; index maps take the integer.
    pub fn set_u16(&mut self, map: PixelMap, values: &[u16]) -> GlResult {
        Self::check_size(map, values.len())?;
        let held = map.holds_indices();
        self.maps[map.slot()] = values
            .iter()
            .map(|&v| if held { v as f32 } else { v as f32 / 65535.0 })
            .collect();
        Ok(())
    }

    /// glGetPixelMapfv: the stored values.
    pub fn get_f32(&self, map: PixelMap) -> &[f32] {
        &self.maps[map.slot()]
    }

    /// glGetPixelMapuiv: colour values as trunc(f (2^32 - 1)) (Mesa's FLOAT_TO_UINT, in
    /// double; table 4.7 leaves the rounding open), indices truncated.
    pub fn get_u32(&self, map: PixelMap) -> Vec<u32> {
        let held = map.holds_indices();
        self.maps[map.slot()]
            .iter()
            .map(|&v| {
                if held {
                    v as i64 as u32
                } else {
                    (v as f64 * u32::MAX as f64) as u32
                }
            })
            .collect()
    }

    /// glGetPixelMapusv: colour values by table 4.7 (round(f 65535)), indices truncated to 16 bits.
    pub fn get_u16(&self, map: PixelMap) -> Vec<u16> {
        let held = map.holds_indices();
        self.maps[map.slot()]
            .iter()
            .map(|&v| {
                if held {
                    v as i64 as u16
                } else {
                    crate::convert::float_to_unorm(v, 16) as u16
                }
            })
            .collect()
    }

    /// GL_PIXEL_MAP_*_SIZE.
    pub fn size(&self, map: PixelMap) -> usize {
        self.maps[map.slot()].len()
    }

    /// Entry `index & (size - 1)` of an index-indexed map.
    #[inline]
    fn by_index(&self, map: PixelMap, index: u32) -> f32 {
        let m = &self.maps[map.slot()];
        m[index as usize & (m.len() - 1)]
    }

    /// Entry round(clamp(c) (size - 1)) of a colour-indexed map.
    #[inline]
    fn by_component(&self, map: PixelMap, c: f32) -> f32 {
        let m = &self.maps[map.slot()];
        let c = if c > 0.0 { c.min(1.0) } else { 0.0 };
        m[((c * (m.len() - 1) as f32).round() as usize).min(m.len() - 1)]
    }
}

/// Section 3.6.5 "Arithmetic on Components" and "RGBA to RGBA Lookup", in place.
pub fn transfer_rgba(t: &PixelTransfer, maps: &PixelMaps, pixels: &mut [[f32; 4]]) {
    if t.is_identity_rgba() {
        return;
    }
    const COLOR_MAPS: [PixelMap; 4] = [
        PixelMap::RToR,
        PixelMap::GToG,
        PixelMap::BToB,
        PixelMap::AToA,
    ];
    for px in pixels.iter_mut() {
        for (i, c) in px.iter_mut().enumerate() {
            *c = *c * t.scale[i] + t.bias[i];
            if t.map_color {
                *c = maps.by_component(COLOR_MAPS[i], *c);
            }
        }
    }
}

/// Section 3.6.5 "Arithmetic on Components" for depth: `z * DEPTH_SCALE + DEPTH_BIAS`, in place.
pub fn transfer_depth(t: &PixelTransfer, depths: &mut [f32]) {
    if t.is_identity_depth() {
        return;
    }
    for z in depths.iter_mut() {
        *z = *z * t.depth_scale + t.depth_bias;
    }
}

/// Section 3.6.5 "Arithmetic on Indices": shift left by INDEX_SHIFT (right when negative), then
/// add INDEX_OFFSET, on 32 bits wrapping, in place.
pub fn transfer_index(t: &PixelTransfer, indices: &mut [u32]) {
    if t.index_shift == 0 && t.index_offset == 0 {
        return;
    }
    let shift = t.index_shift;
    for i in indices.iter_mut() {
        let shifted = if shift >= 0 {
            i.checked_shl(shift as u32).unwrap_or(0)
        } else {
            i.checked_shr(shift.unsigned_abs()).unwrap_or(0)
        };
        *i = shifted.wrapping_add(t.index_offset as u32);
    }
}

/// Section 3.6.5 "Color Index Lookup" (RGBA mode): each index, after [`transfer_index`], becomes
/// (I_TO_R, I_TO_G, I_TO_B, I_TO_A) at `index & (size - 1)`. Replaces `out`.
pub fn index_to_rgba(maps: &PixelMaps, indices: &[u32], out: &mut Vec<[f32; 4]>) {
    out.clear();
    out.extend(indices.iter().map(|&i| {
        [
            maps.by_index(PixelMap::IToR, i),
            maps.by_index(PixelMap::IToG, i),
            maps.by_index(PixelMap::IToB, i),
            maps.by_index(PixelMap::IToA, i),
        ]
    }));
}

/// Section 3.6.5 for stencil indices: [`transfer_index`], then with MAP_STENCIL each index is
/// replaced by S_TO_S at `index & (size - 1)` (the entry's integer part), in place.
pub fn transfer_stencil(t: &PixelTransfer, maps: &PixelMaps, stencils: &mut [u32]) {
    transfer_index(t, stencils);
    if t.map_stencil {
        for s in stencils.iter_mut() {
            *s = maps.by_index(PixelMap::SToS, *s) as i64 as u32;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_follow_table_3_2_and_the_map_defaults() {
        let t = PixelTransfer::default();
        assert!(t.is_identity_rgba() && t.is_identity_depth() && t.is_identity_stencil());
        assert_eq!(t.get(PixelTransferParam::AlphaScale), 1.0);
        let m = PixelMaps::default();
        assert_eq!(m.size(PixelMap::IToA), 1);
        assert_eq!(m.get_f32(PixelMap::RToR), [0.0]);
    }

    #[test]
    fn params_decode_and_set() {
        for e in [
            gl::MAP_COLOR,
            gl::INDEX_SHIFT,
            gl::GREEN_BIAS,
            gl::DEPTH_SCALE,
            gl::ALPHA_SCALE,
        ] {
            assert_eq!(PixelTransferParam::from_gl(e).unwrap().to_gl(), e);
        }
        assert_eq!(PixelTransferParam::from_gl(gl::RGBA), None);
        let mut t = PixelTransfer::default();
        t.set(PixelTransferParam::IndexShift, -2.6);
        t.set(PixelTransferParam::MapStencil, 1.0);
        t.set(PixelTransferParam::BlueBias, 0.25);
        t.set_i(PixelTransferParam::IndexOffset, i32::MAX);
        assert_eq!(
            (t.index_shift, t.map_stencil, t.bias[2], t.index_offset),
            (-3, true, 0.25, i32::MAX)
        );
        assert_eq!(t.get(PixelTransferParam::MapStencil), 1.0);
    }

    #[test]
    fn map_sizes_are_validated() {
        let mut m = PixelMaps::default();
        assert_eq!(
            m.set_f32(PixelMap::IToR, &[0.0; 3]),
            Err(GlError::InvalidValue)
        );
        assert_eq!(m.set_f32(PixelMap::SToS, &[]), Err(GlError::InvalidValue));
        assert_eq!(
            m.set_f32(PixelMap::RToR, &[0.0; 257]),
            Err(GlError::InvalidValue)
        );
        assert_eq!(m, PixelMaps::default());
        m.set_f32(PixelMap::RToR, &[0.0; 3]).unwrap();
        m.set_u16(PixelMap::IToI, &[0; 256]).unwrap();
        assert_eq!((m.size(PixelMap::RToR), m.size(PixelMap::IToI)), (3, 256));
        assert_eq!(
            PixelMap::from_gl_size(gl::PIXEL_MAP_B_TO_B_SIZE),
            Some(PixelMap::BToB)
        );
        assert_eq!(
            PixelMap::from_gl(PixelMap::AToA.to_gl()),
            Some(PixelMap::AToA)
        );
    }

    #[test]
    fn map_values_convert_by_kind() {
        let mut m = PixelMaps::default();
        m.set_f32(PixelMap::GToG, &[-1.0, 0.5, 2.0, 0.25]).unwrap();
        assert_eq!(m.get_f32(PixelMap::GToG), [0.0, 0.5, 1.0, 0.25]);
        m.set_f32(PixelMap::IToI, &[-1.0, 7.5]).unwrap();
        assert_eq!(m.get_f32(PixelMap::IToI), [-1.0, 7.5]);
        m.set_u16(PixelMap::IToR, &[65535, 0]).unwrap();
        assert_eq!(m.get_f32(PixelMap::IToR), [1.0, 0.0]);
        m.set_u32(PixelMap::SToS, &[3, 300]).unwrap();
        assert_eq!(m.get_u32(PixelMap::SToS), [3, 300]);
        m.set_u32(PixelMap::AToA, &[u32::MAX, 0]).unwrap();
        assert_eq!(m.get_u32(PixelMap::AToA), [u32::MAX, 0]);
        assert_eq!(m.get_u16(PixelMap::GToG), [0, 32768, 65535, 16384]);
        // 0.2f is 0.200000003: 858993471.8 truncated, as Mesa.
        m.set_f32(PixelMap::RToR, &[0.2]).unwrap();
        assert_eq!(m.get_u32(PixelMap::RToR), [858993471]);
    }

    #[test]
    fn rgba_scale_bias_then_map() {
        let mut t = PixelTransfer {
            scale: [2.0, 1.0, 0.5, 1.0],
            bias: [0.0, 0.25, 0.0, -1.0],
            ..Default::default()
        };
        let maps = PixelMaps::default();
        let mut px = [[0.25, 0.5, 1.0, 1.0]];
        transfer_rgba(&t, &maps, &mut px);
        assert_eq!(px, [[0.5, 0.75, 0.5, 0.0]]);
        // A 3-entry R_TO_R map: 0.3 → round(0.6) = entry 1; 0.8 → round(1.6) = entry 2.
        let mut maps = PixelMaps::default();
        maps.set_f32(PixelMap::RToR, &[0.1, 0.2, 0.3]).unwrap();
        maps.set_f32(PixelMap::AToA, &[1.0]).unwrap();
        t = PixelTransfer {
            map_color: true,
            ..Default::default()
        };
        let mut px = [
            [0.3, 0.0, 0.0, 0.0],
            [0.8, 0.0, 0.0, 0.0],
            [-5.0, 0.0, 0.0, 0.0],
            [7.0, 0.0, 0.0, 0.0],
        ];
        transfer_rgba(&t, &maps, &mut px);
        assert_eq!(px.map(|p| p[0]), [0.2, 0.3, 0.1, 0.3]);
        assert_eq!(px.map(|p| p[3]), [1.0; 4]);
        assert_eq!(px[0][1], 0.0); // G_TO_G is the default single 0
    }

    #[test]
    fn depth_scale_bias() {
        let t = PixelTransfer {
            depth_scale: 0.5,
            depth_bias: 0.25,
            ..Default::default()
        };
        let mut z = [0.0, 1.0, 0.5];
        transfer_depth(&t, &mut z);
        assert_eq!(z, [0.25, 0.75, 0.5]);
    }

    #[test]
    fn index_shift_offset_and_lookups() {
        let mut t = PixelTransfer {
            index_shift: 2,
            index_offset: -1,
            ..Default::default()
        };
        let mut idx = [1, 3, 0];
        transfer_index(&t, &mut idx);
        assert_eq!(idx, [3, 11, u32::MAX]);
        t.index_shift = -1;
        t.index_offset = 0;
        let mut idx = [7, 1];
        transfer_index(&t, &mut idx);
        assert_eq!(idx, [3, 0]);
        t.index_shift = 40;
        let mut idx = [7];
        transfer_index(&t, &mut idx);
        assert_eq!(idx, [0]);

        let mut maps = PixelMaps::default();
        maps.set_f32(PixelMap::IToR, &[0.0, 0.25, 0.5, 1.0])
            .unwrap();
        maps.set_f32(PixelMap::IToA, &[1.0, 0.0]).unwrap();
        let mut rgba = Vec::new();
        index_to_rgba(&maps, &[2, 5, 3], &mut rgba);
        assert_eq!(
            rgba,
            [
                [0.5, 0.0, 0.0, 1.0],
                [0.25, 0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0, 0.0]
            ]
        );

        maps.set_u32(PixelMap::SToS, &[10, 20]).unwrap();
        let t = PixelTransfer {
            map_stencil: true,
            index_offset: 1,
            ..Default::default()
        };
        let mut s = [0, 1, 4];
        transfer_stencil(&t, &maps, &mut s);
        assert_eq!(s, [20, 10, 20]);
    }
}
