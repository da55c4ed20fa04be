//! The depth-only span — a shadow map's pass: no colour, texture or fog, only the
//! depth test and write — eight fragments a step in AVX2 registers. MuJoCo's default
//! frame spends half its time drawing a 4096² shadow map, and the stage-at-a-time
//! loops of the span front left it at about 17 instructions a fragment. The kernel
//! performs the span front's IEEE operations in the same order (`Triangle::front`: the
//! barycentrics in f64 rounded to f32, z from them in f32, then `depth_value`'s
//! rounding in f64), so its depths are the bits the colour path computes for the same
//! pixel (`tests::kernel_matches_the_scalar_row`):
//!
//! - f32 `max(0)` then `min(1)` as `vmaxps`/`vminps` with the value first, which give
//!   0 for NaN as `f32::max` does (a zero's sign is lost in the `+ ½` that follows);
//! - the round-to-nearest of `depth_value` by adding and subtracting 2⁵², its low 32
//!   bits taken from each f64 lane;
//! - the unsigned depth comparison on sign-flipped integers.

use std::arch::x86_64::*;

use super::program::{DepthRow, DepthRows};
use super::setup::RowRuns;
use crate::fragment::per_function;
use crate::framebuffer::TileMut;
use crate::gl::*;
use crate::simd::x86::{load_epi32, store_epi32};

/// The depth test and write of `depth`, pixels xa, xa + 1, … of `row`: what
/// [`DepthRow::run_scalar`] does.
#[target_feature(enable = "avx2")]
pub(super) fn depth_row((row, xa, depth): (&DepthRow, i32, &mut [u32])) {
    per_function!(row.func, rows(row, xa, depth));
}

/// [`depth_row`] of the first `n` (< 8) of the eight depths `window`, pixels xa …
/// xa + 7: the others are stored back as they were.
#[target_feature(enable = "avx2")]
pub(super) fn depth_short((row, xa, window, n): (&DepthRow, i32, &mut [u32; 8], usize)) {
    per_function!(row.func, short(row, xa, window, n));
}

/// [`DepthRows::run_scalar`]: every row of a depth-only triangle in one call, short
/// runs in windows of eight as [`depth_short`], the others as [`depth_row`].
#[target_feature(enable = "avx2")]
pub(super) fn depth_rows((rows, tile, runs): (&DepthRows<'_>, &mut TileMut<'_>, &mut RowRuns)) {
    per_function!(rows.func, tri_rows(rows, tile, runs));
}

#[inline]
#[target_feature(enable = "avx2")]
fn tri_rows<const F: GLenum>(rows: &DepthRows<'_>, tile: &mut TileMut<'_>, runs: &mut RowRuns) {
    rows.each(tile, runs, |row, xa, tile, o, n| {
        if n < 8
            && let Some(window) = tile.depth.get_mut(o..o + 8)
        {
            short::<F>(row, xa, window.try_into().expect("eight"), n);
        } else if let Some(depth) = tile.depth.get_mut(o..o + n) {
            self::rows::<F>(row, xa, depth);
        }
    });
}

#[inline]
#[target_feature(enable = "avx2")]
fn short<const F: GLenum>(row: &DepthRow, xa: i32, window: &mut [u32; 8], n: usize) {
    let c = Consts::of(row);
    let d = load_epi32(window);
    let new = step::<F>(&c, xa, d);
    // Lanes n.. keep their depths.
    let lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    let inside = _mm256_cmpgt_epi32(_mm256_set1_epi32(n as i32), lanes);
    store_epi32(window, _mm256_blendv_epi8(d, new, inside));
}

/// The row's planes and constants in registers.
struct Consts {
    dl: [__m256d; 2],
    r: [__m256d; 2],
    half: __m256d,
    origin: __m256d,
    z: [__m256; 3],
    max: __m256d,
}

impl Consts {
    #[inline]
    #[target_feature(enable = "avx2")]
    fn of(row: &DepthRow) -> Consts {
        Consts {
            dl: row.dl.map(|v| _mm256_set1_pd(v)),
            r: row.r.map(|v| _mm256_set1_pd(v)),
            half: _mm256_set1_pd(0.5),
            origin: _mm256_set1_pd(row.ox),
            z: row.z.map(|v| _mm256_set1_ps(v)),
            max: _mm256_set1_pd(row.max as f64),
        }
    }
}

/// [`depth_row`] with depth function `F`, eight pixels a step.
#[inline]
#[target_feature(enable = "avx2")]
fn rows<const F: GLenum>(row: &DepthRow, xa: i32, depth: &mut [u32]) {
    let c = Consts::of(row);
    let n = depth.len();
    if n < 8 {
        return row.run_scalar(xa, depth);
    }
    let mut x = xa;
    for chunk in depth.chunks_exact_mut(8) {
        let chunk: &mut [u32; 8] = chunk.try_into().expect("chunks of 8");
        let d = step::<F>(&c, x, load_epi32(chunk));
        store_epi32(chunk, d);
        x = x.wrapping_add(8);
    }
    if !n.is_multiple_of(8) {
        // The last eight pixels again, overlapping the last chunk: testing a pixel
        // a second time changes nothing (its depth passes only as the same value).
        let last: &mut [u32; 8] = (&mut depth[n - 8..]).try_into().expect("eight");
        let d = step::<F>(&c, xa.wrapping_add((n - 8) as i32), load_epi32(last));
        store_epi32(last, d);
    }
}

/// The stored depths `d` of pixels x … x + 7 after the test `F` against theirs.
#[inline]
#[target_feature(enable = "avx2")]
fn step<const F: GLenum>(c: &Consts, x: i32, d: __m256i) -> __m256i {
    const ROUND: f64 = 4_503_599_627_370_496.0; // 2^52
    // dx = (x + i) as f64 + 0.5 − origin, four lanes of f64 at a time.
    let xs = _mm256_add_epi32(
        _mm256_set1_epi32(x),
        _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7),
    );
    let dx = [
        _mm256_cvtepi32_pd(_mm256_castsi256_si128(xs)),
        _mm256_cvtepi32_pd(_mm256_extracti128_si256::<1>(xs)),
    ]
    .map(|x| _mm256_sub_pd(_mm256_add_pd(x, c.half), c.origin));
    // λ = dl·dx + r, rounded to f32.
    let bary = |k: usize| {
        let [lo, hi] =
            dx.map(|dx| _mm256_cvtpd_ps(_mm256_add_pd(_mm256_mul_pd(c.dl[k], dx), c.r[k])));
        _mm256_set_m128(hi, lo)
    };
    let (l1, l2) = (bary(0), bary(1));
    // z[0] + l1·z[1] + l2·z[2], clamped to [0, 1] (NaN to 0), then depth_value.
    let z = _mm256_add_ps(
        _mm256_add_ps(c.z[0], _mm256_mul_ps(l1, c.z[1])),
        _mm256_mul_ps(l2, c.z[2]),
    );
    let z = _mm256_min_ps(_mm256_max_ps(z, _mm256_setzero_ps()), _mm256_set1_ps(1.0));
    let round = _mm256_set1_pd(ROUND);
    // The low 32 bits of each f64 lane, in the low half.
    let evens = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);
    let low32 = |v: __m256i| _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(v, evens));
    let [k0, k1] = [_mm256_castps256_ps128(z), _mm256_extractf128_ps::<1>(z)].map(|z| {
        let v = _mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(z), c.max), c.half);
        let big = _mm256_add_pd(v, round);
        // One less where adding 2^52 rounded up: all ones is −1.
        let up = _mm256_castpd_si256(_mm256_cmp_pd::<_CMP_GT_OQ>(_mm256_sub_pd(big, round), v));
        _mm_add_epi32(low32(_mm256_castpd_si256(big)), low32(up))
    });
    let z = _mm256_set_m128i(k1, k0);
    // Unsigned comparisons as signed ones of sign-flipped values.
    let flip = _mm256_set1_epi32(i32::MIN);
    let (zs, ds) = (_mm256_xor_si256(z, flip), _mm256_xor_si256(d, flip));
    let ones = _mm256_set1_epi32(-1);
    let pass = match F {
        GL_NEVER => _mm256_setzero_si256(),
        GL_LESS => _mm256_cmpgt_epi32(ds, zs),
        GL_EQUAL => _mm256_cmpeq_epi32(z, d),
        GL_LEQUAL => _mm256_xor_si256(_mm256_cmpgt_epi32(zs, ds), ones),
        GL_GREATER => _mm256_cmpgt_epi32(zs, ds),
        GL_NOTEQUAL => _mm256_xor_si256(_mm256_cmpeq_epi32(z, d), ones),
        GL_GEQUAL => _mm256_xor_si256(_mm256_cmpgt_epi32(ds, zs), ones),
        _ => ones,
    };
    _mm256_blendv_epi8(d, z, pass)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The kernel writes the bits the scalar row writes: every depth function, rows
    /// of every length up to a tile's and starting anywhere, planes steep and flat,
    /// depths below 0, above 1, NaN and infinite, 16-, 24- and 32-bit buffers.
    #[test]
    fn kernel_matches_the_scalar_row() {
        if crate::simd::level() != crate::simd::Level::Avx2 {
            return;
        }
        let funcs = crate::fragment::COMPARE_FUNCS;
        let planes: [[f32; 3]; 6] = [
            [0.5, 0.25, -0.125],
            [0.999_999, 1e-7, -3e-7],
            [-0.25, 1.5, 0.75],
            [f32::NAN, 0.0, 0.0],
            [0.5, f32::INFINITY, 0.0],
            [0.3, 0.3, 0.3],
        ];
        let mut seed = 0x9e37_79b9u32;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed
        };
        for (p, z) in planes.into_iter().enumerate() {
            for max in [0xffffu32, 0xff_ffff, u32::MAX] {
                for &func in &funcs {
                    for n in [1usize, 3, 7, 8, 9, 15, 16, 17, 31, 63, 64] {
                        let xa = (next() % 4000) as i32 - 100;
                        let row = DepthRow {
                            dl: [1.0 / (37.0 + p as f64), -1.0 / 511.0],
                            r: [0.125 * p as f64, 0.3],
                            ox: 1234.567 - p as f64,
                            z,
                            max,
                            func,
                        };
                        // Stored depths around the row's own, so every test both
                        // passes and fails somewhere.
                        let mut scalar: Vec<u32> = (0..n)
                            .map(|i| match next() % 4 {
                                0 => next() % max.max(1),
                                1 => 0,
                                2 => max,
                                _ => (max / 2).wrapping_add(i as u32),
                            })
                            .collect();
                        let mut kernel = scalar.clone();
                        let mut wanted = scalar.clone();
                        let stored = scalar.clone();
                        row.run_scalar(xa, &mut scalar);
                        crate::simd::dispatch(
                            (&row, xa, &mut kernel[..]),
                            |_| unreachable!("the level is AVX2"),
                            depth_row,
                        );
                        assert_eq!(
                            kernel, scalar,
                            "plane {p} max {max:#x} func {func:#x} n {n}"
                        );
                        // And the scalar row is the colour path's depth: the same
                        // expression, pixel by pixel.
                        for (i, d) in wanted.iter_mut().enumerate() {
                            let dx = (xa + i as i32) as f64 + 0.5 - row.ox;
                            let l1 = (row.dl[0] * dx + row.r[0]) as f32;
                            let l2 = (row.dl[1] * dx + row.r[1]) as f32;
                            let v = crate::fragment::depth_value(z[0] + l1 * z[1] + l2 * z[2], max);
                            if crate::fragment::compare(func, v, *d) {
                                *d = v;
                            }
                        }
                        assert_eq!(
                            scalar, wanted,
                            "plane {p} max {max:#x} func {func:#x} n {n}"
                        );
                        if n < 8 {
                            // A short run in a window of eight: the rest untouched.
                            let mut window = [7u32, 1, 0, max, 5, 6, 0, max / 3];
                            window[..n].copy_from_slice(&stored);
                            let mut expect = window;
                            row.run_scalar(xa, &mut expect[..n]);
                            crate::simd::dispatch(
                                (&row, xa, &mut window, n),
                                |_| unreachable!("the level is AVX2"),
                                depth_short,
                            );
                            assert_eq!(window, expect, "short: plane {p} func {func:#x} n {n}");
                        }
                    }
                }
            }
        }
    }
}
