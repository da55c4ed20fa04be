//! OpenGL ES 1.1 through softgl's EGL:
//! - c_tests/gles1_render.c (an ES 1.1 context on the surfaceless platform, DISPLAY
//!   unset: fixed-point arrays, x-suffixed matrix, light and material calls, a paletted
//!   texture, a point size array; then the ES entry points' errors) on softgl by name
//!   (`libEGL.so.1`, `libGLESv1_CM.so.1` in a names folder), as a glvnd vendor through
//!   the system's libGLESv1_CM, and on Mesa's ES 1.1 (llvmpipe) as the reference;
//! - one of Debian's xscreensaver-gl hacks (`gears`), which picks an
//!   `EGL_OPENGL_ES_BIT` config and then binds OpenGL, run for a bounded number of
//!   frames under an Xvfb of its own: it must draw lit gears.
//!
//! Without cc, the EGL/GLES headers, Mesa's EGL or xscreensaver-gl the tests say so
//! and pass.

#[path = "common/xvfb.rs"]
mod xvfb;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::Duration;

use softgl::tools::images::{Diff, Img};
use xvfb::*;

// Measured (64×64) against llvmpipe: max 8, 7.2% of the pixels off by more than 2 and
// none by more than 8, PSNR 49.8 dB (the lit quad's shading rounds differently by a few
// steps). A point size array or paletted texture read wrongly changes whole blocks of
// pixels by far more than 8. The bounds leave a little room.
const MIN_PSNR: f64 = 45.0;
const MAX_OVER8: f64 = 0.5;

fn dir() -> PathBuf {
    build_dir("gles_tests")
}

fn names() -> PathBuf {
    names_in(&dir())
}

#[derive(Clone, Copy, Debug)]
enum Via {
    Names,
    Glvnd,
    Mesa,
}

fn run(bin: &Path, args: &[&str], via: Via) -> Output {
    let mut c = Command::new(bin);
    c.args(args)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("LD_PRELOAD")
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("EGL_PLATFORM");
    match via {
        Via::Names => c.env("LD_LIBRARY_PATH", names()),
        Via::Glvnd => {
            let json = softgl::tools::lecture::make_vendor_dir(&library(), &dir().join("vendor"))
                .expect("vendor folder");
            c.env("__EGL_VENDOR_LIBRARY_FILENAMES", json)
        }
        Via::Mesa => c
            .env("__EGL_VENDOR_LIBRARY_FILENAMES", MESA_EGL_VENDOR)
            .env("LIBGL_ALWAYS_SOFTWARE", "1"),
    };
    c.output().expect("run an OpenGL ES program")
}

#[test]
fn gles1_context_draws_like_mesa_and_reports_the_specs_errors() {
    let headers = ["/usr/include/EGL/egl.h", "/usr/include/GLES/gl.h"];
    if !have("cc") || headers.iter().any(|h| !Path::new(h).exists()) {
        return skip("cc and the EGL and GLES headers are needed (libegl-dev, libgles-dev)");
    }
    let bin = cc(
        &dir(),
        "c_tests/gles1_render.c",
        "gles1_render",
        &["-lEGL", "-lGLESv1_CM"],
    )
    .unwrap_or_else(|e| panic!("compile gles1_render.c:\n{e}"));
    let mut vias = vec![Via::Names, Via::Glvnd];
    let mesa = Path::new(MESA_EGL_VENDOR).exists();
    if mesa {
        vias.push(Via::Mesa);
    } else {
        skip("Mesa's EGL (libegl-mesa0) is needed as the reference; softgl alone is run");
    }
    let mut images = Vec::new();
    for via in vias {
        let out = dir().join(format!("gles1-{via:?}.ppm"));
        let o = run(&bin, &[out.to_str().unwrap()], via);
        let t = text(&o);
        assert!(o.status.success(), "gles1_render by {via:?}:\n{t}");
        let want = if matches!(via, Via::Mesa) {
            "llvmpipe"
        } else {
            "softgl"
        };
        assert!(t.contains(want), "gles1_render by {via:?} ran on: {t}");
        assert!(
            t.contains("version: OpenGL ES-CM 1.1"),
            "gles1_render by {via:?}: {t}"
        );
        let last = t.lines().find(|l| l.contains("checks")).unwrap_or("");
        assert!(last.contains(", 0 failed"), "gles1_render by {via:?}:\n{t}");
        println!("gles1_render by {via:?}: {last}");
        images.push(Img::load_ppm(&out).expect("gles1_render's image"));
    }
    assert!(
        images[0] == images[1],
        "softgl by name and as a glvnd vendor draw different images"
    );
    if mesa {
        let d = Diff::between(&images[0], &images[2]).expect("same size");
        println!("OpenGL ES 1.1, softgl vs llvmpipe (max / >2 / >8 / PSNR): {d}");
        assert!(
            d.psnr >= MIN_PSNR && d.over8 <= MAX_OVER8,
            "softgl vs llvmpipe {d} (need PSNR ≥ {MIN_PSNR}, ≤ {MAX_OVER8}% > 8); images in {}",
            dir().display()
        );
    }
}

#[test]
fn xscreensaver_gears_runs_on_softgls_egl() {
    let gears = Path::new("/usr/libexec/xscreensaver/gears");
    if !gears.exists() {
        return skip("xscreensaver-gl is not installed (its gears hack is run)");
    }
    let Some(x) = Xvfb::start(&[]) else {
        return;
    };
    let dump = dir().join("gears-frames");
    let _ = std::fs::remove_dir_all(&dump);
    std::fs::create_dir_all(&dump).expect("frame folder");
    let mut c = x.command(gears);
    c.args(["-delay", "0"])
        .env_remove("LD_PRELOAD")
        .env("LD_LIBRARY_PATH", names())
        .env("HOME", dir())
        .env("SOFTGL_FRAMES", "20")
        .env("SOFTGL_DUMP_DIR", &dump);
    let (o, _) = x.run(c, Duration::from_secs(120));
    let t = text(&o);
    assert!(o.status.success(), "gears on softgl ({:?}):\n{t}", o.status);
    assert!(
        !t.contains("no matching EGL config"),
        "gears found no config:\n{t}"
    );
    let last = dump.join("frame-00020.png");
    let img = Img::load_png(&last).unwrap_or_else(|e| panic!("{}: {e}\n{t}", last.display()));
    // Lit gears over black: part of the window is gear, in many shades.
    let lit = img
        .rgb
        .chunks_exact(3)
        .filter(|p| p.iter().any(|&v| v > 40))
        .count();
    let shades: std::collections::BTreeSet<&[u8]> = img.rgb.chunks_exact(3).collect();
    let share = lit as f64 / (img.width * img.height) as f64;
    println!(
        "gears frame 20: {:.1}% lit pixels, {} colours",
        100.0 * share,
        shades.len()
    );
    assert!(
        // gears' view is random (seen edge on, about 2% of the window is gear): a blank or
        // flat-cleared frame has no lit pixel and a handful of colours.
        share > 0.005 && shades.len() > 50,
        "gears drew {:.2}% lit pixels in {} colours ({})",
        100.0 * share,
        shades.len(),
        last.display()
    );
}
