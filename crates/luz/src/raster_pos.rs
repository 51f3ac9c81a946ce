//! glRasterPos and glWindowPos: setting the current raster position (OpenGL 1.5 section 2.13,
//! GL 1.4's glWindowPos, GL_ARB_window_pos, GL_MESA_window_pos).
//!
//! In: an object-space point (glRasterPos) or window coordinates (glWindowPos), and the
//! current state. Out: `state.raster_pos` ([`RasterPos`](crate::state::raster_pos::RasterPos)),
//! which glDrawPixels, glBitmap and the CURRENT_RASTER_* queries read.
//!
//! glRasterPos treats its point as a vertex: the point goes through the draw path's own vertex
//! stage ([`process_vertices`] over a batch of one), so the transform, the lighting (with the
//! current normal, material and colour material), the clamping and the user clip distances are
//! exactly those a vertex at the same place would get. Then:
//! - the position is valid when the point lies inside the view volume and on the inside of
//!   every enabled user clip plane (section 2.12), tested with the clipper's own outcode; the
//!   point is tested, not clipped. When it is not valid nothing else changes: the spec leaves
//!   the other values undefined and Mesa keeps them;
//! - the window coordinates come from the viewport and depth range (section 2.11.1), the fourth
//!   value is the clip-space w (a w of 0 divides by 1, as Mesa);
//! - the colours are the front ones (Mesa's raster position ignores two-sided lighting), clamped
//!   to [0, 1] as every vertex colour is (section 2.14.6; Mesa leaves unlit ones unclamped); lit,
//!   the secondary colour's alpha is 1, as Mesa has it (the draw path's 0 never shows there).
//!   Mesa lights the raster position with the object-space point against eye-space lights; luz
//!   uses the eye-space point, as the spec and the draw path do (they agree when the modelview
//!   is the identity);
//! - the texture coordinates of every unit, enabled or not, are the current ones through that
//!   unit's texgen and texture matrix (section 2.11.4), as Mesa computes them; texgen uses the
//!   eye-space normal (Mesa uses the object-space one on units that do not texture);
//! - the distance is the current fog coordinate when GL_FOG_COORDINATE_SOURCE is
//!   GL_FOG_COORDINATE, else the eye-space distance sqrt(x² + y² + z²) (Mesa's choice: the
//!   spec allows an approximation).
//!
//! glWindowPos takes x, y as they are and maps z, clamped to [0, 1], through the depth range;
//! w is 1 (GL_MESA_window_pos may give another) and the position is always valid. Colours are
//! the current ones clamped, texture coordinates the current ones: no lighting, no
//! texgen, no texture matrix. The distance is the fog coordinate when the fog coordinate source
//! is GL_FOG_COORDINATE, else 0.
//!
//! luz has only RGBA mode: the raster index (a colour-index-mode value) stays as it is, as on
//! Mesa.
//!
//! Both are illegal between glBegin and glEnd and change nothing then.

use crate::context::Context;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::pipeline::clip::ClipPlanes;
use crate::pipeline::{process_vertices, DrawSetup, ProcessedVertices};
use crate::state::current::VertexInput;
use crate::state::FogCoordSource;
use luz_core::{GlResult, Vec4};

impl Context {
    /// glRasterPos{234}{sifd}[v] (section 2.13).
    pub fn raster_pos(&mut self, p_obj: Vec4) -> GlResult {
        self.outside_begin_end()?;
        let st = &self.state;
        let setup = DrawSetup::new(st, false);
        let mut input = VertexInput::default();
        input.push(p_obj, &st.current)?;
        let mut out = ProcessedVertices::default();
        process_vertices(&setup, &input, &mut self.cache, &mut out)?;
        let l = &setup.layout;
        let row = out.verts.vertex(0);

        let planes = ClipPlanes { user_offset: l.user_clip, user_count: l.user_clip_count };
        if planes.outcode(row) != 0 {
            self.state.raster_pos.valid = false;
            return Ok(());
        }

        // Section 2.11.1: normalized device coordinates, then the viewport transform.
        let p_clip = Vec4::new(row[0], row[1], row[2], row[3]);
        let inv_w = if p_clip.w == 0.0 { 1.0 } else { 1.0 / p_clip.w };
        let window = viewport_map(st, [p_clip.x * inv_w, p_clip.y * inv_w, p_clip.z * inv_w]);

        let p_eye = setup.eye_from_object.transform(p_obj);
        let distance = match st.fog.source {
            FogCoordSource::FogCoordinate => st.current.fog_coord,
            FogCoordSource::FragmentDepth => (p_eye.x * p_eye.x + p_eye.y * p_eye.y + p_eye.z * p_eye.z).sqrt(),
        };

        let color = slot4(row, l.front_primary);
        let mut secondary_color = slot4(row, l.front_secondary);
        if setup.lighting.is_some() {
            secondary_color[3] = 1.0;
        }

        // Texture coordinates of every unit (section 2.11.4), with the draw path's eye normal.
        let n = st.current.normal;
        let n_eye = {
            let v = setup.normal_from_object.transform_dir(n);
            if setup.normalize {
                v.normalize()
            } else {
                v * setup.rescale
            }
        };
        let mut tex_coords = [[0.0f32; 4]; MAX_TEXTURE_UNITS];
        for (u, tc) in tex_coords.iter_mut().enumerate() {
            let current = st.current.tex_coords[u];
            let g = &st.texgen[u];
            let mut t = [current];
            if [&g.s, &g.t, &g.r, &g.q].iter().any(|c| c.enabled) {
                luz_vertex::generate_tex_coords(g, &[p_obj], &[p_eye], &[n_eye], &[current], &mut t);
            }
            *tc = st.transform.texture[u].top().transform(t[0]).to_array();
        }

        let rp = &mut self.state.raster_pos;
        rp.valid = true;
        rp.window = window;
        rp.clip_w = p_clip.w;
        rp.distance = distance;
        rp.color = color;
        rp.secondary_color = secondary_color;
        rp.tex_coords = tex_coords;
        self.select_raster_pos();
        Ok(())
    }

    /// glWindowPos{23}{sifd}[v] (GL 1.4, section 2.13).
    pub fn window_pos(&mut self, x: f32, y: f32, z: f32) -> GlResult {
        self.window_pos4(x, y, z, 1.0)
    }

    /// glWindowPos4{sifd}[v]MESA: glWindowPos with the raster position's w given.
    pub fn window_pos4(&mut self, x: f32, y: f32, z: f32, w: f32) -> GlResult {
        self.outside_begin_end()?;
        let st = &self.state;
        let (near, far) = (st.transform.depth_near as f32, st.transform.depth_far as f32);
        let z_win = z.clamp(0.0, 1.0) * (far - near) + near;
        let distance = match st.fog.source {
            FogCoordSource::FogCoordinate => st.current.fog_coord,
            FogCoordSource::FragmentDepth => 0.0,
        };
        let cur = st.current;
        let rp = &mut self.state.raster_pos;
        rp.valid = true;
        rp.window = [x, y, z_win];
        rp.clip_w = w;
        rp.distance = distance;
        rp.color = cur.color.clamp01().to_array();
        rp.secondary_color = cur.secondary_color.clamp01().to_array();
        for (t, c) in rp.tex_coords.iter_mut().zip(cur.tex_coords.iter()) {
            *t = c.to_array();
        }
        self.select_raster_pos();
        Ok(())
    }
}

/// Window coordinates of a point in normalized device coordinates (section 2.11.1):
/// x_w = (p_x / 2) x_d + o_x, y_w likewise, z_w = ((f − n) / 2) z_d + (n + f) / 2.
fn viewport_map(st: &crate::state::State, ndc: [f32; 3]) -> [f32; 3] {
    let t = &st.transform;
    let vp = t.viewport;
    let (half_w, half_h) = (vp.width as f32 * 0.5, vp.height as f32 * 0.5);
    let (near, far) = (t.depth_near as f32, t.depth_far as f32);
    let (half_z, center_z) = (0.5 * (far - near), 0.5 * (far + near));
    [ndc[0] * half_w + (vp.x as f32 + half_w), ndc[1] * half_h + (vp.y as f32 + half_h), ndc[2] * half_z + center_z]
}

fn slot4(row: &[f32], at: usize) -> [f32; 4] {
    [row[at], row[at + 1], row[at + 2], row[at + 3]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enable::Cap;
    use luz_core::{gl, GlError, Mat4, Vec3};

    fn ctx() -> Context {
        crate::context::test_context(100, 80)
    }

    #[test]
    fn a_valid_raster_position_is_a_selection_hit() {
        use crate::pixels::RenderMode;
        use crate::select::RenderOutput;
        let mut c = ctx();
        c.select_buffer(16, 1).unwrap();
        c.render_mode(RenderMode::Select).unwrap();
        c.init_names().unwrap();
        c.push_name(7).unwrap();
        // Outside the view volume: invalid, no hit.
        c.raster_pos(Vec4::new(5.0, 0.0, 0.0, 1.0)).unwrap();
        // Inside at z = 0 (window z 0.5), then a window position at z 0.25.
        c.raster_pos(Vec4::new(0.0, 0.0, 0.0, 1.0)).unwrap();
        c.window_pos(1.0, 1.0, 0.25).unwrap();
        assert_eq!(c.render_mode(RenderMode::Render).unwrap(), 1);
        let Some(RenderOutput::Select(v)) = c.take_render_output() else { panic!("no select output") };
        assert_eq!(v[0], 1, "one name");
        assert_eq!(v[1], crate::select::record_depth(0.25));
        assert_eq!(v[2], crate::select::record_depth(0.5));
        assert_eq!(v[3], 7);
    }

    fn close(got: &[f32], want: &[f32], what: &str) {
        assert_eq!(got.len(), want.len(), "{what}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() <= 1e-5, "{what}: got {got:?}, want {want:?}");
        }
    }

    #[test]
    fn defaults_and_identity_transform() {
        let mut c = ctx();
        c.raster_pos(Vec4::new(0.5, -0.5, 0.25, 1.0)).unwrap();
        let rp = c.state.raster_pos;
        assert!(rp.valid);
        // x = 0.5 · 50 + 50, y = -0.5 · 40 + 40, z = 0.25 · 0.5 + 0.5.
        close(&rp.window, &[75.0, 20.0, 0.625], "window");
        assert_eq!(rp.clip_w, 1.0);
        close(&[rp.distance], &[(0.25f32 + 0.25 + 0.0625).sqrt()], "distance");
        assert_eq!(rp.color, [1.0; 4]);
        assert_eq!(rp.secondary_color, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(rp.tex_coords[0], [0.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn modelview_projection_viewport_and_depth_range() {
        let mut c = ctx();
        c.state.transform.viewport = crate::state::transform::Viewport { x: 10, y: 20, width: 40, height: 20 };
        c.state.transform.depth_near = 0.2;
        c.state.transform.depth_far = 0.6;
        // Modelview: translate (1, 0, -2); projection: scale x by 1/4, y by 1/2, z by 1/4.
        *c.state.transform.modelview.top_mut() = Mat4::translate(1.0, 0.0, -2.0);
        *c.state.transform.projection.top_mut() = Mat4::scale(0.25, 0.5, 0.25);
        c.raster_pos(Vec4::new(1.0, 1.0, 0.0, 2.0)).unwrap();
        // eye = (1 + 2, 1, -4, 2); clip = (0.75, 0.5, -1, 2); ndc = (0.375, 0.25, -0.5).
        let rp = c.state.raster_pos;
        assert!(rp.valid);
        // x = 0.375 · 20 + 30, y = 0.25 · 10 + 30, z = -0.5 · 0.2 + 0.4.
        close(&rp.window, &[37.5, 32.5, 0.3], "window");
        assert_eq!(rp.clip_w, 2.0);
        close(&[rp.distance], &[(9.0f32 + 1.0 + 16.0).sqrt()], "distance");
    }

    #[test]
    fn outside_the_view_volume_is_invalid_and_keeps_the_rest() {
        let mut c = ctx();
        c.color(Vec4::new(0.5, 0.25, 0.0, 1.0)).unwrap();
        c.raster_pos(Vec4::new(0.0, 0.0, 0.0, 1.0)).unwrap();
        let before = c.state.raster_pos;
        c.color(Vec4::new(0.0, 1.0, 0.0, 1.0)).unwrap();
        for p in
            [Vec4::new(1.01, 0.0, 0.0, 1.0), Vec4::new(0.0, -1.5, 0.0, 1.0), Vec4::new(0.0, 0.0, 1.2, 1.0), Vec4::new(0.0, 0.0, 0.0, -1.0)]
        {
            c.raster_pos(p).unwrap();
            assert!(!c.state.raster_pos.valid, "{p:?}");
            assert_eq!(c.state.raster_pos.window, before.window);
            assert_eq!(c.state.raster_pos.color, before.color);
        }
        // On the boundary is inside.
        c.raster_pos(Vec4::new(1.0, -1.0, 1.0, 1.0)).unwrap();
        assert!(c.state.raster_pos.valid);
        close(&c.state.raster_pos.window, &[100.0, 0.0, 1.0], "edge");
    }

    #[test]
    fn user_clip_planes_invalidate() {
        let mut c = ctx();
        // x ≥ 0.25 is inside (eye-space plane (1, 0, 0, -0.25), identity modelview).
        c.state.transform.clip_planes[2] = Vec4::new(1.0, 0.0, 0.0, -0.25);
        c.state.transform.clip_enabled[2] = true;
        c.raster_pos(Vec4::new(0.0, 0.0, 0.0, 1.0)).unwrap();
        assert!(!c.state.raster_pos.valid);
        c.raster_pos(Vec4::new(0.5, 0.0, 0.0, 1.0)).unwrap();
        assert!(c.state.raster_pos.valid);
        c.state.transform.clip_enabled[2] = false;
        c.raster_pos(Vec4::new(0.0, 0.0, 0.0, 1.0)).unwrap();
        assert!(c.state.raster_pos.valid);
    }

    #[test]
    fn unlit_colours_are_clamped_current_colours() {
        let mut c = ctx();
        c.color(Vec4::new(2.0, -1.0, 0.5, 0.25)).unwrap();
        c.secondary_color(Vec3::new(0.5, 3.0, -2.0)).unwrap();
        c.index(7.0).unwrap();
        c.raster_pos(Vec4::new(0.0, 0.0, 0.0, 1.0)).unwrap();
        let rp = c.state.raster_pos;
        assert_eq!(rp.color, [1.0, 0.0, 0.5, 0.25]);
        assert_eq!(rp.secondary_color, [0.5, 1.0, 0.0, 1.0]);
        assert_eq!(rp.index, 1.0, "RGBA mode: the raster index stays");
    }

    #[test]
    fn lighting_gives_the_colour_of_a_lit_vertex() {
        let mut c = ctx();
        c.set_enabled(Cap::Lighting, true).unwrap();
        c.set_enabled(Cap::Light(0), true).unwrap();
        // Default light 0: directional from +z, diffuse and specular 1; default material:
        // ambient 0.2, diffuse 0.8, specular 0. Global ambient 0.2 · 0.2 = 0.04.
        // Normal at 60° from the light: n · l = 0.5, so 0.04 + 0.8 · 0.5 = 0.44.
        c.normal(Vec3::new(0.75f32.sqrt(), 0.0, 0.5)).unwrap();
        c.raster_pos(Vec4::new(0.0, 0.0, 0.0, 1.0)).unwrap();
        let rp = c.state.raster_pos;
        close(&rp.color, &[0.44, 0.44, 0.44, 1.0], "lit colour");
        assert_eq!(rp.secondary_color, [0.0, 0.0, 0.0, 1.0]);

        // The same as the draw path gives a vertex there.
        let setup = DrawSetup::new(&c.state, false);
        let mut input = VertexInput::default();
        input.push(Vec4::new(0.0, 0.0, 0.0, 1.0), &c.state.current).unwrap();
        let mut out = ProcessedVertices::default();
        process_vertices(&setup, &input, &mut c.cache, &mut out).unwrap();
        assert_eq!(rp.color, slot4(out.verts.vertex(0), setup.layout.front_primary));

        // Colour material follows the current colour: diffuse 0.5 · 0.5 + ambient 0.5 · 0.2.
        c.set_enabled(Cap::ColorMaterial, true).unwrap();
        c.color(Vec4::new(0.5, 0.0, 1.0, 1.0)).unwrap();
        c.raster_pos(Vec4::new(0.0, 0.0, 0.0, 1.0)).unwrap();
        close(&c.state.raster_pos.color, &[0.35, 0.0, 0.7, 1.0], "colour material");
    }

    #[test]
    fn texgen_and_texture_matrix_apply_to_every_unit() {
        let mut c = ctx();
        c.tex_coord(1, Vec4::new(0.5, 0.25, 0.0, 1.0)).unwrap();
        // Unit 1 (not enabled for texturing): s from an object plane, then a translate.
        c.state.texgen[1].s.enabled = true;
        c.state.texgen[1].s.mode = luz_vertex::TexGenMode::ObjectLinear;
        c.state.texgen[1].s.object_plane = Vec4::new(2.0, 0.0, 0.0, 1.0);
        *c.state.transform.texture[1].top_mut() = Mat4::translate(0.0, 1.0, 0.0);
        c.raster_pos(Vec4::new(0.25, 0.0, 0.0, 1.0)).unwrap();
        let rp = c.state.raster_pos;
        // s = 2 · 0.25 + 1 = 1.5; t = 0.25 + 1.
        assert_eq!(rp.tex_coords[1], [1.5, 1.25, 0.0, 1.0]);
        assert_eq!(rp.tex_coords[0], [0.0, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn fog_coordinate_source_gives_the_distance() {
        let mut c = ctx();
        c.fog_coord(3.5).unwrap();
        c.state.fog.source = FogCoordSource::FogCoordinate;
        c.raster_pos(Vec4::new(0.0, 0.0, 0.5, 1.0)).unwrap();
        assert_eq!(c.state.raster_pos.distance, 3.5);
        c.window_pos(1.0, 2.0, 0.0).unwrap();
        assert_eq!(c.state.raster_pos.distance, 3.5);
        c.state.fog.source = FogCoordSource::FragmentDepth;
        c.window_pos(1.0, 2.0, 0.0).unwrap();
        assert_eq!(c.state.raster_pos.distance, 0.0);
    }

    #[test]
    fn window_pos_is_direct_and_always_valid() {
        let mut c = ctx();
        c.state.transform.depth_near = 0.25;
        c.state.transform.depth_far = 0.75;
        c.set_enabled(Cap::Lighting, true).unwrap();
        c.color(Vec4::new(1.5, 0.5, -0.5, 1.0)).unwrap();
        c.tex_coord(0, Vec4::new(3.0, 4.0, 5.0, 6.0)).unwrap();
        c.state.texgen[0].s.enabled = true;
        c.raster_pos(Vec4::new(5.0, 0.0, 0.0, 1.0)).unwrap();
        assert!(!c.state.raster_pos.valid);
        c.window_pos(-20.0, 500.0, 0.5).unwrap();
        let rp = c.state.raster_pos;
        assert!(rp.valid);
        assert_eq!(rp.window, [-20.0, 500.0, 0.5]);
        assert_eq!(rp.clip_w, 1.0);
        assert_eq!(rp.color, [1.0, 0.5, 0.0, 1.0]);
        assert_eq!(rp.tex_coords[0], [3.0, 4.0, 5.0, 6.0]);
        c.window_pos(0.0, 0.0, 2.0).unwrap();
        assert_eq!(c.state.raster_pos.window[2], 0.75);
        c.window_pos(0.0, 0.0, -1.0).unwrap();
        assert_eq!(c.state.raster_pos.window[2], 0.25);
        c.window_pos4(1.0, 2.0, 0.0, 3.0).unwrap();
        assert_eq!(c.state.raster_pos.clip_w, 3.0);
    }

    #[test]
    fn refused_between_begin_and_end() {
        let mut c = ctx();
        c.begin(crate::state::raster::PrimitiveMode::Points).unwrap();
        assert_eq!(c.raster_pos(Vec4::new(0.5, 0.5, 0.0, 1.0)), Err(GlError::InvalidOperation));
        assert_eq!(c.window_pos(1.0, 1.0, 0.0), Err(GlError::InvalidOperation));
        c.end().unwrap();
        assert_eq!(c.state.raster_pos, Default::default());
    }

    #[test]
    fn push_pop_current_bit_restores_the_raster_position() {
        let mut c = ctx();
        c.window_pos(3.0, 4.0, 0.5).unwrap();
        c.push_attrib(gl::CURRENT_BIT).unwrap();
        c.raster_pos(Vec4::new(9.0, 0.0, 0.0, 1.0)).unwrap();
        assert!(!c.state.raster_pos.valid);
        c.pop_attrib().unwrap();
        assert!(c.state.raster_pos.valid);
        assert_eq!(c.state.raster_pos.window, [3.0, 4.0, 0.5]);
    }
}
