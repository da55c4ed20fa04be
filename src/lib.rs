pub mod gl;
pub mod pixel;
pub mod texture;
