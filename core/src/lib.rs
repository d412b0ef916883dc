#![warn(missing_docs)]
//! # facetoon-core
//!
//! The engine of facetoon: it turns one neutral face into an animated artistic character,
//! following Yang, Su, Liu & Nishio, *Facial Feature Animation and Its Artistic Representation*.
//!
//! Pipeline, by module:
//! - [`scheme`], [`geometry`], [`io`]: landmark schemes (point layouts as data), shapes, files;
//! - [`procrustes`], [`shape_model`]: similarity alignment and the PCA shape model (eq. 2);
//! - [`database`], [`qp`], [`transfer`]: the expression database and the two-step transfer
//!   (global motion-vector transfer, eq. 1–2; local personalised adjustment, eq. 3–4);
//! - [`population`]: the bundled, clearly synthetic default population (FACS action units);
//! - [`tps`]: Bookstein thin-plate splines with smoothing;
//! - [`template`], [`pipeline`]: artist stroke templates, selection, fitting and animation;
//! - [`style`], [`scene`], [`output`]: the style-plugin boundary, the vector display list,
//!   SVG/PNG/APNG/GIF output;
//! - [`plugin`]: plugin folders (`plugin.ron`), presets, and styles loaded at run time.
//!
//! Core knows no particular style: styles are plugins (see [`style::Style`] and the
//! `facetoon-sdk` crate, which holds the style contract, the scene and the brush kit).

pub mod animated_svg;
pub mod assets;
pub mod compose;
pub mod convert;
pub mod database;
pub mod diagnostic;
pub mod error;
pub mod eval;
pub mod geometry;
pub mod io;
pub mod limits;
pub mod lottie;
pub mod output;
pub mod pipeline;
pub mod plugin;
pub mod population;
pub mod procrustes;
pub mod qp;
pub mod ron_text;
pub mod scheme;
pub mod select;
pub mod session;
pub mod shape_model;
pub mod template;
pub mod tps;
pub mod transfer;

pub use facetoon_sdk::brush;
pub use facetoon_sdk::scene;

/// The style-plugin boundary, re-exported from the plugin SDK ([`facetoon_sdk::style`]): a
/// style consumes warped stroke templates ([`Stroke`](style::Stroke)s) and returns a vector
/// [`Scene`](scene::Scene). Core adds presets (`styles/*.ron`); [`plugin`] adds plugin folders
/// and dynamically loaded plugins.
pub mod style {
    pub mod preset;

    pub use facetoon_sdk::conformance;
    pub use facetoon_sdk::style::*;
}

pub use error::{Error, Result};
pub use geometry::Shape;
pub use scheme::{Component, Scheme};
