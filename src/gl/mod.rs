//! GL names: C types and enum values (generated from the Khronos registry), and the
//! OpenGL ES 1.1 tokens beyond GL 1.5.

#![forbid(unsafe_code)]
pub mod enums;
pub mod es1;
pub mod types;

pub use enums::*;
pub use es1::*;
pub use types::*;
