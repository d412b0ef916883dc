//! One 512 × 512 frame of the fixture face: style render, and render + rasterise.

use criterion::{criterion_group, criterion_main, Criterion};
use facetoon_sdk::brush::fixtures;
use facetoon_sdk::style::{Palette, StyleInput};

fn frame(c: &mut Criterion) {
    let strokes = fixtures::face(512.0);
    let palette = Palette::default();
    let style = facetoon_cartoon::style();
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
    c.bench_function("cartoon/render", |b| {
        b.iter(|| style.render(std::hint::black_box(&input)).unwrap())
    });
    c.bench_function("cartoon/render+rasterize_512", |b| {
        b.iter(|| {
            style
                .render(std::hint::black_box(&input))
                .unwrap()
                .rasterize(1.0)
                .unwrap()
        })
    });
}

criterion_group!(benches, frame);
criterion_main!(benches);
