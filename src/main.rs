//! `facetoon` command-line tool (in progress).
fn main() {}
