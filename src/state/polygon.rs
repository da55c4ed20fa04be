//! Point, line and polygon rasterization state (tables 6.8–6.10 and the polygon stipple
//! of 6.11), as the POINT_BIT, LINE_BIT, POLYGON_BIT and POLYGON_STIPPLE_BIT groups.

use crate::gl::*;
use crate::state::MAX_TEXTURE_UNITS;

/// Largest point size and line width (aliased and smooth alike), as Mesa reports.
pub const MAX_POINT_SIZE: f32 = 255.0;
pub const MAX_LINE_WIDTH: f32 = 255.0;
/// The step between supported smooth sizes: any size works, so every multiple does.
pub const SIZE_GRANULARITY: f32 = 0.1;

/// Points (table 6.8).
#[derive(Clone, Debug)]
pub struct Points {
    pub size: f32,
    pub smooth: bool,
    pub size_min: f32,
    pub size_max: f32,
    pub fade_threshold: f32,
    /// a, b, c of the distance attenuation 1 / (a + b·d + c·d²).
    pub attenuation: [f32; 3],
    /// GL_POINT_SPRITE_ARB: points are textured squares (ARB_point_sprite).
    pub sprite: bool,
    /// GL_COORD_REPLACE_ARB of each texture unit: its s, t vary across a sprite. Set
    /// through glTexEnv, but point state: POINT_BIT saves it, TEXTURE_BIT does not.
    pub coord_replace: [bool; MAX_TEXTURE_UNITS],
}

impl Default for Points {
    fn default() -> Self {
        Points {
            size: 1.0,
            smooth: false,
            size_min: 0.0,
            size_max: MAX_POINT_SIZE,
            fade_threshold: 1.0,
            attenuation: [1.0, 0.0, 0.0],
            sprite: false,
            coord_replace: [false; MAX_TEXTURE_UNITS],
        }
    }
}

/// Lines (table 6.9).
#[derive(Clone, Debug)]
pub struct Lines {
    pub width: f32,
    pub smooth: bool,
    pub stipple: bool,
    pub stipple_pattern: u16,
    /// The repeat count r, in [1, 256].
    pub stipple_repeat: u32,
}

impl Default for Lines {
    fn default() -> Self {
        Lines {
            width: 1.0,
            smooth: false,
            stipple: false,
            stipple_pattern: 0xffff,
            stipple_repeat: 1,
        }
    }
}

/// Polygons (table 6.10).
#[derive(Clone, Debug)]
pub struct Polygon {
    pub cull_face_enabled: bool,
    pub cull_face: GLenum,
    pub front_face: GLenum,
    pub mode_front: GLenum,
    pub mode_back: GLenum,
    pub smooth: bool,
    pub stipple: bool,
    pub offset_factor: f32,
    pub offset_units: f32,
    pub offset_point: bool,
    pub offset_line: bool,
    pub offset_fill: bool,
}

impl Default for Polygon {
    fn default() -> Self {
        Polygon {
            cull_face_enabled: false,
            cull_face: GL_BACK,
            front_face: GL_CCW,
            mode_front: GL_FILL,
            mode_back: GL_FILL,
            smooth: false,
            stipple: false,
            offset_factor: 0.0,
            offset_units: 0.0,
            offset_point: false,
            offset_line: false,
            offset_fill: false,
        }
    }
}

/// The polygon stipple (table 6.11): row y's bit x is bit 31 − x of `rows[y]`, so the
/// first pixel of a row is its most significant bit. Default all ones.
#[derive(Clone, Debug)]
pub struct PolygonStipple {
    pub rows: [u32; 32],
}

impl Default for PolygonStipple {
    fn default() -> Self {
        PolygonStipple { rows: [!0; 32] }
    }
}
