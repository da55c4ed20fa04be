//! Pixel rectangles as primitives (spec 3.6.4 "Conversion to Fragments", 3.7, 4.3.1):
//! the fragments of glDrawPixels, glCopyPixels and glBitmap. The command has unpacked
//! and transferred the groups; this primitive maps each window pixel of its rectangle
//! back to the group that covers it (the zoom), and sends the fragment through the
//! per-fragment operations like any other, in submission order with the rest.

use crate::fragment::texturing::TexCoord;
use crate::framebuffer::{TILE, TileMut};
use crate::state::MAX_TEXTURE_UNITS;

use super::DrawState;

/// What each group of the rectangle carries.
pub enum PixelData {
    /// RGBA groups, clamped to [0, 1]; the depth is the raster position's.
    Color(Vec<[f32; 4]>),
    /// Window depths in [0, 1]; the colour is the raster position's.
    Depth(Vec<f32>),
    /// Stencil indices, written straight to the stencil buffer through the write mask
    /// (only the scissor applies, spec 4.3.1).
    Stencil { values: Vec<u8>, write_mask: u8 },
    /// Depth/stencil pairs (EXT_packed_depth_stencil 4.3.1): like stencil indices,
    /// only the scissor applies; the depth is written when the depth mask allows it,
    /// whatever the depth test.
    DepthStencil {
        depth: Vec<f32>,
        stencil: Vec<u8>,
        write_mask: u8,
        depth_write: bool,
    },
    /// A bitmap: a fragment of the raster colour and depth for each set bit.
    Bitmap(Vec<bool>),
}

/// A rectangle of fragments, ready to rasterize.
pub struct PixelRect {
    /// The window pixels covered, already cut by the scissor and the window:
    /// [x0, y0, x1, y1).
    pub rect: [i32; 4],
    /// For each column x0..x1 and row y0..y1, the group's column and row in the image.
    pub cols: Vec<u32>,
    pub rows: Vec<u32>,
    /// Groups per image row.
    pub width: usize,
    pub data: PixelData,
    /// The raster position's colour and window depth (as a depth-buffer value).
    pub color: [f32; 4],
    pub depth: u32,
    /// The raster position's texture coordinates after the divide by q.
    pub tex: [TexCoord; MAX_TEXTURE_UNITS],
    /// The fog coordinate: the raster distance (spec 3.6.4, 3.7).
    pub fog_coord: f32,
}

/// The window columns (or rows) whose centres lie in the zoomed group spans of a row
/// of `n` groups starting at `origin` (spec 3.6.4: a centre inside a group's span, or
/// on its lower boundary, belongs to that group), cut to [lo, hi). Returns the first
/// window coordinate and the group of each coordinate from there. (Mesa rounds the
/// raster position to an integer first, so it differs from this rule when a group
/// edge falls exactly on a pixel centre, e.g. a raster x of 2.5 at zoom 1: measured,
/// Mesa starts at pixel 3, the spec's rule at pixel 2.)
pub fn zoom_span(origin: f32, zoom: f32, n: usize, lo: i32, hi: i32) -> (i32, Vec<u32>) {
    if !(origin.is_finite() && zoom.is_finite()) || zoom == 0.0 || n == 0 {
        return (lo, Vec::new());
    }
    let (origin, zoom) = (origin as f64, zoom as f64);
    let far = origin + zoom * n as f64;
    let (a, b) = if zoom >= 0.0 {
        (origin, far)
    } else {
        (far, origin)
    };
    // Pixels whose centre c = p + ½ satisfies a ≤ c < b.
    let (l, h) = (lo as f64, (hi as f64).max(lo as f64));
    let first = (a - 0.5).ceil().clamp(l, h) as i64;
    let last = (b - 0.5).ceil().clamp(l, h) as i64; // exclusive
    let mut groups = Vec::with_capacity((last - first).max(0) as usize);
    for p in first..last {
        let t = (p as f64 + 0.5 - origin) / zoom;
        // Positive zoom: group ⌊t⌋; negative zoom: the span is (n, n+1] in t, so ⌈t⌉ − 1.
        let g = if zoom > 0.0 {
            t.floor()
        } else {
            t.ceil() - 1.0
        };
        groups.push(g.clamp(0.0, n.saturating_sub(1) as f64) as u32);
    }
    (first as i32, groups)
}

impl PixelRect {
    pub fn rasterize(&self, tile: &mut TileMut<'_>, state: &DrawState) {
        let [rx0, ry0, rx1, ry1] = self.rect;
        let x0 = rx0.max(tile.x0);
        let y0 = ry0.max(tile.y0);
        let x1 = rx1.min(tile.x1);
        let y1 = ry1.min(tile.y1);
        let units = state.texturing.coord_units();
        // Texturing, then fog with the raster distance (Mesa's gallium drivers take a
        // fog coordinate of 0 here instead; measured with linear fog ending below 0).
        // The distance is the same for every fragment, so the factor is computed once,
        // here, and only when fog is on: inside the loop LLVM hoisted both `exp`s out
        // of it unconditionally, on the unset payload of a `None` fog, and memcheck
        // (rightly, libm branches on its argument) reported the uninitialised use.
        let fog = state
            .sum_fog
            .as_ref()
            .and_then(|s| s.fog.as_ref())
            .map(|f| (f, f.factor(self.fog_coord)));
        let shade = |c: [f32; 4]| {
            let c = if units > 0 {
                state.texturing.apply(c, &self.tex)
            } else {
                c
            };
            match fog {
                Some((f, factor)) => f.blend(c, factor),
                None => c,
            }
        };
        // Bitmaps and depth images share one colour: texture it once.
        let fixed = match self.data {
            PixelData::Bitmap(_) | PixelData::Depth(_) => shade(self.color),
            _ => self.color,
        };
        // Colour images and bitmaps without the multisample operations: a row of the
        // tile at a time through the fragment operations' span stages.
        let spans = state.multisample.is_none() && x1 > x0 && (x1 - x0) as usize <= TILE;
        match &self.data {
            PixelData::Color(c) if spans => {
                let n = (x1 - x0) as usize;
                let zs = [self.depth; TILE];
                let mut colors = [[0.0f32; 4]; TILE];
                for y in y0..y1 {
                    let row = self.rows[(y - ry0) as usize] as usize * self.width;
                    for (i, o) in colors[..n].iter_mut().enumerate() {
                        *o = shade(c[row + self.cols[(x0 - rx0) as usize + i] as usize]);
                    }
                    let o = tile.offset(x0, y);
                    state.ops.process_span(tile, o, &zs[..n], &colors[..n]);
                }
                return;
            }
            PixelData::Bitmap(bits) if spans => {
                let zs = [self.depth; TILE];
                let colors = [fixed; TILE];
                for y in y0..y1 {
                    let row = self.rows[(y - ry0) as usize] as usize * self.width;
                    let set = |x: i32| bits[row + self.cols[(x - rx0) as usize] as usize];
                    // Each run of set bits, one span.
                    let mut x = x0;
                    while x < x1 {
                        if !set(x) {
                            x += 1;
                            continue;
                        }
                        let start = x;
                        while x < x1 && set(x) {
                            x += 1;
                        }
                        let n = (x - start) as usize;
                        let o = tile.offset(start, y);
                        state.ops.process_span(tile, o, &zs[..n], &colors[..n]);
                    }
                }
                return;
            }
            _ => {}
        }
        for y in y0..y1 {
            let row = self.rows[(y - ry0) as usize] as usize * self.width;
            for x in x0..x1 {
                let g = row + self.cols[(x - rx0) as usize] as usize;
                let o = tile.offset(x, y);
                match &self.data {
                    PixelData::Color(c) => state.fragment(tile, x, y, self.depth, shade(c[g])),
                    PixelData::Depth(z) => {
                        let zi = (z[g] as f64 * state.depth_max as f64).round() as u32;
                        state.fragment(tile, x, y, zi, fixed);
                    }
                    PixelData::Bitmap(bits) => {
                        if bits[g] {
                            state.fragment(tile, x, y, self.depth, fixed);
                        }
                    }
                    PixelData::Stencil { values, write_mask } => {
                        if let Some(s) = tile.stencil.get_mut(o) {
                            *s = (*s & !write_mask) | (values[g] & write_mask);
                        }
                    }
                    PixelData::DepthStencil {
                        depth,
                        stencil,
                        write_mask,
                        depth_write,
                    } => {
                        if let Some(s) = tile.stencil.get_mut(o) {
                            *s = (*s & !write_mask) | (stencil[g] & write_mask);
                        }
                        if *depth_write && let Some(d) = tile.depth.get_mut(o) {
                            *d = (depth[g] as f64 * state.depth_max as f64).round() as u32;
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_zoom_covers_the_pixels_from_the_raster_position() {
        assert_eq!(zoom_span(10.0, 1.0, 3, 0, 100), (10, vec![0, 1, 2]));
        // 10.4: pixel 10's centre 10.5 is inside; 10.6: the first is pixel 11.
        assert_eq!(zoom_span(10.4, 1.0, 2, 0, 100), (10, vec![0, 1]));
        assert_eq!(zoom_span(10.6, 1.0, 2, 0, 100), (11, vec![0, 1]));
    }

    #[test]
    fn fractional_and_negative_zoom() {
        // Zoom 2.5: group 0 spans [0, 2.5): centres 0.5, 1.5; group 1 [2.5, 5): 2.5..4.5.
        assert_eq!(zoom_span(0.0, 2.5, 2, 0, 100), (0, vec![0, 0, 1, 1, 1]));
        // Zoom −2 from 10: group 0 spans [8, 10), group 1 [6, 8).
        assert_eq!(zoom_span(10.0, -2.0, 2, 0, 100), (6, vec![1, 1, 0, 0]));
        // Zoom 0.5: two groups a pixel; the centre picks the later one.
        assert_eq!(zoom_span(0.0, 0.5, 4, 0, 100), (0, vec![1, 3]));
        // Cut to the window.
        assert_eq!(zoom_span(-2.0, 1.0, 4, 0, 100), (0, vec![2, 3]));
        // Far outside, huge or degenerate: nothing, and no overflow.
        assert!(zoom_span(-1e30, 1.0, 4, 0, 100).1.is_empty());
        assert!(zoom_span(1e30, -1.0, 4, 0, 100).1.is_empty());
        assert!(zoom_span(0.0, f32::NAN, 4, 0, 100).1.is_empty());
        assert!(zoom_span(0.0, 0.0, 4, 0, 100).1.is_empty());
        assert_eq!(zoom_span(0.0, 1e30, 2, 0, 3), (0, vec![0, 0, 0]));
        assert_eq!(zoom_span(50.0, -1e30, 2, 0, 3), (0, vec![0, 0, 0]));
    }
}
