//! Tools for softgl's own harnesses (the C tests and the `softgl` command): reading the
//! lecture programs' images and measuring their difference from a reference; what
//! `softgl info` prints; `softgl run`. Not part of the GL ABI.

pub mod bench;
pub mod diff;
pub mod fuzz;
#[rustfmt::skip]
pub mod fuzz_table;
pub mod images;
pub mod info;
pub mod lecture;
pub mod programs;
pub mod run;
