//! The EGL 1.5 front end, for OpenGL (1.5, compatibility) and OpenGL ES 1.1 (common
//! profile, on the same pipeline; no ES 2 or later): displays on the device
//! platform (EGL_EXT_platform_device, one software device), the surfaceless platform
//! (EGL_MESA_platform_surfaceless) and X11 (EGL_KHR_platform_x11); pbuffer surfaces
//! everywhere, window surfaces on X11 shown through GLX's present code; contexts made
//! current with no surface at all (EGL_KHR_surfaceless_context) draw into framebuffer
//! objects, as headless renderers (MuJoCo's MUJOCO_GL=egl) do.
//!
//! A surface's buffers are held by at most one context at a time (EGL lets a surface be
//! current to one thread only): they move into the context's window framebuffer at
//! eglMakeCurrent and back into the surface when it is let go.
//!
//! Every entry point records the spec's error for the calling thread (EGL_SUCCESS when
//! it succeeds), which eglGetError returns.
#![allow(non_snake_case, non_camel_case_types, clippy::missing_safety_doc)]

pub mod config;
pub mod consts;
pub mod vendor;

use std::cell::RefCell;
use std::collections::HashMap;
use std::ffi::{CStr, c_char, c_int, c_uint, c_void};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::thread::ThreadId;

use crate::context::{self, ContextRef};
use crate::framebuffer::Framebuffer;
use crate::glx::present::Target;
use crate::glx::xlib::{self, XVisualInfo};
use config::{Config, Request};
use consts::*;

pub type EGLBoolean = c_uint;
pub type EGLint = i32;
pub type EGLenum = c_uint;
pub type EGLAttrib = isize;
pub type EGLTime = u64;
pub type EGLDisplay = *mut c_void;
pub type EGLConfig = *mut c_void;
pub type EGLContext = *mut c_void;
pub type EGLSurface = *mut c_void;
pub type EGLDeviceEXT = *mut c_void;
pub type EGLSync = *mut c_void;
pub type EGLImage = *mut c_void;
pub type EGLClientBuffer = *mut c_void;
pub type EGLNativeDisplayType = *mut c_void;
pub type EGLNativeWindowType = std::ffi::c_ulong;
pub type EGLNativePixmapType = std::ffi::c_ulong;
pub type EGLproc = Option<unsafe extern "C" fn()>;

const NO: EGLBoolean = EGL_FALSE;
const YES: EGLBoolean = EGL_TRUE;

pub const VENDOR: &CStr = c"softgl";
pub const VERSION: &CStr = c"1.5 softgl";
pub const CLIENT_APIS: &CStr = c"OpenGL OpenGL_ES";
/// Extensions of EGL_NO_DISPLAY (EGL_EXT_client_extensions): each one's entry points
/// and tokens work.
pub const CLIENT_EXTENSIONS: &CStr = c"EGL_EXT_client_extensions EGL_EXT_device_base EGL_EXT_device_enumeration EGL_EXT_device_query EGL_EXT_platform_base EGL_EXT_platform_device EGL_EXT_platform_x11 EGL_KHR_client_get_all_proc_addresses EGL_KHR_platform_x11 EGL_MESA_platform_surfaceless";
/// The platform extensions alone (what a glvnd vendor reports).
pub const PLATFORM_EXTENSIONS: &CStr = c"EGL_EXT_platform_device EGL_EXT_platform_x11 EGL_KHR_platform_x11 EGL_MESA_platform_surfaceless";
/// Extensions of an initialized display.
pub const DISPLAY_EXTENSIONS: &CStr =
    c"EGL_KHR_create_context EGL_KHR_get_all_proc_addresses EGL_KHR_surfaceless_context";
/// The device's extensions: it is a software renderer.
pub const DEVICE_EXTENSIONS: &CStr = c"EGL_MESA_device_software";

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

// ---- the calling thread's error, API and binding ----

struct ThreadState {
    error: EGLint,
    api: EGLenum,
    current: Option<Current>,
}

impl Drop for ThreadState {
    /// A thread that ends with a context current lets go of it, so that another thread
    /// may make it current (nothing is shown: the X Display may be gone by then).
    fn drop(&mut self) {
        if let Some(cur) = self.current.take() {
            unbind(&cur, false);
        }
    }
}

thread_local! {
    static THREAD: RefCell<ThreadState> = const {
        RefCell::new(ThreadState { error: EGL_SUCCESS, api: DEFAULT_API, current: None })
    };
}

/// A thread's API until it binds one (section 3.7): OpenGL ES, which softgl supports.
const DEFAULT_API: EGLenum = EGL_OPENGL_ES_API as EGLenum;

fn set_error(e: EGLint) {
    let _ = THREAD.try_with(|t| t.borrow_mut().error = e);
}

/// Run an entry point: its error (or EGL_SUCCESS) recorded, a panic caught and
/// reported as EGL_BAD_ALLOC rather than unwound into C.
fn run<T: Copy>(fail: T, f: impl FnOnce() -> Result<T, EGLint>) -> T {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(Ok(v)) => {
            set_error(EGL_SUCCESS);
            v
        }
        Ok(Err(e)) => {
            set_error(e);
            fail
        }
        Err(_) => {
            set_error(EGL_BAD_ALLOC);
            fail
        }
    }
}

/// The calling thread's binding.
#[derive(Clone)]
struct Current {
    dpy: &'static Display,
    gc: Arc<EglContext>,
    draw: Option<Arc<Surface>>,
    read: Option<Arc<Surface>>,
}

/// The thread's EGL binding, while its GL context is still the EGL one (an
/// OSMesaMakeCurrent or glXMakeCurrent in between replaces it).
fn current() -> Option<Current> {
    let cur = THREAD.try_with(|t| t.borrow().current.clone()).ok()??;
    let gl = context::current()?;
    Arc::ptr_eq(&gl, &cur.gc.ctx).then_some(cur)
}

// ---- displays ----

/// One EGLDisplay: a platform and its native display. Displays live as long as the
/// process (eglGetDisplay returns the same handle for the same native display).
pub struct Display {
    platform: EGLint,
    /// The X Display* given, 0 for EGL_DEFAULT_DISPLAY and the other platforms.
    native: usize,
    screen: c_int,
    state: Mutex<DisplayState>,
}

#[derive(Default)]
struct DisplayState {
    initialized: bool,
    /// The X Display* in use (the native one, or one softgl opened).
    x: usize,
    configs: Vec<&'static Config>,
    contexts: HashMap<usize, Arc<EglContext>>,
    surfaces: HashMap<usize, Arc<Surface>>,
    syncs: HashMap<usize, Box<SyncObject>>,
}

static DISPLAYS: Mutex<Vec<&'static Display>> = Mutex::new(Vec::new());

/// The display for (platform, native display, screen), made on first use.
fn get_display(platform: EGLint, native: usize, screen: c_int) -> EGLDisplay {
    let mut all = lock(&DISPLAYS);
    if let Some(d) = all
        .iter()
        .find(|d| (d.platform, d.native, d.screen) == (platform, native, screen))
    {
        return *d as *const Display as EGLDisplay;
    }
    let d: &'static Display = Box::leak(Box::new(Display {
        platform,
        native,
        screen,
        state: Mutex::new(DisplayState::default()),
    }));
    all.push(d);
    d as *const Display as EGLDisplay
}

/// The display behind a handle, or EGL_BAD_DISPLAY.
fn display(h: EGLDisplay) -> Result<&'static Display, EGLint> {
    lock(&DISPLAYS)
        .iter()
        .find(|d| std::ptr::eq(**d, h as *const Display))
        .copied()
        .ok_or(EGL_BAD_DISPLAY)
}

/// An initialized display and its state, or the error (EGL_BAD_DISPLAY,
/// EGL_NOT_INITIALIZED).
fn initialized(
    h: EGLDisplay,
) -> Result<(&'static Display, MutexGuard<'static, DisplayState>), EGLint> {
    let d = display(h)?;
    let s = lock(&d.state);
    if !s.initialized {
        return Err(EGL_NOT_INITIALIZED);
    }
    Ok((d, s))
}

impl DisplayState {
    fn config(&self, h: EGLConfig) -> Result<&'static Config, EGLint> {
        self.configs
            .iter()
            .find(|c| std::ptr::eq(**c, h as *const Config))
            .copied()
            .ok_or(EGL_BAD_CONFIG)
    }
}

/// The default platform of eglGetDisplay(EGL_DEFAULT_DISPLAY): EGL_PLATFORM when set
/// (`surfaceless`, `device`, `x11`), else X11 when DISPLAY names a server, else
/// surfaceless (a process with no X server still gets a working display).
fn default_platform() -> EGLint {
    match std::env::var("EGL_PLATFORM").as_deref() {
        Ok("surfaceless") => return EGL_PLATFORM_SURFACELESS_MESA,
        Ok("device") => return EGL_PLATFORM_DEVICE_EXT,
        Ok("x11") => return EGL_PLATFORM_X11_KHR,
        _ => {}
    }
    if std::env::var_os("DISPLAY").is_some_and(|d| !d.is_empty()) && xlib::xlib().is_some() {
        EGL_PLATFORM_X11_KHR
    } else {
        EGL_PLATFORM_SURFACELESS_MESA
    }
}

/// XOpenDisplay(NULL), for an X11 display made from EGL_DEFAULT_DISPLAY.
fn open_default_x() -> usize {
    type Open = unsafe extern "C" fn(*const c_char) -> *mut c_void;
    if xlib::xlib().is_none() {
        return 0;
    }
    // SAFETY: dlsym/dlopen with NUL-terminated names; xlib() found libX11 already.
    let p = unsafe {
        let p = libc::dlsym(libc::RTLD_DEFAULT, c"XOpenDisplay".as_ptr());
        if p.is_null() {
            let h = libc::dlopen(c"libX11.so.6".as_ptr(), libc::RTLD_LAZY);
            if h.is_null() {
                return 0;
            }
            libc::dlsym(h, c"XOpenDisplay".as_ptr())
        } else {
            p
        }
    };
    if p.is_null() {
        return 0;
    }
    // SAFETY: libX11's XOpenDisplay, of this signature; NULL names $DISPLAY.
    unsafe { std::mem::transmute::<*mut c_void, Open>(p)(std::ptr::null()) as usize }
}

/// The X visual window surfaces use: the screen's first usable 24-bit TrueColor
/// visual (the one GLX's configs give the most capable buffers).
fn window_visual(dpy: usize, screen: c_int) -> Option<XVisualInfo> {
    let x = xlib::xlib()?;
    let cfgs = crate::glx::config::configs(x, dpy as *mut c_void, screen);
    cfgs.iter()
        .map(|c| c.visual)
        .find(|v| v.depth == 24 && v.class == xlib::TrueColor)
}

// ---- the device ----

/// The one EGLDeviceEXT: softgl's software renderer.
static DEVICE: u8 = 0;

fn device_handle() -> EGLDeviceEXT {
    &DEVICE as *const u8 as EGLDeviceEXT
}

fn check_device(d: EGLDeviceEXT) -> Result<(), EGLint> {
    if d == device_handle() {
        Ok(())
    } else {
        Err(EGL_BAD_DEVICE_EXT)
    }
}

// ---- contexts and surfaces ----

pub struct EglContext {
    ctx: ContextRef,
    config: &'static Config,
    /// The thread it is current on.
    thread: Mutex<Option<ThreadId>>,
    /// It has been bound to a surface once (its draw buffer then follows the program).
    bound_once: AtomicBool,
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Pbuffer,
    Window(xlib::Window),
    /// An X pixmap: single-buffered, shown at every flush.
    Pixmap(xlib::Pixmap),
}

pub struct Surface {
    config: &'static Config,
    kind: Kind,
    /// EGL_RENDER_BUFFER is EGL_SINGLE_BUFFER (pixmaps, windows that ask for it).
    single: bool,
    largest: bool,
    size: Mutex<(i32, i32)>,
    /// The X Display* of a window surface.
    x: usize,
    /// The buffers (and a window's presenting target) while no context holds them.
    parked: Mutex<(Option<Framebuffer>, Option<Target>)>,
    /// The thread whose current context draws to or reads from it.
    thread: Mutex<Option<ThreadId>>,
}

impl Drop for Surface {
    fn drop(&mut self) {
        if let Some(t) = lock(&self.parked).1.as_mut() {
            t.release();
        }
    }
}

/// A framebuffer of no pixels for the buffers of `v`.
fn empty_fb(v: crate::context::Visual) -> Framebuffer {
    Framebuffer::new(0, 0, v.depth_bits, v.stencil_bits)
        .with_accum(v.accum_bits)
        .with_scale(v.scale)
}

/// Contexts and surfaces of these configs may be bound together (section 2.2):
/// softgl's colour buffers are all RGBA8, the ancillary buffers must be the same.
fn compatible(a: &Config, b: &Config) -> bool {
    (a.depth, a.stencil, a.samples) == (b.depth, b.stencil, b.samples)
}

/// An X drawable's size now, or None when it is no longer one.
fn drawable_size(x: usize, d: xlib::Drawable) -> Option<(i32, i32)> {
    let xl = xlib::xlib()?;
    crate::glx::geometry(xl, x as *mut c_void, d).map(|(w, h, _)| (w, h))
}

/// Give the context the buffers of `draw` (or none, for a surfaceless binding).
fn bind(gc: &EglContext, draw: Option<&Surface>) -> Result<(), EglError> {
    let mut c = lock(&gc.ctx);
    c.flush();
    let v = c.visual;
    let Some(s) = draw else {
        *c.window_fb_mut() = empty_fb(v);
        c.sync_color_buffers();
        return Ok(());
    };
    let (fb, target) = {
        let mut p = lock(&s.parked);
        (p.0.take(), p.1.take())
    };
    *c.window_fb_mut() = fb.unwrap_or_else(|| empty_fb(v));
    c.glx_target = target;
    // A back-buffered surface draws and reads BACK from the context's first binding
    // on; later bindings keep the program's own glDrawBuffer and glReadBuffer.
    let double = !s.single;
    let first = !gc.bound_once.swap(true, Ordering::AcqRel);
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
    let (w, h) = *lock(&s.size);
    if c.resize(w.max(1), h.max(1)).is_err() {
        // No memory for the surface's buffers at this size: they go back unchanged.
        let fb = std::mem::replace(c.window_fb_mut(), empty_fb(v));
        let t = c.glx_target.take();
        *lock(&s.parked) = (Some(fb), t);
        return Err(EGL_BAD_ALLOC);
    }
    Ok(())
}

type EglError = EGLint;

/// Let go of a binding: pending single-buffered drawing is shown (`show`), the
/// surface gets its buffers back, the context and surfaces are free for any thread.
fn unbind(cur: &Current, show: bool) {
    let mut c = lock(&cur.gc.ctx);
    if show {
        crate::glx::at_flush(&mut c);
    } else {
        c.flush();
    }
    if let Some(s) = &cur.draw {
        let v = c.visual;
        let fb = std::mem::replace(c.window_fb_mut(), empty_fb(v));
        let t = c.glx_target.take();
        *lock(&s.parked) = (Some(fb), t);
    }
    drop(c);
    for s in [&cur.draw, &cur.read].into_iter().flatten() {
        *lock(&s.thread) = None;
    }
    *lock(&cur.gc.thread) = None;
}

/// Release the calling thread's binding, if it has one.
fn release_current() {
    let Some(cur) = THREAD
        .try_with(|t| t.borrow_mut().current.take())
        .ok()
        .flatten()
    else {
        return;
    };
    unbind(&cur, true);
    if context::current().is_some_and(|c| Arc::ptr_eq(&c, &cur.gc.ctx)) {
        context::set_current(None);
    }
}

/// Follow a window surface's size (at MakeCurrent and after a swap).
fn follow_size(cur: &Current) {
    let Some(s) = &cur.draw else { return };
    let Kind::Window(w) = s.kind else { return };
    let Some(size) = drawable_size(s.x, w) else {
        return;
    };
    let changed = {
        let mut g = lock(&s.size);
        std::mem::replace(&mut *g, size) != size
    };
    if changed {
        let mut c = lock(&cur.gc.ctx);
        if c.resize(size.0.max(1), size.1.max(1)).is_err() {
            c.error(crate::gl::GL_OUT_OF_MEMORY);
        }
    }
}

struct SyncObject {
    kind: EGLint,
}

fn handle<T>(a: &Arc<T>) -> usize {
    Arc::as_ptr(a) as usize
}

// ---- entry points: errors and displays ----

#[unsafe(no_mangle)]
pub extern "C" fn eglGetError() -> EGLint {
    THREAD
        .try_with(|t| std::mem::replace(&mut t.borrow_mut().error, EGL_SUCCESS))
        .unwrap_or(EGL_SUCCESS)
}

#[unsafe(no_mangle)]
pub extern "C" fn eglGetDisplay(display_id: EGLNativeDisplayType) -> EGLDisplay {
    run(std::ptr::null_mut(), || {
        if display_id.is_null() {
            return Ok(match default_platform() {
                EGL_PLATFORM_DEVICE_EXT => get_display(EGL_PLATFORM_DEVICE_EXT, 0, 0),
                p => get_display(p, 0, 0),
            });
        }
        // A native display can only be an X Display*.
        if xlib::xlib().is_none() {
            return Ok(std::ptr::null_mut());
        }
        Ok(get_display(EGL_PLATFORM_X11_KHR, display_id as usize, -1))
    })
}

/// The attributes eglGetPlatformDisplay takes (EGL_KHR_platform_x11's screen).
fn is_display_attrib(a: i32) -> bool {
    a == EGL_PLATFORM_X11_SCREEN_KHR
}

/// The attributes eglCreateContext takes (EGL 1.5 and EGL_KHR_create_context).
fn is_context_attrib(a: i32) -> bool {
    matches!(
        a,
        EGL_CONTEXT_MAJOR_VERSION
            | EGL_CONTEXT_MINOR_VERSION
            | EGL_CONTEXT_OPENGL_PROFILE_MASK
            | EGL_CONTEXT_OPENGL_DEBUG
            | EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE
            | EGL_CONTEXT_OPENGL_ROBUST_ACCESS
            | EGL_CONTEXT_FLAGS_KHR
            | EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY
    )
}

/// eglGetPlatformDisplay with its attributes decoded.
fn platform_display(
    platform: EGLenum,
    native: *mut c_void,
    attribs: &[(i32, isize)],
) -> Result<EGLDisplay, EGLint> {
    match platform as EGLint {
        EGL_PLATFORM_DEVICE_EXT => {
            if !attribs.is_empty() {
                return Err(EGL_BAD_ATTRIBUTE);
            }
            if native != device_handle() {
                return Err(EGL_BAD_PARAMETER);
            }
            Ok(get_display(EGL_PLATFORM_DEVICE_EXT, 0, 0))
        }
        EGL_PLATFORM_SURFACELESS_MESA => {
            if !attribs.is_empty() {
                return Err(EGL_BAD_ATTRIBUTE);
            }
            if !native.is_null() {
                return Err(EGL_BAD_PARAMETER);
            }
            Ok(get_display(EGL_PLATFORM_SURFACELESS_MESA, 0, 0))
        }
        EGL_PLATFORM_X11_KHR => {
            let mut screen = -1;
            for &(a, v) in attribs {
                match a {
                    EGL_PLATFORM_X11_SCREEN_KHR => screen = v as c_int,
                    _ => return Err(EGL_BAD_ATTRIBUTE),
                }
            }
            if xlib::xlib().is_none() {
                return Err(EGL_BAD_PARAMETER);
            }
            Ok(get_display(EGL_PLATFORM_X11_KHR, native as usize, screen))
        }
        _ => Err(EGL_BAD_PARAMETER),
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglGetPlatformDisplay(
    platform: EGLenum,
    native_display: *mut c_void,
    attrib_list: *const EGLAttrib,
) -> EGLDisplay {
    run(std::ptr::null_mut(), || {
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let a = unsafe { config::attrib_pairs(attrib_list, is_display_attrib) }?;
        platform_display(platform, native_display, &a)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglGetPlatformDisplayEXT(
    platform: EGLenum,
    native_display: *mut c_void,
    attrib_list: *const EGLint,
) -> EGLDisplay {
    run(std::ptr::null_mut(), || {
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let a = unsafe { config::pairs(attrib_list, is_display_attrib) }?;
        let a: Vec<(i32, isize)> = a.into_iter().map(|(k, v)| (k, v as isize)).collect();
        platform_display(platform, native_display, &a)
    })
}

/// Write `v` through `p` when `p` is not NULL.
///
/// # Safety
/// `p` is NULL or valid for one write of T.
unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: per the function's contract.
        unsafe { p.write_unaligned(v) };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglInitialize(
    dpy: EGLDisplay,
    major: *mut EGLint,
    minor: *mut EGLint,
) -> EGLBoolean {
    let r = run(NO, || {
        let d = display(dpy)?;
        let mut s = lock(&d.state);
        if s.initialized {
            return Ok(YES);
        }
        let mut visual = None;
        if d.platform == EGL_PLATFORM_X11_KHR {
            if s.x == 0 {
                s.x = if d.native != 0 {
                    d.native
                } else {
                    open_default_x()
                };
            }
            if s.x == 0 {
                return Err(EGL_NOT_INITIALIZED);
            }
            let x = xlib::xlib().ok_or(EGL_NOT_INITIALIZED)?;
            // SAFETY: a live Display (the program's, or the one opened above).
            let (count, default) = unsafe {
                (
                    (x.XScreenCount)(s.x as *mut c_void),
                    (x.XDefaultScreen)(s.x as *mut c_void),
                )
            };
            let screen = if d.screen < 0 { default } else { d.screen };
            if screen >= count {
                return Err(EGL_NOT_INITIALIZED);
            }
            visual = window_visual(s.x, screen);
        }
        if s.configs.is_empty() {
            s.configs = config::make(d as *const Display as usize, visual);
        }
        s.initialized = true;
        Ok(YES)
    });
    if r == YES {
        // SAFETY: NULL or valid out-pointers (EGL contract).
        unsafe {
            put(major, 1);
            put(minor, 5);
        }
    }
    r
}

#[unsafe(no_mangle)]
pub extern "C" fn eglTerminate(dpy: EGLDisplay) -> EGLBoolean {
    run(NO, || {
        let d = display(dpy)?;
        let mut s = lock(&d.state);
        // Handles become invalid; contexts and surfaces current to a thread live on
        // until that thread lets go of them (section 3.2).
        s.initialized = false;
        s.contexts.clear();
        s.surfaces.clear();
        s.syncs.clear();
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglQueryString(dpy: EGLDisplay, name: EGLint) -> *const c_char {
    run(std::ptr::null(), || {
        if dpy.is_null() {
            return match name {
                EGL_EXTENSIONS => Ok(CLIENT_EXTENSIONS.as_ptr()),
                EGL_VERSION => Ok(VERSION.as_ptr()),
                _ => Err(EGL_BAD_DISPLAY),
            };
        }
        let _ = initialized(dpy)?;
        Ok(match name {
            EGL_CLIENT_APIS => CLIENT_APIS.as_ptr(),
            EGL_EXTENSIONS => DISPLAY_EXTENSIONS.as_ptr(),
            EGL_VENDOR => VENDOR.as_ptr(),
            EGL_VERSION => VERSION.as_ptr(),
            _ => return Err(EGL_BAD_PARAMETER),
        })
    })
}

// ---- devices (EGL_EXT_device_enumeration, EGL_EXT_device_query) ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglQueryDevicesEXT(
    max_devices: EGLint,
    devices: *mut EGLDeviceEXT,
    num_devices: *mut EGLint,
) -> EGLBoolean {
    run(NO, || {
        if num_devices.is_null() || (!devices.is_null() && max_devices <= 0) {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: non-NULL out-pointers; `devices` has room for max_devices ≥ 1.
        unsafe {
            if !devices.is_null() {
                devices.write_unaligned(device_handle());
            }
            num_devices.write_unaligned(1);
        }
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglQueryDeviceAttribEXT(
    device: EGLDeviceEXT,
    attribute: EGLint,
    value: *mut EGLAttrib,
) -> EGLBoolean {
    run(NO, || {
        check_device(device)?;
        // The software device has no attributes (it has no DRM node, no CUDA id).
        let _ = (attribute, value);
        Err(EGL_BAD_ATTRIBUTE)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglQueryDeviceStringEXT(device: EGLDeviceEXT, name: EGLint) -> *const c_char {
    run(std::ptr::null(), || {
        check_device(device)?;
        match name {
            EGL_EXTENSIONS => Ok(DEVICE_EXTENSIONS.as_ptr()),
            _ => Err(EGL_BAD_PARAMETER),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglQueryDisplayAttribEXT(
    dpy: EGLDisplay,
    attribute: EGLint,
    value: *mut EGLAttrib,
) -> EGLBoolean {
    run(NO, || {
        let _ = initialized(dpy)?;
        if value.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        match attribute {
            // SAFETY: non-NULL out-pointer.
            EGL_DEVICE_EXT => unsafe { value.write_unaligned(device_handle() as EGLAttrib) },
            _ => return Err(EGL_BAD_ATTRIBUTE),
        }
        Ok(YES)
    })
}

// ---- configs ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglGetConfigs(
    dpy: EGLDisplay,
    configs: *mut EGLConfig,
    config_size: EGLint,
    num_config: *mut EGLint,
) -> EGLBoolean {
    run(NO, || {
        let (_, s) = initialized(dpy)?;
        if num_config.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: the caller's array of config_size handles; num_config non-NULL.
        unsafe { write_configs(&s.configs, configs, config_size, num_config) };
        Ok(YES)
    })
}

/// # Safety
/// `out` is NULL or has room for `size` handles; `num` is valid for a write.
unsafe fn write_configs(
    list: &[&'static Config],
    out: *mut EGLConfig,
    size: EGLint,
    num: *mut EGLint,
) {
    let n = if out.is_null() {
        list.len()
    } else {
        list.len().min(size.max(0) as usize)
    };
    if !out.is_null() {
        for (i, c) in list.iter().take(n).enumerate() {
            // SAFETY: i < size, inside the caller's array.
            unsafe { out.add(i).write_unaligned(*c as *const Config as EGLConfig) };
        }
    }
    // SAFETY: per the function's contract.
    unsafe { num.write_unaligned(n as EGLint) };
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglChooseConfig(
    dpy: EGLDisplay,
    attrib_list: *const EGLint,
    configs: *mut EGLConfig,
    config_size: EGLint,
    num_config: *mut EGLint,
) -> EGLBoolean {
    run(NO, || {
        let (_, s) = initialized(dpy)?;
        if num_config.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let pairs = unsafe { config::pairs(attrib_list, config::is_config_attrib) }?;
        let chosen = Request::from_pairs(&pairs)?.choose(&s.configs);
        // SAFETY: the caller's array of config_size handles; num_config non-NULL.
        unsafe { write_configs(&chosen, configs, config_size, num_config) };
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglGetConfigAttrib(
    dpy: EGLDisplay,
    config: EGLConfig,
    attribute: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    run(NO, || {
        let (_, s) = initialized(dpy)?;
        let c = s.config(config)?;
        let v = c.attrib(attribute).ok_or(EGL_BAD_ATTRIBUTE)?;
        if value.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: non-NULL out-pointer.
        unsafe { value.write_unaligned(v) };
        Ok(YES)
    })
}

// ---- client APIs ----

#[unsafe(no_mangle)]
pub extern "C" fn eglBindAPI(api: EGLenum) -> EGLBoolean {
    run(NO, || {
        // OpenGL and OpenGL ES are the client APIs softgl implements (no OpenVG).
        if !matches!(api as EGLint, EGL_OPENGL_API | EGL_OPENGL_ES_API) {
            return Err(EGL_BAD_PARAMETER);
        }
        THREAD
            .try_with(|t| t.borrow_mut().api = api)
            .map_err(|_| EGL_BAD_ALLOC)?;
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglQueryAPI() -> EGLenum {
    THREAD
        .try_with(|t| t.borrow().api)
        .unwrap_or(EGL_NONE as EGLenum)
}

#[unsafe(no_mangle)]
pub extern "C" fn eglWaitClient() -> EGLBoolean {
    run(NO, || {
        if let Some(cur) = current() {
            let mut c = lock(&cur.gc.ctx);
            // Every command completes once what is pending is drawn.
            crate::glx::at_flush(&mut c);
        }
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglWaitGL() -> EGLBoolean {
    eglWaitClient()
}

#[unsafe(no_mangle)]
pub extern "C" fn eglWaitNative(engine: EGLint) -> EGLBoolean {
    run(NO, || {
        if engine != EGL_CORE_NATIVE_ENGINE {
            return Err(EGL_BAD_PARAMETER);
        }
        // softgl reads nothing the native renderer draws: there is nothing to wait for.
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglReleaseThread() -> EGLBoolean {
    run(NO, || {
        release_current();
        let _ = THREAD.try_with(|t| t.borrow_mut().api = DEFAULT_API);
        Ok(YES)
    })
}

// ---- contexts ----

/// The GL version and flags EGL_KHR_create_context / EGL 1.5 section 3.7.1 ask for:
/// softgl makes OpenGL 1.5 compatibility contexts and (`es`) OpenGL ES 1.1 ones, so a
/// request it cannot meet is EGL_BAD_MATCH and an attribute it does not know, or one
/// of OpenGL alone given for OpenGL ES, EGL_BAD_ATTRIBUTE (as Mesa reads the list).
fn check_context_attribs(pairs: &[(i32, i32)], es: bool) -> Result<(), EGLint> {
    let (mut major, mut minor) = (1, 0);
    let (mut forward, mut robust) = (false, false);
    for &(a, v) in pairs {
        match a {
            EGL_CONTEXT_MAJOR_VERSION => major = v,
            EGL_CONTEXT_MINOR_VERSION => minor = v,
            EGL_CONTEXT_OPENGL_PROFILE_MASK | EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE if es => {
                return Err(EGL_BAD_ATTRIBUTE);
            }
            // Profiles exist from OpenGL 3.2 on; the mask is ignored below that.
            EGL_CONTEXT_OPENGL_PROFILE_MASK => {}
            EGL_CONTEXT_OPENGL_DEBUG
            | EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE
            | EGL_CONTEXT_OPENGL_ROBUST_ACCESS => {
                // Any value but EGL_FALSE sets it (as Mesa reads the list).
                let on = v != EGL_FALSE as EGLint;
                match a {
                    EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE => forward = on,
                    EGL_CONTEXT_OPENGL_ROBUST_ACCESS => robust = on,
                    // A debug context may behave as any other (it only may log more).
                    _ => {}
                }
            }
            EGL_CONTEXT_FLAGS_KHR => {
                let known = EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR
                    | EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR
                    | EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR;
                if v & !known != 0 || (es && v & EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR != 0)
                {
                    return Err(EGL_BAD_ATTRIBUTE);
                }
                forward |= v & EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR != 0;
                robust |= v & EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR != 0;
            }
            EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY => match v {
                EGL_NO_RESET_NOTIFICATION => {}
                // Without robustness no reset is ever reported.
                EGL_LOSE_CONTEXT_ON_RESET => return Err(EGL_BAD_MATCH),
                _ => return Err(EGL_BAD_ATTRIBUTE),
            },
            _ => return Err(EGL_BAD_ATTRIBUTE),
        }
    }
    // OpenGL 1.0 to 1.5 only, OpenGL ES 1.0 and 1.1 (an ES 1.1 context serves both)
    // only; forward-compatible contexts exist from 3.0 on; robust buffer access is not
    // offered.
    let last_minor = if es { 1 } else { 5 };
    let defined = major == 1 && (0..=last_minor).contains(&minor);
    if !defined || forward || robust {
        return Err(EGL_BAD_MATCH);
    }
    Ok(())
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglCreateContext(
    dpy: EGLDisplay,
    config: EGLConfig,
    share_context: EGLContext,
    attrib_list: *const EGLint,
) -> EGLContext {
    run(std::ptr::null_mut(), || {
        let (_, mut s) = initialized(dpy)?;
        let es = match eglQueryAPI() as EGLint {
            EGL_OPENGL_API => false,
            EGL_OPENGL_ES_API => true,
            _ => return Err(EGL_BAD_MATCH),
        };
        let cfg = s.config(config)?;
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let pairs = unsafe { config::pairs(attrib_list, is_context_attrib) }?;
        check_context_attribs(&pairs, es)?;
        let shared = if share_context.is_null() {
            None
        } else {
            let sc = s
                .contexts
                .get(&(share_context as usize))
                .ok_or(EGL_BAD_CONTEXT)?;
            let sc = lock(&sc.ctx);
            // Objects are shared within one client API (Mesa: EGL_BAD_CONTEXT).
            if sc.es1 != es {
                return Err(EGL_BAD_CONTEXT);
            }
            Some(sc.shared.clone())
        };
        let mut ctx = crate::context::Context::new(cfg.visual(), shared);
        ctx.es1 = es;
        let gc = Arc::new(EglContext {
            ctx: Arc::new(Mutex::new(ctx)),
            config: cfg,
            thread: Mutex::new(None),
            bound_once: AtomicBool::new(false),
        });
        let h = handle(&gc);
        s.contexts.insert(h, gc);
        Ok(h as EGLContext)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglDestroyContext(dpy: EGLDisplay, ctx: EGLContext) -> EGLBoolean {
    run(NO, || {
        let (_, mut s) = initialized(dpy)?;
        // A context current to a thread lives until it is let go (section 3.7.2).
        s.contexts.remove(&(ctx as usize)).ok_or(EGL_BAD_CONTEXT)?;
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglQueryContext(
    dpy: EGLDisplay,
    ctx: EGLContext,
    attribute: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    run(NO, || {
        let (_, s) = initialized(dpy)?;
        let gc = s.contexts.get(&(ctx as usize)).ok_or(EGL_BAD_CONTEXT)?;
        let v = match attribute {
            EGL_CONFIG_ID => gc.config.id,
            EGL_CONTEXT_CLIENT_TYPE if lock(&gc.ctx).es1 => EGL_OPENGL_ES_API,
            EGL_CONTEXT_CLIENT_TYPE => EGL_OPENGL_API,
            EGL_CONTEXT_CLIENT_VERSION => 1,
            EGL_RENDER_BUFFER => {
                let cur = current().filter(|c| handle(&c.gc) == ctx as usize);
                match cur.and_then(|c| c.draw) {
                    None => EGL_NONE,
                    Some(s) if s.single => EGL_SINGLE_BUFFER,
                    Some(_) => EGL_BACK_BUFFER,
                }
            }
            _ => return Err(EGL_BAD_ATTRIBUTE),
        };
        if value.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: non-NULL out-pointer.
        unsafe { value.write_unaligned(v) };
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglMakeCurrent(
    dpy: EGLDisplay,
    draw: EGLSurface,
    read: EGLSurface,
    ctx: EGLContext,
) -> EGLBoolean {
    run(NO, || {
        let d = display(dpy)?;
        if ctx.is_null() {
            if !draw.is_null() || !read.is_null() {
                return Err(EGL_BAD_MATCH);
            }
            // Letting go needs no initialized display.
            release_current();
            return Ok(YES);
        }
        let s = lock(&d.state);
        if !s.initialized {
            return Err(EGL_NOT_INITIALIZED);
        }
        let cur = current();
        // A context destroyed while current may be bound again by its thread.
        let gc = s
            .contexts
            .get(&(ctx as usize))
            .cloned()
            .or_else(|| {
                cur.as_ref()
                    .filter(|c| handle(&c.gc) == ctx as usize)
                    .map(|c| c.gc.clone())
            })
            .ok_or(EGL_BAD_CONTEXT)?;
        if draw.is_null() != read.is_null() {
            return Err(EGL_BAD_MATCH);
        }
        let surface = |h: EGLSurface| -> Result<Option<Arc<Surface>>, EGLint> {
            if h.is_null() {
                return Ok(None);
            }
            s.surfaces
                .get(&(h as usize))
                .cloned()
                .or_else(|| {
                    let c = cur.as_ref()?;
                    [&c.draw, &c.read]
                        .into_iter()
                        .flatten()
                        .find(|x| handle(x) == h as usize)
                        .cloned()
                })
                .map(Some)
                .ok_or(EGL_BAD_SURFACE)
        };
        let (ds, rs) = (surface(draw)?, surface(read)?);
        drop(s);
        let me = std::thread::current().id();
        if lock(&gc.thread).is_some_and(|t| t != me) {
            return Err(EGL_BAD_ACCESS);
        }
        for x in [&ds, &rs].into_iter().flatten() {
            if lock(&x.thread).is_some_and(|t| t != me) {
                return Err(EGL_BAD_ACCESS);
            }
            if !compatible(x.config, gc.config) {
                return Err(EGL_BAD_MATCH);
            }
            match x.kind {
                Kind::Window(w) if drawable_size(x.x, w).is_none() => {
                    return Err(EGL_BAD_NATIVE_WINDOW);
                }
                Kind::Pixmap(p) if drawable_size(x.x, p).is_none() => {
                    return Err(EGL_BAD_NATIVE_PIXMAP);
                }
                _ => {}
            }
        }
        let same = |a: &Option<Arc<Surface>>, b: &Option<Arc<Surface>>| match (a, b) {
            (None, None) => true,
            (Some(a), Some(b)) => Arc::ptr_eq(a, b),
            _ => false,
        };
        if let Some(c) = &cur
            && Arc::ptr_eq(&c.gc, &gc)
            && same(&c.draw, &ds)
        {
            // The same binding again: only the read surface and the window's size.
            let mut c = c.clone();
            c.read = rs;
            follow_size(&c);
            let _ = THREAD.try_with(|t| t.borrow_mut().current = Some(c));
            return Ok(YES);
        }
        release_current();
        bind(&gc, ds.as_deref())?;
        *lock(&gc.thread) = Some(me);
        for x in [&ds, &rs].into_iter().flatten() {
            *lock(&x.thread) = Some(me);
        }
        context::set_current(Some(gc.ctx.clone()));
        let binding = Current {
            dpy: d,
            gc,
            draw: ds,
            read: rs,
        };
        follow_size(&binding);
        let _ = THREAD.try_with(|t| t.borrow_mut().current = Some(binding));
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglGetCurrentContext() -> EGLContext {
    current().map_or(std::ptr::null_mut(), |c| handle(&c.gc) as EGLContext)
}

#[unsafe(no_mangle)]
pub extern "C" fn eglGetCurrentDisplay() -> EGLDisplay {
    current().map_or(std::ptr::null_mut(), |c| {
        c.dpy as *const Display as EGLDisplay
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglGetCurrentSurface(readdraw: EGLint) -> EGLSurface {
    run(std::ptr::null_mut(), || {
        let cur = current();
        let s = match readdraw {
            EGL_DRAW => cur.and_then(|c| c.draw),
            EGL_READ => cur.and_then(|c| c.read),
            _ => return Err(EGL_BAD_PARAMETER),
        };
        Ok(s.map_or(std::ptr::null_mut(), |s| handle(&s) as EGLSurface))
    })
}

// ---- surfaces ----

fn add_surface(s: &mut DisplayState, surface: Surface) -> EGLSurface {
    let a = Arc::new(surface);
    let h = handle(&a);
    s.surfaces.insert(h, a);
    h as EGLSurface
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglCreatePbufferSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    attrib_list: *const EGLint,
) -> EGLSurface {
    run(std::ptr::null_mut(), || {
        let (_, mut s) = initialized(dpy)?;
        let cfg = s.config(config)?;
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let pairs = unsafe {
            config::pairs(attrib_list, |a| {
                matches!(
                    a,
                    EGL_WIDTH
                        | EGL_HEIGHT
                        | EGL_LARGEST_PBUFFER
                        | EGL_GL_COLORSPACE
                        | EGL_TEXTURE_FORMAT
                        | EGL_TEXTURE_TARGET
                        | EGL_MIPMAP_TEXTURE
                )
            })
        }?;
        let (mut w, mut h, mut largest) = (0, 0, false);
        let (mut tex_format, mut tex_target) = (EGL_NO_TEXTURE, EGL_NO_TEXTURE);
        for (a, v) in pairs {
            match a {
                EGL_WIDTH => w = v,
                EGL_HEIGHT => h = v,
                EGL_LARGEST_PBUFFER => largest = v != 0,
                EGL_GL_COLORSPACE if v == EGL_GL_COLORSPACE_LINEAR => {}
                EGL_GL_COLORSPACE if v == EGL_GL_COLORSPACE_SRGB => return Err(EGL_BAD_MATCH),
                // Binding pbuffers to textures (section 3.5.2, for OpenGL ES configs, which
                // every config is): the attributes are known, but no config binds
                // (EGL_BIND_TO_TEXTURE_RGB/RGBA are false), so only "no texture" is taken.
                EGL_TEXTURE_FORMAT if v == EGL_NO_TEXTURE => tex_format = v,
                EGL_TEXTURE_TARGET if v == EGL_NO_TEXTURE || v == EGL_TEXTURE_2D => tex_target = v,
                EGL_MIPMAP_TEXTURE => {}
                _ => return Err(EGL_BAD_ATTRIBUTE),
            }
        }
        // A target without a format (or a format without a target) is EGL_BAD_MATCH.
        if (tex_format == EGL_NO_TEXTURE) != (tex_target == EGL_NO_TEXTURE) {
            return Err(EGL_BAD_MATCH);
        }
        if cfg.surface_type() & EGL_PBUFFER_BIT == 0 {
            return Err(EGL_BAD_MATCH);
        }
        if w < 0 || h < 0 {
            return Err(EGL_BAD_PARAMETER);
        }
        let max = config::MAX_PBUFFER;
        if w > max || h > max {
            if !largest {
                return Err(EGL_BAD_ALLOC);
            }
            (w, h) = (w.min(max), h.min(max));
        }
        // The buffers are allocated now, so that a pbuffer too large for memory fails
        // here rather than at eglMakeCurrent.
        let v = cfg.visual();
        let fb = empty_fb(v)
            .resized(w.max(1), h.max(1))
            .map_err(|_| EGL_BAD_ALLOC)?;
        Ok(add_surface(
            &mut s,
            Surface {
                config: cfg,
                kind: Kind::Pbuffer,
                single: false,
                largest,
                size: Mutex::new((w, h)),
                x: 0,
                parked: Mutex::new((Some(fb), None)),
                thread: Mutex::new(None),
            },
        ))
    })
}

/// eglCreateWindowSurface and eglCreatePlatformWindowSurface: an X window.
fn window_surface(
    dpy: EGLDisplay,
    config: EGLConfig,
    window: Option<xlib::Window>,
    attribs: &[(i32, isize)],
) -> Result<EGLSurface, EGLint> {
    native_surface(dpy, config, window, attribs, Native::Window)
}

/// What an X drawable given to EGL is: the one difference between window and pixmap
/// surfaces is the error a bad one gives, EGL_RENDER_BUFFER (windows only) and the
/// buffering.
#[derive(Clone, Copy, PartialEq)]
enum Native {
    Window,
    Pixmap,
}

/// A window or pixmap surface of `drawable` (section 3.5.1, 3.5.4): on the X11 platform
/// only, of a config with a visual of the drawable's depth, one surface a drawable.
fn native_surface(
    dpy: EGLDisplay,
    config: EGLConfig,
    drawable: Option<xlib::XID>,
    attribs: &[(i32, isize)],
    native: Native,
) -> Result<EGLSurface, EGLint> {
    let bad = match native {
        Native::Window => EGL_BAD_NATIVE_WINDOW,
        Native::Pixmap => EGL_BAD_NATIVE_PIXMAP,
    };
    let (d, mut s) = initialized(dpy)?;
    if d.platform != EGL_PLATFORM_X11_KHR {
        // The device and surfaceless platforms have no native drawables: any is a bad
        // one, whatever the config (EGL_MESA_platform_surfaceless).
        return Err(bad);
    }
    let cfg = s.config(config)?;
    // A pixmap is single-buffered and shown in it at every flush (as a GLX pixmap is).
    let mut single = native == Native::Pixmap;
    for &(a, v) in attribs {
        match (a, v as EGLint) {
            (EGL_RENDER_BUFFER, EGL_BACK_BUFFER) if native == Native::Window => single = false,
            (EGL_RENDER_BUFFER, EGL_SINGLE_BUFFER) if native == Native::Window => single = true,
            (EGL_GL_COLORSPACE, EGL_GL_COLORSPACE_LINEAR) => {}
            (EGL_GL_COLORSPACE, EGL_GL_COLORSPACE_SRGB) => return Err(EGL_BAD_MATCH),
            _ => return Err(EGL_BAD_ATTRIBUTE),
        }
    }
    let Some(visual) = cfg.visual else {
        return Err(EGL_BAD_MATCH);
    };
    let id = drawable.ok_or(bad)?;
    let x = xlib::xlib().ok_or(bad)?;
    let (w, h, depth) = crate::glx::geometry(x, s.x as *mut c_void, id).ok_or(bad)?;
    if depth != visual.depth {
        return Err(EGL_BAD_MATCH);
    }
    let kind = match native {
        Native::Window => Kind::Window(id),
        Native::Pixmap => Kind::Pixmap(id),
    };
    // One EGL surface a drawable.
    if s.surfaces.values().any(|o| o.kind == kind && o.x == s.x) {
        return Err(EGL_BAD_ALLOC);
    }
    let target = Target::new(s.x as *mut c_void, id, visual, true, !single);
    let xd = s.x;
    Ok(add_surface(
        &mut s,
        Surface {
            config: cfg,
            kind,
            single,
            largest: false,
            size: Mutex::new((w, h)),
            x: xd,
            parked: Mutex::new((None, Some(target))),
            thread: Mutex::new(None),
        },
    ))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglCreateWindowSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    win: EGLNativeWindowType,
    attrib_list: *const EGLint,
) -> EGLSurface {
    run(std::ptr::null_mut(), || {
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let a = unsafe {
            config::pairs(attrib_list, |a| {
                matches!(a, EGL_RENDER_BUFFER | EGL_GL_COLORSPACE)
            })
        }?;
        let a: Vec<(i32, isize)> = a.into_iter().map(|(k, v)| (k, v as isize)).collect();
        window_surface(dpy, config, (win != 0).then_some(win), &a)
    })
}

/// The X window a platform window pointer points at (EGL_KHR_platform_x11: a
/// `Window *`).
///
/// # Safety
/// `p` is NULL or points at a Window.
unsafe fn platform_window(p: *mut c_void) -> Option<xlib::Window> {
    if p.is_null() {
        return None;
    }
    // SAFETY: per the function's contract.
    let w = unsafe { (p as *const xlib::Window).read_unaligned() };
    (w != 0).then_some(w)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglCreatePlatformWindowSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    native_window: *mut c_void,
    attrib_list: *const EGLAttrib,
) -> EGLSurface {
    run(std::ptr::null_mut(), || {
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let a = unsafe {
            config::attrib_pairs(attrib_list, |a| {
                matches!(a, EGL_RENDER_BUFFER | EGL_GL_COLORSPACE)
            })
        }?;
        let is_x11 = display(dpy).is_ok_and(|d| d.platform == EGL_PLATFORM_X11_KHR);
        // SAFETY: on X11 the native window is a `Window *` (EGL_KHR_platform_x11).
        let w = if is_x11 {
            unsafe { platform_window(native_window) }
        } else {
            None
        };
        window_surface(dpy, config, w, &a)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglCreatePlatformWindowSurfaceEXT(
    dpy: EGLDisplay,
    config: EGLConfig,
    native_window: *mut c_void,
    attrib_list: *const EGLint,
) -> EGLSurface {
    run(std::ptr::null_mut(), || {
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let a = unsafe {
            config::pairs(attrib_list, |a| {
                matches!(a, EGL_RENDER_BUFFER | EGL_GL_COLORSPACE)
            })
        }?;
        let a: Vec<(i32, isize)> = a.into_iter().map(|(k, v)| (k, v as isize)).collect();
        let is_x11 = display(dpy).is_ok_and(|d| d.platform == EGL_PLATFORM_X11_KHR);
        // SAFETY: on X11 the native window is a `Window *` (EGL_EXT_platform_x11).
        let w = if is_x11 {
            unsafe { platform_window(native_window) }
        } else {
            None
        };
        window_surface(dpy, config, w, &a)
    })
}

/// eglCreatePixmapSurface and eglCreatePlatformPixmapSurface: an X pixmap.
fn pixmap_surface(
    dpy: EGLDisplay,
    config: EGLConfig,
    pixmap: Option<xlib::Pixmap>,
    attribs: &[(i32, isize)],
) -> Result<EGLSurface, EGLint> {
    native_surface(dpy, config, pixmap, attribs, Native::Pixmap)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglCreatePixmapSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    pixmap: EGLNativePixmapType,
    attrib_list: *const EGLint,
) -> EGLSurface {
    run(std::ptr::null_mut(), || {
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let a = unsafe { config::pairs(attrib_list, |a| a == EGL_GL_COLORSPACE) }?;
        let a: Vec<(i32, isize)> = a.into_iter().map(|(k, v)| (k, v as isize)).collect();
        pixmap_surface(dpy, config, (pixmap != 0).then_some(pixmap), &a)
    })
}

/// The X pixmap a platform pixmap pointer points at (EGL_KHR_platform_x11: a
/// `Pixmap *`).
///
/// # Safety
/// `p` is NULL or points at a Pixmap.
unsafe fn platform_pixmap(p: *mut c_void) -> Option<xlib::Pixmap> {
    // SAFETY: a Pixmap is an XID, as a Window is.
    unsafe { platform_window(p) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglCreatePlatformPixmapSurface(
    dpy: EGLDisplay,
    config: EGLConfig,
    native_pixmap: *mut c_void,
    attrib_list: *const EGLAttrib,
) -> EGLSurface {
    run(std::ptr::null_mut(), || {
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let a = unsafe { config::attrib_pairs(attrib_list, |a| a == EGL_GL_COLORSPACE) }?;
        let is_x11 = display(dpy).is_ok_and(|d| d.platform == EGL_PLATFORM_X11_KHR);
        // SAFETY: on X11 the native pixmap is a `Pixmap *` (EGL_KHR_platform_x11).
        let p = if is_x11 {
            unsafe { platform_pixmap(native_pixmap) }
        } else {
            None
        };
        pixmap_surface(dpy, config, p, &a)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglCreatePlatformPixmapSurfaceEXT(
    dpy: EGLDisplay,
    config: EGLConfig,
    native_pixmap: *mut c_void,
    attrib_list: *const EGLint,
) -> EGLSurface {
    run(std::ptr::null_mut(), || {
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let a = unsafe { config::pairs(attrib_list, |a| a == EGL_GL_COLORSPACE) }?;
        let a: Vec<(i32, isize)> = a.into_iter().map(|(k, v)| (k, v as isize)).collect();
        let is_x11 = display(dpy).is_ok_and(|d| d.platform == EGL_PLATFORM_X11_KHR);
        // SAFETY: on X11 the native pixmap is a `Pixmap *` (EGL_EXT_platform_x11).
        let p = if is_x11 {
            unsafe { platform_pixmap(native_pixmap) }
        } else {
            None
        };
        pixmap_surface(dpy, config, p, &a)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglCreatePbufferFromClientBuffer(
    dpy: EGLDisplay,
    buftype: EGLenum,
    _buffer: EGLClientBuffer,
    config: EGLConfig,
    _attrib_list: *const EGLint,
) -> EGLSurface {
    run(std::ptr::null_mut(), || {
        let (_, s) = initialized(dpy)?;
        // The only client buffer type EGL 1.5 defines is an OpenVG image.
        let _ = buftype;
        s.config(config)?;
        Err(EGL_BAD_PARAMETER)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglDestroySurface(dpy: EGLDisplay, surface: EGLSurface) -> EGLBoolean {
    run(NO, || {
        let (_, mut s) = initialized(dpy)?;
        // A surface current to a thread lives until it is let go (section 3.5.5).
        s.surfaces
            .remove(&(surface as usize))
            .ok_or(EGL_BAD_SURFACE)?;
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglQuerySurface(
    dpy: EGLDisplay,
    surface: EGLSurface,
    attribute: EGLint,
    value: *mut EGLint,
) -> EGLBoolean {
    run(NO, || {
        let (_, s) = initialized(dpy)?;
        let sf = s.surfaces.get(&(surface as usize)).ok_or(EGL_BAD_SURFACE)?;
        let (w, h) = *lock(&sf.size);
        let pbuffer = sf.kind == Kind::Pbuffer;
        let v = match attribute {
            EGL_CONFIG_ID => sf.config.id,
            EGL_WIDTH => w,
            EGL_HEIGHT => h,
            EGL_LARGEST_PBUFFER if pbuffer => sf.largest as EGLint,
            // Querying it of a window leaves the value as it was (section 3.5.6).
            EGL_LARGEST_PBUFFER => return Ok(YES),
            EGL_RENDER_BUFFER if sf.single => EGL_SINGLE_BUFFER,
            EGL_RENDER_BUFFER => EGL_BACK_BUFFER,
            EGL_TEXTURE_FORMAT | EGL_TEXTURE_TARGET => EGL_NO_TEXTURE,
            EGL_MIPMAP_TEXTURE | EGL_MIPMAP_LEVEL => 0,
            EGL_HORIZONTAL_RESOLUTION | EGL_VERTICAL_RESOLUTION | EGL_PIXEL_ASPECT_RATIO => {
                EGL_UNKNOWN
            }
            EGL_SWAP_BEHAVIOR => EGL_BUFFER_DESTROYED,
            EGL_MULTISAMPLE_RESOLVE => EGL_MULTISAMPLE_RESOLVE_DEFAULT,
            EGL_GL_COLORSPACE => EGL_GL_COLORSPACE_LINEAR,
            EGL_VG_ALPHA_FORMAT => EGL_VG_ALPHA_FORMAT_NONPRE,
            EGL_VG_COLORSPACE => EGL_VG_COLORSPACE_sRGB,
            _ => return Err(EGL_BAD_ATTRIBUTE),
        };
        if value.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: non-NULL out-pointer.
        unsafe { value.write_unaligned(v) };
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglSurfaceAttrib(
    dpy: EGLDisplay,
    surface: EGLSurface,
    attribute: EGLint,
    value: EGLint,
) -> EGLBoolean {
    run(NO, || {
        let (_, s) = initialized(dpy)?;
        s.surfaces.get(&(surface as usize)).ok_or(EGL_BAD_SURFACE)?;
        match (attribute, value) {
            // No pbuffer is bound to a texture: the level is not used.
            (EGL_MIPMAP_LEVEL, _) => Ok(YES),
            (EGL_MULTISAMPLE_RESOLVE, EGL_MULTISAMPLE_RESOLVE_DEFAULT) => Ok(YES),
            (EGL_SWAP_BEHAVIOR, EGL_BUFFER_DESTROYED) => Ok(YES),
            // No config has EGL_MULTISAMPLE_RESOLVE_BOX_BIT or
            // EGL_SWAP_BEHAVIOR_PRESERVED_BIT.
            (EGL_MULTISAMPLE_RESOLVE, EGL_MULTISAMPLE_RESOLVE_BOX)
            | (EGL_SWAP_BEHAVIOR, EGL_BUFFER_PRESERVED) => Err(EGL_BAD_MATCH),
            (EGL_MULTISAMPLE_RESOLVE | EGL_SWAP_BEHAVIOR, _) => Err(EGL_BAD_PARAMETER),
            _ => Err(EGL_BAD_ATTRIBUTE),
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglBindTexImage(
    dpy: EGLDisplay,
    surface: EGLSurface,
    buffer: EGLint,
) -> EGLBoolean {
    tex_image(dpy, surface, buffer)
}

#[unsafe(no_mangle)]
pub extern "C" fn eglReleaseTexImage(
    dpy: EGLDisplay,
    surface: EGLSurface,
    buffer: EGLint,
) -> EGLBoolean {
    tex_image(dpy, surface, buffer)
}

/// eglBindTexImage / eglReleaseTexImage: no surface has a texture format.
fn tex_image(dpy: EGLDisplay, surface: EGLSurface, buffer: EGLint) -> EGLBoolean {
    run(NO, || {
        let (_, s) = initialized(dpy)?;
        s.surfaces.get(&(surface as usize)).ok_or(EGL_BAD_SURFACE)?;
        if buffer != EGL_BACK_BUFFER {
            return Err(EGL_BAD_PARAMETER);
        }
        Err(EGL_BAD_MATCH)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglSwapInterval(dpy: EGLDisplay, _interval: EGLint) -> EGLBoolean {
    run(NO, || {
        let _ = initialized(dpy)?;
        let cur = current().ok_or(EGL_BAD_CONTEXT)?;
        cur.draw.ok_or(EGL_BAD_SURFACE)?;
        // Clamped to the configs' range [0, 0]: a swap never waits for a retrace.
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglSwapBuffers(dpy: EGLDisplay, surface: EGLSurface) -> EGLBoolean {
    run(NO, || {
        let _ = initialized(dpy)?;
        // Only the calling thread's draw surface can be swapped (section 3.10.1).
        let cur = current();
        let bound = cur
            .as_ref()
            .and_then(|c| c.draw.clone())
            .filter(|d| handle(d) == surface as usize);
        let Some(sf) = bound else {
            return Err(EGL_BAD_SURFACE);
        };
        let cur = cur.expect("a bound surface has a binding");
        if let Kind::Window(w) = sf.kind {
            if drawable_size(sf.x, w).is_none() {
                return Err(EGL_BAD_NATIVE_WINDOW);
            }
            {
                let mut c = lock(&cur.gc.ctx);
                let at = if sf.single {
                    crate::glx::Moment::Flush
                } else {
                    crate::glx::Moment::Swap
                };
                crate::glx::present(&mut c, at);
            }
            follow_size(&cur);
        } else {
            // A pbuffer or pixmap has no back buffer to show (section 3.10.1): no effect.
            lock(&cur.gc.ctx).flush();
        }
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglCopyBuffers(
    dpy: EGLDisplay,
    surface: EGLSurface,
    target: EGLNativePixmapType,
) -> EGLBoolean {
    run(NO, || {
        let (d, s) = initialized(dpy)?;
        let sf = s
            .surfaces
            .get(&(surface as usize))
            .cloned()
            .ok_or(EGL_BAD_SURFACE)?;
        drop(s);
        if d.platform != EGL_PLATFORM_X11_KHR || target == 0 {
            return Err(EGL_BAD_NATIVE_PIXMAP);
        }
        let x = xlib::xlib().ok_or(EGL_BAD_NATIVE_PIXMAP)?;
        let xd = lock(&d.state).x;
        let (_, _, depth) =
            crate::glx::geometry(x, xd as *mut c_void, target).ok_or(EGL_BAD_NATIVE_PIXMAP)?;
        let visual = sf.config.visual.ok_or(EGL_BAD_MATCH)?;
        if depth != visual.depth {
            return Err(EGL_BAD_MATCH);
        }
        let mut pixmap = Target::new(xd as *mut c_void, target, visual, true, false);
        // The surface's colour buffer (the one drawn to: BACK of a back-buffered one),
        // from the calling thread's context when it holds the buffers.
        let mut show = |fb: &mut Framebuffer, back: bool| {
            if back {
                fb.swap();
            }
            let resolved = (fb.scale > 1).then(|| fb.resolved_front());
            pixmap.show(resolved.as_ref().unwrap_or(fb));
            if back {
                fb.swap();
            }
        };
        let cur = current().filter(|c| c.draw.as_ref().is_some_and(|s| Arc::ptr_eq(s, &sf)));
        if let Some(cur) = cur {
            let mut c = lock(&cur.gc.ctx);
            c.flush();
            let back = c.window_fb().has_back();
            show(c.window_fb_mut(), back);
        } else if lock(&sf.thread).is_some() {
            // Held by a context current on another thread.
            return Err(EGL_BAD_ACCESS);
        } else if let Some(fb) = lock(&sf.parked).0.as_mut() {
            let back = fb.has_back();
            show(fb, back);
        }
        pixmap.release();
        Ok(YES)
    })
}

// ---- sync objects (EGL 1.5 section 3.8) ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglCreateSync(
    dpy: EGLDisplay,
    type_: EGLenum,
    attrib_list: *const EGLAttrib,
) -> EGLSync {
    run(std::ptr::null_mut(), || {
        let (d, mut s) = initialized(dpy)?;
        // SAFETY: an EGL_NONE-terminated list (EGL contract).
        let a = unsafe { config::attrib_pairs(attrib_list, |_| false) }?;
        if type_ as EGLint != EGL_SYNC_FENCE {
            return Err(EGL_BAD_PARAMETER);
        }
        if !a.is_empty() {
            return Err(EGL_BAD_ATTRIBUTE);
        }
        // A fence needs a current context on this display.
        let cur = current()
            .filter(|c| std::ptr::eq(c.dpy, d))
            .ok_or(EGL_BAD_MATCH)?;
        // softgl's commands complete when what is pending is drawn: the fence is
        // signaled once the flush returns.
        lock(&cur.gc.ctx).flush();
        let b = Box::new(SyncObject {
            kind: EGL_SYNC_FENCE,
        });
        let h = &*b as *const SyncObject as usize;
        s.syncs.insert(h, b);
        Ok(h as EGLSync)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglDestroySync(dpy: EGLDisplay, sync: EGLSync) -> EGLBoolean {
    run(NO, || {
        let (_, mut s) = initialized(dpy)?;
        s.syncs.remove(&(sync as usize)).ok_or(EGL_BAD_PARAMETER)?;
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglClientWaitSync(
    dpy: EGLDisplay,
    sync: EGLSync,
    flags: EGLint,
    _timeout: EGLTime,
) -> EGLint {
    run(EGL_FALSE as EGLint, || {
        let (_, s) = initialized(dpy)?;
        s.syncs.get(&(sync as usize)).ok_or(EGL_BAD_PARAMETER)?;
        if flags & !EGL_SYNC_FLUSH_COMMANDS_BIT != 0 {
            return Err(EGL_BAD_PARAMETER);
        }
        // Fences are signaled when made.
        Ok(EGL_CONDITION_SATISFIED)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglWaitSync(dpy: EGLDisplay, sync: EGLSync, flags: EGLint) -> EGLBoolean {
    run(NO, || {
        let (_, s) = initialized(dpy)?;
        s.syncs.get(&(sync as usize)).ok_or(EGL_BAD_PARAMETER)?;
        if current().is_none() {
            return Err(EGL_BAD_MATCH);
        }
        if flags != 0 {
            return Err(EGL_BAD_PARAMETER);
        }
        Ok(YES)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglGetSyncAttrib(
    dpy: EGLDisplay,
    sync: EGLSync,
    attribute: EGLint,
    value: *mut EGLAttrib,
) -> EGLBoolean {
    run(NO, || {
        let (_, s) = initialized(dpy)?;
        let so = s.syncs.get(&(sync as usize)).ok_or(EGL_BAD_PARAMETER)?;
        let v = match attribute {
            EGL_SYNC_TYPE => so.kind,
            EGL_SYNC_STATUS => EGL_SIGNALED,
            EGL_SYNC_CONDITION => EGL_SYNC_PRIOR_COMMANDS_COMPLETE,
            _ => return Err(EGL_BAD_ATTRIBUTE),
        };
        if value.is_null() {
            return Err(EGL_BAD_PARAMETER);
        }
        // SAFETY: non-NULL out-pointer.
        unsafe { value.write_unaligned(v as EGLAttrib) };
        Ok(YES)
    })
}

// ---- images (EGL 1.5 section 3.9) ----

#[unsafe(no_mangle)]
pub extern "C" fn eglCreateImage(
    dpy: EGLDisplay,
    _ctx: EGLContext,
    _target: EGLenum,
    _buffer: EGLClientBuffer,
    _attrib_list: *const EGLAttrib,
) -> EGLImage {
    run(std::ptr::null_mut(), || {
        let _ = initialized(dpy)?;
        // No image source (EGL_GL_TEXTURE_2D, renderbuffers …) is offered yet.
        Err(EGL_BAD_PARAMETER)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn eglDestroyImage(dpy: EGLDisplay, _image: EGLImage) -> EGLBoolean {
    run(NO, || {
        let _ = initialized(dpy)?;
        // eglCreateImage makes none, so no handle is an image.
        Err(EGL_BAD_PARAMETER)
    })
}

// ---- function lookup ----

#[unsafe(no_mangle)]
pub unsafe extern "C" fn eglGetProcAddress(procname: *const c_char) -> EGLproc {
    if procname.is_null() {
        return None;
    }
    // SAFETY: a NUL-terminated C string (EGL contract).
    let name = unsafe { CStr::from_ptr(procname) };
    std::panic::catch_unwind(|| proc_address(name)).unwrap_or(None)
}

/// Every exported EGL and GL function (EGL_KHR_get_all_proc_addresses: core ones too).
pub fn proc_address(name: &CStr) -> EGLproc {
    let n = name.to_bytes();
    if !(n.starts_with(b"egl") || (n.starts_with(b"gl") && !n.starts_with(b"glX"))) {
        return None;
    }
    crate::osmesa::exported(name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn context_versions_per_api() {
        let v = |major, minor| {
            [
                (EGL_CONTEXT_MAJOR_VERSION, major),
                (EGL_CONTEXT_MINOR_VERSION, minor),
            ]
        };
        // OpenGL 1.0-1.5; OpenGL ES 1.0 and 1.1 only (no ES 2 or later).
        assert_eq!(check_context_attribs(&v(1, 5), false), Ok(()));
        assert_eq!(check_context_attribs(&v(1, 5), true), Err(EGL_BAD_MATCH));
        assert_eq!(check_context_attribs(&v(1, 1), true), Ok(()));
        assert_eq!(check_context_attribs(&[], true), Ok(()));
        assert_eq!(
            check_context_attribs(&[(EGL_CONTEXT_CLIENT_VERSION, 2)], true),
            Err(EGL_BAD_MATCH)
        );
        // OpenGL's own attributes are not ES ones.
        let profile = [(EGL_CONTEXT_OPENGL_PROFILE_MASK, 2)];
        assert_eq!(check_context_attribs(&profile, false), Ok(()));
        assert_eq!(
            check_context_attribs(&profile, true),
            Err(EGL_BAD_ATTRIBUTE)
        );
        let forward = [(
            EGL_CONTEXT_FLAGS_KHR,
            EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR,
        )];
        assert_eq!(
            check_context_attribs(&forward, true),
            Err(EGL_BAD_ATTRIBUTE)
        );
        assert_eq!(check_context_attribs(&forward, false), Err(EGL_BAD_MATCH));
    }
}
