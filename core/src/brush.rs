//! The shared brush kit, re-exported from the plugin SDK ([`facetoon_sdk::brush`]).

pub use facetoon_sdk::brush::*;
