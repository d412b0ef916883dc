//! The integration tests of this crate, one module per file, linked as one test binary
//! (every binary is a full link, and thin LTO re-optimises the dependency graph at each).
//! Run one file's tests with `cargo test --release --test all FILE::`.

mod accuracy;
mod asm;
mod bad_photos;
mod common;
mod describe;
mod describe_unseen;
mod dlib_reproduction;
mod jpeg;
mod nets;
mod palette_photo;
