//! Texturing stage (spec 3.8.8–3.8.13): for each enabled unit in order, the level of
//! detail from the coordinates' window-space derivatives, the filtered texel, and the
//! unit's texture function applied to the incoming colour.

use crate::gl::GLenum;
use crate::texture::{Sampler, tex_env};

/// A unit's texture coordinates at a fragment (after the divide by q) and their
/// derivatives in window x and y, for the level of detail.
#[derive(Clone, Copy, Debug, Default)]
pub struct TexCoord {
    pub s: f32,
    pub t: f32,
    pub r: f32,
    pub ds: [f32; 2],
    pub dt: [f32; 2],
    pub dr: [f32; 2],
}

/// One enabled, complete texture unit.
pub struct UnitStage {
    pub unit: usize,
    pub sampler: Sampler,
    pub env_mode: GLenum,
    pub env_color: [f32; 4],
}

/// The enabled texture units of a draw, in order.
#[derive(Default)]
pub struct Texturing {
    pub units: Vec<UnitStage>,
}

impl Texturing {
    /// How many units' coordinates the rasterizer must interpolate.
    pub fn coord_units(&self) -> usize {
        self.units.last().map_or(0, |u| u.unit + 1)
    }

    pub fn apply(&self, mut color: [f32; 4], tc: &[TexCoord]) -> [f32; 4] {
        for u in &self.units {
            let c = &tc[u.unit];
            // λ is only worth computing when minification and magnification differ.
            let lambda = if u.sampler.lod_matters() {
                u.sampler
                    .lambda(c.ds[0], c.ds[1], c.dt[0], c.dt[1], c.dr[0], c.dr[1])
            } else {
                0.0
            };
            let texel = u.sampler.sample(c.s, c.t, c.r, lambda);
            color = tex_env(u.env_mode, u.sampler.env_base(), color, texel, u.env_color);
        }
        color
    }
}
