//! Texture swizzle (ARB_texture_swizzle, section 3.8.13 of the 3.3 compatibility spec):
//! each component of the texture source colour (after the base-format expansion of table
//! 3.21 and, for depth textures, after the comparison and DEPTH_TEXTURE_MODE) is replaced
//! by another component, 0 or 1, before the texture environment sees it.
//!
//! A separate step after sampling, present only for textures whose swizzle is not the
//! identity: the rasterizer's fused single-texture paths never meet it.

use crate::gl::*;

/// Where each output component comes from: 0–3 an input component, 4 zero, 5 one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Swizzle([u8; 4]);

impl Swizzle {
    /// The swizzle of TEXTURE_SWIZZLE_R/G/B/A values (validated by glTexParameter), or
    /// None for the identity (RED, GREEN, BLUE, ALPHA), which needs no step.
    pub fn new(sources: [GLenum; 4]) -> Option<Swizzle> {
        let map = sources.map(|s| match s {
            GL_RED => 0,
            GL_GREEN => 1,
            GL_BLUE => 2,
            GL_ALPHA => 3,
            GL_ZERO => 4,
            _ => 5, // GL_ONE
        });
        (map != [0, 1, 2, 3]).then_some(Swizzle(map))
    }

    /// Cs' and As' from Cs and As.
    #[inline]
    pub fn apply(&self, c: [f32; 4]) -> [f32; 4] {
        let pick = |i: u8| match i {
            0..=3 => c[i as usize],
            4 => 0.0,
            _ => 1.0,
        };
        self.0.map(pick)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identity_is_no_step_and_sources_follow_the_spec() {
        assert_eq!(Swizzle::new([GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA]), None);
        let c = [0.1, 0.2, 0.3, 0.4];
        let s = Swizzle::new([GL_BLUE, GL_ALPHA, GL_ZERO, GL_ONE]).unwrap();
        assert_eq!(s.apply(c), [0.3, 0.4, 0.0, 1.0]);
        let s = Swizzle::new([GL_ALPHA, GL_ALPHA, GL_RED, GL_GREEN]).unwrap();
        assert_eq!(s.apply(c), [0.4, 0.4, 0.1, 0.2]);
    }
}
