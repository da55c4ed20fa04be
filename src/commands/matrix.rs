//! Matrix commands (spec 2.11.2).

use glam::Mat4;

use crate::context::Context;
use crate::gl::*;
use crate::state::dirty::Dirty;
use crate::state::matrix::{frustum, ortho, rotation};

impl Context {
    pub fn matrix_mode(&mut self, mode: GLenum) {
        if !matches!(mode, GL_MODELVIEW | GL_PROJECTION | GL_TEXTURE) {
            return self.error(GL_INVALID_ENUM);
        }
        if self.outside_begin_for(Dirty::NONE) {
            self.state.transform.matrix_mode = mode;
        }
    }

    pub fn load_matrix(&mut self, m: Mat4) {
        if self.outside_begin_for(Dirty::MATRIX) {
            *self.state.current_matrix().top_mut() = m;
        }
    }

    /// Post-multiply the current matrix: C ← C · M.
    pub fn mult_matrix(&mut self, m: Mat4) {
        if self.outside_begin_for(Dirty::MATRIX) {
            let top = self.state.current_matrix().top_mut();
            *top *= m;
        }
    }

    pub fn push_matrix(&mut self) {
        if self.outside_begin_for(Dirty::MATRIX) {
            let r = self.state.current_matrix().push();
            self.check(r);
        }
    }

    pub fn pop_matrix(&mut self) {
        if self.outside_begin_for(Dirty::MATRIX) {
            let r = self.state.current_matrix().pop();
            self.check(r);
        }
    }

    pub fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) {
        self.mult_matrix(rotation(angle, x, y, z));
    }

    pub fn translate(&mut self, x: f32, y: f32, z: f32) {
        self.mult_matrix(Mat4::from_translation(glam::Vec3::new(x, y, z)));
    }

    pub fn scale(&mut self, x: f32, y: f32, z: f32) {
        self.mult_matrix(Mat4::from_scale(glam::Vec3::new(x, y, z)));
    }

    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if l == r || b == t || n == f {
            return self.error(GL_INVALID_VALUE);
        }
        self.mult_matrix(ortho(l, r, b, t, n, f));
    }

    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            return self.error(GL_INVALID_VALUE);
        }
        self.mult_matrix(frustum(l, r, b, t, n, f));
    }
}
