//! The integration tests of this crate, one module per file, linked as one test binary
//! (every binary is a full link, and thin LTO re-optimises the dependency graph at each).
//! Run one file's tests with `cargo test --release --test all FILE::`.

mod convert;
mod convert_measure;
mod convert_render;
mod fuzz;
mod io;
mod io_fuzz;
mod output;
mod pipeline;
mod population;
mod population_validation;
mod scene;
mod session;
mod sparse_scheme;
mod template;
mod tps;
mod tps_real;
mod transfer;
