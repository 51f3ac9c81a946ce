//! Per-draw set-up of rasterization and shading from the state, and the whole-framebuffer
//! commands glClear, glAccum, glFlush and glFinish (OpenGL 1.5 sections 3, 4.2, 5.5).
//!
//! In: the state at draw time. Out: a [`RenderSetup`] (everything the rasterizer and the
//! shading loop read, so they never read GL state), and the draw itself.

use crate::context::Context;
use crate::pipeline::raster::RenderSetup;
use crate::pipeline::shade::{FogShade, PlaneLayout, ShadeSetup, UnitShade};
use crate::pipeline::{render, DrawSetup, ProcessedVertices};
use crate::state::raster::PrimitiveMode;
use crate::state::textures::target_index;
use luz_core::{GlError, GlResult};
use luz_fragment::{ClearMask, FragmentPipeline};
use luz_raster::{LineStipple, Rect};
use luz_texture::Texture;
use std::sync::{Arc, RwLock, RwLockReadGuard};

impl Context {
    /// The rectangle fragments may land in: the framebuffer, cut by the scissor box if enabled.
    pub(crate) fn draw_rect(&self) -> Rect {
        let Some(fb) = self.fb.as_ref() else { return Rect::EMPTY };
        let (width, height) = {
            let fb = fb.lock();
            (fb.width, fb.height)
        };
        let full = Rect::new(0, 0, width as i32, height as i32);
        if self.state.ops.scissor_enabled {
            let [x, y, w, h] = self.state.ops.scissor;
            full.intersect(&Rect::new(x, y, x.saturating_add(w), y.saturating_add(h)))
        } else {
            full
        }
    }

    /// Rasterizes processed vertices.
    pub(crate) fn render_processed(&mut self, setup: &DrawSetup, mode: PrimitiveMode, pv: &mut ProcessedVertices, idx: &[u32]) {
        let st = &self.state;
        // The textures of the units in use, locked for reading for the whole draw.
        let mut bound: Vec<(usize, Arc<RwLock<Texture>>)> = Vec::new();
        for (u, unit) in st.textures.units.iter().enumerate() {
            if setup.layout.tex[u].is_none() {
                continue;
            }
            if let Some(t) = unit.active_target() {
                bound.push((u, unit.bound[target_index(t)].clone()));
            }
        }
        let guards: Vec<(usize, RwLockReadGuard<'_, Texture>)> =
            bound.iter().map(|(u, t)| (*u, t.read().unwrap_or_else(|e| e.into_inner()))).collect();
        let mut units = Vec::new();
        for (u, g) in &guards {
            let tex: &Texture = g;
            // An incomplete texture disables texturing on its unit (section 3.8.10).
            if !tex.is_complete() {
                continue;
            }
            let Some(base) = tex.env_base_format() else { continue };
            let unit = &st.textures.units[*u];
            units.push(UnitShade {
                unit: *u,
                sampler: luz_texture::Sampler::new(tex, unit.env.lod_bias),
                target: tex.target,
                base,
                env: unit.env,
            });
        }
        let lighting = st.lighting.enabled;
        // With a single lit colour the secondary colour is zero: only separate specular, or
        // GL_COLOR_SUM without lighting, adds anything (section 3.9).
        let color_sum = if lighting {
            st.lighting.model.color_control == luz_vertex::ColorControl::SeparateSpecularColor
        } else {
            st.color_sum
        };
        let flat = st.raster.shade_model == crate::state::raster::ShadeModel::Flat;
        let planes = PlaneLayout::new(&setup.layout, flat, color_sum, &units, st.fog.enabled);
        let shade = ShadeSetup {
            units,
            color_sum,
            planes,
            fog: st.fog.enabled.then_some(FogShade {
                mode: st.fog.mode,
                density: st.fog.density,
                start: st.fog.start,
                end: st.fog.end,
                color: st.fog.color.clamp01(),
            }),
        };
        let clip_rect = self.draw_rect();
        let Some(shared) = self.fb.clone() else { return };
        let mut guard = shared.lock();
        let fb: &mut luz_fragment::Framebuffer = &mut guard;
        let has_depth = fb.depth.is_some();
        let has_stencil = fb.stencil.is_some();
        let depth_bits = fb.depth.as_ref().map(|d| d.bits).unwrap_or(0);
        let ops = FragmentPipeline::new(&self.queries.counted(crate::pixels::drawn_fragment_ops(st, has_depth, has_stencil)), fb);
        let r = &st.raster;
        let t = &st.transform;
        // Section 3.5.5: r is the smallest difference the depth buffer resolves.
        let mrd = if depth_bits > 0 { 1.0 / ((1u64 << depth_bits) - 1) as f64 } else { 1.0 / 16777215.0 };
        let offset = |on: bool| on.then_some((r.offset_factor, r.offset_units as f64 * mrd));
        let vp = t.viewport;
        let rs = RenderSetup {
            draw: setup,
            shade,
            ops,
            clip_rect,
            vp_center: (vp.x as f32 + vp.width as f32 * 0.5, vp.y as f32 + vp.height as f32 * 0.5),
            vp_half: (vp.width as f32 * 0.5, vp.height as f32 * 0.5),
            depth_near: t.depth_near as f32,
            depth_far: t.depth_far as f32,
            front_face: r.front_face,
            cull: r.cull_enabled.then_some(r.cull_face),
            mode_front: r.polygon_mode_front,
            mode_back: r.polygon_mode_back,
            two_side: lighting && st.lighting.model.two_side,
            flat: r.shade_model == crate::state::raster::ShadeModel::Flat,
            point_size: r.point_size,
            point_size_min: r.point_size_min,
            point_size_max: r.point_size_max,
            // glLineWidth keeps any positive width; rasterization uses it capped at the
            // advertised GL_LINE_WIDTH_RANGE maximum, as Mesa clamps to its own.
            line_width: r.line_width.min(crate::limits::MAX_LINE_WIDTH),
            line_stipple: r.line_stipple_enabled.then_some(LineStipple {
                factor: r.line_stipple_factor.clamp(1, 256) as u32,
                pattern: r.line_stipple_pattern,
            }),
            polygon_stipple: r.polygon_stipple_enabled.then_some(r.polygon_stipple),
            offset_fill: offset(r.offset_fill),
            offset_line: offset(r.offset_line),
            offset_point: offset(r.offset_point),
        };
        if self.select.recording() {
            // SELECT and FEEDBACK: the primitives go to crate::select, once, and draw nothing.
            crate::pipeline::raster::render_recorded(&rs, fb, &mut self.select, mode, pv, idx);
            return;
        }
        self.queries.draw_counted(fb, st.draw_buffer, &rs.ops, |fb| render(&rs, fb, mode, pv, idx));
    }

    /// glClear (section 4.2.3): the buffers in `mask`, inside the scissor box.
    pub fn clear(&mut self, mask: ClearMask) -> GlResult {
        self.outside_begin_end()?;
        if self.render_mode != luz_core::gl::RENDER {
            return Ok(());
        }
        let rect = self.draw_rect();
        let o = &self.state.ops;
        let Some(shared) = self.fb.clone() else { return Ok(()) };
        let mut fb = shared.lock();
        crate::framebuffer::for_each_draw_buffer(&mut fb, self.state.draw_buffer, |fb| luz_fragment::clear(
            fb,
            mask,
            luz_fragment::Rect::new(rect.x0, rect.y0, rect.x1 - rect.x0, rect.y1 - rect.y0),
            o.clear_color,
            o.clear_depth,
            o.clear_stencil,
            crate::pixels::drawn_color_mask(&self.state),
            o.depth_mask,
            o.stencil.write_mask,
            o.clear_accum,
        ));
        Ok(())
    }

    /// glAccum (section 4.2.4).
    pub fn accum(&mut self, op: luz_fragment::AccumOp, value: f32) -> GlResult {
        self.outside_begin_end()?;
        let rect = self.draw_rect();
        let mask = crate::pixels::drawn_color_mask(&self.state);
        let Some(shared) = self.fb.clone() else { return Err(GlError::InvalidOperation) };
        let mut fb = shared.lock();
        let r = luz_fragment::Rect::new(rect.x0, rect.y0, rect.x1 - rect.x0, rect.y1 - rect.y0);
        if op == luz_fragment::AccumOp::Return {
            // RETURN writes the colour buffers DRAW_BUFFER names (section 4.2.4).
            let mut result = Ok(());
            crate::framebuffer::for_each_draw_buffer(&mut fb, self.state.draw_buffer, |fb| {
                result = luz_fragment::accum(fb, op, value, r, mask);
            });
            result
        } else {
            // LOAD and ACCUM read the buffer READ_BUFFER names (section 4.2.4).
            crate::framebuffer::select_read(&mut fb, self.state.read_buffer);
            luz_fragment::accum(&mut fb, op, value, r, mask)
        }
    }

    /// glFlush and glFinish: luz renders as commands arrive, so the framebuffer is complete
    /// already; the caller then copies it to its surface.
    pub fn finish(&mut self) -> GlResult {
        self.outside_begin_end()
    }
}
