//! The Rust ERT reproduces dlib's own landmarks: the shared dlib example faces'
//! `*_with_face_landmarks.xml` were made by `shape_predictor_68_face_landmarks.dat` from the
//! boxes written there; we run the same model from the same boxes.

use crate::common;

use facetoon_photo::ert::BoxMapping;
use facetoon_photo::{image_io, FaceBox, GreyImage};

struct XmlFace {
    image: String,
    rect: FaceBox,
    parts: Vec<[f64; 2]>,
}

fn read_xml(path: &std::path::Path) -> Vec<XmlFace> {
    let text = std::fs::read_to_string(path).unwrap();
    let doc = roxmltree::Document::parse_with_options(
        &text,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            ..Default::default()
        },
    )
    .unwrap();
    let mut out = Vec::new();
    for img in doc.descendants().filter(|n| n.has_tag_name("image")) {
        let file = img.attribute("file").unwrap().to_string();
        for b in img.children().filter(|n| n.has_tag_name("box")) {
            let a = |k: &str| b.attribute(k).unwrap().parse::<i64>().unwrap();
            let rect = FaceBox::from_xywh(a("left"), a("top"), a("width"), a("height"));
            let mut parts = vec![[0.0; 2]; 68];
            for p in b.children().filter(|n| n.has_tag_name("part")) {
                let i: usize = p.attribute("name").unwrap().parse().unwrap();
                parts[i] = [
                    p.attribute("x").unwrap().parse().unwrap(),
                    p.attribute("y").unwrap().parse().unwrap(),
                ];
            }
            out.push(XmlFace {
                image: file.clone(),
                rect,
                parts,
            });
        }
    }
    out
}

/// Every face of both XMLs.
fn all_faces(dir: &std::path::Path) -> Vec<XmlFace> {
    let mut faces = read_xml(&dir.join("training_with_face_landmarks.xml"));
    faces.extend(read_xml(&dir.join("testing_with_face_landmarks.xml")));
    assert_eq!(faces.len(), 43);
    faces
}

/// Errors of the landmarks, rounded as dlib rounds them, against the XML: (mean, max) px over
/// all points, the number of identical points, and the largest unrounded error.
fn compare(
    faces: &[XmlFace],
    sp: &facetoon_photo::ShapePredictor,
    mut grey: impl FnMut(&str) -> GreyImage,
) -> (f64, f64, usize, f64) {
    let (mut worst, mut worst_raw, mut sum, mut exact) = (0.0f64, 0.0f64, 0.0, 0usize);
    for f in faces {
        let g = grey(&f.image);
        let pred = sp.predict_with(&g, &f.rect, BoxMapping::Similarity2014);
        let (mut fmax, mut fsum) = (0.0f64, 0.0);
        for (p, t) in pred.iter().zip(&f.parts) {
            // dlib writes whole pixels, rounded with floor(x + 0.5)
            let r = [(p[0] + 0.5).floor(), (p[1] + 0.5).floor()];
            let e = ((r[0] - t[0]).powi(2) + (r[1] - t[1]).powi(2)).sqrt();
            let raw = ((p[0] - t[0]).powi(2) + (p[1] - t[1]).powi(2)).sqrt();
            exact += (e == 0.0) as usize;
            fmax = fmax.max(e);
            fsum += e;
            worst_raw = worst_raw.max(raw);
        }
        println!(
            "  {} box {}x{} at ({}, {}): mean {:.3} px, max {:.3} px",
            f.image,
            f.rect.width(),
            f.rect.height(),
            f.rect.left,
            f.rect.top,
            fsum / 68.0,
            fmax
        );
        worst = worst.max(fmax);
        sum += fsum;
    }
    (sum / (faces.len() as f64 * 68.0), worst, exact, worst_raw)
}

/// A binary PPM (P6) as dlib's grey image.
fn read_ppm(bytes: &[u8]) -> GreyImage {
    let mut fields = Vec::new();
    let mut i = 0;
    while fields.len() < 4 {
        while bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        let s = i;
        while !bytes[i].is_ascii_whitespace() {
            i += 1;
        }
        fields.push(String::from_utf8_lossy(&bytes[s..i]).to_string());
    }
    assert_eq!(fields[0], "P6");
    assert_eq!(fields[3], "255");
    let (w, h): (usize, usize) = (fields[1].parse().unwrap(), fields[2].parse().unwrap());
    let data = &bytes[i + 1..];
    assert_eq!(data.len(), w * h * 3);
    GreyImage {
        width: w,
        height: h,
        pixels: data
            .chunks_exact(3)
            .map(|p| ((p[0] as u32 + p[1] as u32 + p[2] as u32) / 3) as u8)
            .collect(),
    }
}

/// With the pixels dlib saw (the JPEGs decoded by libjpeg, here libjpeg-turbo's `djpeg`), the
/// Rust ERT gives dlib's landmarks: every point identical, so the max error is 0 ≤ 0.5 px.
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn ert_reproduces_dlib_exactly_from_libjpeg_pixels() {
    let test = "ert_reproduces_dlib_exactly_from_libjpeg_pixels";
    let Some(dir) = common::shared_or_skip("dlib_examples_faces", test) else {
        return;
    };
    let Some(sp) = common::predictor(test) else {
        return;
    };
    if std::process::Command::new("djpeg")
        .arg("-version")
        .output()
        .is_err()
    {
        assert!(
            std::env::var_os("CI").is_none(),
            "{test}: djpeg (Debian libjpeg-turbo-progs) is missing under CI"
        );
        eprintln!("SKIPPED {test}: djpeg not found (apt-get install libjpeg-turbo-progs)");
        return;
    }
    assert_eq!(sp.num_parts(), 68);
    assert_eq!(sp.num_cascades(), 15);
    assert_eq!(sp.num_trees(), 15 * 500);
    let faces = all_faces(&dir);
    let (mean, max, exact, raw) = compare(&faces, sp, |name| {
        let out = std::process::Command::new("djpeg")
            .arg("-ppm")
            .arg(dir.join(name))
            .output()
            .unwrap();
        assert!(out.status.success());
        read_ppm(&out.stdout)
    });
    println!(
        "ERT vs dlib, libjpeg pixels, 43 faces: mean {mean:.4} px, max {max:.3} px, {exact}/2924 points identical (unrounded max {raw:.3} px)"
    );
    assert!(max <= 0.5, "max error {max} px > 0.5 px");
    assert_eq!(exact, 43 * 68);
}

/// Through this crate's pure-Rust decoder, which decodes baseline JPEGs with libjpeg's
/// arithmetic (islow IDCT, fancy upsampling, libjpeg's YCbCr tables), the pixels are
/// libjpeg's, so the landmarks are dlib's: max error ≤ 0.5 px on every face (in fact every
/// point identical).
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn ert_reproduces_dlib_through_the_pure_rust_decoder() {
    let test = "ert_reproduces_dlib_through_the_pure_rust_decoder";
    let Some(dir) = common::shared_or_skip("dlib_examples_faces", test) else {
        return;
    };
    let Some(sp) = common::predictor(test) else {
        return;
    };
    let faces = all_faces(&dir);
    let (mean, max, exact, raw) = compare(&faces, sp, |name| {
        GreyImage::from_rgb(&image_io::load_rgb(&dir.join(name)).unwrap())
    });
    println!(
        "ERT vs dlib, pure-Rust decoder, 43 faces: mean {mean:.4} px, max {max:.3} px, {exact}/2924 points identical (unrounded max {raw:.3} px)"
    );
    assert!(max <= 0.5, "max error {max} px > 0.5 px");
    assert!(mean <= 0.01, "mean error {mean} px");
    assert_eq!(exact, 43 * 68);
}

/// The decoder's pixels against libjpeg-turbo's `djpeg` on the shared dlib photos: identical
/// (a diagnostic of why the test above holds; skipped without djpeg).
#[test]
fn pure_rust_jpeg_pixels_equal_libjpeg() {
    let test = "pure_rust_jpeg_pixels_equal_libjpeg";
    let Some(dir) = common::shared_or_skip("dlib_examples_faces", test) else {
        return;
    };
    if std::process::Command::new("djpeg")
        .arg("-version")
        .output()
        .is_err()
    {
        assert!(
            std::env::var_os("CI").is_none(),
            "{test}: djpeg (Debian libjpeg-turbo-progs) is missing under CI"
        );
        eprintln!("SKIPPED {test}: djpeg not found (apt-get install libjpeg-turbo-progs)");
        return;
    }
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "jpg"))
        .collect();
    names.sort();
    assert_eq!(names.len(), 9);
    for p in &names {
        let bytes = std::fs::read(p).unwrap();
        let ours = facetoon_photo::jpeg::decode(&bytes)
            .unwrap_or_else(|| panic!("{}: not decoded as a baseline JPEG", p.display()));
        let out = std::process::Command::new("djpeg")
            .arg("-ppm")
            .arg(p)
            .output()
            .unwrap();
        assert!(out.status.success());
        let theirs = image::load_from_memory_with_format(&out.stdout, image::ImageFormat::Pnm)
            .unwrap()
            .to_rgb8();
        assert_eq!(
            (ours.width, ours.height, ours.channels),
            (theirs.width() as usize, theirs.height() as usize, 3)
        );
        let differ = ours
            .data
            .iter()
            .zip(theirs.as_raw())
            .filter(|(a, b)| a != b)
            .count();
        // the image crate's decoder, for comparison
        let zune = image::load_from_memory(&bytes).unwrap().to_rgb8();
        let zune_differ = zune
            .as_raw()
            .iter()
            .zip(theirs.as_raw())
            .filter(|(a, b)| a != b)
            .count();
        println!(
            "{}: {differ} samples differ from djpeg (zune-jpeg: {zune_differ})",
            p.file_name().unwrap().to_string_lossy()
        );
        assert_eq!(differ, 0, "{}", p.display());
    }
}
