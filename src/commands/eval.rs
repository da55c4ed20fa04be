//! Evaluator commands (spec 5.1): glMap1/2, glMapGrid1/2, glEvalCoord1/2, glEvalPoint1/2,
//! glEvalMesh1/2, glGetMap. The maps and their evaluation are in `crate::eval`.

use crate::commands::get::Val;
use crate::context::Context;
use crate::eval::{Evaluated, MAX_EVAL_ORDER, Map, components, evaluate1, evaluate2, map_target};
use crate::gl::*;

/// The most vertices one glEvalMesh may evaluate (an implementation limit: the spec
/// allows any grid range, but a range of 2^31 points per side would never finish).
/// A larger mesh records GL_OUT_OF_MEMORY and draws nothing.
pub const MAX_MESH_VERTICES: i64 = 1 << 24;

/// Points in i1..=i2 (none when i2 < i1).
fn span(i1: i32, i2: i32) -> i64 {
    (i2 as i64 - i1 as i64 + 1).max(0)
}

impl Context {
    /// glMap1: `points` holds the `order` control points of k values each, already
    /// gathered from the caller's strided array (empty for a NULL array).
    pub fn map1(&mut self, target: GLenum, u: [f64; 2], stride: i32, order: i32, points: &[f64]) {
        self.map(
            1,
            target,
            [u[0], u[1], 0.0, 1.0],
            [stride, 0],
            [order, 1],
            points,
        );
    }

    /// glMap2: `points` holds R_ij at ((i · vorder) + j) · k.
    pub fn map2(
        &mut self,
        target: GLenum,
        domain: [f64; 4],
        stride: [i32; 2],
        order: [i32; 2],
        points: &[f64],
    ) {
        self.map(2, target, domain, stride, order, points);
    }

    fn map(
        &mut self,
        dim: usize,
        target: GLenum,
        domain: [f64; 4],
        stride: [i32; 2],
        order: [i32; 2],
        points: &[f64],
    ) {
        if !self.outside_begin() {
            return;
        }
        let Some((_, kind)) = map_target(target).filter(|&(d, _)| d == dim) else {
            return self.error(GL_INVALID_ENUM);
        };
        let k = components(target).unwrap_or(1);
        let bad_order = |o: i32| o < 1 || o as usize > MAX_EVAL_ORDER;
        let bad_stride = |s: i32| s < k as i32;
        let (u_bad, v_bad) = (
            domain[0] == domain[1] || bad_order(order[0]) || bad_stride(stride[0]),
            dim == 2 && (domain[2] == domain[3] || bad_order(order[1]) || bad_stride(stride[1])),
        );
        // In usize with saturation: bad orders (refused below) may be as large as i32 allows.
        let count = (order[0].max(0) as usize)
            .saturating_mul(order[1].max(0) as usize)
            .saturating_mul(k);
        if u_bad || v_bad || points.len() != count {
            return self.error(GL_INVALID_VALUE);
        }
        if self.state.texture.active_unit != 0 {
            return self.error(GL_INVALID_OPERATION);
        }
        let map = Map {
            order: [order[0] as usize, order[1] as usize],
            domain,
            points: points.to_vec(),
        };
        let maps = &mut self.state.eval_maps;
        if dim == 1 {
            maps.map1[kind] = map;
        } else {
            maps.map2[kind] = map;
        }
    }

    /// glMapGrid1 / glMapGrid2 (`dim` 1 or 2).
    pub fn map_grid(&mut self, dim: usize, n: [i32; 2], domain: [f64; 4]) {
        if !self.outside_begin() {
            return;
        }
        if n[0] <= 0 || (dim == 2 && n[1] <= 0) {
            return self.error(GL_INVALID_VALUE);
        }
        let g = if dim == 1 {
            &mut self.state.eval.grid1
        } else {
            &mut self.state.eval.grid2
        };
        g.n = n;
        g.domain = domain;
    }

    /// glEvalCoord1: evaluate the enabled one-dimensional maps and issue the vertex.
    pub fn eval_coord1(&mut self, u: f64) {
        let e = evaluate1(&self.state.eval, &self.state.eval_maps, u);
        self.issue_evaluated(e);
    }

    /// glEvalCoord2.
    pub fn eval_coord2(&mut self, u: f64, v: f64) {
        let e = evaluate2(&self.state.eval, &self.state.eval_maps, u, v);
        self.issue_evaluated(e);
    }

    /// The evaluated values stand in for the current ones for one glVertex; the
    /// current colour, normal, index and texture coordinates are left as they were (5.1).
    fn issue_evaluated(&mut self, e: Option<Evaluated>) {
        let Some(e) = e else {
            // No vertex map of this dimension is enabled: nothing happens.
            return;
        };
        let saved = self.state.current.clone();
        let cur = &mut self.state.current;
        let f = |v: f64| v as f32;
        if let Some(c) = e.color {
            cur.color = c.map(f);
        }
        if let Some(n) = e.normal {
            cur.normal = n.map(f);
        }
        if let Some(i) = e.index {
            cur.index = i as f32;
        }
        if let Some(t) = e.tex {
            cur.tex_coord[0] = t.map(f);
        }
        let p = e.vertex.map(f);
        self.vertex(p[0], p[1], p[2], p[3]);
        self.state.current = saved;
    }

    /// glEvalPoint1.
    pub fn eval_point1(&mut self, i: i32) {
        let u = self.state.eval.grid1.coord(0, i as i64);
        self.eval_coord1(u);
    }

    /// glEvalPoint2.
    pub fn eval_point2(&mut self, i: i32, j: i32) {
        let g = self.state.eval.grid2;
        self.eval_coord2(g.coord(0, i as i64), g.coord(1, j as i64));
    }

    /// glEvalMesh1: POINTS or a LINE_STRIP through grid points i1..=i2.
    pub fn eval_mesh1(&mut self, mode: GLenum, i1: i32, i2: i32) {
        let prim = match mode {
            GL_POINT => GL_POINTS,
            GL_LINE => GL_LINE_STRIP,
            _ => return self.error(GL_INVALID_ENUM),
        };
        if !self.outside_begin() {
            return;
        }
        if !self.state.eval.vertex_map_enabled(1) {
            return;
        }
        if span(i1, i2) > MAX_MESH_VERTICES {
            return self.error(GL_OUT_OF_MEMORY);
        }
        let g = self.state.eval.grid1;
        self.begin(prim);
        for i in i1 as i64..=i2 as i64 {
            self.eval_coord1(g.coord(0, i));
        }
        self.end();
    }

    /// glEvalMesh2 with the primitive sequences of spec 5.1.
    pub fn eval_mesh2(&mut self, mode: GLenum, i1: i32, i2: i32, j1: i32, j2: i32) {
        if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return self.error(GL_INVALID_ENUM);
        }
        if !self.outside_begin() {
            return;
        }
        if !self.state.eval.vertex_map_enabled(2) {
            return;
        }
        // FILL evaluates inner rows twice, LINE every point twice. Saturating: two spans
        // of 2^32 points overflow i64 (and a wrapped product would pass the check).
        if span(i1, i2).saturating_mul(span(j1, j2)).saturating_mul(2) > MAX_MESH_VERTICES {
            return self.error(GL_OUT_OF_MEMORY);
        }
        let g = self.state.eval.grid2;
        let (u, v) = (|i: i64| g.coord(0, i), |j: i64| g.coord(1, j));
        let (is, js) = (i1 as i64..=i2 as i64, j1 as i64..=j2 as i64);
        match mode {
            GL_FILL => {
                // The spec's fragment is a quad strip; filled, each quad is drawn as the
                // triangle strip of the same vertices, which splits it along the diagonal
                // Mesa's evaluator uses (measured). Outlined, a quad strip keeps the
                // diagonals out of sight.
                let filled = self.state.polygon.mode_front == GL_FILL
                    && self.state.polygon.mode_back == GL_FILL;
                let strip = if filled {
                    GL_TRIANGLE_STRIP
                } else {
                    GL_QUAD_STRIP
                };
                for j in j1 as i64..j2 as i64 {
                    self.begin(strip);
                    for i in is.clone() {
                        self.eval_coord2(u(i), v(j));
                        self.eval_coord2(u(i), v(j + 1));
                    }
                    self.end();
                }
            }
            GL_LINE => {
                for j in js.clone() {
                    self.begin(GL_LINE_STRIP);
                    for i in is.clone() {
                        self.eval_coord2(u(i), v(j));
                    }
                    self.end();
                }
                for i in is {
                    self.begin(GL_LINE_STRIP);
                    for j in js.clone() {
                        self.eval_coord2(u(i), v(j));
                    }
                    self.end();
                }
            }
            _ => {
                self.begin(GL_POINTS);
                for j in js {
                    for i in is.clone() {
                        self.eval_coord2(u(i), v(j));
                    }
                }
                self.end();
            }
        }
    }

    /// glGetMap{f,d,i}v: the control points (COEFF), orders or domain of a map.
    pub fn get_map(&mut self, target: GLenum, query: GLenum) -> Option<Vec<f64>> {
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        let Some((dim, kind)) = map_target(target) else {
            self.error(GL_INVALID_ENUM);
            return None;
        };
        let m = self.state.eval_maps.get(dim, kind);
        Some(match query {
            GL_COEFF => m.points.clone(),
            GL_ORDER => m.order[..dim].iter().map(|&o| o as f64).collect(),
            GL_DOMAIN => m.domain[..2 * dim].to_vec(),
            _ => {
                self.error(GL_INVALID_ENUM);
                return None;
            }
        })
    }

    /// The evaluator queries of glGet (table 6.26, MAX_EVAL_ORDER of 6.28).
    pub(crate) fn get_eval(&self, pname: GLenum) -> Option<Vec<Val>> {
        let e = &self.state.eval;
        let f = |d: &[f64]| d.iter().map(|&v| Val::F(v)).collect();
        Some(match pname {
            GL_MAX_EVAL_ORDER => vec![Val::I(MAX_EVAL_ORDER as i64)],
            GL_MAP1_GRID_DOMAIN => f(&e.grid1.domain[..2]),
            GL_MAP2_GRID_DOMAIN => f(&e.grid2.domain),
            GL_MAP1_GRID_SEGMENTS => vec![Val::I(e.grid1.n[0] as i64)],
            GL_MAP2_GRID_SEGMENTS => e.grid2.n.iter().map(|&n| Val::I(n as i64)).collect(),
            _ => return None,
        })
    }
}
