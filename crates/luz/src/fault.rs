//! Faults that tests inject, to check that luz survives them: with the `fault-injection`
//! feature (luz-gl's tests turn it on) or in luz's own tests, a thread may arm a panic in one
//! band of its next parallel rasterization pass. Without them this module is `false`
//! everywhere and no state exists (luz has no global state in the libraries it ships).
//!
//! In: `arm_band_panic` on the thread that will draw. Out: `take_band_panic`, read by the
//! rasterizer on that thread when it splits a pass into bands: true once after arming, and the
//! band worker that gets the first band then panics (on a rayon worker, not the caller).

#[cfg(any(test, feature = "fault-injection"))]
mod armed {
    use std::cell::Cell;

    thread_local!(static BAND_PANIC: Cell<bool> = const { Cell::new(false) });

    /// Makes the next parallel rasterization pass of this thread panic in a band worker.
    pub fn arm_band_panic() {
        BAND_PANIC.with(|b| b.set(true));
    }

    /// Whether a band panic is armed and not yet taken.
    pub fn band_panic_armed() -> bool {
        BAND_PANIC.with(Cell::get)
    }

    /// Takes the armed band panic, if any (the pass that takes it panics).
    pub(crate) fn take_band_panic() -> bool {
        BAND_PANIC.with(|b| b.replace(false))
    }
}

#[cfg(any(test, feature = "fault-injection"))]
pub use armed::{arm_band_panic, band_panic_armed};
#[cfg(any(test, feature = "fault-injection"))]
pub(crate) use armed::take_band_panic;

/// Never armed without the feature.
#[cfg(not(any(test, feature = "fault-injection")))]
#[inline(always)]
pub(crate) fn take_band_panic() -> bool {
    false
}
