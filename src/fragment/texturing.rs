//! Texturing stage (spec 3.8): sample each enabled unit and apply its environment.

/// A unit's texture coordinates at a fragment (after the divide by q) and their
/// derivatives in window x and y, for the level of detail.
#[derive(Clone, Copy, Debug, Default)]
pub struct TexCoord {
    pub s: f32,
    pub t: f32,
    pub r: f32,
    pub ds: [f32; 2],
    pub dt: [f32; 2],
    pub dr: [f32; 2],
}

/// The enabled texture units of a draw, in order.
#[derive(Default)]
pub struct Texturing {
    units: Vec<()>,
}

impl Texturing {
    /// How many units' coordinates the rasterizer must interpolate.
    pub fn coord_units(&self) -> usize {
        self.units.len()
    }

    pub fn apply(&self, color: [f32; 4], _tc: &[TexCoord]) -> [f32; 4] {
        color
    }
}
