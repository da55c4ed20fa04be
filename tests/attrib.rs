//! glPushAttrib / glPopAttrib (spec 6.1.14): each group comes back, only the groups the
//! mask named, enables and texture-object parameters included; depth and errors.

mod common;
use common::ctx::*;

use softgl::ffi::get::*;
use softgl::ffi::immediate::*;
use softgl::ffi::lists::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;

#[test]
fn a_pushed_group_comes_back_and_others_stay() {
    let _c = Ctx::new(8, 8);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glClearColor(0.5, 0.25, 0.0, 1.0);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthFunc(GL_GREATER);
    glColorMask(0, 1, 1, 1);
    glPopAttrib();
    assert_eq!(float(GL_COLOR_CLEAR_VALUE), vec![0.0; 4]);
    assert_eq!(integer(GL_BLEND_SRC), vec![GL_ONE as i32]);
    assert_eq!(integer(GL_BLEND_DST), vec![GL_ZERO as i32]);
    let mut m = [0u8; 4];
    unsafe { glGetBooleanv(GL_COLOR_WRITEMASK, m.as_mut_ptr()) };
    assert_eq!(m, [1; 4]);
    // DEPTH_BUFFER_BIT was not pushed: its change stays.
    assert_eq!(integer(GL_DEPTH_FUNC), vec![GL_GREATER as i32]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn every_group_of_all_attrib_bits() {
    let _c = Ctx::new(8, 8);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glColor4f(0.1, 0.2, 0.3, 0.4);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(0);
    glStencilFunc(GL_EQUAL, 3, 0xf);
    glViewport(1, 2, 3, 4);
    glScissor(1, 1, 2, 2);
    glMatrixMode(GL_TEXTURE);
    glShadeModel(GL_FLAT);
    glHint(GL_FOG_HINT, GL_NICEST);
    glCullFace(GL_FRONT);
    glFrontFace(GL_CW);
    glListBase(7);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    glDisable(GL_DITHER);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL as i32);
    glPopAttrib();
    assert_eq!(float(GL_CURRENT_COLOR), vec![1.0; 4]);
    assert_eq!(integer(GL_DEPTH_FUNC), vec![GL_LESS as i32]);
    assert_eq!(integer(GL_DEPTH_WRITEMASK), vec![1]);
    assert_eq!(integer(GL_STENCIL_FUNC), vec![GL_ALWAYS as i32]);
    assert_eq!(integer(GL_STENCIL_REF), vec![0]);
    assert_eq!(integer(GL_VIEWPORT), vec![0, 0, 8, 8]);
    assert_eq!(integer(GL_SCISSOR_BOX), vec![0, 0, 8, 8]);
    assert_eq!(integer(GL_MATRIX_MODE), vec![GL_MODELVIEW as i32]);
    assert_eq!(integer(GL_SHADE_MODEL), vec![GL_SMOOTH as i32]);
    assert_eq!(integer(GL_FOG_HINT), vec![GL_DONT_CARE as i32]);
    assert_eq!(integer(GL_CULL_FACE_MODE), vec![GL_BACK as i32]);
    assert_eq!(integer(GL_FRONT_FACE), vec![GL_CCW as i32]);
    assert_eq!(integer(GL_LIST_BASE), vec![0]);
    assert_eq!(glIsEnabled(GL_DEPTH_TEST), 0);
    assert_eq!(glIsEnabled(GL_TEXTURE_2D), 0);
    assert_eq!(glIsEnabled(GL_DITHER), 1);
    let mut mode = [0f32];
    unsafe { glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode.as_mut_ptr()) };
    assert_eq!(mode[0] as u32, GL_MODULATE);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn enable_bit_alone_restores_flags_of_every_group() {
    let _c = Ctx::new(8, 8);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_BLEND);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_CULL_FACE);
    glDisable(GL_MULTISAMPLE);
    glBlendFunc(GL_ONE, GL_ONE);
    glPopAttrib();
    assert_eq!(glIsEnabled(GL_BLEND), 0);
    assert_eq!(glIsEnabled(GL_SCISSOR_TEST), 0);
    assert_eq!(glIsEnabled(GL_CULL_FACE), 0);
    assert_eq!(glIsEnabled(GL_MULTISAMPLE), 1);
    // Only the enables: the blend function stays.
    assert_eq!(integer(GL_BLEND_SRC), vec![GL_ONE as i32]);
    assert_eq!(integer(GL_BLEND_DST), vec![GL_ONE as i32]);
}

#[test]
fn texture_bit_restores_bindings_and_object_parameters() {
    let _c = Ctx::new(8, 8);
    let mut t = [0u32; 2];
    unsafe { glGenTextures(2, t.as_mut_ptr()) };
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glPushAttrib(GL_TEXTURE_BIT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glPopAttrib();
    assert_eq!(integer(GL_TEXTURE_BINDING_2D), vec![t[0] as i32]);
    let mut f = [0i32];
    unsafe { glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f.as_mut_ptr()) };
    assert_eq!(f[0] as u32, GL_NEAREST_MIPMAP_LINEAR);
    // A texture deleted while pushed: the binding falls back to the default texture.
    glPushAttrib(GL_TEXTURE_BIT);
    unsafe { glDeleteTextures(1, t.as_ptr()) };
    glPopAttrib();
    assert_eq!(integer(GL_TEXTURE_BINDING_2D), vec![0]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn stack_depth_overflow_underflow_and_begin_end() {
    let _c = Ctx::new(8, 8);
    assert_eq!(integer(GL_MAX_ATTRIB_STACK_DEPTH), vec![16]);
    assert_eq!(integer(GL_ATTRIB_STACK_DEPTH), vec![0]);
    glPopAttrib();
    assert_eq!(glGetError(), GL_STACK_UNDERFLOW);
    for _ in 0..16 {
        glPushAttrib(GL_ALL_ATTRIB_BITS);
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(integer(GL_ATTRIB_STACK_DEPTH), vec![16]);
    glPushAttrib(GL_CURRENT_BIT);
    assert_eq!(glGetError(), GL_STACK_OVERFLOW);
    assert_eq!(integer(GL_ATTRIB_STACK_DEPTH), vec![16]);
    glBegin(GL_POINTS);
    glPopAttrib();
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(integer(GL_ATTRIB_STACK_DEPTH), vec![16]);
    for _ in 0..16 {
        glPopAttrib();
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
}
