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
    "libsoftgl.so.1",
];

/// Make `dir` a folder of `LIBRARY_NAMES` linking to `lib`.
pub fn make_names(lib: &Path, dir: &Path) -> Result<(), String> {
    let lib = lib
        .canonicalize()
        .map_err(|e| format!("{}: {e}", lib.display()))?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for n in LIBRARY_NAMES {
        let link = dir.join(n);
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(&lib, &link).map_err(|e| format!("{}: {e}", link.display()))?;
    }
    Ok(())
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
