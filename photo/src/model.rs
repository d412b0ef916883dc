//! Where dlib's 68-point landmark model is found.
//!
//! In order: the `--landmark-model FILE` given, the environment variable
//! `FACETOON_LANDMARK_MODEL`, Debian's `libdlib-data` (`/usr/share/dlib/`), and the PyPI package
//! `face-recognition-models` (its `models/` folder in a Python site-packages).

use std::path::{Path, PathBuf};

use crate::Error;

/// The model's file name, as dlib and the packages ship it.
pub const MODEL_FILE: &str = "shape_predictor_68_face_landmarks.dat";
/// The environment variable that names the model file.
pub const ENV_VAR: &str = "FACETOON_LANDMARK_MODEL";
/// Where Debian's `libdlib-data` installs it.
pub const DEBIAN_PATH: &str = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";

/// How to get the model, for error messages.
pub const INSTALL_HINT: &str =
    "install dlib's 68-point landmark model: `apt-get install libdlib-data` \
(Debian/Ubuntu) or `pip install face-recognition-models`, or pass --landmark-model FILE \
(or set FACETOON_LANDMARK_MODEL) to a shape_predictor_68_face_landmarks.dat";

/// The model file to use: `explicit` if given (it must exist), else the first that exists of
/// the places above.
pub fn find(explicit: Option<&Path>) -> Result<PathBuf, Error> {
    if let Some(p) = explicit {
        return if p.is_file() {
            Ok(p.to_path_buf())
        } else {
            Err(Error::ModelMissing(format!(
                "the landmark model {} does not exist; {INSTALL_HINT}",
                p.display()
            )))
        };
    }
    if let Some(v) = std::env::var_os(ENV_VAR).filter(|v| !v.is_empty()) {
        let p = PathBuf::from(v);
        return if p.is_file() {
            Ok(p)
        } else {
            Err(Error::ModelMissing(format!(
                "{ENV_VAR}={} does not name a file; {INSTALL_HINT}",
                p.display()
            )))
        };
    }
    candidates()
        .into_iter()
        .find(|p| p.is_file())
        .ok_or_else(|| {
            Error::ModelMissing(format!(
                "dlib's landmark model was not found (looked in {} and in face_recognition_models/models/ of Python's site-packages); {INSTALL_HINT}",
                DEBIAN_PATH
            ))
        })
}

/// Every place looked at when nothing is given, in order.
pub fn candidates() -> Vec<PathBuf> {
    let mut out = vec![PathBuf::from(DEBIAN_PATH)];
    for sp in site_packages() {
        out.push(
            sp.join("face_recognition_models")
                .join("models")
                .join(MODEL_FILE),
        );
    }
    out
}

/// Python site-packages folders: `$VIRTUAL_ENV`, `~/.local`, pyenv, `/usr/local` and `/usr`.
fn site_packages() -> Vec<PathBuf> {
    let mut roots: Vec<PathBuf> = Vec::new();
    if let Some(v) = std::env::var_os("VIRTUAL_ENV") {
        roots.push(PathBuf::from(v).join("lib"));
    }
    if let Some(h) = std::env::var_os("HOME") {
        let h = PathBuf::from(h);
        roots.push(h.join(".local").join("lib"));
        if let Ok(rd) = std::fs::read_dir(h.join(".pyenv").join("versions")) {
            for e in rd.flatten() {
                roots.push(e.path().join("lib"));
            }
        }
    }
    roots.push(PathBuf::from("/usr/local/lib"));
    roots.push(PathBuf::from("/usr/lib"));
    let mut out = Vec::new();
    for r in roots {
        if let Ok(rd) = std::fs::read_dir(&r) {
            let mut pys: Vec<PathBuf> = rd
                .flatten()
                .map(|e| e.path())
                .filter(|p| {
                    p.file_name()
                        .and_then(|n| n.to_str())
                        .is_some_and(|n| n.starts_with("python3"))
                })
                .collect();
            pys.sort();
            for p in pys.into_iter().rev() {
                out.push(p.join("site-packages"));
                out.push(p.join("dist-packages"));
            }
        }
    }
    out.push(PathBuf::from("/usr/lib/python3/dist-packages"));
    out
}
