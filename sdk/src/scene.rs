//! The scene: one display list of vector primitives that every style returns. Core writes it as
//! SVG and rasterises it with tiny-skia.
//!
//! Invariant: items are drawn in ascending `order`; items of equal order keep list order.
//!
//! Clipping: an item may carry a clip region ([`Item::clip`], a closed path, non-zero rule):
//! only the part of the item inside it is painted. Items that share a clip form a group; the
//! SVG writes each distinct clip once as a `<clipPath>`, the raster uses a tiny-skia mask.

use kurbo::BezPath;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

mod raster;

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
        Some(Color {
            r: byte(0)?,
            g: byte(2)?,
            b: byte(4)?,
            a,
        })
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
        Color::from_hex(&s)
            .ok_or_else(|| format!("`{s}` is not a colour; write \"#rrggbb\" or \"#rrggbbaa\""))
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
    /// Clip region (scene units, non-zero rule): the item is painted only inside it. `None`
    /// paints everywhere; an empty or degenerate clip hides the item.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clip: Option<BezPath>,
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
        Scene {
            width,
            height,
            background,
            items: Vec::new(),
        }
    }

    /// Appends an item.
    pub fn push(&mut self, path: BezPath, paint: Paint, opacity: f64, order: i32) {
        self.items.push(Item {
            path,
            paint,
            opacity,
            order,
            clip: None,
        });
    }

    /// Clips every item from index `start` on to `clip` (a group: e.g. everything a style drew
    /// for one stroke). An item that already has a clip keeps it (clips do not nest).
    pub fn clip_from(&mut self, start: usize, clip: &BezPath) {
        for item in self.items.iter_mut().skip(start) {
            if item.clip.is_none() {
                item.clip = Some(clip.clone());
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Output: SVG and raster.
// ---------------------------------------------------------------------------------------------

/// Largest raster side we accept, in pixels (guards against absurd `scale` values).
pub const MAX_RASTER_SIDE: u32 = 16_384;

impl Scene {
    /// Indices of the items in drawing order: ascending `order`, ties in list order (stable).
    pub fn draw_order(&self) -> Vec<usize> {
        let mut idx: Vec<usize> = (0..self.items.len()).collect();
        idx.sort_by_key(|&i| self.items[i].order);
        idx
    }

    /// The scene as a compact, standalone SVG 1.1 document.
    ///
    /// Layout: `viewBox="0 0 width height"`, a background `<rect>` when there is a background,
    /// then one `<path>` per item in [`Scene::draw_order`]. Colour alpha × item opacity becomes
    /// `fill-opacity`/`stroke-opacity` (omitted when 1); numbers carry at most 3 decimals.
    /// Items whose path has no drawable segment, or whose effective opacity is 0, are skipped.
    pub fn to_svg(&self) -> String {
        let (w, h) = (num(self.width), num(self.height));
        let mut s = String::with_capacity(256 + self.items.len() * 160);
        s.push_str(&format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n"
        ));
        if let Some(bg) = self.background {
            s.push_str(&format!(
                "<rect width=\"{w}\" height=\"{h}\"{}/>\n",
                svg_paint_attr("fill", bg, 1.0)
            ));
        }
        // Each distinct clip once, in order of first use.
        let mut clips: Vec<&BezPath> = Vec::new();
        let order = self.draw_order();
        for &i in &order {
            if let Some(c) = &self.items[i].clip {
                if !clips.contains(&c) {
                    clips.push(c);
                }
            }
        }
        if !clips.is_empty() {
            s.push_str("<defs>\n");
            for (k, c) in clips.iter().enumerate() {
                let d = path_data(c).unwrap_or_else(|| "M0 0".to_string());
                s.push_str(&format!(
                    "<clipPath id=\"clip{k}\"><path d=\"{d}\"/></clipPath>\n"
                ));
            }
            s.push_str("</defs>\n");
        }
        for i in order {
            let item = &self.items[i];
            if let Some(mut p) = item_svg(item) {
                if let Some(k) = item
                    .clip
                    .as_ref()
                    .and_then(|c| clips.iter().position(|x| *x == c))
                {
                    p.insert_str(5, &format!(" clip-path=\"url(#clip{k})\""));
                }
                s.push_str(&p);
                s.push('\n');
            }
        }
        s.push_str("</svg>\n");
        s
    }

    /// The scene rasterised at `scale` pixels per scene unit, anti-aliased.
    ///
    /// The pixmap is `ceil(width·scale) × ceil(height·scale)`, filled with the background (or
    /// transparent), then every item is painted in [`Scene::draw_order`]. Items with
    /// non-finite or empty geometry are skipped.
    ///
    /// Painted by `vello_cpu` (exact-area anti-aliasing on 4×4 tiles, SIMD compositing): the
    /// same picture as [`Scene::rasterize_reference`] (tiny-skia's painter) up to
    /// anti-aliasing along edges, in less than half its CPU time on the styles' frames. A
    /// scene with geometry far outside the canvas (hostile input) is painted by the
    /// reference painter, which clips it safely.
    ///
    /// Errors: [`Error::Invalid`] when `scale`, `width` or `height` is not positive and finite,
    /// or the raster would exceed [`MAX_RASTER_SIDE`].
    pub fn rasterize(&self, scale: f64) -> Result<tiny_skia::Pixmap> {
        let (pw, ph) = self.raster_size(scale)?;
        if !raster::near_canvas(self, scale, pw, ph) {
            return self.rasterize_reference(scale);
        }
        let mut pixmap = tiny_skia::Pixmap::new(pw, ph)
            .ok_or_else(|| Error::invalid_no_hint(format!("cannot allocate a {pw}×{ph} raster")))?;
        // A panic inside the painter (none known) must not take the caller down: the
        // reference painter draws the frame instead.
        let painted = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            raster::paint(self, scale, &mut pixmap)
        }));
        if painted.is_err() {
            raster::discard_context();
            return self.rasterize_reference(scale);
        }
        Ok(pixmap)
    }

    /// The scene rasterised with tiny-skia's own painter (one `fill_path`/`stroke_path` per
    /// item through a clip mask): the reference that [`Scene::rasterize`] is checked against.
    /// Same contract as [`Scene::rasterize`]; slower.
    pub fn rasterize_reference(&self, scale: f64) -> Result<tiny_skia::Pixmap> {
        let (pw, ph) = self.raster_size(scale)?;
        let mut pixmap = tiny_skia::Pixmap::new(pw, ph)
            .ok_or_else(|| Error::invalid_no_hint(format!("cannot allocate a {pw}×{ph} raster")))?;
        if let Some(bg) = self.background {
            pixmap.fill(tiny_skia::Color::from_rgba8(bg.r, bg.g, bg.b, bg.a));
        }
        let transform = tiny_skia::Transform::from_scale(scale as f32, scale as f32);
        // Masks of the distinct clips, built once per frame.
        let mut masks: Vec<(&BezPath, Option<tiny_skia::Mask>)> = Vec::new();
        for i in self.draw_order() {
            let item = &self.items[i];
            let mask = match &item.clip {
                None => None,
                Some(c) => {
                    let k = match masks.iter().position(|(p, _)| *p == c) {
                        Some(k) => k,
                        None => {
                            masks.push((c, clip_mask(c, pw, ph, transform)));
                            masks.len() - 1
                        }
                    };
                    match &masks[k].1 {
                        Some(m) => Some(m),
                        // A clip with no area hides the item.
                        None => continue,
                    }
                }
            };
            draw_item(&mut pixmap, item, transform, mask);
        }
        Ok(pixmap)
    }

    /// The scene rasterised at `scale` (see [`Scene::rasterize`]) and encoded as PNG (RGBA8).
    pub fn to_png(&self, scale: f64) -> Result<Vec<u8>> {
        let pixmap = self.rasterize(scale)?;
        pixmap
            .encode_png()
            .map_err(|e| Error::invalid_no_hint(format!("PNG encoding failed: {e}")))
    }

    /// Raster size for `scale`, validated.
    fn raster_size(&self, scale: f64) -> Result<(u32, u32)> {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if !ok(scale) || !ok(self.width) || !ok(self.height) {
            return Err(Error::invalid(
                format!(
                    "cannot rasterise a {}×{} scene at scale {scale}",
                    self.width, self.height
                ),
                "width, height and scale must be positive, finite numbers",
            ));
        }
        let (pw, ph) = ((self.width * scale).ceil(), (self.height * scale).ceil());
        let max = f64::from(MAX_RASTER_SIDE);
        if pw > max || ph > max {
            return Err(Error::invalid(
                format!(
                    "a {pw}×{ph} raster is too large (the limit is {MAX_RASTER_SIDE} per side)"
                ),
                "use a smaller scale",
            ));
        }
        Ok((pw as u32, ph as u32))
    }
}

/// Effective alpha in [0, 1]: colour alpha × opacity (NaN opacity counts as 0).
fn effective_alpha(color: Color, opacity: f64) -> f64 {
    let o = if opacity.is_nan() {
        0.0
    } else {
        opacity.clamp(0.0, 1.0)
    };
    f64::from(color.a) / 255.0 * o
}

/// ` fill="#rrggbb"` plus ` fill-opacity="a"` when `a < 1` (`what` = `fill` or `stroke`).
fn svg_paint_attr(what: &str, color: Color, opacity: f64) -> String {
    let a = effective_alpha(color, opacity);
    let rgb = Color { a: 255, ..color }.to_hex();
    if a >= 0.9995 {
        format!(" {what}=\"{rgb}\"")
    } else {
        format!(" {what}=\"{rgb}\" {what}-opacity=\"{}\"", num(a))
    }
}

/// One `<path .../>` element, or `None` when nothing would be drawn.
fn item_svg(item: &Item) -> Option<String> {
    let d = path_data(&item.path)?;
    let (color, paint_attrs) = match &item.paint {
        Paint::Fill { color, rule } => {
            let mut a = svg_paint_attr("fill", *color, item.opacity);
            if *rule == FillRule::EvenOdd {
                a.push_str(" fill-rule=\"evenodd\"");
            }
            (*color, a)
        }
        Paint::Stroke {
            color,
            width,
            cap,
            join,
        } => {
            if !(width.is_finite() && *width > 0.0) {
                return None;
            }
            let mut a = format!(
                " fill=\"none\"{}",
                svg_paint_attr("stroke", *color, item.opacity)
            );
            a.push_str(&format!(" stroke-width=\"{}\"", num(*width)));
            a.push_str(match cap {
                Cap::Butt => "",
                Cap::Round => " stroke-linecap=\"round\"",
                Cap::Square => " stroke-linecap=\"square\"",
            });
            a.push_str(match join {
                Join::Miter => "",
                Join::Round => " stroke-linejoin=\"round\"",
                Join::Bevel => " stroke-linejoin=\"bevel\"",
            });
            (*color, a)
        }
    };
    if effective_alpha(color, item.opacity) <= 0.0 {
        return None;
    }
    Some(format!("<path d=\"{d}\"{paint_attrs}/>"))
}

/// SVG path data with absolute commands and ≤ 3 decimals, or `None` when the path has no
/// drawing segment or a non-finite coordinate.
pub fn path_data(path: &BezPath) -> Option<String> {
    use kurbo::PathEl;
    let mut d = String::new();
    let mut drawn = false;
    let pt = |d: &mut String, p: kurbo::Point| {
        d.push_str(&num(p.x));
        d.push(' ');
        d.push_str(&num(p.y));
    };
    for el in path.elements() {
        match *el {
            PathEl::MoveTo(p) => {
                d.push('M');
                pt(&mut d, p);
            }
            PathEl::LineTo(p) => {
                d.push('L');
                pt(&mut d, p);
                drawn = true;
            }
            PathEl::QuadTo(a, p) => {
                d.push('Q');
                pt(&mut d, a);
                d.push(' ');
                pt(&mut d, p);
                drawn = true;
            }
            PathEl::CurveTo(a, b, p) => {
                d.push('C');
                pt(&mut d, a);
                d.push(' ');
                pt(&mut d, b);
                d.push(' ');
                pt(&mut d, p);
                drawn = true;
            }
            PathEl::ClosePath => d.push('Z'),
        }
    }
    let finite = path.elements().iter().all(el_finite);
    (drawn && finite && d.starts_with('M')).then_some(d)
}

fn el_finite(el: &kurbo::PathEl) -> bool {
    use kurbo::PathEl;
    let f = |p: &kurbo::Point| p.x.is_finite() && p.y.is_finite();
    match el {
        PathEl::MoveTo(p) | PathEl::LineTo(p) => f(p),
        PathEl::QuadTo(a, p) => f(a) && f(p),
        PathEl::CurveTo(a, b, p) => f(a) && f(b) && f(p),
        PathEl::ClosePath => true,
    }
}

/// `v` with at most 3 decimals, trailing zeros and a negative zero removed (`1.5`, `-2`, `0.125`).
pub fn num(v: f64) -> String {
    if !v.is_finite() {
        return "0".to_string();
    }
    let mut s = format!("{:.3}", v);
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" {
        s = "0".to_string();
    }
    s
}

/// A kurbo path as a tiny-skia path; `None` when empty, degenerate or non-finite.
pub fn to_skia_path(path: &BezPath) -> Option<tiny_skia::Path> {
    use kurbo::PathEl;
    if !path.elements().iter().all(el_finite) {
        return None;
    }
    let mut pb = tiny_skia::PathBuilder::new();
    let f = |v: f64| v as f32;
    for el in path.elements() {
        match *el {
            PathEl::MoveTo(p) => pb.move_to(f(p.x), f(p.y)),
            PathEl::LineTo(p) => pb.line_to(f(p.x), f(p.y)),
            PathEl::QuadTo(a, p) => pb.quad_to(f(a.x), f(a.y), f(p.x), f(p.y)),
            PathEl::CurveTo(a, b, p) => pb.cubic_to(f(a.x), f(a.y), f(b.x), f(b.y), f(p.x), f(p.y)),
            PathEl::ClosePath => pb.close(),
        }
    }
    pb.finish()
}

/// The anti-aliased coverage mask of a clip path, `None` when the path is degenerate.
fn clip_mask(
    clip: &BezPath,
    w: u32,
    h: u32,
    transform: tiny_skia::Transform,
) -> Option<tiny_skia::Mask> {
    let path = to_skia_path(clip)?;
    let mut mask = tiny_skia::Mask::new(w, h)?;
    mask.fill_path(&path, tiny_skia::FillRule::Winding, true, transform);
    Some(mask)
}

/// Paints one item onto `pixmap` through an optional clip mask (silently skips undrawable
/// items).
fn draw_item(
    pixmap: &mut tiny_skia::Pixmap,
    item: &Item,
    transform: tiny_skia::Transform,
    mask: Option<&tiny_skia::Mask>,
) {
    let Some(path) = to_skia_path(&item.path) else {
        return;
    };
    let color = match &item.paint {
        Paint::Fill { color, .. } | Paint::Stroke { color, .. } => *color,
    };
    let alpha = effective_alpha(color, item.opacity);
    if alpha <= 0.0 {
        return;
    }
    let mut paint = tiny_skia::Paint {
        anti_alias: true,
        ..Default::default()
    };
    let Some(c) = tiny_skia::Color::from_rgba(
        f32::from(color.r) / 255.0,
        f32::from(color.g) / 255.0,
        f32::from(color.b) / 255.0,
        alpha as f32,
    ) else {
        return;
    };
    paint.set_color(c);
    match &item.paint {
        Paint::Fill { rule, .. } => {
            let rule = match rule {
                FillRule::NonZero => tiny_skia::FillRule::Winding,
                FillRule::EvenOdd => tiny_skia::FillRule::EvenOdd,
            };
            pixmap.fill_path(&path, &paint, rule, transform, mask);
        }
        Paint::Stroke {
            width, cap, join, ..
        } => {
            if !(width.is_finite() && *width > 0.0) {
                return;
            }
            let stroke = tiny_skia::Stroke {
                width: *width as f32,
                line_cap: match cap {
                    Cap::Butt => tiny_skia::LineCap::Butt,
                    Cap::Round => tiny_skia::LineCap::Round,
                    Cap::Square => tiny_skia::LineCap::Square,
                },
                line_join: match join {
                    Join::Miter => tiny_skia::LineJoin::Miter,
                    Join::Round => tiny_skia::LineJoin::Round,
                    Join::Bevel => tiny_skia::LineJoin::Bevel,
                },
                ..Default::default()
            };
            pixmap.stroke_path(&path, &paint, &stroke, transform, mask);
        }
    }
}
