//! The few Xlib and MIT-SHM functions and structures GLX needs, found at run time in the
//! calling process (libX11 is not linked), so softgl also loads where there is no X.
//! The structures are laid out as Xlib.h, Xutil.h and XShm.h lay them out on LP64
//! (`tests/glx.rs` compares them with the C headers' `sizeof`/`offsetof`).
#![allow(non_snake_case, non_camel_case_types, non_upper_case_globals)]

use std::ffi::{c_char, c_int, c_long, c_uint, c_ulong, c_void};
use std::sync::OnceLock;

pub type Display = c_void;
pub type XID = c_ulong;
pub type Drawable = XID;
pub type Window = XID;
pub type Pixmap = XID;
pub type VisualID = c_ulong;
pub type Bool = c_int;
pub type Status = c_int;
pub type GC = *mut c_void;
pub type ShmSeg = c_ulong;

pub const None_: XID = 0;
pub const Success: c_int = 0;
pub const BadValue: u8 = 2;
pub const BadFont: u8 = 7;
pub const BadMatch: u8 = 8;
pub const BadAccess: u8 = 10;
pub const BadAlloc: u8 = 11;
pub const ZPixmap: c_int = 2;
pub const LSBFirst: c_int = 0;
pub const TrueColor: c_int = 4;
pub const DirectColor: c_int = 5;
pub const VisualIDMask: c_long = 0x1;
pub const VisualScreenMask: c_long = 0x2;

/// Xlib.h `Visual`.
#[repr(C)]
pub struct Visual {
    pub ext_data: *mut c_void,
    pub visualid: VisualID,
    pub class: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub bits_per_rgb: c_int,
    pub map_entries: c_int,
}

/// Xutil.h `XVisualInfo`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct XVisualInfo {
    pub visual: *mut Visual,
    pub visualid: VisualID,
    pub screen: c_int,
    pub depth: c_int,
    pub class: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub colormap_size: c_int,
    pub bits_per_rgb: c_int,
}

/// Xlib.h `XImage`'s function table.
#[repr(C)]
pub struct XImageFuncs {
    pub create_image: *mut c_void,
    pub destroy_image: Option<unsafe extern "C" fn(*mut XImage) -> c_int>,
    pub get_pixel: *mut c_void,
    pub put_pixel: Option<unsafe extern "C" fn(*mut XImage, c_int, c_int, c_ulong) -> c_int>,
    pub sub_image: *mut c_void,
    pub add_pixel: *mut c_void,
}

/// Xlib.h `XImage`.
#[repr(C)]
pub struct XImage {
    pub width: c_int,
    pub height: c_int,
    pub xoffset: c_int,
    pub format: c_int,
    pub data: *mut c_char,
    pub byte_order: c_int,
    pub bitmap_unit: c_int,
    pub bitmap_bit_order: c_int,
    pub bitmap_pad: c_int,
    pub depth: c_int,
    pub bytes_per_line: c_int,
    pub bits_per_pixel: c_int,
    pub red_mask: c_ulong,
    pub green_mask: c_ulong,
    pub blue_mask: c_ulong,
    pub obdata: *mut c_char,
    pub f: XImageFuncs,
}

/// XShm.h `XShmSegmentInfo`.
#[repr(C)]
pub struct XShmSegmentInfo {
    pub shmseg: ShmSeg,
    pub shmid: c_int,
    pub shmaddr: *mut c_char,
    pub readOnly: Bool,
}

/// Xlib.h `XErrorEvent`.
#[repr(C)]
pub struct XErrorEvent {
    pub type_: c_int,
    pub display: *mut Display,
    pub resourceid: XID,
    pub serial: c_ulong,
    pub error_code: u8,
    pub request_code: u8,
    pub minor_code: u8,
}

/// Xlib.h `XCharStruct`: one glyph's metrics.
#[repr(C)]
#[derive(Clone, Copy, Default)]
pub struct XCharStruct {
    pub lbearing: i16,
    pub rbearing: i16,
    pub width: i16,
    pub ascent: i16,
    pub descent: i16,
    pub attributes: u16,
}

/// Xlib.h `XFontStruct`, as XQueryFont returns it.
#[repr(C)]
pub struct XFontStruct {
    pub ext_data: *mut c_void,
    pub fid: XID,
    pub direction: c_uint,
    pub min_char_or_byte2: c_uint,
    pub max_char_or_byte2: c_uint,
    pub min_byte1: c_uint,
    pub max_byte1: c_uint,
    pub all_chars_exist: Bool,
    pub default_char: c_uint,
    pub n_properties: c_int,
    pub properties: *mut c_void,
    pub min_bounds: XCharStruct,
    pub max_bounds: XCharStruct,
    pub per_char: *mut XCharStruct,
    pub ascent: c_int,
    pub descent: c_int,
}

/// Xlib.h `XChar2b`, a glyph index of a two-byte font.
#[repr(C)]
pub struct XChar2b {
    pub byte1: u8,
    pub byte2: u8,
}

pub const XYPixmap: c_int = 1;

pub type XErrorHandler = Option<unsafe extern "C" fn(*mut Display, *mut XErrorEvent) -> c_int>;

/// Xlib.h `XExtCodes`: what XAddExtension hands out for a display.
#[repr(C)]
pub struct XExtCodes {
    pub extension: c_int,
    pub major_opcode: c_int,
    pub first_event: c_int,
    pub first_error: c_int,
}

/// Xlibint.h's close-display hook: called inside XCloseDisplay, before the connection
/// is gone.
pub type CloseDisplayProc = Option<unsafe extern "C" fn(*mut Display, *mut XExtCodes) -> c_int>;

/// The libX11 functions, resolved once.
pub struct Xlib {
    pub XGetVisualInfo: unsafe extern "C" fn(
        *mut Display,
        c_long,
        *mut XVisualInfo,
        *mut c_int,
    ) -> *mut XVisualInfo,
    pub XFree: unsafe extern "C" fn(*mut c_void) -> c_int,
    pub XDefaultScreen: unsafe extern "C" fn(*mut Display) -> c_int,
    pub XScreenCount: unsafe extern "C" fn(*mut Display) -> c_int,
    pub XRootWindow: unsafe extern "C" fn(*mut Display, c_int) -> Window,
    pub XGetGeometry: unsafe extern "C" fn(
        *mut Display,
        Drawable,
        *mut Window,
        *mut c_int,
        *mut c_int,
        *mut c_uint,
        *mut c_uint,
        *mut c_uint,
        *mut c_uint,
    ) -> Status,
    pub XCreateGC: unsafe extern "C" fn(*mut Display, Drawable, c_ulong, *mut c_void) -> GC,
    pub XFreeGC: unsafe extern "C" fn(*mut Display, GC) -> c_int,
    pub XCreateImage: unsafe extern "C" fn(
        *mut Display,
        *mut Visual,
        c_uint,
        c_int,
        c_int,
        *mut c_char,
        c_uint,
        c_uint,
        c_int,
        c_int,
    ) -> *mut XImage,
    pub XPutImage: unsafe extern "C" fn(
        *mut Display,
        Drawable,
        GC,
        *mut XImage,
        c_int,
        c_int,
        c_int,
        c_int,
        c_uint,
        c_uint,
    ) -> c_int,
    pub XSync: unsafe extern "C" fn(*mut Display, Bool) -> c_int,
    pub XFlush: unsafe extern "C" fn(*mut Display) -> c_int,
    pub XSetErrorHandler: unsafe extern "C" fn(XErrorHandler) -> XErrorHandler,
    pub XAddExtension: unsafe extern "C" fn(*mut Display) -> *mut XExtCodes,
    pub XESetCloseDisplay:
        unsafe extern "C" fn(*mut Display, c_int, CloseDisplayProc) -> CloseDisplayProc,
    pub XQueryExtension: unsafe extern "C" fn(
        *mut Display,
        *const c_char,
        *mut c_int,
        *mut c_int,
        *mut c_int,
    ) -> Bool,
    pub XCreatePixmap:
        unsafe extern "C" fn(*mut Display, Drawable, c_uint, c_uint, c_uint) -> Pixmap,
    pub XFreePixmap: unsafe extern "C" fn(*mut Display, Pixmap) -> c_int,
    pub XNextRequest: unsafe extern "C" fn(*mut Display) -> c_ulong,
    pub XQueryFont: unsafe extern "C" fn(*mut Display, XID) -> *mut XFontStruct,
    pub XFreeFontInfo: unsafe extern "C" fn(*mut *mut c_char, *mut XFontStruct, c_int) -> c_int,
    pub XSetForeground: unsafe extern "C" fn(*mut Display, GC, c_ulong) -> c_int,
    pub XSetFont: unsafe extern "C" fn(*mut Display, GC, XID) -> c_int,
    pub XFillRectangle:
        unsafe extern "C" fn(*mut Display, Drawable, GC, c_int, c_int, c_uint, c_uint) -> c_int,
    pub XDrawString: unsafe extern "C" fn(
        *mut Display,
        Drawable,
        GC,
        c_int,
        c_int,
        *const c_char,
        c_int,
    ) -> c_int,
    pub XDrawString16: unsafe extern "C" fn(
        *mut Display,
        Drawable,
        GC,
        c_int,
        c_int,
        *const XChar2b,
        c_int,
    ) -> c_int,
    pub XGetImage: unsafe extern "C" fn(
        *mut Display,
        Drawable,
        c_int,
        c_int,
        c_uint,
        c_uint,
        c_ulong,
        c_int,
    ) -> *mut XImage,
    pub XGetPixel: unsafe extern "C" fn(*mut XImage, c_int, c_int) -> c_ulong,
}

/// The MIT-SHM functions of libXext, when it can be found.
pub struct XShm {
    pub XShmQueryExtension: unsafe extern "C" fn(*mut Display) -> Bool,
    pub XShmCreateImage: unsafe extern "C" fn(
        *mut Display,
        *mut Visual,
        c_uint,
        c_int,
        *mut c_char,
        *mut XShmSegmentInfo,
        c_uint,
        c_uint,
    ) -> *mut XImage,
    pub XShmAttach: unsafe extern "C" fn(*mut Display, *mut XShmSegmentInfo) -> Bool,
    pub XShmDetach: unsafe extern "C" fn(*mut Display, *mut XShmSegmentInfo) -> Bool,
    pub XShmPutImage: unsafe extern "C" fn(
        *mut Display,
        Drawable,
        GC,
        *mut XImage,
        c_int,
        c_int,
        c_int,
        c_int,
        c_uint,
        c_uint,
        Bool,
    ) -> Bool,
}

/// A symbol from the process (the libraries it already loaded), else from `lib`.
fn symbol(name: &[u8], lib: &[u8]) -> Option<*mut c_void> {
    debug_assert!(name.ends_with(b"\0") && lib.ends_with(b"\0"));
    // SAFETY: both names are NUL-terminated; RTLD_DEFAULT searches the global scope.
    let p = unsafe { libc::dlsym(libc::RTLD_DEFAULT, name.as_ptr().cast()) };
    if !p.is_null() {
        return Some(p);
    }
    // A library the program loaded privately (dlopen RTLD_LOCAL) is found by its soname;
    // in a process without X this loads nothing unless the library is installed.
    // SAFETY: NUL-terminated soname; dlopen has no other precondition.
    let h = unsafe { libc::dlopen(lib.as_ptr().cast(), libc::RTLD_LAZY) };
    if h.is_null() {
        return None;
    }
    // SAFETY: h is a live handle; the name is NUL-terminated.
    let p = unsafe { libc::dlsym(h, name.as_ptr().cast()) };
    (!p.is_null()).then_some(p)
}

macro_rules! resolve {
    ($lib:expr, $ty:ident { $($f:ident),* $(,)? }) => {{
        Some($ty {
            $($f: {
                let p = symbol(concat!(stringify!($f), "\0").as_bytes(), $lib)?;
                // SAFETY: the symbol of this name in libX11/libXext has the C signature
                // declared for the field (from Xlib.h / XShm.h).
                unsafe { std::mem::transmute::<*mut c_void, _>(p) }
            },)*
        })
    }};
}

/// libX11, or None in a process that has no X library.
#[allow(clippy::missing_transmute_annotations)] // each field's type is the annotation
pub fn xlib() -> Option<&'static Xlib> {
    static X: OnceLock<Option<Xlib>> = OnceLock::new();
    X.get_or_init(|| {
        resolve!(
            b"libX11.so.6\0",
            Xlib {
                XGetVisualInfo,
                XFree,
                XDefaultScreen,
                XScreenCount,
                XRootWindow,
                XGetGeometry,
                XCreateGC,
                XFreeGC,
                XCreateImage,
                XPutImage,
                XSync,
                XFlush,
                XSetErrorHandler,
                XAddExtension,
                XESetCloseDisplay,
                XQueryExtension,
                XCreatePixmap,
                XFreePixmap,
                XNextRequest,
                XQueryFont,
                XFreeFontInfo,
                XSetForeground,
                XSetFont,
                XFillRectangle,
                XDrawString,
                XDrawString16,
                XGetImage,
                XGetPixel,
            }
        )
    })
    .as_ref()
}

/// MIT-SHM from libXext, or None.
#[allow(clippy::missing_transmute_annotations)] // each field's type is the annotation
pub fn xshm() -> Option<&'static XShm> {
    static S: OnceLock<Option<XShm>> = OnceLock::new();
    S.get_or_init(|| {
        resolve!(
            b"libXext.so.6\0",
            XShm {
                XShmQueryExtension,
                XShmCreateImage,
                XShmAttach,
                XShmDetach,
                XShmPutImage,
            }
        )
    })
    .as_ref()
}

// ---- trapping X errors around requests that may fail ----

use std::sync::Mutex;
use std::sync::atomic::{AtomicU8, Ordering};

static TRAPPED: AtomicU8 = AtomicU8::new(0);
thread_local! {
    /// This thread is inside `trapped`: errors it reports go to the trap.
    static IN_TRAP: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}
/// Error handlers are process-wide: one trap at a time.
static TRAP: Mutex<()> = Mutex::new(());

unsafe extern "C" fn trap_handler(_: *mut Display, e: *mut XErrorEvent) -> c_int {
    if !e.is_null() {
        // SAFETY: Xlib passes a valid event to its error handler.
        let code = unsafe { (*e).error_code };
        let _ = TRAPPED.compare_exchange(0, code.max(1), Ordering::SeqCst, Ordering::SeqCst);
    }
    0
}

/// Run `f` with X errors caught instead of reaching the program's handler (which by
/// default exits); returns f's result and the first X error code, if any.
///
/// # Safety
/// `dpy` is a live Display.
pub unsafe fn trapped<R>(x: &Xlib, dpy: *mut Display, f: impl FnOnce() -> R) -> (R, Option<u8>) {
    let _one = TRAP.lock().unwrap_or_else(|e| e.into_inner());
    // SAFETY: dpy is live (caller); XSync drains earlier requests so their errors go to
    // the program's handler, not ours.
    unsafe { (x.XSync)(dpy, 0) };
    TRAPPED.store(0, Ordering::SeqCst);
    // SAFETY: installing a handler is always allowed; the old one is put back below.
    let old = unsafe { (x.XSetErrorHandler)(Some(trap_handler)) };
    let _ = IN_TRAP.try_with(|t| t.set(true));
    let r = f();
    let _ = IN_TRAP.try_with(|t| t.set(false));
    // SAFETY: as above: the errors of f's requests arrive by this XSync.
    unsafe {
        (x.XSync)(dpy, 0);
        (x.XSetErrorHandler)(old);
    }
    let code = TRAPPED.swap(0, Ordering::SeqCst);
    (r, (code != 0).then_some(code))
}

/// Deliver an X error to the program's error handler, as a server's error reply would
/// be (the default handler prints it and exits, as with any X error).
///
/// # Safety
/// `dpy` is a live Display.
pub unsafe fn send_error(
    x: &Xlib,
    dpy: *mut Display,
    code: u8,
    major: u8,
    minor: u8,
    resource: XID,
) {
    let handler = if IN_TRAP.try_with(|t| t.get()).unwrap_or(false) {
        // Our own trap is the handler now (and holds TRAP).
        Some(trap_handler as unsafe extern "C" fn(*mut Display, *mut XErrorEvent) -> c_int)
    } else {
        let _one = TRAP.lock().unwrap_or_else(|e| e.into_inner());
        // SAFETY: reading the installed handler means replacing it; it is put back at once.
        unsafe {
            let h = (x.XSetErrorHandler)(None);
            (x.XSetErrorHandler)(h);
            h
        }
    };
    let Some(handler) = handler else {
        return;
    };
    let mut ev = XErrorEvent {
        type_: 0,
        display: dpy,
        resourceid: resource,
        // SAFETY: dpy is live.
        serial: unsafe { (x.XNextRequest)(dpy) }.wrapping_sub(1),
        error_code: code,
        request_code: major,
        minor_code: minor,
    };
    // SAFETY: the program's handler takes the display and an error event.
    unsafe { handler(dpy, &mut ev) };
}
