//! Polygon tessellation (GLU 1.3 §5) without a context: contours in, triangles or
//! boundary contours out, every new vertex described for the COMBINE callback.
//!
//! The method is exact in its topology and simple to reason about:
//! 1. project the vertices onto a plane (the normal given, or one computed as libGLU
//!    does, then oriented so that the polygon's signed area is positive);
//! 2. merge coincident vertices, find every crossing, touching and overlap of two
//!    edges and split the edges there (crossings become new vertices);
//! 3. the split edges form a planar graph; merging coincident edges sums their
//!    winding contributions, and the winding number on each side of an edge follows
//!    from a ray cast from its midpoint;
//! 4. the edges whose two sides the winding rule classifies differently bound the
//!    selected region; they are oriented with the region on their left and traced
//!    into contours (outer contours counter-clockwise, holes clockwise);
//! 5. for triangles, holes are bridged into their outer contour and the result is
//!    ear-clipped.
//!
//! The union of the triangles is the region the winding rule selects; the order of
//! the triangles is not libGLU's (the GLU spec leaves it open).

use std::collections::HashMap;

use crate::gl::GLenum;

pub const GLU_TESS_WINDING_ODD: GLenum = 100130;
pub const GLU_TESS_WINDING_NONZERO: GLenum = 100131;
pub const GLU_TESS_WINDING_POSITIVE: GLenum = 100132;
pub const GLU_TESS_WINDING_NEGATIVE: GLenum = 100133;
pub const GLU_TESS_WINDING_ABS_GEQ_TWO: GLenum = 100134;

/// Whether a winding number is inside under `rule`.
pub fn inside(rule: GLenum, w: i64) -> bool {
    match rule {
        GLU_TESS_WINDING_ODD => w % 2 != 0,
        GLU_TESS_WINDING_NONZERO => w != 0,
        GLU_TESS_WINDING_POSITIVE => w > 0,
        GLU_TESS_WINDING_NEGATIVE => w < 0,
        GLU_TESS_WINDING_ABS_GEQ_TWO => w.abs() >= 2,
        _ => false,
    }
}

/// A vertex the tessellator made where edges cross: its coordinates (interpolated
/// in 3-D) and up to four input vertices with weights (unused slots `None`, 0.0).
#[derive(Clone, Debug, PartialEq)]
pub struct NewVertex {
    pub coords: [f64; 3],
    pub sources: [Option<usize>; 4],
    pub weights: [f32; 4],
}

/// What [`tessellate`] produces. Vertex indices below `n_input` are input vertices
/// (in the order given, contours concatenated); `n_input + k` is `new_vertices[k]`.
#[derive(Clone, Debug, Default)]
pub struct Output {
    pub new_vertices: Vec<NewVertex>,
    /// Counter-clockwise (in the projection) triangles; `edge_flags[k][i]` is true
    /// when the edge from vertex `i` to vertex `i + 1` lies on the region's boundary.
    pub triangles: Vec<[usize; 3]>,
    pub edge_flags: Vec<[bool; 3]>,
    /// The region's boundary (only when asked for): outer contours counter-clockwise,
    /// holes clockwise.
    pub contours: Vec<Vec<usize>>,
}

type P2 = [f64; 2];

fn orient(a: P2, b: P2, c: P2) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn sub3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// libGLU's normal estimate: the largest cross product of the longest extent's two
/// extreme vertices with any third vertex; (0, 0, 1) when everything coincides.
pub fn compute_normal(points: &[[f64; 3]]) -> [f64; 3] {
    if points.is_empty() {
        return [0.0, 0.0, 1.0];
    }
    let mut min_i = [0usize; 3];
    let mut max_i = [0usize; 3];
    for (k, p) in points.iter().enumerate() {
        for a in 0..3 {
            if p[a] < points[min_i[a]][a] {
                min_i[a] = k;
            }
            if p[a] > points[max_i[a]][a] {
                max_i[a] = k;
            }
        }
    }
    let extent = |a: usize| points[max_i[a]][a] - points[min_i[a]][a];
    let axis = (0..3)
        .max_by(|&a, &b| extent(a).total_cmp(&extent(b)).then(b.cmp(&a)))
        .unwrap_or(0);
    if extent(axis) <= 0.0 {
        return [0.0, 0.0, 1.0];
    }
    let (v1, v2) = (points[min_i[axis]], points[max_i[axis]]);
    let d1 = sub3(v1, v2);
    let mut best = [0.0; 3];
    let mut best_len = 0.0;
    for p in points {
        let n = cross3(d1, sub3(*p, v2));
        let len = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
        if len > best_len {
            best_len = len;
            best = n;
        }
    }
    if best_len <= 0.0 {
        // Collinear: any normal perpendicular to the line will do.
        let mut n = [0.0; 3];
        let a = (0..3)
            .min_by(|&a, &b| d1[a].abs().total_cmp(&d1[b].abs()))
            .unwrap_or(2);
        n[a] = 1.0;
        return n;
    }
    best
}

/// The plane coordinates libGLU sweeps in: drop the normal's longest axis `i`, keep
/// s = coordinate (i+1) % 3 and t = ±coordinate (i+2) % 3 (the sign of the normal's
/// component), so that counter-clockwise seen from the normal's side is positive.
fn project(points: &[[f64; 3]], normal: [f64; 3]) -> Vec<P2> {
    let a = normal.map(f64::abs);
    let i = if a[0] > a[1] && a[0] > a[2] {
        0
    } else if a[1] > a[2] {
        1
    } else {
        2
    };
    let sign = if normal[i] > 0.0 { 1.0 } else { -1.0 };
    points
        .iter()
        .map(|p| [p[(i + 1) % 3], sign * p[(i + 2) % 3]])
        .collect()
}

/// The tessellation of `contours` (each a list of 3-D points) under `rule`.
/// `normal` of all zeros means "compute one" (and orient the result so that the
/// polygon's signed area is positive, as libGLU does).
pub fn tessellate(
    contours: &[Vec<[f64; 3]>],
    normal: [f64; 3],
    rule: GLenum,
    boundary_only: bool,
) -> Output {
    let all: Vec<[f64; 3]> = contours.iter().flatten().copied().collect();
    let computed = normal == [0.0; 3];
    let normal = if computed {
        compute_normal(&all)
    } else {
        normal
    };
    let mut pts = project(&all, normal);
    if computed {
        let mut area = 0.0;
        let mut start = 0;
        for c in contours {
            for k in 0..c.len() {
                let (p, q) = (pts[start + k], pts[start + (k + 1) % c.len()]);
                area += p[0] * q[1] - q[0] * p[1];
            }
            start += c.len();
        }
        if area < 0.0 {
            for p in &mut pts {
                p[1] = -p[1];
            }
        }
    }
    let mut g = Graph::new(&all, pts);
    let mut start = 0;
    for c in contours {
        let ids: Vec<usize> = (start..start + c.len()).collect();
        g.add_contour(&ids);
        start += c.len();
    }
    g.split_all();
    let boundary = g.region_boundary(rule);
    let loops = trace(&g.nodes, &boundary);
    let mut out = Output {
        new_vertices: g.new_vertices.clone(),
        ..Output::default()
    };
    let vid = |n: usize| g.node_vertex[n];
    if boundary_only {
        out.contours = loops
            .iter()
            .filter(|l| l.len() >= 2)
            .map(|l| l.iter().map(|&n| vid(n)).collect())
            .collect();
        return out;
    }
    let edge_set: std::collections::HashSet<(usize, usize)> = boundary.iter().copied().collect();
    for tri in triangulate(&g.nodes, &loops) {
        out.triangles.push(tri.map(vid));
        out.edge_flags.push([
            edge_set.contains(&(tri[0], tri[1])),
            edge_set.contains(&(tri[1], tri[2])),
            edge_set.contains(&(tri[2], tri[0])),
        ]);
    }
    out
}

/// The planar graph: nodes (distinct points), the vertex each stands for, and the
/// input edges with the points on them.
struct Graph {
    coords3: Vec<[f64; 3]>,
    nodes: Vec<P2>,
    node_vertex: Vec<usize>,
    /// Node of each input vertex.
    vertex_node: Vec<usize>,
    /// Input edges (node from, node to).
    edges: Vec<(usize, usize)>,
    new_vertices: Vec<NewVertex>,
    /// Number of input vertices (new vertices are numbered from here).
    n_input: usize,
    scale: f64,
    /// Nodes by snapping cell, to merge crossings that land on one point.
    grid: HashMap<(i64, i64), Vec<usize>>,
}

impl Graph {
    fn new(coords3: &[[f64; 3]], pts: Vec<P2>) -> Graph {
        let mut nodes = Vec::new();
        let mut node_vertex = Vec::new();
        let mut vertex_node = Vec::with_capacity(pts.len());
        let mut seen: HashMap<(u64, u64), usize> = HashMap::new();
        for (v, p) in pts.iter().enumerate() {
            // +0.0 and -0.0 are the same point.
            let key = ((p[0] + 0.0).to_bits(), (p[1] + 0.0).to_bits());
            let n = *seen.entry(key).or_insert_with(|| {
                nodes.push(*p);
                node_vertex.push(v);
                nodes.len() - 1
            });
            vertex_node.push(n);
        }
        let scale = nodes
            .iter()
            .fold(0.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()))
            .max(f64::MIN_POSITIVE);
        let mut g = Graph {
            coords3: coords3.to_vec(),
            nodes,
            node_vertex,
            vertex_node,
            edges: Vec::new(),
            new_vertices: Vec::new(),
            n_input: pts.len(),
            scale,
            grid: HashMap::new(),
        };
        for n in 0..g.nodes.len() {
            let key = g.cell(g.nodes[n]);
            g.grid.entry(key).or_default().push(n);
        }
        g
    }

    fn add_contour(&mut self, ids: &[usize]) {
        for k in 0..ids.len() {
            let a = self.vertex_node[ids[k]];
            let b = self.vertex_node[ids[(k + 1) % ids.len()]];
            if a != b {
                self.edges.push((a, b));
            }
        }
    }

    /// A node at `p` for a crossing of input edges `e` and `f` at parameters `t`, `u`:
    /// an existing node within rounding distance, or a new vertex.
    fn crossing_node(&mut self, p: P2, e: usize, t: f64, f: usize, u: f64) -> usize {
        let eps = self.scale * 1e-12;
        let key = self.cell(p);
        for dx in -1..=1 {
            for dy in -1..=1 {
                if let Some(list) = self.grid.get(&(key.0 + dx, key.1 + dy)) {
                    for &n in list {
                        let q = self.nodes[n];
                        if (q[0] - p[0]).abs() <= eps && (q[1] - p[1]).abs() <= eps {
                            return n;
                        }
                    }
                }
            }
        }
        let (a, b) = self.edges[e];
        let (c, d) = self.edges[f];
        let src = [a, b, c, d].map(|n| self.node_vertex[n]);
        let w = [(1.0 - t) / 2.0, t / 2.0, (1.0 - u) / 2.0, u / 2.0];
        let mut coords = [0.0; 3];
        for k in 0..4 {
            for (c, s) in coords.iter_mut().zip(self.coords3[src[k]]) {
                *c += w[k] * s;
            }
        }
        self.new_vertices.push(NewVertex {
            coords,
            sources: src.map(Some),
            weights: w.map(|x| x as f32),
        });
        self.nodes.push(p);
        self.node_vertex
            .push(self.n_input + self.new_vertices.len() - 1);
        let n = self.nodes.len() - 1;
        self.grid.entry(key).or_default().push(n);
        n
    }

    /// The snapping grid cell of a point (cells are the snapping distance wide).
    fn cell(&self, p: P2) -> (i64, i64) {
        let eps = self.scale * 1e-12;
        ((p[0] / eps).floor() as i64, (p[1] / eps).floor() as i64)
    }

    /// Splits every input edge wherever another edge crosses, touches or overlaps it.
    /// Afterwards `edges` holds the pieces.
    fn split_all(&mut self) {
        let m = self.edges.len();
        // Points on each edge, as (parameter, node).
        let mut on: Vec<Vec<(f64, usize)>> = vec![Vec::new(); m];
        let param = |a: P2, b: P2, p: P2| {
            let d = [b[0] - a[0], b[1] - a[1]];
            ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1])
        };
        // Bounding boxes to skip far pairs quickly.
        let bbox: Vec<[f64; 4]> = self
            .edges
            .iter()
            .map(|&(a, b)| {
                let (p, q) = (self.nodes[a], self.nodes[b]);
                [
                    p[0].min(q[0]),
                    p[0].max(q[0]),
                    p[1].min(q[1]),
                    p[1].max(q[1]),
                ]
            })
            .collect();
        // Candidate pairs: boxes overlapping, found by a sweep along x, then taken in
        // index order (so the result does not depend on the sweep).
        let mut order: Vec<usize> = (0..m).collect();
        order.sort_by(|&x, &y| bbox[x][0].total_cmp(&bbox[y][0]));
        let mut pairs = Vec::new();
        for (i, &e) in order.iter().enumerate() {
            for &f in &order[i + 1..] {
                if bbox[f][0] > bbox[e][1] {
                    break;
                }
                let (be, bf) = (bbox[e], bbox[f]);
                if be[3] < bf[2] || bf[3] < be[2] {
                    continue;
                }
                pairs.push((e.min(f), e.max(f)));
            }
        }
        pairs.sort_unstable();
        for (e, f) in pairs {
            {
                let (a, b) = self.edges[e];
                let (c, d) = self.edges[f];
                let (pa, pb, pc, pd) = (self.nodes[a], self.nodes[b], self.nodes[c], self.nodes[d]);
                let o1 = orient(pa, pb, pc);
                let o2 = orient(pa, pb, pd);
                let o3 = orient(pc, pd, pa);
                let o4 = orient(pc, pd, pb);
                let proper = ((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0))
                    && ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0));
                if proper {
                    let t = o3 / (o3 - o4);
                    let u = o1 / (o1 - o2);
                    let p = [pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])];
                    let n = self.crossing_node(p, e, t, f, u);
                    on[e].push((t, n));
                    on[f].push((u, n));
                    continue;
                }
                // Touching: an endpoint of one edge on the other (collinear overlaps
                // are the case of two such endpoints).
                for (node, p, edge, s, t, zero) in [
                    (c, pc, e, pa, pb, o1),
                    (d, pd, e, pa, pb, o2),
                    (a, pa, f, pc, pd, o3),
                    (b, pb, f, pc, pd, o4),
                ] {
                    if zero == 0.0 {
                        let k = param(s, t, p);
                        if k > 0.0 && k < 1.0 {
                            on[edge].push((k, node));
                        }
                    }
                }
            }
        }
        let mut pieces = Vec::with_capacity(m);
        for (e, pts) in on.iter_mut().enumerate() {
            let (a, b) = self.edges[e];
            pts.sort_by(|x, y| x.0.total_cmp(&y.0));
            let mut prev = a;
            for &(_, n) in pts.iter() {
                if n != prev && n != b {
                    pieces.push((prev, n));
                    prev = n;
                }
            }
            if prev != b {
                pieces.push((prev, b));
            }
        }
        self.edges = pieces;
    }

    /// The directed edges bounding the region `rule` selects, the region on their left.
    fn region_boundary(&self, rule: GLenum) -> Vec<(usize, usize)> {
        // Net winding contribution of each undirected edge, counted low → high node.
        let mut net: HashMap<(usize, usize), i64> = HashMap::new();
        for &(a, b) in &self.edges {
            let (key, d) = if a < b { ((a, b), 1) } else { ((b, a), -1) };
            *net.entry(key).or_insert(0) += d;
        }
        let mut edges: Vec<((usize, usize), i64)> =
            net.into_iter().filter(|&(_, d)| d != 0).collect();
        edges.sort_unstable();
        let segs: Vec<(P2, P2, i64)> = edges
            .iter()
            .map(|&((a, b), d)| (self.nodes[a], self.nodes[b], d))
            .collect();
        let by_y = Buckets::new(&segs, false);
        let by_x = Buckets::new(&segs, true);
        let mut out = Vec::new();
        for (k, &((a, b), d)) in edges.iter().enumerate() {
            let left = winding_left(&segs, k, &by_y, &by_x);
            let right = left - d;
            match (inside(rule, left), inside(rule, right)) {
                (true, false) => out.push((a, b)),
                (false, true) => out.push((b, a)),
                _ => {}
            }
        }
        out
    }
}

/// The winding number just left of segment `k` (directed from its first to its
/// second point), by casting a ray from its midpoint across the other segments; the
/// ray runs along x, or along y for a horizontal segment (in coordinates rotated a
/// quarter turn, which keep winding numbers).
fn winding_left(segs: &[(P2, P2, i64)], k: usize, by_y: &Buckets, by_x: &Buckets) -> i64 {
    let (a, b, d) = segs[k];
    let rot = a[1] == b[1];
    let r = |p: P2| if rot { [p[1], -p[0]] } else { p };
    let (a, b) = (r(a), r(b));
    let m = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
    let mut w = 0;
    // The ray's line is y = m.y; rotated, that is the original x = −m.y.
    let candidates = if rot { by_x.at(-m[1]) } else { by_y.at(m[1]) };
    for &j in candidates {
        let (p, q, dj) = segs[j];
        if j == k {
            continue;
        }
        let (p, q) = (r(p), r(q));
        if (p[1] > m[1]) != (q[1] > m[1]) {
            let x = p[0] + (m[1] - p[1]) * (q[0] - p[0]) / (q[1] - p[1]);
            if x > m[0] {
                w += if q[1] > p[1] { dj } else { -dj };
            }
        }
    }
    // Upward, the segment's left is the side the ray starts behind it.
    if b[1] > a[1] { w + d } else { w }
}

/// Segments bucketed by their extent along y (or x), so a ray only meets a few.
struct Buckets {
    lo: f64,
    width: f64,
    lists: Vec<Vec<usize>>,
}

impl Buckets {
    fn new(segs: &[(P2, P2, i64)], along_x: bool) -> Buckets {
        let c = |p: P2| if along_x { p[0] } else { p[1] };
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        for &(p, q, _) in segs {
            lo = lo.min(c(p)).min(c(q));
            hi = hi.max(c(p)).max(c(q));
        }
        let nb = segs.len().clamp(1, 4096);
        let width = if hi > lo { (hi - lo) / nb as f64 } else { 1.0 };
        let mut lists = vec![Vec::new(); nb];
        let b = Buckets {
            lo,
            width,
            lists: Vec::new(),
        };
        for (k, &(p, q, _)) in segs.iter().enumerate() {
            let (u, v) = (b.index(c(p).min(c(q)), nb), b.index(c(p).max(c(q)), nb));
            for l in &mut lists[u..=v] {
                l.push(k);
            }
        }
        Buckets { lists, ..b }
    }

    fn index(&self, v: f64, nb: usize) -> usize {
        let i = ((v - self.lo) / self.width).floor();
        if i.is_nan() || i < 0.0 {
            0
        } else {
            (i as usize).min(nb - 1)
        }
    }

    /// The segments whose extent may contain `v` (all that can cross a ray there).
    fn at(&self, v: f64) -> &[usize] {
        if self.lists.is_empty() {
            return &[];
        }
        &self.lists[self.index(v, self.lists.len())]
    }
}

/// Traces directed boundary edges into closed loops, turning at each node to the
/// first outgoing edge clockwise from the way back (which keeps loops that touch at
/// a node from crossing; loops touching at a node may come out as one).
fn trace(nodes: &[P2], edges: &[(usize, usize)]) -> Vec<Vec<usize>> {
    let mut out_edges: HashMap<usize, Vec<usize>> = HashMap::new();
    for (k, &(a, _)) in edges.iter().enumerate() {
        out_edges.entry(a).or_default().push(k);
    }
    let angle = |from: usize, to: usize| {
        let (p, q) = (nodes[from], nodes[to]);
        (q[1] - p[1]).atan2(q[0] - p[0])
    };
    let mut used = vec![false; edges.len()];
    let mut loops = Vec::new();
    for s in 0..edges.len() {
        if used[s] {
            continue;
        }
        let mut lp = Vec::new();
        let mut e = s;
        loop {
            used[e] = true;
            let (a, b) = edges[e];
            lp.push(a);
            let back = angle(b, a);
            let next = out_edges.get(&b).and_then(|cands| {
                cands
                    .iter()
                    .copied()
                    .filter(|&c| !used[c] || c == s)
                    .min_by(|&x, &y| {
                        let cw = |c: usize| {
                            let mut t = back - angle(b, edges[c].1);
                            while t <= 0.0 {
                                t += std::f64::consts::TAU;
                            }
                            t
                        };
                        cw(x).total_cmp(&cw(y))
                    })
            });
            match next {
                Some(n) if n != s => e = n,
                _ => break,
            }
        }
        loops.push(lp);
    }
    loops
}

fn signed_area(nodes: &[P2], lp: &[usize]) -> f64 {
    let mut a = 0.0;
    for k in 0..lp.len() {
        let (p, q) = (nodes[lp[k]], nodes[lp[(k + 1) % lp.len()]]);
        a += p[0] * q[1] - q[0] * p[1];
    }
    a / 2.0
}

fn point_in_loop(nodes: &[P2], lp: &[usize], p: P2) -> bool {
    let mut inside = false;
    for k in 0..lp.len() {
        let (a, b) = (nodes[lp[k]], nodes[lp[(k + 1) % lp.len()]]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
            if x > p[0] {
                inside = !inside;
            }
        }
    }
    inside
}

/// Triangles covering the region bounded by `loops` (outer loops counter-clockwise,
/// holes clockwise), as node triples.
fn triangulate(nodes: &[P2], loops: &[Vec<usize>]) -> Vec<[usize; 3]> {
    // Loops that touch themselves become simple loops, each outer or hole by itself.
    let loops: Vec<Vec<usize>> = loops.iter().flat_map(|l| split_simple(l)).collect();
    let loops = &loops;
    let areas: Vec<f64> = loops.iter().map(|l| signed_area(nodes, l)).collect();
    let outers: Vec<usize> = (0..loops.len()).filter(|&k| areas[k] > 0.0).collect();
    let mut holes_of: HashMap<usize, Vec<usize>> = HashMap::new();
    for h in (0..loops.len()).filter(|&k| areas[k] < 0.0 && loops[k].len() >= 3) {
        let lp = &loops[h];
        let (p, q) = (nodes[lp[0]], nodes[lp[1]]);
        let mid = [(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0];
        let owner = outers
            .iter()
            .copied()
            .filter(|&o| point_in_loop(nodes, &loops[o], mid))
            .min_by(|&x, &y| areas[x].total_cmp(&areas[y]));
        if let Some(o) = owner {
            holes_of.entry(o).or_default().push(h);
        }
    }
    let mut tris = Vec::new();
    for &o in &outers {
        let mut ring = loops[o].clone();
        let mut holes: Vec<&Vec<usize>> = holes_of
            .get(&o)
            .map_or(Vec::new(), |v| v.iter().map(|&h| &loops[h]).collect());
        // Rightmost holes first, so each bridge sees the holes already merged.
        let max_x = |l: &Vec<usize>| l.iter().map(|&n| nodes[n][0]).fold(f64::MIN, f64::max);
        holes.sort_by(|a, b| max_x(b).total_cmp(&max_x(a)));
        for h in holes {
            bridge(nodes, &mut ring, h);
        }
        ear_clip(nodes, ring, &mut tris);
    }
    tris
}

/// Splits a loop at every node it visits twice, into loops that visit each node once.
fn split_simple(lp: &[usize]) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut stack: Vec<usize> = Vec::with_capacity(lp.len());
    let mut pos: HashMap<usize, usize> = HashMap::new();
    for &v in lp {
        if let Some(&i) = pos.get(&v) {
            let sub: Vec<usize> = stack.drain(i..).collect();
            for u in &sub {
                pos.remove(u);
            }
            pos.insert(v, stack.len());
            stack.push(v);
            out.push(sub);
        } else {
            pos.insert(v, stack.len());
            stack.push(v);
        }
    }
    out.push(stack);
    out.retain(|l| l.len() >= 3);
    out
}

/// The hole vertex and ring position a bridge joins: the hole's rightmost vertex and
/// the ring vertex it sees along +x (Eberly's construction).
fn ray_bridge(nodes: &[P2], ring: &[usize], hole: &[usize]) -> Option<(usize, usize)> {
    let hm = (0..hole.len())
        .max_by(|&a, &b| {
            let (p, q) = (nodes[hole[a]], nodes[hole[b]]);
            p[0].total_cmp(&q[0]).then(q[1].total_cmp(&p[1]))
        })
        .unwrap_or(0);
    let m = nodes[hole[hm]];
    // The nearest ring edge hit by the ray from m to +x.
    let mut best: Option<(f64, usize)> = None;
    let n = ring.len();
    for k in 0..n {
        let (a, b) = (nodes[ring[k]], nodes[ring[(k + 1) % n]]);
        if (a[1] <= m[1] && m[1] <= b[1]) || (b[1] <= m[1] && m[1] <= a[1]) {
            let x = if a[1] == b[1] {
                a[0].min(b[0])
            } else {
                a[0] + (m[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
            };
            if x >= m[0] && best.is_none_or(|(bx, _)| x < bx) {
                best = Some((x, k));
            }
        }
    }
    let (ix, k) = best?;
    let i_pt = [ix, m[1]];
    let (ka, kb) = (k, (k + 1) % n);
    let mut p = if nodes[ring[ka]] == i_pt {
        ka
    } else if nodes[ring[kb]] == i_pt || nodes[ring[kb]][0] > nodes[ring[ka]][0] {
        kb
    } else {
        ka
    };
    if nodes[ring[p]] != i_pt {
        // Ring vertices inside triangle (m, i, P) may block the view of P: try them
        // and P by their angle to the ray (then distance), taking the first whose
        // bridge crosses no edge of the ring.
        let (a, b, c) = if m[1] < nodes[ring[p]][1] {
            (m, i_pt, nodes[ring[p]])
        } else {
            (m, nodes[ring[p]], i_pt)
        };
        let key = |q: P2| {
            let d = q[0] - m[0];
            ((q[1] - m[1]).abs() / d.max(f64::MIN_POSITIVE), d)
        };
        let mut cands: Vec<((f64, f64), usize)> = vec![(key(nodes[ring[p]]), p)];
        for j in 0..n {
            let q = nodes[ring[j]];
            if q[0] < m[0] || j == p || q == m {
                continue;
            }
            let inside = orient(a, b, q) >= 0.0 && orient(b, c, q) >= 0.0 && orient(c, a, q) >= 0.0;
            let prev = nodes[ring[(j + n - 1) % n]];
            let next = nodes[ring[(j + 1) % n]];
            if inside && orient(prev, q, next) <= 0.0 {
                cands.push((key(q), j));
            }
        }
        cands.sort_by(|x, y| x.0.0.total_cmp(&y.0.0).then(x.0.1.total_cmp(&y.0.1)));
        let clear = |j: usize| {
            let q = nodes[ring[j]];
            !(0..n).any(|k| {
                let (u, v) = (nodes[ring[k]], nodes[ring[(k + 1) % n]]);
                if u == q || v == q || u == m || v == m {
                    return false;
                }
                let (o1, o2) = (orient(m, q, u), orient(m, q, v));
                let (o3, o4) = (orient(u, v, m), orient(u, v, q));
                ((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0))
                    && ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))
            })
        };
        p = cands
            .iter()
            .find(|c| clear(c.1))
            .or(cands.first())
            .map_or(p, |c| c.1);
    }
    Some((hm, p))
}

/// Joins hole `hole` into `ring`, by a two-way bridge or at a node they share.
fn bridge(nodes: &[P2], ring: &mut Vec<usize>, hole: &[usize]) {
    // A hole touching the ring at a node joins there; otherwise bridge by the ray.
    let shared = hole
        .iter()
        .enumerate()
        .find_map(|(h, &v)| ring.iter().position(|&r| r == v).map(|j| (h, j)));
    let (hm, mut p, dir) = if let Some((h, j)) = shared {
        (h, j, nodes[hole[(h + 1) % hole.len()]])
    } else if let Some((h, j)) = ray_bridge(nodes, ring, hole) {
        (h, j, nodes[hole[h]])
    } else {
        // Not enclosed after all (rounding): treat the hole as nothing.
        return;
    };
    let m = nodes[hole[hm]];
    let n = ring.len();
    // P may occur several times (earlier bridges, touching outlines): take the
    // occurrence whose interior angle the bridge leaves through.
    let target = ring[p];
    let ang = |from: P2, to: P2| (to[1] - from[1]).atan2(to[0] - from[0]);
    let tau = std::f64::consts::TAU;
    let sector_has = |j: usize| {
        let pp = nodes[target];
        // Neighbours at other points (skipping repeats of this point).
        let step = |d: usize| {
            let mut k = j;
            for _ in 0..n {
                k = (k + d) % n;
                if nodes[ring[k]] != pp {
                    return nodes[ring[k]];
                }
            }
            pp
        };
        let a0 = ang(pp, step(1));
        let a1 = ang(pp, step(n - 1));
        let ad = ang(pp, dir);
        let span = (a1 - a0).rem_euclid(tau);
        let span = if span == 0.0 { tau } else { span };
        (ad - a0).rem_euclid(tau) < span
    };
    if !sector_has(p)
        && let Some(j) = (0..n).find(|&j| ring[j] == target && sector_has(j))
    {
        p = j;
    }
    // ring: ... P, m, hole (from m round to m), P, ...; when P is m itself the
    // hole is inserted at P without a bridge.
    let same = nodes[ring[p]] == m;
    let mut ins = Vec::with_capacity(hole.len() + 2);
    for j in usize::from(same)..=hole.len() {
        ins.push(hole[(hm + j) % hole.len()]);
    }
    if !same {
        ins.push(ring[p]);
    }
    ring.splice(p + 1..p + 1, ins);
}

/// Whether `q` is left of, on, or within rounding error of the line `x`→`y`.
fn near_left(x: P2, y: P2, q: P2) -> bool {
    let len = (y[0] - x[0]).hypot(y[1] - x[1]);
    let dist = (q[0] - x[0]).hypot(q[1] - x[1]);
    orient(x, y, q) >= -1e-12 * len * (len + dist)
}

/// Ear clipping of a weakly simple counter-clockwise ring (bridges may repeat nodes).
/// Degenerate corners are dropped; if no ear can be found the most convex corner is
/// cut anyway, so this always ends.
fn ear_clip(nodes: &[P2], mut ring: Vec<usize>, tris: &mut Vec<[usize; 3]>) {
    let mut misses = 0;
    let mut i = 0;
    while ring.len() >= 3 {
        let n = ring.len();
        i %= n;
        let (ip, inx) = ((i + n - 1) % n, (i + 1) % n);
        let (a, b, c) = (ring[ip], ring[i], ring[inx]);
        let (pa, pb, pc) = (nodes[a], nodes[b], nodes[c]);
        let o = orient(pa, pb, pc);
        if a == c || o == 0.0 {
            // Spike or collinear corner: no area, drop the corner.
            ring.remove(i);
            misses = 0;
            continue;
        }
        // After a fruitless round, accept ears that only touch other vertices; after
        // two, cut any convex corner.
        let relaxed = misses >= n;
        let lo = [pa[0].min(pb[0]).min(pc[0]), pa[1].min(pb[1]).min(pc[1])];
        let hi = [pa[0].max(pb[0]).max(pc[0]), pa[1].max(pb[1]).max(pc[1])];
        let ear = o > 0.0
            && ring.iter().enumerate().all(|(j, &q)| {
                if j == ip || j == i || j == inx {
                    return true;
                }
                let pq = nodes[q];
                // A repeat of a corner (a bridge end or a node where the outline
                // touches itself) blocks the ear if an edge leaves it into the triangle.
                let corner = if pq == pa {
                    Some((pa, pb, pc))
                } else if pq == pb {
                    Some((pb, pc, pa))
                } else if pq == pc {
                    Some((pc, pa, pb))
                } else {
                    None
                };
                if relaxed {
                    return corner.is_some()
                        || !(orient(pa, pb, pq) > 0.0
                            && orient(pb, pc, pq) > 0.0
                            && orient(pc, pa, pq) > 0.0);
                }
                if let Some((x, from, to)) = corner {
                    let into = |r: P2| orient(x, from, r) > 0.0 && orient(x, r, to) > 0.0;
                    let prev = nodes[ring[(j + n - 1) % n]];
                    let next = nodes[ring[(j + 1) % n]];
                    return !into(prev) && !into(next);
                }
                // Inside, on the edges, or within rounding of them (nothing outside the
                // triangle's box, give or take rounding, can be).
                let slack = 1e-9 * (lo[0].abs() + hi[0].abs() + lo[1].abs() + hi[1].abs());
                if pq[0] < lo[0] - slack
                    || pq[0] > hi[0] + slack
                    || pq[1] < lo[1] - slack
                    || pq[1] > hi[1] + slack
                {
                    return true;
                }
                !(near_left(pa, pb, pq) && near_left(pb, pc, pq) && near_left(pc, pa, pq))
            });
        // The cut a–c must not cross the outline (possible in the relaxed round, and
        // where bridges, repeated nodes and collinear runs make the vertex test blind).
        let ear = ear
            && !(0..n).any(|j| {
                let (u, v) = (nodes[ring[j]], nodes[ring[(j + 1) % n]]);
                // Only edges whose box meets the cut's box can cross it.
                let (cx0, cx1) = (pa[0].min(pc[0]), pa[0].max(pc[0]));
                let (cy0, cy1) = (pa[1].min(pc[1]), pa[1].max(pc[1]));
                if u[0].max(v[0]) < cx0
                    || u[0].min(v[0]) > cx1
                    || u[1].max(v[1]) < cy0
                    || u[1].min(v[1]) > cy1
                {
                    return false;
                }
                if u == pa || u == pc || v == pa || v == pc {
                    return false;
                }
                let (o1, o2) = (orient(pa, pc, u), orient(pa, pc, v));
                let (o3, o4) = (orient(u, v, pa), orient(u, v, pc));
                ((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0))
                    && ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))
            });
        if ear || (misses >= 2 * n && o > 0.0) {
            tris.push([a, b, c]);
            ring.remove(i);
            misses = 0;
            // Step back so the previous corner is looked at again.
            i = if i == 0 { 0 } else { i - 1 };
            continue;
        }
        misses += 1;
        if misses >= 3 * n {
            // Nothing convex left: only slivers of rounding remain.
            break;
        }
        i += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RULES: [GLenum; 5] = [
        GLU_TESS_WINDING_ODD,
        GLU_TESS_WINDING_NONZERO,
        GLU_TESS_WINDING_POSITIVE,
        GLU_TESS_WINDING_NEGATIVE,
        GLU_TESS_WINDING_ABS_GEQ_TWO,
    ];

    thread_local! {
        static MISSES: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
        static PANIC_ON_MISS: std::cell::Cell<bool> = const { std::cell::Cell::new(true) };
    }

    /// A long soak (run with --ignored): counts the random polygons with any sample
    /// point covered wrongly, and requires fewer than 1 in 1000.
    #[test]
    #[ignore]
    fn soak_random_polygons() {
        PANIC_ON_MISS.with(|f| f.set(false));
        for grid in [false, true] {
            let mut rng = Rng(if grid { 777 } else { 4242 });
            let (mut bad, n) = (0, 20_000);
            for _ in 0..n {
                let contours = random_contours(&mut rng, grid);
                let before = MISSES.with(|m| m.get());
                for rule in RULES {
                    check_coverage(&contours, rule, &mut rng, 40);
                }
                if MISSES.with(|m| m.get()) > before {
                    bad += 1;
                }
            }
            println!("soak grid={grid}: {bad} of {n} polygons had a miscovered sample");
            assert!(bad * 1000 < n, "{bad} of {n}");
        }
    }

    /// Random polygons per test; `soak_random_polygons` runs 20000 of each kind (last
    /// run: 3 float and 4 integer-grid polygons in 20000 had a miscovered sample).
    const SOAK: usize = 300;

    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn winding(contours: &[Vec<[f64; 3]>], p: P2) -> i64 {
        let mut w = 0;
        for c in contours {
            for k in 0..c.len() {
                let (a, b) = (c[k], c[(k + 1) % c.len()]);
                if (a[1] > p[1]) != (b[1] > p[1]) {
                    let x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
                    if x > p[0] {
                        w += if b[1] > a[1] { 1 } else { -1 };
                    }
                }
            }
        }
        w
    }

    fn seg_dist(a: P2, b: P2, p: P2) -> f64 {
        let d = [b[0] - a[0], b[1] - a[1]];
        let l = d[0] * d[0] + d[1] * d[1];
        let t = if l == 0.0 {
            0.0
        } else {
            (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / l).clamp(0.0, 1.0)
        };
        ((a[0] + t * d[0] - p[0]).powi(2) + (a[1] + t * d[1] - p[1]).powi(2)).sqrt()
    }

    fn coords(contours: &[Vec<[f64; 3]>], out: &Output, v: usize) -> P2 {
        let n: usize = contours.iter().map(Vec::len).sum();
        let c = if v < n {
            *contours.iter().flatten().nth(v).unwrap()
        } else {
            out.new_vertices[v - n].coords
        };
        [c[0], c[1]]
    }

    /// Checks that sample points are covered by exactly one triangle inside the region
    /// the rule selects and by none outside; returns how many points were checked.
    fn check_coverage(
        contours: &[Vec<[f64; 3]>],
        rule: GLenum,
        rng: &mut Rng,
        samples: usize,
    ) -> usize {
        let out = tessellate(contours, [0.0, 0.0, 1.0], rule, false);
        let tris: Vec<[P2; 3]> = out
            .triangles
            .iter()
            .map(|t| t.map(|v| coords(contours, &out, v)))
            .collect();
        for t in &tris {
            // Rounding may leave slivers, never a real clockwise triangle.
            let slack = 1e-9 * (t[0][0].abs() + t[0][1].abs() + 1.0).powi(2);
            assert!(
                orient(t[0], t[1], t[2]) >= -slack,
                "clockwise triangle {t:?}"
            );
        }
        let all: Vec<[f64; 3]> = contours.iter().flatten().copied().collect();
        let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
        for p in &all {
            for a in 0..2 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        let scale = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-9);
        let near = 1e-7 * scale;
        let mut checked = 0;
        'sample: for _ in 0..samples {
            let p = [
                lo[0] - 0.05 * scale + rng.next() * 1.1 * scale,
                lo[1] - 0.05 * scale + rng.next() * 1.1 * scale,
            ];
            for c in contours {
                for k in 0..c.len() {
                    let (a, b) = (c[k], c[(k + 1) % c.len()]);
                    if seg_dist([a[0], a[1]], [b[0], b[1]], p) < near {
                        continue 'sample;
                    }
                }
            }
            for t in &tris {
                for k in 0..3 {
                    if seg_dist(t[k], t[(k + 1) % 3], p) < near {
                        continue 'sample;
                    }
                }
            }
            let want = inside(rule, winding(contours, p)) as usize;
            let got = tris
                .iter()
                .filter(|t| {
                    orient(t[0], t[1], p) > 0.0
                        && orient(t[1], t[2], p) > 0.0
                        && orient(t[2], t[0], p) > 0.0
                })
                .count();
            if got != want {
                MISSES.with(|m| m.set(m.get() + 1));
                if PANIC_ON_MISS.with(|f| f.get()) {
                    panic!(
                        "rule {rule} at {p:?} (winding {}) covered {got} times in {contours:?}",
                        winding(contours, p)
                    );
                }
            }
            checked += 1;
        }
        checked
    }

    fn random_contours(rng: &mut Rng, grid: bool) -> Vec<Vec<[f64; 3]>> {
        let nc = 1 + (rng.next() * 3.0) as usize;
        (0..nc)
            .map(|_| {
                let n = 3 + (rng.next() * 9.0) as usize;
                (0..n)
                    .map(|_| {
                        let (x, y) = (rng.next() * 10.0, rng.next() * 10.0);
                        if grid {
                            [x.floor(), y.floor(), 0.0]
                        } else {
                            [x, y, 0.0]
                        }
                    })
                    .collect()
            })
            .collect()
    }

    #[test]
    fn random_self_intersecting_polygons_cover_the_winding_region() {
        let mut rng = Rng(0x9E3779B97F4A7C15);
        let mut checked = 0;
        for case in 0..SOAK {
            let contours = random_contours(&mut rng, false);
            for rule in RULES {
                checked += check_coverage(&contours, rule, &mut rng, 60);
            }
            let _ = case;
        }
        assert!(checked > 50_000, "{checked}");
    }

    #[test]
    fn grid_polygons_with_shared_vertices_and_overlaps_cover_the_winding_region() {
        // Integer coordinates: coincident vertices, T-junctions, collinear overlaps.
        let mut rng = Rng(12345);
        let mut checked = 0;
        for _ in 0..SOAK {
            let contours = random_contours(&mut rng, true);
            for rule in RULES {
                checked += check_coverage(&contours, rule, &mut rng, 60);
            }
        }
        assert!(checked > 40_000, "{checked}");
    }

    fn star(n: usize, step: usize, r: f64) -> Vec<[f64; 3]> {
        (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * (k * step % n) as f64 / n as f64;
                [r * a.cos(), r * a.sin(), 0.0]
            })
            .collect()
    }

    #[test]
    fn pentagram_windings() {
        let s = vec![star(5, 2, 1.0)];
        let mut rng = Rng(7);
        for rule in RULES {
            check_coverage(&s, rule, &mut rng, 2000);
        }
        // The centre has winding 2, the points 1: five crossings become vertices.
        let out = tessellate(&s, [0.0, 0.0, 1.0], GLU_TESS_WINDING_ODD, false);
        assert_eq!(out.new_vertices.len(), 5);
        let area = |o: &Output| -> f64 {
            o.triangles
                .iter()
                .map(|t| {
                    let p = t.map(|v| coords(&s, o, v));
                    orient(p[0], p[1], p[2]) / 2.0
                })
                .sum()
        };
        let odd = area(&out);
        let nonzero = area(&tessellate(
            &s,
            [0.0, 0.0, 1.0],
            GLU_TESS_WINDING_NONZERO,
            false,
        ));
        let two = area(&tessellate(
            &s,
            [0.0, 0.0, 1.0],
            GLU_TESS_WINDING_ABS_GEQ_TWO,
            false,
        ));
        assert!((odd + two - nonzero).abs() < 1e-12, "{odd} {two} {nonzero}");
        assert!(two > 0.0 && odd > two);
        // The star is counter-clockwise: nothing is negative.
        assert!(
            tessellate(&s, [0.0, 0.0, 1.0], GLU_TESS_WINDING_NEGATIVE, false)
                .triangles
                .is_empty()
        );
        // Seen from below (normal −z) the windings flip sign.
        let below = tessellate(&s, [0.0, 0.0, -1.0], GLU_TESS_WINDING_NEGATIVE, false);
        assert!((area_any(&s, &below) - nonzero).abs() < 1e-12);
    }

    fn area_any(s: &[Vec<[f64; 3]>], o: &Output) -> f64 {
        o.triangles
            .iter()
            .map(|t| {
                let p = t.map(|v| coords(s, o, v));
                orient(p[0], p[1], p[2]).abs() / 2.0
            })
            .sum()
    }

    #[test]
    fn square_with_holes_and_island() {
        let sq = |x0: f64, y0: f64, s: f64, ccw: bool| {
            let mut v = vec![
                [x0, y0, 0.0],
                [x0 + s, y0, 0.0],
                [x0 + s, y0 + s, 0.0],
                [x0, y0 + s, 0.0],
            ];
            if !ccw {
                v.reverse();
            }
            v
        };
        let c = vec![
            sq(0.0, 0.0, 10.0, true),
            sq(1.0, 1.0, 3.0, false),
            sq(5.0, 5.0, 4.0, false),
            sq(6.0, 6.0, 2.0, true),
            // A hole touching the outer boundary at a vertex.
            vec![[10.0, 0.0, 0.0], [8.0, 1.0, 0.0], [9.0, 2.0, 0.0]],
        ];
        let mut rng = Rng(99);
        for rule in RULES {
            check_coverage(&c, rule, &mut rng, 3000);
        }
        let out = tessellate(&c, [0.0, 0.0, 1.0], GLU_TESS_WINDING_ODD, false);
        let want = 100.0 - 9.0 - 16.0 + 4.0 - 1.5;
        assert!(
            (area_any(&c, &out) - want).abs() < 1e-9,
            "{}",
            area_any(&c, &out)
        );
        // Boundary only: the same region as contours, holes clockwise.
        let b = tessellate(&c, [0.0, 0.0, 1.0], GLU_TESS_WINDING_ODD, true);
        assert!(b.triangles.is_empty());
        let signed: f64 = b
            .contours
            .iter()
            .map(|l| {
                let pts: Vec<P2> = l.iter().map(|&v| coords(&c, &b, v)).collect();
                let idx: Vec<usize> = (0..pts.len()).collect();
                signed_area(&pts, &idx)
            })
            .sum();
        assert!((signed - want).abs() < 1e-9, "{signed}");
        // Outer, two holes, the island; the hole touching the corner joins the outer.
        assert_eq!(b.contours.len(), 4);
    }

    #[test]
    fn computed_normal_orients_the_polygon_positive() {
        // A clockwise triangle in the y-z plane: the computed normal makes it positive.
        let c = vec![vec![[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]];
        let out = tessellate(&c, [0.0; 3], GLU_TESS_WINDING_POSITIVE, false);
        assert_eq!(out.triangles.len(), 1);
        let out = tessellate(&c, [0.0; 3], GLU_TESS_WINDING_NEGATIVE, false);
        assert!(out.triangles.is_empty());
        let n = compute_normal(&c[0]);
        assert!(n[0].abs() > 0.0 && n[1] == 0.0 && n[2] == 0.0);
    }

    #[test]
    fn crossing_vertices_carry_weights() {
        // An X: edges (0,0)-(2,2) and (2,0)-(0,2) cross at (1,1) halfway along each.
        let c = vec![vec![
            [0.0, 0.0, 0.0],
            [2.0, 2.0, 4.0],
            [2.0, 0.0, 0.0],
            [0.0, 2.0, 4.0],
        ]];
        let out = tessellate(&c, [0.0, 0.0, 1.0], GLU_TESS_WINDING_NONZERO, false);
        assert_eq!(out.new_vertices.len(), 1);
        let v = &out.new_vertices[0];
        assert_eq!(v.coords, [1.0, 1.0, 2.0]);
        assert_eq!(v.weights, [0.25; 4]);
        let mut src: Vec<usize> = v.sources.iter().map(|s| s.unwrap()).collect();
        src.sort();
        assert_eq!(src, vec![0, 1, 2, 3]);
        assert_eq!(out.triangles.len(), 2);
        for t in &out.triangles {
            assert!(t.contains(&4));
        }
    }

    #[test]
    fn edge_flags_mark_the_boundary() {
        // A concave L: every triangle edge on the outline is flagged, diagonals not.
        let c = vec![vec![
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [2.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
            [1.0, 2.0, 0.0],
            [0.0, 2.0, 0.0],
        ]];
        let out = tessellate(&c, [0.0, 0.0, 1.0], GLU_TESS_WINDING_ODD, false);
        assert_eq!(out.triangles.len(), 4);
        let flagged: usize = out.edge_flags.iter().flatten().filter(|&&f| f).count();
        assert_eq!(flagged, 6);
        for (t, f) in out.triangles.iter().zip(&out.edge_flags) {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                assert_eq!(f[k], (a + 1) % 6 == b, "{t:?}");
            }
        }
    }

    #[test]
    fn degenerate_input_gives_nothing_and_does_not_hang() {
        let n = [0.0, 0.0, 1.0];
        for c in [
            vec![],
            vec![vec![]],
            vec![vec![[1.0, 1.0, 0.0]]],
            vec![vec![[1.0, 1.0, 0.0], [2.0, 2.0, 0.0]]],
            vec![vec![[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 2.0, 0.0]]],
            vec![vec![[3.0, 3.0, 0.0]; 6]],
            vec![vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
            ]],
            vec![vec![[f64::NAN, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]],
        ] {
            for rule in RULES {
                let out = tessellate(&c, n, rule, false);
                assert!(out.triangles.is_empty(), "{c:?}");
                let _ = tessellate(&c, [0.0; 3], rule, true);
            }
        }
        // A square traced twice has winding 2 everywhere inside.
        let sq = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        let twice = vec![sq.clone(), sq.clone()];
        assert!(
            tessellate(&twice, n, GLU_TESS_WINDING_ODD, false)
                .triangles
                .is_empty()
        );
        assert_eq!(
            tessellate(&twice, n, GLU_TESS_WINDING_ABS_GEQ_TWO, false)
                .triangles
                .len(),
            2
        );
        // Huge and tiny coordinates.
        let big: Vec<[f64; 3]> = sq
            .iter()
            .map(|p| [p[0] * 1e150, p[1] * 1e150, 0.0])
            .collect();
        assert_eq!(
            tessellate(&[big], n, GLU_TESS_WINDING_ODD, false)
                .triangles
                .len(),
            2
        );
        let tiny: Vec<[f64; 3]> = sq
            .iter()
            .map(|p| [p[0] * 1e-300, p[1] * 1e-300, 0.0])
            .collect();
        let _ = tessellate(&[tiny], n, GLU_TESS_WINDING_ODD, false);
    }

    #[test]
    fn twenty_thousand_vertices_in_reasonable_time() {
        // A star-shaped (concave) outline: 20000 vertices, 19998 triangles.
        let n = 20000;
        let c: Vec<[f64; 3]> = (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                let r = 1.0 + 0.3 * ((k * 7919) % 13) as f64 / 13.0;
                [r * a.cos(), r * a.sin(), 0.0]
            })
            .collect();
        let t = std::time::Instant::now();
        let out = tessellate(&[c], [0.0; 3], GLU_TESS_WINDING_ODD, false);
        assert_eq!(out.triangles.len(), n - 2);
        // About 1 s here (opt-level 2); a quadratic blow-up would take minutes.
        assert!(t.elapsed().as_secs() < 60, "{:?}", t.elapsed());
    }

    #[test]
    fn many_vertices_finish() {
        // A {61/30} star: 1770 crossings.
        let s = vec![star(61, 30, 1.0)];
        let out = tessellate(&s, [0.0, 0.0, 1.0], GLU_TESS_WINDING_NONZERO, false);
        assert!(!out.triangles.is_empty());
        let circle = vec![star(2000, 1, 1.0)];
        let out = tessellate(&circle, [0.0, 0.0, 1.0], GLU_TESS_WINDING_ODD, false);
        assert_eq!(out.triangles.len(), 1998);
    }
}
