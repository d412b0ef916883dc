//! A contact sheet of photos beside the characters drawn from them:
//! `likeness_sheet OUT.png PHOTO CHARACTER.png [PHOTO CHARACTER.png ...]` (two pairs a row,
//! each photo scaled to its character's height). `docs/likeness.sh` makes the README's sheet.

use image::{imageops, RgbImage};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 3 || args.len().is_multiple_of(2) {
        eprintln!("usage: likeness_sheet OUT.png PHOTO CHARACTER.png [PHOTO CHARACTER.png ...]");
        std::process::exit(2);
    }
    let load = |p: &str| -> RgbImage {
        match image::open(p) {
            Ok(i) => i.to_rgb8(),
            Err(e) => {
                eprintln!("error: {p}: {e}");
                std::process::exit(1);
            }
        }
    };
    let pairs: Vec<(RgbImage, RgbImage)> = args[1..]
        .chunks(2)
        .map(|c| {
            let (photo, ch) = (load(&c[0]), load(&c[1]));
            let h = ch.height();
            let w = (photo.width() as f64 * h as f64 / photo.height() as f64).round() as u32;
            (
                imageops::resize(&photo, w, h, imageops::FilterType::Triangle),
                ch,
            )
        })
        .collect();
    let gap = 8;
    let cell_w = pairs
        .iter()
        .map(|(p, c)| p.width() + c.width())
        .max()
        .unwrap_or(0)
        + gap;
    let cell_h = pairs.iter().map(|(_, c)| c.height()).max().unwrap_or(0) + gap;
    let rows = pairs.len().div_ceil(2) as u32;
    let mut sheet = RgbImage::from_pixel(
        2 * cell_w + gap,
        rows * cell_h + gap,
        image::Rgb([255, 255, 255]),
    );
    for (k, (p, c)) in pairs.iter().enumerate() {
        let (x, y) = (gap + (k as u32 % 2) * cell_w, gap + (k as u32 / 2) * cell_h);
        imageops::overlay(&mut sheet, p, x as i64, y as i64);
        imageops::overlay(&mut sheet, c, (x + p.width()) as i64, y as i64);
    }
    if let Err(e) = sheet.save(&args[0]) {
        eprintln!("error: {}: {e}", args[0]);
        std::process::exit(1);
    }
    eprintln!("wrote {} ({} pairs)", args[0], pairs.len());
}
