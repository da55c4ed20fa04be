//! softgl as a libglvnd GLX vendor (`libGLX_softgl.so.0`, chosen with
//! `__GLX_VENDOR_LIBRARY_NAME=softgl`): `__glx_Main` hands libGLX the functions of
//! `/usr/include/glvnd/libglxabi.h`'s `__GLXapiImports`. libGLX dispatches GLX 1.4
//! and every GL function itself, finding softgl's through `getProcAddress`; the one
//! GLX extension function softgl has beyond GLX 1.4, glXCreateContextAttribsARB, gets
//! the dispatch stub below (vendor of the FBConfig, then the new context recorded as
//! that vendor's, which libGLX cannot do for a function it does not know).

use std::ffi::{CStr, c_int, c_uchar, c_void};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicI32, Ordering};

use super::xlib::{Bool, Display, XID};
use super::{GLXContext, GLXFBConfig};

type Vendor = *mut c_void;

/// libglxabi.h `__GLXapiExports`, in its order.
#[repr(C)]
pub struct Exports {
    pub getDynDispatch: unsafe extern "C" fn(*mut Display, c_int) -> Vendor,
    pub getCurrentDynDispatch: unsafe extern "C" fn() -> Vendor,
    pub fetchDispatchEntry: unsafe extern "C" fn(Vendor, c_int) -> *mut c_void,
    pub getCurrentContext: unsafe extern "C" fn() -> GLXContext,
    pub addVendorContextMapping: unsafe extern "C" fn(*mut Display, GLXContext, Vendor) -> c_int,
    pub removeVendorContextMapping: unsafe extern "C" fn(*mut Display, GLXContext),
    pub vendorFromContext: unsafe extern "C" fn(GLXContext) -> Vendor,
    pub addVendorFBConfigMapping: unsafe extern "C" fn(*mut Display, GLXFBConfig, Vendor) -> c_int,
    pub removeVendorFBConfigMapping: unsafe extern "C" fn(*mut Display, GLXFBConfig),
    pub vendorFromFBConfig: unsafe extern "C" fn(*mut Display, GLXFBConfig) -> Vendor,
    pub addVendorDrawableMapping: unsafe extern "C" fn(*mut Display, XID, Vendor) -> c_int,
    pub removeVendorDrawableMapping: unsafe extern "C" fn(*mut Display, XID),
    pub vendorFromDrawable: unsafe extern "C" fn(*mut Display, XID) -> Vendor,
}

/// libglxabi.h `__GLXapiImports`: the required fields (the optional ones after them —
/// error notification, entry-point patching — stay NULL).
#[repr(C)]
pub struct Imports {
    pub isScreenSupported: Option<unsafe extern "C" fn(*mut Display, c_int) -> Bool>,
    pub getProcAddress: Option<unsafe extern "C" fn(*const c_uchar) -> *mut c_void>,
    pub getDispatchAddress: Option<unsafe extern "C" fn(*const c_uchar) -> *mut c_void>,
    pub setDispatchIndex: Option<unsafe extern "C" fn(*const c_uchar, c_int)>,
}

const ABI_MAJOR: u32 = 1;

struct Libglx(&'static Exports);
// SAFETY: a table of function pointers libGLX never changes.
unsafe impl Send for Libglx {}
unsafe impl Sync for Libglx {}
static EXPORTS: OnceLock<Libglx> = OnceLock::new();

#[unsafe(no_mangle)]
pub unsafe extern "C" fn __glx_Main(
    version: u32,
    exports: *const Exports,
    _vendor: Vendor,
    imports: *mut Imports,
) -> Bool {
    if version >> 16 != ABI_MAJOR || exports.is_null() || imports.is_null() {
        return 0;
    }
    // SAFETY: libGLX's exports table lives as long as the vendor is loaded.
    let _ = EXPORTS.set(Libglx(unsafe { &*exports }));
    // SAFETY: libGLX's imports table, which the vendor fills.
    unsafe {
        (*imports).isScreenSupported = Some(is_screen_supported);
        (*imports).getProcAddress = Some(get_proc_address);
        (*imports).getDispatchAddress = Some(get_dispatch_address);
        (*imports).setDispatchIndex = Some(set_dispatch_index);
    }
    1
}

/// Every screen with a visual GL can draw to (softgl needs no GLX on the server).
unsafe extern "C" fn is_screen_supported(dpy: *mut Display, screen: c_int) -> Bool {
    let Some(x) = super::xlib::xlib() else {
        return 0;
    };
    std::panic::catch_unwind(|| !super::config::configs(x, dpy, screen).is_empty()).unwrap_or(false)
        as Bool
}

unsafe extern "C" fn get_proc_address(name: *const c_uchar) -> *mut c_void {
    if name.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: a NUL-terminated name from libGLX.
    let n = unsafe { CStr::from_ptr(name.cast()) };
    std::panic::catch_unwind(|| crate::osmesa::proc_address(n))
        .ok()
        .flatten()
        .map_or(std::ptr::null_mut(), |f| f as *mut c_void)
}

const CREATE_CONTEXT_ATTRIBS: &[u8] = b"glXCreateContextAttribsARB";
static INDEX: AtomicI32 = AtomicI32::new(-1);

fn is_create_context_attribs(name: *const c_uchar) -> bool {
    // SAFETY: a NUL-terminated name from libGLX.
    !name.is_null() && unsafe { CStr::from_ptr(name.cast()) }.to_bytes() == CREATE_CONTEXT_ATTRIBS
}

unsafe extern "C" fn get_dispatch_address(name: *const c_uchar) -> *mut c_void {
    if is_create_context_attribs(name) {
        dispatch_create_context_attribs as *mut c_void
    } else {
        std::ptr::null_mut()
    }
}

unsafe extern "C" fn set_dispatch_index(name: *const c_uchar, index: c_int) {
    if is_create_context_attribs(name) {
        INDEX.store(index, Ordering::Release);
    }
}

unsafe extern "C" fn dispatch_create_context_attribs(
    dpy: *mut Display,
    config: GLXFBConfig,
    share: GLXContext,
    direct: Bool,
    attribs: *const c_int,
) -> GLXContext {
    type F = unsafe extern "C" fn(
        *mut Display,
        GLXFBConfig,
        GLXContext,
        Bool,
        *const c_int,
    ) -> GLXContext;
    let Some(e) = EXPORTS.get().map(|e| e.0) else {
        return std::ptr::null_mut();
    };
    let index = INDEX.load(Ordering::Acquire);
    // SAFETY: libGLX's own lookups, with the application's display and config.
    let vendor = unsafe { (e.vendorFromFBConfig)(dpy, config) };
    if vendor.is_null() || index < 0 {
        return std::ptr::null_mut();
    }
    // SAFETY: as above, with a vendor libGLX gave and the index it assigned.
    let f = unsafe { (e.fetchDispatchEntry)(vendor, index) };
    if f.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: the owning vendor's glXCreateContextAttribsARB, of this signature.
    let ctx =
        unsafe { std::mem::transmute::<*mut c_void, F>(f)(dpy, config, share, direct, attribs) };
    // SAFETY: libGLX records which vendor the new context belongs to.
    if !ctx.is_null() && unsafe { (e.addVendorContextMapping)(dpy, ctx, vendor) } != 0 {
        // libGLX could not record it (no memory): the context is unusable through it.
        return std::ptr::null_mut();
    }
    ctx
}
