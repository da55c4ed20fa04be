//! The logic op and blending (spec 4.1.8, 4.1.10): with GL_COLOR_LOGIC_OP enabled,
//! blending is bypassed as if disabled, on every path that writes fragments:
//! triangles (the flat, smooth and textured span paths), lines, points, pixel
//! rectangles (glDrawPixels, glCopyPixels) and bitmaps. Mesa draws the same.

mod common;
use common::ctx::*;

use softgl::ffi::immediate::*;
use softgl::ffi::pixels::*;
use softgl::ffi::primitive::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;

/// The destination: glClearColor(0.2, 0.4, 0.6, 1).
const DST: [u8; 4] = [51, 102, 153, 255];
/// The source: glColor4f(1, 0.5, 0.25, 0.5) as the colour buffer stores it.
const SRC: [u8; 4] = [255, 128, 64, 128];

/// The logic op's result for one channel (spec table 4.2).
fn logic(op: GLenum, s: u8, d: u8) -> u8 {
    match op {
        GL_COPY => s,
        GL_XOR => s ^ d,
        GL_AND_REVERSE => s & !d,
        GL_OR_INVERTED => !s | d,
        _ => unreachable!(),
    }
}

/// Blend functions that would each change the colour if blending ran: DST_COLOR/ZERO
/// (the issue's trace; the general per-fragment path) and SRC_ALPHA/ONE_MINUS_SRC_ALPHA
/// (the span loops' "over" fast path).
const BLENDS: [(GLenum, GLenum); 2] = [
    (GL_DST_COLOR, GL_ZERO),
    (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA),
];
const OPS: [GLenum; 4] = [GL_COPY, GL_XOR, GL_AND_REVERSE, GL_OR_INVERTED];

/// Clear to DST, run `setup` with blending and the logic op off, turn both on, run
/// `draw`, and check the pixel at (x, y) against the logic op of SRC and DST, for every
/// blend function and op above.
fn check(name: &str, x: i32, y: i32, setup: impl Fn(), draw: impl Fn()) {
    let mut c = Ctx::new(32, 32);
    ortho(&c);
    for (sf, df) in BLENDS {
        for op in OPS {
            glDisable(GL_BLEND);
            glDisable(GL_COLOR_LOGIC_OP);
            glClearColor(0.2, 0.4, 0.6, 1.0);
            glClear(GL_COLOR_BUFFER_BIT);
            glColor4f(1.0, 0.5, 0.25, 0.5);
            setup();
            glEnable(GL_BLEND);
            glBlendFunc(sf, df);
            glEnable(GL_COLOR_LOGIC_OP);
            glLogicOp(op);
            draw();
            assert_eq!(glGetError(), GL_NO_ERROR, "{name}");
            let want: [u8; 4] = std::array::from_fn(|ch| logic(op, SRC[ch], DST[ch]));
            assert_eq!(
                c.pixel(x, y),
                want,
                "{name}: blend {sf:#x}/{df:#x}, logic op {op:#x}"
            );
        }
    }
}

#[test]
fn the_issue_trace_draws_the_source_colour() {
    let mut c = Ctx::new(16, 16);
    glClearColor(0.2, 0.4, 0.6, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0, 0.5, 0.25);
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    glEnable(GL_COLOR_LOGIC_OP);
    glRectf(-0.5, -0.5, 0.5, 0.5);
    assert_eq!(&c.pixel(8, 8)[..3], &[255, 128, 64]);
    // Blending comes back with the logic op off.
    glDisable(GL_COLOR_LOGIC_OP);
    glRectf(-0.5, -0.5, 0.5, 0.5);
    assert_eq!(&c.pixel(8, 8)[..3], &[255, 64, 16]);
}

#[test]
fn flat_triangles() {
    check("glRectf", 16, 16, || {}, || glRectf(4.0, 4.0, 28.0, 28.0));
}

#[test]
fn smooth_and_depth_tested_triangles() {
    check(
        "smooth triangle",
        16,
        16,
        || {},
        || {
            glShadeModel(GL_SMOOTH);
            glBegin(GL_TRIANGLES);
            glColor4f(1.0, 0.5, 0.25, 0.5);
            glVertex2f(0.0, 0.0);
            glColor4f(1.0, 0.5, 0.25, 0.5);
            glVertex2f(32.0, 0.0);
            glColor4f(1.0, 0.5, 0.25, 0.5);
            glVertex2f(16.0, 32.0);
            glEnd();
        },
    );
    // The span loops with a depth test.
    let mut c = Ctx::new(32, 32);
    ortho(&c);
    glClearColor(0.2, 0.4, 0.6, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor4f(1.0, 0.5, 0.25, 0.5);
    glRectf(0.0, 0.0, 32.0, 32.0);
    let want: [u8; 4] = std::array::from_fn(|ch| SRC[ch] ^ DST[ch]);
    assert_eq!(c.pixel(10, 20), want);
}

#[test]
fn textured_triangles() {
    check(
        "textured quad",
        16,
        16,
        || {
            // A white texture, MODULATE: the fragment colour is the vertex colour.
            let white = [255u8; 4 * 4 * 4];
            unsafe {
                glTexImage2D(
                    GL_TEXTURE_2D,
                    0,
                    GL_RGBA as GLint,
                    4,
                    4,
                    0,
                    GL_RGBA,
                    GL_UNSIGNED_BYTE,
                    white.as_ptr().cast(),
                )
            };
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as GLint);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as GLint);
            glEnable(GL_TEXTURE_2D);
        },
        || {
            glBegin(GL_QUADS);
            glTexCoord2f(0.0, 0.0);
            glVertex2f(0.0, 0.0);
            glTexCoord2f(1.0, 0.0);
            glVertex2f(32.0, 0.0);
            glTexCoord2f(1.0, 1.0);
            glVertex2f(32.0, 32.0);
            glTexCoord2f(0.0, 1.0);
            glVertex2f(0.0, 32.0);
            glEnd();
            glDisable(GL_TEXTURE_2D);
        },
    );
}

#[test]
fn lines() {
    check(
        "wide line",
        16,
        16,
        || glLineWidth(3.0),
        || {
            glBegin(GL_LINES);
            glVertex2f(2.0, 16.5);
            glVertex2f(30.0, 16.5);
            glEnd();
        },
    );
}

#[test]
fn points() {
    check(
        "point",
        16,
        16,
        || glPointSize(5.0),
        || {
            glBegin(GL_POINTS);
            glVertex2f(16.5, 16.5);
            glEnd();
        },
    );
}

#[test]
fn draw_pixels() {
    check(
        "glDrawPixels",
        16,
        16,
        || {},
        || {
            let px: Vec<u8> = SRC.repeat(16 * 16);
            glRasterPos2i(8, 8);
            unsafe { glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
        },
    );
}

#[test]
fn copy_pixels() {
    check(
        "glCopyPixels",
        24,
        16,
        // The source rectangle, drawn without blending or logic op.
        || glRectf(0.0, 0.0, 16.0, 32.0),
        || {
            glRasterPos2i(16, 0);
            glCopyPixels(0, 0, 16, 32, GL_COLOR);
        },
    );
}

#[test]
fn bitmaps() {
    check(
        "glBitmap",
        16,
        16,
        || {},
        || {
            // The raster colour is the current colour when the position is set.
            glRasterPos2i(8, 8);
            let ones = [0xffu8; 2 * 16];
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            unsafe { glBitmap(16, 16, 0.0, 0.0, 0.0, 0.0, ones.as_ptr()) };
        },
    );
}
