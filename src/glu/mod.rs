//! GLU 1.3 front end: the C-ABI `glu*` exports. They call the GL through its own C ABI
//! (the `gl*` symbols the ffi layer exports from this same library), the way SGI's
//! libGLU calls libGL. All arithmetic lives in safe functions (`mipmap`, the matrix
//! builders below) that tests drive without a context; `unsafe` is only the pointer →
//! slice conversion in the exports and the GL calls themselves.

pub mod mipmap;
pub mod mipmap3d;
pub mod nurbs;
pub mod nurbs_api;
pub mod project;
pub mod quadric;
pub mod tess;
pub mod tess_api;

use std::ffi::{CStr, c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::gl::*;
use crate::pixel::PixelStore;

/// GL_TABLE_TOO_LARGE (imaging subset; not in the generated GL 1.5 core table).
const GL_TABLE_TOO_LARGE: GLenum = 0x8031;

pub const GLU_VERSION: GLenum = 100800;
pub const GLU_EXTENSIONS: GLenum = 100801;
pub const GLU_INVALID_ENUM: GLenum = 100900;
pub const GLU_INVALID_VALUE: GLenum = 100901;
pub const GLU_OUT_OF_MEMORY: GLenum = 100902;
pub const GLU_INCOMPATIBLE_GL_VERSION: GLenum = 100903;
pub const GLU_INVALID_OPERATION: GLenum = 100904;
pub const GLU_TESS_ERROR1: GLenum = 100151;
pub const GLU_TESS_ERROR8: GLenum = 100158;
pub const GLU_NURBS_ERROR1: GLenum = 100251;
pub const GLU_NURBS_ERROR37: GLenum = 100287;

/// GLU_VERSION: GLU 1.3, the version whose interfaces are provided.
pub const VERSION_STRING: &CStr = c"1.3 softgl";
/// GLU_EXTENSIONS: the NURBS tessellator callbacks (GLU_NURBS_MODE) and the
/// object-space sampling methods, both in GLU 1.3 and both implemented (nurbs.rs).
pub const EXTENSIONS_STRING: &CStr = c"GLU_EXT_nurbs_tessellator GLU_EXT_object_space_tess";

/// The message for a GL or GLU error code, as a static NUL-terminated string, or
/// `None` for an unknown code (gluErrorString then returns NULL).
pub fn error_string(code: GLenum) -> Option<&'static CStr> {
    Some(match code {
        GL_NO_ERROR => c"no error",
        GL_INVALID_ENUM => c"invalid enumerant",
        GL_INVALID_VALUE => c"invalid value",
        GL_INVALID_OPERATION => c"invalid operation",
        GL_STACK_OVERFLOW => c"stack overflow",
        GL_STACK_UNDERFLOW => c"stack underflow",
        GL_OUT_OF_MEMORY => c"out of memory",
        GL_TABLE_TOO_LARGE => c"table too large",
        GLU_INVALID_ENUM => c"invalid enumerant",
        GLU_INVALID_VALUE => c"invalid value",
        GLU_OUT_OF_MEMORY => c"out of memory",
        GLU_INCOMPATIBLE_GL_VERSION => c"incompatible gl version",
        GLU_INVALID_OPERATION => c"invalid operation",
        GLU_TESS_ERROR1..=GLU_TESS_ERROR8 => TESS_ERRORS[(code - GLU_TESS_ERROR1) as usize],
        GLU_NURBS_ERROR1..=GLU_NURBS_ERROR37 => NURBS_ERRORS[(code - GLU_NURBS_ERROR1) as usize],
        _ => return None,
    })
}

static TESS_ERRORS: [&CStr; 8] = [
    c"tessellation error: gluTessBeginPolygon missing",
    c"tessellation error: gluTessBeginContour missing",
    c"tessellation error: gluTessEndPolygon missing",
    c"tessellation error: gluTessEndContour missing",
    c"tessellation error: coordinate too large",
    c"tessellation error: combine callback needed",
    c"tessellation error 7",
    c"tessellation error 8",
];

/// SGI's NURBS error messages (Mesa's gluErrorString text), GLU_NURBS_ERROR1 first.
static NURBS_ERRORS: [&CStr; 37] = [
    c"spline order un-supported",
    c"too few knots",
    c"valid knot range is empty",
    c"decreasing knot sequence knot",
    c"knot multiplicity greater than order of spline",
    c"gluEndCurve() must follow gluBeginCurve()",
    c"gluBeginCurve() must precede gluEndCurve()",
    c"missing or extra geometric data",
    c"can't draw piecewise linear trimming curves",
    c"missing or extra domain data",
    c"missing or extra domain data",
    c"gluEndTrim() must precede gluEndSurface()",
    c"gluBeginSurface() must precede gluEndSurface()",
    c"curve of improper type passed as trim curve",
    c"gluBeginSurface() must precede gluBeginTrim()",
    c"gluEndTrim() must follow gluBeginTrim()",
    c"gluBeginTrim() must precede gluEndTrim()",
    c"invalid or missing trim curve",
    c"gluBeginTrim() must precede gluPwlCurve()",
    c"piecewise linear trimming curve referenced twice",
    c"piecewise linear trimming curve and nurbs curve mixed",
    c"improper usage of trim data type",
    c"nurbs curve referenced twice",
    c"nurbs curve and piecewise linear trimming curve mixed",
    c"nurbs surface referenced twice",
    c"invalid property",
    c"gluEndSurface() must follow gluBeginSurface()",
    c"intersecting or misoriented trim curves",
    c"intersecting trim curves",
    c"UNUSED",
    c"unconnected trim curves",
    c"unknown knot error",
    c"negative vertex count encountered",
    c"negative byte-stride encounteed",
    c"unknown type descriptor",
    c"null control point reference",
    c"duplicate point on piecewise linear trimming curve",
];

/// The string gluGetString returns for `name`, or `None` (NULL) for other names.
pub fn get_string(name: GLenum) -> Option<&'static CStr> {
    match name {
        GLU_VERSION => Some(VERSION_STRING),
        GLU_EXTENSIONS => Some(EXTENSIONS_STRING),
        _ => None,
    }
}

/// gluCheckExtension: whether `name` is one of the space-separated words of `list`.
pub fn check_extension(name: &[u8], list: &[u8]) -> bool {
    !name.is_empty() && list.split(|&b| b == b' ').any(|w| w == name)
}

/// gluPerspective's matrix, column-major for glMultMatrixd, computed in f64 as GLU
/// does. `None` (GLU then does nothing) when zFar = zNear, sin(fovy/2) = 0 or aspect = 0.
pub fn perspective_matrix(fovy: f64, aspect: f64, z_near: f64, z_far: f64) -> Option<[f64; 16]> {
    let radians = fovy / 2.0 * std::f64::consts::PI / 180.0;
    let delta_z = z_far - z_near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return None;
    }
    let cotangent = radians.cos() / sine;
    let mut m = [0.0; 16];
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(z_far + z_near) / delta_z;
    m[11] = -1.0;
    m[14] = -2.0 * z_near * z_far / delta_z;
    Some(m)
}

fn normalize(v: &mut [f32; 3]) {
    let r = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if r == 0.0 {
        return;
    }
    for c in v.iter_mut() {
        *c /= r;
    }
}

fn cross(a: &[f32; 3], b: &[f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// gluLookAt's rotation, column-major for glMultMatrixf. GLU computes it in single
/// precision (and then translates by −eye in double); so does this.
#[allow(clippy::too_many_arguments)]
pub fn look_at_matrix(
    eyex: f64,
    eyey: f64,
    eyez: f64,
    centerx: f64,
    centery: f64,
    centerz: f64,
    upx: f64,
    upy: f64,
    upz: f64,
) -> [f32; 16] {
    let mut forward = [
        (centerx - eyex) as f32,
        (centery - eyey) as f32,
        (centerz - eyez) as f32,
    ];
    let up = [upx as f32, upy as f32, upz as f32];
    normalize(&mut forward);
    let mut side = cross(&forward, &up);
    normalize(&mut side);
    let up = cross(&side, &forward);
    let mut m = [0.0f32; 16];
    m[0] = side[0];
    m[4] = side[1];
    m[8] = side[2];
    m[1] = up[0];
    m[5] = up[1];
    m[9] = up[2];
    m[2] = -forward[0];
    m[6] = -forward[1];
    m[10] = -forward[2];
    m[15] = 1.0;
    m
}

// The GL entry points GLU uses, resolved to softgl's own exports.
unsafe extern "C" {
    fn glMultMatrixd(m: *const GLdouble);
    fn glMultMatrixf(m: *const GLfloat);
    fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble);
    fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat);
    fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat);
    fn glBegin(mode: GLenum);
    fn glEnd();
    fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat);
    fn glNormal3f(x: GLfloat, y: GLfloat, z: GLfloat);
    fn glTexCoord2f(s: GLfloat, t: GLfloat);
    fn glOrtho(l: GLdouble, r: GLdouble, b: GLdouble, t: GLdouble, n: GLdouble, f: GLdouble);
    fn glGetIntegerv(pname: GLenum, params: *mut GLint);
    fn glPixelStorei(pname: GLenum, param: GLint);
    #[allow(clippy::too_many_arguments)]
    fn glTexImage2D(
        target: GLenum,
        level: GLint,
        internalformat: GLint,
        width: GLsizei,
        height: GLsizei,
        border: GLint,
        format: GLenum,
        type_: GLenum,
        pixels: *const c_void,
    );
    #[allow(clippy::too_many_arguments)]
    fn glTexImage1D(
        target: GLenum,
        level: GLint,
        internalformat: GLint,
        width: GLsizei,
        border: GLint,
        format: GLenum,
        type_: GLenum,
        pixels: *const c_void,
    );
    fn glGetTexLevelParameteriv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLint);
    #[allow(clippy::too_many_arguments)]
    fn glTexImage3D(
        target: GLenum,
        level: GLint,
        internalformat: GLint,
        width: GLsizei,
        height: GLsizei,
        depth: GLsizei,
        border: GLint,
        format: GLenum,
        type_: GLenum,
        pixels: *const c_void,
    );
}

/// Runs an export's body, turning a panic into `on_panic` instead of unwinding into C.
fn guard<T>(on_panic: T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(on_panic)
}

fn get_int(pname: GLenum, default: GLint) -> GLint {
    let mut v = default;
    // SAFETY: glGetIntegerv writes one GLint for these single-valued pnames; `v` is a
    // valid, writable GLint.
    unsafe { glGetIntegerv(pname, &mut v) };
    v
}

/// The GL's current PACK_* (`pack`) or UNPACK_* pixel store modes.
fn current_store(pack: bool) -> PixelStore {
    let (a, rl, sr, sp, lsb, swap) = if pack {
        (
            GL_PACK_ALIGNMENT,
            GL_PACK_ROW_LENGTH,
            GL_PACK_SKIP_ROWS,
            GL_PACK_SKIP_PIXELS,
            GL_PACK_LSB_FIRST,
            GL_PACK_SWAP_BYTES,
        )
    } else {
        (
            GL_UNPACK_ALIGNMENT,
            GL_UNPACK_ROW_LENGTH,
            GL_UNPACK_SKIP_ROWS,
            GL_UNPACK_SKIP_PIXELS,
            GL_UNPACK_LSB_FIRST,
            GL_UNPACK_SWAP_BYTES,
        )
    };
    let alignment = get_int(a, 4);
    PixelStore {
        alignment: if matches!(alignment, 1 | 2 | 4 | 8) {
            alignment
        } else {
            4
        },
        row_length: get_int(rl, 0).max(0),
        skip_rows: get_int(sr, 0).max(0),
        skip_pixels: get_int(sp, 0).max(0),
        lsb_first: get_int(lsb, 0) != 0,
        swap_bytes: get_int(swap, 0) != 0,
        ..PixelStore::default()
    }
}

/// Sets the GL's unpack modes from `to`, calling glPixelStorei only for what differs
/// from `from`.
fn set_unpack(from: &PixelStore, to: &PixelStore) {
    let pairs = [
        (GL_UNPACK_ALIGNMENT, from.alignment, to.alignment),
        (GL_UNPACK_ROW_LENGTH, from.row_length, to.row_length),
        (GL_UNPACK_SKIP_ROWS, from.skip_rows, to.skip_rows),
        (GL_UNPACK_SKIP_PIXELS, from.skip_pixels, to.skip_pixels),
        (
            GL_UNPACK_LSB_FIRST,
            from.lsb_first as i32,
            to.lsb_first as i32,
        ),
        (
            GL_UNPACK_SWAP_BYTES,
            from.swap_bytes as i32,
            to.swap_bytes as i32,
        ),
    ];
    for (pname, a, b) in pairs {
        if a != b {
            // SAFETY: plain value call into the GL.
            unsafe { glPixelStorei(pname, b) };
        }
    }
}

/// Uploads mipmap levels through glTexImage2D, tracking the unpack state it set.
struct GlSink {
    target: GLenum,
    internal_format: GLint,
    format: GLenum,
    type_: GLenum,
    current: PixelStore,
}

impl mipmap::MipmapSink for GlSink {
    fn tex_image_2d(
        &mut self,
        level: i32,
        width: i32,
        height: i32,
        format: GLenum,
        type_: GLenum,
        data: &[u8],
        store: &PixelStore,
    ) {
        set_unpack(&self.current, store);
        self.current = *store;
        // SAFETY: `data` spans the image under `store` (the caller's own slice for the
        // caller's modes, or a tightly packed buffer we built for `PixelStore::packed()`),
        // and the GL reads it only during this call.
        unsafe {
            glTexImage2D(
                self.target,
                level,
                self.internal_format,
                width,
                height,
                0,
                format,
                type_,
                data.as_ptr() as *const c_void,
            )
        };
    }

    fn level_one_fits(&mut self, width: i32, height: i32) -> bool {
        let proxy = match self.target {
            GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z => {
                GL_PROXY_TEXTURE_CUBE_MAP
            }
            _ => GL_PROXY_TEXTURE_2D,
        };
        let mut w: GLint = 0;
        // SAFETY: a NULL image is valid for a proxy target (no pixels are read), and
        // glGetTexLevelParameteriv writes one GLint to `w`.
        unsafe {
            glTexImage2D(
                proxy,
                1,
                self.internal_format,
                width,
                height,
                0,
                self.format,
                self.type_,
                std::ptr::null(),
            );
            glGetTexLevelParameteriv(proxy, 1, GL_TEXTURE_WIDTH, &mut w);
        }
        w != 0
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluPerspective(
    fovy: GLdouble,
    aspect: GLdouble,
    z_near: GLdouble,
    z_far: GLdouble,
) {
    guard((), || {
        if let Some(m) = perspective_matrix(fovy, aspect, z_near, z_far) {
            // SAFETY: `m` is 16 doubles, read during the call.
            unsafe { glMultMatrixd(m.as_ptr()) };
        }
    })
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn gluLookAt(
    eyex: GLdouble,
    eyey: GLdouble,
    eyez: GLdouble,
    centerx: GLdouble,
    centery: GLdouble,
    centerz: GLdouble,
    upx: GLdouble,
    upy: GLdouble,
    upz: GLdouble,
) {
    guard((), || {
        let m = look_at_matrix(eyex, eyey, eyez, centerx, centery, centerz, upx, upy, upz);
        // SAFETY: `m` is 16 floats, read during the call; glTranslated takes values.
        unsafe {
            glMultMatrixf(m.as_ptr());
            glTranslated(-eyex, -eyey, -eyez);
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluOrtho2D(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble) {
    guard((), || {
        // SAFETY: plain value call into the GL.
        unsafe { glOrtho(left, right, bottom, top, -1.0, 1.0) }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluErrorString(error: GLenum) -> *const GLubyte {
    guard(std::ptr::null(), || {
        error_string(error).map_or(std::ptr::null(), |s| s.as_ptr() as *const GLubyte)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluGetString(name: GLenum) -> *const GLubyte {
    guard(std::ptr::null(), || {
        get_string(name).map_or(std::ptr::null(), |s| s.as_ptr() as *const GLubyte)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluCheckExtension(
    ext_name: *const GLubyte,
    ext_string: *const GLubyte,
) -> GLboolean {
    guard(GL_FALSE_B, || {
        if ext_name.is_null() || ext_string.is_null() {
            return GL_FALSE_B;
        }
        // SAFETY: both are non-NULL and, by the GLU contract, NUL-terminated strings
        // that stay valid for the call.
        let (name, list) = unsafe {
            (
                CStr::from_ptr(ext_name as *const c_char),
                CStr::from_ptr(ext_string as *const c_char),
            )
        };
        check_extension(name.to_bytes(), list.to_bytes()) as GLboolean
    })
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn gluScaleImage(
    format: GLenum,
    width_in: GLsizei,
    height_in: GLsizei,
    type_in: GLenum,
    data_in: *const c_void,
    width_out: GLsizei,
    height_out: GLsizei,
    type_out: GLenum,
    data_out: *mut c_void,
) -> GLint {
    guard(GLU_OUT_OF_MEMORY as GLint, || {
        match mipmap::check_scale_args(
            format, width_in, height_in, type_in, width_out, height_out, type_out,
        ) {
            Ok(false) => return 0,
            Err(e) => return e as GLint,
            Ok(true) => {}
        }
        if data_in.is_null() || data_out.is_null() {
            return GLU_INVALID_VALUE as GLint;
        }
        let unpack = current_store(false);
        let pack = current_store(true);
        let (Some(n_in), Some(n_out)) = (
            mipmap::glu_image_bytes(width_in, height_in, format, type_in, &unpack),
            mipmap::glu_image_bytes(width_out, height_out, format, type_out, &pack),
        ) else {
            return GLU_OUT_OF_MEMORY as GLint;
        };
        // SAFETY: the caller passes images of these sizes and types under the current
        // pixel store modes; `glu_image_bytes` is exactly the span GLU reads/writes.
        let (src, dst) = unsafe {
            (
                std::slice::from_raw_parts(data_in as *const u8, n_in),
                std::slice::from_raw_parts_mut(data_out as *mut u8, n_out),
            )
        };
        match mipmap::scale_image(
            format, width_in, height_in, type_in, src, width_out, height_out, type_out, dst,
            &unpack, &pack,
        ) {
            Ok(()) => 0,
            Err(e) => e as GLint,
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluBuild2DMipmaps(
    target: GLenum,
    internal_format: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const c_void,
) -> GLint {
    guard(GLU_OUT_OF_MEMORY as GLint, || {
        if let Err(e) = mipmap::check_mipmap_args(format, type_) {
            return e as GLint;
        }
        if width < 1 || height < 1 || data.is_null() {
            return GLU_INVALID_VALUE as GLint;
        }
        let unpack = current_store(false);
        let Some(n) = mipmap::glu_image_bytes(width, height, format, type_, &unpack) else {
            return GLU_OUT_OF_MEMORY as GLint;
        };
        // SAFETY: the caller's image is `width × height` groups of `format`/`type_`
        // under the current unpack modes, which span exactly `n` bytes.
        let src = unsafe { std::slice::from_raw_parts(data as *const u8, n) };
        let max_size = get_int(GL_MAX_TEXTURE_SIZE, 1);
        let mut sink = GlSink {
            target,
            internal_format,
            format,
            type_,
            current: unpack,
        };
        let r = mipmap::build_2d_mipmaps(
            width, height, format, type_, src, &unpack, max_size, &mut sink,
        );
        set_unpack(&sink.current, &unpack);
        match r {
            Ok(()) => 0,
            Err(e) => e as GLint,
        }
    })
}

/// Reads a caller's 4×4 matrix; `None` for NULL.
///
/// # Safety
/// `p` is NULL or points to 16 readable doubles.
unsafe fn read_matrix(p: *const GLdouble) -> Option<[f64; 16]> {
    // SAFETY: non-NULL `p` points to 16 doubles by the GLU contract (caller's promise).
    (!p.is_null()).then(|| unsafe { std::ptr::read_unaligned(p as *const [f64; 16]) })
}

/// Reads a caller's viewport; `None` for NULL.
///
/// # Safety
/// `p` is NULL or points to 4 readable GLints.
unsafe fn read_viewport(p: *const GLint) -> Option<[i32; 4]> {
    // SAFETY: non-NULL `p` points to 4 GLints by the GLU contract (caller's promise).
    (!p.is_null()).then(|| unsafe { std::ptr::read_unaligned(p as *const [i32; 4]) })
}

/// Writes `vals` through the caller's output pointers; false if any is NULL.
///
/// # Safety
/// Each pointer is NULL or points to a writable double.
unsafe fn write_out(ptrs: &[*mut GLdouble], vals: &[f64]) -> bool {
    if ptrs.iter().any(|p| p.is_null()) {
        return false;
    }
    for (&p, &v) in ptrs.iter().zip(vals) {
        // SAFETY: checked non-NULL above; writable by the caller's promise.
        unsafe { p.write_unaligned(v) };
    }
    true
}

/// The body gluProject, gluUnProject and gluUnProject4 share: read the matrices and the
/// viewport, compute, write the results; GL_FALSE for NULL input or output pointers and
/// for what `f` cannot compute (a singular matrix, w = 0).
///
/// # Safety
/// The matrices are NULL or 16 doubles, the viewport NULL or 4 GLints, the outputs NULL
/// or writable doubles.
unsafe fn transform_call(
    model: *const GLdouble,
    proj: *const GLdouble,
    viewport: *const GLint,
    out: &[*mut GLdouble],
    f: impl FnOnce(&[f64; 16], &[f64; 16], &[i32; 4]) -> Option<Vec<f64>>,
) -> GLint {
    guard(GL_FALSE as GLint, || {
        // SAFETY: the GLU contract: 16 doubles, 16 doubles, 4 ints (or NULL, refused).
        let (Some(m), Some(p), Some(v)) = (
            unsafe { read_matrix(model) },
            unsafe { read_matrix(proj) },
            unsafe { read_viewport(viewport) },
        ) else {
            return GL_FALSE as GLint;
        };
        match f(&m, &p, &v) {
            // SAFETY: the outputs are the caller's writable doubles (NULL refused).
            Some(r) => (unsafe { write_out(out, &r) }) as GLint,
            None => GL_FALSE as GLint,
        }
    })
}

/// # Safety
/// The matrices are NULL or 16 doubles, the viewport NULL or 4 GLints, the outputs
/// NULL or writable doubles.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluProject(
    objx: GLdouble,
    objy: GLdouble,
    objz: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    viewport: *const GLint,
    winx: *mut GLdouble,
    winy: *mut GLdouble,
    winz: *mut GLdouble,
) -> GLint {
    // SAFETY: forwarded GLU contract.
    unsafe {
        transform_call(model, proj, viewport, &[winx, winy, winz], |m, p, v| {
            project::project([objx, objy, objz], m, p, v).map(|w| w.to_vec())
        })
    }
}

/// # Safety
/// The matrices are NULL or 16 doubles, the viewport NULL or 4 GLints, the outputs
/// NULL or writable doubles.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluUnProject(
    winx: GLdouble,
    winy: GLdouble,
    winz: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    viewport: *const GLint,
    objx: *mut GLdouble,
    objy: *mut GLdouble,
    objz: *mut GLdouble,
) -> GLint {
    // SAFETY: forwarded GLU contract.
    unsafe {
        transform_call(model, proj, viewport, &[objx, objy, objz], |m, p, v| {
            project::unproject([winx, winy, winz], m, p, v).map(|o| o.to_vec())
        })
    }
}

/// # Safety
/// The matrices are NULL or 16 doubles, the viewport NULL or 4 GLints, the outputs
/// NULL or writable doubles.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluUnProject4(
    winx: GLdouble,
    winy: GLdouble,
    winz: GLdouble,
    clipw: GLdouble,
    model: *const GLdouble,
    proj: *const GLdouble,
    viewport: *const GLint,
    near_val: GLdouble,
    far_val: GLdouble,
    objx: *mut GLdouble,
    objy: *mut GLdouble,
    objz: *mut GLdouble,
    objw: *mut GLdouble,
) -> GLint {
    // SAFETY: forwarded GLU contract.
    unsafe {
        transform_call(
            model,
            proj,
            viewport,
            &[objx, objy, objz, objw],
            |m, p, v| {
                project::unproject4([winx, winy, winz], clipw, m, p, v, near_val, far_val)
                    .map(|o| o.to_vec())
            },
        )
    }
}

/// # Safety
/// `viewport` is NULL or points to 4 GLints.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluPickMatrix(
    x: GLdouble,
    y: GLdouble,
    deltax: GLdouble,
    deltay: GLdouble,
    viewport: *mut GLint,
) {
    guard((), || {
        // SAFETY: NULL or 4 GLints by the GLU contract.
        let Some(v) = (unsafe { read_viewport(viewport) }) else {
            return;
        };
        if let Some((t, s)) = project::pick_matrix(x, y, deltax, deltay, &v) {
            // SAFETY: plain value calls into the GL.
            unsafe {
                glTranslatef(t[0], t[1], t[2]);
                glScalef(s[0], s[1], s[2]);
            }
        }
    })
}

/// Sends a quadric's commands to the GL.
struct GlEmit;

impl quadric::Emit for GlEmit {
    fn begin(&mut self, mode: GLenum) {
        // SAFETY: plain value call into the GL.
        unsafe { glBegin(mode) }
    }
    fn end(&mut self) {
        // SAFETY: plain call into the GL.
        unsafe { glEnd() }
    }
    fn vertex(&mut self, x: f32, y: f32, z: f32) {
        // SAFETY: plain value call into the GL.
        unsafe { glVertex3f(x, y, z) }
    }
    fn normal(&mut self, x: f32, y: f32, z: f32) {
        // SAFETY: plain value call into the GL.
        unsafe { glNormal3f(x, y, z) }
    }
    fn tex_coord(&mut self, s: f32, t: f32) {
        // SAFETY: plain value call into the GL.
        unsafe { glTexCoord2f(s, t) }
    }
}

/// The C handle of a quadric: the boxed state.
pub type GLUquadric = quadric::Quadric;

/// Runs `f` on the quadric behind `q` (nothing for NULL), then reports its error
/// through the quadric's GLU_ERROR callback.
fn with_quadric(q: *mut GLUquadric, f: impl FnOnce(&mut GLUquadric) -> Result<(), GLenum>) {
    guard((), || {
        // SAFETY: a non-NULL `q` is a pointer gluNewQuadric returned and the caller has
        // not deleted (the GLU contract); nothing else borrows it during this call.
        let Some(q) = (unsafe { q.as_mut() }) else {
            return;
        };
        if let Err(code) = f(q)
            && let Some(cb) = q.error_callback
        {
            // SAFETY: the application registered `cb` as its GLU_ERROR callback, a
            // function taking the error code.
            unsafe { cb(code) };
        }
    })
}

fn quadric_enum(value: GLenum, allowed: &[GLenum], field: &mut GLenum) -> Result<(), GLenum> {
    if allowed.contains(&value) {
        *field = value;
        Ok(())
    } else {
        Err(GLU_INVALID_ENUM)
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn gluNewQuadric() -> *mut GLUquadric {
    guard(std::ptr::null_mut(), || {
        Box::into_raw(Box::new(quadric::Quadric::default()))
    })
}

/// # Safety
/// `q` is NULL or a quadric from gluNewQuadric not yet deleted.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluDeleteQuadric(q: *mut GLUquadric) {
    guard((), || {
        if !q.is_null() {
            // SAFETY: a non-NULL `q` came from gluNewQuadric's Box::into_raw and is
            // deleted once (the GLU contract).
            drop(unsafe { Box::from_raw(q) });
        }
    })
}

/// The type C passes callbacks as (`_GLUfuncptr`).
pub type GluFuncPtr = Option<unsafe extern "C" fn()>;

#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricCallback(q: *mut GLUquadric, which: GLenum, f: GluFuncPtr) {
    with_quadric(q, |q| {
        if which != quadric::GLU_ERROR {
            return Err(GLU_INVALID_ENUM);
        }
        // SAFETY: GLU_ERROR callbacks take one GLenum; the application cast its
        // function to _GLUfuncptr as the GLU API requires, so casting back restores it.
        q.error_callback = f.map(|f| unsafe {
            std::mem::transmute::<unsafe extern "C" fn(), unsafe extern "C" fn(GLenum)>(f)
        });
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricNormals(q: *mut GLUquadric, normals: GLenum) {
    use quadric::{GLU_FLAT, GLU_NONE, GLU_SMOOTH};
    with_quadric(q, |q| {
        quadric_enum(normals, &[GLU_SMOOTH, GLU_FLAT, GLU_NONE], &mut q.normals)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricTexture(q: *mut GLUquadric, texture_coords: GLboolean) {
    with_quadric(q, |q| {
        q.texture = texture_coords != 0;
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricOrientation(q: *mut GLUquadric, orientation: GLenum) {
    use quadric::{GLU_INSIDE, GLU_OUTSIDE};
    with_quadric(q, |q| {
        quadric_enum(orientation, &[GLU_OUTSIDE, GLU_INSIDE], &mut q.orientation)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluQuadricDrawStyle(q: *mut GLUquadric, style: GLenum) {
    use quadric::{GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE};
    with_quadric(q, |q| {
        quadric_enum(
            style,
            &[GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE],
            &mut q.draw_style,
        )
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluSphere(q: *mut GLUquadric, radius: GLdouble, slices: GLint, stacks: GLint) {
    with_quadric(q, |q| q.sphere(&mut GlEmit, radius, slices, stacks))
}

#[unsafe(no_mangle)]
pub extern "C" fn gluCylinder(
    q: *mut GLUquadric,
    base: GLdouble,
    top: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    with_quadric(q, |q| {
        q.cylinder(&mut GlEmit, base, top, height, slices, stacks)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn gluDisk(
    q: *mut GLUquadric,
    inner: GLdouble,
    outer: GLdouble,
    slices: GLint,
    loops: GLint,
) {
    with_quadric(q, |q| q.disk(&mut GlEmit, inner, outer, slices, loops))
}

#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn gluPartialDisk(
    q: *mut GLUquadric,
    inner: GLdouble,
    outer: GLdouble,
    slices: GLint,
    loops: GLint,
    start: GLdouble,
    sweep: GLdouble,
) {
    with_quadric(q, |q| {
        q.partial_disk(&mut GlEmit, inner, outer, slices, loops, start, sweep)
    })
}

/// Uploads 1-D mipmap levels through glTexImage1D, tracking the unpack state it set.
struct GlSink1d {
    target: GLenum,
    internal_format: GLint,
    format: GLenum,
    type_: GLenum,
    current: PixelStore,
}

impl mipmap::Mipmap1dSink for GlSink1d {
    fn tex_image_1d(
        &mut self,
        level: i32,
        width: i32,
        format: GLenum,
        type_: GLenum,
        data: &[u8],
        store: &PixelStore,
    ) {
        set_unpack(&self.current, store);
        self.current = *store;
        // SAFETY: `data` is a tightly packed row of `width` groups that the GL reads
        // only during this call.
        unsafe {
            glTexImage1D(
                self.target,
                level,
                self.internal_format,
                width,
                0,
                format,
                type_,
                data.as_ptr() as *const c_void,
            )
        };
    }

    fn level_one_fits(&mut self, width: i32) -> bool {
        let mut w: GLint = 0;
        // SAFETY: a NULL image is valid for a proxy target, and glGetTexLevelParameteriv
        // writes one GLint to `w`.
        unsafe {
            glTexImage1D(
                GL_PROXY_TEXTURE_1D,
                1,
                self.internal_format,
                width,
                0,
                self.format,
                self.type_,
                std::ptr::null(),
            );
            glGetTexLevelParameteriv(GL_PROXY_TEXTURE_1D, 1, GL_TEXTURE_WIDTH, &mut w);
        }
        w != 0
    }
}

/// The caller's image of `width × height` groups as a slice, after the argument
/// checks every gluBuild* call makes first.
///
/// # Safety
/// `data` is NULL or points to such an image under the current unpack modes.
unsafe fn user_image<'a>(
    width: i32,
    height: i32,
    format: GLenum,
    type_: GLenum,
    data: *const c_void,
    unpack: &PixelStore,
) -> Result<&'a [u8], GLint> {
    mipmap::check_mipmap_args(format, type_).map_err(|e| e as GLint)?;
    if width < 1 || height < 1 || data.is_null() {
        return Err(GLU_INVALID_VALUE as GLint);
    }
    let n = mipmap::glu_image_bytes(width, height, format, type_, unpack)
        .ok_or(GLU_OUT_OF_MEMORY as GLint)?;
    // SAFETY: the caller's image spans exactly `n` bytes under `unpack`.
    Ok(unsafe { std::slice::from_raw_parts(data as *const u8, n) })
}

fn glu_result(r: Result<(), GLenum>) -> GLint {
    r.map_or_else(|e| e as GLint, |()| 0)
}

/// # Safety
/// `data` is NULL or a `width`-group image of `format`/`type_` under the current
/// unpack modes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn gluBuild1DMipmaps(
    target: GLenum,
    internal_format: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const c_void,
) -> GLint {
    guard(GLU_OUT_OF_MEMORY as GLint, || {
        let unpack = current_store(false);
        // SAFETY: the caller's promise.
        let src = match unsafe { user_image(width, 1, format, type_, data, &unpack) } {
            Ok(s) => s,
            Err(e) => return e,
        };
        let mut sink = GlSink1d {
            target,
            internal_format,
            format,
            type_,
            current: unpack,
        };
        let r = mipmap::build_1d_mipmaps(width, format, type_, src, &unpack, &mut sink);
        set_unpack(&sink.current, &unpack);
        glu_result(r)
    })
}

/// # Safety
/// As [`gluBuild1DMipmaps`].
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluBuild1DMipmapLevels(
    target: GLenum,
    internal_format: GLint,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    level: GLint,
    base: GLint,
    max: GLint,
    data: *const c_void,
) -> GLint {
    guard(GLU_OUT_OF_MEMORY as GLint, || {
        let unpack = current_store(false);
        // SAFETY: the caller's promise.
        let src = match unsafe { user_image(width, 1, format, type_, data, &unpack) } {
            Ok(s) => s,
            Err(e) => return e,
        };
        let mut sink = GlSink1d {
            target,
            internal_format,
            format,
            type_,
            current: unpack,
        };
        let lv = mipmap::LevelRange {
            user: level,
            base,
            max,
        };
        let r = mipmap::build_1d_mipmap_levels(width, format, type_, lv, src, &unpack, &mut sink);
        set_unpack(&sink.current, &unpack);
        glu_result(r)
    })
}

/// # Safety
/// `data` is NULL or a `width × height` image of `format`/`type_` under the current
/// unpack modes.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluBuild2DMipmapLevels(
    target: GLenum,
    internal_format: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    level: GLint,
    base: GLint,
    max: GLint,
    data: *const c_void,
) -> GLint {
    guard(GLU_OUT_OF_MEMORY as GLint, || {
        let unpack = current_store(false);
        // SAFETY: the caller's promise.
        let src = match unsafe { user_image(width, height, format, type_, data, &unpack) } {
            Ok(s) => s,
            Err(e) => return e,
        };
        let mut sink = GlSink {
            target,
            internal_format,
            format,
            type_,
            current: unpack,
        };
        let lv = mipmap::LevelRange {
            user: level,
            base,
            max,
        };
        let r = mipmap::build_2d_mipmap_levels(
            width, height, format, type_, lv, src, &unpack, &mut sink,
        );
        set_unpack(&sink.current, &unpack);
        glu_result(r)
    })
}

/// Uploads 3-D mipmap levels through glTexImage3D, tracking the unpack state it set.
struct GlSink3d {
    target: GLenum,
    internal_format: GLint,
    format: GLenum,
    type_: GLenum,
    current: PixelStore,
}

impl mipmap3d::Mipmap3dSink for GlSink3d {
    fn tex_image_3d(
        &mut self,
        level: i32,
        width: i32,
        height: i32,
        depth: i32,
        format: GLenum,
        type_: GLenum,
        data: &[u8],
        store: &PixelStore,
    ) {
        set_unpack(&self.current, store);
        self.current = *store;
        // SAFETY: `data` is a tightly packed volume of width × height × depth groups
        // that the GL reads only during this call.
        unsafe {
            glTexImage3D(
                self.target,
                level,
                self.internal_format,
                width,
                height,
                depth,
                0,
                format,
                type_,
                data.as_ptr() as *const c_void,
            )
        };
    }

    fn level_one_fits(&mut self, width: i32, height: i32, depth: i32) -> bool {
        let mut w: GLint = 0;
        // SAFETY: a NULL image is valid for a proxy target, and glGetTexLevelParameteriv
        // writes one GLint to `w`.
        unsafe {
            glTexImage3D(
                GL_PROXY_TEXTURE_3D,
                1,
                self.internal_format,
                width,
                height,
                depth,
                0,
                self.format,
                self.type_,
                std::ptr::null(),
            );
            glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 1, GL_TEXTURE_WIDTH, &mut w);
        }
        w != 0
    }
}

/// Run a 3-D builder: read the caller's volume under the unpack modes (with
/// IMAGE_HEIGHT and SKIP_IMAGES), send the levels tightly packed, and leave every
/// unpack mode as it was.
///
/// # Safety
/// `data` is NULL or a `width × height × depth` image of `format`/`type_` under the
/// current unpack modes.
#[allow(clippy::too_many_arguments)]
unsafe fn build_3d(
    target: GLenum,
    internal_format: GLint,
    size: [GLsizei; 3],
    format: GLenum,
    type_: GLenum,
    levels: Option<mipmap::LevelRange>,
    data: *const c_void,
) -> GLint {
    if let Err(e) = mipmap::check_mipmap_args(format, type_) {
        return e as GLint;
    }
    if size.iter().any(|&v| v < 1) || data.is_null() {
        return GLU_INVALID_VALUE as GLint;
    }
    let mut unpack = current_store(false);
    unpack.image_height = get_int(GL_UNPACK_IMAGE_HEIGHT, 0).max(0);
    unpack.skip_images = get_int(GL_UNPACK_SKIP_IMAGES, 0).max(0);
    let Ok(n) = crate::pixel::image_bytes(size[0], size[1], size[2], format, type_, &unpack) else {
        return GLU_INVALID_ENUM as GLint;
    };
    // SAFETY: the caller's volume spans exactly `n` bytes under `unpack`.
    let src = unsafe { std::slice::from_raw_parts(data as *const u8, n) };
    // The levels are tight: no images skipped, no image height of the caller's.
    // SAFETY: plain value calls into the GL.
    unsafe {
        glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
        glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    }
    let plain = PixelStore {
        image_height: 0,
        skip_images: 0,
        ..unpack
    };
    let mut sink = GlSink3d {
        target,
        internal_format,
        format,
        type_,
        current: plain,
    };
    let [w, h, d] = size;
    let r = match levels {
        None => mipmap3d::build_3d_mipmaps(w, h, d, format, type_, src, &unpack, &mut sink),
        Some(lv) => {
            mipmap3d::build_3d_mipmap_levels(w, h, d, format, type_, lv, src, &unpack, &mut sink)
        }
    };
    set_unpack(&sink.current, &plain);
    // SAFETY: plain value calls into the GL.
    unsafe {
        glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, unpack.image_height);
        glPixelStorei(GL_UNPACK_SKIP_IMAGES, unpack.skip_images);
    }
    glu_result(r)
}

/// # Safety
/// `data` is NULL or a `width × height × depth` image of `format`/`type_` under the
/// current unpack modes.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluBuild3DMipmaps(
    target: GLenum,
    internal_format: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const c_void,
) -> GLint {
    guard(GLU_OUT_OF_MEMORY as GLint, || {
        // SAFETY: the caller's promise.
        unsafe {
            build_3d(
                target,
                internal_format,
                [width, height, depth],
                format,
                type_,
                None,
                data,
            )
        }
    })
}

/// # Safety
/// As for gluBuild3DMipmaps.
#[unsafe(no_mangle)]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn gluBuild3DMipmapLevels(
    target: GLenum,
    internal_format: GLint,
    width: GLsizei,
    height: GLsizei,
    depth: GLsizei,
    format: GLenum,
    type_: GLenum,
    level: GLint,
    base: GLint,
    max: GLint,
    data: *const c_void,
) -> GLint {
    guard(GLU_OUT_OF_MEMORY as GLint, || {
        let lv = mipmap::LevelRange {
            user: level,
            base,
            max,
        };
        // SAFETY: the caller's promise.
        unsafe {
            build_3d(
                target,
                internal_format,
                [width, height, depth],
                format,
                type_,
                Some(lv),
                data,
            )
        }
    })
}

#[cfg(test)]
mod tests;
