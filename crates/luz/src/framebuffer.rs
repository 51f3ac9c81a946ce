//! Who owns the default framebuffer, and which of its colour buffers a command uses (OpenGL 1.5
//! section 4.2.1 for DRAW_BUFFER, 4.3.2 for READ_BUFFER; GLX 1.4 section 2.2: the buffers belong
//! to the drawable, so every context current on one window draws into the same buffers).
//!
//! In: a [`SharedFramebuffer`] the window system binds to a context (one per GLX drawable, or a
//! context's own for OSMesa), and the DRAW_BUFFER / READ_BUFFER state. Out: the framebuffer
//! locked for one command, with the right colour buffer selected.
//! Invariants:
//! - A command locks the framebuffer once, for its whole run, so commands of contexts in
//!   different threads on one drawable are serialised and each sees the other's finished work.
//! - [`for_each_draw_buffer`] runs a drawing operation once per colour buffer DRAW_BUFFER names.
//!   For FRONT_AND_BACK it runs twice from the same depth, stencil and accumulation contents:
//!   those buffers do not depend on the colour buffer drawn into, so both runs leave them alike,
//!   and each colour buffer blends against its own contents, as the spec's per-buffer colour
//!   operations require (section 4.2.1: the fragment's colour goes to each buffer).
//! - NONE runs the operation once on whatever is selected; its colour mask is all false
//!   (`crate::pixels::drawn_color_mask`), so only depth and stencil change.

use luz_core::gl;
use luz_fragment::{ColorBufferId, Framebuffer};
use std::ops::{Deref, DerefMut};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

/// A default framebuffer that one or more contexts draw into.
#[derive(Clone, Debug)]
pub struct SharedFramebuffer(Arc<Locked>);

#[derive(Debug)]
struct Locked {
    fb: Mutex<Framebuffer>,
    /// The thread holding the lock (see [`thread_tag`]), 0 when none.
    holder: AtomicUsize,
}

/// A number for this thread, never 0, distinct between live threads.
fn thread_tag() -> usize {
    thread_local!(static TAG: u8 = const { 0 });
    TAG.with(|t| t as *const u8 as usize)
}

/// The framebuffer, locked: dereferences to it; unlocks when dropped.
pub struct FramebufferGuard<'a> {
    guard: MutexGuard<'a, Framebuffer>,
    holder: &'a AtomicUsize,
}

impl Deref for FramebufferGuard<'_> {
    type Target = Framebuffer;
    fn deref(&self) -> &Framebuffer {
        &self.guard
    }
}

impl DerefMut for FramebufferGuard<'_> {
    fn deref_mut(&mut self) -> &mut Framebuffer {
        &mut self.guard
    }
}

impl Drop for FramebufferGuard<'_> {
    fn drop(&mut self) {
        self.holder.store(0, Ordering::Release);
    }
}

impl SharedFramebuffer {
    pub fn new(fb: Framebuffer) -> SharedFramebuffer {
        SharedFramebuffer(Arc::new(Locked { fb: Mutex::new(fb), holder: AtomicUsize::new(0) }))
    }

    /// Locks it. A command that panicked while it held the lock (on its thread or a band
    /// worker's) leaves pixels half drawn, which are still a framebuffer: the lock is taken
    /// anyway and the poison cleared, so one contained panic does not fail every later command.
    /// Locking it again from the thread that holds it is a bug of the engine, which would
    /// otherwise hang the program: it panics instead (the C boundary turns that into an error).
    pub fn lock(&self) -> FramebufferGuard<'_> {
        let me = thread_tag();
        assert_ne!(self.0.holder.load(Ordering::Acquire), me, "the framebuffer is locked twice by one thread");
        let guard = self.0.fb.lock().unwrap_or_else(|e| {
            self.0.fb.clear_poison();
            e.into_inner()
        });
        self.0.holder.store(me, Ordering::Release);
        FramebufferGuard { guard, holder: &self.0.holder }
    }

    /// Whether `self` and `other` are the same buffers.
    pub fn same(&self, other: &SharedFramebuffer) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// The colour buffers a DRAW_BUFFER value draws into, on a framebuffer that is or is not
/// double-buffered (glDrawBuffer refuses names the framebuffer lacks; NONE draws into none).
pub(crate) fn draw_buffers(draw_buffer: u32, double_buffered: bool) -> &'static [ColorBufferId] {
    match draw_buffer {
        gl::FRONT | gl::FRONT_LEFT => &[ColorBufferId::Front],
        gl::BACK | gl::BACK_LEFT if double_buffered => &[ColorBufferId::Back],
        // LEFT names every left buffer (table 4.4): front and back when there are both.
        gl::FRONT_AND_BACK | gl::LEFT if double_buffered => &[ColorBufferId::Front, ColorBufferId::Back],
        gl::FRONT_AND_BACK | gl::LEFT => &[ColorBufferId::Front],
        _ => &[],
    }
}

/// The colour buffer a READ_BUFFER value reads.
pub(crate) fn read_buffer_id(read_buffer: u32) -> ColorBufferId {
    match read_buffer {
        gl::BACK | gl::BACK_LEFT => ColorBufferId::Back,
        _ => ColorBufferId::Front,
    }
}

/// Selects the read buffer of `read_buffer` in `fb`.
pub(crate) fn select_read(fb: &mut Framebuffer, read_buffer: u32) {
    fb.select_color(read_buffer_id(read_buffer));
}

/// Runs `op` on `fb` for each colour buffer `draw_buffer` names (see the module header).
pub(crate) fn for_each_draw_buffer(fb: &mut Framebuffer, draw_buffer: u32, mut op: impl FnMut(&mut Framebuffer)) {
    match draw_buffers(draw_buffer, fb.double_buffered()) {
        [] => op(fb),
        [one] => {
            fb.select_color(*one);
            op(fb);
        }
        [first, rest @ ..] => {
            let depth = fb.depth.clone();
            let stencil = fb.stencil.clone();
            let accum = fb.accum.clone();
            fb.select_color(*first);
            op(fb);
            for id in rest {
                fb.depth.clone_from(&depth);
                fb.stencil.clone_from(&stencil);
                fb.accum.clone_from(&accum);
                fb.select_color(*id);
                op(fb);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use luz_fragment::ColorFormat;

    #[test]
    fn locking_twice_on_one_thread_panics_instead_of_hanging() {
        let shared = SharedFramebuffer::new(Framebuffer::new(1, 1, ColorFormat::Rgba8, 0, 0, 0).unwrap());
        let first = shared.lock();
        let again = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| drop(shared.lock())));
        assert!(again.is_err());
        drop(first);
        // Released, it locks again, and another thread can have it.
        drop(shared.lock());
        let other = shared.clone();
        std::thread::spawn(move || drop(other.lock())).join().unwrap();
    }

    #[test]
    fn a_panic_while_locked_leaves_the_lock_usable() {
        let shared = SharedFramebuffer::new(Framebuffer::new(1, 1, ColorFormat::Rgba8, 0, 0, 0).unwrap());
        let other = shared.clone();
        let panicked = std::thread::spawn(move || {
            let mut fb = other.lock();
            fb.color.data[0] = 7;
            panic!("a command panics while drawing");
        })
        .join();
        assert!(panicked.is_err());
        assert!(shared.0.fb.is_poisoned());
        // The next command gets the pixels as they were left, and the poison is gone.
        assert_eq!(shared.lock().color.data[0], 7);
        assert!(!shared.0.fb.is_poisoned());
        let again = shared.clone();
        std::thread::spawn(move || drop(again.lock())).join().unwrap();
    }

    #[test]
    fn draw_buffer_names_map_to_buffers() {
        assert_eq!(draw_buffers(gl::BACK, true), &[ColorBufferId::Back]);
        assert_eq!(draw_buffers(gl::FRONT_LEFT, true), &[ColorBufferId::Front]);
        assert_eq!(draw_buffers(gl::FRONT_AND_BACK, true), &[ColorBufferId::Front, ColorBufferId::Back]);
        assert_eq!(draw_buffers(gl::FRONT_AND_BACK, false), &[ColorBufferId::Front]);
        assert_eq!(draw_buffers(gl::LEFT, true), &[ColorBufferId::Front, ColorBufferId::Back]);
        assert_eq!(draw_buffers(gl::LEFT, false), &[ColorBufferId::Front]);
        assert!(draw_buffers(gl::NONE, true).is_empty());
        assert_eq!(read_buffer_id(gl::BACK_LEFT), ColorBufferId::Back);
        assert_eq!(read_buffer_id(gl::LEFT), ColorBufferId::Front);
    }

    #[test]
    fn front_and_back_runs_twice_from_the_same_depth() {
        let mut fb = Framebuffer::with_buffers(1, 1, ColorFormat::Rgba8, 16, 8, 0, true).unwrap();
        fb.depth.as_mut().unwrap().data[0] = 100;
        // An operation that adds to the colour it finds and increments depth and stencil.
        for_each_draw_buffer(&mut fb, gl::FRONT_AND_BACK, |fb| {
            fb.color.data[0] += 10;
            fb.depth.as_mut().unwrap().data[0] += 1;
            fb.stencil.as_mut().unwrap().data[0] += 1;
        });
        assert_eq!(fb.color_buffer(ColorBufferId::Front).data[0], 10);
        assert_eq!(fb.color_buffer(ColorBufferId::Back).data[0], 10);
        assert_eq!(fb.depth.as_ref().unwrap().data[0], 101);
        assert_eq!(fb.stencil.as_ref().unwrap().data[0], 1);
    }
}
