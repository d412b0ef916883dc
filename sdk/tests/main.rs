//! The integration tests of this crate, one module per file, linked as one test binary
//! (every binary is a full link, and thin LTO re-optimises the dependency graph at each).
//! Run one file's tests with `cargo test --release --test all FILE::`.

mod brush_polylines;
mod conformance;
mod raster;
