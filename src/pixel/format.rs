//! Formats, types and the layout of an image in client memory (section 3.6.4,
//! "Unpacking", equations 3.10–3.12, and TexImage3D's image stride).

use super::PixelStore;
use crate::gl::*;

/// Number of elements in a group of `format` (table 3.6); `None` for an unknown format.
pub fn components_in_format(format: GLenum) -> Option<usize> {
    Some(match format {
        GL_COLOR_INDEX | GL_STENCIL_INDEX | GL_DEPTH_COMPONENT | GL_RED | GL_GREEN | GL_BLUE
        | GL_ALPHA | GL_LUMINANCE => 1,
        // EXT_packed_depth_stencil: one UNSIGNED_INT_24_8 element a group.
        GL_DEPTH_STENCIL => 1,
        // ARB_texture_rg: R, G.
        GL_LUMINANCE_ALPHA | GL_RG => 2,
        GL_RGB | GL_BGR => 3,
        GL_RGBA | GL_BGRA => 4,
        _ => return None,
    })
}

/// True for the GL 1.2 packed types (table 3.8).
pub fn is_packed_type(type_: GLenum) -> bool {
    packed_components(type_).is_some()
}

/// Components of a packed type (table 3.8).
pub(crate) fn packed_components(type_: GLenum) -> Option<usize> {
    Some(match type_ {
        GL_UNSIGNED_BYTE_3_3_2
        | GL_UNSIGNED_BYTE_2_3_3_REV
        | GL_UNSIGNED_SHORT_5_6_5
        | GL_UNSIGNED_SHORT_5_6_5_REV => 3,
        GL_UNSIGNED_SHORT_4_4_4_4
        | GL_UNSIGNED_SHORT_4_4_4_4_REV
        | GL_UNSIGNED_SHORT_5_5_5_1
        | GL_UNSIGNED_SHORT_1_5_5_5_REV
        | GL_UNSIGNED_INT_8_8_8_8
        | GL_UNSIGNED_INT_8_8_8_8_REV
        | GL_UNSIGNED_INT_10_10_10_2
        | GL_UNSIGNED_INT_2_10_10_10_REV => 4,
        _ => return None,
    })
}

/// Bit fields `(shift, bits)` of the 1st..4th component of a packed type, tables
/// 3.9–3.11 ("1st component" is the most significant unless the name ends in REV).
pub(crate) fn packed_fields(type_: GLenum) -> &'static [(u32, u32)] {
    match type_ {
        GL_UNSIGNED_BYTE_3_3_2 => &[(5, 3), (2, 3), (0, 2)],
        GL_UNSIGNED_BYTE_2_3_3_REV => &[(0, 3), (3, 3), (6, 2)],
        GL_UNSIGNED_SHORT_5_6_5 => &[(11, 5), (5, 6), (0, 5)],
        GL_UNSIGNED_SHORT_5_6_5_REV => &[(0, 5), (5, 6), (11, 5)],
        GL_UNSIGNED_SHORT_4_4_4_4 => &[(12, 4), (8, 4), (4, 4), (0, 4)],
        GL_UNSIGNED_SHORT_4_4_4_4_REV => &[(0, 4), (4, 4), (8, 4), (12, 4)],
        GL_UNSIGNED_SHORT_5_5_5_1 => &[(11, 5), (6, 5), (1, 5), (0, 1)],
        GL_UNSIGNED_SHORT_1_5_5_5_REV => &[(0, 5), (5, 5), (10, 5), (15, 1)],
        GL_UNSIGNED_INT_8_8_8_8 => &[(24, 8), (16, 8), (8, 8), (0, 8)],
        GL_UNSIGNED_INT_8_8_8_8_REV => &[(0, 8), (8, 8), (16, 8), (24, 8)],
        GL_UNSIGNED_INT_10_10_10_2 => &[(22, 10), (12, 10), (2, 10), (0, 2)],
        GL_UNSIGNED_INT_2_10_10_10_REV => &[(0, 10), (10, 10), (20, 10), (30, 2)],
        _ => &[],
    }
}

/// Size in bytes of one element of `type_` (a packed type is one element per group);
/// `None` for BITMAP (1/8) and unknown types.
pub fn bytes_per_element(type_: GLenum) -> Option<usize> {
    Some(match type_ {
        GL_UNSIGNED_BYTE | GL_BYTE | GL_UNSIGNED_BYTE_3_3_2 | GL_UNSIGNED_BYTE_2_3_3_REV => 1,
        GL_UNSIGNED_SHORT
        | GL_SHORT
        | GL_UNSIGNED_SHORT_5_6_5
        | GL_UNSIGNED_SHORT_5_6_5_REV
        | GL_UNSIGNED_SHORT_4_4_4_4
        | GL_UNSIGNED_SHORT_4_4_4_4_REV
        | GL_UNSIGNED_SHORT_5_5_5_1
        | GL_UNSIGNED_SHORT_1_5_5_5_REV => 2,
        GL_UNSIGNED_INT
        | GL_INT
        | GL_FLOAT
        | GL_UNSIGNED_INT_8_8_8_8
        | GL_UNSIGNED_INT_8_8_8_8_REV
        | GL_UNSIGNED_INT_10_10_10_2
        | GL_UNSIGNED_INT_2_10_10_10_REV
        | GL_UNSIGNED_INT_24_8 => 4,
        _ => return None,
    })
}

fn type_is_known(type_: GLenum) -> bool {
    type_ == GL_BITMAP || bytes_per_element(type_).is_some()
}

/// Validates a `format`/`type` pair as DrawPixels, ReadPixels and TexImage do (section
/// 3.6.4): unknown format or type → INVALID_ENUM; BITMAP with a format other than
/// COLOR_INDEX or STENCIL_INDEX → INVALID_ENUM; a packed type whose component count or
/// format does not match table 3.8 → INVALID_OPERATION. Command-specific rules (no
/// STENCIL_INDEX for textures, colour index mode, missing buffers) are the caller's.
pub fn validate_format_type(format: GLenum, type_: GLenum) -> Result<(), GLenum> {
    components_in_format(format).ok_or(GL_INVALID_ENUM)?;
    if !type_is_known(type_) {
        return Err(GL_INVALID_ENUM);
    }
    if type_ == GL_BITMAP && !matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX) {
        return Err(GL_INVALID_ENUM);
    }
    // EXT_packed_depth_stencil: DEPTH_STENCIL data is UNSIGNED_INT_24_8 and that type
    // is DEPTH_STENCIL's only.
    if format == GL_DEPTH_STENCIL && type_ != GL_UNSIGNED_INT_24_8 {
        return Err(GL_INVALID_ENUM);
    }
    if type_ == GL_UNSIGNED_INT_24_8 && format != GL_DEPTH_STENCIL {
        return Err(GL_INVALID_OPERATION);
    }
    if let Some(n) = packed_components(type_) {
        let ok = match n {
            3 => format == GL_RGB,
            _ => matches!(format, GL_RGBA | GL_BGRA),
        };
        if !ok {
            return Err(GL_INVALID_OPERATION);
        }
    }
    Ok(())
}

/// Where an image's groups lie in client memory. All offsets are in bytes from the
/// client pointer; for BITMAP, `first_bit` is the bit index (in the row's first byte
/// order, see LSB_FIRST) of the first element of each row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageLayout {
    pub width: usize,
    pub height: usize,
    pub depth: usize,
    /// Elements per group (1 for packed types and BITMAP).
    pub elements: usize,
    /// Bytes per element (1 for BITMAP, where an element is a bit).
    pub element_size: usize,
    /// Bytes per group (0 for BITMAP).
    pub group_bytes: usize,
    pub row_stride: usize,
    pub image_stride: usize,
    /// Offset of the first group of the first row of the first image.
    pub start: usize,
    /// BITMAP only: bits to skip at the start of every row (UNPACK_SKIP_PIXELS).
    pub first_bit: usize,
    pub bitmap: bool,
    /// Bytes from the client pointer to one past the last byte read or written.
    pub span: usize,
}

impl ImageLayout {
    /// Byte offset of group `(x, y, z)` (not for BITMAP).
    #[inline]
    pub fn offset(&self, x: usize, y: usize, z: usize) -> usize {
        self.start + z * self.image_stride + y * self.row_stride + x * self.group_bytes
    }
}

/// Computes the layout of a `width × height × depth` image of `format`/`type_` under
/// `store`: negative sizes → INVALID_VALUE, a bad pair → its error (see
/// [`validate_format_type`]), a span that does not fit the address space →
/// OUT_OF_MEMORY. `SKIP_IMAGES`/`IMAGE_HEIGHT` are honoured; 2D commands pass
/// `store.for_2d()`.
pub fn image_layout(
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    store: &PixelStore,
) -> Result<ImageLayout, GLenum> {
    validate_format_type(format, type_)?;
    if width < 0 || height < 0 || depth < 0 {
        return Err(GL_INVALID_VALUE);
    }
    let n = components_in_format(format).unwrap_or(1);
    let (w, h, d) = (width as u128, height as u128, depth as u128);
    let l = if store.row_length > 0 {
        store.row_length as u128
    } else {
        w
    };
    let a = store.alignment.clamp(1, 8) as u128;
    let rows_per_image = if store.image_height > 0 {
        store.image_height as u128
    } else {
        h
    };
    let skip_pixels = store.skip_pixels.max(0) as u128;
    let skip_rows = store.skip_rows.max(0) as u128;
    let skip_images = store.skip_images.max(0) as u128;

    let bitmap = type_ == GL_BITMAP;
    let (elements, s, group, row_stride, start, first_bit, last_row);
    if bitmap {
        elements = 1usize;
        s = 1u128;
        group = 0u128;
        // Equation 3.12: k = a ⌈l / 8a⌉ bytes per row.
        row_stride = a * l.div_ceil(8 * a);
        start = skip_rows * row_stride;
        first_bit = skip_pixels;
        last_row = (skip_pixels + w).div_ceil(8);
    } else {
        let packed = is_packed_type(type_);
        elements = if packed { 1 } else { n };
        s = bytes_per_element(type_).unwrap_or(1) as u128;
        group = s * elements as u128;
        // Equation 3.11 (k in elements); s is 1, 2 or 4 bytes so the rule always applies.
        let k = if s >= a {
            elements as u128 * l
        } else {
            (a / s) * (s * elements as u128 * l).div_ceil(a)
        };
        row_stride = k * s;
        start = skip_pixels * group + skip_rows * row_stride;
        first_bit = 0;
        last_row = w * group;
    }
    let image_stride = rows_per_image * row_stride;
    let start = start + skip_images * image_stride;
    let span = if w == 0 || h == 0 || d == 0 {
        0
    } else {
        start + (d - 1) * image_stride + (h - 1) * row_stride + last_row
    };
    let limit = isize::MAX as u128;
    if span > limit || start > limit || image_stride > limit || first_bit > limit {
        return Err(GL_OUT_OF_MEMORY);
    }
    Ok(ImageLayout {
        width: width as usize,
        height: height as usize,
        depth: depth as usize,
        elements,
        element_size: s as usize,
        group_bytes: group as usize,
        row_stride: row_stride as usize,
        image_stride: image_stride as usize,
        start: start as usize,
        first_bit: first_bit as usize,
        bitmap,
        span: span as usize,
    })
}

/// How many bytes from the client pointer a `width × height × depth` image spans,
/// including skipped rows/pixels/images, row length and alignment padding between rows
/// (but not padding after the last row). Errors as [`image_layout`]. Zero-sized images
/// span 0 bytes (the ffi may then pass an empty slice for any pointer, even NULL).
pub fn image_bytes(
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    store: &PixelStore,
) -> Result<usize, GLenum> {
    image_layout(width, height, depth, format, type_, store).map(|l| l.span)
}
