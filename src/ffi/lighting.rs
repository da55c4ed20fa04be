//! C entry points of lighting (spec 2.13), fog (3.10) and user clip planes (2.12).
//! Vector forms read as many values as the parameter has; an unknown parameter reads
//! none and the command records GL_INVALID_ENUM when it runs.

use crate::commands::get::Val;
use crate::commands::lighting::{
    ParamShape, fog_param, light_model_param, light_param, material_param,
};
use crate::context::{listed, with_current};
use crate::gl::*;

/// Read a parameter array of `shape` from C; integer colours map to [-1, 1] by
/// table 2.9's signed rule. None for NULL.
///
/// # Safety
/// `p` is NULL or points to `shape.count` values (the GL contract).
unsafe fn params<T: Copy>(
    p: *const T,
    shape: Option<ParamShape>,
    conv: impl Fn(T, bool) -> f32,
) -> Option<Params> {
    if p.is_null() {
        return None;
    }
    let mut v = Params::default();
    let Some(sh) = shape else {
        return Some(v);
    };
    v.len = sh.count.min(MAX_PARAMS);
    for (i, slot) in v.values[..v.len].iter_mut().enumerate() {
        // SAFETY: non-NULL, and the caller promises sh.count values (read unaligned).
        *slot = conv(unsafe { p.add(i).read_unaligned() }, sh.color);
    }
    Some(v)
}

/// The most values one lighting or fog parameter has (a colour or a position).
const MAX_PARAMS: usize = 4;

/// A parameter's values as the command's closure holds them: on the stack, so that a
/// glMaterialfv between batches allocates nothing.
#[derive(Clone, Copy, Default)]
struct Params {
    values: [f32; MAX_PARAMS],
    len: usize,
}

impl std::ops::Deref for Params {
    type Target = [f32];
    fn deref(&self) -> &[f32] {
        &self.values[..self.len]
    }
}

/// A scalar form's value as the vector form would be given it: (param, 0, 0, 0). The spec
/// makes a scalar form of a parameter with several values INVALID_ENUM; Mesa takes the
/// value this way (its glLightf, glLightModeli, glMaterialf, glFogf, glTexGenf and
/// glTexParameterf(GL_TEXTURE_BORDER_COLOR) all call the vector form so), programs rely
/// on it (`glMaterialf(GL_FRONT, GL_AMBIENT, 0.2)` is common), and piglit's
/// gl-1.0-beginend-coverage expects it.
pub(crate) fn scalar<T: Copy + Default>(param: T) -> [T; 4] {
    [param, T::default(), T::default(), T::default()]
}

fn from_f32(v: f32, _color: bool) -> f32 {
    v
}

fn from_i32(v: i32, color: bool) -> f32 {
    if color {
        ((2.0 * v as f64 + 1.0) / 4294967295.0) as f32
    } else {
        v as f32
    }
}

/// Write a query's values through `out`.
///
/// # Safety
/// `out` is NULL or has room for every value of the query (the GL contract).
unsafe fn put<T>(out: *mut T, vals: Option<Vec<Val>>, conv: impl Fn(Val) -> T) {
    let Some(vals) = vals else { return };
    if out.is_null() {
        return;
    }
    for (i, v) in vals.into_iter().enumerate() {
        // SAFETY: the caller's array holds every value (GL contract); unaligned allowed.
        unsafe { out.add(i).write_unaligned(conv(v)) };
    }
}

// ---- glLight ----

#[unsafe(no_mangle)]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    let v = scalar(param);
    // SAFETY: four values, the most a parameter has.
    let v = unsafe { params(v.as_ptr(), light_param(pname), from_f32) }.unwrap_or_default();
    listed(move |c| c.light(light, pname, &v))
}
#[unsafe(no_mangle)]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    let v = scalar(param);
    // SAFETY: four values, the most a parameter has.
    let v = unsafe { params(v.as_ptr(), light_param(pname), from_i32) }.unwrap_or_default();
    listed(move |c| c.light(light, pname, &v))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, p: *const GLfloat) {
    // SAFETY: GL promises the parameter's values behind p.
    let Some(v) = (unsafe { params(p, light_param(pname), from_f32) }) else {
        return;
    };
    listed(move |c| c.light(light, pname, &v))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, p: *const GLint) {
    // SAFETY: GL promises the parameter's values behind p.
    let Some(v) = (unsafe { params(p, light_param(pname), from_i32) }) else {
        return;
    };
    listed(move |c| c.light(light, pname, &v))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, out: *mut GLfloat) {
    let v = with_current(None, |c| c.get_light(light, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put(out, v, |v| v.as_f64() as f32) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, out: *mut GLint) {
    let v = with_current(None, |c| c.get_light(light, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put(out, v, Val::as_int) }
}

// ---- glLightModel ----

#[unsafe(no_mangle)]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    let v = scalar(param);
    // SAFETY: four values, the most a parameter has.
    let v = unsafe { params(v.as_ptr(), light_model_param(pname), from_f32) }.unwrap_or_default();
    listed(move |c| c.light_model(pname, &v))
}
#[unsafe(no_mangle)]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    let v = scalar(param);
    // SAFETY: four values, the most a parameter has.
    let v = unsafe { params(v.as_ptr(), light_model_param(pname), from_i32) }.unwrap_or_default();
    listed(move |c| c.light_model(pname, &v))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, p: *const GLfloat) {
    // SAFETY: GL promises the parameter's values behind p.
    let Some(v) = (unsafe { params(p, light_model_param(pname), from_f32) }) else {
        return;
    };
    listed(move |c| c.light_model(pname, &v))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, p: *const GLint) {
    // SAFETY: GL promises the parameter's values behind p.
    let Some(v) = (unsafe { params(p, light_model_param(pname), from_i32) }) else {
        return;
    };
    listed(move |c| c.light_model(pname, &v))
}

// ---- glMaterial, glColorMaterial ----

#[unsafe(no_mangle)]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    let v = scalar(param);
    // SAFETY: four values, the most a parameter has.
    let v = unsafe { params(v.as_ptr(), material_param(pname), from_f32) }.unwrap_or_default();
    listed(move |c| c.material(face, pname, &v))
}
#[unsafe(no_mangle)]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    let v = scalar(param);
    // SAFETY: four values, the most a parameter has.
    let v = unsafe { params(v.as_ptr(), material_param(pname), from_i32) }.unwrap_or_default();
    listed(move |c| c.material(face, pname, &v))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, p: *const GLfloat) {
    // SAFETY: GL promises the parameter's values behind p.
    let Some(v) = (unsafe { params(p, material_param(pname), from_f32) }) else {
        return;
    };
    listed(move |c| c.material(face, pname, &v))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, p: *const GLint) {
    // SAFETY: GL promises the parameter's values behind p.
    let Some(v) = (unsafe { params(p, material_param(pname), from_i32) }) else {
        return;
    };
    listed(move |c| c.material(face, pname, &v))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, out: *mut GLfloat) {
    let v = with_current(None, |c| c.get_material(face, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put(out, v, |v| v.as_f64() as f32) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, out: *mut GLint) {
    let v = with_current(None, |c| c.get_material(face, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put(out, v, Val::as_int) }
}
#[unsafe(no_mangle)]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    listed(move |c| c.color_material(face, mode))
}

// ---- glFog ----

#[unsafe(no_mangle)]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    let v = scalar(param);
    // SAFETY: four values, the most a parameter has.
    let v = unsafe { params(v.as_ptr(), fog_param(pname), from_f32) }.unwrap_or_default();
    listed(move |c| c.fog(pname, &v))
}
#[unsafe(no_mangle)]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    let v = scalar(param);
    // SAFETY: four values, the most a parameter has.
    let v = unsafe { params(v.as_ptr(), fog_param(pname), from_i32) }.unwrap_or_default();
    listed(move |c| c.fog(pname, &v))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogfv(pname: GLenum, p: *const GLfloat) {
    // SAFETY: GL promises the parameter's values behind p.
    let Some(v) = (unsafe { params(p, fog_param(pname), from_f32) }) else {
        return;
    };
    listed(move |c| c.fog(pname, &v))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogiv(pname: GLenum, p: *const GLint) {
    // SAFETY: GL promises the parameter's values behind p.
    let Some(v) = (unsafe { params(p, fog_param(pname), from_i32) }) else {
        return;
    };
    listed(move |c| c.fog(pname, &v))
}

// ---- user clip planes ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, eq: *const GLdouble) {
    // SAFETY: GL promises four doubles.
    let Some(eq) = (unsafe { super::read::<f64, 4>(eq) }) else {
        return;
    };
    listed(move |c| c.clip_plane(plane, eq))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, out: *mut GLdouble) {
    let Some(eq) = with_current(None, |c| c.get_clip_plane(plane)) else {
        return;
    };
    if out.is_null() {
        return;
    }
    for (i, v) in eq.into_iter().enumerate() {
        // SAFETY: GL promises room for four doubles; unaligned allowed.
        unsafe { out.add(i).write_unaligned(v) };
    }
}
