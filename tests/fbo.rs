//! Framebuffer objects (ARB/EXT_framebuffer_object, EXT_packed_depth_stencil) through
//! the C entry points: names and bindings, completeness, errors, rendering into
//! textures and renderbuffers and reading or sampling the result, blits and resolves.

mod common;
use common::ctx::*;

use softgl::ffi::fbo::*;
use softgl::ffi::get::glGetString;
use softgl::ffi::immediate::*;
use softgl::ffi::pixels::*;
use softgl::ffi::primitive::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;

fn error() -> GLenum {
    glGetError()
}

fn gen_fbo() -> u32 {
    let mut f = 0;
    unsafe { glGenFramebuffers(1, &mut f) };
    f
}

fn gen_rb() -> u32 {
    let mut r = 0;
    unsafe { glGenRenderbuffers(1, &mut r) };
    r
}

/// A w×h RGBA texture with no filtering that needs a mipmap.
fn texture_2d(w: i32, h: i32) -> u32 {
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA8 as i32,
            w,
            h,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        )
    };
    t
}

fn read(x: i32, y: i32) -> [u8; 4] {
    let mut p = [0u8; 4];
    unsafe { glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.as_mut_ptr().cast()) };
    p
}

fn rect(x0: f32, y0: f32, x1: f32, y1: f32) {
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

fn clear(r: f32, g: f32, b: f32, a: f32) {
    glClearColor(r, g, b, a);
    glClear(GL_COLOR_BUFFER_BIT);
}

fn color_rb(w: i32, h: i32) -> u32 {
    let rb = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    rb
}

#[test]
fn defaults_and_names() {
    let _c = Ctx::new(8, 8);
    assert_eq!(integer(GL_FRAMEBUFFER_BINDING), vec![0]);
    assert_eq!(integer(GL_READ_FRAMEBUFFER_BINDING), vec![0]);
    assert_eq!(integer(GL_RENDERBUFFER_BINDING), vec![0]);
    assert!(integer(GL_MAX_COLOR_ATTACHMENTS)[0] >= 1);
    assert!(integer(GL_MAX_RENDERBUFFER_SIZE)[0] >= 1024);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    let f = gen_fbo();
    assert!(f != 0);
    // A generated name is an object only once bound.
    assert_eq!(glIsFramebuffer(f), 0);
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    assert_eq!(glIsFramebuffer(f), 1);
    assert_eq!(integer(GL_DRAW_FRAMEBUFFER_BINDING), vec![f as i32]);
    assert_eq!(integer(GL_READ_FRAMEBUFFER_BINDING), vec![f as i32]);
    assert_eq!(integer(GL_DRAW_BUFFER), vec![GL_COLOR_ATTACHMENT0 as i32]);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    );
    // Deleting the bound object binds the window again, with its draw buffer.
    unsafe { glDeleteFramebuffers(1, &f) };
    assert_eq!(glIsFramebuffer(f), 0);
    assert_eq!(integer(GL_FRAMEBUFFER_BINDING), vec![0]);
    assert_eq!(integer(GL_DRAW_BUFFER), vec![GL_FRONT as i32]);
    let rb = gen_rb();
    assert_eq!(glIsRenderbuffer(rb), 0);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    assert_eq!(glIsRenderbuffer(rb), 1);
    let mut v = -1;
    unsafe { glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &mut v) };
    assert_eq!(v, 0);
    unsafe {
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_INTERNAL_FORMAT, &mut v)
    };
    assert_eq!(v, GL_RGBA as i32);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn bad_input_records_the_specs_errors() {
    let _c = Ctx::new(8, 8);
    glBindFramebuffer(GL_TEXTURE_2D, 0);
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glGenFramebuffers(-1, std::ptr::null_mut()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glGenRenderbuffers(-1, std::ptr::null_mut()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glDeleteFramebuffers(-1, std::ptr::null()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    // NULL out-pointers are ignored.
    unsafe { glGenFramebuffers(2, std::ptr::null_mut()) };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(glCheckFramebufferStatus(GL_RENDERBUFFER), 0);
    assert_eq!(error(), GL_INVALID_ENUM);
    // Attaching to the window framebuffer.
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    // Storage with no renderbuffer bound, bad targets, formats and sizes.
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4);
    assert_eq!(error(), GL_INVALID_OPERATION);
    let rb = gen_rb();
    glBindRenderbuffer(GL_FRAMEBUFFER, rb);
    assert_eq!(error(), GL_INVALID_ENUM);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, -1, 4);
    assert_eq!(error(), GL_INVALID_VALUE);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 1 << 20, 4);
    assert_eq!(error(), GL_INVALID_VALUE);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_UNSIGNED_BYTE, 4, 4);
    assert_eq!(error(), GL_INVALID_ENUM);
    glRenderbufferStorage(GL_RENDERBUFFER, 3, 4, 4);
    assert_eq!(error(), GL_INVALID_ENUM);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 1000, GL_RGBA8, 4, 4);
    assert_eq!(error(), GL_INVALID_VALUE);
    let mut v = 0;
    unsafe { glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_TEXTURE_2D, &mut v) };
    assert_eq!(error(), GL_INVALID_ENUM);
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    // Bad attachment points, renderbuffer targets, names that are not objects.
    glFramebufferRenderbuffer(
        GL_FRAMEBUFFER,
        GL_COLOR_ATTACHMENT0 + 31,
        GL_RENDERBUFFER,
        rb,
    );
    assert_eq!(error(), GL_INVALID_ENUM);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, rb);
    assert_eq!(error(), GL_INVALID_ENUM);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 777);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 999, 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    let t = texture_2d(4, 4);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, t, 0);
    assert_eq!(error(), GL_INVALID_ENUM);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, -1);
    assert_eq!(error(), GL_INVALID_VALUE);
    glFramebufferTexture2D(
        GL_FRAMEBUFFER,
        GL_COLOR_ATTACHMENT0,
        GL_TEXTURE_CUBE_MAP_POSITIVE_X,
        t,
        0,
    );
    assert_eq!(
        error(),
        GL_INVALID_OPERATION,
        "a 2D texture is not a cube map"
    );
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t, 0, 0);
    assert_eq!(error(), GL_INVALID_OPERATION, "layers need a 3D texture");
    // The window's buffers are not draw buffers of an object.
    glDrawBuffer(GL_BACK);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glDrawBuffer(GL_TEXTURE_2D);
    assert_eq!(error(), GL_INVALID_ENUM);
    // Drawing into an incomplete framebuffer.
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(error(), GL_INVALID_FRAMEBUFFER_OPERATION);
    glBegin(GL_POINTS);
    assert_eq!(error(), GL_INVALID_FRAMEBUFFER_OPERATION);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    let mut p = [0u8; 4];
    unsafe { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.as_mut_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_FRAMEBUFFER_OPERATION);
    // Blits: bad mask, filter, LINEAR with depth.
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, 0x8000_0000, GL_NEAREST);
    assert_eq!(error(), GL_INVALID_VALUE);
    glBlitFramebuffer(
        0,
        0,
        1,
        1,
        0,
        0,
        1,
        1,
        GL_COLOR_BUFFER_BIT,
        GL_LINEAR_MIPMAP_LINEAR,
    );
    assert_eq!(error(), GL_INVALID_ENUM);
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_DEPTH_BUFFER_BIT, GL_LINEAR);
    assert_eq!(error(), GL_INVALID_OPERATION);
    // Inside glBegin/glEnd.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBegin(GL_POINTS);
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    assert_eq!(glIsFramebuffer(f), 0);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(integer(GL_FRAMEBUFFER_BINDING), vec![0]);
    glGenerateMipmap(GL_TEXTURE_RECTANGLE_NV_OR_BAD);
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(error(), GL_NO_ERROR);
}

/// Not a target glGenerateMipmap accepts.
const GL_TEXTURE_RECTANGLE_NV_OR_BAD: GLenum = 0x84F5;

#[test]
fn completeness_follows_the_attachments() {
    let _c = Ctx::new(8, 8);
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    let t = texture_2d(8, 8);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    // A level with no image is an incomplete attachment.
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 1);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT
    );
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
    // A colour image at the depth attachment is not depth-renderable.
    let rb = color_rb(8, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT
    );
    let ds = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, ds);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, 8, 8);
    glFramebufferRenderbuffer(
        GL_FRAMEBUFFER,
        GL_DEPTH_STENCIL_ATTACHMENT,
        GL_RENDERBUFFER,
        ds,
    );
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    assert_eq!(integer(GL_DEPTH_BITS), vec![24]);
    assert_eq!(integer(GL_STENCIL_BITS), vec![8]);
    let q = |a: GLenum, p: GLenum| {
        let mut v = -7;
        unsafe { glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, a, p, &mut v) };
        v
    };
    assert_eq!(
        q(GL_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
        GL_RENDERBUFFER as i32
    );
    assert_eq!(
        q(
            GL_DEPTH_STENCIL_ATTACHMENT,
            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME
        ),
        ds as i32
    );
    assert_eq!(
        q(GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE),
        24
    );
    assert_eq!(
        q(
            GL_STENCIL_ATTACHMENT,
            GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE
        ),
        8
    );
    assert_eq!(
        q(GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
        GL_TEXTURE as i32
    );
    assert_eq!(
        q(GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE),
        8
    );
    assert_eq!(
        q(
            GL_COLOR_ATTACHMENT0,
            GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL
        ),
        0
    );
    assert_eq!(
        q(GL_COLOR_ATTACHMENT1, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
        GL_NONE as i32
    );
    assert_eq!(error(), GL_NO_ERROR);
    // ARB_framebuffer_object 6.1.3: with nothing attached, any query but the type and
    // the name is INVALID_OPERATION.
    q(
        GL_COLOR_ATTACHMENT1,
        GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL,
    );
    assert_eq!(error(), GL_INVALID_OPERATION);
    q(GL_COLOR_ATTACHMENT1, GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE);
    assert_eq!(error(), GL_INVALID_OPERATION);
    // A draw or read buffer naming an empty attachment point leaves the object complete
    // (GL 4.1's rule, Mesa's for every context): drawing to it draws nothing, reading
    // colour from it is INVALID_OPERATION.
    glDrawBuffer(GL_COLOR_ATTACHMENT1);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glReadBuffer(GL_COLOR_ATTACHMENT2);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    read(0, 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    // Different sample counts.
    let ms = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, ms);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 8, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE
    );
    // Deleting an attached renderbuffer detaches it from the bound framebuffer.
    unsafe { glDeleteRenderbuffers(1, &ms) };
    assert_eq!(
        q(GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE),
        GL_NONE as i32
    );
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn render_to_texture_then_sample_it() {
    let mut c = Ctx::new(16, 16);
    let t = texture_2d(8, 8);
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    // The viewport stays the window's: set the texture's.
    assert_eq!(integer(GL_VIEWPORT), vec![0, 0, 16, 16]);
    glViewport(0, 0, 8, 8);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 8.0, 0.0, 8.0, -1.0, 1.0);
    clear(0.0, 0.0, 1.0, 1.0);
    glColor3f(1.0, 0.0, 0.0);
    rect(0.0, 0.0, 4.0, 8.0);
    assert_eq!(read(1, 1), [255, 0, 0, 255]);
    assert_eq!(read(6, 1), [0, 0, 255, 255]);
    // Nothing reached the window.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    assert_eq!(c.pixel(1, 1), [0, 0, 0, 0]);
    // Sampling the texture sees what was drawn.
    glViewport(0, 0, 16, 16);
    ortho(&c);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glBindTexture(GL_TEXTURE_2D, t);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0);
    glVertex2f(0.0, 0.0);
    glTexCoord2f(1.0, 0.0);
    glVertex2f(16.0, 0.0);
    glTexCoord2f(1.0, 1.0);
    glVertex2f(16.0, 16.0);
    glTexCoord2f(0.0, 1.0);
    glVertex2f(0.0, 16.0);
    glEnd();
    assert_eq!(c.pixel(2, 8), [255, 0, 0, 255]);
    assert_eq!(c.pixel(12, 8), [0, 0, 255, 255]);
    // And glGetTexImage does too.
    let mut img = vec![0u8; 8 * 8 * 4];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&img[0..4], &[255, 0, 0, 255]);
    assert_eq!(&img[7 * 4..8 * 4], &[0, 0, 255, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn generate_mipmap_after_rendering() {
    let _c = Ctx::new(8, 8);
    let t = texture_2d(8, 8);
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
    clear(0.0, 1.0, 0.0, 1.0);
    glGenerateMipmapEXT(GL_TEXTURE_2D);
    let mut level = [0u8; 4];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            3,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            level.as_mut_ptr().cast(),
        )
    };
    assert_eq!(level, [0, 255, 0, 255]);
    // The 1×1 level is an attachment of its own.
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 3);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    assert_eq!(read(0, 0), [0, 255, 0, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn renderbuffers_with_depth_and_stencil() {
    let _c = Ctx::new(8, 8);
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER_EXT, f);
    let col = color_rb(4, 4);
    let ds = gen_rb();
    glBindRenderbufferEXT(GL_RENDERBUFFER, ds);
    glRenderbufferStorageEXT(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, 4, 4);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, col);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ds);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, ds);
    assert_eq!(
        glCheckFramebufferStatusEXT(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    glViewport(0, 0, 4, 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0);
    glClearDepth(1.0);
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    // A near green square over the left half, then a far red one over everything.
    glColor3f(0.0, 1.0, 0.0);
    glBegin(GL_QUADS);
    glVertex3f(0.0, 0.0, 0.5);
    glVertex3f(2.0, 0.0, 0.5);
    glVertex3f(2.0, 4.0, 0.5);
    glVertex3f(0.0, 4.0, 0.5);
    glEnd();
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    glVertex3f(0.0, 0.0, -0.5);
    glVertex3f(4.0, 0.0, -0.5);
    glVertex3f(4.0, 4.0, -0.5);
    glVertex3f(0.0, 4.0, -0.5);
    glEnd();
    assert_eq!(
        read(1, 1),
        [0, 255, 0, 255],
        "the depth test kept the near square"
    );
    assert_eq!(read(3, 1), [255, 0, 0, 255]);
    // Storage survives rebinding: draw to the window, come back, read.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    assert_eq!(read(1, 1), [0, 255, 0, 255]);
    let mut d = 0f32;
    unsafe {
        glReadPixels(
            1,
            1,
            1,
            1,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            (&mut d as *mut f32).cast(),
        )
    };
    assert!((d - 0.25).abs() < 1e-3, "depth {d}");
    // The accumulation buffer is the window's only.
    glAccum(GL_ACCUM, 1.0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn cube_faces_and_3d_slices_are_attachments() {
    let _c = Ctx::new(8, 8);
    let mut t = [0u32; 2];
    unsafe { glGenTextures(2, t.as_mut_ptr()) };
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[0]);
    for face in 0..6 {
        unsafe {
            glTexImage2D(
                GL_TEXTURE_CUBE_MAP_POSITIVE_X + face,
                0,
                GL_RGB as i32,
                4,
                4,
                0,
                GL_RGB,
                GL_UNSIGNED_BYTE,
                std::ptr::null(),
            )
        };
    }
    glBindTexture(GL_TEXTURE_3D, t[1]);
    unsafe {
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            GL_RGBA as i32,
            4,
            4,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        )
    };
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    glFramebufferTexture2D(
        GL_FRAMEBUFFER,
        GL_COLOR_ATTACHMENT0,
        GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
        t[0],
        0,
    );
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    let mut face = 0;
    unsafe {
        glGetFramebufferAttachmentParameteriv(
            GL_FRAMEBUFFER,
            GL_COLOR_ATTACHMENT0,
            GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE,
            &mut face,
        )
    };
    assert_eq!(face, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y as i32);
    // RGB storage: alpha reads back as 1 once stored.
    clear(1.0, 1.0, 0.0, 0.5);
    glFramebufferTexture3D(
        GL_FRAMEBUFFER,
        GL_COLOR_ATTACHMENT0,
        GL_TEXTURE_3D,
        t[1],
        0,
        2,
    );
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    clear(0.0, 0.0, 1.0, 1.0);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, t[1], 0, 4);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT,
        "slice 4 of a depth-4 texture"
    );
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    let mut img = vec![0u8; 4 * 4 * 4];
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[0]);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&img[..4], &[255, 255, 0, 255]);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&img[..4], &[0, 0, 0, 255], "other faces untouched");
    let mut vol = vec![0u8; 4 * 4 * 4 * 4];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_3D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            vol.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&vol[2 * 64..2 * 64 + 4], &[0, 0, 255, 255], "slice 2");
    assert_eq!(&vol[64..68], &[0, 0, 0, 0], "slice 1 untouched");
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn blit_scales_flips_and_resolves() {
    let mut c = Ctx::new(8, 8);
    let src = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, src);
    let rb = color_rb(2, 2);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    glViewport(0, 0, 2, 2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 2.0, 0.0, 2.0, -1.0, 1.0);
    clear(0.0, 0.0, 1.0, 1.0);
    glColor3f(1.0, 0.0, 0.0);
    rect(0.0, 0.0, 1.0, 1.0);
    // To the window, scaled ×4 with NEAREST.
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, 2, 2, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(c.pixel(3, 3), [255, 0, 0, 255]);
    assert_eq!(c.pixel(4, 3), [0, 0, 255, 255]);
    assert_eq!(c.pixel(7, 7), [0, 0, 255, 255]);
    // Flipped vertically: the red pixel lands at the top left.
    glBlitFramebuffer(0, 0, 2, 2, 0, 8, 8, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(c.pixel(1, 6), [255, 0, 0, 255]);
    assert_eq!(c.pixel(1, 1), [0, 0, 255, 255]);
    // LINEAR blends neighbours in the middle.
    glBlitFramebuffer(0, 0, 2, 2, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    let mid = c.pixel(4, 1);
    assert!(mid[0] > 60 && mid[0] < 200 && mid[2] > 60, "{mid:?}");
    // The scissor cuts the destination.
    clear(0.0, 0.0, 0.0, 0.0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 4, 8);
    glBlitFramebuffer(0, 0, 2, 2, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glDisable(GL_SCISSOR_TEST);
    assert_eq!(c.pixel(6, 6), [0, 0, 0, 0]);
    assert_eq!(c.pixel(2, 6), [0, 0, 255, 255]);
    // Multisample resolve: equal rectangles only.
    let ms_fb = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fb);
    let ms = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, ms);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 2, 2);
    let mut samples = 0;
    unsafe { glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &mut samples) };
    assert!(samples >= 4);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    clear(0.0, 1.0, 0.0, 1.0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, src);
    glBlitFramebuffer(0, 0, 2, 2, 0, 0, 4, 4, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(
        error(),
        GL_INVALID_OPERATION,
        "a multisample source does not scale"
    );
    glBlitFramebuffer(0, 0, 2, 2, 0, 0, 2, 2, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(error(), GL_NO_ERROR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, src);
    assert_eq!(read(0, 0), [0, 255, 0, 255]);
    assert_eq!(read(1, 1), [0, 255, 0, 255]);
    // Blitting into a multisample framebuffer is an error.
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ms_fb);
    glBlitFramebuffer(0, 0, 2, 2, 0, 0, 2, 2, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(error(), GL_INVALID_OPERATION);
    // Reading the window while drawing into an object.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    assert_eq!(read(2, 6), [0, 0, 255, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn copy_tex_image_reads_the_read_framebuffer() {
    let _c = Ctx::new(8, 8);
    clear(1.0, 0.0, 0.0, 1.0);
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    let rb = color_rb(4, 4);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    clear(0.0, 1.0, 0.0, 1.0);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA as GLenum, 0, 0, 4, 4, 0);
    let mut img = vec![0u8; 4 * 4 * 4];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&img[..4], &[0, 255, 0, 255]);
    // From the window while drawing into the object.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA as GLenum, 0, 0, 4, 4, 0);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&img[..4], &[255, 0, 0, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn no_current_context_is_harmless() {
    softgl::osmesa::OSMesaMakeCurrent(
        std::ptr::null_mut(),
        std::ptr::null_mut(),
        GL_UNSIGNED_BYTE,
        0,
        0,
    );
    let mut f = 0;
    unsafe { glGenFramebuffers(1, &mut f) };
    assert_eq!(f, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 1);
    assert_eq!(glCheckFramebufferStatus(GL_FRAMEBUFFER), 0);
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

#[test]
fn multisample_edges_resolve_to_partial_coverage() {
    let _c = Ctx::new(8, 8);
    let ms_fb = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fb);
    let ms = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, ms);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 8, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms);
    assert_eq!(integer(GL_MAX_SAMPLES), vec![4]);
    glViewport(0, 0, 8, 8);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 8.0, 0.0, 8.0, -1.0, 1.0);
    clear(0.0, 0.0, 0.0, 1.0);
    // A white rectangle whose right edge runs through the middle of column 4.
    glColor3f(1.0, 1.0, 1.0);
    rect(0.0, 0.0, 4.5, 8.0);
    // GL_SAMPLE_BUFFERS and GL_SAMPLES are the draw framebuffer's.
    assert_eq!(integer(GL_SAMPLE_BUFFERS), vec![1]);
    assert_eq!(integer(GL_SAMPLES), vec![4]);
    // Reading samples directly is an error; a blit resolves them.
    let mut p = [0u8; 4];
    unsafe { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.as_mut_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_OPERATION);
    let single = gen_fbo();
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, single);
    let rb = color_rb(8, 8);
    glFramebufferRenderbuffer(
        GL_DRAW_FRAMEBUFFER,
        GL_COLOR_ATTACHMENT0,
        GL_RENDERBUFFER,
        rb,
    );
    glBlitFramebuffer(0, 0, 8, 8, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(error(), GL_NO_ERROR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, single);
    assert_eq!(read(3, 3), [255, 255, 255, 255]);
    assert_eq!(read(5, 3), [0, 0, 0, 255]);
    let edge = read(4, 3);
    assert!(
        edge[0] > 64 && edge[0] < 192,
        "half the samples covered: {edge:?}"
    );
    assert_eq!(integer(GL_SAMPLE_BUFFERS), vec![0]);
    assert_eq!(integer(GL_SAMPLES), vec![0]);
    // Between multisample objects of equal samples, an equal-sized rectangle copies
    // the samples as they are (GL 3.2, Mesa); another size is an error.
    let ms2_fb = gen_fbo();
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ms2_fb);
    let ms2 = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, ms2);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 8, 8);
    glFramebufferRenderbuffer(
        GL_DRAW_FRAMEBUFFER,
        GL_COLOR_ATTACHMENT0,
        GL_RENDERBUFFER,
        ms2,
    );
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fb);
    glBlitFramebuffer(0, 0, 8, 8, 0, 0, 4, 4, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glBlitFramebuffer(0, 0, 8, 8, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(error(), GL_NO_ERROR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms2_fb);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, single);
    glBlitFramebuffer(0, 0, 8, 8, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, single);
    assert_eq!(read(4, 3), edge, "the copied samples resolve alike");
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn packed_depth_stencil_textures_are_depth_attachments() {
    let _c = Ctx::new(8, 8);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    // DEPTH_STENCIL data needs UNSIGNED_INT_24_8, which needs DEPTH_STENCIL.
    let tex = |ifmt: GLenum, format: GLenum, type_: GLenum, data: *const u32| unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            ifmt as i32,
            2,
            2,
            0,
            format,
            type_,
            data.cast(),
        )
    };
    tex(
        GL_DEPTH24_STENCIL8,
        GL_DEPTH_STENCIL,
        GL_FLOAT,
        std::ptr::null(),
    );
    assert_eq!(error(), GL_INVALID_ENUM);
    tex(
        GL_DEPTH24_STENCIL8,
        GL_DEPTH_COMPONENT,
        GL_UNSIGNED_INT_24_8,
        std::ptr::null(),
    );
    assert_eq!(error(), GL_INVALID_OPERATION);
    tex(
        GL_RGBA8,
        GL_DEPTH_STENCIL,
        GL_UNSIGNED_INT_24_8,
        std::ptr::null(),
    );
    assert_eq!(error(), GL_INVALID_OPERATION);
    // Depth 0.5 in the upper 24 bits, stencil 0x55 in the lower 8.
    let half = (0x7f_ffff_u32 << 8) | 0x55;
    let data = [half; 4];
    tex(
        GL_DEPTH24_STENCIL8,
        GL_DEPTH_STENCIL,
        GL_UNSIGNED_INT_24_8,
        data.as_ptr(),
    );
    assert_eq!(error(), GL_NO_ERROR);
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, t, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    let mut d = 0f32;
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            (&mut d as *mut f32).cast(),
        )
    };
    assert!((d - 0.5).abs() < 1e-4, "{d}");
    // A depth-only pass into the texture, then the texture holds it.
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    let mut z = [0f32; 4];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            z.as_mut_ptr().cast(),
        )
    };
    assert!((z[3] - 0.25).abs() < 1e-4, "{z:?}");
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn odd_sequences_do_not_crash() {
    let _c = Ctx::new(8, 8);
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    let t = texture_2d(4, 4);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
    clear(1.0, 0.0, 0.0, 1.0);
    // Deleting the attached texture detaches it from the bound framebuffer.
    unsafe { glDeleteTextures(1, &t) };
    let mut ty = -1;
    unsafe {
        glGetFramebufferAttachmentParameteriv(
            GL_FRAMEBUFFER,
            GL_COLOR_ATTACHMENT0,
            GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE,
            &mut ty,
        )
    };
    assert_eq!(ty, GL_NONE as i32);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    );
    // Respecifying an attached image while bound: the new image is drawn into.
    let t = texture_2d(4, 4);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
    clear(0.0, 1.0, 0.0, 1.0);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA8 as i32,
            2,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        )
    };
    clear(0.0, 0.0, 1.0, 1.0);
    assert_eq!(read(1, 1), [0, 0, 255, 255]);
    // Extreme blit rectangles and a renderbuffer too large to allocate.
    glBlitFramebuffer(
        i32::MIN,
        i32::MIN,
        i32::MAX,
        i32::MAX,
        i32::MAX,
        i32::MIN,
        i32::MIN,
        i32::MAX,
        GL_COLOR_BUFFER_BIT,
        GL_LINEAR,
    );
    let rb = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 4096, 4096);
    assert_eq!(error(), GL_OUT_OF_MEMORY);
    // Rebinding, deleting what is bound, drawing in between.
    for _ in 0..3 {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        clear(0.5, 0.5, 0.5, 1.0);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, f);
        clear(0.0, 0.0, 1.0, 1.0);
    }
    unsafe { glDeleteFramebuffers(1, &f) };
    clear(0.0, 0.0, 0.0, 0.0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn read_pixels_packs_depth_and_stencil() {
    let _c = Ctx::new(4, 4);
    glClearDepth(0.5);
    glClearStencil(0x5a);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    let mut v = [0u32; 2];
    unsafe {
        glReadPixels(
            0,
            0,
            2,
            1,
            GL_DEPTH_STENCIL,
            GL_UNSIGNED_INT_24_8,
            v.as_mut_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(v[1] & 0xff, 0x5a);
    assert!(((v[1] >> 8) as i64 - 0x80_0000).abs() <= 1, "{:x}", v[1]);
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_DEPTH_STENCIL,
            GL_FLOAT,
            v.as_mut_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_INT_24_8,
            v.as_mut_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_OPERATION);
    // An object with depth but no stencil has nothing to pack.
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    let d = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, d);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 4, 4);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    unsafe {
        glReadPixels(
            0,
            0,
            1,
            1,
            GL_DEPTH_STENCIL,
            GL_UNSIGNED_INT_24_8,
            v.as_mut_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_OPERATION);
}

#[test]
fn copy_pixels_reads_the_read_framebuffer() {
    let mut c = Ctx::new(8, 8);
    clear(1.0, 0.0, 0.0, 1.0);
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    let rb = color_rb(8, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    clear(0.0, 0.0, 1.0, 1.0);
    ortho(&c);
    // Window → object: the red window pixels land in the object.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glRasterPos2i(4, 4);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, f);
    assert_eq!(read(4, 4), [255, 0, 0, 255]);
    assert_eq!(read(1, 1), [0, 0, 255, 255]);
    // Object → window.
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glRasterPos2i(6, 6);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    assert_eq!(c.pixel(6, 6), [0, 0, 255, 255]);
    assert_eq!(c.pixel(1, 1), [255, 0, 0, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

// ---- EXT_packed_depth_stencil: every path that carries depth and stencil together ----

/// Depth `d` (0–1) in the upper 24 bits, stencil `s` below.
fn packed(d: f64, s: u8) -> u32 {
    ((d * 16777215.0).round() as u32) << 8 | s as u32
}

fn tex_ds(w: i32, h: i32, data: Option<&[u32]>) -> u32 {
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    let p = data.map_or(std::ptr::null(), |d| d.as_ptr().cast());
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH24_STENCIL8 as i32,
            w,
            h,
            0,
            GL_DEPTH_STENCIL,
            GL_UNSIGNED_INT_24_8,
            p,
        )
    };
    t
}

fn get_tex_ds(n: usize) -> Vec<u32> {
    let mut v = vec![0u32; n];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_STENCIL,
            GL_UNSIGNED_INT_24_8,
            v.as_mut_ptr().cast(),
        )
    };
    v
}

fn read_ds(x: i32, y: i32, w: i32, h: i32) -> Vec<u32> {
    let mut v = vec![0u32; (w * h) as usize];
    unsafe {
        glReadPixels(
            x,
            y,
            w,
            h,
            GL_DEPTH_STENCIL,
            GL_UNSIGNED_INT_24_8,
            v.as_mut_ptr().cast(),
        )
    };
    v
}

fn near(a: u32, b: u32) -> bool {
    a & 0xff == b & 0xff && ((a >> 8) as i64 - (b >> 8) as i64).abs() <= 1
}

#[test]
fn extensions_claim_arb_fbo_and_packed_depth_stencil() {
    let _c = Ctx::new(4, 4);
    // SAFETY: GL_EXTENSIONS is a static NUL-terminated string.
    let ext = unsafe { std::ffi::CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) };
    let ext = ext.to_str().unwrap();
    for name in [
        "GL_ARB_framebuffer_object",
        "GL_EXT_packed_depth_stencil",
        "GL_ARB_multisample",
    ] {
        assert!(ext.split(' ').any(|e| e == name), "{name} missing");
    }
    assert_eq!(integer(GL_MAX_SAMPLES), vec![4]);
}

#[test]
fn depth_stencil_textures_keep_their_stencil() {
    let mut c = Ctx::new(4, 4);
    let data: Vec<u32> = (0..4)
        .map(|i| packed(0.25 * i as f64, 0x50 + i as u8))
        .collect();
    let t = tex_ds(2, 2, Some(&data));
    assert_eq!(error(), GL_NO_ERROR);
    let mut bits = 0;
    unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, &mut bits) };
    assert_eq!(bits, 8);
    let back = get_tex_ds(4);
    for (a, b) in back.iter().zip(&data) {
        assert!(near(*a, *b), "{a:x} vs {b:x}");
    }
    // Only a depth/stencil image has stencil to give.
    let rgba = texture_2d(2, 2);
    glBindTexture(GL_TEXTURE_2D, rgba);
    get_tex_ds(4);
    assert_eq!(error(), GL_INVALID_OPERATION);
    let mut depth = 0;
    unsafe { glGenTextures(1, &mut depth) };
    glBindTexture(GL_TEXTURE_2D, depth);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT24 as i32,
            2,
            2,
            0,
            GL_DEPTH_STENCIL,
            GL_UNSIGNED_INT_24_8,
            data.as_ptr().cast(),
        )
    };
    assert_eq!(
        error(),
        GL_NO_ERROR,
        "depth textures take depth/stencil data"
    );
    get_tex_ds(4);
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, &mut bits) };
    assert_eq!(bits, 0);
    // TexSubImage with DEPTH_STENCIL data replaces both; DEPTH_COMPONENT data keeps the
    // stencil.
    glBindTexture(GL_TEXTURE_2D, t);
    let one = [packed(1.0, 0x99)];
    unsafe {
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            1,
            1,
            1,
            1,
            GL_DEPTH_STENCIL,
            GL_UNSIGNED_INT_24_8,
            one.as_ptr().cast(),
        )
    };
    let z = [0.5f32];
    unsafe {
        glTexSubImage2D(
            GL_TEXTURE_2D,
            0,
            0,
            0,
            1,
            1,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            z.as_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    let back = get_tex_ds(4);
    assert!(near(back[3], one[0]), "{:x}", back[3]);
    assert!(near(back[0], packed(0.5, 0x50)), "{:x}", back[0]);

    // Attached at DEPTH_STENCIL_ATTACHMENT, the texture's stencil drives the test.
    let t = tex_ds(4, 4, Some(&[packed(0.5, 7); 16]));
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    let rb = color_rb(4, 4);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    glFramebufferTexture2D(
        GL_FRAMEBUFFER,
        GL_DEPTH_STENCIL_ATTACHMENT,
        GL_TEXTURE_2D,
        t,
        0,
    );
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    let mut sb = 0;
    unsafe {
        glGetFramebufferAttachmentParameteriv(
            GL_FRAMEBUFFER,
            GL_STENCIL_ATTACHMENT,
            GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE,
            &mut sb,
        )
    };
    assert_eq!(sb, 8);
    assert_eq!(integer(GL_STENCIL_BITS), vec![8]);
    clear(0.0, 0.0, 0.0, 1.0);
    ortho(&c);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 7, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColor3f(0.0, 1.0, 0.0);
    rect(0.0, 0.0, 2.0, 4.0);
    glDisable(GL_STENCIL_TEST);
    assert_eq!(read(1, 1), [0, 255, 0, 255]);
    glStencilFunc(GL_EQUAL, 9, 0xff);
    glEnable(GL_STENCIL_TEST);
    rect(2.0, 0.0, 4.0, 4.0);
    glDisable(GL_STENCIL_TEST);
    assert_eq!(read(3, 1), [0, 0, 0, 255], "stencil 7 fails EQUAL 9");
    // What the stencil test wrote is in the texture once it is looked at.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    let back = get_tex_ds(16);
    assert_eq!(back[0] & 0xff, 8, "INCR where drawn");
    assert_eq!(back[3] & 0xff, 7);
    // The same texture at the STENCIL attachment alone is a stencil buffer too.
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    glFramebufferTexture2D(
        GL_FRAMEBUFFER,
        GL_DEPTH_STENCIL_ATTACHMENT,
        GL_TEXTURE_2D,
        0,
        0,
    );
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_TEXTURE_2D, t, 0);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    glClearStencil(0x33);
    glClear(GL_STENCIL_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    let back = get_tex_ds(16);
    assert!(near(back[5], packed(0.5, 0x33)), "{:x}", back[5]);
    // A depth-only texture is no stencil attachment.
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    glFramebufferTexture2D(
        GL_FRAMEBUFFER,
        GL_STENCIL_ATTACHMENT,
        GL_TEXTURE_2D,
        depth,
        0,
    );
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT
    );
    glClear(GL_STENCIL_BUFFER_BIT);
    assert_eq!(error(), GL_INVALID_FRAMEBUFFER_OPERATION);
    let _ = c.pixel(0, 0);
}

#[test]
fn draw_and_copy_pixels_carry_depth_and_stencil() {
    let mut c = Ctx::new(8, 8);
    ortho(&c);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    let src: Vec<u32> = (0..4)
        .map(|i| packed(0.125 * (i + 1) as f64, 0x10 * (i + 1) as u8))
        .collect();
    let draw = |x: i32, y: i32, data: &[u32]| {
        glRasterPos2i(x, y);
        unsafe {
            glDrawPixels(
                2,
                2,
                GL_DEPTH_STENCIL,
                GL_UNSIGNED_INT_24_8,
                data.as_ptr().cast(),
            )
        };
    };
    // The depth test is ignored: these depths are written though LESS fails nowhere…
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    draw(1, 1, &src);
    assert_eq!(error(), GL_NO_ERROR);
    let got = read_ds(1, 1, 2, 2);
    for (a, b) in got.iter().zip(&src) {
        assert!(near(*a, *b), "{a:x} vs {b:x}");
    }
    // …the stencil write mask applies, and the depth mask.
    glStencilMask(0x0f);
    glDepthMask(0);
    draw(1, 1, &[packed(0.0, 0xff); 4]);
    glStencilMask(0xff);
    glDepthMask(1);
    let got = read_ds(1, 1, 1, 1);
    assert!(near(got[0], packed(0.125, 0x1f)), "{:x}", got[0]);
    let src: Vec<u32> = src.iter().map(|&p| p | 0x0f).collect();
    // The scissor applies.
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 5, 8);
    draw(4, 4, &[packed(0.75, 0x42); 4]);
    glDisable(GL_SCISSOR_TEST);
    assert!(near(read_ds(4, 4, 1, 1)[0], packed(0.75, 0x42)));
    assert!(near(read_ds(5, 4, 1, 1)[0], packed(1.0, 0)));
    // Stencil index arithmetic applies to the stencil of each pair.
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    draw(6, 6, &[packed(0.5, 0x20); 4]);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    assert!(near(read_ds(6, 6, 1, 1)[0], packed(0.5, 0x21)));
    // CopyPixels(DEPTH_STENCIL) copies both.
    glRasterPos2i(5, 0);
    glCopyPixels(1, 1, 2, 2, GL_DEPTH_STENCIL);
    assert_eq!(error(), GL_NO_ERROR);
    let got = read_ds(5, 0, 2, 2);
    assert!(near(got[1], src[1]), "{:x}", got[1]);
    assert!(near(got[2], src[2]), "{:x}", got[2]);
    glDisable(GL_DEPTH_TEST);

    // Bad input.
    let d = [0u32; 4];
    unsafe { glDrawPixels(1, 1, GL_DEPTH_STENCIL, GL_FLOAT, d.as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe {
        glDrawPixels(
            1,
            1,
            GL_DEPTH_COMPONENT,
            GL_UNSIGNED_INT_24_8,
            d.as_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_DEPTH_STENCIL + 1);
    assert_eq!(error(), GL_INVALID_ENUM);
    // An object with depth but no stencil: DEPTH_STENCIL pixels need both.
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    let rb = color_rb(8, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    let z = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, z);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 8, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, z);
    glRasterPos2i(0, 0);
    unsafe {
        glDrawPixels(
            1,
            1,
            GL_DEPTH_STENCIL,
            GL_UNSIGNED_INT_24_8,
            d.as_ptr().cast(),
        )
    };
    assert_eq!(error(), GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, GL_DEPTH_STENCIL);
    assert_eq!(error(), GL_INVALID_OPERATION);
    // CopyTexImage of a DEPTH_STENCIL format needs a stencil buffer to copy from.
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 0, 0, 2, 2, 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 0, 0, 2, 2, 0);
    assert_eq!(error(), GL_NO_ERROR, "depth alone is there");
    // From the window (depth and stencil): the texture gets both.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8, 1, 1, 2, 2, 0);
    assert_eq!(error(), GL_NO_ERROR);
    let got = get_tex_ds(4);
    assert!(near(got[0], packed(0.125, 0x1f)), "{:x}", got[0]);
    assert!(near(got[3], src[3]), "{:x}", got[3]);
    let _ = c.pixel(0, 0);
}

#[test]
fn pixel_rectangles_land_alike_in_multisample_objects() {
    let mut c = Ctx::new(8, 8);
    ortho(&c);
    // One single-sample and one multisample object, drawn alike, compared after the
    // resolve: raster positions, DrawPixels and Bitmap scale with the samples.
    let target = |samples: i32| {
        let f = gen_fbo();
        glBindFramebuffer(GL_FRAMEBUFFER, f);
        let rb = gen_rb();
        glBindRenderbuffer(GL_RENDERBUFFER, rb);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, 8, 8);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
        clear(0.0, 0.0, 0.0, 1.0);
        let red = [[255u8, 0, 0, 255]; 4];
        glRasterPos2i(1, 1);
        unsafe { glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, red.as_ptr().cast()) };
        glColor3f(0.0, 1.0, 0.0);
        glRasterPos2i(5, 5);
        let bits = [0b1010_0000u8, 0b0100_0000];
        unsafe { glBitmap(3, 2, 0.0, 0.0, 0.0, 0.0, bits.as_ptr()) };
        f
    };
    let single = target(0);
    let multi = target(4);
    let resolved = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, resolved);
    let rb = color_rb(8, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, multi);
    glBlitFramebuffer(0, 0, 8, 8, 0, 0, 8, 8, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    assert_eq!(error(), GL_NO_ERROR);
    let pixels = |f: u32| {
        glBindFramebuffer(GL_FRAMEBUFFER, f);
        (0..64).map(|i| read(i % 8, i / 8)).collect::<Vec<_>>()
    };
    let (a, b) = (pixels(single), pixels(resolved));
    assert_eq!(a[8 + 1], [255, 0, 0, 255]);
    assert_eq!(a[5 * 8 + 5], [0, 255, 0, 255]);
    assert_eq!(a, b);
    let _ = c.pixel(0, 0);
}

/// A framebuffer object with a 4-sample colour renderbuffer of w×h, bound for drawing
/// with a pixel-aligned orthographic projection.
fn multisample_fbo(w: i32, h: i32) -> u32 {
    let fb = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    let rb = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
    fb
}

/// Resolve the multisample `src` into a new single-sample object and read it all.
fn resolve(src: u32, w: i32, h: i32) -> Vec<u8> {
    let single = gen_fbo();
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, single);
    let rb = color_rb(w, h);
    glFramebufferRenderbuffer(
        GL_DRAW_FRAMEBUFFER,
        GL_COLOR_ATTACHMENT0,
        GL_RENDERBUFFER,
        rb,
    );
    glBindFramebuffer(GL_READ_FRAMEBUFFER, src);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, single);
    let img = read_all(w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, src);
    img
}

fn read_all(w: i32, h: i32) -> Vec<u8> {
    let mut img = vec![0u8; (w * h * 4) as usize];
    unsafe {
        glReadPixels(
            0,
            0,
            w,
            h,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_mut_ptr().cast(),
        )
    };
    img
}

#[test]
fn multisample_coverage_operations_keep_a_share_of_the_samples() {
    let _c = Ctx::new(4, 4);
    let fb = multisample_fbo(4, 4);
    // A half-transparent white square over opaque black, drawn with `enables` on.
    let draw = |enables: &[GLenum]| {
        clear(0.0, 0.0, 0.0, 1.0);
        for &e in enables {
            glEnable(e);
        }
        glColor4f(1.0, 1.0, 1.0, 0.5);
        rect(0.0, 0.0, 4.0, 4.0);
        for &e in enables {
            glDisable(e);
        }
        let img = resolve(fb, 4, 4);
        assert!(img.chunks(4).all(|p| p == &img[..4]), "every pixel alike");
        [img[0], img[1], img[2], img[3]]
    };
    // Nothing on: every sample white with alpha 0.5.
    assert_eq!(draw(&[]), [255, 255, 255, 128]);
    // Alpha 0.5 covers 2 of the 4 samples: half white, half the black background.
    let p = draw(&[GL_SAMPLE_ALPHA_TO_COVERAGE]);
    assert!((127..=128).contains(&p[0]), "alpha to coverage: {p:?}");
    assert!(
        (191..=192).contains(&p[3]),
        "alpha 0.5 and 1 averaged: {p:?}"
    );
    // SAMPLE_COVERAGE 0.25 inverted keeps 3 of 4 samples.
    glSampleCoverage(0.25, GL_TRUE as GLboolean);
    let p = draw(&[GL_SAMPLE_COVERAGE]);
    assert!((191..=192).contains(&p[0]), "coverage 0.25 inverted: {p:?}");
    // ANDed with alpha to coverage's first 2 samples: 1 of 4.
    let p = draw(&[GL_SAMPLE_COVERAGE, GL_SAMPLE_ALPHA_TO_COVERAGE]);
    assert!((63..=64).contains(&p[0]), "both masks: {p:?}");
    glSampleCoverage(0.25, GL_FALSE as GLboolean);
    let p = draw(&[GL_SAMPLE_COVERAGE]);
    assert!((63..=64).contains(&p[0]), "coverage 0.25: {p:?}");
    glSampleCoverage(1.0, GL_FALSE as GLboolean);
    // Alpha to one: every sample kept, alpha 1.
    assert_eq!(draw(&[GL_SAMPLE_ALPHA_TO_ONE]), [255; 4]);
    // Alpha to one after alpha to coverage: the coverage comes from alpha 0.5.
    let p = draw(&[GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE]);
    assert!((127..=128).contains(&p[0]) && p[3] == 255, "{p:?}");
    // MULTISAMPLE off: the coverage operations do not run (spec 4.1.3).
    glDisable(GL_MULTISAMPLE);
    assert_eq!(draw(&[GL_SAMPLE_ALPHA_TO_COVERAGE]), [255, 255, 255, 128]);
    glEnable(GL_MULTISAMPLE);
    assert_eq!(error(), GL_NO_ERROR);
    // A single-sample framebuffer has no samples to drop.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, 4, 4);
    clear(0.0, 0.0, 0.0, 1.0);
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glSampleCoverage(0.0, GL_FALSE as GLboolean);
    glEnable(GL_SAMPLE_COVERAGE);
    rect(0.0, 0.0, 4.0, 4.0);
    assert_eq!(read(1, 1), [255, 255, 255, 128]);
}

/// Triangles on a multisample object: coverage at the 4× rotated grid's sample
/// positions (x offsets 0.375, 0.875, 0.125, 0.625 of a pixel; y 0.125, 0.375, 0.625,
/// 0.875), not a regular 2 × 2 grid's (0.25, 0.75 on each axis).
#[test]
fn multisample_triangles_cover_the_rotated_grid() {
    let _c = Ctx::new(8, 8);
    let fb = multisample_fbo(8, 8);
    glColor3f(1.0, 1.0, 1.0);
    let red_at = |img: &[u8], x: i32, y: i32| img[((y * 8 + x) * 4) as usize];
    // Right edge at x = 4.3: column 4 keeps only the sample at 0.125 (a regular grid
    // would keep two, at 0.25).
    clear(0.0, 0.0, 0.0, 1.0);
    rect(0.0, 0.0, 4.3, 8.0);
    let img = resolve(fb, 8, 8);
    assert_eq!(
        (0..6).map(|x| red_at(&img, x, 3)).collect::<Vec<_>>(),
        [255, 255, 255, 255, 64, 0]
    );
    // Top edge at y = 2.7: row 2 keeps the samples at 0.125, 0.375 and 0.625.
    clear(0.0, 0.0, 0.0, 1.0);
    rect(0.0, 0.0, 8.0, 2.7);
    let img = resolve(fb, 8, 8);
    assert_eq!(
        (0..4).map(|y| red_at(&img, 5, y)).collect::<Vec<_>>(),
        [255, 255, 191, 0]
    );
    // Left edge at x = 5.8: column 5 keeps the sample at 0.875 alone.
    clear(0.0, 0.0, 0.0, 1.0);
    rect(5.8, 0.0, 8.0, 8.0);
    let img = resolve(fb, 8, 8);
    assert_eq!(
        (4..8).map(|x| red_at(&img, x, 6)).collect::<Vec<_>>(),
        [0, 64, 255, 255]
    );
    assert_eq!(error(), GL_NO_ERROR);
}

/// A triangle's colour, texturing included, is computed once a pixel at its centre and
/// written to the samples it covers: a texture of 2 × 2 texels a pixel, NEAREST,
/// resolves in the covered pixels to the single-sample image (the texel at the centre),
/// where shading every sample would average four texels.
#[test]
fn multisample_triangles_shade_once_a_pixel() {
    let (w, h) = (8, 8);
    let _c = Ctx::new(w, h);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    let texels: Vec<[u8; 4]> = (0..256)
        .map(|i| {
            [
                (i % 16 * 16) as u8,
                (i / 16 * 16) as u8,
                ((i * 37) % 256) as u8,
                255,
            ]
        })
        .collect();
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA8 as i32,
            16,
            16,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        )
    };
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    let scene = || {
        clear(0.0, 0.0, 0.0, 1.0);
        glBegin(GL_QUADS);
        glTexCoord2f(0.0, 0.0);
        glVertex2f(0.0, 0.0);
        glTexCoord2f(1.0, 0.0);
        glVertex2f(8.0, 0.0);
        glTexCoord2f(1.0, 1.0);
        glVertex2f(8.0, 8.0);
        glTexCoord2f(0.0, 1.0);
        glVertex2f(0.0, 8.0);
        glEnd();
    };
    let fb = multisample_fbo(w, h);
    scene();
    let multi = resolve(fb, w, h);
    let single = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, single);
    let rb = color_rb(w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    scene();
    let want = read_all(w, h);
    assert_eq!(
        &want[..4],
        &texels[16 + 1][..],
        "pixel (0, 0): texel (1, 1)"
    );
    assert_eq!(multi, want);
    glDisable(GL_TEXTURE_2D);
    assert_eq!(error(), GL_NO_ERROR);
}

/// Depth is interpolated and tested at each sample: where a red quad sloping in depth
/// passes through a white one at x = 4.5, pixel 4 keeps white in its two samples left
/// of the crossing and red in the two right of it.
#[test]
fn multisample_depth_is_tested_per_sample() {
    let (w, h) = (8, 8);
    let _c = Ctx::new(w, h);
    let fb = multisample_fbo(w, h);
    let depth = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1.0, 1.0, 1.0);
    rect(0.0, 0.0, 8.0, 8.0);
    // z from −0.9 at x = 0 to 0.9 at x = 9: in front of z = 0 right of x = 4.5.
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    glVertex3f(0.0, 0.0, -0.9);
    glVertex3f(9.0, 0.0, 0.9);
    glVertex3f(9.0, 8.0, 0.9);
    glVertex3f(0.0, 8.0, -0.9);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    let img = resolve(fb, w, h);
    let px = |x: i32| {
        let i = ((3 * w + x) * 4) as usize;
        [img[i], img[i + 1], img[i + 2]]
    };
    assert_eq!(
        (px(3), px(4), px(5)),
        ([255, 255, 255], [255, 128, 128], [255, 0, 0])
    );
    assert_eq!(error(), GL_NO_ERROR);
}

/// A multisampled fan of overlapping, depth-tested, smooth triangles resolves to the
/// same bytes with 1, 2 or 5 rasterizer threads.
#[test]
fn multisample_images_are_identical_for_any_thread_count() {
    let (w, h) = (150, 140);
    let render = |threads: usize| {
        let _c = Ctx::new(w, h);
        softgl::context::with_current((), |ctx| ctx.raster.threads = threads);
        let fb = multisample_fbo(w, h);
        let depth = gen_rb();
        glBindRenderbuffer(GL_RENDERBUFFER, depth);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH24_STENCIL8, w, h);
        glFramebufferRenderbuffer(
            GL_FRAMEBUFFER,
            GL_DEPTH_STENCIL_ATTACHMENT,
            GL_RENDERBUFFER,
            depth,
        );
        glClearColor(0.1, 0.2, 0.3, 1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glBegin(GL_TRIANGLES);
        for i in 0..300 {
            let f = i as f32;
            glColor3f((f * 0.37).fract(), (f * 0.11).fract(), (f * 0.73).fract());
            glVertex3f(
                (f * 7.3) % 150.0,
                (f * 3.1) % 140.0,
                (f * 0.13).fract() - 0.5,
            );
            glVertex3f(
                (f * 13.7) % 150.0,
                (f * 5.9) % 140.0,
                (f * 0.29).fract() - 0.5,
            );
            glVertex3f(
                (f * 2.9) % 150.0,
                (f * 11.3) % 140.0,
                (f * 0.41).fract() - 0.5,
            );
        }
        glEnd();
        glDisable(GL_DEPTH_TEST);
        let img = resolve(fb, w, h);
        assert_eq!(error(), GL_NO_ERROR);
        img
    };
    let one = render(1);
    assert!(
        one.chunks(4).any(|p| p[..3] != [26, 51, 77]),
        "drew something"
    );
    assert_eq!(one, render(2));
    assert_eq!(one, render(5));
}

/// Slanted edges, an interpolated colour, a point, a thin and a wide line and a
/// bitmap: what MULTISAMPLE off must draw as a single-sample framebuffer does.
fn slanted_scene() {
    clear(0.0, 0.0, 0.2, 1.0);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0);
    glVertex2f(1.3, 2.1);
    glColor3f(0.0, 1.0, 0.0);
    glVertex2f(29.7, 9.35);
    glColor3f(0.0, 0.0, 1.0);
    glVertex2f(11.2, 30.6);
    glEnd();
    glColor3f(1.0, 1.0, 0.0);
    glPointSize(3.0);
    glBegin(GL_POINTS);
    glVertex2f(25.3, 25.6);
    glVertex2f(4.5, 28.5);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(2.2, 31.0);
    glVertex2f(30.6, 18.3);
    glEnd();
    glLineWidth(3.0);
    glBegin(GL_LINES);
    glVertex2f(18.0, 1.2);
    glVertex2f(31.0, 14.7);
    glEnd();
    glLineWidth(1.0);
    glPointSize(1.0);
    glColor3f(1.0, 1.0, 1.0);
    glRasterPos2f(20.0, 27.0);
    // Three rows of 8 bits, each padded to GL_UNPACK_ALIGNMENT's 4 bytes.
    let bits = [
        0b1010_0101u8,
        0,
        0,
        0,
        0b0101_1010,
        0,
        0,
        0,
        0b1111_0000,
        0,
        0,
        0,
    ];
    unsafe { glBitmap(8, 3, 0.0, 0.0, 0.0, 0.0, bits.as_ptr()) };
}

#[test]
fn multisample_disabled_draws_as_single_sample() {
    let (w, h) = (32, 32);
    let _c = Ctx::new(w, h);
    let fb = multisample_fbo(w, h);
    slanted_scene();
    let smooth = resolve(fb, w, h);
    glDisable(GL_MULTISAMPLE);
    slanted_scene();
    let hard = resolve(fb, w, h);
    glEnable(GL_MULTISAMPLE);
    // The same scene into a single-sample object.
    let single = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, single);
    let rb = color_rb(w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    slanted_scene();
    let want = read_all(w, h);
    assert_eq!(error(), GL_NO_ERROR);
    let differ = |a: &[u8], b: &[u8]| a.chunks(4).zip(b.chunks(4)).filter(|(p, q)| p != q).count();
    let first = hard.chunks(4).zip(want.chunks(4)).position(|(p, q)| p != q);
    let at = first.map(|i| (i as i32 % w, i as i32 / w));
    assert_eq!(
        first, None,
        "MULTISAMPLE off draws single-sample; differs at {at:?}"
    );
    assert!(
        differ(&smooth, &want) > 20,
        "MULTISAMPLE on softens the edges ({} pixels differ)",
        differ(&smooth, &want)
    );
}

#[test]
fn multisample_points_are_discs_and_lines_rectangles() {
    let (w, h) = (16, 16);
    let _c = Ctx::new(w, h);
    let fb = multisample_fbo(w, h);
    // A point of size 6 at a pixel corner and a 3-wide line from x = 9 to 15 along
    // y = 4, with and without antialiasing (spec 3.3.3, 3.4.4: it does not matter).
    let scene = |smooth: bool| {
        clear(0.0, 0.0, 0.0, 1.0);
        if smooth {
            glEnable(GL_POINT_SMOOTH);
            glEnable(GL_LINE_SMOOTH);
        }
        glColor3f(1.0, 1.0, 1.0);
        glPointSize(6.0);
        glBegin(GL_POINTS);
        glVertex2f(5.0, 9.0);
        glEnd();
        glLineWidth(3.0);
        glBegin(GL_LINES);
        glVertex2f(9.0, 4.0);
        glVertex2f(15.0, 4.0);
        glEnd();
        glDisable(GL_POINT_SMOOTH);
        glDisable(GL_LINE_SMOOTH);
        resolve(fb, w, h)
    };
    let img = scene(false);
    let red = |x: i32, y: i32| img[((y * w + x) * 4) as usize];
    // The disc of radius 3 around (5, 9): the centre pixels full, the corner pixels of
    // the bounding square hold no sample inside it, the pixels the edge crosses some.
    assert_eq!((red(4, 8), red(5, 9), red(3, 10)), (255, 255, 255));
    assert_eq!((red(2, 6), red(7, 11), red(2, 11)), (0, 0, 0));
    assert!(
        (1..255).contains(&red(3, 6)),
        "an edge pixel: {}",
        red(3, 6)
    );
    // The rectangle y in [2.5, 5.5], x in [9, 15]: rows 2 and 5 half covered.
    assert_eq!(
        (red(9, 3), red(14, 4), red(15, 4), red(8, 4)),
        (255, 255, 0, 0)
    );
    assert_eq!((red(11, 2), red(11, 5), red(11, 1)), (128, 128, 0));
    assert_eq!(scene(true), img, "antialiasing changes nothing");
    // A stippled line keeps the unit-length pieces its pattern keeps.
    clear(0.0, 0.0, 0.0, 1.0);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0b0101);
    glLineWidth(1.0);
    glBegin(GL_LINES);
    glVertex2f(0.0, 12.5);
    glVertex2f(4.0, 12.5);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    let img = resolve(fb, w, h);
    let row: Vec<u8> = (0..5).map(|x| img[((12 * w + x) * 4) as usize]).collect();
    assert_eq!(row, [255, 0, 255, 0, 0]);
    assert_eq!(error(), GL_NO_ERROR);
}

/// A depth-only framebuffer object — the shadow-map pattern, and piglit's
/// fbo-pbo-readpixels-small and depth-stencil-blit — is complete although its draw and read
/// buffers name COLOR_ATTACHMENT0, which has no image: depth is drawn and read back
/// (here into a pixel pack buffer), colour writes go nowhere.
#[test]
fn depth_only_objects_are_complete() {
    let _c = Ctx::new(8, 8);
    let f = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    let d = gen_rb();
    glBindRenderbuffer(GL_RENDERBUFFER, d);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, 4, 4);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d);
    assert_eq!(integer(GL_DRAW_BUFFER), vec![GL_COLOR_ATTACHMENT0 as i32]);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    glViewport(0, 0, 4, 4);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1.0, 0.0, 0.0);
    // z = 0 in NDC: depth 0.5 over the left half.
    rect(-1.0, -1.0, 0.0, 1.0);
    assert_eq!(error(), GL_NO_ERROR);
    let mut pbo = 0;
    // SAFETY: one name.
    unsafe { softgl::ffi::buffers::glGenBuffers(1, &mut pbo) };
    softgl::ffi::buffers::glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB, pbo);
    softgl::ffi::buffers::glBufferData(
        GL_PIXEL_PACK_BUFFER_ARB,
        64,
        std::ptr::null(),
        GL_STREAM_READ,
    );
    // SAFETY: offset 0 into the bound pack buffer, 4×4 floats fit.
    unsafe {
        glReadPixels(
            0,
            0,
            4,
            1,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    let mut z = [0f32; 4];
    softgl::ffi::buffers::glGetBufferSubData(
        GL_PIXEL_PACK_BUFFER_ARB,
        0,
        16,
        z.as_mut_ptr().cast(),
    );
    softgl::ffi::buffers::glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB, 0);
    assert!(
        (z[0] - 0.5).abs() < 1e-6 && (z[1] - 0.5).abs() < 1e-6,
        "{z:?}"
    );
    assert_eq!(z[2..], [1.0, 1.0]);
    // Colour reads have no image to read.
    read(0, 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

/// A colour attachment of a format without some channels keeps them as reading the image
/// gives them, however fragments are written (as on Mesa's drivers; piglit's
/// fbo-blending/alphatest/colormask-formats): RGB's alpha stays 1 (so DST_ALPHA blends
/// with 1), RG's blue 0, an intensity image is drawn as red alone.
#[test]
fn attachments_keep_only_their_formats_channels() {
    let _c = Ctx::new(8, 8);
    for (internal, cleared, drawn) in [
        (GL_RGB8, [51, 102, 153, 255], [255, 128, 0, 255]),
        (GL_RG8, [51, 102, 0, 255], [255, 128, 0, 255]),
        (GL_INTENSITY8, [51, 0, 0, 255], [255, 0, 0, 255]),
        (GL_ALPHA8, [0, 0, 0, 204], [0, 0, 0, 128]),
    ] {
        let mut t = 0;
        // SAFETY: one name; a 4×4 image of no data.
        unsafe {
            glGenTextures(1, &mut t);
            glBindTexture(GL_TEXTURE_2D, t);
            glTexImage2D(
                GL_TEXTURE_2D,
                0,
                internal as i32,
                4,
                4,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                std::ptr::null(),
            );
        }
        let f = gen_fbo();
        glBindFramebuffer(GL_FRAMEBUFFER, f);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
        assert_eq!(
            glCheckFramebufferStatus(GL_FRAMEBUFFER),
            GL_FRAMEBUFFER_COMPLETE
        );
        glViewport(0, 0, 4, 4);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0);
        clear(0.2, 0.4, 0.6, 0.8);
        assert_eq!(read(1, 1), cleared, "cleared {internal:#x}");
        // DST_ALPHA: the source weighted by the stored alpha (1 where there is none).
        glEnable(GL_BLEND);
        glBlendFunc(GL_DST_ALPHA, GL_ZERO);
        glColor4f(1.0, 0.5, 0.0, 0.5);
        rect(0.0, 0.0, 4.0, 4.0);
        glDisable(GL_BLEND);
        let want = if internal == GL_ALPHA8 {
            // 0.5 × 0.8 of alpha.
            [0, 0, 0, 102]
        } else {
            drawn
        };
        assert_eq!(read(1, 1), want, "blended {internal:#x}");
        glColor4f(1.0, 0.5, 0.0, 0.5);
        rect(0.0, 0.0, 4.0, 4.0);
        assert_eq!(read(1, 1), drawn, "drawn {internal:#x}");
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    assert_eq!(error(), GL_NO_ERROR);
}

/// OSMesaMakeCurrent writes the window to the caller's buffer (the buffer is the
/// window's colour buffer), but not again while framebuffer objects have been drawn to
/// and the window has not: MuJoCo makes its context current every frame and draws only
/// into objects, and a rewrite of an unchanged window cost it a whole-buffer conversion
/// a frame. What the caller wrote into its buffer meanwhile stays, as with Mesa, until
/// the window is drawn again.
#[test]
fn make_current_writes_the_window_only_when_it_changed() {
    use softgl::osmesa::*;
    let mut c = Ctx::new(8, 8);
    let remake = |c: &mut Ctx| {
        assert_eq!(
            OSMesaMakeCurrent(c.ctx, c.buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8),
            1
        );
    };
    clear(1.0, 0.0, 0.0, 1.0);
    remake(&mut c);
    assert_eq!(
        &c.buf[..4],
        &[255, 0, 0, 255],
        "the window's clear reaches the buffer"
    );
    // Drawn to the window, then an object bound: the window is written once more.
    clear(1.0, 0.0, 1.0, 1.0);
    let fb = gen_fbo();
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    let rb = color_rb(8, 8);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    remake(&mut c);
    assert_eq!(&c.buf[..4], &[255, 0, 255, 255]);
    // Then only the object is drawn to; mark the caller's buffer.
    clear(0.0, 1.0, 0.0, 1.0);
    c.buf[..4].copy_from_slice(&[1, 2, 3, 4]);
    remake(&mut c);
    assert_eq!(
        &c.buf[..4],
        &[1, 2, 3, 4],
        "an unchanged window is not written again"
    );
    assert_eq!(
        read(0, 0),
        [0, 255, 0, 255],
        "the object holds its own drawing"
    );
    // Back on the window: drawing there reaches the buffer at the next present.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    clear(0.0, 0.0, 1.0, 1.0);
    remake(&mut c);
    assert_eq!(&c.buf[..4], &[0, 0, 255, 255]);
    // Binding an object after drawing to the window still presents that drawing.
    clear(1.0, 1.0, 0.0, 1.0);
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    remake(&mut c);
    assert_eq!(&c.buf[..4], &[255, 255, 0, 255]);
    // A different buffer is written at its first present (glFinish here).
    let mut other = vec![0u8; 8 * 8 * 4];
    assert_eq!(
        OSMesaMakeCurrent(c.ctx, other.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8),
        1
    );
    glFinish();
    assert_eq!(&other[..4], &[255, 255, 0, 255]);
    remake(&mut c);
    assert_eq!(error(), GL_NO_ERROR);
}
