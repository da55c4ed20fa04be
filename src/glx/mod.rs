//! The GLX front end: GLX 1.4 implemented in the client, as Mesa's old Xlib driver was.
//! No server-side GLX is used: visuals are the X server's own, the buffers behind them
//! are softgl's, and frames reach the window through XShmPutImage or XPutImage. Xlib
//! is found at run time in the calling process (`xlib.rs`), so the library still loads
//! where there is no X. Errors reach the program's X error handler as a GLX server's
//! error replies would, with the server's GLX error base when it has the extension.
//!
//! A drawable's buffers belong to the drawable (`Home`): windows (bare X windows too),
//! GLX pixmaps and pbuffers keep theirs while no context is bound to them, and every
//! context bound to one draws into the same buffers, whichever thread it is current
//! on, so a pbuffer's pixels outlive a switch to another drawable and several contexts
//! can build one frame.
//!
//! Swap control (GLX_EXT/MESA/SGI_swap_control) is not offered: there is no retrace
//! to pace glXSwapBuffers to (an Xvfb has none either), so a swap interval could only
//! be an invented sleep; programs that look for the extensions run unthrottled, and
//! glXGetProcAddress finds none of their functions.
#![allow(non_snake_case, non_upper_case_globals, clippy::missing_safety_doc)]

pub mod config;
pub mod consts;
pub(crate) mod dump;
pub(crate) mod hud;
pub mod names;
pub mod present;
pub mod vendor;
pub mod xfont;
pub mod xlib;

use std::cell::RefCell;
use std::collections::HashMap;
use std::ffi::{CStr, c_char, c_int, c_uint, c_ulong};
use std::sync::{Arc, Mutex, MutexGuard};
use std::thread::ThreadId;

use crate::context::{self, Context, ContextRef};
use crate::framebuffer::Framebuffer;
use config::{Config, Request};
use consts::*;
use present::Target;
use xlib::*;

pub type GLXContext = *mut GlxContext;
pub type GLXFBConfig = *const Config;
pub type GLXDrawable = XID;
pub type GLXPixmap = XID;
pub type GLXWindow = XID;
pub type GLXPbuffer = XID;
pub type GLXContextID = XID;
pub type GLXextFuncPtr = Option<unsafe extern "C" fn()>;

// ---- GLX protocol numbers, for the error events (glxproto.h) ----
const X_GLXCreateContext: u8 = 3;
const X_GLXDestroyContext: u8 = 4;
const X_GLXMakeCurrent: u8 = 5;
const X_GLXIsDirect: u8 = 6;
const X_GLXCopyContext: u8 = 10;
const X_GLXSwapBuffers: u8 = 11;
const X_GLXUseXFont: u8 = 12;
const X_GLXCreateGLXPixmap: u8 = 13;
const X_GLXDestroyGLXPixmap: u8 = 15;
const X_GLXCreatePixmap: u8 = 22;
const X_GLXDestroyPixmap: u8 = 23;
const X_GLXCreateNewContext: u8 = 24;
const X_GLXQueryContext: u8 = 25;
const X_GLXMakeContextCurrent: u8 = 26;
const X_GLXCreatePbuffer: u8 = 27;
const X_GLXDestroyPbuffer: u8 = 28;
const X_GLXGetDrawableAttributes: u8 = 29;
const X_GLXChangeDrawableAttributes: u8 = 30;
const X_GLXCreateWindow: u8 = 31;
const X_GLXDestroyWindow: u8 = 32;
const X_GLXCreateContextAttribsARB: u8 = 34;

// GLX errors, added to the error base.
const GLXBadContext: u8 = 0;
const GLXBadContextState: u8 = 1;
const GLXBadDrawable: u8 = 2;
const GLXBadPixmap: u8 = 3;
const GLXBadCurrentWindow: u8 = 5;
const GLXBadFBConfig: u8 = 9;
const GLXBadPbuffer: u8 = 10;
const GLXBadWindow: u8 = 12;
const GLXBadProfileARB: u8 = 13;

/// Error base used when the server has no GLX extension of its own: the top of the
/// extension error range, so it cannot be mistaken for a core X error.
const OWN_ERROR_BASE: c_int = 256 - 14;
const OWN_EVENT_BASE: c_int = 128 - 2;

pub const VENDOR: &CStr = c"softgl";
pub const VERSION: &CStr = c"1.4";
/// Only extensions whose every entry point and token works.
pub const EXTENSIONS: &CStr = c"GLX_ARB_create_context GLX_ARB_create_context_profile GLX_ARB_get_proc_address GLX_ARB_multisample GLX_EXT_visual_info GLX_EXT_visual_rating";

/// The GLX handle C programs hold.
pub struct GlxContext {
    ctx: ContextRef,
    dpy: usize,
    config: &'static Config,
    render_type: c_int,
    /// The thread it is current on.
    thread: Mutex<Option<ThreadId>>,
}

/// Live contexts by handle address; a handle's Arc keeps the context alive while it is
/// current even after glXDestroyContext (spec 3.3.7).
static CONTEXTS: Mutex<Option<HashMap<usize, Arc<GlxContext>>>> = Mutex::new(None);

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

fn lookup_context(h: GLXContext) -> Option<Arc<GlxContext>> {
    lock(&CONTEXTS).as_ref()?.get(&(h as usize)).cloned()
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Kind {
    /// An X window named directly (GLX 1.2's glXMakeCurrent).
    Window,
    GlxWindow,
    GlxPixmap,
    Pbuffer,
}

struct DrawableRec {
    kind: Kind,
    config: &'static Config,
    /// Pbuffers: their size, and the X pixmap that reserves their XID.
    width: i32,
    height: i32,
    reserved: Pixmap,
    /// The X window or pixmap behind a GLXWindow or GLXPixmap (whose own XID is
    /// `reserved`), a bare window's own id, 0 for a pbuffer.
    x: Drawable,
    preserved: bool,
    largest: bool,
    event_mask: c_ulong,
    /// The drawable's buffers.
    home: Arc<Home>,
}

/// The buffers of one drawable (colour, depth, stencil, accumulation), shared by every
/// context bound to it: parked here while no context holds them, else in the window
/// framebuffer of the one context that drew last. Another context bound to the
/// drawable, on any thread, takes them over at its next command (`reclaim`), so all
/// of them draw into the same buffers, as with a server's drawable.
///
/// Locks are taken in one order: the slot, then a context.
pub struct Home {
    /// The address of the holding context's mutex (its `Target::token`), 0 when parked.
    holder: std::sync::atomic::AtomicUsize,
    slot: Mutex<Slot>,
}

struct Slot {
    parked: Option<Framebuffer>,
    holder: std::sync::Weak<Mutex<Context>>,
}

impl Home {
    fn new(parked: Option<Framebuffer>) -> Arc<Home> {
        Arc::new(Home {
            holder: Default::default(),
            slot: Mutex::new(Slot {
                parked,
                holder: std::sync::Weak::new(),
            }),
        })
    }

    /// A home no drawable has (a Target's until MakeCurrent sets it).
    pub fn detached() -> Arc<Home> {
        Home::new(None)
    }

    /// Whether the context of `token` holds the buffers now.
    pub fn held_by(&self, token: usize) -> bool {
        self.holder.load(std::sync::atomic::Ordering::Acquire) == token
    }
}

fn token(ctx: &ContextRef) -> usize {
    Arc::as_ptr(ctx) as usize
}

/// Give `ctx` the buffers of `home`: from where they are parked, else from the
/// context holding them (which gets them back at its own next command), else fresh
/// ones of the context's visual. No context lock may be held by the caller.
fn acquire(home: &Home, ctx: &ContextRef) {
    use std::sync::atomic::Ordering;
    let mut slot = lock(&home.slot);
    if home.holder.load(Ordering::Acquire) == token(ctx) {
        return;
    }
    let fb = slot.parked.take().or_else(|| {
        let h = slot.holder.upgrade().filter(|h| !Arc::ptr_eq(h, ctx))?;
        let mut hc = lock(&h);
        hc.flush();
        let v = hc.visual;
        Some(std::mem::replace(
            hc.window_fb_mut(),
            Framebuffer::new(0, 0, v.depth_bits, v.stencil_bits),
        ))
    });
    let mut c = lock(ctx);
    c.flush();
    let v = c.visual;
    *c.window_fb_mut() = fb.unwrap_or_else(|| {
        Framebuffer::new(0, 0, v.depth_bits, v.stencil_bits)
            .with_accum(v.accum_bits)
            .with_scale(v.scale)
    });
    // A double-buffered context draws and reads BACK from its first binding on
    // (spec 4.2.1, 4.3.2); later the buffers follow its own glDrawBuffer and
    // glReadBuffer, whichever context drew to them before.
    let double = c.glx_target.as_ref().is_some_and(|t| t.double_buffered);
    let first = !c.sized;
    let kept = (c.state.color.draw_buffer, c.state.pixels.read_buffer);
    if double && !c.window_fb().has_back() {
        c.make_double_buffered();
        if !first {
            (c.state.color.draw_buffer, c.state.pixels.read_buffer) = kept;
        }
    } else if double && first {
        c.state.color.draw_buffer = crate::gl::GL_BACK;
        c.state.pixels.read_buffer = crate::gl::GL_BACK;
    }
    c.sync_color_buffers();
    if !first {
        // Other buffers: the derived drawing state is rebuilt for them.
        let (w, h) = c.window_fb().pixel_size();
        if c.resize(w.max(1), h.max(1)).is_err() {
            c.error(crate::gl::GL_OUT_OF_MEMORY);
        }
    }
    slot.holder = Arc::downgrade(ctx);
    home.holder.store(token(ctx), Ordering::Release);
}

/// Put the buffers `ctx` holds back into their drawable's home (when it is let go).
/// `present` shows pending single-buffered drawing first (not at a thread's exit,
/// when the Display may be gone).
fn park(ctx: &ContextRef, show: bool) {
    let Some(home) = lock(ctx).glx_target.as_ref().map(|t| t.home.clone()) else {
        return;
    };
    let mut slot = lock(&home.slot);
    let mut c = lock(ctx);
    if show && home.held_by(token(ctx)) {
        present(&mut c, Moment::Flush);
    }
    if let Some(mut t) = c.glx_target.take()
        && show
    {
        t.release();
    }
    if home.held_by(token(ctx)) {
        c.flush();
        let v = c.visual;
        slot.parked = Some(std::mem::replace(
            c.window_fb_mut(),
            Framebuffer::new(0, 0, v.depth_bits, v.stencil_bits),
        ));
        slot.holder = std::sync::Weak::new();
        home.holder.store(0, std::sync::atomic::Ordering::Release);
    }
}

/// Called by `context::with_current` when the current context's drawable buffers
/// were taken by another context: take them back.
pub fn reclaim(ctx: &ContextRef) {
    let home = lock(ctx).glx_target.as_ref().map(|t| t.home.clone());
    if let Some(home) = home {
        acquire(&home, ctx);
    }
}

/// Lock a GLX context for a GLX command that draws or shows, with its drawable's
/// buffers in it.
fn lock_bound(gc: &GlxContext) -> MutexGuard<'_, Context> {
    reclaim(&gc.ctx);
    lock(&gc.ctx)
}

static DRAWABLES: Mutex<Option<HashMap<(usize, XID), DrawableRec>>> = Mutex::new(None);

fn drawables() -> MutexGuard<'static, Option<HashMap<(usize, XID), DrawableRec>>> {
    lock(&DRAWABLES)
}

/// This thread's current GLX binding.
#[derive(Clone)]
struct Current {
    handle: usize,
    gc: Arc<GlxContext>,
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
}

thread_local! {
    static CURRENT: RefCell<Option<Current>> = const { RefCell::new(None) };
    static EXIT: ExitGuard = const { ExitGuard(RefCell::new(None)) };
}

/// A thread that ends with a context current lets go of it, so another thread may
/// make it current (X is not touched: the Display may be gone by then).
struct ExitGuard(RefCell<Option<Arc<GlxContext>>>);

impl Drop for ExitGuard {
    fn drop(&mut self) {
        if let Some(gc) = self.0.borrow_mut().take() {
            // The drawable keeps what was drawn, for the contexts still bound to it.
            park(&gc.ctx, false);
            *lock(&gc.thread) = None;
        }
    }
}

fn set_exit_guard(gc: Option<Arc<GlxContext>>) {
    let _ = EXIT.try_with(|e| *e.0.borrow_mut() = gc);
}

/// The GLX binding, if the thread's current GL context is still the GLX one (an
/// OSMesaMakeCurrent in between replaces it).
fn current() -> Option<Current> {
    // try_with: at process exit (atexit handlers such as freeglut's) the thread's
    // storage may be gone; there is no binding then.
    let cur = CURRENT.try_with(|c| c.borrow().clone()).ok()??;
    let gl = context::current()?;
    Arc::ptr_eq(&gl, &cur.gc.ctx).then_some(cur)
}

fn guard<R>(default: R, f: impl FnOnce() -> R) -> R {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or(default)
}

/// Displays whose closing softgl hears of (XESetCloseDisplay on an extension number of
/// its own, the hook Xlib gives GLX implementations).
static WATCHED: Mutex<Vec<usize>> = Mutex::new(Vec::new());

/// Ask Xlib to tell softgl when `dpy` closes. Everything softgl keeps by Display address
/// (drawables and their buffers, configs, chosen visuals, GLX's codes) belongs to that
/// connection: a program that closes its Display and opens another often gets the same
/// address back, and the same XIDs for its new windows (piglit does, when its -fbo
/// framework falls back to a window), which must not find the old buffers.
pub(crate) fn watch_display(x: &Xlib, dpy: *mut Display) {
    if dpy.is_null() {
        return;
    }
    let mut w = lock(&WATCHED);
    if w.contains(&(dpy as usize)) {
        return;
    }
    // SAFETY: live Display (checked not NULL; every caller has the program's Display).
    let codes = unsafe { (x.XAddExtension)(dpy) };
    if codes.is_null() {
        return;
    }
    // SAFETY: XAddExtension returned this display's new extension record.
    let ext = unsafe { (*codes).extension };
    // SAFETY: live Display, the extension number Xlib just gave; the hook has the
    // signature Xlibint.h declares.
    unsafe { (x.XESetCloseDisplay)(dpy, ext, Some(display_closed)) };
    w.push(dpy as usize);
}

/// XCloseDisplay's hook: forget what belonged to the connection. A context still bound
/// to one of its drawables keeps the buffers (they are shared), but no new binding finds
/// them.
unsafe extern "C" fn display_closed(dpy: *mut Display, _codes: *mut XExtCodes) -> c_int {
    guard((), || {
        let key = dpy as usize;
        lock(&WATCHED).retain(|&d| d != key);
        if let Some(m) = drawables().as_mut() {
            m.retain(|k, _| k.0 != key);
        }
        if let Some(m) = lock(&CHOSEN).as_mut() {
            m.retain(|k, _| k.0 != key);
        }
        if let Some(m) = lock(&CODES).as_mut() {
            m.remove(&key);
        }
        config::forget_display(key);
    });
    0
}

/// GLX's (major opcode, error base, event base) on each display.
type Codes = (u8, c_int, c_int);
static CODES: Mutex<Option<HashMap<usize, Codes>>> = Mutex::new(None);

/// (major opcode, error base, event base) of GLX on this display.
fn codes(x: &Xlib, dpy: *mut Display) -> (u8, c_int, c_int) {
    if let Some(c) = lock(&CODES).as_ref().and_then(|m| m.get(&(dpy as usize))) {
        return *c;
    }
    let (mut op, mut ev, mut er) = (0, 0, 0);
    // SAFETY: live Display (every caller checked it is not NULL); out-pointers are locals.
    let has = unsafe { (x.XQueryExtension)(dpy, c"GLX".as_ptr(), &mut op, &mut ev, &mut er) };
    let c = if has != 0 {
        (op as u8, er, ev)
    } else {
        (0, OWN_ERROR_BASE, OWN_EVENT_BASE)
    };
    lock(&CODES)
        .get_or_insert_with(HashMap::new)
        .insert(dpy as usize, c);
    c
}

/// Report a core X error (BadValue, BadMatch …) of a GLX request.
fn x_error(dpy: *mut Display, code: u8, minor: u8, resource: XID) {
    let Some(x) = xlib() else { return };
    if dpy.is_null() {
        return;
    }
    let (major, _, _) = codes(x, dpy);
    // SAFETY: live Display.
    unsafe { send_error(x, dpy, code, major, minor, resource) };
}

/// Report a GLX error (GLXBadContext …), offset by the error base.
fn glx_error(dpy: *mut Display, glx_code: u8, minor: u8, resource: XID) {
    let Some(x) = xlib() else { return };
    if dpy.is_null() {
        return;
    }
    let (major, base, _) = codes(x, dpy);
    // SAFETY: live Display.
    unsafe {
        send_error(
            x,
            dpy,
            (base + glx_code as c_int) as u8,
            major,
            minor,
            resource,
        )
    };
}

/// Geometry of an X drawable: (width, height, depth), or None (with the X error caught)
/// when it is not one.
pub(crate) fn geometry(x: &Xlib, dpy: *mut Display, d: Drawable) -> Option<(i32, i32, i32)> {
    if d == 0 {
        return None;
    }
    let (mut root, mut gx, mut gy, mut w, mut h, mut bw, mut depth) = (0, 0, 0, 0, 0, 0, 0);
    // SAFETY: live Display; every out-pointer is a local; a bad XID only raises an
    // X error, which `trapped` catches.
    let (ok, err) = unsafe {
        trapped(x, dpy, || {
            (x.XGetGeometry)(
                dpy, d, &mut root, &mut gx, &mut gy, &mut w, &mut h, &mut bw, &mut depth,
            )
        })
    };
    (ok != 0 && err.is_none()).then_some((w as i32, h as i32, depth as i32))
}

// ---- presenting ----

/// When the colour buffer is shown.
#[derive(Clone, Copy, PartialEq)]
pub enum Moment {
    /// glFlush, glFinish, glXWaitGL, releasing the context.
    Flush,
    /// glXSwapBuffers.
    Swap,
}

/// The one place where softgl's colour buffer reaches the drawable: the front buffer
/// is what the window shows. Single-buffered drawables show it at every flush;
/// double-buffered ones exchange back and front at a swap, and show the front buffer
/// at a flush too when drawing went to it (glDrawBuffer(GL_FRONT), spec 4.2.1).
pub(crate) fn present(c: &mut Context, at: Moment) {
    c.flush();
    let Some(double) = c.glx_target.as_ref().map(|t| t.double_buffered) else {
        return;
    };
    let to_front = matches!(
        c.state.color.draw_buffer,
        crate::gl::GL_FRONT
            | crate::gl::GL_FRONT_LEFT
            | crate::gl::GL_LEFT
            | crate::gl::GL_FRONT_AND_BACK
    );
    let show = match at {
        Moment::Swap => {
            if double {
                c.swap_buffers();
            }
            true
        }
        Moment::Flush => !double || to_front,
    };
    if show && let Some(mut t) = c.glx_target.take() {
        // A window destroyed while current (glXSwapBuffers checked already) shows
        // nothing: drawing into it must not become an X error.
        let gone = at == Moment::Flush
            && t.on_screen
            && xlib().is_none_or(|x| geometry(x, t.dpy, t.drawable).is_none());
        if !gone {
            // A multisample window shows its resolve.
            let fb = c.window_fb();
            let resolved = (fb.scale > 1).then(|| fb.resolved_front());
            let fb = resolved.as_ref().unwrap_or(fb);
            t.show(fb);
            dump::glx_presented(&t, fb, at == Moment::Swap);
        }
        c.glx_target = Some(t);
    }
}

/// Called from `Context::present` (glFlush/glFinish).
pub fn at_flush(c: &mut Context) {
    present(c, Moment::Flush);
}

// ---- making current ----

/// Let go of this thread's current context: show what single-buffered drawing is
/// pending, give the drawable back its buffers, clear the thread's binding.
fn release_current() {
    let Some(cur) = CURRENT.try_with(|c| c.borrow_mut().take()).ok().flatten() else {
        return;
    };
    park(&cur.gc.ctx, true);
    *lock(&cur.gc.thread) = None;
    set_exit_guard(None);
    if context::current().is_some_and(|c| Arc::ptr_eq(&c, &cur.gc.ctx)) {
        context::set_current(None);
    }
}

/// A context of config `b` may draw to a drawable made for config `a` (GLX 1.4 §2.1,
/// "compatible"): the same screen and the same X colour layout. The ancillary buffers
/// and double buffering are softgl's, and follow the context, as Mesa's Xlib driver
/// lets them: softgl's configs share the X server's visuals (several per visual), so a
/// program that maps a visual back to a config by GLX_VISUAL_ID must still get a
/// drawable its context can use.
fn compatible(a: &Config, b: &Config) -> bool {
    a.screen == b.screen
        && a.visual.depth == b.visual.depth
        && (a.visual.red_mask, a.visual.green_mask, a.visual.blue_mask)
            == (b.visual.red_mask, b.visual.green_mask, b.visual.blue_mask)
}

/// The X drawable behind GLX drawable `d`: a GLXWindow's window, a GLXPixmap's
/// pixmap, else `d` itself.
fn x_of(dpy: *mut Display, d: GLXDrawable) -> Drawable {
    drawables()
        .as_ref()
        .and_then(|m| m.get(&(dpy as usize, d)))
        .filter(|r| matches!(r.kind, Kind::GlxWindow | Kind::GlxPixmap))
        .map_or(d, |r| r.x)
}

/// A new XID of this client for a GLX drawable, reserved by a 1×1 pixmap so that it
/// cannot clash with any other resource; 0 when the server refuses.
fn reserve_xid(x: &Xlib, dpy: *mut Display, c: &Config) -> XID {
    // SAFETY: live Display; the root window of the config's screen.
    unsafe {
        let root = (x.XRootWindow)(dpy, c.screen);
        (x.XCreatePixmap)(dpy, root, 1, 1, c.visual.depth as c_uint)
    }
}

/// Free the pixmap that reserved a GLX drawable's XID.
fn free_reserved(x: &Xlib, dpy: *mut Display, id: XID) {
    if !dpy.is_null() && id != 0 {
        // SAFETY: a pixmap reserve_xid made on this live Display.
        unsafe { (x.XFreePixmap)(dpy, id) };
    }
}

/// What MakeCurrent learns about a drawable.
struct Bind {
    kind: Kind,
    width: i32,
    height: i32,
    home: Arc<Home>,
}

/// Find `d` as a GLX drawable of `dpy` for a context of config `cfg`, or the error to
/// report.
fn resolve(x: &Xlib, dpy: *mut Display, d: GLXDrawable, cfg: &'static Config) -> Result<Bind, u8> {
    let known = drawables()
        .as_ref()
        .and_then(|m| m.get(&(dpy as usize, d)))
        .map(|r| (r.kind, r.config, r.width, r.height));
    if let Some((kind, rc, w, h)) = known {
        if !compatible(rc, cfg) {
            return Err(BadMatch);
        }
        let (w, h) = if kind == Kind::Pbuffer {
            (w, h)
        } else {
            let (w, h, _) = geometry(x, dpy, x_of(dpy, d)).ok_or(128 + GLXBadDrawable)?;
            (w, h)
        };
        let home = drawables()
            .as_ref()
            .and_then(|m| m.get(&(dpy as usize, d)))
            .map(|r| r.home.clone())
            .ok_or(128 + GLXBadDrawable)?;
        return Ok(Bind {
            kind,
            width: w,
            height: h,
            home,
        });
    }
    // A bare X window: its depth must be the visual's.
    let (w, h, depth) = geometry(x, dpy, d).ok_or(128 + GLXBadDrawable)?;
    if depth != cfg.visual.depth {
        return Err(BadMatch);
    }
    // Its buffers are kept for it from now on; those of bare windows that are gone
    // are dropped (X tells GLX nothing when a window is destroyed).
    let bare: Vec<XID> = drawables().as_ref().map_or(Vec::new(), |m| {
        m.iter()
            .filter(|(k, r)| k.0 == dpy as usize && r.kind == Kind::Window)
            .map(|(k, _)| k.1)
            .collect()
    });
    for w in bare {
        if geometry(x, dpy, w).is_none() {
            remove_drawable(dpy, w, &[Kind::Window]);
        }
    }
    let mut rec = record(Kind::Window, cfg);
    rec.x = d;
    let home = rec.home.clone();
    add_drawable(dpy, d, rec);
    Ok(Bind {
        kind: Kind::Window,
        width: w,
        height: h,
        home,
    })
}

/// glXMakeCurrent / glXMakeContextCurrent.
fn make_current(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    h: GLXContext,
    minor: u8,
) -> c_int {
    let Some(x) = xlib() else { return 0 };
    if CURRENT.try_with(|_| ()).is_err() {
        // The thread is exiting: nothing can be bound any more.
        return 0;
    }
    watch_display(x, dpy);
    if h.is_null() {
        if draw != 0 || read != 0 {
            x_error(dpy, BadMatch, minor, draw);
            return 0;
        }
        release_current();
        return 1;
    }
    if dpy.is_null() {
        return 0;
    }
    // A context destroyed while current lives until released, and may be bound again
    // meanwhile by the thread it is current on.
    let gc =
        lookup_context(h).or_else(|| current().filter(|c| c.handle == h as usize).map(|c| c.gc));
    let Some(gc) = gc else {
        glx_error(dpy, GLXBadContext, minor, h as XID);
        return 0;
    };
    if draw == 0 || read == 0 || gc.dpy != dpy as usize {
        x_error(dpy, BadMatch, minor, draw);
        return 0;
    }
    let me = std::thread::current().id();
    if lock(&gc.thread).is_some_and(|t| t != me) {
        x_error(dpy, BadAccess, minor, h as XID);
        return 0;
    }
    // Binding the same drawables again only follows the window's size.
    if let Some(cur) = current()
        && cur.handle == h as usize
        && cur.draw == draw
        && cur.dpy == dpy
    {
        let _ = CURRENT.try_with(|c| {
            if let Some(c) = c.borrow_mut().as_mut() {
                c.read = read;
            }
        });
        follow_size(x, &cur);
        return 1;
    }
    // Everything is checked before the old binding is let go: a failed MakeCurrent
    // leaves the previous context and drawables current (spec 3.3.7).
    let report = |code: u8, d: GLXDrawable| {
        if code >= 128 {
            glx_error(dpy, code - 128, minor, d);
        } else {
            x_error(dpy, code, minor, d);
        }
    };
    let bind = match resolve(x, dpy, draw, gc.config) {
        Ok(b) => b,
        Err(code) => {
            report(code, draw);
            return 0;
        }
    };
    if read != draw {
        // The read drawable must exist too; reads come from the draw drawable's
        // buffers (softgl's context has one framebuffer).
        if let Err(code) = resolve(x, dpy, read, gc.config) {
            report(code, read);
            return 0;
        }
    }
    release_current();
    {
        let on_screen = bind.kind != Kind::Pbuffer;
        let double = gc.config.double_buffer && matches!(bind.kind, Kind::Window | Kind::GlxWindow);
        let mut target = Target::new(dpy, x_of(dpy, draw), gc.config.visual, on_screen, double);
        target.home = bind.home.clone();
        target.token = token(&gc.ctx);
        let old = lock(&gc.ctx).glx_target.replace(target);
        if let Some(mut t) = old {
            t.release();
        }
        // A double-buffered drawable gets a back buffer, which GL_BACK then names.
        acquire(&bind.home, &gc.ctx);
        // No memory for the drawable's buffers: BadAlloc (GLX 1.4, 3.3.7), and the
        // context is let go again rather than left current without them.
        if lock(&gc.ctx)
            .resize(bind.width.max(1), bind.height.max(1))
            .is_err()
        {
            park(&gc.ctx, false);
            x_error(dpy, BadAlloc, minor, draw);
            return 0;
        }
    }
    *lock(&gc.thread) = Some(me);
    set_exit_guard(Some(gc.clone()));
    context::set_current(Some(gc.ctx.clone()));
    let _ = CURRENT.try_with(|c| {
        *c.borrow_mut() = Some(Current {
            handle: h as usize,
            gc: gc.clone(),
            dpy,
            draw,
            read,
        })
    });
    1
}

/// The size of the thread's draw drawable as the server has it now: `Some(None)` for a
/// pbuffer (its size never changes), None when the drawable is gone.
fn current_size(x: &Xlib, cur: &Current) -> Option<Option<(i32, i32)>> {
    let is_pbuffer = drawables()
        .as_ref()
        .and_then(|m| m.get(&(cur.dpy as usize, cur.draw)))
        .is_some_and(|r| r.kind == Kind::Pbuffer);
    if is_pbuffer {
        return Some(None);
    }
    let (w, h, _) = geometry(x, cur.dpy, x_of(cur.dpy, cur.draw))?;
    Some(Some((w, h)))
}

/// Give the context the window's size, if it changed (a resize since the last frame).
fn resize_to(c: &mut Context, size: Option<(i32, i32)>) {
    if let Some((w, h)) = size
        && c.window_fb().pixel_size() != (w, h)
        && w > 0
        && h > 0
    {
        // Without the memory for the new size the old buffers stay (drawing is cut
        // to them) and the context records GL_OUT_OF_MEMORY.
        if c.resize(w, h).is_err() {
            c.error(crate::gl::GL_OUT_OF_MEMORY);
        }
    }
}

/// Follow the window's size; false when the window is gone.
fn follow_size(x: &Xlib, cur: &Current) -> bool {
    let Some(size) = current_size(x, cur) else {
        return false;
    };
    resize_to(&mut lock(&cur.gc.ctx), size);
    true
}

// ---- entry points: queries ----

/// Write `v` through `p` when `p` is not NULL.
///
/// # Safety
/// `p` is NULL or valid for one write.
unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: per the contract.
        unsafe { p.write_unaligned(v) };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXQueryExtension(
    dpy: *mut Display,
    errorBase: *mut c_int,
    eventBase: *mut c_int,
) -> c_int {
    guard(0, || {
        let Some(x) = xlib() else { return 0 };
        if dpy.is_null() {
            return 0;
        }
        let (_, er, ev) = codes(x, dpy);
        // SAFETY: NULL or room for one int each (GLX allows NULL).
        unsafe {
            put(errorBase, er);
            put(eventBase, ev);
        }
        1
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXQueryVersion(
    dpy: *mut Display,
    major: *mut c_int,
    minor: *mut c_int,
) -> c_int {
    if dpy.is_null() || xlib().is_none() {
        return 0;
    }
    // SAFETY: NULL or room for one int each.
    unsafe {
        put(major, 1);
        put(minor, 4);
    }
    1
}

fn string(name: c_int) -> *const c_char {
    match name {
        GLX_VENDOR => VENDOR.as_ptr(),
        GLX_VERSION => VERSION.as_ptr(),
        GLX_EXTENSIONS => EXTENSIONS.as_ptr(),
        // The spec returns NULL for an unknown name; an empty string is as clear and
        // cannot crash a program that prints it.
        _ => c"".as_ptr(),
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glXQueryExtensionsString(_dpy: *mut Display, _screen: c_int) -> *const c_char {
    EXTENSIONS.as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetClientString(_dpy: *mut Display, name: c_int) -> *const c_char {
    string(name)
}

#[unsafe(no_mangle)]
pub extern "C" fn glXQueryServerString(
    _dpy: *mut Display,
    _screen: c_int,
    name: c_int,
) -> *const c_char {
    // The "server" side of GLX is softgl too.
    string(name)
}

// ---- visuals (GLX 1.2) ----

/// The config a GLX 1.2 visual stands for: the one glXChooseVisual picked for it last,
/// else double-buffered RGBA with depth and stencil (what Mesa's Xlib driver assumes
/// for a visual it did not choose).
static CHOSEN: Mutex<Option<HashMap<(usize, VisualID), usize>>> = Mutex::new(None);

fn visual_config(x: &Xlib, dpy: *mut Display, vis: *const XVisualInfo) -> Option<&'static Config> {
    if dpy.is_null() || vis.is_null() {
        return None;
    }
    // SAFETY: the program passes an XVisualInfo (from glXChooseVisual or XGetVisualInfo).
    let v = unsafe { vis.read_unaligned() };
    let configs = config::configs(x, dpy, v.screen);
    let mut of_visual = configs.iter().filter(|c| c.visual.visualid == v.visualid);
    if let (Some(only), None) = (of_visual.next(), of_visual.next()) {
        // The visual's own config.
        return Some(only);
    }
    if let Some(&p) = lock(&CHOSEN)
        .as_ref()
        .and_then(|m| m.get(&(dpy as usize, v.visualid)))
        && let Some(c) = configs.iter().find(|c| **c as *const Config as usize == p)
    {
        return Some(c);
    }
    configs.iter().copied().find(|c| {
        c.visual.visualid == v.visualid && c.double_buffer && c.depth == 24 && c.stencil == 8
    })
}

/// XVisualInfo for one visual id, allocated by Xlib (the caller XFrees it).
fn visual_info(x: &Xlib, dpy: *mut Display, c: &Config) -> *mut XVisualInfo {
    // SAFETY: zeroed XVisualInfo is a valid template.
    let mut t: XVisualInfo = unsafe { std::mem::zeroed() };
    t.visualid = c.visual.visualid;
    t.screen = c.screen;
    let mut n = 0;
    // SAFETY: live Display; valid template and count.
    unsafe { (x.XGetVisualInfo)(dpy, VisualIDMask | VisualScreenMask, &mut t, &mut n) }
}

/// A None-terminated list of (attribute, value) pairs, at most 2048 of them.
///
/// # Safety
/// `p` is NULL or None-terminated.
unsafe fn int_list(p: *const c_int) -> Vec<c_int> {
    let mut v = Vec::new();
    if p.is_null() {
        return v;
    }
    for i in 0..4096 {
        // SAFETY: the list is None-terminated (GLX contract); we stop at None.
        let a = unsafe { p.add(i).read_unaligned() };
        if a == 0 && i % 2 == 0 {
            break;
        }
        v.push(a);
    }
    v
}

/// glXChooseVisual's list: booleans stand alone, every other attribute is followed by
/// its value (which may be 0), up to the attribute None.
///
/// # Safety
/// `p` is NULL or such a list.
unsafe fn visual_list(p: *const c_int) -> Vec<c_int> {
    let mut v = Vec::new();
    if p.is_null() {
        return v;
    }
    let mut i = 0;
    while i < 4096 {
        // SAFETY: inside the list (GLX contract); we stop at None.
        let a = unsafe { p.add(i).read_unaligned() };
        if a == 0 {
            break;
        }
        v.push(a);
        i += 1;
        if !matches!(a, GLX_USE_GL | GLX_RGBA | GLX_DOUBLEBUFFER | GLX_STEREO) {
            // SAFETY: a valued attribute is followed by its value.
            v.push(unsafe { p.add(i).read_unaligned() });
            i += 1;
        }
    }
    v
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXChooseVisual(
    dpy: *mut Display,
    screen: c_int,
    attribList: *mut c_int,
) -> *mut XVisualInfo {
    guard(std::ptr::null_mut(), || {
        let Some(x) = xlib() else {
            return std::ptr::null_mut();
        };
        if dpy.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: NULL or a None-terminated GLX 1.2 list.
        let list = unsafe { visual_list(attribList) };
        let Some(req) = Request::from_visual_list(&list) else {
            return std::ptr::null_mut();
        };
        let Some(best) = req
            .choose(&config::configs(x, dpy, screen))
            .first()
            .copied()
        else {
            return std::ptr::null_mut();
        };
        lock(&CHOSEN).get_or_insert_with(HashMap::new).insert(
            (dpy as usize, best.visual.visualid),
            best as *const Config as usize,
        );
        visual_info(x, dpy, best)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetConfig(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    attrib: c_int,
    value: *mut c_int,
) -> c_int {
    guard(GLX_BAD_VALUE, || {
        let Some(x) = xlib() else {
            return GLX_NO_EXTENSION;
        };
        if dpy.is_null() {
            return GLX_NO_EXTENSION;
        }
        if vis.is_null() || value.is_null() {
            return GLX_BAD_VALUE;
        }
        let Some(c) = visual_config(x, dpy, vis) else {
            // Not a visual GL draws to.
            if attrib == GLX_USE_GL {
                // SAFETY: non-NULL, room for one int.
                unsafe { put(value, 0) };
                return Success;
            }
            return GLX_BAD_VISUAL;
        };
        match c.attrib(attrib) {
            // SAFETY: non-NULL, room for one int.
            Some(v) => unsafe { put(value, v) },
            None => return GLX_BAD_ATTRIBUTE,
        }
        Success
    })
}

// ---- FBConfigs (GLX 1.3) ----

/// An XFree-able array of config handles.
fn config_array(cs: &[&'static Config], n: *mut c_int) -> *mut GLXFBConfig {
    if cs.is_empty() {
        // SAFETY: NULL or room for one int.
        unsafe { put(n, 0) };
        return std::ptr::null_mut();
    }
    // SAFETY: malloc, since the program frees the array with XFree (which is free()).
    let a =
        unsafe { libc::malloc(cs.len() * std::mem::size_of::<GLXFBConfig>()) } as *mut GLXFBConfig;
    if a.is_null() {
        return a;
    }
    for (i, c) in cs.iter().enumerate() {
        // SAFETY: inside the allocation.
        unsafe { a.add(i).write(*c as *const Config) };
    }
    // SAFETY: NULL or room for one int.
    unsafe { put(n, cs.len() as c_int) };
    a
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetFBConfigs(
    dpy: *mut Display,
    screen: c_int,
    nelements: *mut c_int,
) -> *mut GLXFBConfig {
    guard(std::ptr::null_mut(), || {
        let Some(x) = xlib() else {
            return std::ptr::null_mut();
        };
        config_array(&config::configs(x, dpy, screen), nelements)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXChooseFBConfig(
    dpy: *mut Display,
    screen: c_int,
    attribList: *const c_int,
    nelements: *mut c_int,
) -> *mut GLXFBConfig {
    guard(std::ptr::null_mut(), || {
        let Some(x) = xlib() else {
            return std::ptr::null_mut();
        };
        // SAFETY: NULL or None-terminated pairs.
        let list = unsafe { int_list(attribList) };
        let pairs: Vec<(c_int, c_int)> = list
            .chunks(2)
            .map(|p| (p[0], p.get(1).copied().unwrap_or(0)))
            .collect();
        let Some(req) = Request::from_pairs(&pairs) else {
            // SAFETY: NULL or room for one int.
            unsafe { put(nelements, 0) };
            return std::ptr::null_mut();
        };
        config_array(&req.choose(&config::configs(x, dpy, screen)), nelements)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetFBConfigAttrib(
    dpy: *mut Display,
    cfg: GLXFBConfig,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    guard(GLX_BAD_VALUE, || {
        let Some(c) = config::lookup(dpy, cfg) else {
            return GLX_BAD_VALUE;
        };
        match c.attrib(attribute) {
            Some(v) if !matches!(attribute, GLX_USE_GL | GLX_RGBA) => {
                // SAFETY: NULL or room for one int.
                unsafe { put(value, v) };
                Success
            }
            _ => GLX_BAD_ATTRIBUTE,
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetVisualFromFBConfig(
    dpy: *mut Display,
    cfg: GLXFBConfig,
) -> *mut XVisualInfo {
    guard(std::ptr::null_mut(), || {
        let (Some(x), Some(c)) = (xlib(), config::lookup(dpy, cfg)) else {
            return std::ptr::null_mut();
        };
        visual_info(x, dpy, c)
    })
}

// ---- contexts ----

fn new_context(
    dpy: *mut Display,
    cfg: &'static Config,
    share: GLXContext,
    render_type: c_int,
    minor: u8,
) -> GLXContext {
    let shared = if share.is_null() {
        None
    } else {
        match lookup_context(share) {
            Some(s) if s.dpy == dpy as usize && s.config.screen == cfg.screen => {
                Some(lock(&s.ctx).shared.clone())
            }
            Some(_) => {
                x_error(dpy, BadMatch, minor, share as XID);
                return std::ptr::null_mut();
            }
            None => {
                glx_error(dpy, GLXBadContext, minor, share as XID);
                return std::ptr::null_mut();
            }
        }
    };
    let ctx = Arc::new(Mutex::new(Context::new(cfg.visual(), shared)));
    let gc = Arc::new(GlxContext {
        ctx,
        dpy: dpy as usize,
        config: cfg,
        render_type,
        thread: Mutex::new(None),
    });
    let h = Arc::as_ptr(&gc) as GLXContext;
    lock(&CONTEXTS)
        .get_or_insert_with(HashMap::new)
        .insert(h as usize, gc);
    h
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreateContext(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    shareList: GLXContext,
    _direct: c_int,
) -> GLXContext {
    guard(std::ptr::null_mut(), || {
        let Some(x) = xlib() else {
            return std::ptr::null_mut();
        };
        if dpy.is_null() {
            return std::ptr::null_mut();
        }
        let Some(c) = visual_config(x, dpy, vis) else {
            x_error(dpy, BadValue, X_GLXCreateContext, 0);
            return std::ptr::null_mut();
        };
        new_context(dpy, c, shareList, GLX_RGBA_TYPE, X_GLXCreateContext)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreateNewContext(
    dpy: *mut Display,
    cfg: GLXFBConfig,
    renderType: c_int,
    shareList: GLXContext,
    _direct: c_int,
) -> GLXContext {
    guard(std::ptr::null_mut(), || {
        let Some(c) = config::lookup(dpy, cfg) else {
            glx_error(dpy, GLXBadFBConfig, X_GLXCreateNewContext, 0);
            return std::ptr::null_mut();
        };
        match renderType {
            GLX_RGBA_TYPE => {}
            // softgl has no colour-index configs.
            GLX_COLOR_INDEX_TYPE => {
                x_error(dpy, BadMatch, X_GLXCreateNewContext, 0);
                return std::ptr::null_mut();
            }
            _ => {
                x_error(dpy, BadValue, X_GLXCreateNewContext, renderType as XID);
                return std::ptr::null_mut();
            }
        }
        new_context(dpy, c, shareList, renderType, X_GLXCreateNewContext)
    })
}

/// GL versions that exist (GLX_ARB_create_context: asking for another is BadMatch).
fn gl_version_exists(major: c_int, minor: c_int) -> bool {
    matches!(
        (major, minor),
        (1, 0..=5) | (2, 0..=1) | (3, 0..=3) | (4, 0..=6)
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXCreateContextAttribsARB(
    dpy: *mut Display,
    cfg: GLXFBConfig,
    shareContext: GLXContext,
    _direct: c_int,
    attribList: *const c_int,
) -> GLXContext {
    // SAFETY: NULL or None-terminated pairs.
    let list = unsafe { int_list(attribList) };
    guard(std::ptr::null_mut(), || {
        const REQ: u8 = X_GLXCreateContextAttribsARB;
        let Some(c) = config::lookup(dpy, cfg) else {
            glx_error(dpy, GLXBadFBConfig, REQ, 0);
            return std::ptr::null_mut();
        };
        let (mut major, mut minor, mut flags) = (1, 0, 0);
        let mut profile = GLX_CONTEXT_CORE_PROFILE_BIT_ARB;
        let mut render_type = GLX_RGBA_TYPE;
        for p in list.chunks(2) {
            let (a, v) = (p[0], p.get(1).copied().unwrap_or(0));
            match a {
                GLX_CONTEXT_MAJOR_VERSION_ARB => major = v,
                GLX_CONTEXT_MINOR_VERSION_ARB => minor = v,
                GLX_CONTEXT_FLAGS_ARB => flags = v,
                GLX_CONTEXT_PROFILE_MASK_ARB => profile = v,
                GLX_RENDER_TYPE => render_type = v,
                _ => {
                    x_error(dpy, BadValue, REQ, a as XID);
                    return std::ptr::null_mut();
                }
            }
        }
        let known_flags = GLX_CONTEXT_DEBUG_BIT_ARB | GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB;
        if flags & !known_flags != 0 {
            x_error(dpy, BadValue, REQ, flags as XID);
            return std::ptr::null_mut();
        }
        // One of core or compatibility; softgl offers no ES profile
        // (GLX_EXT_create_context_es2_profile is not listed).
        if !matches!(
            profile,
            GLX_CONTEXT_CORE_PROFILE_BIT_ARB | GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB
        ) {
            glx_error(dpy, GLXBadProfileARB, REQ, profile as XID);
            return std::ptr::null_mut();
        }
        if !gl_version_exists(major, minor)
            || (flags & GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB != 0 && major < 3)
        {
            x_error(dpy, BadMatch, REQ, 0);
            return std::ptr::null_mut();
        }
        // softgl implements GL 1.x, whose contexts are compatibility contexts (the
        // profile mask is ignored below 3.2); a later version is refused for this
        // config, as the extension says.
        if major > 1 {
            glx_error(dpy, GLXBadFBConfig, REQ, 0);
            return std::ptr::null_mut();
        }
        // As glXCreateNewContext: colour index is a render type no softgl config
        // supports (BadMatch); anything else is no render type at all (BadValue).
        match render_type {
            GLX_RGBA_TYPE => {}
            GLX_COLOR_INDEX_TYPE => {
                x_error(dpy, BadMatch, REQ, render_type as XID);
                return std::ptr::null_mut();
            }
            _ => {
                x_error(dpy, BadValue, REQ, render_type as XID);
                return std::ptr::null_mut();
            }
        }
        new_context(dpy, c, shareContext, render_type, REQ)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyContext(dpy: *mut Display, ctx: GLXContext) {
    guard((), || {
        let removed = lock(&CONTEXTS)
            .as_mut()
            .and_then(|m| m.remove(&(ctx as usize)));
        // Destroying again a context destroyed while current changes nothing.
        let pending = current().is_some_and(|c| c.handle == ctx as usize);
        if removed.is_none() && !pending {
            glx_error(dpy, GLXBadContext, X_GLXDestroyContext, ctx as XID);
        }
        // The context lives on while it is current (the binding holds an Arc).
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXMakeCurrent(
    dpy: *mut Display,
    drawable: GLXDrawable,
    ctx: GLXContext,
) -> c_int {
    guard(0, || {
        make_current(dpy, drawable, drawable, ctx, X_GLXMakeCurrent)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXMakeContextCurrent(
    dpy: *mut Display,
    draw: GLXDrawable,
    read: GLXDrawable,
    ctx: GLXContext,
) -> c_int {
    guard(0, || {
        make_current(dpy, draw, read, ctx, X_GLXMakeContextCurrent)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentContext() -> GLXContext {
    guard(std::ptr::null_mut(), || {
        current().map_or(std::ptr::null_mut(), |c| c.handle as GLXContext)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentDrawable() -> GLXDrawable {
    guard(0, || current().map_or(0, |c| c.draw))
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentReadDrawable() -> GLXDrawable {
    guard(0, || current().map_or(0, |c| c.read))
}

#[unsafe(no_mangle)]
pub extern "C" fn glXGetCurrentDisplay() -> *mut Display {
    guard(std::ptr::null_mut(), || {
        current().map_or(std::ptr::null_mut(), |c| c.dpy)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXIsDirect(dpy: *mut Display, ctx: GLXContext) -> c_int {
    guard(0, || {
        if lookup_context(ctx).is_some() {
            // Rendering happens in the client: every context is direct.
            1
        } else {
            glx_error(dpy, GLXBadContext, X_GLXIsDirect, ctx as XID);
            0
        }
    })
}

/// glXCopyContext copies the attribute groups of `mask` as glPushAttrib would save
/// them and glPopAttrib restore them.
#[unsafe(no_mangle)]
pub extern "C" fn glXCopyContext(
    dpy: *mut Display,
    src: GLXContext,
    dst: GLXContext,
    mask: c_ulong,
) {
    guard((), || {
        let (Some(s), Some(d)) = (lookup_context(src), lookup_context(dst)) else {
            let bad = if lookup_context(src).is_none() {
                src
            } else {
                dst
            };
            glx_error(dpy, GLXBadContext, X_GLXCopyContext, bad as XID);
            return;
        };
        if Arc::ptr_eq(&s, &d) || s.dpy != d.dpy || s.config.screen != d.config.screen {
            x_error(dpy, BadMatch, X_GLXCopyContext, dst as XID);
            return;
        }
        if lock(&d.thread).is_some() {
            x_error(dpy, BadAccess, X_GLXCopyContext, dst as XID);
            return;
        }
        let mask = mask as u32;
        let saved = {
            let mut c = lock(&s.ctx);
            if c.begin.is_some() {
                drop(c);
                x_error(dpy, BadMatch, X_GLXCopyContext, src as XID);
                return;
            }
            // The source's own stack and error flag are left as they were.
            let stack = std::mem::take(&mut c.attrib_stack);
            let err = c.error;
            c.push_attrib(mask);
            let saved = c.attrib_stack.pop();
            c.attrib_stack = stack;
            c.error = err;
            saved
        };
        let Some(saved) = saved else { return };
        let mut c = lock(&d.ctx);
        let stack = std::mem::take(&mut c.attrib_stack);
        let err = c.error;
        c.attrib_stack.push(saved);
        c.pop_attrib();
        c.attrib_stack = stack;
        c.error = err;
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXQueryContext(
    dpy: *mut Display,
    ctx: GLXContext,
    attribute: c_int,
    value: *mut c_int,
) -> c_int {
    guard(GLX_BAD_CONTEXT, || {
        let Some(c) = lookup_context(ctx) else {
            glx_error(dpy, GLXBadContext, X_GLXQueryContext, ctx as XID);
            return GLX_BAD_CONTEXT;
        };
        let v = match attribute {
            GLX_FBCONFIG_ID => c.config.id,
            GLX_RENDER_TYPE => c.render_type,
            GLX_SCREEN => c.config.screen,
            _ => return GLX_BAD_ATTRIBUTE,
        };
        // SAFETY: NULL or room for one int.
        unsafe { put(value, v) };
        Success
    })
}

// ---- synchronisation and swaps ----

#[unsafe(no_mangle)]
pub extern "C" fn glXWaitGL() {
    guard((), || {
        if let Some(cur) = current() {
            present(&mut lock_bound(&cur.gc), Moment::Flush);
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXWaitX() {
    guard((), || {
        if let (Some(cur), Some(x)) = (current(), xlib()) {
            // SAFETY: the current context's live Display.
            unsafe { (x.XSync)(cur.dpy, 0) };
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXSwapBuffers(dpy: *mut Display, drawable: GLXDrawable) {
    guard((), || {
        let Some(x) = xlib() else { return };
        if dpy.is_null() {
            return;
        }
        let cur = current().filter(|c| c.dpy == dpy && c.draw == drawable);
        let Some(cur) = cur else {
            // Not this thread's drawable: nothing of ours to show, but a bad XID is
            // still an error.
            let known = drawables()
                .as_ref()
                .is_some_and(|m| m.contains_key(&(dpy as usize, drawable)));
            if !known && geometry(x, dpy, drawable).is_none() {
                glx_error(dpy, GLXBadDrawable, X_GLXSwapBuffers, drawable);
            }
            return;
        };
        // A window destroyed while current is GLXBadCurrentWindow, not an X error
        // from putting an image on it.
        let Some(size) = current_size(x, &cur) else {
            glx_error(dpy, GLXBadCurrentWindow, X_GLXSwapBuffers, drawable);
            return;
        };
        let mut c = lock_bound(&cur.gc);
        present(&mut c, Moment::Swap);
        // The next frame has the window's new size.
        resize_to(&mut c, size);
    })
}

// ---- fonts ----

/// glXUseXFont: display lists `listBase ..` draw glyphs `first ..` of an X font with
/// glBitmap. Without a current context it does nothing (the spec leaves it undefined).
#[unsafe(no_mangle)]
pub extern "C" fn glXUseXFont(font: XID, first: c_int, count: c_int, listBase: c_int) {
    guard((), || {
        let (Some(x), Some(cur)) = (xlib(), current()) else {
            return;
        };
        let mut compiling = 0;
        // SAFETY: room for one integer.
        unsafe { crate::ffi::get::glGetIntegerv(crate::gl::GL_LIST_INDEX, &mut compiling) };
        if compiling != 0 {
            glx_error(cur.dpy, GLXBadContextState, X_GLXUseXFont, 0);
            return;
        }
        if current_size(x, &cur).is_none() {
            glx_error(cur.dpy, GLXBadCurrentWindow, X_GLXUseXFont, cur.draw);
            return;
        }
        // SAFETY: the current binding's live Display and its config's screen.
        let ok = unsafe {
            xfont::use_x_font(
                x,
                cur.dpy,
                cur.gc.config.screen,
                font,
                first,
                count,
                listBase,
            )
        };
        if !ok {
            // Xlib's XQueryFont swallows the server's BadFont; GLX reports it.
            x_error(cur.dpy, BadFont, X_GLXUseXFont, font);
        }
    })
}

// ---- drawables (GLX 1.3) ----

fn add_drawable(dpy: *mut Display, id: XID, rec: DrawableRec) -> bool {
    let mut g = drawables();
    let m = g.get_or_insert_with(HashMap::new);
    if m.contains_key(&(dpy as usize, id)) {
        return false;
    }
    m.insert((dpy as usize, id), rec);
    true
}

fn record(kind: Kind, config: &'static Config) -> DrawableRec {
    DrawableRec {
        kind,
        config,
        width: 0,
        height: 0,
        reserved: 0,
        x: 0,
        preserved: true,
        largest: false,
        event_mask: 0,
        home: Home::new(None),
    }
}

/// Forget a GLX drawable of `kind`; false if there is none.
fn remove_drawable(dpy: *mut Display, id: XID, kinds: &[Kind]) -> Option<DrawableRec> {
    let mut g = drawables();
    let m = g.as_mut()?;
    if !m
        .get(&(dpy as usize, id))
        .is_some_and(|r| kinds.contains(&r.kind))
    {
        return None;
    }
    m.remove(&(dpy as usize, id))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXCreateWindow(
    dpy: *mut Display,
    cfg: GLXFBConfig,
    win: Window,
    attribList: *const c_int,
) -> GLXWindow {
    guard(0, || {
        let Some(x) = xlib() else { return 0 };
        let Some(c) = config::lookup(dpy, cfg) else {
            glx_error(dpy, GLXBadFBConfig, X_GLXCreateWindow, 0);
            return 0;
        };
        // GLX 1.4 defines no attributes for windows: those given are ignored, as the X
        // server's GLX ignores them (piglit's glx-swap-event passes its config list).
        let _ = attribList;
        let Some((_, _, depth)) = geometry(x, dpy, win) else {
            // BadWindow
            x_error(dpy, 3, X_GLXCreateWindow, win);
            return 0;
        };
        if depth != c.visual.depth {
            x_error(dpy, BadMatch, X_GLXCreateWindow, win);
            return 0;
        }
        // A window has one GLXWindow at most.
        let taken = drawables().as_ref().is_some_and(|m| {
            m.iter()
                .any(|(&(d, _), r)| d == dpy as usize && r.kind == Kind::GlxWindow && r.x == win)
        });
        let id = if taken { 0 } else { reserve_xid(x, dpy, c) };
        if id == 0 {
            x_error(dpy, BadAlloc, X_GLXCreateWindow, win);
            return 0;
        }
        let mut rec = record(Kind::GlxWindow, c);
        (rec.reserved, rec.x) = (id, win);
        add_drawable(dpy, id, rec);
        id
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyWindow(dpy: *mut Display, win: GLXWindow) {
    guard((), || {
        let Some(x) = xlib() else { return };
        let Some(rec) = remove_drawable(dpy, win, &[Kind::GlxWindow]) else {
            glx_error(dpy, GLXBadWindow, X_GLXDestroyWindow, win);
            return;
        };
        free_reserved(x, dpy, rec.reserved);
        // Destroying the X window destroyed its GLXWindow already (piglit's
        // glx-window-life): that one is no longer a GLXWindow.
        if geometry(x, dpy, rec.x).is_none() {
            glx_error(dpy, GLXBadWindow, X_GLXDestroyWindow, win);
        }
    })
}

fn create_pixmap(dpy: *mut Display, c: &'static Config, pixmap: Pixmap, minor: u8) -> GLXPixmap {
    let Some(x) = xlib() else { return 0 };
    let Some((_, _, depth)) = geometry(x, dpy, pixmap) else {
        // BadPixmap
        x_error(dpy, 4, minor, pixmap);
        return 0;
    };
    if depth != c.visual.depth {
        x_error(dpy, BadMatch, minor, pixmap);
        return 0;
    }
    // Each GLXPixmap has an XID of its own: one X pixmap may have several.
    let id = reserve_xid(x, dpy, c);
    if id == 0 {
        x_error(dpy, BadAlloc, minor, pixmap);
        return 0;
    }
    let mut rec = record(Kind::GlxPixmap, c);
    (rec.reserved, rec.x) = (id, pixmap);
    add_drawable(dpy, id, rec);
    id
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXCreatePixmap(
    dpy: *mut Display,
    cfg: GLXFBConfig,
    pixmap: Pixmap,
    attribList: *const c_int,
) -> GLXPixmap {
    guard(0, || {
        let Some(c) = config::lookup(dpy, cfg) else {
            glx_error(dpy, GLXBadFBConfig, X_GLXCreatePixmap, 0);
            return 0;
        };
        // GLX 1.4 defines no attributes for pixmaps: those given are ignored, as the X
        // server's GLX ignores them (piglit's glx-swap-event passes its config list).
        let _ = attribList;
        create_pixmap(dpy, c, pixmap, X_GLXCreatePixmap)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXCreateGLXPixmap(
    dpy: *mut Display,
    vis: *mut XVisualInfo,
    pixmap: Pixmap,
) -> GLXPixmap {
    guard(0, || {
        let Some(x) = xlib() else { return 0 };
        let Some(c) = visual_config(x, dpy, vis) else {
            x_error(dpy, BadValue, X_GLXCreateGLXPixmap, 0);
            return 0;
        };
        create_pixmap(dpy, c, pixmap, X_GLXCreateGLXPixmap)
    })
}

fn destroy_pixmap(dpy: *mut Display, p: GLXPixmap, minor: u8) {
    match remove_drawable(dpy, p, &[Kind::GlxPixmap]) {
        Some(rec) => {
            if let Some(x) = xlib() {
                // SAFETY: the pixmap that reserved the GLXPixmap's XID.
                unsafe { (x.XFreePixmap)(dpy, rec.reserved) };
            }
        }
        None => glx_error(dpy, GLXBadPixmap, minor, p),
    }
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyPixmap(dpy: *mut Display, pixmap: GLXPixmap) {
    guard((), || destroy_pixmap(dpy, pixmap, X_GLXDestroyPixmap))
}

#[unsafe(no_mangle)]
pub extern "C" fn glXDestroyGLXPixmap(dpy: *mut Display, pixmap: GLXPixmap) {
    guard((), || destroy_pixmap(dpy, pixmap, X_GLXDestroyGLXPixmap))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXCreatePbuffer(
    dpy: *mut Display,
    cfg: GLXFBConfig,
    attribList: *const c_int,
) -> GLXPbuffer {
    // SAFETY: NULL or None-terminated pairs.
    let list = unsafe { int_list(attribList) };
    guard(0, || {
        const REQ: u8 = X_GLXCreatePbuffer;
        let Some(x) = xlib() else { return 0 };
        let Some(c) = config::lookup(dpy, cfg) else {
            glx_error(dpy, GLXBadFBConfig, REQ, 0);
            return 0;
        };
        let mut rec = record(Kind::Pbuffer, c);
        for p in list.chunks(2) {
            let (a, v) = (p[0], p.get(1).copied().unwrap_or(0));
            match a {
                GLX_PBUFFER_WIDTH => rec.width = v,
                GLX_PBUFFER_HEIGHT => rec.height = v,
                GLX_PRESERVED_CONTENTS => rec.preserved = v != 0,
                GLX_LARGEST_PBUFFER => rec.largest = v != 0,
                _ => {
                    x_error(dpy, BadValue, REQ, a as XID);
                    return 0;
                }
            }
        }
        if rec.width < 0 || rec.height < 0 {
            x_error(dpy, BadValue, REQ, 0);
            return 0;
        }
        let max = config::MAX_PBUFFER;
        if rec.width > max || rec.height > max {
            if !rec.largest {
                x_error(dpy, BadAlloc, REQ, 0);
                return 0;
            }
            // GLX_LARGEST_PBUFFER: the largest that fits.
            rec.width = rec.width.min(max);
            rec.height = rec.height.min(max);
        }
        // A 1×1 pixmap reserves an XID for the pbuffer, so it cannot clash with any
        // other resource of the client.
        // SAFETY: live Display; the root window of the config's screen.
        let id = unsafe {
            let root = (x.XRootWindow)(dpy, c.screen);
            (x.XCreatePixmap)(dpy, root, 1, 1, c.visual.depth as c_uint)
        };
        if id == 0 {
            x_error(dpy, BadAlloc, REQ, 0);
            return 0;
        }
        let Ok(fb) = Framebuffer::try_new(
            rec.width.max(1),
            rec.height.max(1),
            c.depth as u32,
            c.stencil as u32,
        )
        .and_then(|fb| fb.try_with_scale(c.visual().scale)) else {
            // SAFETY: live Display; the pixmap just created.
            unsafe { (x.XFreePixmap)(dpy, id) };
            x_error(dpy, BadAlloc, REQ, 0);
            return 0;
        };
        rec.reserved = id;
        rec.home = Home::new(Some(fb));
        add_drawable(dpy, id, rec);
        id
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXDestroyPbuffer(dpy: *mut Display, pbuf: GLXPbuffer) {
    guard((), || {
        let Some(rec) = remove_drawable(dpy, pbuf, &[Kind::Pbuffer]) else {
            glx_error(dpy, GLXBadPbuffer, X_GLXDestroyPbuffer, pbuf);
            return;
        };
        if let Some(x) = xlib() {
            // SAFETY: the pixmap we created for this pbuffer on this live Display.
            unsafe { (x.XFreePixmap)(dpy, rec.reserved) };
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXQueryDrawable(
    dpy: *mut Display,
    draw: GLXDrawable,
    attribute: c_int,
    value: *mut c_uint,
) {
    guard((), || {
        let Some(x) = xlib() else { return };
        if dpy.is_null() {
            return;
        }
        let rec = drawables()
            .as_ref()
            .and_then(|m| m.get(&(dpy as usize, draw)))
            .map(|r| {
                (
                    r.kind,
                    r.config.id,
                    r.width,
                    r.height,
                    r.preserved,
                    r.largest,
                    r.event_mask,
                )
            });
        let (kind, id, mut w, mut h, preserved, largest, mask) = match rec {
            Some(r) => r,
            None => {
                // A bare X window current with a GLX context is a GLX drawable too.
                let Some(cur) = current().filter(|c| c.draw == draw || c.read == draw) else {
                    glx_error(dpy, GLXBadDrawable, X_GLXGetDrawableAttributes, draw);
                    return;
                };
                (Kind::Window, cur.gc.config.id, 0, 0, true, false, 0)
            }
        };
        if kind != Kind::Pbuffer {
            match geometry(x, dpy, x_of(dpy, draw)) {
                Some((gw, gh, _)) => (w, h) = (gw, gh),
                None => {
                    glx_error(dpy, GLXBadDrawable, X_GLXGetDrawableAttributes, draw);
                    return;
                }
            }
        }
        let v = match attribute {
            GLX_WIDTH => w as c_uint,
            GLX_HEIGHT => h as c_uint,
            GLX_PRESERVED_CONTENTS => preserved as c_uint,
            GLX_LARGEST_PBUFFER => largest as c_uint,
            GLX_FBCONFIG_ID => id as c_uint,
            GLX_EVENT_MASK => mask as c_uint,
            _ => {
                x_error(dpy, BadValue, X_GLXGetDrawableAttributes, attribute as XID);
                return;
            }
        };
        // SAFETY: NULL or room for one unsigned int.
        unsafe { put(value, v) };
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn glXSelectEvent(dpy: *mut Display, draw: GLXDrawable, event_mask: c_ulong) {
    guard((), || {
        // softgl never clobbers a pbuffer, so GLX_PBUFFER_CLOBBER_MASK never fires;
        // the mask is kept for glXGetSelectedEvent.
        match drawables()
            .as_mut()
            .and_then(|m| m.get_mut(&(dpy as usize, draw)))
        {
            Some(r) => r.event_mask = event_mask,
            None => glx_error(dpy, GLXBadDrawable, X_GLXChangeDrawableAttributes, draw),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetSelectedEvent(
    dpy: *mut Display,
    draw: GLXDrawable,
    event_mask: *mut c_ulong,
) {
    guard((), || {
        let mask = drawables()
            .as_ref()
            .and_then(|m| m.get(&(dpy as usize, draw)))
            .map(|r| r.event_mask);
        match mask {
            // SAFETY: NULL or room for one unsigned long.
            Some(m) => unsafe { put(event_mask, m) },
            None => glx_error(dpy, GLXBadDrawable, X_GLXGetDrawableAttributes, draw),
        }
    })
}

// ---- function lookup ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetProcAddress(procName: *const u8) -> GLXextFuncPtr {
    if procName.is_null() {
        return None;
    }
    // SAFETY: a NUL-terminated C string (GLX contract).
    let name = unsafe { CStr::from_ptr(procName.cast()) };
    guard(None, || crate::osmesa::proc_address(name))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn glXGetProcAddressARB(procName: *const u8) -> GLXextFuncPtr {
    // SAFETY: same contract.
    unsafe { glXGetProcAddress(procName) }
}
