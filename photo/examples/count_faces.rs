//! Diagnostic: faces found per photo, upright search only and with the tilted searches:
//! `cargo run --release -p facetoon-photo --example count_faces -- PHOTO...`.
use facetoon_photo::{detect, image_io, GreyImage};

fn main() {
    let det = detect::FaceDetector::new();
    for path in std::env::args().skip(1) {
        let grey = GreyImage::from_rgb(&image_io::load_rgb(std::path::Path::new(&path)).unwrap());
        let upright = det.detect(
            &grey,
            &detect::DetectOptions {
                tilt: 0.0,
                ..Default::default()
            },
        );
        let all = det.detect(
            &grey,
            &detect::DetectOptions {
                tilt_always: true,
                ..Default::default()
            },
        );
        let tilted: Vec<String> = all
            .iter()
            .filter(|d| d.angle != 0.0)
            .map(|d| {
                format!(
                    "{}px at ({}, {}) {:+}° score {:.1}",
                    d.rect.width(),
                    d.rect.left,
                    d.rect.top,
                    d.angle,
                    d.score
                )
            })
            .collect();
        println!(
            "{path}: {} upright, {} with tilts {tilted:?}",
            upright.len(),
            all.len()
        );
    }
}
