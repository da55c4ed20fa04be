//! Selection, feedback (spec 5.2, 5.3) and evaluators (5.1) through the C entry points:
//! picking with hand-built pick matrices and exact depth ranges, the name stack and its
//! errors, overflow, every feedback type against values computed here, evaluated curves
//! against f64 Bernstein sums, EvalMesh against the spec's code fragments, GetMap.

mod common;
use common::ctx::*;

use softgl::ffi::eval::*;
use softgl::ffi::get::*;
use softgl::ffi::immediate::*;
use softgl::ffi::lists::*;
use softgl::ffi::select::*;
use softgl::ffi::*;
use softgl::gl::*;

fn error() -> GLenum {
    glGetError()
}

const MAXU: f64 = 4294967295.0;

/// Window depth as a hit record holds it.
fn zrec(z: f64) -> u32 {
    (z * MAXU).round() as u32
}

/// gluPickMatrix, built by hand: the pick box (centre x, y; size w, h in window
/// pixels) maps to the whole clip volume.
fn pick_matrix(x: f64, y: f64, w: f64, h: f64, vp: [f64; 4]) {
    glTranslated(
        (vp[2] - 2.0 * (x - vp[0])) / w,
        (vp[3] - 2.0 * (y - vp[1])) / h,
        0.0,
    );
    glScaled(vp[2] / w, vp[3] / h, 1.0);
}

/// Projection: the pick box (if any) times glOrtho(0, w, 0, h, -1, 1).
fn pick_projection(c: &Ctx, pick: Option<(f64, f64, f64, f64)>) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if let Some((x, y, w, h)) = pick {
        pick_matrix(x, y, w, h, [0.0, 0.0, c.w as f64, c.h as f64]);
    }
    glOrtho(0.0, c.w as f64, 0.0, c.h as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

fn quad(x0: f32, y0: f32, x1: f32, y1: f32, z: f32) {
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

/// A 4 × 4 grid of 14-pixel quads on a 16-pixel pitch, named (row, column) on the name
/// stack; quad (r, c) lies at eye z −(4r + c)/16, window depth 1/2 + (4r + c)/32.
fn draw_named_grid() {
    glInitNames();
    for r in 0..4 {
        glPushName(r);
        glPushName(0);
        for col in 0..4 {
            glLoadName(col);
            let (x, y) = (col as f32 * 16.0 + 1.0, r as f32 * 16.0 + 1.0);
            quad(x, y, x + 14.0, y + 14.0, -((4 * r + col) as f32) / 16.0);
        }
        glPopName();
        glPopName();
    }
}

fn grid_depth(r: u32, col: u32) -> u32 {
    zrec(0.5 + (4 * r + col) as f64 / 32.0)
}

/// Run `draw` in selection mode with an array of `n` values (and sentinels after it).
fn select(n: usize, draw: impl FnOnce()) -> (i32, Vec<u32>) {
    let mut buf = vec![0xdead_beefu32; n + 4];
    glSelectBuffer(n as i32, buf.as_mut_ptr());
    assert_eq!(glRenderMode(GL_SELECT), 0);
    draw();
    let hits = glRenderMode(GL_RENDER);
    assert!(
        buf[n..].iter().all(|&v| v == 0xdead_beef),
        "written past the array"
    );
    (hits, buf)
}

/// Run `draw` in feedback mode of `type_` with room for `n` values.
fn feedback(type_: GLenum, n: usize, draw: impl FnOnce()) -> (i32, Vec<f32>) {
    let mut buf = vec![-12345.0f32; n + 4];
    glFeedbackBuffer(n as i32, type_, buf.as_mut_ptr());
    assert_eq!(glRenderMode(GL_FEEDBACK), 0);
    draw();
    let count = glRenderMode(GL_RENDER);
    assert!(
        buf[n..].iter().all(|&v| v == -12345.0),
        "written past the array"
    );
    let used = if count < 0 { n } else { count as usize };
    buf.truncate(used);
    (count, buf)
}

fn close(a: &[f32], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(&x, &y)| (x as f64 - y).abs() <= tol)
}

// ---- state ----

#[test]
fn defaults_follow_the_state_tables() {
    let _c = Ctx::new(8, 8);
    assert_eq!(integer(GL_RENDER_MODE), vec![GL_RENDER as i32]);
    assert_eq!(integer(GL_NAME_STACK_DEPTH), vec![0]);
    assert_eq!(integer(GL_MAX_NAME_STACK_DEPTH), vec![64]);
    assert_eq!(integer(GL_SELECTION_BUFFER_SIZE), vec![0]);
    assert_eq!(integer(GL_FEEDBACK_BUFFER_SIZE), vec![0]);
    assert_eq!(integer(GL_FEEDBACK_BUFFER_TYPE), vec![GL_2D as i32]);
    assert_eq!(integer(GL_MAX_EVAL_ORDER), vec![30]);
    assert_eq!(float(GL_MAP1_GRID_DOMAIN), vec![0.0, 1.0]);
    assert_eq!(integer(GL_MAP1_GRID_SEGMENTS), vec![1]);
    assert_eq!(float(GL_MAP2_GRID_DOMAIN), vec![0.0, 1.0, 0.0, 1.0]);
    assert_eq!(integer(GL_MAP2_GRID_SEGMENTS), vec![1, 1]);
    assert_eq!(glIsEnabled(GL_AUTO_NORMAL), 0);
    for t in (GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4).chain(GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4) {
        assert_eq!(glIsEnabled(t), 0);
        let mut order = [-1; 2];
        unsafe { glGetMapiv(t, GL_ORDER, order.as_mut_ptr()) };
        let dim2 = t >= GL_MAP2_COLOR_4;
        assert_eq!(order, if dim2 { [1, 1] } else { [1, -1] });
        let mut d = [-1.0f32; 4];
        unsafe { glGetMapfv(t, GL_DOMAIN, d.as_mut_ptr()) };
        assert_eq!(
            d,
            if dim2 {
                [0.0, 1.0, 0.0, 1.0]
            } else {
                [0.0, 1.0, -1.0, -1.0]
            }
        );
    }
    // The initial maps' values (end of 5.1).
    let coeff = |t| {
        let mut v = [-1.0f64; 4];
        unsafe { glGetMapdv(t, GL_COEFF, v.as_mut_ptr()) };
        v
    };
    assert_eq!(coeff(GL_MAP1_VERTEX_4), [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(coeff(GL_MAP2_COLOR_4), [1.0; 4]);
    assert_eq!(coeff(GL_MAP1_NORMAL), [0.0, 0.0, 1.0, -1.0]);
    assert_eq!(coeff(GL_MAP2_INDEX), [1.0, -1.0, -1.0, -1.0]);
    assert_eq!(coeff(GL_MAP1_TEXTURE_COORD_2), [0.0, 0.0, -1.0, -1.0]);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_MAP2_VERTEX_4);
    assert_eq!(glIsEnabled(GL_AUTO_NORMAL), 1);
    assert_eq!(glIsEnabled(GL_MAP2_VERTEX_4), 1);
    let mut b = [0u8; 1];
    unsafe { glGetBooleanv(GL_MAP2_VERTEX_4, b.as_mut_ptr()) };
    assert_eq!(b, [1]);
    assert_eq!(error(), GL_NO_ERROR);
}

// ---- selection ----

#[test]
fn picking_a_grid_of_named_quads() {
    let mut c = Ctx::new(64, 64);
    // The centre of quad (row 1, column 2), a 4 × 4 pick box: one hit.
    pick_projection(&c, Some((40.0, 24.0, 4.0, 4.0)));
    let (hits, buf) = select(64, draw_named_grid);
    assert_eq!(hits, 1);
    assert_eq!(buf[..5], [2, grid_depth(1, 2), grid_depth(1, 2), 1, 2]);
    // A box over the corner of four quads: four records, in drawing order.
    pick_projection(&c, Some((32.0, 32.0, 6.0, 6.0)));
    let (hits, buf) = select(64, draw_named_grid);
    assert_eq!(hits, 4);
    let mut want = Vec::new();
    for (r, col) in [(1, 1), (1, 2), (2, 1), (2, 2)] {
        want.extend([2, grid_depth(r, col), grid_depth(r, col), r, col]);
    }
    assert_eq!(buf[..20], want[..]);
    // Over a gap between quads: no hit, nothing written.
    pick_projection(&c, Some((16.0, 40.0, 1.0, 1.0)));
    let (hits, buf) = select(64, draw_named_grid);
    assert_eq!(hits, 0);
    assert_eq!(buf[0], 0xdead_beef);
    // The whole window: every quad.
    pick_projection(&c, None);
    let (hits, buf) = select(80, draw_named_grid);
    assert_eq!(hits, 16);
    assert_eq!(buf[75..80], [2, grid_depth(3, 3), grid_depth(3, 3), 3, 3]);
    // Selection drew nothing.
    assert_eq!(c.covered(), 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn depth_range_is_of_the_clipped_primitive() {
    let c = Ctx::new(64, 64);
    // A quad across the window whose window depth runs 0.25 → 0.75 from x = 0 to 64.
    let sloped = || {
        glPushName(7);
        glBegin(GL_QUADS);
        glVertex3f(0.0, 0.0, 0.5);
        glVertex3f(64.0, 0.0, -0.5);
        glVertex3f(64.0, 64.0, -0.5);
        glVertex3f(0.0, 64.0, 0.5);
        glEnd();
    };
    let depth = |x: f64| 0.25 + 0.5 * x / 64.0;
    // The pick box spans x = 16…24: the clipped polygon's depths are those at its edges.
    pick_projection(&c, Some((20.0, 32.0, 8.0, 8.0)));
    let (hits, buf) = select(16, sloped);
    assert_eq!(hits, 1);
    assert_eq!(buf[0], 1);
    assert_eq!(buf[3], 7);
    let tol = 2e-6 * MAXU;
    assert!(
        (buf[1] as f64 - depth(16.0) * MAXU).abs() < tol,
        "{}",
        buf[1]
    );
    assert!(
        (buf[2] as f64 - depth(24.0) * MAXU).abs() < tol,
        "{}",
        buf[2]
    );
    // Clipped by the far plane as well: z beyond 1 is cut at window depth 1.
    pick_projection(&c, None);
    let (hits, buf) = select(16, || {
        glBegin(GL_TRIANGLES);
        glVertex3f(8.0, 8.0, 0.0);
        glVertex3f(56.0, 8.0, -3.0);
        glVertex3f(8.0, 56.0, 0.0);
        glEnd();
    });
    assert_eq!(hits, 1);
    assert_eq!(buf[..3], [0, zrec(0.5), u32::MAX]);
    // Lines and points: their (clipped) vertices.
    let (hits, buf) = select(16, || {
        glPushName(1);
        glBegin(GL_LINES);
        glVertex3f(-10.0, 10.0, 0.5);
        glVertex3f(30.0, 10.0, 0.0);
        glEnd();
        glLoadName(2);
        glBegin(GL_POINTS);
        glVertex3f(100.0, 10.0, 0.0); // outside: no hit
        glVertex3f(5.0, 5.0, -0.5);
        glEnd();
    });
    assert_eq!(hits, 2);
    // The line enters at x = 0, where its eye z is 0.5 − 0.5 · 10/40 = 0.375.
    assert!((buf[1] as f64 - (1.0 - 0.375) / 2.0 * MAXU).abs() < tol);
    assert_eq!(buf[2], zrec(0.5));
    assert_eq!(buf[3], 1);
    assert_eq!(buf[4..8], [1, zrec(0.75), zrec(0.75), 2]);
}

#[test]
fn culled_polygons_make_no_hit() {
    let c = Ctx::new(32, 32);
    pick_projection(&c, None);
    glEnable(GL_CULL_FACE);
    let (hits, _) = select(16, || {
        glPushName(1);
        // Clockwise: back-facing, culled.
        glBegin(GL_TRIANGLES);
        glVertex2f(0.0, 0.0);
        glVertex2f(0.0, 30.0);
        glVertex2f(30.0, 0.0);
        glEnd();
    });
    assert_eq!(hits, 0);
    glCullFace(GL_FRONT);
    let (hits, buf) = select(16, || {
        glPushName(1);
        glBegin(GL_TRIANGLES);
        glVertex2f(0.0, 0.0);
        glVertex2f(0.0, 30.0);
        glVertex2f(30.0, 0.0);
        glEnd();
    });
    assert_eq!(hits, 1);
    assert_eq!(buf[..4], [1, zrec(0.5), zrec(0.5), 1]);
    glDisable(GL_CULL_FACE);
}

#[test]
fn hit_records_are_written_on_name_changes_and_mode_end() {
    let c = Ctx::new(32, 32);
    pick_projection(&c, None);
    let (hits, buf) = select(32, || {
        // A hit with an empty stack, written by the PushName.
        quad(1.0, 1.0, 4.0, 4.0, 0.0);
        glPushName(5);
        // Two primitives, one record: depth range over both.
        quad(1.0, 1.0, 4.0, 4.0, 0.5);
        quad(1.0, 1.0, 4.0, 4.0, -0.5);
        glPushName(6);
        // No hit under (5, 6): no record at PopName.
        glPopName();
        quad(1.0, 1.0, 4.0, 4.0, 0.0);
        // Pending at RenderMode.
    });
    assert_eq!(hits, 3);
    assert_eq!(
        buf[..11],
        [
            0,
            zrec(0.5),
            zrec(0.5),
            1,
            zrec(0.25),
            zrec(0.75),
            5,
            1,
            zrec(0.5),
            zrec(0.5),
            5
        ]
    );
    // RenderMode cleared the name stack.
    assert_eq!(integer(GL_NAME_STACK_DEPTH), vec![0]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn selection_overflow_returns_minus_one_and_fills_the_array() {
    let c = Ctx::new(32, 32);
    pick_projection(&c, None);
    // Two records of 4 values in room for 7: the second is cut after 3.
    let (hits, buf) = select(7, || {
        glPushName(1);
        quad(1.0, 1.0, 4.0, 4.0, 0.0);
        glLoadName(2);
        quad(1.0, 1.0, 4.0, 4.0, 0.0);
        glLoadName(3);
        quad(1.0, 1.0, 4.0, 4.0, 0.0);
    });
    assert_eq!(hits, -1);
    let z = zrec(0.5);
    assert_eq!(buf[..7], [1, z, z, 1, 1, z, z]);
    // The flag was cleared: the next selection counts again.
    let (hits, _) = select(7, || {
        glPushName(1);
        quad(1.0, 1.0, 4.0, 4.0, 0.0);
    });
    assert_eq!(hits, 1);
    // A zero-sized array: every record overflows.
    let (hits, _) = select(0, || quad(1.0, 1.0, 4.0, 4.0, 0.0));
    assert_eq!(hits, -1);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn name_stack_errors() {
    let _c = Ctx::new(8, 8);
    // Outside selection mode the name stack commands do nothing, without errors.
    glPopName();
    glLoadName(3);
    glPushName(1);
    assert_eq!(integer(GL_NAME_STACK_DEPTH), vec![0]);
    assert_eq!(error(), GL_NO_ERROR);

    let mut buf = [0u32; 8];
    glSelectBuffer(8, buf.as_mut_ptr());
    glRenderMode(GL_SELECT);
    glLoadName(3);
    assert_eq!(error(), GL_INVALID_OPERATION);
    glPopName();
    assert_eq!(error(), GL_STACK_UNDERFLOW);
    for i in 0..64 {
        glPushName(i);
    }
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(integer(GL_NAME_STACK_DEPTH), vec![64]);
    glPushName(64);
    assert_eq!(error(), GL_STACK_OVERFLOW);
    assert_eq!(integer(GL_NAME_STACK_DEPTH), vec![64]);
    glInitNames();
    assert_eq!(integer(GL_NAME_STACK_DEPTH), vec![0]);
    // Between Begin and End they are errors.
    glBegin(GL_POINTS);
    glPushName(1);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(integer(GL_NAME_STACK_DEPTH), vec![0]);
    // SelectBuffer in selection mode.
    glSelectBuffer(8, buf.as_mut_ptr());
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(glRenderMode(GL_RENDER), 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn render_mode_errors() {
    let _c = Ctx::new(8, 8);
    // No array yet.
    assert_eq!(glRenderMode(GL_SELECT), 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(glRenderMode(GL_FEEDBACK), 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(integer(GL_RENDER_MODE), vec![GL_RENDER as i32]);
    assert_eq!(glRenderMode(GL_TEXTURE_2D), 0);
    assert_eq!(error(), GL_INVALID_ENUM);
    let mut sel = [0u32; 4];
    let mut fb = [0f32; 4];
    glSelectBuffer(-1, sel.as_mut_ptr());
    assert_eq!(error(), GL_INVALID_VALUE);
    glSelectBuffer(4, std::ptr::null_mut());
    assert_eq!(error(), GL_INVALID_VALUE);
    assert_eq!(integer(GL_SELECTION_BUFFER_SIZE), vec![0]);
    glFeedbackBuffer(-1, GL_2D, fb.as_mut_ptr());
    assert_eq!(error(), GL_INVALID_VALUE);
    glFeedbackBuffer(4, GL_RGBA, fb.as_mut_ptr());
    assert_eq!(error(), GL_INVALID_ENUM);
    glFeedbackBuffer(4, GL_3D, std::ptr::null_mut());
    assert_eq!(error(), GL_INVALID_VALUE);
    glFeedbackBuffer(4, GL_3D, fb.as_mut_ptr());
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(integer(GL_FEEDBACK_BUFFER_SIZE), vec![4]);
    assert_eq!(integer(GL_FEEDBACK_BUFFER_TYPE), vec![GL_3D as i32]);
    assert_eq!(glRenderMode(GL_FEEDBACK), 0);
    glFeedbackBuffer(4, GL_2D, fb.as_mut_ptr());
    assert_eq!(error(), GL_INVALID_OPERATION);
    // From feedback straight to selection needs a selection array.
    assert_eq!(glRenderMode(GL_SELECT), 0);
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(integer(GL_RENDER_MODE), vec![GL_FEEDBACK as i32]);
    glSelectBuffer(4, sel.as_mut_ptr());
    assert_eq!(integer(GL_SELECTION_BUFFER_SIZE), vec![4]);
    assert_eq!(glRenderMode(GL_SELECT), 0);
    assert_eq!(integer(GL_RENDER_MODE), vec![GL_SELECT as i32]);
    // Inside Begin/End.
    glBegin(GL_POINTS);
    assert_eq!(glRenderMode(GL_RENDER), 0);
    glPassThrough(1.0);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    assert_eq!(integer(GL_RENDER_MODE), vec![GL_SELECT as i32]);
    assert_eq!(glRenderMode(GL_RENDER), 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn no_context_is_harmless() {
    softgl::context::set_current(None);
    assert_eq!(glRenderMode(GL_SELECT), 0);
    glPushName(1);
    glEvalMesh2(GL_FILL, 0, 1, 0, 1);
    let mut v = [7.0f32; 4];
    unsafe { glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, v.as_mut_ptr()) };
    assert_eq!(v, [7.0; 4]);
}

#[test]
fn selection_and_feedback_write_no_pixels() {
    let mut c = Ctx::new(16, 16);
    pick_projection(&c, None);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    assert_eq!(c.covered(), 256);
    glClearColor(0.0, 0.0, 0.0, 0.0);
    let (hits, _) = select(8, || {
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3f(0.0, 1.0, 0.0);
        quad(0.0, 0.0, 16.0, 16.0, 0.0);
    });
    assert_eq!(hits, 1);
    let (n, _) = feedback(GL_2D, 64, || {
        glClear(GL_COLOR_BUFFER_BIT);
        quad(0.0, 0.0, 16.0, 16.0, 0.0);
    });
    assert_eq!(n, 2 * (2 + 3 * 2));
    assert_eq!(c.pixel(8, 8), [255, 0, 0, 255]);
}

// ---- feedback ----

#[test]
fn feedback_of_every_type() {
    let _c = Ctx::new(40, 20);
    // A perspective projection so that clip w differs from 1, and a texture matrix.
    glViewport(0, 0, 40, 20);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5, 0.0, 0.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    let pts: [([f64; 3], [f32; 4], [f32; 2]); 1] =
        [([0.5, -0.25, -2.0], [0.25, 0.5, 1.0, 0.75], [0.25, 0.125])];
    // Expected: clip = frustum · eye.
    let (n, f) = (1.0, 10.0);
    let window = |e: [f64; 3]| {
        let (xc, yc) = (n * e[0], n * e[1]);
        let zc = -(f + n) / (f - n) * e[2] - 2.0 * f * n / (f - n);
        let wc = -e[2];
        [
            (xc / wc + 1.0) * 20.0,
            (yc / wc + 1.0) * 10.0,
            (zc / wc + 1.0) / 2.0,
            wc,
        ]
    };
    let draw = || {
        for (p, col, tc) in pts {
            glColor4f(col[0], col[1], col[2], col[3]);
            glTexCoord2f(tc[0], tc[1]);
            glBegin(GL_POINTS);
            glVertex3d(p[0], p[1], p[2]);
            glEnd();
        }
    };
    let (p, col, tc) = pts[0];
    let w = window(p);
    let color = col.map(|v| v as f64);
    let tex = [tc[0] as f64 + 0.5, tc[1] as f64, 0.0, 1.0];
    let token = GL_POINT_TOKEN as f64;
    let cases: [(GLenum, Vec<f64>); 5] = [
        (GL_2D, vec![token, w[0], w[1]]),
        (GL_3D, vec![token, w[0], w[1], w[2]]),
        (
            GL_3D_COLOR,
            [&[token, w[0], w[1], w[2]][..], &color].concat(),
        ),
        (
            GL_3D_COLOR_TEXTURE,
            [&[token, w[0], w[1], w[2]][..], &color, &tex].concat(),
        ),
        (
            GL_4D_COLOR_TEXTURE,
            [&[token][..], &w, &color, &tex].concat(),
        ),
    ];
    for (t, want) in cases {
        let (count, got) = feedback(t, 64, draw);
        assert_eq!(count as usize, want.len(), "type {t:#x}");
        assert!(close(&got, &want, 1e-4), "type {t:#x}: {got:?} vs {want:?}");
    }
    // The current texture coordinates were not touched by the texture matrix.
    assert_eq!(
        float(GL_CURRENT_TEXTURE_COORDS),
        vec![0.25, 0.125, 0.0, 1.0]
    );
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn feedback_tokens_of_lines_polygons_and_pass_through() {
    let c = Ctx::new(32, 32);
    pick_projection(&c, None);
    let (n, f) = feedback(GL_2D, 256, || {
        glPassThrough(42.0);
        glBegin(GL_LINES);
        glVertex2f(1.0, 1.0);
        glVertex2f(5.0, 1.0);
        glVertex2f(1.0, 2.0);
        glVertex2f(5.0, 2.0);
        glEnd();
        glBegin(GL_LINE_STRIP);
        glVertex2f(1.0, 3.0);
        glVertex2f(5.0, 3.0);
        glVertex2f(5.0, 7.0);
        glEnd();
        glBegin(GL_LINE_LOOP);
        glVertex2f(10.0, 10.0);
        glVertex2f(20.0, 10.0);
        glVertex2f(20.0, 20.0);
        glEnd();
        glBegin(GL_TRIANGLES);
        glVertex2f(10.0, 10.0);
        glVertex2f(20.0, 10.0);
        glVertex2f(20.0, 20.0);
        glEnd();
        glPassThrough(-1.5);
    });
    let (pt, l, lr, poly) = (
        GL_PASS_THROUGH_TOKEN as f32,
        GL_LINE_TOKEN as f32,
        GL_LINE_RESET_TOKEN as f32,
        GL_POLYGON_TOKEN as f32,
    );
    #[rustfmt::skip]
    let want = vec![
        pt, 42.0,
        lr, 1.0, 1.0, 5.0, 1.0,
        lr, 1.0, 2.0, 5.0, 2.0,
        lr, 1.0, 3.0, 5.0, 3.0,
        l, 5.0, 3.0, 5.0, 7.0,
        lr, 10.0, 10.0, 20.0, 10.0,
        l, 20.0, 10.0, 20.0, 20.0,
        l, 20.0, 20.0, 10.0, 10.0,
        poly, 3.0, 10.0, 10.0, 20.0, 10.0, 20.0, 20.0,
        pt, -1.5,
    ];
    assert_eq!(n as usize, want.len());
    assert_eq!(f, want);
    // PassThrough does nothing outside feedback mode.
    glPassThrough(1.0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn feedback_is_after_clipping_and_culling() {
    let c = Ctx::new(32, 32);
    pick_projection(&c, None);
    glEnable(GL_CULL_FACE);
    let (n, f) = feedback(GL_2D, 256, || {
        // Back-facing: culled.
        glBegin(GL_TRIANGLES);
        glVertex2f(0.0, 0.0);
        glVertex2f(0.0, 10.0);
        glVertex2f(10.0, 0.0);
        glEnd();
        // Half outside on the left: clipped at x = 0 into a quadrilateral.
        glBegin(GL_TRIANGLES);
        glVertex2f(-10.0, 0.0);
        glVertex2f(10.0, 0.0);
        glVertex2f(10.0, 20.0);
        glEnd();
        // Entirely outside.
        glBegin(GL_POINTS);
        glVertex2f(40.0, 5.0);
        glEnd();
    });
    glDisable(GL_CULL_FACE);
    let poly = GL_POLYGON_TOKEN as f32;
    // Every vertex inside the window, x >= 0; the clipped polygon covers x = 0…10.
    assert!(n > 0 && f[0] == poly);
    let mut i = 0;
    let mut xs = Vec::new();
    while i < f.len() {
        assert_eq!(f[i], poly);
        let k = f[i + 1] as usize;
        for v in 0..k {
            let (x, y) = (f[i + 2 + 2 * v], f[i + 3 + 2 * v]);
            assert!((-1e-4..=10.0001).contains(&x) && (0.0..=20.0001).contains(&y));
            xs.push(x);
        }
        i += 2 + 2 * k;
    }
    assert!(xs.iter().any(|&x| x.abs() < 1e-4));
    // The clipped area is the triangle's right part: (10·20)/2 − (10·10)/2 = 50.
    let mut area = 0.0;
    let mut i = 0;
    while i < f.len() {
        let v = |j: usize| (f[i + 2 + 2 * j] as f64, f[i + 3 + 2 * j] as f64);
        let k = f[i + 1] as usize;
        for j in 1..k - 1 {
            let (a, b, c) = (v(0), v(j), v(j + 1));
            area += ((b.0 - a.0) * (c.1 - a.1) - (c.0 - a.0) * (b.1 - a.1)) / 2.0;
        }
        i += 2 + 2 * k;
    }
    assert!((area - 150.0).abs() < 1e-3, "{area}");
}

#[test]
fn feedback_overflow_returns_minus_one() {
    let c = Ctx::new(32, 32);
    pick_projection(&c, None);
    let (n, f) = feedback(GL_3D, 6, || {
        glBegin(GL_POINTS);
        glVertex2f(1.0, 2.0);
        glVertex2f(3.0, 4.0);
        glEnd();
    });
    assert_eq!(n, -1);
    let p = GL_POINT_TOKEN as f32;
    assert_eq!(f, vec![p, 1.0, 2.0, 0.5, p, 3.0]);
    let (n, _) = feedback(GL_3D, 8, || {
        glBegin(GL_POINTS);
        glVertex2f(1.0, 2.0);
        glVertex2f(3.0, 4.0);
        glEnd();
    });
    assert_eq!(n, 8);
}

#[test]
fn feedback_colours_are_flat_shaded_and_clamped() {
    let c = Ctx::new(32, 32);
    pick_projection(&c, None);
    glShadeModel(GL_FLAT);
    let (_, f) = feedback(GL_3D_COLOR, 64, || {
        glBegin(GL_LINES);
        glColor3f(1.0, 0.0, 0.0);
        glVertex2f(1.0, 1.0);
        glColor4f(0.0, 2.0, -1.0, 0.5);
        glVertex2f(5.0, 1.0);
        glEnd();
    });
    glShadeModel(GL_SMOOTH);
    // The provoking (last) vertex's colour for both, clamped to [0, 1].
    let c = [0.0, 1.0, 0.0, 0.5];
    assert_eq!(f[4..8], c);
    assert_eq!(f[11..15], c);
}

#[test]
fn feedback_and_selection_through_display_lists() {
    let c = Ctx::new(32, 32);
    pick_projection(&c, None);
    let l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glPushName(9);
    glPassThrough(3.0);
    quad(1.0, 1.0, 4.0, 4.0, 0.0);
    glEndList();
    let (hits, buf) = select(8, || glCallList(l));
    assert_eq!(hits, 1);
    assert_eq!(buf[..4], [1, zrec(0.5), zrec(0.5), 9]);
    let (n, f) = feedback(GL_2D, 64, || glCallList(l));
    assert_eq!(n, 2 + 2 * 8);
    assert_eq!(f[..2], [GL_PASS_THROUGH_TOKEN as f32, 3.0]);
}

// ---- evaluators ----

const CUBIC: [[f32; 3]; 4] = [
    [-4.0, -4.0, 0.0],
    [-2.0, 4.0, 0.25],
    [2.0, -4.0, -0.5],
    [4.0, 4.0, 0.0],
];

fn bernstein3(i: usize, t: f64) -> f64 {
    let binom = [1.0, 3.0, 3.0, 1.0][i];
    binom * t.powi(i as i32) * (1.0 - t).powi(3 - i as i32)
}

/// Window coordinates of the default 2 × 2 ortho box (−5…5) in a 40 × 40 viewport.
fn eval_projection() {
    glViewport(0, 0, 40, 40);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-5.0, 5.0, -5.0, 5.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

fn cubic_at(u: f64) -> [f64; 3] {
    let mut p = [0.0; 3];
    for (i, cp) in CUBIC.iter().enumerate() {
        for c in 0..3 {
            p[c] += bernstein3(i, u) * cp[c] as f64;
        }
    }
    // To window coordinates.
    [(p[0] + 5.0) * 4.0, (p[1] + 5.0) * 4.0, (1.0 - p[2]) / 2.0]
}

#[test]
fn cubic_bezier_points_match_bernstein() {
    let _c = Ctx::new(40, 40);
    eval_projection();
    // Stride 4: a padding value after each point must be skipped.
    let mut pts = Vec::new();
    for p in CUBIC {
        pts.extend(p);
        pts.push(99.0);
    }
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 2.0, 6.0, 4, 4, pts.as_ptr()) };
    glEnable(GL_MAP1_VERTEX_3);
    glMapGrid1f(8, 2.0, 6.0);
    let (n, f) = feedback(GL_3D, 256, || glEvalMesh1(GL_POINT, 0, 8));
    assert_eq!(n, 9 * 4);
    let mut want = Vec::new();
    for i in 0..=8 {
        want.push(GL_POINT_TOKEN as f64);
        want.extend(cubic_at(i as f64 / 8.0));
    }
    assert!(close(&f, &want, 2e-4), "{f:?}\n{want:?}");
    // EvalCoord at an arbitrary domain point.
    let (_, f) = feedback(GL_3D, 16, || {
        glBegin(GL_POINTS);
        glEvalCoord1d(3.3);
        glEnd();
    });
    let want = [&[GL_POINT_TOKEN as f64][..], &cubic_at((3.3 - 2.0) / 4.0)].concat();
    assert!(close(&f, &want, 2e-4));
    // The line form: one strip.
    let (_, f) = feedback(GL_2D, 256, || glEvalMesh1(GL_LINE, 2, 4));
    assert_eq!(f.len(), 2 * 5);
    assert_eq!(f[0], GL_LINE_RESET_TOKEN as f32);
    assert_eq!(f[5], GL_LINE_TOKEN as f32);
    assert!(close(&f[1..3], &cubic_at(0.25)[..2], 2e-4));
    assert!(close(&f[8..10], &cubic_at(0.5)[..2], 2e-4));
    assert_eq!(error(), GL_NO_ERROR);
}

/// The feedback of `draw`, compared between two forms.
fn same_feedback(a: impl FnOnce(), b: impl FnOnce()) {
    let (na, fa) = feedback(GL_4D_COLOR_TEXTURE, 1 << 14, a);
    let (nb, fb) = feedback(GL_4D_COLOR_TEXTURE, 1 << 14, b);
    assert!(na > 0);
    assert_eq!(na, nb);
    assert_eq!(fa, fb);
}

fn setup_surface() {
    eval_projection();
    // A 3 × 2 patch of control points, a colour map and a texture map.
    let mut v = Vec::new();
    let mut col = Vec::new();
    for i in 0..3 {
        for j in 0..2 {
            v.extend([
                i as f64 * 4.0 - 4.0,
                j as f64 * 6.0 - 3.0,
                (i * j) as f64 * 0.25,
            ]);
            col.extend([i as f64 / 2.0, j as f64, 0.5, 1.0]);
        }
    }
    unsafe {
        glMap2d(GL_MAP2_VERTEX_3, 0.0, 1.0, 6, 3, 0.0, 1.0, 3, 2, v.as_ptr());
        glMap2d(
            GL_MAP2_COLOR_4,
            0.0,
            1.0,
            8,
            3,
            0.0,
            1.0,
            4,
            2,
            col.as_ptr(),
        );
        let tex = [0.0f32, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0];
        glMap2f(
            GL_MAP2_TEXTURE_COORD_2,
            0.0,
            1.0,
            2,
            2,
            0.0,
            1.0,
            4,
            2,
            tex.as_ptr(),
        );
    }
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glMapGrid2f(4, 0.0, 1.0, 3, 0.0, 1.0);
}

#[test]
fn eval_mesh2_is_the_spec_code_fragment() {
    let _c = Ctx::new(40, 40);
    setup_surface();
    let (du, dv) = (0.25, 1.0 / 3.0);
    let u = |i: i32| if i == 4 { 1.0 } else { i as f64 * du };
    let v = |j: i32| if j == 3 { 1.0 } else { j as f64 * dv };
    let (p1, p2, q1, q2) = (1, 4, 0, 3);
    // The spec's fragment is a quad strip; filled, softgl draws each row as the triangle
    // strip of the same vertices (the diagonal Mesa's evaluator takes), so the same
    // quads arrive as the same triangles.
    same_feedback(
        || glEvalMesh2(GL_FILL, p1, p2, q1, q2),
        || {
            for i in q1..q2 {
                glBegin(GL_TRIANGLE_STRIP);
                for j in p1..=p2 {
                    glEvalCoord2d(u(j), v(i));
                    glEvalCoord2d(u(j), v(i + 1));
                }
                glEnd();
            }
        },
    );
    same_feedback(
        || glEvalMesh2(GL_LINE, p1, p2, q1, q2),
        || {
            for i in q1..=q2 {
                glBegin(GL_LINE_STRIP);
                for j in p1..=p2 {
                    glEvalCoord2d(u(j), v(i));
                }
                glEnd();
            }
            for i in p1..=p2 {
                glBegin(GL_LINE_STRIP);
                for j in q1..=q2 {
                    glEvalCoord2d(u(i), v(j));
                }
                glEnd();
            }
        },
    );
    same_feedback(
        || glEvalMesh2(GL_POINT, p1, p2, q1, q2),
        || {
            glBegin(GL_POINTS);
            for i in q1..=q2 {
                for j in p1..=p2 {
                    glEvalCoord2d(u(j), v(i));
                }
            }
            glEnd();
        },
    );
    // EvalPoint is EvalCoord at the grid point.
    same_feedback(
        || {
            glBegin(GL_POINTS);
            glEvalPoint2(3, 2);
            glEnd();
        },
        || {
            glBegin(GL_POINTS);
            glEvalCoord2d(u(3), v(2));
            glEnd();
        },
    );
    // The FILL mesh makes 3 strips of 3 quads: 18 triangles.
    let (_, f) = feedback(GL_2D, 1 << 12, || glEvalMesh2(GL_FILL, p1, p2, q1, q2));
    assert_eq!(f.len(), 18 * 8);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn evaluated_values_replace_but_do_not_change_current_ones() {
    let _c = Ctx::new(40, 40);
    setup_surface();
    glColor4f(0.1, 0.2, 0.3, 0.4);
    glTexCoord2f(0.7, 0.8);
    // The bilinear colour and texture maps at (u, v) = (0.5, 0.5).
    let (_, f) = feedback(GL_3D_COLOR_TEXTURE, 64, || {
        glBegin(GL_POINTS);
        glEvalCoord2f(0.5, 0.5);
        glEnd();
    });
    assert!(close(&f[4..8], &[0.5, 0.5, 0.5, 1.0], 1e-6), "{f:?}");
    assert!(close(&f[8..12], &[0.5, 0.5, 0.0, 1.0], 1e-6));
    assert!(close(&float(GL_CURRENT_COLOR), &[0.1, 0.2, 0.3, 0.4], 1e-6));
    assert_eq!(float(GL_CURRENT_TEXTURE_COORDS), vec![0.7, 0.8, 0.0, 1.0]);
    // A disabled map: the current value goes with the vertex.
    glDisable(GL_MAP2_COLOR_4);
    let (_, f) = feedback(GL_3D_COLOR, 64, || {
        glBegin(GL_POINTS);
        glEvalCoord2f(0.5, 0.5);
        glEnd();
    });
    assert!(close(&f[4..8], &[0.1, 0.2, 0.3, 0.4], 1e-6));
    // Automatic normals leave the current normal alone.
    glEnable(GL_AUTO_NORMAL);
    glBegin(GL_POINTS);
    glEvalCoord2f(0.5, 0.5);
    glEnd();
    assert_eq!(float(GL_CURRENT_NORMAL), vec![0.0, 0.0, 1.0]);
    // No vertex map: nothing happens at all.
    glDisable(GL_MAP2_VERTEX_3);
    let (n, _) = feedback(GL_2D, 64, || {
        glBegin(GL_POINTS);
        glEvalCoord2f(0.5, 0.5);
        glEnd();
        glEvalMesh2(GL_FILL, 0, 4, 0, 3);
    });
    assert_eq!(n, 0);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn the_highest_texture_map_wins_and_vertex_4_divides() {
    let _c = Ctx::new(40, 40);
    eval_projection();
    let tc1 = [0.25f32, 0.75];
    let tc3 = [0.1f32, 0.2, 0.3, 0.4, 0.5, 0.6];
    // Homogeneous vertices (2, 2, 0, 2) → (4, 4, 0, 2).
    let v4 = [2.0f32, 2.0, 0.0, 2.0, 4.0, 4.0, 0.0, 2.0];
    unsafe {
        glMap1f(GL_MAP1_TEXTURE_COORD_1, 0.0, 1.0, 1, 2, tc1.as_ptr());
        glMap1f(GL_MAP1_TEXTURE_COORD_3, 0.0, 1.0, 3, 2, tc3.as_ptr());
        glMap1f(GL_MAP1_VERTEX_4, 0.0, 1.0, 4, 2, v4.as_ptr());
    }
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_VERTEX_4);
    glEnable(GL_MAP1_TEXTURE_COORD_1);
    let (_, f) = feedback(GL_4D_COLOR_TEXTURE, 64, || {
        glBegin(GL_POINTS);
        glEvalCoord1f(0.5);
        glEnd();
    });
    // (3, 3, 0, 2): window (3/2 + 5)·4 = 26; clip w = 2; s from TEXTURE_COORD_1.
    assert!(close(&f[1..5], &[26.0, 26.0, 0.5, 2.0], 1e-4), "{f:?}");
    assert!(close(&f[9..13], &[0.5, 0.0, 0.0, 1.0], 1e-6));
    glEnable(GL_MAP1_TEXTURE_COORD_3);
    let (_, f) = feedback(GL_4D_COLOR_TEXTURE, 64, || {
        glBegin(GL_POINTS);
        glEvalCoord1f(0.5);
        glEnd();
    });
    assert!(close(&f[9..13], &[0.25, 0.35, 0.45, 1.0], 1e-6));
}

#[test]
fn get_map_round_trips() {
    let _c = Ctx::new(8, 8);
    let pts: Vec<f64> = (0..30).map(|i| i as f64 * 0.5 - 3.0).collect();
    // 3 × 2 points of MAP2_NORMAL (k = 3), ustride 10, vstride 4: padding is skipped.
    unsafe {
        glMap2d(
            GL_MAP2_NORMAL,
            1.0,
            3.0,
            10,
            3,
            -1.0,
            0.5,
            4,
            2,
            pts.as_ptr(),
        )
    };
    assert_eq!(error(), GL_NO_ERROR);
    let mut want = Vec::new();
    for i in 0..3 {
        for j in 0..2 {
            want.extend_from_slice(&pts[i * 10 + j * 4..i * 10 + j * 4 + 3]);
        }
    }
    let mut got = [0.0f64; 18];
    unsafe { glGetMapdv(GL_MAP2_NORMAL, GL_COEFF, got.as_mut_ptr()) };
    assert_eq!(got.to_vec(), want);
    let mut gotf = [0.0f32; 18];
    unsafe { glGetMapfv(GL_MAP2_NORMAL, GL_COEFF, gotf.as_mut_ptr()) };
    assert_eq!(
        gotf.to_vec(),
        want.iter().map(|&v| v as f32).collect::<Vec<_>>()
    );
    let mut goti = [0i32; 18];
    unsafe { glGetMapiv(GL_MAP2_NORMAL, GL_COEFF, goti.as_mut_ptr()) };
    assert_eq!(
        goti.to_vec(),
        want.iter().map(|&v| v.round() as i32).collect::<Vec<_>>()
    );
    let mut order = [0i32; 2];
    unsafe { glGetMapiv(GL_MAP2_NORMAL, GL_ORDER, order.as_mut_ptr()) };
    assert_eq!(order, [3, 2]);
    let mut domain = [0.0f32; 4];
    unsafe { glGetMapfv(GL_MAP2_NORMAL, GL_DOMAIN, domain.as_mut_ptr()) };
    assert_eq!(domain, [1.0, 3.0, -1.0, 0.5]);
    // A 1D map, float.
    let p1 = [1.5f32, 2.5, 3.5];
    unsafe { glMap1f(GL_MAP1_INDEX, -2.0, 2.0, 1, 3, p1.as_ptr()) };
    let mut c1 = [0.0f32; 3];
    unsafe { glGetMapfv(GL_MAP1_INDEX, GL_COEFF, c1.as_mut_ptr()) };
    assert_eq!(c1, p1);
    let mut d1 = [0.0f64; 2];
    unsafe { glGetMapdv(GL_MAP1_INDEX, GL_DOMAIN, d1.as_mut_ptr()) };
    assert_eq!(d1, [-2.0, 2.0]);
    // Grids.
    glMapGrid2d(5, 0.5, 1.5, 7, -1.0, 1.0);
    assert_eq!(float(GL_MAP2_GRID_DOMAIN), vec![0.5, 1.5, -1.0, 1.0]);
    assert_eq!(integer(GL_MAP2_GRID_SEGMENTS), vec![5, 7]);
    glMapGrid1f(3, 0.25, 0.75);
    assert_eq!(float(GL_MAP1_GRID_DOMAIN), vec![0.25, 0.75]);
    assert_eq!(integer(GL_MAP1_GRID_SEGMENTS), vec![3]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn evaluator_errors() {
    let _c = Ctx::new(8, 8);
    let p = [0.0f32; 4 * 32];
    let map1 = |t, u1, u2, s, o| unsafe { glMap1f(t, u1, u2, s, o, p.as_ptr()) };
    map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 0);
    assert_eq!(error(), GL_INVALID_VALUE);
    map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 31);
    assert_eq!(error(), GL_INVALID_VALUE);
    map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 30);
    assert_eq!(error(), GL_NO_ERROR);
    map1(GL_MAP1_VERTEX_3, 1.0, 1.0, 3, 2);
    assert_eq!(error(), GL_INVALID_VALUE);
    map1(GL_MAP1_VERTEX_4, 0.0, 1.0, 3, 2);
    assert_eq!(error(), GL_INVALID_VALUE);
    map1(GL_MAP2_VERTEX_3, 0.0, 1.0, 3, 2);
    assert_eq!(error(), GL_INVALID_ENUM);
    map1(GL_TEXTURE_2D, 0.0, 1.0, 3, 2);
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, std::ptr::null()) };
    assert_eq!(error(), GL_INVALID_VALUE);
    // The failed calls left the order-30 map.
    let mut o = [0i32; 1];
    unsafe { glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, o.as_mut_ptr()) };
    assert_eq!(o, [30]);
    let map2 = |t, v1, v2, us, uo, vs, vo| unsafe {
        glMap2f(t, 0.0, 1.0, us, uo, v1, v2, vs, vo, p.as_ptr())
    };
    map2(GL_MAP2_COLOR_4, 0.0, 1.0, 8, 2, 4, 2);
    assert_eq!(error(), GL_NO_ERROR);
    map2(GL_MAP2_COLOR_4, 0.5, 0.5, 8, 2, 4, 2);
    assert_eq!(error(), GL_INVALID_VALUE);
    map2(GL_MAP2_COLOR_4, 0.0, 1.0, 8, 2, 3, 2);
    assert_eq!(error(), GL_INVALID_VALUE);
    map2(GL_MAP2_COLOR_4, 0.0, 1.0, 8, 2, 4, 0);
    assert_eq!(error(), GL_INVALID_VALUE);
    map2(GL_MAP1_COLOR_4, 0.0, 1.0, 8, 2, 4, 2);
    assert_eq!(error(), GL_INVALID_ENUM);
    glMapGrid1f(0, 0.0, 1.0);
    assert_eq!(error(), GL_INVALID_VALUE);
    glMapGrid2f(1, 0.0, 1.0, -1, 0.0, 1.0);
    assert_eq!(error(), GL_INVALID_VALUE);
    glEvalMesh1(GL_FILL, 0, 1);
    assert_eq!(error(), GL_INVALID_ENUM);
    glEvalMesh2(GL_LINE_STRIP, 0, 1, 0, 1);
    assert_eq!(error(), GL_INVALID_ENUM);
    let mut v = [0.0f32; 4];
    unsafe { glGetMapfv(GL_MAP1_VERTEX_3, GL_MAP1_GRID_DOMAIN, v.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glGetMapfv(GL_VERTEX_ARRAY, GL_COEFF, v.as_mut_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    // NULL output is ignored.
    unsafe { glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, std::ptr::null_mut()) };
    assert_eq!(error(), GL_NO_ERROR);
    // Between Begin and End: Map, MapGrid, EvalMesh, GetMap are errors; EvalCoord and
    // EvalPoint are not.
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5);
    glEvalPoint2(0, 0);
    assert_eq!(error(), GL_NO_ERROR);
    map1(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    glEnable(GL_MAP1_VERTEX_3);
    glBegin(GL_POINTS);
    glEvalMesh1(GL_POINT, 0, 1);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glMapGrid1f(2, 0.0, 1.0);
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    unsafe { glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, v.as_mut_ptr()) };
    glEnd();
    assert_eq!(error(), GL_INVALID_OPERATION);
}

#[test]
fn display_lists_evaluate_at_execution_and_copy_points_at_compile() {
    let _c = Ctx::new(40, 40);
    eval_projection();
    let mut line = [0.0f32, 0.0, 0.0, 4.0, 0.0, 0.0];
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, line.as_ptr()) };
    glEnable(GL_MAP1_VERTEX_3);
    let l = glGenLists(2);
    // EvalCoord is recorded as a coordinate.
    glNewList(l, GL_COMPILE);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5);
    glEnd();
    glEndList();
    // The map changes after compiling: execution uses the new one.
    line[3] = -4.0;
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, line.as_ptr()) };
    let (_, f) = feedback(GL_2D, 8, || glCallList(l));
    assert_eq!(f, vec![GL_POINT_TOKEN as f32, 12.0, 20.0]);
    // A compiled Map keeps the points of compile time.
    glNewList(l + 1, GL_COMPILE);
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, line.as_ptr()) };
    glEndList();
    line[3] = 2.0;
    unsafe { glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, line.as_ptr()) };
    glCallList(l + 1);
    let mut c = [0.0f32; 6];
    unsafe { glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, c.as_mut_ptr()) };
    assert_eq!(c, [0.0, 0.0, 0.0, -4.0, 0.0, 0.0]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn an_evaluated_colour_mesh_renders() {
    let mut c = Ctx::new(40, 40);
    setup_surface();
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glEvalMesh2(GL_FILL, 0, 4, 0, 3);
    assert_eq!(error(), GL_NO_ERROR);
    // The patch covers x = −4…4, y = −3…3: window 4…36, 8…32. Its colour's red runs
    // with u (x) and green with v (y).
    // Both are linear in the window coordinates: red = u = (x + ½)/32 − 1/8, green =
    // v = (y + ½)/24 − 1/3.
    for (x, y) in [(5, 20), (34, 20), (20, 9), (20, 31), (11, 27)] {
        let p = c.pixel(x, y);
        let u = (x as f64 + 0.5) / 32.0 - 0.125;
        let v = (y as f64 + 0.5) / 24.0 - 1.0 / 3.0;
        let want = [u * 255.0, v * 255.0, 127.5];
        for ch in 0..3 {
            assert!(
                (p[ch] as f64 - want[ch]).abs() <= 2.0,
                "({x}, {y}): {p:?} vs {want:?}"
            );
        }
    }
    assert_eq!(c.pixel(2, 2), [0, 0, 0, 0]);
}

// ---- hooks for the pixel commands and the raster position ----

fn with_ctx<R>(f: impl FnOnce(&mut softgl::context::Context) -> R) -> R {
    softgl::context::with_current(None, |c| Some(f(c))).expect("a current context")
}

#[test]
fn pixel_tokens_and_raster_position_hits() {
    let _c = Ctx::new(8, 8);
    let (pos, col, tex) = (
        [1.5, 2.5, 0.25, 2.0],
        [0.5, 2.0, 0.0, 1.0],
        [0.1, 0.2, 0.3, 0.4],
    );
    // RENDER: the caller draws.
    assert!(with_ctx(|c| c.feedback_pixel_token(
        GL_BITMAP_TOKEN,
        pos,
        col,
        tex
    )));
    let (n, f) = feedback(GL_4D_COLOR_TEXTURE, 64, || {
        for t in [GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN] {
            assert!(!with_ctx(|c| c.feedback_pixel_token(t, pos, col, tex)));
        }
    });
    assert_eq!(n, 3 * 13);
    for (i, t) in [GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN]
        .into_iter()
        .enumerate()
    {
        let mut want = vec![t as f32];
        want.extend(pos);
        want.extend([0.5, 1.0, 0.0, 1.0]);
        want.extend(tex);
        assert_eq!(f[13 * i..13 * (i + 1)], want[..]);
    }
    let (_, f) = feedback(GL_2D, 64, || {
        with_ctx(|c| c.feedback_pixel_token(GL_DRAW_PIXEL_TOKEN, pos, col, tex));
    });
    assert_eq!(f, vec![GL_DRAW_PIXEL_TOKEN as f32, 1.5, 2.5]);
    // SELECT: the pixel commands make no hit and draw nothing; the raster position hits.
    let (hits, buf) = select(8, || {
        glPushName(4);
        assert!(!with_ctx(|c| c.feedback_pixel_token(
            GL_BITMAP_TOKEN,
            pos,
            col,
            tex
        )));
        glLoadName(5);
        with_ctx(|c| c.raster_pos_hit(0.25));
    });
    assert_eq!(hits, 1);
    assert_eq!(buf[..4], [1, zrec(0.25), zrec(0.25), 5]);
    // Outside selection mode the raster position hits nothing.
    with_ctx(|c| c.raster_pos_hit(0.25));
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn map_needs_texture_unit_0_active() {
    let _c = Ctx::new(8, 8);
    let p = [0.0f32; 8];
    with_ctx(|c| c.state.texture.active_unit = 1);
    unsafe { glMap1f(GL_MAP1_TEXTURE_COORD_2, 0.0, 1.0, 2, 2, p.as_ptr()) };
    assert_eq!(error(), GL_INVALID_OPERATION);
    with_ctx(|c| c.state.texture.active_unit = 0);
    unsafe { glMap1f(GL_MAP1_TEXTURE_COORD_2, 0.0, 1.0, 2, 2, p.as_ptr()) };
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn selection_fills_polygons_whatever_the_polygon_mode() {
    let c = Ctx::new(32, 32);
    // A pick box inside a quad, away from its edges: the outline alone would miss it.
    pick_projection(&c, Some((16.0, 16.0, 2.0, 2.0)));
    with_ctx(|c| {
        c.state.polygon.mode_front = GL_LINE;
        c.state.polygon.mode_back = GL_POINT;
    });
    let (hits, buf) = select(8, || {
        glPushName(3);
        quad(2.0, 2.0, 30.0, 30.0, 0.0);
    });
    assert_eq!(hits, 1);
    assert_eq!(buf[..4], [1, zrec(0.5), zrec(0.5), 3]);
    // The polygon mode itself is untouched.
    assert_eq!(
        integer(GL_POLYGON_MODE),
        vec![GL_LINE as i32, GL_POINT as i32]
    );
}

#[test]
fn buffer_pointers_and_huge_meshes() {
    let _c = Ctx::new(8, 8);
    let mut sel = [0u32; 4];
    let mut fb = [0.0f32; 4];
    let ptr = |p| with_ctx(|c| c.select_feedback_pointer(p));
    assert_eq!(ptr(GL_SELECTION_BUFFER_POINTER), Some(0));
    glSelectBuffer(4, sel.as_mut_ptr());
    glFeedbackBuffer(4, GL_2D, fb.as_mut_ptr());
    assert_eq!(
        ptr(GL_SELECTION_BUFFER_POINTER),
        Some(sel.as_ptr() as usize)
    );
    assert_eq!(ptr(GL_FEEDBACK_BUFFER_POINTER), Some(fb.as_ptr() as usize));
    assert_eq!(ptr(GL_VERTEX_ARRAY_POINTER), None);
    // A mesh of 2^31 × 2^31 points is refused rather than run for ever.
    glEnable(GL_MAP2_VERTEX_3);
    glEvalMesh2(GL_FILL, i32::MIN, i32::MAX, i32::MIN, i32::MAX);
    assert_eq!(error(), GL_OUT_OF_MEMORY);
    glEnable(GL_MAP1_VERTEX_3);
    glEvalMesh1(GL_POINT, 0, i32::MAX);
    assert_eq!(error(), GL_OUT_OF_MEMORY);
    // An empty range is no error.
    glEvalMesh1(GL_LINE, 5, 2);
    glEvalMesh2(GL_FILL, 0, 1, 3, 2);
    assert_eq!(error(), GL_NO_ERROR);
}
