//! A rendering context: the GL state, the framebuffer it draws into, the share group it uses,
//! and the bookkeeping of commands in progress (glBegin/glEnd, display list compilation).
//!
//! In: typed commands (methods here and in the command modules). Out: pixels in the framebuffer
//! and answers to queries. Invariants: a method that returns an error changed nothing; the first
//! error sticks until [`Context::take_error`] (glGetError) reads it (section 2.5).

use crate::list::{Command, DisplayList, Entry, ListBuilder, ListCommand, ListMode};
use crate::pipeline::DrawCache;
use crate::shared::{lock, Shared};
use crate::state::current::VertexInput;
use crate::state::raster::PrimitiveMode;
use crate::state::State;
use luz_core::{GlError, GlResult};
use crate::framebuffer::{FramebufferGuard, SharedFramebuffer};
use luz_fragment::{ColorFormat, Framebuffer};
use std::sync::Arc;

/// The largest glGenLists range luz reserves (GL_OUT_OF_MEMORY beyond: every name gets an empty
/// list object at once, section 5.4).
const MAX_GEN_LISTS: i32 = 1 << 20;

/// What a context's default framebuffer has (OSMesaCreateContextExt, a GLX visual).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContextConfig {
    pub color: ColorFormat,
    pub depth_bits: u32,
    pub stencil_bits: u32,
    pub accum_bits: u32,
    pub double_buffered: bool,
}

impl ContextConfig {
    /// Single-buffered RGBA8 with a 24-bit depth and an 8-bit stencil buffer, no accumulation
    /// buffer: what most OSMesa programs ask for.
    pub const RGBA8_DEPTH24_STENCIL8: ContextConfig = ContextConfig {
        color: ColorFormat::Rgba8,
        depth_bits: 24,
        stencil_bits: 8,
        accum_bits: 0,
        double_buffered: false,
    };
}

/// A context of [`ContextConfig::RGBA8_DEPTH24_STENCIL8`] bound to a `width` x `height`
/// framebuffer, for the engine's unit tests.
#[cfg(test)]
pub(crate) fn test_context(width: u32, height: u32) -> Context {
    let mut c = Context::new(ContextConfig::RGBA8_DEPTH24_STENCIL8, None);
    c.bind_drawable(width, height).expect("a small framebuffer");
    c
}

/// The primitive between glBegin and glEnd.
pub(crate) struct Immediate {
    pub mode: PrimitiveMode,
    pub input: VertexInput,
    /// Vertices already run through the vertex stage (glMaterial inside glBegin/glEnd makes the
    /// vertices before it use the old material).
    pub processed: crate::pipeline::ProcessedVertices,
    /// A vertex found no memory: the later ones of this primitive are GL_OUT_OF_MEMORY at once
    /// (no retry of an allocation that just failed, once per call).
    pub out_of_memory: bool,
}

pub struct Context {
    pub state: State,
    pub(crate) shared: Arc<Shared>,
    pub(crate) config: ContextConfig,
    /// The default framebuffer: the context's own (OSMesa) or its drawable's (GLX), shared
    /// with the other contexts current on that drawable. Commands lock it for their run
    /// (crate::framebuffer).
    pub(crate) fb: Option<SharedFramebuffer>,
    /// The read drawable's buffers when they are not the draw drawable's (glXMakeContextCurrent
    /// with two drawables, GLX 1.4 section 3.3.7): glReadPixels, glCopyPixels and glCopyTexImage
    /// read there.
    pub(crate) read_fb: Option<SharedFramebuffer>,
    error: Option<GlError>,
    /// Debug output (GL_KHR_debug, crate::debug): the messages for the errors recorded here.
    pub(crate) debug: crate::debug::DebugState,
    pub(crate) immediate: Option<Immediate>,
    pub(crate) list: Option<ListBuilder>,
    pub(crate) call_depth: u32,
    pub(crate) attrib_stack: Vec<crate::attrib::AttribFrame>,
    pub(crate) client_attrib_stack: Vec<crate::attrib::ClientAttribFrame>,
    pub(crate) cache: DrawCache,
    /// The vertex columns of the last glBegin/glEnd, kept for their capacity.
    pub(crate) cache_input: VertexInput,
    /// Query objects and the active occlusion query (crate::query).
    pub(crate) queries: crate::query::Queries,
    /// Whether a drawable has been bound yet (the first binding sets viewport and scissor).
    pub(crate) bound_once: bool,
    /// glRenderMode: RENDER, SELECT or FEEDBACK (crate::select keeps it in step).
    pub(crate) render_mode: u32,
    /// Selection and feedback state and results (crate::select).
    pub(crate) select: crate::select::SelectFeedback,
}

/// A context's share group (display lists, textures, buffer objects: appendix D), held apart
/// from the context so that a new context can join it while the first is in use in another
/// thread.
#[derive(Clone, Default)]
pub struct ShareGroup(Arc<Shared>);

impl Context {
    /// A context in share group `share` (another context's), or in a new one for `None`.
    pub fn new(config: ContextConfig, share: Option<&ShareGroup>) -> Context {
        Context {
            state: State::new(0, 0, config.double_buffered),
            shared: share.map(|g| g.0.clone()).unwrap_or_default(),
            config,
            fb: None,
            read_fb: None,
            error: None,
            debug: Default::default(),
            immediate: None,
            list: None,
            call_depth: 0,
            attrib_stack: Vec::new(),
            client_attrib_stack: Vec::new(),
            cache: DrawCache::default(),
            cache_input: VertexInput::default(),
            queries: Default::default(),
            bound_once: false,
            render_mode: luz_core::gl::RENDER,
            select: Default::default(),
        }
    }

    /// The share group this context uses, for [`Context::new`].
    pub fn share_group(&self) -> ShareGroup {
        ShareGroup(self.shared.clone())
    }

    pub fn config(&self) -> ContextConfig {
        self.config
    }

    /// Makes the default framebuffer `width` x `height` (a drawable was bound or resized). The
    /// first time, the viewport and scissor box take that size (section 2.11.1, 4.1.2).
    pub fn bind_drawable(&mut self, width: u32, height: u32) -> GlResult {
        let color = self.config.color;
        self.bind_drawable_as(width, height, color)
    }

    /// As [`Context::bind_drawable`], with colour buffer format `color` (OSMesa picks it from the
    /// type of the program's buffer: a GL_FLOAT buffer gets a float colour buffer, as in Mesa).
    /// The framebuffer bound is resized in place (shared with other contexts, it stays shared);
    /// a new one is made when there is none or its colour format differs.
    pub fn bind_drawable_as(&mut self, width: u32, height: u32, color: ColorFormat) -> GlResult {
        let c = self.config;
        let same_format = self.fb.as_ref().map(|shared| shared.lock().color.format == color);
        match &self.fb {
            Some(shared) if same_format == Some(true) => {
                let mut fb = shared.lock();
                if fb.width != width || fb.height != height {
                    fb.resize(width, height)?;
                }
            }
            _ => {
                let fb = Framebuffer::with_buffers(
                    width,
                    height,
                    color,
                    c.depth_bits,
                    c.stencil_bits,
                    c.accum_bits,
                    c.double_buffered,
                )?;
                self.fb = Some(SharedFramebuffer::new(fb));
            }
        }
        self.first_binding(width, height);
        Ok(())
    }

    /// Binds `fb`, a drawable's buffers that other contexts may draw into too (GLX). Nothing
    /// is copied: the context draws into those buffers from now on.
    pub fn bind_framebuffer(&mut self, fb: SharedFramebuffer) {
        let (w, h) = {
            let g = fb.lock();
            (g.width, g.height)
        };
        self.fb = Some(fb);
        self.first_binding(w, h);
    }

    /// The first binding sets the viewport and scissor box to the drawable's size (sections
    /// 2.11.1, 4.1.2).
    fn first_binding(&mut self, width: u32, height: u32) {
        if !self.bound_once {
            self.bound_once = true;
            self.state.transform.viewport =
                crate::state::transform::Viewport { x: 0, y: 0, width: width as i32, height: height as i32 };
            self.state.ops.scissor = [0, 0, width as i32, height as i32];
        }
    }

    /// Makes `fb` the buffers pixels are read from (None: the draw buffers, the usual case).
    pub fn bind_read_framebuffer(&mut self, fb: Option<SharedFramebuffer>) {
        self.read_fb = fb.filter(|r| !self.fb.as_ref().is_some_and(|d| d.same(r)));
    }

    /// The bound framebuffer's handle (a GLX drawable keeps it for the next context).
    pub fn shared_framebuffer(&self) -> Option<&SharedFramebuffer> {
        self.fb.as_ref()
    }

    /// The framebuffer, once a drawable is bound, locked; colour access sees the selected
    /// colour buffer. Engine code that draws locks it once and runs its work through
    /// `crate::framebuffer::for_each_draw_buffer(&mut fb, self.state.draw_buffer, |fb| ..)`;
    /// code that reads colour calls `crate::framebuffer::select_read(&mut fb,
    /// self.state.read_buffer)` first. Never lock it twice in one thread (it panics).
    pub fn framebuffer(&self) -> Option<FramebufferGuard<'_>> {
        self.fb.as_ref().map(|f| f.lock())
    }

    /// The framebuffer with the buffer READ_BUFFER names selected (what glReadPixels reads:
    /// OSMesa and GLX copy out the image through it).
    pub fn framebuffer_for_read(&self) -> Option<FramebufferGuard<'_>> {
        let mut g = match &self.read_fb {
            Some(r) => r.lock(),
            None => self.framebuffer()?,
        };
        crate::framebuffer::select_read(&mut g, self.state.read_buffer);
        Some(g)
    }

    /// Records `e` unless an earlier error is still unread.
    pub fn record_error(&mut self, e: GlError) {
        if self.error.is_none() {
            self.error = Some(e);
        }
        self.debug.emit_error(e);
    }

    pub fn record(&mut self, r: GlResult) {
        if let Err(e) = r {
            self.record_error(e);
        }
    }

    /// glGetError: the recorded error, cleared. Legal only outside glBegin/glEnd; there it is
    /// itself GL_INVALID_OPERATION (returned, as Mesa does).
    pub fn take_error(&mut self) -> Option<GlError> {
        if self.immediate.is_some() {
            return Some(GlError::InvalidOperation);
        }
        self.error.take()
    }

    /// `Err(InvalidOperation)` between glBegin and glEnd when no list is being compiled: for the
    /// commands that read the program's memory by the unpack state, which must read nothing there
    /// (while compiling in GL_COMPILE_AND_EXECUTE the list keeps what they read, as in Mesa).
    pub fn refuse_in_primitive(&self) -> GlResult {
        if self.in_begin_end() && !self.is_compiling() {
            return Err(GlError::InvalidOperation);
        }
        Ok(())
    }

    /// `Err(InvalidOperation)` between glBegin and glEnd, where most commands are not allowed.
    #[inline]
    pub fn outside_begin_end(&self) -> GlResult {
        if self.immediate.is_some() {
            Err(GlError::InvalidOperation)
        } else {
            Ok(())
        }
    }

    pub fn in_begin_end(&self) -> bool {
        self.immediate.is_some()
    }

    /// Runs or compiles a command, as glNewList's mode says (section 5.4).
    pub fn submit<F>(&mut self, f: F)
    where
        F: Fn(&mut Context) -> GlResult + Send + Sync + 'static,
    {
        if self.executes_now() {
            let r = f(self);
            self.record(r);
        }
        if self.list.is_some() {
            self.compile_only(Box::new(f));
        }
    }

    /// Runs or compiles one of the commands lists store inline (vertex data), as glNewList's
    /// mode says (section 5.4).
    #[inline]
    pub fn submit_command(&mut self, c: Command) {
        if self.executes_now() {
            let r = c.run(self);
            self.record(r);
        }
        if let Some(b) = self.list.as_mut() {
            let r = b.list.push_command(c);
            self.record(r);
        }
    }

    /// Whether commands are being compiled into a list right now.
    pub fn is_compiling(&self) -> bool {
        self.list.is_some()
    }

    /// Stores a command in the list being compiled (for commands whose compiled form differs
    /// from their immediate form, such as array draws, which compile the data they read). No
    /// room for it is GL_OUT_OF_MEMORY, and the command is not stored.
    pub fn compile_only(&mut self, cmd: ListCommand) {
        if let Some(b) = self.list.as_mut() {
            let r = b.list.push_closure(cmd);
            self.record(r);
        }
    }

    /// Whether commands also run now (not compiling, or compile-and-execute).
    pub fn executes_now(&self) -> bool {
        self.list.as_ref().map(|b| b.mode == ListMode::CompileAndExecute).unwrap_or(true)
    }

    // ---- display lists (section 5.4) ----

    /// glNewList.
    pub fn new_list(&mut self, name: u32, mode: ListMode) -> GlResult {
        self.outside_begin_end()?;
        if name == 0 {
            return Err(GlError::InvalidValue);
        }
        if self.list.is_some() {
            return Err(GlError::InvalidOperation);
        }
        self.list = Some(ListBuilder { name, mode, list: DisplayList::default() });
        Ok(())
    }

    /// glEndList: the compiled list replaces any list of that name.
    pub fn end_list(&mut self) -> GlResult {
        self.outside_begin_end()?;
        let Some(b) = self.list.take() else { return Err(GlError::InvalidOperation) };
        lock(&self.shared.lists).insert(b.name, Arc::new(b.list));
        Ok(())
    }

    /// Runs list `name`; an undefined name does nothing. Nesting deeper than
    /// GL_MAX_LIST_NESTING stops there (section 5.4).
    pub fn call_list(&mut self, name: u32) -> GlResult {
        if self.call_depth >= crate::limits::MAX_LIST_NESTING {
            return Ok(());
        }
        let list = lock(&self.shared.lists).get(name).cloned();
        let Some(list) = list else { return Ok(()) };
        self.call_depth += 1;
        // A list executed while compiling another one runs its commands through `submit`
        // semantics: glCallList inside glNewList(GL_COMPILE) is itself compiled, so here we
        // only get called when executing.
        list.for_each(|e| {
            let r = match e {
                Entry::Command(c) => c.run(self),
                Entry::Closure(f) => f(self),
            };
            self.record(r);
        });
        self.call_depth -= 1;
        Ok(())
    }

    /// glGenLists.
    pub fn gen_lists(&mut self, range: i32) -> GlResult<u32> {
        self.outside_begin_end()?;
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        // Each name holds an empty list object from now on: a range no program can fill is an
        // absurd size, not an allocation of billions of objects.
        if range > MAX_GEN_LISTS {
            return Err(GlError::OutOfMemory);
        }
        let mut lists = lock(&self.shared.lists);
        let start = lists.gen_range(range as u32);
        for n in start..start.saturating_add(range as u32) {
            if start != 0 {
                lists.insert(n, Arc::new(DisplayList::default()));
            }
        }
        Ok(start)
    }

    /// glDeleteLists.
    pub fn delete_lists(&mut self, list: u32, range: i32) -> GlResult {
        self.outside_begin_end()?;
        if range < 0 {
            return Err(GlError::InvalidValue);
        }
        let mut lists = lock(&self.shared.lists);
        // Only the names in use: the range may span most of the name space, up to its last name.
        let used: Vec<u32> = match list.checked_add(range as u32) {
            Some(end) => lists.names.range(list..end).map(|(&n, _)| n).collect(),
            None => lists.names.range(list..).map(|(&n, _)| n).collect(),
        };
        for n in used {
            lists.remove(n);
        }
        Ok(())
    }

    /// glIsList.
    pub fn is_list(&self, name: u32) -> bool {
        lock(&self.shared.lists).is_object(name)
    }

    /// The name of the list being compiled and the mode (GL_LIST_INDEX, GL_LIST_MODE).
    pub fn list_in_progress(&self) -> Option<(u32, ListMode)> {
        self.list.as_ref().map(|b| (b.name, b.mode))
    }

    pub(crate) fn shared(&self) -> &Shared {
        &self.shared
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::arrays::ArrayKind;

    fn context() -> Context {
        let config = ContextConfig {
            color: ColorFormat::Rgba8,
            depth_bits: 24,
            stencil_bits: 8,
            accum_bits: 0,
            double_buffered: false,
        };
        Context::new(config, None)
    }

    #[test]
    fn gen_lists_refuses_absurd_ranges_and_delete_lists_spans_the_name_space() {
        let mut c = context();
        assert_eq!(c.gen_lists(i32::MAX), Err(GlError::OutOfMemory));
        assert_eq!(c.gen_lists(-1), Err(GlError::InvalidValue));
        let first = c.gen_lists(3).unwrap();
        assert_eq!(first, 1);
        assert!(c.is_list(1) && c.is_list(3));
        // the whole name space from 2 on, in one call, without visiting every name
        c.delete_lists(2, i32::MAX).unwrap();
        assert!(c.is_list(1) && !c.is_list(2) && !c.is_list(3));
        c.delete_lists(u32::MAX - 2, 100).unwrap();
        assert!(c.is_list(1));
        // The last name of the name space is deleted too (found by fuzz/ target dlist).
        c.new_list(u32::MAX, ListMode::Compile).unwrap();
        c.end_list().unwrap();
        assert!(c.is_list(u32::MAX));
        c.delete_lists(u32::MAX, 1).unwrap();
        assert!(!c.is_list(u32::MAX));
    }

    #[test]
    fn client_state_is_not_allowed_between_begin_and_end() {
        let mut c = context();
        c.begin(PrimitiveMode::Points).unwrap();
        assert_eq!(c.set_client_state(ArrayKind::Vertex, true), Err(GlError::InvalidOperation));
        c.end().unwrap();
        assert!(!c.state.arrays.get_mut(ArrayKind::Vertex).enabled);
        c.set_client_state(ArrayKind::Vertex, true).unwrap();
        assert!(c.state.arrays.get_mut(ArrayKind::Vertex).enabled);
    }
}
