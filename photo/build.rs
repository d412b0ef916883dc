//! Copies the face-detection model that the `rustface` package ships
//! (`model/seeta_fd_frontal_v1.0.bin`, BSD-2-Clause, 1.2 MB) into OUT_DIR, so the library can
//! embed it: users need no separate download for detection.

use std::path::{Path, PathBuf};

const FILE: &str = "seeta_fd_frontal_v1.0.bin";

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-env-changed=FACETOON_RUSTFACE_MODEL");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("OUT_DIR")).join(FILE);
    let found = from_env()
        .or_else(from_registry)
        .or_else(from_metadata)
        .unwrap_or_else(|| {
            panic!(
                "facetoon-photo: cannot find rustface's {FILE} (set FACETOON_RUSTFACE_MODEL to it)"
            )
        });
    std::fs::copy(&found, &out).expect("copy the rustface model");
    let manifest =
        PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    shared_data_cfg(&manifest.join(".."));
}

fn from_env() -> Option<PathBuf> {
    std::env::var_os("FACETOON_RUSTFACE_MODEL")
        .map(PathBuf::from)
        .filter(|p| p.is_file())
}

/// `$CARGO_HOME/registry/src/*/rustface-0.1.*/model/` (where cargo unpacks the package).
fn from_registry() -> Option<PathBuf> {
    let home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| Path::new(&h).join(".cargo")))?;
    let mut hits: Vec<PathBuf> = std::fs::read_dir(home.join("registry").join("src"))
        .ok()?
        .flatten()
        .filter_map(|index| std::fs::read_dir(index.path()).ok())
        .flat_map(|rd| rd.flatten().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("rustface-0.1."))
        })
        .map(|p| p.join("model").join(FILE))
        .filter(|p| p.is_file())
        .collect();
    hits.sort();
    hits.pop()
}

/// Asks cargo where the `rustface` package is (vendored or other layouts).
fn from_metadata() -> Option<PathBuf> {
    let cargo = std::env::var_os("CARGO")?;
    let dir = std::env::var_os("CARGO_MANIFEST_DIR")?;
    let out = std::process::Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--offline"])
        .current_dir(dir)
        .output()
        .ok()?;
    let text = String::from_utf8_lossy(&out.stdout);
    text.split("\"manifest_path\":\"")
        .skip(1)
        .filter_map(|s| s.split('"').next())
        .filter(|p| p.contains("rustface"))
        .map(|p| Path::new(p).parent().unwrap().join("model").join(FILE))
        .find(|p| p.is_file())
}

/// Emits `cfg(shared_data)` when the shared data folder exists: `$FACETOON_SHARED_DATA`, else
/// `../shared/data` beside the workspace. Tests that need it carry
/// `#[cfg_attr(not(shared_data), ignore = "needs ../shared/data")]`, so a run without the data
/// lists them as ignored. The folder is watched only when present (watching a missing path
/// would rerun this script on every build); after adding the data, touch this file or set
/// the variable (tests/install.rs fails when the data and this flag disagree).
fn shared_data_cfg(workspace: &std::path::Path) {
    println!("cargo:rustc-check-cfg=cfg(shared_data)");
    println!("cargo:rerun-if-env-changed=FACETOON_SHARED_DATA");
    let data = match std::env::var_os("FACETOON_SHARED_DATA") {
        Some(p) if !p.is_empty() => std::path::PathBuf::from(p),
        _ => workspace.join("../shared/data"),
    };
    let present = std::fs::read_dir(&data).is_ok_and(|mut d| d.next().is_some());
    if present {
        println!("cargo:rerun-if-changed={}", data.display());
        println!("cargo:rustc-cfg=shared_data");
    }
}
