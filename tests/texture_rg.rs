//! GL_ARB_texture_rg's normalized formats through the C entry points: RED and RG
//! textures (R8, R16, RG8, RG16, the base and generic compressed names), RG as a pixel
//! format for TexImage/GetTexImage/DrawPixels/ReadPixels, the texture environment
//! seeing (R, 0, 0, 1) and (R, G, 0, 1), DEPTH_TEXTURE_MODE RED, R/RG framebuffer
//! attachments, and the errors for the formats softgl does not store.

mod common;
use common::ctx::*;

use softgl::ffi::fbo::*;
use softgl::ffi::immediate::*;
use softgl::ffi::pixels::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;

fn level_param(pname: GLenum) -> i32 {
    let mut v = [-7i32];
    unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, pname, v.as_mut_ptr()) };
    v[0]
}

fn tex_image(ifmt: GLenum, format: GLenum, data: &[u8]) {
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            ifmt as i32,
            2,
            1,
            0,
            format,
            GL_UNSIGNED_BYTE,
            data.as_ptr().cast(),
        )
    };
}

/// Draws one point over pixel (0, 0) with the bound 2D texture (NEAREST) at texel
/// `i` of a 2×1 texture, in `mode`, with primary colour `color`.
fn textured_point(c: &mut Ctx, i: usize, mode: GLenum, color: [u8; 4]) -> [u8; 4] {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode as i32);
    ortho(c);
    glColor4ub(color[0], color[1], color[2], color[3]);
    glBegin(GL_POINTS);
    glTexCoord2f((i as f32 + 0.5) / 2.0, 0.5);
    glVertex2f(0.5, 0.5);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    c.pixel(0, 0)
}

#[test]
fn red_and_rg_textures_store_and_report_their_components() {
    let _c = Ctx::new(1, 1);
    for (ifmt, r, g) in [
        (GL_RED, 8, 0),
        (GL_R8, 8, 0),
        (GL_R16, 8, 0),
        (crate_compressed(false), 8, 0),
        (GL_RG, 8, 8),
        (GL_RG8, 8, 8),
        (GL_RG16, 8, 8),
        (crate_compressed(true), 8, 8),
    ] {
        tex_image(ifmt, GL_RGBA, &[10, 20, 30, 40, 50, 60, 70, 80]);
        assert_eq!(glGetError(), GL_NO_ERROR, "{ifmt:#x}");
        assert_eq!(level_param(GL_TEXTURE_RED_SIZE), r, "{ifmt:#x}");
        assert_eq!(level_param(GL_TEXTURE_GREEN_SIZE), g, "{ifmt:#x}");
        assert_eq!(level_param(GL_TEXTURE_BLUE_SIZE), 0);
        assert_eq!(level_param(GL_TEXTURE_ALPHA_SIZE), 0);
        assert_eq!(level_param(GL_TEXTURE_LUMINANCE_SIZE), 0);
        let mut out = [0u8; 8];
        unsafe {
            glGetTexImage(
                GL_TEXTURE_2D,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                out.as_mut_ptr().cast(),
            )
        };
        let g0 = if g > 0 { 20 } else { 0 };
        let g1 = if g > 0 { 60 } else { 0 };
        assert_eq!(out, [10, g0, 0, 255, 50, g1, 0, 255], "{ifmt:#x}");
    }
    // The generic compressed names record their base format.
    tex_image(crate_compressed(true), GL_RGBA, &[0; 8]);
    assert_eq!(level_param(GL_TEXTURE_INTERNAL_FORMAT), GL_RG as i32);
    assert_eq!(level_param(GL_TEXTURE_COMPRESSED), 0);
    // RG client data, in and out.
    tex_image(GL_RG8, GL_RG, &[1, 2, 3, 4]);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut out = [0u8; 4];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RG,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(out, [1, 2, 3, 4]);
    unsafe {
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            1,
            0,
            1,
            1,
            GL_RG,
            GL_UNSIGNED_BYTE,
            [9u8, 8].as_ptr().cast(),
        )
    };
    let mut red = [0u8; 2];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RED,
            GL_UNSIGNED_BYTE,
            red.as_mut_ptr().cast(),
        )
    };
    assert_eq!(red, [1, 9]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

fn crate_compressed(rg: bool) -> GLenum {
    if rg {
        softgl::texture::GL_COMPRESSED_RG
    } else {
        softgl::texture::GL_COMPRESSED_RED
    }
}

#[test]
fn formats_without_float_or_integer_textures_and_packed_rg_are_errors() {
    let _c = Ctx::new(1, 1);
    // R16F, R32F, RG16F, RG32F (ARB_texture_float) and the integer formats
    // (EXT_texture_integer) are not claimed: not internal formats.
    for ifmt in [
        0x822D, 0x822E, 0x822F, 0x8230, 0x8231, 0x8232, 0x8235, 0x8237, 0x823C,
    ] {
        tex_image(ifmt, GL_RGBA, &[0; 8]);
        assert_eq!(glGetError(), GL_INVALID_VALUE, "{ifmt:#x}");
    }
    // RG_INTEGER is not a format.
    tex_image(GL_RG8, 0x8228, &[0; 8]);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // RG with a packed type.
    for t in [
        GL_UNSIGNED_BYTE_3_3_2,
        GL_UNSIGNED_SHORT_5_6_5,
        GL_UNSIGNED_SHORT_4_4_4_4,
        GL_UNSIGNED_INT_8_8_8_8_REV,
        GL_UNSIGNED_INT_2_10_10_10_REV,
    ] {
        let px = [0u8; 16];
        unsafe { glDrawPixels(1, 1, GL_RG, t, px.as_ptr().cast()) };
        assert_eq!(glGetError(), GL_INVALID_OPERATION, "{t:#x}");
        let mut out = [0u8; 16];
        unsafe { glReadPixels(0, 0, 1, 1, GL_RG, t, out.as_mut_ptr().cast()) };
        assert_eq!(glGetError(), GL_INVALID_OPERATION, "{t:#x}");
        unsafe {
            glTexImage2D(
                GL_TEXTURE_2D,
                0,
                GL_RG as i32,
                1,
                1,
                0,
                GL_RG,
                t,
                px.as_ptr().cast(),
            )
        };
        assert_eq!(glGetError(), GL_INVALID_OPERATION, "{t:#x}");
    }
    // A RED texture takes colour data, not depth.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_R8 as i32,
            1,
            1,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            [0.5f32].as_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // DEPTH_TEXTURE_MODE takes RED; RG is not a mode.
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RED as i32);
    assert_eq!(glGetError(), GL_NO_ERROR);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RG as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

#[test]
fn the_environment_sees_red_and_rg_as_rgb_with_zero_blue() {
    let mut c = Ctx::new(1, 1);
    tex_image(GL_RG8, GL_RG, &[200, 100, 40, 250]);
    assert_eq!(
        textured_point(&mut c, 0, GL_REPLACE, [9, 9, 9, 77]),
        [200, 100, 0, 77]
    );
    assert_eq!(
        textured_point(&mut c, 1, GL_MODULATE, [255, 128, 255, 77]),
        [40, 125, 0, 77]
    );
    assert_eq!(
        textured_point(&mut c, 0, GL_DECAL, [9, 9, 9, 77]),
        [200, 100, 0, 77]
    );
    tex_image(GL_R8, GL_RED, &[100, 255]);
    assert_eq!(
        textured_point(&mut c, 1, GL_REPLACE, [9, 9, 9, 77]),
        [255, 0, 0, 77]
    );
    assert_eq!(
        textured_point(&mut c, 0, GL_ADD, [10, 20, 30, 77]),
        [110, 20, 30, 77]
    );
    // A depth texture in DEPTH_TEXTURE_MODE RED.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT as i32,
            2,
            1,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            [0.5f32, 1.0].as_ptr().cast(),
        )
    };
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RED as i32);
    assert_eq!(
        textured_point(&mut c, 0, GL_REPLACE, [9, 9, 9, 77]),
        [128, 0, 0, 77]
    );
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn draw_and_read_pixels_with_rg() {
    let mut c = Ctx::new(2, 1);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(-1, -1);
    let px = [255u8, 0, 10, 20];
    unsafe { glDrawPixels(2, 1, GL_RG, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
    assert_eq!(glGetError(), GL_NO_ERROR);
    // Missing components are B = 0, A = 1 (section 3.6.4, "Conversion to RGB").
    assert_eq!(c.pixel(0, 0), [255, 0, 0, 255]);
    assert_eq!(c.pixel(1, 0), [10, 20, 0, 255]);
    let mut out = [0u16; 4];
    unsafe {
        glReadPixels(
            0,
            0,
            2,
            1,
            GL_RG,
            GL_UNSIGNED_SHORT,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(out, [65535, 0, 10 * 257, 20 * 257]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

/// The RED, GREEN, BLUE and ALPHA sizes of colour attachment 0.
fn attachment_bits() -> [i32; 4] {
    [
        GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE,
        GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE,
        GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE,
        GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE,
    ]
    .map(|p| {
        let mut v = -1;
        unsafe {
            glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, p, &mut v)
        };
        v
    })
}

#[test]
fn red_and_rg_textures_and_renderbuffers_are_colour_renderable() {
    let mut c = Ctx::new(2, 2);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RG8 as i32,
            2,
            2,
            0,
            GL_RG,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        )
    };
    let mut fb = 0;
    unsafe { glGenFramebuffers(1, &mut fb) };
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    assert_eq!(attachment_bits(), [8, 8, 0, 0]);
    ortho(&c);
    glColor4ub(30, 60, 90, 120);
    glRectf(0.0, 0.0, 2.0, 2.0);
    let mut out = [0u8; 16];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(out[..4], [30, 60, 0, 255]);
    // An R8 renderbuffer.
    let mut rb = 0;
    unsafe { glGenRenderbuffers(1, &mut rb) };
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R8, 2, 2);
    assert_eq!(glGetError(), GL_NO_ERROR);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    assert_eq!(attachment_bits(), [8, 0, 0, 0]);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    let _ = c.pixel(0, 0);
    assert_eq!(glGetError(), GL_NO_ERROR);
}
