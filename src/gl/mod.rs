//! GL names: C types and enum values (generated from the Khronos registry).
pub mod enums;
pub mod types;

pub use enums::*;
pub use types::*;
