//! Texturing beyond the core, through the C entry points: 3D and cube-map targets,
//! copies from the framebuffer, glGetTexImage, multitexture, GL_COMBINE, and the
//! compressed-texture commands answering that no compressed format is supported.

mod common;
use common::ctx::*;

use softgl::ffi::immediate::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;

fn nearest(target: GLenum) {
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
}

#[test]
fn a_3d_texture_samples_the_slice_r_selects() {
    let mut c = Ctx::new(4, 4);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_3D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // 2×2×4 texels; slice k is grey 60·k + 10.
    let texels: Vec<u8> = (0..4u8).flat_map(|k| [60 * k + 10; 4]).collect();
    unsafe {
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            GL_LUMINANCE as i32,
            2,
            2,
            4,
            0,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        )
    };
    nearest(GL_TEXTURE_3D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_3D);
    assert_eq!(glIsEnabled(GL_TEXTURE_3D), 1);
    for k in 0..4 {
        glTexCoord3f(0.5, 0.5, (k as f32 + 0.5) / 4.0);
        ortho(&c);
        glRectf(0.0, 0.0, 4.0, 4.0);
        assert_eq!(c.pixel(1, 1)[0], 60 * k + 10, "slice {k}");
    }
    let mut d = [0i32];
    unsafe { glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, d.as_mut_ptr()) };
    assert_eq!(d[0], 4);
    // Sub-image into slice 2, and the 3D proxy.
    unsafe {
        glTexSubImage3D(
            GL_TEXTURE_3D,
            0,
            0,
            0,
            2,
            2,
            2,
            1,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            [255u8; 4].as_ptr().cast(),
        );
        glTexImage3D(
            GL_PROXY_TEXTURE_3D,
            0,
            GL_RGBA as i32,
            2048,
            2048,
            2048,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        );
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, d.as_mut_ptr());
    }
    assert_eq!(d[0], 0, "a proxy too big for MAX_3D_TEXTURE_SIZE answers 0");
    glTexCoord3f(0.5, 0.5, 2.5 / 4.0);
    glRectf(0.0, 0.0, 4.0, 4.0);
    assert_eq!(c.pixel(1, 1)[0], 255);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn the_major_axis_picks_the_cube_face() {
    let mut c = Ctx::new(4, 4);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_CUBE_MAP, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for f in 0..6u32 {
        let v = [40 * f as u8 + 20; 4];
        unsafe {
            glTexImage2D(
                GL_TEXTURE_CUBE_MAP_POSITIVE_X + f,
                0,
                GL_LUMINANCE as i32,
                2,
                2,
                0,
                GL_LUMINANCE,
                GL_UNSIGNED_BYTE,
                v.as_ptr().cast(),
            )
        };
    }
    nearest(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_CUBE_MAP);
    ortho(&c);
    // The lecture's example: r = (−0.2, 0.5, −0.84) selects −Z (face 5).
    for (dir, face) in [
        ([-0.2f32, 0.5, -0.84], 5u8),
        ([0.9, 0.1, -0.2], 0),
        ([-0.9, 0.1, -0.2], 1),
        ([0.1, 0.7, 0.2], 2),
        ([0.1, -0.7, 0.2], 3),
        ([0.1, 0.2, 0.6], 4),
    ] {
        glTexCoord3f(dir[0], dir[1], dir[2]);
        glRectf(0.0, 0.0, 4.0, 4.0);
        assert_eq!(c.pixel(2, 2)[0], 40 * face + 20, "direction {dir:?}");
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
}

#[test]
fn copy_tex_image_reads_the_framebuffer_and_get_tex_image_returns_it() {
    let mut c = Ctx::new(8, 8);
    ortho(&c);
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1.0, 0.0, 0.0);
    glRectf(0.0, 0.0, 2.0, 2.0);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    assert_eq!(glGetError(), GL_NO_ERROR);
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
    assert_eq!(&img[0..4], &[255, 0, 0, 255]);
    assert_eq!(&img[(3 * 4 + 3) * 4..], &[0, 0, 255, 255]);
    // A sub-copy, and the depth buffer into a depth texture.
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 0, 0, 1, 1);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_mut_ptr().cast(),
        )
    };
    assert_eq!(
        &img[(2 * 4 + 2) * 4..(2 * 4 + 2) * 4 + 4],
        &[255, 0, 0, 255]
    );
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 2, 2, 0);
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
    assert_eq!(z, [1.0; 4]);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // Bad input.
    glCopyTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 3, 4, 0);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 0, 0, 4, 4);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            -1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_mut_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    unsafe {
        glGetTexImage(
            GL_PROXY_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            img.as_mut_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // Colour from a depth texture is a mismatch, with or without memory to write to.
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            std::ptr::null_mut(),
        )
    };
    assert_eq!(glGetError(), GL_NO_ERROR);
    // Copy from outside the framebuffer: no crash; the spec leaves the texels undefined.
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -100, 1 << 20, 8, 8, 0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let _ = c.pixel(0, 0);
}

#[test]
fn units_take_their_own_coordinates_and_combine() {
    let mut c = Ctx::new(4, 4);
    assert_eq!(integer(GL_MAX_TEXTURE_UNITS), vec![4]);
    let mut t = [0u32; 2];
    unsafe { glGenTextures(2, t.as_mut_ptr()) };
    // Unit 0: a 2×1 texture, black | white. Unit 1: constant grey 128.
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_LUMINANCE as i32,
            2,
            1,
            0,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            [0u8, 255].as_ptr().cast(),
        )
    };
    nearest(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glActiveTexture(GL_TEXTURE1);
    assert_eq!(integer(GL_ACTIVE_TEXTURE), vec![GL_TEXTURE1 as i32]);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_LUMINANCE as i32,
            1,
            1,
            0,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            [128u8].as_ptr().cast(),
        )
    };
    nearest(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_2D);
    // Unit 1: ADD of previous and texture, with the crossbar reading unit 0 as arg2.
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_CONSTANT as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_TEXTURE0 as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_COLOR as i32);
    unsafe {
        glTexEnvfv(
            GL_TEXTURE_ENV,
            GL_TEXTURE_ENV_COLOR,
            [1.0f32, 0.0, 0.0, 1.0].as_ptr(),
        )
    };
    let mut v = [0i32];
    unsafe { glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE2_RGB, v.as_mut_ptr()) };
    assert_eq!(v[0] as u32, GL_TEXTURE0);
    ortho(&c);
    glBegin(GL_QUADS);
    for (x, s) in [(0.0f32, 0.0f32), (4.0, 1.0), (4.0, 1.0), (0.0, 0.0)]
        .into_iter()
        .zip([0.0f32, 0.0, 4.0, 4.0])
        .map(|((x, s), y)| ((x, y), s))
    {
        glMultiTexCoord2f(GL_TEXTURE0, s, 0.5);
        glMultiTexCoord2f(GL_TEXTURE1, 0.5, 0.5);
        glVertex2f(x.0, x.1);
    }
    glEnd();
    // Left: unit 0 black → the constant red; right: white → unit 1's grey.
    assert_eq!(c.pixel(0, 2), [255, 0, 0, 255]);
    assert_eq!(c.pixel(3, 2), [128, 128, 128, 255]);
    // Errors: units that do not exist.
    glActiveTexture(GL_TEXTURE0 + 4);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glMultiTexCoord2f(GL_TEXTURE0 + 4, 0.0, 0.0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, (GL_TEXTURE0 + 7) as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, 3);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

#[test]
fn no_compressed_format_is_supported() {
    let _c = Ctx::new(4, 4);
    assert_eq!(integer(GL_NUM_COMPRESSED_TEXTURE_FORMATS), vec![0]);
    let data = [0u8; 16];
    glCompressedTexImage2D(
        GL_TEXTURE_2D,
        0,
        GL_COMPRESSED_RGB,
        4,
        4,
        0,
        16,
        data.as_ptr().cast(),
    );
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glCompressedTexImage2D(
        GL_TEXTURE_2D,
        0,
        GL_COMPRESSED_RGB,
        4,
        4,
        0,
        -1,
        data.as_ptr().cast(),
    );
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glCompressedTexImage1D(
        GL_TEXTURE_2D,
        0,
        GL_COMPRESSED_RGB,
        4,
        0,
        16,
        data.as_ptr().cast(),
    );
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, std::ptr::null_mut());
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    // A generic compressed internal format with glTexImage is stored uncompressed.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_COMPRESSED_RGB as i32,
            1,
            1,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            data.as_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut v = [7i32];
    unsafe { glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, v.as_mut_ptr()) };
    assert_eq!(v[0], 0);
}

#[test]
fn texgen_state_planes_and_errors() {
    let _c = Ctx::new(4, 4);
    let mut v = [0f32; 4];
    unsafe { glGetTexGenfv(GL_S, GL_OBJECT_PLANE, v.as_mut_ptr()) };
    assert_eq!(v, [1.0, 0.0, 0.0, 0.0]);
    unsafe { glGetTexGenfv(GL_T, GL_EYE_PLANE, v.as_mut_ptr()) };
    assert_eq!(v, [0.0, 1.0, 0.0, 0.0]);
    let mut m = [0i32];
    unsafe { glGetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, m.as_mut_ptr()) };
    assert_eq!(m[0] as u32, GL_EYE_LINEAR);
    // An eye plane is transformed by the inverse modelview in force when it is given.
    glTranslatef(0.0, 2.0, 0.0);
    unsafe { glTexGenfv(GL_S, GL_EYE_PLANE, [0.0f32, 1.0, 0.0, 0.0].as_ptr()) };
    unsafe { glGetTexGenfv(GL_S, GL_EYE_PLANE, v.as_mut_ptr()) };
    assert_eq!(v, [0.0, 1.0, 0.0, -2.0]);
    glEnable(GL_TEXTURE_GEN_R);
    assert_eq!(glIsEnabled(GL_TEXTURE_GEN_R), 1);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // Bad input: the sphere map for r, the reflection map for q, planes by scalar.
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexGenf(GL_S, GL_OBJECT_PLANE, 1.0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexGeni(0x1234, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    unsafe { glTexGenfv(GL_S, GL_EYE_PLANE, std::ptr::null()) };
    assert_eq!(glGetError(), GL_NO_ERROR);
    unsafe { glGetTexGenfv(GL_S, 0x1234, v.as_mut_ptr()) };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

#[test]
fn object_linear_texgen_replaces_the_current_coordinate() {
    let mut c = Ctx::new(8, 1);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_1D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let ramp: Vec<u8> = (0..8).map(|i| i * 32).collect();
    unsafe {
        glTexImage1D(
            GL_TEXTURE_1D,
            0,
            GL_LUMINANCE as i32,
            8,
            0,
            GL_LUMINANCE,
            GL_UNSIGNED_BYTE,
            ramp.as_ptr().cast(),
        )
    };
    nearest(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_1D);
    // s = x / 8 in object space: texel i at pixel i.
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR as i32);
    unsafe { glTexGenfv(GL_S, GL_OBJECT_PLANE, [0.125f32, 0.0, 0.0, 0.0].as_ptr()) };
    glEnable(GL_TEXTURE_GEN_S);
    ortho(&c);
    glTexCoord1f(0.9);
    glRectf(0.0, 0.0, 8.0, 1.0);
    for i in 0..8 {
        assert_eq!(c.pixel(i, 0)[0], i as u8 * 32, "pixel {i}");
    }
}

#[test]
fn glu_builds_3d_mipmaps() {
    use softgl::glu::{gluBuild3DMipmapLevels, gluBuild3DMipmaps};
    let _c = Ctx::new(4, 4);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_3D, t);
    // 8×4×2 RGB, then its levels down to 1×1×1.
    let vol: Vec<u8> = (0..8 * 4 * 2 * 3).map(|i| (i * 7 % 256) as u8).collect();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let r = unsafe {
        gluBuild3DMipmaps(
            GL_TEXTURE_3D,
            GL_RGB as i32,
            8,
            4,
            2,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            vol.as_ptr().cast(),
        )
    };
    assert_eq!(r, 0);
    let size = |level: i32| {
        let mut v = [0i32; 3];
        for (k, p) in [GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_DEPTH]
            .into_iter()
            .enumerate()
        {
            unsafe { glGetTexLevelParameteriv(GL_TEXTURE_3D, level, p, &mut v[k]) };
        }
        v
    };
    assert_eq!(size(0), [8, 4, 2]);
    assert_eq!(size(1), [4, 2, 1]);
    assert_eq!(size(3), [1, 1, 1]);
    // The unpack modes are left as they were.
    assert_eq!(integer(GL_UNPACK_ALIGNMENT), vec![1]);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // Bad input: zero size, NULL data, a bad type; levels outside the legal range.
    let bad = unsafe {
        gluBuild3DMipmaps(
            GL_TEXTURE_3D,
            GL_RGB as i32,
            0,
            4,
            2,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            vol.as_ptr().cast(),
        )
    };
    assert_ne!(bad, 0);
    let bad = unsafe {
        gluBuild3DMipmaps(
            GL_TEXTURE_3D,
            GL_RGB as i32,
            8,
            4,
            2,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        )
    };
    assert_ne!(bad, 0);
    let bad = unsafe {
        gluBuild3DMipmaps(
            GL_TEXTURE_3D,
            GL_RGB as i32,
            8,
            4,
            2,
            GL_RGB,
            0x1234,
            vol.as_ptr().cast(),
        )
    };
    assert_ne!(bad, 0);
    let bad = unsafe {
        gluBuild3DMipmapLevels(
            GL_TEXTURE_3D,
            GL_RGB as i32,
            8,
            4,
            2,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            0,
            2,
            9,
            vol.as_ptr().cast(),
        )
    };
    assert_ne!(bad, 0);
    let ok = unsafe {
        gluBuild3DMipmapLevels(
            GL_TEXTURE_3D,
            GL_RGB as i32,
            8,
            4,
            2,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            0,
            1,
            2,
            vol.as_ptr().cast(),
        )
    };
    assert_eq!(ok, 0);
}
