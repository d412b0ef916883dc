//! The integration tests of this crate, one module per file, linked as one test binary
//! (every binary is a full link, and thin LTO re-optimises the dependency graph at each).
//! Run one file's tests with `cargo test --release --test all FILE::`.

mod animated_svg;
mod batch;
mod cli;
mod common;
mod describe_cli;
mod expressions;
mod golden;
mod hostile;
mod install;
mod lint;
mod lottie;
mod parts;
mod photo_cli;
mod plugins;
mod preview;
mod readme_examples;
mod render_matrix;
mod sparse_cli;
mod watch;
