//! Texturing stage (spec 3.8.8–3.8.13): for each enabled unit in order, the level of
//! detail from the coordinates' window-space derivatives, the filtered texel, and the
//! unit's texture function applied to the incoming colour.

use crate::gl::*;
use crate::state::{Combine, MAX_TEXTURE_UNITS};
use crate::texture::{Sampler, Swizzle, tex_env};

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
    /// The unit's GL_COMBINE settings, used when `env_mode` is GL_COMBINE.
    pub combine: Combine,
    /// The texture's TEXTURE_SWIZZLE, None for the identity. Only the general path
    /// ([`Texturing::apply_lod`]) applies it: the rasterizer sends swizzled units there.
    pub swizzle: Option<Swizzle>,
}

impl UnitStage {
    /// λ at a fragment; only worth computing when minification and magnification differ.
    #[inline]
    pub fn lambda(&self, c: &TexCoord) -> f32 {
        if !self.sampler.lod_matters() {
            0.0
        } else if self.sampler.is_cube() {
            self.sampler.cube_lambda([c.s, c.t, c.r], c.ds, c.dt, c.dr)
        } else {
            self.sampler
                .lambda(c.ds[0], c.ds[1], c.dt[0], c.dt[1], c.dr[0], c.dr[1])
        }
    }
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

    pub fn apply(&self, primary: [f32; 4], tc: &[TexCoord]) -> [f32; 4] {
        self.apply_lod(primary, tc, &self.lambdas(tc))
    }

    /// Each unit's level of detail λ at a fragment (indexed by unit).
    pub fn lambdas(&self, tc: &[TexCoord]) -> [f32; MAX_TEXTURE_UNITS] {
        let mut l = [0.0f32; MAX_TEXTURE_UNITS];
        for u in &self.units {
            l[u.unit] = u.lambda(&tc[u.unit]);
        }
        l
    }

    /// [`Texturing::apply`] with each unit's λ given (computed once for many fragments
    /// where the derivatives do not change, or per span at `SOFTGL_QUALITY=fast`).
    pub fn apply_lod(
        &self,
        primary: [f32; 4],
        tc: &[TexCoord],
        lambdas: &[f32; MAX_TEXTURE_UNITS],
    ) -> [f32; 4] {
        // Every unit's texel first: GL_COMBINE's TEXTUREn sources (the 1.4 crossbar)
        // read other units' texels.
        let mut texels = [[0.0f32; 4]; MAX_TEXTURE_UNITS];
        for u in &self.units {
            let c = &tc[u.unit];
            let texel = u.sampler.sample(c.s, c.t, c.r, lambdas[u.unit]);
            texels[u.unit] = match &u.swizzle {
                None => texel,
                Some(sw) => sw.apply(texel),
            };
        }
        let mut color = primary;
        for u in &self.units {
            let texel = texels[u.unit];
            color = if u.env_mode == GL_COMBINE {
                let src = Sources {
                    texel,
                    texels: &texels,
                    constant: u.env_color,
                    primary,
                    previous: color,
                };
                combine(&u.combine, &src)
            } else {
                tex_env(u.env_mode, u.sampler.env_base(), color, texel, u.env_color)
            };
        }
        color
    }
}

/// GL_COMBINE of one unit at one fragment ([`Texturing::apply_lod`]'s step, for the
/// rasterizer's span stages): `texel` this unit's texel, `texels` every unit's
/// (the crossbar's TEXTUREn), `previous` the colour so far.
#[inline]
pub fn combine_at(
    u: &UnitStage,
    texel: [f32; 4],
    texels: &[[f32; 4]; MAX_TEXTURE_UNITS],
    primary: [f32; 4],
    previous: [f32; 4],
) -> [f32; 4] {
    let src = Sources {
        texel,
        texels,
        constant: u.env_color,
        primary,
        previous,
    };
    combine(&u.combine, &src)
}

/// The colours GL_COMBINE's arguments may name (spec 3.8.13, table 3.26).
struct Sources<'a> {
    texel: [f32; 4],
    texels: &'a [[f32; 4]; MAX_TEXTURE_UNITS],
    constant: [f32; 4],
    primary: [f32; 4],
    previous: [f32; 4],
}

impl Sources<'_> {
    fn get(&self, source: GLenum) -> [f32; 4] {
        match source {
            GL_TEXTURE => self.texel,
            GL_CONSTANT => self.constant,
            GL_PRIMARY_COLOR => self.primary,
            GL_PREVIOUS => self.previous,
            // TEXTUREn; validation keeps n below the unit count.
            t => self
                .texels
                .get(t.wrapping_sub(GL_TEXTURE0) as usize)
                .copied()
                .unwrap_or([0.0; 4]),
        }
    }
}

/// One RGB argument after its operand (table 3.26).
fn rgb_arg(c: [f32; 4], operand: GLenum) -> [f32; 3] {
    match operand {
        GL_SRC_COLOR => [c[0], c[1], c[2]],
        GL_ONE_MINUS_SRC_COLOR => [1.0 - c[0], 1.0 - c[1], 1.0 - c[2]],
        GL_SRC_ALPHA => [c[3]; 3],
        _ => [1.0 - c[3]; 3],
    }
}

fn alpha_arg(c: [f32; 4], operand: GLenum) -> f32 {
    if operand == GL_SRC_ALPHA {
        c[3]
    } else {
        1.0 - c[3]
    }
}

/// The combiner function of table 3.24 on one channel.
fn function(f: GLenum, a0: f32, a1: f32, a2: f32) -> f32 {
    match f {
        GL_REPLACE => a0,
        GL_MODULATE => a0 * a1,
        GL_ADD => a0 + a1,
        GL_ADD_SIGNED => a0 + a1 - 0.5,
        GL_INTERPOLATE => a0 * a2 + a1 * (1.0 - a2),
        _ => a0 - a1, // GL_SUBTRACT
    }
}

/// GL_COMBINE (spec 3.8.13): the RGB and alpha functions on their arguments, scaled by
/// RGB_SCALE / ALPHA_SCALE and clamped to [0, 1].
fn combine(c: &Combine, s: &Sources<'_>) -> [f32; 4] {
    let clamp = |v: f32| v.clamp(0.0, 1.0);
    let args_rgb: [[f32; 3]; 3] =
        std::array::from_fn(|i| rgb_arg(s.get(c.source_rgb[i]), c.operand_rgb[i]));
    let args_alpha: [f32; 3] =
        std::array::from_fn(|i| alpha_arg(s.get(c.source_alpha[i]), c.operand_alpha[i]));
    let alpha =
        clamp(c.alpha_scale * function(c.alpha, args_alpha[0], args_alpha[1], args_alpha[2]));
    match c.rgb {
        GL_DOT3_RGB | GL_DOT3_RGBA => {
            let [p, q] = [args_rgb[0], args_rgb[1]];
            let dot = 4.0
                * ((p[0] - 0.5) * (q[0] - 0.5)
                    + (p[1] - 0.5) * (q[1] - 0.5)
                    + (p[2] - 0.5) * (q[2] - 0.5));
            let d = clamp(c.rgb_scale * dot);
            // DOT3_RGBA puts the dot product in alpha too; the alpha function is unused,
            // but the alpha result is still scaled by ALPHA_SCALE (as Mesa does).
            let a = if c.rgb == GL_DOT3_RGBA {
                clamp(c.alpha_scale * dot)
            } else {
                alpha
            };
            [d, d, d, a]
        }
        f => {
            let ch = |k: usize| {
                clamp(c.rgb_scale * function(f, args_rgb[0][k], args_rgb[1][k], args_rgb[2][k]))
            };
            [ch(0), ch(1), ch(2), alpha]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sources(
        texel: [f32; 4],
        previous: [f32; 4],
    ) -> ([[f32; 4]; MAX_TEXTURE_UNITS], [f32; 4], [f32; 4]) {
        let mut t = [[0.0; 4]; MAX_TEXTURE_UNITS];
        t[0] = texel;
        t[1] = [0.25, 0.5, 0.75, 1.0];
        (t, texel, previous)
    }

    #[test]
    fn combine_functions_follow_table_3_24() {
        let (texels, texel, previous) = sources([0.8, 0.6, 0.4, 0.5], [0.5, 0.5, 1.0, 0.25]);
        let s = Sources {
            texel,
            texels: &texels,
            constant: [0.1, 0.2, 0.3, 0.4],
            primary: [1.0; 4],
            previous,
        };
        let mut c = Combine::default();
        let close = |a: [f32; 4], b: [f32; 4]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6);
        // The default: MODULATE of texture and previous, in RGB and alpha.
        assert!(close(combine(&c, &s), [0.4, 0.3, 0.4, 0.125]));
        c.rgb = GL_ADD_SIGNED;
        c.alpha = GL_SUBTRACT;
        assert!(close(combine(&c, &s), [0.8, 0.6, 0.9, 0.25]));
        // arg2 is CONSTANT's alpha (0.4): texture·0.4 + previous·0.6.
        c.rgb = GL_INTERPOLATE;
        assert!(close(
            combine(&c, &s),
            [
                0.8 * 0.4 + 0.5 * 0.6,
                0.6 * 0.4 + 0.5 * 0.6,
                0.4 * 0.4 + 0.6,
                0.25
            ]
        ));
        // 4·((0.3)(0) + (0.1)(0) + (−0.1)(0.5)) = −0.2, clamped; alpha takes it too.
        c.rgb = GL_DOT3_RGBA;
        assert!(close(combine(&c, &s), [0.0; 4]));
        // DOT3_RGBA's alpha is scaled by ALPHA_SCALE, its RGB by RGB_SCALE: with arg1
        // = PRIMARY_COLOR (1, 1, 1), 4·(0.3 + 0.1 − 0.1)·0.5 = 0.6.
        c.source_rgb[1] = GL_PRIMARY_COLOR;
        c.rgb_scale = 1.0;
        c.alpha_scale = 1.0;
        assert!(close(combine(&c, &s), [0.6, 0.6, 0.6, 0.6]));
        c.rgb_scale = 2.0;
        assert!(close(combine(&c, &s), [1.0, 1.0, 1.0, 0.6]));
        c.rgb_scale = 1.0;
        c.alpha_scale = 4.0;
        assert!(close(combine(&c, &s), [0.6, 0.6, 0.6, 1.0]));
        c.alpha_scale = 1.0;
        c.source_rgb[1] = GL_PREVIOUS;
        c.source_rgb[1] = GL_CONSTANT; // (0.1, 0.2, 0.3): 4·(0.3·−0.4 + 0.1·−0.3 − 0.1·−0.2)
        c.rgb = GL_DOT3_RGB;
        assert!(close(combine(&c, &s), [0.0, 0.0, 0.0, 0.25]));
        c.rgb = GL_REPLACE;
        c.source_rgb[0] = GL_TEXTURE0 + 1; // the crossbar
        c.operand_rgb[0] = GL_ONE_MINUS_SRC_COLOR;
        c.rgb_scale = 2.0;
        c.alpha = GL_REPLACE;
        c.source_alpha[0] = GL_CONSTANT;
        c.operand_alpha[0] = GL_ONE_MINUS_SRC_ALPHA;
        c.alpha_scale = 4.0;
        assert!(close(combine(&c, &s), [1.0, 1.0, 0.5, 1.0]));
    }
}
