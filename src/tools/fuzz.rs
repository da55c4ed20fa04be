//! A fuzzer that runs on stable Rust: bytes become a sequence of GL, GLU and OSMesa calls
//! with arbitrary arguments, made through softgl's exported C symbols, as a C program
//! would. Every GL 1.x command (and each claimed extension command that is not another
//! name of one) is reachable through `fuzz_table`, generated from gl.xml.
//!
//! The fuzzer keeps the caller's side of the C contract — a pointer the caller declares
//! larger than its buffer is the caller's bug, not softgl's — so every pointer points
//! into a real buffer spanning at least what the command may read or write given its
//! arguments and the pixel store modes (spec 3.6.4), or is NULL. The buffers end at a
//! page the process may not touch, so a read past what the fuzzer promised faults at
//! once. A panic anywhere in softgl (even one its C-boundary guard catches) is a
//! finding: the panic hook counts it. Draws are sized so array reads stay in the arena,
//! and work (mesh sizes, list fan-out) is bounded so one input ends in bounded time.
//!
//! `run_input` executes one input; `fuzz` is the mutation loop (novelty = new
//! (command, GL error) pairs), used by `softgl fuzz` and tests/fuzz.rs.

use std::collections::HashSet;
use std::ffi::{CStr, c_char, c_void};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, Once};
use std::time::{Duration, Instant};

use super::fuzz_table::{self as t, NAMES};
use crate::gl::*;
use crate::glu::quadric::*;
use crate::glu::tess::*;
use crate::glu::tess_api::*;
use crate::glu::*;
use crate::osmesa::*;

/// The largest vertex index a fuzzed draw reaches, and the largest array stride.
const MAX_INDEX: usize = 4095;
const MAX_STRIDE: usize = 256;
/// Room after every array pointer: any draw's reads (an element is at most 60 bytes:
/// GL_T4F_C4F_N3F_V4F).
const ARRAY_ROOM: usize = (MAX_INDEX + 1) * MAX_STRIDE + 64;
const ARENA_BYTES: usize = 4 << 20;

/// Memory for the caller's side: `len` bytes followed by an inaccessible guard page.
struct Arena {
    base: *mut u8,
    len: usize,
    map: usize,
}

impl Arena {
    fn new(len: usize) -> Arena {
        let page = 4096;
        let map = len.div_ceil(page) * page + page;
        // SAFETY: an anonymous private mapping; the last page is made inaccessible.
        unsafe {
            let p = libc::mmap(
                std::ptr::null_mut(),
                map,
                libc::PROT_READ | libc::PROT_WRITE,
                libc::MAP_PRIVATE | libc::MAP_ANONYMOUS,
                -1,
                0,
            );
            assert!(p != libc::MAP_FAILED, "mmap failed");
            let p = p as *mut u8;
            libc::mprotect(p.add(map - page).cast(), page, libc::PROT_NONE);
            // The usable bytes end exactly at the guard page.
            let base = p.add(map - page - len);
            Arena { base, len, map }
        }
    }
    fn bytes(&mut self) -> &mut [u8] {
        // SAFETY: base..base+len is mapped read-write and owned by this Arena.
        unsafe { std::slice::from_raw_parts_mut(self.base, self.len) }
    }
    fn contains(&self, p: usize, n: usize) -> bool {
        let b = self.base as usize;
        p >= b && p.checked_add(n).is_some_and(|e| e <= b + self.len)
    }
}

impl Drop for Arena {
    fn drop(&mut self) {
        let page = 4096;
        // SAFETY: the mapping made in `new`: it starts `map - page - len` bytes before base.
        unsafe {
            let start = self.base.sub(self.map - page - self.len);
            libc::munmap(start.cast(), self.map);
        }
    }
}

// ---- findings: panics anywhere in softgl ----

static PANICS: AtomicUsize = AtomicUsize::new(0);
static LAST_PANIC: Mutex<String> = Mutex::new(String::new());

/// Count every panic (the C-boundary guards catch them, so they would go unseen).
fn install_panic_hook() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        std::panic::set_hook(Box::new(|info| {
            PANICS.fetch_add(1, Ordering::SeqCst);
            let loc = info
                .location()
                .map(|l| format!("{}:{}", l.file(), l.line()))
                .unwrap_or_default();
            let msg = info
                .payload()
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| info.payload().downcast_ref::<String>().cloned())
                .unwrap_or_default();
            *LAST_PANIC.lock().unwrap_or_else(|e| e.into_inner()) = format!("{loc}: {msg}");
        }));
    });
}

/// The number of panics seen so far, and the last one's location and message.
pub fn panics() -> (usize, String) {
    (
        PANICS.load(Ordering::SeqCst),
        LAST_PANIC.lock().unwrap_or_else(|e| e.into_inner()).clone(),
    )
}

// ---- one execution ----

/// A context the input created, with the colour buffers it was made current with.
struct Ctx {
    handle: OSMesaContext,
    row_length: usize,
}

/// The interpreter's state for one input.
pub struct Fuzz<'a> {
    data: &'a [u8],
    pos: usize,
    arena: &'a mut Arena,
    contexts: Vec<Ctx>,
    /// Handles of destroyed contexts, offered again as stale pointers.
    dead: Vec<usize>,
    /// Colour buffers given to OSMesaMakeCurrent; freed after every context is gone.
    buffers: Vec<Vec<u8>>,
    quadrics: Vec<*mut GLUquadric>,
    tessellators: Vec<*mut GLUtesselator>,
    /// The list being compiled as the fuzzer believes, and whether it called a list yet
    /// (one call per list bounds replay work: a list calling itself twice is 2^64 calls).
    compiling: bool,
    called_in_list: bool,
    /// SOFTGL_FUZZ_TRACE: print each call and its time (to find a slow input's culprit).
    trace: bool,
    /// (operation, GL error) pairs seen: the novelty signal.
    pub features: HashSet<u32>,
}

const OP_GL: u8 = 200;

impl<'a> Fuzz<'a> {
    fn byte(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }
    fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.byte(), self.byte()])
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.byte(), self.byte(), self.byte(), self.byte()])
    }
    fn peek(&self, k: usize) -> u8 {
        self.data.get(self.pos + k).copied().unwrap_or(0)
    }
    fn done(&self) -> bool {
        self.pos >= self.data.len()
    }

    pub fn enum_(&mut self, group: &[GLenum]) -> GLenum {
        match self.byte() % 8 {
            0..=4 if !group.is_empty() => group[self.byte() as usize % group.len()],
            0..=5 => t::ALL_ENUMS[self.u16() as usize % t::ALL_ENUMS.len()],
            6 => self.byte() as GLenum % 16,
            _ => self.u32(),
        }
    }
    pub fn int_enum(&mut self, group: &[GLenum]) -> GLint {
        match self.byte() % 4 {
            0 => self.int(),
            _ => self.enum_(group) as GLint,
        }
    }
    pub fn bitfield(&mut self, group: &[GLenum]) -> GLbitfield {
        match self.byte() % 4 {
            0 => self.u32(),
            1 => !0,
            _ if !group.is_empty() => {
                let n = self.byte() % 3 + 1;
                (0..n).fold(0, |m, _| m | group[self.byte() as usize % group.len()])
            }
            _ => 1 << (self.byte() % 32),
        }
    }
    pub fn boolean(&mut self) -> GLboolean {
        match self.byte() % 8 {
            0..=3 => 0,
            4..=6 => 1,
            _ => self.byte(),
        }
    }
    pub fn int(&mut self) -> GLint {
        const SPECIAL: [i32; 16] = [
            0,
            1,
            2,
            3,
            4,
            -1,
            7,
            8,
            16,
            31,
            64,
            255,
            1024,
            i32::MAX,
            i32::MIN,
            -2,
        ];
        match self.byte() % 8 {
            0..=2 => self.byte() as i32 % 17,
            3..=5 => SPECIAL[self.byte() as usize % 16],
            6 => self.u16() as i16 as i32,
            _ => self.u32() as i32,
        }
    }
    pub fn uint(&mut self) -> GLuint {
        self.int() as GLuint
    }
    pub fn byte_(&mut self) -> GLbyte {
        self.byte() as GLbyte
    }
    pub fn short(&mut self) -> GLshort {
        self.int() as GLshort
    }
    pub fn ubyte(&mut self) -> GLubyte {
        self.byte()
    }
    pub fn ushort(&mut self) -> GLushort {
        self.int() as GLushort
    }
    pub fn intptr(&mut self) -> isize {
        match self.byte() % 8 {
            6 => (self.u16() as isize) << 10,
            7 => (self.u32() as isize) << 20,
            _ => self.int() as isize,
        }
    }
    pub fn stride(&mut self) -> GLint {
        match self.byte() % 16 {
            0 => -(self.byte() as i32) - 1,
            1 => MAX_STRIDE as i32,
            _ => self.byte() as i32 % 65,
        }
    }
    pub fn float(&mut self) -> GLfloat {
        const SPECIAL: [f32; 16] = [
            0.0,
            1.0,
            -1.0,
            0.5,
            2.0,
            -0.5,
            1e30,
            -1e30,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            1e-40,
            10.0,
            100.0,
            0.25,
            -10.0,
        ];
        match self.byte() % 8 {
            0..=3 => SPECIAL[self.byte() as usize % 16],
            4..=6 => (self.byte() as f32 - 128.0) / 32.0,
            _ => f32::from_bits(self.u32()),
        }
    }
    pub fn double(&mut self) -> GLdouble {
        self.float() as f64
    }

    /// A pointer to `need` readable bytes (their content is whatever the arena holds),
    /// or NULL; at the arena's end half the time, so an overread hits the guard page.
    pub fn ptr_in(&mut self, need: usize, align: usize) -> *mut u8 {
        let sel = self.byte();
        if sel.is_multiple_of(32) || need > self.arena.len {
            return std::ptr::null_mut();
        }
        let room = self.arena.len - need;
        let off = if sel.is_multiple_of(2) {
            room
        } else {
            self.u32() as usize % (room + 1)
        };
        let off = off & !(align.max(1) - 1);
        // SAFETY: off + need <= len: inside the arena.
        unsafe { self.arena.base.add(off) }
    }
    pub fn ptr_out(&mut self, need: usize, align: usize) -> *mut u8 {
        self.ptr_in(need, align)
    }
    /// An array pointer GL keeps: `ARRAY_ROOM` bytes after it, never NULL.
    pub fn ptr_array(&mut self) -> *mut u8 {
        let room = self.arena.len - ARRAY_ROOM;
        let off = match self.byte() % 4 {
            0 => room,
            1 => self.u32() as usize % (room + 1),
            _ => (self.u16() as usize * 8) % (room + 1),
        };
        // SAFETY: off + ARRAY_ROOM <= len.
        unsafe { self.arena.base.add(off & !7) }
    }

    /// The bytes a COMPSIZE(...) pointer of `cmd` may span, from its arguments and the
    /// current pixel store modes; generous where the registry leaves it to the command.
    pub fn compsize(&mut self, cmd: &str, _param: &str, a: &[i64]) -> usize {
        let pos = |v: i64| v.max(0) as usize;
        match cmd {
            "glTexImage1D" | "glTexSubImage1D" => {
                image_bytes(false, [pos(a[2]), 1, 1], a[0] as u32, a[1] as u32)
            }
            "glTexImage2D" | "glTexSubImage2D" | "glDrawPixels" => {
                image_bytes(false, [pos(a[2]), pos(a[3]), 1], a[0] as u32, a[1] as u32)
            }
            "glReadPixels" => {
                image_bytes(true, [pos(a[2]), pos(a[3]), 1], a[0] as u32, a[1] as u32)
            }
            "glTexImage3D" | "glTexSubImage3D" => image_bytes(
                false,
                [pos(a[2]), pos(a[3]), pos(a[4])],
                a[0] as u32,
                a[1] as u32,
            ),
            "glBitmap" => image_bytes(false, [pos(a[0]), pos(a[1]), 1], GL_COLOR_INDEX, GL_BITMAP),
            "glPolygonStipple" => image_bytes(false, [32, 32, 1], GL_COLOR_INDEX, GL_BITMAP),
            "glGetPolygonStipple" => image_bytes(true, [32, 32, 1], GL_COLOR_INDEX, GL_BITMAP),
            "glGetTexImage" => {
                let (target, level) = (a[0] as u32, a[1] as i32);
                let w = tex_level(target, level, GL_TEXTURE_WIDTH);
                let h = tex_level(target, level, GL_TEXTURE_HEIGHT);
                let d = tex_level(target, level, GL_TEXTURE_DEPTH);
                image_bytes(true, [w, h.max(1), d.max(1)], a[2] as u32, a[3] as u32)
            }
            "glGetCompressedTexImage" => {
                tex_level(a[0] as u32, a[1] as i32, GL_TEXTURE_COMPRESSED_IMAGE_SIZE).max(64)
            }
            "glMap1f" | "glMap1d" => {
                // The last point read is (order − 1)·stride + k (k ≤ 4), whatever the
                // command then accepts.
                let el = if cmd.ends_with('d') { 8 } else { 4 };
                let (stride, order) = (pos(a[1]), pos(a[2]));
                order
                    .saturating_sub(1)
                    .saturating_mul(stride)
                    .saturating_add(4)
                    .saturating_mul(el)
            }
            "glMap2f" | "glMap2d" => {
                let el = if cmd.ends_with('d') { 8 } else { 4 };
                let (us, uo, vs, vo) = (pos(a[1]), pos(a[2]), pos(a[3]), pos(a[4]));
                uo.saturating_sub(1)
                    .saturating_mul(us)
                    .saturating_add(vo.saturating_sub(1).saturating_mul(vs))
                    .saturating_add(4)
                    .saturating_mul(el)
            }
            // Orders up to GL_MAX_EVAL_ORDER in both directions, 4 doubles a point.
            "glGetMapdv" | "glGetMapfv" | "glGetMapiv" => 64 * 64 * 4 * 8,
            "glGetPixelMapfv" | "glGetPixelMapuiv" | "glGetPixelMapusv" => {
                int_state(GL_MAX_PIXEL_MAP_TABLE).map_or(usize::MAX, |n| 4 * n.max(256))
            }
            // Every pname-sized vector is at most a matrix; compressed-format lists aside.
            _ => 4096,
        }
    }

    fn feature(&mut self, op: u32) {
        // SAFETY: glGetError takes no arguments.
        let e = unsafe { t::glGetError() };
        self.features.insert(op << 16 | (e & 0xffff));
    }

    fn step(&mut self) {
        let op = self.byte();
        let t0 = self.trace.then(Instant::now);
        if self.trace {
            let id = u16::from_le_bytes([self.peek(0), self.peek(1)]) as usize % NAMES.len();
            eprintln!(
                "  next: {}",
                if op < OP_GL {
                    NAMES[id]
                } else {
                    "(hand operation)"
                }
            );
        }
        let name = if op < OP_GL {
            let id = self.u16() as usize % NAMES.len();
            t::call(self, id);
            self.feature(id as u32);
            NAMES[id]
        } else {
            self.hand_op(op - OP_GL);
            self.feature(0x8000 | op as u32);
            "(hand operation)"
        };
        if let Some(t0) = t0 {
            eprintln!("{:>8.3} ms {name} {op}", t0.elapsed().as_secs_f64() * 1e3);
        }
    }

    // ---- commands whose contract depends on retained pointers or state ----

    /// Indices of `type_` at `p`, up to `count`; None for an unknown type.
    fn max_index(p: *const u8, count: usize, type_: GLenum) -> Option<usize> {
        let size = match type_ {
            GL_UNSIGNED_BYTE => 1,
            GL_UNSIGNED_SHORT => 2,
            GL_UNSIGNED_INT => 4,
            _ => return None,
        };
        let mut m = 0usize;
        for i in 0..count {
            // SAFETY: the caller checked p spans count * size bytes.
            let v = unsafe {
                match size {
                    1 => *p.add(i) as usize,
                    2 => (p.add(2 * i) as *const u16).read_unaligned() as usize,
                    _ => (p.add(4 * i) as *const u32).read_unaligned() as usize,
                }
            };
            m = m.max(v);
        }
        Some(m)
    }

    /// Writes `count` indices (mostly in range) at a fresh arena place; the pointer.
    fn indices(&mut self, count: usize, type_: GLenum) -> *mut u8 {
        let size = match type_ {
            GL_UNSIGNED_BYTE => 1,
            GL_UNSIGNED_SHORT => 2,
            _ => 4,
        };
        let p = self.ptr_in(count.saturating_mul(size), 4);
        if p.is_null() {
            return p;
        }
        let modulo = [8, 64, MAX_INDEX + 1, 1 << 20][self.byte() as usize % 4];
        for i in 0..count {
            let v = (self.u16() as usize) % modulo;
            // SAFETY: p spans count * size bytes.
            unsafe {
                match size {
                    1 => *p.add(i) = v as u8,
                    2 => (p.add(2 * i) as *mut u16).write_unaligned(v as u16),
                    _ => (p.add(4 * i) as *mut u32).write_unaligned(v as u32),
                }
            }
        }
        p
    }

    /// A draw count: mostly small, sometimes negative or past the arrays.
    fn count(&mut self) -> GLsizei {
        match self.byte() % 8 {
            0 => -(self.byte() as i32),
            1 => self.u16() as i32,
            _ => self.byte() as i32 % 40,
        }
    }

    /// Whether indices up to `max` stay in the fuzzer's arrays (a VBO-backed element
    /// array is read back to find its largest index).
    fn elements_ok(&mut self, count: i32, type_: GLenum, indices: *const u8) -> bool {
        if count <= 0 {
            return true;
        }
        let n = count as usize;
        let size = match type_ {
            GL_UNSIGNED_BYTE => 1,
            GL_UNSIGNED_SHORT => 2,
            GL_UNSIGNED_INT => 4,
            _ => return true, // an error: nothing read
        };
        let bound = int_state_or(GL_ELEMENT_ARRAY_BUFFER_BINDING, -1);
        if bound < 0 {
            return false;
        }
        if bound == 0 {
            if !self.arena.contains(indices as usize, n * size) {
                return indices.is_null();
            }
            return Self::max_index(indices, n, type_).is_some_and(|m| m <= MAX_INDEX);
        }
        // Indices in a buffer object: read them back.
        let mut size_b: GLint = -1;
        // SAFETY: one GLint out.
        unsafe { t::glGetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, &mut size_b) };
        if size_b < 0 {
            return false;
        }
        let mut data = vec![0u8; size_b as usize];
        // SAFETY: data spans size_b bytes.
        unsafe {
            t::glGetBufferSubData(
                GL_ELEMENT_ARRAY_BUFFER,
                0,
                size_b as isize,
                data.as_mut_ptr().cast(),
            )
        };
        let off = indices as usize;
        if off >= data.len() {
            return true; // past the buffer: softgl must refuse it
        }
        let n = n.min((data.len() - off) / size);
        Self::max_index(data[off..].as_ptr(), n, type_).is_some_and(|m| m <= MAX_INDEX)
    }

    fn special(&mut self, name: &str) {
        // SAFETY (all calls below): every pointer spans what the command may read or
        // write, and array draws stay within ARRAY_ROOM of every array pointer.
        unsafe {
            match name {
                "glDrawArrays" => {
                    let mode = self.enum_(t::G_PrimitiveType);
                    let first = self.count();
                    let count = self.count();
                    if first.max(0) as usize + count.max(0) as usize <= MAX_INDEX + 1 {
                        t::glDrawArrays(mode, first, count);
                    }
                }
                "glArrayElement" => {
                    let i = self.count();
                    if i as usize <= MAX_INDEX || i < 0 {
                        t::glArrayElement(i);
                    }
                }
                "glDrawElements" | "glDrawRangeElements" => {
                    let mode = self.enum_(t::G_PrimitiveType);
                    let (start, end) = (self.int() as u32, self.int() as u32);
                    let count = self.count();
                    let type_ = self.enum_(t::G_DrawElementsType);
                    let p = if self.byte().is_multiple_of(4) {
                        (self.byte() as usize * 2) as *mut u8
                    } else {
                        self.indices(count.max(0) as usize, type_)
                    };
                    if !self.elements_ok(count, type_, p) {
                        return;
                    }
                    if name == "glDrawElements" {
                        t::glDrawElements(mode, count, type_, p.cast());
                    } else {
                        t::glDrawRangeElements(mode, start, end, count, type_, p.cast());
                    }
                }
                "glMultiDrawArrays" => {
                    let mode = self.enum_(t::G_PrimitiveType);
                    let n = self.count().min(16);
                    let k = n.max(0) as usize;
                    let fp = self.ptr_in(8 * k + 8, 4) as *mut i32;
                    if fp.is_null() {
                        return;
                    }
                    for i in 0..k {
                        let (f, c) = (self.byte() as i32 % 64, self.count());
                        if f as usize + c.max(0) as usize > MAX_INDEX + 1 {
                            return;
                        }
                        fp.add(i).write_unaligned(f);
                        fp.add(k + i).write_unaligned(c);
                    }
                    t::glMultiDrawArrays(mode, fp, fp.add(k), n);
                }
                "glMultiDrawElements" => {
                    let mode = self.enum_(t::G_PrimitiveType);
                    let type_ = self.enum_(t::G_DrawElementsType);
                    let n = self.count().min(8);
                    let k = n.max(0) as usize;
                    let mut counts = vec![0i32; k];
                    let mut ptrs = vec![std::ptr::null::<c_void>(); k];
                    for i in 0..k {
                        counts[i] = self.count();
                        let p = self.indices(counts[i].max(0) as usize, type_);
                        if !self.elements_ok(counts[i], type_, p) {
                            return;
                        }
                        ptrs[i] = p.cast();
                    }
                    t::glMultiDrawElements(mode, counts.as_ptr(), type_, ptrs.as_ptr(), n);
                }
                "glFeedbackBuffer" | "glSelectBuffer" => {
                    let size = self.int();
                    let p = self.ptr_in(4096, 4);
                    let size = if p.is_null() { size } else { size.min(1024) };
                    if name == "glSelectBuffer" {
                        t::glSelectBuffer(size, p.cast());
                    } else {
                        let type_ = self.enum_(t::G_FeedbackType);
                        t::glFeedbackBuffer(size, type_, p.cast());
                    }
                }
                "glMapBuffer" => {
                    let target = self.enum_(t::G_BufferTargetARB);
                    let access = self.enum_(t::G_BufferAccessARB);
                    let p = t::glMapBuffer(target, access) as *mut u8;
                    if p.is_null() {
                        return;
                    }
                    let mut size: GLint = 0;
                    t::glGetBufferParameteriv(target, GL_BUFFER_SIZE, &mut size);
                    let mut access_now: GLint = 0;
                    t::glGetBufferParameteriv(target, GL_BUFFER_ACCESS, &mut access_now);
                    let n = size.max(0) as usize;
                    if access_now as u32 != GL_READ_ONLY {
                        for i in 0..n.min(64) {
                            *p.add((i * 37) % n) = self.byte();
                        }
                    }
                    if access_now as u32 != GL_WRITE_ONLY {
                        let s: u32 = (0..n.min(1 << 16)).map(|i| *p.add(i) as u32).sum();
                        std::hint::black_box(s);
                    }
                }
                "glGetString" => {
                    let s = t::glGetString(self.enum_(t::G_StringName));
                    if !s.is_null() {
                        std::hint::black_box(CStr::from_ptr(s.cast()).to_bytes().len());
                    }
                }
                "glEvalMesh1" => {
                    let mode = self.enum_(t::G_MeshMode1);
                    let i1 = self.int();
                    let i2 = i1.saturating_add(self.byte() as i32 % 80 - 8);
                    t::glEvalMesh1(mode, i1, i2);
                }
                "glEvalMesh2" => {
                    let mode = self.enum_(t::G_MeshMode2);
                    let i1 = self.int();
                    let i2 = i1.saturating_add(self.byte() as i32 % 40 - 4);
                    let j1 = self.int();
                    let j2 = j1.saturating_add(self.byte() as i32 % 40 - 4);
                    t::glEvalMesh2(mode, i1, i2, j1, j2);
                }
                "glCallList" | "glCallLists" => {
                    if self.compiling {
                        if self.called_in_list {
                            return;
                        }
                        self.called_in_list = true;
                    }
                    if name == "glCallList" {
                        t::glCallList(self.uint() % 64);
                        return;
                    }
                    let n = if self.compiling {
                        1
                    } else {
                        self.count().min(64)
                    };
                    let type_ = self.enum_(t::G_ListNameType);
                    let p = self.ptr_in(4 * n.max(0) as usize, 4);
                    t::glCallLists(n, type_, p.cast());
                }
                _ => unreachable!("{name} has no special case"),
            }
        }
    }

    // ---- GLU, OSMesa and whole-scene operations ----

    fn context(&mut self) -> OSMesaContext {
        match self.byte() % 8 {
            0 => std::ptr::null_mut(),
            1 if !self.dead.is_empty() => {
                let i = self.byte() as usize % self.dead.len();
                self.dead[i] as OSMesaContext
            }
            _ if !self.contexts.is_empty() => {
                let i = self.byte() as usize % self.contexts.len();
                self.contexts[i].handle
            }
            _ => std::ptr::null_mut(),
        }
    }

    fn create_context(&mut self) {
        const FORMATS: [GLenum; 8] = [
            OSMESA_RGBA,
            OSMESA_BGRA,
            OSMESA_ARGB,
            OSMESA_RGB,
            OSMESA_BGR,
            OSMESA_RGB_565,
            OSMESA_COLOR_INDEX,
            0x1234,
        ];
        if self.contexts.len() >= 4 {
            return;
        }
        let format = FORMATS[self.byte() as usize % 8];
        let depth = [0, 16, 24, 32, -1, 100][self.byte() as usize % 6];
        let stencil = [0, 8, 16, -1][self.byte() as usize % 4];
        let accum = [0, 16, 64, -1][self.byte() as usize % 4];
        let share = self.context();
        let h = match self.byte() % 4 {
            0 => OSMesaCreateContext(format, share),
            1 => {
                let list = [
                    OSMESA_FORMAT,
                    format as i32,
                    OSMESA_DEPTH_BITS,
                    depth,
                    OSMESA_STENCIL_BITS,
                    stencil,
                    OSMESA_ACCUM_BITS,
                    accum,
                    OSMESA_PROFILE,
                    [OSMESA_COMPAT_PROFILE, OSMESA_CORE_PROFILE, 7][self.byte() as usize % 3],
                    OSMESA_CONTEXT_MAJOR_VERSION,
                    self.byte() as i32 % 5,
                    0,
                ];
                let cut = 2 * (self.byte() as usize % 6);
                let mut list = list[..cut].to_vec();
                list.push(0);
                // SAFETY: a 0-terminated attribute list.
                unsafe { OSMesaCreateContextAttribs(list.as_ptr(), share) }
            }
            _ => OSMesaCreateContextExt(format, depth, stencil, accum, share),
        };
        if !h.is_null() {
            self.contexts.push(Ctx {
                handle: h,
                row_length: 0,
            });
        }
    }

    fn make_current(&mut self) {
        let ctx = self.context();
        let type_ = [
            GL_UNSIGNED_BYTE,
            GL_UNSIGNED_BYTE,
            GL_UNSIGNED_SHORT,
            GL_FLOAT,
            GL_UNSIGNED_SHORT_5_6_5,
            GL_BYTE,
        ][self.byte() as usize % 6];
        let dim = |b: u8| [0, 1, 2, 3, 7, 16, 31, 32, 33, 64, -1, 65536][b as usize % 12];
        let (w, h) = (dim(self.byte()), dim(self.byte()));
        let rl = self
            .contexts
            .iter()
            .find(|c| c.handle == ctx)
            .map_or(0, |c| c.row_length);
        let bytes = (w.max(0) as usize).max(rl).max(512) * h.max(0) as usize * 16;
        let buf = if self.byte().is_multiple_of(16) || bytes > 64 << 20 {
            std::ptr::null_mut()
        } else {
            let mut b = vec![0u8; bytes];
            let p = b.as_mut_ptr();
            self.buffers.push(b);
            p
        };
        let ok = OSMesaMakeCurrent(ctx, buf.cast(), type_, w, h);
        if ok != 0 && !ctx.is_null() {
            // The caller's buffer is at least 512 pixels wide whatever the row length.
            if let Some(c) = self.contexts.iter_mut().find(|c| c.handle == ctx) {
                c.row_length = c.row_length.max(512);
            }
        }
    }

    fn destroy_context(&mut self) {
        let h = self.context();
        OSMesaDestroyContext(h);
        if let Some(i) = self.contexts.iter().position(|c| c.handle == h) {
            self.contexts.remove(i);
            self.dead.push(h as usize);
        }
    }

    /// A scene-like batch: glBegin, vertices with attributes, glEnd.
    fn batch(&mut self) {
        let mode = self.enum_(t::G_PrimitiveType);
        let n = self.byte() % 16;
        // SAFETY: immediate-mode commands with scalar arguments.
        unsafe {
            t::glBegin(mode);
            for _ in 0..n {
                match self.byte() % 8 {
                    0 => t::glColor4f(self.float(), self.float(), self.float(), self.float()),
                    1 => t::glTexCoord2f(self.float(), self.float()),
                    2 => t::glNormal3f(self.float(), self.float(), self.float()),
                    3 => t::glEdgeFlag(self.boolean()),
                    _ => {}
                }
                let b = |f: &mut Self| (f.byte() as f32 - 128.0) / 100.0;
                t::glVertex3f(b(self), b(self), b(self));
            }
            t::glEnd();
        }
    }

    /// A complete, valid texture bound and enabled, so draws sample it.
    fn texture(&mut self) {
        let size = 1 << (self.byte() % 5);
        let p = self.ptr_in(size * size * 4, 4);
        // SAFETY: p is NULL or spans size² RGBA bytes (default unpack alignment 4
        // divides a row of 4-byte pixels).
        unsafe {
            let mut id = 0;
            t::glGenTextures(1, &mut id);
            t::glBindTexture(GL_TEXTURE_2D, id);
            let filter = [GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR][self.byte() as usize % 3];
            t::glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter as i32);
            t::glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, 1);
            let s = image_bytes(false, [size, size, 1], GL_RGBA, GL_UNSIGNED_BYTE);
            let p = if s <= size * size * 4 {
                p
            } else {
                std::ptr::null_mut()
            };
            t::glTexImage2D(
                GL_TEXTURE_2D,
                0,
                GL_RGBA as i32,
                size as i32,
                size as i32,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                p.cast(),
            );
            t::glEnable(GL_TEXTURE_2D);
        }
    }

    /// Vertex arrays from a buffer object, drawn.
    fn vbo_draw(&mut self) {
        // SAFETY: the arrays point into the buffer object (checked bound before the
        // pointer is set); the client pointers are put back into the arena after.
        unsafe {
            let mut id = 0;
            t::glGenBuffers(1, &mut id);
            t::glBindBuffer(GL_ARRAY_BUFFER, id);
            if int_state_or(GL_ARRAY_BUFFER_BINDING, -1) != id as i32 || id == 0 {
                return;
            }
            let size = self.byte() as isize * 16;
            let data = self.ptr_in(size as usize, 4);
            t::glBufferData(GL_ARRAY_BUFFER, size, data.cast(), GL_STATIC_DRAW);
            let off = self.byte() as usize % 64 * 4;
            t::glVertexPointer(3, GL_FLOAT, 0, off as *const c_void);
            t::glEnableClientState(GL_VERTEX_ARRAY);
            let mode = self.enum_(t::G_PrimitiveType);
            t::glDrawArrays(mode, self.byte() as i32 % 8, self.count());
            t::glBindBuffer(GL_ARRAY_BUFFER, 0);
            let p = self.ptr_array();
            t::glVertexPointer(3, GL_FLOAT, 0, p.cast());
        }
    }

    fn glu_op(&mut self, which: u8) {
        let d = |f: &mut Self| f.double();
        // SAFETY (all below): every pointer spans what GLU reads or writes.
        unsafe {
            match which {
                0 => gluPerspective(d(self), d(self), d(self), d(self)),
                1 => gluLookAt(
                    d(self),
                    d(self),
                    d(self),
                    d(self),
                    d(self),
                    d(self),
                    d(self),
                    d(self),
                    d(self),
                ),
                2 => gluOrtho2D(d(self), d(self), d(self), d(self)),
                3 => {
                    let vp = self.ptr_in(16, 4);
                    gluPickMatrix(d(self), d(self), d(self), d(self), vp.cast());
                }
                4 => {
                    let (m, p, v) = (self.ptr_in(128, 8), self.ptr_in(128, 8), self.ptr_in(16, 4));
                    let o = self.ptr_out(32, 8) as *mut f64;
                    let (ox, oy, oz) = if o.is_null() {
                        (o, o, o)
                    } else {
                        (o, o.add(1), o.add(2))
                    };
                    if self.byte().is_multiple_of(2) {
                        gluProject(
                            d(self),
                            d(self),
                            d(self),
                            m.cast(),
                            p.cast(),
                            v.cast(),
                            ox,
                            oy,
                            oz,
                        );
                    } else {
                        gluUnProject(
                            d(self),
                            d(self),
                            d(self),
                            m.cast(),
                            p.cast(),
                            v.cast(),
                            ox,
                            oy,
                            oz,
                        );
                    }
                }
                5 => {
                    let format = self.enum_(t::G_PixelFormat);
                    let (ti, to) = (self.enum_(t::G_PixelType), self.enum_(t::G_PixelType));
                    let dim = |f: &mut Self| [0, 1, 2, 3, 5, 16, 33, -1][f.byte() as usize % 8];
                    let (wi, hi, wo, ho) = (dim(self), dim(self), dim(self), dim(self));
                    let ni = glu_image_bytes(
                        false,
                        [wi.max(0) as usize, hi.max(0) as usize, 1],
                        format,
                        ti,
                    );
                    let no = glu_image_bytes(
                        true,
                        [wo.max(0) as usize, ho.max(0) as usize, 1],
                        format,
                        to,
                    );
                    let (pi, po) = (self.ptr_in(ni, 8), self.ptr_out(no, 8));
                    gluScaleImage(format, wi, hi, ti, pi.cast(), wo, ho, to, po.cast());
                }
                6 | 7 => {
                    let target = self.enum_(t::G_TextureTarget);
                    let internal = self.int_enum(t::G_InternalFormat);
                    let format = self.enum_(t::G_PixelFormat);
                    let type_ = self.enum_(t::G_PixelType);
                    let dim = |f: &mut Self| [0, 1, 2, 3, 5, 16, 33, -1][f.byte() as usize % 8];
                    let (w, h) = (dim(self), if which == 6 { 1 } else { dim(self) });
                    let n = glu_image_bytes(
                        false,
                        [w.max(0) as usize, h.max(0) as usize, 1],
                        format,
                        type_,
                    );
                    let p = self.ptr_in(n, 8);
                    if which == 6 {
                        gluBuild1DMipmaps(target, internal, w, format, type_, p.cast());
                    } else {
                        gluBuild2DMipmaps(target, internal, w, h, format, type_, p.cast());
                    }
                }
                8 => {
                    if self.quadrics.len() < 4 {
                        let q = gluNewQuadric();
                        if !q.is_null() {
                            self.quadrics.push(q);
                        }
                    }
                }
                9 => {
                    let q = self.quadric();
                    let slices = [-1, 0, 1, 2, 3, 7, 16, 40][self.byte() as usize % 8];
                    let stacks = [-1, 0, 1, 2, 3, 7, 16, 40][self.byte() as usize % 8];
                    match self.byte() % 4 {
                        0 => gluSphere(q, d(self), slices, stacks),
                        1 => gluCylinder(q, d(self), d(self), d(self), slices, stacks),
                        2 => gluDisk(q, d(self), d(self), slices, stacks),
                        _ => gluPartialDisk(q, d(self), d(self), slices, stacks, d(self), d(self)),
                    }
                }
                10 => {
                    let q = self.quadric();
                    let e = self.enum_(&[
                        GLU_POINT,
                        GLU_LINE,
                        GLU_FILL,
                        GLU_SILHOUETTE,
                        GLU_NONE,
                        GLU_FLAT,
                        GLU_SMOOTH,
                        GLU_OUTSIDE,
                        GLU_INSIDE,
                    ]);
                    match self.byte() % 4 {
                        0 => gluQuadricDrawStyle(q, e),
                        1 => gluQuadricNormals(q, e),
                        2 => gluQuadricOrientation(q, e),
                        _ => gluQuadricTexture(q, self.boolean()),
                    }
                }
                11 => {
                    let s =
                        [gluErrorString, gluGetString][self.byte() as usize % 2](self.enum_(&[
                            GLU_VERSION,
                            GLU_EXTENSIONS,
                            GLU_INVALID_ENUM,
                            GLU_OUT_OF_MEMORY,
                            GLU_TESS_ERROR1,
                            GL_INVALID_VALUE,
                        ]));
                    if !s.is_null() {
                        std::hint::black_box(CStr::from_ptr(s.cast()).to_bytes().len());
                    }
                    let name = c"GLU_EXT_nurbs_tessellator";
                    let list = c"GLU_EXT_object_space_tess GLU_EXT_nurbs_tessellator";
                    gluCheckExtension(name.as_ptr().cast(), list.as_ptr().cast());
                }
                12 => self.tess_op(),
                _ => {
                    if let Some(q) = self.quadrics.pop() {
                        gluDeleteQuadric(q);
                    }
                }
            }
        }
    }

    fn quadric(&mut self) -> *mut GLUquadric {
        match self.quadrics.len() {
            0 => std::ptr::null_mut(),
            n => {
                let i = self.byte() as usize % n;
                self.quadrics[i]
            }
        }
    }

    fn tess_op(&mut self) {
        let tess = match self.tessellators.len() {
            0 => {
                let t = gluNewTess();
                if t.is_null() {
                    return;
                }
                self.tessellators.push(t);
                t
            }
            n => {
                let i = self.byte() as usize % n;
                self.tessellators[i]
            }
        };
        // SAFETY: tess is live; vertex coordinates and data point at 3 doubles in the
        // arena, which outlives the polygon; the callbacks match GLU's signatures.
        unsafe {
            match self.byte() % 9 {
                0 => {
                    let which = self.enum_(&[
                        GLU_TESS_BEGIN,
                        GLU_TESS_VERTEX,
                        GLU_TESS_END,
                        GLU_TESS_ERROR,
                        GLU_TESS_EDGE_FLAG,
                        GLU_TESS_COMBINE,
                        GLU_TESS_BEGIN_DATA,
                        GLU_TESS_VERTEX_DATA,
                        GLU_TESS_END_DATA,
                        GLU_TESS_COMBINE_DATA,
                    ]);
                    let f: GluFuncPtr = match which {
                        GLU_TESS_BEGIN => Some(std::mem::transmute::<
                            unsafe extern "C" fn(GLenum),
                            unsafe extern "C" fn(),
                        >(t::glBegin)),
                        GLU_TESS_VERTEX | GLU_TESS_VERTEX_DATA => {
                            Some(std::mem::transmute::<
                                unsafe extern "C" fn(*const GLdouble),
                                unsafe extern "C" fn(),
                            >(t::glVertex3dv))
                        }
                        GLU_TESS_END => Some(t::glEnd),
                        GLU_TESS_COMBINE | GLU_TESS_COMBINE_DATA => {
                            Some(std::mem::transmute::<
                                unsafe extern "C" fn(
                                    *const f64,
                                    *const *mut c_void,
                                    *const f32,
                                    *mut *mut c_void,
                                ),
                                unsafe extern "C" fn(),
                            >(tess_combine))
                        }
                        _ => None,
                    };
                    gluTessCallback(tess, which, f);
                }
                1 => {
                    let which = self.enum_(&[
                        GLU_TESS_WINDING_RULE,
                        GLU_TESS_BOUNDARY_ONLY,
                        GLU_TESS_TOLERANCE,
                    ]);
                    let v = match self.byte() % 2 {
                        0 => (GLU_TESS_WINDING_ODD + self.byte() as u32 % 6) as f64,
                        _ => self.double(),
                    };
                    gluTessProperty(tess, which, v);
                }
                2 => gluTessNormal(tess, self.double(), self.double(), self.double()),
                3 => gluTessBeginPolygon(tess, std::ptr::null_mut()),
                4 => gluTessBeginContour(tess),
                5 | 6 => {
                    for _ in 0..self.byte() % 8 + 1 {
                        let p = self.ptr_in(24, 8) as *mut f64;
                        if p.is_null() {
                            continue;
                        }
                        for k in 0..3 {
                            *p.add(k) = (self.byte() as f64 - 128.0) / 16.0;
                        }
                        gluTessVertex(tess, p, p.cast());
                    }
                }
                7 => gluTessEndContour(tess),
                _ => gluTessEndPolygon(tess),
            }
        }
    }

    fn hand_op(&mut self, op: u8) {
        match op % 16 {
            0 => self.create_context(),
            1 => self.make_current(),
            2 => self.destroy_context(),
            3 => {
                let (pname, v) = match self.byte() % 3 {
                    0 => (
                        OSMESA_ROW_LENGTH,
                        [0, 1, 7, 512, -1][self.byte() as usize % 5],
                    ),
                    1 => (OSMESA_Y_UP, self.byte() as i32 % 2),
                    _ => (self.int(), self.int()),
                };
                // Every colour buffer the fuzzer hands OSMesa is 512 pixels a row: a
                // longer row length would be the caller's lie.
                let v = if pname == OSMESA_ROW_LENGTH {
                    v.min(512)
                } else {
                    v
                };
                OSMesaPixelStore(pname, v);
            }
            4 => {
                let mut v = [0i32; 4];
                let pname = [
                    OSMESA_WIDTH,
                    OSMESA_HEIGHT,
                    OSMESA_FORMAT,
                    OSMESA_TYPE,
                    OSMESA_ROW_LENGTH,
                    OSMESA_Y_UP,
                    OSMESA_MAX_WIDTH,
                    0x7777,
                ][self.byte() as usize % 8];
                // SAFETY: one GLint out (4 provided).
                unsafe { OSMesaGetIntegerv(pname, v.as_mut_ptr()) };
                let ctx = self.context();
                let (mut w, mut h, mut bpp, mut buf) = (0, 0, 0, std::ptr::null_mut());
                // SAFETY: each out pointer is a local.
                if unsafe { OSMesaGetDepthBuffer(ctx, &mut w, &mut h, &mut bpp, &mut buf) } != 0
                    && !buf.is_null()
                {
                    let n = (w.max(0) * h.max(0) * bpp.max(0)) as usize;
                    // SAFETY: OSMesa promises width × height × bytesPerValue bytes.
                    let s = unsafe { std::slice::from_raw_parts(buf as *const u8, n) };
                    std::hint::black_box(s.iter().map(|&b| b as u32).sum::<u32>());
                }
                let mut fmt = 0;
                // SAFETY: each out pointer is a local.
                unsafe { OSMesaGetColorBuffer(ctx, &mut w, &mut h, &mut fmt, &mut buf) };
                std::hint::black_box(OSMesaGetCurrentContext());
            }
            5 => OSMesaColorClamp(self.boolean()),
            6 => {
                let name = NAMES[self.u16() as usize % NAMES.len()];
                let c = std::ffi::CString::new(name).unwrap();
                // SAFETY: a NUL-terminated name.
                std::hint::black_box(unsafe { OSMesaGetProcAddress(c.as_ptr() as *const c_char) });
            }
            7 => {
                // Arena bytes from the input: the data later pointers read.
                let n = self.byte() as usize;
                let off = self.u32() as usize % self.arena.len;
                for i in 0..n {
                    let b = self.byte();
                    let len = self.arena.len;
                    self.arena.bytes()[(off + i) % len] = b;
                }
            }
            8 => self.batch(),
            9 => self.texture(),
            10 => self.vbo_draw(),
            11 => {
                // SAFETY: glNewList/glEndList take scalars.
                unsafe {
                    if self.compiling {
                        t::glEndList();
                        if int_state_or(GL_LIST_INDEX, -1) == 0 {
                            self.compiling = false;
                        }
                    } else {
                        self.compiling = true;
                        self.called_in_list = false;
                        let mode = [GL_COMPILE, GL_COMPILE_AND_EXECUTE][self.byte() as usize % 2];
                        t::glNewList(self.byte() as u32 % 64 + 1, mode);
                    }
                }
            }
            12..=15 => {
                let which = self.byte() % 14;
                self.glu_op(which);
            }
            _ => unreachable!(),
        }
    }
}

/// The GLU combine callback: a new vertex in a fixed pool, so the pointer stays valid.
unsafe extern "C" fn tess_combine(
    coords: *const f64,
    _data: *const *mut c_void,
    _weight: *const f32,
    out: *mut *mut c_void,
) {
    thread_local! {
        static POOL: std::cell::RefCell<(Vec<[f64; 3]>, usize)> =
            std::cell::RefCell::new((vec![[0.0; 3]; 1024], 0));
    }
    POOL.with(|p| {
        let mut p = p.borrow_mut();
        let i = p.1 % 1024;
        p.1 += 1;
        // SAFETY: GLU passes 3 coordinates and a place for the new vertex's data.
        unsafe {
            p.0[i] = [*coords, *coords.add(1), *coords.add(2)];
            *out = p.0[i].as_mut_ptr().cast();
        }
    });
}

/// An integer state value; None when the query fails (inside glBegin/glEnd).
fn int_state(pname: GLenum) -> Option<usize> {
    let v = int_state_or(pname, i32::MIN);
    (v != i32::MIN).then_some(v.max(0) as usize)
}

fn int_state_or(pname: GLenum, default: i32) -> i32 {
    let mut v = [default; 16];
    // SAFETY: up to 16 GLints out.
    unsafe { t::glGetIntegerv(pname, v.as_mut_ptr()) };
    v[0]
}

/// A texture level's parameter; usize::MAX (so the pointer is NULL) when unknown.
fn tex_level(target: GLenum, level: i32, pname: GLenum) -> usize {
    let mut v = i32::MIN;
    // SAFETY: one GLint out.
    unsafe { t::glGetTexLevelParameteriv(target, level, pname, &mut v) };
    if v == i32::MIN {
        usize::MAX
    } else {
        v.max(0) as usize
    }
}

/// The bytes an image of `size` spans in client memory under the current pack or unpack
/// modes (spec 3.6.4 / 4.3.2), generously: unknown formats count 4 components of 4 bytes.
/// usize::MAX (a NULL pointer) when the modes cannot be queried: inside glBegin/glEnd a
/// list being compiled and executed still takes the image.
fn image_bytes(pack: bool, size: [usize; 3], format: GLenum, type_: GLenum) -> usize {
    image_bytes_of(pack, size, format, type_).unwrap_or(usize::MAX)
}

/// As `image_bytes` for GLU, which (as Mesa's GLU) takes GL_BITMAP with any format,
/// one bit per component: up to 4 bits a pixel.
fn glu_image_bytes(pack: bool, size: [usize; 3], format: GLenum, type_: GLenum) -> usize {
    let [w, h, d] = size;
    let w = if type_ == GL_BITMAP {
        w.saturating_mul(4)
    } else {
        w
    };
    image_bytes(pack, [w, h, d], format, type_)
}

fn image_bytes_of(pack: bool, size: [usize; 3], format: GLenum, type_: GLenum) -> Option<usize> {
    let [w, h, d] = size;
    if w == 0 || h == 0 || d == 0 {
        return Some(0);
    }
    let q = |p: GLenum, u: GLenum| int_state(if pack { p } else { u });
    let row_length = q(GL_PACK_ROW_LENGTH, GL_UNPACK_ROW_LENGTH)?;
    let skip_pixels = q(GL_PACK_SKIP_PIXELS, GL_UNPACK_SKIP_PIXELS)?;
    let skip_rows = q(GL_PACK_SKIP_ROWS, GL_UNPACK_SKIP_ROWS)?;
    let align = q(GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT)?.clamp(1, 8);
    let image_height = q(GL_PACK_IMAGE_HEIGHT, GL_UNPACK_IMAGE_HEIGHT)?;
    let skip_images = q(GL_PACK_SKIP_IMAGES, GL_UNPACK_SKIP_IMAGES)?;
    let l = if row_length > 0 { row_length } else { w }.max(w);
    let rows = if image_height > 0 { image_height } else { h }.max(h);
    let (row, first) = if type_ == GL_BITMAP {
        let row = l
            .saturating_add(skip_pixels)
            .div_ceil(8 * align)
            .saturating_mul(align);
        (row, skip_pixels / 8)
    } else {
        let group = group_bytes(format, type_);
        let row = l
            .saturating_mul(group)
            .div_ceil(align)
            .saturating_mul(align);
        (row, skip_pixels.saturating_mul(group))
    };
    let image = row.saturating_mul(rows);
    // Everything up to the end of the last row, plus a whole row of slack.
    Some(
        image
            .saturating_mul(skip_images.saturating_add(d))
            .saturating_add(row.saturating_mul(skip_rows.saturating_add(1)))
            .saturating_add(first),
    )
}

fn group_bytes(format: GLenum, type_: GLenum) -> usize {
    let n = match format {
        GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_LUMINANCE | GL_COLOR_INDEX
        | GL_STENCIL_INDEX | GL_DEPTH_COMPONENT | GL_INTENSITY => 1,
        GL_LUMINANCE_ALPHA => 2,
        GL_RGB | GL_BGR => 3,
        _ => 4,
    };
    match type_ {
        GL_UNSIGNED_BYTE | GL_BYTE => n,
        GL_UNSIGNED_SHORT | GL_SHORT => 2 * n,
        GL_UNSIGNED_BYTE_3_3_2 | GL_UNSIGNED_BYTE_2_3_3_REV => 1,
        GL_UNSIGNED_SHORT_5_6_5
        | GL_UNSIGNED_SHORT_5_6_5_REV
        | GL_UNSIGNED_SHORT_4_4_4_4
        | GL_UNSIGNED_SHORT_4_4_4_4_REV
        | GL_UNSIGNED_SHORT_5_5_5_1
        | GL_UNSIGNED_SHORT_1_5_5_5_REV => 2,
        GL_UNSIGNED_INT_8_8_8_8
        | GL_UNSIGNED_INT_8_8_8_8_REV
        | GL_UNSIGNED_INT_10_10_10_2
        | GL_UNSIGNED_INT_2_10_10_10_REV
        | GL_UNSIGNED_INT_24_8 => 4,
        _ => 4 * n.max(2),
    }
}

/// Called by the generated table for the commands `fuzz_table` leaves to this file.
pub(super) fn special(f: &mut Fuzz, name: &str) {
    f.special(name)
}

/// Runs one input in a fresh context; returns the features it reached. Panics in softgl
/// are counted (see `panics`), not propagated.
pub fn run_input(data: &[u8], features: &mut HashSet<u32>) {
    install_panic_hook();
    thread_local! {
        static ARENA: std::cell::RefCell<Option<Arena>> = const { std::cell::RefCell::new(None) };
    }
    ARENA.with(|a| {
        let mut a = a.borrow_mut();
        let arena = a.get_or_insert_with(|| Arena::new(ARENA_BYTES));
        // Deterministic arena content: the input alone decides an execution.
        for (i, b) in arena.bytes().iter_mut().enumerate() {
            *b = (i as u32).wrapping_mul(2654435761).to_le_bytes()[3] & 0x3f;
        }
        let mut f = Fuzz {
            data,
            pos: 0,
            arena,
            contexts: Vec::new(),
            dead: Vec::new(),
            buffers: Vec::new(),
            quadrics: Vec::new(),
            tessellators: Vec::new(),
            compiling: false,
            called_in_list: false,
            trace: std::env::var_os("SOFTGL_FUZZ_TRACE").is_some(),
            features: std::mem::take(features),
        };
        // Every input starts with a context current on a small buffer.
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, std::ptr::null_mut());
        let mut buf = vec![0u8; 512 * 32 * 16];
        OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 32, 32);
        f.contexts.push(Ctx {
            handle: ctx,
            row_length: 512,
        });
        while !f.done() {
            f.step();
        }
        // SAFETY: glFinish takes no arguments (draws pending into the buffers).
        unsafe { t::glFinish() };
        for q in f.quadrics.drain(..) {
            // SAFETY: created by gluNewQuadric, deleted once.
            unsafe { gluDeleteQuadric(q) };
        }
        for tess in f.tessellators.drain(..) {
            // SAFETY: created by gluNewTess, deleted once.
            unsafe { gluDeleteTess(tess) };
        }
        for c in f.contexts.drain(..) {
            OSMesaDestroyContext(c.handle);
        }
        OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
        drop(buf);
        *features = std::mem::take(&mut f.features);
    })
}

// ---- the mutation loop ----

/// A small deterministic generator (xorshift64*).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

fn mutate(rng: &mut Rng, input: &[u8], other: &[u8]) -> Vec<u8> {
    let mut v = input.to_vec();
    for _ in 0..1 + rng.below(4) {
        let len = v.len();
        match rng.below(7) {
            0 if len > 0 => {
                let i = rng.below(len);
                v[i] ^= 1 << rng.below(8);
            }
            1 if len > 0 => {
                let i = rng.below(len);
                v[i] = rng.next() as u8;
            }
            2 => {
                let i = rng.below(len + 1);
                let n = 1 + rng.below(16);
                let bytes: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
                v.splice(i..i, bytes);
            }
            3 if len > 1 => {
                let i = rng.below(len);
                let n = 1 + rng.below((len - i).min(32));
                v.drain(i..i + n);
            }
            4 if len > 1 => {
                let i = rng.below(len);
                let n = 1 + rng.below((len - i).min(64));
                let chunk = v[i..i + n].to_vec();
                let j = rng.below(len + 1);
                v.splice(j..j, chunk);
            }
            5 if !other.is_empty() => {
                let i = rng.below(other.len());
                let n = 1 + rng.below((other.len() - i).min(128));
                let j = rng.below(len + 1);
                v.splice(j..j, other[i..i + n].iter().copied());
            }
            _ => {
                // A fresh command: an opcode and its argument bytes.
                let n = 4 + rng.below(24);
                v.extend((0..n).map(|_| rng.next() as u8));
            }
        }
    }
    v.truncate(4096);
    v
}

/// What a fuzzing run did.
#[derive(Debug, Default)]
pub struct Report {
    pub executions: u64,
    pub replayed: usize,
    pub corpus: usize,
    pub features: usize,
    pub seconds: f64,
    /// Inputs after which a panic was seen, with the panic.
    pub findings: Vec<(PathBuf, String)>,
}

pub struct Options {
    pub seconds: f64,
    pub seed: u64,
    /// The corpus folder replayed first; new inputs are written there when `save`.
    pub corpus: PathBuf,
    pub save: bool,
    /// Where inputs that panicked (and the input running, `current`) are written.
    pub out: PathBuf,
}

fn hash(data: &[u8]) -> u64 {
    data.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x100_0000_01b3)
    })
}

/// Replays the corpus, then mutates it for `seconds`. Each input runs in a fresh context;
/// the input running is kept in `out/current` so a crash or hang can be replayed.
pub fn fuzz(opt: &Options) -> Result<Report, String> {
    install_panic_hook();
    std::fs::create_dir_all(&opt.out).map_err(|e| format!("{}: {e}", opt.out.display()))?;
    let mut corpus: Vec<Vec<u8>> = Vec::new();
    if let Ok(rd) = std::fs::read_dir(&opt.corpus) {
        let mut paths: Vec<PathBuf> = rd.flatten().map(|e| e.path()).collect();
        paths.sort();
        for p in paths {
            if let Ok(d) = std::fs::read(&p) {
                corpus.push(d);
            }
        }
    }
    let mut rep = Report::default();
    let mut features = HashSet::new();
    let start = Instant::now();
    let current = opt.out.join("current");
    let run = |data: &[u8], features: &mut HashSet<u32>, rep: &mut Report| {
        let _ = std::fs::write(&current, data);
        let before = panics().0;
        run_input(data, features);
        rep.executions += 1;
        let (after, msg) = panics();
        if after > before {
            let p = opt.out.join(format!("panic-{:016x}", hash(data)));
            let _ = std::fs::write(&p, data);
            rep.findings.push((p, msg));
        }
    };
    for d in &corpus {
        run(d, &mut features, &mut rep);
    }
    rep.replayed = corpus.len();
    if corpus.is_empty() {
        corpus.push(Vec::new());
    }
    let mut rng = Rng(opt.seed | 1);
    let deadline = Duration::from_secs_f64(opt.seconds);
    while start.elapsed() < deadline {
        let a = rng.below(corpus.len());
        let b = rng.below(corpus.len());
        let input = mutate(&mut rng, &corpus[a], &corpus[b]);
        let n = features.len();
        run(&input, &mut features, &mut rep);
        if features.len() > n {
            if opt.save {
                let p = opt.corpus.join(format!("{:016x}", hash(&input)));
                let _ = std::fs::create_dir_all(&opt.corpus);
                let _ = std::fs::write(p, &input);
            }
            corpus.push(input);
        }
    }
    rep.corpus = corpus.len();
    rep.features = features.len();
    rep.seconds = start.elapsed().as_secs_f64();
    Ok(rep)
}

/// Replays one input file (a reproducer); the panics it caused.
pub fn replay(path: &Path) -> Result<(usize, String), String> {
    let data = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let before = panics().0;
    run_input(&data, &mut HashSet::new());
    let (after, msg) = panics();
    Ok((after - before, msg))
}
