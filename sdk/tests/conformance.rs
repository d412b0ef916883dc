//! The style conformance kit catches styles that misbehave.

use facetoon_sdk::conformance;
use facetoon_sdk::scene::{Color, FillRule, Paint, Scene};
use facetoon_sdk::style::{Style, StyleInput};
use facetoon_sdk::Result;

/// Draws every stroke as a filled path; optionally misbehaves.
struct Toy {
    flicker: bool,
}

impl Style for Toy {
    fn name(&self) -> &str {
        "toy"
    }
    fn description(&self) -> &str {
        "test style"
    }
    fn render(&self, input: &StyleInput<'_>) -> Result<Scene> {
        let mut scene = Scene::new(input.width, input.height, Some(Color::WHITE));
        for s in input.strokes {
            let shade = if self.flicker {
                (input.frame % 200) as u8
            } else {
                (input.seed % 200) as u8
            };
            let paint = Paint::Fill {
                color: Color::rgb(shade, 0, 0),
                rule: FillRule::NonZero,
            };
            scene.push(s.path.clone(), paint, 1.0, s.order);
        }
        Ok(scene)
    }
}

#[test]
#[should_panic]
fn a_style_that_varies_with_the_frame_index_fails_the_determinism_check() {
    conformance::same_seed_same_scene_other_seed_differs(&Toy { flicker: true });
}

#[test]
fn a_plain_style_passes_the_randomness_check() {
    conformance::randomness_is_per_stroke_id(&Toy { flicker: false });
}

#[test]
#[should_panic]
fn a_style_that_accepts_any_options_fails_the_option_check() {
    conformance::bad_options_are_style_errors(&Toy { flicker: false });
}
