//! What point, line and polygon rasterization reads of the GL state (spec 3.3–3.5),
//! snapshotted into `DrawState`, and the two stipples: the line stipple's counter
//! (3.4.2) and the polygon stipple's window-aligned 32×32 mask (3.5.2).

use crate::state::polygon::{MAX_LINE_WIDTH, MAX_POINT_SIZE};
use crate::state::{MAX_TEXTURE_UNITS, State};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineStipple {
    pub pattern: u16,
    /// The repeat count r in [1, 256].
    pub repeat: u32,
}

impl LineStipple {
    /// Whether fragment number `s` of a line is produced: bit ⌊s / r⌋ mod 16 of p.
    #[inline]
    pub fn bit(&self, s: u32) -> bool {
        (self.pattern >> ((s / self.repeat) % 16)) & 1 != 0
    }
}

/// The rasterization parameters of points, lines and polygons.
#[derive(Clone, Debug)]
pub struct PrimRaster {
    pub point_smooth: bool,
    /// With GL_POINT_SPRITE_ARB on, each unit's GL_COORD_REPLACE_ARB.
    pub point_sprite: Option<[bool; MAX_TEXTURE_UNITS]>,
    /// Width of aliased lines: rounded to an integer in [1, MAX] (3.4.2).
    pub line_width: i32,
    /// Width of antialiased lines, clamped to the supported range.
    pub smooth_line_width: f32,
    pub line_smooth: bool,
    /// None when stippling is off (or the pattern is all ones: nothing to mask).
    pub line_stipple: Option<LineStipple>,
    /// None when polygon stippling is off.
    pub polygon_stipple: Option<[u32; 32]>,
}

impl Default for PrimRaster {
    fn default() -> Self {
        PrimRaster::new(&State::default())
    }
}

impl PrimRaster {
    pub fn new(s: &State) -> PrimRaster {
        let l = &s.lines;
        PrimRaster {
            point_smooth: s.points.smooth,
            point_sprite: s.points.sprite.then_some(s.points.coord_replace),
            // Mesa rounds halves up for lines (2.5 draws as 3, measured).
            line_width: (l.width.round().clamp(1.0, MAX_LINE_WIDTH)) as i32,
            smooth_line_width: l.width.clamp(1.0, MAX_LINE_WIDTH),
            line_smooth: l.smooth,
            line_stipple: (l.stipple && l.stipple_pattern != 0xffff).then_some(LineStipple {
                pattern: l.stipple_pattern,
                repeat: l.stipple_repeat,
            }),
            polygon_stipple: s.polygon.stipple.then_some(s.polygon_stipple.rows),
        }
    }

    /// Whether the polygon stipple lets the fragment at window (x, y) through.
    #[inline]
    pub fn polygon_stipple_bit(rows: &[u32; 32], x: i32, y: i32) -> bool {
        (rows[y.rem_euclid(32) as usize] >> (31 - x.rem_euclid(32))) & 1 != 0
    }
}

/// The width of an aliased point of derived size `size`: rounded to the nearest integer,
/// halves down as llvmpipe does (3.5 draws 3 pixels wide, measured), at least 1.
pub fn aliased_point_width(size: f32) -> i32 {
    let fixed = (size.clamp(0.0, MAX_POINT_SIZE) * 256.0).round() as i32;
    ((fixed + 127) >> 8).max(1)
}

/// The diameter of an antialiased point, within the supported range.
pub fn smooth_point_diameter(size: f32) -> f32 {
    if size.is_nan() {
        1.0
    } else {
        size.clamp(1.0, MAX_POINT_SIZE)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stipple_bit_repeats_each_bit_r_times() {
        let s = LineStipple {
            pattern: 0b0110,
            repeat: 2,
        };
        let bits: Vec<bool> = (0..8).map(|i| s.bit(i)).collect();
        assert_eq!(bits, [false, false, true, true, true, true, false, false]);
        // The pattern repeats after 16 bits of r fragments each.
        assert!(s.bit(32 + 2));
    }

    #[test]
    fn point_width_rounds_halves_down() {
        assert_eq!(aliased_point_width(0.2), 1);
        assert_eq!(aliased_point_width(2.4), 2);
        assert_eq!(aliased_point_width(2.5), 2);
        assert_eq!(aliased_point_width(2.6), 3);
        assert_eq!(aliased_point_width(3.5), 3);
        assert_eq!(aliased_point_width(1e9), 255);
    }

    #[test]
    fn polygon_stipple_wraps_window_coordinates() {
        let mut rows = [0u32; 32];
        rows[1] = 1 << 31; // pixel (0, 1)
        assert!(PrimRaster::polygon_stipple_bit(&rows, 0, 1));
        assert!(PrimRaster::polygon_stipple_bit(&rows, 32, 33));
        assert!(PrimRaster::polygon_stipple_bit(&rows, -32, -31));
        assert!(!PrimRaster::polygon_stipple_bit(&rows, 1, 1));
    }
}
