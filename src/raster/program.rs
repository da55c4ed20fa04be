//! The fragment program of a triangle: the stages its state needs, chosen once at setup
//! (the [`Program`] key), each run over a span of up to a tile's width of pixels in
//! structure-of-arrays form, with no per-pixel branch on state.
//!
//! Stages, in order: barycentrics (only when a later stage reads them) → depth (only with
//! the depth test: writes happen only then) → 1/w (only when the w differ) → colour (flat:
//! a constant) → the attributes later stages read → texturing (one unit with a λ fixed
//! for the whole triangle; one 2D unit with a λ per fragment, its coordinates,
//! derivatives and λ a stage at a time over the span; or the general per-fragment path)
//! → colour sum and fog → the per-fragment operations (a plain depth-test-and-write loop,
//! monomorphised on the depth test, when nothing else runs; it takes a flat colour, or a
//! smooth one with equal w, straight as bytes).
//!
//! Every stage computes what the per-pixel formulas of `setup.rs` compute, in the same
//! order, so the image does not depend on which path drew it; `SOFTGL_QUALITY=fast`
//! alone changes values (1/w and λ per 8 pixels).

use super::quality::{FAST_SPAN, Quality};
use super::setup::{RowRuns, SAMPLE_POS_16, Triangle};
use super::{ATTR_COLOR, ATTR_FOG, ATTR_SECONDARY, ATTR_TEX0, DrawState, NATTR};
use crate::fragment::fog::FogStage;
use crate::fragment::texturing::TexCoord;
use crate::fragment::{BlendShortcut, compare, depth_value, from_unorm8, to_unorm8};
use crate::framebuffer::fbo::MSAA_SCALE as MSAA_K;
use crate::framebuffer::{TILE, TileMut};
use crate::gl::*;
use crate::state::MAX_TEXTURE_UNITS;
use crate::texture::{BaseFormat, Fast3dPick, FastPick, tex_env};

/// How a triangle's fragments get their texture colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TexStage {
    None,
    /// One unit, not GL_COMBINE and not swizzled, whose λ is the same at every fragment
    /// (no perspective and a constant q, or a filter that ignores λ): sample and apply
    /// directly.
    Single {
        lambda: f32,
    },
    /// One unit as for `Single` whose texture has fast-path levels (2D colour, REPEAT
    /// or CLAMP_TO_EDGE), with a λ at each fragment and no r coordinate: s/q, t/q, their
    /// derivatives and λ a stage at a time over the span, then the level pick and the
    /// sample (`Triangle::lod_texture`).
    PerFragment,
    /// Every unit through [`crate::fragment::texturing::Texturing`]; `lambdas` when
    /// they are constant over the triangle.
    General {
        lambdas: Option<[f32; MAX_TEXTURE_UNITS]>,
    },
}

/// The key of a triangle's fragment program.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Program {
    /// The depth test runs (the only case the window z is read).
    pub depth: bool,
    pub tex: TexStage,
    pub sum_fog: bool,
    /// Attribute slots after the colour that texturing, colour sum or fog read.
    pub attrs: (usize, usize),
    /// Only the depth test before a plain colour write.
    pub plain_ops: bool,
    /// No fragment operation but the depth test reads the fragment's colour (no alpha
    /// test, stencil, occlusion query or multisample operation): where no colour is
    /// written (no colour buffer drawn, or every channel masked) the fragment is its
    /// depth alone.
    pub depth_only_ops: bool,
    /// Every colour channel masked and no operation before the write reads the colour
    /// (no alpha test, no alpha-to-coverage): the colour, texture, colour sum and fog
    /// stages are skipped (a stencil-only pass such as a reflection mask).
    pub color_unused: bool,
    pub quality: Quality,
}

impl Program {
    /// The program for a set-up triangle under `state`. `constant_lod` says whether the
    /// screen-space derivatives of every coordinate are constant over the triangle;
    /// `tc` holds them (at any fragment) when they are. `no_r` says whether the first
    /// unit's r is 0 at every fragment with its derivatives, and q's derivatives are
    /// finite (then r adds nothing to ρ where the coordinates are finite).
    pub fn new(
        state: &DrawState,
        constant_lod: bool,
        tc: &[TexCoord; MAX_TEXTURE_UNITS],
        no_r: bool,
    ) -> Program {
        let color_unused = state.ops.color_mask == [false; 4]
            && state.ops.alpha_test.is_none()
            && state.multisample.as_ref().is_none_or(|m| !m.reads_color());
        let units = &state.texturing.units;
        let lambdas = constant_lod.then(|| state.texturing.lambdas(tc));
        let tex = match units.as_slice() {
            _ if color_unused => TexStage::None,
            [] => TexStage::None,
            [u] if u.env_mode != GL_COMBINE
                && u.swizzle.is_none()
                && (constant_lod || !u.sampler.lod_matters()) =>
            {
                TexStage::Single {
                    lambda: lambdas.map_or(0.0, |l| l[u.unit]),
                }
            }
            [u] if u.env_mode != GL_COMBINE
                && u.swizzle.is_none()
                && lambdas.is_none()
                && no_r
                && u.sampler.has_fast_levels()
                && simple_env(u.env_mode, u.sampler.env_base()).is_some()
                && state.sum_fog.as_ref().is_none_or(|sf| !sf.color_sum) =>
            {
                TexStage::PerFragment
            }
            _ => TexStage::General { lambdas },
        };
        // The slots after the colour that later stages read: the secondary colour
        // and fog coordinate for colour sum and fog, s, t, r, q of the units in use.
        let coord_units = if color_unused {
            0
        } else {
            state.texturing.coord_units()
        };
        let sum_fog = state.sum_fog.as_ref().filter(|_| !color_unused);
        let lo = match (sum_fog, units.first()) {
            (Some(sf), _) if sf.color_sum => ATTR_SECONDARY,
            (Some(_), _) => ATTR_FOG,
            (None, Some(u)) => ATTR_TEX0 + 4 * u.unit,
            (None, None) => 0,
        };
        let hi = if coord_units > 0 {
            ATTR_TEX0 + 4 * coord_units
        } else if sum_fog.is_some() {
            ATTR_FOG + 1
        } else {
            0
        };
        Program {
            depth: state.ops.depth_func.is_some(),
            tex,
            sum_fog: sum_fog.is_some(),
            attrs: (lo, hi),
            plain_ops: state.ops.is_plain(),
            depth_only_ops: state.ops.alpha_test.is_none()
                && state.ops.stencil.is_none()
                && state.ops.samples_passed.is_none()
                && state.multisample.is_none(),
            color_unused,
            quality: state.quality,
        }
    }
}

/// Runs `$run(test)` with the depth test `$func` as a closure `(z, stored) -> pass`:
/// the common LESS, LEQUAL, GEQUAL and GREATER as plain comparisons the span loops inline, the others
/// through [`compare`].
macro_rules! with_depth_test {
    ($func:expr, |$t:ident| $run:expr) => {
        match $func {
            GL_LESS => {
                let $t = |z: u32, d: u32| z < d;
                $run
            }
            GL_LEQUAL => {
                let $t = |z: u32, d: u32| z <= d;
                $run
            }
            // Reversed depth (MuJoCo, and programs clearing depth to 0).
            GL_GEQUAL => {
                let $t = |z: u32, d: u32| z >= d;
                $run
            }
            GL_GREATER => {
                let $t = |z: u32, d: u32| z > d;
                $run
            }
            func => {
                let $t = move |z: u32, d: u32| compare(func, z, d);
                $run
            }
        }
    };
}

impl Triangle {
    /// Whether this triangle only tests and writes depth in `tile` (the shadow-map
    /// pattern: no colour written, no stencil, alpha test or query) with single-sample
    /// pixels: the rasterizer then hands each covered run to [`Triangle::depth_run`]
    /// as it finds it, without gathering rows for the span stages.
    pub(super) fn depth_only(&self, tile: &TileMut<'_>, state: &DrawState) -> bool {
        self.writes_depth_only(tile, state) && state.pixel_grid == 1
    }

    /// Whether a fragment of this triangle does nothing but the depth test and write
    /// in `tile`: no colour written (none there, or every channel masked), and the
    /// program has no stencil, alpha test, multisample operation or query.
    fn writes_depth_only(&self, tile: &TileMut<'_>, state: &DrawState) -> bool {
        self.program.depth_only_ops && (tile.color.is_empty() || state.ops.color_mask == [false; 4])
    }

    /// The depth test and write of pixels `xa..xa + n` of row `y` (inside `tile`) of
    /// a [`Triangle::depth_only`] triangle, with the depth of the same plane (polygon
    /// offset included) as the full program's, the same bits.
    pub(super) fn depth_run(
        &self,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        y: i32,
        xa: i32,
        n: usize,
    ) {
        let n = n.min(TILE);
        // No depth test: the depth buffer is not written (spec 4.1.6); without a depth
        // write nothing changes.
        let Some(func) = state.ops.depth_func.filter(|_| state.ops.depth_write) else {
            return;
        };
        let o = tile.offset(xa, y);
        let row = self.depth_row(y, func, state.depth_max);
        #[cfg(target_arch = "x86_64")]
        if n < 8 {
            // A short run (a triangle's edge) as a window of eight whose other depths
            // are stored back unchanged: this thread's band holds them.
            if let Some(window) = tile.depth.get_mut(o..o + 8) {
                let window: &mut [u32; 8] = window.try_into().expect("eight");
                crate::simd::dispatch(
                    (&row, xa, window, n),
                    |(row, xa, window, n)| row.run_scalar(xa, &mut window[..n]),
                    super::depth8::depth_short,
                );
                return;
            }
        }
        let Some(depth) = tile.depth.get_mut(o..o + n) else {
            return;
        };
        #[cfg(target_arch = "x86_64")]
        crate::simd::dispatch(
            (&row, xa, depth),
            |(row, xa, depth)| row.run_scalar(xa, depth),
            super::depth8::depth_row,
        );
        #[cfg(not(target_arch = "x86_64"))]
        row.run_scalar(xa, depth);
    }

    /// The plane of row `y` for [`DepthRow`]'s arithmetic: the span front's y term.
    #[inline(always)]
    pub(super) fn depth_row(&self, y: i32, func: GLenum, max: u32) -> DepthRow {
        let dl = &self.dl;
        let dy = y as f64 + 0.5 - self.origin[1];
        DepthRow {
            dl: [dl[0][0], dl[1][0]],
            r: [dl[0][1] * dy, dl[1][1] * dy],
            ox: self.origin[0],
            z: self.z,
            max,
            func,
        }
    }

    /// [`Triangle::depth_run`] of every covered row of `r` (a part of `tile`), each
    /// row's run from `runs`: one kernel call for the whole triangle. A shadow map's
    /// triangles cross hundreds of tile rows, a few dozen pixels each, and a call, a
    /// dispatch and the constants in registers a row cost as much as the row's depths.
    pub(super) fn depth_rows(
        &self,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        r: [i32; 4],
        runs: &mut RowRuns,
    ) {
        let Some(func) = state.ops.depth_func.filter(|_| state.ops.depth_write) else {
            // Nothing is written (see depth_run); the runs need not be walked.
            return;
        };
        let rows = DepthRows {
            tri: self,
            func,
            max: state.depth_max,
            rect: r,
        };
        #[cfg(target_arch = "x86_64")]
        crate::simd::dispatch(
            (&rows, tile, runs),
            |(rows, tile, runs)| rows.run_scalar(tile, runs),
            super::depth8::depth_rows,
        );
        #[cfg(not(target_arch = "x86_64"))]
        rows.run_scalar(tile, runs);
    }

    /// A depth-only span of whole pixels of a multisample framebuffer (MULTISAMPLE
    /// off; `depth_run` has single-sample pixels): the span front of `shade_rows_in`,
    /// so the depths are the same bits, then the test.
    #[inline(always)]
    fn depth_span(
        &self,
        f: &mut Frags,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        y: i32,
        xa: i32,
        n: usize,
    ) {
        if state.pixel_grid == 1 {
            return self.depth_run(tile, state, y, xa, n);
        }
        let n = n.min(TILE);
        let Some(func) = state.ops.depth_func.filter(|_| state.ops.depth_write) else {
            return;
        };
        let o = tile.offset(xa, y);
        let Some(depth) = tile.depth.get_mut(o..o + n) else {
            return;
        };
        self.front(f, state, y, xa, 0, n, true, true);
        let zs = &f.z;
        with_depth_test!(func, |t| {
            for (d, &z) in depth.iter_mut().zip(&zs[..n]) {
                let pass = t(z, *d);
                *d = if pass { z } else { *d };
            }
        })
    }
}

/// One row of a depth-only span with single-sample pixels: the barycentrics' x
/// derivatives `dl` and row terms `r` (λ = dl·dx + r, dx from the pixel centre to the
/// triangle's `origin` x `ox`, as `Triangle::front` computes them), the window-z plane
/// `z` and the depth buffer's largest value, and the depth function (writes enabled).
#[derive(Clone, Copy, Debug)]
pub(super) struct DepthRow {
    pub dl: [f64; 2],
    pub r: [f64; 2],
    pub ox: f64,
    pub z: [f32; 3],
    pub max: u32,
    pub func: GLenum,
}

impl DepthRow {
    /// The depth test and write of pixels xa, xa + 1, … into `depth`, with the span
    /// front's arithmetic (the bits the colour path's depth has).
    pub(super) fn run_scalar(&self, xa: i32, depth: &mut [u32]) {
        let (z, max) = (self.z, self.max);
        with_depth_test!(self.func, |t| {
            for (i, d) in depth.iter_mut().enumerate() {
                let dx = (xa + i as i32) as f64 + 0.5 - self.ox;
                let l1 = (self.dl[0] * dx + self.r[0]) as f32;
                let l2 = (self.dl[1] * dx + self.r[1]) as f32;
                let v = depth_value(z[0] + l1 * z[1] + l2 * z[2], max);
                *d = if t(v, *d) { v } else { *d };
            }
        })
    }
}

/// A depth-only triangle's rows inside a tile, for [`Triangle::depth_rows`].
pub(super) struct DepthRows<'t> {
    pub tri: &'t Triangle,
    pub func: GLenum,
    pub max: u32,
    /// The triangle's bounding box inside the tile: rows rect[1]..rect[3], each run
    /// counted from column rect[0].
    pub rect: [i32; 4],
}

impl DepthRows<'_> {
    /// Each row's covered run, in order, to `depth`: the row's plane, the run's first
    /// column xa, the tile, the run's offset o in the tile's depths and its length
    /// n > 0 (at most a tile's width).
    #[inline(always)]
    pub(super) fn each(
        &self,
        tile: &mut TileMut<'_>,
        runs: &mut RowRuns,
        mut depth: impl FnMut(&DepthRow, i32, &mut TileMut<'_>, usize, usize),
    ) {
        let [x0, y0, _, y1] = self.rect;
        for y in y0..y1 {
            let (lo, hi) = runs.next();
            let (xa, xb) = (x0 + lo as i32, x0 + hi as i32);
            if xa < xb {
                let row = self.tri.depth_row(y, self.func, self.max);
                let o = tile.offset(xa, y);
                depth(&row, xa, tile, o, ((xb - xa) as usize).min(TILE));
            }
        }
    }

    /// Without SIMD: [`DepthRow::run_scalar`] of each run.
    pub(super) fn run_scalar(&self, tile: &mut TileMut<'_>, runs: &mut RowRuns) {
        self.each(tile, runs, |row, xa, tile, o, n| {
            if let Some(depth) = tile.depth.get_mut(o..o + n) {
                row.run_scalar(xa, depth);
            }
        });
    }
}

impl Triangle {
    /// The span front: the barycentrics λ1, λ2 of pixels `xa..xa + n` of row `y` from
    /// the float vertex positions (the row's y term once) into `f.l1`, `f.l2` from
    /// index `at` on when `bary`, and their window z into `f.z` when `depth` (which
    /// needs `bary`). Both stages run over whole vectors, the last padded past n (the
    /// arrays hold a tile's row; nothing reads past n, and a following row of a batch
    /// overwrites the padding): no scalar tail.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn front(
        &self,
        f: &mut Frags,
        state: &DrawState,
        y: i32,
        xa: i32,
        at: usize,
        n: usize,
        bary: bool,
        depth: bool,
    ) {
        let dl = &self.dl;
        let g = state.pixel_grid;
        // The sample's centre; with whole pixels (MULTISAMPLE off on a multisample
        // framebuffer) its pixel's, so every sample of a pixel shades alike.
        let centre = |v: i32| (v.div_euclid(g) * g) as f64 + 0.5 * g as f64;
        let dy = if g == 1 { y as f64 + 0.5 } else { centre(y) } - self.origin[1];
        let (r1, r2) = (dl[0][1] * dy, dl[1][1] * dy);
        let at = at.min(TILE);
        let m = n.next_multiple_of(8).min(TILE - at);
        if !bary {
            return;
        }
        let (l1, l2) = (&mut f.l1[at..at + m], &mut f.l2[at..at + m]);
        let bary_at = |dx: f64| ((dl[0][0] * dx + r1) as f32, (dl[1][0] * dx + r2) as f32);
        if g == 1 {
            for (i, (l1, l2)) in l1.iter_mut().zip(l2.iter_mut()).enumerate() {
                let dx = (xa + i as i32) as f64 + 0.5 - self.origin[0];
                (*l1, *l2) = bary_at(dx);
            }
        } else {
            for (i, (l1, l2)) in l1.iter_mut().zip(l2.iter_mut()).enumerate() {
                let dx = centre(xa + i as i32) - self.origin[0];
                (*l1, *l2) = bary_at(dx);
            }
        }
        if depth {
            let (z, max) = (&self.z, state.depth_max);
            let zs = f.z[at..at + m].iter_mut();
            for ((d, &l1), &l2) in zs.zip(&f.l1[at..at + m]).zip(&f.l2[at..at + m]) {
                *d = depth_value(z[0] + l1 * z[1] + l2 * z[2], max);
            }
        }
    }
}

/// One span's fragments, structure of arrays, and the texturing stages' scratch (one
/// per rasterizer thread: zeroing fresh arrays for each span cost as much as a stage).
struct Frags {
    l1: [f32; TILE],
    l2: [f32; TILE],
    inv: [f32; TILE],
    z: [u32; TILE],
    color: [[f32; 4]; TILE],
    /// Texture coordinates s/q, t/q of the fused and per-fragment-λ paths.
    s: [f32; TILE],
    t: [f32; TILE],
    /// ρ² then λ of the per-fragment-λ path.
    rho2: [f32; TILE],
    lambda: [f32; TILE],
    texel: [[f32; 4]; TILE],
}

impl Frags {
    const NEW: Frags = Frags {
        l1: [0.0; TILE],
        l2: [0.0; TILE],
        inv: [1.0; TILE],
        z: [0; TILE],
        color: [[0.0; 4]; TILE],
        s: [0.0; TILE],
        t: [0.0; TILE],
        rho2: [0.0; TILE],
        lambda: [0.0; TILE],
        texel: [[0.0; 4]; TILE],
    };
}

/// A covered run of a row: pixels `xa..xb` of row `y`.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Row {
    pub y: i32,
    pub xa: i32,
    pub xb: i32,
}

/// Bit j of the mask of storage row `sy` (0 or 1) of pixels with sample masks `m`:
/// sample j mod 2 of that row of pixel j / 2.
#[inline(always)]
fn row_mask(m: &[u8], sy: usize) -> u64 {
    let mut keep = 0u64;
    for (i, &b) in m.iter().enumerate() {
        keep |= (((b >> (2 * sy)) & 3) as u64) << (2 * i);
    }
    keep
}

/// A row of pixels of a multisample framebuffer for `shade_pixels`: pixels
/// `xa..xa + n` of pixel row `py`, their sample masks at `at..at + n` of the batch's.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct PixelRow {
    pub py: i32,
    pub xa: i32,
    pub at: usize,
    pub n: usize,
}

impl Row {
    fn len(&self) -> usize {
        (self.xb - self.xa).max(0) as usize
    }
}

impl Triangle {
    /// Shade the runs `rows` (all covered, inside `tile`, at most TILE pixels in all):
    /// a small triangle's rows go through the stages together, as one span of
    /// fragments, since only the span front (positions) and the fragment operations
    /// (the buffer's rows) know where a fragment is.
    pub(super) fn shade_rows(&self, tile: &mut TileMut<'_>, state: &DrawState, rows: &[Row]) {
        // One span buffer per thread: small triangles have spans of a few pixels, and
        // zeroing a fresh 2 KiB `Frags` for each cost more than shading them.
        thread_local! {
            static FRAGS: std::cell::RefCell<Frags> = const {
                std::cell::RefCell::new(Frags::NEW)
            };
        }
        FRAGS.with_borrow_mut(|f| {
            let args = (self, f, tile, state, rows);
            crate::simd::dispatch(args, shade_span_body, shade_span_avx2)
        });
    }

    /// Shade pixels `xa..xb` of row `y` (all covered, inside `tile`, at most TILE).
    pub(super) fn shade_span(
        &self,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        y: i32,
        xa: i32,
        xb: i32,
    ) {
        self.shade_rows(tile, state, &[Row { y, xa, xb }]);
    }

    /// Whether the rows of this triangle may be shaded several at a time
    /// ([`Triangle::shade_rows`]): not with `SOFTGL_QUALITY=fast`, whose 1/w is
    /// interpolated along a row.
    pub(super) fn rows_batch(&self) -> bool {
        self.program.quality != Quality::Fast
    }

    /// [`Triangle::shade_rows`] in the buffer `f`, whose first entries hold an earlier
    /// span's values: every stage writes what it reads, and the stages that do not run
    /// leave 1/w at 1 and z at 0 as their defaults. The rows' fragments lie one after
    /// another in `f`.
    #[inline(always)]
    fn shade_rows_in(
        &self,
        f: &mut Frags,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        rows: &[Row],
    ) {
        let p = &self.program;
        if self.writes_depth_only(tile, state) {
            for r in rows {
                self.depth_span(f, tile, state, r.y, r.xa, r.len());
            }
            return;
        }
        debug_assert!(rows.len() == 1 || p.quality != Quality::Fast);
        let total: usize = rows.iter().map(Row::len).sum();
        debug_assert!(total <= TILE);
        // Known to the compiler too: the stage loops over 0..n index TILE-sized arrays,
        // and a bound it cannot prove keeps a check in each iteration (no vectors).
        let n = total.min(TILE);
        if self.w.is_none() {
            f.inv[..n].fill(1.0);
        }
        if !p.depth {
            f.z[..n].fill(0);
        }
        // A flat colour straight to a plain colour write: converted once for the span.
        let color2 = !tile.color2.is_empty();
        let stencil = state.ops.stencil.is_some() && !tile.stencil.is_empty();
        let plain = p.plain_ops && !color2 && !stencil && state.multisample.is_none();
        let flat8 = match self.flat {
            Some(c) if plain && p.attrs.0 >= p.attrs.1 => Some(c.map(to_unorm8)),
            _ => None,
        };
        // A smooth colour (every w equal) straight to a plain write: bytes channel by
        // channel (`smooth_bytes`).
        let smooth8 = plain && self.flat.is_none() && self.w.is_none() && p.attrs.0 >= p.attrs.1;
        // Barycentrics λ1, λ2 unless nothing reads them (a flat colour, no depth test,
        // no 1/w, no slot), and z where the depth test runs.
        let shaded = !p.color_unused && (self.w.is_some() || self.flat.is_none());
        let bary = p.depth || shaded || p.attrs.0 < p.attrs.1;
        let mut at = 0;
        for r in rows {
            let len = r.len().min(TILE - at);
            self.front(f, state, r.y, r.xa, at, len, bary, p.depth);
            at += len;
        }
        self.interpolate(state, f, n, smooth8 || flat8.is_some());
        let ops = &state.ops;
        // The plain write's bytes, converted for all the rows at once.
        let bytes = (plain && flat8.is_none()).then(|| {
            if smooth8 {
                let (a0, d1, d2) = self.color_planes();
                smooth_bytes(a0, d1, d2, &f.l1[..n], &f.l2[..n])
            } else {
                unorm8_span(&f.color[..n])
            }
        });
        // The fragment operations, row by row.
        let mut at = 0;
        for r in rows {
            let len = r.len().min(TILE - at);
            let (s, e) = (at, at + len);
            at = e;
            let o = tile.offset(r.xa, r.y);
            if let Some(ms) = &state.multisample {
                // The multisample fragment operations (spec 4.1.3), a stage of their own.
                let keep = ms.span(r.xa, r.y, &mut f.color[s..e]);
                for i in (0..len).filter(|i| (keep >> i) & 1 != 0) {
                    ops.process(tile, o + i, f.z[s + i], f.color[s + i]);
                }
                continue;
            }
            let src = match (plain, flat8, &bytes) {
                (false, ..) => None,
                (true, Some(c), _) => Some(Bytes::Flat(c)),
                (true, None, Some(b)) => Some(Bytes::Span(&b[s..e])),
                // Never: a plain write without a flat colour has its bytes.
                (true, None, None) => continue,
            };
            let blend = span_blend(ops).filter(|_| !color2 && !stencil);
            run_ops(tile, ops, o, &f.z[s..e], &f.color[s..e], src, blend);
        }
    }

    /// Multisampling: for each of `rows`, pixels `xa..xa + n` of pixel row `py` (of a 4-sample
    /// framebuffer, 2 × 2 samples a pixel in storage), bit s of `masks[at + i]`
    /// set where the primitive covers sample s (`SAMPLE_POS_16`) of pixel xa + i. Colour,
    /// texturing and fog are computed once a pixel, at its centre (as llvmpipe shades
    /// without per-sample shading); the multisample fragment operations narrow each
    /// pixel's mask; then each row of samples goes through the per-fragment
    /// operations, a run of covered samples at a time, with the depth interpolated at
    /// each sample's position and the stencil of each sample.
    /// The rows of a small triangle are shaded together (as `shade_rows` does), their
    /// operations row by row.
    pub(super) fn shade_pixels(
        &self,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        rows: &[PixelRow],
        masks: &[u8],
    ) {
        thread_local! {
            static MS_FRAGS: std::cell::RefCell<(Frags, Frags)> = const {
                std::cell::RefCell::new((Frags::NEW, Frags::NEW))
            };
        }
        MS_FRAGS.with_borrow_mut(|(f, g)| {
            let args = (self, f, g, tile, state, (rows, masks));
            crate::simd::dispatch(args, shade_pixels_body, shade_pixels_avx2)
        });
    }

    /// The depth of each sample of storage row `sy` (0 or 1) of the pixels
    /// xa..xa + n/2 into `g.z[..n]`, n samples, two a pixel; with the arithmetic of
    /// `shade_span_in` at the sample's position. A sample column at a time, each
    /// depth stored in its place among the row's interleaved samples.
    #[inline(always)]
    fn sample_depths(
        &self,
        state: &DrawState,
        g: &mut Frags,
        py: i32,
        sy: usize,
        xa: i32,
        n: usize,
    ) {
        let dl = &self.dl;
        let k = MSAA_K as f64;
        let (z, max) = (&self.z, state.depth_max);
        let np = (n / 2).min(TILE / 2);
        for sx in 0..2 {
            let pos = SAMPLE_POS_16[sx + 2 * sy];
            let dy = (py as f64 * k + pos[1] as f64 * k / 16.0) - self.origin[1];
            let (r1, r2) = (dl[0][1] * dy, dl[1][1] * dy);
            let ox = pos[0] as f64 * k / 16.0 - self.origin[0];
            let (l1, l2) = (&mut g.l1[..np], &mut g.l2[..np]);
            for (i, (l1, l2)) in l1.iter_mut().zip(l2.iter_mut()).enumerate() {
                let dx = (xa + i as i32) as f64 * k + ox;
                *l1 = (dl[0][0] * dx + r1) as f32;
                *l2 = (dl[1][0] * dx + r2) as f32;
            }
            let zf = |i: usize| z[0] + g.l1[i] * z[1] + g.l2[i] * z[2];
            // Interleaved: sample sx of pixel i is fragment 2i + sx.
            for (i, pair) in g.z[..2 * np].chunks_exact_mut(2).enumerate() {
                pair[sx] = depth_value(zf(i), max);
            }
        }
    }

    #[inline(always)]
    fn shade_pixels_in(
        &self,
        f: &mut Frags,
        g: &mut Frags,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        rows: &[PixelRow],
        masks: &[u8],
    ) {
        let p = &self.program;
        if self.writes_depth_only(tile, state) {
            for r in rows {
                self.pixel_row_depth(g, tile, state, r, &masks[r.at..r.at + r.n]);
            }
            return;
        }
        let total = rows.iter().map(|r| r.n).sum::<usize>();
        debug_assert!(total <= TILE);
        let total = total.min(TILE);
        // Once a pixel, at its centre: barycentrics, 1/w, colour, texturing, fog, for
        // all the rows at once.
        if self.w.is_none() {
            f.inv[..total].fill(1.0);
        }
        let shaded = !p.color_unused && (self.w.is_some() || self.flat.is_none());
        let bary = shaded || p.attrs.0 < p.attrs.1;
        if bary {
            let dl = &self.dl;
            let k = MSAA_K as f64;
            for r in rows {
                let dy = (r.py as f64 + 0.5) * k - self.origin[1];
                let (r1, r2) = (dl[0][1] * dy, dl[1][1] * dy);
                let end = (r.at + r.n).min(TILE);
                let (l1, l2) = (&mut f.l1[r.at..end], &mut f.l2[r.at..end]);
                for (i, (l1, l2)) in l1.iter_mut().zip(l2.iter_mut()).enumerate() {
                    let dx = (r.xa + i as i32) as f64 * k + 0.5 * k - self.origin[0];
                    *l1 = (dl[0][0] * dx + r1) as f32;
                    *l2 = (dl[1][0] * dx + r2) as f32;
                }
            }
        }
        self.interpolate(state, f, total, false);
        for r in rows {
            let end = (r.at + r.n).min(TILE);
            let colors = &mut f.color[r.at..end];
            self.pixel_row_ops(g, tile, state, r, &masks[r.at..r.at + r.n], colors);
        }
    }

    /// A depth-only row of `shade_pixels` (spec 4.1.6: no depth test, no depth write).
    #[inline(always)]
    fn pixel_row_depth(
        &self,
        g: &mut Frags,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        r: &PixelRow,
        masks: &[u8],
    ) {
        let ops = &state.ops;
        let (py, xa, n) = (r.py, r.xa, masks.len());
        debug_assert!(2 * n <= TILE);
        let ns = 2 * n;
        // Depth alone (spec 4.1.6: no depth test, no depth write).
        let Some(func) = ops.depth_func else {
            return;
        };
        for sy in 0..2 {
            let keep = row_mask(masks, sy);
            if keep == 0 {
                continue;
            }
            self.sample_depths(state, g, py, sy, xa, ns);
            let o = tile.offset(xa * MSAA_K, py * MSAA_K + sy as i32);
            let Some(depth) = tile.depth.get_mut(o..o + ns) else {
                return;
            };
            let write = ops.depth_write;
            with_depth_test!(func, |t| {
                for (j, (d, &z)) in depth.iter_mut().zip(&g.z[..ns]).enumerate() {
                    let pass = t(z, *d) && (keep >> j) & 1 != 0;
                    *d = if pass && write { z } else { *d };
                }
            })
        }
    }

    /// The rest of a row of `shade_pixels` once its pixels' colours are in `colors`:
    /// the multisample and alpha tests per pixel, then each row of samples through the
    /// per-fragment operations.
    #[inline(always)]
    fn pixel_row_ops(
        &self,
        g: &mut Frags,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        r: &PixelRow,
        masks: &[u8],
        colors: &mut [[f32; 4]],
    ) {
        let p = &self.program;
        let ops = &state.ops;
        let (py, xa, n) = (r.py, r.xa, masks.len().min(colors.len()));
        debug_assert!(2 * n <= TILE);
        let ns = 2 * n;
        let mut kept = [0u8; TILE / 2];
        kept[..n].copy_from_slice(&masks[..n]);
        if let Some(ms) = &state.multisample {
            for (m, c) in kept[..n].iter_mut().zip(&mut colors[..n]) {
                *m &= ms.pixel_mask(c) as u8;
            }
        }
        // The alpha test (after the multisample operations, spec 4.1.3–4.1.4) has one
        // colour a pixel: a pixel it rejects has no sample left to process.
        if ops.alpha_test.is_some() {
            for (m, c) in kept[..n].iter_mut().zip(&colors[..n]) {
                if !ops.alpha_passes(c) {
                    *m = 0;
                }
            }
        }
        let color2 = !tile.color2.is_empty();
        let stencil = ops.stencil.is_some() && !tile.stencil.is_empty();
        let plain = p.plain_ops && !color2 && !stencil;
        let over = !plain && !color2 && !stencil && is_over_only(ops) && !tile.color.is_empty();
        let over = over.then_some(BlendShortcut::Over);
        // The samples' colours: each pixel's, twice (both samples of a storage row).
        let flat8 = match self.flat {
            Some(c) if plain && p.attrs.0 >= p.attrs.1 => Some(c.map(to_unorm8)),
            _ => None,
        };
        let bytes_of_samples;
        let mut bytes: &[[u8; 4]] = &[];
        if plain && flat8.is_none() {
            let px = unorm8_span(&colors[..n]);
            bytes_of_samples = std::array::from_fn::<_, TILE, _>(|j| px[j / 2]);
            bytes = &bytes_of_samples;
        } else if !plain {
            for j in 0..ns {
                g.color[j] = colors[j / 2];
            }
        }
        if !p.depth {
            g.z[..ns].fill(0);
        }
        for sy in 0..2 {
            let mut keep = row_mask(&kept[..n], sy);
            if keep == 0 {
                continue;
            }
            if p.depth {
                self.sample_depths(state, g, py, sy, xa, ns);
            }
            let o = tile.offset(xa * MSAA_K, py * MSAA_K + sy as i32);
            // Runs of covered samples.
            while keep != 0 {
                let a = keep.trailing_zeros() as usize;
                let len = (!(keep >> a)).trailing_zeros() as usize;
                let ones = if len >= 64 {
                    u64::MAX
                } else {
                    (1u64 << len) - 1
                };
                keep &= !(ones << a);
                let src = match flat8 {
                    _ if !plain => None,
                    Some(c) => Some(Bytes::Flat(c)),
                    None => Some(Bytes::Span(&bytes[a..a + len])),
                };
                let (z, c) = (&g.z[a..a + len], &g.color[a..a + len]);
                run_ops(tile, ops, o + a, z, c, src, over);
            }
        }
    }

    /// The stages between the barycentrics and the fragment operations, over the first
    /// `n` fragments of `f` (whose l1, l2 are set): 1/w, the colour (unless
    /// `skip_color`: the plain write converts it itself), texturing, colour sum and fog.
    #[inline(always)]
    fn interpolate(&self, state: &DrawState, f: &mut Frags, n: usize, skip_color: bool) {
        let p = &self.program;
        if let (Some(w), false) = (self.w, p.color_unused) {
            let exact = |i: usize| 1.0 / (w[0] + f.l1[i] * w[1] + f.l2[i] * w[2]);
            if p.quality == Quality::Fast && n > 2 {
                // 1/w exact every FAST_SPAN pixels and at the end, linear between.
                let mut j0 = 0;
                while j0 < n - 1 {
                    let j1 = (j0 + FAST_SPAN).min(n - 1);
                    let (a, b) = (exact(j0), exact(j1));
                    let step = (b - a) / (j1 - j0) as f32;
                    for i in j0..j1 {
                        f.inv[i] = a + step * (i - j0) as f32;
                    }
                    j0 = j1;
                }
                f.inv[n - 1] = exact(n - 1);
            } else {
                for i in 0..n {
                    f.inv[i] = exact(i);
                }
            }
        }
        match self.flat {
            _ if skip_color || p.color_unused => {}
            Some(c) => f.color[..n].fill(c),
            None => {
                let (a0, d1, d2) = self.color_planes();
                let at = |i: usize| color_at(a0, d1, d2, f.l1[i], f.l2[i]);
                if self.w.is_some() {
                    for i in 0..n {
                        let inv = f.inv[i];
                        f.color[i] = at(i).map(|v| v * inv);
                    }
                } else if is_constant_plane(a0, d1, d2, &f.l1[..n], &f.l2[..n]) {
                    // One colour at every vertex under SMOOTH (glColor once a quad).
                    f.color[..n].fill(a0);
                } else {
                    // 1/w is 1: the product would be the value itself.
                    for i in 0..n {
                        f.color[i] = at(i);
                    }
                }
            }
        }
        if p.attrs.0 < p.attrs.1 {
            self.texture_and_fog(state, f, n);
        }
    }

    /// The colour's a0, d1, d2.
    fn color_planes(&self) -> ([f32; 4], [f32; 4], [f32; 4]) {
        let c = ATTR_COLOR..ATTR_COLOR + 4;
        let a0: [f32; 4] = self.a0[c.clone()].try_into().unwrap_or_default();
        let d1: [f32; 4] = self.d1[c.clone()].try_into().unwrap_or_default();
        let d2: [f32; 4] = self.d2[c].try_into().unwrap_or_default();
        (a0, d1, d2)
    }

    /// Interpolate the slots texturing, colour sum and fog read, and run those stages:
    /// texturing by the fused single-texture paths where the program chose one, else
    /// as the span stages of `units.rs`; then colour sum and fog.
    fn texture_and_fog(&self, state: &DrawState, f: &mut Frags, n: usize) {
        let p = &self.program;
        let lo = p.attrs.0;
        let general = |f: &mut Frags, lambdas| {
            let (l1, l2) = (&f.l1[..n], &f.l2[..n]);
            super::units::texture_span(self, state, l1, l2, &mut f.color[..n], lambdas)
        };
        match p.tex {
            TexStage::None => {}
            TexStage::PerFragment if self.lod_texture(state, f, n) => {}
            TexStage::PerFragment => general(f, None),
            TexStage::Single { lambda } if self.fused_texture(state, f, n, lambda) => {}
            TexStage::Single { lambda } => {
                let mut l = [0.0; MAX_TEXTURE_UNITS];
                if let Some(u) = state.texturing.units.first() {
                    l[u.unit] = lambda;
                }
                general(f, Some(l))
            }
            TexStage::General { lambdas } => general(f, lambdas),
        }
        let Some(sf) = &state.sum_fog else {
            return;
        };
        match &sf.fog {
            // Fog alone, a stage at a time.
            Some(fog) if !sf.color_sum => self.fog_span(fog, f, n),
            _ => {
                // Colour sum (and fog) from the slots before the texture coordinates.
                let mut a = [0.0f32; NATTR];
                for i in 0..n {
                    let (l1, l2) = (f.l1[i], f.l2[i]);
                    for (k, ak) in a.iter_mut().enumerate().take(ATTR_TEX0).skip(lo) {
                        *ak = self.a0[k] + l1 * self.d1[k] + l2 * self.d2[k];
                    }
                    f.color[i] = sf.apply(f.color[i], &a, f.inv[i]);
                }
            }
        }
    }
}

/// The colour at barycentrics (l1, l2) of the plane through a0, a0 + d1, a0 + d2.
#[inline(always)]
fn color_at(a0: [f32; 4], d1: [f32; 4], d2: [f32; 4], l1: f32, l2: f32) -> [f32; 4] {
    std::array::from_fn(|k| a0[k] + l1 * d1[k] + l2 * d2[k])
}

/// Whether [`color_at`] is `a0` at every (l1[i], l2[i]): the plane has no slope, a0 is
/// finite and not −0, and every barycentric finite. Then λ1·d1 and λ2·d2 are zeros,
/// and adding a zero to a non-zero value, or to +0, leaves it (only −0 + +0 is +0).
#[inline(always)]
fn is_constant_plane(a0: [f32; 4], d1: [f32; 4], d2: [f32; 4], l1: &[f32], l2: &[f32]) -> bool {
    d1 == [0.0; 4]
        && d2 == [0.0; 4]
        && a0
            .iter()
            .all(|v| v.is_finite() && v.to_bits() != (-0.0f32).to_bits())
        && l1
            .iter()
            .zip(l2)
            .fold(true, |ok, (a, b)| ok & a.is_finite() & b.is_finite())
}

/// [`color_at`] and `to_unorm8` of a span with no 1/w, a channel at a time over the
/// span (4 fragments an operation), the bytes assembled into words by shifts of whole
/// vectors.
#[inline(always)]
fn smooth_bytes(
    a0: [f32; 4],
    d1: [f32; 4],
    d2: [f32; 4],
    l1: &[f32],
    l2: &[f32],
) -> [[u8; 4]; TILE] {
    let mut word = [0u32; TILE];
    for k in 0..4 {
        let (a0, d1, d2) = (a0[k], d1[k], d2[k]);
        for (w, (&l1, &l2)) in word.iter_mut().zip(l1.iter().zip(l2)) {
            *w |= (to_unorm8(a0 + l1 * d1 + l2 * d2) as u32) << (8 * k);
        }
    }
    word.map(u32::to_le_bytes)
}

impl Triangle {
    /// Fog alone (no texturing, no colour sum), a stage at a time over the span: the
    /// coordinate, the factor, the blend, with the values `ColorSumFog::apply` gives.
    fn fog_span(&self, fog: &FogStage, f: &mut Frags, n: usize) {
        let (a0, d1, d2) = (self.a0[ATTR_FOG], self.d1[ATTR_FOG], self.d2[ATTR_FOG]);
        let mut factor = [0.0f32; TILE];
        let bary = f.l1[..n].iter().zip(&f.l2[..n]).zip(&f.inv[..n]);
        for (c, ((&l1, &l2), &inv)) in factor[..n].iter_mut().zip(bary) {
            *c = (a0 + l1 * d1 + l2 * d2) * inv;
        }
        if fog.mode == GL_LINEAR {
            // FogStage::factor's LINEAR arm, the mode outside the loop so it vectorizes.
            let (end, scale) = (fog.end, fog.scale);
            for c in &mut factor[..n] {
                let k = (end - *c) * scale;
                *c = if k.is_nan() { 0.0 } else { k.clamp(0.0, 1.0) };
            }
        } else {
            factor[..n].iter_mut().for_each(|c| *c = fog.factor(*c));
        }
        let fc = fog.color;
        for (c, &k) in f.color[..n].iter_mut().zip(&factor[..n]) {
            for ch in 0..3 {
                c[ch] = k * c[ch] + (1.0 - k) * fc[ch];
            }
        }
    }

    /// The common single texture (2D, RGBA or RGB texels, NEAREST or LINEAR, REPEAT or
    /// CLAMP_TO_EDGE, REPLACE or MODULATE) at the triangle's constant λ: the levels and
    /// filter chosen once, then a loop with filter, wrap and function as constants.
    /// False (nothing done) for any other case. Same values as `Sampler::sample` and
    /// `tex_env`, in the same order.
    fn fused_texture(&self, state: &DrawState, f: &mut Frags, n: usize, lambda: f32) -> bool {
        let u = &state.texturing.units[0];
        if let Some(pick) = u.sampler.fast3d_pick(lambda) {
            fused_3d(self, u, &pick, f, n);
            return true;
        }
        let Some((modulate, alpha)) = simple_env(u.env_mode, u.sampler.env_base()) else {
            return false;
        };
        let Some(pick) = u.sampler.fast_pick(lambda) else {
            return false;
        };
        let b = ATTR_TEX0 + 4 * u.unit;
        let run = match (pick.linear, modulate) {
            (false, false) => fused_wrap::<false, false>,
            (false, true) => fused_wrap::<false, true>,
            (true, false) => fused_wrap::<true, false>,
            (true, true) => fused_wrap::<true, true>,
        };
        run(self, &pick, f, n, b, alpha);
        true
    }
}

impl Triangle {
    /// [`TexStage::PerFragment`]: what `tex_coords`, `Texturing::lambdas` and the fast
    /// pick's sample compute, a stage at a time. First s/q, t/q and ρ² of every
    /// fragment, ds/dx = (S_x − s·Q_x)/Q and so on by the quotient rule from the
    /// numerators' constant derivatives (`tex_coords`' operations in its order, so the
    /// same bits; the loop vectorizes); then λ for the span (`lambdas_from_rho2`: no
    /// square root, log2 without libm); then per fragment the level pick, the sample and
    /// the texture function. False (nothing done) when a level is off the fast path.
    fn lod_texture(&self, state: &DrawState, f: &mut Frags, n: usize) -> bool {
        crate::simd::dispatch((self, state, f, n), lod_texture_body, lod_texture_avx2)
    }

    #[inline(always)]
    fn lod_texture_in(&self, state: &DrawState, f: &mut Frags, n: usize) -> bool {
        let u = &state.texturing.units[0];
        let (Some(levels), Some((modulate, alpha))) = (
            u.sampler.fast_levels(),
            simple_env(u.env_mode, u.sampler.env_base()),
        ) else {
            return false;
        };
        let b = ATTR_TEX0 + 4 * u.unit;
        let [w, h, _] = u.sampler.base_size();
        let (ss, ts, rho2) = (&mut f.s, &mut f.t, &mut f.rho2);
        {
            let plane = |k: usize| (self.a0[k], self.d1[k], self.d2[k]);
            let (s0, s1, s2) = plane(b);
            let (t0, t1, t2) = plane(b + 1);
            let (q0, q1, q2) = plane(b + 3);
            let (sx, sy, tx, ty) = (self.ddx[b], self.ddy[b], self.ddx[b + 1], self.ddy[b + 1]);
            let (qx, qy) = (self.ddx[b + 3], self.ddy[b + 3]);
            let frags = f.l1[..n].iter().zip(&f.l2[..n]);
            let st = ss[..n].iter_mut().zip(&mut ts[..n]);
            for (((os, ot), r), (&l1, &l2)) in st.zip(&mut rho2[..n]).zip(frags) {
                let q = q0 + l1 * q1 + l2 * q2;
                let inv_q = if q != 0.0 { 1.0 / q } else { 0.0 };
                let (s, t) = (
                    (s0 + l1 * s1 + l2 * s2) * inv_q,
                    (t0 + l1 * t1 + l2 * t2) * inv_q,
                );
                let (dsdx, dsdy) = ((sx - s * qx) * inv_q, (sy - s * qy) * inv_q);
                let (dtdx, dtdy) = ((tx - t * qx) * inv_q, (ty - t * qy) * inv_q);
                let (ux, vx, uy, vy) = (dsdx * w, dtdx * h, dsdy * w, dtdy * h);
                // r's term of ρ, (∂r/∂x·0)² in `Sampler::lambda`: 0, or NaN where r
                // (0 + λ1·0 + λ2·0, times 1/q) is NaN.
                let r_term = (l1 * 0.0 + l2 * 0.0) * inv_q;
                let rx = ux * ux + vx * vx + r_term;
                let ry = uy * uy + vy * vy + r_term;
                // max(√a, √b) = √max(a, b), NaN ignored either way.
                *r = rx.max(ry);
                (*os, *ot) = (s, t);
            }
        }
        let lambda = &mut f.lambda;
        u.sampler.lambdas_from_rho2(&rho2[..n], &mut lambda[..n]);
        if self.program.quality == Quality::Fast {
            // λ of the first fragment of each FAST_SPAN, as the general path.
            for i in 0..n {
                lambda[i] = lambda[i - i % FAST_SPAN];
            }
        }
        // Each fragment's pick and sample, a run of fragments on the same levels at a
        // time (`FastLevels::sample_span`), then the texture function.
        let texel = &mut f.texel;
        levels.sample_span(&ss[..n], &ts[..n], &lambda[..n], &mut texel[..n]);
        let colors = f.color[..n].iter_mut().zip(&texel[..n]);
        if modulate {
            colors.for_each(|(c, &tx)| *c = env_rgb(true, alpha, *c, tx));
        } else {
            colors.for_each(|(c, &tx)| *c = env_rgb(false, alpha, *c, tx));
        }
        true
    }
}

/// Which of the texture source colour's parts a REPLACE or MODULATE takes (table 3.22):
/// its RGB (not ALPHA textures) and its alpha (not RGB and LUMINANCE ones). Texels are
/// stored expanded (L as L, L, L, 1; I as I, I, I, I), so these two bits are all that
/// tells the base formats apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct TexParts {
    color: bool,
    alpha: bool,
}

/// (MODULATE, the parts the texture supplies) for REPLACE or MODULATE of a colour
/// texture of any base format but RED and RG.
fn simple_env(mode: GLenum, base: BaseFormat) -> Option<(bool, TexParts)> {
    let (color, alpha) = match base {
        BaseFormat::Rgba | BaseFormat::LuminanceAlpha | BaseFormat::Intensity => (true, true),
        BaseFormat::Rgb | BaseFormat::Luminance => (true, false),
        BaseFormat::Alpha => (false, true),
        _ => return None,
    };
    let parts = TexParts { color, alpha };
    match mode {
        GL_MODULATE => Some((true, parts)),
        GL_REPLACE => Some((false, parts)),
        _ => None,
    }
}

/// Table 3.22: REPLACE and MODULATE (as `tex_env`).
#[inline(always)]
fn env_rgb(modulate: bool, parts: TexParts, cf: [f32; 4], ct: [f32; 4]) -> [f32; 4] {
    let (a_s, af) = (ct[3], cf[3]);
    let a = match (parts.alpha, modulate) {
        (true, true) => af * a_s,
        (true, false) => a_s,
        (false, _) => af,
    };
    let mut out = ct;
    if !parts.color {
        // ALPHA textures: the fragment's colour passes.
        out = cf;
    } else if modulate {
        // One 4-wide product (the alpha lane is replaced below).
        for (o, c) in out.iter_mut().zip(cf) {
            *o *= c;
        }
    }
    out[3] = a;
    out
}

/// [`Triangle::fused_texture`]'s loop for each pair of wrap modes.
fn fused_wrap<const LINEAR: bool, const MODULATE: bool>(
    tri: &Triangle,
    pick: &FastPick<'_>,
    f: &mut Frags,
    n: usize,
    b: usize,
    alpha: TexParts,
) {
    let args = (tri, pick, f, n, b, alpha);
    match pick.repeat {
        [false, false] => fused_at::<LINEAR, MODULATE, false, false>(args),
        [false, true] => fused_at::<LINEAR, MODULATE, false, true>(args),
        [true, false] => fused_at::<LINEAR, MODULATE, true, false>(args),
        [true, true] => fused_at::<LINEAR, MODULATE, true, true>(args),
    }
}

/// [`fused`] at the process's SIMD level.
fn fused_at<const LINEAR: bool, const MODULATE: bool, const RS: bool, const RT: bool>(
    args: FusedArgs<'_, '_>,
) {
    crate::simd::dispatch(
        args,
        fused::<LINEAR, MODULATE, RS, RT>,
        fused_avx2::<LINEAR, MODULATE, RS, RT>,
    )
}

type FusedArgs<'a, 'b> = (
    &'a Triangle,
    &'a FastPick<'b>,
    &'a mut Frags,
    usize,
    usize,
    TexParts,
);

#[inline(always)]
fn fused<const LINEAR: bool, const MODULATE: bool, const RS: bool, const RT: bool>(
    (tri, pick, f, n, b, alpha): FusedArgs<'_, '_>,
) {
    let at = |k: usize, l1: f32, l2: f32| tri.a0[k] + l1 * tri.d1[k] + l2 * tri.d2[k];
    let recip = |q: f32| if q != 0.0 { 1.0 / q } else { 0.0 };
    // A q the same at every vertex is a0 at every fragment (a0 + l·0 + l·0; a −0 turning
    // +0 gives 1/q = 0 either way, a non-finite l makes s non-finite either way): one
    // divide for the span.
    let const_q = (tri.d1[b + 3] == 0.0 && tri.d2[b + 3] == 0.0).then(|| recip(tri.a0[b + 3]));
    // A stage at a time over the span: s and t, the samples, the texture function.
    let (s, t) = (&mut f.s, &mut f.t);
    let bary = f.l1[..n].iter().zip(&f.l2[..n]);
    let st = s[..n].iter_mut().zip(&mut t[..n]);
    match const_q {
        Some(inv_q) => {
            for ((s, t), (&l1, &l2)) in st.zip(bary) {
                (*s, *t) = (at(b, l1, l2) * inv_q, at(b + 1, l1, l2) * inv_q);
            }
        }
        None => {
            for ((s, t), (&l1, &l2)) in st.zip(bary) {
                let inv_q = recip(at(b + 3, l1, l2));
                (*s, *t) = (at(b, l1, l2) * inv_q, at(b + 1, l1, l2) * inv_q);
            }
        }
    }
    let texel = &mut f.texel;
    pick.sample_span::<LINEAR, RS, RT>(&s[..n], &t[..n], &mut texel[..n]);
    // The texture's parts as constants, so that each loop is branch-free.
    let colors = f.color[..n].iter_mut().zip(&texel[..n]);
    let env = |parts: TexParts| colors.for_each(|(c, &tx)| *c = env_rgb(MODULATE, parts, *c, tx));
    match (alpha.color, alpha.alpha) {
        (true, true) => env(TexParts {
            color: true,
            alpha: true,
        }),
        (true, false) => env(TexParts {
            color: true,
            alpha: false,
        }),
        (false, _) => env(TexParts {
            color: false,
            alpha: true,
        }),
    }
}

/// [`Triangle::fused_texture`] for a 3D texture: s, t, r as the general loop computes
/// them, the pick's sample, then the texture function (REPLACE and MODULATE of RGB(A)
/// inline, any other through `tex_env`).
fn fused_3d(
    tri: &Triangle,
    u: &crate::fragment::texturing::UnitStage,
    pick: &Fast3dPick<'_>,
    f: &mut Frags,
    n: usize,
) {
    let b = ATTR_TEX0 + 4 * u.unit;
    let at = |k: usize, l1: f32, l2: f32| tri.a0[k] + l1 * tri.d1[k] + l2 * tri.d2[k];
    let recip = |q: f32| if q != 0.0 { 1.0 / q } else { 0.0 };
    // A constant q: one divide for the span (as in `fused`).
    let const_q = (tri.d1[b + 3] == 0.0 && tri.d2[b + 3] == 0.0).then(|| recip(tri.a0[b + 3]));
    let (mut s, mut t, mut r) = ([0.0f32; TILE], [0.0f32; TILE], [0.0f32; TILE]);
    let bary = f.l1[..n].iter().zip(&f.l2[..n]);
    match const_q {
        // Loops without a branch, so they vectorize.
        Some(inv_q) => {
            for (((s, t), r), (&l1, &l2)) in s.iter_mut().zip(&mut t).zip(&mut r).zip(bary) {
                *s = at(b, l1, l2) * inv_q;
                *t = at(b + 1, l1, l2) * inv_q;
                *r = at(b + 2, l1, l2) * inv_q;
            }
        }
        None => {
            for (((s, t), r), (&l1, &l2)) in s.iter_mut().zip(&mut t).zip(&mut r).zip(bary) {
                let inv_q = recip(at(b + 3, l1, l2));
                *s = at(b, l1, l2) * inv_q;
                *t = at(b + 1, l1, l2) * inv_q;
                *r = at(b + 2, l1, l2) * inv_q;
            }
        }
    }
    let mut texels = [[0.0f32; 4]; TILE];
    pick.sample_span(&s[..n], &t[..n], &r[..n], &mut texels[..n]);
    let base = u.sampler.env_base();
    let colors = f.color[..n].iter_mut().zip(&texels[..n]);
    match simple_env(u.env_mode, base) {
        Some((modulate, alpha)) => {
            colors.for_each(|(c, &t)| *c = env_rgb(modulate, alpha, *c, t));
        }
        None => colors.for_each(|(c, &t)| *c = tex_env(u.env_mode, base, *c, t, u.env_color)),
    }
}

/// The blend [`blend_ops`] runs: one of `BlendShortcut`'s (FUNC_ADD, the same factors
/// for colour and alpha) with nothing else but the alpha and depth tests.
fn span_blend(ops: &crate::fragment::FragmentOps) -> Option<BlendShortcut> {
    let only = ops.stencil.is_none()
        && ops.logic_op.is_none()
        && ops.color_mask == [true; 4]
        && ops.samples_passed.is_none();
    ops.blend.as_ref().filter(|_| only)?.shortcut()
}

/// Blending is SRC_ALPHA, ONE_MINUS_SRC_ALPHA with FUNC_ADD and nothing else but the
/// depth test runs (the multisample path's [`blend_ops`] state: it runs the alpha test
/// itself).
fn is_over_only(ops: &crate::fragment::FragmentOps) -> bool {
    ops.alpha_test.is_none() && span_blend(ops) == Some(BlendShortcut::Over)
}

/// The per-fragment operations of the run of fragments at `o` whose depths are `z`:
/// the plain write of `plain`'s bytes when given, the blend loop of `blend` when
/// given, else the general stages on `color`.
#[inline(always)]
fn run_ops(
    tile: &mut TileMut<'_>,
    ops: &crate::fragment::FragmentOps,
    o: usize,
    z: &[u32],
    color: &[[f32; 4]],
    plain: Option<Bytes<'_>>,
    blend: Option<BlendShortcut>,
) {
    let len = z.len();
    if let Some(src) = plain {
        match ops.depth_func {
            Some(func) => with_depth_test!(func, |t| plain_ops::<true>(
                tile,
                o,
                z,
                len,
                src,
                t,
                ops.depth_write
            )),
            None => plain_ops::<false>(tile, o, z, len, src, |_, _| true, false),
        }
    } else if let Some(k) = blend.filter(|_| tile.color.len() >= o + len) {
        let a = ops.alpha_test;
        match ops.depth_func {
            Some(func) => with_depth_test!(func, |t| blend_ops::<true>(
                tile,
                (o, z, color, len),
                (k, a),
                t,
                ops.depth_write
            )),
            None => blend_ops::<false>(tile, (o, z, color, len), (k, a), |_, _| true, false),
        }
    } else {
        ops.process_span(tile, o, z, color);
    }
}

/// A span's colours as bytes, for [`plain_ops`].
#[derive(Clone, Copy)]
enum Bytes<'a> {
    /// Every fragment's.
    Flat([u8; 4]),
    Span(&'a [[u8; 4]]),
}

/// The per-fragment operations when only the depth test may run: test, write depth,
/// write the colour `src` (FragmentOps::process gives the same for this state). The
/// loop selects rather than branches, so it vectorizes.
#[inline(always)]
fn plain_ops<const DEPTH: bool>(
    tile: &mut TileMut<'_>,
    o: usize,
    z: &[u32],
    n: usize,
    src: Bytes<'_>,
    test: impl Fn(u32, u32) -> bool,
    write: bool,
) {
    if tile.color.len() < o + n {
        // GL_NONE: only depth.
        if DEPTH && write {
            for (d, &z) in tile.depth[o..o + n].iter_mut().zip(&z[..n]) {
                if test(z, *d) {
                    *d = z;
                }
            }
        }
        return;
    }
    let color = &mut tile.color[o..o + n];
    match (DEPTH, src) {
        (true, Bytes::Flat(new)) => {
            let depth = &mut tile.depth[o..o + n];
            for ((c, d), &z) in color.iter_mut().zip(depth).zip(&z[..n]) {
                let pass = test(z, *d);
                *d = if pass && write { z } else { *d };
                *c = if pass { new } else { *c };
            }
        }
        (true, Bytes::Span(new)) => {
            let depth = &mut tile.depth[o..o + n];
            let frags = z[..n].iter().zip(&new[..n]);
            for ((c, d), (&z, &new)) in color.iter_mut().zip(depth).zip(frags) {
                let pass = test(z, *d);
                *d = if pass && write { z } else { *d };
                *c = if pass { new } else { *c };
            }
        }
        (false, Bytes::Flat(new)) => color.fill(new),
        (false, Bytes::Span(new)) => color.copy_from_slice(&new[..n]),
    }
}

/// `to_unorm8` of every channel of a span, as one run of channels: LLVM then packs
/// 16 channels at a time into bytes, where a pixel at a time it assembles each pixel's
/// word by shifts.
#[inline(always)]
fn unorm8_span(color: &[[f32; 4]]) -> [[u8; 4]; TILE] {
    let mut out = [[0u8; 4]; TILE];
    let bytes = out.as_flattened_mut().iter_mut();
    for (o, &c) in bytes.zip(color.as_flattened()) {
        *o = to_unorm8(c);
    }
    out
}

/// The per-fragment operations for [`span_blend`] state (the colour buffer present)
/// of the `n` fragments at `o` with depths `z` and colours `src_color`: the alpha test
/// `alpha` (as `FragmentOps::alpha_passes`), the depth test when `DEPTH` (depth
/// written where both pass), then the blend `k` in f32 as `BlendOps::apply` computes
/// it, rounded to 8 bits: FragmentOps::process's values.
#[inline(always)]
fn blend_ops<const DEPTH: bool>(
    tile: &mut TileMut<'_>,
    (o, z, src_color, n): (usize, &[u32], &[[f32; 4]], usize),
    (k, alpha): (BlendShortcut, Option<(GLenum, f32)>),
    test: impl Fn(u32, u32) -> bool,
    write: bool,
) {
    let color = &mut tile.color[o..o + n];
    let mut pass = [true; TILE];
    if let Some((func, reference)) = alpha {
        let r = to_unorm8(reference);
        for (p, c) in pass.iter_mut().zip(&src_color[..n]) {
            *p = compare(func, to_unorm8(c[3].clamp(0.0, 1.0)), r);
        }
    }
    if DEPTH {
        let depth = &mut tile.depth[o..o + n];
        for ((p, d), &z) in pass.iter_mut().zip(depth).zip(&z[..n]) {
            *p = *p && test(z, *d);
            *d = if *p && write { z } else { *d };
        }
    }
    // A loop for each blend, so that none is chosen a fragment.
    #[inline(always)]
    fn each(
        color: &mut [[u8; 4]],
        src_color: &[[f32; 4]],
        pass: &[bool],
        f: impl Fn([f32; 4], [f32; 4]) -> [f32; 4],
    ) {
        for ((c, src), &p) in color.iter_mut().zip(src_color).zip(pass) {
            let src = src.map(|v| v.clamp(0.0, 1.0));
            let out = f(src, c.map(from_unorm8)).map(to_unorm8);
            *c = if p { out } else { *c };
        }
    }
    let (src, pass) = (&src_color[..n], &pass[..n]);
    match k {
        BlendShortcut::Over => each(color, src, pass, |s, d| BlendShortcut::Over.apply(s, d)),
        BlendShortcut::Add => each(color, src, pass, |s, d| BlendShortcut::Add.apply(s, d)),
        BlendShortcut::AlphaAdd => {
            each(color, src, pass, |s, d| BlendShortcut::AlphaAdd.apply(s, d))
        }
        BlendShortcut::PremultipliedOver => each(color, src, pass, |s, d| {
            BlendShortcut::PremultipliedOver.apply(s, d)
        }),
    }
}

// The span stages' entry points, each with its AVX2 twin (`crate::simd`).

type SpanArgs<'a, 'b> = (
    &'a Triangle,
    &'a mut Frags,
    &'a mut TileMut<'b>,
    &'a DrawState,
    &'a [Row],
);

#[inline(always)]
fn shade_span_body((tri, f, tile, state, rows): SpanArgs<'_, '_>) {
    tri.shade_rows_in(f, tile, state, rows)
}
crate::avx2_twin!(fn shade_span_avx2(a: SpanArgs<'_, '_>) -> () = shade_span_body;);

type PixelsArgs<'a, 'b> = (
    &'a Triangle,
    &'a mut Frags,
    &'a mut Frags,
    &'a mut TileMut<'b>,
    &'a DrawState,
    (&'a [PixelRow], &'a [u8]),
);

#[inline(always)]
fn shade_pixels_body((tri, f, g, tile, state, (rows, masks)): PixelsArgs<'_, '_>) {
    tri.shade_pixels_in(f, g, tile, state, rows, masks)
}
crate::avx2_twin!(fn shade_pixels_avx2(a: PixelsArgs<'_, '_>) -> () = shade_pixels_body;);

type LodArgs<'a> = (&'a Triangle, &'a DrawState, &'a mut Frags, usize);

#[inline(always)]
fn lod_texture_body((tri, state, f, n): LodArgs<'_>) -> bool {
    tri.lod_texture_in(state, f, n)
}
crate::avx2_twin!(fn lod_texture_avx2(a: LodArgs<'_>) -> bool = lod_texture_body;);

crate::avx2_twin!(
    fn fused_avx2[const LINEAR: bool, const MODULATE: bool, const RS: bool, const RT: bool](
        a: FusedArgs<'_, '_>
    ) -> () = fused::<LINEAR, MODULATE, RS, RT>;
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fragment::{BlendOps, FragmentOps};

    /// A span of fragments with colours in and out of [0, 1] and depths about the
    /// stored ones, over a tile of varied colour and depth.
    fn span() -> (Frags, Vec<[u8; 4]>, Vec<u32>) {
        let mut f = Frags::NEW;
        for i in 0..TILE {
            let x = i as f32 / TILE as f32;
            f.color[i] = [x, 1.0 - x, x * 1.3 - 0.1, (i % 7) as f32 / 6.0];
            f.z[i] = 1000 + (i as u32 * 37) % 64;
        }
        let color = (0..TILE)
            .map(|i| [i as u8 * 4, 255 - i as u8, 77, 200])
            .collect();
        let depth = (0..TILE).map(|i| 1000 + (i as u32 * 11) % 64).collect();
        (f, color, depth)
    }

    /// The span loops give FragmentOps::process's bytes, depth test on and off, for the
    /// plain write and each blend of `span_blend` with and without the alpha test.
    #[test]
    fn span_ops_match_process() {
        let add = |sf: GLenum, df: GLenum| BlendOps {
            src_rgb: sf,
            dst_rgb: df,
            src_alpha: sf,
            dst_alpha: df,
            eq_rgb: GL_FUNC_ADD,
            eq_alpha: GL_FUNC_ADD,
            color: [0.0; 4],
        };
        let blends = [
            None,
            Some(add(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)),
            Some(add(GL_ONE, GL_ONE)),
            Some(add(GL_SRC_ALPHA, GL_ONE)),
            Some(add(GL_ONE, GL_ONE_MINUS_SRC_ALPHA)),
        ];
        let alphas = [None, Some((GL_GREATER, 0.0)), Some((GL_LESS, 0.5))];
        for blend in blends {
            for alpha_test in alphas {
                if blend.is_none() && alpha_test.is_some() {
                    // Not a plain write.
                    continue;
                }
                for func in [None, Some(GL_LESS), Some(GL_LEQUAL), Some(GL_GREATER)] {
                    let ops = FragmentOps {
                        alpha_test,
                        stencil: None,
                        depth_func: func,
                        depth_write: true,
                        blend: blend.clone(),
                        logic_op: None,
                        color_mask: [true; 4],
                        samples_passed: None,
                    };
                    let (mut f, c0, z0) = span();
                    // Some alphas at and around the tests' references, some outside [0, 1].
                    for (i, c) in f.color.iter_mut().enumerate() {
                        c[3] = [0.0, 0.5, 0.25, -0.5, 1.5, c[3]][i % 6];
                    }
                    let (mut c1, mut z1, mut c2, mut z2) = (c0.clone(), z0.clone(), c0, z0);
                    let mut t1 = TileMut {
                        x0: 0,
                        y0: 0,
                        x1: TILE as i32,
                        y1: 1,
                        stride: TILE,
                        color: &mut c1,
                        color2: &mut [],
                        depth: &mut z1,
                        stencil: &mut [],
                    };
                    for i in 0..TILE {
                        ops.process(&mut t1, i, f.z[i], f.color[i]);
                    }
                    let mut t2 = TileMut {
                        x0: 0,
                        y0: 0,
                        x1: TILE as i32,
                        y1: 1,
                        stride: TILE,
                        color: &mut c2,
                        color2: &mut [],
                        depth: &mut z2,
                        stencil: &mut [],
                    };
                    let bytes = unorm8_span(&f.color);
                    let plain = blend.is_none().then_some(Bytes::Span(&bytes));
                    assert_eq!(blend.is_some(), span_blend(&ops).is_some());
                    run_ops(&mut t2, &ops, 0, &f.z, &f.color, plain, span_blend(&ops));
                    let what = format!("{func:?} blend {blend:?} alpha {alpha_test:?}");
                    assert_eq!(c1, c2, "{what}");
                    assert_eq!(z1, z2, "{what}");
                }
            }
        }
    }

    /// A flat colour given converted gives the bytes of that colour in every fragment.
    #[test]
    fn flat_plain_ops_match_per_fragment_colour() {
        let c = [0.3f32, 0.7, 1.2, -0.1];
        for func in [None, Some(GL_LEQUAL), Some(GL_GREATER)] {
            let (mut f, c0, z0) = span();
            f.color = [c; TILE];
            let (mut c1, mut z1, mut c2, mut z2) = (c0.clone(), z0.clone(), c0, z0);
            let mut tiles =
                [(&mut c1, &mut z1), (&mut c2, &mut z2)].map(|(color, depth)| TileMut {
                    x0: 0,
                    y0: 0,
                    x1: TILE as i32,
                    y1: 1,
                    stride: TILE,
                    color,
                    color2: &mut [],
                    depth,
                    stencil: &mut [],
                });
            let [t1, t2] = &mut tiles;
            let flat = Bytes::Flat(c.map(to_unorm8));
            let bytes = unorm8_span(&f.color);
            match func {
                Some(func) => with_depth_test!(func, |t| {
                    plain_ops::<true>(t1, 0, &f.z, TILE, Bytes::Span(&bytes), t, true);
                    plain_ops::<true>(t2, 0, &f.z, TILE, flat, t, true)
                }),
                None => {
                    plain_ops::<false>(t1, 0, &f.z, TILE, Bytes::Span(&bytes), |_, _| true, false);
                    plain_ops::<false>(t2, 0, &f.z, TILE, flat, |_, _| true, false)
                }
            }
            assert_eq!(c1, c2, "{func:?}");
            assert_eq!(z1, z2, "{func:?}");
        }
    }

    /// The channel-at-a-time bytes are those of the colour stage and `to_unorm8`.
    #[test]
    fn smooth_bytes_are_the_colour_stage_s() {
        let (a0, d1, d2) = (
            [0.3f32, 0.9, -0.2, 0.5],
            [0.7f32, -0.9, 1.5, 0.25],
            [0.1f32, 0.2, 0.3, -0.6],
        );
        let l1: Vec<f32> = (0..TILE).map(|i| i as f32 / 63.0).collect();
        let l2: Vec<f32> = (0..TILE).map(|i| ((i * 37) % 64) as f32 / 71.0).collect();
        let got = smooth_bytes(a0, d1, d2, &l1, &l2);
        for i in 0..TILE {
            let want = color_at(a0, d1, d2, l1[i], l2[i]).map(to_unorm8);
            assert_eq!(got[i], want, "{i}");
        }
    }

    /// Where `is_constant_plane` holds, `color_at` gives a0's bits at every fragment
    /// (barycentrics of either sign, zero slopes of either sign); it refuses −0, NaN
    /// and non-finite barycentrics, where the sum could differ.
    #[test]
    fn constant_plane_is_color_at() {
        let l: Vec<f32> = (0..TILE).map(|i| (i as f32 - 20.0) / 7.0).collect();
        let l2: Vec<f32> = l.iter().map(|v| -v * 3.0).collect();
        for a0 in [[1.0f32, 0.0, 0.25, 1e-40], [0.5, 0.5, 0.5, 0.2]] {
            for (d1, d2) in [([0.0; 4], [-0.0; 4]), ([-0.0; 4], [0.0; 4])] {
                assert!(is_constant_plane(a0, d1, d2, &l, &l2));
                for i in 0..TILE {
                    let c = color_at(a0, d1, d2, l[i], l2[i]);
                    assert_eq!(c.map(f32::to_bits), a0.map(f32::to_bits), "{i}");
                }
            }
        }
        let z = [0.0; 4];
        assert!(!is_constant_plane([-0.0, 0.0, 0.0, 1.0], z, z, &l, &l2));
        assert!(!is_constant_plane([f32::NAN, 0.0, 0.0, 1.0], z, z, &l, &l2));
        assert!(!is_constant_plane(
            [0.5; 4],
            [0.0, 0.1, 0.0, 0.0],
            z,
            &l,
            &l2
        ));
        assert!(!is_constant_plane(
            [0.5; 4],
            z,
            z,
            &[1.0, f32::INFINITY],
            &[0.0, 0.0]
        ));
    }

    #[test]
    fn env_rgb_is_tex_env() {
        let vals = [0.0f32, 0.2, 0.5, 0.77, 1.0];
        for mode in [GL_REPLACE, GL_MODULATE] {
            for base in [
                BaseFormat::Rgb,
                BaseFormat::Rgba,
                BaseFormat::Luminance,
                BaseFormat::LuminanceAlpha,
                BaseFormat::Intensity,
                BaseFormat::Alpha,
            ] {
                let (m, a) = simple_env(mode, base).unwrap();
                for &x in &vals {
                    for &y in &vals {
                        let cf = [x, y, 1.0 - x, y * 0.5];
                        // The source colour as the sampler gives it: expanded.
                        let ct = base.expand([y, x, x * y, 1.0 - y]);
                        let want = tex_env(mode, base, cf, ct, [0.3; 4]);
                        assert_eq!(env_rgb(m, a, cf, ct), want, "{mode:#x} {base:?}");
                    }
                }
            }
        }
        assert!(simple_env(GL_DECAL, BaseFormat::Rgba).is_none());
        assert!(simple_env(GL_BLEND, BaseFormat::Luminance).is_none());
        assert!(simple_env(GL_MODULATE, BaseFormat::Red).is_none());
    }
}
