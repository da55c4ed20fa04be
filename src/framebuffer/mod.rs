//! The framebuffer: colour, depth and stencil as linear images, rows bottom to top and
//! `width` pixels a row — the layout of texture images and renderbuffers, so that a
//! framebuffer object draws into its attachments' own storage, lent to it while it is
//! bound (`fbo`), and binding, unbinding or sampling what was drawn copies no pixel.
//! Coordinates are GL window coordinates: (0, 0) is the lower-left pixel.
//!
//! The rasterizer bins primitives into 64×64 tiles. A thread takes a *band*: 64 whole
//! rows of every buffer, disjoint slices of them cut by `chunks_mut` (no locking, no
//! `unsafe`), and draws the band's tiles left to right, each a 64-wide rectangle of the
//! band addressed with the buffer's row stride. (Tiled storage for every renderable
//! image was the other choice: it would have needed a tiled fetch in every sampler path
//! and a conversion wherever pixels leave softgl; rows of a band are plain slices.)
//!
//! Colour comes in a front buffer and, for a double-buffered visual, a back buffer;
//! `draw` says which of them fragments are written to, `read_back` which one reads
//! (ReadPixels, CopyPixels, Accum) take. The accumulation buffer lives in `accum`.

#![forbid(unsafe_code)]

pub mod accum;
pub mod fbo;

use rayon::prelude::*;

pub const TILE: usize = 64;

/// RGBA, 8 bits a channel.
pub type Rgba8 = [u8; 4];

pub struct Framebuffer {
    pub width: i32,
    pub height: i32,
    pub tiles_x: usize,
    pub tiles_y: usize,
    pub depth_bits: u32,
    pub stencil_bits: u32,
    /// The front (left) colour buffer: what OSMesa shows the caller.
    pub color: Vec<Rgba8>,
    /// The back (left) colour buffer; empty for a single-buffered visual.
    pub back: Vec<Rgba8>,
    pub depth: Vec<u32>,
    pub stencil: Vec<u8>,
    /// The accumulation buffer, 16 signed bits a channel; empty without one.
    pub accum: Vec<accum::Accum16>,
    /// The colour buffers fragments go to (glDrawBuffer).
    pub draw: DrawBuffers,
    /// glReadBuffer names the back buffer.
    pub read_back: bool,
    /// Samples along each axis of a pixel: a multisample framebuffer (a window of a
    /// multisample visual, a multisample framebuffer object) stores scale × scale
    /// samples a pixel as a 2 × 2 block, so `width` and `height` count samples and the
    /// buffers are images `scale` times the size. Triangles decide coverage at the
    /// rotated-grid positions `raster::setup::SAMPLE_POS_16` and shade once a pixel;
    /// points, lines and pixel rectangles draw on the block's grid. 1 otherwise.
    pub scale: i32,
    /// The colour channels the colour buffer's format stores (R, G, B, A): draws and
    /// clears write only these. All four but for a framebuffer object whose colour
    /// attachment lacks some — RGB keeps alpha at 1, RED and RG blue (and green) at 0,
    /// as a read of such an image gives them.
    pub channels: [bool; 4],
}

/// Which colour buffers a draw writes (both for FRONT_AND_BACK, neither for NONE).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DrawBuffers {
    pub front: bool,
    pub back: bool,
}

/// One tile: a rectangle of its band's rows in every buffer.
pub struct TileMut<'a> {
    /// Window coordinates of the tile's lower-left pixel.
    pub x0: i32,
    pub y0: i32,
    /// One past the tile's last column and row that lie inside the framebuffer.
    pub x1: i32,
    pub y1: i32,
    /// Pixels from one row of the buffers to the next.
    pub stride: usize,
    /// The first colour buffer drawn to, from row `y0`, column 0; empty when the draw
    /// buffer is NONE.
    pub color: &'a mut [Rgba8],
    /// The back buffer when both front and back are drawn to, else empty.
    pub color2: &'a mut [Rgba8],
    pub depth: &'a mut [u32],
    pub stencil: &'a mut [u8],
}

impl TileMut<'_> {
    #[inline(always)]
    pub fn offset(&self, x: i32, y: i32) -> usize {
        (y - self.y0) as usize * self.stride + x as usize
    }

    /// glClear's work inside this tile.
    pub fn clear(&mut self, op: &ClearOp) {
        let [rx0, ry0, rx1, ry1] = op.rect;
        let x0 = rx0.max(self.x0);
        let x1 = rx1.min(self.x1);
        let y0 = ry0.max(self.y0);
        let y1 = ry1.min(self.y1);
        if x0 >= x1 || y0 >= y1 {
            return;
        }
        let n = (x1 - x0) as usize;
        for y in y0..y1 {
            let o = self.offset(x0, y);
            if let Some((c, mask)) = op.color {
                for buf in [&mut *self.color, &mut *self.color2] {
                    if buf.is_empty() {
                        continue;
                    }
                    if mask == [true; 4] {
                        buf[o..o + n].fill(c);
                    } else {
                        for p in &mut buf[o..o + n] {
                            for ch in 0..4 {
                                if mask[ch] {
                                    p[ch] = c[ch];
                                }
                            }
                        }
                    }
                }
            }
            if let (Some(d), false) = (op.depth, self.depth.is_empty()) {
                self.depth[o..o + n].fill(d);
            }
            if let (Some((s, mask)), false) = (op.stencil, self.stencil.is_empty()) {
                for p in &mut self.stencil[o..o + n] {
                    *p = (*p & !mask) | (s & mask);
                }
            }
        }
    }
}

/// 64 whole rows of every buffer (fewer in the last band), for one thread.
pub struct Band<'a> {
    pub y0: i32,
    pub y1: i32,
    pub width: i32,
    color: &'a mut [Rgba8],
    color2: &'a mut [Rgba8],
    depth: &'a mut [u32],
    stencil: &'a mut [u8],
}

impl Band<'_> {
    /// Tile column `tx` of the band.
    #[inline]
    pub fn tile(&mut self, tx: usize) -> TileMut<'_> {
        let x0 = (tx * TILE) as i32;
        TileMut {
            x0,
            y0: self.y0,
            x1: (x0 + TILE as i32).min(self.width),
            y1: self.y1,
            stride: self.width.max(0) as usize,
            color: &mut *self.color,
            color2: &mut *self.color2,
            depth: &mut *self.depth,
            stencil: &mut *self.stencil,
        }
    }
}

/// What glClear writes, already masked and scissored by the caller's state.
pub struct ClearOp {
    pub rect: [i32; 4],
    pub color: Option<(Rgba8, [bool; 4])>,
    pub depth: Option<u32>,
    pub stencil: Option<(u8, u8)>,
}

/// The memory for a buffer could not be had (a size from the caller: OSMesa and GLX
/// drawables, renderbuffers); the command reports GL_OUT_OF_MEMORY, GL_FALSE or
/// BadAlloc instead of the process aborting, as `vec!` would.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutOfMemory;

/// `n` copies of `zero` (an all-zero value), or OutOfMemory. Asks first, so an
/// impossible size fails cleanly; then takes zeroed memory, which the system hands out
/// untouched (a large buffer costs nothing until drawn to), as glBufferData does.
pub fn zeroed<T: Clone>(n: usize, zero: T) -> Result<Vec<T>, OutOfMemory> {
    Vec::<T>::new()
        .try_reserve_exact(n)
        .map_err(|_| OutOfMemory)?;
    Ok(vec![zero; n])
}

impl Framebuffer {
    /// A framebuffer of a size softgl chose (empty ones, internal copies). Sizes from
    /// the caller go through `try_new`.
    pub fn new(width: i32, height: i32, depth_bits: u32, stencil_bits: u32) -> Framebuffer {
        Framebuffer::try_new(width, height, depth_bits, stencil_bits).expect("framebuffer memory")
    }

    pub fn try_new(
        width: i32,
        height: i32,
        depth_bits: u32,
        stencil_bits: u32,
    ) -> Result<Framebuffer, OutOfMemory> {
        let tiles_x = (width.max(1) as usize).div_ceil(TILE);
        let tiles_y = (height.max(1) as usize).div_ceil(TILE);
        // At least one pixel, so that an empty framebuffer still has (and reports) the
        // buffers it was made with.
        let n = (width.max(1) as usize)
            .checked_mul(height.max(1) as usize)
            .ok_or(OutOfMemory)?;
        Ok(Framebuffer {
            width,
            height,
            tiles_x,
            tiles_y,
            depth_bits,
            stencil_bits,
            color: zeroed(n, [0; 4])?,
            back: Vec::new(),
            depth: zeroed(if depth_bits > 0 { n } else { 0 }, 0)?,
            stencil: zeroed(if stencil_bits > 0 { n } else { 0 }, 0)?,
            accum: Vec::new(),
            draw: DrawBuffers {
                front: true,
                back: false,
            },
            read_back: false,
            scale: 1,
            channels: [true; 4],
        })
    }

    /// This framebuffer's buffers, bits, samples and selections with no pixels (size
    /// 0 × 0): what a context keeps while its framebuffer object's storage is back in
    /// the attachments.
    pub fn shape_only(&self) -> Framebuffer {
        let mut fb = Framebuffer::new(0, 0, self.depth_bits, self.stencil_bits);
        fb.scale = self.scale;
        fb.draw = self.draw;
        fb.read_back = self.read_back;
        fb.channels = self.channels;
        fb
    }

    /// The same framebuffer (of the same size in pixels, buffers and selections;
    /// contents lost) holding `k` × `k` samples a pixel.
    pub fn with_scale(&self, k: i32) -> Framebuffer {
        self.try_with_scale(k).expect("framebuffer memory")
    }

    /// `with_scale`, or OutOfMemory for a size from the caller.
    pub fn try_with_scale(&self, k: i32) -> Result<Framebuffer, OutOfMemory> {
        let (w, h) = self.pixel_size();
        self.reshaped(w, h, k.max(1))
    }

    /// The size in pixels (the samples' size divided by the scale).
    pub fn pixel_size(&self) -> (i32, i32) {
        (self.width / self.scale, self.height / self.scale)
    }

    /// The same framebuffer with an accumulation buffer (when `accum_bits` > 0).
    pub fn with_accum(self, accum_bits: u32) -> Framebuffer {
        self.try_with_accum(accum_bits)
            .expect("accumulation buffer memory")
    }

    pub fn try_with_accum(mut self, accum_bits: u32) -> Result<Framebuffer, OutOfMemory> {
        if accum_bits > 0 {
            self.accum = zeroed(self.color.len(), [0; 4])?;
        }
        Ok(self)
    }

    /// The same framebuffer with a back colour buffer, drawn to and read from by
    /// default (as a double-buffered context starts, spec 4.2.1 and 4.3.2).
    pub fn double_buffered(self) -> Framebuffer {
        self.try_double_buffered().expect("back buffer memory")
    }

    pub fn try_double_buffered(self) -> Result<Framebuffer, OutOfMemory> {
        let back = zeroed(self.color.len(), [0; 4])?;
        Ok(self.double_buffered_with(back))
    }

    /// With `back` (of the colour buffer's length) as the back buffer.
    pub fn double_buffered_with(mut self, back: Vec<Rgba8>) -> Framebuffer {
        self.back = back;
        self.draw = DrawBuffers {
            front: false,
            back: true,
        };
        self.read_back = true;
        self
    }

    /// The channels of a colour write mask this colour buffer stores (`channels`).
    pub fn writable(&self, mask: [bool; 4]) -> [bool; 4] {
        std::array::from_fn(|i| mask[i] && self.channels[i])
    }

    pub fn has_back(&self) -> bool {
        !self.back.is_empty()
    }

    pub fn has_accum(&self) -> bool {
        !self.accum.is_empty()
    }

    /// A framebuffer of a new size in pixels with the same buffers, samples and
    /// selections (contents lost). Or OutOfMemory, with nothing kept allocated.
    pub fn resized(&self, width: i32, height: i32) -> Result<Framebuffer, OutOfMemory> {
        self.reshaped(width, height, self.scale)
    }

    fn reshaped(&self, width: i32, height: i32, k: i32) -> Result<Framebuffer, OutOfMemory> {
        let mut fb = Framebuffer::try_new(
            width.saturating_mul(k),
            height.saturating_mul(k),
            self.depth_bits,
            self.stencil_bits,
        )?
        .try_with_accum(self.has_accum() as u32)?;
        fb.scale = k;
        if self.has_back() {
            fb = fb.try_double_buffered()?;
        }
        fb.draw = self.draw;
        fb.read_back = self.read_back;
        fb.channels = self.channels;
        Ok(fb)
    }

    /// The multisample resolve (spec 3.2.1: the colour a multisample pixel shows is
    /// the mean of its samples): a single-sample framebuffer of the pixel size, each
    /// colour buffer the rounded mean of each pixel's samples, depth and stencil the
    /// pixel's first sample (as Mesa resolves them). Selections are kept; no
    /// accumulation buffer. Reads, blits and presentation go through this.
    pub fn resolved(&self) -> Framebuffer {
        self.resolve(true, [true; 3])
    }

    /// `resolved`, with the front colour buffer alone (what a window shows).
    pub fn resolved_front(&self) -> Framebuffer {
        self.resolve(false, [true; 3])
    }

    /// `resolved` where only the buffers `[colour, depth, stencil]` marked need their
    /// values (a blit's): of 2 × 2 samples a pixel, the others are left zero (and
    /// their memory untouched); of another grid every buffer is resolved.
    pub fn resolved_parts(&self, parts: [bool; 3]) -> Framebuffer {
        self.resolve(true, parts)
    }

    fn resolve(&self, all: bool, parts: [bool; 3]) -> Framebuffer {
        let k = self.scale.max(1);
        let (w, h) = self.pixel_size();
        let (depth_bits, stencil_bits) = if all {
            (self.depth_bits, self.stencil_bits)
        } else {
            (0, 0)
        };
        let mut out = Framebuffer::new(w, h, depth_bits, stencil_bits);
        if all && self.has_back() {
            out = out.double_buffered();
        }
        out.draw = self.draw;
        out.read_back = self.read_back;
        if k == 2 && w > 0 && h > 0 {
            self.resolve_2x2(&mut out, parts);
            return out;
        }
        let m = (k * k) as u32;
        let mean = |buf: &[Rgba8], x: i32, y: i32| -> Rgba8 {
            let mut sum = [0u32; 4];
            for sy in 0..k {
                for sx in 0..k {
                    let p = buf[self.index(x * k + sx, y * k + sy)];
                    for c in 0..4 {
                        sum[c] += p[c] as u32;
                    }
                }
            }
            sum.map(|s| ((s + m / 2) / m) as u8)
        };
        for y in 0..h {
            for x in 0..w {
                let (i, first) = (out.index(x, y), self.index(x * k, y * k));
                out.color[i] = mean(&self.color, x, y);
                if !out.back.is_empty() {
                    out.back[i] = mean(&self.back, x, y);
                }
                if !out.depth.is_empty() {
                    out.depth[i] = self.depth[first];
                }
                if !out.stencil.is_empty() {
                    out.stencil[i] = self.stencil[first];
                }
            }
        }
        out
    }

    /// `resolve` of 2 × 2 samples a pixel into `out` (of the pixel size, with the
    /// buffers to fill), a row of pixels from two rows of samples, rows in parallel:
    /// the same values as the general loop.
    fn resolve_2x2(&self, out: &mut Framebuffer, [color, depth, stencil]: [bool; 3]) {
        let (w, sw) = (out.width as usize, self.width as usize);
        fn mean_rows(src: &[Rgba8], dst: &mut [Rgba8], w: usize, sw: usize) {
            dst.par_chunks_mut(w).enumerate().for_each(|(y, row)| {
                let (r0, r1) = src[2 * y * sw..(2 * y + 2) * sw].split_at(sw);
                // Channels 0, 2 and 1, 3 summed in the 16-bit halves of a word (4
                // samples of 8 bits and the rounding fit in 10 bits).
                const EVEN: u32 = 0x00ff_00ff;
                let word = |p: Rgba8| u32::from_le_bytes(p);
                for (x, p) in row.iter_mut().enumerate() {
                    let [a, b] = [r0[2 * x], r0[2 * x + 1]].map(word);
                    let [c, d] = [r1[2 * x], r1[2 * x + 1]].map(word);
                    let even = (a & EVEN) + (b & EVEN) + (c & EVEN) + (d & EVEN) + 0x0002_0002;
                    let odd = ((a >> 8) & EVEN)
                        + ((b >> 8) & EVEN)
                        + ((c >> 8) & EVEN)
                        + ((d >> 8) & EVEN)
                        + 0x0002_0002;
                    *p = (((even >> 2) & EVEN) | (((odd >> 2) & EVEN) << 8)).to_le_bytes();
                }
            });
        }
        fn first_samples<T: Copy + Send + Sync>(src: &[T], dst: &mut [T], w: usize, sw: usize) {
            dst.par_chunks_mut(w).enumerate().for_each(|(y, row)| {
                let r0 = &src[2 * y * sw..2 * y * sw + sw];
                for (x, p) in row.iter_mut().enumerate() {
                    *p = r0[2 * x];
                }
            });
        }
        // The samples of every row a buffer must hold to be read (else it is left).
        let n = 2 * out.height as usize * sw;
        crate::raster::in_pool(|| {
            if color && self.color.len() >= n {
                mean_rows(&self.color, &mut out.color, w, sw);
            }
            if color && !out.back.is_empty() && self.back.len() >= n {
                mean_rows(&self.back, &mut out.back, w, sw);
            }
            if depth && !out.depth.is_empty() && self.depth.len() >= n {
                first_samples(&self.depth, &mut out.depth, w, sw);
            }
            if stencil && !out.stencil.is_empty() && self.stencil.len() >= n {
                first_samples(&self.stencil, &mut out.stencil, w, sw);
            }
        });
    }

    /// Exchange the front and back buffers (a swap of a double-buffered drawable).
    pub fn swap(&mut self) {
        if self.has_back() {
            std::mem::swap(&mut self.color, &mut self.back);
        }
    }

    /// The colour buffer reads take (glReadBuffer).
    pub fn read_buffer(&self) -> &[Rgba8] {
        if self.read_back && self.has_back() {
            &self.back
        } else {
            &self.color
        }
    }

    /// Largest depth value: the depth buffer holds unsigned integers of depth_bits bits.
    pub fn depth_max(&self) -> u32 {
        match self.depth_bits {
            0 => 0,
            32.. => u32::MAX,
            b => (1u32 << b) - 1,
        }
    }

    #[inline(always)]
    pub fn index(&self, x: i32, y: i32) -> usize {
        y as usize * self.width as usize + x as usize
    }

    /// Every band of 64 rows with its buffers, bottom first, in an order rayon can
    /// split; band `i` covers window rows from i·64, tile column `tx` of it columns
    /// from tx·64.
    pub fn bands_mut(&mut self) -> Vec<Band<'_>> {
        let (width, height) = (self.width.max(0), self.height.max(0));
        let rows = TILE * width as usize;
        let chunk = rows.max(1);
        let mut depth = self.depth.chunks_mut(chunk);
        let mut stencil = self.stencil.chunks_mut(chunk);
        // The draw buffers: the first in `color`, the back one in `color2` when both.
        let back = self.draw.back && !self.back.is_empty();
        let (mut first, mut second) = match (self.draw.front, back) {
            (true, true) => (self.color.chunks_mut(chunk), self.back.chunks_mut(chunk)),
            (true, false) => (self.color.chunks_mut(chunk), [].chunks_mut(chunk)),
            (false, true) => (self.back.chunks_mut(chunk), [].chunks_mut(chunk)),
            (false, false) => ([].chunks_mut(chunk), [].chunks_mut(chunk)),
        };
        (0..self.tiles_y)
            .map(|i| Band {
                y0: (i * TILE) as i32,
                y1: (((i + 1) * TILE) as i32).min(height),
                width,
                color: first.next().unwrap_or(&mut []),
                color2: second.next().unwrap_or(&mut []),
                depth: depth.next().unwrap_or(&mut []),
                stencil: stencil.next().unwrap_or(&mut []),
            })
            .collect()
    }

    /// glClear on the rectangle `op.rect` = [x0, y0, x1, y1) (already clipped).
    pub fn clear(&mut self, op: &ClearOp) {
        let tiles_x = self.tiles_x;
        self.bands_mut().into_par_iter().for_each(|mut b| {
            for tx in 0..tiles_x {
                b.tile(tx).clear(op);
            }
        });
    }

    /// Colour of the rectangle [x, x+w) × [y, y+h) of the read buffer (clipped to the
    /// buffer by the caller), bottom row first.
    pub fn read_color(&self, x: i32, y: i32, w: i32, h: i32) -> Vec<Rgba8> {
        let mut out = Vec::with_capacity((w.max(0) * h.max(0)) as usize);
        let buf = self.read_buffer();
        for yy in y..y + h {
            let start = self.index(x, yy);
            out.extend_from_slice(&buf[start..start + w.max(0) as usize]);
        }
        out
    }

    /// `out.len()` pixels of read-buffer row `y` from column `x` (inside the buffer).
    pub fn read_color_row(&self, x: i32, y: i32, out: &mut [Rgba8]) {
        let start = self.index(x, y);
        out.copy_from_slice(&self.read_buffer()[start..start + out.len()]);
    }

    /// One row of colour, left to right, into `row` (length `width`).
    pub fn color_row(&self, y: i32, row: &mut [Rgba8]) {
        let start = self.index(0, y);
        row.copy_from_slice(&self.color[start..start + row.len()]);
    }

    /// The first `w` pixels of front-buffer row `y` as runs of contiguous pixels:
    /// (x of the run's first pixel, its pixels). A row is one run.
    pub fn color_runs(&self, y: i32, w: usize) -> impl Iterator<Item = (usize, &[Rgba8])> {
        let start = self.index(0, y);
        std::iter::once((0, &self.color[start..start + w]))
    }

    /// Overwrite one row of colour from `row` (length `width`).
    pub fn set_color_row(&mut self, y: i32, row: &[Rgba8]) {
        let start = self.index(0, y);
        self.color[start..start + row.len()].copy_from_slice(row);
    }

    pub fn read_depth(&self, x: i32, y: i32, w: i32, h: i32) -> Vec<u32> {
        let mut out = Vec::with_capacity((w.max(0) * h.max(0)) as usize);
        for yy in y..y + h {
            for xx in x..x + w {
                out.push(if self.depth.is_empty() {
                    0
                } else {
                    self.depth[self.index(xx, yy)]
                });
            }
        }
        out
    }

    pub fn read_stencil(&self, x: i32, y: i32, w: i32, h: i32) -> Vec<u8> {
        let mut out = Vec::with_capacity((w.max(0) * h.max(0)) as usize);
        for yy in y..y + h {
            for xx in x..x + w {
                out.push(if self.stencil.is_empty() {
                    0
                } else {
                    self.stencil[self.index(xx, yy)]
                });
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_round_trip_across_tiles() {
        let mut fb = Framebuffer::new(130, 70, 24, 8);
        let row: Vec<Rgba8> = (0..130).map(|i| [i as u8, 1, 2, 3]).collect();
        fb.set_color_row(69, &row);
        let mut back = vec![[0; 4]; 130];
        fb.color_row(69, &mut back);
        assert_eq!(row, back);
        assert_eq!(fb.read_color(129, 69, 1, 1)[0], [129, 1, 2, 3]);
    }

    #[test]
    fn scissored_clear_touches_only_its_rectangle() {
        let mut fb = Framebuffer::new(100, 100, 24, 8);
        fb.clear(&ClearOp {
            rect: [10, 20, 70, 90],
            color: Some(([9, 9, 9, 9], [true, false, true, true])),
            depth: Some(5),
            stencil: Some((0xff, 0x0f)),
        });
        assert_eq!(fb.read_color(10, 20, 1, 1)[0], [9, 0, 9, 9]);
        assert_eq!(fb.read_color(9, 20, 1, 1)[0], [0, 0, 0, 0]);
        assert_eq!(fb.read_color(69, 89, 1, 1)[0], [9, 0, 9, 9]);
        assert_eq!(fb.read_color(70, 89, 1, 1)[0], [0; 4]);
        assert_eq!(fb.read_depth(50, 50, 1, 1)[0], 5);
        assert_eq!(fb.read_stencil(50, 50, 1, 1)[0], 0x0f);
    }

    #[test]
    fn double_buffering_draws_the_selected_buffers_and_swaps() {
        let mut fb = Framebuffer::new(8, 8, 0, 0).double_buffered();
        assert!(fb.has_back() && fb.read_back);
        let op = |c: u8| ClearOp {
            rect: [0, 0, 8, 8],
            color: Some(([c; 4], [true; 4])),
            depth: None,
            stencil: None,
        };
        fb.clear(&op(1));
        assert_eq!(
            (fb.color[0], fb.back[0]),
            ([0; 4], [1; 4]),
            "back by default"
        );
        fb.draw = DrawBuffers {
            front: true,
            back: true,
        };
        fb.clear(&op(2));
        assert_eq!((fb.color[0], fb.back[0]), ([2; 4], [2; 4]));
        fb.draw = DrawBuffers {
            front: false,
            back: false,
        };
        fb.clear(&op(3));
        assert_eq!((fb.color[0], fb.back[0]), ([2; 4], [2; 4]), "NONE");
        fb.draw.back = true;
        fb.clear(&op(4));
        fb.swap();
        assert_eq!((fb.color[0], fb.back[0]), ([4; 4], [2; 4]));
        assert_eq!(
            fb.read_color(0, 0, 1, 1)[0],
            [2; 4],
            "reads the back buffer"
        );
        let r = fb.resized(16, 4).unwrap();
        assert!(r.has_back() && r.draw == fb.draw && r.width == 16);
    }

    #[test]
    fn a_multisample_framebuffer_resolves_to_the_mean_of_its_samples() {
        let mut fb = Framebuffer::new(3, 2, 24, 8)
            .double_buffered()
            .with_scale(2);
        assert_eq!((fb.width, fb.height, fb.pixel_size()), (6, 4, (3, 2)));
        assert!(fb.has_back() && fb.read_back);
        // Pixel (1, 0): 3 of its 4 samples white; its first sample has depth 7.
        for (x, y) in [(2, 0), (3, 0), (2, 1)] {
            let i = fb.index(x, y);
            fb.back[i] = [255; 4];
        }
        let (first, other) = (fb.index(2, 0), fb.index(3, 1));
        fb.depth[first] = 7;
        fb.depth[other] = 9;
        fb.stencil[first] = 3;
        let r = fb.resolved();
        assert_eq!((r.width, r.height, r.scale), (3, 2, 1));
        assert!(r.read_back && r.has_back());
        assert_eq!(r.read_color(0, 0, 3, 1), [[0; 4], [191; 4], [0; 4]]);
        assert_eq!(r.read_depth(1, 0, 1, 1), [7]);
        assert_eq!(r.read_stencil(1, 0, 1, 1), [3]);
        // What a window shows: the front buffer alone.
        let f = fb.resolved_front();
        assert!(!f.has_back() && f.depth.is_empty() && f.width == 3);
        // A resize keeps the samples.
        assert_eq!(fb.resized(5, 5).unwrap().width, 10);
    }

    #[test]
    fn the_2x2_resolve_rounds_each_channels_mean() {
        let mut fb = Framebuffer::new(5, 3, 24, 8).with_scale(2);
        let mut seed = 12345u32;
        for p in fb.color.iter_mut() {
            for c in p.iter_mut() {
                seed = seed.wrapping_mul(1_103_515_245).wrapping_add(12_345);
                *c = (seed >> 16) as u8;
            }
        }
        fb.color[0] = [255; 4];
        fb.color[1] = [255; 4];
        fb.color[10] = [255; 4];
        fb.color[11] = [255; 4];
        let r = fb.resolved();
        for y in 0..3 {
            for x in 0..5 {
                let want: Rgba8 = std::array::from_fn(|c| {
                    let s: u32 = [(0, 0), (1, 0), (0, 1), (1, 1)]
                        .iter()
                        .map(|&(sx, sy)| fb.color[fb.index(2 * x + sx, 2 * y + sy)][c] as u32)
                        .sum();
                    ((s + 2) / 4) as u8
                });
                assert_eq!(r.read_color(x, y, 1, 1)[0], want, "pixel ({x}, {y})");
            }
        }
        assert_eq!(r.read_color(0, 0, 1, 1)[0], [255; 4]);
        // A blit of colour alone leaves depth unresolved.
        fb.depth[0] = 9;
        assert_eq!(fb.resolved_parts([true, false, false]).depth[0], 0);
        assert_eq!(fb.resolved_parts([false, true, false]).depth[0], 9);
    }
}
