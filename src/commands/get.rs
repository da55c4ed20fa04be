//! State queries: glGet{Boolean,Integer,Float,Double}v (spec 6.1.2) and glGetString.
//! Each query yields typed values; the conversion to the caller's type follows 6.1.2.

use glam::Mat4;

use crate::context::Context;
use crate::gl::*;
use crate::state::matrix::{MODELVIEW_STACK_DEPTH, PROJECTION_STACK_DEPTH, TEXTURE_STACK_DEPTH};
use crate::state::{MAX_TEXTURE_SIZE, MAX_TEXTURE_UNITS, MAX_VIEWPORT};

/// A state value as the tables of chapter 6 type it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Val {
    B(bool),
    I(i64),
    E(GLenum),
    F(f64),
    /// Colours, normals and depth values: to integers by the linear map of 6.1.2.
    C(f64),
}

impl Val {
    pub fn as_bool(self) -> bool {
        match self {
            Val::B(b) => b,
            Val::I(i) => i != 0,
            Val::E(e) => e != 0,
            Val::F(f) | Val::C(f) => f != 0.0,
        }
    }
    pub fn as_int(self) -> i32 {
        match self {
            Val::B(b) => b as i32,
            Val::I(i) => i.clamp(i32::MIN as i64, i32::MAX as i64) as i32,
            Val::E(e) => e as i32,
            Val::F(f) => f.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32,
            Val::C(c) => ((4294967295.0 * c.clamp(-1.0, 1.0) - 1.0) / 2.0).round() as i32,
        }
    }
    pub fn as_f64(self) -> f64 {
        match self {
            Val::B(b) => b as i32 as f64,
            Val::I(i) => i as f64,
            Val::E(e) => e as f64,
            Val::F(f) | Val::C(f) => f,
        }
    }
}

fn mat(m: &Mat4) -> Vec<Val> {
    m.to_cols_array()
        .iter()
        .map(|&v| Val::F(v as f64))
        .collect()
}

fn colors(c: &[f32]) -> Vec<Val> {
    c.iter().map(|&v| Val::C(v as f64)).collect()
}

pub const VENDOR: &str = "softgl\0";
pub const RENDERER: &str = "softgl software rasterizer\0";
/// The version softgl claims: every command and feature of OpenGL 1.0–1.5 (the README
/// lists where softgl follows the spec rather than Mesa).
pub const VERSION: &str = "1.5 softgl 0.1.0\0";
/// The version of an OpenGL ES 1.1 context (EGL_OPENGL_ES_API): the common profile
/// ("CM"), as the ES 1.1 spec (section 6.1.5) spells it.
pub const ES1_VERSION: &str = "OpenGL ES-CM 1.1 softgl 0.1.0\0";
/// The extensions of an OpenGL ES 1.1 context: the four ES 1.1 requires, and the
/// fixed-point, single-precision and matrix-get commands, each implemented.
pub const ES1_EXTENSIONS: &str = "GL_OES_byte_coordinates GL_OES_compressed_paletted_texture GL_OES_fixed_point GL_OES_matrix_get GL_OES_point_size_array GL_OES_point_sprite GL_OES_read_format GL_OES_single_precision \0";
/// Only extensions whose every part works. Each name is followed by a space, the last one
/// too, as in Mesa's string: programs that print it and then a line of their own (piglit's
/// glinfo, whose result line is read by piglit) rely on the separator.
/// EXT_blend_equation_separate's GL_BLEND_EQUATION_ALPHA_EXT (GL 2.0's
/// GL_BLEND_EQUATION_ALPHA), beyond the GL 1.5 enums of `crate::gl`.
const BLEND_EQUATION_ALPHA: GLenum = 0x883D;

pub const EXTENSIONS: &str = "GL_ARB_depth_texture GL_ARB_framebuffer_object GL_ARB_map_buffer_range GL_ARB_multisample GL_ARB_multitexture GL_ARB_occlusion_query GL_ARB_pixel_buffer_object GL_ARB_point_parameters GL_ARB_point_sprite GL_ARB_sampler_objects GL_ARB_shadow GL_ARB_texture_border_clamp GL_ARB_texture_compression GL_ARB_texture_cube_map GL_ARB_texture_env_add GL_ARB_texture_env_combine GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 GL_ARB_texture_mirrored_repeat GL_ARB_texture_non_power_of_two GL_ARB_texture_rectangle GL_ARB_texture_rg GL_ARB_texture_swizzle GL_ARB_transpose_matrix GL_ARB_vertex_buffer_object GL_ARB_window_pos GL_EXT_bgra GL_EXT_blend_color GL_EXT_blend_equation_separate GL_EXT_blend_func_separate GL_EXT_blend_minmax GL_EXT_blend_subtract GL_EXT_copy_texture GL_EXT_draw_range_elements GL_EXT_fog_coord GL_EXT_framebuffer_blit GL_EXT_framebuffer_object GL_EXT_multi_draw_arrays GL_EXT_packed_depth_stencil GL_EXT_packed_pixels GL_EXT_pixel_buffer_object GL_EXT_point_parameters GL_EXT_rescale_normal GL_EXT_secondary_color GL_EXT_separate_specular_color GL_EXT_shadow_funcs GL_EXT_stencil_wrap GL_EXT_subtexture GL_EXT_texture3D GL_EXT_texture_env_add GL_EXT_texture_env_combine GL_EXT_texture_lod_bias GL_EXT_texture_swizzle GL_EXT_vertex_array GL_SGIS_generate_mipmap GL_SGIS_texture_edge_clamp GL_SGIS_texture_lod \0";

impl Context {
    /// The values of `pname`, or None (GL_INVALID_ENUM recorded) when it is not a state.
    pub fn get(&mut self, pname: GLenum) -> Option<Vec<Val>> {
        if self.begin.is_some() {
            self.error(GL_INVALID_OPERATION);
            return None;
        }
        let v = self.get_values(pname);
        if v.is_none() {
            self.error(GL_INVALID_ENUM);
        }
        v
    }

    /// The queries of the stages that keep their state in rooms of their own; each
    /// returns None for a pname that is not its own.
    fn get_more(&self, pname: GLenum) -> Option<Vec<Val>> {
        self.get_primitive(pname)
            .or_else(|| self.get_lighting(pname))
            .or_else(|| self.get_select(pname))
            .or_else(|| self.get_eval(pname))
            .or_else(|| self.get_arrays(pname))
            .or_else(|| self.get_pixels(pname))
            .or_else(|| self.get_fbo(pname))
            .or_else(|| self.get_es1(pname))
    }

    /// The queries only OpenGL ES 1.1 contexts have: OES_read_format's preferred
    /// glReadPixels format and type (those of the RGBA8 colour buffer), and
    /// OES_matrix_get's matrices as the bits of their floats.
    fn get_es1(&self, pname: GLenum) -> Option<Vec<Val>> {
        if !self.es1 {
            return None;
        }
        let s = &self.state;
        let bits = |m: &Mat4| -> Option<Vec<Val>> {
            Some(
                m.to_cols_array()
                    .iter()
                    .map(|v| Val::I(v.to_bits() as i32 as i64))
                    .collect(),
            )
        };
        match pname {
            GL_IMPLEMENTATION_COLOR_READ_TYPE_OES => Some(vec![Val::E(GL_UNSIGNED_BYTE)]),
            GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES => Some(vec![Val::E(GL_RGBA)]),
            GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES => bits(s.matrices.modelview.top()),
            GL_PROJECTION_MATRIX_FLOAT_AS_INT_BITS_OES => bits(s.matrices.projection.top()),
            GL_TEXTURE_MATRIX_FLOAT_AS_INT_BITS_OES => {
                bits(s.matrices.texture[s.texture.active_unit].top())
            }
            _ => None,
        }
    }

    fn get_values(&self, pname: GLenum) -> Option<Vec<Val>> {
        use Val::*;
        let s = &self.state;
        let unit = s.texture.active_unit;
        let tu = &s.texture.units[unit];
        let one = |v: Val| Some(vec![v]);
        match pname {
            GL_CURRENT_COLOR => Some(colors(&s.current.color)),
            GL_CURRENT_TEXTURE_COORDS => Some(
                s.current.tex_coord[unit]
                    .iter()
                    .map(|&v| F(v as f64))
                    .collect(),
            ),
            GL_CURRENT_NORMAL => Some(colors(&s.current.normal)),
            GL_CURRENT_INDEX => one(F(s.current.index as f64)),
            GL_MAX_TEXTURE_LOD_BIAS => one(F(crate::texture::MAX_TEXTURE_LOD_BIAS as f64)),
            GL_MATRIX_MODE => one(E(s.transform.matrix_mode)),
            GL_MODELVIEW_MATRIX => Some(mat(s.matrices.modelview.top())),
            GL_PROJECTION_MATRIX => Some(mat(s.matrices.projection.top())),
            GL_TEXTURE_MATRIX => Some(mat(s.matrices.texture[unit].top())),
            GL_MODELVIEW_STACK_DEPTH => one(I(s.matrices.modelview.depth() as i64)),
            GL_PROJECTION_STACK_DEPTH => one(I(s.matrices.projection.depth() as i64)),
            GL_TEXTURE_STACK_DEPTH => one(I(s.matrices.texture[unit].depth() as i64)),
            GL_NORMALIZE => one(B(s.transform.normalize)),
            GL_RESCALE_NORMAL => one(B(s.transform.rescale_normal)),
            GL_VIEWPORT => {
                let v = &s.viewport;
                Some(vec![
                    I(v.x as i64),
                    I(v.y as i64),
                    I(v.width as i64),
                    I(v.height as i64),
                ])
            }
            GL_DEPTH_RANGE => Some(vec![C(s.viewport.near), C(s.viewport.far)]),
            GL_SHADE_MODEL => one(E(s.lighting.shade_model)),
            GL_CULL_FACE => one(B(s.polygon.cull_face_enabled)),
            GL_CULL_FACE_MODE => one(E(s.polygon.cull_face)),
            GL_FRONT_FACE => one(E(s.polygon.front_face)),
            GL_SCISSOR_TEST => one(B(s.scissor.enabled)),
            GL_SCISSOR_BOX => {
                let c = &s.scissor;
                Some(vec![
                    I(c.x as i64),
                    I(c.y as i64),
                    I(c.width as i64),
                    I(c.height as i64),
                ])
            }
            GL_ALPHA_TEST => one(B(s.color.alpha_test)),
            GL_ALPHA_TEST_FUNC => one(E(s.color.alpha_func)),
            GL_ALPHA_TEST_REF => one(C(s.color.alpha_ref as f64)),
            GL_BLEND => one(B(s.color.blend)),
            GL_BLEND_SRC | GL_BLEND_SRC_RGB => one(E(s.color.blend_src_rgb)),
            GL_BLEND_DST | GL_BLEND_DST_RGB => one(E(s.color.blend_dst_rgb)),
            GL_BLEND_SRC_ALPHA => one(E(s.color.blend_src_alpha)),
            GL_BLEND_DST_ALPHA => one(E(s.color.blend_dst_alpha)),
            GL_BLEND_EQUATION => one(E(s.color.blend_equation_rgb)),
            BLEND_EQUATION_ALPHA => one(E(s.color.blend_equation_alpha)),
            GL_BLEND_COLOR => Some(colors(&s.color.blend_color)),
            GL_DITHER => one(B(s.color.dither)),
            GL_COLOR_LOGIC_OP => one(B(s.color.logic_op_enabled)),
            GL_LOGIC_OP_MODE => one(E(s.color.logic_op)),
            GL_COLOR_WRITEMASK => Some(s.color.color_mask.iter().map(|&m| B(m)).collect()),
            GL_COLOR_CLEAR_VALUE => Some(colors(&s.color.clear_color)),
            GL_DRAW_BUFFER => one(E(s.color.draw_buffer)),
            GL_DEPTH_TEST => one(B(s.depth.test)),
            GL_DEPTH_FUNC => one(E(s.depth.func)),
            GL_DEPTH_WRITEMASK => one(B(s.depth.mask)),
            GL_DEPTH_CLEAR_VALUE => one(C(s.depth.clear)),
            GL_STENCIL_TEST => one(B(s.stencil.test)),
            GL_STENCIL_FUNC => one(E(s.stencil.func)),
            GL_STENCIL_VALUE_MASK => one(I(mask_int(s.stencil.value_mask))),
            GL_STENCIL_REF => one(I(s.stencil.reference as i64)),
            GL_STENCIL_FAIL => one(E(s.stencil.fail)),
            GL_STENCIL_PASS_DEPTH_FAIL => one(E(s.stencil.zfail)),
            GL_STENCIL_PASS_DEPTH_PASS => one(E(s.stencil.zpass)),
            GL_STENCIL_WRITEMASK => one(I(mask_int(s.stencil.write_mask))),
            GL_STENCIL_CLEAR_VALUE => one(I(s.stencil.clear as i64)),
            GL_PERSPECTIVE_CORRECTION_HINT => one(E(s.hints.perspective_correction)),
            GL_POINT_SMOOTH_HINT => one(E(s.hints.point_smooth)),
            GL_LINE_SMOOTH_HINT => one(E(s.hints.line_smooth)),
            GL_POLYGON_SMOOTH_HINT => one(E(s.hints.polygon_smooth)),
            GL_FOG_HINT => one(E(s.hints.fog)),
            GL_GENERATE_MIPMAP_HINT => one(E(s.hints.generate_mipmap)),
            GL_TEXTURE_COMPRESSION_HINT => one(E(s.hints.texture_compression)),
            GL_TEXTURE_1D => one(B(tu.enabled_1d)),
            GL_TEXTURE_2D => one(B(tu.enabled_2d)),
            GL_TEXTURE_3D => one(B(tu.enabled_3d)),
            GL_TEXTURE_CUBE_MAP => one(B(tu.enabled_cube)),
            GL_TEXTURE_RECTANGLE_ARB => one(B(tu.enabled_rect)),
            GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB => one(I(
                crate::commands::texture::MAX_RECTANGLE_TEXTURE_SIZE as i64,
            )),
            GL_MAX_3D_TEXTURE_SIZE => one(I(crate::commands::texture::MAX_3D_TEXTURE_SIZE as i64)),
            GL_MAX_CUBE_MAP_TEXTURE_SIZE => {
                one(I(crate::commands::texture::MAX_CUBE_MAP_TEXTURE_SIZE as i64))
            }
            // OpenGL ES contexts: the ten paletted formats (decoded at upload).
            GL_NUM_COMPRESSED_TEXTURE_FORMATS if self.es1 => one(I(10)),
            GL_COMPRESSED_TEXTURE_FORMATS if self.es1 => Some(
                (GL_PALETTE4_RGB8_OES..=GL_PALETTE8_RGB5_A1_OES)
                    .map(E)
                    .collect(),
            ),
            GL_NUM_COMPRESSED_TEXTURE_FORMATS => one(I(0)),
            GL_COMPRESSED_TEXTURE_FORMATS => Some(Vec::new()),
            GL_TEXTURE_BINDING_1D => one(I(tu.binding_1d as i64)),
            GL_TEXTURE_BINDING_2D => one(I(tu.binding_2d as i64)),
            GL_TEXTURE_BINDING_3D => one(I(tu.binding_3d as i64)),
            GL_TEXTURE_BINDING_CUBE_MAP => one(I(tu.binding_cube as i64)),
            GL_SAMPLER_BINDING => one(I(self.sampler_bindings[unit] as i64)),
            GL_TEXTURE_BINDING_RECTANGLE_ARB => one(I(tu.binding_rect as i64)),
            GL_ACTIVE_TEXTURE => one(E(GL_TEXTURE0 + unit as u32)),
            GL_MAX_TEXTURE_UNITS => one(I(MAX_TEXTURE_UNITS as i64)),
            GL_MAX_TEXTURE_SIZE => one(I(MAX_TEXTURE_SIZE as i64)),
            GL_MAX_VIEWPORT_DIMS => Some(vec![I(MAX_VIEWPORT as i64), I(MAX_VIEWPORT as i64)]),
            GL_MAX_MODELVIEW_STACK_DEPTH => one(I(MODELVIEW_STACK_DEPTH as i64)),
            GL_MAX_PROJECTION_STACK_DEPTH => one(I(PROJECTION_STACK_DEPTH as i64)),
            GL_MAX_TEXTURE_STACK_DEPTH => one(I(TEXTURE_STACK_DEPTH as i64)),
            GL_SUBPIXEL_BITS => one(I(8)),
            GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS | GL_ALPHA_BITS => one(I(8)),
            GL_DEPTH_BITS => one(I(self.fb.depth_bits as i64)),
            GL_STENCIL_BITS => one(I(self.fb.stencil_bits as i64)),
            GL_INDEX_BITS => one(I(0)),
            GL_RGBA_MODE => one(B(true)),
            GL_INDEX_MODE | GL_STEREO => one(B(false)),
            GL_AUX_BUFFERS => one(I(0)),
            p if crate::pixel::PixelStore::is_pack_pname(p).is_some() => {
                let store = if crate::pixel::PixelStore::is_pack_pname(p) == Some(true) {
                    &s.pack
                } else {
                    &s.unpack
                };
                let v = store.get(p)?;
                let boolean = matches!(
                    p,
                    GL_PACK_SWAP_BYTES
                        | GL_PACK_LSB_FIRST
                        | GL_UNPACK_SWAP_BYTES
                        | GL_UNPACK_LSB_FIRST
                );
                one(if boolean { B(v != 0) } else { I(v as i64) })
            }
            // Of the draw framebuffer (ARB_framebuffer_object 6.1.3).
            GL_SAMPLE_BUFFERS => one(I((self.samples_of(self.fbo.draw) > 0) as i64)),
            GL_SAMPLES => one(I(self.samples_of(self.fbo.draw) as i64)),
            GL_SAMPLE_COVERAGE_VALUE => one(F(s.multisample.coverage_value as f64)),
            GL_SAMPLE_COVERAGE_INVERT => one(B(s.multisample.coverage_invert)),
            GL_INDEX_CLEAR_VALUE => one(F(s.index.clear as f64)),
            GL_INDEX_WRITEMASK => one(I(s.index.write_mask as i32 as i64)),
            GL_TRANSPOSE_MODELVIEW_MATRIX => Some(mat(&s.matrices.modelview.top().transpose())),
            GL_TRANSPOSE_PROJECTION_MATRIX => Some(mat(&s.matrices.projection.top().transpose())),
            GL_TRANSPOSE_TEXTURE_MATRIX => Some(mat(&s.matrices.texture[unit].top().transpose())),
            GL_ATTRIB_STACK_DEPTH => one(I(self.attrib_stack_depth() as i64)),
            GL_MAX_ATTRIB_STACK_DEPTH => {
                one(I(crate::commands::attrib::MAX_ATTRIB_STACK_DEPTH as i64))
            }
            GL_LIST_BASE => one(I(s.list_base as i64)),
            GL_LIST_INDEX => one(I(self.list_index_mode().0 as i64)),
            GL_LIST_MODE => one(E(self.list_index_mode().1)),
            GL_MAX_LIST_NESTING => one(I(crate::commands::lists::MAX_LIST_NESTING as i64)),
            // Each stage's room answers for its own state; every capability is also a
            // boolean state.
            _ => self
                .get_more(pname)
                .or_else(|| self.enabled(pname).map(|b| vec![B(b)])),
        }
    }
}

/// An unsigned mask as glGetIntegerv gives it: beyond INT_MAX it is clamped, as Mesa
/// does (the conversions of spec 6.1.2 keep values, they never wrap them negative).
fn mask_int(m: u32) -> i64 {
    (m as i64).min(i32::MAX as i64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_follow_6_1_2() {
        assert_eq!(Val::C(1.0).as_int(), i32::MAX);
        assert_eq!(Val::C(-1.0).as_int(), i32::MIN);
        assert_eq!(Val::F(2.5).as_int(), 3);
        assert!(Val::F(0.1).as_bool());
        assert_eq!(Val::B(true).as_f64(), 1.0);
    }
}
