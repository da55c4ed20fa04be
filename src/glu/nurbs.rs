//! NURBS curves and surfaces (GLU 1.3 §7) without a context: the maps as copied from
//! the application, their evaluation (B-spline basis with first derivatives, in f64),
//! the sampling grid the GLU_SAMPLING_METHOD asks for, trimming, and the primitives
//! that result, handed to a [`Sink`] (the GL or the GLU_NURBS_TESSELLATOR callbacks).
//!
//! The tessellation is a uniform grid per knot span (the step count of each span
//! from its local control polygon, as SGI's libGLU sizes its Bezier patches). Cells
//! wholly inside the trimmed region become triangle strips; cells a trimming loop
//! crosses are clipped against the loops and triangulated by [`super::tess`].

use super::tess;
use crate::gl::*;

/// SGI libGLU's MAXORDER: the largest spline order gluNurbsCurve/Surface accept.
pub const MAX_ORDER: usize = 24;

pub const GLU_AUTO_LOAD_MATRIX: GLenum = 100200;
pub const GLU_CULLING: GLenum = 100201;
pub const GLU_PARAMETRIC_TOLERANCE: GLenum = 100202;
pub const GLU_SAMPLING_TOLERANCE: GLenum = 100203;
pub const GLU_DISPLAY_MODE: GLenum = 100204;
pub const GLU_SAMPLING_METHOD: GLenum = 100205;
pub const GLU_U_STEP: GLenum = 100206;
pub const GLU_V_STEP: GLenum = 100207;
pub const GLU_NURBS_MODE: GLenum = 100160;
pub const GLU_NURBS_TESSELLATOR: GLenum = 100161;
pub const GLU_NURBS_RENDERER: GLenum = 100162;
pub const GLU_OBJECT_PARAMETRIC_ERROR: GLenum = 100208;
pub const GLU_OBJECT_PATH_LENGTH: GLenum = 100209;
pub const GLU_PATH_LENGTH: GLenum = 100215;
pub const GLU_PARAMETRIC_ERROR: GLenum = 100216;
pub const GLU_DOMAIN_DISTANCE: GLenum = 100217;
pub const GLU_MAP1_TRIM_2: GLenum = 100210;
pub const GLU_MAP1_TRIM_3: GLenum = 100211;
pub const GLU_FILL: GLenum = 100012;
pub const GLU_OUTLINE_POLYGON: GLenum = 100240;
pub const GLU_OUTLINE_PATCH: GLenum = 100241;

/// Numbered NURBS errors (reported as GLU_NURBS_ERROR1 + n - 1), SGI's meanings.
pub mod err {
    pub const ORDER: u32 = 1;
    pub const TOO_FEW_KNOTS: u32 = 2;
    pub const EMPTY_RANGE: u32 = 3;
    pub const DECREASING_KNOTS: u32 = 4;
    pub const MULTIPLICITY: u32 = 5;
    pub const END_CURVE_MUST_FOLLOW: u32 = 6;
    pub const BEGIN_CURVE_MUST_PRECEDE: u32 = 7;
    pub const GEOMETRIC_DATA: u32 = 8;
    pub const END_TRIM_BEFORE_END_SURFACE: u32 = 12;
    pub const BEGIN_SURFACE_MUST_PRECEDE_END: u32 = 13;
    pub const IMPROPER_TRIM_TYPE: u32 = 14;
    pub const BEGIN_SURFACE_BEFORE_TRIM: u32 = 15;
    pub const END_TRIM_MUST_FOLLOW: u32 = 16;
    pub const BEGIN_TRIM_MUST_PRECEDE_END: u32 = 17;
    pub const MISSING_TRIM: u32 = 18;
    pub const BEGIN_TRIM_BEFORE_PWL: u32 = 19;
    pub const INVALID_PROPERTY: u32 = 26;
    pub const END_SURFACE_MUST_FOLLOW: u32 = 27;
    pub const UNCONNECTED_TRIM: u32 = 31;
    pub const NEGATIVE_COUNT: u32 = 33;
    pub const STRIDE: u32 = 34;
    pub const UNKNOWN_TYPE: u32 = 35;
    pub const NULL_POINTER: u32 = 36;
}

/// The kind of data a map carries, from its GL_MAP1_* / GL_MAP2_* type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Vertex3,
    Vertex4,
    Index,
    Color4,
    Normal,
    Texture(usize),
    Trim2,
    Trim3,
}

impl Kind {
    /// The kind and component count of a curve type (`surface` false) or surface type.
    pub fn from_type(ty: GLenum, surface: bool) -> Option<Kind> {
        let base = if surface {
            GL_MAP2_COLOR_4
        } else {
            GL_MAP1_COLOR_4
        };
        if !surface && ty == GLU_MAP1_TRIM_2 {
            return Some(Kind::Trim2);
        }
        if !surface && ty == GLU_MAP1_TRIM_3 {
            return Some(Kind::Trim3);
        }
        Some(match ty.checked_sub(base)? {
            0 => Kind::Color4,
            1 => Kind::Index,
            2 => Kind::Normal,
            3..=6 => Kind::Texture((ty - base - 2) as usize),
            7 => Kind::Vertex3,
            8 => Kind::Vertex4,
            _ => return None,
        })
    }

    pub fn dim(self) -> usize {
        match self {
            Kind::Vertex3 | Kind::Normal | Kind::Trim3 => 3,
            Kind::Vertex4 | Kind::Color4 => 4,
            Kind::Index => 1,
            Kind::Texture(n) => n,
            Kind::Trim2 => 2,
        }
    }

    fn is_vertex(self) -> bool {
        matches!(self, Kind::Vertex3 | Kind::Vertex4)
    }
}

/// Checks a knot vector against its order: SGI's errors 1–5.
pub fn check_knots(knots: &[f64], order: usize) -> Result<(), u32> {
    if !(1..=MAX_ORDER).contains(&order) {
        return Err(err::ORDER);
    }
    if knots.len() < 2 * order {
        return Err(err::TOO_FEW_KNOTS);
    }
    if knots.windows(2).any(|w| w[1] < w[0] || w[0].is_nan()) {
        return Err(err::DECREASING_KNOTS);
    }
    if knots.iter().any(|k| !k.is_finite()) {
        return Err(err::DECREASING_KNOTS);
    }
    let n = knots.len() - order;
    if knots[order - 1] >= knots[n] {
        return Err(err::EMPTY_RANGE);
    }
    let mut run = 1;
    for w in knots.windows(2) {
        run = if w[1] == w[0] { run + 1 } else { 1 };
        if run > order {
            return Err(err::MULTIPLICITY);
        }
    }
    Ok(())
}

/// One B-spline direction: knots, order and the control point count (knots − order).
#[derive(Clone, Debug)]
pub struct Basis {
    pub knots: Vec<f64>,
    pub order: usize,
}

impl Basis {
    fn count(&self) -> usize {
        self.knots.len() - self.order
    }

    /// The parameter range [k[p], k[n]] the spline is defined on.
    pub fn range(&self) -> (f64, f64) {
        (self.knots[self.order - 1], self.knots[self.count()])
    }

    /// The non-empty knot spans inside the range, as knot indices `i` with
    /// k[i] < k[i+1].
    fn spans(&self) -> Vec<usize> {
        (self.order - 1..self.count())
            .filter(|&i| self.knots[i] < self.knots[i + 1])
            .collect()
    }

    /// The span index holding `u` (clamped into the range).
    fn span(&self, u: f64) -> usize {
        let spans = self.spans();
        let pos = spans.partition_point(|&i| self.knots[i + 1] <= u);
        spans[pos.min(spans.len() - 1)]
    }

    /// The `order` basis functions that are non-zero on span `i` at `u`, and their
    /// first derivatives (Cox–de Boor; the derivative from the degree p−1 functions).
    fn eval(&self, i: usize, u: f64, n: &mut [f64], d: &mut [f64]) {
        let k = &self.knots;
        let p = self.order - 1;
        let mut left = [0.0; MAX_ORDER + 1];
        let mut right = [0.0; MAX_ORDER + 1];
        let mut lower = [0.0; MAX_ORDER + 1];
        n[0] = 1.0;
        for j in 1..=p {
            if j == p {
                lower[..p].copy_from_slice(&n[..p]);
            }
            left[j] = u - k[i + 1 - j];
            right[j] = k[i + j] - u;
            let mut saved = 0.0;
            for r in 0..j {
                let denom = right[r + 1] + left[j - r];
                let t = if denom != 0.0 { n[r] / denom } else { 0.0 };
                n[r] = saved + right[r + 1] * t;
                saved = left[j - r] * t;
            }
            n[j] = saved;
        }
        for r in 0..=p {
            let idx = i - p + r;
            let a = if r >= 1 {
                let den = k[idx + p] - k[idx];
                if den != 0.0 { lower[r - 1] / den } else { 0.0 }
            } else {
                0.0
            };
            let b = if r < p {
                let den = k[idx + p + 1] - k[idx + 1];
                if den != 0.0 { lower[r] / den } else { 0.0 }
            } else {
                0.0
            };
            d[r] = p as f64 * (a - b);
        }
    }
}

/// A curve map (gluNurbsCurve): control points packed `dim` apart.
#[derive(Clone, Debug)]
pub struct Curve {
    pub kind: Kind,
    pub basis: Basis,
    pub ctl: Vec<f64>,
}

impl Curve {
    /// Value and first derivative (each `dim` components) at `u`.
    pub fn eval(&self, u: f64) -> (Vec<f64>, Vec<f64>) {
        let dim = self.kind.dim();
        let b = &self.basis;
        let i = b.span(u);
        let mut n = [0.0; MAX_ORDER];
        let mut d = [0.0; MAX_ORDER];
        b.eval(i, u, &mut n, &mut d);
        let (mut v, mut dv) = (vec![0.0; dim], vec![0.0; dim]);
        for r in 0..b.order {
            let c = &self.ctl[(i + 1 - b.order + r) * dim..][..dim];
            for k in 0..dim {
                v[k] += n[r] * c[k];
                dv[k] += d[r] * c[k];
            }
        }
        (v, dv)
    }
}

/// A surface map (gluNurbsSurface): control point (i, j) — i along s (u), j along t
/// (v) — at `ctl[(i * nt + j) * dim..]`.
#[derive(Clone, Debug)]
pub struct Surface {
    pub kind: Kind,
    pub s: Basis,
    pub t: Basis,
    pub ctl: Vec<f64>,
}

impl Surface {
    fn point(&self, i: usize, j: usize) -> &[f64] {
        let dim = self.kind.dim();
        &self.ctl[(i * self.t.count() + j) * dim..][..dim]
    }

    /// Value, ∂/∂u and ∂/∂v at (u, v), each `dim` components.
    pub fn eval(&self, u: f64, v: f64) -> [Vec<f64>; 3] {
        let dim = self.kind.dim();
        let (si, ti) = (self.s.span(u), self.t.span(v));
        let (mut nu, mut du) = ([0.0; MAX_ORDER], [0.0; MAX_ORDER]);
        let (mut nv, mut dv) = ([0.0; MAX_ORDER], [0.0; MAX_ORDER]);
        self.s.eval(si, u, &mut nu, &mut du);
        self.t.eval(ti, v, &mut nv, &mut dv);
        let mut out = [vec![0.0; dim], vec![0.0; dim], vec![0.0; dim]];
        for a in 0..self.s.order {
            for b in 0..self.t.order {
                let c = self.point(si + 1 - self.s.order + a, ti + 1 - self.t.order + b);
                let (w, wu, wv) = (nu[a] * nv[b], du[a] * nv[b], nu[a] * dv[b]);
                for k in 0..dim {
                    out[0][k] += w * c[k];
                    out[1][k] += wu * c[k];
                    out[2][k] += wv * c[k];
                }
            }
        }
        out
    }
}

/// The properties of a NURBS object (GLU 1.3 §7.6 defaults).
#[derive(Clone, Copy, Debug)]
pub struct Props {
    pub culling: bool,
    pub sampling_tolerance: f64,
    pub parametric_tolerance: f64,
    pub display_mode: GLenum,
    pub sampling_method: GLenum,
    pub u_step: f64,
    pub v_step: f64,
    pub auto_load_matrix: bool,
    pub mode: GLenum,
}

impl Default for Props {
    fn default() -> Self {
        Props {
            culling: false,
            sampling_tolerance: 50.0,
            parametric_tolerance: 0.5,
            display_mode: GLU_FILL,
            sampling_method: GLU_PATH_LENGTH,
            u_step: 100.0,
            v_step: 100.0,
            auto_load_matrix: true,
            mode: GLU_NURBS_RENDERER,
        }
    }
}

/// The modelview·projection product and viewport the screen-space criteria and
/// culling use (column-major, as the GL stores them).
#[derive(Clone, Copy, Debug)]
pub struct View {
    pub mvp: [f64; 16],
    pub viewport: [f64; 4],
}

impl View {
    pub fn new(model: &[f64; 16], proj: &[f64; 16], viewport: [f64; 4]) -> View {
        let mut mvp = [0.0; 16];
        for c in 0..4 {
            for r in 0..4 {
                mvp[c * 4 + r] = (0..4).map(|k| proj[k * 4 + r] * model[c * 4 + k]).sum();
            }
        }
        View { mvp, viewport }
    }

    fn clip(&self, p: [f64; 4]) -> [f64; 4] {
        let m = &self.mvp;
        std::array::from_fn(|r| (0..4).map(|c| m[c * 4 + r] * p[c]).sum())
    }

    /// Window x, y of a homogeneous object point (w clamped away from 0).
    fn window(&self, p: [f64; 4]) -> [f64; 3] {
        let c = self.clip(p);
        let w = if c[3].abs() < 1e-12 { 1e-12 } else { c[3] };
        let vp = &self.viewport;
        [
            vp[0] + (c[0] / w + 1.0) * vp[2] / 2.0,
            vp[1] + (c[1] / w + 1.0) * vp[3] / 2.0,
            0.0,
        ]
    }

    /// Whether every point lies outside one clip plane (GLU_CULLING).
    pub fn culls(&self, pts: &[[f64; 4]]) -> bool {
        let c: Vec<[f64; 4]> = pts.iter().map(|&p| self.clip(p)).collect();
        (0..3).any(|axis| c.iter().all(|p| p[axis] > p[3]) || c.iter().all(|p| p[axis] < -p[3]))
    }
}

/// A homogeneous object-space point from a vertex map's control point.
fn homogeneous(kind: Kind, c: &[f64]) -> [f64; 4] {
    if kind == Kind::Vertex4 {
        [c[0], c[1], c[2], c[3]]
    } else {
        [c[0], c[1], c[2], 1.0]
    }
}

/// What the step count of a span is measured in.
struct Criterion<'a> {
    props: &'a Props,
    view: &'a View,
    kind: Kind,
}

/// The most steps one span may take, and the most grid points a surface may have
/// (huge U_STEP values or tolerances near 0 must not exhaust memory).
const MAX_SPAN_STEPS: usize = 4096;
const MAX_GRID_POINTS: usize = 1 << 20;

impl Criterion<'_> {
    /// The point used for distances: window coordinates or object coordinates.
    fn place(&self, c: &[f64]) -> [f64; 3] {
        let h = homogeneous(self.kind, c);
        match self.props.sampling_method {
            GLU_PATH_LENGTH | GLU_PARAMETRIC_ERROR => self.view.window(h),
            _ => {
                let w = if h[3].abs() < 1e-12 { 1e-12 } else { h[3] };
                [h[0] / w, h[1] / w, h[2] / w]
            }
        }
    }

    /// Steps for one span whose local control polygon (in the direction sampled) is
    /// `rows` of points; `width` is the span's parameter width, `u_step` the
    /// DOMAIN_DISTANCE rate.
    fn steps(&self, rows: &[Vec<[f64; 3]>], width: f64, u_step: f64) -> usize {
        let dist = |a: [f64; 3], b: [f64; 3]| {
            ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
        };
        let n = match self.props.sampling_method {
            GLU_DOMAIN_DISTANCE => (u_step * width).ceil(),
            GLU_PATH_LENGTH | GLU_OBJECT_PATH_LENGTH => {
                // The velocity bound |C'| ≤ p·max|ΔP| over the span, against half the
                // tolerance: SGI's libGLU takes about twice the steps of the plain
                // bound (measured on surface.c: 53×67 samples at tolerance 25).
                let edge = rows
                    .iter()
                    .flat_map(|r| r.windows(2).map(|w| dist(w[0], w[1])))
                    .fold(0.0, f64::max);
                let p = rows.first().map_or(1, |r| r.len()).saturating_sub(1) as f64;
                (2.0 * p * edge / self.props.sampling_tolerance).ceil()
            }
            _ => {
                // Bezier bound: |C''| ≤ p(p−1)·max|Δ²P|; chord error ≤ |C''|·h²/8.
                let bend = rows
                    .iter()
                    .flat_map(|r| {
                        r.windows(3).map(|w| {
                            dist([w[0][0] + w[2][0], w[0][1] + w[2][1], w[0][2] + w[2][2]], {
                                let m = w[1];
                                [2.0 * m[0], 2.0 * m[1], 2.0 * m[2]]
                            })
                        })
                    })
                    .fold(0.0, f64::max);
                let p = rows.first().map_or(1, |r| r.len()).saturating_sub(1) as f64;
                (p * (p - 1.0) * bend / (8.0 * self.props.parametric_tolerance))
                    .sqrt()
                    .ceil()
            }
        };
        if n.is_nan() {
            1
        } else {
            (n as usize).clamp(1, MAX_SPAN_STEPS)
        }
    }
}

/// The sample parameters along one direction: each span split into its steps.
fn samples(basis: &Basis, steps: &[usize]) -> Vec<f64> {
    let spans = basis.spans();
    let mut out = vec![basis.knots[spans[0]]];
    for (&i, &n) in spans.iter().zip(steps) {
        let (a, b) = (basis.knots[i], basis.knots[i + 1]);
        for s in 1..=n {
            out.push(if s == n {
                b
            } else {
                a + (b - a) * s as f64 / n as f64
            });
        }
    }
    out
}

/// One tessellated vertex: position and the attributes the maps give.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: Option<[f32; 3]>,
    pub color: Option<[f32; 4]>,
    /// Texture coordinates and how many of them the map gives (1–4).
    pub tex: Option<([f32; 4], usize)>,
    pub index: Option<f32>,
}

/// Where primitives go: the GL (renderer) or the application's callbacks.
pub trait Sink {
    fn begin(&mut self, mode: GLenum);
    fn vertex(&mut self, v: &Vertex);
    fn end(&mut self);
}

fn f32s<const N: usize>(v: &[f64]) -> [f32; N] {
    std::array::from_fn(|k| v.get(k).copied().unwrap_or(if k == 3 { 1.0 } else { 0.0 }) as f32)
}

fn normalize(n: [f64; 3]) -> Option<[f64; 3]> {
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    (l > 1e-300 && l.is_finite()).then(|| [n[0] / l, n[1] / l, n[2] / l])
}

/// A surface ready to tessellate: its maps (one vertex map) and trimming loops.
pub struct SurfaceJob<'a> {
    pub maps: &'a [Surface],
    /// Closed loops in (s, t); empty = the whole domain.
    pub loops: &'a [Vec<[f64; 2]>],
    /// Whether to compute normals from the derivatives when no normal map is given
    /// (always in tessellator mode; GL_AUTO_NORMAL in renderer mode, as the GL's
    /// evaluators that SGI's libGLU renders through would).
    pub auto_normal: bool,
}

impl SurfaceJob<'_> {
    fn vertex_map(&self) -> &Surface {
        self.maps
            .iter()
            .find(|m| m.kind.is_vertex())
            .expect("vertex map checked")
    }

    /// Position and attributes at (u, v).
    pub fn vertex(&self, u: f64, v: f64) -> Vertex {
        let mut out = Vertex::default();
        let mut normal_map = false;
        for m in self.maps {
            match m.kind {
                Kind::Vertex3 | Kind::Vertex4 => {
                    let [p, pu, pv] = m.eval(u, v);
                    let (pos, su, sv) = if m.kind == Kind::Vertex4 {
                        let w = if p[3] == 0.0 { 1e-300 } else { p[3] };
                        let pos: [f64; 3] = std::array::from_fn(|k| p[k] / w);
                        let su: [f64; 3] = std::array::from_fn(|k| (pu[k] - pos[k] * pu[3]) / w);
                        let sv: [f64; 3] = std::array::from_fn(|k| (pv[k] - pos[k] * pv[3]) / w);
                        (pos, su, sv)
                    } else {
                        (
                            [p[0], p[1], p[2]],
                            [pu[0], pu[1], pu[2]],
                            [pv[0], pv[1], pv[2]],
                        )
                    };
                    out.position = f32s(&pos);
                    if self.auto_normal && out.normal.is_none() {
                        let n = cross(su, sv);
                        out.normal = normalize(n)
                            .or_else(|| self.nudged_normal(m, u, v))
                            .map(|n| f32s(&n));
                    }
                }
                Kind::Normal => {
                    normal_map = true;
                    out.normal = Some(f32s(&m.eval(u, v)[0]));
                }
                Kind::Color4 => out.color = Some(f32s(&m.eval(u, v)[0])),
                Kind::Texture(n) => out.tex = Some((f32s(&m.eval(u, v)[0]), n)),
                Kind::Index => out.index = Some(m.eval(u, v)[0][0] as f32),
                Kind::Trim2 | Kind::Trim3 => {}
            }
        }
        if normal_map {
            // A normal map wins over the computed normal whatever the map order.
            if let Some(m) = self.maps.iter().find(|m| m.kind == Kind::Normal) {
                out.normal = Some(f32s(&m.eval(u, v)[0]));
            }
        }
        out
    }

    /// Where the derivatives' cross product vanishes (a collapsed edge), the normal
    /// a little way into the domain.
    fn nudged_normal(&self, m: &Surface, u: f64, v: f64) -> Option<[f64; 3]> {
        let (u0, u1) = m.s.range();
        let (v0, v1) = m.t.range();
        let e = 1e-4;
        let nu = u + if u < (u0 + u1) / 2.0 { e } else { -e } * (u1 - u0);
        let nv = v + if v < (v0 + v1) / 2.0 { e } else { -e } * (v1 - v0);
        let [p, pu, pv] = m.eval(nu, nv);
        let w = if m.kind == Kind::Vertex4 { p[3] } else { 1.0 };
        let pos: [f64; 3] = std::array::from_fn(|k| p[k] / w);
        let g = |d: &[f64]| -> [f64; 3] {
            let dw = if m.kind == Kind::Vertex4 { d[3] } else { 0.0 };
            std::array::from_fn(|k| (d[k] - pos[k] * dw) / w)
        };
        normalize(cross(g(&pu), g(&pv)))
    }

    /// The u and v sample parameters for `props`/`view`.
    pub fn grid(&self, props: &Props, view: &View) -> (Vec<f64>, Vec<f64>) {
        let m = self.vertex_map();
        let crit = Criterion {
            props,
            view,
            kind: m.kind,
        };
        let (sspans, tspans) = (m.s.spans(), m.t.spans());
        let (p, q) = (m.s.order, m.t.order);
        let place = |i: usize, j: usize| crit.place(m.point(i, j));
        let mut su = vec![1usize; sspans.len()];
        let mut sv = vec![1usize; tspans.len()];
        for (a, &i) in sspans.iter().enumerate() {
            for (b, &j) in tspans.iter().enumerate() {
                let (i0, j0) = (i + 1 - p, j + 1 - q);
                let urows: Vec<Vec<[f64; 3]>> = (0..q)
                    .map(|y| (0..p).map(|x| place(i0 + x, j0 + y)).collect())
                    .collect();
                let vrows: Vec<Vec<[f64; 3]>> = (0..p)
                    .map(|x| (0..q).map(|y| place(i0 + x, j0 + y)).collect())
                    .collect();
                let wu = m.s.knots[i + 1] - m.s.knots[i];
                let wv = m.t.knots[j + 1] - m.t.knots[j];
                su[a] = su[a].max(crit.steps(&urows, wu, props.u_step));
                sv[b] = sv[b].max(crit.steps(&vrows, wv, props.v_step));
            }
        }
        // Keep the grid bounded: scale every span's steps down together.
        let total = |s: &[usize]| s.iter().sum::<usize>() + 1;
        while total(&su) * total(&sv) > MAX_GRID_POINTS {
            for s in su.iter_mut().chain(sv.iter_mut()) {
                *s = (*s).div_ceil(2);
            }
        }
        (samples(&m.s, &su), samples(&m.t, &sv))
    }

    /// Tessellates into `sink`: strips/triangles (FILL), their outlines
    /// (OUTLINE_POLYGON, renderer only) or patch and trim outlines (OUTLINE_PATCH).
    pub fn tessellate(
        &self,
        props: &Props,
        view: &View,
        outline_polygon: bool,
        sink: &mut dyn Sink,
    ) {
        let (us, vs) = self.grid(props, view);
        if props.display_mode == GLU_OUTLINE_PATCH {
            self.outline_patch(&us, &vs, sink);
            return;
        }
        let region = Region::new(self.loops, &us, &vs);
        let verts: Vec<Vertex> = vs
            .iter()
            .flat_map(|&v| us.iter().map(move |&u| (u, v)))
            .map(|(u, v)| self.vertex(u, v))
            .collect();
        let at = |i: usize, j: usize| &verts[j * us.len() + i];
        let tri = |sink: &mut dyn Sink, a: &Vertex, b: &Vertex, c: &Vertex| {
            if outline_polygon {
                sink.begin(GL_LINE_LOOP);
            }
            sink.vertex(a);
            sink.vertex(b);
            sink.vertex(c);
            if outline_polygon {
                sink.end();
            }
        };
        let mut clipped = Vec::new();
        for j in 0..vs.len() - 1 {
            let mut i = 0;
            while i < us.len() - 1 {
                match region.cell(i, j) {
                    Cell::Out => i += 1,
                    Cell::Crossed => {
                        clipped.push((i, j));
                        i += 1;
                    }
                    Cell::In => {
                        let start = i;
                        while i < us.len() - 1 && region.cell(i, j) == Cell::In {
                            i += 1;
                        }
                        if outline_polygon {
                            // Whole cells outline as quads, as the GL's line meshes
                            // SGI's libGLU draws them with.
                            for c in start..i {
                                sink.begin(GL_LINE_LOOP);
                                for (x, y) in [(c, j), (c + 1, j), (c + 1, j + 1), (c, j + 1)] {
                                    sink.vertex(at(x, y));
                                }
                                sink.end();
                            }
                        } else {
                            // Counter-clockwise in (u, v): front facing along Su × Sv.
                            sink.begin(GL_TRIANGLE_STRIP);
                            for c in start..=i {
                                sink.vertex(at(c, j + 1));
                                sink.vertex(at(c, j));
                            }
                            sink.end();
                        }
                    }
                }
            }
        }
        if clipped.is_empty() {
            return;
        }
        if !outline_polygon {
            sink.begin(GL_TRIANGLES);
        }
        for (i, j) in clipped {
            let rect = [us[i], vs[j], us[i + 1], vs[j + 1]];
            for t in region.clip_cell(rect) {
                let [a, b, c] = t.map(|p| self.vertex(p[0], p[1]));
                tri(sink, &a, &b, &c);
            }
        }
        if !outline_polygon {
            sink.end();
        }
    }

    /// GLU_OUTLINE_PATCH: the trimming loops (or the domain's edge) and the inner
    /// patch boundaries (knot lines) inside the region, as line strips.
    fn outline_patch(&self, us: &[f64], vs: &[f64], sink: &mut dyn Sink) {
        let m = self.vertex_map();
        let (u0, u1) = m.s.range();
        let (v0, v1) = m.t.range();
        let edge = [[u0, v0], [u1, v0], [u1, v1], [u0, v1], [u0, v0]];
        let boundary: Vec<Vec<[f64; 2]>> = if self.loops.is_empty() {
            vec![refine(&edge, us, vs)]
        } else {
            self.loops.iter().map(|l| refine(l, us, vs)).collect()
        };
        for l in &boundary {
            sink.begin(GL_LINE_STRIP);
            for p in l {
                sink.vertex(&self.vertex(p[0], p[1]));
            }
            sink.end();
        }
        let region = Region::new(self.loops, us, vs);
        let mut lines: Vec<Vec<[f64; 2]>> = Vec::new();
        for &i in &m.s.spans()[1..] {
            let u = m.s.knots[i];
            lines.push(vs.iter().map(|&v| [u, v]).collect());
        }
        for &j in &m.t.spans()[1..] {
            let v = m.t.knots[j];
            lines.push(us.iter().map(|&u| [u, v]).collect());
        }
        for line in lines {
            let mut open = false;
            for w in line.windows(2) {
                let mid = [(w[0][0] + w[1][0]) / 2.0, (w[0][1] + w[1][1]) / 2.0];
                let inside = region.contains(mid);
                if inside && !open {
                    sink.begin(GL_LINE_STRIP);
                    sink.vertex(&self.vertex(w[0][0], w[0][1]));
                    open = true;
                } else if !inside && open {
                    sink.end();
                    open = false;
                }
                if inside {
                    sink.vertex(&self.vertex(w[1][0], w[1][1]));
                }
            }
            if open {
                sink.end();
            }
        }
    }
}

/// A polyline with extra points so that no segment spans more than one grid cell
/// width (outlines then follow the surface).
fn refine(l: &[[f64; 2]], us: &[f64], vs: &[f64]) -> Vec<[f64; 2]> {
    let du = (us[us.len() - 1] - us[0]) / (us.len() - 1) as f64;
    let dv = (vs[vs.len() - 1] - vs[0]) / (vs.len() - 1) as f64;
    let mut out = vec![l[0]];
    for w in l.windows(2) {
        let n = ((w[1][0] - w[0][0]).abs() / du)
            .max((w[1][1] - w[0][1]).abs() / dv)
            .ceil()
            .clamp(1.0, MAX_SPAN_STEPS as f64) as usize;
        for s in 1..=n {
            let t = s as f64 / n as f64;
            out.push([
                w[0][0] + (w[1][0] - w[0][0]) * t,
                w[0][1] + (w[1][1] - w[0][1]) * t,
            ]);
        }
    }
    out
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Cell {
    In,
    Out,
    Crossed,
}

/// The trimmed region over the sampling grid: which cells a loop crosses, and the
/// winding number (positive = kept, §7.5's orientation rule) of the others.
struct Region<'a> {
    loops: &'a [Vec<[f64; 2]>],
    cells: Vec<Cell>,
    nu: usize,
}

impl<'a> Region<'a> {
    fn new(loops: &'a [Vec<[f64; 2]>], us: &[f64], vs: &[f64]) -> Region<'a> {
        let (nu, nv) = (us.len() - 1, vs.len() - 1);
        if loops.is_empty() {
            return Region {
                loops,
                cells: vec![Cell::In; nu * nv],
                nu,
            };
        }
        let mut crossed = vec![false; nu * nv];
        // The cells (by index ranges) a segment's bounding box touches.
        let range = |g: &[f64], a: f64, b: f64| {
            let lo = g.partition_point(|&x| x < a.min(b)).saturating_sub(1);
            let hi = g.partition_point(|&x| x <= a.max(b)).min(g.len() - 1);
            lo..hi.max(lo + 1).min(g.len() - 1)
        };
        for l in loops {
            for w in l.windows(2) {
                for j in range(vs, w[0][1], w[1][1]) {
                    for i in range(us, w[0][0], w[1][0]) {
                        crossed[j * nu + i] = true;
                    }
                }
            }
        }
        let mut region = Region {
            loops,
            cells: Vec::with_capacity(nu * nv),
            nu,
        };
        for j in 0..nv {
            for i in 0..nu {
                let c = if crossed[j * nu + i] {
                    Cell::Crossed
                } else if region.contains([(us[i] + us[i + 1]) / 2.0, (vs[j] + vs[j + 1]) / 2.0]) {
                    Cell::In
                } else {
                    Cell::Out
                };
                region.cells.push(c);
            }
        }
        region
    }

    fn cell(&self, i: usize, j: usize) -> Cell {
        self.cells[j * self.nu + i]
    }

    fn winding(&self, p: [f64; 2]) -> i64 {
        let mut w = 0;
        for l in self.loops {
            for s in l.windows(2) {
                let (a, b) = (s[0], s[1]);
                let side = (b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1]);
                if a[1] <= p[1] && b[1] > p[1] && side > 0.0 {
                    w += 1;
                } else if a[1] > p[1] && b[1] <= p[1] && side < 0.0 {
                    w -= 1;
                }
            }
        }
        w
    }

    fn contains(&self, p: [f64; 2]) -> bool {
        self.loops.is_empty() || self.winding(p) > 0
    }

    /// Triangles (counter-clockwise, in (u, v)) covering the part of cell `rect`
    /// (u0, v0, u1, v1) inside the region: each loop clipped to the cell
    /// (Sutherland–Hodgman keeps the winding numbers inside the cell), then the
    /// positive-winding area triangulated.
    fn clip_cell(&self, rect: [f64; 4]) -> Vec<[[f64; 2]; 3]> {
        let mut contours = Vec::new();
        for l in self.loops {
            let mut poly: Vec<[f64; 2]> = l[..l.len() - 1].to_vec();
            for (axis, bound, keep_below) in [
                (0, rect[0], false),
                (0, rect[2], true),
                (1, rect[1], false),
                (1, rect[3], true),
            ] {
                poly = clip_half(&poly, axis, bound, keep_below);
                if poly.is_empty() {
                    break;
                }
            }
            let area: f64 = (0..poly.len())
                .map(|k| {
                    let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
                    a[0] * b[1] - b[0] * a[1]
                })
                .sum();
            let cell_area = (rect[2] - rect[0]) * (rect[3] - rect[1]);
            if poly.len() >= 3 && area.abs() > 1e-9 * cell_area {
                contours.push(poly.iter().map(|p| [p[0], p[1], 0.0]).collect::<Vec<_>>());
            }
        }
        if contours.is_empty() {
            return Vec::new();
        }
        let all: Vec<[f64; 3]> = contours.iter().flatten().copied().collect();
        let out = tess::tessellate(
            &contours,
            [0.0, 0.0, 1.0],
            tess::GLU_TESS_WINDING_POSITIVE,
            false,
        );
        let point = |k: usize| {
            let p = if k < all.len() {
                all[k]
            } else {
                out.new_vertices[k - all.len()].coords
            };
            [p[0], p[1]]
        };
        out.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(point);
                let o = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
                if o < 0.0 { [a, c, b] } else { [a, b, c] }
            })
            .collect()
    }
}

/// One Sutherland–Hodgman step: the part of closed polygon `poly` on one side of
/// the line coordinate[axis] = bound.
fn clip_half(poly: &[[f64; 2]], axis: usize, bound: f64, keep_below: bool) -> Vec<[f64; 2]> {
    let inside = |p: &[f64; 2]| {
        if keep_below {
            p[axis] <= bound
        } else {
            p[axis] >= bound
        }
    };
    let mut out = Vec::with_capacity(poly.len() + 4);
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        let (ia, ib) = (inside(&a), inside(&b));
        if ia {
            out.push(a);
        }
        if ia != ib {
            let t = (bound - a[axis]) / (b[axis] - a[axis]);
            let mut p = [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
            p[axis] = bound;
            out.push(p);
        }
    }
    out
}

/// A curve ready to tessellate (gluEndCurve): its maps, one a vertex map.
pub struct CurveJob<'a> {
    pub maps: &'a [Curve],
}

impl CurveJob<'_> {
    fn vertex_map(&self) -> &Curve {
        self.maps
            .iter()
            .find(|m| m.kind.is_vertex())
            .expect("vertex map checked")
    }

    /// The sample parameters of the vertex map's range.
    pub fn params(&self, props: &Props, view: &View) -> Vec<f64> {
        let m = self.vertex_map();
        let crit = Criterion {
            props,
            view,
            kind: m.kind,
        };
        let dim = m.kind.dim();
        let steps: Vec<usize> = m
            .basis
            .spans()
            .iter()
            .map(|&i| {
                let i0 = i + 1 - m.basis.order;
                let row: Vec<[f64; 3]> = (0..m.basis.order)
                    .map(|k| crit.place(&m.ctl[(i0 + k) * dim..][..dim]))
                    .collect();
                let w = m.basis.knots[i + 1] - m.basis.knots[i];
                crit.steps(&[row], w, props.u_step)
            })
            .collect();
        samples(&m.basis, &steps)
    }

    pub fn vertex(&self, u: f64) -> Vertex {
        let mut out = Vertex::default();
        for m in self.maps {
            let (p, _) = m.eval(u);
            match m.kind {
                Kind::Vertex3 => out.position = f32s(&p),
                Kind::Vertex4 => {
                    let w = if p[3] == 0.0 { 1e-300 } else { p[3] };
                    out.position = f32s(&[p[0] / w, p[1] / w, p[2] / w]);
                }
                Kind::Normal => out.normal = Some(f32s(&p)),
                Kind::Color4 => out.color = Some(f32s(&p)),
                Kind::Texture(n) => out.tex = Some((f32s(&p), n)),
                Kind::Index => out.index = Some(p[0] as f32),
                Kind::Trim2 | Kind::Trim3 => {}
            }
        }
        out
    }

    /// The curve as one line strip.
    pub fn tessellate(&self, props: &Props, view: &View, sink: &mut dyn Sink) {
        let params = self.params(props, view);
        sink.begin(GL_LINE_STRIP);
        for u in params {
            sink.vertex(&self.vertex(u));
        }
        sink.end();
    }
}

/// A trimming curve in (s, t): a polyline (gluPwlCurve) or a NURBS curve, sampled
/// finely enough for a grid whose cells are about `cell` wide.
pub fn trim_points(curve: &Curve, cell: f64) -> Vec<[f64; 2]> {
    let dim = curve.kind.dim();
    let to2 = |p: &[f64]| {
        if curve.kind == Kind::Trim3 {
            let w = if p[2] == 0.0 { 1e-300 } else { p[2] };
            [p[0] / w, p[1] / w]
        } else {
            [p[0], p[1]]
        }
    };
    let b = &curve.basis;
    let mut out = Vec::new();
    for &i in &b.spans() {
        let i0 = i + 1 - b.order;
        let pts: Vec<[f64; 2]> = (0..b.order)
            .map(|k| to2(&curve.ctl[(i0 + k) * dim..][..dim]))
            .collect();
        let len: f64 = pts
            .windows(2)
            .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
            .sum();
        // Straight pieces (order 2) need no subdivision.
        let least = if b.order == 2 { 1.0 } else { 4.0 };
        let n = (len / cell.max(1e-12))
            .ceil()
            .clamp(least, MAX_SPAN_STEPS as f64) as usize;
        let (a, z) = (b.knots[i], b.knots[i + 1]);
        if out.is_empty() {
            out.push(to2(&curve.eval(a).0));
        }
        for s in 1..=n {
            out.push(to2(&curve.eval(a + (z - a) * s as f64 / n as f64).0));
        }
    }
    out
}

/// Joins trimming pieces into one closed loop (last point = first point), or
/// error 31 when a piece does not start where the previous one ended.
pub fn join_loop(pieces: &[Vec<[f64; 2]>], scale: f64) -> Result<Vec<[f64; 2]>, u32> {
    let eps = 1e-5 * scale.max(1e-30);
    let near = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs() <= eps && (a[1] - b[1]).abs() <= eps;
    let mut out: Vec<[f64; 2]> = Vec::new();
    for piece in pieces {
        let Some(&first) = piece.first() else {
            return Err(err::MISSING_TRIM);
        };
        match out.last() {
            Some(&last) if !near(last, first) => return Err(err::UNCONNECTED_TRIM),
            Some(_) => out.extend_from_slice(&piece[1..]),
            None => out.extend_from_slice(piece),
        }
    }
    if out.len() < 3 || !near(out[0], out[out.len() - 1]) {
        return Err(err::UNCONNECTED_TRIM);
    }
    let n = out.len();
    out[n - 1] = out[0];
    Ok(out)
}
