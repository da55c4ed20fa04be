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
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 1, 4, 1);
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
    // SAFETY: 16 bytes, as imageSize says.
    unsafe {
        glCompressedTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_COMPRESSED_RGB,
            4,
            4,
            0,
            16,
            data.as_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // An OpenGL context takes no paletted format (OpenGL ES contexts do).
    let pal = [0u8; 16 * 3 + 8];
    // SAFETY: as many bytes as imageSize says.
    unsafe {
        glCompressedTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_PALETTE4_RGB8_OES,
            4,
            4,
            0,
            pal.len() as i32,
            pal.as_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // SAFETY: a negative imageSize reads nothing.
    unsafe {
        glCompressedTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_COMPRESSED_RGB,
            4,
            4,
            0,
            -1,
            data.as_ptr().cast(),
        )
    };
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
    // A plane by scalar is (v, 0, 0, 0), as Mesa takes it (README: Mesa behaviours).
    glTexGenf(GL_S, GL_OBJECT_PLANE, 3.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    unsafe { glGetTexGenfv(GL_S, GL_OBJECT_PLANE, v.as_mut_ptr()) };
    assert_eq!(v, [3.0, 0.0, 0.0, 0.0]);
    // Bad input: the sphere map for r, the reflection map for q.
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP as i32);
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

fn level_param(target: GLenum, pname: GLenum) -> i32 {
    let mut v = [-1i32];
    unsafe { glGetTexLevelParameteriv(target, 0, pname, v.as_mut_ptr()) };
    v[0]
}

/// Every internal format reports its base format's components and the bits softgl
/// stores them with: at most what was asked for where softgl quantises (so a format
/// stored at fewer bits than 8 does not claim 8), 8 for colour formats asking more,
/// and the depth sizes asked for.
#[test]
fn level_parameter_sizes_report_the_stored_precision() {
    let _c = Ctx::new(4, 4);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    // (internal format, [r, g, b, a, l, i, d], reported internal format)
    let cases: &[(GLenum, [i32; 7], GLenum)] = &[
        (1, [0, 0, 0, 0, 8, 0, 0], 1),
        (4, [8, 8, 8, 8, 0, 0, 0], 4),
        (GL_ALPHA4, [0, 0, 0, 8, 0, 0, 0], GL_ALPHA4),
        (GL_ALPHA16, [0, 0, 0, 8, 0, 0, 0], GL_ALPHA16),
        (GL_LUMINANCE12, [0, 0, 0, 0, 8, 0, 0], GL_LUMINANCE12),
        (
            GL_LUMINANCE4_ALPHA4,
            [0, 0, 0, 4, 4, 0, 0],
            GL_LUMINANCE4_ALPHA4,
        ),
        (
            GL_LUMINANCE16_ALPHA16,
            [0, 0, 0, 8, 8, 0, 0],
            GL_LUMINANCE16_ALPHA16,
        ),
        (GL_INTENSITY8, [0, 0, 0, 0, 0, 8, 0], GL_INTENSITY8),
        (GL_R3_G3_B2, [3, 3, 2, 0, 0, 0, 0], GL_R3_G3_B2),
        (GL_RGB5, [5, 5, 5, 0, 0, 0, 0], GL_RGB5),
        (GL_RGB16, [8, 8, 8, 0, 0, 0, 0], GL_RGB16),
        (GL_RGBA4, [4, 4, 4, 4, 0, 0, 0], GL_RGBA4),
        (GL_RGB5_A1, [5, 5, 5, 1, 0, 0, 0], GL_RGB5_A1),
        (GL_RGB10_A2, [8, 8, 8, 2, 0, 0, 0], GL_RGB10_A2),
        (GL_RGBA12, [8, 8, 8, 8, 0, 0, 0], GL_RGBA12),
        (GL_COMPRESSED_RGB, [8, 8, 8, 0, 0, 0, 0], GL_RGB),
        (GL_COMPRESSED_INTENSITY, [0, 0, 0, 0, 0, 8, 0], GL_INTENSITY),
        (
            GL_DEPTH_COMPONENT16,
            [0, 0, 0, 0, 0, 0, 16],
            GL_DEPTH_COMPONENT16,
        ),
        (
            GL_DEPTH_COMPONENT24,
            [0, 0, 0, 0, 0, 0, 24],
            GL_DEPTH_COMPONENT24,
        ),
        (
            GL_DEPTH_COMPONENT32,
            [0, 0, 0, 0, 0, 0, 32],
            GL_DEPTH_COMPONENT32,
        ),
    ];
    let pnames = [
        GL_TEXTURE_RED_SIZE,
        GL_TEXTURE_GREEN_SIZE,
        GL_TEXTURE_BLUE_SIZE,
        GL_TEXTURE_ALPHA_SIZE,
        GL_TEXTURE_LUMINANCE_SIZE,
        GL_TEXTURE_INTENSITY_SIZE,
        GL_TEXTURE_DEPTH_SIZE,
    ];
    for &(ifmt, sizes, reported) in cases {
        let depth = (GL_DEPTH_COMPONENT16..=GL_DEPTH_COMPONENT32).contains(&ifmt);
        let format = if depth { GL_DEPTH_COMPONENT } else { GL_RGBA };
        unsafe {
            glTexImage2D(
                GL_TEXTURE_2D,
                0,
                ifmt as i32,
                2,
                2,
                0,
                format,
                GL_FLOAT,
                std::ptr::null(),
            )
        };
        assert_eq!(glGetError(), GL_NO_ERROR, "{ifmt:#x}");
        let got: Vec<i32> = pnames
            .iter()
            .map(|&p| level_param(GL_TEXTURE_2D, p))
            .collect();
        assert_eq!(got, sizes, "sizes of {ifmt:#x}");
        assert_eq!(
            level_param(GL_TEXTURE_2D, GL_TEXTURE_INTERNAL_FORMAT),
            reported as i32,
            "internal format of {ifmt:#x}"
        );
        assert_eq!(level_param(GL_TEXTURE_2D, GL_TEXTURE_COMPRESSED), 0);
    }
}

/// glGetTexImage returns what was stored, quantised to the stored precision, in any
/// format and type, packed through the pack state.
#[test]
fn get_tex_image_round_trips_through_formats_types_and_pack_state() {
    let _c = Ctx::new(4, 4);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    let src: Vec<u8> = (0..16u8).map(|i| i * 16 + 7).collect(); // 2×2 RGBA
    let upload = |ifmt: GLenum, fmt: GLenum, ty: GLenum, data: &[u8]| unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            ifmt as i32,
            2,
            2,
            0,
            fmt,
            ty,
            data.as_ptr().cast(),
        )
    };
    let fetch = |fmt: GLenum, ty: GLenum, n: usize| -> Vec<u8> {
        let mut out = vec![0u8; n];
        unsafe { glGetTexImage(GL_TEXTURE_2D, 0, fmt, ty, out.as_mut_ptr().cast()) };
        assert_eq!(glGetError(), GL_NO_ERROR);
        out
    };
    // RGBA8: exact, also as BGRA and as UNSIGNED_INT_8_8_8_8_REV (= RGBA bytes on LE).
    upload(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, &src);
    assert_eq!(fetch(GL_RGBA, GL_UNSIGNED_BYTE, 16), src);
    let bgra = fetch(GL_BGRA, GL_UNSIGNED_BYTE, 16);
    for p in 0..4 {
        assert_eq!(
            bgra[4 * p..4 * p + 4],
            [src[4 * p + 2], src[4 * p + 1], src[4 * p], src[4 * p + 3]]
        );
    }
    let rev = fetch(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, 16);
    let word = |b: &[u8]| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]);
    for p in 0..4 {
        let w = word(&rev[4 * p..]);
        let expect = u32::from(src[4 * p])
            | u32::from(src[4 * p + 1]) << 8
            | u32::from(src[4 * p + 2]) << 16
            | u32::from(src[4 * p + 3]) << 24;
        assert_eq!(w, expect, "texel {p}");
    }
    // Float: c/255.
    let mut f = [0f32; 16];
    unsafe { glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, f.as_mut_ptr().cast()) };
    for i in 0..16 {
        assert!((f[i] - src[i] as f32 / 255.0).abs() < 1e-6, "{i}");
    }
    // Uploaded from 5_6_5, read back as 5_6_5 into RGB5: unchanged.
    let packed: [u16; 4] = [0xF800, 0x07E0, 0x001F, 0x8410];
    let bytes: Vec<u8> = packed.iter().flat_map(|w| w.to_ne_bytes()).collect();
    upload(GL_RGB5, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &bytes);
    let back = fetch(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 8);
    let words: Vec<u16> = back
        .chunks(2)
        .map(|c| u16::from_ne_bytes([c[0], c[1]]))
        .collect();
    // RGB5 keeps 5 bits of green: 0x07E0 (green 63/63) survives, 0x8410's green 32/63
    // becomes 16/31 = 33/63 when re-expanded to 6 bits.
    assert_eq!(words, [0xF800, 0x07E0, 0x001F, 0x8430]);
    // RGBA4 quantises to 4 bits: 0x37 → 3/15 → 0x33 on the way back.
    upload(GL_RGBA4, GL_RGBA, GL_UNSIGNED_BYTE, &src);
    let q = fetch(GL_RGBA, GL_UNSIGNED_BYTE, 16);
    for i in 0..16 {
        let v = src[i] as f32 / 255.0;
        let expect = ((v * 15.0).round() * 17.0) as u8;
        assert_eq!(q[i], expect, "RGBA4 component {i}");
    }
    // LUMINANCE_ALPHA stores R and A; reading RGBA gives L in R only (table 3.15 on
    // the way back: L goes to R, G and B are 0) .
    upload(GL_LUMINANCE_ALPHA, GL_RGBA, GL_UNSIGNED_BYTE, &src);
    let la = fetch(GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 8);
    for p in 0..4 {
        assert_eq!(la[2 * p..2 * p + 2], [src[4 * p], src[4 * p + 3]]);
    }
    // Pack row length 3 and skip pixels 1: texels land at their rows' offsets and the
    // bytes in between stay untouched.
    upload(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, &src);
    glPixelStorei(GL_PACK_ROW_LENGTH, 3);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    let mut out = vec![0xAAu8; 4 * 3 * 2];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    assert_eq!(out[0..4], [0xAA; 4]);
    assert_eq!(out[4..12], src[0..8]);
    assert_eq!(out[12..16], [0xAA; 4]);
    assert_eq!(out[16..24], src[8..16]);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    // A depth texture round-trips as DEPTH_COMPONENT; asking a colour format of it,
    // or DEPTH_COMPONENT of a colour texture, is INVALID_OPERATION.
    let z = [0.0f32, 0.25, 0.5, 1.0];
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT32 as i32,
            2,
            2,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            z.as_ptr().cast(),
        )
    };
    let mut zb = [9f32; 4];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            zb.as_mut_ptr().cast(),
        )
    };
    assert_eq!(zb, z);
    unsafe { glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, zb.as_mut_ptr().cast()) };
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    upload(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, &src);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            zb.as_mut_ptr().cast(),
        )
    };
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
}

/// Proxy targets of every dimension answer what glTexImage would store: the sizes of
/// an image that fits, zeros (and no error) for one beyond the size or memory limits;
/// the errors the size check does not cover still arise.
#[test]
fn proxies_of_every_dimension_answer_what_would_fit() {
    let _c = Ctx::new(4, 4);
    let max = integer(GL_MAX_TEXTURE_SIZE)[0];
    let max3 = integer(GL_MAX_3D_TEXTURE_SIZE)[0];
    let maxc = integer(GL_MAX_CUBE_MAP_TEXTURE_SIZE)[0];
    let null = std::ptr::null();
    let rgba = GL_RGBA as i32;
    let check = |target: GLenum, w: i32, h: i32, d: i32| {
        assert_eq!(glGetError(), GL_NO_ERROR, "{target:#x} {w}x{h}x{d}");
        assert_eq!(
            level_param(target, GL_TEXTURE_WIDTH),
            w,
            "{target:#x} width"
        );
        assert_eq!(
            level_param(target, GL_TEXTURE_HEIGHT),
            h,
            "{target:#x} height"
        );
        assert_eq!(
            level_param(target, GL_TEXTURE_DEPTH),
            d,
            "{target:#x} depth"
        );
        // A proxy that does not fit keeps no format: the null image's 1 (spec 3.8.11
        // zeroes only the sizes, border and component resolutions).
        let fmt = level_param(target, GL_TEXTURE_INTERNAL_FORMAT);
        assert_eq!(fmt, if w > 0 { rgba } else { 1 }, "{target:#x} format");
        let red = level_param(target, GL_TEXTURE_RED_SIZE);
        assert_eq!(red, if w > 0 { 8 } else { 0 }, "{target:#x} red size");
    };
    unsafe {
        glTexImage1D(
            GL_PROXY_TEXTURE_1D,
            0,
            rgba,
            max,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        check(GL_PROXY_TEXTURE_1D, max, 1, 1);
        glTexImage1D(
            GL_PROXY_TEXTURE_1D,
            0,
            rgba,
            2 * max,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        check(GL_PROXY_TEXTURE_1D, 0, 0, 0);
        // With a border the limit is 2^k + 2.
        glTexImage1D(
            GL_PROXY_TEXTURE_1D,
            0,
            rgba,
            max + 2,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        check(GL_PROXY_TEXTURE_1D, max + 2, 1, 1);
        // Level 3 allows max/8.
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            3,
            rgba,
            max / 8,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        assert_eq!(glGetError(), GL_NO_ERROR);
        let mut w = [0];
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 3, GL_TEXTURE_WIDTH, w.as_mut_ptr());
        assert_eq!(w[0], max / 8);
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            3,
            rgba,
            max / 4,
            2,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 3, GL_TEXTURE_WIDTH, w.as_mut_ptr());
        assert_eq!(w[0], 0);
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            rgba,
            max,
            max,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        check(GL_PROXY_TEXTURE_2D, max, max, 1);
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            rgba,
            1,
            2 * max,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        check(GL_PROXY_TEXTURE_2D, 0, 0, 0);
        glTexImage3D(
            GL_PROXY_TEXTURE_3D,
            0,
            rgba,
            64,
            32,
            16,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        check(GL_PROXY_TEXTURE_3D, 64, 32, 16);
        glTexImage3D(
            GL_PROXY_TEXTURE_3D,
            0,
            rgba,
            2 * max3,
            1,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        check(GL_PROXY_TEXTURE_3D, 0, 0, 0);
        // The largest 3D size in every dimension is more than softgl stores: no fit,
        // and the real target says OUT_OF_MEMORY rather than allocating it.
        glTexImage3D(
            GL_PROXY_TEXTURE_3D,
            0,
            rgba,
            max3,
            max3,
            max3,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        check(GL_PROXY_TEXTURE_3D, 0, 0, 0);
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            rgba,
            max3,
            max3,
            max3,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        assert_eq!(glGetError(), GL_OUT_OF_MEMORY);
        glTexImage2D(
            GL_PROXY_TEXTURE_CUBE_MAP,
            0,
            rgba,
            maxc,
            maxc,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        check(GL_PROXY_TEXTURE_CUBE_MAP, maxc, maxc, 1);
        glTexImage2D(
            GL_PROXY_TEXTURE_CUBE_MAP,
            0,
            rgba,
            2 * maxc,
            2 * maxc,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        check(GL_PROXY_TEXTURE_CUBE_MAP, 0, 0, 0);
        // Absurd sizes: a proxy answers "no" without error or allocation.
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            rgba,
            1 << 30,
            1 << 30,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        check(GL_PROXY_TEXTURE_2D, 0, 0, 0);
        // Errors the proxies share with the real targets: a non-square cube face,
        // a size smaller than its borders, a level beyond the maximum, a bad border.
        glTexImage2D(
            GL_PROXY_TEXTURE_CUBE_MAP,
            0,
            rgba,
            8,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        glTexImage3D(
            GL_PROXY_TEXTURE_3D,
            0,
            rgba,
            4,
            4,
            1,
            1,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        glTexImage1D(
            GL_PROXY_TEXTURE_1D,
            40,
            rgba,
            1,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            rgba,
            4,
            4,
            2,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        );
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        // A proxy has no image to fetch or copy into.
        let mut px = [0u8; 4];
        glGetTexImage(
            GL_PROXY_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr().cast(),
        );
        assert_eq!(glGetError(), GL_INVALID_ENUM);
    }
    glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 2, 2, 0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

/// glCopyTexSubImage3D copies a framebuffer rectangle into one slice of a 3D texture,
/// leaving the other slices; regions outside the image are INVALID_VALUE.
#[test]
fn copy_tex_sub_image_3d_fills_one_slice() {
    let mut c = Ctx::new(8, 8);
    // The framebuffer: left half red, right half blue.
    glClearColor(0.0, 0.0, 1.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 0.0, 0.0);
    ortho(&c);
    glRectf(0.0, 0.0, 4.0, 8.0);
    assert_eq!(c.pixel(1, 1), [255, 0, 0, 255]);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_3D, t);
    let grey = vec![100u8; 4 * 4 * 4 * 4];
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
            grey.as_ptr().cast(),
        )
    };
    // 2×2 from (3, 0) — a red column and a blue one — to (1, 2) of slice 2.
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 1, 2, 2, 3, 0, 2, 2);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut out = vec![0u8; 4 * 4 * 4 * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    unsafe {
        glGetTexImage(
            GL_TEXTURE_3D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            out.as_mut_ptr().cast(),
        )
    };
    let at = |i: usize, j: usize, k: usize| &out[4 * (i + 4 * (j + 4 * k))..][..4];
    for k in 0..4 {
        for j in 0..4 {
            for i in 0..4 {
                let expect: [u8; 4] = match (k, j, i) {
                    (2, 2..=3, 1) => [255, 0, 0, 255],
                    (2, 2..=3, 2) => [0, 0, 255, 255],
                    _ => [100; 4],
                };
                assert_eq!(at(i, j, k), expect, "texel ({i}, {j}, {k})");
            }
        }
    }
    // Beyond the slices, beyond the width, and a 2D target: errors, nothing written.
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 4, 0, 0, 1, 1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 3, 0, 0, 0, 0, 2, 1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glCopyTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 0, 1, 1);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 1, 1);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
}

/// glCopyTexSubImage2D and glCopyTexSubImage1D into a depth texture read the depth
/// buffer (after DEPTH_SCALE/BIAS); into a colour texture they read colours.
#[test]
fn copy_tex_sub_image_into_a_depth_texture_reads_the_depth_buffer() {
    let c = Ctx::new(4, 4);
    glClearDepth(0.75);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    ortho(&c); // z = 0 in the window maps to depth 0.5
    glRectf(0.0, 0.0, 2.0, 4.0);
    glDisable(GL_DEPTH_TEST);
    let mut t = [0; 2];
    unsafe { glGenTextures(2, t.as_mut_ptr()) };
    glBindTexture(GL_TEXTURE_2D, t[0]);
    let zeros = [0f32; 16];
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT24 as i32,
            4,
            4,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            zeros.as_ptr().cast(),
        )
    };
    // Window columns 1..3 of row 0 to texels (1..3, 2).
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 1, 0, 3, 1);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut z = [9f32; 16];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            z.as_mut_ptr().cast(),
        )
    };
    for (n, &v) in z.iter().enumerate() {
        let expect = match (n % 4, n / 4) {
            (1, 2) => 0.5,
            (2..=3, 2) => 0.75,
            _ => 0.0,
        };
        assert!((v - expect).abs() < 1e-6, "texel {n}: {v}");
    }
    // 1D, with the depth transfer applied: 0.75 · 0.5 + 0.1.
    glBindTexture(GL_TEXTURE_1D, t[1]);
    glPixelTransferf(GL_DEPTH_SCALE, 0.5);
    glPixelTransferf(GL_DEPTH_BIAS, 0.1);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, 0, 0, 4, 0);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 0, 3, 3, 1);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut z1 = [9f32; 4];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_1D,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            z1.as_mut_ptr().cast(),
        )
    };
    let e = [0.75 * 0.5 + 0.1, 0.35, 0.475, 0.475];
    for i in 0..4 {
        assert!(
            (z1[i] - e[i]).abs() < 1e-6,
            "1D texel {i}: {} vs {}",
            z1[i],
            e[i]
        );
    }
}

/// A cube map whose faces differ in size (or format) is not cube complete: texturing
/// behaves as if the unit were disabled.
#[test]
fn a_cube_map_with_faces_of_different_sizes_disables_texturing() {
    let mut c = Ctx::new(4, 4);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_CUBE_MAP, t);
    let red = [255u8, 0, 0, 255].repeat(16);
    for f in 0..6 {
        let n = if f == 4 { 2 } else { 4 };
        unsafe {
            glTexImage2D(
                GL_TEXTURE_CUBE_MAP_POSITIVE_X + f,
                0,
                GL_RGBA as i32,
                n,
                n,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                red.as_ptr().cast(),
            )
        };
    }
    nearest(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glColor3f(0.0, 1.0, 0.0);
    glTexCoord3f(0.0, 0.0, 1.0);
    ortho(&c);
    glRectf(0.0, 0.0, 4.0, 4.0);
    assert_eq!(
        c.pixel(2, 2),
        [0, 255, 0, 255],
        "incomplete: the fragment colour"
    );
    // Making +Z match completes it: the texture replaces the colour.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_CUBE_MAP_POSITIVE_Z,
            0,
            GL_RGBA as i32,
            4,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            red.as_ptr().cast(),
        )
    };
    glRectf(0.0, 0.0, 4.0, 4.0);
    assert_eq!(c.pixel(2, 2), [255, 0, 0, 255]);
    // A face of another internal format makes it incomplete again.
    unsafe {
        glTexImage2D(
            GL_TEXTURE_CUBE_MAP_NEGATIVE_X,
            0,
            GL_RGB as i32,
            4,
            4,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            red.as_ptr().cast(),
        )
    };
    glRectf(0.0, 0.0, 4.0, 4.0);
    assert_eq!(c.pixel(2, 2), [0, 255, 0, 255]);
    assert_eq!(glGetError(), GL_NO_ERROR);
}

fn tex_param_f(target: GLenum, pname: GLenum) -> f32 {
    let mut v = [f32::NAN; 4];
    unsafe { glGetTexParameterfv(target, pname, v.as_mut_ptr()) };
    v[0]
}

/// The level-of-detail state of table 6.16/6.19 and the 1.4 unit bias: defaults, per
/// object and per unit, and the spec's errors.
#[test]
fn lod_state_defaults_per_object_and_per_unit() {
    let _c = Ctx::new(4, 4);
    let mut t = [0; 2];
    unsafe { glGenTextures(2, t.as_mut_ptr()) };
    glBindTexture(GL_TEXTURE_2D, t[0]);
    let d = GL_TEXTURE_2D;
    assert_eq!(tex_param_f(d, GL_TEXTURE_MIN_LOD), -1000.0);
    assert_eq!(tex_param_f(d, GL_TEXTURE_MAX_LOD), 1000.0);
    assert_eq!(tex_param_f(d, GL_TEXTURE_BASE_LEVEL), 0.0);
    assert_eq!(tex_param_f(d, GL_TEXTURE_MAX_LEVEL), 1000.0);
    assert_eq!(tex_param_f(d, GL_TEXTURE_LOD_BIAS), 0.0);
    assert_eq!(tex_param_f(d, GL_GENERATE_MIPMAP), 0.0);
    assert_eq!(tex_param_f(d, GL_DEPTH_TEXTURE_MODE), GL_LUMINANCE as f32);
    assert_eq!(tex_param_f(d, GL_TEXTURE_COMPARE_MODE), GL_NONE as f32);
    assert_eq!(tex_param_f(d, GL_TEXTURE_COMPARE_FUNC), GL_LEQUAL as f32);
    assert!(float(GL_MAX_TEXTURE_LOD_BIAS)[0] >= 2.0);
    // Per object: another object keeps its own values.
    glTexParameterf(d, GL_TEXTURE_LOD_BIAS, 1.5);
    glTexParameterf(d, GL_TEXTURE_MIN_LOD, -2.5);
    glTexParameteri(d, GL_TEXTURE_BASE_LEVEL, 2);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    assert_eq!(tex_param_f(d, GL_TEXTURE_LOD_BIAS), 0.0);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    assert_eq!(tex_param_f(d, GL_TEXTURE_LOD_BIAS), 1.5);
    assert_eq!(tex_param_f(d, GL_TEXTURE_MIN_LOD), -2.5);
    assert_eq!(tex_param_f(d, GL_TEXTURE_BASE_LEVEL), 2.0);
    // Negative levels are INVALID_VALUE; the LODs take any value.
    glTexParameteri(d, GL_TEXTURE_BASE_LEVEL, -1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glTexParameteri(d, GL_TEXTURE_MAX_LEVEL, -1);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glTexParameterf(d, GL_TEXTURE_MAX_LOD, -5.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // Per unit (glTexEnv with TEXTURE_FILTER_CONTROL): each unit its own bias.
    let env_bias = || {
        let mut v = [f32::NAN; 4];
        unsafe {
            glGetTexEnvfv(
                GL_TEXTURE_FILTER_CONTROL,
                GL_TEXTURE_LOD_BIAS,
                v.as_mut_ptr(),
            )
        };
        v[0]
    };
    assert_eq!(env_bias(), 0.0);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -0.75);
    glActiveTexture(GL_TEXTURE2);
    assert_eq!(env_bias(), 0.0);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 3.0);
    glActiveTexture(GL_TEXTURE0);
    assert_eq!(env_bias(), -0.75);
    // TEXTURE_FILTER_CONTROL takes only LOD_BIAS; LOD_BIAS only there.
    glTexEnvf(
        GL_TEXTURE_FILTER_CONTROL,
        GL_TEXTURE_ENV_MODE,
        GL_REPLACE as f32,
    );
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, 1.0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // Inside glBegin/glEnd: INVALID_OPERATION, state unchanged.
    glBegin(GL_POINTS);
    glTexParameterf(d, GL_TEXTURE_LOD_BIAS, 9.0);
    glEnd();
    assert_eq!(glGetError(), GL_INVALID_OPERATION);
    assert_eq!(tex_param_f(d, GL_TEXTURE_LOD_BIAS), 1.5);
}

/// glCopyTexImage2D applies the pixel transfer to the copied colours, as CopyPixels
/// does (spec 3.8.2).
#[test]
fn copy_tex_image_applies_the_pixel_transfer() {
    let _c = Ctx::new(4, 4);
    glClearColor(0.8, 0.4, 0.2, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelTransferf(GL_RED_SCALE, 0.5);
    glPixelTransferf(GL_BLUE_BIAS, 0.5);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 2, 2, 0);
    glPixelTransferf(GL_RED_SCALE, 1.0);
    glPixelTransferf(GL_BLUE_BIAS, 0.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut px = [0u8; 16];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            px.as_mut_ptr().cast(),
        )
    };
    // 0.8·0.5 = 0.4 → 102; 0.4 → 102; 0.2 + 0.5 = 0.7 → 179 (from the 8-bit buffer's
    // 204 and 51: 204/255·0.5·255 = 102, 51 + 127.5 = 178.5 → 179).
    for p in px.chunks(4) {
        assert_eq!(p, [102, 102, 179, 255]);
    }
}

/// GL_COMBINE's bad values: the spec's errors, and the state keeps its value.
#[test]
fn bad_combine_values_are_refused() {
    let _c = Ctx::new(4, 4);
    let env_i = |pname: GLenum| {
        let mut v = [-1i32; 4];
        unsafe { glGetTexEnviv(GL_TEXTURE_ENV, pname, v.as_mut_ptr()) };
        v[0]
    };
    let units = integer(GL_MAX_TEXTURE_UNITS)[0] as u32;
    let cases: &[(GLenum, i32, GLenum)] = &[
        (GL_COMBINE_ALPHA, GL_DOT3_RGB as i32, GL_INVALID_ENUM),
        (GL_COMBINE_ALPHA, GL_DOT3_RGBA as i32, GL_INVALID_ENUM),
        (GL_COMBINE_RGB, GL_DECAL as i32, GL_INVALID_ENUM),
        (
            GL_SOURCE0_RGB,
            (GL_TEXTURE0 + units) as i32,
            GL_INVALID_ENUM,
        ),
        (GL_SOURCE1_ALPHA, GL_ONE as i32, GL_INVALID_ENUM),
        (GL_OPERAND0_ALPHA, GL_SRC_COLOR as i32, GL_INVALID_ENUM),
        (GL_OPERAND2_RGB, GL_ZERO as i32, GL_INVALID_ENUM),
        (GL_RGB_SCALE, 3, GL_INVALID_VALUE),
        (GL_ALPHA_SCALE, 0, GL_INVALID_VALUE),
    ];
    for &(pname, value, err) in cases {
        let before = env_i(pname);
        glTexEnvi(GL_TEXTURE_ENV, pname, value);
        assert_eq!(glGetError(), err, "{pname:#x} = {value:#x}");
        assert_eq!(env_i(pname), before, "{pname:#x} unchanged");
    }
    // The last unit's TEXTUREn is fine, and so are scales 1, 2 and 4.
    glTexEnvi(
        GL_TEXTURE_ENV,
        GL_SOURCE2_RGB,
        (GL_TEXTURE0 + units - 1) as i32,
    );
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(env_i(GL_SOURCE2_RGB), (GL_TEXTURE0 + units - 1) as i32);
}

/// A one-pixel line takes λ from the texture coordinates' change along it (equation
/// 3.18): a 64-texel texture run over 16 pixels is ρ = 4, level 2.
#[test]
fn textured_lines_take_lambda_along_the_segment() {
    let mut c = Ctx::new(32, 4);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    // Level n is grey 30·n + 20.
    let mut size = 64;
    let mut level = 0;
    while size >= 1 {
        let img = vec![30 * level as u8 + 20; size * size];
        unsafe {
            glTexImage2D(
                GL_TEXTURE_2D,
                level,
                GL_LUMINANCE as i32,
                size as i32,
                size as i32,
                0,
                GL_LUMINANCE,
                GL_UNSIGNED_BYTE,
                img.as_ptr().cast(),
            )
        };
        size /= 2;
        level += 1;
    }
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_MIN_FILTER,
        GL_NEAREST_MIPMAP_NEAREST as i32,
    );
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_2D);
    ortho(&c);
    glBegin(GL_LINES);
    glTexCoord2f(0.0, 0.0);
    glVertex2f(0.0, 1.5);
    glTexCoord2f(0.0, 1.0);
    glVertex2f(16.0, 1.5);
    glEnd();
    assert_eq!(c.pixel(8, 1)[0], 80, "ρ = 64/16 = 4: level 2");
    // A diagonal run in (s, t) over 32 pixels.
    glBegin(GL_LINES);
    glTexCoord2f(0.0, 0.0);
    glVertex2f(0.0, 2.5);
    glTexCoord2f(1.0, 1.0);
    glVertex2f(32.0, 2.5);
    glEnd();
    // ρ = 64·√2/32 = 2.83, λ = 1.5: level ceil(λ + ½) − 1 = 1.
    assert_eq!(c.pixel(8, 2)[0], 50);
    // ρ = 64/32 = 2 and a unit bias of 1: λ = 2, level 2.
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.0);
    glBegin(GL_LINES);
    glTexCoord2f(0.0, 0.0);
    glVertex2f(0.0, 0.5);
    glTexCoord2f(0.0, 1.0);
    glVertex2f(32.0, 0.5);
    glEnd();
    assert_eq!(c.pixel(8, 0)[0], 80, "ρ = 2, λ = 1 + 1");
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

#[test]
fn get_tex_image_luminance_is_red_and_scalar_border_is_refused() {
    let _c = Ctx::new(4, 4);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    let rgba = [128u8, 64, 32, 255];
    rgba_image_2d(1, 1, &rgba);
    let mut l = [0u8; 4];
    unsafe {
        glGetTexImage(
            GL_TEXTURE_2D,
            0,
            GL_LUMINANCE_ALPHA,
            GL_UNSIGNED_BYTE,
            l.as_mut_ptr().cast(),
        )
    };
    assert_eq!(&l[..2], &[128, 255]);
    // The swizzle's four values cannot come from a scalar form (the border colour can,
    // as in Mesa: tests/piglit.rs).
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, GL_RED as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

/// Draws a tilted plane in perspective (magnified at the bottom, minified by about 16
/// at the top, q varying over it) into `c` and returns the image.
fn perspective_plane(c: &mut Ctx, q: [f32; 4]) -> Vec<u8> {
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    let corners = [
        (-20.0f32, -0.8f32),
        (20.0, -0.8),
        (20.0, -16.0),
        (-20.0, -16.0),
    ];
    for (k, (x, z)) in corners.into_iter().enumerate() {
        let (s, t) = ((x + 20.0) / 40.0 * 6.0, (-z - 0.8) / 15.2 * 9.0);
        glColor4f(0.9, 0.3 + 0.2 * k as f32, 0.6, 0.4 + 0.15 * k as f32);
        glTexCoord4f(s * q[k], t * q[k], 0.0, q[k]);
        glVertex3f(x, -1.0 + 1.15 * (-z - 1.0), z);
    }
    glEnd();
    glFinish();
    c.buf.clone()
}

/// Levels 64² down to 1² of the bound 2D texture, each its own noise of `ch` bytes a
/// texel (a hash of the byte's index times `mul.0` and the level times `mul.1`), so
/// every level choice shows.
fn noise_mipmaps(internal: GLenum, format: GLenum, ch: usize, mul: (usize, usize)) {
    let mut size = 64usize;
    let mut level = 0;
    while size >= 1 {
        let img: Vec<u8> = (0..size * size * ch)
            .map(|i| (((i * mul.0 + level * mul.1) as u32).wrapping_mul(2_654_435_761) >> 24) as u8)
            .collect();
        unsafe {
            glTexImage2D(
                GL_TEXTURE_2D,
                level as i32,
                internal as i32,
                size as i32,
                size as i32,
                0,
                format,
                GL_UNSIGNED_BYTE,
                img.as_ptr().cast(),
            )
        };
        size /= 2;
        level += 1;
    }
}

#[test]
fn per_fragment_lod_gives_the_general_paths_image() {
    // One unit with REPLACE or MODULATE takes the rasterizer's fused per-fragment λ
    // path; the same function as GL_COMBINE takes the general one (tex_coords,
    // Texturing::lambdas, Sampler::sample). The images must agree but for the rare
    // channel where the two log2s of ρ round apart.
    let mut c = Ctx::new(96, 96);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let (mut compared, mut total_off) = (0, 0);
    for format in [GL_RGB, GL_RGBA] {
        let ch = if format == GL_RGB { 3 } else { 4 };
        noise_mipmaps(format, format, ch, (97, 61));
        glEnable(GL_TEXTURE_2D);
        let filters = [
            (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR),
            (GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR),
            (GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST),
            (GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR),
            (GL_LINEAR, GL_NEAREST),
        ];
        for (min, mag) in filters {
            for wrap in [GL_REPEAT, GL_CLAMP_TO_EDGE] {
                for (bias, max_lod) in [(0.0f32, 1000.0f32), (0.7, 2.5)] {
                    for mode in [GL_REPLACE, GL_MODULATE] {
                        for q in [[1.0; 4], [1.0, 2.0, 0.5, 1.5]] {
                            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min as i32);
                            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag as i32);
                            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap as i32);
                            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT as i32);
                            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, bias);
                            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, max_lod);
                            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode as i32);
                            let fused = perspective_plane(&mut c, q);
                            // The same function as GL_COMBINE (table 3.22 as table 3.24).
                            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE as i32);
                            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, mode as i32);
                            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE as i32);
                            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR as i32);
                            let (alpha_fn, alpha0) = match (format, mode) {
                                (GL_RGB, _) => (GL_REPLACE, GL_PRIMARY_COLOR),
                                (_, GL_REPLACE) => (GL_REPLACE, GL_TEXTURE),
                                _ => (GL_MODULATE, GL_TEXTURE),
                            };
                            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, alpha_fn as i32);
                            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, alpha0 as i32);
                            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR as i32);
                            let general = perspective_plane(&mut c, q);
                            let what = format!(
                                "format {format:#x} min {min:#x} mag {mag:#x} wrap {wrap:#x} \
                                 bias {bias} max {max_lod} mode {mode:#x} q {q:?}"
                            );
                            assert!(general.iter().any(|&v| v != 0), "{what}: drawn");
                            // λ differs by about an ulp where the fused path's log2 and
                            // libm's round apart: now and then a channel.
                            let off = fused.iter().zip(&general).filter(|(a, b)| a != b).count();
                            assert!(off <= fused.len() / 2000, "{what}: {off} channels differ");
                            total_off += off;
                            compared += 1;
                        }
                    }
                }
            }
        }
    }
    assert_eq!(compared, 2 * 5 * 2 * 2 * 2 * 2);
    assert!(total_off <= 8, "{total_off} channels differ in all");
    assert_eq!(glGetError(), GL_NO_ERROR);
}

/// OES_compressed_paletted_texture in an OpenGL ES context (the flag EGL sets): the
/// 16-bit palette formats decode through their packed types, the 8-bit indices pick
/// entries, and a negative level defines the mipmap levels the data holds.
#[test]
fn paletted_formats_decode_in_an_es_context() {
    let _c = Ctx::new(4, 4);
    softgl::context::with_current((), |c| c.es1 = true);
    assert_eq!(integer(GL_NUM_COMPRESSED_TEXTURE_FORMATS), vec![10]);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    let read = |level: i32, n: usize| {
        let mut img = vec![0u8; n * 4];
        // SAFETY: room for n RGBA texels.
        unsafe {
            glGetTexImage(
                GL_TEXTURE_2D,
                level,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                img.as_mut_ptr().cast(),
            )
        };
        img
    };
    // 256 R5G6B5 entries: 0 black, 1 pure red, 2 pure green, 3 pure blue; a 2x2 level 0
    // (indices 1 2 3 0) and a 1x1 level 1 (index 2).
    let mut data = vec![0u8; 512];
    for (i, v) in [(1, 0xf800u16), (2, 0x07e0), (3, 0x001f)] {
        data[2 * i..2 * i + 2].copy_from_slice(&v.to_ne_bytes());
    }
    data.extend([1, 2, 3, 0, 2]);
    let upload = |format: GLenum, level: i32, data: &[u8]| {
        // SAFETY: data holds imageSize bytes.
        unsafe {
            glCompressedTexImage2D(
                GL_TEXTURE_2D,
                level,
                format,
                2,
                2,
                0,
                data.len() as i32,
                data.as_ptr().cast(),
            )
        }
    };
    upload(GL_PALETTE8_R5_G6_B5_OES, -1, &data);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(
        read(0, 4),
        [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 0, 0, 0, 255]
    );
    assert_eq!(read(1, 1), [0, 255, 0, 255]);
    // RGBA4 and RGB5_A1 keep their alpha.
    let mut data = vec![0u8; 512];
    data[2..4].copy_from_slice(&0xf00fu16.to_ne_bytes());
    data.extend([1, 1, 1, 1]);
    upload(GL_PALETTE8_RGBA4_OES, 0, &data);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(&read(0, 4)[..4], &[255, 0, 0, 255]);
    data[2..4].copy_from_slice(&0x07c0u16.to_ne_bytes());
    upload(GL_PALETTE8_RGB5_A1_OES, 0, &data);
    assert_eq!(&read(0, 4)[..4], &[0, 255, 0, 0]);
    // The level-0 image with a level -1 size is refused.
    upload(GL_PALETTE8_RGB5_A1_OES, -1, &data);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    softgl::context::with_current((), |c| c.es1 = false);
}

/// With every colour channel masked a textured pass writes only the stencil (the
/// reflection-mask pattern; softgl then skips colour and texturing), but the alpha test
/// still reads the texture's alpha, so texels of alpha 0 keep their fragments out of
/// the stencil; with the colour unmasked the stencil then selects where colour lands.
#[test]
fn masked_colour_skips_texturing_but_the_alpha_test_still_reads_it() {
    use softgl::ffi::pixels::*;
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    // Two texels: the left opaque red, the right transparent green.
    let texels: [u8; 8] = [255, 0, 0, 255, 0, 255, 0, 0];
    rgba_image_2d(2, 1, &texels);
    nearest(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_STENCIL_TEST);
    let quad = || {
        glBegin(GL_QUADS);
        for (s, x, y) in [
            (0.0, 0.0, 0.0),
            (1.0, 16.0, 0.0),
            (1.0, 16.0, 16.0),
            (0.0, 0.0, 16.0),
        ] {
            glTexCoord2f(s, 0.5);
            glVertex2f(x, y);
        }
        glEnd();
    };
    let stencil_at = |x: i32| {
        let mut v = [0u8; 1];
        unsafe {
            glReadPixels(
                x,
                8,
                1,
                1,
                GL_STENCIL_INDEX,
                GL_UNSIGNED_BYTE,
                v.as_mut_ptr().cast(),
            )
        };
        v[0]
    };
    for alpha_test in [false, true] {
        glClearColor(0.2, 0.4, 0.6, 1.0);
        glClearStencil(0);
        glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        if alpha_test {
            glEnable(GL_ALPHA_TEST);
            glAlphaFunc(GL_GREATER, 0.5);
        }
        glColorMask(0, 0, 0, 0);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        quad();
        glDisable(GL_ALPHA_TEST);
        assert_eq!(
            c.pixel(3, 8),
            [51, 102, 153, 255],
            "masked colour was written"
        );
        assert_eq!(
            c.pixel(12, 8),
            [51, 102, 153, 255],
            "masked colour was written"
        );
        assert_eq!(stencil_at(3), 1, "alpha test {alpha_test}: opaque texel");
        let right = if alpha_test { 0 } else { 1 };
        assert_eq!(
            stencil_at(12),
            right,
            "alpha test {alpha_test}: transparent texel"
        );
        // The stencil as a mask for a colour pass.
        glColorMask(1, 1, 1, 1);
        glDisable(GL_TEXTURE_2D);
        glStencilFunc(GL_EQUAL, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glColor3f(1.0, 1.0, 0.0);
        quad();
        glEnable(GL_TEXTURE_2D);
        glColor3f(1.0, 1.0, 1.0);
        assert_eq!(c.pixel(3, 8), [255, 255, 0, 255]);
        let want = if alpha_test {
            [51, 102, 153, 255]
        } else {
            [255, 255, 0, 255]
        };
        assert_eq!(c.pixel(12, 8), want);
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
}

/// A small triangle's rows are shaded together, as one span of fragments; a polygon
/// stipple of ones lets every fragment through but keeps the rows one at a time. Both
/// must draw the same bytes — colour, depth and stencil — for a mesh of small
/// perspective triangles under each kind of span: trilinear texturing with smooth
/// colour, two units, the over blend, stencil, flat shading to a plain write, the
/// alpha test, and a depth-only pass.
#[test]
fn rows_shaded_together_draw_what_rows_shaded_one_by_one_draw() {
    use softgl::ffi::pixels::*;
    let (w, h) = (96, 80);
    let c = Ctx::new(w, h);
    // A mipmapped 16×16 texture of varied texels on both units.
    let texels: Vec<u8> = (0..16 * 16 * 4).map(|i| ((i * 37) % 251) as u8).collect();
    let mut tex = [0u32; 2];
    unsafe { glGenTextures(2, tex.as_mut_ptr()) };
    for (u, &t) in tex.iter().enumerate() {
        glActiveTexture(GL_TEXTURE0 + u as u32);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE as i32);
        rgba_image_2d(16, 16, &texels);
        let min = [GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST][u];
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min as i32);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR as i32);
    }
    glActiveTexture(GL_TEXTURE0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.8, 0.8, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, -0.3, -2.5);
    glRotatef(-60.0, 1.0, 0.0, 0.0);
    // 24 × 24 quads over [-2, 2]², colours and coordinates varying per vertex.
    let mesh = || {
        let n = 24;
        glBegin(GL_QUADS);
        for i in 0..n {
            for j in 0..n {
                for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                    let (a, b) = ((i + di) as f32 / n as f32, (j + dj) as f32 / n as f32);
                    glColor4f(a, b, 1.0 - a * b, 0.3 + 0.7 * a);
                    glMultiTexCoord2f(GL_TEXTURE0, 3.0 * a, 2.0 * b);
                    glMultiTexCoord2f(GL_TEXTURE1, b, a);
                    glVertex3f(4.0 * a - 2.0, 4.0 * b - 2.0, 0.2 * (a * 7.0).sin());
                }
            }
        }
        glEnd();
    };
    let ones = [0xffu8; 128];
    unsafe { softgl::ffi::primitive::glPolygonStipple(ones.as_ptr()) };
    let states: [(&str, fn()); 7] = [
        ("trilinear", || {
            glEnable(GL_TEXTURE_2D);
            glEnable(GL_DEPTH_TEST);
        }),
        ("two units", || {
            glEnable(GL_TEXTURE_2D);
            glActiveTexture(GL_TEXTURE1);
            glEnable(GL_TEXTURE_2D);
            glActiveTexture(GL_TEXTURE0);
            glEnable(GL_DEPTH_TEST);
        }),
        ("over blend", || {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glEnable(GL_DEPTH_TEST);
        }),
        ("stencil", || {
            glEnable(GL_STENCIL_TEST);
            glStencilFunc(GL_ALWAYS, 1, 0xff);
            glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
            glEnable(GL_TEXTURE_2D);
        }),
        ("flat", || {
            glShadeModel(GL_FLAT);
            glEnable(GL_DEPTH_TEST);
        }),
        ("alpha test", || {
            glEnable(GL_ALPHA_TEST);
            glAlphaFunc(GL_GREATER, 0.15);
            glEnable(GL_TEXTURE_2D);
            glEnable(GL_DEPTH_TEST);
        }),
        ("depth only", || {
            glColorMask(0, 0, 0, 0);
            glEnable(GL_DEPTH_TEST);
        }),
    ];
    for (name, set) in states {
        let draw = |stipple: bool| {
            glClearColor(0.1, 0.2, 0.3, 0.4);
            glClearStencil(0);
            glClearDepth(1.0);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
            glPushAttrib(GL_ALL_ATTRIB_BITS);
            set();
            if stipple {
                glEnable(GL_POLYGON_STIPPLE);
            }
            mesh();
            glPopAttrib();
            glFinish();
            let mut depth = vec![0u32; (w * h) as usize];
            let mut stencil = vec![0u8; (w * h) as usize];
            unsafe {
                glReadPixels(
                    0,
                    0,
                    w,
                    h,
                    GL_DEPTH_COMPONENT,
                    GL_UNSIGNED_INT,
                    depth.as_mut_ptr().cast(),
                );
                glReadPixels(
                    0,
                    0,
                    w,
                    h,
                    GL_STENCIL_INDEX,
                    GL_UNSIGNED_BYTE,
                    stencil.as_mut_ptr().cast(),
                );
            }
            (c.buf.clone(), depth, stencil)
        };
        let rows = draw(false);
        let one_by_one = draw(true);
        // Drawn: a colour other than the clear colour's, or a depth written.
        let clear = [26u8, 51, 76, 102];
        let drawn = (0..(w * h) as usize)
            .filter(|&i| rows.0[4 * i..4 * i + 4] != clear[..] || rows.1[i] != u32::MAX)
            .count();
        assert!(
            drawn > (w * h) as usize / 3,
            "{name}: the mesh covers only {drawn} pixels"
        );
        assert!(drawn < (w * h) as usize, "{name}: no background is left");
        assert!(rows.0 == one_by_one.0, "{name}: colours differ");
        assert!(rows.1 == one_by_one.1, "{name}: depths differ");
        assert!(rows.2 == one_by_one.2, "{name}: stencil differs");
    }
}

/// An axis-aligned quad at a constant λ over the whole 96² buffer, its texture
/// coordinates scaled by `k` (texels a pixel: 64·k/96) and offset off the texel centres.
fn constant_lod_quad(c: &mut Ctx, k: f32) -> Vec<u8> {
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 96.0, 0.0, 96.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor4f(0.9, 0.7, 0.45, 0.8);
    glBegin(GL_QUADS);
    for (x, y) in [(0.0f32, 0.0f32), (96.0, 0.0), (96.0, 96.0), (0.0, 96.0)] {
        glTexCoord2f(-0.37 + k * x / 96.0, 0.21 + k * y / 96.0);
        glVertex2f(x, y);
    }
    glEnd();
    glFinish();
    c.buf.clone()
}

#[test]
fn fused_modulate_gives_the_combine_image_for_every_base_format() {
    // MODULATE of one unit at a constant λ takes the rasterizer's fused path (the
    // texture's parts of each base format as `TexParts`); the same function as
    // GL_COMBINE takes the span stages of units.rs. Both sample through the fast
    // pick (whose AVX2 bilinear kernel linear8's unit test holds to the scalar
    // level's bits for every base format), so the images are the same bytes: bilinear
    // and trilinear, magnified and minified, REPEAT and CLAMP_TO_EDGE.
    let mut c = Ctx::new(96, 96);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let formats = [
        (GL_LUMINANCE, 1),
        (GL_LUMINANCE_ALPHA, 2),
        (GL_INTENSITY, 1),
        (GL_ALPHA, 1),
        (GL_RGB, 3),
        (GL_RGBA, 4),
    ];
    let mut compared = 0;
    for (internal, ch) in formats {
        let format = if internal == GL_INTENSITY {
            GL_LUMINANCE
        } else {
            internal
        };
        noise_mipmaps(internal, format, ch, (89, 53));
        glEnable(GL_TEXTURE_2D);
        for min in [GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR] {
            for wrap in [GL_REPEAT, GL_CLAMP_TO_EDGE] {
                // Magnified, then minified 2.6 and 5.3 texels a pixel (between levels).
                for k in [0.55f32, 3.9, 8.0] {
                    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min as i32);
                    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR as i32);
                    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap as i32);
                    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap as i32);
                    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE as i32);
                    let fused = constant_lod_quad(&mut c, k);
                    // MODULATE as GL_COMBINE (table 3.22 as table 3.24): the texture's
                    // colour and alpha where the base format has them.
                    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE as i32);
                    let (rgb, alpha) = match internal {
                        GL_ALPHA => (false, true),
                        GL_LUMINANCE | GL_RGB => (true, false),
                        _ => (true, true),
                    };
                    for (func, src0, src1, on) in [
                        (GL_COMBINE_RGB, GL_SOURCE0_RGB, GL_SOURCE1_RGB, rgb),
                        (GL_COMBINE_ALPHA, GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, alpha),
                    ] {
                        let (f, s0) = if on {
                            (GL_MODULATE, GL_TEXTURE)
                        } else {
                            (GL_REPLACE, GL_PRIMARY_COLOR)
                        };
                        glTexEnvi(GL_TEXTURE_ENV, func, f as i32);
                        glTexEnvi(GL_TEXTURE_ENV, src0, s0 as i32);
                        glTexEnvi(GL_TEXTURE_ENV, src1, GL_PRIMARY_COLOR as i32);
                    }
                    let general = constant_lod_quad(&mut c, k);
                    let what = format!("format {internal:#x} min {min:#x} wrap {wrap:#x} k {k}");
                    assert!(general.iter().any(|&v| v != 0), "{what}: drawn");
                    let off = fused.iter().zip(&general).filter(|(a, b)| a != b).count();
                    assert_eq!(off, 0, "{what}: {off} channels differ");
                    compared += 1;
                }
            }
        }
    }
    assert_eq!(compared, 6 * 2 * 2 * 3);
    assert_eq!(glGetError(), GL_NO_ERROR);
}
