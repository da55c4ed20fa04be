//! `softgl info`: what glxinfo prints about a GL, for softgl through an OSMesa context of
//! its own — the strings, the implementation limits and the buffer bits.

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
    Ok(s)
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
