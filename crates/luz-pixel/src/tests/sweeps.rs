//! Sweeps: round trips over every legal format x type pair, error cases, empty images, and
//! random stores and sizes that must never panic.

use super::*;
use crate::*;
use luz_core::GlError;
use PixelFormat::*;
use PixelType::*;

const COLOR_FORMATS: [PixelFormat; 10] = [
    Red,
    Green,
    Blue,
    Alpha,
    Rgb,
    Rgba,
    Bgr,
    Bgra,
    Luminance,
    LuminanceAlpha,
];

/// Bytes that are a valid image of any type: for FLOAT, replace each element by a finite value
/// so that equality of floats means equality of bits.
fn sweep_bytes(rng: &mut Lcg, ty: PixelType, n: usize) -> Vec<u8> {
    let mut b = rng.bytes(n);
    if ty == Float {
        for (i, e) in b.chunks_exact_mut(4).enumerate() {
            e.copy_from_slice(&((i as f32) * 0.37 - 3.0).to_ne_bytes());
        }
    }
    b
}

/// 32-bit integers pass through an f32 with a 24-bit significand: after a round trip each one
/// is within 2^32 * 2^-24 / 2 = 128 of where it started (allow twice that for the two roundings).
fn assert_close_u32(a: &[u8], b: &[u8], ty: PixelType) {
    for (x, y) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        let (x, y) = (
            u32::from_ne_bytes(x.try_into().unwrap()),
            u32::from_ne_bytes(y.try_into().unwrap()),
        );
        let diff = if ty == Int {
            (x as i32 as i64 - y as i32 as i64).abs()
        } else {
            (x as i64 - y as i64).abs()
        };
        assert!(diff <= 256, "{ty:?}: {x:#x} came back as {y:#x}");
    }
}

#[test]
fn every_color_pair_round_trips_bytes_and_values() {
    // Unpack arbitrary bytes, pack them back through a different store, unpack again: the
    // bytes come back unchanged and so do the values. Luminance packs with L = R here, since
    // GL 1.5's L = R + G + B makes an unpacked L come back as 3L.
    let lum = PackLuminance::FromRed;
    let mut rng = Lcg(7);
    let unpack_store = PixelStore {
        alignment: 8,
        row_length: 7,
        skip_pixels: 1,
        skip_rows: 1,
        ..PixelStore::default()
    };
    let pack_store = PixelStore {
        alignment: 2,
        skip_pixels: 2,
        swap_bytes: true,
        ..PixelStore::default()
    };
    let (w, h) = (5, 3);
    let mut tested = 0;
    for fmt in COLOR_FORMATS {
        for ty in PixelType::ALL {
            if check_format_type(fmt, ty).is_err() {
                continue;
            }
            tested += 1;
            let n = image_extent(&unpack_store, fmt, ty, w, h, 1).unwrap();
            let src = sweep_bytes(&mut rng, ty, n);
            let mut px = Vec::new();
            unpack_rgba(&unpack_store, fmt, ty, w, h, 1, &src, &mut px).unwrap();
            assert_eq!(px.len(), 15);
            let m = image_extent(&pack_store, fmt, ty, w, h, 1).unwrap();
            let mut packed = vec![0u8; m];
            pack_rgba_with(&pack_store, fmt, ty, w, h, 1, &px, &mut packed, lum).unwrap();
            let mut again = Vec::new();
            unpack_rgba(&pack_store, fmt, ty, w, h, 1, &packed, &mut again).unwrap();
            assert_eq!(px, again, "{fmt:?} {ty:?}: values");
            let mut repacked = vec![0u8; n];
            pack_rgba_with(&unpack_store, fmt, ty, w, h, 1, &again, &mut repacked, lum).unwrap();
            let lay = ImageLayout::new(&unpack_store, fmt, ty, w, h, 1).unwrap();
            for y in 0..3 {
                let r = lay.row_start(y, 0);
                let len = 5 * lay.group_bytes;
                if matches!(ty, UnsignedInt | Int) {
                    assert_close_u32(&src[r..r + len], &repacked[r..r + len], ty);
                } else {
                    assert_eq!(
                        src[r..r + len],
                        repacked[r..r + len],
                        "{fmt:?} {ty:?}: bytes of row {y}"
                    );
                }
            }
        }
    }
    assert_eq!(tested, 10 * 7 + 4 + 16);
}

#[test]
fn depth_and_index_round_trips() {
    let mut rng = Lcg(11);
    let s = PixelStore {
        alignment: 4,
        row_length: 6,
        skip_rows: 2,
        ..PixelStore::default()
    };
    for ty in [UnsignedByte, UnsignedShort, UnsignedInt] {
        let n = image_extent(&s, DepthComponent, ty, 4, 2, 1).unwrap();
        let src = rng.bytes(n);
        let mut z = Vec::new();
        unpack_depth(&s, DepthComponent, ty, 4, 2, 1, &src, &mut z).unwrap();
        let mut dst = src.clone();
        pack_depth(&s, DepthComponent, ty, 4, 2, 1, &z, &mut dst).unwrap();
        if ty == UnsignedInt {
            assert_close_u32(&src, &dst, ty);
        } else {
            assert_eq!(src, dst, "depth {ty:?}");
        }
    }
    for ty in [UnsignedByte, UnsignedShort, UnsignedInt, Bitmap] {
        let n = image_extent(&s, StencilIndex, ty, 4, 2, 1).unwrap();
        let src = rng.bytes(n);
        let mut idx = Vec::new();
        unpack_stencil(&s, StencilIndex, ty, 4, 2, 1, &src, &mut idx).unwrap();
        let mut dst = src.clone();
        pack_stencil(&s, StencilIndex, ty, 4, 2, 1, &idx, &mut dst).unwrap();
        assert_eq!(src, dst, "stencil {ty:?}");
    }
}

#[test]
fn errors_change_nothing() {
    let s = PixelStore::default();
    let mut out = vec![[9.0; 4]];
    let data = [0u8; 64];
    assert_eq!(
        unpack_rgba(&s, Bgr, UnsignedShort5_6_5, 1, 1, 1, &data, &mut out),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        unpack_rgba(&s, Rgba, Bitmap, 1, 1, 1, &data, &mut out),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        unpack_rgba(&s, DepthComponent, Float, 1, 1, 1, &data, &mut out),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        unpack_rgba(&s, Rgba, UnsignedByte, -1, 1, 1, &data, &mut out),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        unpack_rgba(
            &s,
            Rgba,
            UnsignedByte,
            i32::MAX,
            i32::MAX,
            i32::MAX,
            &data,
            &mut out
        ),
        Err(GlError::OutOfMemory)
    );
    assert_eq!(
        unpack_rgba(&s, Rgba, UnsignedByte, 5, 5, 1, &data, &mut out),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(out, vec![[9.0; 4]]);
    let mut z = vec![5.0];
    assert_eq!(
        unpack_depth(&s, Rgba, Float, 1, 1, 1, &data, &mut z),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        unpack_depth(
            &s,
            DepthComponent,
            UnsignedShort5_6_5,
            1,
            1,
            1,
            &data,
            &mut z
        ),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(z, vec![5.0]);
    let mut idx = vec![];
    assert_eq!(
        unpack_stencil(&s, ColorIndex, UnsignedByte, 1, 1, 1, &data, &mut idx),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        unpack_index(&s, Luminance, UnsignedByte, 1, 1, 1, &data, &mut idx),
        Err(GlError::InvalidOperation)
    );
    let mut dst = [0x55u8; 16];
    // Too few pixels, too small a buffer, wrong kinds: nothing written.
    assert_eq!(
        pack_rgba(&s, Rgba, UnsignedByte, 2, 1, 1, &[[1.0; 4]], &mut dst),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        pack_rgba(&s, Rgba, UnsignedByte, 5, 1, 1, &[[1.0; 4]; 5], &mut dst),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        pack_rgba(
            &s,
            StencilIndex,
            UnsignedByte,
            1,
            1,
            1,
            &[[1.0; 4]],
            &mut dst
        ),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        pack_depth(&s, Rgba, UnsignedByte, 1, 1, 1, &[1.0], &mut dst),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        pack_index(&s, Rgba, UnsignedByte, 1, 1, 1, &[1], &mut dst),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        pack_stencil(&s, ColorIndex, UnsignedByte, 1, 1, 1, &[1], &mut dst),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        pack_rgba(
            &s,
            Rgb,
            UnsignedShort4_4_4_4,
            1,
            1,
            1,
            &[[1.0; 4]],
            &mut dst
        ),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(dst, [0x55; 16]);
}

#[test]
fn images_over_max_unpack_pixels_are_out_of_memory_before_allocating() {
    // A BITMAP image of 2^15 x (2^13 + 1) pixels is 32 MiB of client bytes but would be 1 GiB
    // of indices: one row past MAX_UNPACK_PIXELS, refused before any reservation.
    let s = PixelStore::default();
    let (w, h) = (1 << 15, (1 << 13) + 1);
    assert!(w as usize * h as usize > MAX_UNPACK_PIXELS);
    let n = image_extent(&s, ColorIndex, Bitmap, w, h, 1).unwrap();
    let data = vec![0u8; n];
    let mut idx = vec![7u32];
    assert_eq!(
        unpack_index(&s, ColorIndex, Bitmap, w, h, 1, &data, &mut idx),
        Err(GlError::OutOfMemory)
    );
    assert_eq!(
        unpack_stencil(&s, StencilIndex, Bitmap, w, h, 1, &data, &mut idx),
        Err(GlError::OutOfMemory)
    );
    assert_eq!(idx, vec![7], "nothing changed");
    assert!(idx.capacity() < 1 << 20, "nothing reserved");
}

#[test]
fn empty_images_are_fine_with_no_data() {
    let s = PixelStore {
        skip_rows: 1000,
        skip_images: 7,
        ..PixelStore::default()
    };
    let mut out = vec![[1.0; 4]];
    unpack_rgba(&s, Rgba, UnsignedByte, 0, 100, 3, &[], &mut out).unwrap();
    assert!(out.is_empty());
    pack_rgba(&s, Rgba, UnsignedByte, 100, 0, 1, &[], &mut []).unwrap();
    pack_index(&s, ColorIndex, Bitmap, 0, 3, 1, &[], &mut []).unwrap();
    let mut idx = vec![1];
    unpack_index(&s, ColorIndex, Bitmap, 8, 8, 0, &[], &mut idx).unwrap();
    assert!(idx.is_empty());
}

#[test]
fn random_stores_and_sizes_never_panic() {
    // Each call either succeeds or fails cleanly; with data of exactly image_extent bytes every
    // legal call succeeds, and with one byte less every non-empty one fails.
    let mut rng = Lcg(99);
    let mut pick = |n: usize| rng.byte() as usize % n;
    for _ in 0..3000 {
        let store = PixelStore {
            swap_bytes: pick(2) == 1,
            lsb_first: pick(2) == 1,
            row_length: [0, 0, 1, 3, 9][pick(5)],
            image_height: [0, 0, 1, 4][pick(4)],
            skip_rows: pick(3) as i32,
            skip_pixels: pick(10) as i32,
            skip_images: pick(2) as i32,
            alignment: [1, 2, 4, 8][pick(4)],
        };
        let fmt = PixelFormat::ALL[pick(13)];
        let ty = PixelType::ALL[pick(20)];
        let (w, h, d) = (pick(6) as i32, pick(4) as i32, pick(3) as i32);
        let legal = check_format_type(fmt, ty).is_ok();
        let n = match image_extent(&store, fmt, ty, w, h, d) {
            Ok(n) => n,
            Err(e) => {
                assert_eq!(Err(e), check_format_type(fmt, ty));
                0
            }
        };
        let count = (w * h * d) as usize;
        let data = vec![0x5Au8; n];
        let mut out_rgba = Vec::new();
        let mut out_f = Vec::new();
        let mut out_u = Vec::new();
        let results = [
            unpack_rgba(&store, fmt, ty, w, h, d, &data, &mut out_rgba),
            unpack_depth(&store, fmt, ty, w, h, d, &data, &mut out_f),
            unpack_index(&store, fmt, ty, w, h, d, &data, &mut out_u),
            unpack_depth_fixed(&store, fmt, ty, w, h, d, &data, 24, &mut out_u),
        ];
        let ok = results.iter().filter(|r| r.is_ok()).count();
        // A legal pair belongs to exactly one kind; unpack_depth and unpack_depth_fixed agree.
        let expect = if !legal {
            0
        } else if fmt == DepthComponent {
            2
        } else {
            1
        };
        assert_eq!(
            ok, expect,
            "{store:?} {fmt:?} {ty:?} {w}x{h}x{d}: {results:?}"
        );
        let mut dst = data.clone();
        let px = vec![[0.25f32, 0.5, 0.75, 1.0]; count];
        let z = vec![0.5f32; count];
        let idx = vec![3u32; count];
        let packs = [
            pack_rgba(&store, fmt, ty, w, h, d, &px, &mut dst),
            pack_depth(&store, fmt, ty, w, h, d, &z, &mut dst),
            pack_index(&store, fmt, ty, w, h, d, &idx, &mut dst),
            pack_depth_fixed(&store, fmt, ty, w, h, d, &idx, 16, &mut dst),
        ];
        assert_eq!(packs.iter().filter(|r| r.is_ok()).count(), expect);
        if legal && n > 0 {
            let short = &data[..n - 1];
            assert!(unpack_rgba(&store, fmt, ty, w, h, d, short, &mut out_rgba).is_err());
            assert!(unpack_index(&store, fmt, ty, w, h, d, short, &mut out_u).is_err());
            assert!(unpack_depth(&store, fmt, ty, w, h, d, short, &mut out_f).is_err());
        }
    }
}
