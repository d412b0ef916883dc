#![warn(missing_docs)]
//! The `sketch` style: graphite pencil on paper.
//!
//! - paper-tone background; regions that occlude (skin, sclera, teeth, highlights) are painted
//!   in the paper tone so the lines behind them disappear, as an eraser would;
//! - every outline is drawn in `outline_passes` (details `detail_passes`) slightly jittered,
//!   pressure-tapered passes of semi-transparent graphite, so overlaps darken like real pencil;
//! - shadows (role `shading`, or any stroke whose passes contain `"hatch"`) are hatched with
//!   tapered parallel lines, cross-hatched for dark classes (hair shadow, pupils, mouth);
//! - hair, brows and irises get light tonal fills; no flat cartoon colours (the palette is
//!   ignored except its tone ordering).
//!
//! Randomness is seeded by `(input.seed, stroke.id)`, so animation frames do not flicker.

use facetoon_sdk::brush::{
    flatten_for_jitter, hatch, jitter_polylines, polylines_to_path, taper_profile,
    variable_width_outline_polylines, Rng,
};
use facetoon_sdk::error::{Error, Result};
use facetoon_sdk::scene::{Cap, Color, FillRule, Join, Paint, Scene};
use facetoon_sdk::style::{kit, FillClass, Role, Stroke, Style, StyleInput};
use kurbo::BezPath;
use serde::Deserialize;

/// The style's name.
pub const NAME: &str = "sketch";

/// Artist knobs, parsed from [`StyleInput::options`] as RON, e.g.
/// `(outline_passes: 2, hatch_angle: 30.0)`; missing fields keep their defaults; unknown
/// fields are an error. Lengths marked “× face” are fractions of `input.face_scale`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Options {
    /// Paper colour (background and eraser).
    pub paper: Color,
    /// Darkest graphite colour.
    pub graphite: Color,
    /// Passes per outline stroke, 1–8.
    pub outline_passes: u32,
    /// Passes per detail stroke, 1–8.
    pub detail_passes: u32,
    /// Multiplier of each stroke's nominal width, > 0.
    pub line_scale: f64,
    /// Opacity of the first (confident, full-pressure) pass of a line, in (0, 1].
    pub pass_opacity: f64,
    /// Opacity of the lighter construction passes after the first, in [0, 1].
    pub construction_opacity: f64,
    /// Minimum width of an outline at full pressure (× face), ≥ 0; details get 60 % of it.
    /// Keeps contours legible at small output sizes, where template widths shrink to
    /// sub-pixel lines.
    pub min_line: f64,
    /// Wobble amplitude of a pass (× face), ≥ 0.
    pub jitter: f64,
    /// Minimum pressure taper applied to lines, in [0, 1].
    pub min_taper: f64,
    /// Hatch line spacing (× face), > 0.
    pub hatch_spacing: f64,
    /// Hatch direction in degrees (0 = horizontal, positive turns clockwise on screen).
    pub hatch_angle: f64,
    /// Hatch line width (× face), > 0.
    pub hatch_width: f64,
    /// Opacity of hatching, in [0, 1].
    pub hatch_opacity: f64,
    /// Cross-hatch dark classes (hair shadow, mouth interior).
    pub cross_hatch: bool,
    /// Strength of tonal fills (hair, brows, irises...), in [0, 1].
    pub tone: f64,
    /// Flattening tolerance in scene units, > 0.
    pub tolerance: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            paper: Color::rgb(0xf4, 0xef, 0xe4),
            graphite: Color::rgb(0x26, 0x26, 0x2b),
            outline_passes: 3,
            detail_passes: 2,
            line_scale: 0.95,
            pass_opacity: 0.88,
            construction_opacity: 0.42,
            min_line: 0.013,
            jitter: 0.008,
            min_taper: 0.55,
            hatch_spacing: 0.026,
            hatch_angle: 58.0,
            hatch_width: 0.0075,
            hatch_opacity: 0.62,
            cross_hatch: true,
            tone: 1.0,
            tolerance: 0.3,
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
            ("hatch_spacing", self.hatch_spacing),
            ("hatch_width", self.hatch_width),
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
            ("pass_opacity", self.pass_opacity),
            ("construction_opacity", self.construction_opacity),
            ("min_taper", self.min_taper),
            ("hatch_opacity", self.hatch_opacity),
            ("tone", self.tone),
        ];
        for (name, v) in unit {
            if !(0.0..=1.0).contains(&v) {
                return Err(err(format!(
                    "option `{name}` must be between 0 and 1, not {v}"
                )));
            }
        }
        if !(self.jitter.is_finite() && self.jitter >= 0.0 && self.jitter <= 0.2) {
            return Err(err(format!(
                "option `jitter` must be between 0 and 0.2, not {}",
                self.jitter
            )));
        }
        if !(self.min_line.is_finite() && (0.0..=0.1).contains(&self.min_line)) {
            return Err(err(format!(
                "option `min_line` must be between 0 and 0.1, not {}",
                self.min_line
            )));
        }
        if !self.hatch_angle.is_finite() {
            return Err(err(
                "option `hatch_angle` must be a number of degrees".to_string()
            ));
        }
        for (name, v) in [
            ("outline_passes", self.outline_passes),
            ("detail_passes", self.detail_passes),
        ] {
            if !(1..=8).contains(&v) {
                return Err(err(format!(
                    "option `{name}` must be between 1 and 8, not {v}"
                )));
            }
        }
        if self.hatch_spacing < self.hatch_width {
            return Err(err(
                "option `hatch_spacing` must not be smaller than `hatch_width`".to_string(),
            ));
        }
        Ok(())
    }
}

fn err(message: String) -> Error {
    kit::error(NAME, message)
}

/// The sketch style (stateless; all knobs come from [`StyleInput::options`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct SketchStyle;

/// The style as a trait object (the plugin entry point).
pub fn style() -> Box<dyn Style> {
    Box::new(SketchStyle)
}

impl Style for SketchStyle {
    fn name(&self) -> &str {
        NAME
    }

    fn description(&self) -> &str {
        "graphite pencil on paper: layered tapered passes, hatched shadows, light tonal fills"
    }

    fn render(&self, input: &StyleInput<'_>) -> Result<Scene> {
        kit::guarded(NAME, || render(input))
    }
}

/// Per-frame drawing context.
struct Ctx<'a> {
    o: &'a Options,
    face: f64,
    seed: u64,
}

fn render(input: &StyleInput<'_>) -> Result<Scene> {
    let o = Options::parse(input.options)?;
    kit::check_canvas(NAME, input)?;
    let ctx = Ctx {
        o: &o,
        face: input.face_scale,
        seed: input.seed,
    };
    let mut scene = Scene::new(input.width, input.height, Some(o.paper));
    for s in input.strokes {
        kit::draw_clipped(&mut scene, s, |scene| draw_stroke(&ctx, s, scene));
    }
    Ok(scene)
}

fn draw_stroke(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let region = matches!(s.role, Role::Fill | Role::Shading | Role::Highlight);
    if region && kit::in_pass(s, "fill", s.role != Role::Shading) {
        tone_fill(ctx, s, scene);
    }
    let hatch_default = s.role == Role::Shading
        || matches!(
            s.fill,
            Some(FillClass::Blush | FillClass::HairShadow | FillClass::Hair | FillClass::Brow)
        );
    if kit::in_pass(s, "hatch", hatch_default) {
        hatch_region(ctx, s, scene);
    }
    if kit::in_pass(s, "outline", line_look(s).is_some()) {
        pencil_lines(ctx, s, scene);
    }
}

/// How a stroke's pencil line is drawn: graphite value (0 = paper, 1 = full graphite),
/// opacity factor, width factor and whether the light construction passes are drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
struct LineLook {
    value: f64,
    opacity: f64,
    width: f64,
    construction: bool,
}

/// The default line of a stroke, or `None` when its role draws no line by default.
///
/// Contours are drawn at full pressure; details a little lighter; a few region classes get a
/// contour too, as a draughtsman would: the hair silhouette, the iris rim, a soft brow edge
/// and a light lip outline (`lip_lower` a bit firmer than the upper lip).
fn line_look(s: &Stroke) -> Option<LineLook> {
    let look = |value, opacity, width, construction| {
        Some(LineLook {
            value,
            opacity,
            width,
            construction,
        })
    };
    match (s.role, s.fill) {
        (Role::Outline, _) => look(1.0, 1.0, 1.0, true),
        (Role::Detail, _) => look(0.92, 0.85, 1.0, true),
        (Role::Fill, Some(FillClass::Hair)) => look(0.95, 0.8, 0.9, true),
        (Role::Fill, Some(FillClass::Iris)) => look(1.0, 0.9, 0.55, false),
        (Role::Fill, Some(FillClass::Brow)) => look(0.9, 0.45, 0.35, false),
        (Role::Fill, Some(FillClass::Lips)) if s.id.contains("lower") => look(0.9, 0.6, 0.6, false),
        (Role::Fill, Some(FillClass::Lips)) => look(0.85, 0.35, 0.45, false),
        _ => None,
    }
}

/// `a` mixed towards `b` by `t ∈ [0, 1]`.
fn mix(a: Color, b: Color, t: f64) -> Color {
    let t = t.clamp(0.0, 1.0);
    let m = |x: u8, y: u8| (f64::from(x) + (f64::from(y) - f64::from(x)) * t).round() as u8;
    Color::rgb(m(a.r, b.r), m(a.g, b.g), m(a.b, b.b))
}

/// Paper-tone eraser or graphite tone, by fill class: `(graphite amount, opacity)`, amount 0
/// is pure paper. Values rise from skin (paper) through lips and hair to brows, irises,
/// mouth interior and pupils (near-black), so features read by value alone.
fn tone_of(class: FillClass) -> Option<(f64, f64)> {
    Some(match class {
        FillClass::Skin | FillClass::Sclera | FillClass::Teeth | FillClass::Highlight => (0.0, 1.0),
        FillClass::Cloth => (0.1, 1.0),
        FillClass::Lips => (0.2, 1.0),
        FillClass::Hair => (0.2, 1.0),
        FillClass::Brow => (0.62, 0.9),
        FillClass::Iris => (0.55, 1.0),
        FillClass::Pupil => (1.0, 1.0),
        FillClass::MouthInterior => (0.88, 1.0),
        FillClass::SkinShadow => (0.1, 0.6),
        FillClass::HairShadow => (0.42, 0.75),
        FillClass::Blush => return None,
    })
}

/// Paper-tone eraser or graphite tone fill of a region.
fn tone_fill(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let o = ctx.o;
    let class = s.fill.unwrap_or(match s.role {
        Role::Highlight => FillClass::Highlight,
        Role::Shading => FillClass::SkinShadow,
        _ => FillClass::Skin,
    });
    let Some((amount, opacity)) = tone_of(class) else {
        return;
    };
    let color = mix(o.paper, o.graphite, amount * o.tone);
    let paint = Paint::Fill {
        color,
        rule: FillRule::NonZero,
    };
    scene.push(s.path.clone(), paint, opacity, kit::item_order(s, 0));
}

/// Layered graphite passes along the stroke: one confident full-pressure pass (opacity
/// `pass_opacity`, width `max(nominal, min_line · face)`), then lighter, thinner and looser
/// construction passes (opacity `construction_opacity`), each with its own wobble.
fn pencil_lines(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let o = ctx.o;
    let look = line_look(s).unwrap_or(LineLook {
        value: 0.9,
        opacity: 0.8,
        width: 1.0,
        construction: true,
    });
    let (passes, floor) = match s.role {
        Role::Outline => (o.outline_passes, 1.0),
        Role::Detail => (o.detail_passes, 0.6),
        _ => (o.outline_passes.min(2), 0.6),
    };
    let passes = if look.construction { passes } else { 1 };
    let width = sane(s.width);
    if width <= 0.0 {
        return;
    }
    // Below ~0.9 px antialiasing washes a line out to grey, whatever its colour.
    let min = (o.min_line * ctx.face * floor).max(0.9);
    let nominal = (width * o.line_scale).max(min) * look.width;
    let color = mix(o.paper, o.graphite, look.value);
    let base = Rng::for_id(ctx.seed, &s.id);
    let taper = sane(s.taper).max(o.min_taper);
    // Flattened once (within `tolerance`); each pass jitters it its own way. The wobble
    // and the taper are sampled every `seg` along the line.
    let seg = (SEGMENT_PER_TOLERANCE * o.tolerance).max(1.5);
    let line = flatten_for_jitter(&s.path, o.tolerance, seg);
    // One item per pass, so overlapping passes darken like layered graphite.
    for p in 0..passes {
        let mut rng = base.fork(u64::from(p));
        let (amp, wf, opacity) = if p == 0 {
            (0.45, 1.0, o.pass_opacity)
        } else {
            (1.6, 0.55, o.construction_opacity)
        };
        let path = jitter_polylines(&line, o.jitter * ctx.face * amp, 5, &mut rng);
        let w = nominal * wf * rng.range(0.85, 1.1);
        // A light construction pass no wider than `HAIRLINE_PASS` px is drawn as a 1 px
        // anti-aliased hairline carrying its mean (tapered) width as opacity: at that size
        // a filled outline is nearly all anti-aliased edge (with tiny-skia, the raster
        // before vello_cpu, it cost about twice the hairline); the taper of a line this
        // thin and light does not show.
        if p > 0 && w <= HAIRLINE_PASS {
            let mean = w * mean_taper(taper);
            scene.push(
                polylines_to_path(&path),
                Paint::Stroke {
                    color,
                    width: mean.min(1.0),
                    cap: Cap::Butt,
                    join: Join::Miter,
                },
                (opacity * look.opacity * mean.max(1.0)).min(1.0),
                kit::item_order(s, 2),
            );
            continue;
        }
        let outline =
            variable_width_outline_polylines(&path, taper_profile(taper, w), o.tolerance, seg);
        scene.push(
            outline,
            Paint::Fill {
                color,
                rule: FillRule::NonZero,
            },
            opacity * look.opacity,
            kit::item_order(s, 2),
        );
    }
}

/// Longest segment of a pencil line, in flattening tolerances (24 × 0.3 = 7.2 px at the
/// default): the wobble (five knots along the line) and the taper are smooth at that
/// sampling, and the line's shape is still within the tolerance (flattened first). The
/// brush's default, 12, made twice the vertices for the raster to tile, with no visible
/// difference (side-by-side crops at 2×, 512 px frames).
const SEGMENT_PER_TOLERANCE: f64 = 24.0;

/// Widest construction pass (px) drawn as a hairline rather than a filled outline.
const HAIRLINE_PASS: f64 = 2.2;

/// The mean of [`taper_profile`]`(taper, 1)` over the stroke: full width over the middle
/// 40 %, and over each end 30 % the mean of `(1 − τ) + τ·sin(π/2·r)`, `r ∈ [0, 1]`, which is
/// `1 − τ + τ·2/π`.
fn mean_taper(taper: f64) -> f64 {
    let tau = taper.clamp(0.0, 1.0);
    0.4 + 0.6 * (1.0 - tau + tau * std::f64::consts::FRAC_2_PI)
}

/// How a fill class is hatched: spacing factor, angle offset (degrees), opacity factor,
/// graphite amount, width factor, cross-hatched.
fn hatch_look(class: Option<FillClass>) -> (f64, f64, f64, f64, f64, bool) {
    match class {
        Some(FillClass::HairShadow | FillClass::MouthInterior | FillClass::Pupil) => {
            (0.75, 0.0, 1.0, 1.0, 1.0, true)
        }
        Some(FillClass::Hair) => (1.4, 22.0, 0.5, 0.95, 0.9, false),
        Some(FillClass::Brow) => (0.28, -75.0, 0.8, 1.0, 0.85, false),
        Some(FillClass::Blush) => (1.2, 0.0, 0.35, 0.5, 0.9, false),
        _ => (1.0, 0.0, 0.85, 0.9, 1.0, false),
    }
}

/// Hatching (and cross-hatching for dark classes) clipped to the stroke's region.
fn hatch_region(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let o = ctx.o;
    let mut rng = Rng::for_id(ctx.seed, &s.id).fork(0x4a7c);
    let (sp, da, op, value, wf, cross) = hatch_look(s.fill);
    let spacing = o.hatch_spacing * ctx.face * sp;
    let base_angle = (o.hatch_angle + da + rng.range(-6.0, 6.0)).to_radians();
    let mut angles = vec![base_angle];
    if cross && o.cross_hatch {
        angles.push(base_angle - 70f64.to_radians());
    }
    let color = mix(o.paper, o.graphite, value);
    let width = (o.hatch_width * ctx.face * wf).max(0.7);
    // Marks up to 1.6 px wide are drawn as 1 px anti-aliased hairlines (tiny-skia's fast
    // path) with the extra width given as opacity; a taper is invisible at that size. Wider
    // marks (large outputs) are tapered hexagons.
    let hairline = width <= 1.6;
    let (line_width, tone) = if hairline {
        (width.min(1.0), width.max(1.0))
    } else {
        (width, 1.0)
    };
    for &angle in &angles {
        let mut shape = BezPath::new();
        for line in hatch(&s.path, angle, spacing) {
            let len = (line.p1 - line.p0).hypot();
            if len < width * 2.0 {
                continue;
            }
            // Hand hatching stops short of the edges by a random amount.
            let (a, b) = (rng.range(0.0, 0.15), rng.range(0.0, 0.15));
            let w = width * rng.range(0.7, 1.15);
            let (p, q) = (line.p0.lerp(line.p1, a), line.p0.lerp(line.p1, 1.0 - b));
            if hairline {
                shape.move_to(p);
                shape.line_to(q);
            } else {
                tapered_line(&mut shape, p, q, w);
            }
        }
        if !shape.elements().is_empty() {
            let paint = if hairline {
                Paint::Stroke {
                    color,
                    width: line_width,
                    cap: Cap::Butt,
                    join: Join::Miter,
                }
            } else {
                Paint::Fill {
                    color,
                    rule: FillRule::NonZero,
                }
            };
            scene.push(
                shape,
                paint,
                (o.hatch_opacity * op * tone).min(1.0),
                kit::item_order(s, 1),
            );
        }
    }
}

/// Appends a hatch mark from `a` to `b` as a hexagon: full width `w` in the middle, 30 % at
/// the ends (a pressure taper). Six vertices instead of a round-capped outline keeps dense
/// hatching cheap to rasterise (hatching is most of a sketch frame's geometry).
fn tapered_line(shape: &mut BezPath, a: kurbo::Point, b: kurbo::Point, w: f64) {
    let d = b - a;
    let len = d.hypot();
    if len <= 0.0 {
        return;
    }
    let n = kurbo::Vec2::new(-d.y, d.x) * (0.5 * w / len);
    let m = a.midpoint(b);
    shape.move_to(a + n * 0.3);
    shape.line_to(m + n);
    shape.line_to(b + n * 0.3);
    shape.line_to(b - n * 0.3);
    shape.line_to(m - n);
    shape.line_to(a - n * 0.3);
    shape.close_path();
}

/// `v` if finite and ≥ 0, else 0.
fn sane(v: f64) -> f64 {
    if v.is_finite() {
        v.max(0.0)
    } else {
        0.0
    }
}
