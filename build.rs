//! Build script of the `facetoon` binary: the `shared_data` cfg for its tests.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let manifest = std::path::PathBuf::from(
        std::env::var_os("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"),
    );
    shared_data_cfg(&manifest);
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
