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

// ---- every group, entry by entry ----

use softgl::ffi::eval::*;
use softgl::ffi::lighting::*;
use softgl::ffi::primitive::*;

/// One entry of the GL state, read back as floats, and the attribute bits whose
/// groups hold it (0 for state in no group, such as the pixel and evaluator maps).
struct Entry {
    name: String,
    groups: GLbitfield,
    read: Box<dyn Fn() -> Vec<f32>>,
}

fn get(groups: GLbitfield, pname: GLenum) -> Entry {
    Entry {
        name: format!("0x{pname:04x}"),
        groups,
        read: Box::new(move || float(pname)),
    }
}

fn cap(groups: GLbitfield, c: GLenum) -> Entry {
    Entry {
        name: format!("enable 0x{c:04x}"),
        groups: groups | GL_ENABLE_BIT,
        read: Box::new(move || vec![glIsEnabled(c) as f32]),
    }
}

fn custom(groups: GLbitfield, name: &str, read: impl Fn() -> Vec<f32> + 'static) -> Entry {
    Entry {
        name: name.into(),
        groups,
        read: Box::new(read),
    }
}

/// `e` read with texture unit `u` active (the active unit itself is left as it was).
fn on_unit(u: u32, e: Entry) -> Entry {
    let Entry { name, groups, read } = e;
    Entry {
        name: format!("unit {u}: {name}"),
        groups,
        read: Box::new(move || {
            let active = integer(GL_ACTIVE_TEXTURE)[0] as u32;
            glActiveTexture(GL_TEXTURE0 + u);
            let v = read();
            glActiveTexture(active);
            v
        }),
    }
}

fn light(i: u32, pname: GLenum) -> Entry {
    custom(
        GL_LIGHTING_BIT,
        &format!("light {i} 0x{pname:04x}"),
        move || {
            let mut v = [f32::NAN; 4];
            unsafe { glGetLightfv(GL_LIGHT0 + i, pname, v.as_mut_ptr()) };
            v.into_iter().filter(|x| !x.is_nan()).collect()
        },
    )
}

fn material(face: GLenum, pname: GLenum) -> Entry {
    custom(
        GL_LIGHTING_BIT,
        &format!("material 0x{face:x} 0x{pname:04x}"),
        move || {
            let mut v = [f32::NAN; 4];
            unsafe { glGetMaterialfv(face, pname, v.as_mut_ptr()) };
            v.into_iter().filter(|x| !x.is_nan()).collect()
        },
    )
}

fn tex_env(pname: GLenum) -> Entry {
    custom(
        GL_TEXTURE_BIT,
        &format!("texenv 0x{pname:04x}"),
        move || {
            let mut v = [f32::NAN; 4];
            unsafe { glGetTexEnvfv(GL_TEXTURE_ENV, pname, v.as_mut_ptr()) };
            v.into_iter().filter(|x| !x.is_nan()).collect()
        },
    )
}

fn tex_gen(coord: GLenum, pname: GLenum) -> Entry {
    custom(
        GL_TEXTURE_BIT,
        &format!("texgen 0x{coord:x} 0x{pname:04x}"),
        move || {
            let mut v = [f32::NAN; 4];
            unsafe { glGetTexGenfv(coord, pname, v.as_mut_ptr()) };
            v.into_iter().filter(|x| !x.is_nan()).collect()
        },
    )
}

/// The texture objects a TEXTURE_BIT test binds: made once per context.
fn textures() -> [u32; 2] {
    let mut t = [0u32; 2];
    unsafe { glGenTextures(2, t.as_mut_ptr()) };
    t
}

/// Every entry the tests watch, by group.
fn entries(tex: [u32; 2]) -> Vec<Entry> {
    let (cur, pt, ln, pg) = (GL_CURRENT_BIT, GL_POINT_BIT, GL_LINE_BIT, GL_POLYGON_BIT);
    let (pix, lit, fog, dep) = (
        GL_PIXEL_MODE_BIT,
        GL_LIGHTING_BIT,
        GL_FOG_BIT,
        GL_DEPTH_BUFFER_BIT,
    );
    let (sten, tr, col, tx) = (
        GL_STENCIL_BUFFER_BIT,
        GL_TRANSFORM_BIT,
        GL_COLOR_BUFFER_BIT,
        GL_TEXTURE_BIT,
    );
    let (ev, ms) = (GL_EVAL_BIT, GL_MULTISAMPLE_BIT);
    let mut e = vec![
        get(cur, GL_CURRENT_COLOR),
        get(cur, GL_CURRENT_SECONDARY_COLOR),
        get(cur, GL_CURRENT_NORMAL),
        get(cur, GL_CURRENT_FOG_COORD),
        get(cur, GL_CURRENT_INDEX),
        get(cur, GL_EDGE_FLAG),
        get(cur, GL_CURRENT_RASTER_POSITION),
        get(cur, GL_CURRENT_RASTER_COLOR),
        get(cur, GL_CURRENT_RASTER_DISTANCE),
        on_unit(0, get(cur, GL_CURRENT_TEXTURE_COORDS)),
        on_unit(1, get(cur, GL_CURRENT_TEXTURE_COORDS)),
        on_unit(0, get(cur, GL_CURRENT_RASTER_TEXTURE_COORDS)),
        get(pt, GL_POINT_SIZE),
        cap(pt, GL_POINT_SMOOTH),
        get(pt, GL_POINT_SIZE_MIN),
        get(pt, GL_POINT_SIZE_MAX),
        get(pt, GL_POINT_FADE_THRESHOLD_SIZE),
        get(pt, GL_POINT_DISTANCE_ATTENUATION),
        get(ln, GL_LINE_WIDTH),
        cap(ln, GL_LINE_SMOOTH),
        cap(ln, GL_LINE_STIPPLE),
        get(ln, GL_LINE_STIPPLE_PATTERN),
        get(ln, GL_LINE_STIPPLE_REPEAT),
        cap(pg, GL_CULL_FACE),
        get(pg, GL_CULL_FACE_MODE),
        get(pg, GL_FRONT_FACE),
        get(pg, GL_POLYGON_MODE),
        cap(pg, GL_POLYGON_SMOOTH),
        cap(pg, GL_POLYGON_STIPPLE),
        get(pg, GL_POLYGON_OFFSET_FACTOR),
        get(pg, GL_POLYGON_OFFSET_UNITS),
        cap(pg, GL_POLYGON_OFFSET_POINT),
        cap(pg, GL_POLYGON_OFFSET_LINE),
        cap(pg, GL_POLYGON_OFFSET_FILL),
        custom(GL_POLYGON_STIPPLE_BIT, "polygon stipple", || {
            let mut m = [0u8; 128];
            unsafe { glGetPolygonStipple(m.as_mut_ptr()) };
            m.iter().map(|&b| b as f32).collect()
        }),
        get(pix, GL_MAP_COLOR),
        get(pix, GL_MAP_STENCIL),
        get(pix, GL_INDEX_SHIFT),
        get(pix, GL_INDEX_OFFSET),
        get(pix, GL_RED_SCALE),
        get(pix, GL_GREEN_BIAS),
        get(pix, GL_BLUE_SCALE),
        get(pix, GL_ALPHA_BIAS),
        get(pix, GL_DEPTH_SCALE),
        get(pix, GL_DEPTH_BIAS),
        get(pix, GL_ZOOM_X),
        get(pix, GL_ZOOM_Y),
        get(pix, GL_READ_BUFFER),
        get(0, GL_PIXEL_MAP_R_TO_R_SIZE),
        get(lit, GL_SHADE_MODEL),
        cap(lit, GL_LIGHTING),
        cap(lit, GL_COLOR_MATERIAL),
        get(lit, GL_COLOR_MATERIAL_FACE),
        get(lit, GL_COLOR_MATERIAL_PARAMETER),
        get(lit, GL_LIGHT_MODEL_AMBIENT),
        get(lit, GL_LIGHT_MODEL_LOCAL_VIEWER),
        get(lit, GL_LIGHT_MODEL_TWO_SIDE),
        get(lit, GL_LIGHT_MODEL_COLOR_CONTROL),
        cap(lit, GL_LIGHT0),
        cap(lit, GL_LIGHT7),
        cap(fog, GL_FOG),
        cap(fog, GL_COLOR_SUM),
        get(fog, GL_FOG_COLOR),
        get(fog, GL_FOG_INDEX),
        get(fog, GL_FOG_DENSITY),
        get(fog, GL_FOG_START),
        get(fog, GL_FOG_END),
        get(fog, GL_FOG_MODE),
        get(fog, GL_FOG_COORD_SRC),
        cap(dep, GL_DEPTH_TEST),
        get(dep, GL_DEPTH_FUNC),
        get(dep, GL_DEPTH_WRITEMASK),
        get(dep, GL_DEPTH_CLEAR_VALUE),
        get(GL_ACCUM_BUFFER_BIT, GL_ACCUM_CLEAR_VALUE),
        cap(sten, GL_STENCIL_TEST),
        get(sten, GL_STENCIL_FUNC),
        get(sten, GL_STENCIL_VALUE_MASK),
        get(sten, GL_STENCIL_REF),
        get(sten, GL_STENCIL_FAIL),
        get(sten, GL_STENCIL_PASS_DEPTH_FAIL),
        get(sten, GL_STENCIL_PASS_DEPTH_PASS),
        get(sten, GL_STENCIL_WRITEMASK),
        get(sten, GL_STENCIL_CLEAR_VALUE),
        get(GL_VIEWPORT_BIT, GL_VIEWPORT),
        get(GL_VIEWPORT_BIT, GL_DEPTH_RANGE),
        get(tr, GL_MATRIX_MODE),
        cap(tr, GL_NORMALIZE),
        cap(tr, GL_RESCALE_NORMAL),
        cap(tr, GL_CLIP_PLANE0),
        cap(tr, GL_CLIP_PLANE5),
        custom(tr, "clip plane 5", || {
            let mut p = [0f64; 4];
            unsafe { glGetClipPlane(GL_CLIP_PLANE5, p.as_mut_ptr()) };
            p.iter().map(|&x| x as f32).collect()
        }),
        cap(col, GL_ALPHA_TEST),
        get(col, GL_ALPHA_TEST_FUNC),
        get(col, GL_ALPHA_TEST_REF),
        cap(col, GL_BLEND),
        get(col, GL_BLEND_SRC_RGB),
        get(col, GL_BLEND_DST_RGB),
        get(col, GL_BLEND_SRC_ALPHA),
        get(col, GL_BLEND_DST_ALPHA),
        get(col, GL_BLEND_EQUATION),
        get(col, GL_BLEND_COLOR),
        cap(col, GL_DITHER),
        cap(col, GL_INDEX_LOGIC_OP),
        cap(col, GL_COLOR_LOGIC_OP),
        get(col, GL_LOGIC_OP_MODE),
        get(col, GL_COLOR_WRITEMASK),
        get(col, GL_COLOR_CLEAR_VALUE),
        get(col, GL_INDEX_CLEAR_VALUE),
        get(col, GL_INDEX_WRITEMASK),
        get(col, GL_DRAW_BUFFER),
        get(GL_HINT_BIT, GL_PERSPECTIVE_CORRECTION_HINT),
        get(GL_HINT_BIT, GL_POINT_SMOOTH_HINT),
        get(GL_HINT_BIT, GL_LINE_SMOOTH_HINT),
        get(GL_HINT_BIT, GL_POLYGON_SMOOTH_HINT),
        get(GL_HINT_BIT, GL_FOG_HINT),
        get(GL_HINT_BIT, GL_GENERATE_MIPMAP_HINT),
        get(GL_HINT_BIT, GL_TEXTURE_COMPRESSION_HINT),
        cap(ev, GL_MAP1_VERTEX_3),
        cap(ev, GL_MAP2_COLOR_4),
        cap(ev, GL_AUTO_NORMAL),
        get(ev, GL_MAP1_GRID_DOMAIN),
        get(ev, GL_MAP1_GRID_SEGMENTS),
        get(ev, GL_MAP2_GRID_DOMAIN),
        get(ev, GL_MAP2_GRID_SEGMENTS),
        custom(0, "map1 vertex3 order", || {
            let mut o = [0i32];
            unsafe { glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, o.as_mut_ptr()) };
            vec![o[0] as f32]
        }),
        get(GL_LIST_BIT, GL_LIST_BASE),
        get(tx, GL_ACTIVE_TEXTURE),
        cap(GL_SCISSOR_BIT, GL_SCISSOR_TEST),
        get(GL_SCISSOR_BIT, GL_SCISSOR_BOX),
        cap(ms, GL_MULTISAMPLE),
        cap(ms, GL_SAMPLE_ALPHA_TO_COVERAGE),
        cap(ms, GL_SAMPLE_ALPHA_TO_ONE),
        cap(ms, GL_SAMPLE_COVERAGE),
        get(ms, GL_SAMPLE_COVERAGE_VALUE),
        get(ms, GL_SAMPLE_COVERAGE_INVERT),
    ];
    for (face, pname) in [GL_FRONT, GL_BACK].into_iter().flat_map(|f| {
        [
            GL_AMBIENT,
            GL_DIFFUSE,
            GL_SPECULAR,
            GL_EMISSION,
            GL_SHININESS,
        ]
        .map(|p| (f, p))
    }) {
        e.push(material(face, pname));
    }
    for i in [0, 7] {
        for pname in [
            GL_AMBIENT,
            GL_DIFFUSE,
            GL_SPECULAR,
            GL_POSITION,
            GL_SPOT_DIRECTION,
            GL_SPOT_EXPONENT,
            GL_SPOT_CUTOFF,
            GL_CONSTANT_ATTENUATION,
            GL_LINEAR_ATTENUATION,
            GL_QUADRATIC_ATTENUATION,
        ] {
            e.push(light(i, pname));
        }
    }
    for u in [0, 1] {
        e.push(on_unit(u, get(tx, GL_TEXTURE_BINDING_2D)));
        e.push(on_unit(u, cap(tx, GL_TEXTURE_2D)));
        e.push(on_unit(u, cap(tx, GL_TEXTURE_GEN_S)));
        e.push(on_unit(u, cap(tx, GL_TEXTURE_GEN_Q)));
        e.push(on_unit(u, tex_gen(GL_S, GL_TEXTURE_GEN_MODE)));
        e.push(on_unit(u, tex_gen(GL_S, GL_EYE_PLANE)));
        e.push(on_unit(u, tex_gen(GL_T, GL_OBJECT_PLANE)));
        for pname in [
            GL_TEXTURE_ENV_MODE,
            GL_TEXTURE_ENV_COLOR,
            GL_COMBINE_RGB,
            GL_COMBINE_ALPHA,
            GL_SOURCE0_RGB,
            GL_OPERAND1_ALPHA,
            GL_RGB_SCALE,
            GL_ALPHA_SCALE,
        ] {
            e.push(on_unit(u, tex_env(pname)));
        }
        e.push(on_unit(
            u,
            custom(tx, "lod bias", || {
                let mut v = [0f32];
                unsafe {
                    glGetTexEnvfv(
                        GL_TEXTURE_FILTER_CONTROL,
                        GL_TEXTURE_LOD_BIAS,
                        v.as_mut_ptr(),
                    )
                };
                v.to_vec()
            }),
        ));
    }
    // The parameters of the object bound at the push come back into the object.
    e.push(custom(tx, "min filter of texture 1", move || {
        let bound = integer(GL_TEXTURE_BINDING_2D)[0] as u32;
        glBindTexture(GL_TEXTURE_2D, tex[0]);
        let mut f = [0i32];
        unsafe { glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f.as_mut_ptr()) };
        glBindTexture(GL_TEXTURE_2D, bound);
        vec![f[0] as f32]
    }));
    e
}

/// Change every entry `entries` watches away from its value in a fresh context (with
/// texture `tex[0]` bound on unit 0).
fn change_everything(tex: [u32; 2]) {
    // current
    glColor4f(0.1, 0.2, 0.3, 0.4);
    glSecondaryColor3f(0.5, 0.6, 0.7);
    glNormal3f(0.0, 1.0, 0.0);
    glFogCoordf(3.0);
    glIndexf(5.0);
    glEdgeFlag(0);
    glTexCoord4f(0.1, 0.2, 0.3, 0.5);
    glMultiTexCoord4f(GL_TEXTURE1, 0.6, 0.7, 0.8, 0.9);
    glRasterPos4f(0.5, 0.25, 0.1, 1.0);
    // point, line, polygon, polygon stipple
    glPointSize(3.0);
    glEnable(GL_POINT_SMOOTH);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0);
    glPointParameterf(GL_POINT_SIZE_MAX, 9.0);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 4.0);
    let att = [1.0f32, 0.5, 0.25];
    unsafe { glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att.as_ptr()) };
    glLineWidth(2.0);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(3, 0x0f0f);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glFrontFace(GL_CW);
    glPolygonMode(GL_FRONT, GL_LINE);
    glEnable(GL_POLYGON_SMOOTH);
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonOffset(1.5, 2.0);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    let stipple = [0x55u8; 128];
    unsafe { glPolygonStipple(stipple.as_ptr()) };
    // pixel
    glPixelTransferi(GL_MAP_COLOR, 1);
    glPixelTransferi(GL_MAP_STENCIL, 1);
    glPixelTransferi(GL_INDEX_SHIFT, 2);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    glPixelTransferf(GL_RED_SCALE, 0.5);
    glPixelTransferf(GL_GREEN_BIAS, 0.25);
    glPixelTransferf(GL_BLUE_SCALE, 2.0);
    glPixelTransferf(GL_ALPHA_BIAS, -0.5);
    glPixelTransferf(GL_DEPTH_SCALE, 0.75);
    glPixelTransferf(GL_DEPTH_BIAS, 0.125);
    glPixelZoom(2.0, -1.0);
    glReadBuffer(GL_LEFT);
    let map = [0.0f32, 1.0];
    unsafe { glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, map.as_ptr()) };
    // lighting
    glShadeModel(GL_FLAT);
    glEnable(GL_LIGHTING);
    glColorMaterial(GL_BACK, GL_SPECULAR);
    glEnable(GL_COLOR_MATERIAL);
    let amb = [0.3f32, 0.2, 0.1, 0.5];
    unsafe { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb.as_ptr()) };
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glLightModeli(
        GL_LIGHT_MODEL_COLOR_CONTROL,
        GL_SEPARATE_SPECULAR_COLOR as i32,
    );
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT7);
    let v4 = [0.25f32, 0.5, 0.75, 0.5];
    for face in [GL_FRONT, GL_BACK] {
        for pname in [GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION] {
            unsafe { glMaterialfv(face, pname, v4.as_ptr()) };
        }
        glMaterialf(face, GL_SHININESS, 20.0);
    }
    for l in [GL_LIGHT0, GL_LIGHT7] {
        for pname in [GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION] {
            unsafe { glLightfv(l, pname, v4.as_ptr()) };
        }
        unsafe { glLightfv(l, GL_SPOT_DIRECTION, v4.as_ptr()) };
        glLightf(l, GL_SPOT_EXPONENT, 8.0);
        glLightf(l, GL_SPOT_CUTOFF, 30.0);
        glLightf(l, GL_CONSTANT_ATTENUATION, 2.0);
        glLightf(l, GL_LINEAR_ATTENUATION, 0.5);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0.25);
    }
    // fog
    glEnable(GL_FOG);
    glEnable(GL_COLOR_SUM);
    unsafe { glFogfv(GL_FOG_COLOR, v4.as_ptr()) };
    glFogf(GL_FOG_INDEX, 2.0);
    glFogf(GL_FOG_DENSITY, 0.5);
    glFogf(GL_FOG_START, 2.0);
    glFogf(GL_FOG_END, 5.0);
    glFogi(GL_FOG_MODE, GL_LINEAR as i32);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD as i32);
    // depth, accum, stencil, viewport
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GEQUAL);
    glDepthMask(0);
    glClearDepth(0.5);
    glClearAccum(-1.0, 0.5, 0.25, 1.0);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NOTEQUAL, 3, 0x0f);
    glStencilOp(GL_INCR, GL_DECR, GL_INVERT);
    glStencilMask(0x3c);
    glClearStencil(7);
    glViewport(1, 2, 3, 4);
    glDepthRange(0.25, 0.75);
    // transform
    glMatrixMode(GL_PROJECTION);
    glEnable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE5);
    let plane = [1.0f64, 2.0, 3.0, 4.0];
    unsafe { glClipPlane(GL_CLIP_PLANE5, plane.as_ptr()) };
    // color buffer
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_COLOR, GL_ONE);
    glBlendEquation(GL_MAX);
    glBlendColor(0.1, 0.2, 0.3, 0.4);
    glDisable(GL_DITHER);
    glEnable(GL_INDEX_LOGIC_OP);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColorMask(1, 0, 1, 0);
    glClearColor(0.5, 0.25, 0.125, 1.0);
    glClearIndex(3.0);
    glIndexMask(0x0f);
    glDrawBuffer(GL_NONE);
    // hints
    for h in [
        GL_PERSPECTIVE_CORRECTION_HINT,
        GL_POINT_SMOOTH_HINT,
        GL_LINE_SMOOTH_HINT,
        GL_POLYGON_SMOOTH_HINT,
        GL_FOG_HINT,
        GL_GENERATE_MIPMAP_HINT,
        GL_TEXTURE_COMPRESSION_HINT,
    ] {
        glHint(h, GL_NICEST);
    }
    // eval (and a map, which is in no group)
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid1f(5, 0.5, 2.0);
    glMapGrid2f(3, 0.25, 0.75, 4, -1.0, 1.0);
    let pts = [0.0f32, 0.0, 0.0, 1.0, 1.0, 1.0];
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, pts.as_ptr()) };
    // list, scissor, multisample
    glListBase(7);
    glEnable(GL_SCISSOR_TEST);
    glScissor(1, 1, 2, 2);
    glDisable(GL_MULTISAMPLE);
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glEnable(GL_SAMPLE_ALPHA_TO_ONE);
    glEnable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(0.5, 1);
    // texture: both units, then the active unit
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    for u in [0, 1] {
        glActiveTexture(GL_TEXTURE0 + u);
        glBindTexture(GL_TEXTURE_2D, tex[1]);
        glEnable(GL_TEXTURE_2D);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_Q);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP as i32);
        unsafe { glTexGenfv(GL_S, GL_EYE_PLANE, v4.as_ptr()) };
        unsafe { glTexGenfv(GL_T, GL_OBJECT_PLANE, v4.as_ptr()) };
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE as i32);
        unsafe { glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, v4.as_ptr()) };
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD as i32);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_SUBTRACT as i32);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_CONSTANT as i32);
        glTexEnvi(
            GL_TEXTURE_ENV,
            GL_OPERAND1_ALPHA,
            GL_ONE_MINUS_SRC_ALPHA as i32,
        );
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4.0);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.5);
    }
    glActiveTexture(GL_TEXTURE1);
}

/// Push `mask`, change everything, pop: the entries of the named groups come back,
/// all others keep their change.
fn check_group(mask: GLbitfield) {
    let _c = Ctx::new(8, 8);
    let tex = textures();
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    let watched = entries(tex);
    let before: Vec<Vec<f32>> = watched.iter().map(|e| (e.read)()).collect();
    glPushAttrib(mask);
    change_everything(tex);
    assert_eq!(glGetError(), GL_NO_ERROR);
    let changed: Vec<Vec<f32>> = watched.iter().map(|e| (e.read)()).collect();
    glPopAttrib();
    assert_eq!(glGetError(), GL_NO_ERROR);
    let mut wrong = Vec::new();
    for (i, e) in watched.iter().enumerate() {
        assert_ne!(
            before[i], changed[i],
            "{}: the test does not change it",
            e.name
        );
        let after = (e.read)();
        let want = if e.groups & mask != 0 {
            &before[i]
        } else {
            &changed[i]
        };
        if &after != want {
            wrong.push(format!("{}: {after:?}, want {want:?}", e.name));
        }
    }
    assert!(
        wrong.is_empty(),
        "mask 0x{mask:x}:\n  {}",
        wrong.join("\n  ")
    );
}

#[test]
fn current_bit_entries() {
    check_group(GL_CURRENT_BIT);
}
#[test]
fn point_bit_entries() {
    check_group(GL_POINT_BIT);
}
#[test]
fn line_bit_entries() {
    check_group(GL_LINE_BIT);
}
#[test]
fn polygon_bit_entries() {
    check_group(GL_POLYGON_BIT);
}
#[test]
fn polygon_stipple_bit_entries() {
    check_group(GL_POLYGON_STIPPLE_BIT);
}
#[test]
fn pixel_mode_bit_entries() {
    check_group(GL_PIXEL_MODE_BIT);
}
#[test]
fn lighting_bit_entries() {
    check_group(GL_LIGHTING_BIT);
}
#[test]
fn fog_bit_entries() {
    check_group(GL_FOG_BIT);
}
#[test]
fn depth_buffer_bit_entries() {
    check_group(GL_DEPTH_BUFFER_BIT);
}
#[test]
fn accum_buffer_bit_entries() {
    check_group(GL_ACCUM_BUFFER_BIT);
}
#[test]
fn stencil_buffer_bit_entries() {
    check_group(GL_STENCIL_BUFFER_BIT);
}
#[test]
fn viewport_bit_entries() {
    check_group(GL_VIEWPORT_BIT);
}
#[test]
fn transform_bit_entries() {
    check_group(GL_TRANSFORM_BIT);
}
#[test]
fn enable_bit_entries() {
    check_group(GL_ENABLE_BIT);
}
#[test]
fn color_buffer_bit_entries() {
    check_group(GL_COLOR_BUFFER_BIT);
}
#[test]
fn hint_bit_entries() {
    check_group(GL_HINT_BIT);
}
#[test]
fn eval_bit_entries() {
    check_group(GL_EVAL_BIT);
}
#[test]
fn list_bit_entries() {
    check_group(GL_LIST_BIT);
}
#[test]
fn texture_bit_entries() {
    check_group(GL_TEXTURE_BIT);
}
#[test]
fn scissor_bit_entries() {
    check_group(GL_SCISSOR_BIT);
}
#[test]
fn multisample_bit_entries() {
    check_group(GL_MULTISAMPLE_BIT);
}
#[test]
fn all_attrib_bits_entries() {
    check_group(GL_ALL_ATTRIB_BITS);
}
