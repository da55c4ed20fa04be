//! What binding a framebuffer object costs does not depend on its attachments' size:
//! their storage is lent to the framebuffer the context draws with and given back, not
//! copied (`framebuffer::fbo`). Counted in-process, deterministically: the bytes of
//! attachment pixels softgl copies (`fbo::bytes_copied`) over bind → draw one small
//! triangle → unbind, at 64² and 4096², for the shapes MuJoCo uses (an RGBA8 colour
//! texture with a packed depth-stencil renderbuffer; a depth texture drawn with
//! glDrawBuffer(GL_NONE), the shadow map). A luminance attachment, which is converted
//! on the way in and out, shows that the counter sees copies.
//!
//! One test in its own binary: the counter is the process's.

mod common;
use common::ctx::*;

use softgl::ffi::fbo::*;
use softgl::ffi::immediate::*;
use softgl::ffi::pixels::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::framebuffer::fbo::bytes_copied;
use softgl::gl::*;

fn texture(ifmt: GLenum, size: i32, format: GLenum, type_: GLenum) -> u32 {
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            ifmt as i32,
            size,
            size,
            0,
            format,
            type_,
            std::ptr::null(),
        )
    };
    glBindTexture(GL_TEXTURE_2D, 0);
    t
}

/// A triangle over pixels (1..9, 1..9) of the framebuffer object, colour and depth 0.25.
fn small_triangle(size: i32) {
    glViewport(0, 0, size, size);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, size as f64, 0.0, size as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor4f(1.0, 0.5, 0.25, 1.0);
    glBegin(GL_TRIANGLES);
    glVertex3f(1.0, 1.0, 0.5);
    glVertex3f(9.0, 1.0, 0.5);
    glVertex3f(1.0, 9.0, 0.5);
    glEnd();
}

/// Bytes copied over three rounds of bind → draw → unbind of `fbo`.
fn bind_draw_unbind(fbo: u32, size: i32) -> u64 {
    let before = bytes_copied();
    for _ in 0..3 {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        small_triangle(size);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    bytes_copied() - before
}

/// The texel (2, 2) of a texture, as glGetTexImage gives it.
fn texel(tex: u32, size: i32, format: GLenum, type_: GLenum, bytes: usize) -> Vec<u8> {
    let mut all = vec![0u8; size as usize * size as usize * bytes];
    glBindTexture(GL_TEXTURE_2D, tex);
    unsafe { glGetTexImage(GL_TEXTURE_2D, 0, format, type_, all.as_mut_ptr().cast()) };
    let o = (2 * size as usize + 2) * bytes;
    all[o..o + bytes].to_vec()
}

#[test]
fn binding_costs_no_copy_whatever_the_attachment_size() {
    let _c = Ctx::new(16, 16);
    glEnable(GL_DEPTH_TEST);
    let mut copied = Vec::new();
    for size in [64, 4096] {
        // Colour texture and packed depth-stencil renderbuffer.
        let color = texture(GL_RGBA8, size, GL_RGBA, GL_UNSIGNED_BYTE);
        let mut rb = 0;
        unsafe { glGenRenderbuffers(1, &mut rb) };
        glBindRenderbuffer(GL_RENDERBUFFER, rb);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, size, size);
        let mut fbo = [0; 2];
        unsafe { glGenFramebuffers(2, fbo.as_mut_ptr()) };
        glBindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
        glFramebufferTexture2D(
            GL_FRAMEBUFFER,
            GL_COLOR_ATTACHMENT0,
            GL_TEXTURE_2D,
            color,
            0,
        );
        glFramebufferRenderbuffer(
            GL_FRAMEBUFFER,
            GL_DEPTH_STENCIL_ATTACHMENT,
            GL_RENDERBUFFER,
            rb,
        );
        assert_eq!(
            glCheckFramebufferStatus(GL_FRAMEBUFFER),
            GL_FRAMEBUFFER_COMPLETE
        );
        glClearColor(0.0, 0.0, 0.0, 0.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        // The shadow map: a depth texture alone, no colour drawn.
        let depth = texture(
            GL_DEPTH_COMPONENT24,
            size,
            GL_DEPTH_COMPONENT,
            GL_UNSIGNED_INT,
        );
        glBindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        assert_eq!(
            glCheckFramebufferStatus(GL_FRAMEBUFFER),
            GL_FRAMEBUFFER_COMPLETE
        );
        glClear(GL_DEPTH_BUFFER_BIT);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);

        let n = bind_draw_unbind(fbo[0], size) + bind_draw_unbind(fbo[1], size);
        copied.push(n);
        // What was drawn is in the textures, where sampling and reads find it.
        assert_eq!(
            texel(color, size, GL_RGBA, GL_UNSIGNED_BYTE, 4),
            [255, 128, 64, 255],
            "{size}²: the colour texture holds the triangle"
        );
        let d = texel(depth, size, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, 4);
        let d = u32::from_ne_bytes(d.try_into().unwrap()) as f64 / u32::MAX as f64;
        assert!((d - 0.25).abs() < 1e-6, "{size}²: depth texel {d}");
        assert_eq!(glGetError(), GL_NO_ERROR);
        unsafe {
            glDeleteFramebuffers(2, fbo.as_ptr());
            glDeleteRenderbuffers(1, &rb);
            glDeleteTextures(1, &color);
            glDeleteTextures(1, &depth);
        }
    }
    assert_eq!(copied, [0, 0], "attachment bytes copied at 64² and 4096²");

    // A luminance texture is stored expanded, not as drawn: it is copied, in and out.
    let lum = texture(GL_LUMINANCE8, 64, GL_LUMINANCE, GL_UNSIGNED_BYTE);
    let mut fbo = 0;
    unsafe { glGenFramebuffers(1, &mut fbo) };
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, lum, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    assert!(bind_draw_unbind(fbo, 64) >= 3 * 2 * 64 * 64 * 4);
    assert_eq!(texel(lum, 64, GL_LUMINANCE, GL_UNSIGNED_BYTE, 1), [255]);
}
