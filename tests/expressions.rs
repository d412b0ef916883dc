//! The acting, measured on the pictures: every builtin expression, in every style and on every
//! template, rendered at its apex (the sample face, the bundled synthetic database, as
//! `facetoon render --expression NAME` does), must show cues a viewer reads at a glance, each
//! beyond a documented threshold against the neutral frame; and a blink must close the eyes
//! completely (no iris, pupil, glint or white of the eye visible).
//!
//! Every cue is measured on rasters, never on the code's own numbers: the *visible* pixels of
//! a feature are the pixels that change when the feature's strokes are left out of the frame
//! and it is rendered again (same style, same seed; styles seed their randomness per stroke,
//! so nothing else moves). That counts exactly what shows of the feature, whatever the style
//! does with it, and it sees occlusion by lids, lips or hair.
//!
//! Units: lengths are in eye-corner distances of the face on the canvas (`Rig::face_scale`),
//! areas in its square; `y` is up-positive in the cues below.
//!
//! | cue | what is measured | thresholds |
//! |---|---|---|
//! | brow height | centroid of the visible brow pixels, minus neutral | surprise ≥ +0.05, fear ≥ +0.04, anger ≤ −0.025, disgust ≤ −0.01 |
//! | inner brow | mean height of the inner third of each brow's pixels, minus neutral | sad ≥ +0.03, fear ≥ +0.04, anger ≤ −0.04 |
//! | lid gap | distance between the upper and the lower lid line in the iris's middle columns / neutral's | surprise ≥ 1.2, fear ≥ 1.15, anger ≤ 0.85, disgust ≤ 0.9, happy ≤ 0.85 |
//! | visible eye | visible iris + pupil + sclera + glint pixels / neutral's | anger ≤ 0.85, disgust ≤ 0.9, happy ≤ 0.9 |
//! | white above the iris | top of the visible iris minus the bottom of the upper lid line (pixels − 1), in the iris's middle columns; neutral lids overlap the iris (< 0) | surprise ≥ 0.01, fear ≥ 0 (the lid is off the iris) |
//! | mouth opening | visible mouth interior + teeth pixels, minus neutral | surprise ≥ 0.02, fear ≥ 0.012, happy ≥ 0.01 |
//! | mouth corners | corner height (mean height of the leftmost and rightmost lip pixel columns) over the lips' centroid, minus neutral | happy ≥ +0.02, sad ≤ −0.015, disgust ≤ −0.01 |
//! | blink | visible iris + pupil + sclera + glint pixels at the blink apex | exactly 0 (and > 0 at neutral) |
//! | brow gap | horizontal gap between the inner ends of the two brows' pixels / neutral's | fear ≤ 0.85 (drawn together), anger ≤ 0.7 (knitted into a V) |
//! | mouth aspect | width / height of the visible mouth interior + teeth | fear ≥ 1.4 × surprise's (stretched wide, not the round "O") |
//! | teeth | visible teeth pixels | anger ≥ 0.015 (bared teeth; the old pressed lips showed none), fear ≥ 0.015 |
//! | sneer | per half of the mouth, rise of the upper lip's top edge over neutral: the larger side, and the difference of the sides | disgust: larger ≥ +0.05, difference ≥ 0.04 (one side raised) |
//! | nose wrinkle | visible nose-wrinkle stroke pixels | disgust ≥ 0.004; neutral, anger, happy, surprise and fear exactly 0 |
//!
//! The thresholds are what a small picture needs to show the cue (about a pixel and a half of
//! brow travel per 25 px of eye-corner distance); the measured values are printed (`cargo test
//! --release --test all expressions:: -- --nocapture`) and are well above them.

use crate::common;

use std::sync::OnceLock;

use facetoon_core::pipeline::Rig;
use facetoon_core::population;
use facetoon_core::style::{FillClass, Part, Role, Stroke, Style};
use facetoon_core::Shape;

/// Canvas width: large enough for pixel cues, small enough to keep the file fast.
const SIZE: f64 = 256.0;

/// The six expressions and the blink.
const EXPRESSIONS: [&str; 7] = [
    "happy", "sad", "surprise", "anger", "disgust", "fear", "blink",
];

/// The apex of each builtin expression transferred onto the sample face, computed once.
fn apexes() -> &'static Vec<(&'static str, Shape)> {
    static T: OnceLock<Vec<(&'static str, Shape)>> = OnceLock::new();
    T.get_or_init(|| {
        let t = common::Transferer::new();
        let face = population::sample_face();
        EXPRESSIONS
            .iter()
            .map(|&n| {
                let frames = t.builtin(&face, n);
                let i = common::apex_index(&frames);
                (n, frames[i].clone())
            })
            .collect()
    })
}

/// A rendered frame and the means to measure what of a feature is visible in it.
struct Frame<'a> {
    rig: &'a Rig,
    style: &'a dyn Style,
    strokes: Vec<Stroke>,
    full: tiny_skia::Pixmap,
}

impl<'a> Frame<'a> {
    fn new(rig: &'a Rig, style: &'a dyn Style, strokes: Vec<Stroke>) -> Frame<'a> {
        let full = render(rig, style, &strokes);
        Frame {
            rig,
            style,
            strokes,
            full,
        }
    }

    /// Pixels `(x, y)` that change when the strokes matching `pick` are left out.
    fn visible(&self, pick: impl Fn(&Stroke) -> bool) -> Vec<(u32, u32)> {
        let rest: Vec<Stroke> = self.strokes.iter().filter(|s| !pick(s)).cloned().collect();
        let without = render(self.rig, self.style, &rest);
        let w = self.full.width();
        self.full
            .pixels()
            .iter()
            .zip(without.pixels())
            .enumerate()
            .filter(|(_, (a, b))| {
                let d = |x: u8, y: u8| (i32::from(x) - i32::from(y)).abs();
                d(a.red(), b.red()) + d(a.green(), b.green()) + d(a.blue(), b.blue()) > 24
            })
            .map(|(i, _)| (i as u32 % w, i as u32 / w))
            .collect()
    }
}

fn render(rig: &Rig, style: &dyn Style, strokes: &[Stroke]) -> tiny_skia::Pixmap {
    rig.render(style, strokes, 0, 7, "")
        .expect("renders")
        .rasterize(1.0)
        .expect("rasterises")
}

fn is_brow(s: &Stroke) -> bool {
    matches!(s.part, Part::BrowL | Part::BrowR)
}

fn is_eye_interior(s: &Stroke) -> bool {
    matches!(s.part, Part::EyeL | Part::EyeR)
        && (matches!(
            s.fill,
            Some(FillClass::Iris | FillClass::Pupil | FillClass::Sclera)
        ) || s.role == Role::Highlight)
}

fn is_iris(s: &Stroke) -> bool {
    matches!(s.part, Part::EyeL | Part::EyeR)
        && matches!(s.fill, Some(FillClass::Iris | FillClass::Pupil))
}

fn is_mouth_interior(s: &Stroke) -> bool {
    s.part == Part::Mouth && matches!(s.fill, Some(FillClass::MouthInterior | FillClass::Teeth))
}

fn is_lips(s: &Stroke) -> bool {
    s.part == Part::Mouth && s.fill == Some(FillClass::Lips) && s.role == Role::Fill
}

fn is_teeth(s: &Stroke) -> bool {
    s.part == Part::Mouth && s.fill == Some(FillClass::Teeth)
}

fn is_upper_lip(s: &Stroke) -> bool {
    is_lips(s) && s.id.contains("upper")
}

fn is_nose_wrinkle(s: &Stroke) -> bool {
    s.part == Part::Nose && s.id.starts_with("nose_wrinkle")
}

fn is_lid_line(s: &Stroke) -> bool {
    matches!(s.part, Part::EyeL | Part::EyeR) && s.role == Role::Outline
}

/// The measured cues of one frame (lengths in face scales, y up-positive).
#[derive(Clone, Copy, Debug, Default)]
struct Cues {
    brow: f64,
    brow_inner: f64,
    eye: f64,
    lid_gap: f64,
    white_above: f64,
    mouth: f64,
    corners: f64,
    brow_gap: f64,
    mouth_aspect: f64,
    teeth: f64,
    /// Height of the upper lip's top edge, image-left and image-right half of the mouth.
    lip_top: [f64; 2],
    wrinkle: f64,
}

/// Where the irises are in the neutral frame: per eye, the columns of the iris's middle third
/// and the iris centre row.
#[derive(Clone, Copy, Debug)]
struct IrisBand {
    x0: u32,
    x1: u32,
    cy: f64,
}

fn iris_bands(neutral: &Frame<'_>) -> Vec<IrisBand> {
    let mid = f64::from(neutral.full.width()) / 2.0;
    let iris = neutral.visible(is_iris);
    [true, false]
        .iter()
        .filter_map(|&left| {
            let px: Vec<(u32, u32)> = iris
                .iter()
                .copied()
                .filter(|p| (f64::from(p.0) < mid) == left)
                .collect();
            let (lo, hi) = (px.iter().map(|p| p.0).min()?, px.iter().map(|p| p.0).max()?);
            let third = (hi - lo) / 3;
            Some(IrisBand {
                x0: lo + third,
                x1: hi - third,
                cy: mean_y(&px),
            })
        })
        .collect()
}

fn mean_y(px: &[(u32, u32)]) -> f64 {
    if px.is_empty() {
        return f64::NAN;
    }
    px.iter().map(|p| f64::from(p.1)).sum::<f64>() / px.len() as f64
}

fn measure(f: &Frame<'_>, bands: &[IrisBand]) -> Cues {
    let k = f.rig.face_scale();
    let mid = f64::from(f.full.width()) / 2.0;
    let brows = f.visible(is_brow);
    // Inner third of each brow: the third of its columns nearest the midline.
    let inner = |left: bool| {
        let side: Vec<(u32, u32)> = brows
            .iter()
            .copied()
            .filter(|p| (f64::from(p.0) < mid) == left)
            .collect();
        let xs = side.iter().map(|p| p.0);
        let (lo, hi) = (xs.clone().min().unwrap_or(0), xs.max().unwrap_or(0));
        let third = (hi - lo) / 3;
        let keep: Vec<(u32, u32)> = side
            .into_iter()
            .filter(|p| {
                if left {
                    p.0 >= hi - third
                } else {
                    p.0 <= lo + third
                }
            })
            .collect();
        mean_y(&keep)
    };
    let eye = f.visible(is_eye_interior);
    let iris = f.visible(is_iris);
    let lids = f.visible(is_lid_line);
    // Per eye, in the iris's middle columns: the bottom of the upper lid line, the top of the
    // lower lid line and the top of the visible iris.
    let (mut gap, mut white) = (0.0, 0.0);
    for b in bands {
        let cols = |p: &&(u32, u32)| p.0 >= b.x0 && p.0 <= b.x1;
        let upper = lids
            .iter()
            .filter(cols)
            .filter(|p| f64::from(p.1) < b.cy)
            .map(|p| p.1)
            .max();
        let lower = lids
            .iter()
            .filter(cols)
            .filter(|p| f64::from(p.1) > b.cy)
            .map(|p| p.1)
            .min();
        let iris_top = iris.iter().filter(cols).map(|p| p.1).min();
        if let (Some(u), Some(l)) = (upper, lower) {
            gap += f64::from(l) - f64::from(u);
        }
        if let (Some(u), Some(t)) = (upper, iris_top) {
            white += f64::from(t) - f64::from(u) - 1.0;
        }
    }
    let n = bands.len().max(1) as f64;
    let mouth = f.visible(is_mouth_interior);
    let lips = f.visible(is_lips);
    let corners = {
        let (lo, hi) = (
            lips.iter().map(|p| p.0).min().unwrap_or(0),
            lips.iter().map(|p| p.0).max().unwrap_or(0),
        );
        let band = ((hi - lo) / 20).max(1);
        let ends: Vec<(u32, u32)> = lips
            .iter()
            .copied()
            .filter(|p| p.0 <= lo + band || p.0 >= hi - band)
            .collect();
        mean_y(&lips) - mean_y(&ends)
    };
    // The brows' inner ends: the rightmost pixel of the image-left brow, the leftmost of the
    // other.
    let brow_gap = {
        let l = brows
            .iter()
            .filter(|p| f64::from(p.0) < mid)
            .map(|p| p.0)
            .max();
        let r = brows
            .iter()
            .filter(|p| f64::from(p.0) >= mid)
            .map(|p| p.0)
            .min();
        match (l, r) {
            (Some(l), Some(r)) => (f64::from(r) - f64::from(l)) / k,
            _ => f64::NAN,
        }
    };
    let mouth_aspect = {
        let xs = mouth.iter().map(|p| p.0);
        let ys = mouth.iter().map(|p| p.1);
        match (xs.clone().min(), xs.max(), ys.clone().min(), ys.max()) {
            (Some(x0), Some(x1), Some(y0), Some(y1)) => {
                f64::from(x1 - x0 + 1) / f64::from(y1 - y0 + 1)
            }
            _ => 0.0,
        }
    };
    // The upper lip's top edge: per column, its topmost pixel; averaged over the middle
    // 70 % of each half of the lips (the corners excluded).
    let upper = f.visible(is_upper_lip);
    let lip_top = {
        let (lo, hi) = (
            lips.iter().map(|p| p.0).min().unwrap_or(0),
            lips.iter().map(|p| p.0).max().unwrap_or(0),
        );
        let c = 0.5 * (f64::from(lo) + f64::from(hi));
        let half = 0.5 * f64::from(hi - lo);
        let side = |left: bool| {
            let mut tops = std::collections::BTreeMap::<u32, u32>::new();
            for p in &upper {
                let x = f64::from(p.0);
                let off = if left { c - x } else { x - c };
                if off >= 0.1 * half && off <= 0.8 * half {
                    let t = tops.entry(p.0).or_insert(p.1);
                    *t = (*t).min(p.1);
                }
            }
            if tops.is_empty() {
                return f64::NAN;
            }
            -(tops.values().map(|&y| f64::from(y)).sum::<f64>() / tops.len() as f64) / k
        };
        [side(true), side(false)]
    };
    Cues {
        brow_gap,
        mouth_aspect,
        teeth: f.visible(is_teeth).len() as f64 / (k * k),
        lip_top,
        wrinkle: f.visible(is_nose_wrinkle).len() as f64 / (k * k),
        brow: -mean_y(&brows) / k,
        brow_inner: -(inner(true) + inner(false)) / 2.0 / k,
        eye: eye.len() as f64,
        lid_gap: gap / n / k,
        white_above: white / n / k,
        mouth: mouth.len() as f64 / (k * k),
        corners: corners / k,
    }
}

/// One failed cue, for the report.
fn check(failures: &mut Vec<String>, what: &str, cue: &str, value: f64, ok: bool, want: &str) {
    if !ok {
        failures.push(format!("{what}: {cue} = {value:.4}, wants {want}"));
    }
}

#[test]
fn every_expression_shows_its_cues_in_every_style_and_template_and_a_blink_hides_the_eyes() {
    let mut failures = Vec::new();
    let mut checked = 0;
    for template in common::templates() {
        for style in common::styles() {
            let face = population::sample_face();
            let rig = common::rig(&template, &face, style.as_ref(), SIZE);
            let neutral = Frame::new(&rig, style.as_ref(), rig.neutral_strokes());
            let bands = iris_bands(&neutral);
            assert_eq!(
                bands.len(),
                2,
                "{}/{}: two irises",
                template.name,
                style.name()
            );
            let n = measure(&neutral, &bands);
            assert!(
                n.eye > 0.0 && n.mouth >= 0.0,
                "{}/{}: the neutral eyes show nothing",
                template.name,
                style.name()
            );
            assert_eq!(
                n.wrinkle,
                0.0,
                "{}/{}: nose wrinkles drawn on the neutral face",
                template.name,
                style.name()
            );
            let cues: Vec<Cues> = apexes()
                .iter()
                .map(|(_, apex)| {
                    let frame = Frame::new(&rig, style.as_ref(), rig.frame_strokes(apex).unwrap());
                    measure(&frame, &bands)
                })
                .collect();
            let surprise_aspect = apexes()
                .iter()
                .zip(&cues)
                .find(|((name, _), _)| *name == "surprise")
                .map(|(_, c)| c.mouth_aspect)
                .expect("surprise is measured");
            for ((name, _), c) in apexes().iter().zip(cues) {
                let what = format!("{}/{}/{}", template.name, style.name(), name);
                let (brow, inner) = (c.brow - n.brow, c.brow_inner - n.brow_inner);
                let eye = c.eye / n.eye;
                let gap = c.lid_gap / n.lid_gap;
                let white = c.white_above;
                let mouth = c.mouth - n.mouth;
                let corners = c.corners - n.corners;
                let brow_gap = c.brow_gap / n.brow_gap;
                let aspect = c.mouth_aspect / surprise_aspect;
                let teeth = c.teeth;
                let rise = [c.lip_top[0] - n.lip_top[0], c.lip_top[1] - n.lip_top[1]];
                let sneer = rise[0].max(rise[1]);
                let sneer_asym = (rise[0] - rise[1]).abs();
                let wrinkle = c.wrinkle;
                println!(
                    "{what:<24} brow {brow:+.3} inner {inner:+.3} eye {eye:.2} gap {gap:.2} white {white:+.3} mouth {mouth:+.4} corners {corners:+.3} browgap {brow_gap:.2} aspect {aspect:.2} teeth {teeth:.4} sneer {sneer:+.3}/{sneer_asym:.3} wrinkle {wrinkle:.4}"
                );
                let mut t = |cue: &str, v: f64, ok: bool, want: &str| {
                    checked += 1;
                    check(&mut failures, &what, cue, v, ok, want)
                };
                match *name {
                    "happy" => {
                        t("visible eye", eye, eye <= 0.9, "≤ 0.9");
                        t("lid gap", gap, gap <= 0.85, "≤ 0.85");
                        t("mouth opening", mouth, mouth >= 0.01, "≥ 0.01");
                        t("mouth corners", corners, corners >= 0.02, "≥ +0.02");
                        t("nose wrinkle", wrinkle, wrinkle == 0.0, "exactly 0");
                    }
                    "sad" => {
                        t("inner brow", inner, inner >= 0.03, "≥ +0.03");
                        t("mouth corners", corners, corners <= -0.015, "≤ −0.015");
                    }
                    "surprise" => {
                        t("brow height", brow, brow >= 0.05, "≥ +0.05");
                        t("lid gap", gap, gap >= 1.2, "≥ 1.2");
                        t("white above the iris", white, white >= 0.01, "≥ 0.01");
                        t("mouth opening", mouth, mouth >= 0.02, "≥ 0.02");
                        t("nose wrinkle", wrinkle, wrinkle == 0.0, "exactly 0");
                    }
                    "anger" => {
                        t("brow height", brow, brow <= -0.025, "≤ −0.025");
                        t("inner brow", inner, inner <= -0.04, "≤ −0.04");
                        t("visible eye", eye, eye <= 0.85, "≤ 0.85");
                        t("lid gap", gap, gap <= 0.85, "≤ 0.85");
                        t("brow gap", brow_gap, brow_gap <= 0.7, "≤ 0.7");
                        t("teeth", teeth, teeth >= 0.015, "≥ 0.015");
                        t("nose wrinkle", wrinkle, wrinkle == 0.0, "exactly 0");
                    }
                    "disgust" => {
                        t("brow height", brow, brow <= -0.01, "≤ −0.01");
                        t("visible eye", eye, eye <= 0.9, "≤ 0.9");
                        t("lid gap", gap, gap <= 0.9, "≤ 0.9");
                        t("mouth corners", corners, corners <= -0.01, "≤ −0.01");
                        t("sneer", sneer, sneer >= 0.05, "≥ +0.05");
                        t("sneer asymmetry", sneer_asym, sneer_asym >= 0.04, "≥ 0.04");
                        t("nose wrinkle", wrinkle, wrinkle >= 0.004, "≥ 0.004");
                    }
                    "fear" => {
                        t("brow height", brow, brow >= 0.04, "≥ +0.04");
                        t("inner brow", inner, inner >= 0.04, "≥ +0.04");
                        t("lid gap", gap, gap >= 1.15, "≥ 1.15");
                        t("white above the iris", white, white >= 0.0, "≥ 0");
                        t("mouth opening", mouth, mouth >= 0.012, "≥ 0.012");
                        t("brow gap", brow_gap, brow_gap <= 0.85, "≤ 0.85");
                        t("mouth aspect / surprise's", aspect, aspect >= 1.4, "≥ 1.4");
                        t("teeth", teeth, teeth >= 0.015, "≥ 0.015");
                        t("nose wrinkle", wrinkle, wrinkle == 0.0, "exactly 0");
                    }
                    "blink" => {
                        t("visible eye pixels", c.eye, c.eye == 0.0, "exactly 0");
                    }
                    _ => unreachable!(),
                }
            }
        }
    }
    assert!(checked > 100, "only {checked} cues checked");
    assert!(
        failures.is_empty(),
        "{} of {checked} cues fail:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
