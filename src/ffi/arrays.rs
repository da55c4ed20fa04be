//! Vertex arrays (spec 2.8): the pointer commands, client state, ArrayElement, the
//! Draw* commands and the client attribute stack. Pointers are passed on as addresses;
//! `CallerMemory` is the one place that reads the caller's arrays.

use crate::commands::arrays::{Array, ClientMemory};
use crate::context::with_current;
use crate::gl::*;

/// The caller's address space, read where GL's contract says the caller's arrays are.
pub(crate) struct CallerMemory;

impl ClientMemory for CallerMemory {
    fn read(&self, addr: usize, dst: &mut [u8]) {
        if addr == 0 || dst.is_empty() {
            return;
        }
        // SAFETY: GL's contract: an enabled array (or index or data pointer) covers every
        // element the command references; the core computes `addr` from the caller's
        // pointer, stride and the element's index, and reads one element's bytes.
        unsafe { std::ptr::copy_nonoverlapping(addr as *const u8, dst.as_mut_ptr(), dst.len()) }
    }
    fn write(&self, addr: usize, src: &[u8]) {
        if addr == 0 || src.is_empty() {
            return;
        }
        // SAFETY: GL's contract: the destination has room for the `src.len()` bytes the
        // command was asked for (glGetBufferSubData's size).
        unsafe { std::ptr::copy_nonoverlapping(src.as_ptr(), addr as *mut u8, src.len()) }
    }
}

/// `n` values from a C array, none for NULL or n ≤ 0.
///
/// # Safety
/// `p` is NULL or points to `n` readable values.
pub(crate) unsafe fn slice<T: Copy>(p: *const T, n: GLsizei) -> Vec<T> {
    if p.is_null() || n <= 0 {
        return Vec::new();
    }
    // SAFETY: non-NULL, and the caller promises n elements.
    unsafe { std::slice::from_raw_parts(p, n as usize) }.to_vec()
}

fn pointer(which: Array, size: GLint, type_: GLenum, stride: GLsizei, p: *const GLvoid) {
    let addr = p as usize;
    with_current((), |c| c.array_pointer(which, size, type_, stride, addr))
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertexPointer(size: GLint, type_: GLenum, stride: GLsizei, p: *const GLvoid) {
    pointer(Array::Vertex, size, type_, stride, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glNormalPointer(type_: GLenum, stride: GLsizei, p: *const GLvoid) {
    pointer(Array::Normal, 3, type_, stride, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glColorPointer(size: GLint, type_: GLenum, stride: GLsizei, p: *const GLvoid) {
    pointer(Array::Color, size, type_, stride, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glSecondaryColorPointer(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    p: *const GLvoid,
) {
    pointer(Array::SecondaryColor, size, type_, stride, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glIndexPointer(type_: GLenum, stride: GLsizei, p: *const GLvoid) {
    pointer(Array::Index, 1, type_, stride, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glFogCoordPointer(type_: GLenum, stride: GLsizei, p: *const GLvoid) {
    pointer(Array::FogCoord, 1, type_, stride, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoordPointer(size: GLint, type_: GLenum, stride: GLsizei, p: *const GLvoid) {
    pointer(Array::TexCoord, size, type_, stride, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, p: *const GLvoid) {
    pointer(Array::EdgeFlag, 1, GL_UNSIGNED_BYTE, stride, p)
}

// EXT_vertex_array's forms (the pre-1.1 arrays): the same arrays with a `count` of
// "static" elements that GL 1.1 dropped; like Mesa, softgl only checks it, since it
// reads the caller's arrays at each draw anyway.

fn pointer_ext(
    which: Array,
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    p: *const GLvoid,
) {
    if count < 0 {
        return with_current((), |c| c.error(GL_INVALID_VALUE));
    }
    pointer(which, size, type_, stride, p)
}

#[unsafe(no_mangle)]
pub extern "C" fn glVertexPointerEXT(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    p: *const GLvoid,
) {
    pointer_ext(Array::Vertex, size, type_, stride, count, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glNormalPointerEXT(
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    p: *const GLvoid,
) {
    pointer_ext(Array::Normal, 3, type_, stride, count, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glColorPointerEXT(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    p: *const GLvoid,
) {
    pointer_ext(Array::Color, size, type_, stride, count, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glIndexPointerEXT(
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    p: *const GLvoid,
) {
    pointer_ext(Array::Index, 1, type_, stride, count, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexCoordPointerEXT(
    size: GLint,
    type_: GLenum,
    stride: GLsizei,
    count: GLsizei,
    p: *const GLvoid,
) {
    pointer_ext(Array::TexCoord, size, type_, stride, count, p)
}
#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlagPointerEXT(stride: GLsizei, count: GLsizei, p: *const GLboolean) {
    pointer_ext(
        Array::EdgeFlag,
        1,
        GL_UNSIGNED_BYTE,
        stride,
        count,
        p.cast(),
    )
}

#[unsafe(no_mangle)]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, p: *const GLvoid) {
    let addr = p as usize;
    with_current((), |c| c.interleaved_arrays(format, stride, addr))
}

#[unsafe(no_mangle)]
pub extern "C" fn glEnableClientState(cap: GLenum) {
    with_current((), |c| c.client_state(cap, true))
}
#[unsafe(no_mangle)]
pub extern "C" fn glDisableClientState(cap: GLenum) {
    with_current((), |c| c.client_state(cap, false))
}

#[unsafe(no_mangle)]
pub extern "C" fn glClientActiveTexture(texture: GLenum) {
    with_current((), |c| c.client_active_texture(texture))
}
#[unsafe(no_mangle)]
pub extern "C" fn glClientActiveTextureARB(texture: GLenum) {
    glClientActiveTexture(texture)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut GLvoid) {
    if params.is_null() {
        return;
    }
    let Some(p) = with_current(None, |c| {
        if c.begin.is_some() {
            c.error(GL_INVALID_OPERATION);
            return None;
        }
        c.get_array_pointer(pname)
    }) else {
        return;
    };
    // SAFETY: non-NULL; GL promises room for one pointer.
    unsafe { params.write_unaligned(p as *mut GLvoid) }
}

#[unsafe(no_mangle)]
pub extern "C" fn glArrayElement(i: GLint) {
    with_current((), |c| c.array_element(i, &CallerMemory))
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    with_current((), |c| c.draw_arrays(mode, first, count, &CallerMemory))
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawElements(
    mode: GLenum,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) {
    let addr = indices as usize;
    with_current((), |c| {
        c.draw_elements(mode, count, type_, addr, &CallerMemory)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glDrawRangeElements(
    mode: GLenum,
    start: GLuint,
    end: GLuint,
    count: GLsizei,
    type_: GLenum,
    indices: *const GLvoid,
) {
    let addr = indices as usize;
    with_current((), |c| {
        c.draw_range_elements(mode, [start, end], count, type_, addr, &CallerMemory)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawArrays(
    mode: GLenum,
    first: *const GLint,
    count: *const GLsizei,
    primcount: GLsizei,
) {
    // SAFETY: GL promises primcount values behind each array.
    let (first, count) = unsafe { (slice(first, primcount), slice(count, primcount)) };
    with_current((), |c| {
        c.multi_draw_arrays(mode, &first, &count, primcount, &CallerMemory)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultiDrawElements(
    mode: GLenum,
    count: *const GLsizei,
    type_: GLenum,
    indices: *const *const GLvoid,
    primcount: GLsizei,
) {
    // SAFETY: GL promises primcount values behind each array.
    let (count, indices) = unsafe { (slice(count, primcount), slice(indices, primcount)) };
    let indices: Vec<usize> = indices.into_iter().map(|p| p as usize).collect();
    with_current((), |c| {
        c.multi_draw_elements(mode, &count, type_, &indices, primcount, &CallerMemory)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    with_current((), |c| c.push_client_attrib(mask))
}
#[unsafe(no_mangle)]
pub extern "C" fn glPopClientAttrib() {
    with_current((), |c| c.pop_client_attrib())
}
