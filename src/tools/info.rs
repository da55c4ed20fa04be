//! `softgl info`: what glxinfo prints about a GL, for softgl through an OSMesa context of
//! its own — the strings, the implementation limits and the buffer bits — then what
//! softgl's EGL answers with no window system, and which libglvnd dispatchers, vendor
//! libraries and EGL vendor files a program started from here would find.

use std::ffi::CStr;

use crate::commands::get::Val;
use crate::context::with_current;
use crate::ffi::get::glGetString;
use crate::gl::*;
use crate::osmesa::*;

/// The implementation-dependent limits (spec tables 6.28–6.30), as `glxinfo -l` lists them.
const LIMITS: &[(&str, GLenum)] = &[
    ("GL_MAX_TEXTURE_SIZE", GL_MAX_TEXTURE_SIZE),
    ("GL_MAX_3D_TEXTURE_SIZE", GL_MAX_3D_TEXTURE_SIZE),
    ("GL_MAX_CUBE_MAP_TEXTURE_SIZE", GL_MAX_CUBE_MAP_TEXTURE_SIZE),
    ("GL_MAX_TEXTURE_UNITS", GL_MAX_TEXTURE_UNITS),
    ("GL_MAX_TEXTURE_LOD_BIAS", GL_MAX_TEXTURE_LOD_BIAS),
    ("GL_MAX_LIGHTS", GL_MAX_LIGHTS),
    ("GL_MAX_CLIP_PLANES", GL_MAX_CLIP_PLANES),
    ("GL_MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH),
    (
        "GL_MAX_PROJECTION_STACK_DEPTH",
        GL_MAX_PROJECTION_STACK_DEPTH,
    ),
    ("GL_MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH),
    ("GL_MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH),
    (
        "GL_MAX_CLIENT_ATTRIB_STACK_DEPTH",
        GL_MAX_CLIENT_ATTRIB_STACK_DEPTH,
    ),
    ("GL_MAX_NAME_STACK_DEPTH", GL_MAX_NAME_STACK_DEPTH),
    ("GL_MAX_LIST_NESTING", GL_MAX_LIST_NESTING),
    ("GL_MAX_EVAL_ORDER", GL_MAX_EVAL_ORDER),
    ("GL_MAX_PIXEL_MAP_TABLE", GL_MAX_PIXEL_MAP_TABLE),
    ("GL_MAX_VIEWPORT_DIMS", GL_MAX_VIEWPORT_DIMS),
    ("GL_MAX_ELEMENTS_VERTICES", GL_MAX_ELEMENTS_VERTICES),
    ("GL_MAX_ELEMENTS_INDICES", GL_MAX_ELEMENTS_INDICES),
    ("GL_SUBPIXEL_BITS", GL_SUBPIXEL_BITS),
    ("GL_ALIASED_POINT_SIZE_RANGE", GL_ALIASED_POINT_SIZE_RANGE),
    ("GL_SMOOTH_POINT_SIZE_RANGE", GL_SMOOTH_POINT_SIZE_RANGE),
    (
        "GL_SMOOTH_POINT_SIZE_GRANULARITY",
        GL_SMOOTH_POINT_SIZE_GRANULARITY,
    ),
    ("GL_ALIASED_LINE_WIDTH_RANGE", GL_ALIASED_LINE_WIDTH_RANGE),
    ("GL_SMOOTH_LINE_WIDTH_RANGE", GL_SMOOTH_LINE_WIDTH_RANGE),
    (
        "GL_SMOOTH_LINE_WIDTH_GRANULARITY",
        GL_SMOOTH_LINE_WIDTH_GRANULARITY,
    ),
    ("GL_SAMPLE_BUFFERS", GL_SAMPLE_BUFFERS),
    ("GL_SAMPLES", GL_SAMPLES),
];

/// The framebuffer's bits (table 6.34).
const BUFFER_BITS: &[(&str, GLenum)] = &[
    ("GL_RED_BITS", GL_RED_BITS),
    ("GL_GREEN_BITS", GL_GREEN_BITS),
    ("GL_BLUE_BITS", GL_BLUE_BITS),
    ("GL_ALPHA_BITS", GL_ALPHA_BITS),
    ("GL_DEPTH_BITS", GL_DEPTH_BITS),
    ("GL_STENCIL_BITS", GL_STENCIL_BITS),
    ("GL_ACCUM_RED_BITS", GL_ACCUM_RED_BITS),
    ("GL_ACCUM_GREEN_BITS", GL_ACCUM_GREEN_BITS),
    ("GL_ACCUM_BLUE_BITS", GL_ACCUM_BLUE_BITS),
    ("GL_ACCUM_ALPHA_BITS", GL_ACCUM_ALPHA_BITS),
    ("GL_INDEX_BITS", GL_INDEX_BITS),
    ("GL_AUX_BUFFERS", GL_AUX_BUFFERS),
    ("GL_DOUBLEBUFFER", GL_DOUBLEBUFFER),
    ("GL_STEREO", GL_STEREO),
];

/// glGetString's answer, or a note that there is none.
fn string(name: GLenum) -> String {
    let p = glGetString(name);
    if p.is_null() {
        return "(none)".into();
    }
    // SAFETY: a non-NULL glGetString result points at a static NUL-terminated string.
    unsafe { CStr::from_ptr(p.cast()) }
        .to_string_lossy()
        .into_owned()
}

/// A state's values as glGetFloatv would print them: integers without a fraction.
fn values(pname: GLenum) -> String {
    match with_current(None, |c| c.get(pname)) {
        Some(v) if !v.is_empty() => v
            .into_iter()
            .map(|v| {
                let f = Val::as_f64(v);
                if f.fract() == 0.0 && f.abs() < 1e15 {
                    format!("{}", f as i64)
                } else {
                    // The state is single precision: print it so, as glGetFloatv gives it.
                    format!("{}", f as f32)
                }
            })
            .collect::<Vec<_>>()
            .join(", "),
        _ => "(not a state softgl answers)".into(),
    }
}

/// The extension names wrapped as glxinfo does: comma-separated, lines under 80 columns.
fn wrapped(list: &str) -> String {
    let mut out = String::new();
    let mut line = String::from("   ");
    let names: Vec<&str> = list.split_whitespace().collect();
    for (i, n) in names.iter().enumerate() {
        let item = if i + 1 < names.len() {
            format!(" {n},")
        } else {
            format!(" {n}")
        };
        if line.len() + item.len() > 79 && line.len() > 3 {
            out += &line;
            out.push('\n');
            line = String::from("   ");
        }
        line += &item;
    }
    if line.len() > 3 {
        out += &line;
        out.push('\n');
    }
    out
}

/// Creates an OSMesa context (RGBA, 24-bit depth, 8-bit stencil, 16-bit accumulation),
/// makes it current on a 1×1 buffer and reports what it answers; the context is destroyed
/// before returning.
pub fn report() -> Result<String, String> {
    let (depth, stencil, accum) = (24, 8, 16);
    let ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, std::ptr::null_mut());
    if ctx.is_null() {
        return Err("OSMesaCreateContextExt failed".into());
    }
    let mut pixel = [0u8; 4];
    if OSMesaMakeCurrent(ctx, pixel.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 1, 1) == 0 {
        OSMesaDestroyContext(ctx);
        return Err("OSMesaMakeCurrent failed".into());
    }
    let mut s = String::new();
    s += &format!(
        "softgl through OSMesa (OSMESA_RGBA, {depth}-bit depth, {stencil}-bit stencil, \
         {accum}-bit accumulation requested)\n"
    );
    s += &format!("OpenGL vendor string: {}\n", string(GL_VENDOR));
    s += &format!("OpenGL renderer string: {}\n", string(GL_RENDERER));
    s += &format!("OpenGL version string: {}\n", string(GL_VERSION));
    s += "OpenGL extensions:\n";
    s += &wrapped(&string(GL_EXTENSIONS));
    s += "OpenGL limits:\n";
    for (name, pname) in LIMITS {
        s += &format!("    {name} = {}\n", values(*pname));
    }
    s += "Buffer bits:\n";
    for (name, pname) in BUFFER_BITS {
        s += &format!("    {name} = {}\n", values(*pname));
    }
    OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
    OSMesaDestroyContext(ctx);
    s += &egl_report();
    s += &glvnd_report();
    Ok(s)
}

/// A C string from EGL, or a note that there is none.
fn c_string(p: *const std::ffi::c_char) -> String {
    if p.is_null() {
        return "(none)".into();
    }
    // SAFETY: EGL's strings are static and NUL-terminated.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

/// softgl's EGL on its device platform (the display MUJOCO_GL=egl uses).
fn egl_report() -> String {
    use crate::egl::consts::*;
    use crate::egl::*;
    let mut s = String::from("EGL (softgl's, on EGL_PLATFORM_DEVICE_EXT):\n");
    s += &format!(
        "EGL client extensions: {}\n",
        c_string(eglQueryString(std::ptr::null_mut(), EGL_EXTENSIONS))
    );
    let mut dev: EGLDeviceEXT = std::ptr::null_mut();
    let mut n = 0;
    // SAFETY: out-pointers to locals, room for one device.
    let dpy = unsafe {
        eglQueryDevicesEXT(1, &mut dev, &mut n);
        eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT as u32, dev, std::ptr::null())
    };
    let (mut major, mut minor) = (0, 0);
    // SAFETY: out-pointers to locals.
    if dpy.is_null() || unsafe { eglInitialize(dpy, &mut major, &mut minor) } == 0 {
        s += "EGL display: not initialized\n";
        return s;
    }
    s += &format!(
        "EGL version: {major}.{minor} ({})\n",
        c_string(eglQueryString(dpy, EGL_VERSION))
    );
    s += &format!(
        "EGL client APIs: {}\n",
        c_string(eglQueryString(dpy, EGL_CLIENT_APIS))
    );
    s += &format!(
        "EGL display extensions: {}\n",
        c_string(eglQueryString(dpy, EGL_EXTENSIONS))
    );
    let mut configs = 0;
    // SAFETY: a NULL array asks for the count only.
    unsafe { eglGetConfigs(dpy, std::ptr::null_mut(), 0, &mut configs) };
    s += &format!("EGL configs: {configs}\n");
    eglTerminate(dpy);
    s
}

/// The folders the dynamic loader searches for a library name: LD_LIBRARY_PATH first,
/// then what `ldconfig -p` knows.
fn find_library(name: &str) -> Option<std::path::PathBuf> {
    let from_env = std::env::var("LD_LIBRARY_PATH").unwrap_or_default();
    for dir in from_env.split(':').filter(|d| !d.is_empty()) {
        let p = std::path::Path::new(dir).join(name);
        if p.exists() {
            return Some(p);
        }
    }
    let out = std::process::Command::new("ldconfig")
        .arg("-p")
        .output()
        .or_else(|_| {
            std::process::Command::new("/sbin/ldconfig")
                .arg("-p")
                .output()
        })
        .ok()?;
    String::from_utf8_lossy(&out.stdout).lines().find_map(|l| {
        let (lib, path) = l.trim().split_once(" => ")?;
        (lib.split_whitespace().next()? == name).then(|| std::path::PathBuf::from(path))
    })
}

/// libglvnd as a program would find it: its dispatchers, softgl's vendor libraries and
/// the EGL vendor files (`__EGL_VENDOR_LIBRARY_FILENAMES`, `__EGL_VENDOR_LIBRARY_DIRS`
/// or libglvnd's own folders).
fn glvnd_report() -> String {
    let mut s = String::from("glvnd:\n");
    let show = |p: Option<std::path::PathBuf>| {
        p.map_or("not found".to_string(), |p| {
            let real = p.canonicalize().unwrap_or(p.clone());
            if real == p {
                p.display().to_string()
            } else {
                format!("{} -> {}", p.display(), real.display())
            }
        })
    };
    for name in [
        "libGLdispatch.so.0",
        "libGLX.so.0",
        "libOpenGL.so.0",
        "libGL.so.1",
        "libEGL.so.1",
        "libGLESv1_CM.so.1",
    ] {
        s += &format!("{name}: {}\n", show(find_library(name)));
    }
    // libGLX loads libGLX_<vendor>.so.0 by name (its own folder, then the search path).
    for name in crate::tools::lecture::VENDOR_NAMES {
        s += &format!("{name}: {}\n", show(find_library(name)));
    }
    let files: Vec<std::path::PathBuf> = match std::env::var("__EGL_VENDOR_LIBRARY_FILENAMES") {
        Ok(f) if !f.is_empty() => f.split(':').map(std::path::PathBuf::from).collect(),
        _ => {
            let dirs = std::env::var("__EGL_VENDOR_LIBRARY_DIRS")
                .ok()
                .filter(|d| !d.is_empty())
                .unwrap_or_else(|| "/etc/glvnd/egl_vendor.d:/usr/share/glvnd/egl_vendor.d".into());
            let mut files = Vec::new();
            for dir in dirs.split(':') {
                if let Ok(rd) = std::fs::read_dir(dir) {
                    let mut v: Vec<_> = rd
                        .flatten()
                        .map(|e| e.path())
                        .filter(|p| p.extension().is_some_and(|e| e == "json"))
                        .collect();
                    v.sort();
                    files.extend(v);
                }
            }
            files
        }
    };
    if files.is_empty() {
        s += "EGL vendor files: none\n";
    }
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap_or_default();
        let lib = text
            .split("\"library_path\"")
            .nth(1)
            .and_then(|r| r.split('"').nth(1))
            .unwrap_or("(no library_path)");
        let mine = lib.contains("softgl");
        s += &format!(
            "EGL vendor file: {} ({lib}{})\n",
            f.display(),
            if mine { ", softgl" } else { "" }
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extensions_wrap_under_80_columns_and_keep_every_name() {
        let list = (0..40)
            .map(|i| format!("GL_EXT_name_{i}"))
            .collect::<Vec<_>>()
            .join(" ");
        let w = wrapped(&list);
        assert!(w.lines().all(|l| l.len() < 80 && l.starts_with("    ")));
        let back: Vec<&str> = w
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|n| !n.is_empty())
            .collect();
        assert_eq!(back, list.split(' ').collect::<Vec<_>>());
        assert_eq!(wrapped(""), "");
    }
}
