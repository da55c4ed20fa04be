//! Texturing as span stages (spec 3.8.8–3.8.13) for every state the fused single-texture
//! paths of `program.rs` do not take: several units, GL_COMBINE and DOT3, cube maps,
//! depth textures with or without comparison, 1D, 3D and rectangle textures, every wrap
//! mode, swizzles. Each stage runs over the whole span before the next:
//!
//! 1. per unit, the coordinates s/q, t/q, r/q (and their window derivatives when λ
//!    varies over the primitive) of every fragment;
//! 2. per unit, λ of every fragment (or the primitive's constant λ);
//! 3. per unit, the texel of every fragment: the fast levels' pick where the texture
//!    has them, else the sampler's own span ([`Sampler::sample_span`]);
//! 4. per unit in order, the texture function or the combiner over the span.
//!
//! Each stage does what `tex_coords`, `Texturing::lambdas` and `Texturing::apply_lod`
//! do at one fragment, with the same operations in the same order: the image is the
//! per-fragment path's, bit for bit (`units_match_the_per_fragment_path`).

use super::quality::{FAST_SPAN, Quality};
use super::setup::Triangle;
use super::{ATTR_TEX0, DrawState};
use crate::fragment::texturing::{TexCoord, UnitStage, combine_at};
use crate::framebuffer::TILE;
use crate::gl::*;
use crate::state::MAX_TEXTURE_UNITS;
use crate::texture::tex_env_span;

/// A span's per-unit values, structure of arrays.
struct UnitSpan {
    /// s, t, r after the divide by q.
    str: [[f32; TILE]; 3],
    /// Window derivatives [∂/∂x, ∂/∂y] of s, t, r (only when λ varies).
    d: [[[f32; 2]; TILE]; 3],
    lambda: [f32; TILE],
    /// Each unit's texel (after its swizzle), by unit number.
    texel: [[[f32; 4]; TILE]; MAX_TEXTURE_UNITS],
    /// The primary colour, for GL_COMBINE's PRIMARY_COLOR.
    primary: [[f32; 4]; TILE],
}

thread_local! {
    static SPAN: std::cell::RefCell<Box<UnitSpan>> = std::cell::RefCell::new(Box::new(UnitSpan {
        str: [[0.0; TILE]; 3],
        d: [[[0.0; 2]; TILE]; 3],
        lambda: [0.0; TILE],
        texel: [[[0.0; 4]; TILE]; MAX_TEXTURE_UNITS],
        primary: [[0.0; 4]; TILE],
    }));
}

/// Texturing of the first `color.len()` fragments of a span at barycentrics `l1`,
/// `l2`: every enabled unit of `state`, `lambdas` each unit's λ when it is constant
/// over the primitive.
pub(super) fn texture_span(
    tri: &Triangle,
    state: &DrawState,
    l1: &[f32],
    l2: &[f32],
    color: &mut [[f32; 4]],
    lambdas: Option<[f32; MAX_TEXTURE_UNITS]>,
) {
    SPAN.with_borrow_mut(|sp| {
        let args = (&mut **sp, tri, state, (l1, l2), color, lambdas);
        crate::simd::dispatch(args, texture_span_in, texture_span_avx2)
    });
}

type Args<'a> = (
    &'a mut UnitSpan,
    &'a Triangle,
    &'a DrawState,
    (&'a [f32], &'a [f32]),
    &'a mut [[f32; 4]],
    Option<[f32; MAX_TEXTURE_UNITS]>,
);

crate::avx2_twin!(fn texture_span_avx2(a: Args<'_>) -> () = texture_span_in;);

#[inline(always)]
fn texture_span_in((sp, tri, state, (l1, l2), color, lambdas): Args<'_>) {
    let n = color.len().min(l1.len()).min(l2.len()).min(TILE);
    let units = &state.texturing.units;
    let fast = tri.program.quality == Quality::Fast;
    for u in units {
        let varying = lambdas.is_none() && u.sampler.lod_matters();
        coords(sp, tri, u.unit, &l1[..n], &l2[..n], varying);
        match lambdas {
            Some(l) => sp.lambda[..n].fill(l[u.unit]),
            None if !varying => sp.lambda[..n].fill(0.0),
            None => lambdas_of(sp, u, n, fast),
        }
        // One λ for the span: given, or 0 where it changes nothing.
        texels(sp, u, n, !varying);
    }
    if units.iter().any(|u| u.env_mode == GL_COMBINE) {
        sp.primary[..n].copy_from_slice(&color[..n]);
    }
    for u in units {
        apply(sp, u, &mut color[..n]);
    }
}

/// Texturing of a span of fragments whose coordinates are given rather than
/// interpolated (point sprites): `coords(unit, i)` is unit `unit`'s (s, t, r) at fragment
/// i, already divided by q, and `lambdas` each unit's λ (constant over the primitive).
/// Stages 3 and 4 as for triangles.
pub(super) fn texture_given(
    state: &DrawState,
    coords: impl Fn(usize, usize) -> [f32; 3],
    lambdas: &[f32; MAX_TEXTURE_UNITS],
    color: &mut [[f32; 4]],
) {
    SPAN.with_borrow_mut(|sp| {
        let n = color.len().min(TILE);
        let units = &state.texturing.units;
        for u in units {
            for i in 0..n {
                let [s, t, r] = coords(u.unit, i);
                (sp.str[0][i], sp.str[1][i], sp.str[2][i]) = (s, t, r);
            }
            sp.lambda[..n].fill(lambdas[u.unit]);
            texels(sp, u, n, true);
        }
        if units.iter().any(|u| u.env_mode == GL_COMBINE) {
            sp.primary[..n].copy_from_slice(&color[..n]);
        }
        for u in units {
            apply(sp, u, &mut color[..n]);
        }
    });
}

/// Stage 1: `tex_coords` for one unit over the span.
#[inline(always)]
fn coords(sp: &mut UnitSpan, tri: &Triangle, unit: usize, l1: &[f32], l2: &[f32], deriv: bool) {
    let b = ATTR_TEX0 + 4 * unit;
    let plane = |k: usize| (tri.a0[k], tri.d1[k], tri.d2[k]);
    let (q0, q1, q2) = plane(b + 3);
    let n = l1.len();
    // 1/q of every fragment in the derivative slots' place: s, t, r then need it.
    let mut inv_q = [0.0f32; TILE];
    for ((o, &l1), &l2) in inv_q[..n].iter_mut().zip(l1).zip(l2) {
        let q = q0 + l1 * q1 + l2 * q2;
        *o = if q != 0.0 { 1.0 / q } else { 0.0 };
    }
    let (qx, qy) = (tri.ddx[b + 3], tri.ddy[b + 3]);
    for k in 0..3 {
        let (a0, d1, d2) = plane(b + k);
        let c = &mut sp.str[k][..n];
        for (((c, &l1), &l2), &iq) in c.iter_mut().zip(l1).zip(l2).zip(&inv_q[..n]) {
            *c = (a0 + l1 * d1 + l2 * d2) * iq;
        }
        if deriv {
            let (sx, sy) = (tri.ddx[b + k], tri.ddy[b + k]);
            let d = &mut sp.d[k][..n];
            for ((d, &c), &iq) in d.iter_mut().zip(&sp.str[k][..n]).zip(&inv_q[..n]) {
                *d = [(sx - c * qx) * iq, (sy - c * qy) * iq];
            }
        }
    }
}

/// Stage 2: each fragment's λ (`UnitStage::lambda`); at `SOFTGL_QUALITY=fast`, the
/// first fragment's of every FAST_SPAN, as the per-fragment path. Textures other than
/// cube maps take ρ² a stage at a time and λ from it as `lod_texture` does
/// (`Sampler::lambdas_from_rho2`: no square root, no libm log2).
#[inline(always)]
fn lambdas_of(sp: &mut UnitSpan, u: &UnitStage, n: usize, fast: bool) {
    let step = if fast { FAST_SPAN } else { 1 };
    if !u.sampler.is_cube() {
        let [w, h, d] = u.sampler.base_size();
        let mut rho2 = [0.0f32; TILE];
        let [ds, dt, dr] = &sp.d;
        for (i, r) in rho2[..n].iter_mut().enumerate() {
            let (ux, vx, wx) = (ds[i][0] * w, dt[i][0] * h, dr[i][0] * d);
            let (uy, vy, wy) = (ds[i][1] * w, dt[i][1] * h, dr[i][1] * d);
            // max(√a, √b) = √max(a, b), NaN ignored either way.
            *r = (ux * ux + vx * vx + wx * wx).max(uy * uy + vy * vy + wy * wy);
        }
        u.sampler.lambdas_from_rho2(&rho2[..n], &mut sp.lambda[..n]);
        if fast {
            for i in 0..n {
                sp.lambda[i] = sp.lambda[i - i % step];
            }
        }
        return;
    }
    let mut i = 0;
    while i < n {
        let tc = TexCoord {
            s: sp.str[0][i],
            t: sp.str[1][i],
            r: sp.str[2][i],
            ds: sp.d[0][i],
            dt: sp.d[1][i],
            dr: sp.d[2][i],
        };
        let l = u.lambda(&tc);
        let end = (i + step).min(n);
        sp.lambda[i..end].fill(l);
        i = end;
    }
}

/// Stage 3: the unit's texel at every fragment, swizzled.
#[inline(always)]
fn texels(sp: &mut UnitSpan, u: &UnitStage, n: usize, constant: bool) {
    let out = &mut sp.texel[u.unit][..n];
    let [s, t, r] = &sp.str;
    let (s, t, r, lambda) = (&s[..n], &t[..n], &r[..n], &sp.lambda[..n]);
    let picked = if constant {
        // One λ: one pick for the span.
        match u.sampler.fast_pick(lambda.first().copied().unwrap_or(0.0)) {
            Some(pick) => {
                pick.sample_span_dyn(s, t, out);
                true
            }
            None => false,
        }
    } else if let Some(levels) = u.sampler.fast_levels() {
        levels.sample_span(s, t, lambda, out);
        true
    } else {
        false
    };
    if !picked {
        u.sampler.sample_span(s, t, r, lambda, out);
    }
    if let Some(sw) = &u.swizzle {
        out.iter_mut().for_each(|c| *c = sw.apply(*c));
    }
}

/// Stage 4: the unit's texture function (or combiner) over the span.
#[inline(always)]
fn apply(sp: &UnitSpan, u: &UnitStage, color: &mut [[f32; 4]]) {
    let n = color.len();
    let texel = &sp.texel[u.unit][..n];
    if u.env_mode == GL_COMBINE {
        let mut all = [[0.0f32; 4]; MAX_TEXTURE_UNITS];
        for (i, c) in color.iter_mut().enumerate() {
            for (a, t) in all.iter_mut().zip(&sp.texel) {
                *a = t[i];
            }
            *c = combine_at(u, texel[i], &all, sp.primary[i], *c);
        }
        return;
    }
    let (mode, base, cc) = (u.env_mode, u.sampler.env_base(), u.env_color);
    tex_env_span(mode, base, color, texel, cc);
}
