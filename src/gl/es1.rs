//! OpenGL ES 1.1 tokens beyond GL 1.5 (values from gl.xml's `gles1` feature and the
//! OES extensions softgl's ES contexts offer). The generated `enums` holds the
//! desktop API's names only, so these are listed here.

use super::types::GLenum;

/// 16.16 fixed point, as an array type (ES 1.1 table 2.4).
pub const GL_FIXED: GLenum = 0x140C;
pub const GL_IMPLEMENTATION_COLOR_READ_TYPE_OES: GLenum = 0x8B9A;
pub const GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES: GLenum = 0x8B9B;
pub const GL_POINT_SIZE_ARRAY_OES: GLenum = 0x8B9C;
pub const GL_POINT_SIZE_ARRAY_TYPE_OES: GLenum = 0x898A;
pub const GL_POINT_SIZE_ARRAY_STRIDE_OES: GLenum = 0x898B;
pub const GL_POINT_SIZE_ARRAY_POINTER_OES: GLenum = 0x898C;
pub const GL_POINT_SIZE_ARRAY_BUFFER_BINDING_OES: GLenum = 0x8B9F;
pub const GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES: GLenum = 0x898D;
pub const GL_PROJECTION_MATRIX_FLOAT_AS_INT_BITS_OES: GLenum = 0x898E;
pub const GL_TEXTURE_MATRIX_FLOAT_AS_INT_BITS_OES: GLenum = 0x898F;
pub const GL_PALETTE4_RGB8_OES: GLenum = 0x8B90;
pub const GL_PALETTE4_RGBA8_OES: GLenum = 0x8B91;
pub const GL_PALETTE4_R5_G6_B5_OES: GLenum = 0x8B92;
pub const GL_PALETTE4_RGBA4_OES: GLenum = 0x8B93;
pub const GL_PALETTE4_RGB5_A1_OES: GLenum = 0x8B94;
pub const GL_PALETTE8_RGB8_OES: GLenum = 0x8B95;
pub const GL_PALETTE8_RGBA8_OES: GLenum = 0x8B96;
pub const GL_PALETTE8_R5_G6_B5_OES: GLenum = 0x8B97;
pub const GL_PALETTE8_RGBA4_OES: GLenum = 0x8B98;
pub const GL_PALETTE8_RGB5_A1_OES: GLenum = 0x8B99;
