//! Matrix stacks (spec 2.11.2). Depths are the spec's minimums or more: modelview 32,
//! projection and texture 2 (we give 16 each, like Mesa's 32/32/10 order of magnitude).

use glam::Mat4;

use crate::gl::*;

pub const MODELVIEW_STACK_DEPTH: usize = 32;
pub const PROJECTION_STACK_DEPTH: usize = 32;
pub const TEXTURE_STACK_DEPTH: usize = 10;

#[derive(Clone, Debug)]
pub struct MatrixStack {
    stack: Vec<Mat4>,
    max_depth: usize,
}

impl MatrixStack {
    pub fn new(max_depth: usize) -> Self {
        MatrixStack {
            stack: vec![Mat4::IDENTITY],
            max_depth,
        }
    }
    pub fn top(&self) -> &Mat4 {
        self.stack.last().expect("matrix stack is never empty")
    }
    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.stack.last_mut().expect("matrix stack is never empty")
    }
    pub fn depth(&self) -> usize {
        self.stack.len()
    }
    pub fn max_depth(&self) -> usize {
        self.max_depth
    }
    /// glPushMatrix: GL_STACK_OVERFLOW when full.
    pub fn push(&mut self) -> Result<(), GLenum> {
        if self.stack.len() >= self.max_depth {
            return Err(GL_STACK_OVERFLOW);
        }
        let top = *self.top();
        self.stack.push(top);
        Ok(())
    }
    /// glPopMatrix: GL_STACK_UNDERFLOW when only one matrix is left.
    pub fn pop(&mut self) -> Result<(), GLenum> {
        if self.stack.len() <= 1 {
            return Err(GL_STACK_UNDERFLOW);
        }
        self.stack.pop();
        Ok(())
    }
}

/// glRotate's matrix (spec 2.11.2), angle in degrees about (x, y, z).
pub fn rotation(angle_deg: f32, x: f32, y: f32, z: f32) -> Mat4 {
    let len = (x * x + y * y + z * z).sqrt();
    if len == 0.0 || !len.is_finite() {
        // The spec leaves a zero axis undefined; Mesa leaves the matrix unchanged.
        return Mat4::IDENTITY;
    }
    let (x, y, z) = (x / len, y / len, z / len);
    let (s, c) = angle_deg.to_radians().sin_cos();
    let t = 1.0 - c;
    Mat4::from_cols_array(&[
        x * x * t + c,
        y * x * t + z * s,
        x * z * t - y * s,
        0.0,
        x * y * t - z * s,
        y * y * t + c,
        y * z * t + x * s,
        0.0,
        x * z * t + y * s,
        y * z * t - x * s,
        z * z * t + c,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
    ])
}

/// glOrtho's matrix (spec 2.11.2).
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
    let m = [
        2.0 / (r - l),
        0.0,
        0.0,
        0.0,
        0.0,
        2.0 / (t - b),
        0.0,
        0.0,
        0.0,
        0.0,
        -2.0 / (f - n),
        0.0,
        -(r + l) / (r - l),
        -(t + b) / (t - b),
        -(f + n) / (f - n),
        1.0,
    ];
    Mat4::from_cols_array(&m.map(|v| v as f32))
}

/// glFrustum's matrix (spec 2.11.2).
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
    let m = [
        2.0 * n / (r - l),
        0.0,
        0.0,
        0.0,
        0.0,
        2.0 * n / (t - b),
        0.0,
        0.0,
        (r + l) / (r - l),
        (t + b) / (t - b),
        -(f + n) / (f - n),
        -1.0,
        0.0,
        0.0,
        -2.0 * f * n / (f - n),
        0.0,
    ];
    Mat4::from_cols_array(&m.map(|v| v as f32))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn push_pop_limits() {
        let mut s = MatrixStack::new(2);
        assert_eq!(s.pop(), Err(GL_STACK_UNDERFLOW));
        assert_eq!(s.push(), Ok(()));
        assert_eq!(s.push(), Err(GL_STACK_OVERFLOW));
        assert_eq!(s.depth(), 2);
        assert_eq!(s.pop(), Ok(()));
    }

    #[test]
    fn rotate_z_90() {
        let m = rotation(90.0, 0.0, 0.0, 1.0);
        let v = m * glam::Vec4::new(1.0, 0.0, 0.0, 1.0);
        assert!((v.x).abs() < 1e-6 && (v.y - 1.0).abs() < 1e-6);
    }

    #[test]
    fn ortho_maps_box_to_cube() {
        let m = ortho(0.0, 100.0, 0.0, 100.0, -1.0, 1.0);
        let v = m * glam::Vec4::new(100.0, 0.0, 0.0, 1.0);
        assert!((v.x - 1.0).abs() < 1e-6 && (v.y + 1.0).abs() < 1e-6);
    }
}
