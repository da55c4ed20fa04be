//! Pixel transfer operations (section 3.6.5) that GL 1.5 requires outside the imaging
//! subset: scale and bias, index shift and offset, and the pixel maps. `Default` is the
//! identity transfer of the initial state, and [`PixelTransfer::is_identity`] lets the
//! pack/unpack paths skip the whole stage.

use crate::gl::*;

/// The ten pixel maps of table 3.3, in the order of their enum values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelMapName {
    IToI,
    SToS,
    IToR,
    IToG,
    IToB,
    IToA,
    RToR,
    GToG,
    BToB,
    AToA,
}

impl PixelMapName {
    pub fn from_enum(map: GLenum) -> Option<PixelMapName> {
        use PixelMapName::*;
        Some(match map {
            GL_PIXEL_MAP_I_TO_I => IToI,
            GL_PIXEL_MAP_S_TO_S => SToS,
            GL_PIXEL_MAP_I_TO_R => IToR,
            GL_PIXEL_MAP_I_TO_G => IToG,
            GL_PIXEL_MAP_I_TO_B => IToB,
            GL_PIXEL_MAP_I_TO_A => IToA,
            GL_PIXEL_MAP_R_TO_R => RToR,
            GL_PIXEL_MAP_G_TO_G => GToG,
            GL_PIXEL_MAP_B_TO_B => BToB,
            GL_PIXEL_MAP_A_TO_A => AToA,
            _ => return None,
        })
    }
    fn index(self) -> usize {
        self as usize
    }
    /// Maps indexed by a colour or stencil index must have a power-of-two size.
    fn indexed_by_index(self) -> bool {
        use PixelMapName::*;
        matches!(self, IToI | SToS | IToR | IToG | IToB | IToA)
    }
}

/// Largest pixel map (MAX_PIXEL_MAP_TABLE; the spec's minimum is 32, Mesa has 256).
pub const MAX_PIXEL_MAP_TABLE: usize = 256;

/// `glPixelTransfer` and `glPixelMap` state (tables 3.2 and 3.3).
#[derive(Clone, Debug, PartialEq)]
pub struct PixelTransfer {
    pub map_color: bool,
    pub map_stencil: bool,
    pub index_shift: i32,
    pub index_offset: i32,
    /// RED, GREEN, BLUE, ALPHA scale.
    pub scale: [f32; 4],
    pub bias: [f32; 4],
    pub depth_scale: f32,
    pub depth_bias: f32,
    /// The maps, indexed by `PixelMapName as usize`; each has at least one entry.
    pub maps: [Vec<f32>; 10],
}

impl Default for PixelTransfer {
    fn default() -> Self {
        PixelTransfer {
            map_color: false,
            map_stencil: false,
            index_shift: 0,
            index_offset: 0,
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
            maps: std::array::from_fn(|_| vec![0.0]),
        }
    }
}

impl PixelTransfer {
    /// `glPixelTransfer{if}`: INVALID_ENUM for an unknown pname. Booleans are `!= 0`,
    /// the integer shift/offset round to nearest.
    pub fn set(&mut self, pname: GLenum, value: f32) -> Result<(), GLenum> {
        let int = || {
            if value.is_nan() {
                0
            } else {
                value.round().clamp(i32::MIN as f32, i32::MAX as f32) as i32
            }
        };
        match pname {
            GL_MAP_COLOR => self.map_color = value != 0.0,
            GL_MAP_STENCIL => self.map_stencil = value != 0.0,
            GL_INDEX_SHIFT => self.index_shift = int(),
            GL_INDEX_OFFSET => self.index_offset = int(),
            GL_RED_SCALE => self.scale[0] = value,
            GL_GREEN_SCALE => self.scale[1] = value,
            GL_BLUE_SCALE => self.scale[2] = value,
            GL_ALPHA_SCALE => self.scale[3] = value,
            GL_RED_BIAS => self.bias[0] = value,
            GL_GREEN_BIAS => self.bias[1] = value,
            GL_BLUE_BIAS => self.bias[2] = value,
            GL_ALPHA_BIAS => self.bias[3] = value,
            GL_DEPTH_SCALE => self.depth_scale = value,
            GL_DEPTH_BIAS => self.depth_bias = value,
            _ => return Err(GL_INVALID_ENUM),
        }
        Ok(())
    }

    /// glGet of a PixelTransfer pname, or `None`.
    pub fn get(&self, pname: GLenum) -> Option<f32> {
        Some(match pname {
            GL_MAP_COLOR => self.map_color as i32 as f32,
            GL_MAP_STENCIL => self.map_stencil as i32 as f32,
            GL_INDEX_SHIFT => self.index_shift as f32,
            GL_INDEX_OFFSET => self.index_offset as f32,
            GL_RED_SCALE => self.scale[0],
            GL_GREEN_SCALE => self.scale[1],
            GL_BLUE_SCALE => self.scale[2],
            GL_ALPHA_SCALE => self.scale[3],
            GL_RED_BIAS => self.bias[0],
            GL_GREEN_BIAS => self.bias[1],
            GL_BLUE_BIAS => self.bias[2],
            GL_ALPHA_BIAS => self.bias[3],
            GL_DEPTH_SCALE => self.depth_scale,
            GL_DEPTH_BIAS => self.depth_bias,
            _ => return None,
        })
    }

    /// `glPixelMapfv` (the ui/us forms convert their values first: section 3.6.3).
    /// INVALID_ENUM for a bad map, INVALID_VALUE for a size < 1 or > the maximum, or not
    /// a power of two for the maps indexed by an index.
    pub fn set_map(&mut self, map: GLenum, values: &[f32]) -> Result<(), GLenum> {
        let m = PixelMapName::from_enum(map).ok_or(GL_INVALID_ENUM)?;
        let n = values.len();
        if !(1..=MAX_PIXEL_MAP_TABLE).contains(&n) {
            return Err(GL_INVALID_VALUE);
        }
        if m.indexed_by_index() && !n.is_power_of_two() {
            return Err(GL_INVALID_VALUE);
        }
        let v = if m.indexed_by_index() {
            values.to_vec()
        } else {
            // Colour-to-colour map values are clamped to [0,1] when specified.
            values.iter().map(|x| x.clamp(0.0, 1.0)).collect()
        };
        self.maps[m.index()] = v;
        Ok(())
    }

    pub fn map(&self, m: PixelMapName) -> &[f32] {
        &self.maps[m.index()]
    }

    /// True when RGBA groups pass unchanged (scale 1, bias 0, no MAP_COLOR).
    pub fn is_rgba_identity(&self) -> bool {
        !self.map_color && self.scale == [1.0; 4] && self.bias == [0.0; 4]
    }

    /// True when nothing in this state changes any pixel group.
    pub fn is_identity(&self) -> bool {
        self.is_rgba_identity()
            && !self.map_stencil
            && self.index_shift == 0
            && self.index_offset == 0
            && self.depth_scale == 1.0
            && self.depth_bias == 0.0
    }

    /// Scale and bias, then (MAP_COLOR) the R/G/B/A-to-same lookups, on RGBA groups.
    pub fn apply_rgba(&self, px: &mut [[f32; 4]]) {
        if self.is_rgba_identity() {
            return;
        }
        let maps = [
            PixelMapName::RToR,
            PixelMapName::GToG,
            PixelMapName::BToB,
            PixelMapName::AToA,
        ];
        for p in px.iter_mut() {
            for c in 0..4 {
                let mut v = p[c] * self.scale[c] + self.bias[c];
                if self.map_color {
                    let table = self.map(maps[c]);
                    let last = (table.len() - 1) as f32;
                    let i = (v.clamp(0.0, 1.0) * last).round() as usize;
                    v = table[i.min(table.len() - 1)];
                }
                p[c] = v;
            }
        }
    }

    /// Depth scale and bias.
    pub fn apply_depth(&self, z: &mut [f32]) {
        if self.depth_scale == 1.0 && self.depth_bias == 0.0 {
            return;
        }
        for v in z.iter_mut() {
            *v = *v * self.depth_scale + self.depth_bias;
        }
    }

    /// Index shift and offset (arithmetic on the integer part, section 3.6.5).
    pub fn shift_offset(&self, i: i64) -> i64 {
        let s = self.index_shift.clamp(-63, 63);
        let shifted = if s >= 0 {
            i.wrapping_shl(s as u32)
        } else {
            i >> (-s) as u32
        };
        shifted.wrapping_add(self.index_offset as i64)
    }

    /// Colour index → RGBA through the I_TO_* maps (index masked by size − 1).
    pub fn index_to_rgba(&self, index: i64) -> [f32; 4] {
        let i = self.shift_offset(index);
        let look = |m: PixelMapName| {
            let t = self.map(m);
            t[(i as usize) & (t.len() - 1)]
        };
        [
            look(PixelMapName::IToR),
            look(PixelMapName::IToG),
            look(PixelMapName::IToB),
            look(PixelMapName::IToA),
        ]
    }

    /// Colour index → colour index (shift/offset, then I_TO_I when MAP_COLOR).
    pub fn index_to_index(&self, index: i64) -> i64 {
        let i = self.shift_offset(index);
        if self.map_color {
            let t = self.map(PixelMapName::IToI);
            t[(i as usize) & (t.len() - 1)] as i64
        } else {
            i
        }
    }

    /// Stencil index transfer (shift/offset, then S_TO_S when MAP_STENCIL).
    pub fn stencil(&self, index: i64) -> i64 {
        let i = self.shift_offset(index);
        if self.map_stencil {
            let t = self.map(PixelMapName::SToS);
            t[(i as usize) & (t.len() - 1)] as i64
        } else {
            i
        }
    }
}
