#![warn(missing_docs)]
//! The `cartoon` style: flat colours and bold lines.
//!
//! - flat fills from the palette (skin, hair, lips, irises...), cel shading (role `shading`)
//!   as a flat darker tone of the same class, highlights in the palette's highlight (white);
//! - bold variable-width outlines in `palette.line`: open lines swell in the middle and taper
//!   at the ends, closed lines keep an even weight; details are thinner;
//! - blush as a soft translucent fill.
//!
//! Randomness (a slight line-weight wobble) is seeded by `(input.seed, stroke.id)`.

use facetoon_sdk::brush::{taper_profile, variable_width_outline, Rng};
use facetoon_sdk::error::{Error, Result};
use facetoon_sdk::scene::{Color, FillRule, Paint, Scene};
use facetoon_sdk::style::{kit, FillClass, Palette, Role, Stroke, Style, StyleInput};
use facetoon_sdk::Component;
use serde::Deserialize;
use std::collections::BTreeMap;

/// The style's name.
pub const NAME: &str = "cartoon";

/// Artist knobs, parsed from [`StyleInput::options`] as RON, e.g. `(line_scale: 2.0)`;
/// missing fields keep their defaults; unknown fields are an error. Colours left `None` come
/// from the palette.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Options {
    /// Line colour (default `palette.line`).
    pub line: Option<Color>,
    /// Background (default `palette.background`).
    pub background: Option<Color>,
    /// Highlight colour (default `palette.highlight`).
    pub highlight: Option<Color>,
    /// Multiplier of the nominal width of outline strokes, > 0.
    pub line_scale: f64,
    /// Multiplier of the nominal width of detail strokes, > 0.
    pub detail_scale: f64,
    /// Minimum taper of open lines, in [0, 1].
    pub min_taper: f64,
    /// Random line-weight variation between strokes, in [0, 0.5].
    pub weight_jitter: f64,
    /// Opacity of cel-shading regions, in [0, 1].
    pub shade_opacity: f64,
    /// Opacity of blush, in [0, 1].
    pub blush_opacity: f64,
    /// Also outline fill regions (hair, lips, brows...) with a thin line.
    pub outline_fills: bool,
    /// Width of fill-region outlines relative to their nominal width, > 0.
    pub fill_line_scale: f64,
    /// Flattening tolerance in scene units, > 0.
    pub tolerance: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            line: None,
            background: None,
            highlight: None,
            line_scale: 1.25,
            detail_scale: 0.9,
            min_taper: 0.45,
            weight_jitter: 0.12,
            shade_opacity: 1.0,
            blush_opacity: 0.55,
            outline_fills: true,
            fill_line_scale: 0.55,
            tolerance: 0.2,
        }
    }
}

impl Options {
    /// Parses RON options (empty ⇒ defaults; the outer parentheses may be omitted) and
    /// validates them. Errors are [`Error::Style`] saying which knob is wrong.
    pub fn parse(text: &str) -> Result<Options> {
        let o: Options = kit::parse_options(NAME, text)?;
        o.validate()?;
        Ok(o)
    }

    fn validate(&self) -> Result<()> {
        let pos = [
            ("line_scale", self.line_scale),
            ("detail_scale", self.detail_scale),
            ("fill_line_scale", self.fill_line_scale),
            ("tolerance", self.tolerance),
        ];
        for (name, v) in pos {
            if !(v.is_finite() && v > 0.0) {
                return Err(err(format!(
                    "option `{name}` must be a positive number, not {v}"
                )));
            }
        }
        let unit = [
            ("min_taper", self.min_taper, 1.0),
            ("weight_jitter", self.weight_jitter, 0.5),
            ("shade_opacity", self.shade_opacity, 1.0),
            ("blush_opacity", self.blush_opacity, 1.0),
        ];
        for (name, v, max) in unit {
            if !(0.0..=max).contains(&v) {
                return Err(err(format!(
                    "option `{name}` must be between 0 and {max}, not {v}"
                )));
            }
        }
        Ok(())
    }
}

fn err(message: String) -> Error {
    kit::error(NAME, message)
}

/// The cartoon style (stateless; all knobs come from [`StyleInput::options`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct CartoonStyle;

/// The style as a trait object (the plugin entry point).
pub fn style() -> Box<dyn Style> {
    Box::new(CartoonStyle)
}

impl Style for CartoonStyle {
    fn name(&self) -> &str {
        NAME
    }

    fn description(&self) -> &str {
        "flat palette colours, cel shading and bold tapered outlines"
    }

    fn render(&self, input: &StyleInput<'_>) -> Result<Scene> {
        kit::guarded(NAME, || render(input))
    }

    /// A cartoon acts bigger: brows ×1.3, eyes ×1.15, mouth ×1.1 of the transferred motion.
    fn acting(&self) -> BTreeMap<Component, f64> {
        ACTING.into_iter().collect()
    }
}

/// The cartoon's acting curve (see [`Style::acting`]).
pub const ACTING: [(Component, f64); 5] = [
    (Component::BrowL, 1.3),
    (Component::BrowR, 1.3),
    (Component::EyeL, 1.15),
    (Component::EyeR, 1.15),
    (Component::Mouth, 1.1),
];

/// Per-frame drawing context.
struct Ctx<'a> {
    o: &'a Options,
    palette: &'a Palette,
    line: Color,
    seed: u64,
}

fn render(input: &StyleInput<'_>) -> Result<Scene> {
    let o = Options::parse(input.options)?;
    kit::check_canvas(NAME, input)?;
    let p = input.palette;
    let ctx = Ctx {
        o: &o,
        palette: p,
        line: o.line.unwrap_or(p.line),
        seed: input.seed,
    };
    let mut scene = Scene::new(
        input.width,
        input.height,
        Some(o.background.unwrap_or(p.background)),
    );
    for s in input.strokes {
        kit::draw_clipped(&mut scene, s, |scene| draw_stroke(&ctx, s, scene));
    }
    Ok(scene)
}

fn draw_stroke(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let region = matches!(s.role, Role::Fill | Role::Shading | Role::Highlight);
    if region && kit::in_pass(s, "fill", true) {
        flat_fill(ctx, s, scene);
    }
    let fill_line = ctx.o.outline_fills && s.role == Role::Fill && outlined_class(s.fill);
    if kit::in_pass(
        s,
        "outline",
        matches!(s.role, Role::Outline | Role::Detail) || fill_line,
    ) {
        ink_line(ctx, s, scene);
    }
}

/// Fill classes that get a thin outline when `outline_fills` is on.
fn outlined_class(class: Option<FillClass>) -> bool {
    matches!(
        class,
        Some(FillClass::Iris | FillClass::Lips | FillClass::Brow | FillClass::Hair)
    )
}

/// The flat colour and opacity of a region.
fn region_color(ctx: &Ctx<'_>, s: &Stroke) -> (Color, f64) {
    let o = ctx.o;
    match s.role {
        Role::Highlight => (o.highlight.unwrap_or(ctx.palette.highlight), 1.0),
        Role::Shading => {
            let class = match s.fill {
                Some(FillClass::Hair | FillClass::HairShadow) => FillClass::HairShadow,
                Some(c @ (FillClass::Cloth | FillClass::Lips | FillClass::MouthInterior)) => c,
                _ => FillClass::SkinShadow,
            };
            let c = ctx.palette.color(class);
            // Shading a non-shadow class (cloth, lips): darken its own colour.
            let c = if matches!(class, FillClass::SkinShadow | FillClass::HairShadow) {
                c
            } else {
                darken(c, 0.25)
            };
            (c, o.shade_opacity)
        }
        _ => match s.fill.unwrap_or(FillClass::Skin) {
            FillClass::Blush => (ctx.palette.blush, o.blush_opacity),
            FillClass::Highlight => (o.highlight.unwrap_or(ctx.palette.highlight), 1.0),
            c => (ctx.palette.color(c), 1.0),
        },
    }
}

/// `c` scaled towards black by `t`.
fn darken(c: Color, t: f64) -> Color {
    let m = |x: u8| (f64::from(x) * (1.0 - t.clamp(0.0, 1.0))).round() as u8;
    Color::rgb(m(c.r), m(c.g), m(c.b))
}

fn flat_fill(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let (color, opacity) = region_color(ctx, s);
    scene.push(
        s.path.clone(),
        Paint::Fill {
            color,
            rule: FillRule::NonZero,
        },
        opacity,
        kit::item_order(s, 0),
    );
}

/// A bold tapered line (outline, detail, or the rim of a fill region).
fn ink_line(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let o = ctx.o;
    let mut rng = Rng::for_id(ctx.seed, &s.id);
    let scale = match s.role {
        Role::Outline => o.line_scale,
        Role::Detail => o.detail_scale,
        _ => o.fill_line_scale,
    };
    let w = sane(s.width) * scale * (1.0 + o.weight_jitter * rng.signed());
    if w <= 0.0 {
        return;
    }
    let closed = s.closed || s.path.elements().last() == Some(&kurbo::PathEl::ClosePath);
    let outline = if closed {
        variable_width_outline(&s.path, |_| w, o.tolerance)
    } else {
        let taper = sane(s.taper).clamp(o.min_taper, 1.0);
        let profile = taper_profile(taper, w);
        // Cartoon lines swell slightly in the middle.
        variable_width_outline(
            &s.path,
            move |t| profile(t) * (0.85 + 0.3 * (std::f64::consts::PI * t).sin()),
            o.tolerance,
        )
    };
    let color = if s.role == Role::Fill {
        darken(region_color(ctx, s).0, 0.45)
    } else {
        ctx.line
    };
    scene.push(
        outline,
        Paint::Fill {
            color,
            rule: FillRule::NonZero,
        },
        1.0,
        kit::item_order(s, 2),
    );
}

/// `v` if finite and ≥ 0, else 0.
fn sane(v: f64) -> f64 {
    if v.is_finite() {
        v.max(0.0)
    } else {
        0.0
    }
}
