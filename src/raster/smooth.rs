//! Antialiased points and lines (spec 3.3.1, 3.4.2): a fragment for every pixel square the
//! primitive's region touches, its coverage multiplied into alpha (3.11), so that
//! blending makes the edges soft. Points take the exact area of the disc in the pixel
//! square. Lines take the approximation spec 3.2 allows and llvmpipe uses (measured to
//! within 1/255): a ramp of one pixel across each side and each end of the rectangle,
//! 1 − clamp(distance outside the rectangle + ½), side and end ramps multiplied.

use super::setup::{in_tile, intersect, tex_coords};
use super::stipple::LineStipple;
use super::{ATTR_COLOR, DrawState, NATTR, WinVertex};
use crate::fragment::texturing::TexCoord;
use crate::framebuffer::TileMut;
use crate::state::MAX_TEXTURE_UNITS;

/// The region whose intersection with each pixel square is the coverage.
enum Shape {
    /// A disc of radius r centred at (cx, cy): a smooth point.
    Disc { cx: f64, cy: f64, r: f64 },
    /// A rectangle of half-width `hw` around the segment from `a` along the unit
    /// direction `d`, made of the stretches [s0, s1] (distances from `a`) that the line
    /// stipple produces: a smooth line.
    Rect {
        a: [f64; 2],
        d: [f64; 2],
        len: f64,
        hw: f64,
        runs: Vec<[f64; 2]>,
    },
}

pub struct Smooth {
    pub bbox: [i32; 4],
    shape: Shape,
    v: [WinVertex; 2],
    flat: Option<[f32; 4]>,
    units: usize,
}

/// Pixels within `r` of the region [x0, x1] × [y0, y1], confined to the clip rectangle.
fn region_bbox(x0: f64, y0: f64, x1: f64, y1: f64, clip: [i32; 4]) -> [i32; 4] {
    intersect(
        [
            x0.floor() as i32,
            y0.floor() as i32,
            x1.floor() as i32 + 1,
            y1.floor() as i32 + 1,
        ],
        clip,
    )
}

/// Window coordinates past which nothing is drawn (the clipper keeps them far inside).
const MAX_COORD: f32 = (1 << 22) as f32;

fn usable(v: &WinVertex) -> bool {
    v.x.is_finite() && v.y.is_finite() && v.x.abs() < MAX_COORD && v.y.abs() < MAX_COORD
}

impl Smooth {
    /// A smooth point of diameter `diameter` at `v`.
    pub fn point(v: &WinVertex, diameter: f32, state: &DrawState) -> Option<Smooth> {
        if !usable(v) {
            return None;
        }
        let (cx, cy, r) = (v.x as f64, v.y as f64, diameter as f64 / 2.0);
        let bbox = region_bbox(cx - r, cy - r, cx + r, cy + r, state.clip_rect);
        (bbox[0] < bbox[2] && bbox[1] < bbox[3]).then(|| Smooth {
            bbox,
            shape: Shape::Disc { cx, cy, r },
            v: [*v, *v],
            flat: None,
            units: state.texturing.coord_units(),
        })
    }

    /// A smooth line of `width`, stippled by `stipple` from counter value `s0`: each
    /// one-pixel-long piece of the line is kept or dropped by its bit (3.4.2). Returns
    /// the primitive (None when nothing is visible) and the number of pieces, by which
    /// the stipple counter advances.
    pub fn line(
        v: [&WinVertex; 2],
        width: f32,
        flat: Option<[f32; 4]>,
        state: &DrawState,
        stipple: Option<(LineStipple, u32)>,
    ) -> (Option<Smooth>, u32) {
        if !usable(v[0]) || !usable(v[1]) {
            return (None, 0);
        }
        let a = [v[0].x as f64, v[0].y as f64];
        let (dx, dy) = (v[1].x as f64 - a[0], v[1].y as f64 - a[1]);
        let len = (dx * dx + dy * dy).sqrt();
        if len == 0.0 {
            return (None, 0);
        }
        let pieces = len.ceil() as u32;
        let runs: Vec<[f64; 2]> = match stipple {
            None => vec![[0.0, len]],
            Some((st, s0)) => {
                let mut runs: Vec<[f64; 2]> = Vec::new();
                for k in 0..pieces {
                    if !st.bit(s0.wrapping_add(k)) {
                        continue;
                    }
                    let (a, b) = (k as f64, ((k + 1) as f64).min(len));
                    match runs.last_mut() {
                        Some(r) if r[1] == a => r[1] = b,
                        _ => runs.push([a, b]),
                    }
                }
                runs
            }
        };
        if runs.is_empty() {
            return (None, pieces);
        }
        let hw = width as f64 / 2.0;
        let ext = hw + 1.0;
        let (b0, b1) = (v[1].x as f64, v[1].y as f64);
        let bbox = region_bbox(
            a[0].min(b0) - ext,
            a[1].min(b1) - ext,
            a[0].max(b0) + ext,
            a[1].max(b1) + ext,
            state.clip_rect,
        );
        if bbox[0] >= bbox[2] || bbox[1] >= bbox[3] {
            return (None, pieces);
        }
        let s = Smooth {
            bbox,
            shape: Shape::Rect {
                a,
                d: [dx / len, dy / len],
                len,
                hw,
                runs,
            },
            v: [*v[0], *v[1]],
            flat,
            units: state.texturing.coord_units(),
        };
        (Some(s), pieces)
    }

    /// Coverage of pixel (x, y) and the parameter t along the primitive of its centre.
    fn coverage(&self, x: i32, y: i32) -> (f32, f32) {
        let (px, py) = (x as f64, y as f64);
        match &self.shape {
            Shape::Disc { cx, cy, r } => (disc_coverage(*cx, *cy, *r, px, py) as f32, 0.0),
            Shape::Rect {
                a,
                d,
                len,
                hw,
                runs,
            } => {
                let (cx, cy) = (px + 0.5 - a[0], py + 0.5 - a[1]);
                let along = cx * d[0] + cy * d[1];
                let across = -cx * d[1] + cy * d[0];
                // A pixel square reaches at most √½ from its centre.
                const REACH: f64 = std::f64::consts::FRAC_1_SQRT_2;
                if across.abs() > hw + REACH || along < -REACH || along > len + REACH {
                    return (0.0, 0.0);
                }
                // The runs are in order along the line: visit those within reach.
                let first = runs.partition_point(|r| r[1] < along - REACH);
                let mut c = 0.0;
                for r in runs[first..].iter().take_while(|r| r[0] <= along + REACH) {
                    c += rect_coverage(*a, *d, *hw, *r, px, py);
                }
                (c.min(1.0) as f32, (along / len).clamp(0.0, 1.0) as f32)
            }
        }
    }

    pub fn rasterize(&self, tile: &mut TileMut<'_>, state: &DrawState) {
        let Some(r) = in_tile(self.bbox, tile) else {
            return;
        };
        let nattr = state.nattr();
        let zero = [0.0f32; NATTR];
        let mut tc = [TexCoord::default(); MAX_TEXTURE_UNITS];
        let mut n = [0.0f32; NATTR];
        let [a, b] = &self.v;
        for y in r[1]..r[3] {
            for x in r[0]..r[2] {
                let (cov, t) = self.coverage(x, y);
                if cov <= 0.0 {
                    continue;
                }
                // Equation 3.4: perspective-correct weight of the second end.
                let (wa, wb) = (a.inv_w * (1.0 - t), b.inv_w * t);
                let tp = if wa + wb != 0.0 { wb / (wa + wb) } else { t };
                for (k, nk) in n.iter_mut().enumerate().take(nattr) {
                    *nk = a.attr[k] + tp * (b.attr[k] - a.attr[k]);
                }
                let c = ATTR_COLOR;
                let color = self.flat.unwrap_or([n[c], n[c + 1], n[c + 2], n[c + 3]]);
                let color = if self.units > 0 {
                    tex_coords(self.units, &n, &zero, &zero, &mut tc);
                    state.texturing.apply(color, &tc)
                } else {
                    color
                };
                let mut color = match &state.sum_fog {
                    Some(sf) => sf.apply(color, &n, 1.0),
                    None => color,
                };
                // Coverage applies last, after fog (spec 3.11).
                color[3] *= cov;
                let z = a.z + t * (b.z - a.z);
                let zi = crate::fragment::depth_value(z, state.depth_max);
                state.fragment(tile, x, y, zi, color);
            }
        }
    }
}

/// Area of the disc ∩ the unit square at (px, py): exact 1 or 0 away from the rim,
/// else the integral over x of the chord inside the square (midpoint rule).
fn disc_coverage(cx: f64, cy: f64, r: f64, px: f64, py: f64) -> f64 {
    let (nx, ny) = ((cx.clamp(px, px + 1.0) - cx), (cy.clamp(py, py + 1.0) - cy));
    if nx * nx + ny * ny >= r * r {
        return 0.0;
    }
    let fx = (px - cx).abs().max((px + 1.0 - cx).abs());
    let fy = (py - cy).abs().max((py + 1.0 - cy).abs());
    if fx * fx + fy * fy <= r * r {
        return 1.0;
    }
    const STEPS: usize = 64;
    let mut area = 0.0;
    for i in 0..STEPS {
        let u = px + (i as f64 + 0.5) / STEPS as f64 - cx;
        let h2 = r * r - u * u;
        if h2 <= 0.0 {
            continue;
        }
        let h = h2.sqrt();
        area += ((cy + h).min(py + 1.0) - (cy - h).max(py)).max(0.0);
    }
    area / STEPS as f64
}

/// Coverage of the pixel at (px, py) by the rectangle around stretch [s0, s1] of the
/// segment: one-pixel ramps on the pixel centre's distance across the line and past
/// the stretch's ends.
fn rect_coverage(a: [f64; 2], d: [f64; 2], hw: f64, run: [f64; 2], px: f64, py: f64) -> f64 {
    let (cx, cy) = (px + 0.5 - a[0], py + 0.5 - a[1]);
    let along = cx * d[0] + cy * d[1];
    let across = -cx * d[1] + cy * d[0];
    let ramp = |v: f64| v.clamp(0.0, 1.0);
    ramp(hw + 0.5 - across.abs()) * ramp(0.5 + along - run[0]) * ramp(0.5 + run[1] - along)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn disc_coverage_is_area() {
        // A disc of diameter 1 at a pixel centre covers π/4 of it.
        let c = disc_coverage(0.5, 0.5, 0.5, 0.0, 0.0);
        assert!((c - std::f64::consts::FRAC_PI_4).abs() < 2e-3, "{c}");
        assert_eq!(disc_coverage(0.5, 0.5, 3.0, 0.0, 0.0), 1.0);
        assert_eq!(disc_coverage(0.5, 0.5, 0.5, 2.0, 0.0), 0.0);
    }

    #[test]
    fn rect_coverage_ramps_over_a_pixel() {
        // A horizontal line of width 2 along y = 20.5 covers half of rows 19 and 21.
        let (a, d) = ([0.0, 20.5], [1.0, 0.0]);
        let run = [0.0, 10.0];
        assert!((rect_coverage(a, d, 1.0, run, 3.0, 20.0) - 1.0).abs() < 1e-12);
        assert!((rect_coverage(a, d, 1.0, run, 3.0, 19.0) - 0.5).abs() < 1e-12);
        assert!((rect_coverage(a, d, 1.0, run, 3.0, 21.0) - 0.5).abs() < 1e-12);
        assert_eq!(rect_coverage(a, d, 1.0, run, 3.0, 22.0), 0.0);
        // The end at x = 10 cuts pixel 9 fully in, pixel 10 out.
        assert!((rect_coverage(a, d, 1.0, run, 9.0, 20.0) - 1.0).abs() < 1e-12);
        assert_eq!(rect_coverage(a, d, 1.0, run, 10.0, 20.0), 0.0);
    }
}
