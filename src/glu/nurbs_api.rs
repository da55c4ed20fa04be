//! The C face of the NURBS renderer (GLU 1.3 §7): the NURBS object, its Begin/End
//! state machine, properties and callbacks. The geometry is [`super::nurbs`]; this
//! file copies the application's arrays in, checks them (errors go to the GLU_ERROR
//! callback as GLU_NURBS_ERRORn) and sends the result to the GL or the callbacks.

use std::ffi::c_void;

use super::nurbs::{
    self, Curve, CurveJob, Kind, Props, Sink, Surface, SurfaceJob, Vertex, View, err,
};
use super::{GLU_INVALID_ENUM, GLU_INVALID_VALUE, GLU_NURBS_ERROR1, GluFuncPtr, guard};
use crate::gl::*;

pub const GLU_NURBS_ERROR: GLenum = 100103;
pub const GLU_NURBS_BEGIN: GLenum = 100164;
pub const GLU_NURBS_VERTEX: GLenum = 100165;
pub const GLU_NURBS_NORMAL: GLenum = 100166;
pub const GLU_NURBS_COLOR: GLenum = 100167;
pub const GLU_NURBS_TEXTURE_COORD: GLenum = 100168;
pub const GLU_NURBS_END: GLenum = 100169;
pub const GLU_NURBS_BEGIN_DATA: GLenum = 100170;
pub const GLU_NURBS_VERTEX_DATA: GLenum = 100171;
pub const GLU_NURBS_NORMAL_DATA: GLenum = 100172;
pub const GLU_NURBS_COLOR_DATA: GLenum = 100173;
pub const GLU_NURBS_TEXTURE_COORD_DATA: GLenum = 100174;
pub const GLU_NURBS_END_DATA: GLenum = 100175;

unsafe extern "C" {
    fn glBegin(mode: GLenum);
    fn glEnd();
    fn glVertex3fv(v: *const GLfloat);
    fn glNormal3fv(v: *const GLfloat);
    fn glColor4fv(v: *const GLfloat);
    fn glTexCoord4fv(v: *const GLfloat);
    fn glIndexf(c: GLfloat);
    fn glIsEnabled(cap: GLenum) -> GLboolean;
    fn glGetDoublev(pname: GLenum, out: *mut GLdouble);
    fn glGetIntegerv(pname: GLenum, out: *mut GLint);
}

type Raw = unsafe extern "C" fn();

/// The registered callbacks (index = which − GLU_NURBS_BEGIN for the primitive ones).
#[derive(Clone, Copy, Default)]
struct Callbacks {
    error: Option<Raw>,
    /// BEGIN, VERTEX, NORMAL, COLOR, TEXTURE_COORD, END, then their _DATA forms.
    prim: [Option<Raw>; 12],
}

#[derive(Default)]
enum State {
    #[default]
    Idle,
    Curve(Vec<Curve>),
    Surface {
        maps: Vec<Surface>,
        /// Closed trim loops, each a list of pieces (pwl or NURBS, in order).
        loops: Vec<Vec<Curve>>,
        /// The loop being built between gluBeginTrim and gluEndTrim.
        trim: Option<Vec<Curve>>,
    },
}

/// A NURBS object (the C handle `GLUnurbs*` points at one).
#[derive(Default)]
pub struct GLUnurbs {
    props: Props,
    /// The matrices gluLoadSamplingMatrices gave (used while AUTO_LOAD_MATRIX is off).
    loaded: Option<View>,
    callbacks: Callbacks,
    user_data: usize,
    state: State,
}

const NURBS_BEGIN: usize = 0;
const NURBS_VERTEX: usize = 1;
const NURBS_NORMAL: usize = 2;
const NURBS_COLOR: usize = 3;
const NURBS_TEXTURE: usize = 4;
const NURBS_END: usize = 5;

impl GLUnurbs {
    fn view(&self) -> View {
        if !self.props.auto_load_matrix
            && let Some(v) = self.loaded
        {
            return v;
        }
        let mut model = [0.0; 16];
        let mut proj = [0.0; 16];
        let mut vp = [0; 4];
        for k in [0, 5, 10, 15] {
            model[k] = 1.0;
            proj[k] = 1.0;
        }
        // SAFETY: the GL writes 16 doubles for the matrix queries and 4 ints for the
        // viewport into arrays of those sizes (nothing without a current context).
        unsafe {
            glGetDoublev(GL_MODELVIEW_MATRIX, model.as_mut_ptr());
            glGetDoublev(GL_PROJECTION_MATRIX, proj.as_mut_ptr());
            glGetIntegerv(GL_VIEWPORT, vp.as_mut_ptr());
        }
        if vp[2] <= 0 || vp[3] <= 0 {
            vp = [0, 0, 1, 1];
        }
        View::new(&model, &proj, vp.map(f64::from))
    }

    fn tessellator(&self) -> bool {
        self.props.mode == nurbs::GLU_NURBS_TESSELLATOR
    }
}

/// The primitive output: the GL in renderer mode, the callbacks in tessellator mode.
struct Out<'a> {
    nurbs: Option<(&'a Callbacks, *mut c_void)>,
}

impl Out<'_> {
    /// Calls primitive callback `k` (its _DATA form if registered, else the plain
    /// one) with the float array `v`.
    fn call_fv(&self, k: usize, v: &mut [f32]) {
        let Some((cb, data)) = self.nurbs else {
            return;
        };
        if let Some(f) = cb.prim[k + 6] {
            // SAFETY: the _DATA vertex/normal/color/texture callbacks take
            // (GLfloat*, void*); `v` outlives the call.
            unsafe {
                std::mem::transmute::<Raw, unsafe extern "C" fn(*mut GLfloat, *mut c_void)>(f)(
                    v.as_mut_ptr(),
                    data,
                )
            }
        } else if let Some(f) = cb.prim[k] {
            // SAFETY: the plain forms take one GLfloat*.
            unsafe {
                std::mem::transmute::<Raw, unsafe extern "C" fn(*mut GLfloat)>(f)(v.as_mut_ptr())
            }
        }
    }
}

impl Sink for Out<'_> {
    fn begin(&mut self, mode: GLenum) {
        let Some((cb, data)) = self.nurbs else {
            // SAFETY: plain value call into the GL.
            unsafe { glBegin(mode) };
            return;
        };
        if let Some(f) = cb.prim[NURBS_BEGIN + 6] {
            // SAFETY: GLU_NURBS_BEGIN_DATA takes (GLenum, void*).
            unsafe {
                std::mem::transmute::<Raw, unsafe extern "C" fn(GLenum, *mut c_void)>(f)(mode, data)
            }
        } else if let Some(f) = cb.prim[NURBS_BEGIN] {
            // SAFETY: GLU_NURBS_BEGIN takes one GLenum.
            unsafe { std::mem::transmute::<Raw, unsafe extern "C" fn(GLenum)>(f)(mode) }
        }
    }

    fn vertex(&mut self, v: &Vertex) {
        if self.nurbs.is_none() {
            // SAFETY: each GL call reads the 3 or 4 floats of a live local array.
            unsafe {
                if let Some(n) = v.normal {
                    glNormal3fv(n.as_ptr());
                }
                if let Some(c) = v.color {
                    glColor4fv(c.as_ptr());
                }
                if let Some((t, _)) = v.tex {
                    glTexCoord4fv(t.as_ptr());
                }
                if let Some(i) = v.index {
                    glIndexf(i);
                }
                glVertex3fv(v.position.as_ptr());
            }
            return;
        }
        if let Some(mut n) = v.normal {
            self.call_fv(NURBS_NORMAL, &mut n);
        }
        if let Some(mut c) = v.color {
            self.call_fv(NURBS_COLOR, &mut c);
        }
        if let Some((mut t, _)) = v.tex {
            self.call_fv(NURBS_TEXTURE, &mut t);
        }
        let mut p = v.position;
        self.call_fv(NURBS_VERTEX, &mut p);
    }

    fn end(&mut self) {
        let Some((cb, data)) = self.nurbs else {
            // SAFETY: plain call into the GL.
            unsafe { glEnd() };
            return;
        };
        if let Some(f) = cb.prim[NURBS_END + 6] {
            // SAFETY: GLU_NURBS_END_DATA takes one void*.
            unsafe { std::mem::transmute::<Raw, unsafe extern "C" fn(*mut c_void)>(f)(data) }
        } else if let Some(f) = cb.prim[NURBS_END] {
            // SAFETY: GLU_NURBS_END takes nothing.
            unsafe { f() }
        }
    }
}

/// An error from a NURBS call: a GLU error code, or SGI's NURBS error number.
enum Error {
    Glu(GLenum),
    Nurbs(u32),
}

impl From<u32> for Error {
    fn from(n: u32) -> Error {
        Error::Nurbs(n)
    }
}

/// Runs `f` on the NURBS object behind `n` (nothing for NULL) and reports its error
/// through the GLU_ERROR callback.
fn with_nurbs(n: *mut GLUnurbs, f: impl FnOnce(&mut GLUnurbs) -> Result<(), Error>) {
    guard((), || {
        // SAFETY: a non-NULL `n` is a pointer gluNewNurbsRenderer returned and the
        // caller has not deleted (the GLU contract); nothing else borrows it now.
        let Some(n) = (unsafe { n.as_mut() }) else {
            return;
        };
        if let Err(e) = f(n)
            && let Some(cb) = n.callbacks.error
        {
            let code = match e {
                Error::Glu(c) => c,
                Error::Nurbs(k) => GLU_NURBS_ERROR1 + k - 1,
            };
            // SAFETY: GLU_ERROR callbacks take the error code.
            unsafe { std::mem::transmute::<Raw, unsafe extern "C" fn(GLenum)>(cb)(code) };
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNewNurbsRenderer() -> *mut GLUnurbs {
    guard(std::ptr::null_mut(), || {
        Box::into_raw(Box::<GLUnurbs>::default())
    })
}

/// # Safety
/// `n` is NULL or a NURBS object from gluNewNurbsRenderer not yet deleted.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluDeleteNurbsRenderer(n: *mut GLUnurbs) {
    guard((), || {
        if !n.is_null() {
            // SAFETY: `n` came from gluNewNurbsRenderer's Box::into_raw, deleted once.
            drop(unsafe { Box::from_raw(n) });
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsProperty(n: *mut GLUnurbs, property: GLenum, value: GLfloat) {
    use nurbs::*;
    with_nurbs(n, |n| {
        let v = f64::from(value);
        let p = &mut n.props;
        let choose = |allowed: &[GLenum], field: &mut GLenum| {
            let e = v as GLenum;
            if v >= 0.0 && allowed.contains(&e) && f64::from(e) == v {
                *field = e;
                Ok(())
            } else {
                Err(Error::Glu(GLU_INVALID_VALUE))
            }
        };
        let positive = |field: &mut f64| {
            if v > 0.0 && v.is_finite() {
                *field = v;
                Ok(())
            } else {
                Err(Error::Glu(GLU_INVALID_VALUE))
            }
        };
        match property {
            GLU_CULLING => p.culling = value != 0.0,
            GLU_AUTO_LOAD_MATRIX => p.auto_load_matrix = value != 0.0,
            GLU_SAMPLING_TOLERANCE => positive(&mut p.sampling_tolerance)?,
            GLU_PARAMETRIC_TOLERANCE => positive(&mut p.parametric_tolerance)?,
            GLU_U_STEP => positive(&mut p.u_step)?,
            GLU_V_STEP => positive(&mut p.v_step)?,
            GLU_DISPLAY_MODE => choose(
                &[GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH],
                &mut p.display_mode,
            )?,
            GLU_SAMPLING_METHOD => choose(
                &[
                    GLU_PATH_LENGTH,
                    GLU_PARAMETRIC_ERROR,
                    GLU_DOMAIN_DISTANCE,
                    GLU_OBJECT_PATH_LENGTH,
                    GLU_OBJECT_PARAMETRIC_ERROR,
                ],
                &mut p.sampling_method,
            )?,
            GLU_NURBS_MODE => choose(&[GLU_NURBS_RENDERER, GLU_NURBS_TESSELLATOR], &mut p.mode)?,
            _ => return Err(Error::Glu(GLU_INVALID_ENUM)),
        }
        Ok(())
    })
}

/// # Safety
/// `value` is NULL or points to a writable GLfloat.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluGetNurbsProperty(
    n: *mut GLUnurbs,
    property: GLenum,
    value: *mut GLfloat,
) {
    use nurbs::*;
    with_nurbs(n, |n| {
        let p = &n.props;
        let b = |x: bool| if x { 1.0 } else { 0.0 };
        let v = match property {
            GLU_CULLING => b(p.culling),
            GLU_AUTO_LOAD_MATRIX => b(p.auto_load_matrix),
            GLU_SAMPLING_TOLERANCE => p.sampling_tolerance,
            GLU_PARAMETRIC_TOLERANCE => p.parametric_tolerance,
            GLU_U_STEP => p.u_step,
            GLU_V_STEP => p.v_step,
            GLU_DISPLAY_MODE => f64::from(p.display_mode),
            GLU_SAMPLING_METHOD => f64::from(p.sampling_method),
            GLU_NURBS_MODE => f64::from(p.mode),
            _ => return Err(Error::Glu(GLU_INVALID_ENUM)),
        };
        // SAFETY: a non-NULL `value` points to a writable GLfloat (the caller's
        // contract).
        if let Some(out) = unsafe { value.as_mut() } {
            *out = v as GLfloat;
        }
        Ok(())
    })
}

/// # Safety
/// Each pointer is NULL or points to 16 (matrices) or 4 (viewport) readable values.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluLoadSamplingMatrices(
    n: *mut GLUnurbs,
    model: *const GLfloat,
    proj: *const GLfloat,
    viewport: *const GLint,
) {
    with_nurbs(n, |n| {
        if model.is_null() || proj.is_null() || viewport.is_null() {
            return Err(err::NULL_POINTER.into());
        }
        // SAFETY: non-NULL, and the caller passes 16, 16 and 4 values.
        let (m, p, v) = unsafe {
            (
                std::slice::from_raw_parts(model, 16),
                std::slice::from_raw_parts(proj, 16),
                std::slice::from_raw_parts(viewport, 4),
            )
        };
        let m: [f64; 16] = std::array::from_fn(|k| f64::from(m[k]));
        let p: [f64; 16] = std::array::from_fn(|k| f64::from(p[k]));
        n.loaded = Some(View::new(&m, &p, std::array::from_fn(|k| f64::from(v[k]))));
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsCallback(n: *mut GLUnurbs, which: GLenum, f: GluFuncPtr) {
    with_nurbs(n, |n| {
        match which {
            GLU_NURBS_ERROR => n.callbacks.error = f,
            GLU_NURBS_BEGIN..=GLU_NURBS_END_DATA => {
                n.callbacks.prim[(which - GLU_NURBS_BEGIN) as usize] = f
            }
            _ => return Err(Error::Glu(GLU_INVALID_ENUM)),
        }
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsCallbackData(n: *mut GLUnurbs, user_data: *mut c_void) {
    with_nurbs(n, |n| {
        n.user_data = user_data as usize;
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNurbsCallbackDataEXT(n: *mut GLUnurbs, user_data: *mut c_void) {
    gluNurbsCallbackData(n, user_data)
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBeginCurve(n: *mut GLUnurbs) {
    with_nurbs(n, |n| match n.state {
        State::Idle => {
            n.state = State::Curve(Vec::new());
            Ok(())
        }
        State::Curve(_) => Err(err::END_CURVE_MUST_FOLLOW.into()),
        State::Surface { .. } => Err(err::END_SURFACE_MUST_FOLLOW.into()),
    })
}

/// Exactly one vertex map, and at most one map of each other kind.
fn check_kinds(kinds: &[Kind]) -> Result<(), Error> {
    let vertex = kinds
        .iter()
        .filter(|k| matches!(k, Kind::Vertex3 | Kind::Vertex4))
        .count();
    let distinct = kinds
        .iter()
        .enumerate()
        .all(|(i, k)| !kinds[..i].contains(k));
    if vertex == 1 && distinct {
        Ok(())
    } else {
        Err(err::GEOMETRIC_DATA.into())
    }
}

fn draw(n: &GLUnurbs, f: impl FnOnce(&Props, &View, &mut dyn Sink, bool)) {
    let view = n.view();
    let data = n.user_data as *mut c_void;
    let mut out = Out {
        nurbs: n.tessellator().then_some((&n.callbacks, data)),
    };
    let outline_polygon = !n.tessellator() && n.props.display_mode == nurbs::GLU_OUTLINE_POLYGON;
    f(&n.props, &view, &mut out, outline_polygon);
}

#[unsafe(no_mangle)]
pub extern "C" fn gluEndCurve(n: *mut GLUnurbs) {
    with_nurbs(n, |n| {
        let State::Curve(maps) = std::mem::take(&mut n.state) else {
            if matches!(n.state, State::Surface { .. }) {
                return Err(err::END_SURFACE_MUST_FOLLOW.into());
            }
            return Err(err::BEGIN_CURVE_MUST_PRECEDE.into());
        };
        check_kinds(&maps.iter().map(|m| m.kind).collect::<Vec<_>>())?;
        let job = CurveJob { maps: &maps };
        let view = n.view();
        if n.props.culling && view.culls(&curve_hull(&maps)) {
            return Ok(());
        }
        draw(n, |props, view, sink, _| job.tessellate(props, view, sink));
        Ok(())
    })
}

fn curve_hull(maps: &[Curve]) -> Vec<[f64; 4]> {
    maps.iter()
        .filter(|m| matches!(m.kind, Kind::Vertex3 | Kind::Vertex4))
        .flat_map(|m| {
            m.ctl.chunks(m.kind.dim()).map(|c| {
                [
                    c[0],
                    c[1],
                    c[2],
                    if m.kind == Kind::Vertex4 { c[3] } else { 1.0 },
                ]
            })
        })
        .collect()
}

/// Copies `count` points of `dim` floats, `stride` apart, into a packed Vec.
///
/// # Safety
/// `p` points to at least (count − 1)·stride + dim readable floats.
unsafe fn copy_points(p: *const GLfloat, count: usize, stride: usize, dim: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(count * dim);
    for i in 0..count {
        for k in 0..dim {
            // SAFETY: within the caller-promised extent.
            out.push(f64::from(unsafe { *p.add(i * stride + k) }));
        }
    }
    out
}

/// Reads and checks a knot vector.
///
/// # Safety
/// `knots` points to `count` readable floats when non-NULL.
unsafe fn read_knots(
    count: GLint,
    knots: *const GLfloat,
    order: GLint,
) -> Result<nurbs::Basis, Error> {
    if count < 0 {
        return Err(err::NEGATIVE_COUNT.into());
    }
    if order < 1 || order as usize > nurbs::MAX_ORDER {
        return Err(err::ORDER.into());
    }
    if knots.is_null() {
        return Err(err::NULL_POINTER.into());
    }
    // SAFETY: non-NULL with `count` floats (the caller's contract).
    let k: Vec<f64> = unsafe { std::slice::from_raw_parts(knots, count as usize) }
        .iter()
        .map(|&x| f64::from(x))
        .collect();
    nurbs::check_knots(&k, order as usize)?;
    Ok(nurbs::Basis {
        knots: k,
        order: order as usize,
    })
}

/// # Safety
/// `knot` holds `nknots` floats and `ctlarray` the (nknots − order) control points
/// `stride` floats apart, as GLU requires.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluNurbsCurve(
    n: *mut GLUnurbs,
    nknots: GLint,
    knot: *mut GLfloat,
    stride: GLint,
    ctlarray: *mut GLfloat,
    order: GLint,
    type_: GLenum,
) {
    with_nurbs(n, |n| {
        let in_trim = matches!(n.state, State::Surface { trim: Some(_), .. });
        let Some(kind) = Kind::from_type(type_, false) else {
            return Err(err::UNKNOWN_TYPE.into());
        };
        let trim_kind = matches!(kind, Kind::Trim2 | Kind::Trim3);
        match (&n.state, in_trim, trim_kind) {
            (State::Curve(_), _, false) | (State::Surface { .. }, true, true) => {}
            (State::Surface { .. }, true, false) => return Err(err::IMPROPER_TRIM_TYPE.into()),
            (State::Curve(_), _, true) => return Err(err::IMPROPER_TRIM_TYPE.into()),
            _ => return Err(err::BEGIN_CURVE_MUST_PRECEDE.into()),
        }
        // SAFETY: `knot` holds `nknots` floats (the caller's contract).
        let basis = unsafe { read_knots(nknots, knot, order) }?;
        let dim = kind.dim();
        if stride < dim as GLint {
            return Err(err::STRIDE.into());
        }
        if ctlarray.is_null() {
            return Err(err::NULL_POINTER.into());
        }
        let count = basis.knots.len() - basis.order;
        // SAFETY: `ctlarray` holds `count` points `stride` apart (the contract).
        let ctl = unsafe { copy_points(ctlarray, count, stride as usize, dim) };
        let curve = Curve { kind, basis, ctl };
        match &mut n.state {
            State::Curve(maps) => maps.push(curve),
            State::Surface { trim: Some(t), .. } => t.push(curve),
            _ => {}
        }
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBeginSurface(n: *mut GLUnurbs) {
    with_nurbs(n, |n| match n.state {
        State::Idle => {
            n.state = State::Surface {
                maps: Vec::new(),
                loops: Vec::new(),
                trim: None,
            };
            Ok(())
        }
        State::Curve(_) => Err(err::END_CURVE_MUST_FOLLOW.into()),
        State::Surface { .. } => Err(err::END_SURFACE_MUST_FOLLOW.into()),
    })
}

/// # Safety
/// The knot arrays hold their counts of floats and `ctlarray` the
/// (sknot_count − sorder)·(tknot_count − torder) control points at the strides given.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluNurbsSurface(
    n: *mut GLUnurbs,
    sknot_count: GLint,
    sknot: *mut GLfloat,
    tknot_count: GLint,
    tknot: *mut GLfloat,
    s_stride: GLint,
    t_stride: GLint,
    ctlarray: *mut GLfloat,
    sorder: GLint,
    torder: GLint,
    type_: GLenum,
) {
    with_nurbs(n, |n| {
        let State::Surface { maps, trim, .. } = &mut n.state else {
            return Err(err::BEGIN_SURFACE_MUST_PRECEDE_END.into());
        };
        if trim.is_some() {
            return Err(err::END_TRIM_MUST_FOLLOW.into());
        }
        let Some(kind) = Kind::from_type(type_, true) else {
            return Err(err::UNKNOWN_TYPE.into());
        };
        // SAFETY: the knot arrays hold their counts (the caller's contract).
        let s = unsafe { read_knots(sknot_count, sknot, sorder) }?;
        // SAFETY: as above.
        let t = unsafe { read_knots(tknot_count, tknot, torder) }?;
        let dim = kind.dim() as GLint;
        if s_stride < dim || t_stride < dim {
            return Err(err::STRIDE.into());
        }
        if ctlarray.is_null() {
            return Err(err::NULL_POINTER.into());
        }
        let (ns, nt) = (s.knots.len() - s.order, t.knots.len() - t.order);
        let mut ctl = Vec::with_capacity(ns * nt * dim as usize);
        for i in 0..ns {
            // SAFETY: row i's points start i·s_stride floats in and are t_stride
            // apart (the caller's contract).
            let row = unsafe {
                copy_points(
                    ctlarray.add(i * s_stride as usize),
                    nt,
                    t_stride as usize,
                    dim as usize,
                )
            };
            ctl.extend(row);
        }
        maps.push(Surface { kind, s, t, ctl });
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBeginTrim(n: *mut GLUnurbs) {
    with_nurbs(n, |n| match &mut n.state {
        State::Surface { trim: Some(_), .. } => Err(err::END_TRIM_MUST_FOLLOW.into()),
        State::Surface { trim, .. } => {
            *trim = Some(Vec::new());
            Ok(())
        }
        _ => Err(err::BEGIN_SURFACE_BEFORE_TRIM.into()),
    })
}

/// # Safety
/// `array` holds `count` points `stride` floats apart.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluPwlCurve(
    n: *mut GLUnurbs,
    count: GLint,
    array: *mut GLfloat,
    stride: GLint,
    type_: GLenum,
) {
    with_nurbs(n, |n| {
        let State::Surface { trim: Some(t), .. } = &mut n.state else {
            return Err(err::BEGIN_TRIM_BEFORE_PWL.into());
        };
        let kind = match type_ {
            nurbs::GLU_MAP1_TRIM_2 => Kind::Trim2,
            nurbs::GLU_MAP1_TRIM_3 => Kind::Trim3,
            _ => return Err(err::IMPROPER_TRIM_TYPE.into()),
        };
        if count < 0 {
            return Err(err::NEGATIVE_COUNT.into());
        }
        if count < 2 {
            return Err(err::MISSING_TRIM.into());
        }
        if stride < kind.dim() as GLint {
            return Err(err::STRIDE.into());
        }
        if array.is_null() {
            return Err(err::NULL_POINTER.into());
        }
        let count = count as usize;
        // SAFETY: `array` holds `count` points `stride` apart (the contract).
        let ctl = unsafe { copy_points(array, count, stride as usize, kind.dim()) };
        // A polyline is the order-2 B-spline through its points with knots 0,0,1,…
        let mut knots = vec![0.0];
        knots.extend((0..count).map(|k| k as f64));
        knots.push((count - 1) as f64);
        t.push(Curve {
            kind,
            basis: nurbs::Basis { knots, order: 2 },
            ctl,
        });
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluEndTrim(n: *mut GLUnurbs) {
    with_nurbs(n, |n| {
        let State::Surface { loops, trim, .. } = &mut n.state else {
            return Err(err::BEGIN_TRIM_MUST_PRECEDE_END.into());
        };
        let Some(pieces) = trim.take() else {
            return Err(err::BEGIN_TRIM_MUST_PRECEDE_END.into());
        };
        if pieces.is_empty() {
            return Err(err::MISSING_TRIM.into());
        }
        loops.push(pieces);
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluEndSurface(n: *mut GLUnurbs) {
    with_nurbs(n, |n| {
        match &n.state {
            State::Surface { trim: Some(_), .. } => {
                n.state = State::Idle;
                return Err(err::END_TRIM_BEFORE_END_SURFACE.into());
            }
            State::Surface { .. } => {}
            State::Curve(_) => return Err(err::END_CURVE_MUST_FOLLOW.into()),
            State::Idle => return Err(err::BEGIN_SURFACE_MUST_PRECEDE_END.into()),
        }
        let State::Surface { maps, loops, .. } = std::mem::take(&mut n.state) else {
            return Ok(());
        };
        check_kinds(&maps.iter().map(|m| m.kind).collect::<Vec<_>>())?;
        let vertex = maps
            .iter()
            .find(|m| matches!(m.kind, Kind::Vertex3 | Kind::Vertex4))
            .expect("checked");
        let view = n.view();
        if n.props.culling {
            let d = vertex.kind.dim();
            let hull: Vec<[f64; 4]> = vertex
                .ctl
                .chunks(d)
                .map(|c| [c[0], c[1], c[2], if d == 4 { c[3] } else { 1.0 }])
                .collect();
            if view.culls(&hull) {
                return Ok(());
            }
        }
        // Trim curves are sampled about as finely as the surface grid.
        let job0 = SurfaceJob {
            maps: &maps,
            loops: &[],
            auto_normal: false,
        };
        let (us, vs) = job0.grid(&n.props, &view);
        let cell = ((us[us.len() - 1] - us[0]) / (us.len() - 1) as f64)
            .min((vs[vs.len() - 1] - vs[0]) / (vs.len() - 1) as f64);
        let scale = (us[us.len() - 1] - us[0]).max(vs[vs.len() - 1] - vs[0]);
        let mut trim_loops = Vec::new();
        for pieces in &loops {
            let pts: Vec<Vec<[f64; 2]>> =
                pieces.iter().map(|c| nurbs::trim_points(c, cell)).collect();
            trim_loops.push(nurbs::join_loop(&pts, scale)?);
        }
        // SAFETY: plain query of the current context's enable (false without one).
        let gl_auto_normal = unsafe { glIsEnabled(GL_AUTO_NORMAL) } != 0;
        let job = SurfaceJob {
            maps: &maps,
            loops: &trim_loops,
            auto_normal: n.tessellator() || gl_auto_normal,
        };
        draw(n, |props, view, sink, outline| {
            job.tessellate(props, view, outline, sink)
        });
        Ok(())
    })
}
