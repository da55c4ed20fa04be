//! Display lists (spec 5.4) through the C entry points: compile and execute modes, what
//! executes immediately, nesting and its limit, glCallLists' types, sharing, bad input.

mod common;
use common::ctx::*;

use softgl::ffi::get::*;
use softgl::ffi::immediate::*;
use softgl::ffi::lighting::*;
use softgl::ffi::lists::*;
use softgl::ffi::primitive::*;
use softgl::ffi::select::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;
use softgl::osmesa::*;

fn error() -> GLenum {
    glGetError()
}

fn red_quad(x: f32) {
    glColor3f(1.0, 0.0, 0.0);
    glBegin(GL_QUADS);
    glVertex2f(x, 0.0);
    glVertex2f(x + 4.0, 0.0);
    glVertex2f(x + 4.0, 4.0);
    glVertex2f(x, 4.0);
    glEnd();
}

#[test]
fn compile_records_and_call_replays() {
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    let l = glGenLists(2);
    assert!(l > 0);
    assert_eq!(glIsList(l), 1);
    assert_eq!(glIsList(l + 1), 1);
    glNewList(l, GL_COMPILE);
    assert_eq!(integer(GL_LIST_INDEX), vec![l as i32]);
    assert_eq!(integer(GL_LIST_MODE), vec![GL_COMPILE as i32]);
    red_quad(0.0);
    glEndList();
    assert_eq!(integer(GL_LIST_INDEX), vec![0]);
    // GL_COMPILE drew nothing, and the colour command did not execute.
    assert_eq!(c.covered(), 0);
    glColor3f(0.0, 1.0, 0.0);
    assert_eq!(float(GL_CURRENT_COLOR), vec![0.0, 1.0, 0.0, 1.0]);
    glCallList(l);
    assert_eq!(c.covered(), 16);
    assert_eq!(float(GL_CURRENT_COLOR), vec![1.0, 0.0, 0.0, 1.0]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn compile_and_execute_does_both_and_lists_nest() {
    let mut c = Ctx::new(16, 16);
    ortho(&c);
    let l = glGenLists(3);
    glNewList(l, GL_COMPILE_AND_EXECUTE);
    red_quad(0.0);
    glEndList();
    assert_eq!(c.covered(), 16);
    // A list that calls a list and moves between calls.
    glNewList(l + 1, GL_COMPILE);
    glTranslatef(4.0, 0.0, 0.0);
    glCallList(l);
    glEndList();
    glNewList(l + 2, GL_COMPILE);
    glCallList(l + 1);
    glCallList(l + 1);
    glEndList();
    glCallList(l + 2);
    assert_eq!(c.covered(), 48);
    // Redefining the inner list changes what the outer one does.
    glNewList(l, GL_COMPILE);
    glEndList();
    glLoadIdentity();
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(l + 2);
    assert_eq!(c.covered(), 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn immediate_commands_are_not_compiled() {
    let _c = Ctx::new(8, 8);
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    // Gen/Is/Get and pixel store run now.
    let m = glGenLists(1);
    assert!(m > l);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    assert_eq!(integer(GL_UNPACK_ALIGNMENT), vec![2]);
    glEnable(GL_BLEND);
    assert_eq!(glIsEnabled(GL_BLEND), 0);
    glEndList();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glCallList(l);
    assert_eq!(glIsEnabled(GL_BLEND), 1);
    assert_eq!(integer(GL_UNPACK_ALIGNMENT), vec![4]);
}

#[test]
fn errors_of_compiled_commands_come_at_execution() {
    let _c = Ctx::new(8, 8);
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glEnable(0x1234);
    glEndList();
    assert_eq!(error(), GL_NO_ERROR);
    glCallList(l);
    assert_eq!(error(), GL_INVALID_ENUM);
}

#[test]
fn bad_input_records_errors() {
    let _c = Ctx::new(8, 8);
    glNewList(0, GL_COMPILE);
    assert_eq!(error(), GL_INVALID_VALUE);
    glNewList(1, GL_RENDER);
    assert_eq!(error(), GL_INVALID_ENUM);
    glEndList();
    assert_eq!(error(), GL_INVALID_OPERATION);
    glNewList(1, GL_COMPILE);
    glNewList(2, GL_COMPILE);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glEndList();
    assert_eq!(glGenLists(-1), 0);
    assert_eq!(error(), GL_INVALID_VALUE);
    assert_eq!(glGenLists(0), 0);
    glDeleteLists(1, -1);
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glCallLists(-1, GL_UNSIGNED_BYTE, [1u8].as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    unsafe { glCallLists(1, GL_DOUBLE, [1u8; 8].as_ptr().cast()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glCallLists(3, GL_UNSIGNED_BYTE, std::ptr::null()) };
    glCallList(0);
    assert_eq!(error(), GL_INVALID_VALUE);
    // Calling a name that is no list does nothing.
    glCallList(777);
    assert_eq!(error(), GL_NO_ERROR);
    // NewList inside glBegin/glEnd.
    glBegin(GL_POINTS);
    glNewList(5, GL_COMPILE);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    glDeleteLists(1, 0x7fff_ffff);
    assert_eq!(glIsList(1), 0);
}

#[test]
fn recursion_stops_at_the_nesting_limit() {
    let _c = Ctx::new(8, 8);
    assert_eq!(integer(GL_MAX_LIST_NESTING), vec![64]);
    glNewList(1, GL_COMPILE);
    glTranslatef(1.0, 0.0, 0.0);
    glCallList(1);
    glEndList();
    glCallList(1);
    let mut m = [0f32; 16];
    unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(m[12], 64.0);
}

#[test]
fn call_lists_with_every_type_and_the_base() {
    let _c = Ctx::new(8, 8);
    for n in 1..=4u32 {
        glNewList(0x0100 + n, GL_COMPILE);
        glTranslatef(n as f32, 0.0, 0.0);
        glEndList();
    }
    glListBase(0x0100);
    assert_eq!(integer(GL_LIST_BASE), vec![0x100]);
    let x = || {
        let mut m = [0f32; 16];
        unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
        glLoadIdentity();
        m[12]
    };
    unsafe {
        glCallLists(2, GL_UNSIGNED_BYTE, [1u8, 2].as_ptr().cast());
        assert_eq!(x(), 3.0);
        glCallLists(2, GL_SHORT, [3i16, 4].as_ptr().cast());
        assert_eq!(x(), 7.0);
        glCallLists(2, GL_FLOAT, [1.5f32, 4.9].as_ptr().cast());
        assert_eq!(x(), 5.0);
        glCallLists(1, GL_INT, [2i32].as_ptr().cast());
        assert_eq!(x(), 2.0);
        // Big-endian byte sequences: 0x0000 + base... 2 bytes [0, 3] is offset 3.
        glCallLists(2, GL_2_BYTES, [0u8, 3, 0, 1].as_ptr().cast());
        assert_eq!(x(), 4.0);
        glListBase(0);
        glCallLists(1, GL_4_BYTES, [0u8, 0, 1, 4].as_ptr().cast());
        assert_eq!(x(), 4.0);
    }
}

#[test]
fn lists_are_shared_by_a_share_group() {
    let a = Ctx::new(8, 8);
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glTranslatef(5.0, 0.0, 0.0);
    glEndList();
    let b = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, a.ctx);
    let mut buf = vec![0u8; 8 * 8 * 4];
    assert_eq!(
        OSMesaMakeCurrent(b, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8),
        1
    );
    assert_eq!(glIsList(l), 1);
    glCallList(l);
    let mut m = [0f32; 16];
    unsafe { glGetFloatv(GL_MODELVIEW_MATRIX, m.as_mut_ptr()) };
    assert_eq!(m[12], 5.0);
    // An unshared context has no such list.
    let u = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, std::ptr::null_mut());
    assert_eq!(
        OSMesaMakeCurrent(u, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8),
        1
    );
    assert_eq!(glIsList(l), 0);
    OSMesaDestroyContext(u);
    OSMesaDestroyContext(b);
    drop(a);
}

/// A smooth quad whose four corners differ: red, green, blue, white counter-clockwise
/// from the lower left of a 64×64 window.
fn corner_quad() {
    glBegin(GL_QUADS);
    glColor3f(1.0, 0.0, 0.0);
    glVertex2f(-1.0, -1.0);
    glColor3f(0.0, 1.0, 0.0);
    glVertex2f(-1.0, 1.0);
    glColor3f(0.0, 0.0, 1.0);
    glVertex2f(1.0, 1.0);
    glColor3f(1.0, 1.0, 1.0);
    glVertex2f(1.0, -1.0);
    glEnd();
}

#[test]
fn quads_from_a_list_are_cut_as_mesa_compiles_them() {
    // Mesa 22.3 turns a list's quads into triangles cut along v1–v3 (llvmpipe and
    // softpipe alike: green at (16, 44) is 243), while llvmpipe draws the same quad
    // in immediate mode along v0–v2 (112). Values measured on both drivers.
    let mut c = Ctx::new(64, 64);
    glShadeModel(GL_SMOOTH);
    glClear(GL_COLOR_BUFFER_BIT);
    corner_quad();
    let immediate = c.pixel(16, 44);
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    corner_quad();
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(l);
    let listed = c.pixel(16, 44);
    assert_eq!(&immediate[..3], &[78, 112, 66]);
    assert_eq!(&listed[..3], &[78, 243, 66]);
    assert_eq!(error(), GL_NO_ERROR);
}

fn batches() -> u64 {
    softgl::context::with_current(0, |c| c.batches)
}

/// Block `k` of `n` of `mode`: `per` vertices on a ring, each with its own colour,
/// normal, texture coordinate and edge flag, some set before the glBegin.
fn ring_block(mode: GLenum, k: usize, n: usize, per: usize) {
    let angle = |i: usize| (k * per + i) as f32 / (n * per) as f32 * std::f32::consts::TAU;
    glColor4f(0.2, 0.9, 0.3 + 0.1 * k as f32, 0.8);
    glBegin(mode);
    for i in 0..per {
        let a = angle(i);
        let r = if i % 2 == 0 { 28.0 } else { 9.0 + k as f32 };
        glNormal3f(a.cos(), a.sin(), 0.5);
        glTexCoord2f(a, r / 28.0);
        glEdgeFlag((i % 3 != 1) as GLboolean);
        if i % 2 == 1 {
            glColor4f(0.9, 0.1 * i as f32, 0.4, 1.0);
        }
        glVertex3f(
            32.0 + r * a.cos(),
            32.0 + r * a.sin(),
            0.25 * i as f32 - 0.5,
        );
    }
    glEnd();
}

/// Draws `n` blocks of `mode` from one list, the blocks apart (a glPassThrough, which
/// draws nothing in GL_RENDER mode, between each two) or side by side; the image, the
/// batches drawn, the current colour and normal after, and the error.
fn draw_blocks(mode: GLenum, n: usize, per: usize, apart: bool, setup: &dyn Fn()) -> Drawn {
    let c = Ctx::new(64, 64);
    ortho(&c);
    setup();
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    for k in 0..n {
        if apart && k > 0 {
            glPassThrough(0.0);
        }
        ring_block(mode, k, n, per);
    }
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    let b0 = batches();
    glCallList(l);
    glFinish();
    Drawn {
        image: c.buf.clone(),
        batches: batches() - b0,
        color: float(GL_CURRENT_COLOR),
        normal: float(GL_CURRENT_NORMAL),
        error: error(),
    }
}

#[derive(Debug, PartialEq)]
struct Drawn {
    image: Vec<u8>,
    batches: u64,
    color: Vec<f32>,
    normal: Vec<f32>,
    error: GLenum,
}

fn lit_textured() {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    let pos = [10.0f32, 50.0, 40.0, 1.0];
    unsafe { glLightfv(GL_LIGHT0, GL_POSITION, pos.as_ptr()) };
    unsafe { glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, [30.0f32].as_ptr()) };
    unsafe {
        glMaterialfv(
            GL_FRONT_AND_BACK,
            GL_SPECULAR,
            [0.7f32, 0.7, 0.7, 1.0].as_ptr(),
        )
    };
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_DEPTH_TEST);
    let texels: Vec<u8> = (0..8 * 8 * 4).map(|i| (i * 37 % 256) as u8).collect();
    rgba_image_2d(8, 8, &texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR as i32);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

/// EndList joins consecutive glBegin/glEnd blocks of points, lines, triangles and
/// quads into one draw, which draws exactly what the blocks one by one draw: lit,
/// textured, blended, with colours under GL_COLOR_MATERIAL and edge flags changing
/// between the blocks, in every polygon mode and with the line stipple.
#[test]
fn joined_blocks_draw_what_the_blocks_draw() {
    let cases: [(GLenum, usize, &dyn Fn()); 7] = [
        (GL_TRIANGLES, 3, &lit_textured),
        (GL_QUADS, 4, &lit_textured),
        (GL_POINTS, 1, &|| glPointSize(3.0)),
        (GL_LINES, 2, &|| {
            glEnable(GL_LINE_STIPPLE);
            glLineStipple(2, 0x3a5c);
        }),
        (GL_QUADS, 4, &|| {
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glEnable(GL_LINE_STIPPLE);
            glLineStipple(1, 0x0f0f);
        }),
        (GL_TRIANGLES, 3, &|| {
            glPolygonMode(GL_FRONT, GL_POINT);
            glPolygonMode(GL_BACK, GL_LINE);
            glShadeModel(GL_FLAT);
        }),
        (GL_QUADS, 4, &|| {
            glEnable(GL_CULL_FACE);
            glShadeModel(GL_FLAT);
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.0, 2.0);
        }),
    ];
    for (mode, size, setup) in cases {
        for per in [size, 3 * size] {
            let n = 5;
            let apart = draw_blocks(mode, n, per, true, setup);
            let joined = draw_blocks(mode, n, per, false, setup);
            assert_eq!(apart.batches, n as u64);
            assert_eq!(joined.batches, 1, "mode {mode:#x}");
            assert!(
                apart.image.iter().any(|&b| b != 0),
                "mode {mode:#x} drew nothing"
            );
            assert_eq!(
                Drawn {
                    batches: 1,
                    ..apart
                },
                joined,
                "mode {mode:#x}, {per} vertices a block"
            );
        }
    }
}

/// Blocks that leave vertices over (a triangle's worth short), and blocks of strips,
/// fans, loops and polygons, stay apart: joined, their vertices would draw others.
#[test]
fn blocks_with_shared_or_left_over_vertices_stay_apart() {
    for (mode, per) in [
        (GL_TRIANGLES, 4),
        (GL_QUADS, 6),
        (GL_LINES, 3),
        (GL_TRIANGLE_STRIP, 5),
        (GL_TRIANGLE_FAN, 5),
        (GL_QUAD_STRIP, 6),
        (GL_LINE_STRIP, 4),
        (GL_LINE_LOOP, 4),
        (GL_POLYGON, 5),
    ] {
        let apart = draw_blocks(mode, 4, per, true, &lit_textured);
        let together = draw_blocks(mode, 4, per, false, &lit_textured);
        assert_eq!(together.batches, 4, "mode {mode:#x}");
        assert_eq!(apart, together, "mode {mode:#x}");
    }
}

/// A list of joined blocks called between glBegin and glEnd, or in feedback mode,
/// does what its commands one by one do: the same errors, vertices and tokens.
#[test]
fn joined_blocks_inside_begin_end_and_in_feedback_run_one_by_one() {
    let run = |apart: bool| {
        let c = Ctx::new(64, 64);
        ortho(&c);
        let l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        for k in 0..3 {
            if apart && k > 0 {
                glPassThrough(0.0);
            }
            ring_block(GL_TRIANGLES, k, 3, 3);
        }
        glEndList();
        glClear(GL_COLOR_BUFFER_BIT);
        // Inside a glBegin: the list's first glBegin is an error, its vertices join
        // the open triangles and its first glEnd ends them.
        glBegin(GL_TRIANGLES);
        glVertex2f(1.0, 1.0);
        glVertex2f(60.0, 2.0);
        glVertex2f(30.0, 60.0);
        glCallList(l);
        let inside_error = error();
        glEnd();
        let after_error = error();
        glFinish();
        let image = c.buf.clone();
        // Feedback: the tokens of each triangle.
        let mut fb = vec![0.0f32; 512];
        glFeedbackBuffer(512, GL_3D_COLOR, fb.as_mut_ptr());
        glRenderMode(GL_FEEDBACK);
        glCallList(l);
        let n = glRenderMode(GL_RENDER);
        (image, inside_error, after_error, n, fb)
    };
    let (apart, joined) = (run(true), run(false));
    assert_eq!(apart.1, GL_INVALID_OPERATION);
    assert!(apart.3 > 0);
    // The glPassThrough tokens are the only difference in feedback.
    let strip = |fb: &[f32], n: i32| -> Vec<f32> {
        let mut out = Vec::new();
        let mut i = 0;
        while i < n as usize {
            if fb[i] == GL_PASS_THROUGH_TOKEN as f32 {
                i += 2;
            } else {
                out.push(fb[i]);
                i += 1;
            }
        }
        out
    };
    assert_eq!(
        (&apart.0, apart.1, apart.2),
        (&joined.0, joined.1, joined.2)
    );
    assert_eq!(strip(&apart.4, apart.3), strip(&joined.4, joined.3));
}
