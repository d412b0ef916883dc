//! One 512 × 512 frame of the fixture face: style render, and render + rasterise (wall
//! clock, and the thread's CPU time, which stays meaningful on a shared, loaded machine).

use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion};
use facetoon_sdk::brush::fixtures;
use facetoon_sdk::style::{Palette, StyleInput};

fn frame(c: &mut Criterion) {
    let strokes = fixtures::face(512.0);
    let palette = Palette::default();
    let style = facetoon_sketch::style();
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
    c.bench_function("sketch/render", |b| {
        b.iter(|| style.render(std::hint::black_box(&input)).unwrap())
    });
    c.bench_function("sketch/render+rasterize_512", |b| {
        b.iter(|| {
            style
                .render(std::hint::black_box(&input))
                .unwrap()
                .rasterize(1.0)
                .unwrap()
        })
    });
    c.bench_function(&format!("{}/render+rasterize_512_cpu", style.name()), |b| {
        b.iter_custom(|iters| {
            let (c0, w0) = (thread_cpu(), Instant::now());
            for _ in 0..iters {
                let scene = style.render(std::hint::black_box(&input)).unwrap();
                std::hint::black_box(scene.rasterize(1.0).unwrap());
            }
            match (c0, thread_cpu()) {
                (Some(a), Some(b)) => b.saturating_sub(a),
                _ => w0.elapsed(),
            }
        })
    });
}

/// CPU time this thread has run (Linux: `/proc/thread-self/schedstat`, nanoseconds).
fn thread_cpu() -> Option<Duration> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: u64 = s.split_whitespace().next()?.parse().ok()?;
    Some(Duration::from_nanos(ns))
}

criterion_group!(benches, frame);
criterion_main!(benches);
