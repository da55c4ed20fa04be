//! The vertex stage (spec 2.6–2.12): immediate-mode vertices are transformed as they
//! arrive (modelview, projection, texture matrices), assembled into the primitive that
//! glBegin named, clipped, mapped to window coordinates and handed to the rasterizer.

pub mod clip;

use std::sync::Arc;

use glam::{Mat4, Vec4};

use crate::framebuffer::Framebuffer;
use crate::gl::*;
use crate::raster::{ATTR_COLOR, ATTR_TEX0, DrawState, NATTR, Rasterizer, WinVertex};
use crate::state::{MAX_TEXTURE_UNITS, State};
use clip::{ClipVertex, clip_line, clip_polygon, outcode};

/// What the vertex stage needs, snapshotted at glBegin (state cannot change inside).
#[derive(Clone)]
pub struct VertexProgram {
    pub mvp: Mat4,
    pub tex_matrix: [Option<Mat4>; MAX_TEXTURE_UNITS],
    pub units: usize,
    pub nattr: usize,
    pub guard: f32,
    /// Viewport: centre and half-extent in x and y; depth scale and offset.
    pub vp: [f32; 6],
    pub flat: bool,
    pub cull: Option<GLenum>,
    pub front_ccw: bool,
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
        VertexProgram {
            mvp,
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
        }
    }

    /// Transform one vertex with the current attributes.
    pub fn vertex(&self, state: &State, obj: Vec4) -> ClipVertex {
        let mut attr = [0.0; NATTR];
        attr[ATTR_COLOR..ATTR_COLOR + 4].copy_from_slice(&state.current.color);
        for u in 0..self.units {
            let tc = Vec4::from_array(state.current.tex_coord[u]);
            let tc = match &self.tex_matrix[u] {
                Some(m) => *m * tc,
                None => tc,
            };
            attr[ATTR_TEX0 + 4 * u..ATTR_TEX0 + 4 * u + 4].copy_from_slice(&tc.to_array());
        }
        ClipVertex {
            clip: self.mvp * obj,
            attr,
        }
    }

    fn window(&self, c: &ClipVertex) -> WinVertex {
        let inv_w = 1.0 / c.clip.w;
        WinVertex {
            x: c.clip.x * inv_w * self.vp[2] + self.vp[0],
            y: c.clip.y * inv_w * self.vp[3] + self.vp[1],
            z: c.clip.z * inv_w * self.vp[4] + self.vp[5],
            inv_w,
            attr: c.attr,
        }
    }
}

/// Where assembled primitives go.
pub struct Sink<'a> {
    pub vp: &'a VertexProgram,
    pub raster: &'a mut Rasterizer,
    pub fb: &'a mut Framebuffer,
    pub state: &'a Arc<DrawState>,
}

impl Sink<'_> {
    fn flat_color(&self, v: &ClipVertex) -> Option<[f32; 4]> {
        self.vp
            .flat
            .then(|| [v.attr[0], v.attr[1], v.attr[2], v.attr[3]])
    }

    pub fn triangle(
        &mut self,
        a: &ClipVertex,
        b: &ClipVertex,
        c: &ClipVertex,
        provoking: &ClipVertex,
    ) {
        let flat = self.flat_color(provoking);
        let g = self.vp.guard;
        let codes = [a, b, c].map(|v| outcode(v.clip, g));
        let win: Vec<WinVertex> = if codes.iter().all(|&c| c == 0) {
            [a, b, c].iter().map(|v| self.vp.window(v)).collect()
        } else if codes[0] & codes[1] & codes[2] != 0 {
            return;
        } else {
            clip_polygon(&[*a, *b, *c], g, self.vp.nattr)
                .iter()
                .filter(|v| v.clip.w > 0.0)
                .map(|v| self.vp.window(v))
                .collect()
        };
        if win.len() < 3 {
            return;
        }
        // Facing from the signed window-space area of the (clipped) polygon (spec 2.14.1).
        let mut area2 = 0.0f64;
        for i in 0..win.len() {
            let (p, q) = (&win[i], &win[(i + 1) % win.len()]);
            area2 += p.x as f64 * q.y as f64 - q.x as f64 * p.y as f64;
        }
        let front = (area2 > 0.0) == self.vp.front_ccw;
        match self.vp.cull {
            Some(GL_FRONT_AND_BACK) => return,
            Some(GL_FRONT) if front => return,
            Some(GL_BACK) if !front => return,
            _ => {}
        }
        for i in 1..win.len() - 1 {
            self.raster
                .triangle(self.fb, self.state, [&win[0], &win[i], &win[i + 1]], flat);
        }
    }

    pub fn line(&mut self, a: &ClipVertex, b: &ClipVertex, provoking: &ClipVertex) {
        let flat = self.flat_color(provoking);
        if let Some((a, b)) = clip_line(a, b, self.vp.guard, self.vp.nattr)
            && a.clip.w > 0.0
            && b.clip.w > 0.0
        {
            let (wa, wb) = (self.vp.window(&a), self.vp.window(&b));
            self.raster.line(self.fb, self.state, [&wa, &wb], flat);
        }
    }

    pub fn point(&mut self, a: &ClipVertex) {
        // Points are clipped against the exact view volume (spec 2.12).
        if outcode(a.clip, 1.0) == 0 && a.clip.w > 0.0 {
            let w = self.vp.window(a);
            self.raster.point(self.fb, self.state, &w);
        }
    }

    /// Primitive assembly (spec 2.6.1) with the provoking vertices of table 2.12.
    pub fn assemble(&mut self, mode: GLenum, v: &[ClipVertex]) {
        let n = v.len();
        match mode {
            GL_POINTS => v.iter().for_each(|p| self.point(p)),
            GL_LINES => {
                for i in (0..n / 2 * 2).step_by(2) {
                    self.line(&v[i], &v[i + 1], &v[i + 1]);
                }
            }
            GL_LINE_STRIP | GL_LINE_LOOP if n >= 2 => {
                for i in 0..n - 1 {
                    self.line(&v[i], &v[i + 1], &v[i + 1]);
                }
                if mode == GL_LINE_LOOP {
                    self.line(&v[n - 1], &v[0], &v[0]);
                }
            }
            GL_TRIANGLES => {
                for i in (0..n / 3 * 3).step_by(3) {
                    self.triangle(&v[i], &v[i + 1], &v[i + 2], &v[i + 2]);
                }
            }
            GL_TRIANGLE_STRIP => {
                for i in 2..n {
                    // Keep every triangle's winding the same as the first's.
                    if i % 2 == 0 {
                        self.triangle(&v[i - 2], &v[i - 1], &v[i], &v[i]);
                    } else {
                        self.triangle(&v[i - 1], &v[i - 2], &v[i], &v[i]);
                    }
                }
            }
            GL_TRIANGLE_FAN => {
                for i in 2..n {
                    self.triangle(&v[0], &v[i - 1], &v[i], &v[i]);
                }
            }
            GL_QUADS => {
                for i in (0..n / 4 * 4).step_by(4) {
                    self.quad(&v[i], &v[i + 1], &v[i + 2], &v[i + 3]);
                }
            }
            GL_QUAD_STRIP => {
                let mut i = 0;
                while i + 3 < n {
                    self.quad(&v[i], &v[i + 1], &v[i + 3], &v[i + 2]);
                    i += 2;
                }
            }
            GL_POLYGON if n >= 3 => {
                for i in 1..n - 1 {
                    self.triangle(&v[0], &v[i], &v[i + 1], &v[0]);
                }
            }
            _ => {}
        }
    }

    /// A quad a-b-c-d as two triangles sharing the b–d diagonal; the caller names the
    /// provoking vertex d.
    fn quad(&mut self, a: &ClipVertex, b: &ClipVertex, c: &ClipVertex, d: &ClipVertex) {
        self.triangle(a, b, d, d);
        self.triangle(b, c, d, d);
    }
}
