//! Drawing landmarks and boxes on a photo, so a person can check them (`detect --show`).

use image::{Rgb, RgbImage};

use crate::Face;

/// Draws every face's box (yellow) and its landmarks (green dots, red for the outer eye
/// corners 36 and 45) on a copy of the photo, with its number in the box's top-left corner
/// (1 for the first face of `faces`: the largest, as `Landmarker::faces` orders them and
/// `FaceChoice::Number` counts). Sizes follow the face's size.
pub fn draw_faces(photo: &RgbImage, faces: &[Face]) -> RgbImage {
    let mut img = photo.clone();
    for (k, f) in faces.iter().enumerate() {
        let r = f.rect;
        let t = ((r.width() as f64 / 150.0).ceil() as i64).max(1);
        let yellow = Rgb([255, 220, 0]);
        for k in 0..t {
            hline(&mut img, r.left - k, r.right + k, r.top - k, yellow);
            hline(&mut img, r.left - k, r.right + k, r.bottom + k, yellow);
            vline(&mut img, r.left - k, r.top - k, r.bottom + k, yellow);
            vline(&mut img, r.right + k, r.top - k, r.bottom + k, yellow);
        }
        // the face's number (largest first, as `FaceChoice::Number` counts) in the corner
        number(
            &mut img,
            k + 1,
            r.left + t,
            r.top + t,
            (r.width() / 6).max(12),
        );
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

/// Which of a seven-segment digit's segments are lit (bits a–g: top, upper right, lower
/// right, bottom, lower left, upper left, middle).
const SEGMENTS: [u8; 10] = [
    0b0111111, 0b0000110, 0b1011011, 0b1001111, 0b1100110, 0b1101101, 0b1111101, 0b0000111,
    0b1111111, 0b1101111,
];

/// Writes `n` in yellow seven-segment digits `height` pixels tall on a black plate whose
/// top-left corner is (`x`, `y`).
fn number(img: &mut RgbImage, n: usize, x: i64, y: i64, height: i64) {
    let digits: Vec<usize> = n.to_string().bytes().map(|b| (b - b'0') as usize).collect();
    let (w, t) = (height / 2, (height / 8).max(2));
    let pad = t;
    let plate_w = pad + digits.len() as i64 * (w + pad);
    for yy in y..y + height + 2 * pad {
        hline(img, x, x + plate_w - 1, yy, Rgb([0, 0, 0]));
    }
    let yellow = Rgb([255, 220, 0]);
    for (i, &d) in digits.iter().enumerate() {
        let (x0, y0) = (x + pad + i as i64 * (w + pad), y + pad);
        let (x1, ym, y1) = (x0 + w - 1, y0 + height / 2 - t / 2, y0 + height - t);
        let bar = |img: &mut RgbImage, xa: i64, xb: i64, ya: i64, yb: i64| {
            for yy in ya..=yb {
                hline(img, xa, xb, yy, yellow);
            }
        };
        let s = SEGMENTS[d];
        let lit = |k: u8| s & (1 << k) != 0;
        if lit(0) {
            bar(img, x0, x1, y0, y0 + t - 1);
        }
        if lit(1) {
            bar(img, x1 - t + 1, x1, y0, ym + t - 1);
        }
        if lit(2) {
            bar(img, x1 - t + 1, x1, ym, y1 + t - 1);
        }
        if lit(3) {
            bar(img, x0, x1, y1, y1 + t - 1);
        }
        if lit(4) {
            bar(img, x0, x0 + t - 1, ym, y1 + t - 1);
        }
        if lit(5) {
            bar(img, x0, x0 + t - 1, y0, ym + t - 1);
        }
        if lit(6) {
            bar(img, x0, x1, ym, ym + t - 1);
        }
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::FaceBox;

    #[test]
    fn each_box_carries_its_number() {
        let photo = RgbImage::from_pixel(400, 200, Rgb([128, 128, 128]));
        let face = |left| Face {
            rect: FaceBox::from_xywh(left, 20, 120, 120),
            score: 1.0,
            points: vec![],
        };
        let img = draw_faces(&photo, &[face(10), face(200)]);
        let yellow = Rgb([255, 220, 0]);
        // box of width 120: border 1, digits 20 tall, 10 wide, bars 2, a plate padding of 2;
        // the digit's cell is x0..x0+9, y0..y0+19 with x0 = left + 1 + 2, y0 = 20 + 1 + 2
        let lit = |left: i64, dx: i64, dy: i64| {
            *img.get_pixel((left + 3 + dx) as u32, (23 + dy) as u32) == yellow
        };
        // "1": only the right bars
        assert!(lit(10, 9, 4) && lit(10, 9, 15));
        assert!(!lit(10, 0, 4) && !lit(10, 0, 15) && !lit(10, 5, 0));
        // "2": the top, the middle and the bottom, the upper right and the lower left
        assert!(lit(200, 5, 0) && lit(200, 5, 9) && lit(200, 5, 18));
        assert!(lit(200, 9, 4) && lit(200, 0, 15));
        assert!(!lit(200, 0, 4) && !lit(200, 9, 15));
        // on a black plate, the photo untouched beyond it
        assert_eq!(*img.get_pixel(14, 22), Rgb([0, 0, 0]));
        assert_eq!(*img.get_pixel(100, 100), Rgb([128, 128, 128]));
    }
}
