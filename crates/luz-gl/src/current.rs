//! Who may touch a context: the contexts the program holds handles to, the one owner of each,
//! and the current context of each thread (osmesa.h; GLX 1.4 section 3.3.7: a context is current
//! to one thread at most, and a context destroyed while current lives until it is released).
//!
//! In: contexts the create functions make, and the handles the program passes back. Out: an
//! [`Owner`], the right to touch one context, and each thread's current owner, lent to one call
//! at a time ([`with_current`]).
//! Invariants:
//! - A [`GlContext`] lives in a [`ContextCell`] behind an `Arc` and is reached only through an
//!   `Owner`. An `Owner` is made only by a compare-exchange of the cell's owner word from 0, so
//!   at most one exists per cell; it is not `Send`, and dropping it puts 0 back. The context is
//!   borrowed from `&mut Owner`, so the borrow checker sees to one reference at a time.
//! - A brief hold (a call by handle on a context no thread has current: OSMesaGetDepthBuffer,
//!   glXCopyContext) marks the owner word; taking a context waits for another thread's brief
//!   hold to end instead of failing. Only a context current in another thread is refused.
//! - A handle is its cell's address, and the table holds every live cell: a handle not in it is
//!   refused, never dereferenced. A destroyed cell is refused to everyone but the thread that has
//!   it current; it leaves the table when that owner lets go, and is freed when the last `Arc`
//!   goes (an owner or a brief hold in another thread keeps it alive until then).
//! - A thread's current owner sits in a thread-local slot, lent to one call at a time: a call
//!   made while another runs on the thread (an X error handler calling GL) finds it lent out and
//!   does nothing, instead of aliasing the context.

use crate::{ContextInfo, GlContext};
use std::cell::{Cell, RefCell, UnsafeCell};
use std::collections::BTreeMap;
use std::marker::PhantomData;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

/// The owner-word bit of a brief hold (the rest of the word is the holding thread's tag).
const BRIEF: u64 = 1;

/// A context and who owns it.
pub struct ContextCell {
    /// 0: nobody; else the owning thread's tag, with [`BRIEF`] for a brief hold.
    owner: AtomicU64,
    /// Set by destroy: the handle is dead to every thread but the one that has it current.
    destroyed: AtomicBool,
    /// What was fixed at creation; readable without owning the context.
    pub info: ContextInfo,
    context: UnsafeCell<GlContext>,
}

// SAFETY: `context` is reached only through an `Owner`, of which at most one exists at a time
// (the compare-exchange in `take_as`) and which stays in the thread that made it; `info` and the
// atomics are safe to share. The raw pointers inside (the program's buffer, its display) are
// the program's, used from the owning thread as the API contract says.
unsafe impl Sync for ContextCell {}
// SAFETY: as above; a cell moves between threads only inside an `Arc` whose context no other
// thread is using.
unsafe impl Send for ContextCell {}

/// The right to touch one context: see the module header.
pub struct Owner {
    cell: Arc<ContextCell>,
    /// Not `Send`: the owner word names the thread that made it.
    _this_thread: PhantomData<*const ()>,
}

impl Owner {
    pub fn context(&mut self) -> &mut GlContext {
        // SAFETY: this `Owner` won the compare-exchange of the owner word, which no one else can
        // win until it is dropped, and `&mut self` makes the reference unique.
        unsafe { &mut *self.cell.context.get() }
    }

    pub fn cell(&self) -> &Arc<ContextCell> {
        &self.cell
    }

    /// The program's handle for the context.
    pub fn handle(&self) -> usize {
        handle_of(&self.cell)
    }

    /// Turns a brief hold into ownership as a current context (other threads are refused).
    fn settle(&self) {
        self.cell.owner.store(thread_tag(), Ordering::Release);
    }
}

impl Drop for Owner {
    fn drop(&mut self) {
        // Under the table's lock, so that `destroy` sees either the owner or the release.
        let mut t = table();
        self.cell.owner.store(0, Ordering::Release);
        let removed = if self.cell.destroyed.load(Ordering::Acquire) { t.remove(&handle_of(&self.cell)) } else { None };
        drop(t);
        drop(removed);
    }
}

impl ContextCell {
    /// Takes the context for this thread, to make it current; None if a thread has it current
    /// (this one included: the caller uses its current owner then).
    pub fn take(self: &Arc<Self>) -> Option<Owner> {
        self.take_as(thread_tag())
    }

    /// Takes the context for the length of one call.
    pub fn take_briefly(self: &Arc<Self>) -> Option<Owner> {
        self.take_as(thread_tag() | BRIEF)
    }

    fn take_as(self: &Arc<Self>, word: u64) -> Option<Owner> {
        loop {
            match self.owner.compare_exchange(0, word, Ordering::Acquire, Ordering::Relaxed) {
                Ok(_) => return Some(Owner { cell: self.clone(), _this_thread: PhantomData }),
                // Another thread's brief hold ends within its call: wait for it (never for
                // this thread's own, which would wait forever).
                Err(held) if held & BRIEF != 0 && held & !BRIEF != word & !BRIEF => std::thread::yield_now(),
                Err(_) => return None,
            }
        }
    }

    /// Whether some thread has the context current (or held briefly).
    pub fn is_owned(&self) -> bool {
        self.owner.load(Ordering::Acquire) != 0
    }
}

fn handle_of(cell: &Arc<ContextCell>) -> usize {
    Arc::as_ptr(cell) as usize
}

/// A number for this thread, never 0, with the [`BRIEF`] bit clear.
fn thread_tag() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    thread_local!(static TAG: u64 = NEXT.fetch_add(1, Ordering::Relaxed) << 1);
    // A thread whose thread-locals are gone (exiting) gets a fresh tag: it owns nothing.
    TAG.try_with(|t| *t).unwrap_or_else(|_| NEXT.fetch_add(1, Ordering::Relaxed) << 1)
}

static TABLE: Mutex<BTreeMap<usize, Arc<ContextCell>>> = Mutex::new(BTreeMap::new());

fn table() -> MutexGuard<'static, BTreeMap<usize, Arc<ContextCell>>> {
    TABLE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Puts a new context in the table; its handle.
pub fn register(context: GlContext, info: ContextInfo) -> usize {
    let cell = Arc::new(ContextCell {
        owner: AtomicU64::new(0),
        destroyed: AtomicBool::new(false),
        info,
        context: UnsafeCell::new(context),
    });
    let handle = handle_of(&cell);
    table().insert(handle, cell);
    handle
}

/// The live context of `handle`: one in the table and not destroyed, or this thread's current
/// context (destroyed or not).
pub fn lookup(handle: usize) -> Option<Arc<ContextCell>> {
    if handle == 0 {
        return None;
    }
    if handle == current_handle() {
        if let Some(cell) = with_current(|o| o.cell().clone()) {
            return Some(cell);
        }
    }
    let cell = table().get(&handle).cloned()?;
    (!cell.destroyed.load(Ordering::Acquire)).then_some(cell)
}

/// What [`destroy`] did.
#[derive(Debug, PartialEq, Eq)]
pub enum Destroyed {
    /// Not a live handle.
    Unknown,
    /// Gone now, or as soon as its owner lets go.
    Done,
}

/// Destroys the context of `handle`: out of the table at once if nobody owns it, else when
/// its owner lets go. Destroying it again meanwhile is `Done` and changes nothing.
pub fn destroy(handle: usize) -> Destroyed {
    let removed = {
        let mut t = table();
        let Some(cell) = t.get(&handle) else { return Destroyed::Unknown };
        cell.destroyed.store(true, Ordering::Release);
        // An owner seeing `destroyed` takes it out when it lets go; without one it goes now.
        if cell.is_owned() {
            None
        } else {
            t.remove(&handle)
        }
    };
    // Freed (if this was the last reference) with the table unlocked.
    drop(removed);
    Destroyed::Done
}

thread_local! {
    static CURRENT: RefCell<Option<Owner>> = const { RefCell::new(None) };
    /// The handle of the current context, readable while the owner is lent out.
    static CURRENT_HANDLE: Cell<usize> = const { Cell::new(0) };
}

/// The handle of this thread's current context, 0 for none.
pub fn current_handle() -> usize {
    CURRENT_HANDLE.try_with(Cell::get).unwrap_or(0)
}

/// Runs `f` on this thread's current owner; None with no current context, or while it is lent
/// out to another call on this thread.
pub fn with_current<R>(f: impl FnOnce(&mut Owner) -> R) -> Option<R> {
    CURRENT
        .try_with(|slot| {
            let mut slot = slot.try_borrow_mut().ok()?;
            Some(f(slot.as_mut()?))
        })
        .ok()
        .flatten()
}

/// This thread's current context was lent out when make-current was called (a call from inside
/// another call): nothing changed.
#[derive(Debug)]
pub struct Busy;

/// Makes `next` this thread's current context (None: no context) and hands back the one it
/// replaces, for the caller to release (flush, present) and drop outside the slot.
pub fn swap_current(next: Option<Owner>) -> Result<Option<Owner>, Busy> {
    let handle = next.as_ref().map(Owner::handle).unwrap_or(0);
    if let Some(n) = &next {
        n.settle();
    }
    let old = CURRENT
        .try_with(|slot| {
            let mut slot = slot.try_borrow_mut().ok()?;
            Some(std::mem::replace(&mut *slot, next))
        })
        .ok()
        .flatten()
        .ok_or(Busy)?;
    CURRENT_HANDLE.with(|h| h.set(handle));
    Ok(old)
}

/// Runs `f` on the context of `handle` for one call: this thread's current context, or one no
/// thread has current (held briefly). None for a dead handle or one current in another thread.
pub fn with_handle<R>(handle: usize, f: impl FnOnce(&mut GlContext) -> R) -> Option<R> {
    if handle != 0 && handle == current_handle() {
        return with_current(|o| f(o.context()));
    }
    let mut owner = lookup(handle)?.take_briefly()?;
    Some(f(owner.context()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn context() -> GlContext {
        let config = luz::ContextConfig::RGBA8_DEPTH24_STENCIL8;
        GlContext {
            engine: luz::Context::new(config, None),
            surface: crate::Surface::None,
            osmesa_format: 0,
            select: Default::default(),
        }
    }

    fn info() -> ContextInfo {
        ContextInfo { share_group: Default::default(), glx: None }
    }

    #[test]
    fn one_owner_at_a_time_and_released_on_drop() {
        let h = register(context(), info());
        let cell = lookup(h).unwrap();
        let first = cell.take().unwrap();
        assert!(cell.take().is_none(), "this thread already has it");
        let other = cell.clone();
        assert!(std::thread::spawn(move || other.take().is_none()).join().unwrap());
        drop(first);
        let other = cell.clone();
        assert!(std::thread::spawn(move || other.take().is_some()).join().unwrap());
        assert_eq!(destroy(h), Destroyed::Done);
        assert!(lookup(h).is_none());
        assert_eq!(destroy(h), Destroyed::Unknown);
    }

    #[test]
    fn racing_threads_take_a_context_once() {
        let h = register(context(), info());
        let cell = lookup(h).unwrap();
        for _ in 0..50 {
            let barrier = Arc::new(std::sync::Barrier::new(8));
            let wins = Arc::new(std::sync::atomic::AtomicUsize::new(0));
            let threads: Vec<_> = (0..8)
                .map(|_| {
                    let (cell, barrier, wins) = (cell.clone(), barrier.clone(), wins.clone());
                    std::thread::spawn(move || {
                        barrier.wait();
                        let won = cell.take();
                        if won.is_some() {
                            wins.fetch_add(1, Ordering::Relaxed);
                        }
                        // Everyone has tried before the winner lets go.
                        barrier.wait();
                        drop(won);
                    })
                })
                .collect();
            threads.into_iter().for_each(|t| t.join().unwrap());
            assert_eq!(wins.load(Ordering::Relaxed), 1);
        }
        destroy(h);
    }

    #[test]
    fn a_destroyed_current_context_lives_until_released() {
        let h = register(context(), info());
        let owner = lookup(h).unwrap().take().unwrap();
        let weak = Arc::downgrade(owner.cell());
        assert!(swap_current(Some(owner)).unwrap().is_none());
        assert_eq!(destroy(h), Destroyed::Done);
        // Still this thread's, and dead to another thread.
        assert!(lookup(h).is_some());
        assert!(std::thread::spawn(move || lookup(h).is_none()).join().unwrap());
        assert_eq!(with_current(|o| o.context().engine.config().depth_bits), Some(24));
        let old = swap_current(None).unwrap();
        assert!(weak.upgrade().is_some());
        drop(old);
        assert!(weak.upgrade().is_none(), "freed when released");
        assert!(lookup(h).is_none());
    }

    #[test]
    fn a_nested_call_finds_the_current_context_lent_out() {
        let h = register(context(), info());
        let owner = lookup(h).unwrap().take().unwrap();
        drop(swap_current(Some(owner)).unwrap());
        let inner = with_current(|_| (with_current(|_| ()), swap_current(None).is_err()));
        assert_eq!(inner, Some((None, true)));
        assert_eq!(current_handle(), h);
        drop(swap_current(None).unwrap());
        destroy(h);
    }
}
