//! Diagnostic: the pixels of the JPEG decoders against libjpeg-turbo's `djpeg` (what dlib sees):
//! `cargo run --release -p facetoon-photo --example jpeg_vs_libjpeg -- PHOTO.jpg...`.
//! Prints, per photo, the largest RGB difference and the number of differing grey pixels for
//! this crate's decoder (`image_io::load_rgb`) and for the `image` crate's (zune-jpeg).
use std::process::Command;

use facetoon_photo::{image_io, GreyImage};

fn grey_of(rgb: &image::RgbImage) -> Vec<u8> {
    GreyImage::from_rgb(rgb).pixels
}

fn diff(a: &[u8], b: &[u8]) -> (u8, usize) {
    let max = a
        .iter()
        .zip(b)
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0);
    (max, a.iter().zip(b).filter(|(x, y)| x != y).count())
}

fn main() {
    let (mut worst_ours, mut worst_zune) = (0u8, 0u8);
    for path in std::env::args().skip(1) {
        let out = Command::new("djpeg").arg("-ppm").arg(&path).output();
        let Some(out) = out.ok().filter(|o| o.status.success()) else {
            eprintln!("{path}: djpeg failed (is libjpeg-turbo-progs installed?)");
            continue;
        };
        let lj = image::load_from_memory_with_format(&out.stdout, image::ImageFormat::Pnm)
            .unwrap()
            .to_rgb8();
        let bytes = std::fs::read(&path).unwrap();
        let ours = image_io::load_rgb(std::path::Path::new(&path)).unwrap();
        let zune = image::load_from_memory(&bytes).unwrap().to_rgb8();
        let libjpeg_path = facetoon_photo::jpeg::decode(&bytes).is_some();
        let (om, _) = diff(&lj, &ours);
        let (zm, _) = diff(&lj, &zune);
        let (_, og) = diff(&grey_of(&lj), &grey_of(&ours));
        let (_, zg) = diff(&grey_of(&lj), &grey_of(&zune));
        println!(
            "{path} {}x{}: ours{} max {om} ({og} grey pixels differ); zune max {zm} ({zg} grey pixels differ)",
            lj.width(),
            lj.height(),
            if libjpeg_path { "" } else { " (image crate)" }
        );
        worst_ours = worst_ours.max(om);
        worst_zune = worst_zune.max(zm);
    }
    println!("largest RGB difference from djpeg: ours {worst_ours}, zune-jpeg {worst_zune}");
}
