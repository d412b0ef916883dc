//! Speed of the photo pipeline on a 640×480 photo (an IMM face when shared/data is present,
//! else a synthetic image): face detection (the default search, which turns the image for
//! tilted heads only when no upright face is found; every angle always, as `detect --all`
//! does; upright only), the 68 landmarks, and both.

use criterion::{criterion_group, criterion_main, Criterion};
use facetoon_photo::{image_io, GreyImage, Landmarker};

fn photo() -> GreyImage {
    let mut dir = Some(std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")));
    while let Some(d) = dir {
        let p = d.join("shared/data/imm_face_db/01-1m.jpg");
        if p.exists() {
            return GreyImage::from_rgb(&image_io::load_rgb(&p).unwrap());
        }
        dir = d.parent().map(Into::into);
    }
    eprintln!("shared/data not found: benchmarking a synthetic 640×480 image");
    GreyImage {
        width: 640,
        height: 480,
        pixels: (0..640 * 480).map(|i| ((i * 7919) % 251) as u8).collect(),
    }
}

fn bench(c: &mut Criterion) {
    let Ok(lm) = Landmarker::load(None) else {
        eprintln!("landmark model not found: skipping the photo benchmarks");
        return;
    };
    let img = photo();
    let faces = lm.faces(&img);
    let mut g = c.benchmark_group("photo_640x480");
    g.sample_size(20);
    // the default search: upright, turned by ±15° only when no upright face is found
    g.bench_function("detect", |b| {
        b.iter(|| lm.detector.detect(&img, &lm.options))
    });
    let every_angle = facetoon_photo::detect::DetectOptions {
        tilt_always: true,
        ..lm.options
    };
    g.bench_function("detect_every_angle", |b| {
        b.iter(|| lm.detector.detect(&img, &every_angle))
    });
    let upright = facetoon_photo::detect::DetectOptions {
        tilt: 0.0,
        ..lm.options
    };
    g.bench_function("detect_upright_only", |b| {
        b.iter(|| lm.detector.detect(&img, &upright))
    });
    if let Some(f) = faces.first() {
        let rect = f.rect;
        g.bench_function("landmarks_68", |b| {
            b.iter(|| lm.predictor.predict(&img, &rect))
        });
    }
    g.bench_function("detect_and_landmarks", |b| b.iter(|| lm.faces(&img)));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
