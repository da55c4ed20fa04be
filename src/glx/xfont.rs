//! glXUseXFont (GLX 1.4 §3.5.5): one display list per glyph of an X font, each a
//! glBitmap of the glyph as the X server draws it. The glyph is drawn with XDrawString
//! into a 1-bit pixmap, read back with XGetImage, and turned into a bitmap whose origin
//! is the glyph's origin and whose advance is its width (the approach of Mesa's
//! xfont.c).

use std::ffi::{c_char, c_int, c_uint};

use super::xlib::*;
use crate::ffi::{get::glGetIntegerv, lists, pixels};
use crate::gl::*;

/// The metrics of glyph `c`, or None when the font has no such glyph.
fn glyph(fs: &XFontStruct, c: u32) -> Option<XCharStruct> {
    let (b1, b2) = (c >> 8, c & 0xff);
    let (min2, max2) = (fs.min_char_or_byte2, fs.max_char_or_byte2);
    let index = if fs.min_byte1 == 0 && fs.max_byte1 == 0 {
        // A one-byte font: the index is the whole code.
        if c < min2 || c > max2 {
            return None;
        }
        c - min2
    } else {
        if b1 < fs.min_byte1 || b1 > fs.max_byte1 || b2 < min2 || b2 > max2 {
            return None;
        }
        (b1 - fs.min_byte1) * (max2 - min2 + 1) + (b2 - min2)
    };
    if fs.per_char.is_null() {
        // Every glyph has the font's (fixed) bounds.
        return Some(fs.min_bounds);
    }
    // SAFETY: per_char holds one entry per code of the font's range, which `index` is in.
    let m = unsafe { *fs.per_char.add(index as usize) };
    // A glyph with no metrics at all does not exist (XLFD's convention).
    let empty = (m.lbearing, m.rbearing, m.width, m.ascent, m.descent) == (0, 0, 0, 0, 0);
    (!empty).then_some(m)
}

/// The unpack state glBitmap reads, saved so the program's is put back.
const UNPACK: [GLenum; 6] = [
    GL_UNPACK_SWAP_BYTES,
    GL_UNPACK_LSB_FIRST,
    GL_UNPACK_ROW_LENGTH,
    GL_UNPACK_SKIP_ROWS,
    GL_UNPACK_SKIP_PIXELS,
    GL_UNPACK_ALIGNMENT,
];

/// Build the lists `list_base ..` for glyphs `first ..` of `font`, `count` of them.
/// The caller has checked there is a current context and no list being compiled.
/// Returns false when the font is not one (XQueryFont found none).
///
/// # Safety
/// `dpy` is a live Display; `screen` one of its screens.
pub unsafe fn use_x_font(
    x: &Xlib,
    dpy: *mut Display,
    screen: c_int,
    font: XID,
    first: c_int,
    count: c_int,
    list_base: c_int,
) -> bool {
    // SAFETY: live Display; a bad font gives NULL.
    let fs = unsafe { (x.XQueryFont)(dpy, font) };
    if fs.is_null() {
        return false;
    }
    // SAFETY: XQueryFont returned a filled-in structure, freed below.
    let f = unsafe { &*fs };
    let two_byte = f.min_byte1 != 0 || f.max_byte1 != 0;
    let max_w = (f.max_bounds.rbearing as i32 - f.min_bounds.lbearing as i32).max(1);
    let max_h = (f.max_bounds.ascent as i32 + f.max_bounds.descent as i32).max(1);
    // One pixmap big enough for any glyph; each is drawn at its own origin inside it.
    // SAFETY: live Display and screen; a depth-1 pixmap is always possible.
    let (pixmap, gc) = unsafe {
        let root = (x.XRootWindow)(dpy, screen);
        let p = (x.XCreatePixmap)(dpy, root, max_w as c_uint, max_h as c_uint, 1);
        let gc = (x.XCreateGC)(dpy, p, 0, std::ptr::null_mut());
        (x.XSetFont)(dpy, gc, f.fid);
        (p, gc)
    };
    let mut saved = [0 as GLint; 6];
    for (v, &p) in saved.iter_mut().zip(&UNPACK) {
        // SAFETY: room for the one integer each of these queries writes.
        unsafe { glGetIntegerv(p, v) };
    }
    // The bitmaps below are rows of whole bytes, most significant bit first.
    for (&p, v) in UNPACK.iter().zip([0, 0, 0, 0, 0, 1]) {
        pixels::glPixelStorei(p, v);
    }
    let mut bits = Vec::new();
    for i in 0..count.max(0) {
        let c = first.wrapping_add(i) as u32;
        let list = list_base.wrapping_add(i) as GLuint;
        let g = glyph(f, c);
        lists::glNewList(list, GL_COMPILE);
        match g {
            Some(m) if m.rbearing > m.lbearing && m.ascent as i32 + m.descent as i32 > 0 => {
                let w = (m.rbearing - m.lbearing) as i32;
                let h = m.ascent as i32 + m.descent as i32;
                // SAFETY: live Display, pixmap and GC; the glyph fits the pixmap.
                unsafe { draw_glyph(x, dpy, pixmap, gc, &m, c, two_byte, w, h, &mut bits) };
                // The glyph's origin is -lbearing from its left edge and descent above
                // its bottom row; the raster position then advances by its width.
                // SAFETY: `bits` holds h rows of (w + 7) / 8 bytes.
                unsafe {
                    pixels::glBitmap(
                        w,
                        h,
                        -(m.lbearing as f32),
                        m.descent as f32,
                        m.width as f32,
                        0.0,
                        bits.as_ptr(),
                    )
                };
            }
            // A glyph without pixels (a space) or none at all still advances.
            // SAFETY: an empty bitmap reads no memory.
            other => unsafe {
                let dx = other.map_or(0.0, |m| m.width as f32);
                pixels::glBitmap(0, 0, 0.0, 0.0, dx, 0.0, std::ptr::null())
            },
        }
        lists::glEndList();
    }
    for (&p, v) in UNPACK.iter().zip(saved) {
        pixels::glPixelStorei(p, v);
    }
    // SAFETY: resources created above on this Display; fs came from XQueryFont.
    unsafe {
        (x.XFreeGC)(dpy, gc);
        (x.XFreePixmap)(dpy, pixmap);
        (x.XFreeFontInfo)(std::ptr::null_mut(), fs, 1);
    }
    true
}

/// Draw glyph `c` and read it back into `bits`: `h` rows of `(w + 7) / 8` bytes,
/// bottom row first (GL's order), most significant bit leftmost.
///
/// # Safety
/// Live Display, a depth-1 pixmap of at least w × h and a GC with the font set.
#[allow(clippy::too_many_arguments)]
unsafe fn draw_glyph(
    x: &Xlib,
    dpy: *mut Display,
    pixmap: Pixmap,
    gc: GC,
    m: &XCharStruct,
    c: u32,
    two_byte: bool,
    w: i32,
    h: i32,
    bits: &mut Vec<u8>,
) {
    let stride = (w as usize).div_ceil(8);
    bits.clear();
    bits.resize(stride * h as usize, 0);
    // The glyph's origin in the pixmap: its left edge and top row at (0, 0).
    let (ox, oy) = (-(m.lbearing as c_int), m.ascent as c_int);
    // SAFETY: per the contract; the string is one glyph of the right width.
    let img = unsafe {
        (x.XSetForeground)(dpy, gc, 0);
        (x.XFillRectangle)(dpy, pixmap, gc, 0, 0, w as c_uint, h as c_uint);
        (x.XSetForeground)(dpy, gc, 1);
        if two_byte {
            let ch = XChar2b {
                byte1: (c >> 8) as u8,
                byte2: c as u8,
            };
            (x.XDrawString16)(dpy, pixmap, gc, ox, oy, &ch, 1);
        } else {
            let ch = c as u8 as c_char;
            (x.XDrawString)(dpy, pixmap, gc, ox, oy, &ch, 1);
        }
        (x.XGetImage)(dpy, pixmap, 0, 0, w as c_uint, h as c_uint, 1, XYPixmap)
    };
    if img.is_null() {
        return;
    }
    for y in 0..h {
        // X's top row is the bitmap's last.
        let row = &mut bits[(h - 1 - y) as usize * stride..][..stride];
        for xx in 0..w {
            // SAFETY: a live image of w × h.
            if unsafe { (x.XGetPixel)(img, xx, y) } != 0 {
                row[xx as usize / 8] |= 0x80 >> (xx % 8);
            }
        }
    }
    // SAFETY: XGetImage's image, its data Xlib's own.
    unsafe { super::present::destroy(img) };
}
