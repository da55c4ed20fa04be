//! Display lists (spec 5.4) through the C entry points: compile and execute modes, what
//! executes immediately, nesting and its limit, glCallLists' types, sharing, bad input.

mod common;
use common::ctx::*;

use softgl::ffi::get::*;
use softgl::ffi::immediate::*;
use softgl::ffi::lists::*;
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
