//! The scene display list, re-exported from the plugin SDK ([`facetoon_sdk::scene`]), with
//! its SVG writer and tiny-skia rasteriser.

pub use facetoon_sdk::scene::*;
