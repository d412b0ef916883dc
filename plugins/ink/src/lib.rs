#![warn(missing_docs)]
//! The `ink` style: brush and nib, black on white, as an inker would finish a pencil drawing.
//!
//! - calligraphic lines: the width follows the stroke direction relative to a nib angle,
//!   `w(t, d) = nominal · (r + (1 − r) · |sin(θ(d) − nib)|) · taper(t)`, `r = nib_ratio`;
//! - solid black masses for pupils, hair, brows and mouth interiors (spotted blacks), white
//!   "reflection" strands cut through black hair, white highlights;
//! - shadows feathered with tapered parallel lines, irises with fine hatching, blush as short
//!   diagonal strokes; no greys except where the options ask for them.
//!
//! Randomness (a tiny hand wobble) is seeded by `(input.seed, stroke.id)`.

use facetoon_sdk::brush::{
    flatten, hatch, jitter, taper_profile, variable_width_outline, variable_width_outline_dir, Rng,
};
use facetoon_sdk::error::{Error, Result};
use facetoon_sdk::scene::{Color, FillRule, Paint, Scene};
use facetoon_sdk::style::{kit, FillClass, Part, Role, Stroke, Style, StyleInput};
use kurbo::{BezPath, Point, Vec2};
use serde::Deserialize;

/// The style's name.
pub const NAME: &str = "ink";

/// Artist knobs, parsed from [`StyleInput::options`] as RON, e.g. `(nib_angle: 30.0)`;
/// missing fields keep their defaults; unknown fields are an error. Lengths marked “× face”
/// are fractions of `input.face_scale`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Options {
    /// Ink colour.
    pub ink: Color,
    /// Paper colour.
    pub paper: Color,
    /// Multiplier of each stroke's nominal width, > 0.
    pub line_scale: f64,
    /// Nib angle in degrees (direction of the thinnest line; 0 = horizontal).
    pub nib_angle: f64,
    /// Thinnest width as a fraction of the widest, in (0, 1].
    pub nib_ratio: f64,
    /// Minimum pressure taper of open lines, in [0, 1].
    pub min_taper: f64,
    /// Hand wobble (× face), in [0, 0.05].
    pub jitter: f64,
    /// Feathering line spacing (× face), > 0.
    pub hatch_spacing: f64,
    /// Feathering line width (× face), > 0.
    pub hatch_width: f64,
    /// Feathering direction in degrees.
    pub hatch_angle: f64,
    /// Fill hair masses with solid black.
    pub solid_hair: bool,
    /// Draw hair detail strands in paper colour over solid hair (white ink).
    pub white_strands: bool,
    /// Flattening tolerance in scene units, > 0.
    pub tolerance: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            ink: Color::rgb(0x0c, 0x0b, 0x0b),
            paper: Color::WHITE,
            line_scale: 1.15,
            nib_angle: 40.0,
            nib_ratio: 0.3,
            min_taper: 0.7,
            jitter: 0.002,
            hatch_spacing: 0.026,
            hatch_width: 0.007,
            hatch_angle: 62.0,
            solid_hair: true,
            white_strands: true,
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
        if !(self.nib_ratio > 0.0 && self.nib_ratio <= 1.0) {
            return Err(err(format!(
                "option `nib_ratio` must be in (0, 1], not {}",
                self.nib_ratio
            )));
        }
        if !(0.0..=1.0).contains(&self.min_taper) {
            return Err(err(format!(
                "option `min_taper` must be between 0 and 1, not {}",
                self.min_taper
            )));
        }
        if !(0.0..=0.05).contains(&self.jitter) {
            return Err(err(format!(
                "option `jitter` must be between 0 and 0.05, not {}",
                self.jitter
            )));
        }
        if !(self.nib_angle.is_finite() && self.hatch_angle.is_finite()) {
            return Err(err(
                "options `nib_angle` and `hatch_angle` must be numbers of degrees".to_string(),
            ));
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

/// The ink style (stateless; all knobs come from [`StyleInput::options`]).
#[derive(Clone, Copy, Debug, Default)]
pub struct InkStyle;

/// The style as a trait object (the plugin entry point).
pub fn style() -> Box<dyn Style> {
    Box::new(InkStyle)
}

impl Style for InkStyle {
    fn name(&self) -> &str {
        NAME
    }

    fn description(&self) -> &str {
        "black brush ink on white: calligraphic lines, spotted blacks, feathered shadows"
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

/// What an inker does with a region.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Treatment {
    /// Paper colour (occludes what is behind).
    Paper,
    /// Solid ink.
    Solid,
    /// Feathered with parallel tapered lines.
    Feather,
    /// Fine hatching on paper (irises).
    Fine,
    /// Short diagonal strokes (blush).
    Blush,
    /// Sparse feathering lifting off one edge (clothes: present but light).
    Cloth,
}

fn treatment(o: &Options, s: &Stroke) -> Treatment {
    use FillClass as C;
    match (s.role, s.fill) {
        (Role::Highlight, _) => Treatment::Paper,
        (Role::Shading, Some(C::HairShadow | C::MouthInterior | C::Pupil)) => Treatment::Solid,
        (Role::Shading, _) => Treatment::Feather,
        (_, Some(C::Pupil | C::MouthInterior | C::Brow | C::HairShadow)) => Treatment::Solid,
        // Facial hair (a moustache or beard drawn on the mouth or the face) is feathered, not
        // spotted black: a solid blob would swallow the lips and the mouth's expression.
        (_, Some(C::Hair)) if o.solid_hair && s.part == Part::Hair => Treatment::Solid,
        (_, Some(C::Hair)) => Treatment::Feather,
        (_, Some(C::Iris)) => Treatment::Fine,
        (_, Some(C::Blush)) => Treatment::Blush,
        (Role::Fill, Some(C::Cloth)) => Treatment::Cloth,
        _ => Treatment::Paper,
    }
}

fn draw_stroke(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let o = ctx.o;
    let region = matches!(s.role, Role::Fill | Role::Shading | Role::Highlight);
    let t = treatment(o, s);
    if region && kit::in_pass(s, "fill", true) {
        match t {
            Treatment::Paper | Treatment::Fine | Treatment::Cloth => fill(s, o.paper, scene),
            Treatment::Solid => fill(s, o.ink, scene),
            Treatment::Feather | Treatment::Blush => {}
        }
    }
    let hatch_default = region
        && matches!(
            t,
            Treatment::Feather | Treatment::Fine | Treatment::Blush | Treatment::Cloth
        );
    if kit::in_pass(s, "hatch", hatch_default) {
        feather(ctx, s, t, scene);
    }
    let line_default =
        matches!(s.role, Role::Outline | Role::Detail) || (region && t == Treatment::Fine);
    if kit::in_pass(s, "outline", line_default) {
        let white = o.white_strands
            && o.solid_hair
            && s.role == Role::Detail
            && s.part == facetoon_sdk::style::Part::Hair;
        brush_line(ctx, s, if white { o.paper } else { o.ink }, scene);
    }
    if s.role == Role::Fill && s.fill == Some(FillClass::Lips) && kit::in_pass(s, "outline", true) {
        lip_lines(ctx, s, scene);
    }
}

fn fill(s: &Stroke, color: Color, scene: &mut Scene) {
    scene.push(
        s.path.clone(),
        Paint::Fill {
            color,
            rule: FillRule::NonZero,
        },
        1.0,
        kit::item_order(s, 0),
    );
}

/// A calligraphic brush line: width by direction against the nib, times the pressure taper.
fn brush_line(ctx: &Ctx<'_>, s: &Stroke, color: Color, scene: &mut Scene) {
    let o = ctx.o;
    let mut rng = Rng::for_id(ctx.seed, &s.id);
    let width = sane(s.width);
    if width <= 0.0 {
        return;
    }
    // Small outputs shrink template widths below what reads as a black line: keep at least
    // 0.9 % of the face (≈ 0.6 px at 256 px) and 0.8 px.
    let floor = (0.009 * ctx.face).max(0.8);
    let nominal = (width * o.line_scale).max(floor) * (1.0 + 0.08 * rng.signed()) * lid_boost(s);
    let closed = s.closed || s.path.elements().last() == Some(&kurbo::PathEl::ClosePath);
    let taper = if closed {
        0.0
    } else {
        sane(s.taper).clamp(o.min_taper, 1.0)
    };
    let path = jitter(&s.path, o.jitter * ctx.face, 4, &mut rng, o.tolerance);
    brush_path(
        ctx,
        &path,
        nominal,
        taper,
        color,
        scene,
        kit::item_order(s, 2),
    );
}

/// Width factor of a stroke: an inker lays the upper eyelid in with a heavier brush
/// (`1.35` for an eye outline whose id names the upper lid, else `1`).
fn lid_boost(s: &Stroke) -> f64 {
    use facetoon_sdk::style::Part;
    let eye = matches!(s.part, Part::EyeL | Part::EyeR);
    if eye && s.role == Role::Outline && s.id.contains("upper") {
        1.35
    } else {
        1.0
    }
}

/// Pushes `path` inked with the nib: `w(t, d) = taper(t) · nominal · (r + (1 − r)|d × nib|)`.
fn brush_path(
    ctx: &Ctx<'_>,
    path: &BezPath,
    nominal: f64,
    taper: f64,
    color: Color,
    scene: &mut Scene,
    order: i32,
) {
    let o = ctx.o;
    if !(nominal.is_finite() && nominal > 0.0) {
        return;
    }
    let profile = taper_profile(taper, nominal);
    let nib = Vec2::new(
        o.nib_angle.to_radians().cos(),
        o.nib_angle.to_radians().sin(),
    );
    let r = o.nib_ratio;
    let width = move |t: f64, d: Vec2| profile(t) * (r + (1.0 - r) * nib.cross(d).abs());
    let outline = variable_width_outline_dir(path, width, o.tolerance);
    if outline.elements().is_empty() {
        return;
    }
    scene.push(
        outline,
        Paint::Fill {
            color,
            rule: FillRule::NonZero,
        },
        1.0,
        order,
    );
}

/// The lower (`lower = true`) or upper boundary of a closed region between its leftmost and
/// rightmost points, as an open polyline from left to right, or `None` for a degenerate
/// region. The boundary chosen is the one of the two chains with the larger (smaller) mean y.
fn region_arc(path: &BezPath, lower: bool, tolerance: f64) -> Option<Vec<Point>> {
    let poly = flatten(path, tolerance)
        .into_iter()
        .max_by_key(|p| p.points.len())?;
    let pts = poly.points;
    let n = pts.len();
    if n < 4 {
        return None;
    }
    let by_x = |a: &&Point, b: &&Point| a.x.total_cmp(&b.x);
    let left = pts.iter().enumerate().min_by(|a, b| by_x(&a.1, &b.1))?.0;
    let right = pts.iter().enumerate().max_by(|a, b| by_x(&a.1, &b.1))?.0;
    if left == right {
        return None;
    }
    let chain = |from: usize, to: usize| -> Vec<Point> {
        let len = (to + n - from) % n;
        (0..=len).map(|k| pts[(from + k) % n]).collect()
    };
    let mean_y = |c: &[Point]| c.iter().map(|p| p.y).sum::<f64>() / c.len() as f64;
    let a = chain(left, right);
    let mut b = chain(right, left);
    b.reverse();
    let a_lower = mean_y(&a) > mean_y(&b);
    Some(if a_lower == lower { a } else { b })
}

/// The part of polyline `pts` between arc-length fractions `a < b`, as a path.
fn sub_arc(pts: &[Point], a: f64, b: f64) -> BezPath {
    let mut cum = vec![0.0];
    for w in pts.windows(2) {
        cum.push(cum[cum.len() - 1] + w[0].distance(w[1]));
    }
    let total = cum[cum.len() - 1];
    let mut out = BezPath::new();
    if !total.is_finite() || total <= 0.0 {
        return out;
    }
    let at = |s: f64| -> Point {
        let i = cum.partition_point(|&c| c < s).clamp(1, pts.len() - 1);
        let span = cum[i] - cum[i - 1];
        let t = if span > 0.0 {
            (s - cum[i - 1]) / span
        } else {
            0.0
        };
        pts[i - 1].lerp(pts[i], t.clamp(0.0, 1.0))
    };
    let (sa, sb) = (a * total, b * total);
    out.move_to(at(sa));
    for (p, &c) in pts.iter().zip(&cum) {
        if c > sa && c < sb {
            out.line_to(*p);
        }
    }
    out.line_to(at(sb));
    out
}

/// How an inker finishes the lips: the lower lip gets a short, heavy, tapered crescent under
/// its middle (contour and spot shadow in one stroke), the upper lip a light tapered outline
/// that stops short of the corners. Which lip a region is comes from its id (`…lower…`).
fn lip_lines(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let o = ctx.o;
    let lower = s.id.contains("lower");
    let Some(arc) = region_arc(&s.path, lower, o.tolerance) else {
        return;
    };
    let base = sane(s.width).max(1.0) * o.line_scale;
    // The upper lip's top arc at a real line weight (a hairline made lips vanish), the lower
    // lip's shadowed underside heavier, as an inker accents it.
    let (a, b, nominal) = if lower {
        (0.22, 0.78, (base * 1.8).max(0.028 * ctx.face))
    } else {
        (0.06, 0.94, (base * 0.9).max(0.014 * ctx.face))
    };
    let mut rng = Rng::for_id(ctx.seed, &s.id).fork(0x11b);
    let path = jitter(
        &sub_arc(&arc, a, b),
        o.jitter * ctx.face,
        4,
        &mut rng,
        o.tolerance,
    );
    brush_path(
        ctx,
        &path,
        nominal,
        1.0,
        o.ink,
        scene,
        kit::item_order(s, 2),
    );
}

/// Parallel tapered ink strokes clipped to the region (feathering, iris hatching, blush).
fn feather(ctx: &Ctx<'_>, s: &Stroke, t: Treatment, scene: &mut Scene) {
    let o = ctx.o;
    let mut rng = Rng::for_id(ctx.seed, &s.id).fork(0xfea7);
    let (spacing, width, angle, keep) = match t {
        Treatment::Fine => (0.45, 0.45, o.hatch_angle + 90.0, 1.0),
        Treatment::Blush => (0.9, 0.8, -62.0, 0.6),
        Treatment::Cloth => (1.7, 0.9, o.hatch_angle, 0.35),
        _ => (1.0, 1.0, o.hatch_angle, 0.85),
    };
    let spacing = o.hatch_spacing * ctx.face * spacing;
    let width = o.hatch_width * ctx.face * width;
    let angle = (angle + rng.range(-4.0, 4.0)).to_radians();
    let mut shape = BezPath::new();
    for line in hatch(&s.path, angle, spacing) {
        if (line.p1 - line.p0).hypot() < width * 2.0 {
            continue;
        }
        // Feathering starts at the dark edge and lifts off: keep a random share of each row,
        // anchored at the row's start (blush strokes are centred short dashes).
        let (a, b) = if t == Treatment::Blush {
            (0.2, 0.8)
        } else {
            (0.0, rng.range(keep * 0.6, keep))
        };
        let mut seg = BezPath::new();
        seg.move_to(line.p0.lerp(line.p1, a));
        seg.line_to(line.p0.lerp(line.p1, b));
        let w = width * rng.range(0.8, 1.2);
        shape.extend(variable_width_outline(
            &seg,
            taper_profile(0.85, w),
            o.tolerance * 2.0,
        ));
    }
    if !shape.elements().is_empty() {
        scene.push(
            shape,
            Paint::Fill {
                color: o.ink,
                rule: FillRule::NonZero,
            },
            1.0,
            kit::item_order(s, 1),
        );
    }
}

/// `v` if finite and ≥ 0, else 0.
fn sane(v: f64) -> f64 {
    if v.is_finite() {
        v.max(0.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::{Ellipse, Shape};

    #[test]
    fn region_arc_picks_the_lower_or_upper_boundary_left_to_right() {
        let e = Ellipse::new((100.0, 50.0), (40.0, 10.0), 0.0).to_path(0.05);
        for lower in [true, false] {
            let arc = region_arc(&e, lower, 0.1).unwrap();
            let (first, last) = (arc[0], arc[arc.len() - 1]);
            assert!((first.x - 60.0).abs() < 0.5 && (last.x - 140.0).abs() < 0.5);
            for p in &arc {
                let below = p.y >= 50.0 - 1e-6;
                let above = p.y <= 50.0 + 1e-6;
                assert!(if lower { below } else { above }, "{p:?} lower={lower}");
            }
        }
    }

    #[test]
    fn sub_arc_keeps_the_requested_length_fraction() {
        let pts = [
            Point::new(0.0, 0.0),
            Point::new(10.0, 0.0),
            Point::new(10.0, 10.0),
        ];
        let p = sub_arc(&pts, 0.25, 0.75);
        let v: Vec<Point> = flatten(&p, 0.01).remove(0).points;
        assert_eq!(v.first().copied(), Some(Point::new(5.0, 0.0)));
        assert_eq!(v.last().copied(), Some(Point::new(10.0, 5.0)));
        assert!(sub_arc(&[Point::ORIGIN, Point::ORIGIN], 0.0, 1.0)
            .elements()
            .is_empty());
    }
}
