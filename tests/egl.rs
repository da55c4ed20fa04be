//! softgl's EGL front end from C, with no window system (DISPLAY removed):
//! - c_tests/egl_render.c through the device platform, the surfaceless platform (both
//!   drawing into a framebuffer object with no surface) and a pbuffer, on softgl by
//!   name (`libEGL.so.1`, `libOpenGL.so.0` in a names folder) and as a glvnd vendor
//!   (`__EGL_VENDOR_LIBRARY_FILENAMES`), each compared with Mesa's EGL on llvmpipe;
//! - the same program on X11 (an Xvfb of the test's own): a window surface from
//!   eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR) and from the default display, shown by
//!   eglSwapBuffers through GLX's present code and read back from the server: the same
//!   image as without X, and as near llvmpipe's;
//! - c_tests/egl_errors.c: the spec's error for each bad argument, on softgl both ways
//!   and on Mesa (which checks the expectations themselves);
//! - softgl's own references bind to its own functions (-Bsymbolic-functions), so that
//!   as a vendor beside glvnd's libGL/libOpenGL it never calls their dispatch stubs.
//!
//! Without cc, the EGL headers or Mesa's EGL the tests say so and pass.

#[path = "common/xvfb.rs"]
mod xvfb;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use softgl::tools::images::{Diff, Img};
use xvfb::*;

// Measured (64×48), the same for the three ways: max 210, 0.163% of the pixels > 2
// (5 of 3072), PSNR 31.28 dB — pixels on the triangles' edges that one rasterizer
// covers and the other does not. The bounds leave a little room.
const MIN_PSNR: f64 = 29.0;
const MAX_OVER2: f64 = 1.0;

fn dir() -> PathBuf {
    build_dir("egl_tests")
}

fn names() -> PathBuf {
    names_in(&dir())
}

fn vendor_json() -> PathBuf {
    softgl::tools::lecture::make_vendor_dir(&library(), &dir().join("vendor"))
        .expect("vendor folder")
}

/// How a program reaches an EGL.
#[derive(Clone, Copy, Debug)]
enum Via {
    /// softgl by the names libEGL.so.1 and libOpenGL.so.0.
    Names,
    /// The system's libglvnd, with softgl as the only EGL vendor.
    Glvnd,
    /// The system's libglvnd with Mesa (llvmpipe).
    Mesa,
}

fn run(bin: &Path, args: &[&str], via: Via) -> Output {
    run_on(None, bin, args, via)
}

/// `run`, on the X server `x` (DISPLAY set) when given.
fn run_on(x: Option<&Xvfb>, bin: &Path, args: &[&str], via: Via) -> Output {
    let mut c = match x {
        Some(x) => x.command(bin),
        None => {
            let mut c = Command::new(bin);
            c.env_remove("DISPLAY");
            c
        }
    };
    c.args(args)
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("LD_PRELOAD")
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("EGL_PLATFORM");
    match via {
        Via::Names => c.env("LD_LIBRARY_PATH", names()),
        Via::Glvnd => c.env("__EGL_VENDOR_LIBRARY_FILENAMES", vendor_json()),
        Via::Mesa => c
            .env("__EGL_VENDOR_LIBRARY_FILENAMES", MESA_EGL_VENDOR)
            .env("LIBGL_ALWAYS_SOFTWARE", "1"),
    };
    match x {
        Some(x) => x.run(c, std::time::Duration::from_secs(60)).0,
        None => c.output().expect("run an EGL program"),
    }
}

fn ready() -> bool {
    if !have("cc") || !Path::new("/usr/include/EGL/egl.h").exists() {
        skip("cc and the EGL headers are needed (apt-get install libegl-dev)");
        return false;
    }
    true
}

fn build(src: &str, out: &str, libs: &[&str]) -> PathBuf {
    cc(&dir(), src, out, libs).unwrap_or_else(|e| panic!("compile {src}:\n{e}"))
}

fn egl_render() -> PathBuf {
    build(
        "c_tests/egl_render.c",
        "egl_render",
        &["-lEGL", "-lOpenGL", "-lX11", "-lm"],
    )
}

#[test]
fn egl_without_x_renders_like_llvmpipe() {
    if !ready() {
        return;
    }
    compare_modes(None, &["device", "surfaceless", "pbuffer"]);
}

#[test]
fn egl_window_surfaces_on_x11_render_like_llvmpipe() {
    if !ready() {
        return;
    }
    let Some(x) = Xvfb::start(&[]) else {
        return;
    };
    let shown = compare_modes(Some(&x), &["x11", "x11-default"]);
    // What a window shows is what softgl drew with no X at all.
    let headless = compare_modes(None, &["device"]);
    for img in &shown {
        assert!(
            *img == headless[0],
            "a window surface shows another image than a headless context draws"
        );
    }
}

/// Each mode on softgl by name, as a glvnd vendor (the same image) and on Mesa (near
/// it); softgl's images.
fn compare_modes(x: Option<&Xvfb>, modes: &[&str]) -> Vec<Img> {
    let bin = egl_render();
    let mesa_ok = Path::new(MESA_EGL_VENDOR).exists();
    if !mesa_ok {
        skip("Mesa's EGL (libegl-mesa0) is needed as the reference; softgl alone is run");
    }
    let mut out = Vec::new();
    for &mode in modes {
        let image = |via: Via| -> Img {
            let out = dir().join(format!("{mode}-{via:?}.ppm"));
            let o = run_on(x, &bin, &[mode, out.to_str().unwrap()], via);
            assert!(
                o.status.success(),
                "egl_render {mode} by {via:?}:\n{}",
                text(&o)
            );
            let t = text(&o);
            let want = if matches!(via, Via::Mesa) {
                "llvmpipe"
            } else {
                "softgl"
            };
            assert!(t.contains(want), "egl_render {mode} by {via:?} ran on: {t}");
            Img::load_ppm(&out).expect("egl_render's image")
        };
        let ours = image(Via::Names);
        assert!(
            ours == image(Via::Glvnd),
            "{mode}: softgl by name and as a glvnd vendor draw different images"
        );
        out.push(ours.clone());
        if !mesa_ok {
            continue;
        }
        let mesa = image(Via::Mesa);
        let d = Diff::between(&ours, &mesa).expect("same size");
        println!("EGL {mode}, softgl vs llvmpipe (max / >2 / >8 / PSNR): {d}");
        assert!(
            d.psnr >= MIN_PSNR && d.over2 <= MAX_OVER2,
            "EGL {mode}: softgl vs llvmpipe {d} (need PSNR ≥ {MIN_PSNR}, ≤ {MAX_OVER2}% > 2); \
             images in {}",
            dir().display()
        );
    }
    out
}

#[test]
fn egl_reports_the_specs_errors() {
    if !ready() {
        return;
    }
    let bin = build(
        "c_tests/egl_errors.c",
        "egl_errors",
        &["-lEGL", "-lOpenGL", "-lpthread"],
    );
    let mut vias = vec![Via::Names, Via::Glvnd];
    if Path::new(MESA_EGL_VENDOR).exists() {
        vias.push(Via::Mesa);
    }
    for via in vias {
        // Through glvnd, libEGL answers eglBindAPI itself for every vendor.
        let args: &[&str] = if matches!(via, Via::Names) {
            &[]
        } else {
            &["glvnd"]
        };
        let o = run(&bin, args, via);
        let t = text(&o);
        assert!(o.status.success(), "egl_errors by {via:?}:\n{t}");
        let last = t.lines().find(|l| l.contains("checks")).unwrap_or("");
        assert!(last.contains(", 0 failed"), "egl_errors by {via:?}:\n{t}");
        println!("egl_errors by {via:?}: {last}");
    }
}

/// No dynamic relocation of softgl names one of softgl's own exported functions: its
/// calls and function addresses are bound at link time, so when it is loaded as a glvnd
/// vendor next to libGL.so.1 / libOpenGL.so.0 (which define the same gl* names as
/// dispatch stubs, earlier in the global scope) it still calls itself.
#[test]
fn own_functions_bind_to_softgl() {
    if !have("readelf") {
        return skip("readelf is not installed (binutils)");
    }
    let lib = library();
    let o = Command::new("readelf")
        .args(["-W", "-r"])
        .arg(&lib)
        .output()
        .expect("readelf");
    let relocs = String::from_utf8_lossy(&o.stdout);
    let own = |sym: &str| {
        ["gl", "egl", "OSMesa", "__glx_Main", "__egl_Main"]
            .iter()
            .any(|p| sym.starts_with(p))
    };
    let bad: Vec<&str> = relocs
        .lines()
        .filter(|l| l.contains("JUMP_SLOT") || l.contains("GLOB_DAT"))
        .filter_map(|l| l.split_whitespace().nth(4))
        .filter(|s| own(s))
        .collect();
    assert!(
        o.status.success() && relocs.contains("Relocation section"),
        "readelf: {}",
        text(&o)
    );
    assert!(
        bad.is_empty(),
        "these references can be interposed by another library: {bad:?}"
    );
    // softgl's own dlopen calls still reach the C library's (its dlopen interposer
    // forwards to the next definition, which must not be itself).
    assert!(
        relocs
            .lines()
            .any(|l| l.split_whitespace().nth(4) == Some("dlopen")),
        "softgl's calls to dlopen are bound to its own interposer"
    );
}
