//! Validates the synthetic mean face against real 68-point faces (read-only shared data):
//! after a similarity Procrustes fit, the mean error normalised by the real face's outer
//! interocular distance must be small. Skips (with a message) when the data are absent.

use std::path::{Path, PathBuf};

use facetoon_core::population::mean_face;
use facetoon_core::Shape;
use kurbo::{Point, Vec2};

/// The shared data folder: `$FACETOON_DATA`, else `<workspace>/../shared/data`, else (for a
/// worktree one level deeper) `<workspace>/../../shared/data`.
fn data_dir() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let candidates = [
        manifest.join("../../shared/data"),
        manifest.join("../../../shared/data"),
    ];
    std::env::var_os("FACETOON_DATA")
        .map(PathBuf::from)
        .into_iter()
        .chain(candidates)
        .find(|p| p.is_dir())
        .unwrap_or_else(|| manifest.join("../../shared/data"))
}

/// Parses an iBUG `.pts` file: header lines up to `{`, then `x y` per line, until `}`.
fn read_pts(path: &Path) -> Shape {
    let text = std::fs::read_to_string(path).expect("readable .pts");
    let body = text
        .split('{')
        .nth(1)
        .expect("pts has `{`")
        .split('}')
        .next()
        .expect("pts body");
    let pts = body
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .map(|t| t.parse().expect("number"))
                .collect();
            Point::new(v[0], v[1])
        })
        .collect();
    Shape::new(pts)
}

/// Parses a dlib imglab XML: every `<box>` with 68 `<part name x y>` children is one face.
fn read_dlib_xml(path: &Path) -> Vec<Shape> {
    let text = std::fs::read_to_string(path).expect("readable xml");
    let doc = roxmltree::Document::parse(&text).expect("well-formed xml");
    let mut faces = Vec::new();
    for b in doc.descendants().filter(|n| n.has_tag_name("box")) {
        let mut parts: Vec<(usize, Point)> = b
            .children()
            .filter(|n| n.has_tag_name("part"))
            .map(|p| {
                let num = |a: &str| {
                    p.attribute(a)
                        .expect("attribute")
                        .parse::<f64>()
                        .expect("number")
                };
                (
                    p.attribute("name").expect("name").parse().expect("index"),
                    Point::new(num("x"), num("y")),
                )
            })
            .collect();
        if parts.len() == 68 {
            parts.sort_by_key(|p| p.0);
            faces.push(Shape::new(parts.into_iter().map(|p| p.1).collect()));
        }
    }
    faces
}

/// Least-squares similarity (scale, rotation, translation) mapping `src` onto `dst`
/// (Umeyama / complex-number closed form, no reflection).
fn fit_similarity(src: &Shape, dst: &Shape) -> Shape {
    let (cs, cd) = (src.centroid(), dst.centroid());
    let (mut a, mut b, mut n) = (0.0, 0.0, 0.0);
    for (p, q) in src.points.iter().zip(&dst.points) {
        let (u, v) = (*p - cs, *q - cd);
        a += u.x * v.x + u.y * v.y;
        b += u.x * v.y - u.y * v.x;
        n += u.hypot2();
    }
    let (a, b) = (a / n, b / n); // s·cos θ, s·sin θ
    Shape::new(
        src.points
            .iter()
            .map(|p| {
                let u = *p - cs;
                cd + Vec2::new(a * u.x - b * u.y, b * u.x + a * u.y)
            })
            .collect(),
    )
}

/// Mean point error of `model` fitted onto `face`, over `face`'s outer interocular distance.
fn nme(model: &Shape, face: &Shape) -> f64 {
    let fitted = fit_similarity(model, face);
    fitted.mean_distance(face) / face.points[36].distance(face.points[45])
}

/// Mean of faces after iterative similarity alignment (generalised Procrustes, 10 rounds).
fn procrustes_mean(faces: &[Shape]) -> Shape {
    let mut mean = faces[0].clone();
    for _ in 0..10 {
        let aligned: Vec<Shape> = faces.iter().map(|f| fit_similarity(f, &mean)).collect();
        let pts = (0..68)
            .map(|i| {
                let s = aligned
                    .iter()
                    .fold(Vec2::ZERO, |acc, f| acc + f.points[i].to_vec2());
                (s / aligned.len() as f64).to_point()
            })
            .collect();
        mean = fit_similarity(&Shape::new(pts), &faces[0]);
    }
    mean
}

const REGIONS: [(&str, std::ops::Range<usize>); 6] = [
    ("contour", 0..17),
    ("brows", 17..27),
    ("nose", 27..36),
    ("eyes", 36..48),
    ("outer lips", 48..60),
    ("inner lips", 60..68),
];

fn region_report(model: &Shape, face: &Shape) -> String {
    let fitted = fit_similarity(model, face);
    let iod = face.points[36].distance(face.points[45]);
    REGIONS
        .iter()
        .map(|(name, r)| {
            let e: f64 = r
                .clone()
                .map(|i| fitted.points[i].distance(face.points[i]))
                .sum::<f64>()
                / r.len() as f64;
            format!("{name} {:.3}", e / iod)
        })
        .collect::<Vec<_>>()
        .join(", ")
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]
fn mean_face_matches_real_faces_after_procrustes() {
    let dir = data_dir();
    let pts = dir.join("ibug_300w_sample_eos/image_0010.pts");
    let xmls = [
        "training_with_face_landmarks.xml",
        "testing_with_face_landmarks.xml",
    ]
    .map(|f| dir.join("dlib_examples_faces").join(f));
    if !pts.exists() || xmls.iter().any(|p| !p.exists()) {
        eprintln!(
            "skipping: real landmark data not found under {}",
            dir.display()
        );
        return;
    }
    let mean = mean_face();
    let ibug = read_pts(&pts);
    assert_eq!(ibug.len(), 68);
    let e_ibug = nme(&mean, &ibug);
    let faces: Vec<Shape> = xmls.iter().flat_map(|p| read_dlib_xml(p)).collect();
    assert_eq!(faces.len(), 43, "the dlib example XMLs hold 43 faces");
    let errs: Vec<f64> = faces.iter().map(|f| nme(&mean, f)).collect();
    let e_dlib = errs.iter().sum::<f64>() / errs.len() as f64;
    let e_max = errs.iter().cloned().fold(0.0, f64::max);
    let dmean = procrustes_mean(&faces);
    let e_vs_mean = nme(&mean, &dmean);
    // Reference: how well does the dlib faces' own Procrustes mean fit them?
    let e_own = faces.iter().map(|f| nme(&dmean, f)).sum::<f64>() / faces.len() as f64;
    println!("mean-face NME: image_0010 {e_ibug:.4}; dlib 43 faces mean {e_dlib:.4} (max {e_max:.4}); own-mean baseline {e_own:.4}");
    println!(
        "mean face vs dlib Procrustes mean: {e_vs_mean:.4} ({})",
        region_report(&mean, &dmean)
    );
    println!("image_0010 regions: {}", region_report(&mean, &ibug));
    let e_ibug_own = nme(&dmean, &ibug);
    println!("image_0010 fitted by the dlib Procrustes mean instead: {e_ibug_own:.4}");
    // image_0010 is turned a little (yaw), which no frontal mean can fit closely.
    assert!(e_ibug < 0.11, "image_0010 NME {e_ibug}");
    assert!(
        e_ibug < e_ibug_own + 0.03,
        "image_0010: synthetic {e_ibug} vs data mean {e_ibug_own}"
    );
    assert!(e_dlib < 0.10, "dlib mean NME {e_dlib}");
    assert!(
        e_vs_mean < 0.055,
        "NME against the dlib Procrustes mean {e_vs_mean}"
    );
    // The synthetic mean must be nearly as good a template as the data's own mean.
    assert!(
        e_dlib < e_own + 0.03,
        "synthetic {e_dlib} vs data mean {e_own}"
    );
}
