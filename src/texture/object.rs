//! Texture objects: per-object state (table 6.16), the image arrays, glTexParameter and
//! glGetTex(Level)Parameter, and completeness (section 3.8.10).

use std::sync::Arc;

use super::format::BaseFormat;
use super::image::{TexImage, Texels};
use crate::gl::*;

/// The per-object texture parameters of table 6.16, with the spec's initial values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexParams {
    pub min_filter: GLenum,
    pub mag_filter: GLenum,
    pub wrap_s: GLenum,
    pub wrap_t: GLenum,
    pub wrap_r: GLenum,
    pub border_color: [f32; 4],
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: i32,
    pub max_level: i32,
    pub priority: f32,
    pub lod_bias: f32,
    pub depth_texture_mode: GLenum,
    pub compare_mode: GLenum,
    pub compare_func: GLenum,
    pub generate_mipmap: bool,
    /// TEXTURE_SWIZZLE_R/G/B/A (ARB_texture_swizzle): RED, GREEN, BLUE, ALPHA, ZERO or
    /// ONE for each component of the texture source colour.
    pub swizzle: [GLenum; 4],
}

impl Default for TexParams {
    fn default() -> Self {
        TexParams {
            min_filter: GL_NEAREST_MIPMAP_LINEAR,
            mag_filter: GL_LINEAR,
            wrap_s: GL_REPEAT,
            wrap_t: GL_REPEAT,
            wrap_r: GL_REPEAT,
            border_color: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            priority: 1.0,
            lod_bias: 0.0,
            depth_texture_mode: GL_LUMINANCE,
            compare_mode: GL_NONE,
            compare_func: GL_LEQUAL,
            generate_mipmap: false,
            swizzle: IDENTITY_SWIZZLE,
        }
    }
}

/// The initial TEXTURE_SWIZZLE_RGBA: each component from itself.
pub const IDENTITY_SWIZZLE: [GLenum; 4] = [GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA];

/// The parameters a sampler object holds (ARB_sampler_objects, table 6.23): when a
/// sampler is bound to a unit, these come from it instead of from the texture.
pub const SAMPLER_PNAMES: [GLenum; 11] = [
    GL_TEXTURE_WRAP_S,
    GL_TEXTURE_WRAP_T,
    GL_TEXTURE_WRAP_R,
    GL_TEXTURE_MIN_FILTER,
    GL_TEXTURE_MAG_FILTER,
    GL_TEXTURE_BORDER_COLOR,
    GL_TEXTURE_MIN_LOD,
    GL_TEXTURE_MAX_LOD,
    GL_TEXTURE_LOD_BIAS,
    GL_TEXTURE_COMPARE_MODE,
    GL_TEXTURE_COMPARE_FUNC,
];

impl TexParams {
    /// These parameters with the sampling state of `sampler` in place of their own
    /// (the texture keeps levels, priority, DEPTH_TEXTURE_MODE, swizzle, mipmap
    /// generation).
    pub fn with_sampler(&self, sampler: &TexParams) -> TexParams {
        TexParams {
            min_filter: sampler.min_filter,
            mag_filter: sampler.mag_filter,
            wrap_s: sampler.wrap_s,
            wrap_t: sampler.wrap_t,
            wrap_r: sampler.wrap_r,
            border_color: sampler.border_color,
            min_lod: sampler.min_lod,
            max_lod: sampler.max_lod,
            lod_bias: sampler.lod_bias,
            compare_mode: sampler.compare_mode,
            compare_func: sampler.compare_func,
            ..*self
        }
    }
}

/// A swizzle source: RED, GREEN, BLUE, ALPHA, ZERO or ONE.
fn swizzle_source(v: Option<GLenum>) -> Result<GLenum, GLenum> {
    match v {
        Some(s @ (GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_ZERO | GL_ONE)) => Ok(s),
        // ARB_texture_swizzle's Errors section says INVALID_OPERATION, but GL 3.3's
        // TexParameter (which took it in), Mesa and piglit say INVALID_ENUM.
        _ => Err(GL_INVALID_ENUM),
    }
}

/// True for the four minification filters that use a mipmap.
pub fn is_mipmap_filter(f: GLenum) -> bool {
    matches!(
        f,
        GL_NEAREST_MIPMAP_NEAREST
            | GL_NEAREST_MIPMAP_LINEAR
            | GL_LINEAR_MIPMAP_NEAREST
            | GL_LINEAR_MIPMAP_LINEAR
    )
}

/// Number of image arrays a texture of `target` has per level (6 for cube maps).
pub fn faces_for_target(target: GLenum) -> usize {
    if matches!(target, GL_TEXTURE_CUBE_MAP | GL_PROXY_TEXTURE_CUBE_MAP) {
        6
    } else {
        1
    }
}

/// The face index an image target names: 0..5 for the cube map faces in the order
/// +X, −X, +Y, −Y, +Z, −Z, otherwise 0.
pub fn face_index(target: GLenum) -> usize {
    match target {
        GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z => {
            (target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize
        }
        _ => 0,
    }
}

/// The texture binding target (what the object is bound to) an image target belongs
/// to: a cube face or PROXY_TEXTURE_CUBE_MAP → the cube map; others are themselves.
pub fn object_target(image_target: GLenum) -> GLenum {
    match image_target {
        GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z => GL_TEXTURE_CUBE_MAP,
        t => t,
    }
}

/// A texture object. Images are `Arc`s so that snapshots held by the rasterizer (an
/// `Arc<TextureObject>` per bound texture) stay valid while commands change the object
/// through `Arc::make_mut`: only the level actually changed is copied.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureObject {
    pub name: u32,
    /// TEXTURE_1D/2D/3D/CUBE_MAP (or a PROXY_* for the context's proxy objects); 0 until
    /// first bound.
    pub target: GLenum,
    /// Level images of the only face (of face +X for cube maps).
    pub levels: Vec<Option<Arc<TexImage>>>,
    /// Faces −X, +Y, −Y, +Z, −Z of a cube map (empty otherwise).
    pub cube_faces: Vec<Vec<Option<Arc<TexImage>>>>,
    pub params: TexParams,
}

impl TextureObject {
    pub fn new(name: u32) -> TextureObject {
        TextureObject {
            name,
            target: 0,
            levels: Vec::new(),
            cube_faces: Vec::new(),
            params: TexParams::default(),
        }
    }

    /// A texture object already bound to `target` (the default textures, proxies).
    /// Rectangle textures start with min filter LINEAR and wrap modes CLAMP_TO_EDGE
    /// (ARB_texture_rectangle, 3.8.11).
    pub fn with_target(name: u32, target: GLenum) -> TextureObject {
        let mut params = TexParams::default();
        if is_rectangle_target(target) {
            params.min_filter = GL_LINEAR;
            params.wrap_s = GL_CLAMP_TO_EDGE;
            params.wrap_t = GL_CLAMP_TO_EDGE;
            params.wrap_r = GL_CLAMP_TO_EDGE;
        }
        TextureObject {
            target,
            params,
            ..TextureObject::new(name)
        }
    }

    /// The level array of `face` (0 for non-cube textures).
    pub fn face_levels(&self, face: usize) -> &[Option<Arc<TexImage>>] {
        if face == 0 {
            &self.levels
        } else {
            self.cube_faces
                .get(face - 1)
                .map(|v| v.as_slice())
                .unwrap_or(&[])
        }
    }

    pub(crate) fn face_levels_mut(&mut self, face: usize) -> &mut Vec<Option<Arc<TexImage>>> {
        if face == 0 {
            &mut self.levels
        } else {
            if self.cube_faces.len() < 5 {
                self.cube_faces.resize_with(5, Vec::new);
            }
            &mut self.cube_faces[(face - 1).min(4)]
        }
    }

    /// The image of `level` of `face`, if specified.
    pub fn image(&self, face: usize, level: i32) -> Option<&Arc<TexImage>> {
        if level < 0 {
            return None;
        }
        self.face_levels(face).get(level as usize)?.as_ref()
    }

    pub(crate) fn set_image(&mut self, face: usize, level: usize, img: Option<Arc<TexImage>>) {
        let v = self.face_levels_mut(face);
        if v.len() <= level {
            if img.is_none() {
                return;
            }
            v.resize(level + 1, None);
        }
        v[level] = img;
        while matches!(v.last(), Some(None)) {
            v.pop();
        }
    }

    /// The base format of the level-base image (what the texture environment uses), or
    /// `None` when it is not specified.
    pub fn base_format(&self) -> Option<BaseFormat> {
        self.image(0, self.params.base_level).map(|i| i.base)
    }
}

fn enum_value(v: f32) -> Option<GLenum> {
    if v.is_finite() && v >= 0.0 && v.fract() == 0.0 && v <= u32::MAX as f32 {
        Some(v as GLenum)
    } else {
        None
    }
}

fn level_value(v: f32) -> Result<i32, GLenum> {
    if v.is_nan() {
        return Err(GL_INVALID_VALUE);
    }
    let r = v.round();
    if r < 0.0 {
        return Err(GL_INVALID_VALUE);
    }
    Ok(if r >= i32::MAX as f32 {
        i32::MAX
    } else {
        r as i32
    })
}

/// `glTexParameter{f,fv}` on `obj` (the context picks the object from the target and
/// checks the target: INVALID_ENUM unless 1D/2D/3D/CUBE_MAP). `values` holds one value,
/// or four for TEXTURE_BORDER_COLOR (fewer → INVALID_VALUE... the ffi always passes the
/// right count). Enum-valued parameters must be exact; bad values are INVALID_ENUM,
/// negative levels INVALID_VALUE, unknown or read-only pnames (TEXTURE_RESIDENT)
/// INVALID_ENUM. Border colour and priority are clamped to [0, 1]. On error nothing
/// changes.
pub fn tex_parameter(obj: &mut TextureObject, pname: GLenum, values: &[f32]) -> Result<(), GLenum> {
    if is_rectangle_target(obj.target) {
        let first = *values.first().ok_or(GL_INVALID_VALUE)?;
        rectangle_parameter_allowed(pname, enum_value(first), first)?;
    }
    set_param(&mut obj.params, pname, values)
}

/// [`tex_parameter`] on the parameters themselves (texture or sampler object).
pub fn set_param(p: &mut TexParams, pname: GLenum, values: &[f32]) -> Result<(), GLenum> {
    let first = *values.first().ok_or(GL_INVALID_VALUE)?;
    let e = enum_value(first);
    match pname {
        GL_TEXTURE_MIN_FILTER => match e {
            Some(
                f @ (GL_NEAREST
                | GL_LINEAR
                | GL_NEAREST_MIPMAP_NEAREST
                | GL_NEAREST_MIPMAP_LINEAR
                | GL_LINEAR_MIPMAP_NEAREST
                | GL_LINEAR_MIPMAP_LINEAR),
            ) => p.min_filter = f,
            _ => return Err(GL_INVALID_ENUM),
        },
        GL_TEXTURE_MAG_FILTER => match e {
            Some(f @ (GL_NEAREST | GL_LINEAR)) => p.mag_filter = f,
            _ => return Err(GL_INVALID_ENUM),
        },
        GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R => {
            let m = match e {
                Some(
                    m @ (GL_CLAMP | GL_CLAMP_TO_EDGE | GL_REPEAT | GL_CLAMP_TO_BORDER
                    | GL_MIRRORED_REPEAT),
                ) => m,
                _ => return Err(GL_INVALID_ENUM),
            };
            match pname {
                GL_TEXTURE_WRAP_S => p.wrap_s = m,
                GL_TEXTURE_WRAP_T => p.wrap_t = m,
                _ => p.wrap_r = m,
            }
        }
        GL_TEXTURE_BORDER_COLOR => {
            if values.len() < 4 {
                return Err(GL_INVALID_VALUE);
            }
            for (dst, &v) in p.border_color.iter_mut().zip(values) {
                *dst = if v > 0.0 { v.min(1.0) } else { 0.0 };
            }
        }
        GL_TEXTURE_PRIORITY => p.priority = if first > 0.0 { first.min(1.0) } else { 0.0 },
        GL_TEXTURE_MIN_LOD => p.min_lod = first,
        GL_TEXTURE_MAX_LOD => p.max_lod = first,
        GL_TEXTURE_LOD_BIAS => p.lod_bias = first,
        GL_TEXTURE_BASE_LEVEL => p.base_level = level_value(first)?,
        GL_TEXTURE_MAX_LEVEL => p.max_level = level_value(first)?,
        GL_DEPTH_TEXTURE_MODE => match e {
            // RED from ARB_texture_rg.
            Some(m @ (GL_LUMINANCE | GL_INTENSITY | GL_ALPHA | GL_RED)) => p.depth_texture_mode = m,
            _ => return Err(GL_INVALID_ENUM),
        },
        GL_TEXTURE_COMPARE_MODE => match e {
            Some(m @ (GL_NONE | GL_COMPARE_R_TO_TEXTURE)) => p.compare_mode = m,
            _ => return Err(GL_INVALID_ENUM),
        },
        GL_TEXTURE_COMPARE_FUNC => match e {
            Some(
                f @ (GL_LEQUAL | GL_GEQUAL | GL_LESS | GL_GREATER | GL_EQUAL | GL_NOTEQUAL
                | GL_ALWAYS | GL_NEVER),
            ) => p.compare_func = f,
            _ => return Err(GL_INVALID_ENUM),
        },
        GL_GENERATE_MIPMAP => p.generate_mipmap = first != 0.0,
        GL_TEXTURE_SWIZZLE_R..=GL_TEXTURE_SWIZZLE_A => {
            p.swizzle[(pname - GL_TEXTURE_SWIZZLE_R) as usize] = swizzle_source(e)?
        }
        GL_TEXTURE_SWIZZLE_RGBA => {
            if values.len() < 4 {
                return Err(GL_INVALID_VALUE);
            }
            let mut sw = [0; 4];
            for (dst, &v) in sw.iter_mut().zip(values) {
                *dst = swizzle_source(enum_value(v))?;
            }
            p.swizzle = sw;
        }
        _ => return Err(GL_INVALID_ENUM),
    }
    Ok(())
}

/// ARB_texture_rectangle 3.8.4: the values a rectangle texture may not take — wrap modes
/// that repeat and minification filters that need a mipmap (INVALID_ENUM), and a base
/// level other than 0: INVALID_OPERATION, the rule GL 3.1 wrote down for rectangle
/// textures, which Mesa applies in every context and piglit's
/// arb_texrect-texture-base-level-error checks.
fn rectangle_parameter_allowed(pname: GLenum, e: Option<GLenum>, v: f32) -> Result<(), GLenum> {
    match pname {
        GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R
            if matches!(e, Some(GL_REPEAT | GL_MIRRORED_REPEAT)) =>
        {
            Err(GL_INVALID_ENUM)
        }
        GL_TEXTURE_MIN_FILTER if e.is_some_and(is_mipmap_filter) => Err(GL_INVALID_ENUM),
        // Negative levels stay INVALID_VALUE (checked after this).
        GL_TEXTURE_BASE_LEVEL if v >= 0.5 => Err(GL_INVALID_OPERATION),
        _ => Ok(()),
    }
}

/// `glTexParameter{i,iv}`: as [`tex_parameter`], except that TEXTURE_BORDER_COLOR
/// integers map to [−1, 1] by table 2.9's signed rule (then clamp to [0, 1]) and
/// enums/levels are taken exactly.
pub fn tex_parameter_i(
    obj: &mut TextureObject,
    pname: GLenum,
    values: &[i32],
) -> Result<(), GLenum> {
    if is_rectangle_target(obj.target) {
        let first = *values.first().ok_or(GL_INVALID_VALUE)?;
        // Levels are taken exactly, not as enums.
        let e = match pname {
            GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL => None,
            _ => enum_value(first as f32),
        };
        rectangle_parameter_allowed(pname, e, first as f32)?;
    }
    set_param_i(&mut obj.params, pname, values)
}

/// [`tex_parameter_i`] on the parameters themselves (texture or sampler object).
pub fn set_param_i(p: &mut TexParams, pname: GLenum, values: &[i32]) -> Result<(), GLenum> {
    if pname == GL_TEXTURE_SWIZZLE_RGBA {
        let f: Vec<f32> = values.iter().take(4).map(|&v| v as f32).collect();
        return set_param(p, pname, &f);
    }
    if pname == GL_TEXTURE_BORDER_COLOR {
        if values.len() < 4 {
            return Err(GL_INVALID_VALUE);
        }
        let f: Vec<f32> = values[..4]
            .iter()
            .map(|&c| ((2.0 * c as f64 + 1.0) / 4294967295.0) as f32)
            .collect();
        return set_param(p, pname, &f);
    }
    let first = *values.first().ok_or(GL_INVALID_VALUE)?;
    match pname {
        GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL => {
            if first < 0 {
                return Err(GL_INVALID_VALUE);
            }
            if pname == GL_TEXTURE_BASE_LEVEL {
                p.base_level = first;
            } else {
                p.max_level = first;
            }
            Ok(())
        }
        // Enums above 2^24 do not survive f32, but no valid value is that large, and a
        // rounded invalid value is still invalid.
        _ => set_param(p, pname, &[first as f32]),
    }
}

/// `glGetTexParameterfv`: all of table 6.16 including TEXTURE_RESIDENT (always TRUE: a
/// software GL has every texture resident). INVALID_ENUM for other pnames.
pub fn get_tex_parameter(obj: &TextureObject, pname: GLenum) -> Result<Vec<f32>, GLenum> {
    get_param(&obj.params, pname)
}

/// [`get_tex_parameter`] of the parameters themselves (texture or sampler object).
pub fn get_param(p: &TexParams, pname: GLenum) -> Result<Vec<f32>, GLenum> {
    let e = |v: GLenum| vec![v as f32];
    Ok(match pname {
        GL_TEXTURE_MIN_FILTER => e(p.min_filter),
        GL_TEXTURE_MAG_FILTER => e(p.mag_filter),
        GL_TEXTURE_WRAP_S => e(p.wrap_s),
        GL_TEXTURE_WRAP_T => e(p.wrap_t),
        GL_TEXTURE_WRAP_R => e(p.wrap_r),
        GL_TEXTURE_BORDER_COLOR => p.border_color.to_vec(),
        GL_TEXTURE_PRIORITY => vec![p.priority],
        GL_TEXTURE_RESIDENT => vec![1.0],
        GL_TEXTURE_MIN_LOD => vec![p.min_lod],
        GL_TEXTURE_MAX_LOD => vec![p.max_lod],
        GL_TEXTURE_BASE_LEVEL => vec![p.base_level as f32],
        GL_TEXTURE_MAX_LEVEL => vec![p.max_level as f32],
        GL_TEXTURE_LOD_BIAS => vec![p.lod_bias],
        GL_DEPTH_TEXTURE_MODE => e(p.depth_texture_mode),
        GL_TEXTURE_COMPARE_MODE => e(p.compare_mode),
        GL_TEXTURE_COMPARE_FUNC => e(p.compare_func),
        GL_GENERATE_MIPMAP => vec![p.generate_mipmap as i32 as f32],
        GL_TEXTURE_SWIZZLE_R..=GL_TEXTURE_SWIZZLE_A => {
            e(p.swizzle[(pname - GL_TEXTURE_SWIZZLE_R) as usize])
        }
        GL_TEXTURE_SWIZZLE_RGBA => p.swizzle.iter().map(|&s| s as f32).collect(),
        _ => return Err(GL_INVALID_ENUM),
    })
}

/// `glGetTexParameteriv`: integers, with the border colour mapped by the reverse of
/// table 2.9's signed rule ((2^32 − 1)c − 1)/2, and float parameters rounded.
pub fn get_tex_parameter_i(obj: &TextureObject, pname: GLenum) -> Result<Vec<i32>, GLenum> {
    let p = &obj.params;
    Ok(match pname {
        GL_TEXTURE_BORDER_COLOR => p
            .border_color
            .iter()
            .map(|&c| ((c as f64 * 4294967295.0 - 1.0) / 2.0).round() as i32)
            .collect(),
        GL_TEXTURE_BASE_LEVEL => vec![p.base_level],
        GL_TEXTURE_MAX_LEVEL => vec![p.max_level],
        _ => get_tex_parameter(obj, pname)?
            .into_iter()
            .map(|v| v.round() as i32)
            .collect(),
    })
}

/// Largest level index allowed for textures of size `max_size`: log2(max_size).
pub fn max_level_for(max_size: i32) -> i32 {
    if max_size <= 1 {
        0
    } else {
        31 - (max_size as u32).leading_zeros() as i32
    }
}

/// `glGetTexLevelParameteriv` for image `target` (a face target, a 1D/2D/3D target or
/// a proxy), `level` and `pname` (table 6.17). An unspecified level reports the initial
/// null state (sizes 0, internal format 1). INVALID_VALUE for a level outside
/// [0, log2(max_size)], INVALID_ENUM for an unknown pname, INVALID_OPERATION for
/// TEXTURE_COMPRESSED_IMAGE_SIZE (no image is compressed).
pub fn get_tex_level_parameter(
    obj: &TextureObject,
    target: GLenum,
    level: i32,
    pname: GLenum,
    max_size: i32,
) -> Result<i32, GLenum> {
    if level < 0 || level > level_limit(target, max_size) {
        return Err(GL_INVALID_VALUE);
    }
    let img = obj.image(face_index(target), level);
    let sizes = img.map(|i| i.sizes).unwrap_or([0; 7]);
    Ok(match pname {
        GL_TEXTURE_WIDTH => img.map_or(0, |i| i.width),
        GL_TEXTURE_HEIGHT => img.map_or(0, |i| i.height),
        GL_TEXTURE_DEPTH => img.map_or(0, |i| i.depth),
        GL_TEXTURE_BORDER => img.map_or(0, |i| i.border),
        GL_TEXTURE_INTERNAL_FORMAT => img.map_or(1, |i| i.internal_format),
        GL_TEXTURE_RED_SIZE => sizes[0] as i32,
        GL_TEXTURE_GREEN_SIZE => sizes[1] as i32,
        GL_TEXTURE_BLUE_SIZE => sizes[2] as i32,
        GL_TEXTURE_ALPHA_SIZE => sizes[3] as i32,
        GL_TEXTURE_LUMINANCE_SIZE => sizes[4] as i32,
        GL_TEXTURE_INTENSITY_SIZE => sizes[5] as i32,
        GL_TEXTURE_DEPTH_SIZE => sizes[6] as i32,
        GL_TEXTURE_STENCIL_SIZE => img.map_or(0, |i| 8 * i.has_stencil() as i32),
        GL_TEXTURE_COMPRESSED => 0,
        GL_TEXTURE_COMPRESSED_IMAGE_SIZE => return Err(GL_INVALID_OPERATION),
        _ => return Err(GL_INVALID_ENUM),
    })
}

/// True for TEXTURE_RECTANGLE_ARB and its proxy.
pub fn is_rectangle_target(target: GLenum) -> bool {
    matches!(
        target,
        GL_TEXTURE_RECTANGLE_ARB | GL_PROXY_TEXTURE_RECTANGLE_ARB
    )
}

/// The largest level an image of `target` may have: log2(max_size), or 0 for a
/// rectangle texture, which has only level 0 (ARB_texture_rectangle: INVALID_VALUE
/// for any other level).
pub fn level_limit(target: GLenum, max_size: i32) -> i32 {
    if is_rectangle_target(target) {
        0
    } else {
        max_level_for(max_size)
    }
}

/// σ of section 3.8.8: the next mipmap dimension.
#[inline]
pub(crate) fn next_size(x: i32) -> i32 {
    if x > 1 { x / 2 } else { 1 }
}

/// q of section 3.8.8: the last level the mipmap uses, from the level-base image.
pub(crate) fn last_level(base: &TexImage, params: &TexParams) -> i32 {
    let m = base
        .inner_width()
        .max(base.inner_height())
        .max(base.inner_depth())
        .max(1);
    let p = params
        .base_level
        .saturating_add(31 - (m as u32).leading_zeros() as i32);
    p.min(params.max_level)
}

/// "Specified with the same internal format" (section 3.8.10), judged by what is
/// stored: 1–4 equal their named base formats, and sized formats with the same storage
/// match (as Mesa compares its chosen storage formats).
fn same_format(a: &TexImage, b: &TexImage) -> bool {
    a.base == b.base && a.sizes == b.sizes
}

/// Completeness of one face's level array (section 3.8.10), for a minification filter
/// that needs a mipmap when `mipmapped`.
fn face_complete(levels: &[Option<Arc<TexImage>>], params: &TexParams, mipmapped: bool) -> bool {
    let b = params.base_level;
    if b < 0 || b > params.max_level {
        return false;
    }
    let Some(Some(base)) = levels.get(b as usize) else {
        return false;
    };
    if matches!(base.texels, Texels::None) || base.is_lent() {
        return false;
    }
    let (mut w, mut h, mut d) = (base.inner_width(), base.inner_height(), base.inner_depth());
    if w <= 0 || h <= 0 || d <= 0 {
        return false;
    }
    if !mipmapped {
        return true;
    }
    let q = last_level(base, params);
    for lvl in (b + 1)..=q {
        w = next_size(w);
        h = next_size(h);
        d = next_size(d);
        let Some(Some(img)) = levels.get(lvl as usize) else {
            return false;
        };
        if !same_format(img, base)
            || img.is_lent()
            || img.border != base.border
            || img.inner_width() != w
            || img.inner_height() != h
            || img.inner_depth() != d
            || matches!(img.texels, Texels::None)
        {
            return false;
        }
    }
    true
}

/// Section 3.8.10: whether `obj` can be used for texturing with its current filters. A
/// non-mipmap minification filter needs only the level-base image. For cube maps this is
/// "cube complete" (and "mipmap cube complete" with a mipmap filter). An incomplete
/// texture makes its unit behave as if texturing were disabled.
pub fn is_complete(obj: &TextureObject) -> bool {
    let mipmapped = is_mipmap_filter(obj.params.min_filter);
    match obj.target {
        GL_TEXTURE_1D | GL_TEXTURE_2D | GL_TEXTURE_3D | GL_TEXTURE_RECTANGLE_ARB => {
            face_complete(&obj.levels, &obj.params, mipmapped)
        }
        GL_TEXTURE_CUBE_MAP => {
            let b = obj.params.base_level;
            let Some(first) = obj.image(0, b) else {
                return false;
            };
            if first.inner_width() != first.inner_height() {
                return false;
            }
            for face in 0..6 {
                let Some(img) = obj.image(face, b) else {
                    return false;
                };
                if img.width != first.width
                    || img.height != first.height
                    || !same_format(img, first)
                    || img.border != first.border
                {
                    return false;
                }
                if !face_complete(obj.face_levels(face), &obj.params, mipmapped) {
                    return false;
                }
            }
            true
        }
        _ => false,
    }
}
