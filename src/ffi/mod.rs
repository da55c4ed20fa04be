//! The C entry points of GL. Each decodes its C arguments, finds the current context
//! and calls one method of it; no GL logic lives here. `with_current` catches panics
//! so none unwinds into C. Pointer arguments are read only after a NULL check, and
//! only as many elements as the GL signature promises.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

// Generated: rustfmt would fight the generator over its layout.
#[rustfmt::skip]
pub mod aliases;
pub mod arrays;
pub mod buffers;
#[rustfmt::skip]
pub mod es1;
pub mod eval;
pub mod fbo;
pub mod fixed;
pub mod get;
pub mod immediate;
pub mod lighting;
pub mod lists;
pub mod pixels;
pub mod primitive;
pub mod select;
pub use pixels::*;
#[rustfmt::skip]
pub mod stubs;
pub mod texture;

use std::ops::Deref;

use glam::Mat4;

use crate::commands::buffers::BufferImage;

use crate::context::{Context, listed, with_current};
use crate::gl::*;

/// A registry command softgl does not implement (the generated `stubs`): the program
/// asked for something the context does not offer, so INVALID_OPERATION, as for any
/// command the current state does not allow; without a current context, nothing.
pub(crate) fn unimplemented_command() {
    with_current((), |c| c.error(GL_INVALID_OPERATION))
}

/// Read `N` values from a C array; None for NULL.
///
/// # Safety
/// `p` is NULL or points to `N` readable values of `T`, as the GL signature promises.
pub(crate) unsafe fn read<T: Copy, const N: usize>(p: *const T) -> Option<[T; N]> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and the caller promises N elements (read unaligned: C may pass any address).
    Some(std::array::from_fn(|i| unsafe {
        p.add(i).read_unaligned()
    }))
}

/// The bytes a pixel command reads: in the caller's memory or in the pixel unpack buffer.
pub(crate) enum Pixels<'a> {
    Client(&'a [u8]),
    Buffer(BufferImage),
}

impl Deref for Pixels<'_> {
    type Target = [u8];
    fn deref(&self) -> &[u8] {
        match self {
            Pixels::Client(b) => b,
            Pixels::Buffer(b) => b,
        }
    }
}

/// Bytes of one element of `type_`, to which a pixel buffer offset must be aligned
/// (ARB_pixel_buffer_object issue 14); 1 for bitmaps, which are byte-addressed.
pub(crate) fn datum_size(type_: GLenum) -> usize {
    crate::pixel::bytes_per_element(type_).unwrap_or(1)
}

/// The `n` bytes a pixel command reads at `pixels`. With a pixel unpack buffer bound,
/// `pixels` is an offset into it, checked there (INVALID_OPERATION for a range it
/// cannot give); otherwise it addresses client memory and NULL gives None.
///
/// # Safety
/// Without an unpack buffer, `pixels` is NULL or points to `n` readable bytes.
pub(crate) unsafe fn unpack_source<'a>(
    c: &Context,
    pixels: *const GLvoid,
    n: usize,
    datum: usize,
) -> Result<Option<Pixels<'a>>, GLenum> {
    if let Some(image) = c.unpack_buffer(pixels as usize, n, datum) {
        return image.map(|b| Some(Pixels::Buffer(b)));
    }
    if pixels.is_null() {
        return Ok(None);
    }
    // SAFETY: the caller's memory spans n bytes (GL contract of the pixel command).
    Ok(Some(Pixels::Client(unsafe {
        std::slice::from_raw_parts(pixels as *const u8, n)
    })))
}

/// The client image behind `pixels` as the bytes the unpack modes say it spans (see
/// [`unpack_source`]); None for NULL in client memory (GL then defines the image
/// without data).
///
/// # Safety
/// Without an unpack buffer, `pixels` is NULL or points to an image of this shape
/// under the unpack modes.
pub(crate) unsafe fn client_image<'a>(
    c: &Context,
    pixels: *const GLvoid,
    dims: u8,
    size: [i32; 3],
    format: GLenum,
    type_: GLenum,
) -> Result<Option<Pixels<'a>>, GLenum> {
    // An image whose layout fails (bad enums, or a span beyond the address space) is
    // passed as no bytes, not as NULL: the command then finds the layout's error
    // itself and records it, instead of defining an image without texels.
    let n = c.unpack_bytes(dims, size, format, type_).unwrap_or(0);
    // SAFETY: forwarded (GL contract for glTexImage*, glDrawPixels, glBitmap).
    unsafe { unpack_source(c, pixels, n, datum_size(type_)) }
}

/// Run `f` on the `n` bytes a pixel command packs at `pixels`. With a pixel pack buffer
/// bound, `pixels` is an offset into it and the bytes are stored there (an error for a
/// range it cannot hold); otherwise they are the caller's memory (nothing for NULL).
///
/// # Safety
/// Without a pack buffer, `pixels` is NULL or points to `n` writable bytes.
pub(crate) unsafe fn pack_into(
    c: &mut Context,
    pixels: *mut GLvoid,
    n: usize,
    datum: usize,
    f: impl FnOnce(&mut Context, &mut [u8]),
) {
    if c.pixel_pack_bound() {
        let r = c.pack_buffer(pixels as usize, n, datum, f);
        return c.check(r);
    }
    if n == 0 || pixels.is_null() {
        return;
    }
    // SAFETY: the caller's memory has room for n bytes (GL contract of the command).
    f(c, unsafe {
        std::slice::from_raw_parts_mut(pixels as *mut u8, n)
    })
}

/// Run an image command now, or record it with a copy of the image and the unpack
/// modes in force now (a list unpacks with the modes of compile time, and reads a pixel
/// unpack buffer at compile time too: spec 5.4, GL 2.1); `now` for the commands a list
/// executes at once (proxy targets). An error finding the image is recorded at once,
/// except for a proxy, which reads no image.
pub(crate) fn image_command(
    c: &mut Context,
    now: bool,
    data: Result<Option<Pixels<'_>>, GLenum>,
    f: impl Fn(&mut Context, Option<&[u8]>) + Send + Sync + 'static,
) {
    let data = match data {
        Ok(d) => d,
        Err(_) if now => None,
        Err(e) => return c.error(e),
    };
    let data = data.as_deref();
    if !c.compiling() || now {
        return f(c, data);
    }
    // The list keeps its own copy of the client's pixels (spec 5.4); a copy the system
    // cannot give is GL_OUT_OF_MEMORY rather than an abort, and nothing is compiled.
    let data = match data {
        Some(d) => {
            let mut copy = Vec::new();
            if copy.try_reserve_exact(d.len()).is_err() {
                return c.error(crate::gl::GL_OUT_OF_MEMORY);
            }
            copy.extend_from_slice(d);
            Some(copy)
        }
        None => None,
    };
    let unpack = c.state.unpack;
    c.record(move |c| {
        let saved = std::mem::replace(&mut c.state.unpack, unpack);
        f(c, data.as_deref());
        c.state.unpack = saved;
    })
}

fn b(v: GLboolean) -> bool {
    v != 0
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetError() -> GLenum {
    with_current(GL_NO_ERROR, |c| {
        // glGetError is itself an error inside glBegin/glEnd; it then returns 0 (spec 2.6.3).
        if c.begin.is_some() {
            c.error(GL_INVALID_OPERATION);
            return GL_NO_ERROR;
        }
        std::mem::replace(&mut c.error, GL_NO_ERROR)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glEnable(cap: GLenum) {
    listed(move |c| c.enable(cap, true))
}
#[unsafe(no_mangle)]
pub extern "C" fn glDisable(cap: GLenum) {
    listed(move |c| c.enable(cap, false))
}
#[unsafe(no_mangle)]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    with_current(0, |c| c.is_enabled(cap).unwrap_or(false) as GLboolean)
}

#[unsafe(no_mangle)]
pub extern "C" fn glFlush() {
    with_current((), |c| {
        if c.outside_begin() {
            c.present();
        }
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glFinish() {
    with_current((), |c| {
        if c.outside_begin() {
            c.present();
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glViewport(x: GLint, y: GLint, w: GLsizei, h: GLsizei) {
    listed(move |c| c.viewport(x, y, w, h))
}
#[unsafe(no_mangle)]
pub extern "C" fn glDepthRange(n: GLclampd, f: GLclampd) {
    listed(move |c| c.depth_range(n, f))
}
#[unsafe(no_mangle)]
pub extern "C" fn glScissor(x: GLint, y: GLint, w: GLsizei, h: GLsizei) {
    listed(move |c| c.scissor(x, y, w, h))
}
#[unsafe(no_mangle)]
pub extern "C" fn glClearColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    listed(move |c| c.clear_color([r, g, b, a]))
}
#[unsafe(no_mangle)]
pub extern "C" fn glClearDepth(d: GLclampd) {
    listed(move |c| c.clear_depth(d))
}
#[unsafe(no_mangle)]
pub extern "C" fn glClearStencil(s: GLint) {
    listed(move |c| c.clear_stencil(s))
}
#[unsafe(no_mangle)]
pub extern "C" fn glClear(mask: GLbitfield) {
    listed(move |c| c.clear(mask))
}
#[unsafe(no_mangle)]
pub extern "C" fn glShadeModel(mode: GLenum) {
    listed(move |c| c.shade_model(mode))
}
#[unsafe(no_mangle)]
pub extern "C" fn glCullFace(mode: GLenum) {
    listed(move |c| c.cull_face(mode))
}
#[unsafe(no_mangle)]
pub extern "C" fn glFrontFace(mode: GLenum) {
    listed(move |c| c.front_face(mode))
}
#[unsafe(no_mangle)]
pub extern "C" fn glDepthFunc(func: GLenum) {
    listed(move |c| c.depth_func(func))
}
#[unsafe(no_mangle)]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    listed(move |c| c.depth_mask(b(flag)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glColorMask(r: GLboolean, g: GLboolean, bl: GLboolean, a: GLboolean) {
    listed(move |c| c.color_mask([b(r), b(g), b(bl), b(a)]))
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlendFunc(src: GLenum, dst: GLenum) {
    listed(move |c| c.blend_func_separate(src, dst, src, dst))
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlendFuncSeparate(sr: GLenum, dr: GLenum, sa: GLenum, da: GLenum) {
    listed(move |c| c.blend_func_separate(sr, dr, sa, da))
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    listed(move |c| c.blend_equation(mode))
}
/// EXT_blend_equation_separate (GL 2.0's glBlendEquationSeparate).
#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquationSeparate(mode_rgb: GLenum, mode_alpha: GLenum) {
    listed(move |c| c.blend_equation_separate(mode_rgb, mode_alpha))
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlendEquationSeparateEXT(mode_rgb: GLenum, mode_alpha: GLenum) {
    glBlendEquationSeparate(mode_rgb, mode_alpha)
}
#[unsafe(no_mangle)]
pub extern "C" fn glBlendColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    listed(move |c| c.blend_color([r, g, b, a]))
}
#[unsafe(no_mangle)]
pub extern "C" fn glAlphaFunc(func: GLenum, r: GLclampf) {
    listed(move |c| c.alpha_func(func, r))
}
#[unsafe(no_mangle)]
pub extern "C" fn glLogicOp(op: GLenum) {
    listed(move |c| c.logic_op(op))
}
#[unsafe(no_mangle)]
pub extern "C" fn glStencilFunc(func: GLenum, r: GLint, mask: GLuint) {
    listed(move |c| c.stencil_func(func, r, mask))
}
#[unsafe(no_mangle)]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    listed(move |c| c.stencil_op(fail, zfail, zpass))
}
#[unsafe(no_mangle)]
pub extern "C" fn glStencilMask(mask: GLuint) {
    listed(move |c| c.stencil_mask(mask))
}
#[unsafe(no_mangle)]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    listed(move |c| c.hint(target, mode))
}
#[unsafe(no_mangle)]
pub extern "C" fn glSampleCoverage(value: GLclampf, invert: GLboolean) {
    listed(move |c| c.sample_coverage(value, b(invert)))
}
#[unsafe(no_mangle)]
pub extern "C" fn glClearIndex(c: GLfloat) {
    listed(move |ctx| ctx.clear_index(c))
}
#[unsafe(no_mangle)]
pub extern "C" fn glIndexMask(mask: GLuint) {
    listed(move |c| c.index_mask(mask))
}

#[unsafe(no_mangle)]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    listed(move |c| c.push_attrib(mask))
}
#[unsafe(no_mangle)]
pub extern "C" fn glPopAttrib() {
    listed(move |c| c.pop_attrib())
}

// ---- matrices ----

#[unsafe(no_mangle)]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    listed(move |c| c.matrix_mode(mode))
}
#[unsafe(no_mangle)]
pub extern "C" fn glLoadIdentity() {
    listed(move |c| c.load_matrix(Mat4::IDENTITY))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    // SAFETY: GL promises 16 floats.
    let Some(m) = (unsafe { read::<f32, 16>(m) }) else {
        return;
    };
    listed(move |c| c.load_matrix(Mat4::from_cols_array(&m)))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    // SAFETY: GL promises 16 doubles.
    let Some(m) = (unsafe { read::<f64, 16>(m) }) else {
        return;
    };
    listed(move |c| c.load_matrix(Mat4::from_cols_array(&m.map(|v| v as f32))))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    // SAFETY: GL promises 16 floats.
    let Some(m) = (unsafe { read::<f32, 16>(m) }) else {
        return;
    };
    listed(move |c| c.mult_matrix(Mat4::from_cols_array(&m)))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    // SAFETY: GL promises 16 doubles.
    let Some(m) = (unsafe { read::<f64, 16>(m) }) else {
        return;
    };
    listed(move |c| c.mult_matrix(Mat4::from_cols_array(&m.map(|v| v as f32))))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: GL promises 16 floats.
    let Some(m) = (unsafe { read::<f32, 16>(m) }) else {
        return;
    };
    listed(move |c| c.load_matrix(Mat4::from_cols_array(&m).transpose()))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: GL promises 16 doubles.
    let Some(m) = (unsafe { read::<f64, 16>(m) }) else {
        return;
    };
    listed(move |c| c.load_matrix(Mat4::from_cols_array(&m.map(|v| v as f32)).transpose()))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixf(m: *const GLfloat) {
    // SAFETY: GL promises 16 floats.
    let Some(m) = (unsafe { read::<f32, 16>(m) }) else {
        return;
    };
    listed(move |c| c.mult_matrix(Mat4::from_cols_array(&m).transpose()))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultTransposeMatrixd(m: *const GLdouble) {
    // SAFETY: GL promises 16 doubles.
    let Some(m) = (unsafe { read::<f64, 16>(m) }) else {
        return;
    };
    listed(move |c| c.mult_matrix(Mat4::from_cols_array(&m.map(|v| v as f32)).transpose()))
}
#[unsafe(no_mangle)]
pub extern "C" fn glPushMatrix() {
    listed(move |c| c.push_matrix())
}
#[unsafe(no_mangle)]
pub extern "C" fn glPopMatrix() {
    listed(move |c| c.pop_matrix())
}
#[unsafe(no_mangle)]
pub extern "C" fn glRotatef(a: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    listed(move |c| c.rotate(a, x, y, z))
}
#[unsafe(no_mangle)]
pub extern "C" fn glRotated(a: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    listed(move |c| c.rotate(a as f32, x as f32, y as f32, z as f32))
}
#[unsafe(no_mangle)]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    listed(move |c| c.translate(x, y, z))
}
#[unsafe(no_mangle)]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    listed(move |c| c.translate(x as f32, y as f32, z as f32))
}
#[unsafe(no_mangle)]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    listed(move |c| c.scale(x, y, z))
}
#[unsafe(no_mangle)]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    listed(move |c| c.scale(x as f32, y as f32, z as f32))
}
#[unsafe(no_mangle)]
pub extern "C" fn glOrtho(
    l: GLdouble,
    r: GLdouble,
    b: GLdouble,
    t: GLdouble,
    n: GLdouble,
    f: GLdouble,
) {
    listed(move |c| c.ortho(l, r, b, t, n, f))
}
#[unsafe(no_mangle)]
pub extern "C" fn glFrustum(
    l: GLdouble,
    r: GLdouble,
    b: GLdouble,
    t: GLdouble,
    n: GLdouble,
    f: GLdouble,
) {
    listed(move |c| c.frustum(l, r, b, t, n, f))
}
