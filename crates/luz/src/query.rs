//! Occlusion queries (OpenGL 1.5 section 4.1.6A, GL_ARB_occlusion_query): query objects, the
//! SAMPLES_PASSED counter, and the commands glGenQueries, glDeleteQueries, glIsQuery,
//! glBeginQuery, glEndQuery, glGetQueryiv and glGetQueryObject{i,ui}v (section 6.1.12).
//!
//! In: typed targets and parameters from the C boundary, and the counts of samples the drawing
//! paths report while a query is active. Out: query object names and results.
//! Invariants:
//! - Query objects belong to the context, not to its share group: appendix D of GL 1.5 shares
//!   display lists, textures and buffer objects only, and Mesa keeps them per context.
//! - A name is "reserved" (glGenQueries) until its first glBeginQuery makes it an object; only
//!   objects are queries for glIsQuery and glGetQueryObject, as in Mesa. glBeginQuery with an
//!   unused name makes the object (GL 1.5 has no "name not generated" error).
//! - While a query is active every drawing path builds its per-fragment pipeline with
//!   `count_samples` ([`Queries::counted`]) and adds what passed ([`Queries::draw_counted`]);
//!   glClear, glAccum and the raster position add nothing. luz draws synchronously, so a result
//!   is available as soon as glEndQuery returns.
//! - With no multisample buffer a sample is a fragment: the count is the fragments that pass
//!   the pixel ownership, scissor, alpha, stencil and depth tests (a disabled test passes).
//! Errors as Mesa 22: glBeginQuery with a query active or with name 0, glEndQuery without one,
//! glGetQueryObject of a name that is no object or is active: InvalidOperation; a negative count
//! InvalidValue; more names than luz keeps OutOfMemory before anything is allocated.

use crate::context::Context;
use crate::shared::Namespace;
use luz_core::{GlError, GlResult};
use luz_fragment::{FragmentOpsState, FragmentPipeline, Framebuffer};
use std::sync::atomic::{AtomicU64, Ordering};

/// QUERY_COUNTER_BITS of SAMPLES_PASSED: the counter is 64 bits, as Mesa's for llvmpipe
/// (section 4.1.6A asks for at least as many bits as the framebuffer has pixels).
pub const SAMPLES_PASSED_COUNTER_BITS: i32 = 64;

/// The targets of glBeginQuery (GL 1.5: SAMPLES_PASSED only).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QueryTarget {
    SamplesPassed,
}

impl QueryTarget {
    pub fn from_gl(e: u32) -> Option<QueryTarget> {
        (e == luz_core::gl::SAMPLES_PASSED).then_some(QueryTarget::SamplesPassed)
    }
}

/// glGetQueryiv parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum QueryParam {
    CounterBits,
    CurrentQuery,
}

impl QueryParam {
    pub fn from_gl(e: u32) -> Option<QueryParam> {
        match e {
            luz_core::gl::QUERY_COUNTER_BITS => Some(QueryParam::CounterBits),
            luz_core::gl::CURRENT_QUERY => Some(QueryParam::CurrentQuery),
            _ => None,
        }
    }
}

/// What glGetQueryObject reads from a finished query object.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct QueryObjectState {
    /// QUERY_RESULT: the samples that passed between its glBeginQuery and glEndQuery.
    pub result: u64,
    /// QUERY_RESULT_AVAILABLE: always true, luz renders synchronously.
    pub available: bool,
}

/// One query object.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct QueryObject {
    result: u64,
}

/// A context's query objects and its active SAMPLES_PASSED query.
#[derive(Default)]
pub struct Queries {
    pub(crate) objects: Namespace<QueryObject>,
    /// The name of the active SAMPLES_PASSED query (CURRENT_QUERY), if any.
    active: Option<u32>,
    /// Samples passed since the active query began. Drawing paths that hold the context
    /// immutably add to it, hence the atomic.
    passed: AtomicU64,
}

impl Queries {
    /// Whether fragments are being counted.
    pub(crate) fn counting(&self) -> bool {
        self.active.is_some()
    }

    /// `ops` with [`FragmentOpsState::count_samples`] set while a query is active.
    pub(crate) fn counted(&self, ops: FragmentOpsState) -> FragmentOpsState {
        FragmentOpsState { count_samples: self.counting(), ..ops }
    }

    /// Runs `op` (a draw through `pipe`) once per colour buffer `draw_buffer` names, as
    /// `crate::framebuffer::for_each_draw_buffer` does, and adds the samples that passed to
    /// the active query. Every run starts from the same depth and stencil values, so each
    /// passes the same fragments: only the first run is counted (a fragment drawn into the
    /// front and back buffers is one sample).
    pub(crate) fn draw_counted(
        &self,
        fb: &mut Framebuffer,
        draw_buffer: u32,
        pipe: &FragmentPipeline,
        mut op: impl FnMut(&mut Framebuffer),
    ) {
        let mut first: Option<u64> = None;
        crate::framebuffer::for_each_draw_buffer(fb, draw_buffer, |fb| {
            op(fb);
            let n = pipe.take_samples_passed();
            first.get_or_insert(n);
        });
        if let (Some(n), true) = (first, self.counting()) {
            self.add_samples_passed(n);
        }
    }

    /// Adds `n` samples to the active query (the counter saturates; none is active: nothing).
    pub(crate) fn add_samples_passed(&self, n: u64) {
        if self.counting() && n > 0 {
            // The only writers are this context's draws, one at a time: load and store suffice.
            let now = self.passed.load(Ordering::Relaxed);
            self.passed.store(now.saturating_add(n), Ordering::Relaxed);
        }
    }

    /// Ends the active query, storing its count in its object.
    fn end_active(&mut self) {
        if let Some(id) = self.active.take() {
            let n = self.passed.swap(0, Ordering::Relaxed);
            if let Some(Some(q)) = self.objects.names.get_mut(&id) {
                q.result = n;
            }
        }
    }
}

impl Context {
    /// glGenQueries: `n` unused names, reserved (no object until glBeginQuery).
    pub fn gen_queries(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        let n = usize::try_from(n).map_err(|_| GlError::InvalidValue)?;
        self.queries.objects.gen(n).ok_or(GlError::OutOfMemory)
    }

    /// glDeleteQueries: 0 and unused names are ignored; deleting the active query ends it
    /// first (as Mesa does; its result is lost with it).
    pub fn delete_queries(&mut self, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        for &name in names {
            if name == 0 {
                continue;
            }
            if self.queries.active == Some(name) {
                self.queries.end_active();
            }
            self.queries.objects.remove(name);
        }
        Ok(())
    }

    /// glIsQuery: whether `id` names a query object (a name glGenQueries reserved is not one
    /// until its first glBeginQuery).
    pub fn is_query(&self, id: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(id != 0 && self.queries.objects.is_object(id))
    }

    /// glBeginQuery (section 4.1.6A): makes `id` the active query of `target`, its counter 0.
    pub fn begin_query(&mut self, target: QueryTarget, id: u32) -> GlResult {
        self.outside_begin_end()?;
        let QueryTarget::SamplesPassed = target;
        if self.queries.active.is_some() || id == 0 {
            return Err(GlError::InvalidOperation);
        }
        self.queries.objects.insert(id, QueryObject::default());
        self.queries.passed.store(0, Ordering::Relaxed);
        self.queries.active = Some(id);
        Ok(())
    }

    /// glEndQuery: the active query of `target` takes its count as its result.
    pub fn end_query(&mut self, target: QueryTarget) -> GlResult {
        self.outside_begin_end()?;
        let QueryTarget::SamplesPassed = target;
        if self.queries.active.is_none() {
            return Err(GlError::InvalidOperation);
        }
        self.queries.end_active();
        Ok(())
    }

    /// glGetQueryiv.
    pub fn get_query(&self, target: QueryTarget, pname: QueryParam) -> GlResult<i32> {
        self.outside_begin_end()?;
        let QueryTarget::SamplesPassed = target;
        Ok(match pname {
            QueryParam::CounterBits => SAMPLES_PASSED_COUNTER_BITS,
            QueryParam::CurrentQuery => self.queries.active.unwrap_or(0) as i32,
        })
    }

    /// The state glGetQueryObject{i,ui}v reads from query object `id`: InvalidOperation if `id`
    /// is no query object or is the active query. The C side picks the parameter afterwards,
    /// so a bad name is reported before a bad parameter, as in Mesa.
    pub fn query_object(&self, id: u32) -> GlResult<QueryObjectState> {
        self.outside_begin_end()?;
        if self.queries.active == Some(id) {
            return Err(GlError::InvalidOperation);
        }
        let q = self.queries.objects.get(id).ok_or(GlError::InvalidOperation)?;
        Ok(QueryObjectState { result: q.result, available: true })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::raster::PrimitiveMode;
    use crate::{ColorFormat, ContextConfig};

    fn ctx() -> Context {
        crate::context::test_context(16, 16)
    }

    #[test]
    fn names_objects_and_the_active_query() {
        let mut c = ctx();
        let names = c.gen_queries(3).unwrap();
        assert_eq!(names, vec![1, 2, 3]);
        assert_eq!(c.is_query(1), Ok(false), "reserved, not yet an object");
        assert_eq!(c.query_object(1), Err(GlError::InvalidOperation));
        assert_eq!(c.begin_query(QueryTarget::SamplesPassed, 0), Err(GlError::InvalidOperation));
        c.begin_query(QueryTarget::SamplesPassed, 2).unwrap();
        assert_eq!(c.is_query(2), Ok(true));
        assert_eq!(c.get_query(QueryTarget::SamplesPassed, QueryParam::CurrentQuery), Ok(2));
        assert_eq!(c.begin_query(QueryTarget::SamplesPassed, 3), Err(GlError::InvalidOperation));
        assert_eq!(c.query_object(2), Err(GlError::InvalidOperation), "active");
        c.end_query(QueryTarget::SamplesPassed).unwrap();
        assert_eq!(c.end_query(QueryTarget::SamplesPassed), Err(GlError::InvalidOperation));
        assert_eq!(c.get_query(QueryTarget::SamplesPassed, QueryParam::CurrentQuery), Ok(0));
        assert_eq!(c.get_query(QueryTarget::SamplesPassed, QueryParam::CounterBits), Ok(64));
        assert_eq!(c.query_object(2), Ok(QueryObjectState { result: 0, available: true }));
        // An unused name becomes an object at glBeginQuery.
        c.begin_query(QueryTarget::SamplesPassed, 77).unwrap();
        // Deleting the active query ends it.
        c.delete_queries(&[0, 77, 500]).unwrap();
        assert_eq!(c.get_query(QueryTarget::SamplesPassed, QueryParam::CurrentQuery), Ok(0));
        assert_eq!(c.is_query(77), Ok(false));
        c.begin_query(QueryTarget::SamplesPassed, 1).unwrap();
        c.end_query(QueryTarget::SamplesPassed).unwrap();
        assert_eq!(c.gen_queries(-1), Err(GlError::InvalidValue));
        assert_eq!(c.gen_queries(i32::MAX), Err(GlError::OutOfMemory));
        assert_eq!(c.gen_queries(2).unwrap(), vec![4, 5], "names in use are skipped");
    }

    /// The samples a 10 x 10 quad at window depth `(z + 1) / 2` passes, drawn inside a query.
    fn quad_samples(c: &mut Context, x0: f32, x1: f32, z: f32) -> u64 {
        c.begin_query(QueryTarget::SamplesPassed, 9).unwrap();
        quad(c, x0, x1, z);
        c.end_query(QueryTarget::SamplesPassed).unwrap();
        assert_eq!(c.take_error(), None);
        c.query_object(9).unwrap().result
    }

    fn quad(c: &mut Context, x0: f32, x1: f32, z: f32) {
        c.begin(PrimitiveMode::Quads).unwrap();
        for (x, y) in [(x0, 2.0), (x1, 2.0), (x1, 12.0), (x0, 12.0)] {
            c.vertex(crate::Vec4::new(x, y, z, 1.0)).unwrap();
        }
        c.end().unwrap();
    }

    #[test]
    fn draws_count_the_fragments_that_pass() {
        use crate::enable::Cap;
        use crate::pixels::ColorBufferName;
        use luz_core::CompareFunc;
        let mut c = Context::new(
            ContextConfig {
                color: ColorFormat::Rgba8,
                depth_bits: 24,
                stencil_bits: 8,
                accum_bits: 0,
                double_buffered: true,
            },
            None,
        );
        c.bind_drawable(16, 16).unwrap();
        c.ortho(0.0, 16.0, 0.0, 16.0, -1.0, 1.0).unwrap();
        // Pixel centres x + 0.5 in [2, 12): 10 x 10 fragments.
        assert_eq!(quad_samples(&mut c, 2.0, 12.0, 0.0), 100);
        // Outside a query nothing is counted, and the next query starts from 0.
        quad(&mut c, 2.0, 12.0, 0.0);
        assert_eq!(quad_samples(&mut c, 2.0, 7.0, 0.0), 50);
        // Depth: the left half is covered nearer (window z 0.25) before the query; LESS at 0.5
        // passes only the right half.
        c.set_enabled(Cap::DepthTest, true).unwrap();
        c.depth_func(CompareFunc::Less).unwrap();
        c.clear(luz_fragment::ClearMask { color: true, depth: true, stencil: true, accum: false }).unwrap();
        quad(&mut c, 2.0, 7.0, 0.5);
        assert_eq!(quad_samples(&mut c, 2.0, 12.0, 0.0), 50);
        // Now everything is at 0.5 or nearer: LESS at 0.5 passes nothing, and glClear counts
        // nothing either.
        c.begin_query(QueryTarget::SamplesPassed, 9).unwrap();
        c.clear(luz_fragment::ClearMask { color: true, depth: false, stencil: false, accum: false }).unwrap();
        quad(&mut c, 2.0, 12.0, 0.0);
        c.end_query(QueryTarget::SamplesPassed).unwrap();
        assert_eq!(c.query_object(9).unwrap().result, 0);
        c.set_enabled(Cap::DepthTest, false).unwrap();
        // A stencil test that never passes counts nothing.
        c.set_enabled(Cap::StencilTest, true).unwrap();
        c.stencil_func(CompareFunc::Never, 0, !0).unwrap();
        assert_eq!(quad_samples(&mut c, 2.0, 12.0, 0.0), 0);
        c.set_enabled(Cap::StencilTest, false).unwrap();
        // The colour mask and the draw buffer change what is written, not what is counted:
        // FRONT_AND_BACK draws each fragment into two buffers and counts it once.
        c.color_mask([false; 4]).unwrap();
        assert_eq!(quad_samples(&mut c, 2.0, 12.0, 0.0), 100);
        c.color_mask([true; 4]).unwrap();
        c.draw_buffer(ColorBufferName::FrontAndBack).unwrap();
        assert_eq!(quad_samples(&mut c, 2.0, 12.0, 0.0), 100);
        c.draw_buffer(ColorBufferName::None).unwrap();
        assert_eq!(quad_samples(&mut c, 2.0, 12.0, 0.0), 100);
        c.draw_buffer(ColorBufferName::Back).unwrap();
        // The scissor box cuts fragments before they are counted: 5 x 4 of them remain.
        c.set_enabled(Cap::ScissorTest, true).unwrap();
        c.scissor(0, 0, 7, 6).unwrap();
        assert_eq!(quad_samples(&mut c, 2.0, 12.0, 0.0), 20);
    }

    #[test]
    fn counts_of_draws_in_flight_are_added() {
        let c = ctx();
        c.queries.add_samples_passed(5);
        assert_eq!(c.queries.passed.load(Ordering::Relaxed), 0, "no active query: nothing counted");
        let mut c = c;
        c.begin_query(QueryTarget::SamplesPassed, 1).unwrap();
        c.queries.add_samples_passed(5);
        c.queries.add_samples_passed(7);
        c.end_query(QueryTarget::SamplesPassed).unwrap();
        assert_eq!(c.query_object(1).unwrap().result, 12);
        // A new glBeginQuery starts from 0.
        c.begin_query(QueryTarget::SamplesPassed, 1).unwrap();
        c.end_query(QueryTarget::SamplesPassed).unwrap();
        assert_eq!(c.query_object(1).unwrap().result, 0);
    }
}
