//! A style plugin that misbehaves on purpose, chosen by its options text:
//! `panic`, `nan` (NaN coordinates), `huge` (a 10⁹-unit canvas), `far` (a point 10¹² away),
//! `millions` (a million items), `error` (a plain style error); anything else draws one line.
//! facetoon must turn every case into an error naming the plugin, never a crash.

use facetoon_sdk::kurbo::BezPath;
use facetoon_sdk::{Cap, Color, Error, Join, Paint, Result, Scene, Style, StyleInput};

/// The faulty style.
pub struct Faulty;

fn line(a: (f64, f64), b: (f64, f64)) -> BezPath {
    let mut p = BezPath::new();
    p.move_to(a);
    p.line_to(b);
    p
}

impl Style for Faulty {
    fn name(&self) -> &str {
        "faulty"
    }
    fn description(&self) -> &str {
        "misbehaves on purpose (tests)"
    }
    fn render(&self, input: &StyleInput<'_>) -> Result<Scene> {
        let mut scene = Scene::new(input.width, input.height, Some(Color::WHITE));
        let ink = Paint::Stroke {
            color: Color::BLACK,
            width: 4.0,
            cap: Cap::Round,
            join: Join::Round,
        };
        match input.options.trim() {
            "panic" => panic!("the faulty plugin panics on purpose"),
            "error" => {
                return Err(Error::Style {
                    style: "faulty".into(),
                    message: "refuses to draw".into(),
                })
            }
            "nan" => scene.push(line((f64::NAN, 1.0), (5.0, 5.0)), ink, 1.0, 0),
            "far" => scene.push(line((0.0, 0.0), (1e12, 5.0)), ink, 1.0, 0),
            "huge" => scene.width = 1e9,
            "millions" => {
                for i in 0..1_000_000 {
                    let x = (i % 500) as f64;
                    scene.push(line((x, 0.0), (x, 1.0)), ink.clone(), 1.0, 0);
                }
            }
            _ => scene.push(line((10.0, 10.0), (100.0, 100.0)), ink, 1.0, 0),
        }
        Ok(scene)
    }
}

facetoon_sdk::export_style!(Faulty);
