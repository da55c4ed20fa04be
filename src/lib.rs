//! softgl: a software OpenGL 1.x with OSMesa, GLX and GLU front ends, as one library.
//!
//! The modules follow the pipeline (see DESIGN.md): `ffi` decodes C calls, `context`
//! owns the state, `vertex` transforms and clips, `raster` scan-converts into tiles,
//! `fragment` runs the per-fragment operations, `framebuffer` stores the pixels,
//! `pixel` converts client pixel data, `texture` stores and samples textures.

pub mod commands;
pub mod context;
pub mod egl;
pub mod eval;
pub mod ffi;
pub mod fragment;
pub mod framebuffer;
pub mod gl;
pub mod glu;
pub mod glx;
pub mod osmesa;
pub mod pixel;
pub mod raster;
pub mod simd;
pub mod state;
pub mod texture;
pub mod tools;
pub mod vertex;
