//! One softgl by every name, also under LD_PRELOAD. A program that preloads softgl and
//! then asks for `dlopen("libGL.so.1")` (piglit's waffle, GLFW, PyOpenGL do) would get
//! Mesa's library beside softgl — the loader knows softgl by its soname,
//! libsoftgl.so.1, not by Mesa's names — and calls through that handle would miss
//! softgl. softgl therefore exports `dlopen`: a bare Mesa library name (no slash) opens
//! softgl itself; every other request goes to the C library's dlopen unchanged.
//!
//! The definition only takes effect where softgl comes before the C library in the
//! global symbol search (preloaded, or linked by a program before libc); a library that
//! dlopens softgl privately keeps the C library's dlopen for itself.

use std::ffi::{CStr, c_char, c_int, c_void};
use std::sync::OnceLock;

type DlOpen = unsafe extern "C" fn(*const c_char, c_int) -> *mut c_void;

/// The names that mean softgl (Mesa's and libglvnd's sonames and link names).
const NAMES: &[&[u8]] = &[
    b"libGL.so.1",
    b"libGL.so",
    b"libOSMesa.so.8",
    b"libOSMesa.so",
    b"libGLU.so.1",
    b"libGLU.so",
    b"libEGL.so.1",
    b"libEGL.so",
    b"libOpenGL.so.0",
    b"libOpenGL.so",
];

/// The C library's dlopen: the next definition after softgl's in the search order.
fn real_dlopen() -> Option<DlOpen> {
    static REAL: OnceLock<usize> = OnceLock::new();
    let p = *REAL.get_or_init(|| {
        // SAFETY: dlsym with RTLD_NEXT and a NUL-terminated name has no precondition.
        let p = unsafe { libc::dlsym(libc::RTLD_NEXT, c"dlopen".as_ptr()) };
        if p.is_null() || std::ptr::eq(p as *const (), dlopen as *const ()) {
            return 0;
        }
        p as usize
    });
    // SAFETY: a non-zero p is the C library's dlopen, of this signature.
    (p != 0).then(|| unsafe { std::mem::transmute::<usize, DlOpen>(p) })
}

/// softgl's own file, opened again (the reference count the caller's dlclose drops).
fn open_self(real: DlOpen, flags: c_int) -> Option<*mut c_void> {
    // SAFETY: zeroed Dl_info is a valid out-parameter.
    let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
    // SAFETY: dladdr only reads the address of one of our functions.
    let ok = unsafe { libc::dladdr(real_dlopen as *const c_void, &mut info) };
    if ok == 0 || info.dli_fname.is_null() {
        return None;
    }
    // SAFETY: the path of an object already loaded; RTLD_NOLOAD loads no second copy.
    let h = unsafe {
        real(
            info.dli_fname,
            (flags & !libc::RTLD_NOLOAD) | libc::RTLD_NOLOAD,
        )
    };
    (!h.is_null()).then_some(h)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn dlopen(filename: *const c_char, flags: c_int) -> *mut c_void {
    let Some(real) = real_dlopen() else {
        return std::ptr::null_mut();
    };
    if !filename.is_null() {
        // SAFETY: dlopen's argument is a NUL-terminated path.
        let name = unsafe { CStr::from_ptr(filename) }.to_bytes();
        let mine = std::panic::catch_unwind(|| NAMES.contains(&name)).unwrap_or(false);
        if mine && let Ok(Some(h)) = std::panic::catch_unwind(|| open_self(real, flags)) {
            return h;
        }
    }
    // SAFETY: the caller's arguments, passed on unchanged.
    unsafe { real(filename, flags) }
}
