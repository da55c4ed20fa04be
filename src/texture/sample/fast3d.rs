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

use super::{
    Filter, Sampler, choose_levels, floor_small, frac64, mirror, mix_levels, wrap_nearest,
};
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

/// Fragments a span stage handles at a time (a tile's width).
const SPAN: usize = 64;

/// One axis's part of a span's trilinear footprints: for each fragment, the offsets of
/// its two texel positions into the level (0 outside it), which of the eight texels of
/// the 2×2×2 footprint lie inside the array along this axis (bit i + 2j + 4k), and the
/// weight.
struct AxisSpan {
    off0: [u32; SPAN],
    off1: [u32; SPAN],
    inside: [u32; SPAN],
    weight: [f32; SPAN],
}

impl AxisSpan {
    fn new() -> AxisSpan {
        AxisSpan {
            off0: [0; SPAN],
            off1: [0; SPAN],
            inside: [0; SPAN],
            weight: [0.0; SPAN],
        }
    }

    /// Record fragment k's texel positions i0, i1 (of an axis of size n, offsets
    /// scaled by `stride`) and weight.
    #[inline(always)]
    fn put(&mut self, k: usize, (i0, i1, a): (i32, i32, f32), n: u32, stride: u32, bits: [u32; 2]) {
        let ok = [(i0 as u32) < n, (i1 as u32) < n];
        self.off0[k] = if ok[0] { i0 as u32 * stride } else { 0 };
        self.off1[k] = if ok[1] { i1 as u32 * stride } else { 0 };
        self.inside[k] = (if ok[0] { bits[0] } else { 0 }) | (if ok[1] { bits[1] } else { 0 });
        self.weight[k] = a;
    }
}

/// The eight-texel masks of the lower and upper texel position along axes s, t and r.
const FOOTPRINT: [[u32; 2]; 3] = [[0x55, 0xaa], [0x33, 0xcc], [0x0f, 0xf0]];

impl Axis {
    /// [`Axis::linear`] over a span of coordinates (non-finite ones as 0, as
    /// `Sampler::sample`), with the mode a constant so the loop has no branch on it.
    #[inline(always)]
    fn span<const MODE: GLenum>(&self, s: &[f32], stride: u32, bits: [u32; 2], out: &mut AxisSpan) {
        let ax = Axis {
            pre: match MODE {
                GL_REPEAT => Pre::Frac,
                GL_MIRRORED_REPEAT => Pre::Mirror,
                _ => Pre::None,
            },
            ..*self
        };
        for (k, &s) in s.iter().enumerate().take(SPAN) {
            let s = if s.is_finite() { s } else { 0.0 };
            out.put(k, ax.linear(s), ax.n as u32, stride, bits);
        }
    }

    /// [`Axis::span`] for CLAMP, CLAMP_TO_EDGE (`EDGE`) and CLAMP_TO_BORDER at a
    /// power-of-two size of at most 2^21, in f32 lanes LLVM makes 4-wide. The same values: the clamp bounds (±½/n, 1 ± ½/n,
    /// 0, 1) are f32 values, so the clamped s and u = s·n are exact in f32 as in f64;
    /// for u ≥ ½, x = u − ½ and its fraction are exact too, and below ½ (x in [−1, 0))
    /// the fraction u + ½ is one f32 rounding of the exact value, as the f64 path's
    /// final rounding is. The clamp of s bounds x to [−1, n] (CLAMP_TO_BORDER),
    /// [−½, n − ½] (CLAMP) or [0, n − 1] (CLAMP_TO_EDGE), so of the index clamps only
    /// CLAMP_TO_EDGE's i1 ≤ n − 1 can change a value.
    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn span_clamp_pot<const EDGE: bool>(
        &self,
        s: &[f32],
        stride: u32,
        bits: [u32; 2],
        out: &mut AxisSpan,
    ) {
        let (lo, hi, nf, n) = (self.lo as f32, self.hi as f32, self.n as f32, self.n);
        // Lanes in fours (LLVM's vector width) up to the span's end; lanes past the
        // fragments compute from 0 and are not read.
        let mut v = [0.0f32; SPAN];
        for (v, &s) in v.iter_mut().zip(s) {
            *v = s;
        }
        let lanes = (s.len().min(SPAN) + 3) & !3;
        for k in 0..lanes.min(SPAN) {
            let s = v[k];
            let s = if s.is_finite() { s } else { 0.0 };
            let s = if s < lo { lo } else { s };
            let s = if s > hi { hi } else { s };
            let u = s * nf;
            let x = u - 0.5;
            let (fl, i0) = floor_small(x);
            out.weight[k] = if u < 0.5 { u + 0.5 } else { x - fl };
            let i1 = if EDGE { (i0 + 1).min(n - 1) } else { i0 + 1 };
            // Inside the array: x ≥ 0 (u ≥ ½; x is exact there and negative below)
            // and x < n for i0; x < n − 1 for i1 (i0 ≥ −1 always). CLAMP_TO_EDGE
            // keeps both inside.
            let ok = if EDGE {
                [true; 2]
            } else {
                [(u >= 0.5) & (u < nf + 0.5), u < nf - 0.5]
            };
            out.off0[k] = if ok[0] { i0 as u32 * stride } else { 0 };
            out.off1[k] = if ok[1] { i1 as u32 * stride } else { 0 };
            out.inside[k] = (if ok[0] { bits[0] } else { 0 }) | (if ok[1] { bits[1] } else { 0 });
        }
    }

    /// Whether [`Axis::span_clamp_pot`] computes this axis.
    fn clamp_pot(&self) -> bool {
        matches!(self.mode, GL_CLAMP | GL_CLAMP_TO_EDGE | GL_CLAMP_TO_BORDER)
            && (self.n as u32).is_power_of_two()
            && self.n <= 1 << 21
    }

    /// [`Axis::span`] with this axis's mode.
    #[inline(always)]
    fn span_of(&self, s: &[f32], stride: u32, bits: [u32; 2], out: &mut AxisSpan) {
        if self.clamp_pot() {
            return if self.mode == GL_CLAMP_TO_EDGE {
                self.span_clamp_pot::<true>(s, stride, bits, out)
            } else {
                self.span_clamp_pot::<false>(s, stride, bits, out)
            };
        }
        match self.mode {
            GL_REPEAT => self.span::<GL_REPEAT>(s, stride, bits, out),
            GL_MIRRORED_REPEAT => self.span::<GL_MIRRORED_REPEAT>(s, stride, bits, out),
            GL_CLAMP => self.span::<GL_CLAMP>(s, stride, bits, out),
            GL_CLAMP_TO_BORDER => self.span::<GL_CLAMP_TO_BORDER>(s, stride, bits, out),
            _ => self.span::<GL_CLAMP_TO_EDGE>(s, stride, bits, out),
        }
    }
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

    /// [`Sampler::filter`] on this level for each fragment of a span (at most SPAN).
    #[inline(always)]
    fn filter_span(
        &self,
        linear: bool,
        border: [u8; 4],
        [s, t, r]: [&[f32]; 3],
        out: &mut [[f32; 4]],
    ) {
        const INV: f32 = 1.0 / 255.0;
        let [ax, ay, az] = &self.axes;
        if !linear {
            let fin = |v: f32| if v.is_finite() { v } else { 0.0 };
            for (((o, &s), &t), &r) in out.iter_mut().zip(s).zip(t).zip(r) {
                let i = wrap_nearest(ax.mode, fin(s), ax.n);
                let j = wrap_nearest(ay.mode, fin(t), ay.n);
                let k = wrap_nearest(az.mode, fin(r), az.n);
                *o = self.texel(i, j, k, border).map(|c| c as f32 * INV);
            }
            return;
        }
        let border = u32::from_ne_bytes(border);
        // With a transparent black border, a fragment whose s, t or r lies at or beyond
        // the clamp of CLAMP_TO_BORDER (s ≤ −½/n or s ≥ 1 + ½/n) samples +0 exactly:
        // along that axis both texels are the border, or the border has weight 1 and
        // the texel inside weight 0 ((1 − 0)·0 + 0·T = +0), and every later lerp
        // blends zeros. Only the others (`live`) go through the wrap and the fetches.
        let n = out.len().min(SPAN);
        if border == 0 && self.axes.iter().any(|a| a.mode == GL_CLAMP_TO_BORDER) {
            // Whole spans, for loops LLVM vectorizes: the finite coordinates and which
            // fragments are culled (bounds ±∞ on the axes that never cull).
            let mut v = [[0.0f32; SPAN]; 3];
            let mut culled = [false; SPAN];
            // Lanes in fours up to the span's end (past it: 0, never read).
            let lanes = ((n + 3) & !3).min(SPAN);
            for (a, (v, c)) in v.iter_mut().zip([s, t, r]).enumerate() {
                let ax = &self.axes[a];
                let (lo, hi) = if ax.mode == GL_CLAMP_TO_BORDER {
                    // f32 bounds inside the f64 ones (a size not a power of two makes
                    // ½/n inexact): a fragment they cull is beyond the f64 clamp.
                    let (lo, hi) = (ax.lo as f32, ax.hi as f32);
                    (
                        if lo as f64 > ax.lo {
                            lo.next_down()
                        } else {
                            lo
                        },
                        if (hi as f64) < ax.hi {
                            hi.next_up()
                        } else {
                            hi
                        },
                    )
                } else {
                    (f32::NEG_INFINITY, f32::INFINITY)
                };
                for (v, &c) in v.iter_mut().zip(c) {
                    *v = c;
                }
                for (v, cu) in v.iter_mut().zip(&mut culled).take(lanes) {
                    let x = if v.is_finite() { *v } else { 0.0 };
                    *v = x;
                    *cu |= (x <= lo) | (x >= hi);
                }
            }
            let live_count = culled[..n].iter().filter(|&&c| !c).count();
            if live_count < n {
                out[..n].fill([0.0; 4]);
                if live_count == 0 {
                    return;
                }
                // The live fragments packed, filtered, put back.
                let mut packed = [[0.0f32; SPAN]; 3];
                let mut live = [0u8; SPAN];
                let mut m = 0;
                for k in 0..n {
                    for a in 0..3 {
                        packed[a][m] = v[a][k];
                    }
                    live[m] = k as u8;
                    m += !culled[k] as usize;
                }
                let mut texels = [[0.0f32; 4]; SPAN];
                let [ps, pt, pr] = &packed;
                self.blend_span(border, [&ps[..m], &pt[..m], &pr[..m]], &mut texels[..m]);
                for (&k, t) in live[..m].iter().zip(&texels[..m]) {
                    out[k as usize] = *t;
                }
                return;
            }
        }
        self.blend_span(border, [s, t, r], &mut out[..n]);
    }

    /// LINEAR filtering of the level for each fragment of a span (at most SPAN).
    #[inline(always)]
    fn blend_span(&self, border: u32, [s, t, r]: [&[f32]; 3], out: &mut [[f32; 4]]) {
        let [ax, ay, az] = &self.axes;
        let (mut x, mut y, mut z) = (AxisSpan::new(), AxisSpan::new(), AxisSpan::new());
        let (w, h) = (ax.n as u32, ay.n as u32);
        ax.span_of(s, 1, FOOTPRINT[0], &mut x);
        ay.span_of(t, w, FOOTPRINT[1], &mut y);
        az.span_of(r, w * h, FOOTPRINT[2], &mut z);
        for (k, o) in out.iter_mut().enumerate().take(SPAN) {
            let inside = x.inside[k] & y.inside[k] & z.inside[k];
            if inside == 0 && border == 0 {
                // Every texel is the transparent border: see below.
                *o = [0.0; 4];
                continue;
            }
            let ox = [x.off0[k], x.off1[k]];
            let oy = [y.off0[k], y.off1[k]];
            let oz = [z.off0[k], z.off1[k]];
            let at = |c: usize| (ox[c & 1] + oy[(c >> 1) & 1] + oz[c >> 2]) as usize;
            let mut ts = [0u32; 8];
            if inside == 0xff {
                // The whole footprint inside the array: no border to select.
                for (c, t) in ts.iter_mut().enumerate() {
                    *t = self.tx.get(at(c)).map_or(0, |p| u32::from_ne_bytes(*p));
                }
            } else {
                for (c, t) in ts.iter_mut().enumerate() {
                    let v = self
                        .tx
                        .get(at(c))
                        .map_or(border, |p| u32::from_ne_bytes(*p));
                    *t = if (inside >> c) & 1 != 0 { v } else { border };
                }
            }
            let any = ts.iter().fold(0, |a, &t| a | t);
            // Eight zero texels blend to +0 whatever the weights (empty space in a
            // volume, a transparent border): skip the blend.
            *o = if any == 0 {
                [0.0; 4]
            } else {
                trilerp(ts, x.weight[k], y.weight[k], z.weight[k])
            };
        }
    }
}

/// The trilinear blend of texels `t[i + 2j + 4k]` with weights a (s), b (t), g (r),
/// scaled to [0, 1]: [`Sampler::filter`]'s lerps (1 − w)·x + w·y, in its order. Out of
/// line so that LLVM makes each step one 4-wide operation (see `bilerp`).
#[inline(never)]
#[allow(clippy::needless_range_loop)]
fn trilerp(ts: [u32; 8], a: f32, b: f32, g: f32) -> [f32; 4] {
    const INV: f32 = 1.0 / 255.0;
    let mut t = [[0.0f32; 4]; 8];
    for (t, p) in t.iter_mut().zip(ts) {
        let p = p.to_ne_bytes();
        for c in 0..4 {
            t[c] = p[c] as f32 * INV;
        }
    }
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
        // The levels Sampler::sample's choice reads (equations 3.23–3.25, as the 2D pick).
        let last = self.faces.first()?.len().checked_sub(1)?;
        let (f, d1, second) = choose_levels(self, last, lambda);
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
    pub fn sample(&self, s: f32, t: f32, r: f32) -> [f32; 4] {
        let mut out = [[0.0; 4]];
        self.sample_span(&[s], &[t], &[r], &mut out);
        out[0]
    }

    /// [`Fast3dPick::sample`] for each fragment of a span (structure of arrays): the
    /// wrap of each axis a loop of its own, then the fetches and blends.
    pub fn sample_span(&self, s: &[f32], t: &[f32], r: &[f32], out: &mut [[f32; 4]]) {
        crate::simd::dispatch((self, [s, t, r], out), span_body, span_avx2)
    }

    #[allow(clippy::needless_range_loop)]
    #[inline(always)]
    fn sample_span_in(&self, s: &[f32], t: &[f32], r: &[f32], out: &mut [[f32; 4]]) {
        let n = out.len().min(s.len()).min(t.len()).min(r.len());
        let mut at = 0;
        while at < n {
            let end = (at + SPAN).min(n);
            let coords = [&s[at..end], &t[at..end], &r[at..end]];
            let out = &mut out[at..end];
            self.first
                .filter_span(self.linear, self.border, coords, out);
            if let Some((l2, fr)) = &self.second {
                let mut t2 = [[0.0f32; 4]; SPAN];
                let t2 = &mut t2[..end - at];
                l2.filter_span(self.linear, self.border, coords, t2);
                for (o, t2) in out.iter_mut().zip(t2.iter()) {
                    *o = mix_levels(*o, *t2, *fr);
                }
            }
            at = end;
        }
    }
}

type SpanArgs<'a, 'b> = (&'a Fast3dPick<'b>, [&'a [f32]; 3], &'a mut [[f32; 4]]);

#[inline(always)]
fn span_body((pick, [s, t, r], out): SpanArgs<'_, '_>) {
    pick.sample_span_in(s, t, r, out)
}
crate::avx2_twin!(fn span_avx2(a: SpanArgs<'_, '_>) -> () = span_body;);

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
        for v in [
            -0.0,
            0.0,
            1e-300,
            -1e-300,
            0.49999999999999994,
            -0.5000000000000001,
        ] {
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
                    assert_eq!(
                        (i0, i1, a.to_bits()),
                        (j0, j1, b.to_bits()),
                        "{mode:#x} n {n} s {s}"
                    );
                }
            }
        }
    }

    /// A 3D RGBA texture of `w`×`h`×`d` texels, a quarter of them zero (empty space),
    /// with its mipmaps when `mip`.
    fn volume(w: i32, h: i32, d: i32, mip: bool) -> crate::texture::TextureObject {
        use crate::texture::{TextureObject, tex_image};
        let mut o = TextureObject::with_target(1, GL_TEXTURE_3D);
        let (mut w, mut h, mut d, mut level) = (w, h, d, 0);
        loop {
            let px: Vec<u8> = (0..w * h * d)
                .flat_map(|i| {
                    let v = (i as u32).wrapping_mul(2_654_435_761) >> 8;
                    if v.is_multiple_of(4) {
                        [0; 4]
                    } else {
                        [v as u8, (v >> 8) as u8, (v >> 16) as u8, (v >> 3) as u8]
                    }
                })
                .collect();
            tex_image(
                &mut o,
                GL_TEXTURE_3D,
                level,
                GL_RGBA as i32,
                w,
                h,
                d,
                0,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                Some(&px),
                &crate::pixel::PixelStore::packed(),
                256,
            )
            .unwrap();
            if !mip || (w == 1 && h == 1 && d == 1) {
                return o;
            }
            (w, h, d, level) = ((w / 2).max(1), (h / 2).max(1), (d / 2).max(1), level + 1);
        }
    }

    /// Coordinates about every texel edge and centre of sizes up to 8, the clamp bounds
    /// ±½/n and 1 ± ½/n of sizes up to 32, far outside, and non-finite.
    fn coords() -> Vec<f32> {
        let mut v = vec![
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            1e30,
            -1e30,
            -0.0,
        ];
        for n in [1.0f32, 2.0, 3.0, 4.0, 5.0, 8.0, 16.0, 32.0] {
            for x in [-0.5 / n, 1.0 + 0.5 / n, 0.5 / n, 1.0 - 0.5 / n] {
                v.extend([x, x.next_up(), x.next_down()]);
            }
        }
        for k in -12..=36 {
            let x = k as f32 / 24.0;
            v.extend([x, x.next_up(), x.next_down()]);
        }
        let mut seed = 7u32;
        for _ in 0..200 {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            v.push((seed >> 8) as f32 / (1 << 24) as f32 * 2.6 - 0.8);
        }
        v
    }

    /// Every filter, wrap mode, border colour and λ region the fused 3D loop takes gives
    /// the bits `Sampler::sample` gives, in spans of every length.
    #[test]
    fn fast3d_pick_samples_as_sample_does() {
        use crate::texture::{Sampler, tex_parameter};
        use std::sync::Arc;
        let modes = [
            GL_REPEAT,
            GL_CLAMP,
            GL_CLAMP_TO_EDGE,
            GL_CLAMP_TO_BORDER,
            GL_MIRRORED_REPEAT,
        ];
        let mut wraps: Vec<[GLenum; 3]> = modes.iter().map(|&m| [m; 3]).collect();
        wraps.extend([
            [GL_CLAMP_TO_BORDER, GL_CLAMP_TO_EDGE, GL_REPEAT],
            [GL_REPEAT, GL_CLAMP_TO_BORDER, GL_CLAMP],
            [GL_MIRRORED_REPEAT, GL_CLAMP, GL_CLAMP_TO_BORDER],
        ]);
        let filters = [
            (GL_LINEAR, GL_LINEAR),
            (GL_NEAREST, GL_NEAREST),
            (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR),
            (GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST),
            (GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR),
        ];
        let v = |c: u8| c as f32 * (1.0 / 255.0);
        let borders = [
            [0.0; 4],
            [v(255), v(0), v(128), v(51)],
            [0.3, 0.0, 0.0, 0.0],
        ];
        let cs = coords();
        // (s, t, r) triples: each coordinate list against shifted copies of itself.
        let triples: Vec<[f32; 3]> = (0..cs.len())
            .flat_map(|i| {
                let c = &cs;
                [0usize, 5, 17].map(move |k| {
                    [
                        c[i],
                        c[(i + 7 + k) % c.len()],
                        c[(i * 3 + 11 + k) % c.len()],
                    ]
                })
            })
            .collect();
        let mut checked = 0;
        for (w, h, d) in [(8, 4, 2), (4, 4, 4), (1, 2, 1), (3, 5, 2), (32, 2, 8)] {
            for (min, mag) in filters {
                let mip = min != GL_LINEAR && min != GL_NEAREST;
                let mut o = volume(w, h, d, mip);
                let set = |o: &mut crate::texture::TextureObject, p: GLenum, x: GLenum| {
                    tex_parameter(o, p, &[x as f32]).unwrap()
                };
                set(&mut o, GL_TEXTURE_MIN_FILTER, min);
                set(&mut o, GL_TEXTURE_MAG_FILTER, mag);
                for wrap in &wraps {
                    set(&mut o, GL_TEXTURE_WRAP_S, wrap[0]);
                    set(&mut o, GL_TEXTURE_WRAP_T, wrap[1]);
                    set(&mut o, GL_TEXTURE_WRAP_R, wrap[2]);
                    for border in borders {
                        tex_parameter(&mut o, GL_TEXTURE_BORDER_COLOR, &border).unwrap();
                        let smp = Sampler::new(&Arc::new(o.clone()), 0.0).unwrap();
                        let reach = wrap
                            .iter()
                            .any(|&m| m == GL_CLAMP || m == GL_CLAMP_TO_BORDER);
                        for lambda in [-1.0f32, 0.0, 0.4, 1.0, 1.5, 2.7, 9.0, f32::NAN] {
                            let Some(pick) = smp.fast3d_pick(lambda) else {
                                assert!(reach && border[0] == 0.3, "{wrap:x?} {border:?}");
                                continue;
                            };
                            // Spans of 1, 3, 64 and 100 fragments, from varied starts.
                            for (start, len) in [(0, 1), (9, 3), (30, 64), (100, 100)] {
                                let span = &triples[start..start + len];
                                let [s, t, r] = [0, 1, 2]
                                    .map(|a| span.iter().map(|c| c[a]).collect::<Vec<_>>());
                                let mut got = vec![[0.0f32; 4]; len];
                                pick.sample_span(&s, &t, &r, &mut got);
                                for (c, g) in span.iter().zip(&got) {
                                    let want = smp.sample(c[0], c[1], c[2], lambda);
                                    assert_eq!(
                                        g.map(f32::to_bits),
                                        want.map(f32::to_bits),
                                        "{w}x{h}x{d} {min:#x}/{mag:#x} {wrap:x?} {border:?} \
                                         λ {lambda} at {c:?}: {g:?} != {want:?}"
                                    );
                                    checked += 1;
                                }
                            }
                        }
                    }
                }
            }
        }
        assert!(checked > 600_000, "{checked}");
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
