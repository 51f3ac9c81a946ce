//! Texture internal formats (OpenGL 1.5 section 3.8.1, tables 3.15 and 3.16).
//!
//! In: the `internalformat` a program passes to glTexImage. Out: the base format it names (which
//! decides the texture environment row, table 3.22) and the bits per component luz really stores.
//!
//! The stored sizes follow the first choice of Mesa's gallium format table (st_format.c) for a
//! software rasterizer that supports every format: RGB5 is B5G5R5X1 (5 bits each), RGBA2 and RGBA4
//! are B4G4R4A4, the unsized and 8-bit formats are 8 bits, the 12- and 16-bit formats are 16 bits,
//! RGB10 is R10G10B10X2, DEPTH_COMPONENT and DEPTH_COMPONENT24 are 24 bits. The generic compressed
//! formats of table 3.17 (GL 1.3) are accepted and stored uncompressed at 8 bits, which the spec
//! allows (GL_TEXTURE_COMPRESSED then reads FALSE). Components a base format
//! does not have store 0 bits, so GL_TEXTURE_ALPHA_SIZE of an RGB texture is 0, as Mesa reports it.

use luz_core::gl;

/// The base internal format of a texture image (table 3.15).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
    DepthComponent,
}

impl BaseFormat {
    /// The token glGetTexLevelParameter would name for this base format.
    pub fn to_gl(self) -> u32 {
        match self {
            BaseFormat::Alpha => gl::ALPHA,
            BaseFormat::Luminance => gl::LUMINANCE,
            BaseFormat::LuminanceAlpha => gl::LUMINANCE_ALPHA,
            BaseFormat::Intensity => gl::INTENSITY,
            BaseFormat::Rgb => gl::RGB,
            BaseFormat::Rgba => gl::RGBA,
            BaseFormat::DepthComponent => gl::DEPTH_COMPONENT,
        }
    }
}

macro_rules! internal_formats {
    ($($name:ident = $token:expr, $base:ident, [$r:expr, $g:expr, $b:expr, $a:expr];)*) => {
        /// Every OpenGL 1.5 colour internal format (with the generic compressed ones), plus the
        /// depth formats of ARB_depth_texture (core in 1.4). `One`..`Four` are the legacy
        /// component counts 1..4.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum InternalFormat { $($name,)* }

        impl InternalFormat {
            /// Decode a glTexImage `internalformat`; `None` is GL_INVALID_VALUE (section 3.8.1).
            pub fn from_gl(e: u32) -> Option<InternalFormat> {
                match e { $(x if x == $token => Some(InternalFormat::$name),)* _ => None }
            }
            /// The token of the format.
            pub fn token(self) -> u32 {
                match self { $(InternalFormat::$name => $token,)* }
            }
            /// The base internal format (table 3.16).
            pub fn base_format(self) -> BaseFormat {
                match self { $(InternalFormat::$name => BaseFormat::$base,)* }
            }
            /// Bits stored per component, in storage order (R, G, B, A). Luminance and intensity
            /// are stored in the R slot, depth in R (see [`InternalFormat::depth_bits`]).
            pub(crate) fn storage_bits(self) -> [u8; 4] {
                match self { $(InternalFormat::$name => [$r, $g, $b, $a],)* }
            }
        }
    };
}

internal_formats! {
    One = 1, Luminance, [8, 0, 0, 0];
    Two = 2, LuminanceAlpha, [8, 0, 0, 8];
    Three = 3, Rgb, [8, 8, 8, 0];
    Four = 4, Rgba, [8, 8, 8, 8];
    Alpha = gl::ALPHA, Alpha, [0, 0, 0, 8];
    Alpha4 = gl::ALPHA4, Alpha, [0, 0, 0, 8];
    Alpha8 = gl::ALPHA8, Alpha, [0, 0, 0, 8];
    Alpha12 = gl::ALPHA12, Alpha, [0, 0, 0, 16];
    Alpha16 = gl::ALPHA16, Alpha, [0, 0, 0, 16];
    Luminance = gl::LUMINANCE, Luminance, [8, 0, 0, 0];
    Luminance4 = gl::LUMINANCE4, Luminance, [8, 0, 0, 0];
    Luminance8 = gl::LUMINANCE8, Luminance, [8, 0, 0, 0];
    Luminance12 = gl::LUMINANCE12, Luminance, [16, 0, 0, 0];
    Luminance16 = gl::LUMINANCE16, Luminance, [16, 0, 0, 0];
    LuminanceAlpha = gl::LUMINANCE_ALPHA, LuminanceAlpha, [8, 0, 0, 8];
    Luminance4Alpha4 = gl::LUMINANCE4_ALPHA4, LuminanceAlpha, [4, 0, 0, 4];
    Luminance6Alpha2 = gl::LUMINANCE6_ALPHA2, LuminanceAlpha, [8, 0, 0, 8];
    Luminance8Alpha8 = gl::LUMINANCE8_ALPHA8, LuminanceAlpha, [8, 0, 0, 8];
    Luminance12Alpha4 = gl::LUMINANCE12_ALPHA4, LuminanceAlpha, [16, 0, 0, 16];
    Luminance12Alpha12 = gl::LUMINANCE12_ALPHA12, LuminanceAlpha, [16, 0, 0, 16];
    Luminance16Alpha16 = gl::LUMINANCE16_ALPHA16, LuminanceAlpha, [16, 0, 0, 16];
    Intensity = gl::INTENSITY, Intensity, [8, 0, 0, 0];
    Intensity4 = gl::INTENSITY4, Intensity, [8, 0, 0, 0];
    Intensity8 = gl::INTENSITY8, Intensity, [8, 0, 0, 0];
    Intensity12 = gl::INTENSITY12, Intensity, [16, 0, 0, 0];
    Intensity16 = gl::INTENSITY16, Intensity, [16, 0, 0, 0];
    Rgb = gl::RGB, Rgb, [8, 8, 8, 0];
    R3G3B2 = gl::R3_G3_B2, Rgb, [3, 3, 2, 0];
    Rgb4 = gl::RGB4, Rgb, [4, 4, 4, 0];
    Rgb5 = gl::RGB5, Rgb, [5, 5, 5, 0];
    Rgb8 = gl::RGB8, Rgb, [8, 8, 8, 0];
    Rgb10 = gl::RGB10, Rgb, [10, 10, 10, 0];
    Rgb12 = gl::RGB12, Rgb, [16, 16, 16, 0];
    Rgb16 = gl::RGB16, Rgb, [16, 16, 16, 0];
    Rgba = gl::RGBA, Rgba, [8, 8, 8, 8];
    Rgba2 = gl::RGBA2, Rgba, [4, 4, 4, 4];
    Rgba4 = gl::RGBA4, Rgba, [4, 4, 4, 4];
    Rgb5A1 = gl::RGB5_A1, Rgba, [5, 5, 5, 1];
    Rgba8 = gl::RGBA8, Rgba, [8, 8, 8, 8];
    Rgb10A2 = gl::RGB10_A2, Rgba, [10, 10, 10, 2];
    Rgba12 = gl::RGBA12, Rgba, [16, 16, 16, 16];
    Rgba16 = gl::RGBA16, Rgba, [16, 16, 16, 16];
    CompressedAlpha = gl::COMPRESSED_ALPHA, Alpha, [0, 0, 0, 8];
    CompressedLuminance = gl::COMPRESSED_LUMINANCE, Luminance, [8, 0, 0, 0];
    CompressedLuminanceAlpha = gl::COMPRESSED_LUMINANCE_ALPHA, LuminanceAlpha, [8, 0, 0, 8];
    CompressedIntensity = gl::COMPRESSED_INTENSITY, Intensity, [8, 0, 0, 0];
    CompressedRgb = gl::COMPRESSED_RGB, Rgb, [8, 8, 8, 0];
    CompressedRgba = gl::COMPRESSED_RGBA, Rgba, [8, 8, 8, 8];
    DepthComponent = gl::DEPTH_COMPONENT, DepthComponent, [0, 0, 0, 0];
    DepthComponent16 = gl::DEPTH_COMPONENT16, DepthComponent, [0, 0, 0, 0];
    DepthComponent24 = gl::DEPTH_COMPONENT24, DepthComponent, [0, 0, 0, 0];
    DepthComponent32 = gl::DEPTH_COMPONENT32, DepthComponent, [0, 0, 0, 0];
}

impl InternalFormat {
    /// The value GL_TEXTURE_INTERNAL_FORMAT reports: what the program asked for, except that a
    /// generic compressed format is replaced by its base internal format, since luz has no
    /// specific compressed format to choose (GL 1.5 section 3.8.1).
    pub fn to_gl(self) -> u32 {
        use InternalFormat::*;
        match self {
            CompressedAlpha => gl::ALPHA,
            CompressedLuminance => gl::LUMINANCE,
            CompressedLuminanceAlpha => gl::LUMINANCE_ALPHA,
            CompressedIntensity => gl::INTENSITY,
            CompressedRgb => gl::RGB,
            CompressedRgba => gl::RGBA,
            f => f.token(),
        }
    }
}

/// The component sizes glGetTexLevelParameter reports (GL_TEXTURE_RED_SIZE and its siblings).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ComponentSizes {
    pub red: u8,
    pub green: u8,
    pub blue: u8,
    pub alpha: u8,
    pub luminance: u8,
    pub intensity: u8,
    pub depth: u8,
}

impl InternalFormat {
    /// Bits of depth stored (0 for colour formats).
    pub fn depth_bits(self) -> u8 {
        match self {
            InternalFormat::DepthComponent16 => 16,
            InternalFormat::DepthComponent | InternalFormat::DepthComponent24 => 24,
            InternalFormat::DepthComponent32 => 32,
            _ => 0,
        }
    }

    /// What luz really stores for each component GL names.
    pub fn component_sizes(self) -> ComponentSizes {
        let [r, g, b, a] = self.storage_bits();
        let mut s = ComponentSizes { depth: self.depth_bits(), ..ComponentSizes::default() };
        match self.base_format() {
            BaseFormat::Alpha => s.alpha = a,
            BaseFormat::Luminance => s.luminance = r,
            BaseFormat::LuminanceAlpha => {
                s.luminance = r;
                s.alpha = a;
            }
            BaseFormat::Intensity => s.intensity = r,
            BaseFormat::Rgb => {
                s.red = r;
                s.green = g;
                s.blue = b;
            }
            BaseFormat::Rgba => {
                s.red = r;
                s.green = g;
                s.blue = b;
                s.alpha = a;
            }
            BaseFormat::DepthComponent => {}
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_and_reports_tokens() {
        assert_eq!(InternalFormat::from_gl(3), Some(InternalFormat::Three));
        assert_eq!(InternalFormat::from_gl(gl::RGB5_A1), Some(InternalFormat::Rgb5A1));
        assert_eq!(InternalFormat::from_gl(5), None);
        assert_eq!(InternalFormat::from_gl(gl::RGBA), Some(InternalFormat::Rgba));
        assert_eq!(InternalFormat::Luminance12Alpha4.to_gl(), gl::LUMINANCE12_ALPHA4);
        assert_eq!(InternalFormat::CompressedRgba.to_gl(), gl::RGBA);
        assert_eq!(InternalFormat::CompressedIntensity.to_gl(), gl::INTENSITY);
        assert_eq!(InternalFormat::Two.base_format(), BaseFormat::LuminanceAlpha);
        assert_eq!(InternalFormat::DepthComponent24.base_format(), BaseFormat::DepthComponent);
        assert_eq!(InternalFormat::from_gl(gl::COMPRESSED_INTENSITY), Some(InternalFormat::CompressedIntensity));
        assert_eq!(InternalFormat::CompressedIntensity.base_format(), BaseFormat::Intensity);
        assert_eq!(InternalFormat::from_gl(gl::COMPRESSED_RGB_S3TC_DXT1_EXT), None);
    }

    #[test]
    fn sizes_are_what_is_stored() {
        let s = InternalFormat::Rgb5.component_sizes();
        assert_eq!((s.red, s.green, s.blue, s.alpha), (5, 5, 5, 0));
        let s = InternalFormat::Rgba2.component_sizes();
        assert_eq!((s.red, s.alpha), (4, 4));
        let s = InternalFormat::Luminance12Alpha4.component_sizes();
        assert_eq!((s.luminance, s.alpha, s.red), (16, 16, 0));
        let s = InternalFormat::Intensity4.component_sizes();
        assert_eq!((s.intensity, s.luminance, s.red), (8, 0, 0));
        assert_eq!(InternalFormat::DepthComponent.component_sizes().depth, 24);
        assert_eq!(InternalFormat::R3G3B2.component_sizes().blue, 2);
    }
}
