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
    let _ = writeln!(out, "plugin folders (`--style DIR` or `--style NAME`):");
    let mut seen: Vec<String> = Vec::new();
    let roots = facetoon_core::assets::roots(facetoon_core::assets::Kind::Plugins, None);
    let found = roots.iter().flat_map(|r| {
        plugin::scan(&r.dir)
            .into_iter()
            .map(move |m| (m, r.origin.clone()))
    });
    for (m, origin) in found {
        if let Ok(m) = &m {
            let folder = m.dir.file_name().map(|f| f.to_string_lossy().into_owned());
            let folder = folder.unwrap_or_default();
            if seen.contains(&folder) {
                continue;
            }
            seen.push(folder);
        }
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
                    "  {:<16} {} {} (ABI {}, {code}): {} [{}: {}]",
                    folder.unwrap_or_default(),
                    m.name,
                    m.version,
                    m.abi,
                    m.description,
                    crate::cli_text(&origin.to_string()),
                    m.dir.display()
                );
                write_parameters(out, &m.parameters, "      ");
            }
            Err(e) => {
                let _ = writeln!(out, "  (broken) {e}");
            }
        }
    }
}

/// One line per declared parameter: name, type, default, range, doc.
fn write_parameters(out: &mut String, params: &[manifest::Param], indent: &str) {
    use std::fmt::Write as _;
    for p in params {
        let range = p
            .range
            .map(|(a, b)| format!(" in {a}..={b}"))
            .unwrap_or_default();
        let _ = writeln!(
            out,
            "{indent}{:<22} {:<5} = {}{range}  {}",
            p.name,
            p.kind.name(),
            p.default,
            p.doc
        );
    }
}

/// `facetoon list --options STYLE`: the options a style takes (from its plugin folder's
/// declared parameters), and the values a preset sets.
pub fn options(spec: &str) -> Result<String> {
    use std::fmt::Write as _;
    let chosen = registry().resolve(spec, "")?;
    let mut out = String::new();
    let Some(m) = &chosen.manifest else {
        let _ = writeln!(
            out,
            "style `{}` declares no parameters (no plugin.ron); its options are documented by its author",
            chosen.style.name()
        );
        return Ok(out);
    };
    let _ = writeln!(
        out,
        "options of `{spec}` (plugin {} {}, declared in {}); pass them as RON: --style-options '(NAME: VALUE, ...)'",
        m.name,
        m.version,
        m.path().display()
    );
    write_parameters(&mut out, &m.parameters, "  ");
    if !chosen.options.trim().is_empty() {
        let _ = writeln!(out, "the preset sets: {}", chosen.options.trim());
    }
    Ok(out)
}

/// Files of a new plugin crate, made by `facetoon plugin new`.
fn files(name: &str, lib: &str, sdk: &str) -> Vec<(&'static str, String)> {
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
facetoon-sdk = {sdk}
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

/// The `facetoon-sdk` dependency of a new plugin crate, found at run time: `$FACETOON_SDK` (a
/// folder), else an `sdk/` folder of a facetoon checkout in the current folder or above it,
/// else the checkout this program was built from if it is still there, else the crates-style
/// version requirement `"0.1"` (for a registry that has the sdk).
fn sdk_dependency() -> Result<String> {
    if let Some(p) = std::env::var_os("FACETOON_SDK") {
        let p = PathBuf::from(p);
        let p = std::fs::canonicalize(&p).map_err(|e| Error::io(&p, e))?;
        return Ok(path_dependency(&p));
    }
    let is_sdk = |d: &Path| {
        std::fs::read_to_string(d.join("Cargo.toml"))
            .is_ok_and(|t| t.contains("name = \"facetoon-sdk\""))
    };
    let here = std::env::current_dir().ok();
    let above = here
        .iter()
        .flat_map(|h| h.ancestors())
        .map(|a| a.join("sdk"));
    let built = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/sdk"));
    for d in above.chain([built]) {
        if is_sdk(&d) {
            if let Ok(d) = std::fs::canonicalize(&d) {
                return Ok(path_dependency(&d));
            }
        }
    }
    eprintln!("note: no facetoon sdk folder found (set FACETOON_SDK=DIR to use one): the crate depends on facetoon-sdk \"0.1\"");
    Ok(format!(
        "\"{}\"",
        env!("CARGO_PKG_VERSION")
            .rsplit_once('.')
            .map_or("0.1", |(a, _)| a)
    ))
}

fn path_dependency(dir: &Path) -> String {
    format!(
        "{{ path = \"{}\" }}",
        dir.display().to_string().replace('\\', "/")
    )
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
    let sdk = sdk_dependency()?;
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
