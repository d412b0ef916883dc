//! Renders a template the simple way, to look at it while drawing:
//! `cargo run -p facetoon-core --example preview_template -- templates/ava out.png [scale] [--no-anchors]`.
//!
//! The template is read with [`Template::load`] (so what you see is what the engine sees); each
//! stroke is drawn in order: regions filled with their palette colour (shading and blush
//! translucent), lines stroked with their nominal width in the line colour. Anchors are red
//! dots. Lint warnings are printed.

use std::path::Path;

use facetoon_core::scene::Color;
use facetoon_core::style::{FillClass, Role};
use facetoon_core::template::{self, Template};
use kurbo::{BezPath, PathEl};
use tiny_skia::{FillRule, Paint, PathBuilder, Pixmap, Stroke as SkStroke, Transform};

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let anchors = !args.iter().any(|a| a == "--no-anchors");
    let pos: Vec<&String> = args.iter().filter(|a| !a.starts_with("--")).collect();
    let [dir, out, rest @ ..] = pos.as_slice() else {
        return Err(
            "usage: preview_template <template dir> <out.png> [scale] [--no-anchors]".into(),
        );
    };
    let scale: f32 = rest.first().map(|s| s.parse()).transpose()?.unwrap_or(1.0);
    for d in template::lint(Path::new(dir.as_str())) {
        eprintln!("{d}");
    }
    let t = Template::load(Path::new(dir.as_str()))?;
    let vb = t.view_box;
    let w = (vb.width() as f32 * scale).ceil() as u32;
    let h = (vb.height() as f32 * scale).ceil() as u32;
    let mut pix = Pixmap::new(w, h).ok_or("canvas too large")?;
    pix.fill(sk_color(t.palette.background, 1.0));
    let ts = Transform::from_row(
        scale,
        0.0,
        0.0,
        scale,
        -vb.x0 as f32 * scale,
        -vb.y0 as f32 * scale,
    );
    for s in &t.strokes {
        let Some(path) = to_skia(&s.path) else {
            continue;
        };
        match (s.role, s.fill) {
            (Role::Fill | Role::Shading | Role::Highlight, Some(class)) => {
                let alpha = match (s.role, class) {
                    (_, FillClass::Blush) => 0.45,
                    (Role::Shading, _) => 0.55,
                    _ => 1.0,
                };
                let paint = paint(t.palette.color(class), alpha);
                pix.fill_path(&path, &paint, FillRule::Winding, ts, None);
            }
            _ => {
                let stroke = SkStroke {
                    width: s.width as f32,
                    line_cap: tiny_skia::LineCap::Round,
                    ..Default::default()
                };
                pix.stroke_path(&path, &paint(t.palette.line, 1.0), &stroke, ts, None);
            }
        }
    }
    if anchors {
        let red = paint(Color::rgb(0xe0, 0x20, 0x20), 0.9);
        for p in &t.anchors.points {
            if let Some(c) = PathBuilder::from_circle(p.x as f32, p.y as f32, 1.6) {
                pix.fill_path(&c, &red, FillRule::Winding, ts, None);
            }
        }
    }
    pix.save_png(out.as_str())?;
    println!(
        "{}: {} strokes, {} anchors -> {out}",
        t.name,
        t.strokes.len(),
        t.anchors.len()
    );
    Ok(())
}

fn sk_color(c: Color, alpha: f32) -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(c.r, c.g, c.b, (c.a as f32 * alpha).round() as u8)
}

fn paint(c: Color, alpha: f32) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(sk_color(c, alpha));
    p.anti_alias = true;
    p
}

fn to_skia(path: &BezPath) -> Option<tiny_skia::Path> {
    let mut b = PathBuilder::new();
    let f = |v: f64| v as f32;
    for el in path.elements() {
        match *el {
            PathEl::MoveTo(p) => b.move_to(f(p.x), f(p.y)),
            PathEl::LineTo(p) => b.line_to(f(p.x), f(p.y)),
            PathEl::QuadTo(a, p) => b.quad_to(f(a.x), f(a.y), f(p.x), f(p.y)),
            PathEl::CurveTo(a, c, p) => b.cubic_to(f(a.x), f(a.y), f(c.x), f(c.y), f(p.x), f(p.y)),
            PathEl::ClosePath => b.close(),
        }
    }
    b.finish()
}
