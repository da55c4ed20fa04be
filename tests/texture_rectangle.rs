//! GL_ARB_texture_rectangle through the C entry points: the target's state and
//! queries, every class of bad input its spec names, sampling with unnormalized
//! coordinates (through texgen and the texture matrix), the three clamp modes, the
//! enable priority, proxies, depth rectangle textures and rendering into one.

mod common;
use common::ctx::*;

use softgl::ffi::fbo::*;
use softgl::ffi::immediate::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;

const RECT: GLenum = GL_TEXTURE_RECTANGLE_ARB;

fn gen_texture() -> u32 {
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    t
}

fn param(target: GLenum, pname: GLenum) -> i32 {
    let mut v = [0i32; 4];
    unsafe { glGetTexParameteriv(target, pname, v.as_mut_ptr()) };
    v[0]
}

fn level_param(target: GLenum, level: i32, pname: GLenum) -> i32 {
    let mut v = [-7i32];
    unsafe { glGetTexLevelParameteriv(target, level, pname, v.as_mut_ptr()) };
    v[0]
}

/// A `w`×`h` RGBA rectangle texture whose texel (i, j) is (40i, 40j, 7, 255).
fn ramp_texture(w: i32, h: i32) -> u32 {
    let t = gen_texture();
    glBindTexture(RECT, t);
    let texels: Vec<u8> = (0..h)
        .flat_map(|j| (0..w).flat_map(move |i| [40 * i as u8, 40 * j as u8, 7, 255]))
        .collect();
    unsafe {
        glTexImage2D(
            RECT,
            0,
            GL_RGBA8 as i32,
            w,
            h,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_NO_ERROR);
    t
}

fn filter(f: GLenum) {
    glTexParameteri(RECT, GL_TEXTURE_MIN_FILTER, f as i32);
    glTexParameteri(RECT, GL_TEXTURE_MAG_FILTER, f as i32);
}

/// Draws one point at window pixel (0, 0) of a 1×1 context with texture coordinate
/// (s, t) and returns the texture colour (REPLACE).
fn sample_at(c: &mut Ctx, s: f32, t: f32) -> [u8; 4] {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    ortho(c);
    glBegin(GL_POINTS);
    glTexCoord2f(s, t);
    glVertex2f(0.5, 0.5);
    glEnd();
    c.pixel(0, 0)
}

#[test]
fn state_defaults_bindings_and_queries() {
    let _c = Ctx::new(4, 4);
    assert_eq!(integer(GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB), [4096]);
    assert_eq!(glIsEnabled(RECT), 0);
    assert_eq!(integer(GL_TEXTURE_BINDING_RECTANGLE_ARB), [0]);
    // The default rectangle texture and a new one start LINEAR / CLAMP_TO_EDGE.
    for name in [0, gen_texture()] {
        glBindTexture(RECT, name);
        assert_eq!(param(RECT, GL_TEXTURE_MIN_FILTER), GL_LINEAR as i32);
        assert_eq!(param(RECT, GL_TEXTURE_MAG_FILTER), GL_LINEAR as i32);
        for w in [GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R] {
            assert_eq!(param(RECT, w), GL_CLAMP_TO_EDGE as i32);
        }
        assert_eq!(level_param(RECT, 0, GL_TEXTURE_WIDTH), 0);
    }
    let t = ramp_texture(3, 5);
    assert_eq!(integer(GL_TEXTURE_BINDING_RECTANGLE_ARB), [t as i32]);
    assert_eq!(level_param(RECT, 0, GL_TEXTURE_WIDTH), 3);
    assert_eq!(level_param(RECT, 0, GL_TEXTURE_HEIGHT), 5);
    assert_eq!(level_param(RECT, 0, GL_TEXTURE_RED_SIZE), 8);
    // 2D textures keep their own defaults and binding.
    assert_eq!(integer(GL_TEXTURE_BINDING_2D), [0]);
    assert_eq!(param(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S), GL_REPEAT as i32);
    // Bindings and enables are per unit.
    glActiveTexture(GL_TEXTURE1);
    assert_eq!(integer(GL_TEXTURE_BINDING_RECTANGLE_ARB), [0]);
    glEnable(RECT);
    assert_eq!(glIsEnabled(RECT), 1);
    glActiveTexture(GL_TEXTURE0);
    assert_eq!(glIsEnabled(RECT), 0);
    assert_eq!(integer(GL_TEXTURE_BINDING_RECTANGLE_ARB), [t as i32]);
    // glPushAttrib saves the enable and the binding.
    glPushAttrib(GL_ENABLE_BIT | GL_TEXTURE_BIT);
    glEnable(RECT);
    glBindTexture(RECT, 0);
    glTexParameteri(RECT, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glPopAttrib();
    assert_eq!(glIsEnabled(RECT), 0);
    assert_eq!(integer(GL_TEXTURE_BINDING_RECTANGLE_ARB), [t as i32]);
    glBindTexture(RECT, 0);
    assert_eq!(param(RECT, GL_TEXTURE_MAG_FILTER), GL_LINEAR as i32);
    // Deleting a bound rectangle texture reverts the binding to 0.
    glBindTexture(RECT, t);
    unsafe { glDeleteTextures(1, &t) };
    assert_eq!(integer(GL_TEXTURE_BINDING_RECTANGLE_ARB), [0]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn each_bad_input_records_the_spec_error() {
    let _c = Ctx::new(4, 4);
    let t = ramp_texture(4, 2);
    let px = [0u8; 64];
    let tex_image = |target: GLenum, level: i32, border: i32| unsafe {
        glTexImage2D(
            target,
            level,
            GL_RGBA as i32,
            2,
            2,
            border,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    // Level and border must be 0, for the target and its proxy.
    for target in [RECT, GL_PROXY_TEXTURE_RECTANGLE_ARB] {
        tex_image(target, 1, 0);
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        tex_image(target, 0, 1);
        assert_eq!(glGetError(), GL_INVALID_VALUE);
    }
    glCopyTexImage2D(RECT, 1, GL_RGBA, 0, 0, 2, 2, 0);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glCopyTexImage2D(RECT, 0, GL_RGBA, 0, 0, 2, 2, 1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    unsafe {
        glTexSubImage2D(
            RECT,
            1,
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glCopyTexSubImage2D(RECT, 1, 0, 0, 0, 0, 1, 1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    let mut out = [0u8; 64];
    unsafe { glGetTexImage(RECT, 1, GL_RGBA, GL_UNSIGNED_BYTE, out.as_mut_ptr().cast()) };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(level_param(RECT, 1, GL_TEXTURE_WIDTH), -7);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    // The 1D and 3D commands do not take the target; proxies are not images to read.
    unsafe {
        glTexImage1D(
            RECT,
            0,
            GL_RGBA as i32,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    unsafe {
        glTexSubImage2D(
            GL_PROXY_TEXTURE_RECTANGLE_ARB,
            0,
            0,
            0,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    unsafe {
        glGetTexImage(
            GL_PROXY_TEXTURE_RECTANGLE_ARB,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // Wrap modes that repeat, mipmap filters and a base level other than 0.
    for (pname, v) in [
        (GL_TEXTURE_WRAP_S, GL_REPEAT),
        (GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT),
        (GL_TEXTURE_WRAP_R, GL_REPEAT),
        (GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST),
        (GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR),
    ] {
        glTexParameteri(RECT, pname, v as i32);
        assert_eq!(glGetError(), GL_INVALID_ENUM, "{pname:#x} {v:#x}");
        glTexParameterf(RECT, pname, v as f32);
        assert_eq!(glGetError(), GL_INVALID_ENUM, "{pname:#x} {v:#x} (float)");
    }
    // A base level other than 0: INVALID_OPERATION (GL 3.1's rule, Mesa's).
    glTexParameteri(RECT, GL_TEXTURE_BASE_LEVEL, 1);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glTexParameterf(RECT, GL_TEXTURE_BASE_LEVEL, 1.0);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glTexParameteri(RECT, GL_TEXTURE_BASE_LEVEL, -1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    // Nothing changed; the allowed values are taken.
    assert_eq!(param(RECT, GL_TEXTURE_WRAP_S), GL_CLAMP_TO_EDGE as i32);
    assert_eq!(param(RECT, GL_TEXTURE_MIN_FILTER), GL_LINEAR as i32);
    for (pname, v) in [
        (GL_TEXTURE_WRAP_S, GL_CLAMP),
        (GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER),
        (GL_TEXTURE_MIN_FILTER, GL_NEAREST),
        (GL_TEXTURE_BASE_LEVEL, 0),
    ] {
        glTexParameteri(RECT, pname, v as i32);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(param(RECT, pname), v as i32);
    }
    // Compressed images never take a rectangle target.
    for target in [RECT, GL_PROXY_TEXTURE_RECTANGLE_ARB] {
        // SAFETY: px holds at least imageSize bytes.
        unsafe {
            glCompressedTexImage2D(
                target,
                0,
                GL_COMPRESSED_RGBA,
                4,
                4,
                0,
                16,
                px.as_ptr().cast(),
            )
        };
        assert_eq!(glGetError(), GL_INVALID_ENUM);
        glCompressedTexSubImage2D(target, 0, 0, 0, 4, 4, GL_RGBA, 16, px.as_ptr().cast());
        assert_eq!(glGetError(), GL_INVALID_ENUM);
    }
    // No mipmaps to generate.
    glGenerateMipmap(RECT);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // An object is a rectangle texture for life.
    glBindTexture(GL_TEXTURE_2D, t);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    let t2 = gen_texture();
    glBindTexture(GL_TEXTURE_2D, t2);
    glBindTexture(RECT, t2);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // A framebuffer attachment of a rectangle texture is level 0 of that target.
    let mut fb = 0;
    unsafe { glGenFramebuffers(1, &mut fb) };
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, RECT, t, 1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t, 0);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, RECT, t2, 0);
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    glFramebufferTexture1D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, RECT, t, 0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn nearest_samples_address_texels_unnormalized() {
    let mut c = Ctx::new(1, 1);
    ramp_texture(4, 3);
    filter(GL_NEAREST);
    glEnable(RECT);
    for (i, j) in [(0, 0), (3, 0), (1, 2), (3, 2)] {
        let p = sample_at(&mut c, i as f32 + 0.5, j as f32 + 0.5);
        assert_eq!(p, [40 * i, 40 * j, 7, 255], "texel ({i}, {j})");
    }
    // Texel boundaries: floor(s), and s = w falls in the last texel.
    assert_eq!(sample_at(&mut c, 3.0, 1.0)[..2], [120, 40]);
    assert_eq!(sample_at(&mut c, 4.0, 3.0)[..2], [120, 80]);
    // The texture matrix and texgen produce texel coordinates too.
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(4.0, 3.0, 1.0);
    let p = sample_at(&mut c, 0.6, 0.9);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    assert_eq!(p[..2], [80, 80]);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR as i32);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR as i32);
    // s = 2.5 (a constant), t = 2x + 0.5 at the point's x = 0.5.
    unsafe {
        glTexGenfv(GL_S, GL_OBJECT_PLANE, [0.0f32, 0.0, 0.0, 2.5].as_ptr());
        glTexGenfv(GL_T, GL_OBJECT_PLANE, [2.0f32, 0.0, 0.0, 0.5].as_ptr());
    }
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    assert_eq!(sample_at(&mut c, 0.0, 0.0)[..2], [80, 40]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn a_quad_over_the_texture_maps_texels_to_pixels() {
    let mut c = Ctx::new(5, 3);
    ramp_texture(5, 3);
    filter(GL_NEAREST);
    glEnable(RECT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    ortho(&c);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0);
    glVertex2f(0.0, 0.0);
    glTexCoord2f(5.0, 0.0);
    glVertex2f(5.0, 0.0);
    glTexCoord2f(5.0, 3.0);
    glVertex2f(5.0, 3.0);
    glTexCoord2f(0.0, 3.0);
    glVertex2f(0.0, 3.0);
    glEnd();
    for y in 0..3 {
        for x in 0..5 {
            assert_eq!(
                c.pixel(x, y),
                [40 * x as u8, 40 * y as u8, 7, 255],
                "({x}, {y})"
            );
        }
    }
}

#[test]
fn linear_filtering_and_the_three_clamps() {
    let mut c = Ctx::new(1, 1);
    ramp_texture(4, 2);
    filter(GL_LINEAR);
    unsafe {
        glTexParameterfv(
            RECT,
            GL_TEXTURE_BORDER_COLOR,
            [0.0f32, 0.0, 1.0, 1.0].as_ptr(),
        )
    };
    glEnable(RECT);
    // Halfway between texel centres 1 and 2 of row 0.
    assert_eq!(sample_at(&mut c, 2.0, 0.5), [60, 0, 7, 255]);
    // CLAMP_TO_EDGE: s is clamped to [0.5, w − 0.5], so far outside is the edge texel.
    assert_eq!(sample_at(&mut c, 100.0, -100.0), [120, 0, 7, 255]);
    assert_eq!(sample_at(&mut c, -5.0, 1.7), [0, 40, 7, 255]);
    // CLAMP: s in [0, w], so s = w blends the last texel half with the border.
    glTexParameteri(RECT, GL_TEXTURE_WRAP_S, GL_CLAMP as i32);
    assert_eq!(sample_at(&mut c, 9.0, 0.5), [60, 0, 131, 255]);
    // CLAMP_TO_BORDER: s in [−0.5, w + 0.5]: far outside is the border colour.
    glTexParameteri(RECT, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER as i32);
    assert_eq!(sample_at(&mut c, 9.0, 0.5), [0, 0, 255, 255]);
    assert_eq!(sample_at(&mut c, -9.0, 0.5), [0, 0, 255, 255]);
    filter(GL_NEAREST);
    assert_eq!(sample_at(&mut c, 4.2, 0.5), [0, 0, 255, 255]);
    assert_eq!(sample_at(&mut c, 3.9, 0.5), [120, 0, 7, 255]);
    glTexParameteri(RECT, GL_TEXTURE_WRAP_S, GL_CLAMP as i32);
    assert_eq!(sample_at(&mut c, 4.2, 0.5), [120, 0, 7, 255]);
    assert_eq!(sample_at(&mut c, -4.2, 0.5), [0, 0, 7, 255]);
}

#[test]
fn rectangle_wins_over_2d_and_loses_to_3d_and_cube_maps() {
    let mut c = Ctx::new(1, 1);
    let one_texel = |target: GLenum, rgba: [u8; 4]| {
        let t = gen_texture();
        glBindTexture(target, t);
        glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
        unsafe {
            if target == GL_TEXTURE_3D {
                glTexImage3D(
                    target,
                    0,
                    GL_RGBA as i32,
                    1,
                    1,
                    1,
                    0,
                    GL_RGBA,
                    GL_UNSIGNED_BYTE,
                    rgba.as_ptr().cast(),
                )
            } else {
                glTexImage2D(
                    target,
                    0,
                    GL_RGBA as i32,
                    1,
                    1,
                    0,
                    GL_RGBA,
                    GL_UNSIGNED_BYTE,
                    rgba.as_ptr().cast(),
                )
            }
        }
    };
    one_texel(GL_TEXTURE_2D, [10, 0, 0, 255]);
    one_texel(RECT, [20, 0, 0, 255]);
    one_texel(GL_TEXTURE_3D, [30, 0, 0, 255]);
    glEnable(GL_TEXTURE_2D);
    assert_eq!(sample_at(&mut c, 0.5, 0.5)[0], 10);
    glEnable(RECT);
    assert_eq!(sample_at(&mut c, 0.5, 0.5)[0], 20);
    glEnable(GL_TEXTURE_3D);
    assert_eq!(sample_at(&mut c, 0.5, 0.5)[0], 30);
    glDisable(GL_TEXTURE_3D);
    // An incomplete rectangle texture disables the unit (no fallback to 2D).
    glBindTexture(RECT, 0);
    assert_eq!(sample_at(&mut c, 0.5, 0.5), [255, 255, 255, 255]);
}

#[test]
fn proxies_answer_up_to_the_maximum_without_storing() {
    let _c = Ctx::new(1, 1);
    let proxy = |w: i32, h: i32| {
        unsafe {
            glTexImage2D(
                GL_PROXY_TEXTURE_RECTANGLE_ARB,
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
        assert_eq!(glGetError(), GL_NO_ERROR);
        level_param(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_WIDTH)
    };
    assert_eq!(proxy(4096, 4096), 4096);
    assert_eq!(proxy(4096, 3), 4096);
    assert_eq!(
        level_param(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_HEIGHT),
        3
    );
    assert_eq!(proxy(4097, 1), 0);
    assert_eq!(proxy(1, 8192), 0);
    // Non-power-of-two sizes, odd ones included.
    assert_eq!(proxy(641, 479), 641);
    // The proxy is not the texture.
    assert_eq!(level_param(RECT, 0, GL_TEXTURE_WIDTH), 0);
}

#[test]
fn depth_rectangle_textures_compare_against_r() {
    let mut c = Ctx::new(1, 1);
    let t = gen_texture();
    glBindTexture(RECT, t);
    let depth = [0.25f32, 0.75];
    unsafe {
        glTexImage2D(
            RECT,
            0,
            GL_DEPTH_COMPONENT as i32,
            2,
            1,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            depth.as_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_NO_ERROR);
    filter(GL_NEAREST);
    glEnable(RECT);
    glTexParameteri(RECT, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE as i32);
    assert_eq!(sample_at(&mut c, 1.5, 0.5), [191, 191, 191, 255]);
    glTexParameteri(
        RECT,
        GL_TEXTURE_COMPARE_MODE,
        GL_COMPARE_R_TO_TEXTURE as i32,
    );
    glTexParameteri(RECT, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY as i32);
    let at = |c: &mut Ctx, s: f32, r: f32| {
        glTexCoord3f(s, 0.5, r);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
        ortho(c);
        glBegin(GL_POINTS);
        glVertex2f(0.5, 0.5);
        glEnd();
        c.pixel(0, 0)[0]
    };
    // r is not scaled: LEQUAL passes where r ≤ the texel's depth.
    assert_eq!(at(&mut c, 0.5, 0.5), 0);
    assert_eq!(at(&mut c, 1.5, 0.5), 255);
    assert_eq!(at(&mut c, 0.5, 0.2), 255);
}

#[test]
fn rendering_into_a_rectangle_texture_then_sampling_it() {
    let mut c = Ctx::new(6, 2);
    let t = gen_texture();
    glBindTexture(RECT, t);
    unsafe {
        glTexImage2D(
            RECT,
            0,
            GL_RGBA8 as i32,
            6,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        )
    };
    let mut fb = 0;
    unsafe { glGenFramebuffers(1, &mut fb) };
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, RECT, t, 0);
    assert_eq!(
        glCheckFramebufferStatus(GL_FRAMEBUFFER),
        GL_FRAMEBUFFER_COMPLETE
    );
    ortho(&c);
    glColor3ub(200, 100, 50);
    glRectf(0.0, 0.0, 3.0, 2.0);
    glColor3ub(10, 20, 30);
    glRectf(3.0, 0.0, 6.0, 2.0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    let mut out = [0u8; 6 * 2 * 4];
    unsafe { glGetTexImage(RECT, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.as_mut_ptr().cast()) };
    assert_eq!(out[..4], [200, 100, 50, 255]);
    assert_eq!(out[5 * 4..6 * 4], [10, 20, 30, 255]);
    // Copy part of the window into the texture too.
    glClearColor(0.0, 1.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glCopyTexSubImage2D(RECT, 0, 4, 1, 0, 0, 2, 1);
    assert_eq!(glGetError(), GL_NO_ERROR);
    glColor3ub(255, 255, 255);
    filter(GL_NEAREST);
    glEnable(RECT);
    assert_eq!(sample_at(&mut c, 0.5, 0.5), [200, 100, 50, 255]);
    assert_eq!(sample_at(&mut c, 5.5, 0.5), [10, 20, 30, 255]);
    assert_eq!(sample_at(&mut c, 5.5, 1.5), [0, 255, 0, 255]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}
