//! Selection and feedback (spec 5.2, 5.3): the render modes in which assembled
//! primitives, after clipping, culling and the polygon mode, go not to the rasterizer but
//! into arrays the application reads back.
//!
//! The arrays are the caller's memory. The core never touches it: it keeps the values it
//! would write (never more than the caller's size) and the C entry point of glRenderMode
//! copies them out, which the spec allows ("values are not guaranteed to be written into
//! the array until RenderMode is called").

use std::sync::Arc;

use crate::framebuffer::Framebuffer;
use crate::gl::*;
use crate::raster::{ATTR_COLOR, ATTR_TEX0, DrawState, Rasterizer, WinVertex};

/// GL_MAX_NAME_STACK_DEPTH (the spec's minimum).
pub const MAX_NAME_STACK_DEPTH: usize = 64;

/// A caller's array: its address and how many values it holds. Only `ffi` turns the
/// address back into a pointer.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ClientArray {
    pub addr: usize,
    pub len: usize,
}

/// Selection state (spec 5.2): the array, the name stack, the pending hit.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    /// None until glSelectBuffer is called.
    pub buffer: Option<ClientArray>,
    /// Hit-record values written since selection mode was entered.
    pub values: Vec<u32>,
    pub hit_records: i32,
    pub overflow: bool,
    pub names: Vec<u32>,
    /// A hit since the name stack last changed, and its depth range in window z.
    pub hit: bool,
    pub min_z: f32,
    pub max_z: f32,
}

impl Selection {
    /// A primitive (or raster position) intersected the clip volume at window depth z.
    pub fn hit(&mut self, z: f32) {
        let z = z.clamp(0.0, 1.0);
        if self.hit {
            self.min_z = self.min_z.min(z);
            self.max_z = self.max_z.max(z);
        } else {
            (self.hit, self.min_z, self.max_z) = (true, z, z);
        }
    }

    /// Write the pending hit record, if any: the name count, the depth range scaled to
    /// 2^32 − 1, the names bottom first; as much of it as fits.
    pub fn write_hit_record(&mut self) {
        if !self.hit {
            return;
        }
        self.hit = false;
        let scale = |z: f32| (z as f64 * u32::MAX as f64).round() as u32;
        let record = [
            self.names.len() as u32,
            scale(self.min_z),
            scale(self.max_z),
        ];
        let cap = self.buffer.map_or(0, |b| b.len);
        for &v in record.iter().chain(&self.names) {
            if self.values.len() < cap {
                self.values.push(v);
            } else {
                self.overflow = true;
            }
        }
        self.hit_records += 1;
    }

    /// Entering selection mode, and what RenderMode resets when it leaves it.
    pub fn reset(&mut self) {
        self.values.clear();
        self.hit_records = 0;
        self.overflow = false;
        self.names.clear();
        self.hit = false;
    }
}

/// Feedback state (spec 5.3).
#[derive(Clone, Debug)]
pub struct Feedback {
    /// None until glFeedbackBuffer is called.
    pub buffer: Option<ClientArray>,
    /// GL_2D … GL_4D_COLOR_TEXTURE.
    pub type_: GLenum,
    pub values: Vec<f32>,
    pub overflow: bool,
    /// The next line starts a new stipple pattern (LINE_RESET_TOKEN).
    pub line_reset: bool,
    /// Every line of the current primitive resets the stipple (GL_LINES).
    pub independent_lines: bool,
}

impl Default for Feedback {
    fn default() -> Self {
        Feedback {
            buffer: None,
            type_: GL_2D,
            values: Vec::new(),
            overflow: false,
            line_reset: true,
            independent_lines: false,
        }
    }
}

impl Feedback {
    /// Values per vertex of a feedback type (table 5.2, RGBA: k = 4); None if not a type.
    pub fn vertex_size(type_: GLenum) -> Option<usize> {
        Some(match type_ {
            GL_2D => 2,
            GL_3D => 3,
            GL_3D_COLOR => 7,
            GL_3D_COLOR_TEXTURE => 11,
            GL_4D_COLOR_TEXTURE => 12,
            _ => return None,
        })
    }

    pub fn push(&mut self, v: f32) {
        if self.values.len() < self.buffer.map_or(0, |b| b.len) {
            self.values.push(v);
        } else {
            self.overflow = true;
        }
    }

    pub fn token(&mut self, token: GLenum) {
        self.push(token as f32);
    }

    /// One vertex as the feedback type lists it: window x, y, z; clip w; the primary
    /// colour (clamped, as after lighting, 2.14.6); unit 0's texture coordinates.
    pub fn vertex(&mut self, pos: [f32; 4], color: [f32; 4], tex: [f32; 4]) {
        let (z, colour, texture, w) = match self.type_ {
            GL_2D => (false, false, false, false),
            GL_3D => (true, false, false, false),
            GL_3D_COLOR => (true, true, false, false),
            GL_3D_COLOR_TEXTURE => (true, true, true, false),
            _ => (true, true, true, true),
        };
        self.push(pos[0]);
        self.push(pos[1]);
        if z {
            self.push(pos[2]);
        }
        if w {
            self.push(pos[3]);
        }
        if colour {
            color.iter().for_each(|&c| self.push(c.clamp(0.0, 1.0)));
        }
        if texture {
            tex.iter().for_each(|&t| self.push(t));
        }
    }

    fn win_vertex(&mut self, v: &WinVertex) {
        let a = &v.attr;
        let color = [
            a[ATTR_COLOR],
            a[ATTR_COLOR + 1],
            a[ATTR_COLOR + 2],
            a[ATTR_COLOR + 3],
        ];
        let tex = [
            a[ATTR_TEX0],
            a[ATTR_TEX0 + 1],
            a[ATTR_TEX0 + 2],
            a[ATTR_TEX0 + 3],
        ];
        self.vertex([v.x, v.y, v.z, 1.0 / v.inv_w], color, tex);
    }

    /// Entering feedback mode, and what RenderMode resets when it leaves it.
    pub fn reset(&mut self) {
        self.values.clear();
        self.overflow = false;
        self.line_reset = true;
    }
}

/// The render mode (spec 5.2: RENDER, SELECT or FEEDBACK) and the two sinks.
#[derive(Clone, Debug)]
pub struct RenderModes {
    pub mode: GLenum,
    pub select: Selection,
    pub feedback: Feedback,
}

impl Default for RenderModes {
    fn default() -> Self {
        RenderModes {
            mode: GL_RENDER,
            select: Selection::default(),
            feedback: Feedback::default(),
        }
    }
}

impl RenderModes {
    /// Where the primitives of one glBegin/glEnd (of `mode`) go.
    pub fn output<'a>(&'a mut self, raster: &'a mut Rasterizer, mode: GLenum) -> Output<'a> {
        match self.mode {
            GL_SELECT => Output::Select(&mut self.select),
            GL_FEEDBACK => {
                // Separate lines each start a stipple pattern; strips and loops only
                // their first segment (spec 3.4.2).
                self.feedback.line_reset = true;
                self.feedback.independent_lines = mode == GL_LINES;
                Output::Feedback(&mut self.feedback)
            }
            _ => Output::Render(raster),
        }
    }
}

/// Where `Sink` sends the points, lines and triangles it assembled, in window
/// coordinates after clipping, culling and the polygon mode.
pub enum Output<'a> {
    Render(&'a mut Rasterizer),
    Select(&'a mut Selection),
    Feedback(&'a mut Feedback),
}

impl Output<'_> {
    pub fn triangle(
        &mut self,
        fb: &mut Framebuffer,
        state: &Arc<DrawState>,
        v: [&WinVertex; 3],
        flat: Option<[f32; 4]>,
    ) {
        match self {
            Output::Render(r) => r.triangle(fb, state, v, flat),
            Output::Select(s) => v.iter().for_each(|p| s.hit(p.z)),
            Output::Feedback(f) => {
                f.token(GL_POLYGON_TOKEN);
                f.push(3.0);
                v.iter().for_each(|p| f.win_vertex(&with_flat(p, flat)));
            }
        }
    }

    pub fn line(
        &mut self,
        fb: &mut Framebuffer,
        state: &Arc<DrawState>,
        v: [&WinVertex; 2],
        flat: Option<[f32; 4]>,
    ) {
        match self {
            Output::Render(r) => r.line(fb, state, v, flat),
            Output::Select(s) => v.iter().for_each(|p| s.hit(p.z)),
            Output::Feedback(f) => {
                let reset = f.line_reset || f.independent_lines;
                f.line_reset = false;
                f.token(if reset {
                    GL_LINE_RESET_TOKEN
                } else {
                    GL_LINE_TOKEN
                });
                v.iter().for_each(|p| f.win_vertex(&with_flat(p, flat)));
            }
        }
    }

    pub fn point(&mut self, fb: &mut Framebuffer, state: &Arc<DrawState>, v: &WinVertex) {
        match self {
            Output::Render(r) => r.point(fb, state, v),
            Output::Select(s) => s.hit(v.z),
            Output::Feedback(f) => {
                f.token(GL_POINT_TOKEN);
                f.win_vertex(v);
            }
        }
    }

    /// The line stipple counter restarts (spec 3.4.2): in feedback the next line is a
    /// LINE_RESET_TOKEN. (The rasterizer keeps no stipple counter yet.)
    pub fn reset_line_stipple(&mut self) {
        match self {
            Output::Render(r) => r.reset_line_stipple(),
            Output::Feedback(f) => f.line_reset = true,
            Output::Select(_) => {}
        }
    }
}

/// A vertex with the provoking vertex's colour under flat shading (spec 2.14.7): the
/// colours fed back are the ones the primitive would be drawn with.
fn with_flat(v: &WinVertex, flat: Option<[f32; 4]>) -> WinVertex {
    let mut v = *v;
    if let Some(c) = flat {
        v.attr[ATTR_COLOR..ATTR_COLOR + 4].copy_from_slice(&c);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hit_records_scale_depth_and_truncate() {
        let mut s = Selection {
            buffer: Some(ClientArray { addr: 0, len: 6 }),
            ..Default::default()
        };
        s.names = vec![7, 9];
        s.hit(0.5);
        s.hit(1.0);
        s.hit(0.25);
        s.write_hit_record();
        assert_eq!(s.values, vec![2, 1073741824, u32::MAX, 7, 9]);
        assert!(!s.overflow);
        // No hit since: nothing written.
        s.write_hit_record();
        assert_eq!(s.hit_records, 1);
        s.hit(0.0);
        s.write_hit_record();
        assert_eq!(s.values, vec![2, 1073741824, u32::MAX, 7, 9, 2]);
        assert!(s.overflow);
        assert_eq!(s.hit_records, 2);
    }

    #[test]
    fn feedback_types_have_table_5_2_sizes() {
        for (t, n) in [
            (GL_2D, 2),
            (GL_3D, 3),
            (GL_3D_COLOR, 7),
            (GL_3D_COLOR_TEXTURE, 11),
            (GL_4D_COLOR_TEXTURE, 12),
        ] {
            let mut f = Feedback {
                buffer: Some(ClientArray { addr: 0, len: 100 }),
                type_: t,
                ..Default::default()
            };
            f.vertex(
                [1.0, 2.0, 0.5, 2.0],
                [2.0, 0.5, -1.0, 1.0],
                [0.1, 0.2, 0.3, 1.0],
            );
            assert_eq!(f.values.len(), n);
            assert_eq!(Feedback::vertex_size(t), Some(n));
            if n >= 7 {
                // Colours are clamped; w comes after z.
                let c = if n == 12 { 4 } else { 3 };
                assert_eq!(f.values[c..c + 4], [1.0, 0.5, 0.0, 1.0]);
            }
        }
    }
}
