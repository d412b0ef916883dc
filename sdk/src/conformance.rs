//! A conformance kit for style plugins: the behaviour every [`Style`] must have, as functions
//! that panic with a description when it is violated. Call them from a plugin's tests (or use
//! [`check_all`]); the bundled plugins do.
//!
//! The checks: same seed ⇒ same scene, and the frame index alone changes nothing (no flicker);
//! randomness is per stroke id (removing a stroke does not redraw the others); every role and
//! fill class draws something, and the SVG parses; `passes` select what is drawn; bad options
//! and a bad canvas are [`Error::Style`], never panics; degenerate strokes (empty, NaN,
//! infinite, zero-length, huge, bad widths/tapers/orders) do not panic.
//!
//! Options shared by every style: `tolerance` (a positive number). Each style may have more.

use kurbo::{BezPath, Rect, Shape};

use crate::brush::fixtures;
use crate::error::{Error, Result};
use crate::scene::Scene;
use crate::style::{FillClass, Palette, Part, Role, Stroke, Style, StyleInput};

/// Runs every check of this module on `style`.
pub fn check_all(style: &dyn Style) {
    same_seed_same_scene_other_seed_differs(style);
    randomness_is_per_stroke_id(style);
    every_role_and_fill_class_is_drawn(style);
    passes_select_what_is_drawn(style);
    bad_options_are_style_errors(style);
    bad_canvas_is_a_style_error(style);
    degenerate_strokes_do_not_panic(style);
}

fn input<'a>(
    strokes: &'a [Stroke],
    palette: &'a Palette,
    seed: u64,
    options: &'a str,
) -> StyleInput<'a> {
    StyleInput {
        strokes,
        width: 512.0,
        height: 512.0,
        face_scale: fixtures::FACE_SCALE_512,
        palette,
        seed,
        frame: 0,
        options,
    }
}

fn render(style: &dyn Style, strokes: &[Stroke], seed: u64, options: &str) -> Result<Scene> {
    let palette = Palette::default();
    style.render(&input(strokes, &palette, seed, options))
}

fn stroke(id: &str, path: BezPath, role: Role, fill: Option<FillClass>) -> Stroke {
    Stroke {
        id: id.to_string(),
        path,
        part: Part::Other,
        role,
        order: 0,
        width: 3.0,
        taper: 0.5,
        closed: fill.is_some(),
        fill,
        passes: Vec::new(),
        clip: None,
    }
}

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

/// See the module docs.
pub fn same_seed_same_scene_other_seed_differs(style: &dyn Style) {
    let face = fixtures::face(512.0);
    let a = render(style, &face, 3, "").unwrap();
    let b = render(style, &face, 3, "").unwrap();
    assert_eq!(a, b);
    assert_eq!(a.to_svg(), b.to_svg());
    let c = render(style, &face, 4, "").unwrap();
    assert_ne!(a, c, "the seed must drive the randomness");
    // Frames do not re-seed: the frame index alone changes nothing.
    let palette = Palette::default();
    let mut inp = input(&face, &palette, 3, "");
    inp.frame = 17;
    assert_eq!(style.render(&inp).unwrap(), a);
}

/// See the module docs.
pub fn randomness_is_per_stroke_id(style: &dyn Style) {
    // Removing one stroke must not change how the others are drawn.
    let face = fixtures::face(512.0);
    let full = render(style, &face, 9, "").unwrap();
    let jaw = face.iter().find(|s| s.id == "jaw").unwrap().clone();
    let alone = render(style, std::slice::from_ref(&jaw), 9, "").unwrap();
    for item in &alone.items {
        assert!(
            full.items.contains(item),
            "jaw drawn differently in the full face"
        );
    }
}

/// See the module docs.
pub fn every_role_and_fill_class_is_drawn(style: &dyn Style) {
    let square = Rect::new(100.0, 100.0, 180.0, 170.0).to_path(0.1);
    let mut line = BezPath::new();
    line.move_to((50.0, 50.0));
    line.quad_to((120.0, 10.0), (200.0, 60.0));
    for role in [Role::Fill, Role::Shading, Role::Highlight] {
        for class in CLASSES {
            let s = stroke("r", square.clone(), role, Some(class));
            let scene = render(style, &[s], 1, "").unwrap();
            assert!(!scene.items.is_empty(), "{role:?}/{class:?} drew nothing");
            assert!(usvg::Tree::from_str(&scene.to_svg(), &usvg::Options::default()).is_ok());
        }
    }
    for role in [Role::Outline, Role::Detail] {
        let scene = render(style, &[stroke("l", line.clone(), role, None)], 1, "").unwrap();
        assert!(!scene.items.is_empty(), "{role:?} drew nothing");
        // The line's ink lies near the path: the raster at the curve's middle differs from
        // the background (dark ink on paper, or light ink on a dark ground).
        let pm = scene.rasterize(1.0).unwrap();
        let mid = pm.pixel(122, 32).unwrap();
        let bg = pm.pixel(5, 5).unwrap();
        let lum = |p: tiny_skia::PremultipliedColorU8| {
            0.3 * f64::from(p.red()) + 0.59 * f64::from(p.green()) + 0.11 * f64::from(p.blue())
        };
        assert!(
            (lum(mid) - lum(bg)).abs() > 8.0,
            "{role:?}: no ink on the path"
        );
    }
}

/// See the module docs.
pub fn passes_select_what_is_drawn(style: &dyn Style) {
    let square = Rect::new(100.0, 100.0, 180.0, 170.0).to_path(0.1);
    let mut s = stroke("p", square, Role::Fill, Some(FillClass::Skin));
    let default = render(style, std::slice::from_ref(&s), 1, "")
        .unwrap()
        .items
        .len();
    s.passes = vec!["fill".into(), "outline".into(), "hatch".into()];
    let all = render(style, std::slice::from_ref(&s), 1, "")
        .unwrap()
        .items
        .len();
    assert!(all > default, "{all} vs {default}");
    s.passes = vec!["nothing-this-style-knows".into()];
    assert!(render(style, &[s], 1, "").unwrap().items.is_empty());
}

/// See the module docs.
pub fn bad_options_are_style_errors(style: &dyn Style) {
    let expected = style.name().to_string();
    let face = fixtures::face(256.0);
    for bad in [
        "(no_such_knob_anywhere: 3)",
        "((((",
        "(tolerance: \"thick\")",
        "(tolerance: 0.0)",
    ] {
        match render(style, &face, 1, bad) {
            Err(Error::Style {
                style: name,
                message,
            }) => {
                assert_eq!(name, expected);
                assert!(!message.is_empty());
            }
            other => panic!("options {bad:?} gave {other:?}"),
        }
    }
    assert!(render(style, &face, 1, "  ").is_ok());
}

/// See the module docs.
pub fn bad_canvas_is_a_style_error(style: &dyn Style) {
    let palette = Palette::default();
    let face = fixtures::face(256.0);
    let mut inp = input(&face, &palette, 1, "");
    inp.face_scale = f64::NAN;
    assert!(matches!(style.render(&inp), Err(Error::Style { .. })));
    inp.face_scale = 50.0;
    inp.width = -3.0;
    assert!(matches!(style.render(&inp), Err(Error::Style { .. })));
}

/// See the module docs.
pub fn degenerate_strokes_do_not_panic(style: &dyn Style) {
    let mut dot = BezPath::new();
    dot.move_to((10.0, 10.0));
    let mut nan = BezPath::new();
    nan.move_to((f64::NAN, 1.0));
    nan.line_to((5.0, f64::INFINITY));
    nan.close_path();
    let mut zero = BezPath::new();
    zero.move_to((3.0, 3.0));
    zero.line_to((3.0, 3.0));
    zero.close_path();
    let mut huge = BezPath::new();
    huge.move_to((-1e12, 0.0));
    huge.line_to((1e12, 1e12));
    let paths = [BezPath::new(), dot, nan, zero, huge];
    let roles = [
        Role::Outline,
        Role::Fill,
        Role::Shading,
        Role::Highlight,
        Role::Detail,
    ];
    let mut strokes = Vec::new();
    for (i, p) in paths.iter().enumerate() {
        for (j, role) in roles.iter().enumerate() {
            let mut s = stroke(
                &format!("s{i}{j}"),
                p.clone(),
                *role,
                Some(CLASSES[(i + j) % 14]),
            );
            s.width = [3.0, 0.0, f64::NAN, -2.0, 1e9][(i + j) % 5];
            s.taper = [0.5, f64::NAN, -3.0, 7.0, 1.0][j];
            s.order = [i32::MAX, i32::MIN, 0, 1, -1][i];
            s.passes = vec!["hatch".into(), "outline".into(), "fill".into()];
            strokes.push(s);
        }
    }
    let scene = render(style, &strokes, 5, "").unwrap();
    let _ = scene.to_svg();
    let _ = scene.rasterize(0.25).unwrap();
}
