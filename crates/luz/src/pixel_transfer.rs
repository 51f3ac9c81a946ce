//! Pixel transfer state commands: glPixelTransfer, glPixelMap, glGetPixelMap (OpenGL 1.5
//! section 3.6.3, table 3.2) and glPixelZoom (section 3.6.4).
//!
//! In: typed, decoded values from the C boundary (the map's values already copied out of client
//! memory). Out: `state.pixel_transfer`, `state.pixel_maps`, `state.pixel_zoom`, and the map
//! contents for glGetPixelMap. The operations themselves (luz-pixel's transfer.rs) run in the
//! commands that move pixels: glDrawPixels, glCopyPixels (pixel_rect.rs), glReadPixels
//! (pixels.rs), glTexImage, glTexSubImage and glCopyTex{Sub}Image (textures.rs).
//!
//! Invariants: a command that returns an error changed nothing; all are GL_INVALID_OPERATION
//! between glBegin and glEnd. glPixelTransfer, glPixelMap and glPixelZoom are compiled into
//! display lists (the C boundary submits them), glGetPixelMap is not.
//!
//! Mesa's conversions are followed where the spec leaves room: glPixelTransferf of INDEX_SHIFT
//! and INDEX_OFFSET truncates toward zero (Mesa stores `(GLint) param`), glPixelTransferi takes
//! the integer exactly.

use crate::context::Context;
use crate::get::GetValue;
use luz_core::{gl, GlResult};
use luz_pixel::{PixelMap, PixelTransferParam};

impl Context {
    /// glPixelTransferf.
    pub fn pixel_transfer_f(&mut self, p: PixelTransferParam, value: f32) -> GlResult {
        self.outside_begin_end()?;
        match p {
            PixelTransferParam::IndexShift | PixelTransferParam::IndexOffset => {
                self.state.pixel_transfer.set_i(p, value as i32)
            }
            _ => self.state.pixel_transfer.set(p, value),
        }
        Ok(())
    }

    /// glPixelTransferi.
    pub fn pixel_transfer_i(&mut self, p: PixelTransferParam, value: i32) -> GlResult {
        self.outside_begin_end()?;
        self.state.pixel_transfer.set_i(p, value);
        Ok(())
    }

    /// glPixelMapfv: a size of 0, above MAX_PIXEL_MAP_TABLE, or not a power of two for a map
    /// indexed by an index is InvalidValue; colour maps clamp the values to [0, 1].
    pub fn pixel_map_f(&mut self, map: PixelMap, values: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        self.state.pixel_maps.set_f32(map, values)
    }

    /// glPixelMapuiv: colour maps take v / (2^32 - 1), index maps the integer.
    pub fn pixel_map_u32(&mut self, map: PixelMap, values: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        self.state.pixel_maps.set_u32(map, values)
    }

    /// glPixelMapusv: colour maps take v / 65535, index maps the integer.
    pub fn pixel_map_u16(&mut self, map: PixelMap, values: &[u16]) -> GlResult {
        self.outside_begin_end()?;
        self.state.pixel_maps.set_u16(map, values)
    }

    /// glGetPixelMapfv: the map's entries (GL_PIXEL_MAP_*_SIZE of them).
    pub fn get_pixel_map_f(&self, map: PixelMap) -> GlResult<Vec<f32>> {
        self.outside_begin_end()?;
        Ok(self.state.pixel_maps.get_f32(map).to_vec())
    }

    /// glGetPixelMapuiv: colour entries as round(c (2^32 - 1)), index entries truncated.
    pub fn get_pixel_map_u32(&self, map: PixelMap) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        Ok(self.state.pixel_maps.get_u32(map))
    }

    /// glGetPixelMapusv: colour entries as round(c 65535), index entries truncated to 16 bits.
    pub fn get_pixel_map_u16(&self, map: PixelMap) -> GlResult<Vec<u16>> {
        self.outside_begin_end()?;
        Ok(self.state.pixel_maps.get_u16(map))
    }

    /// glPixelZoom: any factors, negative and zero included (section 3.6.4).
    pub fn pixel_zoom(&mut self, x: f32, y: f32) -> GlResult {
        self.outside_begin_end()?;
        self.state.pixel_zoom = crate::state::raster_pos::PixelZoom { x, y };
        Ok(())
    }
}

/// The glGet values of tables 6.23 and 6.24 (pixel transfer, zoom, map sizes), or `None` for
/// another name.
pub(crate) fn pixel_state_value(s: &crate::state::State, pname: u32) -> Option<GetValue> {
    if let Some(p) = PixelTransferParam::from_gl(pname) {
        let t = &s.pixel_transfer;
        return Some(match p {
            PixelTransferParam::MapColor => GetValue::Bools(vec![t.map_color]),
            PixelTransferParam::MapStencil => GetValue::Bools(vec![t.map_stencil]),
            PixelTransferParam::IndexShift => GetValue::Ints(vec![t.index_shift as i64]),
            PixelTransferParam::IndexOffset => GetValue::Ints(vec![t.index_offset as i64]),
            _ => GetValue::Floats(vec![t.get(p)]),
        });
    }
    if let Some(map) = PixelMap::from_gl_size(pname) {
        return Some(GetValue::Ints(vec![s.pixel_maps.size(map) as i64]));
    }
    match pname {
        gl::ZOOM_X => Some(GetValue::Floats(vec![s.pixel_zoom.x])),
        gl::ZOOM_Y => Some(GetValue::Floats(vec![s.pixel_zoom.y])),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use crate::{Context, ContextConfig, GlError};
    use luz_pixel::{PixelMap, PixelTransferParam};

    fn ctx() -> Context {
        Context::new(ContextConfig::RGBA8_DEPTH24_STENCIL8, None)
    }

    #[test]
    fn transfer_zoom_and_maps_store_and_query() {
        let mut c = ctx();
        c.pixel_transfer_f(PixelTransferParam::IndexShift, -2.7)
            .unwrap();
        c.pixel_transfer_i(PixelTransferParam::IndexOffset, 5)
            .unwrap();
        c.pixel_transfer_f(PixelTransferParam::RedScale, 0.5)
            .unwrap();
        c.pixel_transfer_i(PixelTransferParam::MapColor, 1).unwrap();
        let t = c.state.pixel_transfer;
        assert_eq!(
            (t.index_shift, t.index_offset, t.scale[0], t.map_color),
            (-2, 5, 0.5, true)
        );
        assert_eq!(c.get(luz_core::gl::INDEX_SHIFT).unwrap().to_ints(), [-2]);
        assert_eq!(c.get(luz_core::gl::RED_SCALE).unwrap().to_floats(), [0.5]);
        assert_eq!(c.get(luz_core::gl::MAP_COLOR).unwrap().to_ints(), [1]);
        c.pixel_zoom(-2.0, 0.5).unwrap();
        assert_eq!(c.get(luz_core::gl::ZOOM_X).unwrap().to_floats(), [-2.0]);
        assert_eq!(c.get(luz_core::gl::ZOOM_Y).unwrap().to_floats(), [0.5]);
        c.pixel_map_u16(PixelMap::GToG, &[0, 65535, 32768]).unwrap();
        assert_eq!(
            c.get(luz_core::gl::PIXEL_MAP_G_TO_G_SIZE)
                .unwrap()
                .to_ints(),
            [3]
        );
        assert_eq!(
            c.get_pixel_map_u16(PixelMap::GToG).unwrap(),
            [0, 65535, 32768]
        );
        assert_eq!(
            c.pixel_map_f(PixelMap::SToS, &[1.0; 3]),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.get(luz_core::gl::PIXEL_MAP_S_TO_S_SIZE)
                .unwrap()
                .to_ints(),
            [1]
        );
        c.pixel_map_u32(PixelMap::IToI, &[7, 9]).unwrap();
        assert_eq!(c.get_pixel_map_f(PixelMap::IToI).unwrap(), [7.0, 9.0]);
    }
}
