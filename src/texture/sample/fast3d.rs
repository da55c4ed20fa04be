//! The 3D fast path: a 3D colour texture without border (any base format, every wrap
//! mode), NEAREST or LINEAR within a level, at a λ fixed for the whole primitive.
//!
//! [`Sampler::fast3d_pick`] makes the choices [`Sampler::sample`] makes at that λ once
//! (filter, levels, each axis's wrap constants); [`Fast3dPick::sample`] then computes
//! the same bits `Sampler::sample` computes: the wrap in f64 as [`super::wrap_linear`],
//! the eight texels as bytes (the border colour too, when it is a byte value), their
//! blend in f32 in the order of [`Sampler::filter`]. Volume rendering draws many slices
//! through one such texture, where the general path's per-axis `match` on the wrap mode,
//! Option-returning fetches and per-texel border checks cost most of the frame.

use super::{Filter, Sampler, filter_of, floor_f32, frac64, mirror, wrap_nearest};
use crate::gl::*;
use crate::texture::image::Texels;

/// How an axis's wrap mode transforms s before the clamp (section 3.8.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Pre {
    /// CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER.
    None,
    /// REPEAT: frac(s).
    Frac,
    /// MIRRORED_REPEAT: mirror(s).
    Mirror,
}

/// One axis of one level: [`super::wrap_linear`] for its mode, the mode's constants
/// looked up once.
#[derive(Clone, Copy, Debug)]
struct Axis {
    mode: GLenum,
    /// The level's size along the axis (at least 1).
    n: i32,
    nf: f64,
    pre: Pre,
    /// The clamp of the (transformed) coordinate before scaling by n.
    lo: f64,
    hi: f64,
    /// Ranges of i0 and i1 (CLAMP and CLAMP_TO_BORDER reach the border texels −1, n
    /// and, for i1 with α = 0, n + 1).
    i0: (i32, i32),
    i1: (i32, i32),
}

impl Axis {
    fn new(mode: GLenum, n: i32) -> Axis {
        let n = n.max(1);
        let nf = n as f64;
        let half = 0.5 / nf;
        let (pre, lo, hi) = match mode {
            GL_REPEAT => (Pre::Frac, f64::NEG_INFINITY, f64::INFINITY),
            GL_CLAMP => (Pre::None, 0.0, 1.0),
            GL_CLAMP_TO_BORDER => (Pre::None, -half, 1.0 + half),
            GL_MIRRORED_REPEAT => (Pre::Mirror, half, 1.0 - half),
            _ => (Pre::None, half, 1.0 - half), // CLAMP_TO_EDGE
        };
        let (i0, i1) = match mode {
            GL_CLAMP | GL_CLAMP_TO_BORDER => ((-1, n), (-1, n + 1)),
            _ => ((0, n - 1), (0, n - 1)),
        };
        Axis {
            mode,
            n,
            nf,
            pre,
            lo,
            hi,
            i0,
            i1,
        }
    }

    /// Whether the mode may address texels outside the array (the border colour).
    fn reaches_border(&self) -> bool {
        matches!(self.mode, GL_CLAMP | GL_CLAMP_TO_BORDER)
    }

    /// [`super::wrap_linear`]`(self.mode, s, self.n)`: the same steps in f64.
    #[inline(always)]
    fn linear(&self, s: f32) -> (i32, i32, f32) {
        let s = s as f64;
        let s = match self.pre {
            Pre::None => s,
            Pre::Frac => frac64(s),
            Pre::Mirror => mirror(s),
        };
        // f64::clamp's steps (s is finite), without its min ≤ max assertion.
        let s = if s < self.lo { self.lo } else { s };
        let s = if s > self.hi { self.hi } else { s };
        let x = s * self.nf - 0.5;
        let (fl, i) = floor_small64(x);
        let a = (x - fl) as f32;
        if self.pre == Pre::Frac {
            // x is in [−½, n − ½]: i in [−1, n − 1], and rem_euclid is one step.
            let n = self.n;
            let i0 = if i < 0 { i + n } else { i };
            let i1 = if i + 1 >= n { i + 1 - n } else { i + 1 };
            (i0, i1, a)
        } else {
            // i32::clamp's values without its min ≤ max assertion.
            let i1 = (i + 1).max(self.i1.0).min(self.i1.1);
            (i.max(self.i0.0).min(self.i0.1), i1, a)
        }
    }
}

/// ⌊x⌋ as a float and an integer for |x| < 2^31 (a clamped texel coordinate): x plus
/// 1.5·2^52 rounds to an integer held in the low mantissa bits. The float is
/// `floor_f64(x)`.
#[inline(always)]
fn floor_small64(x: f64) -> (f64, i32) {
    const M: f64 = 6_755_399_441_055_744.0; // 1.5·2^52
    let big = x + M;
    let r = big - M;
    let k = big.to_bits() as u32 as i32;
    if r > x { (r - 1.0, k - 1) } else { (r, k) }
}

/// One level of a [`Fast3dPick`].
#[derive(Clone, Copy, Debug)]
struct Level3d<'a> {
    axes: [Axis; 3],
    tx: &'a [[u8; 4]],
}

impl Level3d<'_> {
    /// Texel (i, j, k), or `border` outside the array.
    #[inline(always)]
    fn texel(&self, i: i32, j: i32, k: i32, border: [u8; 4]) -> [u8; 4] {
        let [w, h, d] = self.axes.map(|a| a.n as u32);
        let (i, j, k) = (i as u32, j as u32, k as u32);
        if i < w && j < h && k < d {
            let n = ((k * h + j) * w + i) as usize;
            self.tx.get(n).copied().unwrap_or(border)
        } else {
            border
        }
    }

    /// [`Sampler::filter`] on this level.
    #[inline(always)]
    fn filter(&self, linear: bool, border: [u8; 4], s: f32, t: f32, r: f32) -> [f32; 4] {
        const INV: f32 = 1.0 / 255.0;
        let [ax, ay, az] = &self.axes;
        if !linear {
            let i = wrap_nearest(ax.mode, s, ax.n);
            let j = wrap_nearest(ay.mode, t, ay.n);
            let k = wrap_nearest(az.mode, r, az.n);
            return self.texel(i, j, k, border).map(|c| c as f32 * INV);
        }
        let (i0, i1, a) = ax.linear(s);
        let (j0, j1, b) = ay.linear(t);
        let (k0, k1, g) = az.linear(r);
        // Per axis: which of the two texel positions are inside the array, and their
        // offsets into it (0 outside, so every sum below indexes the array).
        let (w, h) = (ax.n as u32, ay.n as u32);
        let side = |p: [i32; 2], n: i32, stride: u32| {
            let ok = p.map(|p| (p as u32) < n as u32);
            let off = [0, 1].map(|e| if ok[e] { p[e] as u32 * stride } else { 0 });
            (ok, off)
        };
        let (okx, ox) = side([i0, i1], ax.n, 1);
        let (oky, oy) = side([j0, j1], ay.n, w);
        let (okz, oz) = side([k0, k1], az.n, w * h);
        let border32 = u32::from_ne_bytes(border);
        let outside = !(okx[0] | okx[1]) || !(oky[0] | oky[1]) || !(okz[0] | okz[1]);
        if outside && border32 == 0 {
            // Every texel is the transparent border: see below.
            return [0.0; 4];
        }
        let mut ts = [0u32; 8];
        let mut any = 0u32;
        for (c, t) in ts.iter_mut().enumerate() {
            let (dx, dy, dz) = (c & 1, (c >> 1) & 1, c >> 2);
            let n = (ox[dx] + oy[dy] + oz[dz]) as usize;
            let v = self.tx.get(n).map_or(border32, |p| u32::from_ne_bytes(*p));
            *t = if okx[dx] & oky[dy] & okz[dz] { v } else { border32 };
            any |= *t;
        }
        // Eight zero texels blend to +0 whatever the weights (empty space in a volume,
        // a transparent border): skip the blend.
        if any == 0 {
            return [0.0; 4];
        }
        trilerp(ts.map(u32::to_ne_bytes), a, b, g)
    }
}

/// The trilinear blend of texels `t[i + 2j + 4k]` with weights a (s), b (t), g (r),
/// scaled to [0, 1]: [`Sampler::filter`]'s lerps (1 − w)·x + w·y, in its order. Out of
/// line so that LLVM makes each step one 4-wide operation (see `bilerp`).
#[inline(never)]
#[allow(clippy::needless_range_loop)]
fn trilerp(t: [[u8; 4]; 8], a: f32, b: f32, g: f32) -> [f32; 4] {
    const INV: f32 = 1.0 / 255.0;
    let t = t.map(|p| p.map(|c| c as f32 * INV));
    let lerp = |x: [f32; 4], y: [f32; 4], w: f32| -> [f32; 4] {
        let mut o = [0.0f32; 4];
        for c in 0..4 {
            o[c] = (1.0 - w) * x[c] + w * y[c];
        }
        o
    };
    let row0 = lerp(t[0], t[1], a);
    let slice0 = lerp(row0, lerp(t[2], t[3], a), b);
    let row2 = lerp(t[4], t[5], a);
    let slice1 = lerp(row2, lerp(t[6], t[7], a), b);
    lerp(slice0, slice1, g)
}

/// What [`Sampler::sample`] does at one λ on the 3D fast path, from
/// [`Sampler::fast3d_pick`].
#[derive(Clone, Copy, Debug)]
pub struct Fast3dPick<'a> {
    /// LINEAR (else NEAREST) within each level.
    linear: bool,
    first: Level3d<'a>,
    /// The second level of a LINEAR mipmap filter and its weight.
    second: Option<(Level3d<'a>, f32)>,
    /// The border colour as bytes (texels of value c/255 are the border's values).
    border: [u8; 4],
}

impl Sampler {
    /// When the texture is a 3D colour texture on the fast path (not
    /// `SOFTGL_QUALITY=exact`) whose border colour, if a wrap mode reaches it, is a byte
    /// value: [`Sampler::sample`]'s choices at `lambda`, for [`Fast3dPick::sample`].
    pub fn fast3d_pick(&self, lambda: f32) -> Option<Fast3dPick<'_>> {
        if !self.fast3d || self.dims != 3 {
            return None;
        }
        let lambda = if lambda.is_nan() {
            self.lod_min
        } else {
            lambda
        };
        let (f, d1, second) = if lambda <= self.c {
            (filter_of(self.mag_filter), 0, None)
        } else {
            match self.min_filter {
                GL_NEAREST | GL_LINEAR => (filter_of(self.min_filter), 0, None),
                GL_NEAREST_MIPMAP_NEAREST => (Filter::Nearest, self.nearest_level(lambda), None),
                GL_LINEAR_MIPMAP_NEAREST => (Filter::Linear, self.nearest_level(lambda), None),
                _ => {
                    let f = if self.min_filter == GL_NEAREST_MIPMAP_LINEAR {
                        Filter::Nearest
                    } else {
                        Filter::Linear
                    };
                    let (d1, d2) = self.linear_levels(lambda);
                    let second = (d1 != d2).then(|| (d2, lambda - floor_f32(lambda)));
                    (f, d1, second)
                }
            }
        };
        let level = |li: usize| -> Option<Level3d<'_>> {
            let lv = self.faces.first()?.get(li)?;
            let Texels::Color(tx) = &lv.img.texels else {
                return None;
            };
            Some(Level3d {
                axes: [
                    Axis::new(self.wrap[0], lv.w),
                    Axis::new(self.wrap[1], lv.h),
                    Axis::new(self.wrap[2], lv.d),
                ],
                tx,
            })
        };
        let first = level(d1)?;
        let second = match second {
            Some((d2, fr)) => Some((level(d2)?, fr)),
            None => None,
        };
        let border = if first.axes.iter().any(Axis::reaches_border) {
            border_bytes(self.border)?
        } else {
            [0; 4]
        };
        Some(Fast3dPick {
            linear: f == Filter::Linear,
            first,
            second,
            border,
        })
    }
}

/// The bytes c whose texel values c/255 (as a texel reads) are exactly `border`.
fn border_bytes(border: [f32; 4]) -> Option<[u8; 4]> {
    let mut out = [0u8; 4];
    for (o, &b) in out.iter_mut().zip(&border) {
        if !(0.0..=1.0).contains(&b) {
            return None;
        }
        let c = (b * 255.0 + 0.5) as u8;
        if (c as f32 * (1.0 / 255.0)).to_bits() != b.to_bits() {
            return None;
        }
        *o = c;
    }
    Some(out)
}

impl Fast3dPick<'_> {
    /// [`Sampler::sample`] at (s, t, r) for the λ of the pick: the same value.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)]
    pub fn sample(&self, s: f32, t: f32, r: f32) -> [f32; 4] {
        let fin = |v: f32| if v.is_finite() { v } else { 0.0 };
        let (s, t, r) = (fin(s), fin(t), fin(r));
        let t1 = self.first.filter(self.linear, self.border, s, t, r);
        match &self.second {
            None => t1,
            Some((l2, fr)) => {
                let t2 = l2.filter(self.linear, self.border, s, t, r);
                let mut out = [0.0f32; 4];
                for c in 0..4 {
                    out[c] = (1.0 - fr) * t1[c] + fr * t2[c];
                }
                out
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::floor_f64;
    use super::*;

    #[test]
    fn floor_small64_is_floor() {
        let mut x = -70.0f64;
        while x < 70.0 {
            for v in [x, x.next_up(), x.next_down()] {
                let (f, i) = floor_small64(v);
                assert_eq!(f.to_bits(), floor_f64(v).to_bits(), "{v}");
                assert_eq!(i as f64, floor_f64(v), "{v}");
            }
            x += 0.125;
        }
        for v in [-0.0, 0.0, 1e-300, -1e-300, 0.49999999999999994, -0.5000000000000001] {
            let (f, i) = floor_small64(v);
            assert_eq!(f.to_bits(), floor_f64(v).to_bits(), "{v}");
            assert_eq!(i as f64, floor_f64(v), "{v}");
        }
    }

    #[test]
    fn axes_wrap_as_wrap_linear() {
        let mut coords = vec![
            0.0f32,
            -0.0,
            1.0,
            0.5,
            -1e-20,
            1e-20,
            1e30,
            -1e30,
            1.0f32.next_up(),
            1.0f32.next_down(),
        ];
        let mut s = -3.1f32;
        while s < 3.1 {
            coords.extend([s, s.next_up(), s.next_down()]);
            s += 1.0 / 64.0;
        }
        for mode in [
            GL_REPEAT,
            GL_CLAMP,
            GL_CLAMP_TO_EDGE,
            GL_CLAMP_TO_BORDER,
            GL_MIRRORED_REPEAT,
        ] {
            for n in [1, 2, 3, 5, 8, 32, 64] {
                let ax = Axis::new(mode, n);
                for &s in &coords {
                    let (i0, i1, a) = ax.linear(s);
                    let (j0, j1, b) = super::super::wrap_linear(mode, s, n);
                    assert_eq!((i0, i1, a.to_bits()), (j0, j1, b.to_bits()), "{mode:#x} n {n} s {s}");
                }
            }
        }
    }

    #[test]
    fn border_bytes_only_for_byte_values() {
        assert_eq!(border_bytes([0.0; 4]), Some([0; 4]));
        let v = |c: u8| c as f32 * (1.0 / 255.0);
        assert_eq!(
            border_bytes([v(255), v(0), v(128), v(51)]),
            Some([255, 0, 128, 51])
        );
        assert_eq!(border_bytes([0.3, 0.0, 0.0, 0.0]), None);
        assert_eq!(border_bytes([-0.0, 0.0, 0.0, 0.0]), None);
        assert_eq!(border_bytes([f32::NAN, 0.0, 0.0, 0.0]), None);
    }
}
