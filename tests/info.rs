//! `softgl info` (issue 5): the command prints softgl's strings, limits and buffer bits as
//! glxinfo does; each value it prints matches what the same queries answer here.

mod common;
use common::ctx::*;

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
