//! Photos that are not ordinary: each gives a clear error or is handled correctly, never a
//! panic. Inputs are made here with the image crate (nothing large is committed).

use crate::common;

use std::path::{Path, PathBuf};

use facetoon_photo::image::{self, ImageEncoder, RgbImage};
use facetoon_photo::{image_io, Error, GreyImage, Landmarker};

fn imm_photo(test: &str) -> Option<RgbImage> {
    let dir = common::shared_or_skip("imm_face_db", test)?;
    Some(image_io::load_rgb(&dir.join("01-1m.jpg")).unwrap())
}

fn landmarker(test: &str) -> Option<Landmarker> {
    let p = common::model_or_skip(test)?;
    Some(Landmarker::load(Some(&p)).unwrap())
}

fn write(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

fn jpeg(img: &RgbImage, exif: Option<Vec<u8>>) -> Vec<u8> {
    let mut out = Vec::new();
    let mut enc = image::codecs::jpeg::JpegEncoder::new_with_quality(&mut out, 92);
    if let Some(e) = exif {
        enc.set_exif_metadata(e).unwrap();
    }
    enc.write_image(
        img.as_raw(),
        img.width(),
        img.height(),
        image::ExtendedColorType::Rgb8,
    )
    .unwrap();
    out
}

fn mean_dist(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt())
        .sum::<f64>()
        / a.len() as f64
}

/// The landmarks of the IMM face as decoded normally, for comparisons.
fn reference(lm: &Landmarker, img: &RgbImage) -> Vec<[f64; 2]> {
    lm.largest_face(&GreyImage::from_rgb(img)).unwrap().points
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn no_face_is_a_clear_error() {
    let Some(lm) = landmarker("no_face_is_a_clear_error") else {
        return;
    };
    // a smooth gradient: nothing like a face
    let img = RgbImage::from_fn(320, 240, |x, y| {
        image::Rgb([(x % 256) as u8, (y % 256) as u8, 128])
    });
    let e = lm
        .largest_face(&GreyImage::from_rgb(&img))
        .map(|_| ())
        .expect_err("an error");
    assert!(matches!(e, Error::NoFace(_)));
    assert!(e.to_string().contains("no face found"), "{e}");
}

#[test]
fn tiny_images_are_refused_before_decoding() {
    let tmp = tempfile::tempdir().unwrap();
    let img = RgbImage::from_pixel(20, 16, image::Rgb([200, 180, 160]));
    let p = write(tmp.path(), "tiny.jpg", &jpeg(&img, None));
    let e = image_io::load_rgb(&p).map(|_| ()).expect_err("an error");
    let m = e.to_string();
    assert!(m.contains("tiny.jpg") && m.contains("20×16"), "{m}");
}

/// A PNG whose header claims 20000×20000 pixels (400 MP): refused from the header, without
/// allocating the image.
#[test]
fn huge_images_are_refused_from_the_header() {
    let mut png = vec![0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A];
    let mut ihdr = b"IHDR".to_vec();
    ihdr.extend_from_slice(&20000u32.to_be_bytes());
    ihdr.extend_from_slice(&20000u32.to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]); // 8-bit RGB
    png.extend_from_slice(&13u32.to_be_bytes());
    png.extend_from_slice(&ihdr);
    png.extend_from_slice(&crc32fast::hash(&ihdr).to_be_bytes());
    // an IDAT that is far too short: a decoder that tried would fail differently
    png.extend_from_slice(&[0, 0, 0, 0, b'I', b'D', b'A', b'T', 0x35, 0xAF, 0x06, 0x1E]);
    let e = image_io::decode_rgb(&png)
        .map(|_| ())
        .expect_err("an error");
    let m = e.to_string();
    assert!(m.contains("20000×20000") && m.contains("megapixels"), "{m}");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn corrupt_and_truncated_files_are_errors() {
    let Some(img) = imm_photo("corrupt_and_truncated_files_are_errors") else {
        return;
    };
    let tmp = tempfile::tempdir().unwrap();
    // not an image at all
    let p = write(
        tmp.path(),
        "notes.jpg",
        b"these are not the pixels you are looking for",
    );
    let m = image_io::load_rgb(&p)
        .map(|_| ())
        .expect_err("an error")
        .to_string();
    assert!(
        m.contains("notes.jpg") && m.contains("not a JPEG or PNG"),
        "{m}"
    );
    // a JPEG cut short, a PNG cut short
    let full = jpeg(&img, None);
    for cut in [full.len() / 2, 600, 100] {
        let p = write(tmp.path(), "cut.jpg", &full[..cut]);
        let m = image_io::load_rgb(&p)
            .map(|_| ())
            .expect_err("an error")
            .to_string();
        assert!(m.contains("cut.jpg") && m.contains("truncated"), "{m}");
    }
    let mut png = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .unwrap();
    let p = write(tmp.path(), "cut.png", &png[..png.len() / 2]);
    let m = image_io::load_rgb(&p)
        .map(|_| ())
        .expect_err("an error")
        .to_string();
    assert!(m.contains("corrupt or truncated"), "{m}");
    // a missing file
    let m = image_io::load_rgb(&tmp.path().join("absent.jpg"))
        .map(|_| ())
        .expect_err("an error")
        .to_string();
    assert!(m.contains("absent.jpg"), "{m}");
    // a GIF is refused by name
    let mut gif = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut gif), image::ImageFormat::Gif)
        .ok();
    if !gif.is_empty() {
        let m = image_io::decode_rgb(&gif)
            .map(|_| ())
            .expect_err("an error")
            .to_string();
        assert!(m.contains("Gif") && m.contains("JPEG or PNG"), "{m}");
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn grey_and_16_bit_photos_work() {
    let test = "grey_and_16_bit_photos_work";
    let (Some(img), Some(lm)) = (imm_photo(test), landmarker(test)) else {
        return;
    };
    let want = reference(&lm, &img);
    let tmp = tempfile::tempdir().unwrap();
    // 8-bit grey JPEG and PNG
    let grey = image::DynamicImage::ImageRgb8(img.clone()).to_luma8();
    let p = tmp.path().join("grey.png");
    grey.save(&p).unwrap();
    let g = image_io::load_rgb(&p).unwrap();
    assert_eq!(g.dimensions(), (640, 480));
    assert!(g.pixels().all(|p| p[0] == p[1] && p[1] == p[2]));
    let got = lm.largest_face(&GreyImage::from_rgb(&g)).unwrap().points;
    let d = mean_dist(&got, &want);
    println!("grey PNG: {d:.2} px from the colour photo's landmarks");
    assert!(d < 4.0, "{d}");
    let p = tmp.path().join("grey.jpg");
    grey.save(&p).unwrap();
    assert!(lm
        .largest_face(&GreyImage::from_rgb(&image_io::load_rgb(&p).unwrap()))
        .is_ok());
    // 16-bit RGB PNG: the same pixels scaled to 16 bits give the same landmarks exactly
    let wide = image::DynamicImage::ImageRgb8(img.clone()).to_rgb16();
    let p = tmp.path().join("wide.png");
    wide.save(&p).unwrap();
    let back = image_io::load_rgb(&p).unwrap();
    assert_eq!(back.as_raw(), img.as_raw());
    assert_eq!(reference(&lm, &back), want);
    // 16-bit grey with alpha
    let la = image::DynamicImage::ImageRgb8(img.clone()).to_luma_alpha16();
    let p = tmp.path().join("la16.png");
    la.save(&p).unwrap();
    assert!(lm
        .largest_face(&GreyImage::from_rgb(&image_io::load_rgb(&p).unwrap()))
        .is_ok());
}

/// A CMYK JPEG (as print workflows write them) decodes to the right colours and its face is
/// found.
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn cmyk_jpeg_works() {
    let test = "cmyk_jpeg_works";
    let (Some(img), Some(lm)) = (imm_photo(test), landmarker(test)) else {
        return;
    };
    // naive CMYK: C = 255 − R, M = 255 − G, Y = 255 − B, K = 0
    let cmyk: Vec<u8> = img
        .pixels()
        .flat_map(|p| [255 - p[0], 255 - p[1], 255 - p[2], 0])
        .collect();
    let mut bytes = Vec::new();
    jpeg_encoder::Encoder::new(&mut bytes, 95)
        .encode(&cmyk, 640, 480, jpeg_encoder::ColorType::Cmyk)
        .unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let p = write(tmp.path(), "cmyk.jpg", &bytes);
    let rgb = image_io::load_rgb(&p).unwrap();
    assert_eq!(rgb.dimensions(), (640, 480));
    let diff = rgb
        .as_raw()
        .iter()
        .zip(img.as_raw())
        .map(|(a, b)| (*a as f64 - *b as f64).abs())
        .sum::<f64>()
        / (640.0 * 480.0 * 3.0);
    println!("CMYK JPEG: mean |ΔRGB| {diff:.2}");
    assert!(diff < 8.0, "colours off by {diff} on average");
    let d = mean_dist(&reference(&lm, &rgb), &reference(&lm, &img));
    println!("CMYK JPEG: {d:.2} px from the RGB photo's landmarks");
    assert!(d < 4.0);
}

/// An EXIF orientation (a phone held sideways) is applied: the photo comes out upright and
/// the landmarks are those of the upright photo.
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn exif_rotation_is_respected() {
    let test = "exif_rotation_is_respected";
    let (Some(img), Some(lm)) = (imm_photo(test), landmarks_and(test)) else {
        return;
    };
    let want = reference(&lm, &img);
    // stored turned 90° anticlockwise, with orientation 6 ("rotate 90° clockwise to view")
    let stored = image::imageops::rotate270(&img);
    assert_eq!(stored.dimensions(), (480, 640));
    let tiff: Vec<u8> = [
        &b"II*\0"[..],
        &8u32.to_le_bytes(),
        &1u16.to_le_bytes(),
        &0x0112u16.to_le_bytes(),
        &3u16.to_le_bytes(),
        &1u32.to_le_bytes(),
        &6u16.to_le_bytes(),
        &[0, 0],
        &0u32.to_le_bytes(),
    ]
    .concat();
    let bytes = jpeg(&stored, Some(tiff));
    let tmp = tempfile::tempdir().unwrap();
    let p = write(tmp.path(), "phone.jpg", &bytes);
    let up = image_io::load_rgb(&p).unwrap();
    assert_eq!(up.dimensions(), (640, 480), "orientation not applied");
    let d = mean_dist(&reference(&lm, &up), &want);
    println!("EXIF-rotated JPEG: {d:.2} px from the upright photo's landmarks");
    assert!(d < 4.0, "{d}");
    // without the tag the same pixels stay on their side
    let side = image_io::decode_rgb(&jpeg(&stored, None)).unwrap();
    assert_eq!(side.dimensions(), (480, 640));
}

fn landmarks_and(test: &str) -> Option<Landmarker> {
    landmarker(test)
}

/// A missing model names the ways to install it.
#[test]
fn a_missing_model_says_how_to_install_it() {
    let e = Landmarker::load(Some(Path::new("/nonexistent/shape_predictor.dat")))
        .err()
        .unwrap();
    let m = e.to_string();
    assert!(m.contains("apt-get install libdlib-data"), "{m}");
    assert!(m.contains("pip install face-recognition-models"), "{m}");
    // a file that is not a model
    let tmp = tempfile::tempdir().unwrap();
    let p = write(tmp.path(), "model.dat", b"\x01\x02not a model");
    let m = Landmarker::load(Some(&p)).err().unwrap().to_string();
    assert!(m.contains("model.dat"), "{m}");
}
