//! Differential fuzzing against Mesa: random traces (one GL or GLU call a line,
//! [`generate`]) are replayed by `c_tests/diff_player.c`, a program compiled against
//! Mesa's OSMesa and GLU, once plainly (llvmpipe) and once with softgl's names first on
//! `LD_LIBRARY_PATH`. Each call's glGetError, return value and written data (the state
//! queries) must match, and the images must be within [`MIN_PSNR`] / [`MAX_OVER2`].
//!
//! A difference is then classified ([`classify`]):
//! - a **known Mesa deviation** when the trace has one of the triggers of
//!   `c_tests/mesa_deviations.txt` and replaying it with that deviation's workaround
//!   (`DIFF_NEUTRAL`, in the player) makes the two agree;
//! - **latitude** when it is an image difference, Mesa's softpipe differs from llvmpipe
//!   beyond the same thresholds, and it is at least as far from llvmpipe as softgl is
//!   (to 1 dB) or softgl draws what softpipe draws (the spec's room: edges, LOD
//!   selection, line ends);
//! - **Mesa's drivers disagree** when softpipe answers a query or error as softgl does;
//! - **Mesa failed** when llvmpipe crashed or hung and softgl did not;
//! - else **unexplained**: a softgl suspect, which [`reduce`] shrinks while keeping the
//!   same difference.

pub mod generate;

use crate::tools::images::{Diff, Img};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

pub use generate::{Mode, trace};

/// Images disagree when PSNR drops below this...
pub const MIN_PSNR: f64 = 30.0;
/// ...or more than this share (percent) of pixels differ by more than 2.
pub const MAX_OVER2: f64 = 5.0;
/// A player run that takes longer is a hang.
const TIMEOUT: Duration = Duration::from_secs(20);

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Driver {
    Llvmpipe,
    Softpipe,
    Softgl,
}

/// A known Mesa deviation (a line of c_tests/mesa_deviations.txt).
#[derive(Clone, Debug)]
pub struct Deviation {
    pub id: String,
    /// Triggers, any of which in a trace may set it off: each a set of line
    /// prefixes joined by `&` that must all begin lines of the trace.
    pub triggers: Vec<String>,
    pub spec: String,
    pub what: String,
}

impl Deviation {
    /// Whether some trigger's every `&`-joined part is in `trace`: a prefix that
    /// begins a line, or `~text` that a line contains.
    pub fn triggered_by(&self, trace: &str) -> bool {
        self.triggers.iter().any(|t| {
            t.split('&')
                .map(str::trim)
                .all(|p| match p.strip_prefix('~') {
                    Some(inner) => trace.lines().any(|l| l.contains(inner)),
                    None => trace.lines().any(|l| l.starts_with(p)),
                })
        })
    }
}

/// Reads c_tests/mesa_deviations.txt: `id | trigger; trigger | spec section | what`.
pub fn read_deviations(path: &Path) -> Result<Vec<Deviation>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut out = Vec::new();
    for (i, l) in text.lines().enumerate() {
        let l = l.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let f: Vec<&str> = l.split('|').map(str::trim).collect();
        if f.len() != 4 {
            return Err(format!("{}:{}: expected 4 fields", path.display(), i + 1));
        }
        out.push(Deviation {
            id: f[0].into(),
            triggers: f[1].split(';').map(|t| t.trim().to_string()).collect(),
            spec: f[2].into(),
            what: f[3].into(),
        });
    }
    Ok(out)
}

/// What one replay printed and drew.
#[derive(Clone)]
pub struct Played {
    /// A line per call: `LINE NAME [ret V] [out V...] err 0xE`.
    pub lines: Vec<String>,
    pub img: Img,
}

/// The player, its names folder and where traces go.
pub struct Harness {
    pub player: PathBuf,
    pub names: PathBuf,
    pub dir: PathBuf,
    pub deviations: Vec<Deviation>,
}

impl Harness {
    /// Build the player against Mesa (`cc`, libOSMesa, libGLU) into `dir` and make a
    /// folder of softgl's names there. Err when Mesa or a compiler is missing.
    pub fn new(repo: &Path, lib: &Path, dir: &Path) -> Result<Harness, String> {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let player = dir.join("diff_player");
        let o = Command::new("cc")
            .args(["-O1", "-o"])
            .arg(&player)
            .arg(repo.join("c_tests/diff_player.c"))
            .args(["-lOSMesa", "-lGLU", "-lm"])
            .output()
            .map_err(|e| format!("cc: {e}"))?;
        if !o.status.success() {
            return Err(format!(
                "cannot build diff_player against Mesa's OSMesa and GLU (libosmesa6-dev, libglu1-mesa-dev?): {}",
                String::from_utf8_lossy(&o.stderr).trim()
            ));
        }
        let names = dir.join("names");
        crate::tools::lecture::make_names(lib, &names)?;
        let deviations = read_deviations(&repo.join("c_tests/mesa_deviations.txt"))?;
        Ok(Harness {
            player,
            names,
            dir: dir.to_path_buf(),
            deviations,
        })
    }

    /// Replay `trace` (a file) on `driver` with the workarounds `neutral`.
    pub fn play(&self, trace: &Path, driver: Driver, neutral: &[&str]) -> Result<Played, String> {
        let ppm = trace.with_extension(format!("{driver:?}.ppm"));
        let _ = std::fs::remove_file(&ppm);
        let log = trace.with_extension(format!("{driver:?}.out"));
        let mut cmd = Command::new(&self.player);
        cmd.arg(trace)
            .arg(&ppm)
            .stdin(Stdio::null())
            .stdout(std::fs::File::create(&log).map_err(|e| e.to_string())?)
            .stderr(Stdio::piped());
        for v in [
            "LD_PRELOAD",
            "LD_LIBRARY_PATH",
            "GALLIUM_DRIVER",
            "DIFF_NEUTRAL",
        ] {
            cmd.env_remove(v);
        }
        match driver {
            Driver::Softgl => {
                cmd.env("LD_LIBRARY_PATH", &self.names);
            }
            Driver::Softpipe => {
                cmd.env("GALLIUM_DRIVER", "softpipe");
            }
            Driver::Llvmpipe => {
                cmd.env("GALLIUM_DRIVER", "llvmpipe");
            }
        }
        if !neutral.is_empty() {
            cmd.env("DIFF_NEUTRAL", neutral.join(","));
        }
        let mut child = cmd.spawn().map_err(|e| format!("spawn: {e}"))?;
        let start = Instant::now();
        let status = loop {
            if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
                break s;
            }
            if start.elapsed() > TIMEOUT {
                let _ = child.kill();
                let _ = child.wait();
                return Err(format!("hung (killed after {} s)", TIMEOUT.as_secs()));
            }
            std::thread::sleep(Duration::from_millis(2));
        };
        let lines: Vec<String> = std::fs::read_to_string(&log)
            .unwrap_or_default()
            .lines()
            .map(String::from)
            .collect();
        if !status.success() {
            let mut err = String::new();
            if let Some(mut e) = child.stderr.take() {
                use std::io::Read;
                let _ = e.read_to_string(&mut err);
            }
            return Err(format!(
                "{status} after {} lines: {}",
                lines.len(),
                err.trim()
            ));
        }
        let img = Img::load_ppm(&ppm)?;
        Ok(Played { lines, img })
    }
}

/// How softgl's replay differs from llvmpipe's.
#[derive(Clone, Debug)]
pub enum Difference {
    /// The replay on softgl (`softgl: true`) or on llvmpipe failed.
    Failed { softgl: bool, msg: String },
    /// glGetError after trace line `line` (the call `call`).
    Error {
        line: usize,
        call: String,
        softgl: String,
        mesa: String,
    },
    /// What a call returned or wrote.
    State {
        line: usize,
        call: String,
        softgl: String,
        mesa: String,
    },
    /// The final images, beyond the thresholds.
    Image { diff: Diff, mask: Vec<bool> },
}

impl Difference {
    /// What stays the same while the reducer shrinks a trace: the kind, and the call
    /// for errors and queries (line numbers change as lines go).
    pub fn kind(&self) -> String {
        match self {
            Difference::Failed { softgl, .. } => {
                format!("failed:{}", if *softgl { "softgl" } else { "mesa" })
            }
            Difference::Error {
                call, softgl, mesa, ..
            } => format!("error:{call}:{softgl}/{mesa}"),
            Difference::State {
                call, softgl, mesa, ..
            } => format!("state:{call}:{}", differing_field(softgl, mesa)),
            Difference::Image { .. } => "image".into(),
        }
    }
}

impl std::fmt::Display for Difference {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Difference::Failed { softgl, msg } => write!(
                f,
                "{} failed: {msg}",
                if *softgl { "softgl" } else { "llvmpipe" }
            ),
            Difference::Error {
                line,
                call,
                softgl,
                mesa,
            } => write!(
                f,
                "line {line} {call}: glGetError softgl {softgl}, llvmpipe {mesa}"
            ),
            Difference::State {
                line,
                call,
                softgl,
                mesa,
            } => write!(
                f,
                "line {line} {call}: softgl `{softgl}`, llvmpipe `{mesa}`"
            ),
            Difference::Image { diff, .. } => write!(f, "image: {diff}"),
        }
    }
}

/// Which field of a call's printed values (`ret`, `out`, `tess_error`...) differs
/// first, so that a query answering wrongly in another way is another difference.
fn differing_field(a: &str, b: &str) -> String {
    let (ta, tb): (Vec<&str>, Vec<&str>) = (a.split(' ').collect(), b.split(' ').collect());
    let mut label = "";
    for i in 0..ta.len().max(tb.len()) {
        let (x, y) = (ta.get(i).copied(), tb.get(i).copied());
        if let Some(l) = x.filter(|w| w.parse::<f64>().is_err() && !w.starts_with('#')) {
            label = l;
        }
        if x != y {
            return match (x, y) {
                (Some(_), Some(_)) => label.to_string(),
                _ => format!("{label}:length"),
            };
        }
    }
    label.to_string()
}

/// (values, error) of a player line: `N NAME [ret V] [out V...] [err 0xE]`.
fn split_line(l: &str) -> (String, String, String) {
    let mut t = l.split_whitespace();
    let _n = t.next();
    let name = t.next().unwrap_or("").to_string();
    let rest: Vec<&str> = t.collect();
    let (vals, err) = match rest.iter().position(|&w| w == "err") {
        Some(i) => (
            rest[..i].join(" "),
            rest.get(i + 1).unwrap_or(&"").to_string(),
        ),
        None => (rest.join(" "), String::new()),
    };
    (name, vals, err)
}

/// Values equal, numbers within a relative 1e-4 (float state is computed in different
/// precisions).
fn values_match(a: &str, b: &str) -> bool {
    let (ta, tb): (Vec<&str>, Vec<&str>) = (a.split(' ').collect(), b.split(' ').collect());
    ta.len() == tb.len()
        && ta.iter().zip(&tb).all(|(x, y)| {
            x == y
                || match (x.parse::<f64>(), y.parse::<f64>()) {
                    (Ok(p), Ok(q)) => (p - q).abs() <= 1e-4 * p.abs().max(q.abs()).max(1.0),
                    _ => false,
                }
        })
}

/// Occlusion query results (samples passed) differ no more than this: how many
/// fragments a primitive makes is rasterization, where the spec leaves room (3.4.1 line
/// ends, 3.5.1 polygon edges); 20 is 0.5% of the window's pixels, a tenth of what the
/// image comparison allows ([`MAX_OVER2`]).
pub const MAX_SAMPLES_OFF: f64 = 20.0;

fn counts_near(a: &str, b: &str) -> bool {
    let num = |s: &str| {
        s.strip_prefix("out ")
            .and_then(|v| v.trim().parse::<f64>().ok())
    };
    matches!((num(a), num(b)), (Some(x), Some(y)) if (x - y).abs() <= MAX_SAMPLES_OFF)
}

/// Feedback under a polygon mode of LINE or POINT: what the spec leaves open. Feedback
/// "may also occur after polygons with more than three edges are broken up into
/// triangles (if the GL implementation renders polygons by performing this
/// decomposition)" (5.3), and the order in which a polygon's edges or vertices are
/// rasterized in those modes is not given (3.5.4); so the points (or line segments, as
/// unordered pairs, LINE and LINE_RESET tokens alike) of each run of consecutive point
/// (line) items may come in another order, and the edges or vertices a decomposition
/// shares more than once. Everything else — every vertex's values, every other item and
/// where it is — must be the same, and neither array may have overflowed.
fn feedback_room(trace: &str, line: usize, a: &str, b: &str) -> bool {
    let before: Vec<&str> = trace.lines().take(line.saturating_sub(1)).collect();
    let unfilled = before.iter().any(|l| {
        l.starts_with("glPolygonMode") && (l.ends_with(" GL_LINE") || l.ends_with(" GL_POINT"))
    });
    let left_feedback = before
        .iter()
        .rev()
        .find(|l| l.starts_with("glRenderMode"))
        .is_some_and(|l| l.trim_end().ends_with(" GL_FEEDBACK"));
    let size = before
        .iter()
        .rev()
        .find(|l| l.starts_with("glFeedbackBuffer"))
        .and_then(|l| feedback_size(l));
    let (Some(size), true, true) = (size, unfilled, left_feedback) else {
        return false;
    };
    match (feedback_runs(a, size), feedback_runs(b, size)) {
        (Some(x), Some(y)) => x == y,
        _ => false,
    }
}

/// Whether a word of a trace line or a printed answer is NaN or an infinity.
fn non_number(w: &str) -> bool {
    matches!(
        w.trim_matches(|c| c == '[' || c == ']')
            .to_ascii_lowercase()
            .as_str(),
        "nan" | "-nan" | "inf" | "-inf" | "+inf" | "infinity" | "-infinity"
    )
}

/// The player's replay with every NaN and infinite argument 0 (not a deviation).
const NON_NUMBERS: &str = "non_numbers";

/// Whether some call of `trace` has a NaN or infinite argument.
fn has_non_numbers(trace: &str) -> bool {
    trace.lines().any(|l| {
        l.split(|c: char| c.is_whitespace() || c == ',')
            .skip(1)
            .any(non_number)
    })
}

/// NaN and infinite input: "the result of providing a value that is not a
/// floating-point number to such a command is unspecified" (2.1.1). When a call before
/// `line` was given one, an answer where one side shows a non-number is room: for a
/// feedback array, the items (tokens with their vertices) that hold one may differ,
/// be there or not, as long as every other item is the same and in the same order;
/// another answer may differ where either side holds one.
fn non_number_room(trace: &str, line: usize, a: &str, b: &str) -> bool {
    let given = trace.lines().take(line.saturating_sub(1)).any(|l| {
        l.split(|c: char| c.is_whitespace() || c == ',')
            .skip(1)
            .any(non_number)
    });
    let shows = |x: &str| x.split(' ').any(non_number);
    if !given || !(shows(a) || shows(b)) {
        return false;
    }
    let size = trace
        .lines()
        .take(line.saturating_sub(1))
        .filter(|l| l.starts_with("glFeedbackBuffer"))
        .last()
        .and_then(feedback_size);
    let feedback = trace
        .lines()
        .nth(line.wrapping_sub(1))
        .is_some_and(|l| l.starts_with("glRenderMode"))
        && trace
            .lines()
            .take(line.saturating_sub(1))
            .filter(|l| l.starts_with("glRenderMode"))
            .last()
            .is_some_and(|l| l.trim_end().ends_with(" GL_FEEDBACK"));
    if !feedback {
        return true;
    }
    let numbers = |x: &str| -> Option<Vec<String>> {
        let items = feedback_items(x, size?)?;
        Some(
            items
                .into_iter()
                .filter(|i| !i.split(' ').any(non_number))
                .collect(),
        )
    };
    match (numbers(a), numbers(b)) {
        (Some(x), Some(y)) => {
            x.len() == y.len() && x.iter().zip(&y).all(|(p, q)| values_match(p, q))
        }
        _ => false,
    }
}

/// Values a feedback vertex holds for the type of a `glFeedbackBuffer SIZE TYPE ...`
/// trace line (table 5.2), None for another line.
fn feedback_size(line: &str) -> Option<usize> {
    match line.split_whitespace().nth(2)? {
        "GL_2D" => Some(2),
        "GL_3D" => Some(3),
        "GL_3D_COLOR" => Some(7),
        "GL_3D_COLOR_TEXTURE" => Some(11),
        "GL_4D_COLOR_TEXTURE" => Some(12),
        _ => None,
    }
}

/// The values V... of a feedback array's answer (`ret N out V...`; none for
/// `ret 0`); None when it does not parse or overflowed (N < 0).
fn feedback_values(answer: &str) -> Option<Vec<&str>> {
    let t: Vec<&str> = answer.split(' ').collect();
    if t.first() != Some(&"ret") || t.get(1)?.starts_with('-') {
        return None;
    }
    if t.len() == 2 {
        return Some(Vec::new());
    }
    if t.get(2) != Some(&"out") {
        return None;
    }
    Some(t[3..].to_vec())
}

/// A feedback array (`ret N out V...`) as its items, each its printed values (token,
/// count, vertices); None when it does not parse or overflowed.
fn feedback_items(answer: &str, size: usize) -> Option<Vec<String>> {
    let v = feedback_values(answer)?;
    let mut out = Vec::new();
    let mut i = 0;
    while i < v.len() {
        let token = v[i].parse::<f64>().ok()? as u32;
        let n = match token {
            GL_POINT_TOKEN | GL_BITMAP_TOKEN | GL_DRAW_PIXEL_TOKEN | GL_COPY_PIXEL_TOKEN => {
                1 + size
            }
            GL_LINE_TOKEN | GL_LINE_RESET_TOKEN => 1 + 2 * size,
            GL_POLYGON_TOKEN => 2 + v.get(i + 1)?.parse::<f64>().ok()? as usize * size,
            GL_PASS_THROUGH_TOKEN => 2,
            _ => return None,
        };
        out.push(v.get(i..i + n)?.join(" "));
        i += n;
    }
    Some(out)
}

/// A feedback array (`ret N out V...`) as items, each run of consecutive point items
/// and each run of line items as the sorted set of its points (lines: their unordered
/// vertex pairs). Values are rounded to 1/1000 (window coordinates and colours the two
/// compute in different precisions). None when it does not parse or overflowed.
fn feedback_runs(answer: &str, size: usize) -> Option<Vec<String>> {
    let v: Vec<f64> = feedback_values(answer)?
        .iter()
        .map(|x| x.parse().ok())
        .collect::<Option<_>>()?;
    let vertex = |i: usize| -> Option<String> {
        let vals = v.get(i..i + size)?;
        Some(
            vals.iter()
                .map(|x| format!("{:.3}", x + 0.0))
                .collect::<Vec<_>>()
                .join(","),
        )
    };
    let mut out = Vec::new();
    let (mut points, mut lines) = (
        std::collections::BTreeSet::new(),
        std::collections::BTreeSet::new(),
    );
    let flush = |points: &mut std::collections::BTreeSet<String>,
                 lines: &mut std::collections::BTreeSet<String>,
                 out: &mut Vec<String>| {
        if !points.is_empty() {
            out.push(format!("points {:?}", std::mem::take(points)));
        }
        if !lines.is_empty() {
            out.push(format!("lines {:?}", std::mem::take(lines)));
        }
    };
    let mut i = 0;
    while i < v.len() {
        let token = v[i] as u32;
        match token {
            GL_POINT_TOKEN => {
                if !lines.is_empty() {
                    flush(&mut points, &mut lines, &mut out);
                }
                points.insert(vertex(i + 1)?);
                i += 1 + size;
            }
            GL_LINE_TOKEN | GL_LINE_RESET_TOKEN => {
                if !points.is_empty() {
                    flush(&mut points, &mut lines, &mut out);
                }
                let mut pair = [vertex(i + 1)?, vertex(i + 1 + size)?];
                pair.sort();
                lines.insert(pair.join(" "));
                i += 1 + 2 * size;
            }
            _ => {
                flush(&mut points, &mut lines, &mut out);
                let n = match token {
                    GL_POLYGON_TOKEN => {
                        let n = *v.get(i + 1)? as usize;
                        out.push(format!("polygon {n}"));
                        i += 2;
                        n
                    }
                    GL_BITMAP_TOKEN | GL_DRAW_PIXEL_TOKEN | GL_COPY_PIXEL_TOKEN => {
                        out.push(format!("pixels {token}"));
                        i += 1;
                        1
                    }
                    GL_PASS_THROUGH_TOKEN => {
                        out.push(format!("pass {}", v.get(i + 1)?));
                        i += 2;
                        0
                    }
                    _ => return None,
                };
                for _ in 0..n {
                    out.push(vertex(i)?);
                    i += size;
                }
            }
        }
    }
    flush(&mut points, &mut lines, &mut out);
    Some(out)
}

// The feedback tokens (table 5.3's values, as GL's enums).
const GL_PASS_THROUGH_TOKEN: u32 = 0x0700;
const GL_POINT_TOKEN: u32 = 0x0701;
const GL_LINE_TOKEN: u32 = 0x0702;
const GL_POLYGON_TOKEN: u32 = 0x0703;
const GL_BITMAP_TOKEN: u32 = 0x0704;
const GL_DRAW_PIXEL_TOKEN: u32 = 0x0705;
const GL_COPY_PIXEL_TOKEN: u32 = 0x0706;
const GL_LINE_RESET_TOKEN: u32 = 0x0707;

/// Pixels where some channel differs by more than 2.
fn mask(a: &Img, b: &Img) -> Vec<bool> {
    a.rgb
        .chunks_exact(3)
        .zip(b.rgb.chunks_exact(3))
        .map(|(p, q)| (0..3).any(|c| p[c].abs_diff(q[c]) > 2))
        .collect()
}

pub fn disagrees(d: &Diff) -> bool {
    d.psnr < MIN_PSNR || d.over2 > MAX_OVER2
}

/// The first difference between two replays (`a` softgl's), or None.
pub fn compare(a: &Played, b: &Played) -> Option<Difference> {
    compare_in(a, b, None).0
}

/// [`compare`] for replays of `trace` (when given), where a call's answers that differ
/// only in what the spec leaves to the implementation ([`feedback_room`]) are taken as
/// the same; the flag says whether that happened.
fn compare_in(a: &Played, b: &Played, trace: Option<&str>) -> (Option<Difference>, bool) {
    let mut room = false;
    let d = first_difference(a, b, |line, name, va, vb| {
        let same = trace.is_some_and(|t| {
            (name == "glRenderMode" && feedback_room(t, line, va, vb))
                || non_number_room(t, line, va, vb)
        });
        room |= same;
        same
    });
    (d, room)
}

fn first_difference(
    a: &Played,
    b: &Played,
    mut room: impl FnMut(usize, &str, &str, &str) -> bool,
) -> Option<Difference> {
    for (la, lb) in a.lines.iter().zip(&b.lines) {
        let (name, va, ea) = split_line(la);
        let (_, vb, eb) = split_line(lb);
        let line = la
            .split_whitespace()
            .next()
            .and_then(|n| n.parse().ok())
            .unwrap_or(0);
        if ea != eb {
            return Some(Difference::Error {
                line,
                call: name,
                softgl: ea,
                mesa: eb,
            });
        }
        let near_count = name.starts_with("glGetQueryObject") && counts_near(&va, &vb);
        if !near_count && !values_match(&va, &vb) && !room(line, &name, &va, &vb) {
            return Some(Difference::State {
                line,
                call: name,
                softgl: va,
                mesa: vb,
            });
        }
    }
    if a.lines.len() != b.lines.len() {
        return Some(Difference::Failed {
            softgl: a.lines.len() < b.lines.len(),
            msg: format!("{} lines vs {}", a.lines.len(), b.lines.len()),
        });
    }
    let diff = Diff::between(&a.img, &b.img).ok()?;
    disagrees(&diff).then(|| Difference::Image {
        diff,
        mask: mask(&a.img, &b.img),
    })
}

/// What a trace's difference is, after calibration.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Class {
    Agree,
    /// A known Mesa deviation, by id (several joined by +).
    Known(String),
    /// An image difference within Mesa's own llvmpipe-vs-softpipe spread.
    Latitude,
    /// softpipe answers the differing call as softgl does, llvmpipe otherwise.
    MesaDrivers,
    /// llvmpipe crashed or hung, softgl did not.
    MesaFailed,
    Unexplained,
}

impl Class {
    pub fn name(&self) -> String {
        match self {
            Class::Agree => "agree".into(),
            Class::Known(id) => format!("known Mesa deviation {id}"),
            Class::Latitude => "latitude".into(),
            Class::MesaDrivers => "Mesa's drivers disagree".into(),
            Class::MesaFailed => "Mesa failed".into(),
            Class::Unexplained => "UNEXPLAINED".into(),
        }
    }
}

/// A classified trace.
#[derive(Clone, Debug)]
pub struct Verdict {
    pub class: Class,
    /// The difference classified (for `Known`, the first one).
    pub difference: Option<Difference>,
    /// Known deviations whose workarounds were on for it.
    pub known: Vec<String>,
    /// softpipe vs llvmpipe, when it was asked.
    pub spread: Option<Diff>,
}

impl Verdict {
    /// The difference's signature for the reducer: class, kind, and the call.
    pub fn signature(&self) -> String {
        let kind = self.difference.as_ref().map_or("".into(), Difference::kind);
        format!("{} {kind} [{}]", self.class.name(), self.known.join("+"))
    }
}

fn query_of(trace: &str, line: usize) -> String {
    trace
        .lines()
        .nth(line.wrapping_sub(1))
        .map(|l| l.split_whitespace().skip(1).collect::<Vec<_>>().join(" "))
        .unwrap_or_default()
}

impl Harness {
    fn write(&self, name: &str, trace: &str) -> Result<PathBuf, String> {
        let p = self.dir.join(format!("{name}.trace"));
        std::fs::write(&p, trace).map_err(|e| format!("{}: {e}", p.display()))?;
        Ok(p)
    }

    /// Softgl's replay against llvmpipe's, with the workarounds `neutral`.
    fn difference(&self, path: &Path, trace: &str, neutral: &[&str]) -> Option<Difference> {
        self.difference_in(path, trace, neutral).0
    }

    /// [`Harness::difference`], and whether the spec's room in feedback was taken.
    fn difference_in(
        &self,
        path: &Path,
        trace: &str,
        neutral: &[&str],
    ) -> (Option<Difference>, bool) {
        let mut room = false;
        let m = self.play(path, Driver::Llvmpipe, neutral);
        let s = self.play(path, Driver::Softgl, neutral);
        let d = match (&s, &m) {
            (Err(e), _) => Some(Difference::Failed {
                softgl: true,
                msg: e.clone(),
            }),
            (Ok(_), Err(e)) => Some(Difference::Failed {
                softgl: false,
                msg: e.clone(),
            }),
            (Ok(s), Ok(m)) => {
                let (d, r) = compare_in(s, m, Some(trace));
                room = r;
                d
            }
        };
        // The query's arguments, from the trace.
        let d = match d {
            Some(Difference::State {
                line,
                call: _,
                softgl,
                mesa,
            }) => Some(Difference::State {
                line,
                call: query_of(trace, line),
                softgl,
                mesa,
            }),
            d => d,
        };
        (d, room)
    }

    /// Replay `trace` (saved as `DIR/name.trace`) and classify its difference.
    ///
    /// Known deviations go first: while the first difference is one a triggered
    /// deviation's workaround removes (the difference goes, or the first one is then
    /// another), that workaround stays on and the next difference is looked at. What
    /// remains is calibrated against softpipe with those workarounds on.
    pub fn classify(&self, name: &str, trace: &str) -> Result<Verdict, String> {
        let path = self.write(name, trace)?;
        let triggered: Vec<&str> = self
            .deviations
            .iter()
            .filter(|dev| dev.triggered_by(trace))
            .map(|dev| dev.id.as_str())
            .collect();
        let mut known: Vec<&str> = Vec::new();
        let mut first = None;
        let mut room;
        let d = loop {
            let (d, r) = self.difference_in(&path, trace, &known);
            room = r;
            let Some(d) = d else {
                break None;
            };
            first.get_or_insert_with(|| d.clone());
            if let Difference::Failed { softgl: false, .. } = d {
                return Ok(Verdict {
                    class: Class::MesaFailed,
                    difference: Some(d),
                    known: known.iter().map(|k| k.to_string()).collect(),
                    spread: None,
                });
            }
            if matches!(d, Difference::Failed { .. }) {
                break Some(d);
            }
            let rest: Vec<&str> = triggered
                .iter()
                .copied()
                .filter(|id| !known.contains(id))
                .collect();
            // A workaround that removes every difference goes before one that only
            // moves this one on (to a later value of the same answer, say): that may
            // be a neighbouring deviation's, whose replay then hides the one there.
            let mut moves_on = None;
            let mut removes = None;
            for &id in &rest {
                let mut with = known.clone();
                with.push(id);
                match self.difference(&path, trace, &with) {
                    None => {
                        removes = Some(id);
                        break;
                    }
                    Some(e) if moves_on.is_none() && explained(&d, &e) => moves_on = Some(id),
                    Some(_) => {}
                }
            }
            if let Some(id) = removes.or(moves_on) {
                known.push(id);
                continue;
            }
            // Two deviations at once (one workaround alone does not show): all of them,
            // then keep those the difference needs.
            let mut all = known.clone();
            all.extend(&rest);
            let gone = |with: &[&str]| match self.difference(&path, trace, with) {
                None => true,
                Some(e) => explained(&d, &e),
            };
            if rest.len() < 2 || !gone(&all) {
                break Some(d);
            }
            for id in &rest {
                let without: Vec<&str> = all.iter().copied().filter(|k| k != id).collect();
                if gone(&without) {
                    all = without;
                }
            }
            known = all;
        };
        let known_ids: Vec<String> = known.iter().map(|k| k.to_string()).collect();
        let Some(d) = d else {
            return Ok(Verdict {
                class: if room {
                    Class::Latitude
                } else if known.is_empty() {
                    Class::Agree
                } else {
                    Class::Known(known.join("+"))
                },
                difference: first,
                known: known_ids,
                spread: None,
            });
        };
        // NaN and infinite input: results the spec leaves unspecified (2.1.1). A
        // difference that goes when every such argument is 0 on both is that room.
        if has_non_numbers(trace) && !matches!(d, Difference::Failed { .. }) {
            let mut with = known.clone();
            with.push(NON_NUMBERS);
            if self.difference(&path, trace, &with).is_none() {
                return Ok(Verdict {
                    class: Class::Latitude,
                    difference: Some(d),
                    known: known_ids,
                    spread: None,
                });
            }
        }
        let p = self.play(&path, Driver::Softpipe, &known);
        let m = self.play(&path, Driver::Llvmpipe, &known);
        let (class, spread) = match (&d, &p, &m) {
            (Difference::Image { diff, .. }, Ok(p), Ok(m)) => {
                // Within Mesa's own spread: softpipe is as far from llvmpipe (to 1 dB),
                // or softgl draws what softpipe draws.
                let spread = Diff::between(&p.img, &m.img)?;
                let s = self.play(&path, Driver::Softgl, &known)?;
                let like_softpipe = !disagrees(&Diff::between(&s.img, &p.img)?);
                let latitude =
                    disagrees(&spread) && (spread.psnr <= diff.psnr + 1.0 || like_softpipe);
                (
                    if latitude {
                        Class::Latitude
                    } else {
                        Class::Unexplained
                    },
                    Some(spread),
                )
            }
            (Difference::Error { line, .. } | Difference::State { line, .. }, Ok(p), Ok(_)) => {
                // softpipe answers that call as softgl does.
                let s = self.play(&path, Driver::Softgl, &known)?;
                let at = |r: &Played| {
                    r.lines
                        .iter()
                        .find(|l| l.split_whitespace().next() == Some(&line.to_string()))
                        .map(|l| split_line(l))
                };
                let same = match (at(&s), at(p)) {
                    (Some((_, va, ea)), Some((_, vb, eb))) => ea == eb && values_match(&va, &vb),
                    _ => false,
                };
                (
                    if same {
                        Class::MesaDrivers
                    } else {
                        Class::Unexplained
                    },
                    None,
                )
            }
            _ => (Class::Unexplained, None),
        };
        Ok(Verdict {
            class,
            difference: Some(d),
            known: known_ids,
            spread,
        })
    }

    /// Shrink `trace` line by line (delta debugging) while it keeps the same
    /// difference ([`reduce_with`] and [`same_difference`]). Stops after `budget`
    /// replays of candidates.
    pub fn reduce(&self, name: &str, trace: &str, budget: usize) -> Result<String, String> {
        let first = self.classify(name, trace)?;
        Ok(reduce_with(trace, &first, budget, |t| {
            self.classify(&format!("{name}.try"), t).ok()
        }))
    }
}

/// The reducer's guard: whether `v`, a candidate's verdict, has the same difference as
/// `first`, the original's: the same class and kind (the same call and errors for error
/// and query differences, the same known deviations), and for images differing pixels
/// only where the original's differ (or next to them). A candidate that differs in
/// another way has drifted onto another bug and is not kept.
pub fn same_difference(first: &Verdict, v: &Verdict) -> bool {
    if first.class == Class::Agree || v.signature() != first.signature() {
        return false;
    }
    match (&first.difference, &v.difference) {
        (Some(Difference::Image { mask: a, .. }), Some(Difference::Image { mask: b, .. })) => {
            let region = dilate(a, 64, 64);
            b.len() == region.len() && b.iter().zip(&region).all(|(&m, &r)| !m || r)
        }
        _ => true,
    }
}

/// Delta debugging over the lines of `trace`: drops chunks of lines, halving the chunk
/// when none can go, keeping a candidate only when `classify` finds the same difference
/// as `first` ([`same_difference`]). At most `budget` candidates are classified.
pub fn reduce_with(
    trace: &str,
    first: &Verdict,
    budget: usize,
    mut classify: impl FnMut(&str) -> Option<Verdict>,
) -> String {
    let mut keeps = |t: &str| classify(t).is_some_and(|v| same_difference(first, &v));
    let mut lines: Vec<String> = trace.lines().map(String::from).collect();
    let mut tries = 0;
    let mut chunk = lines.len().div_ceil(2).max(1);
    while tries < budget {
        let mut i = 0;
        let mut removed = false;
        while i < lines.len() && tries < budget {
            let end = (i + chunk).min(lines.len());
            let candidate: Vec<String> = lines[..i].iter().chain(&lines[end..]).cloned().collect();
            tries += 1;
            if !candidate.is_empty() && keeps(&(candidate.join("\n") + "\n")) {
                lines = candidate;
                removed = true;
            } else {
                i = end;
            }
        }
        if !removed {
            if chunk == 1 {
                break;
            }
            chunk = chunk.div_ceil(2);
        }
    }
    lines.join("\n") + "\n"
}

/// Whether a workaround removed difference `d`, leaving `e`: another kind or call, a
/// later line, the same call's values now agreeing further on (a feedback or
/// selection array that differed in one primitive and now differs in a later one), or
/// an image difference over at most half the pixels.
fn explained(d: &Difference, e: &Difference) -> bool {
    let line = |x: &Difference| match x {
        Difference::Error { line, .. } | Difference::State { line, .. } => *line,
        _ => usize::MAX,
    };
    match (d, e) {
        (Difference::Image { mask: a, .. }, Difference::Image { mask: b, .. }) => {
            2 * b.iter().filter(|&&m| m).count() <= a.iter().filter(|&&m| m).count()
        }
        (
            Difference::State {
                line: l,
                softgl: s,
                mesa: m,
                ..
            },
            Difference::State {
                line: k,
                softgl: t,
                mesa: n,
                ..
            },
        ) if l == k && d.kind() == e.kind() => first_mismatch(t, n) > first_mismatch(s, m),
        _ => d.kind() != e.kind() || line(e) > line(d),
    }
}

/// The index of the first value (space-separated) on which two printed answers differ
/// beyond [`values_match`]'s precision.
fn first_mismatch(a: &str, b: &str) -> usize {
    let (ta, tb): (Vec<&str>, Vec<&str>) = (a.split(' ').collect(), b.split(' ').collect());
    (0..ta.len().max(tb.len()))
        .find(|&i| match (ta.get(i), tb.get(i)) {
            (Some(x), Some(y)) => !values_match(x, y),
            _ => true,
        })
        .unwrap_or(usize::MAX)
}

/// A mask grown by one pixel each way.
fn dilate(mask: &[bool], w: usize, h: usize) -> Vec<bool> {
    let mut out = mask.to_vec();
    if mask.len() != w * h {
        return vec![true; mask.len()];
    }
    for y in 0..h {
        for x in 0..w {
            if mask[y * w + x] {
                for (dx, dy) in [
                    (-1i32, 0i32),
                    (1, 0),
                    (0, -1),
                    (0, 1),
                    (-1, -1),
                    (1, 1),
                    (-1, 1),
                    (1, -1),
                ] {
                    let (nx, ny) = (x as i32 + dx, y as i32 + dy);
                    if (0..w as i32).contains(&nx) && (0..h as i32).contains(&ny) {
                        out[ny as usize * w + nx as usize] = true;
                    }
                }
            }
        }
    }
    out
}

/// One fuzzing run's tally.
#[derive(Default, Debug)]
pub struct Tally {
    pub traces: usize,
    pub calls: usize,
    pub agree: usize,
    pub latitude: usize,
    pub mesa_drivers: usize,
    pub mesa_failed: usize,
    /// Traces whose every difference a known deviation explained.
    pub known_traces: usize,
    /// Per known deviation id, how many traces needed its workaround.
    pub known: std::collections::BTreeMap<String, usize>,
    /// (trace name, verdict) of every unexplained one.
    pub unexplained: Vec<(String, Verdict)>,
    /// Lines of the report: every trace that did not agree.
    pub report: Vec<String>,
}

impl Tally {
    pub fn add(&mut self, name: &str, trace: &str, v: &Verdict) {
        self.traces += 1;
        self.calls += trace.lines().count();
        // Every deviation a trace needed counts, whatever remained.
        for id in &v.known {
            *self.known.entry(id.clone()).or_default() += 1;
        }
        if matches!(v.class, Class::Known(_)) {
            self.known_traces += 1;
        }
        match &v.class {
            Class::Agree => self.agree += 1,
            Class::Latitude => self.latitude += 1,
            Class::MesaDrivers => self.mesa_drivers += 1,
            Class::MesaFailed => self.mesa_failed += 1,
            Class::Known(_) => {}
            Class::Unexplained => self.unexplained.push((name.into(), v.clone())),
        }
        if v.class != Class::Agree {
            let d = v
                .difference
                .as_ref()
                .map_or(String::new(), |d| d.to_string());
            let spread = v
                .spread
                .map_or(String::new(), |s| format!(" (softpipe vs llvmpipe {s})"));
            let with = if v.known.is_empty() || matches!(v.class, Class::Known(_)) {
                String::new()
            } else {
                format!(" (with the workarounds of {})", v.known.join("+"))
            };
            self.report
                .push(format!("{name}: {}: {d}{spread}{with}", v.class.name()));
        }
    }

    pub fn summary(&self) -> String {
        let known: Vec<String> = self.known.iter().map(|(k, n)| format!("{k} {n}")).collect();
        format!(
            "{} traces, {} calls: agree {}, known Mesa deviations {} (traces needing each: {}), latitude {}, Mesa's drivers disagree {}, Mesa failed {}, unexplained {}",
            self.traces,
            self.calls,
            self.agree,
            self.known_traces,
            if known.is_empty() {
                "none".into()
            } else {
                known.join(", ")
            },
            self.latitude,
            self.mesa_drivers,
            self.mesa_failed,
            self.unexplained.len()
        )
    }
}

/// The `i`th job of a run: `valid` valid traces then `edge` edge ones; with no counts
/// (both zero), an endless mix of four valid to one edge trace.
pub fn job(seed: u64, valid: usize, edge: usize, i: usize) -> Option<(String, String)> {
    let (mode, k) = if valid == 0 && edge == 0 {
        (if i % 5 == 4 { Mode::Edge } else { Mode::Valid }, i)
    } else if i < valid {
        (Mode::Valid, i)
    } else if i < valid + edge {
        (Mode::Edge, i - valid)
    } else {
        return None;
    };
    let name = match mode {
        Mode::Valid => format!("valid-s{seed}-{k}"),
        Mode::Edge => format!("edge-s{seed}-{k}"),
    };
    Some((
        name,
        trace(seed.wrapping_mul(1_000_003).wrapping_add(k as u64), mode),
    ))
}

/// Classify the jobs of [`job`] on `workers` threads until they or the time run out;
/// the tally is in job order.
pub fn run(
    h: &Harness,
    seed: u64,
    valid: usize,
    edge: usize,
    workers: usize,
    deadline: Option<Instant>,
) -> Tally {
    run_jobs(h, workers, deadline, |i| job(seed, valid, edge, i))
}

/// [`run`] over given (name, trace) pairs: `--rerun DIR` takes the unexplained traces
/// of an earlier run this way.
pub fn run_traces(h: &Harness, traces: &[(String, String)], workers: usize) -> Tally {
    run_jobs(h, workers, None, |i| traces.get(i).cloned())
}

fn run_jobs(
    h: &Harness,
    workers: usize,
    deadline: Option<Instant>,
    job: impl Fn(usize) -> Option<(String, String)> + Sync,
) -> Tally {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let mut results: Vec<(usize, String, String, Verdict)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..workers.max(1))
            .map(|_| {
                s.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        if deadline.is_some_and(|d| Instant::now() > d) {
                            break;
                        }
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                        let Some((name, t)) = job(i) else {
                            break;
                        };
                        let v = h.classify(&name, &t).unwrap_or_else(|e| Verdict {
                            class: Class::Unexplained,
                            difference: Some(Difference::Failed {
                                softgl: true,
                                msg: e,
                            }),
                            known: Vec::new(),
                            spread: None,
                        });
                        if v.class == Class::Agree {
                            // Only the traces worth a look stay on disk.
                            for ext in [
                                "trace",
                                "Llvmpipe.ppm",
                                "Softgl.ppm",
                                "Softpipe.ppm",
                                "Llvmpipe.out",
                                "Softgl.out",
                                "Softpipe.out",
                            ] {
                                let _ = std::fs::remove_file(h.dir.join(format!("{name}.{ext}")));
                            }
                        }
                        mine.push((i, name, t, v));
                    }
                    mine
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_default())
            .collect()
    });
    results.sort_by_key(|r| r.0);
    let mut tally = Tally::default();
    for (_, name, t, v) in &results {
        tally.add(name, t, v);
    }
    tally
}

pub const USAGE: &str = "usage: softgl fuzz --diff [--seconds N | --valid N --edge N] [--seed S] [--workers N] [--reduce] [--out DIR]
       softgl fuzz --diff --rerun DIR [--workers N] [--reduce] [--out DIR2]
       softgl fuzz --diff --trace FILE [--reduce]
Differential fuzzing against Mesa 22.3's OSMesa: random traces replayed on softgl and on
llvmpipe (softpipe to calibrate), every difference classified (c_tests/mesa_deviations.txt
lists the known Mesa deviations). Default: 60 seconds of four valid to one edge trace.
--rerun DIR classifies again only the traces DIR/report.txt (an earlier run's) lists as
unexplained, read from DIR (DIR2 must be another folder). --reduce shrinks each unexplained trace, keeping its difference. Exits 1 on any
unexplained difference.";

/// `softgl fuzz --diff ...`.
pub fn cli(args: &[String], lib: &Path, repo: &Path) -> Result<(), String> {
    let (mut seconds, mut valid, mut edge, mut seed, mut workers) = (None, 0, 0, 1u64, 2);
    let mut out = PathBuf::from("fuzz_out/diff");
    let (mut trace_file, mut reduce, mut rerun) = (None, false, None);
    let mut it = args.iter();
    let num = |v: Option<&String>, what: &str| -> Result<f64, String> {
        v.and_then(|s| s.parse().ok())
            .ok_or(format!("{what} needs a number"))
    };
    while let Some(a) = it.next() {
        match a.as_str() {
            "--diff" => {}
            "--seconds" => seconds = Some(num(it.next(), "--seconds")?),
            "--valid" => valid = num(it.next(), "--valid")? as usize,
            "--edge" => edge = num(it.next(), "--edge")? as usize,
            "--seed" => seed = num(it.next(), "--seed")? as u64,
            "--workers" => workers = num(it.next(), "--workers")? as usize,
            "--out" => out = PathBuf::from(it.next().ok_or("--out needs a folder")?),
            "--trace" => trace_file = Some(PathBuf::from(it.next().ok_or("--trace needs a file")?)),
            "--reduce" => reduce = true,
            "--rerun" => rerun = Some(PathBuf::from(it.next().ok_or("--rerun needs a folder")?)),
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            other => return Err(format!("unknown argument {other:?}\n{USAGE}")),
        }
    }
    let h = Harness::new(repo, lib, &out)?;
    if let Some(f) = trace_file {
        let t = std::fs::read_to_string(&f).map_err(|e| format!("{}: {e}", f.display()))?;
        let v = h.classify("one", &t)?;
        println!(
            "{}: {}{}",
            f.display(),
            v.class.name(),
            v.difference
                .as_ref()
                .map_or(String::new(), |d| format!(": {d}"))
        );
        if reduce && v.class != Class::Agree {
            let r = h.reduce("one", &t, 400)?;
            let to = f.with_extension("reduced.trace");
            std::fs::write(&to, &r).map_err(|e| e.to_string())?;
            println!(
                "reduced {} -> {} lines: {}",
                t.lines().count(),
                r.lines().count(),
                to.display()
            );
        }
        return if v.class == Class::Unexplained {
            Err("unexplained difference".into())
        } else {
            Ok(())
        };
    }
    if seconds.is_none() && valid == 0 && edge == 0 {
        seconds = Some(60.0);
    }
    let start = Instant::now();
    let deadline = seconds.map(|s| start + Duration::from_secs_f64(s));
    let tally = match &rerun {
        Some(dir) => {
            if dir.canonicalize().ok() == out.canonicalize().ok() {
                return Err("--rerun needs another --out folder than the run's".into());
            }
            run_traces(&h, &unexplained_of(dir)?, workers)
        }
        None => run(&h, seed, valid, edge, workers, deadline),
    };
    let mut report = tally.report.join("\n");
    report.push('\n');
    report += &tally.summary();
    std::fs::write(out.join("report.txt"), &report).map_err(|e| e.to_string())?;
    for l in &tally.report {
        println!("{l}");
    }
    println!(
        "{}, {:.1} s, {} workers: {}",
        rerun.as_ref().map_or(format!("seed {seed}"), |d| format!(
            "rerun of {}",
            d.display()
        )),
        start.elapsed().as_secs_f64(),
        workers,
        tally.summary()
    );
    if reduce {
        for (name, _) in &tally.unexplained {
            let t = std::fs::read_to_string(out.join(format!("{name}.trace")))
                .map_err(|e| e.to_string())?;
            let r = h.reduce(name, &t, 400)?;
            let to = out.join(format!("{name}.reduced.trace"));
            std::fs::write(&to, &r).map_err(|e| e.to_string())?;
            println!(
                "{name}: reduced {} -> {} lines: {}",
                t.lines().count(),
                r.lines().count(),
                to.display()
            );
        }
    }
    println!("traces and report in {}", out.display());
    if tally.unexplained.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{} unexplained difference(s)",
            tally.unexplained.len()
        ))
    }
}

/// The (name, trace) of every trace an earlier run's `DIR/report.txt` lists as
/// unexplained (`NAME: UNEXPLAINED: ...`), read from `DIR/NAME.trace`.
pub fn unexplained_of(dir: &Path) -> Result<Vec<(String, String)>, String> {
    let report = dir.join("report.txt");
    let text =
        std::fs::read_to_string(&report).map_err(|e| format!("{}: {e}", report.display()))?;
    let unexplained = format!(": {}:", Class::Unexplained.name());
    text.lines()
        .filter_map(|l| l.split_once(&unexplained).map(|(name, _)| name.to_string()))
        .map(|name| {
            let p = dir.join(format!("{name}.trace"));
            std::fs::read_to_string(&p)
                .map(|t| (name, t))
                .map_err(|e| format!("{}: {e}", p.display()))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error_at(call: &str) -> Verdict {
        Verdict {
            class: Class::Unexplained,
            difference: Some(Difference::Error {
                line: 1,
                call: call.into(),
                softgl: "0x0500".into(),
                mesa: "0x0000".into(),
            }),
            known: Vec::new(),
            spread: None,
        }
    }

    fn image(pixels: &[usize]) -> Verdict {
        let mut mask = vec![false; 64 * 64];
        for &p in pixels {
            mask[p] = true;
        }
        Verdict {
            class: Class::Unexplained,
            difference: Some(Difference::Image {
                diff: Diff {
                    max: 255,
                    over2: 1.0,
                    over8: 1.0,
                    psnr: 10.0,
                },
                mask,
            }),
            known: Vec::new(),
            spread: None,
        }
    }

    /// A stand-in for the harness: `glB` after `glA` gives an error at glB; `glC` alone
    /// another at glC (a second bug the first one's removal uncovers).
    fn fake(t: &str) -> Option<Verdict> {
        let has = |p: &str| t.lines().any(|l| l.starts_with(p));
        Some(if has("glA") && has("glB") {
            error_at("glB")
        } else if has("glC") {
            error_at("glC")
        } else {
            Verdict {
                class: Class::Agree,
                difference: None,
                known: Vec::new(),
                spread: None,
            }
        })
    }

    #[test]
    fn the_guard_rejects_another_difference() {
        let first = error_at("glB");
        assert!(same_difference(&first, &error_at("glB")));
        assert!(!same_difference(&first, &error_at("glC")));
        let mut known = error_at("glB");
        known.known = vec!["color_material".into()];
        assert!(!same_difference(&first, &known), "other workarounds");
        let mut latitude = error_at("glB");
        latitude.class = Class::Latitude;
        assert!(!same_difference(&first, &latitude));
        assert!(
            !same_difference(&first, &image(&[5])),
            "an image difference"
        );
        // A query: the same field must differ.
        let state = |s: &str, m: &str| Verdict {
            difference: Some(Difference::State {
                line: 3,
                call: "GL_RENDER".into(),
                softgl: s.into(),
                mesa: m.into(),
            }),
            ..error_at("x")
        };
        let out = state("ret 4 out 1 2", "ret 4 out 2 1");
        assert!(same_difference(
            &out,
            &state("ret 4 out 1 3", "ret 4 out 3 1")
        ));
        assert!(!same_difference(&out, &state("ret 0", "ret -1")));
        // Images: only pixels at or next to the original's.
        let img = image(&[64 * 10 + 10]);
        assert!(same_difference(&img, &image(&[64 * 10 + 10])));
        assert!(same_difference(&img, &image(&[64 * 11 + 11])));
        assert!(!same_difference(
            &img,
            &image(&[64 * 10 + 10, 64 * 40 + 40])
        ));
    }

    #[test]
    fn the_reducer_does_not_drift_onto_another_difference() {
        let trace = "glC\nglX 1\nglA\nglX 2\nglX 3\nglB\nglX 4\n";
        let first = fake(trace).unwrap();
        let small = reduce_with(trace, &first, 100, fake);
        assert_eq!(small, "glA\nglB\n");
        // A guard that asks only for some difference (every one made to look like the
        // first) lets the same reduction drift onto glC's.
        let loose = reduce_with(trace, &first, 100, |t| {
            fake(t).map(|mut v| {
                if v.class != Class::Agree {
                    v.difference = first.difference.clone();
                }
                v
            })
        });
        assert_eq!(loose, "glC\n", "the unguarded reduction drifts");
    }

    /// The player reads an inline array for a `void *` argument by its prefix (`f[`,
    /// `ub[`...) and takes one without for bytes: a float client array written without
    /// `f` was 1/4 of the memory GL reads from it, the rest whatever lay after it.
    #[test]
    fn client_arrays_name_their_element_type() {
        let mut pointers = 0;
        for seed in 0..300 {
            for l in trace(seed, Mode::Valid).lines() {
                let mut w = l.split_whitespace();
                let name = w.next().unwrap_or("");
                if name.ends_with("Pointer") || name == "glInterleavedArrays" {
                    let data = w.last().unwrap_or("");
                    if data.contains('[') {
                        pointers += 1;
                        assert!(!data.starts_with('['), "an untyped client array: {l}");
                    }
                }
            }
        }
        assert!(pointers > 100, "{pointers} client arrays");
    }

    #[test]
    fn feedback_of_unfilled_polygons_may_come_in_another_order() {
        let trace = "glPolygonMode GL_FRONT_AND_BACK GL_LINE\nglFeedbackBuffer 100 GL_2D 0\nglRenderMode GL_FEEDBACK\nglRectf 0 0 1 1\nglRenderMode GL_RENDER\n";
        // softgl: the rectangle's edges from its first vertex; Mesa: as two triangles'
        // boundary edges, from the last.
        let ours = "ret 22 out 1799 1 1 9 1 1794 9 1 9 9 1794 9 9 1 9 1794 1 9 1 1 1792 7";
        let theirs = "ret 22 out 1799 1 9 1 1 1794 1 1 9 1 1794 9 1 9 9 1794 9 9 1 9 1792 7";
        assert!(feedback_room(trace, 5, ours, theirs));
        // A vertex elsewhere, an item moved past the pass-through, another mode: no.
        let moved = "ret 22 out 1799 1 9 1 1 1794 1 1 9 1 1794 9 1 9 8 1794 9 8 1 9 1792 7";
        assert!(!feedback_room(trace, 5, ours, moved));
        let past = "ret 22 out 1799 1 9 1 1 1794 1 1 9 1 1794 9 1 9 9 1792 7 1794 9 9 1 9";
        assert!(!feedback_room(trace, 5, ours, past));
        let filled = trace.replace(" GL_LINE\n", " GL_FILL\n");
        assert!(!feedback_room(&filled, 5, ours, theirs));
        // Points of a decomposition may repeat; an overflow is never room.
        let points = trace.replace(" GL_LINE\n", " GL_POINT\n");
        let p1 = "ret 12 out 1793 1 1 1793 9 1 1793 9 9 1793 1 9";
        let p2 = "ret 18 out 1793 1 9 1793 1 1 1793 9 1 1793 9 1 1793 9 9 1793 1 9";
        assert!(feedback_room(&points, 5, p1, p2));
        assert!(!feedback_room(&points, 5, p1, "ret -1 out 1793 1 9"));
    }

    #[test]
    fn a_workaround_explains_the_part_of_an_answer_it_makes_agree() {
        let state = |s: &str, m: &str| Difference::State {
            line: 9,
            call: "GL_RENDER".into(),
            softgl: s.into(),
            mesa: m.into(),
        };
        let d = state("ret 4 out 1799 1 2 3", "ret 4 out 1794 1 2 3");
        assert!(explained(
            &d,
            &state("ret 4 out 1794 1 2 3", "ret 4 out 1794 1 2 4")
        ));
        assert!(!explained(
            &d,
            &state("ret 4 out 1799 1 2 3", "ret 4 out 1794 1 2 3")
        ));
        // The same values differing sooner: not explained.
        let late = state("ret 4 out 1794 1 2 3", "ret 4 out 1794 1 2 4");
        assert!(!explained(&late, &d));
    }

    #[test]
    fn the_reducer_stops_at_its_budget() {
        let trace: String =
            (0..50).map(|i| format!("glX {i}\n")).collect::<String>() + "glA\nglB\n";
        let first = fake(&trace).unwrap();
        let mut calls = 0;
        let small = reduce_with(&trace, &first, 7, |t| {
            calls += 1;
            fake(t)
        });
        assert!(calls <= 7, "{calls} candidates classified");
        assert!(
            small.lines().count() > 2,
            "stopped before the end:\n{small}"
        );
        assert_eq!(reduce_with(&trace, &first, 10_000, fake), "glA\nglB\n");
    }

    /// A NaN or infinity given to a call makes the answers that show one room (2.1.1):
    /// a feedback array's items that hold one may differ or be missing, every other item
    /// must be the same; without such input, or with other items differing, no room.
    #[test]
    fn non_number_room_is_scoped_to_non_number_input() {
        let trace = "glFeedbackBuffer 100 GL_2D 0\nglRenderMode GL_FEEDBACK\nglVertex2f nan 0\nglRenderMode GL_RENDER\n";
        let clean = "glFeedbackBuffer 100 GL_2D 0\nglRenderMode GL_FEEDBACK\nglVertex2f 1 0\nglRenderMode GL_RENDER\n";
        let ours = "ret 6 out 1793 1 2 1793 nan 3";
        let theirs = "ret 3 out 1793 1 2";
        assert!(non_number_room(trace, 4, ours, theirs));
        assert!(!non_number_room(clean, 4, ours, theirs));
        // Another item differs as well.
        assert!(!non_number_room(trace, 4, ours, "ret 3 out 1793 1 3"));
        // Neither answer shows a non-number.
        assert!(!non_number_room(
            trace,
            4,
            "ret 3 out 1793 1 2",
            "ret 3 out 1793 1 3"
        ));
        // The input must come before the answer.
        let after = "glFeedbackBuffer 100 GL_2D 0\nglRenderMode GL_FEEDBACK\nglRenderMode GL_RENDER\nglVertex2f nan 0\n";
        assert!(!non_number_room(after, 3, ours, theirs));
        // A query that is no feedback array: room where one side shows a non-number.
        let q = "glColor4f nan 0 0 1\nglGetFloatv GL_CURRENT_COLOR\n";
        assert!(non_number_room(q, 2, "out nan 0 0 1", "out 0 0 0 1"));
        assert!(has_non_numbers(q) && !has_non_numbers("glColor4f 0 0 0 1\nglLogicOp GL_NAND\n"));
    }

    #[test]
    fn feedback_items_split_by_token() {
        let items = feedback_items("ret 12 out 1792 7 1795 3 0 0 1 0 0 1 1794 0 0 1 1", 2).unwrap();
        assert_eq!(items, ["1792 7", "1795 3 0 0 1 0 0 1", "1794 0 0 1 1"]);
        assert!(feedback_items("ret -1", 2).is_none());
        assert!(feedback_items("ret 3 out 1795 3 0", 2).is_none());
    }

    /// `--rerun`: the unexplained traces of a report, read from its folder.
    #[test]
    fn rerun_takes_the_unexplained_traces_of_a_report() {
        let dir = std::env::temp_dir().join(format!("softgl-rerun-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            dir.join("report.txt"),
            "valid-s1-3: latitude: image: x\nedge-s1-4: UNEXPLAINED: line 2 glGetError\n1 traces\n",
        )
        .unwrap();
        std::fs::write(dir.join("edge-s1-4.trace"), "glEnd\n").unwrap();
        let got = unexplained_of(&dir).unwrap();
        assert_eq!(got, [("edge-s1-4".to_string(), "glEnd\n".to_string())]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
