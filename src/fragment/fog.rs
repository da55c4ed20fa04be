//! Colour sum (spec 3.9) and fog (3.10): the stages after texturing. The fog factor is
//! computed per fragment from the interpolated fog coordinate, as llvmpipe's fragment
//! shader does, and clamped to [0, 1].

use crate::gl::*;
use crate::raster::{ATTR_FOG, ATTR_SECONDARY};

/// Fog's equation and colour, snapshotted from the fog group.
#[derive(Clone, Debug)]
pub struct FogStage {
    pub mode: GLenum,
    pub density: f32,
    pub end: f32,
    /// 1 / (end − start); 1 when end = start, where the spec leaves f undefined.
    pub scale: f32,
    pub color: [f32; 4],
}

impl FogStage {
    pub fn new(mode: GLenum, density: f32, start: f32, end: f32, color: [f32; 4]) -> FogStage {
        let scale = if end != start {
            1.0 / (end - start)
        } else {
            1.0
        };
        FogStage {
            mode,
            density,
            end,
            scale,
            color,
        }
    }

    /// The blending factor f for fog coordinate `c` (equations 3.26–3.28).
    #[inline(always)]
    pub fn factor(&self, c: f32) -> f32 {
        let f = match self.mode {
            GL_LINEAR => (self.end - c) * self.scale,
            GL_EXP => (-self.density * c).exp(),
            _ => {
                let dc = self.density * c;
                (-dc * dc).exp()
            }
        };
        // NaN (an infinite coordinate) takes the fog colour.
        if f.is_nan() { 0.0 } else { f.clamp(0.0, 1.0) }
    }

    /// C = f·Cr + (1 − f)·Cf for R, G and B; alpha is unchanged.
    #[inline(always)]
    pub fn apply(&self, color: [f32; 4], c: f32) -> [f32; 4] {
        self.blend(color, self.factor(c))
    }

    /// C = f·Cr + (1 − f)·Cf with a factor already computed.
    #[inline(always)]
    pub fn blend(&self, color: [f32; 4], f: f32) -> [f32; 4] {
        let mut out = color;
        for k in 0..3 {
            out[k] = f * color[k] + (1.0 - f) * self.color[k];
        }
        out
    }
}

/// The stages between texturing and the per-fragment operations.
#[derive(Clone, Debug)]
pub struct ColorSumFog {
    /// Add the secondary colour (COLOR_SUM enabled, or lighting on).
    pub color_sum: bool,
    pub fog: Option<FogStage>,
}

impl ColorSumFog {
    /// `attr` holds the fragment's interpolated slots, each still to be multiplied by
    /// `inv_w` (the perspective divisor; 1 where they are already divided).
    #[inline(always)]
    pub fn apply(&self, mut color: [f32; 4], attr: &[f32], inv_w: f32) -> [f32; 4] {
        if self.color_sum {
            for k in 0..3 {
                color[k] = (color[k] + attr[ATTR_SECONDARY + k] * inv_w).clamp(0.0, 1.0);
            }
        }
        if let Some(f) = &self.fog {
            color = f.apply(color, attr[ATTR_FOG] * inv_w);
        }
        color
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_follow_the_equations_and_clamp() {
        let lin = FogStage::new(GL_LINEAR, 1.0, 2.0, 6.0, [0.0; 4]);
        assert_eq!(lin.factor(4.0), 0.5);
        assert_eq!(lin.factor(10.0), 0.0);
        assert_eq!(lin.factor(0.0), 1.0);
        let exp = FogStage::new(GL_EXP, 0.5, 0.0, 1.0, [0.0; 4]);
        assert!((exp.factor(2.0) - (-1.0f32).exp()).abs() < 1e-6);
        let exp2 = FogStage::new(GL_EXP2, 0.5, 0.0, 1.0, [0.0; 4]);
        assert!((exp2.factor(4.0) - (-4.0f32).exp()).abs() < 1e-6);
    }

    #[test]
    fn fog_blends_rgb_and_keeps_alpha() {
        let f = FogStage::new(GL_LINEAR, 1.0, 0.0, 2.0, [1.0, 1.0, 1.0, 0.0]);
        let c = f.apply([0.0, 0.5, 1.0, 0.25], 1.0);
        assert_eq!(c, [0.5, 0.75, 1.0, 0.25]);
    }

    #[test]
    fn color_sum_adds_and_clamps() {
        let s = ColorSumFog {
            color_sum: true,
            fog: None,
        };
        let mut attr = [0.0f32; crate::raster::NATTR];
        attr[ATTR_SECONDARY..ATTR_SECONDARY + 3].copy_from_slice(&[0.25, 0.9, 0.0]);
        assert_eq!(
            s.apply([0.5, 0.5, 0.5, 0.5], &attr, 1.0),
            [0.75, 1.0, 0.5, 0.5]
        );
    }
}
