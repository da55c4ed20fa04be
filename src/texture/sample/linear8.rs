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
//! - the four texels of each fragment loaded one by one (the gather instruction is
//!   no faster on the machines measured), their channels blended in f32 lanes.

use std::arch::x86_64::*;

use super::FastLevel;
use crate::simd::x86::{load_epi32, load_ps, store_epi32, store_ps};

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

/// `out[i]` = the LINEAR texel of level `l` at (s[i], t[i]) with REPEAT (`RS`, `RT`)
/// or CLAMP_TO_EDGE along each axis: what `level_span::<true, RS, RT>` sets, without
/// 8-bit weights. Non-finite coordinates count as 0, as there.
#[target_feature(enable = "avx2")]
pub(super) fn linear_level<const RS: bool, const RT: bool>(
    (l, s, t, out): (&FastLevel<'_>, &[f32], &[f32], &mut [[f32; 4]]),
) {
    const INV: f32 = 1.0 / 255.0;
    let n = out.len().min(s.len()).min(t.len());
    let (w, h, tx) = (l.w.max(1), l.h.max(1), l.tx);
    let fin = |v: f32| if v.is_finite() { v } else { 0.0 };
    let texel = |k: u32| tx.get(k as usize).map_or(0, |p| u32::from_le_bytes(*p));
    let wv = _mm256_set1_epi32(w);
    let byte = _mm256_set1_epi32(0xff);
    for c0 in (0..n).step_by(8) {
        let m = (n - c0).min(8);
        let (mut sv, mut tv) = ([0.0f32; 8], [0.0f32; 8]);
        for i in 0..m {
            sv[i] = fin(s[c0 + i]);
            tv[i] = fin(t[c0 + i]);
        }
        let (i0, i1, a) = axis::<RS>(load_ps(&sv), w);
        let (j0, j1, b) = axis::<RT>(load_ps(&tv), h);
        let (row0, row1) = (_mm256_mullo_epi32(j0, wv), _mm256_mullo_epi32(j1, wv));
        // The four corners' addresses, then their texels, lane by lane.
        let corners = [
            _mm256_add_epi32(row0, i0),
            _mm256_add_epi32(row0, i1),
            _mm256_add_epi32(row1, i0),
            _mm256_add_epi32(row1, i1),
        ];
        let mut texels = [_mm256_setzero_si256(); 4];
        for (v, k) in texels.iter_mut().zip(corners) {
            let mut addr = [0u32; 8];
            store_epi32(&mut addr, k);
            let mut px = [0u32; 8];
            for i in 0..m {
                px[i] = texel(addr[i]);
            }
            *v = load_epi32(&px);
        }
        let mut rgba = [[0.0f32; 8]; 4];
        for (ch, o) in rgba.iter_mut().enumerate() {
            let shift = _mm_cvtsi32_si128(8 * ch as i32);
            let channel =
                |v: __m256i| _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srl_epi32(v, shift), byte));
            let [t00, t10, t01, t11] = texels.map(channel);
            let r0 = _mm256_add_ps(t00, _mm256_mul_ps(a, _mm256_sub_ps(t10, t00)));
            let r1 = _mm256_add_ps(t01, _mm256_mul_ps(a, _mm256_sub_ps(t11, t01)));
            let v = _mm256_add_ps(r0, _mm256_mul_ps(b, _mm256_sub_ps(r1, r0)));
            store_ps(o, _mm256_mul_ps(v, _mm256_set1_ps(INV)));
        }
        for (i, o) in out[c0..c0 + m].iter_mut().enumerate() {
            *o = [rgba[0][i], rgba[1][i], rgba[2][i], rgba[3][i]];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{FastLevel, linear_level_scalar};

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

    /// The AVX2 kernel sets the bits `level_span` sets, for every wrap pair, level
    /// sizes from 1 texel on (powers of two and not), and span lengths 1..=64.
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
            let tx: Vec<[u8; 4]> = (0..w * h)
                .map(|i| {
                    let v = (i as u32).wrapping_mul(2654435761);
                    v.to_le_bytes()
                })
                .collect();
            let l = FastLevel { w, h, tx: &tx };
            for n in [1usize, 5, 8, 13, 64] {
                for round in 0..20 {
                    let s = coords(&mut seed, n, w);
                    let t = coords(&mut seed, n, h);
                    macro_rules! check {
                        ($rs:literal, $rt:literal) => {{
                            let mut want = vec![[0.0f32; 4]; n];
                            let mut got = vec![[0.0f32; 4]; n];
                            linear_level_scalar::<$rs, $rt>((&l, &s, &t, &mut want));
                            crate::simd::dispatch(
                                (&l, &s[..], &t[..], &mut got[..]),
                                linear_level_scalar::<$rs, $rt>,
                                super::linear_level::<$rs, $rt>,
                            );
                            for i in 0..n {
                                assert_eq!(
                                    want[i].map(f32::to_bits),
                                    got[i].map(f32::to_bits),
                                    "{w}x{h} n {n} round {round} wraps {} {} at ({}, {})",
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
