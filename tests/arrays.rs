//! Vertex arrays (spec 2.8), buffer objects (2.9), occlusion queries (4.1.6) and the
//! client attribute stack (6.1.16) through the C entry points: the chapter-6 defaults,
//! every class of bad input, and rendering checks read back from the framebuffer.

mod common;
use common::ctx::*;

use std::ffi::c_void;
use std::ptr::{null, null_mut};

use softgl::ffi::aliases::*;
use softgl::ffi::arrays::*;
use softgl::ffi::buffers::*;
use softgl::ffi::get::*;
use softgl::ffi::immediate::*;
use softgl::ffi::lighting::glLightfv;
use softgl::ffi::lists::*;
use softgl::ffi::select::{glFeedbackBuffer, glRenderMode};
use softgl::ffi::*;
use softgl::gl::*;
use softgl::osmesa::*;

fn error() -> GLenum {
    glGetError()
}

fn is_enabled(cap: GLenum) -> bool {
    glIsEnabled(cap) != 0
}

fn pointer(pname: GLenum) -> usize {
    let mut p: *mut c_void = std::ptr::dangling_mut();
    unsafe { glGetPointerv(pname, &mut p) };
    p as usize
}

fn buffer_param(target: GLenum, pname: GLenum) -> i32 {
    let mut v = -7;
    unsafe { glGetBufferParameteriv(target, pname, &mut v) };
    v
}

fn query_object(id: GLuint, pname: GLenum) -> u32 {
    let mut v = u32::MAX;
    unsafe { glGetQueryObjectuiv(id, pname, &mut v) };
    v
}

fn gen_buffer() -> GLuint {
    let mut b = 0;
    unsafe { glGenBuffers(1, &mut b) };
    b
}

/// A 4×4 square's corners at (x, 0), counter-clockwise, as x, y pairs.
fn square(x: f32) -> [f32; 8] {
    [x, 0.0, x + 4.0, 0.0, x + 4.0, 4.0, x, 4.0]
}

const ARRAYS: [GLenum; 8] = [
    GL_VERTEX_ARRAY,
    GL_NORMAL_ARRAY,
    GL_COLOR_ARRAY,
    GL_SECONDARY_COLOR_ARRAY,
    GL_INDEX_ARRAY,
    GL_FOG_COORD_ARRAY,
    GL_TEXTURE_COORD_ARRAY,
    GL_EDGE_FLAG_ARRAY,
];

#[test]
fn client_state_defaults_follow_tables_6_6_to_6_8() {
    let _c = Ctx::new(8, 8);
    for cap in ARRAYS {
        assert!(!is_enabled(cap), "{cap:#x}");
    }
    assert_eq!(integer(GL_VERTEX_ARRAY_SIZE), vec![4]);
    assert_eq!(integer(GL_VERTEX_ARRAY_TYPE), vec![GL_FLOAT as i32]);
    assert_eq!(integer(GL_VERTEX_ARRAY_STRIDE), vec![0]);
    assert_eq!(integer(GL_NORMAL_ARRAY_TYPE), vec![GL_FLOAT as i32]);
    assert_eq!(integer(GL_COLOR_ARRAY_SIZE), vec![4]);
    assert_eq!(integer(GL_SECONDARY_COLOR_ARRAY_SIZE), vec![3]);
    assert_eq!(integer(GL_INDEX_ARRAY_TYPE), vec![GL_FLOAT as i32]);
    assert_eq!(integer(GL_FOG_COORD_ARRAY_TYPE), vec![GL_FLOAT as i32]);
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_SIZE), vec![4]);
    assert_eq!(integer(GL_EDGE_FLAG_ARRAY_STRIDE), vec![0]);
    assert_eq!(integer(GL_CLIENT_ACTIVE_TEXTURE), vec![GL_TEXTURE0 as i32]);
    for b in [
        GL_ARRAY_BUFFER_BINDING,
        GL_ELEMENT_ARRAY_BUFFER_BINDING,
        GL_VERTEX_ARRAY_BUFFER_BINDING,
        GL_NORMAL_ARRAY_BUFFER_BINDING,
        GL_COLOR_ARRAY_BUFFER_BINDING,
        GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING,
        GL_INDEX_ARRAY_BUFFER_BINDING,
        GL_FOG_COORD_ARRAY_BUFFER_BINDING,
        GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING,
        GL_EDGE_FLAG_ARRAY_BUFFER_BINDING,
    ] {
        assert_eq!(integer(b), vec![0], "{b:#x}");
    }
    for p in [
        GL_VERTEX_ARRAY_POINTER,
        GL_NORMAL_ARRAY_POINTER,
        GL_COLOR_ARRAY_POINTER,
        GL_SECONDARY_COLOR_ARRAY_POINTER,
        GL_INDEX_ARRAY_POINTER,
        GL_FOG_COORD_ARRAY_POINTER,
        GL_TEXTURE_COORD_ARRAY_POINTER,
        GL_EDGE_FLAG_ARRAY_POINTER,
    ] {
        assert_eq!(pointer(p), 0, "{p:#x}");
    }
    assert_eq!(integer(GL_CLIENT_ATTRIB_STACK_DEPTH), vec![0]);
    assert_eq!(integer(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH), vec![16]);
    assert!(integer(GL_MAX_ELEMENTS_VERTICES)[0] > 0);
    assert!(integer(GL_MAX_ELEMENTS_INDICES)[0] > 0);
    let mut b = 9u8;
    unsafe { glGetBooleanv(GL_COLOR_ARRAY, &mut b) };
    assert_eq!(b, 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn pointer_commands_set_state_and_reject_bad_layouts() {
    let _c = Ctx::new(8, 8);
    let data = [0f32; 64];
    let p = data.as_ptr().cast::<c_void>();
    glVertexPointer(3, GL_SHORT, 12, p);
    assert_eq!(integer(GL_VERTEX_ARRAY_SIZE), vec![3]);
    assert_eq!(integer(GL_VERTEX_ARRAY_TYPE), vec![GL_SHORT as i32]);
    assert_eq!(integer(GL_VERTEX_ARRAY_STRIDE), vec![12]);
    assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), p as usize);
    // Each class of bad input leaves the state as it was.
    let cases: [(&dyn Fn(), GLenum); 16] = [
        (&|| glVertexPointer(1, GL_FLOAT, 0, p), GL_INVALID_VALUE),
        (&|| glVertexPointer(5, GL_FLOAT, 0, p), GL_INVALID_VALUE),
        (&|| glVertexPointer(3, GL_BYTE, 0, p), GL_INVALID_ENUM),
        (&|| glVertexPointer(3, GL_FLOAT, -4, p), GL_INVALID_VALUE),
        (&|| glNormalPointer(GL_UNSIGNED_BYTE, 0, p), GL_INVALID_ENUM),
        (&|| glNormalPointer(GL_FLOAT, -1, p), GL_INVALID_VALUE),
        (&|| glColorPointer(2, GL_FLOAT, 0, p), GL_INVALID_VALUE),
        (&|| glColorPointer(4, GL_2_BYTES, 0, p), GL_INVALID_ENUM),
        (
            &|| glSecondaryColorPointer(4, GL_FLOAT, 0, p),
            GL_INVALID_VALUE,
        ),
        (&|| glIndexPointer(GL_BYTE, 0, p), GL_INVALID_ENUM),
        (&|| glFogCoordPointer(GL_INT, 0, p), GL_INVALID_ENUM),
        (&|| glTexCoordPointer(5, GL_FLOAT, 0, p), GL_INVALID_VALUE),
        (
            &|| glTexCoordPointer(2, GL_UNSIGNED_INT, 0, p),
            GL_INVALID_ENUM,
        ),
        (&|| glEdgeFlagPointer(-1, p), GL_INVALID_VALUE),
        (&|| glEnableClientState(GL_LIGHTING), GL_INVALID_ENUM),
        (&|| glClientActiveTexture(GL_TEXTURE0 + 4), GL_INVALID_ENUM),
    ];
    for (i, (f, e)) in cases.iter().enumerate() {
        f();
        assert_eq!(error(), *e, "case {i}");
    }
    assert_eq!(integer(GL_VERTEX_ARRAY_SIZE), vec![3]);
    assert_eq!(integer(GL_VERTEX_ARRAY_STRIDE), vec![12]);
    assert_eq!(integer(GL_CLIENT_ACTIVE_TEXTURE), vec![GL_TEXTURE0 as i32]);
    // Every type table 2.4 allows is accepted.
    for t in [
        GL_BYTE,
        GL_UNSIGNED_BYTE,
        GL_SHORT,
        GL_UNSIGNED_SHORT,
        GL_INT,
        GL_UNSIGNED_INT,
        GL_FLOAT,
        GL_DOUBLE,
    ] {
        glColorPointer(3, t, 0, p);
        glSecondaryColorPointer(3, t, 0, p);
    }
    for t in [GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE] {
        glNormalPointer(t, 0, p);
    }
    for t in [GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE] {
        glIndexPointer(t, 0, p);
    }
    for size in 1..=4 {
        for t in [GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE] {
            glTexCoordPointer(size, t, 0, p);
            if size > 1 {
                glVertexPointer(size, t, 0, p);
            }
        }
    }
    glFogCoordPointer(GL_DOUBLE, 8, p);
    glEdgeFlagPointer(1, p);
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(integer(GL_FOG_COORD_ARRAY_TYPE), vec![GL_DOUBLE as i32]);
    assert_eq!(integer(GL_EDGE_FLAG_ARRAY_STRIDE), vec![1]);
    // Client commands inside glBegin/glEnd are errors (spec 2.6.3 permits one).
    glBegin(GL_POINTS);
    glVertexPointer(2, GL_FLOAT, 0, p);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert!(!is_enabled(GL_VERTEX_ARRAY));
}

#[test]
fn texture_coordinate_arrays_are_per_client_active_unit() {
    let _c = Ctx::new(8, 8);
    let data = [0f32; 8];
    glClientActiveTextureARB(GL_TEXTURE2);
    assert_eq!(integer(GL_CLIENT_ACTIVE_TEXTURE), vec![GL_TEXTURE2 as i32]);
    glTexCoordPointer(2, GL_SHORT, 4, data.as_ptr().cast());
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    assert!(is_enabled(GL_TEXTURE_COORD_ARRAY));
    glClientActiveTexture(GL_TEXTURE0);
    assert!(!is_enabled(GL_TEXTURE_COORD_ARRAY));
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_SIZE), vec![4]);
    assert_eq!(pointer(GL_TEXTURE_COORD_ARRAY_POINTER), 0);
    glClientActiveTexture(GL_TEXTURE2);
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_SIZE), vec![2]);
    assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_STRIDE), vec![4]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn draw_arrays_and_elements_draw_the_mesh() {
    let mut c = Ctx::new(16, 8);
    ortho(&c);
    let v = [square(0.0), square(8.0)].concat();
    glVertexPointer(2, GL_FLOAT, 0, v.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glColor3f(1.0, 0.0, 0.0);
    glDrawArrays(GL_QUADS, 0, 8);
    assert_eq!(c.covered(), 32);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_QUADS, 4, 4);
    assert_eq!(c.covered(), 16);
    assert_eq!(c.pixel(9, 1)[0], 255);
    assert_eq!(c.pixel(1, 1)[0], 0);
    // Each index type.
    let ub: [u8; 6] = [0, 1, 2, 0, 2, 3];
    let us: [u16; 6] = [4, 5, 6, 4, 6, 7];
    let ui: [u32; 6] = [0, 1, 2, 0, 2, 3];
    for (t, p, n) in [
        (GL_UNSIGNED_BYTE, ub.as_ptr().cast::<c_void>(), 16),
        (GL_UNSIGNED_SHORT, us.as_ptr().cast(), 16),
        (GL_UNSIGNED_INT, ui.as_ptr().cast(), 16),
    ] {
        glClear(GL_COLOR_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, 6, t, p);
        assert_eq!(c.covered(), n, "type {t:#x}");
    }
    assert_eq!(c.pixel(1, 1)[0], 255);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawRangeElements(GL_TRIANGLES, 4, 7, 6, GL_UNSIGNED_SHORT, us.as_ptr().cast());
    assert_eq!(c.covered(), 16);
    assert_eq!(c.pixel(9, 1)[0], 255);
    // MultiDraw: two ranges, a zero count skipped.
    glClear(GL_COLOR_BUFFER_BIT);
    let first = [0, 4, 0];
    let count = [4, 4, 0];
    unsafe { glMultiDrawArrays(GL_QUADS, first.as_ptr(), count.as_ptr(), 3) };
    assert_eq!(c.covered(), 32);
    glClear(GL_COLOR_BUFFER_BIT);
    let counts = [6, 6];
    let lists = [ub.as_ptr().cast::<c_void>(), us.as_ptr().cast()];
    unsafe {
        glMultiDrawElements(
            GL_TRIANGLES,
            counts.as_ptr(),
            GL_UNSIGNED_BYTE,
            lists.as_ptr(),
            1,
        )
    };
    assert_eq!(c.covered(), 16);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn draw_commands_reject_bad_input() {
    let mut c = Ctx::new(8, 8);
    ortho(&c);
    let v = square(0.0);
    let ix: [u8; 4] = [0, 1, 2, 3];
    glVertexPointer(2, GL_FLOAT, 0, v.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    let p = ix.as_ptr().cast::<c_void>();
    let first = [0];
    let count = [4];
    let neg = [-1];
    let lists = [p];
    let cases: [(&dyn Fn(), GLenum); 14] = [
        (&|| glDrawArrays(GL_POLYGON + 1, 0, 4), GL_INVALID_ENUM),
        // Both bad: the count's error first, as Mesa.
        (
            &|| glDrawElements(GL_POLYGON + 1, -1, GL_UNSIGNED_BYTE, p),
            GL_INVALID_VALUE,
        ),
        (&|| glDrawArrays(GL_QUADS, 0, -1), GL_INVALID_VALUE),
        (&|| glDrawArrays(GL_QUADS, -1, 4), GL_INVALID_VALUE),
        (&|| glDrawElements(GL_QUADS, 4, GL_INT, p), GL_INVALID_ENUM),
        (&|| glDrawElements(GL_QUADS, 4, GL_BYTE, p), GL_INVALID_ENUM),
        (
            &|| glDrawElements(GL_QUADS, -4, GL_UNSIGNED_BYTE, p),
            GL_INVALID_VALUE,
        ),
        (
            &|| glDrawElements(0x1234, 4, GL_UNSIGNED_BYTE, p),
            GL_INVALID_ENUM,
        ),
        (
            &|| glDrawRangeElements(GL_QUADS, 3, 0, 4, GL_UNSIGNED_BYTE, p),
            GL_INVALID_VALUE,
        ),
        (&|| glArrayElement(-1), GL_INVALID_VALUE),
        (
            &|| unsafe { glMultiDrawArrays(GL_QUADS, first.as_ptr(), count.as_ptr(), -1) },
            GL_INVALID_VALUE,
        ),
        (
            &|| unsafe { glMultiDrawArrays(GL_QUADS, first.as_ptr(), neg.as_ptr(), 1) },
            GL_INVALID_VALUE,
        ),
        (
            &|| unsafe {
                glMultiDrawElements(GL_QUADS, count.as_ptr(), GL_FLOAT, lists.as_ptr(), 1)
            },
            GL_INVALID_ENUM,
        ),
        (
            &|| unsafe {
                glMultiDrawElements(
                    GL_QUADS,
                    count.as_ptr(),
                    GL_UNSIGNED_BYTE,
                    lists.as_ptr(),
                    -2,
                )
            },
            GL_INVALID_VALUE,
        ),
    ];
    for (i, (f, e)) in cases.iter().enumerate() {
        f();
        assert_eq!(error(), *e, "case {i}");
    }
    assert_eq!(c.covered(), 0);
    // Draw commands inside glBegin/glEnd.
    glBegin(GL_POINTS);
    glDrawArrays(GL_QUADS, 0, 4);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, p);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    // NULL pointers draw nothing and do not crash.
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, null());
    glVertexPointer(2, GL_FLOAT, 0, null());
    glDrawArrays(GL_QUADS, 0, 4);
    unsafe { glMultiDrawArrays(GL_QUADS, null(), null(), 4) };
    assert_eq!(c.covered(), 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn commands_without_a_current_context_are_ignored() {
    std::thread::spawn(|| {
        let v = square(0.0);
        glVertexPointer(2, GL_FLOAT, 0, v.as_ptr().cast());
        glEnableClientState(GL_VERTEX_ARRAY);
        glDrawArrays(GL_QUADS, 0, 4);
        glArrayElement(0);
        let mut b = 5;
        unsafe { glGenBuffers(1, &mut b) };
        assert_eq!(b, 5);
        assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE).is_null());
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
        glBeginQuery(GL_SAMPLES_PASSED, 1);
        assert_eq!(glGetError(), GL_NO_ERROR);
    })
    .join()
    .unwrap();
}

#[test]
fn array_element_inside_begin_and_current_values() {
    let mut c = Ctx::new(8, 8);
    ortho(&c);
    let v = square(0.0);
    let colors: [u8; 12] = [0, 255, 0, 0, 255, 0, 0, 255, 0, 0, 0, 255];
    glVertexPointer(2, GL_FLOAT, 0, v.as_ptr().cast());
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, colors.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glShadeModel(GL_FLAT);
    glBegin(GL_QUADS);
    for i in 0..4 {
        glArrayElement(i);
    }
    glEnd();
    // Flat shading takes the last vertex's colour (blue) for a quad.
    assert_eq!(c.pixel(1, 1), [0, 0, 255, 255]);
    // ArrayElement sets the current values as the commands it stands for.
    assert_eq!(float(GL_CURRENT_COLOR), vec![0.0, 0.0, 1.0, 1.0]);
    glDisableClientState(GL_VERTEX_ARRAY);
    glArrayElement(0);
    assert_eq!(float(GL_CURRENT_COLOR), vec![0.0, 1.0, 0.0, 1.0]);
    // After DrawArrays the values of enabled arrays are indeterminate; softgl keeps
    // them as they were (as Mesa); disabled ones are unchanged (spec 2.8).
    glEnableClientState(GL_VERTEX_ARRAY);
    glColor3f(1.0, 1.0, 0.0);
    glNormal3f(0.0, 1.0, 0.0);
    glDrawArrays(GL_QUADS, 0, 4);
    assert_eq!(float(GL_CURRENT_COLOR), vec![1.0, 1.0, 0.0, 1.0]);
    assert_eq!(float(GL_CURRENT_NORMAL), vec![0.0, 1.0, 0.0]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn colour_arrays_convert_as_glcolor_does() {
    let mut c = Ctx::new(4, 4);
    ortho(&c);
    let v = square(0.0);
    glVertexPointer(2, GL_FLOAT, 0, v.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    let half_s = [i16::MAX / 2; 16];
    let full_us = [u16::MAX; 16];
    let neg_b = [-128i8; 16];
    let half_f = [0.5f32; 16];
    let half_d = [0.25f64; 16];
    let half_ui = [u32::MAX / 2; 16];
    for (t, p, want) in [
        (GL_SHORT, half_s.as_ptr().cast::<c_void>(), 127),
        (GL_UNSIGNED_SHORT, full_us.as_ptr().cast(), 255),
        (GL_BYTE, neg_b.as_ptr().cast(), 0),
        (GL_FLOAT, half_f.as_ptr().cast(), 128),
        (GL_DOUBLE, half_d.as_ptr().cast(), 64),
        (GL_UNSIGNED_INT, half_ui.as_ptr().cast(), 128),
    ] {
        glColorPointer(4, t, 0, p);
        glDrawArrays(GL_QUADS, 0, 4);
        assert_eq!(c.pixel(1, 1)[0], want, "type {t:#x}");
    }
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn interleaved_arrays_follow_table_2_5() {
    let _c = Ctx::new(4, 4);
    let data = [0u8; 256];
    let p = data.as_ptr() as usize;
    let f = 4usize;
    // format, (tex size, colour size and type, normal, vertex size),
    // offsets (colour, normal, vertex), stride.
    #[allow(clippy::type_complexity)]
    let table: [(
        GLenum,
        i32,
        Option<(i32, GLenum)>,
        bool,
        i32,
        [usize; 3],
        usize,
    ); 14] = [
        (GL_V2F, 0, None, false, 2, [0, 0, 0], 2 * f),
        (GL_V3F, 0, None, false, 3, [0, 0, 0], 3 * f),
        (
            GL_C4UB_V2F,
            0,
            Some((4, GL_UNSIGNED_BYTE)),
            false,
            2,
            [0, 0, f],
            3 * f,
        ),
        (
            GL_C4UB_V3F,
            0,
            Some((4, GL_UNSIGNED_BYTE)),
            false,
            3,
            [0, 0, f],
            4 * f,
        ),
        (
            GL_C3F_V3F,
            0,
            Some((3, GL_FLOAT)),
            false,
            3,
            [0, 0, 3 * f],
            6 * f,
        ),
        (GL_N3F_V3F, 0, None, true, 3, [0, 0, 3 * f], 6 * f),
        (
            GL_C4F_N3F_V3F,
            0,
            Some((4, GL_FLOAT)),
            true,
            3,
            [0, 4 * f, 7 * f],
            10 * f,
        ),
        (GL_T2F_V3F, 2, None, false, 3, [0, 0, 2 * f], 5 * f),
        (GL_T4F_V4F, 4, None, false, 4, [0, 0, 4 * f], 8 * f),
        (
            GL_T2F_C4UB_V3F,
            2,
            Some((4, GL_UNSIGNED_BYTE)),
            false,
            3,
            [2 * f, 0, 3 * f],
            6 * f,
        ),
        (
            GL_T2F_C3F_V3F,
            2,
            Some((3, GL_FLOAT)),
            false,
            3,
            [2 * f, 0, 5 * f],
            8 * f,
        ),
        (GL_T2F_N3F_V3F, 2, None, true, 3, [0, 2 * f, 5 * f], 8 * f),
        (
            GL_T2F_C4F_N3F_V3F,
            2,
            Some((4, GL_FLOAT)),
            true,
            3,
            [2 * f, 6 * f, 9 * f],
            12 * f,
        ),
        (
            GL_T4F_C4F_N3F_V4F,
            4,
            Some((4, GL_FLOAT)),
            true,
            4,
            [4 * f, 8 * f, 11 * f],
            15 * f,
        ),
    ];
    for (fmt, st, color, normal, sv, [pc, pn, pv], s) in table {
        // Arrays InterleavedArrays disables, enabled beforehand.
        for cap in ARRAYS {
            glEnableClientState(cap);
        }
        glInterleavedArrays(fmt, 0, data.as_ptr().cast());
        assert_eq!(error(), GL_NO_ERROR, "{fmt:#x}");
        for cap in [
            GL_EDGE_FLAG_ARRAY,
            GL_INDEX_ARRAY,
            GL_SECONDARY_COLOR_ARRAY,
            GL_FOG_COORD_ARRAY,
        ] {
            assert!(!is_enabled(cap), "{fmt:#x} {cap:#x}");
        }
        assert!(is_enabled(GL_VERTEX_ARRAY));
        assert_eq!(integer(GL_VERTEX_ARRAY_SIZE), vec![sv], "{fmt:#x}");
        assert_eq!(integer(GL_VERTEX_ARRAY_STRIDE), vec![s as i32], "{fmt:#x}");
        assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), p + pv, "{fmt:#x}");
        assert_eq!(is_enabled(GL_TEXTURE_COORD_ARRAY), st > 0, "{fmt:#x}");
        if st > 0 {
            assert_eq!(integer(GL_TEXTURE_COORD_ARRAY_SIZE), vec![st]);
            assert_eq!(pointer(GL_TEXTURE_COORD_ARRAY_POINTER), p);
        }
        assert_eq!(is_enabled(GL_COLOR_ARRAY), color.is_some(), "{fmt:#x}");
        if let Some((sc, tc)) = color {
            assert_eq!(integer(GL_COLOR_ARRAY_SIZE), vec![sc], "{fmt:#x}");
            assert_eq!(integer(GL_COLOR_ARRAY_TYPE), vec![tc as i32], "{fmt:#x}");
            assert_eq!(pointer(GL_COLOR_ARRAY_POINTER), p + pc, "{fmt:#x}");
        }
        assert_eq!(is_enabled(GL_NORMAL_ARRAY), normal, "{fmt:#x}");
        if normal {
            assert_eq!(pointer(GL_NORMAL_ARRAY_POINTER), p + pn, "{fmt:#x}");
        }
    }
    // An explicit stride is kept.
    glInterleavedArrays(GL_C4UB_V2F, 20, data.as_ptr().cast());
    assert_eq!(integer(GL_COLOR_ARRAY_STRIDE), vec![20]);
    glInterleavedArrays(GL_V2F + 100, 0, data.as_ptr().cast());
    assert_eq!(error(), GL_INVALID_ENUM);
    glInterleavedArrays(GL_V2F, -1, data.as_ptr().cast());
    assert_eq!(error(), GL_INVALID_VALUE);
}

#[test]
fn interleaved_c4ub_v2f_renders() {
    let mut c = Ctx::new(8, 4);
    ortho(&c);
    #[repr(C)]
    struct V {
        c: [u8; 4],
        p: [f32; 2],
    }
    let q = square(4.0);
    let verts: Vec<V> = (0..4)
        .map(|i| V {
            c: [0, 200, 100, 255],
            p: [q[2 * i], q[2 * i + 1]],
        })
        .collect();
    glInterleavedArrays(GL_C4UB_V2F, 0, verts.as_ptr().cast());
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    assert_eq!(c.pixel(5, 1), [0, 200, 100, 255]);
    assert_eq!(c.pixel(1, 1), [0, 0, 0, 0]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn display_lists_record_the_array_data_at_compile_time() {
    let mut c = Ctx::new(16, 8);
    ortho(&c);
    let mut v = square(0.0);
    glVertexPointer(2, GL_FLOAT, 0, v.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glColor3f(1.0, 0.0, 0.0);
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 4);
    // Client-state commands execute immediately, even while compiling.
    glDisableClientState(GL_VERTEX_ARRAY);
    assert!(!is_enabled(GL_VERTEX_ARRAY));
    glEnableClientState(GL_VERTEX_ARRAY);
    let ix: [u8; 4] = [0, 1, 2, 3];
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, ix.as_ptr().cast());
    glBegin(GL_QUADS);
    glArrayElement(0);
    glArrayElement(1);
    glArrayElement(2);
    glArrayElement(3);
    glEnd();
    glDrawArrays(GL_QUADS, 0, -1); // an error when the list runs
    glEndList();
    assert_eq!(c.covered(), 0);
    assert_eq!(error(), GL_NO_ERROR);
    // The data change after compiling does not reach the list.
    v.copy_from_slice(&square(8.0));
    glDisableClientState(GL_VERTEX_ARRAY);
    glCallList(l);
    assert_eq!(c.covered(), 16);
    assert_eq!(c.pixel(1, 1)[0], 255);
    assert_eq!(c.pixel(9, 1)[0], 0);
    assert_eq!(error(), GL_INVALID_VALUE);
}

#[test]
fn buffer_objects_defaults_data_and_parameters() {
    let _c = Ctx::new(4, 4);
    let mut names = [0u32; 3];
    unsafe { glGenBuffers(3, names.as_mut_ptr()) };
    assert!(names.iter().all(|&n| n != 0));
    assert!(names[0] != names[1] && names[1] != names[2]);
    // A name from GenBuffers is a buffer once bound (spec 2.9).
    assert_eq!(glIsBuffer(names[0]), 0);
    glBindBuffer(GL_ARRAY_BUFFER, names[0]);
    assert_eq!(glIsBuffer(names[0]), 1);
    assert_eq!(integer(GL_ARRAY_BUFFER_BINDING), vec![names[0] as i32]);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 0);
    assert_eq!(
        buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_USAGE),
        GL_STATIC_DRAW as i32
    );
    assert_eq!(
        buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS),
        GL_READ_WRITE as i32
    );
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 0);
    let bytes: Vec<u8> = (0..32).collect();
    for usage in [
        GL_STREAM_DRAW,
        GL_STREAM_READ,
        GL_STREAM_COPY,
        GL_STATIC_DRAW,
        GL_STATIC_READ,
        GL_STATIC_COPY,
        GL_DYNAMIC_DRAW,
        GL_DYNAMIC_READ,
        GL_DYNAMIC_COPY,
    ] {
        glBufferData(GL_ARRAY_BUFFER, 32, bytes.as_ptr().cast(), usage);
        assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_USAGE), usage as i32);
    }
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 32);
    let mut back = [0u8; 8];
    glGetBufferSubData(GL_ARRAY_BUFFER, 10, 8, back.as_mut_ptr().cast());
    assert_eq!(back, [10, 11, 12, 13, 14, 15, 16, 17]);
    glBufferSubData(GL_ARRAY_BUFFER, 30, 2, [99u8, 98].as_ptr().cast());
    glGetBufferSubData(GL_ARRAY_BUFFER, 28, 4, back.as_mut_ptr().cast());
    assert_eq!(back[..4], [28, 29, 99, 98]);
    // NULL data: a store of the size asked for.
    glBufferData(GL_ARRAY_BUFFER, 5, null(), GL_DYNAMIC_DRAW);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 5);
    assert_eq!(error(), GL_NO_ERROR);
    // The element array target has its own binding.
    unsafe { glBindBufferARB(GL_ELEMENT_ARRAY_BUFFER, names[1]) };
    assert_eq!(
        integer(GL_ELEMENT_ARRAY_BUFFER_BINDING),
        vec![names[1] as i32]
    );
    assert_eq!(buffer_param(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE), 0);
    // DeleteBuffers unbinds; unused names and zero are ignored.
    let v = [0f32; 4];
    glVertexPointer(2, GL_FLOAT, 0, 8 as *const c_void);
    assert_eq!(
        integer(GL_VERTEX_ARRAY_BUFFER_BINDING),
        vec![names[0] as i32]
    );
    let doomed = [names[0], names[1], 0, 12345];
    unsafe { glDeleteBuffers(4, doomed.as_ptr()) };
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(glIsBuffer(names[0]), 0);
    assert_eq!(integer(GL_ARRAY_BUFFER_BINDING), vec![0]);
    assert_eq!(integer(GL_ELEMENT_ARRAY_BUFFER_BINDING), vec![0]);
    assert_eq!(integer(GL_VERTEX_ARRAY_BUFFER_BINDING), vec![0]);
    glVertexPointer(2, GL_FLOAT, 0, v.as_ptr().cast());
    assert_eq!(integer(GL_VERTEX_ARRAY_BUFFER_BINDING), vec![0]);
}

#[test]
fn buffer_objects_reject_bad_input() {
    let _c = Ctx::new(4, 4);
    let b = gen_buffer();
    let data = [0u8; 16];
    let d = data.as_ptr().cast::<c_void>();
    // Zero bound: no object to modify or query.
    glBufferData(GL_ARRAY_BUFFER, 16, d, GL_STATIC_DRAW);
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY).is_null());
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), -7);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    let mut out = [0u8; 16];
    let o = out.as_mut_ptr().cast::<c_void>();
    let cases: [(&dyn Fn(), GLenum); 15] = [
        (&|| glBindBuffer(GL_TEXTURE_2D, b), GL_INVALID_ENUM),
        (
            &|| glBufferData(GL_TEXTURE_2D, 16, d, GL_STATIC_DRAW),
            GL_INVALID_ENUM,
        ),
        (
            &|| glBufferData(GL_ARRAY_BUFFER, 16, d, GL_READ_ONLY),
            GL_INVALID_ENUM,
        ),
        (
            &|| glBufferData(GL_ARRAY_BUFFER, -1, d, GL_STATIC_DRAW),
            GL_INVALID_VALUE,
        ),
        (
            &|| glBufferData(GL_ARRAY_BUFFER, isize::MAX, null(), GL_STATIC_DRAW),
            GL_OUT_OF_MEMORY,
        ),
        (
            &|| glBufferSubData(GL_ARRAY_BUFFER, 8, 9, d),
            GL_INVALID_VALUE,
        ),
        (
            &|| glBufferSubData(GL_ARRAY_BUFFER, -1, 4, d),
            GL_INVALID_VALUE,
        ),
        (
            &|| glBufferSubData(GL_ARRAY_BUFFER, 0, -4, d),
            GL_INVALID_VALUE,
        ),
        (
            &|| glBufferSubData(GL_ARRAY_BUFFER, isize::MAX, isize::MAX, d),
            GL_INVALID_VALUE,
        ),
        (
            &|| glGetBufferSubData(GL_ARRAY_BUFFER, 16, 1, o),
            GL_INVALID_VALUE,
        ),
        (
            &|| {
                glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY + 5);
            },
            GL_INVALID_ENUM,
        ),
        (
            &|| {
                glUnmapBuffer(GL_ARRAY_BUFFER);
            },
            GL_INVALID_OPERATION,
        ),
        (
            &|| {
                buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER);
            },
            GL_INVALID_ENUM,
        ),
        (
            &|| unsafe { glGenBuffers(-1, null_mut()) },
            GL_INVALID_VALUE,
        ),
        (
            &|| unsafe { glGenBuffers(i32::MAX, null_mut()) },
            GL_OUT_OF_MEMORY,
        ),
    ];
    glBufferData(GL_ARRAY_BUFFER, 16, d, GL_STATIC_DRAW);
    for (i, (f, e)) in cases.iter().enumerate() {
        f();
        assert_eq!(error(), *e, "case {i}");
    }
    // The failed BufferData calls left the store alone.
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 16);
    unsafe { glDeleteBuffers(-1, null()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glBufferData(GL_ARRAY_BUFFER, 4, d, GL_STATIC_DRAW);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(integer(GL_ARRAY_BUFFER_BINDING), vec![b as i32]);
}

#[test]
fn mapping_gives_the_store_until_unmap() {
    let mut c = Ctx::new(8, 8);
    ortho(&c);
    let b = gen_buffer();
    unsafe { glBindBufferARB(GL_ARRAY_BUFFER, b) };
    unsafe { glBufferDataARB(GL_ARRAY_BUFFER, 32, null(), GL_DYNAMIC_DRAW) };
    let p = unsafe { glMapBufferARB(GL_ARRAY_BUFFER, GL_WRITE_ONLY) } as *mut f32;
    assert!(!p.is_null());
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 1);
    assert_eq!(
        buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS),
        GL_WRITE_ONLY as i32
    );
    let mut mp: *mut c_void = null_mut();
    unsafe { glGetBufferPointervARB(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mut mp) };
    assert_eq!(mp as usize, p as usize);
    // Mapping twice, writing, reading or drawing from a mapped buffer: errors.
    assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE).is_null());
    assert_eq!(error(), GL_INVALID_OPERATION);
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, [0u8; 4].as_ptr().cast());
    assert_eq!(error(), GL_INVALID_OPERATION);
    let mut out = [0u8; 4];
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, out.as_mut_ptr().cast());
    assert_eq!(error(), GL_INVALID_OPERATION);
    glVertexPointer(2, GL_FLOAT, 0, null());
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    assert_eq!(error(), GL_INVALID_OPERATION);
    let q = square(0.0);
    unsafe { std::ptr::copy_nonoverlapping(q.as_ptr(), p, 8) };
    assert_eq!(unsafe { glUnmapBufferARB(GL_ARRAY_BUFFER) }, 1);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 0);
    unsafe { glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mut mp) };
    assert!(mp.is_null());
    glDrawArrays(GL_QUADS, 0, 4);
    assert_eq!(c.covered(), 16);
    let mut back = [0f32; 8];
    unsafe { glGetBufferSubDataARB(GL_ARRAY_BUFFER, 0, 32, back.as_mut_ptr().cast()) };
    assert_eq!(back, q);
    // BufferData on a mapped buffer unmaps it, without an error.
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    glBufferData(GL_ARRAY_BUFFER, 8, null(), GL_STATIC_DRAW);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 0);
    assert_eq!(error(), GL_NO_ERROR);
    // An empty store has nothing to map (as Mesa).
    glBufferData(GL_ARRAY_BUFFER, 0, null(), GL_STATIC_DRAW);
    assert!(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY).is_null());
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), 0);
}

#[test]
fn arrays_in_buffers_are_offsets_and_reads_stay_inside() {
    let mut c = Ctx::new(16, 8);
    ortho(&c);
    let vbo = gen_buffer();
    let ibo = gen_buffer();
    let v = [square(0.0), square(8.0)].concat();
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, 64, v.as_ptr().cast(), GL_STATIC_DRAW);
    // The second square, by offset.
    glVertexPointer(2, GL_FLOAT, 0, 32 as *const c_void);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    assert_eq!(integer(GL_VERTEX_ARRAY_BUFFER_BINDING), vec![vbo as i32]);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    assert_eq!(c.covered(), 16);
    assert_eq!(c.pixel(9, 1)[0], 255);
    // Indices from the element array buffer, by offset.
    glClear(GL_COLOR_BUFFER_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glVertexPointer(2, GL_FLOAT, 0, null());
    let ix: [u16; 8] = [9, 9, 0, 1, 2, 0, 2, 3];
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferData(
        GL_ELEMENT_ARRAY_BUFFER,
        16,
        ix.as_ptr().cast(),
        GL_STATIC_DRAW,
    );
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, 4 as *const c_void);
    assert_eq!(c.covered(), 16);
    assert_eq!(c.pixel(1, 1)[0], 255);
    // Indices past the element buffer's end, index values past the vertex buffer's,
    // vertex offsets past it and huge counts: nothing drawn, nothing read outside.
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, 6 as *const c_void);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, null());
    glDrawElements(GL_TRIANGLES, i32::MAX, GL_UNSIGNED_INT, null());
    glDrawElements(
        GL_TRIANGLES,
        3,
        GL_UNSIGNED_SHORT,
        usize::MAX as *const c_void,
    );
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDrawArrays(GL_QUADS, 6, 4);
    glDrawArrays(GL_QUADS, 0, i32::MAX);
    glDrawArrays(GL_POINTS, i32::MAX, i32::MAX);
    glArrayElement(8);
    glArrayElement(i32::MAX);
    glVertexPointer(2, GL_FLOAT, 0, 60 as *const c_void);
    glDrawArrays(GL_POINTS, 0, 1);
    glVertexPointer(2, GL_FLOAT, i32::MAX, usize::MAX as *const c_void);
    glDrawArrays(GL_POINTS, 0, 3);
    assert_eq!(c.covered(), 0);
    assert_eq!(error(), GL_NO_ERROR);
    // An array whose buffer was deleted has no data.
    glVertexPointer(2, GL_FLOAT, 0, null());
    unsafe { glDeleteBuffers(1, &vbo) };
    glDrawArrays(GL_QUADS, 0, 4);
    assert_eq!(c.covered(), 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn buffers_are_shared_by_a_share_group() {
    let a = Ctx::new(8, 8);
    let b1 = gen_buffer();
    glBindBuffer(GL_ARRAY_BUFFER, b1);
    glBufferData(GL_ARRAY_BUFFER, 12, null(), GL_STATIC_DRAW);
    let b = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, a.ctx);
    let mut buf = vec![0u8; 8 * 8 * 4];
    assert_eq!(
        OSMesaMakeCurrent(b, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8),
        1
    );
    assert_eq!(glIsBuffer(b1), 1);
    // Bindings are per context.
    assert_eq!(integer(GL_ARRAY_BUFFER_BINDING), vec![0]);
    glBindBuffer(GL_ARRAY_BUFFER, b1);
    assert_eq!(buffer_param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 12);
    // A name from the other context's GenBuffers is not handed out again.
    assert_ne!(gen_buffer(), b1);
    OSMesaDestroyContext(b);
}

#[test]
fn occlusion_queries_count_the_fragments_that_pass() {
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    let mut q = [0u32; 2];
    unsafe { glGenQueries(2, q.as_mut_ptr()) };
    assert_eq!(glIsQuery(q[0]), 0);
    let mut v = -1;
    unsafe { glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &mut v) };
    assert!(v >= 32);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    assert_eq!(glIsQuery(q[0]), 1);
    unsafe { glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &mut v) };
    assert_eq!(v, q[0] as i32);
    glRectf(0.0, 0.0, 4.0, 4.0);
    glRectf(2.0, 2.0, 7.0, 5.0);
    glEndQuery(GL_SAMPLES_PASSED);
    unsafe { glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &mut v) };
    assert_eq!(v, 0);
    assert_eq!(query_object(q[0], GL_QUERY_RESULT_AVAILABLE), 1);
    // Without a depth test every fragment passes, overlap counted twice.
    assert_eq!(query_object(q[0], GL_QUERY_RESULT), 16 + 15);
    // With the depth test, the fragments behind the first rectangle fail.
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glRectf(0.0, 0.0, 8.0, 8.0);
    unsafe { glBeginQueryARB(GL_SAMPLES_PASSED, q[1]) };
    glBegin(GL_QUADS);
    // Farther than the rectangle at z = 0 (glOrtho looks down -z).
    glVertex3f(4.0, 4.0, -0.5);
    glVertex3f(12.0, 4.0, -0.5);
    glVertex3f(12.0, 12.0, -0.5);
    glVertex3f(4.0, 12.0, -0.5);
    glEnd();
    unsafe { glEndQueryARB(GL_SAMPLES_PASSED) };
    let mut r = 0i32;
    unsafe { glGetQueryObjectivARB(q[1], GL_QUERY_RESULT, &mut r) };
    assert_eq!(r, 64 - 16);
    // Fragments drawn after EndQuery do not count.
    glRectf(0.0, 0.0, 16.0, 16.0);
    assert_eq!(query_object(q[1], GL_QUERY_RESULT), 48);
    // The stencil test's failures do not count either.
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xff);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glRectf(0.0, 0.0, 16.0, 16.0);
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(query_object(q[0], GL_QUERY_RESULT), 0);
    glDisable(GL_STENCIL_TEST);
    // Begin/End in a display list (spec 5.4 compiles them).
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glRectf(0.0, 0.0, 3.0, 3.0);
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    glCallList(l);
    assert_eq!(query_object(q[0], GL_QUERY_RESULT), 9);
    assert_eq!(error(), GL_NO_ERROR);
    let _ = c.covered();
}

#[test]
fn occlusion_queries_reject_bad_input() {
    let _c = Ctx::new(4, 4);
    let mut q = [0u32; 2];
    unsafe { glGenQueriesARB(2, q.as_mut_ptr()) };
    let mut v = 0;
    let cases: [(&dyn Fn(), GLenum); 7] = [
        (
            &|| glBeginQuery(GL_SAMPLES_PASSED + 1, q[0]),
            GL_INVALID_ENUM,
        ),
        (&|| glBeginQuery(GL_SAMPLES_PASSED, 0), GL_INVALID_OPERATION),
        (&|| glEndQuery(GL_SAMPLES_PASSED), GL_INVALID_OPERATION),
        (
            &|| unsafe { glGenQueries(-1, null_mut()) },
            GL_INVALID_VALUE,
        ),
        (
            &|| unsafe { glGenQueries(i32::MAX, null_mut()) },
            GL_OUT_OF_MEMORY,
        ),
        (&|| unsafe { glDeleteQueries(-1, null()) }, GL_INVALID_VALUE),
        // Not yet a query object.
        (
            &|| {
                query_object(q[0], GL_QUERY_RESULT);
            },
            GL_INVALID_OPERATION,
        ),
    ];
    for (i, (f, e)) in cases.iter().enumerate() {
        f();
        assert_eq!(error(), *e, "case {i}");
    }
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    assert_eq!(error(), GL_INVALID_OPERATION);
    // The active query's result cannot be asked for.
    query_object(q[0], GL_QUERY_RESULT);
    assert_eq!(error(), GL_INVALID_OPERATION);
    unsafe { glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &mut v) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glGetQueryiv(GL_TEXTURE_2D, GL_CURRENT_QUERY, &mut v) };
    assert_eq!(error(), GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glEndQuery(GL_SAMPLES_PASSED);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    glEndQuery(GL_SAMPLES_PASSED + 1);
    assert_eq!(error(), GL_INVALID_ENUM);
    glEndQuery(GL_SAMPLES_PASSED);
    assert_eq!(query_object(q[0], GL_QUERY_RESULT), 0);
    unsafe { glGetQueryObjectuiv(q[0], GL_QUERY_COUNTER_BITS, &mut 0) };
    assert_eq!(error(), GL_INVALID_ENUM);
    // Deleting the active query ends it.
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    unsafe { glDeleteQueriesARB(1, &q[1]) };
    assert_eq!(unsafe { glIsQueryARB(q[1]) }, 0);
    unsafe { glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &mut v) };
    assert_eq!(v, 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn client_attrib_stack_saves_arrays_and_pixel_store() {
    let _c = Ctx::new(4, 4);
    let data = [0f32; 8];
    let b = gen_buffer();
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    assert_eq!(integer(GL_CLIENT_ATTRIB_STACK_DEPTH), vec![1]);
    glVertexPointer(3, GL_SHORT, 6, data.as_ptr().cast());
    glEnableClientState(GL_VERTEX_ARRAY);
    glClientActiveTexture(GL_TEXTURE3);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPopClientAttrib();
    assert_eq!(integer(GL_VERTEX_ARRAY_SIZE), vec![4]);
    assert_eq!(pointer(GL_VERTEX_ARRAY_POINTER), 0);
    assert!(!is_enabled(GL_VERTEX_ARRAY));
    assert_eq!(integer(GL_CLIENT_ACTIVE_TEXTURE), vec![GL_TEXTURE0 as i32]);
    assert_eq!(integer(GL_ARRAY_BUFFER_BINDING), vec![0]);
    // The pixel-store group was not pushed: its change stays.
    assert_eq!(integer(GL_UNPACK_ALIGNMENT), vec![1]);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 7);
    glEnableClientState(GL_COLOR_ARRAY);
    glPopClientAttrib();
    assert_eq!(integer(GL_UNPACK_ALIGNMENT), vec![1]);
    assert_eq!(integer(GL_PACK_ROW_LENGTH), vec![0]);
    assert!(is_enabled(GL_COLOR_ARRAY));
    // Depth 16, then overflow; underflow.
    for _ in 0..16 {
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    }
    assert_eq!(error(), GL_NO_ERROR);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    assert_eq!(error(), GL_STACK_OVERFLOW);
    assert_eq!(integer(GL_CLIENT_ATTRIB_STACK_DEPTH), vec![16]);
    glDisableClientState(GL_COLOR_ARRAY);
    for _ in 0..16 {
        glPopClientAttrib();
    }
    assert!(is_enabled(GL_COLOR_ARRAY));
    assert_eq!(error(), GL_NO_ERROR);
    glPopClientAttrib();
    assert_eq!(error(), GL_STACK_UNDERFLOW);
    glBegin(GL_POINTS);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(integer(GL_CLIENT_ATTRIB_STACK_DEPTH), vec![0]);
}

#[test]
fn every_interleaved_format_decodes_its_vertices_and_colours() {
    let mut c = Ctx::new(8, 8);
    ortho(&c);
    // (format, texture size, colour: 0 none / 3 or 4 floats / 1 four ubytes, normal,
    // vertex size)
    let formats: [(GLenum, usize, usize, bool, usize); 14] = [
        (GL_V2F, 0, 0, false, 2),
        (GL_V3F, 0, 0, false, 3),
        (GL_C4UB_V2F, 0, 1, false, 2),
        (GL_C4UB_V3F, 0, 1, false, 3),
        (GL_C3F_V3F, 0, 3, false, 3),
        (GL_N3F_V3F, 0, 0, true, 3),
        (GL_C4F_N3F_V3F, 0, 4, true, 3),
        (GL_T2F_V3F, 2, 0, false, 3),
        (GL_T4F_V4F, 4, 0, false, 4),
        (GL_T2F_C4UB_V3F, 2, 1, false, 3),
        (GL_T2F_C3F_V3F, 2, 3, false, 3),
        (GL_T2F_N3F_V3F, 2, 0, true, 3),
        (GL_T2F_C4F_N3F_V3F, 2, 4, true, 3),
        (GL_T4F_C4F_N3F_V4F, 4, 4, true, 4),
    ];
    let corners = [[2.0f32, 2.0], [6.0, 2.0], [6.0, 6.0], [2.0, 6.0]];
    for (fmt, st, color, normal, sv) in formats {
        for pad in [0usize, 8] {
            let mut bytes: Vec<u8> = Vec::new();
            for p in corners {
                let f = |b: &mut Vec<u8>, v: f32| b.extend_from_slice(&v.to_ne_bytes());
                for _ in 0..st {
                    f(&mut bytes, 0.75);
                }
                match color {
                    1 => bytes.extend_from_slice(&[51, 153, 255, 255]),
                    3 | 4 => {
                        for v in [0.2, 0.6, 1.0, 1.0].iter().take(color) {
                            f(&mut bytes, *v);
                        }
                    }
                    _ => {}
                }
                if normal {
                    for _ in 0..3 {
                        f(&mut bytes, 0.0);
                    }
                }
                for v in [p[0], p[1], 0.0, 1.0].iter().take(sv) {
                    f(&mut bytes, *v);
                }
                bytes.extend(std::iter::repeat_n(0xee, pad));
            }
            let stride = if pad == 0 {
                0
            } else {
                (bytes.len() / 4) as i32
            };
            glClear(GL_COLOR_BUFFER_BIT);
            glColor3f(1.0, 0.0, 0.0);
            glInterleavedArrays(fmt, stride, bytes.as_ptr().cast());
            glDrawArrays(GL_QUADS, 0, 4);
            let want = if color == 0 {
                [255, 0, 0, 255]
            } else {
                [51, 153, 255, 255]
            };
            assert_eq!(c.pixel(3, 3), want, "{fmt:#x} pad {pad}");
            assert_eq!(c.pixel(1, 1), [0, 0, 0, 0], "{fmt:#x} pad {pad}");
            assert_eq!(c.pixel(6, 6), [0, 0, 0, 0], "{fmt:#x} pad {pad}");
        }
    }
    assert_eq!(error(), GL_NO_ERROR);
}

/// DrawElements processes each element once (a post-transform vertex cache) and hands
/// separate triangles to assembly straight from it: the image and the feedback are
/// those of the same vertices given one by one, with lighting, perspective, triangles
/// cut by the near plane, and triangles two of whose elements share a cache slot.
#[test]
fn draw_elements_draws_what_immediate_mode_draws() {
    let mut c = Ctx::new(48, 40);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -2.5);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    let light = [0.3f32, 0.5, 1.0, 0.0];
    unsafe { glLightfv(GL_LIGHT0, GL_POSITION, light.as_ptr()) };
    // A 33 × 33 grid tilted through the near plane (z_eye from −5.5 to 0.5).
    let g = 33;
    let (mut pos, mut nrm, mut col) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..g {
        for i in 0..g {
            let (x, y) = (
                3.0 * i as f32 / (g - 1) as f32 - 1.5,
                3.0 * j as f32 / (g - 1) as f32 - 1.5,
            );
            pos.extend([x, y, 2.0 * y + 0.2 * (4.0 * x).sin()]);
            nrm.extend([-0.8 * (4.0 * x).cos(), -2.0, 1.0]);
            col.extend([i as f32 / g as f32, j as f32 / g as f32, 0.5, 1.0]);
        }
    }
    // Element 4096 + k is vertex k + g, the one a row above k: it takes k's slot in
    // a cache of 4096.
    let n = g * g;
    pos.resize(3 * 4096, 0.0);
    nrm.resize(3 * 4096, 0.0);
    col.resize(4 * 4096, 0.0);
    pos.extend_from_within(3 * g..3 * n);
    nrm.extend_from_within(3 * g..3 * n);
    col.extend_from_within(4 * g..4 * n);
    let mut tris: Vec<u32> = Vec::new();
    for j in 0..g - 1 {
        for i in 0..g - 1 {
            let a = (j * g + i) as u32;
            let (b, cc, d) = (a + 1, a + g as u32, a + g as u32 + 1);
            // Every fifth quad names d as 4096 + b, which shares b's slot.
            let d2 = if (i + j) % 5 == 0 { b + 4096 } else { d };
            tris.extend([a, b, d2, a, d, cc]);
        }
    }
    // One strip along the first two rows, through the cached path of other modes.
    let strip: Vec<u32> = (0..g as u32).flat_map(|i| [i + 4096, i]).collect();
    let draw_arrays = |mode: GLenum, ix: &[u32]| {
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, pos.as_ptr().cast());
        glNormalPointer(GL_FLOAT, 0, nrm.as_ptr().cast());
        glColorPointer(4, GL_FLOAT, 0, col.as_ptr().cast());
        glDrawElements(mode, ix.len() as i32, GL_UNSIGNED_INT, ix.as_ptr().cast());
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_NORMAL_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
    };
    let draw_immediate = |mode: GLenum, ix: &[u32]| {
        glBegin(mode);
        for &i in ix {
            let i = i as usize;
            glColor4f(col[4 * i], col[4 * i + 1], col[4 * i + 2], col[4 * i + 3]);
            glNormal3f(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]);
            glVertex3f(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
        }
        glEnd();
    };
    // Lit colours come from the material: the colour array matters only with
    // COLOR_MATERIAL, which the cache leaves to the per-element path.
    for color_material in [false, true] {
        if color_material {
            glEnable(GL_COLOR_MATERIAL);
        }
        let mut images = Vec::new();
        let mut feedback = Vec::new();
        for draw in [&draw_arrays as &dyn Fn(GLenum, &[u32]), &draw_immediate] {
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            draw(GL_TRIANGLES, &tris);
            draw(GL_TRIANGLE_STRIP, &strip);
            glFinish();
            images.push(c.buf.clone());
            let mut fb = vec![0.0f32; 200_000];
            glFeedbackBuffer(fb.len() as i32, GL_3D_COLOR, fb.as_mut_ptr());
            glRenderMode(GL_FEEDBACK);
            draw(GL_TRIANGLES, &tris);
            draw(GL_TRIANGLE_STRIP, &strip);
            let values = glRenderMode(GL_RENDER);
            assert!(values > 1000, "{values}");
            fb.truncate(values as usize);
            feedback.push(fb);
        }
        assert_eq!(error(), GL_NO_ERROR);
        assert!(c.covered() > 200);
        assert!(images[0] == images[1], "COLOR_MATERIAL {color_material}");
        assert!(
            feedback[0] == feedback[1],
            "COLOR_MATERIAL {color_material}"
        );
    }
}

/// OpenGL ES's array forms: refused in an OpenGL context; in an ES context (the flag
/// EGL sets) GL_FIXED positions and a point size array draw, the same compiled into a
/// display list as drawn at once.
#[test]
fn es_array_forms_only_in_es_contexts() {
    use softgl::ffi::fixed::glPointSizePointerOES;
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    let pos: [i32; 4] = [4 << 16, 4 << 16, 11 << 16, 11 << 16];
    let sizes: [f32; 2] = [1.0, 5.0];
    glVertexPointer(2, GL_FIXED, 0, pos.as_ptr().cast());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // Nor as Mesa's glEnable of a client array.
    glEnable(GL_POINT_SIZE_ARRAY_OES);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    assert_eq!(glIsEnabled(GL_POINT_SIZE_ARRAY_OES), 0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // SAFETY: `sizes` outlives every draw that reads the array.
    unsafe { glPointSizePointerOES(GL_FLOAT, 0, sizes.as_ptr().cast()) };
    assert_eq!(glGetError(), GL_INVALID_OPERATION);

    softgl::context::with_current((), |c| c.es1 = true);
    glVertexPointer(2, GL_FIXED, 0, pos.as_ptr().cast());
    // SAFETY: as above.
    unsafe { glPointSizePointerOES(GL_FLOAT, 0, sizes.as_ptr().cast()) };
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(glIsEnabled(GL_POINT_SIZE_ARRAY_OES), 1);
    assert_eq!(integer(GL_POINT_SIZE_ARRAY_TYPE_OES), vec![GL_FLOAT as i32]);
    glColor3f(1.0, 1.0, 1.0);
    glDrawArrays(GL_POINTS, 0, 2);
    // One pixel at (4, 4), a 5x5 block around (11, 11); the point size is kept.
    assert_eq!(c.covered(), 1 + 25);
    assert_eq!(c.pixel(11, 13)[0], 255);
    assert_eq!(float(GL_POINT_SIZE), vec![1.0]);
    let drawn = c.buf.clone();
    glClear(GL_COLOR_BUFFER_BIT);
    glNewList(1, GL_COMPILE);
    glDrawArrays(GL_POINTS, 0, 2);
    glEndList();
    glCallList(1);
    glFinish();
    assert!(c.buf == drawn, "a compiled sized-point draw differs");
    softgl::context::with_current((), |c| c.es1 = false);
}
