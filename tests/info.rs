//! `softgl info` (issue 5): the command prints softgl's strings, limits and buffer bits as
//! glxinfo does; each value it prints matches what the same queries answer here.

mod common;
use common::ctx::*;
#[path = "common/xvfb.rs"]
mod xvfb;

use std::collections::HashMap;
use std::ffi::CStr;
use std::process::Command;

use softgl::ffi::get::*;
use softgl::gl::*;

fn gl_string(name: GLenum) -> String {
    let p = glGetString(name);
    assert!(!p.is_null());
    // SAFETY: glGetString returned a static NUL-terminated string.
    unsafe { CStr::from_ptr(p.cast()) }
        .to_string_lossy()
        .into_owned()
}

fn run_info() -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .arg("info")
        .output()
        .expect("run softgl info");
    assert!(
        out.status.success(),
        "softgl info failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8 output")
}

/// The `    NAME = values` lines of the report.
fn values(report: &str) -> HashMap<String, String> {
    report
        .lines()
        .filter_map(|l| l.strip_prefix("    ")?.split_once(" = "))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

#[test]
fn info_prints_the_strings_limits_and_buffer_bits() {
    let report = run_info();
    let _c = Ctx::new(1, 1);
    for (label, name) in [
        ("OpenGL vendor string: ", GL_VENDOR),
        ("OpenGL renderer string: ", GL_RENDERER),
        ("OpenGL version string: ", GL_VERSION),
    ] {
        let want = format!("{label}{}", gl_string(name));
        assert!(
            report.lines().any(|l| l == want),
            "no {want:?} in\n{report}"
        );
    }
    // Every extension, once, in the extensions section.
    let section = report
        .split("OpenGL extensions:\n")
        .nth(1)
        .and_then(|s| s.split("OpenGL limits:").next())
        .expect("an extensions section");
    let listed: Vec<&str> = section
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|n| !n.is_empty())
        .collect();
    let exts = gl_string(GL_EXTENSIONS);
    assert_eq!(listed, exts.split_whitespace().collect::<Vec<_>>());

    let v = values(&report);
    for (name, pname) in [
        ("GL_MAX_TEXTURE_SIZE", GL_MAX_TEXTURE_SIZE),
        ("GL_MAX_TEXTURE_UNITS", GL_MAX_TEXTURE_UNITS),
        ("GL_MAX_LIGHTS", GL_MAX_LIGHTS),
        ("GL_MAX_CLIP_PLANES", GL_MAX_CLIP_PLANES),
        ("GL_MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH),
        (
            "GL_MAX_PROJECTION_STACK_DEPTH",
            GL_MAX_PROJECTION_STACK_DEPTH,
        ),
        ("GL_MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH),
        ("GL_MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH),
        ("GL_MAX_NAME_STACK_DEPTH", GL_MAX_NAME_STACK_DEPTH),
        ("GL_MAX_VIEWPORT_DIMS", GL_MAX_VIEWPORT_DIMS),
        ("GL_RED_BITS", GL_RED_BITS),
        ("GL_ALPHA_BITS", GL_ALPHA_BITS),
    ] {
        let want = integer(pname)
            .iter()
            .map(|i| i.to_string())
            .collect::<Vec<_>>()
            .join(", ");
        assert_eq!(v.get(name), Some(&want), "{name}");
    }
    // The context softgl info asks for: 24-bit depth, 8-bit stencil, 16-bit accumulation.
    assert_eq!(v["GL_DEPTH_BITS"], "24");
    assert_eq!(v["GL_STENCIL_BITS"], "8");
    assert_eq!(v["GL_ACCUM_RED_BITS"], "16");
    assert_eq!(v["GL_DOUBLEBUFFER"], "0");
    assert!(!report.contains("not a state"), "a query failed:\n{report}");
}

#[test]
fn info_rejects_extra_arguments() {
    let out = Command::new(env!("CARGO_BIN_EXE_softgl"))
        .args(["info", "--bogus"])
        .output()
        .expect("run softgl info");
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("info takes no arguments"));
}

/// `softgl info` with softgl's glvnd vendor folder on the library path and its EGL vendor
/// file named by `__EGL_VENDOR_LIBRARY_FILENAMES` (as the README's glvnd lines set up):
/// it reports softgl's EGL (initialized on the device platform), the vendor libraries
/// where libglvnd will find them, the vendor file as softgl's, and the system's glvnd
/// dispatchers where they are installed; with an empty vendor folder, no vendor file.
#[test]
fn info_reports_egl_and_the_glvnd_paths_found() {
    let lib = xvfb::library();
    let dir = xvfb::build_dir("info_vendor");
    let json = softgl::tools::lecture::make_vendor_dir(&lib, &dir).expect("vendor folder");
    let dir = dir.canonicalize().expect("vendor folder");
    let real = lib.canonicalize().expect("library");
    let info = |env: &[(&str, &std::path::Path)]| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_softgl"));
        c.arg("info")
            .env_remove("DISPLAY")
            .env_remove("__EGL_VENDOR_LIBRARY_FILENAMES")
            .env_remove("__EGL_VENDOR_LIBRARY_DIRS");
        for (k, v) in env {
            c.env(k, v);
        }
        let out = c.output().expect("run softgl info");
        assert!(out.status.success(), "softgl info failed");
        String::from_utf8(out.stdout).expect("UTF-8 output")
    };
    let report = info(&[
        ("LD_LIBRARY_PATH", &dir),
        ("__EGL_VENDOR_LIBRARY_FILENAMES", &json),
    ]);
    let has = |want: &str| {
        assert!(
            report.lines().any(|l| l == want),
            "no line {want:?} in\n{report}"
        )
    };
    has(&format!(
        "EGL client extensions: {}",
        softgl::egl::CLIENT_EXTENSIONS.to_str().unwrap()
    ));
    has("EGL version: 1.5 (1.5 softgl)");
    has("EGL client APIs: OpenGL OpenGL_ES");
    has(&format!(
        "EGL display extensions: {}",
        softgl::egl::DISPLAY_EXTENSIONS.to_str().unwrap()
    ));
    for name in softgl::tools::lecture::VENDOR_NAMES {
        has(&format!(
            "{name}: {}/{name} -> {}",
            dir.display(),
            real.display()
        ));
    }
    has(&format!(
        "EGL vendor file: {} ({}/libEGL_softgl.so.0, softgl)",
        json.display(),
        dir.display()
    ));
    for name in [
        "libGLdispatch.so.0",
        "libGLX.so.0",
        "libOpenGL.so.0",
        "libEGL.so.1",
    ] {
        let line = report
            .lines()
            .find(|l| l.starts_with(&format!("{name}: ")))
            .unwrap_or_else(|| panic!("no {name} line in\n{report}"));
        let installed = std::path::Path::new("/usr/lib/x86_64-linux-gnu").join(name);
        assert_eq!(
            line.ends_with("not found"),
            !installed.exists(),
            "{line} (the system has {}: {})",
            installed.display(),
            installed.exists()
        );
    }

    let none = xvfb::build_dir("info_no_vendors");
    let report = info(&[("__EGL_VENDOR_LIBRARY_DIRS", &none)]);
    assert!(
        report.lines().any(|l| l == "EGL vendor files: none"),
        "an empty vendor folder still lists files:\n{report}"
    );
}
