//! Evaluator entry points (spec 5.1). glMap copies the control points out of the
//! caller's strided array before anything else (a display list keeps the copy);
//! glGetMap executes immediately.

use super::read;
use crate::context::{listed, with_current};
use crate::eval::{MAX_EVAL_ORDER, components};
use crate::gl::*;

/// The control points of a map, gathered from the caller's strided array: blocks
/// (i, j) at i·ustride + j·vstride, k values each, u major. Empty when the arguments
/// describe no readable array (the command then records the error).
///
/// # Safety
/// `points` is NULL or holds the blocks the arguments describe, as GL's contract says.
unsafe fn gather<T: Copy + Into<f64>>(
    target: GLenum,
    points: *const T,
    stride: [i32; 2],
    order: [i32; 2],
) -> Vec<f64> {
    let Some(k) = components(target) else {
        return Vec::new();
    };
    let order_ok = |o: i32| (1..=MAX_EVAL_ORDER as i32).contains(&o);
    let stride_ok = |s: i32, o: i32| s >= k as i32 || o == 1;
    if points.is_null()
        || !order_ok(order[0])
        || !order_ok(order[1])
        || !stride_ok(stride[0], order[0])
        || !stride_ok(stride[1], order[1])
    {
        return Vec::new();
    }
    let mut out = Vec::with_capacity(order[0] as usize * order[1] as usize * k);
    for i in 0..order[0] as usize {
        for j in 0..order[1] as usize {
            let base = i * stride[0].max(0) as usize + j * stride[1].max(0) as usize;
            for c in 0..k {
                // SAFETY: non-NULL; block (i, j) lies within the array GL's contract promises.
                out.push(unsafe { points.add(base + c).read_unaligned() }.into());
            }
        }
    }
    out
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap1f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    stride: GLint,
    order: GLint,
    points: *const GLfloat,
) {
    // SAFETY: the caller's array as glMap1f describes it.
    let p = unsafe { gather(target, points, [stride, 0], [order, 1]) };
    let u = [u1 as f64, u2 as f64];
    listed(move |c| c.map1(target, u, stride, order, &p))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMap1d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    stride: GLint,
    order: GLint,
    points: *const GLdouble,
) {
    // SAFETY: the caller's array as glMap1d describes it.
    let p = unsafe { gather(target, points, [stride, 0], [order, 1]) };
    listed(move |c| c.map1(target, [u1, u2], stride, order, &p))
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2f(
    target: GLenum,
    u1: GLfloat,
    u2: GLfloat,
    ustride: GLint,
    uorder: GLint,
    v1: GLfloat,
    v2: GLfloat,
    vstride: GLint,
    vorder: GLint,
    points: *const GLfloat,
) {
    // SAFETY: the caller's array as glMap2f describes it.
    let p = unsafe { gather(target, points, [ustride, vstride], [uorder, vorder]) };
    let d = [u1, u2, v1, v2].map(|x| x as f64);
    listed(move |c| c.map2(target, d, [ustride, vstride], [uorder, vorder], &p))
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn glMap2d(
    target: GLenum,
    u1: GLdouble,
    u2: GLdouble,
    ustride: GLint,
    uorder: GLint,
    v1: GLdouble,
    v2: GLdouble,
    vstride: GLint,
    vorder: GLint,
    points: *const GLdouble,
) {
    // SAFETY: the caller's array as glMap2d describes it.
    let p = unsafe { gather(target, points, [ustride, vstride], [uorder, vorder]) };
    let d = [u1, u2, v1, v2];
    listed(move |c| c.map2(target, d, [ustride, vstride], [uorder, vorder], &p))
}

// ---- evaluation ----

#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1f(u: GLfloat) {
    listed(move |c| c.eval_coord1(u as f64))
}
#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord1d(u: GLdouble) {
    listed(move |c| c.eval_coord1(u))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord1fv(u: *const GLfloat) {
    // SAFETY: GL promises one float.
    if let Some([u]) = unsafe { read::<f32, 1>(u) } {
        glEvalCoord1f(u)
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord1dv(u: *const GLdouble) {
    // SAFETY: GL promises one double.
    if let Some([u]) = unsafe { read::<f64, 1>(u) } {
        glEvalCoord1d(u)
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) {
    listed(move |c| c.eval_coord2(u as f64, v as f64))
}
#[unsafe(no_mangle)]
pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) {
    listed(move |c| c.eval_coord2(u, v))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord2fv(uv: *const GLfloat) {
    // SAFETY: GL promises two floats.
    if let Some([u, v]) = unsafe { read::<f32, 2>(uv) } {
        glEvalCoord2f(u, v)
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEvalCoord2dv(uv: *const GLdouble) {
    // SAFETY: GL promises two doubles.
    if let Some([u, v]) = unsafe { read::<f64, 2>(uv) } {
        glEvalCoord2d(u, v)
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid1f(n: GLint, u1: GLfloat, u2: GLfloat) {
    let d = [u1 as f64, u2 as f64, 0.0, 1.0];
    listed(move |c| c.map_grid(1, [n, 1], d))
}
#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid1d(n: GLint, u1: GLdouble, u2: GLdouble) {
    listed(move |c| c.map_grid(1, [n, 1], [u1, u2, 0.0, 1.0]))
}
#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2f(
    nu: GLint,
    u1: GLfloat,
    u2: GLfloat,
    nv: GLint,
    v1: GLfloat,
    v2: GLfloat,
) {
    let d = [u1, u2, v1, v2].map(|x| x as f64);
    listed(move |c| c.map_grid(2, [nu, nv], d))
}
#[unsafe(no_mangle)]
pub extern "C" fn glMapGrid2d(
    nu: GLint,
    u1: GLdouble,
    u2: GLdouble,
    nv: GLint,
    v1: GLdouble,
    v2: GLdouble,
) {
    listed(move |c| c.map_grid(2, [nu, nv], [u1, u2, v1, v2]))
}

#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    listed(move |c| c.eval_mesh1(mode, i1, i2))
}
#[unsafe(no_mangle)]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    listed(move |c| c.eval_mesh2(mode, i1, i2, j1, j2))
}
#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint1(i: GLint) {
    listed(move |c| c.eval_point1(i))
}
#[unsafe(no_mangle)]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    listed(move |c| c.eval_point2(i, j))
}

// ---- queries ----

/// Write a map query's values into the caller's array, converted by `conv`.
///
/// # Safety
/// `v` is NULL or has room for every value the query returns (GL's contract).
unsafe fn get_map<T>(target: GLenum, query: GLenum, v: *mut T, conv: impl Fn(f64) -> T) {
    with_current((), |c| {
        let Some(vals) = c.get_map(target, query) else {
            return;
        };
        if v.is_null() {
            return;
        }
        for (i, x) in vals.into_iter().enumerate() {
            // SAFETY: non-NULL, and the caller's array holds the query's values.
            unsafe { v.add(i).write_unaligned(conv(x)) };
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    // SAFETY: as get_map requires.
    unsafe { get_map(target, query, v, |x| x as f32) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    // SAFETY: as get_map requires.
    unsafe { get_map(target, query, v, |x| x) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    // Integer queries of floating-point state round to the nearest integer (6.1.2).
    // SAFETY: as get_map requires.
    unsafe {
        get_map(target, query, v, |x| {
            x.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32
        })
    }
}
