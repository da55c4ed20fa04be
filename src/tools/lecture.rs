//! Building and running the lecture's C programs (`examples/`) against softgl or Mesa.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// The names a program may load softgl by, all pointing at one file (so the dynamic
/// loader maps one object): Mesa's sonames, the link-time names and softgl's soname.
pub const LIBRARY_NAMES: &[&str] = &[
    "libOSMesa.so.8",
    "libOSMesa.so",
    "libGL.so.1",
    "libGL.so",
    "libGLU.so.1",
    "libGLU.so",
    "libEGL.so.1",
    "libEGL.so",
    "libOpenGL.so.0",
    "libOpenGL.so",
    // OpenGL ES 1.1 programs link libGLESv1_CM; its names are softgl's own.
    "libGLESv1_CM.so.1",
    "libGLESv1_CM.so",
    "libsoftgl.so.1",
];

/// Make `dir` a folder of `LIBRARY_NAMES` linking to `lib`.
pub fn make_names(lib: &Path, dir: &Path) -> Result<(), String> {
    let lib = lib
        .canonicalize()
        .map_err(|e| format!("{}: {e}", lib.display()))?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for n in LIBRARY_NAMES {
        link_atomically(&lib, &dir.join(n))?;
    }
    Ok(())
}

/// A name for a file beside `path` that no other caller (thread or process) uses.
fn temporary_beside(path: &Path) -> std::path::PathBuf {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.{}.{k}", std::process::id()))
}

/// `link` becomes a symlink to `target`, replacing what was there in one rename, so
/// that callers making the same folder at once (parallel tests) neither fail nor see
/// the name missing.
pub fn link_atomically(target: &Path, link: &Path) -> Result<(), String> {
    let tmp = temporary_beside(link);
    std::os::unix::fs::symlink(target, &tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, link).map_err(|e| format!("{}: {e}", link.display()))
}

/// `path` gets `contents` in one rename (readers see the old file or the whole new one).
fn write_atomically(path: &Path, contents: &str) -> Result<(), String> {
    let tmp = temporary_beside(path);
    std::fs::write(&tmp, contents).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}

/// The file names libglvnd loads a vendor by: `libGLX_<vendor>.so.0` (chosen with
/// `__GLX_VENDOR_LIBRARY_NAME`) and `libEGL_<vendor>.so.0` (named by a JSON file).
pub const VENDOR_NAMES: &[&str] = &["libGLX_softgl.so.0", "libEGL_softgl.so.0"];

/// The EGL vendor file libglvnd reads (`egl_vendor.d/50_softgl.json`) for a vendor
/// library at `library` (an absolute path).
pub fn egl_vendor_json(library: &Path) -> String {
    format!(
        "{{\n    \"file_format_version\" : \"1.0.0\",\n    \"ICD\" : {{\n        \"library_path\" : \"{}\"\n    }}\n}}\n",
        library.display()
    )
}

/// Make `dir` a folder of softgl's glvnd vendor libraries (`VENDOR_NAMES`, linking to
/// `lib`) and its EGL vendor file `50_softgl.json`: with `dir` on LD_LIBRARY_PATH and
/// `__GLX_VENDOR_LIBRARY_NAME=softgl` (GLX) or `__EGL_VENDOR_LIBRARY_FILENAMES=` the
/// JSON file (EGL), the system's libglvnd loads softgl. Returns the JSON file's path.
pub fn make_vendor_dir(lib: &Path, dir: &Path) -> Result<std::path::PathBuf, String> {
    let lib = lib
        .canonicalize()
        .map_err(|e| format!("{}: {e}", lib.display()))?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let dir = dir
        .canonicalize()
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    for n in VENDOR_NAMES {
        link_atomically(&lib, &dir.join(n))?;
    }
    let json = dir.join("50_softgl.json");
    write_atomically(&json, &egl_vendor_json(&dir.join("libEGL_softgl.so.0")))?;
    Ok(json)
}

/// Compiler flags to build against softgl through a names folder (and softgl's headers
/// when the repository has them).
pub fn softgl_flags(repo: &Path, names: &Path) -> Vec<String> {
    let mut f = Vec::new();
    if repo.join("include/GL/gl.h").exists() {
        f.push(format!("-I{}", repo.join("include").display()));
    }
    f.extend([
        format!("-L{}", names.display()),
        "-lOSMesa".into(),
        "-lGLU".into(),
        "-lGL".into(),
        "-lm".into(),
        format!("-Wl,-rpath,{}", names.display()),
    ]);
    f
}

/// Compiler flags to build against Mesa, when pkg-config knows its OSMesa and GLU.
pub fn mesa_flags() -> Option<Vec<String>> {
    let out = Command::new("pkg-config")
        .args(["--cflags", "--libs", "osmesa", "glu"])
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    let mut f: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .map(String::from)
        .collect();
    f.push("-lm".into());
    Some(f)
}

/// `cc -O2 src -o out flags…`.
pub fn compile(src: &Path, out: &Path, flags: &[String]) -> Result<(), String> {
    let o = Command::new("cc")
        .arg("-O2")
        .arg(src)
        .arg("-o")
        .arg(out)
        .args(flags)
        .output()
        .map_err(|e| format!("cannot run cc: {e}"))?;
    if o.status.success() {
        Ok(())
    } else {
        Err(format!(
            "cc {} failed:\n{}",
            src.display(),
            String::from_utf8_lossy(&o.stderr)
        ))
    }
}

/// Run a lecture program writing its image to `ppm`; returns its wall-clock time.
pub fn run(bin: &Path, ppm: &Path, env: &[(&str, &str)]) -> Result<Duration, String> {
    let t = Instant::now();
    let o = Command::new(bin)
        .arg(ppm)
        .envs(env.iter().copied())
        .output()
        .map_err(|e| format!("{}: {e}", bin.display()))?;
    let took = t.elapsed();
    if !o.status.success() {
        return Err(format!(
            "{} failed ({}):\n{}",
            bin.display(),
            o.status,
            String::from_utf8_lossy(&o.stderr)
        ));
    }
    Ok(took)
}

/// The lecture programs: every `examples/*.c`, sorted.
pub fn programs(repo: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(repo.join("examples"))
        .map(|d| {
            d.flatten()
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|x| x == "c"))
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}
