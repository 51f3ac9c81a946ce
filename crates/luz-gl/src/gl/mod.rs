//! The GL entry points, by area of the OpenGL 1.5 specification.

pub mod absent;
pub mod arrays;
pub mod debug;
pub mod eval;
pub mod ext_aliases;
pub mod get;
pub mod immediate;
pub mod misc;
pub mod pixels;
pub mod query;
pub mod raster_pos;
pub mod select;
pub mod state;
pub mod texture;
pub mod transform;
pub mod unimplemented;
