//! Values → client memory (section 4.3.2: "Conversion to L", "Final Conversion",
//! "Placement in Client Memory", table 4.6 and table 4.5).

use super::format::{ImageLayout, image_layout, packed_fields};
use super::unpack::packed_slots;
use super::{PixelStore, validate_format_type};
use crate::gl::*;

#[inline]
fn write_raw(dst: &mut [u8], off: usize, size: usize, swap: bool, v: u32) {
    let Some(b) = dst.get_mut(off..off + size) else {
        return;
    };
    match size {
        1 => b[0] = v as u8,
        2 => {
            let mut bytes = (v as u16).to_ne_bytes();
            if swap {
                bytes.reverse();
            }
            b.copy_from_slice(&bytes);
        }
        4 => {
            let mut bytes = v.to_ne_bytes();
            if swap {
                bytes.reverse();
            }
            b.copy_from_slice(&bytes);
        }
        _ => {}
    }
}

/// Table 4.6 for a component already clamped to [0, 1]: the raw bits to store.
#[inline]
fn float_to_component(type_: GLenum, f: f32) -> u32 {
    match type_ {
        GL_UNSIGNED_BYTE => (f * 255.0).round() as u32,
        GL_BYTE => ((f * 255.0 - 1.0) * 0.5).round() as i32 as u32,
        GL_UNSIGNED_SHORT => (f * 65535.0).round() as u32,
        GL_SHORT => ((f * 65535.0 - 1.0) * 0.5).round() as i32 as u32,
        GL_UNSIGNED_INT => (f as f64 * 4294967295.0).round() as u32,
        GL_INT => ((f as f64 * 4294967295.0 - 1.0) * 0.5).round() as i32 as u32,
        GL_FLOAT => f.to_bits(),
        _ => 0,
    }
}

#[inline]
fn clamp01(v: f32) -> f32 {
    // NaN becomes 0: the GL leaves it undefined, and 0 is harmless.
    if v > 0.0 { v.min(1.0) } else { 0.0 }
}

/// The elements written for each format, as RGBA indices; 4 stands for L = R + G + B.
fn element_sources(format: GLenum) -> &'static [usize] {
    match format {
        GL_RED => &[0],
        GL_GREEN => &[1],
        GL_BLUE => &[2],
        GL_ALPHA => &[3],
        GL_RG => &[0, 1],
        GL_RGB => &[0, 1, 2],
        GL_BGR => &[2, 1, 0],
        GL_RGBA => &[0, 1, 2, 3],
        GL_BGRA => &[2, 1, 0, 3],
        GL_LUMINANCE => &[4],
        GL_LUMINANCE_ALPHA => &[4, 3],
        _ => &[],
    }
}

#[allow(clippy::too_many_arguments)]
fn color_layout(
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    src_len: usize,
    dst_len: usize,
    store: &PixelStore,
) -> Result<ImageLayout, GLenum> {
    validate_format_type(format, type_)?;
    if matches!(
        format,
        GL_COLOR_INDEX | GL_STENCIL_INDEX | GL_DEPTH_COMPONENT
    ) {
        return Err(GL_INVALID_OPERATION);
    }
    let l = image_layout(width, height, depth, format, type_, store)?;
    if src_len < l.width * l.height * l.depth || dst_len < l.span {
        return Err(GL_INVALID_OPERATION);
    }
    Ok(l)
}

/// glReadPixels / glGetTexImage of colour: packs `src` (rows bottom to top, RGBA floats)
/// into `dst` under `store` (2D: SKIP_IMAGES ignored). Clamps to [0, 1] after the
/// luminance sum, converts by table 4.6 rounding to nearest, writes only the elements
/// of each group (padding bytes are left alone). Errors: format/type errors,
/// INVALID_OPERATION for index/depth formats or too-short slices.
pub fn pack_rgba(
    width: i32,
    height: i32,
    format: GLenum,
    type_: GLenum,
    src: &[[f32; 4]],
    dst: &mut [u8],
    store: &PixelStore,
) -> Result<(), GLenum> {
    pack_rgba_3d(width, height, 1, format, type_, src, dst, &store.for_2d())
}

/// [`pack_rgba`] for a stack of `depth` images (glGetTexImage of a 3D texture); honours
/// SKIP_IMAGES and IMAGE_HEIGHT.
#[allow(clippy::too_many_arguments)]
pub fn pack_rgba_3d(
    width: i32,
    height: i32,
    depth: i32,
    format: GLenum,
    type_: GLenum,
    src: &[[f32; 4]],
    dst: &mut [u8],
    store: &PixelStore,
) -> Result<(), GLenum> {
    let l = color_layout(
        width,
        height,
        depth,
        format,
        type_,
        src.len(),
        dst.len(),
        store,
    )?;
    if l.span == 0 {
        return Ok(());
    }
    let (w, swap, s) = (l.width, store.swap_bytes, l.element_size);
    let fields = packed_fields(type_);
    for z in 0..l.depth {
        for y in 0..l.height {
            let row = &src[(z * l.height + y) * w..][..w];
            let base = l.offset(0, y, z);
            if type_ == GL_UNSIGNED_BYTE && format == GL_RGBA {
                let out = &mut dst[base..base + 4 * w];
                for (o, p) in out.chunks_exact_mut(4).zip(row) {
                    for c in 0..4 {
                        o[c] = (clamp01(p[c]) * 255.0).round() as u8;
                    }
                }
                continue;
            }
            for (x, p) in row.iter().enumerate() {
                let off = base + x * l.group_bytes;
                if !fields.is_empty() {
                    let slots = packed_slots(format);
                    let mut v = 0u32;
                    for (c, &(shift, bits)) in fields.iter().enumerate() {
                        let max = ((1u64 << bits) - 1) as f32;
                        v |= ((clamp01(p[slots[c]]) * max).round() as u32) << shift;
                    }
                    write_raw(dst, off, s, swap, v);
                } else {
                    for (e, &c) in element_sources(format).iter().enumerate() {
                        let f = if c == 4 {
                            clamp01(p[0] + p[1] + p[2])
                        } else {
                            clamp01(p[c])
                        };
                        write_raw(dst, off + e * s, s, swap, float_to_component(type_, f));
                    }
                }
            }
        }
    }
    Ok(())
}

/// [`pack_rgba`] from 8-bit RGBA (the colour buffer's own form): RGBA/UNSIGNED_BYTE is a
/// row copy, everything else converts through floats `c / 255`.
pub fn pack_rgba8(
    width: i32,
    height: i32,
    format: GLenum,
    type_: GLenum,
    src: &[[u8; 4]],
    dst: &mut [u8],
    store: &PixelStore,
) -> Result<(), GLenum> {
    let store = store.for_2d();
    if format == GL_RGBA && type_ == GL_UNSIGNED_BYTE {
        let l = color_layout(
            width,
            height,
            1,
            format,
            type_,
            src.len(),
            dst.len(),
            &store,
        )?;
        if l.span == 0 {
            return Ok(());
        }
        let w = l.width;
        for y in 0..l.height {
            let base = l.offset(0, y, 0);
            let out = &mut dst[base..base + 4 * w];
            for (o, p) in out.chunks_exact_mut(4).zip(&src[y * w..(y + 1) * w]) {
                o.copy_from_slice(p);
            }
        }
        return Ok(());
    }
    if unorm8_to_component(type_, 0).is_some() {
        // Integer types: exact from the byte, with no trip through f32 (whose k / 255
        // is off by up to 256 units of a 32-bit integer).
        let l = color_layout(
            width,
            height,
            1,
            format,
            type_,
            src.len(),
            dst.len(),
            &store,
        )?;
        let (w, s) = (l.width, l.element_size);
        for y in 0..l.height {
            let base = l.offset(0, y, 0);
            for (x, p) in src[y * w..(y + 1) * w].iter().enumerate() {
                let off = base + x * l.group_bytes;
                for (e, &c) in element_sources(format).iter().enumerate() {
                    let k = if c == 4 {
                        (p[0] as u32 + p[1] as u32 + p[2] as u32).min(255) as u8
                    } else {
                        p[c]
                    };
                    let v = unorm8_to_component(type_, k).unwrap_or(0);
                    write_raw(dst, off + e * s, s, store.swap_bytes, v);
                }
            }
        }
        return Ok(());
    }
    let f: Vec<[f32; 4]> = src.iter().map(|p| p.map(|c| c as f32 / 255.0)).collect();
    pack_rgba_3d(width, height, 1, format, type_, &f, dst, &store)
}

/// [`pack_rgba8`] of RGBA, BGRA, RGB or BGR / UNSIGNED_BYTE with the source rows
/// supplied by `row(y, out)` (`out` has `width` pixels) straight into `dst`: no
/// intermediate image, rows in parallel. For glReadPixels of the colour buffer when
/// pixel transfer is identity.
pub fn pack_rgba8_rows(
    width: i32,
    height: i32,
    format: GLenum,
    dst: &mut [u8],
    store: &PixelStore,
    row: impl Fn(usize, &mut [[u8; 4]]) + Sync,
) -> Result<(), GLenum> {
    use rayon::prelude::*;
    let store = store.for_2d();
    let n = width.max(0) as usize * height.max(0) as usize;
    let l = color_layout(
        width,
        height,
        1,
        format,
        GL_UNSIGNED_BYTE,
        n,
        dst.len(),
        &store,
    )?;
    if l.span == 0 {
        return Ok(());
    }
    let w = l.width;
    let swap = matches!(format, GL_BGRA | GL_BGR);
    let bpp = if matches!(format, GL_RGB | GL_BGR) {
        3
    } else {
        4
    };
    // Row y into `line` (its first bpp·w bytes), through `scratch` (w pixels) where
    // the group has three bytes.
    let put = |y: usize, line: &mut [u8], scratch: &mut [[u8; 4]]| {
        let line = &mut line[..bpp * w];
        if bpp == 4 {
            let out = line.as_chunks_mut::<4>().0;
            row(y, out);
            if swap {
                out.iter_mut().for_each(|p| p.swap(0, 2));
            }
        } else {
            row(y, scratch);
            let groups = line.as_chunks_mut::<3>().0.iter_mut().zip(&*scratch);
            if swap {
                groups.for_each(|(o, p)| *o = [p[2], p[1], p[0]]);
            } else {
                groups.for_each(|(o, p)| *o = [p[0], p[1], p[2]]);
            }
        }
    };
    if l.row_stride < bpp * w {
        // PACK_ROW_LENGTH below the width: rows overlap, later ones win, in order.
        let (mut line, mut scratch) = (vec![0u8; bpp * w], vec![[0u8; 4]; w]);
        for y in 0..l.height {
            put(y, &mut line, &mut scratch);
            let o = l.offset(0, y, 0);
            dst[o..o + bpp * w].copy_from_slice(&line);
        }
        return Ok(());
    }
    // Rows at `row_stride` from `start`; each writes only its own bpp·w bytes.
    let rows = dst[l.start..l.span].par_chunks_mut(l.row_stride);
    crate::raster::in_pool(|| {
        rows.take(l.height).enumerate().for_each_init(
            || vec![[0u8; 4]; if bpp == 3 { w } else { 0 }],
            |scratch, (y, line)| put(y, line, scratch),
        )
    });
    Ok(())
}

/// An 8-bit colour value k in a non-packed integer type, exactly table 4.6's
/// (2^b − 1)·k/255 (the byte's bits replicated) and, for the signed types,
/// ((2^b − 1)·c − 1)/2 rounded to nearest with 0 kept at 0 (as Mesa does); None for
/// the other types.
fn unorm8_to_component(type_: GLenum, k: u8) -> Option<u32> {
    let k = k as u32;
    Some(match type_ {
        GL_UNSIGNED_BYTE => k,
        GL_BYTE => k >> 1,
        GL_UNSIGNED_SHORT => k * 0x0101,
        GL_SHORT => (k * 0x0101) >> 1,
        GL_UNSIGNED_INT => k * 0x0101_0101,
        GL_INT => (k * 0x0101_0101) >> 1,
        _ => return None,
    })
}

/// glReadPixels of DEPTH_COMPONENT: clamps each value to [0, 1] and converts by table
/// 4.6 (2D layout). Errors as [`pack_rgba`].
pub fn pack_depth(
    width: i32,
    height: i32,
    type_: GLenum,
    src: &[f32],
    dst: &mut [u8],
    store: &PixelStore,
) -> Result<(), GLenum> {
    let store = store.for_2d();
    let l = image_layout(width, height, 1, GL_DEPTH_COMPONENT, type_, &store)?;
    if src.len() < l.width * l.height || dst.len() < l.span {
        return Err(GL_INVALID_OPERATION);
    }
    for y in 0..l.height {
        for x in 0..l.width {
            let f = clamp01(src[y * l.width + x]);
            let raw = float_to_component(type_, f);
            write_raw(
                dst,
                l.offset(x, y, 0),
                l.element_size,
                store.swap_bytes,
                raw,
            );
        }
    }
    Ok(())
}

/// glReadPixels of STENCIL_INDEX: masks each index (already through the index transfer)
/// by table 4.5, or converts it to float for FLOAT; BITMAP writes one bit per index
/// (LSB_FIRST order), leaving the other bits of the bytes unchanged.
pub fn pack_stencil(
    width: i32,
    height: i32,
    type_: GLenum,
    src: &[u32],
    dst: &mut [u8],
    store: &PixelStore,
) -> Result<(), GLenum> {
    let store = store.for_2d();
    let l = image_layout(width, height, 1, GL_STENCIL_INDEX, type_, &store)?;
    if src.len() < l.width * l.height || dst.len() < l.span {
        return Err(GL_INVALID_OPERATION);
    }
    for y in 0..l.height {
        let row = l.start + y * l.row_stride;
        for x in 0..l.width {
            let v = src[y * l.width + x];
            if l.bitmap {
                let bit = l.first_bit + x;
                let b = bit % 8;
                let shift = if store.lsb_first { b } else { 7 - b };
                if let Some(byte) = dst.get_mut(row + bit / 8) {
                    *byte = (*byte & !(1 << shift)) | (((v & 1) as u8) << shift);
                }
                continue;
            }
            let raw = match type_ {
                GL_UNSIGNED_BYTE => v & 0xff,
                GL_BYTE => v & 0x7f,
                GL_UNSIGNED_SHORT => v & 0xffff,
                GL_SHORT => v & 0x7fff,
                GL_UNSIGNED_INT => v,
                GL_INT => v & 0x7fff_ffff,
                GL_FLOAT => (v as f32).to_bits(),
                _ => 0,
            };
            write_raw(
                dst,
                row + x * l.group_bytes,
                l.element_size,
                store.swap_bytes,
                raw,
            );
        }
    }
    Ok(())
}
