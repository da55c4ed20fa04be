//! Conformance: the piglit tests listed in c_tests/piglit_pass.txt, run on softgl through
//! GLX under an Xvfb this test starts, each with its own timeout; any result other than
//! pass (fail, skip, crash, timeout) fails the run, so a regression is caught. Without
//! piglit (apt-get install piglit) or Xvfb the test says so and passes; CI installs both.
//! Beside it, GL 1.x tests of that list on piglit's EGL platform with no X server
//! (PIGLIT_PLATFORM=surfaceless_egl): softgl by name, softgl as libglvnd's EGL vendor,
//! and Mesa's EGL (llvmpipe).
//! Also the fixes piglit's runs led to, checked through the C entry points.

mod common;
use common::ctx::*;
#[path = "common/xvfb.rs"]
mod xvfb;
use xvfb::{Xvfb, have, library, profile_dir, repo};

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

use softgl::ffi::arrays::*;
use softgl::ffi::get::glGetString;
use softgl::ffi::immediate::*;
use softgl::ffi::lighting::*;
use softgl::ffi::pixels::glPixelStorei;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;

// ---- what piglit's gl-1.0-beginend-coverage found ----

/// Runs `f` between glBegin and glEnd and returns the error it left.
fn error_inside_begin(f: impl FnOnce()) -> GLenum {
    glBegin(GL_POINTS);
    f();
    glEnd();
    let e = glGetError();
    assert_eq!(glGetError(), GL_NO_ERROR, "only one error is recorded");
    e
}

/// When a command is both illegal inside Begin/End and has a bad argument, the spec
/// records one of the two errors; softgl records INVALID_OPERATION, as Mesa does (piglit
/// expects it). Outside Begin/End the bad argument still gives INVALID_ENUM.
#[test]
fn begin_end_error_wins_over_a_bad_enum() {
    let _c = Ctx::new(4, 4);
    let junk = [0u8; 64];
    // Commands illegal inside Begin/End, with good and bad arguments.
    assert_eq!(
        error_inside_begin(|| glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.0)),
        GL_INVALID_OPERATION
    );
    assert_eq!(
        error_inside_begin(|| glTexGeni(GL_S, GL_OBJECT_PLANE, 0)),
        GL_INVALID_OPERATION
    );
    assert_eq!(
        error_inside_begin(|| glIndexPointer(GL_BYTE, 0, junk.as_ptr().cast())),
        GL_INVALID_OPERATION
    );
    assert_eq!(
        error_inside_begin(|| glLightModeli(GL_FOG_MODE, 0)),
        GL_INVALID_OPERATION
    );
    // The bad ones outside Begin/End.
    glIndexPointer(GL_BYTE, 0, junk.as_ptr().cast());
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glLightModeli(GL_FOG_MODE, 0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    // And legal ones still work inside Begin/End where allowed, outside where not.
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR as GLint);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glIndexPointer(GL_SHORT, 0, junk.as_ptr().cast());
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(integer(GL_LIGHT_MODEL_TWO_SIDE), vec![1]);
    assert_eq!(integer(GL_INDEX_ARRAY_TYPE), vec![GL_SHORT as i32]);
    assert_eq!(
        error_inside_begin(|| glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0)),
        GL_INVALID_OPERATION
    );
    assert_eq!(integer(GL_LIGHT_MODEL_TWO_SIDE), vec![1], "left unchanged");
}

/// The scalar forms of parameters with several values (glMaterialf(GL_AMBIENT), …) are
/// INVALID_ENUM by the spec; Mesa takes the value as the vector form given (v, 0, 0, 0),
/// programs rely on it, and piglit's gl-1.0-beginend-coverage expects no error from them,
/// glMaterialf even between glBegin and glEnd. softgl does as Mesa does.
#[test]
fn scalar_forms_of_vector_parameters_are_taken_as_mesa_takes_them() {
    let _c = Ctx::new(4, 4);
    let get4 = |f: &dyn Fn(*mut f32)| {
        let mut v = [9.0f32; 4];
        f(v.as_mut_ptr());
        v
    };
    glMaterialf(GL_FRONT, GL_AMBIENT, 0.5);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // SAFETY: four floats of room.
    let m = get4(&|p| unsafe { glGetMaterialfv(GL_FRONT, GL_AMBIENT, p) });
    assert_eq!(m, [0.5, 0.0, 0.0, 0.0]);
    assert_eq!(
        error_inside_begin(|| glMaterialf(GL_FRONT, GL_DIFFUSE, 0.25)),
        GL_NO_ERROR
    );
    // SAFETY: four floats of room.
    let m = get4(&|p| unsafe { glGetMaterialfv(GL_FRONT, GL_DIFFUSE, p) });
    assert_eq!(m, [0.25, 0.0, 0.0, 0.0]);
    glMateriali(GL_BACK, GL_SPECULAR, 0);
    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.75);
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(float(GL_LIGHT_MODEL_AMBIENT), vec![0.75, 0.0, 0.0, 0.0]);
    glLightf(GL_LIGHT1, GL_DIFFUSE, 0.5);
    // SAFETY: four floats of room.
    let l = get4(&|p| unsafe { glGetLightfv(GL_LIGHT1, GL_DIFFUSE, p) });
    assert_eq!(l, [0.5, 0.0, 0.0, 0.0]);
    glFogf(GL_FOG_COLOR, 1.0);
    assert_eq!(float(GL_FOG_COLOR), vec![1.0, 0.0, 0.0, 0.0]);
    glTexGenf(GL_S, GL_OBJECT_PLANE, 2.0);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // SAFETY: four floats of room.
    let t = get4(&|p| unsafe { glGetTexGenfv(GL_S, GL_OBJECT_PLANE, p) });
    assert_eq!(t, [2.0, 0.0, 0.0, 0.0]);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0.5);
    assert_eq!(glGetError(), GL_NO_ERROR);
    // SAFETY: four floats of room.
    let b = get4(&|p| unsafe { glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, p) });
    assert_eq!(b, [0.5, 0.0, 0.0, 0.0]);
    // A parameter that does not exist is still INVALID_ENUM, and the swizzle's four
    // values cannot come from a scalar.
    glMaterialf(GL_FRONT, GL_FOG_DENSITY, 1.0);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, GL_RED as i32);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

// ---- what gl-1.1-color-material-array, line-flat-clip-color and others needed ----

/// Mesa's compatibility contexts take glEnable(GL_VERTEX_ARRAY) and the other client
/// arrays as glEnableClientState (the spec says INVALID_ENUM); programs rely on it, and so
/// does softgl. TEXTURE_COORD_ARRAY is the client active unit's.
#[test]
fn enable_takes_the_client_arrays() {
    let _c = Ctx::new(4, 4);
    for cap in [
        GL_VERTEX_ARRAY,
        GL_COLOR_ARRAY,
        GL_NORMAL_ARRAY,
        GL_EDGE_FLAG_ARRAY,
    ] {
        glEnable(cap);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!(glIsEnabled(cap), 1);
        glDisable(cap);
        assert_eq!(glIsEnabled(cap), 0);
    }
    glClientActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_COORD_ARRAY);
    assert_eq!(glIsEnabled(GL_TEXTURE_COORD_ARRAY), 1);
    glClientActiveTexture(GL_TEXTURE0);
    assert_eq!(glIsEnabled(GL_TEXTURE_COORD_ARRAY), 0);
    // Still INVALID_ENUM for what is neither.
    glEnable(GL_VERTEX_ARRAY_SIZE);
    assert_eq!(glGetError(), GL_INVALID_ENUM);
}

/// EXT_vertex_array's pointer commands set the GL 1.1 arrays; a negative count is
/// INVALID_VALUE and changes nothing.
#[test]
fn ext_vertex_array_pointers() {
    let _c = Ctx::new(4, 4);
    let v = [0.0f32; 12];
    glVertexPointerEXT(3, GL_FLOAT, 12, -1, v.as_ptr().cast());
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    assert_eq!(integer(GL_VERTEX_ARRAY_SIZE), vec![4], "unchanged");
    glVertexPointerEXT(3, GL_FLOAT, 12, 4, v.as_ptr().cast());
    glColorPointerEXT(4, GL_UNSIGNED_BYTE, 0, 4, v.as_ptr().cast());
    assert_eq!(glGetError(), GL_NO_ERROR);
    assert_eq!(integer(GL_VERTEX_ARRAY_SIZE), vec![3]);
    assert_eq!(integer(GL_VERTEX_ARRAY_STRIDE), vec![12]);
    assert_eq!(integer(GL_COLOR_ARRAY_TYPE), vec![GL_UNSIGNED_BYTE as i32]);
    let mut p: *mut GLvoid = std::ptr::null_mut();
    unsafe { glGetPointerv(GL_VERTEX_ARRAY_POINTER, &mut p) };
    assert_eq!(p as usize, v.as_ptr() as usize);
}

/// ARB_texture_non_power_of_two: a 3×1 texture is accepted and each texel lands on its
/// own pixel with NEAREST; a size smaller than its border is still INVALID_VALUE.
#[test]
fn npot_texture_draws_each_texel() {
    let mut c = Ctx::new(3, 1);
    ortho(&c);
    let texels: [u8; 9] = [255, 0, 0, 0, 255, 0, 0, 0, 255];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGB as i32,
            3,
            1,
            0,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        );
    }
    assert_eq!(glGetError(), GL_NO_ERROR);
    unsafe {
        glTexImage2D(
            GL_PROXY_TEXTURE_2D,
            0,
            GL_RGB as i32,
            1,
            3,
            1,
            GL_RGB,
            GL_UNSIGNED_BYTE,
            std::ptr::null(),
        );
    }
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0);
    glVertex2f(0.0, 0.0);
    glTexCoord2f(1.0, 0.0);
    glVertex2f(3.0, 0.0);
    glTexCoord2f(1.0, 1.0);
    glVertex2f(3.0, 1.0);
    glTexCoord2f(0.0, 1.0);
    glVertex2f(0.0, 1.0);
    glEnd();
    assert_eq!(c.pixel(0, 0), [255, 0, 0, 255]);
    assert_eq!(c.pixel(1, 0), [0, 255, 0, 255]);
    assert_eq!(c.pixel(2, 0), [0, 0, 255, 255]);
}

/// piglit's glinfo prints GL_EXTENSIONS and then its result line; without a separator after
/// the last name the two are glued and piglit finds no result (notrun). Mesa ends the
/// string with a space, and so does softgl.
#[test]
fn extension_string_ends_with_a_separator() {
    let _c = Ctx::new(4, 4);
    // SAFETY: GL_EXTENSIONS is a static NUL-terminated string.
    let ext = unsafe { std::ffi::CStr::from_ptr(glGetString(GL_EXTENSIONS).cast()) };
    let ext = ext.to_str().expect("ASCII");
    assert!(
        ext.ends_with(' '),
        "no separator after the last extension: {ext:?}"
    );
    assert!(
        !ext.contains("  ") && !ext.starts_with(' '),
        "one space between names"
    );
}

// ---- piglit under Xvfb, run the way piglit runs ----

/// Where Debian's piglit package puts its tests (PIGLIT_DIR overrides it).
fn piglit_dir() -> PathBuf {
    std::env::var_os("PIGLIT_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/usr/lib/x86_64-linux-gnu/piglit"))
}

/// The names of c_tests/piglit_pass.txt: the tests softgl is expected to pass.
fn listed_tests() -> Vec<String> {
    let path = repo().join("c_tests/piglit_pass.txt");
    let text = std::fs::read_to_string(&path).expect("c_tests/piglit_pass.txt");
    text.lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty())
        .map(String::from)
        .collect()
}

/// One test's outcome in a piglit results.json: its result and what it printed.
struct Outcome {
    result: String,
    output: String,
}

/// `piglit run opengl --test-list LIST` on softgl through GLX (its names folder first on
/// LD_LIBRARY_PATH, libGL.so.1 preloaded, DISPLAY the Xvfb `x`), with piglit's own -fbo
/// for concurrent tests, results uncompressed in `results`; test name -> outcome.
fn piglit_run(
    x: &Xvfb,
    names: &Path,
    tests: &[String],
    results: &Path,
) -> std::collections::HashMap<String, Outcome> {
    piglit_run_on("glx", tests, results, |c| {
        c.env("DISPLAY", &x.display)
            .env("LD_LIBRARY_PATH", names)
            .env("LD_PRELOAD", names.join("libGL.so.1"));
    })
}

/// `piglit run opengl --test-list LIST -p platform`, the environment set by `env`, results
/// uncompressed in `results`; test name -> outcome.
fn piglit_run_on(
    platform: &str,
    tests: &[String],
    results: &Path,
    env: impl FnOnce(&mut Command),
) -> std::collections::HashMap<String, Outcome> {
    let _ = std::fs::remove_dir_all(results);
    std::fs::create_dir_all(results).expect("results folder");
    let list = results.with_extension("txt");
    std::fs::write(&list, tests.join("\n") + "\n").expect("test list");
    let mut c = Command::new("piglit");
    c.args(["run", "opengl", "--test-list"])
        .arg(&list)
        .args([
            "--ignore-missing",
            "-p",
            platform,
            "-j",
            "2",
            "-l",
            "dummy",
            "-o",
        ])
        // Debug builds under a loaded machine: the slowest listed test needs about 160 s.
        .args(["--timeout", "300"])
        .arg(results)
        .env("PIGLIT_PLATFORM", platform)
        .env("PIGLIT_COMPRESSION", "none")
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("LD_PRELOAD")
        .stdin(Stdio::null())
        .stdout(Stdio::null());
    env(&mut c);
    let status = c.status().expect("run piglit");
    assert!(
        status.success(),
        "piglit run -p {platform} failed: {status}"
    );
    read_results(&results.join("results.json"))
}

/// The tests of a piglit results.json: name -> result and what the test printed. piglit is
/// Python, so Python reads its JSON (the project has no JSON crate); one line a test, the
/// output with its newlines escaped.
fn read_results(json: &Path) -> std::collections::HashMap<String, Outcome> {
    const READ: &str = r#"
import json, sys
for n, t in json.load(open(sys.argv[1]))["tests"].items():
    o = (t.get("out", "") + t.get("err", "")).replace("\\", "/").replace("\n", "\\n").replace("\t", " ")
    print(n, t["result"], o, sep="\t")
"#;
    let out = Command::new("python3")
        .args(["-c", READ])
        .arg(json)
        .output()
        .expect("python3 reads results.json");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| {
            let mut f = l.splitn(3, '\t');
            let name = f.next()?.to_string();
            let result = f.next()?.to_string();
            let output = f.next().unwrap_or("").replace("\\n", "\n");
            Some((name, Outcome { result, output }))
        })
        .collect()
}

#[test]
fn piglit_results_json_is_read() {
    if !have("python3") {
        return println!("SKIPPED: no python3");
    }
    let dir = profile_dir().join("piglit_json_test");
    std::fs::create_dir_all(&dir).expect("mkdir");
    let path = dir.join("results.json");
    std::fs::write(
        &path,
        r#"{"tests": {"spec@a@b c": {"err": "e\\q", "out": "x\ny", "result": "pass", "subtests": {"s": "fail"}}, "glx@d": {"out": "", "result": "fail"}}}"#,
    )
    .expect("write");
    let r = read_results(&path);
    assert_eq!(r.len(), 2);
    assert_eq!(r["spec@a@b c"].result, "pass");
    assert_eq!(r["spec@a@b c"].output, "x\nye/q");
    assert_eq!(r["glx@d"].result, "fail");
}

#[test]
fn listed_piglit_tests_pass_on_softgl() {
    let tests = listed_tests();
    assert!(!tests.is_empty(), "piglit_pass.txt lists no test");
    if !piglit_dir().join("bin").is_dir() || !have("piglit") {
        return println!("SKIPPED: piglit is not installed (apt-get install piglit)");
    }
    if !have("Xvfb") {
        return println!("SKIPPED: Xvfb is not installed (apt-get install xvfb)");
    }
    let names = profile_dir().join("piglit_names");
    softgl::tools::lecture::make_names(&library(), &names).expect("names folder");
    // piglit's windows reach 1024 pixels (the helper's -noreset keeps the server up
    // between the tests' connections).
    let Some(x) = Xvfb::start_screen("1024x768x24", &[]) else {
        return;
    };

    let started = Instant::now();
    let results = profile_dir().join("piglit_results");
    let mut got = piglit_run(&x, &names, &tests, &results);
    // First make sure the GL piglit got is softgl, not the system's libGL.
    const GLINFO: &str = "spec@!opengl 1.1@glinfo";
    assert!(
        tests.iter().any(|t| t == GLINFO),
        "piglit_pass.txt lists {GLINFO}"
    );
    let info = got.get(GLINFO).map_or("", |o| o.output.as_str());
    assert!(
        info.contains("GL_RENDERER = softgl"),
        "piglit's glinfo did not reach softgl:\n{info}"
    );
    // A test that timed out on a loaded machine gets one more run of its own; a fail or
    // crash does not.
    let late: Vec<String> = tests
        .iter()
        .filter(|t| got.get(*t).is_some_and(|o| o.result == "timeout"))
        .cloned()
        .collect();
    if !late.is_empty() {
        got.extend(piglit_run(
            &x,
            &names,
            &late,
            &profile_dir().join("piglit_results_late"),
        ));
    }
    let mut failed = Vec::new();
    for t in &tests {
        match got.get(t) {
            Some(o) if o.result == "pass" => {}
            Some(o) => {
                let tail: Vec<&str> = o.output.lines().rev().take(15).collect();
                let tail: Vec<&str> = tail.into_iter().rev().collect();
                failed.push(format!("{t}: {}\n{}", o.result, tail.join("\n")));
            }
            None => failed.push(format!("{t}: not in this piglit's opengl profile")),
        }
    }
    println!(
        "piglit run: {} of {} listed tests passed in {:.1} s",
        tests.len() - failed.len(),
        tests.len(),
        started.elapsed().as_secs_f64()
    );
    assert!(
        failed.is_empty(),
        "{} piglit test(s) no longer pass:\n\n{}",
        failed.len(),
        failed.join("\n\n")
    );
}

// ---- piglit on EGL with no window system (PIGLIT_PLATFORM=surfaceless_egl) ----

/// GL 1.x tests of c_tests/piglit_pass.txt (clears, textures, blending, fog, lighting,
/// pixel reads) run again on piglit's surfaceless EGL platform: waffle loads libEGL.so.1,
/// opens an EGL_PLATFORM_SURFACELESS_MESA display, chooses a pbuffer config, creates a GL
/// context (EGL_KHR_create_context) and draws into a pbuffer, with no X server. glinfo
/// comes first so the run shows which GL it reached.
///
/// Left out: tests piglit runs without -fbo (masked-clear and the other front-buffer
/// tests), which abort on every driver under surfaceless_egl, Mesa's too: the platform
/// has no event loop.
const SURFACELESS_TESTS: &[&str] = &[
    "spec@!opengl 1.1@glinfo",
    "spec@!opengl 1.0@gl-1.0-scissor-clear",
    "spec@!opengl 1.0@gl-1.0-scissor-stencil-clear",
    "spec@!opengl 1.1@depthrange-clear",
    "spec@!opengl 1.0@gl-1.0-textured-triangle",
    "spec@!opengl 1.1@draw-pixel-with-texture",
    "spec@!opengl 1.1@texredefine",
    "spec@!opengl 1.4@blendminmax",
    "spec@!opengl 1.4@blendsquare",
    "spec@!opengl 1.1@fog-modes",
    "spec@!opengl 1.1@two-sided-lighting",
    "spec@!opengl 1.0@gl-1.0-readpixels-oob",
    "spec@!opengl 1.1@readpix-z",
    "spec@!opengl 1.1@gl-1.1-read-pixels-after-display-list",
];

/// `SURFACELESS_TESTS` through `piglit run -p surfaceless_egl` with DISPLAY unset: on
/// softgl by name (its names folder first on LD_LIBRARY_PATH, so waffle's libEGL.so.1
/// and libGL.so.1 are softgl), on softgl as the system libglvnd's only EGL vendor
/// (`__EGL_VENDOR_LIBRARY_FILENAMES`), and on Mesa's EGL (llvmpipe), which must pass
/// the same tests. Every run has PIGLIT_NO_WINDOW=1: piglit's -fbo mode needs GL 2.0
/// and ARB_framebuffer_object, so on a GL 1.5 context it falls back to the surfaceless
/// "window" (a pbuffer), whose framework has no event loop and aborts after it unless
/// PIGLIT_NO_WINDOW=1 has the test draw and report at once. Mesa (GL 4.5) takes the
/// -fbo path either way.
#[test]
fn piglit_gl1_tests_pass_on_surfaceless_egl() {
    let listed = listed_tests();
    for t in SURFACELESS_TESTS {
        assert!(
            listed.iter().any(|l| l == t),
            "{t} is not in c_tests/piglit_pass.txt"
        );
    }
    if !piglit_dir().join("bin").is_dir() || !have("piglit") {
        return println!("SKIPPED: piglit is not installed (apt-get install piglit)");
    }
    let dir = profile_dir().join("piglit_egl");
    let names = dir.join("names");
    softgl::tools::lecture::make_names(&library(), &names).expect("names folder");
    let json = softgl::tools::lecture::make_vendor_dir(&library(), &dir.join("vendor"))
        .expect("vendor folder");
    let tests: Vec<String> = SURFACELESS_TESTS.iter().map(|t| t.to_string()).collect();
    let headless = |c: &mut Command| {
        c.env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .env_remove("EGL_PLATFORM")
            .env_remove("__EGL_VENDOR_LIBRARY_FILENAMES")
            .env("PIGLIT_NO_WINDOW", "1");
    };
    type SetEnv<'a> = Box<dyn Fn(&mut Command) + 'a>;
    let mut runs: Vec<(&str, &str, SetEnv)> = vec![
        (
            "softgl by name",
            "GL_RENDERER = softgl",
            Box::new(|c: &mut Command| {
                headless(c);
                c.env("LD_LIBRARY_PATH", &names);
            }),
        ),
        (
            "softgl as glvnd's EGL vendor",
            "GL_RENDERER = softgl",
            Box::new(|c: &mut Command| {
                headless(c);
                c.env("__EGL_VENDOR_LIBRARY_FILENAMES", &json);
            }),
        ),
    ];
    if Path::new(xvfb::MESA_EGL_VENDOR).exists() {
        runs.push((
            "Mesa's EGL",
            "GL_RENDERER = llvmpipe",
            Box::new(|c: &mut Command| {
                headless(c);
                c.env("__EGL_VENDOR_LIBRARY_FILENAMES", xvfb::MESA_EGL_VENDOR)
                    .env("LIBGL_ALWAYS_SOFTWARE", "1");
            }),
        ));
    } else {
        println!("SKIPPED in part: Mesa's EGL (libegl-mesa0) is not there to compare with");
    }
    let mut failed = Vec::new();
    for (i, (what, renderer, env)) in runs.iter().enumerate() {
        let started = Instant::now();
        let got = piglit_run_on(
            "surfaceless_egl",
            &tests,
            &dir.join(format!("results{i}")),
            |c| env(c),
        );
        let info = got.get(tests[0].as_str()).map_or("", |o| o.output.as_str());
        assert!(
            info.contains(renderer),
            "piglit's glinfo on {what} did not reach {renderer}:\n{info}"
        );
        let mut passed = 0;
        for t in &tests {
            match got.get(t) {
                Some(o) if o.result == "pass" => passed += 1,
                Some(o) => failed.push(format!("{what}: {t}: {}\n{}", o.result, o.output)),
                None => failed.push(format!("{what}: {t}: not run")),
            }
        }
        println!(
            "piglit -p surfaceless_egl on {what}: {passed} of {} passed in {:.1} s",
            tests.len(),
            started.elapsed().as_secs_f64()
        );
    }
    assert!(
        failed.is_empty(),
        "piglit on surfaceless EGL:\n\n{}",
        failed.join("\n\n")
    );
}
