//! The serialised form of what crosses the C ABI: a frame's input, the returned scene, and the
//! style's info. Little-endian, length-prefixed, no padding, so it does not depend on either
//! side's struct layout or compiler.
//!
//! Layouts (`str` = `u32` byte length + UTF-8; `path` = `u32` element count, then per element
//! a tag `u8` (0 move, 1 line, 2 quad, 3 cubic, 4 close) and its points as `f64` x, y; `rgba` =
//! 4 bytes; enums are `u8` indices into the order of their declaration):
//!
//! - input: `"FTI1"`, width, height, face_scale `f64`, seed, frame `u64`, options `str`,
//!   the 16 palette colours `rgba` (declaration order of [`Palette`]), `u32` stroke count, and
//!   per stroke: id `str`, part `u8`, role `u8`, order `i32`, width, taper `f64`, closed `u8`,
//!   fill `u8` (255 = none), `u32` pass count + `str`s, path;
//! - scene: `"FTS1"`, width, height `f64`, background flag `u8` + `rgba`, `u32` item count, and
//!   per item: path, paint tag `u8` (0 fill, 1 stroke), `rgba`, then fill rule `u8` or stroke
//!   width `f64` + cap `u8` + join `u8`, opacity `f64`, order `i32`;
//! - info: `"FTN1"`, name `str`, description `str`, `u32` β count + (component `u8`, β `f64`).
//!
//! Decoding never panics and never trusts a count: every read is bounds-checked, counts are
//! checked against the bytes left and against [`Limits`] before anything is allocated.

use std::collections::BTreeMap;

use kurbo::{BezPath, PathEl, Point};

use crate::scene::{Cap, Color, FillRule, Item, Join, Paint, Scene};
use crate::style::{FillClass, Palette, Part, Role, Stroke, Style, StyleInput};
use crate::Component;

const PARTS: [Part; 11] = [
    Part::EyeL,
    Part::EyeR,
    Part::BrowL,
    Part::BrowR,
    Part::Nose,
    Part::Mouth,
    Part::Contour,
    Part::Hair,
    Part::Ears,
    Part::Neck,
    Part::Other,
];
const ROLES: [Role; 5] = [
    Role::Outline,
    Role::Fill,
    Role::Shading,
    Role::Highlight,
    Role::Detail,
];
const CLASSES: [FillClass; 14] = [
    FillClass::Skin,
    FillClass::SkinShadow,
    FillClass::Hair,
    FillClass::HairShadow,
    FillClass::Lips,
    FillClass::MouthInterior,
    FillClass::Teeth,
    FillClass::Sclera,
    FillClass::Iris,
    FillClass::Pupil,
    FillClass::Highlight,
    FillClass::Brow,
    FillClass::Cloth,
    FillClass::Blush,
];

/// What the host accepts in a plugin's scene. A scene beyond these limits is an error that
/// names the plugin, not an out-of-memory crash or a frozen rasteriser.
#[derive(Clone, Debug, PartialEq)]
pub struct Limits {
    /// Most items in one scene.
    pub max_items: usize,
    /// Most path elements over all items.
    pub max_elements: usize,
    /// Largest canvas side, in scene units.
    pub max_side: f64,
    /// Largest absolute coordinate (and stroke width).
    pub max_coord: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_items: 200_000,
            max_elements: 4_000_000,
            max_side: 16_384.0,
            max_coord: crate::brush::MAX_COORD,
        }
    }
}

fn index_of<T: PartialEq + Copy>(all: &[T], v: T) -> u8 {
    all.iter().position(|x| *x == v).unwrap_or(0) as u8
}

// ---------------------------------------------------------------------------------------------
// Writing.
// ---------------------------------------------------------------------------------------------

#[derive(Default)]
struct W(Vec<u8>);

impl W {
    fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn len(&mut self, n: usize) {
        self.u32(u32::try_from(n).unwrap_or(u32::MAX));
    }
    fn i32(&mut self, v: i32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn str(&mut self, s: &str) {
        self.len(s.len());
        self.0.extend_from_slice(s.as_bytes());
    }
    fn color(&mut self, c: Color) {
        self.0.extend_from_slice(&[c.r, c.g, c.b, c.a]);
    }
    fn pt(&mut self, p: Point) {
        self.f64(p.x);
        self.f64(p.y);
    }
    /// An optional clip path: a flag byte, then the path.
    fn clip(&mut self, p: Option<&BezPath>) {
        match p {
            Some(p) => {
                self.u8(1);
                self.path(p);
            }
            None => self.u8(0),
        }
    }
    fn path(&mut self, p: &BezPath) {
        let els = p.elements();
        self.len(els.len());
        for el in els {
            match *el {
                PathEl::MoveTo(a) => {
                    self.u8(0);
                    self.pt(a);
                }
                PathEl::LineTo(a) => {
                    self.u8(1);
                    self.pt(a);
                }
                PathEl::QuadTo(a, b) => {
                    self.u8(2);
                    self.pt(a);
                    self.pt(b);
                }
                PathEl::CurveTo(a, b, c) => {
                    self.u8(3);
                    self.pt(a);
                    self.pt(b);
                    self.pt(c);
                }
                PathEl::ClosePath => self.u8(4),
            }
        }
    }
}

fn palette_colors(p: &Palette) -> [Color; 16] {
    [
        p.skin,
        p.skin_shadow,
        p.hair,
        p.hair_shadow,
        p.lips,
        p.mouth_interior,
        p.teeth,
        p.sclera,
        p.iris,
        p.pupil,
        p.highlight,
        p.brow,
        p.cloth,
        p.blush,
        p.line,
        p.background,
    ]
}

fn palette_from(c: [Color; 16]) -> Palette {
    Palette {
        skin: c[0],
        skin_shadow: c[1],
        hair: c[2],
        hair_shadow: c[3],
        lips: c[4],
        mouth_interior: c[5],
        teeth: c[6],
        sclera: c[7],
        iris: c[8],
        pupil: c[9],
        highlight: c[10],
        brow: c[11],
        cloth: c[12],
        blush: c[13],
        line: c[14],
        background: c[15],
    }
}

/// Encodes one frame's input.
pub fn encode_input(input: &StyleInput<'_>) -> Vec<u8> {
    let mut w = W(Vec::with_capacity(256 + input.strokes.len() * 200));
    w.0.extend_from_slice(b"FTI1");
    w.f64(input.width);
    w.f64(input.height);
    w.f64(input.face_scale);
    w.u64(input.seed);
    w.u64(input.frame as u64);
    w.str(input.options);
    for c in palette_colors(input.palette) {
        w.color(c);
    }
    w.len(input.strokes.len());
    for s in input.strokes {
        w.str(&s.id);
        w.u8(index_of(&PARTS, s.part));
        w.u8(index_of(&ROLES, s.role));
        w.i32(s.order);
        w.f64(s.width);
        w.f64(s.taper);
        w.u8(u8::from(s.closed));
        w.u8(s.fill.map_or(255, |f| index_of(&CLASSES, f)));
        w.len(s.passes.len());
        for p in &s.passes {
            w.str(p);
        }
        w.path(&s.path);
        w.clip(s.clip.as_ref());
    }
    w.0
}

/// Encodes a scene.
pub fn encode_scene(scene: &Scene) -> Vec<u8> {
    let elements: usize = scene.items.iter().map(|i| i.path.elements().len()).sum();
    let mut w = W(Vec::with_capacity(
        64 + scene.items.len() * 40 + elements * 49,
    ));
    w.0.extend_from_slice(b"FTS1");
    w.f64(scene.width);
    w.f64(scene.height);
    match scene.background {
        Some(c) => {
            w.u8(1);
            w.color(c);
        }
        None => {
            w.u8(0);
            w.color(Color::BLACK);
        }
    }
    w.len(scene.items.len());
    for it in &scene.items {
        w.path(&it.path);
        match &it.paint {
            Paint::Fill { color, rule } => {
                w.u8(0);
                w.color(*color);
                w.u8(match rule {
                    FillRule::NonZero => 0,
                    FillRule::EvenOdd => 1,
                });
            }
            Paint::Stroke {
                color,
                width,
                cap,
                join,
            } => {
                w.u8(1);
                w.color(*color);
                w.f64(*width);
                w.u8(match cap {
                    Cap::Butt => 0,
                    Cap::Round => 1,
                    Cap::Square => 2,
                });
                w.u8(match join {
                    Join::Miter => 0,
                    Join::Round => 1,
                    Join::Bevel => 2,
                });
            }
        }
        w.f64(it.opacity);
        w.i32(it.order);
        w.clip(it.clip.as_ref());
    }
    w.0
}

/// A style's identity as the host sees it.
#[derive(Clone, Debug, PartialEq)]
pub struct Info {
    /// Short name.
    pub name: String,
    /// One line for listings.
    pub description: String,
    /// Per-component β overrides.
    pub betas: BTreeMap<Component, f64>,
    /// The style's acting curve ([`Style::acting`]).
    pub acting: BTreeMap<Component, f64>,
}

/// Encodes a style's [`Info`].
pub fn encode_info(style: &dyn Style) -> Vec<u8> {
    let mut w = W::default();
    w.0.extend_from_slice(b"FTN1");
    w.str(style.name());
    w.str(style.description());
    for map in [style.beta_overrides(), style.acting()] {
        w.len(map.len());
        for (c, b) in map {
            w.u8(index_of(&Component::ALL, c));
            w.f64(b);
        }
    }
    w.0
}

// ---------------------------------------------------------------------------------------------
// Reading.
// ---------------------------------------------------------------------------------------------

struct R<'a> {
    b: &'a [u8],
    at: usize,
}

type Res<T> = std::result::Result<T, String>;

impl<'a> R<'a> {
    fn new(b: &'a [u8], magic: &[u8; 4], what: &str) -> Res<R<'a>> {
        if b.len() < 4 || &b[..4] != magic {
            return Err(format!(
                "the {what} does not start with {:?} (another ABI version?)",
                String::from_utf8_lossy(magic)
            ));
        }
        Ok(R { b, at: 4 })
    }
    fn take(&mut self, n: usize) -> Res<&'a [u8]> {
        let end = self.at.checked_add(n).filter(|e| *e <= self.b.len());
        match end {
            Some(e) => {
                let s = &self.b[self.at..e];
                self.at = e;
                Ok(s)
            }
            None => Err(format!(
                "the data ends early (byte {} of {})",
                self.at,
                self.b.len()
            )),
        }
    }
    fn arr<const N: usize>(&mut self) -> Res<[u8; N]> {
        let s = self.take(N)?;
        let mut a = [0u8; N];
        a.copy_from_slice(s);
        Ok(a)
    }
    fn u8(&mut self) -> Res<u8> {
        Ok(self.arr::<1>()?[0])
    }
    fn u32(&mut self) -> Res<u32> {
        Ok(u32::from_le_bytes(self.arr()?))
    }
    fn i32(&mut self) -> Res<i32> {
        Ok(i32::from_le_bytes(self.arr()?))
    }
    fn u64(&mut self) -> Res<u64> {
        Ok(u64::from_le_bytes(self.arr()?))
    }
    fn f64(&mut self) -> Res<f64> {
        Ok(f64::from_le_bytes(self.arr()?))
    }
    /// A count of records each at least `min_size` bytes long, at most `max`.
    fn count(&mut self, min_size: usize, max: usize, what: &str) -> Res<usize> {
        let n = self.u32()? as usize;
        if n > max {
            return Err(format!("{n} {what} (the limit is {max})"));
        }
        if n.saturating_mul(min_size) > self.b.len() - self.at {
            return Err(format!("{n} {what} announced but the data is too short"));
        }
        Ok(n)
    }
    fn str(&mut self) -> Res<String> {
        let n = self.count(1, usize::MAX, "bytes of text")?;
        let s = self.take(n)?;
        String::from_utf8(s.to_vec()).map_err(|_| "a text is not UTF-8".to_string())
    }
    fn color(&mut self) -> Res<Color> {
        let [r, g, b, a] = self.arr()?;
        Ok(Color { r, g, b, a })
    }
    fn clip(&mut self, check: Option<f64>, budget: &mut usize) -> Res<Option<BezPath>> {
        match self.u8()? {
            0 => Ok(None),
            1 => self.path(check, budget).map(Some),
            t => Err(format!("unknown clip flag {t}")),
        }
    }
    fn path(&mut self, check: Option<f64>, budget: &mut usize) -> Res<BezPath> {
        let n = self.count(1, *budget, "path elements")?;
        *budget -= n;
        let mut els = Vec::with_capacity(n);
        for _ in 0..n {
            let tag = self.u8()?;
            let k = match tag {
                0 | 1 => 1,
                2 => 2,
                3 => 3,
                4 => 0,
                t => return Err(format!("unknown path element tag {t}")),
            };
            // One bounds check per element; the points are parsed from the slice.
            let raw = self.take(16 * k)?;
            let mut p = [Point::ZERO; 3];
            for (slot, c) in p.iter_mut().zip(raw.chunks_exact(16)) {
                let (mut x, mut y) = ([0u8; 8], [0u8; 8]);
                x.copy_from_slice(&c[..8]);
                y.copy_from_slice(&c[8..]);
                *slot = Point::new(f64::from_le_bytes(x), f64::from_le_bytes(y));
                if let Some(max) = check {
                    check_point(*slot, max)?;
                }
            }
            els.push(match tag {
                0 => PathEl::MoveTo(p[0]),
                1 => PathEl::LineTo(p[0]),
                2 => PathEl::QuadTo(p[0], p[1]),
                3 => PathEl::CurveTo(p[0], p[1], p[2]),
                _ => PathEl::ClosePath,
            });
        }
        if !matches!(els.first(), None | Some(PathEl::MoveTo(_))) {
            return Err("a path does not start with a move".to_string());
        }
        Ok(BezPath::from_vec(els))
    }
    fn end(&self) -> Res<()> {
        if self.at == self.b.len() {
            Ok(())
        } else {
            Err(format!("{} bytes left over", self.b.len() - self.at))
        }
    }
}

fn check_point(p: Point, max: f64) -> Res<()> {
    if !(p.x.is_finite() && p.y.is_finite()) {
        return Err(format!(
            "a point has a non-finite coordinate ({}, {})",
            p.x, p.y
        ));
    }
    if p.x.abs() > max || p.y.abs() > max {
        return Err(format!(
            "a point lies absurdly far away ({}, {}; the limit is ±{max})",
            p.x, p.y
        ));
    }
    Ok(())
}

fn enum_at<T: Copy>(all: &[T], i: u8, what: &str) -> Res<T> {
    all.get(usize::from(i))
        .copied()
        .ok_or_else(|| format!("unknown {what} {i}"))
}

/// A decoded frame input, owning its data; [`Frame::as_input`] lends it as a [`StyleInput`].
#[derive(Clone, Debug)]
pub struct Frame {
    /// Strokes.
    pub strokes: Vec<Stroke>,
    /// Palette.
    pub palette: Palette,
    /// Canvas width.
    pub width: f64,
    /// Canvas height.
    pub height: f64,
    /// Face scale.
    pub face_scale: f64,
    /// Seed.
    pub seed: u64,
    /// Frame index.
    pub frame: usize,
    /// Options (RON text).
    pub options: String,
}

impl Frame {
    /// The frame as a style sees it.
    pub fn as_input(&self) -> StyleInput<'_> {
        StyleInput {
            strokes: &self.strokes,
            width: self.width,
            height: self.height,
            face_scale: self.face_scale,
            palette: &self.palette,
            seed: self.seed,
            frame: self.frame,
            options: &self.options,
        }
    }
}

/// Decodes a frame input (the plugin side). Coordinates are passed through unchecked: a style
/// must cope with degenerate strokes itself.
pub fn decode_input(b: &[u8]) -> Res<Frame> {
    let mut r = R::new(b, b"FTI1", "frame input")?;
    let (width, height, face_scale) = (r.f64()?, r.f64()?, r.f64()?);
    let seed = r.u64()?;
    let frame = usize::try_from(r.u64()?).map_err(|_| "frame index too large".to_string())?;
    let options = r.str()?;
    let mut colors = [Color::BLACK; 16];
    for c in &mut colors {
        *c = r.color()?;
    }
    let n = r.count(30, usize::MAX, "strokes")?;
    let mut strokes = Vec::with_capacity(n);
    let mut budget = usize::MAX;
    for _ in 0..n {
        let id = r.str()?;
        let part = enum_at(&PARTS, r.u8()?, "part")?;
        let role = enum_at(&ROLES, r.u8()?, "role")?;
        let order = r.i32()?;
        let (w, taper) = (r.f64()?, r.f64()?);
        let closed = r.u8()? != 0;
        let fill = match r.u8()? {
            255 => None,
            i => Some(enum_at(&CLASSES, i, "fill class")?),
        };
        let np = r.count(4, usize::MAX, "passes")?;
        let mut passes = Vec::with_capacity(np);
        for _ in 0..np {
            passes.push(r.str()?);
        }
        let path = r.path(None, &mut budget)?;
        let clip = r.clip(None, &mut budget)?;
        strokes.push(Stroke {
            clip,
            id,
            path,
            part,
            role,
            order,
            width: w,
            taper,
            closed,
            fill,
            passes,
        });
    }
    r.end()?;
    Ok(Frame {
        strokes,
        palette: palette_from(colors),
        width,
        height,
        face_scale,
        seed,
        frame,
        options,
    })
}

/// Decodes and validates a scene (the host side): every coordinate finite and within
/// `limits.max_coord`, the canvas positive and at most `limits.max_side`, item and element
/// counts within the limits, widths and opacities finite.
pub fn decode_scene(b: &[u8], limits: &Limits) -> Res<Scene> {
    let mut r = R::new(b, b"FTS1", "scene")?;
    let (width, height) = (r.f64()?, r.f64()?);
    let side_ok = |v: f64| v.is_finite() && v > 0.0 && v <= limits.max_side;
    if !side_ok(width) || !side_ok(height) {
        return Err(format!(
            "the canvas is {width} × {height} (each side must be a number in (0, {}])",
            limits.max_side
        ));
    }
    let has_bg = r.u8()? != 0;
    let bg = r.color()?;
    let n = r.count(30, limits.max_items, "items")?;
    let mut items = Vec::with_capacity(n);
    let mut budget = limits.max_elements;
    let check = Some(limits.max_coord);
    for _ in 0..n {
        let path = r.path(check, &mut budget)?;
        let paint = match r.u8()? {
            0 => {
                let color = r.color()?;
                let rule = match r.u8()? {
                    0 => FillRule::NonZero,
                    1 => FillRule::EvenOdd,
                    t => return Err(format!("unknown fill rule {t}")),
                };
                Paint::Fill { color, rule }
            }
            1 => {
                let color = r.color()?;
                let w = r.f64()?;
                if !(w.is_finite() && (0.0..=limits.max_coord).contains(&w)) {
                    return Err(format!("a stroke width is {w}"));
                }
                let cap = enum_at(&[Cap::Butt, Cap::Round, Cap::Square], r.u8()?, "cap")?;
                let join = enum_at(&[Join::Miter, Join::Round, Join::Bevel], r.u8()?, "join")?;
                Paint::Stroke {
                    color,
                    width: w,
                    cap,
                    join,
                }
            }
            t => return Err(format!("unknown paint {t}")),
        };
        let opacity = r.f64()?;
        if !opacity.is_finite() {
            return Err(format!("an item's opacity is {opacity}"));
        }
        let order = r.i32()?;
        let clip = r.clip(check, &mut budget)?;
        items.push(Item {
            clip,
            path,
            paint,
            opacity,
            order,
        });
    }
    r.end()?;
    Ok(Scene {
        width,
        height,
        background: has_bg.then_some(bg),
        items,
    })
}

/// Decodes a style's [`Info`].
pub fn decode_info(b: &[u8]) -> Res<Info> {
    let mut r = R::new(b, b"FTN1", "style info")?;
    let name = r.str()?;
    let description = r.str()?;
    let n = r.count(9, 64, "β overrides")?;
    let mut betas = BTreeMap::new();
    for _ in 0..n {
        let c = enum_at(&Component::ALL, r.u8()?, "component")?;
        let b = r.f64()?;
        if !(b.is_finite() && b >= 0.0) {
            return Err(format!("the β of {c} is {b}"));
        }
        betas.insert(c, b);
    }
    let n = r.count(9, 64, "acting gains")?;
    let mut acting = BTreeMap::new();
    let (lo, hi) = crate::style::ACTING_RANGE;
    for _ in 0..n {
        let c = enum_at(&Component::ALL, r.u8()?, "component")?;
        let g = r.f64()?;
        if !(g.is_finite() && (lo..=hi).contains(&g)) {
            return Err(format!(
                "the acting gain of {c} is {g} (allowed: {lo} to {hi})"
            ));
        }
        acting.insert(c, g);
    }
    r.end()?;
    Ok(Info {
        name,
        description,
        betas,
        acting,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brush::fixtures;

    fn frame_input<'a>(strokes: &'a [Stroke], palette: &'a Palette) -> StyleInput<'a> {
        StyleInput {
            strokes,
            width: 300.0,
            height: 200.0,
            face_scale: 40.0,
            palette,
            seed: 42,
            frame: 3,
            options: "(tolerance: 0.5)",
        }
    }

    #[test]
    fn input_round_trips_exactly() {
        let mut strokes = fixtures::face(300.0);
        strokes[0].passes = vec!["hatch".into(), "ü".into()];
        strokes[1].fill = None;
        let palette = Palette {
            blush: Color {
                r: 1,
                g: 2,
                b: 3,
                a: 4,
            },
            ..Palette::default()
        };
        let inp = frame_input(&strokes, &palette);
        let f = decode_input(&encode_input(&inp)).unwrap();
        assert_eq!(f.strokes, strokes);
        assert_eq!(f.palette, palette);
        assert_eq!(
            (f.width, f.height, f.face_scale, f.seed, f.frame),
            (300.0, 200.0, 40.0, 42, 3)
        );
        assert_eq!(f.options, "(tolerance: 0.5)");
    }

    fn scene() -> Scene {
        let mut s = Scene::new(100.0, 50.0, Some(Color::rgb(1, 2, 3)));
        let mut p = BezPath::new();
        p.move_to((1.0, 2.0));
        p.quad_to((3.0, 4.0), (5.0, 6.0));
        p.curve_to((7.0, 8.0), (9.0, 10.0), (11.0, 12.0));
        p.line_to((0.5, 0.25));
        p.close_path();
        s.push(
            p.clone(),
            Paint::Fill {
                color: Color::WHITE,
                rule: FillRule::EvenOdd,
            },
            0.5,
            -3,
        );
        s.push(
            p,
            Paint::Stroke {
                color: Color::BLACK,
                width: 2.5,
                cap: Cap::Square,
                join: Join::Bevel,
            },
            1.0,
            i32::MAX,
        );
        s
    }

    #[test]
    fn scene_round_trips_exactly() {
        let s = scene();
        assert_eq!(
            decode_scene(&encode_scene(&s), &Limits::default()).unwrap(),
            s
        );
        let mut t = s.clone();
        t.background = None;
        assert_eq!(
            decode_scene(&encode_scene(&t), &Limits::default()).unwrap(),
            t
        );
    }

    #[test]
    fn invalid_scenes_are_rejected_with_a_reason() {
        let mut nan = scene();
        nan.items[0].path = BezPath::from_vec(vec![PathEl::MoveTo(Point::new(f64::NAN, 0.0))]);
        let e = decode_scene(&encode_scene(&nan), &Limits::default()).unwrap_err();
        assert!(e.contains("non-finite"), "{e}");
        let mut huge = scene();
        huge.width = 1e9;
        let e = decode_scene(&encode_scene(&huge), &Limits::default()).unwrap_err();
        assert!(e.contains("canvas"), "{e}");
        let limits = Limits {
            max_items: 1,
            ..Limits::default()
        };
        let e = decode_scene(&encode_scene(&scene()), &limits).unwrap_err();
        assert!(e.contains("2 items (the limit is 1)"), "{e}");
    }

    #[test]
    fn truncated_or_corrupt_data_is_an_error_at_every_cut() {
        let bytes = encode_scene(&scene());
        for cut in 0..bytes.len() {
            assert!(decode_scene(&bytes[..cut], &Limits::default()).is_err());
        }
        let strokes = fixtures::face(100.0);
        let palette = Palette::default();
        let inp = encode_input(&frame_input(&strokes[..3], &palette));
        for cut in 0..inp.len() {
            assert!(decode_input(&inp[..cut]).is_err());
        }
        let mut lie = bytes.clone();
        // The item count sits after magic, two f64 and the background (4 + 16 + 5 bytes).
        lie[25..29].copy_from_slice(&u32::MAX.to_le_bytes());
        assert!(decode_scene(&lie, &Limits::default()).is_err());
    }
}
