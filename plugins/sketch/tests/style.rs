//! Behaviour of the `sketch` style: determinism, coverage of every role and fill class,
//! option errors, and robustness to degenerate strokes.

use facetoon_core::brush::fixtures;
use facetoon_core::error::Error;
use facetoon_core::scene::Scene;
use facetoon_core::style::{FillClass, Palette, Part, Role, Stroke, StyleInput};
use facetoon_sketch::{style, Options};
use kurbo::{BezPath, Rect, Shape};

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

fn render(strokes: &[Stroke], seed: u64, options: &str) -> facetoon_core::Result<Scene> {
    let palette = Palette::default();
    style().render(&input(strokes, &palette, seed, options))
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

#[test]
fn same_seed_same_scene_other_seed_differs() {
    let face = fixtures::face(512.0);
    let a = render(&face, 3, "").unwrap();
    let b = render(&face, 3, "").unwrap();
    assert_eq!(a, b);
    assert_eq!(a.to_svg(), b.to_svg());
    let c = render(&face, 4, "").unwrap();
    assert_ne!(a, c, "the seed must drive the randomness");
    // Frames do not re-seed: the frame index alone changes nothing.
    let palette = Palette::default();
    let mut inp = input(&face, &palette, 3, "");
    inp.frame = 17;
    assert_eq!(style().render(&inp).unwrap(), a);
}

#[test]
fn randomness_is_per_stroke_id() {
    // Removing one stroke must not change how the others are drawn.
    let face = fixtures::face(512.0);
    let full = render(&face, 9, "").unwrap();
    let jaw = face.iter().find(|s| s.id == "jaw").unwrap().clone();
    let alone = render(std::slice::from_ref(&jaw), 9, "").unwrap();
    for item in &alone.items {
        assert!(
            full.items.contains(item),
            "jaw drawn differently in the full face"
        );
    }
}

#[test]
fn every_role_and_fill_class_is_drawn() {
    let square = Rect::new(100.0, 100.0, 180.0, 170.0).to_path(0.1);
    let mut line = BezPath::new();
    line.move_to((50.0, 50.0));
    line.quad_to((120.0, 10.0), (200.0, 60.0));
    for role in [Role::Fill, Role::Shading, Role::Highlight] {
        for class in CLASSES {
            let s = stroke("r", square.clone(), role, Some(class));
            let scene = render(&[s], 1, "").unwrap();
            assert!(!scene.items.is_empty(), "{role:?}/{class:?} drew nothing");
            assert!(usvg::Tree::from_str(&scene.to_svg(), &usvg::Options::default()).is_ok());
        }
    }
    for role in [Role::Outline, Role::Detail] {
        let scene = render(&[stroke("l", line.clone(), role, None)], 1, "").unwrap();
        assert!(!scene.items.is_empty(), "{role:?} drew nothing");
        // The line's ink lies near the path: the raster is darker at the curve's middle.
        let pm = scene.rasterize(1.0).unwrap();
        let mid = pm.pixel(122, 32).unwrap();
        let bg = pm.pixel(5, 5).unwrap();
        assert!(mid.red() < bg.red(), "{role:?}: no ink on the path");
    }
}

#[test]
fn passes_select_what_is_drawn() {
    let square = Rect::new(100.0, 100.0, 180.0, 170.0).to_path(0.1);
    let mut s = stroke("p", square, Role::Fill, Some(FillClass::Skin));
    let default = render(std::slice::from_ref(&s), 1, "").unwrap().items.len();
    s.passes = vec!["fill".into(), "outline".into(), "hatch".into()];
    let all = render(std::slice::from_ref(&s), 1, "").unwrap().items.len();
    assert!(all > default, "{all} vs {default}");
    s.passes = vec!["nothing-this-style-knows".into()];
    assert!(render(&[s], 1, "").unwrap().items.is_empty());
}

#[test]
fn bad_options_are_style_errors() {
    let face = fixtures::face(256.0);
    for bad in [
        "(line_scale: -1.0)",
        "(no_such_knob: 3)",
        "((((",
        "line_scale: \"thick\"",
        "(tolerance: 0.0)",
    ] {
        match render(&face, 1, bad) {
            Err(Error::Style { style, message }) => {
                assert_eq!(style, "sketch");
                assert!(!message.is_empty());
            }
            other => panic!("options {bad:?} gave {other:?}"),
        }
    }
    assert!(render(&face, 1, "  ").is_ok());
    let o = Options::parse("line_scale: 2.0").unwrap();
    assert_eq!(o.line_scale, 2.0);
    assert_eq!(Options::parse("(line_scale: 2.0)").unwrap(), o);
}

#[test]
fn bad_canvas_is_a_style_error() {
    let palette = Palette::default();
    let face = fixtures::face(256.0);
    let mut inp = input(&face, &palette, 1, "");
    inp.face_scale = f64::NAN;
    assert!(matches!(style().render(&inp), Err(Error::Style { .. })));
    inp.face_scale = 50.0;
    inp.width = -3.0;
    assert!(matches!(style().render(&inp), Err(Error::Style { .. })));
}

#[test]
fn degenerate_strokes_do_not_panic() {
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
    let scene = render(&strokes, 5, "").unwrap();
    let _ = scene.to_svg();
    let _ = scene.rasterize(0.25).unwrap();
}
