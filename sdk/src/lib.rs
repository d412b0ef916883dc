#![warn(missing_docs)]
#![deny(unsafe_code)]
//! # facetoon-sdk
//!
//! Everything a facetoon **style plugin** sees and returns, and nothing else (no landmarks
//! engine, transfer, shape model, TPS or templates). A style is a [`Style`]: it receives one
//! frame's warped strokes ([`StyleInput`]: strokes with part, role and rules; palette; canvas;
//! options) and returns a vector [`Scene`] (a display list of filled and stroked paths).
//!
//! - [`style`]: the contract — [`Style`], [`StyleInput`], [`Stroke`], [`Part`], [`Role`],
//!   [`FillClass`], [`Palette`], and [`style::kit`] (options, canvas check, passes, order);
//! - [`scene`]: the display list ([`Scene`], [`Item`], [`Paint`], [`Color`]) with its SVG writer
//!   and tiny-skia rasteriser (so a plugin's own tests can look at what it draws);
//! - [`brush`]: shared brush geometry (seeded [`brush::Rng`], tapered variable-width outlines,
//!   jitter, hatching, Catmull–Rom) and [`brush::fixtures`], a synthetic face for tests;
//! - [`conformance`]: the checks every style must pass (determinism, no panics, ...);
//! - [`abi`]: the versioned C ABI through which facetoon loads a plugin built as a `cdylib`;
//!   a plugin only writes [`export_style!`]`(MyStyle)`. This module is the only place where
//!   `unsafe` code is allowed.
//!
//! A plugin crate depends on this crate only (plus `kurbo`, re-exported here as [`kurbo`]).
//! See `plugins/README.md` for the plugin author's guide.

pub mod abi;
pub mod brush;
pub mod component;
pub mod conformance;
pub mod error;
mod kit_options;
pub mod scene;
pub mod style;

pub use component::Component;
pub use error::{Error, Result};
pub use kurbo;
pub use scene::{Cap, Color, FillRule, Item, Join, Paint, Scene};
pub use style::{kit, FillClass, Palette, Part, Role, Stroke, Style, StyleInput};
