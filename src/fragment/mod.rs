//! Per-fragment operations (spec chapter 4.1): scissor (applied by the rasterizer as a
//! bounding rectangle), alpha test, stencil test, depth test, blending, logic op and the
//! write masks. `FragmentOps` is a snapshot derived from the GL state once per state
//! change; its `Option`s say which stages run, so disabled stages cost one branch.

#![forbid(unsafe_code)]

pub mod fog;
pub mod texturing;

pub use fog::ColorSumFog;

use crate::framebuffer::{Rgba8, TILE, TileMut};
use crate::gl::*;

#[derive(Clone, Debug)]
pub struct StencilOps {
    pub func: GLenum,
    pub reference: u8,
    pub value_mask: u8,
    pub write_mask: u8,
    pub fail: GLenum,
    pub zfail: GLenum,
    pub zpass: GLenum,
}

#[derive(Clone, Debug)]
pub struct BlendOps {
    pub src_rgb: GLenum,
    pub dst_rgb: GLenum,
    pub src_alpha: GLenum,
    pub dst_alpha: GLenum,
    pub eq_rgb: GLenum,
    pub eq_alpha: GLenum,
    pub color: [f32; 4],
}

#[derive(Clone, Debug)]
pub struct FragmentOps {
    pub alpha_test: Option<(GLenum, f32)>,
    pub stencil: Option<StencilOps>,
    /// Depth function when the depth test is on and a depth buffer exists.
    pub depth_func: Option<GLenum>,
    pub depth_write: bool,
    /// Never set together with `logic_op`: an enabled logic op replaces blending
    /// (spec 4.1.8).
    pub blend: Option<BlendOps>,
    pub logic_op: Option<GLenum>,
    pub color_mask: [bool; 4],
    /// The active occlusion query's counter: fragments that passed the stencil and
    /// depth tests (spec 4.1.6).
    pub samples_passed: Option<std::sync::Arc<std::sync::atomic::AtomicU64>>,
}

/// `$f::<F>(args)` with the comparison function `$func` as the constant F: a span's
/// loop instantiated per function, so that no fragment chooses it.
macro_rules! per_function {
    ($func:expr, $f:ident$([$($g:tt)*])?($($arg:expr),*)) => {
        match $func {
            GL_NEVER => $f::<GL_NEVER $(, $($g)*)?>($($arg),*),
            GL_LESS => $f::<GL_LESS $(, $($g)*)?>($($arg),*),
            GL_EQUAL => $f::<GL_EQUAL $(, $($g)*)?>($($arg),*),
            GL_LEQUAL => $f::<GL_LEQUAL $(, $($g)*)?>($($arg),*),
            GL_GREATER => $f::<GL_GREATER $(, $($g)*)?>($($arg),*),
            GL_NOTEQUAL => $f::<GL_NOTEQUAL $(, $($g)*)?>($($arg),*),
            GL_GEQUAL => $f::<GL_GEQUAL $(, $($g)*)?>($($arg),*),
            _ => $f::<GL_ALWAYS $(, $($g)*)?>($($arg),*),
        }
    };
}
pub(crate) use per_function;

/// The eight comparison functions (glDepthFunc, glStencilFunc, glAlphaFunc).
pub const COMPARE_FUNCS: [GLenum; 8] = [
    GL_NEVER,
    GL_LESS,
    GL_EQUAL,
    GL_LEQUAL,
    GL_GREATER,
    GL_NOTEQUAL,
    GL_GEQUAL,
    GL_ALWAYS,
];

/// `pass[i] &= value F reference` for each stored value, (value, reference) =
/// `operands(i, stored[i])`.
#[inline(always)]
fn test_span<const F: GLenum, T: Copy, U: PartialOrd>(
    pass: &mut [bool],
    stored: &[T],
    operands: impl Fn(usize, T) -> (U, U),
) {
    for (i, (p, &s)) in pass.iter_mut().zip(stored).enumerate() {
        let (v, r) = operands(i, s);
        // `&`, not `&&`: no branch a fragment, so the loop vectorizes.
        *p &= compare(F, v, r);
    }
}

/// The depth test of a span without stencil: `alive[i]` becomes whether fragment i
/// passes, and a passing one writes its depth when `write`.
#[inline(always)]
fn depth_span<const F: GLenum>(alive: &mut [bool], depth: &mut [u32], z: &[u32], write: bool) {
    for ((a, d), &z) in alive.iter_mut().zip(depth).zip(z) {
        let pass = *a & compare(F, z, *d);
        *a = pass;
        *d = if pass && write { z } else { *d };
    }
}

/// Compare with a GL comparison function (glAlphaFunc, glDepthFunc, glStencilFunc).
#[inline(always)]
pub fn compare<T: PartialOrd>(func: GLenum, value: T, reference: T) -> bool {
    match func {
        GL_NEVER => false,
        GL_LESS => value < reference,
        GL_EQUAL => value == reference,
        GL_LEQUAL => value <= reference,
        GL_GREATER => value > reference,
        GL_NOTEQUAL => value != reference,
        GL_GEQUAL => value >= reference,
        _ => true,
    }
}

/// Float colour to an 8-bit unsigned normalised value, rounding to nearest (spec 2.14.9).
/// A tie (c·255 exactly k + ½ in f32, as for 0.3 or 0.7) goes to the even k, as both
/// Mesa drivers round (measured: glColor3f(0.3, ..) gives 76 in llvmpipe and softpipe).
#[inline(always)]
#[allow(clippy::manual_clamp)] // clamp keeps NaN, max() does not
pub fn to_unorm8(c: f32) -> u8 {
    // Adding 2^23 rounds a value in [0, 255] to the nearest integer, ties to even, in
    // the default rounding mode (round_ties_even without SSE4.1 is a libm call), and
    // leaves that integer in the low mantissa bits: no float-to-int conversion (whose
    // saturation costs more than the rest). max() takes NaN (any payload) to 0.
    const ROUND: f32 = 8_388_608.0;
    ((c.max(0.0).min(1.0) * 255.0 + ROUND).to_bits() & 0xff) as u8
}

/// A window depth in [0, 1] (NaN → 0) as a depth-buffer value of at most `max`, rounded
/// to nearest (half away from zero, as f64::round), for buffers of up to 32 bits,
/// without a float→int conversion (the 64-bit one does not vectorize, the saturating
/// ones cost more than the rest), so span loops vectorize. v = z·max < 2^32, and
/// ⌊v + ½⌋ = ⌊v⌋ + (v − ⌊v⌋ ≥ ½) even where v + ½ rounds (only when it reaches the
/// next power of two, whose floor it keeps); adding 2^52 rounds it to an integer left
/// in the low mantissa bits, one less when that rounded up (wrapping: at 2^32 − ½ the
/// low bits are 0 and one less is 2^32 − 1). Checked against the rounding formula for
/// every f32 in [0, 1] and 16-, 24- and 32-bit buffers (`depth_value_rounds_as_f64_round`
/// samples that check).
#[inline(always)]
#[allow(clippy::manual_clamp)] // clamp keeps NaN, max() does not
pub fn depth_value(z: f32, max: u32) -> u32 {
    const ROUND: f64 = 4_503_599_627_370_496.0; // 2^52
    // max() takes NaN to 0.
    let x = z.max(0.0).min(1.0) as f64 * max as f64 + 0.5;
    let big = x + ROUND;
    let k = big.to_bits() as u32;
    if big - ROUND > x {
        k.wrapping_sub(1)
    } else {
        k
    }
}

#[inline(always)]
pub fn from_unorm8(c: u8) -> f32 {
    c as f32 * (1.0 / 255.0)
}

fn stencil_op(op: GLenum, s: u8, reference: u8) -> u8 {
    match op {
        GL_ZERO => 0,
        GL_REPLACE => reference,
        GL_INCR => s.saturating_add(1),
        GL_DECR => s.saturating_sub(1),
        GL_INVERT => !s,
        GL_INCR_WRAP => s.wrapping_add(1),
        GL_DECR_WRAP => s.wrapping_sub(1),
        _ => s, // GL_KEEP
    }
}

fn blend_factor(f: GLenum, src: [f32; 4], dst: [f32; 4], constant: [f32; 4], ch: usize) -> f32 {
    match f {
        GL_ZERO => 0.0,
        GL_ONE => 1.0,
        GL_SRC_COLOR => src[ch],
        GL_ONE_MINUS_SRC_COLOR => 1.0 - src[ch],
        GL_DST_COLOR => dst[ch],
        GL_ONE_MINUS_DST_COLOR => 1.0 - dst[ch],
        GL_SRC_ALPHA => src[3],
        GL_ONE_MINUS_SRC_ALPHA => 1.0 - src[3],
        GL_DST_ALPHA => dst[3],
        GL_ONE_MINUS_DST_ALPHA => 1.0 - dst[3],
        GL_CONSTANT_COLOR => constant[ch],
        GL_ONE_MINUS_CONSTANT_COLOR => 1.0 - constant[ch],
        GL_CONSTANT_ALPHA => constant[3],
        GL_ONE_MINUS_CONSTANT_ALPHA => 1.0 - constant[3],
        GL_SRC_ALPHA_SATURATE => {
            if ch == 3 {
                1.0
            } else {
                src[3].min(1.0 - dst[3])
            }
        }
        _ => 0.0,
    }
}

fn blend_equation(eq: GLenum, s: f32, sf: f32, d: f32, df: f32) -> f32 {
    match eq {
        GL_FUNC_SUBTRACT => s * sf - d * df,
        GL_FUNC_REVERSE_SUBTRACT => d * df - s * sf,
        GL_MIN => s.min(d),
        GL_MAX => s.max(d),
        _ => s * sf + d * df,
    }
}

impl BlendOps {
    /// The common blends worth a loop of their own: FUNC_ADD for colour and alpha with
    /// the same factors for both.
    #[inline(always)]
    pub(crate) fn shortcut(&self) -> Option<BlendShortcut> {
        if self.eq_rgb != GL_FUNC_ADD
            || self.eq_alpha != GL_FUNC_ADD
            || self.src_rgb != self.src_alpha
            || self.dst_rgb != self.dst_alpha
        {
            return None;
        }
        Some(match (self.src_rgb, self.dst_rgb) {
            (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) => BlendShortcut::Over,
            (GL_ONE, GL_ONE) => BlendShortcut::Add,
            (GL_SRC_ALPHA, GL_ONE) => BlendShortcut::AlphaAdd,
            (GL_ONE, GL_ONE_MINUS_SRC_ALPHA) => BlendShortcut::PremultipliedOver,
            _ => return None,
        })
    }

    /// Blend (spec 4.1.8) in floating point; colours are already clamped to [0, 1].
    pub fn apply(&self, src: [f32; 4], dst: Rgba8) -> [f32; 4] {
        let dst = dst.map(from_unorm8);
        if let Some(k) = self.shortcut() {
            return k.apply(src, dst);
        }
        let mut out = [0.0; 4];
        for (ch, o) in out.iter_mut().enumerate() {
            let (sf, df, eq) = if ch < 3 {
                (self.src_rgb, self.dst_rgb, self.eq_rgb)
            } else {
                (self.src_alpha, self.dst_alpha, self.eq_alpha)
            };
            let s_f = blend_factor(sf, src, dst, self.color, ch);
            let d_f = blend_factor(df, src, dst, self.color, ch);
            *o = blend_equation(eq, src[ch], s_f, dst[ch], d_f);
        }
        out
    }
}

/// [`BlendOps::shortcut`]'s blends, s·sf + d·df with the factors written out: where a
/// factor is one its product is exact, so leaving it out gives the same bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum BlendShortcut {
    /// SRC_ALPHA, ONE_MINUS_SRC_ALPHA: transparency.
    Over,
    /// ONE, ONE: light accumulation (MuJoCo's shadowed lights).
    Add,
    /// SRC_ALPHA, ONE: glows and particles (xscreensaver's glblur).
    AlphaAdd,
    /// ONE, ONE_MINUS_SRC_ALPHA: premultiplied transparency.
    PremultipliedOver,
}

impl BlendShortcut {
    /// The blend of `src` over the destination `dst` (both in [0, 1]).
    #[inline(always)]
    pub(crate) fn apply(self, src: [f32; 4], dst: [f32; 4]) -> [f32; 4] {
        let a = src[3];
        match self {
            BlendShortcut::Over => std::array::from_fn(|ch| src[ch] * a + dst[ch] * (1.0 - a)),
            BlendShortcut::Add => std::array::from_fn(|ch| src[ch] + dst[ch]),
            BlendShortcut::AlphaAdd => std::array::from_fn(|ch| src[ch] * a + dst[ch]),
            BlendShortcut::PremultipliedOver => {
                std::array::from_fn(|ch| src[ch] + dst[ch] * (1.0 - a))
            }
        }
    }
}

fn logic_op(op: GLenum, s: u8, d: u8) -> u8 {
    match op {
        GL_CLEAR => 0,
        GL_AND => s & d,
        GL_AND_REVERSE => s & !d,
        GL_COPY => s,
        GL_AND_INVERTED => !s & d,
        GL_NOOP => d,
        GL_XOR => s ^ d,
        GL_OR => s | d,
        GL_NOR => !(s | d),
        GL_EQUIV => !(s ^ d),
        GL_INVERT => !d,
        GL_OR_REVERSE => s | !d,
        GL_COPY_INVERTED => !s,
        GL_OR_INVERTED => !s | d,
        GL_NAND => !(s & d),
        GL_SET => 0xff,
        _ => s,
    }
}

impl FragmentOps {
    /// The alpha test (spec 4.1.4) of a fragment of colour `color` (unclamped): true
    /// where it passes or is disabled. The comparison happens at the colour buffer's
    /// precision, as Mesa does.
    #[inline(always)]
    pub fn alpha_passes(&self, color: &[f32; 4]) -> bool {
        self.alpha_test.is_none_or(|(func, reference)| {
            compare(
                func,
                to_unorm8(color[3].clamp(0.0, 1.0)),
                to_unorm8(reference),
            )
        })
    }

    /// Run the fragment at tile offset `o` with window depth `z` (a depth-buffer value)
    /// and colour `color` through the per-fragment operations and write what survives.
    #[inline(always)]
    pub fn process(&self, tile: &mut TileMut<'_>, o: usize, z: u32, color: [f32; 4]) {
        let color = color.map(|c| c.clamp(0.0, 1.0));
        if !self.alpha_passes(&color) {
            return;
        }
        if let Some(st) = &self.stencil
            && !tile.stencil.is_empty()
        {
            let s = tile.stencil[o];
            // The reference is on the left: LESS passes when ref < stored (spec 4.1.5).
            let pass = compare(st.func, st.reference & st.value_mask, s & st.value_mask);
            if !pass {
                let ns = stencil_op(st.fail, s, st.reference);
                tile.stencil[o] = (s & !st.write_mask) | (ns & st.write_mask);
                return;
            }
            let depth_pass = match self.depth_func {
                Some(f) => compare(f, z, tile.depth[o]),
                None => true,
            };
            let ns = stencil_op(
                if depth_pass { st.zpass } else { st.zfail },
                s,
                st.reference,
            );
            tile.stencil[o] = (s & !st.write_mask) | (ns & st.write_mask);
            if !depth_pass {
                return;
            }
            if self.depth_func.is_some() && self.depth_write {
                tile.depth[o] = z;
            }
            self.write_color(tile, o, color);
            return;
        }
        if let Some(f) = self.depth_func {
            if !compare(f, z, tile.depth[o]) {
                return;
            }
            if self.depth_write {
                tile.depth[o] = z;
            }
        }
        self.write_color(tile, o, color);
    }

    /// [`FragmentOps::process`] for a span of fragments at buffer offsets `o..o + n`
    /// (`n = z.len()`, at most a tile's row), a stage at a time: the alpha test, then
    /// the stencil and depth tests of the fragments still alive, the occlusion count,
    /// then blending or the logic op and the masks. Each fragment meets the operations
    /// `process` applies, in its order, so the buffers end the same.
    #[inline(always)]
    pub fn process_span(&self, tile: &mut TileMut<'_>, o: usize, z: &[u32], color: &[[f32; 4]]) {
        let n = z.len().min(color.len()).min(TILE);
        let mut src = [[0.0f32; 4]; TILE];
        // The clamp as one run of channels: fragment by fragment LLVM clamped a
        // 4-lane vector at a time with a load and store around each.
        let channels = src[..n].as_flattened_mut().iter_mut();
        for (s, c) in channels.zip(color[..n].as_flattened()) {
            *s = c.clamp(0.0, 1.0);
        }
        let mut alive = [true; TILE];
        if self.alpha_test.is_some() {
            for (a, s) in alive[..n].iter_mut().zip(&src[..n]) {
                *a = self.alpha_passes(s);
            }
        }
        let stencil = self.stencil.as_ref().filter(|_| !tile.stencil.is_empty());
        match (stencil, self.depth_func) {
            (Some(st), depth_func) => {
                // The two tests a span at a time (each function's loop chosen once),
                // then each fragment's stencil operation and depth write.
                let (value, reference) = (st.value_mask, st.reference & st.value_mask);
                let mut stencil_pass = alive;
                let stored = &tile.stencil[o..o + n];
                per_function!(st.func, test_span[_, _](&mut stencil_pass[..n], stored, |_, s| (reference, s & value)));
                let mut depth_pass = stencil_pass;
                if let Some(f) = depth_func {
                    let stored = &tile.depth[o..o + n];
                    per_function!(f, test_span[_, _](&mut depth_pass[..n], stored, |i, d| (z[i], d)));
                }
                let keep = st.fail == GL_KEEP && st.zfail == GL_KEEP && st.zpass == GL_KEEP;
                let stored = &mut tile.stencil[o..o + n];
                if st.write_mask == 0 || keep {
                    // The stencil buffer does not change (a reflection drawn where
                    // the stencil is set).
                } else if st.fail == GL_REPLACE && st.zfail == GL_REPLACE && st.zpass == GL_REPLACE
                {
                    // Every live fragment's stencil becomes the reference (marking).
                    let w = st.reference & st.write_mask;
                    for (s, &a) in stored.iter_mut().zip(&alive[..n]) {
                        *s = if a { (*s & !st.write_mask) | w } else { *s };
                    }
                } else {
                    for i in 0..n {
                        if !alive[i] {
                            continue;
                        }
                        let s = stored[i];
                        let op = match (stencil_pass[i], depth_pass[i]) {
                            (false, _) => st.fail,
                            (true, true) => st.zpass,
                            (true, false) => st.zfail,
                        };
                        let ns = stencil_op(op, s, st.reference);
                        stored[i] = (s & !st.write_mask) | (ns & st.write_mask);
                    }
                }
                if depth_func.is_some() && self.depth_write {
                    let depth = &mut tile.depth[o..o + n];
                    for ((d, &z), &pass) in depth.iter_mut().zip(&z[..n]).zip(&depth_pass[..n]) {
                        *d = if pass { z } else { *d };
                    }
                }
                // A fragment that failed either test is discarded (4.1.5, 4.1.6).
                alive = depth_pass;
            }
            (None, Some(f)) => {
                let depth = &mut tile.depth[o..o + n];
                per_function!(
                    f,
                    depth_span(&mut alive[..n], depth, &z[..n], self.depth_write)
                );
            }
            (None, None) => {}
        }
        if let Some(q) = &self.samples_passed {
            let passed = alive[..n].iter().filter(|&&a| a).count() as u64;
            q.fetch_add(passed, std::sync::atomic::Ordering::Relaxed);
        }
        // With every channel masked nothing reaches the colour buffers (4.2.2).
        if self.color_mask == [false; 4] {
            return;
        }
        // Each draw buffer (none for GL_NONE, two for FRONT_AND_BACK).
        for buffer in [&mut *tile.color, &mut *tile.color2] {
            let Some(dst) = buffer.get_mut(o..o + n) else {
                continue;
            };
            self.color_span(dst, &src[..n], &alive[..n]);
        }
    }

    /// [`FragmentOps::color_out`] of each live fragment of a span: the over and additive
    /// blends and the plain write with every channel written as loops of their own
    /// (each fragment computed, the dead ones keeping their pixel: no branch a
    /// fragment), anything else fragment by fragment.
    #[inline(always)]
    fn color_span(&self, dst: &mut [Rgba8], src: &[[f32; 4]], alive: &[bool]) {
        #[inline(always)]
        fn each(
            dst: &mut [Rgba8],
            src: &[[f32; 4]],
            alive: &[bool],
            f: impl Fn([f32; 4], [f32; 4]) -> [f32; 4],
        ) {
            for ((d, s), &a) in dst.iter_mut().zip(src).zip(alive) {
                let out = f(*s, d.map(from_unorm8)).map(to_unorm8);
                *d = if a { out } else { *d };
            }
        }
        let all = self.color_mask == [true; 4] && self.logic_op.is_none();
        match self.blend.as_ref().map(|b| b.shortcut()) {
            // A loop for each shortcut, so that the blend is not chosen a fragment.
            Some(Some(k)) if all => match k {
                BlendShortcut::Over => {
                    each(dst, src, alive, |s, d| BlendShortcut::Over.apply(s, d))
                }
                BlendShortcut::Add => each(dst, src, alive, |s, d| BlendShortcut::Add.apply(s, d)),
                BlendShortcut::AlphaAdd => {
                    each(dst, src, alive, |s, d| BlendShortcut::AlphaAdd.apply(s, d))
                }
                BlendShortcut::PremultipliedOver => each(dst, src, alive, |s, d| {
                    BlendShortcut::PremultipliedOver.apply(s, d)
                }),
            },
            None if all => each(dst, src, alive, |s, _| s),
            _ => {
                for ((d, s), &a) in dst.iter_mut().zip(src).zip(alive) {
                    if a {
                        *d = self.color_out(*d, *s);
                    }
                }
            }
        }
    }

    /// Whether only the depth test (if any) stands between a fragment and a plain
    /// write of its colour: no alpha, stencil, blending, logic op, masks or query.
    pub fn is_plain(&self) -> bool {
        self.alpha_test.is_none()
            && self.stencil.is_none()
            && self.blend.is_none()
            && self.logic_op.is_none()
            && self.color_mask == [true; 4]
            && self.samples_passed.is_none()
    }

    /// Write to each draw buffer (none for GL_NONE, two for FRONT_AND_BACK).
    #[inline(always)]
    fn write_color(&self, tile: &mut TileMut<'_>, o: usize, color: [f32; 4]) {
        // A fragment that reaches the colour buffers passed the stencil and depth tests:
        // the occlusion query counts it.
        if let Some(n) = &self.samples_passed {
            n.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        }
        if let Some(dst) = tile.color.get(o).copied() {
            tile.color[o] = self.color_out(dst, color);
        }
        if let Some(dst) = tile.color2.get(o).copied() {
            tile.color2[o] = self.color_out(dst, color);
        }
    }

    #[inline(always)]
    fn color_out(&self, dst: Rgba8, color: [f32; 4]) -> Rgba8 {
        // Blending and the logic op are alternatives, not a sequence (spec 4.1.8):
        // the logic op combines the unblended source with the destination.
        let mut src;
        if let Some(op) = self.logic_op {
            src = color.map(to_unorm8);
            for ch in 0..4 {
                src[ch] = logic_op(op, src[ch], dst[ch]);
            }
        } else {
            src = match &self.blend {
                Some(b) => b.apply(color, dst),
                None => color,
            }
            .map(to_unorm8);
        }
        if self.color_mask == [true; 4] {
            src
        } else {
            let mut out = dst;
            for ch in 0..4 {
                if self.color_mask[ch] {
                    out[ch] = src[ch];
                }
            }
            out
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// depth_value is z·max rounded half away from zero (f64's round) for 16-, 24-, 31-
    /// and 32-bit buffers.
    #[test]
    fn depth_value_rounds_as_f64_round() {
        let rounded = |z: f32, max: u32| -> u32 {
            let v = if z.is_nan() {
                0.0
            } else {
                z.clamp(0.0, 1.0) as f64
            } * max as f64;
            v.round() as u32
        };
        let mut zs = vec![
            0.0f32,
            -0.0,
            1.0,
            -1.0,
            2.0,
            0.5,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            1e-30,
        ];
        zs.extend((0..20_000).map(|k| k as f32 / 20_000.0));
        zs.extend((0..20_000).map(|k| (k as f32 / 20_000.0).next_up()));
        // The largest values, where z·max + ½ reaches 2^32.
        zs.extend((0..2_000).scan(1.0f32, |z, _| {
            *z = z.next_down();
            Some(*z)
        }));
        for max in [0xffff, 0xff_ffff, i32::MAX as u32, 0xffff_ff00, u32::MAX] {
            // Every half-way point of a 16-bit buffer, and its neighbours.
            let halves = (0..=0xffff).map(|k| (k as f32 + 0.5) / max as f32);
            for z in zs.iter().copied().chain(halves) {
                for z in [z, z.next_up(), z.next_down()] {
                    assert_eq!(depth_value(z, max), rounded(z, max), "{z} {max:#x}");
                }
            }
        }
    }

    #[test]
    fn unorm8_rounds_to_nearest_and_clamps() {
        assert_eq!(to_unorm8(0.5), 128);
        assert_eq!(to_unorm8(1.5), 255);
        assert_eq!(to_unorm8(-1.0), 0);
        assert_eq!(to_unorm8(f32::NAN), 0);
        assert_eq!(to_unorm8(127.0 / 255.0), 127);
    }

    #[test]
    fn unorm8_is_round_ties_even_of_the_clamped_product() {
        // Every f32 from just below 0 to just above 1 (and a sample of the rest).
        let lo = (-0.01f32).to_bits();
        let (a, b) = (0.0f32.to_bits(), 1.01f32.to_bits());
        let want = |c: f32| (c.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8;
        for bits in (a..=b)
            .chain((0x8000_0000..=lo).step_by(97))
            .chain((0..u32::MAX).step_by(4099))
        {
            let c = f32::from_bits(bits);
            assert_eq!(to_unorm8(c), want(c), "{c:e}");
        }
    }

    #[test]
    fn blend_src_alpha_over() {
        let b = BlendOps {
            src_rgb: GL_SRC_ALPHA,
            dst_rgb: GL_ONE_MINUS_SRC_ALPHA,
            src_alpha: GL_SRC_ALPHA,
            dst_alpha: GL_ONE_MINUS_SRC_ALPHA,
            eq_rgb: GL_FUNC_ADD,
            eq_alpha: GL_FUNC_ADD,
            color: [0.0; 4],
        };
        let out = b.apply([1.0, 0.0, 0.0, 0.25], [0, 0, 255, 255]);
        assert!((out[0] - 0.25).abs() < 1e-6 && (out[2] - 0.75).abs() < 1e-6);
    }

    /// FUNC_ADD blending of `sf`, `df` for colour and alpha alike.
    fn add_blend(sf: GLenum, df: GLenum) -> BlendOps {
        BlendOps {
            src_rgb: sf,
            dst_rgb: df,
            src_alpha: sf,
            dst_alpha: df,
            eq_rgb: GL_FUNC_ADD,
            eq_alpha: GL_FUNC_ADD,
            color: [0.0; 4],
        }
    }

    /// Every shortcut of `apply` gives the general formula's bits
    /// (factors from `blend_factor`, `blend_equation`) for every destination byte and
    /// a sweep of source values.
    #[test]
    fn blend_shortcuts_are_the_general_formula() {
        let pairs = [
            (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA),
            (GL_ONE, GL_ONE),
            (GL_SRC_ALPHA, GL_ONE),
            (GL_ONE, GL_ONE_MINUS_SRC_ALPHA),
        ];
        for (sf, df) in pairs {
            let b = add_blend(sf, df);
            assert!(b.shortcut().is_some());
            for d in 0..=255u8 {
                for k in 0..=64 {
                    let v = k as f32 / 64.0;
                    let src = [v, 1.0 - v, v * v, (v * 0.7 + 0.1).min(1.0)];
                    let dst = [d, 255 - d, d / 3, d.wrapping_mul(7)];
                    let df_ = dst.map(from_unorm8);
                    let want: [f32; 4] = std::array::from_fn(|ch| {
                        let s_f = blend_factor(sf, src, df_, b.color, ch);
                        let d_f = blend_factor(df, src, df_, b.color, ch);
                        blend_equation(GL_FUNC_ADD, src[ch], s_f, df_[ch], d_f)
                    });
                    assert_eq!(b.apply(src, dst).map(f32::to_bits), want.map(f32::to_bits));
                }
            }
        }
    }

    /// `color_span`'s loops write what `color_out` writes to live fragments and leave
    /// the dead ones, for the shortcut blends, the plain write, and a masked general
    /// blend.
    #[test]
    fn color_span_is_color_out_per_fragment() {
        let blend = add_blend;
        let cases = [
            (Some(blend(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)), [true; 4]),
            (Some(blend(GL_ONE, GL_ONE)), [true; 4]),
            (Some(blend(GL_SRC_ALPHA, GL_ONE)), [true; 4]),
            (Some(blend(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)), [true; 4]),
            (None, [true; 4]),
            (
                Some(blend(GL_DST_COLOR, GL_ZERO)),
                [true, false, true, true],
            ),
        ];
        let n = 64;
        let src: Vec<[f32; 4]> = (0..n)
            .map(|k| {
                let v = k as f32 / n as f32;
                [v, 1.0 - v, (v * 3.0).fract(), 0.2 + 0.8 * v]
            })
            .collect();
        let alive: Vec<bool> = (0..n).map(|k| k % 3 != 1).collect();
        let dst0: Vec<Rgba8> = (0..n as u8).map(|k| [k * 4, 255 - k, k, 128]).collect();
        for (blend, color_mask) in cases {
            let ops = FragmentOps {
                alpha_test: None,
                stencil: None,
                depth_func: None,
                depth_write: false,
                blend,
                logic_op: None,
                color_mask,
                samples_passed: None,
            };
            let mut dst = dst0.clone();
            ops.color_span(&mut dst, &src, &alive);
            for k in 0..n {
                let want = if alive[k] {
                    ops.color_out(dst0[k], src[k])
                } else {
                    dst0[k]
                };
                assert_eq!(dst[k], want, "{:?} fragment {k}", ops.blend);
            }
        }
    }

    /// `process_span` (each test a span at a time) leaves the tile `process` leaves
    /// fragment by fragment: every stencil and depth function, stencil operations and
    /// masks, depth writes on and off, colour masks including none, the alpha test.
    #[test]
    fn process_span_is_process_per_fragment() {
        let funcs = COMPARE_FUNCS;
        let stencil_ops = [
            GL_KEEP,
            GL_ZERO,
            GL_REPLACE,
            GL_INCR,
            GL_DECR,
            GL_INVERT,
            GL_INCR_WRAP,
        ];
        let mut seed = 0x1234_5678u32;
        let mut next = move |m: u32| {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed % m
        };
        let n = 48;
        for case in 0..4000 {
            let mut stencil = (case % 4 != 0).then(|| StencilOps {
                func: funcs[next(8) as usize],
                reference: next(4) as u8,
                value_mask: [0xff, 0x03, 0x01][next(3) as usize],
                write_mask: [0xff, 0x0f, 0x00][next(3) as usize],
                fail: stencil_ops[next(7) as usize],
                zfail: stencil_ops[next(7) as usize],
                zpass: stencil_ops[next(7) as usize],
            });
            if let Some(st) = stencil.as_mut().filter(|_| case % 3 == 1) {
                // One operation for all three cases (KEEP and REPLACE have loops of
                // their own).
                (st.zfail, st.zpass) = (st.fail, st.fail);
            }
            let ops = FragmentOps {
                alpha_test: (case % 5 == 0).then_some((GL_GREATER, 0.5)),
                stencil,
                depth_func: (case % 3 != 0).then(|| funcs[next(8) as usize]),
                depth_write: next(2) == 0,
                blend: None,
                logic_op: None,
                color_mask: [[true; 4], [false; 4], [true, false, true, false]][next(3) as usize],
                samples_passed: None,
            };
            let z: Vec<u32> = (0..n).map(|_| next(4)).collect();
            let color: Vec<[f32; 4]> = (0..n)
                .map(|_| [next(256), next(256), next(256), next(256)].map(|v| v as f32 / 255.0))
                .collect();
            let (color0, depth0, stencil0): (Vec<Rgba8>, Vec<u32>, Vec<u8>) = (
                (0..n).map(|_| [next(256) as u8; 4]).collect(),
                (0..n).map(|_| next(4)).collect(),
                (0..n).map(|_| next(4) as u8).collect(),
            );
            let run = |span: bool| {
                let (mut c, mut d, mut st) = (color0.clone(), depth0.clone(), stencil0.clone());
                let mut tile = TileMut {
                    x0: 0,
                    y0: 0,
                    x1: n as i32,
                    y1: 1,
                    stride: n,
                    color: &mut c,
                    color2: &mut [],
                    depth: &mut d,
                    stencil: &mut st,
                };
                if span {
                    ops.process_span(&mut tile, 0, &z, &color);
                } else {
                    for i in 0..n {
                        ops.process(&mut tile, i, z[i], color[i]);
                    }
                }
                (c, d, st)
            };
            assert_eq!(run(true), run(false), "case {case}: {ops:?}");
        }
    }

    #[test]
    fn stencil_ops_saturate_or_wrap() {
        assert_eq!(stencil_op(GL_INCR, 255, 0), 255);
        assert_eq!(stencil_op(GL_INCR_WRAP, 255, 0), 0);
        assert_eq!(stencil_op(GL_DECR, 0, 0), 0);
        assert_eq!(stencil_op(GL_DECR_WRAP, 0, 0), 255);
        assert_eq!(stencil_op(GL_REPLACE, 3, 7), 7);
    }
}
