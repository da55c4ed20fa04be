//! GL state, grouped as the spec's glPushAttrib groups (table 6.x of the 1.5 spec), as
//! plain data with the spec's defaults so that a push/pop of a group is a copy.

pub mod matrix;
pub mod pixels;

use glam::Mat4;

use crate::gl::*;
use matrix::*;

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
}

impl Default for Transform {
    fn default() -> Self {
        Transform {
            matrix_mode: GL_MODELVIEW,
            normalize: false,
            rescale_normal: false,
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

/// Rasterization state for polygons (table 6.10) and lines/points (6.8, 6.9).
#[derive(Clone, Debug)]
pub struct Polygon {
    pub cull_face_enabled: bool,
    pub cull_face: GLenum,
    pub front_face: GLenum,
    pub mode_front: GLenum,
    pub mode_back: GLenum,
    pub point_size: f32,
    pub line_width: f32,
}

impl Default for Polygon {
    fn default() -> Self {
        Polygon {
            cull_face_enabled: false,
            cull_face: GL_BACK,
            front_face: GL_CCW,
            mode_front: GL_FILL,
            mode_back: GL_FILL,
            point_size: 1.0,
            line_width: 1.0,
        }
    }
}

/// Lighting group entries that exist before lighting itself does.
#[derive(Clone, Debug)]
pub struct Lighting {
    pub shade_model: GLenum,
}

impl Default for Lighting {
    fn default() -> Self {
        Lighting {
            shade_model: GL_SMOOTH,
        }
    }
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
            value_mask: !0,
            reference: 0,
            fail: GL_KEEP,
            zfail: GL_KEEP,
            zpass: GL_KEEP,
            write_mask: !0,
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

/// Per-unit texture state (tables 6.15 and 6.19): enables, bindings and environment.
#[derive(Clone, Debug)]
pub struct TextureUnit {
    pub enabled_1d: bool,
    pub enabled_2d: bool,
    pub enabled_3d: bool,
    pub enabled_cube: bool,
    pub binding_1d: u32,
    pub binding_2d: u32,
    pub binding_3d: u32,
    pub binding_cube: u32,
    pub env_mode: GLenum,
    pub env_color: [f32; 4],
    pub lod_bias: f32,
}

impl Default for TextureUnit {
    fn default() -> Self {
        TextureUnit {
            enabled_1d: false,
            enabled_2d: false,
            enabled_3d: false,
            enabled_cube: false,
            binding_1d: 0,
            binding_2d: 0,
            binding_3d: 0,
            binding_cube: 0,
            env_mode: GL_MODULATE,
            env_color: [0.0; 4],
            lod_bias: 0.0,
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
    pub polygon: Polygon,
    pub lighting: Lighting,
    pub scissor: Scissor,
    pub color: ColorBuffer,
    pub depth: Depth,
    pub stencil: Stencil,
    pub hints: Hints,
    pub texture: Texture,
    /// glPixelStore: unpack (client to GL) and pack (GL to client) modes.
    pub unpack: crate::pixel::PixelStore,
    pub pack: crate::pixel::PixelStore,
    /// glPixelTransfer and glPixelMap.
    pub transfer: crate::pixel::PixelTransfer,
    /// Enables of stages not implemented yet (see commands::state::is_pending_cap).
    pub pending_caps: std::collections::BTreeSet<GLenum>,
    /// Raster position, pixel zoom, read buffer, accumulation clear value.
    pub pixels: pixels::Pixels,
    /// GL_LIST_BASE (the list attribute group).
    pub list_base: u32,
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
