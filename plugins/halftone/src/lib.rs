#![warn(missing_docs)]
//! The `halftone` style: a screen-printed comic page.
//!
//! - newsprint background; every coloured region is printed as a **Ben-Day dot screen**: a pale
//!   flat tint of its colour under round dots of a saturated ink of the same hue, the dots'
//!   area proportional to how dark the colour is (`coverage = (1 − luminance)`, capped);
//! - dark regions (hair, pupils, mouth interior, above `solid_above`) print as solid colour;
//! - shadows get a second, finer screen of dark dots at another angle (as a second plate);
//! - lines are bold black ink with a pressure taper;
//! - the colour plates are offset from the line plate by a small seeded vector
//!   (misregistration), the charm of cheap print.
//!
//! The dot screen is fixed to the page (not to the face): dots do not swim during an
//! animation, as on a printed page. Randomness comes from `(seed, stroke id)` only.
//!
//! Built only as a dynamic library: facetoon loads it through `plugins/halftone/plugin.ron`.

use facetoon_sdk::brush::{flatten, taper_profile, variable_width_outline, Polyline, Rng};
use facetoon_sdk::kurbo::{BezPath, Circle, Point, Shape as _, Vec2};
use facetoon_sdk::{kit, Color, FillRule, Paint, Result, Role, Scene, Stroke, Style, StyleInput};
use serde::Deserialize;

/// The style's name.
pub const NAME: &str = "halftone";

/// Most dots in one region's screen; a finer screen is coarsened to fit.
const MAX_DOTS: f64 = 60_000.0;

/// Options (see `plugin.ron` for their declared ranges).
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Options {
    /// Newsprint colour.
    pub paper: Color,
    /// Line and solid-black ink.
    pub ink: Color,
    /// Distance between dots (× face), > 0.
    pub dot_spacing: f64,
    /// Screen angle in degrees.
    pub screen_angle: f64,
    /// Largest share of a region the dots cover, in (0, 0.95].
    pub max_coverage: f64,
    /// Regions darker than this (1 − luminance) print solid, in [0, 1].
    pub solid_above: f64,
    /// Least saturation of dot inks, in [0, 1].
    pub saturation: f64,
    /// Strength of the flat tint under the dots, in [0, 1].
    pub tint: f64,
    /// Multiplier of each line's width, > 0.
    pub line_scale: f64,
    /// Minimum pressure taper, in [0, 1].
    pub min_taper: f64,
    /// Colour-plate offset (× face), in [0, 0.1].
    pub misregistration: f64,
    /// Flattening tolerance, > 0.
    pub tolerance: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            paper: Color::rgb(0xfb, 0xf5, 0xe6),
            ink: Color::rgb(0x16, 0x13, 0x14),
            dot_spacing: 0.05,
            screen_angle: 45.0,
            max_coverage: 0.78,
            solid_above: 0.6,
            saturation: 0.65,
            tint: 0.35,
            line_scale: 1.35,
            min_taper: 0.5,
            misregistration: 0.01,
            tolerance: 0.2,
        }
    }
}

impl Options {
    /// Parses and validates RON options (empty ⇒ defaults).
    pub fn parse(text: &str) -> Result<Options> {
        let o: Options = kit::parse_options(NAME, text)?;
        let checks = [
            ("dot_spacing", o.dot_spacing, 0.01, 0.5),
            ("screen_angle", o.screen_angle, -360.0, 360.0),
            ("max_coverage", o.max_coverage, 0.05, 0.95),
            ("solid_above", o.solid_above, 0.0, 1.0),
            ("saturation", o.saturation, 0.0, 1.0),
            ("tint", o.tint, 0.0, 1.0),
            ("line_scale", o.line_scale, 0.05, 10.0),
            ("min_taper", o.min_taper, 0.0, 1.0),
            ("misregistration", o.misregistration, 0.0, 0.1),
            ("tolerance", o.tolerance, 0.01, 5.0),
        ];
        for (name, v, lo, hi) in checks {
            if !(v >= lo && v <= hi) {
                return Err(kit::error(
                    NAME,
                    format!("option `{name}` must be in {lo}..={hi}, not {v}"),
                ));
            }
        }
        Ok(o)
    }
}

/// The halftone style.
#[derive(Clone, Copy, Debug, Default)]
pub struct Halftone;

impl Style for Halftone {
    fn name(&self) -> &str {
        NAME
    }
    fn description(&self) -> &str {
        "screen-printed comic: Ben-Day dot screens, solid blacks, bold ink lines"
    }
    fn render(&self, input: &StyleInput<'_>) -> Result<Scene> {
        kit::guarded(NAME, || render(input))
    }
}

/// Relative luminance in [0, 1] (sRGB weights, no linearisation: a print tone, not physics).
fn luminance(c: Color) -> f64 {
    (0.299 * f64::from(c.r) + 0.587 * f64::from(c.g) + 0.114 * f64::from(c.b)) / 255.0
}

/// `c` mixed with `d`: `t = 0` gives `c`, `t = 1` gives `d`.
fn mix(c: Color, d: Color, t: f64) -> Color {
    let m = |a: u8, b: u8| (f64::from(a) + (f64::from(b) - f64::from(a)) * t).round() as u8;
    Color::rgb(m(c.r, d.r), m(c.g, d.g), m(c.b, d.b))
}

/// The printing ink of a colour: its hue with at least `min_sat` saturation, value ≤ 0.9.
fn ink_of(c: Color, min_sat: f64) -> Color {
    let (r, g, b) = (
        f64::from(c.r) / 255.0,
        f64::from(c.g) / 255.0,
        f64::from(c.b) / 255.0,
    );
    let max = r.max(g).max(b);
    let min = r.min(g).min(b);
    let d = max - min;
    if d < 1e-6 {
        // A grey prints as grey dots.
        let v = (max * 0.55 * 255.0).round() as u8;
        return Color::rgb(v, v, v);
    }
    let h = if max == r {
        ((g - b) / d).rem_euclid(6.0)
    } else if max == g {
        (b - r) / d + 2.0
    } else {
        (r - g) / d + 4.0
    };
    let s = (d / max).max(min_sat);
    let v = max.min(0.9);
    let chroma = v * s;
    let x = chroma * (1.0 - ((h % 2.0) - 1.0).abs());
    let (r1, g1, b1) = match h as u32 {
        0 => (chroma, x, 0.0),
        1 => (x, chroma, 0.0),
        2 => (0.0, chroma, x),
        3 => (0.0, x, chroma),
        4 => (x, 0.0, chroma),
        _ => (chroma, 0.0, x),
    };
    let m = v - chroma;
    let to = |v: f64| ((v + m) * 255.0).round().clamp(0.0, 255.0) as u8;
    Color::rgb(to(r1), to(g1), to(b1))
}

struct Ctx<'a> {
    o: &'a Options,
    input: &'a StyleInput<'a>,
    /// Colour-plate offset.
    plate: Vec2,
    /// Dot pitch in scene units.
    pitch: f64,
}

fn render(input: &StyleInput<'_>) -> Result<Scene> {
    let o = Options::parse(input.options)?;
    kit::check_canvas(NAME, input)?;
    let mut rng = Rng::from_seed(input.seed ^ 0x4a1f_70e5);
    let angle = rng.range(0.0, std::f64::consts::TAU);
    let plate = Vec2::new(angle.cos(), angle.sin()) * (o.misregistration * input.face_scale);
    let pitch = (o.dot_spacing * input.face_scale).max(2.5);
    let ctx = Ctx {
        o: &o,
        input,
        plate,
        pitch,
    };
    let mut scene = Scene::new(input.width, input.height, Some(o.paper));
    for s in input.strokes {
        // Clipped as the rig says (irises to the lid opening, teeth to the lips, hidden nose
        // wrinkles).
        kit::draw_clipped(&mut scene, s, |scene| draw_stroke(&ctx, s, scene));
    }
    Ok(scene)
}

fn draw_stroke(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let region = matches!(s.role, Role::Fill | Role::Shading | Role::Highlight);
    if region && kit::in_pass(s, "fill", true) {
        print_region(ctx, s, scene);
    }
    let line = matches!(s.role, Role::Outline | Role::Detail);
    if kit::in_pass(s, "outline", line) {
        ink_line(ctx, s, scene);
    }
}

/// The region's polygons (finite, within the brush limits), shifted by `offset`.
fn polygons(s: &Stroke, tolerance: f64, offset: Vec2) -> Vec<Polyline> {
    flatten(&s.path, tolerance)
        .into_iter()
        .filter(|p| p.points.len() >= 3)
        .map(|p| Polyline::new(p.points.into_iter().map(|q| q + offset), true))
        .collect()
}

fn polygon_path(polys: &[Polyline]) -> BezPath {
    let mut path = BezPath::new();
    for p in polys {
        path.move_to(p.points[0]);
        for q in &p.points[1..] {
            path.line_to(*q);
        }
        path.close_path();
    }
    path
}

/// Even-odd point-in-polygons test.
fn inside(polys: &[Polyline], p: Point) -> bool {
    let mut c = false;
    for poly in polys {
        let pts = &poly.points;
        let mut j = pts.len() - 1;
        for i in 0..pts.len() {
            let (a, b) = (pts[i], pts[j]);
            if (a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x {
                c = !c;
            }
            j = i;
        }
    }
    c
}

/// Round dots of radius `radius(p)` on a square screen of `pitch` at `angle_deg`, anchored at
/// the page origin, wherever the centre falls inside `polys`. One path of circles.
fn dot_screen(
    polys: &[Polyline],
    pitch: f64,
    angle_deg: f64,
    radius: impl Fn(Point) -> f64,
) -> BezPath {
    let mut out = BezPath::new();
    let (mut lo, mut hi) = (
        Point::new(f64::INFINITY, f64::INFINITY),
        Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
    );
    for p in polys.iter().flat_map(|p| &p.points) {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    if !(lo.x.is_finite() && hi.x.is_finite()) {
        return out;
    }
    let cells = ((hi.x - lo.x) / pitch + 2.0) * ((hi.y - lo.y) / pitch + 2.0);
    let pitch = if cells > MAX_DOTS {
        pitch * (cells / MAX_DOTS).sqrt()
    } else {
        pitch
    };
    let (sin, cos) = angle_deg.to_radians().sin_cos();
    // Screen axes u = (cos, sin), v = (−sin, cos); bounds of the box in screen coordinates.
    let corners = [lo, Point::new(hi.x, lo.y), hi, Point::new(lo.x, hi.y)];
    let (mut ulo, mut uhi, mut vlo, mut vhi) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for c in corners {
        let (u, v) = (c.x * cos + c.y * sin, -c.x * sin + c.y * cos);
        ulo = ulo.min(u);
        uhi = uhi.max(u);
        vlo = vlo.min(v);
        vhi = vhi.max(v);
    }
    let (i0, i1) = ((ulo / pitch).floor() as i64, (uhi / pitch).ceil() as i64);
    let (j0, j1) = ((vlo / pitch).floor() as i64, (vhi / pitch).ceil() as i64);
    for i in i0..=i1 {
        for j in j0..=j1 {
            let (u, v) = (i as f64 * pitch, j as f64 * pitch);
            let p = Point::new(u * cos - v * sin, u * sin + v * cos);
            if inside(polys, p) {
                let r = radius(p);
                if r > 0.05 {
                    out.extend(Circle::new(p, r).path_elements(0.1));
                }
            }
        }
    }
    out
}

fn fill(color: Color) -> Paint {
    Paint::Fill {
        color,
        rule: FillRule::NonZero,
    }
}

fn print_region(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let o = ctx.o;
    let polys = polygons(s, o.tolerance, ctx.plate);
    if polys.is_empty() {
        return;
    }
    let shape = polygon_path(&polys);
    let class = s.fill.unwrap_or(facetoon_sdk::FillClass::Skin);
    let color = ctx.input.palette.color(class);
    let order = |layer| kit::item_order(s, layer);
    match s.role {
        Role::Highlight => {
            scene.push(shape, fill(mix(color, o.paper, 0.3)), 1.0, order(2));
        }
        Role::Shading => {
            // A second plate: fine dark dots at a crossing angle over a light tint.
            scene.push(shape, fill(mix(color, o.paper, 0.5)), o.tint, order(0));
            let ink = ink_of(color, o.saturation);
            let dark = mix(ink, o.ink, 0.55);
            let pitch = ctx.pitch * 0.75;
            let r = pitch * (0.42f64 / std::f64::consts::PI).sqrt();
            let dots = dot_screen(&polys, pitch, o.screen_angle + 30.0, |_| r);
            scene.push(dots, fill(dark), 0.9, order(1));
        }
        _ => {
            let tone = 1.0 - luminance(color);
            if tone >= o.solid_above {
                scene.push(shape, fill(color), 1.0, order(0));
                return;
            }
            scene.push(shape, fill(mix(o.paper, color, o.tint)), 1.0, order(0));
            // Dot area ∝ tone, lifted so even pale colours show a sparse screen.
            let coverage = (0.08 + tone * 1.3).min(o.max_coverage);
            let r = ctx.pitch * (coverage / std::f64::consts::PI).sqrt();
            let dots = dot_screen(&polys, ctx.pitch, o.screen_angle, |_| r);
            if !dots.elements().is_empty() {
                scene.push(dots, fill(ink_of(color, o.saturation)), 1.0, order(1));
            }
        }
    }
}

fn ink_line(ctx: &Ctx<'_>, s: &Stroke, scene: &mut Scene) {
    let o = ctx.o;
    let mut rng = Rng::for_id(ctx.input.seed, &s.id);
    let nominal = if s.width.is_finite() && s.width > 0.0 {
        s.width.min(ctx.input.face_scale)
    } else {
        1.0
    };
    let weight = nominal * o.line_scale * rng.range(0.85, 1.15);
    let floor = ctx.input.face_scale * if s.role == Role::Detail { 0.011 } else { 0.017 };
    let taper = if s.taper.is_finite() {
        s.taper.clamp(0.0, 1.0).max(o.min_taper)
    } else {
        o.min_taper
    };
    let outline = variable_width_outline(
        &s.path,
        taper_profile(taper, weight.max(floor)),
        o.tolerance,
    );
    if !outline.elements().is_empty() {
        scene.push(outline, fill(o.ink), 1.0, kit::item_order(s, 3));
    }
}

facetoon_sdk::export_style!(Halftone);

#[cfg(test)]
mod tests {
    use super::*;

    /// The style against the SDK's conformance kit (compiled into this crate's test harness;
    /// facetoon itself only ever loads it as a library).
    #[test]
    fn conforms_to_the_style_contract() {
        facetoon_sdk::conformance::check_all(&Halftone);
    }

    #[test]
    fn options_are_validated() {
        assert!(Options::parse("").is_ok());
        assert!(Options::parse("dot_spacing: 0.1, ink: \"#000000\"").is_ok());
        for bad in ["(dot_spacing: 0.0)", "(tint: 2.0)", "(dots: 1)"] {
            assert!(Options::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn inks_keep_the_hue_and_gain_saturation() {
        let skin = Color::rgb(0xf2, 0xd0, 0xb4);
        let ink = ink_of(skin, 0.65);
        assert!(ink.r > ink.g && ink.g > ink.b, "{ink:?}");
        assert!(f64::from(ink.r - ink.b) / f64::from(ink.r) >= 0.64);
        let grey = ink_of(Color::rgb(200, 200, 200), 0.9);
        assert_eq!((grey.r, grey.g), (grey.g, grey.b));
    }

    #[test]
    fn dot_area_follows_the_coverage() {
        // A 200 × 200 square, pitch 8, coverage 0.3: dots cover ≈ 30 % of it.
        let sq = Polyline::new(
            [
                Point::new(0.0, 0.0),
                Point::new(200.0, 0.0),
                Point::new(200.0, 200.0),
                Point::new(0.0, 200.0),
            ],
            true,
        );
        let r = 8.0 * (0.3f64 / std::f64::consts::PI).sqrt();
        let dots = dot_screen(std::slice::from_ref(&sq), 8.0, 45.0, |_| r);
        let area: f64 = dots.area().abs();
        let share = area / 40_000.0;
        assert!((share - 0.3).abs() < 0.02, "{share}");
    }
}
