//! Pixel storage and transfer (GL 1.5 sections 3.6 and 4.3): how images are laid out in
//! client memory (`PixelStore`), what the groups in them mean (`format`/`type`), the
//! conversion of client memory to RGBA/depth/index values (`unpack_*`) and back
//! (`pack_*`), and the pixel-transfer operations between the two (`PixelTransfer`).
//!
//! Everything here is safe Rust over byte slices. The ffi layer asks [`image_bytes`] how
//! many bytes a command reads or writes from a client pointer and builds the slice.
//!
//! Conventions: images are `width × height × depth` groups, rows bottom to top, slices
//! back to front, exactly the order the GL reads them; unpacked values come out in that
//! order in one flat `Vec`. Two-dimensional commands (DrawPixels, ReadPixels,
//! TexImage1D/2D) ignore `SKIP_IMAGES` and `IMAGE_HEIGHT`: pass `store.for_2d()`.

#![forbid(unsafe_code)]

pub(crate) mod format;
mod pack;
mod store;
mod transfer;
pub(crate) mod unpack;

pub use format::{
    ImageLayout, bytes_per_element, components_in_format, image_bytes, image_layout,
    is_packed_type, validate_format_type,
};
pub use pack::{pack_depth, pack_rgba, pack_rgba_3d, pack_rgba8, pack_rgba8_rows, pack_stencil};
pub use store::PixelStore;
pub use transfer::{MAX_PIXEL_MAP_TABLE, PixelMapName, PixelTransfer};
pub use unpack::{
    unpack_depth, unpack_indices, unpack_packed_stencil, unpack_rgba, unpack_rgba_with,
};

#[cfg(test)]
mod tests;
