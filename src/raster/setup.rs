//! Primitive setup and per-tile scan conversion.
//!
//! Triangles: vertices snap to 1/256 pixel; edge functions are exact in i64; a pixel is
//! covered when its centre (x + ½, y + ½) is inside all three edges, or on a bottom or
//! left edge: the top-left rule of a y-down raster, which is what llvmpipe applies to GL's
//! y-up window coordinates (measured: a centre on a bottom edge is in, on a top edge out). Barycentrics come from the
//! same integer edge values, so attributes are interpolated exactly as the lecture's
//! perspective-division formula says: a = Σ λᵢ aᵢ/wᵢ ÷ Σ λᵢ/wᵢ.

use super::program::{PixelRow, Program, Row};
use super::stipple::{LineStipple, PrimRaster};
use super::{ATTR_TEX0, DrawState, NATTR, RASTER_ATTRS, WinVertex};
use crate::fragment::texturing::{TexCoord, Texturing};
use crate::framebuffer::fbo::MSAA_SCALE as MSAA_K;
use crate::framebuffer::{TILE, TileMut};
use crate::state::MAX_TEXTURE_UNITS;

const SUBPIXEL_BITS: u32 = 8;
const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;
/// Window coordinates beyond this many pixels are never produced by the clipper.
const MAX_COORD: f32 = (1 << 22) as f32;

pub(super) fn snap(v: f32) -> Option<i64> {
    if !v.is_finite() || v.abs() > MAX_COORD {
        return None;
    }
    // Rounded half away from zero, as f32::round, without its library call (baseline
    // x86_64 has no rounding instruction): |v|·256 < 2^31 plus ½ is exact in f64
    // whenever the sum can reach the next integer, and the cast truncates.
    let s = v * ONE as f32;
    let r = (s.abs() as f64 + 0.5) as i64;
    Some(if s < 0.0 { -r } else { r })
}

/// A line's endpoint on the 1/256-pixel grid that triangles snap to, as llvmpipe snaps
/// every primitive: a horizontal line at y = 125 reached through an orthographic
/// projection arrives as 125.00001 and would otherwise leave the row the tie rule of
/// `Line::rasterize` gives it. `k` is the draw framebuffer's samples per pixel along an
/// axis (positions are in samples). Out-of-range positions are left for setup to reject.
pub fn snap_line_end(v: &WinVertex, k: i32) -> WinVertex {
    let grid = |c: f32| match snap_grid(c, k) {
        Some(i) => i as f32 / ONE as f32,
        None => c,
    };
    WinVertex {
        x: grid(v.x),
        y: grid(v.y),
        ..*v
    }
}

/// The pixels whose centres may lie in [lo, hi] (fixed point), as a half-open range.
fn pixel_span(lo: i64, hi: i64) -> (i32, i32) {
    let first = (lo - HALF + ONE - 1).div_euclid(ONE);
    let last = (hi - HALF).div_euclid(ONE);
    (first as i32, last as i32 + 1)
}

/// The pixels whose centres lie in [lo, hi) (fixed point), as a half-open range: the
/// low side in, the high one out, as the fill rule decides edges through centres.
pub(super) fn pixels_from(lo: i64, hi: i64) -> (i32, i32) {
    let first = (lo - HALF + ONE - 1).div_euclid(ONE);
    let end = (hi - HALF + ONE - 1).div_euclid(ONE);
    (first as i32, end as i32)
}

/// A position snapped to 1/256 of a pixel of `k` × `k` samples, in the fixed point of
/// the sample grid: with k = 1 `snap`; with a larger k exactly k times the snapped
/// position of the single-sample framebuffer, so that edge functions (k² times theirs)
/// cover the same pixel centres.
fn snap_grid(v: f32, k: i32) -> Option<i64> {
    if k == 1 {
        return snap(v);
    }
    Some(snap(v / k as f32)? * k as i64)
}

/// The samples of the pixels of `k` × `k` samples whose centres may lie in [lo, hi]
/// (fixed point of the sample grid), as a half-open range.
fn whole_pixel_span(lo: i64, hi: i64, k: i32) -> (i32, i32) {
    let (kone, khalf) = (k as i64 * ONE, k as i64 * HALF);
    let first = (lo - khalf + kone - 1).div_euclid(kone);
    let last = (hi - khalf).div_euclid(kone);
    (first as i32 * k, (last as i32 + 1) * k)
}

/// The samples of the pixels of `k` × `k` samples that [lo, hi] (fixed point of the
/// sample grid) touches at all, as a half-open range: a conservative box for coverage
/// decided at sample positions anywhere inside the pixel.
fn touched_pixel_span(lo: i64, hi: i64, k: i32) -> (i32, i32) {
    let kone = k as i64 * ONE;
    (
        lo.div_euclid(kone) as i32 * k,
        (hi.div_euclid(kone) as i32 + 1) * k,
    )
}

/// The positions of the 4 samples of a pixel of a multisample framebuffer, in 1/16 of
/// a pixel from its lower-left corner (GL window coordinates): the rotated grid of
/// D3D's standard 4× pattern, which most GL drivers and llvmpipe (`lp_sample_pos_4x`)
/// use — (0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875). Sample s is
/// stored in column s mod 2 and row s div 2 of its pixel's 2 × 2 block (each sample
/// stays in its quadrant), so the storage and the resolve are those of the block.
pub const SAMPLE_POS_16: [[i32; 2]; 4] = [[6, 2], [14, 6], [2, 10], [10, 14]];

/// The run [lo, hi) of steps i in [0, width) where every edge function e + s·i is
/// non-negative (one run, the triangle being convex).
fn covered_run(row: &[i64; 3], step: &[i64; 3], width: i64) -> (i64, i64) {
    let (mut lo, mut hi) = (0i64, width);
    for k in 0..3 {
        let (e, s) = (row[k], step[k]);
        if s > 0 {
            // e + s·i ≥ 0 ⇔ i ≥ ⌈−e / s⌉
            lo = lo.max(ceil_div(-e, s));
        } else if s < 0 {
            // e + s·i ≥ 0 ⇔ i ≤ ⌊e / −s⌋
            hi = hi.min(e.div_euclid(-s) + 1);
        } else if e < 0 {
            hi = 0;
        }
    }
    (lo.min(width), hi.max(0))
}

/// The edge functions and tie-breaking biases of the counter-clockwise triangle of
/// snapped vertices (xs, ys): edge k is opposite vertex k.
fn edges(xs: &[i64; 3], ys: &[i64; 3]) -> ([[i64; 3]; 3], [i64; 3]) {
    let mut edge = [[0i64; 3]; 3];
    let mut bias = [0i64; 3];
    for k in 0..3 {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let (dx, dy) = (xs[j] - xs[i], ys[j] - ys[i]);
        let a = -dy;
        let b = dx;
        edge[k] = [a, b, -(a * xs[i] + b * ys[i])];
        // Counter-clockwise with y up: a left edge runs downwards, a bottom edge rightwards.
        let bottom_left = dy < 0 || (dy == 0 && dx > 0);
        bias[k] = if bottom_left { 0 } else { -1 };
    }
    (edge, bias)
}

/// `r` (a part of the bounding box `bbox` of the triangle of snapped vertices
/// `snapped`) less the rows that cannot hold a covered pixel centre of its columns:
/// a triangle split over several tiles' columns fills only some of the bounding
/// box's rows in each (about half of a shadow-map pass's rows were empty). None when
/// no row can be covered.
fn rows_in_strip(snapped: &[[i64; 2]; 3], bbox: [i32; 4], r: [i32; 4]) -> Option<[i32; 4]> {
    if r[0] <= bbox[0] && r[2] >= bbox[2] {
        return Some(r);
    }
    // The strip of the columns' pixel centres.
    let (x0, x1) = (r[0] as i64 * ONE + HALF, (r[2] - 1) as i64 * ONE + HALF);
    let (lo, hi) = strip_extent(snapped, x0, x1)?;
    // Rows whose centre y·ONE + HALF lies in [lo, hi], one more each way.
    let first = ((lo - HALF as f64) / ONE as f64).ceil() - 1.0;
    let last = ((hi - HALF as f64) / ONE as f64).floor() + 1.0;
    clamp_rows(r, first, last + 1.0)
}

/// The y extent (fixed point) of the closed triangle of `snapped` inside the strip
/// x0 ≤ x ≤ x1: a covered sample of the strip lies in that polygon, whose corners are
/// the vertices inside the strip and the edges' crossings of its sides. The
/// crossings are rounded: callers keep a row of margin either way. None when the
/// triangle misses the strip.
fn strip_extent(snapped: &[[i64; 2]; 3], x0: i64, x1: i64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut take = |y: f64| {
        lo = lo.min(y);
        hi = hi.max(y);
    };
    for (i, &[x, y]) in snapped.iter().enumerate() {
        if (x0..=x1).contains(&x) {
            take(y as f64);
        }
        let [xj, yj] = snapped[(i + 1) % 3];
        for side in [x0, x1] {
            if x != xj && (x.min(xj)..=x.max(xj)).contains(&side) {
                let t = (side - x) as f64 / (xj - x) as f64;
                take(y as f64 + (yj - y) as f64 * t);
            }
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// [`rows_in_strip`] for multisampling: the pixel rows of `q` (pixels of `kone`
/// fixed-point units, columns q[0]..q[2]) that can hold a covered sample of those
/// columns, whatever the samples' positions inside a pixel; a row of margin either way.
fn pixel_rows_in_strip(snapped: &[[i64; 2]; 3], kone: i64, q: [i32; 4]) -> Option<[i32; 4]> {
    let (lo, hi) = strip_extent(snapped, q[0] as i64 * kone, q[2] as i64 * kone)?;
    let first = (lo / kone as f64).floor() - 1.0;
    clamp_rows(q, first, (hi / kone as f64).floor() + 2.0)
}

/// Rows first..end (as floats, any range) within r[1]..r[3].
fn clamp_rows(r: [i32; 4], first: f64, end: f64) -> Option<[i32; 4]> {
    let y0 = r[1].max(first.max(i32::MIN as f64) as i32);
    let y1 = r[3].min(end.min(i32::MAX as f64) as i32);
    (y0 < y1).then_some([r[0], y0, r[2], y1])
}

/// [`covered_run`] of successive rows, each edge function stepping by `step_y` a
/// row: each edge's ⌊e / |s|⌋ kept as a quotient and a remainder that a row advances
/// by additions, so that a row costs no division (three i64 divisions a row were a
/// tenth of a shadow-map pass). The same runs as `covered_run`.
pub(super) struct RowRuns {
    /// Per edge: ⌊e / d⌋ and e mod d for d = |step_x| (d = 0: e itself in `q`).
    q: [i64; 3],
    r: [i64; 3],
    d: [i64; 3],
    /// step_y as d·dq + dr (d = 0: step_y in `dq`).
    dq: [i64; 3],
    dr: [i64; 3],
    sign: [i64; 3],
    width: i64,
}

impl RowRuns {
    fn new(row: &[i64; 3], step_x: &[i64; 3], step_y: &[i64; 3], width: i64) -> RowRuns {
        let mut rr = RowRuns {
            q: [0; 3],
            r: [0; 3],
            d: [0; 3],
            dq: [0; 3],
            dr: [0; 3],
            sign: [0; 3],
            width,
        };
        for k in 0..3 {
            let (e, s, t) = (row[k], step_x[k], step_y[k]);
            rr.sign[k] = s.signum();
            if s == 0 {
                (rr.q[k], rr.dq[k]) = (e, t);
            } else {
                let d = s.unsigned_abs() as i64;
                rr.d[k] = d;
                (rr.q[k], rr.r[k]) = (e.div_euclid(d), e.rem_euclid(d));
                (rr.dq[k], rr.dr[k]) = (t.div_euclid(d), t.rem_euclid(d));
            }
        }
        rr
    }

    /// This row's run, then step to the next row.
    #[inline(always)]
    pub(super) fn next(&mut self) -> (i64, i64) {
        let (mut lo, mut hi) = (0i64, self.width);
        for k in 0..3 {
            match self.sign[k] {
                // e + s·i ≥ 0 ⇔ i ≥ ⌈−e / s⌉ = −⌊e / s⌋
                1 => lo = lo.max(-self.q[k]),
                // e + s·i ≥ 0 ⇔ i ≤ ⌊e / −s⌋
                -1 => hi = hi.min(self.q[k] + 1),
                _ => {
                    if self.q[k] < 0 {
                        hi = 0;
                    }
                }
            }
            if self.sign[k] == 0 {
                self.q[k] += self.dq[k];
            } else {
                let r = self.r[k] + self.dr[k];
                let carry = (r >= self.d[k]) as i64;
                self.r[k] = r - carry * self.d[k];
                self.q[k] += self.dq[k] + carry;
            }
        }
        (lo.min(self.width), hi.max(0))
    }
}

/// The part of `bbox` inside `tile`, or None when they do not meet.
pub(super) fn in_tile(bbox: [i32; 4], tile: &TileMut<'_>) -> Option<[i32; 4]> {
    let r = intersect(bbox, [tile.x0, tile.y0, tile.x1, tile.y1]);
    (r[0] < r[2] && r[1] < r[3]).then_some(r)
}

pub(super) fn intersect(a: [i32; 4], b: [i32; 4]) -> [i32; 4] {
    [
        a[0].max(b[0]),
        a[1].max(b[1]),
        a[2].min(b[2]),
        a[3].min(b[3]),
    ]
}

/// Attribute values at a pixel and their screen-space derivatives, for texturing.
pub(crate) fn tex_coords(
    units: usize,
    n: &[f32],
    dx: &[f32],
    dy: &[f32],
    out: &mut [TexCoord; MAX_TEXTURE_UNITS],
) {
    for (u, tc) in out.iter_mut().enumerate().take(units) {
        let b = ATTR_TEX0 + 4 * u;
        // Projective division by q: s/q = (Σ λ s/w) / (Σ λ q/w), so 1/w cancels.
        let q = n[b + 3];
        let inv_q = if q != 0.0 { 1.0 / q } else { 0.0 };
        let mut c = [0.0f32; 3];
        let mut ddx = [0.0f32; 3];
        let mut ddy = [0.0f32; 3];
        for k in 0..3 {
            c[k] = n[b + k] * inv_q;
            ddx[k] = (dx[b + k] - c[k] * dx[b + 3]) * inv_q;
            ddy[k] = (dy[b + k] - c[k] * dy[b + 3]) * inv_q;
        }
        *tc = TexCoord {
            s: c[0],
            t: c[1],
            r: c[2],
            ds: [ddx[0], ddy[0]],
            dt: [ddx[1], ddy[1]],
            dr: [ddx[2], ddy[2]],
        };
    }
}

/// Texture coordinates of a primitive's vertices moved by the whole number of wrap
/// periods they share (DESIGN.md, Numbers): with REPEAT or MIRRORED_REPEAT, s and
/// s − N (N a multiple of the period) sample alike, and interpolating 0.3 instead of
/// 1e6 + 0.3 keeps f32's sub-texel precision. Coordinates are homogeneous, so each
/// vertex's s becomes s − N·q, making s/q exactly N less everywhere on the primitive
/// (derivatives, and so λ, are unchanged). N is taken from vertex 0, whose attribute
/// slots are `attr0`: `shift(b, axis, N)` is called for each coordinate (slot b + axis,
/// its q in slot b + 3) that needs moving, none in the common case.
fn repeating_shifts(
    attr0: &[f32],
    texturing: &Texturing,
    mut shift: impl FnMut(usize, usize, f32),
) {
    for u in &texturing.units {
        let b = ATTR_TEX0 + 4 * u.unit;
        let q0 = attr0[b + 3];
        for axis in 0..3 {
            let Some(period) = u.sampler.wrap_period(axis) else {
                continue;
            };
            let c0 = attr0[b + axis] / q0;
            let n = (c0 / period).floor() * period;
            // Within the first period nothing is gained.
            if !n.is_finite() || n == 0.0 {
                continue;
            }
            shift(b, axis, n);
        }
    }
}

/// A line's vertices with [`repeating_shifts`] applied; None when no coordinate needs
/// moving (no copy).
fn rebase_repeating_coords<const N: usize>(
    v: [&WinVertex; N],
    texturing: &Texturing,
) -> Option<[WinVertex; N]> {
    let mut out: Option<[WinVertex; N]> = None;
    repeating_shifts(&v[0].attr, texturing, |b, axis, n| {
        let o = out.get_or_insert_with(|| v.map(|v| *v));
        for w in o.iter_mut() {
            w.attr[b + axis] -= n * w.attr[b + 3];
        }
    });
    out
}

/// A triangle's first `nattr` attribute slots with [`repeating_shifts`] applied; None
/// when no coordinate needs moving (no copy).
fn rebase_corners(
    v: &[Corner<'_>; 3],
    nattr: usize,
    texturing: &Texturing,
) -> Option<[[f32; RASTER_ATTRS]; 3]> {
    let mut out: Option<[[f32; RASTER_ATTRS]; 3]> = None;
    repeating_shifts(v[0].attr, texturing, |b, axis, n| {
        let o = out.get_or_insert_with(|| {
            v.map(|c| {
                let mut a = [0.0; RASTER_ATTRS];
                a[..nattr].copy_from_slice(&c.attr[..nattr]);
                a
            })
        });
        for a in o.iter_mut() {
            a[b + axis] -= n * a[b + 3];
        }
    });
    out
}

/// A vertex as triangle setup reads it: the window position, 1/w, and the attribute
/// slots the draw state interpolates (`DrawState::nattr`; more are ignored).
#[derive(Clone, Copy)]
pub struct Corner<'a> {
    pub x: f32,
    pub y: f32,
    pub z: f32,
    pub inv_w: f32,
    pub attr: &'a [f32],
}

impl<'a> Corner<'a> {
    /// A vertex packed as x, y, z, 1/w, then the attribute slots (the rasterizer's
    /// queue of triangles).
    pub fn packed(p: &'a [f32]) -> Corner<'a> {
        Corner {
            x: p[0],
            y: p[1],
            z: p[2],
            inv_w: p[3],
            attr: &p[4..],
        }
    }
}

pub struct Triangle {
    pub bbox: [i32; 4],
    /// Edge k is opposite vertex k: E_k(P) = a·Px + b·Py + c, P in fixed point.
    edge: [[i64; 3]; 3],
    /// 0 for bottom and left edges, −1 for the others (pixels on them are outside).
    bias: [i64; 3],
    /// The snapped vertices in fixed point, counter-clockwise.
    snapped: [[i64; 2]; 3],
    /// Vertex 0's unsnapped position: attributes are planes through the float
    /// vertices (as llvmpipe sets them up), coverage uses the snapped ones.
    pub(super) origin: [f64; 2],
    /// λ1 and λ2 as linear functions of (x − x0, y − y0): [[∂λ1/∂x, ∂λ1/∂y], [∂λ2/∂x, ∂λ2/∂y]].
    pub(super) dl: [[f64; 2]; 2],
    pub(super) z: [f32; 3],
    /// 1/w planes, normalised so that vertex 0 has 1; None when every w is equal.
    pub(super) w: Option<[f32; 3]>,
    /// Attribute (times 1/w) at vertex 0 and its differences to vertices 1 and 2.
    pub(super) a0: [f32; RASTER_ATTRS],
    pub(super) d1: [f32; RASTER_ATTRS],
    pub(super) d2: [f32; RASTER_ATTRS],
    /// Screen-space derivatives of each (attribute × 1/w) numerator.
    pub(super) ddx: [f32; RASTER_ATTRS],
    pub(super) ddy: [f32; RASTER_ATTRS],
    pub(super) flat: Option<[f32; 4]>,
    /// Whether the polygon stipple masks it (not for the triangles of wide lines).
    pub stippled: bool,
    /// The fragment stages this triangle runs.
    pub(super) program: Program,
}

impl Triangle {
    /// A filled triangle's setup; `stippled` says whether the polygon stipple (when
    /// enabled) masks it: not the triangles of wide lines.
    pub fn setup(
        v: [Corner<'_>; 3],
        state: &DrawState,
        flat: Option<[f32; 4]>,
        stippled: bool,
    ) -> Option<Triangle> {
        let mut xs = [0i64; 3];
        let mut ys = [0i64; 3];
        let g = state.pixel_grid;
        // Multisampling (coverage at each sample position, `rasterize_samples`): the
        // vertices snap to 1/256 of a pixel, as llvmpipe's do.
        let msaa = state.scale == MSAA_K && g == 1;
        let snap_k = if msaa { MSAA_K } else { g };
        for i in 0..3 {
            xs[i] = snap_grid(v[i].x, snap_k)?;
            ys[i] = snap_grid(v[i].y, snap_k)?;
        }
        let area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]);
        if area == 0 {
            return None;
        }
        // Orient counter-clockwise so that the inside is where every edge is positive.
        let order = if area > 0 { [0, 1, 2] } else { [0, 2, 1] };
        let area = area.abs();
        let v = order.map(|i| v[i]);
        let xs = order.map(|i| xs[i]);
        let ys = order.map(|i| ys[i]);

        let span = |c: &[i64; 3]| {
            let (lo, hi) = (*c.iter().min().unwrap(), *c.iter().max().unwrap());
            if msaa {
                touched_pixel_span(lo, hi, MSAA_K)
            } else if g == 1 {
                pixel_span(lo, hi)
            } else {
                whole_pixel_span(lo, hi, g)
            }
        };
        let ((bx0, bx1), (by0, by1)) = (span(&xs), span(&ys));
        let bbox = intersect([bx0, by0, bx1, by1], state.clip_rect);
        if bbox[0] >= bbox[2] || bbox[1] >= bbox[3] {
            return None;
        }

        let (edge, bias) = edges(&xs, &ys);
        // Barycentric planes from the float positions; a sliver whose float area
        // vanishes falls back to the snapped edges.
        let p = v.map(|v| [v.x as f64, v.y as f64]);
        let (e1, e2) = (
            [p[1][0] - p[0][0], p[1][1] - p[0][1]],
            [p[2][0] - p[0][0], p[2][1] - p[0][1]],
        );
        let farea = e1[0] * e2[1] - e2[0] * e1[1];
        let dl = if farea > 0.0 && farea.is_finite() {
            [
                [e2[1] / farea, -e2[0] / farea],
                [-e1[1] / farea, e1[0] / farea],
            ]
        } else {
            let inv = ONE as f64 / area as f64;
            [
                [edge[1][0] as f64 * inv, edge[1][1] as f64 * inv],
                [edge[2][0] as f64 * inv, edge[2][1] as f64 * inv],
            ]
        };
        // Texture derivatives are per pixel (window coordinates, spec 3.8.8), a
        // multisample framebuffer's pixel being `scale` samples wide.
        let ls = state.scale as f64;
        let (dl_dx, dl_dy) = (
            [dl[0][0] * ls, dl[1][0] * ls],
            [dl[0][1] * ls, dl[1][1] * ls],
        );

        let units = state.texturing.coord_units();
        let nattr = state.nattr();
        let rebased = rebase_corners(&v, nattr, &state.texturing);
        let v = match &rebased {
            Some(a) => std::array::from_fn(|i| Corner {
                attr: &a[i],
                ..v[i]
            }),
            None => v,
        };
        let perspective = !(v[0].inv_w == v[1].inv_w && v[0].inv_w == v[2].inv_w);
        let w = if perspective && v[0].inv_w != 0.0 && v.iter().all(|v| v.inv_w.is_finite()) {
            let w0 = v[0].inv_w;
            Some([1.0, v[1].inv_w / w0, v[2].inv_w / w0])
        } else {
            None
        };
        let ws = w.unwrap_or([1.0; 3]);
        let mut a0 = [0.0; RASTER_ATTRS];
        let mut d1 = [0.0; RASTER_ATTRS];
        let mut d2 = [0.0; RASTER_ATTRS];
        let mut ddx = [0.0; RASTER_ATTRS];
        let mut ddy = [0.0; RASTER_ATTRS];
        for k in 0..nattr {
            let p = [
                v[0].attr[k] * ws[0],
                v[1].attr[k] * ws[1],
                v[2].attr[k] * ws[2],
            ];
            a0[k] = p[0];
            d1[k] = p[1] - p[0];
            d2[k] = p[2] - p[0];
            ddx[k] = (dl_dx[0] * d1[k] as f64 + dl_dx[1] * d2[k] as f64) as f32;
            ddy[k] = (dl_dy[0] * d1[k] as f64 + dl_dy[1] * d2[k] as f64) as f32;
        }
        // Without perspective and with a constant q the coordinates' derivatives are
        // the same at every fragment, and so is λ.
        let constant_lod = w.is_none()
            && (0..units).all(|u| {
                let b = ATTR_TEX0 + 4 * u;
                d1[b + 3] == 0.0
                    && d2[b + 3] == 0.0
                    && (b..b + 4)
                        .all(|k| a0[k].is_finite() && d1[k].is_finite() && d2[k].is_finite())
            });
        let mut tc = [TexCoord::default(); MAX_TEXTURE_UNITS];
        if constant_lod {
            tex_coords(units, &a0, &ddx, &ddy, &mut tc);
        }
        // The first unit's r is 0 everywhere (glTexCoord2's 0 with no texture matrix
        // or texgen moving it), and q's derivatives are finite.
        let no_r = state.texturing.units.first().is_some_and(|u| {
            let b = ATTR_TEX0 + 4 * u.unit;
            [a0[b + 2], d1[b + 2], d2[b + 2], ddx[b + 2], ddy[b + 2]] == [0.0; 5]
                && ddx[b + 3].is_finite()
                && ddy[b + 3].is_finite()
        });
        let program = Program::new(state, constant_lod, &tc, no_r);
        if super::debug::programs_on() {
            super::debug::note(&program, state, flat.is_some(), w.is_some());
        }
        Some(Triangle {
            program,
            bbox,
            snapped: [0, 1, 2].map(|i| [xs[i], ys[i]]),
            edge,
            bias,
            origin: p[0],
            dl,
            z: [v[0].z, v[1].z - v[0].z, v[2].z - v[0].z],
            w: w.map(|w| [w[0], w[1] - w[0], w[2] - w[0]]),
            a0,
            d1,
            d2,
            ddx,
            ddy,
            flat,
            stippled: stippled && state.prims.polygon_stipple.is_some(),
        })
    }

    pub fn rasterize(&self, tile: &mut TileMut<'_>, state: &DrawState) {
        let Some(r) = in_tile(self.bbox, tile) else {
            return;
        };
        if state.pixel_grid > 1 {
            self.rasterize_whole_pixels(tile, state, r, state.pixel_grid);
            return;
        }
        if state.scale == MSAA_K {
            self.rasterize_samples(tile, state, r);
            return;
        }
        let Some(r) = rows_in_strip(&self.snapped, self.bbox, r) else {
            return;
        };
        let px0 = r[0] as i64 * ONE + HALF;
        let mut row = [0i64; 3];
        let mut step_x = [0i64; 3];
        let mut step_y = [0i64; 3];
        for k in 0..3 {
            let [a, b, c] = self.edge[k];
            row[k] = a * px0 + b * (r[1] as i64 * ONE + HALF) + c + self.bias[k];
            step_x[k] = a * ONE;
            step_y[k] = b * ONE;
        }
        // Covered pixels of a row of a convex triangle are one run: where each edge
        // function, linear in x, is non-negative. Stepped by `RowRuns` (its set-up
        // divides twice an edge) where that pays: from three rows on.
        let width = (r[2] - r[0]) as i64;
        let stipple = self.stipple_on(state);
        let depth_only = !stipple && self.depth_only(tile, state);
        let mut rows = RowBatch::new(self.rows_batch() && !stipple);
        // Each covered run: straight to the depth test when that is all a fragment
        // does, else into the batch of rows.
        let mut emit = |tile: &mut TileMut<'_>, y: i32, lo: i64, hi: i64| {
            let (xa, xb) = (r[0] + lo as i32, r[0] + hi as i32);
            if !depth_only {
                rows.emit(self, tile, state, y, xa, xb);
            } else if xa < xb {
                self.depth_run(tile, state, y, xa, (xb - xa) as usize);
            }
        };
        if r[3] - r[1] < 3 {
            for y in r[1]..r[3] {
                let (lo, hi) = covered_run(&row, &step_x, width);
                emit(tile, y, lo, hi);
                for k in 0..3 {
                    row[k] += step_y[k];
                }
            }
        } else {
            let mut runs = RowRuns::new(&row, &step_x, &step_y, width);
            if depth_only {
                return self.depth_rows(tile, state, r, &mut runs);
            }
            for y in r[1]..r[3] {
                let (lo, hi) = runs.next();
                emit(tile, y, lo, hi);
            }
        }
        rows.flush(self, tile, state);
    }

    /// Whether the polygon stipple masks this triangle's fragments.
    fn stipple_on(&self, state: &DrawState) -> bool {
        self.stippled && state.prims.polygon_stipple.is_some()
    }

    /// Multisampling (MULTISAMPLE enabled on a framebuffer of 4 samples a pixel):
    /// coverage from the edge functions at each of a pixel's `SAMPLE_POS_16`, a row of
    /// pixels at a time (each sample's covered pixels are one run, the triangle being
    /// convex); the covered pixels are shaded once, at their centres, and written to
    /// their covered samples with depth and stencil per sample (`shade_pixels`).
    fn rasterize_samples(&self, tile: &mut TileMut<'_>, state: &DrawState, r: [i32; 4]) {
        const K: i32 = MSAA_K;
        let kone = K as i64 * ONE;
        let (p0, p1) = (r[0].div_euclid(K), (r[2] - 1).div_euclid(K) + 1);
        let (mut q0, mut q1) = (r[1].div_euclid(K), (r[3] - 1).div_euclid(K) + 1);
        if r[0] > self.bbox[0] || r[2] < self.bbox[2] {
            let Some([_, y0, _, y1]) = pixel_rows_in_strip(&self.snapped, kone, [p0, q0, p1, q1])
            else {
                return;
            };
            (q0, q1) = (y0, y1);
        }
        let n = (p1 - p0) as i64;
        debug_assert!(n as usize <= TILE / K as usize);
        let step_x = self.edge.map(|[a, _, _]| a * kone);
        let stipple = state
            .prims
            .polygon_stipple
            .as_ref()
            .filter(|_| self.stippled);
        // Each sample's pixel columns inside r (r is whole pixels but for a clip
        // rectangle that is not, which nothing makes; kept exact all the same).
        let cols: [(i64, i64); 2] = std::array::from_fn(|sx| {
            let sx = sx as i32;
            let first = ceil_div((r[0] - sx) as i64, K as i64) - p0 as i64;
            let last = (r[2] - 1 - sx).div_euclid(K) as i64 - p0 as i64;
            (first.max(0), (last + 1).min(n))
        });
        // Each sample's runs, row after row of pixels (its edge values step by b·kone).
        let step_y = self.edge.map(|[_, b, _]| b * kone);
        let mut runs: [RowRuns; 4] = std::array::from_fn(|s| {
            let pos = SAMPLE_POS_16[s];
            let x = p0 as i64 * kone + pos[0] as i64 * kone / 16;
            let y = q0 as i64 * kone + pos[1] as i64 * kone / 16;
            let row: [i64; 3] = std::array::from_fn(|e| {
                let [a, b, c] = self.edge[e];
                a * x + b * y + c + self.bias[e]
            });
            RowRuns::new(&row, &step_x, &step_y, n)
        });
        let mut masks = [0u8; TILE];
        let mut batch = PixelBatch::new(self.rows_batch());
        for py in q0..q1 {
            let masks = &mut masks[..n as usize];
            masks.fill(0);
            let (mut lo, mut hi) = (n, 0);
            for (s, run) in runs.iter_mut().enumerate() {
                let (sx, sy) = (s & 1, s >> 1);
                let (a, b) = run.next();
                let row_y = py * K + sy as i32;
                if row_y < r[1] || row_y >= r[3] {
                    continue;
                }
                let (a, b) = (a.max(cols[sx].0), b.min(cols[sx].1));
                if a >= b {
                    continue;
                }
                for m in &mut masks[a as usize..b as usize] {
                    *m |= 1 << s;
                }
                (lo, hi) = (lo.min(a), hi.max(b));
            }
            if lo >= hi {
                continue;
            }
            let (lo, hi) = (lo as usize, hi as usize);
            if let Some(rows) = stipple {
                for (i, m) in masks.iter_mut().enumerate().take(hi).skip(lo) {
                    if !PrimRaster::polygon_stipple_bit(rows, p0 + i as i32, py) {
                        *m = 0;
                    }
                }
            }
            batch.emit(self, tile, state, py, p0 + lo as i32, &masks[lo..hi]);
        }
        batch.flush(self, tile, state);
    }

    /// MULTISAMPLE disabled on a framebuffer of `k` × `k` samples a pixel: each
    /// pixel's coverage is decided at its centre, and a covered pixel's samples (those
    /// inside `r`) are all drawn, shaded at that centre (`shade_span`).
    fn rasterize_whole_pixels(
        &self,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        r: [i32; 4],
        k: i32,
    ) {
        let (kone, khalf) = (k as i64 * ONE, k as i64 * HALF);
        let (p0, p1) = (r[0].div_euclid(k), (r[2] - 1).div_euclid(k) + 1);
        let cx0 = p0 as i64 * kone + khalf;
        let step_x = self.edge.map(|[a, _, _]| a * kone);
        for y in r[1]..r[3] {
            let cy = y.div_euclid(k) as i64 * kone + khalf;
            let row: [i64; 3] = std::array::from_fn(|i| {
                self.edge[i][0] * cx0 + self.edge[i][1] * cy + self.edge[i][2] + self.bias[i]
            });
            let (lo, hi) = covered_run(&row, &step_x, (p1 - p0) as i64);
            let xa = r[0].max((p0 + lo as i32) * k);
            let xb = r[2].min((p0 + hi as i32) * k);
            self.emit_run(tile, state, y, xa, xb);
        }
    }

    /// Shade the covered run xa..xb of row y, less what the polygon stipple masks.
    fn emit_run(&self, tile: &mut TileMut<'_>, state: &DrawState, y: i32, xa: i32, xb: i32) {
        if xa >= xb {
            return;
        }
        let stipple = state
            .prims
            .polygon_stipple
            .as_ref()
            .filter(|_| self.stippled);
        match stipple {
            None => self.shade_span(tile, state, y, xa, xb),
            Some(rows) => {
                // Runs of pixels the stipple lets through (the pixel's bit for each of
                // its samples).
                let bit = |x: i32| {
                    let (px, py) = state.pixel_of(x, y);
                    PrimRaster::polygon_stipple_bit(rows, px, py)
                };
                let mut x = xa;
                while x < xb {
                    if !bit(x) {
                        x += 1;
                        continue;
                    }
                    let start = x;
                    while x < xb && bit(x) {
                        x += 1;
                    }
                    self.shade_span(tile, state, y, start, x);
                }
            }
        }
    }
}

/// The covered rows of a triangle in a tile, gathered until they fill a span
/// ([`TILE`] fragments) and shaded together ([`Triangle::shade_rows`]): a small
/// triangle's rows are a few pixels each, and the stages cost as much per span as per
/// fragment there. Without batching (`on` false) each row is shaded as it comes.
struct RowBatch {
    on: bool,
    rows: [Row; MAX_ROWS],
    len: usize,
    frags: usize,
}

/// Rows a batch holds at most.
const MAX_ROWS: usize = 16;

impl RowBatch {
    fn new(on: bool) -> RowBatch {
        RowBatch {
            on,
            rows: [Row::default(); MAX_ROWS],
            len: 0,
            frags: 0,
        }
    }

    /// The covered run xa..xb of row y: into the batch, or shaded now.
    #[inline]
    fn emit(
        &mut self,
        tri: &Triangle,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        y: i32,
        xa: i32,
        xb: i32,
    ) {
        if !self.on {
            tri.emit_run(tile, state, y, xa, xb);
            return;
        }
        if xa >= xb {
            return;
        }
        let n = (xb - xa) as usize;
        if self.len == MAX_ROWS || self.frags + n > TILE {
            self.flush(tri, tile, state);
        }
        self.rows[self.len] = Row { y, xa, xb };
        self.len += 1;
        self.frags += n;
    }

    fn flush(&mut self, tri: &Triangle, tile: &mut TileMut<'_>, state: &DrawState) {
        if self.len > 0 {
            tri.shade_rows(tile, state, &self.rows[..self.len]);
        }
        (self.len, self.frags) = (0, 0);
    }
}

/// [`RowBatch`] for the pixel rows of a multisampled triangle ([`Triangle::shade_pixels`]):
/// rows and their sample masks gathered until they fill a span of pixels.
struct PixelBatch {
    on: bool,
    rows: [PixelRow; MAX_ROWS],
    masks: [u8; TILE],
    len: usize,
    pixels: usize,
}

impl PixelBatch {
    fn new(on: bool) -> PixelBatch {
        PixelBatch {
            on,
            rows: [PixelRow::default(); MAX_ROWS],
            masks: [0; TILE],
            len: 0,
            pixels: 0,
        }
    }

    /// Pixels xa.. of pixel row py with sample masks `masks`: into the batch, or
    /// shaded now.
    #[inline]
    fn emit(
        &mut self,
        tri: &Triangle,
        tile: &mut TileMut<'_>,
        state: &DrawState,
        py: i32,
        xa: i32,
        masks: &[u8],
    ) {
        let n = masks.len().min(TILE);
        if !self.on {
            let row = PixelRow { py, xa, at: 0, n };
            tri.shade_pixels(tile, state, &[row], masks);
            return;
        }
        if self.len == MAX_ROWS || self.pixels + n > TILE {
            self.flush(tri, tile, state);
        }
        let at = self.pixels;
        self.masks[at..at + n].copy_from_slice(&masks[..n]);
        self.rows[self.len] = PixelRow { py, xa, at, n };
        self.len += 1;
        self.pixels += n;
    }

    fn flush(&mut self, tri: &Triangle, tile: &mut TileMut<'_>, state: &DrawState) {
        if self.len > 0 {
            tri.shade_pixels(
                tile,
                state,
                &self.rows[..self.len],
                &self.masks[..self.pixels],
            );
        }
        (self.len, self.pixels) = (0, 0);
    }
}

/// ⌈a / b⌉ for b > 0.
fn ceil_div(a: i64, b: i64) -> i64 {
    -((-a).div_euclid(b))
}

pub struct Line {
    pub bbox: [i32; 4],
    /// The end points, in pixels of `grid` × `grid` samples.
    v: [WinVertex; 2],
    /// `DrawState::pixel_grid`: each fragment of the line is a whole pixel of samples.
    grid: i32,
    flat: Option<[f32; 4]>,
    x_major: bool,
    units: usize,
    /// The line stipple and the counter's value at the first fragment.
    pub stipple: Option<(LineStipple, u32)>,
}

/// The major-axis pixels [lo, hi) a one-pixel line produces (the diamond-exit rule:
/// the first is drawn, the last not), and whether it runs towards +major.
fn major_span(ma: f32, mb: f32) -> (i32, i32, bool) {
    if mb > ma {
        (
            (ma - 1.0).floor() as i32 + 1,
            (mb - 1.0).floor() as i32 + 1,
            true,
        )
    } else {
        (mb.ceil() as i32, ma.ceil() as i32, false)
    }
}

impl Line {
    /// How many fragments the one-pixel line produces, for the stipple counter
    /// (`grid` as `DrawState::pixel_grid`).
    pub fn fragments(v: [&WinVertex; 2], grid: i32) -> u32 {
        let [a, b] = v.map(|p| in_pixels(p, grid));
        if !(a.x.is_finite() && a.y.is_finite() && b.x.is_finite() && b.y.is_finite())
            || a.x.abs().max(a.y.abs()).max(b.x.abs()).max(b.y.abs()) > MAX_COORD
        {
            return 0;
        }
        let (ma, mb) = if (b.x - a.x).abs() >= (b.y - a.y).abs() {
            (a.x, b.x)
        } else {
            (a.y, b.y)
        };
        let (lo, hi, _) = major_span(ma, mb);
        (hi - lo).max(0) as u32
    }

    pub fn setup(v: [&WinVertex; 2], state: &DrawState, flat: Option<[f32; 4]>) -> Option<Line> {
        for p in v {
            if !(p.x.is_finite() && p.y.is_finite())
                || p.x.abs() > MAX_COORD
                || p.y.abs() > MAX_COORD
            {
                return None;
            }
        }
        let (dx, dy) = (v[1].x - v[0].x, v[1].y - v[0].y);
        if dx == 0.0 && dy == 0.0 {
            return None;
        }
        let g = state.pixel_grid;
        let v = v.map(|p| in_pixels(p, g));
        let v = [&v[0], &v[1]];
        let bbox = [
            v[0].x.min(v[1].x).floor() as i32 - 1,
            v[0].y.min(v[1].y).floor() as i32 - 1,
            v[0].x.max(v[1].x).ceil() as i32 + 1,
            v[0].y.max(v[1].y).ceil() as i32 + 1,
        ];
        let bbox = intersect(bbox.map(|c| c.saturating_mul(g)), state.clip_rect);
        if bbox[0] >= bbox[2] || bbox[1] >= bbox[3] {
            return None;
        }
        Some(Line {
            bbox,
            v: rebase_repeating_coords(v, &state.texturing).unwrap_or([*v[0], *v[1]]),
            grid: g,
            flat,
            x_major: dx.abs() >= dy.abs(),
            units: state.texturing.coord_units(),
            stipple: None,
        })
    }

    /// One-pixel-wide lines by the diamond-exit rule (spec 3.4.1): along the major axis
    /// the line leaves pixel i's diamond at i+1 going forwards (at i going backwards), so
    /// the first pixel is drawn and the last is not.
    pub fn rasterize(&self, tile: &mut TileMut<'_>, state: &DrawState) {
        let Some(r) = in_tile(self.bbox, tile) else {
            return;
        };
        // The samples r holds, and the pixels they belong to.
        let rs = r;
        let g = self.grid;
        let r = [
            r[0].div_euclid(g),
            r[1].div_euclid(g),
            (r[2] - 1).div_euclid(g) + 1,
            (r[3] - 1).div_euclid(g) + 1,
        ];
        let [a, b] = &self.v;
        let (ma, mb, na, nb) = if self.x_major {
            (a.x, b.x, a.y, b.y)
        } else {
            (a.y, b.y, a.x, b.x)
        };
        let (lo, hi, forward) = major_span(ma, mb);
        let (rlo, rhi) = if self.x_major {
            (r[0], r[2])
        } else {
            (r[1], r[3])
        };
        let nattr = state.nattr();
        let mut tc = [crate::fragment::texturing::TexCoord::default(); MAX_TEXTURE_UNITS];
        let mut n = [0.0f32; NATTR];
        let zero = [0.0f32; NATTR];
        for i in lo.max(rlo)..hi.min(rhi) {
            if let Some((st, s0)) = &self.stipple {
                let k = if forward { i - lo } else { hi - 1 - i };
                if !st.bit(s0.wrapping_add(k as u32)) {
                    continue;
                }
            }
            let t = (i as f32 + 0.5 - ma) / (mb - ma);
            let minor = na + t * (nb - na);
            // A line exactly on a pixel boundary touches two diamonds only at their
            // corners; the spec perturbs it (3.4.1) without saying which way. Like
            // llvmpipe, the lower (left) pixel takes it: the interval (j, j + 1].
            let j = minor.ceil() as i32 - 1;
            let (x, y) = if self.x_major { (i, j) } else { (j, i) };
            if x < r[0] || x >= r[2] || y < r[1] || y >= r[3] {
                continue;
            }
            let t = t.clamp(0.0, 1.0);
            // Perspective-correct weight of the second end point.
            let (wa, wb) = (a.inv_w * (1.0 - t), b.inv_w * t);
            let tp = if wa + wb != 0.0 { wb / (wa + wb) } else { t };
            for (k, nk) in n.iter_mut().enumerate().take(nattr) {
                *nk = a.attr[k] + tp * (b.attr[k] - a.attr[k]);
            }
            let color = self.flat.unwrap_or([n[0], n[1], n[2], n[3]]);
            let z = a.z + t * (b.z - a.z);
            let zi = crate::fragment::depth_value(z, state.depth_max);
            let color = if self.units > 0 {
                // The derivatives along the segment (per window-space length l) in the
                // x slot: ρ is then equation 3.18's, the texture's λ for lines.
                let len = (b.x - a.x).hypot(b.y - a.y);
                let ws = wa + wb;
                let dtp = if ws != 0.0 && len > 0.0 {
                    a.inv_w * b.inv_w / (ws * ws) / len
                } else {
                    0.0
                };
                let mut along = [0.0f32; NATTR];
                for (k, d) in along.iter_mut().enumerate().take(nattr) {
                    *d = (b.attr[k] - a.attr[k]) * dtp;
                }
                tex_coords(self.units, &n, &along, &zero, &mut tc);
                state.texturing.apply(color, &tc)
            } else {
                color
            };
            let color = match &state.sum_fog {
                Some(sf) => sf.apply(color, &n, 1.0),
                None => color,
            };
            for sy in (y * g).max(rs[1])..((y + 1) * g).min(rs[3]) {
                for sx in (x * g).max(rs[0])..((x + 1) * g).min(rs[2]) {
                    state.fragment(tile, sx, sy, zi, color);
                }
            }
        }
    }
}

/// A window position in pixels of `grid` × `grid` samples (the vertex itself for 1).
fn in_pixels(v: &WinVertex, grid: i32) -> WinVertex {
    let mut p = *v;
    if grid > 1 {
        p.x /= grid as f32;
        p.y /= grid as f32;
    }
    p
}

/// A non-antialiased point: the w×w square of fragments of spec 3.3.1.
pub struct Point {
    pub bbox: [i32; 4],
    v: WinVertex,
    units: usize,
    /// A multisample point (spec 3.3.3): only the samples whose centres lie in the
    /// disc of this radius around the point.
    radius: Option<f32>,
}

impl Point {
    /// The square of `width` pixels: an odd width centred on the pixel holding the
    /// point, an even one on the pixel corner nearest to it. Positions snap to 1/256
    /// pixel first, as llvmpipe's do.
    ///
    /// With whole pixels (`DrawState::pixel_grid` > 1) `width` counts pixels and the
    /// square covers all their samples.
    pub fn setup(v: &WinVertex, width: i32, state: &DrawState) -> Option<Point> {
        let g = state.pixel_grid;
        let p = in_pixels(v, g);
        let (sx, sy) = (snap(p.x)?, snap(p.y)?);
        let corner = |s: i64| -> i32 {
            if width % 2 == 1 {
                (s.div_euclid(ONE) - (width as i64 - 1) / 2) as i32
            } else {
                ((s + HALF).div_euclid(ONE) - width as i64 / 2) as i32
            }
        };
        let (x0, y0) = (corner(sx), corner(sy));
        let square = [x0, y0, x0 + width, y0 + width].map(|c| c.saturating_mul(g));
        let bbox = intersect(square, state.clip_rect);
        if bbox[0] >= bbox[2] || bbox[1] >= bbox[3] {
            return None;
        }
        Some(Point {
            bbox,
            v: *v,
            units: state.texturing.coord_units(),
            radius: None,
        })
    }

    /// A point on a multisample framebuffer: the disc of `diameter` samples.
    pub fn disc(v: &WinVertex, diameter: f32, state: &DrawState) -> Option<Point> {
        if !(v.x.is_finite() && v.y.is_finite()) || v.x.abs().max(v.y.abs()) > MAX_COORD {
            return None;
        }
        let r = diameter / 2.0;
        let bbox = [
            (v.x - r).floor() as i32,
            (v.y - r).floor() as i32,
            (v.x + r).ceil() as i32 + 1,
            (v.y + r).ceil() as i32 + 1,
        ];
        let bbox = intersect(bbox, state.clip_rect);
        if bbox[0] >= bbox[2] || bbox[1] >= bbox[3] {
            return None;
        }
        Some(Point {
            bbox,
            v: *v,
            units: state.texturing.coord_units(),
            radius: Some(r),
        })
    }

    pub fn rasterize(&self, tile: &mut TileMut<'_>, state: &DrawState) {
        let Some(r) = in_tile(self.bbox, tile) else {
            return;
        };
        let a = &self.v.attr;
        let color = [a[0], a[1], a[2], a[3]];
        let zero = [0.0f32; NATTR];
        let mut tc = [crate::fragment::texturing::TexCoord::default(); MAX_TEXTURE_UNITS];
        let color = if self.units > 0 {
            tex_coords(self.units, a, &zero, &zero, &mut tc);
            state.texturing.apply(color, &tc)
        } else {
            color
        };
        let color = match &state.sum_fog {
            Some(sf) => sf.apply(color, a, 1.0),
            None => color,
        };
        let zi = crate::fragment::depth_value(self.v.z, state.depth_max);
        for y in r[1]..r[3] {
            for x in r[0]..r[2] {
                if let Some(radius) = self.radius {
                    let (dx, dy) = (x as f32 + 0.5 - self.v.x, y as f32 + 0.5 - self.v.y);
                    if dx * dx + dy * dy > radius * radius {
                        continue;
                    }
                }
                state.fragment(tile, x, y, zi, color);
            }
        }
    }
}

#[cfg(test)]
mod tests {

    #[test]
    fn row_runs_step_to_the_runs_covered_run_finds() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let signed = |r: u64, bits: u32| -> i64 {
            let v = (r >> 4) as i64 >> (60 - bits);
            if r & 1 == 0 { v } else { -v }
        };
        for case in 0..200_000 {
            let width = [1i64, 5, 64, 300][case % 4];
            let mut row = [0i64; 3];
            let (mut sx, mut sy) = ([0i64; 3], [0i64; 3]);
            for k in 0..3 {
                let b = (next() % 36) as u32 + 1;
                sx[k] = if next() % 7 == 0 {
                    0
                } else {
                    signed(next(), b)
                };
                sy[k] = if next() % 7 == 0 {
                    0
                } else {
                    signed(next(), b)
                };
                row[k] = signed(next(), b + 8);
            }
            let mut runs = RowRuns::new(&row, &sx, &sy, width);
            for _ in 0..40 {
                assert_eq!(
                    runs.next(),
                    covered_run(&row, &sx, width),
                    "{row:?} {sx:?} {sy:?}"
                );
                for k in 0..3 {
                    row[k] += sy[k];
                }
            }
        }
    }

    use super::*;

    /// A xorshift stream: `next(m)` draws from 0..m.
    fn draws(mut seed: u64) -> impl FnMut(u64) -> u64 {
        move |m| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed % m
        }
    }

    /// A random counter-clockwise triangle (snapped vertices xs, ys) of coordinates
    /// below `scale` (fixed point) and `offset` below zero, every fifth a sliver, or
    /// None for a degenerate one; `next(m)` draws from 0..m.
    fn random_triangle(
        next: &mut impl FnMut(u64) -> u64,
        case: usize,
        scale: u64,
        offset: i64,
    ) -> Option<([i64; 3], [i64; 3])> {
        let mut xs: [i64; 3] = std::array::from_fn(|_| next(scale) as i64 - offset);
        let mut ys: [i64; 3] = std::array::from_fn(|_| next(scale) as i64 - offset);
        if case.is_multiple_of(5) {
            // A sliver: the third vertex near the first edge's middle.
            xs[2] = (xs[0] + xs[1]) / 2 + next(9) as i64 - 4;
            ys[2] = (ys[0] + ys[1]) / 2 + next(9) as i64 - 4;
        }
        let area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]);
        if area < 0 {
            xs.swap(1, 2);
            ys.swap(1, 2);
        }
        (area != 0).then_some((xs, ys))
    }

    /// `rows_in_strip` keeps every row in which a column of the strip has a covered
    /// centre: slivers, steep and flat triangles, strips of one column and wide ones.
    #[test]
    fn rows_in_strip_keeps_every_covered_row() {
        let mut next = draws(0x9e37_79b9_7f4a_7c15u64);
        let mut trimmed = 0;
        for case in 0..20_000 {
            let scale = [40, 300, 3000][case % 3] * ONE as u64;
            let Some((xs, ys)) = random_triangle(&mut next, case, scale, 200) else {
                continue;
            };
            let (edge, bias) = edges(&xs, &ys);
            let (bx, by) = (
                pixel_span(*xs.iter().min().unwrap(), *xs.iter().max().unwrap()),
                pixel_span(*ys.iter().min().unwrap(), *ys.iter().max().unwrap()),
            );
            if bx.0 >= bx.1 || by.0 >= by.1 {
                continue;
            }
            let bbox = [bx.0, by.0, bx.1, by.1];
            let a = bx.0 + next((bx.1 - bx.0) as u64) as i32;
            let b = a + 1 + next((bx.1 - a) as u64) as i32;
            let r = [a, bbox[1], b, bbox[3]];
            let snapped = [0, 1, 2].map(|i| [xs[i], ys[i]]);
            let kept = rows_in_strip(&snapped, bbox, r);
            for y in r[1]..r[3] {
                let row: [i64; 3] = std::array::from_fn(|k| {
                    let [ea, eb, ec] = edge[k];
                    ea * (a as i64 * ONE + HALF) + eb * (y as i64 * ONE + HALF) + ec + bias[k]
                });
                let step = edge.map(|[ea, _, _]| ea * ONE);
                let (lo, hi) = covered_run(&row, &step, (b - a) as i64);
                let inside = kept.is_some_and(|k| (k[1]..k[3]).contains(&y));
                assert!(
                    lo >= hi || inside,
                    "{xs:?} {ys:?} strip {a}..{b} row {y}: {kept:?}"
                );
                trimmed += usize::from(!inside);
            }
        }
        // The trimming does trim.
        assert!(trimmed > 10_000, "{trimmed}");
    }

    /// `pixel_rows_in_strip` keeps every pixel row in which a sample (at the four
    /// positions of `SAMPLE_POS_16`) of the strip's pixels is covered.
    #[test]
    fn pixel_rows_in_strip_keeps_every_covered_sample_row() {
        let kone = MSAA_K as i64 * ONE;
        let mut next = draws(0x2545_f491_4f6c_dd1du64);
        let mut trimmed = 0;
        for case in 0..6_000 {
            let scale = [20, 150, 1500][case % 3] * kone as u64;
            let Some((xs, ys)) = random_triangle(&mut next, case, scale, 300) else {
                continue;
            };
            let (edge, bias) = edges(&xs, &ys);
            let px = |v: i64| v.div_euclid(kone) as i32;
            let (p0, p1) = (
                px(*xs.iter().min().unwrap()),
                px(*xs.iter().max().unwrap()) + 1,
            );
            let (q0, q1) = (
                px(*ys.iter().min().unwrap()),
                px(*ys.iter().max().unwrap()) + 1,
            );
            let a = p0 + next((p1 - p0) as u64) as i32;
            let b = a + 1 + next((p1 - a) as u64) as i32;
            let snapped = [0, 1, 2].map(|i| [xs[i], ys[i]]);
            let kept = pixel_rows_in_strip(&snapped, kone, [a, q0, b, q1]);
            for py in q0..q1 {
                let covered = (a..b).any(|p| {
                    SAMPLE_POS_16.iter().any(|pos| {
                        let x = p as i64 * kone + pos[0] as i64 * kone / 16;
                        let y = py as i64 * kone + pos[1] as i64 * kone / 16;
                        (0..3).all(|k| {
                            let [ea, eb, ec] = edge[k];
                            ea * x + eb * y + ec + bias[k] >= 0
                        })
                    })
                });
                let inside = kept.is_some_and(|k| (k[1]..k[3]).contains(&py));
                assert!(
                    !covered || inside,
                    "{xs:?} {ys:?} strip {a}..{b} row {py}: {kept:?}"
                );
                trimmed += usize::from(!inside);
            }
        }
        assert!(trimmed > 1_000, "{trimmed}");
    }

    #[test]
    fn pixel_span_takes_centres_inside() {
        // [0.5, 2.5] covers the centres of pixels 0, 1 and 2.
        assert_eq!(pixel_span(128, 640), (0, 3));
        // [0.6, 2.4]: only pixel 1's centre.
        assert_eq!(pixel_span(154, 614), (1, 2));
        assert_eq!(pixel_span(-300, -100), (-1, 0));
    }

    #[test]
    fn snap_rounds_as_f32_round() {
        let mut vals = vec![0.0f32, -0.0, 1e-30, -1e-30, MAX_COORD, -MAX_COORD];
        // Ties (k/512 ± nothing), their neighbours, and values far from the origin.
        for k in -4000i32..4000 {
            let t = k as f32 / 512.0;
            vals.extend([
                t,
                f32::from_bits(t.to_bits() + 1),
                f32::from_bits(t.to_bits().wrapping_sub(1)),
            ]);
            let far = k as f32 * 1048.5731;
            vals.extend([far, far + 1.0 / 512.0, far - 1.0 / 512.0]);
        }
        for v in vals
            .into_iter()
            .filter(|v| v.is_finite() && v.abs() <= MAX_COORD)
        {
            assert_eq!(snap(v), Some((v * ONE as f32).round() as i64), "{v}");
        }
        assert_eq!(snap(f32::NAN), None);
        assert_eq!(snap(MAX_COORD * 2.0), None);
    }
}
