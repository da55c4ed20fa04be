//! `softgl bench`: run time against error, softgl side by side with Mesa's llvmpipe and
//! softpipe in one run.
//!
//! Scenes are the synthetic loads of `examples/bench/bench.c` (one C program, a scene
//! argument) and the lecture programs `examples/*.c`. Each is built once against Mesa's
//! headers and run, alternating, on softgl (through a names folder first on
//! `LD_LIBRARY_PATH`, at the default quality and at every `SOFTGL_QUALITY`), on llvmpipe
//! and on softpipe (`GALLIUM_DRIVER`), with the same thread count (`SOFTGL_THREADS`,
//! `LP_NUM_THREADS`). The synthetic scenes time each frame themselves (draw + glFinish);
//! the harness times whole processes. Images are compared with softpipe's and, where the
//! scene allows, with an exact image computed here in f64 from the spec's formulas.
//!
//! Outputs: `DIR/bench.md` (tables) and `DIR/bench.png` (time against error per scene).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use crate::tools::images::{Diff, Img, fmt_psnr};
use crate::tools::lecture;

// ---------------------------------------------------------------------------------
// Renderers
// ---------------------------------------------------------------------------------

/// Who renders a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Renderer {
    /// softgl; `None` leaves `SOFTGL_QUALITY` unset (the default quality).
    Softgl(Option<&'static str>),
    Llvmpipe,
    Softpipe,
}

/// The quality settings `SOFTGL_QUALITY` takes.
pub const QUALITIES: [&str; 3] = ["exact", "balanced", "fast"];

impl Renderer {
    pub fn label(self) -> String {
        match self {
            Renderer::Softgl(None) => "softgl".into(),
            Renderer::Softgl(Some(q)) => format!("softgl {q}"),
            Renderer::Llvmpipe => "llvmpipe".into(),
            Renderer::Softpipe => "softpipe".into(),
        }
    }

    /// The environment of a run on this renderer with `threads` threads.
    fn command(self, bin: &Path, names: &Path, threads: usize) -> Command {
        let mut c = Command::new(bin);
        for v in [
            "LD_LIBRARY_PATH",
            "LD_PRELOAD",
            "GALLIUM_DRIVER",
            "SOFTGL_QUALITY",
            "SOFTGL_THREADS",
            "LP_NUM_THREADS",
        ] {
            c.env_remove(v);
        }
        let t = threads.to_string();
        match self {
            Renderer::Softgl(q) => {
                c.env("LD_LIBRARY_PATH", names).env("SOFTGL_THREADS", &t);
                if let Some(q) = q {
                    c.env("SOFTGL_QUALITY", q);
                }
            }
            Renderer::Llvmpipe => {
                c.env("GALLIUM_DRIVER", "llvmpipe")
                    .env("LP_NUM_THREADS", &t);
            }
            Renderer::Softpipe => {
                c.env("GALLIUM_DRIVER", "softpipe");
            }
        }
        c
    }
}

// ---------------------------------------------------------------------------------
// Scenes
// ---------------------------------------------------------------------------------

/// A synthetic scene: `bench <scene> FRAMES W H PARAM out.ppm`.
#[derive(Clone, Debug)]
pub struct Scene {
    pub name: String,
    /// The scene argument of bench.c.
    pub scene: &'static str,
    pub width: u32,
    pub height: u32,
    /// Triangles, texture size, layers or texture format (see bench.c).
    pub param: u32,
    /// Frames a run times, when the scene wants more than the default (per-draw scenes
    /// whose frames take a millisecond or two).
    pub frames: Option<usize>,
}

fn scene(name: &str, scene: &'static str, width: u32, height: u32, param: u32) -> Scene {
    Scene {
        name: name.into(),
        scene,
        width,
        height,
        param,
        frames: None,
    }
}

/// A scene whose frames are short: more of them a run, so the median is steady.
fn short(mut s: Scene) -> Scene {
    s.frames = Some(30);
    s
}

/// The fixed set of synthetic scenes.
pub fn scenes() -> Vec<Scene> {
    vec![
        scene("clear_1080p", "clear", 1920, 1080, 0),
        scene("clear_4096", "clear", 4096, 4096, 0),
        scene("fill_flat", "fill_flat", 1024, 1024, 1),
        scene("fill_smooth", "fill_smooth", 1024, 1024, 1),
        scene("fill_bilinear", "fill_bilinear", 1024, 1024, 1),
        scene("fill_trilinear", "fill_trilinear", 1024, 1024, 1),
        scene("fill_depth", "fill_depth", 1024, 1024, 2),
        scene("fill_blend", "fill_blend", 1024, 1024, 2),
        scene("fill_fog", "fill_fog", 1024, 1024, 1),
        scene("tex_persp", "tex_persp", 1024, 1024, 1),
        scene("tris_250k", "tris", 1024, 1024, 250_000),
        scene("mesh_list_250k", "mesh_list", 1024, 1024, 250_000),
        // Per-draw cost: many small lit batches with state changes between them
        // (xscreensaver's endgame and queens), immediate and from display lists.
        short(scene("chess_608", "chess", 640, 480, 0)),
        short(scene("chess_list_608", "chess_list", 640, 480, 0)),
        // xscreensaver's queens in shape: eight lit pieces of one-quad blocks from one
        // display list, mirrored through the stencil buffer under a blended board.
        short(scene("queens", "queens", 640, 480, 0)),
        // Per-state-change cost: 400 objects a frame, each a glPushAttrib/glPopAttrib,
        // a binding, a material and one lit quad.
        short(scene("perdraw_400", "perdraw", 640, 480, 0)),
        // The hacks' fps overlay: 40 blended glyph quads from a font texture.
        short(scene("text_intensity", "text", 640, 480, 0)),
        short(scene("text_luminance", "text", 640, 480, 1)),
        short(scene("text_alpha", "text", 640, 480, 2)),
        short(scene("text_lum_alpha", "text", 640, 480, 3)),
        short(scene("text_rgba", "text", 640, 480, 4)),
        scene("upload_1024", "upload", 512, 512, 1024),
        scene("upload_2048", "upload", 512, 512, 2048),
        scene("readpixels_1080p", "readpixels", 1920, 1080, 0),
        // Issue 15's texturing states, written as the texture-mapping lecture's
        // applications use them (bench.c's tx_* scenes).
        scene("tx_dot3", "tx_dot3", 1024, 768, 1),
        scene("tx_cubemap", "tx_cubemap", 1024, 768, 0),
        scene("tx_shadow", "tx_shadow", 1024, 768, 0),
        scene("tx_volume", "tx_volume", 256, 256, 128),
        scene("tx_wrap_clamp", "tx_wrap", 1024, 768, 0),
        scene("tx_wrap_border", "tx_wrap", 1024, 768, 1),
        scene("tx_wrap_mirror", "tx_wrap", 1024, 768, 2),
        scene("tx_multitex", "tx_multitex", 1024, 768, 0),
        scene("tx_tris_200k", "tx_tris", 1024, 1024, 200_000),
        scene("tx_floor", "tx_floor", 1024, 768, 0),
        scene("tx_displace", "tx_displace", 1024, 768, 0),
        scene("tx_sphere", "tx_sphere", 1024, 768, 0),
        scene("tx_fill_luminance", "tx_fill", 1024, 768, 0),
        scene("tx_fill_intensity", "tx_fill", 1024, 768, 1),
        scene("tx_text_alpha", "tx_text_alpha", 1024, 768, 0),
        // MuJoCo's offscreen frame call for call (bench.c's mj scenes), at issue 14's five
        // configurations; PARAM is the shadow map's size * 10 + the samples.
        short(scene("mj_default", "mj", 320, 240, 4096 * 10 + 4)),
        short(scene("mj_s1024_ms4", "mj", 320, 240, 1024 * 10 + 4)),
        short(scene("mj_s1024", "mj", 320, 240, 1024 * 10)),
        short(scene("mj_noshadow", "mj_noshadow", 320, 240, 1024 * 10)),
        scene("mj_720p", "mj", 1280, 720, 4096 * 10 + 4),
    ]
}

/// A scene as `--quick` runs it: the texturing scenes (tx_*, whose frames take tens of
/// milliseconds and hundreds on softpipe) at half the width and height, with a quarter of
/// the triangles and half the volume slices; the others unchanged.
pub fn quick(mut s: Scene) -> Scene {
    if s.scene.starts_with("tx_") {
        s.width = (s.width / 2).max(1);
        s.height = (s.height / 2).max(1);
        match s.scene {
            "tx_tris" => s.param /= 4,
            "tx_volume" => s.param /= 2,
            _ => {}
        }
    }
    s
}

/// The scaling series: the frame size (tex_persp) and the triangle count (tris) growing
/// by 4x a step.
pub fn scaling(quick: bool) -> Vec<(&'static str, Vec<Scene>)> {
    let steps = if quick { 2 } else { 4 };
    let px = (0..steps)
        .map(|i| {
            let s = 128 << i;
            scene(&format!("scale_px_{s}"), "tex_persp", s, s, 1)
        })
        .collect();
    let tris = (0..steps)
        .map(|i| {
            let n = 15_625 << (2 * i);
            scene(&format!("scale_tris_{n}"), "tris", 1024, 1024, n)
        })
        .collect();
    vec![("frame size (tex_persp)", px), ("triangles (tris)", tris)]
}

// ---------------------------------------------------------------------------------
// Options
// ---------------------------------------------------------------------------------

pub struct Options {
    pub quick: bool,
    pub filter: Option<Filter>,
    pub reps: usize,
    pub out: PathBuf,
    pub threads: usize,
}

/// `--scenes RE`: alternatives separated by `|`, each a substring of the scene name,
/// `^` and `$` anchoring it (a small subset of regular expressions, enough to pick scenes).
pub struct Filter(Vec<String>);

impl Filter {
    pub fn new(re: &str) -> Filter {
        Filter(re.split('|').map(String::from).collect())
    }

    pub fn matches(&self, name: &str) -> bool {
        self.0.iter().any(|alt| {
            let (start, rest) = match alt.strip_prefix('^') {
                Some(r) => (true, r),
                None => (false, alt.as_str()),
            };
            let (end, pat) = match rest.strip_suffix('$') {
                Some(p) => (true, p),
                None => (false, rest),
            };
            match (start, end) {
                (true, true) => name == pat,
                (true, false) => name.starts_with(pat),
                (false, true) => name.ends_with(pat),
                (false, false) => name.contains(pat),
            }
        })
    }
}

const USAGE: &str =
    "usage: softgl bench [--quick] [--scenes RE] [--reps N] [--threads N] [--out DIR]
Runs the benchmark scenes on softgl (every SOFTGL_QUALITY), Mesa llvmpipe and softpipe,
alternating, and writes DIR/bench.md and DIR/bench.png (default DIR: bench-out).
  --quick      one rep, two frames, two scaling steps, tx_* scenes at half size (a smoke test)
  --scenes RE  only scenes whose name matches RE (alternatives with |, ^ and $ anchors)
  --reps N     runs of each scene on each renderer (default 3)
  --threads N  SOFTGL_THREADS and LP_NUM_THREADS (default 2)";

pub fn parse(args: &[String]) -> Result<Option<Options>, String> {
    let mut o = Options {
        quick: false,
        filter: None,
        reps: 3,
        out: PathBuf::from("bench-out"),
        threads: 2,
    };
    let mut reps = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |what: &str| it.next().ok_or(format!("{a} needs {what}")).cloned();
        match a.as_str() {
            "--quick" => o.quick = true,
            "--scenes" => o.filter = Some(Filter::new(&value("a pattern")?)),
            "--reps" => {
                let v = value("a count")?;
                reps = Some(
                    v.parse::<usize>()
                        .ok()
                        .filter(|&n| n > 0)
                        .ok_or(format!("--reps wants a positive count, not {v:?}"))?,
                );
            }
            "--threads" => {
                let v = value("a count")?;
                o.threads = v
                    .parse::<usize>()
                    .ok()
                    .filter(|&n| n > 0)
                    .ok_or(format!("--threads wants a positive count, not {v:?}"))?;
            }
            "--out" => o.out = PathBuf::from(value("a folder")?),
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(None);
            }
            other => return Err(format!("bench: unknown argument {other:?}\n{USAGE}")),
        }
    }
    o.reps = reps.unwrap_or(if o.quick { 1 } else { 3 });
    Ok(Some(o))
}

// ---------------------------------------------------------------------------------
// Runs
// ---------------------------------------------------------------------------------

/// One process run.
#[derive(Clone, Debug, Default)]
pub struct Run {
    /// Per-frame times the program printed, ms.
    pub frames: Vec<f64>,
    /// memset of the bytes a frame writes: (ms, bytes), per line printed.
    pub memset: Vec<(f64, u64)>,
    /// The whole process, ms.
    pub process: f64,
}

impl Run {
    /// Frame time: the median of the frames after the first (the first pays for
    /// compiles and first touches); the only frame when there is one.
    pub fn frame(&self) -> f64 {
        median(
            self.frames
                .get(1..)
                .filter(|f| !f.is_empty())
                .unwrap_or(&self.frames),
        )
    }
}

/// Parses what bench.c prints.
pub fn parse_output(text: &str) -> Result<Run, String> {
    let mut r = Run::default();
    for line in text.lines() {
        let mut w = line.split_whitespace();
        let num = |s: Option<&str>| {
            s.and_then(|s| s.parse::<f64>().ok())
                .ok_or(format!("bad line {line:?}"))
        };
        match w.next() {
            Some("frame") => r.frames.push(num(w.next())?),
            Some("memset") => {
                let ms = num(w.next())?;
                r.memset.push((ms, num(w.next())? as u64));
            }
            _ => {}
        }
    }
    if r.frames.is_empty() {
        return Err("no frame times printed".into());
    }
    Ok(r)
}

fn run_process(mut cmd: Command) -> Result<(std::process::Output, f64), String> {
    let t = Instant::now();
    let o = cmd.output().map_err(|e| e.to_string())?;
    let ms = t.elapsed().as_secs_f64() * 1e3;
    if !o.status.success() {
        return Err(format!(
            "exit {}: {}",
            o.status,
            String::from_utf8_lossy(&o.stderr).trim()
        ));
    }
    Ok((o, ms))
}

pub fn median(v: &[f64]) -> f64 {
    let mut s: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    if s.is_empty() {
        return f64::NAN;
    }
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

pub fn geomean(v: &[f64]) -> f64 {
    let l: Vec<f64> = v
        .iter()
        .copied()
        .filter(|x| x.is_finite() && *x > 0.0)
        .collect();
    if l.is_empty() {
        return f64::NAN;
    }
    (l.iter().map(|x| x.ln()).sum::<f64>() / l.len() as f64).exp()
}

/// What a scene gave on one renderer, over the reps.
#[derive(Clone, Debug, Default)]
pub struct Cell {
    pub runs: Vec<Run>,
    pub failed: Option<String>,
    pub vs_softpipe: Option<Diff>,
    pub vs_exact: Option<Diff>,
}

impl Cell {
    pub fn frame(&self) -> f64 {
        median(&self.runs.iter().map(Run::frame).collect::<Vec<_>>())
    }
    pub fn process(&self) -> f64 {
        median(&self.runs.iter().map(|r| r.process).collect::<Vec<_>>())
    }
    /// The first frame's time beyond a later frame's: compiles and first touches.
    pub fn first_extra(&self) -> f64 {
        median(
            &self
                .runs
                .iter()
                .filter(|r| r.frames.len() > 1)
                .map(|r| r.frames[0] - r.frame())
                .collect::<Vec<_>>(),
        )
    }
    /// The process's time outside the frames: loading, context creation, setup, the
    /// image written, teardown.
    pub fn outside(&self) -> f64 {
        median(
            &self
                .runs
                .iter()
                .map(|r| r.process - r.frames.iter().sum::<f64>())
                .collect::<Vec<_>>(),
        )
    }
    pub fn memset(&self) -> Option<(f64, u64)> {
        let ms: Vec<f64> = self
            .runs
            .iter()
            .flat_map(|r| r.memset.iter().map(|m| m.0))
            .collect();
        let bytes = self.runs.iter().flat_map(|r| r.memset.first()).next()?.1;
        Some((median(&ms), bytes))
    }
}

// ---------------------------------------------------------------------------------
// The exact references, in f64 from the spec's formulas
// ---------------------------------------------------------------------------------

/// Colour to 8 bits (spec 2.14.9: c·(2^8 − 1), rounded to nearest; ties up, as Mesa).
fn unorm8(c: f64) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0 + 0.5).floor() as u8
}

/// bench.c's test texture with its mipmaps (texture_level0, texture_halve).
pub struct Texture {
    /// (size, RGB texels, bottom row first), level 0 first.
    levels: Vec<(usize, Vec<u8>)>,
}

impl Texture {
    pub fn new(size: usize, mip: bool) -> Texture {
        let mut l0 = vec![0u8; size * size * 3];
        for j in 0..size {
            for i in 0..size {
                let p = &mut l0[3 * (j * size + i)..][..3];
                p[0] = (i * 255 / (size - 1)) as u8;
                p[1] = (j * 255 / (size - 1)) as u8;
                p[2] = if ((i >> 3) ^ (j >> 3)) & 1 == 1 {
                    220
                } else {
                    40
                };
            }
        }
        Texture::from_level0(size, l0, mip)
    }

    /// A square RGB level 0 (bottom row first) and, when `mip`, the levels below it,
    /// each the rounded 2×2 box of the one before (bench.c's texture_halve and
    /// upload_levels).
    fn from_level0(size: usize, l0: Vec<u8>, mip: bool) -> Texture {
        let mut levels = vec![(size, l0)];
        while mip && levels.last().unwrap().0 > 1 {
            let (s, src) = levels.last().unwrap();
            let (s, h) = (*s, s / 2);
            let mut dst = vec![0u8; h * h * 3];
            for j in 0..h {
                for i in 0..h {
                    for c in 0..3 {
                        let at = |y: usize, x: usize| u32::from(src[3 * (y * s + x) + c]);
                        let sum = at(2 * j, 2 * i)
                            + at(2 * j, 2 * i + 1)
                            + at(2 * j + 1, 2 * i)
                            + at(2 * j + 1, 2 * i + 1);
                        dst[3 * (j * h + i) + c] = ((sum + 2) >> 2) as u8;
                    }
                }
            }
            levels.push((h, dst));
        }
        Texture { levels }
    }

    /// GL_LINEAR on one level with GL_REPEAT (spec 3.8.8, equation 3.19).
    fn linear(&self, level: usize, s: f64, t: f64) -> [f64; 3] {
        let (n, texels) = &self.levels[level];
        let n = *n as i64;
        let (u, v) = (s * n as f64 - 0.5, t * n as f64 - 0.5);
        let (i0, j0) = (u.floor(), v.floor());
        let (a, b) = (u - i0, v - j0);
        let texel = |i: i64, j: i64| {
            let (i, j) = (i.rem_euclid(n) as usize, j.rem_euclid(n) as usize);
            let p = &texels[3 * (j * n as usize + i)..][..3];
            [p[0], p[1], p[2]].map(|c| f64::from(c) / 255.0)
        };
        let (i0, j0) = (i0 as i64, j0 as i64);
        let (t00, t10, t01, t11) = (
            texel(i0, j0),
            texel(i0 + 1, j0),
            texel(i0, j0 + 1),
            texel(i0 + 1, j0 + 1),
        );
        std::array::from_fn(|c| {
            (1.0 - a) * (1.0 - b) * t00[c]
                + a * (1.0 - b) * t10[c]
                + (1.0 - a) * b * t01[c]
                + a * b * t11[c]
        })
    }

    /// MAG_FILTER LINEAR; MIN_FILTER LINEAR_MIPMAP_LINEAR (mipmapped) or LINEAR.
    /// `rho` is the scale factor of equation 3.16 in level-0 texels per pixel.
    fn sample(&self, s: f64, t: f64, rho: f64) -> [f64; 3] {
        let lambda = rho.log2();
        // c = 0: MAG_FILTER is LINEAR.
        if lambda <= 0.0 || self.levels.len() == 1 {
            return self.linear(0, s, t);
        }
        let q = (self.levels.len() - 1) as f64;
        if lambda >= q {
            return self.linear(q as usize, s, t);
        }
        let d1 = lambda.floor();
        let f = lambda - d1;
        let (t1, t2) = (
            self.linear(d1 as usize, s, t),
            self.linear(d1 as usize + 1, s, t),
        );
        std::array::from_fn(|c| (1.0 - f) * t1[c] + f * t2[c])
    }
}

/// Where a window position (pixel centre) lands on bench.c's ground plane (plane_view,
/// plane_quad): the eye-space point and the texture coordinates there. The coordinates
/// are affine on the plane, so perspective-correct interpolation over either triangle
/// gives them exactly.
fn plane_at(x: f64, y: f64, w: f64, h: f64) -> ([f64; 3], f64, f64) {
    // Window → NDC → a point on the near plane of glFrustum(-0.5, 0.5, -0.5, 0.5, 0.5, …).
    let d = [0.5 * (2.0 * x / w - 1.0), 0.5 * (2.0 * y / h - 1.0), -0.5];
    // The plane y + 1.15 z = −2.15.
    let k = -2.15 / (d[1] + 1.15 * d[2]);
    let p = d.map(|c| c * k);
    let s = (p[0] + 20.0) / 40.0 * 16.0;
    let t = (-p[2] - 0.8) / 15.2 * 24.0;
    (p, s, t)
}

/// Texture coordinates at a window position and ρ (equation 3.16) from their exact
/// derivatives (central differences in f64).
fn with_rho(st: impl Fn(f64, f64) -> (f64, f64), x: f64, y: f64, size: f64) -> (f64, f64, f64) {
    let e = 1e-3;
    let (s, t) = st(x, y);
    let d = |dx: f64, dy: f64| {
        let (s1, t1) = st(x + dx, y + dy);
        let (s0, t0) = st(x - dx, y - dy);
        ((s1 - s0) * size / (2.0 * e), (t1 - t0) * size / (2.0 * e))
    };
    let (ux, vx) = d(e, 0.0);
    let (uy, vy) = d(0.0, e);
    let rho = (ux * ux + vx * vx).sqrt().max((uy * uy + vy * vy).sqrt());
    (s, t, rho)
}

/// A wrap mode of the tx_* scenes' exact references.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Wrap {
    Repeat,
    Clamp,
    ClampToEdge,
    ClampToBorder,
    MirroredRepeat,
}

/// GL_LINEAR along one axis of `n` texels (spec 3.8.7 and 3.8.8; for the edges as Mesa
/// reads them): the two texel indices (`None`: the border colour) and the weight of the
/// second.
fn linear_axis(s: f64, n: usize, wrap: Wrap) -> (Option<usize>, Option<usize>, f64) {
    let nf = n as f64;
    let u = match wrap {
        Wrap::Repeat => s,
        Wrap::Clamp => s.clamp(0.0, 1.0),
        Wrap::ClampToEdge => s.clamp(0.5 / nf, 1.0 - 0.5 / nf),
        Wrap::ClampToBorder => s.clamp(-0.5 / nf, 1.0 + 0.5 / nf),
        // The mirrored coordinate, then the indices clamped to the edge.
        Wrap::MirroredRepeat => {
            let f = s.floor();
            if (f as i64) & 1 == 1 {
                1.0 - (s - f)
            } else {
                s - f
            }
        }
    } * nf
        - 0.5;
    let i0 = u.floor();
    let (a, i0, n) = (u - i0, i0 as i64, n as i64);
    let index = |i: i64| match wrap {
        Wrap::Repeat => Some(i.rem_euclid(n) as usize),
        Wrap::MirroredRepeat | Wrap::ClampToEdge => Some(i.clamp(0, n - 1) as usize),
        Wrap::Clamp | Wrap::ClampToBorder => (0..n).contains(&i).then_some(i as usize),
    };
    (index(i0), index(i0 + 1), a)
}

/// GL_LINEAR of an `n`² texture given texel by texel (column, row from the bottom).
fn bilinear(
    texel: impl Fn(usize, usize) -> [f64; 3],
    n: usize,
    wrap: Wrap,
    border: [f64; 3],
    s: f64,
    t: f64,
) -> [f64; 3] {
    let (i0, i1, a) = linear_axis(s, n, wrap);
    let (j0, j1, b) = linear_axis(t, n, wrap);
    let at = |i: Option<usize>, j: Option<usize>| match (i, j) {
        (Some(i), Some(j)) => texel(i, j),
        _ => border,
    };
    let (t00, t10, t01, t11) = (at(i0, j0), at(i1, j0), at(i0, j1), at(i1, j1));
    std::array::from_fn(|c| {
        (1.0 - a) * (1.0 - b) * t00[c]
            + a * (1.0 - b) * t10[c]
            + (1.0 - a) * b * t01[c]
            + a * b * t11[c]
    })
}

/// bench.c's lum_setup texel (the tx_fill scenes' one channel), 0..=255.
fn lum_texel(i: usize, j: usize) -> u8 {
    let k = if ((i >> 3) ^ (j >> 3)) & 1 == 1 {
        220
    } else {
        90
    };
    ((i * 255 / 255) * k / 255 + j % 7) as u8
}

/// bench.c's bricks texel (RGB, 0..=255) of an s² texture.
fn brick_texel(i: usize, j: usize, s: usize) -> [u8; 3] {
    let (bh, bw) = (s / 4, s / 2);
    let row = j / bh;
    let (x, y) = ((i + (row & 1) * bw / 2) % bw, j % bh);
    let n = (i * 37 + j * 91 + (i * j) % 17) % 23;
    let c = if x < s / 64 + 1 || y < s / 64 + 1 {
        [170 + n, 165 + n, 150 + n]
    } else {
        [150 + 2 * n + 8 * (row % 3), 60 + n, 40 + n]
    };
    c.map(|v| v as u8)
}

/// bench.c's dot3_setup normal-map texel (n/2 + 1/2 in RGB, 0..=255) of an s² texture,
/// in the C program's order of f64 operations.
fn normal_texel(i: usize, j: usize, s: usize) -> [u8; 3] {
    use std::f64::consts::PI;
    let (bh, bw) = (s / 4, s / 2);
    let row = j / bh;
    let x = (i + (row & 1) * bw / 2) % bw;
    let (xf, yf, bwf, bhf) = (x as f64, (j % bh) as f64, bw as f64, bh as f64);
    let dx = (PI * xf / bwf).sin();
    let dy = (PI * yf / bhf).sin();
    let gx = PI / bwf * (PI * xf / bwf).cos() * dy * 6.0 + 0.3 * (i as f64 * 0.4).cos();
    let gy = PI / bhf * (PI * yf / bhf).cos() * dx * 6.0 + 0.3 * (j as f64 * 0.3).sin();
    let l = (gx * gx + gy * gy + 1.0).sqrt();
    [-gx / l, -gy / l, 1.0 / l].map(|v| (127.5 + 127.0 * v) as u8)
}

/// bench.c's dot3_vertex colour: the light vector at window (x, y), n/2 + 1/2.
fn dot3_light(x: f64, y: f64, w: f64, h: f64) -> [f64; 3] {
    let (lx, ly, lz) = (0.3 * w - x, 0.65 * h - y, 0.4 * w);
    let l = (lx * lx + ly * ly + lz * lz).sqrt();
    [0.5 + 0.5 * lx / l, 0.5 + 0.5 * ly / l, 0.5 + 0.5 * lz / l]
}

/// bench.c's text_alpha_setup font texel (GL_ALPHA, 0 or 255) of its 256² texture.
fn font_alpha(i: usize, j: usize) -> u8 {
    let (g, x, y) = ((j / 16) * 16 + i / 16, i % 16, j % 16);
    let h = (g as u32).wrapping_mul(2_654_435_761);
    let on = x > 1 && x < 14 && y > 1 && y < 14 && (h >> ((x / 2 + 3 * (y / 3)) & 31)) & 1 == 1;
    if on { 255 } else { 0 }
}

/// bench.c's floor_setup texel (RGB) of its 512² floor-tile texture.
fn floor_texel(i: usize, j: usize) -> [u8; 3] {
    let tile = ((i / 128) + (j / 128)) & 1 == 1;
    let grout = i % 128 < 4 || j % 128 < 4;
    let n2 = (i * 131 + j * 71 + ((i >> 2) * (j >> 2)) % 29) % 41;
    let v = if grout {
        60 + n2 / 2
    } else {
        (if tile { 180 } else { 120 }) + n2
    };
    [v, v * 9 / 10, v * 7 / 10 + if tile { 0 } else { 30 }].map(|c| c as u8)
}

type V3 = [f64; 3];

fn sub3(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot3(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross3(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The world direction of the ray through window (x, y) of a camera set by
/// gluPerspective(fovy, w/h, …) and gluLookAt(eye, centre, z up), scaled to eye-space
/// z = −1 (so a point eye + k·d is at eye depth k).
fn camera_ray(eye: V3, centre: V3, fovy: f64, x: f64, y: f64, w: f64, h: f64) -> V3 {
    let norm = |a: V3| a.map(|c| c / dot3(a, a).sqrt());
    let f = norm(sub3(centre, eye));
    let s = norm(cross3(f, [0.0, 0.0, 1.0]));
    let u = cross3(s, f);
    let ty = (fovy / 2.0).to_radians().tan();
    let (dx, dy) = ((2.0 * x / w - 1.0) * ty * w / h, (2.0 * y / h - 1.0) * ty);
    std::array::from_fn(|c| dx * s[c] + dy * u[c] + f[c])
}

/// Where the pixel-centre ray of bench.c's tx_floor camera (gluPerspective(60, w/h, 0.1,
/// 200), gluLookAt from (0, −48, 1.7) to (0, 0, −2), z up) meets the ground z = 0, if in
/// front of the camera: the point's x, y and its eye-space depth.
fn floor_hit(x: f64, y: f64, w: f64, h: f64) -> Option<(f64, f64, f64)> {
    let eye = [0.0, -48.0, 1.7];
    let d = camera_ray(eye, [0.0, 0.0, -2.0], 60.0, x, y, w, h);
    if d[2] >= 0.0 {
        return None;
    }
    let k = -eye[2] / d[2];
    Some((eye[0] + k * d[0], eye[1] + k * d[1], k))
}

/// bench.c's multitex_setup surfaces (origin, u, v): floor, ceiling, far, left, right
/// and near walls, each facing into the room.
const ROOM: [[V3; 3]; 6] = [
    [[-4.0, -4.0, -1.5], [8.0, 0.0, 0.0], [0.0, 8.0, 0.0]],
    [[-4.0, 4.0, 1.5], [8.0, 0.0, 0.0], [0.0, -8.0, 0.0]],
    [[-4.0, 4.0, -1.5], [8.0, 0.0, 0.0], [0.0, 0.0, 3.0]],
    [[-4.0, -4.0, -1.5], [0.0, 8.0, 0.0], [0.0, 0.0, 3.0]],
    [[4.0, 4.0, -1.5], [0.0, -8.0, 0.0], [0.0, 0.0, 3.0]],
    [[4.0, -4.0, -1.5], [-8.0, 0.0, 0.0], [0.0, 0.0, 3.0]],
];

/// Where the pixel-centre ray of bench.c's tx_multitex camera (gluPerspective(75, w/h,
/// 0.1, 20), gluLookAt from (−0.6, −3.2, 0.1) to (0.5, 4, −0.3)) meets the room: the
/// surface and the position (a, b) ∈ [0, 1]² along its u and v.
fn room_hit(x: f64, y: f64, w: f64, h: f64) -> Option<(usize, f64, f64)> {
    let eye = [-0.6, -3.2, 0.1];
    let d = camera_ray(eye, [0.5, 4.0, -0.3], 75.0, x, y, w, h);
    let mut best: Option<(f64, usize, f64, f64)> = None;
    for (i, [o, u, v]) in ROOM.iter().enumerate() {
        let n = cross3(*u, *v);
        let facing = dot3(n, d);
        if facing >= 0.0 {
            continue; // culled (or edge-on)
        }
        let k = dot3(n, sub3(*o, eye)) / facing;
        let r = sub3(std::array::from_fn(|c| eye[c] + k * d[c]), *o);
        let (a, b) = (dot3(r, *u) / dot3(*u, *u), dot3(r, *v) / dot3(*v, *v));
        let inside = (0.0..=1.0).contains(&a) && (0.0..=1.0).contains(&b);
        if inside && (0.1..=20.0).contains(&k) && best.is_none_or(|bk| k < bk.0) {
            best = Some((k, i, a, b));
        }
    }
    best.map(|(_, i, a, b)| (i, a, b))
}

/// bench.c's multitex_setup lightmap texel (RGB) of its 64² lightmap.
fn lightmap_texel(i: usize, j: usize) -> [u8; 3] {
    let (x, y) = ((i as f64 + 0.5) / 64.0, (j as f64 + 0.5) / 64.0);
    let a = (-((x - 0.3) * (x - 0.3) + (y - 0.6) * (y - 0.6)) / 0.03).exp();
    let b = (-((x - 0.75) * (x - 0.75) + (y - 0.35) * (y - 0.35)) / 0.05).exp();
    let l = 0.18 + 0.9 * a + 0.7 * b;
    [l, 0.9 * l, 0.7 * l + 0.05].map(|c| (255.0 * c.min(1.0)) as u8)
}

/// bench.c's volume_setup voxels: 128³ RGBA, x fastest, classified as the C program
/// classifies them (in its order of f64 operations).
fn volume_voxels() -> Vec<[u8; 4]> {
    const BLOB: [[f64; 4]; 3] = [
        [0.35, 0.4, 0.45, 0.14],
        [0.65, 0.55, 0.4, 0.18],
        [0.5, 0.6, 0.68, 0.11],
    ];
    let n = 128usize;
    (0..n * n * n)
        .map(|idx| {
            let (i, j, k) = (idx % n, idx / n % n, idx / (n * n));
            let c = |v: usize| (v as f64 + 0.5) / n as f64;
            let (x, y, z) = (c(i), c(j), c(k));
            let r = ((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5) + (z - 0.5) * (z - 0.5)).sqrt();
            let mut d = 0.0;
            for b in BLOB {
                let (dx, dy, dz) = (x - b[0], y - b[1], z - b[2]);
                d += (-(dx * dx + dy * dy + dz * dz) / (b[3] * b[3])).exp();
            }
            d += 0.35 * (-(r - 0.42) * (r - 0.42) / 0.0008).exp();
            if r > 0.48 {
                d = 0.0;
            }
            let d = f64::min(1.0, d);
            [
                (255.0 * f64::min(1.0, 0.3 + 0.9 * d)) as u8,
                (255.0 * f64::min(1.0, 1.2 * d * d)) as u8,
                (255.0 * (0.8 - 0.6 * d)) as u8,
                (255.0 * 0.09 * d) as u8,
            ]
        })
        .collect()
}

/// bench.c's smooth_vertex colour of layer k at a window position.
fn smooth(k: u32, x: f64, y: f64, w: f64, h: f64) -> [f64; 3] {
    let c = [x / w, y / h, 1.0 - 0.5 * (x / w + y / h)];
    let k = k as usize;
    [c[k % 3], c[(k + 1) % 3], c[(k + 2) % 3]]
}

fn f32s(c: [f32; 3]) -> [f64; 3] {
    c.map(f64::from)
}

/// The exact image of a scene, where its formulas allow one.
pub fn exact(sc: &Scene) -> Option<Img> {
    let (w, h) = (f64::from(sc.width), f64::from(sc.height));
    let last = sc.param.max(1) - 1;
    let per_pixel: Box<dyn Fn(f64, f64) -> [f64; 3] + Sync> = match sc.scene {
        "clear" => Box::new(|_, _| f32s([0.25, 0.55, 0.75])),
        "fill_flat" => {
            const C: [[f32; 3]; 4] = [
                [0.85, 0.35, 0.15],
                [0.15, 0.62, 0.27],
                [0.27, 0.27, 0.93],
                [0.2, 0.62, 0.85],
            ];
            let c = f32s(C[last as usize % 4]);
            Box::new(move |_, _| c)
        }
        "fill_smooth" => Box::new(move |x, y| smooth(last, x, y, w, h)),
        "readpixels" => Box::new(move |x, y| smooth(0, x, y, w, h)),
        "fill_bilinear" | "fill_trilinear" => {
            let k = f64::from(last);
            let (tex, s0, ds, t0, dt, size) = if sc.scene == "fill_bilinear" {
                (
                    Texture::new(256, false),
                    0.1 + 0.01 * k,
                    1.0 / 1024.0,
                    0.2,
                    1.0 / 1024.0,
                    256.0,
                )
            } else {
                (
                    Texture::new(1024, true),
                    0.05 + 0.01 * k,
                    2.5 / 1024.0,
                    0.3,
                    2.5 / 1024.0,
                    1024.0,
                )
            };
            Box::new(move |x, y| {
                let (s, t, rho) = with_rho(|x, y| (s0 + ds * x, t0 + dt * y), x, y, size);
                tex.sample(s, t, rho)
            })
        }
        "tex_persp" => {
            let tex = Texture::new(256, true);
            Box::new(move |x, y| {
                let st = |x, y| {
                    let (_, s, t) = plane_at(x, y, w, h);
                    (s, t)
                };
                let (s, t, rho) = with_rho(st, x, y, 256.0);
                tex.sample(s, t, rho)
            })
        }
        "fill_fog" => Box::new(move |x, y| {
            // Linear fog (equation 3.24) on the eye distance, approximated by |z_e| as the
            // spec allows (and Mesa does).
            let (p, _, _) = plane_at(x, y, w, h);
            let f = ((15.0 - p[2].abs()) / (15.0 - 1.0)).clamp(0.0, 1.0);
            let (cf, fog) = (f32s([0.9, 0.5, 0.2]), f32s([0.6, 0.7, 0.9]));
            std::array::from_fn(|c| f * cf[c] + (1.0 - f) * fog[c])
        }),
        "fill_blend" => {
            let layers = sc.param.max(1);
            let clear = f64::from(unorm8(f64::from(0.12f32)));
            // SRC_ALPHA, ONE_MINUS_SRC_ALPHA with alpha 0.5, the destination stored in
            // 8 bits between layers.
            Box::new(move |x, y| {
                let mut dst = [clear / 255.0; 3];
                for k in 0..layers {
                    let src = smooth(k, x, y, w, h);
                    dst = std::array::from_fn(|c| {
                        f64::from(unorm8(0.5 * src[c] + 0.5 * dst[c])) / 255.0
                    });
                }
                dst
            })
        }
        // The DOT3 wall: each grid quad's colour interpolated over its two triangles, cut
        // along v0–v2 as llvmpipe (and softgl after it) cut quads that need no clipping
        // (softpipe cuts along v1–v3: the spec leaves the cut to the implementation).
        // Both textures are sampled at texel centres (one texel a pixel, λ = 0:
        // magnification), so LINEAR returns texel (x mod 256, y mod 256) of level 0.
        "tx_dot3" if sc.width == 1024 && sc.height.is_multiple_of(12) => {
            let (qw, qh) = (w / 16.0, h / 12.0);
            Box::new(move |x, y| {
                let (x0, y0) = ((x / qw).floor() * qw, (y / qh).floor() * qh);
                let (px, py) = ((x - x0) / qw, (y - y0) / qh);
                let c0 = dot3_light(x0, y0, w, h);
                let c2 = dot3_light(x0 + qw, y0 + qh, w, h);
                let prim: [f64; 3] = if py <= px {
                    let c1 = dot3_light(x0 + qw, y0, w, h);
                    std::array::from_fn(|k| c0[k] * (1.0 - px) + c1[k] * (px - py) + c2[k] * py)
                } else {
                    let c3 = dot3_light(x0, y0 + qh, w, h);
                    std::array::from_fn(|k| c0[k] * (1.0 - py) + c2[k] * px + c3[k] * (py - px))
                };
                let (i, j) = (x as usize % 256, y as usize % 256);
                let n = normal_texel(i, j, 256).map(|v| f64::from(v) / 255.0);
                let base = brick_texel(i, j, 256).map(|v| f64::from(v) / 255.0);
                let dot = (0..3).map(|k| (n[k] - 0.5) * (prim[k] - 0.5)).sum::<f64>();
                let d = (4.0 * dot).clamp(0.0, 1.0);
                base.map(|b| d * b)
            })
        }
        // A screen of glyphs over the smooth background (stored in 8 bits), 16×24-pixel
        // cells of 16² texels: one texel a pixel across (at texel centres), 2/3 of one
        // down. MODULATE gives the line's colour with the texel's alpha, blended
        // SRC_ALPHA, ONE_MINUS_SRC_ALPHA.
        "tx_text_alpha" if sc.width.is_multiple_of(16) && sc.height.is_multiple_of(24) => {
            Box::new(move |x, y| {
                let (col, row) = ((x / 16.0).floor(), ((h - y) / 24.0).floor());
                let g = ((row as usize) * 31 + (col as usize) * 7) % 256;
                let (s0, t0) = ((g % 16) as f64 / 16.0, (g / 16) as f64 / 16.0);
                let (x0, y0) = (col * 16.0, h - row * 24.0 - 24.0);
                let s = s0 + (x - x0) / 16.0 / 16.0;
                let t = t0 + 1.0 / 16.0 - (y - y0) / 24.0 / 16.0;
                let texel = |i, j| [f64::from(font_alpha(i, j)) / 255.0; 3];
                let a = bilinear(texel, 256, Wrap::ClampToEdge, [0.0; 3], s, t)[0];
                let k = row as usize % 3;
                let line =
                    [0, 1, 2].map(|c| f64::from(0.6f32 + 0.4f32 * f32::from(u8::from(k == c))));
                let bg = smooth(2, x, y, w, h).map(|c| f64::from(unorm8(c)) / 255.0);
                std::array::from_fn(|c| line[c] * a + bg[c] * (1.0 - a))
            })
        }
        // The game floor: the ground where the ray meets it inside the 100 m square and
        // the view volume, else the clear colour; the vertex colours and the texture
        // coordinates are affine on the ground, so perspective-correct interpolation
        // gives them exactly, ρ from their exact derivatives.
        "tx_floor" => {
            let mut l0 = vec![0u8; 512 * 512 * 3];
            for (n, p) in l0.chunks_exact_mut(3).enumerate() {
                p.copy_from_slice(&floor_texel(n % 512, n / 512));
            }
            let tex = Texture::from_level0(512, l0, true);
            let sky = f32s([0.45, 0.6, 0.85]);
            Box::new(move |x, y| {
                let Some((_, py, _)) = floor_hit(x, y, w, h)
                    .filter(|&(px, py, k)| px.abs() <= 50.0 && py.abs() <= 50.0 && k <= 200.0)
                else {
                    return sky;
                };
                let st = |x, y| {
                    floor_hit(x, y, w, h)
                        .map_or((f64::NAN, f64::NAN), |(a, b, _)| (a / 2.0, b / 2.0))
                };
                let (s, t, rho) = with_rho(st, x, y, 512.0);
                let c = tex.sample(s, t, rho);
                let d = 1.0 - 0.6 * (py + 50.0) / 100.0;
                let v = [d, d, d * 0.95 + 0.05];
                std::array::from_fn(|k| v[k] * c[k])
            })
        }
        // The room: the surface the ray meets, the bricks (unit 0, a repeat a metre,
        // trilinear, ρ from the exact derivatives) times the lightmap (unit 1, once over
        // the surface, LINEAR, CLAMP_TO_EDGE), both MODULATE over white.
        "tx_multitex" => {
            let mut l0 = vec![0u8; 256 * 256 * 3];
            for (n, p) in l0.chunks_exact_mut(3).enumerate() {
                p.copy_from_slice(&brick_texel(n % 256, n / 256, 256));
            }
            let bricks = Texture::from_level0(256, l0, true);
            let lm: Vec<[f64; 3]> = (0..64 * 64)
                .map(|n| lightmap_texel(n % 64, n / 64).map(|c| f64::from(c) / 255.0))
                .collect();
            Box::new(move |x, y| {
                let Some((i, a, b)) = room_hit(x, y, w, h) else {
                    return [0.0; 3];
                };
                let [_, u, v] = ROOM[i];
                let (su, sv) = (dot3(u, u).sqrt(), dot3(v, v).sqrt());
                // Unit 0's coordinates on the surface the pixel centre is on.
                let st = |x, y| {
                    let (a, b) = room_hit(x, y, w, h)
                        .filter(|r| r.0 == i)
                        .map_or((a, b), |r| (r.1, r.2));
                    (a * su, b * sv)
                };
                let (s, t, rho) = with_rho(st, x, y, 256.0);
                let base = bricks.sample(s, t, rho);
                let light = bilinear(|i, j| lm[j * 64 + i], 64, Wrap::ClampToEdge, [0.0; 3], a, b);
                std::array::from_fn(|c| base[c] * light[c])
            })
        }
        // The volume: glOrtho(±0.9) over the window, PARAM slice quads of ±0.87 from far
        // to near, texture coordinates the eye position under the texture matrix
        // T(1/2) S(0.6) R(35°, (0.4, 1, 0.2)); LINEAR in 3D, CLAMP_TO_EDGE, REPLACE, each
        // slice blended SRC_ALPHA, ONE_MINUS_SRC_ALPHA into the 8-bit colour buffer.
        "tx_volume" => {
            let vox = volume_voxels();
            let slices = sc.param.max(1);
            let (ax, ay, az) = {
                let l = (0.4f64 * 0.4 + 1.0 + 0.2 * 0.2).sqrt();
                (0.4 / l, 1.0 / l, 0.2 / l)
            };
            let (sn, cs) = 35f64.to_radians().sin_cos();
            let ic = 1.0 - cs;
            let rot = [
                [
                    ax * ax * ic + cs,
                    ax * ay * ic - az * sn,
                    ax * az * ic + ay * sn,
                ],
                [
                    ay * ax * ic + az * sn,
                    ay * ay * ic + cs,
                    ay * az * ic - ax * sn,
                ],
                [
                    ax * az * ic - ay * sn,
                    ay * az * ic + ax * sn,
                    az * az * ic + cs,
                ],
            ];
            let clear = f32s([0.05, 0.05, 0.1]).map(|c| f64::from(unorm8(c)) / 255.0);
            Box::new(move |x, y| {
                let e = 0.87;
                let (xe, ye) = (-0.9 + 1.8 * x / w, -0.9 + 1.8 * y / h);
                let mut dst = clear;
                if xe.abs() > e || ye.abs() > e {
                    return dst;
                }
                for k in 0..slices {
                    let ze = -e + 2.0 * e * (f64::from(k) + 0.5) / f64::from(slices);
                    let p = [xe, ye, ze];
                    let tc: [f64; 3] = std::array::from_fn(|r| 0.5 + 0.6 * dot3(rot[r], p));
                    let ax: [(usize, usize, f64); 3] = std::array::from_fn(|a| {
                        let (i0, i1, f) = linear_axis(tc[a], 128, Wrap::ClampToEdge);
                        (i0.unwrap_or(0), i1.unwrap_or(0), f)
                    });
                    let mut texel = [0.0f64; 4];
                    for corner in 0..8 {
                        let pick = |a: usize| {
                            let (i0, i1, f) = ax[a];
                            if corner >> a & 1 == 1 {
                                (i1, f)
                            } else {
                                (i0, 1.0 - f)
                            }
                        };
                        let ((i, wi), (j, wj), (kk, wk)) = (pick(0), pick(1), pick(2));
                        let v = vox[(kk * 128 + j) * 128 + i];
                        for c in 0..4 {
                            texel[c] += wi * wj * wk * f64::from(v[c]) / 255.0;
                        }
                    }
                    let a = texel[3];
                    dst = std::array::from_fn(|c| {
                        f64::from(unorm8(texel[c] * a + dst[c] * (1.0 - a))) / 255.0
                    });
                }
                dst
            })
        }
        // A quad with s from -1.487 to 2.513 and t from -1.243 to 1.757, REPLACE.
        "tx_wrap" => {
            let wrap = match sc.param {
                0 => Wrap::Clamp,
                1 => Wrap::ClampToBorder,
                2 => Wrap::MirroredRepeat,
                _ => return None,
            };
            let tex = Texture::new(64, false);
            let border = f32s([0.81, 0.21, 0.61]);
            Box::new(move |x, y| {
                let texels = &tex.levels[0].1;
                let texel = |i: usize, j: usize| {
                    let p = &texels[3 * (j * 64 + i)..][..3];
                    [p[0], p[1], p[2]].map(|c| f64::from(c) / 255.0)
                };
                let (s, t) = (-1.487 + 4.0 * x / w, -1.243 + 3.0 * y / h);
                bilinear(texel, 64, wrap, border, s, t)
            })
        }
        // s = 0.1 + x / 1024, t = 0.2 + y / 1024 over a 256² one-channel texture,
        // MODULATE with lum_colour (LUMINANCE and INTENSITY give one RGB).
        "tx_fill" if sc.param <= 1 => {
            let colour = f32s([0.9, 0.75, 0.55]);
            Box::new(move |x, y| {
                let texel = |i, j| [f64::from(lum_texel(i, j)) / 255.0; 3];
                let l = bilinear(
                    texel,
                    256,
                    Wrap::Repeat,
                    [0.0; 3],
                    0.1 + x / 1024.0,
                    0.2 + y / 1024.0,
                );
                std::array::from_fn(|c| colour[c] * l[c])
            })
        }
        _ => return None,
    };
    let (wu, hu) = (sc.width as usize, sc.height as usize);
    let mut rgb = vec![0u8; wu * hu * 3];
    // Rows in parallel: the reference of a 4096² clear or a trilinear fill is 16M samples.
    use rayon::prelude::*;
    rgb.par_chunks_mut(wu * 3)
        .enumerate()
        .for_each(|(row, out)| {
            let y = (hu - 1 - row) as f64 + 0.5;
            for (col, px) in out.chunks_exact_mut(3).enumerate() {
                let c = per_pixel(col as f64 + 0.5, y);
                for (o, v) in px.iter_mut().zip(c) {
                    *o = unorm8(v);
                }
            }
        });
    Some(Img {
        width: sc.width,
        height: sc.height,
        rgb,
    })
}

// ---------------------------------------------------------------------------------
// The run
// ---------------------------------------------------------------------------------

/// Results of the synthetic scenes (and the lecture programs), per scene and renderer.
pub type Table = BTreeMap<String, BTreeMap<Renderer, Cell>>;

/// A scaling series' runs: (step scene, renderer, threads) → cell.
pub type ScaleCells = BTreeMap<(String, Renderer, usize), Cell>;

pub struct Results {
    pub renderers: Vec<Renderer>,
    pub scenes: Vec<Scene>,
    pub synthetic: Table,
    pub lecture: Table,
    /// Per series: (step scene, renderer, threads) → cell.
    pub scaling: Vec<(&'static str, Vec<Scene>, ScaleCells)>,
    pub threads: usize,
    pub reps: usize,
    pub command: String,
    pub mesa: bool,
}

struct Env {
    names: PathBuf,
    build: PathBuf,
    threads: usize,
}

impl Env {
    fn run_scene(
        &self,
        bin: &Path,
        sc: &Scene,
        r: Renderer,
        frames: usize,
        threads: usize,
    ) -> Result<Run, String> {
        let ppm = self.ppm(&sc.name, r);
        let mut cmd = r.command(bin, &self.names, threads);
        cmd.arg(sc.scene)
            .arg(frames.to_string())
            .arg(sc.width.to_string())
            .arg(sc.height.to_string())
            .arg(sc.param.to_string())
            .arg(&ppm);
        let (o, ms) = run_process(cmd)?;
        let mut run = parse_output(&String::from_utf8_lossy(&o.stdout))?;
        run.process = ms;
        Ok(run)
    }

    fn run_program(&self, bin: &Path, name: &str, r: Renderer) -> Result<Run, String> {
        let mut cmd = r.command(bin, &self.names, self.threads);
        cmd.arg(self.ppm(name, r));
        let (_, ms) = run_process(cmd)?;
        Ok(Run {
            frames: Vec::new(),
            memset: Vec::new(),
            process: ms,
        })
    }

    fn ppm(&self, name: &str, r: Renderer) -> PathBuf {
        self.build
            .join(format!("{name}.{}.ppm", r.label().replace(' ', "_")))
    }

    /// Compare every renderer's image of a scene with softpipe's and the exact one;
    /// keep PNGs of the small ones for people to look at, drop the PPMs.
    fn judge(
        &self,
        name: &str,
        cells: &mut BTreeMap<Renderer, Cell>,
        exact: Option<&Img>,
        images: Option<&Path>,
    ) {
        let load = |r: Renderer| Img::load_ppm(&self.ppm(name, r)).ok();
        let soft = load(Renderer::Softpipe);
        for (&r, cell) in cells.iter_mut() {
            let Some(img) = load(r) else { continue };
            cell.vs_softpipe = soft.as_ref().and_then(|s| Diff::between(&img, s).ok());
            cell.vs_exact = exact.and_then(|e| Diff::between(&img, e).ok());
            if let Some(dir) = images.filter(|_| img.width * img.height <= 1 << 20) {
                let _ =
                    img.save_png(&dir.join(format!("{name}.{}.png", r.label().replace(' ', "_"))));
            }
        }
        for &r in cells.keys() {
            let _ = std::fs::remove_file(self.ppm(name, r));
        }
    }
}

fn record(cell: &mut Cell, res: Result<Run, String>) {
    match res {
        Ok(run) => cell.runs.push(run),
        Err(e) => cell.failed = Some(e),
    }
}

pub fn main(args: &[String], lib: &Path) -> Result<(), String> {
    let Some(opt) = parse(args)? else {
        return Ok(());
    };
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let build = opt.out.join("build");
    let names = build.join("names");
    std::fs::create_dir_all(&build).map_err(|e| format!("{}: {e}", build.display()))?;
    lecture::make_names(lib, &names)?;
    // One binary for every renderer: built against Mesa's headers when Mesa is there,
    // pointed at softgl by LD_LIBRARY_PATH.
    let mesa = lecture::mesa_flags();
    let flags = match &mesa {
        Some(f) => f.clone(),
        None => lecture::softgl_flags(repo, &names)
            .into_iter()
            .filter(|f| !f.starts_with("-Wl,-rpath"))
            .collect(),
    };
    let mut renderers = vec![Renderer::Softgl(None)];
    if mesa.is_some() {
        renderers.extend([Renderer::Llvmpipe, Renderer::Softpipe]);
    }
    renderers.extend(QUALITIES.map(|q| Renderer::Softgl(Some(q))));
    let env = Env {
        names,
        build: build.clone(),
        threads: opt.threads,
    };
    let images = opt.out.join("images");
    let images =
        (!opt.quick && std::fs::create_dir_all(&images).is_ok()).then_some(images.as_path());
    let bench_bin = build.join("bench");
    lecture::compile(&repo.join("examples/bench/bench.c"), &bench_bin, &flags)?;
    println!("softgl: {}", lib.display());
    println!(
        "Mesa: {}",
        if mesa.is_some() {
            "llvmpipe and softpipe"
        } else {
            "not installed: softgl only"
        }
    );
    let wanted = |n: &str| opt.filter.as_ref().is_none_or(|f| f.matches(n));
    let frames = if opt.quick { 2 } else { 4 };
    // The quality sweep runs once a scene (rep 0); the default and Mesa every rep.
    let in_rep = |r: Renderer, rep: usize| rep == 0 || !matches!(r, Renderer::Softgl(Some(_)));

    let scenes: Vec<Scene> = scenes()
        .into_iter()
        .filter(|s| wanted(&s.name))
        .map(|s| if opt.quick { quick(s) } else { s })
        .collect();
    let mut synthetic: Table = BTreeMap::new();
    let mut lecture_tab: Table = BTreeMap::new();
    let programs: Vec<(String, PathBuf)> = lecture::programs(repo)
        .into_iter()
        .filter_map(|p| {
            let n = p.file_stem()?.to_string_lossy().into_owned();
            wanted(&n).then_some((n, p))
        })
        .collect();
    let mut built = Vec::new();
    for (name, src) in &programs {
        let bin = build.join(name);
        match lecture::compile(src, &bin, &flags) {
            Ok(()) => built.push((name.clone(), bin)),
            Err(e) => println!("{name}: not built: {e}"),
        }
    }
    let exacts: Vec<Option<Img>> = scenes.iter().map(exact).collect();

    for rep in 0..opt.reps {
        for (sc, ex) in scenes.iter().zip(&exacts) {
            let cells = synthetic.entry(sc.name.clone()).or_default();
            for &r in renderers.iter().filter(|&&r| in_rep(r, rep)) {
                let n = if opt.quick {
                    frames
                } else {
                    sc.frames.unwrap_or(frames)
                };
                let res = env.run_scene(&bench_bin, sc, r, n, opt.threads);
                if let Err(e) = &res {
                    println!("{} on {}: {e}", sc.name, r.label());
                }
                record(cells.entry(r).or_default(), res);
            }
            if rep == 0 {
                env.judge(&sc.name, cells, ex.as_ref(), images);
            }
            let c = &cells[&Renderer::Softgl(None)];
            println!(
                "rep {} {:<18} softgl {:>9.2} ms{}",
                rep + 1,
                sc.name,
                c.frame(),
                cells
                    .get(&Renderer::Llvmpipe)
                    .map(|l| format!("  llvmpipe {:>9.2} ms", l.frame()))
                    .unwrap_or_default()
            );
        }
        for (name, bin) in &built {
            let cells = lecture_tab.entry(name.clone()).or_default();
            for &r in renderers.iter().filter(|&&r| in_rep(r, rep)) {
                let res = env.run_program(bin, name, r);
                if let Err(e) = &res {
                    println!("{name} on {}: {e}", r.label());
                }
                record(cells.entry(r).or_default(), res);
            }
            if rep == 0 {
                env.judge(name, cells, None, None);
            }
        }
        if !built.is_empty() {
            println!("rep {} lecture programs: {} run", rep + 1, built.len());
        }
    }

    let scale_renderers: Vec<Renderer> = renderers
        .iter()
        .copied()
        .filter(|r| matches!(r, Renderer::Softgl(None) | Renderer::Llvmpipe))
        .collect();
    let mut scaling_res = Vec::new();
    for (series, steps) in scaling(opt.quick) {
        let steps: Vec<Scene> = steps.into_iter().filter(|s| wanted(&s.name)).collect();
        let mut cells: ScaleCells = BTreeMap::new();
        for _ in 0..opt.reps {
            for sc in &steps {
                for threads in [1, 2] {
                    for &r in &scale_renderers {
                        let res = env.run_scene(&bench_bin, sc, r, frames.min(3), threads);
                        record(cells.entry((sc.name.clone(), r, threads)).or_default(), res);
                    }
                }
            }
        }
        for sc in &steps {
            for &r in &scale_renderers {
                let _ = std::fs::remove_file(env.ppm(&sc.name, r));
            }
        }
        if !steps.is_empty() {
            println!("scaling: {series} done");
            scaling_res.push((series, steps, cells));
        }
    }

    let results = Results {
        renderers,
        scenes,
        synthetic,
        lecture: lecture_tab,
        scaling: scaling_res,
        threads: opt.threads,
        reps: opt.reps,
        command: std::iter::once("softgl bench".to_string())
            .chain(args.iter().map(|a| {
                if a.contains(['|', '^', '$', ' ']) {
                    format!("'{a}'")
                } else {
                    a.clone()
                }
            }))
            .collect::<Vec<_>>()
            .join(" "),
        mesa: mesa.is_some(),
    };
    let md = report(&results);
    let md_path = opt.out.join("bench.md");
    std::fs::write(&md_path, &md).map_err(|e| format!("{}: {e}", md_path.display()))?;
    let png_path = opt.out.join("bench.png");
    chart(&results).save_png(&png_path)?;
    println!("wrote {} and {}", md_path.display(), png_path.display());
    Ok(())
}

// ---------------------------------------------------------------------------------
// The report
// ---------------------------------------------------------------------------------

fn ms(v: f64) -> String {
    if !v.is_finite() {
        "–".into()
    } else if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

fn ratio(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.2}")
    } else {
        "–".into()
    }
}

/// "PSNR dB / max / >2 %" of a difference.
fn err(d: Option<Diff>) -> String {
    match d {
        Some(d) => format!("{} / {} / {:.2}%", fmt_psnr(d.psnr), d.max, d.over2),
        None => "–".into(),
    }
}

/// Root-mean-square channel error from a PSNR.
pub fn rmse(d: &Diff) -> f64 {
    if d.psnr.is_infinite() {
        0.0
    } else {
        255.0 / 10f64.powf(d.psnr / 20.0)
    }
}

impl Results {
    fn cell<'a>(&self, t: &'a Table, scene: &str, r: Renderer) -> Option<&'a Cell> {
        t.get(scene)?.get(&r).filter(|c| !c.runs.is_empty())
    }

    /// The reference the time-against-error chart and table measure against: the exact
    /// image where there is one, else softpipe.
    fn reference_err(&self, c: &Cell) -> Option<Diff> {
        c.vs_exact.or(c.vs_softpipe)
    }
}

pub fn report(res: &Results) -> String {
    let mut o = String::new();
    let d = Renderer::Softgl(None);
    let (l, s) = (Renderer::Llvmpipe, Renderer::Softpipe);
    let _ = writeln!(o, "# softgl benchmark\n");
    let _ = writeln!(
        o,
        "`{}` — {} thread(s) for softgl (SOFTGL_THREADS) and llvmpipe (LP_NUM_THREADS), softpipe single-threaded; {} rep(s) alternating softgl, llvmpipe, softpipe; the SOFTGL_QUALITY sweep (exact, balanced, fast) runs once. Frame time: the median, over reps, of each run's median frame after the first (draw + glFinish, timed by the program). Process: the whole process's wall time, median over reps. Errors: PSNR dB / largest channel difference / share of pixels off by more than 2.\n",
        res.command, res.threads, res.reps
    );
    if !res.mesa {
        let _ = writeln!(o, "Mesa's OSMesa was not installed: softgl only.\n");
    }

    // Frame times.
    let _ = writeln!(o, "## Frame time\n");
    let _ = writeln!(
        o,
        "| scene | size | softgl ms | llvmpipe ms | softpipe ms | softgl / llvmpipe | process ms softgl / llvmpipe / softpipe | outside frames softgl / llvmpipe | 1st-frame extra softgl / llvmpipe |"
    );
    let _ = writeln!(o, "|---|---|---:|---:|---:|---:|---:|---:|---:|");
    let mut ratios = Vec::new();
    for sc in &res.scenes {
        let get = |r| res.cell(&res.synthetic, &sc.name, r);
        let f = |r| get(r).map_or(f64::NAN, Cell::frame);
        let p = |r| get(r).map_or(f64::NAN, Cell::process);
        let ou = |r| get(r).map_or(f64::NAN, Cell::outside);
        let fe = |r| get(r).map_or(f64::NAN, Cell::first_extra);
        let q = f(d) / f(l);
        if q.is_finite() {
            ratios.push((sc.name.clone(), q));
        }
        let failed = res.synthetic.get(&sc.name).map(|m| {
            m.iter()
                .filter_map(|(r, c)| c.failed.as_ref().map(|_| r.label()))
                .collect::<Vec<_>>()
        });
        let note = match failed {
            Some(v) if !v.is_empty() => format!(" (failed: {})", v.join(", ")),
            _ => String::new(),
        };
        let _ = writeln!(
            o,
            "| {}{} | {}×{}{} | {} | {} | {} | {} | {} / {} / {} | {} / {} | {} / {} |",
            sc.name,
            note,
            sc.width,
            sc.height,
            if matches!(
                sc.scene,
                "tris" | "mesh_list" | "upload" | "tx_tris" | "tx_volume"
            ) || (sc.param > 1 && !matches!(sc.scene, "tx_wrap" | "tx_fill"))
            {
                format!(" ({})", sc.param)
            } else {
                String::new()
            },
            ms(f(d)),
            ms(f(l)),
            ms(f(s)),
            ratio(q),
            ms(p(d)),
            ms(p(l)),
            ms(p(s)),
            ms(ou(d)),
            ms(ou(l)),
            ms(fe(d)),
            ms(fe(l)),
        );
    }
    let gm = geomean(&ratios.iter().map(|r| r.1).collect::<Vec<_>>());
    let _ = writeln!(
        o,
        "\nGeometric mean of softgl / llvmpipe frame time over {} scenes: **{}**.\n",
        ratios.len(),
        ratio(gm)
    );
    let _ = writeln!(
        o,
        "\"outside frames\" is the process time not spent in frames (loading the library, context creation, setup, writing the image, teardown); \"1st-frame extra\" is the first frame's time beyond a later one's (for llvmpipe: LLVM compiling the scene's shaders).\n"
    );

    // Memory bandwidth.
    let _ = writeln!(o, "## Against memory bandwidth\n");
    let _ = writeln!(
        o,
        "| scene | bytes a frame | memset ms (GB/s) | softgl ms (× memset) | llvmpipe ms (× memset) |"
    );
    let _ = writeln!(o, "|---|---:|---:|---:|---:|");
    let mut bandwidth = Vec::new();
    for sc in &res.scenes {
        let Some(c) = res.cell(&res.synthetic, &sc.name, d) else {
            continue;
        };
        let Some((m, bytes)) = c.memset() else {
            continue;
        };
        let x = |r| {
            res.cell(&res.synthetic, &sc.name, r)
                .map_or(f64::NAN, |c| c.frame() / m)
        };
        bandwidth.push((sc.name.clone(), x(d)));
        let _ = writeln!(
            o,
            "| {} | {} | {} ({:.1}) | {} ({}) | {} ({}) |",
            sc.name,
            bytes,
            ms(m),
            bytes as f64 / m / 1e6,
            ms(c.frame()),
            ratio(x(d)),
            ms(res
                .cell(&res.synthetic, &sc.name, l)
                .map_or(f64::NAN, Cell::frame)),
            ratio(x(l)),
        );
    }
    let _ = writeln!(
        o,
        "\nmemset of the same bytes in the same process (pages touched first), median of its runs.\n"
    );

    // Error.
    let _ = writeln!(o, "## Error\n");
    let _ = writeln!(
        o,
        "Against Mesa softpipe, and against the exact image computed in f64 from the spec's formulas where the scene allows one (textures: perspective-correct coordinates, ρ from their exact derivatives, the LINEAR / LINEAR_MIPMAP_LINEAR filters; colours and fog from the vertex values; blending with an 8-bit destination between layers). Cells: PSNR dB / max / >2 %.\n"
    );
    let _ = writeln!(
        o,
        "| scene | softgl vs softpipe | llvmpipe vs softpipe | softgl vs exact | llvmpipe vs exact | softpipe vs exact |"
    );
    let _ = writeln!(o, "|---|---|---|---|---|---|");
    let mut err_goal = Vec::new();
    let tables = [(&res.synthetic, true), (&res.lecture, false)];
    for (t, _) in tables {
        for name in t.keys() {
            let c = |r| res.cell(t, name, r);
            let vs = |r| c(r).and_then(|c| c.vs_softpipe);
            let ex = |r| c(r).and_then(|c| c.vs_exact);
            if let (Some(a), Some(b)) = (vs(d), vs(l)) {
                err_goal.push((name.clone(), a.psnr, b.psnr));
            }
            let _ = writeln!(
                o,
                "| {} | {} | {} | {} | {} | {} |",
                name,
                err(vs(d)),
                err(vs(l)),
                err(ex(d)),
                err(ex(l)),
                err(ex(s))
            );
        }
    }

    // Time against error.
    let _ = writeln!(o, "\n## Run time against error\n");
    let _ = writeln!(
        o,
        "Per scene and renderer: frame ms (process ms for the lecture programs) / RMS channel error against the reference (exact where there is one, else softpipe). The chart is bench.png.\n"
    );
    let cols: Vec<Renderer> = res.renderers.clone();
    let _ = writeln!(
        o,
        "| scene | reference | {} |",
        cols.iter()
            .map(|r| r.label())
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(o, "|---|---|{}", "---|".repeat(cols.len()));
    for (t, synthetic) in tables {
        for name in t.keys() {
            let has_exact = t[name].values().any(|c| c.vs_exact.is_some());
            let cells: Vec<String> = cols
                .iter()
                .map(|&r| match res.cell(t, name, r) {
                    Some(c) => format!(
                        "{} / {}",
                        ms(if synthetic { c.frame() } else { c.process() }),
                        res.reference_err(c)
                            .map_or("–".into(), |e| format!("{:.2}", rmse(&e)))
                    ),
                    None => "–".into(),
                })
                .collect();
            let _ = writeln!(
                o,
                "| {} | {} | {} |",
                name,
                if has_exact { "exact" } else { "softpipe" },
                cells.join(" | ")
            );
        }
    }

    // Lecture programs.
    let mut proc_goal = Vec::new();
    if !res.lecture.is_empty() {
        let _ = writeln!(o, "\n## Lecture programs: whole process\n");
        let _ = writeln!(
            o,
            "| program | softgl ms | llvmpipe ms | softpipe ms | softgl / llvmpipe |"
        );
        let _ = writeln!(o, "|---|---:|---:|---:|---:|");
        for name in res.lecture.keys() {
            let p = |r| {
                res.cell(&res.lecture, name, r)
                    .map_or(f64::NAN, Cell::process)
            };
            let q = p(d) / p(l);
            if q.is_finite() {
                proc_goal.push((name.clone(), q));
            }
            let _ = writeln!(
                o,
                "| {} | {} | {} | {} | {} |",
                name,
                ms(p(d)),
                ms(p(l)),
                ms(p(s)),
                ratio(q)
            );
        }
        let _ = writeln!(
            o,
            "\nGeometric mean of softgl / llvmpipe process time: **{}**.",
            ratio(geomean(&proc_goal.iter().map(|r| r.1).collect::<Vec<_>>()))
        );
    }

    // Scaling.
    if !res.scaling.is_empty() {
        let _ = writeln!(o, "\n## Scaling\n");
        let _ = writeln!(
            o,
            "Frame time (ms) and throughput; \"step ×\" is the cost against the step before (the load grows 4× a step); \"2T speed-up\" is 1-thread over 2-thread time.\n"
        );
    }
    for (series, steps, cells) in &res.scaling {
        let _ = writeln!(o, "### {series}\n");
        let per_px = steps.first().is_some_and(|s| s.scene != "tris");
        let unit = if per_px { "Mpixel/s" } else { "Mtri/s" };
        let _ = writeln!(
            o,
            "| step | softgl 1T | softgl 2T | llvmpipe 1T | llvmpipe 2T | softgl 2T {unit} | llvmpipe 2T {unit} | softgl step × | llvmpipe step × | softgl 2T speed-up | llvmpipe 2T speed-up |"
        );
        let _ = writeln!(o, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
        let f = |sc: &Scene, r: Renderer, t: usize| {
            cells
                .get(&(sc.name.clone(), r, t))
                .filter(|c| !c.runs.is_empty())
                .map_or(f64::NAN, Cell::frame)
        };
        for (i, sc) in steps.iter().enumerate() {
            let load = if per_px {
                f64::from(sc.width) * f64::from(sc.height)
            } else {
                f64::from(sc.param)
            };
            let step = |r| match i {
                0 => f64::NAN,
                _ => f(sc, r, 2) / f(&steps[i - 1], r, 2),
            };
            let _ = writeln!(
                o,
                "| {} | {} | {} | {} | {} | {:.3} | {:.3} | {} | {} | {} | {} |",
                if per_px {
                    format!("{}×{}", sc.width, sc.height)
                } else {
                    format!("{} tris", sc.param)
                },
                ms(f(sc, d, 1)),
                ms(f(sc, d, 2)),
                ms(f(sc, l, 1)),
                ms(f(sc, l, 2)),
                load / f(sc, d, 2) / 1e3,
                load / f(sc, l, 2) / 1e3,
                ratio(step(d)),
                ratio(step(l)),
                ratio(f(sc, d, 1) / f(sc, d, 2)),
                ratio(f(sc, l, 1) / f(sc, l, 2)),
            );
        }
        let _ = writeln!(o);
    }

    // Goals.
    let _ = writeln!(o, "## Goals\n");
    let slower: Vec<String> = ratios
        .iter()
        .filter(|r| r.1 > 1.0)
        .map(|(n, q)| format!("{n} {q:.2}"))
        .collect();
    let _ = writeln!(
        o,
        "- frame time ≤ llvmpipe's on every scene: {} of {} met{}",
        ratios.len() - slower.len(),
        ratios.len(),
        if slower.is_empty() {
            String::new()
        } else {
            format!("; slower: {}", slower.join(", "))
        }
    );
    let _ = writeln!(
        o,
        "- geometric mean ≤ 0.70× llvmpipe: {} ({})",
        ratio(gm),
        if gm <= 0.7 { "met" } else { "missed" }
    );
    let proc_missed: Vec<String> = proc_goal
        .iter()
        .filter(|r| r.1 > 0.5)
        .map(|(n, q)| format!("{n} {q:.2}"))
        .collect();
    let _ = writeln!(
        o,
        "- whole-process time ≤ half llvmpipe's per lecture program: {} of {} met{}",
        proc_goal.len() - proc_missed.len(),
        proc_goal.len(),
        if proc_missed.is_empty() {
            String::new()
        } else {
            format!("; missed: {}", proc_missed.join(", "))
        }
    );
    let _ = writeln!(
        o,
        "- glClear and flat fill within 2× memset: {}",
        bandwidth
            .iter()
            .map(|(n, x)| format!("{n} {x:.2}× ({})", if *x <= 2.0 { "met" } else { "missed" }))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let worse: Vec<String> = err_goal
        .iter()
        .filter(|(_, a, b)| a + 0.005 < *b)
        .map(|(n, a, b)| format!("{n} {} < {} dB", fmt_psnr(*a), fmt_psnr(*b)))
        .collect();
    let _ = writeln!(
        o,
        "- default-quality error vs softpipe ≤ llvmpipe's (PSNR ≥) on every scene: {} of {} met{}",
        err_goal.len() - worse.len(),
        err_goal.len(),
        if worse.is_empty() {
            String::new()
        } else {
            format!("; worse: {}", worse.join(", "))
        }
    );
    o
}

// ---------------------------------------------------------------------------------
// The chart
// ---------------------------------------------------------------------------------

/// A 5×7 bitmap font: rows top first, bit 4 the leftmost column. Lower case is drawn
/// as upper case.
fn glyph(c: char) -> [u8; 7] {
    match c.to_ascii_uppercase() {
        'A' => [0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'B' => [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E],
        'C' => [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E],
        'D' => [0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C],
        'E' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F],
        'F' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10],
        'G' => [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F],
        'H' => [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'I' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'J' => [0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C],
        'K' => [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11],
        'L' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F],
        'M' => [0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11],
        'N' => [0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11],
        'O' => [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'P' => [0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10],
        'Q' => [0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D],
        'R' => [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11],
        'S' => [0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E],
        'T' => [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'U' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'V' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04],
        'W' => [0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A],
        'X' => [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11],
        'Y' => [0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04],
        'Z' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F],
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        '.' => [0, 0, 0, 0, 0, 0x0C, 0x0C],
        ',' => [0, 0, 0, 0, 0x0C, 0x04, 0x08],
        '_' => [0, 0, 0, 0, 0, 0, 0x1F],
        '-' => [0, 0, 0, 0x1F, 0, 0, 0],
        '/' => [0x01, 0x01, 0x02, 0x04, 0x08, 0x10, 0x10],
        ':' => [0, 0x0C, 0x0C, 0, 0x0C, 0x0C, 0],
        '=' => [0, 0, 0x1F, 0, 0x1F, 0, 0],
        '(' => [0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02],
        ')' => [0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08],
        '%' => [0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03],
        '<' => [0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02],
        '>' => [0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08],
        _ => [0; 7],
    }
}

pub struct Canvas {
    img: Img,
}

impl Canvas {
    pub(crate) fn new(w: u32, h: u32) -> Canvas {
        Canvas {
            img: Img {
                width: w,
                height: h,
                rgb: vec![255; (w * h * 3) as usize],
            },
        }
    }

    fn put(&mut self, x: i64, y: i64, c: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as u32) < self.img.width && (y as u32) < self.img.height {
            let i = 3 * (y as usize * self.img.width as usize + x as usize);
            self.img.rgb[i..i + 3].copy_from_slice(&c);
        }
    }

    pub(crate) fn rect(&mut self, x: i64, y: i64, w: i64, h: i64, c: [u8; 3]) {
        for yy in y..y + h {
            for xx in x..x + w {
                self.put(xx, yy, c);
            }
        }
    }

    pub(crate) fn text(&mut self, x: i64, y: i64, s: &str, c: [u8; 3]) {
        for (i, ch) in s.chars().enumerate() {
            for (row, bits) in glyph(ch).iter().enumerate() {
                for col in 0..5 {
                    if bits >> (4 - col) & 1 == 1 {
                        self.put(x + 6 * i as i64 + col, y + row as i64, c);
                    }
                }
            }
        }
    }
}

fn colour(r: Renderer) -> [u8; 3] {
    match r {
        Renderer::Softgl(None) => [220, 40, 40],
        Renderer::Softgl(Some("exact")) => [120, 0, 120],
        Renderer::Softgl(Some("balanced")) => [240, 130, 0],
        Renderer::Softgl(Some(_)) => [200, 170, 0],
        Renderer::Llvmpipe => [30, 90, 220],
        Renderer::Softpipe => [20, 150, 60],
    }
}

/// Time against error, one panel a synthetic scene: frame time on a log axis, RMS error
/// against the reference on a log axis (an identical image sits on the floor, 0.01).
pub fn chart(res: &Results) -> Canvas {
    let (pw, ph) = (300i64, 210i64);
    let cols = 4i64;
    let n = res.scenes.len().max(1) as i64;
    let rows = (n as usize).div_ceil(cols as usize) as i64;
    let legend = 40i64;
    let mut c = Canvas::new((cols * pw) as u32, (legend + rows * ph) as u32);
    c.text(8, 6, "SOFTGL BENCH: FRAME MS (LOG, X) AGAINST RMS ERROR VS REFERENCE (LOG, Y; EXACT WHERE THERE IS ONE, ELSE SOFTPIPE)", [0, 0, 0]);
    let mut lx = 8;
    for &r in &res.renderers {
        c.rect(lx, 22, 7, 7, colour(r));
        c.text(lx + 10, 22, &r.label(), [0, 0, 0]);
        lx += 16 + 6 * r.label().len() as i64 + 12;
    }
    let floor = 0.01f64;
    for (i, sc) in res.scenes.iter().enumerate() {
        let (ox, oy) = ((i as i64 % cols) * pw, legend + (i as i64 / cols) * ph);
        let Some(cells) = res.synthetic.get(&sc.name) else {
            continue;
        };
        let pts: Vec<(Renderer, f64, f64)> = cells
            .iter()
            .filter(|(_, c)| !c.runs.is_empty())
            .filter_map(|(&r, cell)| {
                let e = res.reference_err(cell).map(|d| rmse(&d).max(floor))?;
                Some((r, cell.frame(), e))
            })
            .filter(|p| p.1.is_finite() && p.1 > 0.0)
            .collect();
        let exact = cells.values().any(|c| c.vs_exact.is_some());
        c.text(
            ox + 10,
            oy + 4,
            &format!(
                "{} ({})",
                sc.name,
                if exact { "vs exact" } else { "vs softpipe" }
            ),
            [0, 0, 0],
        );
        // The plot area.
        let (ax, ay, aw, ah) = (ox + 46, oy + 16, pw - 62, ph - 44);
        c.rect(ax, ay + ah, aw, 1, [0, 0, 0]);
        c.rect(ax, ay, 1, ah, [0, 0, 0]);
        if pts.is_empty() {
            continue;
        }
        let lg = |v: f64| v.log10();
        let (mut x0, mut x1) = pts.iter().fold((f64::MAX, f64::MIN), |(a, b), p| {
            (a.min(lg(p.1)), b.max(lg(p.1)))
        });
        x0 = (x0 - 0.1).floor();
        x1 = (x1 + 0.1).ceil();
        let (mut y0, mut y1) = pts.iter().fold((f64::MAX, f64::MIN), |(a, b), p| {
            (a.min(lg(p.2)), b.max(lg(p.2)))
        });
        y0 = y0.floor().min(lg(floor));
        y1 = (y1 + 0.1).ceil().max(y0 + 1.0);
        let px = |v: f64| ax + ((lg(v) - x0) / (x1 - x0) * aw as f64) as i64;
        let py = |v: f64| ay + ah - ((lg(v) - y0) / (y1 - y0) * ah as f64) as i64;
        let tick = |e: f64| {
            let v = 10f64.powf(e);
            if v >= 1.0 {
                format!("{v:.0}")
            } else {
                format!("{v}")
            }
        };
        let mut e = x0;
        while e <= x1 + 1e-9 {
            let x = px(10f64.powf(e));
            c.rect(x, ay + ah, 1, 4, [0, 0, 0]);
            let t = tick(e);
            c.text(x - 3 * t.len() as i64, ay + ah + 6, &t, [0, 0, 0]);
            e += 1.0;
        }
        c.text(ax + aw - 48, ay + ah + 16, "FRAME MS", [90, 90, 90]);
        let mut e = y0;
        while e <= y1 + 1e-9 {
            let y = py(10f64.powf(e));
            c.rect(ax - 4, y, 4, 1, [0, 0, 0]);
            let t = tick(e);
            c.text(ax - 6 - 6 * t.len() as i64, y - 3, &t, [0, 0, 0]);
            e += 1.0;
        }
        c.text(ox + 4, ay + ah + 16, "RMS ERR", [90, 90, 90]);
        for (r, t, e) in pts {
            let (x, y) = (px(t), py(e));
            c.rect(x - 3, y - 3, 7, 7, colour(r));
        }
    }
    c
}

impl Canvas {
    pub fn save_png(&self, path: &Path) -> Result<(), String> {
        self.img.save_png(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn filter_alternatives_and_anchors() {
        let f = Filter::new("^fill_flat$|persp|^clear");
        assert!(f.matches("fill_flat"));
        assert!(!f.matches("fill_flat2"));
        assert!(f.matches("tex_persp"));
        assert!(f.matches("clear_4096"));
        assert!(!f.matches("fill_smooth"));
    }

    #[test]
    fn output_parsing_and_medians() {
        let r = parse_output("frame 9.0\nframe 2.0\nframe 4.0\nframe 3.0\nmemset 1.5 1024 0\n")
            .unwrap();
        assert_eq!(r.frames.len(), 4);
        assert_eq!(r.frame(), 3.0);
        assert_eq!(r.memset, vec![(1.5, 1024)]);
        assert!(parse_output("nothing\n").is_err());
        assert_eq!(median(&[1.0, 4.0]), 2.5);
        assert!((geomean(&[1.0, 4.0]) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn texture_filters_follow_the_spec() {
        let t = Texture::new(256, true);
        assert_eq!(t.levels.len(), 9);
        // At a texel centre GL_LINEAR returns the texel.
        let c = t.linear(0, 10.5 / 256.0, 20.5 / 256.0);
        assert_eq!(c.map(|v| (v * 255.0).round() as u32), [10, 20, 220]);
        // Halfway between two texels (wrapping at the edge): their mean.
        let c = t.linear(0, 0.0, 0.5 / 256.0);
        assert!((c[0] * 255.0 - 127.5).abs() < 1e-9);
        // LOD 1.5 mixes levels 1 and 2 equally.
        let (a, b) = (t.linear(1, 0.3, 0.4), t.linear(2, 0.3, 0.4));
        let m = t.sample(0.3, 0.4, 2f64.powf(1.5));
        for ((m, a), b) in m.iter().zip(a).zip(b) {
            assert!((m - 0.5 * (a + b)).abs() < 1e-12);
        }
    }

    #[test]
    fn the_plane_fills_the_view() {
        // Bottom edge: eye depth 1; top edge: 14.3; texture coordinates grow upwards.
        let (p, _, t0) = plane_at(512.0, 0.0, 1024.0, 1024.0);
        assert!((p[2] + 1.0).abs() < 1e-12);
        let (p, _, t1) = plane_at(512.0, 1024.0, 1024.0, 1024.0);
        assert!((p[2] + 2.15 / 0.15).abs() < 1e-9 && t1 > t0);
    }

    #[test]
    fn wrap_modes_follow_the_spec() {
        // Inside [0, 1] every mode reads the same two texels.
        for w in [
            Wrap::Repeat,
            Wrap::Clamp,
            Wrap::ClampToBorder,
            Wrap::MirroredRepeat,
        ] {
            assert_eq!(linear_axis(10.75 / 64.0, 64, w), (Some(10), Some(11), 0.25));
        }
        // Far outside: GL_CLAMP sits on the edge texel's centre plus half the border,
        // CLAMP_TO_BORDER on the border alone.
        assert_eq!(linear_axis(-3.0, 64, Wrap::Clamp), (None, Some(0), 0.5));
        assert_eq!(
            linear_axis(-3.0, 64, Wrap::ClampToBorder),
            (None, Some(0), 0.0)
        );
        assert_eq!(linear_axis(4.0, 64, Wrap::Clamp), (Some(63), None, 0.5));
        // Mirrored: s = 1.25 reads as 0.75, s = -0.25 as 0.25.
        let m = |s| linear_axis(s, 64, Wrap::MirroredRepeat);
        assert_eq!(m(1.25), m(0.75));
        assert_eq!(m(-0.25), m(0.25));
        // The border colour enters in proportion to its weight.
        let c = bilinear(|_, _| [1.0; 3], 64, Wrap::Clamp, [0.0; 3], -1.0, 0.5);
        assert!((c[0] - 0.5).abs() < 1e-12);
        // The wrap and fill scenes have exact references; their samples miss ties.
        assert!(exact(&scene("w", "tx_wrap", 8, 6, 2)).is_some());
        assert!(exact(&scene("l", "tx_fill", 8, 6, 1)).is_some());
        assert!(exact(&scene("s", "tx_shadow", 8, 6, 0)).is_none());
        // The volume's ball of data: empty at the corners, opaque-ish at the blobs.
        let vox = volume_voxels();
        assert_eq!(vox[0], [76, 0, 204, 0]);
        let centre = vox[(58 * 128 + 51) * 128 + 45]; // the first blob, (0.35, 0.4, 0.45)
        assert!(centre[3] >= 20, "{centre:?}");
        assert!(exact(&scene("a", "tx_text_alpha", 32, 48, 0)).is_some());
        // The floor camera looks 4.4° down: the bottom of the view meets the ground about
        // 2.5 m ahead, the centre 23 m ahead, the top row sees sky.
        let (_, y, _) = floor_hit(512.0, 0.0, 1024.0, 768.0).unwrap();
        assert!((y + 45.5).abs() < 0.2, "{y}");
        let (_, y, _) = floor_hit(512.0, 384.0, 1024.0, 768.0).unwrap();
        assert!((y + 48.0 - 1.7 * 48.0 / 3.7).abs() < 1e-9, "{y}");
        assert!(floor_hit(512.0, 767.5, 1024.0, 768.0).is_none());
        // The room camera sees the far wall at the centre of the view, the floor at the
        // bottom and the ceiling at the top.
        assert_eq!(room_hit(512.0, 384.0, 1024.0, 768.0).map(|r| r.0), Some(2));
        assert_eq!(room_hit(512.0, 0.5, 1024.0, 768.0).map(|r| r.0), Some(0));
        assert_eq!(room_hit(512.0, 767.5, 1024.0, 768.0).map(|r| r.0), Some(1));
        // CLAMP_TO_EDGE never reads the border.
        assert_eq!(
            linear_axis(-3.0, 64, Wrap::ClampToEdge),
            (Some(0), Some(1), 0.0)
        );
        assert_eq!(
            linear_axis(4.0, 64, Wrap::ClampToEdge),
            (Some(63), Some(63), 0.0)
        );
        // The DOT3 wall's reference holds at the bench's size only (one texel a pixel).
        assert!(exact(&scene("d", "tx_dot3", 512, 384, 1)).is_none());
        // The normal map holds unit vectors facing the viewer, to 8-bit precision.
        for (i, j) in [(0, 0), (17, 200), (100, 63), (255, 255)] {
            let n = normal_texel(i, j, 256).map(|v| (f64::from(v) - 127.5) / 127.0);
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            assert!((len - 1.0).abs() < 0.02 && n[2] > 0.5, "{i} {j}: {n:?}");
        }
        // Mortar at the texture's corner; the light straight above its own spot.
        assert_eq!(brick_texel(0, 0, 256), [170, 165, 150]);
        assert_eq!(
            dot3_light(0.3 * 1024.0, 0.65 * 768.0, 1024.0, 768.0),
            [0.5, 0.5, 1.0]
        );
    }

    #[test]
    fn quick_mode_shrinks_only_the_texturing_scenes() {
        let all = scenes();
        let q: Vec<Scene> = all.iter().cloned().map(quick).collect();
        for (a, b) in all.iter().zip(&q) {
            if a.scene.starts_with("tx_") {
                assert_eq!(
                    (b.width * 2, b.height * 2),
                    (a.width, a.height),
                    "{}",
                    a.name
                );
                assert!(b.param <= a.param, "{}", a.name);
            } else {
                assert_eq!((b.width, b.height, b.param), (a.width, a.height, a.param));
            }
        }
        // The names stay unique: the filter and the report key on them.
        let mut names: Vec<&str> = all.iter().map(|s| s.name.as_str()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), all.len());
    }

    #[test]
    fn exact_images_of_constant_scenes() {
        let img = exact(&scene("c", "clear", 4, 2, 0)).unwrap();
        assert_eq!(&img.rgb[..3], &[64, 140, 191]);
        let img = exact(&scene("f", "fill_flat", 2, 2, 1)).unwrap();
        assert_eq!(&img.rgb[..3], &[217, 89, 38]);
        assert!(exact(&scene("t", "tris", 2, 2, 100)).is_none());
    }
}
