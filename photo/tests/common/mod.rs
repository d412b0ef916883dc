//! Helpers shared by the photo crate's integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// `shared/data` found by walking up from this crate's folder, if present.
pub fn shared_data() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("FACETOON_SHARED_DATA").filter(|p| !p.is_empty()) {
        return Some(PathBuf::from(p)).filter(|p| p.is_dir());
    }
    let mut dir = Some(PathBuf::from(env!("CARGO_MANIFEST_DIR")));
    while let Some(d) = dir {
        let cand = d.join("shared").join("data");
        if cand.is_dir() {
            return Some(cand);
        }
        dir = d.parent().map(PathBuf::from);
    }
    None
}

/// `shared/data/<sub>`, or `None` after printing why the caller skips; under CI a missing
/// folder is a failure.
pub fn shared_or_skip(sub: &str, test: &str) -> Option<PathBuf> {
    match shared_data().map(|d| d.join(sub)).filter(|p| p.exists()) {
        Some(p) => Some(p),
        None => {
            assert!(
                std::env::var_os("CI").is_none(),
                "{test}: shared/data/{sub} is missing under CI"
            );
            eprintln!("SKIPPED {test}: shared/data/{sub} not found");
            None
        }
    }
}

/// dlib's 68-point model found the way the command line finds it, or `None` after printing
/// why the caller skips; under CI a missing model is a failure.
pub fn model_or_skip(test: &str) -> Option<PathBuf> {
    match facetoon_photo::model::find(None) {
        Ok(p) => Some(p),
        Err(e) => {
            assert!(
                std::env::var_os("CI").is_none(),
                "{test}: the landmark model is missing under CI: {e}"
            );
            eprintln!("SKIPPED {test}: {e}");
            None
        }
    }
}

/// The predictor, loaded once per test binary.
pub fn predictor(test: &str) -> Option<&'static facetoon_photo::ShapePredictor> {
    use std::sync::OnceLock;
    static SP: OnceLock<Option<facetoon_photo::ShapePredictor>> = OnceLock::new();
    SP.get_or_init(|| {
        let p = model_or_skip(test)?;
        Some(facetoon_photo::ShapePredictor::load(&p).expect("the model loads"))
    })
    .as_ref()
}

/// An ISBE `.pts` file's points (as written: 300-W files count pixels from 1).
pub fn read_pts(path: &Path) -> Vec<[f64; 2]> {
    let text = std::fs::read_to_string(path).unwrap();
    let body = text.split('{').nth(1).unwrap().split('}').next().unwrap();
    body.lines()
        .filter_map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
            (v.len() == 2).then(|| [v[0], v[1]])
        })
        .collect()
}

/// Normalised mean error: the mean point distance over the outer-eye-corner distance
/// (points 36 and 45 of the iBUG 68 scheme).
pub fn nme(pred: &[[f64; 2]], truth: &[[f64; 2]]) -> f64 {
    assert_eq!(pred.len(), 68);
    assert_eq!(truth.len(), 68);
    let d = |a: [f64; 2], b: [f64; 2]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
    let mean = pred.iter().zip(truth).map(|(a, b)| d(*a, *b)).sum::<f64>() / 68.0;
    mean / d(truth[36], truth[45])
}

/// Whether the person-segmentation and sex networks' models are installed
/// (`scripts/fetch-models`); if not, prints why the caller skips (under CI, fails).
pub fn networks_or_skip(test: &str) -> bool {
    let missing: Vec<String> = [
        facetoon_photo::segment::find_model().err(),
        facetoon_photo::sex::find_model(facetoon_photo::sex::DEFAULT_NET).err(),
    ]
    .into_iter()
    .flatten()
    .map(|e| e.to_string())
    .collect();
    if missing.is_empty() {
        return true;
    }
    assert!(
        std::env::var_os("CI").is_none(),
        "{test}: the networks' models are missing under CI: {missing:?}"
    );
    eprintln!("SKIPPED {test}: {}", missing.join("; "));
    false
}
