//! Target `pixel`: luz-pixel's unpack, pack and pixel transfer (OpenGL 1.5 sections 3.6.1, 3.6.4,
//! 3.6.5 and 4.3.2).
//!
//! In: a byte string decoded into a format, a type, a pixel store (row length, image height, skips,
//! alignment, swap bytes, LSB first, sometimes negative or absurd), an image size (sometimes
//! negative or absurd), whether the client buffer is cut short, pixel transfer state and pixel maps;
//! the rest of the input is the client bytes, repeated to the size the parameters give.
//!
//! Properties checked (a failure panics):
//! - `image_extent` equals an independent computation of equation 3.13 in 128-bit integers, or gives
//!   the error that the pair, the sizes, the store or the address space call for.
//! - Each unpack function refuses a format of another kind and a short buffer with
//!   InvalidOperation and leaves its output as it was; otherwise it gives one value per pixel, and
//!   the values are in their range (colours of normalized types in [-1, 1], missing components
//!   expanded, depths in [0, 1], bitmap indices 0 or 1).
//! - Packing writes exactly the bits of the image's pixels, all below the extent, and nothing with
//!   too few values or too small a buffer. Unpack then pack gives the client bytes back where the
//!   type is lossless; pack(unpack(x)) is a fixed point for every type where it must be.
//! - Fixed-point depth round-trips exactly for unsigned types of the depth buffer's width.
//! - Pixel maps refuse bad sizes unchanged; transfer follows section 3.6.5's formulas bit for bit.

use crate::input::Input;
use luz_core::GlError;
use luz_pixel::{
    check_format_type, image_extent, index_to_rgba, pack_depth, pack_depth_fixed, pack_index,
    pack_rgba_with, pack_stencil, transfer_depth, transfer_index, transfer_rgba, transfer_stencil,
    unpack_depth, unpack_depth_fixed, unpack_index, unpack_rgba, unpack_stencil, PackLuminance,
    PixelFormat, PixelMap, PixelMaps, PixelStore, PixelTransfer, PixelType, MAX_PIXEL_MAP_TABLE,
};

const MAPS: [PixelMap; 10] = [
    PixelMap::IToI,
    PixelMap::SToS,
    PixelMap::IToR,
    PixelMap::IToG,
    PixelMap::IToB,
    PixelMap::IToA,
    PixelMap::RToR,
    PixelMap::GToG,
    PixelMap::BToB,
    PixelMap::AToA,
];

/// Images up to this many pixels are unpacked; larger (absurd) sizes only check the size logic.
const MAX_PIXELS: i128 = 1 << 14;

/// A pixel store as a program could leave it, and sometimes as `PixelStore::set` never would
/// (negative fields, a bad alignment), which the layout must refuse on its own.
fn decode_store(inp: &mut Input) -> PixelStore {
    let field = |inp: &mut Input| {
        let b = inp.byte();
        match b {
            0..=159 => 0,
            160..=239 => (b % 13) as i32,
            240..=251 => inp.int(64),
            _ => -1,
        }
    };
    let row_length = field(inp);
    let image_height = field(inp);
    let skip_rows = field(inp);
    let skip_pixels = field(inp);
    let skip_images = field(inp);
    let b = inp.byte();
    PixelStore {
        swap_bytes: b & 1 != 0,
        lsb_first: b & 2 != 0,
        row_length,
        image_height,
        skip_rows,
        skip_pixels,
        skip_images,
        alignment: match b >> 2 {
            0..=59 => [1, 2, 4, 8][(b >> 2) as usize % 4],
            60 => 3,
            61 => 0,
            62 => 16,
            _ => -4,
        },
    }
}

/// Where an image lies in client memory, by equation 3.13 and the bitmap rule.
#[derive(Clone, Copy, Debug, Default)]
struct Geometry {
    /// Byte of pixel (0, 0, 0); for BITMAP its bit is `bit_skip` of that byte.
    start: i128,
    bit_skip: i128,
    row: i128,
    image: i128,
    /// Bytes per group; 0 for BITMAP.
    group: i128,
    end: usize,
}

/// Equation 3.13 and the bitmap rule, in i128, from the text of section 3.6.4 (not from luz).
fn oracle(
    s: &PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
) -> Result<Geometry, GlError> {
    check_format_type(format, ty)?;
    let fields = [
        w,
        h,
        d,
        s.row_length,
        s.image_height,
        s.skip_rows,
        s.skip_pixels,
        s.skip_images,
    ];
    if fields.iter().any(|&v| v < 0) || ![1, 2, 4, 8].contains(&s.alignment) {
        return Err(GlError::InvalidValue);
    }
    if w == 0 || h == 0 || d == 0 {
        return Ok(Geometry::default());
    }
    let (w, h, d) = (w as i128, h as i128, d as i128);
    let a = s.alignment as i128;
    let l = if s.row_length > 0 { s.row_length as i128 } else { w };
    let bitmap = ty == PixelType::Bitmap;
    let elem = ty.size() as i128;
    let n = if ty.is_packed() { 1 } else { format.components() as i128 };
    let group = elem * n;
    let row = if bitmap {
        a * ((l + 8 * a - 1) / (8 * a))
    } else if elem >= a {
        n * l * elem
    } else {
        a * ((elem * n * l + a - 1) / a)
    };
    let rows = if s.image_height > 0 { s.image_height as i128 } else { h };
    let image = rows * row;
    let skip = s.skip_images as i128 * image + s.skip_rows as i128 * row;
    let (start, bit_skip, last_row) = if bitmap {
        let bits = s.skip_pixels as i128 % 8 + w;
        (skip + s.skip_pixels as i128 / 8, s.skip_pixels as i128 % 8, (bits + 7) / 8)
    } else {
        (skip + s.skip_pixels as i128 * group, 0, w * group)
    };
    let end = start + (d - 1) * image + (h - 1) * row + last_row;
    if end > isize::MAX as i128 {
        return Err(GlError::OutOfMemory);
    }
    Ok(Geometry { start, bit_skip, row, image, group, end: end as usize })
}

/// The bits of client memory the pixels of the image occupy (bit i is bit i % 8 of byte i / 8,
/// in the order `bit` reads them; a BITMAP pixel's bit depends on LSB_FIRST).
fn pixel_bits(c: &Case, g: &Geometry, len: usize) -> Vec<bool> {
    let mut mask = vec![false; len * 8];
    if c.w == 0 || c.h == 0 || c.d == 0 {
        // An empty image may still have a depth of 2^30: no loop over it.
        return mask;
    }
    for z in 0..c.d as i128 {
        for y in 0..c.h as i128 {
            let row = g.start + z * g.image + y * g.row;
            for x in 0..c.w as i128 {
                if c.ty == PixelType::Bitmap {
                    let b = g.bit_skip + x;
                    let byte = (row + b / 8) as usize;
                    let shift = if c.store.lsb_first { b % 8 } else { 7 - b % 8 } as usize;
                    mask[byte * 8 + shift] = true;
                } else {
                    let first = ((row + x * g.group) * 8) as usize;
                    mask[first..first + g.group as usize * 8].iter_mut().for_each(|m| *m = true);
                }
            }
        }
    }
    mask
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    Color,
    Depth,
    Index,
}

fn kind(format: PixelFormat) -> Kind {
    match format {
        PixelFormat::DepthComponent => Kind::Depth,
        PixelFormat::ColorIndex | PixelFormat::StencilIndex => Kind::Index,
        _ => Kind::Color,
    }
}

/// The result of an unpack, whichever kind it is.
#[derive(Clone, Debug)]
enum Values {
    Color(Vec<[f32; 4]>),
    Depth(Vec<f32>),
    Index(Vec<u32>),
}

#[derive(Debug)]
struct Case<'a> {
    store: PixelStore,
    format: PixelFormat,
    ty: PixelType,
    w: i32,
    h: i32,
    d: i32,
    data: &'a [u8],
}

impl Case<'_> {
    fn unpack(&self, data: &[u8]) -> Result<Values, GlError> {
        let (s, f, t, w, h, d) = (&self.store, self.format, self.ty, self.w, self.h, self.d);
        match kind(f) {
            Kind::Color => {
                let mut out = Vec::new();
                unpack_rgba(s, f, t, w, h, d, data, &mut out).map(|_| Values::Color(out))
            }
            Kind::Depth => {
                let mut out = Vec::new();
                unpack_depth(s, f, t, w, h, d, data, &mut out).map(|_| Values::Depth(out))
            }
            Kind::Index => {
                let mut out = Vec::new();
                unpack_index(s, f, t, w, h, d, data, &mut out).map(|_| Values::Index(out))
            }
        }
    }

    fn pack(&self, v: &Values, out: &mut [u8]) -> Result<(), GlError> {
        let (s, f, t, w, h, d) = (&self.store, self.format, self.ty, self.w, self.h, self.d);
        match v {
            Values::Color(px) => pack_rgba_with(s, f, t, w, h, d, px, out, PackLuminance::FromRed),
            Values::Depth(z) => pack_depth(s, f, t, w, h, d, z, out),
            Values::Index(i) => pack_index(s, f, t, w, h, d, i, out),
        }
    }

    /// Every unpack function of another kind refuses the format, leaving its output alone.
    fn check_wrong_kinds(&self) {
        let (s, f, t, w, h, d, data) =
            (&self.store, self.format, self.ty, self.w, self.h, self.d, self.data);
        let k = kind(f);
        let mut c = vec![[9.0f32; 4]];
        let mut z = vec![9.0f32];
        let mut i = vec![9u32];
        if k != Kind::Color {
            assert_eq!(unpack_rgba(s, f, t, w, h, d, data, &mut c), Err(GlError::InvalidOperation));
        }
        if k != Kind::Depth {
            assert_eq!(unpack_depth(s, f, t, w, h, d, data, &mut z), Err(GlError::InvalidOperation));
        }
        if k != Kind::Index {
            assert_eq!(unpack_index(s, f, t, w, h, d, data, &mut i), Err(GlError::InvalidOperation));
        }
        if f != PixelFormat::StencilIndex {
            assert_eq!(
                unpack_stencil(s, f, t, w, h, d, data, &mut i),
                Err(GlError::InvalidOperation)
            );
        }
        assert!(c == [[9.0; 4]] && z == [9.0] && i == [9], "a refused unpack wrote its output");
    }
}

/// Whether unpack then pack must give every bit of every pixel back.
fn lossless(format: PixelFormat, ty: PixelType) -> bool {
    use PixelType::*;
    match kind(format) {
        // 32-bit normalized integers do not survive an f32.
        Kind::Color => !matches!(ty, UnsignedInt | Int),
        // Depths are clamped to [0, 1]: signed and float values are not kept.
        Kind::Depth => matches!(ty, UnsignedByte | UnsignedShort),
        // Signed indices are masked to 2^(n-1) - 1 on pack (table 4.6); FLOAT loses the fraction.
        Kind::Index => matches!(ty, UnsignedByte | UnsignedShort | UnsignedInt | Bitmap),
    }
}

/// Whether pack(unpack(x)) must be a fixed point of unpack-then-pack.
fn idempotent(format: PixelFormat, ty: PixelType) -> bool {
    // A negative FLOAT index wraps to a large integer whose float no longer truncates to it.
    !(kind(format) == Kind::Index && ty == PixelType::Float)
}

fn bit(buf: &[u8], i: usize) -> bool {
    buf[i / 8] >> (i % 8) & 1 != 0
}

/// Values within their ranges, and the expansion of section 3.6.4 for missing components.
fn check_ranges(c: &Case, v: &Values) {
    use PixelType::*;
    match v {
        Values::Color(px) => {
            let slots = c.format.components();
            for p in px {
                if c.ty != Float {
                    assert!(p.iter().all(|x| (-1.0..=1.0).contains(x)), "{p:?} out of [-1, 1]");
                }
                let has = |f: PixelFormat| c.format == f;
                let lum = has(PixelFormat::Luminance) || has(PixelFormat::LuminanceAlpha);
                if lum {
                    assert!(p[0].to_bits() == p[1].to_bits() && p[0].to_bits() == p[2].to_bits());
                }
                if slots < 4 && !has(PixelFormat::Alpha) && !has(PixelFormat::LuminanceAlpha) {
                    assert_eq!(p[3], 1.0, "missing alpha is 1");
                }
                let single = [
                    (PixelFormat::Red, 0),
                    (PixelFormat::Green, 1),
                    (PixelFormat::Blue, 2),
                    (PixelFormat::Alpha, 3),
                ];
                for (f, keep) in single {
                    if has(f) {
                        for (i, x) in p.iter().enumerate().take(3) {
                            if i != keep {
                                assert_eq!(*x, 0.0, "{f:?}: missing colour is 0");
                            }
                        }
                    }
                }
            }
        }
        Values::Depth(z) => assert!(z.iter().all(|z| (0.0..=1.0).contains(z)), "depth outside [0, 1]"),
        Values::Index(i) => {
            let max = match c.ty {
                Bitmap => 1,
                UnsignedByte => 0xFF,
                UnsignedShort => 0xFFFF,
                _ => u32::MAX,
            };
            assert!(i.iter().all(|&i| i <= max), "index above its type's range");
        }
    }
}

/// Packs `v` into a buffer of zeros and one of ones: a bit is written exactly where they agree.
/// Checks that the written bits are exactly the bits of the image's pixels (all below the
/// extent), and gives the client bits back where the type is lossless; returns the packed image
/// (over zeros).
fn pack_and_check_coverage(c: &Case, v: &Values, g: &Geometry) -> Vec<u8> {
    let extent = g.end;
    let slack = 16;
    let mut zeros = vec![0u8; extent + slack];
    let mut ones = vec![0xFFu8; extent + slack];
    c.pack(v, &mut zeros).expect("pack of what unpack gave");
    c.pack(v, &mut ones).expect("pack of what unpack gave");
    let expected = pixel_bits(c, g, zeros.len());
    for (i, &want) in expected.iter().enumerate() {
        let written = bit(&zeros, i) == bit(&ones, i);
        assert_eq!(written, want, "bit {i} (extent {extent}) written: {written}, a pixel's: {want}; {c:?}");
        if want && lossless(c.format, c.ty) {
            assert_eq!(bit(&zeros, i), bit(c.data, i), "bit {i} changed by unpack then pack; {c:?}");
        }
    }
    zeros
}

/// Pack with too few values, and into too small a buffer: InvalidOperation, nothing written.
fn check_pack_refusals(c: &Case, v: &Values, extent: usize, pixels: usize) {
    if pixels == 0 {
        return;
    }
    let mut buf = vec![0xA5u8; extent];
    let fewer = match v {
        Values::Color(px) => Values::Color(px[..pixels - 1].to_vec()),
        Values::Depth(z) => Values::Depth(z[..pixels - 1].to_vec()),
        Values::Index(i) => Values::Index(i[..pixels - 1].to_vec()),
    };
    assert_eq!(c.pack(&fewer, &mut buf), Err(GlError::InvalidOperation));
    let mut short = vec![0xA5u8; extent - 1];
    assert_eq!(c.pack(v, &mut short), Err(GlError::InvalidOperation));
    assert!(buf.iter().chain(&short).all(|&b| b == 0xA5), "a refused pack wrote");
}

/// Fixed-point depth: exact for unsigned types whose width is the buffer's; values in range.
fn check_fixed_depth(c: &Case, inp: &mut Input, extent: usize) {
    let bits = match inp.byte() % 8 {
        0 => 0,
        1 => 33,
        _ => [8, 16, 24, 32, 1, 12][inp.byte() as usize % 6],
    };
    let (s, f, t, w, h, d) = (&c.store, c.format, c.ty, c.w, c.h, c.d);
    let mut z = vec![7u32];
    let r = unpack_depth_fixed(s, f, t, w, h, d, c.data, bits, &mut z);
    if !(1..=32).contains(&bits) {
        assert_eq!(r, Err(GlError::InvalidValue));
        assert_eq!(z, [7]);
        return;
    }
    r.expect("fixed depth unpack of a valid image");
    let max = if bits == 32 { u32::MAX } else { (1u32 << bits) - 1 };
    assert!(z.iter().all(|&v| v <= max), "fixed depth above 2^m - 1");
    let mut out = vec![0u8; extent];
    pack_depth_fixed(s, f, t, w, h, d, &z, bits, &mut out).expect("fixed depth pack");
    let exact = matches!(
        (t, bits),
        (PixelType::UnsignedByte, 8) | (PixelType::UnsignedShort, 16) | (PixelType::UnsignedInt, 32)
    );
    if exact && s.skip_pixels == 0 && s.skip_rows == 0 && s.skip_images == 0 {
        // Padding bytes are not written, so compare the pixels through a second unpack.
        let mut again = Vec::new();
        unpack_depth_fixed(s, f, t, w, h, d, &out, bits, &mut again).expect("unpack again");
        assert_eq!(again, z, "fixed depth round trip");
    }
}

/// Every map's entries as bits (an index map may hold NaN, which is not equal to itself).
fn map_bits(maps: &PixelMaps) -> Vec<Vec<u32>> {
    MAPS.iter().map(|&m| maps.get_f32(m).iter().map(|v| v.to_bits()).collect()).collect()
}

fn decode_maps(inp: &mut Input, maps: &mut PixelMaps) {
    for _ in 0..inp.small(4) {
        let map = inp.pick(&MAPS);
        let n = match inp.byte() {
            0..=199 => 1usize << (inp.byte() % 9),
            200..=229 => inp.byte() as usize,
            230..=239 => 0,
            _ => MAX_PIXEL_MAP_TABLE + 1 + inp.byte() as usize,
        };
        let before = map_bits(maps);
        let bad = n == 0 || n > MAX_PIXEL_MAP_TABLE || (map.indexed_by_index() && !n.is_power_of_two());
        let r = match inp.byte() % 3 {
            0 => maps.set_f32(map, &(0..n).map(|_| inp.f32()).collect::<Vec<_>>()),
            1 => maps.set_u32(map, &(0..n).map(|_| inp.u32()).collect::<Vec<_>>()),
            _ => maps.set_u16(map, &(0..n).map(|_| inp.u16()).collect::<Vec<_>>()),
        };
        if bad {
            assert_eq!(r, Err(GlError::InvalidValue), "{map:?} of {n} entries");
            assert!(map_bits(maps) == before, "a refused glPixelMap changed a map");
        } else {
            assert_eq!(r, Ok(()));
            assert_eq!(maps.size(map), n);
            if !map.holds_indices() {
                assert!(maps.get_f32(map).iter().all(|v| (0.0..=1.0).contains(v)));
            }
        }
    }
}

fn decode_transfer(inp: &mut Input) -> PixelTransfer {
    let mut t = PixelTransfer::default();
    let b = inp.byte();
    t.map_color = b & 1 != 0;
    t.map_stencil = b & 2 != 0;
    if b & 4 != 0 {
        t.index_shift = inp.int(40).saturating_sub(20);
        t.index_offset = inp.int(255);
    }
    if b & 8 != 0 {
        t.scale = [inp.f32(), inp.f32(), inp.f32(), inp.f32()];
        t.bias = [inp.f32(), inp.f32(), inp.f32(), inp.f32()];
    }
    if b & 16 != 0 {
        t.depth_scale = inp.f32();
        t.depth_bias = inp.f32();
    }
    t
}

fn same_bits(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// Section 3.6.5's index arithmetic, written out in 64-bit integers.
fn shifted(i: u32, t: &PixelTransfer) -> u32 {
    let s = t.index_shift as i64;
    let v = if s >= 32 || s <= -32 {
        0
    } else if s >= 0 {
        ((i as u64) << s) as u32
    } else {
        i >> (-s)
    };
    (v as i64 + t.index_offset as i64) as u32
}

fn check_transfer(v: &Values, t: &PixelTransfer, maps: &PixelMaps) {
    match v {
        Values::Color(px) => {
            let mut out = px.clone();
            transfer_rgba(t, maps, &mut out);
            for (p, q) in px.iter().zip(&out) {
                for i in 0..4 {
                    if t.map_color {
                        assert!((0.0..=1.0).contains(&q[i]), "mapped colour outside [0, 1]");
                    } else if t.is_identity_rgba() {
                        assert!(same_bits(q[i], p[i]), "an identity transfer changed a colour");
                    } else {
                        assert!(same_bits(q[i], p[i] * t.scale[i] + t.bias[i]), "scale and bias");
                    }
                }
            }
        }
        Values::Depth(z) => {
            let mut out = z.clone();
            transfer_depth(t, &mut out);
            for (a, b) in z.iter().zip(&out) {
                let want = if t.is_identity_depth() { *a } else { a * t.depth_scale + t.depth_bias };
                assert!(same_bits(*b, want), "depth scale and bias");
            }
        }
        Values::Index(idx) => {
            let mut out = idx.clone();
            transfer_index(t, &mut out);
            for (a, b) in idx.iter().zip(&out) {
                assert_eq!(*b, shifted(*a, t), "index shift {} offset {}", t.index_shift, t.index_offset);
            }
            let mut rgba = vec![[5.0; 4]];
            index_to_rgba(maps, &out, &mut rgba);
            assert_eq!(rgba.len(), out.len());
            let chans = [PixelMap::IToR, PixelMap::IToG, PixelMap::IToB, PixelMap::IToA];
            for (i, p) in out.iter().zip(&rgba) {
                for (c, m) in chans.iter().enumerate() {
                    let table = maps.get_f32(*m);
                    assert!(same_bits(p[c], table[*i as usize & (table.len() - 1)]));
                }
            }
            let mut st = idx.clone();
            transfer_stencil(t, maps, &mut st);
            for (a, b) in idx.iter().zip(&st) {
                let s = shifted(*a, t);
                let table = maps.get_f32(PixelMap::SToS);
                let want = if t.map_stencil { table[s as usize & (table.len() - 1)] as i64 as u32 } else { s };
                assert_eq!(*b, want, "stencil transfer");
            }
        }
    }
}

fn decode_size(inp: &mut Input) -> i32 {
    let b = inp.byte();
    match b {
        0..=199 => (b % 10) as i32,
        200..=239 => (b % 40) as i32,
        _ => inp.int(1),
    }
}

pub fn run(data: &[u8]) {
    let mut inp = Input::new(data);
    let format = inp.pick(&PixelFormat::ALL);
    let ty = inp.pick(&PixelType::ALL);
    let store = decode_store(&mut inp);
    let (w, h) = (decode_size(&mut inp), decode_size(&mut inp));
    let d = if inp.byte() < 200 { 1 } else { decode_size(&mut inp) };
    let cut = inp.byte();
    let transfer = decode_transfer(&mut inp);
    let mut maps = PixelMaps::default();
    decode_maps(&mut inp, &mut maps);
    let fixed_choice = inp.byte();

    let geometry = oracle(&store, format, ty, w, h, d);
    let expected = geometry.map(|g| g.end);
    let got = image_extent(&store, format, ty, w, h, d);
    assert_eq!(got, expected, "image_extent of {format:?} {ty:?} {w}x{h}x{d} {store:?}");

    let pixels = w as i128 * h as i128 * d as i128;
    let extent = match expected {
        Ok(e) if pixels <= MAX_PIXELS && e <= 1 << 22 => e,
        // Too large to touch, or an error: a tiny buffer must be refused without allocating.
        _ => {
            let c = Case { store, format, ty, w, h, d, data: &[0u8; 4] };
            c.check_wrong_kinds();
            let r = c.unpack(c.data);
            match expected {
                Err(e) => assert_eq!(r.err(), Some(e)),
                Ok(e) if e > 4 => assert_eq!(r.err(), Some(GlError::InvalidOperation)),
                Ok(_) => {}
            }
            return;
        }
    };
    let pixels = pixels as usize;
    // Sometimes a buffer shorter than the image: every function must refuse it.
    let len = if cut < 32 && extent > 0 { extent - 1 - cut as usize % extent } else { extent };
    let bytes = inp.fill(len);
    let c = Case { store, format, ty, w, h, d, data: &bytes };
    c.check_wrong_kinds();
    let r = c.unpack(&bytes);
    if len < extent {
        assert_eq!(r.err(), Some(GlError::InvalidOperation), "short buffer accepted");
        return;
    }
    let v = r.expect("unpack of a valid image");
    let n = match &v {
        Values::Color(p) => p.len(),
        Values::Depth(z) => z.len(),
        Values::Index(i) => i.len(),
    };
    assert_eq!(n, pixels, "one value per pixel");
    check_ranges(&c, &v);
    let packed = pack_and_check_coverage(&c, &v, &geometry.expect("a valid layout"));
    if idempotent(format, ty) {
        let again = c.unpack(&packed).expect("unpack of a packed image");
        let mut repacked = vec![0u8; packed.len()];
        c.pack(&again, &mut repacked).expect("pack again");
        assert_eq!(repacked, packed, "pack(unpack(x)) is not a fixed point");
    }
    check_pack_refusals(&c, &v, extent, pixels);
    if format == PixelFormat::StencilIndex {
        let mut s = Vec::new();
        unpack_stencil(&store, format, ty, w, h, d, &bytes, &mut s).expect("stencil unpack");
        let mut out = vec![0u8; extent];
        pack_stencil(&store, format, ty, w, h, d, &s, &mut out).expect("stencil pack");
    }
    if format == PixelFormat::DepthComponent && !ty.is_packed() && fixed_choice & 1 == 0 {
        check_fixed_depth(&c, &mut inp, extent);
    }
    check_transfer(&v, &transfer, &maps);
}
