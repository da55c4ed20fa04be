//! glGet* and glGetString.

use crate::commands::get::{
    ES1_EXTENSIONS, ES1_VERSION, EXTENSIONS, RENDERER, VENDOR, VERSION, Val,
};
use crate::context::with_current;
use crate::gl::*;

/// Write a query's values through `out` converted by `conv`.
///
/// # Safety
/// `out` is NULL or has room for as many values as `pname` has (the GL contract).
pub(crate) unsafe fn get<T>(pname: GLenum, out: *mut T, conv: impl Fn(Val) -> T) {
    if out.is_null() {
        return;
    }
    let Some(vals) = with_current(None, |c| c.get(pname)) else {
        return;
    };
    for (i, v) in vals.into_iter().enumerate() {
        // SAFETY: the caller's array holds every value of pname (GL contract); unaligned is allowed.
        unsafe { out.add(i).write_unaligned(conv(v)) };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, out: *mut GLboolean) {
    // SAFETY: forwarded GL contract.
    unsafe { get(pname, out, |v| v.as_bool() as GLboolean) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, out: *mut GLint) {
    // SAFETY: forwarded GL contract.
    unsafe { get(pname, out, Val::as_int) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, out: *mut GLfloat) {
    // SAFETY: forwarded GL contract.
    unsafe { get(pname, out, |v| v.as_f64() as f32) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, out: *mut GLdouble) {
    // SAFETY: forwarded GL contract.
    unsafe { get(pname, out, Val::as_f64) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    with_current(std::ptr::null(), |c| {
        if c.begin.is_some() {
            c.error(GL_INVALID_OPERATION);
            return std::ptr::null();
        }
        let s = match name {
            GL_VENDOR => VENDOR,
            GL_RENDERER => RENDERER,
            GL_VERSION if c.es1 => ES1_VERSION,
            GL_VERSION => VERSION,
            GL_EXTENSIONS if c.es1 => ES1_EXTENSIONS,
            GL_EXTENSIONS => EXTENSIONS,
            _ => {
                c.error(GL_INVALID_ENUM);
                return std::ptr::null();
            }
        };
        s.as_ptr()
    })
}
