//! State of the pixel rectangle commands: the current raster position (table 6.5), the
//! zoom and read buffer (table 6.17/6.20) and the accumulation clear value (table 6.18).

use crate::gl::*;
use crate::state::MAX_TEXTURE_UNITS;

/// The current raster position (spec 2.13) and the values that went with it.
#[derive(Clone, Debug)]
pub struct RasterPos {
    /// Window coordinates x, y, z and the clip w.
    pub position: [f32; 4],
    pub valid: bool,
    pub color: [f32; 4],
    pub secondary_color: [f32; 4],
    pub tex_coords: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub distance: f32,
    /// GL_CURRENT_RASTER_INDEX: kept for queries; an RGBA context never uses it.
    pub index: f32,
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos {
            position: [0.0, 0.0, 0.0, 1.0],
            valid: true,
            color: [1.0; 4],
            secondary_color: [0.0, 0.0, 0.0, 1.0],
            tex_coords: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            distance: 0.0,
            index: 1.0,
        }
    }
}

/// The raster position, the pixel zoom, the read buffer and the accumulation clear value.
#[derive(Clone, Debug)]
pub struct Pixels {
    pub raster: RasterPos,
    /// GL_ZOOM_X, GL_ZOOM_Y (pixel group).
    pub zoom: [f32; 2],
    /// GL_READ_BUFFER (pixel group): FRONT for a single-buffered context.
    pub read_buffer: GLenum,
    /// GL_ACCUM_CLEAR_VALUE (accum-buffer group), each in [-1, 1].
    pub accum_clear: [f32; 4],
}

impl Default for Pixels {
    fn default() -> Self {
        Pixels {
            raster: RasterPos::default(),
            zoom: [1.0, 1.0],
            read_buffer: GL_FRONT,
            accum_clear: [0.0; 4],
        }
    }
}
