//! External pixel formats and types (OpenGL 1.5 section 3.6.4, tables 3.5 to 3.8).
//!
//! In: the `format` and `type` enums of a pixel command. Out: typed [`PixelFormat`] and
//! [`PixelType`], what each element of a group means ([`Slot`]), element sizes, the bit fields of
//! the packed types, and [`check_format_type`], the legality of a pair.
//! Invariant: the unpack and pack code only see pairs that [`check_format_type`] accepted.

use luz_core::{gl, GlError, GlResult};

/// The `format` of a pixel rectangle in client memory (table 3.6).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PixelFormat {
    ColorIndex,
    StencilIndex,
    DepthComponent,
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
}

/// The `type` of a pixel rectangle in client memory (tables 3.5 and 3.8).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PixelType {
    UnsignedByte,
    Byte,
    UnsignedShort,
    Short,
    UnsignedInt,
    Int,
    Float,
    Bitmap,
    UnsignedByte3_3_2,
    UnsignedByte2_3_3Rev,
    UnsignedShort5_6_5,
    UnsignedShort5_6_5Rev,
    UnsignedShort4_4_4_4,
    UnsignedShort4_4_4_4Rev,
    UnsignedShort5_5_5_1,
    UnsignedShort1_5_5_5Rev,
    UnsignedInt8_8_8_8,
    UnsignedInt8_8_8_8Rev,
    UnsignedInt10_10_10_2,
    UnsignedInt2_10_10_10Rev,
}

/// What one element (or one packed bit field) of a group holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Slot {
    R,
    G,
    B,
    A,
    /// Luminance: R = G = B = L on unpack (section 3.6.4, "Conversion to RGB").
    L,
    /// A colour or stencil index.
    Index,
    Depth,
}

/// One bit field of a packed type: the bits `shift .. shift + bits` of the unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Field {
    pub shift: u32,
    pub bits: u32,
}

impl PixelFormat {
    /// Every format of table 3.6, for sweeps and fuzzing.
    pub const ALL: [PixelFormat; 13] = [
        PixelFormat::ColorIndex,
        PixelFormat::StencilIndex,
        PixelFormat::DepthComponent,
        PixelFormat::Red,
        PixelFormat::Green,
        PixelFormat::Blue,
        PixelFormat::Alpha,
        PixelFormat::Rgb,
        PixelFormat::Rgba,
        PixelFormat::Bgr,
        PixelFormat::Bgra,
        PixelFormat::Luminance,
        PixelFormat::LuminanceAlpha,
    ];

    pub fn from_gl(e: u32) -> Option<PixelFormat> {
        use PixelFormat::*;
        Some(match e {
            gl::COLOR_INDEX => ColorIndex,
            gl::STENCIL_INDEX => StencilIndex,
            gl::DEPTH_COMPONENT => DepthComponent,
            gl::RED => Red,
            gl::GREEN => Green,
            gl::BLUE => Blue,
            gl::ALPHA => Alpha,
            gl::RGB => Rgb,
            gl::RGBA => Rgba,
            gl::BGR => Bgr,
            gl::BGRA => Bgra,
            gl::LUMINANCE => Luminance,
            gl::LUMINANCE_ALPHA => LuminanceAlpha,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> u32 {
        use PixelFormat::*;
        match self {
            ColorIndex => gl::COLOR_INDEX,
            StencilIndex => gl::STENCIL_INDEX,
            DepthComponent => gl::DEPTH_COMPONENT,
            Red => gl::RED,
            Green => gl::GREEN,
            Blue => gl::BLUE,
            Alpha => gl::ALPHA,
            Rgb => gl::RGB,
            Rgba => gl::RGBA,
            Bgr => gl::BGR,
            Bgra => gl::BGRA,
            Luminance => gl::LUMINANCE,
            LuminanceAlpha => gl::LUMINANCE_ALPHA,
        }
    }

    /// The meaning of each element of a group, in memory order (table 3.6). For a packed type the
    /// same order names the bit fields, "first" to "fourth" (tables 3.9 to 3.11).
    pub(crate) fn slots(self) -> &'static [Slot] {
        use PixelFormat::*;
        use Slot::*;
        match self {
            ColorIndex | StencilIndex => &[Index],
            DepthComponent => &[Depth],
            Red => &[R],
            Green => &[G],
            Blue => &[B],
            Alpha => &[A],
            Rgb => &[R, G, B],
            Rgba => &[R, G, B, A],
            Bgr => &[B, G, R],
            Bgra => &[B, G, R, A],
            Luminance => &[L],
            LuminanceAlpha => &[L, A],
        }
    }

    /// Elements per group (table 3.6).
    pub fn components(self) -> usize {
        self.slots().len()
    }

    /// Whether groups of this format are colour components (not indices, depth or stencil).
    pub fn is_color(self) -> bool {
        !matches!(
            self,
            PixelFormat::ColorIndex | PixelFormat::StencilIndex | PixelFormat::DepthComponent
        )
    }

    /// Whether groups of this format are single indices (COLOR_INDEX or STENCIL_INDEX).
    pub fn is_index(self) -> bool {
        matches!(self, PixelFormat::ColorIndex | PixelFormat::StencilIndex)
    }
}

impl PixelType {
    /// Every type of tables 3.5 and 3.8, for sweeps and fuzzing.
    pub const ALL: [PixelType; 20] = [
        PixelType::UnsignedByte,
        PixelType::Byte,
        PixelType::UnsignedShort,
        PixelType::Short,
        PixelType::UnsignedInt,
        PixelType::Int,
        PixelType::Float,
        PixelType::Bitmap,
        PixelType::UnsignedByte3_3_2,
        PixelType::UnsignedByte2_3_3Rev,
        PixelType::UnsignedShort5_6_5,
        PixelType::UnsignedShort5_6_5Rev,
        PixelType::UnsignedShort4_4_4_4,
        PixelType::UnsignedShort4_4_4_4Rev,
        PixelType::UnsignedShort5_5_5_1,
        PixelType::UnsignedShort1_5_5_5Rev,
        PixelType::UnsignedInt8_8_8_8,
        PixelType::UnsignedInt8_8_8_8Rev,
        PixelType::UnsignedInt10_10_10_2,
        PixelType::UnsignedInt2_10_10_10Rev,
    ];

    pub fn from_gl(e: u32) -> Option<PixelType> {
        use PixelType::*;
        Some(match e {
            gl::UNSIGNED_BYTE => UnsignedByte,
            gl::BYTE => Byte,
            gl::UNSIGNED_SHORT => UnsignedShort,
            gl::SHORT => Short,
            gl::UNSIGNED_INT => UnsignedInt,
            gl::INT => Int,
            gl::FLOAT => Float,
            gl::BITMAP => Bitmap,
            gl::UNSIGNED_BYTE_3_3_2 => UnsignedByte3_3_2,
            gl::UNSIGNED_BYTE_2_3_3_REV => UnsignedByte2_3_3Rev,
            gl::UNSIGNED_SHORT_5_6_5 => UnsignedShort5_6_5,
            gl::UNSIGNED_SHORT_5_6_5_REV => UnsignedShort5_6_5Rev,
            gl::UNSIGNED_SHORT_4_4_4_4 => UnsignedShort4_4_4_4,
            gl::UNSIGNED_SHORT_4_4_4_4_REV => UnsignedShort4_4_4_4Rev,
            gl::UNSIGNED_SHORT_5_5_5_1 => UnsignedShort5_5_5_1,
            gl::UNSIGNED_SHORT_1_5_5_5_REV => UnsignedShort1_5_5_5Rev,
            gl::UNSIGNED_INT_8_8_8_8 => UnsignedInt8_8_8_8,
            gl::UNSIGNED_INT_8_8_8_8_REV => UnsignedInt8_8_8_8Rev,
            gl::UNSIGNED_INT_10_10_10_2 => UnsignedInt10_10_10_2,
            gl::UNSIGNED_INT_2_10_10_10_REV => UnsignedInt2_10_10_10Rev,
            _ => return None,
        })
    }

    pub fn to_gl(self) -> u32 {
        use PixelType::*;
        match self {
            UnsignedByte => gl::UNSIGNED_BYTE,
            Byte => gl::BYTE,
            UnsignedShort => gl::UNSIGNED_SHORT,
            Short => gl::SHORT,
            UnsignedInt => gl::UNSIGNED_INT,
            Int => gl::INT,
            Float => gl::FLOAT,
            Bitmap => gl::BITMAP,
            UnsignedByte3_3_2 => gl::UNSIGNED_BYTE_3_3_2,
            UnsignedByte2_3_3Rev => gl::UNSIGNED_BYTE_2_3_3_REV,
            UnsignedShort5_6_5 => gl::UNSIGNED_SHORT_5_6_5,
            UnsignedShort5_6_5Rev => gl::UNSIGNED_SHORT_5_6_5_REV,
            UnsignedShort4_4_4_4 => gl::UNSIGNED_SHORT_4_4_4_4,
            UnsignedShort4_4_4_4Rev => gl::UNSIGNED_SHORT_4_4_4_4_REV,
            UnsignedShort5_5_5_1 => gl::UNSIGNED_SHORT_5_5_5_1,
            UnsignedShort1_5_5_5Rev => gl::UNSIGNED_SHORT_1_5_5_5_REV,
            UnsignedInt8_8_8_8 => gl::UNSIGNED_INT_8_8_8_8,
            UnsignedInt8_8_8_8Rev => gl::UNSIGNED_INT_8_8_8_8_REV,
            UnsignedInt10_10_10_2 => gl::UNSIGNED_INT_10_10_10_2,
            UnsignedInt2_10_10_10Rev => gl::UNSIGNED_INT_2_10_10_10_REV,
        }
    }

    /// Size in bytes of one element, or of one packed unit; 0 for BITMAP, whose elements are bits.
    pub fn size(self) -> usize {
        use PixelType::*;
        match self {
            Bitmap => 0,
            UnsignedByte | Byte | UnsignedByte3_3_2 | UnsignedByte2_3_3Rev => 1,
            UnsignedShort
            | Short
            | UnsignedShort5_6_5
            | UnsignedShort5_6_5Rev
            | UnsignedShort4_4_4_4
            | UnsignedShort4_4_4_4Rev
            | UnsignedShort5_5_5_1
            | UnsignedShort1_5_5_5Rev => 2,
            UnsignedInt
            | Int
            | Float
            | UnsignedInt8_8_8_8
            | UnsignedInt8_8_8_8Rev
            | UnsignedInt10_10_10_2
            | UnsignedInt2_10_10_10Rev => 4,
        }
    }

    /// Whether one unit of this type holds a whole group (table 3.8).
    pub fn is_packed(self) -> bool {
        self.fields().is_some()
    }

    /// The bit fields of a packed type, "first" component first (tables 3.9, 3.10, 3.11).
    pub(crate) fn fields(self) -> Option<&'static [Field]> {
        use Field as F;
        use PixelType::*;
        Some(match self {
            UnsignedByte3_3_2 => &[
                F { shift: 5, bits: 3 },
                F { shift: 2, bits: 3 },
                F { shift: 0, bits: 2 },
            ],
            UnsignedByte2_3_3Rev => &[
                F { shift: 0, bits: 3 },
                F { shift: 3, bits: 3 },
                F { shift: 6, bits: 2 },
            ],
            UnsignedShort5_6_5 => &[
                F { shift: 11, bits: 5 },
                F { shift: 5, bits: 6 },
                F { shift: 0, bits: 5 },
            ],
            UnsignedShort5_6_5Rev => &[
                F { shift: 0, bits: 5 },
                F { shift: 5, bits: 6 },
                F { shift: 11, bits: 5 },
            ],
            UnsignedShort4_4_4_4 => &[
                F { shift: 12, bits: 4 },
                F { shift: 8, bits: 4 },
                F { shift: 4, bits: 4 },
                F { shift: 0, bits: 4 },
            ],
            UnsignedShort4_4_4_4Rev => &[
                F { shift: 0, bits: 4 },
                F { shift: 4, bits: 4 },
                F { shift: 8, bits: 4 },
                F { shift: 12, bits: 4 },
            ],
            UnsignedShort5_5_5_1 => &[
                F { shift: 11, bits: 5 },
                F { shift: 6, bits: 5 },
                F { shift: 1, bits: 5 },
                F { shift: 0, bits: 1 },
            ],
            UnsignedShort1_5_5_5Rev => &[
                F { shift: 0, bits: 5 },
                F { shift: 5, bits: 5 },
                F { shift: 10, bits: 5 },
                F { shift: 15, bits: 1 },
            ],
            UnsignedInt8_8_8_8 => &[
                F { shift: 24, bits: 8 },
                F { shift: 16, bits: 8 },
                F { shift: 8, bits: 8 },
                F { shift: 0, bits: 8 },
            ],
            UnsignedInt8_8_8_8Rev => &[
                F { shift: 0, bits: 8 },
                F { shift: 8, bits: 8 },
                F { shift: 16, bits: 8 },
                F { shift: 24, bits: 8 },
            ],
            UnsignedInt10_10_10_2 => &[
                F {
                    shift: 22,
                    bits: 10,
                },
                F {
                    shift: 12,
                    bits: 10,
                },
                F { shift: 2, bits: 10 },
                F { shift: 0, bits: 2 },
            ],
            UnsignedInt2_10_10_10Rev => &[
                F { shift: 0, bits: 10 },
                F {
                    shift: 10,
                    bits: 10,
                },
                F {
                    shift: 20,
                    bits: 10,
                },
                F { shift: 30, bits: 2 },
            ],
            _ => return None,
        })
    }
}

/// Bytes one pixel group occupies in client memory; 0 for BITMAP (a group is one bit).
pub fn bytes_per_group(format: PixelFormat, ty: PixelType) -> usize {
    if ty.is_packed() {
        ty.size()
    } else {
        ty.size() * format.components()
    }
}

/// Whether `ty` may be used with `format` (section 3.6.4 and table 3.8; the error lists of
/// glDrawPixels, glReadPixels and glTexImage).
///
/// - A packed type whose component count or order does not match the format is
///   `InvalidOperation`: UNSIGNED_BYTE_3_3_2, _2_3_3_REV, UNSIGNED_SHORT_5_6_5 and _5_6_5_REV take
///   RGB only (BGR has no packed types); the 4-component packed types take RGBA or BGRA only.
///   This check comes first, so DEPTH_COMPONENT or STENCIL_INDEX with a packed type is
///   `InvalidOperation` too, as in Mesa.
/// - BITMAP with a format other than COLOR_INDEX or STENCIL_INDEX is `InvalidEnum`.
///
/// Every other pair of a GL 1.5 format and type is legal here. Which formats a command accepts
/// at all (no STENCIL_INDEX for glTexImage, no COLOR_INDEX in RGBA mode for glReadPixels) is
/// the command's own check.
pub fn check_format_type(format: PixelFormat, ty: PixelType) -> GlResult {
    use PixelFormat::*;
    use PixelType::*;
    match ty {
        UnsignedByte3_3_2 | UnsignedByte2_3_3Rev | UnsignedShort5_6_5 | UnsignedShort5_6_5Rev => {
            if format != Rgb {
                return Err(GlError::InvalidOperation);
            }
        }
        UnsignedShort4_4_4_4
        | UnsignedShort4_4_4_4Rev
        | UnsignedShort5_5_5_1
        | UnsignedShort1_5_5_5Rev
        | UnsignedInt8_8_8_8
        | UnsignedInt8_8_8_8Rev
        | UnsignedInt10_10_10_2
        | UnsignedInt2_10_10_10Rev => {
            if !matches!(format, Rgba | Bgra) {
                return Err(GlError::InvalidOperation);
            }
        }
        Bitmap => {
            if !format.is_index() {
                return Err(GlError::InvalidEnum);
            }
        }
        UnsignedByte | Byte | UnsignedShort | Short | UnsignedInt | Int | Float => {}
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn enums_round_trip_through_gl() {
        for fmt in PixelFormat::ALL {
            assert_eq!(PixelFormat::from_gl(fmt.to_gl()), Some(fmt));
        }
        for ty in PixelType::ALL {
            assert_eq!(PixelType::from_gl(ty.to_gl()), Some(ty));
        }
        assert_eq!(PixelFormat::from_gl(gl::UNSIGNED_BYTE), None);
        assert_eq!(PixelType::from_gl(gl::DOUBLE), None);
        assert_eq!(PixelType::from_gl(gl::GL_2_BYTES), None);
    }

    #[test]
    fn packed_fields_fill_their_unit_exactly() {
        for ty in PixelType::ALL {
            if let Some(fields) = ty.fields() {
                let mut used = 0u64;
                for fl in fields {
                    let m = ((1u64 << fl.bits) - 1) << fl.shift;
                    assert_eq!(used & m, 0, "{ty:?} fields overlap");
                    used |= m;
                }
                assert_eq!(
                    used,
                    (1u64 << (8 * ty.size())) - 1,
                    "{ty:?} leaves bits unused"
                );
            }
        }
    }

    #[test]
    fn format_type_legality() {
        use PixelFormat::*;
        use PixelType::*;
        assert_eq!(check_format_type(Rgb, UnsignedShort5_6_5), Ok(()));
        assert_eq!(check_format_type(Rgb, UnsignedByte2_3_3Rev), Ok(()));
        assert_eq!(
            check_format_type(Bgr, UnsignedShort5_6_5),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            check_format_type(Rgba, UnsignedShort5_6_5),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(check_format_type(Bgra, UnsignedInt8_8_8_8Rev), Ok(()));
        assert_eq!(check_format_type(Rgba, UnsignedInt10_10_10_2), Ok(()));
        assert_eq!(
            check_format_type(Rgb, UnsignedShort4_4_4_4),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            check_format_type(DepthComponent, UnsignedInt8_8_8_8),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(
            check_format_type(Luminance, UnsignedByte3_3_2),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(check_format_type(Rgba, Bitmap), Err(GlError::InvalidEnum));
        assert_eq!(
            check_format_type(DepthComponent, Bitmap),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(check_format_type(StencilIndex, Bitmap), Ok(()));
        assert_eq!(check_format_type(ColorIndex, Bitmap), Ok(()));
        assert_eq!(check_format_type(LuminanceAlpha, Float), Ok(()));
        assert_eq!(check_format_type(StencilIndex, Float), Ok(()));
        // Count the legal pairs: 13 formats x 7 plain types, 2 index formats with BITMAP,
        // RGB with 4 packed types, RGBA and BGRA with 8 each.
        let legal = PixelFormat::ALL
            .iter()
            .flat_map(|&fm| PixelType::ALL.iter().map(move |&t| (fm, t)))
            .filter(|&(fm, t)| check_format_type(fm, t).is_ok())
            .count();
        assert_eq!(legal, 13 * 7 + 2 + 4 + 16);
    }

    #[test]
    fn group_sizes() {
        assert_eq!(
            bytes_per_group(PixelFormat::Rgba, PixelType::UnsignedByte),
            4
        );
        assert_eq!(bytes_per_group(PixelFormat::Bgr, PixelType::Float), 12);
        assert_eq!(
            bytes_per_group(PixelFormat::Rgba, PixelType::UnsignedShort4_4_4_4),
            2
        );
        assert_eq!(
            bytes_per_group(PixelFormat::LuminanceAlpha, PixelType::Short),
            4
        );
        assert_eq!(
            bytes_per_group(PixelFormat::StencilIndex, PixelType::Bitmap),
            0
        );
    }
}
