//! Texture entry points (spec 3.8). Client images become slices sized by the unpack
//! modes before the context sees them.

use super::{client_image, image_command};
use crate::context::{Context, listed, with_current};
use crate::gl::*;

/// Proxy targets are executed at once even while a list is compiled (spec 5.4).
fn is_proxy(target: GLenum) -> bool {
    crate::texture::is_proxy_target(target)
}

/// A C array of `n` elements as a slice; empty for NULL or n ≤ 0.
///
/// # Safety
/// `p` is NULL or points to `n` elements.
unsafe fn array<'a, T>(p: *const T, n: GLsizei) -> &'a [T] {
    if p.is_null() || n <= 0 {
        return &[];
    }
    // SAFETY: per the function's contract.
    unsafe { std::slice::from_raw_parts(p, n as usize) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    with_current((), |c| {
        let Some(names) = c.gen_textures(n) else {
            return;
        };
        if textures.is_null() {
            return;
        }
        for (i, name) in names.into_iter().enumerate() {
            // SAFETY: the caller's array holds n names (GL contract).
            unsafe { textures.add(i).write_unaligned(name) };
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    with_current((), |c| {
        if n < 0 {
            return c.error(GL_INVALID_VALUE);
        }
        // SAFETY: the caller's array holds n names (GL contract).
        let names: Vec<u32> = unsafe { array(textures, n) }.to_vec();
        c.delete_textures(&names)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    listed(move |c| c.bind_texture(target, texture))
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    with_current(0, |c| c.is_texture(texture) as GLboolean)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    with_current((), |c| {
        // SAFETY: GL contract for glTexImage1D's pixels.
        let data = unsafe { client_image(c, pixels, 1, [width, 1, 1], format, type_) };
        image_command(c, is_proxy(target), data, move |c, data| {
            c.tex_image(
                1,
                target,
                level,
                internalformat,
                width,
                1,
                1,
                border,
                format,
                type_,
                data,
            )
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    with_current((), |c| {
        // SAFETY: GL contract for glTexImage2D's pixels.
        let data = unsafe { client_image(c, pixels, 2, [width, height, 1], format, type_) };
        image_command(c, is_proxy(target), data, move |c, data| {
            c.tex_image(
                2,
                target,
                level,
                internalformat,
                width,
                height,
                1,
                border,
                format,
                type_,
                data,
            )
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    with_current((), |c| {
        // SAFETY: GL contract for glTexSubImage1D's pixels.
        let data = unsafe { client_image(c, pixels, 1, [width, 1, 1], format, type_) };
        image_command(c, is_proxy(target), data, move |c, data| {
            c.tex_sub_image(
                1,
                target,
                level,
                [xoffset, 0, 0],
                [width, 1, 1],
                format,
                type_,
                data,
            )
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    with_current((), |c| {
        // SAFETY: GL contract for glTexSubImage2D's pixels.
        let data = unsafe { client_image(c, pixels, 2, [width, height, 1], format, type_) };
        image_command(c, is_proxy(target), data, move |c, data| {
            c.tex_sub_image(
                2,
                target,
                level,
                [xoffset, yoffset, 0],
                [width, height, 1],
                format,
                type_,
                data,
            )
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    listed(move |c| {
        // The border colour takes the value as Mesa does, (param, 0, 0, 0); the scalar
        // forms cannot set TEXTURE_SWIZZLE_RGBA (3.8.4).
        if pname == GL_TEXTURE_BORDER_COLOR {
            return c.tex_parameter(target, pname, &super::lighting::scalar(param), None);
        }
        if param_count(pname) != 1 {
            return c.error(GL_INVALID_ENUM);
        }
        c.tex_parameter(target, pname, &[param], None)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) {
    listed(move |c| {
        if pname == GL_TEXTURE_BORDER_COLOR {
            let i = super::lighting::scalar(param);
            return c.tex_parameter(target, pname, &i.map(|v| v as f32), Some(&i));
        }
        if param_count(pname) != 1 {
            return c.error(GL_INVALID_ENUM);
        }
        c.tex_parameter(target, pname, &[param as f32], Some(&[param]))
    })
}
/// Values a texture parameter takes: four for the border colour and
/// TEXTURE_SWIZZLE_RGBA, one otherwise.
pub(crate) fn param_count(pname: GLenum) -> usize {
    if matches!(pname, GL_TEXTURE_BORDER_COLOR | GL_TEXTURE_SWIZZLE_RGBA) {
        4
    } else {
        1
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: GL promises the parameter's values behind params.
    let v = unsafe { array(params, param_count(pname) as GLsizei) }.to_vec();
    if v.is_empty() {
        return;
    }
    listed(move |c| c.tex_parameter(target, pname, &v, None))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: GL promises the parameter's values behind params.
    let v = unsafe { array(params, param_count(pname) as GLsizei) }.to_vec();
    if v.is_empty() {
        return;
    }
    let f: Vec<f32> = v.iter().map(|&i| i as f32).collect();
    listed(move |c| c.tex_parameter(target, pname, &f, Some(&v)))
}

/// Write up to `n` query results through `out`.
///
/// # Safety
/// `out` is NULL or has room for the values of the query (GL contract).
unsafe fn put<T>(out: *mut T, vals: Option<Vec<T>>) {
    let Some(vals) = vals else { return };
    if out.is_null() {
        return;
    }
    for (i, v) in vals.into_iter().enumerate() {
        // SAFETY: per the function's contract.
        unsafe { out.add(i).write_unaligned(v) };
    }
}

/// [`put`] of a float query's values in the integer form `to_int` gives them.
///
/// # Safety
/// As for [`put`].
unsafe fn put_ints(out: *mut GLint, pname: GLenum, vals: Option<Vec<f32>>) {
    // SAFETY: the caller's promise.
    unsafe {
        put(
            out,
            vals.map(|v| v.into_iter().map(|x| to_int(pname, x)).collect()),
        )
    }
}

/// Integer form of a texture query: colours map like glGetIntegerv's, enums stay exact.
fn to_int(pname: GLenum, v: f32) -> GLint {
    if matches!(pname, GL_TEXTURE_BORDER_COLOR | GL_TEXTURE_ENV_COLOR) {
        crate::commands::get::Val::C(v as f64).as_int()
    } else {
        v.round() as GLint
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let v = with_current(None, |c| c.get_tex_parameter(target, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put(params, v) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let v = with_current(None, |c| c.get_tex_parameter(target, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put_ints(params, pname, v) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexLevelParameterfv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLfloat,
) {
    let v = with_current(None, |c| c.get_tex_level_parameter(target, level, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put(params, v) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexLevelParameteriv(
    target: GLenum,
    level: GLint,
    pname: GLenum,
    params: *mut GLint,
) {
    let v = with_current(None, |c| c.get_tex_level_parameter(target, level, pname));
    // SAFETY: forwarded GL contract.
    unsafe {
        put(
            params,
            v.map(|v| v.into_iter().map(|x| x.round() as GLint).collect()),
        )
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) {
    listed(move |c| c.tex_env(target, pname, &[param]))
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) {
    listed(move |c| c.tex_env(target, pname, &[param as f32]))
}
pub(crate) fn env_count(pname: GLenum) -> usize {
    if pname == GL_TEXTURE_ENV_COLOR { 4 } else { 1 }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: GL promises the parameter's values behind params.
    let v = unsafe { array(params, env_count(pname) as GLsizei) }.to_vec();
    if !v.is_empty() {
        listed(move |c| c.tex_env(target, pname, &v))
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: GL promises the parameter's values behind params.
    let v = unsafe { array(params, env_count(pname) as GLsizei) };
    // Integer colours map to [-1, 1] linearly (spec 2.14: like glColor*i).
    let f: Vec<f32> = if pname == GL_TEXTURE_ENV_COLOR {
        v.iter()
            .map(|&i| ((2.0 * i as f64 + 1.0) / 4294967295.0) as f32)
            .collect()
    } else {
        v.iter().map(|&i| i as f32).collect()
    };
    if !f.is_empty() {
        listed(move |c| c.tex_env(target, pname, &f))
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexEnvfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    let v = with_current(None, |c| c.get_tex_env(target, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put(params, v) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexEnviv(target: GLenum, pname: GLenum, params: *mut GLint) {
    let v = with_current(None, |c| c.get_tex_env(target, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put_ints(params, pname, v) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glAreTexturesResident(
    n: GLsizei,
    textures: *const GLuint,
    residences: *mut GLboolean,
) -> GLboolean {
    with_current(0, |c| {
        if n < 0 {
            c.error(GL_INVALID_VALUE);
            return 0;
        }
        // SAFETY: the caller's array holds n names (GL contract).
        let names = unsafe { array(textures, n) }.to_vec();
        // Every texture is resident: GL_TRUE, and `residences` is left alone (spec 3.8.12).
        let _ = residences;
        c.are_textures_resident(&names).is_some() as GLboolean
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPrioritizeTextures(
    n: GLsizei,
    textures: *const GLuint,
    priorities: *const GLclampf,
) {
    if n < 0 {
        return listed(|c| c.error(GL_INVALID_VALUE));
    }
    // SAFETY: both arrays hold n values (GL contract).
    let (names, prios) = unsafe { (array(textures, n).to_vec(), array(priorities, n).to_vec()) };
    listed(move |c| c.prioritize_textures(&names, &prios))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexImage3D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    with_current((), |c| {
        // SAFETY: GL contract for glTexImage3D's pixels.
        let data = unsafe { client_image(c, pixels, 3, [width, height, depth], format, type_) };
        image_command(c, is_proxy(target), data, move |c, data| {
            c.tex_image(
                3,
                target,
                level,
                internalformat,
                width,
                height,
                depth,
                border,
                format,
                type_,
                data,
            )
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    pixels: *const GLvoid,
) {
    with_current((), |c| {
        // SAFETY: GL contract for glTexSubImage3D's pixels.
        let data = unsafe { client_image(c, pixels, 3, [width, height, depth], format, type_) };
        image_command(c, is_proxy(target), data, move |c, data| {
            c.tex_sub_image(
                3,
                target,
                level,
                [xoffset, yoffset, zoffset],
                [width, height, depth],
                format,
                type_,
                data,
            )
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexImage1D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    border: GLint,
) {
    listed(move |c| {
        c.copy_tex_image(
            1,
            target,
            level,
            internalformat as i32,
            x,
            y,
            width,
            1,
            border,
        )
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
) {
    listed(move |c| {
        c.copy_tex_image(
            2,
            target,
            level,
            internalformat as i32,
            x,
            y,
            width,
            height,
            border,
        )
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexSubImage1D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    listed(move |c| c.copy_tex_sub_image(1, target, level, [xoffset, 0, 0], x, y, width, 1))
}
#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    listed(move |c| {
        c.copy_tex_sub_image(2, target, level, [xoffset, yoffset, 0], x, y, width, height)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glCopyTexSubImage3D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    zoffset: GLint,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    listed(move |c| {
        c.copy_tex_sub_image(
            3,
            target,
            level,
            [xoffset, yoffset, zoffset],
            x,
            y,
            width,
            height,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexImage(
    target: GLenum,
    level: GLint,
    format: GLenum,
    type_: GLenum,
    pixels: *mut GLvoid,
) {
    with_current((), |c| {
        c.get_tex_image(target, level, format, type_, pixels as usize, |n| {
            // SAFETY: GL's contract: without a pixel pack buffer, `pixels` has room for
            // the level's image under the pack modes, which spans exactly n bytes.
            (!pixels.is_null())
                .then(|| unsafe { std::slice::from_raw_parts_mut(pixels as *mut u8, n) })
        })
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    listed(move |c| c.active_texture(texture))
}

/// glMultiTexCoord{1234}{sifd}[v]: like glTexCoord, for the unit `target` names.
macro_rules! multi_tex_coord {
    ($name:ident, $namev:ident, $t:ty, $n:literal, ($($a:ident),+)) => {
        #[unsafe(no_mangle)]
        pub extern "C" fn $name(target: GLenum, $($a: $t),+) {
            let src = [$($a),+];
            let mut v = [0.0, 0.0, 0.0, 1.0];
            for (o, s) in v.iter_mut().zip(src) {
                *o = s as f32;
            }
            with_current((), |c| c.record_op(crate::commands::lists::VertexOp::MultiTexCoord(target, v)))
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $namev(target: GLenum, p: *const $t) {
            // SAFETY: GL promises $n components behind p.
            let Some(src) = (unsafe { super::read::<$t, $n>(p) }) else { return };
            let mut v = [0.0, 0.0, 0.0, 1.0];
            for (o, s) in v.iter_mut().zip(src) {
                *o = s as f32;
            }
            with_current((), |c| c.record_op(crate::commands::lists::VertexOp::MultiTexCoord(target, v)))
        }
    };
}
multi_tex_coord!(glMultiTexCoord1s, glMultiTexCoord1sv, GLshort, 1, (s));
multi_tex_coord!(glMultiTexCoord1i, glMultiTexCoord1iv, GLint, 1, (s));
multi_tex_coord!(glMultiTexCoord1f, glMultiTexCoord1fv, GLfloat, 1, (s));
multi_tex_coord!(glMultiTexCoord1d, glMultiTexCoord1dv, GLdouble, 1, (s));
multi_tex_coord!(glMultiTexCoord2s, glMultiTexCoord2sv, GLshort, 2, (s, t));
multi_tex_coord!(glMultiTexCoord2i, glMultiTexCoord2iv, GLint, 2, (s, t));
multi_tex_coord!(glMultiTexCoord2f, glMultiTexCoord2fv, GLfloat, 2, (s, t));
multi_tex_coord!(glMultiTexCoord2d, glMultiTexCoord2dv, GLdouble, 2, (s, t));
multi_tex_coord!(glMultiTexCoord3s, glMultiTexCoord3sv, GLshort, 3, (s, t, r));
multi_tex_coord!(glMultiTexCoord3i, glMultiTexCoord3iv, GLint, 3, (s, t, r));
multi_tex_coord!(glMultiTexCoord3f, glMultiTexCoord3fv, GLfloat, 3, (s, t, r));
multi_tex_coord!(
    glMultiTexCoord3d,
    glMultiTexCoord3dv,
    GLdouble,
    3,
    (s, t, r)
);
multi_tex_coord!(
    glMultiTexCoord4s,
    glMultiTexCoord4sv,
    GLshort,
    4,
    (s, t, r, q)
);
multi_tex_coord!(
    glMultiTexCoord4i,
    glMultiTexCoord4iv,
    GLint,
    4,
    (s, t, r, q)
);
multi_tex_coord!(
    glMultiTexCoord4f,
    glMultiTexCoord4fv,
    GLfloat,
    4,
    (s, t, r, q)
);
multi_tex_coord!(
    glMultiTexCoord4d,
    glMultiTexCoord4dv,
    GLdouble,
    4,
    (s, t, r, q)
);

// ---- compressed textures (1.3): OpenGL contexts support no compressed internal
// format, so GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0 and each command answers as the
// spec says for a format it does not support (section 3.8.3). OpenGL ES contexts take
// the ten paletted formats of OES_compressed_paletted_texture in glCompressedTexImage2D,
// decoded at upload into uncompressed RGB or RGBA levels.

/// glCompressedTexImage2D of a paletted format in an OpenGL ES context: each level the
/// data holds through glTexImage2D's path, with the decoded texels read under the
/// default unpack modes (alignment 1).
#[allow(clippy::too_many_arguments)]
fn paletted_image(
    c: &mut Context,
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    size: [GLsizei; 2],
    border: GLint,
    image_size: GLsizei,
    data: Option<&[u8]>,
) {
    if !c.outside_begin() {
        return;
    }
    // ES 1.1 has 2D textures only.
    if target != GL_TEXTURE_2D {
        return c.error(GL_INVALID_ENUM);
    }
    let p = match crate::texture::decode_paletted(
        internalformat,
        level,
        size[0],
        size[1],
        border,
        image_size,
        data,
    ) {
        Ok(p) => p,
        Err(e) => return c.error(e),
    };
    let saved = c.state.unpack;
    c.state.unpack = crate::pixel::PixelStore {
        alignment: 1,
        ..Default::default()
    };
    for (i, l) in p.levels.iter().enumerate() {
        c.tex_image(
            2,
            target,
            i as i32,
            p.internal_format as i32,
            l.width,
            l.height,
            1,
            0,
            p.format,
            p.type_,
            Some(&l.texels),
        );
    }
    c.state.unpack = saved;
}

fn compressed_image(
    c: &mut Context,
    dims: u8,
    target: GLenum,
    level: GLint,
    size: [GLsizei; 3],
    border: GLint,
    image_size: GLsizei,
) {
    // ARB_texture_rectangle 3.8.3: rectangle textures are never compressed.
    let e = if crate::texture::target_dims(target) != Some(dims)
        || crate::texture::is_rectangle_target(target)
    {
        GL_INVALID_ENUM
    } else if level < 0 || size.iter().any(|&s| s < 0) || border != 0 || image_size < 0 {
        GL_INVALID_VALUE
    } else {
        // No internal format is a supported specific compressed format.
        GL_INVALID_ENUM
    };
    if c.outside_begin() {
        c.error(e);
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage1D(
    target: GLenum,
    level: GLint,
    _internalformat: GLenum,
    width: GLsizei,
    border: GLint,
    image_size: GLsizei,
    _data: *const GLvoid,
) {
    listed(move |c| compressed_image(c, 1, target, level, [width, 1, 1], border, image_size))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glCompressedTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    image_size: GLsizei,
    data: *const GLvoid,
) {
    with_current((), |c| {
        if !(c.es1 && crate::texture::is_paletted_format(internalformat)) {
            return c.record(move |c| {
                compressed_image(c, 2, target, level, [width, height, 1], border, image_size)
            });
        }
        let n = image_size.max(0) as usize;
        // SAFETY: GL contract: data spans image_size bytes (or is an unpack buffer offset).
        let bytes = unsafe { super::unpack_source(c, data, n, 1) };
        image_command(c, false, bytes, move |c, data| {
            paletted_image(
                c,
                target,
                level,
                internalformat,
                [width, height],
                border,
                image_size,
                data,
            )
        })
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexImage3D(
    target: GLenum,
    level: GLint,
    _internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    border: GLint,
    image_size: GLsizei,
    _data: *const GLvoid,
) {
    listed(move |c| {
        compressed_image(
            c,
            3,
            target,
            level,
            [width, height, depth],
            border,
            image_size,
        )
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage1D(
    target: GLenum,
    level: GLint,
    _xoffset: GLint,
    width: GLsizei,
    _format: GLenum,
    image_size: GLsizei,
    _data: *const GLvoid,
) {
    listed(move |c| compressed_image(c, 1, target, level, [width, 1, 1], 0, image_size))
}
#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage2D(
    target: GLenum,
    level: GLint,
    _xoffset: GLint,
    _yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    image_size: GLsizei,
    _data: *const GLvoid,
) {
    listed(move |c| {
        // OES_compressed_paletted_texture: paletted images cannot be modified.
        if c.es1 && crate::texture::is_paletted_format(format) {
            if c.outside_begin() {
                c.error(GL_INVALID_OPERATION);
            }
            return;
        }
        compressed_image(c, 2, target, level, [width, height, 1], 0, image_size)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glCompressedTexSubImage3D(
    target: GLenum,
    level: GLint,
    _xoffset: GLint,
    _yoffset: GLint,
    _zoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    _format: GLenum,
    image_size: GLsizei,
    _data: *const GLvoid,
) {
    listed(move |c| compressed_image(c, 3, target, level, [width, height, depth], 0, image_size))
}
#[unsafe(no_mangle)]
pub extern "C" fn glGetCompressedTexImage(target: GLenum, level: GLint, _img: *mut GLvoid) {
    with_current((), |c| {
        let e = if crate::texture::target_dims(target).is_none()
            || crate::texture::is_proxy_target(target)
        {
            GL_INVALID_ENUM
        } else if level < 0 {
            GL_INVALID_VALUE
        } else {
            // No image is ever stored compressed (spec 6.1.4).
            GL_INVALID_OPERATION
        };
        if c.outside_begin() {
            c.error(e);
        }
    })
}

// ---- texture coordinate generation (spec 2.11.4) ----

#[unsafe(no_mangle)]
pub extern "C" fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) {
    let v = super::lighting::scalar(param as f32);
    listed(move |c| c.tex_gen(coord, pname, &v))
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) {
    let v = super::lighting::scalar(param);
    listed(move |c| c.tex_gen(coord, pname, &v))
}
#[unsafe(no_mangle)]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    let v = super::lighting::scalar(param as f32);
    listed(move |c| c.tex_gen(coord, pname, &v))
}
/// Values a glTexGen*v parameter takes: four for a plane, one for the mode.
fn gen_count(pname: GLenum) -> GLsizei {
    if matches!(pname, GL_OBJECT_PLANE | GL_EYE_PLANE) {
        4
    } else {
        1
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: GL promises the parameter's values behind params.
    let v: Vec<f32> = unsafe { array(params, gen_count(pname)) }
        .iter()
        .map(|&i| i as f32)
        .collect();
    if !v.is_empty() {
        listed(move |c| c.tex_gen(coord, pname, &v))
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: GL promises the parameter's values behind params.
    let v = unsafe { array(params, gen_count(pname)) }.to_vec();
    if !v.is_empty() {
        listed(move |c| c.tex_gen(coord, pname, &v))
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    // SAFETY: GL promises the parameter's values behind params.
    let v: Vec<f32> = unsafe { array(params, gen_count(pname)) }
        .iter()
        .map(|&d| d as f32)
        .collect();
    if !v.is_empty() {
        listed(move |c| c.tex_gen(coord, pname, &v))
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexGeniv(coord: GLenum, pname: GLenum, params: *mut GLint) {
    let v = with_current(None, |c| c.get_tex_gen(coord, pname));
    // SAFETY: forwarded GL contract.
    unsafe {
        put(
            params,
            v.map(|v| v.into_iter().map(|x| x.round() as GLint).collect()),
        )
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexGenfv(coord: GLenum, pname: GLenum, params: *mut GLfloat) {
    let v = with_current(None, |c| c.get_tex_gen(coord, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put(params, v.map(|v| v.into_iter().map(|x| x as f32).collect())) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexGendv(coord: GLenum, pname: GLenum, params: *mut GLdouble) {
    let v = with_current(None, |c| c.get_tex_gen(coord, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put(params, v) }
}

// ---- sampler objects (ARB_sampler_objects) ----
// GenSamplers and DeleteSamplers are never compiled into display lists (the extension's
// chapter 5 addition), nor are the queries; BindSampler and SamplerParameter are.

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGenSamplers(count: GLsizei, samplers: *mut GLuint) {
    with_current((), |c| {
        let Some(names) = c.gen_samplers(count) else {
            return;
        };
        if samplers.is_null() {
            return;
        }
        for (i, name) in names.into_iter().enumerate() {
            // SAFETY: the caller's array holds count names (GL contract).
            unsafe { samplers.add(i).write_unaligned(name) };
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glDeleteSamplers(count: GLsizei, samplers: *const GLuint) {
    // SAFETY: the caller's array holds count names (GL contract).
    let names: Vec<u32> = unsafe { array(samplers, count) }.to_vec();
    with_current((), |c| c.delete_samplers(count, &names))
}

#[unsafe(no_mangle)]
pub extern "C" fn glIsSampler(sampler: GLuint) -> GLboolean {
    with_current(0, |c| c.is_sampler(sampler) as GLboolean)
}

#[unsafe(no_mangle)]
pub extern "C" fn glBindSampler(unit: GLuint, sampler: GLuint) {
    listed(move |c| c.bind_sampler(unit, sampler))
}

use crate::commands::samplers::ParamKind;

#[unsafe(no_mangle)]
pub extern "C" fn glSamplerParameterf(sampler: GLuint, pname: GLenum, param: GLfloat) {
    listed(move |c| {
        if param_count(pname) != 1 {
            return c.error(GL_INVALID_ENUM);
        }
        c.sampler_parameter(sampler, pname, &[param], &[], ParamKind::Float)
    })
}
#[unsafe(no_mangle)]
pub extern "C" fn glSamplerParameteri(sampler: GLuint, pname: GLenum, param: GLint) {
    listed(move |c| {
        if param_count(pname) != 1 {
            return c.error(GL_INVALID_ENUM);
        }
        c.sampler_parameter(sampler, pname, &[], &[param], ParamKind::Int)
    })
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSamplerParameterfv(
    sampler: GLuint,
    pname: GLenum,
    params: *const GLfloat,
) {
    // SAFETY: GL promises the parameter's values behind params.
    let v = unsafe { array(params, param_count(pname) as GLsizei) }.to_vec();
    if v.is_empty() {
        return;
    }
    listed(move |c| c.sampler_parameter(sampler, pname, &v, &[], ParamKind::Float))
}
/// SamplerParameteriv and SamplerParameterI{i,ui}v.
///
/// # Safety
/// `params` is NULL or holds the parameter's values.
unsafe fn sampler_parameter_ints(
    sampler: GLuint,
    pname: GLenum,
    params: *const GLint,
    kind: ParamKind,
) {
    // SAFETY: the caller's promise.
    let v = unsafe { array(params, param_count(pname) as GLsizei) }.to_vec();
    if v.is_empty() {
        return;
    }
    listed(move |c| c.sampler_parameter(sampler, pname, &[], &v, kind))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSamplerParameteriv(
    sampler: GLuint,
    pname: GLenum,
    params: *const GLint,
) {
    // SAFETY: GL promises the parameter's values behind params.
    unsafe { sampler_parameter_ints(sampler, pname, params, ParamKind::Int) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSamplerParameterIiv(
    sampler: GLuint,
    pname: GLenum,
    params: *const GLint,
) {
    // SAFETY: GL promises the parameter's values behind params.
    unsafe { sampler_parameter_ints(sampler, pname, params, ParamKind::PureInt) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glSamplerParameterIuiv(
    sampler: GLuint,
    pname: GLenum,
    params: *const GLuint,
) {
    // SAFETY: GL promises the parameter's values behind params; u32 and i32 share a
    // layout (values past i32::MAX are invalid enums either way).
    unsafe { sampler_parameter_ints(sampler, pname, params.cast(), ParamKind::PureInt) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetSamplerParameterfv(
    sampler: GLuint,
    pname: GLenum,
    params: *mut GLfloat,
) {
    let v = with_current(None, |c| c.get_sampler_parameter(sampler, pname, false));
    // SAFETY: forwarded GL contract.
    unsafe { put(params, v.and_then(|r| r.ok())) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetSamplerParameteriv(
    sampler: GLuint,
    pname: GLenum,
    params: *mut GLint,
) {
    let v = with_current(None, |c| c.get_sampler_parameter(sampler, pname, false));
    // SAFETY: forwarded GL contract.
    unsafe { put_ints(params, pname, v.and_then(|r| r.ok())) }
}
/// GetSamplerParameterI{i,ui}v: the border colour as SamplerParameterI*v stored it,
/// the rest as GetSamplerParameteriv.
fn sampler_parameter_pure_ints(sampler: GLuint, pname: GLenum) -> Option<Vec<GLint>> {
    let v = with_current(None, |c| c.get_sampler_parameter(sampler, pname, true))?;
    Some(match v {
        Err(ints) => ints,
        Ok(f) => f.into_iter().map(|x| to_int(pname, x)).collect(),
    })
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetSamplerParameterIiv(
    sampler: GLuint,
    pname: GLenum,
    params: *mut GLint,
) {
    // SAFETY: forwarded GL contract.
    unsafe { put(params, sampler_parameter_pure_ints(sampler, pname)) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetSamplerParameterIuiv(
    sampler: GLuint,
    pname: GLenum,
    params: *mut GLuint,
) {
    let v = sampler_parameter_pure_ints(sampler, pname);
    // SAFETY: forwarded GL contract.
    unsafe {
        put(
            params,
            v.map(|v| v.into_iter().map(|x| x as GLuint).collect()),
        )
    }
}
