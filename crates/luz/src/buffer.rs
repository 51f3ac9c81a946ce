//! Buffer objects (OpenGL 1.5 section 2.9): storage that vertex arrays and element indices can
//! come from.
//!
//! In: glBufferData / glBufferSubData bytes, map and unmap requests. Out: the bytes the array
//! fetch reads. Invariants: while mapped, `data` is never reallocated (the client holds a pointer
//! into it); sizes were checked by the caller against [`MAX_BUFFER_SIZE`].

use luz_core::{gl, GlError, GlResult};

/// The largest buffer luz allocates; a larger request is GL_OUT_OF_MEMORY.
pub const MAX_BUFFER_SIZE: usize = 1 << 31;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferUsage {
    StreamDraw,
    StreamRead,
    StreamCopy,
    StaticDraw,
    StaticRead,
    StaticCopy,
    DynamicDraw,
    DynamicRead,
    DynamicCopy,
}

impl BufferUsage {
    pub fn from_gl(e: u32) -> Option<Self> {
        use BufferUsage::*;
        Some(match e {
            gl::STREAM_DRAW => StreamDraw,
            gl::STREAM_READ => StreamRead,
            gl::STREAM_COPY => StreamCopy,
            gl::STATIC_DRAW => StaticDraw,
            gl::STATIC_READ => StaticRead,
            gl::STATIC_COPY => StaticCopy,
            gl::DYNAMIC_DRAW => DynamicDraw,
            gl::DYNAMIC_READ => DynamicRead,
            gl::DYNAMIC_COPY => DynamicCopy,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        use BufferUsage::*;
        match self {
            StreamDraw => gl::STREAM_DRAW,
            StreamRead => gl::STREAM_READ,
            StreamCopy => gl::STREAM_COPY,
            StaticDraw => gl::STATIC_DRAW,
            StaticRead => gl::STATIC_READ,
            StaticCopy => gl::STATIC_COPY,
            DynamicDraw => gl::DYNAMIC_DRAW,
            DynamicRead => gl::DYNAMIC_READ,
            DynamicCopy => gl::DYNAMIC_COPY,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferAccess {
    ReadOnly,
    WriteOnly,
    ReadWrite,
}

impl BufferAccess {
    pub fn from_gl(e: u32) -> Option<Self> {
        Some(match e {
            gl::READ_ONLY => BufferAccess::ReadOnly,
            gl::WRITE_ONLY => BufferAccess::WriteOnly,
            gl::READ_WRITE => BufferAccess::ReadWrite,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            BufferAccess::ReadOnly => gl::READ_ONLY,
            BufferAccess::WriteOnly => gl::WRITE_ONLY,
            BufferAccess::ReadWrite => gl::READ_WRITE,
        }
    }
}

/// The binding points a buffer object can be bound to in GL 1.5 (section 2.9).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferTarget {
    /// GL_ARRAY_BUFFER: where glXxxPointer takes its offsets from.
    Array,
    /// GL_ELEMENT_ARRAY_BUFFER: where glDrawElements takes its indices from.
    ElementArray,
}

impl BufferTarget {
    pub fn from_gl(e: u32) -> Option<Self> {
        match e {
            gl::ARRAY_BUFFER => Some(BufferTarget::Array),
            gl::ELEMENT_ARRAY_BUFFER => Some(BufferTarget::ElementArray),
            _ => None,
        }
    }
    pub fn to_gl(self) -> u32 {
        match self {
            BufferTarget::Array => gl::ARRAY_BUFFER,
            BufferTarget::ElementArray => gl::ELEMENT_ARRAY_BUFFER,
        }
    }
}

/// One buffer object (state table 6.9 defaults).
#[derive(Clone, Debug)]
pub struct Buffer {
    pub data: Vec<u8>,
    pub usage: BufferUsage,
    pub access: BufferAccess,
    pub mapped: bool,
}

impl Default for Buffer {
    fn default() -> Self {
        Buffer { data: Vec::new(), usage: BufferUsage::StaticDraw, access: BufferAccess::ReadWrite, mapped: false }
    }
}

impl Buffer {
    /// glBufferData: new storage of `size` bytes, from `src` when given (else zeros).
    pub fn set_data(&mut self, size: usize, src: Option<&[u8]>, usage: BufferUsage) -> GlResult {
        if size > MAX_BUFFER_SIZE {
            return Err(GlError::OutOfMemory);
        }
        // Without data the store is zeroed pages the program has not touched yet, so a large
        // buffer it never writes costs no memory (the specification leaves the contents
        // undefined; luz gives zeros).
        let data = match src {
            Some(s) => crate::alloc::copied(&s[..size])?,
            None => luz_core::zeroed::try_zeroed_bytes(size).ok_or(GlError::OutOfMemory)?,
        };
        self.data = data;
        self.usage = usage;
        self.mapped = false;
        self.access = BufferAccess::ReadWrite;
        Ok(())
    }
    /// glBufferSubData: the range must lie inside the buffer and the buffer must not be mapped.
    pub fn set_sub_data(&mut self, offset: usize, src: &[u8]) -> GlResult {
        if self.mapped {
            return Err(GlError::InvalidOperation);
        }
        let end = offset.checked_add(src.len()).ok_or(GlError::InvalidValue)?;
        if end > self.data.len() {
            return Err(GlError::InvalidValue);
        }
        self.data[offset..end].copy_from_slice(src);
        Ok(())
    }
    /// glGetBufferSubData's range check, returning the bytes.
    pub fn sub_data(&self, offset: usize, size: usize) -> GlResult<&[u8]> {
        if self.mapped {
            return Err(GlError::InvalidOperation);
        }
        let end = offset.checked_add(size).ok_or(GlError::InvalidValue)?;
        self.data.get(offset..end).ok_or(GlError::InvalidValue)
    }
    /// glMapBuffer: a pointer to the data store, valid until it is unmapped or replaced (the
    /// store is never reallocated while mapped). Mapping twice is GL_INVALID_OPERATION.
    pub fn map(&mut self, access: BufferAccess) -> GlResult<*mut u8> {
        if self.mapped {
            return Err(GlError::InvalidOperation);
        }
        self.mapped = true;
        self.access = access;
        Ok(self.data.as_mut_ptr())
    }
    /// glUnmapBuffer: GL_INVALID_OPERATION when not mapped. The contents never become
    /// corrupt in luz, so it always reports success.
    pub fn unmap(&mut self) -> GlResult<bool> {
        if !self.mapped {
            return Err(GlError::InvalidOperation);
        }
        self.mapped = false;
        Ok(true)
    }
    /// GL_BUFFER_MAP_POINTER: the mapped address, or null when not mapped.
    pub fn map_pointer(&mut self) -> *mut u8 {
        if self.mapped {
            self.data.as_mut_ptr()
        } else {
            std::ptr::null_mut()
        }
    }
    /// The `len` bytes at `offset` that a draw reads: GL_INVALID_OPERATION when the buffer is
    /// mapped or the range runs past the end (section 2.9.1; luz never reads out of bounds).
    pub fn draw_range(&self, offset: usize, len: usize) -> GlResult<&[u8]> {
        if self.mapped {
            return Err(GlError::InvalidOperation);
        }
        let end = offset.checked_add(len).ok_or(GlError::InvalidOperation)?;
        self.data.get(offset..end).ok_or(GlError::InvalidOperation)
    }
}
