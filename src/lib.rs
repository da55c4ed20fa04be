pub mod gl;
pub mod pixel;
