//! `softgl bench --programs`: real programs as the benchmark. Debian's own GL games and
//! demos, installed with apt-get, each started under an Xvfb of its own, once on Mesa
//! llvmpipe and once on softgl in the same run, for a fixed time; frames per second from
//! the program's own counter where it prints one (glxgears) and otherwise from the swaps
//! it made: softgl's `SOFTGL_HUD=fps` lines on one side, Mesa's `GALLIUM_HUD=fps` (not
//! drawn, dumped to a file once a second) on the other. The steady rate is the median
//! of the one-second rates after a warm-up. One screenshot of each run (`import` under
//! the Xvfb); `--profile` records `perf` on each program that is slower on softgl and
//! keeps the top symbols. Writes `programs.md` (the table), `programs.png` (the chart)
//! and `programs/NAME.{llvmpipe,softgl}.png` into the output folder.
//!
//! softgl is reached as `softgl run` reaches it: a folder of its names first on
//! `LD_LIBRARY_PATH` and its `libGL.so.1` preloaded; each run checks its process's
//! memory map for the library it was meant to use. It is a benchmark, never a test.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// Where a program's frames per second come from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Counter {
    /// glxgears' own "N frames in T seconds = F FPS" lines.
    Glxgears,
    /// The swaps it made: SOFTGL_HUD / GALLIUM_HUD.
    Swaps,
}

pub struct Program {
    pub name: &'static str,
    pub package: &'static str,
    pub argv: &'static [&'static str],
    pub counter: Counter,
    /// Creates its context through libEGL (the xscreensaver-gl hacks).
    pub egl: bool,
    /// What is measured: gameplay, a demo, the menu.
    pub what: &'static str,
}

/// The programs, in the table's order. The xscreensaver hacks get `-delay 0`: their
/// default pause between frames would cap both drivers at the same rate.
pub const PROGRAMS: &[Program] = &[
    Program {
        name: "glxgears",
        package: "mesa-utils",
        argv: &["glxgears"],
        counter: Counter::Glxgears,
        egl: false,
        what: "300x300 window, its own fps count",
    },
    Program {
        name: "glxgears-fullscreen",
        package: "mesa-utils",
        argv: &["glxgears", "-fullscreen"],
        counter: Counter::Glxgears,
        egl: false,
        what: "1024x768, its own fps count",
    },
    Program {
        name: "armagetronad",
        package: "armagetronad",
        argv: &["/usr/games/armagetronad"],
        counter: Counter::Swaps,
        egl: false,
        what: "first-start language menu over the grid (no autoplay option)",
    },
    Program {
        name: "neverball",
        package: "neverball",
        argv: &["/usr/games/neverball", "-l", "map-easy/coins.sol"],
        counter: Counter::Swaps,
        egl: false,
        what: "a level loaded with -l, behind its intro panel",
    },
    Program {
        name: "chromium-bsu",
        package: "chromium-bsu",
        argv: &["/usr/games/chromium-bsu", "-w", "-na", "-v", "2"],
        counter: Counter::Swaps,
        egl: false,
        what: "main menu, 800x600 window (no demo option)",
    },
    Program {
        name: "extremetuxracer",
        package: "extremetuxracer",
        argv: &["/usr/games/etr"],
        counter: Counter::Swaps,
        egl: false,
        what: "player-selection screen (no demo option)",
    },
    Program {
        name: "endgame",
        package: "xscreensaver-gl",
        argv: &["/usr/libexec/xscreensaver/endgame", "-delay", "0"],
        counter: Counter::Swaps,
        egl: true,
        what: "chess with reflections",
    },
    Program {
        name: "glblur",
        package: "xscreensaver-gl",
        argv: &["/usr/libexec/xscreensaver/glblur", "-delay", "0"],
        counter: Counter::Swaps,
        egl: true,
        what: "luminance texture, blended full-window quads",
    },
    Program {
        name: "queens",
        package: "xscreensaver-gl",
        argv: &["/usr/libexec/xscreensaver/queens", "-delay", "0"],
        counter: Counter::Swaps,
        egl: true,
        what: "chess board, reflections",
    },
    Program {
        name: "gears",
        package: "xscreensaver-gl",
        argv: &["/usr/libexec/xscreensaver/gears", "-delay", "0"],
        counter: Counter::Swaps,
        egl: true,
        what: "lit gears",
    },
    Program {
        name: "moebiusgears",
        package: "xscreensaver-gl",
        argv: &["/usr/libexec/xscreensaver/moebiusgears", "-delay", "0"],
        counter: Counter::Swaps,
        egl: true,
        what: "lit gears on a Moebius strip",
    },
    Program {
        name: "pipes",
        package: "xscreensaver-gl",
        argv: &["/usr/libexec/xscreensaver/pipes", "-delay", "0"],
        counter: Counter::Swaps,
        egl: true,
        what: "lit pipes, display lists",
    },
    Program {
        name: "superquadrics",
        package: "xscreensaver-gl",
        argv: &["/usr/libexec/xscreensaver/superquadrics", "-delay", "0"],
        counter: Counter::Swaps,
        egl: true,
        what: "lit morphing solids",
    },
];

/// What `softgl bench --programs` was asked to do.
#[derive(Debug, PartialEq)]
pub struct Options {
    pub seconds: u64,
    pub only: Option<String>,
    pub out: PathBuf,
    pub install: bool,
    pub profile: bool,
}

pub const USAGE: &str = "usage: softgl bench --programs [--seconds N] [--only NAMES] [--out DIR] [--no-install] [--profile]
Runs Debian GL programs (apt-get installs their packages unless --no-install) under an
Xvfb -noreset of their own, each for N seconds (default 20) on Mesa llvmpipe and on softgl, and
writes DIR/programs.md, DIR/programs.png and a screenshot of each run (default DIR:
target/programs). --only takes comma-separated program names; --profile records perf
on each program slower on softgl and adds its top symbols to the table.";

pub fn parse(args: &[String]) -> Result<Options, String> {
    let mut o = Options {
        seconds: 20,
        only: None,
        out: PathBuf::from("target/programs"),
        install: true,
        profile: false,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().cloned().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--programs" => {}
            "--seconds" => {
                o.seconds = value()?
                    .parse()
                    .ok()
                    .filter(|&n| n >= 4)
                    .ok_or("--seconds takes a count of at least 4")?
            }
            "--only" => o.only = Some(value()?),
            "--out" => o.out = PathBuf::from(value()?),
            "--no-install" => o.install = false,
            "--profile" => o.profile = true,
            other => return Err(format!("unknown option {other:?}\n{USAGE}")),
        }
    }
    Ok(o)
}

// ---- reading frame rates ----

/// glxgears' rates: "1234 frames in 5.0 seconds = 246.800 FPS".
pub fn parse_glxgears(text: &str) -> Vec<f64> {
    text.lines()
        .filter(|l| l.contains(" frames in ") && l.trim_end().ends_with("FPS"))
        .filter_map(|l| l.split('=').nth(1)?.split_whitespace().next()?.parse().ok())
        .collect()
}

/// SOFTGL_HUD's one-second lines as (seconds since the first frame, fps):
/// "softgl hud: 3.00 s: 61 frames, 60.8 fps, frame 16.42 ms median (…)". The program's
/// own output may share the line before the HUD's text (stderr is unbuffered).
pub fn parse_hud(text: &str) -> Vec<(f64, f64)> {
    text.lines()
        .filter_map(|l| {
            let rest = &l[l.find("softgl hud: ")? + "softgl hud: ".len()..];
            let (t, rest) = rest.split_once(" s: ")?;
            let fps = rest.split(", ").find_map(|p| p.strip_suffix(" fps"))?;
            Some((t.parse().ok()?, fps.parse().ok()?))
        })
        .collect()
}

/// GALLIUM_HUD_DUMP_DIR's `fps` file: one rate a line.
pub fn parse_gallium_dump(text: &str) -> Vec<f64> {
    text.lines().filter_map(|l| l.trim().parse().ok()).collect()
}

fn median(v: &[f64]) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    Some(if n % 2 == 1 {
        s[n / 2]
    } else {
        (s[n / 2 - 1] + s[n / 2]) / 2.0
    })
}

/// The steady rate: the median of the rates after the first `skip` of them (all of
/// them when fewer remain).
pub fn steady(rates: &[f64], skip: usize) -> Option<f64> {
    median(rates.get(skip..).filter(|r| !r.is_empty()).unwrap_or(rates))
}

// ---- running ----

#[derive(Clone, Copy, PartialEq, Debug)]
enum Driver {
    Llvmpipe,
    Softgl,
}

impl Driver {
    fn label(self) -> &'static str {
        match self {
            Driver::Llvmpipe => "llvmpipe",
            Driver::Softgl => "softgl",
        }
    }
}

/// An Xvfb of its own; ready once it has written its display number (`-displayfd`).
struct Xvfb {
    child: Child,
    display: String,
}

impl Xvfb {
    fn start() -> Result<Xvfb, String> {
        let mut child = Command::new("Xvfb")
            .args(["-displayfd", "1", "-noreset", "-nolisten", "tcp"])
            .args(["-screen", "0", "1024x768x24"])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| format!("Xvfb: {e} (apt-get install xvfb)"))?;
        let mut line = String::new();
        let out = child.stdout.take().ok_or("Xvfb: no stdout")?;
        BufReader::new(out)
            .read_line(&mut line)
            .map_err(|e| format!("Xvfb: {e}"))?;
        let n = line.trim();
        if n.is_empty() || !n.bytes().all(|b| b.is_ascii_digit()) {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("Xvfb did not start ({line:?})"));
        }
        Ok(Xvfb {
            child,
            display: format!(":{n}"),
        })
    }
}

/// SIGTERM, then SIGKILL if it has not ended after 3 s.
fn stop(child: &mut Child) {
    let _ = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status();
    let t = Instant::now();
    while matches!(child.try_wait(), Ok(None)) && t.elapsed() < Duration::from_secs(3) {
        std::thread::sleep(Duration::from_millis(50));
    }
    let _ = child.kill();
    let _ = child.wait();
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        stop(&mut self.child);
    }
}

/// One program on one driver.
#[derive(Default, Clone)]
pub struct Measured {
    pub fps: Option<f64>,
    /// The one-second (glxgears: five-second) rates read.
    pub rates: usize,
    /// Why there is no figure, or what went wrong.
    pub note: String,
    pub shot: Option<PathBuf>,
    pub loaded: bool,
}

/// The top symbols of a perf profile (self time), as "12.3% symbol" lines.
fn perf_top(data: &Path, n: usize) -> Vec<String> {
    let out = Command::new("perf")
        .args(["report", "--no-children", "--stdio", "--percent-limit", "1"])
        .args(["--sort", "symbol", "-g", "none", "-i"])
        .arg(data)
        .stderr(Stdio::null())
        .output();
    let Ok(out) = out else { return Vec::new() };
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter(|l| !l.starts_with('#') && l.contains('%'))
        .filter_map(|l| {
            let mut w = l.split_whitespace();
            let pct = w.next()?;
            // User space only ([.]); the kernel's share is the machine's, not softgl's.
            if w.next()? != "[.]" {
                return None;
            }
            let sym: Vec<&str> = w.take_while(|t| *t != "-").collect();
            Some(format!("{pct} {}", short_symbol(&sym.join(" "))))
        })
        .take(n)
        .collect()
}

/// A demangled Rust symbol without its crate prefix and generic arguments, a
/// qualified-path segment by its type: `softgl::raster::program::<impl
/// softgl::raster::program::Program>::shade::<true>` → `raster::program::Program::shade`.
pub fn short_symbol(sym: &str) -> String {
    let mut out = String::new();
    let mut rest = sym;
    while let Some(i) = rest.find('<') {
        out.push_str(&rest[..i]);
        // The matching '>'.
        let mut depth = 0;
        let mut end = rest.len();
        for (j, ch) in rest[i..].char_indices() {
            match ch {
                '<' => depth += 1,
                '>' => {
                    depth -= 1;
                    if depth == 0 {
                        end = i + j;
                        break;
                    }
                }
                _ => {}
            }
        }
        let inner = &rest[(i + 1).min(end)..end];
        let inner = inner.strip_prefix("impl ").unwrap_or(inner);
        let qualified = inner.contains(" as ") || rest[i..end].starts_with("<impl ");
        if qualified {
            let ty = inner.split(" as ").next().unwrap_or(inner);
            let ty = ty.split('<').next().unwrap_or(ty);
            // The type's full path stands for the module path before it.
            out = ty.to_string();
        } else if out.ends_with("::") {
            // A turbofish: `fused::<3>` → `fused`.
            out.truncate(out.len() - 2);
        }
        rest = rest.get(end + 1..).unwrap_or("");
    }
    out.push_str(rest);
    let out = out.replace("::::", "::");
    out.strip_prefix("softgl::").unwrap_or(&out).to_string()
}

struct RunSetup<'a> {
    program: &'a Program,
    driver: Driver,
    seconds: u64,
    names: &'a Path,
    dir: &'a Path,
    profile: bool,
}

/// Run one program for `seconds`; what it measured, and (with `profile`) its top symbols.
fn run_one(s: &RunSetup) -> (Measured, Vec<String>) {
    let mut m = Measured::default();
    let x = match Xvfb::start() {
        Ok(x) => x,
        Err(e) => {
            m.note = e;
            return (m, Vec::new());
        }
    };
    let tag = format!("{}.{}", s.program.name, s.driver.label());
    let home = s.dir.join(format!("home.{tag}"));
    let _ = std::fs::remove_dir_all(&home);
    let _ = std::fs::create_dir_all(&home);
    let hud_dir = s.dir.join(format!("hud.{tag}"));
    let _ = std::fs::remove_dir_all(&hud_dir);
    let _ = std::fs::create_dir_all(&hud_dir);
    let (out_path, err_path) = (
        s.dir.join(format!("{tag}.out")),
        s.dir.join(format!("{tag}.err")),
    );
    let mut c = Command::new(s.program.argv[0]);
    c.args(&s.program.argv[1..])
        .env("DISPLAY", &x.display)
        // A fresh home: every run starts from the program's default settings.
        .env("HOME", &home)
        .env("SDL_AUDIODRIVER", "dummy")
        .env("AUDIODEV", "null")
        .env_remove("LD_PRELOAD")
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("SOFTGL_FRAMES")
        .env_remove("SOFTGL_DUMP_DIR");
    match s.driver {
        Driver::Llvmpipe => {
            c.env("LIBGL_ALWAYS_SOFTWARE", "1")
                .env("GALLIUM_DRIVER", "llvmpipe")
                .env("GALLIUM_HUD", "fps")
                .env("GALLIUM_HUD_VISIBLE", "false")
                .env("GALLIUM_HUD_PERIOD", "1")
                .env("GALLIUM_HUD_DUMP_DIR", &hud_dir);
        }
        Driver::Softgl => {
            c.env("LD_LIBRARY_PATH", s.names)
                .env("LD_PRELOAD", s.names.join("libGL.so.1"))
                .env("SOFTGL_HUD", "fps");
        }
    }
    let (Ok(out), Ok(err)) = (
        std::fs::File::create(&out_path),
        std::fs::File::create(&err_path),
    ) else {
        m.note = "cannot write its output".into();
        return (m, Vec::new());
    };
    let mut child = match c.stdout(out).stderr(err).spawn() {
        Ok(ch) => ch,
        Err(e) => {
            m.note = format!("does not start: {e}");
            return (m, Vec::new());
        }
    };
    let pid = child.id();
    let start = Instant::now();
    let total = Duration::from_secs(s.seconds);
    let warm = Duration::from_secs(s.seconds / 4);
    let mut perf: Option<(Child, PathBuf)> = None;
    let mut shot_taken = false;
    let mut exited = None;
    while start.elapsed() < total {
        if let Ok(Some(st)) = child.try_wait() {
            exited = Some(st);
            break;
        }
        if s.profile && perf.is_none() && start.elapsed() >= warm {
            let data = s.dir.join(format!("perf.{tag}.data"));
            let secs = (s.seconds - s.seconds / 4 - 2).max(2);
            perf = Command::new("perf")
                .args(["record", "-F", "499", "-g", "-o"])
                .arg(&data)
                .args(["-p", &pid.to_string(), "--", "sleep", &secs.to_string()])
                .stdout(Stdio::null())
                .stderr(Stdio::null())
                .spawn()
                .ok()
                .map(|p| (p, data));
        }
        if !shot_taken && start.elapsed() + Duration::from_secs(2) >= total {
            shot_taken = true;
            // The library the process really uses, from its memory map.
            let maps = std::fs::read_to_string(format!("/proc/{pid}/maps")).unwrap_or_default();
            m.loaded = match s.driver {
                Driver::Softgl => maps.contains("libsoftgl"),
                Driver::Llvmpipe => maps.contains("swrast_dri") || maps.contains("libgallium"),
            };
            let png = s.dir.join(format!("{tag}.png"));
            let ok = Command::new("import")
                .args(["-display", &x.display, "-window", "root", "-resize", "50%"])
                // A palette keeps the committed screenshots small.
                .args(["-colors", "256"])
                .arg(&png)
                .stdout(Stdio::null())
                .stderr(Stdio::null())
                .status()
                .is_ok_and(|st| st.success());
            if ok {
                m.shot = Some(png);
            }
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    if exited.is_none() {
        stop(&mut child);
    }
    let mut top = Vec::new();
    if let Some((mut p, data)) = perf {
        let _ = p.wait();
        top = perf_top(&data, 8);
    }
    drop(x);
    let err = std::fs::read_to_string(&err_path).unwrap_or_default();
    let out = std::fs::read_to_string(&out_path).unwrap_or_default();
    let rates: Vec<f64> = match (s.program.counter, s.driver) {
        (Counter::Glxgears, _) => parse_glxgears(&out),
        (Counter::Swaps, Driver::Softgl) => parse_hud(&err).into_iter().map(|r| r.1).collect(),
        (Counter::Swaps, Driver::Llvmpipe) => {
            parse_gallium_dump(&std::fs::read_to_string(hud_dir.join("fps")).unwrap_or_default())
        }
    };
    m.rates = rates.len();
    let skip = match s.program.counter {
        Counter::Glxgears => 1,
        Counter::Swaps => (s.seconds / 4) as usize,
    };
    m.fps = steady(&rates, skip);
    if let Some(st) = exited {
        m.note = format!("exited early ({st})");
        if let Some(l) = err.lines().rev().find(|l| !l.trim().is_empty()) {
            m.note.push_str(&format!(": {}", l.trim()));
        }
    } else if m.fps.is_none() {
        m.note = "no frames counted".into();
    }
    let _ = std::fs::remove_dir_all(&home);
    (m, top)
}

// ---- the report ----

pub struct Row {
    pub program: &'static Program,
    pub llvmpipe: Measured,
    pub softgl: Measured,
    pub profile: Vec<String>,
}

impl Row {
    pub fn ratio(&self) -> Option<f64> {
        Some(self.softgl.fps? / self.llvmpipe.fps?)
    }
}

fn cell(m: &Measured) -> String {
    match m.fps {
        Some(f) if m.note.is_empty() => format!("{f:.1}"),
        Some(f) => format!("{f:.1} ({})", m.note),
        None => m.note.clone(),
    }
}

pub fn table(rows: &[Row], seconds: u64) -> String {
    let mut o = format!(
        "# Real programs: frames per second, softgl beside Mesa llvmpipe\n\n\
         `softgl bench --programs --seconds {seconds}`: each program under an Xvfb of its own \
         (1024x768x24, -noreset), {seconds} s on llvmpipe then {seconds} s on softgl; the steady \
         rate is the median of the one-second rates after the first quarter of the run \
         (glxgears: of its own five-second counts after the first). Swaps are counted by \
         GALLIUM_HUD=fps (not drawn) and SOFTGL_HUD=fps. Single runs on a shared machine: \
         ratios under about 1.5x are within noise.\n\n\
         | program (Debian package) | measured | llvmpipe fps | softgl fps | softgl / llvmpipe | profile of softgl (self time) |\n\
         |---|---|---:|---:|---:|---|\n"
    );
    for r in rows {
        let ratio = r.ratio().map_or(String::new(), |q| format!("{q:.2}"));
        o.push_str(&format!(
            "| {} ({}) | {} | {} | {} | {} | {} |\n",
            r.program.name,
            r.program.package,
            r.program.what,
            cell(&r.llvmpipe),
            cell(&r.softgl),
            ratio,
            r.profile.join("; ")
        ));
    }
    let ratios: Vec<f64> = rows.iter().filter_map(Row::ratio).collect();
    if let Some(m) = median(&ratios) {
        o.push_str(&format!(
            "\nMedian softgl / llvmpipe over the {} programs measured on both: **{m:.2}**.\n",
            ratios.len()
        ));
    }
    o.push_str("\nScreenshots (half size), llvmpipe then softgl:\n\n");
    for r in rows {
        for m in [&r.llvmpipe, &r.softgl] {
            if let Some(p) = &m.shot {
                let f = p.file_name().unwrap_or_default().to_string_lossy();
                o.push_str(&format!("![{f}](programs/{f}) "));
            }
        }
        o.push('\n');
    }
    o
}

/// Bars of frames per second, llvmpipe (blue) beside softgl (red), one pair a program.
pub fn chart(rows: &[Row]) -> super::bench::Canvas {
    let (label_w, bar_w, row_h) = (150i64, 560i64, 26i64);
    let top = 40i64;
    let h = top + row_h * rows.len() as i64 + 20;
    let mut c = super::bench::Canvas::new((label_w + bar_w + 90) as u32, h as u32);
    c.text(
        8,
        6,
        "FRAMES PER SECOND: LLVMPIPE (BLUE) AND SOFTGL (RED)",
        [0, 0, 0],
    );
    c.text(8, 20, "SCALE: EACH PROGRAM TO ITS FASTER RUN", [90, 90, 90]);
    let (blue, red) = ([30, 90, 220], [220, 40, 40]);
    for (i, r) in rows.iter().enumerate() {
        let y = top + row_h * i as i64;
        c.text(8, y + 7, r.program.name, [0, 0, 0]);
        let max = r
            .llvmpipe
            .fps
            .unwrap_or(0.0)
            .max(r.softgl.fps.unwrap_or(0.0));
        for (k, (m, col)) in [(&r.llvmpipe, blue), (&r.softgl, red)].iter().enumerate() {
            let by = y + 2 + 11 * k as i64;
            match m.fps {
                Some(f) if max > 0.0 => {
                    let w = ((f / max) * bar_w as f64).round().max(1.0) as i64;
                    c.rect(label_w, by, w, 9, *col);
                    c.text(label_w + w + 4, by + 1, &format!("{f:.1}"), [0, 0, 0]);
                }
                _ => {
                    let why = if m.note.contains("EGL") {
                        "NEEDS EGL"
                    } else {
                        "NO FIGURE"
                    };
                    c.text(label_w, by + 1, why, [120, 120, 120]);
                }
            }
        }
    }
    c
}

fn install(packages: &[&str]) -> Result<(), String> {
    let st = Command::new("apt-get")
        .args([
            "install",
            "-y",
            "--no-install-recommends",
            "-o",
            "DPkg::Lock::Timeout=600",
        ])
        .args(["xvfb", "imagemagick"])
        .args(packages)
        .env("DEBIAN_FRONTEND", "noninteractive")
        .stdout(Stdio::null())
        .status()
        .map_err(|e| format!("apt-get: {e}"))?;
    if st.success() {
        Ok(())
    } else {
        Err(format!("apt-get install failed ({st}); try --no-install"))
    }
}

pub fn main(args: &[String], lib: &Path) -> Result<(), String> {
    if args.iter().any(|a| a == "-h" || a == "--help") {
        println!("{USAGE}");
        return Ok(());
    }
    let o = parse(args)?;
    let chosen: Vec<&'static Program> = PROGRAMS
        .iter()
        .filter(|p| {
            o.only
                .as_deref()
                .is_none_or(|only| only.split(',').any(|n| n == p.name))
        })
        .collect();
    if chosen.is_empty() {
        return Err("--only names no program".into());
    }
    if o.install {
        let mut pk: Vec<&str> = chosen.iter().map(|p| p.package).collect();
        pk.sort();
        pk.dedup();
        install(&pk)?;
    }
    let shots = o.out.join("programs");
    std::fs::create_dir_all(&shots).map_err(|e| format!("{}: {e}", shots.display()))?;
    let work = std::env::temp_dir().join(format!("softgl-programs-{}", std::process::id()));
    let names = work.join("names");
    super::lecture::make_names(lib, &names)?;
    let softgl_egl = super::lecture::LIBRARY_NAMES.contains(&"libEGL.so.1");
    let mut rows = Vec::new();
    for p in chosen {
        let setup = |driver, profile| RunSetup {
            program: p,
            driver,
            seconds: o.seconds,
            names: &names,
            dir: &work,
            profile,
        };
        if !Path::new(p.argv[0]).exists() && !Path::new(&format!("/usr/bin/{}", p.argv[0])).exists()
        {
            let m = Measured {
                note: format!("not installed ({})", p.package),
                ..Default::default()
            };
            rows.push(Row {
                program: p,
                llvmpipe: m.clone(),
                softgl: m,
                profile: Vec::new(),
            });
            continue;
        }
        eprintln!("{}: llvmpipe, {} s", p.name, o.seconds);
        let (llvmpipe, _) = run_one(&setup(Driver::Llvmpipe, false));
        let (softgl, mut profile) = if p.egl && !softgl_egl {
            (
                Measured {
                    note: "needs EGL".into(),
                    ..Default::default()
                },
                Vec::new(),
            )
        } else {
            eprintln!("{}: softgl, {} s", p.name, o.seconds);
            run_one(&setup(Driver::Softgl, false))
        };
        if !llvmpipe.loaded && llvmpipe.note.is_empty() {
            eprintln!("{}: llvmpipe was not in the process's memory map", p.name);
        }
        if softgl.fps.is_some() && !softgl.loaded {
            eprintln!("{}: softgl was not in the process's memory map", p.name);
        }
        let slower = matches!((softgl.fps, llvmpipe.fps), (Some(s), Some(l)) if s < l);
        if o.profile && slower {
            eprintln!("{}: softgl under perf, {} s", p.name, o.seconds);
            profile = run_one(&setup(Driver::Softgl, true)).1;
        }
        // Screenshots into the output folder.
        let keep = |m: &mut Measured| {
            if let Some(src) = m.shot.take() {
                let dst = shots.join(src.file_name().unwrap_or_default());
                if std::fs::copy(&src, &dst).is_ok() {
                    m.shot = Some(dst);
                }
            }
        };
        let (mut llvmpipe, mut softgl) = (llvmpipe, softgl);
        keep(&mut llvmpipe);
        keep(&mut softgl);
        eprintln!(
            "{}: llvmpipe {} fps, softgl {} fps",
            p.name,
            cell(&llvmpipe),
            cell(&softgl)
        );
        rows.push(Row {
            program: p,
            llvmpipe,
            softgl,
            profile,
        });
    }
    let md = o.out.join("programs.md");
    std::fs::write(&md, table(&rows, o.seconds)).map_err(|e| format!("{}: {e}", md.display()))?;
    chart(&rows).save_png(&o.out.join("programs.png"))?;
    print!("{}", table(&rows, o.seconds));
    if o.profile {
        // The profiles stay for `perf report -i`.
        eprintln!(
            "perf data and the programs' output kept in {}",
            work.display()
        );
    } else {
        let _ = std::fs::remove_dir_all(&work);
    }
    Ok(())
}
