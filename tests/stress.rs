//! Stress and extremes through the C entry points (issue 7, parts 1, 2 and 6):
//! watertight meshes, clipping and precision extremes, and requests too large to
//! allocate. Every context draws into a colour buffer with canary bytes on both
//! sides, checked after each step: no out-of-range write.
//!
//! Random inputs come from a seeded xorshift, so a failure replays. The default run
//! takes seconds; `SOFTGL_STRESS_SCALE=10` runs ten times as many meshes and inputs.
//! Run with `--nocapture` to see the figures (meshes, pixels checked).
//!
//! Where the spec defines the result, examples/stress_extremes.c compares it with Mesa
//! through the c_tests harness (depth ranges reversed and degenerate, a 1 × 1 and the
//! largest viewport, the whole guard band, w = −1 and w = 1e-6, texture coordinates
//! near 1e4). What the spec leaves undefined, and softgl does:
//! - NaN or ±Inf in a position (or a matrix that makes one): the clipper counts a NaN
//!   plane distance as outside, and the rasterizer refuses non-finite window
//!   coordinates, so such primitives draw nothing or only their finite part.
//! - NaN or Inf in a colour, normal, fog or texture coordinate, light or fog
//!   parameter: the fragments' colours are unspecified. Checked: no crash, no hang, no
//!   internal error (a caught panic would record OUT_OF_MEMORY), no stray write.
//! - Vertices ~1e30 and beyond (≳ 2^24 windows away): where the clipped edges cross
//!   the window is decided by f32 rounding in the clipper, as in Mesa's; only "no
//!   crash, no stray write" is checked there.
//! - w = 0 exactly: no point with w = 0 is inside the clip volume but the origin;
//!   such vertices are clipped (a polygon keeps its part with w > 0).

use softgl::ffi::arrays::*;
use softgl::ffi::buffers::*;
use softgl::ffi::immediate::*;
use softgl::ffi::lighting::*;
use softgl::ffi::lists::*;
use softgl::ffi::pixels::*;
use softgl::ffi::primitive::*;
use softgl::ffi::select::*;
use softgl::ffi::texture::*;
use softgl::ffi::*;
use softgl::gl::*;
use softgl::osmesa::*;

mod common;
use common::ctx::{float, integer};

/// How many times the default amount of work to do (`SOFTGL_STRESS_SCALE`).
fn scale() -> usize {
    std::env::var("SOFTGL_STRESS_SCALE")
        .ok()
        .and_then(|v| v.parse().ok())
        .filter(|&n| n > 0)
        .unwrap_or(1)
}

/// xorshift64*: a tiny deterministic generator.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len())]
    }
}

const CANARY: u8 = 0xA5;
const GUARD: usize = 4096;

/// An OSMesa context drawing into a colour buffer with `GUARD` canary bytes either side.
struct Guarded {
    ctx: OSMesaContext,
    mem: Vec<u8>,
    w: i32,
    h: i32,
}

impl Guarded {
    fn new(w: i32, h: i32) -> Guarded {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, std::ptr::null_mut());
        assert!(!ctx.is_null());
        let mem = vec![CANARY; w as usize * h as usize * 4 + 2 * GUARD];
        let mut g = Guarded { ctx, mem, w, h };
        g.make_current();
        g
    }
    fn make_current(&mut self) {
        let p = self.mem[GUARD..].as_mut_ptr();
        assert_eq!(
            OSMesaMakeCurrent(self.ctx, p.cast(), GL_UNSIGNED_BYTE, self.w, self.h),
            1
        );
    }
    /// Panics when anything wrote outside the colour buffer.
    fn check_canaries(&self, what: &str) {
        glFinish();
        let n = self.mem.len();
        let bad = self.mem[..GUARD]
            .iter()
            .chain(&self.mem[n - GUARD..])
            .filter(|&&b| b != CANARY)
            .count();
        assert_eq!(bad, 0, "{what}: {bad} canary bytes overwritten");
    }
    fn color(&self) -> &[u8] {
        glFinish();
        let n = self.mem.len();
        &self.mem[GUARD..n - GUARD]
    }
    fn stencil(&self) -> Vec<u8> {
        let mut s = vec![0u8; (self.w * self.h) as usize];
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        unsafe {
            glReadPixels(
                0,
                0,
                self.w,
                self.h,
                GL_STENCIL_INDEX,
                GL_UNSIGNED_BYTE,
                s.as_mut_ptr().cast(),
            )
        };
        s
    }
    fn depth(&self) -> Vec<f32> {
        let mut d = vec![0f32; (self.w * self.h) as usize];
        unsafe {
            glReadPixels(
                0,
                0,
                self.w,
                self.h,
                GL_DEPTH_COMPONENT,
                GL_FLOAT,
                d.as_mut_ptr().cast(),
            )
        };
        d
    }
    /// The context still draws: a cleared buffer takes a white quad over its centre.
    fn assert_usable(&mut self, what: &str) {
        self.make_current();
        while glGetError() != GL_NO_ERROR {}
        reset_state(self.w, self.h);
        glClearColor(0.0, 0.0, 0.0, 0.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glColor4f(1.0, 1.0, 1.0, 1.0);
        glRectf(1.0, 1.0, (self.w - 1) as f32, (self.h - 1) as f32);
        assert_eq!(glGetError(), GL_NO_ERROR, "{what}: error after recovery");
        let (w, h) = (self.w as usize, self.h as usize);
        let c = self.color();
        let centre = ((h / 2) * w + w / 2) * 4;
        assert_eq!(&c[centre..centre + 4], &[255; 4], "{what}: no longer draws");
        assert_eq!(&c[..4], &[0; 4], "{what}: drew outside the quad");
        self.check_canaries(what);
    }
}

impl Drop for Guarded {
    fn drop(&mut self) {
        OSMesaDestroyContext(self.ctx);
    }
}

/// Identity-like state: window coordinates = object coordinates, nothing enabled.
fn reset_state(w: i32, h: i32) {
    glViewport(0, 0, w, h);
    glDepthRange(0.0, 1.0);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for cap in [
        GL_BLEND,
        GL_STENCIL_TEST,
        GL_DEPTH_TEST,
        GL_TEXTURE_2D,
        GL_LIGHTING,
        GL_FOG,
        GL_CULL_FACE,
        GL_SCISSOR_TEST,
        GL_CLIP_PLANE0,
        GL_NORMALIZE,
    ] {
        glDisable(cap);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0);
    glLineWidth(1.0);
    glPixelZoom(1.0, 1.0);
}

// ---------------------------------------------------------------------------------
// Part 1: watertightness
// ---------------------------------------------------------------------------------

/// A mesh of triangles sharing vertices, and the convex region (counter-clockwise)
/// the triangles tile exactly.
struct Mesh {
    kind: &'static str,
    verts: Vec<[f32; 2]>,
    /// How the mesh is sent: index triples (glDrawElements), or strips or a fan of
    /// vertex indices (glBegin).
    draw: Draw,
    region: Vec<[f64; 2]>,
}

enum Draw {
    Elements(Vec<u32>),
    Strips(Vec<Vec<u32>>),
    Fan(Vec<u32>),
}

/// A coordinate as a caller might pass it: unsnapped, on the 1/256 grid, or on a pixel
/// centre or corner (where the fill rule's ties are decided).
fn position(rng: &mut Rng, v: f64) -> f64 {
    match rng.below(4) {
        0 => (v * 2.0).round() / 2.0,
        1 => (v * 256.0).round() / 256.0,
        _ => v,
    }
}

/// A grid of nx × ny cells over [x0, x1] × [y0, y1], interior vertices jittered by up
/// to 0.15 of a cell, and rounded by `position` only where that moves them by under
/// 0.05 of a cell (cells stay convex, after snapping too); boundary vertices stay on
/// the sides.
fn grid(rng: &mut Rng, rect: [f64; 4], nx: usize, ny: usize, strips: bool) -> Mesh {
    let [x0, y0, x1, y1] = rect;
    let (cw, ch) = ((x1 - x0) / nx as f64, (y1 - y0) / ny as f64);
    let mut verts = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            let (mut x, mut y) = (x0 + i as f64 * cw, y0 + j as f64 * ch);
            let jitter = |rng: &mut Rng, v: f64, cell: f64| {
                let v = v + rng.range(-0.15, 0.15) * cell;
                let r = position(rng, v);
                if (r - v).abs() < 0.05 * cell { r } else { v }
            };
            if i > 0 && i < nx {
                x = jitter(rng, x, cw);
            }
            if j > 0 && j < ny {
                y = jitter(rng, y, ch);
            }
            if i == nx {
                x = x1;
            }
            if j == ny {
                y = y1;
            }
            verts.push([x as f32, y as f32]);
        }
    }
    let at = |i: usize, j: usize| (j * (nx + 1) + i) as u32;
    let draw = if strips {
        Draw::Strips(
            (0..ny)
                .map(|j| {
                    (0..=nx)
                        .flat_map(|i| [at(i, j + 1), at(i, j)])
                        .collect::<Vec<_>>()
                })
                .collect(),
        )
    } else {
        let mut idx = Vec::new();
        for j in 0..ny {
            for i in 0..nx {
                let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
                if rng.below(2) == 0 {
                    idx.extend([a, b, c, a, c, d]);
                } else {
                    idx.extend([a, b, d, b, c, d]);
                }
            }
        }
        Draw::Elements(idx)
    };
    // The corners as the GL gets them (f32).
    let r = |v: f64| v as f32 as f64;
    Mesh {
        kind: if strips { "grid strips" } else { "grid" },
        verts,
        draw,
        region: vec![
            [r(x0), r(y0)],
            [r(x1), r(y0)],
            [r(x1), r(y1)],
            [r(x0), r(y1)],
        ],
    }
}

/// A triangle fan from a centre to n points of an ellipse around it, some of them very
/// close together (slivers).
fn fan(rng: &mut Rng, c: [f64; 2], radius: [f64; 2], n: usize) -> Mesh {
    // Angular steps, some tiny; none of π or more, so the centre stays inside.
    let tau = std::f64::consts::TAU;
    let mut steps: Vec<f64> = Vec::new();
    for _ in 0..1000 {
        steps = (0..n)
            .map(|_| match rng.below(4) {
                0 => rng.range(1e-6, 1e-3),
                _ => rng.range(0.2, 1.0),
            })
            .collect();
        let total: f64 = steps.iter().sum();
        if steps
            .iter()
            .all(|s| s / total * tau < 0.9 * std::f64::consts::PI)
        {
            break;
        }
        steps = vec![1.0; n];
    }
    let total: f64 = steps.iter().sum();
    let mut a = rng.range(0.0, tau);
    let mut ring = Vec::new();
    for s in &steps {
        let px = position(rng, c[0] + radius[0] * a.cos()) as f32;
        let py = position(rng, c[1] + radius[1] * a.sin()) as f32;
        ring.push([px as f64, py as f64]);
        a += s * tau / total;
    }
    // Rounding may dent the ring where points are nearly collinear: the fan goes round
    // the hull's vertices (counter-clockwise, the centre strictly inside), so the
    // triangles tile the hull exactly.
    let region = convex_ccw(ring);
    let mut verts = vec![[c[0] as f32, c[1] as f32]];
    verts.extend(region.iter().map(|p| [p[0] as f32, p[1] as f32]));
    let mut order: Vec<u32> = (0..verts.len() as u32).collect();
    order.push(1);
    Mesh {
        kind: "fan",
        verts,
        draw: Draw::Fan(order),
        region,
    }
}

/// The polygon's vertices with the ones that make it non-convex (rounding of nearly
/// collinear neighbours) left out: the hull, counter-clockwise.
fn convex_ccw(mut p: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    p.sort_by(|a, b| a.partial_cmp(b).unwrap());
    p.dedup();
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let pts: Vec<[f64; 2]> = if pass == 0 {
            p.clone()
        } else {
            p.iter().rev().copied().collect()
        };
        for q in pts {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

/// Where a pixel centre lies against a convex counter-clockwise region: inside by more
/// than `eps`, outside by more than `eps`, or too close to the boundary to say.
#[derive(PartialEq, Clone, Copy, Debug)]
enum Side {
    In,
    Out,
    Edge,
}

fn side(region: &[[f64; 2]], p: [f64; 2], eps: f64) -> Side {
    let mut inside = true;
    for i in 0..region.len() {
        let (a, b) = (region[i], region[(i + 1) % region.len()]);
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let len = ex.hypot(ey);
        if len == 0.0 {
            continue;
        }
        let d = (ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / len;
        if d < -eps {
            return Side::Out;
        }
        if d <= eps {
            inside = false;
        }
    }
    if inside { Side::In } else { Side::Edge }
}

fn send(mesh: &Mesh) {
    match &mesh.draw {
        Draw::Elements(idx) => {
            glEnableClientState(GL_VERTEX_ARRAY);
            glVertexPointer(2, GL_FLOAT, 0, mesh.verts.as_ptr().cast());
            glDrawElements(
                GL_TRIANGLES,
                idx.len() as i32,
                GL_UNSIGNED_INT,
                idx.as_ptr().cast(),
            );
            glDisableClientState(GL_VERTEX_ARRAY);
        }
        Draw::Strips(strips) => {
            for s in strips {
                glBegin(GL_TRIANGLE_STRIP);
                for &i in s {
                    let [x, y] = mesh.verts[i as usize];
                    glVertex2f(x, y);
                }
                glEnd();
            }
        }
        Draw::Fan(order) => {
            glBegin(GL_TRIANGLE_FAN);
            for &i in order {
                let [x, y] = mesh.verts[i as usize];
                glVertex2f(x, y);
            }
            glEnd();
        }
    }
}

/// A random mesh of one of the kinds the issue lists, over a w × h window.
fn random_mesh(rng: &mut Rng, w: f64, h: f64) -> Mesh {
    // The guard band keeps window coordinates within ±2^21 for this viewport.
    let edge_of_range = (1u32 << 21) as f64 * 0.999;
    match rng.below(8) {
        // Ordinary grids, some cells slivers (aspect up to 1:100).
        0 | 1 => {
            let x0 = rng.range(-0.3 * w, 0.7 * w);
            let y0 = rng.range(-0.3 * h, 0.7 * h);
            let rect = [x0, y0, x0 + rng.range(2.0, w), y0 + rng.range(2.0, h)];
            let many = rng.below(3) == 0;
            let nx = 1 + rng.below(if many { 100 } else { 12 });
            let ny = 1 + rng.below(12);
            let strips = rng.below(2) == 0;
            grid(rng, rect, nx, ny, strips)
        }
        // Tiny triangles: cells of a tenth of a pixel and less.
        2 => {
            let x0 = rng.range(0.0, w - 8.0);
            let y0 = rng.range(0.0, h - 8.0);
            let n = 8 + rng.below(40);
            let s = rng.range(0.05, 0.15) * n as f64;
            let strips = rng.below(2) == 0;
            grid(rng, [x0, y0, x0 + s, y0 + s], n, n, strips)
        }
        // Huge triangles: a grid over millions of pixels, or at the fixed-point range's edge.
        3 => {
            let e = if rng.below(2) == 0 {
                edge_of_range
            } else {
                rng.range(1e4, 4e6)
            };
            let rect = [-rng.range(0.1, 1.0) * e, -rng.range(0.1, 1.0) * e, e, e];
            let (nx, ny, strips) = (1 + rng.below(3), 1 + rng.below(3), rng.below(2) == 0);
            grid(rng, rect, nx, ny, strips)
        }
        // Fans: small, screen-sized, and reaching far beyond the window.
        4 | 5 => {
            let c = [rng.range(0.0, w), rng.range(0.0, h)];
            let r = match rng.below(3) {
                0 => rng.range(1.0, 20.0),
                1 => rng.range(20.0, w),
                _ => rng.range(w, edge_of_range),
            };
            let n = 3 + rng.below(60);
            let ry = r * rng.range(0.3, 1.0);
            fan(rng, c, [r, ry], n)
        }
        // A fan around a centre outside the window, over it.
        6 => {
            let c = [rng.range(-w, 2.0 * w), rng.range(-h, 2.0 * h)];
            let n = 3 + rng.below(30);
            let r = [rng.range(w, 3.0 * w), rng.range(h, 3.0 * h)];
            fan(rng, c, r, n)
        }
        // Long thin strips: a single row of slivers.
        _ => {
            let x0 = rng.range(-10.0, w);
            let y0 = rng.range(0.0, h);
            let rect = [
                x0,
                y0,
                x0 + rng.range(10.0, 2.0 * w),
                y0 + rng.range(0.3, 3.0),
            ];
            let nx = 1 + rng.below(200);
            grid(rng, rect, nx, 1, true)
        }
    }
}

#[test]
fn random_meshes_hit_every_pixel_exactly_once() {
    let (w, h) = (192, 160);
    let g = Guarded::new(w, h);
    reset_state(w, h);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_INCR, GL_INCR, GL_INCR);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClearStencil(0);
    let meshes = 150 * scale();
    let mut rng = Rng::new(7);
    let (mut checked, mut inside, mut triangles) = (0u64, 0u64, 0u64);
    let mut kinds = std::collections::BTreeMap::<&str, usize>::new();
    for m in 0..meshes {
        let mesh = random_mesh(&mut rng, w as f64, h as f64);
        *kinds.entry(mesh.kind).or_default() += 1;
        triangles += match &mesh.draw {
            Draw::Elements(i) => i.len() as u64 / 3,
            Draw::Strips(s) => s.iter().map(|s| s.len() as u64 - 2).sum(),
            Draw::Fan(f) => f.len() as u64 - 2,
        };
        glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        // Additive blending counts hits in red, stencil INCR counts them again.
        glColor4f(1.0 / 255.0, 0.0, 0.0, 0.0);
        send(&mesh);
        assert_eq!(glGetError(), GL_NO_ERROR);
        let stencil = g.stencil();
        let color = g.color();
        let far = mesh
            .verts
            .iter()
            .fold(0f64, |a, v| a.max(v[0].abs() as f64).max(v[1].abs() as f64));
        // Snapping moves a vertex by 1/512 pixel; f32 ortho transform error grows with
        // the coordinates.
        let eps = 1.0 / 256.0 + far * 2e-7;
        for y in 0..h {
            for x in 0..w {
                let i = (y * w + x) as usize;
                let (s, r) = (stencil[i], color[4 * i]);
                assert_eq!(s, r, "mesh {m}: stencil and blend disagree at ({x}, {y})");
                let p = [x as f64 + 0.5, y as f64 + 0.5];
                let want = side(&mesh.region, p, eps);
                let ok = match want {
                    Side::In => s == 1,
                    Side::Out => s == 0,
                    Side::Edge => s <= 1,
                };
                assert!(
                    ok,
                    "mesh {m} ({}): pixel ({x}, {y}) hit {s} times, centre {want:?} \
                     (region {:?})",
                    mesh.kind, mesh.region
                );
                checked += 1;
                inside += (want == Side::In) as u64;
            }
        }
        g.check_canaries("mesh");
    }
    println!(
        "watertight: {meshes} meshes ({kinds:?}), {triangles} triangles, {checked} pixels \
         checked ({inside} inside a mesh, each hit exactly once)"
    );
}

// ---------------------------------------------------------------------------------
// Part 2: clipping and precision extremes
// ---------------------------------------------------------------------------------

/// A 16 × 16 texture whose texel (i, j) is (17 i, 17 j, 0, 255): the colour names it.
fn index_texture(wrap: GLenum) -> u32 {
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    let texels: Vec<u8> = (0..16 * 16)
        .flat_map(|k| [17 * (k % 16) as u8, 17 * (k / 16) as u8, 0, 255])
        .collect();
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            16,
            16,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            texels.as_ptr().cast(),
        )
    };
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap as i32);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap as i32);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as i32);
    t
}

/// The texel coordinate u ∈ [0, 16) that a wrapped coordinate s selects, in f64.
fn wrapped_texel(wrap: GLenum, s: f64) -> f64 {
    let f = s - s.floor();
    let m = if wrap == GL_MIRRORED_REPEAT && (s.floor() as i64) & 1 != 0 {
        1.0 - f
    } else {
        f
    };
    m * 16.0
}

/// How far (in texels) texel index `got` is from the texel coordinate `u`: 0 when u
/// lies in it, else the distance to its nearer side (along a wrapping axis).
fn texel_error(got: i64, u: f64) -> f64 {
    let want = u.floor() as i64;
    if got.rem_euclid(16) == want.rem_euclid(16) {
        return 0.0;
    }
    let lo = got as f64;
    // The distance on the circle of 16 texels from u to [lo, lo + 1].
    let d = |a: f64| ((a - u).rem_euclid(16.0)).min((u - a).rem_euclid(16.0));
    d(lo).min(d(lo + 1.0))
}

#[test]
fn repeat_coordinates_far_from_zero_sample_within_a_sixteenth_texel() {
    let (w, h) = (128, 96);
    let g = Guarded::new(w, h);
    reset_state(w, h);
    glEnable(GL_TEXTURE_2D);
    let mut rng = Rng::new(11);
    let (mut pixels, mut quads) = (0u64, 0u64);
    let mut worst = 0f64;
    for wrap in [GL_REPEAT, GL_MIRRORED_REPEAT] {
        let t = index_texture(wrap);
        for base in [0.0, 1e3, 1e5, 1e6, 3e6, 1e7, 1.6e7, 1e8] {
            for _ in 0..4 * scale() {
                // s and t run over a few periods from near ±base (f32 as the GL gets them).
                let sign = if rng.below(2) == 0 { 1.0 } else { -1.0 };
                let s0 = (sign * base + rng.range(-2.0, 2.0)) as f32;
                let s1 = (s0 as f64 + rng.range(0.5, 3.0)) as f32;
                let t0 = (base + rng.range(-2.0, 2.0)) as f32;
                let t1 = (t0 as f64 + rng.range(0.5, 3.0)) as f32;
                glClear(GL_COLOR_BUFFER_BIT);
                glBegin(GL_QUADS);
                glTexCoord2f(s0, t0);
                glVertex2f(0.0, 0.0);
                glTexCoord2f(s1, t0);
                glVertex2f(w as f32, 0.0);
                glTexCoord2f(s1, t1);
                glVertex2f(w as f32, h as f32);
                glTexCoord2f(s0, t1);
                glVertex2f(0.0, h as f32);
                glEnd();
                assert_eq!(glGetError(), GL_NO_ERROR);
                let c = g.color();
                for y in 0..h {
                    for x in 0..w {
                        let o = 4 * (y * w + x) as usize;
                        let fx = (x as f64 + 0.5) / w as f64;
                        let fy = (y as f64 + 0.5) / h as f64;
                        let s = s0 as f64 + fx * (s1 as f64 - s0 as f64);
                        let t = t0 as f64 + fy * (t1 as f64 - t0 as f64);
                        let es = texel_error(c[o] as i64 / 17, wrapped_texel(wrap, s));
                        let et = texel_error(c[o + 1] as i64 / 17, wrapped_texel(wrap, t));
                        let e = es.max(et);
                        assert!(
                            e <= 1.0 / 16.0,
                            "wrap {wrap:#x}, s {s0}..{s1}, t {t0}..{t1}: pixel ({x}, {y}) \
                             samples {:?}, {e} texels from s = {s}, t = {t}",
                            &c[o..o + 2]
                        );
                        worst = worst.max(e);
                        pixels += 1;
                    }
                }
                quads += 1;
            }
        }
        unsafe { glDeleteTextures(1, &t) };
    }
    g.check_canaries("repeat");
    println!(
        "far texture coordinates: {quads} quads up to |s| = 1e8, {pixels} pixels against \
         an f64 reference, worst error {worst:.4} texel"
    );
}

/// Values the extremes test draws from: denormals to 1e30, signed zeros, NaN, Inf.
const EXTREMES: [f32; 22] = [
    0.0,
    -0.0,
    1e-45,
    -1e-40,
    1e-38,
    1e-30,
    1e-7,
    -1e-7,
    0.5,
    1.0,
    -1.0,
    3.0,
    100.0,
    -1e4,
    1e6,
    1e15,
    1e30,
    -1e30,
    f32::MAX,
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
];

fn value(rng: &mut Rng, ordinary: f32) -> f32 {
    if rng.below(3) == 0 {
        rng.pick(&EXTREMES)
    } else {
        ordinary
    }
}

/// Random state, matrices and vertices built from `EXTREMES`; each step must leave
/// the canaries intact and never report OUT_OF_MEMORY (the catch-all a caught panic
/// records). Returns the number of vertices sent.
fn extremes_step(rng: &mut Rng, g: &Guarded, feedback: &mut [f32], select: &mut [u32]) -> u64 {
    let (w, h) = (g.w, g.h);
    reset_state(w, h);
    // Viewport: 1 × 1, the window, the largest, clamped beyond it, or far away.
    match rng.below(6) {
        0 => glViewport(
            rng.below(w as usize) as i32,
            rng.below(h as usize) as i32,
            1,
            1,
        ),
        1 => glViewport(0, 0, 16384, 16384),
        2 => glViewport(-8000, -8000, i32::MAX, i32::MAX),
        3 => glViewport(i32::MAX - 10, i32::MIN + 10, 100, 100),
        _ => {}
    }
    match rng.below(4) {
        0 => glDepthRange(1.0, 0.0),
        1 => glDepthRange(0.5, 0.5),
        2 => glDepthRange(rng.unit(), rng.unit()),
        _ => {}
    }
    // Matrices: ortho with some entries extreme, or perspective, or NaN/Inf.
    if rng.below(3) == 0 {
        let mut m = [0f32; 16];
        for (i, e) in m.iter_mut().enumerate() {
            let ident = if i % 5 == 0 { 1.0 } else { 0.0 };
            *e = value(rng, ident);
        }
        glMatrixMode(if rng.below(2) == 0 {
            GL_MODELVIEW
        } else {
            GL_PROJECTION
        });
        unsafe { glLoadMatrixf(m.as_ptr()) };
        glMatrixMode(GL_MODELVIEW);
    }
    if rng.below(4) == 0 {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1.0, 1.0, -1.0, 1.0, 1e-6, 1e30);
        glMatrixMode(GL_MODELVIEW);
    }
    // Features that read the attributes.
    if rng.below(3) == 0 {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        let p = [
            value(rng, 1.0),
            value(rng, 1.0),
            value(rng, 1.0),
            value(rng, 0.0),
        ];
        unsafe { glLightfv(GL_LIGHT0, GL_POSITION, p.as_ptr()) };
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, rng.below(2) as i32);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, value(rng, 10.0));
    }
    if rng.below(3) == 0 {
        glEnable(GL_TEXTURE_2D);
        let wrap = rng.pick(&[GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap as i32);
        let filter = rng.pick(&[GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter as i32);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR as i32);
    }
    if rng.below(3) == 0 {
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, rng.pick(&[GL_LINEAR, GL_EXP, GL_EXP2]) as i32);
        glFogf(GL_FOG_DENSITY, value(rng, 0.5));
        glFogf(GL_FOG_START, value(rng, 0.0));
        glFogf(GL_FOG_END, value(rng, 1.0));
        glFogi(
            GL_FOG_COORDINATE_SOURCE,
            rng.pick(&[GL_FOG_COORDINATE, GL_FRAGMENT_DEPTH]) as i32,
        );
    }
    if rng.below(4) == 0 {
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(value(rng, 1.0), value(rng, 1.0));
    }
    if rng.below(4) == 0 {
        glEnable(GL_CLIP_PLANE0);
        let eq = [1.0, value(rng, 0.0) as f64, 0.0, value(rng, -5.0) as f64];
        unsafe { glClipPlane(GL_CLIP_PLANE0, eq.as_ptr()) };
    }
    if rng.below(4) == 0 {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    glShadeModel(if rng.below(3) == 0 {
        GL_FLAT
    } else {
        GL_SMOOTH
    });
    let mode = rng.pick(&[GL_FILL, GL_FILL, GL_LINE, GL_POINT]);
    glPolygonMode(GL_FRONT_AND_BACK, mode);
    let (ps, lw) = (1.0 + rng.below(4) as f32, 1.0 + rng.below(3) as f32);
    glPointSize(value(rng, ps));
    glLineWidth(value(rng, lw));
    if rng.below(6) == 0 {
        glEnable(GL_POINT_SMOOTH);
        glEnable(GL_LINE_SMOOTH);
        glEnable(GL_POLYGON_SMOOTH);
    } else {
        glDisable(GL_POINT_SMOOTH);
        glDisable(GL_LINE_SMOOTH);
        glDisable(GL_POLYGON_SMOOTH);
    }
    let render_mode = match rng.below(10) {
        0 => {
            glFeedbackBuffer(
                feedback.len() as i32,
                GL_4D_COLOR_TEXTURE,
                feedback.as_mut_ptr(),
            );
            glRenderMode(GL_FEEDBACK);
            GL_FEEDBACK
        }
        1 => {
            glSelectBuffer(select.len() as i32, select.as_mut_ptr());
            glRenderMode(GL_SELECT);
            glInitNames();
            glPushName(1);
            GL_SELECT
        }
        _ => GL_RENDER,
    };
    let prim = rng.pick(&[
        GL_POINTS,
        GL_LINES,
        GL_LINE_STRIP,
        GL_LINE_LOOP,
        GL_TRIANGLES,
        GL_TRIANGLE_STRIP,
        GL_TRIANGLE_FAN,
        GL_QUADS,
        GL_QUAD_STRIP,
        GL_POLYGON,
    ]);
    let n = 1 + rng.below(8);
    glBegin(prim);
    for _ in 0..n {
        glColor4f(
            value(rng, 1.0),
            value(rng, 0.5),
            value(rng, 0.2),
            value(rng, 1.0),
        );
        glSecondaryColor3f(value(rng, 0.1), value(rng, 0.1), value(rng, 0.1));
        glNormal3f(value(rng, 0.0), value(rng, 0.0), value(rng, 1.0));
        glFogCoordf(value(rng, 0.5));
        let st = [rng.range(-2.0, 2.0) as f32, rng.range(-2.0, 2.0) as f32];
        glTexCoord4f(
            value(rng, st[0]),
            value(rng, st[1]),
            value(rng, 0.0),
            value(rng, 1.0),
        );
        let x = rng.range(-0.5, 1.5) as f32 * w as f32;
        let y = rng.range(-0.5, 1.5) as f32 * h as f32;
        // w near 0 and negative, or the ordinary 1.
        let ww = match rng.below(5) {
            0 => rng.pick(&[0.0, -0.0, 1e-30, -1e-30, 1e-7, -1e-7, -1.0, -2.0]),
            1 => rng.pick(&EXTREMES),
            _ => 1.0,
        };
        glVertex4f(value(rng, x), value(rng, y), value(rng, 0.0), ww);
    }
    glEnd();
    // Pixel rectangles and bitmaps at extreme raster positions and zooms.
    if rng.below(4) == 0 {
        glRasterPos4f(
            value(rng, 10.0),
            value(rng, 10.0),
            value(rng, 0.0),
            value(rng, 1.0),
        );
        glPixelZoom(value(rng, 1.0), value(rng, 1.0));
        let px = [255u8; 16];
        unsafe {
            glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px.as_ptr().cast());
            glBitmap(
                8,
                2,
                0.0,
                0.0,
                value(rng, 1.0),
                value(rng, 1.0),
                px.as_ptr(),
            );
        }
        glPixelZoom(1.0, 1.0);
    }
    glRectf(
        value(rng, 1.0),
        value(rng, 1.0),
        value(rng, 5.0),
        value(rng, 5.0),
    );
    if render_mode != GL_RENDER {
        glRenderMode(GL_RENDER);
    }
    glDisable(GL_LIGHT0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glShadeModel(GL_SMOOTH);
    let mut errors = Vec::new();
    loop {
        let e = glGetError();
        if e == GL_NO_ERROR {
            break;
        }
        errors.push(e);
    }
    assert!(
        !errors.contains(&GL_OUT_OF_MEMORY),
        "a command failed inside softgl (OUT_OF_MEMORY is what a caught panic records): {errors:x?}"
    );
    g.check_canaries("extremes");
    n as u64
}

#[test]
fn clipping_and_precision_extremes_never_crash() {
    let (w, h) = (96, 64);
    let mut g = Guarded::new(w, h);
    let t = index_texture(GL_REPEAT);
    let mut feedback = vec![0f32; 4096];
    let mut select = vec![0u32; 256];
    let mut rng = Rng::new(3);
    let steps = 3000 * scale();
    let mut verts = 0;
    for _ in 0..steps {
        verts += extremes_step(&mut rng, &g, &mut feedback, &mut select);
    }
    unsafe { glDeleteTextures(1, &t) };
    g.assert_usable("after the extremes");
    println!("extremes: {steps} random draws, {verts} vertices, canaries intact, context usable");
}

/// Spec-defined results at the extremes: window z from reversed and degenerate depth
/// ranges (2.11.1), a 1 × 1 viewport confines a huge triangle to one pixel, w < 0
/// everywhere is clipped away entirely (2.12, the clip volume needs w > 0 for points
/// with -w ≤ x ≤ w), and a triangle spanning the whole guard band fills the window.
#[test]
fn spec_defined_extremes() {
    let (w, h) = (64, 48);
    let mut g = Guarded::new(w, h);
    let depth_at = |g: &Guarded, z_obj: f32, range: (f64, f64)| -> f32 {
        reset_state(w, h);
        glDepthRange(range.0, range.1);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glClear(GL_DEPTH_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glVertex3f(-1e6, -1e6, z_obj);
        glVertex3f(1e6, -1e6, z_obj);
        glVertex3f(0.0, 1e6, z_obj);
        glEnd();
        let d = g.depth();
        assert!(d.iter().all(|&v| v == d[0]), "depth not uniform");
        d[0]
    };
    // glOrtho(…, -1, 1): z_ndc = -z_obj; z_w = z_ndc (f - n)/2 + (n + f)/2.
    for (z, range) in [
        (-0.5, (1.0, 0.0)),
        (0.5, (1.0, 0.0)),
        (-0.5, (0.5, 0.5)),
        (0.9, (0.25, 0.75)),
        (0.0, (1.0, 1.0)),
        (0.0, (0.0, 0.0)),
    ] {
        let want = -z as f64 * (range.1 - range.0) / 2.0 + (range.0 + range.1) / 2.0;
        let got = depth_at(&g, z, range);
        assert!(
            (got as f64 - want).abs() <= 2.0 / (1 << 24) as f64,
            "z {z} depth range {range:?}: {got}, want {want}"
        );
    }
    assert_eq!(float(GL_DEPTH_RANGE), vec![0.0, 0.0]);

    // Reversed depth range with LESS: the far (z_obj = -0.9) quad wins.
    reset_state(w, h);
    glDepthRange(1.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1.0, 0.0, 0.0);
    glRectf(0.0, 0.0, w as f32, h as f32); // z 0: depth 0.5
    glColor3f(0.0, 1.0, 0.0);
    glBegin(GL_QUADS);
    for (x, y) in [
        (0.0, 0.0),
        (w as f32, 0.0),
        (w as f32, h as f32),
        (0.0, h as f32),
    ] {
        glVertex3f(x, y, 0.9); // z_ndc -0.9: depth 0.95, fails LESS
    }
    glEnd();
    let c = g.color();
    assert_eq!(&c[0..4], &[255, 0, 0, 255]);

    // A 1 × 1 viewport: a triangle covering its whole clip volume hits one pixel.
    reset_state(w, h);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(17, 9, 1, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glColor3f(1.0, 1.0, 1.0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1e30, -1e30);
    glVertex2f(1e30, -1e30);
    glVertex2f(0.0, 1e30);
    glEnd();
    let lit: Vec<usize> = g
        .color()
        .chunks(4)
        .enumerate()
        .filter(|(_, p)| p[0] != 0)
        .map(|(i, _)| i)
        .collect();
    assert_eq!(lit, vec![(9 * w + 17) as usize]);

    // The largest viewport, and one beyond it (clamped to MAX_VIEWPORT_DIMS).
    let max = integer(GL_MAX_VIEWPORT_DIMS);
    glViewport(0, 0, i32::MAX, i32::MAX);
    assert_eq!(integer(GL_VIEWPORT), vec![0, 0, max[0], max[1]]);
    glViewport(0, 0, -1, 5);
    assert_eq!(glGetError(), GL_INVALID_VALUE);
    glViewport(-max[0] / 2 + w / 2, -max[1] / 2 + h / 2, max[0], max[1]);
    glClear(GL_COLOR_BUFFER_BIT);
    // The clip volume's square, centred on the window: covers it all.
    glRectf(-1.0, -1.0, 1.0, 1.0);
    assert!(g.color().chunks(4).all(|p| p == [255; 4]));
    // A triangle spanning the whole guard band and far beyond it fills the window.
    reset_state(w, h);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(-4e6, -4e6);
    glVertex2f(4e6, -4e6);
    glVertex2f(0.0, 4e6);
    glEnd();
    assert!(g.color().chunks(4).all(|p| p == [255; 4]));
    // As big as f32 allows: every vertex is ~10^35 windows away, so where the clipped
    // edges cross the window is decided by f32 rounding (in Mesa's clipper too, which
    // has the same precision): only "no crash, no stray write" is checked.
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(-f32::MAX, -f32::MAX);
    glVertex2f(f32::MAX, -f32::MAX);
    glVertex2f(0.0, f32::MAX);
    glEnd();
    assert_eq!(glGetError(), GL_NO_ERROR);
    g.check_canaries("f32::MAX triangle");

    // Every w negative: the spec's clip volume holds no point with w < 0 (for x, y, z
    // inside ±w w must be ≥ 0), so nothing is drawn; Mesa clips it away too.
    reset_state(w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex4f(0.5, 0.5, 0.0, -1.0);
    glVertex4f(-0.5, 0.5, 0.0, -1.0);
    glVertex4f(0.0, -0.5, 0.0, -1.0);
    glEnd();
    assert!(g.color().chunks(4).all(|p| p[0] == 0));
    g.assert_usable("spec extremes");
}

// ---------------------------------------------------------------------------------
// Part 6: out of memory
// ---------------------------------------------------------------------------------

fn errors() -> Vec<GLenum> {
    let mut v = Vec::new();
    loop {
        let e = glGetError();
        if e == GL_NO_ERROR {
            return v;
        }
        v.push(e);
    }
}

#[test]
fn requests_too_large_to_allocate_fail_cleanly() {
    let (w, h) = (32, 32);
    let mut g = Guarded::new(w, h);
    let mut report = Vec::new();
    let mut expect = |what: &str, want: GLenum| {
        let got = errors();
        assert_eq!(got, vec![want], "{what}");
        report.push(format!("{what}: {want:#x}"));
    };

    // Textures: beyond MAX_TEXTURE_SIZE is INVALID_VALUE; 2^31 × 2^31 texels too.
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    let null = std::ptr::null();
    let big = i32::MAX;
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            big,
            big,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        )
    };
    expect("glTexImage2D 2^31 x 2^31", GL_INVALID_VALUE);
    // Within MAX_3D_TEXTURE_SIZE on every side but 2^30 texels in all: no memory.
    let m3 = integer(GL_MAX_3D_TEXTURE_SIZE)[0];
    let mut t3 = 0;
    unsafe { glGenTextures(1, &mut t3) };
    glBindTexture(GL_TEXTURE_3D, t3);
    unsafe {
        glTexImage3D(
            GL_TEXTURE_3D,
            0,
            GL_RGBA as i32,
            m3,
            m3,
            m3,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        )
    };
    expect(
        "glTexImage3D at the largest size on every side",
        GL_OUT_OF_MEMORY,
    );
    // Its proxy just answers that it does not fit.
    unsafe {
        glTexImage3D(
            GL_PROXY_TEXTURE_3D,
            0,
            GL_RGBA as i32,
            m3,
            m3,
            m3,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            null,
        )
    };
    let mut pw = -1;
    unsafe { glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &mut pw) };
    assert_eq!((pw, errors()), (0, vec![]));
    // Pixel rectangles that would span more than the address space.
    glPixelStorei(GL_UNPACK_ROW_LENGTH, i32::MAX);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, i32::MAX);
    let px = [0u8; 64];
    unsafe {
        glTexImage2D(
            GL_TEXTURE_2D,
            0,
            GL_RGBA as i32,
            4,
            4,
            0,
            GL_RGBA,
            GL_FLOAT,
            px.as_ptr().cast(),
        )
    };
    let e = errors();
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    assert_eq!(
        e,
        vec![GL_OUT_OF_MEMORY],
        "unpack span beyond the address space"
    );

    // Buffers: 2^40 bytes.
    let mut b = 0;
    unsafe { glGenBuffers(1, &mut b) };
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, 1 << 40, null, GL_STATIC_DRAW);
    expect("glBufferData 2^40 bytes", GL_OUT_OF_MEMORY);
    glBufferData(GL_ARRAY_BUFFER, isize::MAX, null, GL_STATIC_DRAW);
    expect("glBufferData isize::MAX bytes", GL_OUT_OF_MEMORY);
    let mut size = -1;
    unsafe { glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &mut size) };
    assert_eq!(size, 0, "a failed glBufferData leaves the store as it was");
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    // Names by the billion.
    let mut one = [0u32; 1];
    unsafe { glGenTextures(i32::MAX, one.as_mut_ptr()) };
    expect("glGenTextures(INT_MAX)", GL_OUT_OF_MEMORY);
    unsafe { glGenBuffers(i32::MAX, one.as_mut_ptr()) };
    expect("glGenBuffers(INT_MAX)", GL_OUT_OF_MEMORY);
    unsafe { softgl::ffi::fbo::glGenFramebuffersEXT(i32::MAX, one.as_mut_ptr()) };
    expect("glGenFramebuffersEXT(INT_MAX)", GL_OUT_OF_MEMORY);
    unsafe { softgl::ffi::fbo::glGenRenderbuffersEXT(i32::MAX, one.as_mut_ptr()) };
    expect("glGenRenderbuffersEXT(INT_MAX)", GL_OUT_OF_MEMORY);
    assert_eq!(glGenLists(i32::MAX), 0);
    expect("glGenLists(INT_MAX)", GL_OUT_OF_MEMORY);

    // Renderbuffer storage beyond MAX_RENDERBUFFER_SIZE, and evaluator grids.
    let mut rb = 0;
    unsafe { softgl::ffi::fbo::glGenRenderbuffersEXT(1, &mut rb) };
    softgl::ffi::fbo::glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb);
    softgl::ffi::fbo::glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, big, big);
    expect("glRenderbufferStorageEXT 2^31 x 2^31", GL_INVALID_VALUE);
    let ctrl = [0f32, 0.0, 0.0, 1.0, 1.0, 0.0];
    unsafe { softgl::ffi::eval::glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, ctrl.as_ptr()) };
    glEnable(GL_MAP1_VERTEX_3);
    softgl::ffi::eval::glMapGrid1f(i32::MAX, 0.0, 1.0);
    softgl::ffi::eval::glEvalMesh1(GL_LINE, 0, i32::MAX);
    expect("glEvalMesh1 of 2^31 points", GL_OUT_OF_MEMORY);
    glDisable(GL_MAP1_VERTEX_3);

    // A display list of a million vertices compiles and replays.
    let list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_POINTS);
    let n = 250_000 * scale();
    for i in 0..n {
        glVertex2f(
            (i % w as usize) as f32 + 0.5,
            ((i / w as usize) % h as usize) as f32 + 0.5,
        );
    }
    glEnd();
    glEndList();
    reset_state(w, h);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(list);
    assert_eq!(errors(), vec![]);
    assert!(g.color().chunks(4).all(|p| p == [255; 4]));
    glDeleteLists(list, 1);

    // Huge viewports are clamped; huge points and lines are clamped to their ranges.
    glViewport(0, 0, i32::MAX, i32::MAX);
    assert_eq!(integer(GL_VIEWPORT)[2], integer(GL_MAX_VIEWPORT_DIMS)[0]);
    reset_state(w, h);
    glPointSize(1e30);
    glLineWidth(1e30);
    glBegin(GL_POINTS);
    glVertex2f(5.0, 5.0);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(0.0, 0.0);
    glVertex2f(30.0, 30.0);
    glEnd();
    glPixelZoom(1e30, 1e30);
    glRasterPos2f(1.0, 1.0);
    unsafe { glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
    glPixelZoom(1.0, 1.0);
    assert_eq!(errors(), vec![]);

    // OSMesaMakeCurrent beyond OSMESA_MAX_WIDTH/HEIGHT refuses, the context goes on.
    let mut maxw = 0;
    unsafe { OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mut maxw) };
    let mut tiny = [0u8; 16];
    for (bw, bh) in [
        (maxw + 1, 1),
        (1, maxw + 1),
        (i32::MAX, i32::MAX),
        (1 << 30, 4),
    ] {
        let ok = OSMesaMakeCurrent(g.ctx, tiny.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, bw, bh);
        assert_eq!(ok, 0, "OSMesaMakeCurrent {bw} x {bh}");
    }
    report.push("OSMesaMakeCurrent beyond OSMESA_MAX_WIDTH: GL_FALSE".into());
    g.assert_usable("after the refused requests");
    println!(
        "out of memory, each leaving the context usable:\n  {}",
        report.join("\n  ")
    );
}

/// Pixel rectangles at the ends of the integer range: reads, copies and draws whose
/// rectangles overflow i32 when added up must clip, not wrap or write out of range.
#[test]
fn pixel_rectangles_at_extreme_positions_stay_in_bounds() {
    let (w, h) = (40, 30);
    let mut g = Guarded::new(w, h);
    reset_state(w, h);
    let big = i32::MAX;
    let corners = [
        (big - 2, big - 2),
        (i32::MIN, i32::MIN),
        (-2, -2),
        (big, 0),
        (0, i32::MIN + 1),
    ];
    let mut t = 0;
    unsafe { glGenTextures(1, &mut t) };
    glBindTexture(GL_TEXTURE_2D, t);
    let mut cases = 0;
    for &(x, y) in &corners {
        // glReadPixels into a 4 × 4 RGBA block with canaries either side.
        let mut out = [CANARY; 64 + 2 * 64];
        unsafe {
            glReadPixels(
                x,
                y,
                4,
                4,
                GL_RGBA,
                GL_UNSIGNED_BYTE,
                out[64..].as_mut_ptr().cast(),
            )
        };
        assert!(
            out[..64].iter().chain(&out[128..]).all(|&b| b == CANARY),
            "glReadPixels at ({x}, {y}) wrote outside its block"
        );
        glRasterPos2i(1, 1);
        glCopyPixels(x, y, 4, 4, GL_COLOR);
        glCopyPixels(1, 1, big, big, GL_COLOR);
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, x, y, 4, 4, 0);
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, x, y, 4, 4);
        glWindowPos2i(x, y);
        let px = [200u8; 64];
        unsafe { glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
        glPixelZoom(-1e30, 1e30);
        unsafe { glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px.as_ptr().cast()) };
        glPixelZoom(1.0, 1.0);
        // Bitmaps whose moves push the raster position to ±Inf.
        for _ in 0..3 {
            unsafe { glBitmap(8, 4, 0.0, 0.0, f32::MAX, -f32::MAX, px.as_ptr()) };
        }
        glEnable(GL_SCISSOR_TEST);
        glScissor(x, y, big, big);
        glClear(GL_COLOR_BUFFER_BIT);
        glRectf(0.0, 0.0, w as f32, h as f32);
        glDisable(GL_SCISSOR_TEST);
        let e = errors();
        assert!(!e.contains(&GL_OUT_OF_MEMORY), "at ({x}, {y}): {e:x?}");
        g.check_canaries("pixel rectangles");
        cases += 1;
    }
    unsafe { glDeleteTextures(1, &t) };
    g.assert_usable("extreme pixel rectangles");
    println!("pixel rectangles: {cases} extreme positions, canaries intact");
}
