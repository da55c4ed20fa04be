//! Display lists (spec 5.4).
//!
//! A list is a sequence of recorded commands: each compiled C entry point hands the
//! context a closure that performs the command (`Context::record`), with every pointer
//! argument already dereferenced, so replaying a list is calling its closures in order.
//! Validation happens inside the closure, so a compiled command's error is recorded when
//! the list executes, as the spec says. Lists live in the share group (appendix D).

use std::collections::BTreeMap;
use std::sync::Arc;

use super::buffers::MAX_GEN_NAMES;
use crate::context::Context;
use crate::gl::*;
use crate::state::dirty::Dirty;

/// One compiled command: a closure, a vertex command held as data, or glBegin/glEnd
/// blocks that EndList joined into one draw (see [`join_blocks`]).
#[derive(Clone)]
pub enum ListCmd {
    Call(Arc<dyn Fn(&mut Context) + Send + Sync>),
    Op(VertexOp),
    /// Consecutive blocks `Begin(mode) … End Begin(mode) … End` of one mode of separate
    /// primitives, with nothing but vertex commands in and between them.
    Joined(Arc<[VertexOp]>),
}

/// A command legal between glBegin and glEnd that only sets a current value or sends a
/// vertex, or glBegin/glEnd itself (spec 2.6.3), as a list holds it: as data, so that
/// EndList can see where a list's glBegin/glEnd blocks start and end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VertexOp {
    Begin(GLenum),
    End,
    Vertex([f32; 4]),
    Color([f32; 4]),
    /// glTexCoord: unit 0.
    TexCoord([f32; 4]),
    /// glMultiTexCoord with its target as given (checked when it executes).
    MultiTexCoord(GLenum, [f32; 4]),
    Normal([f32; 3]),
    SecondaryColor([f32; 3]),
    FogCoord(f32),
    Index(f32),
    EdgeFlag(bool),
}

/// The lists of a share group: name → commands. An empty list is still a list (GenLists
/// creates them).
#[derive(Default)]
pub struct ListNames {
    lists: BTreeMap<u32, Arc<[ListCmd]>>,
}

impl ListNames {
    /// The first name of `range` consecutive unused names, or None.
    fn free_range(&self, range: u32) -> Option<u32> {
        let mut start: u32 = 1;
        for &used in self.lists.keys() {
            if used >= start && used - start >= range {
                break;
            }
            start = start.max(used.checked_add(1)?);
        }
        (u32::MAX - start + 1 >= range).then_some(start)
    }
}

/// The list being defined between glNewList and glEndList.
pub struct Compiling {
    pub name: u32,
    pub mode: GLenum,
    pub cmds: Vec<ListCmd>,
}

/// The nesting limit of glCallList (GL_MAX_LIST_NESTING; the spec asks for at least 64).
pub const MAX_LIST_NESTING: u32 = 64;

/// Per-context display-list state besides GL_LIST_BASE (which is in the list attribute
/// group, `state.list_base`).
#[derive(Default)]
pub struct ListState {
    pub compiling: Option<Compiling>,
    /// Lists being executed right now, for the nesting limit.
    pub depth: u32,
}

impl Context {
    /// Perform a command that display lists compile: now, into the list being defined,
    /// or both (COMPILE_AND_EXECUTE).
    pub fn record(&mut self, f: impl Fn(&mut Context) + Send + Sync + 'static) {
        let Some(list) = self.lists.compiling.as_mut() else {
            return f(self);
        };
        let execute = list.mode == GL_COMPILE_AND_EXECUTE;
        let cmd: Arc<dyn Fn(&mut Context) + Send + Sync> = Arc::new(f);
        list.cmds.push(ListCmd::Call(cmd.clone()));
        if execute {
            cmd(self);
        }
    }

    /// [`Context::record`] for a vertex command.
    pub fn record_op(&mut self, op: VertexOp) {
        let Some(list) = self.lists.compiling.as_mut() else {
            return self.vertex_op(op);
        };
        list.cmds.push(ListCmd::Op(op));
        if list.mode == GL_COMPILE_AND_EXECUTE {
            self.vertex_op(op);
        }
    }

    /// Perform a vertex command.
    pub fn vertex_op(&mut self, op: VertexOp) {
        match op {
            VertexOp::Begin(mode) => self.begin(mode),
            VertexOp::End => self.end(),
            VertexOp::Vertex(v) => self.vertex(v[0], v[1], v[2], v[3]),
            VertexOp::Color(c) => self.set_color(c),
            VertexOp::TexCoord(t) => self.state.current.tex_coord[0] = t,
            VertexOp::MultiTexCoord(target, t) => self.multi_tex_coord(target, t),
            VertexOp::Normal(n) => self.state.current.normal = n,
            VertexOp::SecondaryColor(c) => self.set_secondary_color(c),
            VertexOp::FogCoord(f) => self.set_fog_coord(f),
            VertexOp::Index(i) => self.set_index(i),
            VertexOp::EdgeFlag(e) => self.edge_flag(e),
        }
    }

    /// Blocks EndList joined: drawn as one glBegin/glEnd, which draws what the blocks
    /// one by one would (see [`join_blocks`]). Inside another glBegin/glEnd, outside
    /// GL_RENDER, or when the first glBegin fails, the commands run one by one as given.
    fn run_joined(&mut self, ops: &[VertexOp]) {
        let one_by_one = self.begin.is_some() || self.render.mode != GL_RENDER;
        if one_by_one {
            return ops.iter().for_each(|&op| self.vertex_op(op));
        }
        self.vertex_op(ops[0]);
        if self.begin.is_none() {
            return ops[1..].iter().for_each(|&op| self.vertex_op(op));
        }
        for &op in &ops[1..ops.len() - 1] {
            if !matches!(op, VertexOp::Begin(_) | VertexOp::End) {
                self.vertex_op(op);
            }
        }
        self.end();
    }

    /// True while a list is being defined in GL_COMPILE mode: a command that must copy
    /// client memory to be recorded can skip the work of executing.
    pub fn compiling(&self) -> bool {
        self.lists.compiling.is_some()
    }

    pub fn new_list(&mut self, name: u32, mode: GLenum) {
        if name == 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE {
            return self.error(GL_INVALID_ENUM);
        }
        if self.lists.compiling.is_some() || !self.outside_begin_for(Dirty::NONE) {
            return self.error(GL_INVALID_OPERATION);
        }
        self.lists.compiling = Some(Compiling {
            name,
            mode,
            cmds: Vec::new(),
        });
    }

    pub fn end_list(&mut self) {
        if self.begin.is_some() {
            return self.error(GL_INVALID_OPERATION);
        }
        let Some(list) = self.lists.compiling.take() else {
            return self.error(GL_INVALID_OPERATION);
        };
        let cmds: Arc<[ListCmd]> = join_blocks(list.cmds).into();
        self.shared().lists.lists.insert(list.name, cmds);
    }

    /// glCallList; also allowed between glBegin and glEnd.
    pub fn call_list(&mut self, name: u32) {
        if self.lists.depth >= MAX_LIST_NESTING {
            return;
        }
        let Some(cmds) = self.shared().lists.lists.get(&name).cloned() else {
            return;
        };
        self.lists.depth += 1;
        for cmd in cmds.iter() {
            match cmd {
                ListCmd::Call(f) => f(self),
                ListCmd::Op(op) => self.vertex_op(*op),
                ListCmd::Joined(ops) => self.run_joined(ops),
            }
        }
        self.lists.depth -= 1;
    }

    /// glCallLists with the offsets already decoded.
    pub fn call_lists(&mut self, offsets: &[u32]) {
        let base = self.state.list_base;
        for &o in offsets {
            self.call_list(base.wrapping_add(o));
        }
    }

    pub fn list_base(&mut self, base: u32) {
        if self.outside_begin_for(Dirty::NONE) {
            self.state.list_base = base;
        }
    }

    pub fn gen_lists(&mut self, range: i32) -> u32 {
        if range < 0 {
            self.error(GL_INVALID_VALUE);
            return 0;
        }
        if !self.outside_begin_for(Dirty::NONE) || range == 0 {
            return 0;
        }
        // Each name of the range is an entry in the list table: a range of billions
        // would take minutes and gigabytes, so it is refused as Gen* calls are.
        if range as usize > MAX_GEN_NAMES {
            self.error(GL_OUT_OF_MEMORY);
            return 0;
        }
        let mut shared = self.shared();
        let Some(first) = shared.lists.free_range(range as u32) else {
            return 0;
        };
        let empty: Arc<[ListCmd]> = Arc::new([]);
        for n in first..=first + (range as u32 - 1) {
            shared.lists.lists.insert(n, empty.clone());
        }
        first
    }

    pub fn delete_lists(&mut self, first: u32, range: i32) {
        if range < 0 {
            return self.error(GL_INVALID_VALUE);
        }
        if !self.outside_begin_for(Dirty::NONE) || range == 0 {
            return;
        }
        let last = first.saturating_add(range as u32 - 1);
        let mut shared = self.shared();
        let doomed: Vec<u32> = shared
            .lists
            .lists
            .range(first..=last)
            .map(|(&n, _)| n)
            .collect();
        for n in doomed {
            shared.lists.lists.remove(&n);
        }
    }

    pub fn is_list(&mut self, name: u32) -> bool {
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return false;
        }
        self.shared().lists.lists.contains_key(&name)
    }

    /// GL_LIST_INDEX and GL_LIST_MODE (table 6.31: 0 when no list is being defined).
    pub fn list_index_mode(&self) -> (u32, GLenum) {
        self.lists
            .compiling
            .as_ref()
            .map_or((0, 0), |l| (l.name, l.mode))
    }
}

/// Vertices a primitive of `mode` takes when its primitives share none (table 2.12), for
/// the modes whose consecutive glBegin/glEnd blocks draw what one block of all their
/// vertices draws.
fn separate_size(mode: GLenum) -> Option<usize> {
    match mode {
        GL_POINTS => Some(1),
        GL_LINES => Some(2),
        GL_TRIANGLES => Some(3),
        GL_QUADS => Some(4),
        _ => None,
    }
}

/// EndList's pass over a list: each run of two or more glBegin/glEnd blocks of one mode
/// of separate primitives (points, lines, triangles, quads), whose vertex counts are
/// whole primitives and with only vertex commands in and between the blocks, becomes
/// one [`ListCmd::Joined`]. One glBegin/glEnd of all the vertices draws the same
/// primitives in the same order: no state changes between the blocks (current values
/// go with each vertex as before); every line of GL_LINES restarts the stipple and
/// every outlined polygon too; a list's quads are cut along v1–v3 whatever their block;
/// no block leaves vertices over to join the next one's.
pub(crate) fn join_blocks(cmds: Vec<ListCmd>) -> Vec<ListCmd> {
    let op = |c: &ListCmd| match c {
        ListCmd::Op(op) => Some(*op),
        _ => None,
    };
    // A whole block starting at cmds[i]: its mode and the index after its End.
    let block = |i: usize| -> Option<(GLenum, usize)> {
        let VertexOp::Begin(mode) = op(cmds.get(i)?)? else {
            return None;
        };
        let size = separate_size(mode)?;
        let mut n = 0;
        for (j, c) in cmds.iter().enumerate().skip(i + 1) {
            match op(c)? {
                VertexOp::Begin(_) => return None,
                VertexOp::End => return (n % size == 0).then_some((mode, j + 1)),
                VertexOp::Vertex(_) => n += 1,
                _ => {}
            }
        }
        None
    };
    let mut out = Vec::with_capacity(cmds.len());
    let mut i = 0;
    while i < cmds.len() {
        let Some((mode, mut end)) = block(i) else {
            out.push(cmds[i].clone());
            i += 1;
            continue;
        };
        let mut blocks = 1;
        loop {
            // Vertex commands outside a block, then the next block of the same mode.
            let mut j = end;
            while let Some(o) = cmds.get(j).and_then(op)
                && !matches!(o, VertexOp::Begin(_) | VertexOp::End)
            {
                j += 1;
            }
            match block(j) {
                Some((m, e)) if m == mode => {
                    end = e;
                    blocks += 1;
                }
                _ => break,
            }
        }
        if blocks == 1 {
            out.extend(cmds[i..end].iter().cloned());
        } else {
            let ops: Vec<VertexOp> = cmds[i..end].iter().filter_map(op).collect();
            out.push(ListCmd::Joined(ops.into()));
        }
        i = end;
    }
    out
}

/// The list offsets glCallLists reads from `bytes` (the caller's array, `n` elements of
/// `type_`); None for a type the spec does not list.
pub fn decode_offsets(type_: GLenum, n: usize, bytes: &[u8]) -> Option<Vec<u32>> {
    let size = offset_size(type_)?;
    let take = bytes.len().min(n * size);
    let chunks = bytes[..take].chunks_exact(size);
    Some(match type_ {
        GL_BYTE => chunks.map(|c| c[0] as i8 as i32 as u32).collect(),
        GL_UNSIGNED_BYTE => chunks.map(|c| c[0] as u32).collect(),
        GL_SHORT => chunks
            .map(|c| i16::from_ne_bytes([c[0], c[1]]) as i32 as u32)
            .collect(),
        GL_UNSIGNED_SHORT => chunks
            .map(|c| u16::from_ne_bytes([c[0], c[1]]) as u32)
            .collect(),
        GL_INT | GL_UNSIGNED_INT => chunks
            .map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]]))
            .collect(),
        // Floats are truncated to integers (saturating for out-of-range values).
        GL_FLOAT => chunks
            .map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]]) as i32 as u32)
            .collect(),
        // Big-endian sequences of unsigned bytes.
        _ => chunks
            .map(|c| c.iter().fold(0u32, |o, &b| (o << 8) | b as u32))
            .collect(),
    })
}

/// Bytes per element of a glCallLists type.
pub fn offset_size(type_: GLenum) -> Option<usize> {
    Some(match type_ {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT | GL_2_BYTES => 2,
        GL_3_BYTES => 3,
        GL_INT | GL_UNSIGNED_INT | GL_FLOAT | GL_4_BYTES => 4,
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn free_range_finds_gaps() {
        let mut l = ListNames::default();
        let e: Arc<[ListCmd]> = Arc::new([]);
        assert_eq!(l.free_range(3), Some(1));
        for n in [1, 2, 5] {
            l.lists.insert(n, e.clone());
        }
        assert_eq!(l.free_range(2), Some(3));
        assert_eq!(l.free_range(3), Some(6));
        l.lists.insert(u32::MAX - 1, e.clone());
        assert_eq!(l.free_range(u32::MAX - 7), Some(6));
        assert_eq!(l.free_range(u32::MAX - 6), None);
    }

    #[test]
    fn offsets_decode_every_type() {
        let b = [1u8, 2, 3, 4, 5, 6, 7, 8];
        assert_eq!(decode_offsets(GL_UNSIGNED_BYTE, 2, &b), Some(vec![1, 2]));
        assert_eq!(
            decode_offsets(GL_2_BYTES, 2, &b),
            Some(vec![0x0102, 0x0304])
        );
        assert_eq!(
            decode_offsets(GL_3_BYTES, 2, &b),
            Some(vec![0x010203, 0x040506])
        );
        assert_eq!(decode_offsets(GL_4_BYTES, 1, &b), Some(vec![0x01020304]));
        assert_eq!(
            decode_offsets(GL_BYTE, 1, &[0xff]),
            Some(vec![-1i32 as u32])
        );
        let f = 7.9f32.to_ne_bytes();
        assert_eq!(decode_offsets(GL_FLOAT, 1, &f), Some(vec![7]));
        assert_eq!(decode_offsets(GL_DOUBLE, 1, &b), None);
    }
}
