//! The `sketch` style against the style conformance kit (determinism, every role and fill class,
//! passes, option and canvas errors, degenerate strokes), plus its own options.

use facetoon_sdk::conformance;
use facetoon_sdk::error::Error;
use facetoon_sdk::style::{Palette, StyleInput};
use facetoon_sketch::{style, Options};

#[test]
fn same_seed_same_scene_other_seed_differs() {
    conformance::same_seed_same_scene_other_seed_differs(style().as_ref());
}

#[test]
fn randomness_is_per_stroke_id() {
    conformance::randomness_is_per_stroke_id(style().as_ref());
}

#[test]
fn every_role_and_fill_class_is_drawn() {
    conformance::every_role_and_fill_class_is_drawn(style().as_ref());
}

#[test]
fn passes_select_what_is_drawn() {
    conformance::passes_select_what_is_drawn(style().as_ref());
}

#[test]
fn bad_options_are_style_errors() {
    conformance::bad_options_are_style_errors(style().as_ref());
    let strokes = facetoon_sdk::brush::fixtures::face(256.0);
    let palette = Palette::default();
    for bad in ["(line_scale: -1.0)", "line_scale: \"thick\""] {
        let input = StyleInput {
            strokes: &strokes,
            width: 256.0,
            height: 256.0,
            face_scale: 60.0,
            palette: &palette,
            seed: 1,
            frame: 0,
            options: bad,
        };
        assert!(
            matches!(style().render(&input), Err(Error::Style { .. })),
            "{bad}"
        );
    }
    let o = Options::parse("line_scale: 2.0").unwrap();
    assert_eq!(o.line_scale, 2.0);
    assert_eq!(Options::parse("(line_scale: 2.0)").unwrap(), o);
}

#[test]
fn bad_canvas_is_a_style_error() {
    conformance::bad_canvas_is_a_style_error(style().as_ref());
}

#[test]
fn degenerate_strokes_do_not_panic() {
    conformance::degenerate_strokes_do_not_panic(style().as_ref());
}
