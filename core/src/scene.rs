//! The scene: one display list of vector primitives that every style returns. Core writes it as
//! SVG and rasterises it with tiny-skia.
//!
//! Invariant: items are drawn in ascending `order`; items of equal order keep list order.

use kurbo::BezPath;
use serde::{Deserialize, Serialize};

/// An sRGB colour with straight (non-premultiplied) alpha. In files: `"#rrggbb"` or `"#rrggbbaa"`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Color {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
    /// Alpha (255 = opaque).
    pub a: u8,
}

impl Color {
    /// An opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Color {
        Color { r, g, b, a: 255 }
    }
    /// Black.
    pub const BLACK: Color = Color::rgb(0, 0, 0);
    /// White.
    pub const WHITE: Color = Color::rgb(255, 255, 255);

    /// Parses `#rrggbb` or `#rrggbbaa`.
    pub fn from_hex(s: &str) -> Option<Color> {
        let h = s.strip_prefix('#')?;
        if !(h.len() == 6 || h.len() == 8) || !h.is_ascii() {
            return None;
        }
        let byte = |i: usize| u8::from_str_radix(&h[i..i + 2], 16).ok();
        let a = if h.len() == 8 { byte(6)? } else { 255 };
        Some(Color { r: byte(0)?, g: byte(2)?, b: byte(4)?, a })
    }

    /// `#rrggbb` (alpha 255) or `#rrggbbaa`.
    pub fn to_hex(self) -> String {
        if self.a == 255 {
            format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
        } else {
            format!("#{:02x}{:02x}{:02x}{:02x}", self.r, self.g, self.b, self.a)
        }
    }
}

impl TryFrom<String> for Color {
    type Error = String;
    fn try_from(s: String) -> Result<Self, Self::Error> {
        Color::from_hex(&s).ok_or_else(|| format!("`{s}` is not a colour; write \"#rrggbb\" or \"#rrggbbaa\""))
    }
}

impl From<Color> for String {
    fn from(c: Color) -> String {
        c.to_hex()
    }
}

/// Fill rule of a filled path.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum FillRule {
    /// Non-zero winding.
    #[default]
    NonZero,
    /// Even-odd.
    EvenOdd,
}

/// Line cap of a stroked path.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Cap {
    /// Flat at the end point.
    Butt,
    /// Half-disc.
    #[default]
    Round,
    /// Half-square.
    Square,
}

/// Line join of a stroked path.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Join {
    /// Mitred.
    Miter,
    /// Rounded.
    #[default]
    Round,
    /// Bevelled.
    Bevel,
}

/// How an item is painted. Variable-width strokes are given as filled outlines.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Paint {
    /// Fill the path's interior.
    Fill {
        /// Colour.
        color: Color,
        /// Fill rule.
        rule: FillRule,
    },
    /// Stroke the path with a constant width (in scene units).
    Stroke {
        /// Colour.
        color: Color,
        /// Width in scene units, > 0.
        width: f64,
        /// Cap.
        cap: Cap,
        /// Join.
        join: Join,
    },
}

/// One primitive of the display list.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Item {
    /// Geometry, in scene units (pixels at scale 1, y down).
    pub path: BezPath,
    /// Paint.
    pub paint: Paint,
    /// Opacity in [0, 1], multiplied with the colour's alpha.
    pub opacity: f64,
    /// Drawing order: lower first.
    pub order: i32,
}

/// A complete frame: a `width × height` canvas, an optional background, and items.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
pub struct Scene {
    /// Canvas width in scene units.
    pub width: f64,
    /// Canvas height in scene units.
    pub height: f64,
    /// Background colour, or transparent.
    pub background: Option<Color>,
    /// The display list.
    pub items: Vec<Item>,
}

impl Scene {
    /// An empty scene.
    pub fn new(width: f64, height: f64, background: Option<Color>) -> Scene {
        Scene { width, height, background, items: Vec::new() }
    }

    /// Appends an item.
    pub fn push(&mut self, path: BezPath, paint: Paint, opacity: f64, order: i32) {
        self.items.push(Item { path, paint, opacity, order });
    }
}
