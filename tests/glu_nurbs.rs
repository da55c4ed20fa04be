//! GLU NURBS (GLU 1.3 §7): evaluation against exact Bezier/rational forms, the
//! GLU_NURBS_TESSELLATOR callbacks and their counts under GLU_DOMAIN_DISTANCE,
//! trimming, renderer output and the error callback.

mod common;

use std::cell::RefCell;
use std::ffi::c_void;

use common::ctx::Ctx;
use softgl::ffi::immediate::*;
use softgl::ffi::*;
use softgl::gl::*;
use softgl::glu::nurbs::*;
use softgl::glu::nurbs_api::*;
use softgl::glu::{GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_NURBS_ERROR1};

#[derive(Default)]
struct Log {
    prims: Vec<(GLenum, Vec<[f32; 3]>)>,
    normals: usize,
    colors: Vec<[f32; 4]>,
    errors: Vec<GLenum>,
    data: Vec<usize>,
}

thread_local! {
    static LOG: RefCell<Log> = RefCell::new(Log::default());
}

extern "C" fn on_begin(mode: GLenum) {
    LOG.with(|l| l.borrow_mut().prims.push((mode, Vec::new())));
}
extern "C" fn on_vertex(v: *mut GLfloat) {
    // SAFETY: the vertex callback gets 3 floats.
    let p = unsafe { [*v, *v.add(1), *v.add(2)] };
    LOG.with(|l| l.borrow_mut().prims.last_mut().unwrap().1.push(p));
}
extern "C" fn on_normal(_: *mut GLfloat) {
    LOG.with(|l| l.borrow_mut().normals += 1);
}
extern "C" fn on_color(c: *mut GLfloat) {
    // SAFETY: the color callback gets 4 floats.
    let c = unsafe { [*c, *c.add(1), *c.add(2), *c.add(3)] };
    LOG.with(|l| l.borrow_mut().colors.push(c));
}
extern "C" fn on_end() {}
extern "C" fn on_begin_data(mode: GLenum, d: *mut c_void) {
    on_begin(mode);
    LOG.with(|l| l.borrow_mut().data.push(d as usize));
}
extern "C" fn on_error(e: GLenum) {
    LOG.with(|l| l.borrow_mut().errors.push(e));
}

fn take() -> Log {
    LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
}

fn raw<T>(f: T) -> Option<unsafe extern "C" fn()> {
    // SAFETY: every `f` here is an extern "C" fn pointer of the callback's type; GLU
    // takes them cast to _GLUfuncptr.
    Some(unsafe { std::mem::transmute_copy::<T, unsafe extern "C" fn()>(&f) })
}

/// A NURBS object in tessellator mode with every logging callback and DOMAIN_DISTANCE
/// sampling at `u` × `v` steps per unit.
fn tessellator(u: f32, v: f32) -> *mut GLUnurbs {
    let n = gluNewNurbsRenderer();
    gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR as f32);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_DOMAIN_DISTANCE as f32);
    gluNurbsProperty(n, GLU_U_STEP, u);
    gluNurbsProperty(n, GLU_V_STEP, v);
    gluNurbsCallback(n, GLU_NURBS_BEGIN, raw(on_begin as extern "C" fn(GLenum)));
    gluNurbsCallback(
        n,
        GLU_NURBS_VERTEX,
        raw(on_vertex as extern "C" fn(*mut GLfloat)),
    );
    gluNurbsCallback(
        n,
        GLU_NURBS_NORMAL,
        raw(on_normal as extern "C" fn(*mut GLfloat)),
    );
    gluNurbsCallback(
        n,
        GLU_NURBS_COLOR,
        raw(on_color as extern "C" fn(*mut GLfloat)),
    );
    gluNurbsCallback(n, GLU_NURBS_END, raw(on_end as extern "C" fn()));
    gluNurbsCallback(n, GLU_NURBS_ERROR, raw(on_error as extern "C" fn(GLenum)));
    take();
    n
}

const BEZ3: [f32; 8] = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];

fn bernstein3(t: f64) -> [f64; 4] {
    let s = 1.0 - t;
    [s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t]
}

#[test]
fn cubic_curve_matches_bezier() {
    let n = tessellator(8.0, 8.0);
    let mut ctl: [[f32; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [1.0, 3.0, 0.5],
        [3.0, -1.0, 1.0],
        [4.0, 2.0, -2.0],
    ];
    let mut knots = BEZ3;
    gluBeginCurve(n);
    // SAFETY: 8 knots and 4 points 3 floats apart.
    unsafe {
        gluNurbsCurve(
            n,
            8,
            knots.as_mut_ptr(),
            3,
            ctl[0].as_mut_ptr(),
            4,
            GL_MAP1_VERTEX_3,
        )
    };
    gluEndCurve(n);
    let log = take();
    assert!(log.errors.is_empty(), "{:?}", log.errors);
    assert_eq!(log.prims.len(), 1);
    assert_eq!(log.prims[0].0, GL_LINE_STRIP);
    let pts = &log.prims[0].1;
    assert_eq!(pts.len(), 9, "8 steps per unit over [0, 1]");
    for (k, p) in pts.iter().enumerate() {
        let b = bernstein3(k as f64 / 8.0);
        for c in 0..3 {
            let exact: f64 = (0..4).map(|i| b[i] * f64::from(ctl[i][c])).sum();
            assert!(
                (f64::from(p[c]) - exact).abs() < 1e-5,
                "u={k}/8 c={c}: {p:?} vs {exact}"
            );
        }
    }
    assert_eq!(
        log.normals, 0,
        "a curve without a normal map gives no normals"
    );
    // SAFETY: from gluNewNurbsRenderer.
    unsafe { gluDeleteNurbsRenderer(n) };
}

#[test]
fn rational_quarter_circle_stays_on_circle() {
    let n = tessellator(10.0, 10.0);
    let w = std::f32::consts::FRAC_1_SQRT_2;
    // Quadratic rational Bezier: (1,0), (1,1) weight 1/√2, (0,1).
    let mut ctl = [1.0, 0.0, 0.0, 1.0, w, w, 0.0, w, 0.0, 1.0, 0.0, 1.0];
    let mut knots = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
    gluBeginCurve(n);
    // SAFETY: 6 knots and 3 points 4 floats apart.
    unsafe {
        gluNurbsCurve(
            n,
            6,
            knots.as_mut_ptr(),
            4,
            ctl.as_mut_ptr(),
            3,
            GL_MAP1_VERTEX_4,
        )
    };
    gluEndCurve(n);
    let log = take();
    let pts = &log.prims[0].1;
    assert_eq!(pts.len(), 11);
    for p in pts {
        let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
        assert!((r - 1.0).abs() < 1e-5, "{p:?} off the unit circle");
    }
}

/// A bicubic patch over [0,1]² (heights from a fixed pattern) with a colour map.
fn bicubic(n: *mut GLUnurbs) {
    let mut ctl = [[[0.0f32; 3]; 4]; 4];
    for (i, row) in ctl.iter_mut().enumerate() {
        for (j, p) in row.iter_mut().enumerate() {
            *p = [i as f32, j as f32, ((i * 3 + j) % 4) as f32 * 0.5];
        }
    }
    let mut col = [[[0.5f32, 0.25, 1.0, 1.0]; 4]; 4];
    let mut knots = BEZ3;
    let mut knots2 = BEZ3;
    // SAFETY: 8 knots each way; 4×4 points, s stride 12 (vertex) / 16 (colour).
    unsafe {
        gluNurbsSurface(
            n,
            8,
            knots.as_mut_ptr(),
            8,
            knots2.as_mut_ptr(),
            12,
            3,
            ctl[0][0].as_mut_ptr(),
            4,
            4,
            GL_MAP2_VERTEX_3,
        );
        gluNurbsSurface(
            n,
            8,
            knots.as_mut_ptr(),
            8,
            knots2.as_mut_ptr(),
            16,
            4,
            col[0][0].as_mut_ptr(),
            4,
            4,
            GL_MAP2_COLOR_4,
        );
    }
}

#[test]
fn surface_domain_distance_counts() {
    let n = tessellator(4.0, 5.0);
    gluBeginSurface(n);
    bicubic(n);
    gluEndSurface(n);
    let log = take();
    assert!(log.errors.is_empty(), "{:?}", log.errors);
    // 4 u steps × 5 v steps: 5 strips of 2·(4 + 1) vertices.
    assert_eq!(log.prims.len(), 5);
    for (mode, v) in &log.prims {
        assert_eq!(*mode, GL_TRIANGLE_STRIP);
        assert_eq!(v.len(), 10);
    }
    assert_eq!(log.normals, 50, "tessellator mode computes surface normals");
    assert_eq!(log.colors.len(), 50);
    assert!(
        log.colors
            .iter()
            .all(|c| (c[0] - 0.5).abs() < 1e-6 && (c[2] - 1.0).abs() < 1e-6)
    );
    // The corners interpolate the corner control points.
    let all: Vec<[f32; 3]> = log.prims.iter().flat_map(|p| p.1.clone()).collect();
    assert!(all.contains(&[0.0, 0.0, 0.0]) && all.contains(&[3.0, 3.0, 0.0]));
}

#[test]
fn data_callbacks_get_user_data() {
    let n = tessellator(2.0, 2.0);
    gluNurbsCallback(
        n,
        GLU_NURBS_BEGIN_DATA,
        raw(on_begin_data as extern "C" fn(GLenum, *mut c_void)),
    );
    gluNurbsCallbackData(n, 0x1234 as *mut c_void);
    gluBeginSurface(n);
    bicubic(n);
    gluEndSurface(n);
    let log = take();
    assert_eq!(
        log.data,
        vec![0x1234, 0x1234],
        "the _DATA form wins, with the user data"
    );
}

/// Total (u, v) area of the triangles of a planar surface whose position is (u, v, 0).
fn area(log: &Log) -> f64 {
    let tri = |a: [f32; 3], b: [f32; 3], c: [f32; 3]| {
        f64::from((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0
    };
    let mut total = 0.0;
    for (mode, v) in &log.prims {
        match *mode {
            GL_TRIANGLES => v.chunks(3).for_each(|t| total += tri(t[0], t[1], t[2])),
            GL_TRIANGLE_STRIP => {
                for k in 0..v.len() - 2 {
                    let s = tri(v[k], v[k + 1], v[k + 2]);
                    total += if k % 2 == 0 { s } else { -s };
                }
            }
            m => panic!("unexpected primitive {m:#x}"),
        }
    }
    total
}

fn plane(n: *mut GLUnurbs) {
    let mut ctl = [
        0.0f32, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0,
    ];
    let mut k = [0.0f32, 0.0, 1.0, 1.0];
    let mut k2 = k;
    // SAFETY: 4 knots each way (order 2), 2×2 points.
    unsafe {
        gluNurbsSurface(
            n,
            4,
            k.as_mut_ptr(),
            4,
            k2.as_mut_ptr(),
            6,
            3,
            ctl.as_mut_ptr(),
            2,
            2,
            GL_MAP2_VERTEX_3,
        )
    };
}

#[test]
fn trimmed_hole_is_left_out() {
    let n = tessellator(10.0, 10.0);
    let mut edge = [0.0f32, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.0, 0.0];
    // A clockwise diamond hole (area 0.08), partly along no grid line.
    let mut hole = [0.5f32, 0.3, 0.3, 0.5, 0.5, 0.7, 0.7, 0.5, 0.5, 0.3];
    gluBeginSurface(n);
    plane(n);
    gluBeginTrim(n);
    // SAFETY: 5 points 2 floats apart.
    unsafe { gluPwlCurve(n, 5, edge.as_mut_ptr(), 2, GLU_MAP1_TRIM_2) };
    gluEndTrim(n);
    gluBeginTrim(n);
    // SAFETY: as above.
    unsafe { gluPwlCurve(n, 5, hole.as_mut_ptr(), 2, GLU_MAP1_TRIM_2) };
    gluEndTrim(n);
    gluEndSurface(n);
    let log = take();
    assert!(log.errors.is_empty(), "{:?}", log.errors);
    let a = area(&log);
    assert!((a - 0.92).abs() < 1e-5, "area {a}");
    let inside_hole = |p: [f32; 3]| (p[0] - 0.5).abs() + (p[1] - 0.5).abs() < 0.2 - 1e-4;
    for (_, v) in &log.prims {
        assert!(
            !v.iter().any(|&p| inside_hole(p)),
            "a vertex inside the hole"
        );
    }
}

#[test]
fn nurbs_trim_curve_and_unconnected_loop() {
    let n = tessellator(16.0, 16.0);
    // The lower half of the domain (counter-clockwise), its top edge a cubic bulging
    // upwards with x(t) = t.
    let mut pwl = [0.0f32, 0.5, 0.0, 0.0, 1.0, 0.0, 1.0, 0.5];
    let (a, b) = (2.0 / 3.0, 1.0 / 3.0);
    let mut curve = [1.0f32, 0.5, a, 0.8, b, 0.8, 0.0, 0.5];
    let mut knots = BEZ3;
    gluBeginSurface(n);
    plane(n);
    gluBeginTrim(n);
    // SAFETY: 4 points each, 2 floats apart; 8 knots.
    unsafe {
        gluPwlCurve(n, 4, pwl.as_mut_ptr(), 2, GLU_MAP1_TRIM_2);
        gluNurbsCurve(
            n,
            8,
            knots.as_mut_ptr(),
            2,
            curve.as_mut_ptr(),
            4,
            GLU_MAP1_TRIM_2,
        );
    }
    gluEndTrim(n);
    gluEndSurface(n);
    let log = take();
    assert!(log.errors.is_empty(), "{:?}", log.errors);
    // With x(t) linear, ∫ y dx is the mean of y's Bernstein coefficients (each basis
    // function integrates to 1/4): (0.5 + 0.8 + 0.8 + 0.5) / 4 = 0.65.
    let a = area(&log);
    assert!((a - 0.65).abs() < 2e-3, "area {a}");
    // A loop that does not close is error 31 and draws nothing.
    gluBeginSurface(n);
    plane(n);
    gluBeginTrim(n);
    // SAFETY: 3 points of `pwl`.
    unsafe { gluPwlCurve(n, 3, pwl.as_mut_ptr(), 2, GLU_MAP1_TRIM_2) };
    gluEndTrim(n);
    gluEndSurface(n);
    let log = take();
    assert_eq!(log.errors, vec![GLU_NURBS_ERROR1 + 30]);
    assert!(log.prims.is_empty());
}

#[test]
fn errors_reach_the_error_callback() {
    let n = tessellator(4.0, 4.0);
    let mut ctl = [0.0f32; 3 * 30];
    let mut knots = [0.0f32; 60];
    let e = |k: u32| GLU_NURBS_ERROR1 + k - 1;
    let mut curve = |nk: i32, knots: &mut [f32], stride: i32, order: i32, ty: GLenum| {
        gluBeginCurve(n);
        // SAFETY: the arrays are larger than any count used here.
        unsafe {
            gluNurbsCurve(
                n,
                nk,
                knots.as_mut_ptr(),
                stride,
                ctl.as_mut_ptr(),
                order,
                ty,
            )
        };
        gluEndCurve(n);
        take().errors
    };
    let mut k = BEZ3;
    assert_eq!(curve(8, &mut k, 3, 0, GL_MAP1_VERTEX_3)[0], e(1), "order 0");
    assert_eq!(
        curve(60, &mut knots, 3, 25, GL_MAP1_VERTEX_3)[0],
        e(1),
        "order 25 > 24"
    );
    assert_eq!(
        curve(6, &mut k, 3, 4, GL_MAP1_VERTEX_3)[0],
        e(2),
        "too few knots"
    );
    let mut dec = [0.0f32, 0.0, 0.0, 0.0, 1.0, 0.5, 1.0, 1.0];
    assert_eq!(
        curve(8, &mut dec, 3, 4, GL_MAP1_VERTEX_3)[0],
        e(4),
        "decreasing"
    );
    let mut empty = [0.0f32; 8];
    assert_eq!(
        curve(8, &mut empty, 3, 4, GL_MAP1_VERTEX_3)[0],
        e(3),
        "empty range"
    );
    assert_eq!(
        curve(8, &mut k, 2, 4, GL_MAP1_VERTEX_3)[0],
        e(34),
        "stride < 3"
    );
    assert_eq!(curve(8, &mut k, 3, 4, 0x1234)[0], e(35), "unknown type");
    assert_eq!(
        curve(8, &mut k, 4, 4, GL_MAP1_COLOR_4),
        vec![e(8)],
        "no vertex map"
    );
    // SAFETY: NULL arrays are rejected before use.
    unsafe {
        gluBeginCurve(n);
        gluNurbsCurve(
            n,
            8,
            std::ptr::null_mut(),
            3,
            std::ptr::null_mut(),
            4,
            GL_MAP1_VERTEX_3,
        );
    }
    gluEndCurve(n);
    assert_eq!(take().errors[0], e(36));
    // Nesting.
    gluEndCurve(n);
    assert_eq!(take().errors, vec![e(7)]);
    gluBeginCurve(n);
    gluBeginSurface(n);
    gluEndCurve(n);
    assert_eq!(take().errors[0], e(6), "surface inside a curve");
    gluBeginTrim(n);
    assert_eq!(take().errors, vec![e(15)], "trim outside a surface");
    gluEndSurface(n);
    assert_eq!(take().errors, vec![e(13)]);
    gluBeginSurface(n);
    gluBeginTrim(n);
    gluEndSurface(n);
    assert_eq!(take().errors, vec![e(12)], "surface ended inside a trim");
    // Properties.
    gluNurbsProperty(n, 0x1234, 1.0);
    gluNurbsProperty(n, GLU_DISPLAY_MODE, 7.0);
    gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, -1.0);
    gluNurbsCallback(n, 0x1234, None);
    assert_eq!(
        take().errors,
        vec![
            GLU_INVALID_ENUM,
            GLU_INVALID_VALUE,
            GLU_INVALID_VALUE,
            GLU_INVALID_ENUM
        ]
    );
    // SAFETY: from gluNewNurbsRenderer.
    unsafe { gluDeleteNurbsRenderer(n) };
}

#[test]
fn properties_defaults_and_null_object() {
    let n = gluNewNurbsRenderer();
    let get = |p: GLenum| {
        let mut v = -1.0f32;
        // SAFETY: `v` is a writable float.
        unsafe { gluGetNurbsProperty(n, p, &mut v) };
        v
    };
    assert_eq!(get(GLU_SAMPLING_TOLERANCE), 50.0);
    assert_eq!(get(GLU_PARAMETRIC_TOLERANCE), 0.5);
    assert_eq!(get(GLU_U_STEP), 100.0);
    assert_eq!(get(GLU_DISPLAY_MODE), GLU_FILL as f32);
    assert_eq!(get(GLU_SAMPLING_METHOD), GLU_PATH_LENGTH as f32);
    assert_eq!(get(GLU_NURBS_MODE), GLU_NURBS_RENDERER as f32);
    assert_eq!(get(GLU_AUTO_LOAD_MATRIX), 1.0);
    assert_eq!(get(GLU_CULLING), 0.0);
    gluNurbsProperty(n, GLU_SAMPLING_METHOD, GLU_OBJECT_PARAMETRIC_ERROR as f32);
    assert_eq!(get(GLU_SAMPLING_METHOD), GLU_OBJECT_PARAMETRIC_ERROR as f32);
    // SAFETY: from gluNewNurbsRenderer; then NULL everywhere, which GLU ignores.
    unsafe {
        gluDeleteNurbsRenderer(n);
        let z = std::ptr::null_mut();
        gluBeginSurface(z);
        gluNurbsSurface(
            z,
            8,
            z.cast(),
            8,
            z.cast(),
            3,
            12,
            z.cast(),
            4,
            4,
            GL_MAP2_VERTEX_3,
        );
        gluEndSurface(z);
        gluNurbsProperty(z, GLU_U_STEP, 1.0);
        gluGetNurbsProperty(z, GLU_U_STEP, std::ptr::null_mut());
        gluLoadSamplingMatrices(z, std::ptr::null(), std::ptr::null(), std::ptr::null());
        gluDeleteNurbsRenderer(z);
    }
}

#[test]
fn renderer_draws_trimmed_plane_and_path_length_refines() {
    let mut c = Ctx::new(64, 64);
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    glColor3f(1.0, 1.0, 1.0);
    let n = gluNewNurbsRenderer();
    gluNurbsCallback(n, GLU_NURBS_ERROR, raw(on_error as extern "C" fn(GLenum)));
    take();
    let mut edge = [0.0f32, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.0, 0.0];
    let mut hole = [
        0.25f32, 0.25, 0.25, 0.75, 0.75, 0.75, 0.75, 0.25, 0.25, 0.25,
    ];
    gluBeginSurface(n);
    plane(n);
    gluBeginTrim(n);
    // SAFETY: 5 points 2 floats apart each.
    unsafe { gluPwlCurve(n, 5, edge.as_mut_ptr(), 2, GLU_MAP1_TRIM_2) };
    gluEndTrim(n);
    gluBeginTrim(n);
    // SAFETY: as above.
    unsafe { gluPwlCurve(n, 5, hole.as_mut_ptr(), 2, GLU_MAP1_TRIM_2) };
    gluEndTrim(n);
    gluEndSurface(n);
    assert!(take().errors.is_empty());
    assert_eq!(c.pixel(5, 5)[0], 255, "kept part drawn");
    assert_eq!(c.pixel(58, 40)[0], 255);
    assert_eq!(c.pixel(32, 32)[0], 0, "the hole stays clear");
    assert_eq!(c.pixel(20, 40)[0], 0);

    // PATH_LENGTH: a curve 64 px long at a 4 px tolerance takes more steps than at 32.
    let count = |tol: f32| {
        gluNurbsProperty(n, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR as f32);
        gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, tol);
        gluNurbsCallback(n, GLU_NURBS_BEGIN, raw(on_begin as extern "C" fn(GLenum)));
        gluNurbsCallback(
            n,
            GLU_NURBS_VERTEX,
            raw(on_vertex as extern "C" fn(*mut GLfloat)),
        );
        let mut ctl = [
            0.0f32, 0.5, 0.0, 0.3, 0.9, 0.0, 0.6, 0.1, 0.0, 1.0, 0.5, 0.0,
        ];
        let mut k = BEZ3;
        gluBeginCurve(n);
        // SAFETY: 8 knots, 4 points 3 floats apart.
        unsafe {
            gluNurbsCurve(
                n,
                8,
                k.as_mut_ptr(),
                3,
                ctl.as_mut_ptr(),
                4,
                GL_MAP1_VERTEX_3,
            )
        };
        gluEndCurve(n);
        take().prims[0].1.len()
    };
    let (fine, coarse) = (count(4.0), count(32.0));
    assert!(
        fine > 2 * coarse && coarse >= 2,
        "fine {fine} coarse {coarse}"
    );
    // SAFETY: from gluNewNurbsRenderer.
    unsafe { gluDeleteNurbsRenderer(n) };
}

#[test]
fn culling_discards_surfaces_outside_the_view() {
    let n = tessellator(2.0, 2.0);
    let ident = [
        1.0f32, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];
    let vp = [0, 0, 100, 100];
    gluNurbsProperty(n, GLU_AUTO_LOAD_MATRIX, 0.0);
    // SAFETY: 16, 16 and 4 values.
    unsafe { gluLoadSamplingMatrices(n, ident.as_ptr(), ident.as_ptr(), vp.as_ptr()) };
    gluNurbsProperty(n, GLU_CULLING, 1.0);
    let draw = |dx: f32| {
        let mut ctl = [
            dx,
            0.0,
            0.0,
            dx,
            0.5,
            0.0,
            dx + 0.5,
            0.0,
            0.0,
            dx + 0.5,
            0.5,
            0.0,
        ];
        let mut k = [0.0f32, 0.0, 1.0, 1.0];
        let mut k2 = k;
        gluBeginSurface(n);
        // SAFETY: 4 knots each way, 2×2 points.
        unsafe {
            gluNurbsSurface(
                n,
                4,
                k.as_mut_ptr(),
                4,
                k2.as_mut_ptr(),
                6,
                3,
                ctl.as_mut_ptr(),
                2,
                2,
                GL_MAP2_VERTEX_3,
            )
        };
        gluEndSurface(n);
        take().prims.len()
    };
    assert_eq!(draw(0.0), 2, "inside the clip volume: drawn");
    assert_eq!(draw(3.0), 0, "all control points beyond x = w: culled");
    gluNurbsProperty(n, GLU_CULLING, 0.0);
    assert_eq!(draw(3.0), 2);
}
