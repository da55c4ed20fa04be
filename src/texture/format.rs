//! Internal formats (tables 3.15–3.18) and how softgl stores each one.

use crate::gl::*;

/// ARB_texture_rg's generic compressed formats (table 3.17), numbered by the extension
/// (gl.xml files them under GL 3.0, so the generated enums do not have them).
pub const GL_COMPRESSED_RED: GLenum = 0x8225;
pub const GL_COMPRESSED_RG: GLenum = 0x8226;

/// The base internal formats of table 3.15.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
    DepthComponent,
    /// ARB_texture_rg's RED and RG.
    Red,
    Rg,
}

impl BaseFormat {
    /// The GL enum naming this base format.
    pub fn to_enum(self) -> GLenum {
        match self {
            BaseFormat::Alpha => GL_ALPHA,
            BaseFormat::Luminance => GL_LUMINANCE,
            BaseFormat::LuminanceAlpha => GL_LUMINANCE_ALPHA,
            BaseFormat::Intensity => GL_INTENSITY,
            BaseFormat::Rgb => GL_RGB,
            BaseFormat::Rgba => GL_RGBA,
            BaseFormat::DepthComponent => GL_DEPTH_COMPONENT,
            BaseFormat::Red => GL_RED,
            BaseFormat::Rg => GL_RG,
        }
    }

    /// Expands filtered or stored components to the texture source colour (Cs, As) of
    /// table 3.21, from an RGBA group whose components were selected by table 3.15
    /// (L and I come from R). Depth is handled by the sampler (DEPTH_TEXTURE_MODE).
    #[inline]
    pub fn expand(self, p: [f32; 4]) -> [f32; 4] {
        match self {
            BaseFormat::Alpha => [0.0, 0.0, 0.0, p[3]],
            BaseFormat::Luminance | BaseFormat::DepthComponent => [p[0], p[0], p[0], 1.0],
            BaseFormat::LuminanceAlpha => [p[0], p[0], p[0], p[3]],
            BaseFormat::Intensity => [p[0], p[0], p[0], p[0]],
            BaseFormat::Rgb => [p[0], p[1], p[2], 1.0],
            BaseFormat::Rgba => p,
            BaseFormat::Red => [p[0], 0.0, 0.0, 1.0],
            BaseFormat::Rg => [p[0], p[1], 0.0, 1.0],
        }
    }
}

/// Bits of storage per component, as glGetTexLevelParameter reports them:
/// `[red, green, blue, alpha, luminance, intensity, depth]`.
pub type ComponentSizes = [u8; 7];

/// The base internal format an `internalformat` argument names (1–4, the seven base
/// formats, every sized format of table 3.16, and the generic compressed formats of
/// table 3.18); `None` means INVALID_VALUE for glTexImage (INVALID_ENUM for
/// glCopyTexImage, which also refuses 1–4: see [`base_internal_format_for_copy`]).
pub fn base_internal_format(internalformat: i32) -> Option<BaseFormat> {
    use BaseFormat::*;
    if internalformat < 0 {
        return None;
    }
    Some(match internalformat as GLenum {
        1 => Luminance,
        2 => LuminanceAlpha,
        3 => Rgb,
        4 => Rgba,
        GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_ALPHA12 | GL_ALPHA16 | GL_COMPRESSED_ALPHA => Alpha,
        GL_LUMINANCE
        | GL_LUMINANCE4
        | GL_LUMINANCE8
        | GL_LUMINANCE12
        | GL_LUMINANCE16
        | GL_COMPRESSED_LUMINANCE => Luminance,
        GL_LUMINANCE_ALPHA
        | GL_LUMINANCE4_ALPHA4
        | GL_LUMINANCE6_ALPHA2
        | GL_LUMINANCE8_ALPHA8
        | GL_LUMINANCE12_ALPHA4
        | GL_LUMINANCE12_ALPHA12
        | GL_LUMINANCE16_ALPHA16
        | GL_COMPRESSED_LUMINANCE_ALPHA => LuminanceAlpha,
        GL_INTENSITY
        | GL_INTENSITY4
        | GL_INTENSITY8
        | GL_INTENSITY12
        | GL_INTENSITY16
        | GL_COMPRESSED_INTENSITY => Intensity,
        GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12 | GL_RGB16
        | GL_COMPRESSED_RGB => Rgb,
        GL_RGBA | GL_RGBA2 | GL_RGBA4 | GL_RGB5_A1 | GL_RGBA8 | GL_RGB10_A2 | GL_RGBA12
        | GL_RGBA16 | GL_COMPRESSED_RGBA => Rgba,
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT16 | GL_DEPTH_COMPONENT24 | GL_DEPTH_COMPONENT32 => {
            DepthComponent
        }
        // ARB_texture_rg without ARB_texture_float or EXT_texture_integer: the
        // normalized formats only (R16F, R8I, … stay INVALID_VALUE).
        GL_RED | GL_R8 | GL_R16 | GL_COMPRESSED_RED => Red,
        GL_RG | GL_RG8 | GL_RG16 | GL_COMPRESSED_RG => Rg,
        // EXT_packed_depth_stencil: kept as a 24-bit depth texture.
        GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 => DepthComponent,
        _ => return None,
    })
}

/// As [`base_internal_format`] but for glCopyTexImage, where 1, 2, 3 and 4 are not
/// accepted (section 3.8.2).
pub fn base_internal_format_for_copy(internalformat: i32) -> Option<BaseFormat> {
    if (1..=4).contains(&internalformat) {
        None
    } else {
        base_internal_format(internalformat)
    }
}

/// The internal format an image records: generic compressed formats are replaced by
/// their base format (softgl has no specific compressed formats, section 3.8.1); every
/// other accepted value is kept as given (1–4 included, as Mesa and the spec's
/// "internal format 1" initial state do).
pub fn recorded_internal_format(internalformat: i32) -> i32 {
    match internalformat as GLenum {
        GL_COMPRESSED_ALPHA => GL_ALPHA as i32,
        GL_COMPRESSED_LUMINANCE => GL_LUMINANCE as i32,
        GL_COMPRESSED_LUMINANCE_ALPHA => GL_LUMINANCE_ALPHA as i32,
        GL_COMPRESSED_INTENSITY => GL_INTENSITY as i32,
        GL_COMPRESSED_RGB => GL_RGB as i32,
        GL_COMPRESSED_RGBA => GL_RGBA as i32,
        GL_COMPRESSED_RED => GL_RED as i32,
        GL_COMPRESSED_RG => GL_RG as i32,
        _ => internalformat,
    }
}

/// Storage precision per component. softgl keeps colour texels as 8-bit RGBA; formats
/// that ask for fewer bits are quantised to those bits on upload (as llvmpipe stores
/// R3_G3_B2, RGB4/RGB5, RGBA2/RGBA4, RGB5_A1, RGB10_A2's alpha and LUMINANCE4_ALPHA4 in
/// packed formats), formats that ask for more get 8 bits and report 8. Depth keeps 16, 24 or
/// 32 bits.
pub fn component_sizes(internalformat: i32, base: BaseFormat) -> ComponentSizes {
    // [r, g, b, a, l, i, d]
    let rgba = |r, g, b, a| [r, g, b, a, 0, 0, 0];
    match internalformat as GLenum {
        GL_R3_G3_B2 => rgba(3, 3, 2, 0),
        GL_RGB4 => rgba(4, 4, 4, 0),
        GL_RGB5 => rgba(5, 5, 5, 0),
        GL_RGBA2 | GL_RGBA4 => rgba(4, 4, 4, 4),
        GL_RGB5_A1 => rgba(5, 5, 5, 1),
        GL_RGB10_A2 => rgba(8, 8, 8, 2),
        GL_LUMINANCE4_ALPHA4 => [0, 0, 0, 4, 4, 0, 0],
        GL_DEPTH_COMPONENT16 => [0, 0, 0, 0, 0, 0, 16],
        GL_DEPTH_COMPONENT32 => [0, 0, 0, 0, 0, 0, 32],
        _ => match base {
            BaseFormat::Alpha => [0, 0, 0, 8, 0, 0, 0],
            BaseFormat::Luminance => [0, 0, 0, 0, 8, 0, 0],
            BaseFormat::LuminanceAlpha => [0, 0, 0, 8, 8, 0, 0],
            BaseFormat::Intensity => [0, 0, 0, 0, 0, 8, 0],
            BaseFormat::Rgb => rgba(8, 8, 8, 0),
            BaseFormat::Rgba => rgba(8, 8, 8, 8),
            BaseFormat::DepthComponent => [0, 0, 0, 0, 0, 0, 24],
            BaseFormat::Red => rgba(8, 0, 0, 0),
            BaseFormat::Rg => rgba(8, 8, 0, 0),
        },
    }
}

/// Converts a clamped component to the stored 8-bit value for a component kept with
/// `bits` bits: round to nearest at `bits` (section 3.8.1), then re-expand to 8 bits.
#[inline]
pub fn quantize_to_u8(v: f32, bits: u8) -> u8 {
    let v = if v > 0.0 { v.min(1.0) } else { 0.0 };
    if bits == 0 || bits >= 8 {
        return (v * 255.0).round() as u8;
    }
    let max = ((1u32 << bits) - 1) as f32;
    let q = (v * max).round();
    (q * 255.0 / max).round() as u8
}
