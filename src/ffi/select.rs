//! Selection and feedback entry points (spec 5.2, 5.3). glRenderMode, glSelectBuffer
//! and glFeedbackBuffer execute immediately (5.4); the name stack and glPassThrough are
//! compiled into display lists.

use crate::commands::select::Written;
use crate::context::{listed, with_current};
use crate::gl::*;
use crate::vertex::feedback::ClientArray;

/// Copy the values a mode produced into the caller's array, never past its size.
///
/// # Safety
/// `buf.addr` is the array the caller gave glSelectBuffer/glFeedbackBuffer, with room for
/// `buf.len` values of `T`, as GL's contract requires while the mode is in use.
unsafe fn write_out<T: Copy>(buf: ClientArray, values: &[T]) {
    if buf.addr == 0 {
        return;
    }
    let n = values.len().min(buf.len);
    // SAFETY: non-NULL and, by the caller's contract, `buf.len` >= n writable values
    // (unaligned writes: C may pass any address).
    let dst = buf.addr as *mut T;
    for (i, &v) in values[..n].iter().enumerate() {
        unsafe { dst.add(i).write_unaligned(v) };
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    with_current(0, |c| {
        let (n, written) = c.render_mode(mode);
        // SAFETY: the arrays are the ones the application registered for this mode.
        match written {
            Some(Written::Select(buf, v)) => unsafe { write_out(buf, &v) },
            Some(Written::Feedback(buf, v)) => unsafe { write_out(buf, &v) },
            None => {}
        }
        n
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    with_current((), |c| c.select_buffer(size, buffer as usize))
}

#[unsafe(no_mangle)]
pub extern "C" fn glFeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
    with_current((), |c| c.feedback_buffer(size, type_, buffer as usize))
}

#[unsafe(no_mangle)]
pub extern "C" fn glPassThrough(token: GLfloat) {
    listed(move |c| c.pass_through(token))
}

#[unsafe(no_mangle)]
pub extern "C" fn glInitNames() {
    listed(move |c| c.init_names())
}

#[unsafe(no_mangle)]
pub extern "C" fn glPushName(name: GLuint) {
    listed(move |c| c.push_name(name))
}

#[unsafe(no_mangle)]
pub extern "C" fn glPopName() {
    listed(move |c| c.pop_name())
}

#[unsafe(no_mangle)]
pub extern "C" fn glLoadName(name: GLuint) {
    listed(move |c| c.load_name(name))
}
