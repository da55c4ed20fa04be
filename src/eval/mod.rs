//! Evaluators (spec 5.1): polynomial maps from a domain coordinate (u) or (u, v) to
//! vertices, normals, colours, colour indices and texture coordinates, in the Bernstein
//! form of equation 5.1, evaluated with de Casteljau's algorithm in f64 (stable: every
//! step is a convex combination of the control points).

#![forbid(unsafe_code)]

use crate::gl::*;

/// GL_MAX_EVAL_ORDER (Mesa's value; the spec asks for at least 8).
pub const MAX_EVAL_ORDER: usize = 30;

/// The maps of one dimension, in the order of their enums (MAP1_COLOR_4 = 0x0D90 …
/// MAP1_VERTEX_4 = 0x0D98; the MAP2 enums are 0x20 above).
pub const KINDS: usize = 9;
const COLOR_4: usize = 0;
const INDEX: usize = 1;
const NORMAL: usize = 2;
const TEXTURE_COORD_1: usize = 3;
const VERTEX_3: usize = 7;
const VERTEX_4: usize = 8;

/// Values per control point of each kind (table 5.1).
const K: [usize; KINDS] = [4, 1, 3, 1, 2, 3, 4, 3, 4];

/// The initial value every initial (order 1) map produces (spec 5.1, end).
const INITIAL: [&[f64]; KINDS] = [
    &[1.0, 1.0, 1.0, 1.0],
    &[1.0],
    &[0.0, 0.0, 1.0],
    &[0.0],
    &[0.0, 0.0],
    &[0.0, 0.0, 0.0],
    &[0.0, 0.0, 0.0, 1.0],
    &[0.0, 0.0, 0.0],
    &[0.0, 0.0, 0.0, 1.0],
];

/// The dimension (1 or 2) and kind of a map target; None if `target` is not one.
pub fn map_target(target: GLenum) -> Option<(usize, usize)> {
    match target {
        GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4 => Some((1, (target - GL_MAP1_COLOR_4) as usize)),
        GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4 => Some((2, (target - GL_MAP2_COLOR_4) as usize)),
        _ => None,
    }
}

/// Values per control point of a map target (table 5.1).
pub fn components(target: GLenum) -> Option<usize> {
    map_target(target).map(|(_, kind)| K[kind])
}

/// One map: its orders (u, and v for two-dimensional maps), its domain [u1, u2, v1, v2]
/// and its control points R_ij, k values each, at ((i · vorder) + j) · k.
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    pub order: [usize; 2],
    pub domain: [f64; 4],
    pub points: Vec<f64>,
}

impl Map {
    fn initial(kind: usize) -> Map {
        Map {
            order: [1, 1],
            domain: [0.0, 1.0, 0.0, 1.0],
            points: INITIAL[kind].to_vec(),
        }
    }

    fn k(&self) -> usize {
        self.points.len() / (self.order[0] * self.order[1])
    }

    fn point(&self, i: usize, j: usize) -> [f64; 4] {
        let k = self.k();
        let o = (i * self.order[1] + j) * k;
        let mut p = [0.0; 4];
        p[..k].copy_from_slice(&self.points[o..o + k]);
        p
    }

    /// The curve at domain coordinate u (p'(u') of 5.1).
    pub fn eval1(&self, u: f64) -> [f64; 4] {
        let t = (u - self.domain[0]) / (self.domain[1] - self.domain[0]);
        let pts: Vec<[f64; 4]> = (0..self.order[0]).map(|i| self.point(i, 0)).collect();
        de_casteljau(&pts, t).0
    }

    /// The surface at (u, v) and its partial derivatives with respect to the normalized
    /// parameters (for the analytic normal).
    pub fn eval2(&self, u: f64, v: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
        let s = (u - self.domain[0]) / (self.domain[1] - self.domain[0]);
        let t = (v - self.domain[2]) / (self.domain[3] - self.domain[2]);
        let [nu, nv] = self.order;
        // Collapse v first: one point per u row; then u, with its derivative.
        let rows: Vec<[f64; 4]> = (0..nu)
            .map(|i| {
                let col: Vec<[f64; 4]> = (0..nv).map(|j| self.point(i, j)).collect();
                de_casteljau(&col, t).0
            })
            .collect();
        let (p, du) = de_casteljau(&rows, s);
        // And the other way round for the derivative in v.
        let cols: Vec<[f64; 4]> = (0..nv)
            .map(|j| {
                let row: Vec<[f64; 4]> = (0..nu).map(|i| self.point(i, j)).collect();
                de_casteljau(&row, s).0
            })
            .collect();
        let (_, dv) = de_casteljau(&cols, t);
        (p, du, dv)
    }
}

/// The Bézier curve of control points `b` at parameter t, and its derivative in t.
pub fn de_casteljau(b: &[[f64; 4]], t: f64) -> ([f64; 4], [f64; 4]) {
    let n = b.len();
    let mut b = b.to_vec();
    let mut deriv = [0.0; 4];
    for level in 1..n {
        if level == n - 1 {
            // Two points left: the tangent is degree times their difference.
            deriv = std::array::from_fn(|c| (n - 1) as f64 * (b[1][c] - b[0][c]));
        }
        for i in 0..n - level {
            let next = b[i + 1];
            for (p, q) in b[i].iter_mut().zip(next) {
                *p = (1.0 - t) * *p + t * q;
            }
        }
    }
    (b[0], deriv)
}

/// Every map of both dimensions. Not in an attribute group (table 6.26).
#[derive(Clone, Debug)]
pub struct Maps {
    pub map1: [Map; KINDS],
    pub map2: [Map; KINDS],
}

impl Default for Maps {
    fn default() -> Self {
        Maps {
            map1: std::array::from_fn(Map::initial),
            map2: std::array::from_fn(Map::initial),
        }
    }
}

impl Maps {
    pub fn get(&self, dim: usize, kind: usize) -> &Map {
        if dim == 1 {
            &self.map1[kind]
        } else {
            &self.map2[kind]
        }
    }
}

/// A grid of MapGrid: n (and m) divisions of [u1, u2] (and [v1, v2]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    pub n: [i32; 2],
    pub domain: [f64; 4],
}

impl Default for Grid {
    fn default() -> Self {
        Grid {
            n: [1, 1],
            domain: [0.0, 1.0, 0.0, 1.0],
        }
    }
}

impl Grid {
    /// Grid point i along axis `axis`: i · Δ + start, exactly the end at i = n (5.1).
    pub fn coord(&self, axis: usize, i: i64) -> f64 {
        let (a, b, n) = (
            self.domain[2 * axis],
            self.domain[2 * axis + 1],
            self.n[axis],
        );
        if i == n as i64 {
            b
        } else {
            i as f64 * ((b - a) / n as f64) + a
        }
    }
}

/// The eval attribute group (table 6.26): map enables, automatic normals, the grids.
#[derive(Clone, Debug, Default)]
pub struct EvalAttrib {
    pub map1_enabled: [bool; KINDS],
    pub map2_enabled: [bool; KINDS],
    pub auto_normal: bool,
    pub grid1: Grid,
    pub grid2: Grid,
}

impl EvalAttrib {
    /// Whether a vertex map of dimension `dim` is enabled: without one, evaluation
    /// commands do nothing (5.1).
    pub fn vertex_map_enabled(&self, dim: usize) -> bool {
        let on = if dim == 1 {
            &self.map1_enabled
        } else {
            &self.map2_enabled
        };
        on[VERTEX_3] || on[VERTEX_4]
    }

    /// glEnable/glDisable of GL_MAPn_* or GL_AUTO_NORMAL (others are ignored).
    pub fn set(&mut self, cap: GLenum, on: bool) {
        match (cap, map_target(cap)) {
            (GL_AUTO_NORMAL, _) => self.auto_normal = on,
            (_, Some((1, kind))) => self.map1_enabled[kind] = on,
            (_, Some((_, kind))) => self.map2_enabled[kind] = on,
            _ => {}
        }
    }

    /// The flag of GL_MAPn_* or GL_AUTO_NORMAL; None for another capability.
    pub fn is_enabled(&self, cap: GLenum) -> Option<bool> {
        match (cap, map_target(cap)) {
            (GL_AUTO_NORMAL, _) => Some(self.auto_normal),
            (_, Some((1, kind))) => Some(self.map1_enabled[kind]),
            (_, Some((_, kind))) => Some(self.map2_enabled[kind]),
            _ => None,
        }
    }
}

/// What one evaluation produced: the attributes that replace the current ones for the
/// vertex it issues (spec 5.1: the current values themselves are not changed).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Evaluated {
    pub vertex: [f64; 4],
    pub normal: Option<[f64; 3]>,
    pub color: Option<[f64; 4]>,
    pub index: Option<f64>,
    pub tex: Option<[f64; 4]>,
}

/// Of the enabled maps among `kinds`, the one with the most coordinates (5.1).
fn highest(enabled: &[bool; KINDS], kinds: std::ops::RangeInclusive<usize>) -> Option<usize> {
    kinds.rev().find(|&k| enabled[k])
}

/// A map's value padded as the command it stands for would pad it (x, y, z, 1 for
/// Vertex3; s, 0, 0, 1 for TexCoord1 …).
fn padded(p: [f64; 4], k: usize) -> [f64; 4] {
    let mut out = [0.0, 0.0, 0.0, 1.0];
    out[..k].copy_from_slice(&p[..k]);
    out
}

/// EvalCoord1 (spec 5.1): None when no vertex map is enabled (nothing happens).
pub fn evaluate1(attrib: &EvalAttrib, maps: &Maps, u: f64) -> Option<Evaluated> {
    let on = &attrib.map1_enabled;
    let vk = highest(on, VERTEX_3..=VERTEX_4)?;
    let eval = |kind: usize| padded(maps.map1[kind].eval1(u), K[kind]);
    Some(Evaluated {
        vertex: eval(vk),
        normal: on[NORMAL].then(|| {
            let n = eval(NORMAL);
            [n[0], n[1], n[2]]
        }),
        color: on[COLOR_4].then(|| eval(COLOR_4)),
        index: on[INDEX].then(|| eval(INDEX)[0]),
        tex: highest(on, TEXTURE_COORD_1..=TEXTURE_COORD_1 + 3).map(eval),
    })
}

/// EvalCoord2 (spec 5.1), with the analytic normal under GL_AUTO_NORMAL.
pub fn evaluate2(attrib: &EvalAttrib, maps: &Maps, u: f64, v: f64) -> Option<Evaluated> {
    let on = &attrib.map2_enabled;
    let vk = highest(on, VERTEX_3..=VERTEX_4)?;
    let eval = |kind: usize| padded(maps.map2[kind].eval2(u, v).0, K[kind]);
    let (p, du, dv) = maps.map2[vk].eval2(u, v);
    let vertex = padded(p, K[vk]);
    let normal = if attrib.auto_normal {
        Some(analytic_normal(vk == VERTEX_4, p, du, dv))
    } else {
        on[NORMAL].then(|| {
            let n = eval(NORMAL);
            [n[0], n[1], n[2]]
        })
    };
    Some(Evaluated {
        vertex,
        normal,
        color: on[COLOR_4].then(|| eval(COLOR_4)),
        index: on[INDEX].then(|| eval(INDEX)[0]),
        tex: highest(on, TEXTURE_COORD_1..=TEXTURE_COORD_1 + 3).map(eval),
    })
}

/// n = m / ‖m‖ with m = ∂q/∂u × ∂q/∂v, q = p or (x/w, y/w, z/w); zero stays zero.
fn analytic_normal(rational: bool, p: [f64; 4], du: [f64; 4], dv: [f64; 4]) -> [f64; 3] {
    let d = |dp: [f64; 4]| -> [f64; 3] {
        if rational && p[3] != 0.0 {
            // Quotient rule: ∂(x/w) = (∂x · w − x · ∂w) / w².
            let w2 = p[3] * p[3];
            std::array::from_fn(|c| (dp[c] * p[3] - p[c] * dp[3]) / w2)
        } else {
            [dp[0], dp[1], dp[2]]
        }
    };
    let (a, b) = (d(du), d(dv));
    let m = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    let len = (m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt();
    if len > 0.0 { m.map(|c| c / len) } else { m }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bernstein(n: usize, i: usize, t: f64) -> f64 {
        let binom = (0..i).fold(1.0, |b, j| b * (n - j) as f64 / (j + 1) as f64);
        binom * t.powi(i as i32) * (1.0 - t).powi((n - i) as i32)
    }

    #[test]
    fn de_casteljau_matches_bernstein_and_its_derivative() {
        let b = [
            [0.0, 1.0, 2.0, 1.0],
            [3.0, -1.0, 0.5, 1.0],
            [-2.0, 4.0, 1.0, 2.0],
            [5.0, 0.0, -3.0, 1.0],
        ];
        for s in 0..=10 {
            let t = s as f64 / 10.0;
            let (p, d) = de_casteljau(&b, t);
            for c in 0..4 {
                let want: f64 = (0..4).map(|i| bernstein(3, i, t) * b[i][c]).sum();
                assert!((p[c] - want).abs() < 1e-12, "{t} {c}");
                // d/dt Σ B_i^3 R_i = 3 Σ B_i^2 (R_{i+1} − R_i)
                let dw: f64 = (0..3)
                    .map(|i| 3.0 * bernstein(2, i, t) * (b[i + 1][c] - b[i][c]))
                    .sum();
                assert!((d[c] - dw).abs() < 1e-12);
            }
        }
        assert_eq!(de_casteljau(&b[..1], 0.3), (b[0], [0.0; 4]));
    }

    #[test]
    fn plane_has_the_cross_product_normal() {
        let mut maps = Maps::default();
        // A bilinear patch in the z = 0 plane: x along u, y along v.
        maps.map2[VERTEX_3] = Map {
            order: [2, 2],
            domain: [0.0, 1.0, 0.0, 1.0],
            points: vec![0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 2.0, 0.0, 0.0, 2.0, 2.0, 0.0],
        };
        let mut a = EvalAttrib::default();
        a.map2_enabled[VERTEX_3] = true;
        a.auto_normal = true;
        let e = evaluate2(&a, &maps, 0.25, 0.5).unwrap();
        assert_eq!(e.vertex, [0.5, 1.0, 0.0, 1.0]);
        assert_eq!(e.normal, Some([0.0, 0.0, 1.0]));
        assert_eq!(e.color, None);
        // The rational form gives the same plane's normal.
        assert_eq!(
            analytic_normal(
                true,
                [1.0, 1.0, 0.0, 2.0],
                [4.0, 0.0, 0.0, 0.0],
                [0.0, 4.0, 0.0, 2.0]
            ),
            [0.0, 0.0, 1.0]
        );
    }

    #[test]
    fn grid_ends_are_exact() {
        let g = Grid {
            n: [3, 7],
            domain: [0.1, 0.7, -1.3, 2.9],
        };
        assert_eq!(g.coord(0, 0), 0.1);
        assert_eq!(g.coord(0, 3), 0.7);
        assert_eq!(g.coord(1, 7), 2.9);
        assert_eq!(g.coord(1, 0), -1.3);
    }

    #[test]
    fn targets_decode() {
        assert_eq!(map_target(GL_MAP1_VERTEX_3), Some((1, VERTEX_3)));
        assert_eq!(map_target(GL_MAP2_TEXTURE_COORD_2), Some((2, 4)));
        assert_eq!(components(GL_MAP2_INDEX), Some(1));
        assert_eq!(map_target(GL_MAP1_GRID_DOMAIN), None);
    }
}
