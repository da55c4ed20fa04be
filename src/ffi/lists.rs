//! Display-list entry points (spec 5.4).

use crate::commands::lists::{decode_offsets, offset_size};
use crate::context::{listed, with_current};
use crate::gl::*;

#[unsafe(no_mangle)]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    with_current((), |c| c.new_list(list, mode))
}
#[unsafe(no_mangle)]
pub extern "C" fn glEndList() {
    with_current((), |c| c.end_list())
}
#[unsafe(no_mangle)]
pub extern "C" fn glCallList(list: GLuint) {
    listed(move |c| {
        if list == 0 {
            return c.error(GL_INVALID_VALUE);
        }
        c.call_list(list)
    })
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glCallLists(n: GLsizei, type_: GLenum, lists: *const GLvoid) {
    with_current((), |c| {
        if n < 0 {
            return c.record(|c| c.error(GL_INVALID_VALUE));
        }
        let Some(size) = offset_size(type_) else {
            return c.record(|c| c.error(GL_INVALID_ENUM));
        };
        if n == 0 || lists.is_null() {
            return;
        }
        // SAFETY: GL's contract: `lists` holds n elements of `type_`.
        let bytes = unsafe { std::slice::from_raw_parts(lists as *const u8, n as usize * size) };
        let Some(offsets) = decode_offsets(type_, n as usize, bytes) else {
            return;
        };
        c.record(move |c| c.call_lists(&offsets))
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glListBase(base: GLuint) {
    listed(move |c| c.list_base(base))
}
#[unsafe(no_mangle)]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    with_current(0, |c| c.gen_lists(range))
}
#[unsafe(no_mangle)]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    with_current((), |c| c.delete_lists(list, range))
}
#[unsafe(no_mangle)]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    with_current(0, |c| c.is_list(list) as GLboolean)
}
