//! `SOFTGL_HUD=fps`: a frame counter for users, as Mesa's `GALLIUM_HUD=fps` is, but
//! printed instead of drawn. Every second (at the first frame after the second is up) a
//! line goes to stderr:
//!
//! ```text
//! softgl hud: 3.00 s: 61 frames, 60.8 fps, frame 16.42 ms median (min 15.90, max 18.21)
//! ```
//!
//! and at exit (or right before `SOFTGL_FRAMES` ends the process) the whole run:
//!
//! ```text
//! softgl hud: total: 604 frames in 10.02 s, 60.3 fps, frame 16.51 ms median
//! ```
//!
//! A frame is what `glx::dump` counts (a swap of a window, the program's flush of a
//! single-buffered window, an OSMesa flush); a frame's time is the time since the frame
//! before. The HUD never changes what the program does: it reads the clock, writes
//! lines to fd 2 (errors ignored) and, for the summary at exit, registers one `atexit`
//! handler, keeping the library mapped (`RTLD_NODELETE`) so the handler stays callable.

use std::io::Write;
use std::sync::{Mutex, OnceLock};
use std::time::Instant;

/// Whether `SOFTGL_HUD` names `fps` (a comma-separated list, as GALLIUM_HUD's).
pub(crate) fn enabled() -> bool {
    static ON: OnceLock<bool> = OnceLock::new();
    *ON.get_or_init(|| {
        std::env::var("SOFTGL_HUD")
            .is_ok_and(|v| v.split([',', '+', ';']).any(|n| n.trim() == "fps"))
    })
}

/// Frame times kept for the run's median: about 4 MiB; a longer run's summary uses
/// the first this many.
const KEEP: usize = 1 << 20;

struct Hud {
    first: Instant,
    last: Instant,
    /// Start of the current one-second period, and its frames' times in ms.
    period: Instant,
    period_ms: Vec<f32>,
    period_frames: u64,
    frames: u64,
    all_ms: Vec<f32>,
}

static HUD: Mutex<Option<Hud>> = Mutex::new(None);

fn median(v: &mut [f32]) -> f32 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f32::total_cmp);
    v[v.len() / 2]
}

fn say(line: &str) {
    let _ = writeln!(std::io::stderr().lock(), "softgl hud: {line}");
}

/// One frame was presented.
pub(crate) fn frame() {
    let now = Instant::now();
    let mut g = HUD.lock().unwrap_or_else(|e| e.into_inner());
    let Some(h) = g.as_mut() else {
        *g = Some(Hud {
            first: now,
            last: now,
            period: now,
            period_ms: Vec::new(),
            period_frames: 1,
            frames: 1,
            all_ms: Vec::new(),
        });
        drop(g);
        summary_at_exit();
        return;
    };
    let ms = now.duration_since(h.last).as_secs_f32() * 1000.0;
    h.last = now;
    h.frames += 1;
    h.period_frames += 1;
    h.period_ms.push(ms);
    if h.all_ms.len() < KEEP {
        h.all_ms.push(ms);
    }
    let span = now.duration_since(h.period).as_secs_f64();
    if span >= 1.0 {
        let (lo, hi) = h
            .period_ms
            .iter()
            .fold((f32::MAX, 0.0f32), |(l, u), &m| (l.min(m), u.max(m)));
        let line = format!(
            "{:.2} s: {} frames, {:.1} fps, frame {:.2} ms median (min {lo:.2}, max {hi:.2})",
            now.duration_since(h.first).as_secs_f64(),
            h.period_frames,
            h.period_frames as f64 / span,
            median(&mut h.period_ms),
        );
        h.period = now;
        h.period_frames = 0;
        h.period_ms.clear();
        drop(g);
        say(&line);
    }
}

/// Print the run's summary (once).
pub(crate) fn finish() {
    let mut g = HUD.lock().unwrap_or_else(|e| e.into_inner());
    let Some(mut h) = g.take() else { return };
    drop(g);
    let secs = h.last.duration_since(h.first).as_secs_f64();
    // Frames after the first over the time since it: the rate the frame times give.
    let fps = if secs > 0.0 {
        (h.frames - 1) as f64 / secs
    } else {
        0.0
    };
    say(&format!(
        "total: {} frames in {secs:.2} s, {fps:.1} fps, frame {:.2} ms median",
        h.frames,
        median(&mut h.all_ms)
    ));
}

extern "C" fn at_exit() {
    // Never unwind into libc's exit.
    let _ = std::panic::catch_unwind(finish);
}

/// Register the summary with `atexit`, once, with the library pinned in memory.
fn summary_at_exit() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // SAFETY: Dl_info is plain C data, for which all zeros is a valid value.
        let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
        // SAFETY: dladdr only reads the address; info is a valid out-parameter.
        let ok = unsafe { libc::dladdr(at_exit as *const libc::c_void, &mut info) };
        if ok == 0 || info.dli_fname.is_null() {
            return;
        }
        // SAFETY: dli_fname names this loaded object; RTLD_NOLOAD maps nothing new and
        // RTLD_NODELETE keeps it mapped past a dlclose, so the handler stays valid.
        let h = unsafe {
            libc::dlopen(
                info.dli_fname,
                libc::RTLD_LAZY | libc::RTLD_NOLOAD | libc::RTLD_NODELETE,
            )
        };
        if !h.is_null() {
            // SAFETY: at_exit is an extern "C" fn of this pinned library.
            unsafe { libc::atexit(at_exit) };
        }
    });
}
