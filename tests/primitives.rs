//! Points, lines and polygons (spec 3.3–3.5, 2.6.2) through the C entry points: the
//! defaults of tables 6.8–6.10, bad input, and pixel-exact checks of wide points, wide
//! lines, both stipples, polygon modes with edge flags and culling, and depth offset.

mod common;
use common::ctx::*;

use softgl::ffi::aliases::*;
use softgl::ffi::immediate::*;
use softgl::ffi::lighting::glClipPlane;
use softgl::ffi::lists::*;
use softgl::ffi::primitive::*;
use softgl::ffi::*;
use softgl::gl::*;

fn error() -> GLenum {
    glGetError()
}

/// The pixels whose red channel is set, as (x, y), sorted by y then x.
fn lit(c: &mut Ctx) -> Vec<(i32, i32)> {
    glFinish();
    let mut v = Vec::new();
    for y in 0..c.h {
        for x in 0..c.w {
            if c.buf[((y * c.w + x) * 4) as usize] != 0 {
                v.push((x, y));
            }
        }
    }
    v
}

fn rect(x0: i32, y0: i32, x1: i32, y1: i32) -> Vec<(i32, i32)> {
    let mut v = Vec::new();
    for y in y0..y1 {
        for x in x0..x1 {
            v.push((x, y));
        }
    }
    v
}

fn clear() {
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

fn setup(w: i32, h: i32) -> Ctx {
    let c = Ctx::new(w, h);
    ortho(&c);
    glColor3f(1.0, 0.0, 0.0);
    c
}

#[test]
fn defaults_follow_tables_6_8_to_6_10() {
    let _c = Ctx::new(8, 8);
    assert_eq!(float(GL_POINT_SIZE), vec![1.0]);
    assert_eq!(float(GL_POINT_SIZE_MIN), vec![0.0]);
    assert_eq!(float(GL_POINT_SIZE_MAX), vec![255.0]);
    assert_eq!(float(GL_POINT_FADE_THRESHOLD_SIZE), vec![1.0]);
    assert_eq!(float(GL_POINT_DISTANCE_ATTENUATION), vec![1.0, 0.0, 0.0]);
    assert_eq!(float(GL_LINE_WIDTH), vec![1.0]);
    assert_eq!(integer(GL_LINE_STIPPLE_PATTERN), vec![0xffff]);
    assert_eq!(integer(GL_LINE_STIPPLE_REPEAT), vec![1]);
    assert_eq!(
        integer(GL_POLYGON_MODE),
        vec![GL_FILL as i32, GL_FILL as i32]
    );
    assert_eq!(float(GL_POLYGON_OFFSET_FACTOR), vec![0.0]);
    assert_eq!(float(GL_POLYGON_OFFSET_UNITS), vec![0.0]);
    assert_eq!(integer(GL_EDGE_FLAG), vec![1]);
    for cap in [
        GL_POINT_SMOOTH,
        GL_LINE_SMOOTH,
        GL_LINE_STIPPLE,
        GL_POLYGON_SMOOTH,
        GL_POLYGON_STIPPLE,
        GL_POLYGON_OFFSET_POINT,
        GL_POLYGON_OFFSET_LINE,
        GL_POLYGON_OFFSET_FILL,
        GL_CULL_FACE,
    ] {
        assert_eq!(glIsEnabled(cap), 0, "{cap:#x}");
        glEnable(cap);
        assert_eq!(glIsEnabled(cap), 1, "{cap:#x}");
        assert_eq!(integer(cap), vec![1]);
        glDisable(cap);
    }
    // The supported ranges (Mesa's figures; softgl draws every size in them).
    assert_eq!(float(GL_ALIASED_POINT_SIZE_RANGE), vec![1.0, 255.0]);
    assert_eq!(float(GL_SMOOTH_POINT_SIZE_RANGE), vec![1.0, 255.0]);
    assert_eq!(float(GL_POINT_SIZE_GRANULARITY), vec![0.1]);
    assert_eq!(float(GL_ALIASED_LINE_WIDTH_RANGE), vec![1.0, 255.0]);
    assert_eq!(float(GL_SMOOTH_LINE_WIDTH_RANGE), vec![1.0, 255.0]);
    assert_eq!(float(GL_LINE_WIDTH_GRANULARITY), vec![0.1]);
    let mut rows = [0u8; 128];
    unsafe { glGetPolygonStipple(rows.as_mut_ptr()) };
    assert_eq!(rows, [0xff; 128]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn bad_input_records_the_spec_errors() {
    let _c = Ctx::new(8, 8);
    for s in [0.0, -1.0, f32::NAN] {
        glPointSize(s);
        assert_eq!(error(), GL_INVALID_VALUE);
        glLineWidth(s);
        assert_eq!(error(), GL_INVALID_VALUE);
    }
    assert_eq!(float(GL_POINT_SIZE), vec![1.0]);
    assert_eq!(float(GL_LINE_WIDTH), vec![1.0]);
    for p in [
        GL_POINT_SIZE_MIN,
        GL_POINT_SIZE_MAX,
        GL_POINT_FADE_THRESHOLD_SIZE,
    ] {
        glPointParameterf(p, -0.5);
        assert_eq!(error(), GL_INVALID_VALUE);
        unsafe { glPointParameteriv(p, [-1].as_ptr()) };
        assert_eq!(error(), GL_INVALID_VALUE);
    }
    glPointParameterf(GL_POINT_SIZE, 1.0);
    assert_eq!(error(), GL_INVALID_ENUM);
    // The scalar forms cannot set the three attenuation coefficients.
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0);
    assert_eq!(error(), GL_INVALID_ENUM);
    unsafe { glPointParameterfv(GL_POINT_SIZE, [1.0f32; 3].as_ptr()) };
    assert_eq!(error(), GL_INVALID_ENUM);
    glPolygonMode(GL_FRONT_LEFT, GL_LINE);
    assert_eq!(error(), GL_INVALID_ENUM);
    glPolygonMode(GL_FRONT, GL_TRIANGLES);
    assert_eq!(error(), GL_INVALID_ENUM);
    // NULL pointers are ignored.
    unsafe {
        glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, std::ptr::null());
        glPointParameteriv(GL_POINT_SIZE_MIN, std::ptr::null());
        glPolygonStipple(std::ptr::null());
        glGetPolygonStipple(std::ptr::null_mut());
        glEdgeFlagv(std::ptr::null());
    }
    assert_eq!(error(), GL_NO_ERROR);
    // The repeat count is clamped to [1, 256].
    glLineStipple(0, 0x1234);
    assert_eq!(integer(GL_LINE_STIPPLE_REPEAT), vec![1]);
    glLineStipple(1000, 0x1234);
    assert_eq!(integer(GL_LINE_STIPPLE_REPEAT), vec![256]);
    assert_eq!(integer(GL_LINE_STIPPLE_PATTERN), vec![0x1234]);
    // The ARB and EXT names are the same command.
    unsafe { glPointParameterfARB(GL_POINT_SIZE_MIN, 2.0) };
    assert_eq!(float(GL_POINT_SIZE_MIN), vec![2.0]);
    unsafe { glPointParameterfvEXT(GL_POINT_SIZE_MAX, [9.0f32].as_ptr()) };
    assert_eq!(float(GL_POINT_SIZE_MAX), vec![9.0]);
    unsafe { glPointParameterfEXT(GL_POINT_FADE_THRESHOLD_SIZE, 3.0) };
    assert_eq!(float(GL_POINT_FADE_THRESHOLD_SIZE), vec![3.0]);
    unsafe { glPointParameterfvARB(GL_POINT_DISTANCE_ATTENUATION, [1.0f32, 2.0, 3.0].as_ptr()) };
    assert_eq!(float(GL_POINT_DISTANCE_ATTENUATION), vec![1.0, 2.0, 3.0]);
    glPointParameteri(GL_POINT_SIZE_MIN, 1);
    assert_eq!(float(GL_POINT_SIZE_MIN), vec![1.0]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn commands_inside_begin_end_are_errors_but_edge_flag_is_not() {
    let _c = Ctx::new(8, 8);
    let cmds: [&dyn Fn(); 9] = [
        &|| glPointSize(2.0),
        &|| glPointParameterf(GL_POINT_SIZE_MIN, 2.0),
        &|| glLineWidth(2.0),
        &|| glLineStipple(2, 0xf0f0),
        &|| glPolygonMode(GL_FRONT, GL_LINE),
        &|| glPolygonOffset(1.0, 1.0),
        &|| unsafe { glPolygonStipple([0u8; 128].as_ptr()) },
        &|| glEnable(GL_LINE_STIPPLE),
        &|| unsafe {
            let mut rows = [0u8; 128];
            glGetPolygonStipple(rows.as_mut_ptr())
        },
    ];
    for f in cmds {
        glBegin(GL_TRIANGLES);
        f();
        glEnd();
        assert_eq!(error(), GL_INVALID_OPERATION);
    }
    glBegin(GL_TRIANGLES);
    glEdgeFlag(0);
    glEnd();
    assert_eq!(error(), GL_NO_ERROR);
    assert_eq!(integer(GL_EDGE_FLAG), vec![0]);
    unsafe { glEdgeFlagv([1u8].as_ptr()) };
    assert_eq!(integer(GL_EDGE_FLAG), vec![1]);
    assert_eq!(float(GL_POINT_SIZE), vec![1.0]);
    assert_eq!(
        integer(GL_POLYGON_MODE),
        vec![GL_FILL as i32, GL_FILL as i32]
    );
}

#[test]
fn no_current_context_is_harmless() {
    glPointSize(3.0);
    glLineWidth(3.0);
    glLineStipple(1, 1);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonOffset(1.0, 1.0);
    glEdgeFlag(0);
    unsafe {
        glPolygonStipple([0u8; 128].as_ptr());
        let mut r = [0u8; 128];
        glGetPolygonStipple(r.as_mut_ptr());
        glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, [1.0f32; 3].as_ptr());
    }
    assert_eq!(error(), GL_NO_ERROR);
}

/// The spec's square of a non-antialiased point (3.3.1).
fn spec_square(x: f32, y: f32, w: i32) -> Vec<(i32, i32)> {
    let (x0, y0) = if w % 2 == 1 {
        (
            x.floor() as i32 - (w - 1) / 2,
            y.floor() as i32 - (w - 1) / 2,
        )
    } else {
        (
            (x + 0.5).floor() as i32 - w / 2,
            (y + 0.5).floor() as i32 - w / 2,
        )
    };
    rect(x0, y0, x0 + w, y0 + w)
}

#[test]
fn wide_points_are_the_spec_squares() {
    let mut c = setup(32, 32);
    for w in 1..=8 {
        for (x, y) in [(10.5, 10.5), (10.2, 10.7), (10.0, 10.0), (10.9, 10.3)] {
            clear();
            glPointSize(w as f32);
            glBegin(GL_POINTS);
            glVertex2f(x, y);
            glEnd();
            assert_eq!(lit(&mut c), spec_square(x, y, w), "size {w} at {x},{y}");
        }
    }
    // Sizes round to the nearest integer (halves down, as llvmpipe).
    for (s, w) in [(2.4, 2), (2.6, 3), (3.5, 3), (0.3, 1)] {
        clear();
        glPointSize(s);
        glBegin(GL_POINTS);
        glVertex2f(10.5, 10.5);
        glEnd();
        assert_eq!(lit(&mut c), spec_square(10.5, 10.5, w), "size {s}");
    }
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn point_size_attenuates_with_eye_distance_and_is_clamped() {
    let mut c = Ctx::new(32, 32);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    let draw = |c: &mut Ctx| {
        clear();
        glBegin(GL_POINTS);
        glVertex3f(0.0, 0.0, -10.0);
        glEnd();
        lit(c)
    };
    glPointSize(40.0);
    unsafe { glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, [0.0f32, 0.0, 1.0].as_ptr()) };
    // 40 · √(1 / 10²) = 4 at the window centre (16, 16).
    assert_eq!(draw(&mut c), spec_square(16.0, 16.0, 4));
    glPointParameterf(GL_POINT_SIZE_MAX, 3.0);
    assert_eq!(draw(&mut c), spec_square(16.0, 16.0, 3));
    // Without attenuation the size is clamped all the same.
    unsafe { glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, [1.0f32, 0.0, 0.0].as_ptr()) };
    glPointParameterf(GL_POINT_SIZE_MAX, 100.0);
    glPointParameterf(GL_POINT_SIZE_MIN, 5.0);
    glPointSize(1.0);
    assert_eq!(draw(&mut c), spec_square(16.0, 16.0, 5));
}

#[test]
fn smooth_points_cover_a_disc_with_alpha() {
    let c = setup(32, 32);
    glEnable(GL_POINT_SMOOTH);
    glPointSize(8.0);
    glBegin(GL_POINTS);
    glVertex2f(16.0, 16.0);
    glEnd();
    glFinish();
    let alpha = |c: &Ctx, x: i32, y: i32| c.buf[((y * c.w + x) * 4 + 3) as usize] as f64 / 255.0;
    // Inside: full coverage; the disc of radius 4 reaches no pixel beyond it.
    assert_eq!(alpha(&c, 16, 16), 1.0);
    assert_eq!(alpha(&c, 14, 14), 1.0);
    assert_eq!(alpha(&c, 11, 16), 0.0);
    let corner = alpha(&c, 13, 13);
    assert!(corner > 0.5 && corner < 1.0, "{corner}");
    let edge = alpha(&c, 12, 16);
    assert!(edge > 0.0 && edge < 1.0, "{edge}");
    // Coverage sums to the disc's area, π r².
    let total: f64 = (0..32)
        .flat_map(|y| (0..32).map(move |x| (x, y)))
        .map(|(x, y)| alpha(&c, x, y))
        .sum();
    assert!((total - std::f64::consts::PI * 16.0).abs() < 0.3, "{total}");
}

#[test]
fn thin_lines_on_pixel_boundaries_take_the_lower_or_left_pixel() {
    let mut c = setup(32, 32);
    // y = 10 exactly lies between rows 9 and 10; x = 7 between columns 6 and 7. The
    // spec perturbs such lines without saying which way (3.4.1); llvmpipe draws them
    // in row 9 and column 6 (GLUT's glutWireCube in a 2D projection does this).
    glBegin(GL_LINES);
    glVertex2f(2.0, 10.0);
    glVertex2f(20.0, 10.0);
    glEnd();
    assert_eq!(lit(&mut c), rect(2, 9, 20, 10));
    clear();
    glBegin(GL_LINES);
    glVertex2f(7.0, 3.0);
    glVertex2f(7.0, 25.0);
    glEnd();
    assert_eq!(lit(&mut c), rect(6, 3, 7, 25));
    // Off the boundary nothing changes: y = 10.25 is in row 10.
    clear();
    glBegin(GL_LINES);
    glVertex2f(2.0, 10.25);
    glVertex2f(20.0, 10.25);
    glEnd();
    assert_eq!(lit(&mut c), rect(2, 10, 20, 11));
}

#[test]
fn wide_lines_replicate_along_the_minor_axis() {
    let mut c = setup(32, 32);
    // A horizontal line of width 3 on y = 10: the rows whose centres lie in [8.5, 11.5).
    glLineWidth(3.0);
    glBegin(GL_LINES);
    glVertex2f(2.0, 10.0);
    glVertex2f(20.0, 10.0);
    glEnd();
    assert_eq!(lit(&mut c), rect(2, 8, 20, 11));
    clear();
    glLineWidth(2.0);
    glBegin(GL_LINES);
    glVertex2f(2.0, 20.5);
    glVertex2f(20.0, 20.5);
    glEnd();
    assert_eq!(lit(&mut c), rect(2, 19, 20, 21));
    // A y-major line widens in x: every row holds exactly w fragments, side by side.
    for w in 2..=6 {
        clear();
        glLineWidth(w as f32);
        glBegin(GL_LINES);
        glVertex2f(10.3, 2.0);
        glVertex2f(16.8, 28.0);
        glEnd();
        let px = lit(&mut c);
        for y in 2..28 {
            let row: Vec<i32> = px.iter().filter(|p| p.1 == y).map(|p| p.0).collect();
            assert_eq!(row.len(), w, "width {w} row {y}: {row:?}");
            assert_eq!(row[w - 1] - row[0], w as i32 - 1);
        }
        assert!(px.iter().all(|p| (2..28).contains(&p.1)));
    }
    // Widths round to the nearest integer.
    clear();
    glLineWidth(2.5);
    glBegin(GL_LINES);
    glVertex2f(2.0, 10.0);
    glVertex2f(20.0, 10.0);
    glEnd();
    assert_eq!(lit(&mut c), rect(2, 8, 20, 11));
}

#[test]
fn line_stipple_counts_through_strips_and_restarts_per_segment() {
    let mut c = setup(32, 32);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0f0f);
    // Each bit twice: 8 on, 8 off.
    let on = |x: i32| (x / 8) % 2 == 0;
    glBegin(GL_LINE_STRIP);
    glVertex2f(0.5, 5.5);
    glVertex2f(10.5, 5.5);
    glVertex2f(30.5, 5.5);
    glEnd();
    let want: Vec<(i32, i32)> = (0..30).filter(|&x| on(x)).map(|x| (x, 5)).collect();
    assert_eq!(lit(&mut c), want);
    clear();
    glBegin(GL_LINES);
    glVertex2f(0.5, 8.5);
    glVertex2f(10.5, 8.5);
    glVertex2f(10.5, 8.5);
    glVertex2f(30.5, 8.5);
    glEnd();
    let want: Vec<(i32, i32)> = (0..30)
        .filter(|&x| if x < 10 { on(x) } else { on(x - 10) })
        .map(|x| (x, 8))
        .collect();
    assert_eq!(lit(&mut c), want);
    // A loop carries the count into its closing segment; a right-to-left line counts
    // from its start.
    clear();
    glLineStipple(1, 0x00ff);
    glBegin(GL_LINES);
    glVertex2f(30.5, 3.5);
    glVertex2f(0.5, 3.5);
    glEnd();
    let want: Vec<(i32, i32)> = (1..31)
        .filter(|&x| ((30 - x) / 8) % 2 == 0)
        .map(|x| (x, 3))
        .collect();
    assert_eq!(lit(&mut c), want);
    // A wide stippled line drops whole columns.
    clear();
    glLineStipple(2, 0x0f0f);
    glLineWidth(3.0);
    glBegin(GL_LINES);
    glVertex2f(0.5, 15.5);
    glVertex2f(30.5, 15.5);
    glEnd();
    let want: Vec<(i32, i32)> = rect(0, 14, 30, 17)
        .into_iter()
        .filter(|p| on(p.0))
        .collect();
    assert_eq!(lit(&mut c), want);
    // Disabled, the stipple is as if all ones.
    glDisable(GL_LINE_STIPPLE);
    clear();
    glBegin(GL_LINES);
    glVertex2f(0.5, 15.5);
    glVertex2f(30.5, 15.5);
    glEnd();
    assert_eq!(lit(&mut c), rect(0, 14, 30, 17));
}

#[test]
fn smooth_lines_cover_their_rectangle() {
    let c = setup(32, 32);
    glEnable(GL_LINE_SMOOTH);
    glLineWidth(2.0);
    glBegin(GL_LINES);
    glVertex2f(3.0, 20.5);
    glVertex2f(25.0, 20.5);
    glEnd();
    glFinish();
    let alpha = |c: &Ctx, x: i32, y: i32| c.buf[((y * c.w + x) * 4 + 3) as usize];
    // Rows 19 and 21 are half covered, row 20 fully, the ends cut at x = 3 and 25.
    assert_eq!(alpha(&c, 10, 20), 255);
    assert_eq!(alpha(&c, 10, 19), 128);
    assert_eq!(alpha(&c, 10, 21), 128);
    assert_eq!(alpha(&c, 10, 22), 0);
    assert_eq!(alpha(&c, 3, 20), 255);
    assert_eq!(alpha(&c, 2, 20), 0);
    assert_eq!(alpha(&c, 24, 20), 255);
    assert_eq!(alpha(&c, 25, 20), 0);
}

fn quad(x0: f32, y0: f32, x1: f32, y1: f32) {
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

/// The outline of a quad with corners at pixel centres (x0, y0)–(x1, y1): each edge
/// leaves out its last pixel, which the next edge starts with, so the border is whole.
fn outline(x0: i32, y0: i32, x1: i32, y1: i32) -> Vec<(i32, i32)> {
    rect(x0, y0, x1 + 1, y1 + 1)
        .into_iter()
        .filter(|&(x, y)| x == x0 || x == x1 || y == y0 || y == y1)
        .collect()
}

#[test]
fn polygon_modes_draw_flagged_edges_and_vertices() {
    let mut c = setup(32, 32);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    quad(2.5, 2.5, 12.5, 10.5);
    assert_eq!(lit(&mut c), outline(2, 2, 12, 10));
    // The edge that starts at a vertex flagged FALSE is not drawn.
    clear();
    glBegin(GL_POLYGON);
    glVertex2f(2.5, 2.5);
    glVertex2f(12.5, 2.5);
    glEdgeFlag(0);
    glVertex2f(12.5, 10.5);
    glEdgeFlag(1);
    glVertex2f(2.5, 10.5);
    glEnd();
    let want: Vec<(i32, i32)> = outline(2, 2, 12, 10)
        .into_iter()
        .filter(|&(x, y)| !(y == 10 && x > 2))
        .collect();
    assert_eq!(lit(&mut c), want);
    // Strips ignore edge flags: every edge, the diagonals too, is a boundary.
    clear();
    glEdgeFlag(0);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(2.5, 2.5);
    glVertex2f(12.5, 2.5);
    glVertex2f(2.5, 12.5);
    glEnd();
    glEdgeFlag(1);
    assert!(lit(&mut c).contains(&(2, 6)));
    // POINT mode draws the vertices that begin a boundary edge.
    clear();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glBegin(GL_TRIANGLES);
    glVertex2f(2.5, 2.5);
    glEdgeFlag(0);
    glVertex2f(12.5, 2.5);
    glEdgeFlag(1);
    glVertex2f(2.5, 12.5);
    glEnd();
    assert_eq!(lit(&mut c), vec![(2, 2), (2, 12)]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn facing_picks_the_mode_and_culling_comes_first() {
    let mut c = setup(32, 32);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    assert_eq!(
        integer(GL_POLYGON_MODE),
        vec![GL_FILL as i32, GL_LINE as i32]
    );
    // Counter-clockwise: front, filled.
    quad(2.5, 2.5, 12.5, 10.5);
    assert_eq!(lit(&mut c).len(), 10 * 8);
    // Clockwise: back, outlined.
    clear();
    glBegin(GL_QUADS);
    glVertex2f(2.5, 2.5);
    glVertex2f(2.5, 10.5);
    glVertex2f(12.5, 10.5);
    glVertex2f(12.5, 2.5);
    glEnd();
    assert_eq!(lit(&mut c), outline(2, 2, 12, 10));
    // Culled faces draw nothing in any mode.
    for mode in [GL_POINT, GL_LINE, GL_FILL] {
        glPolygonMode(GL_FRONT_AND_BACK, mode);
        glEnable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        clear();
        quad(2.5, 2.5, 12.5, 10.5);
        assert_eq!(lit(&mut c), vec![], "mode {mode:#x}");
        glCullFace(GL_BACK);
        quad(2.5, 2.5, 12.5, 10.5);
        assert!(!lit(&mut c).is_empty(), "mode {mode:#x}");
        glDisable(GL_CULL_FACE);
    }
}

#[test]
fn clipping_keeps_edge_flags_and_flags_new_edges_boundary() {
    let mut c = setup(32, 32);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    // Cut by the left side of the view volume: the two new vertices on x = 0 begin
    // boundary edges (the one along the side, and the cut original edge).
    glBegin(GL_TRIANGLES);
    glVertex2f(-10.0, 5.5);
    glVertex2f(20.5, 5.5);
    glVertex2f(10.5, 25.5);
    glEnd();
    let px = lit(&mut c);
    assert!(px.contains(&(20, 5)) && px.contains(&(10, 25)), "{px:?}");
    assert!(px.contains(&(0, 5)), "{px:?}");
    assert_eq!(px.len(), 4, "{px:?}");
    // The vertex leaving through the side keeps the flag of the edge it cuts.
    clear();
    glBegin(GL_TRIANGLES);
    glVertex2f(20.5, 5.5);
    glVertex2f(10.5, 25.5);
    glEdgeFlag(0);
    glVertex2f(-10.0, 5.5);
    glEdgeFlag(1);
    glEnd();
    let px = lit(&mut c);
    assert_eq!(px.len(), 3, "{px:?}");
    assert!(!px.contains(&(0, 5)), "{px:?}");
}

#[test]
fn polygon_stipple_masks_by_window_position() {
    let mut c = setup(64, 64);
    // Row y: bytes 0x80 >> (y % 8) then zeros: pixel x = y % 8 of each 32 is set.
    let mut pat = [0u8; 128];
    for y in 0..32 {
        pat[y * 4] = 0x80 >> (y % 8);
    }
    unsafe { glPolygonStipple(pat.as_ptr()) };
    glEnable(GL_POLYGON_STIPPLE);
    quad(0.0, 0.0, 64.0, 64.0);
    let want: Vec<(i32, i32)> = rect(0, 0, 64, 64)
        .into_iter()
        .filter(|&(x, y)| x % 32 == y % 8)
        .collect();
    assert_eq!(lit(&mut c), want);
    // Lines and points are not polygon-stippled, wide ones neither.
    clear();
    glLineWidth(3.0);
    glBegin(GL_LINES);
    glVertex2f(0.0, 40.0);
    glVertex2f(64.0, 40.0);
    glEnd();
    glPointSize(4.0);
    glBegin(GL_POINTS);
    glVertex2f(10.0, 10.0);
    glEnd();
    assert_eq!(lit(&mut c).len(), 64 * 3 + 16);
    // Read back in the pack modes; LSB_FIRST reverses the bits of each byte.
    let mut back = [0u8; 128];
    unsafe { glGetPolygonStipple(back.as_mut_ptr()) };
    assert_eq!(back, pat);
    glPixelStorei(GL_PACK_LSB_FIRST, 1);
    unsafe { glGetPolygonStipple(back.as_mut_ptr()) };
    assert_eq!(back[4], 0x02);
    glPixelStorei(GL_PACK_LSB_FIRST, 0);
    // A display list keeps the pattern unpacked with the modes of compile time.
    let l = glGenLists(1);
    glPixelStorei(GL_UNPACK_LSB_FIRST, 1);
    glNewList(l, GL_COMPILE);
    unsafe { glPolygonStipple([0x01u8; 128].as_ptr()) };
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    glCallList(l);
    unsafe { glGetPolygonStipple(back.as_mut_ptr()) };
    assert_eq!(back, [0x80; 128]);
    assert_eq!(error(), GL_NO_ERROR);
}

fn depth_at(x: i32, y: i32) -> u32 {
    let mut d = [0u32; 1];
    unsafe {
        glReadPixels(
            x,
            y,
            1,
            1,
            GL_DEPTH_COMPONENT,
            GL_UNSIGNED_INT,
            d.as_mut_ptr().cast(),
        )
    };
    d[0] >> 8
}

#[test]
fn polygon_offset_moves_depth_by_slope_and_units() {
    let _c = setup(32, 32);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    // Window z falls 1/128 per pixel in x (the ortho view flips z). The bottom edge
    // runs through row 0's centres: an outline exactly on y = 0 would fall in row −1.
    let tri = || {
        glBegin(GL_TRIANGLES);
        glVertex3f(0.0, 0.5, 0.0);
        glVertex3f(32.0, 0.5, 0.5);
        glVertex3f(0.0, 32.5, 0.25);
        glEnd();
    };
    clear();
    tri();
    let base = depth_at(4, 4) as i64;
    for (factor, units, want) in [
        (0.0, 1.0, 2),
        (0.0, -1.0, -2),
        (1.0, 0.0, 131072),
        (2.0, 3.0, 262150),
    ] {
        glPolygonOffset(factor, units);
        glEnable(GL_POLYGON_OFFSET_FILL);
        clear();
        tri();
        assert_eq!(depth_at(4, 4) as i64 - base, want, "{factor} {units}");
        // Offset for FILL does not apply in LINE mode unless enabled there.
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        clear();
        tri();
        let line = depth_at(4, 0) as i64;
        glEnable(GL_POLYGON_OFFSET_LINE);
        clear();
        tri();
        assert_eq!(depth_at(4, 0) as i64 - line, want, "line {factor} {units}");
        glDisable(GL_POLYGON_OFFSET_LINE);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn line_mode_stipple_restarts_per_polygon_and_runs_on_around_it() {
    let mut c = setup(32, 32);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_LINE_STIPPLE);
    // 3 on, 1 off.
    glLineStipple(1, 0x7777);
    let on = |s: i32| s % 4 != 3;
    quad(2.5, 2.5, 12.5, 10.5);
    let mut want: Vec<(i32, i32)> = Vec::new();
    // Bottom edge: fragments 0..9 at x = 2..11; the right edge goes on with 10..17.
    want.extend((0..10).filter(|&s| on(s)).map(|s| (2 + s, 2)));
    want.extend((0..8).filter(|&s| on(10 + s)).map(|s| (12, 2 + s)));
    let got: Vec<(i32, i32)> = lit(&mut c)
        .into_iter()
        .filter(|&(x, y)| y == 2 || (x == 12 && y < 10))
        .collect();
    want.sort_by_key(|p| (p.1, p.0));
    assert_eq!(got, want);
    // A second polygon starts the count again.
    clear();
    quad(2.5, 2.5, 12.5, 10.5);
    quad(2.5, 20.5, 12.5, 28.5);
    let rows: Vec<Vec<i32>> = [2, 20]
        .iter()
        .map(|&y| {
            lit(&mut c)
                .into_iter()
                .filter(|p| p.1 == y)
                .map(|p| p.0)
                .collect()
        })
        .collect();
    assert_eq!(rows[0], rows[1]);
}

#[test]
fn offset_applies_to_points_of_point_mode_polygons() {
    let _c = setup(32, 32);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    let tri = || {
        // At window depth 0, where the depth buffer holds the offset exactly.
        glBegin(GL_TRIANGLES);
        glVertex3f(4.5, 4.5, 1.0);
        glVertex3f(28.5, 4.5, 1.0);
        glVertex3f(4.5, 28.5, 1.0);
        glEnd();
    };
    clear();
    tri();
    let base = depth_at(4, 4) as i64;
    glPolygonOffset(0.0, 8.0);
    glEnable(GL_POLYGON_OFFSET_FILL);
    clear();
    tri();
    assert_eq!(
        depth_at(4, 4) as i64,
        base,
        "FILL offset is not POINT offset"
    );
    glEnable(GL_POLYGON_OFFSET_POINT);
    clear();
    tri();
    assert_eq!(depth_at(4, 4) as i64 - base, 16);
}

#[test]
fn stipple_survives_scissoring_and_smoothing() {
    let mut c = setup(32, 32);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0f0f);
    glLineWidth(3.0);
    let line = || {
        glBegin(GL_LINES);
        glVertex2f(30.5, 15.5);
        glVertex2f(0.5, 15.5);
        glEnd();
    };
    line();
    let full: Vec<(i32, i32)> = lit(&mut c).into_iter().filter(|p| p.0 >= 10).collect();
    clear();
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 0, 32, 32);
    line();
    glDisable(GL_SCISSOR_TEST);
    assert_eq!(lit(&mut c), full);
    // A smooth stippled line drops whole pieces of its length.
    clear();
    glLineWidth(1.0);
    glEnable(GL_LINE_SMOOTH);
    glBegin(GL_LINES);
    glVertex2f(0.0, 5.5);
    glVertex2f(32.0, 5.5);
    glEnd();
    let row: Vec<i32> = lit(&mut c).into_iter().map(|p| p.0).collect();
    let want: Vec<i32> = (0..32).filter(|x| (x / 8) % 2 == 0).collect();
    assert_eq!(row, want);
}

#[test]
fn attribute_groups_save_point_line_polygon_and_stipple_state() {
    let _c = Ctx::new(8, 8);
    glPushAttrib(GL_POINT_BIT | GL_LINE_BIT | GL_POLYGON_BIT | GL_POLYGON_STIPPLE_BIT);
    glPointSize(4.0);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0);
    glEnable(GL_POINT_SMOOTH);
    glLineWidth(3.0);
    glLineStipple(3, 0x0f0f);
    glEnable(GL_LINE_STIPPLE);
    glPolygonMode(GL_BACK, GL_POINT);
    glPolygonOffset(1.0, 2.0);
    glEnable(GL_POLYGON_OFFSET_LINE);
    unsafe { glPolygonStipple([0x55u8; 128].as_ptr()) };
    glPopAttrib();
    assert_eq!(float(GL_POINT_SIZE), vec![1.0]);
    assert_eq!(float(GL_POINT_SIZE_MIN), vec![0.0]);
    assert_eq!(glIsEnabled(GL_POINT_SMOOTH), 0);
    assert_eq!(float(GL_LINE_WIDTH), vec![1.0]);
    assert_eq!(integer(GL_LINE_STIPPLE_REPEAT), vec![1]);
    assert_eq!(glIsEnabled(GL_LINE_STIPPLE), 0);
    assert_eq!(
        integer(GL_POLYGON_MODE),
        vec![GL_FILL as i32, GL_FILL as i32]
    );
    assert_eq!(float(GL_POLYGON_OFFSET_UNITS), vec![0.0]);
    assert_eq!(glIsEnabled(GL_POLYGON_OFFSET_LINE), 0);
    let mut back = [0u8; 128];
    unsafe { glGetPolygonStipple(back.as_mut_ptr()) };
    assert_eq!(back, [0xff; 128]);
    assert_eq!(error(), GL_NO_ERROR);
}

/// A full-window quad with four vertex colours: red, green, blue, white.
fn colour_quad() {
    glBegin(GL_QUADS);
    glColor3f(1.0, 0.0, 0.0);
    glVertex2f(-1.0, -1.0);
    glColor3f(0.0, 1.0, 0.0);
    glVertex2f(1.0, -1.0);
    glColor3f(0.0, 0.0, 1.0);
    glVertex2f(1.0, 1.0);
    glColor3f(1.0, 1.0, 1.0);
    glVertex2f(-1.0, 1.0);
    glEnd();
}

#[test]
fn separate_quads_split_where_llvmpipe_splits_them() {
    let mut c = Ctx::new(64, 64);
    // Unclipped: along v0–v2, so (40, 20) mixes red, green and blue only (Mesa
    // llvmpipe reads 94 80 82 there).
    colour_quad();
    let p = c.pixel(40, 20);
    assert!(p[0].abs_diff(94) <= 1 && p[1].abs_diff(80) <= 1 && p[2].abs_diff(82) <= 1);
    // Cut by a clip plane: llvmpipe's clipping pipeline splits along v1–v3 (94 243 82).
    let plane = [1.0f64, 0.0, 0.0, 0.9];
    unsafe { glClipPlane(GL_CLIP_PLANE0, plane.as_ptr()) };
    glEnable(GL_CLIP_PLANE0);
    colour_quad();
    let p = c.pixel(40, 20);
    assert!(p[1].abs_diff(243) <= 1, "{p:?}");
    glDisable(GL_CLIP_PLANE0);
    // Flat: the whole quad takes v3's colour (table 2.12), on either diagonal.
    glShadeModel(GL_FLAT);
    colour_quad();
    assert_eq!(&c.pixel(40, 20)[..3], &[255, 255, 255]);
    assert_eq!(&c.pixel(20, 40)[..3], &[255, 255, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn flat_lines_take_the_provoking_secondary_colour() {
    let mut c = Ctx::new(64, 64);
    glShadeModel(GL_FLAT);
    glEnable(GL_COLOR_SUM);
    glBegin(GL_LINES);
    glColor3f(0.2, 0.0, 0.0);
    glSecondaryColor3f(0.0, 0.8, 0.0);
    glVertex2f(-1.0, 0.01);
    glColor3f(0.0, 0.0, 0.4);
    glSecondaryColor3f(0.0, 0.0, 0.2);
    glVertex2f(1.0, 0.01);
    glEnd();
    // Both colours of the second vertex along the whole line: 0.4 + 0.2 blue (Mesa
    // llvmpipe and softpipe read 0 0 153 at both ends).
    assert_eq!(c.pixel(5, 32), [0, 0, 153, 255]);
    assert_eq!(c.pixel(58, 32), [0, 0, 153, 255]);
    assert_eq!(error(), GL_NO_ERROR);
}

#[test]
fn quads_reach_feedback_as_mesa_cuts_them() {
    use softgl::ffi::select::*;
    let _c = Ctx::new(64, 64);
    let mut fb = [0f32; 64];
    glFeedbackBuffer(64, GL_2D, fb.as_mut_ptr());
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_QUADS);
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        glVertex2f(x, y);
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (x, y) in [(-0.5, -0.5), (0.5, -0.5), (-0.5, 0.5), (0.5, 0.5)] {
        glVertex2f(x, y);
    }
    glEnd();
    let n = glRenderMode(GL_RENDER);
    // Mesa llvmpipe and softpipe write exactly this: a quad as v0 v1 v3, v1 v2 v3
    // (feedback takes their primitive pipeline), a strip's quad as v2 v0 v3, v0 v1 v3.
    let p = GL_POLYGON_TOKEN as f32;
    #[rustfmt::skip]
    let want = [
        p, 3.0, 0.0, 0.0, 64.0, 0.0, 0.0, 64.0,
        p, 3.0, 64.0, 0.0, 64.0, 64.0, 0.0, 64.0,
        p, 3.0, 16.0, 48.0, 16.0, 16.0, 48.0, 48.0,
        p, 3.0, 16.0, 16.0, 48.0, 16.0, 48.0, 48.0,
    ];
    assert_eq!(&fb[..n as usize], &want[..]);
}

#[test]
fn polygons_and_clipped_triangles_reach_feedback_in_mesas_order() {
    use softgl::ffi::select::*;
    let _c = Ctx::new(64, 64);
    let mut fb = [0f32; 64];
    glFeedbackBuffer(64, GL_2D, fb.as_mut_ptr());
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POLYGON);
    for (x, y) in [
        (-1.0, -1.0),
        (1.0, -1.0),
        (1.0, 0.0),
        (0.0, 1.0),
        (-1.0, 0.0),
    ] {
        glVertex2f(x, y);
    }
    glEnd();
    // v1 lies outside x = 1: the first triangle v0 v1 v3 is cut into a quadrilateral.
    glBegin(GL_QUADS);
    for (x, y) in [(-1.0, -1.0), (1.5, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        glVertex2f(x, y);
    }
    glEnd();
    let n = glRenderMode(GL_RENDER);
    // Mesa llvmpipe writes exactly this: a polygon as v1 v2 v0, v2 v3 v0, v3 v4 v0,
    // and a clipped triangle as a fan with its first vertex last.
    let p = GL_POLYGON_TOKEN as f32;
    #[rustfmt::skip]
    let want = [
        p, 3.0, 64.0, 0.0, 64.0, 32.0, 0.0, 0.0,
        p, 3.0, 64.0, 32.0, 32.0, 64.0, 0.0, 0.0,
        p, 3.0, 32.0, 64.0, 0.0, 32.0, 0.0, 0.0,
        p, 3.0, 64.0, 0.0, 64.0, 12.8, 0.0, 0.0,
        p, 3.0, 64.0, 12.8, 0.0, 64.0, 0.0, 0.0,
    ];
    let got = &fb[..(n as usize).min(want.len())];
    assert!(
        got.iter().zip(&want).all(|(a, b)| (a - b).abs() < 1e-4),
        "{got:?}"
    );
    assert_eq!(got.len(), want.len());
}

/// A depth-only pass (colour writes masked: the rasterizer's depth-only path) writes
/// the depths the colour path computes: a second pass over the same triangles with
/// GL_EQUAL draws every pixel the first covered, under perspective, polygon offset
/// and a GL_GEQUAL first pass into a buffer cleared to 0 (reversed depth, as MuJoCo).
#[test]
fn a_depth_only_pass_writes_the_colour_paths_depths() {
    let (w, h) = (150, 110);
    for (clear_depth, first, offset) in [(1.0, GL_LESS, false), (0.0, GL_GEQUAL, true)] {
        let mut c = Ctx::new(w, h);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1.0, 1.0, -0.8, 0.8, 1.0, 30.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glRotatef(35.0, 1.0, 0.3, 0.0);
        glTranslatef(0.2, -0.3, -6.0);
        glClearColor(0.0, 0.0, 0.0, 0.0);
        glClearDepth(clear_depth);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        if offset {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.5, 4.0);
        }
        // Overlapping fans of thin and large triangles, steep in depth.
        let scene = || {
            for k in 0..5 {
                glBegin(GL_TRIANGLE_FAN);
                glVertex3f(0.3 * k as f32 - 0.6, 0.1 * k as f32, 0.5 * k as f32);
                for i in 0..=24 {
                    let a = i as f32 * 0.26 + k as f32;
                    let r = 1.0 + 2.0 * ((i * 7 + k) % 5) as f32 / 5.0;
                    glVertex3f(r * a.cos(), r * a.sin(), -1.5 * a.sin() + k as f32 * 0.3);
                }
                glEnd();
            }
        };
        glDepthFunc(first);
        glColorMask(0, 0, 0, 0);
        scene();
        glColorMask(1, 1, 1, 1);
        glDepthMask(0);
        glDepthFunc(GL_EQUAL);
        glColor3f(1.0, 1.0, 1.0);
        scene();
        let drawn = lit(&mut c).len();
        // What one pass with the first test draws: the same pixels.
        glDepthMask(1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDepthFunc(first);
        scene();
        let covered = lit(&mut c).len();
        assert!(covered > 3000, "{covered} pixels");
        assert_eq!(drawn, covered, "clear {clear_depth}, first {first:#x}");
        glDisable(GL_POLYGON_OFFSET_FILL);
        glDisable(GL_DEPTH_TEST);
    }
}
