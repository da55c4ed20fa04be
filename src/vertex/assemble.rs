//! Primitive assembly (spec 2.6.1): the vertices of one glBegin/glEnd become points,
//! lines and polygons, which are clipped, culled by facing, offset in depth (3.5.5) and
//! handed to the rasterizer in their face's polygon mode (3.5.4): filled, as the edges
//! their edge flags mark (2.6.2), or as the vertices that start such edges.

use std::sync::Arc;

use glam::{Mat4, Vec4};

use super::VertexProgram;
use super::clip::{ClipVertex, clip_line, clip_polygon, outcode};
use super::feedback::Output;
use crate::framebuffer::Framebuffer;
use crate::gl::*;
use crate::raster::{ATTR_COLOR, ATTR_SECONDARY, DrawState, WinVertex};
use crate::state::State;

/// What assembly needs of the point, line and polygon state, snapshotted at glBegin.
#[derive(Clone, Debug, PartialEq)]
pub struct PrimSetup {
    /// The modelview matrix and a, b, c when the size attenuates with distance.
    attenuation: Option<(Mat4, [f32; 3])>,
    size: f32,
    size_min: f32,
    size_max: f32,
    /// Polygon mode of front and back faces.
    mode: [GLenum; 2],
    /// Polygon offset: factor and units, and whether it applies in POINT, LINE, FILL.
    offset: (f32, f32),
    offset_in: [bool; 3],
    /// Polygon stipple enabled: with a non-fill mode, it sends quads through llvmpipe's
    /// primitive pipeline (see `Sink::assemble`, GL_QUADS).
    stipple: bool,
}

impl PrimSetup {
    pub fn new(s: &State) -> PrimSetup {
        let p = &s.points;
        let pg = &s.polygon;
        PrimSetup {
            attenuation: (p.attenuation != [1.0, 0.0, 0.0])
                .then(|| (*s.modelview(), p.attenuation)),
            size: p.size,
            size_min: p.size_min,
            size_max: p.size_max,
            mode: [pg.mode_front, pg.mode_back],
            offset: (pg.offset_factor, pg.offset_units),
            offset_in: [pg.offset_point, pg.offset_line, pg.offset_fill],
            stipple: pg.stipple,
        }
    }

    /// Follow a change of the modelview matrix: as `new` would.
    pub fn set_matrices(&mut self, s: &State) {
        if let Some((mv, _)) = &mut self.attenuation {
            *mv = *s.modelview();
        }
    }

    /// The derived point size of a vertex at `obj` (spec 3.3): the size times
    /// √(1 / (a + b·d + c·d²)), d its eye-coordinate distance from the eye (spec 3.3;
    /// Mesa approximates it by |z_eye|, as the spec allows only for fog, and piglit's
    /// point-attenuation expects that), clamped to [POINT_SIZE_MIN, POINT_SIZE_MAX].
    /// (The fade threshold applies only with multisampling, which softgl has not: the
    /// width is the derived size.)
    pub fn point_size(&self, obj: Vec4) -> f32 {
        let size = match &self.attenuation {
            None => self.size,
            Some((mv, [a, b, c])) => {
                let d = (*mv * obj).truncate().length();
                let f = a + b * d + c * d * d;
                if f > 0.0 {
                    self.size * (1.0 / f).sqrt()
                } else {
                    self.size
                }
            }
        };
        size.max(self.size_min).min(self.size_max)
    }

    fn offset_enabled(&self, mode: GLenum) -> bool {
        match mode {
            GL_POINT => self.offset_in[0],
            GL_LINE => self.offset_in[1],
            _ => self.offset_in[2],
        }
    }
}

/// Polygon offset (spec 3.5.5): o = m·factor + r·units, m the polygon's largest depth
/// slope max(|∂z/∂x|, |∂z/∂y|) from its plane (Newell's normal, exact for a triangle),
/// r the depth buffer's resolution as Mesa takes it: two steps of a 24-bit buffer
/// (measured: units = 1 moves depth by 2 of 2^24 − 1).
fn depth_offset(win: &[WinVertex], factor: f32, units: f32, depth_max: u32) -> f32 {
    let mut n = [0.0f64; 3];
    for i in 0..win.len() {
        let (p, q) = (&win[i], &win[(i + 1) % win.len()]);
        let (px, py, pz) = (p.x as f64, p.y as f64, p.z as f64);
        let (qx, qy, qz) = (q.x as f64, q.y as f64, q.z as f64);
        n[0] += (py - qy) * (pz + qz);
        n[1] += (pz - qz) * (px + qx);
        n[2] += (px - qx) * (py + qy);
    }
    let m = if n[2] != 0.0 {
        (n[0] / n[2]).abs().max((n[1] / n[2]).abs())
    } else {
        0.0
    };
    let steps = if depth_max > 0 {
        depth_max
    } else {
        (1 << 24) - 1
    } as f64;
    (m * factor as f64 + units as f64 * 2.0 / steps) as f32
}

/// Where assembled primitives go.
pub struct Sink<'a> {
    pub vp: &'a VertexProgram,
    /// The rasterizer in GL_RENDER mode, the selection or feedback sink otherwise (it
    /// takes the rasterizer's calls, so assembly reads the same in every mode).
    pub raster: Output<'a>,
    pub fb: &'a mut Framebuffer,
    pub state: &'a Arc<DrawState>,
    /// Drawn by glCallList: Mesa compiles a list's quads into triangles cut along
    /// v1–v3 (llvmpipe and softpipe alike), where its immediate quads may take v0–v2.
    pub in_list: bool,
    /// Drawn by glDrawElements or glDrawRangeElements: Mesa hands llvmpipe an indexed
    /// draw's quads as triangles cut along v1–v3 too (measured: a quad a-b-c-b of
    /// elements draws nothing there, and a bow-tie's halves are those of flat shading).
    pub indexed: bool,
    /// Drawn by glRect: a polygon (spec 2.10), which Mesa draws as a quad, so that
    /// feedback and selection show it cut along v1–v3.
    pub rect: bool,
    /// Each vertex of the batch being assembled filled: its guard-band outcode and
    /// window coordinates, found once for all the triangles that share it (storage
    /// the context lends from batch to batch).
    pub pre: Vec<(u16, WinVertex)>,
}

/// How a filled polygon is cut into triangles, in Mesa's order (which feedback shows).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cut {
    /// A fan from the first vertex.
    Fan,
    /// A separate quad a-b-c-d as a-b-d, b-c-d (llvmpipe's primitive pipeline).
    QuadBD,
    /// A quad strip's quad, given as v0 v1 v3 v2: v2-v0-v3, v0-v1-v3 (Mesa's order in
    /// feedback and selection, the last vertex provoking; the same triangles as the fan).
    Strip,
    /// The same triangles in the other order, v0-v1-v3 then v2-v0-v3, as llvmpipe's
    /// rasterizer takes them (measured on bow-tie quads, where the two overlap and the
    /// last one shows; the spec leaves non-convex quads undefined).
    StripRender,
    /// A fan from the first vertex with that vertex last in each triangle: v1-v2-v0,
    /// v2-v3-v0, … (Mesa's primitive pipeline, which feedback and selection take).
    FanLast,
}

/// A vertex of a strip or fan: edge flags apply only to separate triangles, quads and
/// polygons (spec 2.6.2), so every edge of the others is a boundary.
fn boundary(v: &ClipVertex) -> ClipVertex {
    ClipVertex { edge: true, ..*v }
}

impl Sink<'_> {
    /// Whether llvmpipe's draw module would send these quads through its primitive
    /// pipeline rather than straight to its rasterizer: always for feedback and
    /// selection, and for outlines, stipple, or any vertex outside the view volume.
    fn takes_pipeline(&self, v: &[ClipVertex]) -> bool {
        let setup = &self.vp.prims;
        !matches!(self.raster, Output::Render(_))
            || setup.mode != [GL_FILL, GL_FILL]
            || setup.stipple
            || v.iter().any(|p| outcode(p, 1.0) != 0)
    }

    fn flat_color(&self, v: &ClipVertex) -> Option<[f32; 4]> {
        self.vp
            .flat
            .then(|| [v.attr[0], v.attr[1], v.attr[2], v.attr[3]])
    }

    pub fn triangle(
        &mut self,
        a: &ClipVertex,
        b: &ClipVertex,
        c: &ClipVertex,
        provoking: &ClipVertex,
    ) {
        if self.vp.prims.mode == [GL_FILL, GL_FILL] {
            // What `polygon` would do, without copying the vertices.
            return self.fill_triangle([a, b, c], provoking);
        }
        self.polygon(&[*a, *b, *c], provoking, Cut::Fan);
    }

    /// A polygon in its face's mode (spec 3.5.4). Filled, it is cut into triangles that
    /// are clipped one by one, as Mesa does (with per-vertex colours the diagonal
    /// shows), as `cut` says. As points or outlines it is clipped whole, its facing taken
    /// from its window-space area (2.14.1), culled and offset, and its edge flags say
    /// which vertices and edges are drawn.
    pub fn polygon(&mut self, poly: &[ClipVertex], provoking: &ClipVertex, cut: Cut) {
        let setup = &self.vp.prims;
        if setup.mode == [GL_FILL, GL_FILL] {
            return self.fill(poly, provoking, cut);
        }
        let g = self.vp.guard;
        let mut all_in = true;
        let mut common = !0u16;
        for v in poly {
            let c = outcode(v, 1.0);
            all_in &= c == 0;
            common &= outcode(v, g);
        }
        if common != 0 {
            return;
        }
        // Outlines and vertices show where the polygon meets the view volume itself,
        // not the guard band: clip exactly.
        let clipped: Vec<ClipVertex>;
        let verts: &[ClipVertex] = if all_in {
            poly
        } else {
            clipped = clip_polygon(poly, 1.0, self.vp.nattr)
                .into_iter()
                .filter(|v| v.clip.w > 0.0)
                .collect();
            &clipped
        };
        let n = verts.len();
        if n < 3 {
            return;
        }
        let mut win: Vec<WinVertex> = verts.iter().map(|v| self.vp.window(v)).collect();
        let Some(front) = self.facing(&win) else {
            return;
        };
        let mode = setup.mode[if front { 0 } else { 1 }];
        if mode == GL_FILL {
            return self.fill(poly, provoking, cut);
        }
        // The colours of the side it shows, and the provoking vertex's when flat.
        let flat = self.vp.face_colors(&mut win, provoking, front);
        self.offset(&mut win, mode);
        if mode == GL_POINT {
            for (w, v) in win.iter().zip(verts) {
                if v.edge {
                    let mut p = *w;
                    if let Some(c) = flat {
                        p.attr[ATTR_COLOR..ATTR_COLOR + 4].copy_from_slice(&c);
                    }
                    self.raster.point(self.fb, self.state, &p);
                }
            }
        } else {
            self.raster.reset_line_stipple();
            for i in 0..n {
                if verts[i].edge {
                    let (a, b) = (&win[i], &win[(i + 1) % n]);
                    self.raster.line(self.fb, self.state, [a, b], flat);
                }
            }
        }
    }

    /// Whether a window-space polygon faces front (spec 2.14.1); None when culled.
    fn facing(&self, win: &[WinVertex]) -> Option<bool> {
        self.facing_of(win.len(), |i| &win[i])
    }

    /// [`Sink::facing`] of the polygon of `n` vertices whose i-th is `at(i)`.
    fn facing_of<'w>(&self, n: usize, at: impl Fn(usize) -> &'w WinVertex) -> Option<bool> {
        let mut area2 = 0.0f64;
        for i in 0..n {
            let (p, q) = (at(i), at((i + 1) % n));
            area2 += p.x as f64 * q.y as f64 - q.x as f64 * p.y as f64;
        }
        let front = (area2 > 0.0) == self.vp.front_ccw;
        match self.vp.cull {
            Some(GL_FRONT_AND_BACK) => None,
            Some(GL_FRONT) if front => None,
            Some(GL_BACK) if !front => None,
            _ => Some(front),
        }
    }

    /// Polygon offset (spec 3.5.5) of the polygon `win`, when enabled for `mode`.
    fn offset(&self, win: &mut [WinVertex], mode: GLenum) {
        let setup = &self.vp.prims;
        if setup.offset_enabled(mode) {
            let (factor, units) = setup.offset;
            let o = depth_offset(win, factor, units, self.state.depth_max);
            for w in win {
                w.z += o;
            }
        }
    }

    fn fill(&mut self, poly: &[ClipVertex], provoking: &ClipVertex, cut: Cut) {
        if let [a, b, c, d] = poly {
            match cut {
                Cut::QuadBD => {
                    self.fill_triangle([a, b, d], provoking);
                    return self.fill_triangle([b, c, d], provoking);
                }
                Cut::Strip => {
                    self.fill_triangle([d, a, c], provoking);
                    return self.fill_triangle([a, b, c], provoking);
                }
                Cut::StripRender => {
                    self.fill_triangle([a, b, c], provoking);
                    return self.fill_triangle([d, a, c], provoking);
                }
                Cut::Fan | Cut::FanLast => {}
            }
        }
        if cut == Cut::FanLast {
            for i in 1..poly.len().saturating_sub(1) {
                self.fill_triangle([&poly[i], &poly[i + 1], &poly[0]], provoking);
            }
            return;
        }
        for i in 1..poly.len().saturating_sub(1) {
            self.fill_triangle([&poly[0], &poly[i], &poly[i + 1]], provoking);
        }
    }

    /// One filled triangle: clipped, culled, offset, rasterized.
    fn fill_triangle(&mut self, t: [&ClipVertex; 3], provoking: &ClipVertex) {
        let g = self.vp.guard;
        let codes = t.map(|v| outcode(v, g));
        if codes.iter().all(|&c| c == 0) {
            // The common case, inside the guard band: no clipping, no allocation.
            let mut win = t.map(|v| self.vp.window(v));
            if let Some(flat) = self.face_and_offset(&mut win, provoking) {
                self.raster
                    .triangle(self.fb, self.state, win.each_ref(), flat);
            }
            return;
        }
        if codes[0] & codes[1] & codes[2] != 0 {
            return;
        }
        let mut win: Vec<WinVertex> = clip_polygon(&t.map(|v| *v), g, self.vp.nattr)
            .iter()
            .filter(|v| v.clip.w > 0.0)
            .map(|v| self.vp.window(v))
            .collect();
        if win.len() >= 3 {
            self.fill_window(&mut win, provoking, true);
        }
    }

    /// Find each vertex's outcode and window coordinates once (`pre`), for
    /// [`Sink::fill_pre`].
    fn prepare(&mut self, v: &[ClipVertex]) {
        let g = self.vp.guard;
        let vp = self.vp;
        self.pre.clear();
        self.pre
            .extend(v.iter().map(|v| (outcode(v, g), vp.window(v))));
    }

    /// [`Sink::fill_triangle`] of the vertices `v[i]`, `v[j]`, `v[k]` with what
    /// [`Sink::prepare`] found of them: the same triangle, its window vertices not found
    /// again for each triangle that shares them.
    fn fill_pre(&mut self, v: &[ClipVertex], t: [usize; 3], provoking: &ClipVertex) {
        if t.iter().all(|&i| self.pre[i].0 == 0) {
            // Culled before the vertices are copied; the copy is one that the side's
            // colours and offset may change (the rasterizer packs what it reads of it).
            let Some(front) = self.facing_of(3, |i| &self.pre[t[i]].1) else {
                return;
            };
            let [a, b, c] = t;
            if self.keeps_window_vertices(front) {
                // Neither side colours nor offset change them: no copy.
                let pre = &self.pre;
                let win = [&pre[a].1, &pre[b].1, &pre[c].1];
                self.raster.triangle(self.fb, self.state, win, None);
                return;
            }
            let mut win = [self.pre[a].1, self.pre[b].1, self.pre[c].1];
            let flat = self.face_colors_and_offset(&mut win, provoking, front);
            self.raster
                .triangle(self.fb, self.state, win.each_ref(), flat);
            return;
        }
        // Clipping: as fill_triangle does it.
        self.fill_triangle(t.map(|i| &v[i]), provoking);
    }

    /// Whether [`Sink::face_colors_and_offset`] of a filled polygon facing `front`
    /// leaves its window vertices as they are and gives no flat colour: smooth
    /// shading, the front colours, no polygon offset.
    fn keeps_window_vertices(&self, front: bool) -> bool {
        let vp = self.vp;
        !vp.flat
            && (front || !vp.lighting.as_ref().is_some_and(|l| l.two_side))
            && !vp.prims.offset_enabled(GL_FILL)
    }

    /// [`Sink::fill`] of the polygon `v[base..base + n]` with what [`Sink::prepare`]
    /// found of its vertices.
    fn fill_indexed(
        &mut self,
        v: &[ClipVertex],
        base: usize,
        n: usize,
        provoking: &ClipVertex,
        cut: Cut,
    ) {
        let (a, b, c, d) = (base, base + 1, base + 2, base + 3);
        if n == 4 {
            match cut {
                Cut::QuadBD => {
                    self.fill_pre(v, [a, b, d], provoking);
                    return self.fill_pre(v, [b, c, d], provoking);
                }
                Cut::Strip => {
                    self.fill_pre(v, [d, a, c], provoking);
                    return self.fill_pre(v, [a, b, c], provoking);
                }
                Cut::StripRender => {
                    self.fill_pre(v, [a, b, c], provoking);
                    return self.fill_pre(v, [d, a, c], provoking);
                }
                Cut::Fan | Cut::FanLast => {}
            }
        }
        if cut == Cut::FanLast {
            for i in 1..n.saturating_sub(1) {
                self.fill_pre(v, [base + i, base + i + 1, base], provoking);
            }
            return;
        }
        for i in 1..n.saturating_sub(1) {
            self.fill_pre(v, [base, base + i, base + i + 1], provoking);
        }
    }

    /// Culling, the colours of the side a filled polygon shows, and polygon offset:
    /// None when culled, else the flat colour (`VertexProgram::face_colors`).
    fn face_and_offset(
        &self,
        win: &mut [WinVertex],
        provoking: &ClipVertex,
    ) -> Option<Option<[f32; 4]>> {
        let front = self.facing(win)?;
        Some(self.face_colors_and_offset(win, provoking, front))
    }

    /// [`Sink::face_and_offset`] of a filled polygon that faces `front`.
    fn face_colors_and_offset(
        &self,
        win: &mut [WinVertex],
        provoking: &ClipVertex,
        front: bool,
    ) -> Option<[f32; 4]> {
        let flat = self.vp.face_colors(win, provoking, front);
        self.offset(win, GL_FILL);
        flat
    }

    /// A filled triangle after clipping (`clipped`: cut into the convex polygon
    /// `win`): culled, offset, rasterized as a fan.
    fn fill_window(&mut self, win: &mut [WinVertex], provoking: &ClipVertex, clipped: bool) {
        let Some(flat) = self.face_and_offset(win, provoking) else {
            return;
        };
        // Mesa's clipper hands a cut triangle on as a fan with its first vertex last,
        // which feedback shows (measured); the rasterizer fills the same triangles.
        let last = clipped && !matches!(self.raster, Output::Render(_));
        for i in 1..win.len() - 1 {
            let tri = if last {
                [&win[i], &win[i + 1], &win[0]]
            } else {
                [&win[0], &win[i], &win[i + 1]]
            };
            self.raster.triangle(self.fb, self.state, tri, flat);
        }
    }

    pub fn line(&mut self, a: &ClipVertex, b: &ClipVertex, provoking: &ClipVertex) {
        let flat = self.flat_color(provoking);
        if let Some((a, b)) = clip_line(a, b, self.vp.guard, self.vp.nattr)
            && a.clip.w > 0.0
            && b.clip.w > 0.0
        {
            let (mut wa, mut wb) = (self.vp.window(&a), self.vp.window(&b));
            if flat.is_some() {
                // Flat shading takes the provoking vertex's secondary colour too (2.14.7).
                let sec = &provoking.attr[ATTR_SECONDARY..ATTR_SECONDARY + 3];
                wa.attr[ATTR_SECONDARY..ATTR_SECONDARY + 3].copy_from_slice(sec);
                wb.attr[ATTR_SECONDARY..ATTR_SECONDARY + 3].copy_from_slice(sec);
            }
            self.raster.line(self.fb, self.state, [&wa, &wb], flat);
        }
    }

    pub fn point(&mut self, a: &ClipVertex) {
        // Points are clipped against the exact view volume (spec 2.12).
        if outcode(a, 1.0) == 0 && a.clip.w > 0.0 {
            let w = self.vp.window(a);
            self.raster.point(self.fb, self.state, &w);
        }
    }

    /// Primitive assembly (spec 2.6.1) with the provoking vertices of table 2.12.
    pub fn assemble(&mut self, mode: GLenum, v: &[ClipVertex]) {
        let n = v.len();
        let fill = self.vp.prims.mode == [GL_FILL, GL_FILL];
        // A Begin starts the line stipple again (spec 3.4.2).
        self.raster.reset_line_stipple();
        if fill && !matches!(mode, GL_POINTS | GL_LINES | GL_LINE_STRIP | GL_LINE_LOOP) {
            self.prepare(v);
        }
        match mode {
            GL_POINTS => v.iter().for_each(|p| self.point(p)),
            GL_LINES => {
                for i in (0..n / 2 * 2).step_by(2) {
                    self.raster.reset_line_stipple();
                    self.line(&v[i], &v[i + 1], &v[i + 1]);
                }
            }
            GL_LINE_STRIP | GL_LINE_LOOP if n >= 2 => {
                for i in 0..n - 1 {
                    self.line(&v[i], &v[i + 1], &v[i + 1]);
                }
                if mode == GL_LINE_LOOP {
                    self.line(&v[n - 1], &v[0], &v[0]);
                }
            }
            GL_TRIANGLES if fill => {
                for i in (0..n / 3 * 3).step_by(3) {
                    self.fill_pre(v, [i, i + 1, i + 2], &v[i + 2]);
                }
            }
            GL_TRIANGLES => {
                for i in (0..n / 3 * 3).step_by(3) {
                    self.triangle(&v[i], &v[i + 1], &v[i + 2], &v[i + 2]);
                }
            }
            // Filled, edge flags are not read: no boundary copies.
            GL_TRIANGLE_STRIP if fill => {
                for i in 2..n {
                    let t = if i % 2 == 0 {
                        [i - 2, i - 1, i]
                    } else {
                        [i - 1, i - 2, i]
                    };
                    self.fill_pre(v, t, &v[i]);
                }
            }
            GL_TRIANGLE_FAN if fill => {
                for i in 2..n {
                    self.fill_pre(v, [0, i - 1, i], &v[i]);
                }
            }
            GL_TRIANGLE_STRIP => {
                for i in 2..n {
                    let (a, b, c) = (boundary(&v[i - 2]), boundary(&v[i - 1]), boundary(&v[i]));
                    // Keep every triangle's winding the same as the first's.
                    if i % 2 == 0 {
                        self.triangle(&a, &b, &c, &v[i]);
                    } else {
                        self.triangle(&b, &a, &c, &v[i]);
                    }
                }
            }
            GL_TRIANGLE_FAN => {
                for i in 2..n {
                    let (a, b, c) = (boundary(&v[0]), boundary(&v[i - 1]), boundary(&v[i]));
                    self.triangle(&a, &b, &c, &v[i]);
                }
            }
            GL_QUADS => {
                // llvmpipe's draw module hands quads that need no clipping, outlines or
                // stipple straight to its rasterizer, split along v0–v2; otherwise its
                // primitive pipeline splits them along v1–v3 (softpipe always does, and
                // so do feedback and selection, which always take that pipeline).
                // Measured: one vertex outside the view volume or an enabled clip plane
                // anywhere in the Begin/End moves every quad of it to v1–v3.
                // Mesa trims the vertices no quad uses before it looks. Flat shading
                // takes v1–v3 too (measured on a bow-tie quad, tests/differential.rs).
                // A display list's quads were made triangles when Mesa compiled it, cut
                // along v1–v3 on both drivers (measured, tests/lists.rs).
                let bd = self.in_list
                    || self.indexed
                    || self.vp.flat
                    || self.takes_pipeline(&v[..n / 4 * 4]);
                let cut = if bd { Cut::QuadBD } else { Cut::Fan };
                for i in (0..n / 4 * 4).step_by(4) {
                    if fill {
                        self.fill_indexed(v, i, 4, &v[i + 3], cut);
                    } else {
                        self.polygon(&v[i..i + 4], &v[i + 3], cut);
                    }
                }
            }
            GL_QUAD_STRIP => {
                // The two triangles overlap only in a bow-tie quad, where the last one
                // shows: llvmpipe's rasterizer and its primitive pipeline (as for
                // GL_QUADS above) draw them in opposite orders.
                let cut = if self.takes_pipeline(&v[..n / 2 * 2]) {
                    Cut::Strip
                } else {
                    Cut::StripRender
                };
                let mut i = 0;
                while i + 3 < n {
                    // Filled along the i – i+3 diagonal as llvmpipe and softpipe both do
                    // (measured: the other diagonal moves texels on bumpy strips), in
                    // Mesa's triangle order; i+3 is the provoking vertex (table 2.12).
                    if fill {
                        // `fill`'s two triangles of the quad a b c d, without copies.
                        let (a, b, c, d) = (i, i + 1, i + 3, i + 2);
                        if cut == Cut::Strip {
                            self.fill_pre(v, [d, a, c], &v[c]);
                            self.fill_pre(v, [a, b, c], &v[c]);
                        } else {
                            self.fill_pre(v, [a, b, c], &v[c]);
                            self.fill_pre(v, [d, a, c], &v[c]);
                        }
                    } else {
                        let q = [v[i], v[i + 1], v[i + 3], v[i + 2]].map(|v| boundary(&v));
                        self.polygon(&q, &v[i + 3], cut);
                    }
                    i += 2;
                }
            }
            GL_POLYGON if n >= 3 => {
                // The same triangles either way; feedback shows Mesa's vertex order.
                let render = matches!(self.raster, Output::Render(_));
                let cut = match (render, self.rect) {
                    (true, _) => Cut::Fan,
                    (false, true) => Cut::QuadBD,
                    (false, false) => Cut::FanLast,
                };
                if fill {
                    self.fill_indexed(v, 0, n, &v[0], cut)
                } else {
                    self.polygon(v, &v[0], cut)
                }
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::NATTR;

    /// Assembly of filled triangles, strips, fans, quads, quad strips and polygons with
    /// each vertex's outcode and window coordinates found once (`prepare`, `fill_pre`)
    /// draws exactly what `fill_triangle` of each triangle in turn draws: with vertices
    /// inside the guard band, beyond it (clipped), behind the eye, culled and not.
    #[test]
    fn prepared_assembly_is_fill_triangle_of_each_triangle() {
        use crate::context::{Context, Visual};
        let visual = Visual {
            depth_bits: 24,
            stencil_bits: 0,
            accum_bits: 0,
            scale: 1,
        };
        // A fan of vertices around the middle, some beyond the guard band and one
        // behind the eye.
        let verts: Vec<ClipVertex> = (0..14)
            .map(|i| {
                let a = i as f32 * 0.9;
                let r = if i % 5 == 4 {
                    1e5
                } else {
                    0.3 + 0.1 * (i % 3) as f32
                };
                let w = if i == 9 { -0.5 } else { 1.0 + 0.05 * i as f32 };
                let mut attr = [0.0; NATTR];
                attr[..4].copy_from_slice(&[0.1 * (i % 7) as f32, 0.5, 1.0 - 0.06 * i as f32, 1.0]);
                ClipVertex {
                    clip: Vec4::new(r * a.cos() * w, r * a.sin() * w, 0.1 * (i % 4) as f32, w),
                    attr,
                    edge: true,
                    point_size: 1.0,
                }
            })
            .collect();
        type Old = fn(&mut Sink, &[ClipVertex]);
        let cases: [(GLenum, Old); 6] = [
            (GL_TRIANGLES, |s, v| {
                for t in v.chunks_exact(3) {
                    s.fill_triangle([&t[0], &t[1], &t[2]], &t[2]);
                }
            }),
            (GL_TRIANGLE_STRIP, |s, v| {
                for i in 2..v.len() {
                    let (a, b, c) = (&v[i - 2], &v[i - 1], &v[i]);
                    let t = if i % 2 == 0 { [a, b, c] } else { [b, a, c] };
                    s.fill_triangle(t, &v[i]);
                }
            }),
            (GL_TRIANGLE_FAN, |s, v| {
                for i in 2..v.len() {
                    s.fill_triangle([&v[0], &v[i - 1], &v[i]], &v[i]);
                }
            }),
            (GL_QUADS, |s, v| {
                // Drawn from a list: cut along v1–v3.
                for q in v.chunks_exact(4) {
                    s.fill_triangle([&q[0], &q[1], &q[3]], &q[3]);
                    s.fill_triangle([&q[1], &q[2], &q[3]], &q[3]);
                }
            }),
            (GL_QUAD_STRIP, |s, v| {
                let mut i = 0;
                while i + 3 < v.len() {
                    let (a, b, c, d) = (&v[i], &v[i + 1], &v[i + 3], &v[i + 2]);
                    // Vertices outside the view volume: the pipeline's order.
                    s.fill_triangle([d, a, c], c);
                    s.fill_triangle([a, b, c], c);
                    i += 2;
                }
            }),
            (GL_POLYGON, |s, v| {
                for i in 1..v.len() - 1 {
                    s.fill_triangle([&v[0], &v[i], &v[i + 1]], &v[0]);
                }
            }),
        ];
        for cull in [None, Some(GL_BACK)] {
            for (mode, old) in cases {
                let draw = |prepared: bool| {
                    let mut c = Context::new(visual, None);
                    c.resize(64, 48).unwrap();
                    c.state.depth.test = true;
                    c.state.lighting.shade_model = GL_FLAT;
                    c.state.polygon.cull_face_enabled = cull.is_some();
                    c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                    let ds = c.draw_state();
                    let vp = VertexProgram::new(&c.state, 0);
                    let mut sink = Sink {
                        vp: &vp,
                        raster: Output::Render(&mut c.raster),
                        fb: &mut c.fb,
                        state: &ds,
                        in_list: true,
                        indexed: false,
                        rect: false,
                        pre: Vec::new(),
                    };
                    if prepared {
                        sink.assemble(mode, &verts);
                    } else {
                        old(&mut sink, &verts);
                    }
                    c.flush();
                    c.fb.read_color(0, 0, 64, 48)
                };
                let (new, old) = (draw(true), draw(false));
                assert!(old.iter().any(|p| p[3] != 0), "mode {mode:#x} drew nothing");
                assert!(new == old, "mode {mode:#x}, cull {cull:?}");
            }
        }
    }

    fn w(x: f32, y: f32, z: f32) -> WinVertex {
        WinVertex {
            x,
            y,
            z,
            inv_w: 1.0,
            attr: [0.0; NATTR],
            size: 1.0,
        }
    }

    #[test]
    fn offset_is_slope_times_factor_plus_units() {
        // z rises by 1/128 per pixel in x and 1/256 in y.
        let tri = [w(0.0, 0.0, 0.0), w(32.0, 0.0, 0.25), w(0.0, 32.0, 0.125)];
        let o = depth_offset(&tri, 1.0, 0.0, (1 << 24) - 1);
        assert!((o - 1.0 / 128.0).abs() < 1e-7, "{o}");
        let o = depth_offset(&tri, 0.0, 1.0, (1 << 24) - 1);
        assert!((o as f64 - 2.0 / 16777215.0).abs() < 1e-12, "{o}");
        // Clockwise order gives the same slope.
        let cw = [tri[0], tri[2], tri[1]];
        assert!((depth_offset(&cw, 2.0, 0.0, 0) - 2.0 / 128.0).abs() < 1e-7);
    }

    #[test]
    fn attenuation_scales_by_inverse_square_root() {
        let mut s = State::new();
        s.points.size = 40.0;
        s.points.attenuation = [0.0, 0.0, 1.0];
        let p = PrimSetup::new(&s);
        assert!((p.point_size(Vec4::new(0.0, 0.0, -10.0, 1.0)) - 4.0).abs() < 1e-5);
        s.points.size_max = 3.0;
        assert_eq!(
            PrimSetup::new(&s).point_size(Vec4::new(0.0, 0.0, -10.0, 1.0)),
            3.0
        );
        // The distance is the eye-space length: (6, 0, -8) is 10 from the eye.
        s.points.size_max = 100.0;
        let off_axis = Vec4::new(6.0, 0.0, -8.0, 1.0);
        let on_axis = Vec4::new(0.0, 0.0, -10.0, 1.0);
        let setup = PrimSetup::new(&s);
        assert!((setup.point_size(off_axis) - setup.point_size(on_axis)).abs() < 1e-5);
        // Without attenuation the size is still clamped to [min, max].
        let mut s = State::new();
        s.points.size_min = 5.0;
        assert_eq!(PrimSetup::new(&s).point_size(Vec4::W), 5.0);
    }
}
