//! LINEAR filtering within one level of the fast path, eight fragments a step in AVX2
//! registers: the trilinear floors of MuJoCo and of the games spend most of their
//! texturing here. LLVM left [`super::level_span`]'s address stage scalar (a branch
//! per wrap and per clamp, about 300 instructions a trilinear fragment), so this one
//! is written with explicit intrinsics — the same IEEE operations in the same order
//! as `fast_linear` and `bilerp`, so the same bits (`tests::kernel_matches_the_scalar_level`):
//!
//! - ⌊x⌋ by `vroundps` where `floor_f32`/`floor_small` add and subtract a power of two:
//!   both are exact, and they differ only in the sign of a zero, which the following
//!   subtraction of ½ removes;
//! - the clamps and the REPEAT wrap as integer min/max and masks;
//! - the four texels of each fragment gathered as two pairs of neighbours (indices
//!   clamped into the level, where the wraps already keep them), their channels
//!   blended in f32 lanes, only those
//!   the base format does not make copies or constants (`Channels`);
//! - the channels transposed into the fragments' RGBA by shuffles, not lane by lane.

use std::arch::x86_64::*;

use super::{FastLevel, LinearArgs};
use crate::simd::x86::{gather_texel_pairs, gather_texels, load_ps, store_ps};

/// One axis of the bilinear footprint for 8 coordinates (finite): the texel indices
/// i0, i1 and the weight α of `fast_linear` with REPEAT (`repeat`) or CLAMP_TO_EDGE.
#[inline]
#[target_feature(enable = "avx2")]
fn axis<const REPEAT: bool>(s: __m256, n: i32) -> (__m256i, __m256i, __m256) {
    let nf = n as f32;
    let nv = _mm256_set1_epi32(n);
    let last = _mm256_set1_epi32(n - 1);
    let zero = _mm256_setzero_si256();
    let u = if REPEAT {
        // u in [−½, n − ½].
        let fract = _mm256_sub_ps(s, _mm256_floor_ps(s));
        _mm256_sub_ps(
            _mm256_mul_ps(fract, _mm256_set1_ps(nf)),
            _mm256_set1_ps(0.5),
        )
    } else {
        let half = 0.5 / nf;
        let c = _mm256_min_ps(
            _mm256_max_ps(s, _mm256_set1_ps(half)),
            _mm256_set1_ps(1.0 - half),
        );
        _mm256_sub_ps(_mm256_mul_ps(c, _mm256_set1_ps(nf)), _mm256_set1_ps(0.5))
    };
    let fl = _mm256_floor_ps(u);
    let mut i0 = _mm256_cvttps_epi32(fl);
    let alpha = _mm256_sub_ps(u, fl);
    if REPEAT {
        // i0 < 0 wraps to n − 1; i0 + 1 = n wraps to 0.
        let negative = _mm256_cmpgt_epi32(zero, i0);
        i0 = _mm256_add_epi32(i0, _mm256_and_si256(negative, nv));
        i0 = _mm256_max_epi32(_mm256_min_epi32(i0, last), zero);
        let next = _mm256_add_epi32(i0, _mm256_set1_epi32(1));
        let inside = _mm256_cmpgt_epi32(nv, next);
        (i0, _mm256_and_si256(next, inside), alpha)
    } else {
        i0 = _mm256_max_epi32(_mm256_min_epi32(i0, last), zero);
        let next = _mm256_min_epi32(_mm256_add_epi32(i0, _mm256_set1_epi32(1)), last);
        (i0, next, alpha)
    }
}

/// Which channels of a level's texels [`linear_level`] filters, by the base format's
/// expansion (table 3.21, `store_color`): a channel stored as a copy of another filters
/// to the same bits, and one stored as a constant c (255 alpha, 0 colour) filters to
/// c·(1/255) whatever the weights (c + α·(c − c) = c, the weights being finite), so
/// each is computed once.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Channels {
    /// RGBA: all four.
    Rgba,
    /// RGB, RED, RG: alpha 1.
    Opaque,
    /// LUMINANCE (L, L, L, 1).
    Luminance,
    /// LUMINANCE_ALPHA (L, L, L, A).
    LuminanceAlpha,
    /// INTENSITY (I, I, I, I).
    Intensity,
    /// ALPHA (0, 0, 0, A).
    Alpha,
}

/// `out[i]` = the LINEAR texel of level `l` at (s[i], t[i]) with REPEAT (`RS`, `RT`)
/// or CLAMP_TO_EDGE along each axis, blended with the second level's by its weight
/// (`mix_levels`) where there is one: what `linear_level_scalar` sets, without 8-bit
/// weights. Non-finite coordinates count as 0, as there.
#[target_feature(enable = "avx2")]
pub(super) fn linear_level<const RS: bool, const RT: bool>(args: LinearArgs<'_, '_>) {
    use super::BaseFormat as B;
    let c = match args.0.base {
        B::Luminance => Channels::Luminance,
        B::LuminanceAlpha => Channels::LuminanceAlpha,
        B::Intensity => Channels::Intensity,
        B::Alpha => Channels::Alpha,
        B::Rgb | B::Red | B::Rg => Channels::Opaque,
        B::Rgba | B::DepthComponent => Channels::Rgba,
    };
    // The second level of a complete texture has the first's format; were it another,
    // every channel is filtered.
    let c = match args.1 {
        Some((l2, _)) if l2.base != args.0.base => Channels::Rgba,
        _ => c,
    };
    // The channel set as a constant of each loop, so none branches on it.
    match c {
        Channels::Rgba => level::<RS, RT, 0>(args),
        Channels::Opaque => level::<RS, RT, 1>(args),
        Channels::Luminance => level::<RS, RT, 2>(args),
        Channels::LuminanceAlpha => level::<RS, RT, 3>(args),
        Channels::Intensity => level::<RS, RT, 4>(args),
        Channels::Alpha => level::<RS, RT, 5>(args),
    }
}

/// `filtered!(l, sv, tv, RS, RT, C)`: the filtered channels R, G, B, A of level `l` at
/// the eight finite coordinates `sv`, `tv`, for the channel set `C` (a [`Channels`] as
/// its index): the four corners' texels gathered, each channel the base format does
/// not fix blended as `bilerp` does. A macro, not a function: a `#[target_feature]`
/// function cannot be inline(always), and LLVM kept this one a call returning its
/// four vectors through memory.
macro_rules! filtered {
    ($l:expr, $sv:expr, $tv:expr, $rs:ident, $rt:ident, $c:ident) => {{
        let (l, sv, tv): (&FastLevel<'_>, __m256, __m256) = ($l, $sv, $tv);
        const INV: f32 = 1.0 / 255.0;
        let (w, h, tx) = (l.w.max(1), l.h.max(1), l.tx);
        let byte = _mm256_set1_epi32(0xff);
        let (i0, i1, a) = axis::<$rs>(sv, w);
        let (j0, j1, b) = axis::<$rt>(tv, h);
        let wv = _mm256_set1_epi32(w);
        let (row0, row1) = (_mm256_mullo_epi32(j0, wv), _mm256_mullo_epi32(j1, wv));
        // The four corners' texels (their addresses inside the level: the wraps clamp).
        let texels = if w >= 2 {
            // Each row's two texels as one pair, from p = min(i0, w − 2): i0 is p, or p + 1
            // at the last column; i1 is p + 1 but where REPEAT wrapped it to 0, whose
            // lanes (a column in w) are fetched on their own.
            let p = _mm256_min_epi32(i0, _mm256_set1_epi32(w - 2));
            let upper = _mm256_cmpgt_epi32(i0, p);
            let apart = _mm256_xor_si256(
                _mm256_cmpeq_epi32(i1, _mm256_add_epi32(p, _mm256_set1_epi32(1))),
                _mm256_set1_epi32(-1),
            );
            let any_apart = _mm256_movemask_epi8(apart) != 0;
            let row = |r: __m256i| {
                let (lo, hi) = gather_texel_pairs(tx, _mm256_add_epi32(r, p));
                let t0 = _mm256_blendv_epi8(lo, hi, upper);
                let t1 = if any_apart {
                    let own = gather_texels(tx, _mm256_add_epi32(r, i1));
                    _mm256_blendv_epi8(hi, own, apart)
                } else {
                    hi
                };
                (t0, t1)
            };
            let ((t00, t10), (t01, t11)) = (row(row0), row(row1));
            [t00, t10, t01, t11]
        } else {
            [
                _mm256_add_epi32(row0, i0),
                _mm256_add_epi32(row0, i1),
                _mm256_add_epi32(row1, i0),
                _mm256_add_epi32(row1, i1),
            ]
            .map(|k| gather_texels(tx, k))
        };
        let ch = |shift: i32| {
            let sh = _mm_cvtsi32_si128(shift);
            let channel =
                |v: __m256i| _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srl_epi32(v, sh), byte));
            let [t00, t10, t01, t11] = texels.map(channel);
            let r0 = _mm256_add_ps(t00, _mm256_mul_ps(a, _mm256_sub_ps(t10, t00)));
            let r1 = _mm256_add_ps(t01, _mm256_mul_ps(a, _mm256_sub_ps(t11, t01)));
            let v = _mm256_add_ps(r0, _mm256_mul_ps(b, _mm256_sub_ps(r1, r0)));
            _mm256_mul_ps(v, _mm256_set1_ps(INV))
        };
        // A constant channel c filtered: c·(1/255).
        let one = _mm256_mul_ps(_mm256_set1_ps(255.0), _mm256_set1_ps(INV));
        let zero = _mm256_setzero_ps();
        match $c {
            0 => [ch(0), ch(8), ch(16), ch(24)],
            1 => [ch(0), ch(8), ch(16), one],
            2 => {
                let l = ch(0);
                [l, l, l, one]
            }
            3 => {
                let l = ch(0);
                [l, l, l, ch(24)]
            }
            4 => {
                let i = ch(0);
                [i, i, i, i]
            }
            _ => [zero, zero, zero, ch(24)],
        }
    }};
}

/// [`linear_level`] for the channel set `C`: eight fragments a step, the coordinates
/// loaded as vectors (a tail padded with zeros, whose lanes are not stored), each
/// level `filtered!`, the two levels mixed in registers, and the channels
/// transposed into the fragments' RGBA by shuffles.
#[inline]
#[target_feature(enable = "avx2")]
fn level<const RS: bool, const RT: bool, const C: u8>((l, second, s, t, out): LinearArgs<'_, '_>) {
    let n = out.len().min(s.len()).min(t.len());
    // fin(): the finite lanes kept, the others +0 (|v| < ∞ is false for NaN and ±∞).
    let abs = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fff_ffff));
    let inf = _mm256_set1_ps(f32::INFINITY);
    let fin = |v: __m256| _mm256_and_ps(v, _mm256_cmp_ps::<_CMP_LT_OQ>(_mm256_and_ps(v, abs), inf));
    for c0 in (0..n).step_by(8) {
        let m = (n - c0).min(8);
        let (sv, tv) = match (s[c0..].first_chunk::<8>(), t[c0..].first_chunk::<8>()) {
            (Some(s8), Some(t8)) if m == 8 => (load_ps(s8), load_ps(t8)),
            _ => {
                let (mut sv, mut tv) = ([0.0f32; 8], [0.0f32; 8]);
                sv[..m].copy_from_slice(&s[c0..c0 + m]);
                tv[..m].copy_from_slice(&t[c0..c0 + m]);
                (load_ps(&sv), load_ps(&tv))
            }
        };
        let (sv, tv) = (fin(sv), fin(tv));
        let mut rgba = filtered!(l, sv, tv, RS, RT, C);
        if let Some((l2, fr)) = second {
            // mix_levels: (1 − fr)·τ1 + fr·τ2.
            let t2 = filtered!(l2, sv, tv, RS, RT, C);
            let (k1, k2) = (_mm256_set1_ps(1.0 - *fr), _mm256_set1_ps(*fr));
            for (c, t2) in rgba.iter_mut().zip(t2) {
                *c = _mm256_add_ps(_mm256_mul_ps(k1, *c), _mm256_mul_ps(k2, t2));
            }
        }
        let [r, g, bl, al] = rgba;
        // 4 × 8 channels to 8 × RGBA.
        let (rg_lo, rg_hi) = (_mm256_unpacklo_ps(r, g), _mm256_unpackhi_ps(r, g));
        let (ba_lo, ba_hi) = (_mm256_unpacklo_ps(bl, al), _mm256_unpackhi_ps(bl, al));
        let p0 = _mm256_shuffle_ps::<0x44>(rg_lo, ba_lo);
        let p1 = _mm256_shuffle_ps::<0xee>(rg_lo, ba_lo);
        let p2 = _mm256_shuffle_ps::<0x44>(rg_hi, ba_hi);
        let p3 = _mm256_shuffle_ps::<0xee>(rg_hi, ba_hi);
        let px = [
            _mm256_permute2f128_ps::<0x20>(p0, p1),
            _mm256_permute2f128_ps::<0x20>(p2, p3),
            _mm256_permute2f128_ps::<0x31>(p0, p1),
            _mm256_permute2f128_ps::<0x31>(p2, p3),
        ];
        let dst = out[c0..c0 + m].as_flattened_mut();
        if let Some(dst) = dst.first_chunk_mut::<32>() {
            for (d, v) in dst.chunks_exact_mut(8).zip(px) {
                if let Ok(d) = <&mut [f32; 8]>::try_from(d) {
                    store_ps(d, v);
                }
            }
        } else {
            let mut tmp = [[0.0f32; 8]; 4];
            for (d, v) in tmp.iter_mut().zip(px) {
                store_ps(d, v);
            }
            dst.copy_from_slice(&tmp.as_flattened()[..4 * m]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{BaseFormat as B, FastLevel, linear_level_scalar};

    /// Every colour base format, each a channel set of the kernel.
    const BASES: [B; 8] = [
        B::Alpha,
        B::Luminance,
        B::LuminanceAlpha,
        B::Intensity,
        B::Rgb,
        B::Red,
        B::Rg,
        B::Rgba,
    ];

    /// Coordinates where the scalar path's roundings differ from plain formulas: texel
    /// centres and edges, ±0, just below integers, large and non-finite values.
    fn coords(seed: &mut u64, n: usize, size: i32) -> Vec<f32> {
        let mut next = || {
            *seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (*seed >> 33) as u32
        };
        let special = [
            0.0f32,
            -0.0,
            1.0,
            -1.0,
            0.5,
            0.99999994,
            -0.99999994,
            1e-30,
            -1e-30,
            1e7,
            -1e7,
            3e9,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ];
        (0..n)
            .map(|_| match next() % 4 {
                0 => special[next() as usize % special.len()],
                1 => (next() % (4 * size as u32 + 1)) as f32 / (2 * size) as f32 - 1.0,
                _ => (next() as f32 / u32::MAX as f32) * 6.0 - 3.0,
            })
            .collect()
    }

    /// The AVX2 kernel sets the bits `level_span` sets, for every base format's texels,
    /// every wrap pair, level sizes from 1 texel on (powers of two and not), and span
    /// lengths 1..=64.
    #[test]
    fn kernel_matches_the_scalar_level() {
        if crate::simd::level() != crate::simd::Level::Avx2 {
            eprintln!("skipped: this CPU (or SOFTGL_SIMD) has no AVX2 level");
            return;
        }
        let mut seed = 7u64;
        for (w, h) in [
            (1, 1),
            (1, 8),
            (2, 2),
            (3, 5),
            (8, 1),
            (16, 16),
            (64, 32),
            (7, 64),
        ] {
            for base in BASES {
                // Texels as `store_color` expands each base format (the kernel's copies
                // and constants rely on it).
                let texels = |w: i32, h: i32, k: u32| -> Vec<[u8; 4]> {
                    (0..w * h)
                        .map(|i| {
                            let v = (i as u32 ^ k).wrapping_mul(2654435761);
                            let [r, g, b, a] = v.to_le_bytes();
                            match base {
                                B::Alpha => [0, 0, 0, a],
                                B::Luminance => [r, r, r, 255],
                                B::LuminanceAlpha => [r, r, r, a],
                                B::Intensity => [r, r, r, r],
                                B::Rgb => [r, g, b, 255],
                                B::Red => [r, 0, 0, 255],
                                B::Rg => [r, g, 0, 255],
                                B::Rgba | B::DepthComponent => [r, g, b, a],
                            }
                        })
                        .collect()
                };
                let tx = texels(w, h, 0);
                let (w2, h2) = ((w / 2).max(1), (h / 2).max(1));
                let tx2 = texels(w2, h2, 0x5bd1);
                let l = FastLevel {
                    w,
                    h,
                    tx: &tx,
                    base,
                };
                let l2 = FastLevel {
                    w: w2,
                    h: h2,
                    tx: &tx2,
                    base,
                };
                // One level, and a LINEAR mipmap filter's two at weights from 0 to nearly 1.
                for second in [
                    None,
                    Some((l2, 0.0f32)),
                    Some((l2, 0.3)),
                    Some((l2, 0.99999994)),
                ] {
                    let second = second.as_ref();
                    for n in [1usize, 5, 8, 13, 64] {
                        for round in 0..20 {
                            let s = coords(&mut seed, n, w);
                            let t = coords(&mut seed, n, h);
                            macro_rules! check {
                        ($rs:literal, $rt:literal) => {{
                            let mut want = vec![[0.0f32; 4]; n];
                            let mut got = vec![[0.0f32; 4]; n];
                            linear_level_scalar::<$rs, $rt>((&l, second, &s, &t, &mut want));
                            crate::simd::dispatch(
                                (&l, second, &s[..], &t[..], &mut got[..]),
                                linear_level_scalar::<$rs, $rt>,
                                super::linear_level::<$rs, $rt>,
                            );
                            for i in 0..n {
                                assert_eq!(
                                    want[i].map(f32::to_bits),
                                    got[i].map(f32::to_bits),
                                    "{base:?} {w}x{h} second {:?} n {n} round {round} wraps {} {} at ({}, {})",
                                    second.map(|s| s.1),
                                    $rs,
                                    $rt,
                                    s[i],
                                    t[i]
                                );
                            }
                        }};
                    }
                            check!(false, false);
                            check!(false, true);
                            check!(true, false);
                            check!(true, true);
                        }
                    }
                }
            }
        }
    }
}
