//! Immediate mode: glBegin/glEnd, glVertex and the current attributes (OpenGL 1.5 sections
//! 2.6-2.7), and glRect (2.10).
//!
//! In: typed values from the C boundary (already converted to float by table 2.9). Out: the
//! current attributes, and the draws of the vertices collected.
//! Invariants: only the commands the spec allows between glBegin and glEnd are accepted there;
//! the others return GL_INVALID_OPERATION from their own methods. The vertices of points,
//! independent lines, triangles and quads are drawn every [`BATCH_VERTICES`] vertices (a
//! multiple of 1, 2, 3 and 4, so no primitive is split and each is drawn as it would be at
//! glEnd: these primitives share no vertex and restart the line stipple); the other primitive
//! types are collected whole until glEnd, in columns that cost per vertex only the attributes
//! that vary. A vertex that finds no memory is GL_OUT_OF_MEMORY and is not added, nor are the
//! later vertices of that primitive.

use crate::context::{Context, Immediate};
use crate::alloc;
use crate::pipeline::{process_range, process_vertices, ProcessedVertices};
use crate::state::current::VertexInput;
use crate::state::raster::PrimitiveMode;
use luz_core::{Face, GlError, GlResult, Vec3, Vec4};
use luz_vertex::MaterialParam;

/// How many vertices of a primitive whose primitives share no vertex are drawn at once.
pub const BATCH_VERTICES: usize = 12 * 4096;

/// Whether `mode` makes primitives that share no vertex and no line stipple, so that any
/// multiple of its vertex count can be drawn on its own with the same result.
fn independent(mode: PrimitiveMode) -> bool {
    matches!(mode, PrimitiveMode::Points | PrimitiveMode::Lines | PrimitiveMode::Triangles | PrimitiveMode::Quads)
}

impl Context {
    /// glBegin.
    pub fn begin(&mut self, mode: PrimitiveMode) -> GlResult {
        self.outside_begin_end()?;
        let mut input = std::mem::take(&mut self.cache_input);
        input.clear();
        self.immediate = Some(Immediate { mode, input, processed: ProcessedVertices::default(), out_of_memory: false });
        Ok(())
    }

    /// glEnd: draws what glBegin started.
    pub fn end(&mut self) -> GlResult {
        let Some(mut imm) = self.immediate.take() else { return Err(GlError::InvalidOperation) };
        let r = self.draw_vertices(imm.mode, &imm.input, &mut imm.processed);
        imm.input.clear();
        self.cache_input = imm.input;
        r
    }

    /// glVertex: outside glBegin/glEnd it does nothing (the spec leaves it undefined; Mesa
    /// ignores it too).
    #[inline]
    pub fn vertex(&mut self, p_obj: Vec4) -> GlResult {
        let Some(imm) = self.immediate.as_mut() else { return Ok(()) };
        if imm.out_of_memory {
            return Err(GlError::OutOfMemory);
        }
        if let Err(e) = imm.input.push(p_obj, &self.state.current) {
            imm.out_of_memory = true;
            return Err(e);
        }
        if independent(imm.mode) && imm.input.len() + imm.processed.edge.len() >= BATCH_VERTICES {
            return self.draw_batch();
        }
        Ok(())
    }

    /// Draws the vertices collected so far between glBegin and glEnd, which end whole
    /// primitives of an [`independent`] type, and starts over with none.
    fn draw_batch(&mut self) -> GlResult {
        let Some(mut imm) = self.immediate.take() else { return Ok(()) };
        let r = self.draw_vertices(imm.mode, &imm.input, &mut imm.processed);
        imm.input.clear();
        imm.processed.verts.data.clear();
        imm.processed.edge.clear();
        self.immediate = Some(imm);
        r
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
                process_vertices(&setup, &imm.input, &mut self.cache, &mut imm.processed)?;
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

    /// Draws `input` (whose first vertices may already be in `processed`, which the draw
    /// leaves changed). Without vertices already processed, an [`independent`] primitive type
    /// goes through the vertex stage and rasterization [`BATCH_VERTICES`] at a time.
    pub(crate) fn draw_vertices(&mut self, mode: PrimitiveMode, input: &VertexInput, processed: &mut ProcessedVertices) -> GlResult {
        if self.fb.is_none() {
            return Ok(());
        }
        let setup = self.draw_setup(true);
        let n = input.len();
        if independent(mode) && processed.edge.is_empty() {
            let idx: Vec<u32> = (0..n.min(BATCH_VERTICES) as u32).collect();
            let mut start = 0;
            while start < n {
                let end = (start + BATCH_VERTICES).min(n);
                processed.verts.data.clear();
                processed.edge.clear();
                process_range(&setup, input, start..end, &mut self.cache, processed)?;
                self.render_processed(&setup, mode, processed, &idx[..end - start]);
                start = end;
            }
            return Ok(());
        }
        process_vertices(&setup, input, &mut self.cache, processed)?;
        let total = processed.edge.len();
        let mut idx: Vec<u32> = Vec::new();
        alloc::reserve(&mut idx, total)?;
        idx.extend(0..total as u32);
        self.render_processed(&setup, mode, processed, &idx);
        Ok(())
    }
}
