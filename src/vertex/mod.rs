//! The vertex stage (spec 2.6–2.12): immediate-mode vertices are transformed as they
//! arrive (modelview, projection, texture matrices), assembled into the primitive that
//! glBegin named, clipped, mapped to window coordinates and handed to the rasterizer.

pub mod assemble;
pub mod clip;
pub mod texgen;

use glam::{Mat4, Vec4};

use crate::gl::*;
use crate::raster::{ATTR_COLOR, ATTR_TEX0, NATTR, WinVertex};
use crate::state::{MAX_TEXTURE_UNITS, State};
pub use assemble::Sink;
use clip::ClipVertex;

/// What the vertex stage needs, snapshotted at glBegin (state cannot change inside).
#[derive(Clone)]
pub struct VertexProgram {
    pub mvp: Mat4,
    /// Texture coordinate generation per unit, and what it needs from the vertex.
    pub texgen: [texgen::TexGen; MAX_TEXTURE_UNITS],
    pub modelview: Mat4,
    /// The inverse transpose of the modelview's upper 3×3, for eye-space normals.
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
}

impl VertexProgram {
    pub fn new(state: &State, units: usize) -> VertexProgram {
        let mvp = *state.matrices.projection.top() * *state.modelview();
        let tex_matrix = std::array::from_fn(|u| {
            let m = *state.matrices.texture[u].top();
            (u < units && m != Mat4::IDENTITY).then_some(m)
        });
        let v = &state.viewport;
        let (hw, hh) = (v.width as f32 / 2.0, v.height as f32 / 2.0);
        // Keep window coordinates within ±2^21 pixels whatever the viewport.
        let guard = ((1 << 21) as f32
            / (hw.max(hh).max(1.0) * 2.0 + v.x.abs().max(v.y.abs()) as f32))
            .max(1.0);
        let texgen = std::array::from_fn(|u| {
            let tu = &state.texture.units[u];
            texgen::TexGen {
                coords: std::array::from_fn(|i| {
                    (u < units && tu.gen_enabled[i]).then_some(tu.tex_gen[i])
                }),
            }
        });
        let modelview = *state.modelview();
        VertexProgram {
            mvp,
            texgen,
            modelview,
            normal_matrix: glam::Mat3::from_mat4(modelview).inverse().transpose(),
            tex_matrix,
            units,
            nattr: ATTR_TEX0 + 4 * units,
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
        }
    }

    /// Transform one vertex with the current attributes.
    pub fn vertex(&self, state: &State, obj: Vec4) -> ClipVertex {
        let mut attr = [0.0; NATTR];
        attr[ATTR_COLOR..ATTR_COLOR + 4].copy_from_slice(&state.current.color);
        for u in 0..self.units {
            let mut tc = state.current.tex_coord[u];
            let g = &self.texgen[u];
            if g.any() {
                let eye = self.modelview * obj;
                let normal = if g.needs_normal() {
                    let n = self.normal_matrix * glam::Vec3::from_array(state.current.normal);
                    if state.transform.normalize {
                        n.normalize_or_zero()
                    } else {
                        n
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
        ClipVertex {
            clip: self.mvp * obj,
            attr,
            edge: state.current.edge_flag,
            point_size: self.prims.point_size(obj),
        }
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
