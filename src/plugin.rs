//! The command-line side of plugins: which styles are builtin, `facetoon list`'s plugin
//! section, preset option checks for `lint`, and `facetoon plugin new`. Discovery and loading
//! live in `facetoon_core::plugin`.

use std::path::{Path, PathBuf};

use facetoon_core::error::{Error, Result};
use facetoon_core::plugin::{self, manifest, Chosen, Plugins};
use facetoon_core::style::preset::StylePreset;
use facetoon_core::template;

/// Every statically linked style.
const BUILTINS: [plugin::Builtin; 3] = [
    facetoon_sketch::style,
    facetoon_cartoon::style,
    facetoon_ink::style,
];

/// The registry of this program's styles.
pub fn registry() -> Plugins {
    Plugins::new(&BUILTINS)
}

/// `--style` (a plugin folder, a builtin name or a preset) with `--style-options`.
pub fn resolve_style(spec: &str, cli_options: &str) -> Result<Chosen> {
    registry().resolve(spec, cli_options)
}

/// `render --watch` also watches a plugin folder's manifest and library.
pub fn watched(spec: &str) -> Vec<PathBuf> {
    let dir = Path::new(spec);
    let Ok(m) = manifest::Manifest::load(dir) else {
        return Vec::new();
    };
    let mut v = vec![m.path()];
    if let Ok(Some(lib)) = m.library_path() {
        v.push(lib);
    }
    v
}

/// Problems of a preset's options against the parameters its plugin declares (file:line).
pub fn lint_preset_options(p: &StylePreset) -> Vec<template::Diagnostic> {
    let Ok((_, Some(m), _)) = registry().preset_plugin(p) else {
        return Vec::new();
    };
    if m.parameters.is_empty() {
        return Vec::new();
    }
    manifest::check_options(&m.parameters, &p.options)
        .into_iter()
        .map(|(offset, message, hint)| {
            let line = if p.options_line == 0 {
                0
            } else {
                p.options_line + offset
            };
            template::Diagnostic::error("P003", &p.path, format!("plugin `{}`: {message}", m.name))
                .at_line(line)
                .with_help(format!(
                    "{hint} (parameters are declared in {})",
                    m.path().display()
                ))
        })
        .collect()
}

/// `facetoon list`: builtins and plugin folders (version, ABI, parameters).
pub fn list(out: &mut String) {
    use std::fmt::Write as _;
    let _ = writeln!(out, "builtin styles:");
    for b in BUILTINS {
        let s = b();
        let _ = writeln!(out, "  {:<10} {}", s.name(), s.description());
    }
    let root = plugin::default_root();
    let _ = writeln!(out, "plugin folders ({}):", root.display());
    for m in plugin::scan(&root) {
        match m {
            Ok(m) => {
                let code = match &m.code {
                    manifest::Code::Builtin(b) => format!("builtin {b}"),
                    manifest::Code::Library(_) => match m.library_path() {
                        Ok(Some(p)) if p.exists() => "library".to_string(),
                        Ok(_) => "library not built yet".to_string(),
                        Err(_) => "no library for this OS".to_string(),
                    },
                };
                let folder = m.dir.file_name().map(|f| f.to_string_lossy().into_owned());
                let _ = writeln!(
                    out,
                    "  {:<16} {} {} (ABI {}, {code}): {}",
                    folder.unwrap_or_default(),
                    m.name,
                    m.version,
                    m.abi,
                    m.description
                );
                for p in &m.parameters {
                    let range = p
                        .range
                        .map(|(a, b)| format!(" in {a}..={b}"))
                        .unwrap_or_default();
                    let _ = writeln!(
                        out,
                        "      {:<22} {:<5} = {}{range}  {}",
                        p.name,
                        p.kind.name(),
                        p.default,
                        p.doc
                    );
                }
            }
            Err(e) => {
                let _ = writeln!(out, "  (broken) {e}");
            }
        }
    }
}

/// Files of a new plugin crate, made by `facetoon plugin new`.
fn files(name: &str, lib: &str, sdk: &Path) -> Vec<(&'static str, String)> {
    let sdk = sdk.display().to_string().replace('\\', "/");
    vec![
        (
            "Cargo.toml",
            format!(
                r#"[package]
name = "{name}"
version = "0.1.0"
edition = "2021"
description = "A facetoon style plugin."

# A standalone crate (not part of any workspace).
[workspace]

[lib]
name = "{lib}"
crate-type = ["cdylib", "rlib"]

[dependencies]
facetoon-sdk = {{ path = "{sdk}" }}
serde = {{ version = "1", features = ["derive"] }}

[profile.release]
debug = false
"#
            ),
        ),
        (
            "plugin.ron",
            format!(
                r##"// The plugin's manifest: facetoon reads it for `--style <this folder>`.
Plugin(
    name: "{name}",
    version: "0.1.0",
    description: "Neon: glowing coloured lines on a dark ground",
    abi: 1,
    library: (
        linux: "target/release/lib{lib}.so",
        macos: "target/release/lib{lib}.dylib",
        windows: "target/release/{lib}.dll",
    ),
    parameters: [
        (name: "glow", type: float, default: 1.0, range: (0.0, 4.0), doc: "width of the halo around each line (× line width)"),
        (name: "line_scale", type: float, default: 1.0, range: (0.1, 5.0), doc: "multiplier of every line's width"),
        (name: "ground", type: color, default: "#14122b", doc: "background colour"),
        (name: "tolerance", type: float, default: 0.2, range: (0.01, 5.0), doc: "flattening tolerance (scene units)"),
    ],
)
"##
            ),
        ),
        (".gitignore", "/target\n".to_string()),
        (
            "src/lib.rs",
            include_str!("plugin_template.rs.txt").replace("__NAME__", name),
        ),
        (
            "tests/conformance.rs",
            format!(
                r#"//! The SDK's conformance kit: determinism, every role drawn, no panics on bad input.

#[test]
fn conforms() {{
    facetoon_sdk::conformance::check_all(&{lib}::Neon);
}}
"#
            ),
        ),
    ]
}

/// `facetoon plugin new NAME [--path DIR]`: a standalone plugin crate with a manifest.
pub fn new(name: &str, path: Option<&Path>) -> Result<()> {
    let ok = name.chars().next().is_some_and(|c| c.is_ascii_lowercase())
        && name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-' || c == '_');
    if !ok {
        return Err(Error::invalid(
            format!("`{name}` cannot name a plugin"),
            "use lower-case letters, digits, `-` and `_`, starting with a letter (e.g. halo)",
        ));
    }
    let dir = path
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from(name));
    if dir.exists()
        && std::fs::read_dir(&dir)
            .map(|mut d| d.next().is_some())
            .unwrap_or(true)
    {
        return Err(Error::invalid(
            format!("{} already exists and is not empty", dir.display()),
            "choose another folder with --path",
        ));
    }
    let sdk = std::env::var_os("FACETOON_SDK")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/sdk")));
    let sdk = std::fs::canonicalize(&sdk).map_err(|e| Error::io(&sdk, e))?;
    let lib = name.replace('-', "_");
    for (rel, text) in files(name, &lib, &sdk) {
        let p = dir.join(rel);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
        }
        std::fs::write(&p, text).map_err(|e| Error::io(&p, e))?;
    }
    eprintln!(
        "made the plugin crate {dir}; build it with `cargo build --release` there, then draw with `facetoon render --style {dir}`",
        dir = dir.display()
    );
    Ok(())
}
