//! Buffer objects (spec 2.9) and occlusion queries (4.1.6, 6.1.12), under their core
//! names and the ARB ones, which call the same code.

use super::arrays::{CallerMemory, slice};
use crate::context::with_current;
use crate::gl::*;

/// Write `vals` to a C array of at least `vals.len()` elements.
///
/// # Safety
/// `out` is NULL or has room for `vals.len()` values.
unsafe fn write_all<T: Copy>(out: *mut T, vals: &[T]) {
    if out.is_null() {
        return;
    }
    for (i, &v) in vals.iter().enumerate() {
        // SAFETY: the caller's array has room (GL contract); unaligned is allowed.
        unsafe { out.add(i).write_unaligned(v) };
    }
}

/// Write one value through a C pointer.
///
/// # Safety
/// `out` is NULL or points to room for one `T`.
unsafe fn write_one<T>(out: *mut T, v: T) {
    if !out.is_null() {
        // SAFETY: non-NULL, room for one value (GL contract).
        unsafe { out.write_unaligned(v) };
    }
}

// ---- buffer objects ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenBuffers(n: GLsizei, buffers: *mut GLuint) {
    if let Some(names) = with_current(None, |c| c.gen_buffers(n)) {
        // SAFETY: GL promises room for n names.
        unsafe { write_all(buffers, &names) }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteBuffers(n: GLsizei, buffers: *const GLuint) {
    // SAFETY: GL promises n names.
    let names = unsafe { slice(buffers, n) };
    with_current((), |c| c.delete_buffers(n, &names))
}
#[unsafe(no_mangle)]
pub extern "C" fn glBindBuffer(target: GLenum, buffer: GLuint) {
    with_current((), |c| c.bind_buffer(target, buffer))
}
#[unsafe(no_mangle)]
pub extern "C" fn glIsBuffer(buffer: GLuint) -> GLboolean {
    with_current(0, |c| c.is_buffer(buffer) as GLboolean)
}
#[unsafe(no_mangle)]
pub extern "C" fn glBufferData(
    target: GLenum,
    size: GLsizeiptr,
    data: *const GLvoid,
    usage: GLenum,
) {
    let addr = data as usize;
    with_current((), |c| {
        c.buffer_data(target, size, addr, usage, &CallerMemory)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glBufferSubData(
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
    data: *const GLvoid,
) {
    let addr = data as usize;
    with_current((), |c| {
        c.buffer_sub_data(target, offset, size, addr, &CallerMemory)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glGetBufferSubData(
    target: GLenum,
    offset: GLintptr,
    size: GLsizeiptr,
    data: *mut GLvoid,
) {
    let addr = data as usize;
    with_current((), |c| {
        c.get_buffer_sub_data(target, offset, size, addr, &CallerMemory)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glMapBuffer(target: GLenum, access: GLenum) -> *mut GLvoid {
    with_current(0, |c| c.map_buffer(target, access)) as *mut GLvoid
}
#[unsafe(no_mangle)]
pub extern "C" fn glMapBufferRange(
    target: GLenum,
    offset: GLintptr,
    length: GLsizeiptr,
    access: GLbitfield,
) -> *mut GLvoid {
    with_current(0, |c| c.map_buffer_range(target, offset, length, access)) as *mut GLvoid
}
#[unsafe(no_mangle)]
pub extern "C" fn glFlushMappedBufferRange(target: GLenum, offset: GLintptr, length: GLsizeiptr) {
    with_current((), |c| c.flush_mapped_buffer_range(target, offset, length))
}
#[unsafe(no_mangle)]
pub extern "C" fn glUnmapBuffer(target: GLenum) -> GLboolean {
    with_current(0, |c| c.unmap_buffer(target) as GLboolean)
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current(None, |c| c.get_buffer_parameter(target, pname)) {
        // SAFETY: GL promises room for one value.
        unsafe { write_one(params, v.clamp(i32::MIN as i64, i32::MAX as i64) as GLint) }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetBufferPointerv(
    target: GLenum,
    pname: GLenum,
    params: *mut *mut GLvoid,
) {
    if let Some(p) = with_current(None, |c| c.get_buffer_pointer(target, pname)) {
        // SAFETY: GL promises room for one pointer.
        unsafe { write_one(params, p as *mut GLvoid) }
    }
}

// ---- occlusion queries ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    if let Some(names) = with_current(None, |c| c.gen_queries(n)) {
        // SAFETY: GL promises room for n names.
        unsafe { write_all(ids, &names) }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    // SAFETY: GL promises n names.
    let names = unsafe { slice(ids, n) };
    with_current((), |c| c.delete_queries(n, &names))
}
#[unsafe(no_mangle)]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    with_current(0, |c| c.is_query(id) as GLboolean)
}
/// BeginQuery and EndQuery are compiled into display lists (spec 5.4 does not list
/// them among the commands executed immediately).
#[unsafe(no_mangle)]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    crate::context::listed(move |c| c.begin_query(target, id))
}
#[unsafe(no_mangle)]
pub extern "C" fn glEndQuery(target: GLenum) {
    crate::context::listed(move |c| c.end_query(target))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current(None, |c| c.get_query(target, pname)) {
        // SAFETY: GL promises room for one value.
        unsafe { write_one(params, v as GLint) }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    if let Some(v) = with_current(None, |c| c.get_query_object(id, pname)) {
        // SAFETY: GL promises room for one value. A count past INT_MAX saturates.
        unsafe { write_one(params, v.min(i32::MAX as u64) as GLint) }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    if let Some(v) = with_current(None, |c| c.get_query_object(id, pname)) {
        // SAFETY: GL promises room for one value. A count past UINT_MAX saturates.
        unsafe { write_one(params, v.min(u32::MAX as u64) as GLuint) }
    }
}

// The ARB names (ARB_vertex_buffer_object, ARB_occlusion_query) are generated with the
// other extension names in `aliases.rs`.
