pub mod gl;
pub mod glu;
pub mod pixel;
pub mod texture;
