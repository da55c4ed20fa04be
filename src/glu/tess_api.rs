//! The C face of the tessellator (GLU 1.3 §5): the tessellation object, its state
//! machine and callbacks. The geometry is [`super::tess::tessellate`]; this file holds
//! the contours as they arrive and turns the result into callback calls.

use std::ffi::c_void;
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::tess::{self, Output};
use super::{GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_OUT_OF_MEMORY, GluFuncPtr};
use crate::gl::*;

pub const GLU_TESS_BEGIN: GLenum = 100100;
pub const GLU_TESS_VERTEX: GLenum = 100101;
pub const GLU_TESS_END: GLenum = 100102;
pub const GLU_TESS_ERROR: GLenum = 100103;
pub const GLU_TESS_EDGE_FLAG: GLenum = 100104;
pub const GLU_TESS_COMBINE: GLenum = 100105;
pub const GLU_TESS_BEGIN_DATA: GLenum = 100106;
pub const GLU_TESS_VERTEX_DATA: GLenum = 100107;
pub const GLU_TESS_END_DATA: GLenum = 100108;
pub const GLU_TESS_ERROR_DATA: GLenum = 100109;
pub const GLU_TESS_EDGE_FLAG_DATA: GLenum = 100110;
pub const GLU_TESS_COMBINE_DATA: GLenum = 100111;
pub const GLU_TESS_WINDING_RULE: GLenum = 100140;
pub const GLU_TESS_BOUNDARY_ONLY: GLenum = 100141;
pub const GLU_TESS_TOLERANCE: GLenum = 100142;
pub const GLU_TESS_MISSING_BEGIN_POLYGON: GLenum = 100151;
pub const GLU_TESS_MISSING_BEGIN_CONTOUR: GLenum = 100152;
pub const GLU_TESS_MISSING_END_POLYGON: GLenum = 100153;
pub const GLU_TESS_MISSING_END_CONTOUR: GLenum = 100154;
pub const GLU_TESS_COORD_TOO_LARGE: GLenum = 100155;
pub const GLU_TESS_NEED_COMBINE_CALLBACK: GLenum = 100156;
pub const GLU_TESS_MAX_COORD: f64 = 1.0e150;

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum State {
    Dormant,
    InPolygon,
    InContour,
}

type Raw = unsafe extern "C" fn();

/// The registered callbacks, as the C function pointers they were given.
#[derive(Clone, Copy, Default)]
struct Callbacks {
    begin: Option<Raw>,
    begin_data: Option<Raw>,
    vertex: Option<Raw>,
    vertex_data: Option<Raw>,
    end: Option<Raw>,
    end_data: Option<Raw>,
    error: Option<Raw>,
    error_data: Option<Raw>,
    edge_flag: Option<Raw>,
    edge_flag_data: Option<Raw>,
    combine: Option<Raw>,
    combine_data: Option<Raw>,
}

/// A tessellation object (`GLUtesselator *`).
pub struct GLUtesselator {
    state: State,
    contours: Vec<Vec<([f64; 3], *mut c_void)>>,
    rule: GLenum,
    boundary_only: bool,
    tolerance: f64,
    normal: [f64; 3],
    cb: Callbacks,
    polygon_data: *mut c_void,
}

impl GLUtesselator {
    fn new() -> Self {
        GLUtesselator {
            state: State::Dormant,
            contours: Vec::new(),
            rule: tess::GLU_TESS_WINDING_ODD,
            boundary_only: false,
            tolerance: 0.0,
            normal: [0.0; 3],
            cb: Callbacks::default(),
            polygon_data: std::ptr::null_mut(),
        }
    }

    // The callback calls. Each casts the registered pointer back to the signature its
    // slot has in the GLU API (the application cast it to _GLUfuncptr to register it).
    // The *_DATA variant wins when both are registered, as in libGLU.

    fn error(&self, code: GLenum) {
        let pd = self.polygon_data;
        if let Some(f) = self.cb.error_data {
            // SAFETY: GLU_TESS_ERROR_DATA callbacks are void (GLenum, void *).
            unsafe {
                std::mem::transmute::<Raw, unsafe extern "C" fn(GLenum, *mut c_void)>(f)(code, pd)
            }
        } else if let Some(f) = self.cb.error {
            // SAFETY: GLU_TESS_ERROR callbacks are void (GLenum).
            unsafe { std::mem::transmute::<Raw, unsafe extern "C" fn(GLenum)>(f)(code) }
        }
    }

    fn begin(&self, mode: GLenum) {
        let pd = self.polygon_data;
        if let Some(f) = self.cb.begin_data {
            // SAFETY: GLU_TESS_BEGIN_DATA callbacks are void (GLenum, void *).
            unsafe {
                std::mem::transmute::<Raw, unsafe extern "C" fn(GLenum, *mut c_void)>(f)(mode, pd)
            }
        } else if let Some(f) = self.cb.begin {
            // SAFETY: GLU_TESS_BEGIN callbacks are void (GLenum).
            unsafe { std::mem::transmute::<Raw, unsafe extern "C" fn(GLenum)>(f)(mode) }
        }
    }

    fn vertex(&self, data: *mut c_void) {
        let pd = self.polygon_data;
        if let Some(f) = self.cb.vertex_data {
            // SAFETY: GLU_TESS_VERTEX_DATA callbacks are void (void *, void *).
            unsafe {
                std::mem::transmute::<Raw, unsafe extern "C" fn(*mut c_void, *mut c_void)>(f)(
                    data, pd,
                )
            }
        } else if let Some(f) = self.cb.vertex {
            // SAFETY: GLU_TESS_VERTEX callbacks are void (void *).
            unsafe { std::mem::transmute::<Raw, unsafe extern "C" fn(*mut c_void)>(f)(data) }
        }
    }

    fn end(&self) {
        let pd = self.polygon_data;
        if let Some(f) = self.cb.end_data {
            // SAFETY: GLU_TESS_END_DATA callbacks are void (void *).
            unsafe { std::mem::transmute::<Raw, unsafe extern "C" fn(*mut c_void)>(f)(pd) }
        } else if let Some(f) = self.cb.end {
            // SAFETY: GLU_TESS_END callbacks are void (void).
            unsafe { f() }
        }
    }

    fn has_edge_flag(&self) -> bool {
        self.cb.edge_flag.is_some() || self.cb.edge_flag_data.is_some()
    }

    fn edge_flag(&self, flag: bool) {
        let (pd, flag) = (self.polygon_data, flag as GLboolean);
        if let Some(f) = self.cb.edge_flag_data {
            // SAFETY: GLU_TESS_EDGE_FLAG_DATA callbacks are void (GLboolean, void *).
            unsafe {
                std::mem::transmute::<Raw, unsafe extern "C" fn(GLboolean, *mut c_void)>(f)(
                    flag, pd,
                )
            }
        } else if let Some(f) = self.cb.edge_flag {
            // SAFETY: GLU_TESS_EDGE_FLAG callbacks are void (GLboolean).
            unsafe { std::mem::transmute::<Raw, unsafe extern "C" fn(GLboolean)>(f)(flag) }
        }
    }

    /// The application's data for a new vertex, or NULL if it has no combine callback
    /// (or the callback made none).
    fn combine(&self, v: &tess::NewVertex, data: [*mut c_void; 4]) -> *mut c_void {
        let coords = v.coords;
        let weights = v.weights;
        let mut out: *mut c_void = std::ptr::null_mut();
        type Combine =
            unsafe extern "C" fn(*const f64, *const *mut c_void, *const f32, *mut *mut c_void);
        type CombineData = unsafe extern "C" fn(
            *const f64,
            *const *mut c_void,
            *const f32,
            *mut *mut c_void,
            *mut c_void,
        );
        if let Some(f) = self.cb.combine_data {
            // SAFETY: GLU_TESS_COMBINE_DATA callbacks take (GLdouble[3], void *[4],
            // GLfloat[4], void **, void *); the arrays live across the call.
            unsafe {
                std::mem::transmute::<Raw, CombineData>(f)(
                    coords.as_ptr(),
                    data.as_ptr(),
                    weights.as_ptr(),
                    &mut out,
                    self.polygon_data,
                )
            }
        } else if let Some(f) = self.cb.combine {
            // SAFETY: GLU_TESS_COMBINE callbacks take (GLdouble[3], void *[4],
            // GLfloat[4], void **); the arrays live across the call.
            unsafe {
                std::mem::transmute::<Raw, Combine>(f)(
                    coords.as_ptr(),
                    data.as_ptr(),
                    weights.as_ptr(),
                    &mut out,
                )
            }
        }
        out
    }

    /// libGLU's state recovery: report each missing call and make it (leaving a
    /// polygon just drops it).
    fn goto_state(&mut self, want: State) {
        while self.state != want {
            if self.state < want {
                match self.state {
                    State::Dormant => {
                        self.error(GLU_TESS_MISSING_BEGIN_POLYGON);
                        self.begin_polygon(std::ptr::null_mut());
                    }
                    _ => {
                        self.error(GLU_TESS_MISSING_BEGIN_CONTOUR);
                        self.begin_contour();
                    }
                }
            } else {
                match self.state {
                    State::InContour => {
                        self.error(GLU_TESS_MISSING_END_CONTOUR);
                        self.end_contour();
                    }
                    _ => {
                        self.error(GLU_TESS_MISSING_END_POLYGON);
                        self.contours.clear();
                        self.state = State::Dormant;
                    }
                }
            }
        }
    }

    fn begin_polygon(&mut self, data: *mut c_void) {
        self.goto_state(State::Dormant);
        self.state = State::InPolygon;
        self.polygon_data = data;
        self.contours.clear();
    }

    fn begin_contour(&mut self) {
        self.goto_state(State::InPolygon);
        self.state = State::InContour;
        self.contours.push(Vec::new());
    }

    fn vertex_in(&mut self, mut coords: [f64; 3], data: *mut c_void) {
        self.goto_state(State::InContour);
        let mut too_large = false;
        for c in &mut coords {
            if *c < -GLU_TESS_MAX_COORD {
                *c = -GLU_TESS_MAX_COORD;
                too_large = true;
            }
            if *c > GLU_TESS_MAX_COORD {
                *c = GLU_TESS_MAX_COORD;
                too_large = true;
            }
        }
        if too_large {
            self.error(GLU_TESS_COORD_TOO_LARGE);
        }
        if let Some(c) = self.contours.last_mut() {
            c.push((coords, data));
        }
    }

    fn end_contour(&mut self) {
        self.goto_state(State::InContour);
        self.state = State::InPolygon;
    }

    fn end_polygon(&mut self) {
        self.goto_state(State::InPolygon);
        self.state = State::Dormant;
        let contours = std::mem::take(&mut self.contours);
        let geometry: Vec<Vec<[f64; 3]>> = contours
            .iter()
            .map(|c| c.iter().map(|v| v.0).collect())
            .collect();
        let mut data: Vec<*mut c_void> = contours.iter().flatten().map(|v| v.1).collect();
        let out: Output = tess::tessellate(&geometry, self.normal, self.rule, self.boundary_only);
        for v in &out.new_vertices {
            let sources = v
                .sources
                .map(|s| s.map_or(std::ptr::null_mut(), |k| data[k]));
            let d = self.combine(v, sources);
            if d.is_null() {
                self.error(GLU_TESS_NEED_COMBINE_CALLBACK);
                return;
            }
            data.push(d);
        }
        if self.boundary_only {
            for c in &out.contours {
                self.begin(GL_LINE_LOOP);
                for &v in c {
                    self.vertex(data[v]);
                }
                self.end();
            }
            return;
        }
        if out.triangles.is_empty() {
            return;
        }
        let flags = self.has_edge_flag();
        let mut state = None;
        self.begin(GL_TRIANGLES);
        for (t, f) in out.triangles.iter().zip(&out.edge_flags) {
            for k in 0..3 {
                if flags && state != Some(f[k]) {
                    state = Some(f[k]);
                    self.edge_flag(f[k]);
                }
                self.vertex(data[t[k]]);
            }
        }
        self.end();
    }
}

/// Runs `f` on the tessellator behind `t` (nothing for NULL); a panic inside is
/// reported as GLU_OUT_OF_MEMORY through the error callback instead of unwinding.
///
/// # Safety
/// `t` is NULL or a live tessellator from gluNewTess, not used elsewhere meanwhile.
unsafe fn with_tess(t: *mut GLUtesselator, f: impl FnOnce(&mut GLUtesselator)) {
    // SAFETY: the caller's promise.
    let Some(t) = (unsafe { t.as_mut() }) else {
        return;
    };
    if catch_unwind(AssertUnwindSafe(|| f(&mut *t))).is_err() {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            t.state = State::Dormant;
            t.contours.clear();
            t.error(GLU_OUT_OF_MEMORY);
        }));
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNewTess() -> *mut GLUtesselator {
    catch_unwind(|| Box::into_raw(Box::new(GLUtesselator::new()))).unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `t` is NULL or a tessellator from gluNewTess, deleted once.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluDeleteTess(t: *mut GLUtesselator) {
    if t.is_null() {
        return;
    }
    // SAFETY: the caller's promise; a polygon in progress is reported and dropped.
    unsafe { with_tess(t, |t| t.goto_state(State::Dormant)) };
    // SAFETY: `t` came from Box::into_raw in gluNewTess and is deleted once.
    let _ = catch_unwind(AssertUnwindSafe(|| drop(unsafe { Box::from_raw(t) })));
}

/// # Safety
/// `t` is NULL or a live tessellator.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessBeginPolygon(t: *mut GLUtesselator, data: *mut c_void) {
    // SAFETY: the caller's promise.
    unsafe { with_tess(t, |t| t.begin_polygon(data)) }
}

/// # Safety
/// `t` is NULL or a live tessellator.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessBeginContour(t: *mut GLUtesselator) {
    // SAFETY: the caller's promise.
    unsafe { with_tess(t, |t| t.begin_contour()) }
}

/// # Safety
/// `t` is NULL or a live tessellator; `coords` is NULL or 3 readable doubles.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessVertex(
    t: *mut GLUtesselator,
    coords: *const GLdouble,
    data: *mut c_void,
) {
    if coords.is_null() {
        // SAFETY: the caller's promise.
        unsafe { with_tess(t, |t| t.error(GLU_INVALID_VALUE)) };
        return;
    }
    // SAFETY: `coords` points to 3 doubles (the GLU contract), read now.
    let c = unsafe { std::ptr::read_unaligned(coords as *const [f64; 3]) };
    // SAFETY: the caller's promise.
    unsafe { with_tess(t, |t| t.vertex_in(c, data)) }
}

/// # Safety
/// `t` is NULL or a live tessellator.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessEndContour(t: *mut GLUtesselator) {
    // SAFETY: the caller's promise.
    unsafe { with_tess(t, |t| t.end_contour()) }
}

/// # Safety
/// `t` is NULL or a live tessellator; the registered callbacks have the signatures
/// their slots name.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessEndPolygon(t: *mut GLUtesselator) {
    // SAFETY: the caller's promise.
    unsafe { with_tess(t, |t| t.end_polygon()) }
}

/// # Safety
/// `t` is NULL or a live tessellator; `f` is NULL or a function of the signature the
/// slot `which` names, cast to _GLUfuncptr.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessCallback(t: *mut GLUtesselator, which: GLenum, f: GluFuncPtr) {
    // SAFETY: the caller's promise.
    unsafe {
        with_tess(t, |t| {
            let slot = match which {
                GLU_TESS_BEGIN => &mut t.cb.begin,
                GLU_TESS_BEGIN_DATA => &mut t.cb.begin_data,
                GLU_TESS_VERTEX => &mut t.cb.vertex,
                GLU_TESS_VERTEX_DATA => &mut t.cb.vertex_data,
                GLU_TESS_END => &mut t.cb.end,
                GLU_TESS_END_DATA => &mut t.cb.end_data,
                GLU_TESS_ERROR => &mut t.cb.error,
                GLU_TESS_ERROR_DATA => &mut t.cb.error_data,
                GLU_TESS_EDGE_FLAG => &mut t.cb.edge_flag,
                GLU_TESS_EDGE_FLAG_DATA => &mut t.cb.edge_flag_data,
                GLU_TESS_COMBINE => &mut t.cb.combine,
                GLU_TESS_COMBINE_DATA => &mut t.cb.combine_data,
                _ => {
                    t.error(GLU_INVALID_ENUM);
                    return;
                }
            };
            *slot = f;
        })
    }
}

/// # Safety
/// `t` is NULL or a live tessellator.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessProperty(t: *mut GLUtesselator, which: GLenum, value: GLdouble) {
    // SAFETY: the caller's promise.
    unsafe {
        with_tess(t, |t| match which {
            GLU_TESS_TOLERANCE => {
                if (0.0..=1.0).contains(&value) {
                    t.tolerance = value;
                } else {
                    t.error(GLU_INVALID_VALUE);
                }
            }
            GLU_TESS_WINDING_RULE => {
                let rule = value as GLenum;
                let ok = rule as f64 == value
                    && (tess::GLU_TESS_WINDING_ODD..=tess::GLU_TESS_WINDING_ABS_GEQ_TWO)
                        .contains(&rule);
                if ok {
                    t.rule = rule;
                } else {
                    t.error(GLU_INVALID_VALUE);
                }
            }
            GLU_TESS_BOUNDARY_ONLY => t.boundary_only = value != 0.0,
            _ => t.error(GLU_INVALID_ENUM),
        })
    }
}

/// # Safety
/// `t` is NULL or a live tessellator; `value` is NULL or a writable double.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluGetTessProperty(
    t: *mut GLUtesselator,
    which: GLenum,
    value: *mut GLdouble,
) {
    // SAFETY: the caller's promise.
    unsafe {
        with_tess(t, |t| {
            let v = match which {
                GLU_TESS_TOLERANCE => t.tolerance,
                GLU_TESS_WINDING_RULE => t.rule as f64,
                GLU_TESS_BOUNDARY_ONLY => t.boundary_only as u8 as f64,
                _ => {
                    t.error(GLU_INVALID_ENUM);
                    0.0
                }
            };
            if !value.is_null() {
                // SAFETY: non-NULL `value` is writable (the caller's promise).
                value.write_unaligned(v);
            }
        })
    }
}

/// # Safety
/// `t` is NULL or a live tessellator.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluTessNormal(
    t: *mut GLUtesselator,
    x: GLdouble,
    y: GLdouble,
    z: GLdouble,
) {
    // SAFETY: the caller's promise.
    unsafe { with_tess(t, |t| t.normal = [x, y, z]) }
}

/// GLU 1.1's polygon interface: a polygon with its first contour begun.
///
/// # Safety
/// `t` is NULL or a live tessellator.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBeginPolygon(t: *mut GLUtesselator) {
    // SAFETY: the caller's promise.
    unsafe {
        with_tess(t, |t| {
            t.begin_polygon(std::ptr::null_mut());
            t.begin_contour();
        })
    }
}

/// Ends the current contour and begins the next (the type is ignored, as in libGLU).
///
/// # Safety
/// `t` is NULL or a live tessellator.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluNextContour(t: *mut GLUtesselator, _type: GLenum) {
    // SAFETY: the caller's promise.
    unsafe {
        with_tess(t, |t| {
            t.end_contour();
            t.begin_contour();
        })
    }
}

/// # Safety
/// `t` is NULL or a live tessellator; its callbacks have their slots' signatures.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluEndPolygon(t: *mut GLUtesselator) {
    // SAFETY: the caller's promise.
    unsafe {
        with_tess(t, |t| {
            t.end_contour();
            t.end_polygon();
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;

    #[derive(Debug, Clone, PartialEq)]
    enum Ev {
        Begin(GLenum),
        Vertex(usize),
        End,
        Error(GLenum),
        Flag(bool),
        Combine([usize; 4]),
    }

    thread_local! {
        static LOG: RefCell<Vec<Ev>> = const { RefCell::new(Vec::new()) };
        static PD: RefCell<usize> = const { RefCell::new(0) };
    }
    fn push(e: Ev) {
        LOG.with(|l| l.borrow_mut().push(e));
    }
    fn take() -> Vec<Ev> {
        LOG.with(|l| std::mem::take(&mut *l.borrow_mut()))
    }

    unsafe extern "C" fn begin(m: GLenum) {
        push(Ev::Begin(m));
    }
    unsafe extern "C" fn vertex(d: *mut c_void) {
        push(Ev::Vertex(d as usize));
    }
    unsafe extern "C" fn end() {
        push(Ev::End);
    }
    unsafe extern "C" fn error(e: GLenum) {
        push(Ev::Error(e));
    }
    unsafe extern "C" fn flag(f: GLboolean) {
        push(Ev::Flag(f != 0));
    }
    unsafe extern "C" fn vertex_data(d: *mut c_void, pd: *mut c_void) {
        PD.with(|p| *p.borrow_mut() = pd as usize);
        push(Ev::Vertex(d as usize));
    }
    /// Combine: new vertex "data" is 1000 + the sum of the source ids.
    unsafe extern "C" fn combine(
        c: *const f64,
        d: *const *mut c_void,
        w: *const f32,
        out: *mut *mut c_void,
    ) {
        // SAFETY: the tessellator passes 3 doubles, 4 pointers, 4 floats, 1 out slot.
        unsafe {
            let src = std::ptr::read(d as *const [*mut c_void; 4]).map(|p| p as usize);
            let w = std::ptr::read(w as *const [f32; 4]);
            assert!((w.iter().sum::<f32>() - 1.0).abs() < 1e-6);
            assert!(
                std::ptr::read(c as *const [f64; 3])
                    .iter()
                    .all(|v| v.is_finite())
            );
            push(Ev::Combine(src));
            *out = (1000 + src.iter().sum::<usize>()) as *mut c_void;
        }
    }

    fn raw<T>(f: T) -> GluFuncPtr {
        assert_eq!(std::mem::size_of::<T>(), std::mem::size_of::<Raw>());
        // SAFETY: test-only: `f` is an extern "C" fn pointer, cast as C programs do.
        Some(unsafe { std::mem::transmute_copy::<T, Raw>(&f) })
    }

    fn setup(t: *mut GLUtesselator) {
        // SAFETY: `t` is live; each callback has its slot's signature.
        unsafe {
            gluTessCallback(
                t,
                GLU_TESS_BEGIN,
                raw(begin as unsafe extern "C" fn(GLenum)),
            );
            gluTessCallback(
                t,
                GLU_TESS_VERTEX,
                raw(vertex as unsafe extern "C" fn(*mut c_void)),
            );
            gluTessCallback(t, GLU_TESS_END, raw(end as unsafe extern "C" fn()));
            gluTessCallback(
                t,
                GLU_TESS_ERROR,
                raw(error as unsafe extern "C" fn(GLenum)),
            );
        }
    }

    /// Feeds contours of 2-D points; vertex data is the running index + 1.
    fn polygon(t: *mut GLUtesselator, contours: &[&[[f64; 2]]]) {
        let mut id = 1usize;
        // SAFETY: `t` is live; coordinates are read during each call.
        unsafe {
            gluTessBeginPolygon(t, 77 as *mut c_void);
            for c in contours {
                gluTessBeginContour(t);
                for p in *c {
                    let v = [p[0], p[1], 0.0];
                    gluTessVertex(t, v.as_ptr(), id as *mut c_void);
                    id += 1;
                }
                gluTessEndContour(t);
            }
            gluTessEndPolygon(t);
        }
    }

    const SQUARE: [[f64; 2]; 4] = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];

    #[test]
    fn square_gives_two_triangles_of_its_vertices() {
        let t = gluNewTess();
        setup(t);
        polygon(t, &[&SQUARE]);
        let log = take();
        assert_eq!(log.first(), Some(&Ev::Begin(GL_TRIANGLES)));
        assert_eq!(log.last(), Some(&Ev::End));
        let vs: Vec<usize> = log
            .iter()
            .filter_map(|e| {
                if let Ev::Vertex(v) = e {
                    Some(*v)
                } else {
                    None
                }
            })
            .collect();
        assert_eq!(vs.len(), 6);
        assert!(vs.iter().all(|v| (1..=4).contains(v)));
        // SAFETY: live, deleted once.
        unsafe { gluDeleteTess(t) };
    }

    #[test]
    fn data_callbacks_win_and_get_the_polygon_data() {
        let t = gluNewTess();
        setup(t);
        // SAFETY: live tessellator, matching signature.
        unsafe {
            gluTessCallback(
                t,
                GLU_TESS_VERTEX_DATA,
                raw(vertex_data as unsafe extern "C" fn(*mut c_void, *mut c_void)),
            )
        };
        PD.with(|p| *p.borrow_mut() = 0);
        polygon(t, &[&SQUARE]);
        assert_eq!(PD.with(|p| *p.borrow()), 77);
        assert_eq!(take().len(), 8);
        // SAFETY: live, deleted once.
        unsafe { gluDeleteTess(t) };
    }

    #[test]
    fn crossing_needs_combine_then_uses_it() {
        let bowtie: [[f64; 2]; 4] = [[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]];
        let t = gluNewTess();
        setup(t);
        polygon(t, &[&bowtie]);
        assert_eq!(take(), vec![Ev::Error(GLU_TESS_NEED_COMBINE_CALLBACK)]);
        // SAFETY: live tessellator, matching signature.
        unsafe {
            type C =
                unsafe extern "C" fn(*const f64, *const *mut c_void, *const f32, *mut *mut c_void);
            gluTessCallback(t, GLU_TESS_COMBINE, raw(combine as C));
        }
        polygon(t, &[&bowtie]);
        let log = take();
        assert_eq!(log[0], Ev::Combine([1, 2, 3, 4]));
        let vs: Vec<usize> = log
            .iter()
            .filter_map(|e| {
                if let Ev::Vertex(v) = e {
                    Some(*v)
                } else {
                    None
                }
            })
            .collect();
        assert_eq!(vs.len(), 6);
        assert_eq!(vs.iter().filter(|&&v| v == 1010).count(), 2);
        // SAFETY: live, deleted once.
        unsafe { gluDeleteTess(t) };
    }

    #[test]
    fn edge_flags_and_boundary_only() {
        let t = gluNewTess();
        setup(t);
        // SAFETY: live tessellator, matching signature.
        unsafe {
            gluTessCallback(
                t,
                GLU_TESS_EDGE_FLAG,
                raw(flag as unsafe extern "C" fn(GLboolean)),
            )
        };
        polygon(t, &[&SQUARE]);
        let log = take();
        assert!(matches!(log[1], Ev::Flag(_)));
        assert!(log.contains(&Ev::Flag(false)) && log.contains(&Ev::Flag(true)));
        // SAFETY: live tessellator.
        unsafe { gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, 1.0) };
        let hole: [[f64; 2]; 4] = [[0.25, 0.25], [0.25, 0.75], [0.75, 0.75], [0.75, 0.25]];
        polygon(t, &[&SQUARE, &hole]);
        let log = take();
        assert_eq!(
            log.iter()
                .filter(|e| **e == Ev::Begin(GL_LINE_LOOP))
                .count(),
            2
        );
        assert_eq!(log.iter().filter(|e| matches!(e, Ev::Vertex(_))).count(), 8);
        // SAFETY: live, deleted once.
        unsafe { gluDeleteTess(t) };
    }

    #[test]
    fn properties_and_their_errors() {
        let t = gluNewTess();
        setup(t);
        let mut v = -1.0;
        // SAFETY: live tessellator; `v` is a writable double.
        unsafe {
            gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &mut v);
            assert_eq!(v, tess::GLU_TESS_WINDING_ODD as f64);
            gluTessProperty(
                t,
                GLU_TESS_WINDING_RULE,
                tess::GLU_TESS_WINDING_POSITIVE as f64,
            );
            gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &mut v);
            assert_eq!(v, tess::GLU_TESS_WINDING_POSITIVE as f64);
            gluTessProperty(t, GLU_TESS_WINDING_RULE, 5.0);
            gluTessProperty(t, GLU_TESS_WINDING_RULE, 100130.5);
            gluTessProperty(t, GLU_TESS_TOLERANCE, 2.0);
            gluTessProperty(t, 42, 0.0);
            gluGetTessProperty(t, 42, &mut v);
            assert_eq!(v, 0.0);
            gluTessProperty(t, GLU_TESS_TOLERANCE, 0.5);
            gluGetTessProperty(t, GLU_TESS_TOLERANCE, &mut v);
            assert_eq!(v, 0.5);
            gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY, &mut v);
            assert_eq!(v, 0.0);
            gluTessCallback(t, 3, None);
        }
        assert_eq!(
            take(),
            vec![
                Ev::Error(GLU_INVALID_VALUE),
                Ev::Error(GLU_INVALID_VALUE),
                Ev::Error(GLU_INVALID_VALUE),
                Ev::Error(GLU_INVALID_ENUM),
                Ev::Error(GLU_INVALID_ENUM),
                Ev::Error(GLU_INVALID_ENUM),
            ]
        );
        // POSITIVE rule: a clockwise square is not drawn; seen along −z it is.
        let cw: Vec<[f64; 2]> = SQUARE.iter().rev().copied().collect();
        // SAFETY: live tessellator.
        unsafe { gluTessNormal(t, 0.0, 0.0, 1.0) };
        polygon(t, &[&cw]);
        assert!(take().is_empty());
        // SAFETY: live tessellator.
        unsafe { gluTessNormal(t, 0.0, 0.0, -1.0) };
        polygon(t, &[&cw]);
        assert_eq!(take().len(), 8);
        // SAFETY: live, deleted once.
        unsafe { gluDeleteTess(t) };
    }

    #[test]
    fn missing_calls_are_reported_and_recovered() {
        let t = gluNewTess();
        setup(t);
        let v = [0.0, 0.0, 0.0];
        // SAFETY: live tessellator; `v` is 3 doubles.
        unsafe {
            gluTessVertex(t, v.as_ptr(), std::ptr::null_mut());
            assert_eq!(
                take(),
                vec![
                    Ev::Error(GLU_TESS_MISSING_BEGIN_POLYGON),
                    Ev::Error(GLU_TESS_MISSING_BEGIN_CONTOUR)
                ]
            );
            gluTessEndPolygon(t);
            assert_eq!(take(), vec![Ev::Error(GLU_TESS_MISSING_END_CONTOUR)]);
            gluTessBeginPolygon(t, std::ptr::null_mut());
            gluTessBeginPolygon(t, std::ptr::null_mut());
            assert_eq!(take(), vec![Ev::Error(GLU_TESS_MISSING_END_POLYGON)]);
            let big = [2.0e150, 0.0, 0.0];
            gluTessBeginContour(t);
            gluTessVertex(t, big.as_ptr(), std::ptr::null_mut());
            gluTessVertex(t, std::ptr::null(), std::ptr::null_mut());
            assert_eq!(
                take(),
                vec![
                    Ev::Error(GLU_TESS_COORD_TOO_LARGE),
                    Ev::Error(GLU_INVALID_VALUE)
                ]
            );
            gluDeleteTess(t);
            assert_eq!(
                take(),
                vec![
                    Ev::Error(GLU_TESS_MISSING_END_CONTOUR),
                    Ev::Error(GLU_TESS_MISSING_END_POLYGON)
                ]
            );
            // NULL objects are ignored.
            gluTessBeginPolygon(std::ptr::null_mut(), std::ptr::null_mut());
            gluTessVertex(std::ptr::null_mut(), v.as_ptr(), std::ptr::null_mut());
            gluDeleteTess(std::ptr::null_mut());
        }
    }

    #[test]
    fn obsolete_polygon_interface_makes_holes() {
        let t = gluNewTess();
        setup(t);
        let outer = [
            [0.0, 0.0, 0.0],
            [4.0, 0.0, 0.0],
            [4.0, 4.0, 0.0],
            [0.0, 4.0, 0.0],
        ];
        let inner = [
            [1.0, 1.0, 0.0],
            [1.0, 3.0, 0.0],
            [3.0, 3.0, 0.0],
            [3.0, 1.0, 0.0],
        ];
        // SAFETY: live tessellator; coordinates are read during each call.
        unsafe {
            gluBeginPolygon(t);
            for (k, p) in outer.iter().enumerate() {
                gluTessVertex(t, p.as_ptr(), (k + 1) as *mut c_void);
            }
            gluNextContour(t, 100125);
            for (k, p) in inner.iter().enumerate() {
                gluTessVertex(t, p.as_ptr(), (k + 5) as *mut c_void);
            }
            gluEndPolygon(t);
            gluDeleteTess(t);
        }
        let log = take();
        // An annulus of 8 vertices: 8 triangles.
        assert_eq!(
            log.iter().filter(|e| matches!(e, Ev::Vertex(_))).count(),
            24
        );
        assert!(!log.iter().any(|e| matches!(e, Ev::Error(_))));
    }
}
