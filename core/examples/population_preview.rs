//! Draws the synthetic population to PNG for a visual check: the mean face, and a grid of
//! synthetic people (rows) × expressions (columns), plus the performer's sequences.
//!
//! `cargo run -p facetoon-core --example population_preview [OUT_DIR]`
//! (default `target/population_preview`). All faces are synthetic.

use facetoon_core::population::{
    builtin_sequence, default_population, mean_face, performer_neutral, sample_face,
    BUILTIN_SEQUENCES,
};
use facetoon_core::{Scheme, Shape};
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Stroke, Transform};

/// Draws `shape` (512 × 512 frame) into a `cell`-sized square at (`ox`, `oy`) of `pm`.
fn draw(
    pm: &mut Pixmap,
    scheme: &Scheme,
    shape: &Shape,
    ox: f32,
    oy: f32,
    cell: f32,
    label_color: Color,
) {
    let k = cell / 512.0;
    let tf = Transform::from_row(k, 0.0, 0.0, k, ox, oy);
    let mut paint = Paint::default(); // anti-aliased by default
    paint.set_color(Color::from_rgba8(40, 40, 60, 255));
    let stroke = Stroke {
        width: 2.0,
        ..Stroke::default()
    };
    for def in &scheme.components {
        for curve in &def.curves {
            let mut pb = PathBuilder::new();
            for (n, &i) in curve.points.iter().enumerate() {
                let p = shape.points[i];
                if n == 0 {
                    pb.move_to(p.x as f32, p.y as f32)
                } else {
                    pb.line_to(p.x as f32, p.y as f32)
                }
            }
            if curve.closed {
                pb.close();
            }
            if let Some(path) = pb.finish() {
                pm.stroke_path(&path, &paint, &stroke, tf, None);
            }
        }
    }
    paint.set_color(label_color);
    for p in &shape.points {
        if let Some(c) = PathBuilder::from_circle(p.x as f32, p.y as f32, 3.5) {
            pm.fill_path(&c, &paint, FillRule::Winding, tf, None);
        }
    }
}

fn sheet(cols: usize, rows: usize, cell: u32) -> Pixmap {
    let mut pm = Pixmap::new(cols as u32 * cell, rows as u32 * cell).expect("non-empty sheet");
    pm.fill(Color::WHITE);
    pm
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::path::PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "target/population_preview".into()),
    );
    std::fs::create_dir_all(&out)?;
    let scheme = Scheme::ibug68();
    let red = Color::from_rgba8(200, 40, 40, 255);

    let mut pm = sheet(3, 1, 512);
    draw(&mut pm, &scheme, &mean_face(), 0.0, 0.0, 512.0, red);
    draw(
        &mut pm,
        &scheme,
        &performer_neutral(),
        512.0,
        0.0,
        512.0,
        red,
    );
    draw(&mut pm, &scheme, &sample_face(), 1024.0, 0.0, 512.0, red);
    pm.save_png(out.join("mean_performer_sample.png"))?;

    // One sheet per person: 2 rows × 5 expressions.
    let pop = default_population();
    let names = [
        "neutral", "happy", "sad", "surprise", "anger", "disgust", "fear", "blink", "talk_a",
        "talk_o",
    ];
    let cell = 300u32;
    for (r, person) in pop.people.iter().take(4).enumerate() {
        let mut pm = sheet(5, 2, cell);
        for (c, name) in names.iter().enumerate() {
            let shape = if *name == "neutral" {
                &person.neutral
            } else {
                &person
                    .expressions
                    .iter()
                    .find(|(n, _)| n == name)
                    .expect("expression exists")
                    .1
            };
            let (x, y) = ((c % 5) as u32 * cell, (c / 5) as u32 * cell);
            draw(
                &mut pm,
                &scheme,
                shape,
                x as f32,
                y as f32,
                cell as f32,
                red,
            );
        }
        pm.save_png(out.join(format!("person_{r}.png")))?;
    }

    // Each builtin sequence: 7 frames evenly sampled, one row per sequence.
    let mut pm = sheet(7, BUILTIN_SEQUENCES.len(), 200);
    for (r, name) in BUILTIN_SEQUENCES.iter().enumerate() {
        let seq = builtin_sequence(name)?;
        for c in 0..7 {
            let f = c * (seq.len() - 1) / 6;
            draw(
                &mut pm,
                &scheme,
                &seq[f],
                c as f32 * 200.0,
                r as f32 * 200.0,
                200.0,
                red,
            );
        }
    }
    pm.save_png(out.join("sequences.png"))?;
    println!("wrote {}", out.display());
    Ok(())
}
