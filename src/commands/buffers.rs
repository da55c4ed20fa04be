//! Buffer objects (spec 2.9): names, binding to ARRAY_BUFFER / ELEMENT_ARRAY_BUFFER and
//! (ARB_pixel_buffer_object) PIXEL_PACK_BUFFER / PIXEL_UNPACK_BUFFER, data stores,
//! mapping whole or in part (ARB_map_buffer_range), and their parameters (table 2.6).
//! The objects live in the share group (appendix D); the bindings are client state of
//! each context. Pixel commands reach the pixel buffers through [`Context::unpack_buffer`]
//! and [`Context::pack_buffer`], which check the range the command touches.

use std::collections::{BTreeMap, BTreeSet};
use std::ops::{Deref, Range};
use std::sync::Arc;

use super::arrays::ClientMemory;
use crate::context::Context;
use crate::gl::*;
use crate::state::dirty::Dirty;

/// One buffer object (table 2.6).
#[derive(Clone, Debug)]
pub struct BufferObject {
    /// The data store. Drawing clones the `Arc` for the length of one command; a
    /// write while such a clone lives copies the store first.
    pub data: Arc<Vec<u8>>,
    pub usage: GLenum,
    pub access: GLenum,
    /// BUFFER_MAP_POINTER while mapped: the address of the mapped range in `data`'s
    /// bytes, which stay put until UnmapBuffer since nothing writes the store of a
    /// mapped buffer.
    pub map_pointer: Option<usize>,
    /// BUFFER_ACCESS_FLAGS, BUFFER_MAP_OFFSET and BUFFER_MAP_LENGTH of the mapping
    /// (ARB_map_buffer_range; all zero when unmapped).
    pub access_flags: GLbitfield,
    pub map_offset: usize,
    pub map_length: usize,
}

/// The buffer queries GL 3.0 names for ARB_map_buffer_range's mapping state (gl.xml
/// lists them under GL_VERSION_3_0 only, so they are not among the generated enums).
pub const GL_BUFFER_ACCESS_FLAGS: GLenum = 0x911F;
pub const GL_BUFFER_MAP_LENGTH: GLenum = 0x9120;
pub const GL_BUFFER_MAP_OFFSET: GLenum = 0x9121;

/// The access bits MapBufferRange knows.
const MAP_BITS: GLbitfield = GL_MAP_READ_BIT
    | GL_MAP_WRITE_BIT
    | GL_MAP_INVALIDATE_RANGE_BIT
    | GL_MAP_INVALIDATE_BUFFER_BIT
    | GL_MAP_FLUSH_EXPLICIT_BIT
    | GL_MAP_UNSYNCHRONIZED_BIT;

impl Default for BufferObject {
    fn default() -> Self {
        BufferObject {
            data: Arc::new(Vec::new()),
            usage: GL_STATIC_DRAW,
            access: GL_READ_WRITE,
            map_pointer: None,
            access_flags: 0,
            map_offset: 0,
            map_length: 0,
        }
    }
}

impl BufferObject {
    fn unmap(&mut self) {
        self.map_pointer = None;
        self.access_flags = 0;
        self.map_offset = 0;
        self.map_length = 0;
    }
}

/// The bytes a pixel command unpacks from the pixel unpack buffer: the store as it was
/// when the command began, and the range the command reads.
pub struct BufferImage {
    data: Arc<Vec<u8>>,
    range: Range<usize>,
}

impl Deref for BufferImage {
    type Target = [u8];
    fn deref(&self) -> &[u8] {
        &self.data[self.range.clone()]
    }
}

/// The buffer objects of a share group, and the names GenBuffers handed out that no
/// BindBuffer has made objects of yet.
#[derive(Default)]
pub struct BufferNames {
    pub objects: BTreeMap<u32, BufferObject>,
    reserved: BTreeSet<u32>,
}

impl BufferNames {
    fn used(&self, n: u32) -> bool {
        n == 0 || self.objects.contains_key(&n) || self.reserved.contains(&n)
    }
}

fn is_usage(u: GLenum) -> bool {
    matches!(
        u,
        GL_STREAM_DRAW
            | GL_STREAM_READ
            | GL_STREAM_COPY
            | GL_STATIC_DRAW
            | GL_STATIC_READ
            | GL_STATIC_COPY
            | GL_DYNAMIC_DRAW
            | GL_DYNAMIC_READ
            | GL_DYNAMIC_COPY
    )
}

/// A zero-filled store of `size` bytes, or OUT_OF_MEMORY.
fn new_store(size: usize) -> Result<Vec<u8>, GLenum> {
    // Ask first, so an impossible size is GL_OUT_OF_MEMORY rather than an abort; then
    // take zeroed memory, which the system hands out untouched: a huge store costs
    // nothing until written (zeroing it here took seconds and its whole size in RAM).
    Vec::<u8>::new()
        .try_reserve_exact(size)
        .map_err(|_| GL_OUT_OF_MEMORY)?;
    Ok(vec![0; size])
}

/// Most names one Gen call hands out: each costs memory in the name table, so a
/// request beyond this is GL_OUT_OF_MEMORY rather than minutes of work.
pub const MAX_GEN_NAMES: usize = 1 << 24;

impl Context {
    /// Room for the `n` (≥ 0) names a glGen* call hands out, or None with
    /// GL_OUT_OF_MEMORY recorded: glGen*(INT_MAX) would take minutes and gigabytes.
    pub(crate) fn name_room(&mut self, n: i32) -> Option<Vec<u32>> {
        let mut names = Vec::new();
        if n as usize > MAX_GEN_NAMES || names.try_reserve_exact(n as usize).is_err() {
            self.error(GL_OUT_OF_MEMORY);
            return None;
        }
        Some(names)
    }

    /// The name bound to a buffer target; INVALID_ENUM for another target.
    fn buffer_binding(&self, target: GLenum) -> Result<u32, GLenum> {
        let a = &self.client.arrays;
        let p = &self.client.pixel_buffers;
        match target {
            GL_ARRAY_BUFFER => Ok(a.array_buffer),
            GL_ELEMENT_ARRAY_BUFFER => Ok(a.element_array_buffer),
            GL_PIXEL_PACK_BUFFER_ARB => Ok(p.pack),
            GL_PIXEL_UNPACK_BUFFER_ARB => Ok(p.unpack),
            _ => Err(GL_INVALID_ENUM),
        }
    }

    /// Run `f` on the object bound to `target`: INVALID_ENUM for a bad target,
    /// INVALID_OPERATION inside Begin/End or when zero is bound (spec 2.9).
    fn with_bound_buffer<R>(
        &mut self,
        target: GLenum,
        f: impl FnOnce(&mut BufferObject) -> Result<R, GLenum>,
    ) -> Result<R, GLenum> {
        let name = self.buffer_binding(target)?;
        if self.begin.is_some() || name == 0 {
            return Err(GL_INVALID_OPERATION);
        }
        let mut shared = self.shared();
        // A name bound here but deleted by another context: its use is undefined
        // (spec 2.9), so report it rather than invent an object.
        let obj = shared
            .buffers
            .objects
            .get_mut(&name)
            .ok_or(GL_INVALID_OPERATION)?;
        f(obj)
    }

    pub fn gen_buffers(&mut self, n: i32) -> Option<Vec<u32>> {
        if n < 0 {
            self.error(GL_INVALID_VALUE);
            return None;
        }
        // Buffer objects and their bindings are read by no snapshot: they are read when
        // a draw or pixel command runs.
        if !self.outside_begin_for(Dirty::NONE) {
            return None;
        }
        let mut names = self.name_room(n)?;
        let mut shared = self.shared();
        let b = &mut shared.buffers;
        let mut next: u32 = 1;
        while names.len() < n as usize {
            while b.used(next) {
                next = next.checked_add(1)?;
            }
            b.reserved.insert(next);
            names.push(next);
        }
        Some(names)
    }

    /// glDeleteBuffers: unused names and zero are ignored; bindings of this context to
    /// a deleted buffer revert to zero, and a mapped buffer is unmapped (spec 2.9).
    pub fn delete_buffers(&mut self, n: i32, names: &[u32]) {
        if n < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if !self.outside_begin_for(Dirty::NONE) {
            return;
        }
        {
            let mut shared = self.shared();
            for &name in names {
                shared.buffers.objects.remove(&name);
                shared.buffers.reserved.remove(&name);
            }
        }
        let a = &mut self.client.arrays;
        let p = &mut self.client.pixel_buffers;
        for &name in names.iter().filter(|&&n| n != 0) {
            if p.pack == name {
                p.pack = 0;
            }
            if p.unpack == name {
                p.unpack = 0;
            }
            if a.array_buffer == name {
                a.array_buffer = 0;
            }
            if a.element_array_buffer == name {
                a.element_array_buffer = 0;
            }
            for p in a.all_mut().filter(|p| p.buffer == name) {
                p.buffer = 0;
                // The offset is no pointer into client memory: the array has no data.
                p.pointer = 0;
            }
        }
    }

    /// glBindBuffer: binding an unused name creates the object (spec 2.9).
    pub fn bind_buffer(&mut self, target: GLenum, name: u32) {
        if let Err(e) = self.buffer_binding(target) {
            return self.error(e);
        }
        if !self.outside_begin_for(Dirty::NONE) {
            return;
        }
        if name != 0 {
            let mut shared = self.shared();
            shared.buffers.reserved.remove(&name);
            shared.buffers.objects.entry(name).or_default();
        }
        let a = &mut self.client.arrays;
        let p = &mut self.client.pixel_buffers;
        match target {
            GL_ARRAY_BUFFER => a.array_buffer = name,
            GL_ELEMENT_ARRAY_BUFFER => a.element_array_buffer = name,
            GL_PIXEL_PACK_BUFFER_ARB => p.pack = name,
            _ => p.unpack = name,
        }
    }

    /// glIsBuffer: names from GenBuffers become buffers when first bound.
    pub fn is_buffer(&mut self, name: u32) -> bool {
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return false;
        }
        name != 0 && self.shared().buffers.objects.contains_key(&name)
    }

    /// glBufferData: a new store of `size` bytes, copied from client address `data`
    /// unless it is null (then zeros stand for the undefined contents).
    pub fn buffer_data(
        &mut self,
        target: GLenum,
        size: isize,
        data: usize,
        usage: GLenum,
        mem: &impl ClientMemory,
    ) {
        let r = (|| {
            self.buffer_binding(target)?;
            if size < 0 {
                return Err(GL_INVALID_VALUE);
            }
            if !is_usage(usage) {
                return Err(GL_INVALID_ENUM);
            }
            let mut store = new_store(size as usize)?;
            if data != 0 {
                mem.read(data, &mut store);
            }
            self.with_bound_buffer(target, |b| {
                // The old store goes, and with it any mapping (not an error, spec 2.9).
                *b = BufferObject {
                    data: Arc::new(store),
                    usage,
                    ..BufferObject::default()
                };
                Ok(())
            })
        })();
        self.check(r);
    }

    /// The byte range [offset, offset + size) of the bound buffer for BufferSubData and
    /// GetBufferSubData: INVALID_VALUE outside the store, INVALID_OPERATION while mapped.
    fn sub_range(b: &BufferObject, offset: isize, size: isize) -> Result<(usize, usize), GLenum> {
        if offset < 0 || size < 0 {
            return Err(GL_INVALID_VALUE);
        }
        let (o, s) = (offset as usize, size as usize);
        if o.checked_add(s).is_none_or(|end| end > b.data.len()) {
            return Err(GL_INVALID_VALUE);
        }
        if b.map_pointer.is_some() {
            return Err(GL_INVALID_OPERATION);
        }
        Ok((o, o + s))
    }

    pub fn buffer_sub_data(
        &mut self,
        target: GLenum,
        offset: isize,
        size: isize,
        data: usize,
        mem: &impl ClientMemory,
    ) {
        let r = self.with_bound_buffer(target, |b| {
            let (o, e) = Self::sub_range(b, offset, size)?;
            if data != 0 && e > o {
                mem.read(data, &mut Arc::make_mut(&mut b.data)[o..e]);
            }
            Ok(())
        });
        self.check(r);
    }

    pub fn get_buffer_sub_data(
        &mut self,
        target: GLenum,
        offset: isize,
        size: isize,
        data: usize,
        mem: &impl ClientMemory,
    ) {
        let r = self.with_bound_buffer(target, |b| {
            let (o, e) = Self::sub_range(b, offset, size)?;
            if data != 0 && e > o {
                mem.write(data, &b.data[o..e]);
            }
            Ok(())
        });
        self.check(r);
    }

    /// glMapBuffer: the address of the store, or 0 with the error recorded.
    pub fn map_buffer(&mut self, target: GLenum, access: GLenum) -> usize {
        let r = (|| {
            self.buffer_binding(target)?;
            if !matches!(access, GL_READ_ONLY | GL_WRITE_ONLY | GL_READ_WRITE) {
                return Err(GL_INVALID_ENUM);
            }
            self.with_bound_buffer(target, |b| {
                // A mapped store cannot be mapped again; an empty one has no bytes to
                // map (the spec leaves it open; Mesa reports INVALID_OPERATION too).
                if b.map_pointer.is_some() || b.data.is_empty() {
                    return Err(GL_INVALID_OPERATION);
                }
                let flags = match access {
                    GL_READ_ONLY => GL_MAP_READ_BIT,
                    GL_WRITE_ONLY => GL_MAP_WRITE_BIT,
                    _ => GL_MAP_READ_BIT | GL_MAP_WRITE_BIT,
                };
                Ok(Self::map_range(b, 0, b.data.len(), flags))
            })
        })();
        r.unwrap_or_else(|e| {
            self.error(e);
            0
        })
    }

    /// Map bytes [offset, offset + length) of `b`'s store; its address.
    fn map_range(b: &mut BufferObject, offset: usize, length: usize, flags: GLbitfield) -> usize {
        // Make the store this object's own, so the address stays with it.
        let p = Arc::make_mut(&mut b.data).as_mut_ptr() as usize + offset;
        b.map_pointer = Some(p);
        b.access = match flags & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT) {
            GL_MAP_READ_BIT => GL_READ_ONLY,
            GL_MAP_WRITE_BIT => GL_WRITE_ONLY,
            _ => GL_READ_WRITE,
        };
        b.access_flags = flags;
        b.map_offset = offset;
        b.map_length = length;
        p
    }

    /// glMapBufferRange (ARB_map_buffer_range): the address of the range, or 0 with the
    /// error recorded. The store is the GL's only copy and every command finishes before
    /// it returns, so UNSYNCHRONIZED has nothing to skip and the INVALIDATE bits leave
    /// the old bytes (the spec makes them undefined).
    pub fn map_buffer_range(
        &mut self,
        target: GLenum,
        offset: isize,
        length: isize,
        access: GLbitfield,
    ) -> usize {
        let r = (|| {
            self.buffer_binding(target)?;
            // A length of zero maps nothing: INVALID_VALUE as GL 4.5 and Mesa have it.
            if offset < 0 || length <= 0 || access & !MAP_BITS != 0 {
                return Err(GL_INVALID_VALUE);
            }
            let read = access & GL_MAP_READ_BIT != 0;
            let no_read = GL_MAP_INVALIDATE_RANGE_BIT
                | GL_MAP_INVALIDATE_BUFFER_BIT
                | GL_MAP_UNSYNCHRONIZED_BIT;
            if access & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT) == 0
                || (read && access & no_read != 0)
                || (access & GL_MAP_FLUSH_EXPLICIT_BIT != 0 && access & GL_MAP_WRITE_BIT == 0)
            {
                return Err(GL_INVALID_OPERATION);
            }
            let (o, l) = (offset as usize, length as usize);
            self.with_bound_buffer(target, |b| {
                if o.checked_add(l).is_none_or(|end| end > b.data.len()) {
                    return Err(GL_INVALID_VALUE);
                }
                if b.map_pointer.is_some() {
                    return Err(GL_INVALID_OPERATION);
                }
                Ok(Self::map_range(b, o, l, access))
            })
        })();
        r.unwrap_or_else(|e| {
            self.error(e);
            0
        })
    }

    /// glFlushMappedBufferRange: the mapping is the store itself, so flushing is only
    /// checked (offsets are relative to the mapped range).
    pub fn flush_mapped_buffer_range(&mut self, target: GLenum, offset: isize, length: isize) {
        let r = (|| {
            self.buffer_binding(target)?;
            if offset < 0 || length < 0 {
                return Err(GL_INVALID_VALUE);
            }
            self.with_bound_buffer(target, |b| {
                if b.map_pointer.is_none() || b.access_flags & GL_MAP_FLUSH_EXPLICIT_BIT == 0 {
                    return Err(GL_INVALID_OPERATION);
                }
                let end = (offset as usize).checked_add(length as usize);
                if end.is_none_or(|e| e > b.map_length) {
                    return Err(GL_INVALID_VALUE);
                }
                Ok(())
            })
        })();
        self.check(r);
    }

    pub fn unmap_buffer(&mut self, target: GLenum) -> bool {
        let r = self.with_bound_buffer(target, |b| {
            b.map_pointer.ok_or(GL_INVALID_OPERATION)?;
            b.unmap();
            Ok(())
        });
        r.map_err(|e| self.error(e)).is_ok()
    }

    /// glGetBufferParameteriv (table 2.6).
    pub fn get_buffer_parameter(&mut self, target: GLenum, pname: GLenum) -> Option<i64> {
        let r = (|| {
            self.buffer_binding(target)?;
            if !matches!(
                pname,
                GL_BUFFER_SIZE
                    | GL_BUFFER_USAGE
                    | GL_BUFFER_ACCESS
                    | GL_BUFFER_MAPPED
                    | GL_BUFFER_ACCESS_FLAGS
                    | GL_BUFFER_MAP_OFFSET
                    | GL_BUFFER_MAP_LENGTH
            ) {
                return Err(GL_INVALID_ENUM);
            }
            self.with_bound_buffer(target, |b| {
                Ok(match pname {
                    GL_BUFFER_SIZE => b.data.len() as i64,
                    GL_BUFFER_USAGE => b.usage as i64,
                    GL_BUFFER_ACCESS => b.access as i64,
                    GL_BUFFER_ACCESS_FLAGS => b.access_flags as i64,
                    GL_BUFFER_MAP_OFFSET => b.map_offset as i64,
                    GL_BUFFER_MAP_LENGTH => b.map_length as i64,
                    _ => b.map_pointer.is_some() as i64,
                })
            })
        })();
        r.map_err(|e| self.error(e)).ok()
    }

    /// glGetBufferPointerv: BUFFER_MAP_POINTER, null when not mapped.
    pub fn get_buffer_pointer(&mut self, target: GLenum, pname: GLenum) -> Option<usize> {
        let r = (|| {
            self.buffer_binding(target)?;
            if pname != GL_BUFFER_MAP_POINTER {
                return Err(GL_INVALID_ENUM);
            }
            self.with_bound_buffer(target, |b| Ok(b.map_pointer.unwrap_or(0)))
        })();
        r.map_err(|e| self.error(e)).ok()
    }

    // ---- pixel buffer objects (ARB_pixel_buffer_object) ----

    /// The pixel buffer `name`'s store, checked for a pixel command that touches bytes
    /// [offset, offset + n) of it: INVALID_OPERATION while mapped, past the store's end,
    /// or for an offset that is not a multiple of `datum`, the size of one element of
    /// the command's type (1 for the byte-addressed bitmaps).
    fn pixel_buffer(
        &self,
        name: u32,
        offset: usize,
        n: usize,
        datum: usize,
    ) -> Result<Arc<Vec<u8>>, GLenum> {
        let shared = self.shared();
        // A name another context deleted: undefined (spec 2.9); nothing to read.
        let b = shared
            .buffers
            .objects
            .get(&name)
            .ok_or(GL_INVALID_OPERATION)?;
        let fits = offset.checked_add(n).is_some_and(|end| end <= b.data.len());
        if b.map_pointer.is_some() || !fits || !offset.is_multiple_of(datum.max(1)) {
            return Err(GL_INVALID_OPERATION);
        }
        Ok(b.data.clone())
    }

    /// The `n` bytes a pixel command unpacks from `offset` in the pixel unpack buffer;
    /// None when no unpack buffer is bound (the pointer then addresses client memory).
    pub fn unpack_buffer(
        &self,
        offset: usize,
        n: usize,
        datum: usize,
    ) -> Option<Result<BufferImage, GLenum>> {
        let name = self.client.pixel_buffers.unpack;
        (name != 0).then(|| {
            // An empty image reads nothing, wherever the offset points.
            if n == 0 {
                let data = Arc::default();
                return Ok(BufferImage { data, range: 0..0 });
            }
            let data = self.pixel_buffer(name, offset, n, datum)?;
            Ok(BufferImage {
                data,
                range: offset..offset + n,
            })
        })
    }

    /// Whether a pixel pack buffer is bound: pixel commands then pack into it.
    pub fn pixel_pack_bound(&self) -> bool {
        self.client.pixel_buffers.pack != 0
    }

    /// Run `f` on the `n` bytes a pixel command packs at `offset` in the pixel pack
    /// buffer, then store them there. `f` gets the bytes as they are, for the parts a
    /// pack leaves untouched; it is not run for an empty image.
    pub fn pack_buffer(
        &mut self,
        offset: usize,
        n: usize,
        datum: usize,
        f: impl FnOnce(&mut Context, &mut [u8]),
    ) -> Result<(), GLenum> {
        let name = self.client.pixel_buffers.pack;
        if n == 0 {
            return Ok(());
        }
        let data = self.pixel_buffer(name, offset, n, datum)?;
        let mut bytes = data[offset..offset + n].to_vec();
        drop(data);
        f(self, &mut bytes);
        let mut shared = self.shared();
        if let Some(b) = shared.buffers.objects.get_mut(&name)
            && b.data.len() >= offset + n
        {
            Arc::make_mut(&mut b.data)[offset..offset + n].copy_from_slice(&bytes);
        }
        Ok(())
    }
}
