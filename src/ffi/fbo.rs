//! Framebuffer and renderbuffer objects: the ARB_framebuffer_object (GL 3.0) names and
//! the EXT_framebuffer_object ones, which call the same code. Only glBlitFramebuffer is
//! compiled into display lists (GL 3.0 section 5.4); the rest execute immediately.
#![allow(clippy::too_many_arguments)]

use super::arrays::slice;
use crate::context::{listed, with_current};
use crate::gl::*;

/// Write `vals` to a C array of at least `vals.len()` elements.
///
/// # Safety
/// `out` is NULL or has room for `vals.len()` values.
unsafe fn write_all(out: *mut GLuint, vals: &[GLuint]) {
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
/// `out` is NULL or points to room for one value.
unsafe fn write_one(out: *mut GLint, v: GLint) {
    if !out.is_null() {
        // SAFETY: non-NULL, room for one value (GL contract).
        unsafe { out.write_unaligned(v) };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenFramebuffers(n: GLsizei, framebuffers: *mut GLuint) {
    if let Some(names) = with_current(None, |c| c.gen_framebuffers(n)) {
        // SAFETY: GL promises room for n names.
        unsafe { write_all(framebuffers, &names) }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteFramebuffers(n: GLsizei, framebuffers: *const GLuint) {
    // SAFETY: GL promises n names.
    let names = unsafe { slice(framebuffers, n) };
    with_current((), |c| c.delete_framebuffers(n, &names))
}
#[unsafe(no_mangle)]
pub extern "C" fn glBindFramebuffer(target: GLenum, framebuffer: GLuint) {
    with_current((), |c| c.bind_framebuffer(target, framebuffer))
}
#[unsafe(no_mangle)]
pub extern "C" fn glIsFramebuffer(framebuffer: GLuint) -> GLboolean {
    with_current(0, |c| c.is_framebuffer(framebuffer) as GLboolean)
}
#[unsafe(no_mangle)]
pub extern "C" fn glCheckFramebufferStatus(target: GLenum) -> GLenum {
    with_current(0, |c| c.check_framebuffer_status(target))
}
#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture1D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    with_current((), |c| {
        c.framebuffer_texture(1, target, attachment, textarget, texture, level, 0)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture2D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    with_current((), |c| {
        c.framebuffer_texture(2, target, attachment, textarget, texture, level, 0)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture3D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
    zoffset: GLint,
) {
    with_current((), |c| {
        c.framebuffer_texture(3, target, attachment, textarget, texture, level, zoffset)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTextureLayer(
    target: GLenum,
    attachment: GLenum,
    texture: GLuint,
    level: GLint,
    layer: GLint,
) {
    with_current((), |c| {
        c.framebuffer_texture(0, target, attachment, 0, texture, level, layer)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferRenderbuffer(
    target: GLenum,
    attachment: GLenum,
    renderbuffertarget: GLenum,
    renderbuffer: GLuint,
) {
    with_current((), |c| {
        c.framebuffer_renderbuffer(target, attachment, renderbuffertarget, renderbuffer)
    })
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFramebufferAttachmentParameteriv(
    target: GLenum,
    attachment: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    if let Some(v) = with_current(None, |c| {
        c.get_framebuffer_attachment_parameter(target, attachment, pname)
    }) {
        // SAFETY: GL promises room for one value.
        unsafe { write_one(params, v) }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenRenderbuffers(n: GLsizei, renderbuffers: *mut GLuint) {
    if let Some(names) = with_current(None, |c| c.gen_renderbuffers(n)) {
        // SAFETY: GL promises room for n names.
        unsafe { write_all(renderbuffers, &names) }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteRenderbuffers(n: GLsizei, renderbuffers: *const GLuint) {
    // SAFETY: GL promises n names.
    let names = unsafe { slice(renderbuffers, n) };
    with_current((), |c| c.delete_renderbuffers(n, &names))
}
#[unsafe(no_mangle)]
pub extern "C" fn glBindRenderbuffer(target: GLenum, renderbuffer: GLuint) {
    with_current((), |c| c.bind_renderbuffer(target, renderbuffer))
}
#[unsafe(no_mangle)]
pub extern "C" fn glIsRenderbuffer(renderbuffer: GLuint) -> GLboolean {
    with_current(0, |c| c.is_renderbuffer(renderbuffer) as GLboolean)
}
#[unsafe(no_mangle)]
pub extern "C" fn glRenderbufferStorage(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    with_current((), |c| {
        c.renderbuffer_storage(target, 0, internalformat, width, height)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glRenderbufferStorageMultisample(
    target: GLenum,
    samples: GLsizei,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    with_current((), |c| {
        c.renderbuffer_storage(target, samples, internalformat, width, height)
    })
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetRenderbufferParameteriv(
    target: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    if let Some(v) = with_current(None, |c| c.get_renderbuffer_parameter(target, pname)) {
        // SAFETY: GL promises room for one value.
        unsafe { write_one(params, v) }
    }
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlitFramebuffer(
    src_x0: GLint,
    src_y0: GLint,
    src_x1: GLint,
    src_y1: GLint,
    dst_x0: GLint,
    dst_y0: GLint,
    dst_x1: GLint,
    dst_y1: GLint,
    mask: GLbitfield,
    filter: GLenum,
) {
    let (src, dst) = (
        [src_x0, src_y0, src_x1, src_y1],
        [dst_x0, dst_y0, dst_x1, dst_y1],
    );
    listed(move |c| c.blit_framebuffer(src, dst, mask, filter))
}
#[unsafe(no_mangle)]
pub extern "C" fn glGenerateMipmap(target: GLenum) {
    with_current((), |c| c.generate_mipmap(target))
}

// ---- the EXT names (EXT_framebuffer_object, EXT_framebuffer_blit,
// EXT_framebuffer_multisample, EXT_texture_array) ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenFramebuffersEXT(n: GLsizei, framebuffers: *mut GLuint) {
    // SAFETY: the same contract as the core command.
    unsafe { glGenFramebuffers(n, framebuffers) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteFramebuffersEXT(n: GLsizei, framebuffers: *const GLuint) {
    // SAFETY: the same contract as the core command.
    unsafe { glDeleteFramebuffers(n, framebuffers) }
}
#[unsafe(no_mangle)]
pub extern "C" fn glBindFramebufferEXT(target: GLenum, framebuffer: GLuint) {
    glBindFramebuffer(target, framebuffer)
}
#[unsafe(no_mangle)]
pub extern "C" fn glIsFramebufferEXT(framebuffer: GLuint) -> GLboolean {
    glIsFramebuffer(framebuffer)
}
#[unsafe(no_mangle)]
pub extern "C" fn glCheckFramebufferStatusEXT(target: GLenum) -> GLenum {
    glCheckFramebufferStatus(target)
}
#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture1DEXT(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    glFramebufferTexture1D(target, attachment, textarget, texture, level)
}
#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture2DEXT(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    glFramebufferTexture2D(target, attachment, textarget, texture, level)
}
#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTexture3DEXT(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
    zoffset: GLint,
) {
    glFramebufferTexture3D(target, attachment, textarget, texture, level, zoffset)
}
#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferTextureLayerEXT(
    target: GLenum,
    attachment: GLenum,
    texture: GLuint,
    level: GLint,
    layer: GLint,
) {
    glFramebufferTextureLayer(target, attachment, texture, level, layer)
}
#[unsafe(no_mangle)]
pub extern "C" fn glFramebufferRenderbufferEXT(
    target: GLenum,
    attachment: GLenum,
    renderbuffertarget: GLenum,
    renderbuffer: GLuint,
) {
    glFramebufferRenderbuffer(target, attachment, renderbuffertarget, renderbuffer)
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFramebufferAttachmentParameterivEXT(
    target: GLenum,
    attachment: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    // SAFETY: the same contract as the core command.
    unsafe { glGetFramebufferAttachmentParameteriv(target, attachment, pname, params) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenRenderbuffersEXT(n: GLsizei, renderbuffers: *mut GLuint) {
    // SAFETY: the same contract as the core command.
    unsafe { glGenRenderbuffers(n, renderbuffers) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteRenderbuffersEXT(n: GLsizei, renderbuffers: *const GLuint) {
    // SAFETY: the same contract as the core command.
    unsafe { glDeleteRenderbuffers(n, renderbuffers) }
}
#[unsafe(no_mangle)]
pub extern "C" fn glBindRenderbufferEXT(target: GLenum, renderbuffer: GLuint) {
    glBindRenderbuffer(target, renderbuffer)
}
#[unsafe(no_mangle)]
pub extern "C" fn glIsRenderbufferEXT(renderbuffer: GLuint) -> GLboolean {
    glIsRenderbuffer(renderbuffer)
}
#[unsafe(no_mangle)]
pub extern "C" fn glRenderbufferStorageEXT(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    glRenderbufferStorage(target, internalformat, width, height)
}
#[unsafe(no_mangle)]
pub extern "C" fn glRenderbufferStorageMultisampleEXT(
    target: GLenum,
    samples: GLsizei,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    glRenderbufferStorageMultisample(target, samples, internalformat, width, height)
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetRenderbufferParameterivEXT(
    target: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    // SAFETY: the same contract as the core command.
    unsafe { glGetRenderbufferParameteriv(target, pname, params) }
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlitFramebufferEXT(
    src_x0: GLint,
    src_y0: GLint,
    src_x1: GLint,
    src_y1: GLint,
    dst_x0: GLint,
    dst_y0: GLint,
    dst_x1: GLint,
    dst_y1: GLint,
    mask: GLbitfield,
    filter: GLenum,
) {
    glBlitFramebuffer(
        src_x0, src_y0, src_x1, src_y1, dst_x0, dst_y0, dst_x1, dst_y1, mask, filter,
    )
}
#[unsafe(no_mangle)]
pub extern "C" fn glGenerateMipmapEXT(target: GLenum) {
    glGenerateMipmap(target)
}
