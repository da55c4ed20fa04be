//! Primitive assembly (spec 2.6.1): the vertices of one glBegin/glEnd become points,
//! lines and triangles, which are clipped, culled by facing and handed to the rasterizer.

use std::sync::Arc;

use super::VertexProgram;
use super::clip::{ClipVertex, clip_line, clip_polygon, outcode};
use super::feedback::Output;
use crate::framebuffer::Framebuffer;
use crate::gl::*;
use crate::raster::{DrawState, WinVertex};

/// Where assembled primitives go.
pub struct Sink<'a> {
    pub vp: &'a VertexProgram,
    /// The rasterizer in GL_RENDER mode, the selection or feedback sink otherwise (it
    /// takes the rasterizer's calls, so assembly reads the same in every mode).
    pub raster: Output<'a>,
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
        let g = self.vp.guard;
        let codes = [a, b, c].map(|v| outcode(v, g));
        let mut win: Vec<WinVertex> = if codes.iter().all(|&c| c == 0) {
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
        let flat = self.vp.face_colors(&mut win, provoking, front);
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
        if outcode(a, 1.0) == 0 && a.clip.w > 0.0 {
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
                    // Split along the i – i+3 diagonal, as llvmpipe and softpipe both
                    // do (measured: the other diagonal moves texels on bumpy strips);
                    // i+3 is the provoking vertex (table 2.12).
                    let pv = &v[i + 3];
                    self.triangle(&v[i], &v[i + 1], &v[i + 3], pv);
                    self.triangle(&v[i], &v[i + 3], &v[i + 2], pv);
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
