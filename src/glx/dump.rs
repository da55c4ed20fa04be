//! Frames for `softgl run --dump DIR --frames N`: the runner sets `SOFTGL_DUMP_DIR` and
//! `SOFTGL_FRAMES`, and every frame the program presents is counted here (and reported
//! by `SOFTGL_HUD=fps`, see `hud`).
//!
//! A frame is presented when a window shows a new picture: glXSwapBuffers on a
//! double-buffered window, and the program's glFlush/glFinish that show a
//! single-buffered window or a double-buffered one drawn through its front buffer. The
//! flush GLX does itself when a context stops being current (glXMakeCurrent to another
//! window, as GLUT does between its windows) shows the window too but is no frame: it
//! shows nothing new that the program finished. For an OSMesa context a frame is every glFlush/glFinish: the moment the
//! caller's buffer is brought up to date. Pixmaps and pbuffers show nothing, so they
//! present no frames.
//!
//! With `SOFTGL_DUMP_DIR` each frame is written as `DIR/frame-00001.png`, … (RGB, top
//! row first, numbered across all contexts and windows of the process). With
//! `SOFTGL_FRAMES=N` the process ends with status 0 right after frame N is shown and
//! written: C stdio is flushed and `_exit(0)` called. Not `exit`: the program's atexit
//! handlers and the thread-local destructors it runs could call back into GL while the
//! presenting context is held.

use std::path::PathBuf;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::framebuffer::{Framebuffer, Rgba8};
use crate::tools::images::Img;

struct Settings {
    dir: Option<PathBuf>,
    frames: Option<u64>,
}

impl Settings {
    /// Whether frames are counted at all: dumped, limited, or shown by `SOFTGL_HUD`.
    fn active(&self) -> bool {
        self.dir.is_some() || self.frames.is_some() || super::hud::enabled()
    }
}

fn settings() -> &'static Settings {
    static S: OnceLock<Settings> = OnceLock::new();
    S.get_or_init(|| Settings {
        dir: std::env::var_os("SOFTGL_DUMP_DIR")
            .filter(|d| !d.is_empty())
            .map(PathBuf::from),
        frames: std::env::var("SOFTGL_FRAMES")
            .ok()
            .and_then(|n| n.trim().parse().ok())
            .filter(|&n| n > 0),
    })
}

/// Frames presented so far by the whole process.
static PRESENTED: AtomicU64 = AtomicU64::new(0);

thread_local! {
    /// Inside the program's glFlush/glFinish.
    static PROGRAM_FLUSH: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Run `present` as the program's own glFlush/glFinish.
pub(crate) fn program_flush(present: impl FnOnce()) {
    let was = PROGRAM_FLUSH.replace(true);
    present();
    PROGRAM_FLUSH.set(was);
}

/// A GLX drawable showed `fb` at a swap or a flush: a frame unless the drawable is a
/// GLX pixmap or pbuffer, or the flush was not the program's.
pub(crate) fn glx_presented(t: &super::present::Target, fb: &Framebuffer, swap: bool) {
    if !settings().active() || !t.on_screen {
        return;
    }
    if !swap && !PROGRAM_FLUSH.get() {
        return;
    }
    let pixmap = super::drawables()
        .as_ref()
        .and_then(|m| m.get(&(t.dpy as usize, t.drawable)))
        .is_some_and(|r| r.kind == super::Kind::GlxPixmap);
    if !pixmap {
        frame(fb);
    }
}

/// An OSMesa context brought the caller's buffer up to date.
pub(crate) fn osmesa_presented(fb: &Framebuffer) {
    if settings().active() {
        frame(fb);
    }
}

fn frame(fb: &Framebuffer) {
    let s = settings();
    let n = PRESENTED.fetch_add(1, Ordering::SeqCst) + 1;
    if super::hud::enabled() {
        super::hud::frame();
    }
    if let Some(dir) = &s.dir {
        let path = dir.join(format!("frame-{n:05}.png"));
        if let Err(e) = image_of(fb).save_png(&path) {
            // Once is enough: a folder that cannot be written stays so.
            static TOLD: std::sync::Once = std::sync::Once::new();
            TOLD.call_once(|| eprintln!("softgl: frame dump: {e}"));
        }
    }
    if s.frames.is_some_and(|last| n >= last) {
        // _exit skips atexit: the HUD's summary goes out first.
        super::hud::finish();
        // SAFETY: fflush(NULL) flushes every C stream; _exit ends the process at once.
        unsafe {
            libc::fflush(std::ptr::null_mut());
            libc::_exit(0);
        }
    }
}

/// The colour buffer as an RGB image, top row first.
fn image_of(fb: &Framebuffer) -> Img {
    let (w, h) = (fb.width.max(0) as usize, fb.height.max(0) as usize);
    let mut rgb = Vec::with_capacity(w * h * 3);
    let mut row: Vec<Rgba8> = vec![[0; 4]; w];
    for y in (0..h as i32).rev() {
        fb.color_row(y, &mut row);
        rgb.extend(row.iter().flat_map(|p| [p[0], p[1], p[2]]));
    }
    Img {
        width: w as u32,
        height: h as u32,
        rgb,
    }
}
