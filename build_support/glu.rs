//! The GLU 1.3 interface as data, and `include/GL/glu.h` written from it.
//!
//! Names and signatures follow the GLU 1.3 specification (/work/spec/glu1.3.txt); values and
//! C types are the ones programs built against Mesa's (SGI-derived) glu.h already use, so
//! binaries and sources move between the two unchanged. Parameter names are the spec's.

use std::fmt::Write;

/// Enum groups: (comment, [(name, value)]).
pub const ENUMS: &[(&str, &[(&str, &str)])] = &[
    (
        "Extensions",
        &[
            ("GLU_EXT_object_space_tess", "1"),
            ("GLU_EXT_nurbs_tessellator", "1"),
        ],
    ),
    ("Boolean", &[("GLU_FALSE", "0"), ("GLU_TRUE", "1")]),
    (
        "Version",
        &[
            ("GLU_VERSION_1_1", "1"),
            ("GLU_VERSION_1_2", "1"),
            ("GLU_VERSION_1_3", "1"),
        ],
    ),
    (
        "gluGetString names",
        &[("GLU_VERSION", "100800"), ("GLU_EXTENSIONS", "100801")],
    ),
    (
        "Errors",
        &[
            ("GLU_INVALID_ENUM", "100900"),
            ("GLU_INVALID_VALUE", "100901"),
            ("GLU_OUT_OF_MEMORY", "100902"),
            ("GLU_INCOMPATIBLE_GL_VERSION", "100903"),
            ("GLU_INVALID_OPERATION", "100904"),
        ],
    ),
    (
        "NURBS display modes (and GLU_FILL)",
        &[
            ("GLU_OUTLINE_POLYGON", "100240"),
            ("GLU_OUTLINE_PATCH", "100241"),
        ],
    ),
    (
        "NURBS callbacks",
        &[
            ("GLU_NURBS_ERROR", "100103"),
            ("GLU_ERROR", "100103"),
            ("GLU_NURBS_BEGIN", "100164"),
            ("GLU_NURBS_BEGIN_EXT", "100164"),
            ("GLU_NURBS_VERTEX", "100165"),
            ("GLU_NURBS_VERTEX_EXT", "100165"),
            ("GLU_NURBS_NORMAL", "100166"),
            ("GLU_NURBS_NORMAL_EXT", "100166"),
            ("GLU_NURBS_COLOR", "100167"),
            ("GLU_NURBS_COLOR_EXT", "100167"),
            ("GLU_NURBS_TEXTURE_COORD", "100168"),
            ("GLU_NURBS_TEX_COORD_EXT", "100168"),
            ("GLU_NURBS_END", "100169"),
            ("GLU_NURBS_END_EXT", "100169"),
            ("GLU_NURBS_BEGIN_DATA", "100170"),
            ("GLU_NURBS_BEGIN_DATA_EXT", "100170"),
            ("GLU_NURBS_VERTEX_DATA", "100171"),
            ("GLU_NURBS_VERTEX_DATA_EXT", "100171"),
            ("GLU_NURBS_NORMAL_DATA", "100172"),
            ("GLU_NURBS_NORMAL_DATA_EXT", "100172"),
            ("GLU_NURBS_COLOR_DATA", "100173"),
            ("GLU_NURBS_COLOR_DATA_EXT", "100173"),
            ("GLU_NURBS_TEXTURE_COORD_DATA", "100174"),
            ("GLU_NURBS_TEX_COORD_DATA_EXT", "100174"),
            ("GLU_NURBS_END_DATA", "100175"),
            ("GLU_NURBS_END_DATA_EXT", "100175"),
        ],
    ),
    // GLU_NURBS_ERROR1 … GLU_NURBS_ERROR37 are 100251 … 100287; written by `nurbs_errors`.
    ("NURBS errors", &[]),
    (
        "NURBS properties",
        &[
            ("GLU_AUTO_LOAD_MATRIX", "100200"),
            ("GLU_CULLING", "100201"),
            ("GLU_SAMPLING_TOLERANCE", "100203"),
            ("GLU_DISPLAY_MODE", "100204"),
            ("GLU_PARAMETRIC_TOLERANCE", "100202"),
            ("GLU_SAMPLING_METHOD", "100205"),
            ("GLU_U_STEP", "100206"),
            ("GLU_V_STEP", "100207"),
            ("GLU_NURBS_MODE", "100160"),
            ("GLU_NURBS_MODE_EXT", "100160"),
            ("GLU_NURBS_TESSELLATOR", "100161"),
            ("GLU_NURBS_TESSELLATOR_EXT", "100161"),
            ("GLU_NURBS_RENDERER", "100162"),
            ("GLU_NURBS_RENDERER_EXT", "100162"),
        ],
    ),
    (
        "NURBS sampling methods",
        &[
            ("GLU_OBJECT_PARAMETRIC_ERROR", "100208"),
            ("GLU_OBJECT_PARAMETRIC_ERROR_EXT", "100208"),
            ("GLU_OBJECT_PATH_LENGTH", "100209"),
            ("GLU_OBJECT_PATH_LENGTH_EXT", "100209"),
            ("GLU_PATH_LENGTH", "100215"),
            ("GLU_PARAMETRIC_ERROR", "100216"),
            ("GLU_DOMAIN_DISTANCE", "100217"),
        ],
    ),
    (
        "NURBS trimming curve types",
        &[("GLU_MAP1_TRIM_2", "100210"), ("GLU_MAP1_TRIM_3", "100211")],
    ),
    (
        "Quadric draw styles",
        &[
            ("GLU_POINT", "100010"),
            ("GLU_LINE", "100011"),
            ("GLU_FILL", "100012"),
            ("GLU_SILHOUETTE", "100013"),
        ],
    ),
    (
        "Quadric normals",
        &[
            ("GLU_SMOOTH", "100000"),
            ("GLU_FLAT", "100001"),
            ("GLU_NONE", "100002"),
        ],
    ),
    (
        "Quadric orientation",
        &[("GLU_OUTSIDE", "100020"), ("GLU_INSIDE", "100021")],
    ),
    (
        "Tessellator callbacks (GLU_BEGIN … GLU_EDGE_FLAG are the GLU 1.1 names)",
        &[
            ("GLU_TESS_BEGIN", "100100"),
            ("GLU_BEGIN", "100100"),
            ("GLU_TESS_VERTEX", "100101"),
            ("GLU_VERTEX", "100101"),
            ("GLU_TESS_END", "100102"),
            ("GLU_END", "100102"),
            ("GLU_TESS_ERROR", "100103"),
            ("GLU_TESS_EDGE_FLAG", "100104"),
            ("GLU_EDGE_FLAG", "100104"),
            ("GLU_TESS_COMBINE", "100105"),
            ("GLU_TESS_BEGIN_DATA", "100106"),
            ("GLU_TESS_VERTEX_DATA", "100107"),
            ("GLU_TESS_END_DATA", "100108"),
            ("GLU_TESS_ERROR_DATA", "100109"),
            ("GLU_TESS_EDGE_FLAG_DATA", "100110"),
            ("GLU_TESS_COMBINE_DATA", "100111"),
        ],
    ),
    (
        "Contour types (gluNextContour)",
        &[
            ("GLU_CW", "100120"),
            ("GLU_CCW", "100121"),
            ("GLU_INTERIOR", "100122"),
            ("GLU_EXTERIOR", "100123"),
            ("GLU_UNKNOWN", "100124"),
        ],
    ),
    (
        "Tessellator properties",
        &[
            ("GLU_TESS_WINDING_RULE", "100140"),
            ("GLU_TESS_BOUNDARY_ONLY", "100141"),
            ("GLU_TESS_TOLERANCE", "100142"),
        ],
    ),
    (
        "Tessellator errors",
        &[
            ("GLU_TESS_ERROR1", "100151"),
            ("GLU_TESS_ERROR2", "100152"),
            ("GLU_TESS_ERROR3", "100153"),
            ("GLU_TESS_ERROR4", "100154"),
            ("GLU_TESS_ERROR5", "100155"),
            ("GLU_TESS_ERROR6", "100156"),
            ("GLU_TESS_ERROR7", "100157"),
            ("GLU_TESS_ERROR8", "100158"),
            ("GLU_TESS_MISSING_BEGIN_POLYGON", "100151"),
            ("GLU_TESS_MISSING_BEGIN_CONTOUR", "100152"),
            ("GLU_TESS_MISSING_END_POLYGON", "100153"),
            ("GLU_TESS_MISSING_END_CONTOUR", "100154"),
            ("GLU_TESS_COORD_TOO_LARGE", "100155"),
            ("GLU_TESS_NEED_COMBINE_CALLBACK", "100156"),
        ],
    ),
    (
        "Winding rules",
        &[
            ("GLU_TESS_WINDING_ODD", "100130"),
            ("GLU_TESS_WINDING_NONZERO", "100131"),
            ("GLU_TESS_WINDING_POSITIVE", "100132"),
            ("GLU_TESS_WINDING_NEGATIVE", "100133"),
            ("GLU_TESS_WINDING_ABS_GEQ_TWO", "100134"),
        ],
    ),
];

/// Every GLU 1.3 entry point (plus gluNurbsCallbackDataEXT of GLU_EXT_nurbs_tessellator):
/// (return type, name, parameters).
pub const FUNCTIONS: &[(&str, &str, &str)] = &[
    // Initialization
    ("const GLubyte *", "gluErrorString", "GLenum errorCode"),
    ("const GLubyte *", "gluGetString", "GLenum name"),
    (
        "GLboolean",
        "gluCheckExtension",
        "const GLubyte *extName, const GLubyte *extString",
    ),
    // Mipmapping
    (
        "GLint",
        "gluScaleImage",
        "GLenum format, GLsizei widthin, GLsizei heightin, GLenum typein, const void *datain, \
         GLsizei widthout, GLsizei heightout, GLenum typeout, GLvoid *dataout",
    ),
    (
        "GLint",
        "gluBuild1DMipmaps",
        "GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type, const void *data",
    ),
    (
        "GLint",
        "gluBuild2DMipmaps",
        "GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format, \
         GLenum type, const void *data",
    ),
    (
        "GLint",
        "gluBuild3DMipmaps",
        "GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth, \
         GLenum format, GLenum type, const void *data",
    ),
    (
        "GLint",
        "gluBuild1DMipmapLevels",
        "GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type, \
         GLint level, GLint base, GLint max, const void *data",
    ),
    (
        "GLint",
        "gluBuild2DMipmapLevels",
        "GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLenum format, \
         GLenum type, GLint level, GLint base, GLint max, const void *data",
    ),
    (
        "GLint",
        "gluBuild3DMipmapLevels",
        "GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth, \
         GLenum format, GLenum type, GLint level, GLint base, GLint max, const void *data",
    ),
    // Matrix manipulation
    (
        "void",
        "gluOrtho2D",
        "GLdouble left, GLdouble right, GLdouble bottom, GLdouble top",
    ),
    (
        "void",
        "gluPerspective",
        "GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar",
    ),
    (
        "void",
        "gluLookAt",
        "GLdouble eyex, GLdouble eyey, GLdouble eyez, GLdouble centerx, GLdouble centery, \
         GLdouble centerz, GLdouble upx, GLdouble upy, GLdouble upz",
    ),
    (
        "void",
        "gluPickMatrix",
        "GLdouble x, GLdouble y, GLdouble deltax, GLdouble deltay, GLint *viewport",
    ),
    (
        "GLint",
        "gluProject",
        "GLdouble objx, GLdouble objy, GLdouble objz, const GLdouble *modelMatrix, \
         const GLdouble *projMatrix, const GLint *viewport, GLdouble *winx, GLdouble *winy, GLdouble *winz",
    ),
    (
        "GLint",
        "gluUnProject",
        "GLdouble winx, GLdouble winy, GLdouble winz, const GLdouble *modelMatrix, \
         const GLdouble *projMatrix, const GLint *viewport, GLdouble *objx, GLdouble *objy, GLdouble *objz",
    ),
    (
        "GLint",
        "gluUnProject4",
        "GLdouble winx, GLdouble winy, GLdouble winz, GLdouble clipw, const GLdouble *modelMatrix, \
         const GLdouble *projMatrix, const GLint *viewport, GLdouble nearVal, GLdouble farVal, \
         GLdouble *objx, GLdouble *objy, GLdouble *objz, GLdouble *objw",
    ),
    // Polygon tessellation
    ("GLUtesselator *", "gluNewTess", "void"),
    ("void", "gluDeleteTess", "GLUtesselator *tessobj"),
    (
        "void",
        "gluTessBeginPolygon",
        "GLUtesselator *tessobj, GLvoid *polygon_data",
    ),
    ("void", "gluTessBeginContour", "GLUtesselator *tessobj"),
    (
        "void",
        "gluTessVertex",
        "GLUtesselator *tessobj, GLdouble *coords, GLvoid *vertex_data",
    ),
    ("void", "gluTessEndContour", "GLUtesselator *tessobj"),
    ("void", "gluTessEndPolygon", "GLUtesselator *tessobj"),
    (
        "void",
        "gluTessCallback",
        "GLUtesselator *tessobj, GLenum which, _GLUfuncptr fn",
    ),
    (
        "void",
        "gluTessProperty",
        "GLUtesselator *tessobj, GLenum which, GLdouble value",
    ),
    (
        "void",
        "gluGetTessProperty",
        "GLUtesselator *tessobj, GLenum which, GLdouble *value",
    ),
    (
        "void",
        "gluTessNormal",
        "GLUtesselator *tessobj, GLdouble x, GLdouble y, GLdouble z",
    ),
    ("void", "gluBeginPolygon", "GLUtesselator *tessobj"),
    (
        "void",
        "gluNextContour",
        "GLUtesselator *tessobj, GLenum type",
    ),
    ("void", "gluEndPolygon", "GLUtesselator *tessobj"),
    // Quadrics
    ("GLUquadric *", "gluNewQuadric", "void"),
    ("void", "gluDeleteQuadric", "GLUquadric *quadobj"),
    (
        "void",
        "gluQuadricCallback",
        "GLUquadric *quadobj, GLenum which, _GLUfuncptr fn",
    ),
    (
        "void",
        "gluQuadricNormals",
        "GLUquadric *quadobj, GLenum normals",
    ),
    (
        "void",
        "gluQuadricTexture",
        "GLUquadric *quadobj, GLboolean textureCoords",
    ),
    (
        "void",
        "gluQuadricOrientation",
        "GLUquadric *quadobj, GLenum orientation",
    ),
    (
        "void",
        "gluQuadricDrawStyle",
        "GLUquadric *quadobj, GLenum drawStyle",
    ),
    (
        "void",
        "gluSphere",
        "GLUquadric *quadobj, GLdouble radius, GLint slices, GLint stacks",
    ),
    (
        "void",
        "gluCylinder",
        "GLUquadric *quadobj, GLdouble baseRadius, GLdouble topRadius, GLdouble height, \
         GLint slices, GLint stacks",
    ),
    (
        "void",
        "gluDisk",
        "GLUquadric *quadobj, GLdouble innerRadius, GLdouble outerRadius, GLint slices, GLint loops",
    ),
    (
        "void",
        "gluPartialDisk",
        "GLUquadric *quadobj, GLdouble innerRadius, GLdouble outerRadius, GLint slices, \
         GLint loops, GLdouble startAngle, GLdouble sweepAngle",
    ),
    // NURBS
    ("GLUnurbs *", "gluNewNurbsRenderer", "void"),
    ("void", "gluDeleteNurbsRenderer", "GLUnurbs *nurbsObj"),
    (
        "void",
        "gluNurbsCallback",
        "GLUnurbs *nurbsObj, GLenum which, _GLUfuncptr fn",
    ),
    (
        "void",
        "gluNurbsCallbackData",
        "GLUnurbs *nurbsObj, GLvoid *userData",
    ),
    (
        "void",
        "gluNurbsCallbackDataEXT",
        "GLUnurbs *nurbsObj, GLvoid *userData",
    ),
    ("void", "gluBeginCurve", "GLUnurbs *nurbsObj"),
    (
        "void",
        "gluNurbsCurve",
        "GLUnurbs *nurbsObj, GLint nknots, GLfloat *knot, GLint stride, GLfloat *ctlarray, \
         GLint order, GLenum type",
    ),
    ("void", "gluEndCurve", "GLUnurbs *nurbsObj"),
    ("void", "gluBeginSurface", "GLUnurbs *nurbsObj"),
    (
        "void",
        "gluNurbsSurface",
        "GLUnurbs *nurbsObj, GLint sknot_count, GLfloat *sknot, GLint tknot_count, \
         GLfloat *tknot, GLint s_stride, GLint t_stride, GLfloat *ctlarray, GLint sorder, \
         GLint torder, GLenum type",
    ),
    ("void", "gluEndSurface", "GLUnurbs *nurbsObj"),
    ("void", "gluBeginTrim", "GLUnurbs *nurbsObj"),
    (
        "void",
        "gluPwlCurve",
        "GLUnurbs *nurbsObj, GLint count, GLfloat *array, GLint stride, GLenum type",
    ),
    ("void", "gluEndTrim", "GLUnurbs *nurbsObj"),
    (
        "void",
        "gluNurbsProperty",
        "GLUnurbs *nurbsObj, GLenum property, GLfloat value",
    ),
    (
        "void",
        "gluGetNurbsProperty",
        "GLUnurbs *nurbsObj, GLenum property, GLfloat *value",
    ),
    (
        "void",
        "gluLoadSamplingMatrices",
        "GLUnurbs *nurbsObj, const GLfloat *modelMatrix, const GLfloat *projMatrix, const GLint *viewport",
    ),
];

/// `GLAPI <ret> GLAPIENTRY <name> (<params>);`, the declaration style of every softgl header.
pub fn prototype(ret: &str, name: &str, params: &str) -> String {
    let sep = if ret.ends_with('*') { "" } else { " " };
    format!("GLAPI {ret}{sep}GLAPIENTRY {name} ({params});\n")
}

pub fn glu_h() -> String {
    let mut out = String::new();
    out.push_str("/*\n * softgl <GL/glu.h>: the OpenGL Utility Library, version 1.3.\n *\n");
    out.push_str(
        " * Generated by softgl's build.rs from build_support/glu.rs. Do not edit.\n */\n\n",
    );
    out.push_str(
        "#if !defined(__glu_h__) && !defined(__GLU_H__)\n#define __glu_h__\n#define __GLU_H__\n\n",
    );
    out.push_str("#include <GL/gl.h>\n\n");
    out.push_str("#ifndef GLAPIENTRY\n#define GLAPIENTRY\n#endif\n");
    out.push_str("#ifndef GLAPIENTRYP\n#define GLAPIENTRYP GLAPIENTRY *\n#endif\n");
    out.push_str("#ifndef GLAPI\n#define GLAPI extern\n#endif\n\n");
    out.push_str("#ifdef __cplusplus\nextern \"C\" {\n#endif\n");
    for (comment, list) in ENUMS {
        let _ = writeln!(out, "\n/* {comment} */");
        for (name, value) in *list {
            let _ = writeln!(out, "#define {name:<40} {value}");
        }
        if *comment == "NURBS errors" {
            for i in 1..=37 {
                let _ = writeln!(
                    out,
                    "#define {:<40} {}",
                    format!("GLU_NURBS_ERROR{i}"),
                    100250 + i
                );
            }
        }
    }
    out.push_str("\n/* Largest coordinate gluTessVertex accepts. */\n");
    let _ = writeln!(out, "#define {:<40} 1.0e150", "GLU_TESS_MAX_COORD");
    out.push_str("\n/* Opaque objects; the *Obj names are the GLU 1.1 spellings. */\n");
    out.push_str(
        "#ifdef __cplusplus\nclass GLUnurbs;\nclass GLUquadric;\nclass GLUtesselator;\n#else\n",
    );
    out.push_str("typedef struct GLUnurbs GLUnurbs;\ntypedef struct GLUquadric GLUquadric;\n");
    out.push_str("typedef struct GLUtesselator GLUtesselator;\n#endif\n");
    out.push_str("typedef GLUnurbs GLUnurbsObj;\ntypedef GLUquadric GLUquadricObj;\n");
    out.push_str(
        "typedef GLUtesselator GLUtesselatorObj;\ntypedef GLUtesselator GLUtriangulatorObj;\n\n",
    );
    out.push_str("/* The type callbacks are passed as; cast each callback to it. */\n");
    out.push_str("typedef void (GLAPIENTRYP _GLUfuncptr)(void);\n\n");
    for (ret, name, params) in FUNCTIONS {
        let params = params.split_whitespace().collect::<Vec<_>>().join(" ");
        out.push_str(&prototype(ret, name, &params));
    }
    out.push_str("\n#ifdef __cplusplus\n}\n#endif\n\n#endif /* __glu_h__ */\n");
    out
}
