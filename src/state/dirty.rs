//! Which groups of state changed since the draw snapshots were derived (Mesa's _NEW_*
//! flags). A command marks the groups it writes; each snapshot lists the groups it
//! reads and is rebuilt only when one of them is marked. A command that marks nothing
//! more specific marks [`Dirty::ALL`].

use std::ops::{BitAnd, BitOr, BitOrAssign};

/// A set of state groups.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Dirty(u32);

impl Dirty {
    pub const NONE: Dirty = Dirty(0);
    /// The modelview, projection and texture matrices and their stacks.
    pub const MATRIX: Dirty = Dirty(1);
    /// Viewport and depth range.
    pub const VIEWPORT: Dirty = Dirty(1 << 1);
    /// Lights, light model, materials, lighting and colour-material enables, shade model.
    pub const LIGHT: Dirty = Dirty(1 << 2);
    /// Texture units (enables, environments), bindings, texture and sampler objects.
    pub const TEXTURE: Dirty = Dirty(1 << 3);
    /// Fog and colour sum.
    pub const FOG: Dirty = Dirty(1 << 4);
    /// Culling, front face, polygon mode, offset and stipple.
    pub const POLYGON: Dirty = Dirty(1 << 5);
    /// Point size, attenuation and sprites.
    pub const POINT: Dirty = Dirty(1 << 6);
    /// Line width, smoothing and stipple.
    pub const LINE: Dirty = Dirty(1 << 7);
    /// Blending, alpha test, logic op, colour mask.
    pub const COLOR: Dirty = Dirty(1 << 8);
    /// The depth test and depth mask.
    pub const DEPTH: Dirty = Dirty(1 << 9);
    pub const STENCIL: Dirty = Dirty(1 << 10);
    pub const SCISSOR: Dirty = Dirty(1 << 11);
    pub const MULTISAMPLE: Dirty = Dirty(1 << 12);
    /// Anything else: the framebuffer, render mode, queries, objects.
    pub const OTHER: Dirty = Dirty(1 << 13);
    /// User clip planes, normal normalization and rescaling (the transform group but
    /// its matrices).
    pub const TRANSFORM: Dirty = Dirty(1 << 14);
    /// Texture coordinate generation (its enables, modes and planes).
    pub const TEXGEN: Dirty = Dirty(1 << 15);
    pub const ALL: Dirty = Dirty((1 << 16) - 1);

    /// What the vertex program reads (`VertexProgram::new`); of the texture state
    /// only coordinate generation, and how many units have coordinates, which
    /// `Context::vertex_program` compares itself.
    pub const VERTEX_PROGRAM: Dirty = Dirty(
        Dirty::MATRIX.0
            | Dirty::TRANSFORM.0
            | Dirty::VIEWPORT.0
            | Dirty::LIGHT.0
            | Dirty::TEXGEN.0
            | Dirty::FOG.0
            | Dirty::POLYGON.0
            | Dirty::POINT.0
            | Dirty::LINE.0
            | Dirty::OTHER.0,
    );
    /// What the fragment snapshot reads, its samplers aside: all but the matrices, the
    /// rest of the transform group and coordinate generation.
    pub const DRAW_STATE: Dirty =
        Dirty(Dirty::ALL.0 & !(Dirty::MATRIX.0 | Dirty::TRANSFORM.0 | Dirty::TEXGEN.0));
    /// What the samplers of the texture units read.
    pub const SAMPLERS: Dirty = Dirty(Dirty::TEXTURE.0 | Dirty::OTHER.0);

    pub const fn intersects(self, o: Dirty) -> bool {
        self.0 & o.0 != 0
    }

    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }
}

impl BitOr for Dirty {
    type Output = Dirty;
    fn bitor(self, o: Dirty) -> Dirty {
        Dirty(self.0 | o.0)
    }
}

impl BitAnd for Dirty {
    type Output = Dirty;
    fn bitand(self, o: Dirty) -> Dirty {
        Dirty(self.0 & o.0)
    }
}

impl BitOrAssign for Dirty {
    fn bitor_assign(&mut self, o: Dirty) {
        self.0 |= o.0;
    }
}

/// How often each snapshot was derived: a test reads these to check that a change
/// rebuilds only what reads it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Rebuilds {
    /// Fragment snapshots (`DrawState`).
    pub draw_states: u64,
    /// The texture units' samplers.
    pub samplers: u64,
    /// Vertex programs built from the whole state.
    pub vertex_programs: u64,
    /// Vertex programs whose matrices alone were brought up to date.
    pub vertex_matrices: u64,
}
