//! Texture functions REPLACE, MODULATE, DECAL, BLEND and ADD (section 3.8.13, tables
//! 3.22 and 3.23), and glTexEnv argument validation.

use super::format::BaseFormat;
use crate::gl::*;

#[inline(always)]
fn rgb(f: impl Fn(usize) -> f32) -> [f32; 3] {
    [f(0), f(1), f(2)]
}

#[inline]
fn sat(v: f32) -> f32 {
    if v > 0.0 { v.min(1.0) } else { 0.0 }
}

/// [`tex_env`] of each fragment colour `color[i]` with texel `texel[i]`: a loop for
/// each mode and base format (the function's choice made once a span, not once a
/// fragment), the same operations.
pub fn tex_env_span(
    mode: GLenum,
    base: BaseFormat,
    color: &mut [[f32; 4]],
    texel: &[[f32; 4]],
    cc: [f32; 4],
) {
    use BaseFormat::*;
    macro_rules! each {
        ($mode:expr, $base:expr) => {
            for (c, &t) in color.iter_mut().zip(texel) {
                *c = tex_env($mode, $base, *c, t, cc);
            }
        };
    }
    macro_rules! per_base {
        ($mode:expr) => {
            match base {
                Alpha => each!($mode, Alpha),
                Luminance => each!($mode, Luminance),
                LuminanceAlpha => each!($mode, LuminanceAlpha),
                Intensity => each!($mode, Intensity),
                Rgb => each!($mode, Rgb),
                Rgba => each!($mode, Rgba),
                DepthComponent => each!($mode, DepthComponent),
                Red => each!($mode, Red),
                Rg => each!($mode, Rg),
            }
        };
    }
    match mode {
        GL_MODULATE => per_base!(GL_MODULATE),
        GL_REPLACE => per_base!(GL_REPLACE),
        GL_DECAL => per_base!(GL_DECAL),
        GL_BLEND => per_base!(GL_BLEND),
        GL_ADD => per_base!(GL_ADD),
        _ => each!(mode, base),
    }
}

/// Applies texture function `mode` for a texture of base format `base` (use
/// `Sampler::env_base`): `cf` is the incoming fragment colour (Cf, Af; Cp for later
/// units), `ct` the texture source colour (Cs, As) as the sampler returns it, `cc` the
/// TEXTURE_ENV_COLOR. DECAL with ALPHA, LUMINANCE, LUMINANCE_ALPHA or INTENSITY is
/// undefined in the spec; like Mesa, the fragment passes unchanged. ADD clamps. An
/// unknown mode (COMBINE is handled elsewhere) returns `cf`.
#[inline(always)]
pub fn tex_env(
    mode: GLenum,
    base: BaseFormat,
    cf: [f32; 4],
    ct: [f32; 4],
    cc: [f32; 4],
) -> [f32; 4] {
    use BaseFormat::*;
    let [rf, gf, bf, af] = cf;
    let [rs, gs, bs, a_s] = ct;
    let cs = [rs, gs, bs];
    let cfv = [rf, gf, bf];
    let out = |c: [f32; 3], a: f32| [c[0], c[1], c[2], a];
    // RED and RG sample as (R, 0, 0, 1) and (R, G, 0, 1) and take the RGB rows
    // (ARB_texture_rg table 3.20, as Mesa).
    let base = if base == DepthComponent {
        Luminance
    } else {
        base
    };
    match mode {
        GL_REPLACE => match base {
            Alpha => out(cfv, a_s),
            Luminance | Rgb | Red | Rg => out(cs, af),
            LuminanceAlpha | Intensity | Rgba => out(cs, a_s),
            DepthComponent => cf,
        },
        GL_MODULATE => match base {
            Alpha => out(cfv, af * a_s),
            Luminance | Rgb | Red | Rg => out(rgb(|i| cfv[i] * cs[i]), af),
            LuminanceAlpha | Intensity | Rgba => out(rgb(|i| cfv[i] * cs[i]), af * a_s),
            DepthComponent => cf,
        },
        GL_DECAL => match base {
            Rgb | Red | Rg => out(cs, af),
            Rgba => out(rgb(|i| cfv[i] * (1.0 - a_s) + cs[i] * a_s), af),
            _ => cf,
        },
        GL_BLEND => {
            let blend = rgb(|i| cfv[i] * (1.0 - cs[i]) + cc[i] * cs[i]);
            match base {
                Alpha => out(cfv, af * a_s),
                Luminance | Rgb | Red | Rg => out(blend, af),
                LuminanceAlpha | Rgba => out(blend, af * a_s),
                Intensity => out(blend, af * (1.0 - a_s) + cc[3] * a_s),
                DepthComponent => cf,
            }
        }
        GL_ADD => {
            let add = rgb(|i| sat(cfv[i] + cs[i]));
            match base {
                Alpha => out(cfv, af * a_s),
                Luminance | Rgb | Red | Rg => out(add, af),
                LuminanceAlpha | Rgba => out(add, af * a_s),
                Intensity => out(add, sat(af + a_s)),
                DepthComponent => cf,
            }
        }
        _ => cf,
    }
}

/// Validates a glTexEnv{if}[v] call (section 3.8.13 and the ARB_texture_env_combine
/// state of GL 1.3–1.5). `values` holds 1 value, or 4 for TEXTURE_ENV_COLOR. Returns
/// INVALID_ENUM for a bad target, pname or enum value, INVALID_VALUE for an RGB_SCALE or
/// ALPHA_SCALE other than 1, 2 or 4. Storing the value is the context's job.
pub fn validate_tex_env(target: GLenum, pname: GLenum, values: &[f32]) -> Result<(), GLenum> {
    let first = *values.first().ok_or(GL_INVALID_VALUE)?;
    let e = if first.is_finite() && first >= 0.0 && first.fract() == 0.0 {
        Some(first as GLenum)
    } else {
        None
    };
    match target {
        // ARB_point_sprite: FALSE or TRUE (Mesa converts the value to an integer first,
        // and reports INVALID_VALUE for anything else).
        GL_POINT_SPRITE_ARB => match pname {
            GL_COORD_REPLACE_ARB if first.trunc() == 0.0 || first.trunc() == 1.0 => Ok(()),
            GL_COORD_REPLACE_ARB => Err(GL_INVALID_VALUE),
            _ => Err(GL_INVALID_ENUM),
        },
        GL_TEXTURE_FILTER_CONTROL => {
            if pname == GL_TEXTURE_LOD_BIAS {
                Ok(())
            } else {
                Err(GL_INVALID_ENUM)
            }
        }
        GL_TEXTURE_ENV => match pname {
            GL_TEXTURE_ENV_MODE => match e {
                Some(GL_REPLACE | GL_MODULATE | GL_DECAL | GL_BLEND | GL_ADD | GL_COMBINE) => {
                    Ok(())
                }
                _ => Err(GL_INVALID_ENUM),
            },
            GL_TEXTURE_ENV_COLOR => {
                if values.len() < 4 {
                    Err(GL_INVALID_VALUE)
                } else {
                    Ok(())
                }
            }
            GL_COMBINE_RGB => match e {
                Some(
                    GL_REPLACE | GL_MODULATE | GL_ADD | GL_ADD_SIGNED | GL_INTERPOLATE
                    | GL_SUBTRACT | GL_DOT3_RGB | GL_DOT3_RGBA,
                ) => Ok(()),
                _ => Err(GL_INVALID_ENUM),
            },
            GL_COMBINE_ALPHA => match e {
                Some(
                    GL_REPLACE | GL_MODULATE | GL_ADD | GL_ADD_SIGNED | GL_INTERPOLATE
                    | GL_SUBTRACT,
                ) => Ok(()),
                _ => Err(GL_INVALID_ENUM),
            },
            GL_SOURCE0_RGB | GL_SOURCE1_RGB | GL_SOURCE2_RGB | GL_SOURCE0_ALPHA
            | GL_SOURCE1_ALPHA | GL_SOURCE2_ALPHA => match e {
                // TEXTUREn (crossbar, 1.4) is accepted for units that exist: the
                // context checks n against its unit count.
                Some(GL_TEXTURE | GL_CONSTANT | GL_PRIMARY_COLOR | GL_PREVIOUS) => Ok(()),
                Some(t) if (GL_TEXTURE0..=GL_TEXTURE31).contains(&t) => Ok(()),
                _ => Err(GL_INVALID_ENUM),
            },
            GL_OPERAND0_RGB | GL_OPERAND1_RGB | GL_OPERAND2_RGB => match e {
                Some(
                    GL_SRC_COLOR | GL_ONE_MINUS_SRC_COLOR | GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA,
                ) => Ok(()),
                _ => Err(GL_INVALID_ENUM),
            },
            GL_OPERAND0_ALPHA | GL_OPERAND1_ALPHA | GL_OPERAND2_ALPHA => match e {
                Some(GL_SRC_ALPHA | GL_ONE_MINUS_SRC_ALPHA) => Ok(()),
                _ => Err(GL_INVALID_ENUM),
            },
            GL_RGB_SCALE | GL_ALPHA_SCALE => {
                if first == 1.0 || first == 2.0 || first == 4.0 {
                    Ok(())
                } else {
                    Err(GL_INVALID_VALUE)
                }
            }
            _ => Err(GL_INVALID_ENUM),
        },
        _ => Err(GL_INVALID_ENUM),
    }
}
