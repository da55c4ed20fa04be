//! Tools for softgl's own harnesses (the C tests and the `softgl` command): reading the
//! lecture programs' images and measuring their difference from a reference.
//! Not part of the GL ABI.

pub mod images;
pub mod lecture;
