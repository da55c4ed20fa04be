//! Differential fuzzing against Mesa: random valid GL 1.x op scripts (among them wide
//! and smooth lines and textures with borders) are played by
//! c_tests/diff_player.c on softgl (through a names folder) and on Mesa's OSMesa
//! (llvmpipe); the glGetError sequences must match exactly and the images must be
//! within the thresholds below. An image disagreement is replayed on softpipe: when
//! Mesa's two drivers also disagree beyond the same thresholds, and softpipe is at
//! least as far from llvmpipe as softgl is, the program is in the spec's latitude
//! (line and polygon edges, LOD selection, ...); otherwise softgl is the suspect.
//!
//! Default: 300 programs from seed 1 (SOFTGL_DIFF_PROGRAMS=N, SOFTGL_DIFF_SEED=S).
//! Each disagreement is written to target/<profile>/differential/findings.txt, with
//! its script kept beside it; c_tests/differential_findings.md classifies them.

use softgl::tools::images::{Diff, Img};
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

/// Thresholds: a program disagrees when PSNR drops below this...
/// (Measured with SOFTGL_DIFF_SPREAD=1 on the 500 programs of seed 1: llvmpipe vs
/// softpipe differ at all on 204 and beyond these thresholds on 111, worst 17.55 dB
/// and 17.6% over 2; softgl vs llvmpipe beyond them on 3, all lines. So these are far
/// tighter than Mesa's own spread.)
const MIN_PSNR: f64 = 30.0;
/// ...or more than this share (percent) of pixels differ by more than 2.
const MAX_OVER2: f64 = 5.0;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        // xorshift64*
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<'a, T>(&mut self, v: &'a [T]) -> &'a T {
        &v[self.below(v.len())]
    }
    /// A float in [lo, hi], in steps of 1/64 so scripts print exactly.
    fn f(&mut self, lo: f64, hi: f64) -> f64 {
        let steps = ((hi - lo) * 64.0) as usize;
        lo + self.below(steps + 1) as f64 / 64.0
    }
    fn chance(&mut self, percent: usize) -> bool {
        self.below(100) < percent
    }
}

/// DEPTH_TEST, BLEND, CULL_FACE, FOG, TEXTURE_2D, ALPHA_TEST, LINE_SMOOTH.
const CAPS: [u32; 7] = [0x0B71, 0x0BE2, 0x0B44, 0x0B60, 0x0DE1, 0x0BC0, 0x0B20];
/// Line widths: 1, fractional, and wide (aliased and, with LINE_SMOOTH, smooth).
const LINE_WIDTHS: [f64; 7] = [1.0, 1.5, 2.0, 2.5, 3.0, 4.5, 7.0];
/// REPEAT, CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER: with a border, CLAMP and
/// CLAMP_TO_BORDER sample the border texels.
const BORDER_WRAPS: [u32; 4] = [0x2901, 0x2900, 0x812F, 0x812D];
const BLEND_SRC: [u32; 10] = [0, 1, 0x306, 0x307, 0x302, 0x303, 0x304, 0x305, 0x308, 0x300];
const BLEND_DST: [u32; 10] = [0, 1, 0x300, 0x301, 0x302, 0x303, 0x304, 0x305, 0x306, 0x307];
const MODES: [u32; 10] = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9];
const MIN_FILTERS: [u32; 6] = [0x2600, 0x2601, 0x2700, 0x2701, 0x2702, 0x2703];
const MAG_FILTERS: [u32; 2] = [0x2600, 0x2601];
const WRAPS: [u32; 3] = [0x2901, 0x2900, 0x812F];
const ENVS: [u32; 5] = [0x2100, 0x2101, 0x1E01, 0x0BE2, 0x0104];
const FOG_MODES: [u32; 3] = [0x2601, 0x0800, 0x0801];

/// One random program: a projection, then state changes and primitives, with an
/// occasional invalid call so error sequences are compared too.
fn program(rng: &mut Rng) -> String {
    let mut s = String::new();
    let mut o = |l: String| {
        s.push_str(&l);
        s.push('\n');
    };
    o(format!(
        "clear {} {} {} 1",
        rng.f(0.0, 1.0),
        rng.f(0.0, 1.0),
        rng.f(0.0, 1.0)
    ));
    o("matrixmode 0x1701".into());
    if rng.chance(50) {
        o("ortho -1 1 -1 1 -2 2".into());
    } else {
        o("frustum -0.5 0.5 -0.5 0.5 1 5".into());
        o("matrixmode 0x1700".into());
        o("translate 0 0 -2".into());
    }
    o("matrixmode 0x1700".into());
    let mut pushed = 0;
    for _ in 0..rng.below(12) + 3 {
        match rng.below(20) {
            0 => o(format!("enable 0x{:04X}", rng.pick(&CAPS))),
            1 => o(format!("disable 0x{:04X}", rng.pick(&CAPS))),
            2 => o(format!(
                "blend 0x{:X} 0x{:X}",
                rng.pick(&BLEND_SRC),
                rng.pick(&BLEND_DST)
            )),
            3 => o(format!("depthfunc 0x{:X}", 0x200 + rng.below(8))),
            4 => o(format!(
                "alphafunc 0x{:X} {}",
                0x200 + rng.below(8),
                rng.f(0.0, 1.0)
            )),
            5 => o(format!("shade 0x{:X}", 0x1D00 + rng.below(2))),
            6 => o(format!(
                "cullface 0x{:X}",
                rng.pick(&[0x404u32, 0x405, 0x408])
            )),
            7 => o(format!("frontface 0x{:X}", 0x900 + rng.below(2))),
            8 => o(format!("polygonmode 0x408 0x{:X}", 0x1B00 + rng.below(3))),
            9 => o(format!("pointsize {}", 1 + rng.below(4))),
            10 => o(format!(
                "texture {} {} 0x{:X} 0x{:X} 0x{:X} 0x{:X} {}",
                1 << rng.below(6),
                1 << rng.below(6),
                rng.pick(&MIN_FILTERS),
                rng.pick(&MAG_FILTERS),
                rng.pick(&WRAPS),
                rng.pick(&ENVS),
                rng.below(256)
            )),
            11 => o(format!(
                "fog 0x{:X} {} {} {} {} {} {} 1",
                rng.pick(&FOG_MODES),
                rng.f(0.0, 2.0),
                rng.f(-1.0, 2.0),
                rng.f(2.0, 5.0),
                rng.f(0.0, 1.0),
                rng.f(0.0, 1.0),
                rng.f(0.0, 1.0)
            )),
            12 => match rng.below(4) {
                0 => o(format!("rotate {} 0 0 1", rng.below(360))),
                1 => o(format!("rotate {} 1 1 0", rng.below(360))),
                2 => o(format!("scale {} {} 1", rng.f(0.25, 1.5), rng.f(0.25, 1.5))),
                _ => o(format!(
                    "translate {} {} {}",
                    rng.f(-0.5, 0.5),
                    rng.f(-0.5, 0.5),
                    rng.f(-0.5, 0.5)
                )),
            },
            13 => {
                if pushed > 0 && rng.chance(70) {
                    pushed -= 1;
                    o("pop".into());
                } else if pushed < 8 {
                    pushed += 1;
                    o("push".into());
                } else {
                    o("identity".into());
                }
            }
            15 => o(format!("linewidth {}", rng.pick(&LINE_WIDTHS))),
            16 => o(format!(
                "texborder {} {} 0x{:X} 0x{:X} 0x{:X} 0x{:X} {} {} {} {} 1",
                1 << rng.below(5),
                1 << rng.below(5),
                rng.pick(&MIN_FILTERS),
                rng.pick(&MAG_FILTERS),
                rng.pick(&BORDER_WRAPS),
                rng.pick(&ENVS),
                rng.below(256),
                rng.f(0.0, 1.0),
                rng.f(0.0, 1.0),
                rng.f(0.0, 1.0)
            )),
            // Invalid calls: the errors must match.
            14 => o(match rng.below(7) {
                0 => "enable 0x1234".into(),
                1 => "blend 0x9999 1".into(),
                2 => "depthfunc 0x1234".into(),
                3 => "pointsize -1".into(),
                4 => "polygonmode 0x408 0x1234".into(),
                5 if pushed == 0 => "pop".into(), // stack underflow
                5 => "linewidth 0".into(),
                _ => "shade 0x1234".into(),
            }),
            _ => {
                let mode = *rng.pick(&MODES);
                o(format!("begin 0x{mode:X}"));
                for _ in 0..rng.below(7) + 3 {
                    if rng.chance(60) {
                        o(format!(
                            "color {} {} {} {}",
                            rng.f(0.0, 1.0),
                            rng.f(0.0, 1.0),
                            rng.f(0.0, 1.0),
                            rng.f(0.0, 1.0)
                        ));
                    }
                    if rng.chance(60) {
                        o(format!(
                            "texcoord {} {}",
                            rng.f(-1.0, 2.0),
                            rng.f(-1.0, 2.0)
                        ));
                    }
                    o(format!(
                        "vertex {} {} {}",
                        rng.f(-1.0, 1.0),
                        rng.f(-1.0, 1.0),
                        rng.f(-1.0, 1.0)
                    ));
                }
                o("end".into());
            }
        }
    }
    s
}

struct Played {
    errors: String,
    img: Img,
}

fn play(bin: &Path, script: &Path, ppm: &Path, env: &[(&str, &Path)]) -> Result<Played, String> {
    let _ = fs::remove_file(ppm);
    let mut cmd = Command::new(bin);
    cmd.arg(script)
        .arg(ppm)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    for v in ["LD_PRELOAD", "LD_LIBRARY_PATH", "GALLIUM_DRIVER"] {
        cmd.env_remove(v);
    }
    for (k, v) in env {
        cmd.env(k, v);
    }
    let child = cmd.spawn().map_err(|e| format!("spawn: {e}"))?;
    let out = child.wait_with_output().map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(format!(
            "{}: {}",
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        ));
    }
    let bytes = fs::read(ppm).map_err(|e| format!("no image: {e}"))?;
    Ok(Played {
        errors: String::from_utf8_lossy(&out.stdout).into_owned(),
        img: Img::from_ppm(&bytes)?,
    })
}

fn disagrees(d: &Diff) -> bool {
    d.psnr < MIN_PSNR || d.over2 > MAX_OVER2
}

/// The first line where two error logs differ, both sides shown.
fn first_error_difference(a: &str, b: &str) -> String {
    for (la, lb) in a.lines().zip(b.lines()) {
        if la != lb {
            return format!("softgl `{la}` vs Mesa `{lb}`");
        }
    }
    format!(
        "softgl {} lines vs Mesa {} lines",
        a.lines().count(),
        b.lines().count()
    )
}

fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("current_exe");
    exe.parent()
        .and_then(Path::parent)
        .expect("test executable in target/<profile>/deps")
        .to_path_buf()
}

#[test]
fn softgl_agrees_with_mesa_on_random_programs() {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let profile = profile_dir();
    let dir = profile.join("differential");
    fs::create_dir_all(&dir).unwrap();
    let lib = [
        profile.join("deps/libsoftgl.so"),
        profile.join("libsoftgl.so"),
    ]
    .into_iter()
    .filter(|l| l.exists())
    .max_by_key(|l| fs::metadata(l).and_then(|m| m.modified()).ok())
    .expect("libsoftgl.so not built");
    let lib = lib.canonicalize().unwrap();

    // The player is built against Mesa's libOSMesa; without it there is nothing to
    // compare with.
    let bin = dir.join("diff_player");
    let cc = Command::new("cc")
        .args(["-O1", "-o"])
        .arg(&bin)
        .arg(repo.join("c_tests/diff_player.c"))
        .args(["-lOSMesa", "-lm"])
        .output();
    match cc {
        Ok(o) if o.status.success() => {}
        Ok(o) => {
            eprintln!(
                "SKIPPED: cannot build diff_player against Mesa's OSMesa (libosmesa6-dev?): {}",
                String::from_utf8_lossy(&o.stderr).trim()
            );
            return;
        }
        Err(e) => {
            eprintln!("SKIPPED: no C compiler: {e}");
            return;
        }
    }
    // A names folder answering to libOSMesa.so.8 with softgl.
    let names = dir.join("names");
    fs::create_dir_all(&names).unwrap();
    let link = names.join("libOSMesa.so.8");
    let _ = fs::remove_file(&link);
    std::os::unix::fs::symlink(&lib, &link).unwrap();

    let n: usize = std::env::var("SOFTGL_DIFF_PROGRAMS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300);
    let seed: u64 = std::env::var("SOFTGL_DIFF_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let started = Instant::now();
    let workers = 2;
    let results: Vec<Vec<(usize, String, Outcome)>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..workers)
            .map(|w| {
                let (dir, bin, names) = (&dir, &bin, &names);
                s.spawn(move || {
                    (0..n)
                        .filter(|i| i % workers == w)
                        .map(|i| {
                            let mut rng = Rng(seed.wrapping_mul(1_000_003) + i as u64 * 7919 + 1);
                            for _ in 0..4 {
                                rng.next();
                            }
                            let text = program(&mut rng);
                            let outcome = compare(i, &text, dir, bin, names);
                            (i, text, outcome)
                        })
                        .collect()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let mut results: Vec<_> = results.into_iter().flatten().collect();
    results.sort_by_key(|r| r.0);

    let ops: usize = results.iter().map(|r| r.1.lines().count()).sum();
    let mut report = String::new();
    let (mut agree, mut latitude, mut suspect, mut errors, mut failed) = (0, 0, 0, 0, 0);
    let mut border = 0;
    let mut spreads: Vec<Diff> = Vec::new();
    for (i, text, outcome) in &results {
        match outcome {
            Outcome::Agree(Some(s)) | Outcome::Image { spread: s, .. } => spreads.push(*s),
            _ => {}
        }
        let line = match outcome {
            Outcome::Agree(_) => {
                agree += 1;
                continue;
            }
            Outcome::MesaStripsBorder { diff, stripped } => {
                border += 1;
                format!(
                    "program {i}: image, Mesa strips texture borders: softgl vs llvmpipe {diff}; \
                     with the border stripped {stripped}"
                )
            }
            Outcome::Failed(e) => {
                failed += 1;
                format!("program {i}: FAILED to run: {e}")
            }
            Outcome::Errors(e) => {
                errors += 1;
                format!("program {i}: ERROR SEQUENCE differs: {e}")
            }
            Outcome::Image { diff, spread } => {
                // Latitude only when softpipe is at least as far from llvmpipe.
                if disagrees(spread) && spread.psnr <= diff.psnr {
                    latitude += 1;
                    format!(
                        "program {i}: image, latitude (llvmpipe vs softpipe {spread}): softgl vs llvmpipe {diff}"
                    )
                } else {
                    suspect += 1;
                    format!(
                        "program {i}: image, SOFTGL SUSPECT (llvmpipe vs softpipe {spread}): softgl vs llvmpipe {diff}"
                    )
                }
            }
        };
        let script = dir.join(format!("finding_{i}.txt"));
        fs::write(&script, text).unwrap();
        writeln!(report, "{line}\n  script: {}", script.display()).unwrap();
    }
    fs::write(dir.join("findings.txt"), &report).unwrap();
    eprint!("{report}");
    eprintln!(
        "differential: {} programs, {ops} ops, seed {seed}, {:.1} s; agree {agree}, \
         image latitude {latitude}, Mesa strips the texture border {border}, image \
         softgl-suspect {suspect}, error sequences differ {errors}, failed {failed} \
         (max/over2%/over8%/PSNR thresholds: PSNR < {MIN_PSNR} dB or over2 > {MAX_OVER2}%)",
        results.len(),
        started.elapsed().as_secs_f64()
    );
    if spread_wanted() {
        let beyond = spreads.iter().filter(|d| disagrees(d)).count();
        let differ = spreads.iter().filter(|d| d.max > 0).count();
        let worst_over2 = spreads.iter().map(|d| d.over2).fold(0.0, f64::max);
        let worst_psnr = spreads.iter().map(|d| d.psnr).fold(f64::INFINITY, f64::min);
        eprintln!(
            "llvmpipe vs softpipe on {} programs: {differ} differ at all, {beyond} beyond \
             the thresholds; worst over2 {worst_over2:.3}%, worst PSNR {worst_psnr:.2} dB",
            spreads.len()
        );
    }
    assert_eq!(failed, 0, "a program failed to run");
    assert_eq!(errors, 0, "glGetError sequences differ from Mesa's");
    assert_eq!(suspect, 0, "images differ where Mesa's own drivers agree");
}

enum Outcome {
    /// With the llvmpipe-vs-softpipe spread when SOFTGL_DIFF_SPREAD=1 asked for it.
    Agree(Option<Diff>),
    Failed(String),
    Errors(String),
    Image {
        diff: Diff,
        spread: Diff,
    },
    /// softgl disagrees, but agrees once its bordered textures are uploaded without
    /// their border, as Mesa's gallium drivers store them (StripTextureBorder, see
    /// c_tests/differential_findings.md): Mesa's deviation from the spec.
    MesaStripsBorder {
        diff: Diff,
        stripped: Diff,
    },
}

fn compare(i: usize, text: &str, dir: &Path, bin: &Path, names: &Path) -> Outcome {
    let script = dir.join(format!("p{i}.txt"));
    fs::write(&script, text).unwrap();
    let ppm = |tag: &str| dir.join(format!("p{i}_{tag}.ppm"));
    let soft = play(bin, &script, &ppm("softgl"), &[("LD_LIBRARY_PATH", names)]);
    let mesa = play(
        bin,
        &script,
        &ppm("llvmpipe"),
        &[("GALLIUM_DRIVER", Path::new("llvmpipe"))],
    );
    let (soft, mesa) = match (soft, mesa) {
        (Ok(s), Ok(m)) => (s, m),
        (Err(e), _) => return Outcome::Failed(format!("softgl: {e}")),
        (_, Err(e)) => return Outcome::Failed(format!("llvmpipe: {e}")),
    };
    if soft.errors != mesa.errors {
        Outcome::Errors(first_error_difference(&soft.errors, &mesa.errors))
    } else {
        let diff = Diff::between(&soft.img, &mesa.img).unwrap();
        if disagrees(&diff) && text.contains("texborder") {
            let stripped = play(
                bin,
                &script,
                &ppm("softgl_stripped"),
                &[
                    ("LD_LIBRARY_PATH", names),
                    ("DIFF_STRIP_BORDER", Path::new("1")),
                ],
            );
            match stripped {
                Ok(st) => {
                    let stripped = Diff::between(&st.img, &mesa.img).unwrap();
                    if !disagrees(&stripped) {
                        return Outcome::MesaStripsBorder { diff, stripped };
                    }
                }
                Err(e) => return Outcome::Failed(format!("softgl, border stripped: {e}")),
            }
        }
        if !disagrees(&diff) && !spread_wanted() {
            Outcome::Agree(None)
        } else {
            match play(
                bin,
                &script,
                &ppm("softpipe"),
                &[("GALLIUM_DRIVER", Path::new("softpipe"))],
            ) {
                Ok(sp) => {
                    let spread = Diff::between(&sp.img, &mesa.img).unwrap();
                    if disagrees(&diff) {
                        Outcome::Image { diff, spread }
                    } else {
                        Outcome::Agree(Some(spread))
                    }
                }
                Err(e) => Outcome::Failed(format!("softpipe: {e}")),
            }
        }
    }
}

/// SOFTGL_DIFF_SPREAD=1 replays every program on softpipe, to measure how far Mesa's
/// two drivers are apart on these scripts (what the thresholds rest on).
fn spread_wanted() -> bool {
    std::env::var_os("SOFTGL_DIFF_SPREAD").is_some_and(|v| v == "1")
}
