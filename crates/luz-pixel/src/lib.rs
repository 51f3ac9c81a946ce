//! luz-pixel: pixel transfer between client memory and GL values (OpenGL 1.5 sections 3.6.1,
//! 3.6.4, 3.8.1 and 4.3.2).
//!
//! In: glPixelStore state ([`PixelStore`]), an external format and type ([`PixelFormat`],
//! [`PixelType`], legal together by [`check_format_type`]), an image size and client bytes.
//! Out: per-pixel RGBA floats, depth floats or integer indices ([`unpack_rgba`],
//! [`unpack_depth`], [`unpack_index`], [`unpack_stencil`]), or client bytes written from them
//! ([`pack_rgba`], [`pack_rgba_with`], [`pack_depth`], [`pack_index`], [`pack_stencil`]).
//! [`pack_depth_fixed`] and [`unpack_depth_fixed`] convert depth exactly against an m-bit
//! fixed-point depth buffer, which an f32 cannot carry for m > 24 (nor round exactly for 24).
//! [`image_extent`] and [`ImageLayout`] say which bytes an image occupies, so the C boundary can
//! check buffer bounds before it builds a slice.
//!
//! Invariants: no function panics on any input a GL caller can produce; every size is
//! overflow-checked; no allocation is larger than the client data can justify; on error nothing
//! is changed.
//!
//! Pixel transfer (section 3.6.5, without the imaging subset) is a separate step in
//! [`transfer_rgba`], [`transfer_depth`], [`transfer_index`], [`index_to_rgba`] and
//! [`transfer_stencil`], with the glPixelTransfer and glPixelMap state in [`PixelTransfer`] and
//! [`PixelMaps`]: the unpack results are its input (glDrawPixels, glTexImage) and the pack
//! inputs its output (glReadPixels). glGetTexImage applies none of it.
//!
//! 1-D and 2-D commands pass [`PixelStore::for_2d`], since SKIP_IMAGES and IMAGE_HEIGHT belong to
//! 3-D images only.
//!
//! Design: one general path per direction reads or writes an element at a time through the
//! format's list of slots and the type's bit fields; RGBA and RGB with UNSIGNED_BYTE have row
//! fast paths, and a test sweeps inputs to show they agree with the general path.

mod convert;
mod fixed_depth;
mod format;
mod layout;
mod pack;
mod store;
mod transfer;
mod unpack;

#[cfg(test)]
mod tests;

pub use fixed_depth::{pack_depth_fixed, unpack_depth_fixed};
pub use format::{bytes_per_group, check_format_type, PixelFormat, PixelType};
pub use layout::{image_extent, ImageLayout, MAX_UNPACK_PIXELS};
pub use pack::{pack_depth, pack_index, pack_rgba, pack_rgba_with, pack_stencil, PackLuminance};
pub use store::{Direction, PixelStore, PixelStoreParam, PixelStoreState};
pub use transfer::{
    index_to_rgba, transfer_depth, transfer_index, transfer_rgba, transfer_stencil, PixelMap,
    PixelMaps, PixelTransfer, PixelTransferParam, MAX_PIXEL_MAP_TABLE,
};
pub use unpack::{unpack_depth, unpack_depth_unclamped, unpack_index, unpack_rgba, unpack_stencil};
