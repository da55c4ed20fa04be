//! Client state (tables 6.6–6.8, client parts): the vertex arrays with their buffer
//! bindings, the buffer-object binding points, the client active texture unit and the
//! client attribute stack (spec 6.1.16). Plain data with the spec's defaults.

use crate::gl::*;
use crate::pixel::PixelStore;
use crate::state::MAX_TEXTURE_UNITS;

/// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (the spec asks for at least 16).
pub const MAX_CLIENT_ATTRIB_STACK_DEPTH: usize = 16;

/// One vertex array (spec 2.8): where its elements are and how they are laid out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArrayPointer {
    pub enabled: bool,
    /// Values per element.
    pub size: i32,
    pub type_: GLenum,
    /// The stride as given (0: tightly packed).
    pub stride: i32,
    /// The pointer as given: an address in client memory, or an offset into `buffer`.
    pub pointer: usize,
    /// GL_*_ARRAY_BUFFER_BINDING: the ARRAY_BUFFER binding when the pointer was set.
    pub buffer: u32,
}

impl ArrayPointer {
    const fn new(size: i32, type_: GLenum) -> ArrayPointer {
        ArrayPointer {
            enabled: false,
            size,
            type_,
            stride: 0,
            pointer: 0,
            buffer: 0,
        }
    }
}

impl Default for ArrayPointer {
    fn default() -> Self {
        // Section 2.8's initial state: disabled, null, stride 0, FLOAT, four values.
        ArrayPointer::new(4, GL_FLOAT)
    }
}

/// The vertex-array group of the client attributes (CLIENT_VERTEX_ARRAY_BIT).
#[derive(Clone, Debug, PartialEq)]
pub struct VertexArrays {
    pub vertex: ArrayPointer,
    pub normal: ArrayPointer,
    pub color: ArrayPointer,
    pub secondary_color: ArrayPointer,
    pub index: ArrayPointer,
    pub fog_coord: ArrayPointer,
    pub edge_flag: ArrayPointer,
    pub tex_coord: [ArrayPointer; MAX_TEXTURE_UNITS],
    /// GL_POINT_SIZE_ARRAY_OES (OpenGL ES contexts only): one size per point.
    pub point_size: ArrayPointer,
    /// GL_CLIENT_ACTIVE_TEXTURE, as a unit number.
    pub client_active_texture: usize,
    /// GL_ARRAY_BUFFER_BINDING and GL_ELEMENT_ARRAY_BUFFER_BINDING.
    pub array_buffer: u32,
    pub element_array_buffer: u32,
}

impl Default for VertexArrays {
    fn default() -> Self {
        VertexArrays {
            vertex: ArrayPointer::default(),
            // Normals always have three values, edge flags and indices one; table 6.7
            // gives the secondary colour array three.
            normal: ArrayPointer::new(3, GL_FLOAT),
            color: ArrayPointer::default(),
            secondary_color: ArrayPointer::new(3, GL_FLOAT),
            index: ArrayPointer::new(1, GL_FLOAT),
            fog_coord: ArrayPointer::new(1, GL_FLOAT),
            // Edge flags are GLbooleans: one unsigned byte each.
            edge_flag: ArrayPointer::new(1, GL_UNSIGNED_BYTE),
            tex_coord: [ArrayPointer::default(); MAX_TEXTURE_UNITS],
            point_size: ArrayPointer::new(1, GL_FLOAT),
            client_active_texture: 0,
            array_buffer: 0,
            element_array_buffer: 0,
        }
    }
}

impl VertexArrays {
    /// The array EnableClientState names (TEXTURE_COORD_ARRAY: of the client active
    /// unit); None for another enum.
    pub fn by_cap(&mut self, cap: GLenum) -> Option<&mut ArrayPointer> {
        Some(match cap {
            GL_VERTEX_ARRAY => &mut self.vertex,
            GL_NORMAL_ARRAY => &mut self.normal,
            GL_COLOR_ARRAY => &mut self.color,
            GL_SECONDARY_COLOR_ARRAY => &mut self.secondary_color,
            GL_INDEX_ARRAY => &mut self.index,
            GL_FOG_COORD_ARRAY => &mut self.fog_coord,
            GL_EDGE_FLAG_ARRAY => &mut self.edge_flag,
            GL_TEXTURE_COORD_ARRAY => &mut self.tex_coord[self.client_active_texture],
            GL_POINT_SIZE_ARRAY_OES => &mut self.point_size,
            _ => return None,
        })
    }

    /// The same, read-only (glIsEnabled).
    pub fn get(&self, cap: GLenum) -> Option<&ArrayPointer> {
        Some(match cap {
            GL_VERTEX_ARRAY => &self.vertex,
            GL_NORMAL_ARRAY => &self.normal,
            GL_COLOR_ARRAY => &self.color,
            GL_SECONDARY_COLOR_ARRAY => &self.secondary_color,
            GL_INDEX_ARRAY => &self.index,
            GL_FOG_COORD_ARRAY => &self.fog_coord,
            GL_EDGE_FLAG_ARRAY => &self.edge_flag,
            GL_TEXTURE_COORD_ARRAY => &self.tex_coord[self.client_active_texture],
            GL_POINT_SIZE_ARRAY_OES => &self.point_size,
            _ => return None,
        })
    }

    /// Every array, for the buffer-deletion unbinding and the draw-time checks.
    pub fn all(&self) -> impl Iterator<Item = &ArrayPointer> {
        [
            &self.vertex,
            &self.normal,
            &self.color,
            &self.secondary_color,
            &self.index,
            &self.fog_coord,
            &self.edge_flag,
            &self.point_size,
        ]
        .into_iter()
        .chain(self.tex_coord.iter())
    }

    pub fn all_mut(&mut self) -> impl Iterator<Item = &mut ArrayPointer> {
        [
            &mut self.vertex,
            &mut self.normal,
            &mut self.color,
            &mut self.secondary_color,
            &mut self.index,
            &mut self.fog_coord,
            &mut self.edge_flag,
            &mut self.point_size,
        ]
        .into_iter()
        .chain(self.tex_coord.iter_mut())
    }
}

/// GL_PIXEL_PACK_BUFFER_BINDING and GL_PIXEL_UNPACK_BUFFER_BINDING
/// (ARB_pixel_buffer_object): part of the pixel-store client attributes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PixelBuffers {
    pub pack: u32,
    pub unpack: u32,
}

/// One entry of the client attribute stack: the groups PushClientAttrib's mask named.
#[derive(Clone, Debug)]
pub struct ClientAttribs {
    pub arrays: Option<VertexArrays>,
    /// (pack, unpack, the pixel buffer bindings)
    pub pixel_store: Option<(PixelStore, PixelStore, PixelBuffers)>,
}

/// The client state of a context besides the pixel-store modes (which live in
/// `State::pack` / `State::unpack`).
#[derive(Clone, Debug, Default)]
pub struct ClientState {
    pub arrays: VertexArrays,
    pub pixel_buffers: PixelBuffers,
    pub stack: Vec<ClientAttribs>,
}
