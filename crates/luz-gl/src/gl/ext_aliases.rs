//! The extension names of GL 1.3 core commands whose extensions luz advertises only for what
//! core already gives: GL_ARB_multisample (glSampleCoverageARB: state only, luz has no
//! multisample buffer, SAMPLE_BUFFERS is 0, which the extension allows) and
//! GL_ARB_texture_compression (luz has no compressed internal format, NUM_COMPRESSED_TEXTURE_FORMATS
//! is 0, which the extension allows; the generic compressed formats are stored uncompressed).
//! Each alias calls the core entry point unchanged.

use super::absent::*;
use std::ffi::c_void;

alias!(glSampleCoverageARB = glSampleCoverage(value: f32, invert: u8));
alias!(glCompressedTexImage1DARB = glCompressedTexImage1D(target: u32, level: i32, internalformat: u32, width: i32, border: i32, image_size: i32, data: *const c_void));
alias!(glCompressedTexImage2DARB = glCompressedTexImage2D(target: u32, level: i32, internalformat: u32, width: i32, height: i32, border: i32, image_size: i32, data: *const c_void));
alias!(glCompressedTexImage3DARB = glCompressedTexImage3D(target: u32, level: i32, internalformat: u32, width: i32, height: i32, depth: i32, border: i32, image_size: i32, data: *const c_void));
alias!(glCompressedTexSubImage1DARB = glCompressedTexSubImage1D(target: u32, level: i32, xoffset: i32, width: i32, format: u32, image_size: i32, data: *const c_void));
alias!(glCompressedTexSubImage2DARB = glCompressedTexSubImage2D(target: u32, level: i32, xoffset: i32, yoffset: i32, width: i32, height: i32, format: u32, image_size: i32, data: *const c_void));
alias!(glCompressedTexSubImage3DARB = glCompressedTexSubImage3D(target: u32, level: i32, xoffset: i32, yoffset: i32, zoffset: i32, width: i32, height: i32, depth: i32, format: u32, image_size: i32, data: *const c_void));
alias!(glGetCompressedTexImageARB = glGetCompressedTexImage(target: u32, level: i32, img: *mut c_void));
