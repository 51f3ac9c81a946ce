//! Vertex arrays and buffer objects (OpenGL 1.5 sections 2.8 and 2.9, display lists 5.4):
//! glXxxPointer, glInterleavedArrays, glArrayElement, glDrawArrays, glDrawElements,
//! glDrawRangeElements, glMultiDraw*, and glGenBuffers … glUnmapBuffer.
//!
//! In: typed, decoded arguments; at draw time a [`ClientMemory`] through which the C boundary
//! lends the bytes of the application's arrays. The engine asks it for exactly the elements a
//! draw reads (first..first+count, or the indices' range, or each index alone when they are
//! sparse) and never forms an address itself. Buffer-object sources are read here, from the
//! buffer's data, with range checks: reading past the end or from a mapped buffer is
//! GL_INVALID_OPERATION, so no draw ever reads out of bounds.
//! Out: [`VertexInput`] columns for the draw path (pipeline/mod.rs); element draws run each
//! distinct vertex through the vertex stage once and assemble with the index list.
//!
//! Conversions (table 2.9): colours and normals of integer types are normalized, unsigned c
//! to c/(2^b − 1) and signed c to (2c + 1)/(2^b − 1); vertices, texture and fog coordinates
//! and indices are converted as plain numbers. Missing components take (0, 0, 0, 1), colours
//! of size 3 alpha 1. A disabled array contributes the current value (section 2.8).
//!
//! Current values: after glDrawArrays/glDrawElements they are indeterminate for enabled arrays
//! (section 2.8); luz leaves them as they were, as Mesa does. glArrayElement is defined as the
//! calls to glColor, glNormal, … that it stands for, so it sets them.
//!
//! Display lists: array draws compile the data they dereference (section 5.4): the enabled
//! arrays are read at compile time; disabled arrays give the current values at execution time,
//! and executing the list leaves the current values alone (checked against Mesa llvmpipe).
//! glArrayElement compiles the attribute commands it stands for.

use crate::alloc;
use crate::buffer::{Buffer, BufferAccess, BufferTarget, BufferUsage, MAX_BUFFER_SIZE};
use crate::context::Context;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::list::Command;
use crate::pipeline::{process_vertices, ProcessedVertices};
use crate::shared::lock;
use crate::state::arrays::{ArrayKind, ArrayType, ClientArray};
use crate::state::current::{Column, CurrentAttribs, VertexInput};
use crate::state::raster::PrimitiveMode;
use luz_core::{gl, GlError, GlResult, Vec3, Vec4};
use std::sync::{Arc, RwLock, RwLockReadGuard, RwLockWriteGuard};

/// The most vertices one array draw fetches; more is GL_OUT_OF_MEMORY (each vertex costs up
/// to about 150 bytes of columns, those of the enabled arrays, and for the primitive types not
/// drawn in batches as much again after the vertex stage).
pub const MAX_DRAW_VERTICES: usize = 1 << 24;

/// The application's memory, lent by the C boundary for the duration of one command.
pub trait ClientMemory {
    /// The `len` bytes at address `addr`, or `None` when they cannot be read (a null pointer).
    /// The engine asks only for bytes of elements the command reads.
    fn read(&self, addr: usize, len: usize) -> Option<&[u8]>;
}

/// Client memory that is one byte slice placed at address `base` (tests, internal callers).
pub struct SliceMemory<'a> {
    pub base: usize,
    pub bytes: &'a [u8],
}

impl ClientMemory for SliceMemory<'_> {
    fn read(&self, addr: usize, len: usize) -> Option<&[u8]> {
        let start = addr.checked_sub(self.base)?;
        self.bytes.get(start..start.checked_add(len)?)
    }
}

/// No client memory at all: every non-empty read fails.
pub struct NoClientMemory;

impl ClientMemory for NoClientMemory {
    fn read(&self, _addr: usize, len: usize) -> Option<&[u8]> {
        (len == 0).then_some(&[][..])
    }
}

/// glDrawElements' index types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IndexType {
    UnsignedByte,
    UnsignedShort,
    UnsignedInt,
}

impl IndexType {
    pub fn from_gl(e: u32) -> Option<Self> {
        match e {
            gl::UNSIGNED_BYTE => Some(IndexType::UnsignedByte),
            gl::UNSIGNED_SHORT => Some(IndexType::UnsignedShort),
            gl::UNSIGNED_INT => Some(IndexType::UnsignedInt),
            _ => None,
        }
    }
    pub fn size(self) -> usize {
        match self {
            IndexType::UnsignedByte => 1,
            IndexType::UnsignedShort => 2,
            IndexType::UnsignedInt => 4,
        }
    }
}

/// glInterleavedArrays' formats (table 2.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InterleavedFormat {
    V2f,
    V3f,
    C4ubV2f,
    C4ubV3f,
    C3fV3f,
    N3fV3f,
    C4fN3fV3f,
    T2fV3f,
    T4fV4f,
    T2fC4ubV3f,
    T2fC3fV3f,
    T2fN3fV3f,
    T2fC4fN3fV3f,
    T4fC4fN3fV4f,
}

/// One row of table 2.5: which arrays a format enables, their sizes and byte offsets, and the
/// size of one aggregate element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InterleavedLayout {
    /// Texture coordinate size (offset 0).
    pub tex: Option<i32>,
    /// Colour size, type and offset.
    pub color: Option<(i32, ArrayType, usize)>,
    /// Normal offset.
    pub normal: Option<usize>,
    /// Vertex size and offset.
    pub vertex: (i32, usize),
    /// The element size: the stride when glInterleavedArrays' stride is 0.
    pub size: usize,
}

impl InterleavedFormat {
    pub fn from_gl(e: u32) -> Option<Self> {
        use InterleavedFormat::*;
        Some(match e {
            gl::V2F => V2f,
            gl::V3F => V3f,
            gl::C4UB_V2F => C4ubV2f,
            gl::C4UB_V3F => C4ubV3f,
            gl::C3F_V3F => C3fV3f,
            gl::N3F_V3F => N3fV3f,
            gl::C4F_N3F_V3F => C4fN3fV3f,
            gl::T2F_V3F => T2fV3f,
            gl::T4F_V4F => T4fV4f,
            gl::T2F_C4UB_V3F => T2fC4ubV3f,
            gl::T2F_C3F_V3F => T2fC3fV3f,
            gl::T2F_N3F_V3F => T2fN3fV3f,
            gl::T2F_C4F_N3F_V3F => T2fC4fN3fV3f,
            gl::T4F_C4F_N3F_V4F => T4fC4fN3fV4f,
            _ => return None,
        })
    }

    /// Table 2.5, with f = sizeof(float) = 4 and c = 4 unsigned bytes = f.
    pub fn layout(self) -> InterleavedLayout {
        use ArrayType::{Float, UnsignedByte};
        use InterleavedFormat::*;
        const F: usize = 4;
        let (tex, color, normal, vertex, size) = match self {
            V2f => (None, None, None, (2, 0), 2 * F),
            V3f => (None, None, None, (3, 0), 3 * F),
            C4ubV2f => (None, Some((4, UnsignedByte, 0)), None, (2, F), 3 * F),
            C4ubV3f => (None, Some((4, UnsignedByte, 0)), None, (3, F), 4 * F),
            C3fV3f => (None, Some((3, Float, 0)), None, (3, 3 * F), 6 * F),
            N3fV3f => (None, None, Some(0), (3, 3 * F), 6 * F),
            C4fN3fV3f => (None, Some((4, Float, 0)), Some(4 * F), (3, 7 * F), 10 * F),
            T2fV3f => (Some(2), None, None, (3, 2 * F), 5 * F),
            T4fV4f => (Some(4), None, None, (4, 4 * F), 8 * F),
            T2fC4ubV3f => (
                Some(2),
                Some((4, UnsignedByte, 2 * F)),
                None,
                (3, 3 * F),
                6 * F,
            ),
            T2fC3fV3f => (Some(2), Some((3, Float, 2 * F)), None, (3, 5 * F), 8 * F),
            T2fN3fV3f => (Some(2), None, Some(2 * F), (3, 5 * F), 8 * F),
            T2fC4fN3fV3f => (
                Some(2),
                Some((4, Float, 2 * F)),
                Some(6 * F),
                (3, 9 * F),
                12 * F,
            ),
            T4fC4fN3fV4f => (
                Some(4),
                Some((4, Float, 4 * F)),
                Some(8 * F),
                (4, 11 * F),
                15 * F,
            ),
        };
        InterleavedLayout {
            tex,
            color,
            normal,
            vertex,
            size,
        }
    }
}

/// Table 2.4: the sizes and types each array accepts. A bad type is GL_INVALID_ENUM, a bad
/// size GL_INVALID_VALUE (checked in that order, as Mesa does).
fn check_format(kind: ArrayKind, size: i32, ty: ArrayType) -> GlResult {
    use ArrayType::*;
    let (types, sizes): (&[ArrayType], &[i32]) = match kind {
        ArrayKind::Vertex => (&[Short, Int, Float, Double], &[2, 3, 4]),
        ArrayKind::Normal => (&[Byte, Short, Int, Float, Double], &[3]),
        ArrayKind::Color => (
            &[
                Byte,
                UnsignedByte,
                Short,
                UnsignedShort,
                Int,
                UnsignedInt,
                Float,
                Double,
            ],
            &[3, 4],
        ),
        ArrayKind::SecondaryColor => (
            &[
                Byte,
                UnsignedByte,
                Short,
                UnsignedShort,
                Int,
                UnsignedInt,
                Float,
                Double,
            ],
            &[3],
        ),
        ArrayKind::FogCoord => (&[Float, Double], &[1]),
        ArrayKind::Index => (&[UnsignedByte, Short, Int, Float, Double], &[1]),
        ArrayKind::EdgeFlag => (&[UnsignedByte], &[1]),
        ArrayKind::TexCoord(_) => (&[Short, Int, Float, Double], &[1, 2, 3, 4]),
    };
    if !types.contains(&ty) {
        return Err(GlError::InvalidEnum);
    }
    if !sizes.contains(&size) {
        return Err(GlError::InvalidValue);
    }
    Ok(())
}

/// Which columns of a [`FetchedVertices`] came from enabled arrays.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Columns {
    pub normal: bool,
    pub color: bool,
    pub secondary_color: bool,
    pub tex_coords: [bool; MAX_TEXTURE_UNITS],
    pub fog_coord: bool,
    pub edge_flag: bool,
}

/// Vertices read from the arrays for one draw: positions and the columns of the enabled
/// arrays; the other columns are empty until [`FetchedVertices::complete`] fills them with the
/// current values of the moment the draw runs.
#[derive(Clone, Debug, Default)]
pub struct FetchedVertices {
    pub input: VertexInput,
    pub from_arrays: Columns,
}

impl FetchedVertices {
    /// Fills the columns no array gave with the current values (one value each: a constant
    /// column costs nothing per vertex).
    pub fn complete(&mut self, cur: &CurrentAttribs) {
        let c = self.from_arrays;
        let inp = &mut self.input;
        if !c.normal {
            inp.normal = Column::constant(cur.normal);
        }
        if !c.color {
            inp.color = Column::constant(cur.color);
        }
        if !c.secondary_color {
            inp.secondary_color = Column::constant(cur.secondary_color);
        }
        for u in 0..MAX_TEXTURE_UNITS {
            if !c.tex_coords[u] {
                inp.tex_coords[u] = Column::constant(cur.tex_coords[u]);
            }
        }
        if !c.fog_coord {
            inp.fog_coord = Column::constant(cur.fog_coord);
        }
        if !c.edge_flag {
            inp.edge_flag = Column::constant(cur.edge_flag);
        }
    }
}

/// A component type of an array, read in native byte order.
trait Scalar: Copy {
    const WIDTH: usize;
    fn get(b: &[u8]) -> Self;
    /// As a plain number.
    fn num(self) -> f32;
    /// Normalized by table 2.9 (floats unchanged).
    fn norm(self) -> f32;
}

macro_rules! scalar {
    ($t:ty, $w:literal, |$v:ident| $norm:expr) => {
        impl Scalar for $t {
            const WIDTH: usize = $w;
            #[inline]
            fn get(b: &[u8]) -> Self {
                let mut a = [0u8; $w];
                a.copy_from_slice(&b[..$w]);
                <$t>::from_ne_bytes(a)
            }
            #[inline]
            fn num(self) -> f32 {
                self as f32
            }
            #[inline]
            fn norm(self) -> f32 {
                let $v = self;
                $norm
            }
        }
    };
}
scalar!(i8, 1, |c| (2.0 * c as f32 + 1.0) / 255.0);
scalar!(u8, 1, |c| c as f32 / 255.0);
scalar!(i16, 2, |c| (2.0 * c as f32 + 1.0) / 65535.0);
scalar!(u16, 2, |c| c as f32 / 65535.0);
scalar!(i32, 4, |c| ((2.0 * c as f64 + 1.0) / 4294967295.0) as f32);
scalar!(u32, 4, |c| (c as f64 / 4294967295.0) as f32);
scalar!(f32, 4, |c| c);
scalar!(f64, 8, |c| c as f32);

/// How one array's elements are laid out and converted.
#[derive(Clone, Copy)]
struct Format {
    /// Bytes from one element to the next.
    stride: usize,
    /// Components per element.
    size: usize,
    /// Table 2.9 normalization of integer types (colours, normals).
    normalized: bool,
    /// The values of the components an element does not have.
    default: [f32; 4],
}

/// Decodes `n` elements from `bytes` (which holds exactly (n − 1)·stride + element size
/// bytes) onto `out`.
fn decode_typed<T: Scalar>(bytes: &[u8], n: usize, f: Format, out: &mut Vec<[f32; 4]>) {
    for k in 0..n {
        let e = &bytes[k * f.stride..];
        let mut v = f.default;
        for (c, slot) in v.iter_mut().enumerate().take(f.size) {
            let x = T::get(&e[c * T::WIDTH..]);
            *slot = if f.normalized { x.norm() } else { x.num() };
        }
        out.push(v);
    }
}

fn decode(ty: ArrayType, bytes: &[u8], n: usize, f: Format, out: &mut Vec<[f32; 4]>) {
    match ty {
        ArrayType::Byte => decode_typed::<i8>(bytes, n, f, out),
        ArrayType::UnsignedByte => decode_typed::<u8>(bytes, n, f, out),
        ArrayType::Short => decode_typed::<i16>(bytes, n, f, out),
        ArrayType::UnsignedShort => decode_typed::<u16>(bytes, n, f, out),
        ArrayType::Int => decode_typed::<i32>(bytes, n, f, out),
        ArrayType::UnsignedInt => decode_typed::<u32>(bytes, n, f, out),
        ArrayType::Float => decode_typed::<f32>(bytes, n, f, out),
        ArrayType::Double => decode_typed::<f64>(bytes, n, f, out),
    }
}

fn read_lock(b: &RwLock<Buffer>) -> RwLockReadGuard<'_, Buffer> {
    b.read().unwrap_or_else(|e| e.into_inner())
}

fn write_lock(b: &RwLock<Buffer>) -> RwLockWriteGuard<'_, Buffer> {
    b.write().unwrap_or_else(|e| e.into_inner())
}

/// The bytes of elements lo..lo+n of an array whose data starts at `base` (an address, or an
/// offset into `buffer`): (n − 1)·stride + element bytes, no more.
fn element_bytes<'a>(
    base: usize,
    stride: usize,
    elem: usize,
    lo: usize,
    n: usize,
    buffer: Option<&'a Buffer>,
    mem: &'a dyn ClientMemory,
) -> GlResult<&'a [u8]> {
    let overflow = if buffer.is_some() {
        GlError::InvalidOperation
    } else {
        GlError::InvalidValue
    };
    let start = lo
        .checked_mul(stride)
        .and_then(|o| o.checked_add(base))
        .ok_or(overflow)?;
    let len = (n - 1)
        .checked_mul(stride)
        .and_then(|l| l.checked_add(elem))
        .ok_or(overflow)?;
    match buffer {
        Some(b) => b.draw_range(start, len),
        None => mem.read(start, len).ok_or(GlError::InvalidValue),
    }
}

/// Reads the elements of `runs` (first element, count) of one array, converted to floats.
fn read_array(
    arr: &ClientArray,
    mem: &dyn ClientMemory,
    runs: &[(usize, usize)],
    normalized: bool,
    default: [f32; 4],
) -> GlResult<Vec<[f32; 4]>> {
    let total: usize = runs.iter().map(|r| r.1).sum();
    let mut out = Vec::new();
    out.try_reserve_exact(total)
        .map_err(|_| GlError::OutOfMemory)?;
    let stride = arr.effective_stride();
    let elem = arr.element_size();
    let guard = arr.buffer.as_deref().map(read_lock);
    for &(lo, n) in runs {
        if n == 0 {
            continue;
        }
        let bytes = element_bytes(arr.pointer, stride, elem, lo, n, guard.as_deref(), mem)?;
        let format = Format {
            stride,
            size: arr.size.max(1) as usize,
            normalized,
            default,
        };
        decode(arr.ty, bytes, n, format, &mut out);
    }
    Ok(out)
}

/// The index list of an element draw in the order given, rebased onto the rows of the fetched
/// vertices, and the runs of array elements to fetch. Dense indices fetch their whole range
/// once; sparse ones fetch each distinct element alone (the application's arrays need hold
/// only the elements the indices name).
fn plan_indices(idx: &[u32]) -> GlResult<(Vec<(usize, usize)>, Vec<u32>)> {
    let (Some(&min), Some(&max)) = (idx.iter().min(), idx.iter().max()) else {
        return Ok((Vec::new(), Vec::new()));
    };
    let span = (max - min) as usize + 1;
    let mut rows = Vec::new();
    alloc::reserve(&mut rows, idx.len())?;
    if span <= 2 * idx.len() + 64 {
        rows.extend(idx.iter().map(|&i| i - min));
        return Ok((vec![(min as usize, span)], rows));
    }
    let mut unique = alloc::copied(idx)?;
    unique.sort_unstable();
    unique.dedup();
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for &u in &unique {
        match runs.last_mut() {
            Some((lo, n)) if *lo + *n == u as usize => *n += 1,
            _ => alloc::push(&mut runs, (u as usize, 1))?,
        }
    }
    // `unique` is sorted, so the row of an index is its position there.
    rows.extend(idx.iter().map(|i| unique.binary_search(i).unwrap_or(0) as u32));
    Ok((runs, rows))
}

fn v4(a: [f32; 4]) -> Vec4 {
    Vec4::new(a[0], a[1], a[2], a[3])
}

fn v3(a: [f32; 4]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

const ZERO_W1: [f32; 4] = [0.0, 0.0, 0.0, 1.0];

impl Context {
    // ---- array pointers (section 2.8) ----

    /// glVertexPointer, glNormalPointer, glColorPointer, glSecondaryColorPointer,
    /// glFogCoordPointer, glIndexPointer, glEdgeFlagPointer (size 1, GL_UNSIGNED_BYTE) and
    /// glTexCoordPointer (`kind` names the client active unit). With a buffer bound to
    /// GL_ARRAY_BUFFER, `pointer` is an offset into it and the array records that buffer
    /// (section 2.9.1).
    pub fn array_pointer(
        &mut self,
        kind: ArrayKind,
        size: i32,
        ty: ArrayType,
        stride: i32,
        pointer: usize,
    ) -> GlResult {
        self.outside_begin_end()?;
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        check_format(kind, size, ty)?;
        let (name, buffer) = (
            self.state.arrays.array_buffer_name,
            self.state.arrays.array_buffer.clone(),
        );
        let a = self.state.arrays.get_mut(kind);
        a.size = size;
        a.ty = ty;
        a.stride = stride;
        a.pointer = pointer;
        a.buffer_name = name;
        a.buffer = buffer;
        Ok(())
    }

    /// glInterleavedArrays (section 2.8, table 2.5). Texture coordinates go to the client
    /// active unit. Like Mesa, it disables the edge flag and index arrays and leaves the
    /// secondary colour and fog coordinate arrays as they are.
    pub fn interleaved_arrays(
        &mut self,
        format: InterleavedFormat,
        stride: i32,
        pointer: usize,
    ) -> GlResult {
        self.outside_begin_end()?;
        if stride < 0 {
            return Err(GlError::InvalidValue);
        }
        let l = format.layout();
        let s = if stride == 0 { l.size as i32 } else { stride };
        let unit = self.state.textures.client_active;
        let arrays = &mut self.state.arrays;
        arrays.get_mut(ArrayKind::EdgeFlag).enabled = false;
        arrays.get_mut(ArrayKind::Index).enabled = false;
        arrays.get_mut(ArrayKind::TexCoord(unit)).enabled = l.tex.is_some();
        arrays.get_mut(ArrayKind::Color).enabled = l.color.is_some();
        arrays.get_mut(ArrayKind::Normal).enabled = l.normal.is_some();
        arrays.get_mut(ArrayKind::Vertex).enabled = true;
        let at = |off: usize| pointer.wrapping_add(off);
        if let Some(size) = l.tex {
            self.array_pointer(
                ArrayKind::TexCoord(unit),
                size,
                ArrayType::Float,
                s,
                pointer,
            )?;
        }
        if let Some((size, ty, off)) = l.color {
            self.array_pointer(ArrayKind::Color, size, ty, s, at(off))?;
        }
        if let Some(off) = l.normal {
            self.array_pointer(ArrayKind::Normal, 3, ArrayType::Float, s, at(off))?;
        }
        self.array_pointer(
            ArrayKind::Vertex,
            l.vertex.0,
            ArrayType::Float,
            s,
            at(l.vertex.1),
        )
    }

    // ---- fetching ----

    /// Reads the elements of `runs` from every enabled array except the index array (luz
    /// renders in RGBA mode); positions stay empty when the vertex array is disabled.
    fn fetch(&self, mem: &dyn ClientMemory, runs: &[(usize, usize)]) -> GlResult<FetchedVertices> {
        let total: usize = runs.iter().map(|r| r.1).sum();
        if total > MAX_DRAW_VERTICES {
            return Err(GlError::OutOfMemory);
        }
        let arrays = &self.state.arrays;
        let mut f = FetchedVertices::default();
        let read = |k: ArrayKind,
                    normalized: bool,
                    default: [f32; 4]|
         -> GlResult<Option<Vec<[f32; 4]>>> {
            let a = arrays.get(k);
            if a.enabled {
                read_array(a, mem, runs, normalized, default).map(Some)
            } else {
                Ok(None)
            }
        };
        if let Some(p) = read(ArrayKind::Vertex, false, ZERO_W1)? {
            f.input.position = p.into_iter().map(v4).collect();
        }
        if let Some(n) = read(ArrayKind::Normal, true, ZERO_W1)? {
            f.input.normal = Column::per_vertex(n.into_iter().map(v3).collect());
            f.from_arrays.normal = true;
        }
        if let Some(c) = read(ArrayKind::Color, true, ZERO_W1)? {
            f.input.color = Column::per_vertex(c.into_iter().map(v4).collect());
            f.from_arrays.color = true;
        }
        let sec_default = [0.0, 0.0, 0.0, self.state.current.secondary_color.w];
        if let Some(c) = read(ArrayKind::SecondaryColor, true, sec_default)? {
            f.input.secondary_color = Column::per_vertex(c.into_iter().map(v4).collect());
            f.from_arrays.secondary_color = true;
        }
        for u in 0..MAX_TEXTURE_UNITS {
            if let Some(t) = read(ArrayKind::TexCoord(u), false, ZERO_W1)? {
                f.input.tex_coords[u] = Column::per_vertex(t.into_iter().map(v4).collect());
                f.from_arrays.tex_coords[u] = true;
            }
        }
        if let Some(fc) = read(ArrayKind::FogCoord, false, ZERO_W1)? {
            f.input.fog_coord = Column::per_vertex(fc.into_iter().map(|v| v[0]).collect());
            f.from_arrays.fog_coord = true;
        }
        if let Some(e) = read(ArrayKind::EdgeFlag, false, ZERO_W1)? {
            f.input.edge_flag = Column::per_vertex(e.into_iter().map(|v| v[0] != 0.0).collect());
            f.from_arrays.edge_flag = true;
        }
        Ok(f)
    }

    /// The indices of an element draw: from the element array buffer when one is bound (then
    /// `indices` is an offset into it), else from client memory.
    fn read_indices(
        &self,
        count: usize,
        ty: IndexType,
        indices: usize,
        mem: &dyn ClientMemory,
    ) -> GlResult<Vec<u32>> {
        let len = count.checked_mul(ty.size()).ok_or(GlError::OutOfMemory)?;
        if count > MAX_DRAW_VERTICES {
            return Err(GlError::OutOfMemory);
        }
        let guard = self.state.arrays.element_buffer.as_deref().map(read_lock);
        let bytes = match guard.as_deref() {
            Some(b) => b.draw_range(indices, len)?,
            None => mem.read(indices, len).ok_or(GlError::InvalidValue)?,
        };
        let mut out = Vec::new();
        alloc::reserve(&mut out, count)?;
        match ty {
            IndexType::UnsignedByte => out.extend(bytes.iter().map(|&b| b as u32)),
            IndexType::UnsignedShort => {
                out.extend(bytes.chunks_exact(2).map(|b| u16::from_ne_bytes([b[0], b[1]]) as u32))
            }
            IndexType::UnsignedInt => {
                out.extend(bytes.chunks_exact(4).map(|b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]])))
            }
        }
        Ok(out)
    }

    // ---- drawing (section 2.8) ----

    /// glDrawArrays. A negative `first` is no error in GL 1.5 nor in Mesa (which then reads
    /// before the array); luz draws nothing.
    pub fn draw_arrays(
        &mut self,
        mode: PrimitiveMode,
        first: i32,
        count: i32,
        mem: &dyn ClientMemory,
    ) -> GlResult {
        self.outside_begin_end()?;
        if count < 0 {
            return Err(GlError::InvalidValue);
        }
        self.draw_arrays_checked(mode, first, count as usize, mem)
    }

    fn draw_arrays_checked(
        &mut self,
        mode: PrimitiveMode,
        first: i32,
        count: usize,
        mem: &dyn ClientMemory,
    ) -> GlResult {
        if first < 0 || count == 0 || !self.state.arrays.get(ArrayKind::Vertex).enabled {
            self.compile_empty_draw();
            return Ok(());
        }
        let f = self.fetch(mem, &[(first as usize, count)])?;
        self.draw_or_compile(mode, f, None)
    }

    /// glDrawElements.
    pub fn draw_elements(
        &mut self,
        mode: PrimitiveMode,
        count: i32,
        ty: IndexType,
        indices: usize,
        mem: &dyn ClientMemory,
    ) -> GlResult {
        self.outside_begin_end()?;
        if count < 0 {
            return Err(GlError::InvalidValue);
        }
        self.draw_elements_checked(mode, count as usize, ty, indices, mem)
    }

    /// glDrawRangeElements: `end < start` is GL_INVALID_VALUE; indices outside [start, end]
    /// are drawn all the same (the range is a hint; luz reads the indices in any case).
    #[allow(clippy::too_many_arguments)]
    pub fn draw_range_elements(
        &mut self,
        mode: PrimitiveMode,
        start: u32,
        end: u32,
        count: i32,
        ty: IndexType,
        indices: usize,
        mem: &dyn ClientMemory,
    ) -> GlResult {
        self.outside_begin_end()?;
        if end < start || count < 0 {
            return Err(GlError::InvalidValue);
        }
        self.draw_elements_checked(mode, count as usize, ty, indices, mem)
    }

    fn draw_elements_checked(
        &mut self,
        mode: PrimitiveMode,
        count: usize,
        ty: IndexType,
        indices: usize,
        mem: &dyn ClientMemory,
    ) -> GlResult {
        if count == 0 {
            self.compile_empty_draw();
            return Ok(());
        }
        let idx = self.read_indices(count, ty, indices, mem)?;
        if !self.state.arrays.get(ArrayKind::Vertex).enabled {
            self.compile_empty_draw();
            return Ok(());
        }
        let (runs, rows) = plan_indices(&idx)?;
        let f = self.fetch(mem, &runs)?;
        self.draw_or_compile(mode, f, Some(rows))
    }

    /// glMultiDrawArrays: `draws` holds (first, count) pairs; any negative count is
    /// GL_INVALID_VALUE and draws nothing.
    pub fn multi_draw_arrays(
        &mut self,
        mode: PrimitiveMode,
        draws: &[(i32, i32)],
        mem: &dyn ClientMemory,
    ) -> GlResult {
        self.outside_begin_end()?;
        if draws.iter().any(|&(_, count)| count < 0) {
            return Err(GlError::InvalidValue);
        }
        for &(first, count) in draws {
            self.draw_arrays_checked(mode, first, count as usize, mem)?;
        }
        Ok(())
    }

    /// glMultiDrawElements: `draws` holds (count, indices) pairs.
    pub fn multi_draw_elements(
        &mut self,
        mode: PrimitiveMode,
        draws: &[(i32, usize)],
        ty: IndexType,
        mem: &dyn ClientMemory,
    ) -> GlResult {
        self.outside_begin_end()?;
        if draws.iter().any(|&(count, _)| count < 0) {
            return Err(GlError::InvalidValue);
        }
        for &(count, indices) in draws {
            self.draw_elements_checked(mode, count as usize, ty, indices, mem)?;
        }
        Ok(())
    }

    /// The glBegin/glEnd check of an array draw: inside glBegin/glEnd (which happens while a
    /// list is compiled in GL_COMPILE_AND_EXECUTE mode) the draw is GL_INVALID_OPERATION now and,
    /// when a list is compiled, stays in it as a command that is GL_INVALID_OPERATION again
    /// whenever the list runs there (section 2.6.3; Mesa compiles the call, piglit
    /// gl-1.0-beginend-coverage).
    pub fn outside_begin_end_or_compile(&mut self) -> GlResult {
        let r = self.outside_begin_end();
        if r.is_err() {
            self.compile_empty_draw();
        }
        r
    }

    /// A draw that has nothing to draw still stands in a display list for a command that is
    /// illegal between glBegin and glEnd (section 2.6.3): calling the list there records
    /// GL_INVALID_OPERATION, as in Mesa (piglit gl-1.0-dlist-beginend).
    fn compile_empty_draw(&mut self) {
        if self.is_compiling() {
            self.compile_only(Box::new(|c| c.outside_begin_end()));
        }
    }

    /// Draws fetched vertices now, stores them in the list being compiled, or both.
    fn draw_or_compile(
        &mut self,
        mode: PrimitiveMode,
        mut f: FetchedVertices,
        rows: Option<Vec<u32>>,
    ) -> GlResult {
        if self.is_compiling() {
            if !self.executes_now() {
                self.compile_only(Box::new(move |c| {
                    c.draw_compiled(mode, &f, rows.as_deref())
                }));
                return Ok(());
            }
            let fc = FetchedVertices { input: f.input.try_clone()?, from_arrays: f.from_arrays };
            let rc = rows.as_deref().map(alloc::copied).transpose()?;
            self.compile_only(Box::new(move |c| c.draw_compiled(mode, &fc, rc.as_deref())));
        }
        f.complete(&self.state.current);
        self.draw_fetched(mode, &f.input, rows.as_deref())
    }

    /// Runs complete vertex columns through the draw path; `rows` is the index list of an
    /// element draw (each vertex goes through the vertex stage once).
    fn draw_fetched(
        &mut self,
        mode: PrimitiveMode,
        input: &VertexInput,
        rows: Option<&[u32]>,
    ) -> GlResult {
        let Some(rows) = rows else {
            return self.draw_vertices(mode, input, &mut ProcessedVertices::default());
        };
        if self.fb.is_none() {
            return Ok(());
        }
        let setup = self.draw_setup(true);
        let mut pv = ProcessedVertices::default();
        process_vertices(&setup, input, &mut self.cache, &mut pv)?;
        self.render_processed(&setup, mode, &mut pv, rows);
        Ok(())
    }

    /// A compiled array draw at execution time: the disabled arrays' columns take today's
    /// current values. The current values are left alone, as after an immediate draw (Mesa's
    /// display-list playback of glDrawArrays leaves them too).
    fn draw_compiled(
        &mut self,
        mode: PrimitiveMode,
        f: &FetchedVertices,
        rows: Option<&[u32]>,
    ) -> GlResult {
        self.outside_begin_end()?;
        let mut g = FetchedVertices { input: f.input.try_clone()?, from_arrays: f.from_arrays };
        g.complete(&self.state.current);
        self.draw_fetched(mode, &g.input, rows)
    }

    /// glArrayElement (section 2.8): the glEdgeFlag, glMultiTexCoord, glNormal, glColor,
    /// glSecondaryColor, glFogCoord, glIndex and glVertex calls that element `i` of the
    /// enabled arrays stands for; legal between glBegin and glEnd, and those calls are what a
    /// display list compiles. A negative `i` is no error (GL 1.5, Mesa) and does nothing.
    pub fn array_element(&mut self, i: i32, mem: &dyn ClientMemory) -> GlResult {
        if i < 0 {
            return Ok(());
        }
        let run = [(i as usize, 1)];
        let f = self.fetch(mem, &run)?;
        let index = {
            let a = self.state.arrays.get(ArrayKind::Index);
            if a.enabled {
                Some(read_array(a, mem, &run, false, ZERO_W1)?[0][0])
            } else {
                None
            }
        };
        let c = f.from_arrays;
        let inp = f.input;
        if c.edge_flag {
            let e = inp.edge_flag[0];
            self.submit(move |ctx| ctx.edge_flag(e));
        }
        for u in 0..MAX_TEXTURE_UNITS {
            if c.tex_coords[u] {
                let t = inp.tex_coords[u][0];
                self.submit_command(Command::TexCoord(u, t));
            }
        }
        if c.normal {
            let n = inp.normal[0];
            self.submit_command(Command::Normal(n));
        }
        if c.color {
            let col = inp.color[0];
            self.submit_command(Command::Color(col));
        }
        if c.secondary_color {
            let s = inp.secondary_color[0].xyz();
            self.submit(move |ctx| ctx.secondary_color(s));
        }
        if c.fog_coord {
            let fc = inp.fog_coord[0];
            self.submit(move |ctx| ctx.fog_coord(fc));
        }
        if let Some(x) = index {
            self.submit(move |ctx| ctx.index(x));
        }
        if let Some(&p) = inp.position.first() {
            self.submit_command(Command::Vertex(p));
        }
        Ok(())
    }

    // ---- buffer objects (section 2.9) ----

    /// The buffer bound to `target`, if any (GL_ARRAY_BUFFER_BINDING …).
    pub fn bound_buffer(&self, target: BufferTarget) -> Option<Arc<RwLock<Buffer>>> {
        match target {
            BufferTarget::Array => self.state.arrays.array_buffer.clone(),
            BufferTarget::ElementArray => self.state.arrays.element_buffer.clone(),
        }
    }

    fn bound_or_invalid(&self, target: BufferTarget) -> GlResult<Arc<RwLock<Buffer>>> {
        self.bound_buffer(target).ok_or(GlError::InvalidOperation)
    }

    /// glGenBuffers: `n` unused names, reserved.
    pub fn gen_buffers(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        if n < 0 {
            return Err(GlError::InvalidValue);
        }
        if n as usize > MAX_DRAW_VERTICES {
            return Err(GlError::OutOfMemory);
        }
        lock(&self.shared.buffers)
            .gen(n as usize)
            .ok_or(GlError::OutOfMemory)
    }

    /// glDeleteBuffers: deletes the named objects (unused names and 0 are ignored); a deleted
    /// buffer is unmapped, and every binding of it in this context (the two targets and the
    /// arrays' bindings) becomes 0 (section 2.9).
    pub fn delete_buffers(&mut self, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        for &name in names {
            if name == 0 {
                continue;
            }
            let Some(obj) = lock(&self.shared.buffers).remove(name) else {
                continue;
            };
            write_lock(&obj).mapped = false;
            let same =
                |b: &Option<Arc<RwLock<Buffer>>>| b.as_ref().is_some_and(|b| Arc::ptr_eq(b, &obj));
            let a = &mut self.state.arrays;
            if same(&a.array_buffer) {
                a.array_buffer = None;
                a.array_buffer_name = 0;
            }
            if same(&a.element_buffer) {
                a.element_buffer = None;
                a.element_buffer_name = 0;
            }
            for arr in a.arrays.iter_mut() {
                if same(&arr.buffer) {
                    arr.buffer = None;
                    arr.buffer_name = 0;
                }
            }
        }
        Ok(())
    }

    /// glBindBuffer: name 0 unbinds; a name with no object yet gets a new, empty one.
    pub fn bind_buffer(&mut self, target: BufferTarget, name: u32) -> GlResult {
        self.outside_begin_end()?;
        let obj = if name == 0 {
            None
        } else {
            let mut ns = lock(&self.shared.buffers);
            Some(match ns.get(name) {
                Some(b) => b.clone(),
                None => {
                    let b = Arc::new(RwLock::new(Buffer::default()));
                    ns.insert(name, b.clone());
                    b
                }
            })
        };
        let a = &mut self.state.arrays;
        match target {
            BufferTarget::Array => {
                a.array_buffer_name = name;
                a.array_buffer = obj;
            }
            BufferTarget::ElementArray => {
                a.element_buffer_name = name;
                a.element_buffer = obj;
            }
        }
        Ok(())
    }

    /// glBufferData: new storage of `size` bytes, copied from the client address `data` or
    /// zeros when it is `None`; a mapped buffer is unmapped. No buffer bound is
    /// GL_INVALID_OPERATION, a negative size GL_INVALID_VALUE, more than [`MAX_BUFFER_SIZE`]
    /// GL_OUT_OF_MEMORY.
    pub fn buffer_data(
        &mut self,
        target: BufferTarget,
        size: isize,
        data: Option<usize>,
        usage: BufferUsage,
        mem: &dyn ClientMemory,
    ) -> GlResult {
        self.outside_begin_end()?;
        let obj = self.bound_or_invalid(target)?;
        if size < 0 {
            return Err(GlError::InvalidValue);
        }
        let size = size as usize;
        if size > MAX_BUFFER_SIZE {
            return Err(GlError::OutOfMemory);
        }
        let src = match data {
            Some(addr) => Some(mem.read(addr, size).ok_or(GlError::InvalidValue)?),
            None => None,
        };
        let mut b = write_lock(&obj);
        b.set_data(size, src, usage)
    }

    /// glBufferSubData: replaces `size` bytes at `offset` from the client address `data`.
    /// A range outside the buffer is GL_INVALID_VALUE, a mapped buffer GL_INVALID_OPERATION; a
    /// NULL `data` changes nothing (as in Mesa).
    pub fn buffer_sub_data(
        &mut self,
        target: BufferTarget,
        offset: isize,
        size: isize,
        data: Option<usize>,
        mem: &dyn ClientMemory,
    ) -> GlResult {
        self.outside_begin_end()?;
        let obj = self.bound_or_invalid(target)?;
        let mut b = write_lock(&obj);
        let (offset, size) = check_range(&b, offset, size)?;
        if b.mapped {
            return Err(GlError::InvalidOperation);
        }
        let Some(addr) = data else { return Ok(()) };
        if size == 0 {
            return Ok(());
        }
        let src = mem.read(addr, size).ok_or(GlError::InvalidValue)?;
        b.set_sub_data(offset, src)
    }

    /// glGetBufferSubData: a copy of `size` bytes at `offset`, with glBufferSubData's checks.
    pub fn get_buffer_sub_data(
        &mut self,
        target: BufferTarget,
        offset: isize,
        size: isize,
    ) -> GlResult<Vec<u8>> {
        self.outside_begin_end()?;
        let obj = self.bound_or_invalid(target)?;
        let b = read_lock(&obj);
        let (offset, size) = check_range(&b, offset, size)?;
        Ok(b.sub_data(offset, size)?.to_vec())
    }

    /// glMapBuffer: a pointer to the buffer's data; mapping a mapped buffer is
    /// GL_INVALID_OPERATION.
    pub fn map_buffer(&mut self, target: BufferTarget, access: BufferAccess) -> GlResult<*mut u8> {
        self.outside_begin_end()?;
        let obj = self.bound_or_invalid(target)?;
        let mut b = write_lock(&obj);
        b.map(access)
    }

    /// glUnmapBuffer: true (luz's data never becomes corrupt); GL_INVALID_OPERATION when not
    /// mapped.
    pub fn unmap_buffer(&mut self, target: BufferTarget) -> GlResult<bool> {
        self.outside_begin_end()?;
        let obj = self.bound_or_invalid(target)?;
        let mut b = write_lock(&obj);
        b.unmap()
    }
}

/// glBufferSubData's and glGetBufferSubData's range check: negative values or a range past
/// the end are GL_INVALID_VALUE.
fn check_range(b: &Buffer, offset: isize, size: isize) -> GlResult<(usize, usize)> {
    if offset < 0 || size < 0 {
        return Err(GlError::InvalidValue);
    }
    let (o, s) = (offset as usize, size as usize);
    match o.checked_add(s) {
        Some(end) if end <= b.data.len() => Ok((o, s)),
        _ => Err(GlError::InvalidValue),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::list::ListMode;
    use crate::ContextConfig;
    use luz_fragment::ColorFormat;

    const BASE: usize = 0x10000;

    fn ctx() -> Context {
        let config = ContextConfig {
            color: ColorFormat::Rgba8,
            depth_bits: 0,
            stencil_bits: 0,
            accum_bits: 0,
            double_buffered: false,
        };
        let mut c = Context::new(config, None);
        c.bind_drawable(8, 8).unwrap();
        c
    }

    fn bytes_of<T: Copy>(vals: &[T], to: fn(T) -> Vec<u8>) -> Vec<u8> {
        vals.iter().flat_map(|&v| to(v)).collect()
    }

    fn enable(c: &mut Context, k: ArrayKind) {
        c.set_client_state(k, true).unwrap();
    }

    fn pixel(c: &Context, x: i32, y: i32) -> [f32; 4] {
        luz_fragment::read_rgba(&c.framebuffer().unwrap(), x, y, 1, 1).unwrap()[0]
    }

    #[test]
    fn every_type_converts_by_table_2_9() {
        let mut c = ctx();
        // Colours of each integer type: the extremes and zero, normalized.
        let cases: Vec<(ArrayType, Vec<u8>, [f32; 3])> = vec![
            (ArrayType::UnsignedByte, vec![255, 0, 51], [1.0, 0.0, 0.2]),
            (
                ArrayType::Byte,
                bytes_of(&[127i8, -128, 0], |v| v.to_ne_bytes().to_vec()),
                [1.0, -1.0, 1.0 / 255.0],
            ),
            (
                ArrayType::UnsignedShort,
                bytes_of(&[65535u16, 0, 13107], |v| v.to_ne_bytes().to_vec()),
                [1.0, 0.0, 0.2],
            ),
            (
                ArrayType::Short,
                bytes_of(&[32767i16, -32768, 0], |v| v.to_ne_bytes().to_vec()),
                [1.0, -1.0, 1.0 / 65535.0],
            ),
            (
                ArrayType::UnsignedInt,
                bytes_of(&[u32::MAX, 0, 0], |v| v.to_ne_bytes().to_vec()),
                [1.0, 0.0, 0.0],
            ),
            (
                ArrayType::Int,
                bytes_of(&[i32::MAX, i32::MIN, 0], |v| v.to_ne_bytes().to_vec()),
                [1.0, -1.0, (1.0 / 4294967295.0f64) as f32],
            ),
            (
                ArrayType::Float,
                bytes_of(&[0.25f32, -2.0, 3.0], |v| v.to_ne_bytes().to_vec()),
                [0.25, -2.0, 3.0],
            ),
            (
                ArrayType::Double,
                bytes_of(&[0.5f64, 1.5, -1.0], |v| v.to_ne_bytes().to_vec()),
                [0.5, 1.5, -1.0],
            ),
        ];
        let pos = bytes_of(&[1.0f32, 2.0], |v| v.to_ne_bytes().to_vec());
        enable(&mut c, ArrayKind::Vertex);
        enable(&mut c, ArrayKind::Color);
        for (ty, data, want) in cases {
            let mut mem = pos.clone();
            mem.resize(64, 0);
            mem.extend_from_slice(&data);
            c.array_pointer(ArrayKind::Vertex, 2, ArrayType::Float, 0, BASE)
                .unwrap();
            c.array_pointer(ArrayKind::Color, 3, ty, 0, BASE + 64)
                .unwrap();
            let m = SliceMemory {
                base: BASE,
                bytes: &mem,
            };
            let f = c.fetch(&m, &[(0, 1)]).unwrap();
            assert_eq!(f.input.position, vec![Vec4::new(1.0, 2.0, 0.0, 1.0)]);
            assert_eq!(
                f.input.color.to_vec(f.input.len()),
                vec![Vec4::new(want[0], want[1], want[2], 1.0)],
                "{ty:?}"
            );
        }
        // Vertices are not normalized: shorts stay numbers.
        let s = bytes_of(&[300i16, -7, 2, 9], |v| v.to_ne_bytes().to_vec());
        c.array_pointer(ArrayKind::Vertex, 4, ArrayType::Short, 0, BASE)
            .unwrap();
        c.set_client_state(ArrayKind::Color, false).unwrap();
        let f = c
            .fetch(
                &SliceMemory {
                    base: BASE,
                    bytes: &s,
                },
                &[(0, 1)],
            )
            .unwrap();
        assert_eq!(f.input.position[0], Vec4::new(300.0, -7.0, 2.0, 9.0));
        assert!(!f.from_arrays.color);
    }

    #[test]
    fn strides_sizes_and_defaults() {
        let mut c = ctx();
        // 3 elements 12 bytes apart: int x, y and a ubyte edge flag at offset 8.
        let mut mem = Vec::new();
        for (x, y, e) in [(1i32, 2i32, 1u8), (3, 4, 0), (5, 6, 7)] {
            mem.extend_from_slice(&x.to_ne_bytes());
            mem.extend_from_slice(&y.to_ne_bytes());
            mem.extend_from_slice(&[e, 0, 0, 0]);
        }
        // Texture coordinates of size 1 (double) on unit 1, normals as bytes.
        let tc = bytes_of(&[0.5f64, 0.25, 0.125], |v| v.to_ne_bytes().to_vec());
        let tex_at = mem.len();
        mem.extend_from_slice(&tc);
        let nrm_at = mem.len();
        mem.extend_from_slice(&bytes_of(&[127i8, -128, 0, 0, 0, 127, 0, 127, 0], |v| {
            v.to_ne_bytes().to_vec()
        }));
        enable(&mut c, ArrayKind::Vertex);
        enable(&mut c, ArrayKind::EdgeFlag);
        enable(&mut c, ArrayKind::TexCoord(1));
        enable(&mut c, ArrayKind::Normal);
        c.array_pointer(ArrayKind::Vertex, 2, ArrayType::Int, 12, BASE)
            .unwrap();
        c.array_pointer(
            ArrayKind::EdgeFlag,
            1,
            ArrayType::UnsignedByte,
            12,
            BASE + 8,
        )
        .unwrap();
        c.array_pointer(
            ArrayKind::TexCoord(1),
            1,
            ArrayType::Double,
            0,
            BASE + tex_at,
        )
        .unwrap();
        c.array_pointer(ArrayKind::Normal, 3, ArrayType::Byte, 0, BASE + nrm_at)
            .unwrap();
        let m = SliceMemory {
            base: BASE,
            bytes: &mem,
        };
        let mut f = c.fetch(&m, &[(1, 2)]).unwrap();
        assert_eq!(
            f.input.position,
            vec![Vec4::new(3.0, 4.0, 0.0, 1.0), Vec4::new(5.0, 6.0, 0.0, 1.0)]
        );
        assert_eq!(f.input.edge_flag.to_vec(f.input.len()), vec![false, true]);
        assert_eq!(
            f.input.tex_coords[1].to_vec(f.input.len()),
            vec![
                Vec4::new(0.25, 0.0, 0.0, 1.0),
                Vec4::new(0.125, 0.0, 0.0, 1.0)
            ]
        );
        let third = 1.0 / 255.0;
        assert_eq!(
            f.input.normal.to_vec(f.input.len()),
            vec![Vec3::new(third, third, 1.0), Vec3::new(third, 1.0, third)]
        );
        // Disabled arrays take the current values.
        c.color(Vec4::new(0.1, 0.2, 0.3, 0.4)).unwrap();
        f.complete(&c.state.current);
        assert_eq!(f.input.color.to_vec(f.input.len()), vec![Vec4::new(0.1, 0.2, 0.3, 0.4); 2]);
        assert_eq!(
            f.input.tex_coords[0].to_vec(f.input.len()),
            vec![Vec4::new(0.0, 0.0, 0.0, 1.0); 2]
        );
        // Reads cover (n - 1)·stride + element size bytes exactly: 32 bytes hold three
        // positions but not the third edge flag (byte 32), which is refused, not read.
        let short = SliceMemory {
            base: BASE,
            bytes: &mem[..32],
        };
        c.set_client_state(ArrayKind::TexCoord(1), false).unwrap();
        c.set_client_state(ArrayKind::Normal, false).unwrap();
        assert_eq!(
            c.fetch(&short, &[(0, 3)]).unwrap_err(),
            GlError::InvalidValue
        );
        c.set_client_state(ArrayKind::EdgeFlag, false).unwrap();
        assert_eq!(c.fetch(&short, &[(0, 3)]).unwrap().input.len(), 3);
    }

    #[test]
    fn pointer_validation_follows_table_2_4() {
        let mut c = ctx();
        assert_eq!(
            c.array_pointer(ArrayKind::Vertex, 1, ArrayType::Float, 0, BASE),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.array_pointer(ArrayKind::Vertex, 3, ArrayType::Byte, 0, BASE),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            c.array_pointer(ArrayKind::Vertex, 3, ArrayType::Float, -4, BASE),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.array_pointer(ArrayKind::Normal, 3, ArrayType::UnsignedByte, 0, BASE),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            c.array_pointer(ArrayKind::Color, 2, ArrayType::Float, 0, BASE),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.array_pointer(ArrayKind::SecondaryColor, 4, ArrayType::Float, 0, BASE),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.array_pointer(ArrayKind::FogCoord, 1, ArrayType::Int, 0, BASE),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            c.array_pointer(ArrayKind::Index, 1, ArrayType::Byte, 0, BASE),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            c.array_pointer(ArrayKind::TexCoord(0), 1, ArrayType::Short, 0, BASE),
            Ok(())
        );
        // Errors change nothing.
        assert_eq!(c.state.arrays.get(ArrayKind::Vertex).size, 4);
        assert_eq!(c.state.arrays.get(ArrayKind::Vertex).pointer, 0);
        c.begin(PrimitiveMode::Points).unwrap();
        assert_eq!(
            c.array_pointer(ArrayKind::Vertex, 3, ArrayType::Float, 0, BASE),
            Err(GlError::InvalidOperation)
        );
        c.end().unwrap();
    }

    #[test]
    fn interleaved_formats_match_table_2_5() {
        let mut c = ctx();
        // T2F_C4F_N3F_V3F: 12 floats per element.
        let vals: Vec<f32> = (0..24).map(|i| i as f32).collect();
        let mem = bytes_of(&vals, |v| v.to_ne_bytes().to_vec());
        c.interleaved_arrays(InterleavedFormat::T2fC4fN3fV3f, 0, BASE)
            .unwrap();
        let f = c
            .fetch(
                &SliceMemory {
                    base: BASE,
                    bytes: &mem,
                },
                &[(1, 1)],
            )
            .unwrap();
        assert_eq!(f.input.tex_coords[0].to_vec(f.input.len()), vec![Vec4::new(12.0, 13.0, 0.0, 1.0)]);
        assert_eq!(f.input.color.to_vec(f.input.len()), vec![Vec4::new(14.0, 15.0, 16.0, 17.0)]);
        assert_eq!(f.input.normal.to_vec(f.input.len()), vec![Vec3::new(18.0, 19.0, 20.0)]);
        assert_eq!(f.input.position, vec![Vec4::new(21.0, 22.0, 23.0, 1.0)]);
        // C4UB_V2F with a stride of 16: ubyte colour then two floats at offset 4.
        let mut mem = vec![255u8, 0, 51, 255];
        mem.extend_from_slice(&7.0f32.to_ne_bytes());
        mem.extend_from_slice(&8.0f32.to_ne_bytes());
        mem.resize(16, 0);
        c.interleaved_arrays(InterleavedFormat::C4ubV2f, 16, BASE)
            .unwrap();
        assert!(!c.state.arrays.get(ArrayKind::TexCoord(0)).enabled);
        assert!(!c.state.arrays.get(ArrayKind::Normal).enabled);
        assert_eq!(c.state.arrays.get(ArrayKind::Vertex).stride, 16);
        let f = c
            .fetch(
                &SliceMemory {
                    base: BASE,
                    bytes: &mem,
                },
                &[(0, 1)],
            )
            .unwrap();
        assert_eq!(f.input.color.to_vec(f.input.len()), vec![Vec4::new(1.0, 0.0, 0.2, 1.0)]);
        assert_eq!(f.input.position, vec![Vec4::new(7.0, 8.0, 0.0, 1.0)]);
        // Element sizes of every format (the default stride).
        let sizes: Vec<usize> = [
            InterleavedFormat::V2f,
            InterleavedFormat::V3f,
            InterleavedFormat::C4ubV2f,
            InterleavedFormat::C4ubV3f,
            InterleavedFormat::C3fV3f,
            InterleavedFormat::N3fV3f,
            InterleavedFormat::C4fN3fV3f,
            InterleavedFormat::T2fV3f,
            InterleavedFormat::T4fV4f,
            InterleavedFormat::T2fC4ubV3f,
            InterleavedFormat::T2fC3fV3f,
            InterleavedFormat::T2fN3fV3f,
            InterleavedFormat::T2fC4fN3fV3f,
            InterleavedFormat::T4fC4fN3fV4f,
        ]
        .iter()
        .map(|f| f.layout().size)
        .collect();
        assert_eq!(
            sizes,
            vec![8, 12, 12, 16, 24, 24, 40, 20, 32, 24, 32, 32, 48, 60]
        );
        assert_eq!(
            c.interleaved_arrays(InterleavedFormat::V2f, -1, BASE),
            Err(GlError::InvalidValue)
        );
    }

    #[test]
    fn index_plans_fetch_dense_ranges_once_and_sparse_elements_alone() {
        let (runs, rows) = plan_indices(&[5, 7, 6, 5]).unwrap();
        assert_eq!(runs, vec![(5, 3)]);
        assert_eq!(rows, vec![0, 2, 1, 0]);
        let (runs, rows) = plan_indices(&[1_000_000, 3, 4, 1_000_000, 9]).unwrap();
        assert_eq!(runs, vec![(3, 2), (9, 1), (1_000_000, 1)]);
        assert_eq!(rows, vec![3, 0, 1, 3, 2]);
        // A sparse fetch asks the client memory for the named elements only.
        struct Recording<'a>(SliceMemory<'a>, std::cell::RefCell<Vec<(usize, usize)>>);
        impl ClientMemory for Recording<'_> {
            fn read(&self, addr: usize, len: usize) -> Option<&[u8]> {
                self.1.borrow_mut().push((addr - BASE, len));
                self.0.read(addr, len)
            }
        }
        let mut c = ctx();
        let mut mem = vec![0u8; 8 * 1_000_001];
        for (i, v) in [(3usize, 3.0f32), (4, 4.0), (9, 9.0), (1_000_000, 10.0)] {
            mem[i * 8..i * 8 + 4].copy_from_slice(&v.to_ne_bytes());
        }
        enable(&mut c, ArrayKind::Vertex);
        c.array_pointer(ArrayKind::Vertex, 2, ArrayType::Float, 0, BASE)
            .unwrap();
        let rec = Recording(
            SliceMemory {
                base: BASE,
                bytes: &mem,
            },
            Default::default(),
        );
        let f = c.fetch(&rec, &runs).unwrap();
        let xs: Vec<f32> = f.input.position.iter().map(|p| p.x).collect();
        assert_eq!(xs, vec![3.0, 4.0, 9.0, 10.0]);
        assert_eq!(*rec.1.borrow(), vec![(24, 16), (72, 8), (8_000_000, 8)]);
    }

    #[test]
    fn draws_check_their_arguments() {
        let mut c = ctx();
        let m = NoClientMemory;
        assert_eq!(
            c.draw_arrays(PrimitiveMode::Triangles, 0, -1, &m),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.draw_elements(PrimitiveMode::Triangles, -1, IndexType::UnsignedInt, 0, &m),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.draw_range_elements(
                PrimitiveMode::Triangles,
                5,
                4,
                3,
                IndexType::UnsignedInt,
                0,
                &m
            ),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.multi_draw_arrays(PrimitiveMode::Triangles, &[(0, 3), (0, -1)], &m),
            Err(GlError::InvalidValue)
        );
        assert_eq!(c.draw_arrays(PrimitiveMode::Triangles, -1, 3, &m), Ok(()));
        // Vertex array disabled: nothing drawn, no error (the data is never read).
        assert_eq!(c.draw_arrays(PrimitiveMode::Triangles, 0, 3, &m), Ok(()));
        // Enabled with no memory behind it: GL_INVALID_VALUE, nothing read.
        enable(&mut c, ArrayKind::Vertex);
        assert_eq!(
            c.draw_arrays(PrimitiveMode::Triangles, 0, 3, &m),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.draw_arrays(
                PrimitiveMode::Triangles,
                0,
                MAX_DRAW_VERTICES as i32 + 1,
                &m
            ),
            Err(GlError::OutOfMemory)
        );
        c.begin(PrimitiveMode::Triangles).unwrap();
        assert_eq!(
            c.draw_arrays(PrimitiveMode::Triangles, 0, 3, &m),
            Err(GlError::InvalidOperation)
        );
        c.end().unwrap();
    }

    /// A quad over the whole 8x8 framebuffer from float positions at BASE and ubyte colours
    /// at BASE + 32.
    fn quad_memory(rgb: [u8; 3]) -> Vec<u8> {
        let pos = [-1.0f32, -1.0, 1.0, -1.0, 1.0, 1.0, -1.0, 1.0];
        let mut mem = bytes_of(&pos, |v| v.to_ne_bytes().to_vec());
        for _ in 0..4 {
            mem.extend_from_slice(&[rgb[0], rgb[1], rgb[2], 255]);
        }
        mem
    }

    fn quad_arrays(c: &mut Context) {
        enable(c, ArrayKind::Vertex);
        enable(c, ArrayKind::Color);
        c.array_pointer(ArrayKind::Vertex, 2, ArrayType::Float, 0, BASE)
            .unwrap();
        c.array_pointer(ArrayKind::Color, 4, ArrayType::UnsignedByte, 0, BASE + 32)
            .unwrap();
    }

    #[test]
    fn draw_arrays_and_elements_render_the_array_colours() {
        let mut c = ctx();
        quad_arrays(&mut c);
        let mem = quad_memory([255, 0, 0]);
        c.draw_arrays(
            PrimitiveMode::Quads,
            0,
            4,
            &SliceMemory {
                base: BASE,
                bytes: &mem,
            },
        )
        .unwrap();
        assert_eq!(pixel(&c, 3, 3), [1.0, 0.0, 0.0, 1.0]);
        // Elements: indices after the vertex data, as unsigned shorts.
        let mut mem = quad_memory([0, 255, 0]);
        let at = mem.len();
        mem.extend_from_slice(&bytes_of(&[0u16, 1, 2, 0, 2, 3], |v| {
            v.to_ne_bytes().to_vec()
        }));
        c.draw_elements(
            PrimitiveMode::Triangles,
            6,
            IndexType::UnsignedShort,
            BASE + at,
            &SliceMemory {
                base: BASE,
                bytes: &mem,
            },
        )
        .unwrap();
        assert_eq!(pixel(&c, 3, 3), [0.0, 1.0, 0.0, 1.0]);
        // The current colour is left alone by array draws.
        assert_eq!(c.state.current.color, Vec4::ONE);
    }

    #[test]
    fn a_compiled_draw_with_nothing_to_draw_is_still_refused_inside_begin_end() {
        let mut c = ctx();
        // No vertex array enabled: the draw has nothing to draw, at compile time and later.
        c.new_list(1, ListMode::Compile).unwrap();
        c.draw_arrays(
            PrimitiveMode::Quads,
            0,
            4,
            &SliceMemory {
                base: BASE,
                bytes: &[],
            },
        )
        .unwrap();
        c.end_list().unwrap();
        assert_eq!(c.take_error(), None);
        // Called outside glBegin/glEnd it does nothing and is no error.
        c.call_list(1).unwrap();
        assert_eq!(c.take_error(), None);
        // Called between glBegin and glEnd it is GL_INVALID_OPERATION (section 2.6.3).
        c.begin(PrimitiveMode::Quads).unwrap();
        c.call_list(1).unwrap();
        c.end().unwrap();
        assert_eq!(c.take_error(), Some(GlError::InvalidOperation));
        assert_eq!(c.take_error(), None);
    }

    #[test]
    fn a_compiled_draw_keeps_the_data_of_compile_time() {
        let mut c = ctx();
        quad_arrays(&mut c);
        let red = quad_memory([255, 0, 0]);
        c.new_list(1, ListMode::Compile).unwrap();
        c.draw_arrays(
            PrimitiveMode::Quads,
            0,
            4,
            &SliceMemory {
                base: BASE,
                bytes: &red,
            },
        )
        .unwrap();
        c.end_list().unwrap();
        // Compiling drew nothing.
        assert_eq!(pixel(&c, 3, 3), [0.0, 0.0, 0.0, 0.0]);
        // New data and a disabled colour array: the list still draws red.
        let blue = quad_memory([0, 0, 255]);
        c.set_client_state(ArrayKind::Color, false).unwrap();
        c.array_pointer(ArrayKind::Vertex, 2, ArrayType::Float, 0, BASE + 1000)
            .unwrap();
        c.draw_arrays(
            PrimitiveMode::Quads,
            0,
            4,
            &SliceMemory {
                base: BASE,
                bytes: &blue,
            },
        )
        .unwrap_err();
        c.call_list(1).unwrap();
        assert_eq!(pixel(&c, 3, 3), [1.0, 0.0, 0.0, 1.0]);
        // Playback leaves the current colour alone (as Mesa's display lists do).
        assert_eq!(c.state.current.color, Vec4::ONE);
        // A list whose colour array was disabled at compile time takes the current colour
        // at execution time.
        c.array_pointer(ArrayKind::Vertex, 2, ArrayType::Float, 0, BASE)
            .unwrap();
        c.new_list(2, ListMode::Compile).unwrap();
        c.draw_arrays(
            PrimitiveMode::Quads,
            0,
            4,
            &SliceMemory {
                base: BASE,
                bytes: &blue,
            },
        )
        .unwrap();
        c.end_list().unwrap();
        c.color(Vec4::new(0.0, 1.0, 0.0, 1.0)).unwrap();
        c.call_list(2).unwrap();
        assert_eq!(pixel(&c, 3, 3), [0.0, 1.0, 0.0, 1.0]);
    }

    #[test]
    fn array_element_sets_current_values_and_compiles_them() {
        let mut c = ctx();
        quad_arrays(&mut c);
        let mem = quad_memory([0, 255, 0]);
        let m = SliceMemory {
            base: BASE,
            bytes: &mem,
        };
        c.array_element(2, &m).unwrap();
        assert_eq!(c.state.current.color, Vec4::new(0.0, 1.0, 0.0, 1.0));
        assert_eq!(c.array_element(-1, &m), Ok(()));
        c.color(Vec4::ONE).unwrap();
        c.new_list(3, ListMode::Compile).unwrap();
        c.submit(|ctx| ctx.begin(PrimitiveMode::Quads));
        for i in 0..4 {
            c.array_element(i, &m).unwrap();
        }
        c.submit(|ctx| ctx.end());
        c.end_list().unwrap();
        // Compile-only: nothing changed yet.
        assert_eq!(c.state.current.color, Vec4::ONE);
        assert_eq!(pixel(&c, 3, 3), [0.0, 0.0, 0.0, 0.0]);
        // The list holds the attribute calls: it draws green and leaves green current even
        // after the arrays changed.
        c.array_pointer(ArrayKind::Color, 4, ArrayType::UnsignedByte, 0, BASE + 4096)
            .unwrap();
        c.call_list(3).unwrap();
        assert_eq!(pixel(&c, 3, 3), [0.0, 1.0, 0.0, 1.0]);
        assert_eq!(c.state.current.color, Vec4::new(0.0, 1.0, 0.0, 1.0));
    }

    fn bound(c: &Context) -> Arc<RwLock<Buffer>> {
        c.bound_buffer(BufferTarget::Array).unwrap()
    }

    #[test]
    fn buffer_data_sub_data_and_map_bounds() {
        let mut c = ctx();
        let m = NoClientMemory;
        assert_eq!(
            c.buffer_data(BufferTarget::Array, 4, None, BufferUsage::StaticDraw, &m),
            Err(GlError::InvalidOperation)
        );
        let names = c.gen_buffers(2).unwrap();
        assert_eq!(names, vec![1, 2]);
        c.bind_buffer(BufferTarget::Array, names[0]).unwrap();
        assert_eq!(
            c.buffer_data(BufferTarget::Array, -1, None, BufferUsage::StaticDraw, &m),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.buffer_data(
                BufferTarget::Array,
                (MAX_BUFFER_SIZE + 1) as isize,
                None,
                BufferUsage::StaticDraw,
                &m
            ),
            Err(GlError::OutOfMemory)
        );
        c.buffer_data(BufferTarget::Array, 8, None, BufferUsage::DynamicDraw, &m)
            .unwrap();
        assert_eq!(read_lock(&bound(&c)).data, vec![0; 8]);
        let src = [1u8, 2, 3, 4];
        let mem = SliceMemory {
            base: BASE,
            bytes: &src,
        };
        c.buffer_sub_data(BufferTarget::Array, 4, 4, Some(BASE), &mem)
            .unwrap();
        assert_eq!(
            c.buffer_sub_data(BufferTarget::Array, 5, 4, Some(BASE), &mem),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.buffer_sub_data(BufferTarget::Array, -1, 1, Some(BASE), &mem),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.get_buffer_sub_data(BufferTarget::Array, 3, 3).unwrap(),
            vec![0, 1, 2]
        );
        assert_eq!(
            c.get_buffer_sub_data(BufferTarget::Array, 6, 3),
            Err(GlError::InvalidValue)
        );
        let p = c
            .map_buffer(BufferTarget::Array, BufferAccess::ReadWrite)
            .unwrap();
        assert!(!p.is_null());
        assert_eq!(
            c.map_buffer(BufferTarget::Array, BufferAccess::ReadOnly),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            c.buffer_sub_data(BufferTarget::Array, 0, 1, Some(BASE), &mem),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            c.get_buffer_sub_data(BufferTarget::Array, 0, 1),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(c.unmap_buffer(BufferTarget::Array), Ok(true));
        assert_eq!(
            c.unmap_buffer(BufferTarget::Array),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(c.gen_buffers(-1), Err(GlError::InvalidValue));
    }

    #[test]
    fn buffer_sourced_arrays_are_range_checked_and_unbound_on_delete() {
        let mut c = ctx();
        let m = NoClientMemory;
        let quad = quad_memory([0, 0, 255]);
        let qm = SliceMemory {
            base: BASE,
            bytes: &quad,
        };
        c.bind_buffer(BufferTarget::Array, 7).unwrap();
        c.buffer_data(
            BufferTarget::Array,
            quad.len() as isize,
            Some(BASE),
            BufferUsage::StaticDraw,
            &qm,
        )
        .unwrap();
        enable(&mut c, ArrayKind::Vertex);
        enable(&mut c, ArrayKind::Color);
        c.array_pointer(ArrayKind::Vertex, 2, ArrayType::Float, 0, 0)
            .unwrap();
        c.array_pointer(ArrayKind::Color, 4, ArrayType::UnsignedByte, 0, 32)
            .unwrap();
        assert_eq!(c.state.arrays.get(ArrayKind::Vertex).buffer_name, 7);
        c.draw_arrays(PrimitiveMode::Quads, 0, 4, &m).unwrap();
        assert_eq!(pixel(&c, 3, 3), [0.0, 0.0, 1.0, 1.0]);
        // One element past the end: GL_INVALID_OPERATION, nothing drawn.
        assert_eq!(
            c.draw_arrays(PrimitiveMode::Quads, 1, 4, &m),
            Err(GlError::InvalidOperation)
        );
        // Indices from an element buffer, also range checked.
        c.bind_buffer(BufferTarget::ElementArray, 8).unwrap();
        let idx = [0u8, 1, 2, 3];
        let im = SliceMemory {
            base: BASE,
            bytes: &idx,
        };
        c.buffer_data(
            BufferTarget::ElementArray,
            4,
            Some(BASE),
            BufferUsage::StaticDraw,
            &im,
        )
        .unwrap();
        c.draw_elements(PrimitiveMode::Quads, 4, IndexType::UnsignedByte, 0, &m)
            .unwrap();
        assert_eq!(
            c.draw_elements(PrimitiveMode::Quads, 4, IndexType::UnsignedByte, 1, &m),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            c.draw_elements(PrimitiveMode::Quads, 2, IndexType::UnsignedInt, 0, &m),
            Err(GlError::InvalidOperation)
        );
        // A mapped source: GL_INVALID_OPERATION.
        c.map_buffer(BufferTarget::Array, BufferAccess::WriteOnly)
            .unwrap();
        assert_eq!(
            c.draw_arrays(PrimitiveMode::Quads, 0, 4, &m),
            Err(GlError::InvalidOperation)
        );
        c.unmap_buffer(BufferTarget::Array).unwrap();
        // Deleting unbinds the targets and the arrays.
        c.delete_buffers(&[7, 8, 0, 99]).unwrap();
        let a = &c.state.arrays;
        assert_eq!((a.array_buffer_name, a.element_buffer_name), (0, 0));
        assert_eq!(a.get(ArrayKind::Vertex).buffer_name, 0);
        assert!(a.get(ArrayKind::Color).buffer.is_none());
    }
}
