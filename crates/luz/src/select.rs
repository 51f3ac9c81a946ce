//! Selection and feedback (OpenGL 1.5 sections 5.2, 5.3): glSelectBuffer, the name stack
//! (glInitNames, glLoadName, glPushName, glPopName), glFeedbackBuffer, glPassThrough, and what
//! glRenderMode does on leaving and entering SELECT and FEEDBACK.
//!
//! In: the commands, and from the draw path ([`crate::pipeline::raster`]) every primitive that
//! survives clipping and culling, with its vertices in window coordinates. Out: hit records
//! (section 5.2) and feedback tokens (section 5.3, table 5.1) collected in the engine's own
//! vectors, at most the size the program gave; glRenderMode returns the hit or value count
//! (-1 on overflow) and hands the values to the C side ([`Context::take_render_output`]), which
//! copies them into the program's buffer. Programs read their buffer after glRenderMode returns,
//! so that is when it is written (Mesa writes while drawing; nothing else can tell).
//!
//! Behaviour as Mesa where the spec leaves room:
//! - hit record depths are window z times 2^32 - 1 computed in single precision and truncated as
//!   x86 does (so a depth of exactly 1.0 becomes 0, as Mesa 22's records show);
//! - a name command outside SELECT mode does nothing (no error);
//! - glRenderMode(SELECT/FEEDBACK) with a zero-sized buffer is INVALID_OPERATION; luz then
//!   changes nothing (Mesa enters the mode anyway);
//! - feedback texture coordinates are those of unit 0 even when texturing is off.
//!
//! Where the spec is definite luz follows it (Mesa llvmpipe departs): a polygon is one
//! POLYGON_TOKEN with the vertex count after clipping (Mesa splits it into triangles), flat
//! shading gives every vertex the provoking vertex's colour, the first segment after a line
//! stipple reset (each independent line, the first of a strip or loop, the first edge of a
//! polygon in LINE mode) is a LINE_RESET_TOKEN, and polygons in LINE mode give LINE tokens.
//!
//! For the pixel rectangle commands and glRasterPos, [`Context::feedback_pixel_rect`] (BITMAP,
//! DRAW_PIXEL, COPY_PIXEL tokens at a valid raster position) and [`Context::select_raster_pos`]
//! (a valid raster position is a hit, as in Mesa) are for their code to call outside RENDER
//! mode.
//!
//! Invariants: `select_out.len() <= select_size`, `feedback_out.len() <= feedback_size`; the
//! counts go on past the sizes so that overflow is known.

use crate::context::Context;
use crate::pixels::RenderMode;
use luz_core::{gl, GlError, GlResult, Vec4};

/// MAX_NAME_STACK_DEPTH (Mesa's value; the spec's minimum is 64).
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// glFeedbackBuffer's type (table 5.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FeedbackType {
    D2,
    D3,
    D3Color,
    D3ColorTexture,
    D4ColorTexture,
}

impl FeedbackType {
    pub fn from_gl(e: u32) -> Option<FeedbackType> {
        Some(match e {
            gl::GL_2D => FeedbackType::D2,
            gl::GL_3D => FeedbackType::D3,
            gl::GL_3D_COLOR => FeedbackType::D3Color,
            gl::GL_3D_COLOR_TEXTURE => FeedbackType::D3ColorTexture,
            gl::GL_4D_COLOR_TEXTURE => FeedbackType::D4ColorTexture,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> u32 {
        match self {
            FeedbackType::D2 => gl::GL_2D,
            FeedbackType::D3 => gl::GL_3D,
            FeedbackType::D3Color => gl::GL_3D_COLOR,
            FeedbackType::D3ColorTexture => gl::GL_3D_COLOR_TEXTURE,
            FeedbackType::D4ColorTexture => gl::GL_4D_COLOR_TEXTURE,
        }
    }

    fn has_z(self) -> bool {
        self != FeedbackType::D2
    }

    fn has_color(self) -> bool {
        !matches!(self, FeedbackType::D2 | FeedbackType::D3)
    }

    pub fn has_texture(self) -> bool {
        matches!(
            self,
            FeedbackType::D3ColorTexture | FeedbackType::D4ColorTexture
        )
    }
}

/// What leaving SELECT or FEEDBACK mode produced, for the program's buffer.
#[derive(Clone, Debug, PartialEq)]
pub enum RenderOutput {
    Select(Vec<u32>),
    Feedback(Vec<f32>),
}

/// One vertex as feedback reports it: window x, y, z, clip w, colour, texture coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeedbackVertex {
    pub win: [f32; 4],
    pub color: Vec4,
    pub tex: Vec4,
}

/// The selection and feedback state of a context (table 6.31) and the values collected.
#[derive(Clone, Debug)]
pub struct SelectFeedback {
    /// glRenderMode's mode (gl::RENDER, SELECT or FEEDBACK).
    pub(crate) mode: u32,
    pub(crate) select_size: usize,
    /// The address glSelectBuffer gave, for glGetPointerv only.
    pub(crate) select_address: usize,
    select_out: Vec<u32>,
    select_count: usize,
    hits: i32,
    hit: bool,
    min_z: f32,
    max_z: f32,
    names: Vec<u32>,
    pub(crate) feedback_size: usize,
    pub(crate) feedback_address: usize,
    pub(crate) feedback_type: FeedbackType,
    feedback_out: Vec<f32>,
    feedback_count: usize,
    output: Option<RenderOutput>,
}

impl Default for SelectFeedback {
    fn default() -> SelectFeedback {
        SelectFeedback {
            mode: gl::RENDER,
            select_size: 0,
            select_address: 0,
            select_out: Vec::new(),
            select_count: 0,
            hits: 0,
            hit: false,
            min_z: 1.0,
            max_z: 0.0,
            names: Vec::new(),
            feedback_size: 0,
            feedback_address: 0,
            feedback_type: FeedbackType::D2,
            feedback_out: Vec::new(),
            feedback_count: 0,
            output: None,
        }
    }
}

/// A window depth in [0, 1] as a hit record holds it: z (2^32 - 1) in single precision, whose
/// factor rounds to 2^32, truncated through a 64-bit integer and kept to 32 bits (Mesa's
/// conversion on x86-64).
pub fn record_depth(z: f32) -> u32 {
    let scaled = z * (u32::MAX as f32);
    scaled as i64 as u32
}

impl SelectFeedback {
    /// Whether the draw path hands its primitives here instead of rasterizing them.
    pub(crate) fn recording(&self) -> bool {
        self.mode != gl::RENDER
    }

    fn write_select(&mut self, v: u32) {
        if self.select_out.len() < self.select_size {
            self.select_out.push(v);
        }
        self.select_count += 1;
    }

    fn token(&mut self, v: f32) {
        if self.feedback_out.len() < self.feedback_size {
            self.feedback_out.push(v);
        }
        self.feedback_count += 1;
    }

    /// Section 5.2: a primitive (or a valid raster position) reached rasterization at depth z.
    pub(crate) fn update_hit(&mut self, z: f32) {
        self.hit = true;
        self.min_z = self.min_z.min(z);
        self.max_z = self.max_z.max(z);
    }

    /// Writes the hit record of the names on the stack, if there was a hit since the last one.
    fn write_hit_record(&mut self) {
        if !self.hit {
            return;
        }
        let (lo, hi) = (record_depth(self.min_z), record_depth(self.max_z));
        self.write_select(self.names.len() as u32);
        self.write_select(lo);
        self.write_select(hi);
        for i in 0..self.names.len() {
            self.write_select(self.names[i]);
        }
        self.hits += 1;
        self.hit = false;
        self.min_z = 1.0;
        self.max_z = 0.0;
    }

    fn reset_name_stack(&mut self) {
        self.names.clear();
        self.hit = false;
        self.min_z = 1.0;
        self.max_z = 0.0;
    }

    fn vertex(&mut self, v: &FeedbackVertex) {
        let t = self.feedback_type;
        self.token(v.win[0]);
        self.token(v.win[1]);
        if t.has_z() {
            self.token(v.win[2]);
        }
        if t == FeedbackType::D4ColorTexture {
            self.token(v.win[3]);
        }
        if t.has_color() {
            for c in v.color.to_array() {
                self.token(c);
            }
        }
        if t.has_texture() {
            for c in v.tex.to_array() {
                self.token(c);
            }
        }
    }

    /// A point that reached rasterization.
    pub(crate) fn point(&mut self, v: &FeedbackVertex) {
        if self.mode == gl::SELECT {
            self.update_hit(v.win[2]);
        } else if self.mode == gl::FEEDBACK {
            self.token(gl::POINT_TOKEN as f32);
            self.vertex(v);
        }
    }

    /// A line segment; `reset` when the line stipple counter was reset before it.
    pub(crate) fn line(&mut self, a: &FeedbackVertex, b: &FeedbackVertex, reset: bool) {
        if self.mode == gl::SELECT {
            self.update_hit(a.win[2]);
            self.update_hit(b.win[2]);
        } else if self.mode == gl::FEEDBACK {
            self.token(if reset {
                gl::LINE_RESET_TOKEN
            } else {
                gl::LINE_TOKEN
            } as f32);
            self.vertex(a);
            self.vertex(b);
        }
    }

    /// A filled polygon after clipping.
    pub(crate) fn polygon(&mut self, verts: &[FeedbackVertex]) {
        if self.mode == gl::SELECT {
            for v in verts {
                self.update_hit(v.win[2]);
            }
        } else if self.mode == gl::FEEDBACK {
            self.token(gl::POLYGON_TOKEN as f32);
            self.token(verts.len() as f32);
            for v in verts {
                self.vertex(v);
            }
        }
    }

    /// glBitmap, glDrawPixels, glCopyPixels (section 5.3): `token` is BITMAP_TOKEN,
    /// DRAW_PIXEL_TOKEN or COPY_PIXEL_TOKEN, `v` the raster position; nothing in SELECT mode.
    pub fn pixel_rect(&mut self, token: u32, v: &FeedbackVertex) {
        if self.mode == gl::FEEDBACK {
            self.token(token as f32);
            self.vertex(v);
        }
    }
}

impl Context {
    /// glSelectBuffer (section 5.2): `address` is the program's pointer, kept for glGetPointerv.
    /// Not compiled into display lists.
    pub fn select_buffer(&mut self, size: i32, address: usize) -> GlResult {
        self.outside_begin_end()?;
        if size < 0 {
            return Err(GlError::InvalidValue);
        }
        let s = &mut self.select;
        if s.mode == gl::SELECT {
            return Err(GlError::InvalidOperation);
        }
        s.select_size = size as usize;
        s.select_address = address;
        s.select_out = Vec::new();
        s.select_count = 0;
        s.hit = false;
        s.min_z = 1.0;
        s.max_z = 0.0;
        Ok(())
    }

    /// glFeedbackBuffer (section 5.3). Not compiled into display lists.
    pub fn feedback_buffer(&mut self, size: i32, ty: FeedbackType, address: usize) -> GlResult {
        self.outside_begin_end()?;
        let s = &mut self.select;
        if s.mode == gl::FEEDBACK {
            return Err(GlError::InvalidOperation);
        }
        if size < 0 {
            return Err(GlError::InvalidValue);
        }
        s.feedback_size = size as usize;
        s.feedback_address = address;
        s.feedback_type = ty;
        s.feedback_out = Vec::new();
        s.feedback_count = 0;
        Ok(())
    }

    /// glPassThrough: PASS_THROUGH_TOKEN and the value, in FEEDBACK mode only.
    pub fn pass_through(&mut self, token: f32) -> GlResult {
        self.outside_begin_end()?;
        let s = &mut self.select;
        if s.mode == gl::FEEDBACK {
            s.token(gl::PASS_THROUGH_TOKEN as f32);
            s.token(token);
        }
        Ok(())
    }

    /// glInitNames: writes the pending hit record and empties the name stack.
    pub fn init_names(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let s = &mut self.select;
        if s.mode == gl::SELECT {
            s.write_hit_record();
            s.reset_name_stack();
        }
        Ok(())
    }

    /// glLoadName: replaces the top name (INVALID_OPERATION on an empty stack).
    pub fn load_name(&mut self, name: u32) -> GlResult {
        self.outside_begin_end()?;
        let s = &mut self.select;
        if s.mode != gl::SELECT {
            return Ok(());
        }
        if s.names.is_empty() {
            return Err(GlError::InvalidOperation);
        }
        s.write_hit_record();
        if let Some(top) = s.names.last_mut() {
            *top = name;
        }
        Ok(())
    }

    /// glPushName (STACK_OVERFLOW beyond MAX_NAME_STACK_DEPTH).
    pub fn push_name(&mut self, name: u32) -> GlResult {
        self.outside_begin_end()?;
        let s = &mut self.select;
        if s.mode != gl::SELECT {
            return Ok(());
        }
        if s.names.len() >= MAX_NAME_STACK_DEPTH {
            return Err(GlError::StackOverflow);
        }
        s.write_hit_record();
        s.names.push(name);
        Ok(())
    }

    /// glPopName (STACK_UNDERFLOW on an empty stack).
    pub fn pop_name(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let s = &mut self.select;
        if s.mode != gl::SELECT {
            return Ok(());
        }
        if s.names.is_empty() {
            return Err(GlError::StackUnderflow);
        }
        s.write_hit_record();
        s.names.pop();
        Ok(())
    }

    /// glRenderMode's work once the caller checked glBegin/glEnd: leaves the current mode
    /// (returning its count, -1 on overflow, and keeping its values for
    /// [`Context::take_render_output`]) and enters `mode`.
    pub(crate) fn switch_render_mode(&mut self, mode: RenderMode) -> GlResult<i32> {
        let s = &mut self.select;
        let new = match mode {
            RenderMode::Render => gl::RENDER,
            RenderMode::Select => {
                if s.select_size == 0 {
                    return Err(GlError::InvalidOperation);
                }
                gl::SELECT
            }
            RenderMode::Feedback => {
                if s.feedback_size == 0 {
                    return Err(GlError::InvalidOperation);
                }
                gl::FEEDBACK
            }
        };
        let result = match s.mode {
            gl::SELECT => {
                s.write_hit_record();
                let r = if s.select_count > s.select_size {
                    -1
                } else {
                    s.hits
                };
                s.output = Some(RenderOutput::Select(std::mem::take(&mut s.select_out)));
                s.select_count = 0;
                s.hits = 0;
                s.reset_name_stack();
                r
            }
            gl::FEEDBACK => {
                let r = if s.feedback_count > s.feedback_size {
                    -1
                } else {
                    s.feedback_count.min(i32::MAX as usize) as i32
                };
                s.output = Some(RenderOutput::Feedback(std::mem::take(&mut s.feedback_out)));
                s.feedback_count = 0;
                r
            }
            _ => 0,
        };
        s.mode = new;
        self.render_mode = new;
        Ok(result)
    }

    /// The values the last glRenderMode that left SELECT or FEEDBACK produced (once).
    pub fn take_render_output(&mut self) -> Option<RenderOutput> {
        self.select.output.take()
    }

    /// NAME_STACK_DEPTH.
    pub fn name_stack_depth(&self) -> usize {
        self.select.names.len()
    }

    /// Feedback of a pixel rectangle command (glBitmap: BITMAP_TOKEN, glDrawPixels:
    /// DRAW_PIXEL_TOKEN, glCopyPixels: COPY_PIXEL_TOKEN) at the current raster position, when
    /// it is valid; call it instead of drawing whenever the render mode is not RENDER (in
    /// SELECT mode it does nothing: the raster position made the hit). glBitmap writes its
    /// token before it moves the raster position (Mesa 22: the next command's vertex is moved).
    pub fn feedback_pixel_rect(&mut self, token: u32) {
        let rp = &self.state.raster_pos;
        if !rp.valid {
            return;
        }
        let [x, y, z] = rp.window;
        let v = FeedbackVertex {
            win: [x, y, z, rp.clip_w],
            color: Vec4::from_array(rp.color),
            tex: Vec4::from_array(rp.tex_coords[0]),
        };
        self.select.pixel_rect(token, &v);
    }

    /// After glRasterPos/glWindowPos set the raster position: in SELECT mode a valid raster
    /// position is a hit at its window z (Mesa 22; section 5.2 leaves it open).
    pub fn select_raster_pos(&mut self) {
        let rp = &self.state.raster_pos;
        if self.select.mode == gl::SELECT && rp.valid {
            let z = rp.window[2];
            self.select.update_hit(z);
        }
    }

    /// The draw path's setup, with unit 0's texture coordinates carried through when feedback
    /// reports them (the layout has them only for units that texture).
    pub(crate) fn draw_setup(&self, points: bool) -> crate::pipeline::DrawSetup {
        let mut setup = crate::pipeline::DrawSetup::new(&self.state, points);
        let s = &self.select;
        if s.mode == gl::FEEDBACK && s.feedback_type.has_texture() && setup.layout.tex[0].is_none()
        {
            setup.layout.tex[0] = Some(setup.layout.stride);
            setup.layout.stride += 4;
        }
        setup
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enable::Cap;
    use crate::list::ListMode;
    use crate::state::raster::{PolygonMode, PrimitiveMode, ShadeModel};
    use luz_core::Face;

    /// A 100 x 100 context with the identity transforms: window x = 50 (x + 1), z = (z + 1) / 2.
    fn ctx() -> Context {
        crate::context::test_context(100, 100)
    }

    fn draw(c: &mut Context, mode: PrimitiveMode, verts: &[[f32; 3]]) {
        c.begin(mode).unwrap();
        for v in verts {
            c.vertex(Vec4::new(v[0], v[1], v[2], 1.0)).unwrap();
        }
        c.end().unwrap();
    }

    fn select_values(c: &mut Context) -> Vec<u32> {
        match c.take_render_output() {
            Some(RenderOutput::Select(v)) => v,
            other => panic!("no selection output: {other:?}"),
        }
    }

    fn feedback_values(c: &mut Context) -> Vec<f32> {
        match c.take_render_output() {
            Some(RenderOutput::Feedback(v)) => v,
            other => panic!("no feedback output: {other:?}"),
        }
    }

    const TRI: [[f32; 3]; 3] = [[-0.5, -0.5, 0.0], [0.5, -0.5, 0.5], [0.0, 0.5, -0.5]];

    #[test]
    fn depth_scaling_as_mesa() {
        assert_eq!(record_depth(0.0), 0);
        assert_eq!(record_depth(0.25), 1 << 30);
        assert_eq!(record_depth(0.75), 3 << 30);
        // 2^32 - 1 rounds to 2^32 in single precision, which truncates to 0 in 32 bits.
        assert_eq!(record_depth(1.0), 0);
    }

    #[test]
    fn hit_records_and_name_stack() {
        let mut c = ctx();
        assert_eq!(
            c.render_mode(RenderMode::Select),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(c.render_mode, gl::RENDER);
        // Name commands outside SELECT mode do nothing.
        c.push_name(5).unwrap();
        assert_eq!(c.pop_name(), Ok(()));
        assert_eq!(c.name_stack_depth(), 0);
        assert_eq!(c.select_buffer(-1, 0), Err(GlError::InvalidValue));
        c.select_buffer(64, 0x1000).unwrap();
        assert_eq!(c.render_mode(RenderMode::Select), Ok(0));
        assert_eq!(c.select_buffer(64, 0), Err(GlError::InvalidOperation));
        assert_eq!(c.load_name(1), Err(GlError::InvalidOperation));
        assert_eq!(c.pop_name(), Err(GlError::StackUnderflow));
        c.init_names().unwrap();
        c.push_name(7).unwrap();
        // Window depths 0.5, 0.75, 0.25.
        draw(&mut c, PrimitiveMode::Triangles, &TRI);
        c.load_name(8).unwrap();
        c.push_name(9).unwrap();
        // Clipped at x = ±1: z from 0.375 to 0.625, window 0.6875 and 0.8125.
        draw(
            &mut c,
            PrimitiveMode::Lines,
            &[[-2.0, 0.0, 0.25], [2.0, 0.0, 0.75]],
        );
        c.pop_name().unwrap();
        c.load_name(10).unwrap();
        draw(&mut c, PrimitiveMode::Points, &[[3.0, 0.0, 0.0]]);
        c.load_name(11).unwrap();
        // A back-facing triangle, culled.
        c.set_enabled(Cap::CullFace, true).unwrap();
        draw(
            &mut c,
            PrimitiveMode::Triangles,
            &[[-0.5, -0.5, 0.0], [0.0, 0.5, 0.0], [0.5, -0.5, 0.0]],
        );
        c.set_enabled(Cap::CullFace, false).unwrap();
        for i in 0..MAX_NAME_STACK_DEPTH as u32 - 1 {
            c.push_name(i).unwrap();
        }
        assert_eq!(c.push_name(99), Err(GlError::StackOverflow));
        assert_eq!(c.name_stack_depth(), 64);
        assert_eq!(c.render_mode(RenderMode::Render), Ok(2));
        assert_eq!(c.name_stack_depth(), 0);
        assert_eq!(
            select_values(&mut c),
            [1, 1 << 30, 3 << 30, 7, 2, 2952790016, 3489660928, 8, 9]
        );
    }

    #[test]
    fn select_overflow_is_minus_one() {
        let mut c = ctx();
        c.select_buffer(5, 0).unwrap();
        c.render_mode(RenderMode::Select).unwrap();
        c.push_name(1).unwrap();
        c.push_name(2).unwrap();
        draw(
            &mut c,
            PrimitiveMode::Triangles,
            &[[0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [0.0, 0.5, 0.0]],
        );
        c.load_name(3).unwrap();
        draw(
            &mut c,
            PrimitiveMode::Triangles,
            &[[0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [0.0, 0.5, 0.0]],
        );
        assert_eq!(c.render_mode(RenderMode::Render), Ok(-1));
        assert_eq!(select_values(&mut c), [2, 1 << 31, 1 << 31, 1, 2]);
    }

    #[test]
    fn compiled_name_commands() {
        let mut c = ctx();
        c.new_list(1, ListMode::Compile).unwrap();
        c.submit(|c| c.init_names());
        c.submit(|c| c.push_name(21));
        c.submit(|c| c.pass_through(5.0));
        c.end_list().unwrap();
        c.select_buffer(16, 0).unwrap();
        c.render_mode(RenderMode::Select).unwrap();
        c.push_name(20).unwrap();
        draw(&mut c, PrimitiveMode::Points, &[[0.0, 0.0, 0.0]]);
        c.call_list(1).unwrap();
        draw(&mut c, PrimitiveMode::Points, &[[0.0, 0.0, 0.5]]);
        assert_eq!(c.render_mode(RenderMode::Render), Ok(2));
        assert_eq!(
            select_values(&mut c),
            [1, 1 << 31, 1 << 31, 20, 1, 3 << 30, 3 << 30, 21]
        );
    }

    #[test]
    fn feedback_of_a_lit_triangle() {
        let mut c = ctx();
        assert_eq!(
            c.feedback_buffer(-1, FeedbackType::D3Color, 0),
            Err(GlError::InvalidValue)
        );
        c.feedback_buffer(64, FeedbackType::D3Color, 0).unwrap();
        c.render_mode(RenderMode::Feedback).unwrap();
        assert_eq!(
            c.feedback_buffer(64, FeedbackType::D2, 0),
            Err(GlError::InvalidOperation)
        );
        c.pass_through(42.5).unwrap();
        c.set_enabled(Cap::Lighting, true).unwrap();
        c.set_enabled(Cap::Light(0), true).unwrap();
        // Light 0: white diffuse from +z; material ambient 0.2, diffuse 0.8; scene ambient 0.2.
        // Colour = 0.04 + 0.8 (n · z): 0.84 for n = z, 0.68 for n · z = 0.8.
        c.begin(PrimitiveMode::Triangles).unwrap();
        for (n, v) in [
            ([0.0, 0.0, 1.0], TRI[0]),
            ([0.6, 0.0, 0.8], TRI[1]),
            ([0.0, 0.6, 0.8], TRI[2]),
        ] {
            c.normal(luz_core::Vec3::new(n[0], n[1], n[2])).unwrap();
            c.vertex(Vec4::new(v[0], v[1], v[2], 1.0)).unwrap();
        }
        c.end().unwrap();
        let n = c.render_mode(RenderMode::Render).unwrap();
        let v = feedback_values(&mut c);
        assert_eq!(n, 25);
        let expect = [
            gl::PASS_THROUGH_TOKEN as f32,
            42.5,
            gl::POLYGON_TOKEN as f32,
            3.0,
            25.0,
            25.0,
            0.5,
            0.84,
            0.84,
            0.84,
            1.0,
            75.0,
            25.0,
            0.75,
            0.68,
            0.68,
            0.68,
            1.0,
            50.0,
            75.0,
            0.25,
            0.68,
            0.68,
            0.68,
            1.0,
        ];
        assert_eq!(v.len(), expect.len());
        for (a, b) in v.iter().zip(expect.iter()) {
            assert!((a - b).abs() < 1e-5, "{v:?}");
        }
    }

    #[test]
    fn clipped_polygon_flat_and_4d() {
        let mut c = ctx();
        c.feedback_buffer(256, FeedbackType::D4ColorTexture, 0)
            .unwrap();
        c.render_mode(RenderMode::Feedback).unwrap();
        c.shade_model(ShadeModel::Flat).unwrap();
        c.tex_coord(0, Vec4::new(0.5, 0.25, 0.0, 1.0)).unwrap();
        c.begin(PrimitiveMode::Polygon).unwrap();
        for (i, p) in [[-2.0, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
            .iter()
            .enumerate()
        {
            c.color(Vec4::new(i as f32 * 0.25, 0.0, 0.0, 1.0)).unwrap();
            c.vertex(Vec4::new(p[0], p[1], 0.0, 1.0)).unwrap();
        }
        c.end().unwrap();
        let n = c.render_mode(RenderMode::Render).unwrap();
        let v = feedback_values(&mut c);
        // One polygon of 5 vertices (x = -1 cuts off a corner), 12 values each.
        assert_eq!(n, 2 + 5 * 12);
        assert_eq!(&v[..2], &[gl::POLYGON_TOKEN as f32, 5.0]);
        for k in 0..5 {
            let r = &v[2 + 12 * k..2 + 12 * (k + 1)];
            // w = 1; the polygon's colour is its first vertex's (flat, table 2.6): red 0.
            assert_eq!(r[3], 1.0);
            assert_eq!(&r[4..8], &[0.0, 0.0, 0.0, 1.0]);
            assert_eq!(&r[8..], &[0.5, 0.25, 0.0, 1.0]);
            assert!(r[0] >= 0.0 && r[0] <= 75.0);
        }
    }

    #[test]
    fn polygon_mode_line_and_point_tokens() {
        let mut c = ctx();
        c.feedback_buffer(256, FeedbackType::D2, 0).unwrap();
        c.render_mode(RenderMode::Feedback).unwrap();
        c.polygon_mode(Face::FrontAndBack, PolygonMode::Line)
            .unwrap();
        c.begin(PrimitiveMode::Quads).unwrap();
        for (i, p) in [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
            .iter()
            .enumerate()
        {
            c.edge_flag(i != 2).unwrap();
            c.vertex(Vec4::new(p[0], p[1], 0.0, 1.0)).unwrap();
        }
        c.end().unwrap();
        c.polygon_mode(Face::FrontAndBack, PolygonMode::Point)
            .unwrap();
        c.edge_flag(true).unwrap();
        draw(
            &mut c,
            PrimitiveMode::Triangles,
            &[[-0.5, -0.5, 0.0], [0.5, -0.5, 0.0], [0.0, 0.5, 0.0]],
        );
        c.polygon_mode(Face::FrontAndBack, PolygonMode::Fill)
            .unwrap();
        draw(
            &mut c,
            PrimitiveMode::LineStrip,
            &[[-0.5, 0.0, 0.0], [0.5, 0.0, 0.0], [0.5, 0.5, 0.0]],
        );
        c.render_mode(RenderMode::Render).unwrap();
        let v = feedback_values(&mut c);
        let (reset, line, point) = (
            gl::LINE_RESET_TOKEN as f32,
            gl::LINE_TOKEN as f32,
            gl::POINT_TOKEN as f32,
        );
        let expect = [
            // Edges 0-1, 1-2 and 3-0 (vertex 2's edge flag is off).
            reset, 25.0, 25.0, 75.0, 25.0, line, 75.0, 25.0, 75.0, 75.0, line, 25.0, 75.0, 25.0,
            25.0, point, 25.0, 25.0, point, 75.0, 25.0, point, 50.0, 75.0, reset, 25.0, 50.0, 75.0,
            50.0, line, 75.0, 50.0, 75.0, 75.0,
        ];
        assert_eq!(v, expect);
    }

    #[test]
    fn feedback_overflow_and_types() {
        let mut c = ctx();
        c.feedback_buffer(5, FeedbackType::D3, 0).unwrap();
        c.render_mode(RenderMode::Feedback).unwrap();
        draw(
            &mut c,
            PrimitiveMode::Points,
            &[[0.0, 0.0, 0.0], [0.5, 0.0, 0.0]],
        );
        assert_eq!(c.render_mode(RenderMode::Render), Ok(-1));
        assert_eq!(
            feedback_values(&mut c),
            [
                gl::POINT_TOKEN as f32,
                50.0,
                50.0,
                0.5,
                gl::POINT_TOKEN as f32
            ]
        );
        assert_eq!(
            c.get(gl::FEEDBACK_BUFFER_TYPE).unwrap().to_ints(),
            [gl::GL_3D as i32]
        );
        assert_eq!(c.get(gl::FEEDBACK_BUFFER_SIZE).unwrap().to_ints(), [5]);
        assert_eq!(
            c.get_pointer(crate::get::PointerQuery::FeedbackBuffer),
            Ok(0)
        );
    }

    #[test]
    fn pixel_rect_tokens_and_raster_position_hits() {
        let mut c = ctx();
        c.state.raster_pos.window = [75.0, 50.0, 0.75];
        c.state.raster_pos.clip_w = 2.0;
        c.state.raster_pos.color = [1.0, 0.5, 0.0, 1.0];
        c.state.raster_pos.tex_coords[0] = [0.25, 0.75, 0.0, 1.0];
        c.select_buffer(8, 0).unwrap();
        c.render_mode(RenderMode::Select).unwrap();
        c.push_name(3).unwrap();
        c.select_raster_pos();
        c.feedback_pixel_rect(gl::BITMAP_TOKEN);
        assert_eq!(c.render_mode(RenderMode::Render), Ok(1));
        assert_eq!(select_values(&mut c), [1, 3 << 30, 3 << 30, 3]);
        c.feedback_buffer(64, FeedbackType::D4ColorTexture, 0)
            .unwrap();
        c.render_mode(RenderMode::Feedback).unwrap();
        c.select_raster_pos();
        c.feedback_pixel_rect(gl::DRAW_PIXEL_TOKEN);
        c.state.raster_pos.valid = false;
        c.feedback_pixel_rect(gl::COPY_PIXEL_TOKEN);
        assert_eq!(c.render_mode(RenderMode::Render), Ok(13));
        let v = feedback_values(&mut c);
        let t = gl::DRAW_PIXEL_TOKEN as f32;
        assert_eq!(
            v,
            [t, 75.0, 50.0, 0.75, 2.0, 1.0, 0.5, 0.0, 1.0, 0.25, 0.75, 0.0, 1.0]
        );
    }
}
