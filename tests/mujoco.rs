//! A real program on softgl: MuJoCo's renderer (python `mujoco`, MUJOCO_GL=osmesa),
//! which needs GL 1.5, ARB_framebuffer_object and ARB_vertex_buffer_object. It draws
//! c_tests/mujoco_scene.py's scene (a checkered reflective floor, lit boxes, spheres
//! and a capsule, a shadow-casting spot light: a depth texture rendered into a
//! framebuffer object, a 4-sample main buffer resolved by glBlitFramebuffer) through
//! softgl and through Mesa's OSMesa (llvmpipe), and compares the two images.
//!
//! Without python3, the mujoco module (`pip install mujoco`) or Mesa's libOSMesa the
//! test says so and passes.

use std::path::Path;
use std::process::Command;

use softgl::tools::images::{Diff, Img};

/// Mesa's OSMesa, the reference.
const MESA_OSMESA: &str = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";

// Measured (320×240): llvmpipe vs softpipe differ by PSNR 38.97 dB, max 98, 4.37% of
// pixels > 2: the 4-sample resolve at every silhouette and the floor's texture
// filtering. softgl vs llvmpipe: 35.62 dB, max 149, 0.29% > 2, since softgl
// multisamples as llvmpipe does (the rotated 4× grid, shaded once a pixel; with a
// regular 2×2 grid of shaded samples it was 33.96 dB, 8.05% > 2). Without
// multisampling 35.36 dB (0.59% > 2), without multisampling and shadows 57.11 dB —
// the rest is shadow tests near contact lines and on the spheres: the shadow map softgl
// renders is ~2034 depth units (1.2e-4) nearer the light's far plane than llvmpipe's,
// though a lone polygon with MuJoCo's offset (-16, -512) matches llvmpipe to one unit
// (cause not found yet). The bounds leave a little room below the measured figures.
const MIN_PSNR: f64 = 34.5;
const MAX_OVER2: f64 = 1.0;

// The repository, the build folder and the skip message of the other process tests.
#[path = "common/xvfb.rs"]
mod xvfb;
use xvfb::{profile_dir, repo, skip};

fn render(out: &Path, env: &[(&str, &str)]) -> Result<Img, String> {
    render_with("osmesa", out, env)
}

/// The scene through MUJOCO_GL=`gl` (osmesa or egl), with no X server to reach.
fn render_with(gl: &str, out: &Path, env: &[(&str, &str)]) -> Result<Img, String> {
    let script = repo().join("c_tests/mujoco_scene.py");
    let mut cmd = Command::new("python3");
    cmd.arg(&script).arg(out).args(["320", "240"]);
    cmd.env("MUJOCO_GL", gl)
        .env_remove("PYOPENGL_PLATFORM")
        .env_remove("DISPLAY")
        .env_remove("EGL_PLATFORM")
        .env_remove("__EGL_VENDOR_LIBRARY_FILENAMES");
    for (k, v) in env {
        cmd.env(k, v);
    }
    let o = cmd.output().map_err(|e| format!("python3: {e}"))?;
    if !o.status.success() {
        return Err(format!(
            "{} failed ({}):\n{}",
            script.display(),
            o.status,
            String::from_utf8_lossy(&o.stderr)
        ));
    }
    Img::load_ppm(out)
}

fn has_mujoco() -> bool {
    Command::new("python3")
        .args(["-c", "import mujoco"])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// `cargo test` refreshes deps/libsoftgl.so, `cargo build` the copy beside it: the newer.
fn built_library() -> std::path::PathBuf {
    [
        profile_dir().join("libsoftgl.so"),
        profile_dir().join("deps/libsoftgl.so"),
    ]
    .into_iter()
    .filter_map(|p| Some((std::fs::metadata(&p).ok()?.modified().ok()?, p)))
    .max_by_key(|(t, _)| *t)
    .map(|(_, p)| p)
    .expect("libsoftgl.so is built beside the tests")
}

#[test]
fn mujoco_renders_like_llvmpipe() {
    if !has_mujoco() {
        return skip("python3 with the mujoco module is needed (pip install mujoco)");
    }
    if !Path::new(MESA_OSMESA).exists() {
        return skip("Mesa's libOSMesa.so.8 is needed as the reference (libosmesa6-dev)");
    }
    let dir = profile_dir().join("mujoco_tests");
    std::fs::create_dir_all(&dir).expect("mkdir mujoco_tests");
    // PyOpenGL loads "libOSMesa.so" (then .so.8) by name: both are softgl in the names
    // folder, first on the library path.
    let lib = built_library();
    let names = dir.join("names");
    softgl::tools::lecture::make_names(&lib, &names).expect("names folder");
    let names_s = names.display().to_string();

    let mesa = render(
        &dir.join("llvmpipe.ppm"),
        &[("PYOPENGL_OSMESA_LIBRARY", MESA_OSMESA)],
    )
    .expect("MuJoCo on Mesa's OSMesa");
    let ours = render(
        &dir.join("softgl.ppm"),
        &[
            ("LD_LIBRARY_PATH", &names_s),
            (
                "PYOPENGL_OSMESA_LIBRARY",
                &format!("{names_s}/libOSMesa.so.8"),
            ),
        ],
    )
    .expect("MuJoCo on softgl");
    // Make sure softgl drew it, not Mesa found some other way.
    assert!(
        ours != mesa,
        "softgl's image is byte-identical to Mesa's: was softgl loaded?"
    );
    let d = Diff::between(&ours, &mesa).expect("same size");
    println!("MuJoCo scene, softgl vs llvmpipe (max / >2 / >8 / PSNR): {d}");
    if let Some(a) = ours.amplified_difference(&mesa) {
        let _ = a.save_png(&dir.join("difference.png"));
    }
    assert!(
        d.psnr >= MIN_PSNR && d.over2 <= MAX_OVER2,
        "softgl vs llvmpipe: {d} (need PSNR ≥ {MIN_PSNR} dB, ≤ {MAX_OVER2}% > 2); \
         images in {}",
        dir.display()
    );
}

/// MUJOCO_GL=egl with no X server (MuJoCo's device display, a context current with no
/// surface, framebuffer objects): softgl reached by name (libEGL.so.1 and
/// libOpenGL.so.0 first on the library path, as PyOpenGL loads them) and as the
/// system libglvnd's only EGL vendor (__EGL_VENDOR_LIBRARY_FILENAMES) draws the very
/// image it draws through OSMesa, and that image is as near Mesa's EGL (llvmpipe) as
/// the OSMesa test requires of softgl beside Mesa's OSMesa.
#[test]
fn mujoco_through_egl_draws_what_osmesa_draws() {
    if !has_mujoco() {
        return skip("python3 with the mujoco module is needed (pip install mujoco)");
    }
    let dir = profile_dir().join("mujoco_egl_tests");
    std::fs::create_dir_all(&dir).expect("mkdir mujoco_egl_tests");
    let lib = built_library();
    let names = dir.join("names");
    softgl::tools::lecture::make_names(&lib, &names).expect("names folder");
    let json =
        softgl::tools::lecture::make_vendor_dir(&lib, &dir.join("vendor")).expect("vendor folder");
    let names_s = names.display().to_string();
    let json_s = json.display().to_string();

    let osmesa = render(
        &dir.join("softgl-osmesa.ppm"),
        &[
            ("LD_LIBRARY_PATH", &names_s),
            (
                "PYOPENGL_OSMESA_LIBRARY",
                &format!("{names_s}/libOSMesa.so.8"),
            ),
        ],
    )
    .expect("MuJoCo on softgl's OSMesa");
    let by_name = render_with(
        "egl",
        &dir.join("softgl-egl-names.ppm"),
        &[("LD_LIBRARY_PATH", &names_s)],
    )
    .expect("MuJoCo on softgl's EGL by name");
    let by_glvnd = render_with(
        "egl",
        &dir.join("softgl-egl-glvnd.ppm"),
        &[("__EGL_VENDOR_LIBRARY_FILENAMES", &json_s)],
    )
    .expect("MuJoCo on softgl as glvnd's EGL vendor");
    assert!(
        by_name == osmesa,
        "MUJOCO_GL=egl by name differs from MUJOCO_GL=osmesa on softgl; images in {}",
        dir.display()
    );
    assert!(
        by_glvnd == osmesa,
        "MUJOCO_GL=egl through glvnd differs from MUJOCO_GL=osmesa on softgl; images in {}",
        dir.display()
    );
    if !Path::new(xvfb::MESA_EGL_VENDOR).exists() {
        return skip("Mesa's EGL (libegl-mesa0) is needed for the llvmpipe comparison");
    }
    let mesa = render_with(
        "egl",
        &dir.join("llvmpipe-egl.ppm"),
        &[
            ("__EGL_VENDOR_LIBRARY_FILENAMES", xvfb::MESA_EGL_VENDOR),
            ("LIBGL_ALWAYS_SOFTWARE", "1"),
        ],
    )
    .expect("MuJoCo on Mesa's EGL");
    assert!(
        by_name != mesa,
        "softgl's EGL image is byte-identical to Mesa's: was softgl loaded?"
    );
    let d = Diff::between(&by_name, &mesa).expect("same size");
    println!("MuJoCo scene through EGL, softgl vs llvmpipe (max / >2 / >8 / PSNR): {d}");
    assert!(
        d.psnr >= MIN_PSNR && d.over2 <= MAX_OVER2,
        "softgl vs llvmpipe through EGL: {d} (need PSNR ≥ {MIN_PSNR} dB, ≤ {MAX_OVER2}% > 2); \
         images in {}",
        dir.display()
    );
}
