//! The OSMesa front end: Mesa's off-screen API (`GL/osmesa.h`), rendering into memory
//! the caller owns. softgl draws into its own tiled framebuffer and writes the result
//! into the caller's buffer, in the buffer's format, at glFlush/glFinish and whenever
//! the buffer is queried or released.
#![allow(non_snake_case, non_camel_case_types)]
#![allow(clippy::missing_safety_doc)]

use std::collections::HashSet;
use std::ffi::{CStr, c_char, c_void};
use std::sync::{Arc, Mutex};

use crate::context::{self, Context, ContextRef, Visual};
use crate::framebuffer::{Framebuffer, Rgba8};
use crate::gl::*;

pub const OSMESA_COLOR_INDEX: GLenum = GL_COLOR_INDEX;
pub const OSMESA_RGBA: GLenum = GL_RGBA;
pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_RGB: GLenum = GL_RGB;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;
pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;
pub const OSMESA_WIDTH: GLint = 0x20;
pub const OSMESA_HEIGHT: GLint = 0x21;
pub const OSMESA_FORMAT: GLint = 0x22;
pub const OSMESA_TYPE: GLint = 0x23;
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;
pub const OSMESA_DEPTH_BITS: GLint = 0x30;
pub const OSMESA_STENCIL_BITS: GLint = 0x31;
pub const OSMESA_ACCUM_BITS: GLint = 0x32;
pub const OSMESA_PROFILE: GLint = 0x33;
pub const OSMESA_CORE_PROFILE: GLint = 0x34;
pub const OSMESA_COMPAT_PROFILE: GLint = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: GLint = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: GLint = 0x37;

/// Largest buffer side OSMesaMakeCurrent accepts (as Mesa's).
pub const MAX_SIZE: GLint = crate::state::MAX_VIEWPORT;

/// The handle C programs hold.
pub struct osmesa_context {
    ctx: ContextRef,
    format: GLenum,
}
pub type OSMesaContext = *mut osmesa_context;
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

/// The caller's buffer a context draws into.
#[derive(Clone, Copy, PartialEq)]
pub struct Target {
    buffer: *mut c_void,
    format: GLenum,
    type_: GLenum,
    width: i32,
    height: i32,
    row_length: i32,
    y_up: bool,
}
// SAFETY: the pointer is written only while its context's mutex is held, and the
// OSMesa contract is that the buffer outlives its use with the context.
unsafe impl Send for Target {}

/// Handles that are alive, so a stale or forged pointer from C is refused, not followed.
static LIVE: Mutex<Option<HashSet<usize>>> = Mutex::new(None);

fn live() -> std::sync::MutexGuard<'static, Option<HashSet<usize>>> {
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// The context behind a handle, if the handle is alive.
fn lookup(h: OSMesaContext) -> Option<(ContextRef, GLenum)> {
    if h.is_null() || !live().as_ref().is_some_and(|s| s.contains(&(h as usize))) {
        return None;
    }
    // SAFETY: h is in LIVE, so it came from Box::into_raw and has not been freed
    // (DestroyContext removes it from LIVE under the same lock before freeing).
    let c = unsafe { &*h };
    Some((c.ctx.clone(), c.format))
}

fn guard<R>(default: R, f: impl FnOnce() -> R) -> R {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or(default)
}

fn bytes_per_pixel(format: GLenum, type_: GLenum) -> Option<usize> {
    Some(match (format, type_) {
        (OSMESA_RGBA, GL_UNSIGNED_BYTE)
        | (OSMESA_BGRA, GL_UNSIGNED_BYTE)
        | (OSMESA_ARGB, GL_UNSIGNED_BYTE) => 4,
        (OSMESA_RGBA, GL_UNSIGNED_SHORT) => 8,
        (OSMESA_RGBA, GL_FLOAT) => 16,
        (OSMESA_RGB, GL_UNSIGNED_BYTE) | (OSMESA_BGR, GL_UNSIGNED_BYTE) => 3,
        (OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5) => 2,
        _ => return None,
    })
}

fn encode(p: Rgba8, format: GLenum, type_: GLenum, out: &mut [u8]) {
    let [r, g, b, a] = p;
    match (format, type_) {
        (OSMESA_RGBA, GL_UNSIGNED_SHORT) => {
            for (i, c) in p.iter().enumerate() {
                out[2 * i..2 * i + 2].copy_from_slice(&(*c as u16 * 257).to_ne_bytes());
            }
        }
        (OSMESA_RGBA, GL_FLOAT) => {
            for (i, c) in p.iter().enumerate() {
                out[4 * i..4 * i + 4].copy_from_slice(&(*c as f32 / 255.0).to_ne_bytes());
            }
        }
        (OSMESA_RGBA, _) => out[..4].copy_from_slice(&[r, g, b, a]),
        (OSMESA_BGRA, _) => out[..4].copy_from_slice(&[b, g, r, a]),
        (OSMESA_ARGB, _) => out[..4].copy_from_slice(&[a, r, g, b]),
        (OSMESA_RGB, _) => out[..3].copy_from_slice(&[r, g, b]),
        (OSMESA_BGR, _) => out[..3].copy_from_slice(&[b, g, r]),
        (OSMESA_RGB_565, _) => {
            let v = ((r as u16 * 31 + 127) / 255) << 11
                | ((g as u16 * 63 + 127) / 255) << 5
                | ((b as u16 * 31 + 127) / 255);
            out[..2].copy_from_slice(&v.to_ne_bytes());
        }
        _ => {}
    }
}

impl Target {
    /// Write the framebuffer into the caller's buffer: the caller's rows are disjoint,
    /// so they are written in parallel, each straight from the tiles it crosses (at
    /// glFinish of a plain frame this copy was most of the time, on one thread).
    /// With `solid`, every pixel of the framebuffer is that colour: the caller's rows
    /// are filled with it rather than copied from the tiles (a glClear then glFinish
    /// reads no tile memory).
    fn write(&self, fb: &Framebuffer, solid: Option<Rgba8>) {
        use rayon::prelude::*;
        let Some(bpp) = bytes_per_pixel(self.format, self.type_) else {
            return;
        };
        let stride = self.row_length.max(self.width) as usize * bpp;
        let len = stride * (self.height as usize - 1) + self.width as usize * bpp;
        // SAFETY: OSMesaMakeCurrent's contract: the buffer holds `height` rows of
        // `row_length` (at least `width`) pixels of this format and type.
        let dst = unsafe { std::slice::from_raw_parts_mut(self.buffer as *mut u8, len) };
        let w = self.width.min(fb.width) as usize;
        let rows = self.height.min(fb.height);
        let (format, type_, height, y_up) = (self.format, self.type_, self.height, self.y_up);
        let plain = (format, type_) == (OSMESA_RGBA, GL_UNSIGNED_BYTE);
        dst.par_chunks_mut(stride)
            .enumerate()
            .for_each(|(r, line)| {
                let y = if y_up {
                    r as i32
                } else {
                    height - 1 - r as i32
                };
                if !(0..rows).contains(&y) {
                    return;
                }
                let line = &mut line[..w * bpp];
                if let Some(c) = solid {
                    if plain {
                        line.chunks_exact_mut(4).for_each(|o| o.copy_from_slice(&c));
                    } else {
                        line.chunks_exact_mut(bpp)
                            .for_each(|o| encode(c, format, type_, o));
                    }
                    return;
                }
                for (x0, src) in fb.color_runs(y, w) {
                    let out = &mut line[x0 * bpp..(x0 + src.len()) * bpp];
                    if plain {
                        out.copy_from_slice(src.as_flattened());
                    } else {
                        for (px, o) in src.iter().zip(out.chunks_exact_mut(bpp)) {
                            encode(*px, format, type_, o);
                        }
                    }
                }
            });
    }
}

impl Context {
    /// glFlush/glFinish: draw what is pending and show it in the caller's buffer.
    pub fn present(&mut self) {
        self.write_back_framebuffer();
        // Pending primitives draw into the window framebuffer when no framebuffer
        // object's mirror has taken its place.
        let solid = if self.fbo.window.is_none() {
            self.raster.pending_solid_color(&self.fb)
        } else {
            None
        };
        self.flush();
        if let Some(t) = self.osmesa_target {
            // With a framebuffer object bound since the window was last written to this
            // same buffer, the window holds what the buffer holds: nothing to write
            // (MuJoCo makes its context current every frame and draws only into
            // objects; the buffer is the window's colour buffer, as in Mesa).
            let unchanged = self.fbo.window.is_some()
                && !self.window_changed
                && self.osmesa_presented == Some(t);
            if !unchanged {
                t.write(self.window_fb(), solid);
            }
            self.osmesa_presented = Some(t);
            self.window_changed = false;
            crate::glx::dump::osmesa_presented(self.window_fb());
        }
        crate::glx::dump::program_flush(|| crate::glx::at_flush(self));
    }
}

fn create(
    format: GLenum,
    depth: GLint,
    stencil: GLint,
    accum: GLint,
    share: OSMesaContext,
) -> OSMesaContext {
    if !matches!(
        format,
        OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB | OSMESA_RGB | OSMESA_BGR | OSMESA_RGB_565
    ) {
        return std::ptr::null_mut();
    }
    if depth < 0 || stencil < 0 || accum < 0 {
        return std::ptr::null_mut();
    }
    let shared = if share.is_null() {
        None
    } else {
        match lookup(share) {
            Some((c, _)) => Some(c.lock().unwrap_or_else(|e| e.into_inner()).shared.clone()),
            None => return std::ptr::null_mut(),
        }
    };
    // The buffer precisions Mesa would pick for the bits asked for.
    let depth_bits = match depth {
        0 if stencil > 0 => 24,
        0 => 0,
        1..=16 => 16,
        17..=24 => 24,
        _ => 32,
    };
    let visual = Visual {
        depth_bits,
        stencil_bits: if stencil > 0 { 8 } else { 0 },
        accum_bits: if accum > 0 { 16 } else { 0 },
        scale: 1,
    };
    let ctx = Arc::new(Mutex::new(Context::new(visual, shared)));
    let h = Box::into_raw(Box::new(osmesa_context { ctx, format }));
    live().get_or_insert_with(HashSet::new).insert(h as usize);
    h
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    guard(std::ptr::null_mut(), || create(format, 24, 8, 0, sharelist))
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depthBits: GLint,
    stencilBits: GLint,
    accumBits: GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    guard(std::ptr::null_mut(), || {
        create(format, depthBits, stencilBits, accumBits, sharelist)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(
    attribList: *const GLint,
    sharelist: OSMesaContext,
) -> OSMesaContext {
    guard(std::ptr::null_mut(), || {
        let (mut format, mut depth, mut stencil, mut accum) = (OSMESA_RGBA, 24, 8, 0);
        let (mut major, mut minor) = (1, 0);
        let mut profile = OSMESA_COMPAT_PROFILE;
        if !attribList.is_null() {
            let mut i = 0;
            loop {
                // SAFETY: the list is zero-terminated pairs (OSMesa contract); we stop at 0.
                let key = unsafe { attribList.add(i).read_unaligned() };
                if key == 0 {
                    break;
                }
                // SAFETY: as above: every key is followed by its value.
                let val = unsafe { attribList.add(i + 1).read_unaligned() };
                match key {
                    OSMESA_FORMAT => format = val as GLenum,
                    OSMESA_DEPTH_BITS => depth = val,
                    OSMESA_STENCIL_BITS => stencil = val,
                    OSMESA_ACCUM_BITS => accum = val,
                    OSMESA_PROFILE => profile = val,
                    OSMESA_CONTEXT_MAJOR_VERSION => major = val,
                    OSMESA_CONTEXT_MINOR_VERSION => minor = val,
                    _ => return std::ptr::null_mut(),
                }
                i += 2;
                if i > 1 << 16 {
                    return std::ptr::null_mut();
                }
            }
        }
        // softgl is a compatibility-profile GL 1.x: a core profile or a later version fails.
        if profile != OSMESA_COMPAT_PROFILE || !(major == 1 && (0..=5).contains(&minor)) {
            return std::ptr::null_mut();
        }
        create(format, depth, stencil, accum, sharelist)
    })
}

#[unsafe(no_mangle)]
#[allow(clippy::not_unsafe_ptr_arg_deref)] // the handle is looked up in LIVE before it is used
pub extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    guard((), || {
        let removed = live().as_mut().is_some_and(|s| s.remove(&(ctx as usize)));
        if !removed {
            return;
        }
        // SAFETY: the handle was alive (came from Box::into_raw) and is now out of LIVE,
        // so this is the only free.
        let h = unsafe { Box::from_raw(ctx) };
        if context::current().is_some_and(|c| Arc::ptr_eq(&c, &h.ctx)) {
            context::set_current(None);
        }
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    type_: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    guard(GL_FALSE as GLboolean, || {
        if ctx.is_null() && buffer.is_null() {
            if let Some(c) = context::current() {
                c.lock().unwrap_or_else(|e| e.into_inner()).present();
            }
            context::set_current(None);
            return GL_TRUE as GLboolean;
        }
        let Some((c, format)) = lookup(ctx) else {
            return GL_FALSE as GLboolean;
        };
        if buffer.is_null() || width < 1 || height < 1 || width > MAX_SIZE || height > MAX_SIZE {
            return GL_FALSE as GLboolean;
        }
        if bytes_per_pixel(format, type_).is_none() {
            return GL_FALSE as GLboolean;
        }
        // Show what the previous context drew before it stops being current.
        if let Some(prev) = context::current()
            && !Arc::ptr_eq(&prev, &c)
        {
            prev.lock().unwrap_or_else(|e| e.into_inner()).present();
        }
        {
            let mut g = c.lock().unwrap_or_else(|e| e.into_inner());
            g.present();
            let (row_length, y_up) = g
                .osmesa_target
                .as_ref()
                .map_or((0, true), |t| (t.row_length, t.y_up));
            // Buffers too large to allocate (depth, stencil, accumulation at the
            // largest size): GL_FALSE, the context as it was and still usable.
            if g.resize(width, height).is_err() {
                return GL_FALSE as GLboolean;
            }
            g.osmesa_target = Some(Target {
                buffer,
                format,
                type_,
                width,
                height,
                row_length,
                y_up,
            });
        }
        context::set_current(Some(c));
        GL_TRUE as GLboolean
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    guard(std::ptr::null_mut(), || {
        let Some(cur) = context::current() else {
            return std::ptr::null_mut();
        };
        let set = live();
        for &h in set.iter().flatten() {
            // SAFETY: every address in LIVE is a live handle (see lookup).
            let hc = unsafe { &*(h as OSMesaContext) };
            if Arc::ptr_eq(&hc.ctx, &cur) {
                return h as OSMesaContext;
            }
        }
        std::ptr::null_mut()
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    context::with_current((), |c| {
        let Some(t) = c.osmesa_target.as_mut() else {
            return;
        };
        match pname {
            OSMESA_ROW_LENGTH if value < 0 => c.error(GL_INVALID_VALUE),
            OSMESA_ROW_LENGTH => t.row_length = value,
            OSMESA_Y_UP => t.y_up = value != 0,
            _ => c.error(GL_INVALID_ENUM),
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    if value.is_null() {
        return;
    }
    let v = context::with_current(None, |c| {
        let t = c.osmesa_target.as_ref();
        let v = match pname {
            OSMESA_WIDTH => t.map_or(0, |t| t.width),
            OSMESA_HEIGHT => t.map_or(0, |t| t.height),
            OSMESA_FORMAT => t.map_or(0, |t| t.format as GLint),
            OSMESA_TYPE => t.map_or(0, |t| t.type_ as GLint),
            OSMESA_ROW_LENGTH => t.map_or(0, |t| t.row_length),
            OSMESA_Y_UP => t.map_or(1, |t| t.y_up as GLint),
            OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => MAX_SIZE,
            _ => {
                c.error(GL_INVALID_ENUM);
                return None;
            }
        };
        Some(v)
    });
    if let Some(v) = v {
        // SAFETY: non-NULL; the caller passes room for one GLint.
        unsafe { value.write_unaligned(v) };
    }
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
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytesPerValue: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let r = guard(None, || {
        let (ctx, _) = lookup(c)?;
        let mut g = ctx.lock().unwrap_or_else(|e| e.into_inner());
        if g.window_fb().depth_bits == 0 || g.osmesa_target.is_none() {
            return None;
        }
        g.present();
        let fb = g.window_fb();
        let (w, h) = (fb.width, fb.height);
        let bpv = if fb.depth_bits <= 16 { 2 } else { 4 };
        g.depth_export = fb.read_depth(0, 0, w, h);
        if bpv == 2 {
            // 16-bit values, packed two to a u32 slot of the export.
            let halves: Vec<u16> = g.depth_export.iter().map(|&d| d as u16).collect();
            g.depth_export = halves
                .chunks(2)
                .map(|p| p[0] as u32 | (*p.get(1).unwrap_or(&0) as u32) << 16)
                .collect();
        }
        Some((w, h, bpv, g.depth_export.as_mut_ptr() as *mut c_void))
    });
    // SAFETY: out-pointers are NULL or valid for one write (OSMesa contract).
    unsafe {
        let (w, h, b, p) = r.unwrap_or((0, 0, 0, std::ptr::null_mut()));
        put(width, w);
        put(height, h);
        put(bytesPerValue, b);
        put(buffer, p);
    }
    r.is_some() as GLboolean
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let r = guard(None, || {
        let (ctx, _) = lookup(c)?;
        let mut g = ctx.lock().unwrap_or_else(|e| e.into_inner());
        g.present();
        let t = g.osmesa_target.as_ref()?;
        Some((t.width, t.height, t.format as GLint, t.buffer))
    });
    // SAFETY: out-pointers are NULL or valid for one write (OSMesa contract).
    unsafe {
        let (w, h, f, p) = r.unwrap_or((0, 0, 0, std::ptr::null_mut()));
        put(width, w);
        put(height, h);
        put(format, f);
        put(buffer, p);
    }
    r.is_some() as GLboolean
}

/// Every exported GL, GLU, GLX and OSMesa function, found by name in softgl's own
/// dynamic symbol table, so the answer is the function the library really exports.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn OSMesaGetProcAddress(funcName: *const c_char) -> OSMESAproc {
    if funcName.is_null() {
        return None;
    }
    // SAFETY: a NUL-terminated C string (OSMesa contract).
    let name = unsafe { CStr::from_ptr(funcName) };
    guard(None, || proc_address(name))
}

pub fn proc_address(name: &CStr) -> OSMESAproc {
    let n = name.to_bytes();
    if !(n.starts_with(b"gl") || n.starts_with(b"OSMesa")) {
        return None;
    }
    exported(name)
}

/// The function softgl exports under `name`, whatever its prefix.
pub fn exported(name: &CStr) -> OSMESAproc {
    let handle = own_handle()?;
    // SAFETY: handle is a live dlopen handle of this library; name is NUL-terminated.
    let sym = unsafe { libc::dlsym(handle as *mut c_void, name.as_ptr()) };
    if sym.is_null() {
        return None;
    }
    // SAFETY: the symbol is one of softgl's exported functions (prefix checked above);
    // the caller casts it to the right signature, as with Mesa.
    Some(unsafe { std::mem::transmute::<*mut c_void, unsafe extern "C" fn()>(sym) })
}

/// The dlopen handle of the object this code lives in.
fn own_handle() -> Option<usize> {
    static HANDLE: std::sync::OnceLock<Option<usize>> = std::sync::OnceLock::new();
    *HANDLE.get_or_init(|| {
        let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
        // SAFETY: dladdr only reads the address; info is a valid out-parameter.
        let ok = unsafe { libc::dladdr(OSMesaGetProcAddress as *const c_void, &mut info) };
        if ok == 0 || info.dli_fname.is_null() {
            return None;
        }
        // SAFETY: dli_fname names an object already loaded; RTLD_NOLOAD takes no new one.
        let h = unsafe { libc::dlopen(info.dli_fname, libc::RTLD_LAZY | libc::RTLD_NOLOAD) };
        (!h.is_null()).then_some(h as usize)
    })
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaColorClamp(enable: GLboolean) {
    // softgl's colour buffer holds 8-bit unsigned normalised values, so colours are
    // always clamped; the flag is recorded for completeness of the API.
    context::with_current((), |c| c.osmesa_clamp = enable != 0)
}

#[unsafe(no_mangle)]
pub extern "C" fn OSMesaPostprocess(
    osmesa: OSMesaContext,
    filter: *const c_char,
    enable_value: u32,
) {
    // Mesa's post-processing filters (pp_*) are not implemented: every filter name is
    // accepted and ignored, which is what Mesa does for a name it does not know.
    let _ = (lookup(osmesa), filter, enable_value);
}
