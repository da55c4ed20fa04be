//! Immediate mode (spec 2.6–2.7): glBegin/glEnd, the vertex attribute commands in
//! every component count and type, and glRect.

use super::read;
use crate::commands::lists::VertexOp;
use crate::context::{listed, with_current};
use crate::gl::*;
use crate::vertex::component::Component;

#[unsafe(no_mangle)]
pub extern "C" fn glBegin(mode: GLenum) {
    op(VertexOp::Begin(mode))
}
#[unsafe(no_mangle)]
pub extern "C" fn glEnd() {
    op(VertexOp::End)
}

/// Run or compile a vertex command (display lists hold these as data).
fn op(op: VertexOp) {
    with_current((), |c| c.record_op(op))
}

fn vertex(v: [f32; 4]) {
    op(VertexOp::Vertex(v))
}
fn color(v: [f32; 4]) {
    op(VertexOp::Color(v))
}
fn tex_coord(v: [f32; 4]) {
    op(VertexOp::TexCoord(v))
}
fn normal(v: [f32; 3]) {
    op(VertexOp::Normal(v))
}
fn secondary_color(v: [f32; 3]) {
    op(VertexOp::SecondaryColor(v))
}
fn fog_coord(v: [f32; 1]) {
    op(VertexOp::FogCoord(v[0]))
}
fn index(v: [f32; 1]) {
    op(VertexOp::Index(v[0]))
}

/// Scalar and vector forms of one attribute command. `$n` components of type `$t` are
/// padded with `$fill` (the spec's defaults) and converted with `$conv`.
macro_rules! attrib {
    ($sink:ident, $conv:ident, $fill:expr, $name:ident, $namev:ident, $t:ty, $n:literal, ($($a:ident),+)) => {
        #[unsafe(no_mangle)]
        pub extern "C" fn $name($($a: $t),+) {
            let src = [$($a),+];
            let mut out = $fill;
            for (o, s) in out.iter_mut().zip(src) {
                *o = s.$conv();
            }
            $sink(out);
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $namev(v: *const $t) {
            // SAFETY: GL promises $n components behind v.
            let Some(src) = (unsafe { read::<$t, $n>(v) }) else { return };
            let mut out = $fill;
            for (o, s) in out.iter_mut().zip(src) {
                *o = s.$conv();
            }
            $sink(out);
        }
    };
}

const XYZW: [f32; 4] = [0.0, 0.0, 0.0, 1.0];
const RGBA: [f32; 4] = [0.0, 0.0, 0.0, 1.0];
const STRQ: [f32; 4] = [0.0, 0.0, 0.0, 1.0];
const NXYZ: [f32; 3] = [0.0; 3];

attrib!(
    vertex,
    plain,
    XYZW,
    glVertex2d,
    glVertex2dv,
    GLdouble,
    2,
    (x, y)
);
attrib!(
    vertex,
    plain,
    XYZW,
    glVertex2f,
    glVertex2fv,
    GLfloat,
    2,
    (x, y)
);
attrib!(
    vertex,
    plain,
    XYZW,
    glVertex2i,
    glVertex2iv,
    GLint,
    2,
    (x, y)
);
attrib!(
    vertex,
    plain,
    XYZW,
    glVertex2s,
    glVertex2sv,
    GLshort,
    2,
    (x, y)
);
attrib!(
    vertex,
    plain,
    XYZW,
    glVertex3d,
    glVertex3dv,
    GLdouble,
    3,
    (x, y, z)
);
attrib!(
    vertex,
    plain,
    XYZW,
    glVertex3f,
    glVertex3fv,
    GLfloat,
    3,
    (x, y, z)
);
attrib!(
    vertex,
    plain,
    XYZW,
    glVertex3i,
    glVertex3iv,
    GLint,
    3,
    (x, y, z)
);
attrib!(
    vertex,
    plain,
    XYZW,
    glVertex3s,
    glVertex3sv,
    GLshort,
    3,
    (x, y, z)
);
attrib!(
    vertex,
    plain,
    XYZW,
    glVertex4d,
    glVertex4dv,
    GLdouble,
    4,
    (x, y, z, w)
);
attrib!(
    vertex,
    plain,
    XYZW,
    glVertex4f,
    glVertex4fv,
    GLfloat,
    4,
    (x, y, z, w)
);
attrib!(
    vertex,
    plain,
    XYZW,
    glVertex4i,
    glVertex4iv,
    GLint,
    4,
    (x, y, z, w)
);
attrib!(
    vertex,
    plain,
    XYZW,
    glVertex4s,
    glVertex4sv,
    GLshort,
    4,
    (x, y, z, w)
);

attrib!(
    color,
    norm,
    RGBA,
    glColor3b,
    glColor3bv,
    GLbyte,
    3,
    (r, g, b)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor3d,
    glColor3dv,
    GLdouble,
    3,
    (r, g, b)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor3f,
    glColor3fv,
    GLfloat,
    3,
    (r, g, b)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor3i,
    glColor3iv,
    GLint,
    3,
    (r, g, b)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor3s,
    glColor3sv,
    GLshort,
    3,
    (r, g, b)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor3ub,
    glColor3ubv,
    GLubyte,
    3,
    (r, g, b)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor3ui,
    glColor3uiv,
    GLuint,
    3,
    (r, g, b)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor3us,
    glColor3usv,
    GLushort,
    3,
    (r, g, b)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor4b,
    glColor4bv,
    GLbyte,
    4,
    (r, g, b, a)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor4d,
    glColor4dv,
    GLdouble,
    4,
    (r, g, b, a)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor4f,
    glColor4fv,
    GLfloat,
    4,
    (r, g, b, a)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor4i,
    glColor4iv,
    GLint,
    4,
    (r, g, b, a)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor4s,
    glColor4sv,
    GLshort,
    4,
    (r, g, b, a)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor4ub,
    glColor4ubv,
    GLubyte,
    4,
    (r, g, b, a)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor4ui,
    glColor4uiv,
    GLuint,
    4,
    (r, g, b, a)
);
attrib!(
    color,
    norm,
    RGBA,
    glColor4us,
    glColor4usv,
    GLushort,
    4,
    (r, g, b, a)
);

attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord1d,
    glTexCoord1dv,
    GLdouble,
    1,
    (s)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord1f,
    glTexCoord1fv,
    GLfloat,
    1,
    (s)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord1i,
    glTexCoord1iv,
    GLint,
    1,
    (s)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord1s,
    glTexCoord1sv,
    GLshort,
    1,
    (s)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord2d,
    glTexCoord2dv,
    GLdouble,
    2,
    (s, t)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord2f,
    glTexCoord2fv,
    GLfloat,
    2,
    (s, t)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord2i,
    glTexCoord2iv,
    GLint,
    2,
    (s, t)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord2s,
    glTexCoord2sv,
    GLshort,
    2,
    (s, t)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord3d,
    glTexCoord3dv,
    GLdouble,
    3,
    (s, t, r)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord3f,
    glTexCoord3fv,
    GLfloat,
    3,
    (s, t, r)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord3i,
    glTexCoord3iv,
    GLint,
    3,
    (s, t, r)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord3s,
    glTexCoord3sv,
    GLshort,
    3,
    (s, t, r)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord4d,
    glTexCoord4dv,
    GLdouble,
    4,
    (s, t, r, q)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord4f,
    glTexCoord4fv,
    GLfloat,
    4,
    (s, t, r, q)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord4i,
    glTexCoord4iv,
    GLint,
    4,
    (s, t, r, q)
);
attrib!(
    tex_coord,
    plain,
    STRQ,
    glTexCoord4s,
    glTexCoord4sv,
    GLshort,
    4,
    (s, t, r, q)
);

attrib!(
    normal,
    norm,
    NXYZ,
    glNormal3b,
    glNormal3bv,
    GLbyte,
    3,
    (x, y, z)
);
attrib!(
    normal,
    norm,
    NXYZ,
    glNormal3d,
    glNormal3dv,
    GLdouble,
    3,
    (x, y, z)
);
attrib!(
    normal,
    norm,
    NXYZ,
    glNormal3f,
    glNormal3fv,
    GLfloat,
    3,
    (x, y, z)
);
attrib!(
    normal,
    norm,
    NXYZ,
    glNormal3i,
    glNormal3iv,
    GLint,
    3,
    (x, y, z)
);
attrib!(
    normal,
    norm,
    NXYZ,
    glNormal3s,
    glNormal3sv,
    GLshort,
    3,
    (x, y, z)
);

// ---- the current values of 1.4: secondary colour, fog coordinate, colour index ----

attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3b,
    glSecondaryColor3bv,
    GLbyte,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3s,
    glSecondaryColor3sv,
    GLshort,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3i,
    glSecondaryColor3iv,
    GLint,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3f,
    glSecondaryColor3fv,
    GLfloat,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3d,
    glSecondaryColor3dv,
    GLdouble,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3ub,
    glSecondaryColor3ubv,
    GLubyte,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3us,
    glSecondaryColor3usv,
    GLushort,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3ui,
    glSecondaryColor3uiv,
    GLuint,
    3,
    (r, g, b)
);
attrib!(
    fog_coord,
    plain,
    [0.0; 1],
    glFogCoordf,
    glFogCoordfv,
    GLfloat,
    1,
    (c)
);
attrib!(
    fog_coord,
    plain,
    [0.0; 1],
    glFogCoordd,
    glFogCoorddv,
    GLdouble,
    1,
    (c)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3bEXT,
    glSecondaryColor3bvEXT,
    GLbyte,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3sEXT,
    glSecondaryColor3svEXT,
    GLshort,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3iEXT,
    glSecondaryColor3ivEXT,
    GLint,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3fEXT,
    glSecondaryColor3fvEXT,
    GLfloat,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3dEXT,
    glSecondaryColor3dvEXT,
    GLdouble,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3ubEXT,
    glSecondaryColor3ubvEXT,
    GLubyte,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3usEXT,
    glSecondaryColor3usvEXT,
    GLushort,
    3,
    (r, g, b)
);
attrib!(
    secondary_color,
    norm,
    [0.0; 3],
    glSecondaryColor3uiEXT,
    glSecondaryColor3uivEXT,
    GLuint,
    3,
    (r, g, b)
);
attrib!(
    fog_coord,
    plain,
    [0.0; 1],
    glFogCoordfEXT,
    glFogCoordfvEXT,
    GLfloat,
    1,
    (c)
);
attrib!(
    fog_coord,
    plain,
    [0.0; 1],
    glFogCoorddEXT,
    glFogCoorddvEXT,
    GLdouble,
    1,
    (c)
);
attrib!(index, plain, [0.0; 1], glIndexs, glIndexsv, GLshort, 1, (c));
attrib!(index, plain, [0.0; 1], glIndexi, glIndexiv, GLint, 1, (c));
attrib!(index, plain, [0.0; 1], glIndexf, glIndexfv, GLfloat, 1, (c));
attrib!(
    index,
    plain,
    [0.0; 1],
    glIndexd,
    glIndexdv,
    GLdouble,
    1,
    (c)
);
attrib!(
    index,
    plain,
    [0.0; 1],
    glIndexub,
    glIndexubv,
    GLubyte,
    1,
    (c)
);

/// glRect (spec 2.10): a polygon through the four corners, counter-clockwise.
fn rect(x1: f32, y1: f32, x2: f32, y2: f32) {
    listed(move |c| {
        if c.begin.is_some() {
            return c.error(GL_INVALID_OPERATION);
        }
        c.begin(GL_POLYGON);
        c.vertex(x1, y1, 0.0, 1.0);
        c.vertex(x2, y1, 0.0, 1.0);
        c.vertex(x2, y2, 0.0, 1.0);
        c.vertex(x1, y2, 0.0, 1.0);
        c.rect_draw = true;
        c.end();
        c.rect_draw = false;
    })
}

macro_rules! rects {
    ($($name:ident, $namev:ident, $t:ty);*) => {$(
        #[unsafe(no_mangle)]
        pub extern "C" fn $name(x1: $t, y1: $t, x2: $t, y2: $t) {
            rect(x1.plain(), y1.plain(), x2.plain(), y2.plain())
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $namev(v1: *const $t, v2: *const $t) {
            // SAFETY: GL promises two components behind each pointer.
            let (Some(a), Some(b)) = (unsafe { read::<$t, 2>(v1) }, unsafe { read::<$t, 2>(v2) }) else { return };
            rect(a[0].plain(), a[1].plain(), b[0].plain(), b[1].plain())
        }
    )*};
}
rects!(glRectd, glRectdv, GLdouble; glRectf, glRectfv, GLfloat; glRecti, glRectiv, GLint; glRects, glRectsv, GLshort);

// ---- the edge flag (spec 2.6.2): a current value, legal inside Begin/End ----

#[unsafe(no_mangle)]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    op(VertexOp::EdgeFlag(flag != 0))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    // SAFETY: GL promises one boolean.
    let Some([f]) = (unsafe { read::<GLboolean, 1>(flag) }) else {
        return;
    };
    glEdgeFlag(f)
}
