//! GLU 1.3 front end: the C-ABI `glu*` exports. They call the GL through its own C ABI
//! (the `gl*` symbols the ffi layer exports from this same library), the way SGI's
//! libGLU calls libGL. All arithmetic lives in safe functions (`mipmap`, the matrix
//! builders below) that tests drive without a context; `unsafe` is only the pointer →
//! slice conversion in the exports and the GL calls themselves.

pub mod mipmap;
pub mod project;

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
/// GLU_EXTENSIONS: softgl's GLU implements no GLU extensions (no NURBS tessellator,
/// no object-space tessellation), so it claims none.
pub const EXTENSIONS_STRING: &CStr = c"";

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

macro_rules! nurbs_errors {
    ($($n:literal)*) => { [$( {
        const S: &str = concat!("NURBS error ", $n, "\0");
        match CStr::from_bytes_with_nul(S.as_bytes()) { Ok(s) => s, Err(_) => c"NURBS error" }
    }, )*] };
}

static NURBS_ERRORS: [&CStr; 37] = nurbs_errors!(
    1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33
    34 35 36 37
);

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
    fn glGetTexLevelParameteriv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLint);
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

#[cfg(test)]
mod tests;
