//! Sampler objects (ARB_sampler_objects) and texture swizzle (ARB_texture_swizzle)
//! through the C entry points: names, binding, parameters and their errors, a bound
//! sampler replacing the texture's sampling state (completeness included), sharing,
//! glPushAttrib, display lists; swizzled texels on both texture paths.

mod common;
use common::ctx::*;

use softgl::ffi::immediate::*;
use softgl::ffi::lists::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;
use softgl::osmesa::*;

fn error() -> GLenum {
    glGetError()
}

fn gen_sampler() -> u32 {
    let mut s = 0;
    unsafe { glGenSamplers(1, &mut s) };
    s
}

fn sampler_i(s: u32, pname: GLenum) -> Vec<i32> {
    let mut v = [i32::MIN; 4];
    unsafe { glGetSamplerParameteriv(s, pname, v.as_mut_ptr()) };
    v.into_iter().take_while(|&x| x != i32::MIN).collect()
}

fn sampler_f(s: u32, pname: GLenum) -> Vec<f32> {
    let mut v = [f32::NAN; 4];
    unsafe { glGetSamplerParameterfv(s, pname, v.as_mut_ptr()) };
    v.into_iter().take_while(|x| !x.is_nan()).collect()
}

fn tex_i(pname: GLenum) -> Vec<i32> {
    let mut v = [i32::MIN; 4];
    unsafe { glGetTexParameteriv(GL_TEXTURE_2D, pname, v.as_mut_ptr()) };
    v.into_iter().take_while(|&x| x != i32::MIN).collect()
}

/// A 2D texture whose level l (sizes 8, 4, 2, 1) is filled with `colors[l]`; only the
/// first `levels` levels are specified. Filters NEAREST_MIPMAP_NEAREST / NEAREST.
fn mip_texture(levels: usize, colors: &[[u8; 4]]) -> u32 {
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    for (l, c) in colors.iter().enumerate().take(levels) {
        let w = 8 >> l;
        let px: Vec<u8> = (0..w * w).flat_map(|_| *c).collect();
        unsafe {
            glTexImage2D(
                GL_TEXTURE_2D,
                l as i32,
                GL_RGBA as i32,
                w,
                w,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                px.as_ptr().cast(),
            )
        };
    }
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_MIN_FILTER,
        GL_NEAREST_MIPMAP_NEAREST as i32,
    );
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_2D);
    t
}

const LEVEL_COLORS: [[u8; 4]; 4] = [
    [255, 0, 0, 255],
    [0, 255, 0, 255],
    [0, 0, 255, 255],
    [255, 255, 0, 255],
];

/// Draw the 8×8 texture over an 8×8 window (λ = 0) with white vertex colour.
fn draw(c: &mut Ctx) -> [u8; 4] {
    ortho(c);
    glColor4f(1.0, 1.0, 1.0, 1.0);
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        glTexCoord2f(x, y);
        glVertex2f(x * c.w as f32, y * c.h as f32);
    }
    glEnd();
    c.pixel(3, 3)
}

#[test]
fn names_come_from_gen_samplers_and_go_with_delete() {
    let _c = Ctx::new(4, 4);
    let mut s = [0u32; 4];
    unsafe { glGenSamplers(4, s.as_mut_ptr()) };
    assert_eq!(error(), GL_NO_ERROR);
    for (i, &n) in s.iter().enumerate() {
        assert_ne!(n, 0);
        assert!(!s[..i].contains(&n));
        assert_eq!(glIsSampler(n), 1);
    }
    assert_eq!(glIsSampler(0), 0);
    assert_eq!(glIsSampler(12345), 0);
    unsafe { glDeleteSamplers(2, s.as_ptr()) };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(glIsSampler(s[0]), 0);
    assert_eq!(glIsSampler(s[1]), 0);
    assert_eq!(glIsSampler(s[2]), 1);
    // Unused names and 0 are ignored.
    unsafe { glDeleteSamplers(3, [0u32, 999_999, s[0]].as_ptr()) };
    assert_eq!(error(), GL_NO_ERROR);
    // Negative counts.
    unsafe { glGenSamplers(-1, s.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glDeleteSamplers(-1, s.as_ptr()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    assert_eq!(glIsSampler(s[2]), 1);
    // Zero names, NULL arrays: nothing happens.
    unsafe { glGenSamplers(0, std::ptr::null_mut()) };
    unsafe { glDeleteSamplers(2, std::ptr::null()) };
    assert_eq!(error(), GL_NO_ERROR);
    // Inside glBegin/glEnd.
    glBegin(GL_POINTS);
    assert_eq!(glIsSampler(s[2]), 0);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
}

#[test]
fn bind_sampler_checks_unit_and_name_and_sampler_binding_follows_the_active_unit() {
    let _c = Ctx::new(4, 4);
    let (a, b) = (gen_sampler(), gen_sampler());
    assert_eq!(integer(GL_SAMPLER_BINDING), vec![0]);
    glBindSampler(0, a);
    glBindSampler(1, b);
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(integer(GL_SAMPLER_BINDING), vec![a as i32]);
    glActiveTexture(GL_TEXTURE1);
    assert_eq!(integer(GL_SAMPLER_BINDING), vec![b as i32]);
    glActiveTexture(GL_TEXTURE0);
    // Units past the last: INVALID_VALUE; binding unchanged.
    let units = integer(GL_MAX_TEXTURE_UNITS)[0] as u32;
    glBindSampler(units, b);
    assert_eq!(error(), GL_INVALID_VALUE);
    glBindSampler(u32::MAX, b);
    assert_eq!(error(), GL_INVALID_VALUE);
    glBindSampler(units - 1, b);
    assert_eq!(error(), GL_NO_ERROR);
    // A name GenSamplers never returned: INVALID_OPERATION.
    glBindSampler(0, 777_777);
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(integer(GL_SAMPLER_BINDING), vec![a as i32]);
    // Deleting a bound sampler unbinds it from every unit; its name is then invalid.
    unsafe { glDeleteSamplers(1, &b) };
    glActiveTexture(GL_TEXTURE1);
    assert_eq!(integer(GL_SAMPLER_BINDING), vec![0]);
    glActiveTexture(GL_TEXTURE0);
    glBindSampler(1, b);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glBindSampler(0, 0);
    assert_eq!(integer(GL_SAMPLER_BINDING), vec![0]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn sampler_parameters_start_at_table_6_23_and_round_trip() {
    let _c = Ctx::new(4, 4);
    let s = gen_sampler();
    let e = |v: GLenum| vec![v as i32];
    assert_eq!(sampler_i(s, GL_TEXTURE_WRAP_S), e(GL_REPEAT));
    assert_eq!(sampler_i(s, GL_TEXTURE_WRAP_T), e(GL_REPEAT));
    assert_eq!(sampler_i(s, GL_TEXTURE_WRAP_R), e(GL_REPEAT));
    assert_eq!(
        sampler_i(s, GL_TEXTURE_MIN_FILTER),
        e(GL_NEAREST_MIPMAP_LINEAR)
    );
    assert_eq!(sampler_i(s, GL_TEXTURE_MAG_FILTER), e(GL_LINEAR));
    assert_eq!(sampler_f(s, GL_TEXTURE_BORDER_COLOR), vec![0.0; 4]);
    assert_eq!(sampler_f(s, GL_TEXTURE_MIN_LOD), vec![-1000.0]);
    assert_eq!(sampler_f(s, GL_TEXTURE_MAX_LOD), vec![1000.0]);
    assert_eq!(sampler_f(s, GL_TEXTURE_LOD_BIAS), vec![0.0]);
    assert_eq!(sampler_i(s, GL_TEXTURE_COMPARE_MODE), e(GL_NONE));
    assert_eq!(sampler_i(s, GL_TEXTURE_COMPARE_FUNC), e(GL_LEQUAL));

    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE as i32);
    glSamplerParameterf(s, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT as f32);
    unsafe { glSamplerParameteriv(s, GL_TEXTURE_WRAP_R, &(GL_CLAMP_TO_BORDER as i32)) };
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR as i32);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glSamplerParameterf(s, GL_TEXTURE_MIN_LOD, 1.5);
    unsafe { glSamplerParameterfv(s, GL_TEXTURE_MAX_LOD, &2.5) };
    glSamplerParameterf(s, GL_TEXTURE_LOD_BIAS, -0.75);
    glSamplerParameteri(s, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE as i32);
    glSamplerParameteri(s, GL_TEXTURE_COMPARE_FUNC, GL_GREATER as i32);
    unsafe { glSamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, [0.25, 0.5, 2.0, -1.0].as_ptr()) };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(sampler_i(s, GL_TEXTURE_WRAP_S), e(GL_CLAMP_TO_EDGE));
    assert_eq!(sampler_i(s, GL_TEXTURE_WRAP_T), e(GL_MIRRORED_REPEAT));
    assert_eq!(sampler_i(s, GL_TEXTURE_WRAP_R), e(GL_CLAMP_TO_BORDER));
    assert_eq!(sampler_i(s, GL_TEXTURE_MIN_FILTER), e(GL_LINEAR));
    assert_eq!(sampler_i(s, GL_TEXTURE_MAG_FILTER), e(GL_NEAREST));
    assert_eq!(sampler_f(s, GL_TEXTURE_MIN_LOD), vec![1.5]);
    assert_eq!(sampler_f(s, GL_TEXTURE_MAX_LOD), vec![2.5]);
    assert_eq!(sampler_f(s, GL_TEXTURE_LOD_BIAS), vec![-0.75]);
    assert_eq!(
        sampler_i(s, GL_TEXTURE_COMPARE_MODE),
        e(GL_COMPARE_R_TO_TEXTURE)
    );
    assert_eq!(sampler_i(s, GL_TEXTURE_COMPARE_FUNC), e(GL_GREATER));
    // Colours clamp to [0, 1] as the texture's do (GL 1.5), and map to integers
    // linearly for GetSamplerParameteriv.
    assert_eq!(
        sampler_f(s, GL_TEXTURE_BORDER_COLOR),
        vec![0.25, 0.5, 1.0, 0.0]
    );
    assert_eq!(sampler_i(s, GL_TEXTURE_BORDER_COLOR)[2], i32::MAX);
    // The I forms store the border colour's integers as given.
    unsafe { glSamplerParameterIiv(s, GL_TEXTURE_BORDER_COLOR, [1, -2, 300, 0].as_ptr()) };
    let mut v = [0i32; 4];
    unsafe { glGetSamplerParameterIiv(s, GL_TEXTURE_BORDER_COLOR, v.as_mut_ptr()) };
    assert_eq!(v, [1, -2, 300, 0]);
    unsafe { glSamplerParameterIuiv(s, GL_TEXTURE_BORDER_COLOR, [7u32, 8, 9, 10].as_ptr()) };
    let mut u = [0u32; 4];
    unsafe { glGetSamplerParameterIuiv(s, GL_TEXTURE_BORDER_COLOR, u.as_mut_ptr()) };
    assert_eq!(u, [7, 8, 9, 10]);
    // ...and act as iv for the other parameters.
    unsafe { glSamplerParameterIiv(s, GL_TEXTURE_MAG_FILTER, &(GL_LINEAR as i32)) };
    unsafe { glGetSamplerParameterIuiv(s, GL_TEXTURE_MAG_FILTER, u.as_mut_ptr()) };
    assert_eq!(u[0], GL_LINEAR);
    assert_eq!(error(), GL_NO_ERROR);
    // The texture's own parameters are untouched.
    glBindTexture(GL_TEXTURE_2D, 0);
    assert_eq!(tex_i(GL_TEXTURE_MAG_FILTER), e(GL_LINEAR));
    assert_eq!(tex_i(GL_TEXTURE_WRAP_S), e(GL_REPEAT));
}

#[test]
fn sampler_parameter_errors() {
    let _c = Ctx::new(4, 4);
    let s = gen_sampler();
    // Texture state that is not sampler state: INVALID_ENUM.
    for pname in [
        GL_TEXTURE_BASE_LEVEL,
        GL_TEXTURE_MAX_LEVEL,
        GL_DEPTH_TEXTURE_MODE,
        GL_TEXTURE_PRIORITY,
        GL_GENERATE_MIPMAP,
        GL_TEXTURE_SWIZZLE_R,
        GL_TEXTURE_RESIDENT,
        0,
        GL_TEXTURE_2D,
    ] {
        glSamplerParameteri(s, pname, 0);
        assert_eq!(error(), GL_INVALID_ENUM, "set {pname:#x}");
        let mut v = [-5i32; 4];
        unsafe { glGetSamplerParameteriv(s, pname, v.as_mut_ptr()) };
        assert_eq!(error(), GL_INVALID_ENUM, "get {pname:#x}");
        assert_eq!(v[0], -5);
    }
    // Bad values: TexParameter's errors, nothing changed.
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_LINEAR as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glSamplerParameterf(s, GL_TEXTURE_MIN_FILTER, GL_NEAREST as f32 + 0.5);
    assert_eq!(error(), GL_INVALID_ENUM);
    glSamplerParameteri(s, GL_TEXTURE_COMPARE_FUNC, GL_ZERO as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(sampler_i(s, GL_TEXTURE_WRAP_S), vec![GL_REPEAT as i32]);
    assert_eq!(sampler_i(s, GL_TEXTURE_MAG_FILTER), vec![GL_LINEAR as i32]);
    // The border colour has four values: the scalar forms cannot set it.
    glSamplerParameterf(s, GL_TEXTURE_BORDER_COLOR, 1.0);
    assert_eq!(error(), GL_INVALID_ENUM);
    // Names that are not sampler objects: INVALID_OPERATION, for sets and gets.
    for name in [0, 4242] {
        glSamplerParameteri(name, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
        assert_eq!(error(), GL_INVALID_OPERATION);
        let mut f = [-5.0f32; 4];
        unsafe { glGetSamplerParameterfv(name, GL_TEXTURE_MAG_FILTER, f.as_mut_ptr()) };
        assert_eq!(error(), GL_INVALID_OPERATION);
        assert_eq!(f[0], -5.0);
        let mut u = [5u32; 4];
        unsafe { glGetSamplerParameterIuiv(name, GL_TEXTURE_BORDER_COLOR, u.as_mut_ptr()) };
        assert_eq!(error(), GL_INVALID_OPERATION);
        assert_eq!(u, [5; 4]);
    }
    // NULL value arrays are ignored, NULL results are not written.
    unsafe { glSamplerParameteriv(s, GL_TEXTURE_MAG_FILTER, std::ptr::null()) };
    unsafe { glGetSamplerParameteriv(s, GL_TEXTURE_MAG_FILTER, std::ptr::null_mut()) };
    assert_eq!(error(), GL_NO_ERROR);
    // Inside glBegin/glEnd.
    glBegin(GL_POINTS);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(sampler_i(s, GL_TEXTURE_MAG_FILTER), vec![GL_LINEAR as i32]);
}

#[test]
fn a_bound_sampler_replaces_the_textures_sampling_state() {
    let mut c = Ctx::new(8, 8);
    mip_texture(4, &LEVEL_COLORS);
    assert_eq!(draw(&mut c), LEVEL_COLORS[0]);
    let s: Vec<u32> = (0..4).map(|_| gen_sampler()).collect();
    for (l, &n) in s.iter().enumerate() {
        glSamplerParameteri(n, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST as i32);
        glSamplerParameteri(n, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
        glSamplerParameterf(n, GL_TEXTURE_MIN_LOD, l as f32);
        glSamplerParameterf(n, GL_TEXTURE_MAX_LOD, l as f32);
    }
    for (l, &n) in s.iter().enumerate() {
        glBindSampler(0, n);
        assert_eq!(draw(&mut c), LEVEL_COLORS[l], "sampler for level {l}");
    }
    // Changing the bound sampler changes what the unit samples; TexParameter does not.
    glSamplerParameterf(s[3], GL_TEXTURE_MIN_LOD, 2.0);
    glSamplerParameterf(s[3], GL_TEXTURE_MAX_LOD, 2.0);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.0);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1.0);
    assert_eq!(draw(&mut c), LEVEL_COLORS[2]);
    // The LOD bias is sampler state too.
    glSamplerParameterf(s[0], GL_TEXTURE_MAX_LOD, 1000.0);
    glSamplerParameterf(s[0], GL_TEXTURE_LOD_BIAS, 3.0);
    glBindSampler(0, s[0]);
    assert_eq!(draw(&mut c), LEVEL_COLORS[3]);
    // Unbound: the texture's own state again (its LOD clamp to level 1).
    glBindSampler(0, 0);
    assert_eq!(draw(&mut c), LEVEL_COLORS[1]);
    // Deleting the bound sampler unbinds it.
    glBindSampler(0, s[2]);
    assert_eq!(draw(&mut c), LEVEL_COLORS[2]);
    unsafe { glDeleteSamplers(1, &s[2]) };
    assert_eq!(draw(&mut c), LEVEL_COLORS[1]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn wrap_and_border_come_from_the_sampler() {
    let mut c = Ctx::new(8, 8);
    mip_texture(1, &LEVEL_COLORS);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    let s = gen_sampler();
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER as i32);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER as i32);
    unsafe { glSamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, [0.0, 0.0, 1.0, 1.0].as_ptr()) };
    glBindSampler(0, s);
    // Coordinates (2, 2): outside the texture, so the sampler's border colour.
    ortho(&c);
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        glTexCoord2f(2.0 + x * 0.01, 2.0 + y * 0.01);
        glVertex2f(x * 8.0, y * 8.0);
    }
    glEnd();
    assert_eq!(c.pixel(3, 3), [0, 0, 255, 255]);
    // Without it the texture's REPEAT wraps back inside.
    glBindSampler(0, 0);
    glBegin(GL_QUADS);
    for (x, y) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        glTexCoord2f(2.0 + x * 0.01, 2.0 + y * 0.01);
        glVertex2f(x * 8.0, y * 8.0);
    }
    glEnd();
    assert_eq!(c.pixel(3, 3), LEVEL_COLORS[0]);
}

#[test]
fn completeness_is_judged_with_the_samplers_filter() {
    let mut c = Ctx::new(8, 8);
    // Only level 0 with the texture's mipmap filter: incomplete, the unit is off.
    mip_texture(1, &LEVEL_COLORS);
    glColor4f(0.5, 0.5, 0.5, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    let white = draw(&mut c);
    assert_eq!(
        white,
        [255, 255, 255, 255],
        "incomplete: the fragment colour"
    );
    let s = gen_sampler();
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR as i32);
    glBindSampler(0, s);
    assert_eq!(
        draw(&mut c),
        LEVEL_COLORS[0],
        "complete with a non-mipmap sampler"
    );
    // And the other way: a complete texture, a sampler asking for mipmaps.
    glBindSampler(0, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    assert_eq!(draw(&mut c), LEVEL_COLORS[0]);
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR as i32);
    glBindSampler(0, s);
    assert_eq!(draw(&mut c), [255, 255, 255, 255]);
}

#[test]
fn one_sampler_on_two_units_and_samplers_per_unit() {
    let mut c = Ctx::new(8, 8);
    let t = mip_texture(4, &LEVEL_COLORS);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, t);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD as i32);
    glActiveTexture(GL_TEXTURE0);
    let s = gen_sampler();
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST as i32);
    glSamplerParameterf(s, GL_TEXTURE_MIN_LOD, 2.0);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glBindSampler(1, s);
    // Unit 0 level 0 (red) + unit 1 level 2 (blue).
    let draw2 = |c: &mut Ctx| {
        ortho(c);
        glBegin(GL_QUADS);
        for (x, y) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            glMultiTexCoord2f(GL_TEXTURE0, x, y);
            glMultiTexCoord2f(GL_TEXTURE1, x, y);
            glVertex2f(x * 8.0, y * 8.0);
        }
        glEnd();
        c.pixel(3, 3)
    };
    assert_eq!(draw2(&mut c), [255, 0, 255, 255]);
    glBindSampler(0, s);
    assert_eq!(draw2(&mut c), [0, 0, 255, 255]);
}

#[test]
fn push_and_pop_attrib_leave_sampler_bindings_and_state_alone() {
    let _c = Ctx::new(4, 4);
    let s = gen_sampler();
    glPushAttrib(GL_TEXTURE_BIT);
    glBindSampler(0, s);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glPopAttrib();
    assert_eq!(integer(GL_SAMPLER_BINDING), vec![s as i32]);
    assert_eq!(sampler_i(s, GL_TEXTURE_MAG_FILTER), vec![GL_NEAREST as i32]);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glBindSampler(0, 0);
    glPopAttrib();
    assert_eq!(integer(GL_SAMPLER_BINDING), vec![0]);
}

#[test]
fn sampler_objects_are_shared_by_a_share_group() {
    let a = Ctx::new(4, 4);
    let s = gen_sampler();
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE as i32);
    glBindSampler(0, s);
    let b = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, a.ctx);
    let mut buf = vec![0u8; 4 * 4 * 4];
    assert_eq!(
        OSMesaMakeCurrent(b, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 4, 4),
        1
    );
    assert_eq!(glIsSampler(s), 1);
    assert_eq!(
        sampler_i(s, GL_TEXTURE_WRAP_S),
        vec![GL_CLAMP_TO_EDGE as i32]
    );
    // Bindings are per context; names are not handed out twice.
    assert_eq!(integer(GL_SAMPLER_BINDING), vec![0]);
    assert_ne!(gen_sampler(), s);
    glBindSampler(2, s);
    assert_eq!(error(), GL_NO_ERROR);
    OSMesaDestroyContext(b);
    // A context outside the group does not know the name.
    let other = Ctx::new(4, 4);
    assert_eq!(glIsSampler(s), 0);
    glBindSampler(0, s);
    assert_eq!(error(), GL_INVALID_OPERATION);
    drop(other);
}

#[test]
fn bind_and_parameter_compile_into_lists_gen_and_delete_do_not() {
    let mut c = Ctx::new(8, 8);
    mip_texture(4, &LEVEL_COLORS);
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    // Executed at once, even while compiling.
    let s = gen_sampler();
    assert_ne!(s, 0);
    glBindSampler(0, s);
    glSamplerParameterf(s, GL_TEXTURE_MIN_LOD, 3.0);
    glEndList();
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(glIsSampler(s), 1);
    // The compiled commands have not run yet.
    assert_eq!(integer(GL_SAMPLER_BINDING), vec![0]);
    assert_eq!(sampler_f(s, GL_TEXTURE_MIN_LOD), vec![-1000.0]);
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST as i32);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glCallList(list);
    assert_eq!(integer(GL_SAMPLER_BINDING), vec![s as i32]);
    assert_eq!(sampler_f(s, GL_TEXTURE_MIN_LOD), vec![3.0]);
    assert_eq!(draw(&mut c), LEVEL_COLORS[3]);
    // A compiled bind of a sampler deleted since reports its error when executed.
    glBindSampler(0, 0);
    unsafe { glDeleteSamplers(1, &s) };
    glCallList(list);
    assert_eq!(error(), GL_INVALID_OPERATION);
}

// ---- ARB_texture_swizzle ----

fn texture_2x2(internal: GLenum, format: GLenum, texel: &[u8]) -> u32 {
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    let px: Vec<u8> = (0..4).flat_map(|_| texel.iter().copied()).collect();
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            internal as i32,
            2,
            2,
            0,
            format,
            GL_UNSIGNED_BYTE,
            px.as_ptr().cast(),
        )
    };
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_2D);
    t
}

fn swizzle(s: [GLenum; 4]) {
    let v = s.map(|x| x as i32);
    unsafe { glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, v.as_ptr()) };
}

/// The texture over the window, flat or with perspective (w differing per vertex);
/// unswizzled, both take the rasterizer's single-texture path, swizzled the general one.
fn draw_tex(c: &mut Ctx, perspective: bool) -> [u8; 4] {
    ortho(c);
    glColor4f(0.2, 0.4, 0.6, 0.8);
    glBegin(GL_QUADS);
    for (i, (x, y)) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
        .into_iter()
        .enumerate()
    {
        let w = if perspective { 1.0 + i as f32 } else { 1.0 };
        glTexCoord4f(x * w, y * w, 0.0, w);
        glVertex2f(x * c.w as f32, y * c.h as f32);
    }
    glEnd();
    c.pixel(1, 1)
}

#[test]
fn swizzle_parameters_default_set_and_query() {
    let _c = Ctx::new(4, 4);
    for (i, want) in [GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA]
        .into_iter()
        .enumerate()
    {
        assert_eq!(tex_i(GL_TEXTURE_SWIZZLE_R + i as u32), vec![want as i32]);
    }
    assert_eq!(
        tex_i(GL_TEXTURE_SWIZZLE_RGBA),
        [GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA].map(|x| x as i32)
    );
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R, GL_ONE as i32);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G, GL_ZERO as f32);
    unsafe { glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_B, &(GL_RED as i32)) };
    unsafe { glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A, &(GL_BLUE as f32)) };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(
        tex_i(GL_TEXTURE_SWIZZLE_RGBA),
        [GL_ONE, GL_ZERO, GL_RED, GL_BLUE].map(|x| x as i32)
    );
    let f = [GL_ALPHA, GL_BLUE, GL_GREEN, GL_RED].map(|x| x as f32);
    unsafe { glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, f.as_ptr()) };
    let mut got = [0.0f32; 4];
    unsafe { glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, got.as_mut_ptr()) };
    assert_eq!(got, f);
    assert_eq!(tex_i(GL_TEXTURE_SWIZZLE_G), vec![GL_BLUE as i32]);
    // Per texture object: another texture starts at the identity.
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    assert_eq!(tex_i(GL_TEXTURE_SWIZZLE_R), vec![GL_RED as i32]);
    glBindTexture(GL_TEXTURE_2D, 0);
    assert_eq!(tex_i(GL_TEXTURE_SWIZZLE_R), vec![GL_ALPHA as i32]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn swizzle_bad_values_are_invalid_enum_and_change_nothing() {
    let _c = Ctx::new(4, 4);
    swizzle([GL_BLUE, GL_GREEN, GL_RED, GL_ONE]);
    let before = tex_i(GL_TEXTURE_SWIZZLE_RGBA);
    // GL 3.3, Mesa and piglit's ext_texture_swizzle-api say INVALID_ENUM (the
    // extension text's Errors section says INVALID_OPERATION).
    for bad in [
        GL_RGBA,
        GL_LUMINANCE,
        GL_NONE + 2,
        GL_DEPTH_COMPONENT,
        u32::MAX,
    ] {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R, bad as i32);
        assert_eq!(error(), GL_INVALID_ENUM, "{bad:#x}");
    }
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A, GL_RED as f32 + 0.25);
    assert_eq!(error(), GL_INVALID_ENUM);
    // One bad value of four: none is set.
    let v = [GL_ZERO, GL_ONE, GL_RGB, GL_ALPHA].map(|x| x as i32);
    unsafe { glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, v.as_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    // The scalar forms cannot set all four.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, GL_RED as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, GL_RED as f32);
    assert_eq!(error(), GL_INVALID_ENUM);
    assert_eq!(tex_i(GL_TEXTURE_SWIZZLE_RGBA), before);
    // Swizzles are not sampler state.
    let s = gen_sampler();
    glSamplerParameteri(s, GL_TEXTURE_SWIZZLE_R, GL_RED as i32);
    assert_eq!(error(), GL_INVALID_ENUM);
}

#[test]
fn swizzled_texels_flat_and_in_perspective() {
    let mut c = Ctx::new(4, 4);
    texture_2x2(GL_RGBA, GL_RGBA, &[10, 20, 30, 40]);
    for perspective in [false, true] {
        swizzle([GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA]);
        assert_eq!(draw_tex(&mut c, perspective), [10, 20, 30, 40]);
        swizzle([GL_BLUE, GL_ALPHA, GL_ZERO, GL_ONE]);
        assert_eq!(
            draw_tex(&mut c, perspective),
            [30, 40, 0, 255],
            "{perspective}"
        );
        swizzle([GL_ALPHA, GL_ALPHA, GL_RED, GL_GREEN]);
        assert_eq!(
            draw_tex(&mut c, perspective),
            [40, 40, 10, 20],
            "{perspective}"
        );
    }
    // MODULATE (also a fused path when not swizzled) sees the swizzled colour.
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE as i32);
    swizzle([GL_ONE, GL_ONE, GL_ONE, GL_ONE]);
    assert_eq!(draw_tex(&mut c, false), [51, 102, 153, 204]);
}

#[test]
fn swizzle_follows_the_base_format_expansion_and_the_environment_keeps_the_format() {
    let mut c = Ctx::new(4, 4);
    // LUMINANCE 100 expands to (L, L, L, 1) before the swizzle.
    texture_2x2(GL_LUMINANCE, GL_LUMINANCE, &[100]);
    swizzle([GL_ONE, GL_RED, GL_ZERO, GL_ALPHA]);
    // REPLACE of a LUMINANCE texture takes the colour, keeps the fragment's alpha.
    assert_eq!(draw_tex(&mut c, false), [255, 100, 0, 204]);
    // ALPHA 60 is (0, 0, 0, A): REPLACE keeps the fragment's colour, takes As'.
    texture_2x2(GL_ALPHA, GL_ALPHA, &[60]);
    swizzle([GL_ONE, GL_ONE, GL_ONE, GL_ZERO]);
    assert_eq!(draw_tex(&mut c, true), [51, 102, 153, 0]);
    // INTENSITY 90 is (I, I, I, I).
    texture_2x2(GL_INTENSITY, GL_LUMINANCE, &[90]);
    swizzle([GL_ZERO, GL_RED, GL_ONE, GL_ALPHA]);
    assert_eq!(draw_tex(&mut c, false), [0, 90, 255, 90]);
}

#[test]
fn swizzle_applies_after_depth_texture_mode_and_comparison() {
    let mut c = Ctx::new(4, 4);
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    let depth = [0.5f32; 4];
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_DEPTH_COMPONENT as i32,
            2,
            2,
            0,
            GL_DEPTH_COMPONENT,
            GL_FLOAT,
            depth.as_ptr().cast(),
        )
    };
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    glEnable(GL_TEXTURE_2D);
    swizzle([GL_ZERO, GL_RED, GL_ONE, GL_ALPHA]);
    assert_eq!(draw_tex(&mut c, false), [0, 128, 255, 128]);
    // With the comparison (r = 0 ≤ 0.5 passes): 1 in every component, then swizzled.
    glTexParameteri(
        GL_TEXTURE_2D,
        GL_TEXTURE_COMPARE_MODE,
        GL_COMPARE_R_TO_TEXTURE as i32,
    );
    swizzle([GL_ZERO, GL_RED, GL_ZERO, GL_ONE]);
    assert_eq!(draw_tex(&mut c, false), [0, 255, 0, 255]);
    // LUMINANCE mode: (d, d, d, 1), swizzled; LUMINANCE's REPLACE keeps the fragment's
    // alpha, so the swizzled alpha does not show.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE as i32);
    swizzle([GL_ALPHA, GL_ZERO, GL_RED, GL_RED]);
    assert_eq!(draw_tex(&mut c, true), [255, 0, 128, 204]);
}

#[test]
fn swizzle_is_texture_bit_state_and_compiles_into_lists() {
    let mut c = Ctx::new(4, 4);
    texture_2x2(GL_RGBA, GL_RGBA, &[10, 20, 30, 40]);
    glPushAttrib(GL_TEXTURE_BIT);
    swizzle([GL_ZERO, GL_ZERO, GL_ZERO, GL_ZERO]);
    assert_eq!(draw_tex(&mut c, false), [0, 0, 0, 0]);
    glPopAttrib();
    assert_eq!(
        tex_i(GL_TEXTURE_SWIZZLE_RGBA),
        [GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA].map(|x| x as i32)
    );
    assert_eq!(draw_tex(&mut c, false), [10, 20, 30, 40]);
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    swizzle([GL_GREEN, GL_GREEN, GL_GREEN, GL_GREEN]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A, GL_ONE as i32);
    glEndList();
    assert_eq!(tex_i(GL_TEXTURE_SWIZZLE_A), vec![GL_ALPHA as i32]);
    glCallList(list);
    assert_eq!(draw_tex(&mut c, false), [20, 20, 20, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}
