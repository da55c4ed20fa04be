//! One image array of a texture (one level of one face): its size state (table 6.17)
//! and its texels.

use super::format::{BaseFormat, ComponentSizes, quantize_to_u8};
use crate::gl::*;

/// Texel storage. Colour texels are kept already expanded to the texture source colour
/// of table 3.21 (LUMINANCE L as (L, L, L, 1), ALPHA as (0, 0, 0, A), INTENSITY as
/// (I, I, I, I), RGB with A = 1), so filtering works on four channels with no per-format
/// branch and the result is directly Cs/As. Depth texels are unsigned integers of the
/// image's `depth_bits` (16 or 24), the representation the depth test uses, so a depth
/// texture a framebuffer object draws into is tested and written where it lies; the
/// sampler converts the texels it reads.
#[derive(Clone, Debug, PartialEq)]
pub enum Texels {
    Color(Vec<[u8; 4]>),
    Depth(Vec<u32>),
    /// A proxy image: size state only.
    None,
}

#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    /// Specified sizes, borders included (what TEXTURE_WIDTH etc. report).
    pub width: i32,
    pub height: i32,
    pub depth: i32,
    pub border: i32,
    /// As recorded (see `format::recorded_internal_format`).
    pub internal_format: i32,
    pub base: BaseFormat,
    pub sizes: ComponentSizes,
    /// 1, 2 or 3: which of height/depth carry the border.
    pub dims: u8,
    pub texels: Texels,
    /// Stencil indices, indexed as `texels`, of a DEPTH_STENCIL image
    /// (EXT_packed_depth_stencil); empty for every other base format. Texturing
    /// ignores them; a framebuffer object's stencil attachment draws into them.
    pub stencil: Vec<u8>,
}

/// Whether an internal format is EXT_packed_depth_stencil's (base DEPTH_STENCIL).
pub fn is_depth_stencil_format(internal_format: i32) -> bool {
    matches!(
        internal_format as GLenum,
        GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8
    )
}

impl TexImage {
    /// The image keeps stencil indices (its base internal format is DEPTH_STENCIL).
    pub fn has_stencil(&self) -> bool {
        is_depth_stencil_format(self.internal_format)
    }

    /// Width without the border (2^n).
    #[inline]
    pub fn inner_width(&self) -> i32 {
        self.width - 2 * self.border
    }
    #[inline]
    pub fn inner_height(&self) -> i32 {
        if self.dims >= 2 {
            self.height - 2 * self.border
        } else {
            self.height
        }
    }
    #[inline]
    pub fn inner_depth(&self) -> i32 {
        if self.dims >= 3 {
            self.depth - 2 * self.border
        } else {
            self.depth
        }
    }
    #[inline]
    fn border_y(&self) -> i32 {
        if self.dims >= 2 { self.border } else { 0 }
    }
    #[inline]
    fn border_z(&self) -> i32 {
        if self.dims >= 3 { self.border } else { 0 }
    }

    /// Storage index of texel (i, j, k) in the texel coordinates of figure 3.10 (border
    /// texels at −1 and at the inner size), or `None` outside the stored array.
    #[inline]
    pub fn index(&self, i: i32, j: i32, k: i32) -> Option<usize> {
        let x = i.checked_add(self.border)?;
        let y = j.checked_add(self.border_y())?;
        let z = k.checked_add(self.border_z())?;
        if x < 0 || y < 0 || z < 0 || x >= self.width || y >= self.height || z >= self.depth {
            return None;
        }
        Some(((z as usize * self.height as usize) + y as usize) * self.width as usize + x as usize)
    }

    /// The image's texels are lent to a framebuffer object being drawn into (its
    /// storage is empty until they come back): sampling it would be a feedback loop,
    /// whose results GL leaves undefined; the texture then counts as incomplete.
    pub fn is_lent(&self) -> bool {
        let n = self.texel_count();
        match &self.texels {
            Texels::Color(v) => v.len() != n,
            Texels::Depth(v) => v.len() != n,
            Texels::None => false,
        }
    }

    /// The texel count of the whole array (border included).
    pub fn texel_count(&self) -> usize {
        self.width.max(0) as usize * self.height.max(0) as usize * self.depth.max(0) as usize
    }

    /// Expanded source colour (Cs, As) of texel (i, j, k) as floats; depth texels come
    /// back as (D, D, D, 1). Out of range → `None`.
    #[inline]
    pub fn texel(&self, i: i32, j: i32, k: i32) -> Option<[f32; 4]> {
        let n = self.index(i, j, k)?;
        match &self.texels {
            Texels::Color(v) => v.get(n).map(|p| p.map(|c| c as f32 * (1.0 / 255.0))),
            Texels::Depth(v) => v.get(n).map(|&d| {
                let d = depth_from_stored(&self.sizes, d);
                [d, d, d, 1.0]
            }),
            Texels::None => None,
        }
    }

    /// The texel as glGetTexImage returns it (table 6.1 of the 1.5 spec's GetTexImage:
    /// L and I go to R, missing colour components are 0 and a missing A is 1).
    pub fn texel_for_get(&self, n: usize) -> [f32; 4] {
        match &self.texels {
            Texels::Color(v) => {
                let p = v
                    .get(n)
                    .copied()
                    .unwrap_or([0; 4])
                    .map(|c| c as f32 / 255.0);
                match self.base {
                    BaseFormat::Alpha => [0.0, 0.0, 0.0, p[3]],
                    BaseFormat::Luminance | BaseFormat::Intensity => [p[0], 0.0, 0.0, 1.0],
                    BaseFormat::LuminanceAlpha => [p[0], 0.0, 0.0, p[3]],
                    BaseFormat::Rgb => [p[0], p[1], p[2], 1.0],
                    BaseFormat::Rgba | BaseFormat::DepthComponent => p,
                    BaseFormat::Red => [p[0], 0.0, 0.0, 1.0],
                    BaseFormat::Rg => [p[0], p[1], 0.0, 1.0],
                }
            }
            Texels::Depth(v) => {
                let d = depth_from_stored(&self.sizes, v.get(n).copied().unwrap_or(0));
                [d, 0.0, 0.0, 1.0]
            }
            Texels::None => [0.0, 0.0, 0.0, 1.0],
        }
    }

    /// Depth texel, if this is a depth image.
    #[inline]
    pub fn depth_texel(&self, i: i32, j: i32, k: i32) -> Option<f32> {
        let n = self.index(i, j, k)?;
        match &self.texels {
            Texels::Depth(v) => v.get(n).map(|&d| depth_from_stored(&self.sizes, d)),
            _ => None,
        }
    }
}

/// Converts one RGBA group (after pixel transfer) to stored form: clamp to [0, 1],
/// select components by table 3.15, round to the storage precision, expand (table 3.21).
#[inline]
pub fn store_color(base: BaseFormat, sizes: &ComponentSizes, p: [f32; 4]) -> [u8; 4] {
    match base {
        BaseFormat::Alpha => [0, 0, 0, quantize_to_u8(p[3], sizes[3])],
        BaseFormat::Luminance => {
            let l = quantize_to_u8(p[0], sizes[4]);
            [l, l, l, 255]
        }
        BaseFormat::LuminanceAlpha => {
            let l = quantize_to_u8(p[0], sizes[4]);
            [l, l, l, quantize_to_u8(p[3], sizes[3])]
        }
        BaseFormat::Intensity => {
            let i = quantize_to_u8(p[0], sizes[5]);
            [i, i, i, i]
        }
        BaseFormat::Rgb => [
            quantize_to_u8(p[0], sizes[0]),
            quantize_to_u8(p[1], sizes[1]),
            quantize_to_u8(p[2], sizes[2]),
            255,
        ],
        BaseFormat::Red => [quantize_to_u8(p[0], sizes[0]), 0, 0, 255],
        BaseFormat::Rg => [
            quantize_to_u8(p[0], sizes[0]),
            quantize_to_u8(p[1], sizes[1]),
            0,
            255,
        ],
        BaseFormat::Rgba | BaseFormat::DepthComponent => [
            quantize_to_u8(p[0], sizes[0]),
            quantize_to_u8(p[1], sizes[1]),
            quantize_to_u8(p[2], sizes[2]),
            quantize_to_u8(p[3], sizes[3]),
        ],
    }
}

/// Bits of a depth image's stored values: its DEPTH_COMPONENT16/24/32 size (24 for
/// DEPTH_COMPONENT), so an attached depth texture is a depth buffer of that precision.
#[inline]
pub fn depth_bits(sizes: &ComponentSizes) -> u8 {
    match sizes[6] {
        16 => 16,
        32 => 32,
        _ => 24,
    }
}

/// The largest stored value of a depth image of `bits` bits: 2^bits − 1.
#[inline]
fn depth_scale(bits: u8) -> f64 {
    ((1u64 << bits) - 1) as f64
}

/// Stores a depth value (clamped, at the image's depth precision) as the depth buffer
/// holds it: round(d · (2^bits − 1)).
#[inline]
pub fn store_depth(sizes: &ComponentSizes, d: f32) -> u32 {
    let v = if d > 0.0 { d.min(1.0) } else { 0.0 };
    match depth_bits(sizes) {
        16 => (v * 65535.0).round() as u32,
        b => (v as f64 * depth_scale(b)).round() as u32,
    }
}

/// A stored depth value as the float in [0, 1] it stands for.
#[inline]
pub fn depth_from_stored(sizes: &ComponentSizes, n: u32) -> f32 {
    depth_reader(sizes)(n)
}

/// [`depth_from_stored`] for an image of component sizes `sizes`, its precision
/// looked up once (a span reads many texels).
#[inline(always)]
pub fn depth_reader(sizes: &ComponentSizes) -> impl Fn(u32) -> f32 + use<> {
    let bits = depth_bits(sizes);
    let scale = depth_scale(bits);
    move |n| {
        if bits == 16 {
            n as f32 / 65535.0
        } else {
            (n as f64 / scale) as f32
        }
    }
}

/// Re-stores an already expanded, already quantised 8-bit value after filtering (used by
/// mipmap generation): quantise again to the image's precision.
#[inline]
pub fn restore_color(base: BaseFormat, sizes: &ComponentSizes, p: [u8; 4]) -> [u8; 4] {
    let f = p.map(|c| c as f32 / 255.0);
    store_color(base, sizes, f)
}
