//! The server attribute stack: glPushAttrib / glPopAttrib (spec 6.1.14, table 6.3x's
//! attribute column). A push keeps a copy of the state; a pop copies back the groups its
//! mask named. Enables are restored through `enable`, so each stage's own flag is set the
//! way glEnable sets it; the bound texture objects' parameters are restored into the
//! objects themselves, as TEXTURE_BIT requires.

use crate::commands::texture::BIND_TARGETS;
use crate::context::Context;
use crate::gl::*;
use crate::state::dirty::Dirty;
use crate::state::{MAX_TEXTURE_UNITS, State};
use crate::texture::TexParams;

/// GL_MAX_ATTRIB_STACK_DEPTH (the spec's minimum is 16).
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// Capabilities that are one flag per context.
fn context_caps() -> impl Iterator<Item = GLenum> {
    [
        GL_ALPHA_TEST,
        GL_AUTO_NORMAL,
        GL_BLEND,
        GL_COLOR_LOGIC_OP,
        GL_COLOR_MATERIAL,
        GL_COLOR_SUM,
        GL_CULL_FACE,
        GL_DEPTH_TEST,
        GL_DITHER,
        GL_FOG,
        GL_INDEX_LOGIC_OP,
        GL_LIGHTING,
        GL_LINE_SMOOTH,
        GL_LINE_STIPPLE,
        GL_MULTISAMPLE,
        GL_NORMALIZE,
        GL_POINT_SMOOTH,
        GL_POINT_SPRITE_ARB,
        GL_POLYGON_OFFSET_FILL,
        GL_POLYGON_OFFSET_LINE,
        GL_POLYGON_OFFSET_POINT,
        GL_POLYGON_SMOOTH,
        GL_POLYGON_STIPPLE,
        GL_RESCALE_NORMAL,
        GL_SAMPLE_ALPHA_TO_COVERAGE,
        GL_SAMPLE_ALPHA_TO_ONE,
        GL_SAMPLE_COVERAGE,
        GL_SCISSOR_TEST,
        GL_STENCIL_TEST,
    ]
    .into_iter()
    .chain(GL_CLIP_PLANE0..GL_CLIP_PLANE0 + 6)
    .chain(GL_LIGHT0..GL_LIGHT0 + 8)
    .chain(GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4)
    .chain(GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4)
}

/// Capabilities of each texture unit.
const UNIT_CAPS: [GLenum; 9] = [
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_RECTANGLE_ARB,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_Q,
];

/// One entry of the stack.
pub struct Saved {
    mask: GLbitfield,
    state: Box<State>,
    /// ENABLE_BIT: (unit, cap, on); unit is None for the per-context caps.
    enables: Vec<(Option<usize>, GLenum, bool)>,
    /// TEXTURE_BIT: (unit, target, bound name, its parameters).
    texture_params: Vec<(usize, GLenum, u32, TexParams)>,
}

/// How a pop restores one group: copy its part of the saved state over the live one
/// (and a push saves it: the same copy the other way).
type Restore = fn(&mut State, &State);

/// The groups a pop copies back as plain data (ENABLE_BIT and the texture objects'
/// parameters are handled apart), each the state whose attribute column in the spec's
/// tables 6.5-6.31 names it. State in no group (pixel maps, evaluator maps, matrices,
/// pixel store) is never restored.
fn groups() -> [(GLbitfield, Restore); 20] {
    [
        (GL_CURRENT_BIT, |s, o| {
            s.current = o.current.clone();
            // The current raster position and everything it carries (table 6.5).
            s.pixels.raster = o.pixels.raster.clone();
        }),
        (GL_POINT_BIT, |s, o| s.points = o.points.clone()),
        (GL_LINE_BIT, |s, o| s.lines = o.lines.clone()),
        (GL_POLYGON_BIT, |s, o| s.polygon = o.polygon.clone()),
        (GL_POLYGON_STIPPLE_BIT, |s, o| {
            s.polygon_stipple = o.polygon_stipple.clone()
        }),
        (GL_PIXEL_MODE_BIT, |s, o| {
            // The transfer modes, zoom and read buffer; the pixel maps are in no group.
            let maps = std::mem::take(&mut s.transfer.maps);
            s.transfer = o.transfer.clone();
            s.transfer.maps = maps;
            s.pixels.zoom = o.pixels.zoom;
            s.pixels.read_buffer = o.pixels.read_buffer;
        }),
        (GL_LIGHTING_BIT, |s, o| s.lighting = o.lighting.clone()),
        (GL_FOG_BIT, |s, o| s.fog = o.fog.clone()),
        (GL_DEPTH_BUFFER_BIT, |s, o| s.depth = o.depth.clone()),
        (GL_ACCUM_BUFFER_BIT, |s, o| {
            s.pixels.accum_clear = o.pixels.accum_clear
        }),
        (GL_STENCIL_BUFFER_BIT, |s, o| s.stencil = o.stencil.clone()),
        (GL_VIEWPORT_BIT, |s, o| s.viewport = o.viewport),
        (GL_TRANSFORM_BIT, |s, o| s.transform = o.transform.clone()),
        (GL_COLOR_BUFFER_BIT, |s, o| {
            s.color = o.color.clone();
            s.index = o.index.clone();
        }),
        (GL_HINT_BIT, |s, o| s.hints = o.hints.clone()),
        (GL_EVAL_BIT, |s, o| s.eval = o.eval.clone()),
        (GL_LIST_BIT, |s, o| s.list_base = o.list_base),
        (GL_TEXTURE_BIT, |s, o| s.texture = o.texture.clone()),
        (GL_SCISSOR_BIT, |s, o| s.scissor = o.scissor),
        (GL_MULTISAMPLE_BIT, |s, o| {
            s.multisample = o.multisample.clone()
        }),
    ]
}

/// The snapshot groups a pop that restores `mask` from `saved` over `live` writes:
/// those the restored state groups feed (the enables restore themselves through
/// `enable`, which marks its own). Current values, the accumulation clear value and the
/// list base are read by no snapshot (current values go with each vertex); the buffers
/// drawn to and read from are the framebuffer's, so a change of either marks it.
fn restored_groups(mask: GLbitfield, saved: &State, live: &State) -> Dirty {
    let mut d = Dirty::NONE;
    for (bits, groups) in [
        (GL_POINT_BIT, Dirty::POINT),
        (GL_LINE_BIT, Dirty::LINE),
        (GL_POLYGON_BIT | GL_POLYGON_STIPPLE_BIT, Dirty::POLYGON),
        (GL_LIGHTING_BIT, Dirty::LIGHT),
        (GL_FOG_BIT, Dirty::FOG),
        (GL_DEPTH_BUFFER_BIT, Dirty::DEPTH),
        (GL_STENCIL_BUFFER_BIT, Dirty::STENCIL),
        (GL_VIEWPORT_BIT, Dirty::VIEWPORT),
        (GL_TRANSFORM_BIT, Dirty::TRANSFORM),
        (GL_COLOR_BUFFER_BIT, Dirty::COLOR),
        (GL_TEXTURE_BIT, Dirty::TEXTURE | Dirty::TEXGEN),
        (GL_SCISSOR_BIT, Dirty::SCISSOR),
        (GL_MULTISAMPLE_BIT, Dirty::MULTISAMPLE),
        // Rare in a frame: everything, rather than a list of who reads them.
        (GL_PIXEL_MODE_BIT | GL_HINT_BIT | GL_EVAL_BIT, Dirty::ALL),
    ] {
        if mask & bits != 0 {
            d |= groups;
        }
    }
    if mask & GL_COLOR_BUFFER_BIT != 0 && saved.color.draw_buffer != live.color.draw_buffer {
        d |= Dirty::ALL;
    }
    d
}

impl Context {
    /// glPushAttrib. The entry keeps only the groups `mask` names, in storage that an
    /// earlier pop gave back: no allocation and no copy of the whole state a push.
    pub fn push_attrib(&mut self, mask: GLbitfield) {
        if !self.outside_begin_for(Dirty::NONE) {
            return;
        }
        if self.attrib_stack.len() >= MAX_ATTRIB_STACK_DEPTH {
            return self.error(GL_STACK_OVERFLOW);
        }
        let mut saved = match self.attrib_spare.pop() {
            Some(mut s) => {
                // Only the groups of `mask` are read back: copy those.
                for (bit, copy) in groups() {
                    if mask & bit != 0 {
                        copy(&mut s.state, &self.state);
                    }
                }
                s.enables.clear();
                s.texture_params.clear();
                s
            }
            None => Saved {
                mask,
                state: Box::new(self.state.clone()),
                enables: Vec::new(),
                texture_params: Vec::new(),
            },
        };
        saved.mask = mask;
        if mask & GL_ENABLE_BIT != 0 {
            for cap in context_caps() {
                if let Some(on) = self.enabled(cap) {
                    saved.enables.push((None, cap, on));
                }
            }
            let active = self.state.texture.active_unit;
            for unit in 0..MAX_TEXTURE_UNITS {
                self.state.texture.active_unit = unit;
                for cap in UNIT_CAPS {
                    if let Some(on) = self.enabled(cap) {
                        saved.enables.push((Some(unit), cap, on));
                    }
                }
            }
            self.state.texture.active_unit = active;
        }
        if mask & GL_TEXTURE_BIT != 0 {
            for unit in 0..MAX_TEXTURE_UNITS {
                for target in BIND_TARGETS {
                    if let Some(obj) = self.bound_texture(unit, target) {
                        saved
                            .texture_params
                            .push((unit, target, obj.name, obj.params));
                    }
                }
            }
        }
        self.attrib_stack.push(saved);
    }

    /// glPopAttrib: the groups of the entry's mask copied back, and only the snapshots
    /// that read them marked stale (`restored_groups`; each enable that changes marks
    /// its own group).
    pub fn pop_attrib(&mut self) {
        if self.begin.is_some() {
            return self.error(GL_INVALID_OPERATION);
        }
        let Some(saved) = self.attrib_stack.pop() else {
            return self.error(GL_STACK_UNDERFLOW);
        };
        self.invalidate(restored_groups(saved.mask, &saved.state, &self.state));
        for (bit, restore) in groups() {
            if saved.mask & bit != 0 {
                restore(&mut self.state, &saved.state);
            }
        }
        if saved.mask & GL_TEXTURE_BIT != 0 {
            // A binding to a texture deleted since the push falls back to the default.
            for unit in 0..MAX_TEXTURE_UNITS {
                for target in BIND_TARGETS {
                    if self.bound_texture(unit, target).is_none() {
                        self.unbind_texture(unit, target);
                    }
                }
            }
            for &(unit, target, name, params) in &saved.texture_params {
                self.restore_tex_params(unit, target, name, params);
            }
        }
        if !saved.enables.is_empty() {
            let active = self.state.texture.active_unit;
            // Restoring raises no error of its own.
            let error = self.error;
            for &(unit, cap, on) in &saved.enables {
                self.state.texture.active_unit = unit.unwrap_or(active);
                // An enable that stays as it is changes nothing (nor marks anything),
                // but for COLOR_MATERIAL's copy of the current colour into the material,
                // which no snapshot holds (materials go with each vertex).
                if self.enabled(cap) != Some(on) {
                    self.enable(cap, on);
                } else if cap == GL_COLOR_MATERIAL {
                    let color = self.state.current.color;
                    self.state.lighting.track_color(color);
                }
            }
            self.state.texture.active_unit = active;
            self.error = error;
        }
        // The entry's storage serves the next push.
        self.attrib_spare.push(saved);
    }

    /// GL_ATTRIB_STACK_DEPTH.
    pub fn attrib_stack_depth(&self) -> usize {
        self.attrib_stack.len()
    }
}
