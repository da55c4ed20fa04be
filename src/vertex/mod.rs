//! The vertex stage (spec 2.6–2.13): immediate-mode vertices are transformed as they
//! arrive (modelview, projection, texture matrices), lit, given their fog coordinate
//! and user clip distances, assembled into the primitive that glBegin named, clipped,
//! mapped to window coordinates and handed to the rasterizer.

#![forbid(unsafe_code)]

pub mod assemble;
pub mod clip;
pub mod component;
pub mod feedback;
pub mod lighting;
pub mod texgen;

use glam::{Mat4, Vec4};

use crate::gl::*;
use crate::raster::{
    ATTR_BACK_COLOR, ATTR_CLIP_DIST, ATTR_COLOR, ATTR_FOG, ATTR_SECONDARY, ATTR_TEX0, NATTR,
    WinVertex, raster_attrs,
};
use crate::state::lighting::{MAX_CLIP_PLANES, Material};
use crate::state::{Current, MAX_TEXTURE_UNITS, State};
pub use assemble::Sink;
use clip::ClipVertex;
use lighting::LightProgram;

/// What the vertex stage needs, snapshotted at glBegin (state cannot change inside).
#[derive(Clone, Debug, PartialEq)]
pub struct VertexProgram {
    pub mvp: Mat4,
    /// Texture coordinate generation per unit.
    pub texgen: [texgen::TexGen; MAX_TEXTURE_UNITS],
    /// The inverse transpose of the modelview's upper 3×3, for texgen's eye-space
    /// normals when lighting is off.
    pub normal_matrix: glam::Mat3,
    pub tex_matrix: [Option<Mat4>; MAX_TEXTURE_UNITS],
    pub units: usize,
    pub nattr: usize,
    pub guard: f32,
    /// Viewport: centre and half-extent in x and y; depth scale and offset.
    pub vp: [f32; 6],
    pub flat: bool,
    pub cull: Option<GLenum>,
    pub front_ccw: bool,
    /// Point sizes, polygon modes and depth offset.
    pub prims: assemble::PrimSetup,
    pub modelview: Mat4,
    /// Lighting, when enabled.
    pub lighting: Option<LightProgram>,
    /// Copy the current secondary colour (colour sum on, lighting off).
    pub secondary: bool,
    /// The fog coordinate's source, when fog is on.
    pub fog: Option<GLenum>,
    /// The enabled user clip planes in eye coordinates.
    pub clip_planes: Vec<(usize, Vec4)>,
    /// Eye coordinates are needed (lighting, fog depth, clip planes).
    needs_eye: bool,
    /// GL_NORMALIZE, for texgen's normals when lighting is off.
    normalize: bool,
}

/// What a vertex brings to the vertex stage besides its position: the current
/// attributes at its glVertex, and the materials lighting reads (glMaterial and
/// GL_COLOR_MATERIAL may change them between vertices).
#[derive(Clone, Copy)]
pub struct VertexInput<'a> {
    pub current: &'a Current,
    pub material: &'a [Material; 2],
}

impl<'a> VertexInput<'a> {
    /// The vertex's inputs as the state holds them now.
    pub fn of(state: &'a State) -> VertexInput<'a> {
        VertexInput {
            current: &state.current,
            material: state.lighting.material(),
        }
    }
}

impl VertexProgram {
    pub fn new(state: &State, units: usize) -> VertexProgram {
        let v = &state.viewport;
        let (hw, hh) = (v.width as f32 / 2.0, v.height as f32 / 2.0);
        // Keep window coordinates within ±2^21 pixels whatever the viewport.
        let guard = ((1 << 21) as f32
            / (hw.max(hh).max(1.0) * 2.0 + v.x.unsigned_abs().max(v.y.unsigned_abs()) as f32))
            .max(1.0);
        let texgen = std::array::from_fn(|u| {
            let tu = &state.texture.units[u];
            texgen::TexGen {
                coords: std::array::from_fn(|i| {
                    (u < units && tu.gen_enabled[i]).then_some(tu.tex_gen[i])
                }),
            }
        });
        let lighting = LightProgram::new(state);
        let sum_fog = state.fog.enabled || state.fog.color_sum || lighting.is_some();
        let fog = state.fog.enabled.then_some(state.fog.coord_src);
        let cp = &state.transform.clip;
        let clip_planes: Vec<(usize, Vec4)> = (0..MAX_CLIP_PLANES)
            .filter(|&i| cp.enabled[i])
            .map(|i| (i, cp.planes[i].map(|v| v as f32).into()))
            .collect();
        let two_side = lighting.as_ref().is_some_and(|l| l.two_side);
        // The clipper carries the rasterizer's slots, and the back colours and clip
        // distances when a later step reads them.
        let nattr = if !clip_planes.is_empty() {
            NATTR
        } else if two_side {
            ATTR_CLIP_DIST
        } else {
            raster_attrs(units, sum_fog)
        };
        let needs_eye = lighting.as_ref().is_some_and(|l| l.needs_eye)
            || fog == Some(GL_FRAGMENT_DEPTH)
            || !clip_planes.is_empty()
            || texgen.iter().any(texgen::TexGen::any);
        let mut program = VertexProgram {
            mvp: Mat4::IDENTITY,
            texgen,
            normal_matrix: glam::Mat3::IDENTITY,
            tex_matrix: [None; MAX_TEXTURE_UNITS],
            units,
            nattr,
            guard,
            vp: [
                v.x as f32 + hw,
                v.y as f32 + hh,
                hw,
                hh,
                ((v.far - v.near) / 2.0) as f32,
                ((v.far + v.near) / 2.0) as f32,
            ],
            flat: state.lighting.shade_model == GL_FLAT,
            cull: state
                .polygon
                .cull_face_enabled
                .then_some(state.polygon.cull_face),
            front_ccw: state.polygon.front_face == GL_CCW,
            prims: assemble::PrimSetup::new(state),
            modelview: Mat4::IDENTITY,
            secondary: lighting.is_none() && state.fog.color_sum,
            lighting,
            fog,
            clip_planes,
            needs_eye,
            normalize: state.transform.normalize,
        };
        program.set_matrices(state);
        program
    }

    /// Bring the program up to date after a change of the modelview, projection or
    /// texture matrices alone: the same program `new` would build, without building
    /// (or allocating) the rest again.
    pub fn set_matrices(&mut self, state: &State) {
        let modelview = *state.modelview();
        self.mvp = *state.matrices.projection.top() * modelview;
        self.modelview = modelview;
        self.normal_matrix = glam::Mat3::from_mat4(modelview).inverse().transpose();
        let units = self.units;
        self.tex_matrix = std::array::from_fn(|u| {
            let m = *state.matrices.texture[u].top();
            (u < units && m != Mat4::IDENTITY).then_some(m)
        });
        if let Some(l) = &mut self.lighting {
            l.set_matrices(state);
        }
        self.prims.set_matrices(state);
    }

    /// Transform one vertex with the current attributes.
    pub fn vertex(&self, state: &State, obj: Vec4) -> ClipVertex {
        let mut v = ClipVertex::ZERO;
        self.vertex_into(VertexInput::of(state), obj, &mut v);
        v
    }

    /// [`VertexProgram::vertex`] of the vertex at `obj` with inputs `input`, into
    /// `out`, which must be [`ClipVertex::ZERO`] (a primitive's vertex storage takes
    /// it there: no copy of the vertex on its way). A pure function of its arguments:
    /// vertices may be processed in any order, on any thread.
    pub fn vertex_into(&self, input: VertexInput<'_>, obj: Vec4, out: &mut ClipVertex) {
        debug_assert!(out.attr.iter().all(|&a| a.to_bits() == 0));
        let cur = input.current;
        let attr = &mut out.attr;
        let eye = if self.needs_eye {
            self.modelview * obj
        } else {
            Vec4::W
        };
        match &self.lighting {
            // Lighting or not, the colours are clamped to [0, 1] before they are
            // interpolated (spec 2.14.6): an infinite component is 1 at every
            // fragment, not the NaN of inf − inf. max() takes NaN to 0, as Mesa does.
            None => {
                // Not clamp(): it keeps NaN.
                #[allow(clippy::manual_clamp)]
                let unit = |c: f32| c.max(0.0).min(1.0);
                for (a, &c) in attr[ATTR_COLOR..ATTR_COLOR + 4].iter_mut().zip(&cur.color) {
                    *a = unit(c);
                }
                if self.secondary {
                    let s = &mut attr[ATTR_SECONDARY..ATTR_SECONDARY + 3];
                    for (a, &c) in s.iter_mut().zip(&cur.secondary_color) {
                        *a = unit(c);
                    }
                }
            }
            Some(l) => {
                let n = l.eye_normal(cur.normal);
                let v = if eye.w != 0.0 {
                    eye.truncate() / eye.w
                } else {
                    eye.truncate()
                };
                let materials = input.material;
                let front = l.shade(&materials[0], n, v);
                attr[ATTR_COLOR..ATTR_COLOR + 4].copy_from_slice(&front.primary);
                attr[ATTR_SECONDARY..ATTR_SECONDARY + 3].copy_from_slice(&front.secondary);
                if l.two_side {
                    // The back face is lit with the reversed normal (spec 2.13.1).
                    let back = l.shade(&materials[1], -n, v);
                    let b = ATTR_BACK_COLOR;
                    attr[b..b + 4].copy_from_slice(&back.primary);
                    attr[b + 4..b + 7].copy_from_slice(&back.secondary);
                }
            }
        }
        match self.fog {
            // The eye-plane approximation |z_e| of the distance (spec 3.10), which is
            // what llvmpipe computes (measured with fog.c).
            Some(GL_FRAGMENT_DEPTH) => attr[ATTR_FOG] = eye.z.abs(),
            // The fog coordinate as given: Mesa takes its absolute value, the spec
            // does not (a negative coordinate gives f > 1, clamped to 1).
            Some(_) => attr[ATTR_FOG] = cur.fog_coord,
            None => {}
        }
        for &(i, p) in &self.clip_planes {
            attr[ATTR_CLIP_DIST + i] = p.dot(eye);
        }
        for u in 0..self.units {
            let mut tc = cur.tex_coord[u];
            let g = &self.texgen[u];
            if g.any() {
                // The normal as lighting takes it (normalized or rescaled as enabled).
                let normal = if g.needs_normal() {
                    match &self.lighting {
                        Some(l) => l.eye_normal(cur.normal),
                        None => {
                            let n = self.normal_matrix * glam::Vec3::from_array(cur.normal);
                            if self.normalize {
                                n.normalize_or_zero()
                            } else {
                                n
                            }
                        }
                    }
                } else {
                    glam::Vec3::ZERO
                };
                tc = g.generate(obj, eye, normal, tc);
            }
            let tc = Vec4::from_array(tc);
            let tc = match &self.tex_matrix[u] {
                Some(m) => *m * tc,
                None => tc,
            };
            attr[ATTR_TEX0 + 4 * u..ATTR_TEX0 + 4 * u + 4].copy_from_slice(&tc.to_array());
        }
        out.clip = self.mvp * obj;
        out.edge = cur.edge_flag;
        out.point_size = self.prims.point_size(obj);
    }

    /// After clipping, pick the colours of the side a polygon shows (spec 2.13.1: the
    /// back colours when two-sided lighting is on and the polygon faces back) and,
    /// under flat shading, spread the provoking vertex's colours. Returns the flat
    /// primary colour the rasterizer takes.
    pub(crate) fn face_colors(
        &self,
        win: &mut [WinVertex],
        provoking: &ClipVertex,
        front: bool,
    ) -> Option<[f32; 4]> {
        let back = !front && self.lighting.as_ref().is_some_and(|l| l.two_side);
        let src = if back { ATTR_BACK_COLOR } else { ATTR_COLOR };
        if back && !self.flat {
            for v in win.iter_mut() {
                v.attr.copy_within(src..src + 7, ATTR_COLOR);
            }
        }
        if !self.flat {
            return None;
        }
        let p = &provoking.attr;
        for v in win.iter_mut() {
            v.attr[ATTR_SECONDARY..ATTR_SECONDARY + 3].copy_from_slice(&p[src + 4..src + 7]);
        }
        Some([p[src], p[src + 1], p[src + 2], p[src + 3]])
    }

    pub(crate) fn window(&self, c: &ClipVertex) -> WinVertex {
        let inv_w = 1.0 / c.clip.w;
        WinVertex {
            x: c.clip.x * inv_w * self.vp[2] + self.vp[0],
            y: c.clip.y * inv_w * self.vp[3] + self.vp[1],
            z: c.clip.z * inv_w * self.vp[4] + self.vp[5],
            inv_w,
            attr: c.attr,
            size: c.point_size,
        }
    }
}

/// Vertices given inside glBegin/glEnd and not yet processed, each position with the
/// current attributes it was given with. They are processed together when the
/// primitive needs them (glEnd, a batch split, an already processed vertex joining):
/// a long batch in parallel on the rasterizer's threads, which are idle while the
/// calling thread issues vertices. The result is the same as processing each vertex
/// at its glVertex, since processing is a pure function of the vertex's inputs.
#[derive(Default)]
pub struct Deferred {
    vertices: Vec<(Vec4, Current)>,
    /// The materials the deferred vertices are lit with, and their serial number.
    material: [Material; 2],
    material_serial: u64,
}

/// Batches shorter than this are processed on the calling thread.
const PARALLEL_VERTICES: usize = 512;
/// Vertices a job of a parallel batch processes.
const VERTEX_CHUNK: usize = 256;

impl Deferred {
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    /// Defer the vertex at `obj` with the current attributes of `state`. When
    /// lighting will read a material other than the deferred vertices', those are
    /// processed into `out` first.
    pub fn push(
        &mut self,
        program: &VertexProgram,
        state: &State,
        obj: Vec4,
        out: &mut Vec<ClipVertex>,
    ) {
        let serial = state.lighting.material_serial();
        if program.lighting.is_some() && self.material_serial != serial {
            self.settle(program, out);
            self.material.clone_from(state.lighting.material());
            self.material_serial = serial;
        }
        self.vertices.push((obj, state.current.clone()));
    }

    /// Process the deferred vertices, in order, onto the end of `out`.
    pub fn settle(&mut self, program: &VertexProgram, out: &mut Vec<ClipVertex>) {
        if self.vertices.is_empty() {
            return;
        }
        let start = out.len();
        out.resize(start + self.vertices.len(), ClipVertex::ZERO);
        let material = &self.material;
        let run = |out: &mut [ClipVertex], given: &[(Vec4, Current)]| {
            for (v, (obj, current)) in out.iter_mut().zip(given) {
                program.vertex_into(VertexInput { current, material }, *obj, v);
            }
        };
        let (out, given) = (&mut out[start..], &self.vertices[..]);
        if given.len() >= PARALLEL_VERTICES {
            use rayon::prelude::*;
            crate::raster::in_pool(|| {
                out.par_chunks_mut(VERTEX_CHUNK)
                    .zip(given.par_chunks(VERTEX_CHUNK))
                    .for_each(|(out, given)| run(out, given))
            });
        } else {
            run(out, given);
        }
        self.vertices.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A program whose matrices were brought up to date is the program `new` builds
    /// from the new matrices, in every part that reads them (lighting's normal matrix
    /// with rescaling, point attenuation, texture matrices, clip planes, texgen).
    #[test]
    fn set_matrices_gives_what_new_builds() {
        let mut s = State::new();
        s.lighting.enabled = true;
        s.lighting.lights[0].enabled = true;
        s.lighting.lights[2].enabled = true;
        s.lighting.lights[2].position = [1.0, 2.0, 3.0, 1.0];
        s.transform.rescale_normal = true;
        s.points.attenuation = [1.0, 0.1, 0.01];
        s.transform.clip.enabled[1] = true;
        s.transform.clip.planes[1] = [1.0, 0.5, 0.0, -2.0];
        s.texture.units[0].gen_enabled[0] = true;
        let units = 2;
        let mut program = VertexProgram::new(&s, units);
        *s.matrices.modelview.top_mut() = Mat4::from_rotation_z(0.3)
            * Mat4::from_scale(glam::Vec3::new(2.0, 0.5, 3.0))
            * Mat4::from_translation(glam::Vec3::new(1.0, -2.0, 4.0));
        *s.matrices.projection.top_mut() = Mat4::perspective_rh_gl(0.9, 1.3, 0.5, 40.0);
        *s.matrices.texture[1].top_mut() = Mat4::from_scale(glam::Vec3::splat(4.0));
        *s.matrices.texture[3].top_mut() = Mat4::from_scale(glam::Vec3::splat(2.0));
        assert_ne!(program, VertexProgram::new(&s, units));
        program.set_matrices(&s);
        assert_eq!(program, VertexProgram::new(&s, units));
        // Back to identity texture matrices: no texture-matrix step at all.
        *s.matrices.texture[1].top_mut() = Mat4::IDENTITY;
        program.set_matrices(&s);
        assert_eq!(program, VertexProgram::new(&s, units));
        assert_eq!(program.tex_matrix, [None; MAX_TEXTURE_UNITS]);
    }
}
