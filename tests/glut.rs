//! Programs run by `softgl run` under an Xvfb of the test's own, their frames compared
//! with Mesa's llvmpipe on the same server:
//! - `softgl run --frames N --dump DIR` itself: a plain GLX program, double- and
//!   single-buffered, and glxgears: N frames, each a PNG, exit status 0;
//! - the lecture's GLUT demos (examples/glut/*.c), built as a user builds them
//!   (`cc … -lglut -lGLU -lGL`), replaying keys one per frame: each frame of softgl
//!   (`softgl run --dump`) against the same frame of Mesa's libGL on llvmpipe
//!   (LIBGL_ALWAYS_SOFTWARE=1, frames taken by the c_tests/frame_dump.c shim);
//! - glxgears on both, its wall clock made deterministic by c_tests/frozen_time.c.
//!
//! Every comparison prints max / share >2 / share >8 / PSNR per frame, and Mesa's own
//! spread (llvmpipe vs softpipe) beside it. A test whose tools are missing (Xvfb, cc,
//! freeglut3-dev, mesa-utils, Mesa's libGL) says so and passes.

#[path = "common/xvfb.rs"]
mod xvfb;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use softgl::tools::images::{Diff, Img};
use xvfb::*;

fn dir() -> PathBuf {
    build_dir("glut_tests")
}

fn softgl_exe() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_softgl"))
}

/// `softgl run --frames n --dump out -- program args…`, with `preload` put before it.
fn softgl_run(
    x: &Xvfb,
    program: &Path,
    args: &[&str],
    n: usize,
    out: &Path,
    preload: Option<&Path>,
) -> (String, bool, i32) {
    let mut c = x.command(&softgl_exe());
    c.env("SOFTGL_LIB", library())
        .args(["run", "--frames", &n.to_string(), "--dump"])
        .arg(out)
        .arg("--")
        .arg(program)
        .args(args);
    if let Some(p) = preload {
        c.env("LD_PRELOAD", p);
    }
    let (o, killed) = x.run(c, Duration::from_secs(120));
    (text(&o), killed, o.status.code().unwrap_or(-1))
}

/// The same program on Mesa's libGL (`driver`: llvmpipe or softpipe), its frames
/// written by the frame_dump shim.
fn mesa_run(
    x: &Xvfb,
    program: &Path,
    args: &[&str],
    n: usize,
    out: &Path,
    driver: &str,
    preload: &[&Path],
) -> Result<(), String> {
    let _ = std::fs::remove_dir_all(out);
    std::fs::create_dir_all(out).map_err(|e| e.to_string())?;
    let shim = frame_dump()?;
    let mut pre = vec![shim.display().to_string()];
    pre.extend(preload.iter().map(|p| p.display().to_string()));
    let mut c = x.command(program);
    c.args(args)
        .env("LD_PRELOAD", pre.join(":"))
        .env("LIBGL_ALWAYS_SOFTWARE", "1")
        .env("GALLIUM_DRIVER", driver)
        .env("FRAME_DUMP_DIR", out)
        .env("FRAME_DUMP_FRAMES", n.to_string());
    let (o, killed) = x.run(c, Duration::from_secs(120));
    if killed || !o.status.success() {
        return Err(format!("{} on {driver}: {}", program.display(), text(&o)));
    }
    Ok(())
}

fn frame_dump() -> Result<PathBuf, String> {
    cc(
        &dir(),
        "c_tests/frame_dump.c",
        "frame_dump.so",
        &["-shared", "-fPIC", "-lGL", "-lX11", "-ldl"],
    )
}

fn frozen_time() -> PathBuf {
    cc(
        &dir(),
        "c_tests/frozen_time.c",
        "frozen_time.so",
        &["-shared", "-fPIC", "-ldl"],
    )
    .expect("compile frozen_time.c")
}

/// The frames a run wrote, in order.
fn frames(out: &Path, ext: &str) -> Vec<Img> {
    let mut names: Vec<PathBuf> = std::fs::read_dir(out)
        .map(|d| d.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    names.retain(|p| p.extension().is_some_and(|e| e == ext));
    names.sort();
    names
        .iter()
        .map(|p| match ext {
            "png" => Img::load_png(p),
            _ => Img::load_ppm(p),
        })
        .collect::<Result<_, _>>()
        .expect("read frames")
}

fn have_glut() -> bool {
    Path::new("/usr/include/GL/freeglut.h").exists()
}

fn have_mesa_gl() -> bool {
    Path::new("/usr/lib/x86_64-linux-gnu/libGL.so.1").exists()
        || Command::new("sh")
            .args(["-c", "ldconfig -p | grep -q 'libGL.so.1 '"])
            .status()
            .is_ok_and(|s| s.success())
}

// ---- softgl run itself ----

#[test]
fn softgl_run_dumps_and_ends_a_glx_program() {
    if !have("cc") || !Path::new("/usr/include/GL/glx.h").exists() || !have_mesa_gl() {
        return skip("no C compiler, GLX headers or libGL to link with");
    }
    let Some(x) = Xvfb::start(&[]) else { return };
    // Linked against the system's libGL, as a user's program is: softgl run puts
    // softgl in its place.
    let bin = cc(
        &dir(),
        "c_tests/glx_frames.c",
        "glx_frames",
        &["-lGL", "-lX11"],
    )
    .expect("compile glx_frames.c");
    for mode in ["double", "single"] {
        let out = dir().join(format!("glx_frames.{mode}"));
        // A stale frame from an earlier run must not survive.
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("frame-00009.png"), b"stale").unwrap();
        let (t, killed, code) = softgl_run(&x, &bin, &[mode], 3, &out, None);
        assert!(!killed, "glx_frames {mode} was not ended:\n{t}");
        assert_eq!(code, 0, "glx_frames {mode}:\n{t}");
        assert!(t.contains("vendor: softgl"), "{t}");
        let f = frames(&out, "png");
        assert_eq!(f.len(), 3, "{mode}: 3 frames and no more");
        for (k, img) in f.iter().enumerate() {
            let k = k as u32 + 1;
            assert_eq!((img.width, img.height), (64, 48));
            // Top-left corner: the clear colour of frame k; the middle: the triangle.
            let want = [(10 * k) as u8, (255 - 10 * k) as u8, 128];
            assert_eq!(&img.rgb[..3], &want, "{mode} frame {k} corner");
            let mid = 3 * (24 * 64 + 32) as usize;
            assert_eq!(
                &img.rgb[mid..mid + 3],
                &[255, 255, 255],
                "{mode} frame {k} middle"
            );
        }
        println!("glx_frames {mode}: 3 frames dumped, exit status 0");
    }
}

#[test]
fn glxgears_through_softgl_run_matches_llvmpipe() {
    if !have("glxgears") || !have("cc") {
        return skip("glxgears (mesa-utils) or cc is not installed");
    }
    let Some(x) = Xvfb::start(&[]) else { return };
    let gears = PathBuf::from("/usr/bin/glxgears");
    let clock = frozen_time();
    let out = dir().join("glxgears.softgl");
    let n = 3;
    let (t, killed, code) = softgl_run(&x, &gears, &[], n, &out, Some(&clock));
    assert!(!killed && code == 0, "glxgears on softgl ({code}):\n{t}");
    let soft = frames(&out, "png");
    assert_eq!(soft.len(), n);
    // The gears turn 70°/s and the frozen clock steps 0.1 s a frame: each frame differs.
    assert!(
        soft[0] != soft[1] && soft[1] != soft[2],
        "the gears must turn"
    );
    let lit = soft[0].rgb.chunks(3).filter(|p| p != &[0, 0, 0]).count();
    assert!(lit > 20_000, "{lit} lit pixels of 300x300");
    let mout = dir().join("glxgears.llvmpipe");
    if let Err(e) = mesa_run(&x, &gears, &[], n, &mout, "llvmpipe", &[&clock]) {
        return skip(&format!("Mesa's glxgears run failed: {e}"));
    }
    let mesa = frames(&mout, "ppm");
    let sout = dir().join("glxgears.softpipe");
    let spread = mesa_run(&x, &gears, &[], n, &sout, "softpipe", &[&clock])
        .map(|_| frames(&sout, "ppm"))
        .unwrap_or_default();
    compare("glxgears", &soft, &mesa, &spread, GEARS);
}

/// Thresholds: max channel difference, share of pixels off by more than 2 (%), PSNR.
#[derive(Clone, Copy)]
struct Limit {
    max: u8,
    over2: f64,
    psnr: f64,
}

/// glxgears: lit, flat-shaded gears. Measured: softgl's three frames equal
/// llvmpipe's byte for byte, while llvmpipe and softpipe differ by up to 216 on
/// 0.002–0.006% of the pixels (52.97–59.73 dB). The limit is Mesa's own spread.
const GEARS: Limit = Limit {
    max: 255,
    over2: 0.01,
    psnr: 50.0,
};

fn compare(name: &str, soft: &[Img], mesa: &[Img], spread: &[Img], limit: Limit) {
    assert_eq!(
        soft.len(),
        mesa.len(),
        "{name}: softgl presented {} frames, Mesa {}",
        soft.len(),
        mesa.len()
    );
    let mut worst: Option<Diff> = None;
    for (k, (s, m)) in soft.iter().zip(mesa).enumerate() {
        let d = Diff::between(s, m).unwrap_or_else(|e| panic!("{name} frame {}: {e}", k + 1));
        let sp = spread
            .get(k)
            .and_then(|p| Diff::between(m, p).ok())
            .map(|d| d.to_string())
            .unwrap_or_else(|| "-".into());
        println!(
            "{name} frame {}: softgl vs llvmpipe {d} dB; llvmpipe vs softpipe {sp}",
            k + 1
        );
        if std::env::var_os("SOFTGL_KEEP_DIFFS").is_some()
            && let Some(a) = s.amplified_difference(m)
        {
            let _ = a.save_png(&dir().join(format!("{name}.{}.diff.png", k + 1)));
        }
        assert!(
            d.max <= limit.max && d.over2 <= limit.over2 && d.psnr >= limit.psnr,
            "{name} frame {}: {d} beyond {} / {}% / {} dB",
            k + 1,
            limit.max,
            limit.over2,
            limit.psnr
        );
        if worst.is_none_or(|w| d.psnr < w.psnr) {
            worst = Some(d);
        }
    }
    if let Some(w) = worst {
        println!("{name}: {} frames, worst {w} dB", soft.len());
    }
}

// ---- the lecture's GLUT demos ----

/// One replay of a demo: its keys (one a frame from the second frame on) and how many
/// frames to compare.
struct Replay {
    name: &'static str,
    program: &'static str,
    keys: &'static str,
    /// Frames presented per key: one per window drawn each time.
    windows: usize,
    limit: Limit,
}

const REPLAYS: &[Replay] = &[
    // The slide's quad, then each texture environment: MODULATE, REPLACE, DECAL,
    // BLEND, ADD; then tiled 2x and 4x with each wrap mode.
    Replay {
        name: "quad_env_wrap",
        program: "texture_demo",
        keys: "1eeeeettwww",
        windows: 1,
        // Measured: every frame equal to llvmpipe's byte for byte (softpipe too).
        limit: Limit {
            max: 2,
            over2: 0.0,
            psnr: 60.0,
        },
    },
    // The picture on a plane in perspective through the six minification filters,
    // then nearest magnification and the rotating texture matrix.
    Replay {
        name: "plane_filters",
        program: "texture_demo",
        keys: "2ffffffgx",
        windows: 1,
        // Measured worst: 181 / 5.400% / 32.66 dB (NEAREST_MIPMAP_LINEAR), 156 / 4.460% /
        // 31.37 dB (NEAREST_MIPMAP_NEAREST): where the nearest level changes across the
        // plane (llvmpipe takes one LOD per 2x2 quad). The linear filters: under 1%,
        // >46 dB. Mesa's own llvmpipe vs softpipe: up to 181 / 1.953% / 36.06 dB.
        limit: Limit {
            max: 255,
            over2: 7.0,
            psnr: 30.0,
        },
    },
    // The MIP-mapped floor to the horizon, every minification filter, tiles 2x.
    Replay {
        name: "floor_mipmaps",
        program: "texture_demo",
        keys: "3fffffft",
        windows: 1,
        // Measured worst: 94 / 3.716% / 34.76 dB, 95 / 1.424% / 30.57 dB (the nearest-
        // level filters at the horizon); LINEAR_MIPMAP_LINEAR 7 / 2.029% / 52.64 dB.
        // Mesa's own llvmpipe vs softpipe: up to 85 / 4.792% / 37.22 dB.
        limit: Limit {
            max: 255,
            over2: 5.0,
            psnr: 29.0,
        },
    },
    // The lit cube, spinning; lighting off; environments.
    Replay {
        name: "cube",
        program: "texture_demo",
        keys: "4..le.e",
        windows: 1,
        // Measured worst: 7 / 1.263% / 54.93 dB (lit, MIP-mapped). Mesa's own llvmpipe
        // vs softpipe: up to 147 / 0.600% / 53.97 dB.
        limit: Limit {
            max: 16,
            over2: 2.0,
            psnr: 50.0,
        },
    },
    // The sphere-mapped teapot; without lighting; help text off.
    Replay {
        name: "teapot",
        program: "texture_demo",
        keys: "5..lh",
        windows: 1,
        // Measured worst: 16 / 0.158% / 62.89 dB. Mesa's own llvmpipe vs softpipe: up
        // to 168 / 0.717% / 51.56 dB.
        limit: Limit {
            max: 32,
            over2: 0.5,
            psnr: 55.0,
        },
    },
    // Two windows (a double-buffered view, a single-buffered info window flushed
    // after each view frame), GLUT's shapes, bitmap and stroke fonts, the menu's
    // callback, a resize.
    Replay {
        name: "glut_styles",
        program: "glut_styles",
        keys: "swr..ss.ws",
        windows: 2,
        // Measured: the info window's frames equal llvmpipe's (before softgl's thin
        // lines on pixel boundaries took llvmpipe's side, its axis-aligned wire cube was
        // 191 / 1.219% / 23.33 dB off); the view's worst 229 / 0.277% / 36.79 dB and
        // 229 / 0.107% / 34.26 dB (the wide stroke-font lines' ends). Mesa's own
        // llvmpipe vs softpipe: up to 235 / 5.703% / 24.19 dB.
        limit: Limit {
            max: 255,
            over2: 0.5,
            psnr: 32.0,
        },
    },
];

fn replay(r: &Replay) {
    if !have("cc") || !have_glut() || !have_mesa_gl() {
        return skip("no C compiler, freeglut3-dev or Mesa's libGL");
    }
    let Some(x) = Xvfb::start(&[]) else { return };
    let src = format!("examples/glut/{}.c", r.program);
    let bin = cc(&dir(), &src, r.program, &["-lglut", "-lGLU", "-lGL", "-lm"])
        .unwrap_or_else(|e| panic!("compile {src}: {e}"));
    let n = (r.keys.len() + 1) * r.windows;
    let args = ["--keys", r.keys];
    let out = dir().join(format!("{}.softgl", r.name));
    let (t, killed, code) = softgl_run(&x, &bin, &args, n, &out, None);
    assert!(!killed && code == 0, "{} on softgl ({code}):\n{t}", r.name);
    let soft = frames(&out, "png");
    // The keys change the picture: most frames differ from the one before.
    let changed = soft.windows(2).filter(|w| w[0] != w[1]).count();
    assert!(
        changed * 2 >= soft.len(),
        "{}: only {changed} of {} frames changed",
        r.name,
        soft.len()
    );
    let mout = dir().join(format!("{}.llvmpipe", r.name));
    mesa_run(&x, &bin, &args, n, &mout, "llvmpipe", &[]).expect("Mesa llvmpipe run");
    let mesa = frames(&mout, "ppm");
    let sout = dir().join(format!("{}.softpipe", r.name));
    let spread = mesa_run(&x, &bin, &args, n, &sout, "softpipe", &[])
        .map(|_| frames(&sout, "ppm"))
        .unwrap_or_default();
    compare(r.name, &soft, &mesa, &spread, r.limit);
}

#[test]
fn texture_demo_quad_matches_llvmpipe() {
    replay(&REPLAYS[0]);
}

#[test]
fn texture_demo_plane_matches_llvmpipe() {
    replay(&REPLAYS[1]);
}

#[test]
fn texture_demo_floor_matches_llvmpipe() {
    replay(&REPLAYS[2]);
}

#[test]
fn texture_demo_cube_matches_llvmpipe() {
    replay(&REPLAYS[3]);
}

#[test]
fn texture_demo_teapot_matches_llvmpipe() {
    replay(&REPLAYS[4]);
}

#[test]
fn glut_styles_matches_llvmpipe() {
    replay(&REPLAYS[5]);
}

/// An OSMesa program (a lecture program built against Mesa's libOSMesa): each
/// glFlush/glFinish is a frame, and the last is the picture the program saves.
#[test]
fn softgl_run_dumps_osmesa_frames() {
    let Ok(flags) = Command::new("pkg-config")
        .args(["--cflags", "--libs", "osmesa", "glu"])
        .output()
    else {
        return skip("no pkg-config");
    };
    if !flags.status.success() || !have("cc") {
        return skip("Mesa's OSMesa (libosmesa6-dev) or cc is not installed");
    }
    let flags = String::from_utf8_lossy(&flags.stdout).into_owned();
    let mut args: Vec<&str> = flags.split_whitespace().collect();
    args.push("-lm");
    let bin = cc(
        &dir(),
        "examples/textured_quad.c",
        "textured_quad.mesa",
        &args,
    )
    .expect("compile textured_quad.c");
    let out = dir().join("textured_quad.frames");
    let ppm = dir().join("textured_quad.ppm");
    let o = Command::new(softgl_exe())
        .env("SOFTGL_LIB", library())
        .args(["run", "--dump"])
        .arg(&out)
        .arg(&bin)
        .arg(&ppm)
        .output()
        .expect("softgl run");
    assert!(o.status.success(), "{}", text(&o));
    let f = frames(&out, "png");
    let saved = Img::load_ppm(&ppm).expect("the program's picture");
    println!("textured_quad on OSMesa: {} frames", f.len());
    assert!(!f.is_empty());
    assert!(
        f.last() == Some(&saved),
        "the last frame is the saved picture"
    );
}
