//! The style-plugin boundary, re-exported from the plugin SDK ([`facetoon_sdk::style`]): a
//! style consumes warped stroke templates ([`Stroke`]s) and returns a vector
//! [`Scene`](crate::scene::Scene). Core adds presets (`styles/*.ron`) and, in
//! [`crate::plugin`], plugin folders and dynamically loaded plugins.

pub mod preset;

pub use facetoon_sdk::conformance;
pub use facetoon_sdk::style::*;
