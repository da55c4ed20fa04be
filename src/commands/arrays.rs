//! Vertex arrays (spec 2.8, 2.9.1–2.9.2): the pointer commands, the client-state
//! enables, ArrayElement and the Draw* commands, and the client attribute stack (6.1.16).
//!
//! Drawing from arrays is, per element, the immediate-mode commands the spec names
//! (Color, Normal, …, Vertex last): a draw that executes now reads each enabled array
//! straight into the current values, then calls `Context::vertex`, all inside one
//! command. A display list being defined records the elements fetched into
//! [`Element`]s instead (spec 5.4: array data is dereferenced at compile time).
//! Client memory is read through [`ClientMemory`], which only `ffi` implements; data in
//! buffer objects is bounds-checked on every read.

use std::sync::Arc;

use crate::commands::get::Val;
use crate::context::{Context, Primitive};
use crate::gl::*;
use crate::raster::DrawState;
use crate::state::Current;
use crate::state::MAX_TEXTURE_UNITS;
use crate::state::client::{
    ArrayPointer, ClientAttribs, MAX_CLIENT_ATTRIB_STACK_DEPTH, VertexArrays,
};
use crate::vertex::Sink;
use crate::vertex::clip::ClipVertex;
use crate::vertex::component::{decode, type_size};
use glam::Vec4;

/// The caller's memory that array pointers, index pointers and buffer-data pointers
/// point into. Reading it needs the caller's promise that the bytes are there, so only
/// the C entry points implement this.
pub trait ClientMemory {
    /// Fill `dst` from the caller's bytes at address `addr` (nothing for address 0).
    fn read(&self, addr: usize, dst: &mut [u8]);
    /// Copy `src` to the caller's bytes at address `addr` (nothing for address 0).
    fn write(&self, addr: usize, src: &[u8]);
}

/// GL_MAX_ELEMENTS_VERTICES / GL_MAX_ELEMENTS_INDICES: the recommended maxima of
/// DrawRangeElements (a hint only; larger draws work, split into batches).
pub const MAX_ELEMENTS: i64 = 1 << 16;

/// One array element, converted as the corresponding immediate-mode command would.
#[derive(Clone, Copy, Debug, Default)]
pub struct Element {
    pub color: Option<[f32; 4]>,
    pub secondary_color: Option<[f32; 4]>,
    pub normal: Option<[f32; 3]>,
    pub tex_coord: [Option<[f32; 4]>; MAX_TEXTURE_UNITS],
    pub fog_coord: Option<f32>,
    pub index: Option<f32>,
    pub edge_flag: Option<bool>,
    /// GL_POINT_SIZE_ARRAY_OES's size for this point.
    pub point_size: Option<f32>,
    pub vertex: Option<[f32; 4]>,
}

/// Where an enabled array's bytes come from during one command.
#[derive(Clone)]
enum Data {
    /// Client memory at this address.
    Client(usize),
    /// A buffer object's store, from this byte offset.
    Buffer(Arc<Vec<u8>>, usize),
}

/// The current value an array stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot {
    Color,
    SecondaryColor,
    Normal,
    TexCoord(usize),
    FogCoord,
    Index,
    EdgeFlag,
    PointSize,
    Vertex,
}

/// An enabled array as one draw command reads it.
#[derive(Clone)]
struct Source {
    slot: Slot,
    data: Data,
    size: usize,
    type_: GLenum,
    /// Bytes of one component; whether it is normalised (table 2.9).
    type_size: usize,
    norm: bool,
    /// Bytes of one element and from one element to the next.
    elem: usize,
    stride: usize,
}

/// Unused components: (0, 0, 0, 1), as the immediate-mode commands leave them.
const FILL: [f32; 4] = [0.0, 0.0, 0.0, 1.0];

impl Source {
    /// Element `i`'s components as floats (the unused ones from `FILL`), or None when
    /// its bytes are outside the buffer object.
    #[inline]
    fn fetch(&self, i: u32, mem: &impl ClientMemory) -> Option<[f32; 4]> {
        let mut bytes = [0u8; 32];
        let dst = &mut bytes[..self.elem];
        let at = (i as usize).checked_mul(self.stride)?;
        match &self.data {
            Data::Client(base) => mem.read(base.checked_add(at)?, dst),
            Data::Buffer(store, offset) => {
                let start = offset.checked_add(at)?;
                dst.copy_from_slice(store.get(start..start.checked_add(self.elem)?)?);
            }
        }
        let mut out = FILL;
        for (k, o) in out.iter_mut().enumerate().take(self.size) {
            *o = decode(self.type_, &bytes[k * self.type_size..], self.norm);
        }
        Some(out)
    }

    /// Whether every element up to `max` lies inside the buffer (client memory cannot
    /// be checked: the caller promised it).
    fn holds(&self, max: u32) -> bool {
        match &self.data {
            Data::Client(_) => true,
            Data::Buffer(store, offset) => (max as usize)
                .checked_mul(self.stride)
                .and_then(|a| a.checked_add(*offset))
                .and_then(|a| a.checked_add(self.elem))
                .is_some_and(|end| end <= store.len()),
        }
    }
}

/// The enabled arrays of one draw command: the attributes, then the vertex array,
/// which ArrayElement applies last.
#[derive(Clone, Default)]
struct Sources {
    attribs: Vec<Source>,
    vertex: Option<Source>,
}

impl Sources {
    fn holds(&self, max: u32) -> bool {
        self.attribs
            .iter()
            .chain(&self.vertex)
            .all(|s| s.holds(max))
    }

    /// Element `i` of every enabled array; None when a buffer-object read would leave
    /// its store (checked up front by the draw commands, so only ArrayElement sees it).
    fn fetch(&self, i: u32, mem: &impl ClientMemory) -> Option<Element> {
        let mut e = Element::default();
        for s in &self.attribs {
            let v = s.fetch(i, mem)?;
            match s.slot {
                Slot::Color => e.color = Some(v),
                Slot::SecondaryColor => e.secondary_color = Some(v),
                Slot::Normal => e.normal = Some([v[0], v[1], v[2]]),
                Slot::TexCoord(u) => e.tex_coord[u] = Some(v),
                Slot::FogCoord => e.fog_coord = Some(v[0]),
                Slot::Index => e.index = Some(v[0]),
                Slot::EdgeFlag => e.edge_flag = Some(v[0] != 0.0),
                Slot::PointSize => e.point_size = Some(v[0]),
                Slot::Vertex => e.vertex = Some(v),
            }
        }
        if let Some(s) = &self.vertex {
            e.vertex = Some(s.fetch(i, mem)?);
        }
        Some(e)
    }

    /// The streaming form of `fetch` for a draw that executes now: the attributes go
    /// straight into the current values; returns the vertex, if the array is enabled.
    #[inline]
    fn apply(&self, i: u32, cur: &mut Current, mem: &impl ClientMemory) -> Option<[f32; 4]> {
        for s in &self.attribs {
            let Some(v) = s.fetch(i, mem) else {
                continue;
            };
            match s.slot {
                Slot::Color => cur.color = v,
                Slot::SecondaryColor => cur.secondary_color = v,
                Slot::Normal => cur.normal = [v[0], v[1], v[2]],
                Slot::TexCoord(u) => cur.tex_coord[u] = v,
                Slot::FogCoord => cur.fog_coord = v[0],
                Slot::Index => cur.index = v[0],
                Slot::EdgeFlag => cur.edge_flag = v[0] != 0.0,
                // Read per point by `draw_sized_points`; no current value.
                Slot::PointSize | Slot::Vertex => {}
            }
        }
        self.vertex.as_ref().and_then(|s| s.fetch(i, mem))
    }
}

/// Table 2.4: the sizes and types each array accepts.
fn check_format(
    sizes: &[i32],
    types: &[GLenum],
    size: i32,
    type_: GLenum,
    stride: i32,
) -> Result<(), GLenum> {
    if !sizes.contains(&size) {
        return Err(GL_INVALID_VALUE);
    }
    if !types.contains(&type_) {
        return Err(GL_INVALID_ENUM);
    }
    if stride < 0 {
        return Err(GL_INVALID_VALUE);
    }
    Ok(())
}

const POS_TYPES: &[GLenum] = &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE];
const NORMAL_TYPES: &[GLenum] = &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE];
const COLOR_TYPES: &[GLenum] = &[
    GL_BYTE,
    GL_UNSIGNED_BYTE,
    GL_SHORT,
    GL_UNSIGNED_SHORT,
    GL_INT,
    GL_UNSIGNED_INT,
    GL_FLOAT,
    GL_DOUBLE,
];
const INDEX_TYPES: &[GLenum] = &[GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE];
const FOG_TYPES: &[GLenum] = &[GL_FLOAT, GL_DOUBLE];

/// Which array a pointer command sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Array {
    Vertex,
    Normal,
    Color,
    SecondaryColor,
    Index,
    FogCoord,
    /// Of the client active texture unit.
    TexCoord,
    EdgeFlag,
    /// GL_POINT_SIZE_ARRAY_OES (glPointSizePointerOES, OpenGL ES contexts).
    PointSize,
}

/// Index types of DrawElements, with their sizes.
fn index_size(type_: GLenum) -> Option<usize> {
    match type_ {
        GL_UNSIGNED_BYTE => Some(1),
        GL_UNSIGNED_SHORT => Some(2),
        GL_UNSIGNED_INT => Some(4),
        _ => None,
    }
}

/// The indices of `bytes` (native byte order).
fn decode_indices(type_: GLenum, bytes: &[u8]) -> Vec<u32> {
    match type_ {
        GL_UNSIGNED_BYTE => bytes.iter().map(|&b| b as u32).collect(),
        GL_UNSIGNED_SHORT => bytes
            .chunks_exact(2)
            .map(|c| u16::from_ne_bytes([c[0], c[1]]) as u32)
            .collect(),
        _ => bytes
            .chunks_exact(4)
            .map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]]))
            .collect(),
    }
}

/// The elements a draw command visits.
#[derive(Clone, Copy)]
enum Range<'a> {
    /// first .. first + count
    Sequential(u32, u32),
    Indexed(&'a [u32]),
}

impl Range<'_> {
    fn len(&self) -> usize {
        match self {
            Range::Sequential(_, n) => *n as usize,
            Range::Indexed(ix) => ix.len(),
        }
    }
    fn max(&self) -> Option<u32> {
        match self {
            Range::Sequential(_, 0) => None,
            Range::Sequential(f, n) => Some(f + (n - 1)),
            Range::Indexed(ix) => ix.iter().copied().max(),
        }
    }
    fn get(&self, k: usize) -> u32 {
        match self {
            Range::Sequential(f, _) => f + k as u32,
            Range::Indexed(ix) => ix[k],
        }
    }
}

/// The post-transform vertex cache of one DrawElements: element i in slot i mod size.
struct VertexCache {
    slots: Vec<Option<(u32, ClipVertex)>>,
    mask: usize,
}

impl VertexCache {
    /// Room for the vertices a mesh's neighbouring rows share, and no more slots than
    /// the draw has elements (each slot is cleared up front).
    fn new(elements: usize) -> VertexCache {
        let size = elements.next_power_of_two().clamp(16, 4096);
        VertexCache {
            slots: vec![None; size],
            mask: size - 1,
        }
    }

    fn get(&self, i: u32) -> Option<&ClipVertex> {
        match &self.slots[i as usize & self.mask] {
            Some((j, v)) if *j == i => Some(v),
            _ => None,
        }
    }

    fn put(&mut self, i: u32, v: ClipVertex) {
        self.slots[i as usize & self.mask] = Some((i, v));
    }
}

/// One interleaved format of table 2.5: (texture coordinate size, colour size and
/// type, normal, vertex size), in that order in memory.
struct Interleaved {
    st: i32,
    color: Option<(i32, GLenum)>,
    normal: bool,
    sv: i32,
}

fn interleaved(format: GLenum) -> Option<Interleaved> {
    let f = |st, color, normal, sv| {
        Some(Interleaved {
            st,
            color,
            normal,
            sv,
        })
    };
    let ub = Some((4, GL_UNSIGNED_BYTE));
    match format {
        GL_V2F => f(0, None, false, 2),
        GL_V3F => f(0, None, false, 3),
        GL_C4UB_V2F => f(0, ub, false, 2),
        GL_C4UB_V3F => f(0, ub, false, 3),
        GL_C3F_V3F => f(0, Some((3, GL_FLOAT)), false, 3),
        GL_N3F_V3F => f(0, None, true, 3),
        GL_C4F_N3F_V3F => f(0, Some((4, GL_FLOAT)), true, 3),
        GL_T2F_V3F => f(2, None, false, 3),
        GL_T4F_V4F => f(4, None, false, 4),
        GL_T2F_C4UB_V3F => f(2, ub, false, 3),
        GL_T2F_C3F_V3F => f(2, Some((3, GL_FLOAT)), false, 3),
        GL_T2F_N3F_V3F => f(2, None, true, 3),
        GL_T2F_C4F_N3F_V3F => f(2, Some((4, GL_FLOAT)), true, 3),
        GL_T4F_C4F_N3F_V4F => f(4, Some((4, GL_FLOAT)), true, 4),
        _ => None,
    }
}

impl Context {
    /// Client commands are not allowed between Begin and End (spec 2.6.3: "an error
    /// may or may not be generated"; softgl generates INVALID_OPERATION).
    fn client_outside_begin(&mut self) -> bool {
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return false;
        }
        true
    }

    /// gl*Pointer (spec 2.8): the array takes the layout and, per 2.9.1, the current
    /// ARRAY_BUFFER binding, which makes `pointer` an offset into that buffer.
    pub fn array_pointer(
        &mut self,
        which: Array,
        size: i32,
        type_: GLenum,
        stride: i32,
        pointer: usize,
    ) {
        // Inside Begin/End INVALID_OPERATION wins over a bad format, as in Mesa (the spec
        // leaves which of two errors is recorded open).
        if !self.client_outside_begin() {
            return;
        }
        // OpenGL ES takes 16.16 fixed point for positions, normals, colours, texture
        // coordinates and point sizes (ES 1.1 table 2.4); GL 1.5 has no such type.
        let fixed = self.es1 && type_ == GL_FIXED;
        // OES_byte_coordinates: GL_BYTE positions and texture coordinates in ES.
        let byte = self.es1 && type_ == GL_BYTE;
        let r = match which {
            _ if byte && matches!(which, Array::Vertex | Array::TexCoord) => {
                check_format(&[2, 3, 4], &[GL_BYTE], size, type_, stride)
            }
            _ if fixed && which == Array::Vertex => {
                check_format(&[2, 3, 4], &[GL_FIXED], size, type_, stride)
            }
            _ if fixed && which == Array::Normal => {
                check_format(&[3], &[GL_FIXED], size, type_, stride)
            }
            _ if fixed && which == Array::Color => {
                check_format(&[4], &[GL_FIXED], size, type_, stride)
            }
            _ if fixed && which == Array::TexCoord => {
                check_format(&[2, 3, 4], &[GL_FIXED], size, type_, stride)
            }
            Array::PointSize => check_format(&[1], &[GL_FIXED, GL_FLOAT], size, type_, stride),
            Array::Vertex => check_format(&[2, 3, 4], POS_TYPES, size, type_, stride),
            Array::Normal => check_format(&[3], NORMAL_TYPES, size, type_, stride),
            Array::Color => check_format(&[3, 4], COLOR_TYPES, size, type_, stride),
            Array::SecondaryColor => check_format(&[3], COLOR_TYPES, size, type_, stride),
            Array::Index => check_format(&[1], INDEX_TYPES, size, type_, stride),
            Array::FogCoord => check_format(&[1], FOG_TYPES, size, type_, stride),
            Array::TexCoord => check_format(&[1, 2, 3, 4], POS_TYPES, size, type_, stride),
            Array::EdgeFlag => check_format(&[1], &[GL_UNSIGNED_BYTE], size, type_, stride),
        };
        if let Err(e) = r {
            return self.error(e);
        }
        let a = &mut self.client.arrays;
        let buffer = a.array_buffer;
        let p = match which {
            Array::Vertex => &mut a.vertex,
            Array::Normal => &mut a.normal,
            Array::Color => &mut a.color,
            Array::SecondaryColor => &mut a.secondary_color,
            Array::Index => &mut a.index,
            Array::FogCoord => &mut a.fog_coord,
            Array::TexCoord => &mut a.tex_coord[a.client_active_texture],
            Array::EdgeFlag => &mut a.edge_flag,
            Array::PointSize => &mut a.point_size,
        };
        *p = ArrayPointer {
            enabled: p.enabled,
            size,
            type_,
            stride,
            pointer,
            buffer,
        };
    }

    /// glEnableClientState / glDisableClientState.
    pub fn client_state(&mut self, cap: GLenum, on: bool) {
        if self.client.arrays.by_cap(cap).is_none() || (cap == GL_POINT_SIZE_ARRAY_OES && !self.es1)
        {
            return self.error(GL_INVALID_ENUM);
        }
        if !self.client_outside_begin() {
            return;
        }
        if let Some(p) = self.client.arrays.by_cap(cap) {
            p.enabled = on;
        }
    }

    /// The enable of a client array for glIsEnabled; None for another capability.
    pub fn client_array_enabled(&self, cap: GLenum) -> Option<bool> {
        if cap == GL_POINT_SIZE_ARRAY_OES && !self.es1 {
            return None;
        }
        self.client.arrays.get(cap).map(|p| p.enabled)
    }

    /// glClientActiveTexture (also the ARB name).
    pub fn client_active_texture(&mut self, texture: GLenum) {
        let unit = texture.wrapping_sub(GL_TEXTURE0) as usize;
        if unit >= MAX_TEXTURE_UNITS {
            return self.error(GL_INVALID_ENUM);
        }
        if self.client_outside_begin() {
            self.client.arrays.client_active_texture = unit;
        }
    }

    /// glInterleavedArrays: table 2.5's layout through the pointer commands.
    pub fn interleaved_arrays(&mut self, format: GLenum, stride: i32, pointer: usize) {
        let Some(l) = interleaved(format) else {
            return self.error(GL_INVALID_ENUM);
        };
        if stride < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if !self.client_outside_begin() {
            return;
        }
        const F: usize = 4;
        // c: four unsigned bytes rounded up to a multiple of a float.
        let c_size = |(n, t): (i32, GLenum)| {
            if t == GL_UNSIGNED_BYTE {
                F
            } else {
                n as usize * F
            }
        };
        let pc = l.st as usize * F;
        let pn = pc + l.color.map_or(0, c_size);
        let pv = pn + if l.normal { 3 * F } else { 0 };
        let s = pv + l.sv as usize * F;
        let str_ = if stride == 0 { s as i32 } else { stride };
        for cap in [
            GL_EDGE_FLAG_ARRAY,
            GL_INDEX_ARRAY,
            GL_SECONDARY_COLOR_ARRAY,
            GL_FOG_COORD_ARRAY,
        ] {
            self.client_state(cap, false);
        }
        self.client_state(GL_TEXTURE_COORD_ARRAY, l.st > 0);
        if l.st > 0 {
            self.array_pointer(Array::TexCoord, l.st, GL_FLOAT, str_, pointer);
        }
        self.client_state(GL_COLOR_ARRAY, l.color.is_some());
        if let Some((sc, tc)) = l.color {
            self.array_pointer(Array::Color, sc, tc, str_, pointer.wrapping_add(pc));
        }
        self.client_state(GL_NORMAL_ARRAY, l.normal);
        if l.normal {
            self.array_pointer(Array::Normal, 3, GL_FLOAT, str_, pointer.wrapping_add(pn));
        }
        self.client_state(GL_VERTEX_ARRAY, true);
        self.array_pointer(
            Array::Vertex,
            l.sv,
            GL_FLOAT,
            str_,
            pointer.wrapping_add(pv),
        );
    }

    /// glGetPointerv for the arrays; None (INVALID_ENUM recorded) for another pname.
    pub fn get_array_pointer(&mut self, pname: GLenum) -> Option<usize> {
        let a = &self.client.arrays;
        let p = match pname {
            GL_VERTEX_ARRAY_POINTER => &a.vertex,
            GL_NORMAL_ARRAY_POINTER => &a.normal,
            GL_COLOR_ARRAY_POINTER => &a.color,
            GL_SECONDARY_COLOR_ARRAY_POINTER => &a.secondary_color,
            GL_INDEX_ARRAY_POINTER => &a.index,
            GL_FOG_COORD_ARRAY_POINTER => &a.fog_coord,
            GL_TEXTURE_COORD_ARRAY_POINTER => &a.tex_coord[a.client_active_texture],
            GL_EDGE_FLAG_ARRAY_POINTER => &a.edge_flag,
            GL_POINT_SIZE_ARRAY_POINTER_OES if self.es1 => &a.point_size,
            _ => {
                // The selection and feedback buffers are pointers of glGetPointerv too.
                if let Some(p) = self.select_feedback_pointer(pname) {
                    return Some(p);
                }
                self.error(GL_INVALID_ENUM);
                return None;
            }
        };
        Some(p.pointer)
    }

    // ---- drawing ----

    /// The enabled arrays as this command reads them; INVALID_OPERATION when one is in
    /// a mapped buffer (spec 2.9.1). An array whose buffer another context deleted, or
    /// a client array with a null pointer, has no data: its reads fail (nothing drawn).
    fn sources(&self) -> Result<Sources, GLenum> {
        let a = &self.client.arrays;
        let shared = self.shared();
        let source = |slot: Slot, p: &ArrayPointer| -> Result<Option<Source>, GLenum> {
            if !p.enabled {
                return Ok(None);
            }
            let size = p.size as usize;
            let type_size = type_size(p.type_).unwrap_or(4);
            let elem = size * type_size;
            let stride = if p.stride == 0 {
                elem
            } else {
                p.stride as usize
            };
            let none = || Data::Buffer(Arc::new(Vec::new()), 0);
            let data = if p.buffer == 0 {
                if p.pointer == 0 {
                    none()
                } else {
                    Data::Client(p.pointer)
                }
            } else {
                match shared.buffers.objects.get(&p.buffer) {
                    Some(b) if b.map_pointer.is_some() => return Err(GL_INVALID_OPERATION),
                    Some(b) => Data::Buffer(b.data.clone(), p.pointer),
                    None => none(),
                }
            };
            // Colours and normals are normalised (table 2.9); the rest converted as is.
            let norm = matches!(slot, Slot::Color | Slot::SecondaryColor | Slot::Normal);
            Ok(Some(Source {
                slot,
                data,
                size,
                type_: p.type_,
                type_size,
                norm,
                elem,
                stride,
            }))
        };
        let mut attribs = Vec::new();
        let arrays = [
            (Slot::EdgeFlag, &a.edge_flag),
            (Slot::Color, &a.color),
            (Slot::SecondaryColor, &a.secondary_color),
            (Slot::Index, &a.index),
            (Slot::Normal, &a.normal),
            (Slot::FogCoord, &a.fog_coord),
            (Slot::PointSize, &a.point_size),
        ];
        for (slot, p) in arrays.into_iter().chain(
            a.tex_coord
                .iter()
                .enumerate()
                .map(|(u, p)| (Slot::TexCoord(u), p)),
        ) {
            attribs.extend(source(slot, p)?);
        }
        Ok(Sources {
            attribs,
            vertex: source(Slot::Vertex, &a.vertex)?,
        })
    }

    /// Apply one element: the attribute commands, then Vertex (spec 2.8, ArrayElement).
    pub fn apply_element(&mut self, e: &Element) {
        let cur = &mut self.state.current;
        if let Some(v) = e.edge_flag {
            cur.edge_flag = v;
        }
        for (u, t) in e.tex_coord.iter().enumerate() {
            if let Some(t) = t {
                cur.tex_coord[u] = *t;
            }
        }
        if let Some(v) = e.color {
            cur.color = v;
            self.state.lighting.track_color(v);
        }
        if let Some(v) = e.secondary_color {
            cur.secondary_color = v;
        }
        if let Some(v) = e.index {
            cur.index = v;
        }
        if let Some(v) = e.normal {
            cur.normal = v;
        }
        if let Some(v) = e.fog_coord {
            cur.fog_coord = v;
        }
        if let Some(v) = e.vertex {
            self.vertex(v[0], v[1], v[2], v[3]);
        }
    }

    /// glArrayElement; allowed inside and outside Begin/End.
    pub fn array_element(&mut self, i: i32, mem: &impl ClientMemory) {
        if i < 0 {
            // Undefined; the spec recommends INVALID_VALUE.
            return self.record(|c| c.error(GL_INVALID_VALUE));
        }
        let src = match self.sources() {
            Ok(s) => s,
            Err(e) => return self.record(move |c| c.error(e)),
        };
        // An element outside its buffer object is skipped, as Mesa skips draws whose
        // data leave the buffer.
        if let Some(e) = src.fetch(i as u32, mem) {
            self.record(move |c| c.apply_element(&e));
        }
    }

    /// The shared part of the Draw* commands once their arguments are valid: Begin,
    /// ArrayElement per element, End (spec 2.8). The current values of the enabled
    /// arrays are indeterminate afterwards; softgl keeps them as before, as Mesa does.
    fn draw_range(&mut self, mode: GLenum, range: Range<'_>, mem: &impl ClientMemory) {
        self.indexed_draw = matches!(range, Range::Indexed(_));
        self.draw_range_in(mode, range, mem);
        self.indexed_draw = false;
    }

    fn draw_range_in(&mut self, mode: GLenum, range: Range<'_>, mem: &impl ClientMemory) {
        let src = match self.sources() {
            Ok(s) => s,
            Err(e) => return self.record(move |c| c.error(e)),
        };
        let Some(max) = range.max() else {
            return;
        };
        if !src.holds(max) {
            // Data beyond a buffer object's store: nothing is drawn (Mesa skips such
            // draws too), and nothing outside the store is read.
            return;
        }
        let sized = mode == GL_POINTS && src.attribs.iter().any(|s| s.slot == Slot::PointSize);
        if self.compiling() || sized {
            let mut elems: Vec<Element> = Vec::new();
            if elems.try_reserve_exact(range.len()).is_err() {
                return self.error(GL_OUT_OF_MEMORY);
            }
            elems.extend((0..range.len()).filter_map(|k| src.fetch(range.get(k), mem)));
            if !self.compiling() {
                return self.draw_elements_fetched(mode, &elems);
            }
            let elems: Arc<[Element]> = elems.into();
            return self.record(move |c| c.draw_elements_fetched(mode, &elems));
        }
        let saved = self.state.current.clone();
        self.begin(mode);
        if self.begin.is_none() {
            return;
        }
        // An array colour is a glColor: GL_COLOR_MATERIAL follows it (decided once, not
        // per vertex).
        let track = self.state.lighting.color_material;
        // DrawElements names most vertices several times (a mesh's vertex is in about
        // six triangles). The vertex stage's result depends only on the element, the
        // rest of its input being constant during the draw, so each is processed once
        // and reused while it stays in a small cache. Not with COLOR_MATERIAL: each
        // element's colour must reach the material in order.
        if let Range::Indexed(ix) = &range
            && !track
            && src.vertex.is_some()
        {
            if mode == GL_TRIANGLES {
                self.indexed_triangles(ix, &src, mem);
                self.end();
                self.state.current = saved;
                return;
            }
            let mut cache = VertexCache::new(ix.len());
            for &i in ix.iter() {
                if let Some(v) = cache.get(i) {
                    self.push_vertex(*v);
                    continue;
                }
                if let Some(v) = src.apply(i, &mut self.state.current, mem)
                    && let Some(p) = self.vertex_processed(Vec4::from_array(v))
                {
                    cache.put(i, p);
                }
            }
            self.end();
            self.state.current = saved;
            return;
        }
        for k in 0..range.len() {
            let v = src.apply(range.get(k), &mut self.state.current, mem);
            if track {
                let c = self.state.current.color;
                self.state.lighting.track_color(c);
            }
            if let Some(v) = v {
                self.vertex(v[0], v[1], v[2], v[3]);
            }
        }
        self.end();
        self.state.current = saved;
    }

    /// DrawElements of separate triangles inside its Begin: each triangle goes to
    /// assembly straight from the vertex cache (what `Sink::assemble` does for
    /// GL_TRIANGLES, without gathering the vertices first). `src` holds every index
    /// (checked by `draw_range`), so each element has its vertex.
    fn indexed_triangles(&mut self, ix: &[u32], src: &Sources, mem: &impl ClientMemory) {
        let Some(prim) = self.begin.take() else {
            return;
        };
        let ds = self.draw_state();
        self.assemble_indexed_triangles(&prim, &ds, ix, src, mem);
        self.begin = Some(prim);
    }

    fn assemble_indexed_triangles(
        &mut self,
        prim: &Primitive,
        ds: &Arc<DrawState>,
        ix: &[u32],
        src: &Sources,
        mem: &impl ClientMemory,
    ) {
        let mut sink = Sink {
            vp: &prim.program,
            raster: self.render.output(&mut self.raster, GL_TRIANGLES),
            fb: &mut self.fb,
            state: ds,
            in_list: self.lists.depth > 0,
            indexed: true,
            rect: false,
            pre: Vec::new(),
        };
        // A Begin starts the line stipple again (spec 3.4.2), as `assemble` does.
        sink.raster.reset_line_stipple();
        let mut cache = VertexCache::new(ix.len());
        let state = &mut self.state;
        let mut process = |i: u32, cache: &mut VertexCache| {
            if cache.get(i).is_none()
                && let Some(v) = src.apply(i, &mut state.current, mem)
            {
                cache.put(i, prim.program.vertex(state, Vec4::from_array(v)));
            }
        };
        for t in ix.chunks_exact(3) {
            let t = [t[0], t[1], t[2]];
            let slots = t.map(|i| i as usize & cache.mask);
            if slots[0] != slots[1] && slots[0] != slots[2] && slots[1] != slots[2] {
                t.iter().for_each(|&i| process(i, &mut cache));
                if let [Some(a), Some(b), Some(c)] = t.map(|i| cache.get(i)) {
                    sink.triangle(a, b, c, c);
                }
            } else {
                // Two of its elements share a slot: keep copies.
                let v = t.map(|i| {
                    process(i, &mut cache);
                    cache.get(i).copied()
                });
                if let [Some(a), Some(b), Some(c)] = &v {
                    sink.triangle(a, b, c, c);
                }
            }
        }
    }

    /// A compiled Draw* command: its fetched elements between Begin and End.
    pub fn draw_elements_fetched(&mut self, mode: GLenum, elems: &[Element]) {
        if self.begin.is_some() {
            return self.error(GL_INVALID_OPERATION);
        }
        if mode == GL_POINTS && elems.iter().any(|e| e.point_size.is_some()) {
            return self.draw_sized_points(elems);
        }
        let saved = self.state.current.clone();
        self.begin(mode);
        if self.begin.is_none() {
            return;
        }
        for e in elems {
            self.apply_element(e);
        }
        self.end();
        self.state.current = saved;
    }

    /// Points with GL_POINT_SIZE_ARRAY_OES: each is drawn alone at its own size, which
    /// stands for GL_POINT_SIZE (ES 1.1 section 3.3: the array's size is then
    /// attenuated and clamped as the point size is). A size that is not positive
    /// draws the smallest point.
    fn draw_sized_points(&mut self, elems: &[Element]) {
        let saved = (self.state.current.clone(), self.state.points.size);
        for e in elems {
            if let Some(s) = e.point_size {
                let s = if s > 0.0 { s } else { f32::MIN_POSITIVE };
                self.point_size(s);
            }
            self.begin(GL_POINTS);
            if self.begin.is_none() {
                break;
            }
            self.apply_element(e);
            self.end();
        }
        self.state.current = saved.0;
        self.point_size(saved.1);
    }

    /// The checks every Draw* command makes first: count, mode (in Mesa's order when
    /// both are bad), Begin/End.
    fn draw_check(&self, mode: GLenum, count: i32) -> Result<(), GLenum> {
        if count < 0 {
            return Err(GL_INVALID_VALUE);
        }
        if mode > GL_POLYGON {
            return Err(GL_INVALID_ENUM);
        }
        if self.begin.is_some() {
            return Err(GL_INVALID_OPERATION);
        }
        Ok(())
    }

    pub fn draw_arrays(&mut self, mode: GLenum, first: i32, count: i32, mem: &impl ClientMemory) {
        // first < 0 is undefined; the spec recommends INVALID_VALUE.
        let r = self
            .draw_check(mode, count)
            .and((first >= 0).then_some(()).ok_or(GL_INVALID_VALUE));
        if let Err(e) = r {
            return self.record(move |c| c.error(e));
        }
        if (first as u32).checked_add(count as u32).is_none() {
            return;
        }
        self.draw_range(mode, Range::Sequential(first as u32, count as u32), mem);
    }

    /// The indices of DrawElements: from the ELEMENT_ARRAY_BUFFER when one is bound
    /// (`indices` is then an offset), else from client memory. Ok(None): nothing to
    /// draw (the indices leave the buffer, or the pointer is null).
    fn read_indices(
        &self,
        count: usize,
        type_: GLenum,
        indices: usize,
        mem: &impl ClientMemory,
    ) -> Result<Option<Vec<u32>>, GLenum> {
        let size = index_size(type_).ok_or(GL_INVALID_ENUM)?;
        let bytes_n = count.checked_mul(size).ok_or(GL_OUT_OF_MEMORY)?;
        let binding = self.client.arrays.element_array_buffer;
        if binding != 0 {
            let shared = self.shared();
            let Some(b) = shared.buffers.objects.get(&binding) else {
                return Ok(None);
            };
            if b.map_pointer.is_some() {
                return Err(GL_INVALID_OPERATION);
            }
            let Some(bytes) = indices
                .checked_add(bytes_n)
                .and_then(|end| b.data.get(indices..end))
            else {
                return Ok(None);
            };
            return Ok(Some(decode_indices(type_, bytes)));
        }
        if indices == 0 {
            return Ok(None);
        }
        let mut bytes = Vec::new();
        bytes
            .try_reserve_exact(bytes_n)
            .map_err(|_| GL_OUT_OF_MEMORY)?;
        bytes.resize(bytes_n, 0);
        mem.read(indices, &mut bytes);
        Ok(Some(decode_indices(type_, &bytes)))
    }

    pub fn draw_elements(
        &mut self,
        mode: GLenum,
        count: i32,
        type_: GLenum,
        indices: usize,
        mem: &impl ClientMemory,
    ) {
        let r = self.draw_check(mode, count).and_then(|()| {
            index_size(type_).ok_or(GL_INVALID_ENUM)?;
            self.read_indices(count as usize, type_, indices, mem)
        });
        match r {
            Err(e) => self.record(move |c| c.error(e)),
            Ok(None) => {}
            Ok(Some(ix)) => self.draw_range(mode, Range::Indexed(&ix), mem),
        }
    }

    /// glDrawRangeElements; `range` is [start, end].
    pub fn draw_range_elements(
        &mut self,
        mode: GLenum,
        range: [u32; 2],
        count: i32,
        type_: GLenum,
        indices: usize,
        mem: &impl ClientMemory,
    ) {
        if range[1] < range[0] {
            return self.record(|c| c.error(GL_INVALID_VALUE));
        }
        // Indices outside [start, end] are the caller's error, which the spec lets
        // implementations not check; they are drawn like DrawElements'.
        self.draw_elements(mode, count, type_, indices, mem);
    }

    pub fn multi_draw_arrays(
        &mut self,
        mode: GLenum,
        first: &[i32],
        count: &[i32],
        primcount: i32,
        mem: &impl ClientMemory,
    ) {
        if primcount < 0 {
            return self.record(|c| c.error(GL_INVALID_VALUE));
        }
        if let Err(e) = self.draw_check(mode, 0) {
            return self.record(move |c| c.error(e));
        }
        if count.iter().any(|&n| n < 0) {
            return self.record(|c| c.error(GL_INVALID_VALUE));
        }
        for (&f, &n) in first.iter().zip(count) {
            if n > 0 {
                self.draw_arrays(mode, f, n, mem);
            }
        }
    }

    pub fn multi_draw_elements(
        &mut self,
        mode: GLenum,
        count: &[i32],
        type_: GLenum,
        indices: &[usize],
        primcount: i32,
        mem: &impl ClientMemory,
    ) {
        if primcount < 0 {
            return self.record(|c| c.error(GL_INVALID_VALUE));
        }
        let r = self.draw_check(mode, 0).and_then(|()| {
            index_size(type_).ok_or(GL_INVALID_ENUM)?;
            if count.iter().any(|&n| n < 0) {
                return Err(GL_INVALID_VALUE);
            }
            Ok(())
        });
        if let Err(e) = r {
            return self.record(move |c| c.error(e));
        }
        for (&n, &ix) in count.iter().zip(indices) {
            if n > 0 {
                self.draw_elements(mode, n, type_, ix, mem);
            }
        }
    }

    // ---- the client attribute stack (spec 6.1.16) ----

    pub fn push_client_attrib(&mut self, mask: GLbitfield) {
        if !self.client_outside_begin() {
            return;
        }
        if self.client.stack.len() >= MAX_CLIENT_ATTRIB_STACK_DEPTH {
            return self.error(GL_STACK_OVERFLOW);
        }
        let entry = ClientAttribs {
            arrays: (mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0).then(|| self.client.arrays.clone()),
            pixel_store: (mask & GL_CLIENT_PIXEL_STORE_BIT != 0).then_some((
                self.state.pack,
                self.state.unpack,
                self.client.pixel_buffers,
            )),
        };
        self.client.stack.push(entry);
    }

    pub fn pop_client_attrib(&mut self) {
        if !self.client_outside_begin() {
            return;
        }
        let Some(entry) = self.client.stack.pop() else {
            return self.error(GL_STACK_UNDERFLOW);
        };
        if let Some(a) = entry.arrays {
            self.client.arrays = a;
        }
        if let Some((pack, unpack, buffers)) = entry.pixel_store {
            self.state.pack = pack;
            self.state.unpack = unpack;
            self.client.pixel_buffers = buffers;
        }
    }

    // ---- queries (tables 6.6–6.8, client parts) ----

    pub(crate) fn get_arrays(&self, pname: GLenum) -> Option<Vec<Val>> {
        use Val::*;
        let a: &VertexArrays = &self.client.arrays;
        let t = &a.tex_coord[a.client_active_texture];
        let one = |v: Val| Some(vec![v]);
        match pname {
            GL_VERTEX_ARRAY_SIZE => one(I(a.vertex.size as i64)),
            GL_VERTEX_ARRAY_TYPE => one(E(a.vertex.type_)),
            GL_VERTEX_ARRAY_STRIDE => one(I(a.vertex.stride as i64)),
            GL_NORMAL_ARRAY_TYPE => one(E(a.normal.type_)),
            GL_NORMAL_ARRAY_STRIDE => one(I(a.normal.stride as i64)),
            GL_COLOR_ARRAY_SIZE => one(I(a.color.size as i64)),
            GL_COLOR_ARRAY_TYPE => one(E(a.color.type_)),
            GL_COLOR_ARRAY_STRIDE => one(I(a.color.stride as i64)),
            GL_SECONDARY_COLOR_ARRAY_SIZE => one(I(a.secondary_color.size as i64)),
            GL_SECONDARY_COLOR_ARRAY_TYPE => one(E(a.secondary_color.type_)),
            GL_SECONDARY_COLOR_ARRAY_STRIDE => one(I(a.secondary_color.stride as i64)),
            GL_INDEX_ARRAY_TYPE => one(E(a.index.type_)),
            GL_INDEX_ARRAY_STRIDE => one(I(a.index.stride as i64)),
            GL_FOG_COORD_ARRAY_TYPE => one(E(a.fog_coord.type_)),
            GL_FOG_COORD_ARRAY_STRIDE => one(I(a.fog_coord.stride as i64)),
            GL_TEXTURE_COORD_ARRAY_SIZE => one(I(t.size as i64)),
            GL_TEXTURE_COORD_ARRAY_TYPE => one(E(t.type_)),
            GL_TEXTURE_COORD_ARRAY_STRIDE => one(I(t.stride as i64)),
            GL_EDGE_FLAG_ARRAY_STRIDE => one(I(a.edge_flag.stride as i64)),
            GL_CLIENT_ACTIVE_TEXTURE => one(E(GL_TEXTURE0 + a.client_active_texture as u32)),
            GL_ARRAY_BUFFER_BINDING => one(I(a.array_buffer as i64)),
            GL_ELEMENT_ARRAY_BUFFER_BINDING => one(I(a.element_array_buffer as i64)),
            GL_PIXEL_PACK_BUFFER_BINDING_ARB => one(I(self.client.pixel_buffers.pack as i64)),
            GL_PIXEL_UNPACK_BUFFER_BINDING_ARB => one(I(self.client.pixel_buffers.unpack as i64)),
            GL_VERTEX_ARRAY_BUFFER_BINDING => one(I(a.vertex.buffer as i64)),
            GL_NORMAL_ARRAY_BUFFER_BINDING => one(I(a.normal.buffer as i64)),
            GL_COLOR_ARRAY_BUFFER_BINDING => one(I(a.color.buffer as i64)),
            GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING => one(I(a.secondary_color.buffer as i64)),
            GL_INDEX_ARRAY_BUFFER_BINDING => one(I(a.index.buffer as i64)),
            GL_FOG_COORD_ARRAY_BUFFER_BINDING => one(I(a.fog_coord.buffer as i64)),
            GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => one(I(t.buffer as i64)),
            GL_EDGE_FLAG_ARRAY_BUFFER_BINDING => one(I(a.edge_flag.buffer as i64)),
            GL_CLIENT_ATTRIB_STACK_DEPTH => one(I(self.client.stack.len() as i64)),
            GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => one(I(MAX_CLIENT_ATTRIB_STACK_DEPTH as i64)),
            GL_MAX_ELEMENTS_VERTICES | GL_MAX_ELEMENTS_INDICES => one(I(MAX_ELEMENTS)),
            GL_POINT_SIZE_ARRAY_TYPE_OES if self.es1 => one(E(a.point_size.type_)),
            GL_POINT_SIZE_ARRAY_STRIDE_OES if self.es1 => one(I(a.point_size.stride as i64)),
            GL_POINT_SIZE_ARRAY_BUFFER_BINDING_OES if self.es1 => {
                one(I(a.point_size.buffer as i64))
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::Visual;

    /// Client memory for tests: a byte vector whose "addresses" are base + offset.
    struct Memory(Vec<u8>);
    const BASE: usize = 0x1000;

    impl ClientMemory for Memory {
        fn read(&self, addr: usize, dst: &mut [u8]) {
            let o = addr - BASE;
            dst.copy_from_slice(&self.0[o..o + dst.len()]);
        }
        fn write(&self, _addr: usize, _src: &[u8]) {}
    }

    fn context() -> Context {
        Context::new(
            Visual {
                depth_bits: 0,
                stencil_bits: 0,
                accum_bits: 0,
                scale: 1,
            },
            None,
        )
    }

    #[test]
    fn array_element_sets_every_current_value() {
        let mut c = context();
        let mut m = Vec::new();
        m.extend_from_slice(&(-32767i16).to_ne_bytes()); // secondary colour, 3 shorts
        m.extend_from_slice(&0i16.to_ne_bytes());
        m.extend_from_slice(&32767i16.to_ne_bytes());
        m.extend_from_slice(&2.5f64.to_ne_bytes()); // fog coordinate, at 6
        m.push(7); // colour index, ubyte, at 14
        m.push(0); // edge flag, at 15
        m.extend_from_slice(&[127u8, 0x81, 0]); // normal, 3 bytes, at 16
        m.extend_from_slice(&[9u8, 0]); // texture unit 1, 2 shorts... at 19 (unaligned)
        m.extend_from_slice(&[0xfe, 0xff]);
        let mem = Memory(m);
        c.array_pointer(Array::SecondaryColor, 3, GL_SHORT, 0, BASE);
        c.array_pointer(Array::FogCoord, 1, GL_DOUBLE, 0, BASE + 6);
        c.array_pointer(Array::Index, 1, GL_UNSIGNED_BYTE, 0, BASE + 14);
        c.array_pointer(Array::EdgeFlag, 1, GL_UNSIGNED_BYTE, 0, BASE + 15);
        c.array_pointer(Array::Normal, 3, GL_BYTE, 0, BASE + 16);
        c.client_active_texture(GL_TEXTURE1);
        c.array_pointer(Array::TexCoord, 2, GL_SHORT, 0, BASE + 19);
        for cap in [
            GL_SECONDARY_COLOR_ARRAY,
            GL_FOG_COORD_ARRAY,
            GL_INDEX_ARRAY,
            GL_EDGE_FLAG_ARRAY,
            GL_NORMAL_ARRAY,
            GL_TEXTURE_COORD_ARRAY,
        ] {
            c.client_state(cap, true);
        }
        assert_eq!(c.error, GL_NO_ERROR);
        c.array_element(0, &mem);
        let cur = &c.state.current;
        let sc = cur.secondary_color;
        assert!(
            (sc[0] + 1.0).abs() < 1e-4 && sc[1].abs() < 1e-4 && sc[2] == 1.0,
            "{sc:?}"
        );
        assert_eq!(sc[3], 1.0);
        assert_eq!(cur.fog_coord, 2.5);
        assert_eq!(cur.index, 7.0);
        assert!(!cur.edge_flag);
        assert_eq!(cur.normal[0], 1.0);
        assert!((cur.normal[1] + 1.0).abs() < 1e-2);
        assert_eq!(cur.tex_coord[1], [9.0, -2.0, 0.0, 1.0]);
        assert_eq!(cur.tex_coord[0], [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(c.error, GL_NO_ERROR);
    }

    #[test]
    fn buffer_reads_are_bounds_checked() {
        let s = Source {
            slot: Slot::Vertex,
            data: Data::Buffer(Arc::new(vec![0; 24]), 4),
            size: 2,
            type_: GL_FLOAT,
            type_size: 4,
            norm: false,
            elem: 8,
            stride: 12,
        };
        let mem = Memory(Vec::new());
        assert!(s.holds(1)); // bytes 16..24
        assert!(!s.holds(2));
        assert!(!s.holds(u32::MAX));
        assert!(s.fetch(1, &mem).is_some());
        assert!(s.fetch(2, &mem).is_none());
        assert!(s.fetch(u32::MAX, &mem).is_none());
    }

    #[test]
    fn indices_decode_in_native_order() {
        let b = 0x0102u16.to_ne_bytes();
        assert_eq!(decode_indices(GL_UNSIGNED_SHORT, &b), vec![0x0102]);
        assert_eq!(
            decode_indices(GL_UNSIGNED_BYTE, &b),
            vec![b[0] as u32, b[1] as u32]
        );
        let w = 0xdeadbeefu32.to_ne_bytes();
        assert_eq!(decode_indices(GL_UNSIGNED_INT, &w), vec![0xdeadbeef]);
    }
}
