//! Texture sampling: level of detail (3.8.8), wrap modes (3.8.7), NEAREST/LINEAR
//! filtering and mipmap level selection (3.8.8–3.8.9), cube map face selection (3.8.6),
//! depth texture comparison (3.8.14).
//!
//! A [`Sampler`] is built once per draw from an `Arc<TextureObject>` snapshot. The
//! general path follows the spec's formulas with coordinates in f64 (so REPEAT keeps
//! sub-texel precision at |s| ~ 1e6 and beyond); a fast path handles the common 2D
//! colour texture without border with REPEAT / CLAMP_TO_EDGE in f32, and is tested
//! against the general path.

use std::sync::Arc;

use super::format::BaseFormat;
use super::image::{TexImage, Texels, depth_reader};
use super::object::{TextureObject, is_complete, last_level};
use crate::gl::*;

mod fast3d;
#[cfg(target_arch = "x86_64")]
mod linear8;
pub use fast3d::Fast3dPick;

/// MAX_TEXTURE_LOD_BIAS (llvmpipe reports 16 as well).
pub const MAX_TEXTURE_LOD_BIAS: f32 = 16.0;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Filter {
    Nearest,
    Linear,
}

#[derive(Clone, Debug)]
struct Level {
    img: Arc<TexImage>,
    w: i32,
    h: i32,
    d: i32,
}

#[derive(Clone, Copy, Debug)]
struct DepthMode {
    compare: bool,
    func: GLenum,
    mode: BaseFormat,
}

/// Everything the fragment stage needs to sample one texture unit. Cheap to clone
/// (levels are shared `Arc`s).
#[derive(Clone, Debug)]
pub struct Sampler {
    obj: Arc<TextureObject>,
    dims: u8,
    cube: bool,
    /// A rectangle texture (ARB_texture_rectangle): s and t address texels unnormalized.
    rect: bool,
    /// `faces[face][level − base_level]` for levels base … q.
    faces: Vec<Vec<Level>>,
    base_level: i32,
    q: i32,
    min_filter: GLenum,
    mag_filter: GLenum,
    wrap: [GLenum; 3],
    c: f32,
    border: [f32; 4],
    lod_min: f32,
    lod_max: f32,
    bias: f32,
    base_size: [f32; 3],
    depth: Option<DepthMode>,
    env_base: BaseFormat,
    fast: bool,
    /// Both wraps REPEAT or CLAMP_TO_EDGE: the general path's `filter` may then take the
    /// f32 filters directly (the other wraps reach the fast levels through `FastPick`'s
    /// coordinate steps only).
    simple_wraps: bool,
    /// A cube map whose faces are colour levels without border, with REPEAT or
    /// CLAMP_TO_EDGE: each face's filter is the f32 one of the 2D fast path.
    cube_fast: bool,
    /// A 2D depth texture without border, REPEAT or CLAMP_TO_EDGE (shadow maps): the
    /// texel addresses and weights of the f32 fast path, the comparison as `fetch`.
    depth_fast: bool,
    /// A 3D colour texture without border: texels read straight from the level.
    fast3d: bool,
    /// Bilinear weights in 8-bit fixed point (`SOFTGL_QUALITY=fast`).
    fixed_weights: bool,
}

fn dims_of(target: GLenum) -> Option<(u8, bool)> {
    Some(match target {
        GL_TEXTURE_1D => (1, false),
        GL_TEXTURE_2D => (2, false),
        GL_TEXTURE_3D => (3, false),
        GL_TEXTURE_CUBE_MAP => (2, true),
        GL_TEXTURE_RECTANGLE_ARB => (2, false),
        _ => return None,
    })
}

impl Sampler {
    /// Builds the sampler for `obj` with the unit's TEXTURE_LOD_BIAS, or `None` when the
    /// texture is incomplete (the unit then acts as if texturing were disabled).
    pub fn new(obj: &Arc<TextureObject>, unit_lod_bias: f32) -> Option<Sampler> {
        if !is_complete(obj) {
            return None;
        }
        let (dims, cube) = dims_of(obj.target)?;
        let p = &obj.params;
        let base_img = obj.image(0, p.base_level)?.clone();
        let mipmapped = super::object::is_mipmap_filter(p.min_filter);
        let q = if mipmapped {
            last_level(&base_img, p)
        } else {
            p.base_level
        };
        let nfaces = if cube { 6 } else { 1 };
        let mut faces = Vec::with_capacity(nfaces);
        for f in 0..nfaces {
            let mut levels = Vec::new();
            for lvl in p.base_level..=q {
                let img = obj.image(f, lvl)?.clone();
                levels.push(Level {
                    w: img.inner_width(),
                    h: img.inner_height(),
                    d: img.inner_depth(),
                    img,
                });
            }
            faces.push(levels);
        }
        let c = if p.mag_filter == GL_LINEAR
            && matches!(
                p.min_filter,
                GL_NEAREST_MIPMAP_NEAREST | GL_NEAREST_MIPMAP_LINEAR
            ) {
            0.5
        } else {
            0.0
        };
        let depth_tex = base_img.base == BaseFormat::DepthComponent;
        let depth = depth_tex.then_some(DepthMode {
            compare: p.compare_mode == GL_COMPARE_R_TO_TEXTURE,
            func: p.compare_func,
            mode: match p.depth_texture_mode {
                GL_INTENSITY => BaseFormat::Intensity,
                GL_ALPHA => BaseFormat::Alpha,
                GL_RED => BaseFormat::Red,
                _ => BaseFormat::Luminance,
            },
        });
        let env_base = depth.map_or(base_img.base, |d| d.mode);
        let border = if depth_tex {
            p.border_color
        } else {
            base_img.base.expand(p.border_color)
        };
        let bias = (p.lod_bias + unit_lod_bias).clamp(-MAX_TEXTURE_LOD_BIAS, MAX_TEXTURE_LOD_BIAS);
        let wrap = [p.wrap_s, p.wrap_t, p.wrap_r];
        let simple_wrap = |m: GLenum| m == GL_REPEAT || m == GL_CLAMP_TO_EDGE;
        // CLAMP, CLAMP_TO_BORDER and MIRRORED_REPEAT reach the fast levels as
        // `FastPick` maps them: mirrored coordinates folded, fragments near the edge
        // (where the border colour weighs in) through the general path.
        let fast_wrap = |m: GLenum| {
            simple_wrap(m) || matches!(m, GL_CLAMP | GL_CLAMP_TO_BORDER | GL_MIRRORED_REPEAT)
        };
        let rect = obj.target == GL_TEXTURE_RECTANGLE_ARB;
        let fast = dims == 2
            && !cube
            && !rect
            && !depth_tex
            && fast_wrap(wrap[0])
            && fast_wrap(wrap[1])
            && faces[0]
                .iter()
                .all(|l| l.img.border == 0 && matches!(l.img.texels, Texels::Color(_)));
        let cube_fast = cube
            && simple_wrap(wrap[0])
            && simple_wrap(wrap[1])
            && faces
                .iter()
                .flatten()
                .all(|l| l.img.border == 0 && matches!(l.img.texels, Texels::Color(_)));
        let depth_fast = dims == 2
            && !cube
            && !rect
            && depth_tex
            && simple_wrap(wrap[0])
            && simple_wrap(wrap[1])
            && faces[0]
                .iter()
                .all(|l| l.img.border == 0 && matches!(l.img.texels, Texels::Depth(_)));
        let fast3d = dims == 3
            && !depth_tex
            && faces[0]
                .iter()
                .all(|l| l.img.border == 0 && matches!(l.img.texels, Texels::Color(_)));
        // Rectangle textures: u = s, v = t (ARB_texture_rectangle 3.8.8), so ρ needs no
        // scale (and λ only picks the magnification or minification filter).
        let base_size = if rect {
            [1.0, 1.0, 0.0]
        } else {
            [
                base_img.inner_width() as f32,
                if dims >= 2 {
                    base_img.inner_height() as f32
                } else {
                    0.0
                },
                if dims >= 3 {
                    base_img.inner_depth() as f32
                } else {
                    0.0
                },
            ]
        };
        Some(Sampler {
            obj: obj.clone(),
            dims,
            cube,
            rect,
            faces,
            base_level: p.base_level,
            q,
            min_filter: p.min_filter,
            mag_filter: p.mag_filter,
            wrap,
            c,
            border,
            lod_min: p.min_lod,
            lod_max: p.max_lod,
            bias,
            base_size,
            depth,
            env_base,
            fast,
            simple_wraps: simple_wrap(wrap[0]) && simple_wrap(wrap[1]),
            cube_fast,
            depth_fast,
            fast3d,
            fixed_weights: false,
        })
    }

    /// Follow `SOFTGL_QUALITY`: `exact` takes the spec's f64 formulas for every
    /// texture, `fast` bilinear weights in 8-bit fixed point on the f32 path.
    pub fn with_quality(mut self, q: crate::raster::quality::Quality) -> Sampler {
        use crate::raster::quality::Quality;
        match q {
            Quality::Exact => {
                self.fast = false;
                self.cube_fast = false;
                self.depth_fast = false;
                self.fast3d = false;
            }
            Quality::Balanced => {}
            Quality::Fast => self.fixed_weights = true,
        }
        self
    }

    /// What the sampler does, for `SOFTGL_DEBUG=program`: target, filters, wraps,
    /// depth comparison, and which sampling path it takes.
    pub fn describe(&self, name: impl Fn(GLenum) -> String) -> String {
        let target = match (self.dims, self.cube, self.rect) {
            (_, true, _) => "cube",
            (_, _, true) => "rect",
            (1, ..) => "1D",
            (3, ..) => "3D",
            _ => "2D",
        };
        let wraps: Vec<String> = self.wrap[..self.dims.clamp(1, 3) as usize]
            .iter()
            .map(|&w| name(w))
            .collect();
        let mut d = format!(
            "{target} {} levels min {} mag {} wrap {}",
            self.faces.first().map_or(0, Vec::len),
            name(self.min_filter),
            name(self.mag_filter),
            wraps.join("/")
        );
        if let Some(dm) = self.depth {
            if dm.compare {
                d += &format!(" compare {}", name(dm.func));
            }
            d += &format!(" depth as {:?}", dm.mode);
        }
        d += match (self.fast, self.fast3d, self.fixed_weights) {
            (true, _, true) => " [fast levels, 8-bit weights]",
            (true, ..) => " [fast levels]",
            (_, true, _) => " [3D fast]",
            _ if self.cube_fast => " [f32 cube faces]",
            _ if self.depth_fast => " [f32 depth addresses]",
            _ => " [general sampler]",
        };
        d
    }

    /// The texture object this sampler reads (kept alive by it).
    pub fn object(&self) -> &Arc<TextureObject> {
        &self.obj
    }

    /// The base format the texture environment must use for this texture (for depth
    /// textures, the DEPTH_TEXTURE_MODE's LUMINANCE, INTENSITY or ALPHA).
    pub fn env_base(&self) -> BaseFormat {
        self.env_base
    }

    /// 1, 2 or 3 (cube maps are 2 with [`Sampler::is_cube`]).
    pub fn dims(&self) -> u8 {
        self.dims
    }

    pub fn is_cube(&self) -> bool {
        self.cube
    }

    /// The whole number of units by which coordinate `axis` (0 = s, 1 = t, 2 = r) may
    /// move without changing any sample: 1 with REPEAT, 2 with MIRRORED_REPEAT; None
    /// for the clamping modes, for cube maps (directions, not wrapped), and for a
    /// coordinate the texture's dimensions do not index (r may be a depth reference).
    pub fn wrap_period(&self, axis: usize) -> Option<f32> {
        if self.cube || axis >= self.dims as usize {
            return None;
        }
        match self.wrap[axis] {
            GL_REPEAT => Some(1.0),
            GL_MIRRORED_REPEAT => Some(2.0),
            _ => None,
        }
    }

    /// False when the result cannot depend on λ (same non-mipmap filter for
    /// minification and magnification): the rasterizer may then skip derivatives.
    pub fn lod_matters(&self) -> bool {
        !(self.min_filter == self.mag_filter && matches!(self.min_filter, GL_NEAREST | GL_LINEAR))
    }

    /// The magnification/minification switch-over point c (section 3.8.9).
    pub fn switch_over(&self) -> f32 {
        self.c
    }

    /// Sizes (without border) of the level-base image used for ρ: `[w, h, d]`, with the
    /// unused dimensions 0.
    pub fn base_size(&self) -> [f32; 3] {
        self.base_size
    }

    /// λ from the window-space derivatives of s, t, r (equation 3.17 with u = s·w_base,
    /// v = t·h_base, w = r·d_base), plus the clamped object + unit bias, clamped to
    /// [MIN_LOD, MAX_LOD] (equation 3.16). ρ = 0 gives MIN_LOD; NaN gives MIN_LOD.
    #[allow(clippy::too_many_arguments)]
    pub fn lambda(&self, dsdx: f32, dsdy: f32, dtdx: f32, dtdy: f32, drdx: f32, drdy: f32) -> f32 {
        let [w, h, d] = self.base_size;
        let (ux, vx, wx) = (dsdx * w, dtdx * h, drdx * d);
        let (uy, vy, wy) = (dsdy * w, dtdy * h, drdy * d);
        let rx = (ux * ux + vx * vx + wx * wx).sqrt();
        let ry = (uy * uy + vy * vy + wy * wy).sqrt();
        self.lambda_from_rho(rx.max(ry))
    }

    /// λ of a cube map (section 3.8.6: the face's s and t are used as a 2D texture's):
    /// ρ from the window-space derivatives of the face coordinates ½(sc/|ma| + 1) and
    /// ½(tc/|ma| + 1), by the quotient rule from those of the direction (s, t, r)
    /// (`d[0]` in x, `d[1]` in y), on the face the fragment's direction selects.
    pub fn cube_lambda(&self, dir: [f32; 3], ds: [f32; 2], dt: [f32; 2], dr: [f32; 2]) -> f32 {
        let (_, [(si, ss), (ti, ts)], mi) = cube_axes(dir[0], dir[1], dir[2]);
        let ma = dir[mi].abs();
        if ma == 0.0 || !ma.is_finite() {
            return self.lambda_from_rho(f32::NAN);
        }
        let sign_m = dir[mi].signum();
        let [w, h, _] = self.base_size;
        let d = |axis: usize| [ds[axis], dt[axis], dr[axis]];
        let rho_along = |axis: usize| {
            let dd = d(axis);
            let dma = sign_m * dd[mi];
            let face = |i: usize, sign: f32| 0.5 * sign * (dd[i] * ma - dir[i] * dma) / (ma * ma);
            let (u, v) = (face(si, ss) * w, face(ti, ts) * h);
            (u * u + v * v).sqrt()
        };
        self.lambda_from_rho(rho_along(0).max(rho_along(1)))
    }

    /// λ for a precomputed scale factor ρ (points and pixel rectangles use ρ = 1).
    pub fn lambda_from_rho(&self, rho: f32) -> f32 {
        let l = rho.log2() + self.bias;
        if l.is_nan() {
            return self.lod_min;
        }
        if l > self.lod_max {
            self.lod_max
        } else if l < self.lod_min {
            self.lod_min
        } else {
            l
        }
    }

    /// [`Sampler::lambda_from_rho`] of ρ = √`rho2`, for a run of fragments: log2 ρ as
    /// ½·[`log2_lod`] of ρ² (no square root, no libm call; LLVM vectorizes the loop).
    /// Within a few 1e-8 of the f32 λ of `lambda_from_rho` (the same outside
    /// magnification and the last level; see `log2_lod`), and ρ = 0 or NaN give
    /// MIN_LOD, ρ = ∞ MAX_LOD, as there.
    pub fn lambdas_from_rho2(&self, rho2: &[f32], out: &mut [f32]) {
        let (bias, lo, hi) = (self.bias, self.lod_min, self.lod_max);
        for (o, &r2) in out.iter_mut().zip(rho2) {
            let l = log2_lod(r2) * 0.5 + bias;
            // lambda_from_rho's clamp; NaN only from a NaN ρ² (log2_lod gives −∞).
            *o = if l > hi {
                hi
            } else if l < lo {
                lo
            } else {
                l
            };
        }
    }

    /// Whether [`Sampler::fast_levels`] gives levels (without gathering them).
    pub fn has_fast_levels(&self) -> bool {
        self.fast
            && self
                .faces
                .first()
                .is_some_and(|l| (1..=FAST_LEVELS).contains(&l.len()))
    }

    /// The filtered texture value at (s, t, r) (already divided by q) for level of
    /// detail `lambda` (from [`Sampler::lambda`]): the texture source colour (Cs, As) of
    /// table 3.21, ready for [`super::tex_env`] with [`Sampler::env_base`]. Non-finite
    /// coordinates sample as 0; nothing panics.
    pub fn sample(&self, s: f32, t: f32, r: f32, lambda: f32) -> [f32; 4] {
        let fin = |v: f32| if v.is_finite() { v } else { 0.0 };
        let (s, t, r) = (fin(s), fin(t), fin(r));
        let (face, s, t, r) = if self.cube {
            cube_face(s, t, r)
        } else {
            (0, s, t, r)
        };
        let lambda = if lambda.is_nan() {
            self.lod_min
        } else {
            lambda
        };
        if lambda <= self.c {
            return self.filter(filter_of(self.mag_filter), face, 0, s, t, r);
        }
        match self.min_filter {
            GL_NEAREST | GL_LINEAR => self.filter(filter_of(self.min_filter), face, 0, s, t, r),
            GL_NEAREST_MIPMAP_NEAREST | GL_LINEAR_MIPMAP_NEAREST => {
                let f = if self.min_filter == GL_NEAREST_MIPMAP_NEAREST {
                    Filter::Nearest
                } else {
                    Filter::Linear
                };
                let d = self.nearest_level(lambda);
                self.filter(f, face, d, s, t, r)
            }
            _ => {
                let f = if self.min_filter == GL_NEAREST_MIPMAP_LINEAR {
                    Filter::Nearest
                } else {
                    Filter::Linear
                };
                let (d1, d2) = self.linear_levels(lambda);
                let t1 = self.filter(f, face, d1, s, t, r);
                if d1 == d2 {
                    return t1;
                }
                let t2 = self.filter(f, face, d2, s, t, r);
                let fr = lambda - floor_f32(lambda);
                mix_levels(t1, t2, fr)
            }
        }
    }

    /// [`Sampler::sample`] at every fragment of a span (structure of arrays):
    /// `out.len()` fragments (missing coordinates read as 0).
    pub fn sample_span(
        &self,
        s: &[f32],
        t: &[f32],
        r: &[f32],
        lambda: &[f32],
        out: &mut [[f32; 4]],
    ) {
        if self.depth_nearest_span(s, t, r, out) {
            return;
        }
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.sample(
                s.get(i).copied().unwrap_or(0.0),
                t.get(i).copied().unwrap_or(0.0),
                r.get(i).copied().unwrap_or(0.0),
                lambda.get(i).copied().unwrap_or(0.0),
            );
        }
    }

    /// [`Sampler::sample_span`] of a 2D depth texture whose filters are both NEAREST
    /// (a shadow map as most programs sample it): every fragment reads level base at
    /// the texel `filter` picks with the f32 addresses, compared as `fetch` compares —
    /// the same values, without the per-fragment level choice and calls. False (and
    /// nothing written) for any other sampler.
    fn depth_nearest_span(&self, s: &[f32], t: &[f32], r: &[f32], out: &mut [[f32; 4]]) -> bool {
        let Some(dm) = self.depth else {
            return false;
        };
        if !(self.depth_fast && self.min_filter == GL_NEAREST && self.mag_filter == GL_NEAREST) {
            return false;
        }
        let Some(lv) = self.faces.first().and_then(|f| f.first()) else {
            return false;
        };
        let Texels::Depth(texels) = &lv.img.texels else {
            return false;
        };
        let img = &lv.img;
        let (w, h) = (lv.w.max(1), lv.h.max(1));
        let [ws, wt] = [self.wrap[0], self.wrap[1]];
        let span = NearestDepth {
            texels,
            img,
            size: (w, h),
            wrap: (ws, wt),
            border: self.border[0],
            from_stored: depth_reader(&img.sizes),
            mode: dm.mode,
        };
        // The comparison chosen once a span: a loop for each function.
        match (dm.compare, dm.func) {
            (false, _) => span.run::<0>(s, t, r, out),
            (true, GL_LEQUAL) => span.run::<GL_LEQUAL>(s, t, r, out),
            (true, GL_GEQUAL) => span.run::<GL_GEQUAL>(s, t, r, out),
            (true, GL_LESS) => span.run::<GL_LESS>(s, t, r, out),
            (true, GL_GREATER) => span.run::<GL_GREATER>(s, t, r, out),
            (true, GL_EQUAL) => span.run::<GL_EQUAL>(s, t, r, out),
            (true, GL_NOTEQUAL) => span.run::<GL_NOTEQUAL>(s, t, r, out),
            (true, GL_ALWAYS) => span.run::<GL_ALWAYS>(s, t, r, out),
            (true, _) => span.run::<GL_NEVER>(s, t, r, out),
        }
        true
    }

    /// When every [`Sampler::sample`] at this `lambda` reads at most two levels through
    /// the f32 fast path (2D colour texture, REPEAT or CLAMP_TO_EDGE, float weights):
    /// those levels, their filter and the weight between them, for [`FastPick::sample`].
    pub fn fast_pick(&self, lambda: f32) -> Option<FastPick<'_>> {
        // Only the one or two levels the pick reads are gathered (a span's pick at the
        // triangle's λ; `fast_levels` would gather them all).
        if !self.has_fast_levels() {
            return None;
        }
        let list = self.faces.first()?;
        let (f, d1, second) = choose_levels(self, list.len() - 1, lambda);
        let second = match second {
            Some((d2, fr)) => Some((fast_level(list.get(d2)?)?, fr)),
            None => None,
        };
        Some(FastPick::new(self, f, fast_level(list.get(d1)?)?, second))
    }

    /// The fast path's levels gathered once, for a [`FastLevels::pick`] at each
    /// fragment's λ that costs only the level choice. None off the fast path.
    pub fn fast_levels(&self) -> Option<FastLevels<'_>> {
        if !self.fast {
            return None;
        }
        let list = self.faces.first()?;
        if list.is_empty() || list.len() > FAST_LEVELS {
            return None;
        }
        // `fast` means every level is a colour level without border: each is taken
        // when a pick reads it (gathering all 16 for each span cost more than its use).
        Some(FastLevels {
            smp: self,
            list,
            last: list.len() - 1,
        })
    }

    /// Equation 3.23 as an index into the level list (0 = level base).
    fn nearest_level(&self, lambda: f32) -> usize {
        let (b, q) = (self.base_level as f64, self.q as f64);
        let l = lambda as f64;
        let d = if l <= 0.5 {
            b
        } else if b + l <= q + 0.5 {
            -floor_f64(-(b + l + 0.5)) - 1.0
        } else {
            q
        };
        (d.clamp(b, q) - b) as usize
    }

    /// Equations 3.24 and 3.25 as indices into the level list.
    fn linear_levels(&self, lambda: f32) -> (usize, usize) {
        let (b, q) = (self.base_level as f64, self.q as f64);
        let l = b + lambda as f64;
        if l >= q {
            let i = (q - b) as usize;
            (i, i)
        } else {
            let d1 = floor_f64(l).clamp(b, q);
            let i = (d1 - b) as usize;
            (i, (i + 1).min((q - b) as usize))
        }
    }

    fn filter(&self, f: Filter, face: usize, li: usize, s: f32, t: f32, r: f32) -> [f32; 4] {
        let Some(lv) = self.faces.get(face).and_then(|v| v.get(li)) else {
            return self.border;
        };
        if ((self.fast && self.simple_wraps) || self.cube_fast)
            && let Texels::Color(tx) = &lv.img.texels
        {
            return if self.fixed_weights && f == Filter::Linear {
                fixed_filter(lv.w, lv.h, tx, self.wrap[0], self.wrap[1], s, t)
            } else {
                fast_filter(f, lv.w, lv.h, tx, self.wrap[0], self.wrap[1], s, t)
            };
        }
        if self.fast3d
            && let Texels::Color(tx) = &lv.img.texels
        {
            return self.filter_3d(f, lv, tx, s, t, r);
        }
        let rref = r.clamp(0.0, 1.0);
        if self.rect {
            return self.filter_rect(f, lv, s, t, rref);
        }
        // A 2D depth texture without border takes the fast path's f32 addresses.
        let nearest = |mode, v, n: i32| {
            if self.depth_fast {
                fast_nearest(mode, v, n.max(1))
            } else {
                wrap_nearest(mode, v, n)
            }
        };
        let linear = |mode, v, n: i32| {
            if self.depth_fast {
                fast_linear(mode, v, n.max(1))
            } else {
                wrap_linear(mode, v, n)
            }
        };
        match f {
            Filter::Nearest => {
                let i = nearest(self.wrap[0], s, lv.w);
                let j = if self.dims >= 2 {
                    nearest(self.wrap[1], t, lv.h)
                } else {
                    0
                };
                let k = if self.dims >= 3 {
                    wrap_nearest(self.wrap[2], r, lv.d)
                } else {
                    0
                };
                self.fetch(&lv.img, i, j, k, rref)
            }
            Filter::Linear => {
                let (i0, i1, a) = linear(self.wrap[0], s, lv.w);
                let (j0, j1, b) = if self.dims >= 2 {
                    linear(self.wrap[1], t, lv.h)
                } else {
                    (0, 0, 0.0)
                };
                let (k0, k1, g) = if self.dims >= 3 {
                    wrap_linear(self.wrap[2], r, lv.d)
                } else {
                    (0, 0, 0.0)
                };
                let fe = |i, j, k| self.fetch(&lv.img, i, j, k, rref);
                let lerp = |x: [f32; 4], y: [f32; 4], w: f32| -> [f32; 4] {
                    std::array::from_fn(|c| (1.0 - w) * x[c] + w * y[c])
                };
                let row0 = lerp(fe(i0, j0, k0), fe(i1, j0, k0), a);
                if self.dims == 1 {
                    return row0;
                }
                let slice0 = lerp(row0, lerp(fe(i0, j1, k0), fe(i1, j1, k0), a), b);
                if self.dims == 2 {
                    return slice0;
                }
                let row2 = lerp(fe(i0, j0, k1), fe(i1, j0, k1), a);
                let slice1 = lerp(row2, lerp(fe(i0, j1, k1), fe(i1, j1, k1), a), b);
                lerp(slice0, slice1, g)
            }
        }
    }

    /// [`Sampler::filter`] for a rectangle texture: s in [0, w] and t in [0, h] address
    /// texels directly, clamped by ARB_texture_rectangle 3.8.7's ranges (the only wrap
    /// modes it allows), then filtered as a 2D texture (equations 3.19, 3.20).
    fn filter_rect(&self, f: Filter, lv: &Level, s: f32, t: f32, rref: f32) -> [f32; 4] {
        let fe = |i, j| self.fetch(&lv.img, i, j, 0, rref);
        match f {
            Filter::Nearest => fe(
                rect_nearest(self.wrap[0], s, lv.w),
                rect_nearest(self.wrap[1], t, lv.h),
            ),
            Filter::Linear => {
                let (i0, i1, a) = rect_linear(self.wrap[0], s, lv.w);
                let (j0, j1, b) = rect_linear(self.wrap[1], t, lv.h);
                let lerp = |x: [f32; 4], y: [f32; 4], w: f32| -> [f32; 4] {
                    std::array::from_fn(|c| (1.0 - w) * x[c] + w * y[c])
                };
                let row0 = lerp(fe(i0, j0), fe(i1, j0), a);
                lerp(row0, lerp(fe(i0, j1), fe(i1, j1), a), b)
            }
        }
    }

    /// [`Sampler::filter`] for a 3D colour level without border: the same wrap and
    /// weights, texels read directly (the border colour outside the array).
    fn filter_3d(&self, f: Filter, lv: &Level, tx: &[[u8; 4]], s: f32, t: f32, r: f32) -> [f32; 4] {
        let (w, h, d) = (lv.w as u32, lv.h as u32, lv.d as u32);
        let fe = |i: i32, j: i32, k: i32| -> [f32; 4] {
            let (i, j, k) = (i as u32, j as u32, k as u32);
            if i < w && j < h && k < d {
                let n = ((k * h + j) * w + i) as usize;
                tx.get(n)
                    .map_or(self.border, |p| p.map(|c| c as f32 * (1.0 / 255.0)))
            } else {
                self.border
            }
        };
        match f {
            Filter::Nearest => fe(
                wrap_nearest(self.wrap[0], s, lv.w),
                wrap_nearest(self.wrap[1], t, lv.h),
                wrap_nearest(self.wrap[2], r, lv.d),
            ),
            Filter::Linear => {
                let (i0, i1, a) = wrap_linear(self.wrap[0], s, lv.w);
                let (j0, j1, b) = wrap_linear(self.wrap[1], t, lv.h);
                let (k0, k1, g) = wrap_linear(self.wrap[2], r, lv.d);
                let lerp = |x: [f32; 4], y: [f32; 4], w: f32| -> [f32; 4] {
                    std::array::from_fn(|c| (1.0 - w) * x[c] + w * y[c])
                };
                let row0 = lerp(fe(i0, j0, k0), fe(i1, j0, k0), a);
                let slice0 = lerp(row0, lerp(fe(i0, j1, k0), fe(i1, j1, k0), a), b);
                let row2 = lerp(fe(i0, j0, k1), fe(i1, j0, k1), a);
                let slice1 = lerp(row2, lerp(fe(i0, j1, k1), fe(i1, j1, k1), a), b);
                lerp(slice0, slice1, g)
            }
        }
    }

    /// Texel (i, j, k), or the border colour outside the stored array (section 3.8.8);
    /// depth texels go through the comparison and DEPTH_TEXTURE_MODE.
    #[inline]
    fn fetch(&self, img: &TexImage, i: i32, j: i32, k: i32, rref: f32) -> [f32; 4] {
        match self.depth {
            None => img.texel(i, j, k).unwrap_or(self.border),
            Some(dm) => {
                let dt = img.depth_texel(i, j, k).unwrap_or(self.border[0]);
                let v = if dm.compare {
                    if depth_compare(dm.func, rref, dt) {
                        1.0
                    } else {
                        0.0
                    }
                } else {
                    dt
                };
                dm.mode.expand([v, v, v, v])
            }
        }
    }
}

/// A span of [`Sampler::depth_nearest_span`]: level base of a 2D depth texture read
/// at the nearest texel.
struct NearestDepth<'a, R> {
    texels: &'a [u32],
    img: &'a TexImage,
    size: (i32, i32),
    wrap: (GLenum, GLenum),
    border: f32,
    from_stored: R,
    mode: BaseFormat,
}

impl<R: Fn(u32) -> f32> NearestDepth<'_, R> {
    /// Each fragment's texel (s[k], t[k]), compared with r[k] by the function `F`
    /// (`depth_compare`'s), or its value when F is 0.
    #[inline(always)]
    fn run<const F: GLenum>(&self, s: &[f32], t: &[f32], r: &[f32], out: &mut [[f32; 4]]) {
        let fin = |v: f32| if v.is_finite() { v } else { 0.0 };
        let at = |v: &[f32], k: usize| fin(v.get(k).copied().unwrap_or(0.0));
        let ((w, h), (ws, wt)) = (self.size, self.wrap);
        for (k, o) in out.iter_mut().enumerate() {
            let i = fast_nearest(ws, at(s, k), w);
            let j = fast_nearest(wt, at(t, k), h);
            let dt = self
                .img
                .index(i, j, 0)
                .and_then(|n| self.texels.get(n))
                .map_or(self.border, |&d| (self.from_stored)(d));
            let v = if F == 0 {
                dt
            } else if depth_compare(F, at(r, k).clamp(0.0, 1.0), dt) {
                1.0
            } else {
                0.0
            };
            *o = self.mode.expand([v, v, v, v]);
        }
    }
}

/// ARB_shadow's comparison of the reference r with the texel's depth (TEXTURE_COMPARE_FUNC).
#[inline(always)]
fn depth_compare(func: GLenum, rref: f32, dt: f32) -> bool {
    match func {
        GL_LEQUAL => rref <= dt,
        GL_GEQUAL => rref >= dt,
        GL_LESS => rref < dt,
        GL_GREATER => rref > dt,
        GL_EQUAL => rref == dt,
        GL_NOTEQUAL => rref != dt,
        GL_ALWAYS => true,
        _ => false,
    }
}

/// One level of a [`FastPick`].
#[derive(Clone, Copy, Debug)]
pub struct FastLevel<'a> {
    w: i32,
    h: i32,
    tx: &'a [[u8; 4]],
    /// The image's base format: which of the stored channels (expanded as table 3.21,
    /// `store_color`) are copies or constants, which the AVX2 kernel then filters once.
    base: BaseFormat,
}

/// What [`Sampler::sample`] does at one λ on the fast path, decided once per triangle.
#[derive(Clone, Copy, Debug)]
pub struct FastPick<'a> {
    /// LINEAR (else NEAREST) within each level.
    pub linear: bool,
    /// REPEAT (else CLAMP_TO_EDGE's filters) for s and t.
    pub repeat: [bool; 2],
    /// Bilinear weights in 8-bit fixed point (`SOFTGL_QUALITY=fast`), as
    /// [`Sampler::sample`] then filters.
    fixed: bool,
    first: FastLevel<'a>,
    /// The second level of a LINEAR mipmap filter and its weight.
    second: Option<(FastLevel<'a>, f32)>,
    /// A wrap other than REPEAT and CLAMP_TO_EDGE on an axis (`edge` and `mirror`
    /// then say what it takes).
    special: bool,
    /// MIRRORED_REPEAT: the coordinate folded into [0, 1] (as `mirror`), then
    /// CLAMP_TO_EDGE's filters, which is what `wrap_nearest` and `wrap_linear` do.
    mirror: [bool; 2],
    /// CLAMP (LINEAR) and CLAMP_TO_BORDER: the range [lo, hi] of coordinates where the
    /// result is CLAMP_TO_EDGE's (no border texel in the filter); outside it the
    /// fragment goes through the general path. None where the axis needs no test.
    edge: [Option<(f32, f32)>; 2],
    smp: &'a Sampler,
}

/// Levels of a fast-path texture (4096² has 13).
const FAST_LEVELS: usize = 16;

/// A fast-path [`Sampler`]'s levels, from [`Sampler::fast_levels`].
#[derive(Clone, Copy, Debug)]
pub struct FastLevels<'a> {
    smp: &'a Sampler,
    list: &'a [Level],
    /// q − level base: the index of the last level.
    last: usize,
}

impl<'a> FastLevels<'a> {
    /// REPEAT (else CLAMP_TO_EDGE) for s and t, as every pick's `repeat`.
    pub fn repeat(&self) -> [bool; 2] {
        [self.smp.wrap[0] == GL_REPEAT, self.smp.wrap[1] == GL_REPEAT]
    }

    /// [`Sampler::fast_pick`]: the choices [`Sampler::sample`] makes at `lambda`, once.
    #[inline(always)]
    pub fn pick(&self, lambda: f32) -> Option<FastPick<'a>> {
        let smp = self.smp;
        let (f, d1, second) = choose_levels(smp, self.last, lambda);
        let second = match second {
            Some((d2, fr)) => Some((self.level(d2)?, fr)),
            None => None,
        };
        Some(FastPick::new(smp, f, self.level(d1)?, second))
    }

    #[inline(always)]
    fn level(&self, d: usize) -> Option<FastLevel<'a>> {
        self.list.get(d).and_then(fast_level)
    }

    /// [`FastLevels::pick`] and its sample at each fragment's own λ, for a span: the
    /// fragments split into runs that read the same levels with the same filter, each
    /// run sampled a level at a time by [`FastPick::sample_span`] and the second level
    /// blended in with each fragment's weight — the values of the per-fragment pick.
    pub fn sample_span(&self, s: &[f32], t: &[f32], lambda: &[f32], out: &mut [[f32; 4]]) {
        let args = (self, (s, t, lambda), out);
        crate::simd::dispatch(args, levels_span_body, levels_span_avx2)
    }

    #[inline(always)]
    fn sample_span_in(&self, s: &[f32], t: &[f32], lambda: &[f32], out: &mut [[f32; 4]]) {
        let n = out.len().min(s.len()).min(t.len()).min(lambda.len());
        let smp = self.smp;
        let mut frs = [0.0f32; SPAN];
        let mut i = 0;
        while i < n {
            let (f, d1, sec) = choose_levels(smp, self.last, lambda[i]);
            let d2 = sec.map(|(d, _)| d);
            frs[0] = sec.map_or(0.0, |(_, fr)| fr);
            let mut j = i + 1;
            while j < n && j - i < SPAN {
                let (g, e1, sec_j) = choose_levels(smp, self.last, lambda[j]);
                if g != f || e1 != d1 || sec_j.map(|(d, _)| d) != d2 {
                    break;
                }
                frs[j - i] = sec_j.map_or(0.0, |(_, fr)| fr);
                j += 1;
            }
            let (run_s, run_t, run) = (&s[i..j], &t[i..j], &mut out[i..j]);
            let levels = (self.level(d1), d2.map(|d| self.level(d)));
            match levels {
                (Some(l1), None) => {
                    FastPick::new(smp, f, l1, None).sample_span_dyn_in(run_s, run_t, run)
                }
                (Some(l1), Some(Some(l2))) => {
                    FastPick::new(smp, f, l1, None).sample_span_dyn_in(run_s, run_t, run);
                    // The second level a few fragments at a time (a small scratch).
                    let p2 = FastPick::new(smp, f, l2, None);
                    let mut tmp = [[0.0f32; 4]; 16];
                    let chunks = run
                        .chunks_mut(16)
                        .zip(run_s.chunks(16).zip(run_t.chunks(16)));
                    for (k, (run, (cs, ct))) in chunks.enumerate() {
                        let tmp = &mut tmp[..run.len()];
                        p2.sample_span_dyn_in(cs, ct, tmp);
                        let frs = &frs[16 * k..];
                        for ((o, t2), &fr) in run.iter_mut().zip(tmp.iter()).zip(frs) {
                            *o = mix_levels(*o, *t2, fr);
                        }
                    }
                }
                // A level beyond the gathered ones (never: d ≤ last): the sampler.
                _ => {
                    for k in i..j {
                        out[k] = smp.sample(s[k], t[k], 0.0, lambda[k]);
                    }
                }
            }
            i = j;
        }
    }
}

/// A level of the fast path: colour texels only.
#[inline(always)]
fn fast_level(lv: &Level) -> Option<FastLevel<'_>> {
    let Texels::Color(tx) = &lv.img.texels else {
        return None;
    };
    Some(FastLevel {
        w: lv.w.max(1),
        h: lv.h.max(1),
        tx,
        base: lv.img.base,
    })
}

/// The level choice [`Sampler::sample`] makes at `lambda` on the fast path, with
/// `last` the index of the last level (q − level base): the filter within a level,
/// the first level's index and the second's with its weight (LINEAR mipmap filters).
#[inline(always)]
fn choose_levels(smp: &Sampler, last: usize, lambda: f32) -> (Filter, usize, Option<(usize, f32)>) {
    let lambda = if lambda.is_nan() { smp.lod_min } else { lambda };
    if lambda <= smp.c {
        return (filter_of(smp.mag_filter), 0, None);
    }
    match smp.min_filter {
        GL_NEAREST | GL_LINEAR => (filter_of(smp.min_filter), 0, None),
        GL_NEAREST_MIPMAP_NEAREST => (Filter::Nearest, smp.nearest_level(lambda), None),
        GL_LINEAR_MIPMAP_NEAREST => (Filter::Linear, smp.nearest_level(lambda), None),
        _ => {
            let f = if smp.min_filter == GL_NEAREST_MIPMAP_LINEAR {
                Filter::Nearest
            } else {
                Filter::Linear
            };
            // Equations 3.24 and 3.25 as `linear_levels` in f64, in f32: here
            // λ > c ≥ 0 (or NaN), so ⌊base + λ⌋ − base is λ truncated, and
            // base + λ ≥ q is λ ≥ q − base.
            let d1 = if lambda >= last as f32 {
                last
            } else {
                (lambda as usize).min(last)
            };
            let d2 = (d1 + 1).min(last);
            let second = (d1 != d2).then(|| (d2, lambda - floor_f32(lambda)));
            (f, d1, second)
        }
    }
}

impl<'a> FastPick<'a> {
    /// The pick of `smp`: filter `f` within the levels `first` and `second` (with its
    /// weight), and what the wrap modes need.
    fn new(
        smp: &'a Sampler,
        f: Filter,
        first: FastLevel<'a>,
        second: Option<(FastLevel<'a>, f32)>,
    ) -> FastPick<'a> {
        let linear = f == Filter::Linear;
        // REPEAT and CLAMP_TO_EDGE (the common case, a pick per span): nothing to work
        // out before the filters.
        let (mirror, edge) = if smp.simple_wraps {
            ([false; 2], [None; 2])
        } else {
            Self::special_wraps(smp, linear, &first, &second)
        };
        FastPick {
            linear,
            repeat: [smp.wrap[0] == GL_REPEAT, smp.wrap[1] == GL_REPEAT],
            fixed: smp.fixed_weights,
            first,
            second,
            special: mirror != [false; 2] || edge != [None; 2],
            mirror,
            edge,
            smp,
        }
    }

    /// What CLAMP, CLAMP_TO_BORDER and MIRRORED_REPEAT need of a pick: which axes fold,
    /// and each axis's edge band.
    #[allow(clippy::type_complexity)]
    fn special_wraps(
        smp: &Sampler,
        linear: bool,
        first: &FastLevel<'_>,
        second: &Option<(FastLevel<'_>, f32)>,
    ) -> ([bool; 2], [Option<(f32, f32)>; 2]) {
        // The smallest level read sets the edge band (half its texel).
        let n = |axis: usize| {
            let size = |l: &FastLevel<'_>| if axis == 0 { l.w } else { l.h };
            second.map_or(size(first), |(l2, _)| size(first).min(size(&l2)))
        };
        let edge = std::array::from_fn(|axis| {
            let half = 0.5 / n(axis) as f32;
            match (smp.wrap[axis], linear) {
                (GL_CLAMP | GL_CLAMP_TO_BORDER, true) => Some((half, 1.0 - half)),
                // NEAREST with CLAMP_TO_BORDER reads the border outside [0, 1).
                (GL_CLAMP_TO_BORDER, false) => Some((0.0, 1.0f32.next_down())),
                _ => None,
            }
        });
        let mirror = [0, 1].map(|a| smp.wrap[a] == GL_MIRRORED_REPEAT);
        (mirror, edge)
    }

    /// A fragment in the border band of CLAMP or CLAMP_TO_BORDER (coordinates finite):
    /// the wrap rules of `wrap_nearest` and `wrap_linear` in f32, texels outside the
    /// level read as the border colour, filtered as [`bilerp`] filters.
    #[inline(never)]
    fn border_sample(&self, s: f32, t: f32) -> [f32; 4] {
        let fold = |v: f32, m: bool| if m { mirror_f32(v) } else { v };
        let (s, t) = (fold(s, self.mirror[0]), fold(t, self.mirror[1]));
        let t1 = self.border_level(&self.first, s, t);
        match &self.second {
            None => t1,
            Some((l2, fr)) => {
                let t2 = self.border_level(l2, s, t);
                mix_levels(t1, t2, *fr)
            }
        }
    }

    fn border_level(&self, l: &FastLevel<'_>, s: f32, t: f32) -> [f32; 4] {
        const INV: f32 = 1.0 / 255.0;
        let (w, h) = (l.w.max(1), l.h.max(1));
        let border = self.smp.border.map(|c| c * 255.0);
        let fetch = |i: i32, j: i32| -> [f32; 4] {
            if (0..w).contains(&i) && (0..h).contains(&j) {
                let k = j as usize * w as usize + i as usize;
                l.tx.get(k).map_or(border, |p| p.map(|c| c as f32))
            } else {
                border
            }
        };
        let [ws, wt] = [self.smp.wrap[0], self.smp.wrap[1]];
        if self.linear {
            let (i0, i1, a) = border_linear(ws, s, w);
            let (j0, j1, b) = border_linear(wt, t, h);
            let [t00, t10, t01, t11] = [fetch(i0, j0), fetch(i1, j0), fetch(i0, j1), fetch(i1, j1)];
            std::array::from_fn(|c| {
                let r0 = t00[c] + a * (t10[c] - t00[c]);
                let r1 = t01[c] + a * (t11[c] - t01[c]);
                (r0 + b * (r1 - r0)) * INV
            })
        } else {
            fetch(border_nearest(ws, s, w), border_nearest(wt, t, h)).map(|c| c * INV)
        }
    }

    /// The special wraps' step before the filters: (s, t) folded where MIRRORED_REPEAT,
    /// or None where the border may weigh in ([`FastPick::border_sample`]).
    #[inline(always)]
    fn special_coords(&self, s: f32, t: f32) -> Option<(f32, f32)> {
        let fold = |v: f32, m: bool| if m { mirror_f32(v) } else { v };
        let (s, t) = (fold(s, self.mirror[0]), fold(t, self.mirror[1]));
        let inside = |v: f32, e: Option<(f32, f32)>| e.is_none_or(|(lo, hi)| v >= lo && v <= hi);
        (inside(s, self.edge[0]) && inside(t, self.edge[1])).then_some((s, t))
    }

    /// [`Sampler::sample`] at (s, t) for the λ of the pick: the same value, with the
    /// filter and wrap modes as constants (`LINEAR` = `self.linear`, `RS`, `RT` =
    /// `self.repeat`).
    #[inline(always)]
    #[allow(clippy::needless_range_loop)]
    pub fn sample<const LINEAR: bool, const RS: bool, const RT: bool>(
        &self,
        s: f32,
        t: f32,
    ) -> [f32; 4] {
        let fin = |v: f32| if v.is_finite() { v } else { 0.0 };
        let (s, t) = (fin(s), fin(t));
        let (s, t) = if self.special {
            match self.special_coords(s, t) {
                Some(st) => st,
                None => return self.border_sample(s, t),
            }
        } else {
            (s, t)
        };
        let f = if LINEAR {
            Filter::Linear
        } else {
            Filter::Nearest
        };
        let wrap = |repeat: bool| if repeat { GL_REPEAT } else { GL_CLAMP_TO_EDGE };
        let at = |l: &FastLevel<'_>| {
            if LINEAR && self.fixed {
                fixed_filter(l.w, l.h, l.tx, wrap(RS), wrap(RT), s, t)
            } else {
                fast_filter(f, l.w, l.h, l.tx, wrap(RS), wrap(RT), s, t)
            }
        };
        let t1 = at(&self.first);
        match &self.second {
            None => t1,
            Some((l2, fr)) => mix_levels(t1, at(l2), *fr),
        }
    }

    /// [`FastPick::sample_span`] with the filter and wraps of the pick.
    pub fn sample_span_dyn(&self, s: &[f32], t: &[f32], out: &mut [[f32; 4]]) {
        crate::simd::dispatch((self, (s, t), out), pick_span_body, pick_span_avx2)
    }

    #[inline(always)]
    fn sample_span_dyn_in(&self, s: &[f32], t: &[f32], out: &mut [[f32; 4]]) {
        match (self.linear, self.repeat) {
            (false, [false, false]) => self.sample_span::<false, false, false>(s, t, out),
            (false, [false, true]) => self.sample_span::<false, false, true>(s, t, out),
            (false, [true, false]) => self.sample_span::<false, true, false>(s, t, out),
            (false, [true, true]) => self.sample_span::<false, true, true>(s, t, out),
            (true, [false, false]) => self.sample_span::<true, false, false>(s, t, out),
            (true, [false, true]) => self.sample_span::<true, false, true>(s, t, out),
            (true, [true, false]) => self.sample_span::<true, true, false>(s, t, out),
            (true, [true, true]) => self.sample_span::<true, true, true>(s, t, out),
        }
    }

    /// [`FastPick::sample`] at every (s[i], t[i]) of a span, into `out[i]`: the same
    /// values, a stage at a time (coordinates and texel addresses of the whole span,
    /// then the fetches and filters, the second level's blended in as it is fetched)
    /// so that the coordinate arithmetic runs 4 fragments at once. `out.len()`
    /// fragments (at most those of `s` and `t`).
    #[inline(always)]
    pub fn sample_span<const LINEAR: bool, const RS: bool, const RT: bool>(
        &self,
        s: &[f32],
        t: &[f32],
        out: &mut [[f32; 4]],
    ) {
        // The scratch arrays hold a tile's row; a longer span goes by rows.
        let chunks = out.chunks_mut(SPAN).zip(s.chunks(SPAN).zip(t.chunks(SPAN)));
        for (out, (s0, t0)) in chunks {
            let n = out.len().min(s0.len()).min(t0.len());
            let (out, s, t) = (&mut out[..n], &s0[..n], &t0[..n]);
            if self.special {
                self.special_span::<LINEAR, RS, RT>(s, t, out);
            } else {
                self.levels_span::<LINEAR, RS, RT>(s, t, out);
            }
        }
    }

    /// The pick's one or two levels over at most [`SPAN`] fragments: the first level's
    /// texel, blended with the second's as it is fetched.
    #[inline(always)]
    fn levels_span<const LINEAR: bool, const RS: bool, const RT: bool>(
        &self,
        s: &[f32],
        t: &[f32],
        out: &mut [[f32; 4]],
    ) {
        if LINEAR && !self.fixed {
            linear_span::<RS, RT>((&self.first, self.second.as_ref(), s, t, out));
            return;
        }
        let set = |o: &mut [f32; 4], c: [f32; 4]| *o = c;
        level_span::<LINEAR, RS, RT>(&self.first, self.fixed, s, t, out, set);
        if let Some((l2, fr)) = &self.second {
            let fr = *fr;
            let blend = |o: &mut [f32; 4], t2: [f32; 4]| *o = mix_levels(*o, t2, fr);
            level_span::<LINEAR, RS, RT>(l2, self.fixed, s, t, out, blend);
        }
    }

    /// [`FastPick::sample_span`] for the special wraps (at most [`SPAN`] fragments):
    /// coordinates folded for the whole span, the span's filters on them, then the
    /// fragments in a border band redone.
    #[inline(never)]
    fn special_span<const LINEAR: bool, const RS: bool, const RT: bool>(
        &self,
        s0: &[f32],
        t0: &[f32],
        out: &mut [[f32; 4]],
    ) {
        let n = out.len().min(s0.len()).min(t0.len()).min(SPAN);
        let out = &mut out[..n];
        let (mut fs, mut ft) = ([0.0f32; SPAN], [0.0f32; SPAN]);
        let mut band = [false; SPAN];
        let fin = |v: f32| if v.is_finite() { v } else { 0.0 };
        for i in 0..n {
            match self.special_coords(fin(s0[i]), fin(t0[i])) {
                Some((a, b)) => (fs[i], ft[i]) = (a, b),
                None => band[i] = true,
            }
        }
        self.levels_span::<LINEAR, RS, RT>(&fs[..n], &ft[..n], out);
        for i in (0..n).filter(|&i| band[i]) {
            out[i] = self.border_sample(fin(s0[i]), fin(t0[i]));
        }
    }
}

/// The blend of a LINEAR mipmap filter's two levels (section 3.8.9):
/// (1 − frac λ)·τ1 + frac λ·τ2 channel by channel, in a plain loop (LLVM makes it one
/// 4-wide operation).
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn mix_levels(t1: [f32; 4], t2: [f32; 4], fr: f32) -> [f32; 4] {
    let mut out = [0.0f32; 4];
    for c in 0..4 {
        out[c] = (1.0 - fr) * t1[c] + fr * t2[c];
    }
    out
}

/// The most fragments [`FastPick::sample_span`] takes at once (a tile's row).
const SPAN: usize = crate::framebuffer::TILE;

/// [`linear_span`]'s arguments: the first level, the second with its weight (LINEAR
/// mipmap filters), s, t and the texels out.
type LinearArgs<'a, 'b> = (
    &'a FastLevel<'b>,
    Option<&'a (FastLevel<'b>, f32)>,
    &'a [f32],
    &'a [f32],
    &'a mut [[f32; 4]],
);

/// LINEAR filtering of level `l` at (s[i], t[i]) into `out[i]` (REPEAT or CLAMP_TO_EDGE
/// by `RS`, `RT`; full-precision weights), mixed with the second level's by its weight
/// where there is one: [`linear8::linear_level`] at the AVX2 level, else
/// [`linear_level_scalar`]. The two give the same bits.
#[inline(always)]
fn linear_span<const RS: bool, const RT: bool>(args: LinearArgs<'_, '_>) {
    #[cfg(target_arch = "x86_64")]
    crate::simd::dispatch(
        args,
        linear_level_scalar::<RS, RT>,
        linear8::linear_level::<RS, RT>,
    );
    #[cfg(not(target_arch = "x86_64"))]
    linear_level_scalar::<RS, RT>(args);
}

/// [`linear_span`] without explicit SIMD: [`level_span`]'s LINEAR filter of the first
/// level, the second's blended in as it is fetched.
fn linear_level_scalar<const RS: bool, const RT: bool>((l, second, s, t, out): LinearArgs<'_, '_>) {
    let set = |o: &mut [f32; 4], c: [f32; 4]| *o = c;
    level_span::<true, RS, RT>(l, false, s, t, out, set);
    if let Some((l2, fr)) = second {
        let fr = *fr;
        let blend = |o: &mut [f32; 4], t2: [f32; 4]| *o = mix_levels(*o, t2, fr);
        level_span::<true, RS, RT>(l2, false, s, t, out, blend);
    }
}

/// One level of [`FastPick::sample_span`]: `then(&mut out[i], texel)` with
/// `fast_filter`'s (or `fixed_filter`'s) texel at each (s[i], t[i]) (at most
/// [`SPAN`]), the address arithmetic in a loop of its own.
#[inline(always)]
fn level_span<const LINEAR: bool, const RS: bool, const RT: bool>(
    l: &FastLevel<'_>,
    fixed: bool,
    s: &[f32],
    t: &[f32],
    out: &mut [[f32; 4]],
    then: impl Fn(&mut [f32; 4], [f32; 4]),
) {
    let fin = |v: f32| if v.is_finite() { v } else { 0.0 };
    let wrap = |repeat: bool| if repeat { GL_REPEAT } else { GL_CLAMP_TO_EDGE };
    let (ws, wt) = (wrap(RS), wrap(RT));
    let (w, h, tx) = (l.w.max(1), l.h.max(1), l.tx);
    // The texel at an address: within the level by the wraps' clamps (the fallback
    // only keeps a bad index from panicking).
    let texel = |k: u32| tx.get(k as usize).copied().unwrap_or([0; 4]);
    let addr = |i: i32, j: i32| (j as u32).wrapping_mul(w as u32).wrapping_add(i as u32);
    const INV: f32 = 1.0 / 255.0;
    let n = out.len();
    if !LINEAR {
        let mut k = [0u32; SPAN];
        let frags = k[..n].iter_mut().zip(s).zip(t);
        if (w as u32).is_power_of_two() {
            // j·w as a shift: SSE2 has no 4-wide 32-bit multiply.
            let sh = w.trailing_zeros();
            for ((k, &s), &t) in frags {
                let (i, j) = (fast_nearest(ws, fin(s), w), fast_nearest(wt, fin(t), h));
                *k = ((j as u32) << sh).wrapping_add(i as u32);
            }
        } else {
            for ((k, &s), &t) in frags {
                *k = addr(fast_nearest(ws, fin(s), w), fast_nearest(wt, fin(t), h));
            }
        }
        for (o, &k) in out.iter_mut().zip(&k[..n]) {
            then(o, texel(k).map(|c| c as f32 * INV));
        }
        return;
    }
    // Eight fragments a step (small arrays the compiler keeps in registers, where a
    // whole span's were zeroed in memory each call): the four texels' addresses and
    // the two weights of each, then two fragments at a time (`bilerp2`: one 8-lane
    // operation a step with AVX2), the odd last one alone.
    const STEP: usize = 8;
    for c0 in (0..n).step_by(STEP) {
        let m = (n - c0).min(STEP);
        let mut k = [[0u32; 4]; STEP];
        let mut ab = [[0.0f32; 2]; STEP];
        let frags = k[..m]
            .iter_mut()
            .zip(ab[..m].iter_mut())
            .zip(s[c0..c0 + m].iter().zip(&t[c0..c0 + m]));
        macro_rules! addresses {
            ($linear:ident) => {
                for ((k, ab), (&s, &t)) in frags {
                    let (i0, i1, a) = $linear(ws, fin(s), w);
                    let (j0, j1, b) = $linear(wt, fin(t), h);
                    *k = [addr(i0, j0), addr(i1, j0), addr(i0, j1), addr(i1, j1)];
                    *ab = [a, b];
                }
            };
        }
        if fixed {
            addresses!(fast_linear_8bit);
        } else {
            addresses!(fast_linear);
        }
        let out = &mut out[c0..c0 + m];
        for p in 0..m / 2 {
            let (i, j) = (2 * p, 2 * p + 1);
            let (ki, kj) = (k[i], k[j]);
            let t = [
                texel(ki[0]),
                texel(ki[1]),
                texel(ki[2]),
                texel(ki[3]),
                texel(kj[0]),
                texel(kj[1]),
                texel(kj[2]),
                texel(kj[3]),
            ];
            let [oi, oj] = bilerp2(t, [ab[i][0], ab[j][0]], [ab[i][1], ab[j][1]]);
            then(&mut out[i], oi);
            then(&mut out[j], oj);
        }
        if m % 2 == 1 {
            let (i, [a, b]) = (m - 1, ab[m - 1]);
            let ki = k[i];
            then(
                &mut out[i],
                bilerp(
                    [texel(ki[0]), texel(ki[1]), texel(ki[2]), texel(ki[3])],
                    a,
                    b,
                ),
            );
        }
    }
}

/// [`bilerp`] of two fragments (texels `t[0..4]` and `t[4..8]`, weights `a[k]`, `b[k]`)
/// with the channels of both in one 8-lane array: the same IEEE operations per channel
/// in the same order as `bilerp`, so the same bits, at half the operations where the
/// lanes are 8 wide.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn bilerp2(t: [[u8; 4]; 8], a: [f32; 2], b: [f32; 2]) -> [[f32; 4]; 2] {
    const INV: f32 = 1.0 / 255.0;
    // Corner c of fragment f in lanes 4f..4f + 4 of row c.
    let mut tf = [[0.0f32; 8]; 4];
    for c in 0..4 {
        for f in 0..2 {
            for ch in 0..4 {
                tf[c][4 * f + ch] = t[4 * f + c][ch] as f32;
            }
        }
    }
    let (mut wa, mut wb) = ([0.0f32; 8], [0.0f32; 8]);
    for l in 0..8 {
        wa[l] = a[l / 4];
        wb[l] = b[l / 4];
    }
    let [t00, t10, t01, t11] = tf;
    let mut out = [0.0f32; 8];
    for l in 0..8 {
        let r0 = t00[l] + wa[l] * (t10[l] - t00[l]);
        let r1 = t01[l] + wa[l] * (t11[l] - t01[l]);
        out[l] = (r0 + wb[l] * (r1 - r0)) * INV;
    }
    [
        [out[0], out[1], out[2], out[3]],
        [out[4], out[5], out[6], out[7]],
    ]
}

type LevelsSpanArgs<'a, 'b> = (
    &'a FastLevels<'b>,
    (&'a [f32], &'a [f32], &'a [f32]),
    &'a mut [[f32; 4]],
);

#[inline(always)]
fn levels_span_body((levels, (s, t, lambda), out): LevelsSpanArgs<'_, '_>) {
    levels.sample_span_in(s, t, lambda, out)
}
crate::avx2_twin!(fn levels_span_avx2(a: LevelsSpanArgs<'_, '_>) -> () = levels_span_body;);

type PickSpanArgs<'a, 'b> = (&'a FastPick<'b>, (&'a [f32], &'a [f32]), &'a mut [[f32; 4]]);

#[inline(always)]
fn pick_span_body((pick, (s, t), out): PickSpanArgs<'_, '_>) {
    pick.sample_span_dyn_in(s, t, out)
}
crate::avx2_twin!(fn pick_span_avx2(a: PickSpanArgs<'_, '_>) -> () = pick_span_body;);

fn filter_of(f: GLenum) -> Filter {
    if f == GL_NEAREST {
        Filter::Nearest
    } else {
        Filter::Linear
    }
}

/// Table 3.20: the face a direction selects and how its sc, tc and ma come from
/// (rx, ry, rz) — as (face, [index, sign] of sc, [index, sign] of tc, index of the
/// major axis). Ties prefer X, then Y.
fn cube_axes(rx: f32, ry: f32, rz: f32) -> (usize, [(usize, f32); 2], usize) {
    let (ax, ay, az) = (rx.abs(), ry.abs(), rz.abs());
    if ax >= ay && ax >= az {
        if rx >= 0.0 {
            (0, [(2, -1.0), (1, -1.0)], 0)
        } else {
            (1, [(2, 1.0), (1, -1.0)], 0)
        }
    } else if ay >= az {
        if ry >= 0.0 {
            (2, [(0, 1.0), (2, 1.0)], 1)
        } else {
            (3, [(0, 1.0), (2, -1.0)], 1)
        }
    } else if rz >= 0.0 {
        (4, [(0, 1.0), (1, -1.0)], 2)
    } else {
        (5, [(0, -1.0), (1, -1.0)], 2)
    }
}

/// Table 3.20 and the (s, t) of section 3.8.6: s = ½(sc/|ma| + 1), t = ½(tc/|ma| + 1).
fn cube_face(rx: f32, ry: f32, rz: f32) -> (usize, f32, f32, f32) {
    let r = [rx, ry, rz];
    let (face, [(si, ss), (ti, ts)], mi) = cube_axes(rx, ry, rz);
    let ma = r[mi].abs();
    if ma == 0.0 {
        return (face, 0.5, 0.5, 0.0);
    }
    (
        face,
        0.5 * (ss * r[si] / ma + 1.0),
        0.5 * (ts * r[ti] / ma + 1.0),
        0.0,
    )
}

/// log2 x for the level of detail, in safe code LLVM vectorizes: x = 2^e·m with m in
/// [√½, √2), log2 m = (2/ln 2)·atanh z with z = (m − 1)/(m + 1), |z| ≤ 0.172, by its
/// series to z⁷ (the rest is below 5e-8). Within 1e-7 of log2 plus an ulp of the
/// result for positive finite x (subnormals give about −127, which only ever means
/// magnification); +∞ for +∞, −∞ for 0, negative values and NaN (λ's MIN_LOD).
#[inline(always)]
pub(crate) fn log2_lod(x: f32) -> f32 {
    const SQRT_HALF: u32 = 0x3f35_04f3;
    const C1: f32 = 2.885_39; // 2/ln 2
    const C3: f32 = 0.961_796_7; // (2/ln 2)/3
    const C5: f32 = 0.577_078; // (2/ln 2)/5
    const C7: f32 = 0.412_198_6; // (2/ln 2)/7
    let adj = x.to_bits().wrapping_sub(SQRT_HALF);
    let e = (adj as i32 >> 23) as f32;
    let m = f32::from_bits((adj & 0x007f_ffff) + SQRT_HALF);
    let z = (m - 1.0) / (m + 1.0);
    let z2 = z * z;
    let l = e + z * (C1 + z2 * (C3 + z2 * (C5 + z2 * C7)));
    if x == f32::INFINITY {
        f32::INFINITY
    } else if x > 0.0 {
        l
    } else {
        f32::NEG_INFINITY
    }
}

/// f64::floor without its libm call: the same value for every input (values of 2^52
/// and beyond are integers already; NaN stays NaN).
#[inline(always)]
fn floor_f64(x: f64) -> f64 {
    if x.abs() < 4_503_599_627_370_496.0 {
        let i = x as i64 as f64;
        if i > x { i - 1.0 } else { i }
    } else {
        x
    }
}

#[inline]
fn frac64(x: f64) -> f64 {
    x - floor_f64(x)
}

/// `wrap_linear` in f32 for [`FastPick::border_sample`]: texel indices (those outside
/// the level read the border) and the weight. MIRRORED_REPEAT coordinates come folded.
#[inline(always)]
fn border_linear(mode: GLenum, s: f32, n: i32) -> (i32, i32, f32) {
    let nf = n as f32;
    let half = 0.5 / nf;
    let u = match mode {
        GL_REPEAT => (s - floor_f32(s)) * nf,
        GL_CLAMP => s.clamp(0.0, 1.0) * nf,
        GL_CLAMP_TO_BORDER => s.clamp(-half, 1.0 + half) * nf,
        _ => s.clamp(half, 1.0 - half) * nf,
    } - 0.5;
    let (fl, i0) = floor_small(u);
    let a = u - fl;
    match mode {
        GL_REPEAT => (i0.rem_euclid(n), (i0 + 1).rem_euclid(n), a),
        GL_CLAMP | GL_CLAMP_TO_BORDER => (i0, i0 + 1, a),
        _ => (i0.clamp(0, n - 1), (i0 + 1).clamp(0, n - 1), a),
    }
}

/// `wrap_nearest` in f32 for [`FastPick::border_sample`].
#[inline(always)]
fn border_nearest(mode: GLenum, s: f32, n: i32) -> i32 {
    match mode {
        GL_CLAMP_TO_BORDER => {
            let h = 0.5 / n as f32;
            let s = s.clamp(-h, 1.0 + h);
            if s == 1.0 {
                n - 1
            } else {
                floor_small(s * n as f32).1.clamp(-1, n)
            }
        }
        GL_REPEAT => fast_nearest(GL_REPEAT, s, n),
        _ => fast_nearest(GL_CLAMP_TO_EDGE, s, n),
    }
}

/// [`mirror`] in f32 (the fast path's coordinates; REPEAT-style rebasing keeps them
/// small).
#[inline(always)]
fn mirror_f32(x: f32) -> f32 {
    let fl = floor_f32(x);
    let f = x - fl;
    // ⌊x⌋ is odd: f32 integers up to 2^24 are exact, and larger x has no fraction.
    if fl.abs() < 16_777_216.0 && (fl as i32) & 1 != 0 {
        1.0 - f
    } else {
        f
    }
}

#[inline]
fn mirror(x: f64) -> f64 {
    let fl = floor_f64(x);
    let f = x - fl;
    if (fl as i64) & 1 == 0 { f } else { 1.0 - f }
}

/// NEAREST texel index along one axis of size `n` (equations 3.19–3.21 after the wrap
/// mode's clamp of section 3.8.7). May return −1 or `n` (border texels) for CLAMP_TO_BORDER.
fn wrap_nearest(mode: GLenum, s: f32, n: i32) -> i32 {
    let n = n.max(1);
    let nf = n as f64;
    let s = s as f64;
    let i = match mode {
        GL_REPEAT => return (floor_f64(frac64(s) * nf) as i64).rem_euclid(n as i64) as i32,
        GL_CLAMP => {
            let s = s.clamp(0.0, 1.0);
            floor_f64(s * nf) as i64
        }
        GL_CLAMP_TO_BORDER => {
            let h = 0.5 / nf;
            let s = s.clamp(-h, 1.0 + h);
            if s == 1.0 {
                n as i64 - 1
            } else {
                floor_f64(s * nf) as i64
            }
        }
        GL_MIRRORED_REPEAT => floor_f64(mirror(s) * nf) as i64,
        _ => floor_f64(s * nf) as i64, // CLAMP_TO_EDGE
    };
    match mode {
        GL_CLAMP_TO_BORDER => i.clamp(-1, n as i64) as i32,
        _ => i.clamp(0, n as i64 - 1) as i32,
    }
}

/// LINEAR texel pair and weight along one axis (section 3.8.8): (i0, i1, α) with
/// τ = (1 − α)τ_i0 + ατ_i1. CLAMP and CLAMP_TO_BORDER may return −1 or n (border
/// texels); CLAMP_TO_BORDER's i1 may be n + 1 with α = 0.
fn wrap_linear(mode: GLenum, s: f32, n: i32) -> (i32, i32, f32) {
    let n = n.max(1);
    let nf = n as f64;
    let s = s as f64;
    let half = 0.5 / nf;
    let u = match mode {
        GL_REPEAT => frac64(s) * nf,
        GL_CLAMP => s.clamp(0.0, 1.0) * nf,
        GL_CLAMP_TO_BORDER => s.clamp(-half, 1.0 + half) * nf,
        GL_MIRRORED_REPEAT => mirror(s).clamp(half, 1.0 - half) * nf,
        _ => s.clamp(half, 1.0 - half) * nf, // CLAMP_TO_EDGE
    };
    let x = u - 0.5;
    let fl = floor_f64(x);
    let a = (x - fl) as f32;
    let i0 = fl as i64;
    let n64 = n as i64;
    match mode {
        GL_REPEAT => (
            i0.rem_euclid(n64) as i32,
            (i0 + 1).rem_euclid(n64) as i32,
            a,
        ),
        GL_CLAMP | GL_CLAMP_TO_BORDER => (
            i0.clamp(-1, n64) as i32,
            (i0 + 1).clamp(-1, n64 + 1) as i32,
            a,
        ),
        _ => (
            i0.clamp(0, n64 - 1) as i32,
            (i0 + 1).clamp(0, n64 - 1) as i32,
            a,
        ),
    }
}

/// The unnormalized coordinate u of a rectangle texture of size `n` after the wrap
/// mode's clamp (ARB_texture_rectangle 3.8.7): CLAMP to [0, n], CLAMP_TO_BORDER to
/// [−½, n + ½], CLAMP_TO_EDGE (and anything else) to [½, n − ½].
fn rect_clamp(mode: GLenum, s: f32, n: i32) -> f64 {
    let nf = n as f64;
    let s = s as f64;
    match mode {
        GL_CLAMP => s.clamp(0.0, nf),
        GL_CLAMP_TO_BORDER => s.clamp(-0.5, nf + 0.5),
        _ => s.clamp(0.5, nf - 0.5),
    }
}

/// NEAREST texel index along one axis of a rectangle texture: floor(u), with u = n
/// (reached by CLAMP) giving n − 1; CLAMP_TO_BORDER may give −1 or n (border texels).
fn rect_nearest(mode: GLenum, s: f32, n: i32) -> i32 {
    let n = n.max(1);
    let i = floor_f64(rect_clamp(mode, s, n)) as i64;
    match mode {
        GL_CLAMP_TO_BORDER => i.clamp(-1, n as i64) as i32,
        _ => i.clamp(0, n as i64 - 1) as i32,
    }
}

/// LINEAR texel pair and weight along one axis of a rectangle texture, as
/// [`wrap_linear`] does with u = s·n: CLAMP and CLAMP_TO_BORDER reach the border
/// texels −1 and n (CLAMP_TO_BORDER's i1 may be n + 1 with α = 0).
fn rect_linear(mode: GLenum, s: f32, n: i32) -> (i32, i32, f32) {
    let n = n.max(1);
    let x = rect_clamp(mode, s, n) - 0.5;
    let fl = floor_f64(x);
    let a = (x - fl) as f32;
    let (i0, n64) = (fl as i64, n as i64);
    match mode {
        GL_CLAMP | GL_CLAMP_TO_BORDER => (
            i0.clamp(-1, n64) as i32,
            (i0 + 1).clamp(-1, n64 + 1) as i32,
            a,
        ),
        _ => (
            i0.clamp(0, n64 - 1) as i32,
            (i0 + 1).clamp(0, n64 - 1) as i32,
            a,
        ),
    }
}

/// The fast path: 2D colour level without border, REPEAT or CLAMP_TO_EDGE, in f32.
#[inline(always)]
#[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
fn fast_filter(
    f: Filter,
    w: i32,
    h: i32,
    tx: &[[u8; 4]],
    ws: GLenum,
    wt: GLenum,
    s: f32,
    t: f32,
) -> [f32; 4] {
    let (w, h) = (w.max(1), h.max(1));
    let texel = |i: i32, j: i32| -> [u8; 4] {
        let idx = j as usize * w as usize + i as usize;
        tx.get(idx).copied().unwrap_or([0; 4])
    };
    const INV: f32 = 1.0 / 255.0;
    match f {
        Filter::Nearest => {
            let i = fast_nearest(ws, s, w);
            let j = fast_nearest(wt, t, h);
            texel(i, j).map(|c| c as f32 * INV)
        }
        Filter::Linear => {
            let (i0, i1, a) = fast_linear(ws, s, w);
            let (j0, j1, b) = fast_linear(wt, t, h);
            bilerp(
                [texel(i0, j0), texel(i1, j0), texel(i0, j1), texel(i1, j1)],
                a,
                b,
            )
        }
    }
}

/// The bilinear blend of texels t00, t10, t01, t11 with weight `a` along s and `b`
/// along t, scaled to [0, 1]. Kept out of line: alone, LLVM makes each step one 4-wide
/// operation (the same IEEE operations, in the same order, as per channel); inlined
/// into the span loops it was scheduled channel by channel, at twice the instructions.
#[inline(never)]
#[allow(clippy::needless_range_loop)]
fn bilerp(t: [[u8; 4]; 4], a: f32, b: f32) -> [f32; 4] {
    const INV: f32 = 1.0 / 255.0;
    // Plain loops, not map(): those LLVM may leave as calls.
    let mut tf = [[0.0f32; 4]; 4];
    for (o, p) in tf.iter_mut().zip(&t) {
        for (o, &c) in o.iter_mut().zip(p) {
            *o = c as f32;
        }
    }
    let [t00, t10, t01, t11] = tf;
    let mut out = [0.0f32; 4];
    for c in 0..4 {
        let r0 = t00[c] + a * (t10[c] - t00[c]);
        let r1 = t01[c] + a * (t11[c] - t01[c]);
        out[c] = (r0 + b * (r1 - r0)) * INV;
    }
    out
}

/// Bilinear filtering with the weights truncated to 8 bits (as llvmpipe's fixed-point
/// path), for `SOFTGL_QUALITY=fast`: [`bilerp`] of weights that are multiples of
/// 1/256, where every product and sum is exact in f32, is the integer blend
/// (t00·(256 − a) + t10·a)·(256 − b) + (…)·b of 8-bit weights a, b, scaled by
/// 1/(255·65536) (`bilerp_of_8_bit_weights_is_the_integer_blend`).
#[inline(always)]
fn fixed_filter(
    w: i32,
    h: i32,
    tx: &[[u8; 4]],
    ws: GLenum,
    wt: GLenum,
    s: f32,
    t: f32,
) -> [f32; 4] {
    let (w, h) = (w.max(1), h.max(1));
    let at = |i: i32, j: i32| -> [u8; 4] {
        tx.get(j as usize * w as usize + i as usize)
            .copied()
            .unwrap_or([0; 4])
    };
    let (i0, i1, a) = fast_linear_8bit(ws, s, w);
    let (j0, j1, b) = fast_linear_8bit(wt, t, h);
    bilerp([at(i0, j0), at(i1, j0), at(i0, j1), at(i1, j1)], a, b)
}

/// f32::floor without its libm call (no SSE4.1 in the baseline target): the same value
/// for every input (values of 2^23 and beyond are integers already; NaN stays NaN).
#[inline(always)]
fn floor_f32(x: f32) -> f32 {
    const M: f32 = 8_388_608.0; // 2^23
    if x.abs() < M {
        // x ± 2^23 rounds to the nearest integer (the f32 spacing there is 1) and
        // subtracting it back is exact: no float→int conversion, whose saturation
        // costs more than the rounding. ±0 and (−1, 0) give +0 and −1 as before.
        let m = M.copysign(x);
        let r = (x + m) - m;
        if r > x { r - 1.0 } else { r }
    } else {
        x
    }
}

/// ⌊x⌋ as a float and an integer for |x| < 2^22 (texel coordinates: at most a level's
/// size): x + 1.5·2^23 rounds to an integer whose value sits in the low mantissa bits,
/// so neither needs a (saturating) float→int conversion. The float is `floor_f32(x)`.
#[inline(always)]
fn floor_small(x: f32) -> (f32, i32) {
    const M: f32 = 12_582_912.0; // 1.5·2^23
    let big = x + M;
    let r = big - M;
    let k = big.to_bits() as i32 - M.to_bits() as i32;
    if r > x { (r - 1.0, k - 1) } else { (r, k) }
}

#[inline(always)]
fn fast_nearest(mode: GLenum, s: f32, n: i32) -> i32 {
    if mode == GL_REPEAT {
        // (s − ⌊s⌋)·n is in [0, n] (s is finite here), so ⌊⌋ is never negative: only
        // the upper clamp (s just below an integer rounds s − ⌊s⌋ up to 1).
        let i = floor_small((s - floor_f32(s)) * n as f32).1;
        i.min(n - 1)
    } else {
        (floor_f32(s * n as f32) as i32).clamp(0, n - 1)
    }
}

#[inline(always)]
fn fast_linear(mode: GLenum, s: f32, n: i32) -> (i32, i32, f32) {
    let nf = n as f32;
    if mode == GL_REPEAT {
        // u in [−½, n − ½].
        let u = (s - floor_f32(s)) * nf - 0.5;
        let (fl, mut i0) = floor_small(u);
        if i0 < 0 {
            i0 += n;
        }
        let i0 = i0.clamp(0, n - 1);
        let i1 = if i0 + 1 >= n { 0 } else { i0 + 1 };
        (i0, i1, u - fl)
    } else {
        // u in [0, n − 1] (s is finite here).
        let half = 0.5 / nf;
        let u = s.clamp(half, 1.0 - half) * nf - 0.5;
        let (fl, i0) = floor_small(u);
        let i0 = i0.clamp(0, n - 1);
        (i0, (i0 + 1).min(n - 1), u - fl)
    }
}

/// [`fast_linear`] with the weight α truncated to a multiple of 1/256 (the 8-bit
/// weights of `SOFTGL_QUALITY=fast`): the coordinate is taken 256 times over (the
/// same roundings scaled by a power of two, so ⌊256u⌋ is exact), and its floor holds
/// the texel in the high bits and the weight in the low 8.
#[inline(always)]
fn fast_linear_8bit(mode: GLenum, s: f32, n: i32) -> (i32, i32, f32) {
    let nf = n as f32;
    let u = if mode == GL_REPEAT {
        (s - floor_f32(s)) * (nf * 256.0) - 128.0
    } else {
        let half = 0.5 / nf;
        s.clamp(half, 1.0 - half) * (nf * 256.0) - 128.0
    };
    let k = floor_small(u).1;
    let (mut i0, a) = (k >> 8, (k & 255) as f32 * (1.0 / 256.0));
    if mode == GL_REPEAT {
        if i0 < 0 {
            i0 += n;
        }
        let i0 = i0.clamp(0, n - 1);
        let i1 = if i0 + 1 >= n { 0 } else { i0 + 1 };
        (i0, i1, a)
    } else {
        let i0 = i0.clamp(0, n - 1);
        (i0, (i0 + 1).min(n - 1), a)
    }
}

#[cfg(test)]
pub(crate) fn general_only(s: &mut Sampler) {
    s.fast = false;
    s.cube_fast = false;
    s.depth_fast = false;
}

#[cfg(test)]
pub(crate) fn is_fast(s: &Sampler) -> bool {
    s.fast
}

#[cfg(test)]
mod floor_tests {
    /// The float→int→float floor `floor_f32` replaced, as the reference.
    fn floor_by_cast(x: f32) -> f32 {
        if x.abs() < 8_388_608.0 {
            let i = x as i32 as f32;
            if i > x { i - 1.0 } else { i }
        } else {
            x
        }
    }

    /// `bilerp` of the 8-bit weights `fast_linear_8bit` gives is the integer
    /// blend of llvmpipe's fixed-point filter, and those weights are the float
    /// weights truncated to multiples of 1/256, with the same texels.
    #[test]
    fn bilerp_of_8_bit_weights_is_the_integer_blend() {
        use crate::gl::{GL_CLAMP_TO_EDGE, GL_REPEAT};
        let texels = [
            [0u8, 255, 17, 128],
            [255, 0, 200, 1],
            [3, 254, 99, 77],
            [128, 127, 255, 0],
        ];
        let mut coords = vec![
            -1.3f32, -0.01, 0.0, 1e-9, 0.5, 0.77, 0.99999994, 1.0, 2.6, 1e7,
        ];
        coords.extend((0..700).map(|k| k as f32 * 0.00731 - 1.1));
        for mode in [GL_REPEAT, GL_CLAMP_TO_EDGE] {
            for n in [1, 2, 3, 7, 64, 256, 4096] {
                for &s in &coords {
                    let (i0, i1, a) = super::fast_linear(mode, s, n);
                    let (q0, q1, aq) = super::fast_linear_8bit(mode, s, n);
                    assert_eq!((q0, q1), (i0, i1), "{mode:#x} {n} {s}");
                    let ai = (a * 256.0) as u32;
                    assert_eq!(aq, ai as f32 / 256.0, "{mode:#x} {n} {s}");
                }
            }
        }
        for ai in 0..256u32 {
            for bi in (0..256u32).step_by(3) {
                let [t00, t10, t01, t11] = texels;
                let want: [f32; 4] = std::array::from_fn(|c| {
                    let r0 = t00[c] as u32 * (256 - ai) + t10[c] as u32 * ai;
                    let r1 = t01[c] as u32 * (256 - ai) + t11[c] as u32 * ai;
                    (r0 * (256 - bi) + r1 * bi) as f32 * (1.0 / (255.0 * 65536.0))
                });
                let got = super::bilerp(texels, ai as f32 / 256.0, bi as f32 / 256.0);
                assert_eq!(got.map(f32::to_bits), want.map(f32::to_bits), "{ai} {bi}");
            }
        }
    }

    #[test]
    fn floor_f32_is_the_cast_floor() {
        let mut vals = vec![
            0.0f32,
            -0.0,
            0.5,
            -0.5,
            1.5,
            -1.5,
            2.5,
            0.49999997,
            -0.49999997,
            0.99999994,
            -0.99999994,
            1e-30,
            -1e-30,
            4_194_303.5,
            -4_194_303.5,
            8_388_607.5,
            -8_388_607.5,
            8_388_608.0,
            1e20,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
        ];
        // A spread of magnitudes and fractions.
        let mut x = 1.0e-6f32;
        while x < 2.0e7 {
            for v in [x, -x, x + 0.5, -x - 0.5, x.next_up(), (-x).next_down()] {
                vals.push(v);
            }
            x *= 1.37;
        }
        for &v in &vals {
            assert_eq!(
                super::floor_f32(v).to_bits(),
                floor_by_cast(v).to_bits(),
                "{v}"
            );
            if v.abs() < 4_194_304.0 {
                let (f, i) = super::floor_small(v);
                assert_eq!(f.to_bits(), floor_by_cast(v).to_bits(), "{v}");
                assert_eq!(i, floor_by_cast(v) as i32, "{v}");
            }
        }
        // Every quarter texel over a 4096 level, and the neighbours of each integer.
        for k in -8 * 4096..=8 * 4096 {
            let v = k as f32 * 0.25;
            for v in [v, v.next_up(), v.next_down()] {
                let (f, i) = super::floor_small(v);
                assert_eq!(f.to_bits(), floor_by_cast(v).to_bits(), "{v}");
                assert_eq!(i, floor_by_cast(v) as i32, "{v}");
            }
        }
    }
}

#[cfg(test)]
mod log2_tests {
    use super::log2_lod;

    #[test]
    fn log2_lod_is_within_1e7_of_log2() {
        let mut worst = 0.0f64;
        // Every 61st f32 bit pattern from 2^-126 to 2^127: all mantissas, all exponents.
        let (lo, hi) = (f32::MIN_POSITIVE.to_bits(), f32::MAX.to_bits());
        for bits in (lo..=hi).step_by(61).chain([lo, hi, 1.0f32.to_bits()]) {
            let x = f32::from_bits(bits);
            let want = (x as f64).log2();
            let got = log2_lod(x) as f64;
            // An ulp of the f32 result on top of the series' and the steps' rounding.
            let tol = 1e-7 + want.abs() * f32::EPSILON as f64;
            let err = (got - want).abs();
            assert!(err <= tol, "log2 {x:e}: {got} want {want}");
            worst = worst.max(err - want.abs() * f32::EPSILON as f64);
        }
        assert!(worst < 1e-7, "{worst}");
        // Powers of two are exact (m = 1 makes z = 0).
        for e in -126..=127 {
            assert_eq!(log2_lod(2.0f32.powi(e)), e as f32);
        }
        assert_eq!(log2_lod(f32::INFINITY), f32::INFINITY);
        for x in [0.0, -0.0, -1.0, f32::NEG_INFINITY, f32::NAN] {
            assert_eq!(log2_lod(x), f32::NEG_INFINITY, "{x}");
        }
        // Subnormals: far below any λ that is not magnification.
        assert!(log2_lod(f32::from_bits(1)) < -100.0);
        assert!(log2_lod(f32::MIN_POSITIVE.next_down()) < -100.0);
    }
}
