//! softgl as a libglvnd EGL vendor (`libEGL_softgl.so.0`, named by a JSON file in
//! `egl_vendor.d` or by `__EGL_VENDOR_LIBRARY_FILENAMES`): `__egl_Main` hands libEGL
//! the functions of `/usr/include/glvnd/libeglabi.h`'s `__EGLapiImports`. libEGL
//! dispatches EGL 1.5 and the GL functions itself (it finds softgl's through
//! `getProcAddress`); the extension functions it does not know — the device queries
//! and the EXT platform surface functions — get the dispatch stubs below, which find
//! the vendor that owns the display or device and call its function.

use std::ffi::{CStr, c_char, c_int, c_void};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicI32, Ordering};

use super::consts::*;
use super::*;

type Vendor = *mut c_void;

/// libeglabi.h `__EGLapiExports`, in its order.
#[repr(C)]
pub struct Exports {
    pub threadInit: unsafe extern "C" fn(),
    pub getCurrentApi: unsafe extern "C" fn() -> EGLenum,
    pub getCurrentVendor: unsafe extern "C" fn() -> Vendor,
    pub getCurrentContext: unsafe extern "C" fn() -> EGLContext,
    pub getCurrentDisplay: unsafe extern "C" fn() -> EGLDisplay,
    pub getCurrentSurface: unsafe extern "C" fn(EGLint) -> EGLSurface,
    pub fetchDispatchEntry: unsafe extern "C" fn(Vendor, c_int) -> *mut c_void,
    pub setEGLError: unsafe extern "C" fn(EGLint),
    pub setLastVendor: unsafe extern "C" fn(Vendor) -> EGLBoolean,
    pub getVendorFromDisplay: unsafe extern "C" fn(EGLDisplay) -> Vendor,
    pub getVendorFromDevice: unsafe extern "C" fn(EGLDeviceEXT) -> Vendor,
    pub setVendorForDevice: unsafe extern "C" fn(EGLDeviceEXT, Vendor) -> EGLBoolean,
}

/// libeglabi.h `__EGLapiImports`: the fields softgl fills (the optional ones after
/// them — entry-point patching, native platform detection — stay NULL).
#[repr(C)]
pub struct Imports {
    pub getPlatformDisplay:
        Option<unsafe extern "C" fn(EGLenum, *mut c_void, *const EGLAttrib) -> EGLDisplay>,
    pub getSupportsAPI: Option<extern "C" fn(EGLenum) -> EGLBoolean>,
    pub getVendorString: Option<extern "C" fn(c_int) -> *const c_char>,
    pub getProcAddress: Option<unsafe extern "C" fn(*const c_char) -> *mut c_void>,
    pub getDispatchAddress: Option<unsafe extern "C" fn(*const c_char) -> *mut c_void>,
    pub setDispatchIndex: Option<unsafe extern "C" fn(*const c_char, c_int)>,
}

const ABI_MAJOR: u32 = 0;

/// libEGL's exports (valid while softgl is loaded as its vendor).
struct Libegl(&'static Exports);
// SAFETY: a table of function pointers libEGL never changes.
unsafe impl Send for Libegl {}
unsafe impl Sync for Libegl {}
static EXPORTS: OnceLock<Libegl> = OnceLock::new();

fn exports() -> Option<&'static Exports> {
    EXPORTS.get().map(|e| e.0)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn __egl_Main(
    version: u32,
    exports: *const Exports,
    _vendor: Vendor,
    imports: *mut Imports,
) -> EGLBoolean {
    if version >> 16 != ABI_MAJOR || exports.is_null() || imports.is_null() {
        return EGL_FALSE;
    }
    // SAFETY: libEGL's exports table lives as long as the vendor is loaded.
    let _ = EXPORTS.set(Libegl(unsafe { &*exports }));
    // SAFETY: libEGL's imports table, which the vendor fills; the fields written are
    // the leading ones of every version of the ABI.
    unsafe {
        (*imports).getPlatformDisplay = Some(get_platform_display);
        (*imports).getSupportsAPI = Some(supports_api);
        (*imports).getVendorString = Some(vendor_string);
        (*imports).getProcAddress = Some(get_proc_address);
        (*imports).getDispatchAddress = Some(get_dispatch_address);
        (*imports).setDispatchIndex = Some(set_dispatch_index);
    }
    EGL_TRUE
}

/// eglGetDisplay (platform EGL_NONE: the default display) and eglGetPlatformDisplay.
unsafe extern "C" fn get_platform_display(
    platform: EGLenum,
    native: *mut c_void,
    attribs: *const EGLAttrib,
) -> EGLDisplay {
    if platform as EGLint == EGL_NONE {
        return eglGetDisplay(native);
    }
    // SAFETY: the application's arguments, passed through by libEGL.
    unsafe { eglGetPlatformDisplay(platform, native, attribs) }
}

extern "C" fn supports_api(api: EGLenum) -> EGLBoolean {
    matches!(api as EGLint, EGL_OPENGL_API | EGL_OPENGL_ES_API) as EGLBoolean
}

extern "C" fn vendor_string(name: c_int) -> *const c_char {
    // __EGL_VENDOR_STRING_PLATFORM_EXTENSIONS is the only name.
    if name == 0 {
        PLATFORM_EXTENSIONS.as_ptr()
    } else {
        std::ptr::null()
    }
}

unsafe extern "C" fn get_proc_address(name: *const c_char) -> *mut c_void {
    if name.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: a NUL-terminated name from libEGL.
    let n = unsafe { CStr::from_ptr(name) };
    proc_address(n).map_or(std::ptr::null_mut(), |f| f as *mut c_void)
}

/// The extension functions libEGL dispatches through softgl's stubs, and the index
/// libEGL gave each in its dispatch table (-1 until set).
const DISPATCHED: [&[u8]; 4] = [
    b"eglQueryDeviceAttribEXT",
    b"eglQueryDeviceStringEXT",
    b"eglCreatePlatformWindowSurfaceEXT",
    b"eglCreatePlatformPixmapSurfaceEXT",
];
static INDEX: [AtomicI32; 4] = [const { AtomicI32::new(-1) }; 4];

fn slot(name: *const c_char) -> Option<usize> {
    if name.is_null() {
        return None;
    }
    // SAFETY: a NUL-terminated name from libEGL.
    let n = unsafe { CStr::from_ptr(name) }.to_bytes();
    DISPATCHED.iter().position(|d| *d == n)
}

unsafe extern "C" fn get_dispatch_address(name: *const c_char) -> *mut c_void {
    match slot(name) {
        Some(0) => dispatch_query_device_attrib as *mut c_void,
        Some(1) => dispatch_query_device_string as *mut c_void,
        Some(2) => dispatch_window_surface as *mut c_void,
        Some(3) => dispatch_pixmap_surface as *mut c_void,
        _ => std::ptr::null_mut(),
    }
}

unsafe extern "C" fn set_dispatch_index(name: *const c_char, index: c_int) {
    if let Some(i) = slot(name) {
        INDEX[i].store(index, Ordering::Release);
    }
}

/// The function of `vendor` in slot `i` of libEGL's dispatch table.
fn entry(e: &Exports, vendor: Vendor, i: usize) -> *mut c_void {
    let index = INDEX[i].load(Ordering::Acquire);
    if vendor.is_null() || index < 0 {
        return std::ptr::null_mut();
    }
    // SAFETY: libEGL's own lookup, with a vendor it gave and an index it assigned.
    unsafe { (e.fetchDispatchEntry)(vendor, index) }
}

/// The vendor owning a device, its function in slot `i`, or the error recorded.
fn by_device(dev: EGLDeviceEXT, i: usize) -> Option<*mut c_void> {
    let e = exports()?;
    // SAFETY: libEGL's thread set-up and device lookup (any pointer is accepted).
    let vendor = unsafe {
        (e.threadInit)();
        (e.getVendorFromDevice)(dev)
    };
    let f = entry(e, vendor, i);
    if f.is_null() {
        // SAFETY: libEGL's error report.
        unsafe { (e.setEGLError)(EGL_BAD_DEVICE_EXT) };
        return None;
    }
    // SAFETY: as above.
    unsafe { (e.setLastVendor)(vendor) };
    Some(f)
}

fn by_display(dpy: EGLDisplay, i: usize) -> Option<*mut c_void> {
    let e = exports()?;
    // SAFETY: libEGL's thread set-up and display lookup (any pointer is accepted).
    let vendor = unsafe {
        (e.threadInit)();
        (e.getVendorFromDisplay)(dpy)
    };
    let f = entry(e, vendor, i);
    if f.is_null() {
        // SAFETY: libEGL's error report.
        unsafe { (e.setEGLError)(EGL_BAD_DISPLAY) };
        return None;
    }
    // SAFETY: as above.
    unsafe { (e.setLastVendor)(vendor) };
    Some(f)
}

unsafe extern "C" fn dispatch_query_device_attrib(
    dev: EGLDeviceEXT,
    attribute: EGLint,
    value: *mut EGLAttrib,
) -> EGLBoolean {
    type F = unsafe extern "C" fn(EGLDeviceEXT, EGLint, *mut EGLAttrib) -> EGLBoolean;
    let Some(f) = by_device(dev, 0) else {
        return EGL_FALSE;
    };
    // SAFETY: the owning vendor's eglQueryDeviceAttribEXT, of this signature.
    unsafe { std::mem::transmute::<*mut c_void, F>(f)(dev, attribute, value) }
}

unsafe extern "C" fn dispatch_query_device_string(
    dev: EGLDeviceEXT,
    name: EGLint,
) -> *const c_char {
    type F = unsafe extern "C" fn(EGLDeviceEXT, EGLint) -> *const c_char;
    let Some(f) = by_device(dev, 1) else {
        return std::ptr::null();
    };
    // SAFETY: the owning vendor's eglQueryDeviceStringEXT, of this signature.
    unsafe { std::mem::transmute::<*mut c_void, F>(f)(dev, name) }
}

type SurfaceFn =
    unsafe extern "C" fn(EGLDisplay, EGLConfig, *mut c_void, *const EGLint) -> EGLSurface;

unsafe extern "C" fn dispatch_window_surface(
    dpy: EGLDisplay,
    config: EGLConfig,
    native: *mut c_void,
    attribs: *const EGLint,
) -> EGLSurface {
    let Some(f) = by_display(dpy, 2) else {
        return std::ptr::null_mut();
    };
    // SAFETY: the owning vendor's eglCreatePlatformWindowSurfaceEXT.
    unsafe { std::mem::transmute::<*mut c_void, SurfaceFn>(f)(dpy, config, native, attribs) }
}

unsafe extern "C" fn dispatch_pixmap_surface(
    dpy: EGLDisplay,
    config: EGLConfig,
    native: *mut c_void,
    attribs: *const EGLint,
) -> EGLSurface {
    let Some(f) = by_display(dpy, 3) else {
        return std::ptr::null_mut();
    };
    // SAFETY: the owning vendor's eglCreatePlatformPixmapSurfaceEXT.
    unsafe { std::mem::transmute::<*mut c_void, SurfaceFn>(f)(dpy, config, native, attribs) }
}
