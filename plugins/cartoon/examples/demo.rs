//! Renders the synthetic fixture face in the cartoon style to PNG (and SVG).
//! Usage: `cargo run -p facetoon-cartoon --example cartoon-demo [out.png]`.

use facetoon_sdk::brush::fixtures;
use facetoon_sdk::style::{Palette, StyleInput};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/demo-cartoon.png".to_string());
    let strokes = fixtures::face(512.0);
    let palette = Palette::default();
    let input = StyleInput {
        strokes: &strokes,
        width: 512.0,
        height: 512.0,
        face_scale: fixtures::FACE_SCALE_512,
        palette: &palette,
        seed: 7,
        frame: 0,
        options: "",
    };
    let scene = facetoon_cartoon::style().render(&input)?;
    std::fs::write(&out, scene.to_png(1.0)?)?;
    std::fs::write(
        std::path::Path::new(&out).with_extension("svg"),
        scene.to_svg(),
    )?;
    println!("wrote {out} ({} items)", scene.items.len());
    Ok(())
}
