//! The texture commands (OpenGL 1.5 sections 3.8.1-3.8.4, 3.8.12-3.8.13, 2.11.4, 6.1.4; display
//! list behaviour of section 5.4): texture units, texture objects, images (specification, sub-images,
//! copies from the framebuffer, proxies, read-back), parameters, environments and coordinate
//! generation.
//!
//! In: typed arguments from the C boundary; client pixel data as byte slices of exactly the length
//! [`Context::tex_image_extent`] / [`Context::tex_sub_image_extent`] / [`Context::get_tex_image_extent`]
//! give. Out: the texture objects of the share group, the unit state, proxy level state, and client
//! bytes for glGetTexImage.
//!
//! Invariants:
//! - Every command checks its errors in Mesa's order (level, sizes and border, format and type,
//!   internal format, size limits, format agreement; sub-images look for the image before the format
//!   and check the format before the bounds) and changes nothing when it fails.
//! - Sizes are validated before any client byte is read or any memory is reserved: the extent
//!   functions answer `None` for a call that will fail, and the C side then reads no memory.
//! - Image commands compiled into a display list unpack their pixels at compile time (section 5.4)
//!   and store the unpacked groups; the errors they would raise are raised when the list executes.
//!   Proxy commands, glGetTexImage, glGenTextures, glDeleteTextures and glAreTexturesResident are
//!   never compiled.
//! - A proxy image only records its shape ([`ProxyImage`]); a proxy that fails the size test clears
//!   its level, so glGetTexLevelParameter reports it as never specified (section 3.8.1).

use crate::context::Context;
use crate::limits::MAX_TEXTURE_UNITS;
use crate::shared::lock;
use crate::state::textures::target_index;
use luz_core::{gl, GlError, GlResult};
use luz_pixel::{PackLuminance, PixelFormat, PixelMaps, PixelStore, PixelTransfer, PixelType};
use luz_texture::image::MAX_IMAGE_TEXELS;
use luz_texture::{
    check_image_size, BaseFormat, CubeFace, InternalFormat, TexEnvParam, TexImage, TexLevelParam,
    TexParam, Texture, TextureTarget,
};
use luz_vertex::{TexCoordName, TexGenParam};
use std::sync::{Arc, RwLock, RwLockReadGuard, RwLockWriteGuard};

/// The image slot a glTexImage-family command names (the `target` argument).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ImageTarget {
    /// The one image array of a 1D, 2D or 3D texture.
    Plain(TextureTarget),
    /// One face of the bound cube map.
    Face(CubeFace),
    /// PROXY_TEXTURE_1D, _2D, _3D or _CUBE_MAP.
    Proxy(TextureTarget),
}

impl ImageTarget {
    /// Decodes a target of a command on `dims`-dimensional images: TEXTURE_1D / PROXY_TEXTURE_1D
    /// for 1, TEXTURE_2D, the six cube faces, PROXY_TEXTURE_2D and PROXY_TEXTURE_CUBE_MAP for 2,
    /// TEXTURE_3D / PROXY_TEXTURE_3D for 3. `None` is GL_INVALID_ENUM.
    pub fn from_gl(e: u32, dims: u8) -> Option<ImageTarget> {
        let t = ImageTarget::from_gl_any(e)?;
        (t.texture_target().dims() == dims).then_some(t)
    }

    /// Decodes any image target (glGetTexLevelParameter's list); TEXTURE_CUBE_MAP itself is not one.
    pub fn from_gl_any(e: u32) -> Option<ImageTarget> {
        Some(match e {
            gl::TEXTURE_1D => ImageTarget::Plain(TextureTarget::Texture1D),
            gl::TEXTURE_2D => ImageTarget::Plain(TextureTarget::Texture2D),
            gl::TEXTURE_3D => ImageTarget::Plain(TextureTarget::Texture3D),
            gl::PROXY_TEXTURE_1D => ImageTarget::Proxy(TextureTarget::Texture1D),
            gl::PROXY_TEXTURE_2D => ImageTarget::Proxy(TextureTarget::Texture2D),
            gl::PROXY_TEXTURE_3D => ImageTarget::Proxy(TextureTarget::Texture3D),
            gl::PROXY_TEXTURE_CUBE_MAP => ImageTarget::Proxy(TextureTarget::CubeMap),
            _ => ImageTarget::Face(CubeFace::from_gl(e)?),
        })
    }

    /// The kind of texture object the image belongs to.
    pub fn texture_target(self) -> TextureTarget {
        match self {
            ImageTarget::Plain(t) | ImageTarget::Proxy(t) => t,
            ImageTarget::Face(_) => TextureTarget::CubeMap,
        }
    }

    pub fn face(self) -> Option<CubeFace> {
        match self {
            ImageTarget::Face(f) => Some(f),
            _ => None,
        }
    }

    pub fn is_proxy(self) -> bool {
        matches!(self, ImageTarget::Proxy(_))
    }
}

/// What a proxy level remembers of the last image specified for it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ProxyImage {
    pub width: usize,
    pub height: usize,
    pub depth: usize,
    pub border: usize,
    pub internal_format: InternalFormat,
}

/// The proxy texture state of one context: per proxy target (by [`target_index`]) per level.
#[derive(Clone, Debug, PartialEq)]
pub struct Proxies {
    levels: [Vec<Option<ProxyImage>>; 4],
}

impl Default for Proxies {
    fn default() -> Self {
        let levels = crate::state::textures::TARGETS.map(|t| vec![None; t.max_levels()]);
        Proxies { levels }
    }
}

impl Proxies {
    /// The image recorded at `level` of the proxy of `target`.
    pub fn image(&self, target: TextureTarget, level: usize) -> Option<&ProxyImage> {
        self.levels[target_index(target)].get(level)?.as_ref()
    }
}

/// The arguments of glTexImage1D/2D/3D. A 1D image has height and depth 1, a 2D image depth 1.
/// `None` for an internal format, format or type the C boundary could not decode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexImageArgs {
    pub target: ImageTarget,
    pub level: i32,
    pub internal_format: Option<InternalFormat>,
    pub width: i32,
    pub height: i32,
    pub depth: i32,
    pub border: i32,
    pub format: Option<PixelFormat>,
    pub ty: Option<PixelType>,
}

/// The arguments of glTexSubImage1D/2D/3D (the target is never a proxy).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexSubImageArgs {
    pub target: ImageTarget,
    pub level: i32,
    pub offset: [i32; 3],
    pub size: [i32; 3],
    pub format: Option<PixelFormat>,
    pub ty: Option<PixelType>,
}

/// Unpacked client pixels, as an image command stores them.
#[derive(Clone, Debug, PartialEq)]
enum Pixels {
    /// A NULL pointer: an image of unspecified (here zero) contents, or no change for a sub-image.
    None,
    Rgba(Vec<[f32; 4]>),
    /// UNSIGNED_BYTE colours expanded to RGBA bytes (section 3.6.4, "Final Expansion to RGBA"),
    /// kept as bytes so 8-bit formats store them without a float round trip.
    Rgba8(Vec<[u8; 4]>),
    Depth(Vec<f32>),
}

/// The validated full size (border included) of an image.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Shape {
    w: usize,
    h: usize,
    d: usize,
    border: usize,
}

/// A sub-image command after the checks that need no texture: either an error to raise when it
/// runs, or its region and pixels.
#[derive(Clone, Debug, PartialEq)]
enum PreparedSub {
    /// Raised after the texture checks that come first (the image exists).
    Fail(GlError),
    /// The region is larger than any image can be: InvalidOperation without an image, else
    /// InvalidValue.
    TooLarge,
    Ready(Pixels),
}

fn level_index(target: TextureTarget, level: i32) -> GlResult<usize> {
    match usize::try_from(level) {
        Ok(l) if l < target.max_levels() => Ok(l),
        _ => Err(GlError::InvalidValue),
    }
}

fn size(v: i32) -> GlResult<usize> {
    usize::try_from(v).map_err(|_| GlError::InvalidValue)
}

/// The format and type of an image command: undecodable is InvalidEnum, an illegal pair the pixel
/// crate's error, BITMAP only with COLOR_INDEX. STENCIL_INDEX is a legal pair that no texture accepts (InvalidOperation later).
fn check_pixel_format(
    format: Option<PixelFormat>,
    ty: Option<PixelType>,
) -> GlResult<(PixelFormat, PixelType)> {
    let (Some(format), Some(ty)) = (format, ty) else {
        return Err(GlError::InvalidEnum);
    };
    luz_pixel::check_format_type(format, ty)?;
    // COLOR_INDEX bitmaps are images of indices 0 and 1 (section 3.8.1 processes them as
    // glDrawPixels does, through the index maps), as in Mesa.
    if ty == PixelType::Bitmap && format != PixelFormat::ColorIndex {
        return Err(GlError::InvalidEnum);
    }
    Ok((format, ty))
}

/// Whether client pixels of `format` can fill an image of base format `base` (section 3.8.1: depth
/// data only for depth textures and the reverse; no stencil textures).
fn formats_agree(format: PixelFormat, base: BaseFormat) -> GlResult {
    let depth_image = base == BaseFormat::DepthComponent;
    let ok = match format {
        PixelFormat::StencilIndex => false,
        PixelFormat::DepthComponent => depth_image,
        _ => !depth_image,
    };
    if ok {
        Ok(())
    } else {
        Err(GlError::InvalidOperation)
    }
}

/// The store a command of `dims` dimensions uses (SKIP_IMAGES and IMAGE_HEIGHT are 3-D only).
fn store_for(store: &PixelStore, dims: u8) -> PixelStore {
    if dims == 3 {
        *store
    } else {
        store.for_2d()
    }
}

/// Unpacks `w` x `h` x `d` client pixels, then applies the pixel transfer `xfer` (section 3.6.5:
/// scale, bias and colour maps; depth scale and bias, then the depth clamp; COLOR_INDEX through
/// index shift and offset and the index-to-RGBA maps).
#[allow(clippy::too_many_arguments)]
fn unpack(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: usize,
    h: usize,
    d: usize,
    data: Option<&[u8]>,
    xfer: (&PixelTransfer, &PixelMaps),
) -> GlResult<Pixels> {
    let Some(data) = data else {
        return Ok(Pixels::None);
    };
    let (w, h, d) = (w as i32, h as i32, d as i32);
    match format {
        PixelFormat::DepthComponent => {
            let mut out = Vec::new();
            luz_pixel::unpack_depth_unclamped(store, format, ty, w, h, d, data, &mut out)?;
            luz_pixel::transfer_depth(xfer.0, &mut out);
            out.iter_mut().for_each(|z| *z = if *z > 0.0 { z.min(1.0) } else { 0.0 });
            Ok(Pixels::Depth(out))
        }
        PixelFormat::ColorIndex => {
            let mut idx = Vec::new();
            luz_pixel::unpack_index(store, format, ty, w, h, d, data, &mut idx)?;
            luz_pixel::transfer_index(xfer.0, &mut idx);
            let mut out = Vec::new();
            luz_pixel::index_to_rgba(xfer.1, &idx, &mut out);
            Ok(Pixels::Rgba(out))
        }
        _ => {
            let mut out = Vec::new();
            luz_pixel::unpack_rgba(store, format, ty, w, h, d, data, &mut out)?;
            luz_pixel::transfer_rgba(xfer.0, xfer.1, &mut out);
            Ok(Pixels::Rgba(out))
        }
    }
}

/// Unpacks an UNSIGNED_BYTE colour image of a common format to RGBA bytes; `None` for other
/// formats and types (which [`unpack`] handles).
fn unpack_bytes(
    store: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: usize,
    h: usize,
    d: usize,
    data: &[u8],
) -> Option<GlResult<Pixels>> {
    use PixelFormat as F;
    if ty != PixelType::UnsignedByte
        || !matches!(
            format,
            F::Rgba | F::Rgb | F::Bgra | F::Bgr | F::Luminance | F::LuminanceAlpha | F::Alpha
        )
    {
        return None;
    }
    let unpacked = || -> GlResult<Pixels> {
        let layout = luz_pixel::ImageLayout::new(store, format, ty, w as i32, h as i32, d as i32)?;
        if data.len() < layout.end {
            return Err(GlError::InvalidOperation);
        }
        // An empty image reads nothing: its skips may point past the (empty) client bytes.
        if w * h * d == 0 {
            return Ok(Pixels::Rgba8(Vec::new()));
        }
        let mut out = Vec::new();
        out.try_reserve_exact(w * h * d)
            .map_err(|_| GlError::OutOfMemory)?;
        // Each format's expansion is its own loop, so the per-group work inlines.
        let mut rows = |n: usize, expand: &dyn Fn(&[u8], &mut Vec<[u8; 4]>)| {
            for z in 0..d {
                for y in 0..h {
                    let start = layout.row_start(y, z);
                    expand(&data[start..start + w * n], &mut out);
                }
            }
        };
        match format {
            F::Rgba => rows(4, &|r, o| {
                o.extend(r.chunks_exact(4).map(|g| [g[0], g[1], g[2], g[3]]))
            }),
            F::Rgb => rows(3, &|r, o| {
                o.extend(r.chunks_exact(3).map(|g| [g[0], g[1], g[2], 255]))
            }),
            F::Bgra => rows(4, &|r, o| {
                o.extend(r.chunks_exact(4).map(|g| [g[2], g[1], g[0], g[3]]))
            }),
            F::Bgr => rows(3, &|r, o| {
                o.extend(r.chunks_exact(3).map(|g| [g[2], g[1], g[0], 255]))
            }),
            F::Luminance => rows(1, &|r, o| o.extend(r.iter().map(|&l| [l, l, l, 255]))),
            F::LuminanceAlpha => rows(2, &|r, o| {
                o.extend(r.chunks_exact(2).map(|g| [g[0], g[0], g[0], g[1]]))
            }),
            _ => rows(1, &|r, o| o.extend(r.iter().map(|&a| [0, 0, 0, a]))),
        }
        Ok(Pixels::Rgba8(out))
    };
    Some(unpacked())
}

/// RGBA bytes as the floats the pixel unpacker makes of them (c / 255, table 2.9).
fn bytes_to_floats(v: &[[u8; 4]]) -> GlResult<Vec<[f32; 4]>> {
    let store = PixelStore {
        alignment: 1,
        ..PixelStore::default()
    };
    let flat: Vec<u8> = v.iter().flatten().copied().collect();
    let mut out = Vec::new();
    luz_pixel::unpack_rgba(
        &store,
        PixelFormat::Rgba,
        PixelType::UnsignedByte,
        v.len() as i32,
        1,
        1,
        &flat,
        &mut out,
    )?;
    Ok(out)
}

/// The stateless checks of glTexImage, in Mesa's order. A proxy's size failure is `Ok(None)`.
fn check_tex_image(
    a: &TexImageArgs,
) -> GlResult<Option<(Shape, InternalFormat, PixelFormat, PixelType)>> {
    let target = a.target.texture_target();
    let level = level_index(target, a.level)?;
    let border = match a.border {
        0 => 0,
        1 => 1,
        _ => return Err(GlError::InvalidValue),
    };
    let (w, h, d) = (size(a.width)?, size(a.height)?, size(a.depth)?);
    let (format, ty) = check_pixel_format(a.format, a.ty)?;
    let ifmt = a.internal_format.ok_or(GlError::InvalidValue)?;
    let dims = target.dims() as usize;
    let full = [w, h, d];
    let mut inner = [w, h, d];
    for axis in 0..3 {
        if axis < dims {
            if full[axis] < 2 * border {
                return Err(GlError::InvalidValue);
            }
            inner[axis] -= 2 * border;
        } else if full[axis] != 1 {
            return Err(GlError::InvalidValue);
        }
    }
    let fits = check_image_size(target, level, inner[0], inner[1], inner[2]);
    match fits {
        Err(_) if a.target.is_proxy() => return Ok(None),
        Err(e) => return Err(e),
        Ok(()) => {}
    }
    formats_agree(format, ifmt.base_format())?;
    if ifmt.base_format() == BaseFormat::DepthComponent
        && matches!(target, TextureTarget::Texture3D | TextureTarget::CubeMap)
    {
        return Err(GlError::InvalidOperation);
    }
    Ok(Some((Shape { w, h, d, border }, ifmt, format, ty)))
}

/// The stateless checks of glTexSubImage that come before the image lookup: level and sizes. The
/// sizes come back when they can fit some image.
fn check_sub_region(
    target: TextureTarget,
    level: i32,
    size3: [i32; 3],
) -> GlResult<(usize, Option<[usize; 3]>)> {
    let level = level_index(target, level)?;
    let s = [size(size3[0])?, size(size3[1])?, size(size3[2])?];
    let limit = target.max_size() + 2;
    let dims = target.dims() as usize;
    let fits = s
        .iter()
        .enumerate()
        .all(|(axis, &n)| if axis < dims { n <= limit } else { n <= 1 });
    Ok((level, fits.then_some(s)))
}

/// The read-only guard of a texture object, whatever another thread did while holding it.
fn read(t: &RwLock<Texture>) -> RwLockReadGuard<'_, Texture> {
    t.read().unwrap_or_else(|e| e.into_inner())
}

fn write(t: &RwLock<Texture>) -> RwLockWriteGuard<'_, Texture> {
    t.write().unwrap_or_else(|e| e.into_inner())
}

impl Context {
    // ---- texture units (section 2.7, 3.8.15) ----

    /// glActiveTexture: `unit` is the argument minus TEXTURE0; one past the last unit is
    /// InvalidEnum.
    pub fn active_texture(&mut self, unit: u32) -> GlResult {
        self.outside_begin_end()?;
        let unit = unit as usize;
        if unit >= MAX_TEXTURE_UNITS {
            return Err(GlError::InvalidEnum);
        }
        self.state.textures.active = unit;
        Ok(())
    }

    /// glClientActiveTexture (client state: never compiled).
    pub fn client_active_texture(&mut self, unit: u32) -> GlResult {
        self.outside_begin_end()?;
        let unit = unit as usize;
        if unit >= MAX_TEXTURE_UNITS {
            return Err(GlError::InvalidEnum);
        }
        self.state.textures.client_active = unit;
        Ok(())
    }

    /// The object bound to `target` on the active unit.
    pub fn bound_texture(&self, target: TextureTarget) -> Arc<RwLock<Texture>> {
        let unit = &self.state.textures.units[self.state.textures.active];
        unit.bound[target_index(target)].clone()
    }

    // ---- texture objects (section 3.8.12) ----

    /// glGenTextures: `n` unused names, reserved (not yet objects: glIsTexture is false until
    /// they are bound).
    pub fn gen_textures(&mut self, n: i32) -> GlResult<Vec<u32>> {
        self.outside_begin_end()?;
        let n = usize::try_from(n).map_err(|_| GlError::InvalidValue)?;
        lock(&self.shared.textures)
            .gen(n)
            .ok_or(GlError::OutOfMemory)
    }

    /// glDeleteTextures: names that are not objects and 0 are ignored. A texture bound to a unit of
    /// this context is unbound first (the unit returns to the default object); other contexts keep
    /// using it until they unbind it.
    pub fn delete_textures(&mut self, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        let mut ns = lock(&self.shared.textures);
        let tu = &mut self.state.textures;
        for &name in names {
            if name == 0 {
                continue;
            }
            let Some(obj) = ns.remove(name) else { continue };
            for unit in tu.units.iter_mut() {
                for i in 0..4 {
                    if unit.bound_name[i] == name && Arc::ptr_eq(&unit.bound[i], &obj) {
                        unit.bound_name[i] = 0;
                        unit.bound[i] = tu.defaults[i].clone();
                    }
                }
            }
        }
        Ok(())
    }

    /// glBindTexture: name 0 is the unit's default object; an unused name becomes a new object of
    /// `target`; a name of another target is InvalidOperation.
    pub fn bind_texture(&mut self, target: TextureTarget, name: u32) -> GlResult {
        self.outside_begin_end()?;
        let i = target_index(target);
        let obj = if name == 0 {
            self.state.textures.defaults[i].clone()
        } else {
            let mut ns = lock(&self.shared.textures);
            match ns.get(name) {
                Some(t) => {
                    if read(t).target != target {
                        return Err(GlError::InvalidOperation);
                    }
                    t.clone()
                }
                None => {
                    let t = Arc::new(RwLock::new(Texture::new(target)));
                    ns.insert(name, t.clone());
                    t
                }
            }
        };
        let active = self.state.textures.active;
        let unit = &mut self.state.textures.units[active];
        unit.bound_name[i] = name;
        unit.bound[i] = obj;
        Ok(())
    }

    /// glIsTexture: whether `name` names a texture object (bound at least once, not deleted).
    pub fn is_texture(&self, name: u32) -> bool {
        name != 0 && lock(&self.shared.textures).is_object(name)
    }

    /// glPrioritizeTextures: priorities clamped to [0, 1]; names that are not objects are ignored.
    pub fn prioritize_textures(&mut self, names: &[u32], priorities: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        let ns = lock(&self.shared.textures);
        for (&name, &p) in names.iter().zip(priorities) {
            if let Some(t) = ns.get(name) {
                write(t).parameter(TexParam::Priority, &[p])?;
            }
        }
        Ok(())
    }

    /// glAreTexturesResident: every texture is resident, so TRUE, and nothing is written. Name 0 or
    /// a name that is no object is InvalidValue.
    pub fn are_textures_resident(&mut self, names: &[u32]) -> GlResult<bool> {
        self.outside_begin_end()?;
        let ns = lock(&self.shared.textures);
        if names.iter().any(|&n| n == 0 || !ns.is_object(n)) {
            return Err(GlError::InvalidValue);
        }
        Ok(true)
    }

    // ---- images (sections 3.8.1-3.8.3, 6.1.4) ----

    /// How many client bytes glTexImage reads for `a` under the current unpack store; `None` when
    /// the command will fail (or is a proxy) and reads nothing.
    pub fn tex_image_extent(&self, a: &TexImageArgs) -> Option<usize> {
        // Between glBegin and glEnd nothing is read: the command is an error there.
        if a.target.is_proxy() || self.refuse_in_primitive().is_err() {
            return None;
        }
        let (shape, _, format, ty) = check_tex_image(a).ok()??;
        if shape.w * shape.h * shape.d > MAX_IMAGE_TEXELS {
            return None;
        }
        let store = store_for(
            &self.state.pixel_store.unpack,
            a.target.texture_target().dims(),
        );
        luz_pixel::image_extent(
            &store,
            format,
            ty,
            shape.w as i32,
            shape.h as i32,
            shape.d as i32,
        )
        .ok()
    }

    /// glTexImage1D/2D/3D. `data` is the client image (exactly [`Context::tex_image_extent`]
    /// bytes) or `None` for a NULL pointer. Proxies run at once, also while compiling a list.
    pub fn tex_image(&mut self, a: TexImageArgs, data: Option<&[u8]>) -> GlResult {
        if let ImageTarget::Proxy(target) = a.target {
            self.outside_begin_end()?;
            return self.proxy_tex_image(target, &a);
        }
        if !self.is_compiling() {
            self.outside_begin_end()?;
        }
        let prepared = check_tex_image(&a).and_then(|checked| {
            let (shape, ifmt, format, ty) = checked.ok_or(GlError::InvalidValue)?;
            if shape.w * shape.h * shape.d > MAX_IMAGE_TEXELS {
                return Err(GlError::OutOfMemory);
            }
            let store = store_for(
                &self.state.pixel_store.unpack,
                a.target.texture_target().dims(),
            );
            let xfer = (&self.state.pixel_transfer, &self.state.pixel_maps);
            let bytes = data
                .filter(|_| xfer.0.is_identity_rgba())
                .and_then(|data| unpack_bytes(&store, format, ty, shape.w, shape.h, shape.d, data));
            let px = match bytes {
                Some(px) => px?,
                None => unpack(&store, format, ty, shape.w, shape.h, shape.d, data, xfer)?,
            };
            Ok((shape, ifmt, px))
        });
        let (target, level) = (a.target, a.level);
        self.submit(move |c| {
            c.outside_begin_end()?;
            let (shape, ifmt, px) = prepared.as_ref().map_err(|e| *e)?;
            c.store_tex_image(target, level as usize, *shape, *ifmt, px)
        });
        Ok(())
    }

    fn proxy_tex_image(&mut self, target: TextureTarget, a: &TexImageArgs) -> GlResult {
        let level = level_index(target, a.level)?;
        let checked = check_tex_image(a)?;
        let slot = &mut self.state.textures.proxies.levels[target_index(target)][level];
        *slot = checked.map(|(s, ifmt, _, _)| ProxyImage {
            width: s.w,
            height: s.h,
            depth: s.d,
            border: s.border,
            internal_format: ifmt,
        });
        Ok(())
    }

    /// Builds the image and stores it in the bound object (which regenerates mipmaps when asked).
    fn store_tex_image(
        &mut self,
        target: ImageTarget,
        level: usize,
        s: Shape,
        ifmt: InternalFormat,
        px: &Pixels,
    ) -> GlResult {
        let t = target.texture_target();
        let img = match px {
            Pixels::None => TexImage::blank(ifmt, t.dims(), s.w, s.h, s.d, s.border)?,
            Pixels::Rgba(v) => TexImage::from_rgba(t, ifmt, s.w, s.h, s.d, s.border, v)?,
            Pixels::Rgba8(v) => match TexImage::from_rgba8(t, ifmt, s.w, s.h, s.d, s.border, v) {
                Some(img) => img?,
                None => {
                    TexImage::from_rgba(t, ifmt, s.w, s.h, s.d, s.border, &bytes_to_floats(v)?)?
                }
            },
            Pixels::Depth(v) => TexImage::from_depth(t, ifmt, s.w, s.h, s.d, s.border, v)?,
        };
        let obj = self.bound_texture(t);
        let r = write(&obj).set_image(target.face(), level, img);
        r
    }

    /// How many client bytes glTexSubImage reads for `a`; `None` when it reads nothing.
    pub fn tex_sub_image_extent(&self, a: &TexSubImageArgs) -> Option<usize> {
        self.refuse_in_primitive().ok()?;
        let t = a.target.texture_target();
        let (_, Some(s)) = check_sub_region(t, a.level, a.size).ok()? else {
            return None;
        };
        let (format, ty) = check_pixel_format(a.format, a.ty).ok()?;
        let store = store_for(&self.state.pixel_store.unpack, t.dims());
        luz_pixel::image_extent(&store, format, ty, s[0] as i32, s[1] as i32, s[2] as i32).ok()
    }

    /// glTexSubImage1D/2D/3D. `data` as for [`Context::tex_image`]; a NULL pointer changes nothing
    /// (after the checks), as in Mesa.
    pub fn tex_sub_image(&mut self, a: TexSubImageArgs, data: Option<&[u8]>) -> GlResult {
        if !self.is_compiling() {
            self.outside_begin_end()?;
        }
        let t = a.target.texture_target();
        let (level, region) = match check_sub_region(t, a.level, a.size) {
            Ok(r) => r,
            Err(e) => {
                self.submit(move |c| {
                    c.outside_begin_end()?;
                    Err(e)
                });
                return Ok(());
            }
        };
        let prepared = match region {
            None => PreparedSub::TooLarge,
            Some(s) => match check_pixel_format(a.format, a.ty) {
                Err(e) => PreparedSub::Fail(e),
                Ok((format, ty)) => {
                    let store = store_for(&self.state.pixel_store.unpack, t.dims());
                    let xfer = (&self.state.pixel_transfer, &self.state.pixel_maps);
                    match unpack(&store, format, ty, s[0], s[1], s[2], data, xfer) {
                        Ok(px) => PreparedSub::Ready(px),
                        Err(e) => PreparedSub::Fail(e),
                    }
                }
            },
        };
        let (target, offset, format) = (a.target, a.offset, a.format);
        self.submit(move |c| {
            c.outside_begin_end()?;
            let obj = c.bound_texture(target.texture_target());
            let mut tex = write(&obj);
            let face = target.face().map(|f| f.index()).unwrap_or(0);
            let base = tex
                .image(face, level)
                .ok_or(GlError::InvalidOperation)?
                .base_format();
            let px = match &prepared {
                PreparedSub::Fail(e) => return Err(*e),
                PreparedSub::TooLarge => return Err(GlError::InvalidValue),
                PreparedSub::Ready(px) => px,
            };
            if let Some(f) = format {
                formats_agree(f, base)?;
            }
            let s = [size(a.size[0])?, size(a.size[1])?, size(a.size[2])?];
            let off = offset.map(i64::from);
            match px {
                Pixels::None => check_bounds(
                    tex.image(face, level).ok_or(GlError::InvalidOperation)?,
                    off,
                    s,
                ),
                Pixels::Rgba(v) => tex.sub_image(target.face(), level, off, s, v),
                Pixels::Rgba8(v) => {
                    tex.sub_image(target.face(), level, off, s, &bytes_to_floats(v)?)
                }
                Pixels::Depth(v) => {
                    let groups: Vec<[f32; 4]> = v.iter().map(|&d| [d, 0.0, 0.0, 0.0]).collect();
                    tex.sub_image(target.face(), level, off, s, &groups)
                }
            }
        });
        Ok(())
    }

    /// glCopyTexImage1D/2D: `rect` is x, y, width, height of the framebuffer region (the full image,
    /// border included). Compiled as a command that reads the framebuffer when it runs. A bad
    /// internal format (1..4 included) is InvalidEnum, as in Mesa.
    pub fn copy_tex_image(
        &mut self,
        target: ImageTarget,
        level: i32,
        internal_format: Option<InternalFormat>,
        rect: [i32; 4],
        border: i32,
    ) -> GlResult {
        self.submit(move |c| c.copy_tex_image_now(target, level, internal_format, rect, border));
        Ok(())
    }

    fn copy_tex_image_now(
        &mut self,
        target: ImageTarget,
        level: i32,
        internal_format: Option<InternalFormat>,
        rect: [i32; 4],
        border: i32,
    ) -> GlResult {
        self.outside_begin_end()?;
        let t = target.texture_target();
        let lvl = level_index(t, level)?;
        let ifmt = match internal_format {
            Some(
                InternalFormat::One
                | InternalFormat::Two
                | InternalFormat::Three
                | InternalFormat::Four,
            )
            | None => return Err(GlError::InvalidEnum),
            Some(f) => f,
        };
        let height = if t.dims() == 1 { 1 } else { rect[3] };
        let a = TexImageArgs {
            target,
            level,
            internal_format: Some(ifmt),
            width: rect[2],
            height,
            depth: 1,
            border,
            format: Some(if ifmt.base_format() == BaseFormat::DepthComponent {
                PixelFormat::DepthComponent
            } else {
                PixelFormat::Rgba
            }),
            ty: Some(PixelType::Float),
        };
        let (shape, ifmt, _, _) = check_tex_image(&a)?.ok_or(GlError::InvalidValue)?;
        let px = self.read_framebuffer(ifmt.base_format(), rect[0], rect[1], shape.w, shape.h)?;
        self.store_tex_image(target, lvl, shape, ifmt, &px)
    }

    /// The framebuffer region as pixels for a texture of base format `base`: depth values for depth
    /// textures (InvalidOperation without a depth buffer), colours otherwise.
    fn read_framebuffer(
        &self,
        base: BaseFormat,
        x: i32,
        y: i32,
        w: usize,
        h: usize,
    ) -> GlResult<Pixels> {
        let fb = self.framebuffer_for_read().ok_or(GlError::InvalidOperation)?;
        let (w, h) = (w as i32, h as i32);
        // Pixel transfer applies to the values read (section 3.8.2, as glCopyPixels).
        let t = &self.state.pixel_transfer;
        if base == BaseFormat::DepthComponent {
            let mut v = luz_fragment::read_depth(&fb, x, y, w, h)?;
            luz_pixel::transfer_depth(t, &mut v);
            v.iter_mut().for_each(|z| *z = if *z > 0.0 { z.min(1.0) } else { 0.0 });
            Ok(Pixels::Depth(v))
        } else {
            let mut v = luz_fragment::read_rgba(&fb, x, y, w, h)?;
            luz_pixel::transfer_rgba(t, &self.state.pixel_maps, &mut v);
            Ok(Pixels::Rgba(v))
        }
    }

    /// glCopyTexSubImage1D/2D/3D: `offset` in the image, `rect` the framebuffer region (height 1
    /// for 1D). Compiled; reads the framebuffer when it runs.
    pub fn copy_tex_sub_image(
        &mut self,
        target: ImageTarget,
        level: i32,
        offset: [i32; 3],
        rect: [i32; 4],
    ) -> GlResult {
        self.submit(move |c| c.copy_tex_sub_image_now(target, level, offset, rect));
        Ok(())
    }

    fn copy_tex_sub_image_now(
        &mut self,
        target: ImageTarget,
        level: i32,
        offset: [i32; 3],
        rect: [i32; 4],
    ) -> GlResult {
        self.outside_begin_end()?;
        let t = target.texture_target();
        let (lvl, region) = check_sub_region(t, level, [rect[2], rect[3], 1])?;
        let obj = self.bound_texture(t);
        let face = target.face().map(|f| f.index()).unwrap_or(0);
        let base = {
            let tex = read(&obj);
            let img = tex.image(face, lvl).ok_or(GlError::InvalidOperation)?;
            let s = region.ok_or(GlError::InvalidValue)?;
            check_bounds(img, offset.map(i64::from), s)?;
            img.base_format()
        };
        let s = region.ok_or(GlError::InvalidValue)?;
        // Source pixels outside the framebuffer leave their texels as they were (Mesa clips the
        // rectangle; the spec leaves them undefined).
        let (fb_w, fb_h, has_depth) = {
            let fb = self.framebuffer().ok_or(GlError::InvalidOperation)?;
            (fb.width as i64, fb.height as i64, fb.depth.is_some())
        };
        let (x0, y0) = (rect[0] as i64, rect[1] as i64);
        let (cx0, cy0) = (x0.max(0), y0.max(0));
        let cx1 = (x0 + s[0] as i64).min(fb_w);
        let cy1 = (y0 + s[1] as i64).min(fb_h);
        if base == BaseFormat::DepthComponent && !has_depth {
            return Err(GlError::InvalidOperation);
        }
        if cx1 <= cx0 || cy1 <= cy0 {
            return Ok(());
        }
        let (cw, ch) = ((cx1 - cx0) as usize, (cy1 - cy0) as usize);
        let off = [
            offset[0] as i64 + (cx0 - x0),
            offset[1] as i64 + (cy0 - y0),
            offset[2] as i64,
        ];
        let px = self.read_framebuffer(base, cx0 as i32, cy0 as i32, cw, ch)?;
        let groups = match px {
            Pixels::Rgba(v) => v,
            Pixels::Depth(v) => v.iter().map(|&d| [d, 0.0, 0.0, 0.0]).collect(),
            Pixels::Rgba8(v) => bytes_to_floats(&v)?,
            Pixels::None => Vec::new(),
        };
        let s = [cw, ch, 1];
        let r = write(&obj).sub_image(target.face(), lvl, off, s, &groups);
        r
    }

    /// The image glGetTexImage reads and the checks before it: InvalidValue for a bad level,
    /// InvalidEnum for a format glGetTexImage does not take, InvalidOperation for depth data of a
    /// colour texture and the reverse. `Ok(None)` when no image is at that level (nothing is
    /// written, as in Mesa).
    fn get_tex_image_source(
        &self,
        target: ImageTarget,
        level: i32,
        format: Option<PixelFormat>,
        ty: Option<PixelType>,
    ) -> GlResult<Option<(TexImage, PixelFormat, PixelType, PixelStore)>> {
        if target.is_proxy() {
            return Err(GlError::InvalidEnum);
        }
        let t = target.texture_target();
        let lvl = level_index(t, level)?;
        let (format, ty) = check_pixel_format(format, ty)?;
        if format == PixelFormat::ColorIndex {
            return Err(GlError::InvalidEnum);
        }
        let obj = self.bound_texture(t);
        let face = target.face().map(|f| f.index()).unwrap_or(0);
        let Some(img) = read(&obj).image(face, lvl).cloned() else {
            return Ok(None);
        };
        formats_agree(format, img.base_format())?;
        let store = store_for(&self.state.pixel_store.pack, t.dims());
        Ok(Some((img, format, ty, store)))
    }

    /// How many client bytes glGetTexImage writes; `None` when it writes nothing.
    pub fn get_tex_image_extent(
        &self,
        target: ImageTarget,
        level: i32,
        format: Option<PixelFormat>,
        ty: Option<PixelType>,
    ) -> Option<usize> {
        if self.in_begin_end() {
            return None;
        }
        let (img, format, ty, store) = self
            .get_tex_image_source(target, level, format, ty)
            .ok()??;
        luz_pixel::image_extent(
            &store,
            format,
            ty,
            img.width as i32,
            img.height as i32,
            img.depth as i32,
        )
        .ok()
    }

    /// glGetTexImage (section 6.1.4): the image with its border, packed with the pack store as
    /// glReadPixels packs (table 6.1 gives luminance and intensity images G = B = 0, so L = R).
    /// `out` holds [`Context::get_tex_image_extent`] bytes; `None` for a NULL pointer.
    pub fn get_tex_image(
        &mut self,
        target: ImageTarget,
        level: i32,
        format: Option<PixelFormat>,
        ty: Option<PixelType>,
        out: Option<&mut [u8]>,
    ) -> GlResult {
        self.outside_begin_end()?;
        let Some((img, format, ty, store)) =
            self.get_tex_image_source(target, level, format, ty)?
        else {
            return Ok(());
        };
        let Some(out) = out else { return Ok(()) };
        let (w, h, d) = (img.width as i32, img.height as i32, img.depth as i32);
        let rgba = img.to_rgba()?;
        if format == PixelFormat::DepthComponent {
            let depths: Vec<f32> = rgba.iter().map(|p| p[0]).collect();
            luz_pixel::pack_depth(&store, format, ty, w, h, d, &depths, out)
        } else {
            // Mesa packs luminance from R alone for glGetTexImage (also of RGB and RGBA images);
            // for the images table 6.1 gives G = B = 0 this is also GL 1.5's L = R + G + B.
            luz_pixel::pack_rgba_with(
                &store,
                format,
                ty,
                w,
                h,
                d,
                &rgba,
                out,
                PackLuminance::FromRed,
            )
        }
    }

    /// glGetTexLevelParameter for any image target, proxies included (a proxy level never
    /// specified, or cleared by a failed proxy, reports what an unspecified image does).
    pub fn tex_level_parameter(
        &self,
        target: ImageTarget,
        level: i32,
        pname: TexLevelParam,
    ) -> GlResult<i32> {
        self.outside_begin_end()?;
        let t = target.texture_target();
        let lvl = level_index(t, level)?;
        match target {
            ImageTarget::Proxy(t) => {
                let Some(p) = self.state.textures.proxies.image(t, lvl) else {
                    return Ok(if pname == TexLevelParam::InternalFormat {
                        1
                    } else {
                        0
                    });
                };
                let s = p.internal_format.component_sizes();
                Ok(match pname {
                    TexLevelParam::Width => p.width as i32,
                    TexLevelParam::Height => p.height as i32,
                    TexLevelParam::Depth => p.depth as i32,
                    TexLevelParam::Border => p.border as i32,
                    TexLevelParam::InternalFormat => p.internal_format.to_gl() as i32,
                    TexLevelParam::RedSize => s.red as i32,
                    TexLevelParam::GreenSize => s.green as i32,
                    TexLevelParam::BlueSize => s.blue as i32,
                    TexLevelParam::AlphaSize => s.alpha as i32,
                    TexLevelParam::LuminanceSize => s.luminance as i32,
                    TexLevelParam::IntensitySize => s.intensity as i32,
                    TexLevelParam::DepthSize => s.depth as i32,
                    TexLevelParam::StencilSize | TexLevelParam::Compressed => 0,
                })
            }
            _ => read(&self.bound_texture(t)).get_level_parameter(target.face(), lvl, pname),
        }
    }

    // ---- parameters, environment, coordinate generation (3.8.4, 3.8.13, 2.11.4) ----

    /// glTexParameter on the object bound to `target` on the active unit.
    pub fn tex_parameter(
        &mut self,
        target: TextureTarget,
        pname: TexParam,
        params: &[f32],
    ) -> GlResult {
        self.outside_begin_end()?;
        let obj = self.bound_texture(target);
        let r = write(&obj).parameter(pname, params);
        r
    }

    /// glTexEnv on the active unit. A crossbar source names one of luz's units or is InvalidEnum.
    pub fn tex_env(&mut self, pname: TexEnvParam, params: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        if let TexEnvParam::SourceRgb(_) | TexEnvParam::SourceAlpha(_) = pname {
            let v = params.first().copied().unwrap_or(0.0);
            let first = gl::TEXTURE0 as f32;
            if v >= first + MAX_TEXTURE_UNITS as f32 && v < first + 32.0 {
                return Err(GlError::InvalidEnum);
            }
        }
        let unit = self.state.textures.active;
        self.state.textures.units[unit].env.set(pname, params)
    }

    /// glTexGen on the active unit; an eye plane is taken through the current modelview's inverse.
    pub fn tex_gen(&mut self, coord: TexCoordName, pname: TexGenParam, params: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        let mv = *self.state.transform.modelview.top();
        let unit = self.state.textures.active;
        self.state.texgen[unit].tex_gen(coord, pname, params, &mv)
    }
}

/// The bounds test of a sub-image region against `img` (section 3.8.2), without changing it.
fn check_bounds(img: &TexImage, off: [i64; 3], s: [usize; 3]) -> GlResult {
    let borders = [
        img.border,
        if img.dims >= 2 { img.border } else { 0 },
        if img.dims >= 3 { img.border } else { 0 },
    ];
    let sizes = [img.width, img.height, img.depth];
    for axis in 0..3 {
        let b = borders[axis] as i64;
        let hi = off[axis] + s[axis] as i64;
        if off[axis] < -b || hi > sizes[axis] as i64 - b {
            return Err(GlError::InvalidValue);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::list::ListMode;
    use crate::{ColorFormat, ContextConfig};
    use luz_fragment::ClearMask;
    use luz_texture::TexEnvMode;
    use luz_vertex::TexGenMode;

    fn ctx() -> Context {
        let cfg = ContextConfig {
            color: ColorFormat::Rgba8,
            depth_bits: 24,
            stencil_bits: 8,
            accum_bits: 0,
            double_buffered: false,
        };
        let mut c = Context::new(cfg, None);
        c.bind_drawable(8, 8).unwrap();
        c
    }

    const T2: ImageTarget = ImageTarget::Plain(TextureTarget::Texture2D);

    fn args2d(w: i32, h: i32) -> TexImageArgs {
        TexImageArgs {
            target: T2,
            level: 0,
            internal_format: Some(InternalFormat::Rgba8),
            width: w,
            height: h,
            depth: 1,
            border: 0,
            format: Some(PixelFormat::Rgba),
            ty: Some(PixelType::UnsignedByte),
        }
    }

    /// glTexImage as the C side runs it: the extent, then the call, errors recorded.
    fn tex_image(c: &mut Context, a: TexImageArgs, data: Option<&[u8]>) -> Option<GlError> {
        let extent = c.tex_image_extent(&a);
        let data = data.map(|d| &d[..extent.unwrap_or(0).min(d.len())]);
        let r = c.tex_image(a, data);
        c.record(r);
        c.take_error()
    }

    #[test]
    fn an_empty_image_with_skips_reads_nothing() {
        // Found by the fuzz target teximage: width 0 with SKIP_PIXELS 1 sliced the empty client
        // bytes from byte 4 and panicked (GL_OUT_OF_MEMORY at the boundary).
        let mut c = ctx();
        c.pixel_store(luz_pixel::Direction::Unpack, luz_pixel::PixelStoreParam::SkipPixels, 1).unwrap();
        for (w, h) in [(0, 1), (0, 3), (2, 0)] {
            assert_eq!(tex_image(&mut c, args2d(w, h), Some(&[])), None, "{w} x {h}");
        }
    }

    fn sub2d(x: i32, y: i32, w: i32, h: i32) -> TexSubImageArgs {
        TexSubImageArgs {
            target: T2,
            level: 0,
            offset: [x, y, 0],
            size: [w, h, 1],
            format: Some(PixelFormat::Rgba),
            ty: Some(PixelType::UnsignedByte),
        }
    }

    fn tex_sub_image(c: &mut Context, a: TexSubImageArgs, data: &[u8]) -> Option<GlError> {
        let extent = c.tex_sub_image_extent(&a);
        let r = c.tex_sub_image(a, Some(&data[..extent.unwrap_or(0).min(data.len())]));
        c.record(r);
        c.take_error()
    }

    fn get_image(c: &mut Context, level: i32) -> Vec<u8> {
        let n = c
            .get_tex_image_extent(
                T2,
                level,
                Some(PixelFormat::Rgba),
                Some(PixelType::UnsignedByte),
            )
            .unwrap();
        let mut out = vec![0u8; n];
        c.get_tex_image(
            T2,
            level,
            Some(PixelFormat::Rgba),
            Some(PixelType::UnsignedByte),
            Some(&mut out),
        )
        .unwrap();
        out
    }

    #[test]
    fn gen_bind_delete_follow_section_3_8_12() {
        let mut c = ctx();
        let names = c.gen_textures(2).unwrap();
        assert_eq!(names, vec![1, 2]);
        assert!(
            !c.is_texture(1),
            "a generated name is no object until bound"
        );
        c.bind_texture(TextureTarget::Texture2D, 1).unwrap();
        assert!(c.is_texture(1));
        // Binding a name of another target fails and keeps the binding.
        assert_eq!(
            c.bind_texture(TextureTarget::Texture1D, 1),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            c.state.textures.units[0].bound_name[target_index(TextureTarget::Texture1D)],
            0
        );
        // An unused name that glGenTextures never returned becomes an object too.
        c.bind_texture(TextureTarget::Texture3D, 77).unwrap();
        assert!(c.is_texture(77));
        // Unit 1 binds texture 1 as well; deleting it resets both units to the default object.
        c.active_texture(1).unwrap();
        c.bind_texture(TextureTarget::Texture2D, 1).unwrap();
        c.delete_textures(&[1, 0, 999]).unwrap();
        let i = target_index(TextureTarget::Texture2D);
        for u in 0..2 {
            let unit = &c.state.textures.units[u];
            assert_eq!(unit.bound_name[i], 0);
            assert!(Arc::ptr_eq(&unit.bound[i], &c.state.textures.defaults[i]));
        }
        assert!(!c.is_texture(1));
        assert_eq!(c.gen_textures(-1), Err(GlError::InvalidValue));
        assert_eq!(
            c.active_texture(MAX_TEXTURE_UNITS as u32),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(c.are_textures_resident(&[77]), Ok(true));
        assert_eq!(
            c.are_textures_resident(&[77, 0]),
            Err(GlError::InvalidValue)
        );
        c.prioritize_textures(&[77], &[2.0]).unwrap();
        assert_eq!(
            read(&c.bound_texture(TextureTarget::Texture3D))
                .params
                .priority,
            1.0
        );
    }

    #[test]
    fn tex_image_round_trips_through_get_tex_image_with_alignment() {
        let mut c = ctx();
        let data: Vec<u8> = (0..16).map(|i| i * 16).collect();
        assert_eq!(tex_image(&mut c, args2d(2, 2), Some(&data)), None);
        assert_eq!(get_image(&mut c, 0), data);
        // RGB rows of 3 x 3 bytes padded to 12 by the default alignment of 4: the pad is skipped.
        let a = TexImageArgs {
            format: Some(PixelFormat::Rgb),
            internal_format: Some(InternalFormat::Rgb8),
            ..args2d(3, 2)
        };
        let rgb: Vec<u8> = (0..21).map(|i| i as u8 * 10).collect();
        assert_eq!(tex_image(&mut c, a, Some(&rgb)), None);
        let back = get_image(&mut c, 0);
        assert_eq!(&back[..4], &[0, 10, 20, 255]);
        assert_eq!(
            &back[12..16],
            &[120, 130, 140, 255],
            "row 1 starts after the 3 padding bytes"
        );
    }

    #[test]
    fn byte_images_store_what_the_float_path_stores() {
        let mut c = ctx();
        c.state
            .pixel_store
            .unpack
            .set(luz_pixel::PixelStoreParam::Alignment, 1)
            .unwrap();
        let data: Vec<u8> = (0..3 * 2 * 4).map(|i| (i * 37 % 256) as u8).collect();
        let store = c.state.pixel_store.unpack;
        use PixelFormat as F;
        for format in [
            F::Rgba,
            F::Rgb,
            F::Bgra,
            F::Bgr,
            F::Luminance,
            F::LuminanceAlpha,
            F::Alpha,
        ] {
            for ifmt in [
                InternalFormat::Rgba8,
                InternalFormat::Rgb5,
                InternalFormat::Luminance,
                InternalFormat::Intensity16,
            ] {
                let a = TexImageArgs {
                    format: Some(format),
                    internal_format: Some(ifmt),
                    ..args2d(3, 2)
                };
                assert_eq!(tex_image(&mut c, a, Some(&data)), None);
                let mut floats = Vec::new();
                luz_pixel::unpack_rgba(
                    &store,
                    format,
                    PixelType::UnsignedByte,
                    3,
                    2,
                    1,
                    &data,
                    &mut floats,
                )
                .unwrap();
                let want = TexImage::from_rgba(TextureTarget::Texture2D, ifmt, 3, 2, 1, 0, &floats)
                    .unwrap();
                let obj = c.bound_texture(TextureTarget::Texture2D);
                assert_eq!(
                    read(&obj).image(0, 0),
                    Some(&want),
                    "{format:?} into {ifmt:?}"
                );
            }
        }
    }

    #[test]
    fn tex_image_errors_come_in_mesas_order() {
        let mut c = ctx();
        let bad_format = TexImageArgs {
            format: None,
            ..args2d(4, 4)
        };
        assert_eq!(
            tex_image(
                &mut c,
                TexImageArgs {
                    level: -1,
                    ..bad_format
                },
                None
            ),
            Some(GlError::InvalidValue)
        );
        assert_eq!(
            tex_image(
                &mut c,
                TexImageArgs {
                    internal_format: None,
                    ..bad_format
                },
                None
            ),
            Some(GlError::InvalidEnum)
        );
        assert_eq!(
            tex_image(
                &mut c,
                TexImageArgs {
                    internal_format: None,
                    ..args2d(4, 4)
                },
                None
            ),
            Some(GlError::InvalidValue)
        );
        assert_eq!(
            tex_image(
                &mut c,
                TexImageArgs {
                    border: 2,
                    ..bad_format
                },
                None
            ),
            Some(GlError::InvalidValue)
        );
        let depth_fmt = TexImageArgs {
            format: Some(PixelFormat::DepthComponent),
            ..args2d(4, 4)
        };
        assert_eq!(
            tex_image(&mut c, depth_fmt, None),
            Some(GlError::InvalidOperation)
        );
        let stencil = TexImageArgs {
            format: Some(PixelFormat::StencilIndex),
            ..args2d(4, 4)
        };
        assert_eq!(
            tex_image(&mut c, stencil, None),
            Some(GlError::InvalidOperation)
        );
        assert_eq!(
            tex_image(&mut c, args2d(4097, 1), None),
            Some(GlError::InvalidValue)
        );
        let one_d = TexImageArgs {
            target: ImageTarget::Plain(TextureTarget::Texture1D),
            border: 1,
            ..args2d(1, 1)
        };
        assert_eq!(
            tex_image(&mut c, one_d, None),
            Some(GlError::InvalidValue),
            "width below twice the border"
        );
        let face = TexImageArgs {
            target: ImageTarget::Face(CubeFace::PositiveX),
            ..args2d(4, 2)
        };
        assert_eq!(
            tex_image(&mut c, face, None),
            Some(GlError::InvalidValue),
            "cube faces are square"
        );
        // Non-power-of-two sizes are fine; nothing above changed the texture.
        assert!(read(&c.bound_texture(TextureTarget::Texture2D))
            .image(0, 0)
            .is_none());
        assert_eq!(tex_image(&mut c, args2d(5, 3), None), None);
        assert_eq!(
            read(&c.bound_texture(TextureTarget::Texture2D))
                .image(0, 0)
                .unwrap()
                .width,
            5
        );
    }

    #[test]
    fn sub_image_bounds_and_missing_images() {
        let mut c = ctx();
        let px = [9u8; 64];
        // No image yet: InvalidOperation even for a region too large for any image or a bad format.
        assert_eq!(
            tex_sub_image(&mut c, sub2d(0, 0, 99999, 1), &px),
            Some(GlError::InvalidOperation)
        );
        assert_eq!(
            tex_sub_image(
                &mut c,
                TexSubImageArgs {
                    format: None,
                    ..sub2d(0, 0, 1, 1)
                },
                &px
            ),
            Some(GlError::InvalidOperation)
        );
        assert_eq!(
            tex_sub_image(&mut c, sub2d(0, 0, -1, 1), &px),
            Some(GlError::InvalidValue)
        );
        let zero = [0u8; 64];
        assert_eq!(tex_image(&mut c, args2d(4, 4), Some(&zero)), None);
        assert_eq!(
            tex_sub_image(&mut c, sub2d(3, 3, 2, 2), &px),
            Some(GlError::InvalidValue)
        );
        assert_eq!(
            tex_sub_image(&mut c, sub2d(-1, 0, 1, 1), &px),
            Some(GlError::InvalidValue)
        );
        assert_eq!(
            tex_sub_image(
                &mut c,
                TexSubImageArgs {
                    format: None,
                    ..sub2d(3, 3, 2, 2)
                },
                &px
            ),
            Some(GlError::InvalidEnum)
        );
        let depth = TexSubImageArgs {
            format: Some(PixelFormat::DepthComponent),
            ty: Some(PixelType::Float),
            ..sub2d(3, 3, 2, 2)
        };
        assert_eq!(
            tex_sub_image(&mut c, depth, &px),
            Some(GlError::InvalidOperation),
            "format agreement before bounds"
        );
        assert_eq!(
            get_image(&mut c, 0),
            zero.to_vec(),
            "failed sub-images change nothing"
        );
        // A 2x1 region at (2, 3): bytes of texels 14 and 15.
        assert_eq!(tex_sub_image(&mut c, sub2d(2, 3, 2, 1), &px), None);
        let back = get_image(&mut c, 0);
        assert!(back[56..64].iter().all(|&b| b == 9));
        assert!(back[..56].iter().all(|&b| b == 0));
        // NULL data: checked, then nothing happens.
        let r = c.tex_sub_image(sub2d(0, 0, 1, 1), None);
        c.record(r);
        assert_eq!(c.take_error(), None);
    }

    #[test]
    fn proxies_answer_through_level_parameters_without_storing() {
        let mut c = ctx();
        let proxy = TexImageArgs {
            target: ImageTarget::Proxy(TextureTarget::Texture2D),
            ..args2d(64, 32)
        };
        assert_eq!(
            tex_image(
                &mut c,
                TexImageArgs {
                    internal_format: Some(InternalFormat::Rgb5),
                    ..proxy
                },
                None
            ),
            None
        );
        let q = |c: &Context, p| c.tex_level_parameter(proxy.target, 0, p).unwrap();
        assert_eq!(q(&c, TexLevelParam::Width), 64);
        assert_eq!(q(&c, TexLevelParam::Height), 32);
        assert_eq!(q(&c, TexLevelParam::RedSize), 5);
        assert_eq!(q(&c, TexLevelParam::InternalFormat), gl::RGB5 as i32);
        assert!(read(&c.bound_texture(TextureTarget::Texture2D))
            .image(0, 0)
            .is_none());
        // Too large: no error, the level reads as unspecified.
        assert_eq!(
            tex_image(
                &mut c,
                TexImageArgs {
                    width: 8192,
                    ..proxy
                },
                None
            ),
            None
        );
        assert_eq!(q(&c, TexLevelParam::Width), 0);
        assert_eq!(q(&c, TexLevelParam::InternalFormat), 1);
        // Other errors are raised as for real targets.
        assert_eq!(
            tex_image(&mut c, TexImageArgs { border: 2, ..proxy }, None),
            Some(GlError::InvalidValue)
        );
        let cube = TexImageArgs {
            target: ImageTarget::Proxy(TextureTarget::CubeMap),
            ..args2d(4, 2)
        };
        assert_eq!(tex_image(&mut c, cube, None), None);
        assert_eq!(
            c.tex_level_parameter(cube.target, 0, TexLevelParam::Width),
            Ok(0)
        );
        // Proxies run at once even while a list is compiled, and are not compiled.
        c.new_list(1, ListMode::Compile).unwrap();
        assert_eq!(
            tex_image(&mut c, TexImageArgs { width: 16, ..proxy }, None),
            None
        );
        c.end_list().unwrap();
        assert_eq!(q(&c, TexLevelParam::Width), 16);
    }

    #[test]
    fn generate_mipmap_rebuilds_the_levels_below_the_base() {
        let mut c = ctx();
        c.tex_parameter(TextureTarget::Texture2D, TexParam::GenerateMipmap, &[1.0])
            .unwrap();
        // A 2x2 of grey levels 0, 64, 128, 192: level 1 is their mean, 96.
        let data: Vec<u8> = [0u8, 64, 128, 192]
            .iter()
            .flat_map(|&v| [v, v, v, 255])
            .collect();
        assert_eq!(tex_image(&mut c, args2d(2, 2), Some(&data)), None);
        assert_eq!(get_image(&mut c, 1), vec![96, 96, 96, 255]);
        // A sub-image of the base level regenerates: all 192 gives 192.
        assert_eq!(tex_sub_image(&mut c, sub2d(0, 0, 2, 2), &[192u8; 16]), None);
        assert_eq!(get_image(&mut c, 1), vec![192; 4]);
    }

    #[test]
    fn a_compiled_tex_image_keeps_the_pixels_of_compile_time() {
        let mut c = ctx();
        c.new_list(1, ListMode::Compile).unwrap();
        let data: Vec<u8> = (0..16).collect();
        assert_eq!(tex_image(&mut c, args2d(2, 2), Some(&data)), None);
        let bad = TexImageArgs {
            format: None,
            ..args2d(2, 2)
        };
        assert_eq!(
            tex_image(&mut c, bad, Some(&data)),
            None,
            "errors wait for execution"
        );
        c.end_list().unwrap();
        assert!(
            read(&c.bound_texture(TextureTarget::Texture2D))
                .image(0, 0)
                .is_none(),
            "GL_COMPILE does not execute"
        );
        // The unpack state at execution does not matter: the pixels were unpacked at compile time.
        c.state
            .pixel_store
            .unpack
            .set(luz_pixel::PixelStoreParam::SkipPixels, 1)
            .unwrap();
        c.call_list(1).unwrap();
        assert_eq!(c.take_error(), Some(GlError::InvalidEnum));
        assert_eq!(get_image(&mut c, 0), data);
    }

    #[test]
    fn copy_tex_image_reads_the_framebuffer() {
        let mut c = ctx();
        c.clear_color(luz_core::Vec4::new(1.0, 0.5, 0.0, 1.0))
            .unwrap();
        c.clear(ClearMask {
            color: true,
            depth: true,
            stencil: false,
            accum: false,
        })
        .unwrap();
        c.copy_tex_image(T2, 0, Some(InternalFormat::Rgba8), [2, 2, 2, 2], 0)
            .unwrap();
        assert_eq!(c.take_error(), None);
        assert_eq!(get_image(&mut c, 0), [255u8, 128, 0, 255].repeat(4));
        c.copy_tex_image(T2, 0, Some(InternalFormat::Three), [0, 0, 2, 2], 0)
            .unwrap();
        assert_eq!(
            c.take_error(),
            Some(GlError::InvalidEnum),
            "1..4 are not CopyTexImage formats"
        );
        // CopyTexSubImage into the existing 2x2, then out of range.
        c.clear_color(luz_core::Vec4::new(0.0, 0.0, 1.0, 0.0))
            .unwrap();
        c.clear(ClearMask {
            color: true,
            depth: false,
            stencil: false,
            accum: false,
        })
        .unwrap();
        c.copy_tex_sub_image(T2, 0, [1, 1, 0], [0, 0, 1, 1])
            .unwrap();
        assert_eq!(c.take_error(), None);
        assert_eq!(&get_image(&mut c, 0)[12..16], &[0, 0, 255, 0]);
        c.copy_tex_sub_image(T2, 0, [2, 0, 0], [0, 0, 1, 1])
            .unwrap();
        assert_eq!(c.take_error(), Some(GlError::InvalidValue));
        c.copy_tex_sub_image(T2, 3, [0, 0, 0], [0, 0, 1, 1])
            .unwrap();
        assert_eq!(c.take_error(), Some(GlError::InvalidOperation));
        // Depth textures copy the depth buffer (cleared to 1).
        c.copy_tex_image(
            T2,
            0,
            Some(InternalFormat::DepthComponent24),
            [0, 0, 1, 1],
            0,
        )
        .unwrap();
        assert_eq!(c.take_error(), None);
        let mut d = [0u8; 4];
        c.get_tex_image(
            T2,
            0,
            Some(PixelFormat::DepthComponent),
            Some(PixelType::Float),
            Some(&mut d),
        )
        .unwrap();
        assert_eq!(f32::from_ne_bytes(d), 1.0);
    }

    #[test]
    fn copy_tex_sub_image_clips_to_the_framebuffer_and_luminance_reads_red() {
        let mut c = ctx();
        let data: Vec<u8> = [10u8, 20, 30, 40].repeat(4);
        assert_eq!(tex_image(&mut c, args2d(2, 2), Some(&data)), None);
        c.clear_color(luz_core::Vec4::new(1.0, 1.0, 1.0, 1.0))
            .unwrap();
        c.clear(ClearMask {
            color: true,
            depth: false,
            stencil: false,
            accum: false,
        })
        .unwrap();
        // Source (7, 7)-(9, 9) on an 8x8 framebuffer: only (7, 7) exists, it lands on texel (0, 0).
        c.copy_tex_sub_image(T2, 0, [0, 0, 0], [7, 7, 2, 2])
            .unwrap();
        assert_eq!(c.take_error(), None);
        let back = get_image(&mut c, 0);
        assert_eq!(&back[..4], &[255; 4]);
        assert_eq!(
            &back[4..],
            &data[4..],
            "texels whose source is outside keep their values"
        );
        // LUMINANCE of an RGBA image is its red, as Mesa packs it.
        let mut l = [0u8; 6];
        let (f, t) = (Some(PixelFormat::Luminance), Some(PixelType::UnsignedByte));
        assert_eq!(
            c.get_tex_image_extent(T2, 0, f, t),
            Some(6),
            "rows of 2 bytes padded to 4"
        );
        c.get_tex_image(T2, 0, f, t, Some(&mut l)).unwrap();
        assert_eq!(l, [255, 10, 0, 0, 10, 10]);
    }

    #[test]
    fn parameters_environment_and_texgen_reach_the_active_unit() {
        let mut c = ctx();
        c.active_texture(2).unwrap();
        c.tex_env(TexEnvParam::Mode, &[gl::DECAL as f32]).unwrap();
        assert_eq!(c.state.textures.units[2].env.mode, TexEnvMode::Decal);
        assert_eq!(c.state.textures.units[0].env.mode, TexEnvMode::Modulate);
        assert_eq!(
            c.tex_env(TexEnvParam::SourceRgb(0), &[(gl::TEXTURE0 + 4) as f32]),
            Err(GlError::InvalidEnum)
        );
        c.tex_env(TexEnvParam::SourceRgb(0), &[(gl::TEXTURE0 + 3) as f32])
            .unwrap();
        c.tex_gen(TexCoordName::S, TexGenParam::Mode, &[gl::SPHERE_MAP as f32])
            .unwrap();
        assert_eq!(c.state.texgen[2].s.mode, TexGenMode::SphereMap);
        // The eye plane goes through the inverse modelview: a translation by 2 in x turns
        // (1, 0, 0, 0) into (1, 0, 0, -2).
        c.load_matrix(luz_core::Mat4::translate(2.0, 0.0, 0.0))
            .unwrap();
        c.tex_gen(
            TexCoordName::T,
            TexGenParam::EyePlane,
            &[1.0, 0.0, 0.0, 0.0],
        )
        .unwrap();
        assert_eq!(
            c.state.texgen[2].t.eye_plane,
            luz_core::Vec4::new(1.0, 0.0, 0.0, -2.0)
        );
        c.bind_texture(TextureTarget::Texture2D, 5).unwrap();
        c.tex_parameter(
            TextureTarget::Texture2D,
            TexParam::MinFilter,
            &[gl::LINEAR as f32],
        )
        .unwrap();
        let unit2 = c.bound_texture(TextureTarget::Texture2D);
        assert_eq!(
            read(&unit2).params.min_filter,
            luz_texture::MinFilter::Linear
        );
        c.active_texture(0).unwrap();
        assert_eq!(
            read(&c.bound_texture(TextureTarget::Texture2D))
                .params
                .min_filter,
            luz_texture::MinFilter::NearestMipmapLinear
        );
    }
}
