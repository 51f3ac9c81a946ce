//! One texture image: a texel array of one level of one face (OpenGL 1.5 sections 3.8.1-3.8.3).
//!
//! In: RGBA f32 groups from the pixel-unpack stage (already through the pixel transfer
//! operations), one per texel, row by row, image by image, border texels included. Out: the same
//! array quantized to what the internal format stores, readable as the raw stored components
//! (for sampling and mipmap generation) or as glGetTexImage's RGBA (section 6.1.4, table 6.1).
//!
//! Storage: each texel keeps four "slots" R, G, B, A holding unsigned normalized integers of the
//! format's stored bit count (see `format.rs`), in bytes for formats of at most 8 bits and in
//! 16-bit words for wider ones. The slots hold what table 3.15 selects from the
//! incoming group: luminance and intensity come from R and live in slot R, alpha in slot A, depth
//! (one channel, 16/24/32 bits) from R. Quantization is round-to-nearest-even of v * (2^n - 1) after
//! clamping to [0, 1], as Mesa's float-to-unorm conversion does.
//!
//! Invariants: `width`, `height` and `depth` are the full sizes GL reports (border included on the
//! axes the image has: one for 1D, two for 2D and cube faces, three for 3D); the texel vector holds
//! exactly width * height * depth entries.

use crate::format::{BaseFormat, InternalFormat};
use crate::TextureTarget;
use luz_core::{GlError, GlResult};

/// Upper bound on texels in one image: a 4096x4096 2D level with border, or a 256^3 3D level with
/// border, both fit. Larger requests are GL_OUT_OF_MEMORY, never an allocation.
pub const MAX_IMAGE_TEXELS: usize = 1 << 25;

#[derive(Clone, Debug, PartialEq)]
enum Texels {
    /// Formats of at most 8 bits per component.
    Color8(Vec<[u8; 4]>),
    /// Formats of 10 to 16 bits per component.
    Color16(Vec<[u16; 4]>),
    Depth(Vec<u32>),
}

fn zeroed<T: Clone>(count: usize, zero: T) -> GlResult<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(count).map_err(|_| GlError::OutOfMemory)?;
    v.resize(count, zero);
    Ok(v)
}

/// A texel array with its internal format.
#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    /// Full width, border included (GL_TEXTURE_WIDTH).
    pub width: usize,
    /// Full height, border included on 2D and 3D images; 1 for 1D images.
    pub height: usize,
    /// Full depth, border included on 3D images; 1 otherwise.
    pub depth: usize,
    /// 0 or 1.
    pub border: usize,
    pub internal_format: InternalFormat,
    /// How many axes the image has (1, 2 or 3); the border applies to these.
    pub dims: u8,
    texels: Texels,
    /// 1 / (2^bits - 1) per slot (depth uses slot 0), 0 for slots with no bits.
    scale: [f32; 4],
}

/// Round-to-nearest-even of `v` in [0, 1] to an `bits`-bit unsigned normalized integer.
fn quantize(v: f32, bits: u8) -> u32 {
    if bits == 0 || v.is_nan() {
        return 0;
    }
    let max = ((1u64 << bits) - 1) as f64;
    (v.clamp(0.0, 1.0) as f64 * max).round_ties_even() as u32
}

/// The float a stored `bits`-bit value `k` decodes to: k * (1 / (2^bits - 1)), a multiply by
/// the reciprocal as Mesa's unpack code does.
pub(crate) fn unorm(k: u32, bits: u8) -> f32 {
    if bits > 16 {
        (k as f64 * scale_of(bits) as f64) as f32
    } else {
        k as f32 * scale_of(bits)
    }
}

fn scale_of(bits: u8) -> f32 {
    if bits == 0 {
        0.0
    } else {
        (1.0 / ((1u64 << bits) - 1) as f64) as f32
    }
}

impl TexImage {
    /// Build an image for `target` from `data` (width * height * depth RGBA groups, full sizes with
    /// border). GL_INVALID_VALUE for a border other than 0 or 1, a size smaller than twice the
    /// border, extra axes that are not 1, or a data length that does not match; GL_OUT_OF_MEMORY for
    /// more than [`MAX_IMAGE_TEXELS`] texels.
    pub fn from_rgba(
        target: TextureTarget,
        internal_format: InternalFormat,
        width: usize,
        height: usize,
        depth: usize,
        border: usize,
        data: &[[f32; 4]],
    ) -> GlResult<TexImage> {
        let dims = target.dims();
        if border > 1 {
            return Err(GlError::InvalidValue);
        }
        let sizes = [width, height, depth];
        for (axis, &size) in sizes.iter().enumerate() {
            if axis < dims as usize {
                if size < 2 * border {
                    return Err(GlError::InvalidValue);
                }
            } else if size != 1 {
                return Err(GlError::InvalidValue);
            }
        }
        let count = width
            .checked_mul(height)
            .and_then(|n| n.checked_mul(depth))
            .ok_or(GlError::OutOfMemory)?;
        if count > MAX_IMAGE_TEXELS {
            return Err(GlError::OutOfMemory);
        }
        if data.len() != count {
            return Err(GlError::InvalidValue);
        }
        let mut img = TexImage::blank(internal_format, dims, width, height, depth, border)?;
        img.store_range(0, data);
        Ok(img)
    }

    /// [`TexImage::from_rgba`] for depth values (glTexImage with format DEPTH_COMPONENT): each
    /// value becomes a group (D, 0, 0, 0). GL_INVALID_OPERATION when `internal_format` is not a
    /// depth format (section 3.8.1).
    pub fn from_depth(
        target: TextureTarget,
        internal_format: InternalFormat,
        width: usize,
        height: usize,
        depth: usize,
        border: usize,
        data: &[f32],
    ) -> GlResult<TexImage> {
        if internal_format.base_format() != BaseFormat::DepthComponent {
            return Err(GlError::InvalidOperation);
        }
        if data.len() > MAX_IMAGE_TEXELS {
            return Err(GlError::OutOfMemory);
        }
        let groups: Vec<[f32; 4]> = data.iter().map(|&d| [d, 0.0, 0.0, 0.0]).collect();
        TexImage::from_rgba(target, internal_format, width, height, depth, border, &groups)
    }

    /// [`TexImage::from_rgba`] for groups of 8-bit unsigned normalized components (UNSIGNED_BYTE
    /// client data expanded to RGBA): the same image, without the float round trip. `None` when the
    /// format stores some slot in other than 8 or 0 bits, or is a depth format (the caller then
    /// converts to floats).
    pub fn from_rgba8(
        target: TextureTarget,
        internal_format: InternalFormat,
        width: usize,
        height: usize,
        depth: usize,
        border: usize,
        data: &[[u8; 4]],
    ) -> Option<GlResult<TexImage>> {
        let bits = internal_format.storage_bits();
        if internal_format.base_format() == BaseFormat::DepthComponent || bits.iter().any(|&b| b != 0 && b != 8) {
            return None;
        }
        Some((|| {
            if border > 1 {
                return Err(GlError::InvalidValue);
            }
            let dims = target.dims() as usize;
            let sizes = [width, height, depth];
            if sizes.iter().enumerate().any(|(axis, &n)| if axis < dims { n < 2 * border } else { n != 1 }) {
                return Err(GlError::InvalidValue);
            }
            let count = width.checked_mul(height).and_then(|n| n.checked_mul(depth)).ok_or(GlError::OutOfMemory)?;
            if count > MAX_IMAGE_TEXELS {
                return Err(GlError::OutOfMemory);
            }
            if data.len() != count {
                return Err(GlError::InvalidValue);
            }
            let mut img = TexImage::blank(internal_format, target.dims(), width, height, depth, border)?;
            let keep = bits.map(|b| if b == 8 { 0xffu8 } else { 0 });
            if let Texels::Color8(v) = &mut img.texels {
                for (dst, src) in v.iter_mut().zip(data) {
                    *dst = [src[0] & keep[0], src[1] & keep[1], src[2] & keep[2], src[3] & keep[3]];
                }
            }
            Ok(img)
        })())
    }

    /// An image of the given shape with every texel zero (the caller has validated the shape
    /// against the target's limits). More than [`MAX_IMAGE_TEXELS`] texels, or a product of the
    /// sizes that overflows, is GL_OUT_OF_MEMORY and allocates nothing.
    pub fn blank(
        internal_format: InternalFormat,
        dims: u8,
        width: usize,
        height: usize,
        depth: usize,
        border: usize,
    ) -> GlResult<TexImage> {
        let count = width
            .checked_mul(height)
            .and_then(|n| n.checked_mul(depth))
            .filter(|&n| n <= MAX_IMAGE_TEXELS)
            .ok_or(GlError::OutOfMemory)?;
        let depth_bits = internal_format.depth_bits();
        let b = internal_format.storage_bits();
        let (texels, scale) = if internal_format.base_format() == BaseFormat::DepthComponent {
            (Texels::Depth(zeroed(count, 0u32)?), [scale_of(depth_bits), 0.0, 0.0, 0.0])
        } else if b.iter().all(|&n| n <= 8) {
            (Texels::Color8(zeroed(count, [0u8; 4])?), b.map(scale_of))
        } else {
            (Texels::Color16(zeroed(count, [0u16; 4])?), b.map(scale_of))
        };
        Ok(TexImage { width, height, depth, border, internal_format, dims, texels, scale })
    }

    /// Quantize `data` (raw slot values) into consecutive texels starting at `start`.
    fn store_range(&mut self, start: usize, data: &[[f32; 4]]) {
        let bits = self.internal_format.storage_bits();
        let depth_bits = self.internal_format.depth_bits();
        match &mut self.texels {
            Texels::Color8(v) => {
                for (dst, src) in v[start..start + data.len()].iter_mut().zip(data) {
                    *dst = std::array::from_fn(|c| quantize(src[c], bits[c]) as u8);
                }
            }
            Texels::Color16(v) => {
                for (dst, src) in v[start..start + data.len()].iter_mut().zip(data) {
                    *dst = std::array::from_fn(|c| quantize(src[c], bits[c]) as u16);
                }
            }
            Texels::Depth(v) => {
                for (dst, src) in v[start..start + data.len()].iter_mut().zip(data) {
                    *dst = quantize(src[0], depth_bits);
                }
            }
        }
    }

    /// Store one texel's raw slot values at array index `index`.
    pub(crate) fn store(&mut self, index: usize, raw: [f32; 4]) {
        self.store_range(index, &[raw]);
    }

    /// The base internal format.
    pub fn base_format(&self) -> BaseFormat {
        self.internal_format.base_format()
    }

    /// Width without border (w_s of section 3.8.1).
    pub fn inner_width(&self) -> usize {
        self.width - 2 * self.border
    }
    /// Height without border (h_s); 1 for 1D images.
    pub fn inner_height(&self) -> usize {
        if self.dims >= 2 { self.height - 2 * self.border } else { self.height }
    }
    /// Depth without border (d_s); 1 for 1D and 2D images.
    pub fn inner_depth(&self) -> usize {
        if self.dims >= 3 { self.depth - 2 * self.border } else { self.depth }
    }
    /// Border on the t axis (0 for 1D images).
    pub(crate) fn border_t(&self) -> usize {
        if self.dims >= 2 { self.border } else { 0 }
    }
    /// Border on the r axis (0 for 1D and 2D images).
    pub(crate) fn border_r(&self) -> usize {
        if self.dims >= 3 { self.border } else { 0 }
    }

    /// The raw stored slots of the texel at array index `index` (border included), as
    /// floats in [0, 1]. Depth images give (D, 0, 0, 0).
    #[inline]
    pub(crate) fn raw(&self, index: usize) -> [f32; 4] {
        match &self.texels {
            Texels::Color8(v) => {
                let t = v[index];
                [
                    t[0] as f32 * self.scale[0],
                    t[1] as f32 * self.scale[1],
                    t[2] as f32 * self.scale[2],
                    t[3] as f32 * self.scale[3],
                ]
            }
            Texels::Color16(v) => {
                let t = v[index];
                [
                    t[0] as f32 * self.scale[0],
                    t[1] as f32 * self.scale[1],
                    t[2] as f32 * self.scale[2],
                    t[3] as f32 * self.scale[3],
                ]
            }
            Texels::Depth(v) => [unorm(v[index], self.internal_format.depth_bits()), 0.0, 0.0, 0.0],
        }
    }

    /// The texel array when the image stores bytes (formats of at most 8 bits per component),
    /// row by row, image by image, border included; decode slot c of a texel as
    /// `byte as f32 * slot_scales()[c]`, exactly as [`TexImage::raw`] does.
    pub(crate) fn texels8(&self) -> Option<&[[u8; 4]]> {
        match &self.texels {
            Texels::Color8(v) => Some(v),
            _ => None,
        }
    }

    /// 1 / (2^bits - 1) per slot, 0 for slots the format does not store.
    pub(crate) fn slot_scales(&self) -> [f32; 4] {
        self.scale
    }

    /// The raw slots at array coordinates (x, y, z), each within the full size.
    #[inline]
    pub(crate) fn raw_at(&self, x: usize, y: usize, z: usize) -> [f32; 4] {
        self.raw((z * self.height + y) * self.width + x)
    }

    /// The whole image as glGetTexImage sees it with format RGBA (table 6.1): luminance and
    /// intensity come back in R with G = B = 0, missing colour components are 0, missing alpha 1.
    /// Depth images give (D, 0, 0, 1). The vector (16 bytes a texel, up to 512 MiB for an image
    /// of [`MAX_IMAGE_TEXELS`]) is reserved fallibly: GL_OUT_OF_MEMORY when it cannot be had.
    pub fn to_rgba(&self) -> GlResult<Vec<[f32; 4]>> {
        let base = self.base_format();
        // The texel vector holds exactly this many entries, so the product does not overflow.
        let count = self.width * self.height * self.depth;
        let mut out = Vec::new();
        out.try_reserve_exact(count).map_err(|_| GlError::OutOfMemory)?;
        out.extend((0..count).map(|i| {
            let [r, g, b, a] = self.raw(i);
            match base {
                BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
                BaseFormat::Luminance | BaseFormat::Intensity | BaseFormat::DepthComponent => {
                    [r, 0.0, 0.0, 1.0]
                }
                BaseFormat::LuminanceAlpha => [r, 0.0, 0.0, a],
                BaseFormat::Rgb => [r, g, b, 1.0],
                BaseFormat::Rgba => [r, g, b, a],
            }
        }));
        Ok(out)
    }

    /// Replace a region (glTexSubImage, section 3.8.2). Offsets are GL's: relative to the first
    /// non-border texel, so -border is the lowest legal offset. GL_INVALID_VALUE when the region
    /// leaves the image or `data` is not w * h * d groups; the image is unchanged on error.
    #[allow(clippy::too_many_arguments)]
    pub fn sub_image(
        &mut self,
        x: i64,
        y: i64,
        z: i64,
        w: usize,
        h: usize,
        d: usize,
        data: &[[f32; 4]],
    ) -> GlResult {
        let borders = [self.border, self.border_t(), self.border_r()];
        let sizes = [self.width, self.height, self.depth];
        let offsets = [x, y, z];
        let extents = [w, h, d];
        let mut origin = [0usize; 3];
        for axis in 0..3 {
            let b = borders[axis] as i64;
            let lo = offsets[axis];
            let hi = lo.checked_add(extents[axis] as i64).ok_or(GlError::InvalidValue)?;
            if lo < -b || hi > sizes[axis] as i64 - b {
                return Err(GlError::InvalidValue);
            }
            origin[axis] = (lo + b) as usize;
        }
        // Every extent fits inside the image, so the product cannot overflow.
        if data.len() != w * h * d {
            return Err(GlError::InvalidValue);
        }
        for k in 0..d {
            for j in 0..h {
                let row = (k * h + j) * w;
                let start = ((origin[2] + k) * self.height + origin[1] + j) * self.width + origin[0];
                self.store_range(start, &data[row..row + w]);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(ifmt: InternalFormat, rgba: [f32; 4]) -> [f32; 4] {
        TexImage::from_rgba(TextureTarget::Texture2D, ifmt, 1, 1, 1, 0, &[rgba]).unwrap().to_rgba().unwrap()[0]
    }

    #[test]
    fn blank_refuses_overflowing_and_oversized_shapes() {
        let f = InternalFormat::Rgba;
        assert_eq!(TexImage::blank(f, 3, usize::MAX, 2, 2, 0).err(), Some(GlError::OutOfMemory));
        assert_eq!(TexImage::blank(f, 3, 1 << 40, 1 << 40, 1 << 40, 0).err(), Some(GlError::OutOfMemory));
        assert_eq!(TexImage::blank(f, 2, MAX_IMAGE_TEXELS + 1, 1, 1, 0).err(), Some(GlError::OutOfMemory));
        let img = TexImage::blank(f, 2, 4, 2, 1, 0).unwrap();
        assert_eq!(img.to_rgba().unwrap().len(), 8);
    }

    #[test]
    fn rgba8_groups_store_what_floats_store() {
        let groups: Vec<[u8; 4]> = (0..12u8).map(|i| [i * 20, 255 - i * 7, i * 3, 128 + i]).collect();
        let floats: Vec<[f32; 4]> = groups.iter().map(|g| g.map(|c| c as f32 / 255.0)).collect();
        let t2 = TextureTarget::Texture2D;
        for ifmt in [InternalFormat::Rgba8, InternalFormat::Rgb, InternalFormat::Luminance, InternalFormat::Two, InternalFormat::Alpha8] {
            let a = TexImage::from_rgba8(t2, ifmt, 4, 3, 1, 0, &groups).unwrap().unwrap();
            let b = TexImage::from_rgba(t2, ifmt, 4, 3, 1, 0, &floats).unwrap();
            assert_eq!(a, b, "{ifmt:?}");
        }
        assert!(TexImage::from_rgba8(t2, InternalFormat::Rgb5, 4, 3, 1, 0, &groups).is_none());
        assert_eq!(TexImage::from_rgba8(t2, InternalFormat::Rgba8, 4, 2, 1, 0, &groups), Some(Err(GlError::InvalidValue)));
        assert_eq!(TexImage::from_rgba8(t2, InternalFormat::Rgba8, 4, 3, 1, 2, &groups), Some(Err(GlError::InvalidValue)));
    }

    #[test]
    fn rgb5_stores_five_bits() {
        let t = one(InternalFormat::Rgb5, [0.5, 1.0, 0.1, 0.3]);
        assert_eq!(t, [unorm(16, 5), 1.0, unorm(3, 5), 1.0]);
        assert!((t[0] - 16.0 / 31.0).abs() < 1e-7);
    }

    #[test]
    fn quantization_per_format() {
        assert_eq!(one(InternalFormat::Rgba4, [0.5, 0.2, 0.0, 1.0]), [unorm(8, 4), unorm(3, 4), 0.0, 1.0]);
        assert_eq!(one(InternalFormat::Rgb5A1, [0.0, 0.0, 0.0, 0.49]), [0.0, 0.0, 0.0, 0.0]);
        assert_eq!(one(InternalFormat::Rgb5A1, [0.0, 0.0, 0.0, 0.51]), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(one(InternalFormat::R3G3B2, [0.5, 0.5, 0.5, 0.0]), [unorm(4, 3), unorm(4, 3), unorm(2, 2), 1.0]);
        assert_eq!(one(InternalFormat::Rgba8, [0.5, 2.0, -1.0, 0.25]), [unorm(128, 8), 1.0, 0.0, unorm(64, 8)]);
        // 0.5 * 65535 = 32767.5 rounds to even.
        assert_eq!(one(InternalFormat::Rgba16, [0.5, 0.0, 0.0, 0.0])[0], unorm(32768, 16));
        assert_eq!(one(InternalFormat::DepthComponent24, [0.5, 0.0, 0.0, 0.0])[0], unorm(8388608, 24));
    }

    #[test]
    fn base_formats_select_components() {
        let c = [0.2, 0.4, 0.6, 0.8];
        let q = |v: f32| unorm((v * 255.0f32).round() as u32, 8);
        assert_eq!(one(InternalFormat::Alpha, c), [0.0, 0.0, 0.0, q(0.8)]);
        assert_eq!(one(InternalFormat::Luminance, c), [q(0.2), 0.0, 0.0, 1.0]);
        assert_eq!(one(InternalFormat::LuminanceAlpha, c), [q(0.2), 0.0, 0.0, q(0.8)]);
        assert_eq!(one(InternalFormat::Intensity, c), [q(0.2), 0.0, 0.0, 1.0]);
        assert_eq!(one(InternalFormat::Rgb, c), [q(0.2), q(0.4), q(0.6), 1.0]);
        assert_eq!(one(InternalFormat::DepthComponent16, c), [unorm(13107, 16), 0.0, 0.0, 1.0]);
    }

    #[test]
    fn depth_images() {
        let t2 = TextureTarget::Texture2D;
        let img = TexImage::from_depth(t2, InternalFormat::DepthComponent24, 2, 1, 1, 0, &[0.5, 1.0]).unwrap();
        assert_eq!(img.to_rgba().unwrap(), vec![[unorm(8388608, 24), 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 1.0]]);
        let d32 = TexImage::from_depth(t2, InternalFormat::DepthComponent32, 1, 1, 1, 0, &[0.25]).unwrap();
        assert_eq!(d32.to_rgba().unwrap()[0][0], 0.25);
        assert_eq!(
            TexImage::from_depth(t2, InternalFormat::Rgba, 1, 1, 1, 0, &[0.5]),
            Err(GlError::InvalidOperation)
        );
    }

    #[test]
    fn shape_errors() {
        let t2 = TextureTarget::Texture2D;
        let f = InternalFormat::Rgba;
        assert_eq!(TexImage::from_rgba(t2, f, 1, 1, 1, 2, &[[0.0; 4]]), Err(GlError::InvalidValue));
        assert_eq!(TexImage::from_rgba(t2, f, 1, 1, 1, 1, &[[0.0; 4]]), Err(GlError::InvalidValue));
        assert_eq!(TexImage::from_rgba(t2, f, 2, 1, 1, 0, &[[0.0; 4]]), Err(GlError::InvalidValue));
        assert_eq!(TexImage::from_rgba(t2, f, 1, 1, 2, 0, &[[0.0; 4]; 2]), Err(GlError::InvalidValue));
        assert_eq!(
            TexImage::from_rgba(t2, f, usize::MAX, 2, 1, 0, &[]),
            Err(GlError::OutOfMemory)
        );
        assert_eq!(TexImage::from_rgba(t2, f, 8192, 8192, 1, 0, &[]), Err(GlError::OutOfMemory));
        // A 1D image with border: the border is on s only.
        let img = TexImage::from_rgba(TextureTarget::Texture1D, f, 4, 1, 1, 1, &[[0.0; 4]; 4]).unwrap();
        assert_eq!((img.inner_width(), img.inner_height()), (2, 1));
        // Zero-sized images are legal.
        assert!(TexImage::from_rgba(t2, f, 0, 0, 1, 0, &[]).is_ok());
    }

    #[test]
    fn sub_image_bounds_and_placement() {
        let t2 = TextureTarget::Texture2D;
        let mut img = TexImage::from_rgba(t2, InternalFormat::Luminance, 4, 4, 1, 1, &[[0.0; 4]; 16]).unwrap();
        // Inner 2x2, so offsets run from -1 to 2.
        assert_eq!(img.sub_image(-2, 0, 0, 1, 1, 1, &[[1.0; 4]]), Err(GlError::InvalidValue));
        assert_eq!(img.sub_image(2, 0, 0, 2, 1, 1, &[[1.0; 4]; 2]), Err(GlError::InvalidValue));
        assert_eq!(img.sub_image(0, 0, 1, 1, 1, 1, &[[1.0; 4]]), Err(GlError::InvalidValue));
        assert_eq!(img.sub_image(0, 0, 0, 2, 1, 1, &[[1.0; 4]]), Err(GlError::InvalidValue));
        assert_eq!(img.to_rgba().unwrap(), vec![[0.0, 0.0, 0.0, 1.0]; 16]);
        img.sub_image(-1, 1, 0, 2, 1, 1, &[[1.0; 4], [0.2; 4]]).unwrap();
        let out = img.to_rgba().unwrap();
        // Full-array row 2, columns 0 and 1.
        assert_eq!(out[8][0], 1.0);
        assert_eq!(out[9][0], unorm(51, 8));
        assert_eq!(out.iter().filter(|t| t[0] != 0.0).count(), 2);
    }
}
