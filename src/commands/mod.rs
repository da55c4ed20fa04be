//! GL commands as methods of the context: argument validation with the spec's errors,
//! then the state change. The C entry points in `ffi` only decode arguments and call these.

#![forbid(unsafe_code)]

pub mod arrays;
pub mod attrib;
pub mod buffers;
pub mod eval;
pub mod fbo;
pub mod get;
pub mod lighting;
pub mod lists;
pub mod matrix;
pub mod pixels;
pub mod primitive;
pub mod queries;
pub mod samplers;
pub mod select;
pub mod state;
pub mod texture;
