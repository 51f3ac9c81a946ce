//! Target `teximage`: texture image specification and read-back (OpenGL 1.5 sections 3.8.1-3.8.3,
//! 3.8.8 and 6.1.4) through the `luz` engine API, as crates/luz-gl/src/gl/texture.rs drives it.
//!
//! In: a byte string decoded into glTexImage1D/2D/3D, glTexSubImage*, glCopyTexImage*,
//! glCopyTexSubImage*, glGetTexImage, glTexParameter (mipmap generation among them), glPixelStore,
//! glPixelTransfer/glPixelMap, glBindTexture, glTexEnv, clears and textured draws, with random
//! targets (proxies and cube faces included), levels, internal formats, borders, sizes, formats,
//! types and client bytes (sometimes invalid, sometimes absurd). Client slices are exactly as long
//! as the engine's extent functions say, as the C boundary makes them. Runs on a 16 x 12 context.
//!
//! Properties checked (a failure panics):
//! - The extent functions and the commands agree: when glTexImage's or glTexSubImage's extent is
//!   known the command succeeds, and when glTexImage with client bytes has none it fails;
//!   glGetTexImage succeeds whenever its extent is known.
//! - No command raises GL_OUT_OF_MEMORY (every size that could call for it is refused first).
//! - A failing command changes no texture object (the bound one compared whole) and no proxy level.
//! - A successful glTexImage gives the level the size asked for; with GENERATE_MIPMAP at the base
//!   level, every level above down to 1 x 1 exists with the halved sizes (section 3.8.8).
//! - Round trips: an 8-bit RGBA image read back with glGetTexImage under the same store is the
//!   image given; glCopyTexImage of a region inside the framebuffer reads back as glReadPixels does.

use crate::input::Input;
use luz::enable::Cap;
use luz::state::raster::PrimitiveMode;
use luz::textures::{ImageTarget, TexImageArgs, TexSubImageArgs};
use luz::{gl, Context, ContextConfig, GlError, Vec4};
use luz_pixel::{
    Direction, PixelFormat, PixelMap, PixelStore, PixelStoreParam, PixelTransferParam, PixelType,
};
use luz_texture::{InternalFormat, TexEnvParam, TexLevelParam, TexParam, Texture, TextureTarget};

const WIDTH: u32 = 16;
const HEIGHT: u32 = 12;
/// Client images the harness makes at most: a store whose skips span gigabytes is passed a NULL
/// pointer instead (the engine's checks still run; a program would need that much memory).
const MAX_CLIENT_BYTES: usize = 1 << 22;

const IMAGE_TARGETS: [u32; 14] = [
    gl::TEXTURE_1D,
    gl::TEXTURE_2D,
    gl::TEXTURE_3D,
    gl::PROXY_TEXTURE_1D,
    gl::PROXY_TEXTURE_2D,
    gl::PROXY_TEXTURE_3D,
    gl::PROXY_TEXTURE_CUBE_MAP,
    gl::TEXTURE_CUBE_MAP_POSITIVE_X,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_X,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Y,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Y,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Z,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Z,
    gl::TEXTURE_CUBE_MAP,
];

const TARGETS: [TextureTarget; 4] = [
    TextureTarget::Texture1D,
    TextureTarget::Texture2D,
    TextureTarget::Texture3D,
    TextureTarget::CubeMap,
];

const INTERNAL_FORMATS: [u32; 28] = [
    1,
    2,
    3,
    4,
    gl::RGBA,
    gl::RGBA8,
    gl::RGB,
    gl::RGB8,
    gl::RGB5_A1,
    gl::RGBA4,
    gl::RGB10_A2,
    gl::RGBA16,
    gl::R3_G3_B2,
    gl::ALPHA,
    gl::ALPHA12,
    gl::LUMINANCE,
    gl::LUMINANCE16,
    gl::LUMINANCE_ALPHA,
    gl::LUMINANCE4_ALPHA4,
    gl::INTENSITY,
    gl::INTENSITY12,
    gl::COMPRESSED_RGBA,
    gl::DEPTH_COMPONENT,
    gl::DEPTH_COMPONENT16,
    gl::DEPTH_COMPONENT24,
    gl::DEPTH_COMPONENT32,
    0,
    gl::STENCIL_INDEX,
];

const FORMATS: [u32; 15] = [
    gl::RGBA,
    gl::RGB,
    gl::BGRA,
    gl::BGR,
    gl::LUMINANCE,
    gl::LUMINANCE_ALPHA,
    gl::ALPHA,
    gl::RED,
    gl::GREEN,
    gl::BLUE,
    gl::COLOR_INDEX,
    gl::DEPTH_COMPONENT,
    gl::STENCIL_INDEX,
    gl::INTENSITY,
    0,
];

const TYPES: [u32; 16] = [
    gl::UNSIGNED_BYTE,
    gl::BYTE,
    gl::UNSIGNED_SHORT,
    gl::SHORT,
    gl::UNSIGNED_INT,
    gl::INT,
    gl::FLOAT,
    gl::BITMAP,
    gl::UNSIGNED_BYTE_3_3_2,
    gl::UNSIGNED_SHORT_5_6_5,
    gl::UNSIGNED_SHORT_4_4_4_4_REV,
    gl::UNSIGNED_SHORT_5_5_5_1,
    gl::UNSIGNED_INT_8_8_8_8,
    gl::UNSIGNED_INT_2_10_10_10_REV,
    gl::DOUBLE,
    0,
];

const TEX_PARAMS: [u32; 13] = [
    gl::GENERATE_MIPMAP,
    gl::GENERATE_MIPMAP,
    gl::TEXTURE_MIN_FILTER,
    gl::TEXTURE_MAG_FILTER,
    gl::TEXTURE_WRAP_S,
    gl::TEXTURE_WRAP_T,
    gl::TEXTURE_WRAP_R,
    gl::TEXTURE_BASE_LEVEL,
    gl::TEXTURE_MAX_LEVEL,
    gl::TEXTURE_MIN_LOD,
    gl::TEXTURE_MAX_LOD,
    gl::TEXTURE_BORDER_COLOR,
    gl::TEXTURE_COMPARE_MODE,
];

const PARAM_VALUES: [u32; 10] = [
    gl::NEAREST,
    gl::LINEAR,
    gl::NEAREST_MIPMAP_NEAREST,
    gl::LINEAR_MIPMAP_LINEAR,
    gl::CLAMP,
    gl::REPEAT,
    gl::CLAMP_TO_EDGE,
    gl::CLAMP_TO_BORDER,
    gl::MIRRORED_REPEAT,
    gl::COMPARE_R_TO_TEXTURE,
];

const STORE_PARAMS: [PixelStoreParam; 8] = [
    PixelStoreParam::SwapBytes,
    PixelStoreParam::LsbFirst,
    PixelStoreParam::RowLength,
    PixelStoreParam::ImageHeight,
    PixelStoreParam::SkipRows,
    PixelStoreParam::SkipPixels,
    PixelStoreParam::SkipImages,
    PixelStoreParam::Alignment,
];

const TRANSFER_PARAMS: [u32; 7] = [
    gl::RED_SCALE,
    gl::GREEN_BIAS,
    gl::ALPHA_SCALE,
    gl::MAP_COLOR,
    gl::INDEX_SHIFT,
    gl::INDEX_OFFSET,
    gl::DEPTH_SCALE,
];

const ENV_MODES: [u32; 6] = [gl::MODULATE, gl::REPLACE, gl::DECAL, gl::BLEND, gl::ADD, gl::COMBINE];

/// A texture size: small most of the time, with a border's worth added, sometimes an edge.
fn size(inp: &mut Input) -> i32 {
    match inp.byte() {
        0..=179 => [1, 2, 4, 8, 3, 0, 5, 16][inp.small(8) as usize],
        180..=229 => [3, 4, 6, 10, 2][inp.small(5) as usize],
        230..=247 => [2048, 2049, 4096, 256, 257, 512][inp.small(6) as usize],
        _ => inp.int(1),
    }
}

fn level(inp: &mut Input) -> i32 {
    match inp.byte() {
        0..=199 => inp.small(4),
        200..=239 => inp.small(14),
        _ => inp.int(1),
    }
}

fn offset(inp: &mut Input) -> i32 {
    match inp.byte() {
        0..=229 => inp.small(8) - 2,
        _ => inp.int(1),
    }
}

fn border(inp: &mut Input) -> i32 {
    match inp.byte() {
        0..=219 => 0,
        220..=249 => 1,
        _ => inp.int(3),
    }
}

fn format_and_type(inp: &mut Input) -> (Option<PixelFormat>, Option<PixelType>) {
    let f = if inp.byte() < 160 { gl::RGBA } else { inp.pick(&FORMATS) };
    let t = if inp.byte() < 160 { gl::UNSIGNED_BYTE } else { inp.pick(&TYPES) };
    (PixelFormat::from_gl(f), PixelType::from_gl(t))
}

fn internal_format(inp: &mut Input) -> Option<InternalFormat> {
    let t = if inp.byte() < 100 { gl::RGBA8 } else { inp.pick(&INTERNAL_FORMATS) };
    InternalFormat::from_gl(t)
}

/// The texture object an image target names on the active unit, and its face slot.
fn object_of(c: &Context, t: ImageTarget) -> Option<(TextureTarget, usize)> {
    match t {
        ImageTarget::Proxy(_) => None,
        ImageTarget::Plain(tt) => Some((tt, 0)),
        ImageTarget::Face(f) => Some((TextureTarget::CubeMap, f.index())),
    }
    .filter(|_| !c.in_begin_end())
}

/// A texture object as a value, compared whole: images by value, parameters by their printed
/// form when plain equality fails (a NaN LOD is not equal to itself).
struct Snapshot(Texture);

impl PartialEq for Snapshot {
    fn eq(&self, other: &Snapshot) -> bool {
        let (a, b) = (&self.0, &other.0);
        let images = |f: usize| (0..a.target.max_levels()).all(|l| a.image(f, l) == b.image(f, l));
        a == b
            || (a.target == b.target
                && format!("{:?}", a.params) == format!("{:?}", b.params)
                && (0..a.target.faces()).all(images))
    }
}

/// The bound object of `target` on the active unit, as a value.
fn snapshot(c: &Context, target: TextureTarget) -> Snapshot {
    with_texture(c, target, |tex| Snapshot(tex.clone()))
}

fn all_snapshots(c: &Context) -> Vec<Snapshot> {
    TARGETS.iter().map(|&t| snapshot(c, t)).collect()
}

fn proxy_levels(c: &Context) -> Vec<i32> {
    let mut v = Vec::new();
    for t in TARGETS {
        for l in 0..4 {
            for p in [TexLevelParam::Width, TexLevelParam::Height, TexLevelParam::InternalFormat] {
                v.push(c.tex_level_parameter(ImageTarget::Proxy(t), l, p).unwrap_or(-9));
            }
        }
    }
    v
}

fn with_texture<R>(c: &Context, target: TextureTarget, f: impl FnOnce(&Texture) -> R) -> R {
    let obj = c.bound_texture(target);
    let tex = obj.read().expect("an unpoisoned texture lock");
    f(&tex)
}

/// Takes the error of the command just run; it must not be GL_OUT_OF_MEMORY.
fn error_of(c: &mut Context, what: &str) -> Option<GlError> {
    let e = c.take_error();
    assert_ne!(e, Some(GlError::OutOfMemory), "{what} raised GL_OUT_OF_MEMORY");
    e
}

/// Reads level `level` of `target` back as RGBA floats under `store` (None when not readable).
fn read_back(c: &mut Context, t: ImageTarget, level: i32, f: PixelFormat, ty: PixelType) -> Option<Vec<u8>> {
    let n = c.get_tex_image_extent(t, level, Some(f), Some(ty))?;
    let mut out = vec![0u8; n];
    c.get_tex_image(t, level, Some(f), Some(ty), Some(&mut out)).ok()?;
    Some(out)
}

/// Runs `f` with both pixel stores at their defaults, then puts the program's back.
fn with_default_stores<R>(c: &mut Context, f: impl FnOnce(&mut Context) -> R) -> R {
    let saved = c.state.pixel_store;
    c.state.pixel_store = Default::default();
    let r = f(c);
    c.state.pixel_store = saved;
    r
}

fn tex_image(c: &mut Context, inp: &mut Input) {
    let dims = 1 + inp.small(3) as u8;
    let Some(target) = ImageTarget::from_gl(inp.pick(&IMAGE_TARGETS), dims) else { return };
    let (w, h, d) = (
        size(inp),
        if dims >= 2 { size(inp) } else { 1 },
        if dims == 3 { size(inp) } else { 1 },
    );
    let (format, ty) = format_and_type(inp);
    let a = TexImageArgs {
        target,
        level: level(inp),
        internal_format: internal_format(inp),
        width: w,
        height: h,
        depth: d,
        border: border(inp),
        format,
        ty,
    };
    let extent = c.tex_image_extent(&a);
    let null = inp.byte() < 16 || extent.is_some_and(|n| n > MAX_CLIENT_BYTES);
    let bytes = if null { Vec::new() } else { inp.fill(extent.unwrap_or(0)) };
    let data = (!null).then_some(&bytes[..]);
    let objects = all_snapshots(c);
    let proxies = proxy_levels(c);
    let in_begin = c.in_begin_end();
    let r = c.tex_image(a, data);
    c.record(r);
    let e = error_of(c, "glTexImage");
    if in_begin {
        assert_eq!(e, Some(GlError::InvalidOperation), "glTexImage inside glBegin/glEnd");
    }
    if e.is_some() {
        assert!(objects == all_snapshots(c), "a failing glTexImage changed a texture: {a:?}");
        assert!(proxies == proxy_levels(c), "a failing glTexImage changed a proxy level: {a:?}");
        assert!(extent.is_none() || in_begin, "glTexImage failed ({e:?}) with a known extent: {a:?}");
        return;
    }
    if target.is_proxy() {
        assert!(objects == all_snapshots(c), "a proxy glTexImage changed a texture");
        let got = c.tex_level_parameter(target, a.level, TexLevelParam::Width).expect("a proxy level");
        assert!(got == w || got == 0, "proxy width {got} for {w}");
        return;
    }
    assert!(data.is_none() || extent.is_some(), "glTexImage read bytes it had no extent for: {a:?}");
    let Some((tt, face)) = object_of(c, target) else { return };
    let lvl = a.level as usize;
    let (gen, base) = with_texture(c, tt, |tex| {
        let img = tex.image(face, lvl).expect("the image just specified");
        assert_eq!((img.width, img.height, img.depth), (w as usize, h as usize, d as usize), "{a:?}");
        (tex.params.generate_mipmap, tex.params.base_level)
    });
    if gen && base as usize == lvl {
        check_mipmaps(c, tt, face, lvl, &a);
    }
    let (Some(f), Some(t)) = (format, ty) else { return };
    let eight_bit = matches!(
        a.internal_format,
        Some(InternalFormat::Rgba8 | InternalFormat::Rgba | InternalFormat::Four)
    );
    let same_store = c.state.pixel_store.pack == c.state.pixel_store.unpack;
    let identity = c.state.pixel_transfer.is_identity_rgba();
    if eight_bit && same_store && identity && f == PixelFormat::Rgba && t == PixelType::UnsignedByte && !null {
        let back = read_back(c, target, a.level, f, t).expect("glGetTexImage of the image just given");
        // The same store places the pixels alike: compare them, not the padding between.
        let store = if dims == 3 { c.state.pixel_store.unpack } else { c.state.pixel_store.unpack.for_2d() };
        let (mut given, mut got) = (Vec::new(), Vec::new());
        luz_pixel::unpack_rgba(&store, f, t, w, h, d, &bytes, &mut given).expect("unpack the given bytes");
        luz_pixel::unpack_rgba(&store, f, t, w, h, d, &back, &mut got).expect("unpack the read-back bytes");
        assert!(given == got, "glGetTexImage of an RGBA8 image differs from the image given: {a:?}");
    }
}

/// Section 3.8.8: the levels above `base` down to 1 x 1 (or TEXTURE_MAX_LEVEL) were generated,
/// each half the last.
fn check_mipmaps(c: &Context, tt: TextureTarget, face: usize, base: usize, a: &TexImageArgs) {
    with_texture(c, tt, |tex| {
        let img = tex.image(face, base).expect("the base image");
        let b = 2 * img.border;
        let mut inner = [img.width - b, img.height - b * (img.dims >= 2) as usize, img.depth - b * (img.dims == 3) as usize];
        // An empty image has no levels to derive (nothing is generated from it).
        if inner.contains(&0) {
            return;
        }
        let mut level = base;
        // Levels base + 1 ..= min(p, TEXTURE_MAX_LEVEL) are generated.
        let last = (tex.params.max_level as usize).min(tt.max_levels() - 1);
        while inner.iter().any(|&n| n > 1) && level < last {
            inner = inner.map(|n| (n / 2).max(1));
            level += 1;
            let m = tex.image(face, level).unwrap_or_else(|| panic!("mipmap level {level} missing: {a:?}"));
            let got = [m.width - b, m.height - b * (m.dims >= 2) as usize, m.depth - b * (m.dims == 3) as usize];
            assert_eq!(got, inner, "mipmap level {level} size: {a:?}");
        }
    });
}

fn tex_sub_image(c: &mut Context, inp: &mut Input) {
    let dims = 1 + inp.small(3) as u8;
    let Some(target) = ImageTarget::from_gl(inp.pick(&IMAGE_TARGETS), dims).filter(|t| !t.is_proxy()) else {
        return;
    };
    let (format, ty) = format_and_type(inp);
    let a = TexSubImageArgs {
        target,
        level: level(inp),
        offset: [offset(inp), if dims >= 2 { offset(inp) } else { 0 }, if dims == 3 { offset(inp) } else { 0 }],
        size: [size(inp), if dims >= 2 { size(inp) } else { 1 }, if dims == 3 { size(inp) } else { 1 }],
        format,
        ty,
    };
    let extent = c.tex_sub_image_extent(&a);
    let null = inp.byte() < 16 || extent.is_some_and(|n| n > MAX_CLIENT_BYTES);
    let bytes = if null { Vec::new() } else { inp.fill(extent.unwrap_or(0)) };
    let objects = all_snapshots(c);
    let r = c.tex_sub_image(a, (!null).then_some(&bytes[..]));
    c.record(r);
    if let Some(e) = error_of(c, "glTexSubImage") {
        assert!(objects == all_snapshots(c), "a failing glTexSubImage ({e:?}) changed a texture: {a:?}");
    }
}

fn copy_rect(inp: &mut Input, dims: u8) -> [i32; 4] {
    let x = offset(inp).saturating_mul(2);
    let y = offset(inp).saturating_mul(2);
    [x, y, size(inp), if dims >= 2 { size(inp) } else { 1 }]
}

fn copy_tex_image(c: &mut Context, inp: &mut Input) {
    let dims = 1 + inp.small(2) as u8;
    let Some(target) = ImageTarget::from_gl(inp.pick(&IMAGE_TARGETS), dims).filter(|t| !t.is_proxy()) else {
        return;
    };
    let lvl = level(inp);
    let ifmt = internal_format(inp);
    let rect = copy_rect(inp, dims);
    let b = border(inp);
    let objects = all_snapshots(c);
    let r = c.copy_tex_image(target, lvl, ifmt, rect, b);
    c.record(r);
    if let Some(e) = error_of(c, "glCopyTexImage") {
        assert!(objects == all_snapshots(c), "a failing glCopyTexImage ({e:?}) changed a texture");
        return;
    }
    let Some((tt, face)) = object_of(c, target) else { return };
    with_texture(c, tt, |tex| {
        let img = tex.image(face, lvl as usize).expect("the copied image");
        assert_eq!((img.width, img.height), (rect[2] as usize, rect[3] as usize), "glCopyTexImage size");
    });
    let r = rect.map(i64::from);
    let inside = r[0] >= 0 && r[1] >= 0 && r[0] + r[2] <= WIDTH as i64 && r[1] + r[3] <= HEIGHT as i64;
    let eight_bit = matches!(ifmt, Some(InternalFormat::Rgba8 | InternalFormat::Rgba));
    if inside && eight_bit && b == 0 && c.state.pixel_transfer.is_identity_rgba() {
        let (f, t) = (PixelFormat::Rgba, PixelType::UnsignedByte);
        let (tex, fb) = with_default_stores(c, |c| {
            let tex = read_back(c, target, lvl, f, t).expect("glGetTexImage of the copy");
            let mut fb = vec![0u8; tex.len()];
            c.read_pixels(rect[0], rect[1], rect[2], rect[3], f, t, &mut fb).expect("glReadPixels");
            (tex, fb)
        });
        assert!(tex == fb, "glCopyTexImage of {rect:?} differs from glReadPixels of it");
    }
}

fn copy_tex_sub_image(c: &mut Context, inp: &mut Input) {
    let dims = 1 + inp.small(3) as u8;
    let Some(target) = ImageTarget::from_gl(inp.pick(&IMAGE_TARGETS), dims).filter(|t| !t.is_proxy()) else {
        return;
    };
    let lvl = level(inp);
    let off = [offset(inp), if dims >= 2 { offset(inp) } else { 0 }, if dims == 3 { offset(inp) } else { 0 }];
    let rect = copy_rect(inp, dims);
    let objects = all_snapshots(c);
    let r = c.copy_tex_sub_image(target, lvl, off, rect);
    c.record(r);
    if let Some(e) = error_of(c, "glCopyTexSubImage") {
        assert!(objects == all_snapshots(c), "a failing glCopyTexSubImage ({e:?}) changed a texture");
    }
}

fn get_tex_image(c: &mut Context, inp: &mut Input) {
    let Some(target) = ImageTarget::from_gl_any(inp.pick(&IMAGE_TARGETS)) else { return };
    let lvl = level(inp);
    let (f, t) = format_and_type(inp);
    let extent = c.get_tex_image_extent(target, lvl, f, t);
    let null = inp.byte() < 16 || extent.is_some_and(|n| n > MAX_CLIENT_BYTES);
    let mut out = if null { Vec::new() } else { vec![0xA5u8; extent.unwrap_or(0)] };
    let objects = all_snapshots(c);
    let r = c.get_tex_image(target, lvl, f, t, if null { None } else { Some(&mut out) });
    if extent.is_some() {
        assert_eq!(r, Ok(()), "glGetTexImage failed with a known extent");
    }
    c.record(r);
    error_of(c, "glGetTexImage");
    assert!(objects == all_snapshots(c), "glGetTexImage changed a texture");
}

fn tex_parameter(c: &mut Context, inp: &mut Input) {
    let target = inp.pick(&TARGETS);
    let Some(p) = TexParam::from_gl(inp.pick(&TEX_PARAMS)) else { return };
    let v: Vec<f32> = (0..p.count())
        .map(|_| match inp.byte() {
            0..=127 => inp.pick(&PARAM_VALUES) as f32,
            128..=199 => inp.small(5) as f32,
            _ => inp.f32(),
        })
        .collect();
    let before = snapshot(c, target);
    let r = c.tex_parameter(target, p, &v);
    if r.is_err() {
        assert!(before == snapshot(c, target), "a failing glTexParameter changed the texture");
    }
    c.record(r);
    error_of(c, "glTexParameter");
}

fn pixel_store(c: &mut Context, inp: &mut Input) {
    let dir = if inp.bool() { Direction::Pack } else { Direction::Unpack };
    let p = inp.pick(&STORE_PARAMS);
    let v = match p {
        PixelStoreParam::Alignment => inp.pick(&[1, 2, 4, 8, 3, 0, -1]),
        _ => inp.int(7),
    };
    let before = c.state.pixel_store;
    let r = c.pixel_store(dir, p, v);
    let bad = match p {
        PixelStoreParam::Alignment => ![1, 2, 4, 8].contains(&v),
        PixelStoreParam::SwapBytes | PixelStoreParam::LsbFirst => false,
        _ => v < 0,
    };
    if bad {
        assert_eq!(r, Err(GlError::InvalidValue), "glPixelStore({p:?}, {v})");
        assert_eq!(c.state.pixel_store, before);
    } else {
        assert_eq!(r, Ok(()), "glPixelStore({p:?}, {v})");
        let s: &PixelStore = c.state.pixel_store.get(dir);
        let want = match p {
            PixelStoreParam::SwapBytes | PixelStoreParam::LsbFirst => (v != 0) as i32,
            _ => v,
        };
        assert_eq!(s.get(p), want);
    }
    c.record(r);
    c.take_error();
}

fn pixel_transfer(c: &mut Context, inp: &mut Input) {
    if inp.byte() < 200 {
        let Some(p) = PixelTransferParam::from_gl(inp.pick(&TRANSFER_PARAMS)) else { return };
        let v = if inp.bool() { inp.small(3) as f32 } else { inp.f32() };
        let r = c.pixel_transfer_f(p, v);
        c.record(r);
    } else {
        let map = inp.pick(&[PixelMap::RToR, PixelMap::AToA, PixelMap::IToR, PixelMap::IToA]);
        let n = 1usize << inp.small(4);
        let values: Vec<f32> = (0..n).map(|_| inp.coord()).collect();
        let r = c.pixel_map_f(map, &values);
        c.record(r);
    }
    error_of(c, "glPixelTransfer");
}

fn draw(c: &mut Context, inp: &mut Input) {
    let t = inp.pick(&TARGETS);
    let _ = c.set_enabled(Cap::Texture(t), true);
    if let Some(p) = TexEnvParam::from_gl(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE) {
        let mode = inp.pick(&ENV_MODES) as f32;
        let _ = c.tex_env(p, &[mode]);
    }
    let _ = c.begin(PrimitiveMode::Quads);
    for _ in 0..4 {
        let _ = c.tex_coord(0, Vec4::new(inp.coord() * 2.0, inp.coord() * 2.0, inp.coord(), 1.0));
        let _ = c.vertex(Vec4::new(inp.coord(), inp.coord(), 0.0, 1.0));
    }
    let r = c.end();
    c.record(r);
    let _ = c.set_enabled(Cap::Texture(t), inp.bool());
    error_of(c, "a textured draw");
}

pub fn run(data: &[u8]) {
    let mut inp = Input::new(data);
    let mut c = Context::new(ContextConfig::RGBA8_DEPTH24_STENCIL8, None);
    c.bind_drawable(WIDTH, HEIGHT).expect("a small framebuffer");
    let mut ops = 0;
    while !inp.is_empty() && ops < 64 {
        ops += 1;
        match inp.byte() % 12 {
            0 | 1 => tex_image(&mut c, &mut inp),
            2 => tex_sub_image(&mut c, &mut inp),
            3 => copy_tex_image(&mut c, &mut inp),
            4 => copy_tex_sub_image(&mut c, &mut inp),
            5 => get_tex_image(&mut c, &mut inp),
            6 => tex_parameter(&mut c, &mut inp),
            7 => pixel_store(&mut c, &mut inp),
            8 => pixel_transfer(&mut c, &mut inp),
            9 => {
                let r = c.bind_texture(inp.pick(&TARGETS), inp.small(3) as u32);
                c.record(r);
                error_of(&mut c, "glBindTexture");
            }
            10 => draw(&mut c, &mut inp),
            _ => {
                let r = c.clear_color(Vec4::new(inp.coord(), inp.coord(), inp.coord(), inp.coord()));
                c.record(r);
                let mask = luz_fragment::ClearMask { color: true, depth: inp.bool(), stencil: false, accum: false };
                let r = c.clear(mask);
                c.record(r);
                error_of(&mut c, "glClear");
            }
        }
    }
}
