//! Immediate mode: glBegin/glEnd, glVertex and the current attributes (OpenGL 1.5 sections
//! 2.6-2.7), and glRect (2.10).
//!
//! In: typed values from the C boundary (already converted to float by table 2.9). Out: the
//! current attributes, and at glEnd one draw of the vertices collected.
//! Invariants: only the commands the spec allows between glBegin and glEnd are accepted there;
//! the others return GL_INVALID_OPERATION from their own methods.

use crate::context::{Context, Immediate};
use crate::pipeline::{process_vertices, ProcessedVertices};
use crate::state::current::VertexInput;
use crate::state::raster::PrimitiveMode;
use luz_core::{Face, GlError, GlResult, Vec3, Vec4};
use luz_vertex::MaterialParam;

impl Context {
    /// glBegin.
    pub fn begin(&mut self, mode: PrimitiveMode) -> GlResult {
        self.outside_begin_end()?;
        let mut input = std::mem::take(&mut self.cache_input);
        input.clear();
        self.immediate = Some(Immediate { mode, input, processed: ProcessedVertices::default() });
        Ok(())
    }

    /// glEnd: draws what glBegin started.
    pub fn end(&mut self) -> GlResult {
        let Some(imm) = self.immediate.take() else { return Err(GlError::InvalidOperation) };
        let r = self.draw_vertices(imm.mode, &imm.input, imm.processed);
        self.cache_input = imm.input;
        r
    }

    /// glVertex: outside glBegin/glEnd it does nothing (the spec leaves it undefined; Mesa
    /// ignores it too).
    #[inline]
    pub fn vertex(&mut self, p_obj: Vec4) -> GlResult {
        if let Some(imm) = self.immediate.as_mut() {
            imm.input.push(p_obj, &self.state.current);
        }
        Ok(())
    }

    /// glColor.
    #[inline]
    pub fn color(&mut self, c: Vec4) -> GlResult {
        self.state.current.color = c;
        if self.state.lighting.color_material_enabled {
            self.state.lighting.track_color(c);
        }
        Ok(())
    }

    /// glSecondaryColor (alpha stays as it was: the command sets r, g, b only).
    #[inline]
    pub fn secondary_color(&mut self, c: Vec3) -> GlResult {
        let a = self.state.current.secondary_color.w;
        self.state.current.secondary_color = c.extend(a);
        Ok(())
    }

    #[inline]
    pub fn normal(&mut self, n: Vec3) -> GlResult {
        self.state.current.normal = n;
        Ok(())
    }

    /// glTexCoord (unit 0) and glMultiTexCoord (the caller checked the unit).
    #[inline]
    pub fn tex_coord(&mut self, unit: usize, t: Vec4) -> GlResult {
        if let Some(slot) = self.state.current.tex_coords.get_mut(unit) {
            *slot = t;
        }
        Ok(())
    }

    #[inline]
    pub fn fog_coord(&mut self, f: f32) -> GlResult {
        self.state.current.fog_coord = f;
        Ok(())
    }

    #[inline]
    pub fn edge_flag(&mut self, flag: bool) -> GlResult {
        self.state.current.edge_flag = flag;
        Ok(())
    }

    #[inline]
    pub fn index(&mut self, i: f32) -> GlResult {
        self.state.current.index = i;
        Ok(())
    }

    /// glMaterial, legal between glBegin and glEnd: the vertices given so far keep the old
    /// material, so they go through the vertex stage first.
    pub fn material(&mut self, face: Face, pname: MaterialParam, params: &[f32]) -> GlResult {
        if self.immediate.is_some() {
            let setup = self.draw_setup(true);
            let imm = self.immediate.as_mut().expect("checked above");
            if !imm.input.is_empty() {
                process_vertices(&setup, &imm.input, &mut self.cache, &mut imm.processed);
                imm.input.clear();
            }
        }
        self.state.lighting.material(face, pname, params)
    }

    /// glRect: a polygon (x1,y1) (x2,y1) (x2,y2) (x1,y2) at z = 0.
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) -> GlResult {
        self.begin(PrimitiveMode::Polygon)?;
        for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
            self.vertex(Vec4::new(x, y, 0.0, 1.0))?;
        }
        self.end()
    }

    /// Draws `input` (whose first vertices may already be in `processed`).
    pub(crate) fn draw_vertices(&mut self, mode: PrimitiveMode, input: &VertexInput, mut processed: ProcessedVertices) -> GlResult {
        if self.fb.is_none() {
            return Ok(());
        }
        let setup = self.draw_setup(true);
        process_vertices(&setup, input, &mut self.cache, &mut processed);
        let n = processed.edge.len() as u32;
        let idx: Vec<u32> = (0..n).collect();
        self.render_processed(&setup, mode, &mut processed, &idx);
        Ok(())
    }
}
