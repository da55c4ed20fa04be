//! Selection and feedback commands (spec 5.2, 5.3): glRenderMode, glSelectBuffer, the
//! name stack, glFeedbackBuffer, glPassThrough, and the hooks the pixel commands and
//! the raster position call. The sinks themselves are in `vertex::feedback`.

use crate::commands::get::Val;
use crate::context::Context;
use crate::gl::*;
use crate::vertex::VertexProgram;
use crate::vertex::feedback::{ClientArray, Feedback, MAX_NAME_STACK_DEPTH};

/// What glRenderMode leaves in the caller's array when it ends a mode.
#[derive(Debug, PartialEq)]
pub enum Written {
    Select(ClientArray, Vec<u32>),
    Feedback(ClientArray, Vec<f32>),
}

impl Context {
    /// glRenderMode: the number of hit records (SELECT) or values (FEEDBACK) the mode
    /// being left produced, −1 after an overflow, 0 from RENDER; and the values to copy
    /// into the caller's array.
    pub fn render_mode(&mut self, mode: GLenum) -> (i32, Option<Written>) {
        if !self.outside_begin() {
            return (0, None);
        }
        if !matches!(mode, GL_RENDER | GL_SELECT | GL_FEEDBACK) {
            self.error(GL_INVALID_ENUM);
            return (0, None);
        }
        let r = &mut self.render;
        let no_buffer = match mode {
            GL_SELECT => r.select.buffer.is_none(),
            GL_FEEDBACK => r.feedback.buffer.is_none(),
            _ => false,
        };
        if no_buffer {
            self.error(GL_INVALID_OPERATION);
            return (0, None);
        }
        let result = match r.mode {
            GL_SELECT => {
                let s = &mut r.select;
                s.write_hit_record();
                let n = if s.overflow { -1 } else { s.hit_records };
                let buf = s.buffer.unwrap_or_default();
                let values = std::mem::take(&mut s.values);
                (n, Some(Written::Select(buf, values)))
            }
            GL_FEEDBACK => {
                let f = &mut r.feedback;
                let n = if f.overflow {
                    -1
                } else {
                    f.values.len() as i32
                };
                let buf = f.buffer.unwrap_or_default();
                let values = std::mem::take(&mut f.values);
                (n, Some(Written::Feedback(buf, values)))
            }
            _ => (0, None),
        };
        // Each mode starts at the beginning of its array with an empty name stack.
        r.select.reset();
        r.feedback.reset();
        r.mode = mode;
        result
    }

    /// glSelectBuffer: `buffer` is the caller's array of `n` values.
    pub fn select_buffer(&mut self, n: i32, buffer: usize) {
        if !self.outside_begin() {
            return;
        }
        if n < 0 || (buffer == 0 && n > 0) {
            return self.error(GL_INVALID_VALUE);
        }
        if self.render.mode == GL_SELECT {
            return self.error(GL_INVALID_OPERATION);
        }
        let s = &mut self.render.select;
        s.buffer = Some(ClientArray {
            addr: buffer,
            len: n as usize,
        });
        s.reset();
    }

    /// glFeedbackBuffer: `buffer` is the caller's array of `n` floats.
    pub fn feedback_buffer(&mut self, n: i32, type_: GLenum, buffer: usize) {
        if !self.outside_begin() {
            return;
        }
        if self.render.mode == GL_FEEDBACK {
            return self.error(GL_INVALID_OPERATION);
        }
        if n < 0 || (buffer == 0 && n > 0) {
            return self.error(GL_INVALID_VALUE);
        }
        if Feedback::vertex_size(type_).is_none() {
            return self.error(GL_INVALID_ENUM);
        }
        let f = &mut self.render.feedback;
        f.buffer = Some(ClientArray {
            addr: buffer,
            len: n as usize,
        });
        f.type_ = type_;
        f.reset();
    }

    /// glPassThrough: a marker in the feedback array; nothing in other modes.
    pub fn pass_through(&mut self, token: f32) {
        if !self.outside_begin() {
            return;
        }
        if self.render.mode == GL_FEEDBACK {
            let f = &mut self.render.feedback;
            f.token(GL_PASS_THROUGH_TOKEN);
            f.push(token);
        }
    }

    /// The name-stack commands act only in selection mode (spec 5.2); each first writes
    /// the hit record of the names it is about to change.
    fn name_stack(&mut self) -> bool {
        self.outside_begin() && self.render.mode == GL_SELECT
    }

    pub fn init_names(&mut self) {
        if self.name_stack() {
            let s = &mut self.render.select;
            s.write_hit_record();
            s.names.clear();
        }
    }

    pub fn push_name(&mut self, name: u32) {
        if !self.name_stack() {
            return;
        }
        let s = &mut self.render.select;
        s.write_hit_record();
        if s.names.len() >= MAX_NAME_STACK_DEPTH {
            return self.error(GL_STACK_OVERFLOW);
        }
        s.names.push(name);
    }

    pub fn pop_name(&mut self) {
        if !self.name_stack() {
            return;
        }
        let s = &mut self.render.select;
        s.write_hit_record();
        if s.names.pop().is_none() {
            self.error(GL_STACK_UNDERFLOW);
        }
    }

    pub fn load_name(&mut self, name: u32) {
        if !self.name_stack() {
            return;
        }
        let s = &mut self.render.select;
        if s.names.is_empty() {
            return self.error(GL_INVALID_OPERATION);
        }
        s.write_hit_record();
        if let Some(top) = s.names.last_mut() {
            *top = name;
        }
    }

    /// For glBitmap, glDrawPixels and glCopyPixels, called when the raster position is
    /// valid. In feedback mode it writes `token` (BITMAP_TOKEN, DRAW_PIXEL_TOKEN or
    /// COPY_PIXEL_TOKEN) and the raster position as a vertex: window x, y, z and clip w,
    /// the raster colour and texture coordinates (spec 5.3). In selection mode the pixel
    /// commands make no hit: the RasterPos that set the position did (5.2; see
    /// `raster_pos_hit`). True when the caller should go on and draw (RENDER mode).
    pub fn feedback_pixel_token(
        &mut self,
        token: GLenum,
        window_pos: [f32; 4],
        color: [f32; 4],
        tex: [f32; 4],
    ) -> bool {
        match self.render.mode {
            GL_FEEDBACK => {
                let f = &mut self.render.feedback;
                f.token(token);
                f.vertex(window_pos, color, tex);
                false
            }
            GL_SELECT => false,
            _ => true,
        }
    }

    /// For glRasterPos and glWindowPos, called when the resulting raster position is
    /// valid: a selection hit at its window depth (spec 5.2); nothing in other modes.
    pub fn raster_pos_hit(&mut self, window_z: f32) {
        if self.render.mode == GL_SELECT {
            self.render.select.hit(window_z);
        }
    }

    /// The vertex program of a primitive in selection or feedback mode: clipped exactly
    /// to the view volume (hits and fed-back vertices are those inside it, not the guard
    /// band's), texture unit 0's coordinates always computed (feedback returns them), and
    /// for selection every polygon filled: "selection is based on the polygon itself,
    /// regardless of the setting of PolygonMode" (5.2).
    pub(crate) fn select_feedback_program(&self, units: usize) -> VertexProgram {
        let mut s = self.state.clone();
        // Hit records and fed-back depths carry no polygon offset (5.2, 5.3).
        s.polygon.offset_point = false;
        s.polygon.offset_line = false;
        s.polygon.offset_fill = false;
        if self.render.mode == GL_SELECT {
            s.polygon.mode_front = GL_FILL;
            s.polygon.mode_back = GL_FILL;
        }
        let mut program = VertexProgram::new(&s, units.max(1));
        program.guard = 1.0;
        program
    }

    /// The array addresses glGetPointerv answers for GL_SELECTION_BUFFER_POINTER and
    /// GL_FEEDBACK_BUFFER_POINTER (0 before the array is given); None for another pname.
    pub fn select_feedback_pointer(&self, pname: GLenum) -> Option<usize> {
        let r = &self.render;
        match pname {
            GL_SELECTION_BUFFER_POINTER => Some(r.select.buffer.map_or(0, |b| b.addr)),
            GL_FEEDBACK_BUFFER_POINTER => Some(r.feedback.buffer.map_or(0, |b| b.addr)),
            _ => None,
        }
    }

    /// The selection and feedback queries (tables 6.31, 6.32).
    pub(crate) fn get_select(&self, pname: GLenum) -> Option<Vec<Val>> {
        let r = &self.render;
        let v = match pname {
            GL_RENDER_MODE => Val::E(r.mode),
            GL_NAME_STACK_DEPTH => Val::I(r.select.names.len() as i64),
            GL_MAX_NAME_STACK_DEPTH => Val::I(MAX_NAME_STACK_DEPTH as i64),
            GL_SELECTION_BUFFER_SIZE => Val::I(r.select.buffer.map_or(0, |b| b.len) as i64),
            GL_FEEDBACK_BUFFER_SIZE => Val::I(r.feedback.buffer.map_or(0, |b| b.len) as i64),
            GL_FEEDBACK_BUFFER_TYPE => Val::E(r.feedback.type_),
            _ => return None,
        };
        Some(vec![v])
    }
}
