//! Lines and points as the rasterizer receives them (spec 3.3, 3.4): the one-pixel
//! fast paths of `setup`, wide aliased lines as parallelograms with ends parallel to
//! the minor axis (the spec's column of w fragments per major-axis step, edge pixels
//! decided by the triangle fill rule as llvmpipe does), antialiased ones in `smooth`,
//! and the line stipple counter that runs on through strips and loops.

use super::setup::{Line, Point};
use super::smooth::Smooth;
use super::sprite::Sprite;
use super::stipple::{aliased_point_width, smooth_point_diameter};
use super::{DrawState, Rasterizer, WinVertex};
use crate::framebuffer::Framebuffer;
use std::sync::Arc;

/// The vertex a fraction `t` of the way from `a` to `b` in window space: position, depth
/// and 1/w linearly, the attributes perspective-correctly (equation 3.4).
fn between(a: &WinVertex, b: &WinVertex, t: f32) -> WinVertex {
    let mut v = *a;
    v.x = a.x + t * (b.x - a.x);
    v.y = a.y + t * (b.y - a.y);
    v.z = a.z + t * (b.z - a.z);
    v.inv_w = a.inv_w + t * (b.inv_w - a.inv_w);
    let (wa, wb) = (a.inv_w * (1.0 - t), b.inv_w * t);
    let tp = if wa + wb != 0.0 { wb / (wa + wb) } else { t };
    for (k, o) in v.attr.iter_mut().enumerate() {
        *o = a.attr[k] + tp * (b.attr[k] - a.attr[k]);
    }
    v
}

impl Rasterizer {
    /// Line segments of one Begin/End continue the stipple; independent segments and
    /// each polygon outlined in LINE mode start it again (spec 3.4.2, 3.5.4).
    pub fn reset_line_stipple(&mut self) {
        self.stipple_counter = 0;
    }

    pub(super) fn submit_line(
        &mut self,
        fb: &mut Framebuffer,
        state: &Arc<DrawState>,
        v: [&WinVertex; 2],
        flat: Option<[f32; 4]>,
    ) {
        let p = &state.prims;
        let s0 = self.stipple_counter;
        let ends = v.map(|e| super::setup::snap_line_end(e, state.scale));
        let v = [&ends[0], &ends[1]];
        if state.multisample_rasterization() {
            self.multisample_line(fb, state, v, flat);
            return;
        }
        if p.line_smooth {
            let stipple = p.line_stipple.map(|st| (st, s0));
            let (prim, pieces) = Smooth::line(v, p.smooth_line_width, flat, state, stipple);
            self.stipple_counter = s0.wrapping_add(pieces);
            self.queue(fb, state, prim);
            return;
        }
        // One pixel wide (of `pixel_grid` samples when MULTISAMPLE is off on a
        // multisample framebuffer).
        if p.line_width == state.pixel_grid {
            self.stipple_counter = s0.wrapping_add(Line::fragments(v, state.pixel_grid));
            if let Some(mut l) = Line::setup(v, state, flat) {
                l.stipple = p.line_stipple.map(|st| (st, s0));
                let si = self.state_index(state);
                self.push(fb, si, l);
            }
            return;
        }
        self.wide_line(fb, state, v, flat);
    }

    /// One stretch of a line drawn as a quad's two triangles, never polygon-stippled.
    fn line_quad(
        &mut self,
        fb: &mut Framebuffer,
        state: &Arc<DrawState>,
        c: &[WinVertex; 4],
        flat: Option<[f32; 4]>,
    ) {
        for tri in [[0, 1, 2], [0, 2, 3]] {
            self.queue_triangle(fb, state, tri.map(|i| &c[i]), flat, false);
        }
    }

    /// A wide aliased line: the parallelogram reaching w/2 either side of the segment
    /// along the minor axis, cut into the stretches of columns (rows, y-major) that the
    /// stipple produces, each drawn as two triangles.
    fn wide_line(
        &mut self,
        fb: &mut Framebuffer,
        state: &Arc<DrawState>,
        v: [&WinVertex; 2],
        flat: Option<[f32; 4]>,
    ) {
        let [a, b] = v;
        if !(a.x.is_finite() && a.y.is_finite() && b.x.is_finite() && b.y.is_finite()) {
            return;
        }
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        if dx == 0.0 && dy == 0.0 {
            return;
        }
        let x_major = dx.abs() >= dy.abs();
        let major = |p: &WinVertex| if x_major { p.x } else { p.y };
        let (ma, mb) = (major(a), major(b));
        // Columns are whole pixels: of `g` samples when MULTISAMPLE is off on a
        // multisample framebuffer, so the cuts fall where a single-sample one has them.
        let g = state.pixel_grid.max(1);
        let (pa, pb) = (ma / g as f32, mb / g as f32);
        // The columns from the first vertex up to, not including, the last: centres in
        // [ma, mb) going forwards, in (mb, ma] going backwards (as llvmpipe draws them,
        // measured with an end exactly on a column centre; the spec's diamond-exit
        // rule likewise keeps the start and drops the end). The parallelogram is cut
        // at those columns' outer edges, so the fill rule never decides an end column.
        let (lo, hi) = (pa.min(pb), pa.max(pb));
        let forward = pb >= pa;
        let (first, end) = if forward {
            ((lo - 0.5).ceil() as i64, (hi - 0.5).ceil() as i64)
        } else {
            ((lo - 0.5).floor() as i64 + 1, (hi - 0.5).floor() as i64 + 1)
        };
        let count = (end - first).clamp(0, u32::MAX as i64) as u32;
        let s0 = self.stipple_counter;
        self.stipple_counter = s0.wrapping_add(count);
        let hw = state.prims.line_width as f32 / 2.0;
        let mut draw = |r: &mut Rasterizer, m0: f32, m1: f32| {
            // The stretch [m0, m1] of the major axis (in pixels), as fractions of the
            // segment.
            let (m0, m1) = (m0 * g as f32, m1 * g as f32);
            let (t0, t1) = ((m0 - ma) / (mb - ma), (m1 - ma) / (mb - ma));
            let (p, q) = (between(a, b, t0), between(a, b, t1));
            let mut c = [p, q, q, p];
            for (i, cv) in c.iter_mut().enumerate() {
                let off = if i < 2 { -hw } else { hw };
                if x_major {
                    cv.y += off;
                } else {
                    cv.x += off;
                }
            }
            r.line_quad(fb, state, &c, flat);
        };
        let Some(st) = state.prims.line_stipple else {
            if end > first {
                draw(self, first as f32, end as f32);
            }
            return;
        };
        // Fragment k of the line is column first + k going forwards, end − 1 − k
        // going backwards; draw each stretch of produced columns.
        // Only the columns inside the clip rectangle can produce fragments.
        let cr = state.clip_rect;
        let (clo, chi) = if x_major {
            (cr[0], cr[2])
        } else {
            (cr[1], cr[3])
        };
        let (clo, chi) = (clo.div_euclid(g), (chi + g - 1).div_euclid(g));
        let (klo, khi) = if forward {
            (clo as i64 - first, chi as i64 - first)
        } else {
            (end - chi as i64, end - clo as i64)
        };
        let mut k = klo.clamp(0, count as i64) as u32;
        let count = khi.clamp(0, count as i64) as u32;
        while k < count {
            if !st.bit(s0.wrapping_add(k)) {
                k += 1;
                continue;
            }
            let start = k;
            while k < count && st.bit(s0.wrapping_add(k)) {
                k += 1;
            }
            let (c0, c1) = if forward {
                (first + start as i64, first + k as i64)
            } else {
                (end - k as i64, end - start as i64)
            };
            draw(self, c0 as f32, c1 as f32);
        }
    }

    /// A line on a multisample framebuffer (spec 3.4.4): the antialiasing rectangle
    /// (the line's width across, its length along), cut into the unit-length pieces
    /// the stipple keeps, each piece two triangles covering the samples inside it.
    fn multisample_line(
        &mut self,
        fb: &mut Framebuffer,
        state: &Arc<DrawState>,
        v: [&WinVertex; 2],
        flat: Option<[f32; 4]>,
    ) {
        let [a, b] = v;
        if !(a.x.is_finite() && a.y.is_finite() && b.x.is_finite() && b.y.is_finite()) {
            return;
        }
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let len = dx.hypot(dy);
        if len == 0.0 || !len.is_finite() {
            return;
        }
        // The width of antialiased lines, and unit lengths, in samples.
        let k = state.scale as f32;
        let hw = state.prims.smooth_line_width / 2.0;
        let (nx, ny) = (-dy / len * hw, dx / len * hw);
        let pieces = (len / k).ceil() as u32;
        let s0 = self.stipple_counter;
        self.stipple_counter = s0.wrapping_add(pieces);
        let mut draw = |r: &mut Rasterizer, t0: f32, t1: f32| {
            let (p, q) = (between(a, b, t0), between(a, b, t1));
            let mut c = [p, q, q, p];
            for (i, cv) in c.iter_mut().enumerate() {
                let side = if i == 0 || i == 1 { -1.0 } else { 1.0 };
                cv.x += side * nx;
                cv.y += side * ny;
            }
            r.line_quad(fb, state, &c, flat);
        };
        let Some(st) = state.prims.line_stipple else {
            draw(self, 0.0, 1.0);
            return;
        };
        let unit = k / len;
        let mut i = 0;
        while i < pieces {
            if !st.bit(s0.wrapping_add(i)) {
                i += 1;
                continue;
            }
            let start = i;
            while i < pieces && st.bit(s0.wrapping_add(i)) {
                i += 1;
            }
            draw(self, start as f32 * unit, (i as f32 * unit).min(1.0));
        }
    }

    pub(super) fn submit_point(
        &mut self,
        fb: &mut Framebuffer,
        state: &Arc<DrawState>,
        v: &WinVertex,
    ) {
        if let Some(replace) = state.prims.point_sprite {
            // A sprite ignores POINT_SMOOTH; its sizes are those of smooth points (in
            // pixels: on a multisample framebuffer, k samples each).
            let k = state.scale as f32;
            let size = smooth_point_diameter(v.size / k) * k;
            self.queue(fb, state, Sprite::setup(v, size, replace, state));
        } else if state.multisample_rasterization() {
            // A disc of the antialiased point's diameter (spec 3.3.3), in samples.
            let k = state.scale as f32;
            let diameter = smooth_point_diameter(v.size / k) * k;
            self.queue(fb, state, Point::disc(v, diameter, state));
        } else if state.prims.point_smooth {
            let diameter = smooth_point_diameter(v.size);
            self.queue(fb, state, Smooth::point(v, diameter, state));
        } else {
            // With whole pixels the width counts pixels (the size was scaled to samples).
            let width = aliased_point_width(v.size / state.pixel_grid as f32);
            self.queue(fb, state, Point::setup(v, width, state));
        }
    }
}
