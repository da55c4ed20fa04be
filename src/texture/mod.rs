//! The texture room (section 3.8): internal formats and storage, texture objects and
//! their parameters, image specification, completeness, sampling (wrap, filter, level
//! of detail) and the texture environment functions. Shared with GLU's mipmap builder.
//!
//! Sampling returns the texture source colour (Cs, As) of table 3.21: texels are stored
//! already expanded by base format, so [`tex_env`] only needs the base format (from
//! [`Sampler::env_base`]) to pick the row of tables 3.22/3.23.

#![forbid(unsafe_code)]

mod env;
mod format;
mod image;
mod object;
mod sample;
mod swizzle;
mod upload;

pub use env::{tex_env, tex_env_span, validate_tex_env};
pub use format::{
    BaseFormat, ComponentSizes, GL_COMPRESSED_RED, GL_COMPRESSED_RG, base_internal_format,
    base_internal_format_for_copy, component_sizes, recorded_internal_format,
};
pub use image::{TexImage, Texels, depth_bits, is_depth_stencil_format, store_color};
pub use object::{
    IDENTITY_SWIZZLE, SAMPLER_PNAMES, TexParams, TextureObject, face_index, faces_for_target,
    get_param, get_tex_level_parameter, get_tex_parameter, get_tex_parameter_i, is_complete,
    is_mipmap_filter, is_rectangle_target, max_level_for, object_target, set_param, set_param_i,
    tex_parameter, tex_parameter_i,
};
pub use sample::{Fast3dPick, FastLevels, FastPick, MAX_TEXTURE_LOD_BIAS, Sampler};
pub use swizzle::Swizzle;
pub use upload::{
    CopyData, Paletted, copy_tex_image, copy_tex_sub_image, decode_paletted, generate_mipmaps,
    get_tex_image, is_paletted_format, is_proxy_target, target_dims, tex_image, tex_image_transfer,
    tex_sub_image, tex_sub_image_transfer,
};

#[cfg(test)]
mod tests;
