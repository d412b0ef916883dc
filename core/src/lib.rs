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
//!   SVG/PNG/APNG/GIF output.
//!
//! Core knows no particular style: styles are plugins (see [`style::Style`]).

pub mod brush;
pub mod convert;
pub mod database;
pub mod error;
pub mod eval;
pub mod geometry;
pub mod io;
pub mod limits;
pub mod output;
pub mod pipeline;
pub mod population;
pub mod procrustes;
pub mod qp;
pub mod ron_text;
pub mod scene;
pub mod scheme;
pub mod select;
pub mod shape_model;
pub mod style;
pub mod template;
pub mod tps;
pub mod transfer;

pub use error::{Error, Result};
pub use geometry::Shape;
pub use scheme::{Component, Scheme};
