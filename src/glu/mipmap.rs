//! gluScaleImage and gluBuild2DMipmaps arithmetic, with no GL context: the extern fns
//! in `super` supply the pixel-store state and receive the levels to upload.
//!
//! The results follow SGI's libGLU (Mesa's GLU 9.0) closely, because programs' images
//! were made with it: gluScaleImage goes through 16-bit intermediate components
//! (`fill`/`empty` below) and a box filter with fractional coverage that wraps at the
//! edges; gluBuild2DMipmaps keeps the caller's type, resizes a non-power-of-two image to
//! the "nearest" power of two with an area-weighted box filter computed in f32, then
//! halves with a 2×2 box (2×1 at the thin end), integer types rounding as GLU does
//! (`(a+b+c+d+2)/4`, but `(a+b)/2` truncating for the thin case).

use super::{GLU_INVALID_ENUM, GLU_INVALID_OPERATION, GLU_INVALID_VALUE};
use crate::gl::*;
use crate::pixel::format::{packed_components, packed_fields};
use crate::pixel::unpack::read_raw;
use crate::pixel::{PixelStore, components_in_format, is_packed_type};

/// Formats GLU accepts.
pub fn legal_format(format: GLenum) -> bool {
    matches!(
        format,
        GL_COLOR_INDEX
            | GL_STENCIL_INDEX
            | GL_DEPTH_COMPONENT
            | GL_RED
            | GL_GREEN
            | GL_BLUE
            | GL_ALPHA
            | GL_RGB
            | GL_RGBA
            | GL_LUMINANCE
            | GL_LUMINANCE_ALPHA
            | GL_BGR
            | GL_BGRA
    )
}

/// Types GLU accepts.
pub fn legal_type(type_: GLenum) -> bool {
    type_ == GL_BITMAP
        || matches!(
            type_,
            GL_BYTE
                | GL_UNSIGNED_BYTE
                | GL_SHORT
                | GL_UNSIGNED_SHORT
                | GL_INT
                | GL_UNSIGNED_INT
                | GL_FLOAT
        )
        || is_packed_type(type_)
}

/// Packed types must come with RGB (3 components) or RGBA/BGRA (4).
pub fn legal_format_for_type(format: GLenum, type_: GLenum) -> bool {
    match packed_components(type_) {
        None => true,
        Some(3) => format == GL_RGB,
        Some(_) => matches!(format, GL_RGBA | GL_BGRA),
    }
}

/// gluBuild*Mipmaps' argument check: GLU_INVALID_ENUM for an unknown format or type
/// or STENCIL_INDEX, GLU_INVALID_OPERATION for a packed type with the wrong format.
pub fn check_mipmap_args(format: GLenum, type_: GLenum) -> Result<(), GLenum> {
    if !legal_format(format) || !legal_type(type_) || format == GL_STENCIL_INDEX {
        return Err(GLU_INVALID_ENUM);
    }
    if !legal_format_for_type(format, type_) {
        return Err(GLU_INVALID_OPERATION);
    }
    Ok(())
}

/// GLU's "nearest power of two": walks down to 1 or 3; 3 rounds up (so 3 → 4, 5 → 4,
/// 6 → 8, 12 → 16, 10 → 8). `None` for 0.
pub fn nearest_power(value: u32) -> Option<u32> {
    if value == 0 {
        return None;
    }
    let (mut v, mut i) = (value, 1u32);
    loop {
        if v == 1 {
            return Some(i);
        } else if v == 3 {
            return Some(i.saturating_mul(4));
        }
        v >>= 1;
        i = i.saturating_mul(2);
    }
}

/// log2 of a power of two, `None` otherwise.
pub fn compute_log(value: u32) -> Option<u32> {
    value.is_power_of_two().then(|| value.trailing_zeros())
}

/// Elements per group as GLU counts them (1 for packed types).
fn elements_per_group(format: GLenum, type_: GLenum) -> usize {
    if is_packed_type(type_) {
        1
    } else {
        components_in_format(format).unwrap_or(1)
    }
}

fn element_size(type_: GLenum) -> usize {
    crate::pixel::bytes_per_element(type_).unwrap_or(1)
}

/// Native-endian bytes of one element.
fn put(out: &mut Vec<u8>, size: usize, v: u32) {
    match size {
        1 => out.push(v as u8),
        2 => out.extend_from_slice(&(v as u16).to_ne_bytes()),
        _ => out.extend_from_slice(&v.to_ne_bytes()),
    }
}

/// An image in memory, walked the way GLU walks it (`rowsize` already aligned).
#[derive(Clone, Copy)]
struct View<'a> {
    data: &'a [u8],
    start: usize,
    rowsize: usize,
    group: usize,
    elem: usize,
    swap: bool,
}

impl View<'_> {
    /// Raw bits of element `k` of group (x, y). Like the C code, a column past the row
    /// end reads on into memory; past the data it reads 0.
    #[inline]
    fn raw(&self, x: i64, y: i64, k: usize) -> u32 {
        let off = self.start as i64
            + y * self.rowsize as i64
            + x * self.group as i64
            + (k * self.elem) as i64;
        if off < 0 {
            return 0;
        }
        read_raw(self.data, off as usize, self.elem, self.swap)
    }
}

fn user_view<'a>(
    data: &'a [u8],
    width: i32,
    format: GLenum,
    type_: GLenum,
    store: &PixelStore,
) -> View<'a> {
    let cmpts = elements_per_group(format, type_);
    let elem = element_size(type_);
    let groups_per_line = if store.row_length > 0 {
        store.row_length as usize
    } else {
        width.max(0) as usize
    };
    let group = elem * cmpts;
    let mut rowsize = groups_per_line * group;
    let a = store.alignment.max(1) as usize;
    rowsize = rowsize.next_multiple_of(a);
    View {
        data,
        start: store.skip_rows.max(0) as usize * rowsize
            + store.skip_pixels.max(0) as usize * group,
        rowsize,
        group,
        elem,
        swap: store.swap_bytes && elem > 1,
    }
}

fn compact_view(data: &[u8], width: usize, format: GLenum, type_: GLenum) -> View<'_> {
    let cmpts = elements_per_group(format, type_);
    let elem = element_size(type_);
    View {
        data,
        start: 0,
        rowsize: width * cmpts * elem,
        group: cmpts * elem,
        elem,
        swap: false,
    }
}

// ---- packed pixels: components as floats in [0, 1] ----

fn extract_packed(type_: GLenum, format: GLenum, raw: u32) -> [f32; 4] {
    let mut c = [0.0f32; 4];
    let slots = if format == GL_BGRA {
        [2, 1, 0, 3]
    } else {
        [0, 1, 2, 3]
    };
    for (i, &(shift, bits)) in packed_fields(type_).iter().enumerate() {
        let max = ((1u64 << bits) - 1) as f64;
        c[slots[i]] = (((raw >> shift) as u64 & ((1u64 << bits) - 1)) as f64 / max) as f32;
    }
    c
}

fn shove_packed(type_: GLenum, format: GLenum, c: [f32; 4]) -> u32 {
    let slots = if format == GL_BGRA {
        [2, 1, 0, 3]
    } else {
        [0, 1, 2, 3]
    };
    let mut v = 0u32;
    for (i, &(shift, bits)) in packed_fields(type_).iter().enumerate() {
        let max = ((1u64 << bits) - 1) as u32;
        let q = ((c[slots[i]] * max as f32) as f64 + 0.5) as u32;
        v |= (q & max) << shift;
    }
    v
}

/// Number of float components of a packed type's group (table 3.8).
fn packed_count(type_: GLenum) -> usize {
    packed_components(type_).unwrap_or(4)
}

// ---- halving in the caller's type (halveImage_* of GLU) ----

fn combine4(type_: GLenum, a: u32, b: u32, c: u32, d: u32) -> u32 {
    match type_ {
        GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT => (a + b + c + d + 2) / 4,
        GL_BYTE => {
            let s = (a as u8 as i8) as i32
                + (b as u8 as i8) as i32
                + (c as u8 as i8) as i32
                + (d as u8 as i8) as i32;
            ((s + 2) / 4) as i8 as u8 as u32
        }
        GL_SHORT => {
            let s = (a as u16 as i16) as i32
                + (b as u16 as i16) as i32
                + (c as u16 as i16) as i32
                + (d as u16 as i16) as i32;
            ((s + 2) / 4) as i16 as u16 as u32
        }
        GL_UNSIGNED_INT => ((a as f64 + b as f64 + c as f64 + d as f64) / 4.0 + 0.5) as u32,
        GL_INT => {
            let s = a as i32 as f32 + b as i32 as f32 + c as i32 as f32 + d as i32 as f32;
            ((s / 4.0) as f64 + 0.5) as i32 as u32
        }
        GL_FLOAT => {
            let s = f32::from_bits(a) + f32::from_bits(b) + f32::from_bits(c) + f32::from_bits(d);
            (s / 4.0).to_bits()
        }
        _ => 0,
    }
}

fn combine2(type_: GLenum, a: u32, b: u32) -> u32 {
    match type_ {
        GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT => (a + b) / 2,
        GL_BYTE => (((a as u8 as i8) as i32 + (b as u8 as i8) as i32) / 2) as i8 as u8 as u32,
        GL_SHORT => {
            (((a as u16 as i16) as i32 + (b as u16 as i16) as i32) / 2) as i16 as u16 as u32
        }
        GL_UNSIGNED_INT => ((a as f64 + b as f64) / 2.0) as u32,
        GL_INT => (((a as i32 as f32 + b as i32 as f32) / 2.0) as i32) as u32,
        GL_FLOAT => ((f32::from_bits(a) + f32::from_bits(b)) / 2.0).to_bits(),
        _ => 0,
    }
}

/// One destination row of the 2×2 box on bytes (`(a+b+c+d+2)/4`, as `combine4`) from
/// source rows `r0` and `r1`, groups of `G` bytes: fixed-size chunks so the loop unrolls
/// and vectorizes.
fn halve_row_u8<const G: usize>(r0: &[u8], r1: &[u8], out: &mut [u8]) {
    let pairs0 = r0.chunks_exact(2 * G);
    let pairs1 = r1.chunks_exact(2 * G);
    for ((o, a), b) in out.chunks_exact_mut(G).zip(pairs0).zip(pairs1) {
        for k in 0..G {
            let s = a[k] as u16 + a[G + k] as u16 + b[k] as u16 + b[G + k] as u16;
            o[k] = ((s + 2) >> 2) as u8;
        }
    }
}

/// [`halve`] of an UNSIGNED_BYTE image at least 2×2 whose taps all lie inside `v.data`
/// (the common gluBuild2DMipmaps case): row by row, rows in parallel for large levels.
/// None when the image is not of that kind.
fn halve_u8(v: &View, width: usize, height: usize, type_: GLenum) -> Option<Vec<u8>> {
    use rayon::prelude::*;
    let g = v.group;
    if type_ != GL_UNSIGNED_BYTE || width < 2 || height < 2 || !(1..=4).contains(&g) {
        return None;
    }
    let (nw, nh) = (width / 2, height / 2);
    let last = v.start + (2 * nh - 1) * v.rowsize + 2 * nw * g;
    if last > v.data.len() {
        return None;
    }
    let mut out = vec![0u8; nw * nh * g];
    let row = |(i, o): (usize, &mut [u8])| {
        let r0 = &v.data[v.start + 2 * i * v.rowsize..][..2 * nw * g];
        let r1 = &v.data[v.start + (2 * i + 1) * v.rowsize..][..2 * nw * g];
        match g {
            1 => halve_row_u8::<1>(r0, r1, o),
            2 => halve_row_u8::<2>(r0, r1, o),
            3 => halve_row_u8::<3>(r0, r1, o),
            _ => halve_row_u8::<4>(r0, r1, o),
        }
    };
    // Below this many bytes a level is done before the threads would have started.
    if out.len() >= 1 << 16 {
        crate::raster::in_pool(|| out.par_chunks_mut(nw * g).enumerate().for_each(row));
    } else {
        out.chunks_mut(nw * g).enumerate().for_each(row);
    }
    Some(out)
}

/// Halves a `width × height` image (not 1×1) into a compact image of
/// max(w/2,1) × max(h/2,1) groups, in the same format and type.
fn halve(v: &View, width: usize, height: usize, format: GLenum, type_: GLenum) -> Vec<u8> {
    match halve_u8(v, width, height, type_) {
        Some(out) => out,
        None => halve_any(v, width, height, format, type_),
    }
}

/// [`halve`] for any type and size, a group at a time.
fn halve_any(v: &View, width: usize, height: usize, format: GLenum, type_: GLenum) -> Vec<u8> {
    let (nw, nh) = ((width / 2).max(1), (height / 2).max(1));
    let mut out = Vec::with_capacity(nw * nh * v.group);
    let one_d = width == 1 || height == 1;
    // Sample positions of the 2 or 4 source groups for destination (j, i), in a fixed
    // array: this runs per texel of every level, where a Vec each was most of its time.
    let taps = |j: usize, i: usize| -> ([(i64, i64); 4], usize) {
        let (x, y) = (2 * j as i64, 2 * i as i64);
        if !one_d {
            ([(x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1)], 4)
        } else if height == 1 {
            ([(x, 0), (x + 1, 0), (0, 0), (0, 0)], 2)
        } else {
            ([(0, y), (0, y + 1), (0, 0), (0, 0)], 2)
        }
    };
    for i in 0..nh {
        for j in 0..nw {
            let (taps, count) = taps(j, i);
            let t = &taps[..count];
            if is_packed_type(type_) {
                let n = packed_count(type_);
                let mut px = [[0.0f32; 4]; 4];
                for (p, &(x, y)) in px.iter_mut().zip(t) {
                    *p = extract_packed(type_, format, v.raw(x, y, 0));
                }
                let px = &px[..count];
                let mut c = [0.0f32; 4];
                for (k, ck) in c.iter_mut().enumerate().take(n) {
                    let s: f32 = px.iter().map(|p| p[k]).sum();
                    *ck = s / px.len() as f32;
                }
                put(&mut out, v.elem, shove_packed(type_, format, c));
            } else {
                for k in 0..v.group / v.elem {
                    let mut r = [0u32; 4];
                    for (r, &(x, y)) in r.iter_mut().zip(t) {
                        *r = v.raw(x, y, k);
                    }
                    let val = if count == 4 {
                        combine4(type_, r[0], r[1], r[2], r[3])
                    } else {
                        combine2(type_, r[0], r[1])
                    };
                    put(&mut out, v.elem, val);
                }
            }
        }
    }
    out
}

// ---- resizing in the caller's type (scale_internal_* of GLU) ----

/// Final conversion of an averaged component to the type (C float → integer
/// conversion truncates; out-of-range values saturate here where C is undefined).
fn from_average(type_: GLenum, v: f32) -> u32 {
    match type_ {
        GL_UNSIGNED_BYTE => v as u8 as u32,
        GL_BYTE => v as i8 as u8 as u32,
        GL_UNSIGNED_SHORT => v as u16 as u32,
        GL_SHORT => v as i16 as u16 as u32,
        GL_UNSIGNED_INT => v as u32,
        GL_INT => v as i32 as u32,
        GL_FLOAT => v.to_bits(),
        _ => 0,
    }
}

fn element_value(type_: GLenum, raw: u32) -> f32 {
    match type_ {
        GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT => raw as f32,
        GL_BYTE => (raw as u8 as i8) as f32,
        GL_SHORT => (raw as u16 as i16) as f32,
        GL_UNSIGNED_INT => raw as f32,
        GL_INT => (raw as i32) as f32,
        GL_FLOAT => f32::from_bits(raw),
        _ => 0.0,
    }
}

/// Area-weighted resize of `win × hin` to `wout × hout` (GLU's typed scale routines);
/// exact halving goes to [`halve`].
#[allow(clippy::too_many_arguments)]
fn scale_typed(
    v: &View,
    win: usize,
    hin: usize,
    wout: usize,
    hout: usize,
    format: GLenum,
    type_: GLenum,
) -> Vec<u8> {
    if win == wout * 2 && hin == hout * 2 {
        return halve(v, win, hin, format, type_);
    }
    let packed = is_packed_type(type_);
    let ncomp = if packed {
        packed_count(type_)
    } else {
        v.group / v.elem
    };
    // One group's components as floats.
    let get = |x: i32, y: i32| -> [f32; 4] {
        let mut c = [0.0f32; 4];
        if packed {
            let p = extract_packed(type_, format, v.raw(x as i64, y as i64, 0));
            c[..ncomp].copy_from_slice(&p[..ncomp]);
        } else {
            for (k, ck) in c.iter_mut().enumerate().take(ncomp) {
                *ck = element_value(type_, v.raw(x as i64, y as i64, k));
            }
        }
        c
    };
    let (wi, hi) = (win as i32, hin as i32);
    let convy = hi as f32 / hout as f32;
    let convx = wi as f32 / wout as f32;
    let convy_int = convy.floor() as i32;
    let convy_float = convy - convy_int as f32;
    let convx_int = convx.floor() as i32;
    let convx_float = convx - convx_int as f32;
    let area = convx * convy;
    let mut out = Vec::with_capacity(wout * hout * v.group);
    let (mut lowy_int, mut lowy_float) = (0i32, 0.0f32);
    let (mut highy_int, mut highy_float) = (convy_int, convy_float);
    for _ in 0..hout {
        if highy_int >= hi {
            highy_int = hi - 1;
        }
        let (mut lowx_int, mut lowx_float) = (0i32, 0.0f32);
        let (mut highx_int, mut highx_float) = (convx_int, convx_float);
        for _ in 0..wout {
            let mut totals = [0.0f32; 4];
            let mut add = |c: [f32; 4], w: f32| {
                for k in 0..ncomp {
                    totals[k] += c[k] * w;
                }
            };
            if highy_int > lowy_int && highx_int > lowx_int {
                let y_percent = 1.0 - lowy_float;
                add(get(lowx_int, lowy_int), y_percent * (1.0 - lowx_float));
                for l in lowx_int + 1..highx_int {
                    add(get(l, lowy_int), y_percent);
                }
                add(get(highx_int, lowy_int), y_percent * highx_float);
                let y_percent = highy_float;
                add(get(lowx_int, highy_int), y_percent * (1.0 - lowx_float));
                for l in lowx_int + 1..highx_int {
                    add(get(l, highy_int), y_percent);
                }
                add(get(highx_int, highy_int), y_percent * highx_float);
                for m in lowy_int + 1..highy_int {
                    let (left, right) = (get(lowx_int, m), get(highx_int, m));
                    for k in 0..ncomp {
                        totals[k] += left[k] * (1.0 - lowx_float) + right[k] * highx_float;
                    }
                }
            } else if highy_int > lowy_int {
                let x_percent = highx_float - lowx_float;
                add(get(lowx_int, lowy_int), (1.0 - lowy_float) * x_percent);
                for m in lowy_int + 1..highy_int {
                    add(get(lowx_int, m), x_percent);
                }
                add(get(lowx_int, highy_int), x_percent * highy_float);
            } else if highx_int > lowx_int {
                let y_percent = highy_float - lowy_float;
                add(get(lowx_int, lowy_int), (1.0 - lowx_float) * y_percent);
                for l in lowx_int + 1..highx_int {
                    add(get(l, lowy_int), y_percent);
                }
                add(get(highx_int, lowy_int), y_percent * highx_float);
            } else {
                let percent = (highy_float - lowy_float) * (highx_float - lowx_float);
                add(get(lowx_int, lowy_int), percent);
            }
            for m in lowy_int + 1..highy_int {
                for l in lowx_int + 1..highx_int {
                    let c = get(l, m);
                    for k in 0..ncomp {
                        totals[k] += c[k];
                    }
                }
            }
            if packed {
                let mut c = [0.0f32; 4];
                for k in 0..ncomp {
                    c[k] = totals[k] / area;
                }
                put(&mut out, v.elem, shove_packed(type_, format, c));
            } else {
                for t in totals.iter().take(ncomp) {
                    put(&mut out, v.elem, from_average(type_, t / area));
                }
            }
            lowx_int = highx_int;
            lowx_float = highx_float;
            highx_int += convx_int;
            highx_float += convx_float;
            if highx_float > 1.0 {
                highx_float -= 1.0;
                highx_int += 1;
            }
        }
        lowy_int = highy_int;
        lowy_float = highy_float;
        highy_int += convy_int;
        highy_float += convy_float;
        if highy_float > 1.0 {
            highy_float -= 1.0;
            highy_int += 1;
        }
    }
    out
}

// ---- 16-bit intermediate images (gluScaleImage, BITMAP mipmaps) ----

fn is_index(format: GLenum) -> bool {
    format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX
}

/// The caller's image as 16-bit components (GLU's fill_image), honouring the unpack
/// modes. Packed types expand to their 3 or 4 components.
pub(crate) fn fill(
    width: usize,
    height: usize,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    store: &PixelStore,
) -> Vec<u16> {
    let index = is_index(format);
    let cmpts = elements_per_group(format, type_);
    let mut out = Vec::new();
    if type_ == GL_BITMAP {
        let gpl = if store.row_length > 0 {
            store.row_length as usize
        } else {
            width
        };
        let mut rowsize = (gpl * cmpts).div_ceil(8);
        let a = store.alignment.max(1) as usize;
        rowsize = rowsize.next_multiple_of(a);
        let skip_bits = store.skip_pixels.max(0) as usize * cmpts;
        let start = store.skip_rows.max(0) as usize * rowsize + skip_bits / 8;
        for i in 0..height {
            let mut byte = start + i * rowsize;
            let mut bit = skip_bits % 8;
            for _ in 0..width * cmpts {
                let b = data.get(byte).copied().unwrap_or(0);
                let set = if store.lsb_first {
                    b & (1 << bit)
                } else {
                    b & (1 << (7 - bit))
                };
                out.push(if set != 0 {
                    if index { 1 } else { 65535 }
                } else {
                    0
                });
                bit += 1;
                if bit == 8 {
                    bit = 0;
                    byte += 1;
                }
            }
        }
        return out;
    }
    let v = user_view(data, width as i32, format, type_, store);
    for y in 0..height as i64 {
        for x in 0..width as i64 {
            if is_packed_type(type_) {
                // Field order, whatever the format: `empty` writes them back in order.
                let c = extract_packed(type_, GL_RGBA, v.raw(x, y, 0));
                for ck in c.iter().take(packed_count(type_)) {
                    out.push((ck * 65535.0) as u16);
                }
                continue;
            }
            for k in 0..cmpts {
                let r = v.raw(x, y, k);
                let s: u16 = match type_ {
                    GL_UNSIGNED_BYTE => {
                        if index {
                            r as u16
                        } else {
                            (r * 257) as u16
                        }
                    }
                    GL_BYTE => {
                        let b = r as u8 as i8 as i32;
                        if index { b as u16 } else { (b * 516) as u16 }
                    }
                    GL_UNSIGNED_SHORT => r as u16,
                    GL_SHORT => {
                        let s = r as u16 as i16 as i32;
                        if index { s as u16 } else { (s * 2) as u16 }
                    }
                    GL_UNSIGNED_INT => {
                        if index {
                            r as u16
                        } else {
                            (r >> 16) as u16
                        }
                    }
                    GL_INT => {
                        if index {
                            r as u16
                        } else {
                            ((r as i32) >> 15) as u16
                        }
                    }
                    GL_FLOAT => {
                        let f = f32::from_bits(r);
                        if index {
                            f as u16
                        } else {
                            (65535.0 * f) as u16
                        }
                    }
                    _ => 0,
                };
                out.push(s);
            }
        }
    }
    out
}

/// 16-bit components back to the caller's type (GLU's empty_image) under the pack
/// modes; writes only the groups' bytes (and bits for BITMAP).
#[allow(clippy::too_many_arguments)]
fn empty(
    width: usize,
    height: usize,
    format: GLenum,
    type_: GLenum,
    src: &[u16],
    dst: &mut [u8],
    store: &PixelStore,
) {
    let index = is_index(format);
    let cmpts = elements_per_group(format, type_);
    if type_ == GL_BITMAP {
        let gpl = if store.row_length > 0 {
            store.row_length as usize
        } else {
            width
        };
        let mut rowsize = (gpl * cmpts).div_ceil(8);
        let a = store.alignment.max(1) as usize;
        rowsize = rowsize.next_multiple_of(a);
        let skip_bits = store.skip_pixels.max(0) as usize * cmpts;
        let start = store.skip_rows.max(0) as usize * rowsize + skip_bits / 8;
        let mut n = 0;
        for i in 0..height {
            let mut byte = start + i * rowsize;
            let mut bit = skip_bits % 8;
            for _ in 0..width * cmpts {
                let s = src.get(n).copied().unwrap_or(0);
                n += 1;
                let on = if index { s & 1 != 0 } else { s > 32767 };
                let mask = if store.lsb_first {
                    1u8 << bit
                } else {
                    1u8 << (7 - bit)
                };
                if let Some(b) = dst.get_mut(byte) {
                    if on { *b |= mask } else { *b &= !mask }
                }
                bit += 1;
                if bit == 8 {
                    bit = 0;
                    byte += 1;
                }
            }
        }
        return;
    }
    let elem = element_size(type_);
    let group = elem * cmpts;
    let gpl = if store.row_length > 0 {
        store.row_length as usize
    } else {
        width
    };
    let mut rowsize = gpl * group;
    let a = store.alignment.max(1) as usize;
    rowsize = rowsize.next_multiple_of(a);
    let start =
        store.skip_rows.max(0) as usize * rowsize + store.skip_pixels.max(0) as usize * group;
    let swap = store.swap_bytes && elem > 1;
    let mut n = 0usize;
    let mut next = || {
        let v = src.get(n).copied().unwrap_or(0);
        n += 1;
        v
    };
    for y in 0..height {
        for x in 0..width {
            let base = start + y * rowsize + x * group;
            if is_packed_type(type_) {
                let mut c = [0.0f32; 4];
                for ck in c.iter_mut().take(packed_count(type_)) {
                    *ck = (next() as f64 / 65535.0) as f32;
                }
                write(dst, base, elem, swap, shove_packed(type_, GL_RGBA, c));
                continue;
            }
            for k in 0..cmpts {
                let s = next() as u32;
                let raw = match type_ {
                    GL_UNSIGNED_BYTE => {
                        if index {
                            s & 0xff
                        } else {
                            s >> 8
                        }
                    }
                    GL_BYTE => {
                        if index {
                            s & 0xff
                        } else {
                            s >> 9
                        }
                    }
                    GL_UNSIGNED_SHORT => s,
                    GL_SHORT => {
                        if index {
                            s
                        } else {
                            s >> 1
                        }
                    }
                    GL_UNSIGNED_INT => {
                        if index {
                            s
                        } else {
                            s.wrapping_mul(65537)
                        }
                    }
                    GL_INT => {
                        if index {
                            s
                        } else {
                            s.wrapping_mul(65537) / 2
                        }
                    }
                    GL_FLOAT => {
                        if index {
                            (s as f32).to_bits()
                        } else {
                            (s as f32 / 65535.0).to_bits()
                        }
                    }
                    _ => 0,
                };
                write(dst, base + k * elem, elem, swap, raw);
            }
        }
    }
}

fn write(dst: &mut [u8], off: usize, size: usize, swap: bool, v: u32) {
    let mut b = [0u8; 4];
    match size {
        1 => b[0] = v as u8,
        2 => b[..2].copy_from_slice(&(v as u16).to_ne_bytes()),
        _ => b.copy_from_slice(&v.to_ne_bytes()),
    }
    if swap {
        b[..size].reverse();
    }
    if let Some(d) = dst.get_mut(off..off + size) {
        d.copy_from_slice(&b[..size]);
    }
}

/// Halving of 16-bit intermediate images (GLU's halveImage): always 2×2 with rounding.
fn halve16(c: usize, w: usize, h: usize, src: &[u16]) -> Vec<u16> {
    let (nw, nh) = (w / 2, h / 2);
    let mut out = Vec::with_capacity(nw * nh * c);
    let at =
        |x: usize, y: usize, k: usize| src.get((y * w + x) * c + k).copied().unwrap_or(0) as u32;
    for i in 0..nh {
        for j in 0..nw {
            for k in 0..c {
                let s = at(2 * j, 2 * i, k)
                    + at(2 * j + 1, 2 * i, k)
                    + at(2 * j, 2 * i + 1, k)
                    + at(2 * j + 1, 2 * i + 1, k);
                out.push(((s + 2) / 4) as u16);
            }
        }
    }
    out
}

/// GLU's scale_internal on 16-bit components: box filter over the source footprint of
/// each destination pixel, wrapping around the edges, `(total + ½) / area`.
pub(crate) fn scale16(
    c: usize,
    win: usize,
    hin: usize,
    src: &[u16],
    wout: usize,
    hout: usize,
) -> Vec<u16> {
    if win == wout * 2 && hin == hout * 2 {
        return halve16(c, win, hin, src);
    }
    let convy = hin as f32 / hout as f32;
    let convx = win as f32 / wout as f32;
    let (halfconvx, halfconvy) = (convx / 2.0, convy / 2.0);
    let mut out = vec![0u16; wout * hout * c];
    for i in 0..hout {
        let y = (convy as f64 * (i as f64 + 0.5)) as f32;
        let (highy, lowy) = if hin > hout {
            (y + halfconvy, y - halfconvy)
        } else {
            ((y as f64 + 0.5) as f32, (y as f64 - 0.5) as f32)
        };
        for j in 0..wout {
            let x = (convx as f64 * (j as f64 + 0.5)) as f32;
            let (highx, lowx) = if win > wout {
                (x + halfconvx, x - halfconvx)
            } else {
                ((x as f64 + 0.5) as f32, (x as f64 - 0.5) as f32)
            };
            let mut totals = [0.0f32; 4];
            let mut area = 0.0f32;
            let mut yy = lowy;
            let mut yint = lowy.floor() as i64;
            // Bounded loops: each step advances one whole source texel.
            while yy < highy {
                let yindex = yint.rem_euclid(hin as i64) as usize;
                let ypercent = if highy < (yint + 1) as f32 {
                    highy - yy
                } else {
                    (yint + 1) as f32 - yy
                };
                let mut xx = lowx;
                let mut xint = lowx.floor() as i64;
                while xx < highx {
                    let xindex = xint.rem_euclid(win as i64) as usize;
                    let xpercent = if highx < (xint + 1) as f32 {
                        highx - xx
                    } else {
                        (xint + 1) as f32 - xx
                    };
                    let percent = xpercent * ypercent;
                    area += percent;
                    let t = (xindex + yindex * win) * c;
                    for (k, tot) in totals.iter_mut().enumerate().take(c) {
                        *tot += src.get(t + k).copied().unwrap_or(0) as f32 * percent;
                    }
                    xint += 1;
                    xx = xint as f32;
                }
                yint += 1;
                yy = yint as f32;
            }
            let t = (j + i * wout) * c;
            for k in 0..c {
                out[t + k] = ((totals[k] + 0.5) / area) as u16;
            }
        }
    }
    out
}

/// gluScaleImage's validation: sizes of 0 → `Ok(false)` (nothing to do, GLU returns 0),
/// negative → GLU_INVALID_VALUE, unknown format/type → GLU_INVALID_ENUM, packed type
/// with the wrong format → GLU_INVALID_OPERATION.
pub fn check_scale_args(
    format: GLenum,
    win: i32,
    hin: i32,
    type_in: GLenum,
    wout: i32,
    hout: i32,
    type_out: GLenum,
) -> Result<bool, GLenum> {
    if win == 0 || hin == 0 || wout == 0 || hout == 0 {
        return Ok(false);
    }
    if win < 0 || hin < 0 || wout < 0 || hout < 0 {
        return Err(GLU_INVALID_VALUE);
    }
    if !legal_format(format) || !legal_type(type_in) || !legal_type(type_out) {
        return Err(GLU_INVALID_ENUM);
    }
    if !legal_format_for_type(format, type_in) || !legal_format_for_type(format, type_out) {
        return Err(GLU_INVALID_OPERATION);
    }
    Ok(true)
}

/// Bytes GLU reads from (or writes to) a caller's `w × h` image under `store`, by GLU's
/// own row rules (which also allow BITMAP with any format). `None` if it overflows.
pub fn glu_image_bytes(
    w: i32,
    h: i32,
    format: GLenum,
    type_: GLenum,
    store: &PixelStore,
) -> Option<usize> {
    if w <= 0 || h <= 0 {
        return Some(0);
    }
    let (w, h) = (w as u128, h as u128);
    let cmpts = elements_per_group(format, type_) as u128;
    let gpl = if store.row_length > 0 {
        store.row_length as u128
    } else {
        w
    };
    let a = store.alignment.max(1) as u128;
    let align = |r: u128| r.next_multiple_of(a);
    let (sr, sp) = (
        store.skip_rows.max(0) as u128,
        store.skip_pixels.max(0) as u128,
    );
    let span = if type_ == GL_BITMAP {
        let rowsize = align((gpl * cmpts).div_ceil(8));
        let skip_bits = sp * cmpts;
        sr * rowsize + skip_bits / 8 + (h - 1) * rowsize + (skip_bits % 8 + w * cmpts).div_ceil(8)
    } else {
        let group = element_size(type_) as u128 * cmpts;
        let rowsize = align(gpl * group);
        sr * rowsize + sp * group + (h - 1) * rowsize + w * group
    };
    (span <= isize::MAX as u128).then_some(span as usize)
}

/// gluScaleImage without a context: `unpack` and `pack` are the GL's current pixel
/// store modes. Returns 0-style `Ok(())` or a GLU error.
#[allow(clippy::too_many_arguments)]
pub fn scale_image(
    format: GLenum,
    win: i32,
    hin: i32,
    type_in: GLenum,
    data_in: &[u8],
    wout: i32,
    hout: i32,
    type_out: GLenum,
    data_out: &mut [u8],
    unpack: &PixelStore,
    pack: &PixelStore,
) -> Result<(), GLenum> {
    if !check_scale_args(format, win, hin, type_in, wout, hout, type_out)? {
        return Ok(());
    }
    let (win, hin, wout, hout) = (win as usize, hin as usize, wout as usize, hout as usize);
    let before = fill(win, hin, format, type_in, data_in, unpack);
    // Packed types expand to several 16-bit components; GLU counts components by format.
    // GLU counts the 16-bit components by format; packed types expand to as many.
    let c = components_in_format(format).unwrap_or(1);
    let after = scale16(c, win, hin, &before, wout, hout);
    empty(wout, hout, format, type_out, &after, data_out, pack);
    Ok(())
}

/// Where gluBuild2DMipmaps sends its levels, and how it asks whether a size fits.
pub trait MipmapSink {
    /// glTexImage2D(target, level, internalFormat, width, height, 0, format, type_,
    /// data) with `store` as the unpack modes.
    #[allow(clippy::too_many_arguments)]
    fn tex_image_2d(
        &mut self,
        level: i32,
        width: i32,
        height: i32,
        format: GLenum,
        type_: GLenum,
        data: &[u8],
        store: &PixelStore,
    );
    /// GLU's proxy probe: would a `width × height` level-1 image (and its mipmaps) be
    /// accepted? (glTexImage2D on the proxy target, then TEXTURE_WIDTH != 0.)
    fn level_one_fits(&mut self, width: i32, height: i32) -> bool;
}

/// GLU's closestFit: the nearest powers of two, halved until the proxy probe accepts
/// their level 1; `max_size` is the fallback clamp when even 1×1 fails.
pub fn closest_fit(
    width: i32,
    height: i32,
    max_size: i32,
    sink: &mut dyn MipmapSink,
) -> (i32, i32) {
    let np = |v: i32| nearest_power(v.max(1) as u32).unwrap_or(1).min(1 << 30) as i32;
    let (mut w, mut h) = (np(width), np(height));
    loop {
        let w1 = if w > 1 { w >> 1 } else { w };
        let h1 = if h > 1 { h >> 1 } else { h };
        if sink.level_one_fits(w1, h1) {
            return (w, h);
        }
        if w == 1 && h == 1 {
            let m = max_size.max(1);
            return (np(width).min(m), np(height).min(m));
        }
        w = w1;
        h = h1;
    }
}

/// GLU's computeLog as a signed number: log2 of a power of two, −1 otherwise.
fn log_or_minus_one(v: i32) -> i32 {
    compute_log(v.max(0) as u32).map_or(-1, |l| l as i32)
}

/// GLU's isLegalLevels: `user <= base <= max <= total`, `base >= 0`.
pub fn legal_levels(user: i32, base: i32, max: i32, total: i32) -> bool {
    !(base < 0 || base < user || max < base || total < max)
}

/// gluBuild2DMipmaps without a context. `data` is the caller's image under `unpack`
/// (the slice spans [`crate::pixel::image_bytes`] bytes). Level 0 is sent as the
/// caller's own data and modes when its size is already a power of two; every other
/// level is a tightly packed image (`PixelStore::packed()`), so the sink need not
/// restore anything between calls. Errors: GLU_INVALID_VALUE for sizes < 1, then the
/// [`check_mipmap_args`] errors.
#[allow(clippy::too_many_arguments)]
pub fn build_2d_mipmaps(
    width: i32,
    height: i32,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    unpack: &PixelStore,
    max_size: i32,
    sink: &mut dyn MipmapSink,
) -> Result<(), GLenum> {
    check_mipmap_args(format, type_)?;
    if width < 1 || height < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    let (nw, nh) = closest_fit(width, height, max_size, sink);
    let levels = log_or_minus_one(nw).max(log_or_minus_one(nh));
    let lv = LevelRange {
        user: 0,
        base: 0,
        max: levels,
    };
    build_2d_core(width, height, nw, nh, format, type_, data, unpack, lv, sink)
}

/// The level numbers a gluBuild*MipmapLevels call makes: the caller's image is level
/// `user`; only levels `base..=max` are sent to the GL.
#[derive(Clone, Copy, Debug)]
pub struct LevelRange {
    pub user: i32,
    pub base: i32,
    pub max: i32,
}

impl LevelRange {
    fn sends(&self, level: i32) -> bool {
        self.base <= level && level <= self.max
    }
}

/// gluBuild2DMipmapLevels without a context: no resizing (the sizes should be powers
/// of two), the caller's image is level `user`, levels `base..=max` are sent.
/// GLU_INVALID_VALUE unless `user <= base <= max <= user + log2(max(width, height))`.
#[allow(clippy::too_many_arguments)]
pub fn build_2d_mipmap_levels(
    width: i32,
    height: i32,
    format: GLenum,
    type_: GLenum,
    lv: LevelRange,
    data: &[u8],
    unpack: &PixelStore,
    sink: &mut dyn MipmapSink,
) -> Result<(), GLenum> {
    check_mipmap_args(format, type_)?;
    if width < 1 || height < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    let total = log_or_minus_one(width).max(log_or_minus_one(height)) + lv.user;
    if !legal_levels(lv.user, lv.base, lv.max, total) {
        return Err(GLU_INVALID_VALUE);
    }
    build_2d_core(
        width, height, width, height, format, type_, data, unpack, lv, sink,
    )
}

/// GLU's 2-D level builder: the caller's `width × height` image made `nw × nh` at
/// level `lv.user`, then halved down to 1 × 1.
#[allow(clippy::too_many_arguments)]
fn build_2d_core(
    width: i32,
    height: i32,
    nw: i32,
    nh: i32,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    unpack: &PixelStore,
    lv: LevelRange,
    sink: &mut dyn MipmapSink,
) -> Result<(), GLenum> {
    let levels = log_or_minus_one(nw).max(log_or_minus_one(nh)) + lv.user;
    let packed = PixelStore::packed();
    if type_ == GL_BITMAP {
        // GLU's bitmap path works on 16-bit components and uploads UNSIGNED_SHORT.
        let c = components_in_format(format).unwrap_or(1);
        let mut img = fill(width as usize, height as usize, format, type_, data, unpack);
        let (mut iw, mut ih) = (width as usize, height as usize);
        let (mut w, mut h) = (nw as usize, nh as usize);
        for level in lv.user..=levels {
            if iw != w || ih != h {
                img = scale16(c, iw, ih, &img, w, h);
                iw = w;
                ih = h;
            }
            let bytes: Vec<u8> = img.iter().flat_map(|v| v.to_ne_bytes()).collect();
            if lv.sends(level) {
                sink.tex_image_2d(
                    level,
                    w as i32,
                    h as i32,
                    format,
                    GL_UNSIGNED_SHORT,
                    &bytes,
                    &packed,
                );
            }
            w = (w / 2).max(1);
            h = (h / 2).max(1);
        }
        return Ok(());
    }
    let user = user_view(data, width, format, type_, unpack);
    let (mut w, mut h);
    let mut cur: Vec<u8>;
    let mut level;
    if width == nw && height == nh {
        if lv.sends(lv.user) {
            sink.tex_image_2d(lv.user, width, height, format, type_, data, unpack);
        }
        if levels <= lv.user {
            return Ok(());
        }
        cur = halve(&user, width as usize, height as usize, format, type_);
        w = (width as usize / 2).max(1);
        h = (height as usize / 2).max(1);
        level = lv.user + 1;
    } else {
        cur = scale_typed(
            &user,
            width as usize,
            height as usize,
            nw as usize,
            nh as usize,
            format,
            type_,
        );
        w = nw as usize;
        h = nh as usize;
        level = lv.user;
    }
    if lv.sends(level) {
        sink.tex_image_2d(level, w as i32, h as i32, format, type_, &cur, &packed);
    }
    while level < levels {
        let v = compact_view(&cur, w, format, type_);
        let next = halve(&v, w, h, format, type_);
        w = (w / 2).max(1);
        h = (h / 2).max(1);
        level += 1;
        if lv.sends(level) {
            sink.tex_image_2d(level, w as i32, h as i32, format, type_, &next, &packed);
        }
        cur = next;
    }
    Ok(())
}

/// Where gluBuild1DMipmaps sends its levels (glTexImage1D), and its proxy probe.
pub trait Mipmap1dSink {
    /// glTexImage1D(target, level, internalFormat, width, 0, format, type_, data) with
    /// `store` as the unpack modes.
    #[allow(clippy::too_many_arguments)]
    fn tex_image_1d(
        &mut self,
        level: i32,
        width: i32,
        format: GLenum,
        type_: GLenum,
        data: &[u8],
        store: &PixelStore,
    );
    /// Would a level-1 image `width` wide be accepted (GL_PROXY_TEXTURE_1D)?
    fn level_one_fits(&mut self, width: i32) -> bool;
}

/// GLU's closestFit1D: the nearest power of two, halved until the proxy accepts it.
pub fn closest_fit_1d(width: i32, sink: &mut dyn Mipmap1dSink) -> i32 {
    let mut w = nearest_power(width.max(1) as u32).unwrap_or(1).min(1 << 30) as i32;
    loop {
        let w1 = if w > 1 { w >> 1 } else { w };
        if sink.level_one_fits(w1) {
            return w;
        }
        if w == 1 {
            return 1;
        }
        w = w1;
    }
}

/// gluBuild1DMipmaps without a context: the image is resized to the closest power of
/// two that fits and every level down to width 1 is sent.
pub fn build_1d_mipmaps(
    width: i32,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    unpack: &PixelStore,
    sink: &mut dyn Mipmap1dSink,
) -> Result<(), GLenum> {
    check_mipmap_args(format, type_)?;
    if width < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    let nw = closest_fit_1d(width, sink);
    let levels = log_or_minus_one(nw);
    let lv = LevelRange {
        user: 0,
        base: 0,
        max: levels,
    };
    build_1d_core(width, nw, format, type_, data, unpack, lv, sink);
    Ok(())
}

/// gluBuild1DMipmapLevels without a context (see [`build_2d_mipmap_levels`]).
#[allow(clippy::too_many_arguments)]
pub fn build_1d_mipmap_levels(
    width: i32,
    format: GLenum,
    type_: GLenum,
    lv: LevelRange,
    data: &[u8],
    unpack: &PixelStore,
    sink: &mut dyn Mipmap1dSink,
) -> Result<(), GLenum> {
    check_mipmap_args(format, type_)?;
    if width < 1 {
        return Err(GLU_INVALID_VALUE);
    }
    if !legal_levels(lv.user, lv.base, lv.max, log_or_minus_one(width) + lv.user) {
        return Err(GLU_INVALID_VALUE);
    }
    build_1d_core(width, width, format, type_, data, unpack, lv, sink);
    Ok(())
}

/// GLU's 1-D level builder. Unlike the 2-D one it works on GLU's 16-bit components
/// throughout: every level is sent as GL_UNSIGNED_SHORT (alignment 2), resized with
/// gluScaleImage's box filter, each level from the previous one.
#[allow(clippy::too_many_arguments)]
fn build_1d_core(
    width: i32,
    nw: i32,
    format: GLenum,
    type_: GLenum,
    data: &[u8],
    unpack: &PixelStore,
    lv: LevelRange,
    sink: &mut dyn Mipmap1dSink,
) {
    let c = components_in_format(format).unwrap_or(1);
    let levels = log_or_minus_one(nw) + lv.user;
    let store = PixelStore {
        alignment: 2,
        ..PixelStore::packed()
    };
    let mut img = fill(width as usize, 1, format, type_, data, unpack);
    let mut iw = width as usize;
    let mut w = nw as usize;
    for level in lv.user..=levels {
        if iw != w {
            img = scale16(c, iw, 1, &img, w, 1);
            iw = w;
        }
        if lv.sends(level) {
            let bytes: Vec<u8> = img.iter().flat_map(|v| v.to_ne_bytes()).collect();
            sink.tex_image_1d(level, w as i32, format, GL_UNSIGNED_SHORT, &bytes, &store);
        }
        if w > 1 {
            w /= 2;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The byte path gives what the general one does, for every group size, odd and
    /// even sizes, row padding and skipped rows and pixels, small levels and large
    /// (parallel) ones.
    #[test]
    fn byte_halving_matches_the_general_path() {
        let formats = [GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB, GL_RGBA];
        let sizes = [(2, 2), (3, 2), (2, 5), (7, 9), (64, 33), (300, 257)];
        for (g, format) in formats.into_iter().enumerate() {
            for &(w, h) in &sizes {
                for (align, skip) in [(1, 0), (4, 0), (8, 3)] {
                    let store = PixelStore {
                        alignment: align,
                        skip_rows: skip,
                        skip_pixels: skip,
                        ..PixelStore::default()
                    };
                    let v0 = user_view(&[], w as i32, format, GL_UNSIGNED_BYTE, &store);
                    let len = v0.start + h * v0.rowsize + w * (g + 1);
                    let data: Vec<u8> = (0..len).map(|i| (i * 131 + i / 7) as u8).collect();
                    let v = user_view(&data, w as i32, format, GL_UNSIGNED_BYTE, &store);
                    let fast = halve_u8(&v, w, h, GL_UNSIGNED_BYTE).expect("byte path");
                    let slow = halve_any(&v, w, h, format, GL_UNSIGNED_BYTE);
                    assert_eq!(fast, slow, "{format:#x} {w}x{h} align {align} skip {skip}");
                }
            }
        }
    }
}
