//! Entry points of point, line and polygon rasterization (spec 3.3–3.5).

use crate::context::{listed, with_current};
use crate::gl::*;

#[unsafe(no_mangle)]
pub extern "C" fn glPointSize(size: GLfloat) {
    listed(move |c| c.point_size(size))
}

fn point_parameter(pname: GLenum, v: Vec<f32>) {
    listed(move |c| c.point_parameter(pname, &v))
}

/// How many values glPointParameter*v reads for `pname` (0 for an unknown one, which
/// the command then rejects).
pub(crate) fn point_parameter_count(pname: GLenum) -> usize {
    match pname {
        GL_POINT_DISTANCE_ATTENUATION => 3,
        GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE => 1,
        _ => 0,
    }
}

/// # Safety
/// `p` is NULL or points to as many values as `pname` takes.
unsafe fn point_parameter_v<T: Copy + Into<f64>>(pname: GLenum, p: *const T) {
    let n = point_parameter_count(pname);
    if p.is_null() && n > 0 {
        return;
    }
    // SAFETY: non-NULL and the GL signature promises n values for this pname.
    let v: Vec<f32> = (0..n)
        .map(|i| unsafe { p.add(i).read_unaligned() }.into() as f32)
        .collect();
    point_parameter(pname, v)
}

#[unsafe(no_mangle)]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    point_parameter(pname, vec![param])
}
#[unsafe(no_mangle)]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    point_parameter(pname, vec![param as f32])
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    // SAFETY: GL promises the values pname takes.
    unsafe { point_parameter_v(pname, params) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    // SAFETY: GL promises the values pname takes.
    unsafe { point_parameter_v(pname, params) }
}
#[unsafe(no_mangle)]
pub extern "C" fn glLineWidth(width: GLfloat) {
    listed(move |c| c.line_width(width))
}
#[unsafe(no_mangle)]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    listed(move |c| c.line_stipple(factor, pattern))
}
#[unsafe(no_mangle)]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    listed(move |c| c.polygon_mode(face, mode))
}
#[unsafe(no_mangle)]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    listed(move |c| c.polygon_offset(factor, units))
}

/// glPolygonStipple reads the client's bitmap now, with the unpack modes of now; a
/// display list keeps both (spec 5.4).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    with_current((), |c| {
        let store = c.state.unpack;
        let n = match crate::pixel::image_bytes(32, 32, 1, GL_COLOR_INDEX, GL_BITMAP, &store) {
            Ok(n) => n,
            Err(e) => return c.error(e),
        };
        // SAFETY: GL's contract: without a pixel unpack buffer, `mask` holds the 32×32
        // bitmap the unpack modes describe, which spans n bytes.
        let data = match unsafe { super::unpack_source(c, mask.cast(), n, 1) } {
            Ok(Some(d)) => d.to_vec(),
            Ok(None) => return,
            Err(e) => return c.error(e),
        };
        c.record(move |c| c.polygon_stipple(&data, &store));
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    with_current((), |c| {
        if c.begin.is_some() {
            return c.error(GL_INVALID_OPERATION);
        }
        let n = match c.polygon_stipple_bytes() {
            Ok(n) => n,
            Err(e) => return c.error(e),
        };
        // SAFETY: GL's contract: without a pixel pack buffer, `mask` has room for the
        // bitmap the pack modes describe, which spans n bytes.
        unsafe { super::pack_into(c, mask.cast(), n, 1, |c, dst| c.get_polygon_stipple(dst)) }
    })
}
