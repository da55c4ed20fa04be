//! GL state, grouped as the spec's glPushAttrib groups (table 6.x of the 1.5 spec), as
//! plain data with the spec's defaults so that a push/pop of a group is a copy.

#![forbid(unsafe_code)]

pub mod client;
pub mod dirty;
pub mod lighting;
pub mod matrix;
pub mod pixels;
pub mod polygon;

use glam::Mat4;

use crate::gl::*;
pub use lighting::{ClipPlanes, Fog, Lighting};
use matrix::*;
pub use polygon::{Lines, Points, Polygon, PolygonStipple};

/// Texture units softgl provides (GL_MAX_TEXTURE_UNITS).
pub const MAX_TEXTURE_UNITS: usize = 4;
/// Largest texture side (GL_MAX_TEXTURE_SIZE) and viewport side.
pub const MAX_TEXTURE_SIZE: i32 = 4096;
pub const MAX_VIEWPORT: i32 = 16384;

/// Current values (table 6.5): the attributes the next vertex takes.
#[derive(Clone, Debug)]
pub struct Current {
    pub color: [f32; 4],
    /// GL_CURRENT_SECONDARY_COLOR (1.4).
    pub secondary_color: [f32; 4],
    pub tex_coord: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub normal: [f32; 3],
    /// GL_CURRENT_FOG_COORDINATE (1.4).
    pub fog_coord: f32,
    /// GL_CURRENT_INDEX: kept, though an RGBA context never reads it.
    pub index: f32,
    /// GL_EDGE_FLAG.
    pub edge_flag: bool,
}

impl Default for Current {
    fn default() -> Self {
        Current {
            color: [1.0; 4],
            secondary_color: [0.0, 0.0, 0.0, 1.0],
            tex_coord: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            normal: [0.0, 0.0, 1.0],
            fog_coord: 0.0,
            index: 1.0,
            edge_flag: true,
        }
    }
}

/// Transformation state (table 6.6) less the stacks' contents' push/pop semantics.
#[derive(Clone, Debug)]
pub struct Transform {
    pub matrix_mode: GLenum,
    pub normalize: bool,
    pub rescale_normal: bool,
    pub clip: ClipPlanes,
}

impl Default for Transform {
    fn default() -> Self {
        Transform {
            matrix_mode: GL_MODELVIEW,
            normalize: false,
            rescale_normal: false,
            clip: ClipPlanes::default(),
        }
    }
}

/// The matrix stacks themselves (not part of any attribute group).
#[derive(Clone, Debug)]
pub struct Matrices {
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    pub texture: [MatrixStack; MAX_TEXTURE_UNITS],
}

impl Default for Matrices {
    fn default() -> Self {
        Matrices {
            modelview: MatrixStack::new(MODELVIEW_STACK_DEPTH),
            projection: MatrixStack::new(PROJECTION_STACK_DEPTH),
            texture: std::array::from_fn(|_| MatrixStack::new(TEXTURE_STACK_DEPTH)),
        }
    }
}

/// Viewport state (table 6.6).
#[derive(Clone, Copy, Debug, Default)]
pub struct Viewport {
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
    pub near: f64,
    pub far: f64,
}

/// Scissor (table 6.17).
#[derive(Clone, Copy, Debug, Default)]
pub struct Scissor {
    pub enabled: bool,
    pub x: i32,
    pub y: i32,
    pub width: i32,
    pub height: i32,
}

/// Alpha test, blending, dithering, logic op, masks and clear colour (tables 6.17–6.19).
#[derive(Clone, Debug)]
pub struct ColorBuffer {
    pub alpha_test: bool,
    pub alpha_func: GLenum,
    pub alpha_ref: f32,
    pub blend: bool,
    pub blend_src_rgb: GLenum,
    pub blend_dst_rgb: GLenum,
    pub blend_src_alpha: GLenum,
    pub blend_dst_alpha: GLenum,
    pub blend_equation_rgb: GLenum,
    pub blend_equation_alpha: GLenum,
    pub blend_color: [f32; 4],
    pub dither: bool,
    pub logic_op_enabled: bool,
    pub logic_op: GLenum,
    pub color_mask: [bool; 4],
    pub clear_color: [f32; 4],
    pub draw_buffer: GLenum,
}

impl Default for ColorBuffer {
    fn default() -> Self {
        ColorBuffer {
            alpha_test: false,
            alpha_func: GL_ALWAYS,
            alpha_ref: 0.0,
            blend: false,
            blend_src_rgb: GL_ONE,
            blend_dst_rgb: GL_ZERO,
            blend_src_alpha: GL_ONE,
            blend_dst_alpha: GL_ZERO,
            blend_equation_rgb: GL_FUNC_ADD,
            blend_equation_alpha: GL_FUNC_ADD,
            blend_color: [0.0; 4],
            dither: true,
            logic_op_enabled: false,
            logic_op: GL_COPY,
            color_mask: [true; 4],
            clear_color: [0.0; 4],
            draw_buffer: GL_FRONT,
        }
    }
}

/// Multisampling (table 6.13). Multisample framebuffers (a window of a multisample
/// visual, a multisample framebuffer object) are drawn at twice their size with every
/// sample its own fragment; MULTISAMPLE off draws them single-sample (whole pixels,
/// `DrawState::pixel_grid`), and the coverage enables run as the multisample fragment
/// operations of `raster::multisample`.
#[derive(Clone, Debug)]
pub struct Multisample {
    pub enabled: bool,
    pub alpha_to_coverage: bool,
    pub alpha_to_one: bool,
    pub sample_coverage: bool,
    pub coverage_value: f32,
    pub coverage_invert: bool,
}

impl Default for Multisample {
    fn default() -> Self {
        Multisample {
            enabled: true,
            alpha_to_coverage: false,
            alpha_to_one: false,
            sample_coverage: false,
            coverage_value: 1.0,
            coverage_invert: false,
        }
    }
}

/// Colour-index state an RGBA context keeps but never uses (tables 6.17, 6.20).
#[derive(Clone, Debug)]
pub struct IndexMode {
    pub clear: f32,
    pub write_mask: u32,
    pub logic_op: bool,
}

impl Default for IndexMode {
    fn default() -> Self {
        IndexMode {
            clear: 0.0,
            write_mask: !0,
            logic_op: false,
        }
    }
}

/// Depth buffer state (table 6.18).
#[derive(Clone, Debug)]
pub struct Depth {
    pub test: bool,
    pub func: GLenum,
    pub mask: bool,
    pub clear: f64,
}

impl Default for Depth {
    fn default() -> Self {
        Depth {
            test: false,
            func: GL_LESS,
            mask: true,
            clear: 1.0,
        }
    }
}

/// Stencil state (table 6.18).
#[derive(Clone, Debug)]
pub struct Stencil {
    pub test: bool,
    pub func: GLenum,
    pub value_mask: u32,
    pub reference: i32,
    pub fail: GLenum,
    pub zfail: GLenum,
    pub zpass: GLenum,
    pub write_mask: u32,
    pub clear: i32,
}

impl Default for Stencil {
    fn default() -> Self {
        Stencil {
            test: false,
            func: GL_ALWAYS,
            // "1's" (table 6.18): the stencil buffer's 8 bits, as Mesa answers.
            value_mask: 0xFF,
            reference: 0,
            fail: GL_KEEP,
            zfail: GL_KEEP,
            zpass: GL_KEEP,
            write_mask: 0xFF,
            clear: 0,
        }
    }
}

/// Hints (table 6.31).
#[derive(Clone, Debug)]
pub struct Hints {
    pub perspective_correction: GLenum,
    pub point_smooth: GLenum,
    pub line_smooth: GLenum,
    pub polygon_smooth: GLenum,
    pub fog: GLenum,
    pub generate_mipmap: GLenum,
    pub texture_compression: GLenum,
}

impl Default for Hints {
    fn default() -> Self {
        Hints {
            perspective_correction: GL_DONT_CARE,
            point_smooth: GL_DONT_CARE,
            line_smooth: GL_DONT_CARE,
            polygon_smooth: GL_DONT_CARE,
            fog: GL_DONT_CARE,
            generate_mipmap: GL_DONT_CARE,
            texture_compression: GL_DONT_CARE,
        }
    }
}

/// GL_COMBINE's settings of one unit (table 6.19, ARB_texture_env_combine in 1.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combine {
    pub rgb: GLenum,
    pub alpha: GLenum,
    pub source_rgb: [GLenum; 3],
    pub source_alpha: [GLenum; 3],
    pub operand_rgb: [GLenum; 3],
    pub operand_alpha: [GLenum; 3],
    pub rgb_scale: f32,
    pub alpha_scale: f32,
}

impl Default for Combine {
    fn default() -> Self {
        Combine {
            rgb: GL_MODULATE,
            alpha: GL_MODULATE,
            source_rgb: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT],
            source_alpha: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT],
            operand_rgb: [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA],
            operand_alpha: [GL_SRC_ALPHA; 3],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
        }
    }
}

/// Generation of one texture coordinate (table 6.16's TEXTURE_GEN_MODE and planes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGenCoord {
    pub mode: GLenum,
    pub object_plane: [f32; 4],
    /// In eye coordinates: transformed by the inverse modelview when specified.
    pub eye_plane: [f32; 4],
}

impl TexGenCoord {
    /// The defaults of coordinate `i` (s, t, r, q): s and t planes pick x and y.
    pub fn initial(i: usize) -> TexGenCoord {
        let mut p = [0.0; 4];
        if i < 2 {
            p[i] = 1.0;
        }
        TexGenCoord {
            mode: GL_EYE_LINEAR,
            object_plane: p,
            eye_plane: p,
        }
    }
}

/// Per-unit texture state (tables 6.15 and 6.19): enables, bindings and environment.
#[derive(Clone, Debug)]
pub struct TextureUnit {
    pub enabled_1d: bool,
    pub enabled_2d: bool,
    pub enabled_3d: bool,
    pub enabled_cube: bool,
    /// TEXTURE_RECTANGLE_ARB (ARB_texture_rectangle).
    pub enabled_rect: bool,
    pub binding_1d: u32,
    pub binding_2d: u32,
    pub binding_3d: u32,
    pub binding_cube: u32,
    pub binding_rect: u32,
    pub env_mode: GLenum,
    pub env_color: [f32; 4],
    pub combine: Combine,
    pub lod_bias: f32,
    /// TEXTURE_GEN_S/T/R/Q enables and their generation.
    pub gen_enabled: [bool; 4],
    pub tex_gen: [TexGenCoord; 4],
}

impl Default for TextureUnit {
    fn default() -> Self {
        TextureUnit {
            enabled_1d: false,
            enabled_2d: false,
            enabled_3d: false,
            enabled_cube: false,
            enabled_rect: false,
            binding_1d: 0,
            binding_2d: 0,
            binding_3d: 0,
            binding_cube: 0,
            binding_rect: 0,
            env_mode: GL_MODULATE,
            env_color: [0.0; 4],
            combine: Combine::default(),
            lod_bias: 0.0,
            gen_enabled: [false; 4],
            tex_gen: std::array::from_fn(TexGenCoord::initial),
        }
    }
}

#[derive(Clone, Debug, Default)]
pub struct Texture {
    pub active_unit: usize,
    pub units: [TextureUnit; MAX_TEXTURE_UNITS],
}

/// All of a context's GL state that is plain data.
#[derive(Clone, Debug, Default)]
pub struct State {
    pub current: Current,
    pub transform: Transform,
    pub matrices: Matrices,
    pub viewport: Viewport,
    pub points: Points,
    pub lines: Lines,
    pub polygon: Polygon,
    pub polygon_stipple: PolygonStipple,
    pub lighting: Lighting,
    pub fog: Fog,
    pub scissor: Scissor,
    pub color: ColorBuffer,
    pub depth: Depth,
    pub stencil: Stencil,
    pub hints: Hints,
    pub multisample: Multisample,
    pub index: IndexMode,
    pub texture: Texture,
    /// glPixelStore: unpack (client to GL) and pack (GL to client) modes.
    pub unpack: crate::pixel::PixelStore,
    pub pack: crate::pixel::PixelStore,
    /// glPixelTransfer and glPixelMap.
    pub transfer: crate::pixel::PixelTransfer,
    /// Raster position, pixel zoom, read buffer, accumulation clear value.
    pub pixels: pixels::Pixels,
    /// GL_LIST_BASE (the list attribute group).
    pub list_base: u32,
    /// The eval attribute group, and the maps themselves (in no group).
    pub eval: crate::eval::EvalAttrib,
    pub eval_maps: crate::eval::Maps,
}

impl State {
    /// The state a new context starts with; the viewport and scissor take the size of
    /// the first drawable it is made current on (spec 2.11.1).
    pub fn new() -> Self {
        let mut s = State::default();
        s.viewport.far = 1.0;
        s
    }

    pub fn current_matrix(&mut self) -> &mut MatrixStack {
        match self.transform.matrix_mode {
            GL_PROJECTION => &mut self.matrices.projection,
            GL_TEXTURE => &mut self.matrices.texture[self.texture.active_unit],
            _ => &mut self.matrices.modelview,
        }
    }

    pub fn modelview(&self) -> &Mat4 {
        self.matrices.modelview.top()
    }
}
