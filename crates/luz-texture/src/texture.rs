//! Texture objects: their images per face and level, completeness, level queries and automatic
//! mipmap generation (OpenGL 1.5 sections 3.8.1, 3.8.8, 3.8.10, 3.8.11; state tables 6.16-6.17).
//!
//! In: validated [`TexImage`]s for (face, level) slots, sampler parameters. Out: whether the
//! texture is complete, what glGetTexLevelParameter reports, and generated mipmap levels.
//!
//! Invariants: a 1D/2D/3D texture has one face, a cube map six, each with `target.max_levels()`
//! level slots; every stored image has the target's dimensionality and fits its level's limit.

use crate::format::BaseFormat;
use crate::image::TexImage;
use crate::params::{DepthTextureMode, SamplerParams, TexParam};
use crate::target::{CubeFace, TextureTarget};
use luz_core::{gl, GlError, GlResult};

/// glGetTexLevelParameter names (table 6.17).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TexLevelParam {
    Width,
    Height,
    Depth,
    Border,
    /// GL_TEXTURE_INTERNAL_FORMAT, the same token as GL_TEXTURE_COMPONENTS.
    InternalFormat,
    RedSize,
    GreenSize,
    BlueSize,
    AlphaSize,
    LuminanceSize,
    IntensitySize,
    DepthSize,
    /// GL_TEXTURE_STENCIL_SIZE (GL 3.0, EXT_packed_depth_stencil): Mesa answers it in every
    /// context, and no luz texture format has stencil bits, so it is always 0.
    StencilSize,
    Compressed,
}

impl TexLevelParam {
    pub fn from_gl(e: u32) -> Option<TexLevelParam> {
        Some(match e {
            gl::TEXTURE_WIDTH => TexLevelParam::Width,
            gl::TEXTURE_HEIGHT => TexLevelParam::Height,
            gl::TEXTURE_DEPTH => TexLevelParam::Depth,
            gl::TEXTURE_BORDER => TexLevelParam::Border,
            gl::TEXTURE_INTERNAL_FORMAT => TexLevelParam::InternalFormat,
            gl::TEXTURE_RED_SIZE => TexLevelParam::RedSize,
            gl::TEXTURE_GREEN_SIZE => TexLevelParam::GreenSize,
            gl::TEXTURE_BLUE_SIZE => TexLevelParam::BlueSize,
            gl::TEXTURE_ALPHA_SIZE => TexLevelParam::AlphaSize,
            gl::TEXTURE_LUMINANCE_SIZE => TexLevelParam::LuminanceSize,
            gl::TEXTURE_INTENSITY_SIZE => TexLevelParam::IntensitySize,
            gl::TEXTURE_DEPTH_SIZE => TexLevelParam::DepthSize,
            gl::TEXTURE_STENCIL_SIZE => TexLevelParam::StencilSize,
            gl::TEXTURE_COMPRESSED => TexLevelParam::Compressed,
            _ => return None,
        })
    }
}

/// Whether an image of inner size (w, h, d) (border excluded) may be specified at `level` of
/// `target` (section 3.8.1): GL_INVALID_VALUE for a level outside 0..log2(max size), an inner
/// size above (max size >> level) on the target's axes (Mesa's per-level limit), or a cube face
/// that is not square. Non-power-of-two sizes are allowed. This is also the test for the proxy
/// targets (a proxy whose image fails it reports zero sizes).
pub fn check_image_size(target: TextureTarget, level: usize, w: usize, h: usize, d: usize) -> GlResult {
    if level >= target.max_levels() {
        return Err(GlError::InvalidValue);
    }
    let limit = target.max_size() >> level;
    let inner = [w, h, d];
    if inner.iter().take(target.dims() as usize).any(|&n| n > limit) {
        return Err(GlError::InvalidValue);
    }
    if target == TextureTarget::CubeMap && w != h {
        return Err(GlError::InvalidValue);
    }
    Ok(())
}

/// A texture object.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    pub target: TextureTarget,
    pub params: SamplerParams,
    /// `faces[face][level]`.
    faces: Vec<Vec<Option<TexImage>>>,
}

/// Inner size of a level `steps` below a base size: max(1, floor(n / 2^steps)) (section 3.8.8).
fn minified(n: usize, steps: usize) -> usize {
    if steps >= usize::BITS as usize { 1 } else { (n >> steps).max(1) }
}

impl Texture {
    /// A texture object with no images and the default parameters.
    pub fn new(target: TextureTarget) -> Texture {
        let levels = target.max_levels();
        Texture {
            target,
            params: SamplerParams::default(),
            faces: (0..target.faces()).map(|_| vec![None; levels]).collect(),
        }
    }

    /// The face slot a (target, face) pair names: a cube map needs a face, other targets none.
    fn face_index(&self, face: Option<CubeFace>) -> GlResult<usize> {
        match (self.target, face) {
            (TextureTarget::CubeMap, Some(f)) => Ok(f.index()),
            (TextureTarget::CubeMap, None) | (_, Some(_)) => Err(GlError::InvalidEnum),
            (_, None) => Ok(0),
        }
    }

    /// The image at (face, level), if one was specified. Face index 0..6 (0 for non-cube).
    pub fn image(&self, face: usize, level: usize) -> Option<&TexImage> {
        self.faces.get(face)?.get(level)?.as_ref()
    }

    /// glTexParameter on this object (see [`SamplerParams::set`]).
    pub fn parameter(&mut self, pname: TexParam, params: &[f32]) -> GlResult {
        self.params.set(pname, params)
    }

    /// glGetTexParameter on this object.
    pub fn get_parameter(&self, pname: TexParam) -> ([f32; 4], usize) {
        self.params.get(pname)
    }

    /// glTexImage: store `img` at (face, level). GL_INVALID_ENUM when `face` does not fit the
    /// target; GL_INVALID_VALUE for an image of the wrong dimensionality or one that fails
    /// [`check_image_size`]; GL_INVALID_OPERATION for a depth image on a 3D or cube-map texture. With GL_GENERATE_MIPMAP set, a
    /// new base level image regenerates the levels above it (section 3.8.8).
    pub fn set_image(&mut self, face: Option<CubeFace>, level: usize, img: TexImage) -> GlResult {
        let f = self.face_index(face)?;
        if img.dims != self.target.dims() {
            return Err(GlError::InvalidValue);
        }
        // Depth textures are 1D or 2D only in GL 1.5 (section 3.8.1).
        if img.base_format() == BaseFormat::DepthComponent
            && matches!(self.target, TextureTarget::Texture3D | TextureTarget::CubeMap)
        {
            return Err(GlError::InvalidOperation);
        }
        check_image_size(self.target, level, img.inner_width(), img.inner_height(), img.inner_depth())?;
        self.faces[f][level] = Some(img);
        self.after_change(f, level)
    }

    /// glTexSubImage on the image at (face, level): GL_INVALID_OPERATION when no image is there,
    /// otherwise as [`TexImage::sub_image`].
    #[allow(clippy::too_many_arguments)]
    pub fn sub_image(
        &mut self,
        face: Option<CubeFace>,
        level: usize,
        offset: [i64; 3],
        size: [usize; 3],
        data: &[[f32; 4]],
    ) -> GlResult {
        let f = self.face_index(face)?;
        if level >= self.target.max_levels() {
            return Err(GlError::InvalidValue);
        }
        let img = self.faces[f][level].as_mut().ok_or(GlError::InvalidOperation)?;
        img.sub_image(offset[0], offset[1], offset[2], size[0], size[1], size[2], data)?;
        self.after_change(f, level)
    }

    fn after_change(&mut self, face: usize, level: usize) -> GlResult {
        if self.params.generate_mipmap && level == self.params.base_level as usize {
            self.generate_face_mipmaps(face, level)?;
        }
        Ok(())
    }

    /// glGetTexLevelParameter. GL_INVALID_VALUE for a level outside the target's range,
    /// GL_INVALID_ENUM for a face that does not fit the target. An unspecified image reports 0,
    /// except GL_TEXTURE_INTERNAL_FORMAT which reports 1 (table 6.17's initial value).
    pub fn get_level_parameter(
        &self,
        face: Option<CubeFace>,
        level: usize,
        pname: TexLevelParam,
    ) -> GlResult<i32> {
        let f = self.face_index(face)?;
        if level >= self.target.max_levels() {
            return Err(GlError::InvalidValue);
        }
        let Some(img) = &self.faces[f][level] else {
            return Ok(if pname == TexLevelParam::InternalFormat { 1 } else { 0 });
        };
        let s = img.internal_format.component_sizes();
        Ok(match pname {
            TexLevelParam::Width => img.width as i32,
            TexLevelParam::Height => img.height as i32,
            TexLevelParam::Depth => img.depth as i32,
            TexLevelParam::Border => img.border as i32,
            TexLevelParam::InternalFormat => img.internal_format.to_gl() as i32,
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

    /// The base level image of face 0 (every face for a complete cube map has the same shape).
    pub fn base_image(&self) -> Option<&TexImage> {
        self.image(0, self.params.base_level as usize)
    }

    /// The base format the texture environment sees (section 3.8.13): the base level's base
    /// format, with depth textures mapped through GL_DEPTH_TEXTURE_MODE.
    pub fn env_base_format(&self) -> Option<BaseFormat> {
        let base = self.base_image()?.base_format();
        Some(match base {
            BaseFormat::DepthComponent => match self.params.depth_texture_mode {
                DepthTextureMode::Luminance => BaseFormat::Luminance,
                DepthTextureMode::Intensity => BaseFormat::Intensity,
                DepthTextureMode::Alpha => BaseFormat::Alpha,
            },
            b => b,
        })
    }

    /// The highest level the mipmap chain reaches: q = min(p, level_max) with
    /// p = floor(log2(max inner size of the base level)) + level_base (section 3.8.8).
    pub fn last_level(&self) -> Option<usize> {
        let img = self.base_image()?;
        let base = self.params.base_level as usize;
        let dims = self.target.dims() as usize;
        let max_dim = [img.inner_width(), img.inner_height(), img.inner_depth()][..dims]
            .iter()
            .copied()
            .max()
            .unwrap_or(1)
            .max(1);
        let p = max_dim.ilog2() as usize + base;
        Some(p.min(self.params.max_level as usize))
    }

    /// Whether one face is mipmap complete (section 3.8.10).
    fn face_mipmap_complete(&self, face: usize, q: usize) -> bool {
        let base = self.params.base_level as usize;
        let Some(b) = self.image(face, base) else { return false };
        let inner = [b.inner_width(), b.inner_height(), b.inner_depth()];
        (base..=q).all(|level| {
            let Some(img) = self.image(face, level) else { return false };
            let steps = level - base;
            let dims_ok = [img.inner_width(), img.inner_height(), img.inner_depth()]
                .iter()
                .zip(inner)
                .enumerate()
                .all(|(axis, (&n, n0))| {
                    if axis < self.target.dims() as usize { n == minified(n0, steps) } else { n == 1 }
                });
            dims_ok && img.internal_format == b.internal_format && img.border == b.border
        })
    }

    /// Texture completeness (section 3.8.10): the base level exists with nonzero inner size; a cube
    /// map's six base images are square, equal in size, format and border; when the minification
    /// filter uses mipmaps, level_base <= level_max and every level up to q exists with halved
    /// sizes and the base's format and border, on every face.
    pub fn is_complete(&self) -> bool {
        let base = self.params.base_level as usize;
        let Some(b) = self.image(0, base) else { return false };
        if b.inner_width() == 0 || b.inner_height() == 0 || b.inner_depth() == 0 {
            return false;
        }
        if self.target == TextureTarget::CubeMap {
            let same = (0..6).all(|f| {
                self.image(f, base).is_some_and(|img| {
                    img.width == b.width
                        && img.height == b.height
                        && img.width == img.height
                        && img.internal_format == b.internal_format
                        && img.border == b.border
                })
            });
            if !same {
                return false;
            }
        }
        if !self.params.min_filter.is_mipmap() {
            return true;
        }
        if self.params.base_level > self.params.max_level {
            return false;
        }
        let Some(q) = self.last_level() else { return false };
        (0..self.target.faces()).all(|f| self.face_mipmap_complete(f, q))
    }

    /// GL_GENERATE_MIPMAP (section 3.8.8): derive levels base_level+1 ..= q of `face` from
    /// `base_level`, each by a 2x2(x2) box filter of the level below it, computed on the stored
    /// values and rounded to the format (Mesa's box filter; for odd sizes the last row or column
    /// is dropped, as Mesa's software path does). Border texels are filtered along the edge.
    /// Nothing happens when the base level image is missing.
    pub fn generate_mipmaps(&mut self, face: Option<CubeFace>, base_level: usize) -> GlResult {
        let f = self.face_index(face)?;
        if base_level >= self.target.max_levels() {
            return Err(GlError::InvalidValue);
        }
        self.generate_face_mipmaps(f, base_level)
    }

    fn generate_face_mipmaps(&mut self, face: usize, base_level: usize) -> GlResult {
        let Some(base) = self.image(face, base_level) else { return Ok(()) };
        let dims = self.target.dims() as usize;
        let inner = &[base.inner_width(), base.inner_height(), base.inner_depth()][..dims];
        // An empty base level has nothing to filter.
        if inner.contains(&0) {
            return Ok(());
        }
        let max_dim = inner.iter().copied().max().unwrap_or(1);
        let p = max_dim.ilog2() as usize + base_level;
        let q = p.min(self.params.max_level as usize).min(self.target.max_levels() - 1);
        for level in base_level + 1..=q {
            let src = self.faces[face][level - 1].as_ref().expect("previous level was just made");
            let dst = downsample(src)?;
            self.faces[face][level] = Some(dst);
        }
        Ok(())
    }
}

/// For a destination array index on one axis, the two source array indices it averages.
fn source_pair(a: usize, border: usize, n_src: usize, n_dst: usize) -> [usize; 2] {
    let i = a as i64 - border as i64;
    let b = border as i64;
    let pair = if i < 0 {
        [-1, -1]
    } else if i >= n_dst as i64 {
        [n_src as i64, n_src as i64]
    } else if n_src == n_dst {
        [i, i]
    } else {
        [2 * i, 2 * i + 1]
    };
    [(pair[0] + b) as usize, (pair[1] + b) as usize]
}

/// One level of the box filter.
fn downsample(src: &TexImage) -> GlResult<TexImage> {
    let dims = src.dims as usize;
    let inner_src = [src.inner_width(), src.inner_height(), src.inner_depth()];
    let borders = [src.border, src.border_t(), src.border_r()];
    let mut inner_dst = [1usize; 3];
    let mut full_dst = [1usize; 3];
    for axis in 0..3 {
        if axis < dims {
            inner_dst[axis] = (inner_src[axis] / 2).max(1);
            full_dst[axis] = inner_dst[axis] + 2 * borders[axis];
        }
    }
    let mut dst = TexImage::blank(src.internal_format, src.dims, full_dst[0], full_dst[1], full_dst[2], src.border)?;
    let mut index = 0;
    for z in 0..full_dst[2] {
        let zs = if dims >= 3 { source_pair(z, borders[2], inner_src[2], inner_dst[2]) } else { [0, 0] };
        for y in 0..full_dst[1] {
            let ys = if dims >= 2 { source_pair(y, borders[1], inner_src[1], inner_dst[1]) } else { [0, 0] };
            for x in 0..full_dst[0] {
                let xs = source_pair(x, borders[0], inner_src[0], inner_dst[0]);
                let mut sum = [0.0f32; 4];
                for &zz in &zs {
                    for &yy in &ys {
                        for &xx in &xs {
                            let t = src.raw_at(xx, yy, zz);
                            for c in 0..4 {
                                sum[c] += t[c];
                            }
                        }
                    }
                }
                dst.store(index, sum.map(|v| v * 0.125));
                index += 1;
            }
        }
    }
    Ok(dst)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::InternalFormat;
    use crate::image::unorm;
    use crate::params::MinFilter;

    fn img(target: TextureTarget, ifmt: InternalFormat, w: usize, h: usize, v: f32) -> TexImage {
        TexImage::from_rgba(target, ifmt, w, h, 1, 0, &vec![[v; 4]; w * h]).unwrap()
    }

    fn full_2d(w: usize, h: usize) -> Texture {
        let mut t = Texture::new(TextureTarget::Texture2D);
        let (mut w, mut h, mut level) = (w, h, 0);
        loop {
            t.set_image(None, level, img(TextureTarget::Texture2D, InternalFormat::Rgba, w, h, 0.5)).unwrap();
            if w == 1 && h == 1 {
                break;
            }
            w = (w / 2).max(1);
            h = (h / 2).max(1);
            level += 1;
        }
        t
    }

    #[test]
    fn completeness_of_mipmaps() {
        let mut t = full_2d(8, 2);
        assert!(t.is_complete());
        assert_eq!(t.last_level(), Some(3));
        // Missing level.
        let mut u = t.clone();
        u.faces[0][2] = None;
        assert!(!u.is_complete());
        // ... which does not matter without mipmaps.
        u.params.min_filter = MinFilter::Linear;
        assert!(u.is_complete());
        // ... nor above max_level.
        u.params.min_filter = MinFilter::LinearMipmapLinear;
        u.params.max_level = 1;
        assert!(u.is_complete());
        // Mismatched format.
        t.set_image(None, 1, img(TextureTarget::Texture2D, InternalFormat::Rgb, 4, 1, 0.5)).unwrap();
        assert!(!t.is_complete());
        // Wrong size.
        t.set_image(None, 1, img(TextureTarget::Texture2D, InternalFormat::Rgba, 4, 2, 0.5)).unwrap();
        assert!(!t.is_complete());
        // base_level > max_level.
        let mut v = full_2d(4, 4);
        v.params.base_level = 2;
        v.params.max_level = 1;
        assert!(!v.is_complete());
        v.params.max_level = 2;
        assert!(v.is_complete());
        // Nothing at all, or a zero-sized base level.
        let mut e = Texture::new(TextureTarget::Texture2D);
        assert!(!e.is_complete());
        e.params.min_filter = MinFilter::Nearest;
        e.set_image(None, 0, img(TextureTarget::Texture2D, InternalFormat::Rgba, 0, 0, 0.0)).unwrap();
        assert!(!e.is_complete());
    }

    #[test]
    fn cube_completeness() {
        let mut t = Texture::new(TextureTarget::CubeMap);
        t.params.min_filter = MinFilter::Linear;
        let face = |w: usize, f: InternalFormat| img(TextureTarget::CubeMap, f, w, w, 0.0);
        for f in CubeFace::ALL {
            t.set_image(Some(f), 0, face(4, InternalFormat::Rgb)).unwrap();
        }
        assert!(t.is_complete());
        // Not square: refused outright.
        let r = t.set_image(Some(CubeFace::PositiveY), 0, img(TextureTarget::CubeMap, InternalFormat::Rgb, 4, 2, 0.0));
        assert_eq!(r, Err(GlError::InvalidValue));
        // Faces of different sizes or formats.
        let mut u = t.clone();
        u.set_image(Some(CubeFace::NegativeZ), 0, face(2, InternalFormat::Rgb)).unwrap();
        assert!(!u.is_complete());
        let mut u = t.clone();
        u.set_image(Some(CubeFace::NegativeX), 0, face(4, InternalFormat::Rgba)).unwrap();
        assert!(!u.is_complete());
        // A missing face.
        let mut u = t.clone();
        u.faces[3][0] = None;
        assert!(!u.is_complete());
        // Cube targets need a face, others must not have one.
        assert_eq!(t.set_image(None, 0, face(4, InternalFormat::Rgb)), Err(GlError::InvalidEnum));
        let mut d2 = Texture::new(TextureTarget::Texture2D);
        assert_eq!(d2.set_image(Some(CubeFace::PositiveX), 0, face(4, InternalFormat::Rgb)), Err(GlError::InvalidEnum));
        // Mipmapped cube: every face needs every level.
        t.params.min_filter = MinFilter::NearestMipmapNearest;
        assert!(!t.is_complete());
        for f in CubeFace::ALL {
            t.set_image(Some(f), 1, face(2, InternalFormat::Rgb)).unwrap();
            t.set_image(Some(f), 2, face(1, InternalFormat::Rgb)).unwrap();
        }
        assert!(t.is_complete());
    }

    #[test]
    fn size_limits() {
        let mut t = Texture::new(TextureTarget::Texture3D);
        let big = TexImage::from_rgba(TextureTarget::Texture3D, InternalFormat::Alpha, 1, 1, 1, 0, &[[0.0; 4]]).unwrap();
        assert_eq!(t.set_image(None, 9, big.clone()), Err(GlError::InvalidValue));
        assert!(t.set_image(None, 8, big.clone()).is_ok());
        let wrong_dims = img(TextureTarget::Texture2D, InternalFormat::Rgba, 1, 1, 0.0);
        assert_eq!(t.set_image(None, 0, wrong_dims), Err(GlError::InvalidValue));
        let mut t2 = Texture::new(TextureTarget::Texture2D);
        // 4 texels wide at level 11 exceeds 4096 >> 11 = 2; 2 wide is fine; borders do not count.
        assert_eq!(t2.set_image(None, 11, img(TextureTarget::Texture2D, InternalFormat::Rgba, 4, 1, 0.0)), Err(GlError::InvalidValue));
        assert!(t2.set_image(None, 11, img(TextureTarget::Texture2D, InternalFormat::Rgba, 2, 1, 0.0)).is_ok());
        let bordered = TexImage::from_rgba(TextureTarget::Texture2D, InternalFormat::Rgba, 4, 3, 1, 1, &[[0.0; 4]; 12]).unwrap();
        assert!(t2.set_image(None, 11, bordered).is_ok());
        // Depth images only on 1D and 2D textures.
        let depth = TexImage::from_depth(TextureTarget::CubeMap, InternalFormat::DepthComponent16, 1, 1, 1, 0, &[0.5]).unwrap();
        let mut cube = Texture::new(TextureTarget::CubeMap);
        assert_eq!(cube.set_image(Some(CubeFace::PositiveX), 0, depth.clone()), Err(GlError::InvalidOperation));
        assert!(t2.set_image(None, 1, depth).is_ok());
        let depth3 = TexImage::from_depth(TextureTarget::Texture3D, InternalFormat::DepthComponent, 1, 1, 1, 0, &[0.5]).unwrap();
        assert_eq!(t.set_image(None, 0, depth3), Err(GlError::InvalidOperation));
        // Non-power-of-two is fine.
        assert!(t2.set_image(None, 0, img(TextureTarget::Texture2D, InternalFormat::Rgba, 3, 5, 0.0)).is_ok());
        assert_eq!(check_image_size(TextureTarget::Texture2D, 0, 4097, 1, 1), Err(GlError::InvalidValue));
        assert_eq!(check_image_size(TextureTarget::Texture1D, 0, 4096, 9999, 9999), Ok(()));
        assert_eq!(check_image_size(TextureTarget::Texture3D, 0, 256, 256, 257), Err(GlError::InvalidValue));
        assert_eq!(check_image_size(TextureTarget::CubeMap, 0, 8, 4, 1), Err(GlError::InvalidValue));
        assert_eq!(check_image_size(TextureTarget::CubeMap, 13, 1, 1, 1), Err(GlError::InvalidValue));
    }

    #[test]
    fn level_parameters() {
        let mut t = Texture::new(TextureTarget::Texture2D);
        let i = TexImage::from_rgba(TextureTarget::Texture2D, InternalFormat::Rgb5, 6, 4, 1, 1, &[[0.0; 4]; 24]).unwrap();
        t.set_image(None, 0, i).unwrap();
        let q = |p| t.get_level_parameter(None, 0, p).unwrap();
        assert_eq!(q(TexLevelParam::Width), 6);
        assert_eq!(q(TexLevelParam::Height), 4);
        assert_eq!(q(TexLevelParam::Depth), 1);
        assert_eq!(q(TexLevelParam::Border), 1);
        assert_eq!(q(TexLevelParam::InternalFormat), gl::RGB5 as i32);
        assert_eq!(q(TexLevelParam::RedSize), 5);
        assert_eq!(q(TexLevelParam::AlphaSize), 0);
        assert_eq!(q(TexLevelParam::LuminanceSize), 0);
        assert_eq!(TexLevelParam::from_gl(gl::TEXTURE_STENCIL_SIZE), Some(TexLevelParam::StencilSize));
        assert_eq!(q(TexLevelParam::StencilSize), 0);
        assert_eq!(t.get_level_parameter(None, 1, TexLevelParam::Width), Ok(0));
        assert_eq!(t.get_level_parameter(None, 1, TexLevelParam::InternalFormat), Ok(1));
        assert_eq!(t.get_level_parameter(None, 13, TexLevelParam::Width), Err(GlError::InvalidValue));
        assert_eq!(TexLevelParam::from_gl(gl::TEXTURE_COMPONENTS), Some(TexLevelParam::InternalFormat));
    }

    #[test]
    fn generate_mipmap_box_filter() {
        let mut t = Texture::new(TextureTarget::Texture2D);
        t.params.generate_mipmap = true;
        // 4x2 luminance: row 0 = 0, 0.2, 0.4, 1.0; row 1 = 1.0, 0.2, 0.0, 0.8.
        let l = [0.0, 0.2, 0.4, 1.0, 1.0, 0.2, 0.0, 0.8];
        let data: Vec<[f32; 4]> = l.iter().map(|&v| [v, 0.0, 0.0, 1.0]).collect();
        let i = TexImage::from_rgba(TextureTarget::Texture2D, InternalFormat::Luminance, 4, 2, 1, 0, &data).unwrap();
        t.set_image(None, 0, i).unwrap();
        assert!(t.is_complete());
        let stored: Vec<f32> = t.image(0, 0).unwrap().to_rgba().unwrap().iter().map(|p| p[0]).collect();
        let avg = |a: usize, b: usize, c: usize, d: usize| {
            let v = (stored[a] + stored[b] + stored[c] + stored[d]) * 0.25;
            unorm((v * 255.0).round_ties_even() as u32, 8)
        };
        let l1 = t.image(0, 1).unwrap();
        assert_eq!((l1.width, l1.height), (2, 1));
        let got: Vec<f32> = l1.to_rgba().unwrap().iter().map(|p| p[0]).collect();
        assert_eq!(got, vec![avg(0, 1, 4, 5), avg(2, 3, 6, 7)]);
        // 0 + 51 + 255 + 51 = 357 / 4 = 89.25 -> 89.
        assert_eq!(got[0], unorm(89, 8));
        let l2 = t.image(0, 2).unwrap();
        assert_eq!((l2.width, l2.height), (1, 1));
        assert!(t.image(0, 3).is_none());
        assert_eq!(got[1], unorm(140, 8));
        // Odd size: 3 -> 1 averages texels 0 and 1 only: (13107 + 39321) / 2 = 26214.
        let mut u = Texture::new(TextureTarget::Texture1D);
        let data = [[0.0, 0.0, 0.0, 0.2], [0.0, 0.0, 0.0, 0.6], [0.0, 0.0, 0.0, 1.0]];
        let i = TexImage::from_rgba(TextureTarget::Texture1D, InternalFormat::Alpha16, 3, 1, 1, 0, &data).unwrap();
        u.set_image(None, 0, i).unwrap();
        u.generate_mipmaps(None, 0).unwrap();
        assert_eq!(u.image(0, 1).unwrap().to_rgba().unwrap()[0][3], unorm(26214, 16));
        // Border texels are filtered along the edge: 1.0 | 0 0.2 0.4 0.6 | 0.8.
        let mut b = Texture::new(TextureTarget::Texture1D);
        let data: Vec<[f32; 4]> = [1.0, 0.0, 0.2, 0.4, 0.6, 0.8].iter().map(|&v| [v, 0.0, 0.0, 1.0]).collect();
        let i = TexImage::from_rgba(TextureTarget::Texture1D, InternalFormat::Luminance16, 6, 1, 1, 1, &data).unwrap();
        b.set_image(None, 0, i).unwrap();
        b.generate_mipmaps(None, 0).unwrap();
        let lum = |level: usize| -> Vec<f32> { b.image(0, level).unwrap().to_rgba().unwrap().iter().map(|p| p[0]).collect() };
        let close = |got: Vec<f32>, want: &[f32]| {
            assert_eq!(got.len(), want.len());
            assert!(got.iter().zip(want).all(|(g, w)| (g - w).abs() < 1e-4), "{got:?} vs {want:?}");
        };
        close(lum(1), &[1.0, 0.1, 0.5, 0.8]);
        close(lum(2), &[1.0, 0.3, 0.8]);
        assert!(b.image(0, 3).is_none());
        b.params.min_filter = MinFilter::LinearMipmapLinear;
        assert!(b.is_complete());
        // An empty base level generates nothing (and does not panic).
        let mut e = Texture::new(TextureTarget::Texture2D);
        e.params.generate_mipmap = true;
        let empty = TexImage::from_rgba(TextureTarget::Texture2D, InternalFormat::Rgba, 4, 0, 1, 0, &[]).unwrap();
        e.set_image(None, 0, empty).unwrap();
        let bordered = TexImage::from_rgba(TextureTarget::Texture2D, InternalFormat::Rgba, 2, 6, 1, 1, &[[0.0; 4]; 12]).unwrap();
        e.set_image(None, 0, bordered).unwrap();
        assert!(e.image(0, 1).is_none());
    }
}
