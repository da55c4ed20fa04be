//! Buffer objects (spec 2.9): names, binding to ARRAY_BUFFER / ELEMENT_ARRAY_BUFFER,
//! data stores, mapping, and their parameters (table 2.6). The objects live in the
//! share group (appendix D); the bindings are client state of each context.

use std::collections::{BTreeMap, BTreeSet};
use std::sync::Arc;

use super::arrays::ClientMemory;
use crate::context::Context;
use crate::gl::*;

/// One buffer object (table 2.6).
#[derive(Clone, Debug)]
pub struct BufferObject {
    /// The data store. Drawing clones the `Arc` for the length of one command; a
    /// write while such a clone lives copies the store first.
    pub data: Arc<Vec<u8>>,
    pub usage: GLenum,
    pub access: GLenum,
    /// BUFFER_MAP_POINTER while mapped: the address of `data`'s bytes, which stay put
    /// until UnmapBuffer since nothing writes the store of a mapped buffer.
    pub map_pointer: Option<usize>,
}

impl Default for BufferObject {
    fn default() -> Self {
        BufferObject {
            data: Arc::new(Vec::new()),
            usage: GL_STATIC_DRAW,
            access: GL_READ_WRITE,
            map_pointer: None,
        }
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
    /// The name bound to a buffer target; INVALID_ENUM for another target.
    fn buffer_binding(&self, target: GLenum) -> Result<u32, GLenum> {
        let a = &self.client.arrays;
        match target {
            GL_ARRAY_BUFFER => Ok(a.array_buffer),
            GL_ELEMENT_ARRAY_BUFFER => Ok(a.element_array_buffer),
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
        if !self.outside_begin() {
            return None;
        }
        let mut names = Vec::new();
        if n as usize > MAX_GEN_NAMES || names.try_reserve_exact(n as usize).is_err() {
            self.error(GL_OUT_OF_MEMORY);
            return None;
        }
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
        if !self.outside_begin() {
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
        for &name in names.iter().filter(|&&n| n != 0) {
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
        if !self.outside_begin() {
            return;
        }
        if name != 0 {
            let mut shared = self.shared();
            shared.buffers.reserved.remove(&name);
            shared.buffers.objects.entry(name).or_default();
        }
        let a = &mut self.client.arrays;
        match target {
            GL_ARRAY_BUFFER => a.array_buffer = name,
            _ => a.element_array_buffer = name,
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
                    access: GL_READ_WRITE,
                    map_pointer: None,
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
                // Make the store this object's own, so the address stays with it.
                let p = Arc::make_mut(&mut b.data).as_mut_ptr() as usize;
                b.map_pointer = Some(p);
                b.access = access;
                Ok(p)
            })
        })();
        r.unwrap_or_else(|e| {
            self.error(e);
            0
        })
    }

    pub fn unmap_buffer(&mut self, target: GLenum) -> bool {
        let r = self.with_bound_buffer(target, |b| {
            b.map_pointer.take().ok_or(GL_INVALID_OPERATION)?;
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
                GL_BUFFER_SIZE | GL_BUFFER_USAGE | GL_BUFFER_ACCESS | GL_BUFFER_MAPPED
            ) {
                return Err(GL_INVALID_ENUM);
            }
            self.with_bound_buffer(target, |b| {
                Ok(match pname {
                    GL_BUFFER_SIZE => b.data.len() as i64,
                    GL_BUFFER_USAGE => b.usage as i64,
                    GL_BUFFER_ACCESS => b.access as i64,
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
}
