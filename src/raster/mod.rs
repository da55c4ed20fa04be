//! Rasterization (spec 3.3–3.5): primitives arrive in window coordinates, are set up once
//! (fixed point with 8 sub-pixel bits, exact integer edge functions, the top-left fill
//! rule), binned into 64×64 tiles, and drawn tile by tile in parallel. Inside a tile the
//! primitives keep submission order, so the image is the same for any thread count.

#![forbid(unsafe_code)]

mod debug;
#[cfg(target_arch = "x86_64")]
mod depth8;
pub mod line;
pub mod multisample;
pub mod pixels;
pub mod program;
pub mod quality;
pub mod setup;
pub mod smooth;
pub mod sprite;
pub mod stipple;
mod units;

use std::sync::{Arc, Mutex};

use rayon::prelude::*;

use crate::fragment::texturing::Texturing;
use crate::fragment::{ColorSumFog, FragmentOps};
use crate::framebuffer::{ClearOp, Framebuffer, TILE, TileMut};
use crate::state::MAX_TEXTURE_UNITS;
pub use setup::{Corner, Line, Point, Triangle};

/// Attribute slots of a vertex. The rasterizer interpolates a leading run of them
/// (`DrawState::nattr`): the primary colour; the secondary colour's RGB and the fog
/// coordinate when colour sum or fog reads them; s, t, r, q of the texture units in
/// use. Behind them, slots only the clipper carries: the back-face colours of
/// two-sided lighting (until facing picks a side) and the user clip distances.
pub const ATTR_COLOR: usize = 0;
pub const ATTR_SECONDARY: usize = 4;
pub const ATTR_FOG: usize = 7;
pub const ATTR_TEX0: usize = 8;
pub const ATTR_BACK_COLOR: usize = ATTR_TEX0 + 4 * MAX_TEXTURE_UNITS;
pub const ATTR_BACK_SECONDARY: usize = ATTR_BACK_COLOR + 4;
pub const ATTR_CLIP_DIST: usize = ATTR_BACK_SECONDARY + 3;
pub const NATTR: usize = ATTR_CLIP_DIST + crate::state::lighting::MAX_CLIP_PLANES;
/// The slots a set-up triangle stores: those the rasterizer may interpolate.
pub const RASTER_ATTRS: usize = ATTR_BACK_COLOR;

/// The slots the rasterizer interpolates for `units` texture units, with or without
/// the colour-sum/fog stage.
pub fn raster_attrs(units: usize, sum_fog: bool) -> usize {
    if units > 0 {
        ATTR_TEX0 + 4 * units
    } else if sum_fog {
        ATTR_TEX0
    } else {
        ATTR_COLOR + 4
    }
}

/// A vertex after the viewport transform (spec 2.11.1).
#[derive(Clone, Copy, Debug)]
pub struct WinVertex {
    pub x: f32,
    pub y: f32,
    /// Window depth in [0, 1].
    pub z: f32,
    /// 1 / w_clip.
    pub inv_w: f32,
    pub attr: [f32; NATTR],
    /// The derived point size (spec 3.3), for points.
    pub size: f32,
}

/// What the fragment stages need, snapshotted when primitives are submitted.
pub struct DrawState {
    /// Scissor ∩ framebuffer: [x0, y0, x1, y1).
    pub clip_rect: [i32; 4],
    pub ops: FragmentOps,
    /// Shared by the snapshots until the texture state changes.
    pub texturing: std::sync::Arc<Texturing>,
    /// Colour sum and fog, after texturing (spec 3.9, 3.10); None when neither runs.
    pub sum_fog: Option<ColorSumFog>,
    /// Largest depth-buffer value (0 without a depth buffer).
    pub depth_max: u32,
    /// Point, line and polygon rasterization parameters.
    pub prims: stipple::PrimRaster,
    /// `SOFTGL_QUALITY` of the context.
    pub quality: quality::Quality,
    /// Samples along each axis of a pixel of the draw framebuffer (1: single-sample).
    pub scale: i32,
    /// `scale` when MULTISAMPLE is disabled on a multisample framebuffer, else 1: the
    /// samples of a pixel then take one fragment, decided at the pixel's centre as a
    /// single-sample framebuffer decides it (spec 3.2.1).
    pub pixel_grid: i32,
    /// The multisample fragment operations (spec 4.1.3), when one of them runs.
    pub multisample: Option<multisample::Coverage>,
}

impl DrawState {
    /// How many attribute slots primitives interpolate.
    pub fn nattr(&self) -> usize {
        raster_attrs(self.texturing.coord_units(), self.sum_fog.is_some())
    }

    /// The fragment at sample-grid position (x, y) through the multisample fragment
    /// operations (when they run) and the per-fragment operations.
    #[inline]
    pub fn fragment(&self, tile: &mut TileMut<'_>, x: i32, y: i32, z: u32, mut color: [f32; 4]) {
        if let Some(ms) = &self.multisample
            && !ms.apply(x, y, &mut color)
        {
            return;
        }
        let o = tile.offset(x, y);
        self.ops.process(tile, o, z, color);
    }

    /// Multisample rasterization (spec 3.3.3, 3.4.4): a multisample framebuffer with
    /// MULTISAMPLE enabled draws points as discs and lines as rectangles on its sample
    /// grid, whether or not they are antialiased.
    #[inline]
    pub fn multisample_rasterization(&self) -> bool {
        self.scale > 1 && self.pixel_grid == 1
    }

    /// The polygon stipple's window coordinates of the fragment at sample-grid
    /// position (x, y): those of its pixel.
    #[inline]
    pub fn pixel_of(&self, x: i32, y: i32) -> (i32, i32) {
        if self.scale == 1 {
            (x, y)
        } else {
            (x.div_euclid(self.scale), y.div_euclid(self.scale))
        }
    }
}

/// A queued primitive: its kind and its index in that kind's list of the batch. The
/// primitives themselves are large (a set-up triangle 744 bytes, a line 408) and live
/// in lists of their kind, so that queueing one copies it once and the queue itself
/// stays a few bytes an entry.
#[derive(Clone, Copy)]
enum Prim {
    /// A filled triangle, set up when the batch is flushed (`Batch::tris`).
    Tri(u32),
    Line(u32),
    Point(u32),
    Smooth(u32),
    Sprite(u32),
    Clear(u32),
    Pixels(u32),
}

/// A filled triangle waiting for setup. Setup is a pure function of the vertices and
/// the state, so the flush runs it on every thread (in submission order all the same)
/// instead of on the thread issuing vertices.
struct QueuedTri {
    state: u32,
    /// Its first vertex in `Batch::verts`.
    at: u32,
    flat: Option<[f32; 4]>,
    /// False for the triangles of wide lines, which the polygon stipple leaves alone.
    stippled: bool,
}

/// The values a queued vertex takes in `Batch::verts`: x, y, z, 1/w, then the
/// attribute slots its state interpolates.
fn packed_len(state: &DrawState) -> usize {
    4 + state.nattr()
}

impl QueuedTri {
    fn setup(&self, verts: &[f32], state: &DrawState) -> Option<Triangle> {
        let n = packed_len(state);
        let at = self.at as usize;
        let v = std::array::from_fn(|i| Corner::packed(&verts[at + i * n..at + (i + 1) * n]));
        Triangle::setup(v, state, self.flat, self.stippled)
    }
}

/// The primitives waiting to be drawn: their submission order, and each kind in a
/// list of its own (kept from batch to batch, so that the lists need not grow again).
#[derive(Default)]
struct Batch {
    /// Each primitive's state snapshot (an index into `Rasterizer::states`; u32::MAX
    /// for a clear) and where it is.
    order: Vec<(u32, Prim)>,
    tris: Vec<QueuedTri>,
    /// The queued triangles' window vertices, packed (`packed_len`): a `WinVertex` is
    /// 168 bytes, most of them slots that setup does not read.
    verts: Vec<f32>,
    lines: Vec<Line>,
    points: Vec<Point>,
    smooth: Vec<smooth::Smooth>,
    sprites: Vec<sprite::Sprite>,
    clears: Vec<ClearOp>,
    pixels: Vec<pixels::PixelRect>,
}

impl Batch {
    fn clear(&mut self) {
        self.order.clear();
        self.tris.clear();
        self.verts.clear();
        self.lines.clear();
        self.points.clear();
        self.smooth.clear();
        self.sprites.clear();
        self.clears.clear();
        self.pixels.clear();
    }

    /// `p`'s bounding box; `tris` holds the queued triangles set up (None: culled).
    fn bbox(&self, p: Prim, tris: &[Option<Triangle>]) -> [i32; 4] {
        match p {
            Prim::Tri(i) => tris[i as usize].as_ref().map_or([0; 4], |t| t.bbox),
            Prim::Line(i) => self.lines[i as usize].bbox,
            Prim::Point(i) => self.points[i as usize].bbox,
            Prim::Smooth(i) => self.smooth[i as usize].bbox,
            Prim::Sprite(i) => self.sprites[i as usize].bbox,
            Prim::Clear(i) => self.clears[i as usize].rect,
            Prim::Pixels(i) => self.pixels[i as usize].rect,
        }
    }

    /// Draw `p` (state `s`) into `tile`.
    fn rasterize(
        &self,
        p: Prim,
        s: u32,
        tris: &[Option<Triangle>],
        states: &[Arc<DrawState>],
        tile: &mut TileMut<'_>,
    ) {
        let state = || &states[s as usize];
        match p {
            Prim::Tri(i) => {
                if let Some(t) = &tris[i as usize] {
                    t.rasterize(tile, state());
                }
            }
            Prim::Line(i) => self.lines[i as usize].rasterize(tile, state()),
            Prim::Point(i) => self.points[i as usize].rasterize(tile, state()),
            Prim::Smooth(i) => self.smooth[i as usize].rasterize(tile, state()),
            Prim::Sprite(i) => self.sprites[i as usize].rasterize(tile, state()),
            Prim::Clear(i) => tile.clear(&self.clears[i as usize]),
            Prim::Pixels(i) => self.pixels[i as usize].rasterize(tile, state()),
        }
    }
}

/// A primitive kind with a list of its own in the batch.
trait Queued {
    /// Move `self` into its list, saying where it went.
    fn enqueue(self, b: &mut Batch) -> Prim;
}

/// Push `item` onto `list`, returning its index.
fn append<T>(list: &mut Vec<T>, item: T) -> u32 {
    list.push(item);
    (list.len() - 1) as u32
}

impl Queued for Line {
    fn enqueue(self, b: &mut Batch) -> Prim {
        Prim::Line(append(&mut b.lines, self))
    }
}

impl Queued for Point {
    fn enqueue(self, b: &mut Batch) -> Prim {
        Prim::Point(append(&mut b.points, self))
    }
}

impl Queued for smooth::Smooth {
    fn enqueue(self, b: &mut Batch) -> Prim {
        Prim::Smooth(append(&mut b.smooth, self))
    }
}

impl Queued for sprite::Sprite {
    fn enqueue(self, b: &mut Batch) -> Prim {
        Prim::Sprite(append(&mut b.sprites, self))
    }
}

impl Queued for ClearOp {
    fn enqueue(self, b: &mut Batch) -> Prim {
        Prim::Clear(append(&mut b.clears, self))
    }
}

impl Queued for pixels::PixelRect {
    fn enqueue(self, b: &mut Batch) -> Prim {
        Prim::Pixels(append(&mut b.pixels, self))
    }
}

/// Primitives waiting to be drawn, and the state snapshots they refer to.
pub struct Rasterizer {
    states: Vec<Arc<DrawState>>,
    batch: Batch,
    /// Threads to draw tiles with; the image does not depend on it.
    pub threads: usize,
    /// The line stipple counter s (spec 3.4.2).
    stipple_counter: u32,
    /// Each tile's primitives, kept between flushes so the lists need not grow again.
    bins: Vec<Vec<u32>>,
    /// The batch's queued triangles set up (None: culled), indexed as `Batch::tris`.
    set_up: Vec<Option<Triangle>>,
}

impl Default for Rasterizer {
    fn default() -> Self {
        Rasterizer {
            states: Vec::new(),
            batch: Batch::default(),
            threads: default_threads(),
            stipple_counter: 0,
            bins: Vec::new(),
            set_up: Vec::new(),
        }
    }
}

/// Flush when this many primitives are waiting, to bound memory.
const MAX_PENDING: usize = 1 << 16;

/// Threads the rasterizer uses: `SOFTGL_THREADS`, or every core. Found once: the
/// vertex stage asks for every long batch, and the core count is a system call.
pub fn default_threads() -> usize {
    static THREADS: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *THREADS.get_or_init(|| {
        std::env::var("SOFTGL_THREADS")
            .ok()
            .and_then(|v| v.parse::<usize>().ok())
            .filter(|&n| n > 0)
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
    })
}

/// Runs `f` in the rasterizer's pool (`SOFTGL_THREADS` threads), so the parallel loops
/// of texture uploads and pixel reads inside it share the rasterizer's threads.
pub(crate) fn in_pool<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    pool(default_threads()).install(f)
}

/// One pool per thread count asked for (in practice one or two), kept for the process.
fn pool(threads: usize) -> &'static rayon::ThreadPool {
    static POOLS: Mutex<Vec<(usize, &'static rayon::ThreadPool)>> = Mutex::new(Vec::new());
    let mut pools = POOLS.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, p)) = pools.iter().find(|(n, _)| *n == threads) {
        return p;
    }
    let p: &'static rayon::ThreadPool = Box::leak(Box::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("softgl-raster-{i}"))
            .build()
            .expect("cannot start the rasterizer's threads"),
    ));
    pools.push((threads, p));
    p
}

impl Rasterizer {
    pub fn is_empty(&self) -> bool {
        self.batch.order.is_empty()
    }

    /// Index of `state` among the snapshots of this batch, adding it when new.
    fn state_index(&mut self, state: &Arc<DrawState>) -> u32 {
        if let Some(last) = self.states.last()
            && Arc::ptr_eq(last, state)
        {
            return (self.states.len() - 1) as u32;
        }
        self.states.push(state.clone());
        (self.states.len() - 1) as u32
    }

    fn push(&mut self, fb: &mut Framebuffer, state: u32, item: impl Queued) {
        let p = item.enqueue(&mut self.batch);
        self.push_prim(fb, state, p);
    }

    /// Queue `item` under `state`, when setup made one.
    fn queue(&mut self, fb: &mut Framebuffer, state: &Arc<DrawState>, item: Option<impl Queued>) {
        if let Some(item) = item {
            let s = self.state_index(state);
            self.push(fb, s, item);
        }
    }

    fn push_prim(&mut self, fb: &mut Framebuffer, state: u32, p: Prim) {
        self.batch.order.push((state, p));
        if self.batch.order.len() >= MAX_PENDING {
            self.flush(fb);
        }
    }

    pub fn triangle(
        &mut self,
        fb: &mut Framebuffer,
        state: &Arc<DrawState>,
        v: [&WinVertex; 3],
        flat: Option<[f32; 4]>,
    ) {
        self.queue_triangle(fb, state, v, flat, true);
    }

    /// Queue a filled triangle for setup at the flush, its vertices packed: only the
    /// values setup reads are copied.
    fn queue_triangle(
        &mut self,
        fb: &mut Framebuffer,
        state: &Arc<DrawState>,
        v: [&WinVertex; 3],
        flat: Option<[f32; 4]>,
        stippled: bool,
    ) {
        let s = self.state_index(state);
        let nattr = state.nattr();
        let b = &mut self.batch;
        let at = b.verts.len() as u32;
        for w in v {
            b.verts.extend_from_slice(&[w.x, w.y, w.z, w.inv_w]);
            b.verts.extend_from_slice(&w.attr[..nattr]);
        }
        let i = append(
            &mut b.tris,
            QueuedTri {
                state: s,
                at,
                flat,
                stippled,
            },
        );
        self.push_prim(fb, s, Prim::Tri(i));
    }

    pub fn line(
        &mut self,
        fb: &mut Framebuffer,
        state: &Arc<DrawState>,
        v: [&WinVertex; 2],
        flat: Option<[f32; 4]>,
    ) {
        self.submit_line(fb, state, v, flat);
    }

    pub fn point(&mut self, fb: &mut Framebuffer, state: &Arc<DrawState>, v: &WinVertex) {
        self.submit_point(fb, state, v);
    }

    pub fn clear(&mut self, fb: &mut Framebuffer, op: ClearOp) {
        if op.rect[0] >= op.rect[2] || op.rect[1] >= op.rect[3] {
            return;
        }
        // Queued, even a whole depth clear with nothing before it (a shadow map's):
        // each tile is cleared just before its primitives draw, in cache, where a
        // clear of the whole buffer at once went through memory and the pass then
        // read it back (bench.c's MuJoCo frame, 4096² shadow map: faster this way).
        self.push(fb, u32::MAX, op);
    }

    /// A pixel rectangle or bitmap (glDrawPixels, glCopyPixels, glBitmap).
    pub fn pixels(&mut self, fb: &mut Framebuffer, state: &Arc<DrawState>, r: pixels::PixelRect) {
        if r.rect[0] < r.rect[2] && r.rect[1] < r.rect[3] {
            let s = self.state_index(state);
            self.push(fb, s, r);
        }
    }

    /// The colour every pixel of `fb`'s front buffer will have once the pending
    /// primitives are drawn, when the last of them clears all of it (full rectangle,
    /// every channel): a present may then fill the caller's buffer with that colour
    /// instead of copying the tiles back.
    pub fn pending_solid_color(&self, fb: &Framebuffer) -> Option<[u8; 4]> {
        let Some(&(_, Prim::Clear(i))) = self.batch.order.last() else {
            return None;
        };
        let op = &self.batch.clears[i as usize];
        if op.rect == [0, 0, fb.width, fb.height] && fb.draw.front && fb.scale == 1 {
            op.color
                .filter(|(_, mask)| *mask == [true; 4])
                .map(|(c, _)| c)
        } else {
            None
        }
    }

    /// Draw everything pending into `fb`.
    pub fn flush(&mut self, fb: &mut Framebuffer) {
        if self.is_empty() {
            return;
        }
        let tiles_x = fb.tiles_x;
        let tiles_y = fb.tiles_y;
        let batch = &self.batch;
        let states = &self.states;
        let mut set_up = std::mem::take(&mut self.set_up);
        pool(self.threads).install(|| {
            batch
                .tris
                .par_iter()
                .with_min_len(256)
                .map(|t| t.setup(&batch.verts, &states[t.state as usize]))
                .collect_into_vec(&mut set_up)
        });
        // Bin: each tile lists the primitives that touch it, in submission order.
        let mut bins = std::mem::take(&mut self.bins);
        bins.iter_mut().for_each(Vec::clear);
        bins.resize_with(tiles_x * tiles_y, Vec::new);
        for (i, &(_, p)) in batch.order.iter().enumerate() {
            let [x0, y0, x1, y1] = batch.bbox(p, &set_up);
            if x0 >= x1 || y0 >= y1 {
                continue;
            }
            let tx0 = (x0.max(0) as usize / TILE).min(tiles_x - 1);
            let ty0 = (y0.max(0) as usize / TILE).min(tiles_y - 1);
            let tx1 = ((x1 - 1).max(0) as usize / TILE).min(tiles_x - 1);
            let ty1 = ((y1 - 1).max(0) as usize / TILE).min(tiles_y - 1);
            for ty in ty0..=ty1 {
                for tx in tx0..=tx1 {
                    bins[ty * tiles_x + tx].push(i as u32);
                }
            }
        }
        let set_up_ref = &set_up;
        let mut bands = fb.bands_mut();
        pool(self.threads).install(|| {
            bands
                .par_iter_mut()
                .zip(bins.par_chunks(tiles_x))
                // One band a job: a small scene's work sits in a few bands, and halves
                // of the band list would leave a thread idle.
                .with_max_len(1)
                .for_each(|(band, bins)| {
                    for (tx, bin) in bins.iter().enumerate() {
                        if bin.is_empty() {
                            continue;
                        }
                        let mut tile = band.tile(tx);
                        for &i in bin {
                            let (s, p) = batch.order[i as usize];
                            batch.rasterize(p, s, set_up_ref, states, &mut tile);
                        }
                    }
                });
        });
        drop(bands);
        set_up.clear();
        self.set_up = set_up;
        self.batch.clear();
        self.states.clear();
        self.bins = bins;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A batch that crosses MAX_PENDING (flushed in the middle) with triangles of
    /// states whose packed vertices differ in length, culled triangles, wide lines
    /// (queued triangles too), points and clears in between, draws what a flush after
    /// each primitive draws: every queued primitive finds its own vertices and setup.
    #[test]
    fn packed_batch_across_a_flush_draws_each_primitive() {
        use crate::context::{Context, Visual};
        let visual = Visual {
            depth_bits: 24,
            stencil_bits: 0,
            accum_bits: 0,
            scale: 1,
        };
        let context = |fog: bool, line_width: f32| {
            let mut c = Context::new(visual, None);
            c.resize(64, 48).unwrap();
            c.state.fog.enabled = fog;
            c.state.fog.mode = crate::gl::GL_LINEAR;
            c.state.lines.width = line_width;
            c
        };
        let (mut plain, mut fogged, mut wide) =
            (context(false, 1.0), context(true, 1.0), context(false, 3.0));
        let states = [plain.draw_state(), fogged.draw_state(), wide.draw_state()];
        assert_eq!(states[0].nattr(), ATTR_COLOR + 4);
        assert_eq!(states[1].nattr(), ATTR_TEX0);
        // The same pseudo-random vertices for each run.
        let vertices = || {
            let mut seed = 12345u32;
            let mut next = move || {
                seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12345);
                (seed >> 8) as f32 / (1 << 24) as f32
            };
            move |x: f32, y: f32| {
                let mut v = WinVertex {
                    x: x + 8.0 * next(),
                    y: y + 8.0 * next(),
                    z: next(),
                    inv_w: 0.5 + next(),
                    attr: [0.0; NATTR],
                    size: 2.0,
                };
                for a in &mut v.attr[..ATTR_TEX0] {
                    *a = next();
                }
                v
            }
        };
        let n = MAX_PENDING + 3000;
        let draw = |r: &mut Rasterizer, fb: &mut Framebuffer, each: bool| {
            let mut vertex = vertices();
            for i in 0..n {
                let (x, y) = ((i * 7 % 56) as f32, (i * 5 % 40) as f32);
                if i % 1000 == 999 {
                    r.clear(
                        fb,
                        ClearOp {
                            rect: [x as i32, y as i32, x as i32 + 9, y as i32 + 5],
                            color: Some(([i as u8, 7, 9, 255], [true; 4])),
                            depth: None,
                            stencil: None,
                        },
                    );
                } else if i % 11 == 5 {
                    let (a, b) = (vertex(x, y), vertex(x, y));
                    r.line(fb, &states[2], [&a, &b], None);
                } else if i % 7 == 3 {
                    r.point(fb, &states[i % 2], &vertex(x, y));
                } else {
                    let (a, b) = (vertex(x, y), vertex(x, y));
                    // Every 13th has no area: culled by setup.
                    let c = if i % 13 == 0 { a } else { vertex(x, y) };
                    r.triangle(fb, &states[i / 3 % 2], [&a, &b, &c], None);
                }
                if each {
                    r.flush(fb);
                }
            }
            r.flush(fb);
        };
        let mut images = Vec::new();
        for each in [false, true] {
            let mut fb = Framebuffer::new(64, 48, 24, 0);
            let mut r = Rasterizer {
                threads: 2,
                ..Rasterizer::default()
            };
            draw(&mut r, &mut fb, each);
            images.push(fb.read_color(0, 0, 64, 48));
        }
        assert!(images[0].iter().any(|p| p[3] != 0), "drew nothing");
        assert!(images[0] == images[1]);
    }

    /// A present fills the caller's buffer with the clear colour only when the last
    /// pending primitive clears every pixel and channel of the front buffer, and what
    /// it fills is what the tiles then hold.
    #[test]
    fn pending_solid_color_only_after_a_whole_clear() {
        let clear = |rect: [i32; 4], mask: [bool; 4]| ClearOp {
            rect,
            color: Some(([10, 20, 30, 40], mask)),
            depth: Some(7),
            stencil: None,
        };
        let mut fb = Framebuffer::new(100, 70, 24, 8);
        let mut r = Rasterizer::default();
        assert_eq!(r.pending_solid_color(&fb), None, "nothing pending");
        r.clear(&mut fb, clear([0, 0, 100, 70], [true; 4]));
        assert_eq!(r.pending_solid_color(&fb), Some([10, 20, 30, 40]));
        r.flush(&mut fb);
        let all = fb.read_color(0, 0, 100, 70);
        assert!(all.iter().all(|&p| p == [10, 20, 30, 40]));
        assert_eq!(r.pending_solid_color(&fb), None, "drawn already");
        r.clear(&mut fb, clear([0, 0, 100, 69], [true; 4]));
        assert_eq!(r.pending_solid_color(&fb), None, "scissored");
        r.clear(&mut fb, clear([0, 0, 100, 70], [true, true, false, true]));
        assert_eq!(r.pending_solid_color(&fb), None, "masked");
        r.clear(&mut fb, clear([0, 0, 100, 70], [true; 4]));
        assert_eq!(
            r.pending_solid_color(&fb),
            Some([10, 20, 30, 40]),
            "last wins"
        );
        r.clear(
            &mut fb,
            ClearOp {
                rect: [0, 0, 100, 70],
                color: None,
                depth: Some(1),
                stencil: None,
            },
        );
        assert_eq!(r.pending_solid_color(&fb), None, "a depth-only clear last");
        r.flush(&mut fb);
        let mut back = Framebuffer::new(8, 8, 0, 0).double_buffered();
        r.clear(&mut back, clear([0, 0, 8, 8], [true; 4]));
        assert_eq!(r.pending_solid_color(&back), None, "clears the back buffer");
    }
}
