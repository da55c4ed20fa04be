//! Entry points of pixel rectangles and the framebuffer's extra buffers (spec 2.13,
//! 3.6, 3.7, 4.2, 4.3): raster and window positions, bitmaps, DrawPixels, CopyPixels,
//! ReadPixels, pixel storage, transfer, maps and zoom, the draw and read buffers and
//! the accumulation buffer.

use glam::Vec4;

use super::{client_image, datum_size, image_command, pack_into, read, unpack_source};
use crate::context::{listed, with_current};
use crate::gl::*;

/// x, y, z, w with the defaults of the shorter forms (z = 0, w = 1).
fn pad<const N: usize>(a: [f32; N]) -> Vec4 {
    let mut v = [0.0, 0.0, 0.0, 1.0];
    v[..N].copy_from_slice(&a);
    Vec4::from_array(v)
}

// ---- raster position (2.13) ----

macro_rules! raster_pos {
    ($name:ident, $namev:ident, $t:ty, $n:literal, $($a:ident),+) => {
        #[unsafe(no_mangle)]
        pub extern "C" fn $name($($a: $t),+) {
            let v = pad([$($a as f32),+]);
            listed(move |c| c.raster_pos(v))
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $namev(p: *const $t) {
            // SAFETY: GL promises as many values as the name says.
            let Some(a) = (unsafe { read::<$t, $n>(p) }) else {
                return;
            };
            let v = pad(a.map(|x| x as f32));
            listed(move |c| c.raster_pos(v))
        }
    };
}

raster_pos!(glRasterPos2s, glRasterPos2sv, GLshort, 2, x, y);
raster_pos!(glRasterPos2i, glRasterPos2iv, GLint, 2, x, y);
raster_pos!(glRasterPos2f, glRasterPos2fv, GLfloat, 2, x, y);
raster_pos!(glRasterPos2d, glRasterPos2dv, GLdouble, 2, x, y);
raster_pos!(glRasterPos3s, glRasterPos3sv, GLshort, 3, x, y, z);
raster_pos!(glRasterPos3i, glRasterPos3iv, GLint, 3, x, y, z);
raster_pos!(glRasterPos3f, glRasterPos3fv, GLfloat, 3, x, y, z);
raster_pos!(glRasterPos3d, glRasterPos3dv, GLdouble, 3, x, y, z);
raster_pos!(glRasterPos4s, glRasterPos4sv, GLshort, 4, x, y, z, w);
raster_pos!(glRasterPos4i, glRasterPos4iv, GLint, 4, x, y, z, w);
raster_pos!(glRasterPos4f, glRasterPos4fv, GLfloat, 4, x, y, z, w);
raster_pos!(glRasterPos4d, glRasterPos4dv, GLdouble, 4, x, y, z, w);

/// glWindowPos and its ARB_window_pos / MESA_window_pos aliases (gl.xml).
macro_rules! window_pos {
    ($name:ident, $namev:ident, $t:ty, $n:literal, $($a:ident),+) => {
        #[unsafe(no_mangle)]
        pub extern "C" fn $name($($a: $t),+) {
            let v = pad([$($a as f32),+]);
            listed(move |c| c.window_pos(v.x, v.y, v.z))
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $namev(p: *const $t) {
            // SAFETY: GL promises as many values as the name says.
            let Some(a) = (unsafe { read::<$t, $n>(p) }) else {
                return;
            };
            let v = pad(a.map(|x| x as f32));
            listed(move |c| c.window_pos(v.x, v.y, v.z))
        }
    };
    ([$($name:ident),+], [$($namev:ident),+], $t:ty, $n:literal, $args:tt) => {
        $(window_pos!(@args $name, $namev, $t, $n, $args);)+
    };
    (@args $name:ident, $namev:ident, $t:ty, $n:literal, ($($a:ident),+)) => {
        window_pos!($name, $namev, $t, $n, $($a),+);
    };
}

window_pos!(
    [glWindowPos2s, glWindowPos2sARB, glWindowPos2sMESA],
    [glWindowPos2sv, glWindowPos2svARB, glWindowPos2svMESA],
    GLshort,
    2,
    (x, y)
);
window_pos!(
    [glWindowPos2i, glWindowPos2iARB, glWindowPos2iMESA],
    [glWindowPos2iv, glWindowPos2ivARB, glWindowPos2ivMESA],
    GLint,
    2,
    (x, y)
);
window_pos!(
    [glWindowPos2f, glWindowPos2fARB, glWindowPos2fMESA],
    [glWindowPos2fv, glWindowPos2fvARB, glWindowPos2fvMESA],
    GLfloat,
    2,
    (x, y)
);
window_pos!(
    [glWindowPos2d, glWindowPos2dARB, glWindowPos2dMESA],
    [glWindowPos2dv, glWindowPos2dvARB, glWindowPos2dvMESA],
    GLdouble,
    2,
    (x, y)
);
window_pos!(
    [glWindowPos3s, glWindowPos3sARB, glWindowPos3sMESA],
    [glWindowPos3sv, glWindowPos3svARB, glWindowPos3svMESA],
    GLshort,
    3,
    (x, y, z)
);
window_pos!(
    [glWindowPos3i, glWindowPos3iARB, glWindowPos3iMESA],
    [glWindowPos3iv, glWindowPos3ivARB, glWindowPos3ivMESA],
    GLint,
    3,
    (x, y, z)
);
window_pos!(
    [glWindowPos3f, glWindowPos3fARB, glWindowPos3fMESA],
    [glWindowPos3fv, glWindowPos3fvARB, glWindowPos3fvMESA],
    GLfloat,
    3,
    (x, y, z)
);
window_pos!(
    [glWindowPos3d, glWindowPos3dARB, glWindowPos3dMESA],
    [glWindowPos3dv, glWindowPos3dvARB, glWindowPos3dvMESA],
    GLdouble,
    3,
    (x, y, z)
);

// ---- bitmaps and pixel rectangles ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    with_current((), |c| {
        // SAFETY: a non-NULL bitmap spans the image the unpack modes describe.
        let data = unsafe {
            client_image(
                c,
                bitmap.cast(),
                2,
                [width, height, 1],
                GL_COLOR_INDEX,
                GL_BITMAP,
            )
        };
        image_command(c, false, data, move |c, d| {
            c.bitmap(width, height, xorig, yorig, xmove, ymove, d)
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDrawPixels(
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    with_current((), |c| {
        // SAFETY: a non-NULL image spans what the unpack modes describe.
        let data = unsafe { client_image(c, pixels, 2, [width, height, 1], format, type_) };
        image_command(c, false, data, move |c, d| {
            c.draw_pixels(width, height, format, type_, d)
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, type_: GLenum) {
    listed(move |c| c.copy_pixels(x, y, width, height, type_))
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    listed(move |c| c.pixel_zoom(xfactor, yfactor))
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    with_current((), |c| c.pixel_store(pname, param as f32))
}
#[unsafe(no_mangle)]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    with_current((), |c| c.pixel_store(pname, param))
}

#[unsafe(no_mangle)]
pub extern "C" fn glPixelTransferi(pname: GLenum, param: GLint) {
    listed(move |c| c.pixel_transfer(pname, param as f32))
}
#[unsafe(no_mangle)]
pub extern "C" fn glPixelTransferf(pname: GLenum, param: GLfloat) {
    listed(move |c| c.pixel_transfer(pname, param))
}

/// Maps indexed by and holding indices take integers as they are; the colour maps
/// take unsigned integers as fixed-point fractions (spec 3.6.3, table 2.9).
fn is_index_map(map: GLenum) -> bool {
    matches!(map, GL_PIXEL_MAP_I_TO_I | GL_PIXEL_MAP_S_TO_S)
}

/// glPixelMap{f,ui,us}v: the `mapsize` values of `N` bytes each at `values`, read from
/// client memory or the pixel unpack buffer and converted to floats by `conv`, then
/// loaded now or recorded. Values are read only when the size is legal.
///
/// # Safety
/// Without a pixel unpack buffer, `values` is NULL or points to `mapsize` values.
unsafe fn pixel_map<const N: usize>(
    map: GLenum,
    size: GLsizei,
    values: *const GLvoid,
    conv: impl Fn([u8; N]) -> f32,
) {
    with_current((), |c| {
        let legal = size >= 1 && size as usize <= crate::pixel::MAX_PIXEL_MAP_TABLE;
        let n = if legal { size as usize * N } else { 0 };
        // SAFETY: forwarded: the caller's array holds `size` values.
        let v: Vec<f32> = match unsafe { unpack_source(c, values, n, N) } {
            Err(e) => return c.error(e),
            // A NULL array with a legal size has nothing to load.
            Ok(None) if legal && crate::pixel::PixelMapName::from_enum(map).is_some() => return,
            Ok(None) => Vec::new(),
            Ok(Some(bytes)) => bytes
                .chunks_exact(N)
                .map(|b| conv(std::array::from_fn(|i| b[i])))
                .collect(),
        };
        c.record(move |c| c.pixel_map(map, size, &v))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPixelMapfv(map: GLenum, mapsize: GLsizei, values: *const GLfloat) {
    // SAFETY: GL promises mapsize values.
    unsafe { pixel_map(map, mapsize, values.cast(), f32::from_ne_bytes) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPixelMapuiv(map: GLenum, mapsize: GLsizei, values: *const GLuint) {
    let index = is_index_map(map);
    let conv = move |b| {
        let x = u32::from_ne_bytes(b);
        if index {
            x as f32
        } else {
            (x as f64 / 4294967295.0) as f32
        }
    };
    // SAFETY: GL promises mapsize values.
    unsafe { pixel_map(map, mapsize, values.cast(), conv) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPixelMapusv(map: GLenum, mapsize: GLsizei, values: *const GLushort) {
    let index = is_index_map(map);
    let conv = move |b| {
        let x = u16::from_ne_bytes(b);
        if index { x as f32 } else { x as f32 / 65535.0 }
    };
    // SAFETY: GL promises mapsize values.
    unsafe { pixel_map(map, mapsize, values.cast(), conv) }
}

/// glGetPixelMap*: write the map through `conv` into the caller's array, or into the
/// pixel pack buffer.
///
/// # Safety
/// Without a pixel pack buffer, `out` is NULL or has room for the map's values.
unsafe fn get_pixel_map<const N: usize>(
    map: GLenum,
    out: *mut GLvoid,
    conv: impl Fn(f32) -> [u8; N],
) {
    with_current((), |c| {
        let Some(values) = c.get_pixel_map(map) else {
            return;
        };
        let bytes: Vec<u8> = values.into_iter().flat_map(conv).collect();
        // SAFETY: forwarded: room for GL_PIXEL_MAP_*_SIZE values.
        unsafe { pack_into(c, out, bytes.len(), N, |_, dst| dst.copy_from_slice(&bytes)) }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPixelMapfv(map: GLenum, values: *mut GLfloat) {
    // SAFETY: forwarded GL contract.
    unsafe { get_pixel_map(map, values.cast(), f32::to_ne_bytes) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPixelMapuiv(map: GLenum, values: *mut GLuint) {
    let index = is_index_map(map);
    let conv = move |v: f32| {
        if index {
            v.round() as u32
        } else {
            (v.clamp(0.0, 1.0) as f64 * 4294967295.0).round() as u32
        }
        .to_ne_bytes()
    };
    // SAFETY: forwarded GL contract.
    unsafe { get_pixel_map(map, values.cast(), conv) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPixelMapusv(map: GLenum, values: *mut GLushort) {
    let index = is_index_map(map);
    let conv = move |v: f32| {
        if index {
            v.round() as u16
        } else {
            (v.clamp(0.0, 1.0) * 65535.0).round() as u16
        }
        .to_ne_bytes()
    };
    // SAFETY: forwarded GL contract.
    unsafe { get_pixel_map(map, values.cast(), conv) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glReadPixels(
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *mut GLvoid,
) {
    with_current((), |c| {
        c.with_read_framebuffer((), |c| {
            let Some(n) = c.read_pixels_size(width, height, format, type_) else {
                return;
            };
            // SAFETY: GL's contract: without a pixel pack buffer, `pixels` has room for
            // the image the pack modes describe, which spans exactly `n` bytes.
            unsafe {
                pack_into(c, pixels, n, datum_size(type_), |c, dst| {
                    c.read_pixels(x, y, width, height, format, type_, dst)
                })
            }
        })
    })
}

// ---- colour buffers and the accumulation buffer ----

#[unsafe(no_mangle)]
pub extern "C" fn glDrawBuffer(buf: GLenum) {
    listed(move |c| c.draw_buffer(buf))
}
#[unsafe(no_mangle)]
pub extern "C" fn glReadBuffer(buf: GLenum) {
    listed(move |c| c.read_buffer(buf))
}

#[unsafe(no_mangle)]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    listed(move |c| c.accum(op, value))
}
#[unsafe(no_mangle)]
pub extern "C" fn glClearAccum(r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat) {
    listed(move |c| c.clear_accum([r, g, b, a]))
}
