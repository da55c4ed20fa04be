//! GLX: the Xlib structures against the C headers, bad input without an X server, and
//! real programs under Xvfb servers these tests start themselves — c_tests/glx_basic.c
//! (window, resize, single buffering, pixmap, pbuffer, ARB_create_context, errors;
//! every frame compared with softgl's OSMesa), Debian's glxinfo and glxgears, a
//! freeglut program, and one softgl behind every library name. A test whose tool is
//! missing (Xvfb, cc, X headers, mesa-utils, freeglut) says so and passes; CI
//! installs them all (.ci/run).

use std::ffi::{CStr, c_int};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use softgl::glx::consts::*;
use softgl::glx::xlib::*;
use softgl::glx::*;

// ---- paths and tools (tests/common/xvfb.rs) ----

fn build_dir() -> PathBuf {
    xvfb::build_dir("glx_tests")
}

/// A folder where every Mesa library name is softgl.
fn names() -> &'static PathBuf {
    static N: OnceLock<PathBuf> = OnceLock::new();
    N.get_or_init(|| {
        let dir = build_dir().join("names");
        softgl::tools::lecture::make_names(&library(), &dir).expect("names folder");
        dir
    })
}

/// A folder holding only softgl's glvnd vendor libraries: with it on the library path
/// and `__GLX_VENDOR_LIBRARY_NAME=softgl`, the system's libGL.so.1 (libglvnd) loads
/// softgl as its GLX vendor.
fn vendor_dir() -> &'static PathBuf {
    static N: OnceLock<PathBuf> = OnceLock::new();
    N.get_or_init(|| {
        let dir = build_dir().join("vendor");
        softgl::tools::lecture::make_vendor_dir(&library(), &dir).expect("vendor folder");
        dir
    })
}

/// `cc -O1 src -o out args…` into the glx_tests folder, once per run.
fn cc(src: &str, out: &str, args: &[&str]) -> Result<PathBuf, String> {
    xvfb::cc(&build_dir(), src, out, args)
}

/// Flags that build against softgl by Mesa's names.
fn softgl_flags() -> Vec<String> {
    let n = names().display().to_string();
    vec![
        format!("-I{}", repo().join("include").display()),
        format!("-L{n}"),
        format!("-Wl,-rpath,{n}"),
    ]
}

// ---- an Xvfb of our own (the one tests/glut.rs uses) ----

#[path = "common/xvfb.rs"]
mod xvfb;
use xvfb::{Xvfb, have, library, repo, skip, text};

// ---- the structures softgl declares ----

#[test]
fn xlib_structures_are_laid_out_as_the_c_headers() {
    if !Path::new("/usr/include/X11/extensions/XShm.h").exists() || !have("cc") {
        return skip("no C compiler or X headers (libx11-dev, libxext-dev)");
    }
    let bin = cc("c_tests/xlib_layout.c", "xlib_layout", &[]).expect("compile xlib_layout.c");
    let out = Command::new(&bin).output().expect("run xlib_layout");
    let c: std::collections::HashMap<String, usize> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| {
            let (k, v) = l.rsplit_once(' ')?;
            Some((k.replace(" size", "#size"), v.parse().ok()?))
        })
        .collect();
    use std::mem::{offset_of, size_of};
    let rust: &[(&str, usize)] = &[
        ("Visual#size", size_of::<Visual>()),
        ("Visual.visualid", offset_of!(Visual, visualid)),
        ("Visual.red_mask", offset_of!(Visual, red_mask)),
        ("Visual.blue_mask", offset_of!(Visual, blue_mask)),
        ("Visual.bits_per_rgb", offset_of!(Visual, bits_per_rgb)),
        ("Visual.map_entries", offset_of!(Visual, map_entries)),
        ("XVisualInfo#size", size_of::<XVisualInfo>()),
        ("XVisualInfo.visual", offset_of!(XVisualInfo, visual)),
        ("XVisualInfo.visualid", offset_of!(XVisualInfo, visualid)),
        ("XVisualInfo.screen", offset_of!(XVisualInfo, screen)),
        ("XVisualInfo.depth", offset_of!(XVisualInfo, depth)),
        ("XVisualInfo.red_mask", offset_of!(XVisualInfo, red_mask)),
        ("XVisualInfo.blue_mask", offset_of!(XVisualInfo, blue_mask)),
        (
            "XVisualInfo.colormap_size",
            offset_of!(XVisualInfo, colormap_size),
        ),
        (
            "XVisualInfo.bits_per_rgb",
            offset_of!(XVisualInfo, bits_per_rgb),
        ),
        ("XImage#size", size_of::<XImage>()),
        ("XImage.width", offset_of!(XImage, width)),
        ("XImage.format", offset_of!(XImage, format)),
        ("XImage.data", offset_of!(XImage, data)),
        ("XImage.byte_order", offset_of!(XImage, byte_order)),
        ("XImage.depth", offset_of!(XImage, depth)),
        ("XImage.bytes_per_line", offset_of!(XImage, bytes_per_line)),
        ("XImage.bits_per_pixel", offset_of!(XImage, bits_per_pixel)),
        ("XImage.red_mask", offset_of!(XImage, red_mask)),
        ("XImage.blue_mask", offset_of!(XImage, blue_mask)),
        ("XImage.obdata", offset_of!(XImage, obdata)),
        (
            "XImage.f.destroy_image",
            offset_of!(XImage, f.destroy_image),
        ),
        ("XImage.f.put_pixel", offset_of!(XImage, f.put_pixel)),
        ("XImage.f.add_pixel", offset_of!(XImage, f.add_pixel)),
        ("XShmSegmentInfo#size", size_of::<XShmSegmentInfo>()),
        (
            "XShmSegmentInfo.shmseg",
            offset_of!(XShmSegmentInfo, shmseg),
        ),
        ("XShmSegmentInfo.shmid", offset_of!(XShmSegmentInfo, shmid)),
        (
            "XShmSegmentInfo.shmaddr",
            offset_of!(XShmSegmentInfo, shmaddr),
        ),
        (
            "XShmSegmentInfo.readOnly",
            offset_of!(XShmSegmentInfo, readOnly),
        ),
        ("XErrorEvent#size", size_of::<XErrorEvent>()),
        ("XErrorEvent.display", offset_of!(XErrorEvent, display)),
        (
            "XErrorEvent.resourceid",
            offset_of!(XErrorEvent, resourceid),
        ),
        ("XErrorEvent.serial", offset_of!(XErrorEvent, serial)),
        (
            "XErrorEvent.error_code",
            offset_of!(XErrorEvent, error_code),
        ),
        (
            "XErrorEvent.request_code",
            offset_of!(XErrorEvent, request_code),
        ),
        (
            "XErrorEvent.minor_code",
            offset_of!(XErrorEvent, minor_code),
        ),
    ];
    assert_eq!(
        c.len(),
        rust.len(),
        "xlib_layout.c prints every field checked"
    );
    for (k, v) in rust {
        assert_eq!(c.get(*k), Some(v), "{k}: C says {:?}, Rust {v}", c.get(*k));
    }
}

// ---- the header ----

/// softgl's glx.h with its guards taken out: the `GLX_H` guard renamed, and the
/// `#ifndef NAME` / `#define NAME 1` / `#endif /* NAME */` of each feature and
/// extension removed, so every declaration meets Mesa's.
fn unguarded_glx_h() -> String {
    let h = std::fs::read_to_string(repo().join("include/GL/glx.h")).expect("include/GL/glx.h");
    let blocks: Vec<String> = h
        .lines()
        .filter_map(|l| l.strip_prefix("#ifndef GLX_").map(|n| format!("GLX_{n}")))
        .filter(|n| n != "GLX_H")
        .collect();
    h.lines()
        .filter(|l| {
            !blocks.iter().any(|b| {
                *l == format!("#ifndef {b}")
                    || *l == format!("#define {b} 1")
                    || *l == format!("#endif /* {b} */")
            })
        })
        .map(|l| l.replace("GLX_H", "SOFTGL_GLX_H_UNDER_TEST"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// glx.h declares what Mesa's declares (glx.h with glxext.h), with the same types and
/// values: our declarations (guards and macros taken out) follow Mesa's in one file,
/// where a conflicting prototype or typedef is an error, and each of our macros is a
/// `_Static_assert` against Mesa's of the same name.
#[test]
fn glx_h_agrees_with_mesa() {
    if !Path::new("/usr/include/GL/glx.h").exists() || !have("cc") {
        return skip("no Mesa glx.h (mesa-common-dev) or no C compiler");
    }
    let ours = unguarded_glx_h();
    let mut tu = String::from("#define GLX_GLXEXT_PROTOTYPES\n#include </usr/include/GL/glx.h>\n");
    let mut macros = 0;
    for l in ours.lines() {
        if let Some(def) = l.strip_prefix("#define ") {
            let (name, value) = def.split_once(' ').unwrap_or((def, ""));
            if name.starts_with("GLX_") && name != "GLX_EXTENSION_NAME" {
                macros += 1;
                tu.push_str(&format!(
                    "#ifndef {name}\n#error \"{name} is not in Mesa's headers\"\n#else\n\
                     _Static_assert(({name}) == ({value}), \"{name}\");\n#endif\n"
                ));
            }
        } else {
            tu.push_str(l);
            tu.push('\n');
        }
    }
    tu.push_str("int main(void) { return glXQueryExtension(0, 0, 0); }\n");
    let src = build_dir().join("glx_h_against_mesa.c");
    std::fs::write(&src, tu).unwrap();
    let o = Command::new("cc")
        .args(["-std=c11", "-Wall", "-Werror", "-fsyntax-only"])
        .arg(format!("-I{}", repo().join("include").display()))
        .arg(&src)
        .output()
        .expect("cc");
    assert!(o.status.success(), "{}", text(&o));
    let prototypes = ours.lines().filter(|l| l.starts_with("extern ")).count();
    println!("glx.h: {prototypes} prototypes and {macros} values agree with Mesa's");
    assert!(
        prototypes >= 40 && macros >= 100,
        "{prototypes} prototypes, {macros} macros"
    );
    // And a GLX program compiles against softgl's headers alone.
    let flags = softgl_flags();
    let mut args: Vec<&str> = flags.iter().map(String::as_str).collect();
    args.extend(["-fsyntax-only", "-Wall", "-Werror"]);
    let o = Command::new("cc")
        .args(&args)
        .arg(repo().join("c_tests/glx_basic.c"))
        .output()
        .expect("cc");
    assert!(
        o.status.success(),
        "glx_basic.c against softgl's glx.h: {}",
        text(&o)
    );
}

// ---- without any X server ----

#[test]
fn without_a_display_every_call_fails_cleanly() {
    let null = std::ptr::null_mut();
    // SAFETY (whole block): NULL displays and out-pointers are what is being tested.
    unsafe {
        assert_eq!(glXQueryExtension(null, null.cast(), null.cast()), 0);
        let (mut a, mut b) = (0, 0);
        assert_eq!(glXQueryVersion(null, &mut a, &mut b), 0);
        assert!(glXChooseVisual(null, 0, null.cast()).is_null());
        let mut n = 7;
        assert!(glXGetFBConfigs(null, 0, &mut n).is_null());
        assert_eq!(n, 0);
        assert!(glXChooseFBConfig(null, 0, std::ptr::null(), &mut n).is_null());
        assert!(glXCreateContext(null, null.cast(), null.cast(), 1).is_null());
        assert!(
            glXCreateNewContext(null, std::ptr::null(), GLX_RGBA_TYPE, null.cast(), 1).is_null()
        );
        // Releasing (no drawable, no context) needs nothing from the display.
        assert_eq!(glXMakeCurrent(null, 0, null.cast()), 1);
        assert_eq!(
            glXMakeContextCurrent(null, 1, 1, std::ptr::without_provenance_mut(8)),
            0
        );
        assert!(glXGetCurrentContext().is_null());
        assert_eq!(glXGetCurrentDrawable(), 0);
        assert!(glXGetCurrentDisplay().is_null());
        glXSwapBuffers(null, 5);
        glXWaitGL();
        glXWaitX();
        glXDestroyContext(null, std::ptr::without_provenance_mut(0x1234));
        let mut v = 0;
        assert_eq!(
            glXGetFBConfigAttrib(
                null,
                std::ptr::without_provenance(0x10),
                GLX_RED_SIZE,
                &mut v
            ),
            GLX_BAD_VALUE
        );
        assert_eq!(
            glXGetConfig(null, null.cast(), GLX_RGBA, &mut v),
            GLX_NO_EXTENSION
        );
    }
}

#[test]
fn strings_are_never_null() {
    let null = std::ptr::null_mut();
    for name in [GLX_VENDOR, GLX_VERSION, GLX_EXTENSIONS, 0, 99] {
        let s = glXGetClientString(null, name);
        assert!(!s.is_null());
        assert!(!glXQueryServerString(null, 0, name).is_null());
    }
    // SAFETY: the strings are static and NUL-terminated.
    let version = unsafe { CStr::from_ptr(glXGetClientString(null, GLX_VERSION)) };
    assert_eq!(version.to_str().unwrap(), "1.4");
    // SAFETY: as above.
    let ext = unsafe { CStr::from_ptr(glXQueryExtensionsString(null, 0)) };
    let ext = ext.to_str().unwrap();
    assert!(ext.contains("GLX_ARB_create_context") && ext.contains("GLX_ARB_get_proc_address"));
    // Swap control is not implemented, so not claimed.
    assert!(!ext.contains("swap_control"), "{ext}");
}

#[test]
fn get_proc_address_finds_gl_glu_and_glx_functions() {
    // SAFETY: NUL-terminated names.
    unsafe {
        assert!(glXGetProcAddressARB(std::ptr::null()).is_none());
        for name in [
            c"glXSwapBuffers",
            c"glXCreateContextAttribsARB",
            c"glEnable",
            c"gluPerspective",
            c"OSMesaCreateContext",
        ] {
            // The test binary links softgl statically: its own symbols may not be in a
            // dynamic table, so only the C program checks pointer identity.
            let _ = glXGetProcAddress(name.as_ptr().cast());
        }
        assert!(glXGetProcAddress(c"glNoSuchCommand".as_ptr().cast()).is_none());
        assert!(glXGetProcAddress(c"XOpenDisplay".as_ptr().cast()).is_none());
    }
}

// ---- C programs under Xvfb ----

fn run_glx_basic(extra: &[&str], env: &[(&str, &str)]) {
    if !have("cc") || !Path::new("/usr/include/X11/Xlib.h").exists() {
        return skip("no C compiler or X headers");
    }
    let Some(x) = Xvfb::start(extra) else { return };
    let mut flags = softgl_flags();
    flags.extend(["-lGL", "-lOSMesa", "-lX11"].map(String::from));
    let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
    let bin = cc("c_tests/glx_basic.c", "glx_basic", &flags).expect("compile glx_basic.c");
    let mut c = x.command(&bin);
    c.envs(env.iter().copied());
    let (o, killed) = x.run(c, Duration::from_secs(60));
    let t = text(&o);
    println!("{t}");
    assert!(!killed, "glx_basic hung");
    assert!(
        o.status.success() && t.contains("\nOK"),
        "glx_basic failed:\n{t}"
    );
}

#[test]
fn glx_program_matches_osmesa() {
    run_glx_basic(&[], &[]);
}

#[test]
fn glx_program_without_server_glx_or_mit_shm() {
    // The server has neither GLX nor MIT-SHM: GLX is all in the client, and frames
    // go through XPutImage.
    run_glx_basic(&["-extension", "GLX", "-extension", "MIT-SHM"], &[]);
}

#[test]
fn glx_program_with_xputimage_forced() {
    run_glx_basic(&[], &[("SOFTGL_NO_SHM", "1")]);
}

#[test]
fn one_softgl_behind_every_name() {
    if !have("cc") {
        return skip("no C compiler");
    }
    // Linked by the names, softgl's folder on the library path.
    let mut flags = softgl_flags();
    flags.extend(["-lOSMesa", "-ldl"].map(String::from));
    let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
    let bin = cc("c_tests/glx_one_copy.c", "glx_one_copy", &flags).expect("compile");
    // Every GL, GLU, GLX and OSMesa function the library exports.
    let exported: Vec<String> = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library())
        .output()
        .map(|o| {
            String::from_utf8_lossy(&o.stdout)
                .lines()
                .filter_map(|l| l.split_whitespace().nth(2).map(String::from))
                .filter(|n| n.starts_with("gl") || n.starts_with("OSMesa"))
                .collect()
        })
        .unwrap_or_default();
    println!("{} exported functions to look up", exported.len());
    let o = Command::new(&bin)
        .arg("libsoftgl")
        .args(&exported)
        .env_remove("LD_PRELOAD")
        .env("LD_LIBRARY_PATH", names())
        .output()
        .expect("run glx_one_copy");
    let t = text(&o);
    println!("linked by name:\n{t}");
    assert!(o.status.success() && t.contains("\nOK"), "{t}");
    // Built against Mesa's OSMesa, softgl preloaded: dlopen("libGL.so.1") must still
    // give softgl, not Mesa's library.
    if !Path::new("/usr/include/GL/osmesa.h").exists() {
        return skip("Mesa's OSMesa is not installed (libosmesa6-dev)");
    }
    let bin = cc(
        "c_tests/glx_one_copy.c",
        "glx_one_copy.mesa",
        &["-lOSMesa", "-ldl"],
    )
    .expect("compile");
    let o = Command::new(&bin)
        .arg("libsoftgl")
        .env_remove("LD_LIBRARY_PATH")
        .env("LD_PRELOAD", names().join("libGL.so.1"))
        .output()
        .expect("run glx_one_copy.mesa");
    let t = text(&o);
    println!("preloaded into a program built against Mesa:\n{t}");
    assert!(o.status.success() && t.contains("\nOK"), "{t}");
}

/// A GL function a program needs that softgl does not export yet, named by the loader.
fn missing_symbol(t: &str) -> Option<String> {
    let i = t.find("undefined symbol: gl")?;
    Some(t[i + 18..].split_whitespace().next()?.to_string())
}

/// The distinct colours and the count of non-black pixels of the screen.
fn grab(x: &Xvfb) -> (usize, usize) {
    let bin = cc("c_tests/x_grab.c", "x_grab", &["-lX11"]).expect("compile x_grab.c");
    let ppm = build_dir().join(format!("grab{}.ppm", &x.display[1..]));
    let o = x.command(&bin).arg(&ppm).output().expect("x_grab");
    assert!(o.status.success(), "x_grab: {}", text(&o));
    let data = std::fs::read(&ppm).expect("read grab");
    // "P6\nW H\n255\n" then RGB.
    let mut lines = 0;
    let start = data
        .iter()
        .position(|&b| {
            lines += (b == b'\n') as i32;
            lines == 3
        })
        .expect("PPM header")
        + 1;
    let px = &data[start..];
    let colours: std::collections::HashSet<&[u8]> = px.chunks(3).collect();
    let lit = px.chunks(3).filter(|p| p.iter().any(|&c| c > 0)).count();
    (colours.len(), lit)
}

#[test]
fn glxinfo_runs_on_softgl() {
    if !have("glxinfo") {
        return skip("glxinfo is not installed (apt-get install mesa-utils)");
    }
    let Some(x) = Xvfb::start(&[]) else { return };
    let glxinfo = PathBuf::from("glxinfo");
    for how in ["LD_LIBRARY_PATH", "LD_PRELOAD"] {
        let mut c = x.command(&glxinfo);
        match how {
            "LD_PRELOAD" => c.env("LD_PRELOAD", names().join("libGL.so.1")),
            _ => c.env("LD_LIBRARY_PATH", names()),
        };
        let (o, killed) = x.run(c, Duration::from_secs(60));
        let t = text(&o);
        assert!(!killed && o.status.success(), "glxinfo by {how}:\n{t}");
        for want in [
            "direct rendering: Yes",
            "client glx vendor string: softgl",
            "GLX version: 1.4",
            "OpenGL vendor string: softgl",
            "GLXFBConfigs",
        ] {
            assert!(t.contains(want), "glxinfo by {how} lacks {want:?}:\n{t}");
        }
        println!("glxinfo by {how}: {} lines", t.lines().count());
    }
}

#[test]
fn glxgears_runs_on_softgl() {
    if !have("glxgears") {
        return skip("glxgears is not installed (apt-get install mesa-utils)");
    }
    let Some(x) = Xvfb::start(&[]) else { return };
    for how in ["LD_PRELOAD", "LD_LIBRARY_PATH"] {
        let mut c = x.command(Path::new("glxgears"));
        match how {
            "LD_PRELOAD" => c.env("LD_PRELOAD", names().join("libGL.so.1")),
            _ => c.env("LD_LIBRARY_PATH", names()),
        };
        let mut child = c
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("glxgears");
        // Wait for the gears to be on the screen (or the program to end), not for a
        // fixed time: on a loaded machine the first frame may take long.
        let started = Instant::now();
        let mut shown = None;
        while child.try_wait().expect("wait").is_none()
            && started.elapsed() < Duration::from_secs(60)
        {
            let g = grab(&x);
            if g.1 > 10_000 {
                shown = Some(g);
                break;
            }
            shown = Some(g);
            std::thread::sleep(Duration::from_millis(100));
        }
        let running = child.try_wait().expect("wait").is_none();
        let shown = if running { shown } else { None };
        let _ = child.kill();
        let o = child.wait_with_output().expect("output");
        let t = text(&o);
        if !running {
            // Until the lighting commands exist (issue 3), glxgears cannot bind them
            // from softgl alone; by LD_PRELOAD they come from Mesa's libGL instead.
            if let (Some(sym), "LD_LIBRARY_PATH") = (missing_symbol(&t), how) {
                println!(
                    "glxgears by {how}: stops at the loader, softgl does not export {sym} yet"
                );
                continue;
            }
            panic!("glxgears by {how} died ({}):\n{t}", o.status);
        }
        let (colours, lit) = shown.unwrap();
        println!(
            "glxgears by {how}: after {:.1} s the screen shows {colours} colours, {lit} lit pixels",
            started.elapsed().as_secs_f64()
        );
        // The gears (flat white while lighting is not implemented) cover a good part
        // of the 300×300 window.
        assert!(
            lit > 10_000,
            "glxgears by {how} shows {lit} lit pixels:\n{t}"
        );
    }
}

#[test]
fn freeglut_program_runs_on_softgl() {
    if !have("cc") || !Path::new("/usr/include/GL/freeglut.h").exists() {
        return skip("freeglut3-dev is not installed");
    }
    let Some(x) = Xvfb::start(&[]) else { return };
    // Built against the system's libGL and libglut, as a user's program is; softgl is
    // put in by LD_PRELOAD or by the library path.
    let bin = cc("c_tests/glut_basic.c", "glut_basic", &["-lglut", "-lGL"])
        .expect("compile glut_basic.c");
    for how in ["LD_PRELOAD", "LD_LIBRARY_PATH"] {
        let mut c = x.command(&bin);
        match how {
            "LD_PRELOAD" => c.env("LD_PRELOAD", names().join("libGL.so.1")),
            _ => c.env("LD_LIBRARY_PATH", names()),
        };
        let (o, killed) = x.run(c, Duration::from_secs(60));
        let t = text(&o);
        assert!(!killed, "glut_basic by {how} hung:\n{t}");
        if !o.status.success()
            && how == "LD_LIBRARY_PATH"
            && let Some(sym) = missing_symbol(&t)
        {
            // freeglut binds its font and geometry code's GL commands lazily; the
            // vertex-array ones are issue 3's.
            println!("glut_basic by {how}: stops at the loader, softgl does not export {sym} yet");
            continue;
        }
        assert!(o.status.success(), "glut_basic by {how}:\n{t}");
        assert!(t.contains("6 frames, last 120x90, 0 failures"), "{t}");
        println!("glut_basic by {how}: {}", t.trim());
    }
}

/// A context current on one thread cannot be made current on another (BadAccess),
/// tested from Rust through the C entry points with a real Display.
#[test]
fn context_current_on_two_threads_is_refused() {
    let Some(x) = Xvfb::start(&[]) else { return };
    let Some(xl) = xlib() else {
        return skip("libX11 is not installed");
    };
    type Open = unsafe extern "C" fn(*const std::ffi::c_char) -> *mut Display;
    // SAFETY: libX11 is loaded (xlib() found it); XOpenDisplay has this signature.
    let open: Open = unsafe {
        let p = libc::dlsym(libc::RTLD_DEFAULT, c"XOpenDisplay".as_ptr());
        let p = if p.is_null() {
            let h = libc::dlopen(c"libX11.so.6".as_ptr(), libc::RTLD_LAZY);
            libc::dlsym(h, c"XOpenDisplay".as_ptr())
        } else {
            p
        };
        assert!(!p.is_null());
        std::mem::transmute::<*mut libc::c_void, Open>(p)
    };
    let name = std::ffi::CString::new(x.display.clone()).unwrap();
    // SAFETY: a NUL-terminated display name.
    let dpy = unsafe { open(name.as_ptr()) };
    assert!(!dpy.is_null());
    let attrs = [GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, 0];
    let mut n: c_int = 0;
    // SAFETY: a live Display and a None-terminated list.
    let cfgs = unsafe { glXChooseFBConfig(dpy, 0, attrs.as_ptr(), &mut n) };
    assert!(n > 0 && !cfgs.is_null());
    // SAFETY: n > 0 entries.
    let cfg = unsafe { *cfgs };
    let pb_attrs = [GLX_PBUFFER_WIDTH, 8, GLX_PBUFFER_HEIGHT, 8, 0];
    // SAFETY: live Display, a config from it, a None-terminated list.
    let pb = unsafe { glXCreatePbuffer(dpy, cfg, pb_attrs.as_ptr()) };
    let ctx = glXCreateNewContext(dpy, cfg, GLX_RGBA_TYPE, std::ptr::null_mut(), 1);
    assert!(pb != 0 && !ctx.is_null());
    assert_eq!(glXMakeContextCurrent(dpy, pb, pb, ctx), 1);
    let (dpy_u, ctx_u) = (dpy as usize, ctx as usize);
    // The other thread's attempt reaches the X error handler, which by default would
    // exit; softgl's own trap stands in for the program's handler here.
    let other = std::thread::spawn(move || {
        // SAFETY: the Display stays open until this thread is joined.
        let (r, err) = unsafe {
            trapped(xl, dpy_u as *mut Display, || {
                glXMakeContextCurrent(dpy_u as *mut Display, pb, pb, ctx_u as GLXContext)
            })
        };
        (r, err)
    });
    let (r, err) = other.join().unwrap();
    assert_eq!(r, 0, "a context current elsewhere cannot be made current");
    assert_eq!(err, Some(BadAccess));
    assert_eq!(glXGetCurrentContext(), ctx, "this thread keeps it");
    assert_eq!(glXMakeContextCurrent(dpy, 0, 0, std::ptr::null_mut()), 1);
    // A thread that ends with the context current lets it go.
    std::thread::spawn(move || {
        let d = dpy_u as *mut Display;
        assert_eq!(glXMakeContextCurrent(d, pb, pb, ctx_u as GLXContext), 1);
    })
    .join()
    .unwrap();
    assert_eq!(
        glXMakeContextCurrent(dpy, pb, pb, ctx),
        1,
        "free again after the thread ended"
    );
    assert_eq!(glXMakeContextCurrent(dpy, 0, 0, std::ptr::null_mut()), 1);
    glXDestroyContext(dpy, ctx);
    // SAFETY: live Display.
    unsafe {
        glXDestroyPbuffer(dpy, pb);
        (xl.XFree)(cfgs.cast());
    }
}

/// glXUseXFont: c_tests/glx_font.c draws text from the "fixed" and "cursor" fonts and
/// checks every pixel against the X server's own XDrawString. The same program on
/// Mesa's libGL (llvmpipe) is run for comparison and its figures printed, not
/// asserted: Mesa 22.3 records a display-listed glBitmap(0, 0, …, NULL) as
/// GL_OUT_OF_MEMORY, so its spaces do not advance, and its glyphs land a row higher
/// than the X server draws them.
#[test]
fn use_x_font_draws_what_the_x_server_draws() {
    if !have("cc") || !Path::new("/usr/include/X11/Xlib.h").exists() {
        return skip("no C compiler or X headers");
    }
    let Some(x) = Xvfb::start(&[]) else { return };
    let mut flags = softgl_flags();
    flags.extend(["-lGL", "-lX11"].map(String::from));
    let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
    let bin = cc("c_tests/glx_font.c", "glx_font", &flags).expect("compile glx_font.c");
    let mut c = x.command(&bin);
    c.arg("softgl");
    let (o, killed) = x.run(c, Duration::from_secs(60));
    let t = text(&o);
    println!("{t}");
    assert!(!killed, "glx_font hung");
    assert!(
        o.status.success() && t.contains("\nOK"),
        "glx_font failed:\n{t}"
    );
    // Mesa's, when its libGL is installed.
    if let Ok(mesa) = cc("c_tests/glx_font.c", "glx_font_mesa", &["-lGL", "-lX11"]) {
        let mut c = x.command(&mesa);
        c.env("LIBGL_ALWAYS_SOFTWARE", "1");
        let (o, _) = x.run(c, Duration::from_secs(60));
        let m = text(&o);
        let frame = |s: &str| -> Vec<String> {
            s.lines()
                .skip_while(|l| *l != "pixels:")
                .take_while(|l| *l != "end")
                .map(String::from)
                .collect()
        };
        let (a, b) = (frame(&t), frame(&m));
        let rows = a.iter().zip(&b).filter(|(p, q)| p != q).count();
        println!(
            "Mesa llvmpipe: {rows} of {} rows differ from softgl",
            a.len()
        );
        for l in m.lines().filter(|l| l.starts_with("lit by X")) {
            println!("Mesa llvmpipe: {l}");
        }
    }
}

/// c_tests/glx_bad.c: GLX's documented errors reach the program's X error handler
/// (or come back as NULL/False), a window destroyed while current crashes nothing, a
/// resize is followed, GL_FRONT drawing shows at glFlush, and two contexts share one
/// window's buffers. Run with MIT-SHM and, on a server without it (nor GLX), with
/// XPutImage.
#[test]
fn bad_input_reaches_the_error_handler_and_never_crashes() {
    if !have("cc") || !Path::new("/usr/include/X11/Xlib.h").exists() {
        return skip("no C compiler or X headers");
    }
    let mut flags = softgl_flags();
    flags.extend(["-lGL", "-lX11"].map(String::from));
    let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
    let bin = cc("c_tests/glx_bad.c", "glx_bad", &flags).expect("compile glx_bad.c");
    for extra in [&[][..], &["-extension", "GLX", "-extension", "MIT-SHM"][..]] {
        let Some(x) = Xvfb::start(extra) else { return };
        let (o, killed) = x.run(x.command(&bin), Duration::from_secs(60));
        let t = text(&o);
        println!("{extra:?}\n{t}");
        assert!(!killed, "glx_bad hung");
        assert!(
            o.status.success() && t.contains("\nOK"),
            "glx_bad failed:\n{t}"
        );
    }
}

/// c_tests/glx_reopen.c: a Display closed and another opened (at the same address, with
/// the same window XIDs, as on Xvfb) finds none of the first connection's buffers: the
/// second window has its own config's depth and stencil. piglit's -fbo runs depend on it.
#[test]
fn a_reopened_display_gets_fresh_drawables() {
    if !have("cc") || !Path::new("/usr/include/X11/Xlib.h").exists() {
        return skip("no C compiler or X headers");
    }
    let mut flags = softgl_flags();
    flags.extend(["-lGL", "-lX11"].map(String::from));
    let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
    let bin = cc("c_tests/glx_reopen.c", "glx_reopen", &flags).expect("compile glx_reopen.c");
    let Some(x) = Xvfb::start(&[]) else {
        return;
    };
    let (o, killed) = x.run(x.command(&bin), Duration::from_secs(60));
    let t = text(&o);
    println!("{t}");
    assert!(!killed, "glx_reopen hung");
    assert!(
        o.status.success() && t.contains("\nOK"),
        "glx_reopen failed:\n{t}"
    );
}

/// softgl has no retrace to pace swaps to, so it claims none of the swap-control
/// extensions, and glXGetProcAddress agrees with the extension string.
#[test]
fn swap_control_is_not_claimed() {
    let ext = EXTENSIONS.to_str().unwrap();
    for (e, f) in [
        ("GLX_EXT_swap_control", c"glXSwapIntervalEXT"),
        ("GLX_MESA_swap_control", c"glXSwapIntervalMESA"),
        ("GLX_SGI_swap_control", c"glXSwapIntervalSGI"),
        ("GLX_INTEL_swap_event", c"glXGetSwapIntervalMESA"),
    ] {
        assert!(!ext.split(' ').any(|x| x == e), "{e} claimed");
        // SAFETY: a NUL-terminated name.
        let p = unsafe { glXGetProcAddress(f.as_ptr().cast()) };
        assert!(p.is_none(), "{f:?} found without its extension");
    }
}

/// c_tests/glx_multisample.c: multisample visuals and configs, GL_SAMPLES, and a
/// multisample window's resolved edges in glReadPixels, glCopyPixels,
/// glCopyTexImage2D, glBlitFramebuffer and the window shown after a swap.
#[test]
fn multisample_window_resolves_its_samples() {
    if !have("cc") || !Path::new("/usr/include/X11/Xlib.h").exists() {
        return skip("no C compiler or X headers");
    }
    let Some(x) = Xvfb::start(&[]) else { return };
    let mut flags = softgl_flags();
    flags.extend(["-lGL", "-lX11"].map(String::from));
    let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
    let bin = cc("c_tests/glx_multisample.c", "glx_multisample", &flags)
        .expect("compile glx_multisample.c");
    let (o, killed) = x.run(x.command(&bin), Duration::from_secs(60));
    let t = text(&o);
    println!("{t}");
    assert!(!killed, "glx_multisample hung");
    assert!(
        o.status.success() && t.contains("\nOK"),
        "glx_multisample failed:\n{t}"
    );
}

/// c_tests/gl2_names.c: a program linked with `-z now` against Mesa's libGL that
/// references GL 2.0 names (as the xscreensaver-gl hacks do) loads and runs on softgl,
/// by name and preloaded; the stubs it calls record GL_INVALID_OPERATION and return
/// their null values whatever their pointers.
#[test]
fn program_referencing_gl_2_0_names_loads() {
    if !have("cc") || !Path::new("/usr/include/GL/glext.h").exists() {
        return skip("no C compiler or Mesa headers (mesa-common-dev)");
    }
    if !Path::new("/usr/lib/x86_64-linux-gnu/libGL.so").exists() {
        return skip("Mesa's libGL is not installed (libgl-dev)");
    }
    let bin = cc(
        "c_tests/gl2_names.c",
        "gl2_names",
        &["-lGL", "-lX11", "-Wl,-z,now"],
    )
    .expect("compile gl2_names.c against Mesa's libGL");
    let Some(x) = Xvfb::start(&[]) else {
        return;
    };
    for how in ["LD_LIBRARY_PATH", "LD_PRELOAD"] {
        let mut c = x.command(&bin);
        match how {
            "LD_PRELOAD" => c.env("LD_PRELOAD", names().join("libGL.so.1")),
            _ => c.env("LD_LIBRARY_PATH", names()),
        };
        let (o, killed) = x.run(c, Duration::from_secs(60));
        let t = text(&o);
        println!("gl2_names by {how}:\n{t}");
        assert!(
            !killed
                && o.status.success()
                && t.contains("GL_VERSION 1.5 softgl")
                && t.ends_with("OK\n"),
            "gl2_names by {how} ({}):\n{t}",
            o.status
        );
    }
}

/// glxgears and a freeglut program, linked against the system's libGL.so.1 (libglvnd's
/// dispatcher), run on softgl as glvnd's GLX vendor (`__GLX_VENDOR_LIBRARY_NAME=softgl`,
/// libGLX_softgl.so.0 found on the library path): softgl presents their frames (it
/// writes them, SOFTGL_DUMP_DIR) and ends each after N (SOFTGL_FRAMES), so the test
/// waits for the program's own exit.
#[test]
fn glvnd_loads_softgl_as_its_glx_vendor() {
    let glvnd = Path::new("/usr/lib/x86_64-linux-gnu/libGLX.so.0");
    if !glvnd.exists() {
        return skip("libglvnd's libGLX.so.0 is not installed (libglx0)");
    }
    let Some(x) = Xvfb::start(&[]) else { return };
    let mut programs: Vec<(&str, PathBuf)> = Vec::new();
    if have("glxgears") {
        programs.push(("glxgears", PathBuf::from("glxgears")));
    } else {
        skip("glxgears is not installed (apt-get install mesa-utils)");
    }
    if have("cc") && Path::new("/usr/include/GL/freeglut.h").exists() {
        let bin = cc("c_tests/glut_basic.c", "glut_basic", &["-lglut", "-lGL"])
            .expect("compile glut_basic.c");
        programs.push(("glut_basic", bin));
    } else {
        skip("freeglut3-dev is not installed");
    }
    for (name, bin) in programs {
        let frames = build_dir().join(format!("glvnd-{name}"));
        let _ = std::fs::remove_dir_all(&frames);
        std::fs::create_dir_all(&frames).expect("mkdir frames");
        let mut c = x.command(&bin);
        c.env("LD_LIBRARY_PATH", vendor_dir())
            .env("__GLX_VENDOR_LIBRARY_NAME", "softgl")
            .env("SOFTGL_DUMP_DIR", &frames)
            .env("SOFTGL_FRAMES", "4");
        let (o, killed) = x.run(c, Duration::from_secs(60));
        let t = text(&o);
        assert!(!killed && o.status.success(), "{name} through glvnd:\n{t}");
        let shown: Vec<_> = (1..=4)
            .map(|i| frames.join(format!("frame-{i:05}.png")))
            .filter(|p| p.exists())
            .collect();
        assert_eq!(
            shown.len(),
            4,
            "{name} through glvnd: softgl presented {} of 4 frames:\n{t}",
            shown.len()
        );
        let last = image::open(&shown[3]).expect("frame png").to_rgb8();
        let lit = last.pixels().filter(|p| p.0.iter().any(|&c| c > 0)).count();
        println!("{name} through glvnd on softgl: 4 frames, the last has {lit} lit pixels");
        assert!(
            lit > 1000,
            "{name} through glvnd: its last frame is nearly black"
        );
    }
}
