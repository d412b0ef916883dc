//! Drawing landmarks and boxes on a photo, so a person can check them (`detect --show`).

use image::{Rgb, RgbImage};

use crate::Face;

/// Draws every face's box (yellow) and its landmarks (green dots, red for the outer eye
/// corners 36 and 45) on a copy of the photo. Sizes follow the face's size.
pub fn draw_faces(photo: &RgbImage, faces: &[Face]) -> RgbImage {
    let mut img = photo.clone();
    for f in faces {
        let r = f.rect;
        let t = ((r.width() as f64 / 150.0).ceil() as i64).max(1);
        let yellow = Rgb([255, 220, 0]);
        for k in 0..t {
            hline(&mut img, r.left - k, r.right + k, r.top - k, yellow);
            hline(&mut img, r.left - k, r.right + k, r.bottom + k, yellow);
            vline(&mut img, r.left - k, r.top - k, r.bottom + k, yellow);
            vline(&mut img, r.right + k, r.top - k, r.bottom + k, yellow);
        }
        let rad = (r.width() as f64 / 90.0).max(1.5);
        for (i, p) in f.points.iter().enumerate() {
            let c = if f.points.len() == 68 && (i == 36 || i == 45) {
                Rgb([255, 40, 40])
            } else {
                Rgb([40, 255, 80])
            };
            dot(&mut img, p[0], p[1], rad, c);
        }
    }
    img
}

fn put(img: &mut RgbImage, x: i64, y: i64, c: Rgb<u8>) {
    if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
        img.put_pixel(x as u32, y as u32, c);
    }
}

fn hline(img: &mut RgbImage, x0: i64, x1: i64, y: i64, c: Rgb<u8>) {
    for x in x0..=x1 {
        put(img, x, y, c);
    }
}

fn vline(img: &mut RgbImage, x: i64, y0: i64, y1: i64, c: Rgb<u8>) {
    for y in y0..=y1 {
        put(img, x, y, c);
    }
}

fn dot(img: &mut RgbImage, cx: f64, cy: f64, r: f64, c: Rgb<u8>) {
    let (x0, x1) = ((cx - r).floor() as i64, (cx + r).ceil() as i64);
    let (y0, y1) = ((cy - r).floor() as i64, (cy + r).ceil() as i64);
    for y in y0..=y1 {
        for x in x0..=x1 {
            if (x as f64 - cx).powi(2) + (y as f64 - cy).powi(2) <= r * r {
                put(img, x, y, c);
            }
        }
    }
}
