//! The OpenGL ES 1.1 entry points that take pointers (the fixed-point vector forms and
//! queries, the single-precision clip plane, glPointSizePointerOES) and the
//! conversions the generated `es1` forms share. The scalar `x` and `f` forms and the
//! OES names are generated from the registry (build_support/es1.rs → `es1.rs`).
//!
//! Fixed-point values are 16.16 (ES 1.1 section 2.1.2); a parameter whose value is an
//! enum or a boolean (GL_TEXTURE_ENV_MODE, GL_FOG_MODE, GL_TEXTURE_MIN_FILTER, …) is
//! passed as the enum itself, as the ES 1.1 spec's tables and Mesa read it. Queries
//! return fixed-point values, enums as themselves.

use crate::commands::get::Val;
use crate::commands::lighting::{fog_param, light_model_param, light_param, material_param};
use crate::context::with_current;
use crate::gl::*;

/// A 16.16 fixed-point number (GLfixed, GLclampx).
pub type GLfixed = i32;

pub fn fixed_to_f64(x: GLfixed) -> f64 {
    x as f64 / 65536.0
}

/// A float as 16.16, truncated toward zero and saturated (as Mesa's FLOAT_TO_FIXED).
pub fn f64_to_fixed(v: f64) -> GLfixed {
    (v * 65536.0) as GLfixed
}

/// Whether `pname`'s value is an enum or a boolean rather than a number.
fn enum_valued(pname: GLenum) -> bool {
    matches!(
        pname,
        GL_TEXTURE_ENV_MODE
            | GL_COMBINE_RGB
            | GL_COMBINE_ALPHA
            | GL_SRC0_RGB
            | GL_SRC1_RGB
            | GL_SRC2_RGB
            | GL_SRC0_ALPHA
            | GL_SRC1_ALPHA
            | GL_SRC2_ALPHA
            | GL_OPERAND0_RGB
            | GL_OPERAND1_RGB
            | GL_OPERAND2_RGB
            | GL_OPERAND0_ALPHA
            | GL_OPERAND1_ALPHA
            | GL_OPERAND2_ALPHA
            | GL_COORD_REPLACE_ARB
            | GL_FOG_MODE
            | GL_TEXTURE_MIN_FILTER
            | GL_TEXTURE_MAG_FILTER
            | GL_TEXTURE_WRAP_S
            | GL_TEXTURE_WRAP_T
            | GL_TEXTURE_WRAP_R
            | GL_GENERATE_MIPMAP
            | GL_TEXTURE_COMPARE_MODE
            | GL_TEXTURE_COMPARE_FUNC
            | GL_DEPTH_TEXTURE_MODE
            | GL_LIGHT_MODEL_TWO_SIDE
            | GL_LIGHT_MODEL_LOCAL_VIEWER
            | GL_LIGHT_MODEL_COLOR_CONTROL
    )
}

/// The value a fixed-point parameter of `pname` stands for.
pub fn param_value(pname: GLenum, x: GLfixed) -> f64 {
    if enum_valued(pname) {
        x as f64
    } else {
        fixed_to_f64(x)
    }
}

/// A query's value of `pname` as fixed point.
fn query_value(pname: GLenum, v: f64) -> GLfixed {
    if enum_valued(pname) {
        v as GLfixed
    } else {
        f64_to_fixed(v)
    }
}

/// A query's values as [`query_value`] returns them.
fn query_values<T: Into<f64>>(pname: GLenum, v: Option<Vec<T>>) -> Option<Vec<GLfixed>> {
    v.map(|v| {
        v.into_iter()
            .map(|x| query_value(pname, x.into()))
            .collect()
    })
}

/// glGetFixedv's form of a state value: numbers as 16.16, booleans 0 or 1.0, enums
/// as the integers they are (as Mesa converts them: GL_FOG_MODE GL_EXP2 is 0x801 <<
/// 16; glGetTexEnvxv and glGetTexParameterxv return enums as themselves).
fn val_to_fixed(v: Val) -> GLfixed {
    fn int_to_fixed(i: i64) -> GLfixed {
        i.saturating_mul(65536)
            .clamp(i32::MIN as i64, i32::MAX as i64) as GLfixed
    }
    match v {
        Val::B(b) => (b as GLfixed) << 16,
        Val::E(e) => int_to_fixed(e as i64),
        Val::I(i) => int_to_fixed(i),
        Val::F(f) | Val::C(f) => f64_to_fixed(f),
    }
}

/// Read `n` fixed-point values of `pname` from C as floats; None for NULL.
///
/// # Safety
/// `p` is NULL or points to `n` readable values.
unsafe fn read_params(p: *const GLfixed, pname: GLenum, n: usize) -> Option<Vec<f32>> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL, and the caller promises n values (read unaligned).
    Some(
        (0..n)
            .map(|i| param_value(pname, unsafe { p.add(i).read_unaligned() }) as f32)
            .collect(),
    )
}

/// Write a query's values through `out` as fixed point.
///
/// # Safety
/// `out` is NULL or has room for every value of the query (the GL contract).
unsafe fn put(out: *mut GLfixed, vals: Option<Vec<GLfixed>>) {
    let Some(vals) = vals else { return };
    if out.is_null() {
        return;
    }
    for (i, v) in vals.into_iter().enumerate() {
        // SAFETY: the caller's array holds every value (GL contract); unaligned allowed.
        unsafe { out.add(i).write_unaligned(v) };
    }
}

/// Run a float vector entry point on the fixed-point values at `p`: `n` of them (0 for
/// an unknown pname: the float form then records the error, reading nothing).
///
/// # Safety
/// `p` is NULL or points to `n` readable values.
unsafe fn forward(p: *const GLfixed, pname: GLenum, n: usize, f: impl FnOnce(*const GLfloat)) {
    // SAFETY: the caller's promise.
    let Some(mut v) = (unsafe { read_params(p, pname, n) }) else {
        return;
    };
    // Room for any parameter's values, so a float form never reads past the copy.
    v.resize(16, 0.0);
    f(v.as_ptr())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glFogxv(pname: GLenum, params: *const GLfixed) {
    let n = fog_param(pname).map_or(0, |s| s.count);
    // SAFETY: GL promises the parameter's values behind params; the copy holds 16.
    unsafe { forward(params, pname, n, |p| super::lighting::glFogfv(pname, p)) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightModelxv(pname: GLenum, params: *const GLfixed) {
    let n = light_model_param(pname).map_or(0, |s| s.count);
    // SAFETY: as glFogxv.
    unsafe {
        forward(params, pname, n, |p| {
            super::lighting::glLightModelfv(pname, p)
        })
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLightxv(light: GLenum, pname: GLenum, params: *const GLfixed) {
    let n = light_param(pname).map_or(0, |s| s.count);
    // SAFETY: as glFogxv.
    unsafe {
        forward(params, pname, n, |p| {
            super::lighting::glLightfv(light, pname, p)
        })
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMaterialxv(face: GLenum, pname: GLenum, params: *const GLfixed) {
    let n = material_param(pname).map_or(0, |s| s.count);
    // SAFETY: as glFogxv.
    unsafe {
        forward(params, pname, n, |p| {
            super::lighting::glMaterialfv(face, pname, p)
        })
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointParameterxv(pname: GLenum, params: *const GLfixed) {
    let n = super::primitive::point_parameter_count(pname);
    // SAFETY: as glFogxv.
    unsafe {
        forward(params, pname, n, |p| {
            super::primitive::glPointParameterfv(pname, p)
        })
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexEnvxv(target: GLenum, pname: GLenum, params: *const GLfixed) {
    let n = super::texture::env_count(pname);
    // SAFETY: as glFogxv.
    unsafe {
        forward(params, pname, n, |p| {
            super::texture::glTexEnvfv(target, pname, p)
        })
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glTexParameterxv(target: GLenum, pname: GLenum, params: *const GLfixed) {
    let n = super::texture::param_count(pname);
    // SAFETY: as glFogxv.
    unsafe {
        forward(params, pname, n, |p| {
            super::texture::glTexParameterfv(target, pname, p)
        })
    }
}

/// 16 fixed-point values as floats; None for NULL.
///
/// # Safety
/// `m` is NULL or points to 16 values.
unsafe fn matrix(m: *const GLfixed) -> Option<[f32; 16]> {
    // SAFETY: the caller's promise.
    let m = unsafe { super::read::<GLfixed, 16>(m) }?;
    Some(m.map(|x| fixed_to_f64(x) as f32))
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glLoadMatrixx(m: *const GLfixed) {
    // SAFETY: GL promises 16 values.
    if let Some(m) = unsafe { matrix(m) } {
        // SAFETY: a local array of 16 floats.
        unsafe { super::glLoadMatrixf(m.as_ptr()) }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glMultMatrixx(m: *const GLfixed) {
    // SAFETY: GL promises 16 values.
    if let Some(m) = unsafe { matrix(m) } {
        // SAFETY: a local array of 16 floats.
        unsafe { super::glMultMatrixf(m.as_ptr()) }
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glClipPlanex(plane: GLenum, equation: *const GLfixed) {
    // SAFETY: GL promises four values.
    if let Some(e) = unsafe { super::read::<GLfixed, 4>(equation) } {
        let e = e.map(fixed_to_f64);
        // SAFETY: a local array of four doubles.
        unsafe { super::lighting::glClipPlane(plane, e.as_ptr()) }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glClipPlanef(plane: GLenum, equation: *const GLfloat) {
    // SAFETY: GL promises four values.
    if let Some(e) = unsafe { super::read::<GLfloat, 4>(equation) } {
        let e = e.map(|v| v as f64);
        // SAFETY: a local array of four doubles.
        unsafe { super::lighting::glClipPlane(plane, e.as_ptr()) }
    }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetClipPlanex(plane: GLenum, equation: *mut GLfixed) {
    let v = with_current(None, |c| c.get_clip_plane(plane));
    // SAFETY: GL promises room for four values.
    unsafe { put(equation, v.map(|e| e.map(f64_to_fixed).to_vec())) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetClipPlanef(plane: GLenum, equation: *mut GLfloat) {
    let Some(e) = with_current(None, |c| c.get_clip_plane(plane)) else {
        return;
    };
    if equation.is_null() {
        return;
    }
    for (i, v) in e.into_iter().enumerate() {
        // SAFETY: GL promises room for four values; unaligned allowed.
        unsafe { equation.add(i).write_unaligned(v as f32) };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetFixedv(pname: GLenum, params: *mut GLfixed) {
    // SAFETY: forwarded GL contract.
    unsafe { super::get::get(pname, params, val_to_fixed) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetLightxv(light: GLenum, pname: GLenum, params: *mut GLfixed) {
    let v = with_current(None, |c| c.get_light(light, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put(params, v.map(|v| v.into_iter().map(val_to_fixed).collect())) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetMaterialxv(face: GLenum, pname: GLenum, params: *mut GLfixed) {
    let v = with_current(None, |c| c.get_material(face, pname));
    // SAFETY: forwarded GL contract.
    unsafe { put(params, v.map(|v| v.into_iter().map(val_to_fixed).collect())) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexEnvxv(target: GLenum, pname: GLenum, params: *mut GLfixed) {
    let v = query_values(pname, with_current(None, |c| c.get_tex_env(target, pname)));
    // SAFETY: forwarded GL contract.
    unsafe { put(params, v) }
}
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glGetTexParameterxv(target: GLenum, pname: GLenum, params: *mut GLfixed) {
    let v = query_values(
        pname,
        with_current(None, |c| c.get_tex_parameter(target, pname)),
    );
    // SAFETY: forwarded GL contract.
    unsafe { put(params, v) }
}

/// GL_OES_point_size_array: sizes per vertex for points drawn from arrays. A command
/// of OpenGL ES: in an OpenGL context it records GL_INVALID_OPERATION, as any
/// command the context does not offer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn glPointSizePointerOES(
    type_: GLenum,
    stride: GLsizei,
    pointer: *const GLvoid,
) {
    crate::context::with_current((), |c| {
        if !c.es1 {
            return c.error(GL_INVALID_OPERATION);
        }
        c.array_pointer(
            crate::commands::arrays::Array::PointSize,
            1,
            type_,
            stride,
            pointer as usize,
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sixteen_sixteen() {
        assert_eq!(fixed_to_f64(0x10000), 1.0);
        assert_eq!(fixed_to_f64(-0x8000), -0.5);
        assert_eq!(f64_to_fixed(1.5), 0x18000);
        assert_eq!(f64_to_fixed(1e12), i32::MAX);
        // Enum-valued parameters are the enum itself.
        assert_eq!(
            param_value(GL_TEXTURE_ENV_MODE, GL_MODULATE as i32),
            GL_MODULATE as f64
        );
        assert_eq!(param_value(GL_FOG_DENSITY, 0x8000), 0.5);
        assert_eq!(val_to_fixed(Val::B(true)), 0x10000);
        assert_eq!(val_to_fixed(Val::I(3)), 3 << 16);
        assert_eq!(val_to_fixed(Val::E(GL_LESS)), (GL_LESS as i32) << 16);
    }
}
