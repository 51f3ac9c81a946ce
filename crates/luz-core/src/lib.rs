//! The vocabulary every luz crate shares.
//!
//! - [`math`]: vectors and column-major 4x4 matrices.
//! - [`GlError`]: the errors of OpenGL 1.5 section 2.5, as a typed value the engine returns
//!   and the C boundary records (the first one sticks until glGetError reads it).
//! - [`gl`]: the numeric values of GL, GLX and OSMesa tokens, for the C boundary's decoders.
//! - Small enums that several stages share ([`Face`], [`CompareFunc`]).
//! - [`zeroed`]: fallible zeroed byte storage that stays untouched until written.

pub mod gl;
pub mod math;
pub mod zeroed;

pub use math::{Mat4, Vec2, Vec3, Vec4};

/// An OpenGL error (section 2.5, table 2.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlError {
    InvalidEnum,
    InvalidValue,
    InvalidOperation,
    StackOverflow,
    StackUnderflow,
    OutOfMemory,
}

impl GlError {
    /// The value glGetError returns for this error.
    pub fn code(self) -> u32 {
        match self {
            GlError::InvalidEnum => gl::INVALID_ENUM,
            GlError::InvalidValue => gl::INVALID_VALUE,
            GlError::InvalidOperation => gl::INVALID_OPERATION,
            GlError::StackOverflow => gl::STACK_OVERFLOW,
            GlError::StackUnderflow => gl::STACK_UNDERFLOW,
            GlError::OutOfMemory => gl::OUT_OF_MEMORY,
        }
    }

    /// The error's token name, as the specification writes it.
    pub fn name(self) -> &'static str {
        match self {
            GlError::InvalidEnum => "GL_INVALID_ENUM",
            GlError::InvalidValue => "GL_INVALID_VALUE",
            GlError::InvalidOperation => "GL_INVALID_OPERATION",
            GlError::StackOverflow => "GL_STACK_OVERFLOW",
            GlError::StackUnderflow => "GL_STACK_UNDERFLOW",
            GlError::OutOfMemory => "GL_OUT_OF_MEMORY",
        }
    }
}

/// The result of an engine command: nothing, or the error that left the state unchanged.
pub type GlResult<T = ()> = Result<T, GlError>;

/// Which faces a command applies to (glMaterial, glColorMaterial, glPolygonMode, glCullFace,
/// glStencilFuncSeparate).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Face {
    Front,
    Back,
    FrontAndBack,
}

impl Face {
    pub fn from_gl(e: u32) -> Option<Face> {
        match e {
            gl::FRONT => Some(Face::Front),
            gl::BACK => Some(Face::Back),
            gl::FRONT_AND_BACK => Some(Face::FrontAndBack),
            _ => None,
        }
    }
    pub fn to_gl(self) -> u32 {
        match self {
            Face::Front => gl::FRONT,
            Face::Back => gl::BACK,
            Face::FrontAndBack => gl::FRONT_AND_BACK,
        }
    }
    /// Whether this selection includes the front face.
    pub fn has_front(self) -> bool {
        matches!(self, Face::Front | Face::FrontAndBack)
    }
    /// Whether this selection includes the back face.
    pub fn has_back(self) -> bool {
        matches!(self, Face::Back | Face::FrontAndBack)
    }
}

/// A comparison (glDepthFunc, glAlphaFunc, glStencilFunc, GL_TEXTURE_COMPARE_FUNC).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CompareFunc {
    Never,
    Less,
    Equal,
    Lequal,
    Greater,
    Notequal,
    Gequal,
    Always,
}

impl CompareFunc {
    pub fn from_gl(e: u32) -> Option<CompareFunc> {
        Some(match e {
            gl::NEVER => CompareFunc::Never,
            gl::LESS => CompareFunc::Less,
            gl::EQUAL => CompareFunc::Equal,
            gl::LEQUAL => CompareFunc::Lequal,
            gl::GREATER => CompareFunc::Greater,
            gl::NOTEQUAL => CompareFunc::Notequal,
            gl::GEQUAL => CompareFunc::Gequal,
            gl::ALWAYS => CompareFunc::Always,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            CompareFunc::Never => gl::NEVER,
            CompareFunc::Less => gl::LESS,
            CompareFunc::Equal => gl::EQUAL,
            CompareFunc::Lequal => gl::LEQUAL,
            CompareFunc::Greater => gl::GREATER,
            CompareFunc::Notequal => gl::NOTEQUAL,
            CompareFunc::Gequal => gl::GEQUAL,
            CompareFunc::Always => gl::ALWAYS,
        }
    }
    /// `incoming <func> stored`: whether the test passes.
    #[inline]
    pub fn test<T: PartialOrd>(self, incoming: T, stored: T) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::Lequal => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::Notequal => incoming != stored,
            CompareFunc::Gequal => incoming >= stored,
            CompareFunc::Always => true,
        }
    }
}
