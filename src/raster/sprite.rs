//! Point sprites (ARB_point_sprite, spec 3.3.1 as the extension amends it): with
//! GL_POINT_SPRITE_ARB enabled a point, smooth or not, is the square of side `size`
//! centred at its exact window position, a fragment for each pixel whose centre lies
//! inside (centres on the left and bottom sides in, as the triangle fill rule decides
//! them). Every fragment takes the vertex's data, except that each unit with
//! GL_COORD_REPLACE_ARB gets the sprite's own coordinates
//!   s = ½ + (x_f + ½ − x_w) / size,  t = ½ − (y_f + ½ − y_w) / size,  r = 0, q = 1,
//! s running left to right and t top to bottom. Their window-space derivatives are
//! ∂s/∂x = 1/size and ∂t/∂y = −1/size, so the level of detail is that of a quad of the
//! same size (λ = log2(texture size / point size)), as llvmpipe computes it.

use super::setup::{in_tile, intersect, pixels_from, snap, tex_coords};
use super::{DrawState, NATTR, WinVertex};
use crate::fragment::texturing::TexCoord;
use crate::framebuffer::{TILE, TileMut};
use crate::state::MAX_TEXTURE_UNITS;

pub struct Sprite {
    pub bbox: [i32; 4],
    v: WinVertex,
    size: f32,
    /// The units whose s, t the sprite replaces.
    replace: [bool; MAX_TEXTURE_UNITS],
    units: usize,
}

impl Sprite {
    /// The sprite of side `size` at `v`; None when no pixel centre is inside it.
    pub fn setup(
        v: &WinVertex,
        size: f32,
        replace: [bool; MAX_TEXTURE_UNITS],
        state: &DrawState,
    ) -> Option<Sprite> {
        let (x0, x1) = span(v.x, size)?;
        let (y0, y1) = span(v.y, size)?;
        let bbox = intersect([x0, y0, x1, y1], state.clip_rect);
        if bbox[0] >= bbox[2] || bbox[1] >= bbox[3] {
            return None;
        }
        Some(Sprite {
            bbox,
            v: *v,
            size,
            replace,
            units: state.texturing.coord_units(),
        })
    }

    pub fn rasterize(&self, tile: &mut TileMut<'_>, state: &DrawState) {
        let Some(r) = in_tile(self.bbox, tile) else {
            return;
        };
        let a = &self.v.attr;
        let primary = [a[0], a[1], a[2], a[3]];
        let zero = [0.0f32; NATTR];
        // The vertex's own coordinates (after the divide by q) on units not replaced.
        let mut tc = [TexCoord::default(); MAX_TEXTURE_UNITS];
        tex_coords(self.units, a, &zero, &zero, &mut tc);
        let inv = 1.0 / self.size;
        for (u, c) in tc.iter_mut().enumerate().take(self.units) {
            if self.replace[u] {
                *c = TexCoord {
                    r: 0.0,
                    ds: [inv, 0.0],
                    dt: [0.0, -inv],
                    ..TexCoord::default()
                };
            }
        }
        // The derivatives are the same at every fragment: one λ per unit.
        let lambdas = state.texturing.lambdas(&tc);
        let zi = crate::fragment::depth_value(self.v.z, state.depth_max);
        let (xw, yw) = (self.v.x, self.v.y);
        // A row at a time (a row of the tile, at most TILE fragments): the texturing
        // span stages with the sprite's coordinates, colour sum and fog, then the
        // fragment operations over the row.
        let n = (r[2] - r[0]).clamp(0, TILE as i32) as usize;
        let zs = [zi; TILE];
        let mut colors = [[0.0f32; 4]; TILE];
        let mut ss = [0.0f32; TILE];
        for (i, s) in ss[..n].iter_mut().enumerate() {
            *s = 0.5 + ((r[0] + i as i32) as f32 + 0.5 - xw) * inv;
        }
        for y in r[1]..r[3] {
            let t = 0.5 - (y as f32 + 0.5 - yw) * inv;
            let row = &mut colors[..n];
            row.fill(primary);
            if self.units > 0 {
                let coords = |u: usize, i: usize| {
                    if self.replace[u] {
                        [ss[i], t, 0.0]
                    } else {
                        [tc[u].s, tc[u].t, tc[u].r]
                    }
                };
                super::units::texture_given(state, coords, &lambdas, row);
            }
            if let Some(sf) = &state.sum_fog {
                row.iter_mut().for_each(|c| *c = sf.apply(*c, a, 1.0));
            }
            let o = tile.offset(r[0], y);
            state.ops.process_span(tile, o, &zs[..n], row);
        }
    }
}

/// The pixels whose centres lie in [c − size/2, c + size/2), a half-open range.
fn span(c: f32, size: f32) -> Option<(i32, i32)> {
    let h = size / 2.0;
    Some(pixels_from(snap(c - h)?, snap(c + h)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_takes_the_centres_inside() {
        // Side 4 at 10: centres 8.5 .. 11.5.
        assert_eq!(span(10.0, 4.0), Some((8, 12)));
        // Side 3 at a pixel corner: the sides fall on centres 8.5 (in) and 11.5 (out).
        assert_eq!(span(10.0, 3.0), Some((8, 11)));
        assert_eq!(span(10.5, 3.0), Some((9, 12)));
        // A side that is not whole: 2.6 at 10 is [8.7, 11.3).
        assert_eq!(span(10.0, 2.6), Some((9, 11)));
        assert_eq!(span(f32::NAN, 2.0), None);
    }
}
