//! Client memory → values (section 3.6.4 "Unpacking", "Conversion to floating-point",
//! "Conversion to RGB", "Final Expansion to RGBA").

use std::sync::LazyLock;

use super::format::{ImageLayout, image_layout, packed_fields};
use super::{PixelStore, PixelTransfer};
use crate::gl::*;

static IDENTITY: LazyLock<PixelTransfer> = LazyLock::new(PixelTransfer::default);

/// Reads one element of `size` bytes at `off`, honouring SWAP_BYTES (table 3.7). The
/// caller has checked the span, so indexing is in range; a short slice reads zeros.
#[inline]
pub(crate) fn read_raw(data: &[u8], off: usize, size: usize, swap: bool) -> u32 {
    let Some(b) = data.get(off..off + size) else {
        return 0;
    };
    match (size, swap) {
        (1, _) => b[0] as u32,
        (2, false) => u16::from_ne_bytes([b[0], b[1]]) as u32,
        (2, true) => u16::from_ne_bytes([b[1], b[0]]) as u32,
        (4, false) => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
        (4, true) => u32::from_ne_bytes([b[3], b[2], b[1], b[0]]),
        _ => 0,
    }
}

/// Table 2.9: a raw element of a non-packed component type to float.
#[inline]
pub(crate) fn component_to_float(type_: GLenum, raw: u32) -> f32 {
    match type_ {
        // DEPTH_STENCIL's depth: the upper 24 bits (EXT_packed_depth_stencil).
        GL_UNSIGNED_INT_24_8 => (raw >> 8) as f32 / 16777215.0,
        GL_UNSIGNED_BYTE => raw as f32 / 255.0,
        GL_BYTE => (2.0 * (raw as u8 as i8) as f32 + 1.0) / 255.0,
        GL_UNSIGNED_SHORT => raw as f32 / 65535.0,
        GL_SHORT => (2.0 * (raw as u16 as i16) as f32 + 1.0) / 65535.0,
        GL_UNSIGNED_INT => (raw as f64 / 4294967295.0) as f32,
        GL_INT => ((2.0 * (raw as i32) as f64 + 1.0) / 4294967295.0) as f32,
        GL_FLOAT => f32::from_bits(raw),
        _ => 0.0,
    }
}

/// Where each element of a group goes in RGBA (non-packed types); LUMINANCE's single
/// element goes to R, G and B ("Conversion to RGB").
fn element_slots(format: GLenum) -> &'static [&'static [usize]] {
    match format {
        GL_RED => &[&[0]],
        GL_GREEN => &[&[1]],
        GL_BLUE => &[&[2]],
        GL_ALPHA => &[&[3]],
        GL_RG => &[&[0], &[1]],
        GL_RGB => &[&[0], &[1], &[2]],
        GL_BGR => &[&[2], &[1], &[0]],
        GL_RGBA => &[&[0], &[1], &[2], &[3]],
        GL_BGRA => &[&[2], &[1], &[0], &[3]],
        GL_LUMINANCE => &[&[0, 1, 2]],
        GL_LUMINANCE_ALPHA => &[&[0, 1, 2], &[3]],
        _ => &[],
    }
}

/// Packed components 1st..4th → RGBA slot (table 3.12).
pub(crate) fn packed_slots(format: GLenum) -> [usize; 4] {
    match format {
        GL_BGRA => [2, 1, 0, 3],
        _ => [0, 1, 2, 3],
    }
}

fn checked_layout(
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    store: &PixelStore,
) -> Result<ImageLayout, GLenum> {
    let l = image_layout(width, height, depth, format, type_, store)?;
    if data.len() < l.span {
        return Err(GL_INVALID_OPERATION);
    }
    Ok(l)
}

/// Unpacks a colour image (any colour format, or COLOR_INDEX through the index maps)
/// into RGBA floats with the identity pixel transfer. Values are not clamped (FLOAT
/// data keep their range); texture and framebuffer stores clamp. Errors: the
/// format/type errors, INVALID_OPERATION for DEPTH_COMPONENT/STENCIL_INDEX or a `data`
/// shorter than [`super::image_bytes`].
pub fn unpack_rgba(
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    store: &PixelStore,
) -> Result<Vec<[f32; 4]>, GLenum> {
    unpack_rgba_with(width, height, depth, format, type_, data, store, &IDENTITY)
}

/// [`unpack_rgba`] followed by the pixel transfer operations of `transfer`.
#[allow(clippy::too_many_arguments)]
pub fn unpack_rgba_with(
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    store: &PixelStore,
    transfer: &PixelTransfer,
) -> Result<Vec<[f32; 4]>, GLenum> {
    if matches!(format, GL_DEPTH_COMPONENT | GL_STENCIL_INDEX) {
        super::validate_format_type(format, type_)?;
        return Err(GL_INVALID_OPERATION);
    }
    let l = checked_layout(width, height, depth, format, type_, data, store)?;
    let count = l.width * l.height * l.depth;
    let mut out = Vec::with_capacity(count);
    if count == 0 {
        return Ok(out);
    }
    if format == GL_COLOR_INDEX {
        let idx = indices_from_layout(&l, type_, data, store);
        out.extend(idx.into_iter().map(|i| transfer.index_to_rgba(i)));
        return Ok(out);
    }
    let swap = store.swap_bytes;
    let s = l.element_size;
    let fields = packed_fields(type_);
    if !fields.is_empty() {
        let slots = packed_slots(format);
        for z in 0..l.depth {
            for y in 0..l.height {
                for x in 0..l.width {
                    let raw = read_raw(data, l.offset(x, y, z), s, swap);
                    let mut p = [0.0, 0.0, 0.0, 1.0];
                    for (c, &(shift, bits)) in fields.iter().enumerate() {
                        let max = (1u32 << bits) - 1;
                        p[slots[c]] = ((raw >> shift) & max) as f32 / max as f32;
                    }
                    out.push(p);
                }
            }
        }
    } else if type_ == GL_UNSIGNED_BYTE && format == GL_RGBA {
        // The common case, without the per-element dispatch.
        for z in 0..l.depth {
            for y in 0..l.height {
                let row = l.offset(0, y, z);
                let bytes = &data[row..row + 4 * l.width];
                out.extend(bytes.chunks_exact(4).map(|c| {
                    [
                        c[0] as f32 / 255.0,
                        c[1] as f32 / 255.0,
                        c[2] as f32 / 255.0,
                        c[3] as f32 / 255.0,
                    ]
                }));
            }
        }
    } else {
        let slots = element_slots(format);
        for z in 0..l.depth {
            for y in 0..l.height {
                for x in 0..l.width {
                    let base = l.offset(x, y, z);
                    let mut p = [0.0, 0.0, 0.0, 1.0];
                    for (e, targets) in slots.iter().enumerate() {
                        let v = component_to_float(type_, read_raw(data, base + e * s, s, swap));
                        for &t in targets.iter() {
                            p[t] = v;
                        }
                    }
                    out.push(p);
                }
            }
        }
    }
    transfer.apply_rgba(&mut out);
    Ok(out)
}

/// Unpacks DEPTH_COMPONENT data to floats (table 2.9), without clamping or transfer.
pub fn unpack_depth(
    width: i32,
    height: i32,
    depth: i32,
    type_: GLenum,
    data: &[u8],
    store: &PixelStore,
) -> Result<Vec<f32>, GLenum> {
    // UNSIGNED_INT_24_8 is DEPTH_STENCIL data, whose depth is taken.
    let format = if type_ == GL_UNSIGNED_INT_24_8 {
        GL_DEPTH_STENCIL
    } else {
        GL_DEPTH_COMPONENT
    };
    let l = checked_layout(width, height, depth, format, type_, data, store)?;
    let s = l.element_size;
    let mut out = Vec::with_capacity(l.width * l.height * l.depth);
    for z in 0..l.depth {
        for y in 0..l.height {
            for x in 0..l.width {
                let raw = read_raw(data, l.offset(x, y, z), s, store.swap_bytes);
                out.push(component_to_float(type_, raw));
            }
        }
    }
    Ok(out)
}

/// The stencil indices of DEPTH_STENCIL / UNSIGNED_INT_24_8 data: each element's low
/// 8 bits (EXT_packed_depth_stencil table 3.11), before shift/offset/maps.
pub fn unpack_packed_stencil(
    width: i32,
    height: i32,
    depth: i32,
    data: &[u8],
    store: &PixelStore,
) -> Result<Vec<i64>, GLenum> {
    let l = checked_layout(
        width,
        height,
        depth,
        GL_DEPTH_STENCIL,
        GL_UNSIGNED_INT_24_8,
        data,
        store,
    )?;
    let mut out = Vec::with_capacity(l.width * l.height * l.depth);
    for z in 0..l.depth {
        for y in 0..l.height {
            for x in 0..l.width {
                let raw = read_raw(data, l.offset(x, y, z), 4, store.swap_bytes);
                out.push((raw & 0xff) as i64);
            }
        }
    }
    Ok(out)
}

/// Unpacks COLOR_INDEX or STENCIL_INDEX data (including BITMAP) to integer indices,
/// before shift/offset/maps. FLOAT indices keep their integer part.
pub fn unpack_indices(
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    store: &PixelStore,
) -> Result<Vec<i64>, GLenum> {
    if !matches!(format, GL_COLOR_INDEX | GL_STENCIL_INDEX) {
        super::validate_format_type(format, type_)?;
        return Err(GL_INVALID_OPERATION);
    }
    let l = checked_layout(width, height, depth, format, type_, data, store)?;
    Ok(indices_from_layout(&l, type_, data, store))
}

fn indices_from_layout(
    l: &ImageLayout,
    type_: GLenum,
    data: &[u8],
    store: &PixelStore,
) -> Vec<i64> {
    let mut out = Vec::with_capacity(l.width * l.height * l.depth);
    for z in 0..l.depth {
        for y in 0..l.height {
            let row = l.start + z * l.image_stride + y * l.row_stride;
            for x in 0..l.width {
                let v = if l.bitmap {
                    let bit = l.first_bit + x;
                    let byte = data.get(row + bit / 8).copied().unwrap_or(0);
                    let b = bit % 8;
                    let shift = if store.lsb_first { b } else { 7 - b };
                    ((byte >> shift) & 1) as i64
                } else {
                    let raw = read_raw(
                        data,
                        row + x * l.group_bytes,
                        l.element_size,
                        store.swap_bytes,
                    );
                    match type_ {
                        GL_BYTE => raw as u8 as i8 as i64,
                        GL_SHORT => raw as u16 as i16 as i64,
                        GL_INT => raw as i32 as i64,
                        GL_FLOAT => {
                            let f = f32::from_bits(raw);
                            if f.is_nan() { 0 } else { f as i64 }
                        }
                        _ => raw as i64,
                    }
                };
                out.push(v);
            }
        }
    }
    out
}
