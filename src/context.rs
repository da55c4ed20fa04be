//! The context: GL state, the error flag, the objects, the framebuffer it draws into
//! and the work waiting in the rasterizer. Each thread has at most one current context.

#![forbid(unsafe_code)]

use std::cell::RefCell;
use std::sync::{Arc, Mutex, MutexGuard};

use glam::Vec4;

use crate::commands::texture::BIND_TARGETS;
use crate::fragment::texturing::{Texturing, UnitStage};
use crate::fragment::{BlendOps, FragmentOps, StencilOps};
use crate::framebuffer::{ClearOp, Framebuffer, OutOfMemory};
use crate::gl::*;
use crate::raster::{DrawState, Rasterizer};
use crate::state::State;
use crate::state::dirty::{Dirty, Rebuilds};
use crate::texture::{Sampler, TextureObject};
use crate::vertex::clip::ClipVertex;
use crate::vertex::feedback::RenderModes;
use crate::vertex::{Deferred, Sink, VertexProgram};

/// Objects shared by the contexts of one share group (spec appendix D).
#[derive(Default)]
pub struct Shared {
    pub textures: crate::commands::texture::TextureNames,
    pub lists: crate::commands::lists::ListNames,
    pub buffers: crate::commands::buffers::BufferNames,
    pub renderbuffers: crate::framebuffer::fbo::RenderbufferNames,
    pub samplers: crate::commands::samplers::SamplerNames,
}

/// The buffers a context was created to have (its visual).
#[derive(Clone, Copy, Debug)]
pub struct Visual {
    pub depth_bits: u32,
    pub stencil_bits: u32,
    pub accum_bits: u32,
    /// Samples along each axis of a pixel: 1, or `fbo::MSAA_SCALE` for a multisample
    /// visual (its window holds scale × scale samples a pixel).
    pub scale: i32,
}

/// Between glBegin and glEnd.
pub struct Primitive {
    pub mode: GLenum,
    pub program: Arc<VertexProgram>,
    /// The processed vertices, in order; the vertices given after them wait in
    /// `deferred` until the primitive needs them (`settle`).
    pub vertices: Vec<ClipVertex>,
    deferred: Deferred,
}

impl Primitive {
    /// Process the deferred vertices onto `vertices`.
    pub fn settle(&mut self) {
        self.deferred.settle(&self.program, &mut self.vertices);
    }

    /// Vertices given so far, processed or not.
    fn len(&self) -> usize {
        self.vertices.len() + self.deferred.len()
    }
}

/// Vertices one glBegin/glEnd may hold before the strip-like modes are drawn in pieces.
const MAX_BATCH_VERTICES: usize = 1 << 16;

/// The most vertices a glBegin's spare storage keeps between primitives.
const MAX_SPARE_VERTICES: usize = 1 << 13;

pub struct Context {
    pub state: State,
    pub error: GLenum,
    pub visual: Visual,
    /// An OpenGL ES 1.1 (common profile) context, made through EGL's
    /// EGL_OPENGL_ES_API: the same pipeline, ES's version and extension strings, and
    /// the ES-only forms (GL_FIXED arrays, the point size array, paletted textures).
    pub es1: bool,
    pub fb: Framebuffer,
    pub raster: Rasterizer,
    pub begin: Option<Primitive>,
    /// The last glBegin/glEnd's vertex storage, emptied: the next glBegin reuses it
    /// instead of growing a new one from nothing.
    spare_vertices: Vec<ClipVertex>,
    spare_deferred: Deferred,
    /// Assembly's per-vertex storage (`Sink::pre`), lent to each batch.
    assembly: Vec<(u16, crate::raster::WinVertex)>,
    /// Inside glDrawElements / glDrawRangeElements (see `Sink::indexed`).
    pub(crate) indexed_draw: bool,
    /// Inside glRect (see `Sink::rect`).
    pub(crate) rect_draw: bool,
    pub shared: Arc<Mutex<Shared>>,
    /// The display list being defined, and how deep lists are executing.
    pub lists: crate::commands::lists::ListState,
    /// glPushAttrib's stack.
    pub attrib_stack: Vec<crate::commands::attrib::Saved>,
    /// Entries glPopAttrib took off the stack, whose storage the next push reuses.
    pub(crate) attrib_spare: Vec<crate::commands::attrib::Saved>,
    /// The fragment snapshot, rebuilt after a change of a group it reads.
    draw_state: Option<Arc<DrawState>>,
    /// The framebuffer `draw_state` was derived for (see [`Context::fb_key`]).
    draw_state_fb: FbKey,
    /// The texture units' samplers, rebuilt after a change of the texture group.
    texturing: Option<Arc<Texturing>>,
    /// The vertex program of the last glBegin, and the groups changed since.
    vertex_program: Option<Arc<VertexProgram>>,
    vertex_dirty: Dirty,
    /// How often each snapshot was derived (for tests).
    pub rebuilds: Rebuilds,
    /// glBegin/glEnd batches drawn (for tests: display lists join blocks).
    pub batches: u64,
    /// The viewport and scissor take the drawable's size on first MakeCurrent.
    pub sized: bool,
    /// The caller's buffer, for OSMesa contexts.
    pub osmesa_target: Option<crate::osmesa::Target>,
    /// The OSMesa buffer the window was last written to, and whether the window may
    /// have changed since (set whenever it is drawn to, resized or replaced):
    /// `present` skips a write that would change nothing.
    pub osmesa_presented: Option<crate::osmesa::Target>,
    pub window_changed: bool,
    /// A linear copy of the depth buffer for OSMesaGetDepthBuffer.
    pub depth_export: Vec<u32>,
    pub osmesa_clamp: bool,
    /// The GLX drawable a GLX context presents to while current.
    pub glx_target: Option<crate::glx::present::Target>,
    /// Texture object 0 of each bind target: per context, not shared (spec 3.8.12).
    pub default_textures: [Arc<TextureObject>; 5],
    /// The proxy objects of PROXY_TEXTURE_1D/2D/3D/CUBE_MAP/RECTANGLE_ARB.
    pub proxy_textures: [Arc<TextureObject>; 5],
    /// GL_RENDER, GL_SELECT or GL_FEEDBACK, and the selection and feedback state.
    pub render: RenderModes,
    /// Vertex arrays, buffer bindings, the client attribute stack.
    pub client: crate::state::client::ClientState,
    /// Occlusion query objects (per context: they are not shared).
    pub queries: crate::commands::queries::QueryState,
    /// Framebuffer objects and which framebuffer draws and reads go to.
    pub fbo: crate::framebuffer::fbo::FboState,
    /// `SOFTGL_QUALITY`, read when the context is created.
    pub quality: crate::raster::quality::Quality,
    /// The sampler object bound to each texture unit (0: none). Not in `state`: no
    /// glPushAttrib group holds sampler bindings (ARB_sampler_objects).
    pub sampler_bindings: [u32; crate::state::MAX_TEXTURE_UNITS],
}

impl Context {
    pub fn new(visual: Visual, share: Option<Arc<Mutex<Shared>>>) -> Context {
        Context {
            state: State::new(),
            error: GL_NO_ERROR,
            visual,
            es1: false,
            fb: Framebuffer::new(0, 0, visual.depth_bits, visual.stencil_bits)
                .with_accum(visual.accum_bits)
                .with_scale(visual.scale),
            raster: Rasterizer::default(),
            begin: None,
            spare_vertices: Vec::new(),
            spare_deferred: Deferred::default(),
            assembly: Vec::new(),
            indexed_draw: false,
            rect_draw: false,
            shared: share.unwrap_or_default(),
            lists: Default::default(),
            attrib_stack: Vec::new(),
            attrib_spare: Vec::new(),
            draw_state: None,
            draw_state_fb: FbKey::default(),
            texturing: None,
            vertex_program: None,
            vertex_dirty: Dirty::ALL,
            rebuilds: Rebuilds::default(),
            batches: 0,
            sized: false,
            osmesa_target: None,
            osmesa_presented: None,
            window_changed: true,
            depth_export: Vec::new(),
            osmesa_clamp: true,
            glx_target: None,
            default_textures: BIND_TARGETS.map(|t| Arc::new(TextureObject::with_target(0, t))),
            proxy_textures: [
                GL_PROXY_TEXTURE_1D,
                GL_PROXY_TEXTURE_2D,
                GL_PROXY_TEXTURE_3D,
                GL_PROXY_TEXTURE_CUBE_MAP,
                GL_PROXY_TEXTURE_RECTANGLE_ARB,
            ]
            .map(|t| Arc::new(TextureObject::with_target(0, t))),
            render: RenderModes::default(),
            client: Default::default(),
            queries: Default::default(),
            fbo: Default::default(),
            quality: crate::raster::quality::Quality::from_env(),
            sampler_bindings: [0; crate::state::MAX_TEXTURE_UNITS],
        }
    }

    pub fn shared(&self) -> MutexGuard<'_, Shared> {
        self.shared.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Record an error; the flag keeps the first until glGetError reads it (spec 2.5).
    pub fn error(&mut self, e: GLenum) {
        if self.error == GL_NO_ERROR {
            self.error = e;
        }
    }

    /// Record a command's result.
    pub fn check(&mut self, r: Result<(), GLenum>) {
        if let Err(e) = r {
            self.error(e);
        }
    }

    /// Most commands are errors between glBegin and glEnd (spec 2.6.3). Returns true
    /// when the command may go ahead; also marks every derived snapshot stale (a
    /// command that knows which state groups it writes uses
    /// [`Context::outside_begin_for`]).
    pub fn outside_begin(&mut self) -> bool {
        self.outside_begin_for(Dirty::ALL)
    }

    /// [`Context::outside_begin`] for a command that writes only the state `groups`:
    /// the snapshots that read none of them stay.
    pub fn outside_begin_for(&mut self, groups: Dirty) -> bool {
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return false;
        }
        self.invalidate(groups);
        true
    }

    /// Mark the snapshots that read any of `groups` stale.
    pub fn invalidate(&mut self, groups: Dirty) {
        if groups.intersects(Dirty::DRAW_STATE) {
            self.draw_state = None;
        }
        if groups.intersects(Dirty::SAMPLERS) {
            self.texturing = None;
        }
        self.vertex_dirty |= groups & Dirty::VERTEX_PROGRAM;
    }

    /// Drop the fragment snapshot and the samplers now (both hold the textures they
    /// sample), so that a framebuffer object's attached images are held by their
    /// textures alone and can be lent without a copy.
    pub(crate) fn forget_draw_state(&mut self) {
        self.invalidate(Dirty::DRAW_STATE | Dirty::SAMPLERS);
    }

    /// Give the context a framebuffer of this size (OSMesaMakeCurrent, a resize).
    /// Err when its memory cannot be had: the framebuffer and state stay as they were.
    pub fn resize(&mut self, width: i32, height: i32) -> Result<(), OutOfMemory> {
        self.flush();
        if self.window_fb().pixel_size() != (width, height) {
            let fb = self.window_fb_mut();
            *fb = fb.resized(width, height)?;
        }
        if !self.sized {
            self.sized = true;
            let v = &mut self.state.viewport;
            v.width = width;
            v.height = height;
            let s = &mut self.state.scissor;
            s.width = width;
            s.height = height;
        }
        self.invalidate(Dirty::ALL);
        Ok(())
    }

    /// Draw everything pending.
    pub fn flush(&mut self) {
        self.raster.flush(&mut self.fb);
    }

    // ---- the snapshot the rasterizer reads ----

    pub fn draw_state(&mut self) -> Arc<DrawState> {
        let fb = self.fb_key();
        if fb != self.draw_state_fb {
            // Another framebuffer (an object bound, a window resized or taken back):
            // everything derived from the old one goes.
            self.invalidate(Dirty::ALL);
            self.draw_state_fb = fb;
        }
        if let Some(s) = &self.draw_state {
            return s.clone();
        }
        self.sync_color_buffers();
        let s = Arc::new(self.build_draw_state());
        self.rebuilds.draw_states += 1;
        self.draw_state = Some(s.clone());
        // Syncing may have put another framebuffer in place.
        self.draw_state_fb = self.fb_key();
        s
    }

    /// What the snapshots read of the draw framebuffer: its size, samples and buffers.
    fn fb_key(&self) -> FbKey {
        let fb = &self.fb;
        FbKey {
            size: [fb.width, fb.height],
            scale: fb.scale,
            bits: [fb.depth_bits, fb.stencil_bits],
            depth_max: fb.depth_max(),
        }
    }

    /// The vertex program of a glBegin in GL_RENDER mode for `units` texture units:
    /// the last one when no state it reads changed, its matrices brought up to date
    /// when only they changed (glTranslate, glPushMatrix … between batches), else one
    /// built anew, in the last one's storage when nothing else holds it.
    fn vertex_program(&mut self, units: usize) -> Arc<VertexProgram> {
        let dirty = std::mem::take(&mut self.vertex_dirty);
        let program = match self.vertex_program.take() {
            Some(vp) if vp.units == units && dirty.is_empty() => vp,
            Some(mut vp) if vp.units == units && dirty == Dirty::MATRIX => {
                Arc::make_mut(&mut vp).set_matrices(&self.state);
                self.rebuilds.vertex_matrices += 1;
                vp
            }
            old => {
                let program = VertexProgram::new(&self.render_state(), units);
                self.rebuilds.vertex_programs += 1;
                match old {
                    // Nothing else holds the last program: its storage is reused.
                    Some(vp) if Arc::strong_count(&vp) == 1 => {
                        let mut vp = vp;
                        *Arc::make_mut(&mut vp) = program;
                        vp
                    }
                    _ => Arc::new(program),
                }
            }
        };
        self.vertex_program = Some(program.clone());
        program
    }

    /// The framebuffer, cut by the scissor box when the scissor test is on: [x0, y0, x1, y1).
    pub(crate) fn scissor_rect(&self) -> [i32; 4] {
        let (fb, sc) = (&self.fb, &self.state.scissor);
        let r = [0, 0, fb.width, fb.height];
        if !sc.enabled {
            return r;
        }
        // A multisample framebuffer renders at `scale`× its size.
        let k = |v: i32| v.saturating_mul(self.fb.scale);
        [
            r[0].max(k(sc.x)),
            r[1].max(k(sc.y)),
            r[2].min(k(sc.x.saturating_add(sc.width))),
            r[3].min(k(sc.y.saturating_add(sc.height))),
        ]
    }

    fn build_draw_state(&mut self) -> DrawState {
        let texturing = match &self.texturing {
            Some(t) => t.clone(),
            None => {
                let t = Arc::new(self.build_texturing());
                self.rebuilds.samplers += 1;
                self.texturing = Some(t.clone());
                t
            }
        };
        let rs = self.render_state();
        let st: &State = &rs;
        let fb = &self.fb;
        // The guard band lets primitives past the viewport's edges; the spec's clip
        // volume ends at the viewport, so fragments are confined to it here.
        let v = &st.viewport;
        let s = self.scissor_rect();
        let clip_rect = [
            s[0].max(v.x),
            s[1].max(v.y),
            s[2].min(v.x.saturating_add(v.width)),
            s[3].min(v.y.saturating_add(v.height)),
        ];
        let c = &st.color;
        let stencil = (st.stencil.test && fb.stencil_bits > 0).then(|| StencilOps {
            func: st.stencil.func,
            reference: st.stencil.reference.clamp(0, 255) as u8,
            value_mask: st.stencil.value_mask as u8,
            write_mask: st.stencil.write_mask as u8,
            fail: st.stencil.fail,
            zfail: st.stencil.zfail,
            zpass: st.stencil.zpass,
        });
        let ops = FragmentOps {
            alpha_test: c.alpha_test.then_some((c.alpha_func, c.alpha_ref)),
            stencil,
            depth_func: (st.depth.test && fb.depth_bits > 0).then_some(st.depth.func),
            depth_write: st.depth.mask,
            // With the logic op enabled, blending is bypassed as if disabled (spec
            // 4.1.8, 4.1.10), whatever the op: COPY writes the source colour unblended.
            blend: (c.blend && !c.logic_op_enabled).then_some(BlendOps {
                src_rgb: c.blend_src_rgb,
                dst_rgb: c.blend_dst_rgb,
                src_alpha: c.blend_src_alpha,
                dst_alpha: c.blend_dst_alpha,
                eq_rgb: c.blend_equation_rgb,
                eq_alpha: c.blend_equation_alpha,
                color: c.blend_color,
            }),
            // COPY is the plain write, so it needs no stage of its own.
            logic_op: (c.logic_op_enabled && c.logic_op != GL_COPY).then_some(c.logic_op),
            color_mask: fb.writable(c.color_mask),
            samples_passed: self.queries.active_counter(),
        };
        // MULTISAMPLE disabled on a multisample framebuffer: primitives rasterize as on
        // a single-sample one, their widths whole pixels of `scale` samples.
        let pixel_grid = if fb.scale > 1 && !st.multisample.enabled {
            fb.scale
        } else {
            1
        };
        let prims = if pixel_grid > 1 {
            let mut p = crate::raster::stipple::PrimRaster::new(&self.state);
            p.line_width *= pixel_grid;
            p.smooth_line_width *= pixel_grid as f32;
            p
        } else {
            crate::raster::stipple::PrimRaster::new(st)
        };
        DrawState {
            clip_rect,
            ops,
            texturing,
            sum_fog: self.sum_fog(),
            depth_max: fb.depth_max(),
            prims,
            quality: self.quality,
            scale: fb.scale,
            pixel_grid,
            multisample: crate::raster::multisample::Coverage::new(&st.multisample, fb.scale),
        }
    }

    /// The enabled, complete units (spec 3.8.15: the highest-dimension enabled target
    /// wins, ARB_texture_rectangle's between 3D and 2D; an incomplete texture disables its unit, 3.8.10).
    fn build_texturing(&self) -> Texturing {
        let mut units = Vec::new();
        for (i, u) in self.state.texture.units.iter().enumerate() {
            let target = if u.enabled_cube {
                GL_TEXTURE_CUBE_MAP
            } else if u.enabled_3d {
                GL_TEXTURE_3D
            } else if u.enabled_rect {
                GL_TEXTURE_RECTANGLE_ARB
            } else if u.enabled_2d {
                GL_TEXTURE_2D
            } else if u.enabled_1d {
                GL_TEXTURE_1D
            } else {
                continue;
            };
            let Some(mut obj) = self.bound_texture(i, target) else {
                continue;
            };
            // A bound sampler object's state supersedes the texture's sampling state,
            // completeness included (ARB_sampler_objects).
            if let Some(s) = self.bound_sampler(i) {
                let params = obj.params.with_sampler(&s.params);
                if params != obj.params {
                    Arc::make_mut(&mut obj).params = params;
                }
            }
            if let Some(sampler) = Sampler::new(&obj, u.lod_bias) {
                units.push(UnitStage {
                    unit: i,
                    sampler: sampler.with_quality(self.quality),
                    env_mode: u.env_mode,
                    env_color: u.env_color,
                    combine: u.combine,
                    swizzle: crate::texture::Swizzle::new(obj.params.swizzle),
                });
            }
        }
        Texturing { units }
    }

    // ---- immediate mode ----

    pub fn begin(&mut self, mode: GLenum) {
        if mode > GL_POLYGON {
            self.error(GL_INVALID_ENUM);
            return;
        }
        // glBegin changes no state: what was derived for the last batch stays.
        if !self.outside_begin_for(Dirty::NONE) || !self.draw_framebuffer_ready() {
            return;
        }
        let ds = self.draw_state();
        let program = match self.render.mode {
            GL_RENDER => self.vertex_program(ds.texturing.coord_units()),
            _ => Arc::new(self.select_feedback_program(ds.texturing.coord_units())),
        };
        let mut vertices = std::mem::take(&mut self.spare_vertices);
        vertices.clear();
        self.begin = Some(Primitive {
            mode,
            program,
            vertices,
            deferred: std::mem::take(&mut self.spare_deferred),
        });
    }

    pub fn end(&mut self) {
        let Some(mut prim) = self.begin.take() else {
            self.error(GL_INVALID_OPERATION);
            return;
        };
        self.batches += 1;
        prim.settle();
        self.draw(prim.mode, &prim.program, &prim.vertices);
        // A huge line loop's storage is let go rather than kept for the context's life.
        if prim.vertices.capacity() <= MAX_SPARE_VERTICES {
            self.spare_vertices = prim.vertices;
            self.spare_deferred = prim.deferred;
        }
    }

    fn draw(&mut self, mode: GLenum, program: &VertexProgram, vertices: &[ClipVertex]) {
        let ds = self.draw_state();
        let mut sink = Sink {
            vp: program,
            raster: self.render.output(&mut self.raster, mode),
            fb: &mut self.fb,
            state: &ds,
            in_list: self.lists.depth > 0,
            indexed: self.indexed_draw,
            rect: self.rect_draw,
            pre: std::mem::take(&mut self.assembly),
        };
        sink.assemble(mode, vertices);
        // Kept for the next batch, unless a huge one grew it.
        if sink.pre.capacity() <= MAX_SPARE_VERTICES {
            self.assembly = std::mem::take(&mut sink.pre);
        }
    }

    /// glVertex: the current attributes go with the position.
    pub fn vertex(&mut self, x: f32, y: f32, z: f32, w: f32) {
        let Some(prim) = self.begin.as_mut() else {
            // Outside glBegin/glEnd a vertex is undefined behaviour; ignore it (as Mesa).
            return;
        };
        let obj = Vec4::new(x, y, z, w);
        prim.deferred
            .push(&prim.program, &self.state, obj, &mut prim.vertices);
        if prim.len() >= MAX_BATCH_VERTICES {
            self.split_batch();
        }
    }

    /// A vertex the vertex stage has already processed (the same element of a
    /// DrawElements again): it joins the primitive as it is.
    pub(crate) fn push_vertex(&mut self, v: ClipVertex) {
        let Some(prim) = self.begin.as_mut() else {
            return;
        };
        prim.settle();
        prim.vertices.push(v);
        if prim.vertices.len() >= MAX_BATCH_VERTICES {
            self.split_batch();
        }
    }

    /// glVertex with the current attributes, returning the processed vertex (for the
    /// vertex cache of DrawElements).
    pub(crate) fn vertex_processed(&mut self, obj: Vec4) -> Option<ClipVertex> {
        let prim = self.begin.as_mut()?;
        let v = prim.program.vertex(&self.state, obj);
        self.push_vertex(v);
        Some(v)
    }

    /// Draw what a long glBegin/glEnd holds so far, keeping what the next
    /// primitive needs (strips keep their last two vertices, fans their first and last).
    fn split_batch(&mut self) {
        let Some(mut prim) = self.begin.take() else {
            return;
        };
        prim.settle();
        let n = prim.vertices.len();
        let keep: Vec<ClipVertex> = match prim.mode {
            GL_POINTS | GL_LINES | GL_TRIANGLES | GL_QUADS => Vec::new(),
            GL_LINE_STRIP => vec![prim.vertices[n - 1]],
            GL_TRIANGLE_STRIP | GL_QUAD_STRIP => {
                // An even count keeps the strip's parity.
                let k = if prim.mode == GL_TRIANGLE_STRIP && n % 2 == 1 {
                    3
                } else {
                    2
                };
                prim.vertices[n - k..].to_vec()
            }
            GL_TRIANGLE_FAN | GL_POLYGON => vec![prim.vertices[0], prim.vertices[n - 1]],
            _ => {
                // A line loop must close back to its first vertex: keep growing.
                self.begin = Some(prim);
                return;
            }
        };
        let draw_n = match prim.mode {
            GL_LINES => n / 2 * 2,
            GL_TRIANGLES => n / 3 * 3,
            GL_QUADS => n / 4 * 4,
            _ => n,
        };
        let rest: Vec<ClipVertex> = prim.vertices[draw_n..].to_vec();
        self.draw(prim.mode, &prim.program, &prim.vertices[..draw_n]);
        prim.vertices = keep;
        prim.vertices.extend(rest);
        self.begin = Some(prim);
    }

    // ---- framebuffer commands ----

    pub fn clear(&mut self, mask: GLbitfield) {
        if mask
            & !(GL_COLOR_BUFFER_BIT
                | GL_DEPTH_BUFFER_BIT
                | GL_STENCIL_BUFFER_BIT
                | GL_ACCUM_BUFFER_BIT)
            != 0
        {
            self.error(GL_INVALID_VALUE);
            return;
        }
        if !self.outside_begin() || !self.draw_framebuffer_ready() || self.render.mode != GL_RENDER
        {
            // Selection and feedback write no pixels (spec 5.2, 5.3; as Mesa).
            return;
        }
        self.sync_color_buffers();
        if mask & GL_ACCUM_BUFFER_BIT != 0 {
            self.clear_accum_buffer();
        }
        let rect = self.scissor_rect();
        let st = &self.state;
        // Only the channels the colour buffer's format stores.
        let color_mask = self.fb.writable(st.color.color_mask);
        let color = (mask & GL_COLOR_BUFFER_BIT != 0 && color_mask.iter().any(|&m| m)).then(|| {
            (
                st.color.clear_color.map(crate::fragment::to_unorm8),
                color_mask,
            )
        });
        let dmax = self.fb.depth_max();
        let depth = (mask & GL_DEPTH_BUFFER_BIT != 0 && st.depth.mask && self.fb.depth_bits > 0)
            .then(|| (st.depth.clear.clamp(0.0, 1.0) * dmax as f64).round() as u32);
        let stencil = (mask & GL_STENCIL_BUFFER_BIT != 0 && self.fb.stencil_bits > 0)
            .then_some((st.stencil.clear as u8, st.stencil.write_mask as u8));
        if color.is_none() && depth.is_none() && stencil.is_none() {
            return;
        }
        let op = ClearOp {
            rect,
            color,
            depth,
            stencil,
        };
        self.raster.clear(&mut self.fb, op);
    }
}

/// The draw framebuffer as the snapshots see it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct FbKey {
    size: [i32; 2],
    scale: i32,
    bits: [u32; 2],
    depth_max: u32,
}

// ---- the current context of each thread ----

/// A context as the front ends hold it.
pub type ContextRef = Arc<Mutex<Context>>;

thread_local! {
    static CURRENT: RefCell<Option<ContextRef>> = const { RefCell::new(None) };
}

pub fn set_current(ctx: Option<ContextRef>) {
    CURRENT.with(|c| *c.borrow_mut() = ctx);
}

pub fn current() -> Option<ContextRef> {
    CURRENT.with(|c| c.borrow().clone())
}

/// Run a command that display lists compile (spec 5.4) on the current context: now,
/// into the list being defined, or both. `f` owns copies of its arguments, since a
/// list replays it later.
pub fn listed(f: impl Fn(&mut Context) + Send + Sync + 'static) {
    with_current((), |c| c.record(f))
}

/// Run `f` on the current context; `default` when there is none (the spec leaves GL
/// commands without a current context undefined: softgl ignores them) or when `f`
/// panicked (the panic is caught here so it never unwinds into C).
pub fn with_current<R>(default: R, f: impl FnOnce(&mut Context) -> R) -> R {
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        CURRENT.with(|c| {
            let cur = c.borrow();
            let ctx = cur.as_ref()?;
            let mut guard = ctx.lock().unwrap_or_else(|e| e.into_inner());
            if guard.glx_target.as_ref().is_some_and(|t| t.evicted()) {
                // Another GLX context drew to this drawable since: take its buffers back.
                drop(guard);
                crate::glx::reclaim(ctx);
                guard = ctx.lock().unwrap_or_else(|e| e.into_inner());
            }
            Some(f(&mut guard))
        })
    }));
    match r {
        Ok(Some(v)) => v,
        Ok(None) => default,
        Err(_) => {
            // The command failed inside softgl; report it as the spec's catch-all.
            CURRENT.with(|c| {
                if let Some(ctx) = c.borrow().as_ref() {
                    let mut g = ctx.lock().unwrap_or_else(|e| e.into_inner());
                    g.error(GL_OUT_OF_MEMORY);
                }
            });
            default
        }
    }
}
