//! luz: a from-scratch implementation of the OpenGL 1.x fixed-function pipeline in safe Rust.
//!
//! The engine behind `libOSMesa.so.8`, `libGL.so.1` and the `luz` command. A [`Context`] holds
//! the whole GL state vector ([`state`]), the framebuffer it draws into and the share group of
//! display lists, textures and buffers ([`shared`]). Its methods are GL's commands with typed
//! arguments: the C boundary (`luz-gl`) decodes and validates enums and pointers, the methods
//! check ranges and legality and return [`luz_core::GlError`] without changing anything.
//!
//! A draw flows: immediate mode or arrays collect vertices ([`immediate`], [`arrays`]) → the
//! vertex stage transforms, lights and generates coordinates in batches ([`pipeline`]) →
//! primitives are assembled, culled, clipped and rasterized (`luz-raster`) → fragments are
//! shaded (textures, colour sum, fog) and go through the per-fragment operations
//! (`luz-fragment`).
//!
//! No global state, no FFI, no `unsafe`.

#![forbid(unsafe_code)]

pub mod alloc;
pub mod arrays;
pub mod attrib;
pub mod buffer;
pub mod commands;
pub mod context;
pub mod debug;
pub mod draw;
pub mod enable;
pub mod eval;
pub mod fault;
pub mod framebuffer;
pub mod get;
pub mod immediate;
pub mod label;
pub mod limits;
pub mod list;
pub mod pipeline;
pub mod pixel_rect;
pub mod pixel_transfer;
pub mod pixels;
pub mod query;
mod raster_pos;
pub mod select;
pub mod shared;
pub mod state;
pub mod textures;

pub use context::{Context, ContextConfig, ShareGroup};
pub use framebuffer::{FramebufferGuard, SharedFramebuffer};
pub use luz_core::{gl, GlError, GlResult, Mat4, Vec3, Vec4};
pub use luz_fragment::ColorFormat;
